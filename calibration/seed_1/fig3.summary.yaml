target: fig3
quality: paper
seed: 12700046647734732221
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig3.yaml
overrides:
- seed=12700046647734732221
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
  value: 0.5351429249450581
  stderr: 0.0015039138920730044
- name: plateau_energy_b.ratio_1
  value: 0.6002506462480631
  stderr: 0.0015881959517309821
- name: plateau_gamma.ratio_1
  value: 0.891532442805404
  stderr: 0.0026396032060613567
  headline: true
- name: stationarity_z.plateau_gamma.ratio_1
  value: -0.006376392225977801
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_1
  value: -0.1457668729303038
  stderr: 1.0
- name: gamma_q0.ratio_1
  value: 0.8551871806989362
  stderr: 0.0036098517455220728
  headline: true
- name: emission_energy_over_heating.a.ratio_1
  value: 2.000847224551483
  stderr: 0.003079218236167479
- name: wall_power.a.ratio_1
  value: 2.2081540386119403
  stderr: 0.007024569023405351
- name: emission_energy_over_heating.b.ratio_1
  value: 1.9897595706960545
  stderr: 0.004149548724607247
- name: wall_power.b.ratio_1
  value: 0.7951464643202015
  stderr: 0.0041732072617176414
- name: emission_energy_over_heating_exact.ratio_1
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_1
  value: 0.8848936243985832
  stderr: 0.003187750966111753
  headline: true
- name: wall_to_wall_minus_all.ratio_1
  value: -0.006615285279716256
  stderr: 0.0023329314120478085
  headline: true
- name: gamma_q_window_minus_plateau.ratio_1.q_0_1
  value: -0.03136902187267854
  stderr: 0.004133906729430399
- name: gamma_q_window_minus_plateau.ratio_1.q_2_4
  value: -0.02378217944692418
  stderr: 0.0033757639576451615
- name: gamma_q_window_minus_plateau.ratio_1.q_5_9
  value: -0.0010582280134158184
  stderr: 0.002811552526816516
- name: gamma_q_window_minus_plateau.ratio_1.q_10_14
  value: 0.004595128940543258
  stderr: 0.004026267248421323
- name: gamma_q_window_minus_plateau.ratio_1.q_15_19
  value: -0.002835100251320166
  stderr: 0.00378052327838094
- name: gamma_q_window_minus_plateau.ratio_1.q_41_59
  value: -0.008479046750524466
  stderr: 0.0025073530268009785
- name: gamma_q.all.ratio_1.q_0
  value: 0.8551871806989362
  stderr: 0.0036098517455220728
- name: gamma_q.all.ratio_1.q_1
  value: 0.8605610753806537
  stderr: 0.004116535834413621
- name: gamma_q.all.ratio_1.q_2
  value: 0.8674875944508942
  stderr: 0.003432568149849649
- name: gamma_q.all.ratio_1.q_3
  value: 0.8629541979246791
  stderr: 0.00415754378838172
- name: gamma_q.all.ratio_1.q_4
  value: 0.8651405565859148
  stderr: 0.005662729626940085
- name: gamma_q.all.ratio_1.q_5
  value: 0.8828837113177767
  stderr: 0.004637317366255809
- name: gamma_q.all.ratio_1.q_6
  value: 0.8926886996820957
  stderr: 0.0053492430307482425
- name: gamma_q.all.ratio_1.q_7
  value: 0.893224689254514
  stderr: 0.006135172597431306
- name: gamma_q.all.ratio_1.q_8
  value: 0.8887125126571744
  stderr: 0.008918639248508515
- name: gamma_q.all.ratio_1.q_9
  value: 0.8898598017970558
  stderr: 0.005032371450710068
- name: gamma_q.all.ratio_1.q_10
  value: 0.8969501868690114
  stderr: 0.0063063024353510995
- name: gamma_q.all.ratio_1.q_11
  value: 0.8980989414559857
  stderr: 0.0045872046679176146
- name: gamma_q.all.ratio_1.q_12
  value: 0.8981390702292933
  stderr: 0.004806291081547806
- name: gamma_q.all.ratio_1.q_13
  value: 0.8917685025133103
  stderr: 0.006249810344763828
- name: gamma_q.all.ratio_1.q_14
  value: 0.8942853434978816
  stderr: 0.007398151721066939
- name: gamma_q.all.ratio_1.q_15
  value: 0.8838744386623202
  stderr: 0.008475920405725246
- name: gamma_q.all.ratio_1.q_16
  value: 0.8842316305952597
  stderr: 0.004114018929216464
- name: gamma_q.all.ratio_1.q_17
  value: 0.8825053629102048
  stderr: 0.0038229122328254004
- name: gamma_q.all.ratio_1.q_18
  value: 0.8910006507903802
  stderr: 0.008196101395697422
- name: gamma_q.all.ratio_1.q_19
  value: 0.9029907309242793
  stderr: 0.004331259588739427
- name: gamma_q.all.ratio_1.q_20
  value: 0.8918359642676403
  stderr: 0.005163922403363862
- name: gamma_q.all.ratio_1.q_21
  value: 0.8966623180824632
  stderr: 0.009705607639400439
- name: gamma_q.all.ratio_1.q_22
  value: 0.8779756878547798
  stderr: 0.008595864603246321
- name: gamma_q.all.ratio_1.q_23
  value: 0.8999606520899771
  stderr: 0.008520875009762436
- name: gamma_q.all.ratio_1.q_24
  value: 0.8977794260825133
  stderr: 0.007767172057389922
- name: gamma_q.all.ratio_1.q_25
  value: 0.8951934488952847
  stderr: 0.008632985798069955
- name: gamma_q.all.ratio_1.q_26
  value: 0.8788945247537139
  stderr: 0.007809618190173388
- name: gamma_q.all.ratio_1.q_27
  value: 0.886915936054547
  stderr: 0.005477695302649959
- name: gamma_q.all.ratio_1.q_28
  value: 0.8977371317298878
  stderr: 0.006638802452423508
- name: gamma_q.all.ratio_1.q_29
  value: 0.9046661703910291
  stderr: 0.006527681677756834
- name: gamma_q.all.ratio_1.q_30
  value: 0.8823661603207925
  stderr: 0.007192557475371412
- name: gamma_q.all.ratio_1.q_31
  value: 0.8893918839178331
  stderr: 0.009821774469117124
- name: gamma_q.all.ratio_1.q_32
  value: 0.8843312048719308
  stderr: 0.009464455573875737
- name: gamma_q.all.ratio_1.q_33
  value: 0.8985651237168011
  stderr: 0.009556420047957937
- name: gamma_q.all.ratio_1.q_34
  value: 0.8818384596787926
  stderr: 0.008301065040541473
- name: gamma_q.all.ratio_1.q_35
  value: 0.8972075864513265
  stderr: 0.006480832413735382
- name: gamma_q.all.ratio_1.q_36
  value: 0.894396408593767
  stderr: 0.009414058171811887
