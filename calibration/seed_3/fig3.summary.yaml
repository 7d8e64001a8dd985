target: fig3
quality: paper
seed: 9623636551211347586
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig3.yaml
overrides:
- seed=9623636551211347586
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
  value: 0.539120448530421
  stderr: 0.001163048410400021
- name: plateau_energy_b.ratio_1
  value: 0.6042690052955473
  stderr: 0.0016556754284033606
- name: plateau_gamma.ratio_1
  value: 0.8921861684213602
  stderr: 0.0017388850580146
  headline: true
- name: stationarity_z.plateau_gamma.ratio_1
  value: 0.1905075893335095
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_1
  value: 0.8218125789753166
  stderr: 1.0
- name: gamma_q0.ratio_1
  value: 0.8498410779093438
  stderr: 0.00434708978597317
  headline: true
- name: emission_energy_over_heating.a.ratio_1
  value: 2.0002834634701756
  stderr: 0.004290640055835101
- name: wall_power.a.ratio_1
  value: 2.2106719688418357
  stderr: 0.01010747090821134
- name: emission_energy_over_heating.b.ratio_1
  value: 2.003488075088824
  stderr: 0.004687965786934997
- name: wall_power.b.ratio_1
  value: 0.8102602212187898
  stderr: 0.006146397892665731
- name: emission_energy_over_heating_exact.ratio_1
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_1
  value: 0.8822540991291563
  stderr: 0.002938133518372533
  headline: true
- name: wall_to_wall_minus_all.ratio_1
  value: -0.009838405493809946
  stderr: 0.003176584241638574
  headline: true
- name: gamma_q_window_minus_plateau.ratio_1.q_0_1
  value: -0.03761546047848796
  stderr: 0.003963521846290153
- name: gamma_q_window_minus_plateau.ratio_1.q_2_4
  value: -0.023737244060812457
  stderr: 0.002911439957902179
- name: gamma_q_window_minus_plateau.ratio_1.q_5_9
  value: 0.00036144040063779137
  stderr: 0.0036443774815960056
- name: gamma_q_window_minus_plateau.ratio_1.q_10_14
  value: 0.002686469960532012
  stderr: 0.004688765057706173
- name: gamma_q_window_minus_plateau.ratio_1.q_15_19
  value: 0.004970809561277489
  stderr: 0.003899363479206265
- name: gamma_q_window_minus_plateau.ratio_1.q_41_59
  value: -0.0036434163118963525
  stderr: 0.0030790238471547393
- name: gamma_q.all.ratio_1.q_0
  value: 0.8498410779093438
  stderr: 0.00434708978597317
- name: gamma_q.all.ratio_1.q_1
  value: 0.8548534325990915
  stderr: 0.003817225159181815
- name: gamma_q.all.ratio_1.q_2
  value: 0.8654675419756542
  stderr: 0.0046579188900779354
- name: gamma_q.all.ratio_1.q_3
  value: 0.8661503180838863
  stderr: 0.005187872174572276
- name: gamma_q.all.ratio_1.q_4
  value: 0.8652718987921294
  stderr: 0.005434819497359279
- name: gamma_q.all.ratio_1.q_5
  value: 0.882520945442433
  stderr: 0.004495117903259822
- name: gamma_q.all.ratio_1.q_6
  value: 0.8896296659275352
  stderr: 0.006008125914489833
- name: gamma_q.all.ratio_1.q_7
  value: 0.8920805445989327
  stderr: 0.006449171129104225
- name: gamma_q.all.ratio_1.q_8
  value: 0.894900592292057
  stderr: 0.007198407911835415
- name: gamma_q.all.ratio_1.q_9
  value: 0.9019562655349082
  stderr: 0.007329272754005985
- name: gamma_q.all.ratio_1.q_10
  value: 0.9047613904805988
  stderr: 0.008650173819298706
- name: gamma_q.all.ratio_1.q_11
  value: 0.8923657353570194
  stderr: 0.006883588832786763
- name: gamma_q.all.ratio_1.q_12
  value: 0.8811526071800588
  stderr: 0.005672325244942624
- name: gamma_q.all.ratio_1.q_13
  value: 0.8858832622803348
  stderr: 0.00682541091039155
- name: gamma_q.all.ratio_1.q_14
  value: 0.9089175910220895
  stderr: 0.007699585846375169
- name: gamma_q.all.ratio_1.q_15
  value: 0.901449978704486
  stderr: 0.005596068467203686
- name: gamma_q.all.ratio_1.q_16
  value: 0.8993680995916614
  stderr: 0.005896012177247161
- name: gamma_q.all.ratio_1.q_17
  value: 0.894231818426979
  stderr: 0.006398384432681635
- name: gamma_q.all.ratio_1.q_18
  value: 0.8987390002719371
  stderr: 0.007070494582338536
- name: gamma_q.all.ratio_1.q_19
  value: 0.8910291516607639
  stderr: 0.007349199721004975
- name: gamma_q.all.ratio_1.q_20
  value: 0.8937853640626869
  stderr: 0.006306998677938596
- name: gamma_q.all.ratio_1.q_21
  value: 0.8945278196810107
  stderr: 0.006182302705058495
- name: gamma_q.all.ratio_1.q_22
  value: 0.8836043103111196
  stderr: 0.006168519079284792
- name: gamma_q.all.ratio_1.q_23
  value: 0.9023991430634526
  stderr: 0.009157314724573838
- name: gamma_q.all.ratio_1.q_24
  value: 0.8971009090791953
  stderr: 0.005262152427683507
- name: gamma_q.all.ratio_1.q_25
  value: 0.8836431345585563
  stderr: 0.006790959097520421
- name: gamma_q.all.ratio_1.q_26
  value: 0.9041119660464679
  stderr: 0.00844675996340114
- name: gamma_q.all.ratio_1.q_27
  value: 0.8921921457824137
  stderr: 0.008594434248641997
- name: gamma_q.all.ratio_1.q_28
  value: 0.8760063472353788
  stderr: 0.005535449559766451
- name: gamma_q.all.ratio_1.q_29
  value: 0.8983480265166851
  stderr: 0.006896073685174713
- name: gamma_q.all.ratio_1.q_30
  value: 0.8919706394970173
  stderr: 0.006728661950806781
- name: gamma_q.all.ratio_1.q_31
  value: 0.8860447396067433
  stderr: 0.007642428540664639
- name: gamma_q.all.ratio_1.q_32
  value: 0.8880746208952903
  stderr: 0.008279789439487359
- name: gamma_q.all.ratio_1.q_33
  value: 0.8869647839085459
  stderr: 0.008279724898008623
- name: gamma_q.all.ratio_1.q_34
  value: 0.8852250907695797
  stderr: 0.00660384789692766
- name: gamma_q.all.ratio_1.q_35
  value: 0.8953644076251417
  stderr: 0.009235680190405694
- name: gamma_q.all.ratio_1.q_36
  value: 0.9038491202571656
  stderr: 0.007093796961737704
