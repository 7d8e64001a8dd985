target: fig3
quality: paper
seed: 7372026787775306220
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig3.yaml
overrides:
- seed=7372026787775306220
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
  value: 0.5376255653172566
  stderr: 0.0013487475914702582
- name: plateau_energy_b.ratio_1
  value: 0.6030305547125627
  stderr: 0.002342616143638028
- name: plateau_gamma.ratio_1
  value: 0.8915395100891998
  stderr: 0.001965776091007463
  headline: true
- name: stationarity_z.plateau_gamma.ratio_1
  value: -2.5557347762358034
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_1
  value: -1.6817778915978077
  stderr: 1.0
- name: gamma_q0.ratio_1
  value: 0.8510431405036681
  stderr: 0.00382328633855763
  headline: true
- name: emission_energy_over_heating.a.ratio_1
  value: 2.0011890166612654
  stderr: 0.002888012189741837
- name: wall_power.a.ratio_1
  value: 2.2053646980151664
  stderr: 0.007967159329613543
- name: emission_energy_over_heating.b.ratio_1
  value: 2.000349470884577
  stderr: 0.005061990063728084
- name: wall_power.b.ratio_1
  value: 0.8099814694230058
  stderr: 0.005740611888423901
- name: emission_energy_over_heating_exact.ratio_1
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_1
  value: 0.8831586627766707
  stderr: 0.002588974426366424
  headline: true
- name: wall_to_wall_minus_all.ratio_1
  value: -0.008380609749786723
  stderr: 0.0017747977648488267
  headline: true
- name: gamma_q_window_minus_plateau.ratio_1.q_0_1
  value: -0.03510776802530957
  stderr: 0.003133466381930282
- name: gamma_q_window_minus_plateau.ratio_1.q_2_4
  value: -0.022121731516269394
  stderr: 0.004807278763048084
- name: gamma_q_window_minus_plateau.ratio_1.q_5_9
  value: -0.006977605878141557
  stderr: 0.0027832221968736304
- name: gamma_q_window_minus_plateau.ratio_1.q_10_14
  value: 0.000364465019476401
  stderr: 0.004664505252719597
- name: gamma_q_window_minus_plateau.ratio_1.q_15_19
  value: -0.0002242431064967132
  stderr: 0.00470782840381043
- name: gamma_q_window_minus_plateau.ratio_1.q_41_59
  value: -0.0038878760835446835
  stderr: 0.0030599799343831533
- name: gamma_q.all.ratio_1.q_0
  value: 0.8510431405036681
  stderr: 0.00382328633855763
- name: gamma_q.all.ratio_1.q_1
  value: 0.8565843730222935
  stderr: 0.004537552434418933
- name: gamma_q.all.ratio_1.q_2
  value: 0.8708299391319426
  stderr: 0.006106250062198289
- name: gamma_q.all.ratio_1.q_3
  value: 0.8609479062085038
  stderr: 0.003656245186170608
- name: gamma_q.all.ratio_1.q_4
  value: 0.8681173784021473
  stderr: 0.0065076152640126984
- name: gamma_q.all.ratio_1.q_5
  value: 0.8767563109298365
  stderr: 0.005973710356333705
- name: gamma_q.all.ratio_1.q_6
  value: 0.8805094264921515
  stderr: 0.005393759132247455
- name: gamma_q.all.ratio_1.q_7
  value: 0.8852808410301816
  stderr: 0.004751929029550982
- name: gamma_q.all.ratio_1.q_8
  value: 0.8877392855526076
  stderr: 0.007735073407882618
- name: gamma_q.all.ratio_1.q_9
  value: 0.8897288562513757
  stderr: 0.0032156915487195036
- name: gamma_q.all.ratio_1.q_10
  value: 0.8931836153883654
  stderr: 0.006520714883635452
- name: gamma_q.all.ratio_1.q_11
  value: 0.8943470166791563
  stderr: 0.0068806613775644525
- name: gamma_q.all.ratio_1.q_12
  value: 0.8831959612975869
  stderr: 0.0060535103776364505
- name: gamma_q.all.ratio_1.q_13
  value: 0.8916255176878793
  stderr: 0.005453048015925956
- name: gamma_q.all.ratio_1.q_14
  value: 0.8961146676132518
  stderr: 0.007303329411638543
- name: gamma_q.all.ratio_1.q_15
  value: 0.8977592778439996
  stderr: 0.006123787166080942
- name: gamma_q.all.ratio_1.q_16
  value: 0.897693799672898
  stderr: 0.0062759847771146435
- name: gamma_q.all.ratio_1.q_17
  value: 0.883521698635677
  stderr: 0.006649426182500577
- name: gamma_q.all.ratio_1.q_18
  value: 0.8766627178861652
  stderr: 0.005863224834117873
- name: gamma_q.all.ratio_1.q_19
  value: 0.900073854763279
  stderr: 0.007720735116063232
- name: gamma_q.all.ratio_1.q_20
  value: 0.8883139779359657
  stderr: 0.006109353760954327
- name: gamma_q.all.ratio_1.q_21
  value: 0.8839316731968139
  stderr: 0.006253887240701934
- name: gamma_q.all.ratio_1.q_22
  value: 0.899128512194428
  stderr: 0.004754063460043646
- name: gamma_q.all.ratio_1.q_23
  value: 0.8897222384869108
  stderr: 0.005874806778699946
- name: gamma_q.all.ratio_1.q_24
  value: 0.8910862032887698
  stderr: 0.006620429193177931
- name: gamma_q.all.ratio_1.q_25
  value: 0.8809079101121037
  stderr: 0.007999858754382815
- name: gamma_q.all.ratio_1.q_26
  value: 0.8908671534498636
  stderr: 0.004446758445736301
- name: gamma_q.all.ratio_1.q_27
  value: 0.887082353813604
  stderr: 0.009169507756485786
- name: gamma_q.all.ratio_1.q_28
  value: 0.8820733721907978
  stderr: 0.00846858197936634
- name: gamma_q.all.ratio_1.q_29
  value: 0.8899395098624253
  stderr: 0.0059034167307042106
- name: gamma_q.all.ratio_1.q_30
  value: 0.8957397716129605
  stderr: 0.011468063843280257
- name: gamma_q.all.ratio_1.q_31
  value: 0.8965121483375779
  stderr: 0.006348204911957312
- name: gamma_q.all.ratio_1.q_32
  value: 0.8988921116738983
  stderr: 0.004720433151235298
- name: gamma_q.all.ratio_1.q_33
  value: 0.8917311955232607
  stderr: 0.00991861330398336
- name: gamma_q.all.ratio_1.q_34
  value: 0.9083215299904337
  stderr: 0.006166355605554888
- name: gamma_q.all.ratio_1.q_35
  value: 0.8941028801132501
  stderr: 0.008262651786672952
- name: gamma_q.all.ratio_1.q_36
  value: 0.8891733724992298
  stderr: 0.009603763372206909
