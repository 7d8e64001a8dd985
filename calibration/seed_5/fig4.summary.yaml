target: fig4
quality: paper
seed: 16170936108369024240
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig4.yaml
overrides:
- seed=16170936108369024240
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
  value: 0.9781234957123154
  stderr: 0.0006719032384415123
- name: model2.n200.ratio_1.q_2
  value: 0.9660643568770735
  stderr: 0.0005966189796678286
- name: model2.n200.ratio_1.q_3
  value: 0.9588216450371496
  stderr: 0.0008911344880204526
- name: model2.n200.ratio_1.q_5
  value: 0.9494051538611141
  stderr: 0.0007682220235556166
- name: model2.n200.ratio_1.q_10
  value: 0.9389976131688846
  stderr: 0.0011636909558227358
  headline: true
- name: model2.n200.ratio_1.q_20
  value: 0.9316607589006508
  stderr: 0.0007495663315491663
- name: model2.n200.ratio_1.q_30
  value: 0.9297990638528576
  stderr: 0.0009778614800985102
- name: model2.n200.ratio_1.q_50
  value: 0.9231103617898926
  stderr: 0.001558862327005657
- name: model2.n200.ratio_1.q_100
  value: 0.919394307371509
  stderr: 0.001195083596307717
  headline: true
- name: model2.n200.ratio_1.q_200
  value: 0.9087696458802447
  stderr: 0.0014869607661473613
- name: model2.n200.ratio_1.q_300
  value: 0.8974602101822364
  stderr: 0.0015544268808699462
- name: model2.n2000.ratio_1.q_1
  value: 0.9793581454955247
  stderr: 0.0005201496363202374
- name: model2.n2000.ratio_1.q_2
  value: 0.9661684715309479
  stderr: 0.0006132869711332671
- name: model2.n2000.ratio_1.q_3
  value: 0.9584427936332055
  stderr: 0.0006615198502993951
- name: model2.n2000.ratio_1.q_5
  value: 0.9509498683500964
  stderr: 0.0008067773413874054
- name: model2.n2000.ratio_1.q_10
  value: 0.9404240960821029
  stderr: 0.000935622639496863
  headline: true
- name: model2.n2000.ratio_1.q_20
  value: 0.9337921443544487
  stderr: 0.000853861988415696
- name: model2.n2000.ratio_1.q_30
  value: 0.9324616102005225
  stderr: 0.0009365834306436743
- name: model2.n2000.ratio_1.q_50
  value: 0.9282596726797712
  stderr: 0.0013552308084057655
- name: model2.n2000.ratio_1.q_100
  value: 0.9256268376774917
  stderr: 0.001058960275880364
  headline: true
- name: model2.n2000.ratio_1.q_200
  value: 0.9240289443383384
  stderr: 0.0010055227058437324
- name: model2.n2000.ratio_1.q_300
  value: 0.9222902513750102
  stderr: 0.0007475160791591321
- name: model3.gamma.ratio_1.q_1
  value: 0.9718906410000178
  stderr: 0.0
- name: closure.gamma.ratio_1.q_1
  value: 0.9786309971805885
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_1
  value: 0.00623285471229762
  stderr: 0.0006719032384415123
- name: model3.gamma.ratio_1.q_2
  value: 0.959230213520063
  stderr: 0.0
- name: closure.gamma.ratio_1.q_2
  value: 0.966824169325249
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_2
  value: 0.0068341433570104915
  stderr: 0.0005966189796678286
- name: model3.gamma.ratio_1.q_3
  value: 0.9520280389188366
  stderr: 0.0
- name: closure.gamma.ratio_1.q_3
  value: 0.9593346861682246
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_3
  value: 0.006793606118313034
  stderr: 0.0008911344880204526
- name: model3.gamma.ratio_1.q_5
  value: 0.9441326555138971
  stderr: 0.0
- name: closure.gamma.ratio_1.q_5
  value: 0.9503717830586925
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_5
  value: 0.005272498347216992
  stderr: 0.0007682220235556166
- name: model3.gamma.ratio_1.q_10
  value: 0.9362654201652643
  stderr: 0.0
- name: closure.gamma.ratio_1.q_10
  value: 0.9405432960842635
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_10
  value: 0.0027321930036203756
  stderr: 0.0011636909558227358
- name: model3.gamma.ratio_1.q_20
  value: 0.9314379701613075
  stderr: 0.0
- name: closure.gamma.ratio_1.q_20
  value: 0.9340087678950133
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_20
  value: 0.0002227887393433381
  stderr: 0.0007495663315491663
- name: model3.gamma.ratio_1.q_30
  value: 0.9296621017173998
  stderr: 0.0
- name: closure.gamma.ratio_1.q_30
  value: 0.9314992669086363
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_30
  value: 0.00013696213545777436
  stderr: 0.0009778614800985102
- name: model3.gamma.ratio_1.q_50
  value: 0.9281737684417461
  stderr: 0.0
- name: closure.gamma.ratio_1.q_50
  value: 0.9293499339780102
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_50
  value: -0.005063406651853564
  stderr: 0.001558862327005657
- name: model3.gamma.ratio_1.q_100
  value: 0.927015517666031
  stderr: 0.0
- name: closure.gamma.ratio_1.q_100
  value: 0.9276472872195619
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_100
  value: -0.007621210294522007
  stderr: 0.001195083596307717
- name: model3.gamma.ratio_1.q_200
  value: 0.9264222701797659
  stderr: 0.0
- name: closure.gamma.ratio_1.q_200
  value: 0.9267648135014389
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_200
  value: -0.01765262429952119
  stderr: 0.0014869607661473613
- name: model3.gamma.ratio_1.q_300
  value: 0.9262223720144511
  stderr: 0.0
- name: closure.gamma.ratio_1.q_300
  value: 0.9264658523420527
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_300
  value: -0.028762161832214694
  stderr: 0.0015544268808699462
- name: model3_monte_carlo.gamma.ratio_1.q_1
  value: 0.9717897276792115
  stderr: 0.00005398778938710418
- name: model3_monte_carlo.gamma.ratio_1.q_10
  value: 0.9364799253315502
  stderr: 0.00030941904085766004
- name: model3_monte_carlo.gamma.ratio_1.q_100
  value: 0.9274611742317187
  stderr: 0.0013268633027961982
- name: model2.n200.ratio_5.q_1
  value: 0.325656055113913
  stderr: 0.00020753212916107527
- name: model2.n200.ratio_5.q_2
  value: 0.40718523116375466
  stderr: 0.0003190274670112241
- name: model2.n200.ratio_5.q_3
  value: 0.4652492572850309
  stderr: 0.00043819896475850116
- name: model2.n200.ratio_5.q_5
  value: 0.5394702888550971
  stderr: 0.00042563461978197497
- name: model2.n200.ratio_5.q_10
  value: 0.6296611826989017
  stderr: 0.00042543913510620764
  headline: true
- name: model2.n200.ratio_5.q_20
  value: 0.695299774839712
  stderr: 0.0008092457035531289
- name: model2.n200.ratio_5.q_30
  value: 0.7191209518027721
  stderr: 0.000574111952477476
- name: model2.n200.ratio_5.q_50
  value: 0.7378180167722608
  stderr: 0.001192375775989579
- name: model2.n200.ratio_5.q_100
  value: 0.7396858662532092
  stderr: 0.0008543637538570933
  headline: true
- name: model2.n200.ratio_5.q_200
  value: 0.7193823274883989
  stderr: 0.0006470371742488712
- name: model2.n200.ratio_5.q_300
  value: 0.6924336483626213
  stderr: 0.001060651528114787
- name: model2.n2000.ratio_5.q_1
  value: 0.3259803140869773
  stderr: 0.00019565770770721796
- name: model2.n2000.ratio_5.q_2
  value: 0.40768248205844376
  stderr: 0.00038234825773442003