- name: gamma_q.all.ratio_1.q_37
  value: 0.896776599998114
  stderr: 0.007273191854364282
- name: gamma_q.all.ratio_1.q_38
  value: 0.9038720564782483
  stderr: 0.007656563315682517
- name: gamma_q.all.ratio_1.q_39
  value: 0.8827956023174239
  stderr: 0.008598336958696566
- name: gamma_q.all.ratio_1.q_40
  value: 0.8835747664757344
  stderr: 0.0066307378990600385
- name: gamma_q.all.ratio_1.q_41
  value: 0.8785296210949829
  stderr: 0.011306541175897605
- name: gamma_q.all.ratio_1.q_42
  value: 0.8907899835305496
  stderr: 0.010968765959551529
- name: gamma_q.all.ratio_1.q_43
  value: 0.8821464567472201
  stderr: 0.008616744191584865
- name: gamma_q.all.ratio_1.q_44
  value: 0.8829231782703244
  stderr: 0.007101674031619815
- name: gamma_q.all.ratio_1.q_45
  value: 0.8954485716225858
  stderr: 0.007520135804704983
- name: gamma_q.all.ratio_1.q_46
  value: 0.9054337533842522
  stderr: 0.01064788539141429
- name: gamma_q.all.ratio_1.q_47
  value: 0.8783310486662202
  stderr: 0.009138367937508137
- name: gamma_q.all.ratio_1.q_48
  value: 0.8827687033810637
  stderr: 0.006646057287590645
- name: gamma_q.all.ratio_1.q_49
  value: 0.8876954659899214
  stderr: 0.013249242549266372
- name: gamma_q.all.ratio_1.q_50
  value: 0.8901182512366906
  stderr: 0.011259412530016314
- name: gamma_q.all.ratio_1.q_51
  value: 0.8902711381964736
  stderr: 0.007019254705712739
- name: gamma_q.all.ratio_1.q_52
  value: 0.8857293749302394
  stderr: 0.010370270889379382
- name: gamma_q.all.ratio_1.q_53
  value: 0.8918090761818416
  stderr: 0.011816292205225143
- name: gamma_q.all.ratio_1.q_54
  value: 0.893320257767308
  stderr: 0.009342083967475967
- name: gamma_q.all.ratio_1.q_55
  value: 0.8859652334279275
  stderr: 0.01044013454206898
- name: gamma_q.all.ratio_1.q_56
  value: 0.8953716648689484
  stderr: 0.005966086928325666
- name: gamma_q.all.ratio_1.q_57
  value: 0.8906238460617384
  stderr: 0.014221222893514712
- name: gamma_q.all.ratio_1.q_58
  value: 0.9053227484921912
  stderr: 0.01108419911887399
- name: gamma_q.all.ratio_1.q_59
  value: 0.8774777802722409
  stderr: 0.011131696193431417
- name: gamma_q.all.ratio_1.q_60_plus
  value: 0.8875257303658523
  stderr: 0.0021151915980214533
- name: gamma_q.wall_to_wall.ratio_1.q_0
  value: 0.7875074976522974
  stderr: 0.011368741855786513
- name: gamma_q.wall_to_wall.ratio_1.q_1
  value: 0.7697469336396803
  stderr: 0.008715985116290502
- name: gamma_q.wall_to_wall.ratio_1.q_2
  value: 0.7471936272919535
  stderr: 0.010263948155707761
- name: gamma_q.wall_to_wall.ratio_1.q_3
  value: 0.7617320928582374
  stderr: 0.00943613477444483
- name: gamma_q.wall_to_wall.ratio_1.q_4
  value: 0.7774458641770943
  stderr: 0.008594491106956103
- name: gamma_q.wall_to_wall.ratio_1.q_5
  value: 0.818009581877137
  stderr: 0.010284173820867635
- name: gamma_q.wall_to_wall.ratio_1.q_6
  value: 0.8202156144969805
  stderr: 0.007020920820133472
- name: gamma_q.wall_to_wall.ratio_1.q_7
  value: 0.8309672382204918
  stderr: 0.01087482926105933
- name: gamma_q.wall_to_wall.ratio_1.q_8
  value: 0.8452476367895128
  stderr: 0.009432223786848607
- name: gamma_q.wall_to_wall.ratio_1.q_9
  value: 0.8516051367074552
  stderr: 0.012702914425379755
- name: gamma_q.wall_to_wall.ratio_1.q_10
  value: 0.8724578243229989
  stderr: 0.009560037671243391
- name: gamma_q.wall_to_wall.ratio_1.q_11
  value: 0.8556348346066953
  stderr: 0.010058257311851438
- name: gamma_q.wall_to_wall.ratio_1.q_12
  value: 0.837861646989621
  stderr: 0.010631897786611716
- name: gamma_q.wall_to_wall.ratio_1.q_13
  value: 0.8572647754996792
  stderr: 0.007994668841774763
- name: gamma_q.wall_to_wall.ratio_1.q_14
  value: 0.8809029779330624
  stderr: 0.010270949148868067
- name: gamma_q.wall_to_wall.ratio_1.q_15
  value: 0.8671327105292007
  stderr: 0.007194582512645082
- name: gamma_q.wall_to_wall.ratio_1.q_16
  value: 0.8636018073143739
  stderr: 0.00793934803475753
- name: gamma_q.wall_to_wall.ratio_1.q_17
  value: 0.8623334237070562
  stderr: 0.008672875879085868
- name: gamma_q.wall_to_wall.ratio_1.q_18
  value: 0.8769236781344143
  stderr: 0.0077967009908019615
- name: gamma_q.wall_to_wall.ratio_1.q_19
  value: 0.8749204664726395
  stderr: 0.01152934505910631
- name: gamma_q.wall_to_wall.ratio_1.q_20
  value: 0.882984225900831
  stderr: 0.009889905364318859
- name: gamma_q.wall_to_wall.ratio_1.q_21
  value: 0.8929108977294329
  stderr: 0.008451579807823887
- name: gamma_q.wall_to_wall.ratio_1.q_22
  value: 0.8940386524198283
  stderr: 0.012848209232045688
- name: gamma_q.wall_to_wall.ratio_1.q_23
  value: 0.8831280148376023
  stderr: 0.011415063724323408
- name: gamma_q.wall_to_wall.ratio_1.q_24
  value: 0.9020101384220417
  stderr: 0.010534137296001342
- name: gamma_q.wall_to_wall.ratio_1.q_25
  value: 0.8737758305764945
  stderr: 0.013383352022467222
- name: gamma_q.wall_to_wall.ratio_1.q_26
  value: 0.8841808507065209
  stderr: 0.007326822053803456
- name: gamma_q.wall_to_wall.ratio_1.q_27
  value: 0.8665295294573624
  stderr: 0.012580068016540052
- name: gamma_q.wall_to_wall.ratio_1.q_28
  value: 0.8644079261352577
  stderr: 0.012366628890293226
- name: gamma_q.wall_to_wall.ratio_1.q_29
  value: 0.8869283597818438
  stderr: 0.008769024648094802