- name: gamma_q.all.ratio_1.q_37
  value: 0.8957605586578387
  stderr: 0.008158476043737272
- name: gamma_q.all.ratio_1.q_38
  value: 0.8991894668504102
  stderr: 0.006759422784368577
- name: gamma_q.all.ratio_1.q_39
  value: 0.8892796646760869
  stderr: 0.007093978663799607
- name: gamma_q.all.ratio_1.q_40
  value: 0.8751404584392689
  stderr: 0.009049352067025833
- name: gamma_q.all.ratio_1.q_41
  value: 0.8667475708210886
  stderr: 0.007228187473602359
- name: gamma_q.all.ratio_1.q_42
  value: 0.8764954925587993
  stderr: 0.009142637620081212
- name: gamma_q.all.ratio_1.q_43
  value: 0.8714443250487216
  stderr: 0.00957379002974253
- name: gamma_q.all.ratio_1.q_44
  value: 0.885439611367875
  stderr: 0.006937379482952993
- name: gamma_q.all.ratio_1.q_45
  value: 0.8832268216975178
  stderr: 0.00879877714907355
- name: gamma_q.all.ratio_1.q_46
  value: 0.8915170307711267
  stderr: 0.010246055038460933
- name: gamma_q.all.ratio_1.q_47
  value: 0.8772745283600013
  stderr: 0.008849777460694869
- name: gamma_q.all.ratio_1.q_48
  value: 0.9025269009758812
  stderr: 0.009217197848196499
- name: gamma_q.all.ratio_1.q_49
  value: 0.8835860757584479
  stderr: 0.011649502042299814
- name: gamma_q.all.ratio_1.q_50
  value: 0.8958507161447399
  stderr: 0.01581812352851381
- name: gamma_q.all.ratio_1.q_51
  value: 0.8896671166620692
  stderr: 0.008937248604464527
- name: gamma_q.all.ratio_1.q_52
  value: 0.8856847507446091
  stderr: 0.013025930141127743
- name: gamma_q.all.ratio_1.q_53
  value: 0.899443830762822
  stderr: 0.009431588166819365
- name: gamma_q.all.ratio_1.q_54
  value: 0.8941471183027676
  stderr: 0.012480754516410892
- name: gamma_q.all.ratio_1.q_55
  value: 0.8787305435831989
  stderr: 0.0104733057703978
- name: gamma_q.all.ratio_1.q_56
  value: 0.879973683541361
  stderr: 0.011134193138933863
- name: gamma_q.all.ratio_1.q_57
  value: 0.8831011459622532
  stderr: 0.009867330098237231
- name: gamma_q.all.ratio_1.q_58
  value: 0.8800347408258365
  stderr: 0.007977234306538804
- name: gamma_q.all.ratio_1.q_59
  value: 0.8559070398641277
  stderr: 0.010844520468941375
- name: gamma_q.all.ratio_1.q_60_plus
  value: 0.8856064525928148
  stderr: 0.002129733227708709
- name: gamma_q.wall_to_wall.ratio_1.q_0
  value: 0.7850945085278576
  stderr: 0.009661669736724941
- name: gamma_q.wall_to_wall.ratio_1.q_1
  value: 0.7706761644521862
  stderr: 0.010335887593695933
- name: gamma_q.wall_to_wall.ratio_1.q_2
  value: 0.7685022463380435
  stderr: 0.00887850557370938
- name: gamma_q.wall_to_wall.ratio_1.q_3
  value: 0.7689269972293873
  stderr: 0.00852875649505849
- name: gamma_q.wall_to_wall.ratio_1.q_4
  value: 0.7793251197704466
  stderr: 0.01088407913351092
- name: gamma_q.wall_to_wall.ratio_1.q_5
  value: 0.8241265748977777
  stderr: 0.009898598154638448
- name: gamma_q.wall_to_wall.ratio_1.q_6
  value: 0.8299407575237954
  stderr: 0.007185417071755255
- name: gamma_q.wall_to_wall.ratio_1.q_7
  value: 0.8306615630024312
  stderr: 0.011574781028119522
- name: gamma_q.wall_to_wall.ratio_1.q_8
  value: 0.8516984910016936
  stderr: 0.01758923931652895
- name: gamma_q.wall_to_wall.ratio_1.q_9
  value: 0.8294047455351787
  stderr: 0.012368590228371017
- name: gamma_q.wall_to_wall.ratio_1.q_10
  value: 0.8594003154200215
  stderr: 0.012421816848263566
- name: gamma_q.wall_to_wall.ratio_1.q_11
  value: 0.8610239116543196
  stderr: 0.008410625746855986
- name: gamma_q.wall_to_wall.ratio_1.q_12
  value: 0.8735898249690731
  stderr: 0.01209737954542265
- name: gamma_q.wall_to_wall.ratio_1.q_13
  value: 0.8546537185660605
  stderr: 0.008174996894442592
- name: gamma_q.wall_to_wall.ratio_1.q_14
  value: 0.8650960763263371
  stderr: 0.010377485910925112
- name: gamma_q.wall_to_wall.ratio_1.q_15
  value: 0.8453578698386537
  stderr: 0.010172833045415233
- name: gamma_q.wall_to_wall.ratio_1.q_16
  value: 0.8531260947942207
  stderr: 0.009935591933544985
- name: gamma_q.wall_to_wall.ratio_1.q_17
  value: 0.8546594305859234
  stderr: 0.009547270447629083
- name: gamma_q.wall_to_wall.ratio_1.q_18
  value: 0.8895529485744221
  stderr: 0.013892255484188145
- name: gamma_q.wall_to_wall.ratio_1.q_19
  value: 0.8824415766168648
  stderr: 0.010781232966658907
- name: gamma_q.wall_to_wall.ratio_1.q_20
  value: 0.8856342261868906
  stderr: 0.00785068300754035
- name: gamma_q.wall_to_wall.ratio_1.q_21
  value: 0.8927041649442666
  stderr: 0.011455410176828048
- name: gamma_q.wall_to_wall.ratio_1.q_22
  value: 0.8592206698182704
  stderr: 0.00901467729660194
- name: gamma_q.wall_to_wall.ratio_1.q_23
  value: 0.8877755566635385
  stderr: 0.010869435511971576
- name: gamma_q.wall_to_wall.ratio_1.q_24
  value: 0.8870645246116049
  stderr: 0.011501200376109404
- name: gamma_q.wall_to_wall.ratio_1.q_25
  value: 0.8918420926631018
  stderr: 0.013996368472149601
- name: gamma_q.wall_to_wall.ratio_1.q_26
  value: 0.8820103167656688
  stderr: 0.011509618919573044
- name: gamma_q.wall_to_wall.ratio_1.q_27
  value: 0.8764097331779838
  stderr: 0.00927924642636625
- name: gamma_q.wall_to_wall.ratio_1.q_28
  value: 0.8865577946567593
  stderr: 0.009133284405724902
- name: gamma_q.wall_to_wall.ratio_1.q_29
  value: 0.9007813072640939
  stderr: 0.008692558792340816
