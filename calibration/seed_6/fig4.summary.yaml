target: fig4
quality: paper
seed: 10601122984104346820
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig4.yaml
overrides:
- seed=10601122984104346820
geometry:
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  n_total: 200.0
  q_avg:
  - 1.0
  - 2.0
  - 3.0
  - 5.0
  - 10.0
  - 20.0
  - 30.0
  - 50.0
  - 100.0
  - 200.0
  - 300.0
statistics:
- name: model3.gamma_inf.ratio_1
  value: 0.9258192993456205
  stderr: 0.0
  paper: 0.926
  headline: true
- name: model3_eq1.gamma_inf.ratio_1
  value: 0.9258605472197705
  stderr: 0.0
  paper: 0.926
  headline: true
- name: model3.gamma_inf.ratio_5
  value: 0.7980947787290491
  stderr: 0.0
  paper: 0.798
  headline: true
- name: model3_eq1.gamma_inf.ratio_5
  value: 0.7975903614457831
  stderr: 0.0
  paper: 0.798
  headline: true
- name: model3.gamma_inf.ratio_25
  value: 0.7548676718920458
  stderr: 0.0
  paper: 0.755
  headline: true
- name: model3_eq1.gamma_inf.ratio_25
  value: 0.7541952821737833
  stderr: 0.0
  paper: 0.755
  headline: true
- name: model2.n200.ratio_1.q_1
  value: 0.9791930960178148
  stderr: 0.0004902117357948352
- name: model2.n200.ratio_1.q_2
  value: 0.965962966954184
  stderr: 0.0007752809001935064
- name: model2.n200.ratio_1.q_3
  value: 0.9597726821726147
  stderr: 0.0009556332898980429
- name: model2.n200.ratio_1.q_5
  value: 0.9512270313560484
  stderr: 0.0008811435213629321
- name: model2.n200.ratio_1.q_10
  value: 0.9402144076938229
  stderr: 0.0009756612718271356
  headline: true
- name: model2.n200.ratio_1.q_20
  value: 0.9328997588322492
  stderr: 0.0011003882602452254
- name: model2.n200.ratio_1.q_30
  value: 0.9284091939497336
  stderr: 0.0011556626572302607
- name: model2.n200.ratio_1.q_50
  value: 0.9228395274035154
  stderr: 0.0010344372019535824
- name: model2.n200.ratio_1.q_100
  value: 0.9177585285567844
  stderr: 0.0012970624114390303
  headline: true
- name: model2.n200.ratio_1.q_200
  value: 0.9078009407422475
  stderr: 0.0009451866956986773
- name: model2.n200.ratio_1.q_300
  value: 0.8975796582565537
  stderr: 0.0016733668336563498
- name: model2.n2000.ratio_1.q_1
  value: 0.9778660932265977
  stderr: 0.00035881925277761304
- name: model2.n2000.ratio_1.q_2
  value: 0.9662824289847362
  stderr: 0.0009342033277390025
- name: model2.n2000.ratio_1.q_3
  value: 0.9599865758145744
  stderr: 0.0009173155698405193
- name: model2.n2000.ratio_1.q_5
  value: 0.9516912382502533
  stderr: 0.000895605729682721
- name: model2.n2000.ratio_1.q_10
  value: 0.9416075938484147
  stderr: 0.00086607523556938
  headline: true
- name: model2.n2000.ratio_1.q_20
  value: 0.9347334551023544
  stderr: 0.0011227042739596562
- name: model2.n2000.ratio_1.q_30
  value: 0.9312393210033468
  stderr: 0.0011200842857060102
- name: model2.n2000.ratio_1.q_50
  value: 0.9287632177545188
  stderr: 0.0013074801069680913
- name: model2.n2000.ratio_1.q_100
  value: 0.9269338507472088
  stderr: 0.0007833796721220817
  headline: true
- name: model2.n2000.ratio_1.q_200
  value: 0.9257515567283443
  stderr: 0.0008994722491025495
- name: model2.n2000.ratio_1.q_300
  value: 0.9213585817833574
  stderr: 0.0009468882541229731
- name: model3.gamma.ratio_1.q_1
  value: 0.9718906410000178
  stderr: 0.0
- name: closure.gamma.ratio_1.q_1
  value: 0.9786309971805885
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_1
  value: 0.007302455017797027
  stderr: 0.0004902117357948352
- name: model3.gamma.ratio_1.q_2
  value: 0.959230213520063
  stderr: 0.0
- name: closure.gamma.ratio_1.q_2
  value: 0.966824169325249
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_2
  value: 0.006732753434121053
  stderr: 0.0007752809001935064
- name: model3.gamma.ratio_1.q_3
  value: 0.9520280389188366
  stderr: 0.0
- name: closure.gamma.ratio_1.q_3
  value: 0.9593346861682246
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_3
  value: 0.007744643253778105
  stderr: 0.0009556332898980429
- name: model3.gamma.ratio_1.q_5
  value: 0.9441326555138971
  stderr: 0.0
- name: closure.gamma.ratio_1.q_5
  value: 0.9503717830586925
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_5
  value: 0.007094375842151224
  stderr: 0.0008811435213629321
- name: model3.gamma.ratio_1.q_10
  value: 0.9362654201652643
  stderr: 0.0
- name: closure.gamma.ratio_1.q_10
  value: 0.9405432960842635
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_10
  value: 0.003948987528558656
  stderr: 0.0009756612718271356
- name: model3.gamma.ratio_1.q_20
  value: 0.9314379701613075
  stderr: 0.0
- name: closure.gamma.ratio_1.q_20
  value: 0.9340087678950133
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_20
  value: 0.0014617886709417105
  stderr: 0.0011003882602452254
- name: model3.gamma.ratio_1.q_30
  value: 0.9296621017173998
  stderr: 0.0
- name: closure.gamma.ratio_1.q_30
  value: 0.9314992669086363
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_30
  value: -0.0012529077676661782
  stderr: 0.0011556626572302607
- name: model3.gamma.ratio_1.q_50
  value: 0.9281737684417461
  stderr: 0.0
- name: closure.gamma.ratio_1.q_50
  value: 0.9293499339780102
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_50
  value: -0.005334241038230769
  stderr: 0.0010344372019535824
- name: model3.gamma.ratio_1.q_100
  value: 0.927015517666031
  stderr: 0.0
- name: closure.gamma.ratio_1.q_100
  value: 0.9276472872195619
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_100
  value: -0.00925698910924655
  stderr: 0.0012970624114390303
- name: model3.gamma.ratio_1.q_200
  value: 0.9264222701797659
  stderr: 0.0
- name: closure.gamma.ratio_1.q_200
  value: 0.9267648135014389
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_200
  value: -0.018621329437518375
  stderr: 0.0009451866956986773
- name: model3.gamma.ratio_1.q_300
  value: 0.9262223720144511
  stderr: 0.0
- name: closure.gamma.ratio_1.q_300
  value: 0.9264658523420527
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_300
  value: -0.028642713757897398
  stderr: 0.0016733668336563498
- name: model3_monte_carlo.gamma.ratio_1.q_1
  value: 0.9718165475404256
  stderr: 0.00007970865470184496
- name: model3_monte_carlo.gamma.ratio_1.q_10
  value: 0.9375020739153795
  stderr: 0.0002978560657932712
- name: model3_monte_carlo.gamma.ratio_1.q_100
  value: 0.9249544190330296
  stderr: 0.0014370505878164744
- name: model2.n200.ratio_5.q_1
  value: 0.32519601432840245
  stderr: 0.00019603011198590843
- name: model2.n200.ratio_5.q_2
  value: 0.4077003643617663
  stderr: 0.0003053844708001034
- name: model2.n200.ratio_5.q_3
  value: 0.4640210786302776
  stderr: 0.0003605390918279053
- name: model2.n200.ratio_5.q_5
  value: 0.538644044676714
  stderr: 0.0003701125935839519
- name: model2.n200.ratio_5.q_10
  value: 0.6290019808193029
  stderr: 0.0007661295804513019
  headline: true
- name: model2.n200.ratio_5.q_20
  value: 0.6958793323415612
  stderr: 0.0006847946506262801
- name: model2.n200.ratio_5.q_30
  value: 0.717796140069701
  stderr: 0.0007213398252317098
- name: model2.n200.ratio_5.q_50
  value: 0.7344095827338827
  stderr: 0.0010806583615024202
- name: model2.n200.ratio_5.q_100
  value: 0.741573667371497
  stderr: 0.0010544840107611436
  headline: true
- name: model2.n200.ratio_5.q_200
  value: 0.7181740139526956
  stderr: 0.0006635094323132047
- name: model2.n200.ratio_5.q_300
  value: 0.6905086614702401
  stderr: 0.0008933858063290777
- name: model2.n2000.ratio_5.q_1
  value: 0.32578195919689973
  stderr: 0.00020833625405356168
- name: model2.n2000.ratio_5.q_2
  value: 0.4080188261115936
  stderr: 0.0002918156980960712
- name: model2.n2000.ratio_5.q_3
  value: 0.4664599356672084
  stderr: 0.00043779251991253197
- name: model2.n2000.ratio_5.q_5
  value: 0.5408444776035549
  stderr: 0.0004789575256752434
- name: model2.n2000.ratio_5.q_10
  value: 0.6341625885565676
  stderr: 0.0008247966868998001
  headline: true
- name: model2.n2000.ratio_5.q_20
  value: 0.7021131717115194
  stderr: 0.000878455013339682
- name: model2.n2000.ratio_5.q_30
  value: 0.730287141577489
  stderr: 0.0008255868031122054
