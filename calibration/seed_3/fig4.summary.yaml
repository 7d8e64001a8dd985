target: fig4
quality: paper
seed: 9025019568321084750
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig4.yaml
overrides:
- seed=9025019568321084750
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
  value: 0.9779682533943078
  stderr: 0.0005260867884527977
- name: model2.n200.ratio_1.q_2
  value: 0.9668435738887697
  stderr: 0.0006715536197531306
- name: model2.n200.ratio_1.q_3
  value: 0.9598058385318069
  stderr: 0.0008294721574116754
- name: model2.n200.ratio_1.q_5
  value: 0.9501977185282907
  stderr: 0.000782673236619569
- name: model2.n200.ratio_1.q_10
  value: 0.9398048901774352
  stderr: 0.0010794249469634296
  headline: true
- name: model2.n200.ratio_1.q_20
  value: 0.9327788238005255
  stderr: 0.001224229832394579
- name: model2.n200.ratio_1.q_30
  value: 0.9294759493261722
  stderr: 0.001171832360037891
- name: model2.n200.ratio_1.q_50
  value: 0.9241779995427912
  stderr: 0.0016390653206117187
- name: model2.n200.ratio_1.q_100
  value: 0.9163763521971388
  stderr: 0.0012287166734038105
  headline: true
- name: model2.n200.ratio_1.q_200
  value: 0.9067709335369017
  stderr: 0.0012241966241319248
- name: model2.n200.ratio_1.q_300
  value: 0.892747219233517
  stderr: 0.001121098265474632
- name: model2.n2000.ratio_1.q_1
  value: 0.9787482211434121
  stderr: 0.0007396448180547554
- name: model2.n2000.ratio_1.q_2
  value: 0.9669537813906908
  stderr: 0.0008087392281570079
- name: model2.n2000.ratio_1.q_3
  value: 0.9592925532268546
  stderr: 0.0008321040056407295
- name: model2.n2000.ratio_1.q_5
  value: 0.9505401053893491
  stderr: 0.0010082257134593376
- name: model2.n2000.ratio_1.q_10
  value: 0.9400263857945549
  stderr: 0.000980329856633793
  headline: true
- name: model2.n2000.ratio_1.q_20
  value: 0.9321991503659003
  stderr: 0.0008474562291898849
- name: model2.n2000.ratio_1.q_30
  value: 0.9312379132883387
  stderr: 0.0011434473882947838
- name: model2.n2000.ratio_1.q_50
  value: 0.9264579168489551
  stderr: 0.0014112679271155249
- name: model2.n2000.ratio_1.q_100
  value: 0.9267645675221468
  stderr: 0.0012921712761440908
  headline: true
- name: model2.n2000.ratio_1.q_200
  value: 0.9244019834184678
  stderr: 0.0009999280787508712
- name: model2.n2000.ratio_1.q_300
  value: 0.9230237462630594
  stderr: 0.0009183370266449945
- name: model3.gamma.ratio_1.q_1
  value: 0.9718906410000178
  stderr: 0.0
- name: closure.gamma.ratio_1.q_1
  value: 0.9786309971805885
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_1
  value: 0.006077612394290055
  stderr: 0.0005260867884527977
- name: model3.gamma.ratio_1.q_2
  value: 0.959230213520063
  stderr: 0.0
- name: closure.gamma.ratio_1.q_2
  value: 0.966824169325249
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_2
  value: 0.007613360368706745
  stderr: 0.0006715536197531306
- name: model3.gamma.ratio_1.q_3
  value: 0.9520280389188366
  stderr: 0.0
- name: closure.gamma.ratio_1.q_3
  value: 0.9593346861682246
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_3
  value: 0.007777799612970315
  stderr: 0.0008294721574116754
- name: model3.gamma.ratio_1.q_5
  value: 0.9441326555138971
  stderr: 0.0
- name: closure.gamma.ratio_1.q_5
  value: 0.9503717830586925
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_5
  value: 0.006065063014393579
  stderr: 0.000782673236619569
- name: model3.gamma.ratio_1.q_10
  value: 0.9362654201652643
  stderr: 0.0
- name: closure.gamma.ratio_1.q_10
  value: 0.9405432960842635
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_10
  value: 0.00353947001217092
  stderr: 0.0010794249469634296
- name: model3.gamma.ratio_1.q_20
  value: 0.9314379701613075
  stderr: 0.0
- name: closure.gamma.ratio_1.q_20
  value: 0.9340087678950133
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_20
  value: 0.001340853639217987
  stderr: 0.001224229832394579
- name: model3.gamma.ratio_1.q_30
  value: 0.9296621017173998
  stderr: 0.0
- name: closure.gamma.ratio_1.q_30
  value: 0.9314992669086363
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_30
  value: -0.00018615239122765637
  stderr: 0.001171832360037891
- name: model3.gamma.ratio_1.q_50
  value: 0.9281737684417461
  stderr: 0.0
- name: closure.gamma.ratio_1.q_50
  value: 0.9293499339780102
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_50
  value: -0.003995768898954921
  stderr: 0.0016390653206117187
- name: model3.gamma.ratio_1.q_100
  value: 0.927015517666031
  stderr: 0.0
- name: closure.gamma.ratio_1.q_100
  value: 0.9276472872195619
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_100
  value: -0.010639165468892209
  stderr: 0.0012287166734038105
- name: model3.gamma.ratio_1.q_200
  value: 0.9264222701797659
  stderr: 0.0
- name: closure.gamma.ratio_1.q_200
  value: 0.9267648135014389
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_200
  value: -0.019651336642864115
  stderr: 0.0012241966241319248
- name: model3.gamma.ratio_1.q_300
  value: 0.9262223720144511
  stderr: 0.0
- name: closure.gamma.ratio_1.q_300
  value: 0.9264658523420527
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_300
  value: -0.03347515278093416
  stderr: 0.001121098265474632
- name: model3_monte_carlo.gamma.ratio_1.q_1
  value: 0.971902195766207
  stderr: 0.00007502986740761438
- name: model3_monte_carlo.gamma.ratio_1.q_10
  value: 0.9358775372242498
  stderr: 0.00044789558698290984
- name: model3_monte_carlo.gamma.ratio_1.q_100
  value: 0.9265789006939514
  stderr: 0.0007529152367189117
- name: model2.n200.ratio_5.q_1
  value: 0.32576603997420334
  stderr: 0.00021288714669939548
- name: model2.n200.ratio_5.q_2
  value: 0.40671841856931595
  stderr: 0.000407368164830405
- name: model2.n200.ratio_5.q_3
  value: 0.46400068210068035
  stderr: 0.0002509257585933514
- name: model2.n200.ratio_5.q_5
  value: 0.537318674972776
  stderr: 0.0005114967371248717
- name: model2.n200.ratio_5.q_10
  value: 0.6296286396474489
  stderr: 0.0006731836619008661
  headline: true
- name: model2.n200.ratio_5.q_20
  value: 0.6944105817061735
  stderr: 0.0011706291150442808
- name: model2.n200.ratio_5.q_30
  value: 0.7195555277569713
  stderr: 0.0007171788240281213
- name: model2.n200.ratio_5.q_50
  value: 0.7370030380013045
  stderr: 0.0006745169776983172
- name: model2.n200.ratio_5.q_100
  value: 0.7409169948894305
  stderr: 0.0009135168278665121
  headline: true
- name: model2.n200.ratio_5.q_200
  value: 0.7188693205252928
  stderr: 0.0007091430377591054
- name: model2.n200.ratio_5.q_300
  value: 0.6910923060254843
  stderr: 0.0011813467203975847
- name: model2.n2000.ratio_5.q_1
  value: 0.3259118243008393
  stderr: 0.00018337194567701948
- name: model2.n2000.ratio_5.q_2
  value: 0.4082164864836626
  stderr: 0.00028521838543147033