- name: model2.n2000.ratio_5.q_3
  value: 0.46586017018496395
  stderr: 0.0003957471945836245
- name: model2.n2000.ratio_5.q_5
  value: 0.5417378110934786
  stderr: 0.0004405321031987003
- name: model2.n2000.ratio_5.q_10
  value: 0.6338946116522902
  stderr: 0.0007604516470534143
  headline: true
- name: model2.n2000.ratio_5.q_20
  value: 0.7023201783833224
  stderr: 0.0008062912678101905
- name: model2.n2000.ratio_5.q_30
  value: 0.7315526071672852
  stderr: 0.0006526085488692331
- name: model2.n2000.ratio_5.q_50
  value: 0.7532403555957063
  stderr: 0.0009226151774660372
- name: model2.n2000.ratio_5.q_100
  value: 0.7717191501478609
  stderr: 0.0011301833346181616
  headline: true
- name: model2.n2000.ratio_5.q_200
  value: 0.7800905888117785
  stderr: 0.000631615270650744
- name: model2.n2000.ratio_5.q_300
  value: 0.7789472340014892
  stderr: 0.000659989589005144
- name: model3.gamma.ratio_5.q_1
  value: 0.37153867836300714
  stderr: 0.0
- name: closure.gamma.ratio_5.q_1
  value: 0.3259264131335588
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_1
  value: -0.045882623249094145
  stderr: 0.00020753212916107527
- name: model3.gamma.ratio_5.q_2
  value: 0.46661103914749547
  stderr: 0.0
- name: closure.gamma.ratio_5.q_2
  value: 0.4080184271713859
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_2
  value: -0.05942580798374081
  stderr: 0.0003190274670112241
- name: model3.gamma.ratio_5.q_3
  value: 0.5270274926787654
  stderr: 0.0
- name: closure.gamma.ratio_5.q_3
  value: 0.46577084316610695
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_3
  value: -0.06177823539373445
  stderr: 0.00043819896475850116
- name: model3.gamma.ratio_5.q_5
  value: 0.5994410295804512
  stderr: 0.0
- name: closure.gamma.ratio_5.q_5
  value: 0.5416538777258291
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_5
  value: -0.05997074072535413
  stderr: 0.00042563461978197497
- name: model3.gamma.ratio_5.q_10
  value: 0.6789875054351935
  stderr: 0.0
- name: closure.gamma.ratio_5.q_10
  value: 0.6347518052590947
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_10
  value: -0.04932632273629178
  stderr: 0.00042543913510620764
- name: model3.gamma.ratio_5.q_20
  value: 0.731955506629717
  stderr: 0.0
- name: closure.gamma.ratio_5.q_20
  value: 0.7033282506966723
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_20
  value: -0.03665573179000503
  stderr: 0.0008092457035531289
- name: model3.gamma.ratio_5.q_30
  value: 0.7523144167286744
  stderr: 0.0
- name: closure.gamma.ratio_5.q_30
  value: 0.7312614462511796
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_30
  value: -0.03319346492590225
  stderr: 0.000574111952477476
- name: model3.gamma.ratio_5.q_50
  value: 0.7697589916132442
  stderr: 0.0
- name: closure.gamma.ratio_5.q_50
  value: 0.7559440153319013
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_50
  value: -0.03194097484098346
  stderr: 0.001192375775989579
- name: model3.gamma.ratio_5.q_100
  value: 0.7835831277368418
  stderr: 0.0
- name: closure.gamma.ratio_5.q_100
  value: 0.7760154040555995
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_100
  value: -0.0438972614836326
  stderr: 0.0008543637538570933
- name: model3.gamma.ratio_5.q_200
  value: 0.7907498477273898
  stderr: 0.0
- name: closure.gamma.ratio_5.q_200
  value: 0.7866045713585396
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_200
  value: -0.07136752023899084
  stderr: 0.0006470371742488712
- name: model3.gamma.ratio_5.q_300
  value: 0.7931780312786656
  stderr: 0.0
- name: closure.gamma.ratio_5.q_300
  value: 0.7902213453357181
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_300
  value: -0.10074438291604426
  stderr: 0.001060651528114787
- name: model3_monte_carlo.gamma.ratio_5.q_1
  value: 0.3716219019302946
  stderr: 0.0001903256137321079
- name: model3_monte_carlo.gamma.ratio_5.q_10
  value: 0.6795652409553071
  stderr: 0.00035025298624907764
- name: model3_monte_carlo.gamma.ratio_5.q_100
  value: 0.7829985190824249
  stderr: 0.0014003791056276089
- name: model2.n200.ratio_25.q_1
  value: 0.17742097366686785
  stderr: 0.00014509707340369234
- name: model2.n200.ratio_25.q_2
  value: 0.27016759081924024
  stderr: 0.00022980195675622518
- name: model2.n200.ratio_25.q_3
  value: 0.33669935961062997
  stderr: 0.0002613802901487568
- name: model2.n200.ratio_25.q_5
  value: 0.4262970721470518
  stderr: 0.00045295241901392985
- name: model2.n200.ratio_25.q_10
  value: 0.5379349603586911
  stderr: 0.000488768583896628
  headline: true
- name: model2.n200.ratio_25.q_20
  value: 0.620220235251262
  stderr: 0.0007335162717821165
- name: model2.n200.ratio_25.q_30
  value: 0.6516742503103502
  stderr: 0.0006853356746274622
- name: model2.n200.ratio_25.q_50
  value: 0.6753762957125364
  stderr: 0.0007810612729570178
- name: model2.n200.ratio_25.q_100
  value: 0.6832185839809437
  stderr: 0.0007131513446379693
  headline: true
- name: model2.n200.ratio_25.q_200
  value: 0.6606300184336558
  stderr: 0.0008292357360790036
- name: model2.n200.ratio_25.q_300
  value: 0.6260010443537256
  stderr: 0.0008096983966724146
- name: model2.n2000.ratio_25.q_1
  value: 0.17779710182367742
  stderr: 0.00012601575376468225
- name: model2.n2000.ratio_25.q_2
  value: 0.2707072392229267
  stderr: 0.00026552280271983924
- name: model2.n2000.ratio_25.q_3
  value: 0.33880694204967565
  stderr: 0.0003427501937945045
- name: model2.n2000.ratio_25.q_5
  value: 0.4283657593197373
  stderr: 0.0004367402414746715
- name: model2.n2000.ratio_25.q_10
  value: 0.5425602372412056
  stderr: 0.00046454552124909886
  headline: true
- name: model2.n2000.ratio_25.q_20
  value: 0.6293800744483155
  stderr: 0.0008276523633850098
- name: model2.n2000.ratio_25.q_30
  value: 0.6646822874296257
  stderr: 0.0008592873352312149
- name: model2.n2000.ratio_25.q_50
  value: 0.6967215738640233
  stderr: 0.000998461614683038
- name: model2.n2000.ratio_25.q_100
  value: 0.7213194949706696
  stderr: 0.0006871370398974225
  headline: true
- name: model2.n2000.ratio_25.q_200
  value: 0.7307928412606697
  stderr: 0.0005127220434235874
- name: model2.n2000.ratio_25.q_300
  value: 0.7326115359073255
  stderr: 0.0006009960565783646
- name: model3.gamma.ratio_25.q_1
  value: 0.22944302861224067
  stderr: 0.0
- name: closure.gamma.ratio_25.q_1
  value: 0.17794855719219443
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_1
  value: -0.05202205494537282
  stderr: 0.00014509707340369234
- name: model3.gamma.ratio_25.q_2
  value: 0.33951364446907545
  stderr: 0.0
- name: closure.gamma.ratio_25.q_2
  value: 0.27123375227977775
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_2
  value: -0.0693460536498352
  stderr: 0.00022980195675622518
- name: model3.gamma.ratio_25.q_3
  value: 0.41145481623985175
  stderr: 0.0
- name: closure.gamma.ratio_25.q_3
  value: 0.33852428643579735
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_3
  value: -0.07475545662922178
  stderr: 0.0002613802901487568
