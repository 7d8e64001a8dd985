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
  value: 0.9126336796503826
  stderr: 0.0013635193169773587
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9137364006468373
  stderr: 0.001120441011445512
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5085552511767552
  stderr: 0.0002422075065813413
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008555251176755152
  stderr: 0.0002422075065813413
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10742702969507309
  stderr: 0.00008818792913235722
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8363980070104347
  stderr: 0.0037274472501984636
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08066489583333333
  stderr: 0.00010975746291487089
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
  value: 0.35675499484902495
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -0.12435715601519073
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.004021357383807549
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.3387719115073678
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.9324533772952313
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.27443236227923135
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 64.7846368896545
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.720409294080929
  stderr: 0.0010479633888708668
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7033535958315058
  stderr: 0.0008497524217241638
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5377189963320593
  stderr: 0.0002703669082501351
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03771899633205933
  stderr: 0.0002703669082501351
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11094604129234038
  stderr: 0.00009522810080606248
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9677143448715176
  stderr: 0.0044570903445683594
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.0840665625
  stderr: 0.00010255243337646934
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
  value: -0.2728188172408903
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -0.4651680139087733
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.774038442230249
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 1.0646125197504095
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.06647959453818165
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 1.0464819625656252
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6052121003235119
  stderr: 0.0007820359692507142
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5796119127352626
  stderr: 0.0006225105724383934
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5721771085837005
  stderr: 0.00020721152381403087
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07217710858370052
  stderr: 0.00020721152381403087
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12524512739534502
  stderr: 0.00011209627292330743
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1500947992606947
  stderr: 0.006465616071002911
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.0869053125
  stderr: 0.00005603244322075414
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
  value: 0.18068914717445433
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.5712740765792912
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.4446141799377673
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.31894707940987066
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.6020536363913221
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -0.8451529743750819
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8968642905367239
  stderr: 0.001003383976765196
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9061115292701446
  stderr: 0.0008521177312855618
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5253327650388464
  stderr: 0.00022276805296394034
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025332765038846405
  stderr: 0.00022276805296394034
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.11989502061670104
  stderr: 0.00006668132825389104
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9150516828907681
  stderr: 0.0043165257548974855
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08691833333333333
  stderr: 0.00008784011279971507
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
  value: -0.08993524228877103
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.8923541068236315
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 2.7249933549797576
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 0.9524741843934117
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.33361976847212876
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -0.46342371412276506
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 81.32569919923891
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.834834889645915
  stderr: 0.0009925277813152696
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8200558982348147
  stderr: 0.000702073111127205
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5428984165615316
  stderr: 0.000296552688573439
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042898416561531594
  stderr: 0.000296552688573439
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.113693031077787
  stderr: 0.00010248257225145813
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.065206201043696
  stderr: 0.005457374891385784
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08814953125
  stderr: 0.00008085427022489003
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
  value: 0.8189522226219845
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 1.359275150087489
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.841276058837524
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.22496165126008447
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.4836093581435061
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.18816708907967705
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7900609487929096
  stderr: 0.00107075970555642
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7601153906995998
  stderr: 0.00063666417897742
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5643922100229646
  stderr: 0.0003006466676466904
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06439221002296458
  stderr: 0.0003006466676466904
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.1238920698410414
  stderr: 0.00015877377454038126
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2162832377472752
  stderr: 0.005750965719963934
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08936078125
  stderr: 0.00008966431961863989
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
  value: -0.9246741843270039
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.465195800766265
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.6227308149900938
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.811707493176234
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.6026499505361453
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 0.8793523117830112
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8734861657821225
  stderr: 0.0010472569047377757
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9184002563092634
  stderr: 0.0008137923735469022
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.556325525057243
  stderr: 0.0002544199468757218
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.056325525057242976
  stderr: 0.0002544199468757218
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.1743268782836518
  stderr: 0.00018797222174836133
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6572257552509606
  stderr: 0.01880193276463956
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10044552083333333
  stderr: 0.00009708205545773198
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
  value: -0.2922121875599624
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 1.353258441068726
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.213292632935135
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 0.25100143263106595
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 0.1394427784440978
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.015048923075749496
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 111.11524367255068
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8517669495220674
  stderr: 0.0010306074336888116
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8681946016536116
  stderr: 0.0008129044632417804
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5637716796959974
  stderr: 0.00025426554497729126
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.0637716796959974
  stderr: 0.00025426554497729126
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16095886311914323
  stderr: 0.00019125458846931085
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7799261357606098
  stderr: 0.015722208047518095
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09910661458333334
  stderr: 0.00005215299334638833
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
  value: -0.1369605232721135
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.1348376236037685
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.8126594566802217
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -2.0422102348086066
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.24879523730501418
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -1.9574164286756341
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8261278647691508
  stderr: 0.001200547792593642
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8195236829378097
  stderr: 0.0009921781850859934
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5742505185474549
  stderr: 0.0002148458200570629
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.0742505185474549
  stderr: 0.0002148458200570629
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1356773977101438
  stderr: 0.00012106934163465592
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6769394878698436
  stderr: 0.015736773052283198
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09564546875
  stderr: 0.000047036925183616826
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
  value: 2.9583712351896083
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 1.5438515468666314
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 1.3818780780267128
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.9075937495316265
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.40350274772989514
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.47518235996591857
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9557217320663005
  stderr: 0.00637765121551824
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0895534537147362
  stderr: 0.0043733123607167055
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5630551337744989
  stderr: 0.0002841347514986409
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.0630551337744989
  stderr: 0.0002841347514986409
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.34979106089258755
  stderr: 0.0016799319847153257
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.649334106740065
  stderr: 0.09770809976183659
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.1500498828125
  stderr: 0.0001592987358025183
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
  value: -0.60352431097239
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.4709670148320466
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.8880528890915428
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -1.3489212137521507
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 1.005714427070715
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 1.0481752247220346
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 49.94999619623736
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9674507657875089
  stderr: 0.007114436623632611
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0963454830923949
  stderr: 0.00531977710967226
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5677583435811162
  stderr: 0.000234689363511922
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06775834358111621
  stderr: 0.000234689363511922
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3095304440578944
  stderr: 0.0022638689820429977
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.028525520389672
  stderr: 0.08914405625027087
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.1487639453125
  stderr: 0.0001342360210301088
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
  value: 0.6216446378867216
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.507787233661022
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -1.0802595292381931
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.7045812915951921
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.48991709938911554
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.9965800356464631
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9311148740153711
  stderr: 0.01003055673849062
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0551633998249457
  stderr: 0.007484317690139977
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5773122959145732
  stderr: 0.0003811165597200894
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07731229591457323
  stderr: 0.0003811165597200894
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20335335152700892
  stderr: 0.0018950110665691727
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.7087514786751
  stderr: 0.07364109957832882
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14217743489583334
  stderr: 0.00017942367177327368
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
  value: -0.9578355509953924
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.19523534622654348
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.47340986836009846
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 0.8533402302323508
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 0.9020427114435503
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -1.2621980305167066
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.1374706037428823
  stderr: 0.16755099771689794
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.5606145792462898
  stderr: 0.13458392525414156
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.546454247648473
  stderr: 0.00019333647595624708
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.046454247648472946
  stderr: 0.00019333647595624708
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.514237509683449
  stderr: 0.015028775275754518
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.3934225868933487
  stderr: 0.04486430206897087
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19522720052083334
  stderr: 0.0007516315436924573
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
  value: 0.7820849138990377
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 1.6488333933317758
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.7549755394638208
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -1.0691928762118397
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -1.1727799052518109
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.15851753223169013
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 19.13910503365349
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.076398609268325
  stderr: 0.18912916247505773
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.479866075416846
  stderr: 0.12238904606191509
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5461985758369875
  stderr: 0.0001414555978438649
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.0461985758369875
  stderr: 0.0001414555978438649
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5170247943608123
  stderr: 0.015339579848298989
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.4262709821672765
  stderr: 0.07244424269498219
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19557384765625
  stderr: 0.0005914794882140924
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
  value: 0.6152641133609651
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 0.7934632695444804
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 1.9306463833306533
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -2.0052235508214635
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.34522263649654966
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 1.3746104552703873
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 2.9140640039596066
  stderr: 0.09282578132383827
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.7700530258613205
  stderr: 0.21840512739839327
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5541831796630222
  stderr: 0.0016380737102234199
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05418317966302222
  stderr: 0.0016380737102234199
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.341602377544264
  stderr: 0.015801721760076836
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.3173253308348416
  stderr: 0.07242642184751064
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20134867838541667
  stderr: 0.001107928691518047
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
  value: -1.2108089632808967
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -0.15974764475965608
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 1.0227504836607093
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -1.1161130741845462
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 1.3485615373147508
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.40003222427633306
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30742157932687064
  stderr: 0.0015718667834687223
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.10680334174381434
  stderr: 0.0014674146489225227
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04735830101297167
  stderr: 0.001593129632773935
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.024606858050929437
  stderr: 0.011886399939042976
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.2234065997832757
  stderr: 0.19154624119076047
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.022045313749359446
  stderr: 0.0035944543615151407
  headline: true
