target: height
quality: paper
seed: 14080827334227581564
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=14080827334227581564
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
  lx: 48.0
statistics:
- name: cooling_gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
  headline: true
- name: centre_gamma.main.lz_16.ratio_1
  value: 0.9116653516233302
  stderr: 0.0016599406674165733
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.912260160328013
  stderr: 0.0013960097009278307
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5088384865430741
  stderr: 0.0004540362796975155
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008838486543074064
  stderr: 0.0004540362796975155
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10774163914278052
  stderr: 0.00010912839791363321
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.824462693105962
  stderr: 0.00836662593729152
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08065375
  stderr: 0.00020666708669312155
- name: sampled_collisions.main.lz_16.ratio_1
  value: 2400000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: 0.9069053952222953
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 1.1893865511596404
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.2720116523993301
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 1.057293579634872
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -1.4242913371566837
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 0.1623249117295666
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 40.135519790199616
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7180754853461881
  stderr: 0.0016342881472934255
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7016816053522938
  stderr: 0.001331882105815385
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5373655358996067
  stderr: 0.0005971140262646196
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03736553589960667
  stderr: 0.0005971140262646196
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11101076683579578
  stderr: 0.00014399982691323582
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9798885166151731
  stderr: 0.010543532324881028
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08439875
  stderr: 0.0001750462571140258
- name: sampled_collisions.main.lz_16.ratio_5
  value: 2400000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: 2.130524067433549
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 1.6634604087015987
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.11856129728931865
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.5210946630994204
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.15785755867065238
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.9851332358230267
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6097113302956418
  stderr: 0.0020308508914757585
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5827424405052255
  stderr: 0.001460794037832037
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.571897800603088
  stderr: 0.0005076181516117205
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07189780060308804
  stderr: 0.0005076181516117205
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12579491545189023
  stderr: 0.00025915785457199486
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1672800398849281
  stderr: 0.009894825954780662
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08681
  stderr: 0.0001788295277631745
- name: sampled_collisions.main.lz_16.ratio_25
  value: 2400000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: -0.338799981736215
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.0022469976034598235
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.07244549288994873
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -1.8416377957003027
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.0223925123138964
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.25289012521800447
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8955701146648624
  stderr: 0.00346213387327984
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9044783894207048
  stderr: 0.00230154010006911
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5244980401524508
  stderr: 0.0005584619463806089
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02449804015245083
  stderr: 0.0005584619463806089
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.1202400749586475
  stderr: 0.0002506145342613619
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9390952870333422
  stderr: 0.008807381776056363
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08734375
  stderr: 0.00010680194329970122
- name: sampled_collisions.main.lz_32.ratio_1
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: 0.16282896247630035
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 1.003051531196505
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.08493014303253021
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.9013339313165815
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 1.3116360997312588
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 0.514164334637251
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 31.59386973916871
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8361242640266999
  stderr: 0.0018100936352721823
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8192528817410133
  stderr: 0.001995773198667978
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5427877694274772
  stderr: 0.0003023535165701173
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042787769427477196
  stderr: 0.0003023535165701173
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11361456050901284
  stderr: 0.000218321501869094
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.085585364209772
  stderr: 0.011626933250366837
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08783583333333334
  stderr: 0.0001669554442669372
- name: sampled_collisions.main.lz_32.ratio_5
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: -0.714404934478637
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.8562888669485342
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.2069242001879355
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.3893246357669869
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.63361382822242
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.2401556749654492
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7847181245944947
  stderr: 0.002443923671442858
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7575229179272567
  stderr: 0.0019920671024096894
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5630874449915908
  stderr: 0.00041779607239455526
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.0630874449915908
  stderr: 0.00041779607239455526
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12406054096984821
  stderr: 0.00034412584322543406
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2107045263484606
  stderr: 0.011775721903310615
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08936041666666666
  stderr: 0.00015677504377882294
- name: sampled_collisions.main.lz_32.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: -0.9046164062383542
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.27928857706778176
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -1.2169256021799146
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.3322642894367778
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -1.0214746253607767
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 0.17691223117873925
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8724859685290598
  stderr: 0.0022669553882622416
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9182521324932854
  stderr: 0.0012707843747113729
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5562079462996846
  stderr: 0.0005200733231246461
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05620794629968462
  stderr: 0.0005200733231246461
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17393511690087188
  stderr: 0.00039076596689071414
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6705397944840192
  stderr: 0.03131977894286458
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10061645833333334
  stderr: 0.00010029642120475427