- name: gamma_q.wall_to_wall.ratio_1.q_30
  value: 0.8689564753093543
  stderr: 0.010424717410264754
- name: gamma_q.wall_to_wall.ratio_1.q_31
  value: 0.8761029806730035
  stderr: 0.012349159820215097
- name: gamma_q.wall_to_wall.ratio_1.q_32
  value: 0.8685982305968974
  stderr: 0.015147643692558338
- name: gamma_q.wall_to_wall.ratio_1.q_33
  value: 0.8809317985379467
  stderr: 0.013511379795755219
- name: gamma_q.wall_to_wall.ratio_1.q_34
  value: 0.8618510271307839
  stderr: 0.010144937295845697
- name: gamma_q.wall_to_wall.ratio_1.q_35
  value: 0.889688960080421
  stderr: 0.011050075639549501
- name: gamma_q.wall_to_wall.ratio_1.q_36
  value: 0.8969857178368411
  stderr: 0.012573711512833966
- name: gamma_q.wall_to_wall.ratio_1.q_37
  value: 0.8980585757157191
  stderr: 0.011749406689392318
- name: gamma_q.wall_to_wall.ratio_1.q_38
  value: 0.9064620904903229
  stderr: 0.014669606966621954
- name: gamma_q.wall_to_wall.ratio_1.q_39
  value: 0.8775030522566281
  stderr: 0.009918009762453044
- name: gamma_q.wall_to_wall.ratio_1.q_40
  value: 0.871026939205869
  stderr: 0.01144383834638205
- name: gamma_q.wall_to_wall.ratio_1.q_41
  value: 0.893910184428985
  stderr: 0.013255941378333826
- name: gamma_q.wall_to_wall.ratio_1.q_42
  value: 0.9008377895975369
  stderr: 0.012588935939550574
- name: gamma_q.wall_to_wall.ratio_1.q_43
  value: 0.8876498156079811
  stderr: 0.010342403869137168
- name: gamma_q.wall_to_wall.ratio_1.q_44
  value: 0.8662152538354475
  stderr: 0.013836038635296559
- name: gamma_q.wall_to_wall.ratio_1.q_45
  value: 0.8874434865047377
  stderr: 0.011462551270588914
- name: gamma_q.wall_to_wall.ratio_1.q_46
  value: 0.9019499445919337
  stderr: 0.014199344196790462
- name: gamma_q.wall_to_wall.ratio_1.q_47
  value: 0.8659249684617205
  stderr: 0.01694121700143651
- name: gamma_q.wall_to_wall.ratio_1.q_48
  value: 0.8669059463678419
  stderr: 0.012336764694300775
- name: gamma_q.wall_to_wall.ratio_1.q_49
  value: 0.8919859952794484
  stderr: 0.01739761186082587
- name: gamma_q.wall_to_wall.ratio_1.q_50
  value: 0.8955713817976306
  stderr: 0.013314196322182953
- name: gamma_q.wall_to_wall.ratio_1.q_51
  value: 0.9099662226688008
  stderr: 0.009359681575214489
- name: gamma_q.wall_to_wall.ratio_1.q_52
  value: 0.9036242679423306
  stderr: 0.015368117593695241
- name: gamma_q.wall_to_wall.ratio_1.q_53
  value: 0.8977470370308435
  stderr: 0.015062360335348378
- name: gamma_q.wall_to_wall.ratio_1.q_54
  value: 0.8876191643269233
  stderr: 0.011994560220193245
- name: gamma_q.wall_to_wall.ratio_1.q_55
  value: 0.8750161677463235
  stderr: 0.014879173141974556
- name: gamma_q.wall_to_wall.ratio_1.q_56
  value: 0.8832199076006113
  stderr: 0.014975935182733928
- name: gamma_q.wall_to_wall.ratio_1.q_57
  value: 0.8841523804376028
  stderr: 0.016727786448307413
- name: gamma_q.wall_to_wall.ratio_1.q_58
  value: 0.9008528240106162
  stderr: 0.015365822873100819
- name: gamma_q.wall_to_wall.ratio_1.q_59
  value: 0.8787110607927671
  stderr: 0.015593048597708383
- name: gamma_q.wall_to_wall.ratio_1.q_60_plus
  value: 0.8839270838356587
  stderr: 0.003722534221453879
- name: plateau_energy_a.ratio_5
  value: 1.18423622237025
  stderr: 0.0038426163140431666
- name: plateau_energy_b.ratio_5
  value: 1.4168641771648862
  stderr: 0.005831414717441563
- name: plateau_gamma.ratio_5
  value: 0.8358149224577619
  stderr: 0.0020406771227848724
  headline: true
- name: stationarity_z.plateau_gamma.ratio_5
  value: 0.9169696173084014
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_5
  value: 1.4329409552736023
  stderr: 1.0
- name: gamma_q0.ratio_5
  value: 0.19765447838797146
  stderr: 0.0007230976698430789
  headline: true
- name: gamma_q0_exact.ratio_5
  value: 0.2
  stderr: 0.0
- name: emission_energy_over_heating.a.ratio_5
  value: 1.9997669756268677
  stderr: 0.0029937630042278156
- name: wall_power.a.ratio_5
  value: -0.12343603446301005
  stderr: 0.014102297481200649
- name: emission_energy_over_heating.b.ratio_5
  value: 2.0028790359834088
  stderr: 0.005405693687014206
- name: wall_power.b.ratio_5
  value: 9.525945135219109
  stderr: 0.03948167839857978
- name: emission_energy_over_heating_exact.ratio_5
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_5
  value: 0.8287865830933803
  stderr: 0.002286689256716559
  headline: true
- name: wall_to_wall_minus_all.ratio_5
  value: -0.006976829355799262
  stderr: 0.0023869182611790597
  headline: true
- name: gamma_q_window_minus_plateau.ratio_5.q_0_1
  value: -0.591959462798411
  stderr: 0.0023959126504253434
- name: gamma_q_window_minus_plateau.ratio_5.q_2_4
  value: -0.2714212001691557
  stderr: 0.0024209678675266525
- name: gamma_q_window_minus_plateau.ratio_5.q_5_9
  value: -0.029771660335198957
  stderr: 0.0031223842067190305
- name: gamma_q_window_minus_plateau.ratio_5.q_10_14
  value: -0.00755439816713932
  stderr: 0.0041465223005932314
- name: gamma_q_window_minus_plateau.ratio_5.q_15_19
  value: 0.0020319884993815762
  stderr: 0.0041766432285696535
- name: gamma_q_window_minus_plateau.ratio_5.q_41_59
  value: 0.0029348765808119293
  stderr: 0.003805980045503886
- name: gamma_q.all.ratio_5.q_0
  value: 0.19765447838797146
  stderr: 0.0007230976698430789
- name: gamma_q.all.ratio_5.q_1
  value: 0.32004887400717247
  stderr: 0.0013707626378099112
- name: gamma_q.all.ratio_5.q_2
  value: 0.46585794821975307
  stderr: 0.0027100361794772207
