target: fig3
quality: paper
seed: 4428466839509643059
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig3.yaml
overrides:
- seed=4428466839509643059
geometry:
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  l_bin: 0.5
  l_ratio: 5.0
  lz: 32.0
  onset_windows:
  - 0.0
  - 2.0
  - 5.0
  - 10.0
  - 15.0
  - 20.0
  p_l_q_bounds:
  - 0.0
  - 3.0
  - 10.0
  - 20.0
  - 40.0
  - 100000.0
  plateau:
  - 20.0
  - 40.0
  q_max: 60.0
statistics:
- name: plateau_energy_a.ratio_1
  value: 0.5367336271376434
  stderr: 0.001286988243146048
- name: plateau_energy_b.ratio_1
  value: 0.6018590396782595
  stderr: 0.0016637318223551383
- name: plateau_gamma.ratio_1
  value: 0.891792914541201
  stderr: 0.0020515767844963115
  headline: true
- name: stationarity_z.plateau_gamma.ratio_1
  value: 0.15558041976816697
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_1
  value: 0.9689307194377118
  stderr: 1.0
- name: gamma_q0.ratio_1
  value: 0.8472871691845387
  stderr: 0.0038039023152018855
  headline: true
- name: emission_energy_over_heating.a.ratio_1
  value: 1.99270654504931
  stderr: 0.0021150585259072487
- name: wall_power.a.ratio_1
  value: 2.2005440342047438
  stderr: 0.007859831827900414
- name: emission_energy_over_heating.b.ratio_1
  value: 2.002876703779968
  stderr: 0.005731656280654101
- name: wall_power.b.ratio_1
  value: 0.8046418345147898
  stderr: 0.005972064815670779
- name: emission_energy_over_heating_exact.ratio_1
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_1
  value: 0.8803838222666835
  stderr: 0.003156598277730945
  headline: true
- name: wall_to_wall_minus_all.ratio_1
  value: -0.01135245979835485
  stderr: 0.0023310140534860617
  headline: true
- name: gamma_q_window_minus_plateau.ratio_1.q_0_1
  value: -0.04412833666728999
  stderr: 0.003482172388717994
- name: gamma_q_window_minus_plateau.ratio_1.q_2_4
  value: -0.02548539499578517
  stderr: 0.0038467339059621735
- name: gamma_q_window_minus_plateau.ratio_1.q_5_9
  value: 0.0026679067198467354
  stderr: 0.004488110090222921
- name: gamma_q_window_minus_plateau.ratio_1.q_10_14
  value: 0.004439780363463042
  stderr: 0.004599392278876034
- name: gamma_q_window_minus_plateau.ratio_1.q_15_19
  value: 0.005201247127524566
  stderr: 0.004541889835570807
- name: gamma_q_window_minus_plateau.ratio_1.q_41_59
  value: -0.0024867300703778072
  stderr: 0.003168717917722604
- name: gamma_q.all.ratio_1.q_0
  value: 0.8472871691845387
  stderr: 0.0038039023152018855
- name: gamma_q.all.ratio_1.q_1
  value: 0.8409238069691674
  stderr: 0.0030323847914609098
- name: gamma_q.all.ratio_1.q_2
  value: 0.8564710476272586
  stderr: 0.002708312873867439
- name: gamma_q.all.ratio_1.q_3
  value: 0.862046983335818
  stderr: 0.004815867242397576
- name: gamma_q.all.ratio_1.q_4
  value: 0.8765998272390569
  stderr: 0.005004319078471863
- name: gamma_q.all.ratio_1.q_5
  value: 0.8810629764604426
  stderr: 0.005749568589182599
- name: gamma_q.all.ratio_1.q_6
  value: 0.8935635234606096
  stderr: 0.0059887003395783615
- name: gamma_q.all.ratio_1.q_7
  value: 0.8952446630532039
  stderr: 0.006009554180303338
- name: gamma_q.all.ratio_1.q_8
  value: 0.8966831272959744
  stderr: 0.0061888287891841
- name: gamma_q.all.ratio_1.q_9
  value: 0.9048214035677912
  stderr: 0.00689582529990302
- name: gamma_q.all.ratio_1.q_10
  value: 0.8916775080844175
  stderr: 0.006551054855459664
- name: gamma_q.all.ratio_1.q_11
  value: 0.9104056343659505
  stderr: 0.006434578010173299
- name: gamma_q.all.ratio_1.q_12
  value: 0.885738794900175
  stderr: 0.006046280975201121
- name: gamma_q.all.ratio_1.q_13
  value: 0.895879587062001
  stderr: 0.007783899843173979
- name: gamma_q.all.ratio_1.q_14
  value: 0.8962649725712701
  stderr: 0.008756111493029434
- name: gamma_q.all.ratio_1.q_15
  value: 0.891089510692788
  stderr: 0.006103901674703571
- name: gamma_q.all.ratio_1.q_16
  value: 0.896564139445718
  stderr: 0.006188572646740674
- name: gamma_q.all.ratio_1.q_17
  value: 0.8918942845297377
  stderr: 0.00906270458990572
- name: gamma_q.all.ratio_1.q_18
  value: 0.9058518808481608
  stderr: 0.006528002250037266
- name: gamma_q.all.ratio_1.q_19
  value: 0.9009930019592258
  stderr: 0.008271243728674623
- name: gamma_q.all.ratio_1.q_20
  value: 0.8946861339878516
  stderr: 0.006899652473060206
- name: gamma_q.all.ratio_1.q_21
  value: 0.880803963518725
  stderr: 0.006023367103794466
- name: gamma_q.all.ratio_1.q_22
  value: 0.8792288064866802
  stderr: 0.009229098716997794
- name: gamma_q.all.ratio_1.q_23
  value: 0.8795205995667993
  stderr: 0.0059333699059145
- name: gamma_q.all.ratio_1.q_24
  value: 0.8698022729328528
  stderr: 0.00781826614260832
- name: gamma_q.all.ratio_1.q_25
  value: 0.8967795919379457
  stderr: 0.008175765252496522
- name: gamma_q.all.ratio_1.q_26
  value: 0.8926515857618061
  stderr: 0.007218016757722499
- name: gamma_q.all.ratio_1.q_27
  value: 0.9053424629457779
  stderr: 0.007381636218999249
- name: gamma_q.all.ratio_1.q_28
  value: 0.8999935871336145
  stderr: 0.00776662879699285
- name: gamma_q.all.ratio_1.q_29
  value: 0.908299068472345
  stderr: 0.007698236028882259
- name: gamma_q.all.ratio_1.q_30
  value: 0.8859098100928017
  stderr: 0.0063772984588085025
- name: gamma_q.all.ratio_1.q_31
  value: 0.8867081839673407
  stderr: 0.008359987102744207
- name: gamma_q.all.ratio_1.q_32
  value: 0.8889775956787606
  stderr: 0.00643013706854461
- name: gamma_q.all.ratio_1.q_33
  value: 0.9032321626528299
  stderr: 0.008080043237218424
