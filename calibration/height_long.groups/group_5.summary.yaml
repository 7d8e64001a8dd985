target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+31537f6d2aa0.src-bb39925e383b3276
replicas: 16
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
  value: 0.9092786537162405
  stderr: 0.001381228231844272
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.911666963459274
  stderr: 0.0011050267706923837
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5090698810169408
  stderr: 0.00017710030760846064
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.00906988101694084
  stderr: 0.00017710030760846064
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10747191901132935
  stderr: 0.00006170815498881329
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8242411999158892
  stderr: 0.003982035161030616
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08056583333333334
  stderr: 0.00010856545644602307
- name: sampled_collisions.main.lz_16.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: -1.6747113997918368
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -2.011088278944061
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -1.3273558016042375
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 0.46885309671962294
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.12150533228729718
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -1.1714448625763545
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 69.36647178085154
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7202951704393711
  stderr: 0.000935848336411947
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7026556615710225
  stderr: 0.000676114187513773
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5379105453630284
  stderr: 0.00027740682170116355
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.0379105453630284
  stderr: 0.00027740682170116355
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11107439671156695
  stderr: 0.00009442600406975994
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9750028203374842
  stderr: 0.0045611252314695745
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08424947916666667
  stderr: 0.000107322389748995
- name: sampled_collisions.main.lz_16.ratio_5
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: -0.07480060228262093
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -0.05514123999468014
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.8318352307333865
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.8740233345224837
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.15093428909088577
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -1.8814903452518457
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6048914141903833
  stderr: 0.001159272194158204
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5796612894366793
  stderr: 0.000799719836778203
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5722551550458361
  stderr: 0.00024379398943954922
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07225515504583613
  stderr: 0.00024379398943954922
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.1253000036236447
  stderr: 0.00010947094070148248
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1313242230536367
  stderr: 0.005532827037509666
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08698510416666666
  stderr: 0.00009958193499134453
- name: sampled_collisions.main.lz_16.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: -0.9899435068461622
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.6336815022571933
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.3687187184534632
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.6354608672855176
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 0.46365109652853803
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.2622380355555491
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8994828134696977
  stderr: 0.0011835033965318634
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9059655554518579
  stderr: 0.0007907204051134951
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5256144381772385
  stderr: 0.0002924695212706025
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02561443817723852
  stderr: 0.0002924695212706025
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12019879609913912
  stderr: 0.00010522347855935023
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.917458954080529
  stderr: 0.005014329221489006
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08706765625
  stderr: 0.00004664125168246393
- name: sampled_collisions.main.lz_32.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: 0.32068431194432406
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -0.07414213599750173
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.943799836470818
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 0.3501105620859259
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -0.22430378161004508
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -2.7406922531674978
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 87.32178855076602
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8357750124813065
  stderr: 0.0009592457431434984
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8191871639334427
  stderr: 0.0007229185050449482
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5428671315191165
  stderr: 0.00033860437439710707
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042867131519116475
  stderr: 0.00033860437439710707
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11361351360811227
  stderr: 0.00008935351502787387
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0544484791822768
  stderr: 0.00649720246192423
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08820213541666666
  stderr: 0.00007350185689697398
- name: sampled_collisions.main.lz_32.ratio_5
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: 0.41768143866746976
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 0.7909560643131811
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -1.6224078094662702
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -1.9198935882718668
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 0.9842995689394974
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.9120791792660302
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7887291428252601
  stderr: 0.0013284125566019227
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7598249750416606
  stderr: 0.0007544722591614413
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5640804743904277
  stderr: 0.00027129911404243773
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06408047439042774
  stderr: 0.00027129911404243773
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12427331430756246
  stderr: 0.00014283848660391214
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.21794975050784
  stderr: 0.00508965975007369
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08942453125
  stderr: 0.00006035571488397012