- name: gamma_q.all.ratio_1.q_37
  value: 0.9001430133540034
  stderr: 0.009507601354648744
- name: gamma_q.all.ratio_1.q_38
  value: 0.9002897481858306
  stderr: 0.005526047560149583
- name: gamma_q.all.ratio_1.q_39
  value: 0.889734227383461
  stderr: 0.009803690536797242
- name: gamma_q.all.ratio_1.q_40
  value: 0.8758351148331963
  stderr: 0.010103813916108637
- name: gamma_q.all.ratio_1.q_41
  value: 0.8803734569906033
  stderr: 0.012056583815307767
- name: gamma_q.all.ratio_1.q_42
  value: 0.8644355686489267
  stderr: 0.007099385584010698
- name: gamma_q.all.ratio_1.q_43
  value: 0.8793439205842002
  stderr: 0.010896655285854704
- name: gamma_q.all.ratio_1.q_44
  value: 0.8821798442007704
  stderr: 0.007770358387098105
- name: gamma_q.all.ratio_1.q_45
  value: 0.8929679522927374
  stderr: 0.010261744662715898
- name: gamma_q.all.ratio_1.q_46
  value: 0.8857183818950768
  stderr: 0.011049351165201306
- name: gamma_q.all.ratio_1.q_47
  value: 0.8824953669899743
  stderr: 0.006952268284750071
- name: gamma_q.all.ratio_1.q_48
  value: 0.8992210678295732
  stderr: 0.00946381673083674
- name: gamma_q.all.ratio_1.q_49
  value: 0.8810069875944491
  stderr: 0.007749041700295742
- name: gamma_q.all.ratio_1.q_50
  value: 0.8781490385727152
  stderr: 0.01147031250575658
- name: gamma_q.all.ratio_1.q_51
  value: 0.9073702852803539
  stderr: 0.008816299229087875
- name: gamma_q.all.ratio_1.q_52
  value: 0.8798744755733513
  stderr: 0.010940803864852031
- name: gamma_q.all.ratio_1.q_53
  value: 0.8934231377507619
  stderr: 0.01044485487228526
- name: gamma_q.all.ratio_1.q_54
  value: 0.8940350374883115
  stderr: 0.009977468917803435
- name: gamma_q.all.ratio_1.q_55
  value: 0.8980470634738962
  stderr: 0.009977368770490004
- name: gamma_q.all.ratio_1.q_56
  value: 0.8848383011784245
  stderr: 0.013045975155855528
- name: gamma_q.all.ratio_1.q_57
  value: 0.9063796116928777
  stderr: 0.009729564459494385
- name: gamma_q.all.ratio_1.q_58
  value: 0.8867890030053329
  stderr: 0.009893229507600517
- name: gamma_q.all.ratio_1.q_59
  value: 0.9046994406849788
  stderr: 0.008196663427076645
- name: gamma_q.all.ratio_1.q_60_plus
  value: 0.883388933839394
  stderr: 0.0022629474839456496
- name: gamma_q.wall_to_wall.ratio_1.q_0
  value: 0.781425772564451
  stderr: 0.010261920150699337
- name: gamma_q.wall_to_wall.ratio_1.q_1
  value: 0.7749521914541948
  stderr: 0.009363931598216508
- name: gamma_q.wall_to_wall.ratio_1.q_2
  value: 0.7690139806748978
  stderr: 0.006051912929546304
- name: gamma_q.wall_to_wall.ratio_1.q_3
  value: 0.7636023162062854
  stderr: 0.00915584438965888
- name: gamma_q.wall_to_wall.ratio_1.q_4
  value: 0.7799626190744812
  stderr: 0.009332531106611999
- name: gamma_q.wall_to_wall.ratio_1.q_5
  value: 0.7967585917311606
  stderr: 0.011312321895228922
- name: gamma_q.wall_to_wall.ratio_1.q_6
  value: 0.8261414240686162
  stderr: 0.009988535944652594
- name: gamma_q.wall_to_wall.ratio_1.q_7
  value: 0.8360296210642246
  stderr: 0.00663893499930305
- name: gamma_q.wall_to_wall.ratio_1.q_8
  value: 0.8381126352515922
  stderr: 0.009155207993881656
- name: gamma_q.wall_to_wall.ratio_1.q_9
  value: 0.8446414260387046
  stderr: 0.011634738058093199
- name: gamma_q.wall_to_wall.ratio_1.q_10
  value: 0.8567577673637627
  stderr: 0.009243900930016511
- name: gamma_q.wall_to_wall.ratio_1.q_11
  value: 0.837750429365317
  stderr: 0.01227741647336417
- name: gamma_q.wall_to_wall.ratio_1.q_12
  value: 0.847065576577726
  stderr: 0.009244742398837475
- name: gamma_q.wall_to_wall.ratio_1.q_13
  value: 0.8599217498607
  stderr: 0.009046363086031666
- name: gamma_q.wall_to_wall.ratio_1.q_14
  value: 0.8738830735372255
  stderr: 0.011413033204803184
- name: gamma_q.wall_to_wall.ratio_1.q_15
  value: 0.8695892142194548
  stderr: 0.009660265220938814
- name: gamma_q.wall_to_wall.ratio_1.q_16
  value: 0.892574353715567
  stderr: 0.00842134397145349
- name: gamma_q.wall_to_wall.ratio_1.q_17
  value: 0.870700498754205
  stderr: 0.012108409765123836
- name: gamma_q.wall_to_wall.ratio_1.q_18
  value: 0.8669119073510222
  stderr: 0.0071754519075786834
- name: gamma_q.wall_to_wall.ratio_1.q_19
  value: 0.8966950404535872
  stderr: 0.010943906171059078
- name: gamma_q.wall_to_wall.ratio_1.q_20
  value: 0.8805935134498986
  stderr: 0.010856561685639709
- name: gamma_q.wall_to_wall.ratio_1.q_21
  value: 0.8766148297001549
  stderr: 0.009310318446188744
- name: gamma_q.wall_to_wall.ratio_1.q_22
  value: 0.8859315878398115
  stderr: 0.00770916560148441
- name: gamma_q.wall_to_wall.ratio_1.q_23
  value: 0.8774090449552396
  stderr: 0.011222858607057844
- name: gamma_q.wall_to_wall.ratio_1.q_24
  value: 0.8709709036641092
  stderr: 0.00964928200006664
- name: gamma_q.wall_to_wall.ratio_1.q_25
  value: 0.8743211533138335
  stderr: 0.011393837363179227
- name: gamma_q.wall_to_wall.ratio_1.q_26
  value: 0.8818548580224894
  stderr: 0.012847315908285318
- name: gamma_q.wall_to_wall.ratio_1.q_27
  value: 0.8914774679462766
  stderr: 0.010968692844666164
- name: gamma_q.wall_to_wall.ratio_1.q_28
  value: 0.8725649255968698
  stderr: 0.011213197719438937
- name: gamma_q.wall_to_wall.ratio_1.q_29
  value: 0.8861600471463501
  stderr: 0.006941756685820198
