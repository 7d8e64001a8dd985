target: fig4
quality: paper
seed: 15778221600386068773
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig4.yaml
overrides:
- seed=15778221600386068773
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
  value: 0.9776155155237226
  stderr: 0.0006429432161184285
- name: model2.n200.ratio_1.q_2
  value: 0.9659924311845669
  stderr: 0.000662666113155856
- name: model2.n200.ratio_1.q_3
  value: 0.9598200867739898
  stderr: 0.0007956476800631123
- name: model2.n200.ratio_1.q_5
  value: 0.9500722050746799
  stderr: 0.0007284297679257408
- name: model2.n200.ratio_1.q_10
  value: 0.9380984695646356
  stderr: 0.0006652557181014397
  headline: true
- name: model2.n200.ratio_1.q_20
  value: 0.9310413876485976
  stderr: 0.0012369440299804296
- name: model2.n200.ratio_1.q_30
  value: 0.9290724131012309
  stderr: 0.0014864107856405362
- name: model2.n200.ratio_1.q_50
  value: 0.9225191531923576
  stderr: 0.0010528927648451312
- name: model2.n200.ratio_1.q_100
  value: 0.9179696191474115
  stderr: 0.0014035535320424861
  headline: true
- name: model2.n200.ratio_1.q_200
  value: 0.9075582004687605
  stderr: 0.001336142282291622
- name: model2.n200.ratio_1.q_300
  value: 0.8982089278899491
  stderr: 0.0013745068134960084
- name: model2.n2000.ratio_1.q_1
  value: 0.979382519947761
  stderr: 0.0006128843283783146
- name: model2.n2000.ratio_1.q_2
  value: 0.9678558857170383
  stderr: 0.0007249019445893065
- name: model2.n2000.ratio_1.q_3
  value: 0.9570135916670657
  stderr: 0.0010645250049769047
- name: model2.n2000.ratio_1.q_5
  value: 0.9486478542432684
  stderr: 0.0009831314040584969
- name: model2.n2000.ratio_1.q_10
  value: 0.9413638604519416
  stderr: 0.0010359764162274777
  headline: true
- name: model2.n2000.ratio_1.q_20
  value: 0.9312054070719473
  stderr: 0.00100767253493306
- name: model2.n2000.ratio_1.q_30
  value: 0.9317501881050728
  stderr: 0.0012948981711352022
- name: model2.n2000.ratio_1.q_50
  value: 0.9296494629217683
  stderr: 0.000873619209229836
- name: model2.n2000.ratio_1.q_100
  value: 0.9247960857454786
  stderr: 0.000946901107463124
  headline: true
- name: model2.n2000.ratio_1.q_200
  value: 0.9253965005696185
  stderr: 0.0011923020484968718
- name: model2.n2000.ratio_1.q_300
  value: 0.9226086192545905
  stderr: 0.0010661954961061297
- name: model3.gamma.ratio_1.q_1
  value: 0.9718906410000178
  stderr: 0.0
- name: closure.gamma.ratio_1.q_1
  value: 0.9786309971805885
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_1
  value: 0.005724874523704848
  stderr: 0.0006429432161184285
- name: model3.gamma.ratio_1.q_2
  value: 0.959230213520063
  stderr: 0.0
- name: closure.gamma.ratio_1.q_2
  value: 0.966824169325249
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_2
  value: 0.006762217664503911
  stderr: 0.000662666113155856
- name: model3.gamma.ratio_1.q_3
  value: 0.9520280389188366
  stderr: 0.0
- name: closure.gamma.ratio_1.q_3
  value: 0.9593346861682246
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_3
  value: 0.007792047855153195
  stderr: 0.0007956476800631123
- name: model3.gamma.ratio_1.q_5
  value: 0.9441326555138971
  stderr: 0.0
- name: closure.gamma.ratio_1.q_5
  value: 0.9503717830586925
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_5
  value: 0.0059395495607827975
  stderr: 0.0007284297679257408
- name: model3.gamma.ratio_1.q_10
  value: 0.9362654201652643
  stderr: 0.0
- name: closure.gamma.ratio_1.q_10
  value: 0.9405432960842635
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_10
  value: 0.0018330493993713448
  stderr: 0.0006652557181014397
- name: model3.gamma.ratio_1.q_20
  value: 0.9314379701613075
  stderr: 0.0
- name: closure.gamma.ratio_1.q_20
  value: 0.9340087678950133
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_20
  value: -0.00039658251270990874
  stderr: 0.0012369440299804296
- name: model3.gamma.ratio_1.q_30
  value: 0.9296621017173998
  stderr: 0.0
- name: closure.gamma.ratio_1.q_30
  value: 0.9314992669086363
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_30
  value: -0.0005896886161689263
  stderr: 0.0014864107856405362
- name: model3.gamma.ratio_1.q_50
  value: 0.9281737684417461
  stderr: 0.0
- name: closure.gamma.ratio_1.q_50
  value: 0.9293499339780102
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_50
  value: -0.005654615249388595
  stderr: 0.0010528927648451312
- name: model3.gamma.ratio_1.q_100
  value: 0.927015517666031
  stderr: 0.0
- name: closure.gamma.ratio_1.q_100
  value: 0.9276472872195619
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_100
  value: -0.009045898518619477
  stderr: 0.0014035535320424861
- name: model3.gamma.ratio_1.q_200
  value: 0.9264222701797659
  stderr: 0.0
- name: closure.gamma.ratio_1.q_200
  value: 0.9267648135014389
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_200
  value: -0.018864069711005405
  stderr: 0.001336142282291622
- name: model3.gamma.ratio_1.q_300
  value: 0.9262223720144511
  stderr: 0.0
- name: closure.gamma.ratio_1.q_300
  value: 0.9264658523420527
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_300
  value: -0.028013444124502018
  stderr: 0.0013745068134960084
- name: model3_monte_carlo.gamma.ratio_1.q_1
  value: 0.9718629807990281
  stderr: 0.00007933865078265718
- name: model3_monte_carlo.gamma.ratio_1.q_10
  value: 0.9363128664508238
  stderr: 0.00023559530047715166
- name: model3_monte_carlo.gamma.ratio_1.q_100
  value: 0.9271528469470726
  stderr: 0.0011847530781162556
- name: model2.n200.ratio_5.q_1
  value: 0.3253340289343204
  stderr: 0.00019495886161871768
- name: model2.n200.ratio_5.q_2
  value: 0.4073841108391362
  stderr: 0.0002811176849030545
- name: model2.n200.ratio_5.q_3
  value: 0.4648762493433782
  stderr: 0.00036653824516964475
- name: model2.n200.ratio_5.q_5
  value: 0.5381973025044148
  stderr: 0.000563060765704734
- name: model2.n200.ratio_5.q_10
  value: 0.630255322227262
  stderr: 0.0005957136753257974
  headline: true
- name: model2.n200.ratio_5.q_20
  value: 0.6950297589993683
  stderr: 0.0007871333787778055
- name: model2.n200.ratio_5.q_30
  value: 0.7174486818780479
  stderr: 0.0008687453305532193
- name: model2.n200.ratio_5.q_50
  value: 0.7373241639108407
  stderr: 0.0011378926605068276
- name: model2.n200.ratio_5.q_100
  value: 0.7396073432828323
  stderr: 0.0005430444789127133
  headline: true
- name: model2.n200.ratio_5.q_200
  value: 0.7187767378113533
  stderr: 0.001009708965047804
- name: model2.n200.ratio_5.q_300
  value: 0.6928585163963814
  stderr: 0.0010744558314374996
- name: model2.n2000.ratio_5.q_1
  value: 0.3259826219258804
  stderr: 0.0002565494171004116
- name: model2.n2000.ratio_5.q_2
  value: 0.40782145018458277
  stderr: 0.0002491935437857211
- name: model2.n2000.ratio_5.q_3
  value: 0.46549096323133227
  stderr: 0.000422939571023491
