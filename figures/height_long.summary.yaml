target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+e2cd0f4de19b.src-c96f3bb9ac53678d
records_from:
- 0.1.0+d55532ec08bd.src-83bbb8e2e9998111
- 0.1.0+5efdf7f4c542.src-8ac7dcb6e0edaf40
- 0.1.0+edc15070fe5c.src-bb39925e383b3276
- 0.1.0+633c9c24a9ef.src-72a31a4f2deff86e
replicas: 216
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
  value: 0.9112303838416758
  stderr: 0.00037895336853960217
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9123595271955827
  stderr: 0.00029610054336709084
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5087937595274776
  stderr: 0.00006594637483193643
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.00879375952747763
  stderr: 0.00006594637483193643
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.1074559302806225
  stderr: 0.00002183957900011653
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8314443496214393
  stderr: 0.0010491299063568364
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08061761574074074
  stderr: 0.00002547584627290587
- name: sampled_collisions.main.lz_16.ratio_1
  value: 129600000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: -0.27695030378464025
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -1.2978457006680266
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.7995988334787026
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -1.4703623764233598
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.19917700029506694
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.2692819054325628
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 198.0594000627121
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7202597144906019
  stderr: 0.00028522735102953783
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7030233456201417
  stderr: 0.00022366474746640989
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5377595948913368
  stderr: 0.00007165728334574834
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.037759594891336845
  stderr: 0.00007165728334574834
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11099012308736708
  stderr: 0.000027186244176100482
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9760226249376873
  stderr: 0.001284037842661048
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.0841341049382716
  stderr: 0.00002779686220349542
- name: sampled_collisions.main.lz_16.ratio_5
  value: 129600000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: 0.8150788836259323
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.44269151755501923
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.601838580295709
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 1.481069969342647
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.028613801462254486
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -0.0626281483314133
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6046943795159135
  stderr: 0.0002739034832259147
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5796588440066455
  stderr: 0.00021507779635966483
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5719396368510418
  stderr: 0.00007238023040527485
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07193963685104177
  stderr: 0.00007238023040527485
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.1252529625313461
  stderr: 0.000035769253212883626
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.141942306035553
  stderr: 0.0016397276982406477
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08694372685185185
  stderr: 0.000024924005175143013
- name: sampled_collisions.main.lz_16.ratio_25
  value: 129600000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: -1.288408707360312
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -1.0396669954385862
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.18987438475494642
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.19784606238011512
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.46076159478419354
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.6673720266056978
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8989604482124073
  stderr: 0.00034699643197615355
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9066381067376801
  stderr: 0.0002168556059365754
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5253278563032594
  stderr: 0.00007558804899409552
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.0253278563032594
  stderr: 0.00007558804899409552
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12005597266940413
  stderr: 0.000029417894098203562
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9226544372665096
  stderr: 0.0014539350293814042
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08701543595679012
  stderr: 0.000019629272558423766
- name: sampled_collisions.main.lz_32.ratio_1
  value: 259200000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: 0.39377945598802233
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.5998250642369147
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.3423326136782174
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -1.9933979016145744
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.12034048010011167
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -0.2654617885260414
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 224.26701728809888
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8362094417665472
  stderr: 0.0003231751662727118
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8199837674387168
  stderr: 0.0002165345606457958
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5428494395182571
  stderr: 0.00007243281325682297
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04284943951825715
  stderr: 0.00007243281325682297
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11365654094447739
  stderr: 0.00003104802804669274
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0679215205882173
  stderr: 0.00171246297158022
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08818774691358025
  stderr: 0.000020081781067877713
- name: sampled_collisions.main.lz_32.ratio_5
  value: 259200000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: 0.7665989339448378
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 0.7080486941974756
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.5000215041787468
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.42541769062421997
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.2112126651406605
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.18674607306724272
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7883447793287534
  stderr: 0.00033995346824357514
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7598259296644455
  stderr: 0.00019468839839094717
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.564358622262321
  stderr: 0.00007677772117568146
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06435862226232103
  stderr: 0.00007677772117568146
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12401186283319575
  stderr: 0.000047585285417627046
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.21495362052842
  stderr: 0.0016895224893972583
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08934989583333333
  stderr: 0.00002150102726060309