- name: gamma_q.wall_to_wall.ratio_1.q_30
  value: 0.8763777791346293
  stderr: 0.011030545730789461
- name: gamma_q.wall_to_wall.ratio_1.q_31
  value: 0.8928942367156043
  stderr: 0.011735134402632852
- name: gamma_q.wall_to_wall.ratio_1.q_32
  value: 0.8853773875073581
  stderr: 0.010782290944401215
- name: gamma_q.wall_to_wall.ratio_1.q_33
  value: 0.8787876157420907
  stderr: 0.01031133676376737
- name: gamma_q.wall_to_wall.ratio_1.q_34
  value: 0.8854464471436994
  stderr: 0.008900066871570439
- name: gamma_q.wall_to_wall.ratio_1.q_35
  value: 0.8891682043495472
  stderr: 0.01254904151606391
- name: gamma_q.wall_to_wall.ratio_1.q_36
  value: 0.8807177481379561
  stderr: 0.013235163867554566
- name: gamma_q.wall_to_wall.ratio_1.q_37
  value: 0.8988498640919909
  stderr: 0.013732024433825868
- name: gamma_q.wall_to_wall.ratio_1.q_38
  value: 0.9017607975448161
  stderr: 0.011420376434348114
- name: gamma_q.wall_to_wall.ratio_1.q_39
  value: 0.8842427019864033
  stderr: 0.014886001979717626
- name: gamma_q.wall_to_wall.ratio_1.q_40
  value: 0.8837848843285232
  stderr: 0.012423779337822247
- name: gamma_q.wall_to_wall.ratio_1.q_41
  value: 0.8864431556148021
  stderr: 0.011568519478089366
- name: gamma_q.wall_to_wall.ratio_1.q_42
  value: 0.8505575310147357
  stderr: 0.009025972117402374
- name: gamma_q.wall_to_wall.ratio_1.q_43
  value: 0.879224008894535
  stderr: 0.014410391216519717
- name: gamma_q.wall_to_wall.ratio_1.q_44
  value: 0.8925425798288521
  stderr: 0.011145259145128041
- name: gamma_q.wall_to_wall.ratio_1.q_45
  value: 0.8888198340811285
  stderr: 0.014580530914375535
- name: gamma_q.wall_to_wall.ratio_1.q_46
  value: 0.8664001209788438
  stderr: 0.013643383311061826
- name: gamma_q.wall_to_wall.ratio_1.q_47
  value: 0.8826329274095475
  stderr: 0.010295960401962184
- name: gamma_q.wall_to_wall.ratio_1.q_48
  value: 0.893651279275818
  stderr: 0.01158702220995677
- name: gamma_q.wall_to_wall.ratio_1.q_49
  value: 0.8619356337689291
  stderr: 0.013021671326979092
- name: gamma_q.wall_to_wall.ratio_1.q_50
  value: 0.8880066465298573
  stderr: 0.01217791206543208
- name: gamma_q.wall_to_wall.ratio_1.q_51
  value: 0.9040859116808142
  stderr: 0.010805159820168187
- name: gamma_q.wall_to_wall.ratio_1.q_52
  value: 0.8758082888620518
  stderr: 0.010026530148124607
- name: gamma_q.wall_to_wall.ratio_1.q_53
  value: 0.8821231785540782
  stderr: 0.013413692831093482
- name: gamma_q.wall_to_wall.ratio_1.q_54
  value: 0.884294319961151
  stderr: 0.014957622665608312
- name: gamma_q.wall_to_wall.ratio_1.q_55
  value: 0.8996755244323169
  stderr: 0.014204413881316888
- name: gamma_q.wall_to_wall.ratio_1.q_56
  value: 0.8818631368802878
  stderr: 0.01779397705213895
- name: gamma_q.wall_to_wall.ratio_1.q_57
  value: 0.8919692623120088
  stderr: 0.016051925304547084
- name: gamma_q.wall_to_wall.ratio_1.q_58
  value: 0.8747533115749689
  stderr: 0.013924067385197922
- name: gamma_q.wall_to_wall.ratio_1.q_59
  value: 0.9012138275269147
  stderr: 0.01616687700984909
- name: gamma_q.wall_to_wall.ratio_1.q_60_plus
  value: 0.8791731423184109
  stderr: 0.0029671345653337383
- name: plateau_energy_a.ratio_5
  value: 1.1831999190758151
  stderr: 0.004962494496939162
- name: plateau_energy_b.ratio_5
  value: 1.4078963785500604
  stderr: 0.005471387784195476
- name: plateau_gamma.ratio_5
  value: 0.8404027008680485
  stderr: 0.0023822986164574096
  headline: true
- name: stationarity_z.plateau_gamma.ratio_5
  value: 0.43741095296142973
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_5
  value: 0.353280712456171
  stderr: 1.0
- name: gamma_q0.ratio_5
  value: 0.19816572351675704
  stderr: 0.0009457210597197876
  headline: true
- name: gamma_q0_exact.ratio_5
  value: 0.2
  stderr: 0.0
- name: emission_energy_over_heating.a.ratio_5
  value: 2.0029369832511685
  stderr: 0.0026809816560847155
- name: wall_power.a.ratio_5
  value: -0.10620860986764696
  stderr: 0.020046599299667987
- name: emission_energy_over_heating.b.ratio_5
  value: 1.9945956192065109
  stderr: 0.0074475437342565575
- name: wall_power.b.ratio_5
  value: 9.498422969189523
  stderr: 0.05987243213846106
- name: emission_energy_over_heating_exact.ratio_5
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_5
  value: 0.8329330796065477
  stderr: 0.0035185967419316213
  headline: true
- name: wall_to_wall_minus_all.ratio_5
  value: -0.007446153612970276
  stderr: 0.00209152204486685
  headline: true
- name: gamma_q_window_minus_plateau.ratio_5.q_0_1
  value: -0.5950803271487262
  stderr: 0.0027507722308687302
- name: gamma_q_window_minus_plateau.ratio_5.q_2_4
  value: -0.2648317803163841
  stderr: 0.00373739899433239
- name: gamma_q_window_minus_plateau.ratio_5.q_5_9
  value: -0.028939049069167444
  stderr: 0.0028658763224913278
- name: gamma_q_window_minus_plateau.ratio_5.q_10_14
  value: -0.00046689616360306996
  stderr: 0.004706983749956405
- name: gamma_q_window_minus_plateau.ratio_5.q_15_19
  value: -0.004701130952997068
  stderr: 0.004947722423080053
- name: gamma_q_window_minus_plateau.ratio_5.q_41_59
  value: -0.006404829634790832
  stderr: 0.0029375531259625783
- name: gamma_q.all.ratio_5.q_0
  value: 0.19816572351675704
  stderr: 0.0009457210597197876
- name: gamma_q.all.ratio_5.q_1
  value: 0.3230522271673206
  stderr: 0.0020425219096352467
- name: gamma_q.all.ratio_5.q_2
  value: 0.47264222615168616
  stderr: 0.0025017057948242714
