target: fig4
quality: paper
seed: 14616267725763838408
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig4.yaml
overrides:
- seed=14616267725763838408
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
  value: 0.9776483315105909
  stderr: 0.0004730816422222441
- name: model2.n200.ratio_1.q_2
  value: 0.9678886987345837
  stderr: 0.0005577264818833447
- name: model2.n200.ratio_1.q_3
  value: 0.9596404373145611
  stderr: 0.0008541299666168991
- name: model2.n200.ratio_1.q_5
  value: 0.9497146226222447
  stderr: 0.0007024549027215104
- name: model2.n200.ratio_1.q_10
  value: 0.9394413466722776
  stderr: 0.0013564500698458038
  headline: true
- name: model2.n200.ratio_1.q_20
  value: 0.9323461152360848
  stderr: 0.0012921798181776735
- name: model2.n200.ratio_1.q_30
  value: 0.9273888610992004
  stderr: 0.0011739299937482792
- name: model2.n200.ratio_1.q_50
  value: 0.9252678389559159
  stderr: 0.0014716068336402249
- name: model2.n200.ratio_1.q_100
  value: 0.9178416136629274
  stderr: 0.0014764021486605397
  headline: true
- name: model2.n200.ratio_1.q_200
  value: 0.9061673396183039
  stderr: 0.0015226628764229574
- name: model2.n200.ratio_1.q_300
  value: 0.8996765900113698
  stderr: 0.001145972827406003
- name: model2.n2000.ratio_1.q_1
  value: 0.9793039715501347
  stderr: 0.0005592248790865332
- name: model2.n2000.ratio_1.q_2
  value: 0.9658421499354553
  stderr: 0.0008489881299384468
- name: model2.n2000.ratio_1.q_3
  value: 0.9575903308398827
  stderr: 0.0007822203829260208
- name: model2.n2000.ratio_1.q_5
  value: 0.949378187974746
  stderr: 0.0008090098491879393
- name: model2.n2000.ratio_1.q_10
  value: 0.9411988191789713
  stderr: 0.0012325620695637864
  headline: true
- name: model2.n2000.ratio_1.q_20
  value: 0.934151772462068
  stderr: 0.000590382974460174
- name: model2.n2000.ratio_1.q_30
  value: 0.9311649802621124
  stderr: 0.0013514927473779477
- name: model2.n2000.ratio_1.q_50
  value: 0.9285053182377802
  stderr: 0.0010847423389851488
- name: model2.n2000.ratio_1.q_100
  value: 0.9260077202987651
  stderr: 0.000544587947888869
  headline: true
- name: model2.n2000.ratio_1.q_200
  value: 0.9249030761658673
  stderr: 0.0007503509113929739
- name: model2.n2000.ratio_1.q_300
  value: 0.9225316311064067
  stderr: 0.001081338084719738
- name: model3.gamma.ratio_1.q_1
  value: 0.9718906410000178
  stderr: 0.0
- name: closure.gamma.ratio_1.q_1
  value: 0.9786309971805885
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_1
  value: 0.005757690510573177
  stderr: 0.0004730816422222441
- name: model3.gamma.ratio_1.q_2
  value: 0.959230213520063
  stderr: 0.0
- name: closure.gamma.ratio_1.q_2
  value: 0.966824169325249
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_2
  value: 0.008658485214520728
  stderr: 0.0005577264818833447
- name: model3.gamma.ratio_1.q_3
  value: 0.9520280389188366
  stderr: 0.0
- name: closure.gamma.ratio_1.q_3
  value: 0.9593346861682246
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_3
  value: 0.007612398395724473
  stderr: 0.0008541299666168991
- name: model3.gamma.ratio_1.q_5
  value: 0.9441326555138971
  stderr: 0.0
- name: closure.gamma.ratio_1.q_5
  value: 0.9503717830586925
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_5
  value: 0.005581967108347574
  stderr: 0.0007024549027215104
- name: model3.gamma.ratio_1.q_10
  value: 0.9362654201652643
  stderr: 0.0
- name: closure.gamma.ratio_1.q_10
  value: 0.9405432960842635
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_10
  value: 0.0031759265070133713
  stderr: 0.0013564500698458038
- name: model3.gamma.ratio_1.q_20
  value: 0.9314379701613075
  stderr: 0.0
- name: closure.gamma.ratio_1.q_20
  value: 0.9340087678950133
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_20
  value: 0.0009081450747773223
  stderr: 0.0012921798181776735
- name: model3.gamma.ratio_1.q_30
  value: 0.9296621017173998
  stderr: 0.0
- name: closure.gamma.ratio_1.q_30
  value: 0.9314992669086363
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_30
  value: -0.002273240618199446
  stderr: 0.0011739299937482792
- name: model3.gamma.ratio_1.q_50
  value: 0.9281737684417461
  stderr: 0.0
- name: closure.gamma.ratio_1.q_50
  value: 0.9293499339780102
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_50
  value: -0.0029059294858302387
  stderr: 0.0014716068336402249
- name: model3.gamma.ratio_1.q_100
  value: 0.927015517666031
  stderr: 0.0
- name: closure.gamma.ratio_1.q_100
  value: 0.9276472872195619
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_100
  value: -0.009173904003103583
  stderr: 0.0014764021486605397
- name: model3.gamma.ratio_1.q_200
  value: 0.9264222701797659
  stderr: 0.0
- name: closure.gamma.ratio_1.q_200
  value: 0.9267648135014389
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_200
  value: -0.020254930561461992
  stderr: 0.0015226628764229574
- name: model3.gamma.ratio_1.q_300
  value: 0.9262223720144511
  stderr: 0.0
- name: closure.gamma.ratio_1.q_300
  value: 0.9264658523420527
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_300
  value: -0.02654578200308133
  stderr: 0.001145972827406003
- name: model3_monte_carlo.gamma.ratio_1.q_1
  value: 0.9718445893038266
  stderr: 0.00006301945844284136
- name: model3_monte_carlo.gamma.ratio_1.q_10
  value: 0.9356946707700524
  stderr: 0.0004348253822857976
- name: model3_monte_carlo.gamma.ratio_1.q_100
  value: 0.9270019116283023
  stderr: 0.0013483129801349903
- name: model2.n200.ratio_5.q_1
  value: 0.325602450821274
  stderr: 0.00015844607031455238
- name: model2.n200.ratio_5.q_2
  value: 0.407498211194453
  stderr: 0.00044315167005587057
- name: model2.n200.ratio_5.q_3
  value: 0.4639362993314866
  stderr: 0.0003240742350154132
- name: model2.n200.ratio_5.q_5
  value: 0.5388677857903373
  stderr: 0.0005173352014253824
- name: model2.n200.ratio_5.q_10
  value: 0.6296524868964852
  stderr: 0.000756660380406892
  headline: true
- name: model2.n200.ratio_5.q_20
  value: 0.6939039553885102
  stderr: 0.0006659552063080915
- name: model2.n200.ratio_5.q_30
  value: 0.7198957365376025
  stderr: 0.0005732921921205463
- name: model2.n200.ratio_5.q_50
  value: 0.7367669687889213
  stderr: 0.0007854383827606574
- name: model2.n200.ratio_5.q_100
  value: 0.7398772617880848
  stderr: 0.0007925133914293752
  headline: true
- name: model2.n200.ratio_5.q_200
  value: 0.7186477224871592
  stderr: 0.0010565980452672465
- name: model2.n200.ratio_5.q_300
  value: 0.6930466673860534
  stderr: 0.0010253477094257283
- name: model2.n2000.ratio_5.q_1
  value: 0.32538403604426125
  stderr: 0.00016660914900463604
- name: model2.n2000.ratio_5.q_2
  value: 0.40849333625182477
  stderr: 0.00026668455206818885
- name: model2.n2000.ratio_5.q_3
  value: 0.4649426340971018
  stderr: 0.0005695448888387322