- name: sampled_collisions.main.lz_32.ratio_25
  value: 259200000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: -1.6797291266755237
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -1.4452140395957491
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.45705330949541983
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.1380973210013735
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.4357516139052641
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.4518233697392695
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8741385266163402
  stderr: 0.00036353404970844547
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9177551291419397
  stderr: 0.00021474597040440765
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5562253919602099
  stderr: 0.00007117780982551225
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.056225391960209925
  stderr: 0.00007117780982551225
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17407554149175636
  stderr: 0.000046957851658643623
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6394778787686533
  stderr: 0.004657404733179801
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10042508294753086
  stderr: 0.000018011457947233
- name: sampled_collisions.main.lz_64.ratio_1
  value: 518400000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: -1.4118186013545575
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -1.4211797863880975
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -1.1511483451198627
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -0.8647141297523886
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.1492539632943326
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.09418935235995467
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 279.06790980187304
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8520766800094819
  stderr: 0.00033424008675902485
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8689134802259232
  stderr: 0.0002222387376576845
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5635875922475732
  stderr: 0.00007076216453669426
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06358759224757315
  stderr: 0.00007076216453669426
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.1609897861598383
  stderr: 0.000050932423218687315
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7539562598296707
  stderr: 0.004402816979122017
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09914976466049383
  stderr: 0.000016420434843969835
- name: sampled_collisions.main.lz_64.ratio_5
  value: 518400000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: -0.20554635863261578
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.39630964223438164
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 2.303974151305368
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.7847830860312794
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.04048148005125831
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.1922622669924036
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8247277200406082
  stderr: 0.00038974537604217476
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8193130098742162
  stderr: 0.00023777212949008757
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5738042719122601
  stderr: 0.0000713957277770427
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07380427191226013
  stderr: 0.0000713957277770427
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13557532196259872
  stderr: 0.00004627740103168689
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6830463540922125
  stderr: 0.003932567828278695
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09563797260802469
  stderr: 0.000018781070842915144
- name: sampled_collisions.main.lz_64.ratio_25
  value: 518400000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: 1.506548560035818
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 0.9658166899696937
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.4757208164015502
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.9484102090096743
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.8419632789655636
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 0.15810570218496947
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9507817325216383
  stderr: 0.0015953430699654275
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0881824240947042
  stderr: 0.0012552432175584973
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5634297711851678
  stderr: 0.00006287165462400808
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.0634297711851678
  stderr: 0.00006287165462400808
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3501495560555445
  stderr: 0.0004458244343823609
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.6085598201454205
  stderr: 0.03130418426678823
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14988457851080247
  stderr: 0.000031338888214013194
- name: sampled_collisions.main.lz_128.ratio_1
  value: 1036800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: -0.15892986562512512
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.2942218397069888
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -1.1202226112243303
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.10412741387037
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 1.4813423710707874
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.1702182359049128
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 119.59677601573175
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9722415359761931
  stderr: 0.0015883303184288195
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.093493367387817
  stderr: 0.0013139849307923248
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5676764164964064
  stderr: 0.00006075604803270813
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06767641649640643
  stderr: 0.00006075604803270813
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31230969202021996
  stderr: 0.0005333457360359047
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.128345833710278
  stderr: 0.02932506249784183
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14876240644290123
  stderr: 0.00003080451558728599
- name: sampled_collisions.main.lz_128.ratio_5
  value: 1036800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: 0.1887284106507797
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 0.06615024500677039
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -1.237872186713757
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.2648180304278006
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -0.6550580513347096
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 1.6641885579044025
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9294842528889765
  stderr: 0.0019274943828609826
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.050771641957466
  stderr: 0.001536342770407913
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5769247281482007
  stderr: 0.00008984309369412207
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07692472814820073
  stderr: 0.00008984309369412207
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.2020208905947559
  stderr: 0.000536357998372051
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.824747852739334
  stderr: 0.029636425976435635
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14238653356481482
  stderr: 0.00004493572252894793