- name: gamma_q.all.ratio_5.q_3
  value: 0.6114930757464082
  stderr: 0.004356505468585417
- name: gamma_q.all.ratio_5.q_4
  value: 0.703258064518004
  stderr: 0.005088520519811856
- name: gamma_q.all.ratio_5.q_5
  value: 0.7723118046029713
  stderr: 0.0041924948273928545
- name: gamma_q.all.ratio_5.q_6
  value: 0.8044476036691893
  stderr: 0.004893350329140492
- name: gamma_q.all.ratio_5.q_7
  value: 0.8263996700150636
  stderr: 0.006170775399534311
- name: gamma_q.all.ratio_5.q_8
  value: 0.832996196624842
  stderr: 0.004630452368216149
- name: gamma_q.all.ratio_5.q_9
  value: 0.830280594929178
  stderr: 0.004208017443777037
- name: gamma_q.all.ratio_5.q_10
  value: 0.8331088317279182
  stderr: 0.006690672096912698
- name: gamma_q.all.ratio_5.q_11
  value: 0.831516623860075
  stderr: 0.007415374557127298
- name: gamma_q.all.ratio_5.q_12
  value: 0.842146338809221
  stderr: 0.004641634306564465
- name: gamma_q.all.ratio_5.q_13
  value: 0.8456264374724498
  stderr: 0.005146024519436106
- name: gamma_q.all.ratio_5.q_14
  value: 0.8487934783389348
  stderr: 0.0074099043673462915
- name: gamma_q.all.ratio_5.q_15
  value: 0.8347658418223787
  stderr: 0.008453333415056332
- name: gamma_q.all.ratio_5.q_16
  value: 0.835392641931491
  stderr: 0.0070642807846280535
- name: gamma_q.all.ratio_5.q_17
  value: 0.8435186002929685
  stderr: 0.004821198559645113
- name: gamma_q.all.ratio_5.q_18
  value: 0.8449886110985373
  stderr: 0.006636177904833123
- name: gamma_q.all.ratio_5.q_19
  value: 0.8192938061574423
  stderr: 0.0075314716115341485
- name: gamma_q.all.ratio_5.q_20
  value: 0.8273111794570196
  stderr: 0.0054962562509623565
- name: gamma_q.all.ratio_5.q_21
  value: 0.827398844275972
  stderr: 0.007476314804842158
- name: gamma_q.all.ratio_5.q_22
  value: 0.8311628906606149
  stderr: 0.007092410954316137
- name: gamma_q.all.ratio_5.q_23
  value: 0.8305961290164914
  stderr: 0.008269789764499711
- name: gamma_q.all.ratio_5.q_24
  value: 0.8399231499424519
  stderr: 0.007214949044971837
- name: gamma_q.all.ratio_5.q_25
  value: 0.8374063894197974
  stderr: 0.009772372049730962
- name: gamma_q.all.ratio_5.q_26
  value: 0.8465214184074964
  stderr: 0.0070676726155281784
- name: gamma_q.all.ratio_5.q_27
  value: 0.8429844826278461
  stderr: 0.005683064820777358
- name: gamma_q.all.ratio_5.q_28
  value: 0.8342296344317686
  stderr: 0.006521813968903215
- name: gamma_q.all.ratio_5.q_29
  value: 0.8513916279936646
  stderr: 0.007891670268733289
- name: gamma_q.all.ratio_5.q_30
  value: 0.8461008884481712
  stderr: 0.009675510015037745
- name: gamma_q.all.ratio_5.q_31
  value: 0.8421384607523913
  stderr: 0.006631958173323945
- name: gamma_q.all.ratio_5.q_32
  value: 0.8545050170006266
  stderr: 0.00788175253671542
- name: gamma_q.all.ratio_5.q_33
  value: 0.8418560665963758
  stderr: 0.008926485312834164
- name: gamma_q.all.ratio_5.q_34
  value: 0.8534486864532007
  stderr: 0.007687228458084292
- name: gamma_q.all.ratio_5.q_35
  value: 0.8477680200559191
  stderr: 0.008595985853845647
- name: gamma_q.all.ratio_5.q_36
  value: 0.8504532205255898
  stderr: 0.007730617011428919
- name: gamma_q.all.ratio_5.q_37
  value: 0.8268890833605128
  stderr: 0.011337253742700823
- name: gamma_q.all.ratio_5.q_38
  value: 0.8446778015731864
  stderr: 0.010206047647160522
- name: gamma_q.all.ratio_5.q_39
  value: 0.8425452928142017
  stderr: 0.008360382640745612
- name: gamma_q.all.ratio_5.q_40
  value: 0.8415055698797501
  stderr: 0.008493177581791623
- name: gamma_q.all.ratio_5.q_41
  value: 0.8437306491672054
  stderr: 0.008745041063053976
- name: gamma_q.all.ratio_5.q_42
  value: 0.8463981109280269
  stderr: 0.01206990337989202
- name: gamma_q.all.ratio_5.q_43
  value: 0.8390422445342897
  stderr: 0.008285731364548144
- name: gamma_q.all.ratio_5.q_44
  value: 0.8382805880864425
  stderr: 0.010278127206932667
- name: gamma_q.all.ratio_5.q_45
  value: 0.8303281709478988
  stderr: 0.012112504101389915
- name: gamma_q.all.ratio_5.q_46
  value: 0.835198585669104
  stderr: 0.011408379017168617
- name: gamma_q.all.ratio_5.q_47
  value: 0.8180353607422785
  stderr: 0.00895272240751052
- name: gamma_q.all.ratio_5.q_48
  value: 0.8239895989421382
  stderr: 0.013321997844539107
- name: gamma_q.all.ratio_5.q_49
  value: 0.8312793392662325
  stderr: 0.007904245306881845
- name: gamma_q.all.ratio_5.q_50
  value: 0.8583530180528585
  stderr: 0.010490044466871197
- name: gamma_q.all.ratio_5.q_51
  value: 0.8416576555198558
  stderr: 0.008678383919590048
- name: gamma_q.all.ratio_5.q_52
  value: 0.8380016104980798
  stderr: 0.007886190855893694
- name: gamma_q.all.ratio_5.q_53
  value: 0.8528116133979723
  stderr: 0.010956937005753365
- name: gamma_q.all.ratio_5.q_54
  value: 0.8340708161762241
  stderr: 0.00855131831494162
- name: gamma_q.all.ratio_5.q_55
  value: 0.8273738205029088
  stderr: 0.011725214016177096
- name: gamma_q.all.ratio_5.q_56
  value: 0.8215712362397993
  stderr: 0.008659029208880733
- name: gamma_q.all.ratio_5.q_57
  value: 0.8236956009745425
  stderr: 0.013607991614115756
- name: gamma_q.all.ratio_5.q_58
  value: 0.8256109975238718
  stderr: 0.010309979913401225
- name: gamma_q.all.ratio_5.q_59
  value: 0.8088503016619336
  stderr: 0.012573084838187346