- name: model2.n2000.ratio_5.q_5
  value: 0.5415046972158502
  stderr: 0.0005218787909507241
- name: model2.n2000.ratio_5.q_10
  value: 0.6339199130046841
  stderr: 0.0004070311961254582
  headline: true
- name: model2.n2000.ratio_5.q_20
  value: 0.7020882264290287
  stderr: 0.0005744338230643172
- name: model2.n2000.ratio_5.q_30
  value: 0.7295643522684043
  stderr: 0.0008082610787275923
- name: model2.n2000.ratio_5.q_50
  value: 0.7543103283034234
  stderr: 0.0010051314123114517
- name: model2.n2000.ratio_5.q_100
  value: 0.7727728080098699
  stderr: 0.0008365619591076819
  headline: true
- name: model2.n2000.ratio_5.q_200
  value: 0.7789152096618309
  stderr: 0.0007738791298027877
- name: model2.n2000.ratio_5.q_300
  value: 0.7797883759720501
  stderr: 0.0006013513332175293
- name: model3.gamma.ratio_5.q_1
  value: 0.37153867836300714
  stderr: 0.0
- name: closure.gamma.ratio_5.q_1
  value: 0.3259264131335588
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_1
  value: -0.045936227541733154
  stderr: 0.00015844607031455238
- name: model3.gamma.ratio_5.q_2
  value: 0.46661103914749547
  stderr: 0.0
- name: closure.gamma.ratio_5.q_2
  value: 0.4080184271713859
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_2
  value: -0.05911282795304246
  stderr: 0.00044315167005587057
- name: model3.gamma.ratio_5.q_3
  value: 0.5270274926787654
  stderr: 0.0
- name: closure.gamma.ratio_5.q_3
  value: 0.46577084316610695
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_3
  value: -0.06309119334727875
  stderr: 0.0003240742350154132
- name: model3.gamma.ratio_5.q_5
  value: 0.5994410295804512
  stderr: 0.0
- name: closure.gamma.ratio_5.q_5
  value: 0.5416538777258291
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_5
  value: -0.06057324379011386
  stderr: 0.0005173352014253824
- name: model3.gamma.ratio_5.q_10
  value: 0.6789875054351935
  stderr: 0.0
- name: closure.gamma.ratio_5.q_10
  value: 0.6347518052590947
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_10
  value: -0.04933501853870825
  stderr: 0.000756660380406892
- name: model3.gamma.ratio_5.q_20
  value: 0.731955506629717
  stderr: 0.0
- name: closure.gamma.ratio_5.q_20
  value: 0.7033282506966723
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_20
  value: -0.03805155124120674
  stderr: 0.0006659552063080915
- name: model3.gamma.ratio_5.q_30
  value: 0.7523144167286744
  stderr: 0.0
- name: closure.gamma.ratio_5.q_30
  value: 0.7312614462511796
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_30
  value: -0.03241868019107186
  stderr: 0.0005732921921205463
- name: model3.gamma.ratio_5.q_50
  value: 0.7697589916132442
  stderr: 0.0
- name: closure.gamma.ratio_5.q_50
  value: 0.7559440153319013
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_50
  value: -0.0329920228243229
  stderr: 0.0007854383827606574
- name: model3.gamma.ratio_5.q_100
  value: 0.7835831277368418
  stderr: 0.0
- name: closure.gamma.ratio_5.q_100
  value: 0.7760154040555995
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_100
  value: -0.04370586594875703
  stderr: 0.0007925133914293752
- name: model3.gamma.ratio_5.q_200
  value: 0.7907498477273898
  stderr: 0.0
- name: closure.gamma.ratio_5.q_200
  value: 0.7866045713585396
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_200
  value: -0.07210212524023052
  stderr: 0.0010565980452672465
- name: model3.gamma.ratio_5.q_300
  value: 0.7931780312786656
  stderr: 0.0
- name: closure.gamma.ratio_5.q_300
  value: 0.7902213453357181
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_300
  value: -0.10013136389261224
  stderr: 0.0010253477094257283
- name: model3_monte_carlo.gamma.ratio_5.q_1
  value: 0.3714199276500775
  stderr: 0.00018599040789477316
- name: model3_monte_carlo.gamma.ratio_5.q_10
  value: 0.6788832933188413
  stderr: 0.00027614669135174555
- name: model3_monte_carlo.gamma.ratio_5.q_100
  value: 0.7842356712775862
  stderr: 0.001223020103974411
- name: model2.n200.ratio_25.q_1
  value: 0.17764907740122848
  stderr: 0.00011056003447899786
- name: model2.n200.ratio_25.q_2
  value: 0.26996684132756327
  stderr: 0.00033781641175167156
- name: model2.n200.ratio_25.q_3
  value: 0.3366270662445738
  stderr: 0.00034058316187588714
- name: model2.n200.ratio_25.q_5
  value: 0.42568902792379143
  stderr: 0.00044897216121324253
- name: model2.n200.ratio_25.q_10
  value: 0.5377769065243806
  stderr: 0.0005539576869887388
  headline: true
- name: model2.n200.ratio_25.q_20
  value: 0.6199474453441325
  stderr: 0.0007887220385943297
- name: model2.n200.ratio_25.q_30
  value: 0.6506745301927704
  stderr: 0.0010190439398058693
- name: model2.n200.ratio_25.q_50
  value: 0.6762125588396302
  stderr: 0.0009604065842634753
- name: model2.n200.ratio_25.q_100
  value: 0.6826980845616007
  stderr: 0.0007792156960627348
  headline: true
- name: model2.n200.ratio_25.q_200
  value: 0.6577627734946087
  stderr: 0.0009350604081530415
- name: model2.n200.ratio_25.q_300
  value: 0.6261189384497287
  stderr: 0.0008218561499056505
- name: model2.n2000.ratio_25.q_1
  value: 0.17778479914191272
  stderr: 0.0001686307600092803
- name: model2.n2000.ratio_25.q_2
  value: 0.27112543165951747
  stderr: 0.0002962164032045028
- name: model2.n2000.ratio_25.q_3
  value: 0.3385472406011598
  stderr: 0.0003493922089247856
- name: model2.n2000.ratio_25.q_5
  value: 0.42915817941057127
  stderr: 0.000567362016483923
- name: model2.n2000.ratio_25.q_10
  value: 0.5434229430283216
  stderr: 0.0006443320497963188
  headline: true
- name: model2.n2000.ratio_25.q_20
  value: 0.6295557091670676
  stderr: 0.0007215267868971369
- name: model2.n2000.ratio_25.q_30
  value: 0.6671188912214204
  stderr: 0.0009735016309592339
- name: model2.n2000.ratio_25.q_50
  value: 0.6975128586907331
  stderr: 0.0009694375794899708
- name: model2.n2000.ratio_25.q_100
  value: 0.7208736573288019
  stderr: 0.0006952800012920063
  headline: true
- name: model2.n2000.ratio_25.q_200
  value: 0.7305346409326222
  stderr: 0.0006892425085487734
- name: model2.n2000.ratio_25.q_300
  value: 0.7332711592539046
  stderr: 0.0007097451376838603
- name: model3.gamma.ratio_25.q_1
  value: 0.22944302861224067
  stderr: 0.0
- name: closure.gamma.ratio_25.q_1
  value: 0.17794855719219443
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_1
  value: -0.051793951211012185
  stderr: 0.00011056003447899786
- name: model3.gamma.ratio_25.q_2
  value: 0.33951364446907545
  stderr: 0.0
- name: closure.gamma.ratio_25.q_2
  value: 0.27123375227977775
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_2
  value: -0.06954680314151218
  stderr: 0.00033781641175167156
- name: model3.gamma.ratio_25.q_3
  value: 0.41145481623985175
  stderr: 0.0
- name: closure.gamma.ratio_25.q_3
  value: 0.33852428643579735
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_3
  value: -0.07482774999527797
  stderr: 0.00034058316187588714
