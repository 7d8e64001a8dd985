target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+e32fec79070f.src-3d29b0a489463523
replicas: 32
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
  value: 0.9109708569556177
  stderr: 0.0008365586051174777
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.911796173182907
  stderr: 0.0007483173203365881
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5084685150956156
  stderr: 0.00015594028504520318
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008468515095615636
  stderr: 0.00015594028504520318
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10742977971992246
  stderr: 0.00006526736425981034
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8321010156522856
  stderr: 0.0027470088213667463
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08059833333333333
  stderr: 0.00007557363513790367
- name: sampled_collisions.main.lz_16.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: 1.4992890201092224
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 1.3384639775277676
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 2.6312400707077237
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 0.830852209754401
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.9443920744666259
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 1.075412553073014
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 78.17143490674795
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7197590451641703
  stderr: 0.0006974936484107004
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7024688390885819
  stderr: 0.0005289368825211919
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5378678570145248
  stderr: 0.00013829920196196068
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.037867857014524775
  stderr: 0.00013829920196196068
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11103155502904766
  stderr: 0.00006622713033130184
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9728518921492172
  stderr: 0.003694797237155269
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08421088541666667
  stderr: 0.00006908143409158726
- name: sampled_collisions.main.lz_16.ratio_5
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: 1.117568609839526
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 1.658281682265766
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.23425237311196573
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -0.17191109171110655
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.8345673834446383
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -0.20117818886198427
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6034286180219577
  stderr: 0.0006341526612369446
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5784094567056277
  stderr: 0.0005070328836111957
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5717460356839873
  stderr: 0.00017087950549286228
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.0717460356839873
  stderr: 0.00017087950549286228
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12537529649415327
  stderr: 0.00010501275404312257
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1421999137455738
  stderr: 0.0046438980980100025
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08700739583333333
  stderr: 0.00007450271734583298
- name: sampled_collisions.main.lz_16.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: 0.750440732044007
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.7279510585772816
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.6016619742486307
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.7822107517267628
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -1.2098335961377
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.675904920910559
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8990725974619123
  stderr: 0.0009817427775535431
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9057636420991271
  stderr: 0.0005473592222894404
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5254223739209504
  stderr: 0.00016835055184230305
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02542237392095037
  stderr: 0.00016835055184230305
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.1201473676637079
  stderr: 0.0000679357140687447
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9263823484747316
  stderr: 0.004559954869488397
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08711291666666666
  stderr: 0.00005103014462885927
- name: sampled_collisions.main.lz_32.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: -0.516232253899104
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -0.6131583291199928
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -1.620024050140192
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.9050871114794987
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.18331971616749654
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.4228182478066032
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 103.1525403614436
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8369312470705437
  stderr: 0.0009083217668026139
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8208314827815232
  stderr: 0.0005594958516847927
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.542483249757721
  stderr: 0.00016099893287772535
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042483249757721
  stderr: 0.00016099893287772535
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11362446190827041
  stderr: 0.00006861482254524285
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.077755723290335
  stderr: 0.0042655133980913276
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08818348958333333
  stderr: 0.00005831420622357334
- name: sampled_collisions.main.lz_32.ratio_5
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: -2.3900710220616204
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.8126766578636495
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.6909816592253448
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.5273354268161432
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -0.28097183194860864
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -1.2180114736417154
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7875927930331617
  stderr: 0.0007337288667148288
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7596632792430164
  stderr: 0.0004858534839984562
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5638493252169003
  stderr: 0.00019689664542164918
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06384932521690034
  stderr: 0.00019689664542164918
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12403782851268416
  stderr: 0.00011337024093635382
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2013703308113917
  stderr: 0.005451502708473285
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08925247395833333
  stderr: 0.00004005595542259788