- name: gamma_q.all.ratio_5.q_60_plus
  value: 0.8387951354863323
  stderr: 0.002579746336298463
- name: gamma_q.wall_to_wall.ratio_5.q_0
  value: 0.18833968289274317
  stderr: 0.001798332511234718
- name: gamma_q.wall_to_wall.ratio_5.q_1
  value: 0.2848047914956176
  stderr: 0.0025816393199574036
- name: gamma_q.wall_to_wall.ratio_5.q_2
  value: 0.4050097494309643
  stderr: 0.004994296583764694
- name: gamma_q.wall_to_wall.ratio_5.q_3
  value: 0.5315065644938308
  stderr: 0.006138960546953836
- name: gamma_q.wall_to_wall.ratio_5.q_4
  value: 0.6269744993727608
  stderr: 0.008771865099461668
- name: gamma_q.wall_to_wall.ratio_5.q_5
  value: 0.726604724957062
  stderr: 0.010106237062726077
- name: gamma_q.wall_to_wall.ratio_5.q_6
  value: 0.7611623010181069
  stderr: 0.009209505835948054
- name: gamma_q.wall_to_wall.ratio_5.q_7
  value: 0.7964810001546709
  stderr: 0.010589195070744474
- name: gamma_q.wall_to_wall.ratio_5.q_8
  value: 0.798904793561926
  stderr: 0.008564088451253313
- name: gamma_q.wall_to_wall.ratio_5.q_9
  value: 0.7916375443949089
  stderr: 0.009332171000558763
- name: gamma_q.wall_to_wall.ratio_5.q_10
  value: 0.8022172018769589
  stderr: 0.00889960383810477
- name: gamma_q.wall_to_wall.ratio_5.q_11
  value: 0.8083577355250208
  stderr: 0.012167587994326465
- name: gamma_q.wall_to_wall.ratio_5.q_12
  value: 0.8058932258730506
  stderr: 0.006766009519657145
- name: gamma_q.wall_to_wall.ratio_5.q_13
  value: 0.8297236996502714
  stderr: 0.00913108525238568
- name: gamma_q.wall_to_wall.ratio_5.q_14
  value: 0.817688343312745
  stderr: 0.016090443337134712
- name: gamma_q.wall_to_wall.ratio_5.q_15
  value: 0.8065581269091538
  stderr: 0.011478583893083759
- name: gamma_q.wall_to_wall.ratio_5.q_16
  value: 0.8354968550865571
  stderr: 0.01219098811587132
- name: gamma_q.wall_to_wall.ratio_5.q_17
  value: 0.8085257862957
  stderr: 0.009205131102698563
- name: gamma_q.wall_to_wall.ratio_5.q_18
  value: 0.8301285657301997
  stderr: 0.010712709949920332
- name: gamma_q.wall_to_wall.ratio_5.q_19
  value: 0.8015045751626791
  stderr: 0.012098462749898961
- name: gamma_q.wall_to_wall.ratio_5.q_20
  value: 0.822814926638677
  stderr: 0.009988742781526904
- name: gamma_q.wall_to_wall.ratio_5.q_21
  value: 0.8046243466210988
  stderr: 0.012563980451953208
- name: gamma_q.wall_to_wall.ratio_5.q_22
  value: 0.8144852044096075
  stderr: 0.011584032243062528
- name: gamma_q.wall_to_wall.ratio_5.q_23
  value: 0.8323320059802087
  stderr: 0.012518895828367276
- name: gamma_q.wall_to_wall.ratio_5.q_24
  value: 0.8324956937355431
  stderr: 0.008668130004364475
- name: gamma_q.wall_to_wall.ratio_5.q_25
  value: 0.8284531223863414
  stderr: 0.013716820498072194
- name: gamma_q.wall_to_wall.ratio_5.q_26
  value: 0.8426906601691109
  stderr: 0.012643808181675882
- name: gamma_q.wall_to_wall.ratio_5.q_27
  value: 0.8329390365799334
  stderr: 0.01248351309841168
- name: gamma_q.wall_to_wall.ratio_5.q_28
  value: 0.8211240239461771
  stderr: 0.008619107390830261
- name: gamma_q.wall_to_wall.ratio_5.q_29
  value: 0.8443764968030277
  stderr: 0.016375112381297352
- name: gamma_q.wall_to_wall.ratio_5.q_30
  value: 0.850650570344927
  stderr: 0.013496269704668041
- name: gamma_q.wall_to_wall.ratio_5.q_31
  value: 0.8463694404896761
  stderr: 0.011164417420484123
- name: gamma_q.wall_to_wall.ratio_5.q_32
  value: 0.8420534766669734
  stderr: 0.01436395447198854
- name: gamma_q.wall_to_wall.ratio_5.q_33
  value: 0.8308725007210621
  stderr: 0.010081024705412606
- name: gamma_q.wall_to_wall.ratio_5.q_34
  value: 0.842848362446761
  stderr: 0.012318999217782248
- name: gamma_q.wall_to_wall.ratio_5.q_35
  value: 0.8527746706737691
  stderr: 0.009366598838427885
- name: gamma_q.wall_to_wall.ratio_5.q_36
  value: 0.8298395746034168
  stderr: 0.013109050126327581
- name: gamma_q.wall_to_wall.ratio_5.q_37
  value: 0.818911799955184
  stderr: 0.0118821323605928
- name: gamma_q.wall_to_wall.ratio_5.q_38
  value: 0.8322891455368372
  stderr: 0.01336301246737432
- name: gamma_q.wall_to_wall.ratio_5.q_39
  value: 0.8477829398570522
  stderr: 0.01201600191769628
- name: gamma_q.wall_to_wall.ratio_5.q_40
  value: 0.8330357450264744
  stderr: 0.015225831826110658
- name: gamma_q.wall_to_wall.ratio_5.q_41
  value: 0.8422344710419719
  stderr: 0.014901611179355765
- name: gamma_q.wall_to_wall.ratio_5.q_42
  value: 0.8539497767538609
  stderr: 0.020175134039311073
- name: gamma_q.wall_to_wall.ratio_5.q_43
  value: 0.8427477190773214
  stderr: 0.012375689135396823
- name: gamma_q.wall_to_wall.ratio_5.q_44
  value: 0.8603406160236017
  stderr: 0.019684314121669395
- name: gamma_q.wall_to_wall.ratio_5.q_45
  value: 0.8325903517394109
  stderr: 0.012071351335478531
- name: gamma_q.wall_to_wall.ratio_5.q_46
  value: 0.8209425232003602
  stderr: 0.013501754562287577
- name: gamma_q.wall_to_wall.ratio_5.q_47
  value: 0.8180444825566404
  stderr: 0.01603042322161812
- name: gamma_q.wall_to_wall.ratio_5.q_48
  value: 0.823238111440209
  stderr: 0.01776931201871602
- name: gamma_q.wall_to_wall.ratio_5.q_49
  value: 0.8382778865283294
  stderr: 0.013119830831910363