- name: model3.gamma.ratio_25.q_5
  value: 0.49980931004417034
  stderr: 0.0
- name: closure.gamma.ratio_25.q_5
  value: 0.4291114731906165
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_5
  value: -0.07412028212037891
  stderr: 0.00044897216121324253
- name: model3.gamma.ratio_25.q_10
  value: 0.5996479986247183
  stderr: 0.0
- name: closure.gamma.ratio_25.q_10
  value: 0.5437612196993097
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_10
  value: -0.0618710921003377
  stderr: 0.0005539576869887388
- name: model3.gamma.ratio_25.q_20
  value: 0.6678059518776752
  stderr: 0.0
- name: closure.gamma.ratio_25.q_20
  value: 0.6307992377364001
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_20
  value: -0.04785850653354273
  stderr: 0.0007887220385943297
- name: model3.gamma.ratio_25.q_30
  value: 0.6943706026679037
  stderr: 0.0
- name: closure.gamma.ratio_25.q_30
  value: 0.6669039609863154
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_30
  value: -0.043696072475133296
  stderr: 0.0010190439398058693
- name: model3.gamma.ratio_25.q_50
  value: 0.7172976560482027
  stderr: 0.0
- name: closure.gamma.ratio_25.q_50
  value: 0.699128301708986
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_50
  value: -0.04108509720857256
  stderr: 0.0009604065842634753
- name: model3.gamma.ratio_25.q_100
  value: 0.7355757176821446
  stderr: 0.0
- name: closure.gamma.ratio_25.q_100
  value: 0.7255577650488529
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_100
  value: -0.05287763312054383
  stderr: 0.0007792156960627348
- name: model3.gamma.ratio_25.q_200
  value: 0.7450897577309938
  stderr: 0.0
- name: closure.gamma.ratio_25.q_200
  value: 0.7395835764415627
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_200
  value: -0.08732698423638519
  stderr: 0.0009350604081530415
- name: model3.gamma.ratio_25.q_300
  value: 0.7483192059523197
  stderr: 0.0
- name: closure.gamma.ratio_25.q_300
  value: 0.7443872576321006
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_300
  value: -0.12220026750259105
  stderr: 0.0008218561499056505
- name: model3_monte_carlo.gamma.ratio_25.q_1
  value: 0.2296234188676991
  stderr: 0.00016568477367853005
- name: model3_monte_carlo.gamma.ratio_25.q_10
  value: 0.5993097438793318
  stderr: 0.0005405012572019619
- name: model3_monte_carlo.gamma.ratio_25.q_100
  value: 0.7338106295611351
  stderr: 0.0010426999247280426
- name: model2_before_heating.n200.ratio_1.q_1
  value: 0.9774256771644083
  stderr: 0.0004735231704128163
- name: model2_event_average.n200.ratio_1.q_1
  value: 0.9775368088099904
  stderr: 0.00047342477800471183
- name: model2_peculiar.n200.ratio_1.q_1
  value: 0.9842592999346887
  stderr: 0.0004704350369744602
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
  value: 0.9675269538183536
  stderr: 0.0005556449644727014
- name: model2_event_average.n200.ratio_1.q_2
  value: 0.9677073916228328
  stderr: 0.0005559230399734221
- name: model2_peculiar.n200.ratio_1.q_2
  value: 0.9744070594906694
  stderr: 0.0005463611946897439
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
  value: 0.9591736226597293
  stderr: 0.0008522304092682621
- name: model2_event_average.n200.ratio_1.q_3
  value: 0.9594046460181451
  stderr: 0.0008534605136043047
- name: model2_peculiar.n200.ratio_1.q_3
  value: 0.9661587132491879
  stderr: 0.0008773458342931532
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
  value: 0.9491134791025008
  stderr: 0.0007042412443024437
- name: model2_event_average.n200.ratio_1.q_5
  value: 0.9494128287017128
  stderr: 0.0007025847217955048
- name: model2_peculiar.n200.ratio_1.q_5
  value: 0.956345309385124
  stderr: 0.000696658816070136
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
  value: 0.9385931605159988
  stderr: 0.0013487041756574754
- name: model2_event_average.n200.ratio_1.q_10
  value: 0.9390278158841309
  stderr: 0.0013521169918073491
- name: model2_peculiar.n200.ratio_1.q_10
  value: 0.9465541268798531
  stderr: 0.001361010553210417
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
  value: 0.931067554210463
  stderr: 0.001295117876252108
- name: model2_event_average.n200.ratio_1.q_20
  value: 0.9317281131701041
  stderr: 0.0012894985505664785
- name: model2_peculiar.n200.ratio_1.q_20
  value: 0.9404490040137689
  stderr: 0.0012782034702493923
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
  value: 0.9258098323086855
  stderr: 0.0011750857809502088
- name: model2_event_average.n200.ratio_1.q_30
  value: 0.9265906131107441
  stderr: 0.0011888856680654562
- name: model2_peculiar.n200.ratio_1.q_30
  value: 0.9363141294407683
  stderr: 0.0012304825356057132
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
  value: 0.922943957801311
  stderr: 0.0013689791422941396
- name: model2_event_average.n200.ratio_1.q_50
  value: 0.924050265972832
  stderr: 0.001435453085437046
- name: model2_peculiar.n200.ratio_1.q_50
  value: 0.9367329934604387
  stderr: 0.0014493107631656193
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
  value: 0.9133467778897612
  stderr: 0.0012876210320131632
- name: model2_event_average.n200.ratio_1.q_100
  value: 0.9153514360765596
  stderr: 0.0013718139435308565
- name: model2_peculiar.n200.ratio_1.q_100
  value: 0.9338545819680443
  stderr: 0.0011875490373626423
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
  value: 0.8971767149801114
  stderr: 0.001368091841756522
- name: model2_event_average.n200.ratio_1.q_200
  value: 0.9016085695865708
  stderr: 0.0014067388155712321
- name: model2_peculiar.n200.ratio_1.q_200
  value: 0.9332195622487784
  stderr: 0.00119397511959151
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
  value: 0.884702605828473
  stderr: 0.0009705366632826488
- name: model2_event_average.n200.ratio_1.q_300
  value: 0.8918095477074501
  stderr: 0.0010138802873060427
- name: model2_peculiar.n200.ratio_1.q_300
  value: 0.9337341541418178
  stderr: 0.0008802746044924381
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
  value: 0.9792823789679599
  stderr: 0.0005593362430551265
- name: model2_event_average.n2000.ratio_1.q_1
  value: 0.9792933027879461
  stderr: 0.0005593048185996824
- name: model2_peculiar.n2000.ratio_1.q_1
  value: 0.9799520908726831
  stderr: 0.0005584317758088344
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
  value: 0.9658068180021383
  stderr: 0.000848843287076394
- name: model2_event_average.n2000.ratio_1.q_2
  value: 0.9658245489384558
  stderr: 0.000848960257993521
- name: model2_peculiar.n2000.ratio_1.q_2
  value: 0.9664892299976707
  stderr: 0.0008459778859651911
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
  value: 0.9575454821033971
  stderr: 0.0007823571379452326
- name: model2_event_average.n2000.ratio_1.q_3
  value: 0.9575680083835956
  stderr: 0.0007822310336577837
- name: model2_peculiar.n2000.ratio_1.q_3
  value: 0.9582474500379999
  stderr: 0.0007861234151689685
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
  value: 0.9493201894120943
  stderr: 0.0008090225860262092
- name: model2_event_average.n2000.ratio_1.q_5
  value: 0.9493494757816363
  stderr: 0.000808979158103262
- name: model2_peculiar.n2000.ratio_1.q_5
  value: 0.950013466591229
  stderr: 0.0008099960500087383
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
  value: 0.9411124100904
  stderr: 0.0012326458689283395
- name: model2_event_average.n2000.ratio_1.q_10
  value: 0.9411551378341606
  stderr: 0.0012322645966714024