- name: sampled_collisions.main.lz_32.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: 0.8197461111372603
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: 0.44845922436905544
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.6622734156246367
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.5394452463343155
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.4855391257475132
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -1.1707691472823694
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8745300488272449
  stderr: 0.000883559939253623
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9179719209712397
  stderr: 0.0005237343576286195
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5562230082510592
  stderr: 0.00023913178362652937
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05622300825105919
  stderr: 0.00023913178362652937
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.174127457981922
  stderr: 0.00014144834829678092
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6590491308259299
  stderr: 0.013514710036145617
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10043502604166667
  stderr: 0.00003468386682947228
- name: sampled_collisions.main.lz_64.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: 1.1169956381840367
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 2.1070275534142446
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.6481151390489177
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 0.7505446087375199
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 0.28810799128485765
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.8273480882716523
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 131.6757032548392
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8527680868001456
  stderr: 0.0010170601422454376
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8696323792734486
  stderr: 0.0006168014990916489
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5636196493902274
  stderr: 0.00021361654365700022
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06361964939022735
  stderr: 0.00021361654365700022
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.1611471192214411
  stderr: 0.00011476924870695076
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7532994285977301
  stderr: 0.012296838221458356
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09915291666666666
  stderr: 0.00003998896839787175
- name: sampled_collisions.main.lz_64.ratio_5
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: 2.0287436543897974
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 1.9800323276333263
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 1.4054260667064127
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.07579261409718756
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.6755957213675154
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -2.5628126312351918
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.823196344052185
  stderr: 0.0008395804677009045
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8191033442267064
  stderr: 0.0006710374937268249
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5737576631019269
  stderr: 0.00024032698018202264
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07375766310192688
  stderr: 0.00024032698018202264
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13554290994855173
  stderr: 0.00010884350035309694
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6860829048201162
  stderr: 0.00978561826479679
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09567380208333333
  stderr: 0.000055389970370314586
- name: sampled_collisions.main.lz_64.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: -0.5430104464876677
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -0.7611054640946036
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 1.174206041158822
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -3.4979861397261494
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -0.8655659002139697
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 0.2822711260996817
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9547223715809046
  stderr: 0.004182974433013775
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0932230713267566
  stderr: 0.003452647104620653
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5634705005411732
  stderr: 0.0001578989237080181
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.0634705005411732
  stderr: 0.0001578989237080181
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3490695284901922
  stderr: 0.0012519708181522547
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.668152547401777
  stderr: 0.06413570382099343
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14994843098958333
  stderr: 0.00009056350602226422
- name: sampled_collisions.main.lz_128.ratio_1
  value: 153600000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: 2.057670925947854
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.48602894267693486
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.14748049350799974
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.35747670476931387
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 0.24621442814342537
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -1.015890932281839
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 58.96363728623323
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9675464446388892
  stderr: 0.003742281720023388
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0909120470043407
  stderr: 0.002841979704881768
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5680341742167991
  stderr: 0.00015137319719261632
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06803417421679914
  stderr: 0.00015137319719261632
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3155542291867285
  stderr: 0.0013056483776440965
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.018901617136693
  stderr: 0.07309150786736768
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14871236979166666
  stderr: 0.00007086826339069828
- name: sampled_collisions.main.lz_128.ratio_5
  value: 153600000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: 0.9114798869463018
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 0.200456931718659
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.25855141993114084
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.005022879959407283
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.0714404185274855
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: -0.6014001887502997
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.932802213603473
  stderr: 0.0038967681877912215
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0541107137457888
  stderr: 0.003135264133281776
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5768305678019897
  stderr: 0.00018899497454752796
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07683056780198971
  stderr: 0.00018899497454752796
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20010871116702098
  stderr: 0.001103560215955808
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.840768883286257
  stderr: 0.06720265573021485
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14256895182291668
  stderr: 0.00008775646432880502
