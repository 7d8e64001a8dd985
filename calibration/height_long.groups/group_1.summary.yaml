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
  value: 0.9118646447167207
  stderr: 0.0009134860476185133
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9127856873752672
  stderr: 0.0007578904393830508
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5092253021757922
  stderr: 0.00018763976596186907
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.009225302175792205
  stderr: 0.00018763976596186907
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10743921624074362
  stderr: 0.0000649325864341607
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8361150564179257
  stderr: 0.004663110636226176
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08052972222222222
  stderr: 0.00007329225552817078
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
  value: 2.083885512851151
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 0.7033339350466874
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.7878141907545904
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.4676701304365847
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.18216049960631162
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -1.6395562598700821
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 96.33663551968783
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7189721374937317
  stderr: 0.0008546689368809985
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7018963265773792
  stderr: 0.0006640016420370053
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5371769557165271
  stderr: 0.00023580775872134626
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03717695571652713
  stderr: 0.00023580775872134626
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11098348502895035
  stderr: 0.00010183645196000645
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9679552637455056
  stderr: 0.004733749632283617
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08412898148148149
  stderr: 0.00009167311711201295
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
  value: -1.1650907070807293
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -1.3268136243075117
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -0.5105619453737893
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.47767399733449084
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -2.7669179354131157
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -1.1139898226201546
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6045843067384931
  stderr: 0.0007791121757901124
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.579364410945067
  stderr: 0.000569375966708093
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5723373640772967
  stderr: 0.0001765705474952444
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07233736407729674
  stderr: 0.0001765705474952444
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12536756397174337
  stderr: 0.00011811530304461274
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1408304727544072
  stderr: 0.005347468233249354
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.0868924074074074
  stderr: 0.0001134473524735802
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
  value: 0.30110991954425864
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.3213634615619512
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.22112370224422415
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.3136550770808108
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 0.011549813725135456
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.331957997971415
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.899542324667088
  stderr: 0.001449529695407713
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9062798356162558
  stderr: 0.000835888711168622
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5253543685183688
  stderr: 0.0002861894709717305
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02535436851836881
  stderr: 0.0002861894709717305
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12008065141273912
  stderr: 0.00008292029615859691
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9224311857209803
  stderr: 0.005617061546345993
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08701472222222222
  stderr: 0.00006658525802895759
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
  value: -0.03327990690179357
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.1990922825449949
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.11761156861054083
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.3733423457133642
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.12198809033055577
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.2844377507721083
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 71.3875024953543
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8356596652186673
  stderr: 0.0009630138310360358
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8197159375259652
  stderr: 0.000568861094818954
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5429315187628341
  stderr: 0.00027172748374010373
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042931518762834076
  stderr: 0.00027172748374010373
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11372246184468218
  stderr: 0.00009884122397056232
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0665402990793396
  stderr: 0.006107349548310571
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08822092592592592
  stderr: 0.0000853829079069119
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
  value: -0.5864012648436218
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 1.2658748703585387
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.16601614572858187
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -1.107648955216145
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -0.570409118274989
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.4224669507009943
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7867420526415388
  stderr: 0.0014531383185921556
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7591574448776378
  stderr: 0.0009065173355573213
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5640757485864792
  stderr: 0.0002689158481489801
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06407574858647924
  stderr: 0.0002689158481489801
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12414334343105285
  stderr: 0.00016607505793080754
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.219509557438787
  stderr: 0.005252535427193472
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08943625
  stderr: 0.00007389371851383898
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
  value: -0.35042432736186035
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.1838818030749653
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.37889260524188906
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.29037172571547487
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -1.2018508559113903
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 1.050514729220949
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8752477091282161
  stderr: 0.0008886588313970774
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9168581705317941
  stderr: 0.0006017334809304447
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5558780834448155
  stderr: 0.0002056480013792359
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.055878083444815485
  stderr: 0.0002056480013792359
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17430410783490602
  stderr: 0.00013846350341752554
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6449088980065054
  stderr: 0.01629890285553968
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10042585648148149
  stderr: 0.00007299376932128716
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
  value: -0.6905286381142376
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -1.7899284794303956
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.26213038130104177
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -1.7052456145669985
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -1.6554287018098848
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.27009526982717
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 133.24624007997622
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8518941513424361
  stderr: 0.001036128979304009
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.868115904115865
  stderr: 0.0007606769236455439
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.563333551453607
  stderr: 0.00027854047580060787
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06333355145360697
  stderr: 0.00027854047580060787
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16081513356796945
  stderr: 0.00014480401320424055
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.772513305945925
  stderr: 0.011200975176319822
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.099153125
  stderr: 0.00006211783349642645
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
  value: 0.6476732159160471
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.5270332128063512
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.8247196029449345
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.2875470510269713
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.019107731317031734
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.5501920965798488
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.824215981487677
  stderr: 0.0008427858532476779
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8195295823873534
  stderr: 0.0007930569570038463
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5732654249135143
  stderr: 0.0002966822364382272
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07326542491351429
  stderr: 0.0002966822364382272
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13573859560788368
  stderr: 0.00014562837595677962
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.687664111050269
  stderr: 0.015120460029729593
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09560430555555556
  stderr: 0.000049770134746011745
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
  value: -1.256458050917815
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -0.7233318003536118
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.4704405032865481
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.18565500789604183
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -0.2826715711821823
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.3920903278172232
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9554071460453515
  stderr: 0.004588913460765037
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.089411012664573
  stderr: 0.0037082941533120944
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5635894220130843
  stderr: 0.0002110309718648779
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06358942201308426
  stderr: 0.0002110309718648779
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3503310214414686
  stderr: 0.001455259795452266
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.652163211424804
  stderr: 0.11902644738044764
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.1497527662037037
  stderr: 0.00009269385704575954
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
  value: -0.8517216812461198
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.03369501625838978
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.3229057467624962
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -0.49154367724719417
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -0.5282131617706748
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.05869440881613891
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 39.720786623345816
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9829542818784156
  stderr: 0.004922515731538735
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0975179415729506
  stderr: 0.00469984803573107
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5678950729755731
  stderr: 0.0002551119985827254
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06789507297557307
  stderr: 0.0002551119985827254
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3121631543757703
  stderr: 0.002125306302293381
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.128015013421071
  stderr: 0.0982052539528746
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14864078703703704
  stderr: 0.00008962945713665454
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
  value: -0.8284193033611094
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.7236218816949122
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -1.58276503206637
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.5158532841711699
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.20730280684918354
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.881634536587737
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9273854774047695
  stderr: 0.008059237800094673
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0501786736055811
  stderr: 0.0057776171848797795
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5770835051056409
  stderr: 0.0003834984550370024
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07708350510564088
  stderr: 0.0003834984550370024
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.19909229872573095
  stderr: 0.002176411743440932
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.72257164285718
  stderr: 0.1104580210362085
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14242375
  stderr: 0.0001410359192358666
