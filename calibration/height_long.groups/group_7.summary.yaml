target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 18
geometry:
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  heights:
  - 16.0
  - 32.0
  - 64.0
  - 128.0
  - 256.0
  lx: 48.0
statistics:
- name: cooling_gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
  headline: true
- name: centre_gamma.main.lz_16.ratio_1
  value: 0.9125777020018889
  stderr: 0.0015775799458711175
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9135953053332739
  stderr: 0.0011894959924930106
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5086208419308624
  stderr: 0.0002267319461873259
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008620841930862433
  stderr: 0.0002267319461873259
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.1074786116015501
  stderr: 0.00007791906886389333
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8309202671796155
  stderr: 0.0029722282135550165
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08056009259259259
  stderr: 0.00008763758476829454
- name: sampled_collisions.main.lz_16.ratio_1
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: -1.5878447783804215
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -2.2337575317703333
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.6950420818667489
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -1.2577761376296377
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.5717838056974965
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -2.0105984871029023
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 77.32254084150831
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7198677007898411
  stderr: 0.0012347670466057118
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7029573877961749
  stderr: 0.0009567753333289366
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5374484003408354
  stderr: 0.00020121074222234495
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03744840034083541
  stderr: 0.00020121074222234495
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11105634139460295
  stderr: 0.00006598298315250135
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9768708504312512
  stderr: 0.005975562258473979
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.0842412962962963
  stderr: 0.00008963074370470221
- name: sampled_collisions.main.lz_16.ratio_5
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: 0.7602819377939118
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.18451123053498897
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 1.192660733363688
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.34360465576484545
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.7667299063930102
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 1.136940155699696
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6040391027995031
  stderr: 0.0009041934528226395
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5799454177159608
  stderr: 0.0007409531518542237
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5717949137088364
  stderr: 0.0003118335836509001
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.0717949137088364
  stderr: 0.0003118335836509001
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12550246961338818
  stderr: 0.00019910560750066686
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1423331922436029
  stderr: 0.006111407175100556
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08680324074074074
  stderr: 0.00007335727874830315
- name: sampled_collisions.main.lz_16.ratio_25
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: 0.3342323312489946
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.12347849538363073
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.7454814652967099
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.8071735373465728
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.6065955677289223
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.2676718917624238
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8982215310863093
  stderr: 0.0013679196305542679
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9062119564425068
  stderr: 0.0006516555640475388
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5249568794537719
  stderr: 0.00020660751330639948
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.024956879453771896
  stderr: 0.00020660751330639948
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12020306751611513
  stderr: 0.00010586051223023641
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9186616738654105
  stderr: 0.004176636644611579
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08708625
  stderr: 0.00008115240493538923
- name: sampled_collisions.main.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: -1.5431990063952294
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -0.8399047752816121
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.7021657266960576
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 0.47234234082330423
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.2420170200367762
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 1.2602047433092192
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 79.37396570671957
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8373638851746759
  stderr: 0.0012162697731136632
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8205739508218884
  stderr: 0.0007404948479847519
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.542645860207557
  stderr: 0.0002510708586799887
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04264586020755701
  stderr: 0.0002510708586799887
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11370822024429582
  stderr: 0.00010649826266356315
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0768725523821718
  stderr: 0.007628400342955616
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08826458333333333
  stderr: 0.00007457210453319527
- name: sampled_collisions.main.lz_32.ratio_5
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: -0.32399215180148483
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.44696093156043737
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -1.3437381881371584
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.23231031339383304
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -0.8520634718384307
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.6672620227166977
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7867919631017452
  stderr: 0.0007727597569205201
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7592866221257517
  stderr: 0.0005097075094951166
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5642497337298025
  stderr: 0.00034460746930241505
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06424973372980247
  stderr: 0.00034460746930241505
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.1239930487782579
  stderr: 0.0002030241034983069
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2175048040675802
  stderr: 0.00431988544605443
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08927981481481481
  stderr: 0.0000632135576050354
