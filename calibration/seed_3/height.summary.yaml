target: height
quality: paper
seed: 3301696367863338714
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=3301696367863338714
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
  value: 0.9100672568330737
  stderr: 0.0027362088477254913
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.910886376739607
  stderr: 0.0018124159400534545
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5083371375420088
  stderr: 0.000601018766135323
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008337137542008821
  stderr: 0.000601018766135323
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10754373319477727
  stderr: 0.00016506010494199771
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8444050277808247
  stderr: 0.0073747299736384355
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08055458333333333
  stderr: 0.0001628896681237993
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
  value: -0.6868359619866696
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -0.42524637921244607
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -1.5324452245353635
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.9374000081137834
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -1.054415927452285
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 0.32896137133708614
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 55.33883293277292
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7180013818354277
  stderr: 0.0020731566202261765
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7014110394083173
  stderr: 0.001727504721207538
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5373972715120311
  stderr: 0.00033434189207215095
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.037397271512031094
  stderr: 0.00033434189207215095
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11111944212291248
  stderr: 0.00016858514039719933
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 1.0002916189309996
  stderr: 0.00782137686342303
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08413666666666667
  stderr: 0.00018405615085257722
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
  value: 0.565367528401393
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.7088373087369763
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 1.6025840982494024
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.05330070793895604
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.42277386350231916
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.6194390049711195
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6045387898819373
  stderr: 0.001892367000018166
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5797342828286948
  stderr: 0.0014323761988913792
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5713947031004726
  stderr: 0.00046966538242887126
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07139470310047258
  stderr: 0.00046966538242887126
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12562998536844472
  stderr: 0.0002666115781692781
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1357887836407925
  stderr: 0.010376827584875303
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08662083333333333
  stderr: 0.00017396772263416716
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
  value: -0.004456099508493441
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.5637009999147049
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.9437691139273076
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.32602049963982854
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.8473055440555861
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -1.8305742299613343
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8997688828623511
  stderr: 0.0023955933476965587
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9071391598255953
  stderr: 0.0015620554135918438
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5250362361267024
  stderr: 0.0005216938497412852
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02503623612670236
  stderr: 0.0005216938497412852
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.1200068639303854
  stderr: 0.00022101676370969587
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9056526947944821
  stderr: 0.014303226248842152
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08698083333333333
  stderr: 0.00015989594417296191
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
  value: -1.7425532769167003
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -1.9874695522904628
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -1.4581764785185214
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -2.9669138241040325
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.8296213346701291
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -0.8237779198544577
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 37.90816463556637
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8343139172205647
  stderr: 0.0022714215388461227
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8198547730361384
  stderr: 0.001960697539043366
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.54203704540167
  stderr: 0.0005482557281396121
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04203704540166997
  stderr: 0.0005482557281396121
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11353294195305609
  stderr: 0.00029815280357592833
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0525432645080859
  stderr: 0.01801034905872704
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.0882125
  stderr: 0.00013306970465247264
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
  value: 1.186505593953114
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 1.1882097633710795
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 1.1770417180736932
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.5426302050761836
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -0.20851195506315973
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.48128735781029736
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7915969721336369
  stderr: 0.0030570621443613056
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7613484763904556
  stderr: 0.001921585069540439
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5635858354414692
  stderr: 0.0006016434449415798
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06358583544146923
  stderr: 0.0006016434449415798
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.1243234843282916
  stderr: 0.0002799688369387993
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.1946361345022105
  stderr: 0.012349625411885848
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08924166666666666
  stderr: 0.00011920531618769108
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
  value: -0.6337161487145636
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.3162110591721669
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.475307543780719
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.45837962897142837
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.28878258666789347
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.4471155545921601
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.873317669510766
  stderr: 0.002285687919210404
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9191456059075036
  stderr: 0.0015339598377858538
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5556550288097948
  stderr: 0.0004390244593205497
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05565502880979478
  stderr: 0.0004390244593205497
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.1742425717719205
  stderr: 0.0002863218568971865
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6846433595903354
  stderr: 0.024920164701676958
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.1004840625
  stderr: 0.00011891231292641338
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
  value: 0.5428579926985507
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 1.1207077491446393
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.9153166898312043
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 0.856229769044233
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 0.3434466000345692
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.004979890801156542
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 45.281161447931225
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8514758441522088
  stderr: 0.003159131331652782
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8711495818611457
  stderr: 0.002350348396655584
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5641151609694776
  stderr: 0.0007147829486460547
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06411516096947756
  stderr: 0.0007147829486460547
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16073583473547248
  stderr: 0.0004052181782834915
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7803164375775196
  stderr: 0.03317154001430721
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09898989583333333
  stderr: 0.00011728008071354627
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
  value: -1.0824744688373362
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.8929339761934291
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -0.049213887248560004
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.7150903308036434
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -1.0756251232160787
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 1.0131412458327624
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8292033222437498
  stderr: 0.0022306900740367264
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.821107582031351
  stderr: 0.0015047958815844961
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5741225192356895
  stderr: 0.0006225287204683385
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07412251923568947
  stderr: 0.0006225287204683385
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13558181231648034
  stderr: 0.0003431284661189042
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.7080644680047734
  stderr: 0.02583508122456594
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09548489583333333
  stderr: 0.00008911414194805945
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
  value: 1.1319881640129437
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 1.5106108321048166
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.3197558537242889
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -1.488504294343753
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -0.6690895293239609
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.6116316386096011
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9637891996408506
  stderr: 0.008881620350400183
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0874302397531102
  stderr: 0.005000799481363643
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5633369868503175
  stderr: 0.0004930411082205677
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06333698685031752
  stderr: 0.0004930411082205677
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3475368702887116
  stderr: 0.0030877187394680802
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 6.31571471371391
  stderr: 0.29164677013645324
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.15001932291666667
  stderr: 0.00024194014959931016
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
  value: 0.026136148753986184
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -1.0383120652329367
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.002979661778892092
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 1.5864642754045273
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 0.9032743249518868
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.41161897440325407
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 23.719639941579615
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9741496518218425
  stderr: 0.010971651625261479
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.1020934338095703
  stderr: 0.01027498630022572
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5680170636524927
  stderr: 0.0004130476698734839
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06801706365249272
  stderr: 0.0004130476698734839
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.30780410926816704
  stderr: 0.005087882914822102
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.181882889257229
  stderr: 0.1809349330922904
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14905973958333332
  stderr: 0.00020958410258791342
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
  value: 0.5267756081350431
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 0.746612518658036
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.018654872545339582
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.4711596388345188
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -0.56489018762448
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.7668160973901198
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9217498221667053
  stderr: 0.009483176181792563
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0434773605450414
  stderr: 0.008181881637342554
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5769930590401026
  stderr: 0.0006593851611219888
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07699305904010256
  stderr: 0.0006593851611219888
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.2055949300876749
  stderr: 0.0034933029339280267
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.435655556487882
  stderr: 0.15117814572229726
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14199447916666666
  stderr: 0.0003079566099017456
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
  value: -1.3555669062477438
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.7832735502189343
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -1.7782976395710066
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.38569754494621
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -1.3142344946696165
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.11877137659406214
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30552846695113633
  stderr: 0.003326844108329847
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.10817191072871424
  stderr: 0.003883876471003545
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04411434726701613
  stderr: 0.0031937982826769702
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.04203937747414532
  stderr: 0.012992836893594888
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.01796008594304457
  stderr: 0.007700806385902234
  headline: true
