target: height
quality: paper
seed: 1360080562164272678
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=1360080562164272678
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
  value: 0.9119621866298804
  stderr: 0.002272106061385615
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.912296768918599
  stderr: 0.0021893769993020866
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5093594818688444
  stderr: 0.0006894197801420184
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.009359481868844388
  stderr: 0.0006894197801420184
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10756575774848853
  stderr: 0.00017601725333113108
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8372066159415404
  stderr: 0.01020203942310601
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.0806425
  stderr: 0.00013280851573544466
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
  value: 0.8868657850980586
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 1.0601278074180083
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.31109400435959217
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 0.09129255403509026
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.721756579126466
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.18369089386902338
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 31.503701820401588
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7176336781281272
  stderr: 0.002050754846067324
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7010697633148052
  stderr: 0.0016282253353246117
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5372500351212733
  stderr: 0.0005821525780813053
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03725003512127334
  stderr: 0.0005821525780813053
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11114555703059657
  stderr: 0.00023009405695048477
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9956078208805355
  stderr: 0.006993466464447843
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08404541666666666
  stderr: 0.00013311957691962238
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
  value: -1.314305263657743
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -1.0891877628433517
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -0.20259001815055483
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 1.2184138030346152
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.03947026285181328
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -0.24605249231157525
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6083321174791192
  stderr: 0.0021312835022144648
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.581462998766129
  stderr: 0.0018855060079024264
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5717446097452912
  stderr: 0.000512912876733575
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07174460974529118
  stderr: 0.000512912876733575
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12551196764022998
  stderr: 0.00020345087788546486
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1334539339049476
  stderr: 0.010196284807094792
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08728833333333333
  stderr: 0.00017344707806385464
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
  value: 0.5759075815656618
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.34342596686552707
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.14952654015483613
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.12918290037641797
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -1.7919459235958095
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -0.04293198311826844
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.9019279892907579
  stderr: 0.002236187519962155
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9092754377907322
  stderr: 0.0022912332638043
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5248523961266145
  stderr: 0.0006235673031763805
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.024852396126614495
  stderr: 0.0006235673031763805
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.11999780368282387
  stderr: 0.00024382254051116597
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9101342228155987
  stderr: 0.013989408141693591
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08690625
  stderr: 0.00016506532797653178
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
  value: -0.7114995042404424
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -1.198410045322544
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.39361604559059626
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 1.021651847548609
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -1.324022713115843
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 0.1122747309850549
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 42.72804445407511
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8392102387787311
  stderr: 0.0024200977033964747
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8216543487572856
  stderr: 0.0017041036897269893
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5421350169937206
  stderr: 0.0004879633647544025
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042135016993720575
  stderr: 0.0004879633647544025
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.1139552377920472
  stderr: 0.0001901507192026775
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.068331059470872
  stderr: 0.015431227992733526
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08797791666666667
  stderr: 0.00015774096059092624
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
  value: -0.030144670483220018
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 0.35662214220607974
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.6725031692033365
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -1.463289516912277
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -0.9638823291696519
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -1.0233583006262363
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7854768892038444
  stderr: 0.002321539617777419
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7600778132902468
  stderr: 0.0015591296742994351
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5636173872334171
  stderr: 0.0006510088815104265
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06361738723341714
  stderr: 0.0006510088815104265
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.1250259425823886
  stderr: 0.00043656745711758663
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2297002856936443
  stderr: 0.009895061991334686
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08941791666666667
  stderr: 0.00009489900821009279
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
  value: 1.1149193454661737
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: 1.202762575068741
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5247451462424733
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.7946873118867336
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.7625777081484816
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.6866560552882832
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8716133857248889
  stderr: 0.0027765463314939147
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9184301566466819
  stderr: 0.001927179127780848
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5560831118172026
  stderr: 0.0004637508311518103
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.0560831118172026
  stderr: 0.0004637508311518103
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.1744099868084012
  stderr: 0.0003550988803636627
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.7040628765423034
  stderr: 0.033161276579517986
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.100555
  stderr: 0.00011565934174693081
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
  value: 0.3077825570658556
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.9352586900027534
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.7311758495483985
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -2.090998536376091
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.3314290195042791
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.03397762483446243
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 49.66166287343221
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8526172277374308
  stderr: 0.0027942794736007266
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8695619362583173
  stderr: 0.0013207578569388895
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5636758817248665
  stderr: 0.00045399001704026
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06367588172486649
  stderr: 0.00045399001704026
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16092463182811895
  stderr: 0.0002797021343811871
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7165423257947203
  stderr: 0.03441459089275326
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09922864583333334
  stderr: 0.00015409947625535892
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
  value: -0.35472430787129344
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.7280028821986919
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -0.4798959365225661
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.9504135188498244
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.04562958179792682
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 0.5263959863067734
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.821781151723562
  stderr: 0.003343230768294165
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8164279187353835
  stderr: 0.0014097387364307976
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5731309310462482
  stderr: 0.0005969701245326822
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07313093104624824
  stderr: 0.0005969701245326822
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13567550127272915
  stderr: 0.00034208658987678497
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.705199277066352
  stderr: 0.027515033636885573
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09559270833333333
  stderr: 0.0001327478355651128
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
  value: 0.7214743933794866
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 0.5658261766485126
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5126024963492285
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -1.394015580157043
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.08114769214034105
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 0.9452143524081321
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9626848956128562
  stderr: 0.009812406154895145
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0907040881464
  stderr: 0.008574304134791133
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5632658050999813
  stderr: 0.00042960365491900886
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06326580509998125
  stderr: 0.00042960365491900886
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3458859317828577
  stderr: 0.00326346652050435
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.875776766493307
  stderr: 0.21566792164126108
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14993786458333333
  stderr: 0.00020046013285801093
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
  value: -0.6743251179348372
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.706601953032685
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.7378022728773922
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.8482311861885755
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -0.5680920857194041
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.03665983663521582
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 18.823243491414043
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9642578083675168
  stderr: 0.00901113559196242
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0764308283313633
  stderr: 0.01051159535262091
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5675991714270738
  stderr: 0.00032040956091765343
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06759917142707383
  stderr: 0.00032040956091765343
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3163504531679199
  stderr: 0.004369192994446414
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 5.633781382265926
  stderr: 0.2137167107688808
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14885255208333334
  stderr: 0.00023984456131483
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
  value: -0.8541704572001667
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 0.14372352243507105
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.23869374573357438
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -1.034925318668838
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -0.8808185602984986
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.6880417047989302
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9161612660912175
  stderr: 0.013815036186127883
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0403903166206965
  stderr: 0.009917488005639559
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5766641278928597
  stderr: 0.0006143728226565199
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.0766641278928597
  stderr: 0.0006143728226565199
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.19852406060735653
  stderr: 0.005565648113048256
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.685006556715102
  stderr: 0.26808191100439693
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.142795
  stderr: 0.00033893066966946586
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
  value: -0.9606637733175148
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -1.3060874455432434
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -1.063929213752698
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.3476851366218278
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 0.3784155663452537
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 1.6323871546299307
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3036300691507612
  stderr: 0.003115258467767451
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.1164511000869135
  stderr: 0.003223364829079175
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04983223400132686
  stderr: 0.004345848766466811
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.04652362952163869
  stderr: 0.01694516271307676
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.01824564428779396
  stderr: 0.010290251470130019
  headline: true