- name: model2.n2000.ratio_5.q_50
  value: 0.754783204576287
  stderr: 0.0008636050134647284
- name: model2.n2000.ratio_5.q_100
  value: 0.7715167104987558
  stderr: 0.0009043955751787266
  headline: true
- name: model2.n2000.ratio_5.q_200
  value: 0.7800926208354866
  stderr: 0.0007006818305845907
- name: model2.n2000.ratio_5.q_300
  value: 0.7816259253938104
  stderr: 0.0007478360054720218
- name: model3.gamma.ratio_5.q_1
  value: 0.37153867836300714
  stderr: 0.0
- name: closure.gamma.ratio_5.q_1
  value: 0.3259264131335588
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_1
  value: -0.046342664034604686
  stderr: 0.00019603011198590843
- name: model3.gamma.ratio_5.q_2
  value: 0.46661103914749547
  stderr: 0.0
- name: closure.gamma.ratio_5.q_2
  value: 0.4080184271713859
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_2
  value: -0.058910674785729145
  stderr: 0.0003053844708001034
- name: model3.gamma.ratio_5.q_3
  value: 0.5270274926787654
  stderr: 0.0
- name: closure.gamma.ratio_5.q_3
  value: 0.46577084316610695
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_3
  value: -0.06300641404848778
  stderr: 0.0003605390918279053
- name: model3.gamma.ratio_5.q_5
  value: 0.5994410295804512
  stderr: 0.0
- name: closure.gamma.ratio_5.q_5
  value: 0.5416538777258291
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_5
  value: -0.060796984903737195
  stderr: 0.0003701125935839519
- name: model3.gamma.ratio_5.q_10
  value: 0.6789875054351935
  stderr: 0.0
- name: closure.gamma.ratio_5.q_10
  value: 0.6347518052590947
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_10
  value: -0.049985524615890564
  stderr: 0.0007661295804513019
- name: model3.gamma.ratio_5.q_20
  value: 0.731955506629717
  stderr: 0.0
- name: closure.gamma.ratio_5.q_20
  value: 0.7033282506966723
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_20
  value: -0.03607617428815579
  stderr: 0.0006847946506262801
- name: model3.gamma.ratio_5.q_30
  value: 0.7523144167286744
  stderr: 0.0
- name: closure.gamma.ratio_5.q_30
  value: 0.7312614462511796
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_30
  value: -0.034518276658973335
  stderr: 0.0007213398252317098
- name: model3.gamma.ratio_5.q_50
  value: 0.7697589916132442
  stderr: 0.0
- name: closure.gamma.ratio_5.q_50
  value: 0.7559440153319013
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_50
  value: -0.035349408879361555
  stderr: 0.0010806583615024202
- name: model3.gamma.ratio_5.q_100
  value: 0.7835831277368418
  stderr: 0.0
- name: closure.gamma.ratio_5.q_100
  value: 0.7760154040555995
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_100
  value: -0.04200946036534481
  stderr: 0.0010544840107611436
- name: model3.gamma.ratio_5.q_200
  value: 0.7907498477273898
  stderr: 0.0
- name: closure.gamma.ratio_5.q_200
  value: 0.7866045713585396
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_200
  value: -0.07257583377469412
  stderr: 0.0006635094323132047
- name: model3.gamma.ratio_5.q_300
  value: 0.7931780312786656
  stderr: 0.0
- name: closure.gamma.ratio_5.q_300
  value: 0.7902213453357181
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_300
  value: -0.10266936980842545
  stderr: 0.0008933858063290777
- name: model3_monte_carlo.gamma.ratio_5.q_1
  value: 0.3715756837045753
  stderr: 0.00013659041110381258
- name: model3_monte_carlo.gamma.ratio_5.q_10
  value: 0.6791216576034375
  stderr: 0.00047299104076100495
- name: model3_monte_carlo.gamma.ratio_5.q_100
  value: 0.7836185528068348
  stderr: 0.0009579448570331653
- name: model2.n200.ratio_25.q_1
  value: 0.17793364887953764
  stderr: 0.00011915770452228355
- name: model2.n200.ratio_25.q_2
  value: 0.2705684595975637
  stderr: 0.0002668553527696237
- name: model2.n200.ratio_25.q_3
  value: 0.3367216329370066
  stderr: 0.000426429582529613
- name: model2.n200.ratio_25.q_5
  value: 0.4259479039621403
  stderr: 0.00040405951006200626
- name: model2.n200.ratio_25.q_10
  value: 0.5378726125299047
  stderr: 0.0005708070352773229
  headline: true
- name: model2.n200.ratio_25.q_20
  value: 0.6199341757667304
  stderr: 0.0006515134556621043
- name: model2.n200.ratio_25.q_30
  value: 0.6535331349401761
  stderr: 0.0007435605236058411
- name: model2.n200.ratio_25.q_50
  value: 0.6762821768905034
  stderr: 0.0010697418664746688
- name: model2.n200.ratio_25.q_100
  value: 0.681733182281836
  stderr: 0.0009088877804672685
  headline: true
- name: model2.n200.ratio_25.q_200
  value: 0.6572639600230435
  stderr: 0.0009550040966156305
- name: model2.n200.ratio_25.q_300
  value: 0.6251001622551859
  stderr: 0.0007357890952804003
- name: model2.n2000.ratio_25.q_1
  value: 0.1777693601512435
  stderr: 0.00014977311938115523
- name: model2.n2000.ratio_25.q_2
  value: 0.2709728017951113
  stderr: 0.00031597562803058546
- name: model2.n2000.ratio_25.q_3
  value: 0.3375061170587083
  stderr: 0.00039917087625282953
- name: model2.n2000.ratio_25.q_5
  value: 0.428977740529453
  stderr: 0.00042075062767397286
- name: model2.n2000.ratio_25.q_10
  value: 0.5434442356939134
  stderr: 0.0005556201068657875
  headline: true
- name: model2.n2000.ratio_25.q_20
  value: 0.6301785215465154
  stderr: 0.0007862551384700113
- name: model2.n2000.ratio_25.q_30
  value: 0.6658151991010361
  stderr: 0.0008280516764126293
- name: model2.n2000.ratio_25.q_50
  value: 0.6973345157493852
  stderr: 0.0011229832544761376
- name: model2.n2000.ratio_25.q_100
  value: 0.7205089363086055
  stderr: 0.0008123260569486587
  headline: true
- name: model2.n2000.ratio_25.q_200
  value: 0.7317273410225404
  stderr: 0.0005766565889439513
- name: model2.n2000.ratio_25.q_300
  value: 0.7323314642322424
  stderr: 0.0005040264703551384
- name: model3.gamma.ratio_25.q_1
  value: 0.22944302861224067
  stderr: 0.0
- name: closure.gamma.ratio_25.q_1
  value: 0.17794855719219443
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_1
  value: -0.05150937973270303
  stderr: 0.00011915770452228355
- name: model3.gamma.ratio_25.q_2
  value: 0.33951364446907545
  stderr: 0.0
- name: closure.gamma.ratio_25.q_2
  value: 0.27123375227977775
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_2
  value: -0.06894518487151174
  stderr: 0.0002668553527696237
- name: model3.gamma.ratio_25.q_3
  value: 0.41145481623985175
  stderr: 0.0
- name: closure.gamma.ratio_25.q_3
  value: 0.33852428643579735
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_3
  value: -0.07473318330284517
  stderr: 0.000426429582529613
- name: model3.gamma.ratio_25.q_5
  value: 0.49980931004417034
  stderr: 0.0
- name: closure.gamma.ratio_25.q_5
  value: 0.4291114731906165
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_5
  value: -0.07386140608203007
  stderr: 0.00040405951006200626
- name: model3.gamma.ratio_25.q_10
  value: 0.5996479986247183
  stderr: 0.0
- name: closure.gamma.ratio_25.q_10
  value: 0.5437612196993097
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_10
  value: -0.06177538609481359
  stderr: 0.0005708070352773229
- name: model3.gamma.ratio_25.q_20
  value: 0.6678059518776752
  stderr: 0.0
- name: closure.gamma.ratio_25.q_20
  value: 0.6307992377364001
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_20
  value: -0.04787177611094484
  stderr: 0.0006515134556621043
- name: model3.gamma.ratio_25.q_30
  value: 0.6943706026679037
  stderr: 0.0
- name: closure.gamma.ratio_25.q_30
  value: 0.6669039609863154
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_30
  value: -0.04083746772772767
  stderr: 0.0007435605236058411
- name: model3.gamma.ratio_25.q_50
  value: 0.7172976560482027
  stderr: 0.0
- name: closure.gamma.ratio_25.q_50
  value: 0.699128301708986
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_50
  value: -0.04101547915769932
  stderr: 0.0010697418664746688
- name: model3.gamma.ratio_25.q_100
  value: 0.7355757176821446
  stderr: 0.0
- name: closure.gamma.ratio_25.q_100
  value: 0.7255577650488529
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_100
  value: -0.05384253540030859
  stderr: 0.0009088877804672685
- name: model3.gamma.ratio_25.q_200
  value: 0.7450897577309938
  stderr: 0.0
- name: closure.gamma.ratio_25.q_200
  value: 0.7395835764415627
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_200
  value: -0.08782579770795029
  stderr: 0.0009550040966156305
- name: model3.gamma.ratio_25.q_300
  value: 0.7483192059523197
  stderr: 0.0
- name: closure.gamma.ratio_25.q_300
  value: 0.7443872576321006
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_300
  value: -0.12321904369713377
  stderr: 0.0007357890952804003
