target: fig1
quality: paper
seed: 2007103201
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+5508084c96e1
statistics:
- name: bulk_gamma.gaussian.ratio_1
  value: 0.9059871397222462
  stderr: 0.0014027813357952788
  headline: true
- name: wall_gamma.gaussian.ratio_1
  value: 0.9426081061156744
  stderr: 0.0032857586595288596
  headline: true
- name: wall_density_ratio.gaussian.ratio_1
  value: 1.3282698154380232
  stderr: 0.00847848479187833
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.8636463594667881
  stderr: 0.0051014494983732716
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8188348179097779
  stderr: 0.0011566679458359158
  headline: true
- name: wall_gamma.gaussian.ratio_5
  value: 0.33961788094511763
  stderr: 0.0016948768037416142
  headline: true
- name: wall_density_ratio.gaussian.ratio_5
  value: 2.199361936108121
  stderr: 0.011881569362352414
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.8082828844519521
  stderr: 0.0037296547411171414
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.7560183388167151
  stderr: 0.001515113294757689
  headline: true
- name: wall_gamma.gaussian.ratio_25
  value: 0.1369929329862108
  stderr: 0.0006271545511800244
  headline: true
- name: wall_density_ratio.gaussian.ratio_25
  value: 3.4445689395584003
  stderr: 0.016034637185877075
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.7447842059213995
  stderr: 0.004494904854647753
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.08715232181246835
  stderr: 0.0018181518674136833
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.06281647909306276
  stderr: 0.0019061608098153147
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9437430294394922
  stderr: 0.006268356249186392
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 1.3397082276660828
  stderr: 0.01290754374390885
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9256587588833417
  stderr: 0.005002871304825078
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 1.2977592535943714
  stderr: 0.013476843856774457
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.925293707238412
  stderr: 0.004191048155173369
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 1.2296054778521415
  stderr: 0.01118361708220282
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9242065698696312
  stderr: 0.003657972119719597
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 1.1691844620703682
  stderr: 0.011680565806322306
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9188829228455783
  stderr: 0.0032413644138340352
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 1.1232959179210649
  stderr: 0.011302276801704387
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9281150842744478
  stderr: 0.0031891487927475748
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.0806236959616247
  stderr: 0.008407021007242756
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9276432001675835
  stderr: 0.0026770347966292114
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.0428053970213287
  stderr: 0.009512716453901915
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9170747945183668
  stderr: 0.002475129317499579
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.0050701635324766
  stderr: 0.007428527261922725
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9134630283035207
  stderr: 0.0033242485630441717
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 0.9734155807052337
  stderr: 0.006835005437688895
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9116549002976985
  stderr: 0.0032824047298646046
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 0.9395852694472253
  stderr: 0.007126739674413298
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9076055984584709
  stderr: 0.003909341094215992
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 0.918944109524807
  stderr: 0.006549427980152473
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9032800434904745
  stderr: 0.00302497708969181
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 0.9087813284381673
  stderr: 0.005175386256521558
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.8989422940817129
  stderr: 0.0030820751399472193
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 0.8918569338757307
  stderr: 0.006434493805908391
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.8961911637857995
  stderr: 0.0027539449789243937
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 0.8820562832373368
  stderr: 0.005721353352866853
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.895879290815926
  stderr: 0.0033947730901732697
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 0.8753372419954425
  stderr: 0.005263901433220782
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.8975489083844002
  stderr: 0.00512799304454528
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 0.868597622086951
  stderr: 0.005426279078492482
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9064365217281818
  stderr: 0.00423703585391541
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 0.8587289640636269
  stderr: 0.005767711086367153
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.8959074050118273
  stderr: 0.0033742992195585648
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 0.8670589869904658
  stderr: 0.006025332201742061
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.8993882930710199
  stderr: 0.002502103660430051
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 0.8786454490038179
  stderr: 0.005096755364559708
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9011975101480384
  stderr: 0.003955725750951286
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.8927873254858522
  stderr: 0.005319260349798264
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9063229590659475
  stderr: 0.0025287666244180784
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9074547343092638
  stderr: 0.006135710079811426
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9084513809922679
  stderr: 0.0023969239601830073
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9270380046220793
  stderr: 0.006139773030114475
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9099613763207438
  stderr: 0.003956325201888613
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.9425340259057137
  stderr: 0.007608092842115625
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9111023516687512
  stderr: 0.0035954844421728274
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.9753431478176824
  stderr: 0.008478725691614813
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9191216171102304
  stderr: 0.0038169638256968746
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.9955058528428093
  stderr: 0.00941091021751245
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9261769851205636
  stderr: 0.0025469124077378263
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 1.0301124132433048
  stderr: 0.008157513189417522
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9261228260685291
  stderr: 0.004146412048105172
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 1.0716799030009094
  stderr: 0.008801688166714545
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.9238934049027611
  stderr: 0.002680522876033436
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 1.1193483245172655
  stderr: 0.012018460074406639
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.9230213347189848
  stderr: 0.004830593617258451
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 1.1676205450163484
  stderr: 0.012677629613307418
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.9272123284170142
  stderr: 0.003790166129395322
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 1.211227907003122
  stderr: 0.012234196411015138
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.9350084715469852
  stderr: 0.004659972333581192
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 1.276810151054587
  stderr: 0.015264937442100206
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.9410693734241287
  stderr: 0.003410704065477536
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 1.316953835940632
  stderr: 0.01695951370273932
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.3411270059947748
  stderr: 0.0018932627567845616
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 2.2222308886271636
  stderr: 0.021477216303646445
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.45837708119835846
  stderr: 0.002236268751072206
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 1.6481985566749262
  stderr: 0.01261811538464425
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.5648533229104992
  stderr: 0.0024326082296424385
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 1.341029397481141
  stderr: 0.009186220990458514
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.6300028957897762
  stderr: 0.0031280712310023558
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 1.2078637178357687
  stderr: 0.007833692398700439
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6818099103574531
  stderr: 0.0029332268809960146
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 1.1113987877054017
  stderr: 0.007410550567909956
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.7181764222040998
  stderr: 0.0036734231281284704
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.0457793787011431
  stderr: 0.007523527475607169
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.7453045796291569
  stderr: 0.004492277080460718
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 0.9874133840811188
  stderr: 0.007830914750930684
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7651078301264924
  stderr: 0.004565198469298434
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 0.9475050234427328
  stderr: 0.007013628883605862
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7897343670373
  stderr: 0.004118368758624218
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 0.9122730916966818
  stderr: 0.005520687370499967
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.8022393600860208
  stderr: 0.003706244762005378
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 0.8788710964852879
  stderr: 0.004416061364754078
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.8120879519561539
  stderr: 0.0032923138379908866
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 0.8564191743535461
  stderr: 0.005614923671239178
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8154260225881402
  stderr: 0.0031225499031496775
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 0.8422904179302554
  stderr: 0.004614803667542983
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8209182844373584
  stderr: 0.004049326821586451
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 0.8284641361610158
  stderr: 0.0049188627584955714
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8306739379757682
  stderr: 0.002544938713041362
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 0.8158195536578574
  stderr: 0.005509657130115544
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8345114093982681
  stderr: 0.0042534593466396495
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 0.8005607966457023
  stderr: 0.0048792751503285966
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8369679778328127
  stderr: 0.0037424328142882583
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 0.8041151617418149
  stderr: 0.003616797636252165
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8337379729587772
  stderr: 0.003687012422544395
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 0.812472550448003
  stderr: 0.004316090192610663
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8320515413329621
  stderr: 0.002619888890777058
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 0.8137185488898987
  stderr: 0.003492384244488815
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8273715225813397
  stderr: 0.0034629483057625654
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.8149224264774357
  stderr: 0.004364235410358385
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8321412169419424
  stderr: 0.003385147355052178
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.8258575767802903
  stderr: 0.0055119493554832595
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.819432692560634
  stderr: 0.00466403037383454
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8473526445927092
  stderr: 0.005428025687332949
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8111734602109735
  stderr: 0.002852527844082017
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.866414556398123
  stderr: 0.005329179081884562
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8015593655379564
  stderr: 0.003985176247776803
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8859522274683346
  stderr: 0.005205437104291713
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.7865110386686255
  stderr: 0.003031734125528175
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.9193608469168885
  stderr: 0.006496595162117872
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.7633354956428184
  stderr: 0.003379022636033458
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.9517573228272888
  stderr: 0.008180844479857478
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.7450324050023572
  stderr: 0.003303715704394729
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.9872424961093333
  stderr: 0.007280690133106676
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.7219595377660774
  stderr: 0.003484326357237646
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 1.0323287745374958
  stderr: 0.007429569731338045
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.6850938725194765
  stderr: 0.003147733906653203
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 1.1003299623664544
  stderr: 0.007245951668200801
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.6334088220107185
  stderr: 0.0023369456040786604
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 1.1936734964148552
  stderr: 0.01002518447655068
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.5646908454498535
  stderr: 0.0024154319695435956
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 1.3481647408277844
  stderr: 0.010366470092412174
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.4573507043938557
  stderr: 0.0018343800994063656
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 1.6236410056221873
  stderr: 0.013604984313717877
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.33820902218783905
  stderr: 0.0020240205284114904
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 2.1766564445683487
  stderr: 0.023915162446683156
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.13765257211983264
  stderr: 0.0007520696945128763
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 3.408355419165853
  stderr: 0.030293198459855727
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2648236368092985
  stderr: 0.0018213293252699234
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 1.7676287725360789
  stderr: 0.0105416943394448
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.39106882957379785
  stderr: 0.0031471671705640635
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 1.3275622046626536
  stderr: 0.007558019115575566
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.47787254310061755
  stderr: 0.0026272820645361693
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 1.1409331008487398
  stderr: 0.004639878263185299
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.5432827391821321
  stderr: 0.0036924183691968908
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.0355244490683817
  stderr: 0.004628236042827111
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.6012545669556153
  stderr: 0.00422689978274582
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 0.961853836844575
  stderr: 0.004951391773472293
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.6392704385544089
  stderr: 0.004336067095303335
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 0.9044498563680864
  stderr: 0.006083547819118318
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.6672607011104893
  stderr: 0.003560286611002317
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 0.8637824356084225
  stderr: 0.007221784657415887
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.7040692489330759
  stderr: 0.0040129829735859055
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 0.8267251104634765
  stderr: 0.005595992812421506
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.7249516580913057
  stderr: 0.003696036532621322
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 0.8003088126843658
  stderr: 0.0050768862742012685
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.7448021338274967
  stderr: 0.0034968478888552615
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 0.7867327252594207
  stderr: 0.005373475951731103
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.7606529363976624
  stderr: 0.004080962363199673
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 0.7622228219313633
  stderr: 0.005121103315039592
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7726809441207207
  stderr: 0.003741305059379899
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 0.7564844395790978
  stderr: 0.0033491523621622258
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7801535531576603
  stderr: 0.00463245685834225
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 0.7481701395632752
  stderr: 0.004707229767851798
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7837654028026232
  stderr: 0.0043951304942324125
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 0.7422598016789492
  stderr: 0.00423778556299878
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.785565129253807
  stderr: 0.006376666505118883
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.7442771466562205
  stderr: 0.005850863417108815
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7818502455075786
  stderr: 0.004952142779445674
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.7452917720610164
  stderr: 0.00410971294707245
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7860723958287151
  stderr: 0.002143686190881384
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.7467808313768817
  stderr: 0.00441845719471403
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.7740799932723352
  stderr: 0.003968135276109309
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.7545255441827202
  stderr: 0.0030599860215525135
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.763102471457954
  stderr: 0.0038958476946742092
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.7594008905077682
  stderr: 0.003008644890360995
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.7635579353737956
  stderr: 0.004416138207696974
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.768493158389058
  stderr: 0.004694901819093527
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.7445380966597535
  stderr: 0.004531521467194492
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7869814418232116
  stderr: 0.0039551052545523085
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.7289859667758453
  stderr: 0.004021040673202452
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.8073386058488137
  stderr: 0.0057735728933809086
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.7041316315486038
  stderr: 0.003753903411237743
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.8346336320506063
  stderr: 0.00449853270026688
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.6801412813652339
  stderr: 0.003614993569117271
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.8692706186029003
  stderr: 0.00488365359448604
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.6442572064999861
  stderr: 0.0039985059891188895
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.9076798618699476
  stderr: 0.006857980839837734
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.6046142933639201
  stderr: 0.003776227943469647
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.9709401498108823
  stderr: 0.004551641784760904
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.5408287646074842
  stderr: 0.0029306533327265938
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 1.0483538318368169
  stderr: 0.006492807261392091
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.47986618245812235
  stderr: 0.003726751613339932
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 1.1574562247450453
  stderr: 0.009492859517556766
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.39553524041388766
  stderr: 0.0031875463661975687
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 1.3311802086874658
  stderr: 0.009958070026260684
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.26775862632500486
  stderr: 0.001870882750150012
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 1.8142080417200943
  stderr: 0.0116738177046317
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.13637058648229505
  stderr: 0.0008714412612254818
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 3.4810783445133526
  stderr: 0.021258157767271534
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9227882611527757
  stderr: 0.001347121739480139
  headline: true
