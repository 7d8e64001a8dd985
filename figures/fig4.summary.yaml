target: fig4
quality: paper
seed: 20071023
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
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
  value: 0.9792806177131709
  stderr: 0.0005520392566035352
- name: model2.n200.ratio_1.q_2
  value: 0.9673696057939921
  stderr: 0.0005578170508391027
- name: model2.n200.ratio_1.q_3
  value: 0.9604096852436332
  stderr: 0.0008061656806894672
- name: model2.n200.ratio_1.q_5
  value: 0.9495770431847649
  stderr: 0.000709849161634976
- name: model2.n200.ratio_1.q_10
  value: 0.9411973823174474
  stderr: 0.0007093716973318471
  headline: true
- name: model2.n200.ratio_1.q_20
  value: 0.9330731991357001
  stderr: 0.0010920253783345266
- name: model2.n200.ratio_1.q_30
  value: 0.9297092731927915
  stderr: 0.001074808160730658
- name: model2.n200.ratio_1.q_50
  value: 0.9242867558075399
  stderr: 0.0013573718068596898
- name: model2.n200.ratio_1.q_100
  value: 0.9165579432474609
  stderr: 0.0013867179617992808
  headline: true
- name: model2.n200.ratio_1.q_200
  value: 0.906834755829551
  stderr: 0.0009643668389490506
- name: model2.n200.ratio_1.q_300
  value: 0.8957617522552067
  stderr: 0.0013757205526204275
- name: model2.n2000.ratio_1.q_1
  value: 0.9782078105711793
  stderr: 0.0005010295120454444
- name: model2.n2000.ratio_1.q_2
  value: 0.9673692399803671
  stderr: 0.0008984675978752642
- name: model2.n2000.ratio_1.q_3
  value: 0.9600648194609069
  stderr: 0.0004797444718846172
- name: model2.n2000.ratio_1.q_5
  value: 0.9516171227256265
  stderr: 0.0009126466787768332
- name: model2.n2000.ratio_1.q_10
  value: 0.9395039897277477
  stderr: 0.0007953915970216534
  headline: true
- name: model2.n2000.ratio_1.q_20
  value: 0.9354052127848287
  stderr: 0.0014238157706810454
- name: model2.n2000.ratio_1.q_30
  value: 0.931485235831029
  stderr: 0.0011247474225607292
- name: model2.n2000.ratio_1.q_50
  value: 0.9279654810055832
  stderr: 0.00115109617353665
- name: model2.n2000.ratio_1.q_100
  value: 0.9243067209996171
  stderr: 0.0010640583991454531
  headline: true
- name: model2.n2000.ratio_1.q_200
  value: 0.9242493797386505
  stderr: 0.0009136182962775981
- name: model2.n2000.ratio_1.q_300
  value: 0.9239760513429465
  stderr: 0.0006827893942818918
- name: model3.gamma.ratio_1.q_1
  value: 0.9718906410000178
  stderr: 0.0
- name: closure.gamma.ratio_1.q_1
  value: 0.9786309971805885
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_1
  value: 0.0073899767131531124
  stderr: 0.0005520392566035352
- name: model3.gamma.ratio_1.q_2
  value: 0.959230213520063
  stderr: 0.0
- name: closure.gamma.ratio_1.q_2
  value: 0.966824169325249
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_2
  value: 0.008139392273929125
  stderr: 0.0005578170508391027
- name: model3.gamma.ratio_1.q_3
  value: 0.9520280389188366
  stderr: 0.0
- name: closure.gamma.ratio_1.q_3
  value: 0.9593346861682246
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_3
  value: 0.008381646324796654
  stderr: 0.0008061656806894672
- name: model3.gamma.ratio_1.q_5
  value: 0.9441326555138971
  stderr: 0.0
- name: closure.gamma.ratio_1.q_5
  value: 0.9503717830586925
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_5
  value: 0.005444387670867745
  stderr: 0.000709849161634976
- name: model3.gamma.ratio_1.q_10
  value: 0.9362654201652643
  stderr: 0.0
- name: closure.gamma.ratio_1.q_10
  value: 0.9405432960842635
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_10
  value: 0.004931962152183167
  stderr: 0.0007093716973318471
- name: model3.gamma.ratio_1.q_20
  value: 0.9314379701613075
  stderr: 0.0
- name: closure.gamma.ratio_1.q_20
  value: 0.9340087678950133
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_20
  value: 0.0016352289743926107
  stderr: 0.0010920253783345266
- name: model3.gamma.ratio_1.q_30
  value: 0.9296621017173998
  stderr: 0.0
- name: closure.gamma.ratio_1.q_30
  value: 0.9314992669086363
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_30
  value: 0.00004717147539168298
  stderr: 0.001074808160730658
- name: model3.gamma.ratio_1.q_50
  value: 0.9281737684417461
  stderr: 0.0
- name: closure.gamma.ratio_1.q_50
  value: 0.9293499339780102
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_50
  value: -0.0038870126342062106
  stderr: 0.0013573718068596898
- name: model3.gamma.ratio_1.q_100
  value: 0.927015517666031
  stderr: 0.0
- name: closure.gamma.ratio_1.q_100
  value: 0.9276472872195619
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_100
  value: -0.010457574418570093
  stderr: 0.0013867179617992808
- name: model3.gamma.ratio_1.q_200
  value: 0.9264222701797659
  stderr: 0.0
- name: closure.gamma.ratio_1.q_200
  value: 0.9267648135014389
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_200
  value: -0.019587514350214885
  stderr: 0.0009643668389490506
- name: model3.gamma.ratio_1.q_300
  value: 0.9262223720144511
  stderr: 0.0
- name: closure.gamma.ratio_1.q_300
  value: 0.9264658523420527
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_300
  value: -0.03046061975924441
  stderr: 0.0013757205526204275
- name: model3_monte_carlo.gamma.ratio_1.q_1
  value: 0.9719095940564366
  stderr: 0.00006527054832882964
- name: model3_monte_carlo.gamma.ratio_1.q_10
  value: 0.9365676594857547
  stderr: 0.0002868840973509962
- name: model3_monte_carlo.gamma.ratio_1.q_100
  value: 0.9266866452805759
  stderr: 0.0013122483826114636
- name: model2.n200.ratio_5.q_1
  value: 0.3252872253116196
  stderr: 0.0001413813612119819
- name: model2.n200.ratio_5.q_2
  value: 0.4076786301620003
  stderr: 0.0003197859688236278
- name: model2.n200.ratio_5.q_3
  value: 0.4642836175944551
  stderr: 0.0004083855705340443
- name: model2.n200.ratio_5.q_5
  value: 0.5394558302654265
  stderr: 0.000493966573035205
- name: model2.n200.ratio_5.q_10
  value: 0.6294676970370092
  stderr: 0.000616506322481142
  headline: true
- name: model2.n200.ratio_5.q_20
  value: 0.6931230643793058
  stderr: 0.0007945721631068091
- name: model2.n200.ratio_5.q_30
  value: 0.7177404346885858
  stderr: 0.0006362529450482069
- name: model2.n200.ratio_5.q_50
  value: 0.7362072844401762
  stderr: 0.0010854064786181253
- name: model2.n200.ratio_5.q_100
  value: 0.7411557966010923
  stderr: 0.0010228229531750413
  headline: true
- name: model2.n200.ratio_5.q_200
  value: 0.7197668898368823
  stderr: 0.0007127422464701219
- name: model2.n200.ratio_5.q_300
  value: 0.6897733485254149
  stderr: 0.0008352429836065337
- name: model2.n2000.ratio_5.q_1
  value: 0.32628442191235346
  stderr: 0.00022494966645750326
- name: model2.n2000.ratio_5.q_2
  value: 0.40808023982935776
  stderr: 0.00029531592501005904
- name: model2.n2000.ratio_5.q_3
  value: 0.46589719385337813
  stderr: 0.00038083712026057366