- name: model2.n2000.ratio_5.q_3
  value: 0.4657322013878296
  stderr: 0.0003432103070107221
- name: model2.n2000.ratio_5.q_5
  value: 0.5417589607449277
  stderr: 0.0004681572064786193
- name: model2.n2000.ratio_5.q_10
  value: 0.6346847476723672
  stderr: 0.0004434191772428596
  headline: true
- name: model2.n2000.ratio_5.q_20
  value: 0.7016161768245864
  stderr: 0.0007177405888578804
- name: model2.n2000.ratio_5.q_30
  value: 0.7308380498605905
  stderr: 0.0009774300493961198
- name: model2.n2000.ratio_5.q_50
  value: 0.751593520165152
  stderr: 0.0005464633779297101
- name: model2.n2000.ratio_5.q_100
  value: 0.7733910900951444
  stderr: 0.0007164709278458032
  headline: true
- name: model2.n2000.ratio_5.q_200
  value: 0.7783896709316297
  stderr: 0.0007574159541485319
- name: model2.n2000.ratio_5.q_300
  value: 0.7783735794645713
  stderr: 0.0005854041396902874
- name: model3.gamma.ratio_5.q_1
  value: 0.37153867836300714
  stderr: 0.0
- name: closure.gamma.ratio_5.q_1
  value: 0.3259264131335588
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_1
  value: -0.0457726383888038
  stderr: 0.00021288714669939548
- name: model3.gamma.ratio_5.q_2
  value: 0.46661103914749547
  stderr: 0.0
- name: closure.gamma.ratio_5.q_2
  value: 0.4080184271713859
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_2
  value: -0.05989262057817951
  stderr: 0.000407368164830405
- name: model3.gamma.ratio_5.q_3
  value: 0.5270274926787654
  stderr: 0.0
- name: closure.gamma.ratio_5.q_3
  value: 0.46577084316610695
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_3
  value: -0.06302681057808501
  stderr: 0.0002509257585933514
- name: model3.gamma.ratio_5.q_5
  value: 0.5994410295804512
  stderr: 0.0
- name: closure.gamma.ratio_5.q_5
  value: 0.5416538777258291
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_5
  value: -0.062122354607675234
  stderr: 0.0005114967371248717
- name: model3.gamma.ratio_5.q_10
  value: 0.6789875054351935
  stderr: 0.0
- name: closure.gamma.ratio_5.q_10
  value: 0.6347518052590947
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_10
  value: -0.04935886578774462
  stderr: 0.0006731836619008661
- name: model3.gamma.ratio_5.q_20
  value: 0.731955506629717
  stderr: 0.0
- name: closure.gamma.ratio_5.q_20
  value: 0.7033282506966723
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_20
  value: -0.03754492492354344
  stderr: 0.0011706291150442808
- name: model3.gamma.ratio_5.q_30
  value: 0.7523144167286744
  stderr: 0.0
- name: closure.gamma.ratio_5.q_30
  value: 0.7312614462511796
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_30
  value: -0.03275888897170309
  stderr: 0.0007171788240281213
- name: model3.gamma.ratio_5.q_50
  value: 0.7697589916132442
  stderr: 0.0
- name: closure.gamma.ratio_5.q_50
  value: 0.7559440153319013
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_50
  value: -0.032755953611939725
  stderr: 0.0006745169776983172
- name: model3.gamma.ratio_5.q_100
  value: 0.7835831277368418
  stderr: 0.0
- name: closure.gamma.ratio_5.q_100
  value: 0.7760154040555995
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_100
  value: -0.042666132847411276
  stderr: 0.0009135168278665121
- name: model3.gamma.ratio_5.q_200
  value: 0.7907498477273898
  stderr: 0.0
- name: closure.gamma.ratio_5.q_200
  value: 0.7866045713585396
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_200
  value: -0.07188052720209692
  stderr: 0.0007091430377591054
- name: model3.gamma.ratio_5.q_300
  value: 0.7931780312786656
  stderr: 0.0
- name: closure.gamma.ratio_5.q_300
  value: 0.7902213453357181
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_300
  value: -0.10208572525318127
  stderr: 0.0011813467203975847
- name: model3_monte_carlo.gamma.ratio_5.q_1
  value: 0.3716088912012097
  stderr: 0.0001520029180138834
- name: model3_monte_carlo.gamma.ratio_5.q_10
  value: 0.679155842764513
  stderr: 0.00031513977834310425
- name: model3_monte_carlo.gamma.ratio_5.q_100
  value: 0.7831827295077706
  stderr: 0.0009277984483094109
- name: model2.n200.ratio_25.q_1
  value: 0.17771735264126262
  stderr: 0.00010573438674378132
- name: model2.n200.ratio_25.q_2
  value: 0.270185069006061
  stderr: 0.000246105747847822
- name: model2.n200.ratio_25.q_3
  value: 0.3374641141960179
  stderr: 0.0003360821570509599
- name: model2.n200.ratio_25.q_5
  value: 0.42598614376782384
  stderr: 0.0004994566607432764
- name: model2.n200.ratio_25.q_10
  value: 0.5377626707087708
  stderr: 0.0006050535356435324
  headline: true
- name: model2.n200.ratio_25.q_20
  value: 0.6186647942053016
  stderr: 0.0008161581368360591
- name: model2.n200.ratio_25.q_30
  value: 0.6514998343295643
  stderr: 0.0008652036695024316
- name: model2.n200.ratio_25.q_50
  value: 0.6767281905100994
  stderr: 0.0009508395125792576
- name: model2.n200.ratio_25.q_100
  value: 0.6820583395365268
  stderr: 0.0006460161701364778
  headline: true
- name: model2.n200.ratio_25.q_200
  value: 0.6594567071637566
  stderr: 0.0008550158577309676
- name: model2.n200.ratio_25.q_300
  value: 0.6267761555264336
  stderr: 0.0007951824114789496
- name: model2.n2000.ratio_25.q_1
  value: 0.1778420046411062
  stderr: 0.00018396927449897265
- name: model2.n2000.ratio_25.q_2
  value: 0.2709869261375418
  stderr: 0.00015071629423414162
- name: model2.n2000.ratio_25.q_3
  value: 0.338541853615385
  stderr: 0.0002893641389592603
- name: model2.n2000.ratio_25.q_5
  value: 0.4284330441760694
  stderr: 0.00036404427672407047
- name: model2.n2000.ratio_25.q_10
  value: 0.5441558019340289
  stderr: 0.0006392926000444602
  headline: true
- name: model2.n2000.ratio_25.q_20
  value: 0.6299737187117003
  stderr: 0.0008161653512303927
- name: model2.n2000.ratio_25.q_30
  value: 0.6649183709626392
  stderr: 0.000908706772185715
- name: model2.n2000.ratio_25.q_50
  value: 0.6959820266140075
  stderr: 0.0010434849290651483
- name: model2.n2000.ratio_25.q_100
  value: 0.7214604558987516
  stderr: 0.0007106454214968797
  headline: true
- name: model2.n2000.ratio_25.q_200
  value: 0.7306577099641124
  stderr: 0.0006247829637007543
- name: model2.n2000.ratio_25.q_300
  value: 0.7319118637633628
  stderr: 0.000629695589379265
- name: model3.gamma.ratio_25.q_1
  value: 0.22944302861224067
  stderr: 0.0
- name: closure.gamma.ratio_25.q_1
  value: 0.17794855719219443
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_1
  value: -0.05172567597097805
  stderr: 0.00010573438674378132
- name: model3.gamma.ratio_25.q_2
  value: 0.33951364446907545
  stderr: 0.0
- name: closure.gamma.ratio_25.q_2
  value: 0.27123375227977775
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_2
  value: -0.06932857546301446
  stderr: 0.000246105747847822
- name: model3.gamma.ratio_25.q_3
  value: 0.41145481623985175
  stderr: 0.0
- name: closure.gamma.ratio_25.q_3
  value: 0.33852428643579735
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_3
  value: -0.07399070204383384
  stderr: 0.0003360821570509599
