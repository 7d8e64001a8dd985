target: fig4
quality: paper
seed: 3791726561321787386
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig4.yaml
overrides:
- seed=3791726561321787386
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
  value: 0.97847081129962
  stderr: 0.0004770971554946428
- name: model2.n200.ratio_1.q_2
  value: 0.9667046778165139
  stderr: 0.0008386693632617804
- name: model2.n200.ratio_1.q_3
  value: 0.9577483880590664
  stderr: 0.0009409413137071085
- name: model2.n200.ratio_1.q_5
  value: 0.9492786049885665
  stderr: 0.0006781931721184329
- name: model2.n200.ratio_1.q_10
  value: 0.939811833071336
  stderr: 0.0009942237236648408
  headline: true
- name: model2.n200.ratio_1.q_20
  value: 0.9331854367389545
  stderr: 0.0008399328899081744
- name: model2.n200.ratio_1.q_30
  value: 0.9261233804873342
  stderr: 0.0009614727181913986
- name: model2.n200.ratio_1.q_50
  value: 0.9259446862630498
  stderr: 0.0009444662463601712
- name: model2.n200.ratio_1.q_100
  value: 0.9191151726099881
  stderr: 0.001011381878851538
  headline: true
- name: model2.n200.ratio_1.q_200
  value: 0.9056039358395802
  stderr: 0.0012186279877832579
- name: model2.n200.ratio_1.q_300
  value: 0.8989433195758834
  stderr: 0.00118732603633013
- name: model2.n2000.ratio_1.q_1
  value: 0.9785404436885188
  stderr: 0.000551108997205389
- name: model2.n2000.ratio_1.q_2
  value: 0.9655425230325051
  stderr: 0.0009906964316135408
- name: model2.n2000.ratio_1.q_3
  value: 0.9599331401401177
  stderr: 0.0006749356028410095
- name: model2.n2000.ratio_1.q_5
  value: 0.950902052880883
  stderr: 0.0010876586939383137
- name: model2.n2000.ratio_1.q_10
  value: 0.9412588275680555
  stderr: 0.0009779000724711069
  headline: true
- name: model2.n2000.ratio_1.q_20
  value: 0.934072408304276
  stderr: 0.0010381070016451286
- name: model2.n2000.ratio_1.q_30
  value: 0.932635162924904
  stderr: 0.0012327522293144142
- name: model2.n2000.ratio_1.q_50
  value: 0.9285519285103414
  stderr: 0.0016893637889147588
- name: model2.n2000.ratio_1.q_100
  value: 0.9259383816645661
  stderr: 0.000926259031098199
  headline: true
- name: model2.n2000.ratio_1.q_200
  value: 0.9244106490907682
  stderr: 0.0007639262535174006
- name: model2.n2000.ratio_1.q_300
  value: 0.9214428208786096
  stderr: 0.000673951542209916
- name: model3.gamma.ratio_1.q_1
  value: 0.9718906410000178
  stderr: 0.0
- name: closure.gamma.ratio_1.q_1
  value: 0.9786309971805885
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_1
  value: 0.006580170299602228
  stderr: 0.0004770971554946428
- name: model3.gamma.ratio_1.q_2
  value: 0.959230213520063
  stderr: 0.0
- name: closure.gamma.ratio_1.q_2
  value: 0.966824169325249
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_2
  value: 0.007474464296450933
  stderr: 0.0008386693632617804
- name: model3.gamma.ratio_1.q_3
  value: 0.9520280389188366
  stderr: 0.0
- name: closure.gamma.ratio_1.q_3
  value: 0.9593346861682246
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_3
  value: 0.005720349140229786
  stderr: 0.0009409413137071085
- name: model3.gamma.ratio_1.q_5
  value: 0.9441326555138971
  stderr: 0.0
- name: closure.gamma.ratio_1.q_5
  value: 0.9503717830586925
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_5
  value: 0.005145949474669398
  stderr: 0.0006781931721184329
- name: model3.gamma.ratio_1.q_10
  value: 0.9362654201652643
  stderr: 0.0
- name: closure.gamma.ratio_1.q_10
  value: 0.9405432960842635
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_10
  value: 0.0035464129060717164
  stderr: 0.0009942237236648408
- name: model3.gamma.ratio_1.q_20
  value: 0.9314379701613075
  stderr: 0.0
- name: closure.gamma.ratio_1.q_20
  value: 0.9340087678950133
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_20
  value: 0.0017474665776470166
  stderr: 0.0008399328899081744
- name: model3.gamma.ratio_1.q_30
  value: 0.9296621017173998
  stderr: 0.0
- name: closure.gamma.ratio_1.q_30
  value: 0.9314992669086363
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_30
  value: -0.0035387212300656
  stderr: 0.0009614727181913986
- name: model3.gamma.ratio_1.q_50
  value: 0.9281737684417461
  stderr: 0.0
- name: closure.gamma.ratio_1.q_50
  value: 0.9293499339780102
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_50
  value: -0.002229082178696329
  stderr: 0.0009444662463601712
- name: model3.gamma.ratio_1.q_100
  value: 0.927015517666031
  stderr: 0.0
- name: closure.gamma.ratio_1.q_100
  value: 0.9276472872195619
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_100
  value: -0.007900345056042868
  stderr: 0.001011381878851538
- name: model3.gamma.ratio_1.q_200
  value: 0.9264222701797659
  stderr: 0.0
- name: closure.gamma.ratio_1.q_200
  value: 0.9267648135014389
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_200
  value: -0.02081833434018565
  stderr: 0.0012186279877832579
- name: model3.gamma.ratio_1.q_300
  value: 0.9262223720144511
  stderr: 0.0
- name: closure.gamma.ratio_1.q_300
  value: 0.9264658523420527
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_300
  value: -0.027279052438567764
  stderr: 0.00118732603633013
- name: model3_monte_carlo.gamma.ratio_1.q_1
  value: 0.9719104344712085
  stderr: 0.00007597904153720836
- name: model3_monte_carlo.gamma.ratio_1.q_10
  value: 0.9365419352562177
  stderr: 0.0003456381075463288
- name: model3_monte_carlo.gamma.ratio_1.q_100
  value: 0.9283514138904649
  stderr: 0.0013232546409334687
- name: model2.n200.ratio_5.q_1
  value: 0.3257050197686611
  stderr: 0.00026066144308698705
- name: model2.n200.ratio_5.q_2
  value: 0.4070276044278923
  stderr: 0.0003462353945634089
- name: model2.n200.ratio_5.q_3
  value: 0.4642504940177438
  stderr: 0.00044706744339152726
- name: model2.n200.ratio_5.q_5
  value: 0.5390112053647194
  stderr: 0.0005607160680531674
- name: model2.n200.ratio_5.q_10
  value: 0.6301394313959091
  stderr: 0.0005946191955280267
  headline: true
- name: model2.n200.ratio_5.q_20
  value: 0.6929243901529721
  stderr: 0.0006759452604017441
- name: model2.n200.ratio_5.q_30
  value: 0.718834848335682
  stderr: 0.0008551683602816195
- name: model2.n200.ratio_5.q_50
  value: 0.7356189540075736
  stderr: 0.0009446355464732048
- name: model2.n200.ratio_5.q_100
  value: 0.7392115970279125
  stderr: 0.0006957966049841968
  headline: true
- name: model2.n200.ratio_5.q_200
  value: 0.7194063891870031
  stderr: 0.0008882308893749946
- name: model2.n200.ratio_5.q_300
  value: 0.6899820246194315
  stderr: 0.0009966064995672692
- name: model2.n2000.ratio_5.q_1
  value: 0.32576922827997484
  stderr: 0.00017694535290253529
- name: model2.n2000.ratio_5.q_2
  value: 0.4083194176896128
  stderr: 0.00034809141465388753
- name: model2.n2000.ratio_5.q_3
  value: 0.46560025164989727
  stderr: 0.00044248950449053405