- name: gamma_q.all.ratio_5.q_3
  value: 0.5920078144912342
  stderr: 0.0037755936524655714
- name: gamma_q.all.ratio_5.q_4
  value: 0.6929207885737151
  stderr: 0.0025712883153503957
- name: gamma_q.all.ratio_5.q_5
  value: 0.7638707939156135
  stderr: 0.0037789710995772014
- name: gamma_q.all.ratio_5.q_6
  value: 0.8016354929008049
  stderr: 0.0037059635634394523
- name: gamma_q.all.ratio_5.q_7
  value: 0.8202649928071483
  stderr: 0.004770543013956714
- name: gamma_q.all.ratio_5.q_8
  value: 0.8285215525696739
  stderr: 0.0067773567130463295
- name: gamma_q.all.ratio_5.q_9
  value: 0.8265200444704067
  stderr: 0.006980608452294861
- name: gamma_q.all.ratio_5.q_10
  value: 0.8338651375976104
  stderr: 0.005733142555973685
- name: gamma_q.all.ratio_5.q_11
  value: 0.8242065303731643
  stderr: 0.006340064727843646
- name: gamma_q.all.ratio_5.q_12
  value: 0.8181527199482508
  stderr: 0.006678074670839136
- name: gamma_q.all.ratio_5.q_13
  value: 0.8308946868147424
  stderr: 0.00644075672496056
- name: gamma_q.all.ratio_5.q_14
  value: 0.8339819760686363
  stderr: 0.0065542118068324185
- name: gamma_q.all.ratio_5.q_15
  value: 0.8293383253670478
  stderr: 0.00430934402178896
- name: gamma_q.all.ratio_5.q_16
  value: 0.838841428074137
  stderr: 0.004498690147053856
- name: gamma_q.all.ratio_5.q_17
  value: 0.839694185453285
  stderr: 0.007324349592771582
- name: gamma_q.all.ratio_5.q_18
  value: 0.835534829278153
  stderr: 0.00795186091160114
- name: gamma_q.all.ratio_5.q_19
  value: 0.8467791224834229
  stderr: 0.008100404023581956
- name: gamma_q.all.ratio_5.q_20
  value: 0.8266705830293359
  stderr: 0.008714867549723934
- name: gamma_q.all.ratio_5.q_21
  value: 0.8336519552754279
  stderr: 0.005621891546175158
- name: gamma_q.all.ratio_5.q_22
  value: 0.838608117251516
  stderr: 0.005829009914583681
- name: gamma_q.all.ratio_5.q_23
  value: 0.8273147865689915
  stderr: 0.006372480355264893
- name: gamma_q.all.ratio_5.q_24
  value: 0.8281809431223416
  stderr: 0.008319015491684864
- name: gamma_q.all.ratio_5.q_25
  value: 0.8374701806605167
  stderr: 0.008995836739993641
- name: gamma_q.all.ratio_5.q_26
  value: 0.8500451613526835
  stderr: 0.008088534155974537
- name: gamma_q.all.ratio_5.q_27
  value: 0.8278450303591421
  stderr: 0.006865660746472532
- name: gamma_q.all.ratio_5.q_28
  value: 0.8311171548469329
  stderr: 0.008570489027010538
- name: gamma_q.all.ratio_5.q_29
  value: 0.8336145150925373
  stderr: 0.005403080416716147
- name: gamma_q.all.ratio_5.q_30
  value: 0.8399929589999293
  stderr: 0.006486450663218055
- name: gamma_q.all.ratio_5.q_31
  value: 0.832876767339527
  stderr: 0.008506852215735253
- name: gamma_q.all.ratio_5.q_32
  value: 0.8417001615257553
  stderr: 0.00852255384990306
- name: gamma_q.all.ratio_5.q_33
  value: 0.8494757682354238
  stderr: 0.00792307907195068
- name: gamma_q.all.ratio_5.q_34
  value: 0.839551274676837
  stderr: 0.009176291467089565
- name: gamma_q.all.ratio_5.q_35
  value: 0.8334425473777638
  stderr: 0.009139916662911819
- name: gamma_q.all.ratio_5.q_36
  value: 0.8364844420476545
  stderr: 0.008775627372176952
- name: gamma_q.all.ratio_5.q_37
  value: 0.8548861206134626
  stderr: 0.008153166195279579
- name: gamma_q.all.ratio_5.q_38
  value: 0.8423879626493768
  stderr: 0.007367459470337903
- name: gamma_q.all.ratio_5.q_39
  value: 0.8325327763653644
  stderr: 0.010324085052801978
- name: gamma_q.all.ratio_5.q_40
  value: 0.8184885196442881
  stderr: 0.007445368433286329
- name: gamma_q.all.ratio_5.q_41
  value: 0.8342032709525815
  stderr: 0.007523119984200399
- name: gamma_q.all.ratio_5.q_42
  value: 0.8233406307033975
  stderr: 0.009036938428060278
- name: gamma_q.all.ratio_5.q_43
  value: 0.8414223415956944
  stderr: 0.009806238069422837
- name: gamma_q.all.ratio_5.q_44
  value: 0.8383943033143775
  stderr: 0.01051898340154984
- name: gamma_q.all.ratio_5.q_45
  value: 0.8309958172085197
  stderr: 0.012005458801248148
- name: gamma_q.all.ratio_5.q_46
  value: 0.8375590927991978
  stderr: 0.007921375967010553
- name: gamma_q.all.ratio_5.q_47
  value: 0.8403974557571133
  stderr: 0.01028903595909669
- name: gamma_q.all.ratio_5.q_48
  value: 0.8493644937579508
  stderr: 0.011411483861902392
- name: gamma_q.all.ratio_5.q_49
  value: 0.8447842943399606
  stderr: 0.012120222090743444
- name: gamma_q.all.ratio_5.q_50
  value: 0.8169249739647967
  stderr: 0.009973055814609685
- name: gamma_q.all.ratio_5.q_51
  value: 0.8289315546989694
  stderr: 0.008822741823122437
- name: gamma_q.all.ratio_5.q_52
  value: 0.8369758464294831
  stderr: 0.006469766799552929
- name: gamma_q.all.ratio_5.q_53
  value: 0.8428457265164957
  stderr: 0.0081371792317826
- name: gamma_q.all.ratio_5.q_54
  value: 0.8428343664872944
  stderr: 0.015229663352010935
- name: gamma_q.all.ratio_5.q_55
  value: 0.8523213521613495
  stderr: 0.012826544448764753
- name: gamma_q.all.ratio_5.q_56
  value: 0.8406778830189768
  stderr: 0.01214983654517937
- name: gamma_q.all.ratio_5.q_57
  value: 0.8516942598278616
  stderr: 0.012972303765603913
- name: gamma_q.all.ratio_5.q_58
  value: 0.8500969164387538
  stderr: 0.012725438086803063
- name: gamma_q.all.ratio_5.q_59
  value: 0.8467785214271943
  stderr: 0.009432917774998594