- name: model3.gamma.ratio_25.q_5
  value: 0.49980931004417034
  stderr: 0.0
- name: closure.gamma.ratio_25.q_5
  value: 0.4291114731906165
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_5
  value: -0.07351223789711853
  stderr: 0.00045295241901392985
- name: model3.gamma.ratio_25.q_10
  value: 0.5996479986247183
  stderr: 0.0
- name: closure.gamma.ratio_25.q_10
  value: 0.5437612196993097
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_10
  value: -0.06171303826602714
  stderr: 0.000488768583896628
- name: model3.gamma.ratio_25.q_20
  value: 0.6678059518776752
  stderr: 0.0
- name: closure.gamma.ratio_25.q_20
  value: 0.6307992377364001
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_20
  value: -0.0475857166264132
  stderr: 0.0007335162717821165
- name: model3.gamma.ratio_25.q_30
  value: 0.6943706026679037
  stderr: 0.0
- name: closure.gamma.ratio_25.q_30
  value: 0.6669039609863154
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_30
  value: -0.042696352357553535
  stderr: 0.0006853356746274622
- name: model3.gamma.ratio_25.q_50
  value: 0.7172976560482027
  stderr: 0.0
- name: closure.gamma.ratio_25.q_50
  value: 0.699128301708986
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_50
  value: -0.04192136033566629
  stderr: 0.0007810612729570178
- name: model3.gamma.ratio_25.q_100
  value: 0.7355757176821446
  stderr: 0.0
- name: closure.gamma.ratio_25.q_100
  value: 0.7255577650488529
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_100
  value: -0.052357133701200875
  stderr: 0.0007131513446379693
- name: model3.gamma.ratio_25.q_200
  value: 0.7450897577309938
  stderr: 0.0
- name: closure.gamma.ratio_25.q_200
  value: 0.7395835764415627
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_200
  value: -0.08445973929733808
  stderr: 0.0008292357360790036
- name: model3.gamma.ratio_25.q_300
  value: 0.7483192059523197
  stderr: 0.0
- name: closure.gamma.ratio_25.q_300
  value: 0.7443872576321006
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_300
  value: -0.1223181615985941
  stderr: 0.0008096983966724146
- name: model3_monte_carlo.gamma.ratio_25.q_1
  value: 0.22951601203298683
  stderr: 0.00018099947155758792
- name: model3_monte_carlo.gamma.ratio_25.q_10
  value: 0.5993819391719142
  stderr: 0.0006251245026240268
- name: model3_monte_carlo.gamma.ratio_25.q_100
  value: 0.7349052039924778
  stderr: 0.0013026058977911033
- name: model2_before_heating.n200.ratio_1.q_1
  value: 0.9778994804177549
  stderr: 0.0006723528536448037
- name: model2_event_average.n200.ratio_1.q_1
  value: 0.9780104878851269
  stderr: 0.0006718400786164473
- name: model2_peculiar.n200.ratio_1.q_1
  value: 0.9845990342554034
  stderr: 0.0006565909508093694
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
  value: 0.9657055862673338
  stderr: 0.0005963342067519034
- name: model2_event_average.n200.ratio_1.q_2
  value: 0.9658865231767093
  stderr: 0.0005960543902659038
- name: model2_peculiar.n200.ratio_1.q_2
  value: 0.972640770810155
  stderr: 0.0006147884895237012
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
  value: 0.958348521152539
  stderr: 0.000890623601866494
- name: model2_event_average.n200.ratio_1.q_3
  value: 0.9585877513126342
  stderr: 0.0008921090116959777
- name: model2_peculiar.n200.ratio_1.q_3
  value: 0.9654090808265652
  stderr: 0.0008924092656354957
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
  value: 0.948793546274763
  stderr: 0.0007681291739372416
- name: model2_event_average.n200.ratio_1.q_5
  value: 0.9491008646834863
  stderr: 0.0007669581982711796
- name: model2_peculiar.n200.ratio_1.q_5
  value: 0.9559738535429846
  stderr: 0.0007807235484211054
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
  value: 0.938139748747596
  stderr: 0.0011633024930061313
- name: model2_event_average.n200.ratio_1.q_10
  value: 0.9385594920530974
  stderr: 0.001167657523849505
- name: model2_peculiar.n200.ratio_1.q_10
  value: 0.9460879590235727
  stderr: 0.0011727259228471736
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
  value: 0.9303733584558372
  stderr: 0.0007535774175344431
- name: model2_event_average.n200.ratio_1.q_20
  value: 0.9309977446315955
  stderr: 0.0007437346373533325
- name: model2_peculiar.n200.ratio_1.q_20
  value: 0.9399173609583987
  stderr: 0.0007500555657091077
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
  value: 0.9281554188596961
  stderr: 0.0009787898929967663
- name: model2_event_average.n200.ratio_1.q_30
  value: 0.9289787905286424
  stderr: 0.0009810185673367249
- name: model2_peculiar.n200.ratio_1.q_30
  value: 0.9388797004925654
  stderr: 0.0009810102014062086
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
  value: 0.9207824548620904
  stderr: 0.001553665670991067
- name: model2_event_average.n200.ratio_1.q_50
  value: 0.9220163736687661
  stderr: 0.001562435861746971
- name: model2_peculiar.n200.ratio_1.q_50
  value: 0.9339859306786887
  stderr: 0.001551147293579326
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
  value: 0.9149006291143249
  stderr: 0.001088196870540824
- name: model2_event_average.n200.ratio_1.q_100
  value: 0.9172148107731075
  stderr: 0.0011508339830431146
- name: model2_peculiar.n200.ratio_1.q_100
  value: 0.9348578839635162
  stderr: 0.0010738822702011104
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
  value: 0.8994411785279561
  stderr: 0.0013622142230512134
- name: model2_event_average.n200.ratio_1.q_200
  value: 0.9037077066625151
  stderr: 0.001406115142917778
- name: model2_peculiar.n200.ratio_1.q_200
  value: 0.9341121242532232
  stderr: 0.000927171931325159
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
  value: 0.8825327002422704
  stderr: 0.0014259869354007475
- name: model2_event_average.n200.ratio_1.q_300
  value: 0.8893661296522927
  stderr: 0.0014567820392085236
- name: model2_peculiar.n200.ratio_1.q_300
  value: 0.9323781927168346
  stderr: 0.001038604393216893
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
  value: 0.9793359864855619
  stderr: 0.0005200043336169646
- name: model2_event_average.n2000.ratio_1.q_1
  value: 0.9793469332387229
  stderr: 0.0005200522814478377
- name: model2_peculiar.n2000.ratio_1.q_1
  value: 0.9800113990576496
  stderr: 0.0005171687330000965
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
  value: 0.9661330824099016
  stderr: 0.0006130231686192164
- name: model2_event_average.n2000.ratio_1.q_2
  value: 0.9661507200944265
  stderr: 0.0006130670261598701
- name: model2_peculiar.n2000.ratio_1.q_2
  value: 0.9668092700066457
  stderr: 0.0006122336011316454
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
  value: 0.958398105119015
  stderr: 0.0006616446244837924
- name: model2_event_average.n2000.ratio_1.q_3
  value: 0.9584204074951992
  stderr: 0.0006616294331346143
- name: model2_peculiar.n2000.ratio_1.q_3
  value: 0.9590833010015031
  stderr: 0.0006641535176912642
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
  value: 0.9508897625143307
  stderr: 0.0008065499981751077
- name: model2_event_average.n2000.ratio_1.q_5
  value: 0.950919571937126
  stderr: 0.0008066721714705708
- name: model2_peculiar.n2000.ratio_1.q_5
  value: 0.9516148673506887
  stderr: 0.000806675438381631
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
  value: 0.9403450664526718
  stderr: 0.0009353350410818408