- name: model2.n2000.ratio_5.q_5
  value: 0.5420655897063263
  stderr: 0.0004581923864933288
- name: model2.n2000.ratio_5.q_10
  value: 0.6344932931104729
  stderr: 0.0008366432899008509
  headline: true
- name: model2.n2000.ratio_5.q_20
  value: 0.7037152505931835
  stderr: 0.0006931716869497101
- name: model2.n2000.ratio_5.q_30
  value: 0.7292825311473917
  stderr: 0.0009528603415819781
- name: model2.n2000.ratio_5.q_50
  value: 0.7540401266561887
  stderr: 0.0012408220742980002
- name: model2.n2000.ratio_5.q_100
  value: 0.7719209864991983
  stderr: 0.0007063501108080551
  headline: true
- name: model2.n2000.ratio_5.q_200
  value: 0.7790524645588202
  stderr: 0.0005709702767129614
- name: model2.n2000.ratio_5.q_300
  value: 0.7805161016998905
  stderr: 0.0007816802678836692
- name: model3.gamma.ratio_5.q_1
  value: 0.37153867836300714
  stderr: 0.0
- name: closure.gamma.ratio_5.q_1
  value: 0.3259264131335588
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_1
  value: -0.04620464942868674
  stderr: 0.00019495886161871768
- name: model3.gamma.ratio_5.q_2
  value: 0.46661103914749547
  stderr: 0.0
- name: closure.gamma.ratio_5.q_2
  value: 0.4080184271713859
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_2
  value: -0.05922692830835924
  stderr: 0.0002811176849030545
- name: model3.gamma.ratio_5.q_3
  value: 0.5270274926787654
  stderr: 0.0
- name: closure.gamma.ratio_5.q_3
  value: 0.46577084316610695
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_3
  value: -0.062151243335387185
  stderr: 0.00036653824516964475
- name: model3.gamma.ratio_5.q_5
  value: 0.5994410295804512
  stderr: 0.0
- name: closure.gamma.ratio_5.q_5
  value: 0.5416538777258291
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_5
  value: -0.061243727076036425
  stderr: 0.000563060765704734
- name: model3.gamma.ratio_5.q_10
  value: 0.6789875054351935
  stderr: 0.0
- name: closure.gamma.ratio_5.q_10
  value: 0.6347518052590947
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_10
  value: -0.04873218320793149
  stderr: 0.0005957136753257974
- name: model3.gamma.ratio_5.q_20
  value: 0.731955506629717
  stderr: 0.0
- name: closure.gamma.ratio_5.q_20
  value: 0.7033282506966723
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_20
  value: -0.036925747630348726
  stderr: 0.0007871333787778055
- name: model3.gamma.ratio_5.q_30
  value: 0.7523144167286744
  stderr: 0.0
- name: closure.gamma.ratio_5.q_30
  value: 0.7312614462511796
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_30
  value: -0.034865734850626495
  stderr: 0.0008687453305532193
- name: model3.gamma.ratio_5.q_50
  value: 0.7697589916132442
  stderr: 0.0
- name: closure.gamma.ratio_5.q_50
  value: 0.7559440153319013
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_50
  value: -0.03243482770240358
  stderr: 0.0011378926605068276
- name: model3.gamma.ratio_5.q_100
  value: 0.7835831277368418
  stderr: 0.0
- name: closure.gamma.ratio_5.q_100
  value: 0.7760154040555995
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_100
  value: -0.043975784454009514
  stderr: 0.0005430444789127133
- name: model3.gamma.ratio_5.q_200
  value: 0.7907498477273898
  stderr: 0.0
- name: closure.gamma.ratio_5.q_200
  value: 0.7866045713585396
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_200
  value: -0.07197310991603645
  stderr: 0.001009708965047804
- name: model3.gamma.ratio_5.q_300
  value: 0.7931780312786656
  stderr: 0.0
- name: closure.gamma.ratio_5.q_300
  value: 0.7902213453357181
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_300
  value: -0.10031951488228419
  stderr: 0.0010744558314374996
- name: model3_monte_carlo.gamma.ratio_5.q_1
  value: 0.37141406864887144
  stderr: 0.0001456232459862264
- name: model3_monte_carlo.gamma.ratio_5.q_10
  value: 0.6793100959754453
  stderr: 0.0003781709318236378
- name: model3_monte_carlo.gamma.ratio_5.q_100
  value: 0.7848734360401473
  stderr: 0.0011336926941520678
- name: model2.n200.ratio_25.q_1
  value: 0.1774082615402195
  stderr: 0.00011164395659339975
- name: model2.n200.ratio_25.q_2
  value: 0.26989154089141354
  stderr: 0.00033273260690013163
- name: model2.n200.ratio_25.q_3
  value: 0.33637856155117746
  stderr: 0.00026789706842571893
- name: model2.n200.ratio_25.q_5
  value: 0.4260506026063747
  stderr: 0.00045731683766849835
- name: model2.n200.ratio_25.q_10
  value: 0.5376375858278424
  stderr: 0.0005761977862652975
  headline: true
- name: model2.n200.ratio_25.q_20
  value: 0.6205272744405793
  stderr: 0.00064862466149389
- name: model2.n200.ratio_25.q_30
  value: 0.6509727493460264
  stderr: 0.0007524500807896878
- name: model2.n200.ratio_25.q_50
  value: 0.676717694261353
  stderr: 0.0008597495684721386
- name: model2.n200.ratio_25.q_100
  value: 0.6835938568169825
  stderr: 0.0006840060103632924
  headline: true
- name: model2.n200.ratio_25.q_200
  value: 0.6603161347858678
  stderr: 0.0005994394991920504
- name: model2.n200.ratio_25.q_300
  value: 0.627460027617639
  stderr: 0.0010602053186322075
- name: model2.n2000.ratio_25.q_1
  value: 0.17787036541575785
  stderr: 0.0001842976259999052
- name: model2.n2000.ratio_25.q_2
  value: 0.27131683283756275
  stderr: 0.00017510963071546622
- name: model2.n2000.ratio_25.q_3
  value: 0.33772110362656693
  stderr: 0.0004501589055422665
- name: model2.n2000.ratio_25.q_5
  value: 0.4290439721142132
  stderr: 0.00033183919616153976
- name: model2.n2000.ratio_25.q_10
  value: 0.5426844273578231
  stderr: 0.000704253028878576
  headline: true
- name: model2.n2000.ratio_25.q_20
  value: 0.6299735149232505
  stderr: 0.000590607182714919
- name: model2.n2000.ratio_25.q_30
  value: 0.6663291905527303
  stderr: 0.0005695524776498427
- name: model2.n2000.ratio_25.q_50
  value: 0.6964429353340547
  stderr: 0.0006468126016542599
- name: model2.n2000.ratio_25.q_100
  value: 0.7217935663849977
  stderr: 0.0006981041647940913
  headline: true
- name: model2.n2000.ratio_25.q_200
  value: 0.731510424675175
  stderr: 0.0005191590745112483
- name: model2.n2000.ratio_25.q_300
  value: 0.7314825389565891
  stderr: 0.0006669988085048813
- name: model3.gamma.ratio_25.q_1
  value: 0.22944302861224067
  stderr: 0.0
- name: closure.gamma.ratio_25.q_1
  value: 0.17794855719219443
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_1
  value: -0.052034767072021176
  stderr: 0.00011164395659339975
- name: model3.gamma.ratio_25.q_2
  value: 0.33951364446907545
  stderr: 0.0
- name: closure.gamma.ratio_25.q_2
  value: 0.27123375227977775
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_2
  value: -0.06962210357766191
  stderr: 0.00033273260690013163
- name: model3.gamma.ratio_25.q_3
  value: 0.41145481623985175
  stderr: 0.0
- name: closure.gamma.ratio_25.q_3
  value: 0.33852428643579735
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_3
  value: -0.0750762546886743
  stderr: 0.00026789706842571893
