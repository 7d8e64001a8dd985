target: height
quality: paper
seed: 9954182707246275466
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=9954182707246275466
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
  value: 0.9116544681444421
  stderr: 0.0027772534424748046
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9128707719727106
  stderr: 0.002260602202902263
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5087171812472868
  stderr: 0.0004353957450070552
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.00871718124728682
  stderr: 0.0004353957450070552
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10775921172125301
  stderr: 0.0001599617159932019
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8353003313004709
  stderr: 0.005721278416818754
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08081458333333333
  stderr: 0.00021369952837085515
- name: sampled_collisions.main.lz_16.ratio_1
  value: 2400000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: -0.3598147740996741
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -1.0419169718122403
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -5.286308035382582
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 0.3886810199742085
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.3674221551062291
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 0.5970335753612155
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 35.45314042658665
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7181243270534046
  stderr: 0.002107517806876649
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7014075336072636
  stderr: 0.0017671486282659983
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5364819234562389
  stderr: 0.00042947343123469014
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03648192345623891
  stderr: 0.00042947343123469014
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11117142320340911
  stderr: 0.00021556729285897397
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9720281691967472
  stderr: 0.010088131872294862
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08415291666666666
  stderr: 0.0001846081623631824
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
  value: 0.6834208211166454
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.3709263477152102
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -2.4200294103877096
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 1.128699455572114
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -1.3741432688284476
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -0.2713196466029371
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6062383459536967
  stderr: 0.002068685191528208
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5803230454725234
  stderr: 0.0018353107277110554
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5716718561219241
  stderr: 0.00044364442424429067
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07167185612192406
  stderr: 0.00044364442424429067
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12546840177690172
  stderr: 0.0002860609366934338
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1404941244464546
  stderr: 0.014599550907905275
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08723708333333334
  stderr: 0.0002182056189231378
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
  value: -0.029537784316887014
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.12136313888373575
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -1.6902210598247465
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.5707758091650028
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.29076145878496457
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -0.3627346890790684
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.897196189433709
  stderr: 0.002346006232271425
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.903575819279808
  stderr: 0.0014523152863315642
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5247757935804025
  stderr: 0.0004914560002931748
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.024775793580402494
  stderr: 0.0004914560002931748
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.1199301309915076
  stderr: 0.00021420472498128004
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9010902473646094
  stderr: 0.00949031483632673
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08692354166666667
  stderr: 0.00013139157928300233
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
  value: 0.4264150742522175
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.10594861389450626
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -1.0424256332871729
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.03883539816713996
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -0.2290412526878826
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -0.6949630983447761
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 41.35790610844638
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8395292953421704
  stderr: 0.0027916294135698033
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8228707815087962
  stderr: 0.00207327851795803
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5427321916139822
  stderr: 0.000520661550227132
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04273219161398223
  stderr: 0.000520661550227132
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11358967346815738
  stderr: 0.00025095500735355806
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0559120713094112
  stderr: 0.012656881705887826
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.088165
  stderr: 0.00016354210014096835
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
  value: -0.7853720369508884
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.14433839363537157
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.9161569113455325
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.9131888968552418
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 0.6471653519590504
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -2.2051298149572145
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7916687283052923
  stderr: 0.0019378409958654144
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7615504855791223
  stderr: 0.0015918552498420042
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5650610777942592
  stderr: 0.00042169884323460316
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06506107779425918
  stderr: 0.00042169884323460316
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12511330276896582
  stderr: 0.0002704097282427044
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2100484752926204
  stderr: 0.009615626944016404
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08903
  stderr: 0.0001086827697680016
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
  value: 0.22036380644227752
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.5435373522795655
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.2601848489968348
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.16144599482994537
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.9149915188519525
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.3914971365472215
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8736261394885114
  stderr: 0.0016266810272898538
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9158039696787307
  stderr: 0.0015759751396279957
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5555253291068611
  stderr: 0.0005645151294900608
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05552532910686114
  stderr: 0.0005645151294900608
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17443310645827387
  stderr: 0.00033863987785696405
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.634829031000853
  stderr: 0.03693578390497647
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10053270833333333
  stderr: 0.0001825926879671639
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
  value: 0.9521049457683495
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 1.4206094081486202
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.5676717401283349
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -0.08757726975519194
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.05988060686259863
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 1.2642098763027552
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 62.11955032678329
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8517334409715498
  stderr: 0.0018512930750690956
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8664124489016519
  stderr: 0.0016203352355892541
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5634362112491387
  stderr: 0.00046997709529693745
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06343621124913867
  stderr: 0.00046997709529693745
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16035994293149403
  stderr: 0.0002722306685085187
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7846563498332106
  stderr: 0.04012908190228948
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09902666666666667
  stderr: 0.00012681780091781134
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
  value: -1.3667576092951546
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.33782102166832667
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -0.23840073475834334
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.7932386292215502
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.09475285985027339
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 0.643881478067426
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8256309829628187
  stderr: 0.0033445466573656514
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8198449192991947
  stderr: 0.0022340581682055616
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5730640304373487
  stderr: 0.000719908332913964
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07306403043734866
  stderr: 0.000719908332913964
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13544323129973057
  stderr: 0.0003193860080722084
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.7170199532152
  stderr: 0.030182453573476258
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09560822916666667
  stderr: 0.0001491140866943645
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
  value: -1.8226038351588094
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -1.211034389657343
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -0.24385997694367098
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -0.5410712716691635
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.6237150672829931
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 1.0281165057160164
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9541672896504474
  stderr: 0.009379750755819996
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0873660148818476
  stderr: 0.007335005322634545
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5628425812741069
  stderr: 0.0005346608141613932
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06284258127410691
  stderr: 0.0005346608141613932
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.34940373374208106
  stderr: 0.0029324949455613015
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.641819147566041
  stderr: 0.2377857008304832
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.15000640625
  stderr: 0.0002114873710050273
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
  value: 0.15835142273079952
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.40611942293722947
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.4669255717492772
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -0.48645145761120107
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -0.9585646422318836
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.4172306263514398
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 24.592174775958668
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.958890351821255
  stderr: 0.01586485527801974
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0987436496847842
  stderr: 0.0121242948993098
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5678413668692966
  stderr: 0.0004450699709358615
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06784136686929665
  stderr: 0.0004450699709358615
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3051491979701827
  stderr: 0.0037343332426610304
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 5.985770474423141
  stderr: 0.22006663319820516
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14873192708333333
  stderr: 0.00018716463401040188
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
  value: -0.3666535781985867
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.6518892964451559
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.6255841588337857
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 1.8723649145483605
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -1.3790469339249025
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: -2.3470694964627707
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9417731747895808
  stderr: 0.013474510803287763
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0581834188149861
  stderr: 0.010025076753179124
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5776858660436999
  stderr: 0.000596583276878834
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07768586604369987
  stderr: 0.000596583276878834
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20084109283085597
  stderr: 0.0035822817976195404
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.933500200144333
  stderr: 0.34631691365409495
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14217541666666667
  stderr: 0.0003893545451199402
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
  value: 0.13577297225863694
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.4595418385530797
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.8698233274684095
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 0.9182043605597554
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -0.6039013215390863
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -0.743588501170359
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3054161221907453
  stderr: 0.0034630326457292097
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.10552746112841671
  stderr: 0.003042856054287325
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04799515652569275
  stderr: 0.00371915091221646
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.012394114860866612
  stderr: 0.016417739358060977