- name: model3_monte_carlo.gamma.ratio_25.q_1
  value: 0.22939766576502177
  stderr: 0.00026681915335291685
- name: model3_monte_carlo.gamma.ratio_25.q_10
  value: 0.5994741927468177
  stderr: 0.0007015670877194737
- name: model3_monte_carlo.gamma.ratio_25.q_100
  value: 0.736304856630348
  stderr: 0.0012729283222493487
- name: model2_before_heating.n200.ratio_1.q_1
  value: 0.9789673950568277
  stderr: 0.0004891427146258536
- name: model2_event_average.n200.ratio_1.q_1
  value: 0.9790819025874022
  stderr: 0.0004899598943953453
- name: model2_peculiar.n200.ratio_1.q_1
  value: 0.9857765662065977
  stderr: 0.0005012133545524887
- name: recursion.gamma.n200.ratio_1.q_1
  value: 0.9788177466946322
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_1
  value: 0.9785965740493344
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_1
  value: 0.9787071790025518
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_2
  value: 0.9656138761210747
  stderr: 0.0007723129026123388
- name: model2_event_average.n200.ratio_1.q_2
  value: 0.9657886957045865
  stderr: 0.0007737153986677634
- name: model2_peculiar.n200.ratio_1.q_2
  value: 0.9724584461669178
  stderr: 0.0007863030190260076
- name: recursion.gamma.n200.ratio_1.q_2
  value: 0.9670941477199684
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_2
  value: 0.9667380064715859
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_2
  value: 0.9669160438980613
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_3
  value: 0.9593098128874555
  stderr: 0.0009551020125446179
- name: model2_event_average.n200.ratio_1.q_3
  value: 0.9595430744189397
  stderr: 0.0009552686759376623
- name: model2_peculiar.n200.ratio_1.q_3
  value: 0.9662188582393084
  stderr: 0.0009541304345909762
- name: recursion.gamma.n200.ratio_1.q_3
  value: 0.9596532971808555
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_3
  value: 0.9592004690351276
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_3
  value: 0.9594267462139678
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_5
  value: 0.9506269660248623
  stderr: 0.0008779949744825071
- name: model2_event_average.n200.ratio_1.q_5
  value: 0.9509304278613357
  stderr: 0.0008806421988217179
- name: model2_peculiar.n200.ratio_1.q_5
  value: 0.9577690596289545
  stderr: 0.0008637142617129413
- name: recursion.gamma.n200.ratio_1.q_5
  value: 0.9507512678207456
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_5
  value: 0.9501577866365081
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_5
  value: 0.9504540757846395
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_10
  value: 0.9393474699669135
  stderr: 0.0009631669328764927
- name: model2_event_average.n200.ratio_1.q_10
  value: 0.9397857365682465
  stderr: 0.0009715270466646386
- name: model2_peculiar.n200.ratio_1.q_10
  value: 0.9472609080204626
  stderr: 0.0009733930929170802
- name: recursion.gamma.n200.ratio_1.q_10
  value: 0.941022044198293
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_10
  value: 0.9401859476272908
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_10
  value: 0.9406023373461224
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_20
  value: 0.9316249498001734
  stderr: 0.0011033706132786343
- name: model2_event_average.n200.ratio_1.q_20
  value: 0.9322673324005918
  stderr: 0.00109612028069355
- name: model2_peculiar.n200.ratio_1.q_20
  value: 0.9409041512507649
  stderr: 0.0010668262777648642
- name: recursion.gamma.n200.ratio_1.q_20
  value: 0.9346549003964627
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_20
  value: 0.9334461056194858
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_20
  value: 0.9340450589652632
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_30
  value: 0.926879824939636
  stderr: 0.001162405447895164
- name: model2_event_average.n200.ratio_1.q_30
  value: 0.9276409579016259
  stderr: 0.0011755159534846266
- name: model2_peculiar.n200.ratio_1.q_30
  value: 0.9375026371379929
  stderr: 0.0012158087482149926
- name: recursion.gamma.n200.ratio_1.q_30
  value: 0.9323097506634355
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_30
  value: 0.9307625566282799
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_30
  value: 0.931525254450123
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_50
  value: 0.9205574954587523
  stderr: 0.001012980044625822
- name: model2_event_average.n200.ratio_1.q_50
  value: 0.9216636899213692
  stderr: 0.0009857441533160187
- name: model2_peculiar.n200.ratio_1.q_50
  value: 0.93419386693093
  stderr: 0.001058547974719012
- name: recursion.gamma.n200.ratio_1.q_50
  value: 0.9304927636000253
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_50
  value: 0.928293375627856
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_50
  value: 0.9293663740794845
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_100
  value: 0.9134236735440715
  stderr: 0.001241748119487074
- name: model2_event_average.n200.ratio_1.q_100
  value: 0.9155325036110441
  stderr: 0.001286764535113609
- name: model2_peculiar.n200.ratio_1.q_100
  value: 0.93411836342079
  stderr: 0.0010960966704269862
- name: recursion.gamma.n200.ratio_1.q_100
  value: 0.9296479222020032
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_100
  value: 0.9258519787275106
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_100
  value: 0.927655596758376
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_200
  value: 0.8985806251327014
  stderr: 0.0009532873140810095
- name: model2_event_average.n200.ratio_1.q_200
  value: 0.9028382328518184
  stderr: 0.0009878438301317168
- name: model2_peculiar.n200.ratio_1.q_200
  value: 0.9342768155722307
  stderr: 0.0007219064432508247
- name: recursion.gamma.n200.ratio_1.q_200
  value: 0.9305889053203621
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_200
  value: 0.923643166423929
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_200
  value: 0.926768500847504
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_300
  value: 0.8833787364123015
  stderr: 0.0017513074476957012
- name: model2_event_average.n200.ratio_1.q_300
  value: 0.8899705920149749
  stderr: 0.0015847298860923527
- name: model2_peculiar.n200.ratio_1.q_300
  value: 0.9328371014971985
  stderr: 0.0007979205946320375
- name: recursion.gamma.n200.ratio_1.q_300
  value: 0.9322390815674506
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_300
  value: 0.9221952398634357
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_300
  value: 0.9264677420710676
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_1
  value: 0.9778444335646529
  stderr: 0.00035885983047152206
- name: model2_event_average.n2000.ratio_1.q_1
  value: 0.9778553785148281
  stderr: 0.0003588339941535753
- name: model2_peculiar.n2000.ratio_1.q_1
  value: 0.9785075237731157
  stderr: 0.0003589553243594431
- name: recursion.gamma.n2000.ratio_1.q_1
  value: 0.978649649300568
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_1
  value: 0.978627557211255
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_1
  value: 0.9786386034420703
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_2
  value: 0.9662466971081205
  stderr: 0.0009343984615354027
- name: model2_event_average.n2000.ratio_1.q_2
  value: 0.9662646505694994
  stderr: 0.0009344221052828949
- name: model2_peculiar.n2000.ratio_1.q_2
  value: 0.9669359282325158
  stderr: 0.0009322290865915426
- name: recursion.gamma.n2000.ratio_1.q_2
  value: 0.9668511141212001
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_2
  value: 0.9668155599959347
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_2
  value: 0.9668333367274016
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_3
  value: 0.9599415169613275
  stderr: 0.0009170664590000336
- name: model2_event_average.n2000.ratio_1.q_3
  value: 0.9599638604449386
  stderr: 0.0009171439202291391
- name: model2_peculiar.n2000.ratio_1.q_3
  value: 0.960667375825593
  stderr: 0.0009191323305969185
- name: recursion.gamma.n2000.ratio_1.q_3
  value: 0.9593664670335692
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_3
  value: 0.9593212736707605
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_3
  value: 0.9593438689864074
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_5
  value: 0.951630368284991
  stderr: 0.000895575052991385
- name: model2_event_average.n2000.ratio_1.q_5
  value: 0.951661110173905
  stderr: 0.0008955909619632201
- name: model2_peculiar.n2000.ratio_1.q_5
  value: 0.9523441197670739
  stderr: 0.0009041968316609075
- name: recursion.gamma.n2000.ratio_1.q_5
  value: 0.950409602059731
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_5
  value: 0.9503503857463484
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_5
  value: 0.9503799893995372
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_10
  value: 0.9415230038353319
  stderr: 0.000865127284803664
- name: model2_event_average.n2000.ratio_1.q_10
  value: 0.9415651503777916
  stderr: 0.0008655493814257499
- name: model2_peculiar.n2000.ratio_1.q_10
  value: 0.9423564603990112
  stderr: 0.0008648543680843165
- name: recursion.gamma.n2000.ratio_1.q_10
  value: 0.940590913793087
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_10
  value: 0.9405074897744444
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_10
  value: 0.9405491852364352
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_20
  value: 0.9346192757428433
  stderr: 0.0011203252051676421
- name: model2_event_average.n2000.ratio_1.q_20
  value: 0.9346746457872148
  stderr: 0.0011217340202908678
- name: model2_peculiar.n2000.ratio_1.q_20
  value: 0.9354446966048943
  stderr: 0.0011219566752508645
- name: recursion.gamma.n2000.ratio_1.q_20
  value: 0.9340727791502484
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_20
  value: 0.9339521186460856
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_20
  value: 0.9340123945549702
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_30
  value: 0.9310765710826402
  stderr: 0.0011163786675684568
- name: model2_event_average.n2000.ratio_1.q_30
  value: 0.9311599167240793
  stderr: 0.0011177908973998363