- name: sampled_collisions.main.lz_64.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: 1.347084167233114
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 1.962564323676168
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 1.5188234039666018
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 0.664832399697734
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.12649980110413203
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -2.6185706951541303
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 53.274794816798305
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8528306796429077
  stderr: 0.0025353623435020066
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8704427109606487
  stderr: 0.0016217349346342226
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.563495054652811
  stderr: 0.0004948006219002202
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06349505465281102
  stderr: 0.0004948006219002202
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.1622086571426443
  stderr: 0.00036669461641188235
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.752262428622601
  stderr: 0.039658406927993495
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09920614583333333
  stderr: 0.00014251841326373574
- name: sampled_collisions.main.lz_64.ratio_5
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: -1.1293275390778055
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -1.377549110616869
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -1.496362667764423
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -1.6998364187608044
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.9280541580082573
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 0.339380339353647
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8252010489518442
  stderr: 0.0028716541463152385
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8189774452714479
  stderr: 0.0017022817028822888
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5740065428696104
  stderr: 0.00036442311935006206
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07400654286961039
  stderr: 0.00036442311935006206
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1359395019789674
  stderr: 0.00034222232002507837
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6886701394279238
  stderr: 0.030815727319636214
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09553979166666667
  stderr: 0.00010957333868658892
- name: sampled_collisions.main.lz_64.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: -0.146236699621083
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -0.38374298941827967
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -0.18238289390478538
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -1.4092556568431929
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -0.11337318388054408
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.9706716692508863
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.95630979577409
  stderr: 0.012686860886080984
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0954468178081898
  stderr: 0.010152021903164388
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5637496279228614
  stderr: 0.00044902427200107673
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06374962792286143
  stderr: 0.00044902427200107673
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.34273172579226685
  stderr: 0.0035655768938363227
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.724556107696224
  stderr: 0.23057505818183407
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.1494078125
  stderr: 0.00017150028808622279
- name: sampled_collisions.main.lz_128.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: 0.46658475887932854
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.5232970346095603
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.030425557365348067
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -0.839484395503742
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -0.18704240085606294
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 1.0591005620248253
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 20.364036243701356
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9560132972390584
  stderr: 0.010646683713863537
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0927456651889633
  stderr: 0.007245576039530886
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5678930170510562
  stderr: 0.00042886000679194085
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06789301705105621
  stderr: 0.00042886000679194085
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3034724238261823
  stderr: 0.0038661846871829806
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.098864434211741
  stderr: 0.23127331201319923
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14895901041666668
  stderr: 0.00016848896509417746
- name: sampled_collisions.main.lz_128.ratio_5
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: -1.8969888806993123
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.7897523596091276
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -1.0953963095369257
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.19309800957084852
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.8441743842188312
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 1.4162285350026314
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9044968926569021
  stderr: 0.011792800747559961
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0256263775749217
  stderr: 0.009815299791171786
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5759098279047363
  stderr: 0.0008353447126501991
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07590982790473633
  stderr: 0.0008353447126501991
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20214530069521594
  stderr: 0.004744499601192007
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.808855453317113
  stderr: 0.24522267458643196
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.1426646875
  stderr: 0.00038884878668481144
- name: sampled_collisions.main.lz_128.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: 2.5690947012523657
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 1.979639597361372
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 1.6546362924761715
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 1.350760496812058
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -0.34204165661202285
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -1.8752705990171483
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30195402132768834
  stderr: 0.0026229293476476376
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11085199007036761
  stderr: 0.004237821830651969
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04728491957721559
  stderr: 0.0036586178084654745
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.05181290311718789
  stderr: 0.01732127560586755
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.020571689974098806
  stderr: 0.009109598350023685
  headline: true
- name: spread_fit.main.amplitude
  value: -27.762297955712395
  stderr: 10.832594982388844
- name: spread_fit.main.exponent
  value: 1.6560470203178703
  stderr: 0.15102308756667093
- name: spread_fit.main.chi2
  value: 1.9005535944947276
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.1680163672910595
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8683073803565013
  stderr: 0.012402005245751913
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.9583420542783494
  stderr: 1.566656100361157
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.1140077360585647
  stderr: 0.6871201791100899
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 52.89300039150232
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 3.5222252290633633e-13
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8671852345293463
  stderr: 0.004086128549963284
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -67.35526296757897
  stderr: 32.80645653847867
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.205060353259381
  stderr: 0.18407818430077622
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 80.89236282648326
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 2.3835305046311625e-19
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8488822362321322
  stderr: 0.005618363386274492
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -41.64467455399959
  stderr: 13.287832077870947
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 1.861191962202041
  stderr: 0.12230738067293445
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 30.61944638164037
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 3.1393143771730307e-8
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9770913493937539
  stderr: 0.0025372601659367023
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9731149184556547
  stderr: 0.0019264384395227658
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.502090177013505
  stderr: 0.00047687676771099194
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0020901770135050013
  stderr: 0.00047687676771099194
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11296791322546296
  stderr: 0.0002044551542007177
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.717592882178975
  stderr: 0.006966108253500775
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07736625
  stderr: 0.00019356161690024454
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 2400000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: 0.5087007879421557
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 0.5148647644693085
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.8002476918990573
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.5916916010963451
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.645406120227335
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -0.41638616407216184
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 21.81782436796043
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_5
  value: 0.8028024927345472
  stderr: 0.0019048900444137379