- name: model3.gamma.ratio_25.q_5
  value: 0.49980931004417034
  stderr: 0.0
- name: closure.gamma.ratio_25.q_5
  value: 0.4291114731906165
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_5
  value: -0.0738231662763465
  stderr: 0.0004994566607432764
- name: model3.gamma.ratio_25.q_10
  value: 0.5996479986247183
  stderr: 0.0
- name: closure.gamma.ratio_25.q_10
  value: 0.5437612196993097
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_10
  value: -0.061885327915947475
  stderr: 0.0006050535356435324
- name: model3.gamma.ratio_25.q_20
  value: 0.6678059518776752
  stderr: 0.0
- name: closure.gamma.ratio_25.q_20
  value: 0.6307992377364001
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_20
  value: -0.04914115767237359
  stderr: 0.0008161581368360591
- name: model3.gamma.ratio_25.q_30
  value: 0.6943706026679037
  stderr: 0.0
- name: closure.gamma.ratio_25.q_30
  value: 0.6669039609863154
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_30
  value: -0.04287076833833947
  stderr: 0.0008652036695024316
- name: model3.gamma.ratio_25.q_50
  value: 0.7172976560482027
  stderr: 0.0
- name: closure.gamma.ratio_25.q_50
  value: 0.699128301708986
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_50
  value: -0.040569465538103366
  stderr: 0.0009508395125792576
- name: model3.gamma.ratio_25.q_100
  value: 0.7355757176821446
  stderr: 0.0
- name: closure.gamma.ratio_25.q_100
  value: 0.7255577650488529
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_100
  value: -0.053517378145617744
  stderr: 0.0006460161701364778
- name: model3.gamma.ratio_25.q_200
  value: 0.7450897577309938
  stderr: 0.0
- name: closure.gamma.ratio_25.q_200
  value: 0.7395835764415627
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_200
  value: -0.08563305056723725
  stderr: 0.0008550158577309676
- name: model3.gamma.ratio_25.q_300
  value: 0.7483192059523197
  stderr: 0.0
- name: closure.gamma.ratio_25.q_300
  value: 0.7443872576321006
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_300
  value: -0.12154305042588609
  stderr: 0.0007951824114789496
- name: model3_monte_carlo.gamma.ratio_25.q_1
  value: 0.22930810381889621
  stderr: 0.0003025877791318242
- name: model3_monte_carlo.gamma.ratio_25.q_10
  value: 0.5995617188764619
  stderr: 0.000529185413335583
- name: model3_monte_carlo.gamma.ratio_25.q_100
  value: 0.7355645207319672
  stderr: 0.001332647215314056
- name: model2_before_heating.n200.ratio_1.q_1
  value: 0.9777456661241445
  stderr: 0.0005268339907565049
- name: model2_event_average.n200.ratio_1.q_1
  value: 0.9778570733619238
  stderr: 0.00052682533860923
- name: model2_peculiar.n200.ratio_1.q_1
  value: 0.9845187834636404
  stderr: 0.0005390327557915159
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
  value: 0.9664773560664837
  stderr: 0.0006711838771397369
- name: model2_event_average.n200.ratio_1.q_2
  value: 0.9666617335656783
  stderr: 0.0006712031724770407
- name: model2_peculiar.n200.ratio_1.q_2
  value: 0.9733309742096949
  stderr: 0.0006662453363040086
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
  value: 0.9593559699506373
  stderr: 0.0008276037030813101
- name: model2_event_average.n200.ratio_1.q_3
  value: 0.9595844689525495
  stderr: 0.0008280111025335865
- name: model2_peculiar.n200.ratio_1.q_3
  value: 0.9664373664661299
  stderr: 0.0008384288563405444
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
  value: 0.9495933420284883
  stderr: 0.0007818484655583503
- name: model2_event_average.n200.ratio_1.q_5
  value: 0.9498958068297041
  stderr: 0.0007814494160798822
- name: model2_peculiar.n200.ratio_1.q_5
  value: 0.9568131793518515
  stderr: 0.0007855743458286305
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
  value: 0.9388953765688474
  stderr: 0.001071247645715396
- name: model2_event_average.n200.ratio_1.q_10
  value: 0.93934981378424
  stderr: 0.001076058882891729
- name: model2_peculiar.n200.ratio_1.q_10
  value: 0.9467453927852136
  stderr: 0.0011301827154467964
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
  value: 0.9315010854443977
  stderr: 0.0012277494438520718
- name: model2_event_average.n200.ratio_1.q_20
  value: 0.9321689991545191
  stderr: 0.001228052349791269
- name: model2_peculiar.n200.ratio_1.q_20
  value: 0.940959762225309
  stderr: 0.0011682722804748382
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
  value: 0.9278387420321204
  stderr: 0.0011571803845730514
- name: model2_event_average.n200.ratio_1.q_30
  value: 0.928684725993358
  stderr: 0.0011696150614918263
- name: model2_peculiar.n200.ratio_1.q_30
  value: 0.938619936732742
  stderr: 0.001251646229036831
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
  value: 0.9218765361848884
  stderr: 0.0015464238857386002
- name: model2_event_average.n200.ratio_1.q_50
  value: 0.9229070070955911
  stderr: 0.0015886708767057596
- name: model2_peculiar.n200.ratio_1.q_50
  value: 0.9351751879374081
  stderr: 0.0015259654480495586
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
  value: 0.9120690143751272
  stderr: 0.0011756554132828097
- name: model2_event_average.n200.ratio_1.q_100
  value: 0.9142917650696791
  stderr: 0.0011912258388521188
- name: model2_peculiar.n200.ratio_1.q_100
  value: 0.9325832189948304
  stderr: 0.0008435403291237613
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
  value: 0.8980249587004443
  stderr: 0.0010884998664616777
- name: model2_event_average.n200.ratio_1.q_200
  value: 0.9021048271947385
  stderr: 0.0011437339130684165
- name: model2_peculiar.n200.ratio_1.q_200
  value: 0.932747137440565
  stderr: 0.0006812877080946148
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
  value: 0.8794762430467779
  stderr: 0.0007761563147725165
- name: model2_event_average.n200.ratio_1.q_300
  value: 0.885801225624252
  stderr: 0.0009722270521963208
- name: model2_peculiar.n200.ratio_1.q_300
  value: 0.9299453129463026
  stderr: 0.001062521478806324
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
  value: 0.9787261068966127
  stderr: 0.0007396549526451296
- name: model2_event_average.n2000.ratio_1.q_1
  value: 0.9787372776661687
  stderr: 0.0007396571345840238
- name: model2_peculiar.n2000.ratio_1.q_1
  value: 0.9794182235600095
  stderr: 0.0007394628936777744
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
  value: 0.9669179107989365
  stderr: 0.0008087804072172183
- name: model2_event_average.n2000.ratio_1.q_2
  value: 0.9669358257624467
  stderr: 0.0008087439735285899
- name: model2_peculiar.n2000.ratio_1.q_2
  value: 0.9676243101401815
  stderr: 0.0008105990311411913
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
  value: 0.959249041030881
  stderr: 0.0008318765225728273
- name: model2_event_average.n2000.ratio_1.q_3
  value: 0.9592709903958885
  stderr: 0.0008320180375454801
- name: model2_peculiar.n2000.ratio_1.q_3
  value: 0.9599399498949523
  stderr: 0.0008444250609054759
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
  value: 0.9504820626759112
  stderr: 0.0010084081253406568
- name: model2_event_average.n2000.ratio_1.q_5
  value: 0.9505105104569032
  stderr: 0.0010084654934161014
- name: model2_peculiar.n2000.ratio_1.q_5
  value: 0.9512397085585761
  stderr: 0.0010110984439907083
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
  value: 0.9399389752961147
  stderr: 0.0009807281631638593