- name: model3.gamma.ratio_25.q_5
  value: 0.49980931004417034
  stderr: 0.0
- name: closure.gamma.ratio_25.q_5
  value: 0.4291114731906165
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_5
  value: -0.07375870743779567
  stderr: 0.00045731683766849835
- name: model3.gamma.ratio_25.q_10
  value: 0.5996479986247183
  stderr: 0.0
- name: closure.gamma.ratio_25.q_10
  value: 0.5437612196993097
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_10
  value: -0.06201041279687591
  stderr: 0.0005761977862652975
- name: model3.gamma.ratio_25.q_20
  value: 0.6678059518776752
  stderr: 0.0
- name: closure.gamma.ratio_25.q_20
  value: 0.6307992377364001
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_20
  value: -0.047278677437095906
  stderr: 0.00064862466149389
- name: model3.gamma.ratio_25.q_30
  value: 0.6943706026679037
  stderr: 0.0
- name: closure.gamma.ratio_25.q_30
  value: 0.6669039609863154
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_30
  value: -0.04339785332187729
  stderr: 0.0007524500807896878
- name: model3.gamma.ratio_25.q_50
  value: 0.7172976560482027
  stderr: 0.0
- name: closure.gamma.ratio_25.q_50
  value: 0.699128301708986
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_50
  value: -0.04057996178684975
  stderr: 0.0008597495684721386
- name: model3.gamma.ratio_25.q_100
  value: 0.7355757176821446
  stderr: 0.0
- name: closure.gamma.ratio_25.q_100
  value: 0.7255577650488529
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_100
  value: -0.0519818608651621
  stderr: 0.0006840060103632924
- name: model3.gamma.ratio_25.q_200
  value: 0.7450897577309938
  stderr: 0.0
- name: closure.gamma.ratio_25.q_200
  value: 0.7395835764415627
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_200
  value: -0.08477362294512603
  stderr: 0.0005994394991920504
- name: model3.gamma.ratio_25.q_300
  value: 0.7483192059523197
  stderr: 0.0
- name: closure.gamma.ratio_25.q_300
  value: 0.7443872576321006
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_300
  value: -0.12085917833468074
  stderr: 0.0010602053186322075
- name: model3_monte_carlo.gamma.ratio_25.q_1
  value: 0.22942837854421982
  stderr: 0.00020975494473911792
- name: model3_monte_carlo.gamma.ratio_25.q_10
  value: 0.5993863465981463
  stderr: 0.0005931025733059484
- name: model3_monte_carlo.gamma.ratio_25.q_100
  value: 0.7357068892072945
  stderr: 0.001119778279093672
- name: model2_before_heating.n200.ratio_1.q_1
  value: 0.9773950554199662
  stderr: 0.0006423169208493827
- name: model2_event_average.n200.ratio_1.q_1
  value: 0.9775047007189157
  stderr: 0.0006424022385950126
- name: model2_peculiar.n200.ratio_1.q_1
  value: 0.9842300599047805
  stderr: 0.0006475252961771874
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
  value: 0.9656313804151098
  stderr: 0.000662604175516262
- name: model2_event_average.n200.ratio_1.q_2
  value: 0.9658101538262444
  stderr: 0.0006626246178928915
- name: model2_peculiar.n200.ratio_1.q_2
  value: 0.9724826147411855
  stderr: 0.0006676383313725026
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
  value: 0.9593577096533217
  stderr: 0.000797040496287525
- name: model2_event_average.n200.ratio_1.q_3
  value: 0.9595911450480309
  stderr: 0.0007944682317452341
- name: model2_peculiar.n200.ratio_1.q_3
  value: 0.9663819889606429
  stderr: 0.0007928197498313703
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
  value: 0.949440633490411
  stderr: 0.0007230675995632689
- name: model2_event_average.n200.ratio_1.q_5
  value: 0.9497543373093135
  stderr: 0.0007259890605784698
- name: model2_peculiar.n200.ratio_1.q_5
  value: 0.9567044984368811
  stderr: 0.0007378666436137089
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
  value: 0.9372212257194058
  stderr: 0.0006611320629608143
- name: model2_event_average.n200.ratio_1.q_10
  value: 0.9376538120818441
  stderr: 0.000656621246563063
- name: model2_peculiar.n200.ratio_1.q_10
  value: 0.9450455631751788
  stderr: 0.0006589142757386413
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
  value: 0.9298144673030623
  stderr: 0.0012395117475260437
- name: model2_event_average.n200.ratio_1.q_20
  value: 0.9304399829195423
  stderr: 0.0012443716497801509
- name: model2_peculiar.n200.ratio_1.q_20
  value: 0.9391230284709741
  stderr: 0.0012692019443837346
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
  value: 0.9274132916383111
  stderr: 0.0014465695569508533
- name: model2_event_average.n200.ratio_1.q_30
  value: 0.9281892042170438
  stderr: 0.0014773961822826113
- name: model2_peculiar.n200.ratio_1.q_30
  value: 0.9379207580917982
  stderr: 0.0014576629775326698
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
  value: 0.9202403597256629
  stderr: 0.0010433952525621699
- name: model2_event_average.n200.ratio_1.q_50
  value: 0.9214544177555977
  stderr: 0.001032415742569512
- name: model2_peculiar.n200.ratio_1.q_50
  value: 0.9335299413926764
  stderr: 0.0009485849705180893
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
  value: 0.9135854190617188
  stderr: 0.0012479840895187075
- name: model2_event_average.n200.ratio_1.q_100
  value: 0.9158814588418425
  stderr: 0.0013408930368632773
- name: model2_peculiar.n200.ratio_1.q_100
  value: 0.9350558141020134
  stderr: 0.0013344772682954914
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
  value: 0.8986539183426957
  stderr: 0.0012702593916643547
- name: model2_event_average.n200.ratio_1.q_200
  value: 0.9027454620735674
  stderr: 0.0013182966038937074
- name: model2_peculiar.n200.ratio_1.q_200
  value: 0.9339489416054547
  stderr: 0.0007235375881082582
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
  value: 0.8842016158724539
  stderr: 0.0013195529086398239
- name: model2_event_average.n200.ratio_1.q_300
  value: 0.8907211145811081
  stderr: 0.0014142721628133063
- name: model2_peculiar.n200.ratio_1.q_300
  value: 0.9319725234892475
  stderr: 0.0009113019769995125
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
  value: 0.9793600897029593
  stderr: 0.0006129030921708511
- name: model2_event_average.n2000.ratio_1.q_1
  value: 0.979371369709012
  stderr: 0.0006129158068898345
- name: model2_peculiar.n2000.ratio_1.q_1
  value: 0.9800284630561751
  stderr: 0.000612841458119294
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
  value: 0.9678195092227462
  stderr: 0.0007249564663848056
- name: model2_event_average.n2000.ratio_1.q_2
  value: 0.9678376988562405
  stderr: 0.0007249359509882964
- name: model2_peculiar.n2000.ratio_1.q_2
  value: 0.9685286602916879
  stderr: 0.0007327113648144633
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
  value: 0.9569679069198874
  stderr: 0.001064209140018634
- name: model2_event_average.n2000.ratio_1.q_3
  value: 0.9569909091928577
  stderr: 0.0010643135823870144
- name: model2_peculiar.n2000.ratio_1.q_3
  value: 0.957676212621379
  stderr: 0.0010741153660041042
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
  value: 0.9485903605290689
  stderr: 0.0009824687745843017
- name: model2_event_average.n2000.ratio_1.q_5
  value: 0.9486187653901701
  stderr: 0.0009829658965175
- name: model2_peculiar.n2000.ratio_1.q_5
  value: 0.9492538251570581
  stderr: 0.0009874611337130136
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
  value: 0.9412795280941247
  stderr: 0.0010353069446731762
- name: model2_event_average.n2000.ratio_1.q_10
  value: 0.9413217713643942
  stderr: 0.0010361683645602501