- name: spread_fit.main.amplitude
  value: -31.088602938427414
  stderr: 10.813576839879799
- name: spread_fit.main.exponent
  value: 1.68896167041326
  stderr: 0.13348147831020565
- name: spread_fit.main.chi2
  value: 1.7144070513644767
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.1904145750616668
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8764273798884115
  stderr: 0.00978324900577272
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.7668324012692946
  stderr: 1.1775487167542666
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.1097983641867626
  stderr: 0.6399220201748047
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 119.8671162866338
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 6.764348051993349e-28
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8783610914997385
  stderr: 0.006207907967386902
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -21.66518238553982
  stderr: 9.777106688816497
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.7701703685493746
  stderr: 0.17483780799867252
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 101.671713557303
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 6.552946715950267e-24
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8529502769228561
  stderr: 0.004749172753115917
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -49.799786191595324
  stderr: 16.700499518060898
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 1.912115907523771
  stderr: 0.12678895344055885
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 70.05550623712615
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 5.765895912782054e-17
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9714894060192851
  stderr: 0.0028687013754244294
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9696291248960424
  stderr: 0.0022480685342930267
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5014599339416099
  stderr: 0.0006564441827854411
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0014599339416099255
  stderr: 0.0006564441827854411
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11331475123352305
  stderr: 0.0001910747687913297
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7165498483809135
  stderr: 0.005599626152827428
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.0775675
  stderr: 0.00019833555087462446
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
  value: 0.042598794291955046
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 0.24518720475862826
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: -0.6153719992504026
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -0.7462059404021423
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.29893967215162826
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.05867747339620842
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 17.001792703058833
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_5
  value: 0.8037524705215084
  stderr: 0.00201314390138193