- name: model2_event_average.n2000.ratio_1.q_10
  value: 0.9403842249438681
  stderr: 0.0009357054659672026
- name: model2_peculiar.n2000.ratio_1.q_10
  value: 0.9411530837704082
  stderr: 0.00093069802088746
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
  value: 0.9336776124761567
  stderr: 0.0008533380926631187
- name: model2_event_average.n2000.ratio_1.q_20
  value: 0.9337333506794507
  stderr: 0.0008538440782163987
- name: model2_peculiar.n2000.ratio_1.q_20
  value: 0.9346102784429076
  stderr: 0.0008484150421617807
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
  value: 0.9323057065858784
  stderr: 0.0009341245139027019
- name: model2_event_average.n2000.ratio_1.q_30
  value: 0.9323899734101523
  stderr: 0.0009359431493092775
- name: model2_peculiar.n2000.ratio_1.q_30
  value: 0.933381072889481
  stderr: 0.0009457686722761846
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
  value: 0.928043317314249
  stderr: 0.0013532488461264558
- name: model2_event_average.n2000.ratio_1.q_50
  value: 0.9281545824808749
  stderr: 0.0013549047786158223
- name: model2_peculiar.n2000.ratio_1.q_50
  value: 0.9294520202196034
  stderr: 0.0013359498283559373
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
  value: 0.9252368483311432
  stderr: 0.0010476728698618758
- name: model2_event_average.n2000.ratio_1.q_100
  value: 0.9254569287701883
  stderr: 0.0010558328379459882
- name: model2_peculiar.n2000.ratio_1.q_100
  value: 0.9273018774653823
  stderr: 0.0011281994187402802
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
  value: 0.9233072791303644
  stderr: 0.0009957587976056656
- name: model2_event_average.n2000.ratio_1.q_200
  value: 0.9236601154253457
  stderr: 0.0010029798317190103
- name: model2_peculiar.n2000.ratio_1.q_200
  value: 0.9265487852772325
  stderr: 0.0009297172114155794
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
  value: 0.9212537171747269
  stderr: 0.000734278998695692
- name: model2_event_average.n2000.ratio_1.q_300
  value: 0.921757584873754
  stderr: 0.0007414359912953179
- name: model2_peculiar.n2000.ratio_1.q_300
  value: 0.9266109397296052
  stderr: 0.0006733011885843656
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
  value: -0.0005075014682731638
  stderr: 0.0006719032384415123
- name: deviation.phase.n200.ratio_1.q_1
  value: 0.00011300782718848268
  stderr: 1.3845199792579232e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_1
  value: -0.006588546370276505
  stderr: 0.000039913961882581386
- name: deviation.left_over.n200.ratio_1.q_1
  value: 0.005968037074814858
  stderr: 0.0006565909508093694
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_1
  value: -0.006635982842381205
  stderr: 2.669887228995564e-6
- name: deviation.total.n200.ratio_1.q_2
  value: -0.0007598124481754676
  stderr: 0.0005966189796678286
- name: deviation.phase.n200.ratio_1.q_2
  value: 0.00017783370036417168
  stderr: 3.400349644079129e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_2
  value: -0.006754247633445676
  stderr: 0.00005927508364282788
- name: deviation.left_over.n200.ratio_1.q_2
  value: 0.005816601484906037
  stderr: 0.0006147884895237012
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_2
  value: -0.006587595604178875
  stderr: 2.389039497420109e-6
- name: deviation.total.n200.ratio_1.q_3
  value: -0.0005130411310749761
  stderr: 0.0008911344880204526
- name: deviation.phase.n200.ratio_1.q_3
  value: 0.00023389372451543267
  stderr: 5.6813734436577014e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_3
  value: -0.006821329513930996
  stderr: 0.00006181375428666275
- name: deviation.left_over.n200.ratio_1.q_3
  value: 0.006074394658340587
  stderr: 0.0008924092656354957
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_3
  value: -0.006558266557282533
  stderr: 3.5939661887530843e-6
- name: deviation.total.n200.ratio_1.q_5
  value: -0.0009666291975783947
  stderr: 0.0007682220235556166
- name: deviation.phase.n200.ratio_1.q_5
  value: 0.0003042891776278145
  stderr: 8.730714941231923e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_5
  value: -0.006872988859498275
  stderr: 0.00009255199390040207
- name: deviation.left_over.n200.ratio_1.q_5
  value: 0.0056020704842920654
  stderr: 0.0007807235484211054
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_5
  value: -0.006519920948846791
  stderr: 3.110246184051368e-6
- name: deviation.total.n200.ratio_1.q_10
  value: -0.001545682915378821
  stderr: 0.0011636909558227358
- name: deviation.phase.n200.ratio_1.q_10
  value: 0.0004381211157872267
  stderr: 0.000021539692724105913
- name: deviation.centre_of_mass.n200.ratio_1.q_10
  value: -0.007528466970475267
  stderr: 0.00014415951995073675
- name: deviation.left_over.n200.ratio_1.q_10
  value: 0.0055446629393092195
  stderr: 0.0011727259228471736
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_10
  value: -0.006477016236553945
  stderr: 4.769823715922639e-6
- name: deviation.total.n200.ratio_1.q_20
  value: -0.0023480089943624938
  stderr: 0.0007495663315491663
- name: deviation.phase.n200.ratio_1.q_20
  value: 0.0006630142690553509
  stderr: 0.000026450857021532015
- name: deviation.centre_of_mass.n200.ratio_1.q_20
  value: -0.00891961632680327
  stderr: 0.00016625006715174781
- name: deviation.left_over.n200.ratio_1.q_20
  value: 0.0059085930633854256
  stderr: 0.0007500555657091077
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_20
  value: -0.006446046450232834
  stderr: 3.05393879549062e-6
- name: deviation.total.n200.ratio_1.q_30
  value: -0.0017002030557786707
  stderr: 0.0009778614800985102
- name: deviation.phase.n200.ratio_1.q_30
  value: 0.0008202733242151927
  stderr: 0.00004415589179416269
- name: deviation.centre_of_mass.n200.ratio_1.q_30
  value: -0.00990090996392301
  stderr: 0.00019807647445860253
- name: deviation.left_over.n200.ratio_1.q_30
  value: 0.007380433583929147
  stderr: 0.0009810102014062086
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_30
  value: -0.006437750445529966
  stderr: 4.03385038527403e-6
- name: deviation.total.n200.ratio_1.q_50
  value: -0.006239572188117659
  stderr: 0.001558862327005657
- name: deviation.phase.n200.ratio_1.q_50
  value: 0.001093988121126488
  stderr: 0.00005638788046571662
- name: deviation.centre_of_mass.n200.ratio_1.q_50
  value: -0.011969557009922638
  stderr: 0.00032157135488886806
- name: deviation.left_over.n200.ratio_1.q_50
  value: 0.004635996700678491
  stderr: 0.001551147293579326
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_50
  value: -0.00640905350354426
  stderr: 6.455180539300226e-6
- name: deviation.total.n200.ratio_1.q_100
  value: -0.008252979848052955
  stderr: 0.001195083596307717
  headline: true
- name: deviation.phase.n200.ratio_1.q_100
  value: 0.0021794965984014425
  stderr: 0.00009853142125862834
  headline: true
- name: deviation.centre_of_mass.n200.ratio_1.q_100
  value: -0.017643073190408698
  stderr: 0.00040602748342394323
  headline: true
- name: deviation.left_over.n200.ratio_1.q_100
  value: 0.007210596743954301
  stderr: 0.0010738822702011104
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_100
  value: -0.0063891834907193745
  stderr: 4.770197735103081e-6
  headline: true
- name: deviation.total.n200.ratio_1.q_200
  value: -0.01799516762119424
  stderr: 0.0014869607661473613
- name: deviation.phase.n200.ratio_1.q_200
  value: 0.005061939217729572
  stderr: 0.0003411779669126505