- name: sampled_collisions.main.lz_128.ratio_25
  value: 153600000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: 0.6634028954420108
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 0.1310878319679688
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.40460369029849985
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.45908871954027003
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 0.5598792648960645
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.05418363076913459
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 2.2432529784260935
  stderr: 0.08761239609094763
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.062011294987427
  stderr: 0.06222257333223652
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5450495820262835
  stderr: 0.00012333494900540807
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04504958202628351
  stderr: 0.00012333494900540807
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5365468128020862
  stderr: 0.008609481658955384
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.249195571464799
  stderr: 0.056289125523114214
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.20907385416666666
  stderr: 0.00046455142241377893
- name: sampled_collisions.main.lz_256.ratio_1
  value: 307200000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: 4.690907813605167
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 4.545141184745285
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 4.1490679384070726
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -2.297514961185634
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -0.4125158836845021
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -10.90184800774597
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 25.574668813425088
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 2.3005129943443854
  stderr: 0.13559810918621482
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.2431623072382267
  stderr: 0.08597374392060776
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5459882007286384
  stderr: 0.00015891247445296694
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.045988200728638406
  stderr: 0.00015891247445296694
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.4925950359267143
  stderr: 0.009497253850352019
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.253349912862846
  stderr: 0.046267341213196624
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.20767486979166666
  stderr: 0.0005276364777067558
- name: sampled_collisions.main.lz_256.ratio_5
  value: 307200000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: 2.9737181564922897
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 2.69734570254999
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 1.6165666674029755
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -1.252415005441784
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -2.2715392676503656
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: -9.923031920896264
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 2.0056505825566076
  stderr: 0.25631279312063804
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.3286459359870633
  stderr: 0.1870087997967784
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5503021183642306
  stderr: 0.00039668065292057617
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.0503021183642306
  stderr: 0.00039668065292057617
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3830194065541732
  stderr: 0.01141161215147
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.4772732638855386
  stderr: 0.04953375471570734
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.204925244140625
  stderr: 0.0006353570387568306
- name: sampled_collisions.main.lz_256.ratio_25
  value: 307200000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: 1.548317146174881
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: 0.7156525071135488
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.860584032084728
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: 0.5463979117090506
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: -1.0325199068388182
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: -4.625674540804833
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30754223893366006
  stderr: 0.0010497523029505574
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.1114798044287506
  stderr: 0.0012256332775872124
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.05133370477505994
  stderr: 0.0012188410593669445
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.02192015797743152
  stderr: 0.0057168240673147
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.23760239586948595
  stderr: 0.2708729958229504
- name: spread_fit.main.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.010158524606742152
  stderr: 0.007844719040162313
  headline: true
- name: spread_fit.main.amplitude
  value: -22.069029744777495
  stderr: 4.166188030899887
- name: spread_fit.main.exponent
  value: 1.553388437580638
  stderr: 0.07717463801434356
- name: spread_fit.main.chi2
  value: 1.4986823708543634e-27
  stderr: 0.0