- name: sampled_collisions.main.lz_128.ratio_25
  value: 1036800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -1.4926097854351768
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.5026821959826142
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.0917597014564521
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.5256849643089686
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 1.2156575304498682
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.35281590648482575
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.185349793065514
  stderr: 0.033910541020868254
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.525889662501518
  stderr: 0.03079200157331255
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5459924389845312
  stderr: 0.00004441955123331024
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.0459924389845312
  stderr: 0.00004441955123331024
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5228884219307731
  stderr: 0.0040054101190290506
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.3630222204400173
  stderr: 0.018613974854361635
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19573180362654322
  stderr: 0.00020217692163104295
- name: sampled_collisions.main.lz_256.ratio_1
  value: 2073600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: -0.5989455995099147
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: -0.3944299597948209
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.9772125133855927
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -0.6343622253695712
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -0.6673508432792405
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.40851946847774034
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 71.7863062264963
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.1484006858944946
  stderr: 0.037337596557870036
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.5235476410913367
  stderr: 0.03001053978195568
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5461976546895112
  stderr: 0.00004421755097572024
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.0461976546895112
  stderr: 0.00004421755097572024
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5190085178643918
  stderr: 0.0037788231401751893
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.3507887643474197
  stderr: 0.017676556810257704
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19553037133487655
  stderr: 0.00020573376767768603
- name: sampled_collisions.main.lz_256.ratio_5
  value: 2073600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: -0.9858402444144662
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -0.3890818279071008
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 1.5553752358986757
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.5151044204858497
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 0.17177386558764396
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.39759102586196593
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.025960116788963
  stderr: 0.05230915082532012
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.759429247832966
  stderr: 0.07076188400890597
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5515482729587203
  stderr: 0.00023875352332180976
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05154827295872033
  stderr: 0.00023875352332180976
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.36463782286789387
  stderr: 0.004992647961993054
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.4749175138657558
  stderr: 0.020718520646680876
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.2011549537037037
  stderr: 0.0003324496115776568
- name: sampled_collisions.main.lz_256.ratio_25
  value: 2073600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: -0.802062664988125
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -1.0456345389006207
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.885773766383841
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -1.6970101743183421
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: -0.004133597123296952
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.36808099283069096
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3065360043257622
  stderr: 0.00046757755896834963
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11061566888365393
  stderr: 0.0004857724615239287
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.049410806575731936
  stderr: 0.0005329713533049208
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.02129747963266182
  stderr: 0.002502069964418932
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.1593896762765512
  stderr: 0.06233916948752267
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.020109848539979047
  stderr: 0.0012388024624906018
  headline: true
- name: spread_fit.main.amplitude
  value: -28.453420658421383
  stderr: 1.372595714969516
- name: spread_fit.main.exponent
  value: 1.6586070950781389
  stderr: 0.01871684009546298