- name: deviation.centre_of_mass.n200.ratio_1.q_200
  value: -0.03040441759070811
  stderr: 0.0008130964384401591
- name: deviation.left_over.n200.ratio_1.q_200
  value: 0.007347310751784297
  stderr: 0.000927171931325159
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_200
  value: -0.006332940036720913
  stderr: 5.881764747225369e-6
- name: deviation.total.n200.ratio_1.q_300
  value: -0.02900564215981627
  stderr: 0.0015544268808699462
- name: deviation.phase.n200.ratio_1.q_300
  value: 0.008094080529943759
  stderr: 0.00023333780147487805
- name: deviation.centre_of_mass.n200.ratio_1.q_300
  value: -0.04301206306454197
  stderr: 0.00109078282250404
- name: deviation.left_over.n200.ratio_1.q_300
  value: 0.005912340374781944
  stderr: 0.001038604393216893
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_300
  value: -0.006272660053806223
  stderr: 6.152480888735364e-6
- name: model2_before_heating.n200.ratio_5.q_1
  value: 0.32710666350218676
  stderr: 0.0002083838023154618
- name: model2_event_average.n200.ratio_5.q_1
  value: 0.32638007143157877
  stderr: 0.00020798459649641008
- name: model2_peculiar.n200.ratio_5.q_1
  value: 0.3296306173530578
  stderr: 0.00020847844542583975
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
  value: 0.409830768817439
  stderr: 0.00032243305794031304
- name: model2_event_average.n200.ratio_5.q_2
  value: 0.40850695549373633
  stderr: 0.000320695012616899
- name: model2_peculiar.n200.ratio_5.q_2
  value: 0.4121892126091185
  stderr: 0.0003288777879184173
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
  value: 0.46889845242857153
  stderr: 0.0004437989199674694
- name: model2_event_average.n200.ratio_5.q_3
  value: 0.46707063556273726
  stderr: 0.0004404078883398362
- name: model2_peculiar.n200.ratio_5.q_3
  value: 0.4710706483276325
  stderr: 0.00042802317271881216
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
  value: 0.5447618988323951
  stderr: 0.00043060168231156
- name: model2_event_average.n200.ratio_5.q_5
  value: 0.542116559544589
  stderr: 0.0004278063365014939
- name: model2_peculiar.n200.ratio_5.q_5
  value: 0.546725199994043
  stderr: 0.00043487595620595045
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
  value: 0.6380227206976609
  stderr: 0.0004303911339543742
- name: model2_event_average.n200.ratio_5.q_10
  value: 0.6338486692912068
  stderr: 0.00042844337082460044
- name: model2_peculiar.n200.ratio_5.q_10
  value: 0.6395927883146152
  stderr: 0.0004217740276086663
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
  value: 0.7084342444441163
  stderr: 0.000832685103116516
- name: model2_event_average.n200.ratio_5.q_20
  value: 0.701915112507936
  stderr: 0.0008295997760885613
- name: model2_peculiar.n200.ratio_5.q_20
  value: 0.7094944689780386
  stderr: 0.0008290003609715248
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
  value: 0.7364608406159688
  stderr: 0.0005874807261303479
- name: model2_event_average.n200.ratio_5.q_30
  value: 0.7278502978487542
  stderr: 0.0005913755635640562
- name: model2_peculiar.n200.ratio_5.q_30
  value: 0.7368118311874956
  stderr: 0.0006247926011577981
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
  value: 0.7629433541314897
  stderr: 0.001253480829090963
- name: model2_event_average.n200.ratio_5.q_50
  value: 0.7506293287255554
  stderr: 0.0012077013400757217
- name: model2_peculiar.n200.ratio_5.q_50
  value: 0.7626052322795103
  stderr: 0.0012110952345982908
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
  value: 0.7829737449899539
  stderr: 0.0009361406587431432
- name: model2_event_average.n200.ratio_5.q_100
  value: 0.7620944997625487
  stderr: 0.0008905860604665213
- name: model2_peculiar.n200.ratio_5.q_100
  value: 0.7816975152770307
  stderr: 0.0007711984413666891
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
  value: 0.7959121883903494
  stderr: 0.0008412185809977505
- name: model2_event_average.n200.ratio_5.q_200
  value: 0.7610896480004704
  stderr: 0.0007103468257070725
- name: model2_peculiar.n200.ratio_5.q_200
  value: 0.7925910599637669
  stderr: 0.0004530505933624793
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
  value: 0.7980340300789924
  stderr: 0.0013733054203984164
- name: model2_event_average.n200.ratio_5.q_300
  value: 0.7522986325304775
  stderr: 0.001177336914435111
- name: model2_peculiar.n200.ratio_5.q_300
  value: 0.7961016306239665
  stderr: 0.00047319166716796484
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
  value: 0.3261247854535318
  stderr: 0.00019568824440908505
- name: model2_event_average.n2000.ratio_5.q_1
  value: 0.32605256030495
  stderr: 0.0001956784221722626
- name: model2_peculiar.n2000.ratio_5.q_1
  value: 0.3263771326479419
  stderr: 0.00019757037697565137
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
  value: 0.40794539604812036
  stderr: 0.0003827468922524773
- name: model2_event_average.n2000.ratio_5.q_2
  value: 0.407814003592253
  stderr: 0.0003825160554549223
- name: model2_peculiar.n2000.ratio_5.q_2
  value: 0.4081786630952791
  stderr: 0.00037922529784815723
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
  value: 0.4662230667054313
  stderr: 0.00039612930015741303
- name: model2_event_average.n2000.ratio_5.q_3
  value: 0.46604163183455294
  stderr: 0.00039597020367847176
- name: model2_peculiar.n2000.ratio_5.q_3
  value: 0.4664410656130908
  stderr: 0.00039791191221687466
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
  value: 0.5422661388848814
  stderr: 0.00044106381891783345
- name: model2_event_average.n2000.ratio_5.q_5
  value: 0.5420018366550948
  stderr: 0.00044074533033554926
- name: model2_peculiar.n2000.ratio_5.q_5
  value: 0.5424544650524776
  stderr: 0.00043752366951824466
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
  value: 0.6347317488289779
  stderr: 0.0007617456424285226
- name: model2_event_average.n2000.ratio_5.q_10
  value: 0.6343131762827414
  stderr: 0.0007610995602639905
- name: model2_peculiar.n2000.ratio_5.q_10
  value: 0.634852140202832
  stderr: 0.0007550545768930749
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
  value: 0.7036386129424912
  stderr: 0.000809150348095081
- name: model2_event_average.n2000.ratio_5.q_20
  value: 0.7029807619818134
  stderr: 0.0008085611481340965
- name: model2_peculiar.n2000.ratio_5.q_20
  value: 0.7037270020357453
  stderr: 0.0008264431508812286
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
  value: 0.7333089666372524
  stderr: 0.0006533978693483172
- name: model2_event_average.n2000.ratio_5.q_30
  value: 0.7324291196723286
  stderr: 0.0006523227886483993
- name: model2_peculiar.n2000.ratio_5.q_30
  value: 0.7333204275215176
  stderr: 0.0006478594040289492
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
  value: 0.7557987086075624
  stderr: 0.0009230708644730836
- name: model2_event_average.n2000.ratio_5.q_50
  value: 0.7545282287699242
  stderr: 0.0009224671897868358
- name: model2_peculiar.n2000.ratio_5.q_50
  value: 0.7558943842433972
  stderr: 0.0009390253819928358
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
  value: 0.7762225818653647
  stderr: 0.0011370532596225078
- name: model2_event_average.n2000.ratio_5.q_100
  value: 0.7739896590514705
  stderr: 0.0011351174750534663
- name: model2_peculiar.n2000.ratio_5.q_100
  value: 0.7758192001202807
  stderr: 0.0011038140861145288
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
  value: 0.7884652951889063
  stderr: 0.000636309930942222
- name: model2_event_average.n2000.ratio_5.q_200
  value: 0.7843086108381496
  stderr: 0.0006381900810858766