- name: model2.n2000.ratio_5.q_5
  value: 0.5407276488773303
  stderr: 0.0004157386846896543
- name: model2.n2000.ratio_5.q_10
  value: 0.6347520677359485
  stderr: 0.0004586919415381906
  headline: true
- name: model2.n2000.ratio_5.q_20
  value: 0.702110419364131
  stderr: 0.0006523375308266717
- name: model2.n2000.ratio_5.q_30
  value: 0.728523761614133
  stderr: 0.0009308519355416913
- name: model2.n2000.ratio_5.q_50
  value: 0.7534044207483077
  stderr: 0.0009657968198209065
- name: model2.n2000.ratio_5.q_100
  value: 0.7731002325485388
  stderr: 0.0009308343691837567
  headline: true
- name: model2.n2000.ratio_5.q_200
  value: 0.7788845741121838
  stderr: 0.000509124505625354
- name: model2.n2000.ratio_5.q_300
  value: 0.7802725177388224
  stderr: 0.0006859780106580552
- name: model3.gamma.ratio_5.q_1
  value: 0.37153867836300714
  stderr: 0.0
- name: closure.gamma.ratio_5.q_1
  value: 0.3259264131335588
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_1
  value: -0.04625145305138756
  stderr: 0.0001413813612119819
- name: model3.gamma.ratio_5.q_2
  value: 0.46661103914749547
  stderr: 0.0
- name: closure.gamma.ratio_5.q_2
  value: 0.4080184271713859
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_2
  value: -0.05893240898549518
  stderr: 0.0003197859688236278
- name: model3.gamma.ratio_5.q_3
  value: 0.5270274926787654
  stderr: 0.0
- name: closure.gamma.ratio_5.q_3
  value: 0.46577084316610695
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_3
  value: -0.06274387508431029
  stderr: 0.0004083855705340443
- name: model3.gamma.ratio_5.q_5
  value: 0.5994410295804512
  stderr: 0.0
- name: closure.gamma.ratio_5.q_5
  value: 0.5416538777258291
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_5
  value: -0.05998519931502466
  stderr: 0.000493966573035205
- name: model3.gamma.ratio_5.q_10
  value: 0.6789875054351935
  stderr: 0.0
- name: closure.gamma.ratio_5.q_10
  value: 0.6347518052590947
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_10
  value: -0.04951980839818426
  stderr: 0.000616506322481142
- name: model3.gamma.ratio_5.q_20
  value: 0.731955506629717
  stderr: 0.0
- name: closure.gamma.ratio_5.q_20
  value: 0.7033282506966723
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_20
  value: -0.03883244225041116
  stderr: 0.0007945721631068091
- name: model3.gamma.ratio_5.q_30
  value: 0.7523144167286744
  stderr: 0.0
- name: closure.gamma.ratio_5.q_30
  value: 0.7312614462511796
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_30
  value: -0.03457398204008855
  stderr: 0.0006362529450482069
- name: model3.gamma.ratio_5.q_50
  value: 0.7697589916132442
  stderr: 0.0
- name: closure.gamma.ratio_5.q_50
  value: 0.7559440153319013
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_50
  value: -0.03355170717306799
  stderr: 0.0010854064786181253
- name: model3.gamma.ratio_5.q_100
  value: 0.7835831277368418
  stderr: 0.0
- name: closure.gamma.ratio_5.q_100
  value: 0.7760154040555995
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_100
  value: -0.04242733113574948
  stderr: 0.0010228229531750413
- name: model3.gamma.ratio_5.q_200
  value: 0.7907498477273898
  stderr: 0.0
- name: closure.gamma.ratio_5.q_200
  value: 0.7866045713585396
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_200
  value: -0.07098295789050746
  stderr: 0.0007127422464701219
- name: model3.gamma.ratio_5.q_300
  value: 0.7931780312786656
  stderr: 0.0
- name: closure.gamma.ratio_5.q_300
  value: 0.7902213453357181
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_300
  value: -0.10340468275325065
  stderr: 0.0008352429836065337
- name: model3_monte_carlo.gamma.ratio_5.q_1
  value: 0.371500974347546
  stderr: 0.00020325431438297028
- name: model3_monte_carlo.gamma.ratio_5.q_10
  value: 0.6790763736193275
  stderr: 0.000358380280798492
- name: model3_monte_carlo.gamma.ratio_5.q_100
  value: 0.7837467541381797
  stderr: 0.000946993557466293
- name: model2.n200.ratio_25.q_1
  value: 0.17751766243094858
  stderr: 0.00014145634226184984
- name: model2.n200.ratio_25.q_2
  value: 0.27001993497655896
  stderr: 0.000261260089406367
- name: model2.n200.ratio_25.q_3
  value: 0.3364468853676635
  stderr: 0.0002885717701253794
- name: model2.n200.ratio_25.q_5
  value: 0.42634484476951456
  stderr: 0.00046205298710317113
- name: model2.n200.ratio_25.q_10
  value: 0.5380760626334826
  stderr: 0.0006324286437636048
  headline: true
- name: model2.n200.ratio_25.q_20
  value: 0.6203641497780537
  stderr: 0.0009140213191492468
- name: model2.n200.ratio_25.q_30
  value: 0.6517443568232919
  stderr: 0.0009898540176567017
- name: model2.n200.ratio_25.q_50
  value: 0.6757638334316897
  stderr: 0.0006993839704086334
- name: model2.n200.ratio_25.q_100
  value: 0.6822294912988132
  stderr: 0.0008516533387356115
  headline: true
- name: model2.n200.ratio_25.q_200
  value: 0.6599217289478346
  stderr: 0.0007002425471061807
- name: model2.n200.ratio_25.q_300
  value: 0.627439915968875
  stderr: 0.0008574295127149577
- name: model2.n2000.ratio_25.q_1
  value: 0.17808967046419946
  stderr: 0.00016077283005946525
- name: model2.n2000.ratio_25.q_2
  value: 0.27118095437752143
  stderr: 0.00021536511546191148
- name: model2.n2000.ratio_25.q_3
  value: 0.33833429869414267
  stderr: 0.00028487602484365604
- name: model2.n2000.ratio_25.q_5
  value: 0.42841107507118736
  stderr: 0.00046284129623018326
- name: model2.n2000.ratio_25.q_10
  value: 0.5426367471819954
  stderr: 0.0004518783523335536
  headline: true
- name: model2.n2000.ratio_25.q_20
  value: 0.6285792935308199
  stderr: 0.0008802718425771008
- name: model2.n2000.ratio_25.q_30
  value: 0.6656716472647833
  stderr: 0.0006840492174452729
- name: model2.n2000.ratio_25.q_50
  value: 0.6962907180461746
  stderr: 0.0009242514044502588
- name: model2.n2000.ratio_25.q_100
  value: 0.7208720374611141
  stderr: 0.0007098976095831056
  headline: true
- name: model2.n2000.ratio_25.q_200
  value: 0.7310451449222889
  stderr: 0.0007311741704794562
- name: model2.n2000.ratio_25.q_300
  value: 0.733414511408407
  stderr: 0.0006245897541245127
- name: model3.gamma.ratio_25.q_1
  value: 0.22944302861224067
  stderr: 0.0
- name: closure.gamma.ratio_25.q_1
  value: 0.17794855719219443
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_1
  value: -0.05192536618129209
  stderr: 0.00014145634226184984
- name: model3.gamma.ratio_25.q_2
  value: 0.33951364446907545
  stderr: 0.0
- name: closure.gamma.ratio_25.q_2
  value: 0.27123375227977775
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_2
  value: -0.06949370949251649
  stderr: 0.000261260089406367
- name: model3.gamma.ratio_25.q_3
  value: 0.41145481623985175
  stderr: 0.0
- name: closure.gamma.ratio_25.q_3
  value: 0.33852428643579735
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_3
  value: -0.07500793087218827
  stderr: 0.0002885717701253794