- name: gamma_q.wall_to_wall.ratio_1.q_30
  value: 0.883611897436297
  stderr: 0.014458521651497016
- name: gamma_q.wall_to_wall.ratio_1.q_31
  value: 0.8957332972908045
  stderr: 0.01315565483144186
- name: gamma_q.wall_to_wall.ratio_1.q_32
  value: 0.8739038089625785
  stderr: 0.013158341133263833
- name: gamma_q.wall_to_wall.ratio_1.q_33
  value: 0.8915334245531373
  stderr: 0.008383468472651508
- name: gamma_q.wall_to_wall.ratio_1.q_34
  value: 0.8820777105307596
  stderr: 0.011129398943319381
- name: gamma_q.wall_to_wall.ratio_1.q_35
  value: 0.8823167359914066
  stderr: 0.012120398947866057
- name: gamma_q.wall_to_wall.ratio_1.q_36
  value: 0.8876295854680877
  stderr: 0.01081966299175883
- name: gamma_q.wall_to_wall.ratio_1.q_37
  value: 0.9002713983998549
  stderr: 0.017419925759787937
- name: gamma_q.wall_to_wall.ratio_1.q_38
  value: 0.8920279137469989
  stderr: 0.012267984605992455
- name: gamma_q.wall_to_wall.ratio_1.q_39
  value: 0.8810606711199109
  stderr: 0.008766000907095842
- name: gamma_q.wall_to_wall.ratio_1.q_40
  value: 0.8639516863146995
  stderr: 0.01715104336080711
- name: gamma_q.wall_to_wall.ratio_1.q_41
  value: 0.8598176835344226
  stderr: 0.014746576768088247
- name: gamma_q.wall_to_wall.ratio_1.q_42
  value: 0.8706953248087291
  stderr: 0.013722143314792419
- name: gamma_q.wall_to_wall.ratio_1.q_43
  value: 0.8804288923516806
  stderr: 0.011122631428437231
- name: gamma_q.wall_to_wall.ratio_1.q_44
  value: 0.8873759254211638
  stderr: 0.012768629658286347
- name: gamma_q.wall_to_wall.ratio_1.q_45
  value: 0.8880808259023238
  stderr: 0.009236409565140637
- name: gamma_q.wall_to_wall.ratio_1.q_46
  value: 0.8821058205064554
  stderr: 0.011137890174589113
- name: gamma_q.wall_to_wall.ratio_1.q_47
  value: 0.8604975489093973
  stderr: 0.017405803307868246
- name: gamma_q.wall_to_wall.ratio_1.q_48
  value: 0.9089928651001726
  stderr: 0.01649890238922319
- name: gamma_q.wall_to_wall.ratio_1.q_49
  value: 0.8744069190968214
  stderr: 0.01247659872245354
- name: gamma_q.wall_to_wall.ratio_1.q_50
  value: 0.8866202746112901
  stderr: 0.026233172970052294
- name: gamma_q.wall_to_wall.ratio_1.q_51
  value: 0.9055217980340734
  stderr: 0.011621770562298614
- name: gamma_q.wall_to_wall.ratio_1.q_52
  value: 0.8860974824938599
  stderr: 0.018917343843107264
- name: gamma_q.wall_to_wall.ratio_1.q_53
  value: 0.8980838522267631
  stderr: 0.017031805930664706
- name: gamma_q.wall_to_wall.ratio_1.q_54
  value: 0.9134985057479803
  stderr: 0.01616105386906196
- name: gamma_q.wall_to_wall.ratio_1.q_55
  value: 0.8712658587813834
  stderr: 0.015321322740617023
- name: gamma_q.wall_to_wall.ratio_1.q_56
  value: 0.8525121579656298
  stderr: 0.015507587460309086
- name: gamma_q.wall_to_wall.ratio_1.q_57
  value: 0.8768675537096156
  stderr: 0.013731858235406302
- name: gamma_q.wall_to_wall.ratio_1.q_58
  value: 0.8948896792546515
  stderr: 0.01829478973393637
- name: gamma_q.wall_to_wall.ratio_1.q_59
  value: 0.8466638774494323
  stderr: 0.021593601867186937
- name: gamma_q.wall_to_wall.ratio_1.q_60_plus
  value: 0.889662440927714
  stderr: 0.0038634162250783715
- name: plateau_energy_a.ratio_5
  value: 1.1885098786058907
  stderr: 0.0035415760578834396
- name: plateau_energy_b.ratio_5
  value: 1.4215922485164074
  stderr: 0.006578892630848241
- name: plateau_gamma.ratio_5
  value: 0.8360413331222335
  stderr: 0.0027750860224817304
  headline: true
- name: stationarity_z.plateau_gamma.ratio_5
  value: 0.8257622112822869
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_5
  value: -0.08098551657391827
  stderr: 1.0
- name: gamma_q0.ratio_5
  value: 0.197812673468349
  stderr: 0.0007465389930002678
  headline: true
- name: gamma_q0_exact.ratio_5
  value: 0.2
  stderr: 0.0
- name: emission_energy_over_heating.a.ratio_5
  value: 1.997202159939327
  stderr: 0.0037133610781282097
- name: wall_power.a.ratio_5
  value: -0.1614593261898882
  stderr: 0.019576087072905514
- name: emission_energy_over_heating.b.ratio_5
  value: 2.006134580407009
  stderr: 0.006196761944503525
- name: wall_power.b.ratio_5
  value: 9.585658538897846
  stderr: 0.04511981291923836
- name: emission_energy_over_heating_exact.ratio_5
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_5
  value: 0.830492022710814
  stderr: 0.0033433672088103794
  headline: true
- name: wall_to_wall_minus_all.ratio_5
  value: -0.005561410411265455
  stderr: 0.0021288151116727184
  headline: true
- name: gamma_q_window_minus_plateau.ratio_5.q_0_1
  value: -0.5911171692037293
  stderr: 0.0027597104931974784
- name: gamma_q_window_minus_plateau.ratio_5.q_2_4
  value: -0.2630049778768294
  stderr: 0.0046391842684577805
- name: gamma_q_window_minus_plateau.ratio_5.q_5_9
  value: -0.030526048534964434
  stderr: 0.0036621455702850396
- name: gamma_q_window_minus_plateau.ratio_5.q_10_14
  value: 0.0002358826938820835
  stderr: 0.003898105666951312
- name: gamma_q_window_minus_plateau.ratio_5.q_15_19
  value: 0.0018983879351078814
  stderr: 0.004284583097319957
- name: gamma_q_window_minus_plateau.ratio_5.q_41_59
  value: 0.0010703625626031776
  stderr: 0.0034607501383629876
- name: gamma_q.all.ratio_5.q_0
  value: 0.197812673468349
  stderr: 0.0007465389930002678
- name: gamma_q.all.ratio_5.q_1
  value: 0.32315790846116876
  stderr: 0.0013061381459242996
- name: gamma_q.all.ratio_5.q_2
  value: 0.4732027392027047
  stderr: 0.0033486591490285715