- name: spread_fit.main.amplitude
  value: -20.786132940990214
  stderr: 6.816389599237214
- name: spread_fit.main.exponent
  value: 1.5465585240925819
  stderr: 0.1295977686856998
- name: spread_fit.main.chi2
  value: 1.1935511389871016
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.2746144180601582
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8727084232281602
  stderr: 0.016897293012346108
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.3979470339431846
  stderr: 0.48055072302771046
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.8226346632615579
  stderr: 0.5742063082282217
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 104.81746469430973
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 1.3392174423613787e-24
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8764962360706585
  stderr: 0.0050116502653511
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -35.07148433215577
  stderr: 16.78246589851105
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.9473103046382525
  stderr: 0.18207963984742243
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 125.8232738651152
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 3.3612221375078187e-29
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8434131507229299
  stderr: 0.005928313235507105
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -58.46258740843093
  stderr: 21.107541912212167
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 1.9897300643641858
  stderr: 0.13805799314539827
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 35.003102472955064
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 3.291804176931055e-9
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9758766759081554
  stderr: 0.0025323956450059967
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9737182242440552
  stderr: 0.0023204673815321072
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5017945962954251
  stderr: 0.0006562147730602071
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0017945962954251105
  stderr: 0.0006562147730602071
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11325109197797538
  stderr: 0.00017897040275133746
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7299562658365514
  stderr: 0.006375563706170629
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07761625
  stderr: 0.00021871507657731832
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
  value: 0.043554391897446414
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.2088914335187465
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.4540927809130205
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.23571718462959534
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.8684994766287389
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 1.0055781902623342
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 17.546692364868836
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_5
  value: 0.7990915044740511
  stderr: 0.0017994156178352042