- name: model2.n2000.ratio_5.q_5
  value: 0.5420554094572013
  stderr: 0.00047967885037683425
- name: model2.n2000.ratio_5.q_10
  value: 0.63318118355533
  stderr: 0.0009454809577413368
  headline: true
- name: model2.n2000.ratio_5.q_20
  value: 0.7017220739644707
  stderr: 0.0007744447015764707
- name: model2.n2000.ratio_5.q_30
  value: 0.7299782859656905
  stderr: 0.0009960829652439893
- name: model2.n2000.ratio_5.q_50
  value: 0.7535052912105162
  stderr: 0.0010926749668379052
- name: model2.n2000.ratio_5.q_100
  value: 0.7717528211213547
  stderr: 0.001006403412915346
  headline: true
- name: model2.n2000.ratio_5.q_200
  value: 0.7799951833739038
  stderr: 0.0008003796035302606
- name: model2.n2000.ratio_5.q_300
  value: 0.7799389589586556
  stderr: 0.000682400865146377
- name: model3.gamma.ratio_5.q_1
  value: 0.37153867836300714
  stderr: 0.0
- name: closure.gamma.ratio_5.q_1
  value: 0.3259264131335588
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_1
  value: -0.045833658594346016
  stderr: 0.00026066144308698705
- name: model3.gamma.ratio_5.q_2
  value: 0.46661103914749547
  stderr: 0.0
- name: closure.gamma.ratio_5.q_2
  value: 0.4080184271713859
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_2
  value: -0.059583434719603146
  stderr: 0.0003462353945634089
- name: model3.gamma.ratio_5.q_3
  value: 0.5270274926787654
  stderr: 0.0
- name: closure.gamma.ratio_5.q_3
  value: 0.46577084316610695
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_3
  value: -0.06277699866102154
  stderr: 0.00044706744339152726
- name: model3.gamma.ratio_5.q_5
  value: 0.5994410295804512
  stderr: 0.0
- name: closure.gamma.ratio_5.q_5
  value: 0.5416538777258291
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_5
  value: -0.06042982421573184
  stderr: 0.0005607160680531674
- name: model3.gamma.ratio_5.q_10
  value: 0.6789875054351935
  stderr: 0.0
- name: closure.gamma.ratio_5.q_10
  value: 0.6347518052590947
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_10
  value: -0.04884807403928437
  stderr: 0.0005946191955280267
- name: model3.gamma.ratio_5.q_20
  value: 0.731955506629717
  stderr: 0.0
- name: closure.gamma.ratio_5.q_20
  value: 0.7033282506966723
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_20
  value: -0.03903111647674484
  stderr: 0.0006759452604017441
- name: model3.gamma.ratio_5.q_30
  value: 0.7523144167286744
  stderr: 0.0
- name: closure.gamma.ratio_5.q_30
  value: 0.7312614462511796
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_30
  value: -0.033479568392992376
  stderr: 0.0008551683602816195
- name: model3.gamma.ratio_5.q_50
  value: 0.7697589916132442
  stderr: 0.0
- name: closure.gamma.ratio_5.q_50
  value: 0.7559440153319013
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_50
  value: -0.03414003760567064
  stderr: 0.0009446355464732048
- name: model3.gamma.ratio_5.q_100
  value: 0.7835831277368418
  stderr: 0.0
- name: closure.gamma.ratio_5.q_100
  value: 0.7760154040555995
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_100
  value: -0.044371530708929297
  stderr: 0.0006957966049841968
- name: model3.gamma.ratio_5.q_200
  value: 0.7907498477273898
  stderr: 0.0
- name: closure.gamma.ratio_5.q_200
  value: 0.7866045713585396
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_200
  value: -0.0713434585403867
  stderr: 0.0008882308893749946
- name: model3.gamma.ratio_5.q_300
  value: 0.7931780312786656
  stderr: 0.0
- name: closure.gamma.ratio_5.q_300
  value: 0.7902213453357181
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_300
  value: -0.10319600665923412
  stderr: 0.0009966064995672692
- name: model3_monte_carlo.gamma.ratio_5.q_1
  value: 0.3716585537096749
  stderr: 0.00021069868214770388
- name: model3_monte_carlo.gamma.ratio_5.q_10
  value: 0.678558053758654
  stderr: 0.0003175877766935911
- name: model3_monte_carlo.gamma.ratio_5.q_100
  value: 0.7856215161060459
  stderr: 0.001231181604075426
- name: model2.n200.ratio_25.q_1
  value: 0.17755655859458755
  stderr: 0.00018914238051545131
- name: model2.n200.ratio_25.q_2
  value: 0.2702644680753295
  stderr: 0.00026411648097656067
- name: model2.n200.ratio_25.q_3
  value: 0.33655248589649317
  stderr: 0.0002439618785282906
- name: model2.n200.ratio_25.q_5
  value: 0.42636142953295364
  stderr: 0.00034548838702903206
- name: model2.n200.ratio_25.q_10
  value: 0.5368096799890877
  stderr: 0.0006128077261168552
  headline: true
- name: model2.n200.ratio_25.q_20
  value: 0.6203709957178225
  stderr: 0.0007647086709413834
- name: model2.n200.ratio_25.q_30
  value: 0.652115888328854
  stderr: 0.0007952664885634177
- name: model2.n200.ratio_25.q_50
  value: 0.6742304681847555
  stderr: 0.0010703269579398352
- name: model2.n200.ratio_25.q_100
  value: 0.683987416725482
  stderr: 0.000679198356517278
  headline: true
- name: model2.n200.ratio_25.q_200
  value: 0.6590673044122172
  stderr: 0.0006092253924647614
- name: model2.n200.ratio_25.q_300
  value: 0.6249112338797961
  stderr: 0.0008198996248479191
- name: model2.n2000.ratio_25.q_1
  value: 0.17795420064980727
  stderr: 0.00014377352031828028
- name: model2.n2000.ratio_25.q_2
  value: 0.27097405502543453
  stderr: 0.00026809926072703897
- name: model2.n2000.ratio_25.q_3
  value: 0.33821496834050346
  stderr: 0.0003777316945106191
- name: model2.n2000.ratio_25.q_5
  value: 0.42965704793124887
  stderr: 0.0005607551737763614
- name: model2.n2000.ratio_25.q_10
  value: 0.5442116715493222
  stderr: 0.0004373474040851086
  headline: true
- name: model2.n2000.ratio_25.q_20
  value: 0.6303742073236768
  stderr: 0.0007911520557441986
- name: model2.n2000.ratio_25.q_30
  value: 0.6656103064519926
  stderr: 0.001006682538903443
- name: model2.n2000.ratio_25.q_50
  value: 0.6960472505257352
  stderr: 0.0008737644863765202
- name: model2.n2000.ratio_25.q_100
  value: 0.7212547162445495
  stderr: 0.0009190121258142341
  headline: true
- name: model2.n2000.ratio_25.q_200
  value: 0.7318987845765376
  stderr: 0.0006477620919374809
- name: model2.n2000.ratio_25.q_300
  value: 0.7313139042711039
  stderr: 0.0006129677958803854
- name: model3.gamma.ratio_25.q_1
  value: 0.22944302861224067
  stderr: 0.0
- name: closure.gamma.ratio_25.q_1
  value: 0.17794855719219443
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_1
  value: -0.05188647001765312
  stderr: 0.00018914238051545131
- name: model3.gamma.ratio_25.q_2
  value: 0.33951364446907545
  stderr: 0.0
- name: closure.gamma.ratio_25.q_2
  value: 0.27123375227977775
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_2
  value: -0.06924917639374595
  stderr: 0.00026411648097656067
- name: model3.gamma.ratio_25.q_3
  value: 0.41145481623985175
  stderr: 0.0
- name: closure.gamma.ratio_25.q_3
  value: 0.33852428643579735
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_3
  value: -0.07490233034335858
  stderr: 0.0002439618785282906