- name: sampled_collisions.main.lz_32.ratio_25
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: -0.442910027776667
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.12718619540152223
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.4301015512905114
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.6581667279253298
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.8955289321292955
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.12739934664443303
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8739111145245022
  stderr: 0.001290804679264883
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9182557294865468
  stderr: 0.0008396378994303735
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5562876322008605
  stderr: 0.0003315692991936032
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05628763220086053
  stderr: 0.0003315692991936032
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.1739416286773116
  stderr: 0.00013214590331713305
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6458398203106308
  stderr: 0.0180479183296555
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10046030092592592
  stderr: 0.00007045230890091725
- name: sampled_collisions.main.lz_64.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: 0.842260012500121
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 0.2628452539178075
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.9871071128476958
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -1.7337406874804064
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.12794952947662125
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 1.1795063943479833
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 112.22044674485439
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8528213116862805
  stderr: 0.0011696241494761573
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8689662952700042
  stderr: 0.0005906062831684886
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5633800906807706
  stderr: 0.0002888841421327819
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06338009068077055
  stderr: 0.0002888841421327819
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16099234000791238
  stderr: 0.00013587281231751893
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7616285173662807
  stderr: 0.01569762042501069
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09909539351851852
  stderr: 0.00003884860881125914
- name: sampled_collisions.main.lz_64.ratio_5
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: 0.2339555194330271
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.058321003914688405
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 1.0497190068985305
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.48619445400237365
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.9521219450269292
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 1.1225166903744728
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8250373539715871
  stderr: 0.001441590461287027
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8188337489616165
  stderr: 0.0008401147591451814
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5739453700870397
  stderr: 0.00021041310891117102
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07394537008703972
  stderr: 0.00021041310891117102
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.135326788132603
  stderr: 0.0001359265373616068
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6828024201834455
  stderr: 0.01249166972359032
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09568747685185185
  stderr: 0.00005550923796563903
- name: sampled_collisions.main.lz_64.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: 1.0998533032736828
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -0.11535865310140783
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -1.180531624435838
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 1.9766231116932163
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.3907260275035893
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 0.4746935166974361
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9555981909171483
  stderr: 0.006365797287196976
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0933584465088124
  stderr: 0.004413777633936818
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5634944176803747
  stderr: 0.00022161034225183206
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06349441768037467
  stderr: 0.00022161034225183206
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3486358166746117
  stderr: 0.0015077370675379814
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.690325913071909
  stderr: 0.12000263484836218
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14994662037037038
  stderr: 0.00010600986570515796
- name: sampled_collisions.main.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: 0.3311351087215316
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.845197909031516
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.6241943921724656
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -1.1579946606090177
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 2.8113906238556514
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.19822244446340656
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 37.93042512206445
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9730239778774519
  stderr: 0.00512337435692387
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.09666272452535
  stderr: 0.003962529572925057
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5680300349402835
  stderr: 0.00020440999276740383
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06803003494028348
  stderr: 0.00020440999276740383
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3128244210430978
  stderr: 0.0016408187883158074
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.039547726535203
  stderr: 0.09060712443928579
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.1487497800925926
  stderr: 0.00009778377227228438
- name: sampled_collisions.main.lz_128.ratio_5
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: 1.4301024123176953
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 1.2403490028071957
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.02509568288473516
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -1.0415302878123076
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 1.2809400032741072
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.4694318522008444
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9362622822013941
  stderr: 0.0056270231478104
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0572979006155379
  stderr: 0.004815861882952928
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5773180970029153
  stderr: 0.00017738825992690306
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07731809700291525
  stderr: 0.00017738825992690306
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20139735750465365
  stderr: 0.0022737019199292447
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.889449396290784
  stderr: 0.11498907957725173
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.1424585300925926
  stderr: 0.00012296002945310933
- name: sampled_collisions.main.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: 0.5423493948951895
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 0.8648079309787471
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.18917026647641008
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.03286515177884083
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -1.2509297929611787
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.49837305843068014
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.0612772622069118
  stderr: 0.11426753669759084
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.330201680025708
  stderr: 0.08866646005113947
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5457164483590098
  stderr: 0.00013425853980122073
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04571644835900979
  stderr: 0.00013425853980122073
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5514604268035838
  stderr: 0.013434197302298504
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.4079451355917847
  stderr: 0.05937927107429454
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19650822916666666
  stderr: 0.0007373008672603769