- name: model3.gamma.ratio_25.q_5
  value: 0.49980931004417034
  stderr: 0.0
- name: closure.gamma.ratio_25.q_5
  value: 0.4291114731906165
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_5
  value: -0.07346446527465578
  stderr: 0.00046205298710317113
- name: model3.gamma.ratio_25.q_10
  value: 0.5996479986247183
  stderr: 0.0
- name: closure.gamma.ratio_25.q_10
  value: 0.5437612196993097
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_10
  value: -0.06157193599123567
  stderr: 0.0006324286437636048
- name: model3.gamma.ratio_25.q_20
  value: 0.6678059518776752
  stderr: 0.0
- name: closure.gamma.ratio_25.q_20
  value: 0.6307992377364001
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_20
  value: -0.047441802099621566
  stderr: 0.0009140213191492468
- name: model3.gamma.ratio_25.q_30
  value: 0.6943706026679037
  stderr: 0.0
- name: closure.gamma.ratio_25.q_30
  value: 0.6669039609863154
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_30
  value: -0.04262624584461183
  stderr: 0.0009898540176567017
- name: model3.gamma.ratio_25.q_50
  value: 0.7172976560482027
  stderr: 0.0
- name: closure.gamma.ratio_25.q_50
  value: 0.699128301708986
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_50
  value: -0.04153382261651306
  stderr: 0.0006993839704086334
- name: model3.gamma.ratio_25.q_100
  value: 0.7355757176821446
  stderr: 0.0
- name: closure.gamma.ratio_25.q_100
  value: 0.7255577650488529
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_100
  value: -0.05334622638333142
  stderr: 0.0008516533387356115
- name: model3.gamma.ratio_25.q_200
  value: 0.7450897577309938
  stderr: 0.0
- name: closure.gamma.ratio_25.q_200
  value: 0.7395835764415627
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_200
  value: -0.08516802878315921
  stderr: 0.0007002425471061807
- name: model3.gamma.ratio_25.q_300
  value: 0.7483192059523197
  stderr: 0.0
- name: closure.gamma.ratio_25.q_300
  value: 0.7443872576321006
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_300
  value: -0.12087928998344466
  stderr: 0.0008574295127149577
- name: model3_monte_carlo.gamma.ratio_25.q_1
  value: 0.22904510913554835
  stderr: 0.0001643776139612613
- name: model3_monte_carlo.gamma.ratio_25.q_10
  value: 0.5995714290444902
  stderr: 0.0005368806615647463
- name: model3_monte_carlo.gamma.ratio_25.q_100
  value: 0.7357955183230128
  stderr: 0.0015848445404542937
- name: model2_before_heating.n200.ratio_1.q_1
  value: 0.9790617029021991
  stderr: 0.0005513259484117951
- name: model2_event_average.n200.ratio_1.q_1
  value: 0.9791730220984574
  stderr: 0.0005515306849313893
- name: model2_peculiar.n200.ratio_1.q_1
  value: 0.9857905686166487
  stderr: 0.0005705195394133856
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
  value: 0.9670091901482439
  stderr: 0.0005585398107537865
- name: model2_event_average.n200.ratio_1.q_2
  value: 0.967189326502087
  stderr: 0.0005586707345844839
- name: model2_peculiar.n200.ratio_1.q_2
  value: 0.9739407603162729
  stderr: 0.0005592569064136354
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
  value: 0.9599440527742864
  stderr: 0.0008039044512487249
- name: model2_event_average.n200.ratio_1.q_3
  value: 0.9601818709061413
  stderr: 0.0008051192245943853
- name: model2_peculiar.n200.ratio_1.q_3
  value: 0.9668107889827202
  stderr: 0.0008060192203374503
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
  value: 0.9489463358903004
  stderr: 0.0007133150052308464
- name: model2_event_average.n200.ratio_1.q_5
  value: 0.9492580204050379
  stderr: 0.0007112588992078592
- name: model2_peculiar.n200.ratio_1.q_5
  value: 0.9561655907624327
  stderr: 0.0007262640623274317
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
  value: 0.9403314992073784
  stderr: 0.0007081255779301606
- name: model2_event_average.n200.ratio_1.q_10
  value: 0.9407576492702813
  stderr: 0.0007078164525104486
- name: model2_peculiar.n200.ratio_1.q_10
  value: 0.9482044367752114
  stderr: 0.0006836934668394974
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
  value: 0.9318944050813446
  stderr: 0.0010769038593766815
- name: model2_event_average.n200.ratio_1.q_20
  value: 0.932487409881134
  stderr: 0.0010911906378363318
- name: model2_peculiar.n200.ratio_1.q_20
  value: 0.9410898356549081
  stderr: 0.0011365573137078167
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
  value: 0.9280799018952429
  stderr: 0.001047919360600392
- name: model2_event_average.n200.ratio_1.q_30
  value: 0.9289583528820635
  stderr: 0.0010447174650422472
- name: model2_peculiar.n200.ratio_1.q_30
  value: 0.9388652641228735
  stderr: 0.0010852749845148728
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
  value: 0.9219408703190429
  stderr: 0.0013915970899688068
- name: model2_event_average.n200.ratio_1.q_50
  value: 0.9231417828537187
  stderr: 0.0013518428489080704
- name: model2_peculiar.n200.ratio_1.q_50
  value: 0.9355670431663783
  stderr: 0.0013005651173576462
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
  value: 0.912346940661571
  stderr: 0.0013628362909133896
- name: model2_event_average.n200.ratio_1.q_100
  value: 0.9144057409812727
  stderr: 0.0013257658854251425
- name: model2_peculiar.n200.ratio_1.q_100
  value: 0.9332436773166982
  stderr: 0.0011434297364614377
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
  value: 0.8973079464471112
  stderr: 0.0007685262487146101
- name: model2_event_average.n200.ratio_1.q_200
  value: 0.9015451076265542
  stderr: 0.0008876115467292415
- name: model2_peculiar.n200.ratio_1.q_200
  value: 0.9335117894851191
  stderr: 0.0009012518576970788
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
  value: 0.8818196839811867
  stderr: 0.0011916400879933868
- name: model2_event_average.n200.ratio_1.q_300
  value: 0.8884935670237286
  stderr: 0.0012617745896228935
- name: model2_peculiar.n200.ratio_1.q_300
  value: 0.9315696067426695
  stderr: 0.0007462291101826994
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
  value: 0.9781860376440601
  stderr: 0.0005009092469293884
- name: model2_event_average.n2000.ratio_1.q_1
  value: 0.978196941457787
  stderr: 0.0005009341899348418
- name: model2_peculiar.n2000.ratio_1.q_1
  value: 0.9788599865210761
  stderr: 0.0005055251984184741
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
  value: 0.9673331895674044
  stderr: 0.0008984192953618879
- name: model2_event_average.n2000.ratio_1.q_2
  value: 0.9673510929766262
  stderr: 0.0008985013795625937
- name: model2_peculiar.n2000.ratio_1.q_2
  value: 0.9680355862073995
  stderr: 0.0008978223851982906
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
  value: 0.9600174819539524
  stderr: 0.0004792925695082477
- name: model2_event_average.n2000.ratio_1.q_3
  value: 0.9600409229058311
  stderr: 0.00047955422378833355
- name: model2_peculiar.n2000.ratio_1.q_3
  value: 0.9607545135916732
  stderr: 0.00047528715146689715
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
  value: 0.9515541127475259
  stderr: 0.0009133463498767519
- name: model2_event_average.n2000.ratio_1.q_5
  value: 0.951585497345515
  stderr: 0.0009129954601275645
- name: model2_peculiar.n2000.ratio_1.q_5
  value: 0.9523114758963733
  stderr: 0.00092441188011171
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
  value: 0.939423120883956
  stderr: 0.0007952952065199386
- name: model2_event_average.n2000.ratio_1.q_10
  value: 0.9394640793863372
  stderr: 0.0007956381719514187