- name: spread_fit.main.chi2
  value: 16.11328037279355
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.00031699004562409517
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8701937510002498
  stderr: 0.0023098760483306765
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.47099134910986135
  stderr: 0.08558733960915718
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.8678363806559618
  stderr: 0.0834402272970895
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 7626.122764487997
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8665476005750747
  stderr: 0.000575693805013254
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -58.50633226545577
  stderr: 4.461721221946072
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.161360118342779
  stderr: 0.028655647745306823
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 8814.26222983759
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8439519169990424
  stderr: 0.0006964154045074644
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -73.316892423619
  stderr: 3.58134033134961
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.0650213933765538
  stderr: 0.018503294126861417
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 4088.3214601546424
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 0.0
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9760104622652479
  stderr: 0.00038912576158100257
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9738031167200338
  stderr: 0.000302154710220798
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5017700144372402
  stderr: 0.00007062622683965188
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0017700144372402304
  stderr: 0.00007062622683965188
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11311551401648906
  stderr: 0.00002559925521255734
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.715760908811332
  stderr: 0.0008578062039323203
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07762024691358024
  stderr: 0.000024044984154605272
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 129600000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: 0.5804278648047562
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.836266924821074
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 1.097469805562973
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -0.9179681972113799
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.606306192536123
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.52007335550481
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 118.7427524301316
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6961513283666643
  stderr: 0.0002960120237905755
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6675406376395474
  stderr: 0.0002276762057913997
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5751257462258538
  stderr: 0.00006747057943202949
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07512574622585377
  stderr: 0.00006747057943202949
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13045126503424878
  stderr: 0.000034485797373120825
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9455077394940546
  stderr: 0.0012032644835386027
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08338157407407408
  stderr: 0.000026064017922684702
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 129600000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: -1.2973094048973854
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.8644096949150899
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.09061313461494394
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.49176259977570835
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 1.1164224870089707
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.6492715168389636
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.993335746629981
  stderr: 0.000386737821210866
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9913580207552694
  stderr: 0.0002316041244143225
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5012526077297095
  stderr: 0.00009750456304968375
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0012526077297094762
  stderr: 0.00009750456304968375
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11443834628231231
  stderr: 0.000028601550798134898
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.682813784098953
  stderr: 0.0008565840999979899
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08166027391975308
  stderr: 0.00001592153402433133
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 259200000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -0.3265699284775313
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -1.0632391250731221
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -1.2391022542878782
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.6483521471880177
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.8439572744838089
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.4933315844026028
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 129.03286608868459
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9263242418296382
  stderr: 0.0003947784446624713
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9020480447199742
  stderr: 0.00023600068663733642
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5556999916000376
  stderr: 0.0000961566065676095
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05569999160003758
  stderr: 0.0000961566065676095
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14819364935166807
  stderr: 0.00005086403403521296
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8358546097790622
  stderr: 0.0011755764201486951
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08522136959876543
  stderr: 0.000019169162147228982
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 259200000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: -0.5334051037054766
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 0.3028935885525735
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 2.651164021472078
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.676500743039447
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.6149948624677264
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 1.0333324034665579
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9985896530698751
  stderr: 0.00037256766595370334
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9983682083400879
  stderr: 0.00017738772448708067
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5007559854035033
  stderr: 0.00011791680974180185
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0007559854035033009
  stderr: 0.00011791680974180185
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11526312814861915
  stderr: 0.00003388543686236592
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6643300827832755
  stderr: 0.0009142628983283281
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.0837274074074074
  stderr: 0.000012652116775983911
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 518400000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: -0.755672061388194
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.8501376245118679
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -0.8279062230115259
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.6555979213107161
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -0.8513761653996188
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 0.8407255474184067
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 120.58831253346482
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9936461992928263
  stderr: 0.00035734027289277065
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9856874396096651
  stderr: 0.00018408437647720742
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5311725719243255
  stderr: 0.00011939159367694628
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.031172571924325543
  stderr: 0.00011939159367694628
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.1606971056183142
  stderr: 0.00007335263879471642
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7123660529946092
  stderr: 0.0010962391728670312
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08600469328703704
  stderr: 0.000014087428121020693
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 518400000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 1.133378782802334
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -1.6068772192396412
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -1.3374947328289521
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.6015733822717706
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.06770861352519449
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.8635764636851129
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0001501571914133
  stderr: 0.00032617658119710337
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.999683508663096
  stderr: 0.000123367169389421
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5003016302786614
  stderr: 0.00015306543777809115
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.00030163027866136893
  stderr: 0.00015306543777809115
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11576330722770393
  stderr: 0.000036963072349912735
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6569264717955061
  stderr: 0.0010302713136807922
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08474575906635802
  stderr: 8.79937263904373e-6
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 1036800000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: 1.9945748570889532
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -0.11408181097605351
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: -0.27539426576826015
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.7975914621684616
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6892962205039007
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -1.2164572109987115
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 117.01425216378138
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9983071979438839
  stderr: 0.0004007647330693567
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9973327457866531
  stderr: 0.00013893365235827237
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5147748596622372
  stderr: 0.00016481389716100207
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014774859662237239
  stderr: 0.00016481389716100207
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.1678057668837074
  stderr: 0.00009476497936313309
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6734068602609518
  stderr: 0.0010070331489770421
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08615640046296297
  stderr: 8.958803593821634e-6
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 1036800000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: 0.3822453235314114
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -2.0349571914546893
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.523897381100814
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.38846643413495197
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.026467012362932793
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -0.8332735435283811
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27985913389858363
  stderr: 0.0004889191922542901
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06701150480034279
  stderr: 0.0005526446984501414
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.004943453777048856
  stderr: 0.0005162351560531983
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.0018429592475294188
  stderr: 0.0005167238463566233
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.00657649964183353
  stderr: 0.0005539677588999761