- name: bulk_gamma.elastic.lz_16.ratio_5
  value: 0.7814926066581813
  stderr: 0.001372713619206721
- name: heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: 0.5361007491778368
  stderr: 0.00047492929417679313
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_5
  value: 0.03610074917783679
  stderr: 0.00047492929417679313
- name: peak_area_fraction.elastic.lz_16.ratio_5
  value: 0.11733738248920703
  stderr: 0.0001959984532298114
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: 0.8165503817796516
  stderr: 0.008135209019822724
- name: recollision_fraction.elastic.lz_16.ratio_5
  value: 0.08103083333333333
  stderr: 0.00019976085239142364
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
  value: -0.49194943214842857
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_5
  value: 0.1915375605508744
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: -1.580074210256682
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_5
  value: -0.8964878741682315
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: -0.8857606136740739
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_5
  value: 1.0173696231868152
  stderr: 1.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6978649337702437
  stderr: 0.0021546158312723477
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6692046047374156
  stderr: 0.0015292676619038873
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5750431769208194
  stderr: 0.0005760793234415674
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07504317692081941
  stderr: 0.0005760793234415674
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13063264070469977
  stderr: 0.00023931054402486296
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9357328072903268
  stderr: 0.008355233221781588
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08317583333333334
  stderr: 0.00019794862315107779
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
  value: -0.4655373857249041
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 0.07252845620379013
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -0.1611431775124033
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.1737203257595704
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -1.6078269538623948
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 0.1403830598877258
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9940702855930155
  stderr: 0.002924161133108428
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9945016574383787
  stderr: 0.0022015125464678294
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.50236522686706
  stderr: 0.0008666549066206819
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0023652268670599774
  stderr: 0.0008666549066206819
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11445245575664272
  stderr: 0.00022916607686934853
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6858259504374906
  stderr: 0.0060330503538327486
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08151020833333333
  stderr: 0.00012711669644027446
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
  value: -0.03657675418922147
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 0.1234961691000607
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.8820065189217828
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.38144576784733203
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -1.3263275665242678
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -0.3494263922782412
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 23.358607451266405
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_5
  value: 0.955200442401265
  stderr: 0.003623147399682215
- name: bulk_gamma.elastic.lz_32.ratio_5
  value: 0.9386235698041753
  stderr: 0.002036987863673734
- name: heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 0.5279463587455108
  stderr: 0.0007134736911005475
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_5
  value: 0.02794635874551077
  stderr: 0.0007134736911005475
- name: peak_area_fraction.elastic.lz_32.ratio_5
  value: 0.12321040808867478
  stderr: 0.00021380889690265887
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 0.7534588233292123
  stderr: 0.006448849075433168
- name: recollision_fraction.elastic.lz_32.ratio_5
  value: 0.08348645833333333
  stderr: 0.00013658889004695534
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
  value: 1.2415614396195955
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_5
  value: -0.49687596390706923
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: -1.1161772686114246
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_5
  value: 0.15735426245953588
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: -0.41217774524395284
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_5
  value: 1.6427332288517307
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9235886476990302
  stderr: 0.002887464667341955
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9006029893730468
  stderr: 0.002192324237450346
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5559982411268237
  stderr: 0.0007325134414163838
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05599824112682372
  stderr: 0.0007325134414163838
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14858452544862308
  stderr: 0.0003046415766997507
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8362428957404946
  stderr: 0.009578881360558853
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.084945625
  stderr: 0.0001369359537879472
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
  value: 0.30762027061340663
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -0.5141961067111661
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 1.557452648091381
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.07989942061485075
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -0.45791354205922685
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -2.1355996918619127
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 1.0005280504682408
  stderr: 0.00293886257852192
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9994483967646997
  stderr: 0.00107848348900342
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.49978888490494433
  stderr: 0.0005802900484744434
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: -0.0002111150950556695
  stderr: 0.0005802900484744434
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.1149638226493933
  stderr: 0.00022886655913404455
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6646357616413965
  stderr: 0.0057092796108026206
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.0836684375
  stderr: 0.00010800896618624016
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
  value: -1.0797758990893074
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -1.1969274236536185
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 1.815617944620922
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 1.803091963455004
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6696216277245751
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.3702888859419237
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 25.334982574506856
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_5
  value: 0.9958294611722893
  stderr: 0.0027361496007303537