- name: model3.gamma.ratio_25.q_5
  value: 0.49980931004417034
  stderr: 0.0
- name: closure.gamma.ratio_25.q_5
  value: 0.4291114731906165
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_5
  value: -0.0734478805112167
  stderr: 0.00034548838702903206
- name: model3.gamma.ratio_25.q_10
  value: 0.5996479986247183
  stderr: 0.0
- name: closure.gamma.ratio_25.q_10
  value: 0.5437612196993097
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_10
  value: -0.06283831863563061
  stderr: 0.0006128077261168552
- name: model3.gamma.ratio_25.q_20
  value: 0.6678059518776752
  stderr: 0.0
- name: closure.gamma.ratio_25.q_20
  value: 0.6307992377364001
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_20
  value: -0.047434956159852715
  stderr: 0.0007647086709413834
- name: model3.gamma.ratio_25.q_30
  value: 0.6943706026679037
  stderr: 0.0
- name: closure.gamma.ratio_25.q_30
  value: 0.6669039609863154
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_30
  value: -0.042254714339049704
  stderr: 0.0007952664885634177
- name: model3.gamma.ratio_25.q_50
  value: 0.7172976560482027
  stderr: 0.0
- name: closure.gamma.ratio_25.q_50
  value: 0.699128301708986
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_50
  value: -0.04306718786344721
  stderr: 0.0010703269579398352
- name: model3.gamma.ratio_25.q_100
  value: 0.7355757176821446
  stderr: 0.0
- name: closure.gamma.ratio_25.q_100
  value: 0.7255577650488529
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_100
  value: -0.05158830095666256
  stderr: 0.000679198356517278
- name: model3.gamma.ratio_25.q_200
  value: 0.7450897577309938
  stderr: 0.0
- name: closure.gamma.ratio_25.q_200
  value: 0.7395835764415627
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_200
  value: -0.08602245331877667
  stderr: 0.0006092253924647614
- name: model3.gamma.ratio_25.q_300
  value: 0.7483192059523197
  stderr: 0.0
- name: closure.gamma.ratio_25.q_300
  value: 0.7443872576321006
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_300
  value: -0.12340797207252363
  stderr: 0.0008198996248479191
- name: model3_monte_carlo.gamma.ratio_25.q_1
  value: 0.2295363270684934
  stderr: 0.00030952173893494936
- name: model3_monte_carlo.gamma.ratio_25.q_10
  value: 0.6005047054491058
  stderr: 0.0004641756120192561
- name: model3_monte_carlo.gamma.ratio_25.q_100
  value: 0.7362627372895113
  stderr: 0.0011213325058597272
- name: model2_before_heating.n200.ratio_1.q_1
  value: 0.978247574607916
  stderr: 0.00047679749407821903
- name: model2_event_average.n200.ratio_1.q_1
  value: 0.9783591484843863
  stderr: 0.00047704536064683395
- name: model2_peculiar.n200.ratio_1.q_1
  value: 0.984991406087262
  stderr: 0.000476994674570961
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
  value: 0.9663351270826066
  stderr: 0.0008407319443162868
- name: model2_event_average.n200.ratio_1.q_2
  value: 0.9665175957460719
  stderr: 0.000839636528483908
- name: model2_peculiar.n200.ratio_1.q_2
  value: 0.9731008509281681
  stderr: 0.0008279871204968622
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
  value: 0.9572943477161449
  stderr: 0.0009370864440529345
- name: model2_event_average.n200.ratio_1.q_3
  value: 0.9575248753860172
  stderr: 0.000939202559845759
- name: model2_peculiar.n200.ratio_1.q_3
  value: 0.9642475886527945
  stderr: 0.0009358972974483054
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
  value: 0.9486736266166129
  stderr: 0.0006793626211435903
- name: model2_event_average.n200.ratio_1.q_5
  value: 0.948970292257433
  stderr: 0.00068055869502465
- name: model2_peculiar.n200.ratio_1.q_5
  value: 0.9558722417397713
  stderr: 0.0006820292857089055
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
  value: 0.9389311805639542
  stderr: 0.0009906376855209483
- name: model2_event_average.n200.ratio_1.q_10
  value: 0.9393495631900414
  stderr: 0.000994374540247083
- name: model2_peculiar.n200.ratio_1.q_10
  value: 0.9470598808849554
  stderr: 0.0009987990866584641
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
  value: 0.9320210974037193
  stderr: 0.0008015937972429334
- name: model2_event_average.n200.ratio_1.q_20
  value: 0.9325955850889108
  stderr: 0.0008262266795952913
- name: model2_peculiar.n200.ratio_1.q_20
  value: 0.9413266680031244
  stderr: 0.0008682135645718509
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
  value: 0.9244914500508671
  stderr: 0.0009953802945016125
- name: model2_event_average.n200.ratio_1.q_30
  value: 0.9253032290644413
  stderr: 0.0009768491441863561
- name: model2_peculiar.n200.ratio_1.q_30
  value: 0.9351157075115563
  stderr: 0.0009453043305035924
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
  value: 0.9235131671800162
  stderr: 0.0009094636366793891
- name: model2_event_average.n200.ratio_1.q_50
  value: 0.9247280849746621
  stderr: 0.000937458206707427
- name: model2_peculiar.n200.ratio_1.q_50
  value: 0.937359051005701
  stderr: 0.0009702951793985881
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
  value: 0.9145170078338937
  stderr: 0.0009165613078588844
- name: model2_event_average.n200.ratio_1.q_100
  value: 0.9167544993894339
  stderr: 0.0009782578568108724
- name: model2_peculiar.n200.ratio_1.q_100
  value: 0.9350307003896944
  stderr: 0.000886500724175113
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
  value: 0.8965605546998309
  stderr: 0.0010473546055730736
- name: model2_event_average.n200.ratio_1.q_200
  value: 0.9008062122555864
  stderr: 0.0010586454655122798
- name: model2_peculiar.n200.ratio_1.q_200
  value: 0.9320373396845119
  stderr: 0.0007766922087313338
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
  value: 0.8839206472532599
  stderr: 0.0008969286069633934
- name: model2_event_average.n200.ratio_1.q_300
  value: 0.8904756914596214
  stderr: 0.0010880094639696956
- name: model2_peculiar.n200.ratio_1.q_300
  value: 0.9328114237275555
  stderr: 0.0009870733234403773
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
  value: 0.9785185998291533
  stderr: 0.0005511613966436759
- name: model2_event_average.n2000.ratio_1.q_1
  value: 0.9785295712688838
  stderr: 0.0005511087308809984
- name: model2_peculiar.n2000.ratio_1.q_1
  value: 0.9791802879899131
  stderr: 0.0005483821603739459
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
  value: 0.9655074290448981
  stderr: 0.0009907343597228523
- name: model2_event_average.n2000.ratio_1.q_2
  value: 0.9655248224670413
  stderr: 0.0009907573067138018
- name: model2_peculiar.n2000.ratio_1.q_2
  value: 0.9661832928735443
  stderr: 0.0009996935426709666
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
  value: 0.9598885174276094
  stderr: 0.0006746496021385362
- name: model2_event_average.n2000.ratio_1.q_3
  value: 0.9599105613809831
  stderr: 0.0006747799786499993
- name: model2_peculiar.n2000.ratio_1.q_3
  value: 0.9605807282750066
  stderr: 0.0006755696597508168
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
  value: 0.9508421503924032
  stderr: 0.0010873771813645731
- name: model2_event_average.n2000.ratio_1.q_5
  value: 0.9508722595773071
  stderr: 0.0010877141340116087
- name: model2_peculiar.n2000.ratio_1.q_5
  value: 0.9515774821426223
  stderr: 0.0010868711115988646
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
  value: 0.9411737111335189
  stderr: 0.00097854153454657
- name: model2_event_average.n2000.ratio_1.q_10
  value: 0.9412166954845249
  stderr: 0.0009784960874957415