- name: sampled_collisions.main.lz_256.ratio_1
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: 0.15745169654621374
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 1.0557739117198366
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.013991183383737688
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -0.5421438012850964
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -1.0186580794878137
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.9478654145344275
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 22.388502914396895
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.1125946659518897
  stderr: 0.09933015234534817
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.5642602928485565
  stderr: 0.10559275184833519
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5463218373265762
  stderr: 0.0001397733279986032
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04632183732657624
  stderr: 0.0001397733279986032
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5105292291111744
  stderr: 0.012635556869499411
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.232790262706639
  stderr: 0.03562785974539035
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19517132523148148
  stderr: 0.0007541592092043687
- name: sampled_collisions.main.lz_256.ratio_5
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: -0.3630628815864203
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 0.3211813818138367
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 1.3994039836001078
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.47226690439917823
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 0.1374532146335571
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: -0.6962483480111904
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 2.951479361557489
  stderr: 0.16102824887211584
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.9023643157235175
  stderr: 0.2058885365779475
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5516163082370945
  stderr: 0.0007851595045337003
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05161630823709451
  stderr: 0.0007851595045337003
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3655555837085891
  stderr: 0.019564406064236744
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.4403134520498777
  stderr: 0.06545324792702033
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.2026764351851852
  stderr: 0.0011019264295461118
- name: sampled_collisions.main.lz_256.ratio_25
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: -0.8102333226277045
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: 0.03474194542153217
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.16425988648354228
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -0.9215442989942367
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 1.2118521421901456
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.49059414694091985
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3085385992023858
  stderr: 0.001818330081624908
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11142956798456416
  stderr: 0.0015711020837525442
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.048873760552915146
  stderr: 0.0019350348260653762
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.01933590871575419
  stderr: 0.008496279456778623
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.10979790064942296
  stderr: 0.19745168238775618
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.01798438465090977
  stderr: 0.004438130020449258
  headline: true
- name: spread_fit.main.amplitude
  value: -26.90004294637654
  stderr: 4.302006327757262
- name: spread_fit.main.exponent
  value: 1.6332122493871766
  stderr: 0.062237376535799804