- name: model2_peculiar.n2000.ratio_1.q_10
  value: 0.9401962567301441
  stderr: 0.0007925849092804346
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
  value: 0.9352834278490294
  stderr: 0.0014224198199496642
- name: model2_event_average.n2000.ratio_1.q_20
  value: 0.9353467998875173
  stderr: 0.001422662597625157
- name: model2_peculiar.n2000.ratio_1.q_20
  value: 0.9361985922425614
  stderr: 0.0014391103034898927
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
  value: 0.9313277903556573
  stderr: 0.0011230712140200144
- name: model2_event_average.n2000.ratio_1.q_30
  value: 0.9314094965904397
  stderr: 0.001124527539802858
- name: model2_peculiar.n2000.ratio_1.q_30
  value: 0.9323250119961785
  stderr: 0.0011454743824925154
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
  value: 0.9277299603590045
  stderr: 0.001147476914220784
- name: model2_event_average.n2000.ratio_1.q_50
  value: 0.9278544808490566
  stderr: 0.0011486162867215771
- name: model2_peculiar.n2000.ratio_1.q_50
  value: 0.9291917549370015
  stderr: 0.0011732706812654847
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
  value: 0.9239485578496253
  stderr: 0.001054681565070735
- name: model2_event_average.n2000.ratio_1.q_100
  value: 0.9241162620122664
  stderr: 0.0010566227247592087
- name: model2_peculiar.n2000.ratio_1.q_100
  value: 0.9262084017412558
  stderr: 0.0010137567479958998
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
  value: 0.9235184971069522
  stderr: 0.0008883303598835659
- name: model2_event_average.n2000.ratio_1.q_200
  value: 0.9238923007253627
  stderr: 0.0009055387002344806
- name: model2_peculiar.n2000.ratio_1.q_200
  value: 0.9272326890802965
  stderr: 0.0009173350832389534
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
  value: 0.9228444174017223
  stderr: 0.0006510560215554552
- name: model2_event_average.n2000.ratio_1.q_300
  value: 0.9233889938838232
  stderr: 0.0006634382167317582
- name: model2_peculiar.n2000.ratio_1.q_300
  value: 0.9274924459812621
  stderr: 0.0006536422424509974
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
  value: 0.000649620532582329
  stderr: 0.0005520392566035352
- name: deviation.phase.n200.ratio_1.q_1
  value: 0.0001075956147135182
  stderr: 2.6800842849714745e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_1
  value: -0.006617546518191353
  stderr: 0.00004510457565898471
- name: deviation.left_over.n200.ratio_1.q_1
  value: 0.007159571436060164
  stderr: 0.0005705195394133856
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_1
  value: -0.006640600843857536
  stderr: 2.189975445404797e-6
- name: deviation.total.n200.ratio_1.q_2
  value: 0.0005454364687431656
  stderr: 0.0005578170508391027
- name: deviation.phase.n200.ratio_1.q_2
  value: 0.0001802792919051166
  stderr: 4.02098460561345e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_2
  value: -0.006751433814185859
  stderr: 0.00004726860455743019
- name: deviation.left_over.n200.ratio_1.q_2
  value: 0.007116590991023908
  stderr: 0.0005592569064136354
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_2
  value: -0.006592814970041716
  stderr: 2.237155424024311e-6
- name: deviation.total.n200.ratio_1.q_3
  value: 0.0010749990754086447
  stderr: 0.0008061656806894672
- name: deviation.phase.n200.ratio_1.q_3
  value: 0.00022781433749197166
  stderr: 4.6914236840803864e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_3
  value: -0.006628918076578949
  stderr: 0.000056871837300989364
- name: deviation.left_over.n200.ratio_1.q_3
  value: 0.007476102814495622
  stderr: 0.0008060192203374503
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_3
  value: -0.006564685082088073
  stderr: 3.2399077930023394e-6
- name: deviation.total.n200.ratio_1.q_5
  value: -0.0007947398739276412
  stderr: 0.000709849161634976
- name: deviation.phase.n200.ratio_1.q_5
  value: 0.0003190227797269518
  stderr: 7.056661071002998e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_5
  value: -0.0069075703573947544
  stderr: 0.00008107815241086434
- name: deviation.left_over.n200.ratio_1.q_5
  value: 0.005793807703740161
  stderr: 0.0007262640623274317
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_5
  value: -0.006520558227833817
  stderr: 2.884054375978463e-6
- name: deviation.total.n200.ratio_1.q_10
  value: 0.0006540862331839703
  stderr: 0.0007093716973318471
- name: deviation.phase.n200.ratio_1.q_10
  value: 0.0004397330471661576
  stderr: 0.000015125447157171252
- name: deviation.centre_of_mass.n200.ratio_1.q_10
  value: -0.007446787504930108
  stderr: 0.0001190079146620043
- name: deviation.left_over.n200.ratio_1.q_10
  value: 0.007661140690947921
  stderr: 0.0006836934668394974
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_10
  value: -0.00648598880540685
  stderr: 2.887019092853428e-6
- name: deviation.total.n200.ratio_1.q_20
  value: -0.0009355687593132211
  stderr: 0.0010920253783345266
- name: deviation.phase.n200.ratio_1.q_20
  value: 0.0005857892545660937
  stderr: 0.000030819014589037075
- name: deviation.centre_of_mass.n200.ratio_1.q_20
  value: -0.008602425773774125
  stderr: 0.00011752024000809672
- name: deviation.left_over.n200.ratio_1.q_20
  value: 0.00708106775989481
  stderr: 0.0011365573137078167
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_20
  value: -0.006452160223937464
  stderr: 4.476097555476938e-6
- name: deviation.total.n200.ratio_1.q_30
  value: -0.001789993715844762
  stderr: 0.001074808160730658
- name: deviation.phase.n200.ratio_1.q_30
  value: 0.0007509203107279872
  stderr: 0.00004790660641360404
- name: deviation.centre_of_mass.n200.ratio_1.q_30
  value: -0.009906911240810001
  stderr: 0.0001939627658080691
- name: deviation.left_over.n200.ratio_1.q_30
  value: 0.007365997214237252
  stderr: 0.0010852749845148728
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_30
  value: -0.00643766640738086
  stderr: 4.29583395194779e-6
- name: deviation.total.n200.ratio_1.q_50
  value: -0.005063178170470306
  stderr: 0.0013573718068596898
- name: deviation.phase.n200.ratio_1.q_50
  value: 0.0011449729538212106
  stderr: 0.00008099010089468018
- name: deviation.centre_of_mass.n200.ratio_1.q_50
  value: -0.012425260312659558
  stderr: 0.0003126286285892659
- name: deviation.left_over.n200.ratio_1.q_50
  value: 0.006217109188368042
  stderr: 0.0013005651173576462
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_50
  value: -0.006413701333469746
  stderr: 5.58083901464403e-6
- name: deviation.total.n200.ratio_1.q_100
  value: -0.01108934397210104
  stderr: 0.0013867179617992808
  headline: true
- name: deviation.phase.n200.ratio_1.q_100
  value: 0.0021522022661881746
  stderr: 0.00009680734404084006
  headline: true
- name: deviation.centre_of_mass.n200.ratio_1.q_100
  value: -0.01883793633542552
  stderr: 0.0005530053913420249
  headline: true
- name: deviation.left_over.n200.ratio_1.q_100
  value: 0.005596390097136306
  stderr: 0.0011434297364614377
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_100
  value: -0.006377528819921707
  stderr: 5.505765445595571e-6
  headline: true
- name: deviation.total.n200.ratio_1.q_200
  value: -0.019930057671887935
  stderr: 0.0009643668389490506
- name: deviation.phase.n200.ratio_1.q_200
  value: 0.005289648202996822
  stderr: 0.0002795770886587994
- name: deviation.centre_of_mass.n200.ratio_1.q_200
  value: -0.031966681858564994
  stderr: 0.0006441882064760639