- name: model2_peculiar.n2000.ratio_1.q_30
  value: 0.9321444285296614
  stderr: 0.0011214302012377898
- name: recursion.gamma.n2000.ratio_1.q_30
  value: 0.9315792301163087
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_30
  value: 0.931424730137151
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_30
  value: 0.9315018712730379
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_50
  value: 0.9285420925533531
  stderr: 0.001305615125471729
- name: model2_event_average.n2000.ratio_1.q_50
  value: 0.9286597515509314
  stderr: 0.0013048362550593345
- name: model2_peculiar.n2000.ratio_1.q_50
  value: 0.9299391384484239
  stderr: 0.0012855435638343142
- name: recursion.gamma.n2000.ratio_1.q_50
  value: 0.9294617467854073
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_50
  value: 0.9292419765343779
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_50
  value: 0.9293515947762675
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_100
  value: 0.9265592812056485
  stderr: 0.0007764854233117498
- name: model2_event_average.n2000.ratio_1.q_100
  value: 0.9267524443170077
  stderr: 0.0007778955896237539
- name: model2_peculiar.n2000.ratio_1.q_100
  value: 0.9286399672316028
  stderr: 0.0007765150894017532
- name: recursion.gamma.n2000.ratio_1.q_100
  value: 0.9278390373488724
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_100
  value: 0.9274591651664654
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_100
  value: 0.9276481550925569
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_200
  value: 0.9249273826304245
  stderr: 0.0008936001850713157
- name: model2_event_average.n2000.ratio_1.q_200
  value: 0.9253558732102127
  stderr: 0.00089303969273089
- name: model2_peculiar.n2000.ratio_1.q_200
  value: 0.9292513469527062
  stderr: 0.0007310923601177036
- name: recursion.gamma.n2000.ratio_1.q_200
  value: 0.927117747271949
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_200
  value: 0.9264197991705716
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_200
  value: 0.9267652524462946
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_300
  value: 0.9202707099041042
  stderr: 0.0009180557822994126
- name: model2_event_average.n2000.ratio_1.q_300
  value: 0.9207787673047522
  stderr: 0.0009290652070982914
- name: model2_peculiar.n2000.ratio_1.q_300
  value: 0.9255951215434999
  stderr: 0.0008587756650465005
- name: recursion.gamma.n2000.ratio_1.q_300
  value: 0.9269816012142328
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_300
  value: 0.9259661124554434
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_300
  value: 0.9264661413111513
  stderr: 0.0
- name: deviation.total.n200.ratio_1.q_1
  value: 0.0005620988372262437
  stderr: 0.0004902117357948352
- name: deviation.phase.n200.ratio_1.q_1
  value: 0.00011119343041254837
  stderr: 2.0216058682283486e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_1
  value: -0.006694663619195462
  stderr: 0.00003754463433629106
- name: deviation.left_over.n200.ratio_1.q_1
  value: 0.0071455690260091576
  stderr: 0.0005012133545524887
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_1
  value: -0.006640239021865724
  stderr: 1.945620461857943e-6
- name: deviation.total.n200.ratio_1.q_2
  value: -0.0008612023710649064
  stderr: 0.0007752809001935064
- name: deviation.phase.n200.ratio_1.q_2
  value: 0.00017427124959756846
  stderr: 3.880750847864037e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_2
  value: -0.006669750462331314
  stderr: 0.000037420447174412493
- name: deviation.left_over.n200.ratio_1.q_2
  value: 0.005634276841668839
  stderr: 0.0007863030190260076
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_2
  value: -0.006587203489432203
  stderr: 3.1013336443214693e-6
- name: deviation.total.n200.ratio_1.q_3
  value: 0.00043799600439009545
  stderr: 0.0009556332898980429
- name: deviation.phase.n200.ratio_1.q_3
  value: 0.00022960775367497632
  stderr: 4.658070297336995e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_3
  value: -0.006675783820368708
  stderr: 0.00006815815406954467
- name: deviation.left_over.n200.ratio_1.q_3
  value: 0.006884172071083827
  stderr: 0.0009541304345909762
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_3
  value: -0.006562113905461353
  stderr: 3.8458456152932e-6
- name: deviation.total.n200.ratio_1.q_5
  value: 0.0008552482973558373
  stderr: 0.0008811435213629321
- name: deviation.phase.n200.ratio_1.q_5
  value: 0.0002966034947126106
  stderr: 8.014080627497754e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_5
  value: -0.006838631767618786
  stderr: 0.00005496022724644008
- name: deviation.left_over.n200.ratio_1.q_5
  value: 0.0073972765702620125
  stderr: 0.0008637142617129413
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_5
  value: -0.006527335670406531
  stderr: 3.5667372542545274e-6
- name: deviation.total.n200.ratio_1.q_10
  value: -0.0003288883904405404
  stderr: 0.0009756612718271356
- name: deviation.phase.n200.ratio_1.q_10
  value: 0.0004286711255764297
  stderr: 0.000010125336952860437
- name: deviation.centre_of_mass.n200.ratio_1.q_10
  value: -0.007475171452216101
  stderr: 0.00009082221581243706
- name: deviation.left_over.n200.ratio_1.q_10
  value: 0.0067176119361991304
  stderr: 0.0009733930929170802
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_10
  value: -0.0064820232704867475
  stderr: 3.965289366593084e-6
- name: deviation.total.n200.ratio_1.q_20
  value: -0.0011090090627641214
  stderr: 0.0011003882602452254
- name: deviation.phase.n200.ratio_1.q_20
  value: 0.0006324264316573958
  stderr: 0.000024644061048098647
- name: deviation.centre_of_mass.n200.ratio_1.q_20
  value: -0.00863681885017309
  stderr: 0.00012417721294348625
- name: deviation.left_over.n200.ratio_1.q_20
  value: 0.006895383355751572
  stderr: 0.0010668262777648642
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_20
  value: -0.006451257391223986
  stderr: 4.496997656531386e-6
- name: deviation.total.n200.ratio_1.q_30
  value: -0.0030900729589026232
  stderr: 0.0011556626572302607
- name: deviation.phase.n200.ratio_1.q_30
  value: 0.0007682360481077177
  stderr: 0.00005042421685664344
- name: deviation.centre_of_mass.n200.ratio_1.q_30
  value: -0.009861679236366938
  stderr: 0.00018546522777669402
- name: deviation.left_over.n200.ratio_1.q_30
  value: 0.006003370229356597
  stderr: 0.0012158087482149926
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_30
  value: -0.006432246894082394
  stderr: 4.838027944978526e-6
- name: deviation.total.n200.ratio_1.q_50
  value: -0.006510406574494865
  stderr: 0.0010344372019535824
- name: deviation.phase.n200.ratio_1.q_50
  value: 0.0011758374821462247
  stderr: 0.00008811589884685057
- name: deviation.centre_of_mass.n200.ratio_1.q_50
  value: -0.012530177009560828
  stderr: 0.00031037756809066275
- name: deviation.left_over.n200.ratio_1.q_50
  value: 0.004843932952919738
  stderr: 0.001058547974719012
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_50
  value: -0.006407596220934675
  stderr: 4.07356527472249e-6
- name: deviation.total.n200.ratio_1.q_100
  value: -0.009888758662777497
  stderr: 0.0012970624114390303
  headline: true
- name: deviation.phase.n200.ratio_1.q_100
  value: 0.0022260249457403125
  stderr: 0.00015357424256156447
  headline: true
- name: deviation.centre_of_mass.n200.ratio_1.q_100
  value: -0.01858585980974592
  stderr: 0.00040025771820552706
  headline: true
- name: deviation.left_over.n200.ratio_1.q_100
  value: 0.00647107620122811
  stderr: 0.0010960966704269862
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_100
  value: -0.006382206360164511
  stderr: 5.339718335578195e-6
  headline: true
- name: deviation.total.n200.ratio_1.q_200
  value: -0.018963872759191425
  stderr: 0.0009451866956986773
- name: deviation.phase.n200.ratio_1.q_200
  value: 0.0049627078904290745
  stderr: 0.0003044998810082873
- name: deviation.centre_of_mass.n200.ratio_1.q_200
  value: -0.031438582720412334
  stderr: 0.0009495245813655595
- name: deviation.left_over.n200.ratio_1.q_200
  value: 0.0075120020707918345
  stderr: 0.0007219064432508247
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_200
  value: -0.006329301973605594
  stderr: 4.134556565396448e-6
- name: deviation.total.n200.ratio_1.q_300
  value: -0.028886194085498973
  stderr: 0.0016733668336563498
- name: deviation.phase.n200.ratio_1.q_300
  value: 0.007609066241578866
  stderr: 0.0004247307226683931
- name: deviation.centre_of_mass.n200.ratio_1.q_300
  value: -0.04286650948222359
  stderr: 0.0014618687074502911
- name: deviation.left_over.n200.ratio_1.q_300
  value: 0.006371249155145753
  stderr: 0.0007979205946320375
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_300
  value: -0.006275212387849227
  stderr: 6.690152745598876e-6
- name: model2_before_heating.n200.ratio_5.q_1
  value: 0.32664431412753386
  stderr: 0.00019782505711088446
- name: model2_event_average.n200.ratio_5.q_1
  value: 0.32591888277113984
  stderr: 0.00019685856657657142
- name: model2_peculiar.n200.ratio_5.q_1
  value: 0.3291505706055414
  stderr: 0.0002021169675789909
- name: recursion.gamma.n200.ratio_5.q_1
  value: 0.3247072364304417
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_1
  value: 0.326151394635353
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_1
  value: 0.3254287871469776
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_2
  value: 0.41034117900862693
  stderr: 0.00030734435076204