- name: spread_fit.main.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8680761900379617
  stderr: 0.006642173800661238
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.43580093417413324
  stderr: 0.20231597163627824
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.8278860080408553
  stderr: 0.2187087414757767
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 468.6677561674525
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 6.247058649392898e-104
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8744442377017682
  stderr: 0.001908842840633985
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -31.39678134740953
  stderr: 5.715148077263462
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.9168300666164004
  stderr: 0.06943221641686491
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 785.3868805226725
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 8.114333169304424e-173
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.9863520656799278
  stderr: 0.008369525761382435
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -5.275336981699505
  stderr: 0.337457671225721
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 0.9460338363258475
  stderr: 0.03067212861243109
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 2.029323693674781e-28
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9763310147052244
  stderr: 0.0010524235033697335
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9742301735785925
  stderr: 0.0008373644103346875
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5016375255377501
  stderr: 0.0002000618919604183
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0016375255377500952
  stderr: 0.0002000618919604183
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11315505821661173
  stderr: 0.00005573092540918884
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7153636844386739
  stderr: 0.0018605332346733072
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07760286458333333
  stderr: 0.0000627204550306411
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: -1.3539876445093075
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -1.0952944802788294
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: -0.46449290085370787
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 2.339954459780252
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.7817061651447919
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.477039196764738
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 50.182415146332374
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6946086139267176
  stderr: 0.0008724093542088485
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6661904857802494
  stderr: 0.000721672105604277
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5749996957090987
  stderr: 0.00020329906175210836
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.0749996957090987
  stderr: 0.00020329906175210836
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.1305922190514796
  stderr: 0.00008536811811230401
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9411720369282429
  stderr: 0.0029098319306736465
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08346796875
  stderr: 0.00006741626353830154
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: -0.4084695314888019
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.3800350908245909
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 1.3494155434808877
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -1.2994662798330388
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.049861552546718355
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -0.10833107158291494
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9942266724572772
  stderr: 0.0008647006224538216
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9917814526850023
  stderr: 0.0004470407156196329
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5014390069899031
  stderr: 0.0002448761624017347
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0014390069899030689
  stderr: 0.0002448761624017347
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11465607337272724
  stderr: 0.0000681123874019986
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6840802712111421
  stderr: 0.002222326380107493
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08164703125
  stderr: 0.00005266465817546077
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -1.8687608508365359
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -2.6005050294903147
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -1.2361794325830333
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.10364143468696968
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -1.5922723140790367
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -1.0762474902576145
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 54.521700661687674
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9253582315092965
  stderr: 0.0010247724462331884
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9020215006854786
  stderr: 0.0007005866684037449
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.55576883061745
  stderr: 0.00024640355070277854
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05576883061744997
  stderr: 0.00024640355070277854
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14825093154213576
  stderr: 0.00012516151862771352
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8345357607560666
  stderr: 0.0028873620310624747
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08518940104166667
  stderr: 0.00004389197448819278
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: -0.5417216072294982
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -0.5929811082755856
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.6261075342458289
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.5596978705168141
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.6290435985612337
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 1.19214836958853
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.999394990113316
  stderr: 0.0009820401133358492
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9988788826853969
  stderr: 0.0003448631173337837
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5010802974516557
  stderr: 0.00030295717499390437
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0010802974516557207
  stderr: 0.00030295717499390437
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11527666446151011
  stderr: 0.00008858437064634928
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6625992503048344
  stderr: 0.0026270671162493928
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08380415364583334
  stderr: 0.000037699869117274974
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: -0.059838071972776276
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -1.3521339241810557
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -2.5003832648502735
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.34203620802640455
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -0.26754849567039235
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.539706474731823
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 50.40044765497602
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9933824608446062
  stderr: 0.0012503890263315884
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9858651025485936
  stderr: 0.0004682711426270186
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5311206627678439
  stderr: 0.0003389533964251752
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.031120662767843865
  stderr: 0.0003389533964251752
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.1609673080055721
  stderr: 0.00015348462257635048
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7137309771404721
  stderr: 0.0027784694696057818
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08593782552083333
  stderr: 0.00003645765040823037
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: -2.1088612223500527
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.4856477552608552
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.1556146840151265
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.5949890816454546
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.36467216644565364
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: 0.09213733218645312
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 0.9999224883375768
  stderr: 0.0009169199855685313
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9997505164692303
  stderr: 0.000287679770465352
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5007951482094265
  stderr: 0.00047021769691336674
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0007951482094264994
  stderr: 0.00047021769691336674
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11551727272806396
  stderr: 0.00008869741107800162
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6565704157898052
  stderr: 0.0030787149867526607
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08477006510416667
  stderr: 0.00002238304022720323
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 153600000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: -0.1723704180163396
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 0.6167010795783541
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 1.3180096439940712
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.21612907705656015
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.8229884535963371
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: 0.9300642376548274
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 48.899767126692126
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9983522012865063
  stderr: 0.0007321117280771966
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9972845471600612
  stderr: 0.0003204602439331413
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.515030096119626
  stderr: 0.0004556050333381379
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.015030096119626024
  stderr: 0.0004556050333381379
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16810623261134913
  stderr: 0.0003428045202232721
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.669310424265655
  stderr: 0.002217911066335773
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08613072916666667
  stderr: 0.0000191599085210251
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 153600000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: -0.9810657727390129
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.8840101685116539
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.19358851092140275
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.4193066446603852
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -0.7922178187493994
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 0.5737477379306999
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.28172240077850685
  stderr: 0.0013670015770861875
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06886844094798072
  stderr: 0.0013408451562469021
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.006012529268709765
  stderr: 0.0015899294013795534
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.0015702870510705402
  stderr: 0.0011733413153567783
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.005509821333426826
  stderr: 0.0013367959287709983