- name: model2_peculiar.n2000.ratio_1.q_10
  value: 0.9419565653258658
  stderr: 0.0009760265507489901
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
  value: 0.9339515951277931
  stderr: 0.001036110188911357
- name: model2_event_average.n2000.ratio_1.q_20
  value: 0.934010584817434
  stderr: 0.001036438861214119
- name: model2_peculiar.n2000.ratio_1.q_20
  value: 0.934880504920606
  stderr: 0.001014970098625774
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
  value: 0.9324717250529116
  stderr: 0.0012325699296179128
- name: model2_event_average.n2000.ratio_1.q_30
  value: 0.9325517319994444
  stderr: 0.0012325779322667231
- name: model2_peculiar.n2000.ratio_1.q_30
  value: 0.9336654121863136
  stderr: 0.001210868737649813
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
  value: 0.9283249725459869
  stderr: 0.0016862911608781
- name: model2_event_average.n2000.ratio_1.q_50
  value: 0.9284410542135683
  stderr: 0.0016884446316633433
- name: model2_peculiar.n2000.ratio_1.q_50
  value: 0.9297145101660858
  stderr: 0.001696420674003663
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
  value: 0.9255623295290037
  stderr: 0.0009242874882450364
- name: model2_event_average.n2000.ratio_1.q_100
  value: 0.9257440793602195
  stderr: 0.0009258214195233632
- name: model2_peculiar.n2000.ratio_1.q_100
  value: 0.9274847531534387
  stderr: 0.0008544086944823901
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
  value: 0.9236562680970123
  stderr: 0.0007514427687023569
- name: model2_event_average.n2000.ratio_1.q_200
  value: 0.9240207018378923
  stderr: 0.0007648407305474057
- name: model2_peculiar.n2000.ratio_1.q_200
  value: 0.9272306149143769
  stderr: 0.0007576200319307421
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
  value: 0.9204415581111882
  stderr: 0.0006534865526630048
- name: model2_event_average.n2000.ratio_1.q_300
  value: 0.9209410780374014
  stderr: 0.0006669091384658714
- name: model2_peculiar.n2000.ratio_1.q_300
  value: 0.9249068105012106
  stderr: 0.0005291765643296679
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
  value: -0.00016018588096855524
  stderr: 0.0004770971554946428
- name: deviation.phase.n200.ratio_1.q_1
  value: 0.00011166281523367072
  stderr: 2.0077516769985516e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_1
  value: -0.006632257602875669
  stderr: 0.00003532670993323987
- name: deviation.left_over.n200.ratio_1.q_1
  value: 0.006360408906673443
  stderr: 0.000476994674570961
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_1
  value: -0.00663736824594241
  stderr: 1.89530677277239e-6
- name: deviation.total.n200.ratio_1.q_2
  value: -0.00011949150873502568
  stderr: 0.0008386693632617804
- name: deviation.phase.n200.ratio_1.q_2
  value: 0.00018708207044204617
  stderr: 4.0820040800432804e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_2
  value: -0.006583255182096237
  stderr: 0.000053906019103131425
- name: deviation.left_over.n200.ratio_1.q_2
  value: 0.006276681602919165
  stderr: 0.0008279871204968622
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_2
  value: -0.006590124439643352
  stderr: 3.3638483187980787e-6
- name: deviation.total.n200.ratio_1.q_3
  value: -0.001586298109158224
  stderr: 0.0009409413137071085
- name: deviation.phase.n200.ratio_1.q_3
  value: 0.00022351267304920874
  stderr: 5.424940207313145e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_3
  value: -0.006722713266777314
  stderr: 0.00005504253205956929
- name: deviation.left_over.n200.ratio_1.q_3
  value: 0.004912902484569881
  stderr: 0.0009358972974483054
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_3
  value: -0.006553983047782097
  stderr: 3.786495760966248e-6
- name: deviation.total.n200.ratio_1.q_5
  value: -0.0010931780701259886
  stderr: 0.0006781931721184329
- name: deviation.phase.n200.ratio_1.q_5
  value: 0.00030831273113351987
  stderr: 8.262115258554476e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_5
  value: -0.006901949482338243
  stderr: 0.000052192591660887395
- name: deviation.left_over.n200.ratio_1.q_5
  value: 0.005500458681078735
  stderr: 0.0006820292857089055
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_5
  value: -0.006519391414407605
  stderr: 2.7601201516811716e-6
- name: deviation.total.n200.ratio_1.q_10
  value: -0.0007314630129274802
  stderr: 0.0009942237236648408
- name: deviation.phase.n200.ratio_1.q_10
  value: 0.000462269881294608
  stderr: 0.000013059048673762188
- name: deviation.centre_of_mass.n200.ratio_1.q_10
  value: -0.007710317694914037
  stderr: 0.00008618918058897563
- name: deviation.left_over.n200.ratio_1.q_10
  value: 0.006516584800691949
  stderr: 0.0009987990866584641
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_10
  value: -0.006480242760505628
  stderr: 4.0597614159942794e-6
- name: deviation.total.n200.ratio_1.q_20
  value: -0.0008233311560588152
  stderr: 0.0008399328899081744
- name: deviation.phase.n200.ratio_1.q_20
  value: 0.0005898516500436601
  stderr: 0.000027261329116859934
- name: deviation.centre_of_mass.n200.ratio_1.q_20
  value: -0.00873108291421354
  stderr: 0.00014683139783771315
- name: deviation.left_over.n200.ratio_1.q_20
  value: 0.007317900108111064
  stderr: 0.0008682135645718509
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_20
  value: -0.00645260394550895
  stderr: 3.388955842803732e-6
- name: deviation.total.n200.ratio_1.q_30
  value: -0.005375886421302045
  stderr: 0.0009614727181913986
- name: deviation.phase.n200.ratio_1.q_30
  value: 0.0008201514228929341
  stderr: 0.00004325782040163137
- name: deviation.centre_of_mass.n200.ratio_1.q_30
  value: -0.00981247844711497
  stderr: 0.00017266749065394395
- name: deviation.left_over.n200.ratio_1.q_30
  value: 0.0036164406029199903
  stderr: 0.0009453043305035924
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_30
  value: -0.0064226179028161745
  stderr: 4.0268059073403155e-6
- name: deviation.total.n200.ratio_1.q_50
  value: -0.0034052477149604243
  stderr: 0.0009444662463601712
- name: deviation.phase.n200.ratio_1.q_50
  value: 0.001216601288387742
  stderr: 0.00008701341201325559
- name: deviation.centre_of_mass.n200.ratio_1.q_50
  value: -0.01263096603103897
  stderr: 0.00035473538652769306
- name: deviation.left_over.n200.ratio_1.q_50
  value: 0.008009117027690804
  stderr: 0.0009702951793985881
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_50
  value: -0.006420246556009479
  stderr: 3.8659437141391214e-6
- name: deviation.total.n200.ratio_1.q_100
  value: -0.008532114609573815
  stderr: 0.001011381878851538
  headline: true
- name: deviation.phase.n200.ratio_1.q_100
  value: 0.0023606732205542214
  stderr: 0.00014347955380729664
  headline: true
- name: deviation.centre_of_mass.n200.ratio_1.q_100
  value: -0.018276201000260506
  stderr: 0.0004070677221030408
  headline: true
- name: deviation.left_over.n200.ratio_1.q_100
  value: 0.007383413170132469
  stderr: 0.000886500724175113
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_100
  value: -0.006387275205659071
  stderr: 4.056137790165401e-6
  headline: true
- name: deviation.total.n200.ratio_1.q_200
  value: -0.0211608776618587
  stderr: 0.0012186279877832579
- name: deviation.phase.n200.ratio_1.q_200
  value: 0.004797723583993774
  stderr: 0.00025982056211061485
- name: deviation.centre_of_mass.n200.ratio_1.q_200
  value: -0.03123112742892542
  stderr: 0.0008648720138617583
