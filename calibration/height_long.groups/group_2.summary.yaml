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
  value: 0.9105498208383562
  stderr: 0.001131678574838045
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.911221925007776
  stderr: 0.0008368169588622013
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.508591179828528
  stderr: 0.00018059761607210236
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008591179828527973
  stderr: 0.00018059761607210236
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10744004307405225
  stderr: 0.00005713191385932641
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8320966718213985
  stderr: 0.004426431037741188
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08071055555555555
  stderr: 0.0001171657547605033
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
  value: 0.6997405412781081
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 1.0349324938222682
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.8634675588552394
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 0.2854858278193746
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -1.4978216664037822
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 0.7854316319613988
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 71.09737480249133
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7205512446876147
  stderr: 0.0010854231257479508
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.703678896268836
  stderr: 0.0008576371035163559
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5381716523369506
  stderr: 0.0002781227305437598
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.038171652336950634
  stderr: 0.0002781227305437598
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11106123035392552
  stderr: 0.00011810784293553615
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9783002733344698
  stderr: 0.003411525649345325
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08411416666666667
  stderr: 0.00009975007348615753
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
  value: 1.7117728778635843
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 2.276425336216892
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5973132420698065
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -0.32125235124882284
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 1.46298330223689
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.34561340096934173
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6037680913740884
  stderr: 0.0009232050405784812
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5792102952521238
  stderr: 0.0007278002724549909
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5714918615764147
  stderr: 0.000244997886233109
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07149186157641474
  stderr: 0.000244997886233109
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12526564549660926
  stderr: 0.00015287410871638572
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.14457700955974
  stderr: 0.0038451371095224395
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08689962962962963
  stderr: 0.00007406602625127286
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
  value: -0.6831275280834554
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.4511697494922336
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -1.726119467121184
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.2846046132492407
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.05839628432839314
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 1.2796573752331246
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8993173694612823
  stderr: 0.001022893887877272
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9065752039675327
  stderr: 0.0007814760792271385
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5255023185787759
  stderr: 0.0002459344225762078
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02550231857877594
  stderr: 0.0002459344225762078
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12013546342199208
  stderr: 0.00008829660535716389
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9247363021533456
  stderr: 0.003893104828130547
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08701319444444444
  stderr: 0.00005735030916348596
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
  value: -0.21941834636250993
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.5409873789873914
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.39638392799518407
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.6536338983173455
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.8701670755114035
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 0.46527329117382243
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 85.65716098399224
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8375520342909302
  stderr: 0.0011272432037971077
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8204512553822595
  stderr: 0.000695311242773689
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5427837571647036
  stderr: 0.00021772323166264484
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04278375716470362
  stderr: 0.00021772323166264484
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11377836880267499
  stderr: 0.00010050206970711068
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0662596822519201
  stderr: 0.006091281824207815
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08813175925925926
  stderr: 0.00007129049222336178