- name: sampled_collisions.main.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -0.6456339293884865
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -1.3732391211408084
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.22182582435002296
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -1.0249128818217625
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 3.432470531536835
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.26682394595854636
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.143298971699212
  stderr: 0.14747211345709244
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.587803490668954
  stderr: 0.08708503067823552
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.545985766022271
  stderr: 0.00012572791011423724
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.045985766022271
  stderr: 0.00012572791011423724
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5213025918600732
  stderr: 0.007793629350682152
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.3772772319663704
  stderr: 0.0750629924705762
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19526518518518518
  stderr: 0.0006809492894350113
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
  value: 1.2841751340819918
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 0.6237957442114522
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 1.188156997914225
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -0.9265373008123298
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 1.8021933309250697
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: 0.5545069129956692
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 26.849317599851982
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.0934762842411434
  stderr: 0.10636664937834157
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.4557186883275604
  stderr: 0.1010218806051559
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5462100312816677
  stderr: 0.00019958548233220148
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.046210031281667674
  stderr: 0.00019958548233220148
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5261665824322191
  stderr: 0.015549340980216129
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.377326883989814
  stderr: 0.06701286770059578
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19547336805555557
  stderr: 0.0007333187292846837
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
  value: -1.2124836058388588
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -0.016470354923644515
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.9421273066246814
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.18490279169692556
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.8214159460100321
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.6162221981758926
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.2194269609886503
  stderr: 0.10309699472974969
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.8104944957067817
  stderr: 0.17663273360286194
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5510611261058747
  stderr: 0.0008880561136306198
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.051061126105874655
  stderr: 0.0008880561136306198
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3806148044481629
  stderr: 0.018548676153390807
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.5212312119557105
  stderr: 0.07403316757419422
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.19992337962962964
  stderr: 0.0013396579821841209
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
  value: -1.3629806961695892
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -1.7768019687062155
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.26610000044008075
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: 0.4821705687839038
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 0.5482278235587382
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.5184603932482609
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3072803379782276
  stderr: 0.0012006134022482407
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.1128002720255491
  stderr: 0.002052497822369031
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.05103172764053909
  stderr: 0.0012247458973413366
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.028021668640581976
  stderr: 0.009274127488279714
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: 0.07612798928943842
  stderr: 0.1799361402548348
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.022242961236735914
  stderr: 0.003852236288505096
  headline: true
