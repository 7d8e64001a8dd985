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
  value: 0.9132200578607261
  stderr: 0.0014179567749465264
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9128417259000463
  stderr: 0.0010520185397647492
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5088713342325789
  stderr: 0.00020855974849190922
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008871334232578909
  stderr: 0.00020855974849190922
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10746603470879906
  stderr: 0.00008316990813504126
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8270641898326602
  stderr: 0.0035212944236650634
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08054645833333333
  stderr: 0.00006141538047047607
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
  value: -0.8610295218292285
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -1.440214081605239
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.3036532563527888
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 0.2512779545408855
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.22381540799410116
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 2.5596237699593694
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 69.91287740146795
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7226812861377837
  stderr: 0.0011875156486128157
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7051463480557675
  stderr: 0.0009373805634140204
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5381525332953311
  stderr: 0.00037203675621280983
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03815253329533108
  stderr: 0.00037203675621280983
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11104333214638831
  stderr: 0.00009613252184164049
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9771094654445932
  stderr: 0.005106463343477266
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08415333333333333
  stderr: 0.00011005417437015415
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
  value: 1.3644093874894667
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 1.2412833774021401
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.2597391489786941
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -0.9979097242460095
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.0031353130304149174
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.589113113101653
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6046278178849639
  stderr: 0.0011421433605162483
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5794179423688445
  stderr: 0.0009188549057203729
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5718027636472427
  stderr: 0.00036482320178322133
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.0718027636472427
  stderr: 0.00036482320178322133
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.1253275909163889
  stderr: 0.00012101315904668385
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1368639488303252
  stderr: 0.005012407059180158
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08687979166666666
  stderr: 0.00007543160917040705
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
  value: -1.4202108342027657
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.5932552625464275
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.23728596268292274
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.2707726310244529
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.646922193583913
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -0.28495017296746084
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.9001132214356563
  stderr: 0.0012593932153704547
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9069310745228707
  stderr: 0.001128593435381012
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5253703079889702
  stderr: 0.0002694225051997245
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02537030798897022
  stderr: 0.0002694225051997245
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12019529138755963
  stderr: 0.00011086401188477715
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9267517941489258
  stderr: 0.00499043309632403
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08707598958333333
  stderr: 0.00005876685232834083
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
  value: 1.6557576702873928
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.593024502590306
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.28762357484223205
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -1.7366624225570508
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 1.7343040361710413
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -2.192429374135574
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 83.4632809613197
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.835389152569977
  stderr: 0.0011498654760646932
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8192275407718433
  stderr: 0.0007306423172855948
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5426016990581468
  stderr: 0.0002462060098742714
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042601699058146814
  stderr: 0.0002462060098742714
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.1139120449432326
  stderr: 0.00010569037197279141
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0706146838989212
  stderr: 0.00805832581202497
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08813973958333333
  stderr: 0.00008771286009531064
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
  value: -0.8496749652185897
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -1.2852131674919953
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.956935051981076
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.18722013626955755
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -0.4625973430333938
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.28803591167406467
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7881203281801593
  stderr: 0.0009998506591100426
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7600674190092925
  stderr: 0.0005640218380445933
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.564347026410733
  stderr: 0.00027398029383881526
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06434702641073298
  stderr: 0.00027398029383881526
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12402917385009586
  stderr: 0.00015895767103840783
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.223473230730085
  stderr: 0.006383998163881273
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08934088541666667
  stderr: 0.00005034869550047486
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
  value: -2.3575851107999957
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -1.0870609940589127
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.7176101866213395
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.2837003150694184
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -2.085729008919848
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -1.721496635538671
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.875617315876793
  stderr: 0.0010219947688367653
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9184303844964707
  stderr: 0.0006701587835094296
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5559970802200038
  stderr: 0.0002570235005084316
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.055997080220003825
  stderr: 0.0002570235005084316
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.1740764763064156
  stderr: 0.00022271806724728663
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6263008782283634
  stderr: 0.020695022987974654
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.100391640625
  stderr: 0.000054324828768814315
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
  value: -1.267290488008811
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.8741693187730252
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.6285858947812121
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -1.9833025716423238
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.3755265641306829
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.8105999976033408
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 101.0392664042699
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8507040383152977
  stderr: 0.001148059884439435
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8689033641914838
  stderr: 0.0007783642088960355
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5635595983940546
  stderr: 0.00022081851806888682
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06355959839405456
  stderr: 0.00022081851806888682
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16125940239666267
  stderr: 0.00020430752218660814
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7548450122203603
  stderr: 0.013350790774416824
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09913981770833333
  stderr: 0.0000753995814819893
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
  value: -0.14807302199943345
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -1.4884338966800752
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.0851273517944521
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.2500794159761448
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.32655853152321324
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.0168385678429981
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8234912439477537
  stderr: 0.001193124352711706
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.819087729675209
  stderr: 0.0009779780566651973
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5733619431023272
  stderr: 0.00022962181540272532
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07336194310232724
  stderr: 0.00022962181540272532
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1354008557606726
  stderr: 0.00016653942804259827
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6904065156106118
  stderr: 0.01366322247005226
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09567247395833334
  stderr: 0.00005087318378705392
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
  value: 1.3547020214827659
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 0.24677940589684302
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.30961491857664675
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.7449518142414023
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.796235963883984
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 2.2196365402353027
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9573499694979835
  stderr: 0.006459533470450549
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0968846546814268
  stderr: 0.005990857316012538
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5634420256743838
  stderr: 0.00022765818357098564
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06344202567438384
  stderr: 0.00022765818357098564
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3469606018077105
  stderr: 0.0016786819948399776
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.616305362347086
  stderr: 0.13987205538058572
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14985384114583333
  stderr: 0.00012633267737816354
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
  value: -0.970687905275532
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -1.6136691376311871
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -1.5265469250125183
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 1.055797226740116
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -1.1166623660597088
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.8356716402047616
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 37.44458022018195
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9682932874986114
  stderr: 0.004700758626778315
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0920049541993602
  stderr: 0.003965490078506742
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.567307520041848
  stderr: 0.0002720748212613687
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06730752004184803
  stderr: 0.0002720748212613687
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31262889888992407
  stderr: 0.001367200508429461
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.281221054411533
  stderr: 0.1228017289801139
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.148917578125
  stderr: 0.00011052081840212225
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
  value: -1.4805268276514274
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.5001503289169572
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.6988925996696421
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -1.459123259873594
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 1.7799832940766576
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.8215801151691388
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9178059933274287
  stderr: 0.005989387727844845
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0453802995015056
  stderr: 0.0055451921362584256
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.57677910914722
  stderr: 0.00028826394416822475
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07677910914721997
  stderr: 0.00028826394416822475
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20232886633414443
  stderr: 0.0018840452618838323
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.813920414012924
  stderr: 0.12893195348788178
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14234513020833334
  stderr: 0.00015720538227910726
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
  value: 1.6413624906894502
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 2.0294077705384344
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -1.3202362825195828
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.8019739512433514
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 0.17094463138825533
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.9870494725251023
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.3726837021917304
  stderr: 0.11668518064550203
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.498470395922817
  stderr: 0.14868554694699893
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5461008738632009
  stderr: 0.00016193140087566394
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04610087386320094
  stderr: 0.00016193140087566394
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5305802876054474
  stderr: 0.01824927519672791
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.3423635229204844
  stderr: 0.07608701002718421
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.1955032421875
  stderr: 0.0006146015817143544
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
  value: 0.5237839966034613
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: -0.6293932465455011
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 1.1905690058360494
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -0.01737305841218657
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -1.0261873676324065
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.9490751960747325
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 24.921275417006765
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 2.9606390513338394
  stderr: 0.16502973365756118
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.3935329366642675
  stderr: 0.1381210215779643
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5460945788343041
  stderr: 0.00015848117354168322
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04609457883430412
  stderr: 0.00015848117354168322
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5257382237043773
  stderr: 0.015946554199099235
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.4464930174279753
  stderr: 0.05736261416958316
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.195708203125
  stderr: 0.0006990486090005382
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
  value: -1.0335192354006626
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -0.8840753907061653
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.4219525126742867
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: 0.19678950876769408
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.14972019278532828
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: -0.07384603613856662
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 2.9496112461283133
  stderr: 0.1377752223617974
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.753328025364124
  stderr: 0.12577493387373564
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5500986064016298
  stderr: 0.0006779142382201866
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.050098606401629775
  stderr: 0.0006779142382201866
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.4104214926696967
  stderr: 0.022461406349533163
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.433051276531191
  stderr: 0.08024159529386185
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.19971065104166666
  stderr: 0.0011278252175194463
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
  value: 0.45785271719313875
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: 1.4765949918774286
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.26497541977145067
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -1.635587255397343
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 1.000510179901703
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.7706661819487837
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30859223997576224
  stderr: 0.001820739649589722
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.111992893255497
  stderr: 0.001608033771860504
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.052126071929039286
  stderr: 0.0015709930071656718
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.03954397617055472
  stderr: 0.008808991883883725
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.42307245606341715
  stderr: 0.1805476205301974
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.026749287403578056
  stderr: 0.003633416337326565
  headline: true