- name: spread_fit.main.amplitude
  value: -36.602586696246966
  stderr: 5.703856247227068
- name: spread_fit.main.exponent
  value: 1.7507413382804333
  stderr: 0.05995385938855218
- name: spread_fit.main.chi2
  value: 1.2585524986992669
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.5329774041927017
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8537677677185409
  stderr: 0.012844273771994012
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.347776987897814
  stderr: 0.12989520535172377
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.6299332558491403
  stderr: 0.20576043754561973
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 409.6797390352593
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 1.0943972541038084e-89
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.859777568321628
  stderr: 0.001616324418390237
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -117.74729569291554
  stderr: 33.72069702864387
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.43086203634791
  stderr: 0.10651490136374188
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 380.79962348929837
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 2.04367768971153e-83
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8392030410697252
  stderr: 0.002041653190543109
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -113.76846208303759
  stderr: 19.541283528202925
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.2314127704537494
  stderr: 0.0646097737448205
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 592.6177359454416
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 2.063923996440052e-129
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9738012415674558
  stderr: 0.0011493749386189867
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9727057117442784
  stderr: 0.0009749986289396316
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5017719017368362
  stderr: 0.0002718380923719664
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0017719017368361678
  stderr: 0.0002718380923719664
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11314585487578416
  stderr: 0.00010628855741065328
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7222261812299513
  stderr: 0.003692712654246702
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07762541666666667
  stderr: 0.00010648699059822598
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
  value: 1.9628175590142956
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 1.1193615723420187
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 1.4895484581684175
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.03418176566494022
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.6564874050499669
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.4673235253048966
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 36.86320826039729
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6956569758216029
  stderr: 0.00132588192970946
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6675246548575924
  stderr: 0.0009745382456256418
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5752693824268228
  stderr: 0.00023460194508031538
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.0752693824268228
  stderr: 0.00023460194508031538
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13033069781202405
  stderr: 0.00010980271657960528
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9502286204169458
  stderr: 0.0031956454760128155
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08356666666666666
  stderr: 0.00010147374683284488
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
  value: -0.6887905284211766
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.4986096448564021
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.7549773773140869
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.22084698623008167
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.664633062281246
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.4088627545077015
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9920851229647424
  stderr: 0.0014698611076217408
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9907872639053046
  stderr: 0.001009293009468397
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5011339343066447
  stderr: 0.0003959916267043374
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0011339343066446572
  stderr: 0.0003959916267043374
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11430163948324629
  stderr: 0.00010248021336454205
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.682687566983402
  stderr: 0.002272704630567725
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08165427083333333
  stderr: 0.00004685921802225692
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -3.9781367351754495
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -3.058203445778104
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -1.6441309649959464
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.23336953255558682
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.20801901371633935
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -0.7879241189227323
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 40.50072103653891
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9262835765137434
  stderr: 0.0014469648051637085
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9022962782639138
  stderr: 0.0009768229220072418
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5560636386629483
  stderr: 0.0003737630743341323
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05606363866294828
  stderr: 0.0003737630743341323
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.1484756598174968
  stderr: 0.00011630725175962523
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8286923524162205
  stderr: 0.003248586130681329
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08519859375
  stderr: 0.00008886217215955478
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
  value: 0.5289229321537627
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9231755356373789
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: -0.9742655720559177
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 1.0633802933550174
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.4739032681859609
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.6900431431753944
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 1.0001212638916674
  stderr: 0.0011646797558835368
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9987934529539703
  stderr: 0.0005016430425364942
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5007054583853581
  stderr: 0.00033937736597815243
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0007054583853580709
  stderr: 0.00033937736597815243
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11517203143624054
  stderr: 0.00011648073348578017
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6678671909965044
  stderr: 0.003014346100233615
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08372981770833333
  stderr: 0.000036427109024988556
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
  value: -0.008238071469233072
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.9880087727767727
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 1.194775105682682
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.8485926306852474
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -1.088317845635971
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 0.39560489770826734
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 38.63168565283571
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.994241255464964
  stderr: 0.0012784679087862658
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9859711320916134
  stderr: 0.0007153509657041916
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5325461218787548
  stderr: 0.0004175198811042588
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03254612187875483
  stderr: 0.0004175198811042588
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.1610682406087166
  stderr: 0.00030793518976632636
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7174893202819262
  stderr: 0.0037878360504824335
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.086013359375
  stderr: 0.00005217270760569307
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
  value: 0.7953757513704092
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 0.28393251064496206
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.6031235910744148
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.5595039001592395
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.13652789633377063
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.09921971367950129
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 0.9982646885647959
  stderr: 0.0007640892173008629
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9996200987083171
  stderr: 0.0004326954306853185
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5001094027730436
  stderr: 0.0004637792799380718
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.00010940277304360979
  stderr: 0.0004637792799380718
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11588186237974053
  stderr: 0.00015787353420547272
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6589967549959627
  stderr: 0.003940373561733691
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08476436197916666
  stderr: 0.000032697652121587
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
  value: -0.07842605105016738
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -1.2843168327738896
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: -0.6333457465238205
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.3826156133462463
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.4869069597320546
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -2.5348150644640954
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 36.25826907293689
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 1.0005733128639005
  stderr: 0.0015116044409402203
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9968030078402819
  stderr: 0.00034453321106375675
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5147242828010229
  stderr: 0.0006048688551318098
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014724282801022892
  stderr: 0.0006048688551318098
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16790099777444606
  stderr: 0.00037124668898180834
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6709570279257532
  stderr: 0.003040321774771022
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.0861607421875
  stderr: 0.00003819826354998654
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
  value: -0.5071675699444551
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: 0.15752355782937877
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -2.299032134700376
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.8375672908611558
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -1.2267646473242266
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 0.25431016080571905
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27814426574585294
  stderr: 0.0017547152592530448
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.065801546450999
  stderr: 0.0020625709255881262
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.0058800084267034425
  stderr: 0.001729438963236709
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: 0.0023086242991046113
  stderr: 0.0016937474185561557
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.004218359658917155
  stderr: 0.0024501136085672394