- name: bulk_gamma.elastic.lz_16.ratio_5
  value: 0.7825362754385803
  stderr: 0.0014171013713328252
- name: heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: 0.5361131115559814
  stderr: 0.0004463816291284303
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_5
  value: 0.0361131115559814
  stderr: 0.0004463816291284303
- name: peak_area_fraction.elastic.lz_16.ratio_5
  value: 0.11749461466249937
  stderr: 0.00028379872460225156
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: 0.8199315635703368
  stderr: 0.008058847465177111
- name: recollision_fraction.elastic.lz_16.ratio_5
  value: 0.08129166666666666
  stderr: 0.0001551385282995909
- name: sampled_collisions.elastic.lz_16.ratio_5
  value: 2400000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_5
  value: -0.3965722050991957
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_5
  value: -1.136733911641311
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: -0.6410383225346441
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_5
  value: 0.14449299419165365
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: -0.17347147800875806
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_5
  value: 1.558557549113864
  stderr: 1.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6937059144878965
  stderr: 0.002086739100641687
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6659469241888489
  stderr: 0.001589803134523407
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5746385423968324
  stderr: 0.0005230695265284313
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07463854239683243
  stderr: 0.0005230695265284313
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13056300278059574
  stderr: 0.0001893936982723467
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.938186238985482
  stderr: 0.008259084752278045
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08362125
  stderr: 0.00018964217646028162
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 2400000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: 0.8313788042302335
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 2.185768715650783
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.7266350553249364
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.15612314221814064
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.5632018404436235
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 0.05464562709027852
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9950339378227894
  stderr: 0.0018070618435632481
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9938342543788397
  stderr: 0.0014351755591002482
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5012596129520931
  stderr: 0.00028850855925366447
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.001259612952093092
  stderr: 0.00028850855925366447
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11439121131416427
  stderr: 0.0001724620427502165
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6679843712967979
  stderr: 0.003700789485988035
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.081778125
  stderr: 0.00008948358464710885
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -0.5337247313017839
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 0.6901411291555105
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.618198455159466
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.19025006076090223
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 1.6676475115333314
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -1.4961582057468754
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 19.263375465810046
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_5
  value: 0.954842689753292
  stderr: 0.002166549160243611
- name: bulk_gamma.elastic.lz_32.ratio_5
  value: 0.9386608005352136
  stderr: 0.0019582516428239315
- name: heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 0.5275097454418561
  stderr: 0.0005738896527030248
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_5
  value: 0.027509745441856137
  stderr: 0.0005738896527030248
- name: peak_area_fraction.elastic.lz_32.ratio_5
  value: 0.12278357039342788
  stderr: 0.00020400426570850886
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 0.757003727110628
  stderr: 0.008369236351829568
- name: recollision_fraction.elastic.lz_32.ratio_5
  value: 0.08365958333333333
  stderr: 0.00013160155738974904
- name: sampled_collisions.elastic.lz_32.ratio_5
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_5
  value: 1.4523401833932854
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_5
  value: 1.2090862917407244
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 0.8075957083067944
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_5
  value: 0.27953876681739576
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: -0.5641173091926253
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_5
  value: 0.30149554471865386
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9191499091248195
  stderr: 0.002711536255323537
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9002698093248356
  stderr: 0.0010279838526929825
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5559952572383845
  stderr: 0.0007047358798661686
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.0559952572383845
  stderr: 0.0007047358798661686
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14858564083876738
  stderr: 0.000431325720079617
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8342688371989703
  stderr: 0.00837420703175922
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08549416666666666
  stderr: 0.00011765946625750093
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: -1.2408849786146632
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -3.449980917900653
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.41757296375015457
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.1814070931292611
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -0.8676282260468697
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -0.19349451371545753
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 1.000522550191512
  stderr: 0.002554875082171838
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9979900636485992
  stderr: 0.0015800944760260304
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5005518315281148
  stderr: 0.0004856982955000089
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0005518315281147768
  stderr: 0.0004856982955000089
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11531867111823818
  stderr: 0.0003225277289134642
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6725973633114593
  stderr: 0.008276378220217167
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.083619375
  stderr: 0.00013071428368136872
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: 0.24785055055584382
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 0.6060635868663403
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -1.7113583336217228
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -0.2620111686849328
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.5153507820030779
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -1.413264093934579
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 19.80615365289839
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_5
  value: 0.9985357856577859
  stderr: 0.0030395357985564487