- name: model2_peculiar.n2000.ratio_1.q_10
  value: 0.9420518108529012
  stderr: 0.00103513660759931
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
  value: 0.9310818683955274
  stderr: 0.0010088080327444857
- name: model2_event_average.n2000.ratio_1.q_20
  value: 0.9311420258044673
  stderr: 0.0010082588847698934
- name: model2_peculiar.n2000.ratio_1.q_20
  value: 0.9320035997652579
  stderr: 0.0010288811175723244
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
  value: 0.9316019139524934
  stderr: 0.0012930222876943456
- name: model2_event_average.n2000.ratio_1.q_30
  value: 0.9316697772532164
  stderr: 0.0012931866371439
- name: model2_peculiar.n2000.ratio_1.q_30
  value: 0.9326180262037964
  stderr: 0.0012864515956174248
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
  value: 0.9294161366282749
  stderr: 0.0008658768827335193
- name: model2_event_average.n2000.ratio_1.q_50
  value: 0.9295316244640108
  stderr: 0.0008691450556196058
- name: model2_peculiar.n2000.ratio_1.q_50
  value: 0.9307831316065116
  stderr: 0.0008820735763735443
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
  value: 0.9244297267762385
  stderr: 0.0009381163568203494
- name: model2_event_average.n2000.ratio_1.q_100
  value: 0.9246086053518494
  stderr: 0.0009381863549335198
- name: model2_peculiar.n2000.ratio_1.q_100
  value: 0.9262975046282109
  stderr: 0.0009483756975823888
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
  value: 0.9246620475106156
  stderr: 0.0011610985861501173
- name: model2_event_average.n2000.ratio_1.q_200
  value: 0.925032086260419
  stderr: 0.001177620403817429
- name: model2_peculiar.n2000.ratio_1.q_200
  value: 0.9283205140880239
  stderr: 0.0011216024792855726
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
  value: 0.9215960722455762
  stderr: 0.0010218043167498092
- name: model2_event_average.n2000.ratio_1.q_300
  value: 0.9220988933708621
  stderr: 0.0010381079794090113
- name: model2_peculiar.n2000.ratio_1.q_300
  value: 0.9263548555037306
  stderr: 0.0008775364614902702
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
  value: -0.0010154816568659353
  stderr: 0.0006429432161184285
- name: deviation.phase.n200.ratio_1.q_1
  value: 0.00011081480480690242
  stderr: 1.7702507123018783e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_1
  value: -0.00672535918586481
  stderr: 0.00005680003503082328
- name: deviation.left_over.n200.ratio_1.q_1
  value: 0.005599062724191972
  stderr: 0.0006475252961771874
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_1
  value: -0.006633972488402917
  stderr: 2.553815265203944e-6
- name: deviation.total.n200.ratio_1.q_2
  value: -0.0008317381406820479
  stderr: 0.000662666113155856
- name: deviation.phase.n200.ratio_1.q_2
  value: 0.00018227735832254677
  stderr: 4.257614490144696e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_2
  value: -0.006672460914941114
  stderr: 0.00005167335142667293
- name: deviation.left_over.n200.ratio_1.q_2
  value: 0.005658445415936519
  stderr: 0.0006676383313725026
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_2
  value: -0.006587289500765481
  stderr: 2.656001268486799e-6
- name: deviation.total.n200.ratio_1.q_3
  value: 0.00048540060576518496
  stderr: 0.0007956476800631123
- name: deviation.phase.n200.ratio_1.q_3
  value: 0.00022894172595888662
  stderr: 5.4844790945577495e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_3
  value: -0.006790843912611977
  stderr: 0.0000417769290338918
- name: deviation.left_over.n200.ratio_1.q_3
  value: 0.007047302792418275
  stderr: 0.0007928197498313703
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_3
  value: -0.006562307431239756
  stderr: 3.1983667360312655e-6
- name: deviation.total.n200.ratio_1.q_5
  value: -0.00029957798401258895
  stderr: 0.0007284297679257408
- name: deviation.phase.n200.ratio_1.q_5
  value: 0.0003178677653664641
  stderr: 8.070820766509166e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_5
  value: -0.006950161127567633
  stderr: 0.000048814875924011055
- name: deviation.left_over.n200.ratio_1.q_5
  value: 0.00633271537818858
  stderr: 0.0007378666436137089
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_5
  value: -0.00652257037635573
  stderr: 2.942769634744445e-6
- name: deviation.total.n200.ratio_1.q_10
  value: -0.002444826519627852
  stderr: 0.0006652557181014397
- name: deviation.phase.n200.ratio_1.q_10
  value: 0.00044465748279154393
  stderr: 0.000014982678337189384
- name: deviation.centre_of_mass.n200.ratio_1.q_10
  value: -0.007391751093334786
  stderr: 0.00010936532041517628
- name: deviation.left_over.n200.ratio_1.q_10
  value: 0.004502267090915391
  stderr: 0.0006589142757386413
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_10
  value: -0.00647331542467966
  stderr: 2.6839383340434966e-6
- name: deviation.total.n200.ratio_1.q_20
  value: -0.0029673802464157406
  stderr: 0.0012369440299804296
- name: deviation.phase.n200.ratio_1.q_20
  value: 0.0006014047290552327
  stderr: 0.000029996740714406242
- name: deviation.centre_of_mass.n200.ratio_1.q_20
  value: -0.008683045551431734
  stderr: 0.00012684245214493388
- name: deviation.left_over.n200.ratio_1.q_20
  value: 0.005114260575960761
  stderr: 0.0012692019443837346
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_20
  value: -0.006443755719827027
  stderr: 5.1116173432281545e-6
- name: deviation.total.n200.ratio_1.q_30
  value: -0.0024268538074053714
  stderr: 0.0014864107856405362
- name: deviation.phase.n200.ratio_1.q_30
  value: 0.0008832088841871366
  stderr: 0.000039399168607827224
- name: deviation.centre_of_mass.n200.ratio_1.q_30
  value: -0.00973155387475444
  stderr: 0.00018976790347296536
- name: deviation.left_over.n200.ratio_1.q_30
  value: 0.0064214911831619315
  stderr: 0.0014576629775326698
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_30
  value: -0.006434502868611136
  stderr: 6.078186934080567e-6
- name: deviation.total.n200.ratio_1.q_50
  value: -0.00683078078565269
  stderr: 0.0010528927648451312
- name: deviation.phase.n200.ratio_1.q_50
  value: 0.0010647354367598894
  stderr: 0.00009664423012769668
- name: deviation.centre_of_mass.n200.ratio_1.q_50
  value: -0.012075523637078756
  stderr: 0.0002611581060987608
- name: deviation.left_over.n200.ratio_1.q_50
  value: 0.004180007414666176
  stderr: 0.0009485849705180893
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_50
  value: -0.006406731346876082
  stderr: 4.267042321362295e-6
- name: deviation.total.n200.ratio_1.q_100
  value: -0.009677668072150425
  stderr: 0.0014035535320424861
  headline: true
- name: deviation.phase.n200.ratio_1.q_100
  value: 0.00208816030556902
  stderr: 0.0001772551319290634
  headline: true
- name: deviation.centre_of_mass.n200.ratio_1.q_100
  value: -0.019174355260170972
  stderr: 0.00036610867757420505
  headline: true
- name: deviation.left_over.n200.ratio_1.q_100
  value: 0.007408526882451527
  stderr: 0.0013344772682954914
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_100
  value: -0.006383654256965965
  stderr: 5.5630204356561545e-6
  headline: true
- name: deviation.total.n200.ratio_1.q_200
  value: -0.019206613032678455
  stderr: 0.001336142282291622
- name: deviation.phase.n200.ratio_1.q_200
  value: 0.004812738395193028
  stderr: 0.00021555907639742163
- name: deviation.centre_of_mass.n200.ratio_1.q_200
  value: -0.03120347953188729
  stderr: 0.0008803362521691815