- name: model2_peculiar.n2000.ratio_1.q_10
  value: 0.941853981607743
  stderr: 0.0012221689712019436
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
  value: 0.9340310139767379
  stderr: 0.0005908419540145458
- name: model2_event_average.n2000.ratio_1.q_20
  value: 0.9340930303072034
  stderr: 0.0005901098036930533
- name: model2_peculiar.n2000.ratio_1.q_20
  value: 0.934898205413075
  stderr: 0.000587990398301996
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
  value: 0.9310050543153351
  stderr: 0.0013507018600505427
- name: model2_event_average.n2000.ratio_1.q_30
  value: 0.9310845806369493
  stderr: 0.001350725704282779
- name: model2_peculiar.n2000.ratio_1.q_30
  value: 0.9320547257399652
  stderr: 0.0013468526932594173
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
  value: 0.9282848689735443
  stderr: 0.0010804522881065223
- name: model2_event_average.n2000.ratio_1.q_50
  value: 0.9284037615318617
  stderr: 0.0010843467258954376
- name: model2_peculiar.n2000.ratio_1.q_50
  value: 0.9295158925409968
  stderr: 0.0010841560786210842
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
  value: 0.9256434926626158
  stderr: 0.0005389762084470545
- name: model2_event_average.n2000.ratio_1.q_100
  value: 0.9258197370474007
  stderr: 0.0005425376807685924
- name: model2_peculiar.n2000.ratio_1.q_100
  value: 0.927713924134666
  stderr: 0.0006183723411322137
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
  value: 0.9241293987305733
  stderr: 0.0007462015885117743
- name: model2_event_average.n2000.ratio_1.q_200
  value: 0.9245073132857948
  stderr: 0.000748512525863566
- name: model2_peculiar.n2000.ratio_1.q_200
  value: 0.9272888860406328
  stderr: 0.0007229607367173202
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
  value: 0.9215849716577832
  stderr: 0.0010648109852008712
- name: model2_event_average.n2000.ratio_1.q_300
  value: 0.9220432115153935
  stderr: 0.0010749912740693846
- name: model2_peculiar.n2000.ratio_1.q_300
  value: 0.9265678622973104
  stderr: 0.0010038061717297976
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
  value: -0.0009826656699976066
  stderr: 0.0004730816422222441
- name: deviation.phase.n200.ratio_1.q_1
  value: 0.00011152270060055258
  stderr: 2.6643849928586776e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_1
  value: -0.00672249112469836
  stderr: 0.00004162181821433023
- name: deviation.left_over.n200.ratio_1.q_1
  value: 0.005628302754100201
  stderr: 0.0004704350369744602
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_1
  value: -0.006634100129929044
  stderr: 1.8820170444579926e-6
- name: deviation.total.n200.ratio_1.q_2
  value: 0.001064529409334769
  stderr: 0.0005577264818833447
- name: deviation.phase.n200.ratio_1.q_2
  value: 0.00018130711175090575
  stderr: 3.174202841770076e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_2
  value: -0.006699667867836601
  stderr: 0.000046376225638958314
- name: deviation.left_over.n200.ratio_1.q_2
  value: 0.007582890165420464
  stderr: 0.0005463611946897439
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_2
  value: -0.006594889145883576
  stderr: 2.2253424835366133e-6
- name: deviation.total.n200.ratio_1.q_3
  value: 0.0003057511463364637
  stderr: 0.0008541299666168991
- name: deviation.phase.n200.ratio_1.q_3
  value: 0.00023579129641593255
  stderr: 5.482581910348784e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_3
  value: -0.006754067231042771
  stderr: 0.00005089698673425383
- name: deviation.left_over.n200.ratio_1.q_3
  value: 0.006824027080963302
  stderr: 0.0008773458342931532
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_3
  value: -0.00656155657534685
  stderr: 3.4363052800984033e-6
- name: deviation.total.n200.ratio_1.q_5
  value: -0.0006571604364478123
  stderr: 0.0007024549027215104
- name: deviation.phase.n200.ratio_1.q_5
  value: 0.0003017939205318676
  stderr: 5.423264048304793e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_5
  value: -0.006932480683411124
  stderr: 0.00003891247556250896
- name: deviation.left_over.n200.ratio_1.q_5
  value: 0.005973526326431444
  stderr: 0.000696658816070136
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_5
  value: -0.0065211859199075795
  stderr: 2.848575888199545e-6
- name: deviation.total.n200.ratio_1.q_10
  value: -0.0011019494119858253
  stderr: 0.0013564500698458038
- name: deviation.phase.n200.ratio_1.q_10
  value: 0.00041353078814676536
  stderr: 0.00001547500035726201
- name: deviation.centre_of_mass.n200.ratio_1.q_10
  value: -0.007526310995722207
  stderr: 0.00012029396520886406
- name: deviation.left_over.n200.ratio_1.q_10
  value: 0.006010830795589617
  stderr: 0.001361010553210417
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_10
  value: -0.00647892900797209
  stderr: 5.52155044874887e-6
- name: deviation.total.n200.ratio_1.q_20
  value: -0.0016626526589285096
  stderr: 0.0012921798181776735
- name: deviation.phase.n200.ratio_1.q_20
  value: 0.0006180020659807273
  stderr: 0.00002498179502776946
- name: deviation.centre_of_mass.n200.ratio_1.q_20
  value: -0.008720890843664786
  stderr: 0.0001942058189256739
- name: deviation.left_over.n200.ratio_1.q_20
  value: 0.006440236118755549
  stderr: 0.0012782034702493923
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_20
  value: -0.006449044754619937
  stderr: 5.292316838090804e-6
- name: deviation.total.n200.ratio_1.q_30
  value: -0.004110405809435891
  stderr: 0.0011739299937482792
- name: deviation.phase.n200.ratio_1.q_30
  value: 0.000798247988456291
  stderr: 0.00004772800703644612
- name: deviation.centre_of_mass.n200.ratio_1.q_30
  value: -0.009723516330024218
  stderr: 0.0001965277924712141
- name: deviation.left_over.n200.ratio_1.q_30
  value: 0.004814862532132036
  stderr: 0.0012304825356057132
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_30
  value: -0.006427922476855086
  stderr: 4.896565820052895e-6
- name: deviation.total.n200.ratio_1.q_50
  value: -0.004082095022094334
  stderr: 0.0014716068336402249
- name: deviation.phase.n200.ratio_1.q_50
  value: 0.0012175729830838922
  stderr: 0.00007816024929346414
- name: deviation.centre_of_mass.n200.ratio_1.q_50
  value: -0.012682727487606682
  stderr: 0.00036179197781273354
- name: deviation.left_over.n200.ratio_1.q_50
  value: 0.007383059482428456
  stderr: 0.0014493107631656193
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_50
  value: -0.006417450681088899
  stderr: 5.92234040631682e-6
- name: deviation.total.n200.ratio_1.q_100
  value: -0.009805673556634531
  stderr: 0.0014764021486605397
  headline: true
- name: deviation.phase.n200.ratio_1.q_100
  value: 0.0024901775863678255
  stderr: 0.00016573641926114413
  headline: true
- name: deviation.centre_of_mass.n200.ratio_1.q_100
  value: -0.018503145891484718
  stderr: 0.00038519414565638756
  headline: true
- name: deviation.left_over.n200.ratio_1.q_100
  value: 0.0062072947484823615
  stderr: 0.0011875490373626423
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_100
  value: -0.0063814549336638215
  stderr: 5.693348693836166e-6
  headline: true
- name: deviation.total.n200.ratio_1.q_200
  value: -0.020597473883135042
  stderr: 0.0015226628764229574
- name: deviation.phase.n200.ratio_1.q_200
  value: 0.004558770031733106
  stderr: 0.0002306690176188752
- name: deviation.centre_of_mass.n200.ratio_1.q_200
  value: -0.03161099266220768
  stderr: 0.000728075321315669