- name: gamma_q.all.ratio_5.q_3
  value: 0.6034506439527209
  stderr: 0.0034213830594965445
- name: gamma_q.all.ratio_5.q_4
  value: 0.6999589105672878
  stderr: 0.004960389939763936
- name: gamma_q.all.ratio_5.q_5
  value: 0.7602289754916132
  stderr: 0.006396539842116953
- name: gamma_q.all.ratio_5.q_6
  value: 0.7979121252255691
  stderr: 0.002721839774621979
- name: gamma_q.all.ratio_5.q_7
  value: 0.8157017268887699
  stderr: 0.00476850749142309
- name: gamma_q.all.ratio_5.q_8
  value: 0.8290233264411933
  stderr: 0.004260447367129273
- name: gamma_q.all.ratio_5.q_9
  value: 0.83744975206749
  stderr: 0.005357486155404452
- name: gamma_q.all.ratio_5.q_10
  value: 0.8359178897692359
  stderr: 0.00665997551828239
- name: gamma_q.all.ratio_5.q_11
  value: 0.8385022591427727
  stderr: 0.0042679006341523815
- name: gamma_q.all.ratio_5.q_12
  value: 0.8294664762664103
  stderr: 0.006625522224448956
- name: gamma_q.all.ratio_5.q_13
  value: 0.8420862565736575
  stderr: 0.007055632281695966
- name: gamma_q.all.ratio_5.q_14
  value: 0.8350119836633836
  stderr: 0.005613807089941977
- name: gamma_q.all.ratio_5.q_15
  value: 0.8401004327137793
  stderr: 0.004986459301533593
- name: gamma_q.all.ratio_5.q_16
  value: 0.8343579952662864
  stderr: 0.007894183635108637
- name: gamma_q.all.ratio_5.q_17
  value: 0.8436785655648414
  stderr: 0.005920142335940478
- name: gamma_q.all.ratio_5.q_18
  value: 0.8394047480254319
  stderr: 0.006817191440950447
- name: gamma_q.all.ratio_5.q_19
  value: 0.8319731965876662
  stderr: 0.006841069158128667
- name: gamma_q.all.ratio_5.q_20
  value: 0.8325317947115667
  stderr: 0.005852041014428127
- name: gamma_q.all.ratio_5.q_21
  value: 0.8397811028142669
  stderr: 0.0056283936558549855
- name: gamma_q.all.ratio_5.q_22
  value: 0.8173827173040086
  stderr: 0.006154555087738292
- name: gamma_q.all.ratio_5.q_23
  value: 0.8268269248195527
  stderr: 0.005016940764629353
- name: gamma_q.all.ratio_5.q_24
  value: 0.8379094206053886
  stderr: 0.007985598038913385
- name: gamma_q.all.ratio_5.q_25
  value: 0.8308923508977353
  stderr: 0.005686810975814265
- name: gamma_q.all.ratio_5.q_26
  value: 0.8237162550545559
  stderr: 0.006609446893000247
- name: gamma_q.all.ratio_5.q_27
  value: 0.8295032432423524
  stderr: 0.009366051980188975
- name: gamma_q.all.ratio_5.q_28
  value: 0.8415766001448952
  stderr: 0.008733737391584263
- name: gamma_q.all.ratio_5.q_29
  value: 0.8381733281659997
  stderr: 0.005592607680649983
- name: gamma_q.all.ratio_5.q_30
  value: 0.8331204586107321
  stderr: 0.009331682538205606
- name: gamma_q.all.ratio_5.q_31
  value: 0.8439679467027548
  stderr: 0.010612649749664218
- name: gamma_q.all.ratio_5.q_32
  value: 0.8472730278871988
  stderr: 0.009383961776338216
- name: gamma_q.all.ratio_5.q_33
  value: 0.8472928473550916
  stderr: 0.010528883813625598
- name: gamma_q.all.ratio_5.q_34
  value: 0.8398356572338929
  stderr: 0.007161503242736499
- name: gamma_q.all.ratio_5.q_35
  value: 0.8243245503873712
  stderr: 0.008599048768611171
- name: gamma_q.all.ratio_5.q_36
  value: 0.8322701000598037
  stderr: 0.009000532870532325
- name: gamma_q.all.ratio_5.q_37
  value: 0.8510255603075315
  stderr: 0.007364500447608178
- name: gamma_q.all.ratio_5.q_38
  value: 0.8407701914570136
  stderr: 0.006735316261960593
- name: gamma_q.all.ratio_5.q_39
  value: 0.8510854254402604
  stderr: 0.009107900518008099
- name: gamma_q.all.ratio_5.q_40
  value: 0.8429802390188686
  stderr: 0.011510380252676146
- name: gamma_q.all.ratio_5.q_41
  value: 0.8388973880619922
  stderr: 0.010348442813966022
- name: gamma_q.all.ratio_5.q_42
  value: 0.8396895089112015
  stderr: 0.008245384491423088
- name: gamma_q.all.ratio_5.q_43
  value: 0.8373582764489527
  stderr: 0.007762111606176564
- name: gamma_q.all.ratio_5.q_44
  value: 0.8371361241196312
  stderr: 0.008661086795222038
- name: gamma_q.all.ratio_5.q_45
  value: 0.8269005407555781
  stderr: 0.008474675876972483
- name: gamma_q.all.ratio_5.q_46
  value: 0.8345765645695346
  stderr: 0.011230650894779261
- name: gamma_q.all.ratio_5.q_47
  value: 0.8552441900755434
  stderr: 0.01062435075855808
- name: gamma_q.all.ratio_5.q_48
  value: 0.8329896819115308
  stderr: 0.01206671283478943
- name: gamma_q.all.ratio_5.q_49
  value: 0.8495971635973701
  stderr: 0.010998052012329266
- name: gamma_q.all.ratio_5.q_50
  value: 0.8300991053350948
  stderr: 0.011203182341646505
- name: gamma_q.all.ratio_5.q_51
  value: 0.8293327082024167
  stderr: 0.008391702178772786
- name: gamma_q.all.ratio_5.q_52
  value: 0.824053726078817
  stderr: 0.013275813815909457
- name: gamma_q.all.ratio_5.q_53
  value: 0.8221528694287681
  stderr: 0.014343739863274434
- name: gamma_q.all.ratio_5.q_54
  value: 0.845115715921788
  stderr: 0.011846454451713269
- name: gamma_q.all.ratio_5.q_55
  value: 0.830405007037702
  stderr: 0.008302164663593235
- name: gamma_q.all.ratio_5.q_56
  value: 0.8511879147064365
  stderr: 0.014592734564573996
- name: gamma_q.all.ratio_5.q_57
  value: 0.8338218570015663
  stderr: 0.010489132054838991
- name: gamma_q.all.ratio_5.q_58
  value: 0.8317921984928681
  stderr: 0.009965757718281705
- name: gamma_q.all.ratio_5.q_59
  value: 0.8588034548953964
  stderr: 0.011468373907875345