- name: deviation.left_over.n200.ratio_1.q_200
  value: 0.006746975983680237
  stderr: 0.0009012518576970788
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_200
  value: -0.006323887329367395
  stderr: 3.7182698261822684e-6
- name: deviation.total.n200.ratio_1.q_300
  value: -0.030704100086845987
  stderr: 0.0013757205526204275
- name: deviation.phase.n200.ratio_1.q_300
  value: 0.007268185231478097
  stderr: 0.00035904353838685444
- name: deviation.centre_of_mass.n200.ratio_1.q_300
  value: -0.04307603971894092
  stderr: 0.000912621494392397
- name: deviation.left_over.n200.ratio_1.q_300
  value: 0.005103754400616833
  stderr: 0.0007462291101826994
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_300
  value: -0.006268973857121218
  stderr: 5.331996272170051e-6
- name: model2_before_heating.n200.ratio_5.q_1
  value: 0.3267344606057185
  stderr: 0.00014156067298443808
- name: model2_event_average.n200.ratio_5.q_1
  value: 0.3260103805114685
  stderr: 0.0001414488611445603
- name: model2_peculiar.n200.ratio_5.q_1
  value: 0.32925834077036864
  stderr: 0.00014255035953344321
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
  value: 0.4103242426724336
  stderr: 0.0003211472338719352
- name: model2_event_average.n200.ratio_5.q_2
  value: 0.4089989228152615
  stderr: 0.0003208047372345793
- name: model2_peculiar.n200.ratio_5.q_2
  value: 0.4127342206686851
  stderr: 0.00031967770786762675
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
  value: 0.4679286231673261
  stderr: 0.00041064639169210114
- name: model2_event_average.n200.ratio_5.q_3
  value: 0.4661047409419772
  stderr: 0.0004093232543413451
- name: model2_peculiar.n200.ratio_5.q_3
  value: 0.47009538594907224
  stderr: 0.00041238355372990606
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
  value: 0.5447538646695718
  stderr: 0.000496445706115677
- name: model2_event_average.n200.ratio_5.q_5
  value: 0.5421079441126452
  stderr: 0.0004950388237714785
- name: model2_peculiar.n200.ratio_5.q_5
  value: 0.5467422642916802
  stderr: 0.0004942790265236983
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
  value: 0.6378361773243887
  stderr: 0.0006289883640398464
- name: model2_event_average.n200.ratio_5.q_10
  value: 0.6336619322946977
  stderr: 0.0006225972114428981
- name: model2_peculiar.n200.ratio_5.q_10
  value: 0.6394369044540744
  stderr: 0.0006123609975670037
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
  value: 0.7061854037721429
  stderr: 0.0008024549027955146
- name: model2_event_average.n200.ratio_5.q_20
  value: 0.6996990374634088
  stderr: 0.0007925805925883813
- name: model2_peculiar.n200.ratio_5.q_20
  value: 0.7073045729014582
  stderr: 0.0007427869710839595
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
  value: 0.7350115664594497
  stderr: 0.0006403924223665627
- name: model2_event_average.n200.ratio_5.q_30
  value: 0.7264379463481648
  stderr: 0.0006300616102874522
- name: model2_peculiar.n200.ratio_5.q_30
  value: 0.7355331413980665
  stderr: 0.0006866743988207558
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
  value: 0.7612908660557276
  stderr: 0.0011420987250405485
- name: model2_event_average.n200.ratio_5.q_50
  value: 0.7489610572544904
  stderr: 0.0011384785617285724
- name: model2_peculiar.n200.ratio_5.q_50
  value: 0.7604931543887841
  stderr: 0.0012176431873029384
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
  value: 0.7846004100846079
  stderr: 0.0010957369383551372
- name: model2_event_average.n200.ratio_5.q_100
  value: 0.7636425540561952
  stderr: 0.001054484907323993
- name: model2_peculiar.n200.ratio_5.q_100
  value: 0.782638089815629
  stderr: 0.0009417269517489631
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
  value: 0.7960089547191724
  stderr: 0.0009191473833508972
- name: model2_event_average.n200.ratio_5.q_200
  value: 0.7611570676089763
  stderr: 0.000882646403836012
- name: model2_peculiar.n200.ratio_5.q_200
  value: 0.7926480640388359
  stderr: 0.0006164643864399499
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
  value: 0.795039223260464
  stderr: 0.0012875357507260872
- name: model2_event_average.n200.ratio_5.q_300
  value: 0.749593829002722
  stderr: 0.00114145413377322
- name: model2_peculiar.n200.ratio_5.q_300
  value: 0.7951384757471079
  stderr: 0.0004790784172071894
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
  value: 0.3264290351412158
  stderr: 0.0002250090705131055
- name: model2_event_average.n2000.ratio_5.q_1
  value: 0.3263567140173967
  stderr: 0.00022498402058124806
- name: model2_peculiar.n2000.ratio_5.q_1
  value: 0.32667645643149346
  stderr: 0.0002235374958103615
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
  value: 0.4083432728617341
  stderr: 0.00029541953171471284
- name: model2_event_average.n2000.ratio_5.q_2
  value: 0.4082117572850238
  stderr: 0.0002953436091208916
- name: model2_peculiar.n2000.ratio_5.q_2
  value: 0.40858764829339
  stderr: 0.00029592580826364975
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
  value: 0.4662598625396336
  stderr: 0.00038111733012023105
- name: model2_event_average.n2000.ratio_5.q_3
  value: 0.4660784785501011
  stderr: 0.00038099951108730353
- name: model2_peculiar.n2000.ratio_5.q_3
  value: 0.466492606853654
  stderr: 0.0003797569323901641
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
  value: 0.541254557499545
  stderr: 0.00041608873511832375
- name: model2_event_average.n2000.ratio_5.q_5
  value: 0.5409910141005927
  stderr: 0.0004158781058925346
- name: model2_peculiar.n2000.ratio_5.q_5
  value: 0.5414467416986366
  stderr: 0.0004140527426521922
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
  value: 0.6355922512820251
  stderr: 0.0004595281147636107
- name: model2_event_average.n2000.ratio_5.q_10
  value: 0.6351726801764286
  stderr: 0.00045885900322106555
- name: model2_peculiar.n2000.ratio_5.q_10
  value: 0.6357621298734846
  stderr: 0.0004652252273236619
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
  value: 0.7034304514507046
  stderr: 0.000654903204670702
- name: model2_event_average.n2000.ratio_5.q_20
  value: 0.7027714039358761
  stderr: 0.0006534379042033284
- name: model2_peculiar.n2000.ratio_5.q_20
  value: 0.7035291858244366
  stderr: 0.0006597381817057068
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
  value: 0.7302654454878726
  stderr: 0.0009325288746978964
- name: model2_event_average.n2000.ratio_5.q_30
  value: 0.7293980991843482
  stderr: 0.0009319117552376947
- name: model2_peculiar.n2000.ratio_5.q_30
  value: 0.7303290698977624
  stderr: 0.0009379306023787464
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
  value: 0.7559530669849956
  stderr: 0.0009717000138844238
- name: model2_event_average.n2000.ratio_5.q_50
  value: 0.75468129722061
  stderr: 0.0009696675953151967
- name: model2_peculiar.n2000.ratio_5.q_50
  value: 0.7558940875058938
  stderr: 0.0009585969665613126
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
  value: 0.7776008519822111
  stderr: 0.0009363194867340838
- name: model2_event_average.n2000.ratio_5.q_100
  value: 0.7753843657429126
  stderr: 0.000932327332133156
- name: model2_peculiar.n2000.ratio_5.q_100
  value: 0.7773004426650549
  stderr: 0.0009506621534863869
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
  value: 0.7872068770998135
  stderr: 0.0005188853428138846
- name: model2_event_average.n2000.ratio_5.q_200
  value: 0.7830796736413963
  stderr: 0.0005168983044437443