- name: deviation.left_over.n200.ratio_1.q_200
  value: 0.005272526183072945
  stderr: 0.0007766922087313338
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_200
  value: -0.006320791274533
  stderr: 4.436944048893334e-6
- name: deviation.total.n200.ratio_1.q_300
  value: -0.02752253276616934
  stderr: 0.00118732603633013
- name: deviation.phase.n200.ratio_1.q_300
  value: 0.008467628116262005
  stderr: 0.00028396493797425853
- name: deviation.centre_of_mass.n200.ratio_1.q_300
  value: -0.04233573226793419
  stderr: 0.0008281543401978548
- name: deviation.left_over.n200.ratio_1.q_300
  value: 0.006345571385502846
  stderr: 0.0009870733234403773
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_300
  value: -0.006277344374969296
  stderr: 4.591633827734068e-6
- name: model2_before_heating.n200.ratio_5.q_1
  value: 0.32715650807013413
  stderr: 0.00026254804364365275
- name: model2_event_average.n200.ratio_5.q_1
  value: 0.3264295051273544
  stderr: 0.0002614232824653125
- name: model2_peculiar.n200.ratio_5.q_1
  value: 0.32967063786033296
  stderr: 0.0002591207889179385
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
  value: 0.4096664950492984
  stderr: 0.0003486238239633608
- name: model2_event_average.n200.ratio_5.q_2
  value: 0.40834564851291866
  stderr: 0.00034758977572917863
- name: model2_peculiar.n200.ratio_5.q_2
  value: 0.4119626934552523
  stderr: 0.000362434861902276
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
  value: 0.467888933325053
  stderr: 0.0004523361740924036
- name: model2_event_average.n200.ratio_5.q_3
  value: 0.4660702275983815
  stderr: 0.00044975397515940646
- name: model2_peculiar.n200.ratio_5.q_3
  value: 0.470061806584329
  stderr: 0.00044437317780310625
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
  value: 0.5443000677112826
  stderr: 0.0005715779034310794
- name: model2_event_average.n200.ratio_5.q_5
  value: 0.5416567557127668
  stderr: 0.0005652839314808012
- name: model2_peculiar.n200.ratio_5.q_5
  value: 0.5463692496675248
  stderr: 0.0005761745510412658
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
  value: 0.6385395745522029
  stderr: 0.0006070710700333578
- name: model2_event_average.n200.ratio_5.q_10
  value: 0.6343413840349079
  stderr: 0.0006014534698065765
- name: model2_peculiar.n200.ratio_5.q_10
  value: 0.6401804464049214
  stderr: 0.0005927279276232179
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
  value: 0.7059884306709532
  stderr: 0.000696255290079041
- name: model2_event_average.n200.ratio_5.q_20
  value: 0.6995020039659241
  stderr: 0.0006922078600742026
- name: model2_peculiar.n200.ratio_5.q_20
  value: 0.7072367608579125
  stderr: 0.000690136736001543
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
  value: 0.7360810530267106
  stderr: 0.0008629580632283264
- name: model2_event_average.n200.ratio_5.q_30
  value: 0.727518368360364
  stderr: 0.000839383282853073
- name: model2_peculiar.n200.ratio_5.q_30
  value: 0.7367168550133857
  stderr: 0.0008450253528725888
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
  value: 0.7606399794720972
  stderr: 0.0009883551704472217
- name: model2_event_average.n200.ratio_5.q_50
  value: 0.7483334227014848
  stderr: 0.0009629954048357725
- name: model2_peculiar.n200.ratio_5.q_50
  value: 0.7605271315606933
  stderr: 0.0009079512026032042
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
  value: 0.7825752690820432
  stderr: 0.0007677979225756001
- name: model2_event_average.n200.ratio_5.q_100
  value: 0.7617170713899796
  stderr: 0.0007153704918169545
- name: model2_peculiar.n200.ratio_5.q_100
  value: 0.7795383617011926
  stderr: 0.0008083444322105434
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
  value: 0.7957870526210039
  stderr: 0.001044141162119546
- name: model2_event_average.n200.ratio_5.q_200
  value: 0.7608407039539781
  stderr: 0.0010250755621073857
- name: model2_peculiar.n200.ratio_5.q_200
  value: 0.7931483513618826
  stderr: 0.0005630446646703334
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
  value: 0.7943524569105727
  stderr: 0.0013599264362349922
- name: model2_event_average.n200.ratio_5.q_300
  value: 0.7488066293514448
  stderr: 0.0012339717645241217
- name: model2_peculiar.n200.ratio_5.q_300
  value: 0.7946929458414153
  stderr: 0.0007170726224640285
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
  value: 0.3259134309159812
  stderr: 0.00017700243087526016
- name: model2_event_average.n2000.ratio_5.q_1
  value: 0.32584132828421786
  stderr: 0.00017696843210062796
- name: model2_peculiar.n2000.ratio_5.q_1
  value: 0.3261622244199783
  stderr: 0.00017591706162008768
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
  value: 0.408582981910882
  stderr: 0.0003483931304355299
- name: model2_event_average.n2000.ratio_5.q_2
  value: 0.40845118132637087
  stderr: 0.000348260328517316
- name: model2_peculiar.n2000.ratio_5.q_2
  value: 0.40881345872410046
  stderr: 0.00035054921995172656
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
  value: 0.46596364765590537
  stderr: 0.00044289523446167117
- name: model2_event_average.n2000.ratio_5.q_3
  value: 0.4657818597780094
  stderr: 0.00044271900027024325
- name: model2_peculiar.n2000.ratio_5.q_3
  value: 0.4661880951460762
  stderr: 0.00044117266581473287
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
  value: 0.5425841893706266
  stderr: 0.00048000349504814034
- name: model2_event_average.n2000.ratio_5.q_5
  value: 0.5423197985138088
  stderr: 0.00047975764831532247
- name: model2_peculiar.n2000.ratio_5.q_5
  value: 0.5427554147849518
  stderr: 0.00047961014227486864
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
  value: 0.6340204563130766
  stderr: 0.0009472590446344505
- name: model2_event_average.n2000.ratio_5.q_10
  value: 0.6336018160835815
  stderr: 0.0009464621328664019
- name: model2_peculiar.n2000.ratio_5.q_10
  value: 0.6341923713057444
  stderr: 0.0009506024186083652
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
  value: 0.7030385267923442
  stderr: 0.0007766468191597028
- name: model2_event_average.n2000.ratio_5.q_20
  value: 0.7023823697979623
  stderr: 0.0007757557990575216
- name: model2_peculiar.n2000.ratio_5.q_20
  value: 0.7031490728738574
  stderr: 0.0007842894446799488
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
  value: 0.7317229326368893
  stderr: 0.0009992494570870041
- name: model2_event_average.n2000.ratio_5.q_30
  value: 0.7308465900394886
  stderr: 0.0009969270346861234
- name: model2_peculiar.n2000.ratio_5.q_30
  value: 0.731738252139907
  stderr: 0.0010052550936573371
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
  value: 0.7560590674618716
  stderr: 0.0010951953715505694
- name: model2_event_average.n2000.ratio_5.q_50
  value: 0.754790161909676
  stderr: 0.0010962798086068945
- name: model2_peculiar.n2000.ratio_5.q_50
  value: 0.7560957450358902
  stderr: 0.0010647495046129472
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
  value: 0.776268217404557
  stderr: 0.0010120238126907189
- name: model2_event_average.n2000.ratio_5.q_100
  value: 0.7740232461909334
  stderr: 0.0010060212587678157
- name: model2_peculiar.n2000.ratio_5.q_100
  value: 0.7759720528011814
  stderr: 0.000991635553473582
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
  value: 0.7883279078140991
  stderr: 0.000811695740791397
- name: model2_event_average.n2000.ratio_5.q_200
  value: 0.7841836757905559
  stderr: 0.0008068758405897364