- name: model2_event_average.n200.ratio_5.q_2
  value: 0.40901814371127904
  stderr: 0.00030632288957737984
- name: model2_peculiar.n200.ratio_5.q_2
  value: 0.4126773014204582
  stderr: 0.0003181453827724285
- name: recursion.gamma.n200.ratio_5.q_2
  value: 0.4060240427431938
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_2
  value: 0.4086561590262277
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_2
  value: 0.4073390762653875
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_3
  value: 0.4676569439589748
  stderr: 0.00036411125816082347
- name: model2_event_average.n200.ratio_5.q_3
  value: 0.4658373981682311
  stderr: 0.00036221373054418505
- name: model2_peculiar.n200.ratio_5.q_3
  value: 0.4698460590131311
  stderr: 0.0003675646843115318
- name: recursion.gamma.n200.ratio_5.q_3
  value: 0.4632146067020466
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_3
  value: 0.46685043354693667
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_3
  value: 0.4650312944071957
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_5
  value: 0.5439228062178848
  stderr: 0.0003745060867028875
- name: model2_event_average.n200.ratio_5.q_5
  value: 0.5412802239475032
  stderr: 0.00037212868093946356
- name: model2_peculiar.n200.ratio_5.q_5
  value: 0.5458768850936515
  stderr: 0.00037714313996716956
- name: recursion.gamma.n200.ratio_5.q_5
  value: 0.5382772370783824
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_5
  value: 0.5435647451961533
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_5
  value: 0.5409203454685335
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_10
  value: 0.6373553481843398
  stderr: 0.0007822355837570754
- name: model2_event_average.n200.ratio_5.q_10
  value: 0.633184418890257
  stderr: 0.0007745375414325066
- name: model2_peculiar.n200.ratio_5.q_10
  value: 0.638991584323515
  stderr: 0.0007965624675854815
- name: recursion.gamma.n200.ratio_5.q_10
  value: 0.6299497109358819
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_10
  value: 0.6383551888850147
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_10
  value: 0.6341580195139759
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_20
  value: 0.7089949420043526
  stderr: 0.0007008431144828387
- name: model2_event_average.n200.ratio_5.q_20
  value: 0.7024694965126448
  stderr: 0.0007009339407782909
- name: model2_peculiar.n200.ratio_5.q_20
  value: 0.7099986343616965
  stderr: 0.0007275445856893071
- name: recursion.gamma.n200.ratio_5.q_20
  value: 0.6962852121095985
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_20
  value: 0.7095105161297431
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_20
  value: 0.7029310764489811
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_30
  value: 0.7350807937766194
  stderr: 0.0007586992700116963
- name: model2_event_average.n200.ratio_5.q_30
  value: 0.7265406785895657
  stderr: 0.0007413551079402321
- name: model2_peculiar.n200.ratio_5.q_30
  value: 0.7355694797874817
  stderr: 0.0007906913444324645
- name: recursion.gamma.n200.ratio_5.q_30
  value: 0.7221377364399345
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_30
  value: 0.7396411555331424
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_30
  value: 0.7309673626712903
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_50
  value: 0.7595042804989758
  stderr: 0.0011435646707474746
- name: model2_event_average.n200.ratio_5.q_50
  value: 0.7472017040383551
  stderr: 0.001132744584954611
- name: model2_peculiar.n200.ratio_5.q_50
  value: 0.7593542975764688
  stderr: 0.0009845139985582383
- name: recursion.gamma.n200.ratio_5.q_50
  value: 0.7427307699767962
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_50
  value: 0.7683439394984797
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_50
  value: 0.7557524804006548
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_100
  value: 0.7848660110683819
  stderr: 0.0011300618278634403
- name: model2_event_average.n200.ratio_5.q_100
  value: 0.7639761061033784
  stderr: 0.0010350182467834801
- name: model2_peculiar.n200.ratio_5.q_100
  value: 0.7827687046581039
  stderr: 0.0010921531903349973
- name: recursion.gamma.n200.ratio_5.q_100
  value: 0.7524789494524966
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_100
  value: 0.79769512105306
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_100
  value: 0.7759163058625306
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_200
  value: 0.7945022866858203
  stderr: 0.0008404607641029081
- name: model2_event_average.n200.ratio_5.q_200
  value: 0.7596356541506583
  stderr: 0.0007333127858461077
- name: model2_peculiar.n200.ratio_5.q_200
  value: 0.7923864545142956
  stderr: 0.0005081780026614504
- name: recursion.gamma.n200.ratio_5.q_200
  value: 0.7416284846792459
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_200
  value: 0.8251242815536389
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_200
  value: 0.7865600560682059
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_300
  value: 0.795335606530819
  stderr: 0.0013162961633475464
- name: model2_event_average.n200.ratio_5.q_300
  value: 0.7497639446820323
  stderr: 0.001011796347525726
- name: model2_peculiar.n200.ratio_5.q_300
  value: 0.7947936050211102
  stderr: 0.0007267023304873344
- name: recursion.gamma.n200.ratio_5.q_300
  value: 0.7229293392536636
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_300
  value: 0.8435749916217805
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_300
  value: 0.7901984366257889
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_1
  value: 0.3259264841932215
  stderr: 0.00020844875402691685
- name: model2_event_average.n2000.ratio_5.q_1
  value: 0.3258542375885871
  stderr: 0.00020840562613614447
- name: model2_peculiar.n2000.ratio_5.q_1
  value: 0.32617956180441143
  stderr: 0.0002074497879319473
- name: recursion.gamma.n2000.ratio_5.q_1
  value: 0.325804540223736
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_1
  value: 0.32594889241527697
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_1
  value: 0.32587671104075766
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_2
  value: 0.40828190789660235
  stderr: 0.0002920494458059588
- name: model2_event_average.n2000.ratio_5.q_2
  value: 0.40815029209382425
  stderr: 0.00029193969647204167
- name: model2_peculiar.n2000.ratio_5.q_2
  value: 0.40850937100401186
  stderr: 0.0002934813293719538
- name: recursion.gamma.n2000.ratio_5.q_2
  value: 0.4078191183307872
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_2
  value: 0.40808212207716293
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_2
  value: 0.40795060997970617
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_3
  value: 0.4668239147511894
  stderr: 0.0004381079796652127
- name: model2_event_average.n2000.ratio_5.q_3
  value: 0.4666419592163273
  stderr: 0.0004379914708938924
- name: model2_peculiar.n2000.ratio_5.q_3
  value: 0.46705575074588185
  stderr: 0.00044110562212625336
- name: recursion.gamma.n2000.ratio_5.q_3
  value: 0.46551545002006817
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_3
  value: 0.4658786544162717
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_3
  value: 0.4656970400049162
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_5
  value: 0.5413722966349994
  stderr: 0.00047947317990484136
- name: model2_event_average.n2000.ratio_5.q_5
  value: 0.5411082708999289
  stderr: 0.00047916671034643315
- name: model2_peculiar.n2000.ratio_5.q_5
  value: 0.5415768437632904
  stderr: 0.00048546143310551024
- name: recursion.gamma.n2000.ratio_5.q_5
  value: 0.5413166814596739
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_5
  value: 0.5418447245826137
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_5
  value: 0.54158069664788
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_10
  value: 0.6350026422780047
  stderr: 0.0008267771047918263
- name: model2_event_average.n2000.ratio_5.q_10
  value: 0.6345837483050876
  stderr: 0.00082566031897751
- name: model2_peculiar.n2000.ratio_5.q_10
  value: 0.6351857301976322
  stderr: 0.0008293221867102873
- name: recursion.gamma.n2000.ratio_5.q_10
  value: 0.6342728731118248
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_10
  value: 0.6351121300360318
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_10
  value: 0.6346925573764945
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_20
  value: 0.7034344508692738
  stderr: 0.0008806173367341304
- name: model2_event_average.n2000.ratio_5.q_20
  value: 0.7027703986897619
  stderr: 0.0008792600269558975
- name: model2_peculiar.n2000.ratio_5.q_20
  value: 0.7035324558810471
  stderr: 0.0008774447069829793
- name: recursion.gamma.n2000.ratio_5.q_20
  value: 0.7026278311173897
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_20
  value: 0.7039486076934465
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_20
  value: 0.703288551502491
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_30
  value: 0.7320392664243575
  stderr: 0.0008291046856278028
- name: model2_event_average.n2000.ratio_5.q_30
  value: 0.7311660218227778
  stderr: 0.0008283341509773756
- name: model2_peculiar.n2000.ratio_5.q_30
  value: 0.732135602754551
  stderr: 0.00083574123534534
- name: recursion.gamma.n2000.ratio_5.q_30
  value: 0.730356883621617
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_30
  value: 0.7321054978162103
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_30
  value: 0.7312319697842622
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_50
  value: 0.7573407973526755
  stderr: 0.000869512929330792
- name: model2_event_average.n2000.ratio_5.q_50
  value: 0.756061320798528
  stderr: 0.0008650499779872382
- name: model2_peculiar.n2000.ratio_5.q_50
  value: 0.7572095279036429
  stderr: 0.0009049946434634204
- name: recursion.gamma.n2000.ratio_5.q_50
  value: 0.7546421881381138
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_50
  value: 0.7572028358261699
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_50
  value: 0.7559246643036109
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_100
  value: 0.7760317896511323
  stderr: 0.0009131464554050449
- name: model2_event_average.n2000.ratio_5.q_100
  value: 0.7737953924456096
  stderr: 0.0009104871578687001