- name: gamma_q.all.ratio_1.q_34
  value: 0.899453866632054
  stderr: 0.01081219172322888
- name: gamma_q.all.ratio_1.q_35
  value: 0.8972500794975219
  stderr: 0.010315265176001846
- name: gamma_q.all.ratio_1.q_36
  value: 0.8988497190835768
  stderr: 0.009194227193041601
- name: gamma_q.all.ratio_1.q_37
  value: 0.889903521948456
  stderr: 0.007954112571090542
- name: gamma_q.all.ratio_1.q_38
  value: 0.9038906586204548
  stderr: 0.008418462757658085
- name: gamma_q.all.ratio_1.q_39
  value: 0.8866498368915193
  stderr: 0.006594985607348241
- name: gamma_q.all.ratio_1.q_40
  value: 0.8861779947678313
  stderr: 0.008896171850369974
- name: gamma_q.all.ratio_1.q_41
  value: 0.8921762332515017
  stderr: 0.01049791321591781
- name: gamma_q.all.ratio_1.q_42
  value: 0.891956474746973
  stderr: 0.007908412017950717
- name: gamma_q.all.ratio_1.q_43
  value: 0.8687193700319222
  stderr: 0.009672162481205365
- name: gamma_q.all.ratio_1.q_44
  value: 0.8885829742670839
  stderr: 0.0067838451401130906
- name: gamma_q.all.ratio_1.q_45
  value: 0.89587953283107
  stderr: 0.007844865563209028
- name: gamma_q.all.ratio_1.q_46
  value: 0.8793306989984808
  stderr: 0.007771798545877819
- name: gamma_q.all.ratio_1.q_47
  value: 0.8861574271524475
  stderr: 0.008589216321679598
- name: gamma_q.all.ratio_1.q_48
  value: 0.8933941472081427
  stderr: 0.011479993669974337
- name: gamma_q.all.ratio_1.q_49
  value: 0.8854053320268579
  stderr: 0.009920144355842925
- name: gamma_q.all.ratio_1.q_50
  value: 0.8874277504526839
  stderr: 0.006153922793235704
- name: gamma_q.all.ratio_1.q_51
  value: 0.9115900771918466
  stderr: 0.006025669225984562
- name: gamma_q.all.ratio_1.q_52
  value: 0.8900541705630134
  stderr: 0.011896825090872113
- name: gamma_q.all.ratio_1.q_53
  value: 0.9067895067266858
  stderr: 0.008802525815986893
- name: gamma_q.all.ratio_1.q_54
  value: 0.8963739510817846
  stderr: 0.011331063146220857
- name: gamma_q.all.ratio_1.q_55
  value: 0.8764626366716296
  stderr: 0.012649422654581861
- name: gamma_q.all.ratio_1.q_56
  value: 0.88151481577843
  stderr: 0.012523168977382005
- name: gamma_q.all.ratio_1.q_57
  value: 0.8917023963163989
  stderr: 0.009900321048750604
- name: gamma_q.all.ratio_1.q_58
  value: 0.9025025207417229
  stderr: 0.012197186183216899
- name: gamma_q.all.ratio_1.q_59
  value: 0.8758637866340161
  stderr: 0.013973116299661737
- name: gamma_q.all.ratio_1.q_60_plus
  value: 0.8839828981528429
  stderr: 0.0022414498902663224
- name: gamma_q.wall_to_wall.ratio_1.q_0
  value: 0.769017730020494
  stderr: 0.006345881973734892
- name: gamma_q.wall_to_wall.ratio_1.q_1
  value: 0.7494061808319179
  stderr: 0.007161466423366946
- name: gamma_q.wall_to_wall.ratio_1.q_2
  value: 0.7548637419388353
  stderr: 0.011986579474064049
- name: gamma_q.wall_to_wall.ratio_1.q_3
  value: 0.758162658623719
  stderr: 0.00798595789744631
- name: gamma_q.wall_to_wall.ratio_1.q_4
  value: 0.7809376647073234
  stderr: 0.010052407756860341
- name: gamma_q.wall_to_wall.ratio_1.q_5
  value: 0.827569111033434
  stderr: 0.00912037368085275
- name: gamma_q.wall_to_wall.ratio_1.q_6
  value: 0.8473159852860035
  stderr: 0.005036218297483871
- name: gamma_q.wall_to_wall.ratio_1.q_7
  value: 0.8515311271166742
  stderr: 0.011958355868371831
- name: gamma_q.wall_to_wall.ratio_1.q_8
  value: 0.8410638651819183
  stderr: 0.01126842497094847
- name: gamma_q.wall_to_wall.ratio_1.q_9
  value: 0.8680810083357846
  stderr: 0.013323776862474757
- name: gamma_q.wall_to_wall.ratio_1.q_10
  value: 0.8541998355358693
  stderr: 0.011656332128772649
- name: gamma_q.wall_to_wall.ratio_1.q_11
  value: 0.8756673283104922
  stderr: 0.011766545802940832
- name: gamma_q.wall_to_wall.ratio_1.q_12
  value: 0.8593098655435119
  stderr: 0.008804549739274881
- name: gamma_q.wall_to_wall.ratio_1.q_13
  value: 0.8588340572614589
  stderr: 0.01429884146298939
- name: gamma_q.wall_to_wall.ratio_1.q_14
  value: 0.8598719786395641
  stderr: 0.014619297623971067
- name: gamma_q.wall_to_wall.ratio_1.q_15
  value: 0.8640678055952737
  stderr: 0.012937521741819558
- name: gamma_q.wall_to_wall.ratio_1.q_16
  value: 0.8646136866200084
  stderr: 0.008109439766573743
- name: gamma_q.wall_to_wall.ratio_1.q_17
  value: 0.8766127762727991
  stderr: 0.013877292451390801
- name: gamma_q.wall_to_wall.ratio_1.q_18
  value: 0.8883866365494112
  stderr: 0.009941701885821703
- name: gamma_q.wall_to_wall.ratio_1.q_19
  value: 0.8777232014357387
  stderr: 0.011007008313806462
- name: gamma_q.wall_to_wall.ratio_1.q_20
  value: 0.8776236684870401
  stderr: 0.010972523735416927
- name: gamma_q.wall_to_wall.ratio_1.q_21
  value: 0.8811077544883962
  stderr: 0.011769966529117402
- name: gamma_q.wall_to_wall.ratio_1.q_22
  value: 0.8647058219242266
  stderr: 0.013574805716061025
- name: gamma_q.wall_to_wall.ratio_1.q_23
  value: 0.8520599874485979
  stderr: 0.009788231204985134
- name: gamma_q.wall_to_wall.ratio_1.q_24
  value: 0.853947165584156
  stderr: 0.008517070159867562
- name: gamma_q.wall_to_wall.ratio_1.q_25
  value: 0.8819434648231333
  stderr: 0.009830879600376596
- name: gamma_q.wall_to_wall.ratio_1.q_26
  value: 0.8742158789797376
  stderr: 0.0073793708469763585