- name: model2_event_average.n2000.ratio_1.q_10
  value: 0.939983389641035
  stderr: 0.0009803051598386565
- name: model2_peculiar.n2000.ratio_1.q_10
  value: 0.9407288437853202
  stderr: 0.0009747072741124558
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
  value: 0.9320769526845236
  stderr: 0.0008488461564763065
- name: model2_event_average.n2000.ratio_1.q_20
  value: 0.9321362633614664
  stderr: 0.000848836999736784
- name: model2_peculiar.n2000.ratio_1.q_20
  value: 0.932990985988378
  stderr: 0.000822602166636097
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
  value: 0.9310900703943966
  stderr: 0.0011417046793606195
- name: model2_event_average.n2000.ratio_1.q_30
  value: 0.9311655390982617
  stderr: 0.0011415643173338145
- name: model2_peculiar.n2000.ratio_1.q_30
  value: 0.9321899675385735
  stderr: 0.0011342195008026456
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
  value: 0.9262465905261401
  stderr: 0.0014112115260613073
- name: model2_event_average.n2000.ratio_1.q_50
  value: 0.9263560613416739
  stderr: 0.0014104689086131632
- name: model2_peculiar.n2000.ratio_1.q_50
  value: 0.9274869732157446
  stderr: 0.0014147510819041956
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
  value: 0.9263677599614728
  stderr: 0.0012794369966711862
- name: model2_event_average.n2000.ratio_1.q_100
  value: 0.926561231652714
  stderr: 0.0012843874974575577
- name: model2_peculiar.n2000.ratio_1.q_100
  value: 0.9285672592757775
  stderr: 0.001296176752934584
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
  value: 0.9236617959073989
  stderr: 0.00098583370430675
- name: model2_event_average.n2000.ratio_1.q_200
  value: 0.9240375834287597
  stderr: 0.0009935158050861951
- name: model2_peculiar.n2000.ratio_1.q_200
  value: 0.9271549845226846
  stderr: 0.0010848896272721991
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
  value: 0.9219663289193779
  stderr: 0.0008886393103074472
- name: model2_event_average.n2000.ratio_1.q_300
  value: 0.9224912425905432
  stderr: 0.0009056907599042723
- name: model2_peculiar.n2000.ratio_1.q_300
  value: 0.926858989563004
  stderr: 0.0010200701377914869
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
  value: -0.0006627437862807284
  stderr: 0.0005260867884527977
- name: deviation.phase.n200.ratio_1.q_1
  value: 0.0001111800323839729
  stderr: 2.9875154640181e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_1
  value: -0.006661710101716567
  stderr: 0.00003108353935092859
- name: deviation.left_over.n200.ratio_1.q_1
  value: 0.005887786283051866
  stderr: 0.0005390327557915159
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_1
  value: -0.006635373141168022
  stderr: 2.0938270847532636e-6
- name: deviation.total.n200.ratio_1.q_2
  value: 0.000019404563520786233
  stderr: 0.0006715536197531306
- name: deviation.phase.n200.ratio_1.q_2
  value: 0.00018184032309143117
  stderr: 2.982822556051838e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_2
  value: -0.0066692406440166385
  stderr: 0.00004972624615479636
- name: deviation.left_over.n200.ratio_1.q_2
  value: 0.006506804884445994
  stderr: 0.0006662453363040086
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_2
  value: -0.0065907018719189026
  stderr: 2.688779163248748e-6
- name: deviation.total.n200.ratio_1.q_3
  value: 0.0004711523635823056
  stderr: 0.0008294721574116754
- name: deviation.phase.n200.ratio_1.q_3
  value: 0.0002213695792574466
  stderr: 3.3897192688990403e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_3
  value: -0.006852897513580425
  stderr: 0.0000746052423595325
- name: deviation.left_over.n200.ratio_1.q_3
  value: 0.007102680297905284
  stderr: 0.0008384288563405444
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_3
  value: -0.006562280554581079
  stderr: 3.3334190261699092e-6
- name: deviation.total.n200.ratio_1.q_5
  value: -0.00017406453040180736
  stderr: 0.000782673236619569
- name: deviation.phase.n200.ratio_1.q_5
  value: 0.00030191169858662104
  stderr: 9.389977404238267e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_5
  value: -0.006917372522147414
  stderr: 0.00006489644970180342
- name: deviation.left_over.n200.ratio_1.q_5
  value: 0.006441396293158985
  stderr: 0.0007855743458286305
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_5
  value: -0.006523143789645247
  stderr: 3.167265177003011e-6
- name: deviation.total.n200.ratio_1.q_10
  value: -0.0007384059068282767
  stderr: 0.0010794249469634296
- name: deviation.phase.n200.ratio_1.q_10
  value: 0.0004550763931951973
  stderr: 0.000016963725584159745
- name: deviation.centre_of_mass.n200.ratio_1.q_10
  value: -0.007395579000973651
  stderr: 0.00009905115624465126
- name: deviation.left_over.n200.ratio_1.q_10
  value: 0.006202096700950177
  stderr: 0.0011301827154467964
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_10
  value: -0.006480243783613782
  stderr: 4.393255662789959e-6
- name: deviation.total.n200.ratio_1.q_20
  value: -0.0012299440944878448
  stderr: 0.001224229832394579
- name: deviation.phase.n200.ratio_1.q_20
  value: 0.0006098246460063406
  stderr: 0.00003079943868950573
- name: deviation.centre_of_mass.n200.ratio_1.q_20
  value: -0.008790763070789853
  stderr: 0.0002635149716431722
- name: deviation.left_over.n200.ratio_1.q_20
  value: 0.006950994330295668
  stderr: 0.0011682722804748382
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_20
  value: -0.006450853950752067
  stderr: 5.038608412988775e-6
- name: deviation.total.n200.ratio_1.q_30
  value: -0.0020233175824641014
  stderr: 0.001171832360037891
- name: deviation.phase.n200.ratio_1.q_30
  value: 0.0007912233328141172
  stderr: 0.00004413961494765374
- name: deviation.centre_of_mass.n200.ratio_1.q_30
  value: -0.00993521073938397
  stderr: 0.000211404801582817
- name: deviation.left_over.n200.ratio_1.q_30
  value: 0.007120669824105752
  stderr: 0.001251646229036831
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_30
  value: -0.006436541159903664
  stderr: 4.8103078183485216e-6
- name: deviation.total.n200.ratio_1.q_50
  value: -0.005171934435219017
  stderr: 0.0016390653206117187
- name: deviation.phase.n200.ratio_1.q_50
  value: 0.001270992447200081
  stderr: 0.00010243099701304258
- name: deviation.centre_of_mass.n200.ratio_1.q_50
  value: -0.012268180841816911
  stderr: 0.0001786888907645943
- name: deviation.left_over.n200.ratio_1.q_50
  value: 0.005825253959397814
  stderr: 0.0015259654480495586
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_50
  value: -0.006412732026634949
  stderr: 6.559589940948038e-6
- name: deviation.total.n200.ratio_1.q_100
  value: -0.011270935022423156
  stderr: 0.0012287166734038105
  headline: true
- name: deviation.phase.n200.ratio_1.q_100
  value: 0.002084587127459625
  stderr: 0.00015779408584062898
  headline: true
- name: deviation.centre_of_mass.n200.ratio_1.q_100
  value: -0.018291453925151302
  stderr: 0.0006419863080640919
  headline: true
- name: deviation.left_over.n200.ratio_1.q_100
  value: 0.0049359317752685206
  stderr: 0.0008435403291237613
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_100
  value: -0.00637705547174916
  stderr: 4.947416803908101e-6
  headline: true
- name: deviation.total.n200.ratio_1.q_200
  value: -0.019993879964537165
  stderr: 0.0012241966241319248
- name: deviation.phase.n200.ratio_1.q_200
  value: 0.004666106342163245
  stderr: 0.00024594965927817266
- name: deviation.centre_of_mass.n200.ratio_1.q_200
  value: -0.03064231024582653
  stderr: 0.0009446964562585805