- name: spread_fit.main.chi2
  value: 1.3230412115469181
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.516066004608351
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8692676393916539
  stderr: 0.007693798895160752
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.6116124266010011
  stderr: 0.4212487949041265
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.9421860326469456
  stderr: 0.303689596359981
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 576.4399978793167
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 6.724266020452764e-126
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8702775002506836
  stderr: 0.0021502655252092443
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -43.383219028277466
  stderr: 11.17090511685001
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.0439565325154483
  stderr: 0.09690931511489305
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 991.6567803936174
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 4.618130132330087e-216
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8520345639013381
  stderr: 0.0025966989271902505
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -48.37312336446054
  stderr: 6.1393485806548105
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 1.9021868596888285
  stderr: 0.04908818777356441
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 463.3685678670321
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 2.4032222928953153e-101
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9802551642905245
  stderr: 0.0011227340014009937
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9760810610634909
  stderr: 0.0008389546985514179
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5021287590858352
  stderr: 0.00022942895877191584
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.002128759085835208
  stderr: 0.00022942895877191584
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11323644803189088
  stderr: 0.00007728707136822865
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7156065840364333
  stderr: 0.003494152765397029
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07757462962962963
  stderr: 0.0000689377008646233
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 10800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: 0.8893304770968747
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 0.030897510496106822
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.7165504662045203
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -1.8047073310405768
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 1.005161679202667
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -0.3176450354644591
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 48.89142791599749
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6964190527420738
  stderr: 0.00118372536810194
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6671115038835659
  stderr: 0.0008890215774101314
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5751683682701271
  stderr: 0.00028681108124572953
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07516836827012707
  stderr: 0.00028681108124572953
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13050874686289538
  stderr: 0.00011006455277529771
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9463289635476864
  stderr: 0.0044736459291046925
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08346564814814815
  stderr: 0.00007144048247393836
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 10800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: 0.9407907823422677
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 1.63073880884687
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -0.22973028280870025
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 1.4357283169432404
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 1.28865031397365
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 0.4569010337220998
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9929915262538916
  stderr: 0.0014033877323908833
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9914186315578948
  stderr: 0.000656147483202326
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5011217261609294
  stderr: 0.00029980451950372794
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.001121726160929426
  stderr: 0.00029980451950372794
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11445757642468311
  stderr: 0.000056654336892708456
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6831621237404423
  stderr: 0.003473986831413398
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.0816874537037037
  stderr: 0.00005565254899965464
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -1.354810878543394
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.7552946308678617
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.6623045192544896
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -1.3160376322372778
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 1.8472236919300773
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.17106655651162894
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 34.12551553053222
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9247430385575799
  stderr: 0.0012068247223454124
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9006641066318843
  stderr: 0.0007676236447998618
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5552483579646789
  stderr: 0.00023810511861386532
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05524835796467886
  stderr: 0.00023810511861386532
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14823663098273143
  stderr: 0.0002003333491589313
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8440853559298965
  stderr: 0.004209494800865314
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08529125
  stderr: 0.000051535881011101516
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: 0.40982507060026047
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 1.2352685470893114
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 1.1152089335409614
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.9272288144611922
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 1.2518523574432239
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -0.6244970291685926
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9987308046812899
  stderr: 0.0011195390300959565
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9980113707968261
  stderr: 0.0005273852986981896
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.500036552624415
  stderr: 0.0004790612123842686
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0000365526244150427
  stderr: 0.0004790612123842686
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11537275278043194
  stderr: 0.00010612826292523976
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6671808848582937
  stderr: 0.003917867211274741
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08376025462962963
  stderr: 0.00005633680805577091
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: -1.0210458313696043
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -2.4253671994696444
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.14495838652730225
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.9316238208584956
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -0.5714805958643421
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 0.8820731641071758
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 46.467209238781685
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.994710405415229
  stderr: 0.0011201157124030444
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9856719339480491
  stderr: 0.00048592380751964986
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5311420205006021
  stderr: 0.00046510878370033265
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.031142020500602108
  stderr: 0.00046510878370033265
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16080047011369708
  stderr: 0.00022330109736000108
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7101185285559737
  stderr: 0.003067552069829371
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08602247685185185
  stderr: 0.000044699590245110424
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 0.6608842351753095
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -1.2563560091392916
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.10513423374104768
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.5818225719233763
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.9309625748240155
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: 0.3069793197704592
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0010627847957891
  stderr: 0.0008892676263150246
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9995555580131437
  stderr: 0.0004338090450979965
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.4999037749598704
  stderr: 0.0006971819248890696
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: -0.00009622504012962718
  stderr: 0.0006971819248890696
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11588208047767148
  stderr: 0.00011828787711323778
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6506132092064457
  stderr: 0.002540749797964896
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08472576388888889
  stderr: 0.00003928172416640897
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: 0.9128366424587917
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -1.1812625184686687
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: -1.4846738596485005
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.8163413792282089
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -1.0434662850537983
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: 0.641399911872723
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 40.08292886125629
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9990557793673829
  stderr: 0.0014961540554948216
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9975716915175062
  stderr: 0.000652656491151898
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5147249496154279
  stderr: 0.0005924065592865648
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014724949615427918
  stderr: 0.0005924065592865648
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16778829332394635
  stderr: 0.00047552309111473505
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6723949424943276
  stderr: 0.0035359710796249244
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08619469907407408
  stderr: 0.000030553620808391026
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: 1.7371986682104368
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.9595833547134149
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.22237959495331197
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.017885152541419667
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -0.24860086293295308
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -1.804920738094177
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2838361115484507
  stderr: 0.0016314831856289417
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06824848769631175
  stderr: 0.0018509249141684023
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.004020399266060903
  stderr: 0.001583675108436189
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.002007005428406261
  stderr: 0.0017404809303711317
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.00765863460307023
  stderr: 0.001841027911592735