- name: gamma_q.all.ratio_5.q_60_plus
  value: 0.8360805179078553
  stderr: 0.0024348278389469723
- name: gamma_q.wall_to_wall.ratio_5.q_0
  value: 0.18838624203017398
  stderr: 0.001770110167844727
- name: gamma_q.wall_to_wall.ratio_5.q_1
  value: 0.28801693701941417
  stderr: 0.0038721162260848593
- name: gamma_q.wall_to_wall.ratio_5.q_2
  value: 0.40321206739719057
  stderr: 0.005283404531243674
- name: gamma_q.wall_to_wall.ratio_5.q_3
  value: 0.5215139178734758
  stderr: 0.005228764088053365
- name: gamma_q.wall_to_wall.ratio_5.q_4
  value: 0.6250938325970107
  stderr: 0.011055115754679826
- name: gamma_q.wall_to_wall.ratio_5.q_5
  value: 0.6968210657485943
  stderr: 0.008022833729650554
- name: gamma_q.wall_to_wall.ratio_5.q_6
  value: 0.7463130869291958
  stderr: 0.008091906120757641
- name: gamma_q.wall_to_wall.ratio_5.q_7
  value: 0.7655334387308338
  stderr: 0.007191523333450992
- name: gamma_q.wall_to_wall.ratio_5.q_8
  value: 0.7842064180682562
  stderr: 0.010415774961928193
- name: gamma_q.wall_to_wall.ratio_5.q_9
  value: 0.8118763896960401
  stderr: 0.010577892412030892
- name: gamma_q.wall_to_wall.ratio_5.q_10
  value: 0.8013091279647844
  stderr: 0.008023236860148148
- name: gamma_q.wall_to_wall.ratio_5.q_11
  value: 0.8253568637967819
  stderr: 0.006681883115472005
- name: gamma_q.wall_to_wall.ratio_5.q_12
  value: 0.8122760157349581
  stderr: 0.008778373941147492
- name: gamma_q.wall_to_wall.ratio_5.q_13
  value: 0.8369077791675927
  stderr: 0.00948876587903813
- name: gamma_q.wall_to_wall.ratio_5.q_14
  value: 0.8058097297918337
  stderr: 0.00801259760957106
- name: gamma_q.wall_to_wall.ratio_5.q_15
  value: 0.8167457158117611
  stderr: 0.0088301150019957
- name: gamma_q.wall_to_wall.ratio_5.q_16
  value: 0.8170501255567053
  stderr: 0.012090627904286163
- name: gamma_q.wall_to_wall.ratio_5.q_17
  value: 0.8073626455121348
  stderr: 0.011600794155184153
- name: gamma_q.wall_to_wall.ratio_5.q_18
  value: 0.8193946811290143
  stderr: 0.011790426586336555
- name: gamma_q.wall_to_wall.ratio_5.q_19
  value: 0.8221063109280784
  stderr: 0.009022508486512096
- name: gamma_q.wall_to_wall.ratio_5.q_20
  value: 0.8363697322957425
  stderr: 0.010283477638196708
- name: gamma_q.wall_to_wall.ratio_5.q_21
  value: 0.8430371323738117
  stderr: 0.009293680211879844
- name: gamma_q.wall_to_wall.ratio_5.q_22
  value: 0.8249354943889737
  stderr: 0.013146184164630094
- name: gamma_q.wall_to_wall.ratio_5.q_23
  value: 0.825885177153154
  stderr: 0.011453224929404406
- name: gamma_q.wall_to_wall.ratio_5.q_24
  value: 0.8322319005908756
  stderr: 0.011433287125922629
- name: gamma_q.wall_to_wall.ratio_5.q_25
  value: 0.8168122272388888
  stderr: 0.009214893850827946
- name: gamma_q.wall_to_wall.ratio_5.q_26
  value: 0.8218731828495296
  stderr: 0.010456630755132116
- name: gamma_q.wall_to_wall.ratio_5.q_27
  value: 0.8345662702798284
  stderr: 0.010433267337859221
- name: gamma_q.wall_to_wall.ratio_5.q_28
  value: 0.8391411411876706
  stderr: 0.01133562459280681
- name: gamma_q.wall_to_wall.ratio_5.q_29
  value: 0.8517923350189018
  stderr: 0.009063866836031033
- name: gamma_q.wall_to_wall.ratio_5.q_30
  value: 0.8314936113645132
  stderr: 0.010337089419893497
- name: gamma_q.wall_to_wall.ratio_5.q_31
  value: 0.820493449043447
  stderr: 0.012844453653652995
- name: gamma_q.wall_to_wall.ratio_5.q_32
  value: 0.8252951087500159
  stderr: 0.01374015238466366
- name: gamma_q.wall_to_wall.ratio_5.q_33
  value: 0.8280805734318142
  stderr: 0.014607783962124313
- name: gamma_q.wall_to_wall.ratio_5.q_34
  value: 0.8245997434322174
  stderr: 0.01256456628903185
- name: gamma_q.wall_to_wall.ratio_5.q_35
  value: 0.8121184547783437
  stderr: 0.012497902267369571
- name: gamma_q.wall_to_wall.ratio_5.q_36
  value: 0.8226345818850433
  stderr: 0.010368108000698819
- name: gamma_q.wall_to_wall.ratio_5.q_37
  value: 0.8335474816296053
  stderr: 0.01332638806520778
- name: gamma_q.wall_to_wall.ratio_5.q_38
  value: 0.8258970648376697
  stderr: 0.007263517117746326
- name: gamma_q.wall_to_wall.ratio_5.q_39
  value: 0.8583344855524957
  stderr: 0.01572567041216709
- name: gamma_q.wall_to_wall.ratio_5.q_40
  value: 0.8359463518356784
  stderr: 0.014315939178628806
- name: gamma_q.wall_to_wall.ratio_5.q_41
  value: 0.8358000664878101
  stderr: 0.018497667714371762
- name: gamma_q.wall_to_wall.ratio_5.q_42
  value: 0.8239500168622803
  stderr: 0.014223747967109235
- name: gamma_q.wall_to_wall.ratio_5.q_43
  value: 0.8404990687111376
  stderr: 0.011407017966216825
- name: gamma_q.wall_to_wall.ratio_5.q_44
  value: 0.8124478401410917
  stderr: 0.012582043293635516
- name: gamma_q.wall_to_wall.ratio_5.q_45
  value: 0.8145870380684411
  stderr: 0.016506952101565657
- name: gamma_q.wall_to_wall.ratio_5.q_46
  value: 0.8137577495965854
  stderr: 0.010768716026638371
- name: gamma_q.wall_to_wall.ratio_5.q_47
  value: 0.8409718308855377
  stderr: 0.016892208366100437
- name: gamma_q.wall_to_wall.ratio_5.q_48
  value: 0.8359602734943923
  stderr: 0.011976334133830495
- name: gamma_q.wall_to_wall.ratio_5.q_49
  value: 0.8449531757079867
  stderr: 0.01407909787929515
- name: gamma_q.wall_to_wall.ratio_5.q_50
  value: 0.8029850186909888
  stderr: 0.013279118521328296