- name: model2_peculiar.n2000.ratio_5.q_200
  value: 0.7872663661826363
  stderr: 0.0006307261584713776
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
  value: 0.7910464620543789
  stderr: 0.0006703893373118006
- name: model2_event_average.n2000.ratio_5.q_300
  value: 0.785052880365781
  stderr: 0.0006568391022033536
- name: model2_peculiar.n2000.ratio_5.q_300
  value: 0.7896569952419719
  stderr: 0.0006018170948288047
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
  value: -0.0002703580196458111
  stderr: 0.00020753212916107527
- name: deviation.phase.n200.ratio_5.q_1
  value: -0.0007240163176657766
  stderr: 8.841924875593391e-7
- name: deviation.centre_of_mass.n200.ratio_5.q_1
  value: -0.0032505459214790533
  stderr: 0.000015389233319813063
- name: deviation.left_over.n200.ratio_5.q_1
  value: 0.003704204219499019
  stderr: 0.00020847844542583975
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_1
  value: -0.0034487724841993916
  stderr: 1.2082053051500712e-6
- name: deviation.total.n200.ratio_5.q_2
  value: -0.000833196007631265
  stderr: 0.0003190274670112241
- name: deviation.phase.n200.ratio_5.q_2
  value: -0.0013217243299816772
  stderr: 2.19572639950458e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_2
  value: -0.0036822571153821704
  stderr: 0.000026331841930605632
- name: deviation.left_over.n200.ratio_5.q_2
  value: 0.004170785437732583
  stderr: 0.0003288777879184173
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_2
  value: -0.003916347263093922
  stderr: 1.788691624214199e-6
- name: deviation.total.n200.ratio_5.q_3
  value: -0.0005215858810760365
  stderr: 0.00043819896475850116
- name: deviation.phase.n200.ratio_5.q_3
  value: -0.0018213782777063425
  stderr: 3.8046894848403072e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_3
  value: -0.0040000127648952555
  stderr: 0.00003345556370855417
- name: deviation.left_over.n200.ratio_5.q_3
  value: 0.0052998051615255615
  stderr: 0.00042802317271881216
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_3
  value: -0.004238155055148685
  stderr: 2.3836953834076846e-6
- name: deviation.total.n200.ratio_5.q_5
  value: -0.0021835888707320006
  stderr: 0.00042563461978197497
- name: deviation.phase.n200.ratio_5.q_5
  value: -0.0026462706894919696
  stderr: 4.162099559423199e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_5
  value: -0.004608640449453971
  stderr: 0.0000550213832912235
- name: deviation.left_over.n200.ratio_5.q_5
  value: 0.00507132226821394
  stderr: 0.00043487595620595045
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_5
  value: -0.004636403437029091
  stderr: 2.2250195146244506e-6
- name: deviation.total.n200.ratio_5.q_10
  value: -0.005090622560192992
  stderr: 0.00042543913510620764
- name: deviation.phase.n200.ratio_5.q_10
  value: -0.004187486592305056
  stderr: 7.990898783167986e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_10
  value: -0.005744119023408434
  stderr: 0.00009311616851179753
- name: deviation.left_over.n200.ratio_5.q_10
  value: 0.004840983055520498
  stderr: 0.0004217740276086663
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_10
  value: -0.005101649093333549
  stderr: 2.1176208136911262e-6
- name: deviation.total.n200.ratio_5.q_20
  value: -0.008028475856960315
  stderr: 0.0008092457035531289
- name: deviation.phase.n200.ratio_5.q_20
  value: -0.006615337668224086
  stderr: 0.00003071025411768992
- name: deviation.centre_of_mass.n200.ratio_5.q_20
  value: -0.0075793564701025495
  stderr: 0.00011242052782093625
- name: deviation.left_over.n200.ratio_5.q_20
  value: 0.00616621828136632
  stderr: 0.0008290003609715248
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_20
  value: -0.0054315501090675955
  stderr: 3.94135928819481e-6
- name: deviation.total.n200.ratio_5.q_30
  value: -0.01214049444840748
  stderr: 0.000574111952477476
- name: deviation.phase.n200.ratio_5.q_30
  value: -0.008729346045982078
  stderr: 0.000036509245891569915
- name: deviation.centre_of_mass.n200.ratio_5.q_30
  value: -0.00896153333874139
  stderr: 0.0001263294650517821
- name: deviation.left_over.n200.ratio_5.q_30
  value: 0.0055503849363159885
  stderr: 0.0006247926011577981
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_30
  value: -0.005553819108980118
  stderr: 2.7663941531953997e-6
- name: deviation.total.n200.ratio_5.q_50
  value: -0.018125998559640477
  stderr: 0.001192375775989579
- name: deviation.phase.n200.ratio_5.q_50
  value: -0.012811311953294657
  stderr: 0.00005612007665205174
- name: deviation.centre_of_mass.n200.ratio_5.q_50
  value: -0.011975903553954836
  stderr: 0.0002775196385912594
- name: deviation.left_over.n200.ratio_5.q_50
  value: 0.006661216947609017
  stderr: 0.0012110952345982908
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_50
  value: -0.005659646692765752
  stderr: 5.57205698130933e-6
- name: deviation.total.n200.ratio_5.q_100
  value: -0.036329537802390344
  stderr: 0.0008543637538570933
  headline: true
- name: deviation.phase.n200.ratio_5.q_100
  value: -0.022408633509339526
  stderr: 0.00009399020530348157
  headline: true
- name: deviation.centre_of_mass.n200.ratio_5.q_100
  value: -0.01960301551448196
  stderr: 0.0003876859399488607
  headline: true
- name: deviation.left_over.n200.ratio_5.q_100
  value: 0.005682111221431141
  stderr: 0.0007711984413666891
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_100
  value: -0.005712359347338936
  stderr: 4.0802170479280805e-6
  headline: true
- name: deviation.total.n200.ratio_5.q_200
  value: -0.06722224387014064
  stderr: 0.0006470371742488712
- name: deviation.phase.n200.ratio_5.q_200
  value: -0.04170732051207149
  stderr: 0.00014839675153843537
- name: deviation.centre_of_mass.n200.ratio_5.q_200
  value: -0.03150141196329648
  stderr: 0.0006409153259277501
- name: deviation.left_over.n200.ratio_5.q_200
  value: 0.005986488605227325
  stderr: 0.0004530505933624793
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_200
  value: -0.005707754201224602
  stderr: 3.256460853574362e-6
- name: deviation.total.n200.ratio_5.q_300
  value: -0.09778769697309675
  stderr: 0.001060651528114787
- name: deviation.phase.n200.ratio_5.q_300
  value: -0.05986498416785613
  stderr: 0.0003093642280130276
- name: deviation.centre_of_mass.n200.ratio_5.q_300
  value: -0.04380299809348909
  stderr: 0.0010028330464746096
- name: deviation.left_over.n200.ratio_5.q_300
  value: 0.005880285288248466
  stderr: 0.00047319166716796484
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_300
  value: -0.005667344555511766
  stderr: 5.426430039162836e-6
- name: model2_before_heating.n200.ratio_25.q_1
  value: 0.17904823008154327
  stderr: 0.00014623110977809504
- name: model2_event_average.n200.ratio_25.q_1
  value: 0.1782331980224336
  stderr: 0.00014569825605331547
- name: model2_peculiar.n200.ratio_25.q_1
  value: 0.18050133002226243
  stderr: 0.00014817563518458482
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
  value: 0.27321697229451114
  stderr: 0.0002321637498407136
- name: model2_event_average.n200.ratio_25.q_2
  value: 0.2716897244829811
  stderr: 0.00023075723507102515
- name: model2_peculiar.n200.ratio_25.q_2
  value: 0.2744342982031948
  stderr: 0.00022791944338527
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
  value: 0.34098331719805886
  stderr: 0.00026313235303290284