- name: deviation.left_over.n200.ratio_1.q_200
  value: 0.007184128104015808
  stderr: 0.0007235375881082582
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_200
  value: -0.006328913675397452
  stderr: 5.5179893685299046e-6
- name: deviation.total.n200.ratio_1.q_300
  value: -0.028256924452103593
  stderr: 0.0013745068134960084
- name: deviation.phase.n200.ratio_1.q_300
  value: 0.007487813308840963
  stderr: 0.00032917515685327285
- name: deviation.centre_of_mass.n200.ratio_1.q_300
  value: -0.041251408908139386
  stderr: 0.0009427068318782741
- name: deviation.left_over.n200.ratio_1.q_300
  value: 0.00550667114719483
  stderr: 0.0009113019769995125
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_300
  value: -0.006278380028571839
  stderr: 5.967556046079916e-6
- name: model2_before_heating.n200.ratio_5.q_1
  value: 0.32678453249331446
  stderr: 0.00019636078615828745
- name: model2_event_average.n200.ratio_5.q_1
  value: 0.3260579622365151
  stderr: 0.00019557575201862418
- name: model2_peculiar.n200.ratio_5.q_1
  value: 0.329291084849864
  stderr: 0.0001955759508970465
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
  value: 0.4100258162826969
  stderr: 0.00028292185184225553
- name: model2_event_average.n200.ratio_5.q_2
  value: 0.40870217818506216
  stderr: 0.00028224456154129503
- name: model2_peculiar.n200.ratio_5.q_2
  value: 0.4123505173496623
  stderr: 0.0002797155066739566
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
  value: 0.4685272790043195
  stderr: 0.00036974860593266275
- name: model2_event_average.n200.ratio_5.q_3
  value: 0.4666992316167064
  stderr: 0.0003679643666219309
- name: model2_peculiar.n200.ratio_5.q_3
  value: 0.47071770994169154
  stderr: 0.0003634692499927515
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
  value: 0.5434850222778489
  stderr: 0.0005716455015945816
- name: model2_event_average.n200.ratio_5.q_5
  value: 0.5408351006031636
  stderr: 0.0005661912930229947
- name: model2_peculiar.n200.ratio_5.q_5
  value: 0.5454625501017024
  stderr: 0.0005701045913672383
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
  value: 0.6386387844249726
  stderr: 0.0006037661236013633
- name: model2_event_average.n200.ratio_5.q_10
  value: 0.6344474054348335
  stderr: 0.0006012457086344596
- name: model2_peculiar.n200.ratio_5.q_10
  value: 0.6401386103343876
  stderr: 0.000584014472132947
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
  value: 0.7081424180676354
  stderr: 0.0008012009939781418
- name: model2_event_average.n200.ratio_5.q_20
  value: 0.7016024168628794
  stderr: 0.0008007351898922735
- name: model2_peculiar.n200.ratio_5.q_20
  value: 0.7093352056763106
  stderr: 0.0008086955797350546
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
  value: 0.7346672538014388
  stderr: 0.000890419539687497
- name: model2_event_average.n200.ratio_5.q_30
  value: 0.7261503454617989
  stderr: 0.0008887959863279021
- name: model2_peculiar.n200.ratio_5.q_30
  value: 0.7351426863578033
  stderr: 0.0008996350842859993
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
  value: 0.7624284030273129
  stderr: 0.0011817079256557588
- name: model2_event_average.n200.ratio_5.q_50
  value: 0.7501403276956876
  stderr: 0.001157141210714353
- name: model2_peculiar.n200.ratio_5.q_50
  value: 0.7619357720386973
  stderr: 0.0011039229611263842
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
  value: 0.7828924894634469
  stderr: 0.000532533434027777
- name: model2_event_average.n200.ratio_5.q_100
  value: 0.7621484518285511
  stderr: 0.0005616643974235011
- name: model2_peculiar.n200.ratio_5.q_100
  value: 0.7814395233912352
  stderr: 0.0006027496177702298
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
  value: 0.7952768868867129
  stderr: 0.0011778228386496183
- name: model2_event_average.n200.ratio_5.q_200
  value: 0.7602012687907762
  stderr: 0.001099940156570191
- name: model2_peculiar.n200.ratio_5.q_200
  value: 0.7918866591558813
  stderr: 0.0009603225964656997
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
  value: 0.7986440951755703
  stderr: 0.0014526674394807287
- name: model2_event_average.n200.ratio_5.q_300
  value: 0.7526097267618517
  stderr: 0.0012803102118288871
- name: model2_peculiar.n200.ratio_5.q_300
  value: 0.7966364763152972
  stderr: 0.0006400133045973107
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
  value: 0.3261271265656056
  stderr: 0.0002566695899142113
- name: model2_event_average.n2000.ratio_5.q_1
  value: 0.32605492132414554
  stderr: 0.00025661951551691597
- name: model2_peculiar.n2000.ratio_5.q_1
  value: 0.32637972590432596
  stderr: 0.00025582384934683664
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
  value: 0.4080843311442607
  stderr: 0.00024939483388518254
- name: model2_event_average.n2000.ratio_5.q_2
  value: 0.4079528343034813
  stderr: 0.00024929338870436095
- name: model2_peculiar.n2000.ratio_5.q_2
  value: 0.40831532784095964
  stderr: 0.0002451963455268743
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
  value: 0.46585400106454555
  stderr: 0.0004233912246683335
- name: model2_event_average.n2000.ratio_5.q_3
  value: 0.465672490413502
  stderr: 0.0004231680777962599
- name: model2_peculiar.n2000.ratio_5.q_3
  value: 0.4660588143384908
  stderr: 0.00042330476621808307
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
  value: 0.5425942967074939
  stderr: 0.0004586623138813156
- name: model2_event_average.n2000.ratio_5.q_5
  value: 0.5423303117755909
  stderr: 0.00045859975088167944
- name: model2_peculiar.n2000.ratio_5.q_5
  value: 0.542803159504943
  stderr: 0.00046836933163547304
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
  value: 0.6353319549002291
  stderr: 0.0008381923800614123
- name: model2_event_average.n2000.ratio_5.q_10
  value: 0.6349121495695088
  stderr: 0.0008371245495247651
- name: model2_peculiar.n2000.ratio_5.q_10
  value: 0.6354754107042582
  stderr: 0.0008333884206302685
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
  value: 0.7050308988526867
  stderr: 0.0006950743607065064
- name: model2_event_average.n2000.ratio_5.q_20
  value: 0.704373941155666
  stderr: 0.0006940069343663773
- name: model2_peculiar.n2000.ratio_5.q_20
  value: 0.705036560045887
  stderr: 0.0006866009202655623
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
  value: 0.7310303693474118
  stderr: 0.0009558066410401487
- name: model2_event_average.n2000.ratio_5.q_30
  value: 0.7301531196300018
  stderr: 0.0009552685534967844
- name: model2_peculiar.n2000.ratio_5.q_30
  value: 0.7311038452322679
  stderr: 0.0009329690929170876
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
  value: 0.7565943105535861
  stderr: 0.0012471115072077786
- name: model2_event_average.n2000.ratio_5.q_50
  value: 0.7553259723917095
  stderr: 0.0012452250324982246
- name: model2_peculiar.n2000.ratio_5.q_50
  value: 0.7563887341956133
  stderr: 0.0011980945648114997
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
  value: 0.7764361643943192
  stderr: 0.000715143069729596
- name: model2_event_average.n2000.ratio_5.q_100
  value: 0.774206170930941
  stderr: 0.0007205249801081588
- name: model2_peculiar.n2000.ratio_5.q_100
  value: 0.7762717982691977
  stderr: 0.0007186152879942719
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
  value: 0.7874057154314885
  stderr: 0.0005797948897764567
- name: model2_event_average.n2000.ratio_5.q_200
  value: 0.7832629573149873
  stderr: 0.0005724661032458099