- name: gamma_q.all.ratio_5.q_60_plus
  value: 0.8356407354799177
  stderr: 0.002505033216475495
- name: gamma_q.wall_to_wall.ratio_5.q_0
  value: 0.18669149415494757
  stderr: 0.0017870441057308403
- name: gamma_q.wall_to_wall.ratio_5.q_1
  value: 0.2849941201564475
  stderr: 0.003793046270352693
- name: gamma_q.wall_to_wall.ratio_5.q_2
  value: 0.40476592305624864
  stderr: 0.005084538669782182
- name: gamma_q.wall_to_wall.ratio_5.q_3
  value: 0.5180283332615123
  stderr: 0.007199199745723834
- name: gamma_q.wall_to_wall.ratio_5.q_4
  value: 0.6204836935173842
  stderr: 0.007283690365719915
- name: gamma_q.wall_to_wall.ratio_5.q_5
  value: 0.6972619308109183
  stderr: 0.007441392038299525
- name: gamma_q.wall_to_wall.ratio_5.q_6
  value: 0.7466216545955212
  stderr: 0.010297136677158397
- name: gamma_q.wall_to_wall.ratio_5.q_7
  value: 0.7877620528610956
  stderr: 0.01156377060685849
- name: gamma_q.wall_to_wall.ratio_5.q_8
  value: 0.7914913607598705
  stderr: 0.009804491852816354
- name: gamma_q.wall_to_wall.ratio_5.q_9
  value: 0.8139545266104865
  stderr: 0.013505814531467255
- name: gamma_q.wall_to_wall.ratio_5.q_10
  value: 0.8068792158958066
  stderr: 0.010536272402494298
- name: gamma_q.wall_to_wall.ratio_5.q_11
  value: 0.8136348671077304
  stderr: 0.012300928142356164
- name: gamma_q.wall_to_wall.ratio_5.q_12
  value: 0.7918348782963118
  stderr: 0.008083588369478121
- name: gamma_q.wall_to_wall.ratio_5.q_13
  value: 0.7959007222799523
  stderr: 0.012686035517854022
- name: gamma_q.wall_to_wall.ratio_5.q_14
  value: 0.8078253984654632
  stderr: 0.00806830625430418
- name: gamma_q.wall_to_wall.ratio_5.q_15
  value: 0.8098930942222029
  stderr: 0.008399834519904361
- name: gamma_q.wall_to_wall.ratio_5.q_16
  value: 0.8226709628015676
  stderr: 0.00775071655144487
- name: gamma_q.wall_to_wall.ratio_5.q_17
  value: 0.8271542097772816
  stderr: 0.007943886373180631
- name: gamma_q.wall_to_wall.ratio_5.q_18
  value: 0.8212780767380585
  stderr: 0.010851927396017147
- name: gamma_q.wall_to_wall.ratio_5.q_19
  value: 0.8451748683546157
  stderr: 0.011764728877932536
- name: gamma_q.wall_to_wall.ratio_5.q_20
  value: 0.8322034528598452
  stderr: 0.012646938402955828
- name: gamma_q.wall_to_wall.ratio_5.q_21
  value: 0.82921804651963
  stderr: 0.008323997755500905
- name: gamma_q.wall_to_wall.ratio_5.q_22
  value: 0.838389417803081
  stderr: 0.00871224710151918
- name: gamma_q.wall_to_wall.ratio_5.q_23
  value: 0.8135428164986158
  stderr: 0.007899396770948485
- name: gamma_q.wall_to_wall.ratio_5.q_24
  value: 0.8132032273030807
  stderr: 0.011048149265909473
- name: gamma_q.wall_to_wall.ratio_5.q_25
  value: 0.8233376359314456
  stderr: 0.010318140966957306
- name: gamma_q.wall_to_wall.ratio_5.q_26
  value: 0.8455951188589628
  stderr: 0.013373179242018765
- name: gamma_q.wall_to_wall.ratio_5.q_27
  value: 0.828762272515932
  stderr: 0.011575747954121274
- name: gamma_q.wall_to_wall.ratio_5.q_28
  value: 0.8298365976614056
  stderr: 0.012155275295901517
- name: gamma_q.wall_to_wall.ratio_5.q_29
  value: 0.8214591531173133
  stderr: 0.008122915309519025
- name: gamma_q.wall_to_wall.ratio_5.q_30
  value: 0.8341944055010457
  stderr: 0.011666583736863224
- name: gamma_q.wall_to_wall.ratio_5.q_31
  value: 0.8128803687083931
  stderr: 0.011748090497141098
- name: gamma_q.wall_to_wall.ratio_5.q_32
  value: 0.8274390649839382
  stderr: 0.011609244158062805
- name: gamma_q.wall_to_wall.ratio_5.q_33
  value: 0.8377330053209563
  stderr: 0.010223644696494399
- name: gamma_q.wall_to_wall.ratio_5.q_34
  value: 0.842659608861345
  stderr: 0.010846491812310337
- name: gamma_q.wall_to_wall.ratio_5.q_35
  value: 0.8256321877795378
  stderr: 0.015440964079920095
- name: gamma_q.wall_to_wall.ratio_5.q_36
  value: 0.8198816468118761
  stderr: 0.010801714731158919
- name: gamma_q.wall_to_wall.ratio_5.q_37
  value: 0.852928278102471
  stderr: 0.012048854940639309
- name: gamma_q.wall_to_wall.ratio_5.q_38
  value: 0.8458912979144595
  stderr: 0.009877703603360906
- name: gamma_q.wall_to_wall.ratio_5.q_39
  value: 0.809843847640292
  stderr: 0.011446318500873343
- name: gamma_q.wall_to_wall.ratio_5.q_40
  value: 0.8265773241852148
  stderr: 0.009594487224801192
- name: gamma_q.wall_to_wall.ratio_5.q_41
  value: 0.8261998577723152
  stderr: 0.014162523476108677
- name: gamma_q.wall_to_wall.ratio_5.q_42
  value: 0.8068282588365973
  stderr: 0.0116425364417404
- name: gamma_q.wall_to_wall.ratio_5.q_43
  value: 0.8386784755637231
  stderr: 0.014620164374543507
- name: gamma_q.wall_to_wall.ratio_5.q_44
  value: 0.824399811862417
  stderr: 0.016849235955832827
- name: gamma_q.wall_to_wall.ratio_5.q_45
  value: 0.8369534496772586
  stderr: 0.013846700021537312
- name: gamma_q.wall_to_wall.ratio_5.q_46
  value: 0.820125151695207
  stderr: 0.011759455601997888
- name: gamma_q.wall_to_wall.ratio_5.q_47
  value: 0.8345853053542241
  stderr: 0.012294752705827298
- name: gamma_q.wall_to_wall.ratio_5.q_48
  value: 0.8347492875784488
  stderr: 0.011853626066284173
- name: gamma_q.wall_to_wall.ratio_5.q_49
  value: 0.8516991297672949
  stderr: 0.015185112864871831