- name: model2_peculiar.n2000.ratio_5.q_200
  value: 0.7864400035178801
  stderr: 0.0004838588582694602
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
  value: 0.7924165983447085
  stderr: 0.0007077689704297864
- name: model2_event_average.n2000.ratio_5.q_300
  value: 0.7864385908976238
  stderr: 0.0006924191383090412
- name: model2_peculiar.n2000.ratio_5.q_300
  value: 0.7914115920527725
  stderr: 0.0005141444533639641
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
  value: -0.0006391878219392244
  stderr: 0.0001413813612119819
- name: deviation.phase.n200.ratio_5.q_1
  value: -0.000723155199848946
  stderr: 6.464848719581505e-7
- name: deviation.centre_of_mass.n200.ratio_5.q_1
  value: -0.0032479602589001177
  stderr: 0.00001302160830590624
- name: deviation.left_over.n200.ratio_5.q_1
  value: 0.0033319276368098394
  stderr: 0.00014255035953344321
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_1
  value: -0.0034466247164354757
  stderr: 8.218393970417879e-7
- name: deviation.total.n200.ratio_5.q_2
  value: -0.00033979700938563395
  stderr: 0.0003197859688236278
- name: deviation.phase.n200.ratio_5.q_2
  value: -0.0013202926532612236
  stderr: 1.8785960131050202e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_2
  value: -0.0037352978534235803
  stderr: 0.00002139507423487765
- name: deviation.left_over.n200.ratio_5.q_2
  value: 0.00471579349729917
  stderr: 0.00031967770786762675
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_2
  value: -0.0039190908929813695
  stderr: 1.7888586964874402e-6
- name: deviation.total.n200.ratio_5.q_3
  value: -0.0014872255716518734
  stderr: 0.0004083855705340443
- name: deviation.phase.n200.ratio_5.q_3
  value: -0.0018211233475221023
  stderr: 2.1606238340599894e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_3
  value: -0.003990645007095062
  stderr: 0.000021148160572443713
- name: deviation.left_over.n200.ratio_5.q_3
  value: 0.0043245427829652905
  stderr: 0.00041238355372990606
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_3
  value: -0.004232925862805326
  stderr: 2.216564958710643e-6
- name: deviation.total.n200.ratio_5.q_5
  value: -0.00219804746040253
  stderr: 0.000493966573035205
- name: deviation.phase.n200.ratio_5.q_5
  value: -0.00265211384721864
  stderr: 3.2716347299565753e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_5
  value: -0.004634320179034979
  stderr: 0.000048235314080533826
- name: deviation.left_over.n200.ratio_5.q_5
  value: 0.0050883865658510885
  stderr: 0.0004942790265236983
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_5
  value: -0.004636358628087867
  stderr: 2.574707502343512e-6
- name: deviation.total.n200.ratio_5.q_10
  value: -0.005284108222085471
  stderr: 0.000616506322481142
- name: deviation.phase.n200.ratio_5.q_10
  value: -0.004194235257688472
  stderr: 0.000010323963153513185
- name: deviation.centre_of_mass.n200.ratio_5.q_10
  value: -0.005774972159376723
  stderr: 0.00007604746289620223
- name: deviation.left_over.n200.ratio_5.q_10
  value: 0.004685099194979725
  stderr: 0.0006123609975670037
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_10
  value: -0.00510072607942702
  stderr: 3.07757149103677e-6
- name: deviation.total.n200.ratio_5.q_20
  value: -0.010205186317366444
  stderr: 0.0007945721631068091
- name: deviation.phase.n200.ratio_5.q_20
  value: -0.0065759730841029596
  stderr: 0.000017160394680006893
- name: deviation.centre_of_mass.n200.ratio_5.q_20
  value: -0.007605535438049427
  stderr: 0.0001546017995132101
- name: deviation.left_over.n200.ratio_5.q_20
  value: 0.0039763222047859426
  stderr: 0.0007427869710839595
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_20
  value: -0.005421014807789781
  stderr: 3.7704296378858467e-6
- name: deviation.total.n200.ratio_5.q_30
  value: -0.013521011562593777
  stderr: 0.0006362529450482069
- name: deviation.phase.n200.ratio_5.q_30
  value: -0.008697511659578994
  stderr: 0.00003236315928244223
- name: deviation.centre_of_mass.n200.ratio_5.q_30
  value: -0.009095195049901639
  stderr: 0.00021022551719181233
- name: deviation.left_over.n200.ratio_5.q_30
  value: 0.004271695146886856
  stderr: 0.0006866743988207558
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_30
  value: -0.005547209465812886
  stderr: 2.9498687581346366e-6
- name: deviation.total.n200.ratio_5.q_50
  value: -0.019736730891725007
  stderr: 0.0010854064786181253
- name: deviation.phase.n200.ratio_5.q_50
  value: -0.012753772814314113
  stderr: 0.00007380639858126403
- name: deviation.centre_of_mass.n200.ratio_5.q_50
  value: -0.011532097134293706
  stderr: 0.0003152576250963494
- name: deviation.left_over.n200.ratio_5.q_50
  value: 0.004549139056882812
  stderr: 0.0012176431873029384
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_50
  value: -0.005651945753535226
  stderr: 5.258025534851189e-6
- name: deviation.total.n200.ratio_5.q_100
  value: -0.034859607454507224
  stderr: 0.0010228229531750413
  headline: true
- name: deviation.phase.n200.ratio_5.q_100
  value: -0.022486757455102868
  stderr: 0.00011349419429392144
  headline: true
- name: deviation.centre_of_mass.n200.ratio_5.q_100
  value: -0.0189955357594338
  stderr: 0.0004331652622176581
  headline: true
- name: deviation.left_over.n200.ratio_5.q_100
  value: 0.006622685760029445
  stderr: 0.0009417269517489631
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_100
  value: -0.005719448379993719
  stderr: 4.8265240509447205e-6
  headline: true
- name: deviation.total.n200.ratio_5.q_200
  value: -0.06683768152165726
  stderr: 0.0007127422464701219
- name: deviation.phase.n200.ratio_5.q_200
  value: -0.04139017777209397
  stderr: 0.00021483531213872315
- name: deviation.centre_of_mass.n200.ratio_5.q_200
  value: -0.03149099642985964
  stderr: 0.0006233252203105063
- name: deviation.left_over.n200.ratio_5.q_200
  value: 0.0060434926802963584
  stderr: 0.0006164643864399499
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_200
  value: -0.00570806326823714
  stderr: 4.04617064313968e-6
- name: deviation.total.n200.ratio_5.q_300
  value: -0.10044799681030314
  stderr: 0.0008352429836065337
- name: deviation.phase.n200.ratio_5.q_300
  value: -0.059820480477307036
  stderr: 0.00038717306606834496
- name: deviation.centre_of_mass.n200.ratio_5.q_300
  value: -0.045544646744385964
  stderr: 0.0012279746867238197
- name: deviation.left_over.n200.ratio_5.q_300
  value: 0.004917130411389858
  stderr: 0.0004790784172071894
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_300
  value: -0.005654867625327298
  stderr: 5.269734866493688e-6
- name: model2_before_heating.n200.ratio_25.q_1
  value: 0.1791417963074401
  stderr: 0.0001424293992138226
- name: model2_event_average.n200.ratio_25.q_1
  value: 0.17832808884539636
  stderr: 0.00014197115173989887
- name: model2_peculiar.n200.ratio_25.q_1
  value: 0.18057324905702396
  stderr: 0.00014880265389611972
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
  value: 0.27306842866806746
  stderr: 0.00026421929177788457
- name: model2_event_average.n200.ratio_25.q_2
  value: 0.27154069262956654
  stderr: 0.00026264194538634054
- name: model2_peculiar.n200.ratio_25.q_2
  value: 0.2742938991275583
  stderr: 0.0002634483745350132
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
  value: 0.3407310680857183
  stderr: 0.00029185612018971913