- name: deviation.left_over.n200.ratio_1.q_200
  value: 0.005982323939126122
  stderr: 0.0006812877080946148
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_200
  value: -0.006326231594989129
  stderr: 4.789384239060369e-6
- name: deviation.total.n200.ratio_1.q_300
  value: -0.033718633108535734
  stderr: 0.001121098265474632
- name: deviation.phase.n200.ratio_1.q_300
  value: 0.0069459936092649555
  stderr: 0.0003411184573513682
- name: deviation.centre_of_mass.n200.ratio_1.q_300
  value: -0.04414408732205055
  stderr: 0.0008147990589920527
- name: deviation.left_over.n200.ratio_1.q_300
  value: 0.003479460604249862
  stderr: 0.001062521478806324
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_300
  value: -0.006257586387079406
  stderr: 4.115793060885352e-6
- name: model2_before_heating.n200.ratio_5.q_1
  value: 0.3272191282313189
  stderr: 0.00021356544297988555
- name: model2_event_average.n200.ratio_5.q_1
  value: 0.3264920890068275
  stderr: 0.000213303037090357
- name: model2_peculiar.n200.ratio_5.q_1
  value: 0.32973053614778036
  stderr: 0.00020814415027060456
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
  value: 0.40935597511594246
  stderr: 0.0004108565030993914
- name: model2_event_average.n200.ratio_5.q_2
  value: 0.4080357912515825
  stderr: 0.0004091534117736438
- name: model2_peculiar.n200.ratio_5.q_2
  value: 0.41174179491262713
  stderr: 0.0004104175057820218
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
  value: 0.4676348402281717
  stderr: 0.00025380042613650053
- name: model2_event_average.n200.ratio_5.q_3
  value: 0.465815759597023
  stderr: 0.00025225186299061966
- name: model2_peculiar.n200.ratio_5.q_3
  value: 0.4698723121230222
  stderr: 0.0002586714385039434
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
  value: 0.5425951122159409
  stderr: 0.0005208088350201733
- name: model2_event_average.n200.ratio_5.q_5
  value: 0.5399591604304335
  stderr: 0.0005158904552568391
- name: model2_peculiar.n200.ratio_5.q_5
  value: 0.5446360742879726
  stderr: 0.0005388014199884095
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
  value: 0.6380200369998743
  stderr: 0.0006842043242299294
- name: model2_event_average.n200.ratio_5.q_10
  value: 0.6338251481690298
  stderr: 0.0006820160059782724
- name: model2_peculiar.n200.ratio_5.q_10
  value: 0.6396272515307312
  stderr: 0.0006824345525192834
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
  value: 0.7075341076637196
  stderr: 0.0011922806273270664
- name: model2_event_average.n200.ratio_5.q_20
  value: 0.7010100977189352
  stderr: 0.0011863695609789693
- name: model2_peculiar.n200.ratio_5.q_20
  value: 0.7085299012824626
  stderr: 0.0011767180754776734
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
  value: 0.7368109250294537
  stderr: 0.0007314204217798136
- name: model2_event_average.n200.ratio_5.q_30
  value: 0.728251689719755
  stderr: 0.0007262081272448072
- name: model2_peculiar.n200.ratio_5.q_30
  value: 0.7372189717331284
  stderr: 0.000700792461385882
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
  value: 0.7620355276815973
  stderr: 0.0006641753602324509
- name: model2_event_average.n200.ratio_5.q_50
  value: 0.7496627934600542
  stderr: 0.0006781628509917557
- name: model2_peculiar.n200.ratio_5.q_50
  value: 0.7613673562716647
  stderr: 0.0007046807707066606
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
  value: 0.7842373135767589
  stderr: 0.0009333188776887351
- name: model2_event_average.n200.ratio_5.q_100
  value: 0.7633951635903737
  stderr: 0.0008962546839902727
- name: model2_peculiar.n200.ratio_5.q_100
  value: 0.7823014698141749
  stderr: 0.0008411221003502098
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
  value: 0.7952027832657022
  stderr: 0.000907972883192084
- name: model2_event_average.n200.ratio_5.q_200
  value: 0.7602244713551656
  stderr: 0.0008547569032809972
- name: model2_peculiar.n200.ratio_5.q_200
  value: 0.7923258235349587
  stderr: 0.00046161707337098176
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
  value: 0.7969161339390674
  stderr: 0.0015376789120103917
- name: model2_event_average.n200.ratio_5.q_300
  value: 0.7511467675652813
  stderr: 0.0013951223869049579
- name: model2_peculiar.n200.ratio_5.q_300
  value: 0.7954505353891157
  stderr: 0.0008633859537679222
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
  value: 0.3260563438283208
  stderr: 0.0001834496468190279
- name: model2_event_average.n2000.ratio_5.q_1
  value: 0.32598402943595806
  stderr: 0.00018340750429312957
- name: model2_peculiar.n2000.ratio_5.q_1
  value: 0.3263064489455509
  stderr: 0.0001836867642076908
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
  value: 0.4084791791886289
  stderr: 0.0002853894929903168
- name: model2_event_average.n2000.ratio_5.q_2
  value: 0.4083477968899233
  stderr: 0.000285303696282581
- name: model2_peculiar.n2000.ratio_5.q_2
  value: 0.4087255247881104
  stderr: 0.000286632456611734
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
  value: 0.4660959127805889
  stderr: 0.0003434738889283477
- name: model2_event_average.n2000.ratio_5.q_3
  value: 0.465914024535106
  stderr: 0.00034332558698014094
- name: model2_peculiar.n2000.ratio_5.q_3
  value: 0.46632999952354476
  stderr: 0.00034245939550581607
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
  value: 0.5422881958586365
  stderr: 0.0004688048277487765
- name: model2_event_average.n2000.ratio_5.q_5
  value: 0.5420235526656544
  stderr: 0.0004684774498870149
- name: model2_peculiar.n2000.ratio_5.q_5
  value: 0.5425036931019914
  stderr: 0.00046991126729087606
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
  value: 0.6355251835853037
  stderr: 0.00044373232051397686
- name: model2_event_average.n2000.ratio_5.q_10
  value: 0.6351039478357262
  stderr: 0.00044350202538047433
- name: model2_peculiar.n2000.ratio_5.q_10
  value: 0.6357045381596556
  stderr: 0.00044969630190846765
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
  value: 0.7029303067410818
  stderr: 0.000718717142750743
- name: model2_event_average.n2000.ratio_5.q_20
  value: 0.7022748048176712
  stderr: 0.0007182834442784756
- name: model2_peculiar.n2000.ratio_5.q_20
  value: 0.7029618524453355
  stderr: 0.0007145774561540833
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
  value: 0.7325857629040822
  stderr: 0.000980765017344211
- name: model2_event_average.n2000.ratio_5.q_30
  value: 0.7317115009232112
  stderr: 0.000978840302314246
- name: model2_peculiar.n2000.ratio_5.q_30
  value: 0.7326158811531388
  stderr: 0.0009717532923593376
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
  value: 0.7541384755120621
  stderr: 0.0005482224910917935
- name: model2_event_average.n2000.ratio_5.q_50
  value: 0.7528696640474005
  stderr: 0.0005478505364772217
- name: model2_peculiar.n2000.ratio_5.q_50
  value: 0.7540516031790085
  stderr: 0.0004899147624449448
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
  value: 0.777901806143054
  stderr: 0.0007173221705614379
- name: model2_event_average.n2000.ratio_5.q_100
  value: 0.7756464309629104
  stderr: 0.0007141869044373103
- name: model2_peculiar.n2000.ratio_5.q_100
  value: 0.7777157166302223
  stderr: 0.0007725168382203347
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
  value: 0.7867136014264422
  stderr: 0.0007708276740651884
- name: model2_event_average.n2000.ratio_5.q_200
  value: 0.7825790384681851
  stderr: 0.0007595094995474766