- name: model2_peculiar.n2000.ratio_5.q_200
  value: 0.7865446892332683
  stderr: 0.0005340865683169606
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
  value: 0.7926893403296151
  stderr: 0.000789356768633986
- name: model2_event_average.n2000.ratio_5.q_300
  value: 0.7866660474923708
  stderr: 0.0007855237894976595
- name: model2_peculiar.n2000.ratio_5.q_300
  value: 0.7913631892721416
  stderr: 0.0007445192653126081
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
  value: -0.0005923841992384049
  stderr: 0.00019495886161871768
- name: deviation.phase.n200.ratio_5.q_1
  value: -0.0007239333021947236
  stderr: 9.423921379170147e-7
- name: deviation.centre_of_mass.n200.ratio_5.q_1
  value: -0.0032331226133489044
  stderr: 0.000014751522957300816
- name: deviation.left_over.n200.ratio_5.q_1
  value: 0.003364671716305223
  stderr: 0.0001955759508970465
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_1
  value: -0.0034469011703026076
  stderr: 1.1362986225236033e-6
- name: deviation.total.n200.ratio_5.q_2
  value: -0.0006343163322496959
  stderr: 0.0002811176849030545
- name: deviation.phase.n200.ratio_5.q_2
  value: -0.0013180673459259329
  stderr: 1.7792969118252917e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_2
  value: -0.0036483391646001673
  stderr: 0.000021301271051876332
- name: deviation.left_over.n200.ratio_5.q_2
  value: 0.004332090178276404
  stderr: 0.0002797155066739566
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_2
  value: -0.0039174360731825675
  stderr: 1.5740770792055277e-6
- name: deviation.total.n200.ratio_5.q_3
  value: -0.0008945938227287731
  stderr: 0.00036653824516964475
- name: deviation.phase.n200.ratio_5.q_3
  value: -0.001822982273328222
  stderr: 2.4520987924847053e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_3
  value: -0.004018478324985142
  stderr: 0.00002667808100891653
- name: deviation.left_over.n200.ratio_5.q_3
  value: 0.004946866775584591
  stderr: 0.0003634692499927515
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_3
  value: -0.004236144647288331
  stderr: 1.991982017809686e-6
- name: deviation.total.n200.ratio_5.q_5
  value: -0.003456575221414293
  stderr: 0.000563060765704734
- name: deviation.phase.n200.ratio_5.q_5
  value: -0.002637798098748867
  stderr: 4.934522179165687e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_5
  value: -0.0046274494985387715
  stderr: 0.00003339078228913772
- name: deviation.left_over.n200.ratio_5.q_5
  value: 0.0038086723758733454
  stderr: 0.0005701045913672383
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_5
  value: -0.004629736259431971
  stderr: 2.9468035140676476e-6
- name: deviation.total.n200.ratio_5.q_10
  value: -0.004496483031832699
  stderr: 0.0005957136753257974
- name: deviation.phase.n200.ratio_5.q_10
  value: -0.004192083207571473
  stderr: 0.000013015471234438796
- name: deviation.centre_of_mass.n200.ratio_5.q_10
  value: -0.005691204899554103
  stderr: 0.00010205767539047176
- name: deviation.left_over.n200.ratio_5.q_10
  value: 0.0053868050752928776
  stderr: 0.000584014472132947
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_10
  value: -0.005104607897038038
  stderr: 2.9706984098309468e-6
- name: deviation.total.n200.ratio_5.q_20
  value: -0.008298491697304011
  stderr: 0.0007871333787778055
- name: deviation.phase.n200.ratio_5.q_20
  value: -0.006572657863511133
  stderr: 0.000025109449440257095
- name: deviation.centre_of_mass.n200.ratio_5.q_20
  value: -0.007732788813431202
  stderr: 0.00016153298793014333
- name: deviation.left_over.n200.ratio_5.q_20
  value: 0.006006954979638324
  stderr: 0.0008086955797350546
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_20
  value: -0.005430064380506305
  stderr: 3.804931037936222e-6
- name: deviation.total.n200.ratio_5.q_30
  value: -0.013812764373131725
  stderr: 0.0008687453305532193
- name: deviation.phase.n200.ratio_5.q_30
  value: -0.008701663583751018
  stderr: 0.000037303742231120314
- name: deviation.centre_of_mass.n200.ratio_5.q_30
  value: -0.008992340896004425
  stderr: 0.00019782063321477245
- name: deviation.left_over.n200.ratio_5.q_30
  value: 0.003881240106623718
  stderr: 0.0008996350842859993
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_30
  value: -0.005545862838410076
  stderr: 4.161950024194601e-6
- name: deviation.total.n200.ratio_5.q_50
  value: -0.018619851421060596
  stderr: 0.0011378926605068276
- name: deviation.phase.n200.ratio_5.q_50
  value: -0.012816163784846957
  stderr: 0.00004951263471419771
- name: deviation.centre_of_mass.n200.ratio_5.q_50
  value: -0.01179544434300972
  stderr: 0.00030021756361115853
- name: deviation.left_over.n200.ratio_5.q_50
  value: 0.005991756706796081
  stderr: 0.0011039229611263842
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_50
  value: -0.0056573902176049184
  stderr: 5.340377006886578e-6
- name: deviation.total.n200.ratio_5.q_100
  value: -0.03640806077276726
  stderr: 0.0005430444789127133
  headline: true
- name: deviation.phase.n200.ratio_5.q_100
  value: -0.02254110854571878
  stderr: 0.00008768909546858775
  headline: true
- name: deviation.centre_of_mass.n200.ratio_5.q_100
  value: -0.01929107156268417
  stderr: 0.00049814536723568
  headline: true
- name: deviation.left_over.n200.ratio_5.q_100
  value: 0.005424119335635691
  stderr: 0.0006027496177702298
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_100
  value: -0.005712606524451713
  stderr: 2.5731782527730197e-6
  headline: true
- name: deviation.total.n200.ratio_5.q_200
  value: -0.06782783354718624
  stderr: 0.001009708965047804
- name: deviation.phase.n200.ratio_5.q_200
  value: -0.04142453097942289
  stderr: 0.00019779030040427715
- name: deviation.centre_of_mass.n200.ratio_5.q_200
  value: -0.03168539036510509
  stderr: 0.0008011613670684893
- name: deviation.left_over.n200.ratio_5.q_200
  value: 0.005282087797341739
  stderr: 0.0009603225964656997
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_200
  value: -0.005703680471239481
  stderr: 5.045234005348148e-6
- name: deviation.total.n200.ratio_5.q_300
  value: -0.09736282893933668
  stderr: 0.0010744558314374996
- name: deviation.phase.n200.ratio_5.q_300
  value: -0.059751210365470264
  stderr: 0.00034418573451065824
- name: deviation.centre_of_mass.n200.ratio_5.q_300
  value: -0.04402674955344554
  stderr: 0.0011405442910194879
- name: deviation.left_over.n200.ratio_5.q_300
  value: 0.006415130979579131
  stderr: 0.0006400133045973107
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_300
  value: -0.005668778274855124
  stderr: 5.8999201225857216e-6
- name: model2_before_heating.n200.ratio_25.q_1
  value: 0.17903376191491785
  stderr: 0.00011272235354447832
- name: model2_event_average.n200.ratio_25.q_1
  value: 0.1782194028698018
  stderr: 0.00011210245249867517
- name: model2_peculiar.n200.ratio_25.q_1
  value: 0.18048358795784825
  stderr: 0.00011726138054548542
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
  value: 0.27293595752312194
  stderr: 0.00033534168328729893
- name: model2_event_average.n200.ratio_25.q_2
  value: 0.2714101715708148
  stderr: 0.00033398020310870417
- name: model2_peculiar.n200.ratio_25.q_2
  value: 0.2741852028166788
  stderr: 0.0003335877233864222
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
  value: 0.3406693304482906
  stderr: 0.00026990246486640484