- name: model2_event_average.n200.ratio_25.q_3
  value: 0.3388371645942739
  stderr: 0.000261703461623435
- name: model2_peculiar.n200.ratio_25.q_3
  value: 0.3420358540565462
  stderr: 0.0002683062030766853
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
  value: 0.4326984500369235
  stderr: 0.0004602137566500726
- name: model2_event_average.n200.ratio_25.q_5
  value: 0.4294921881037839
  stderr: 0.000456677953223224
- name: model2_peculiar.n200.ratio_25.q_5
  value: 0.4333036112016555
  stderr: 0.0004478963318423073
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
  value: 0.5484320075836859
  stderr: 0.0005039688857677823
- name: model2_event_average.n200.ratio_25.q_10
  value: 0.5431889329541892
  stderr: 0.000494923200844898
- name: model2_peculiar.n200.ratio_25.q_10
  value: 0.5483817393714244
  stderr: 0.0005094364410972888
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
  value: 0.6370672331698491
  stderr: 0.0007498475620294003
- name: model2_event_average.n200.ratio_25.q_20
  value: 0.6286709543421807
  stderr: 0.0007439373881649558
- name: model2_peculiar.n200.ratio_25.q_20
  value: 0.6357080524313488
  stderr: 0.0007747980656857924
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
  value: 0.6741433940821963
  stderr: 0.0007138647763623446
- name: model2_event_average.n200.ratio_25.q_30
  value: 0.6630492703254848
  stderr: 0.0006883108045937488
- name: model2_peculiar.n200.ratio_25.q_30
  value: 0.671395518672736
  stderr: 0.0006928581065271264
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
  value: 0.7082800964892519
  stderr: 0.0008513596208097209
- name: model2_event_average.n200.ratio_25.q_50
  value: 0.6920659108721944
  stderr: 0.000814533761923975
- name: model2_peculiar.n200.ratio_25.q_50
  value: 0.703614845693921
  stderr: 0.0008673451073532706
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
  value: 0.7406853812533505
  stderr: 0.0008346541185573394
- name: model2_event_average.n200.ratio_25.q_100
  value: 0.713088123307001
  stderr: 0.000774775033525962
- name: model2_peculiar.n200.ratio_25.q_100
  value: 0.7307861384337443
  stderr: 0.000606854398461977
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
  value: 0.7629113636915976
  stderr: 0.0011037172120283072
- name: model2_event_average.n200.ratio_25.q_200
  value: 0.7156775934661932
  stderr: 0.0009118282490666487
- name: model2_peculiar.n200.ratio_25.q_200
  value: 0.7459793407028796
  stderr: 0.0005454405312742985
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
  value: 0.7661239719147247
  stderr: 0.0012075752335312024
- name: model2_event_average.n200.ratio_25.q_300
  value: 0.7042806134654713
  stderr: 0.001025130736350032
- name: model2_peculiar.n200.ratio_25.q_300
  value: 0.7493929176886018
  stderr: 0.0006247310084347575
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
  value: 0.17795884786756822
  stderr: 0.00012608364104559544
- name: model2_event_average.n2000.ratio_25.q_1
  value: 0.17787797349071705
  stderr: 0.00012604809452690027
- name: model2_peculiar.n2000.ratio_25.q_1
  value: 0.1780989783732993
  stderr: 0.00012638142676655602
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
  value: 0.27101038366460206
  stderr: 0.0002657083004922704
- name: model2_event_average.n2000.ratio_25.q_2
  value: 0.27085875479329624
  stderr: 0.00026562527547979844
- name: model2_peculiar.n2000.ratio_25.q_2
  value: 0.27113588442027875
  stderr: 0.00026513578993724734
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
  value: 0.3392352562189515
  stderr: 0.00034306493505350605
- name: model2_event_average.n2000.ratio_25.q_3
  value: 0.3390211562585159
  stderr: 0.0003429299342201974
- name: model2_peculiar.n2000.ratio_25.q_3
  value: 0.3393454275791315
  stderr: 0.0003438222443577476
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
  value: 0.4290054759868001
  stderr: 0.0004374363482137999
- name: model2_event_average.n2000.ratio_25.q_5
  value: 0.4286855191390945
  stderr: 0.00043707786952760944
- name: model2_peculiar.n2000.ratio_25.q_5
  value: 0.4290652662128694
  stderr: 0.00044229370655541727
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
  value: 0.5436092219666795
  stderr: 0.0004651039878530843
- name: model2_event_average.n2000.ratio_25.q_10
  value: 0.5430843557364773
  stderr: 0.00046471549689445693
- name: model2_peculiar.n2000.ratio_25.q_10
  value: 0.5435808343685943
  stderr: 0.00046954283479729735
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
  value: 0.6310742398420617
  stderr: 0.0008307429646671119
- name: model2_event_average.n2000.ratio_25.q_20
  value: 0.6302279876548321
  stderr: 0.0008288849314469629
- name: model2_peculiar.n2000.ratio_25.q_20
  value: 0.6309902230023686
  stderr: 0.0008049475685844862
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
  value: 0.6669469274097231
  stderr: 0.0008632959812330598
- name: model2_event_average.n2000.ratio_25.q_30
  value: 0.6658076074149617
  stderr: 0.0008616473471923133
- name: model2_peculiar.n2000.ratio_25.q_30
  value: 0.6665966981721786
  stderr: 0.0008516553198282398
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
  value: 0.7000708857288175
  stderr: 0.0010054651710780787
- name: model2_event_average.n2000.ratio_25.q_50
  value: 0.6983954834773204
  stderr: 0.001001752365353265
- name: model2_peculiar.n2000.ratio_25.q_50
  value: 0.6995307797669308
  stderr: 0.0010115366062862985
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
  value: 0.7272877609034116
  stderr: 0.0006972640193034953
- name: model2_event_average.n2000.ratio_25.q_100
  value: 0.7243001828647274
  stderr: 0.0006944904321846875
- name: model2_peculiar.n2000.ratio_25.q_100
  value: 0.7262563227289686
  stderr: 0.000658329946122973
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
  value: 0.7418678608557538
  stderr: 0.0005271490572306887
- name: model2_event_average.n2000.ratio_25.q_200
  value: 0.7363678132487653
  stderr: 0.0005241657856841565
- name: model2_peculiar.n2000.ratio_25.q_200
  value: 0.7396365278372407
  stderr: 0.0005070761849014567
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
  value: 0.748775050339885
  stderr: 0.0006212125649783081
- name: model2_event_average.n2000.ratio_25.q_300
  value: 0.7408002018205488
  stderr: 0.0006214503093607053
- name: model2_peculiar.n2000.ratio_25.q_300
  value: 0.7451049865228766
  stderr: 0.0007069275885160947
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
  value: -0.0005275835253265859
  stderr: 0.00014509707340369234
- name: deviation.phase.n200.ratio_25.q_1
  value: -0.0008122243555657438
  stderr: 7.733791897222671e-7
- name: deviation.centre_of_mass.n200.ratio_25.q_1
  value: -0.0022681319998288374
  stderr: 0.000012189524875317623
- name: deviation.left_over.n200.ratio_25.q_1
  value: 0.0025527728300679953
  stderr: 0.00014817563518458482
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_1
  value: -0.002557218087619384
  stderr: 9.072662126719188e-7
- name: deviation.total.n200.ratio_25.q_2
  value: -0.001066161460537507
  stderr: 0.00022980195675622518
- name: deviation.phase.n200.ratio_25.q_2
  value: -0.0015221336637408767
  stderr: 1.502160763834134e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_2
  value: -0.0027445737202136944
  stderr: 0.000017936476939540286
- name: deviation.left_over.n200.ratio_25.q_2
  value: 0.003200545923417064
  stderr: 0.00022791944338527
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_2
  value: -0.003126852506918243
  stderr: 1.3760877648806378e-6
- name: deviation.total.n200.ratio_25.q_3
  value: -0.0018249268251673834
  stderr: 0.0002613802901487568