- name: model2_event_average.n200.ratio_25.q_3
  value: 0.3385861146868008
  stderr: 0.0002906462070361769
- name: model2_peculiar.n200.ratio_25.q_3
  value: 0.34177971144662633
  stderr: 0.0003007081061096156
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
  value: 0.4327480661880283
  stderr: 0.00046585690990890013
- name: model2_event_average.n200.ratio_25.q_5
  value: 0.42954413342533887
  stderr: 0.0004647920844524778
- name: model2_peculiar.n200.ratio_25.q_5
  value: 0.433422581072869
  stderr: 0.0004542582547080847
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
  value: 0.5485948126292429
  stderr: 0.0006503248118473987
- name: model2_event_average.n200.ratio_25.q_10
  value: 0.5433363252100387
  stderr: 0.0006414264486617549
- name: model2_peculiar.n200.ratio_25.q_10
  value: 0.54848489206766
  stderr: 0.0006268319637463965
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
  value: 0.637213326671365
  stderr: 0.0009471234476696384
- name: model2_event_average.n200.ratio_25.q_20
  value: 0.6288219072935245
  stderr: 0.0009339468809048154
- name: model2_peculiar.n200.ratio_25.q_20
  value: 0.6357694674887128
  stderr: 0.0009363492855754811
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
  value: 0.6742233186209133
  stderr: 0.0010441571058277753
- name: model2_event_average.n200.ratio_25.q_30
  value: 0.6630345094424352
  stderr: 0.0010071664687517133
- name: model2_peculiar.n200.ratio_25.q_30
  value: 0.6714966399047926
  stderr: 0.0009365083809583369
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
  value: 0.7086819797334849
  stderr: 0.000750582517997718
- name: model2_event_average.n200.ratio_25.q_50
  value: 0.6924564072277414
  stderr: 0.000724467738427605
- name: model2_peculiar.n200.ratio_25.q_50
  value: 0.7037889216796874
  stderr: 0.000790951726995535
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
  value: 0.7394112543887706
  stderr: 0.0009930943413179463
- name: model2_event_average.n200.ratio_25.q_100
  value: 0.7118151560622705
  stderr: 0.0009078951067895267
- name: model2_peculiar.n200.ratio_25.q_100
  value: 0.7306574966630534
  stderr: 0.0008439233244593072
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
  value: 0.7619034343478045
  stderr: 0.0009330490289022244
- name: model2_event_average.n200.ratio_25.q_200
  value: 0.7144836517173161
  stderr: 0.000830912121499345
- name: model2_peculiar.n200.ratio_25.q_200
  value: 0.7453755868479823
  stderr: 0.0006358332468902102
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
  value: 0.7685573662563899
  stderr: 0.0013962266800078775
- name: model2_event_average.n200.ratio_25.q_300
  value: 0.7064317183474588
  stderr: 0.0011349007629947634
- name: model2_peculiar.n200.ratio_25.q_300
  value: 0.749660451343781
  stderr: 0.0004944940945897745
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
  value: 0.1782516724489573
  stderr: 0.00016091529801911644
- name: model2_event_average.n2000.ratio_25.q_1
  value: 0.17817066607349066
  stderr: 0.000160833892156302
- name: model2_peculiar.n2000.ratio_25.q_1
  value: 0.17839849990236378
  stderr: 0.00016030744370983642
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
  value: 0.2714844132292746
  stderr: 0.00021559404150279607
- name: model2_event_average.n2000.ratio_25.q_2
  value: 0.27133266871109346
  stderr: 0.0002154653492269125
- name: model2_peculiar.n2000.ratio_25.q_2
  value: 0.2716112937775518
  stderr: 0.0002140027596480654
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
  value: 0.3387622042891452
  stderr: 0.0002852298823712941
- name: model2_event_average.n2000.ratio_25.q_3
  value: 0.3385482665900704
  stderr: 0.00028506321616885534
- name: model2_peculiar.n2000.ratio_25.q_3
  value: 0.3388610988373921
  stderr: 0.0002878161001767179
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
  value: 0.4290501558894458
  stderr: 0.0004634741602164708
- name: model2_event_average.n2000.ratio_25.q_5
  value: 0.4287304185512786
  stderr: 0.00046324934277770476
- name: model2_peculiar.n2000.ratio_25.q_5
  value: 0.42910515546168254
  stderr: 0.0004638893613124479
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
  value: 0.5436880296993781
  stderr: 0.0004524199866793695
- name: model2_event_average.n2000.ratio_25.q_10
  value: 0.5431615270470307
  stderr: 0.00045194041322833226
- name: model2_peculiar.n2000.ratio_25.q_10
  value: 0.5436182041056228
  stderr: 0.00045140343122143103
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
  value: 0.6302743388269104
  stderr: 0.0008822688681838015
- name: model2_event_average.n2000.ratio_25.q_20
  value: 0.6294249869391074
  stderr: 0.0008807471757307206
- name: model2_peculiar.n2000.ratio_25.q_20
  value: 0.6301450710413015
  stderr: 0.0008663967143728834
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
  value: 0.6679401471402854
  stderr: 0.0006870801781202119
- name: model2_event_average.n2000.ratio_25.q_30
  value: 0.6668084366066305
  stderr: 0.0006857481794273326
- name: model2_peculiar.n2000.ratio_25.q_30
  value: 0.6676489521818961
  stderr: 0.0006637853613097635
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
  value: 0.6996337027040034
  stderr: 0.0009313396017307281
- name: model2_event_average.n2000.ratio_25.q_50
  value: 0.6979706095584365
  stderr: 0.0009294042151878842
- name: model2_peculiar.n2000.ratio_25.q_50
  value: 0.6991912813480208
  stderr: 0.0009468572632138841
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
  value: 0.7268403338443863
  stderr: 0.0007167793315109351
- name: model2_event_average.n2000.ratio_25.q_100
  value: 0.7238617109828026
  stderr: 0.000715939851350947
- name: model2_peculiar.n2000.ratio_25.q_100
  value: 0.7257922399491201
  stderr: 0.000725934021728371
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
  value: 0.7421365612637781
  stderr: 0.0007486673144679794
- name: model2_event_average.n2000.ratio_25.q_200
  value: 0.7366035757722545
  stderr: 0.0007381155421639656
- name: model2_peculiar.n2000.ratio_25.q_200
  value: 0.7397389519759168
  stderr: 0.0006543075795674856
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
  value: 0.7496099584933401
  stderr: 0.0006507033938098269
- name: model2_event_average.n2000.ratio_25.q_300
  value: 0.7415813600771267
  stderr: 0.000635261025172544
- name: model2_peculiar.n2000.ratio_25.q_300
  value: 0.7460430293266793
  stderr: 0.0005277340120342502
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
  value: -0.0004308947612458591
  stderr: 0.00014145634226184984
- name: deviation.phase.n200.ratio_25.q_1
  value: -0.0008104264144477846
  stderr: 7.38361395353846e-7
- name: deviation.centre_of_mass.n200.ratio_25.q_1
  value: -0.0022451602116276004
  stderr: 0.00001104721374214752
- name: deviation.left_over.n200.ratio_25.q_1
  value: 0.002624691864829526
  stderr: 0.00014880265389611972
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_1
  value: -0.002557808962135838
  stderr: 8.840194382150351e-7
- name: deviation.total.n200.ratio_25.q_2
  value: -0.0012138173032187893
  stderr: 0.000261260089406367
- name: deviation.phase.n200.ratio_25.q_2
  value: -0.0015207576530075761
  stderr: 1.7621009540814425e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_2
  value: -0.002753206497991767
  stderr: 0.000014098695898815418
- name: deviation.left_over.n200.ratio_25.q_2
  value: 0.003060146847780554
  stderr: 0.0002634483745350132
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_2
  value: -0.0031259637454523204
  stderr: 1.566338082193184e-6
- name: deviation.total.n200.ratio_25.q_3
  value: -0.002077401068133866
  stderr: 0.0002885717701253794