- name: gamma_q.wall_to_wall.ratio_5.q_50
  value: 0.8182698054206498
  stderr: 0.016545148483780473
- name: gamma_q.wall_to_wall.ratio_5.q_51
  value: 0.818195672269233
  stderr: 0.011740759606985915
- name: gamma_q.wall_to_wall.ratio_5.q_52
  value: 0.828349957650065
  stderr: 0.015443755427506693
- name: gamma_q.wall_to_wall.ratio_5.q_53
  value: 0.831940233223902
  stderr: 0.012489326049649502
- name: gamma_q.wall_to_wall.ratio_5.q_54
  value: 0.8400313675803889
  stderr: 0.0186389498666321
- name: gamma_q.wall_to_wall.ratio_5.q_55
  value: 0.8567102943759134
  stderr: 0.014180034332411643
- name: gamma_q.wall_to_wall.ratio_5.q_56
  value: 0.8438010783888272
  stderr: 0.017167220220579912
- name: gamma_q.wall_to_wall.ratio_5.q_57
  value: 0.8561803711695368
  stderr: 0.01900676556460415
- name: gamma_q.wall_to_wall.ratio_5.q_58
  value: 0.8366429684555498
  stderr: 0.019962120767895743
- name: gamma_q.wall_to_wall.ratio_5.q_59
  value: 0.8405361317294062
  stderr: 0.014110397739902164
- name: gamma_q.wall_to_wall.ratio_5.q_60_plus
  value: 0.8360847473241795
  stderr: 0.0018797929296382751
- name: plateau_energy_a.ratio_25
  value: 4.840044301588715
  stderr: 0.015787304327014015
- name: plateau_energy_b.ratio_25
  value: 6.153781835682525
  stderr: 0.028140301574312524
- name: plateau_gamma.ratio_25
  value: 0.7865154194326257
  stderr: 0.002848373654942817
  headline: true
- name: stationarity_z.plateau_gamma.ratio_25
  value: 1.2701815252116833
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_25
  value: 1.1329467696561173
  stderr: 1.0
- name: gamma_q0.ratio_25
  value: 0.04539571115334582
  stderr: 0.00022680083443095712
  headline: true
- name: emission_energy_over_heating.a.ratio_25
  value: 1.9958856685024629
  stderr: 0.0025731286787433463
- name: wall_power.a.ratio_25
  value: -40.61156142004439
  stderr: 0.17756327528270083
- name: emission_energy_over_heating.b.ratio_25
  value: 2.003842283432383
  stderr: 0.004374553281710973
- name: wall_power.b.ratio_25
  value: 111.79962798541396
  stderr: 0.4527605219284674
- name: emission_energy_over_heating_exact.ratio_25
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_25
  value: 0.7922210399586681
  stderr: 0.004011748802397889
  headline: true
- name: wall_to_wall_minus_all.ratio_25
  value: 0.005792491172105334
  stderr: 0.0027582814292130093
  headline: true
- name: gamma_q_window_minus_plateau.ratio_25.q_0_1
  value: -0.7081512496657993
  stderr: 0.002927865287566409
- name: gamma_q_window_minus_plateau.ratio_25.q_2_4
  value: -0.39303012695954037
  stderr: 0.0031671265158163373
- name: gamma_q_window_minus_plateau.ratio_25.q_5_9
  value: -0.0844097036059106
  stderr: 0.005391603795081388
- name: gamma_q_window_minus_plateau.ratio_25.q_10_14
  value: -0.02775711345684817
  stderr: 0.004696946555878994
- name: gamma_q_window_minus_plateau.ratio_25.q_15_19
  value: -0.006112807781152307
  stderr: 0.004350454258119617
- name: gamma_q_window_minus_plateau.ratio_25.q_41_59
  value: 0.004403564437236995
  stderr: 0.00378829296911319
- name: gamma_q.all.ratio_25.q_0
  value: 0.04539571115334582
  stderr: 0.00022680083443095712
- name: gamma_q.all.ratio_25.q_1
  value: 0.14587804091234827
  stderr: 0.0007672858346049712
- name: gamma_q.all.ratio_25.q_2
  value: 0.283557905071231
  stderr: 0.00191563480557748
- name: gamma_q.all.ratio_25.q_3
  value: 0.4285393924328705
  stderr: 0.0024189992951163166
- name: gamma_q.all.ratio_25.q_4
  value: 0.5569256779915858
  stderr: 0.0029951988021788755
- name: gamma_q.all.ratio_25.q_5
  value: 0.6409102827717171
  stderr: 0.003996325227905267
- name: gamma_q.all.ratio_25.q_6
  value: 0.6884359149911766
  stderr: 0.004702793863491826
- name: gamma_q.all.ratio_25.q_7
  value: 0.7207463091786613
  stderr: 0.008150193375735082
- name: gamma_q.all.ratio_25.q_8
  value: 0.740860163966486
  stderr: 0.006448539367533113
- name: gamma_q.all.ratio_25.q_9
  value: 0.7406692236338976
  stderr: 0.007253815825821054
- name: gamma_q.all.ratio_25.q_10
  value: 0.7574803067002204
  stderr: 0.009599806531185157
- name: gamma_q.all.ratio_25.q_11
  value: 0.7627386368378621
  stderr: 0.007080376005517262
- name: gamma_q.all.ratio_25.q_12
  value: 0.7478921638945237
  stderr: 0.00828716700907544
- name: gamma_q.all.ratio_25.q_13
  value: 0.7633381631591367
  stderr: 0.0063137878190086625
- name: gamma_q.all.ratio_25.q_14
  value: 0.7628275418008273
  stderr: 0.005236389899956124
- name: gamma_q.all.ratio_25.q_15
  value: 0.7742380968691794
  stderr: 0.0044444042917719815
- name: gamma_q.all.ratio_25.q_16
  value: 0.7783140219462296
  stderr: 0.005764101148427474
- name: gamma_q.all.ratio_25.q_17
  value: 0.7784220597934312
  stderr: 0.006668847171744573
- name: gamma_q.all.ratio_25.q_18
  value: 0.7793549824172995
  stderr: 0.007755026092577222
- name: gamma_q.all.ratio_25.q_19
  value: 0.7929254854191324
  stderr: 0.008758483970887085
- name: gamma_q.all.ratio_25.q_20
  value: 0.7850536161844935
  stderr: 0.008310961414155193
- name: gamma_q.all.ratio_25.q_21
  value: 0.7637732833909469
  stderr: 0.006325782425172946
- name: gamma_q.all.ratio_25.q_22
  value: 0.7789751352358634
  stderr: 0.006550449298485364
- name: gamma_q.all.ratio_25.q_23
  value: 0.7977562463763537
  stderr: 0.007179699604822982
- name: gamma_q.all.ratio_25.q_24
  value: 0.782086119557222
  stderr: 0.006512807910125984
- name: gamma_q.all.ratio_25.q_25
  value: 0.7814767436513728
  stderr: 0.011103158213560234