- name: spread_fit.main.amplitude
  value: -27.95956290235864
  stderr: 5.078300113900028
- name: spread_fit.main.exponent
  value: 1.6540126635473835
  stderr: 0.06988025993725995
- name: spread_fit.main.chi2
  value: 0.31690416010759004
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.5734740982221435
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8733586903772336
  stderr: 0.0045337587984975326
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 1.0248553047259983
  stderr: 0.7837786081338527
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.1775913716741806
  stderr: 0.3146455231733998
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 610.5206172636532
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 2.673821537049924e-133
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8679619459409578
  stderr: 0.0018312995403327826
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -49.90385019433625
  stderr: 10.974328929953154
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.097442402003426
  stderr: 0.08295207839404517
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 1067.213476422718
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 1.8094145922366095e-232
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8345066900006286
  stderr: 0.001661133809479356
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -120.47624434111725
  stderr: 24.066161802901703
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.2583597542299327
  stderr: 0.07420894869576805
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 535.4481694899846
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 1.8436621152274457e-118
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9714529308882838
  stderr: 0.0014512351267665002
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9712727487980645
  stderr: 0.0010024422551643132
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5016988772698812
  stderr: 0.0002799735642805957
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0016988772698811605
  stderr: 0.0002799735642805957
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.1130660099130338
  stderr: 0.00007730401647514798
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7133904549822976
  stderr: 0.003279613475276322
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07769675925925926
  stderr: 0.0000784336807107109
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
  value: 1.3740403117351256
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 0.8377681276773312
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.36888721323271567
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.582867418919172
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.9584437859883311
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.019250090961920263
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 36.39110914087708
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6967471250000163
  stderr: 0.0010321858734031368
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6669829890443149
  stderr: 0.0009410353544059971
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5749603535403424
  stderr: 0.00022210038839285345
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07496035354034236
  stderr: 0.00022210038839285345
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13044332085097063
  stderr: 0.00015234119318569973
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9426644983857887
  stderr: 0.003963864946317921
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08341425925925926
  stderr: 0.0000934067582160547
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
  value: -1.2235055826647407
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -1.031416110267882
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.2524075731450547
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.7576758656565397
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.39397493180020093
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 0.8024013011064255
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9929645540693541
  stderr: 0.0016235845236280285
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9906515950246496
  stderr: 0.0008770907092310553
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5014604998104689
  stderr: 0.0003070371108797256
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0014604998104689182
  stderr: 0.0003070371108797256
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11452260150749884
  stderr: 0.00010284523919697243
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6832942985092375
  stderr: 0.002776318025545279
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08167777777777778
  stderr: 0.000046299569601058735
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
  value: -0.37203203945834806
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 0.07037488870007022
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.48620779671750225
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -1.0617597198008126
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -2.1987168146377614
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -0.10533022112913623
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 35.587618526301505
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.929712894462632
  stderr: 0.0016827187330685403
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9034071952659767
  stderr: 0.0010100364745467205
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5562493786838523
  stderr: 0.0002866571367447427
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05624937868385227
  stderr: 0.0002866571367447427
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.1481269791883041
  stderr: 0.00018283085137497763
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8374598552514311
  stderr: 0.003918060765847344
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08519092592592592
  stderr: 0.00008000456393824115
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
  value: -0.607481488058602
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 0.2084199568721587
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.01620568361908601
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.2166106262035006
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.9682425998448725
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -0.268121580646808
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.998211054232906
  stderr: 0.0010926803976024821
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9978530994886587
  stderr: 0.0005770166852890679
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5001743944137643
  stderr: 0.0003650816547836346
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.00017439441376432274
  stderr: 0.0003650816547836346
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11530687641872464
  stderr: 0.00010931297701194043
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.662946059800483
  stderr: 0.0029779774060589444
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08368685185185185
  stderr: 0.00005132528105239089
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
  value: -0.47871876035527033
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.941038424845436
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.053885157456162014
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.594061100322966
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -2.52147867781323
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 0.7701627111056767
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 47.54993967815786
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9928096630024256
  stderr: 0.0013739125678842521
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9847051659969894
  stderr: 0.000519407086476152
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5308685678156743
  stderr: 0.0005151678481956537
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.030868567815674264
  stderr: 0.0005151678481956537
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16087313642510148
  stderr: 0.0002636195614273831
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7141948051153403
  stderr: 0.002895382939160516
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08602046296296297
  stderr: 0.00004073438069291005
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
  value: -0.0014008122253299962
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -2.4106021080549693
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -1.7390398467158115
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.21403139758760292
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.8963318749229067
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.42922043541633303
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0006843032296995
  stderr: 0.0010480748493428512
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9997383063044784
  stderr: 0.0003170942970645667
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5004281099432307
  stderr: 0.000568950729399707
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0004281099432307256
  stderr: 0.000568950729399707
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11556079208225425
  stderr: 0.00009950552659887962
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6522796811501775
  stderr: 0.003727792296273409
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08480913194444445
  stderr: 0.0000340781200652201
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
  value: -0.84969207971201
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 0.3753129097384288
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.0207019620289406
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.36107829969712246
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.9048371935349961
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -1.1126442014440472
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 41.51754729047933
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9959748410757376
  stderr: 0.0014653943387860594
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9972285507189437
  stderr: 0.0004241592092101688
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5146324814421624
  stderr: 0.0005555862205604487
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014632481442162448
  stderr: 0.0005555862205604487
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16797154008794488
  stderr: 0.00029702200471171813
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6762276653061922
  stderr: 0.0029612983897278626
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08615025462962964
  stderr: 0.0000272139757769451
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
  value: 1.2846167928428525
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: 0.6913606411612607
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.5857520789548709
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.06568205703024119
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.2475846145317928
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -0.7243269317134117
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27470580588826743
  stderr: 0.0017808680665377704
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06325165960672219
  stderr: 0.002338283353228228
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.005401391230480446
  stderr: 0.001755444728692709
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.004709462153961841
  stderr: 0.0018016218965063876
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.00271832565127271
  stderr: 0.0018688686733223864