- name: spread_fit.elastic.amplitude
  value: -220.7594180562937
  stderr: 142.40693219544406
- name: spread_fit.elastic.exponent
  value: 2.4026775329000736
  stderr: 0.2352997215471878
- name: spread_fit.elastic.chi2
  value: 3.902787505298674e-28
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 0.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.010617882116356
  stderr: 0.0015958392440903776
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -69.12713136832394
  stderr: 7.192625094857959
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9442154301881787
  stderr: 0.03869828654878205
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 26.497778037097
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 2.6384141216950876e-7
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9980188703256394
  stderr: 0.0009535590388217841
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9988980168451174
  stderr: 0.00046254992861030766
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.49943505380333614
  stderr: 0.00025266011626123044
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.0005649461966638625
  stderr: 0.00025266011626123044
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.1055682675574175
  stderr: 0.00007704779560336271
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6509988142539064
  stderr: 0.0039037154306536537
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08275338541666667
  stderr: 0.00007806475339058512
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
  value: 0.5282784197719618
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.777899938011081
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.3498002993165487
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.9136036920500622
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -0.7120317817952003
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.03511935918728477
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.471510450559008
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0019630439677856
  stderr: 0.0016378297209363386
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9999704874163026
  stderr: 0.00040605196870182215
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.49942588805534666
  stderr: 0.0004684210746788539
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.0005741119446533438
  stderr: 0.0004684210746788539
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10379876470615604
  stderr: 0.00012326649616173696
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6536315678761863
  stderr: 0.00434237355961986
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08505455729166667
  stderr: 0.000029215614155106675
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
  value: 1.597829650557015
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.6578643176644634
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.66090156935907
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.5953103722426313
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 1.037729226950873
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 1.162739510003038
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 4.36417853122399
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
  value: 1.0585014025292672
  stderr: 0.008728466554445483
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2227692452295957
  stderr: 0.009338323667880986
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5722189626222914
  stderr: 0.00033453997870359643
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07221896262229144
  stderr: 0.00033453997870359643
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.31650676999795635
  stderr: 0.0032630838605794085
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.005281342705088
  stderr: 0.008040538474452685
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14697671875
  stderr: 0.00012465093550364102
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
  value: 1.1279861178840391
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 0.593040560232616
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -1.3232047365102357
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -0.1743031318511984
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -2.3788522300984147
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.4525045984500863
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 35.62905207649257
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9659996076529347
  stderr: 0.014921848837133312
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1151638487376112
  stderr: 0.013541631844078904
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.583673134484875
  stderr: 0.00041959322993109983
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08367313448487501
  stderr: 0.00041959322993109983
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17629069609763243
  stderr: 0.0026779784642496055
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9483352666964411
  stderr: 0.00872263511219876
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14469015625
  stderr: 0.0002067898968786907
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
  value: -0.26642467513782525
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.035928985977636184
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: -0.17691050447314563
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -1.5041367565356973
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: -0.6452454110338898
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.644863947781654
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.09250179487633248
  stderr: 0.01728721206876141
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
  value: 1.0156409134712425
  stderr: 0.00571814392279941
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0890019922432759
  stderr: 0.002582478587064842
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5579795067092541
  stderr: 0.00025249945923350853
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.057979506709254114
  stderr: 0.00025249945923350853
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35583537480237404
  stderr: 0.0012031170340391286
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 30.047789252554306
  stderr: 0.7942326257764201
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15654248697916667
  stderr: 0.00016130384126238417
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
  value: 0.804817206099362
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.9988348888465014
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 1.1715631395884576
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.9685149225064769
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 2.11914822537272
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 1.486205196481496
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 42.6805111747815
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9875836107023748
  stderr: 0.0067082902279208935
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0249978674321278
  stderr: 0.0028290620941343087
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5703583238388911
  stderr: 0.00022026535792141273
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07035832383889107
  stderr: 0.00022026535792141273
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.2365136937184235
  stderr: 0.0013736865027040737
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 45.47315361406645
  stderr: 1.144257011441166
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14878266927083333
  stderr: 0.00023568635779691057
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
  value: -0.04090389125149438
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 0.3711230857087143
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.710033459333556
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -0.8438976987287075
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 0.4831374571426383
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.36527494430185103
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.028057302768867753
  stderr: 0.008814665490185477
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
  value: 0.9097895130737184
  stderr: 0.0013377280680675967
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9209818137977878
  stderr: 0.0008206944220763448
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5247354700229694
  stderr: 0.00030207139201388034
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024735470022969386
  stderr: 0.00030207139201388034
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.1259091327748577
  stderr: 0.0001518153278105673
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.872347191842076
  stderr: 0.003952448738030157
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08878427083333333
  stderr: 0.00006464038139004131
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
  value: 0.19353806178957517
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.029695910973612363
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 1.1046107035619657
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -0.8114163955719697
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -1.4908159833940386
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.025362099371114652
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 78.38612031843174
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.789457218471317
  stderr: 0.0007706334220951606
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7557923504709468
  stderr: 0.0006827788667050349
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5670907910779935
  stderr: 0.00025079483260890954
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06709079107799354
  stderr: 0.00025079483260890954
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11831032491104113
  stderr: 0.00019172383805255992
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1765390186039004
  stderr: 0.0060134454099378745
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09042473958333333
  stderr: 0.000042725350183723004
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
  value: 2.869764411587144
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 1.8085667941704735
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 2.0322674415526274
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -1.2856299991877327
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.6802851744649566
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.5367771263848151
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.948101452911886
  stderr: 0.004462463671633709
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0851587384931687
  stderr: 0.00408787037449266
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5604077585557238
  stderr: 0.00022899507622449586
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06040775855572378
  stderr: 0.00022899507622449586
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3630976543397573
  stderr: 0.0017968722784884028
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.317994333104189
  stderr: 0.1338320843990887
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15187265625
  stderr: 0.00008100292851823378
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
  value: 1.6703368974830461
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.18999640941358126
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.46378891364761193
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 1.070550752817533
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: -0.10613503531094076
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -1.3281692669401415
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 33.244351684562595
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9472969052836198
  stderr: 0.007554287235402731
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0633122756359192
  stderr: 0.0048290634753145704
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5764473845831892
  stderr: 0.0003778447756130444
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07644738458318923
  stderr: 0.0003778447756130444
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20911053430229237
  stderr: 0.001452833144330628
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.956564949333578
  stderr: 0.07875488838094832
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14283188802083333
  stderr: 0.00019721050508225146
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
  value: -2.1292851647410056
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -1.3536271903506762
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.4720903001573892
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -0.5552998442123595
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 0.7455511775965282
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -0.3731438916621083
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.12033229460240136
  stderr: 0.0015438239068449363
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.0008045476282662056
  stderr: 0.008773872443546193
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