- name: model2_peculiar.n2000.ratio_5.q_200
  value: 0.7879229786571084
  stderr: 0.0007439247444058076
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
  value: 0.7920322735817223
  stderr: 0.0006959355475982683
- name: model2_event_average.n2000.ratio_5.q_300
  value: 0.7860766193584291
  stderr: 0.0006903994252027514
- name: model2_peculiar.n2000.ratio_5.q_300
  value: 0.7912320272735502
  stderr: 0.0006909255458353625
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
  value: -0.0002213933648976818
  stderr: 0.00026066144308698705
- name: deviation.phase.n200.ratio_5.q_1
  value: -0.0007244853586932942
  stderr: 1.0496812340396956e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_1
  value: -0.0032411327329785466
  stderr: 0.00001820071820258026
- name: deviation.left_over.n200.ratio_5.q_1
  value: 0.003744224726774159
  stderr: 0.0002591207889179385
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_1
  value: -0.0034490596465078793
  stderr: 1.5186000421229935e-6
- name: deviation.total.n200.ratio_5.q_2
  value: -0.0009908227434936023
  stderr: 0.0003462353945634089
- name: deviation.phase.n200.ratio_5.q_2
  value: -0.0013180440850263375
  stderr: 1.8959089340146204e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_2
  value: -0.0036170449423336692
  stderr: 0.000032798245419393805
- name: deviation.left_over.n200.ratio_5.q_2
  value: 0.003944266283866404
  stderr: 0.000362434861902276
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_2
  value: -0.003915447529091343
  stderr: 1.938856501517932e-6
- name: deviation.total.n200.ratio_5.q_3
  value: -0.0015203491483631315
  stderr: 0.00044706744339152726
- name: deviation.phase.n200.ratio_5.q_3
  value: -0.0018197335806376946
  stderr: 3.7146717203326007e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_3
  value: -0.003991578985947486
  stderr: 0.000033499363358416305
- name: deviation.left_over.n200.ratio_5.q_3
  value: 0.004290963418222049
  stderr: 0.00044437317780310625
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_3
  value: -0.004232738964664862
  stderr: 2.435548916714939e-6
- name: deviation.total.n200.ratio_5.q_5
  value: -0.0026426723611097103
  stderr: 0.0005607160680531674
- name: deviation.phase.n200.ratio_5.q_5
  value: -0.0026455503480474762
  stderr: 5.858253537485666e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_5
  value: -0.004712493954757924
  stderr: 0.00003879439483357172
- name: deviation.left_over.n200.ratio_5.q_5
  value: 0.00471537194169569
  stderr: 0.0005761745510412658
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_5
  value: -0.004634011700797025
  stderr: 2.9407724105852366e-6
- name: deviation.total.n200.ratio_5.q_10
  value: -0.0046123738631855815
  stderr: 0.0005946191955280267
- name: deviation.phase.n200.ratio_5.q_10
  value: -0.004201952638998807
  stderr: 0.000011618273151997426
- name: deviation.centre_of_mass.n200.ratio_5.q_10
  value: -0.005839062370013526
  stderr: 0.00007050997837485184
- name: deviation.left_over.n200.ratio_5.q_10
  value: 0.005428641145826751
  stderr: 0.0005927279276232179
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_10
  value: -0.0051040840394595
  stderr: 2.9719045316222134e-6
- name: deviation.total.n200.ratio_5.q_20
  value: -0.010403860543700127
  stderr: 0.0006759452604017441
- name: deviation.phase.n200.ratio_5.q_20
  value: -0.006577613812951966
  stderr: 0.0000270312623329336
- name: deviation.centre_of_mass.n200.ratio_5.q_20
  value: -0.007734756891988437
  stderr: 0.00013338350481103376
- name: deviation.left_over.n200.ratio_5.q_20
  value: 0.003908510161240275
  stderr: 0.000690136736001543
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_20
  value: -0.005420077434021731
  stderr: 3.2933248951190366e-6
- name: deviation.total.n200.ratio_5.q_30
  value: -0.012426597915497606
  stderr: 0.0008551683602816195
- name: deviation.phase.n200.ratio_5.q_30
  value: -0.008683520024681979
  stderr: 0.00003477023368225922
- name: deviation.centre_of_mass.n200.ratio_5.q_30
  value: -0.009198486653021698
  stderr: 0.00016977981429904226
- name: deviation.left_over.n200.ratio_5.q_30
  value: 0.005455408762206071
  stderr: 0.0008450253528725888
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_30
  value: -0.005552266221831137
  stderr: 3.927333181588365e-6
- name: deviation.total.n200.ratio_5.q_50
  value: -0.020325061324327653
  stderr: 0.0009446355464732048
- name: deviation.phase.n200.ratio_5.q_50
  value: -0.01271446869391124
  stderr: 0.00006478433385607581
- name: deviation.centre_of_mass.n200.ratio_5.q_50
  value: -0.012193708859208452
  stderr: 0.00027225179575159834
- name: deviation.left_over.n200.ratio_5.q_50
  value: 0.004583116228792039
  stderr: 0.0009079512026032042
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_50
  value: -0.0056490464896779
  stderr: 4.4492638287221e-6
- name: deviation.total.n200.ratio_5.q_100
  value: -0.03680380702768704
  stderr: 0.0006957966049841968
  headline: true
- name: deviation.phase.n200.ratio_5.q_100
  value: -0.02250547436206707
  stderr: 0.00009725112509241103
  headline: true
- name: deviation.centre_of_mass.n200.ratio_5.q_100
  value: -0.017821290311213045
  stderr: 0.0003698547830606866
  headline: true
- name: deviation.left_over.n200.ratio_5.q_100
  value: 0.0035229576455930722
  stderr: 0.0008083444322105434
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_100
  value: -0.005710629960022251
  stderr: 3.278227532556648e-6
  headline: true
- name: deviation.total.n200.ratio_5.q_200
  value: -0.0671981821715365
  stderr: 0.0008882308893749946
- name: deviation.phase.n200.ratio_5.q_200
  value: -0.04143431476697501
  stderr: 0.00019235597406258334
- name: deviation.centre_of_mass.n200.ratio_5.q_200
  value: -0.03230764740790448
  stderr: 0.0008355215061201977
- name: deviation.left_over.n200.ratio_5.q_200
  value: 0.006543780003342992
  stderr: 0.0005630446646703334
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_200
  value: -0.005706612873534356
  stderr: 4.699998056555053e-6
- name: deviation.total.n200.ratio_5.q_300
  value: -0.1002393207162866
  stderr: 0.0009966064995672692
- name: deviation.phase.n200.ratio_5.q_300
  value: -0.05882460473201334
  stderr: 0.00032949576785741455
- name: deviation.centre_of_mass.n200.ratio_5.q_300
  value: -0.045886316489970436
  stderr: 0.0013201464865168927
- name: deviation.left_over.n200.ratio_5.q_300
  value: 0.004471600505697171
  stderr: 0.0007170726224640285
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_300
  value: -0.005651232499812808
  stderr: 5.699594164190077e-6
- name: model2_before_heating.n200.ratio_25.q_1
  value: 0.17918277130041044
  stderr: 0.0001902247791385004
- name: model2_event_average.n200.ratio_25.q_1
  value: 0.17836860323386364
  stderr: 0.00018961000742049314
- name: model2_peculiar.n200.ratio_25.q_1
  value: 0.18063443818058106
  stderr: 0.0001892926176798794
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
  value: 0.27331436638235684
  stderr: 0.00026739521796289466
- name: model2_event_average.n200.ratio_25.q_2
  value: 0.27178698257141337
  stderr: 0.0002657455722664838
- name: model2_peculiar.n200.ratio_25.q_2
  value: 0.27455106190602907
  stderr: 0.0002686170176094319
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
  value: 0.3408396250237908
  stderr: 0.0002485857475771433