- name: model2_peculiar.n2000.ratio_5.q_100
  value: 0.7755450762287825
  stderr: 0.0009224245470148083
- name: recursion.gamma.n2000.ratio_5.q_100
  value: 0.7737315075155361
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_100
  value: 0.778261954417901
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_100
  value: 0.7760050534147672
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_200
  value: 0.7884440798203352
  stderr: 0.000713055774814247
- name: model2_event_average.n2000.ratio_5.q_200
  value: 0.7843339636753774
  stderr: 0.0007041703648046669
- name: model2_peculiar.n2000.ratio_5.q_200
  value: 0.7881226375912987
  stderr: 0.0006246965476396133
- name: recursion.gamma.n2000.ratio_5.q_200
  value: 0.7823540784035604
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_200
  value: 0.7907798221883017
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_200
  value: 0.7865992721007785
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_300
  value: 0.7938139351967579
  stderr: 0.0007596202803196476
- name: model2_event_average.n2000.ratio_5.q_300
  value: 0.7877750755627915
  stderr: 0.0007499540146132782
- name: model2_peculiar.n2000.ratio_5.q_300
  value: 0.7917642665374123
  stderr: 0.0006587048989568822
- name: recursion.gamma.n2000.ratio_5.q_300
  value: 0.7839912701775383
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_300
  value: 0.7963007317733984
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_300
  value: 0.7902178421969704
  stderr: 0.0
- name: deviation.total.n200.ratio_5.q_1
  value: -0.0007303988051563515
  stderr: 0.00019603011198590843
- name: deviation.phase.n200.ratio_5.q_1
  value: -0.0007228684427373899
  stderr: 1.1673276849549122e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_1
  value: -0.0032316878344015865
  stderr: 0.00001629553557516608
- name: deviation.left_over.n200.ratio_5.q_1
  value: 0.003224157471982625
  stderr: 0.0002021169675789909
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_1
  value: -0.0034460930888432495
  stderr: 1.143829008391586e-6
- name: deviation.total.n200.ratio_5.q_2
  value: -0.00031806280961960143
  stderr: 0.0003053844708001034
- name: deviation.phase.n200.ratio_5.q_2
  value: -0.0013177793495127155
  stderr: 2.217753022133203e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_2
  value: -0.003659157709179184
  stderr: 0.000024468579210590237
- name: deviation.left_over.n200.ratio_5.q_2
  value: 0.004658874249072298
  stderr: 0.0003181453827724285
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_2
  value: -0.003919198071261232
  stderr: 1.7080889918131599e-6
- name: deviation.total.n200.ratio_5.q_3
  value: -0.0017497645358293679
  stderr: 0.0003605390918279053
- name: deviation.phase.n200.ratio_5.q_3
  value: -0.0018163195379535257
  stderr: 2.972327852792079e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_3
  value: -0.0040086608448999805
  stderr: 0.00002905241916040182
- name: deviation.left_over.n200.ratio_5.q_3
  value: 0.004075215847024138
  stderr: 0.0003675646843115318
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_3
  value: -0.004231478049019133
  stderr: 1.9617306536089243e-6
- name: deviation.total.n200.ratio_5.q_5
  value: -0.0030098330491150627
  stderr: 0.0003701125935839519
- name: deviation.phase.n200.ratio_5.q_5
  value: -0.002636179270789185
  stderr: 5.013299938435174e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_5
  value: -0.0045966611461483176
  stderr: 0.000039645078898122794
- name: deviation.left_over.n200.ratio_5.q_5
  value: 0.00422300736782244
  stderr: 0.00037714313996716956
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_5
  value: -0.004632052672655429
  stderr: 1.9363170648119692e-6
- name: deviation.total.n200.ratio_5.q_10
  value: -0.005749824439791773
  stderr: 0.0007661295804513019
- name: deviation.phase.n200.ratio_5.q_10
  value: -0.0041824380709540865
  stderr: 0.000015745177591088397
- name: deviation.centre_of_mass.n200.ratio_5.q_10
  value: -0.005807165433257988
  stderr: 0.00006674064235004756
- name: deviation.left_over.n200.ratio_5.q_10
  value: 0.0042397790644203015
  stderr: 0.0007965624675854815
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_10
  value: -0.0050983653532181705
  stderr: 3.8296721299028515e-6
- name: deviation.total.n200.ratio_5.q_20
  value: -0.007448918355111078
  stderr: 0.0006847946506262801
- name: deviation.phase.n200.ratio_5.q_20
  value: -0.006590164171083601
  stderr: 0.000026797402917028688
- name: deviation.centre_of_mass.n200.ratio_5.q_20
  value: -0.007529137849051737
  stderr: 0.00010735771933730296
- name: deviation.left_over.n200.ratio_5.q_20
  value: 0.00667038366502426
  stderr: 0.0007275445856893071
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_20
  value: -0.005434183508522872
  stderr: 3.328984540032335e-6
- name: deviation.total.n200.ratio_5.q_30
  value: -0.013465306181478565
  stderr: 0.0007213398252317098
- name: deviation.phase.n200.ratio_5.q_30
  value: -0.008744538519864675
  stderr: 0.000035521929864596354
- name: deviation.centre_of_mass.n200.ratio_5.q_30
  value: -0.009028801197915937
  stderr: 0.00018484893469330576
- name: deviation.left_over.n200.ratio_5.q_30
  value: 0.004308033536302047
  stderr: 0.0007906913444324645
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_30
  value: -0.005547690430315111
  stderr: 3.4707164185324124e-6
- name: deviation.total.n200.ratio_5.q_50
  value: -0.02153443259801857
  stderr: 0.0010806583615024202
- name: deviation.phase.n200.ratio_5.q_50
  value: -0.012792121304472381
  stderr: 0.00007172319497394669
- name: deviation.centre_of_mass.n200.ratio_5.q_50
  value: -0.01215259353811371
  stderr: 0.0002974902139843752
- name: deviation.left_over.n200.ratio_5.q_50
  value: 0.0034102822445675196
  stderr: 0.0009845139985582383
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_50
  value: -0.005643815882218739
  stderr: 5.237153475000646e-6
- name: deviation.total.n200.ratio_5.q_100
  value: -0.03444173668410255
  stderr: 0.0010544840107611436
  headline: true
- name: deviation.phase.n200.ratio_5.q_100
  value: -0.022402438731881413
  stderr: 0.00010361471918752972
  headline: true
- name: deviation.centre_of_mass.n200.ratio_5.q_100
  value: -0.01879259855472548
  stderr: 0.0005121504398149647
  headline: true
- name: deviation.left_over.n200.ratio_5.q_100
  value: 0.006753300602504342
  stderr: 0.0010921531903349973
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_100
  value: -0.0057209749375083385
  stderr: 4.736450653755548e-6
  headline: true
- name: deviation.total.n200.ratio_5.q_200
  value: -0.06843055740584392
  stderr: 0.0006635094323132047
- name: deviation.phase.n200.ratio_5.q_200
  value: -0.04146164019796261
  stderr: 0.00014972663908003958
- name: deviation.centre_of_mass.n200.ratio_5.q_200
  value: -0.03275080036363731
  stderr: 0.0006739737808309652
- name: deviation.left_over.n200.ratio_5.q_200
  value: 0.005781883155756007
  stderr: 0.0005081780026614504
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_200
  value: -0.005701085645081205
  stderr: 3.3647456335979184e-6
- name: deviation.total.n200.ratio_5.q_300
  value: -0.09971268386547794
  stderr: 0.0008933858063290777
- name: deviation.phase.n200.ratio_5.q_300
  value: -0.05925528321179219
  stderr: 0.0002635396908548738
- name: deviation.centre_of_mass.n200.ratio_5.q_300
  value: -0.04502966033907785
  stderr: 0.0010959354018209896
- name: deviation.left_over.n200.ratio_5.q_300
  value: 0.004572259685392099
  stderr: 0.0007267023304873344
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_300
  value: -0.005655652955202095
  stderr: 4.670661100074507e-6
- name: model2_before_heating.n200.ratio_25.q_1
  value: 0.17956082606722032
  stderr: 0.00012035333416931707
- name: model2_event_average.n200.ratio_25.q_1
  value: 0.17874590307519908
  stderr: 0.00011968074004432597
- name: model2_peculiar.n200.ratio_25.q_1
  value: 0.18100311693187485
  stderr: 0.00011963868818985553
- name: recursion.gamma.n200.ratio_25.q_1
  value: 0.17658354734866857
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_1
  value: 0.17820051441343865
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_1
  value: 0.17739133606973465
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_2
  value: 0.27361621800467556
  stderr: 0.0002702592375395033
- name: model2_event_average.n200.ratio_25.q_2
  value: 0.2720902698443181
  stderr: 0.00026861350358765726
- name: model2_peculiar.n200.ratio_25.q_2
  value: 0.27483558991615664
  stderr: 0.000279447982403927
- name: recursion.gamma.n200.ratio_25.q_2
  value: 0.2689348822220275
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_2
  value: 0.27196919474173853
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_2
  value: 0.2704504991540002
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_3
  value: 0.3410177021371302
  stderr: 0.00043154227521994165
- name: model2_event_average.n200.ratio_25.q_3
  value: 0.338866609776734
  stderr: 0.0004288947130129068
- name: model2_peculiar.n200.ratio_25.q_3
  value: 0.3420395828323756
  stderr: 0.0004206058119223485