- name: gamma_q.all.ratio_25.q_26
  value: 0.7832916726363435
  stderr: 0.005875326332759686
- name: gamma_q.all.ratio_25.q_27
  value: 0.7884459493940587
  stderr: 0.010770782142259152
- name: gamma_q.all.ratio_25.q_28
  value: 0.7952361192760877
  stderr: 0.008087796236257374
- name: gamma_q.all.ratio_25.q_29
  value: 0.782224615338955
  stderr: 0.009840588077901726
- name: gamma_q.all.ratio_25.q_30
  value: 0.7798357286918787
  stderr: 0.005708302424541107
- name: gamma_q.all.ratio_25.q_31
  value: 0.8004009916232797
  stderr: 0.007964599645516324
- name: gamma_q.all.ratio_25.q_32
  value: 0.7884923902215255
  stderr: 0.00816652140398387
- name: gamma_q.all.ratio_25.q_33
  value: 0.7907133657793354
  stderr: 0.00964120988052842
- name: gamma_q.all.ratio_25.q_34
  value: 0.7900621790212787
  stderr: 0.007400181532868819
- name: gamma_q.all.ratio_25.q_35
  value: 0.789571182514967
  stderr: 0.008709493107634324
- name: gamma_q.all.ratio_25.q_36
  value: 0.7945436378515188
  stderr: 0.009689791570591067
- name: gamma_q.all.ratio_25.q_37
  value: 0.7866693698974923
  stderr: 0.008383832136943381
- name: gamma_q.all.ratio_25.q_38
  value: 0.7953048685680395
  stderr: 0.010756669253932472
- name: gamma_q.all.ratio_25.q_39
  value: 0.7814367831869335
  stderr: 0.0072656044231026815
- name: gamma_q.all.ratio_25.q_40
  value: 0.7960955681252847
  stderr: 0.009662390419669415
- name: gamma_q.all.ratio_25.q_41
  value: 0.7938971792068271
  stderr: 0.008312830466070852
- name: gamma_q.all.ratio_25.q_42
  value: 0.8007520823142564
  stderr: 0.013046941301983314
- name: gamma_q.all.ratio_25.q_43
  value: 0.79915754153219
  stderr: 0.01157241994223373
- name: gamma_q.all.ratio_25.q_44
  value: 0.8046837951670206
  stderr: 0.012534267112828295
- name: gamma_q.all.ratio_25.q_45
  value: 0.8068705876753823
  stderr: 0.011283159646565196
- name: gamma_q.all.ratio_25.q_46
  value: 0.7972493089415884
  stderr: 0.009301848075748157
- name: gamma_q.all.ratio_25.q_47
  value: 0.7719952421194382
  stderr: 0.0132414978475513
- name: gamma_q.all.ratio_25.q_48
  value: 0.7831715137061264
  stderr: 0.007936159148425267
- name: gamma_q.all.ratio_25.q_49
  value: 0.795711935203332
  stderr: 0.010022869692914613
- name: gamma_q.all.ratio_25.q_50
  value: 0.795562493839399
  stderr: 0.009142011341320479
- name: gamma_q.all.ratio_25.q_51
  value: 0.7662496097671929
  stderr: 0.014529320765227399
- name: gamma_q.all.ratio_25.q_52
  value: 0.78342517341607
  stderr: 0.009477814883526847
- name: gamma_q.all.ratio_25.q_53
  value: 0.7808786940560176
  stderr: 0.01061299349548777
- name: gamma_q.all.ratio_25.q_54
  value: 0.7990501666491067
  stderr: 0.013542821371218018
- name: gamma_q.all.ratio_25.q_55
  value: 0.7936836080497883
  stderr: 0.007863164029587463
- name: gamma_q.all.ratio_25.q_56
  value: 0.7790415450438641
  stderr: 0.00848389261672625
- name: gamma_q.all.ratio_25.q_57
  value: 0.804685877601476
  stderr: 0.010663749734449522
- name: gamma_q.all.ratio_25.q_58
  value: 0.7818743771379353
  stderr: 0.00847880448387109
- name: gamma_q.all.ratio_25.q_59
  value: 0.7818918766626027
  stderr: 0.011180865558367266
- name: gamma_q.all.ratio_25.q_60_plus
  value: 0.7922029844181576
  stderr: 0.002841216763771738
- name: gamma_q.wall_to_wall.ratio_25.q_0
  value: 0.04604188180565952
  stderr: 0.0006090163777517539
- name: gamma_q.wall_to_wall.ratio_25.q_1
  value: 0.1310317598602909
  stderr: 0.001999556495693441
- name: gamma_q.wall_to_wall.ratio_25.q_2
  value: 0.2559753553018923
  stderr: 0.003787566205333069
- name: gamma_q.wall_to_wall.ratio_25.q_3
  value: 0.393314443999212
  stderr: 0.005832207258220447
- name: gamma_q.wall_to_wall.ratio_25.q_4
  value: 0.5297580096773202
  stderr: 0.007980089908345585
- name: gamma_q.wall_to_wall.ratio_25.q_5
  value: 0.609873990919485
  stderr: 0.013132924124395094
- name: gamma_q.wall_to_wall.ratio_25.q_6
  value: 0.6657379392140214
  stderr: 0.0071302294508090855
- name: gamma_q.wall_to_wall.ratio_25.q_7
  value: 0.6935256878667557
  stderr: 0.011782219874858132
- name: gamma_q.wall_to_wall.ratio_25.q_8
  value: 0.7355193363075063
  stderr: 0.013773863380493032
- name: gamma_q.wall_to_wall.ratio_25.q_9
  value: 0.7320832624547913
  stderr: 0.010312114440442872
- name: gamma_q.wall_to_wall.ratio_25.q_10
  value: 0.7708461671123255
  stderr: 0.018132285476234997
- name: gamma_q.wall_to_wall.ratio_25.q_11
  value: 0.767173362155721
  stderr: 0.011358038754602747
- name: gamma_q.wall_to_wall.ratio_25.q_12
  value: 0.7459175383796367
  stderr: 0.011202343089377493
- name: gamma_q.wall_to_wall.ratio_25.q_13
  value: 0.7534468135310012
  stderr: 0.009510699628784161
- name: gamma_q.wall_to_wall.ratio_25.q_14
  value: 0.7637093905986345
  stderr: 0.009593978161380884
- name: gamma_q.wall_to_wall.ratio_25.q_15
  value: 0.7687174397001882
  stderr: 0.008492614999742177
- name: gamma_q.wall_to_wall.ratio_25.q_16
  value: 0.773389809098208
  stderr: 0.009392494874030802
- name: gamma_q.wall_to_wall.ratio_25.q_17
  value: 0.7764764589848004
  stderr: 0.008388220197910889
- name: gamma_q.wall_to_wall.ratio_25.q_18
  value: 0.7727117921980278
  stderr: 0.014353115437997372
- name: gamma_q.wall_to_wall.ratio_25.q_19
  value: 0.7849225372115461
  stderr: 0.013840196332657614