- name: gamma_q.wall_to_wall.ratio_5.q_51
  value: 0.8206129140400164
  stderr: 0.013689127968399545
- name: gamma_q.wall_to_wall.ratio_5.q_52
  value: 0.8376738403952689
  stderr: 0.02051803180369303
- name: gamma_q.wall_to_wall.ratio_5.q_53
  value: 0.8073141335588349
  stderr: 0.018523544676478827
- name: gamma_q.wall_to_wall.ratio_5.q_54
  value: 0.8559589033809426
  stderr: 0.020012199274077266
- name: gamma_q.wall_to_wall.ratio_5.q_55
  value: 0.8517323089540756
  stderr: 0.011857408690232933
- name: gamma_q.wall_to_wall.ratio_5.q_56
  value: 0.8634450987869908
  stderr: 0.017675757795176352
- name: gamma_q.wall_to_wall.ratio_5.q_57
  value: 0.8288151307795495
  stderr: 0.014480608633552326
- name: gamma_q.wall_to_wall.ratio_5.q_58
  value: 0.8118209590483655
  stderr: 0.01732123411652195
- name: gamma_q.wall_to_wall.ratio_5.q_59
  value: 0.8646997572461367
  stderr: 0.012426872057093988
- name: gamma_q.wall_to_wall.ratio_5.q_60_plus
  value: 0.8350852139450918
  stderr: 0.0039062978386649565
- name: plateau_energy_a.ratio_25
  value: 4.815724302411807
  stderr: 0.014829224141856305
- name: plateau_energy_b.ratio_25
  value: 6.141009801329388
  stderr: 0.024018548258140374
- name: plateau_gamma.ratio_25
  value: 0.7841909487539513
  stderr: 0.0019509375109510523
  headline: true
- name: stationarity_z.plateau_gamma.ratio_25
  value: -0.7002961304262644
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_25
  value: -0.6248725476347856
  stderr: 1.0
- name: gamma_q0.ratio_25
  value: 0.046091137283467316
  stderr: 0.00016086234333293032
  headline: true
- name: emission_energy_over_heating.a.ratio_25
  value: 1.9989914236568904
  stderr: 0.00265804009571314
- name: wall_power.a.ratio_25
  value: -40.40950427804439
  stderr: 0.15482946578437007
- name: emission_energy_over_heating.b.ratio_25
  value: 2.0028229586308726
  stderr: 0.0038025801577884276
- name: wall_power.b.ratio_25
  value: 111.4776402840568
  stderr: 0.4138412552334466
- name: emission_energy_over_heating_exact.ratio_25
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_25
  value: 0.7857410702455966
  stderr: 0.004021390104277289
  headline: true
- name: wall_to_wall_minus_all.ratio_25
  value: 0.0017098026465563049
  stderr: 0.002735905830618136
  headline: true
- name: gamma_q_window_minus_plateau.ratio_25.q_0_1
  value: -0.7052818959754188
  stderr: 0.002014066155029538
- name: gamma_q_window_minus_plateau.ratio_25.q_2_4
  value: -0.3923658306659957
  stderr: 0.0020753971908389593
- name: gamma_q_window_minus_plateau.ratio_25.q_5_9
  value: -0.08331603615455363
  stderr: 0.0033759578099259776
- name: gamma_q_window_minus_plateau.ratio_25.q_10_14
  value: -0.028357392948858418
  stderr: 0.003927642306049694
- name: gamma_q_window_minus_plateau.ratio_25.q_15_19
  value: -0.008022606633782292
  stderr: 0.0036989309351144195
- name: gamma_q_window_minus_plateau.ratio_25.q_41_59
  value: 0.009566678340623636
  stderr: 0.003599433224386927
- name: gamma_q.all.ratio_25.q_0
  value: 0.046091137283467316
  stderr: 0.00016086234333293032
- name: gamma_q.all.ratio_25.q_1
  value: 0.1462184422825934
  stderr: 0.0006990689936964895
- name: gamma_q.all.ratio_25.q_2
  value: 0.28303845895035273
  stderr: 0.001475801505963497
- name: gamma_q.all.ratio_25.q_3
  value: 0.4311872523274665
  stderr: 0.0033794974659327854
- name: gamma_q.all.ratio_25.q_4
  value: 0.5477633364556005
  stderr: 0.003111799763955404
- name: gamma_q.all.ratio_25.q_5
  value: 0.6391704764551354
  stderr: 0.004508781344180467
- name: gamma_q.all.ratio_25.q_6
  value: 0.6877196915306802
  stderr: 0.004429038801342379
- name: gamma_q.all.ratio_25.q_7
  value: 0.7216363542676294
  stderr: 0.004182761191328318
- name: gamma_q.all.ratio_25.q_8
  value: 0.7407282415827318
  stderr: 0.005980835739607469
- name: gamma_q.all.ratio_25.q_9
  value: 0.7363215805216247
  stderr: 0.00619054667335463
- name: gamma_q.all.ratio_25.q_10
  value: 0.7430937112342707
  stderr: 0.006283209760483841
- name: gamma_q.all.ratio_25.q_11
  value: 0.7472271395070808
  stderr: 0.0062866257921229286
- name: gamma_q.all.ratio_25.q_12
  value: 0.7572642407014948
  stderr: 0.007853651158189461
- name: gamma_q.all.ratio_25.q_13
  value: 0.770092041695699
  stderr: 0.006184065314786258
- name: gamma_q.all.ratio_25.q_14
  value: 0.7647073768290675
  stderr: 0.005203354109068269
- name: gamma_q.all.ratio_25.q_15
  value: 0.7808694242166853
  stderr: 0.005383186325390845
- name: gamma_q.all.ratio_25.q_16
  value: 0.7856219209303976
  stderr: 0.006117964535400402
- name: gamma_q.all.ratio_25.q_17
  value: 0.7708440423679226
  stderr: 0.007739506173757989
- name: gamma_q.all.ratio_25.q_18
  value: 0.7666555225472759
  stderr: 0.0057257547113602775
- name: gamma_q.all.ratio_25.q_19
  value: 0.7764481159145046
  stderr: 0.006092710797671113
- name: gamma_q.all.ratio_25.q_20
  value: 0.7843918826489246
  stderr: 0.007625987739118882
- name: gamma_q.all.ratio_25.q_21
  value: 0.7976601734706529
  stderr: 0.009168934588337565
- name: gamma_q.all.ratio_25.q_22
  value: 0.7903798461761787
  stderr: 0.005392812416383033
- name: gamma_q.all.ratio_25.q_23
  value: 0.788256475792193
  stderr: 0.007917466728440048
- name: gamma_q.all.ratio_25.q_24
  value: 0.7702210402312696
  stderr: 0.009881664969040183
- name: gamma_q.all.ratio_25.q_25
  value: 0.7759151097964939
  stderr: 0.008252905516805421
- name: gamma_q.all.ratio_25.q_26
  value: 0.7728173106277668
  stderr: 0.008853715079283628