- name: spread_fit.elastic.amplitude
  value: -75.9635735139345
  stderr: 10.950975766313633
- name: spread_fit.elastic.exponent
  value: 2.0060757454014797
  stderr: 0.05340993891468856
- name: spread_fit.elastic.chi2
  value: 28.304964445850825
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 1.036298745213737e-7
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0029753086602784
  stderr: 0.00201642775591592
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -0.6280339470372285
  stderr: 0.5200730397086337
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.1970711891379537
  stderr: 0.3224443610884372
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.00849254370440663
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.9265748920209476
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.01160942899543
  stderr: 0.0015242337345999614
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -61.91098790390452
  stderr: 5.542041471548271
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.904122968202907
  stderr: 0.03343957215647873
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 48.89292861009212
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 2.7032359240685673e-12
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0007034402211077
  stderr: 0.0010192287736104683
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0004807768235873
  stderr: 0.000724069879117365
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5004594747424866
  stderr: 0.00035344163388884367
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.000459474742486643
  stderr: 0.00035344163388884367
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10574132602477386
  stderr: 0.00006432735910082805
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6509094467063435
  stderr: 0.0028579709774511413
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08293685185185184
  stderr: 0.00006708270089809852
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.5573296659246022
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.1337335028469067
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.16868649050579018
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.82637598743514
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -0.789158948435146
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 1.3370948909814366
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 1.4678314068049187
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0014117255535866
  stderr: 0.0011608460075246583
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9996748541462865
  stderr: 0.0005595749222458888
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.4989554358505497
  stderr: 0.0004995098114568996
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.001044564149450311
  stderr: 0.0004995098114568996
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10367218327075467
  stderr: 0.00014428994463445188
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6524987500633971
  stderr: 0.0038820912521530353
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08505630787037037
  stderr: 0.000030812145891765454
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.39571982698363584
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.4871209399648111
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.4616643085290982
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 1.2980260922939397
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: -0.44415912453530987
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -1.2131456438723058
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 4.13258536998674
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic_maxwell.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic_maxwell.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic_maxwell.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_1
  value: 1.0641534553551852
  stderr: 0.009819382030230802
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2323205999641678
  stderr: 0.008381022284659432
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5723493525474781
  stderr: 0.00025427387693194097
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.0723493525474781
  stderr: 0.00025427387693194097
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3153317100702896
  stderr: 0.0022781454122361537
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.016800087097237
  stderr: 0.008448252839211556
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14692708333333335
  stderr: 0.00010692546623051464
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: 1.8351683422319731
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 0.7778510753048461
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 1.5307482960988417
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -0.4575141368189443
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -0.7782032473492984
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: -0.34446218419000163
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 38.60016575554564
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9899110783140234
  stderr: 0.009875560703962344
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1425343895386129
  stderr: 0.01109572298198035
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5841832894525124
  stderr: 0.00041884549154017206
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08418328945251241
  stderr: 0.00041884549154017206
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.1796469475906929
  stderr: 0.0018626389605989043
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9557058735991617
  stderr: 0.008671427105878178
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14441409722222223
  stderr: 0.0002444446678409927
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9371995756760616
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.024297357213168152
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: -0.688320891392945
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -1.36946828491189
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 1.7927059611935674
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 1.8304921334540836
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.07424237704116188
  stderr: 0.013926484217966313
- name: spread_fit.lx_24.points
  value: 1.0
  stderr: 0.0
- name: spread_fit.lx_24.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.lx_24.limit
  value: .nan
  stderr: .nan