- name: spread_fit.main.amplitude
  value: -33.93261701865706
  stderr: 5.553340384168336
- name: spread_fit.main.exponent
  value: 1.7278767478986259
  stderr: 0.06273137392526673
- name: spread_fit.main.chi2
  value: 5.13744250520714
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.07663347765530482
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8600377402592587
  stderr: 0.011982666992117606
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.3800987644110858
  stderr: 0.1842631644508326
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.6969279553983989
  stderr: 0.2481966254035094
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 684.3535170668551
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 2.4804012034696883e-149
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8699832646026165
  stderr: 0.0022046027689484565
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -31.97312887802779
  stderr: 7.660283782047158
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.9415823728912704
  stderr: 0.09068789165094832
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 697.4701745415832
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 3.5178389425684442e-152
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.840581164034286
  stderr: 0.0020515901569824677
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -87.86128520773997
  stderr: 13.604730640791981
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.1353927133065698
  stderr: 0.05833897880443637
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 431.0694312500999
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 2.480060900157076e-94
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.973988295192686
  stderr: 0.0015449894824256184
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9728332859969756
  stderr: 0.00118392624007757
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5012794005950425
  stderr: 0.00019387090841387677
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0012794005950425014
  stderr: 0.00019387090841387677
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11308006196206988
  stderr: 0.00010141523378374194
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7172302800305912
  stderr: 0.0020645604394222638
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07755197916666667
  stderr: 0.00007807822210681485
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
  value: -0.41028751576115374
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.48922554443982263
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.4102905887393406
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -0.9399992421246908
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -1.0835282219382572
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.09266935946695223
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 41.69645173104378
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6952325007104322
  stderr: 0.0010158889166162074
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6673127285064521
  stderr: 0.0008826053992215113
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.575540776827519
  stderr: 0.00014187777619232878
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07554077682751903
  stderr: 0.00014187777619232878
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13052199827363922
  stderr: 0.0001760812389380139
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.946787111634635
  stderr: 0.004707706600187478
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08334291666666667
  stderr: 0.0000961925032691487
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
  value: 0.8182738682624919
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.07642535950655395
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -0.26603612679407485
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.03196871317720728
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.15582798932113334
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 1.0341565992359913
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9930015984931864
  stderr: 0.0018911114796905687
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9914100422593173
  stderr: 0.0010860012588665689
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.501336864757316
  stderr: 0.00039938301909843405
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0013368647573159809
  stderr: 0.00039938301909843405
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11434097094255836
  stderr: 0.00010594140981972738
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6839928340724061
  stderr: 0.0032665445710260187
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08171635416666667
  stderr: 0.00005727526911806086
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
  value: 1.0068248375865712
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 1.0151999024746392
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.3636001762731919
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.2899036358775226
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.5006891351905605
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -0.28568472850954935
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 41.37052210165148
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9252246602629278
  stderr: 0.001440189107356697
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9018373606987531
  stderr: 0.0007675528750322927
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.556140632872626
  stderr: 0.0002537229173635867
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05614063287262605
  stderr: 0.0002537229173635867
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.1483723443945039
  stderr: 0.00017195025707658954
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8365347741846326
  stderr: 0.003063689286758363
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08525401041666666
  stderr: 0.00006889144619259306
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
  value: -1.1547812423072907
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -0.5056953753981411
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 1.181201772510594
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.5491958663912851
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -1.3857760898481128
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -0.42394155002911954
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9995608448891098
  stderr: 0.0011558951995297615
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9996123866936208
  stderr: 0.0006697975869082922
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5006476885394613
  stderr: 0.00039310967201521853
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0006476885394612886
  stderr: 0.00039310967201521853
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11548356662848171
  stderr: 0.00010160242034903708
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6616249790329137
  stderr: 0.0030353378584423137
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.083667109375
  stderr: 0.000053048480686711495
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
  value: -0.27939298681204555
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 0.11916064695146172
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.23204224317516733
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -1.7118864200415551
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -0.8913364392807686
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.41814888185303173
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 39.554688713273144
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9930055955710749
  stderr: 0.0013999105016402503
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9857064391022764
  stderr: 0.000732784571050157
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5311586935739906
  stderr: 0.00042941921114736555
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.031158693573990592
  stderr: 0.00042941921114736555
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16087705369849473
  stderr: 0.0002052067909626445
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7092988301038081
  stderr: 0.004165675925974555
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.086030234375
  stderr: 0.00004915062663188834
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
  value: 0.8841252273289526
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 0.4481154220268814
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.10054408904717235
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 2.4796199064906443
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.3129736662440677
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.9141758474920351
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0021472518539103
  stderr: 0.0014739066474713416
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9997406482493288
  stderr: 0.00034239857931952524
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.49941677963656494
  stderr: 0.0004679986275410734
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: -0.0005832203634350552
  stderr: 0.0004679986275410734
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11584154126125569
  stderr: 0.0001373985007573083
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6615892210144529
  stderr: 0.003801137588680896
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.0847860546875
  stderr: 0.000023671963572059576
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
  value: 0.7126712987380235
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 0.05156948896084034
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.3858603599924823
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 1.2499009187172898
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.9917881852049186
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: 0.1423573387892023
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 55.55903402319107
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.997164408456952
  stderr: 0.0013261736333254944
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9978138258431755
  stderr: 0.00043436069001690403
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5158170749039783
  stderr: 0.00045197173261621353
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.015817074903978323
  stderr: 0.00045197173261621353
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16775251445213302
  stderr: 0.00035753566102604914
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6761688896175755
  stderr: 0.004480109346559766
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08614171875
  stderr: 0.000019177302114148246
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
  value: -0.4860138328282292
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: 0.09098441700569061
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.9508925084893294
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.9676713352362794
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -0.21875370795588617
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 1.1608244570951243
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27875579448225385
  stderr: 0.0018490599751520857
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06777693823025854
  stderr: 0.002377066951847661
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.0065552493180348614
  stderr: 0.0018154457097083912
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.004982843396958314
  stderr: 0.001982709588212039
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.0037278542828691197
  stderr: 0.0020908447034011174