- name: model2_peculiar.n2000.ratio_5.q_200
  value: 0.786148878052523
  stderr: 0.0007251156094765893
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
  value: 0.7904419244162767
  stderr: 0.0006006931943382045
- name: model2_event_average.n2000.ratio_5.q_300
  value: 0.7844744704528701
  stderr: 0.0005839885561769681
- name: model2_peculiar.n2000.ratio_5.q_300
  value: 0.7892926939388731
  stderr: 0.00043230474028574763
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
  value: -0.0001603731593554647
  stderr: 0.00021288714669939548
- name: deviation.phase.n200.ratio_5.q_1
  value: -0.0007260490326241875
  stderr: 9.262105059378527e-7
- name: deviation.centre_of_mass.n200.ratio_5.q_1
  value: -0.003238447140952838
  stderr: 0.000017752983115028925
- name: deviation.left_over.n200.ratio_5.q_1
  value: 0.003804123014221561
  stderr: 0.00020814415027060456
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_1
  value: -0.003449423188872369
  stderr: 1.2390333277316198e-6
- name: deviation.total.n200.ratio_5.q_2
  value: -0.0013000086020699686
  stderr: 0.000407368164830405
- name: deviation.phase.n200.ratio_5.q_2
  value: -0.00131737268226656
  stderr: 2.078857012714761e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_2
  value: -0.003706003661044621
  stderr: 0.00003204635041581147
- name: deviation.left_over.n200.ratio_5.q_2
  value: 0.0037233677412412125
  stderr: 0.0004104175057820218
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_2
  value: -0.003913719009302485
  stderr: 2.2826159940694298e-6
- name: deviation.total.n200.ratio_5.q_3
  value: -0.001770161065426601
  stderr: 0.0002509257585933514
- name: deviation.phase.n200.ratio_5.q_3
  value: -0.001815077496342632
  stderr: 2.664617797192334e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_3
  value: -0.004056552525999235
  stderr: 0.00003896077142596894
- name: deviation.left_over.n200.ratio_5.q_3
  value: 0.004101468956915266
  stderr: 0.0002586714385039434
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_3
  value: -0.0042313608549874315
  stderr: 1.3661983038708518e-6
- name: deviation.total.n200.ratio_5.q_5
  value: -0.004335202753053102
  stderr: 0.0005114967371248717
- name: deviation.phase.n200.ratio_5.q_5
  value: -0.002640485457657493
  stderr: 5.939931745491666e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_5
  value: -0.0046769138575391
  stderr: 0.00004177593309891865
- name: deviation.left_over.n200.ratio_5.q_5
  value: 0.002982196562143491
  stderr: 0.0005388014199884095
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_5
  value: -0.004625176253641672
  stderr: 2.686280596001071e-6
- name: deviation.total.n200.ratio_5.q_10
  value: -0.00512316561164583
  stderr: 0.0006731836619008661
- name: deviation.phase.n200.ratio_5.q_10
  value: -0.004196508521580933
  stderr: 0.000011307464883828505
- name: deviation.centre_of_mass.n200.ratio_5.q_10
  value: -0.005802103361701394
  stderr: 0.00005278301151660988
- name: deviation.left_over.n200.ratio_5.q_10
  value: 0.004875446271636497
  stderr: 0.0006824345525192834
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_10
  value: -0.005101532837241907
  stderr: 3.3709720935194987e-6
- name: deviation.total.n200.ratio_5.q_20
  value: -0.008917668990498728
  stderr: 0.0011706291150442808
- name: deviation.phase.n200.ratio_5.q_20
  value: -0.0065995160127616526
  stderr: 0.000026741350506566005
- name: deviation.centre_of_mass.n200.ratio_5.q_20
  value: -0.0075198035635274385
  stderr: 0.00011567217215833931
- name: deviation.left_over.n200.ratio_5.q_20
  value: 0.005201650585790363
  stderr: 0.0011767180754776734
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_20
  value: -0.005427249306284021
  stderr: 5.639365824950841e-6
- name: deviation.total.n200.ratio_5.q_30
  value: -0.011705918494208323
  stderr: 0.0007171788240281213
- name: deviation.phase.n200.ratio_5.q_30
  value: -0.008696161962783666
  stderr: 0.000030253851443298506
- name: deviation.centre_of_mass.n200.ratio_5.q_30
  value: -0.00896728201337349
  stderr: 0.00013665497721023861
- name: deviation.left_over.n200.ratio_5.q_30
  value: 0.005957525481948833
  stderr: 0.000700792461385882
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_30
  value: -0.005555696552136724
  stderr: 3.3963063974852925e-6
- name: deviation.total.n200.ratio_5.q_50
  value: -0.018940977330596742
  stderr: 0.0006745169776983172
- name: deviation.phase.n200.ratio_5.q_50
  value: -0.012659755458749644
  stderr: 0.00005680635174823784
- name: deviation.centre_of_mass.n200.ratio_5.q_50
  value: -0.011704562811610586
  stderr: 0.00032092679253653555
- name: deviation.left_over.n200.ratio_5.q_50
  value: 0.005423340939763488
  stderr: 0.0007046807707066606
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_50
  value: -0.005655186005850021
  stderr: 3.1307330140976443e-6
- name: deviation.total.n200.ratio_5.q_100
  value: -0.03509840916616902
  stderr: 0.0009135168278665121
  headline: true
- name: deviation.phase.n200.ratio_5.q_100
  value: -0.022478168700943213
  stderr: 0.00008905058471104087
  headline: true
- name: deviation.centre_of_mass.n200.ratio_5.q_100
  value: -0.018906306223801184
  stderr: 0.0005005874340735089
  headline: true
- name: deviation.left_over.n200.ratio_5.q_100
  value: 0.0062860657585753765
  stderr: 0.0008411221003502098
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_100
  value: -0.005718315953293196
  stderr: 4.1029064439671514e-6
  headline: true
- name: deviation.total.n200.ratio_5.q_200
  value: -0.06773525083324672
  stderr: 0.0007091430377591054
- name: deviation.phase.n200.ratio_5.q_200
  value: -0.04135515082987273
  stderr: 0.00018173073781781337
- name: deviation.centre_of_mass.n200.ratio_5.q_200
  value: -0.03210135217979315
  stderr: 0.0008769381501365744
- name: deviation.left_over.n200.ratio_5.q_200
  value: 0.005721252176419167
  stderr: 0.00046161707337098176
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_200
  value: -0.005703786896605112
  stderr: 3.920565280483715e-6
- name: deviation.total.n200.ratio_5.q_300
  value: -0.09912903931023376
  stderr: 0.0011813467203975847
- name: deviation.phase.n200.ratio_5.q_300
  value: -0.06005446153979699
  stderr: 0.0002822601484564168
- name: deviation.centre_of_mass.n200.ratio_5.q_300
  value: -0.044303767823834383
  stderr: 0.0008952746015882267
- name: deviation.left_over.n200.ratio_5.q_300
  value: 0.005229190053397614
  stderr: 0.0008633859537679222
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_300
  value: -0.005662033660039367
  stderr: 6.434742564642061e-6
- name: model2_before_heating.n200.ratio_25.q_1
  value: 0.17934323137027575
  stderr: 0.00010657785050530063
- name: model2_event_average.n200.ratio_25.q_1
  value: 0.17852940411650903
  stderr: 0.00010614806372285471
- name: model2_peculiar.n200.ratio_25.q_1
  value: 0.18077727522565581
  stderr: 0.00011108399898928189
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
  value: 0.27323384053795374
  stderr: 0.0002481427127529766
- name: model2_event_average.n200.ratio_25.q_2
  value: 0.271708459449301
  stderr: 0.0002469595460344027
- name: model2_peculiar.n200.ratio_25.q_2
  value: 0.27446122460753863
  stderr: 0.0002478421669990323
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
  value: 0.3417628917013716
  stderr: 0.00034065924358412205