- name: model2_event_average.n200.ratio_25.q_3
  value: 0.338521227197392
  stderr: 0.00026867776346569874
- name: model2_peculiar.n200.ratio_25.q_3
  value: 0.3417077457169172
  stderr: 0.0002719502301975434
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
  value: 0.4324582028596011
  stderr: 0.0004660179192528891
- name: model2_event_average.n200.ratio_25.q_5
  value: 0.42924907546878294
  stderr: 0.0004610008724840696
- name: model2_peculiar.n200.ratio_25.q_5
  value: 0.4331114720360876
  stderr: 0.0004617890710544915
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
  value: 0.5481512814386358
  stderr: 0.000590210417514518
- name: model2_event_average.n200.ratio_25.q_10
  value: 0.5429008042209146
  stderr: 0.0005817421625310149
- name: model2_peculiar.n200.ratio_25.q_10
  value: 0.5480565185332599
  stderr: 0.0005732576401467718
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
  value: 0.6373859626355484
  stderr: 0.0006743257945224662
- name: model2_event_average.n200.ratio_25.q_20
  value: 0.6289814261799697
  stderr: 0.0006636460233091082
- name: model2_peculiar.n200.ratio_25.q_20
  value: 0.6359714691334388
  stderr: 0.0006918104342653333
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
  value: 0.6734252307120157
  stderr: 0.0007888229071355807
- name: model2_event_average.n200.ratio_25.q_30
  value: 0.6622936801465565
  stderr: 0.0007608621979753647
- name: model2_peculiar.n200.ratio_25.q_30
  value: 0.6710059271124037
  stderr: 0.0007098754444421653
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
  value: 0.7096417470725772
  stderr: 0.00092962040001223
- name: model2_event_average.n200.ratio_25.q_50
  value: 0.6934399956902203
  stderr: 0.0008871937400340222
- name: model2_peculiar.n200.ratio_25.q_50
  value: 0.7050690880533332
  stderr: 0.0007803789290338837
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
  value: 0.7409198742962613
  stderr: 0.0007763946118422972
- name: model2_event_average.n200.ratio_25.q_100
  value: 0.7133694864633923
  stderr: 0.00074591257578516
- name: model2_peculiar.n200.ratio_25.q_100
  value: 0.7320766553323909
  stderr: 0.0008633255557425768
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
  value: 0.7624375541321756
  stderr: 0.0008180167289006374
- name: model2_event_average.n200.ratio_25.q_200
  value: 0.7152002155696637
  stderr: 0.0007133047345276988
- name: model2_peculiar.n200.ratio_25.q_200
  value: 0.7464271929738665
  stderr: 0.0006249687464911453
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
  value: 0.7687879340665753
  stderr: 0.0016905319226538822
- name: model2_event_average.n200.ratio_25.q_300
  value: 0.7067893816313036
  stderr: 0.0013547568964903634
- name: model2_peculiar.n200.ratio_25.q_300
  value: 0.7502496045749819
  stderr: 0.0005087547975270657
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
  value: 0.17803211021969514
  stderr: 0.00018445184626017985
- name: model2_event_average.n2000.ratio_25.q_1
  value: 0.17795120484629343
  stderr: 0.0001843732348253195
- name: model2_peculiar.n2000.ratio_25.q_1
  value: 0.17816998079696883
  stderr: 0.00018427440560557035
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
  value: 0.2716202251258327
  stderr: 0.00017527025044236012
- name: model2_event_average.n2000.ratio_25.q_2
  value: 0.27146856111689266
  stderr: 0.0001751780565430974
- name: model2_peculiar.n2000.ratio_25.q_2
  value: 0.27174820844756137
  stderr: 0.0001726237245664765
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
  value: 0.3381474918200114
  stderr: 0.0004505853819445526
- name: model2_event_average.n2000.ratio_25.q_3
  value: 0.33793441826455967
  stderr: 0.0004503514995237081
- name: model2_peculiar.n2000.ratio_25.q_3
  value: 0.3382468971048839
  stderr: 0.00045387519708513767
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
  value: 0.4296841100677866
  stderr: 0.0003323881214292487
- name: model2_event_average.n2000.ratio_25.q_5
  value: 0.4293638396230836
  stderr: 0.0003319467765516923
- name: model2_peculiar.n2000.ratio_25.q_5
  value: 0.4297152205518926
  stderr: 0.000335456167612362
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
  value: 0.5437358406094936
  stderr: 0.0007063150423459246
- name: model2_event_average.n2000.ratio_25.q_10
  value: 0.5432117454281614
  stderr: 0.0007054240902772377
- name: model2_peculiar.n2000.ratio_25.q_10
  value: 0.5437183789408438
  stderr: 0.000710403918258938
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
  value: 0.6316732595361315
  stderr: 0.0005932727291653774
- name: model2_event_average.n2000.ratio_25.q_20
  value: 0.6308232756960317
  stderr: 0.0005903237113861197
- name: model2_peculiar.n2000.ratio_25.q_20
  value: 0.6314720366995535
  stderr: 0.0005854827527945314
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
  value: 0.6686068185287538
  stderr: 0.0005721218861504982
- name: model2_event_average.n2000.ratio_25.q_30
  value: 0.667473221816709
  stderr: 0.0005717628232452273
- name: model2_peculiar.n2000.ratio_25.q_30
  value: 0.6682785687802951
  stderr: 0.0005699923828473399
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
  value: 0.6997862176326904
  stderr: 0.0006513039956031343
- name: model2_event_average.n2000.ratio_25.q_50
  value: 0.6981123711984084
  stderr: 0.0006494645695765337
- name: model2_peculiar.n2000.ratio_25.q_50
  value: 0.6992619204260849
  stderr: 0.0006536049573245397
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
  value: 0.7277692930435903
  stderr: 0.0007051092383214472
- name: model2_event_average.n2000.ratio_25.q_100
  value: 0.7247906733587567
  stderr: 0.0007014006634814087
- name: model2_peculiar.n2000.ratio_25.q_100
  value: 0.7267212725269203
  stderr: 0.0007460237280923973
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
  value: 0.7426122371411603
  stderr: 0.0005320220423135567
- name: model2_event_average.n2000.ratio_25.q_200
  value: 0.7371459149659253
  stderr: 0.0005254835320439387
- name: model2_peculiar.n2000.ratio_25.q_200
  value: 0.7404129236940099
  stderr: 0.0005762098863915059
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
  value: 0.7475930650390071
  stderr: 0.0006930668779965306
- name: model2_event_average.n2000.ratio_25.q_300
  value: 0.7396088757790558
  stderr: 0.000671169742176603
- name: model2_peculiar.n2000.ratio_25.q_300
  value: 0.7449472984093671
  stderr: 0.0005066358847273082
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
  value: -0.0005402956519749424
  stderr: 0.00011164395659339975
- name: deviation.phase.n200.ratio_25.q_1
  value: -0.0008111413295823211
  stderr: 6.485900276082691e-7
- name: deviation.centre_of_mass.n200.ratio_25.q_1
  value: -0.002264185088046433
  stderr: 0.00001066353196428269
- name: deviation.left_over.n200.ratio_25.q_1
  value: 0.002535030765653812
  stderr: 0.00011726138054548542
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_1
  value: -0.002557132184635047
  stderr: 6.980687763204622e-7
- name: deviation.total.n200.ratio_25.q_2
  value: -0.0013422113883642117
  stderr: 0.00033273260690013163
- name: deviation.phase.n200.ratio_25.q_2
  value: -0.0015186306794012783
  stderr: 1.8303532266742323e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_2
  value: -0.002775031245863979
  stderr: 0.000019097739586391648
- name: deviation.left_over.n200.ratio_25.q_2
  value: 0.0029514505369010458
  stderr: 0.0003335877233864222
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_2
  value: -0.0031251853228936866
  stderr: 1.9919065255931037e-6