- name: spread_fit.elastic.amplitude
  value: -109.03512563388293
  stderr: 21.438253166909657
- name: spread_fit.elastic.exponent
  value: 2.1543467017240245
  stderr: 0.07239710579990258
- name: spread_fit.elastic.chi2
  value: 19.29228038772567
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 0.000011215890019386927
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0011475150854474
  stderr: 0.0013698482010187174
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -4.199777950634651
  stderr: 4.1602183717566925
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.7864996264695838
  stderr: 0.3668037907888265
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.2922339825894859
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.5887924855858213
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.004022259786334
  stderr: 0.001510603656586145
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -105.33339446182397
  stderr: 13.434629931080272
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 2.1051723104864433
  stderr: 0.047218479070876014
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 26.48499402172908
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 2.6559325210457763e-7
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0021206254784978
  stderr: 0.0011559241272466854
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0004158775379917
  stderr: 0.0008010972449475538
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.500007752598834
  stderr: 0.00026838933761597403
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 7.752598834009916e-6
  stderr: 0.00026838933761597403
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10556116854110527
  stderr: 0.00009182459308991485
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6558238735575073
  stderr: 0.0035052448453524203
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08282671296296296
  stderr: 0.00005390962441433322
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
  value: 0.6967276211289678
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -0.4818263305691586
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.2783005603299815
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 1.8129685314530124
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6542499181551715
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -1.5059048511416673
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 3.3550929828286087
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0003450257729312
  stderr: 0.001242395125528456
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.999720692183513
  stderr: 0.0004071739222328535
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5000974036501414
  stderr: 0.00042672319570993676
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.00009740365014143659
  stderr: 0.00042672319570993676
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10355924884437925
  stderr: 0.00011188512752548585
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6581652024453307
  stderr: 0.0034784028191491745
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08512293981481482
  stderr: 0.00004372291051332417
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
  value: 1.545731779796441
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9982679094117303
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.7887616798143788
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.32055604351065564
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.3038403582371306
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.8166740998904958
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 2.955557900157086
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
  value: 1.0563721234833165
  stderr: 0.007878496847759193
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2234897228106183
  stderr: 0.007563291970759423
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5727655560390437
  stderr: 0.00028207059161082016
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07276555603904367
  stderr: 0.00028207059161082016
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3152504182753945
  stderr: 0.0018234900334494024
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.99830737070882
  stderr: 0.009111537056978437
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14680881944444443
  stderr: 0.0001247300382302112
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
  value: 1.4374591905185468
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 0.20395509761415137
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.10458741493884474
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 1.2171042230643747
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -0.6281726157813154
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: -0.33054178305409637
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 43.22132539093884
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9803027806706176
  stderr: 0.014261055615804593
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1322222877903263
  stderr: 0.010263525006163739
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5839665404881617
  stderr: 0.000342480666606034
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08396654048816166
  stderr: 0.000342480666606034
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17889083437201797
  stderr: 0.0019222449814014554
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.956391326434261
  stderr: 0.008131511445313143
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14460805555555556
  stderr: 0.0002480844734258365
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
  value: 0.6146841448008848
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.9165995902726024
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.4723650908342378
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -0.2632377120964656
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9837808526776467
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.38912599700837164
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.07606934281269895
  stderr: 0.01629258788091147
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
  value: 0.9997529043584694
  stderr: 0.005004741847988659
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0866305429058587
  stderr: 0.0023080145398259306
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5575102246019847
  stderr: 0.0002584974696350165
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05751022460198474
  stderr: 0.0002584974696350165
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3548697740536125
  stderr: 0.0009429174679082975
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.848505094991076
  stderr: 0.6145672293821337
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15657977430555556
  stderr: 0.00016003678779180598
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
  value: -0.7563182407429575
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -1.514302379456467
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 1.4451449742294449
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 1.344312743962126
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: -2.0185553013800885
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -2.0268358753864555
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 64.79773095924853
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9888799951912033
  stderr: 0.004468227784890448
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0296283682750726
  stderr: 0.0037055401432790074
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5709171252658117
  stderr: 0.0002536565877848861
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07091712526581173
  stderr: 0.0002536565877848861
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23749255338534123
  stderr: 0.001358718454895886
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 44.86482746662241
  stderr: 1.1069279656984572
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14846872685185186
  stderr: 0.0002305363507268873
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
  value: 1.061808945208862
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 0.8188045320389019
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5048667097537475
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -0.5085878564124716
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -0.2960933821402028
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -0.9071531169422954
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.010872909167266132
  stderr: 0.006709135600259987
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
  value: 0.9079653600862885
  stderr: 0.0009607996600112032
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9204361197811939
  stderr: 0.0008349713318367878
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5243452914773256
  stderr: 0.00027767248960814544
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.02434529147732556
  stderr: 0.00027767248960814544
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12576561637449526
  stderr: 0.00010077337987723745
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8729112709861554
  stderr: 0.006286942782723769
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08866787037037037
  stderr: 0.0000671644076391215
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
  value: -0.29822544855058264
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.9166648698342509
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.8786362234188309
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.10740405116417606
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.8076549226641746
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: -2.197336586095157
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 79.75381872835985
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7923800067358413
  stderr: 0.0007141535893126552
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7573574585886071
  stderr: 0.0006983782122575366
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5668939189562622
  stderr: 0.00028279742918792066
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06689391895626218
  stderr: 0.00028279742918792066
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11807564706314869
  stderr: 0.00014568720601850694
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1730109751653601
  stderr: 0.006073473597323645
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09016722222222222
  stderr: 0.00006172732252154643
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
  value: -0.2840392524760714
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -0.584274401421915
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.7839336445676598
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.8695086912522865
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.203143506135116
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -1.1412333711018054
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9461017691088008
  stderr: 0.004639946675399669
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0821355390644243
  stderr: 0.002568384829588083
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5600786605672821
  stderr: 0.00021742697567328644
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06007866056728206
  stderr: 0.00021742697567328644
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36588808697881964
  stderr: 0.001493808064275527
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.648353573780402
  stderr: 0.11783737729053853
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15198216435185186
  stderr: 0.00008658933223960336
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
  value: -0.571909561978527
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.3373424359745988
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.8927778272664098
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.021771476014399216
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: -0.3546375350367865
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.794828393628621
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 51.11149957979838
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9380032804248173
  stderr: 0.006704427571938858
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0541701517716218
  stderr: 0.005080514409829129
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5762762418103807
  stderr: 0.0002881032499989367
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07627624181038073
  stderr: 0.0002881032499989367
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.2091319956761086
  stderr: 0.0016923943995048756
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.175113896562937
  stderr: 0.10665695799908002
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.1428151388888889
  stderr: 0.00010691566144583376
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
  value: 0.24389092459381673
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.32643419097921555
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.20511703535094325
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -0.6425658192324523
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -0.4279059941476734
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -2.1039948132175224
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11558535335044717
  stderr: 0.00119714298887217
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.008098488683983551
  stderr: 0.008153432051469272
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