- name: deviation.phase.n200.ratio_25.q_3
  value: -0.0021378049836439095
  stderr: 2.1213102832785104e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_3
  value: -0.0031986894622723083
  stderr: 0.00002042868659351271
- name: deviation.left_over.n200.ratio_25.q_3
  value: 0.0035115676207488344
  stderr: 0.0002683062030766853
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_3
  value: -0.0035209183000963207
  stderr: 1.5110707637444907e-6
- name: deviation.total.n200.ratio_25.q_5
  value: -0.002814401043564674
  stderr: 0.00045295241901392985
- name: deviation.phase.n200.ratio_25.q_5
  value: -0.0031951159567321086
  stderr: 4.87987741469845e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_5
  value: -0.00381142309787158
  stderr: 0.00004293192263432853
- name: deviation.left_over.n200.ratio_25.q_5
  value: 0.004192138011039015
  stderr: 0.0004478963318423073
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_5
  value: -0.0040327726772717565
  stderr: 2.5201274828238833e-6
- name: deviation.total.n200.ratio_25.q_10
  value: -0.005826259340618534
  stderr: 0.000488768583896628
- name: deviation.phase.n200.ratio_25.q_10
  value: -0.005253972595498091
  stderr: 0.000011670251233421321
- name: deviation.centre_of_mass.n200.ratio_25.q_10
  value: -0.005192806417235185
  stderr: 0.00005763303471382317
- name: deviation.left_over.n200.ratio_25.q_10
  value: 0.004620519672114742
  stderr: 0.0005094364410972888
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_10
  value: -0.004641979227984039
  stderr: 2.5725987698924502e-6
- name: deviation.total.n200.ratio_25.q_20
  value: -0.0105790024851381
  stderr: 0.0007335162717821165
- name: deviation.phase.n200.ratio_25.q_20
  value: -0.008450719090918657
  stderr: 0.000023512860033280243
- name: deviation.centre_of_mass.n200.ratio_25.q_20
  value: -0.007037098089168081
  stderr: 0.00011048715435629858
- name: deviation.left_over.n200.ratio_25.q_20
  value: 0.004908814694948638
  stderr: 0.0007747980656857924
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_20
  value: -0.005076020007947046
  stderr: 3.687827680779581e-6
- name: deviation.total.n200.ratio_25.q_30
  value: -0.015229710675965236
  stderr: 0.0006853356746274622
- name: deviation.phase.n200.ratio_25.q_30
  value: -0.011375020015134574
  stderr: 0.000023066304508902915
- name: deviation.centre_of_mass.n200.ratio_25.q_30
  value: -0.008346248347251173
  stderr: 0.0001213700840126065
- name: deviation.left_over.n200.ratio_25.q_30
  value: 0.004491557686420511
  stderr: 0.0006928581065271264
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_30
  value: -0.005244775060877949
  stderr: 3.3454357426258867e-6
- name: deviation.total.n200.ratio_25.q_50
  value: -0.023752005996449554
  stderr: 0.0007810612729570178
- name: deviation.phase.n200.ratio_25.q_50
  value: -0.016689615159657945
  stderr: 0.00004782689277935232
- name: deviation.centre_of_mass.n200.ratio_25.q_50
  value: -0.011548934821726586
  stderr: 0.00021584815009511907
- name: deviation.left_over.n200.ratio_25.q_50
  value: 0.004486543984934976
  stderr: 0.0008673451073532706
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_50
  value: -0.005384620806020313
  stderr: 3.892370582092346e-6
- name: deviation.total.n200.ratio_25.q_100
  value: -0.04233918106790924
  stderr: 0.0007131513446379693
  headline: true
- name: deviation.phase.n200.ratio_25.q_100
  value: -0.029869539326057293
  stderr: 0.00009768498262000302
  headline: true
- name: deviation.centre_of_mass.n200.ratio_25.q_100
  value: -0.017698015126743294
  stderr: 0.0004471023619137443
  headline: true
- name: deviation.left_over.n200.ratio_25.q_100
  value: 0.005228373384891349
  stderr: 0.000606854398461977
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_100
  value: -0.005484456408897942
  stderr: 3.6565186139370168e-6
  headline: true
- name: deviation.total.n200.ratio_25.q_200
  value: -0.07895355800790693
  stderr: 0.0008292357360790036
- name: deviation.phase.n200.ratio_25.q_200
  value: -0.05504757503253743
  stderr: 0.00019621107491931962
- name: deviation.centre_of_mass.n200.ratio_25.q_200
  value: -0.030301747236686438
  stderr: 0.0006428974181436473
- name: deviation.left_over.n200.ratio_25.q_200
  value: 0.0063957642613169385
  stderr: 0.0005454405312742985
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_200
  value: -0.005496667866503935
  stderr: 4.296687856046938e-6
- name: deviation.total.n200.ratio_25.q_300
  value: -0.11838621327837495
  stderr: 0.0008096983966724146
- name: deviation.phase.n200.ratio_25.q_300
  value: -0.07827956911174572
  stderr: 0.0002763769459702821
- name: deviation.centre_of_mass.n200.ratio_25.q_300
  value: -0.045112304223130506
  stderr: 0.0008102754987059829
- name: deviation.left_over.n200.ratio_25.q_300
  value: 0.005005660056501271
  stderr: 0.0006247310084347575
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_300
  value: -0.005442780529201774
  stderr: 4.863482900973045e-6
- name: model2_heatings.h_1.ratio_1.q_100
  value: 0.9169458302894602
  stderr: 0.0011247741044491364
- name: model2_heatings.h_2.ratio_1.q_100
  value: 0.917336529518338
  stderr: 0.0013982632176606717
- name: model2_heatings.h_10.ratio_1.q_100
  value: 0.9278039646212537
  stderr: 0.0016803425546440861
- name: model2_heatings_diff.h_1_minus_h_2.ratio_1
  value: -0.00039069922887779995
  stderr: 0.0017945074009048088
- name: model2_heatings_diff.h_1_minus_h_10.ratio_1
  value: -0.0108581343317935
  stderr: 0.0020220454710483567
- name: model2_heatings_diff.h_2_minus_h_10.ratio_1
  value: -0.010467435102915701
  stderr: 0.002186021758082611
- name: model2_heatings.h_1.ratio_5.q_100
  value: 0.7524163353764617
  stderr: 0.0008406417204078472
- name: model2_heatings.h_2.ratio_5.q_100
  value: 0.7401834676549089
  stderr: 0.0008764018863942897
- name: model2_heatings.h_10.ratio_5.q_100
  value: 0.6408488010788903
  stderr: 0.00075862517612346
- name: model2_heatings_diff.h_1_minus_h_2.ratio_5
  value: 0.012232867721552743
  stderr: 0.0012143964626783689
- name: model2_heatings_diff.h_1_minus_h_10.ratio_5
  value: 0.11156753429757138
  stderr: 0.0011323385800804527
- name: model2_heatings_diff.h_2_minus_h_10.ratio_5
  value: 0.09933466657601864
  stderr: 0.001159134342655682
- name: model2_heatings.h_1.ratio_25.q_100
  value: 0.698318025256848
  stderr: 0.0006104258211009292
- name: model2_heatings.h_2.ratio_25.q_100
  value: 0.6837444508469269
  stderr: 0.0008129845177092672
- name: model2_heatings.h_10.ratio_25.q_100
  value: 0.5557724756789323
  stderr: 0.0005198585153429623
- name: model2_heatings_diff.h_1_minus_h_2.ratio_25
  value: 0.01457357440992113
  stderr: 0.0010166432555728255
- name: model2_heatings_diff.h_1_minus_h_10.ratio_25
  value: 0.14254554957791576
  stderr: 0.0008017933393595463
- name: model2_heatings_diff.h_2_minus_h_10.ratio_25
  value: 0.12797197516799463
  stderr: 0.0009649853377173969