- name: model2_event_average.n200.ratio_25.q_3
  value: 0.33961148056901924
  stderr: 0.0003385652818003732
- name: model2_peculiar.n200.ratio_25.q_3
  value: 0.34282567877592396
  stderr: 0.0003258159187661723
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
  value: 0.43239007833104226
  stderr: 0.0005047519017365962
- name: model2_event_average.n200.ratio_25.q_5
  value: 0.4291863339342661
  stderr: 0.0005028438761417947
- name: model2_peculiar.n200.ratio_25.q_5
  value: 0.43297852806204074
  stderr: 0.0004921586855559893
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
  value: 0.5482781542817382
  stderr: 0.0006166600563733824
- name: model2_event_average.n200.ratio_25.q_10
  value: 0.5430100908969977
  stderr: 0.0006109551986857791
- name: model2_peculiar.n200.ratio_25.q_10
  value: 0.5480523005904979
  stderr: 0.0005763980465318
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
  value: 0.6355075924979379
  stderr: 0.0008498393791758236
- name: model2_event_average.n200.ratio_25.q_20
  value: 0.6271589839289553
  stderr: 0.0008322736606202908
- name: model2_peculiar.n200.ratio_25.q_20
  value: 0.6338842374559468
  stderr: 0.000836023826161242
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
  value: 0.6739604625818941
  stderr: 0.0009144228657371613
- name: model2_event_average.n200.ratio_25.q_30
  value: 0.6628044466756496
  stderr: 0.0008919407876813959
- name: model2_peculiar.n200.ratio_25.q_30
  value: 0.6714937967916915
  stderr: 0.0008406980951244086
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
  value: 0.7096735722243744
  stderr: 0.0010160664697546503
- name: model2_event_average.n200.ratio_25.q_50
  value: 0.6934063490039948
  stderr: 0.0010013449763328402
- name: model2_peculiar.n200.ratio_25.q_50
  value: 0.7049437163761831
  stderr: 0.000975922662902695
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
  value: 0.7391912316640752
  stderr: 0.000736632706422444
- name: model2_event_average.n200.ratio_25.q_100
  value: 0.7115629328658135
  stderr: 0.0006869684062434984
- name: model2_peculiar.n200.ratio_25.q_100
  value: 0.7303464289626194
  stderr: 0.0005180031069576162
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
  value: 0.7612294890169911
  stderr: 0.0011148489382379438
- name: model2_event_average.n200.ratio_25.q_200
  value: 0.7140008716098176
  stderr: 0.001002787090760719
- name: model2_peculiar.n200.ratio_25.q_200
  value: 0.7454494250776701
  stderr: 0.0008368387218558418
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
  value: 0.7677431266781781
  stderr: 0.0011888942513950966
- name: model2_event_average.n200.ratio_25.q_300
  value: 0.7058008053211265
  stderr: 0.001007880799217372
- name: model2_peculiar.n200.ratio_25.q_300
  value: 0.7490510417655382
  stderr: 0.0005712139057601306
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
  value: 0.17800353631670907
  stderr: 0.0001841144947071643
- name: model2_event_average.n2000.ratio_25.q_1
  value: 0.17792277474099494
  stderr: 0.00018403398664971164
- name: model2_peculiar.n2000.ratio_25.q_1
  value: 0.1781440605916016
  stderr: 0.00018435091165671768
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
  value: 0.2712902842245194
  stderr: 0.000150841405638153
- name: model2_event_average.n2000.ratio_25.q_2
  value: 0.271138604340567
  stderr: 0.00015080573928090844
- name: model2_peculiar.n2000.ratio_25.q_2
  value: 0.2714133990164264
  stderr: 0.00014929231344154183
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
  value: 0.33896918452894637
  stderr: 0.00028972055790133633
- name: model2_event_average.n2000.ratio_25.q_3
  value: 0.3387557754586727
  stderr: 0.0002895194715808113
- name: model2_peculiar.n2000.ratio_25.q_3
  value: 0.33906896280824544
  stderr: 0.00029166283401204285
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
  value: 0.42907179966185344
  stderr: 0.0003644970074176372
- name: model2_event_average.n2000.ratio_25.q_5
  value: 0.42875265774325927
  stderr: 0.0003642629589398031
- name: model2_peculiar.n2000.ratio_25.q_5
  value: 0.42912924371475
  stderr: 0.0003613834818925306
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
  value: 0.5452085084031443
  stderr: 0.0006406319741600572
- name: model2_event_average.n2000.ratio_25.q_10
  value: 0.5446819151384671
  stderr: 0.0006400945617005438
- name: model2_peculiar.n2000.ratio_25.q_10
  value: 0.5451895718120956
  stderr: 0.0006404782352953695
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
  value: 0.6316709041948312
  stderr: 0.0008186986427066446
- name: model2_event_average.n2000.ratio_25.q_20
  value: 0.6308246438489392
  stderr: 0.0008179807502068978
- name: model2_peculiar.n2000.ratio_25.q_20
  value: 0.6314517209926647
  stderr: 0.0008246117676004121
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
  value: 0.6671834196472444
  stderr: 0.0009126390190016941
- name: model2_event_average.n2000.ratio_25.q_30
  value: 0.6660503423334485
  stderr: 0.0009107161242818373
- name: model2_peculiar.n2000.ratio_25.q_30
  value: 0.6668613272179215
  stderr: 0.0008889921366620491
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
  value: 0.6993254858287445
  stderr: 0.001049308104576559
- name: model2_event_average.n2000.ratio_25.q_50
  value: 0.6976686391460469
  stderr: 0.0010461074610912632
- name: model2_peculiar.n2000.ratio_25.q_50
  value: 0.6989083859782489
  stderr: 0.0010225872303046054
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
  value: 0.7274193869112016
  stderr: 0.0007212271333972164
- name: model2_event_average.n2000.ratio_25.q_100
  value: 0.7244522715222371
  stderr: 0.0007153513457935528
- name: model2_peculiar.n2000.ratio_25.q_100
  value: 0.7262720661763352
  stderr: 0.0006841645690981816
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
  value: 0.7417241741762096
  stderr: 0.0006431209773535737
- name: model2_event_average.n2000.ratio_25.q_200
  value: 0.7362452290863531
  stderr: 0.0006330608711673833
- name: model2_peculiar.n2000.ratio_25.q_200
  value: 0.7401662075818363
  stderr: 0.0005795119147602888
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
  value: 0.7480404816567795
  stderr: 0.0006556148298613361
- name: model2_event_average.n2000.ratio_25.q_300
  value: 0.7401122044839188
  stderr: 0.0006422178467791156
- name: model2_peculiar.n2000.ratio_25.q_300
  value: 0.7450881795817188
  stderr: 0.0006472610054449234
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
  value: -0.0002312045509318128
  stderr: 0.00010573438674378132
- name: deviation.phase.n200.ratio_25.q_1
  value: -0.0008120514752464059
  stderr: 5.65705857252065e-7
- name: deviation.centre_of_mass.n200.ratio_25.q_1
  value: -0.0022478711091467873
  stderr: 0.000011472322528729797
- name: deviation.left_over.n200.ratio_25.q_1
  value: 0.0028287180334613804
  stderr: 0.00011108399898928189
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_1
  value: -0.0025590624456263145
  stderr: 6.6089758143756e-7
- name: deviation.total.n200.ratio_25.q_2
  value: -0.0010486832737167662
  stderr: 0.000246105747847822
- name: deviation.phase.n200.ratio_25.q_2
  value: -0.0015233904432400136
  stderr: 1.6565620567641694e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_2
  value: -0.0027527651582376356
  stderr: 0.000017240996079371797
- name: deviation.left_over.n200.ratio_25.q_2
  value: 0.003227472327760883
  stderr: 0.0002478421669990323
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_2
  value: -0.003126964229714868
  stderr: 1.4726948780417534e-6