- name: spread_fit.elastic.amplitude
  value: -70.81689605799517
  stderr: 7.334865792571403
- name: spread_fit.elastic.exponent
  value: 1.9861662722676954
  stderr: 0.0382280945083812
- name: spread_fit.elastic.chi2
  value: 24.50614112770441
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 7.407336837468121e-7
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0005725322888028
  stderr: 0.0009998944780077003
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -5.6101558913386045
  stderr: 4.6860762137173655
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.963293903807254
  stderr: 0.3088223852609317
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.2711425731571239
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.6025663524565437
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.004995804837026
  stderr: 0.0008652624421253155
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -79.36569199774422
  stderr: 5.519000240796708
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9993914558653583
  stderr: 0.02560596526936561
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 48.702960176725476
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 2.9781657747290664e-12
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0002132453437589
  stderr: 0.0009709523983901369
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9996094483475603
  stderr: 0.0005639942146702342
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.4999393097592238
  stderr: 0.00021783603737687891
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.00006069024077620666
  stderr: 0.00021783603737687891
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10568221898753033
  stderr: 0.00008223043486467672
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6514435963835619
  stderr: 0.002062745872814914
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08284979166666667
  stderr: 0.00004485807155664811
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.4764384795885097
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.1451358966151528
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.9014113922094767
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.1636208966831886
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -1.692738261625814
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.4980806283706299
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.0739614731379743
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0009295469770954
  stderr: 0.0010104947019865585
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9997461996823809
  stderr: 0.0003224178540304551
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5001003468906015
  stderr: 0.0003166255065141123
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.00010034689060145485
  stderr: 0.0003166255065141123
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.1034317575798291
  stderr: 0.00010850384991380531
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.65192015425486
  stderr: 0.0022108465550523585
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08511643880208333
  stderr: 0.000023392295787576177
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 153600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 2.1663067532647404
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 2.207646351984745
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.28958106937941674
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.3816186697418623
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: -0.9555083850394379
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -1.6635903418852822
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.2243811312154333
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_1
  value: 1.0441334731775962
  stderr: 0.008019953603351716
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2142119520910615
  stderr: 0.007292526959416167
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5724740058342405
  stderr: 0.0001508026995769049
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07247400583424046
  stderr: 0.0001508026995769049
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.31559070555243907
  stderr: 0.0016288908538026688
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0007699491969555
  stderr: 0.007474905151113097
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14677205729166667
  stderr: 0.00010484889316874317
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: 0.11836251454120551
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: -0.12265965260369201
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.4102426742951573
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.951673085956709
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.11636601742912539
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 1.0973024392626731
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 44.0709924496708
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9741498516676608
  stderr: 0.007393562714002263
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1277054858017173
  stderr: 0.006322689286356662
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5838341713384955
  stderr: 0.00028117000311763584
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08383417133849547
  stderr: 0.00028117000311763584
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17786545620427066
  stderr: 0.0013238364974710742
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9531694357971272
  stderr: 0.006374425303813701
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.1446915234375
  stderr: 0.000189309215422652
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: 0.7501686207631529
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.943375765387255
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.17495228679167046
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -0.9839537772772275
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 1.72921729777483
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -0.02104304877322072
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.06998362150993542
  stderr: 0.010907998230922054