- name: deviation.phase.n200.ratio_25.q_3
  value: -0.0021392293191372924
  stderr: 2.558010963044702e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_3
  value: -0.0031935967598255566
  stderr: 0.000020845264894639313
- name: deviation.left_over.n200.ratio_25.q_3
  value: 0.003255425010828983
  stderr: 0.0003007081061096156
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_3
  value: -0.003519468653885749
  stderr: 1.6783913794727973e-6
- name: deviation.total.n200.ratio_25.q_5
  value: -0.0027666284211019243
  stderr: 0.00046205298710317113
- name: deviation.phase.n200.ratio_25.q_5
  value: -0.003199288655824306
  stderr: 4.585842676495144e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_5
  value: -0.0038784476475301477
  stderr: 0.00004528181070037438
- name: deviation.left_over.n200.ratio_25.q_5
  value: 0.0043111078822525295
  stderr: 0.0004542582547080847
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_5
  value: -0.004033059328060862
  stderr: 2.564836373948898e-6
- name: deviation.total.n200.ratio_25.q_10
  value: -0.005685157065827062
  stderr: 0.0006324286437636048
- name: deviation.phase.n200.ratio_25.q_10
  value: -0.005260262576556096
  stderr: 0.000010515632406763958
- name: deviation.centre_of_mass.n200.ratio_25.q_10
  value: -0.005148566857621328
  stderr: 0.00004866499754860169
- name: deviation.left_over.n200.ratio_25.q_10
  value: 0.004723672368350362
  stderr: 0.0006268319637463965
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_10
  value: -0.004642745338743648
  stderr: 3.3338527231731442e-6
- name: deviation.total.n200.ratio_25.q_20
  value: -0.010435087958346467
  stderr: 0.0009140213191492468
- name: deviation.phase.n200.ratio_25.q_20
  value: -0.008457757515470843
  stderr: 0.000025663369182578393
- name: deviation.centre_of_mass.n200.ratio_25.q_20
  value: -0.006947560195188274
  stderr: 0.00009691138092361692
- name: deviation.left_over.n200.ratio_25.q_20
  value: 0.004970229752312649
  stderr: 0.0009363492855754811
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_20
  value: -0.005076768276025878
  stderr: 4.629340880170146e-6
- name: deviation.total.n200.ratio_25.q_30
  value: -0.015159604163023532
  stderr: 0.0009898540176567017
- name: deviation.phase.n200.ratio_25.q_30
  value: -0.011290152619143345
  stderr: 0.000033603297537108677
- name: deviation.centre_of_mass.n200.ratio_25.q_30
  value: -0.008462130462357331
  stderr: 0.00016319418884125467
- name: deviation.left_over.n200.ratio_25.q_30
  value: 0.004592678918477144
  stderr: 0.0009365083809583369
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_30
  value: -0.0052447033174207736
  stderr: 4.89522973825281e-6
- name: deviation.total.n200.ratio_25.q_50
  value: -0.023364468277296324
  stderr: 0.0006993839704086334
- name: deviation.phase.n200.ratio_25.q_50
  value: -0.016692573796051713
  stderr: 0.00007993641147373806
- name: deviation.centre_of_mass.n200.ratio_25.q_50
  value: -0.011332514451946052
  stderr: 0.00027015988271434385
- name: deviation.left_over.n200.ratio_25.q_50
  value: 0.004660619970701441
  stderr: 0.000790951726995535
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_50
  value: -0.005386486636183685
  stderr: 3.4611801370146467e-6
- name: deviation.total.n200.ratio_25.q_100
  value: -0.04332827375003978
  stderr: 0.0008516533387356115
  headline: true
- name: deviation.phase.n200.ratio_25.q_100
  value: -0.029585664763457364
  stderr: 0.00010584418408485889
  headline: true
- name: deviation.centre_of_mass.n200.ratio_25.q_100
  value: -0.018842340600782825
  stderr: 0.0004217041246798116
  headline: true
- name: deviation.left_over.n200.ratio_25.q_100
  value: 0.005099731614200409
  stderr: 0.0008439233244593072
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_100
  value: -0.0054784464116569564
  stderr: 4.288027182193661e-6
  headline: true
- name: deviation.total.n200.ratio_25.q_200
  value: -0.07966184749372807
  stderr: 0.0007002425471061807
- name: deviation.phase.n200.ratio_25.q_200
  value: -0.05456192276948146
  stderr: 0.00019054143881050455
- name: deviation.centre_of_mass.n200.ratio_25.q_200
  value: -0.030891935130666237
  stderr: 0.0007590418403277116
- name: deviation.left_over.n200.ratio_25.q_200
  value: 0.005792010406419634
  stderr: 0.0006358332468902102
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_200
  value: -0.00549103980574972
  stderr: 3.918190567892511e-6
- name: deviation.total.n200.ratio_25.q_300
  value: -0.11694734166322551
  stderr: 0.0008574295127149577
- name: deviation.phase.n200.ratio_25.q_300
  value: -0.07899180237858372
  stderr: 0.00031863842504722067
- name: deviation.centre_of_mass.n200.ratio_25.q_300
  value: -0.04322873299632224
  stderr: 0.0011500096107562822
- name: deviation.left_over.n200.ratio_25.q_300
  value: 0.005273193711680446
  stderr: 0.0004944940945897745
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_300
  value: -0.0054529794078082006
  stderr: 5.377386428101808e-6
- name: model2_heatings.h_1.ratio_1.q_100
  value: 0.9181206446209128
  stderr: 0.0005611699038711142
- name: model2_heatings.h_2.ratio_1.q_100
  value: 0.9176260687764362
  stderr: 0.0009253974736341201
- name: model2_heatings.h_10.ratio_1.q_100
  value: 0.9300060876785199
  stderr: 0.0012730069776411264
- name: model2_heatings_diff.h_1_minus_h_2.ratio_1
  value: 0.0004945758444766524
  stderr: 0.0010822532722145623
- name: model2_heatings_diff.h_1_minus_h_10.ratio_1
  value: -0.011885443057607081
  stderr: 0.0013912075424370408
- name: model2_heatings_diff.h_2_minus_h_10.ratio_1
  value: -0.012380018902083734
  stderr: 0.0015738193191505202
- name: model2_heatings.h_1.ratio_5.q_100
  value: 0.7523346729030135
  stderr: 0.0009518725434424833
- name: model2_heatings.h_2.ratio_5.q_100
  value: 0.7400768431172347
  stderr: 0.0010109647476186385
- name: model2_heatings.h_10.ratio_5.q_100
  value: 0.6405020615196604
  stderr: 0.0006843344184330892
- name: model2_heatings_diff.h_1_minus_h_2.ratio_5
  value: 0.012257829785778829
  stderr: 0.0013885643880955899
- name: model2_heatings_diff.h_1_minus_h_10.ratio_5
  value: 0.1118326113833531
  stderr: 0.0011723373811372802
- name: model2_heatings_diff.h_2_minus_h_10.ratio_5
  value: 0.09957478159757427
  stderr: 0.001220804373017959
- name: model2_heatings.h_1.ratio_25.q_100
  value: 0.6973646007710769
  stderr: 0.0007458853550038123
- name: model2_heatings.h_2.ratio_25.q_100
  value: 0.6824673454440657
  stderr: 0.0007491790529346187
- name: model2_heatings.h_10.ratio_25.q_100
  value: 0.5566678602298919
  stderr: 0.0006154278249338535
- name: model2_heatings_diff.h_1_minus_h_2.ratio_25
  value: 0.014897255327011139
  stderr: 0.001057172746605386
- name: model2_heatings_diff.h_1_minus_h_10.ratio_25
  value: 0.14069674054118497
  stderr: 0.0009670038110121267
- name: model2_heatings_diff.h_2_minus_h_10.ratio_25
  value: 0.12579948521417383
  stderr: 0.0009695466265522386