- name: recursion.gamma.n200.ratio_25.q_3
  value: 0.3355160873976547
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_3
  value: 0.3397955943200424
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_3
  value: 0.33765369311536103
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_5
  value: 0.432354965859152
  stderr: 0.0004122679231420181
- name: model2_event_average.n200.ratio_25.q_5
  value: 0.4291456544407322
  stderr: 0.0004074717134166299
- name: model2_peculiar.n200.ratio_25.q_5
  value: 0.4330188455979339
  stderr: 0.0003970788108360321
- name: recursion.gamma.n200.ratio_25.q_5
  value: 0.4250268422314103
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_5
  value: 0.4314252451575756
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_5
  value: 0.428223708028817
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_10
  value: 0.548382713036686
  stderr: 0.0005839214141918304
- name: model2_event_average.n200.ratio_25.q_10
  value: 0.543122506046929
  stderr: 0.0005741631886817535
- name: model2_peculiar.n200.ratio_25.q_10
  value: 0.5483310971529433
  stderr: 0.0005937503641226932
- name: recursion.gamma.n200.ratio_25.q_10
  value: 0.5377499029503308
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_10
  value: 0.5482790714974288
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_10
  value: 0.5430173270137189
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_20
  value: 0.636787151585933
  stderr: 0.0006778741460195636
- name: model2_event_average.n200.ratio_25.q_20
  value: 0.6283955261843237
  stderr: 0.0006668077969040534
- name: model2_peculiar.n200.ratio_25.q_20
  value: 0.6354992606044261
  stderr: 0.0006464989786404479
- name: recursion.gamma.n200.ratio_25.q_20
  value: 0.6217560750216163
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_20
  value: 0.638757089572153
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_20
  value: 0.6302886296216181
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_30
  value: 0.6760670903284035
  stderr: 0.0007795906113130888
- name: model2_event_average.n200.ratio_25.q_30
  value: 0.6648551307066733
  stderr: 0.000754778852768787
- name: model2_peculiar.n200.ratio_25.q_30
  value: 0.6734878378254959
  stderr: 0.0008299346045588877
- name: recursion.gamma.n200.ratio_25.q_30
  value: 0.655069048952796
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_30
  value: 0.6778100752379267
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_30
  value: 0.6665218461081152
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_50
  value: 0.7092408076735419
  stderr: 0.0011726120327576733
- name: model2_event_average.n200.ratio_25.q_50
  value: 0.6930369763397526
  stderr: 0.0011238313032493818
- name: model2_peculiar.n200.ratio_25.q_50
  value: 0.7046324626269153
  stderr: 0.0010431916950882647
- name: recursion.gamma.n200.ratio_25.q_50
  value: 0.6818399818929759
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_50
  value: 0.715432164052378
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_50
  value: 0.6988770714528553
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_100
  value: 0.7387848083552923
  stderr: 0.0010418604050599198
- name: model2_event_average.n200.ratio_25.q_100
  value: 0.7112287929361727
  stderr: 0.0009872236052626696
- name: model2_peculiar.n200.ratio_25.q_100
  value: 0.7303804813661595
  stderr: 0.0006686260437411674
- name: recursion.gamma.n200.ratio_25.q_100
  value: 0.6945861302307824
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_100
  value: 0.7543349162731717
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_100
  value: 0.7254267746548636
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_200
  value: 0.7584337263708381
  stderr: 0.0013171197448738742
- name: model2_event_average.n200.ratio_25.q_200
  value: 0.7115406428465255
  stderr: 0.0011666264889411448
- name: model2_peculiar.n200.ratio_25.q_200
  value: 0.7443381276530335
  stderr: 0.0005493159939243708
- name: recursion.gamma.n200.ratio_25.q_200
  value: 0.6804016822559552
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_200
  value: 0.7910904399911405
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_200
  value: 0.7395244943475104
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_300
  value: 0.764710832682531
  stderr: 0.001111114638736302
- name: model2_event_average.n200.ratio_25.q_300
  value: 0.7029581688153075
  stderr: 0.0010067166138935427
- name: model2_peculiar.n200.ratio_25.q_300
  value: 0.7491442764006734
  stderr: 0.0005181865204058653
- name: recursion.gamma.n200.ratio_25.q_300
  value: 0.6560942577835107
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_300
  value: 0.8160354342396952
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_300
  value: 0.7443568099706991
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_1
  value: 0.17793098733523074
  stderr: 0.00014989999664553565
- name: model2_event_average.n2000.ratio_25.q_1
  value: 0.17785018440062436
  stderr: 0.00014983881370404236
- name: model2_peculiar.n2000.ratio_25.q_1
  value: 0.17807328305053918
  stderr: 0.0001496732139907462
- name: recursion.gamma.n2000.ratio_25.q_1
  value: 0.17781207985269695
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_1
  value: 0.1779737308822453
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_1
  value: 0.17789289842480885
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_2
  value: 0.27127587017442006
  stderr: 0.00031622381923179094
- name: model2_event_average.n2000.ratio_25.q_2
  value: 0.2711244011593019
  stderr: 0.0003161283544009252
- name: model2_peculiar.n2000.ratio_25.q_2
  value: 0.2713926493499515
  stderr: 0.0003159854084298242
- name: recursion.gamma.n2000.ratio_25.q_2
  value: 0.2710039406845523
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_2
  value: 0.2713071986883415
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_2
  value: 0.2711555543203386
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_3
  value: 0.3379329267224104
  stderr: 0.00039959773863512747
- name: model2_event_average.n2000.ratio_25.q_3
  value: 0.3377194090489368
  stderr: 0.0003993955415206077
- name: model2_peculiar.n2000.ratio_25.q_3
  value: 0.33803092806983803
  stderr: 0.00039756899937947354
- name: recursion.gamma.n2000.ratio_25.q_3
  value: 0.33822361244099286
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_3
  value: 0.338651220827107
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_3
  value: 0.3384373952169641
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_5
  value: 0.4296166473399405
  stderr: 0.00042115421861719897
- name: model2_event_average.n2000.ratio_25.q_5
  value: 0.4292970972813779
  stderr: 0.0004209651218711924
- name: model2_peculiar.n2000.ratio_25.q_5
  value: 0.42967238797773893
  stderr: 0.00042607730110268724
- name: recursion.gamma.n2000.ratio_25.q_5
  value: 0.42870334812179917
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_5
  value: 0.4293424868586263
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_5
  value: 0.4290228942685787
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_10
  value: 0.5444944748881871
  stderr: 0.0005564266112680288
- name: model2_event_average.n2000.ratio_25.q_10
  value: 0.5439693188100638
  stderr: 0.0005559545785766297
- name: model2_peculiar.n2000.ratio_25.q_10
  value: 0.5444806682259148
  stderr: 0.0005610632872896944
- name: recursion.gamma.n2000.ratio_25.q_10
  value: 0.5431612023102772
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_10
  value: 0.5442127138534812
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_10
  value: 0.5436869867417707
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_20
  value: 0.6318709366006976
  stderr: 0.0007894150827631408
- name: model2_event_average.n2000.ratio_25.q_20
  value: 0.6310240230481371
  stderr: 0.0007877886359369264
- name: model2_peculiar.n2000.ratio_25.q_20
  value: 0.6317319253317442
  stderr: 0.0007951500598691474
- name: recursion.gamma.n2000.ratio_25.q_20
  value: 0.6298988284530993
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_20
  value: 0.6315969238416644
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_20
  value: 0.6307481969062051
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_30
  value: 0.6680869331616937
  stderr: 0.0008318029295585164
- name: model2_event_average.n2000.ratio_25.q_30
  value: 0.6669518333748106
  stderr: 0.0008295593015623147
- name: model2_peculiar.n2000.ratio_25.q_30
  value: 0.6677222359565739
  stderr: 0.0008418866247940239
- name: recursion.gamma.n2000.ratio_25.q_30
  value: 0.6657287622137478
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_30
  value: 0.6680009096046268
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_30
  value: 0.6668656590718185
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_50
  value: 0.7006986642236473
  stderr: 0.0011304261132188674
- name: model2_event_average.n2000.ratio_25.q_50
  value: 0.6990234915670701
  stderr: 0.0011267950493783303
- name: model2_peculiar.n2000.ratio_25.q_50
  value: 0.7002290633258547
  stderr: 0.0010994011748086817
- name: recursion.gamma.n2000.ratio_25.q_50
  value: 0.6974210991897956
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_50
  value: 0.7007799146854246
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_50
  value: 0.6991029187465955
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_100
  value: 0.72645524781186
  stderr: 0.0008226645958807155
- name: model2_event_average.n2000.ratio_25.q_100
  value: 0.7234711087287026
  stderr: 0.0008195646962619655
- name: model2_peculiar.n2000.ratio_25.q_100
  value: 0.7253104930260418
  stderr: 0.0008393032601193109
- name: recursion.gamma.n2000.ratio_25.q_100
  value: 0.7225401215334744
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_100
  value: 0.7285286482397856
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_100
  value: 0.7255440830876575
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_200
  value: 0.742824661052167
  stderr: 0.0005918672132070846
- name: model2_event_average.n2000.ratio_25.q_200
  value: 0.7373389789087066
  stderr: 0.0005875149517624914
- name: model2_peculiar.n2000.ratio_25.q_200
  value: 0.7404285409917106
  stderr: 0.0005770837978661705
- name: recursion.gamma.n2000.ratio_25.q_200
  value: 0.7339467514103776
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_200
  value: 0.745129604905311
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_200
  value: 0.7395765430468295
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_300
  value: 0.7484750185651153
  stderr: 0.0005248926685743024