- name: deviation.left_over.n200.ratio_1.q_200
  value: 0.006454748747339534
  stderr: 0.00119397511959151
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_200
  value: -0.006324153170504498
  stderr: 5.892680853945663e-6
- name: deviation.total.n200.ratio_1.q_300
  value: -0.026789262330682906
  stderr: 0.001145972827406003
- name: deviation.phase.n200.ratio_1.q_300
  value: 0.007867042303919658
  stderr: 0.0003453038824372086
- name: deviation.centre_of_mass.n200.ratio_1.q_300
  value: -0.041924606434367684
  stderr: 0.0009058724687497163
- name: deviation.left_over.n200.ratio_1.q_300
  value: 0.00726830179976512
  stderr: 0.0008802746044924381
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_300
  value: -0.006282971032340878
  stderr: 4.2749880540270735e-6
- name: model2_before_heating.n200.ratio_5.q_1
  value: 0.3270510133407699
  stderr: 0.00015877260810735332
- name: model2_event_average.n200.ratio_5.q_1
  value: 0.3263259552300417
  stderr: 0.00015855692122175466
- name: model2_peculiar.n200.ratio_5.q_1
  value: 0.32955269792144676
  stderr: 0.00015404608311727586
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
  value: 0.4101431969149595
  stderr: 0.000444766714130242
- name: model2_event_average.n200.ratio_5.q_2
  value: 0.4088184478290202
  stderr: 0.00044415961927138196
- name: model2_peculiar.n200.ratio_5.q_2
  value: 0.412480658815535
  stderr: 0.00045411031042384036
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
  value: 0.46757807009259944
  stderr: 0.00032811684202842977
- name: model2_event_average.n200.ratio_5.q_3
  value: 0.46575469974605294
  stderr: 0.0003261881380225713
- name: model2_peculiar.n200.ratio_5.q_3
  value: 0.46978140226428555
  stderr: 0.00033285698124972636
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
  value: 0.5441486234271172
  stderr: 0.0005245031558306607
- name: model2_event_average.n200.ratio_5.q_5
  value: 0.5415095492684829
  stderr: 0.0005207292700087089
- name: model2_peculiar.n200.ratio_5.q_5
  value: 0.5461294817911438
  stderr: 0.0005529054580787159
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
  value: 0.6380254359161577
  stderr: 0.0007688443716525308
- name: model2_event_average.n200.ratio_5.q_10
  value: 0.6338498095188647
  stderr: 0.0007599953669452795
- name: model2_peculiar.n200.ratio_5.q_10
  value: 0.6395654084674891
  stderr: 0.0007951458807705364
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
  value: 0.7070040803390314
  stderr: 0.0006878518516046531
- name: model2_event_average.n200.ratio_5.q_20
  value: 0.7005009180822489
  stderr: 0.0006793420820203731
- name: model2_peculiar.n200.ratio_5.q_20
  value: 0.7081193758348644
  stderr: 0.0006710700720578115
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
  value: 0.7372322198301708
  stderr: 0.0005980044893680776
- name: model2_event_average.n200.ratio_5.q_30
  value: 0.7286268624041327
  stderr: 0.0005904268897847709
- name: model2_peculiar.n200.ratio_5.q_30
  value: 0.7378992515869485
  stderr: 0.0006231582647790839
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
  value: 0.7618554739923565
  stderr: 0.0008130125395534515
- name: model2_event_average.n200.ratio_5.q_50
  value: 0.7495369586307489
  stderr: 0.0008047774419306225
- name: model2_peculiar.n200.ratio_5.q_50
  value: 0.7609920624913293
  stderr: 0.0009499423289516376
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
  value: 0.7829538890871184
  stderr: 0.0008501427747517632
- name: model2_event_average.n200.ratio_5.q_100
  value: 0.762252876591601
  stderr: 0.0008530790097002284
- name: model2_peculiar.n200.ratio_5.q_100
  value: 0.7810094878195674
  stderr: 0.0008475487959868238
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
  value: 0.7948338775545203
  stderr: 0.0012927056536622334
- name: model2_event_average.n200.ratio_5.q_200
  value: 0.7600024995801102
  stderr: 0.0011392962260419086
- name: model2_peculiar.n200.ratio_5.q_200
  value: 0.7918783789839547
  stderr: 0.0004885906789148972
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
  value: 0.7994546447417815
  stderr: 0.0013710673646218725
- name: model2_event_average.n200.ratio_5.q_300
  value: 0.7530970255452639
  stderr: 0.0011667004418102402
- name: model2_peculiar.n200.ratio_5.q_300
  value: 0.7962073534539853
  stderr: 0.0005993205393418926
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
  value: 0.3255282369766671
  stderr: 0.0001667189483465713
- name: model2_event_average.n2000.ratio_5.q_1
  value: 0.32545610676221526
  stderr: 0.00016667341890641292
- name: model2_peculiar.n2000.ratio_5.q_1
  value: 0.32578469221615836
  stderr: 0.00016607673508279322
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
  value: 0.4087561720861979
  stderr: 0.000266841422228953
- name: model2_event_average.n2000.ratio_5.q_2
  value: 0.4086247698370174
  stderr: 0.0002667834031240243
- name: model2_peculiar.n2000.ratio_5.q_2
  value: 0.4089769584797213
  stderr: 0.00026850200962555415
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
  value: 0.4653053983770374
  stderr: 0.0005701210133285142
- name: model2_event_average.n2000.ratio_5.q_3
  value: 0.4651238876346737
  stderr: 0.0005698626826660488
- name: model2_peculiar.n2000.ratio_5.q_3
  value: 0.465521132832625
  stderr: 0.0005686917131536216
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
  value: 0.5420317752934365
  stderr: 0.0005226595873368181
- name: model2_event_average.n2000.ratio_5.q_5
  value: 0.5417678393552392
  stderr: 0.0005222072248923126
- name: model2_peculiar.n2000.ratio_5.q_5
  value: 0.5422470466304427
  stderr: 0.0005225293898922082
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
  value: 0.6347561985263469
  stderr: 0.00040794519726715714
- name: model2_event_average.n2000.ratio_5.q_10
  value: 0.6343386064603169
  stderr: 0.00040725611082504515
- name: model2_peculiar.n2000.ratio_5.q_10
  value: 0.6348964322449467
  stderr: 0.0004222449771935296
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
  value: 0.7034067666885223
  stderr: 0.0005752167633127012
- name: model2_event_average.n2000.ratio_5.q_20
  value: 0.7027465296626847
  stderr: 0.0005742900834744027
- name: model2_peculiar.n2000.ratio_5.q_20
  value: 0.7034667012304237
  stderr: 0.0005756919256671158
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
  value: 0.7313125971435286
  stderr: 0.000811085197686367
- name: model2_event_average.n2000.ratio_5.q_30
  value: 0.7304403790850915
  stderr: 0.0008100829129787846
- name: model2_peculiar.n2000.ratio_5.q_30
  value: 0.73124031619098
  stderr: 0.0008109006018609268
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
  value: 0.7568646947748592
  stderr: 0.001009628435817389
- name: model2_event_average.n2000.ratio_5.q_50
  value: 0.7555898554742181
  stderr: 0.001005810674600877
- name: model2_peculiar.n2000.ratio_5.q_50
  value: 0.7568226013222232
  stderr: 0.001019242278894028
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
  value: 0.7772943430857614
  stderr: 0.0008408794606133917
- name: model2_event_average.n2000.ratio_5.q_100
  value: 0.7750445010467074
  stderr: 0.0008353425120725975
- name: model2_peculiar.n2000.ratio_5.q_100
  value: 0.7770012005232518
  stderr: 0.000806691742643093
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
  value: 0.787255154568384
  stderr: 0.0007930227996207535
- name: model2_event_average.n2000.ratio_5.q_200
  value: 0.7831188760316801
  stderr: 0.0007787864570078098