- name: sampled_collisions.main.lz_32.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: -0.8287420589992898
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -1.350349216929118
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.3956357348682651
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 1.1251077410339525
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.5258272105103133
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 0.0735441564495941
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8743524157366303
  stderr: 0.00164665785991066
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9184296820915412
  stderr: 0.0009072236699850493
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5561724784808861
  stderr: 0.00029359318024363743
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.056172478480886134
  stderr: 0.00029359318024363743
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17418471695546422
  stderr: 0.0002455889392473105
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.639498261899565
  stderr: 0.016624460371176094
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10037455729166667
  stderr: 0.00005427407178370919
- name: sampled_collisions.main.lz_64.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: -1.7299895636576996
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -1.1983717065894115
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.043336365824301046
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 1.10716073934172
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.9270354918554228
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.4153643759226735
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 96.51766283884704
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.853088967220249
  stderr: 0.0015521853677084119
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8690233915595786
  stderr: 0.0010519919094966364
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5638927559581333
  stderr: 0.00030657347392026033
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06389275595813326
  stderr: 0.00030657347392026033
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.1610459855611467
  stderr: 0.000261830712852125
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7462807874209998
  stderr: 0.015782094818952493
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.099106640625
  stderr: 0.0000578533135308751
- name: sampled_collisions.main.lz_64.ratio_5
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: -1.0932162432215113
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.07290317458389399
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.6860196744489959
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.08781725441936739
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -1.0391066219428642
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 2.185492731122831
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8258642918851888
  stderr: 0.001308635540163769
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8201919292519685
  stderr: 0.0010095927493744702
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5743091100451739
  stderr: 0.0002231755422456984
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07430911004517393
  stderr: 0.0002231755422456984
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13562565625015918
  stderr: 0.00021861776669493692
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.677824747585225
  stderr: 0.014957494633442042
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09553908854166666
  stderr: 0.000055511369825509746
- name: sampled_collisions.main.lz_64.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: 1.5190227161661602
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 0.22419198243852895
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.07644223296902522
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -0.7168765145114838
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.9903121696678872
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 0.25822964751705174
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.950290449729505
  stderr: 0.003794129650230495
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.085619778755657
  stderr: 0.004085773206521255
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5631805015791873
  stderr: 0.00023234797943602717
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06318050157918731
  stderr: 0.00023234797943602717
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3511833726416959
  stderr: 0.0017059302582833609
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.6424813931492475
  stderr: 0.09984624833173569
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14997053385416667
  stderr: 0.00011530638340815922
- name: sampled_collisions.main.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: 1.2615431673690767
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.2500387500675157
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.7474080627295097
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.8330242272774665
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -0.4047283899196933
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.06924957227564327
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 35.483868546063675
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9625424423508464
  stderr: 0.006207847162163028
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0846381771382576
  stderr: 0.005233926329864814
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5675888398670885
  stderr: 0.0002044175978187508
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06758883986708852
  stderr: 0.0002044175978187508
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3153403699131316
  stderr: 0.002297891464181021
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.195741432926903
  stderr: 0.12849641452792976
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14892046875
  stderr: 0.0001269593095003587
- name: sampled_collisions.main.lz_128.ratio_5
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: 0.8627893345296733
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 0.3738117615829871
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 1.2738672251961303
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.4069591693195136
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.06893037389476345
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.9126303489330239
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9279051335301673
  stderr: 0.00596070058575776
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0449312845035277
  stderr: 0.004123585366456643
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5766054700339427
  stderr: 0.00028979872567038643
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07660547003394269
  stderr: 0.00028979872567038643
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20146550393320956
  stderr: 0.0016192153936437901
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.832793708159751
  stderr: 0.11997793592062454
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14228463541666667
  stderr: 0.00018536070814063007