- name: model2_event_average.n200.ratio_25.q_3
  value: 0.3386923496318745
  stderr: 0.0002462628758894889
- name: model2_peculiar.n200.ratio_25.q_3
  value: 0.34183820475194016
  stderr: 0.00024659385159548334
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
  value: 0.4327714938151059
  stderr: 0.0003507523997687327
- name: model2_event_average.n200.ratio_25.q_5
  value: 0.42956185539278213
  stderr: 0.00034750939266324656
- name: model2_peculiar.n200.ratio_25.q_5
  value: 0.4333936370181727
  stderr: 0.0003600690402356365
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
  value: 0.5472992281124839
  stderr: 0.0006277125901177976
- name: model2_event_average.n200.ratio_25.q_10
  value: 0.5420600548637705
  stderr: 0.0006227298144864454
- name: model2_peculiar.n200.ratio_25.q_10
  value: 0.5471020654775735
  stderr: 0.0006367416746297667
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
  value: 0.6372407706915423
  stderr: 0.0007900858120266615
- name: model2_event_average.n200.ratio_25.q_20
  value: 0.62884847009376
  stderr: 0.0007726374545260647
- name: model2_peculiar.n200.ratio_25.q_20
  value: 0.6361026740016008
  stderr: 0.0007884000631946599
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
  value: 0.6745698483419105
  stderr: 0.0008347139776242547
- name: model2_event_average.n200.ratio_25.q_30
  value: 0.663426229082119
  stderr: 0.0008125734402051969
- name: model2_peculiar.n200.ratio_25.q_30
  value: 0.6720549530602646
  stderr: 0.0008017159868104216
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
  value: 0.7070045817818229
  stderr: 0.0011557885600511101
- name: model2_event_average.n200.ratio_25.q_50
  value: 0.6908866910654835
  stderr: 0.001131480154508934
- name: model2_peculiar.n200.ratio_25.q_50
  value: 0.7027733014733755
  stderr: 0.001103982130938108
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
  value: 0.7413993752804898
  stderr: 0.0007804844212854723
- name: model2_event_average.n200.ratio_25.q_100
  value: 0.7137486105406365
  stderr: 0.000741181600539917
- name: model2_peculiar.n200.ratio_25.q_100
  value: 0.7321235160092852
  stderr: 0.0008427879208715588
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
  value: 0.7607825349501945
  stderr: 0.0008089799792002936
- name: model2_event_average.n200.ratio_25.q_200
  value: 0.7137878639233929
  stderr: 0.0007455588799445494
- name: model2_peculiar.n200.ratio_25.q_200
  value: 0.7450890431923082
  stderr: 0.0005609512241314462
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
  value: 0.7646054526630162
  stderr: 0.001242763635973928
- name: model2_event_average.n200.ratio_25.q_300
  value: 0.7033361202580967
  stderr: 0.0009966895712848094
- name: model2_peculiar.n200.ratio_25.q_300
  value: 0.749331723245445
  stderr: 0.0006237821284266639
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
  value: 0.1781158413172354
  stderr: 0.00014388101083671014
- name: model2_event_average.n2000.ratio_25.q_1
  value: 0.17803497835225843
  stderr: 0.0001438165057037418
- name: model2_peculiar.n2000.ratio_25.q_1
  value: 0.17825954662092183
  stderr: 0.00014469470689769173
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
  value: 0.271277289504789
  stderr: 0.0002684561243830669
- name: model2_event_average.n2000.ratio_25.q_2
  value: 0.2711256024266453
  stderr: 0.0002682731095484427
- name: model2_peculiar.n2000.ratio_25.q_2
  value: 0.2713987138350624
  stderr: 0.0002686416694142649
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
  value: 0.33864260195069606
  stderr: 0.000377900451694958
- name: model2_event_average.n2000.ratio_25.q_3
  value: 0.3384288142166122
  stderr: 0.0003778034725275144
- name: model2_peculiar.n2000.ratio_25.q_3
  value: 0.3387543460096773
  stderr: 0.00038145746069144775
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
  value: 0.43029767760590615
  stderr: 0.0005615667961416767
- name: model2_event_average.n2000.ratio_25.q_5
  value: 0.4299767975079837
  stderr: 0.0005611709534629678
- name: model2_peculiar.n2000.ratio_25.q_5
  value: 0.43035252363054893
  stderr: 0.0005566245309215088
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
  value: 0.5452631387130663
  stderr: 0.00043815666237470043
- name: model2_event_average.n2000.ratio_25.q_10
  value: 0.5447379521933398
  stderr: 0.0004377391838319435
- name: model2_peculiar.n2000.ratio_25.q_10
  value: 0.5452163159631278
  stderr: 0.0004506110868977884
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
  value: 0.6320726118748499
  stderr: 0.0007941874502765628
- name: model2_event_average.n2000.ratio_25.q_20
  value: 0.6312229072665339
  stderr: 0.000792667094381778
- name: model2_peculiar.n2000.ratio_25.q_20
  value: 0.6318984534182898
  stderr: 0.0007963336682885991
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
  value: 0.6678796116509965
  stderr: 0.001011180750240391
- name: model2_event_average.n2000.ratio_25.q_30
  value: 0.6667468294459488
  stderr: 0.001009291081312444
- name: model2_peculiar.n2000.ratio_25.q_30
  value: 0.6676086116445976
  stderr: 0.0009972035931325007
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
  value: 0.69939891076698
  stderr: 0.0008777710194873991
- name: model2_event_average.n2000.ratio_25.q_50
  value: 0.6977214320723121
  stderr: 0.000876093518591737
- name: model2_peculiar.n2000.ratio_25.q_50
  value: 0.6988220858571754
  stderr: 0.0008937765352372374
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
  value: 0.7272114621783949
  stderr: 0.0009283235650474114
- name: model2_event_average.n2000.ratio_25.q_100
  value: 0.7242518629270174
  stderr: 0.0009241191967421514
- name: model2_peculiar.n2000.ratio_25.q_100
  value: 0.7261164253028316
  stderr: 0.0009494444180510437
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
  value: 0.7430025250171278
  stderr: 0.0006639719892717857
- name: model2_event_average.n2000.ratio_25.q_200
  value: 0.7374915850312901
  stderr: 0.0006617161660521455
- name: model2_peculiar.n2000.ratio_25.q_200
  value: 0.7409790568205225
  stderr: 0.0006355140826916899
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
  value: 0.7474304558625963
  stderr: 0.0006370399067833073
- name: model2_event_average.n2000.ratio_25.q_300
  value: 0.7394591227670843
  stderr: 0.0006266789551862502
- name: model2_peculiar.n2000.ratio_25.q_300
  value: 0.74410896133575
  stderr: 0.0007099087162643177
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
  value: -0.00039199859760688516
  stderr: 0.00018914238051545131
- name: deviation.phase.n200.ratio_25.q_1
  value: -0.0008120446392760883
  stderr: 6.324588137605626e-7
- name: deviation.centre_of_mass.n200.ratio_25.q_1
  value: -0.002265834946717421
  stderr: 0.000010388032070926101
- name: deviation.left_over.n200.ratio_25.q_1
  value: 0.002685880988386624
  stderr: 0.0001892926176798794
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_1
  value: -0.0025580612329507146
  stderr: 1.1806331968438391e-6
- name: deviation.total.n200.ratio_25.q_2
  value: -0.0009692842044482508
  stderr: 0.00026411648097656067
- name: deviation.phase.n200.ratio_25.q_2
  value: -0.001522514496083871
  stderr: 2.232549531621655e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_2
  value: -0.002764079334615699
  stderr: 0.000014992622360409723
- name: deviation.left_over.n200.ratio_25.q_2
  value: 0.003317309626251319
  stderr: 0.0002686170176094319
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_2
  value: -0.003127432478276293
  stderr: 1.5846628055940798e-6
- name: deviation.total.n200.ratio_25.q_3
  value: -0.0019718005393041804
  stderr: 0.0002439618785282906