- name: spread_fit.main.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: 0.04539709265917608
  stderr: 0.11761195276125036
  headline: true
- name: spread_fit.main.amplitude
  value: -1.6634326802024277
  stderr: 2.824181161903983
- name: spread_fit.main.exponent
  value: 0.6924528080085876
  stderr: 0.7127319002086622
- name: spread_fit.main.chi2
  value: 2.572268343844722e-29
  stderr: 0.0
- name: spread_fit.main.dof
  value: 0.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8555606643465442
  stderr: 0.002536301534513191
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -605.2185881034349
  stderr: 585.485690862632
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 3.0261915607401595
  stderr: 0.35358468206156507
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 43.61993100211734
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 3.987571270039904e-11
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8481322504166678
  stderr: 0.005600007899285479
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -75.39817605791926
  stderr: 25.503148010720693
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.071195736395075
  stderr: 0.1292714734758505
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 58.961857422597156
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 1.607581744113235e-14
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9754554895447846
  stderr: 0.00289432553179778
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9736159889063062
  stderr: 0.0023341893947606486
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5024548458691
  stderr: 0.0005096749769475305
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.002454845869100053
  stderr: 0.0005096749769475305
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11315314076896452
  stderr: 0.000156245987622714
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7217048800298163
  stderr: 0.006099966821213922
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.0774325
  stderr: 0.00015659439822533742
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
  value: -0.47905214996224094
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.8999943753727897
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.9928823619939323
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -1.0303905231232726
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.539377332775045
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.8222785316184046
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 20.245899278260133
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_5
  value: 0.8070508828783785
  stderr: 0.0019350152284190823