- name: sampled_collisions.main.lz_32.ratio_5
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: -1.9570125738800563
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -3.794858875247257
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -1.2915990641459243
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.7976533740912736
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 2.073017407428197
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.5013570137345018
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7882951371634841
  stderr: 0.0008719567726802278
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7606763015589759
  stderr: 0.0005354156656124987
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5646237329549643
  stderr: 0.0002779898601642873
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06462373295496426
  stderr: 0.0002779898601642873
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12414654239171576
  stderr: 0.0001775324797046028
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2241723484044607
  stderr: 0.006082011196942202
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08929902777777778
  stderr: 0.00006539182257233606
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
  value: -0.8166036498109717
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: 0.03992002815563748
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.6698166663258169
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.18212204204446059
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.4125419475789729
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.4257131000830678
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8746676655343031
  stderr: 0.001330857635070242
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9177395015358479
  stderr: 0.0008206819339198578
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5558683362768873
  stderr: 0.0002177317630891231
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.055868336276887254
  stderr: 0.0002177317630891231
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17395401829666302
  stderr: 0.00019176818930607498
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6145042838070285
  stderr: 0.014084420663442792
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10040097222222222
  stderr: 0.0000702857696507322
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
  value: -0.8983502962421311
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 0.2308815478603503
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.2276493210583451
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -1.844960038481357
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.2271869748481991
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -1.2687591021875968
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 106.11972883577162
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8509775176926107
  stderr: 0.0009835864748361726
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8690954805964595
  stderr: 0.0006893135562174952
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5635049377106883
  stderr: 0.0001555549396464539
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06350493771068833
  stderr: 0.0001555549396464539
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16102594422865182
  stderr: 0.00014127371431723297
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7307749737877267
  stderr: 0.016409136917715585
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09921793981481482
  stderr: 0.00006303497864911993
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
  value: -0.6664685456899907
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.6223526683017583
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -2.38190584519716
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.33840366351743956
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.9074195794630683
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.9699473353297109
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8240872358302593
  stderr: 0.0009898000656649332
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8194396525140548
  stderr: 0.0009908687426670468
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5738737127750918
  stderr: 0.00017247576706049008
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.0738737127750918
  stderr: 0.00017247576706049008
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1353840325669722
  stderr: 0.00010570390078895952
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.68976829411772
  stderr: 0.01703498202640977
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09568361111111111
  stderr: 0.00005836394310494037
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
  value: 1.5870562687233256
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 1.5330921250928375
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 1.2396246820184427
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -0.3021479494615957
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.29050960641920276
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -1.3166184943420602
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.954727948989996
  stderr: 0.004806609517739458
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0905804924146156
  stderr: 0.00439252241952274
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5634959320393716
  stderr: 0.00021927658009940852
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06349593203937165
  stderr: 0.00021927658009940852
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.34986719188975274
  stderr: 0.0015774884646355145
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.499754986193586
  stderr: 0.09736149108507233
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14972657407407408
  stderr: 0.00011915140088754499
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
  value: -0.13257135766548062
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.5926260901779233
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.747062132861897
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.42491701831143286
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 1.5152887205191286
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.5242554165190972
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 55.35131449921237
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9789534132047999
  stderr: 0.004353447334272081
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0955670330386567
  stderr: 0.0046005092973797155
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5675592388204383
  stderr: 0.00021408125374107267
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06755923882043835
  stderr: 0.00021408125374107267
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.314604327001243
  stderr: 0.0018548822820188167
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.130800616927026
  stderr: 0.11283276323737836
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14871752314814815
  stderr: 0.00011789328752072923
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
  value: -1.8367003421645383
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.9548752488273193
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.9528831901175764
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.8656155946536109
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.6497531984946404
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.7113223750170883
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.925083531556867
  stderr: 0.006147374991091554
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.047911059698871
  stderr: 0.005492982125517134
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5767458317593007
  stderr: 0.0002562097080248614
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07674583175930072
  stderr: 0.0002562097080248614
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20232932542552337
  stderr: 0.0020921652208049975
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.938400468201991
  stderr: 0.10981892592059055
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14247466435185185
  stderr: 0.00016390788819860993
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
  value: -1.2373495059255144
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.024031879116918963
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -2.2720431692556544
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -2.1540937948086176
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -0.44964202757066335
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 3.4753833432159893
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.4746304306331774
  stderr: 0.12717608304136352
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.7698319611796354
  stderr: 0.13256665162017545
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5462830944965744
  stderr: 0.00015936693629837526
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04628309449657442
  stderr: 0.00015936693629837526
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.4992568724035482
  stderr: 0.01535901141581957
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.3947512908951696
  stderr: 0.08099372348737727
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19666366319444445
  stderr: 0.000691193118842405
- name: sampled_collisions.main.lz_256.ratio_1
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: 0.9851128812281797
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 0.2714699631821893
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.772113731335978
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -0.28696088679110887
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -0.3614263526211142
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.957096230321797
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 30.87462313376879
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.2131251927992968
  stderr: 0.14825858028070374
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.6468076019590066
  stderr: 0.13771593624998052
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5462173841600038
  stderr: 0.00015351483658492497
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04621738416000376
  stderr: 0.00015351483658492497
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5133239755238364
  stderr: 0.014321866192730166
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.3537882363777562
  stderr: 0.06154988736069304
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19533177662037038
  stderr: 0.0007974032888962371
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
  value: -0.29265121366198243
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 0.0072640016754322795
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5833827719715006
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.7480430366001053
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 1.100498133337035
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.17786526986825896
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.1338743558379853
  stderr: 0.13158982619140994
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.812929309307326
  stderr: 0.1895427497395019
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5514966604148132
  stderr: 0.0008755617788299663
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.051496660414813156
  stderr: 0.0008755617788299663
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3746803194531176
  stderr: 0.018454790230314464
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.5298174138511516
  stderr: 0.07929919036353383
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20134305555555557
  stderr: 0.0012452531096910444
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
  value: 1.332018794892611
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -0.4629028388848533
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 1.5622714357748466
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -1.8228808461104473
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 0.49280605561543317
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: -0.3796382050013424
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30678172946426785
  stderr: 0.0014604807234938034
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11102223229779817
  stderr: 0.001344105843778532
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.05058042970404375
  stderr: 0.0016585795774743711
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.029644417433129067
  stderr: 0.007803442467086012
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.3407560747951921
  stderr: 0.18300174440378777
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.02370964656493922
  stderr: 0.0038865283798327844
  headline: true