- name: model2_peculiar.n2000.ratio_5.q_200
  value: 0.7866751663018985
  stderr: 0.0006690048122926358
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
  value: 0.7919172180030849
  stderr: 0.0006058314521967546
- name: model2_event_average.n2000.ratio_5.q_300
  value: 0.7859346749808652
  stderr: 0.0005976717050154904
- name: model2_peculiar.n2000.ratio_5.q_300
  value: 0.7902301456632889
  stderr: 0.0006209528459711117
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
  value: -0.0003239623122848201
  stderr: 0.00015844607031455238
- name: deviation.phase.n200.ratio_5.q_1
  value: -0.0007235044087677278
  stderr: 5.926122240159616e-7
- name: deviation.centre_of_mass.n200.ratio_5.q_1
  value: -0.003226742691405049
  stderr: 0.000015811572470839767
- name: deviation.left_over.n200.ratio_5.q_1
  value: 0.0036262847878879567
  stderr: 0.00015404608311727586
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_1
  value: -0.003448458113127162
  stderr: 9.210987222838057e-7
- name: deviation.total.n200.ratio_5.q_2
  value: -0.000520215976932914
  stderr: 0.00044315167005587057
- name: deviation.phase.n200.ratio_5.q_2
  value: -0.0013202366345672067
  stderr: 2.162207101790407e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_2
  value: -0.003662210986514758
  stderr: 0.000027115776914979108
- name: deviation.left_over.n200.ratio_5.q_2
  value: 0.004462231644149051
  stderr: 0.00045411031042384036
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_2
  value: -0.003918084489585527
  stderr: 2.476931290469886e-6
- name: deviation.total.n200.ratio_5.q_3
  value: -0.001834543834620339
  stderr: 0.0003240742350154132
- name: deviation.phase.n200.ratio_5.q_3
  value: -0.0018184004145663235
  stderr: 3.2263200964183635e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_3
  value: -0.004026702518232617
  stderr: 0.00003673148614093002
- name: deviation.left_over.n200.ratio_5.q_3
  value: 0.004010559098178601
  stderr: 0.00033285698124972636
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_3
  value: -0.0042310301490446345
  stderr: 1.7666939524202874e-6
- name: deviation.total.n200.ratio_5.q_5
  value: -0.00278609193549173
  stderr: 0.0005173352014253824
- name: deviation.phase.n200.ratio_5.q_5
  value: -0.002641763478145598
  stderr: 5.524451601187041e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_5
  value: -0.004619932522660908
  stderr: 0.000046397589007898366
- name: deviation.left_over.n200.ratio_5.q_5
  value: 0.0044756040653147755
  stderr: 0.0005529054580787159
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_5
  value: -0.004633245859274826
  stderr: 2.7092019999563756e-6
- name: deviation.total.n200.ratio_5.q_10
  value: -0.005099318362609462
  stderr: 0.000756660380406892
- name: deviation.phase.n200.ratio_5.q_10
  value: -0.004197322622379485
  stderr: 0.00001121363112477655
- name: deviation.centre_of_mass.n200.ratio_5.q_10
  value: -0.00571559894862439
  stderr: 0.00008811707536289473
- name: deviation.left_over.n200.ratio_5.q_10
  value: 0.0048136032083944125
  stderr: 0.0007951458807705364
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_10
  value: -0.005101654729011695
  stderr: 3.7563446450099776e-6
- name: deviation.total.n200.ratio_5.q_20
  value: -0.009424295308162023
  stderr: 0.0006659552063080915
- name: deviation.phase.n200.ratio_5.q_20
  value: -0.006596962693738662
  stderr: 0.00002280002023570164
- name: deviation.centre_of_mass.n200.ratio_5.q_20
  value: -0.007618457752615493
  stderr: 0.00011405429611699027
- name: deviation.left_over.n200.ratio_5.q_20
  value: 0.004791125138192132
  stderr: 0.0006710700720578115
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_20
  value: -0.005424828573863061
  stderr: 3.2302025458818814e-6
- name: deviation.total.n200.ratio_5.q_30
  value: -0.011365709713577088
  stderr: 0.0005732921921205463
- name: deviation.phase.n200.ratio_5.q_30
  value: -0.008731125866530132
  stderr: 0.00002998724598363116
- name: deviation.centre_of_mass.n200.ratio_5.q_30
  value: -0.00927238918281581
  stderr: 0.0001590627345828689
- name: deviation.left_over.n200.ratio_5.q_30
  value: 0.006637805335768854
  stderr: 0.0006231582647790839
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_30
  value: -0.0055574509493334645
  stderr: 2.7606655302400684e-6
- name: deviation.total.n200.ratio_5.q_50
  value: -0.019177046542979914
  stderr: 0.0007854383827606574
- name: deviation.phase.n200.ratio_5.q_50
  value: -0.012769989841827534
  stderr: 0.00005431553249357864
- name: deviation.centre_of_mass.n200.ratio_5.q_50
  value: -0.011455103860580462
  stderr: 0.0003416785773792095
- name: deviation.left_over.n200.ratio_5.q_50
  value: 0.005048047159428082
  stderr: 0.0009499423289516376
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_50
  value: -0.0056546050681477444
  stderr: 3.7155332689504364e-6
- name: deviation.total.n200.ratio_5.q_100
  value: -0.03613814226751477
  stderr: 0.0007925133914293752
  headline: true
- name: deviation.phase.n200.ratio_5.q_100
  value: -0.02237561480351624
  stderr: 0.00010786758370266621
  headline: true
- name: deviation.centre_of_mass.n200.ratio_5.q_100
  value: -0.018756611227966347
  stderr: 0.0002566916598935548
  headline: true
- name: deviation.left_over.n200.ratio_5.q_100
  value: 0.004994083763967816
  stderr: 0.0008475487959868238
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_100
  value: -0.005713084914946487
  stderr: 3.90799830655612e-6
  headline: true
- name: deviation.total.n200.ratio_5.q_200
  value: -0.06795684887138032
  stderr: 0.0010565980452672465
- name: deviation.phase.n200.ratio_5.q_200
  value: -0.04135477709295099
  stderr: 0.00021630860606194715
- name: deviation.centre_of_mass.n200.ratio_5.q_200
  value: -0.03187587940384451
  stderr: 0.000902523139237631
- name: deviation.left_over.n200.ratio_5.q_200
  value: 0.005273807625415183
  stderr: 0.0004885906789148972
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_200
  value: -0.005702768695867055
  stderr: 5.226390901684567e-6
- name: deviation.total.n200.ratio_5.q_300
  value: -0.09717467794966472
  stderr: 0.0010253477094257283
- name: deviation.phase.n200.ratio_5.q_300
  value: -0.06005035815921056
  stderr: 0.00024286670254863987
- name: deviation.centre_of_mass.n200.ratio_5.q_300
  value: -0.04311032790872138
  stderr: 0.0009169659063876144
- name: deviation.left_over.n200.ratio_5.q_300
  value: 0.0059860081182672165
  stderr: 0.0005993205393418926
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_300
  value: -0.0056710235088303085
  stderr: 5.374783641824264e-6
- name: model2_before_heating.n200.ratio_25.q_1
  value: 0.1792760556897484
  stderr: 0.00011109967076776542
- name: model2_event_average.n200.ratio_25.q_1
  value: 0.1784611962898813
  stderr: 0.00011093567292326066
- name: model2_peculiar.n200.ratio_25.q_1
  value: 0.18071656031754302
  stderr: 0.00011352227665896271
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
  value: 0.27301334614069966
  stderr: 0.00034100127212861506
- name: model2_event_average.n200.ratio_25.q_2
  value: 0.27148795450593904
  stderr: 0.00033933363569420597
- name: model2_peculiar.n200.ratio_25.q_2
  value: 0.2742364502133042
  stderr: 0.00034144140248133087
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
  value: 0.34091363325688656
  stderr: 0.00034501935766659216