- name: gamma_q.wall_to_wall.ratio_5.q_50
  value: 0.8509914077087652
  stderr: 0.012701695412360353
- name: gamma_q.wall_to_wall.ratio_5.q_51
  value: 0.853563813765077
  stderr: 0.016383438391913058
- name: gamma_q.wall_to_wall.ratio_5.q_52
  value: 0.8275569272071943
  stderr: 0.01453023091465131
- name: gamma_q.wall_to_wall.ratio_5.q_53
  value: 0.8460797116286596
  stderr: 0.01457495559756583
- name: gamma_q.wall_to_wall.ratio_5.q_54
  value: 0.8362928366790928
  stderr: 0.01444487421354633
- name: gamma_q.wall_to_wall.ratio_5.q_55
  value: 0.8425203321629848
  stderr: 0.014303581780838888
- name: gamma_q.wall_to_wall.ratio_5.q_56
  value: 0.8174454055371063
  stderr: 0.01538765872055986
- name: gamma_q.wall_to_wall.ratio_5.q_57
  value: 0.836082414272765
  stderr: 0.015254457352234177
- name: gamma_q.wall_to_wall.ratio_5.q_58
  value: 0.8324922951553748
  stderr: 0.013645033842770039
- name: gamma_q.wall_to_wall.ratio_5.q_59
  value: 0.8001451473385028
  stderr: 0.017050752366624056
- name: gamma_q.wall_to_wall.ratio_5.q_60_plus
  value: 0.8386210047813109
  stderr: 0.003074556031220197
- name: plateau_energy_a.ratio_25
  value: 4.847562995633919
  stderr: 0.014997098081828171
- name: plateau_energy_b.ratio_25
  value: 6.18249126615025
  stderr: 0.02507749857796621
- name: plateau_gamma.ratio_25
  value: 0.7840792306775758
  stderr: 0.0028110161505909264
  headline: true
- name: stationarity_z.plateau_gamma.ratio_25
  value: -0.2733243769354287
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_25
  value: -1.1438471424884966
  stderr: 1.0
- name: gamma_q0.ratio_25
  value: 0.045596273542133754
  stderr: 0.00019142504347681742
  headline: true
- name: emission_energy_over_heating.a.ratio_25
  value: 1.9978129707327803
  stderr: 0.00191322383793098
- name: wall_power.a.ratio_25
  value: -40.488430535874485
  stderr: 0.17299959861770756
- name: emission_energy_over_heating.b.ratio_25
  value: 1.9986550755500514
  stderr: 0.004258845321779053
- name: wall_power.b.ratio_25
  value: 111.77087947506062
  stderr: 0.42478142784038575
- name: emission_energy_over_heating_exact.ratio_25
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_25
  value: 0.7841316815794508
  stderr: 0.00307194647810752
  headline: true
- name: wall_to_wall_minus_all.ratio_25
  value: 0.00002382900186228415
  stderr: 0.0023942413737973265
  headline: true
- name: gamma_q_window_minus_plateau.ratio_25.q_0_1
  value: -0.7058264957051164
  stderr: 0.0027813459248441394
- name: gamma_q_window_minus_plateau.ratio_25.q_2_4
  value: -0.3902687756674887
  stderr: 0.003365314307735939
- name: gamma_q_window_minus_plateau.ratio_25.q_5_9
  value: -0.0796608232961038
  stderr: 0.003478497791604121
- name: gamma_q_window_minus_plateau.ratio_25.q_10_14
  value: -0.023733092332175132
  stderr: 0.00415603913884595
- name: gamma_q_window_minus_plateau.ratio_25.q_15_19
  value: -0.01785990804264459
  stderr: 0.004852920880633782
- name: gamma_q_window_minus_plateau.ratio_25.q_41_59
  value: 0.004900781631482665
  stderr: 0.004198373308976109
- name: gamma_q.all.ratio_25.q_0
  value: 0.045596273542133754
  stderr: 0.00019142504347681742
- name: gamma_q.all.ratio_25.q_1
  value: 0.14498558442124587
  stderr: 0.0012134331954484013
- name: gamma_q.all.ratio_25.q_2
  value: 0.284661167165526
  stderr: 0.0017449564381028565
- name: gamma_q.all.ratio_25.q_3
  value: 0.430824621926489
  stderr: 0.0032091042501723485
- name: gamma_q.all.ratio_25.q_4
  value: 0.5543834593082523
  stderr: 0.004411040948980819
- name: gamma_q.all.ratio_25.q_5
  value: 0.6450492363099489
  stderr: 0.00520105316668131
- name: gamma_q.all.ratio_25.q_6
  value: 0.6941701682755986
  stderr: 0.004812325232321534
- name: gamma_q.all.ratio_25.q_7
  value: 0.7205008977173448
  stderr: 0.005737473633398655
- name: gamma_q.all.ratio_25.q_8
  value: 0.7286618104417731
  stderr: 0.006010838838194158
- name: gamma_q.all.ratio_25.q_9
  value: 0.7545148284135123
  stderr: 0.005517367246542052
- name: gamma_q.all.ratio_25.q_10
  value: 0.754603073197592
  stderr: 0.0062456700825273765
- name: gamma_q.all.ratio_25.q_11
  value: 0.762545825807563
  stderr: 0.004979634373588768
- name: gamma_q.all.ratio_25.q_12
  value: 0.7540972210028843
  stderr: 0.00510008584418949
- name: gamma_q.all.ratio_25.q_13
  value: 0.7567950741717434
  stderr: 0.005770103337985644
- name: gamma_q.all.ratio_25.q_14
  value: 0.7750681519661758
  stderr: 0.008739877158656643
- name: gamma_q.all.ratio_25.q_15
  value: 0.7610548478777692
  stderr: 0.006414355766058081
- name: gamma_q.all.ratio_25.q_16
  value: 0.7693547783034219
  stderr: 0.006900944374901202
- name: gamma_q.all.ratio_25.q_17
  value: 0.7590376547111614
  stderr: 0.008702865608651121
- name: gamma_q.all.ratio_25.q_18
  value: 0.7656846782673031
  stderr: 0.00901923579380867
- name: gamma_q.all.ratio_25.q_19
  value: 0.7772322802063732
  stderr: 0.007488124366776661
- name: gamma_q.all.ratio_25.q_20
  value: 0.7685019187304039
  stderr: 0.008120474433515452
- name: gamma_q.all.ratio_25.q_21
  value: 0.7700191014660621
  stderr: 0.009030625017240985
- name: gamma_q.all.ratio_25.q_22
  value: 0.7742369842180874
  stderr: 0.006205722489782526
- name: gamma_q.all.ratio_25.q_23
  value: 0.7904920294832743
  stderr: 0.007100157200405912
- name: gamma_q.all.ratio_25.q_24
  value: 0.791477572057396
  stderr: 0.006832884292726436
- name: gamma_q.all.ratio_25.q_25
  value: 0.7867064428738618
  stderr: 0.009948410728099346
- name: gamma_q.all.ratio_25.q_26
  value: 0.7826168322099348
  stderr: 0.00746265361240482