- name: deviation.total.n200.ratio_25.q_3
  value: -0.0010601722397794444
  stderr: 0.0003360821570509599
- name: deviation.phase.n200.ratio_25.q_3
  value: -0.002147366373001336
  stderr: 3.6822709195580176e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_3
  value: -0.003214198206904717
  stderr: 0.0000305963484084967
- name: deviation.left_over.n200.ratio_25.q_3
  value: 0.0043013923401266085
  stderr: 0.0003258159187661723
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_3
  value: -0.003525388340313129
  stderr: 1.95413018268646e-6
- name: deviation.total.n200.ratio_25.q_5
  value: -0.0031253294227926443
  stderr: 0.0004994566607432764
- name: deviation.phase.n200.ratio_25.q_5
  value: -0.0032001901664422405
  stderr: 4.477627271118238e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_5
  value: -0.0037921941277746507
  stderr: 0.000042678093516451825
- name: deviation.left_over.n200.ratio_25.q_5
  value: 0.003867054871424247
  stderr: 0.0004921586855559893
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_5
  value: -0.004031084722545264
  stderr: 2.775322621580501e-6
- name: deviation.total.n200.ratio_25.q_10
  value: -0.005998548990538866
  stderr: 0.0006050535356435324
- name: deviation.phase.n200.ratio_25.q_10
  value: -0.005247420188226881
  stderr: 9.985670255858763e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_10
  value: -0.005042209693500221
  stderr: 0.00006516113636446344
- name: deviation.left_over.n200.ratio_25.q_10
  value: 0.004291080891188237
  stderr: 0.0005763980465318
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_10
  value: -0.004641049566259325
  stderr: 3.176038125720924e-6
- name: deviation.total.n200.ratio_25.q_20
  value: -0.012134443531098493
  stderr: 0.0008161581368360591
- name: deviation.phase.n200.ratio_25.q_20
  value: -0.008494189723653678
  stderr: 0.00002189627666206674
- name: deviation.centre_of_mass.n200.ratio_25.q_20
  value: -0.006725253526991493
  stderr: 0.00009528822462128978
- name: deviation.left_over.n200.ratio_25.q_20
  value: 0.003084999719546677
  stderr: 0.000836023826161242
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_20
  value: -0.005068521686991789
  stderr: 4.129270207969679e-6
- name: deviation.total.n200.ratio_25.q_30
  value: -0.015404126656751171
  stderr: 0.0008652036695024316
- name: deviation.phase.n200.ratio_25.q_30
  value: -0.011304612346085374
  stderr: 0.000039201082385224456
- name: deviation.centre_of_mass.n200.ratio_25.q_30
  value: -0.008689350116041883
  stderr: 0.00019972493624910299
- name: deviation.left_over.n200.ratio_25.q_30
  value: 0.004589835805376086
  stderr: 0.0008406980951244086
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_30
  value: -0.0052435850463179445
  stderr: 4.335764949106729e-6
- name: deviation.total.n200.ratio_25.q_50
  value: -0.02240011119888663
  stderr: 0.0009508395125792576
- name: deviation.phase.n200.ratio_25.q_50
  value: -0.016678158493895423
  stderr: 0.000059960076954621964
- name: deviation.centre_of_mass.n200.ratio_25.q_50
  value: -0.011537367372188356
  stderr: 0.0002508608202838283
- name: deviation.left_over.n200.ratio_25.q_50
  value: 0.00581541466719715
  stderr: 0.000975922662902695
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_50
  value: -0.0053910237591556776
  stderr: 4.781296356695558e-6
- name: deviation.total.n200.ratio_25.q_100
  value: -0.043499425512326106
  stderr: 0.0006460161701364778
  headline: true
- name: deviation.phase.n200.ratio_25.q_100
  value: -0.029504593329286677
  stderr: 0.00008605284248509821
  headline: true
- name: deviation.centre_of_mass.n200.ratio_25.q_100
  value: -0.018783496096805852
  stderr: 0.00037665025910179473
  headline: true
- name: deviation.left_over.n200.ratio_25.q_100
  value: 0.004788663913766422
  stderr: 0.0005180031069576162
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_100
  value: -0.005477255061222985
  stderr: 3.24506882221774e-6
  headline: true
- name: deviation.total.n200.ratio_25.q_200
  value: -0.0801268692778061
  stderr: 0.0008550158577309676
- name: deviation.phase.n200.ratio_25.q_200
  value: -0.05454416444606103
  stderr: 0.00020400905264043498
- name: deviation.centre_of_mass.n200.ratio_25.q_200
  value: -0.03144855346785247
  stderr: 0.0006035030417304922
- name: deviation.left_over.n200.ratio_25.q_200
  value: 0.005865848636107396
  stderr: 0.0008368387218558418
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_200
  value: -0.005488762913833045
  stderr: 4.730035080216358e-6
- name: deviation.total.n200.ratio_25.q_300
  value: -0.11761110210566694
  stderr: 0.0007951824114789496
- name: deviation.phase.n200.ratio_25.q_300
  value: -0.07902464979469292
  stderr: 0.0002926000249614877
- name: deviation.centre_of_mass.n200.ratio_25.q_300
  value: -0.043250236444411616
  stderr: 0.0007554449268193559
- name: deviation.left_over.n200.ratio_25.q_300
  value: 0.0046637841334375985
  stderr: 0.0005712139057601306
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_300
  value: -0.005449989455544091
  stderr: 4.77733084579204e-6
- name: model2_heatings.h_1.ratio_1.q_100
  value: 0.9147113140246462
  stderr: 0.0008770051465474356
- name: model2_heatings.h_2.ratio_1.q_100
  value: 0.918514349861601
  stderr: 0.0010745754619287842
- name: model2_heatings.h_10.ratio_1.q_100
  value: 0.9260411573609267
  stderr: 0.0018210418023184877
- name: model2_heatings_diff.h_1_minus_h_2.ratio_1
  value: -0.003803035836954738
  stderr: 0.0013870293617837183
- name: model2_heatings_diff.h_1_minus_h_10.ratio_1
  value: -0.01132984333628051
  stderr: 0.0020212202435316282
- name: model2_heatings_diff.h_2_minus_h_10.ratio_1
  value: -0.007526807499325772
  stderr: 0.0021144516237480643
- name: model2_heatings.h_1.ratio_5.q_100
  value: 0.7525231508111759
  stderr: 0.0008851299195674203
- name: model2_heatings.h_2.ratio_5.q_100
  value: 0.7387918481892649
  stderr: 0.0007145781902818522
- name: model2_heatings.h_10.ratio_5.q_100
  value: 0.6423588145887653
  stderr: 0.0008984080456625544
- name: model2_heatings_diff.h_1_minus_h_2.ratio_5
  value: 0.013731302621911023
  stderr: 0.0011375750368832443
- name: model2_heatings_diff.h_1_minus_h_10.ratio_5
  value: 0.11016433622241062
  stderr: 0.0012611867391566715
- name: model2_heatings_diff.h_2_minus_h_10.ratio_5
  value: 0.0964330336004996
  stderr: 0.0011479368478003037
- name: model2_heatings.h_1.ratio_25.q_100
  value: 0.697280864129728
  stderr: 0.0005814870762302057
- name: model2_heatings.h_2.ratio_25.q_100
  value: 0.6816995177469767
  stderr: 0.0009836791411799324
- name: model2_heatings.h_10.ratio_25.q_100
  value: 0.5567789967580583
  stderr: 0.000560117687625136
- name: model2_heatings_diff.h_1_minus_h_2.ratio_25
  value: 0.015581346382751327
  stderr: 0.0011426950041963264
- name: model2_heatings_diff.h_1_minus_h_10.ratio_25
  value: 0.1405018673716697
  stderr: 0.0008073778816720721
- name: model2_heatings_diff.h_2_minus_h_10.ratio_25
  value: 0.12492052098891837
  stderr: 0.0011319701748646114