- name: gamma_q.wall_to_wall.ratio_25.q_20
  value: 0.8072482399670077
  stderr: 0.014371445054130448
- name: gamma_q.wall_to_wall.ratio_25.q_21
  value: 0.7744273546903121
  stderr: 0.011220407492248221
- name: gamma_q.wall_to_wall.ratio_25.q_22
  value: 0.7822985546532415
  stderr: 0.014329813234632408
- name: gamma_q.wall_to_wall.ratio_25.q_23
  value: 0.8000036562175701
  stderr: 0.009772561047128786
- name: gamma_q.wall_to_wall.ratio_25.q_24
  value: 0.7876285085509052
  stderr: 0.00999025178813075
- name: gamma_q.wall_to_wall.ratio_25.q_25
  value: 0.7873046917089368
  stderr: 0.016465263076662347
- name: gamma_q.wall_to_wall.ratio_25.q_26
  value: 0.7842281604124021
  stderr: 0.013083403223803232
- name: gamma_q.wall_to_wall.ratio_25.q_27
  value: 0.8038300034493578
  stderr: 0.009814424085376817
- name: gamma_q.wall_to_wall.ratio_25.q_28
  value: 0.7927537002092773
  stderr: 0.012817536476985417
- name: gamma_q.wall_to_wall.ratio_25.q_29
  value: 0.7767111105959802
  stderr: 0.018548539179270872
- name: gamma_q.wall_to_wall.ratio_25.q_30
  value: 0.7804483697834238
  stderr: 0.015508693157922792
- name: gamma_q.wall_to_wall.ratio_25.q_31
  value: 0.7893561098708883
  stderr: 0.012538679317248341
- name: gamma_q.wall_to_wall.ratio_25.q_32
  value: 0.7920509934008657
  stderr: 0.01074614875370623
- name: gamma_q.wall_to_wall.ratio_25.q_33
  value: 0.8046213987180746
  stderr: 0.011719745866229245
- name: gamma_q.wall_to_wall.ratio_25.q_34
  value: 0.7987899647248241
  stderr: 0.012536448973406673
- name: gamma_q.wall_to_wall.ratio_25.q_35
  value: 0.8071417632056553
  stderr: 0.01408821328038233
- name: gamma_q.wall_to_wall.ratio_25.q_36
  value: 0.8031422980560571
  stderr: 0.012054162061561692
- name: gamma_q.wall_to_wall.ratio_25.q_37
  value: 0.7926083693026488
  stderr: 0.017419532302525766
- name: gamma_q.wall_to_wall.ratio_25.q_38
  value: 0.8026142143980222
  stderr: 0.016895906117527462
- name: gamma_q.wall_to_wall.ratio_25.q_39
  value: 0.7772377740426478
  stderr: 0.015713260906103133
- name: gamma_q.wall_to_wall.ratio_25.q_40
  value: 0.7998190832296483
  stderr: 0.013389087173330443
- name: gamma_q.wall_to_wall.ratio_25.q_41
  value: 0.8152761550079499
  stderr: 0.011566233022058225
- name: gamma_q.wall_to_wall.ratio_25.q_42
  value: 0.806003141267849
  stderr: 0.015281621155686109
- name: gamma_q.wall_to_wall.ratio_25.q_43
  value: 0.7902360456973677
  stderr: 0.01761647115700482
- name: gamma_q.wall_to_wall.ratio_25.q_44
  value: 0.8125326469166282
  stderr: 0.014354499499144715
- name: gamma_q.wall_to_wall.ratio_25.q_45
  value: 0.796574047075481
  stderr: 0.012290625874486356
- name: gamma_q.wall_to_wall.ratio_25.q_46
  value: 0.7978696439089628
  stderr: 0.014343524556791665
- name: gamma_q.wall_to_wall.ratio_25.q_47
  value: 0.7931752757934694
  stderr: 0.01667868152459993
- name: gamma_q.wall_to_wall.ratio_25.q_48
  value: 0.7931960864119741
  stderr: 0.019289166290050765
- name: gamma_q.wall_to_wall.ratio_25.q_49
  value: 0.7940364151038732
  stderr: 0.012214132863060096
- name: gamma_q.wall_to_wall.ratio_25.q_50
  value: 0.7969255629479137
  stderr: 0.015695571449057023
- name: gamma_q.wall_to_wall.ratio_25.q_51
  value: 0.7672882587871823
  stderr: 0.021479429231741332
- name: gamma_q.wall_to_wall.ratio_25.q_52
  value: 0.7769796488367983
  stderr: 0.015132434465994821
- name: gamma_q.wall_to_wall.ratio_25.q_53
  value: 0.7725121864332127
  stderr: 0.017718314723625103
- name: gamma_q.wall_to_wall.ratio_25.q_54
  value: 0.7764046177701658
  stderr: 0.019509700403964603
- name: gamma_q.wall_to_wall.ratio_25.q_55
  value: 0.7962127595802808
  stderr: 0.011936670851416187
- name: gamma_q.wall_to_wall.ratio_25.q_56
  value: 0.761536495471434
  stderr: 0.01256501917226812
- name: gamma_q.wall_to_wall.ratio_25.q_57
  value: 0.8292752568572144
  stderr: 0.01200639501350101
- name: gamma_q.wall_to_wall.ratio_25.q_58
  value: 0.7654311646065658
  stderr: 0.017484925508303713
- name: gamma_q.wall_to_wall.ratio_25.q_59
  value: 0.7863377613239434
  stderr: 0.019092598938468017
- name: gamma_q.wall_to_wall.ratio_25.q_60_plus
  value: 0.7950501620736936
  stderr: 0.002230187295028362
- name: mean_l.ratio_5.q_0_3
  value: 3.0530449772145496
  stderr: 0.004289798166625306
- name: mode_l.ratio_5.q_0_3
  value: 0.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_0_3
  value: 1.0
  stderr: 0.0
- name: mean_l.ratio_5.q_3_10
  value: 7.426330274300718
  stderr: 0.007648656371978405
- name: mode_l.ratio_5.q_3_10
  value: 3.75
  stderr: 0.46875
- name: fwhm_l.ratio_5.q_3_10
  value: 10.0
  stderr: 0.0
- name: mean_l.ratio_5.q_10_20
  value: 11.118744064411677
  stderr: 0.0163461657187418
- name: mode_l.ratio_5.q_10_20
  value: 7.25
  stderr: 1.1608859763129193
- name: fwhm_l.ratio_5.q_10_20
  value: 15.5
  stderr: 0.0
- name: mean_l.ratio_5.q_20_40
  value: 14.035512752768632
  stderr: 0.014745897598993436
- name: mode_l.ratio_5.q_20_40
  value: 11.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_20_40
  value: 20.5
  stderr: 0.0
- name: mean_l.ratio_5.q_40_100000
  value: 15.766037771397958
  stderr: 0.01922711980774386
- name: mode_l.ratio_5.q_40_100000
  value: 15.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_40_100000
  value: 22.5
  stderr: 0.6404344228724749