- name: gamma_q.all.ratio_25.q_27
  value: 0.7770865312883966
  stderr: 0.006029295157061702
- name: gamma_q.all.ratio_25.q_28
  value: 0.7792554341494696
  stderr: 0.007579562150290442
- name: gamma_q.all.ratio_25.q_29
  value: 0.7852356424563942
  stderr: 0.009702611130541076
- name: gamma_q.all.ratio_25.q_30
  value: 0.7693997293265641
  stderr: 0.006451340537147721
- name: gamma_q.all.ratio_25.q_31
  value: 0.7800615769004434
  stderr: 0.008226256370412794
- name: gamma_q.all.ratio_25.q_32
  value: 0.7814951736687178
  stderr: 0.007958317798976412
- name: gamma_q.all.ratio_25.q_33
  value: 0.7918028887082612
  stderr: 0.008001916279431033
- name: gamma_q.all.ratio_25.q_34
  value: 0.790613535150162
  stderr: 0.011190685910668846
- name: gamma_q.all.ratio_25.q_35
  value: 0.7839762177306088
  stderr: 0.009497840257769712
- name: gamma_q.all.ratio_25.q_36
  value: 0.7882037290372536
  stderr: 0.008038935519569376
- name: gamma_q.all.ratio_25.q_37
  value: 0.7891572167095662
  stderr: 0.006965752784184988
- name: gamma_q.all.ratio_25.q_38
  value: 0.7924058479929893
  stderr: 0.00986794755298377
- name: gamma_q.all.ratio_25.q_39
  value: 0.7948915332135031
  stderr: 0.011357291201171217
- name: gamma_q.all.ratio_25.q_40
  value: 0.7961754106388286
  stderr: 0.010341876405516062
- name: gamma_q.all.ratio_25.q_41
  value: 0.8178469736951092
  stderr: 0.008714911944683598
- name: gamma_q.all.ratio_25.q_42
  value: 0.8042806351579693
  stderr: 0.00731477509169245
- name: gamma_q.all.ratio_25.q_43
  value: 0.7934930076902815
  stderr: 0.010419150208091553
- name: gamma_q.all.ratio_25.q_44
  value: 0.780881077650715
  stderr: 0.012650978202249938
- name: gamma_q.all.ratio_25.q_45
  value: 0.7921785523472309
  stderr: 0.010870183820783981
- name: gamma_q.all.ratio_25.q_46
  value: 0.802878496250836
  stderr: 0.008437544265118635
- name: gamma_q.all.ratio_25.q_47
  value: 0.7900960905898533
  stderr: 0.01291486569132402
- name: gamma_q.all.ratio_25.q_48
  value: 0.7860522175890596
  stderr: 0.006926272435854197
- name: gamma_q.all.ratio_25.q_49
  value: 0.7928786916776909
  stderr: 0.013155263934117775
- name: gamma_q.all.ratio_25.q_50
  value: 0.7915812891718579
  stderr: 0.01003839646592232
- name: gamma_q.all.ratio_25.q_51
  value: 0.7835612418031631
  stderr: 0.010032966703185058
- name: gamma_q.all.ratio_25.q_52
  value: 0.7785261606877698
  stderr: 0.011654455408415271
- name: gamma_q.all.ratio_25.q_53
  value: 0.804008376190882
  stderr: 0.007348212733058373
- name: gamma_q.all.ratio_25.q_54
  value: 0.787974022609033
  stderr: 0.01219081259060734
- name: gamma_q.all.ratio_25.q_55
  value: 0.803109933752249
  stderr: 0.00904302788330307
- name: gamma_q.all.ratio_25.q_56
  value: 0.7906635264545799
  stderr: 0.014325536540018603
- name: gamma_q.all.ratio_25.q_57
  value: 0.802051691227586
  stderr: 0.008498667327309518
- name: gamma_q.all.ratio_25.q_58
  value: 0.7885105392907849
  stderr: 0.011738189311536987
- name: gamma_q.all.ratio_25.q_59
  value: 0.7840806340142087
  stderr: 0.014970255566941336
- name: gamma_q.all.ratio_25.q_60_plus
  value: 0.7913039105347179
  stderr: 0.0025861532534181466
- name: gamma_q.wall_to_wall.ratio_25.q_0
  value: 0.04707186573047951
  stderr: 0.00048354114260389976
- name: gamma_q.wall_to_wall.ratio_25.q_1
  value: 0.1316930331677989
  stderr: 0.001452235405937411
- name: gamma_q.wall_to_wall.ratio_25.q_2
  value: 0.2571721459937216
  stderr: 0.004569265600321934
- name: gamma_q.wall_to_wall.ratio_25.q_3
  value: 0.3944251867716763
  stderr: 0.0067377839439041265
- name: gamma_q.wall_to_wall.ratio_25.q_4
  value: 0.5208778108171825
  stderr: 0.006340957200782608
- name: gamma_q.wall_to_wall.ratio_25.q_5
  value: 0.6054014164939241
  stderr: 0.007780593350398702
- name: gamma_q.wall_to_wall.ratio_25.q_6
  value: 0.6526807752510826
  stderr: 0.008837638806779964
- name: gamma_q.wall_to_wall.ratio_25.q_7
  value: 0.7013649542170062
  stderr: 0.007226157760435213
- name: gamma_q.wall_to_wall.ratio_25.q_8
  value: 0.7186847352263757
  stderr: 0.010435679482027772
- name: gamma_q.wall_to_wall.ratio_25.q_9
  value: 0.7310546541652743
  stderr: 0.010689353129428958
- name: gamma_q.wall_to_wall.ratio_25.q_10
  value: 0.741629736707011
  stderr: 0.008017820067443893
- name: gamma_q.wall_to_wall.ratio_25.q_11
  value: 0.7359085027641775
  stderr: 0.013029940369049054
- name: gamma_q.wall_to_wall.ratio_25.q_12
  value: 0.7381161170604666
  stderr: 0.013201273544728491
- name: gamma_q.wall_to_wall.ratio_25.q_13
  value: 0.7654367343651493
  stderr: 0.011384208603204151
- name: gamma_q.wall_to_wall.ratio_25.q_14
  value: 0.7588940340285699
  stderr: 0.008368144471262025
- name: gamma_q.wall_to_wall.ratio_25.q_15
  value: 0.7834348552831212
  stderr: 0.014109982336829483
- name: gamma_q.wall_to_wall.ratio_25.q_16
  value: 0.7968427226277404
  stderr: 0.013197978771703237
- name: gamma_q.wall_to_wall.ratio_25.q_17
  value: 0.7773930033220565
  stderr: 0.014336077002728521
- name: gamma_q.wall_to_wall.ratio_25.q_18
  value: 0.7794848330910336
  stderr: 0.009461450022352873
- name: gamma_q.wall_to_wall.ratio_25.q_19
  value: 0.776356413299583
  stderr: 0.008472243938748883
- name: gamma_q.wall_to_wall.ratio_25.q_20
  value: 0.7907659227619491
  stderr: 0.014204624201311876