- name: gamma_q.all.ratio_25.q_27
  value: 0.783386321805142
  stderr: 0.00815761841425524
- name: gamma_q.all.ratio_25.q_28
  value: 0.7896057206557876
  stderr: 0.008070856593401152
- name: gamma_q.all.ratio_25.q_29
  value: 0.7866869233426138
  stderr: 0.009557711012756627
- name: gamma_q.all.ratio_25.q_30
  value: 0.7896939336508492
  stderr: 0.009353139882104013
- name: gamma_q.all.ratio_25.q_31
  value: 0.776382143953274
  stderr: 0.010116353783579501
- name: gamma_q.all.ratio_25.q_32
  value: 0.8009472100463592
  stderr: 0.007921422638638752
- name: gamma_q.all.ratio_25.q_33
  value: 0.7762442933780591
  stderr: 0.009009220939713526
- name: gamma_q.all.ratio_25.q_34
  value: 0.7901821799326861
  stderr: 0.009582549911540105
- name: gamma_q.all.ratio_25.q_35
  value: 0.7940541339197857
  stderr: 0.011706594081359037
- name: gamma_q.all.ratio_25.q_36
  value: 0.7841363138137138
  stderr: 0.008182667140297082
- name: gamma_q.all.ratio_25.q_37
  value: 0.7838327004869574
  stderr: 0.008113997731296146
- name: gamma_q.all.ratio_25.q_38
  value: 0.784828945435788
  stderr: 0.011223670463683751
- name: gamma_q.all.ratio_25.q_39
  value: 0.7751399848773702
  stderr: 0.0077435650391679735
- name: gamma_q.all.ratio_25.q_40
  value: 0.7997983410940686
  stderr: 0.013211581605125138
- name: gamma_q.all.ratio_25.q_41
  value: 0.7730965798195513
  stderr: 0.01019480343652843
- name: gamma_q.all.ratio_25.q_42
  value: 0.7916196447176719
  stderr: 0.00957119884611992
- name: gamma_q.all.ratio_25.q_43
  value: 0.7794310902555212
  stderr: 0.010656268058141953
- name: gamma_q.all.ratio_25.q_44
  value: 0.7986303863001236
  stderr: 0.008201441380983922
- name: gamma_q.all.ratio_25.q_45
  value: 0.7864339392154573
  stderr: 0.010201018627071642
- name: gamma_q.all.ratio_25.q_46
  value: 0.7863676223419728
  stderr: 0.010120003606321393
- name: gamma_q.all.ratio_25.q_47
  value: 0.8047775591109769
  stderr: 0.009115041083371394
- name: gamma_q.all.ratio_25.q_48
  value: 0.793976289834228
  stderr: 0.010125060445259165
- name: gamma_q.all.ratio_25.q_49
  value: 0.79586089787846
  stderr: 0.013201857223372792
- name: gamma_q.all.ratio_25.q_50
  value: 0.8061232435669506
  stderr: 0.00973570617910138
- name: gamma_q.all.ratio_25.q_51
  value: 0.8016197817265626
  stderr: 0.012323241402694078
- name: gamma_q.all.ratio_25.q_52
  value: 0.7931025429525659
  stderr: 0.01127856753245762
- name: gamma_q.all.ratio_25.q_53
  value: 0.7880200902905822
  stderr: 0.013809435469836838
- name: gamma_q.all.ratio_25.q_54
  value: 0.7914370438115885
  stderr: 0.01093832865121528
- name: gamma_q.all.ratio_25.q_55
  value: 0.7814456632431107
  stderr: 0.010760940089478076
- name: gamma_q.all.ratio_25.q_56
  value: 0.7917908300622655
  stderr: 0.012482378511706686
- name: gamma_q.all.ratio_25.q_57
  value: 0.7748209957644557
  stderr: 0.010895954217013172
- name: gamma_q.all.ratio_25.q_58
  value: 0.7743403146427799
  stderr: 0.01423172004359268
- name: gamma_q.all.ratio_25.q_59
  value: 0.774848355312161
  stderr: 0.014383859787297384
- name: gamma_q.all.ratio_25.q_60_plus
  value: 0.7875234444073053
  stderr: 0.0030952589483222246
- name: gamma_q.wall_to_wall.ratio_25.q_0
  value: 0.04588186039218476
  stderr: 0.00032321280950517976
- name: gamma_q.wall_to_wall.ratio_25.q_1
  value: 0.13040078942628358
  stderr: 0.002288602319564141
- name: gamma_q.wall_to_wall.ratio_25.q_2
  value: 0.2616286760762467
  stderr: 0.004108727445821757
- name: gamma_q.wall_to_wall.ratio_25.q_3
  value: 0.3954024083958445
  stderr: 0.005547907321357965
- name: gamma_q.wall_to_wall.ratio_25.q_4
  value: 0.5192265416800401
  stderr: 0.010197841729917561
- name: gamma_q.wall_to_wall.ratio_25.q_5
  value: 0.6198493367612025
  stderr: 0.011448506104652765
- name: gamma_q.wall_to_wall.ratio_25.q_6
  value: 0.6684005045274638
  stderr: 0.009174338436256434
- name: gamma_q.wall_to_wall.ratio_25.q_7
  value: 0.6999958720314917
  stderr: 0.010781431662453114
- name: gamma_q.wall_to_wall.ratio_25.q_8
  value: 0.7126560844037233
  stderr: 0.009541906496982024
- name: gamma_q.wall_to_wall.ratio_25.q_9
  value: 0.7460718603144505
  stderr: 0.012346234083369968
- name: gamma_q.wall_to_wall.ratio_25.q_10
  value: 0.7501111395537929
  stderr: 0.010020494834548265
- name: gamma_q.wall_to_wall.ratio_25.q_11
  value: 0.7596743599038344
  stderr: 0.011627666419778977
- name: gamma_q.wall_to_wall.ratio_25.q_12
  value: 0.744120089738347
  stderr: 0.01179415270527849
- name: gamma_q.wall_to_wall.ratio_25.q_13
  value: 0.75341721781337
  stderr: 0.011079185170922398
- name: gamma_q.wall_to_wall.ratio_25.q_14
  value: 0.7733875755685061
  stderr: 0.011310354360419429
- name: gamma_q.wall_to_wall.ratio_25.q_15
  value: 0.758963212756316
  stderr: 0.008900137932950736
- name: gamma_q.wall_to_wall.ratio_25.q_16
  value: 0.7581399357403177
  stderr: 0.012343571208689307
- name: gamma_q.wall_to_wall.ratio_25.q_17
  value: 0.7547293063962843
  stderr: 0.010261952366896334
- name: gamma_q.wall_to_wall.ratio_25.q_18
  value: 0.7606304807261137
  stderr: 0.008155831915210517
- name: gamma_q.wall_to_wall.ratio_25.q_19
  value: 0.7807776029117098
  stderr: 0.009603313594477352