- name: deviation.phase.n200.ratio_25.q_3
  value: -0.002139863735381331
  stderr: 2.932616116743708e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_3
  value: -0.003145855120065655
  stderr: 0.000024036995316481264
- name: deviation.left_over.n200.ratio_25.q_3
  value: 0.0033139183161428054
  stderr: 0.00024659385159548334
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_3
  value: -0.003520082111714562
  stderr: 1.4220176831562045e-6
- name: deviation.total.n200.ratio_25.q_5
  value: -0.0027500436576628484
  stderr: 0.00034548838702903206
- name: deviation.phase.n200.ratio_25.q_5
  value: -0.003200425859828493
  stderr: 4.555753185122769e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_5
  value: -0.0038317816253905512
  stderr: 0.00003871484172304949
- name: deviation.left_over.n200.ratio_25.q_5
  value: 0.004282163827556196
  stderr: 0.0003600690402356365
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_5
  value: -0.0040331571217679385
  stderr: 1.9176244425399462e-6
- name: deviation.total.n200.ratio_25.q_10
  value: -0.006951539710221999
  stderr: 0.0006128077261168552
- name: deviation.phase.n200.ratio_25.q_10
  value: -0.005250374874682828
  stderr: 0.000013168059949923925
- name: deviation.centre_of_mass.n200.ratio_25.q_10
  value: -0.005042010613802939
  stderr: 0.00005709056464347347
- name: deviation.left_over.n200.ratio_25.q_10
  value: 0.003340845778263768
  stderr: 0.0006367416746297667
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_10
  value: -0.0046361095518502315
  stderr: 3.2389150975962477e-6
- name: deviation.total.n200.ratio_25.q_20
  value: -0.010428242018577616
  stderr: 0.0007647086709413834
- name: deviation.phase.n200.ratio_25.q_20
  value: -0.008477474375937488
  stderr: 0.00001920112702110025
- name: deviation.centre_of_mass.n200.ratio_25.q_20
  value: -0.007254203907840817
  stderr: 0.00014955665101581015
- name: deviation.left_over.n200.ratio_25.q_20
  value: 0.0053034362652006894
  stderr: 0.0007884000631946599
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_20
  value: -0.005076899940183344
  stderr: 3.82971263298505e-6
- name: deviation.total.n200.ratio_25.q_30
  value: -0.014788072657461404
  stderr: 0.0007952664885634177
- name: deviation.phase.n200.ratio_25.q_30
  value: -0.01131034075326498
  stderr: 0.00003224805226142991
- name: deviation.centre_of_mass.n200.ratio_25.q_30
  value: -0.008628723978145625
  stderr: 0.00014038120421006772
- name: deviation.left_over.n200.ratio_25.q_30
  value: 0.005150992073949201
  stderr: 0.0008017159868104216
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_30
  value: -0.005246607014660509
  stderr: 3.948533845695589e-6
- name: deviation.total.n200.ratio_25.q_50
  value: -0.024897833524230473
  stderr: 0.0010703269579398352
- name: deviation.phase.n200.ratio_25.q_50
  value: -0.01665622288072799
  stderr: 0.00008206165535753868
- name: deviation.centre_of_mass.n200.ratio_25.q_50
  value: -0.011886610407891962
  stderr: 0.0002149284393895794
- name: deviation.left_over.n200.ratio_25.q_50
  value: 0.0036449997643894783
  stderr: 0.001103982130938108
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_50
  value: -0.0053789837712818755
  stderr: 5.410702925249928e-6
- name: deviation.total.n200.ratio_25.q_100
  value: -0.04157034832337092
  stderr: 0.000679198356517278
  headline: true
- name: deviation.phase.n200.ratio_25.q_100
  value: -0.02976119381515452
  stderr: 0.0000938616709485185
  headline: true
- name: deviation.centre_of_mass.n200.ratio_25.q_100
  value: -0.018374905468648617
  stderr: 0.0004532812691181621
  headline: true
- name: deviation.left_over.n200.ratio_25.q_100
  value: 0.006565750960432215
  stderr: 0.0008427879208715588
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_100
  value: -0.0054875729368693005
  stderr: 3.4965975144406416e-6
  headline: true
- name: deviation.total.n200.ratio_25.q_200
  value: -0.08051627202934553
  stderr: 0.0006092253924647614
- name: deviation.phase.n200.ratio_25.q_200
  value: -0.054720559511175715
  stderr: 0.0001821978234092792
- name: deviation.centre_of_mass.n200.ratio_25.q_200
  value: -0.03130117926891529
  stderr: 0.0006259770425060886
- name: deviation.left_over.n200.ratio_25.q_200
  value: 0.00550546675074548
  stderr: 0.0005609512241314462
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_200
  value: -0.005487758116415331
  stderr: 3.517165366464966e-6
- name: deviation.total.n200.ratio_25.q_300
  value: -0.11947602375230448
  stderr: 0.0008198996248479191
- name: deviation.phase.n200.ratio_25.q_300
  value: -0.07842488637830058
  stderr: 0.00024975069437404375
- name: deviation.centre_of_mass.n200.ratio_25.q_300
  value: -0.04599560298734828
  stderr: 0.0008884758787186121
- name: deviation.left_over.n200.ratio_25.q_300
  value: 0.004944465613344384
  stderr: 0.0006237821284266639
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_300
  value: -0.005438298355558424
  stderr: 4.7312012199916155e-6
- name: model2_heatings.h_1.ratio_1.q_100
  value: 0.9160051635823976
  stderr: 0.0008670588424916735
- name: model2_heatings.h_2.ratio_1.q_100
  value: 0.9166998673392629
  stderr: 0.001346865936003965
- name: model2_heatings.h_10.ratio_1.q_100
  value: 0.9272215492060734
  stderr: 0.001048198647396612
- name: model2_heatings_diff.h_1_minus_h_2.ratio_1
  value: -0.0006947037568653114
  stderr: 0.0016018236126087158
- name: model2_heatings_diff.h_1_minus_h_10.ratio_1
  value: -0.011216385623675773
  stderr: 0.0013603350472391306
- name: model2_heatings_diff.h_2_minus_h_10.ratio_1
  value: -0.010521681866810462
  stderr: 0.0017066834076570627
- name: model2_heatings.h_1.ratio_5.q_100
  value: 0.7510412347795566
  stderr: 0.0010085705014650375
- name: model2_heatings.h_2.ratio_5.q_100
  value: 0.7393482940915383
  stderr: 0.0006495487093783707
- name: model2_heatings.h_10.ratio_5.q_100
  value: 0.6396322098828177
  stderr: 0.000795750458263931
- name: model2_heatings_diff.h_1_minus_h_2.ratio_5
  value: 0.011692940688018294
  stderr: 0.0011996366042600335
- name: model2_heatings_diff.h_1_minus_h_10.ratio_5
  value: 0.11140902489673898
  stderr: 0.001284691888451349
- name: model2_heatings_diff.h_2_minus_h_10.ratio_5
  value: 0.09971608420872069
  stderr: 0.001027196338429204
- name: model2_heatings.h_1.ratio_25.q_100
  value: 0.6979174663737484
  stderr: 0.0006877958705251181
- name: model2_heatings.h_2.ratio_25.q_100
  value: 0.6848051318048166
  stderr: 0.0008188370829682328
- name: model2_heatings.h_10.ratio_25.q_100
  value: 0.5562202389266424
  stderr: 0.00048477624501968924
- name: model2_heatings_diff.h_1_minus_h_2.ratio_25
  value: 0.013112334568931794
  stderr: 0.0010693723990992704
- name: model2_heatings_diff.h_1_minus_h_10.ratio_25
  value: 0.141697227447106
  stderr: 0.0008414696472522314
- name: model2_heatings_diff.h_2_minus_h_10.ratio_25
  value: 0.1285848928781742
  stderr: 0.0009515787808580613