- name: spread_fit.elastic.amplitude
  value: -85.54073756349189
  stderr: 16.233431360605845
- name: spread_fit.elastic.exponent
  value: 2.0602679526330623
  stderr: 0.07014023662091654
- name: spread_fit.elastic.chi2
  value: 19.170890428931905
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 0.000011952222076054496
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0034132536692564
  stderr: 0.002282764532177929
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -1.7940155096553416
  stderr: 1.8495680920359128
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.4826429240673626
  stderr: 0.39216256170846375
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.012284002670967343
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.9117486018232543
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0060569102168673
  stderr: 0.001450083254660516
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -77.77783512109438
  stderr: 8.006185696866693
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9916089226538949
  stderr: 0.0382519096147708
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 34.54032706210969
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 4.1751115486823e-9
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.001574382430081
  stderr: 0.0010440714369954857
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0010514833620634
  stderr: 0.0005863559666869994
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.49980130479777757
  stderr: 0.0003189770370389138
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.00019869520222243198
  stderr: 0.0003189770370389138
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10555823401481619
  stderr: 0.00011308753778147159
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6552136402648682
  stderr: 0.00310833237515477
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.0827753125
  stderr: 0.00005519634959036559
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
  value: -0.3244060289632451
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -0.6485902102164834
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.07231442029480178
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 1.4438103162866611
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.9226791888141513
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.45052359761770494
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.8283414208473165
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9995617946612222
  stderr: 0.0013255648036857237
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9996707220575052
  stderr: 0.0004245056252700875
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.499993340172253
  stderr: 0.0007947635041616854
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -6.659827747002023e-6
  stderr: 0.0007947635041616854
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10371444276485553
  stderr: 0.00015391152538866444
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6465290438239037
  stderr: 0.0041857599743015395
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08510805989583334
  stderr: 0.00003239185688545352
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
  value: -2.4087260866602502
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: -0.8010495998248982
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.40948627221685957
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.1217127811867524
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: -1.5157290992405998
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.3767032310147146
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 4.122971500216888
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
  value: 1.0505082855802264
  stderr: 0.011341817746682055
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2208595772411774
  stderr: 0.007781852676771316
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5725084092969397
  stderr: 0.00032355126837764486
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07250840929693969
  stderr: 0.00032355126837764486
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.31531228380475435
  stderr: 0.0020362251213397577
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.9979330600625653
  stderr: 0.008347265773863723
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.146853671875
  stderr: 0.0001105113340165081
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
  value: -0.8549046136277542
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: -0.9510263170945628
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.17592705492242613
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 1.6523313239567918
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.2607920613740038
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.07300405390639506
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 40.8065446711526
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9530427251630191
  stderr: 0.013070482644890007
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1115571358365344
  stderr: 0.010569658962432001
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5830534890165711
  stderr: 0.000297809642598934
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08305348901657106
  stderr: 0.000297809642598934
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.1754063591829857
  stderr: 0.0024173712878564238
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9699439986014285
  stderr: 0.008413230194657364
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.145410078125
  stderr: 0.00021760018651867022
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
  value: -1.5871803173916064
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: -1.9117090151905027
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: -0.412833805403597
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.7645692020637227
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 1.2424034490936349
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -0.6269990911067496
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.09746556041720722
  stderr: 0.01730532710957302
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
  value: 0.996554139403514
  stderr: 0.005114294461590051
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0862352661307066
  stderr: 0.0024266978407778556
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.557894229248164
  stderr: 0.00020474806876733486
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05789422924816401
  stderr: 0.00020474806876733486
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35503068738788307
  stderr: 0.000985013940105979
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 27.742020954607327
  stderr: 0.9293542348313697
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15630399088541666
  stderr: 0.000230737083612675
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
  value: -0.7334013265494488
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -1.2262897227283558
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.3377081745824198
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.5123052275405068
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.29605774842711396
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.4374634738057807
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 51.674532370855175
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.98079295092873
  stderr: 0.004224649053749343
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0273192903634651
  stderr: 0.0035854005941045068
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5706919181685353
  stderr: 0.0003549226811260123
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07069191816853526
  stderr: 0.0003549226811260123
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23142929503557397
  stderr: 0.0017088785284351095
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 43.927988542556605
  stderr: 0.711293686264395
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14844399088541665
  stderr: 0.00012488983778481826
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
  value: 0.32551913006162403
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 0.4337857449629139
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.052833345253832625
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -0.5597701228938906
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -0.9158994659438836
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -0.24957955491684422
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.015761188474784027
  stderr: 0.006633526020691853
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
  value: 0.9114599358235309
  stderr: 0.0013618484318077917
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9225777299117084
  stderr: 0.0008991881974345265
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5248218800944848
  stderr: 0.00027301996822924607
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024821880094484827
  stderr: 0.00027301996822924607
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.1257487335265466
  stderr: 0.00010883492720052394
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8817334262914482
  stderr: 0.005564136308055841
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08879536458333333
  stderr: 0.000059999902042261855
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
  value: 0.6439512973741108
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.18914209363872286
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -1.1684537769150645
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -1.4262413674536762
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.6765703723894059
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 1.6364776643196628
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 62.047893812219385
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7880298338092703
  stderr: 0.0010678114771700221
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7556301934364499
  stderr: 0.0006967673602466518
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5666761087444171
  stderr: 0.0002970265783176167
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.0666761087444171
  stderr: 0.0002970265783176167
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11813340263557146
  stderr: 0.00016510624382813698
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1723795115023576
  stderr: 0.008125442352408212
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09030505208333334
  stderr: 0.00008449918737110621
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
  value: 0.24701995345296301
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.777946742812104
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.6947363095666832
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.35141916802290735
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.0910253424382654
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.42116341968430493
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9474066947584306
  stderr: 0.004598037135133895
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0794433099907472
  stderr: 0.004091159229673283
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5602557225014381
  stderr: 0.00025844772054309695
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06025572250143807
  stderr: 0.00025844772054309695
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3668732180434732
  stderr: 0.001467244628845763
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.910352352258953
  stderr: 0.1476649901295897
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.151932890625
  stderr: 0.00013783806671990303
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
  value: -0.3391810614066076
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -0.8248248209175524
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 1.132922627451667
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: -0.015860652137831343
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 0.912560466933102
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -1.0993891664211433
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 39.26017136301953
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9500361660981778
  stderr: 0.0072940181322521365
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0553049693394716
  stderr: 0.004937996481710528
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5765320826036475
  stderr: 0.00026544022908363025
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07653208260364752
  stderr: 0.00026544022908363025
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20856925830696738
  stderr: 0.0016304789014770632
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.049913417679395
  stderr: 0.09738339253710071
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14292647135416667
  stderr: 0.00016573817812459693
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
  value: -0.04124447169149109
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.16690947565642297
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -0.9327031130621667
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -0.5646488852401031
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 0.03473547196924063
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 1.0834868868447953
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.12343010201426063
  stderr: 0.001730564214929156
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: 0.0026294713397471137
  stderr: 0.00862233413929739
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