- name: spread_fit.main.amplitude
  value: -31.300973207806315
  stderr: 4.733218159277095
- name: spread_fit.main.exponent
  value: 1.6972196333288134
  stderr: 0.05874922860797624
- name: spread_fit.main.chi2
  value: 2.9542623936131998
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.08565138086487854
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8782402874795074
  stderr: 0.005783993742742104
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.5441816156205911
  stderr: 0.3984592209213117
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.0064879124145083
  stderr: 0.3201435482909654
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 741.952974506424
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 7.708301090159556e-162
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_5.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_5.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8330368063175173
  stderr: 0.001617804858814171
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -157.26382386097436
  stderr: 24.395248018995265
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.355492367109737
  stderr: 0.057981352207984546
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 305.8546826673035
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 1.7469219718152916e-68
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9749690292864358
  stderr: 0.0014637272801107132
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9732644752659276
  stderr: 0.0012807137739454025
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5019218771405058
  stderr: 0.00025540438309821985
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0019218771405058455
  stderr: 0.00025540438309821985
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11303617044874184
  stderr: 0.0000831084943118279
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7101797537169399
  stderr: 0.0025910132781589096
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07762287037037037
  stderr: 0.00010493209457876172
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
  value: 0.1168242907716578
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 0.09471825324363548
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.9238408307783471
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -1.1693419070238609
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.11934493503036363
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -0.36320560804052365
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 41.96945456860318
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6964681663448541
  stderr: 0.0008492562803202445
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6676243279582122
  stderr: 0.0006638399299233315
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5749472153165085
  stderr: 0.00025252212009134483
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.0749472153165085
  stderr: 0.00025252212009134483
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13052885083824975
  stderr: 0.00010469831717462575
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9411833895620988
  stderr: 0.004135707276190809
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08333018518518519
  stderr: 0.00007536643585197549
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
  value: -1.1167578309403203
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -1.6829187412894249
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -2.111813828078361
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.028252279550830955
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.41860751575139027
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.2493615684646846
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9923730002728792
  stderr: 0.0013612032784742682
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.991401986606067
  stderr: 0.0008865379309612612
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5014012152134728
  stderr: 0.00041098612183879617
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0014012152134728062
  stderr: 0.00041098612183879617
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11432697702726617
  stderr: 0.00005330821869850729
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6835183240335246
  stderr: 0.002825041741505301
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08176976851851851
  stderr: 0.0000415648978062712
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
  value: 0.49831779437205065
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.20780729743577842
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -1.078263796443244
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.35928732260438107
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.9991438609797555
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.6349238507840981
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 42.70245664563506
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9256212823867302
  stderr: 0.0008239045572046643
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9019435022160384
  stderr: 0.0007240622084769058
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5553002098640774
  stderr: 0.00040615348897392247
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.055300209864077354
  stderr: 0.00040615348897392247
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14826237642329046
  stderr: 0.00015017870441716332
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8346786522691222
  stderr: 0.003501864558525831
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08525583333333334
  stderr: 0.00006003217940025113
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
  value: -2.131155076938235
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -1.1256598248499305
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 2.0082865155502514
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.05688390436799072
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -1.7012456876089146
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.41543772769796206
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9991877032349011
  stderr: 0.0013354557388898407
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.999243897225814
  stderr: 0.0008087118276190856
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5014834660057305
  stderr: 0.0003731734763782537
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0014834660057304605
  stderr: 0.0003731734763782537
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11528900410467025
  stderr: 0.00010921731305150485
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.657832825889992
  stderr: 0.0028686871787554826
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08365671296296297
  stderr: 0.000033202987402767377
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
  value: 0.11787392606047276
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.24179903097907443
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.7017888524124516
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -0.8260759552334536
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -0.08216477586346072
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.5881346786752137
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 38.45428200784115
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9926733660864105
  stderr: 0.001223766655440899
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9855618077005807
  stderr: 0.0007170660739820833
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5313583825620058
  stderr: 0.00044953447941413526
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03135838256200585
  stderr: 0.00044953447941413526
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16055142065164418
  stderr: 0.00020267540608098598
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7151137630134422
  stderr: 0.004816888916705755
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08596770833333334
  stderr: 0.00004917618868043378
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
  value: 1.3313754257909018
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 0.15878915561824875
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.021914888448475868
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.5835109816812802
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.43543662178517917
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.6229538128652518
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.000414046171357
  stderr: 0.0011663353714382642
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 1.000182925992613
  stderr: 0.0002937049710858948
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5006197821068125
  stderr: 0.0004905278755980674
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0006197821068124609
  stderr: 0.0004905278755980674
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11597410524420958
  stderr: 0.0001318926353874548
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6645869748379793
  stderr: 0.003089827574532549
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08479210648148149
  stderr: 0.000023019715879044657
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: 3.2210037210626288
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 1.6143602740598886
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 1.0374344511489044
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.20441361206909753
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -1.020115050984904
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -0.41331655555961766
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 49.66651622922088
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9969398286461626
  stderr: 0.0012646770999981138
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9975227370089578
  stderr: 0.000562896351322212
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5155369644815946
  stderr: 0.0004994665934874477
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.015536964481594584
  stderr: 0.0004994665934874477
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16780479512934518
  stderr: 0.0002452631695940328
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6707377396308605
  stderr: 0.004392739785536891
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08613385416666666
  stderr: 0.00003695362392256473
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
  value: -0.09482206212005179
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.6155911818172197
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.6789924482982838
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.7731103257124199
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.257640891936861
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 0.028301702952982667
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2785008629415817
  stderr: 0.0016922570077277518
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06675171788614898
  stderr: 0.0015911294996673621
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.00651433714849059
  stderr: 0.0018113660197494085
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.0034742175251945007
  stderr: 0.0017203913409244052
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.01743457569317673
  stderr: 0.00396427249670174