- name: gamma_q.wall_to_wall.ratio_1.q_27
  value: 0.893290265957555
  stderr: 0.012069189088634545
- name: gamma_q.wall_to_wall.ratio_1.q_28
  value: 0.8869502985341436
  stderr: 0.011422190567662222
- name: gamma_q.wall_to_wall.ratio_1.q_29
  value: 0.8952972533519978
  stderr: 0.011431952375267933
- name: gamma_q.wall_to_wall.ratio_1.q_30
  value: 0.8620319930973916
  stderr: 0.008608581788215478
- name: gamma_q.wall_to_wall.ratio_1.q_31
  value: 0.883047697971506
  stderr: 0.01028108816746802
- name: gamma_q.wall_to_wall.ratio_1.q_32
  value: 0.8786478552848721
  stderr: 0.00852287056315696
- name: gamma_q.wall_to_wall.ratio_1.q_33
  value: 0.8907714701238058
  stderr: 0.014038582399108592
- name: gamma_q.wall_to_wall.ratio_1.q_34
  value: 0.8889826627175202
  stderr: 0.011047784554699258
- name: gamma_q.wall_to_wall.ratio_1.q_35
  value: 0.8804277131641819
  stderr: 0.015563098011031928
- name: gamma_q.wall_to_wall.ratio_1.q_36
  value: 0.8931208175894483
  stderr: 0.01227527811645949
- name: gamma_q.wall_to_wall.ratio_1.q_37
  value: 0.8865458310566837
  stderr: 0.011431566886829248
- name: gamma_q.wall_to_wall.ratio_1.q_38
  value: 0.9165865652455937
  stderr: 0.012835907088275951
- name: gamma_q.wall_to_wall.ratio_1.q_39
  value: 0.8867416526520872
  stderr: 0.008810896523335941
- name: gamma_q.wall_to_wall.ratio_1.q_40
  value: 0.8754581107791416
  stderr: 0.012155204666654037
- name: gamma_q.wall_to_wall.ratio_1.q_41
  value: 0.8958667882616919
  stderr: 0.015342479149672072
- name: gamma_q.wall_to_wall.ratio_1.q_42
  value: 0.8999124076041825
  stderr: 0.013702952404701766
- name: gamma_q.wall_to_wall.ratio_1.q_43
  value: 0.8640592536255853
  stderr: 0.01192646108061312
- name: gamma_q.wall_to_wall.ratio_1.q_44
  value: 0.8763078718032634
  stderr: 0.011779816338647603
- name: gamma_q.wall_to_wall.ratio_1.q_45
  value: 0.8974619806074121
  stderr: 0.014220181900857847
- name: gamma_q.wall_to_wall.ratio_1.q_46
  value: 0.903332612747436
  stderr: 0.013014229492463347
- name: gamma_q.wall_to_wall.ratio_1.q_47
  value: 0.8992586810821137
  stderr: 0.010707138636819906
- name: gamma_q.wall_to_wall.ratio_1.q_48
  value: 0.8834166443558285
  stderr: 0.012826872726205685
- name: gamma_q.wall_to_wall.ratio_1.q_49
  value: 0.8957171026767581
  stderr: 0.013931358988891763
- name: gamma_q.wall_to_wall.ratio_1.q_50
  value: 0.8908495850169905
  stderr: 0.010899723085152238
- name: gamma_q.wall_to_wall.ratio_1.q_51
  value: 0.9017735932081666
  stderr: 0.009099534612494093
- name: gamma_q.wall_to_wall.ratio_1.q_52
  value: 0.9006655105523267
  stderr: 0.012622193423999341
- name: gamma_q.wall_to_wall.ratio_1.q_53
  value: 0.9055944277040915
  stderr: 0.011712068043716007
- name: gamma_q.wall_to_wall.ratio_1.q_54
  value: 0.8877539486365861
  stderr: 0.014713369708483281
- name: gamma_q.wall_to_wall.ratio_1.q_55
  value: 0.8599790422865036
  stderr: 0.015332899095278454
- name: gamma_q.wall_to_wall.ratio_1.q_56
  value: 0.8770652825777963
  stderr: 0.01311147984317628
- name: gamma_q.wall_to_wall.ratio_1.q_57
  value: 0.8936274929115103
  stderr: 0.012023535809426222
- name: gamma_q.wall_to_wall.ratio_1.q_58
  value: 0.8989619061572723
  stderr: 0.017159917267155912
- name: gamma_q.wall_to_wall.ratio_1.q_59
  value: 0.8818786139118411
  stderr: 0.019326686065394595
- name: gamma_q.wall_to_wall.ratio_1.q_60_plus
  value: 0.8848400236469994
  stderr: 0.0034995503926731663
- name: plateau_energy_a.ratio_5
  value: 1.1851862981136108
  stderr: 0.003334795602261449
- name: plateau_energy_b.ratio_5
  value: 1.417005522702981
  stderr: 0.004293180350781834
- name: plateau_gamma.ratio_5
  value: 0.8364020316962717
  stderr: 0.0018522006622257356
  headline: true
- name: stationarity_z.plateau_gamma.ratio_5
  value: 0.6094894251382205
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_5
  value: -0.1007329336546455
  stderr: 1.0
- name: gamma_q0.ratio_5
  value: 0.19793996871198555
  stderr: 0.0009006116886392316
  headline: true
- name: gamma_q0_exact.ratio_5
  value: 0.2
  stderr: 0.0
- name: emission_energy_over_heating.a.ratio_5
  value: 2.004667476035787
  stderr: 0.0028275609574254664
- name: wall_power.a.ratio_5
  value: -0.13241320963548858
  stderr: 0.02353447494930169
- name: emission_energy_over_heating.b.ratio_5
  value: 2.002323508780272
  stderr: 0.004916819810727052
- name: wall_power.b.ratio_5
  value: 9.537456561520477
  stderr: 0.05278190032998778
- name: emission_energy_over_heating_exact.ratio_5
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_5
  value: 0.833904580912579
  stderr: 0.003654311179949962
  headline: true
- name: wall_to_wall_minus_all.ratio_5
  value: -0.002457531160376801
  stderr: 0.0027712872716822165
  headline: true
- name: gamma_q_window_minus_plateau.ratio_5.q_0_1
  value: -0.5915500303764166
  stderr: 0.002227777544247248
- name: gamma_q_window_minus_plateau.ratio_5.q_2_4
  value: -0.26694029813127673
  stderr: 0.0039316483041221435
- name: gamma_q_window_minus_plateau.ratio_5.q_5_9
  value: -0.039891315043852904
  stderr: 0.0035834671780885265
- name: gamma_q_window_minus_plateau.ratio_5.q_10_14
  value: -0.00462439551320637
  stderr: 0.002898999141005454
- name: gamma_q_window_minus_plateau.ratio_5.q_15_19
  value: -0.005470192358069781
  stderr: 0.005751798340922187
- name: gamma_q_window_minus_plateau.ratio_5.q_41_59
  value: 0.004105697703965627
  stderr: 0.0035917979156526846