- name: sampled_collisions.main.lz_128.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: 0.5893354478585583
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 0.5809864197615769
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 1.845625979807057
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 0.09220544804450392
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -0.6509973540916939
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -0.011759847023693346
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.151739429100998
  stderr: 0.08601974991702431
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.692182409594613
  stderr: 0.06958148695963286
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5459637180226494
  stderr: 0.00016126296598166414
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.045963718022649425
  stderr: 0.00016126296598166414
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.509778012310215
  stderr: 0.013254942618314633
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.3422752882774787
  stderr: 0.05085692856061939
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19624268880208334
  stderr: 0.0008513116741231544
- name: sampled_collisions.main.lz_256.ratio_1
  value: 153600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: -0.8812381268864647
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: -0.9914000895881157
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: -0.5977813517998993
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: 0.9747413590445136
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -0.36856348314049336
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.3515130027560648
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 31.146741198004378
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.2651548005148685
  stderr: 0.09325949091097467
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.581026082044591
  stderr: 0.09304417994103435
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5461759886477721
  stderr: 0.00016134601014819187
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04617598864777206
  stderr: 0.00016134601014819187
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5209786969904023
  stderr: 0.016557580895336352
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.3968505170256944
  stderr: 0.09489021904449722
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19515567057291666
  stderr: 0.0007765460566628083
- name: sampled_collisions.main.lz_256.ratio_5
  value: 153600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: -0.9154539649945289
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -1.1021786669273166
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: -0.5025708709798165
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: 0.862511962478152
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.017016442022182044
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.3503790023180859
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.2410225764496072
  stderr: 0.17318755676545586
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 3.31446799658549
  stderr: 0.13406763101459462
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5508385721954364
  stderr: 0.0006873815204886336
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.050838572195436416
  stderr: 0.0006873815204886336
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3869435327538259
  stderr: 0.016553669714685356
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.4891354491601625
  stderr: 0.09168575385337321
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20134535807291667
  stderr: 0.0011531964633005158
- name: sampled_collisions.main.lz_256.ratio_25
  value: 153600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: 0.11987333259193408
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -1.1212470438624424
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: -1.975767827171571
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: 1.4214462323104329
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: -0.06570226058274863
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: -1.3181147706656484
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3043872395258572
  stderr: 0.001803248027474876
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11075367064443764
  stderr: 0.0017791459215421633
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04848812385144141
  stderr: 0.0021033328515917956
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.0223853161993377
  stderr: 0.007065788793603378
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: 0.08928314734860932
  stderr: 0.19337354315980093
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.017059753071796357
  stderr: 0.004716595710678559
  headline: true
- name: spread_fit.main.amplitude
  value: -25.14023155646046
  stderr: 4.312549731644291
- name: spread_fit.main.exponent
  value: 1.6128328627343238
  stderr: 0.06682374331892277