- name: wall_gamma.maxwell.ratio_1
  value: 0.9879867395225065
  stderr: 0.003158156789184057
  headline: true
- name: wall_density_ratio.maxwell.ratio_1
  value: 1.32677586111353
  stderr: 0.008166207445040182
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.8603948648242932
  stderr: 0.0049542931575278495
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.016801121430529475
  stderr: 0.0019448733781497402
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8233012930441642
  stderr: 0.001162946212035459
  headline: true
- name: wall_gamma.maxwell.ratio_5
  value: 0.38177077450699914
  stderr: 0.002006662610810127
  headline: true
- name: wall_density_ratio.maxwell.ratio_5
  value: 2.1853271930372933
  stderr: 0.01419758690320336
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.7984324955380064
  stderr: 0.004556077859951576
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.004466475134386361
  stderr: 0.001640220908601003
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.7565833634462282
  stderr: 0.0009577395488736063
  headline: true
- name: wall_gamma.maxwell.ratio_25
  value: 0.16000207521594187
  stderr: 0.001245620239487559
  headline: true
- name: wall_density_ratio.maxwell.ratio_25
  value: 3.444695740725391
  stderr: 0.01706452298244252
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.7283017759397858
  stderr: 0.003653838083451169
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: 0.0005650246295131334
  stderr: 0.0017924378202403893
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.09948696810861146
  stderr: 0.00177965751566632
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.06671792959793599
  stderr: 0.0015065553211097964
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9866652035156289
  stderr: 0.005140528214841101
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 1.3469361678339549
  stderr: 0.01264851556740093
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.985224076761132
  stderr: 0.0037373938471164697
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 1.31385405376446
  stderr: 0.012419062782077757
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9774705352337694
  stderr: 0.003529039504253965
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 1.2723638832731694
  stderr: 0.013574922909656294
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9692090750147004
  stderr: 0.004868167733297962
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 1.2171955289505747
  stderr: 0.012185426723831213
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9689888886328777
  stderr: 0.003580875425427386
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 1.1540688136132833
  stderr: 0.009415076990363746
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9604798733406893
  stderr: 0.0037078059278262505
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.1052120632923643
  stderr: 0.007427613295910544
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9566971216617013
  stderr: 0.004350488479844674
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.066570973793417
  stderr: 0.007178229871646104
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9408590481990181
  stderr: 0.004341569204305175
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.0289209727257635
  stderr: 0.006320889226337871
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.936864310030481
  stderr: 0.003064835382714501
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 0.9902215883660418
  stderr: 0.008053759115227144
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9290487194727258
  stderr: 0.004263011346735633
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 0.9617630303044872
  stderr: 0.008178444127330138
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9249586283910701
  stderr: 0.0032109938046728354
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 0.9362521972430382
  stderr: 0.006390907359281361
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9158635083773825
  stderr: 0.00256807337053804
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 0.919955298054032
  stderr: 0.004439876251851413
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9172261750402665
  stderr: 0.0028880524595697606
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 0.8952600745606248
  stderr: 0.00387123518198511
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9134759789762014
  stderr: 0.002497951942250415
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 0.8746636435854698
  stderr: 0.0043699663655133135
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9169126483208826
  stderr: 0.002098399425528697
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 0.8698768318199024
  stderr: 0.00430146374473454
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9107657966588002
  stderr: 0.003729423464189032
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 0.8596503117375983
  stderr: 0.005334451058950837
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9088830785729052
  stderr: 0.0031759162877005318
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 0.8611414263299001
  stderr: 0.004956039726473725
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9123691341864104
  stderr: 0.0032712380528925797
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 0.8670763367671288
  stderr: 0.006716803361625608
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9111454494612785
  stderr: 0.00360551563123118
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 0.8733733670459334
  stderr: 0.005906226473881483
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9149794902557288
  stderr: 0.002826123965521897
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 0.8890852659712044
  stderr: 0.005670314181377039
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9216525794347515
  stderr: 0.002987012586245727
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9034053242696146
  stderr: 0.005905648224149514
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9231840477366208
  stderr: 0.003954949675137358
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9308482674020716
  stderr: 0.005575918467064844
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9286338716311633
  stderr: 0.003415710976235672
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.9555841562721773
  stderr: 0.006090475215790135
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9337198168449529
  stderr: 0.0042793212748870576
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.9845178722490877
  stderr: 0.0059356860851164485
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9419254878582145
  stderr: 0.00445613656005506
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 1.0124624150440669
  stderr: 0.005455632038298973
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.956689835440572
  stderr: 0.0038542512292599955
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 1.0441344820505898
  stderr: 0.007927043790273298
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.964168830984285
  stderr: 0.0038239591439501192
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 1.075796017310867
  stderr: 0.0080070311582915
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9738201092871132
  stderr: 0.004097915483438465
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 1.115908009414951
  stderr: 0.009137496966797722
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.9754444635902607
  stderr: 0.003437447412617744
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 1.1613732988066217
  stderr: 0.00912287681507981
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.9894679983184069
  stderr: 0.00205061781005929
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 1.2184781510624207
  stderr: 0.01159803292111327
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.9902730595418243
  stderr: 0.004018857538941947
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 1.276301382687306
  stderr: 0.012855895123289147
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.9892316831249245
  stderr: 0.0035264806845985643
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 1.3069636396455788
  stderr: 0.013120178656530179
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.3818342959594556
  stderr: 0.003511498464945124
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 2.19637453810221
  stderr: 0.020050218598340438
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.45561274566786253
  stderr: 0.0021494427718318
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 1.7874867969799315
  stderr: 0.01767929586052785
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.5488533971463825
  stderr: 0.0025358416654421632
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 1.4622346534490243
  stderr: 0.014409654297864215
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.6126018264682502
  stderr: 0.0029128060859706603
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 1.2909151834111918
  stderr: 0.010980447380686173
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.6684987594077841
  stderr: 0.0032587897578922765
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 1.1642017375606455
  stderr: 0.008788567814470195
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.7060344976427666
  stderr: 0.002936481478119245
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 1.0711476909007773
  stderr: 0.0087993574537367
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.7372164733947898
  stderr: 0.004440588505280875
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.0136452087831411
  stderr: 0.008369118936052123
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.7650946929339747
  stderr: 0.0030444482500075437
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 0.9659069236953799
  stderr: 0.007673278641254872
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7842329444978886
  stderr: 0.002953541003894092
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 0.918552407598397
  stderr: 0.006359994192693757
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.8024178133494396
  stderr: 0.0031778363282336784
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 0.8904010012172333
  stderr: 0.006134349480877199
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.8175975185217997
  stderr: 0.00479065671991536
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 0.8528122837655276
  stderr: 0.003939556121861153
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.8215874838895025
  stderr: 0.0032490840630799425
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 0.8334443104141536
  stderr: 0.004053276192184408
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8254993758289003
  stderr: 0.0033650754545988338
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 0.8249161121537849
  stderr: 0.004170345431127734
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8379410358323387
  stderr: 0.003512180863912279
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 0.8032868356798237
  stderr: 0.003721350826767047
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8354514757472551
  stderr: 0.003528141837034061
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 0.7991842184236797
  stderr: 0.0041797899227624105
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8413610761259315
  stderr: 0.002976346562050503
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 0.7953258136184965
  stderr: 0.005003981159391108
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.838791570422785
  stderr: 0.0042301382971104435
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 0.801548000881424
  stderr: 0.005540721423391814
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8371379079813651
  stderr: 0.0038755743586693877
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 0.8042270319246309
  stderr: 0.003846697164262727
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.835331666840177
  stderr: 0.0035080193876244935
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.8126524019482504
  stderr: 0.004073905353193541
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8310936881464365
  stderr: 0.0036559400343096687
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.8311259330849345
  stderr: 0.004889982074764172
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8279434287784371
  stderr: 0.004013618936752824
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8416640704104681
  stderr: 0.004090926572334133
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8196399840950711
  stderr: 0.00255088300889122
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8630466523443112
  stderr: 0.003820855164484201
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8042784747318613
  stderr: 0.0033428031443880502
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8832030967990346
  stderr: 0.004168288059001263
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.7932885694151826
  stderr: 0.003207111362807535
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.9151565866077946
  stderr: 0.004638922327360817
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.7706150444192064
  stderr: 0.00257316250562878
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.9595772422115209
  stderr: 0.005576600705300355
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.7420967627841187
  stderr: 0.002428801369829489
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 1.0151835319815756
  stderr: 0.006872707491181492
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.7129252823081557
  stderr: 0.0033433730621329687
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 1.081229109788676
  stderr: 0.005968905768323141
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.6702432024311318
  stderr: 0.0036683644342236778
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 1.1612202786356831
  stderr: 0.008643070599446684
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.6203179696783768
  stderr: 0.0031991804221146486
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 1.276732632154878
  stderr: 0.012982288629431578
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.5465039777445135
  stderr: 0.0025235688985320547
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 1.463392270259223
  stderr: 0.01714903097919644
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.45591233726462
  stderr: 0.002078444160184659
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 1.7901066025657775
  stderr: 0.018296025183964174
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.38160890429203054
  stderr: 0.0027549080035933174
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 2.174361955378398
  stderr: 0.028419690752784322
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.16036178442816718
  stderr: 0.0013651960053347825
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 3.4540811455847256
  stderr: 0.035543721797811026
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.24582929262517655
  stderr: 0.001537921621856924
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 2.054233257421552
  stderr: 0.012887909670737205
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.35983099638185173
  stderr: 0.0035564185518225017
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 1.4570010978443104
  stderr: 0.00903960803755972
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.43852398427825645
  stderr: 0.003297778574702152
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 1.2416851620846632
  stderr: 0.008644096065858862
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.5122728550311848
  stderr: 0.0031590232138128246
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 1.1058885227423938
  stderr: 0.006825021931942609
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.5682151123572273
  stderr: 0.002671885624102242
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.008705692885033
  stderr: 0.008219844218847232
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.6147899759076589
  stderr: 0.0050721219158083
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 0.9345952328241458
  stderr: 0.006106679716865485
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.6644094480311696
  stderr: 0.00459721111791488
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 0.8793386289069245
  stderr: 0.003724722542051988
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.6958078394232989
  stderr: 0.003959541800740544
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 0.8354473170834771
  stderr: 0.003985346023312781
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.7158952454948425
  stderr: 0.003809242805456856
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 0.8030419980427561
  stderr: 0.004245198267547669
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.7420261731203089
  stderr: 0.0029294688672808064
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 0.7770745476575668
  stderr: 0.003804079686150384
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.7666580397923861
  stderr: 0.004712811317199391
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 0.75609592980485
  stderr: 0.004341742643640902
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.7677464238016949
  stderr: 0.006212216505786193
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 0.7451069820936366
  stderr: 0.004197941817744696
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7794685024781497
  stderr: 0.005496422828197211
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 0.739463021915862
  stderr: 0.005496541325367825
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7905914448431497
  stderr: 0.0048476384153905636
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 0.7345443144631905
  stderr: 0.005403449772406219
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7836221531635756
  stderr: 0.004520242821048412
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.7293155881102645
  stderr: 0.0041702244332080625
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7882039992711706
  stderr: 0.004359659259467758
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.7272916829567075
  stderr: 0.004357827098488394
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7852051297162298
  stderr: 0.004573611150394086
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.7284262801504181
  stderr: 0.00518478765189613
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7820162989337816
  stderr: 0.003593573516842856
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.735219721890932
  stderr: 0.004201762969034255
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.7792277353297714
  stderr: 0.003778785577572874
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.7532920936653746
  stderr: 0.004629953989737921
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.768043375463831
  stderr: 0.0038802276341175137
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.7586733204151515
  stderr: 0.0035275480582287392
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.7462973484450576
  stderr: 0.004261301711001469
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.777259219235445
  stderr: 0.0034708584251796795
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.7270402356633634
  stderr: 0.0027162431735234666
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.8085815641995417
  stderr: 0.0033763127070961614
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.6967837879538119
  stderr: 0.0039061159933231355
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.8425515216492534
  stderr: 0.005337831529261847
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.6530867159376794
  stderr: 0.0037992826049853207
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.8790045274800848
  stderr: 0.003996192960173472
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.6177732205405687
  stderr: 0.00292997408424376
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.9325877418880141
  stderr: 0.004967928239016353
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.573883051637094
  stderr: 0.0033151627839591424
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 1.0080628130091112
  stderr: 0.005469358456865994
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.515140026930692
  stderr: 0.0033025794024018284
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 1.1036291983738953
  stderr: 0.0066122650497304775
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.44186704365453455
  stderr: 0.0026941919883529133
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 1.2393680874561839
  stderr: 0.008174137076632244
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.3603736609440046
  stderr: 0.0020828142662676417
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 1.4679927636552035
  stderr: 0.007774451400563324
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.2457059845270555
  stderr: 0.0017035124924436088
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 2.04624306204866
  stderr: 0.01442914395409041
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.15969738115131477
  stderr: 0.001772082297714529
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 3.435453925877183
  stderr: 0.01827438526147629