- name: gamma_q.all.ratio_5.q_0
  value: 0.19793996871198555
  stderr: 0.0009006116886392316
- name: gamma_q.all.ratio_5.q_1
  value: 0.32151467837624076
  stderr: 0.0016821062855262555
- name: gamma_q.all.ratio_5.q_2
  value: 0.4712725078646824
  stderr: 0.002958247523675263
- name: gamma_q.all.ratio_5.q_3
  value: 0.5978575647672961
  stderr: 0.0036515309449070203
- name: gamma_q.all.ratio_5.q_4
  value: 0.6958758784503473
  stderr: 0.006020410229353029
- name: gamma_q.all.ratio_5.q_5
  value: 0.7579334078563276
  stderr: 0.004385318840366016
- name: gamma_q.all.ratio_5.q_6
  value: 0.7920257894772884
  stderr: 0.00559510774249479
- name: gamma_q.all.ratio_5.q_7
  value: 0.8091017430458176
  stderr: 0.007746378973215275
- name: gamma_q.all.ratio_5.q_8
  value: 0.8171071698743221
  stderr: 0.004033239719382807
- name: gamma_q.all.ratio_5.q_9
  value: 0.8152450200159348
  stderr: 0.0063802784255199245
- name: gamma_q.all.ratio_5.q_10
  value: 0.8318550804459763
  stderr: 0.006103435174783869
- name: gamma_q.all.ratio_5.q_11
  value: 0.8334757503228728
  stderr: 0.006862589224690109
- name: gamma_q.all.ratio_5.q_12
  value: 0.8260765720424148
  stderr: 0.0067654813225856885
- name: gamma_q.all.ratio_5.q_13
  value: 0.8335651532596436
  stderr: 0.006522189066519528
- name: gamma_q.all.ratio_5.q_14
  value: 0.8333601883884955
  stderr: 0.007494941966448478
- name: gamma_q.all.ratio_5.q_15
  value: 0.8312112316804668
  stderr: 0.007863658915017066
- name: gamma_q.all.ratio_5.q_16
  value: 0.8316209885023625
  stderr: 0.008224135077613033
- name: gamma_q.all.ratio_5.q_17
  value: 0.8230745453715796
  stderr: 0.006332739973226024
- name: gamma_q.all.ratio_5.q_18
  value: 0.8342399904000511
  stderr: 0.006740172806787626
- name: gamma_q.all.ratio_5.q_19
  value: 0.8347643212368172
  stderr: 0.009601441324427282
- name: gamma_q.all.ratio_5.q_20
  value: 0.8423699452334276
  stderr: 0.0071922644921538865
- name: gamma_q.all.ratio_5.q_21
  value: 0.841642883573246
  stderr: 0.007462925736212325
- name: gamma_q.all.ratio_5.q_22
  value: 0.8287575468220645
  stderr: 0.008552161219120254
- name: gamma_q.all.ratio_5.q_23
  value: 0.8305131861392934
  stderr: 0.005220906669595229
- name: gamma_q.all.ratio_5.q_24
  value: 0.8357689301802207
  stderr: 0.007184401212672956
- name: gamma_q.all.ratio_5.q_25
  value: 0.8360095332490354
  stderr: 0.007113513168432213
- name: gamma_q.all.ratio_5.q_26
  value: 0.8408620535559437
  stderr: 0.005891174177390985
- name: gamma_q.all.ratio_5.q_27
  value: 0.8466397315376891
  stderr: 0.007530872555179284
- name: gamma_q.all.ratio_5.q_28
  value: 0.825606391237848
  stderr: 0.007587742446242492
- name: gamma_q.all.ratio_5.q_29
  value: 0.8313112311031876
  stderr: 0.008070742547199269
- name: gamma_q.all.ratio_5.q_30
  value: 0.8271763718814259
  stderr: 0.006249755599385112
- name: gamma_q.all.ratio_5.q_31
  value: 0.8532000836742167
  stderr: 0.00943318353864282
- name: gamma_q.all.ratio_5.q_32
  value: 0.8447757071747709
  stderr: 0.010466997074258544
- name: gamma_q.all.ratio_5.q_33
  value: 0.827845890990996
  stderr: 0.006962044320674561
- name: gamma_q.all.ratio_5.q_34
  value: 0.8325238696142131
  stderr: 0.007372399243912553
- name: gamma_q.all.ratio_5.q_35
  value: 0.8403027786729989
  stderr: 0.005797226979978627
- name: gamma_q.all.ratio_5.q_36
  value: 0.8475546709732504
  stderr: 0.009173149631099931
- name: gamma_q.all.ratio_5.q_37
  value: 0.8218795398046012
  stderr: 0.0062530425789820996
- name: gamma_q.all.ratio_5.q_38
  value: 0.8297902679149128
  stderr: 0.008357705255352808
- name: gamma_q.all.ratio_5.q_39
  value: 0.8423378855736406
  stderr: 0.00848593890633557
- name: gamma_q.all.ratio_5.q_40
  value: 0.8364809320037245
  stderr: 0.011257341867057367
- name: gamma_q.all.ratio_5.q_41
  value: 0.8466100792947363
  stderr: 0.011038836017081692
- name: gamma_q.all.ratio_5.q_42
  value: 0.8381973645218397
  stderr: 0.009069049848265493
- name: gamma_q.all.ratio_5.q_43
  value: 0.829847155246082
  stderr: 0.007852819889979866
- name: gamma_q.all.ratio_5.q_44
  value: 0.8467281934721286
  stderr: 0.009950626581381414
- name: gamma_q.all.ratio_5.q_45
  value: 0.8483243350155901
  stderr: 0.009317025644498335
- name: gamma_q.all.ratio_5.q_46
  value: 0.8456474583107781
  stderr: 0.007366101035152391
- name: gamma_q.all.ratio_5.q_47
  value: 0.8581283754962967
  stderr: 0.011587208243507683
- name: gamma_q.all.ratio_5.q_48
  value: 0.8347185778422571
  stderr: 0.007798679525686339
- name: gamma_q.all.ratio_5.q_49
  value: 0.8434971505907523
  stderr: 0.008370973966455817
- name: gamma_q.all.ratio_5.q_50
  value: 0.8178670631132764
  stderr: 0.012488073595008094
- name: gamma_q.all.ratio_5.q_51
  value: 0.832787648913281
  stderr: 0.010686621569855635
- name: gamma_q.all.ratio_5.q_52
  value: 0.8291125565964824
  stderr: 0.011814251796972503
- name: gamma_q.all.ratio_5.q_53
  value: 0.8222887519384644
  stderr: 0.01109516008228204
- name: gamma_q.all.ratio_5.q_54
  value: 0.8355313609173025
  stderr: 0.009691472982776377
- name: gamma_q.all.ratio_5.q_55
  value: 0.843410559488286
  stderr: 0.010001090678217014
- name: gamma_q.all.ratio_5.q_56
  value: 0.856468531712334
  stderr: 0.010878644396000387
- name: gamma_q.all.ratio_5.q_57
  value: 0.842764939911979
  stderr: 0.008358012483883745