- name: spread_fit.elastic.amplitude
  value: -45.18760458889258
  stderr: 7.816254304580558
- name: spread_fit.elastic.exponent
  value: 1.8136251999093276
  stderr: 0.06641487866837384
- name: spread_fit.elastic.chi2
  value: 3.3017986050413816e-29
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 0.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.003573292149403
  stderr: 0.004655353717146733
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -1.2168483017747787
  stderr: 1.534064620473782
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.3526938373299906
  stderr: 0.5054306143388816
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 5.739257142584494e-28
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.006840392712409
  stderr: 0.0013067780826848663
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -70.15915823090434
  stderr: 4.869011643200411
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9549626716501158
  stderr: 0.026083370396588035
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 43.106012048027694
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 5.185267479462527e-11
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0028638851411447
  stderr: 0.0009119190844048567
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0007737060612705
  stderr: 0.0005964020695754748
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5001517466364026
  stderr: 0.0003314583017568391
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.00015174663640260544
  stderr: 0.0003314583017568391
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10568043000397989
  stderr: 0.00007772685634376832
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6520399344358684
  stderr: 0.002696279064621454
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08280217592592592
  stderr: 0.00006393203781935419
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
  value: 0.6041424038881723
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -0.13470181381629698
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -1.000639996868684
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.8721474067290806
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 1.6986641487184482
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.548468208724608
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.5053689120732128
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.999777260196574
  stderr: 0.0014779340078082985
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9997054258945264
  stderr: 0.00029808393657053064
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.49962019120645573
  stderr: 0.0007343218178576489
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.00037980879354426733
  stderr: 0.0007343218178576489
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.1036971923402169
  stderr: 0.0001227091000490941
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6501011614801121
  stderr: 0.004744480517051334
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08510019675925926
  stderr: 0.000026647226583882707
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
  value: -1.1157090026303749
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.5888653516278406
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.5753081140888667
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.5491209174876492
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: -0.26100304459751583
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.3231920068698689
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 2.5526769738141075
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
  value: 1.0651482085305706
  stderr: 0.00798410495618253
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2318072007549703
  stderr: 0.007332819024693031
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5724302790016722
  stderr: 0.00028347424933045784
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.0724302790016722
  stderr: 0.00028347424933045784
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3147168444976245
  stderr: 0.0023677120422993703
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0175218805957962
  stderr: 0.014513627429369265
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14688604166666666
  stderr: 0.0001337346317075562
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
  value: 0.9720084892839026
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 0.5726052121553216
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 1.6381637861088572
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.32381277986942847
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0751928488111333
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: -0.6637116833578037
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 37.785145440003156
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9645098561499899
  stderr: 0.01339345903770439
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1171007282020058
  stderr: 0.012449486329089862
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.583707179587715
  stderr: 0.00031728967127300144
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08370717958771501
  stderr: 0.00031728967127300144
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.1774812957304504
  stderr: 0.001591988482047116
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9472215268643426
  stderr: 0.006374771098702716
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.1450075
  stderr: 0.00021621577749196763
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
  value: 1.2565012040107697
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.36742899362659887
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.4389858707533134
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -0.5490726656899533
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 1.3210808927939959
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.7381257731627698
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.10063835238058072
  stderr: 0.015592648169762692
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
  value: 1.0032573276212902
  stderr: 0.004924984289233429
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.086225049297649
  stderr: 0.0023940609085479673
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5580017252902149
  stderr: 0.000202668594607233
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.058001725290214856
  stderr: 0.000202668594607233
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3550877513503187
  stderr: 0.0008575739116135468
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 29.052548463913638
  stderr: 0.8843631291837316
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15648499421296297
  stderr: 0.00020914430418658407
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
  value: 1.2624139311947957
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.8008192683699357
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: -0.4495335084310616
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.23232252012041543
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.6011806376374117
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.0749059473990668
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 42.38781893801388
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9846031018573306
  stderr: 0.004121027800671012
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0217904106223183
  stderr: 0.0037070802219291215
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5711369608529953
  stderr: 0.00026078863540491816
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07113696085299526
  stderr: 0.00026078863540491816
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23701143807730266
  stderr: 0.0016341374112193276
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 44.830711780669105
  stderr: 1.4021608563535208
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.1485608912037037
  stderr: 0.0002595443717578211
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
  value: 0.8646630491689703
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 0.4801932319298205
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 1.7624769282592738
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: 1.439546402693657
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -0.7219498981519175
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -0.7926292581726688
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.018654225763959587
  stderr: 0.006421708525236837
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
  value: 0.90898261417506
  stderr: 0.0011946441823262484
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9208127637787162
  stderr: 0.000809468726297845
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5244244682153119
  stderr: 0.00026252612097659047
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024424468215311856
  stderr: 0.00026252612097659047
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.1256318523565023
  stderr: 0.00009080573445300373
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.876213153479887
  stderr: 0.00396970549334762
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08856597222222222
  stderr: 0.00005864835766304338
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
  value: -1.0093192877782908
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.06068439322523481
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 1.214087104705193
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -0.294889596521941
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 2.1219701860933435
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: -0.9928315102292926
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 74.81964649761751
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7906206412514676
  stderr: 0.00115401899426745
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7577650011191072
  stderr: 0.0005591097209936337
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5670448011920474
  stderr: 0.00022743093846509555
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06704480119204737
  stderr: 0.00022743093846509555
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11793707936414072
  stderr: 0.00013160004045144634
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1550744864462925
  stderr: 0.0056607240772427
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09020504629629629
  stderr: 0.00006105971071511535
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
  value: 0.0726309519845767
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -0.14788133682110755
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.2689345104375915
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.05578988037423743
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 0.8037797640975728
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.0537775918767725
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9385384477815321
  stderr: 0.0036464732739272705
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0764942230506773
  stderr: 0.003392866574907465
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5603355573162502
  stderr: 0.0002185693978806796
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06033555731625018
  stderr: 0.0002185693978806796
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36717290971667993
  stderr: 0.0014455725088627891
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.790812583551149
  stderr: 0.13167829025289046
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15190916666666668
  stderr: 0.0001050978895699913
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
  value: 1.0053679390797752
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.6833641646103282
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.613221150649979
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: -1.055994892178433
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 0.15259055739257235
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -0.9214629271076371
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 43.32590195604496
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9396424215442083
  stderr: 0.009153518154097819
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0542745525495631
  stderr: 0.006718309553566001
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5765460207328895
  stderr: 0.00023769930730914055
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07654602073288952
  stderr: 0.00023769930730914055
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.2070787763086719
  stderr: 0.0013795285718009572
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.923546057071835
  stderr: 0.10956517288942696
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14287097222222223
  stderr: 0.00012922479409275598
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
  value: -0.5234284549789932
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.25809844180784475
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.11495643968372259
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -2.014302116977575
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 0.05391675529686805
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 1.260109244356186
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.1183619729235924
  stderr: 0.0016610040823237032
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: 0.0011039737626762358
  stderr: 0.00985310417761145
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