- name: gamma_q.wall_to_wall.ratio_25.q_21
  value: 0.7963836736843575
  stderr: 0.015387014302768409
- name: gamma_q.wall_to_wall.ratio_25.q_22
  value: 0.7937898777308806
  stderr: 0.012784156763779597
- name: gamma_q.wall_to_wall.ratio_25.q_23
  value: 0.8049217798825796
  stderr: 0.012948139777745803
- name: gamma_q.wall_to_wall.ratio_25.q_24
  value: 0.7617923120842395
  stderr: 0.016204479140407298
- name: gamma_q.wall_to_wall.ratio_25.q_25
  value: 0.7854017259854563
  stderr: 0.013369745900119927
- name: gamma_q.wall_to_wall.ratio_25.q_26
  value: 0.7882426810396016
  stderr: 0.012356706950275801
- name: gamma_q.wall_to_wall.ratio_25.q_27
  value: 0.7745741296609514
  stderr: 0.013742168214722923
- name: gamma_q.wall_to_wall.ratio_25.q_28
  value: 0.7849926535273888
  stderr: 0.009025407172818726
- name: gamma_q.wall_to_wall.ratio_25.q_29
  value: 0.7830654146041774
  stderr: 0.013103934572917246
- name: gamma_q.wall_to_wall.ratio_25.q_30
  value: 0.7760517017248754
  stderr: 0.010860490429978529
- name: gamma_q.wall_to_wall.ratio_25.q_31
  value: 0.7750966019420178
  stderr: 0.013828492490698143
- name: gamma_q.wall_to_wall.ratio_25.q_32
  value: 0.781361171915084
  stderr: 0.012323265552141834
- name: gamma_q.wall_to_wall.ratio_25.q_33
  value: 0.7913631394708601
  stderr: 0.01366465246092987
- name: gamma_q.wall_to_wall.ratio_25.q_34
  value: 0.7882797232917482
  stderr: 0.01585494623749569
- name: gamma_q.wall_to_wall.ratio_25.q_35
  value: 0.7880516591221391
  stderr: 0.015292510550276259
- name: gamma_q.wall_to_wall.ratio_25.q_36
  value: 0.7853255587107658
  stderr: 0.014438535926671329
- name: gamma_q.wall_to_wall.ratio_25.q_37
  value: 0.7841871238570156
  stderr: 0.008155195736190238
- name: gamma_q.wall_to_wall.ratio_25.q_38
  value: 0.783540395745064
  stderr: 0.018631029525187984
- name: gamma_q.wall_to_wall.ratio_25.q_39
  value: 0.7910882255238495
  stderr: 0.012886482859087773
- name: gamma_q.wall_to_wall.ratio_25.q_40
  value: 0.7941981678757651
  stderr: 0.019659768399152937
- name: gamma_q.wall_to_wall.ratio_25.q_41
  value: 0.8099217152077074
  stderr: 0.015089619365490166
- name: gamma_q.wall_to_wall.ratio_25.q_42
  value: 0.7906926799266533
  stderr: 0.016272170152225988
- name: gamma_q.wall_to_wall.ratio_25.q_43
  value: 0.7891809558023751
  stderr: 0.012742170006652788
- name: gamma_q.wall_to_wall.ratio_25.q_44
  value: 0.7754016288047325
  stderr: 0.012803134319856345
- name: gamma_q.wall_to_wall.ratio_25.q_45
  value: 0.801553743765901
  stderr: 0.014792270314468866
- name: gamma_q.wall_to_wall.ratio_25.q_46
  value: 0.8117617205944027
  stderr: 0.015865416341768832
- name: gamma_q.wall_to_wall.ratio_25.q_47
  value: 0.777120212781694
  stderr: 0.01920143850608202
- name: gamma_q.wall_to_wall.ratio_25.q_48
  value: 0.7571890776585019
  stderr: 0.009946547027539046
- name: gamma_q.wall_to_wall.ratio_25.q_49
  value: 0.7819607039658875
  stderr: 0.018271336127017902
- name: gamma_q.wall_to_wall.ratio_25.q_50
  value: 0.7819333912028851
  stderr: 0.011862752462456425
- name: gamma_q.wall_to_wall.ratio_25.q_51
  value: 0.783504950291669
  stderr: 0.015970704714233754
- name: gamma_q.wall_to_wall.ratio_25.q_52
  value: 0.8093914505076321
  stderr: 0.013794787575749413
- name: gamma_q.wall_to_wall.ratio_25.q_53
  value: 0.7942545332575981
  stderr: 0.013391195503933032
- name: gamma_q.wall_to_wall.ratio_25.q_54
  value: 0.7938419994837482
  stderr: 0.01702933611322201
- name: gamma_q.wall_to_wall.ratio_25.q_55
  value: 0.8006132025184902
  stderr: 0.0139851201680135
- name: gamma_q.wall_to_wall.ratio_25.q_56
  value: 0.7964824011666516
  stderr: 0.017134407185611003
- name: gamma_q.wall_to_wall.ratio_25.q_57
  value: 0.7991038807433217
  stderr: 0.018441343143918643
- name: gamma_q.wall_to_wall.ratio_25.q_58
  value: 0.7947160862228376
  stderr: 0.016688901473939026
- name: gamma_q.wall_to_wall.ratio_25.q_59
  value: 0.7951409324805536
  stderr: 0.020144141373410192
- name: gamma_q.wall_to_wall.ratio_25.q_60_plus
  value: 0.7917412378883585
  stderr: 0.0031920271533640047
- name: mean_l.ratio_5.q_0_3
  value: 3.0445390010222932
  stderr: 0.0034174747670262817
- name: mode_l.ratio_5.q_0_3
  value: 0.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_0_3
  value: 1.0
  stderr: 0.0
- name: mean_l.ratio_5.q_3_10
  value: 7.41523973279785
  stderr: 0.010872494513940924
- name: mode_l.ratio_5.q_3_10
  value: 3.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_3_10
  value: 10.0
  stderr: 0.0
- name: mean_l.ratio_5.q_10_20
  value: 11.10931287306248
  stderr: 0.014064061486398365
- name: mode_l.ratio_5.q_10_20
  value: 8.25
  stderr: 0.0
- name: fwhm_l.ratio_5.q_10_20
  value: 15.5
  stderr: 0.755836663902989
- name: mean_l.ratio_5.q_20_40
  value: 14.000221879493132
  stderr: 0.01909706709910204
- name: mode_l.ratio_5.q_20_40
  value: 12.25
  stderr: 1.1608859763129193
- name: fwhm_l.ratio_5.q_20_40
  value: 20.5
  stderr: 0.9682458365518543
- name: mean_l.ratio_5.q_40_100000
  value: 15.78402887199038
  stderr: 0.022487201463288867
- name: mode_l.ratio_5.q_40_100000
  value: 15.25
  stderr: 0.8385254915624212
- name: fwhm_l.ratio_5.q_40_100000
  value: 22.0
  stderr: 0.0