- name: gamma_q.all.ratio_5.q_58
  value: 0.8378098559285512
  stderr: 0.009952437391560567
- name: gamma_q.all.ratio_5.q_59
  value: 0.8656175635263379
  stderr: 0.012045334496878907
- name: gamma_q.all.ratio_5.q_60_plus
  value: 0.8368797776303645
  stderr: 0.002059155568476032
- name: gamma_q.wall_to_wall.ratio_5.q_0
  value: 0.1886610398720912
  stderr: 0.0016496842396499206
- name: gamma_q.wall_to_wall.ratio_5.q_1
  value: 0.2923978050067729
  stderr: 0.005557193469958725
- name: gamma_q.wall_to_wall.ratio_5.q_2
  value: 0.40805629263385346
  stderr: 0.005148904870352554
- name: gamma_q.wall_to_wall.ratio_5.q_3
  value: 0.5168494562259701
  stderr: 0.0059986345100288265
- name: gamma_q.wall_to_wall.ratio_5.q_4
  value: 0.6298731220055129
  stderr: 0.010095038703938679
- name: gamma_q.wall_to_wall.ratio_5.q_5
  value: 0.7108498060751244
  stderr: 0.01050600135457515
- name: gamma_q.wall_to_wall.ratio_5.q_6
  value: 0.7590726692890732
  stderr: 0.0070118932741597365
- name: gamma_q.wall_to_wall.ratio_5.q_7
  value: 0.7904909168696929
  stderr: 0.014531203317260842
- name: gamma_q.wall_to_wall.ratio_5.q_8
  value: 0.7985079744085424
  stderr: 0.0072419773593844
- name: gamma_q.wall_to_wall.ratio_5.q_9
  value: 0.7810111614373753
  stderr: 0.013264059045630255
- name: gamma_q.wall_to_wall.ratio_5.q_10
  value: 0.8108635604377898
  stderr: 0.01274223067534977
- name: gamma_q.wall_to_wall.ratio_5.q_11
  value: 0.8121619054388792
  stderr: 0.010580117169181915
- name: gamma_q.wall_to_wall.ratio_5.q_12
  value: 0.801281962088203
  stderr: 0.012480478777894474
- name: gamma_q.wall_to_wall.ratio_5.q_13
  value: 0.8092809944786226
  stderr: 0.012075210646316295
- name: gamma_q.wall_to_wall.ratio_5.q_14
  value: 0.8124779574704499
  stderr: 0.01007444658594349
- name: gamma_q.wall_to_wall.ratio_5.q_15
  value: 0.8240251900598005
  stderr: 0.013437619172036534
- name: gamma_q.wall_to_wall.ratio_5.q_16
  value: 0.8365275254889734
  stderr: 0.012555099063638765
- name: gamma_q.wall_to_wall.ratio_5.q_17
  value: 0.8071352656147892
  stderr: 0.01027044746201433
- name: gamma_q.wall_to_wall.ratio_5.q_18
  value: 0.8296790359697732
  stderr: 0.011100043186546045
- name: gamma_q.wall_to_wall.ratio_5.q_19
  value: 0.8384110976464746
  stderr: 0.006801505399049605
- name: gamma_q.wall_to_wall.ratio_5.q_20
  value: 0.8430396217164347
  stderr: 0.01008223071204179
- name: gamma_q.wall_to_wall.ratio_5.q_21
  value: 0.8476928523769574
  stderr: 0.010016574701220029
- name: gamma_q.wall_to_wall.ratio_5.q_22
  value: 0.8441063180286604
  stderr: 0.01504107812709653
- name: gamma_q.wall_to_wall.ratio_5.q_23
  value: 0.8262399414811449
  stderr: 0.009831607602064012
- name: gamma_q.wall_to_wall.ratio_5.q_24
  value: 0.8179596810451017
  stderr: 0.011686724257963084
- name: gamma_q.wall_to_wall.ratio_5.q_25
  value: 0.8341874932392812
  stderr: 0.011901160265515943
- name: gamma_q.wall_to_wall.ratio_5.q_26
  value: 0.8289377976703686
  stderr: 0.014307251711980013
- name: gamma_q.wall_to_wall.ratio_5.q_27
  value: 0.8503936054714245
  stderr: 0.011988742609727678
- name: gamma_q.wall_to_wall.ratio_5.q_28
  value: 0.8241084474930823
  stderr: 0.011358815587216863
- name: gamma_q.wall_to_wall.ratio_5.q_29
  value: 0.818383454925467
  stderr: 0.008498346482123092
- name: gamma_q.wall_to_wall.ratio_5.q_30
  value: 0.8160176814729335
  stderr: 0.009147218535911964
- name: gamma_q.wall_to_wall.ratio_5.q_31
  value: 0.8656443015676738
  stderr: 0.018742614777004306
- name: gamma_q.wall_to_wall.ratio_5.q_32
  value: 0.8477536354867482
  stderr: 0.014954532587394416
- name: gamma_q.wall_to_wall.ratio_5.q_33
  value: 0.8194074603829035
  stderr: 0.009868734660218438
- name: gamma_q.wall_to_wall.ratio_5.q_34
  value: 0.8212466904017943
  stderr: 0.013788975177343251
- name: gamma_q.wall_to_wall.ratio_5.q_35
  value: 0.8358202846183405
  stderr: 0.010397832066411561
- name: gamma_q.wall_to_wall.ratio_5.q_36
  value: 0.8497518916437521
  stderr: 0.0116140752206307
- name: gamma_q.wall_to_wall.ratio_5.q_37
  value: 0.8116628004918811
  stderr: 0.015352380286513492
- name: gamma_q.wall_to_wall.ratio_5.q_38
  value: 0.8325466890811105
  stderr: 0.010658805102832312
- name: gamma_q.wall_to_wall.ratio_5.q_39
  value: 0.8496097923875486
  stderr: 0.01153349161354463
- name: gamma_q.wall_to_wall.ratio_5.q_40
  value: 0.8282168389051097
  stderr: 0.01757654830612616
- name: gamma_q.wall_to_wall.ratio_5.q_41
  value: 0.8472764900654126
  stderr: 0.012633562102618167
- name: gamma_q.wall_to_wall.ratio_5.q_42
  value: 0.835184928387302
  stderr: 0.013066704749552096
- name: gamma_q.wall_to_wall.ratio_5.q_43
  value: 0.8390779650865826
  stderr: 0.011406915377361668
- name: gamma_q.wall_to_wall.ratio_5.q_44
  value: 0.8358450451472568
  stderr: 0.016703389070566312
- name: gamma_q.wall_to_wall.ratio_5.q_45
  value: 0.83574799343905
  stderr: 0.012401538070481227
- name: gamma_q.wall_to_wall.ratio_5.q_46
  value: 0.8318162570787502
  stderr: 0.014479692944760852
- name: gamma_q.wall_to_wall.ratio_5.q_47
  value: 0.8628956983823979
  stderr: 0.01802998958533165