- name: spread_fit.elastic.amplitude
  value: -76.17107414565426
  stderr: 3.3463710802274913
- name: spread_fit.elastic.exponent
  value: 2.013441179427337
  stderr: 0.01627106648417397
- name: spread_fit.elastic.chi2
  value: 222.0388644778827
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 3.2483615898424113e-50
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0008404137622355
  stderr: 0.0004184647736994871
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -2.9860296817843137
  stderr: 0.8897616937370579
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.7274885933664983
  stderr: 0.11090704105229465
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.0019934552825020585
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.9643877807466753
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0080983755418451
  stderr: 0.00042217522816357614
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -75.39506747288263
  stderr: 2.1680733617923096
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9790657028116125
  stderr: 0.010705705005396094
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 429.4225268515453
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 2.1705771037232285e-95
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0008410278155422
  stderr: 0.0003659815901095477
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0002974849874442
  stderr: 0.0002293365446614828
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5000492858262642
  stderr: 0.00008590246854745018
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.00004928582626417821
  stderr: 0.00008590246854745018
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.1056273092550992
  stderr: 0.000027824843231384162
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6546656566086038
  stderr: 0.000843347152213469
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08281444058641975
  stderr: 0.00001825438118644604
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 259200000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: -1.039661904947429
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -0.8065108694790072
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.13371744119433507
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.36094230863143373
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -0.2901926279131623
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.7787465903112236
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.4337927512259494
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.000492771042431
  stderr: 0.0003907627653936239
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9998011007074554
  stderr: 0.0001336101732807254
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.4999134193402653
  stderr: 0.00015357429167710696
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.00008658065973471407
  stderr: 0.00015357429167710696
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.1035897506651018
  stderr: 0.0000367077817894796
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6550168702462924
  stderr: 0.001013717032434243
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08508204282407407
  stderr: 9.863117880617623e-6
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 1036800000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9369787459082846
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9537876798601878
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.8068349707531187
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 1.1549186884916407
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 1.075373507079098
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.2581613469384254
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 2.1786591230740986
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
  value: 1.060507808184089
  stderr: 0.0025462239455693084
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2279119684671713
  stderr: 0.0022775030878274065
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5724433853895037
  stderr: 0.0000750351010904533
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07244338538950368
  stderr: 0.0000750351010904533
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3149216622936414
  stderr: 0.0006408902434508186
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0018180136557613
  stderr: 0.0025939066160204347
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14694124807098766
  stderr: 0.00003790425481985913
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 518400000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: 1.5207414636807823
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 0.488235433744962
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.2359426947307774
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -0.025259267798879867
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -0.5832649263769139
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 1.3311938431347874
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 135.5086831725312
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9712130586150918
  stderr: 0.003625766468390197
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1282823740636858
  stderr: 0.003179464531768223
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5840085468731049
  stderr: 0.00010925700433637559
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08400854687310488
  stderr: 0.00010925700433637559
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17668589111084665
  stderr: 0.0005446191414918793
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9573374618811032
  stderr: 0.002409726792320771
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14475944444444444
  stderr: 0.00007608458061908222
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 518400000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: 0.7171065425450204
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.938295646125915
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.9479755224778628
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -0.5653608174005788
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.5316892446246365
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -0.67999485539929
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.0892947495689973
  stderr: 0.004430512257549149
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
  value: 1.0061471335321195
  stderr: 0.0013072172866166246
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0872482491528452
  stderr: 0.0006514816737235859
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.557957644351352
  stderr: 0.00006848202261542407
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05795764435135198
  stderr: 0.00006848202261542407
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35524010191922845
  stderr: 0.0003016339332147717
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.628383969923814
  stderr: 0.2215149679972705
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15637143518518518
  stderr: 0.000054743680868928824
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 2073600000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: 2.241339215016658
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: 0.24516352398259797
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 1.6865851438367785
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.04436235494821562
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.09943717982855903
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -0.7154093019085046
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 150.06357654495133
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9858585156883292
  stderr: 0.0013091390091468248
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0289824941264376
  stderr: 0.0009515760791746444
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5707328690388348
  stderr: 0.00007669795246000965
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.0707328690388348
  stderr: 0.00007669795246000965
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23448045802907633
  stderr: 0.00043737377615042216
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 44.10039458770865
  stderr: 0.28007837656097995
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.1484796479552469
  stderr: 0.00006101338340770711
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 2073600000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: 0.35590209940371254
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 2.2591345992166616
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.6602040983278051
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -2.18104936421622
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -0.32377711010844606
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14003903073427035
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.020288617843790324
  stderr: 0.001850043777779126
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
  value: 0.9091923189497529
  stderr: 0.0003223667617326631
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9211436347019292
  stderr: 0.00021162420966747798
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5245018569012189
  stderr: 0.00006861763268612113
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024501856901218866
  stderr: 0.00006861763268612113
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12568079984533012
  stderr: 0.000029836054774447145
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8768186698414173
  stderr: 0.0014313659352764804
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08870354166666666
  stderr: 0.000018875285839061315
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 259200000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: -1.039151539022607
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -1.6270779800477404
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.3510293386173189
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -1.0880894440209568
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.6115519517128024
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: -0.6219769646773946
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 211.5189980952594
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7894293237189789
  stderr: 0.00030718220540623697
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7563824222624821
  stderr: 0.00019342058806753168
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.566921718733299
  stderr: 0.00007313654925963525
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.066921718733299
  stderr: 0.00007313654925963525
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.1179788238756268
  stderr: 0.000048764304839052244
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.169361763703013
  stderr: 0.0019106449150063677
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09029082175925926
  stderr: 0.00002018347886625038
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 259200000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: 1.850134838723408
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 1.5954695057810093
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: -1.2665213557487023
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 1.0797228804703065
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.2753600223572882
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -0.6363610283618465
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9436476098671204
  stderr: 0.0013482843278805612
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0807380567541296
  stderr: 0.0010350618655601957
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5602815011814841
  stderr: 0.0000624126129855856
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06028150118148412
  stderr: 0.0000624126129855856
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3659530018579251
  stderr: 0.000431280092639485
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.5850253457453
  stderr: 0.03308648782567444
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15191636959876542
  stderr: 0.000031627822839025995
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 1036800000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: -0.12133887648919317
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -0.574498536603588
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.20700638694906903
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 1.0297575532365608
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 1.0109206162022606
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.12297314506519581
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 131.4023711524789
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9411470671136838
  stderr: 0.0018016442649422153
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.053774025767403
  stderr: 0.0014790856832310152
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5761624455907338
  stderr: 0.00009259580876247176
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07616244559073382
  stderr: 0.00009259580876247176
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20828219202938097
  stderr: 0.0004950232081755738
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.024017240885288
  stderr: 0.029452441880924135
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14288766493055555
  stderr: 0.00004176759228813861
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 1036800000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: -1.6924004732224904
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -1.598946783305601
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -0.11474437239486437
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -0.43791759293236027
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 0.77455764043552
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.16098375906651605
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11976299523077405
  stderr: 0.0004452878129796987
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.0025005427534365854
  stderr: 0.0022502872452661487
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