- name: bulk_gamma.elastic.lz_16.ratio_5
  value: 0.7854272187559153
  stderr: 0.001312632536094333
- name: heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: 0.5365557165488706
  stderr: 0.0004675496836129927
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_5
  value: 0.036555716548870576
  stderr: 0.0004675496836129927
- name: peak_area_fraction.elastic.lz_16.ratio_5
  value: 0.11751852117106244
  stderr: 0.0002813104583358542
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: 0.8241483767315696
  stderr: 0.009378336820079712
- name: recollision_fraction.elastic.lz_16.ratio_5
  value: 0.08092875
  stderr: 0.00015257750762590576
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
  value: 0.09583194019145258
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_5
  value: 0.4560914145417459
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: 0.4567992365048494
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_5
  value: -0.06605002420215966
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: -1.4936265159988105
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_5
  value: -1.2494420645384081
  stderr: 1.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6941462698896694
  stderr: 0.0020845096711750942
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6670701256059774
  stderr: 0.0019264615137837761
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.575392536643938
  stderr: 0.0005819522857375087
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07539253664393797
  stderr: 0.0005819522857375087
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13061861311332806
  stderr: 0.0002720295916774455
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9516266796966296
  stderr: 0.008968037725235727
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08324541666666667
  stderr: 0.0002612131375730186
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
  value: 0.6010473944659287
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6871643845148411
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -1.7015555823239248
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.2405715051916611
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.3225547359287242
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 2.211332212975405
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9931544527141347
  stderr: 0.0025918980455130114
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9913427845153251
  stderr: 0.001435400187594783
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5012878330374598
  stderr: 0.0006024087957122766
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.001287833037459829
  stderr: 0.0006024087957122766
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11472463987304168
  stderr: 0.00019931537967249175
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6768591547602539
  stderr: 0.005448260817106979
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08162375
  stderr: 0.00008499666387788623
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
  value: 0.8356616716848386
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.534663972515104
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.5131183623292581
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.09140039774609475
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -0.4636619167341429
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.38430895949059213
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 22.738235639806312
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_5
  value: 0.9522792986477777
  stderr: 0.002589682839756237
- name: bulk_gamma.elastic.lz_32.ratio_5
  value: 0.938233697002395
  stderr: 0.0015532111708022305
- name: heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 0.5272829929203404
  stderr: 0.0007073284244236389
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_5
  value: 0.02728299292034042
  stderr: 0.0007073284244236389
- name: peak_area_fraction.elastic.lz_32.ratio_5
  value: 0.12301123912681586
  stderr: 0.0002643336739298049
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 0.7398836934631713
  stderr: 0.00554263746944522
- name: recollision_fraction.elastic.lz_32.ratio_5
  value: 0.08355729166666667
  stderr: 0.00014677528135756578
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
  value: -0.7063088610661012
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_5
  value: 0.3576707590953516
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: -0.027162261118475025
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_5
  value: -0.5197285171312833
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: -0.5905898760365875
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_5
  value: 1.422666206615564
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9240655356179381
  stderr: 0.0027995458296576404
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9010422641666996
  stderr: 0.002052359560447615
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5554730060862302
  stderr: 0.0006251362930170691
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05547300608623018
  stderr: 0.0006251362930170691
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14888147771640134
  stderr: 0.00038437530645592103
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8382244046842109
  stderr: 0.007353638786257935
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08538375
  stderr: 0.00013256929529704666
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
  value: 0.36547218137806126
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 0.8353179794332221
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: -0.8842588618464848
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.2951499808717043
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.7535180346586011
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -0.12605943054607927
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9992212361985531
  stderr: 0.0027375403028529577
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.994379048466352
  stderr: 0.0007570699719835652
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5009429532427311
  stderr: 0.0006075942185133577
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0009429532427310816
  stderr: 0.0006075942185133577
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.1156006713648424
  stderr: 0.0002737378533372331
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6714101330016645
  stderr: 0.007434999566938464
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08362208333333333
  stderr: 0.00008908582784159456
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
  value: -0.5886081970442432
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 0.2948535024057423
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 1.5689853851580418
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.6175109187295365
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -1.0097078298035387
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.3832419133104021
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 18.02740086859611
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_5
  value: 0.9934380632643022
  stderr: 0.0029704187093192638