- name: gamma_q.wall_to_wall.ratio_5.q_48
  value: 0.8377053499990558
  stderr: 0.013194332899692409
- name: gamma_q.wall_to_wall.ratio_5.q_49
  value: 0.8307976317532293
  stderr: 0.008488877620215633
- name: gamma_q.wall_to_wall.ratio_5.q_50
  value: 0.8107497370699046
  stderr: 0.02021144648488037
- name: gamma_q.wall_to_wall.ratio_5.q_51
  value: 0.8267213922589426
  stderr: 0.013573777669686203
- name: gamma_q.wall_to_wall.ratio_5.q_52
  value: 0.8356517835715417
  stderr: 0.014779606224614505
- name: gamma_q.wall_to_wall.ratio_5.q_53
  value: 0.8170647055855321
  stderr: 0.012111865403002617
- name: gamma_q.wall_to_wall.ratio_5.q_54
  value: 0.8095335234645487
  stderr: 0.013533992755174609
- name: gamma_q.wall_to_wall.ratio_5.q_55
  value: 0.8341872033595121
  stderr: 0.0212274955980712
- name: gamma_q.wall_to_wall.ratio_5.q_56
  value: 0.8519941166940902
  stderr: 0.013531752976733546
- name: gamma_q.wall_to_wall.ratio_5.q_57
  value: 0.8426640247256164
  stderr: 0.012044621193247961
- name: gamma_q.wall_to_wall.ratio_5.q_58
  value: 0.8395487385131505
  stderr: 0.0162475751069814
- name: gamma_q.wall_to_wall.ratio_5.q_59
  value: 0.8685729006329409
  stderr: 0.021213719786871033
- name: gamma_q.wall_to_wall.ratio_5.q_60_plus
  value: 0.8400822349594338
  stderr: 0.004287150620685271
- name: plateau_energy_a.ratio_25
  value: 4.809105290558559
  stderr: 0.02240742578607356
- name: plateau_energy_b.ratio_25
  value: 6.126651853686122
  stderr: 0.02903645854072304
- name: plateau_gamma.ratio_25
  value: 0.784948354404232
  stderr: 0.001846600934426214
  headline: true
- name: stationarity_z.plateau_gamma.ratio_25
  value: 1.7394852183348442
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_25
  value: 0.6779432255369008
  stderr: 1.0
- name: gamma_q0.ratio_25
  value: 0.04586329575024092
  stderr: 0.00018179244192896178
  headline: true
- name: emission_energy_over_heating.a.ratio_25
  value: 1.9979907495007745
  stderr: 0.0024752197431738288
- name: wall_power.a.ratio_25
  value: -40.0419564317094
  stderr: 0.23641881563794498
- name: emission_energy_over_heating.b.ratio_25
  value: 1.991102692024169
  stderr: 0.0034596373397804323
- name: wall_power.b.ratio_25
  value: 110.67917276239973
  stderr: 0.6029094627333907
- name: emission_energy_over_heating_exact.ratio_25
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_25
  value: 0.7807088474590637
  stderr: 0.0032892127270729185
  headline: true
- name: wall_to_wall_minus_all.ratio_25
  value: -0.004249568849237592
  stderr: 0.002407893347254728
  headline: true
- name: gamma_q_window_minus_plateau.ratio_25.q_0_1
  value: -0.7065120494105503
  stderr: 0.0018441160805165477
- name: gamma_q_window_minus_plateau.ratio_25.q_2_4
  value: -0.3917475346563339
  stderr: 0.00326972433647042
- name: gamma_q_window_minus_plateau.ratio_25.q_5_9
  value: -0.08568985189147516
  stderr: 0.003658719022490469
- name: gamma_q_window_minus_plateau.ratio_25.q_10_14
  value: -0.0259574274021952
  stderr: 0.004263018655141031
- name: gamma_q_window_minus_plateau.ratio_25.q_15_19
  value: -0.01097663234391466
  stderr: 0.00248630744168762
- name: gamma_q_window_minus_plateau.ratio_25.q_41_59
  value: 0.004510538514457263
  stderr: 0.002561347380874493
- name: gamma_q.all.ratio_25.q_0
  value: 0.04586329575024092
  stderr: 0.00018179244192896178
- name: gamma_q.all.ratio_25.q_1
  value: 0.14469806466001042
  stderr: 0.0004599969340170651
- name: gamma_q.all.ratio_25.q_2
  value: 0.28413232980296066
  stderr: 0.0019351064979810215
- name: gamma_q.all.ratio_25.q_3
  value: 0.43018794859808507
  stderr: 0.004166463619362809
- name: gamma_q.all.ratio_25.q_4
  value: 0.5528247901594499
  stderr: 0.003965973325120998
- name: gamma_q.all.ratio_25.q_5
  value: 0.6443834844819949
  stderr: 0.004509177134331544
- name: gamma_q.all.ratio_25.q_6
  value: 0.686623071488747
  stderr: 0.006102491411818557
- name: gamma_q.all.ratio_25.q_7
  value: 0.7162067329430823
  stderr: 0.004919974341110025
- name: gamma_q.all.ratio_25.q_8
  value: 0.732997128014119
  stderr: 0.005348638413149147
- name: gamma_q.all.ratio_25.q_9
  value: 0.734773532789954
  stderr: 0.0038885322501048445
- name: gamma_q.all.ratio_25.q_10
  value: 0.7456032276783346
  stderr: 0.006929361858619435
- name: gamma_q.all.ratio_25.q_11
  value: 0.7537253712294762
  stderr: 0.004841981516156103
- name: gamma_q.all.ratio_25.q_12
  value: 0.7564504271168023
  stderr: 0.005992082755838781
- name: gamma_q.all.ratio_25.q_13
  value: 0.7642372349005216
  stderr: 0.006945270059355665
- name: gamma_q.all.ratio_25.q_14
  value: 0.7781463585349112
  stderr: 0.008217573506573614
- name: gamma_q.all.ratio_25.q_15
  value: 0.7769530714797145
  stderr: 0.00613869490935818
- name: gamma_q.all.ratio_25.q_16
  value: 0.7812127191078856
  stderr: 0.004979000496105933
- name: gamma_q.all.ratio_25.q_17
  value: 0.7640821203764837
  stderr: 0.006213684649023313
- name: gamma_q.all.ratio_25.q_18
  value: 0.7671439209591112
  stderr: 0.007345469587387174
- name: gamma_q.all.ratio_25.q_19
  value: 0.780030502774531
  stderr: 0.006200143917809164
- name: gamma_q.all.ratio_25.q_20
  value: 0.7806507185905234
  stderr: 0.009247390487237673
- name: gamma_q.all.ratio_25.q_21
  value: 0.7789976546197525
  stderr: 0.00794171904938244
- name: gamma_q.all.ratio_25.q_22
  value: 0.7837082127251077
  stderr: 0.008433084237788512
- name: gamma_q.all.ratio_25.q_23
  value: 0.7734965373809333
  stderr: 0.008919376757106173
- name: gamma_q.all.ratio_25.q_24
  value: 0.7733760719431112
  stderr: 0.006773411763344043