- name: spread_fit.main.chi2
  value: 0.9012326801021497
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.6372352769388736
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.89121994977997
  stderr: 0.002596856408543626
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 4.634682222959619
  stderr: 9.781036872548553
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.99010537542384
  stderr: 0.8007692655948075
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 1059.9194830050924
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 6.940785684114872e-231
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8724543185105575
  stderr: 0.0027032542270356225
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -38.41073396036404
  stderr: 9.450277969922755
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.9953137315643887
  stderr: 0.09432965315131495
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 922.726470578121
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 4.290350377761255e-201
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8478426960695854
  stderr: 0.0024966939904945006
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -58.47403134201289
  stderr: 9.932196114344578
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 1.9780659324119507
  stderr: 0.06429896822670537
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 416.8957287004109
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 2.9664890403931424e-91
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9760107943263902
  stderr: 0.0010750810406827613
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9740256456905267
  stderr: 0.0008151581364707114
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5017529148328339
  stderr: 0.00025643719883002285
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0017529148328339073
  stderr: 0.00025643719883002285
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11326017715876474
  stderr: 0.00010503641871842804
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7154462044506349
  stderr: 0.003968796080102191
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.0774053125
  stderr: 0.00006759855951751186
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: -0.6423583886922388
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.6974229053764488
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.34817853202392546
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.4997507938047519
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.1520660487873872
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -2.0198296405329925
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 45.06474947901423
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6950506527719794
  stderr: 0.0010024336110942913
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6668905722401982
  stderr: 0.0008400033559359741
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5754029742160256
  stderr: 0.0002677749993493131
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.0754029742160256
  stderr: 0.0002677749993493131
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13050286374268216
  stderr: 0.0001172631982227861
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9466875216646881
  stderr: 0.004185089015717522
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08332989583333333
  stderr: 0.00011287893678278939
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: -1.4504289028861799
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -1.1835386270667163
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 1.0370889821631557
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.4594977608171216
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.5358818158073295
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 0.4422411494019759
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9937763113971763
  stderr: 0.0019294301951921907
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9912146236563513
  stderr: 0.0008304427462058242
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5011153770019031
  stderr: 0.0003116961886960258
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0011153770019031173
  stderr: 0.0003116961886960258
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11446182965916701
  stderr: 0.00010180948224424726
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.685386026461174
  stderr: 0.004495396391783874
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08164005208333333
  stderr: 0.00006131102726692371
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: 0.6594301264271392
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 1.3408376694614939
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -1.812840219084345
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.1621570698722218
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.20863384972589974
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.22355446805144308
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 38.038056698526496
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9257926634711718
  stderr: 0.0017077192073357474
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9017663516422625
  stderr: 0.000989936161540953
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5548319972232264
  stderr: 0.00036573951218068227
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.0548319972232264
  stderr: 0.00036573951218068227
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.148089741366394
  stderr: 0.0001618659188904687
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.834798523217898
  stderr: 0.004608677279881965
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08520041666666667
  stderr: 0.00007053815128734972
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: 1.094250020782667
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 1.157502559421031
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5052193938109975
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.41699090151425605
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 1.124005463107635
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.7955775867265883
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9989185222723647
  stderr: 0.0013891952642888156
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9990544161744568
  stderr: 0.000649130412071207
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5003091510897826
  stderr: 0.00037339659146622557
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.00030915108978257777
  stderr: 0.00037339659146622557
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11546168834152601
  stderr: 0.00015564511551344646
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6676846906098971
  stderr: 0.0036477998087950493
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.0836928125
  stderr: 0.00004809746235942876
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: 0.31369136884902327
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 0.6300512533895524
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -0.6870835281361002
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -0.08221056561222284
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 1.2925964670766266
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 1.917632871331405
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 42.65366752584516
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9941420825197919
  stderr: 0.0010814767786125304
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9853625799572222
  stderr: 0.0005612646456601958
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5315613159805517
  stderr: 0.0004405601545347472
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.031561315980551674
  stderr: 0.0004405601545347472
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.160776416536344
  stderr: 0.00026832987472911926
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7166614880846935
  stderr: 0.004007864251024552
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.0859721875
  stderr: 0.00006868944618615811
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 1.2631071374947545
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -1.503173176890505
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.39474319887462866
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.5237324300874522
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.16881602305716756
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -1.1101981924438797
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0008629305502856
  stderr: 0.0009840569127061828
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9995748525771929
  stderr: 0.0004423172624080875
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5003042859242438
  stderr: 0.000547761990077092
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.00030428592424380785
  stderr: 0.000547761990077092
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11571075043141145
  stderr: 0.00014629386497461857
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6547288092630617
  stderr: 0.003712266887365976
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08472970052083334
  stderr: 0.00003847952934369141
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: 0.38683692220339433
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -0.0423118438750668
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 1.030448786793028
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.25732953905456185
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 1.6034134574641226
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: 0.3041066907595649
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 35.86661297477387
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 1.0004834696568041
  stderr: 0.0016897416174318312
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9973850439273204
  stderr: 0.0006705261570840366
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5141829071006514
  stderr: 0.0005994990768316158
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014182907100651398
  stderr: 0.0005994990768316158
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16756489619859827
  stderr: 0.00038083927700148843
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6703525161996937
  stderr: 0.003723204466141803
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08611493489583333
  stderr: 0.00003398065961890455
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: 0.2141869094130849
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -1.2036683023582504
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.1900710030862033
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.16850857097394456
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 1.6849313443512752
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -2.7061966891738427
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.28096014155441074
  stderr: 0.0014699225791473067
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06798364792600442
  stderr: 0.0025766268199378054
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.004776439752572803
  stderr: 0.001760527053186235
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.00037946089348150913
  stderr: 0.0019554014271054333
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.008236411410819211
  stderr: 0.002151921660365963