- name: bulk_gamma.elastic.lz_64.ratio_5
  value: 0.9921134052352175
  stderr: 0.0010662897152666033
- name: heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.5154519953749154
  stderr: 0.0007486164798197939
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_5
  value: 0.015451995374915373
  stderr: 0.0007486164798197939
- name: peak_area_fraction.elastic.lz_64.ratio_5
  value: 0.1273612944513531
  stderr: 0.00036834026411961646
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: 0.686528595083281
  stderr: 0.0055340264231955585
- name: recollision_fraction.elastic.lz_64.ratio_5
  value: 0.08463760416666667
  stderr: 0.0000713534772878296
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
  value: -0.5953348870695891
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_5
  value: -0.8174115308364351
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.13458363151402053
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_5
  value: -1.8755220697281065
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: 1.606588852308945
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_5
  value: 0.14842707288054388
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9942847114338704
  stderr: 0.002176603966210501
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9835264754181073
  stderr: 0.0011647014189395618
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.530435652788383
  stderr: 0.0007261736656070292
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.030435652788383005
  stderr: 0.0007261736656070292
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16124386708612068
  stderr: 0.0004947331627657545
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7066972485423104
  stderr: 0.007702564006814251
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.0861196875
  stderr: 0.00009928916555692641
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
  value: -0.7568041907128458
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 0.5023600024387478
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 1.845802601865178
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.7184324602484523
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 1.1356302999242713
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.6813854558408446
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2780117421379117
  stderr: 0.003324965726622572
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.07048163789398532
  stderr: 0.00410952193539956
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.006243339034370354
  stderr: 0.0036571188224010158
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.022554951484125757
  stderr: 0.009368587811878226
- name: spread_fit.elastic.amplitude
  value: -32.74078926832403
  stderr: 12.549220112438046
- name: spread_fit.elastic.exponent
  value: 1.6918150350416166
  stderr: 0.14794517490778827
- name: spread_fit.elastic.chi2
  value: 4.9216069261632906e-29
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
  value: 1.0040814995688507
  stderr: 0.008681169299507125
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -1.7769285630006229
  stderr: 5.036673088332028
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.494324988808829
  stderr: 1.1202130824310381
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 7.579802444720343e-29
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
  value: 1.0101238699176194
  stderr: 0.006076906813735294
- name: centre_gamma_fit.elastic.ratio_5.amplitude
  value: -45.995443185012306
  stderr: 23.039225862030293
- name: centre_gamma_fit.elastic.ratio_5.exponent
  value: 1.941970712691441
  stderr: 0.18974956706406101
- name: centre_gamma_fit.elastic.ratio_5.chi2
  value: 6.23028074383613e-29
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0265236921663268
  stderr: 0.0060163379740811335
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -34.15647349428813
  stderr: 8.00639668886714
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.6748561971742923
  stderr: 0.09027838430755686
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 2.993646219917676e-28
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.9982545671059814
  stderr: 0.002421342759443128
- name: bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: 1.000103241847471
  stderr: 0.001804255810174741
- name: heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: 0.49968139428864544
  stderr: 0.0006413595811219418
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_16.ratio_1
  value: -0.0003186057113545582
  stderr: 0.0006413595811219418
- name: peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.10854740251810968
  stderr: 0.00019193500195102117
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: 0.6570935153659861
  stderr: 0.005810086744895525
- name: recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.0792175
  stderr: 0.00018772406365214362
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
  value: -1.5678953815222085
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: -1.7447799659059458
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: 0.1611134162057295
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.39150604541923595
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: -1.3771887742134004
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.08034453549242182
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_16.ratio_1
  value: 2.1904474581513957
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.0032955745700798
  stderr: 0.0030966542197941407
- name: bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.0013090023185247
  stderr: 0.0010776227273433874
- name: heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: 0.4999170861210561
  stderr: 0.0007557350260182194
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_64.ratio_1
  value: -0.00008291387894387992
  stderr: 0.0007557350260182194
- name: peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.10447269115921655
  stderr: 0.0002787448437624938
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: 0.6510077582789321
  stderr: 0.0054935951973608035
- name: recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.0842959375
  stderr: 0.00008424954235918129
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
  value: 0.08519441074350695
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: -0.9866618117182264
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: 2.2550164857637807
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: -1.2949635443794538
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: -0.940421614193811
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: -0.4866856988137861
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_64.ratio_1
  value: 2.2926584246903268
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