- name: gamma_q.all.ratio_25.q_25
  value: 0.7901573758972532
  stderr: 0.0074485803319639205
- name: gamma_q.all.ratio_25.q_26
  value: 0.7735893959219715
  stderr: 0.009901684004817784
- name: gamma_q.all.ratio_25.q_27
  value: 0.7884337643245721
  stderr: 0.004964272667019415
- name: gamma_q.all.ratio_25.q_28
  value: 0.7836963749008712
  stderr: 0.008719993223267832
- name: gamma_q.all.ratio_25.q_29
  value: 0.7844668907245661
  stderr: 0.006050767741851403
- name: gamma_q.all.ratio_25.q_30
  value: 0.7822366426424665
  stderr: 0.0057313689223777945
- name: gamma_q.all.ratio_25.q_31
  value: 0.7768721081165046
  stderr: 0.008776199030570848
- name: gamma_q.all.ratio_25.q_32
  value: 0.7802380520912905
  stderr: 0.007565777136852699
- name: gamma_q.all.ratio_25.q_33
  value: 0.7915462544902234
  stderr: 0.007541900249787065
- name: gamma_q.all.ratio_25.q_34
  value: 0.7865701650096353
  stderr: 0.00886859973407983
- name: gamma_q.all.ratio_25.q_35
  value: 0.7954063470899972
  stderr: 0.009448929090421207
- name: gamma_q.all.ratio_25.q_36
  value: 0.7846787845057972
  stderr: 0.009028328695741035
- name: gamma_q.all.ratio_25.q_37
  value: 0.8040351807505658
  stderr: 0.00808324429929337
- name: gamma_q.all.ratio_25.q_38
  value: 0.793749523703429
  stderr: 0.009042153536092721
- name: gamma_q.all.ratio_25.q_39
  value: 0.8121931569286164
  stderr: 0.007966222319544474
- name: gamma_q.all.ratio_25.q_40
  value: 0.7893113695750756
  stderr: 0.009733141338549967
- name: gamma_q.all.ratio_25.q_41
  value: 0.7910892002276595
  stderr: 0.005578383911291215
- name: gamma_q.all.ratio_25.q_42
  value: 0.7847620317490701
  stderr: 0.009073400531595588
- name: gamma_q.all.ratio_25.q_43
  value: 0.7953940680590992
  stderr: 0.008586955806311124
- name: gamma_q.all.ratio_25.q_44
  value: 0.7839607260580603
  stderr: 0.012147737514898846
- name: gamma_q.all.ratio_25.q_45
  value: 0.799666420405524
  stderr: 0.013135328478665177
- name: gamma_q.all.ratio_25.q_46
  value: 0.786712094809721
  stderr: 0.009973093504485456
- name: gamma_q.all.ratio_25.q_47
  value: 0.7904505135951295
  stderr: 0.010208265977629494
- name: gamma_q.all.ratio_25.q_48
  value: 0.7869612030842327
  stderr: 0.008829254318212746
- name: gamma_q.all.ratio_25.q_49
  value: 0.799022157494987
  stderr: 0.010670596592555408
- name: gamma_q.all.ratio_25.q_50
  value: 0.7992752392065802
  stderr: 0.009623145182753317
- name: gamma_q.all.ratio_25.q_51
  value: 0.7968453544223612
  stderr: 0.015943494868201364
- name: gamma_q.all.ratio_25.q_52
  value: 0.7960460156633434
  stderr: 0.011572926596821643
- name: gamma_q.all.ratio_25.q_53
  value: 0.7892429076263008
  stderr: 0.01287588883510656
- name: gamma_q.all.ratio_25.q_54
  value: 0.7672044733766727
  stderr: 0.010463771277134945
- name: gamma_q.all.ratio_25.q_55
  value: 0.780192261395372
  stderr: 0.010444914022555582
- name: gamma_q.all.ratio_25.q_56
  value: 0.7740541817491451
  stderr: 0.011678934215995302
- name: gamma_q.all.ratio_25.q_57
  value: 0.8147440010575748
  stderr: 0.010979942028230402
- name: gamma_q.all.ratio_25.q_58
  value: 0.7916453013288263
  stderr: 0.0103161329815924
- name: gamma_q.all.ratio_25.q_59
  value: 0.7715332174127085
  stderr: 0.012828962354778201
- name: gamma_q.all.ratio_25.q_60_plus
  value: 0.7925388028512209
  stderr: 0.003067034784570174
- name: gamma_q.wall_to_wall.ratio_25.q_0
  value: 0.04676250796451208
  stderr: 0.0006053269844392866
- name: gamma_q.wall_to_wall.ratio_25.q_1
  value: 0.13070504656253742
  stderr: 0.0017172504264554192
- name: gamma_q.wall_to_wall.ratio_25.q_2
  value: 0.2556448036251778
  stderr: 0.003948823532899961
- name: gamma_q.wall_to_wall.ratio_25.q_3
  value: 0.3860020495028953
  stderr: 0.007789493935555876
- name: gamma_q.wall_to_wall.ratio_25.q_4
  value: 0.5071266518155243
  stderr: 0.008560600141066433
- name: gamma_q.wall_to_wall.ratio_25.q_5
  value: 0.6206061335100983
  stderr: 0.012408029050555387
- name: gamma_q.wall_to_wall.ratio_25.q_6
  value: 0.6580041722583692
  stderr: 0.012323839809253653
- name: gamma_q.wall_to_wall.ratio_25.q_7
  value: 0.6959128776624488
  stderr: 0.007292035852990156
- name: gamma_q.wall_to_wall.ratio_25.q_8
  value: 0.7190989518027694
  stderr: 0.009959483894169955
- name: gamma_q.wall_to_wall.ratio_25.q_9
  value: 0.7324409249154898
  stderr: 0.008707128968490711
- name: gamma_q.wall_to_wall.ratio_25.q_10
  value: 0.7451716919649606
  stderr: 0.013672698359579776
- name: gamma_q.wall_to_wall.ratio_25.q_11
  value: 0.7459532831386416
  stderr: 0.009691054399555959
- name: gamma_q.wall_to_wall.ratio_25.q_12
  value: 0.7530380844497964
  stderr: 0.011337869668836126
- name: gamma_q.wall_to_wall.ratio_25.q_13
  value: 0.7481414068396458
  stderr: 0.011365288734240747
- name: gamma_q.wall_to_wall.ratio_25.q_14
  value: 0.7617731811850976
  stderr: 0.008331772087937086
- name: gamma_q.wall_to_wall.ratio_25.q_15
  value: 0.7844302990777722
  stderr: 0.010829524051770055
- name: gamma_q.wall_to_wall.ratio_25.q_16
  value: 0.7736251550461934
  stderr: 0.009810497214890008
- name: gamma_q.wall_to_wall.ratio_25.q_17
  value: 0.7755309626021345
  stderr: 0.0132515368923825
- name: gamma_q.wall_to_wall.ratio_25.q_18
  value: 0.7662035499235872
  stderr: 0.008320316957603418