- name: bulk_gamma.elastic.lz_16.ratio_5
  value: 0.7842052869673215
  stderr: 0.0013146529423247906
- name: heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: 0.5366544449534183
  stderr: 0.0006216282551879062
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_5
  value: 0.0366544449534183
  stderr: 0.0006216282551879062
- name: peak_area_fraction.elastic.lz_16.ratio_5
  value: 0.11725120247655907
  stderr: 0.00020347847355024236
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: 0.8153292230664545
  stderr: 0.007358294238252295
- name: recollision_fraction.elastic.lz_16.ratio_5
  value: 0.08097625
  stderr: 0.000157558888168014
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
  value: 0.16825375288458136
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_5
  value: 0.19912295120701454
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: -0.9793720776218595
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_5
  value: -0.3298895412883302
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: 1.075862597504037
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_5
  value: -0.8823584688975584
  stderr: 1.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6946658207690806
  stderr: 0.001829085930898427
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6678455768393974
  stderr: 0.0014548879064076286
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5749806259034428
  stderr: 0.000487263713301383
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07498062590344279
  stderr: 0.000487263713301383
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.1307222668697526
  stderr: 0.0002613281287505316
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9469165225924315
  stderr: 0.006503495978814736
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08321666666666666
  stderr: 0.00012354336470633687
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
  value: -0.6822658253691349
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.0030807727767892105
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -1.2436963576758964
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.25076300228031867
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -2.903945013857732
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.0628471632270786
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9980656836148513
  stderr: 0.0022247518647366023
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.992281504018578
  stderr: 0.0013863672153442833
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.501728516662611
  stderr: 0.0006683202416313531
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0017285166626109794
  stderr: 0.0006683202416313531
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11462485001444572
  stderr: 0.00012552216670868097
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6868298268347341
  stderr: 0.00635279062920202
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08177791666666667
  stderr: 0.00009497605692430534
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
  value: 0.46036287264315806
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.09668007082829044
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -1.8450245755238373
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.0912615332972084
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 1.2386126639669484
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -2.309405160634232
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 15.042702037481295
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_5
  value: 0.955651194670587
  stderr: 0.0020069442646889774
- name: bulk_gamma.elastic.lz_32.ratio_5
  value: 0.9387860177043947
  stderr: 0.002088374863358644
- name: heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 0.5273814020332246
  stderr: 0.0009099807362605502
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_5
  value: 0.02738140203322459
  stderr: 0.0009099807362605502
- name: peak_area_fraction.elastic.lz_32.ratio_5
  value: 0.12272734820064873
  stderr: 0.000194044209226304
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 0.747289663624969
  stderr: 0.005441438429621709
- name: recollision_fraction.elastic.lz_32.ratio_5
  value: 0.08337125
  stderr: 0.00013225742120184775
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
  value: -0.19508280455656068
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_5
  value: -1.3485860412212853
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 1.9071137871019779
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_5
  value: -0.7166989831514398
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 0.4874212584653441
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_5
  value: -0.7173986703736797
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9263835930401203
  stderr: 0.0037579512659691176
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9034065812774602
  stderr: 0.0023195691040289444
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5559873242959811
  stderr: 0.0003822255641561235
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05598732429598108
  stderr: 0.0003822255641561235
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.1487187524045417
  stderr: 0.0004000243485639096
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.830910983651103
  stderr: 0.00664296097817628
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08492833333333333
  stderr: 0.00015367775327565096
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: -0.5140209153189352
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 0.114298511331985
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: -0.9611696373914571
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.6769014464106671
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 1.077301849131723
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -1.0223421589136914
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 1.003849010831021
  stderr: 0.0029535260513221637
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9999562570637152
  stderr: 0.001589441154306909
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5001983431128345
  stderr: 0.0010598876089496349
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.00019834311283450923
  stderr: 0.0010598876089496349
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11531515563723041
  stderr: 0.00020189735211793958
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6638684230747225
  stderr: 0.006314584409050102
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08354916666666666
  stderr: 0.00008202599520206316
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
  value: -0.8866015431818077
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 0.21977835784396652
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -1.950859947634778
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -0.2727117748154431
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -0.8512188926829201
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 1.3368355867696897
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 22.97810696387782
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_5
  value: 0.9945582621828526
  stderr: 0.002669623884078777