- name: spread_fit.lx_24.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.lx_24.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.lx_24.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_24.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_24.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_1
  value: 1.012599418139457
  stderr: 0.004834871377942933
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0872818249747704
  stderr: 0.0023623030324348344
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.558012863031787
  stderr: 0.00024268656497143155
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05801286303178699
  stderr: 0.00024268656497143155
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3556184174585698
  stderr: 0.0009180083660030767
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.045816433492302
  stderr: 0.6523637419451096
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15622609375
  stderr: 0.00017590814118109588
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 172800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: 1.6910516423707853
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: 0.8269660583268823
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.7953983667235449
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: -0.924828350718082
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: -0.01175564038773269
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -0.40512118722527496
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 44.766375196063066
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9831393171253912
  stderr: 0.005515318242404635
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0280185635189236
  stderr: 0.0038492351322337442
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5706026184743094
  stderr: 0.00030970755918652553
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07060261847430938
  stderr: 0.00030970755918652553
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23220615232687197
  stderr: 0.0016620680783185292
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 43.15505382007782
  stderr: 0.9918629325734761
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14836072337962963
  stderr: 0.00023844019436667396
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 172800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: 0.3762297991183974
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: -0.07042593817599045
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5907998743464941
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: 1.4468564745117292
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 0.24286097816248525
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -0.3897689790936682
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.02946010101406593
  stderr: 0.00733448815911875
- name: spread_fit.lx_96.points
  value: 1.0
  stderr: 0.0
- name: spread_fit.lx_96.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.lx_96.limit
  value: .nan
  stderr: .nan
- name: spread_fit.lx_96.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.lx_96.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.lx_96.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_96.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_96.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_1
  value: 0.9102544303027149
  stderr: 0.000860667317895204
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.921834827645509
  stderr: 0.0005154854729908571
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5246455103722124
  stderr: 0.00026183150307439857
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.02464551037221241
  stderr: 0.00026183150307439857
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12584361443451553
  stderr: 0.00010762883661473357
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8784544815726186
  stderr: 0.004985474495508643
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08873050925925927
  stderr: 0.00005393162255524993
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: -0.4669758912984462
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.07252878267903774
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.12587302706713682
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -0.9368019140130445
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.5880973662706913
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: -0.6721033353094699
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 79.75611499549478
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7891042844247569
  stderr: 0.0010189358317430567
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7560362513449124
  stderr: 0.0005668118063293598
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5665969217099187
  stderr: 0.0003363691788052043
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06659692170991871
  stderr: 0.0003363691788052043
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11809690821920348
  stderr: 0.00011323912323042725
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1645712329809863
  stderr: 0.007614324425909757
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09043046296296296
  stderr: 0.00008555802831028436
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 21600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: 0.3287757522142208
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.9117043901456312
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.31676908746493493
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.9528328456709837
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.8076408416038616
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -0.5013183124973167
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9446853328286694
  stderr: 0.004062200600830445
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0810238779602839
  stderr: 0.003240822846667359
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5604811247751225
  stderr: 0.00019508152558881422
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06048112477512246
  stderr: 0.00019508152558881422
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36652483028194716
  stderr: 0.0014933704564560723
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.711679472407323
  stderr: 0.10264239628885548
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.1518462037037037
  stderr: 0.00010733463159707159
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: 1.3464161579662226
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.3066231993145896
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: -0.7981004440267384
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: -0.6866996449917656
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 0.13523972791890534
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.3938104208743141
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 45.831533075529315
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9419285888943363
  stderr: 0.003890432760996879
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0533961360472255
  stderr: 0.003492242791095977
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.576219608467157
  stderr: 0.00027792858065999766
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07621960846715703
  stderr: 0.00027792858065999766
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20944230416083084
  stderr: 0.0019014538785474611
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.091028100015537
  stderr: 0.10661491616039559
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14291577546296297
  stderr: 0.00015368921607497894
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: 0.3819230600615986
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.2136923492722239
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -1.5739753890580357
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.3884027848863759
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 0.472299448629915
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.8646418625106808
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.12115014587795803
  stderr: 0.00133378351365686
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.002756743934333117
  stderr: 0.005624672505064186
- name: spread_fit.maxwell.points
  value: 2.0
  stderr: 0.0
- name: spread_fit.maxwell.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.maxwell.limit
  value: .nan
  stderr: .nan
- name: spread_fit.maxwell.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.maxwell.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.maxwell.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.maxwell.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.maxwell.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.p_value
  value: .nan
  stderr: 0.0