- name: model2_event_average.n2000.ratio_25.q_300
  value: 0.7405110398104457
  stderr: 0.0005073255628380008
- name: model2_peculiar.n2000.ratio_25.q_300
  value: 0.7455199882940172
  stderr: 0.0004676646268665091
- name: recursion.gamma.n2000.ratio_25.q_300
  value: 0.7361168348213875
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_300
  value: 0.7524767967272665
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_300
  value: 0.7443826016396258
  stderr: 0.0
- name: deviation.total.n200.ratio_25.q_1
  value: -0.000014908312656797262
  stderr: 0.00011915770452228355
- name: deviation.phase.n200.ratio_25.q_1
  value: -0.0008122541956614437
  stderr: 6.976862901394139e-7
- name: deviation.centre_of_mass.n200.ratio_25.q_1
  value: -0.002257213856675766
  stderr: 0.000011107180489196558
- name: deviation.left_over.n200.ratio_25.q_1
  value: 0.0030545597396804125
  stderr: 0.00011963868818985553
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_1
  value: -0.0025604103422664504
  stderr: 7.450814252975141e-7
- name: deviation.total.n200.ratio_25.q_2
  value: -0.000665292682214047
  stderr: 0.0002668553527696237
- name: deviation.phase.n200.ratio_25.q_2
  value: -0.001521810246754407
  stderr: 2.28018168324595e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_2
  value: -0.0027453200718385307
  stderr: 0.00002313746138456697
- name: deviation.left_over.n200.ratio_25.q_2
  value: 0.0036018376363788907
  stderr: 0.000279447982403927
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_2
  value: -0.0031292408756166123
  stderr: 1.6015347230014837e-6
- name: deviation.total.n200.ratio_25.q_3
  value: -0.0018026534987907739
  stderr: 0.000426429582529613
- name: deviation.phase.n200.ratio_25.q_3
  value: -0.0021449768397274194
  stderr: 3.3556291790874906e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_3
  value: -0.003172973055641626
  stderr: 0.000024552957149780683
- name: deviation.left_over.n200.ratio_25.q_3
  value: 0.0035152963965782713
  stderr: 0.0004206058119223485
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_3
  value: -0.0035210883147921423
  stderr: 2.476394227607001e-6
- name: deviation.total.n200.ratio_25.q_5
  value: -0.003163569228476215
  stderr: 0.00040405951006200626
- name: deviation.phase.n200.ratio_25.q_5
  value: -0.003197750478591943
  stderr: 4.705092167137986e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_5
  value: -0.003873191157201694
  stderr: 0.0000417493160990382
- name: deviation.left_over.n200.ratio_25.q_5
  value: 0.003907372407317422
  stderr: 0.0003970788108360321
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_5
  value: -0.004030860199792152
  stderr: 2.2489862411991852e-6
- name: deviation.total.n200.ratio_25.q_10
  value: -0.00588860716940498
  stderr: 0.0005708070352773229
- name: deviation.phase.n200.ratio_25.q_10
  value: -0.005249893517024318
  stderr: 7.107998072006988e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_10
  value: -0.005208591106014238
  stderr: 0.000059042795125327594
- name: deviation.left_over.n200.ratio_25.q_10
  value: 0.004569877453633575
  stderr: 0.0005937503641226932
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_10
  value: -0.0046416339363183345
  stderr: 2.9845937594053536e-6
- name: deviation.total.n200.ratio_25.q_20
  value: -0.010865061969669743
  stderr: 0.0006515134556621043
- name: deviation.phase.n200.ratio_25.q_20
  value: -0.008461350417593327
  stderr: 0.000025529594515112408
- name: deviation.centre_of_mass.n200.ratio_25.q_20
  value: -0.00710373442010237
  stderr: 0.00010342110073710117
- name: deviation.left_over.n200.ratio_25.q_20
  value: 0.004700022868025955
  stderr: 0.0006464989786404479
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_20
  value: -0.005074654555591307
  stderr: 3.306000080589123e-6
- name: deviation.total.n200.ratio_25.q_30
  value: -0.013370826046139372
  stderr: 0.0007435605236058411
- name: deviation.phase.n200.ratio_25.q_30
  value: -0.011321995766497284
  stderr: 0.000025405377327223457
- name: deviation.centre_of_mass.n200.ratio_25.q_30
  value: -0.00863270711882258
  stderr: 0.00015022380867601168
- name: deviation.left_over.n200.ratio_25.q_30
  value: 0.006583876839180491
  stderr: 0.0008299346045588877
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_30
  value: -0.005253547593959129
  stderr: 3.6646557865824742e-6
- name: deviation.total.n200.ratio_25.q_50
  value: -0.022846124818482583
  stderr: 0.0010697418664746688
- name: deviation.phase.n200.ratio_25.q_50
  value: -0.01675479944924918
  stderr: 0.00007146857896538453
- name: deviation.centre_of_mass.n200.ratio_25.q_50
  value: -0.01159548628716267
  stderr: 0.00021939812085112562
- name: deviation.left_over.n200.ratio_25.q_50
  value: 0.005504160917929268
  stderr: 0.0010431916950882647
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_50
  value: -0.005389259859044926
  stderr: 5.367322001981162e-6
- name: deviation.total.n200.ratio_25.q_100
  value: -0.04382458276701695
  stderr: 0.0009088877804672685
  headline: true
- name: deviation.phase.n200.ratio_25.q_100
  value: -0.0294956106543367
  stderr: 0.00009638409850263134
  headline: true
- name: deviation.centre_of_mass.n200.ratio_25.q_100
  value: -0.019151688429986824
  stderr: 0.0005208905775060141
  headline: true
- name: deviation.left_over.n200.ratio_25.q_100
  value: 0.004822716317306575
  stderr: 0.0006686260437411674
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_100
  value: -0.005475676509674288
  stderr: 4.664328859627418e-6
  headline: true
- name: deviation.total.n200.ratio_25.q_200
  value: -0.08231961641851915
  stderr: 0.0009550040966156305
- name: deviation.phase.n200.ratio_25.q_200
  value: -0.05427668282348197
  stderr: 0.0002524864883824504
- name: deviation.centre_of_mass.n200.ratio_25.q_200
  value: -0.032797484806508015
  stderr: 0.0009426131682490577
- name: deviation.left_over.n200.ratio_25.q_200
  value: 0.004754551211470837
  stderr: 0.0005493159939243708
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_200
  value: -0.005477149767985967
  stderr: 5.5109281707340535e-6
- name: deviation.total.n200.ratio_25.q_300
  value: -0.11928709537691462
  stderr: 0.0007357890952804003
- name: deviation.phase.n200.ratio_25.q_300
  value: -0.07785800656012154
  stderr: 0.00033522330091322614
- name: deviation.centre_of_mass.n200.ratio_25.q_300
  value: -0.0461861075853659
  stderr: 0.0009701296453279801
- name: deviation.left_over.n200.ratio_25.q_300
  value: 0.004757018768572818
  stderr: 0.0005181865204058653
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_300
  value: -0.005436504050879476
  stderr: 4.7798700479727615e-6
- name: model2_heatings.h_1.ratio_1.q_100
  value: 0.9175064729783694
  stderr: 0.0008766096346001971
- name: model2_heatings.h_2.ratio_1.q_100
  value: 0.9188865167772852
  stderr: 0.0012418749132958968
- name: model2_heatings.h_10.ratio_1.q_100
  value: 0.9277231461538497
  stderr: 0.0013649193652948961
- name: model2_heatings_diff.h_1_minus_h_2.ratio_1
  value: -0.0013800437989157643
  stderr: 0.0015200979414983701
- name: model2_heatings_diff.h_1_minus_h_10.ratio_1
  value: -0.010216673175480251
  stderr: 0.00162217425858966
- name: model2_heatings_diff.h_2_minus_h_10.ratio_1
  value: -0.008836629376564487
  stderr: 0.0018453341632427211
- name: model2_heatings.h_1.ratio_5.q_100
  value: 0.751303227635126
  stderr: 0.0005922134871509625
- name: model2_heatings.h_2.ratio_5.q_100
  value: 0.7398362559707515
  stderr: 0.0007807317094874728
- name: model2_heatings.h_10.ratio_5.q_100
  value: 0.6420420698254985
  stderr: 0.0007691346280417528
- name: model2_heatings_diff.h_1_minus_h_2.ratio_5
  value: 0.011466971664374492
  stderr: 0.0009799279649865774
- name: model2_heatings_diff.h_1_minus_h_10.ratio_5
  value: 0.10926115780962753
  stderr: 0.0009707135985533677
- name: model2_heatings_diff.h_2_minus_h_10.ratio_5
  value: 0.09779418614525304
  stderr: 0.0010959516769694533
- name: model2_heatings.h_1.ratio_25.q_100
  value: 0.6960833079174317
  stderr: 0.0009506588852810796
- name: model2_heatings.h_2.ratio_25.q_100
  value: 0.6814769768951977
  stderr: 0.0009596192214921734
- name: model2_heatings.h_10.ratio_25.q_100
  value: 0.5549286980324574
  stderr: 0.0005374926891615261
- name: model2_heatings_diff.h_1_minus_h_2.ratio_25
  value: 0.014606331022233965
  stderr: 0.001350785462766427
- name: model2_heatings_diff.h_1_minus_h_10.ratio_25
  value: 0.1411546098849743
  stderr: 0.001092085485237284
- name: model2_heatings_diff.h_2_minus_h_10.ratio_25
  value: 0.12654827886274034
  stderr: 0.0010998942863563452