- name: bulk_gamma.elastic.lz_64.ratio_5
  value: 0.9919521638050818
  stderr: 0.001466960094095579
- name: heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.5151220667948184
  stderr: 0.0009415102144077273
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_5
  value: 0.015122066794818423
  stderr: 0.0009415102144077273
- name: peak_area_fraction.elastic.lz_64.ratio_5
  value: 0.12694168435942277
  stderr: 0.0003861091370024579
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: 0.6834180123902661
  stderr: 0.006887249840680913
- name: recollision_fraction.elastic.lz_64.ratio_5
  value: 0.08445614583333333
  stderr: 0.00012367330383787734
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
  value: 1.3837218117526895
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_5
  value: 1.641004259864889
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 1.3484326047000628
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_5
  value: -0.3912925408808219
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: -1.4588609484709674
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_5
  value: -0.6770399901629893
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9918177525795862
  stderr: 0.002661681460387656
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9855202389998232
  stderr: 0.0012467168122458747
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5298096602360126
  stderr: 0.0009053801416551257
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.029809660236012614
  stderr: 0.0009053801416551257
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.1610462699166348
  stderr: 0.0004853262276569812
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7142567526954087
  stderr: 0.0075250289573376514
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08599927083333334
  stderr: 0.00011758339916034853
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: -3.457769738780533
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -1.56914964467208
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -2.2038017647649584
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.09378518014746969
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 1.2900102715212733
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -1.135825663931998
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27682358525020456
  stderr: 0.003402205596958035
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.07168209057473096
  stderr: 0.004367117879912092
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.012031258251434807
  stderr: 0.003975910503571485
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
  value: 1.0054575787869389
  stderr: 0.00508251083157919
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -15.14738734799345
  stderr: 40.67458122107347
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 2.2001674116757606
  stderr: 1.0117984796779906
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 8.987702901215933e-29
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
  value: 1.007955356689305
  stderr: 0.005175568688792063
- name: centre_gamma_fit.elastic.ratio_5.amplitude
  value: -47.442152598731006
  stderr: 17.05719540038132
- name: centre_gamma_fit.elastic.ratio_5.exponent
  value: 1.9650056008919692
  stderr: 0.13748940574348403
- name: centre_gamma_fit.elastic.ratio_5.chi2
  value: 2.250993077842413e-29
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
  value: 0.9973562212922029
  stderr: 0.0027645922822721785
- name: bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.9980912618359236
  stderr: 0.0017559047142938439
- name: heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: 0.4996787099706248
  stderr: 0.00045640511868611904
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_16.ratio_1
  value: -0.00032129002937519857
  stderr: 0.00045640511868611904
- name: peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.1085261505905826
  stderr: 0.00022696863819680348
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: 0.6600068103116888
  stderr: 0.0055056871507264005
- name: recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.07982416666666667
  stderr: 0.00017958993929587564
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
  value: -0.23032366521968467
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: -0.4120926393004762
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: 0.6705314226739203
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.33788802298477155
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: -2.485608781395369
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: -0.5311934388790649
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_16.ratio_1
  value: 2.0447892221503823
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.0030895662457078
  stderr: 0.0026610309823968167
- name: bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.0015420218375015
  stderr: 0.001294333220110169
- name: heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: 0.5004838266621318
  stderr: 0.0007740112582037321
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_64.ratio_1
  value: 0.00048382666213175884
  stderr: 0.0007740112582037321
- name: peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.10432586943550286
  stderr: 0.00019839516302489694
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: 0.6488775040639911
  stderr: 0.006148476233512638
- name: recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.08441375
  stderr: 0.00009240955287719426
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
  value: -0.2550480823124085
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: -0.7379840229400295
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: -0.4480824104777336
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.6362869739701866
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: -0.9296642802286056
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: -0.6331307097437976
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_64.ratio_1
  value: 2.4231864065372717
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