- name: gamma_q.wall_to_wall.ratio_25.q_19
  value: 0.7873703460255442
  stderr: 0.010851409104198318
- name: gamma_q.wall_to_wall.ratio_25.q_20
  value: 0.777390662777963
  stderr: 0.010278061348044116
- name: gamma_q.wall_to_wall.ratio_25.q_21
  value: 0.7717220974072848
  stderr: 0.011268650944735484
- name: gamma_q.wall_to_wall.ratio_25.q_22
  value: 0.7893530218844816
  stderr: 0.014761168949753413
- name: gamma_q.wall_to_wall.ratio_25.q_23
  value: 0.7599148946761878
  stderr: 0.016136056693005687
- name: gamma_q.wall_to_wall.ratio_25.q_24
  value: 0.7616472948560117
  stderr: 0.01106850735646437
- name: gamma_q.wall_to_wall.ratio_25.q_25
  value: 0.7772975135000313
  stderr: 0.010391925664700446
- name: gamma_q.wall_to_wall.ratio_25.q_26
  value: 0.7717109680376815
  stderr: 0.010862796110102785
- name: gamma_q.wall_to_wall.ratio_25.q_27
  value: 0.7821743763968322
  stderr: 0.006456975021915601
- name: gamma_q.wall_to_wall.ratio_25.q_28
  value: 0.7799284038805986
  stderr: 0.012518044763911301
- name: gamma_q.wall_to_wall.ratio_25.q_29
  value: 0.7726768165071793
  stderr: 0.011508042534125216
- name: gamma_q.wall_to_wall.ratio_25.q_30
  value: 0.7980616458148767
  stderr: 0.012790593335557295
- name: gamma_q.wall_to_wall.ratio_25.q_31
  value: 0.7758545130811538
  stderr: 0.0147598391729398
- name: gamma_q.wall_to_wall.ratio_25.q_32
  value: 0.7742139083550091
  stderr: 0.01293776317793033
- name: gamma_q.wall_to_wall.ratio_25.q_33
  value: 0.7801523514537587
  stderr: 0.013347495879723986
- name: gamma_q.wall_to_wall.ratio_25.q_34
  value: 0.7739969962794832
  stderr: 0.012319645120856784
- name: gamma_q.wall_to_wall.ratio_25.q_35
  value: 0.7960196740336737
  stderr: 0.01021408068516192
- name: gamma_q.wall_to_wall.ratio_25.q_36
  value: 0.7777758478544757
  stderr: 0.011651561243132515
- name: gamma_q.wall_to_wall.ratio_25.q_37
  value: 0.7938772678651418
  stderr: 0.012168596251332443
- name: gamma_q.wall_to_wall.ratio_25.q_38
  value: 0.7803258298860122
  stderr: 0.01435582821973054
- name: gamma_q.wall_to_wall.ratio_25.q_39
  value: 0.8332958955112866
  stderr: 0.01413942348263066
- name: gamma_q.wall_to_wall.ratio_25.q_40
  value: 0.7951322384682099
  stderr: 0.011042456103175932
- name: gamma_q.wall_to_wall.ratio_25.q_41
  value: 0.7912755921543501
  stderr: 0.011809564253163594
- name: gamma_q.wall_to_wall.ratio_25.q_42
  value: 0.7809341214488262
  stderr: 0.01238885894702654
- name: gamma_q.wall_to_wall.ratio_25.q_43
  value: 0.8000049783930255
  stderr: 0.013266388816536688
- name: gamma_q.wall_to_wall.ratio_25.q_44
  value: 0.7797698019850997
  stderr: 0.0174101051551377
- name: gamma_q.wall_to_wall.ratio_25.q_45
  value: 0.8274770454690132
  stderr: 0.015714387613006878
- name: gamma_q.wall_to_wall.ratio_25.q_46
  value: 0.7875063361757951
  stderr: 0.013985698435926666
- name: gamma_q.wall_to_wall.ratio_25.q_47
  value: 0.7921452404538243
  stderr: 0.014046927308798267
- name: gamma_q.wall_to_wall.ratio_25.q_48
  value: 0.7816493663062368
  stderr: 0.016105311151475125
- name: gamma_q.wall_to_wall.ratio_25.q_49
  value: 0.7810931485446214
  stderr: 0.012754518526509792
- name: gamma_q.wall_to_wall.ratio_25.q_50
  value: 0.7697750097645061
  stderr: 0.014398085862667089
- name: gamma_q.wall_to_wall.ratio_25.q_51
  value: 0.7773291529688385
  stderr: 0.02052347525536728
- name: gamma_q.wall_to_wall.ratio_25.q_52
  value: 0.7755680386855095
  stderr: 0.018116997629587142
- name: gamma_q.wall_to_wall.ratio_25.q_53
  value: 0.7801646069635966
  stderr: 0.019214378955230094
- name: gamma_q.wall_to_wall.ratio_25.q_54
  value: 0.7534866343298247
  stderr: 0.01444424975002915
- name: gamma_q.wall_to_wall.ratio_25.q_55
  value: 0.7922604103983112
  stderr: 0.015398987227033105
- name: gamma_q.wall_to_wall.ratio_25.q_56
  value: 0.7725714637144784
  stderr: 0.0190357304034648
- name: gamma_q.wall_to_wall.ratio_25.q_57
  value: 0.8157334263432059
  stderr: 0.01604922225985488
- name: gamma_q.wall_to_wall.ratio_25.q_58
  value: 0.7796847322071315
  stderr: 0.013081078570729765
- name: gamma_q.wall_to_wall.ratio_25.q_59
  value: 0.7602672562950068
  stderr: 0.015358123695647602
- name: gamma_q.wall_to_wall.ratio_25.q_60_plus
  value: 0.7893839322919322
  stderr: 0.0038429133068333945
- name: mean_l.ratio_5.q_0_3
  value: 3.041118159272349
  stderr: 0.004144065713049144
- name: mode_l.ratio_5.q_0_3
  value: 0.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_0_3
  value: 1.0
  stderr: 0.0
- name: mean_l.ratio_5.q_3_10
  value: 7.410510553957739
  stderr: 0.009954847237657922
- name: mode_l.ratio_5.q_3_10
  value: 3.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_3_10
  value: 10.0
  stderr: 0.0
- name: mean_l.ratio_5.q_10_20
  value: 11.107444544779256
  stderr: 0.014967153996830154
- name: mode_l.ratio_5.q_10_20
  value: 7.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_10_20
  value: 15.0
  stderr: 0.897587913521567
- name: mean_l.ratio_5.q_20_40
  value: 14.038760456770532
  stderr: 0.013868864820295519
- name: mode_l.ratio_5.q_20_40
  value: 11.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_20_40
  value: 20.5
  stderr: 0.0
- name: mean_l.ratio_5.q_40_100000
  value: 15.795585453591903
  stderr: 0.015057178922969068
- name: mode_l.ratio_5.q_40_100000
  value: 15.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_40_100000
  value: 22.5
  stderr: 0.0