- name: deviation.total.n200.ratio_25.q_3
  value: -0.002145724884619893
  stderr: 0.00026789706842571893
- name: deviation.phase.n200.ratio_25.q_3
  value: -0.00214266564621457
  stderr: 2.1980258535717977e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_3
  value: -0.003186518519525172
  stderr: 0.000019992599246390706
- name: deviation.left_over.n200.ratio_25.q_3
  value: 0.003183459281119849
  stderr: 0.0002719502301975434
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_3
  value: -0.003519093942895124
  stderr: 1.551579617523466e-6
- name: deviation.total.n200.ratio_25.q_5
  value: -0.003060870584241815
  stderr: 0.00045731683766849835
- name: deviation.phase.n200.ratio_25.q_5
  value: -0.0031984728624082637
  stderr: 4.5148819538147955e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_5
  value: -0.003862396567304638
  stderr: 0.000025001164930853968
- name: deviation.left_over.n200.ratio_25.q_5
  value: 0.003999998845471087
  stderr: 0.0004617890710544915
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_5
  value: -0.004031431003405805
  stderr: 2.5442989623140135e-6
- name: deviation.total.n200.ratio_25.q_10
  value: -0.006123633871467304
  stderr: 0.0005761977862652975
- name: deviation.phase.n200.ratio_25.q_10
  value: -0.0052632183930722
  stderr: 8.608508106004468e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_10
  value: -0.005155714312345294
  stderr: 0.00006610664896263787
- name: deviation.left_over.n200.ratio_25.q_10
  value: 0.00429529883395019
  stderr: 0.0005732576401467718
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_10
  value: -0.0046404814248794946
  stderr: 3.0243538801227145e-6
- name: deviation.total.n200.ratio_25.q_20
  value: -0.010271963295820807
  stderr: 0.00064862466149389
- name: deviation.phase.n200.ratio_25.q_20
  value: -0.008454151739390348
  stderr: 0.000024794969867831795
- name: deviation.centre_of_mass.n200.ratio_25.q_20
  value: -0.006990042953469167
  stderr: 0.00012432128366888636
- name: deviation.left_over.n200.ratio_25.q_20
  value: 0.005172231397038707
  stderr: 0.0006918104342653333
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_20
  value: -0.005077558935376758
  stderr: 3.2892290346083122e-6
- name: deviation.total.n200.ratio_25.q_30
  value: -0.01593121164028899
  stderr: 0.0007524500807896878
- name: deviation.phase.n200.ratio_25.q_30
  value: -0.011320930800530093
  stderr: 0.000032749001665203776
- name: deviation.centre_of_mass.n200.ratio_25.q_30
  value: -0.008712246965847159
  stderr: 0.00016991171841344795
- name: deviation.left_over.n200.ratio_25.q_30
  value: 0.004101966126088263
  stderr: 0.0007098754444421653
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_30
  value: -0.005241101819536298
  stderr: 3.699680320856535e-6
- name: deviation.total.n200.ratio_25.q_50
  value: -0.022410607447633013
  stderr: 0.0008597495684721386
- name: deviation.phase.n200.ratio_25.q_50
  value: -0.016722301428867326
  stderr: 0.0000617589000153721
- name: deviation.centre_of_mass.n200.ratio_25.q_50
  value: -0.011629092363112936
  stderr: 0.0002867996128211241
- name: deviation.left_over.n200.ratio_25.q_50
  value: 0.005940786344347249
  stderr: 0.0007803789290338837
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_50
  value: -0.005391184416257522
  stderr: 4.236154504357004e-6
- name: deviation.total.n200.ratio_25.q_100
  value: -0.04196390823187046
  stderr: 0.0006840060103632924
  headline: true
- name: deviation.phase.n200.ratio_25.q_100
  value: -0.029775629646409785
  stderr: 0.0001124596346764754
  headline: true
- name: deviation.centre_of_mass.n200.ratio_25.q_100
  value: -0.01870716886899859
  stderr: 0.0004923418637578634
  headline: true
- name: deviation.left_over.n200.ratio_25.q_100
  value: 0.006518890283537915
  stderr: 0.0008633255557425768
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_100
  value: -0.005485784179192987
  stderr: 3.519712553373247e-6
  headline: true
- name: deviation.total.n200.ratio_25.q_200
  value: -0.07926744165569488
  stderr: 0.0005994394991920504
- name: deviation.phase.n200.ratio_25.q_200
  value: -0.05488408078379592
  stderr: 0.00017119253389922095
- name: deviation.centre_of_mass.n200.ratio_25.q_200
  value: -0.03122697740420277
  stderr: 0.0008151430742586327
- name: deviation.left_over.n200.ratio_25.q_200
  value: 0.006843616532303809
  stderr: 0.0006249687464911453
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_200
  value: -0.005494418060872586
  stderr: 3.3621704158637836e-6
- name: deviation.total.n200.ratio_25.q_300
  value: -0.11692723001446159
  stderr: 0.0010602053186322075
- name: deviation.phase.n200.ratio_25.q_300
  value: -0.07932935401366459
  stderr: 0.00032690038588678415
- name: deviation.centre_of_mass.n200.ratio_25.q_300
  value: -0.04346022294367835
  stderr: 0.0011813376913011088
- name: deviation.left_over.n200.ratio_25.q_300
  value: 0.005862346942881347
  stderr: 0.0005087547975270657
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_300
  value: -0.005454673907777763
  stderr: 6.4177444238223134e-6
- name: model2_heatings.h_1.ratio_1.q_100
  value: 0.9168583896331878
  stderr: 0.0008111126543639635
- name: model2_heatings.h_2.ratio_1.q_100
  value: 0.9182756014969551
  stderr: 0.0011731353558834218
- name: model2_heatings.h_10.ratio_1.q_100
  value: 0.928126586572077
  stderr: 0.0012033602405657452
- name: model2_heatings_diff.h_1_minus_h_2.ratio_1
  value: -0.0014172118637673092
  stderr: 0.001426236411431526
- name: model2_heatings_diff.h_1_minus_h_10.ratio_1
  value: -0.011268196938889252
  stderr: 0.001451199368330831
- name: model2_heatings_diff.h_2_minus_h_10.ratio_1
  value: -0.009850985075121943
  stderr: 0.0016805720549259917
- name: model2_heatings.h_1.ratio_5.q_100
  value: 0.7505444118482749
  stderr: 0.001164296727945086
- name: model2_heatings.h_2.ratio_5.q_100
  value: 0.7404475948152209
  stderr: 0.000715355697778281
- name: model2_heatings.h_10.ratio_5.q_100
  value: 0.6419265969699819
  stderr: 0.0005769165417449147
- name: model2_heatings_diff.h_1_minus_h_2.ratio_5
  value: 0.010096817033053984
  stderr: 0.0013664994127505087
- name: model2_heatings_diff.h_1_minus_h_10.ratio_5
  value: 0.10861781487829303
  stderr: 0.0012993919989143174
- name: model2_heatings_diff.h_2_minus_h_10.ratio_5
  value: 0.09852099784523904
  stderr: 0.0009190029763187729
- name: model2_heatings.h_1.ratio_25.q_100
  value: 0.6981887233512167
  stderr: 0.0008029414944124495
- name: model2_heatings.h_2.ratio_25.q_100
  value: 0.6829280318411696
  stderr: 0.0007394765415059298
- name: model2_heatings.h_10.ratio_25.q_100
  value: 0.5557323196529905
  stderr: 0.0006126416858432523
- name: model2_heatings_diff.h_1_minus_h_2.ratio_25
  value: 0.015260691510047164
  stderr: 0.001091577115410024
- name: model2_heatings_diff.h_1_minus_h_10.ratio_25
  value: 0.1424564036982262
  stderr: 0.0010099727118502559
- name: model2_heatings_diff.h_2_minus_h_10.ratio_25
  value: 0.12719571218817904
  stderr: 0.0009602892224066838