- name: gamma_q.wall_to_wall.ratio_25.q_20
  value: 0.7661074748960076
  stderr: 0.008723322435684739
- name: gamma_q.wall_to_wall.ratio_25.q_21
  value: 0.7796954693622106
  stderr: 0.014180566957869706
- name: gamma_q.wall_to_wall.ratio_25.q_22
  value: 0.7701162518261413
  stderr: 0.00816549883835297
- name: gamma_q.wall_to_wall.ratio_25.q_23
  value: 0.7745427263175315
  stderr: 0.012970534071878998
- name: gamma_q.wall_to_wall.ratio_25.q_24
  value: 0.7818557098886849
  stderr: 0.008834289055950139
- name: gamma_q.wall_to_wall.ratio_25.q_25
  value: 0.7782812330033854
  stderr: 0.01208619789560294
- name: gamma_q.wall_to_wall.ratio_25.q_26
  value: 0.7850025659330134
  stderr: 0.009992729430291915
- name: gamma_q.wall_to_wall.ratio_25.q_27
  value: 0.7890215927036377
  stderr: 0.010934161194982018
- name: gamma_q.wall_to_wall.ratio_25.q_28
  value: 0.7863529902606602
  stderr: 0.013094623181504648
- name: gamma_q.wall_to_wall.ratio_25.q_29
  value: 0.7956995221894259
  stderr: 0.013111522958889827
- name: gamma_q.wall_to_wall.ratio_25.q_30
  value: 0.7789908555575178
  stderr: 0.016204770632790477
- name: gamma_q.wall_to_wall.ratio_25.q_31
  value: 0.7670753058272882
  stderr: 0.014542047992417775
- name: gamma_q.wall_to_wall.ratio_25.q_32
  value: 0.8092424914112518
  stderr: 0.013358529115163605
- name: gamma_q.wall_to_wall.ratio_25.q_33
  value: 0.7814681719937991
  stderr: 0.01093014473488091
- name: gamma_q.wall_to_wall.ratio_25.q_34
  value: 0.8000132873761989
  stderr: 0.0121874321916729
- name: gamma_q.wall_to_wall.ratio_25.q_35
  value: 0.7987027767176054
  stderr: 0.020811700013148665
- name: gamma_q.wall_to_wall.ratio_25.q_36
  value: 0.7901428333722968
  stderr: 0.010048998613006826
- name: gamma_q.wall_to_wall.ratio_25.q_37
  value: 0.7874844941879408
  stderr: 0.012513512767253751
- name: gamma_q.wall_to_wall.ratio_25.q_38
  value: 0.7882719211860968
  stderr: 0.014909106797332036
- name: gamma_q.wall_to_wall.ratio_25.q_39
  value: 0.7642487847237648
  stderr: 0.009086037761799911
- name: gamma_q.wall_to_wall.ratio_25.q_40
  value: 0.8133191157000821
  stderr: 0.02025182663498406
- name: gamma_q.wall_to_wall.ratio_25.q_41
  value: 0.779929322813645
  stderr: 0.012559839130598468
- name: gamma_q.wall_to_wall.ratio_25.q_42
  value: 0.7905725179566565
  stderr: 0.01358546060872618
- name: gamma_q.wall_to_wall.ratio_25.q_43
  value: 0.8002152826396547
  stderr: 0.019843958928847584
- name: gamma_q.wall_to_wall.ratio_25.q_44
  value: 0.7951753000974151
  stderr: 0.011473183099754264
- name: gamma_q.wall_to_wall.ratio_25.q_45
  value: 0.7905123565693983
  stderr: 0.016984195324982587
- name: gamma_q.wall_to_wall.ratio_25.q_46
  value: 0.7895376722124768
  stderr: 0.019642634492565064
- name: gamma_q.wall_to_wall.ratio_25.q_47
  value: 0.8161230336569038
  stderr: 0.009756536380641412
- name: gamma_q.wall_to_wall.ratio_25.q_48
  value: 0.7821045303783526
  stderr: 0.015638887406693235
- name: gamma_q.wall_to_wall.ratio_25.q_49
  value: 0.819574538276415
  stderr: 0.02038942376773826
- name: gamma_q.wall_to_wall.ratio_25.q_50
  value: 0.8037909254160674
  stderr: 0.012761418100650701
- name: gamma_q.wall_to_wall.ratio_25.q_51
  value: 0.8025831263841562
  stderr: 0.01711588450727803
- name: gamma_q.wall_to_wall.ratio_25.q_52
  value: 0.8022236290853233
  stderr: 0.01642601839941448
- name: gamma_q.wall_to_wall.ratio_25.q_53
  value: 0.78231362997097
  stderr: 0.01729846268741661
- name: gamma_q.wall_to_wall.ratio_25.q_54
  value: 0.786805047040969
  stderr: 0.012407173806996012
- name: gamma_q.wall_to_wall.ratio_25.q_55
  value: 0.7822409491367469
  stderr: 0.01604107480442323
- name: gamma_q.wall_to_wall.ratio_25.q_56
  value: 0.8102735906902332
  stderr: 0.023146422647851946
- name: gamma_q.wall_to_wall.ratio_25.q_57
  value: 0.7610749287317244
  stderr: 0.01686558907202881
- name: gamma_q.wall_to_wall.ratio_25.q_58
  value: 0.7739412809239836
  stderr: 0.02266827671294623
- name: gamma_q.wall_to_wall.ratio_25.q_59
  value: 0.783509615134484
  stderr: 0.018157449083948552
- name: gamma_q.wall_to_wall.ratio_25.q_60_plus
  value: 0.7854979361979507
  stderr: 0.003982859637488599
- name: mean_l.ratio_5.q_0_3
  value: 3.0570901144075897
  stderr: 0.005834274210547766
- name: mode_l.ratio_5.q_0_3
  value: 0.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_0_3
  value: 1.0
  stderr: 0.0
- name: mean_l.ratio_5.q_3_10
  value: 7.425719151038517
  stderr: 0.011805407405266088
- name: mode_l.ratio_5.q_3_10
  value: 3.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_3_10
  value: 10.0
  stderr: 0.0
- name: mean_l.ratio_5.q_10_20
  value: 11.127872178045223
  stderr: 0.012987621942854152
- name: mode_l.ratio_5.q_10_20
  value: 7.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_10_20
  value: 15.5
  stderr: 0.9606516343087124
- name: mean_l.ratio_5.q_20_40
  value: 14.028058893234396
  stderr: 0.020607238538302573
- name: mode_l.ratio_5.q_20_40
  value: 11.75
  stderr: 1.637273362178717
- name: fwhm_l.ratio_5.q_20_40
  value: 20.5
  stderr: 0.46875
- name: mean_l.ratio_5.q_40_100000
  value: 15.769822252522218
  stderr: 0.017874527379798326
- name: mode_l.ratio_5.q_40_100000
  value: 14.75
  stderr: 1.9213032686174247
- name: fwhm_l.ratio_5.q_40_100000
  value: 22.0
  stderr: 0.755836663902989