- name: model2_event_average.n200.ratio_25.q_3
  value: 0.3387663879911802
  stderr: 0.0003428457830650341
- name: model2_peculiar.n200.ratio_25.q_3
  value: 0.341937733802511
  stderr: 0.00034625830385430007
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
  value: 0.4320901983468286
  stderr: 0.0004554608463671576
- name: model2_event_average.n200.ratio_25.q_5
  value: 0.42889038790522105
  stderr: 0.0004538776819490302
- name: model2_peculiar.n200.ratio_25.q_5
  value: 0.4328015964876073
  stderr: 0.0004328945125750167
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
  value: 0.5482837969449628
  stderr: 0.0005611415053421981
- name: model2_event_average.n200.ratio_25.q_10
  value: 0.5430331954114925
  stderr: 0.000557629884160843
- name: model2_peculiar.n200.ratio_25.q_10
  value: 0.5481990405142074
  stderr: 0.0005654102620899432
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
  value: 0.6368623713572562
  stderr: 0.0008134649092099922
- name: model2_event_average.n200.ratio_25.q_20
  value: 0.6284235910523033
  stderr: 0.0007996519587860937
- name: model2_peculiar.n200.ratio_25.q_20
  value: 0.6352526190113554
  stderr: 0.0007971204358558779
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
  value: 0.6731191643440742
  stderr: 0.0010635543173729521
- name: model2_event_average.n200.ratio_25.q_30
  value: 0.6619693338981039
  stderr: 0.0010463177584222338
- name: model2_peculiar.n200.ratio_25.q_30
  value: 0.6703870999210824
  stderr: 0.0010531327488025803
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
  value: 0.7091296714756449
  stderr: 0.0010099851653707858
- name: model2_event_average.n200.ratio_25.q_50
  value: 0.6929802078552693
  stderr: 0.0009652523961463337
- name: model2_peculiar.n200.ratio_25.q_50
  value: 0.7043209536043347
  stderr: 0.0010763822882562534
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
  value: 0.7399369946360922
  stderr: 0.0008657864396998341
- name: model2_event_average.n200.ratio_25.q_100
  value: 0.7122961498859203
  stderr: 0.0008256907103711058
- name: model2_peculiar.n200.ratio_25.q_100
  value: 0.7307029530205599
  stderr: 0.000813099997699537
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
  value: 0.7589469528922639
  stderr: 0.0012178275998894709
- name: model2_event_average.n200.ratio_25.q_200
  value: 0.7121316061101135
  stderr: 0.0010931017914235885
- name: model2_peculiar.n200.ratio_25.q_200
  value: 0.7442621389352455
  stderr: 0.0006963356715465298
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
  value: 0.7667112690021614
  stderr: 0.0013346410531936358
- name: model2_event_average.n200.ratio_25.q_300
  value: 0.7051265454607564
  stderr: 0.0011680153082927046
- name: model2_peculiar.n200.ratio_25.q_300
  value: 0.7491383029081262
  stderr: 0.0005709603193559325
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
  value: 0.17794647666400581
  stderr: 0.00016867154775823025
- name: model2_event_average.n2000.ratio_25.q_1
  value: 0.17786564656327689
  stderr: 0.00016865810205851878
- name: model2_peculiar.n2000.ratio_25.q_1
  value: 0.17808899160147124
  stderr: 0.0001674501721127949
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
  value: 0.27142889812257404
  stderr: 0.0002964268926942488
- name: model2_event_average.n2000.ratio_25.q_2
  value: 0.27127728012806673
  stderr: 0.0002963122199164708
- name: model2_peculiar.n2000.ratio_25.q_2
  value: 0.2715464389637019
  stderr: 0.00029705987073999044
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
  value: 0.3389750934097611
  stderr: 0.00034978014684776897
- name: model2_event_average.n2000.ratio_25.q_3
  value: 0.33876097040876485
  stderr: 0.0003496124061663949
- name: model2_peculiar.n2000.ratio_25.q_3
  value: 0.33907574388587103
  stderr: 0.0003517272892881336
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
  value: 0.42979783330490023
  stderr: 0.0005683914779151768
- name: model2_event_average.n2000.ratio_25.q_5
  value: 0.42947779744788755
  stderr: 0.0005679484256427686
- name: model2_peculiar.n2000.ratio_25.q_5
  value: 0.4298612401732312
  stderr: 0.000568864786426393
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
  value: 0.544474529534144
  stderr: 0.0006455525861302264
- name: model2_event_average.n2000.ratio_25.q_10
  value: 0.5439480764778937
  stderr: 0.0006448166093013728
- name: model2_peculiar.n2000.ratio_25.q_10
  value: 0.544443579250971
  stderr: 0.000641569791953112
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
  value: 0.6312493013639016
  stderr: 0.000724249693599905
- name: model2_event_average.n2000.ratio_25.q_20
  value: 0.6304026434596504
  stderr: 0.0007230432465878923
- name: model2_peculiar.n2000.ratio_25.q_20
  value: 0.6310067039170686
  stderr: 0.0007219533906344213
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
  value: 0.6693976082267739
  stderr: 0.0009771186058339606
- name: model2_event_average.n2000.ratio_25.q_30
  value: 0.6682645305189497
  stderr: 0.0009748729550320634
- name: model2_peculiar.n2000.ratio_25.q_30
  value: 0.6690884467008629
  stderr: 0.0010062030333247987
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
  value: 0.7008803541524244
  stderr: 0.0009761690948328428
- name: model2_event_average.n2000.ratio_25.q_50
  value: 0.6991956779134466
  stderr: 0.000973997649195613
- name: model2_peculiar.n2000.ratio_25.q_50
  value: 0.7004426073311074
  stderr: 0.000981168256019766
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
  value: 0.7268306523962293
  stderr: 0.0007044893362328455
- name: model2_event_average.n2000.ratio_25.q_100
  value: 0.7238605697833198
  stderr: 0.0007001976627216524
- name: model2_peculiar.n2000.ratio_25.q_100
  value: 0.7258639451070018
  stderr: 0.0007118910866837767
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
  value: 0.741598133476526
  stderr: 0.0007040318897750286
- name: model2_event_average.n2000.ratio_25.q_200
  value: 0.7360944430516377
  stderr: 0.0006922491100114789
- name: model2_peculiar.n2000.ratio_25.q_200
  value: 0.7393462613734617
  stderr: 0.0006565817675159496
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
  value: 0.7494631343461164
  stderr: 0.0007373341804319344
- name: model2_event_average.n2000.ratio_25.q_300
  value: 0.7414228954750995
  stderr: 0.0007231534835785371
- name: model2_peculiar.n2000.ratio_25.q_300
  value: 0.7455681028585227
  stderr: 0.0006746808204208893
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
  value: -0.0002994797909659508
  stderr: 0.00011056003447899786
- name: deviation.phase.n200.ratio_25.q_1
  value: -0.0008121188886528186
  stderr: 5.872185041659262e-7
- name: deviation.centre_of_mass.n200.ratio_25.q_1
  value: -0.002255364027661716
  stderr: 0.000012199575678427369
- name: deviation.left_over.n200.ratio_25.q_1
  value: 0.0027680031253485837
  stderr: 0.00011352227665896271
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_1
  value: -0.002558637764451477
  stderr: 6.907274782271536e-7
- name: deviation.total.n200.ratio_25.q_2
  value: -0.001266910952214484
  stderr: 0.00033781641175167156
- name: deviation.phase.n200.ratio_25.q_2
  value: -0.001521113178375777
  stderr: 2.1451518217817905e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_2
  value: -0.0027484957073651284
  stderr: 0.000016869371609971945
- name: deviation.left_over.n200.ratio_25.q_2
  value: 0.0030026979335264214
  stderr: 0.00034144140248133087
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_2
  value: -0.0031256492231032107
  stderr: 2.023760725749386e-6