- name: bulk_gamma.elastic.lz_64.ratio_5
  value: 0.9900373341063269
  stderr: 0.001556107326985829
- name: heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.5158146640032557
  stderr: 0.0009573290086190868
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_5
  value: 0.015814664003255707
  stderr: 0.0009573290086190868
- name: peak_area_fraction.elastic.lz_64.ratio_5
  value: 0.12729862331812983
  stderr: 0.00028655614023413446
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: 0.6782746461990324
  stderr: 0.007674436041142909
- name: recollision_fraction.elastic.lz_64.ratio_5
  value: 0.08484135416666666
  stderr: 0.00008808090487953759
- name: sampled_collisions.elastic.lz_64.ratio_5
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_5
  value: -0.3411383683678188
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_5
  value: 0.2618572717178723
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 1.0618339256592597
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_5
  value: -1.6823460772640135
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: -0.44093591241795455
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_5
  value: 2.74047817426788
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9939119333403561
  stderr: 0.0028479328187401938
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.985777293061113
  stderr: 0.0011445404018865094
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5311417607417174
  stderr: 0.0010758451362920453
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.031141760741717373
  stderr: 0.0010758451362920453
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16088717922948917
  stderr: 0.0006344056845222738
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7032530287827805
  stderr: 0.00963262734371239
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08609864583333333
  stderr: 0.0000917798819476473
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 0.1988814768096419
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.47841347965174646
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.16370563599652668
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.5871265885390615
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.6061439013699286
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: 0.266501299326975
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2833854349058573
  stderr: 0.0032851437143291036
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.07588402869796984
  stderr: 0.0032585121405936477
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.006610616851155937
  stderr: 0.003825978048232899
- name: spread_fit.elastic.points
  value: 2.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: .nan
  stderr: .nan
- name: spread_fit.elastic.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.elastic.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.elastic.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0029414456180175
  stderr: 0.005799207366054249
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -2.952244385721194
  stderr: 7.122771375506811
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.7088746727646666
  stderr: 0.9366781691942144
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 2.109174120371695e-27
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.limit
  value: 1.016155884489098
  stderr: 0.006475576261138374
- name: centre_gamma_fit.elastic.ratio_5.amplitude
  value: -31.2810969343346
  stderr: 11.076486528031495
- name: centre_gamma_fit.elastic.ratio_5.exponent
  value: 1.7989755621357222
  stderr: 0.13740721104655504
- name: centre_gamma_fit.elastic.ratio_5.chi2
  value: 9.938491044595971e-28
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_16.ratio_1
  value: 1.0017126370123703
  stderr: 0.0018615242060109713
- name: bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: 1.0005344800379574
  stderr: 0.001538575126722695
- name: heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: 0.4997820008969234
  stderr: 0.0004801754005311939
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_16.ratio_1
  value: -0.00021799910307662707
  stderr: 0.0004801754005311939
- name: peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.10858126296434815
  stderr: 0.00015703989073794771
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: 0.6513868917335879
  stderr: 0.005987227196050669
- name: recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.07952958333333333
  stderr: 0.00018248588859700094
- name: sampled_collisions.elastic_maxwell.lz_16.ratio_1
  value: 2400000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_16.ratio_1
  value: -0.025901032779601443
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.3131707533417831
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: -0.05344872032028656
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.3135974006454192
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: -1.5776225825339627
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.8153369605428983
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_16.ratio_1
  value: 2.604165882767867
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.0014338919400758
  stderr: 0.002403753144155667
- name: bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.0003106103706487
  stderr: 0.0008223283257306971
- name: heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: 0.5006900500032946
  stderr: 0.0007731256683218393
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_64.ratio_1
  value: 0.0006900500032945844
  stderr: 0.0007731256683218393
- name: peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.10415025181619836
  stderr: 0.00017964288444885653
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: 0.642991657422037
  stderr: 0.008420653687956572
- name: recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.084325625
  stderr: 0.0000730531064756369
- name: sampled_collisions.elastic_maxwell.lz_64.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_64.ratio_1
  value: -2.460059664100845
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: -1.31062858105989
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: -0.769836588351866
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.2830589277613614
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: -0.19549684676475712
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.2875414051563302
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_64.ratio_1
  value: 3.367227769161887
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