- name: spread_fit.elastic.amplitude
  value: -74.60857500240094
  stderr: 14.0064427389267
- name: spread_fit.elastic.exponent
  value: 2.002606075660004
  stderr: 0.06961463659032938
- name: spread_fit.elastic.chi2
  value: 14.96066804224794
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 0.00010977563700501697
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0015777877970813
  stderr: 0.0014718445028526522
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -2.72141813436857
  stderr: 3.248458018144733
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.6835749771140234
  stderr: 0.44512468991763315
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.02701047753320284
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.8694566880970032
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0120077289246878
  stderr: 0.0017116244816462345
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -68.67561229124152
  stderr: 8.106530977579375
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.939680919334316
  stderr: 0.04407003472185088
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 28.166005929102393
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 1.1134305989706341e-7
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9994437975483386
  stderr: 0.0012444149664885597
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9992518529701551
  stderr: 0.0006812967322181131
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.499818847059117
  stderr: 0.0002735501559820691
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.00018115294088300038
  stderr: 0.0002735501559820691
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10567348764083394
  stderr: 0.00012711003751943498
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6506482768871209
  stderr: 0.0023890684430041345
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08287291666666667
  stderr: 0.00006351458894820354
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: -1.518770295744771
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -1.5435780298195205
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.4467774193371476
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.09484816661640319
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -2.387360373058589
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.28980982486444967
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.350913802316925
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0012762987878596
  stderr: 0.001258769544037006
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.000034708387285
  stderr: 0.00045829037503256233
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.4996948444744544
  stderr: 0.0005669179159959968
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.00030515552554560843
  stderr: 0.0005669179159959968
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10357022113412345
  stderr: 0.00011538150112580863
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6526514117052682
  stderr: 0.004035122892570345
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.085103046875
  stderr: 0.00004307908130932506
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.7300907157357848
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.7647683591563962
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.3730493915135916
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.10725958910032561
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: -1.7934452196600243
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.5660110915897001
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 2.882597563178441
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
  value: 1.0647320421260766
  stderr: 0.011570247196462437
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2251939428004286
  stderr: 0.006791596485744773
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.572386340900365
  stderr: 0.00018000753077455542
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.072386340900365
  stderr: 0.00018000753077455542
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.31650025762531003
  stderr: 0.0018217178408251181
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.9992687677392068
  stderr: 0.01136048866520825
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14681934895833335
  stderr: 0.0001688491605465919
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: -0.43780024789759453
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: -1.172828774085336
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.21402378061524824
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 1.2951816482870904
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.9658887750511375
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.2008716133297722
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 56.11262142175273
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9722051818781088
  stderr: 0.01279090205924517
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.139593600630195
  stderr: 0.011599585080822497
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5844032163387856
  stderr: 0.00035257158867424784
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08440321633878556
  stderr: 0.00035257158867424784
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17843451663934404
  stderr: 0.0015894378381409128
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9560067270217921
  stderr: 0.010411733875812504
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.144550625
  stderr: 0.00025846108232457145
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: 0.6214225273783277
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1944177248081114
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.359205671801857
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.8458306520968036
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: -1.0145801225885387
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -1.1772972530070667
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.09252686024796786
  stderr: 0.01724754462746652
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
  value: 1.0136377564463568
  stderr: 0.005944816838311106
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0852202838467844
  stderr: 0.0029772432025903938
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5580164370973701
  stderr: 0.0001672551556171834
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.058016437097370144
  stderr: 0.0001672551556171834
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3570561694297507
  stderr: 0.00125299249745807
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.57300129301139
  stderr: 0.8444823725158714
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15629854817708333
  stderr: 0.00019097924224836113
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 153600000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: 1.5562835241242414
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.4199238002582273
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: -0.3179732358154634
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: -0.926165775012275
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.8049360784425426
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.5496253862363619
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 42.9812671760648
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9936895124102845
  stderr: 0.0035910488426018324
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0311297739640597
  stderr: 0.0027756108971803803
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5712472212931431
  stderr: 0.0002740799722600435
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07124722129314309
  stderr: 0.0002740799722600435
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23484341491791608
  stderr: 0.0017910606037302448
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 45.2436742788099
  stderr: 1.1783092891690155
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14867360677083333
  stderr: 0.00028011723543612755
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 153600000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: -1.1142575488219677
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: -0.6306421478437967
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.5430325811958371
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -1.273363112456905
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -1.8395645278406465
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -1.0174045080306264
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.019948244036072316
  stderr: 0.0069452486658880125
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
  value: 0.9083802109402797
  stderr: 0.001109898657666329
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9204925798108603
  stderr: 0.0006108072011589504
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5244590833380135
  stderr: 0.00021347413994430783
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.0244590833380135
  stderr: 0.00021347413994430783
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12566474012498502
  stderr: 0.0001449520443773597
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8838319504232608
  stderr: 0.003018065985093936
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08871088541666666
  stderr: 0.0000627046403835998
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: 0.32532784592493835
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -1.4444416281093562
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -1.677524566685521
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -1.6319556657422913
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -1.392338950304087
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.5211640678137394
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 90.04720224540075
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7896263957517039
  stderr: 0.0018506380186714662
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7557774593811017
  stderr: 0.0008026129735243509
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.566594545955667
  stderr: 0.00026081758405594667
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06659454595566705
  stderr: 0.00026081758405594667
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11802106292659517
  stderr: 0.00013580456803540135
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1739574506237458
  stderr: 0.00672853905118015
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.0902265625
  stderr: 0.000048439829693078444
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: 0.05636256293114135
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.08145777003926641
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 1.0950562205464578
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.12283843676067865
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 0.202339272268088
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -1.3390844041477037
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9337862487566142
  stderr: 0.005447152909304867
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.075103531762085
  stderr: 0.004316913812531264
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.56000560305829
  stderr: 0.0003172233464351807
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06000560305828995
  stderr: 0.0003172233464351807
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36859019935069665
  stderr: 0.0014494669304863557
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.6649364903292385
  stderr: 0.1387835566491814
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15199580729166667
  stderr: 0.00014492231550047857
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: -0.5401720933412122
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -2.091148338778034
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: -0.16666578464726764
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 1.9045749048793832
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 1.8376997747756865
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -0.1288504909027282
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 40.015247172745816
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9444355592516889
  stderr: 0.006009515050818284
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0528081632577828
  stderr: 0.0042460409233111744
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5763853474040578
  stderr: 0.0002632235302888023
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07638534740405778
  stderr: 0.0002632235302888023
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.21236553384185614
  stderr: 0.0017995608494909675
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.805923824446675
  stderr: 0.0983114087051723
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14258125
  stderr: 0.0001556801623008782
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: -1.532198507038733
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -1.9933374175664642
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -0.9671787770134356
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -1.111617729724253
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 1.9475334232693635
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 1.1642532396432892
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11875381518857575
  stderr: 0.002157947197324756
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: 0.010649310495074671
  stderr: 0.008110841261136847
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