- name: deviation.total.n200.ratio_25.q_3
  value: -0.0018972201912235698
  stderr: 0.00034058316187588714
- name: deviation.phase.n200.ratio_25.q_3
  value: -0.002139321746606415
  stderr: 2.9661919699842464e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_3
  value: -0.003171345811330828
  stderr: 0.000021067453401724697
- name: deviation.left_over.n200.ratio_25.q_3
  value: 0.0034134473667136733
  stderr: 0.00034625830385430007
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_3
  value: -0.0035205096302858285
  stderr: 1.979653396452054e-6
- name: deviation.total.n200.ratio_25.q_5
  value: -0.0034224452668250582
  stderr: 0.00044897216121324253
- name: deviation.phase.n200.ratio_25.q_5
  value: -0.003201359981429619
  stderr: 6.3932788802294255e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_5
  value: -0.00391120858238625
  stderr: 0.000040800931324642794
- name: deviation.left_over.n200.ratio_25.q_5
  value: 0.0036901232969908104
  stderr: 0.0004328945125750167
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_5
  value: -0.004029451198064693
  stderr: 2.5054444378740655e-6
- name: deviation.total.n200.ratio_25.q_10
  value: -0.00598431317492909
  stderr: 0.0005539576869887388
- name: deviation.phase.n200.ratio_25.q_10
  value: -0.005256288887111937
  stderr: 8.361779785167087e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_10
  value: -0.005165845102714894
  stderr: 0.000054920186740357155
- name: deviation.left_over.n200.ratio_25.q_10
  value: 0.004437820814897742
  stderr: 0.0005654102620899432
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_10
  value: -0.004641169673854084
  stderr: 2.898791267140579e-6
- name: deviation.total.n200.ratio_25.q_20
  value: -0.010851792392267634
  stderr: 0.0007887220385943297
- name: deviation.phase.n200.ratio_25.q_20
  value: -0.00847614570817079
  stderr: 0.00002071305955385567
- name: deviation.centre_of_mass.n200.ratio_25.q_20
  value: -0.0068290279590521585
  stderr: 0.000088956490303088
- name: deviation.left_over.n200.ratio_25.q_20
  value: 0.004453381274955315
  stderr: 0.0007971204358558779
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_20
  value: -0.005074793698709779
  stderr: 3.96457165782152e-6
- name: deviation.total.n200.ratio_25.q_30
  value: -0.016229430793544997
  stderr: 0.0010190439398058693
- name: deviation.phase.n200.ratio_25.q_30
  value: -0.011294803705333423
  stderr: 0.00004012831465834317
- name: deviation.centre_of_mass.n200.ratio_25.q_30
  value: -0.008417766022978501
  stderr: 0.00019690402685405454
- name: deviation.left_over.n200.ratio_25.q_30
  value: 0.0034831389347669273
  stderr: 0.0010531327488025803
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_30
  value: -0.005239524542942187
  stderr: 5.088659126767026e-6
- name: deviation.total.n200.ratio_25.q_50
  value: -0.022915742869355826
  stderr: 0.0009604065842634753
- name: deviation.phase.n200.ratio_25.q_50
  value: -0.016767649015639097
  stderr: 0.00004403777735324009
- name: deviation.centre_of_mass.n200.ratio_25.q_50
  value: -0.011340745749065406
  stderr: 0.0003640229934212115
- name: deviation.left_over.n200.ratio_25.q_50
  value: 0.005192651895348677
  stderr: 0.0010763822882562534
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_50
  value: -0.005388988733091238
  stderr: 4.610117019829196e-6
- name: deviation.total.n200.ratio_25.q_100
  value: -0.042859680487252194
  stderr: 0.0007792156960627348
  headline: true
- name: deviation.phase.n200.ratio_25.q_100
  value: -0.029598065324319522
  stderr: 0.00009826411476542625
  headline: true
- name: deviation.centre_of_mass.n200.ratio_25.q_100
  value: -0.018406803134639604
  stderr: 0.0003213165558239875
  headline: true
- name: deviation.left_over.n200.ratio_25.q_100
  value: 0.005145187971706933
  stderr: 0.000813099997699537
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_100
  value: -0.005480717840243954
  stderr: 3.8986541481853695e-6
  headline: true
- name: deviation.total.n200.ratio_25.q_200
  value: -0.08182080294695404
  stderr: 0.0009350604081530415
- name: deviation.phase.n200.ratio_25.q_200
  value: -0.05436883261550485
  stderr: 0.00019515567993293433
- name: deviation.centre_of_mass.n200.ratio_25.q_200
  value: -0.03213053282513201
  stderr: 0.0007264204347397136
- name: deviation.left_over.n200.ratio_25.q_200
  value: 0.004678562493682814
  stderr: 0.0006963356715465298
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_200
  value: -0.005479940877712197
  stderr: 5.161792316202529e-6
- name: deviation.total.n200.ratio_25.q_300
  value: -0.1182683191823719
  stderr: 0.0008218561499056505
- name: deviation.phase.n200.ratio_25.q_300
  value: -0.07900760701102771
  stderr: 0.0004070435949543798
- name: deviation.centre_of_mass.n200.ratio_25.q_300
  value: -0.04401175744736985
  stderr: 0.000843475328399351
- name: deviation.left_over.n200.ratio_25.q_300
  value: 0.004751045276025656
  stderr: 0.0005709603193559325
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_300
  value: -0.005446792839942649
  stderr: 5.538581966976873e-6
- name: model2_heatings.h_1.ratio_1.q_100
  value: 0.9165624592599315
  stderr: 0.001073572216673401
- name: model2_heatings.h_2.ratio_1.q_100
  value: 0.9180221986562053
  stderr: 0.0009270329736944666
- name: model2_heatings.h_10.ratio_1.q_100
  value: 0.9295141906834276
  stderr: 0.001097826476308522
- name: model2_heatings_diff.h_1_minus_h_2.ratio_1
  value: -0.0014597393962737515
  stderr: 0.0014184313302835093
- name: model2_heatings_diff.h_1_minus_h_10.ratio_1
  value: -0.012951731423496038
  stderr: 0.0015355065211509283
- name: model2_heatings_diff.h_2_minus_h_10.ratio_1
  value: -0.011491992027222286
  stderr: 0.0014368761625139417
- name: model2_heatings.h_1.ratio_5.q_100
  value: 0.7518957673963076
  stderr: 0.0009115692710026461
- name: model2_heatings.h_2.ratio_5.q_100
  value: 0.741441625314141
  stderr: 0.000918924593151477
- name: model2_heatings.h_10.ratio_5.q_100
  value: 0.6397225932591716
  stderr: 0.0006825175624321757
- name: model2_heatings_diff.h_1_minus_h_2.ratio_5
  value: 0.010454142082166551
  stderr: 0.0012943650735920307
- name: model2_heatings_diff.h_1_minus_h_10.ratio_5
  value: 0.11217317413713601
  stderr: 0.0011387663319859147
- name: model2_heatings_diff.h_2_minus_h_10.ratio_5
  value: 0.10171903205496946
  stderr: 0.0011446626712385472
- name: model2_heatings.h_1.ratio_25.q_100
  value: 0.6972618546958177
  stderr: 0.0008681149580278852
- name: model2_heatings.h_2.ratio_25.q_100
  value: 0.6828497958157088
  stderr: 0.0007458536588299458
- name: model2_heatings.h_10.ratio_25.q_100
  value: 0.5554322320267463
  stderr: 0.00039159880711651647
- name: model2_heatings_diff.h_1_minus_h_2.ratio_25
  value: 0.01441205888010888
  stderr: 0.0011445179163044037
- name: model2_heatings_diff.h_1_minus_h_10.ratio_25
  value: 0.1418296226690714
  stderr: 0.0009523514089278367
- name: model2_heatings_diff.h_2_minus_h_10.ratio_25
  value: 0.12741756378896252
  stderr: 0.0008424056660096107