- name: bulk_gamma.elastic.lz_64.ratio_5
  value: 0.9900450902951771
  stderr: 0.0012727245407258899
- name: heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.5158850336689498
  stderr: 0.0009991539519281162
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_5
  value: 0.015885033668949777
  stderr: 0.0009991539519281162
- name: peak_area_fraction.elastic.lz_64.ratio_5
  value: 0.12772762360957635
  stderr: 0.00035560584975710273
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: 0.6840366762026351
  stderr: 0.004762411739390226
- name: recollision_fraction.elastic.lz_64.ratio_5
  value: 0.08472072916666666
  stderr: 0.00010671103338919899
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
  value: 0.8991007149557333
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_5
  value: -0.441582007248478
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.5741239708388239
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_5
  value: 0.7492761923130069
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: -0.7735039042338655
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_5
  value: 0.3966819451730963
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.992634267519459
  stderr: 0.0024959326974213613
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9849028262658334
  stderr: 0.0014718098776929042
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5307817516571911
  stderr: 0.0009081433003646888
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.030781751657191103
  stderr: 0.0009081433003646888
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16102591203802955
  stderr: 0.0006163521331748714
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7042431986404147
  stderr: 0.007795310166517791
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08610302083333334
  stderr: 0.00007776213415346734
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
  value: -0.12468415538289773
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.7492227460265654
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -2.1155816525407682
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.5455382921638129
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 1.641193126431726
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: 0.17306360439845558
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.28130921965511513
  stderr: 0.0035668334490467873
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06908891709619658
  stderr: 0.003815152989158843
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.00658696867909403
  stderr: 0.0037045656884176496
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.01950531358199634
  stderr: 0.008727804780757902
- name: spread_fit.elastic.amplitude
  value: -39.98271741042347
  stderr: 15.048540902644952
- name: spread_fit.elastic.exponent
  value: 1.7635896119667729
  stderr: 0.14455330384018794
- name: spread_fit.elastic.chi2
  value: 1.674010223477173e-29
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
  value: 1.0023853776444156
  stderr: 0.0075966567291387635
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -1.9507062147790428
  stderr: 5.373424069302457
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.5446611181389631
  stderr: 1.0790869954736018
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 6.246284101127054e-28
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
  value: 1.00971604523111
  stderr: 0.006459433259332278
- name: centre_gamma_fit.elastic.ratio_5.amplitude
  value: -31.414935819632717
  stderr: 12.832299067838326
- name: centre_gamma_fit.elastic.ratio_5.exponent
  value: 1.819052177023584
  stderr: 0.15742408386449788
- name: centre_gamma_fit.elastic.ratio_5.chi2
  value: 4.21820212917586e-28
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
  value: 1.021773749633792
  stderr: 0.006109282478631107
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -41.41687290314774
  stderr: 10.087831005883375
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.7455046129084193
  stderr: 0.09368268831924187
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 4.262403197243955e-27
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.9986262642578045
  stderr: 0.0024243224490286723
- name: bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.9997137854508311
  stderr: 0.0023076059199613787
- name: heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: 0.5002406089972833
  stderr: 0.0003807662079176134
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_16.ratio_1
  value: 0.000240608997283287
  stderr: 0.0003807662079176134
- name: peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.10866121647979064
  stderr: 0.000197582552660107
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: 0.6545186146801771
  stderr: 0.006310008489449889
- name: recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.07962041666666667
  stderr: 0.00021784165906898047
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
  value: -0.985817047581876
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: -1.1054922914695104
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: -1.1743439558185598
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.2106448741482089
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: -0.6020601116072838
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.494413454159307
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_16.ratio_1
  value: 1.734554339191891
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.0021623474676904
  stderr: 0.0023351686163719768
- name: bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.0004210938760507
  stderr: 0.0013284208591848126
- name: heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: 0.500837850294314
  stderr: 0.0008422074364646231
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_64.ratio_1
  value: 0.0008378502943140465
  stderr: 0.0008422074364646231
- name: peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.10435110618277585
  stderr: 0.0001962136713349729
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: 0.6482727640431675
  stderr: 0.004998221574006219
- name: recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.08409354166666666
  stderr: 0.00007375821909630992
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
  value: 1.780676462178935
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.0620659282848914
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: -0.48579928840000774
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: -0.6669244105393499
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: -1.9180458890822905
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: -1.0344594313706108
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_64.ratio_1
  value: 2.6992344512338735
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