- name: spread_fit.lx_24.points
  value: 1.0
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_1
  value: 1.0028069300548026
  stderr: 0.0031271825719960122
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0868030894354106
  stderr: 0.0015352056258722815
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5580213804572226
  stderr: 0.00017640835608792507
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.058021380457222604
  stderr: 0.00017640835608792507
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3554425778911733
  stderr: 0.0007718124536561793
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 27.955698651870826
  stderr: 0.6542362008874713
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15614455729166668
  stderr: 0.0001823317253292497
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 307200000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: -1.5237977064752941
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.36346033903321534
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.7873523680670641
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: -0.4334062729071429
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: -0.2505891813268144
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -0.6219888263339747
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 72.55714579019167
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.983625148760344
  stderr: 0.0035182612560900827
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0252892537636704
  stderr: 0.002621264664308637
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5704054929061797
  stderr: 0.0002334206970047092
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.0704054929061797
  stderr: 0.0002334206970047092
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.2343823146134398
  stderr: 0.0012421429800222783
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 43.331615329866295
  stderr: 0.6142727748843506
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14838089192708334
  stderr: 0.0001335988209249422
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 307200000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: -1.3475711724053794
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: -1.0939685829413555
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.223653955894575
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: 1.359444974091193
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -0.9977399493123391
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -1.0658245547203018
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.019181781294458577
  stderr: 0.004707168268152325
- name: spread_fit.lx_96.points
  value: 1.0
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_1
  value: 0.9084359265563886
  stderr: 0.0009841990248073865
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9210760966767961
  stderr: 0.0006625292846122612
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5245688353444653
  stderr: 0.0001446268318046194
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.0245688353444653
  stderr: 0.0001446268318046194
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12561788562945322
  stderr: 0.00007901426799880628
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8735623769474788
  stderr: 0.002914191190772707
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.088700859375
  stderr: 0.000048140307409006396
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: 0.21248817113738047
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.6980335994854979
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.5551238364837254
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -1.0798165680751486
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 1.0958192065414973
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.06569029621957351
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 81.19312081473338
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7892881621296872
  stderr: 0.0007745881916778516
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7556003433751494
  stderr: 0.00039722558052392507
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5665611035720434
  stderr: 0.00019482934628512117
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06656110357204337
  stderr: 0.00019482934628512117
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11801158459978481
  stderr: 0.00013823502074863247
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1705757627872453
  stderr: 0.004475028665869659
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.0903425
  stderr: 0.00004793504205869084
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: 0.032596039384775614
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -0.15548711283685193
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.659204702762352
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.7526389620326467
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 0.42668449692759114
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -0.9445530113949567
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9442261551594997
  stderr: 0.003717901131707859
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0786205339408144
  stderr: 0.003123519279881615
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5603036032754122
  stderr: 0.00019400355144139097
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.060303603275412176
  stderr: 0.00019400355144139097
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3680293704283515
  stderr: 0.001169436604870839
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.536169089691353
  stderr: 0.0756699766139414
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15178005859375
  stderr: 0.00010236623413823953
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 153600000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: -0.19402628179066084
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -0.2684086717322906
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: -0.22606886906294238
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.040841020978472004
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 1.0633929638837751
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -0.2580720878464566
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 54.503589923800696
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9434544382235432
  stderr: 0.004899721908218801
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0539707632439885
  stderr: 0.003650196655428527
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5764773958971842
  stderr: 0.00018712241154584063
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07647739589718416
  stderr: 0.00018712241154584063
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20759370458105092
  stderr: 0.0013383046132507998
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.860746414850166
  stderr: 0.07444629870801044
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14284202473958332
  stderr: 0.00010908323268822596
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 153600000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: -0.19414068177530563
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: 0.16418738590369805
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -0.6123232743993674
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.6726041368065956
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -0.35600421266909865
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -1.3823093463499454
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11914776442670139
  stderr: 0.0012524514310417688
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.0007717169359564569
  stderr: 0.0061506148963362895
- name: spread_fit.maxwell.points
  value: 2.0
  stderr: 0.0
