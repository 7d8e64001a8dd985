target: fig3
quality: paper
seed: 2007103203
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+a1293d0dccc4.src-16a8adc5fa43871e
replicas: 16
statistics:
- name: plateau_energy_a.ratio_1
  value: 0.5359100042213644
  stderr: 0.0014005524433887472
- name: plateau_energy_b.ratio_1
  value: 0.6036104265838522
  stderr: 0.0012169763681956053
- name: plateau_gamma.ratio_1
  value: 0.8878408665906584
  stderr: 0.0019863429041340596
  headline: true
- name: stationarity_z.plateau_gamma.ratio_1
  value: -1.6396725061631523
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_1
  value: -0.6987649121637759
  stderr: 1.0
- name: gamma_q0.ratio_1
  value: 0.8509001738924914
  stderr: 0.0030993869278855453
  headline: true
- name: emission_energy_over_heating.a.ratio_1
  value: 2.001070936527295
  stderr: 0.002674509224037906
- name: wall_power.a.ratio_1
  value: 2.2031811877810115
  stderr: 0.00925154455461731
- name: emission_energy_over_heating.b.ratio_1
  value: 1.9963196704001291
  stderr: 0.0046186691896667464
- name: wall_power.b.ratio_1
  value: 0.8046716165741719
  stderr: 0.005293503764127761
- name: emission_energy_over_heating_exact.ratio_1
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_1
  value: 0.8778892357097232
  stderr: 0.004165140799796299
  headline: true
- name: wall_to_wall_minus_all.ratio_1
  value: -0.00979637404033374
  stderr: 0.0036685321464349383
  headline: true
- name: gamma_q.all.ratio_1.q_0
  value: 0.8509001738924914
  stderr: 0.0030993869278855453
- name: gamma_q.all.ratio_1.q_1
  value: 0.8544241499540647
  stderr: 0.003905800845049417
- name: gamma_q.all.ratio_1.q_2
  value: 0.8660189259700506
  stderr: 0.004579470599399809
- name: gamma_q.all.ratio_1.q_3
  value: 0.8774297249697618
  stderr: 0.0046494289390510615
- name: gamma_q.all.ratio_1.q_4
  value: 0.8702580761917996
  stderr: 0.004732478596819432
- name: gamma_q.all.ratio_1.q_5
  value: 0.8806833739219934
  stderr: 0.00621488840454321
- name: gamma_q.all.ratio_1.q_6
  value: 0.8762142285474812
  stderr: 0.003841880555940603
- name: gamma_q.all.ratio_1.q_7
  value: 0.8769301861635103
  stderr: 0.004493289674812993
- name: gamma_q.all.ratio_1.q_8
  value: 0.8892019329628532
  stderr: 0.005635806277007844
- name: gamma_q.all.ratio_1.q_9
  value: 0.9005286578483378
  stderr: 0.005796888525246664
- name: gamma_q.all.ratio_1.q_10
  value: 0.8835189211761708
  stderr: 0.0076098465319449
- name: gamma_q.all.ratio_1.q_11
  value: 0.8995143889864076
  stderr: 0.005320973569212901
- name: gamma_q.all.ratio_1.q_12
  value: 0.8927715019870648
  stderr: 0.005995777211900623
- name: gamma_q.all.ratio_1.q_13
  value: 0.9046711846750177
  stderr: 0.006512027760095096
- name: gamma_q.all.ratio_1.q_14
  value: 0.9019448221589242
  stderr: 0.005543229264088612
- name: gamma_q.all.ratio_1.q_15
  value: 0.8766719637510281
  stderr: 0.007853089862020364
- name: gamma_q.all.ratio_1.q_16
  value: 0.9011906684216766
  stderr: 0.0045469447863915515
- name: gamma_q.all.ratio_1.q_17
  value: 0.8930907207149203
  stderr: 0.007065053453874621
- name: gamma_q.all.ratio_1.q_18
  value: 0.8945301150385003
  stderr: 0.0071926642742059605
- name: gamma_q.all.ratio_1.q_19
  value: 0.8968388790947487
  stderr: 0.007903388519890147
- name: gamma_q.all.ratio_1.q_20
  value: 0.8964610876202145
  stderr: 0.007163552341556806
- name: gamma_q.all.ratio_1.q_21
  value: 0.889412755198698
  stderr: 0.009951436601684604
- name: gamma_q.all.ratio_1.q_22
  value: 0.8829135447056224
  stderr: 0.007435340016512432
- name: gamma_q.all.ratio_1.q_23
  value: 0.8814722553889901
  stderr: 0.0073080055703771555
- name: gamma_q.all.ratio_1.q_24
  value: 0.8898204325251897
  stderr: 0.007828129464804504
- name: gamma_q.all.ratio_1.q_25
  value: 0.883895818945998
  stderr: 0.00848910507297235
- name: gamma_q.all.ratio_1.q_26
  value: 0.8776971949244204
  stderr: 0.00540930248016974
- name: gamma_q.all.ratio_1.q_27
  value: 0.8958883293693687
  stderr: 0.0077008297463006595
- name: gamma_q.all.ratio_1.q_28
  value: 0.8824659114373421
  stderr: 0.0063048768372149615
- name: gamma_q.all.ratio_1.q_29
  value: 0.894572996874566
  stderr: 0.00859239571281108
- name: gamma_q.all.ratio_1.q_30
  value: 0.8851925327581714
  stderr: 0.007125783361517591
- name: gamma_q.all.ratio_1.q_31
  value: 0.907704176931554
  stderr: 0.007545083322580381
- name: gamma_q.all.ratio_1.q_32
  value: 0.9000564256979452
  stderr: 0.006927164448098028
- name: gamma_q.all.ratio_1.q_33
  value: 0.878382740818204
  stderr: 0.008460992817369686
- name: gamma_q.all.ratio_1.q_34
  value: 0.8777937371875479
  stderr: 0.007318643925392666
- name: gamma_q.all.ratio_1.q_35
  value: 0.8896678836938661
  stderr: 0.00576162627928083
- name: gamma_q.all.ratio_1.q_36
  value: 0.892870104703459
  stderr: 0.009396337839032454
- name: gamma_q.all.ratio_1.q_37
  value: 0.8753482134162078
  stderr: 0.010961905738210858
- name: gamma_q.all.ratio_1.q_38
  value: 0.8927423158391123
  stderr: 0.007624870760484071
- name: gamma_q.all.ratio_1.q_39
  value: 0.8848482837942926
  stderr: 0.009858499775915451
- name: gamma_q.all.ratio_1.q_40
  value: 0.8789482499462703
  stderr: 0.010310738320381877
- name: gamma_q.all.ratio_1.q_41
  value: 0.8839057135404064
  stderr: 0.009169983077022043
- name: gamma_q.all.ratio_1.q_42
  value: 0.8838568920635612
  stderr: 0.00780544651134498
- name: gamma_q.all.ratio_1.q_43
  value: 0.8900114194909171
  stderr: 0.008038048635400643
- name: gamma_q.all.ratio_1.q_44
  value: 0.8881733979085856
  stderr: 0.010589938065370659
- name: gamma_q.all.ratio_1.q_45
  value: 0.8990008398561504
  stderr: 0.00794896373880496
- name: gamma_q.all.ratio_1.q_46
  value: 0.8859645318143738
  stderr: 0.009794436271508155
- name: gamma_q.all.ratio_1.q_47
  value: 0.9018426634670529
  stderr: 0.009344160239058813
- name: gamma_q.all.ratio_1.q_48
  value: 0.8869418616459374
  stderr: 0.00936636779476111
- name: gamma_q.all.ratio_1.q_49
  value: 0.890153607888764
  stderr: 0.008836267724798444
- name: gamma_q.all.ratio_1.q_50
  value: 0.8921991926688868
  stderr: 0.008482553266837629
- name: gamma_q.all.ratio_1.q_51
  value: 0.8840691120594661
  stderr: 0.01143809377991635
- name: gamma_q.all.ratio_1.q_52
  value: 0.8784386950214997
  stderr: 0.009048684904910074
- name: gamma_q.all.ratio_1.q_53
  value: 0.8972675507097618
  stderr: 0.013724366359070587
- name: gamma_q.all.ratio_1.q_54
  value: 0.8900535485655445
  stderr: 0.007339443496682714
- name: gamma_q.all.ratio_1.q_55
  value: 0.8786808429112029
  stderr: 0.014427459868270192
- name: gamma_q.all.ratio_1.q_56
  value: 0.8765737069429487
  stderr: 0.011977646912668323
- name: gamma_q.all.ratio_1.q_57
  value: 0.8892325237701283
  stderr: 0.01239371007968758
- name: gamma_q.all.ratio_1.q_58
  value: 0.8884147197365581
  stderr: 0.009246169814538758
- name: gamma_q.all.ratio_1.q_59
  value: 0.8663384531048286
  stderr: 0.012286038799030669
- name: gamma_q.all.ratio_1.q_60_plus
  value: 0.8871164222504236
  stderr: 0.0021517005036516142
- name: gamma_q.wall_to_wall.ratio_1.q_0
  value: 0.7843972545323203
  stderr: 0.008077853206630473
- name: gamma_q.wall_to_wall.ratio_1.q_1
  value: 0.7653903220263534
  stderr: 0.008119062520643835
- name: gamma_q.wall_to_wall.ratio_1.q_2
  value: 0.7562628527967119
  stderr: 0.009471270644855628
- name: gamma_q.wall_to_wall.ratio_1.q_3
  value: 0.7668091537819008
  stderr: 0.007404144309982129
- name: gamma_q.wall_to_wall.ratio_1.q_4
  value: 0.7782570701973158
  stderr: 0.008446235095669769
- name: gamma_q.wall_to_wall.ratio_1.q_5
  value: 0.7925714334724493
  stderr: 0.011393189454948351
- name: gamma_q.wall_to_wall.ratio_1.q_6
  value: 0.8067749788444822
  stderr: 0.008182521948504148
- name: gamma_q.wall_to_wall.ratio_1.q_7
  value: 0.81705817780477
  stderr: 0.01132192558047887
- name: gamma_q.wall_to_wall.ratio_1.q_8
  value: 0.8460242029651813
  stderr: 0.011990147294858138
- name: gamma_q.wall_to_wall.ratio_1.q_9
  value: 0.8566636845030227
  stderr: 0.008122004147352866
- name: gamma_q.wall_to_wall.ratio_1.q_10
  value: 0.8521519456930053
  stderr: 0.012268377076402229
- name: gamma_q.wall_to_wall.ratio_1.q_11
  value: 0.8595434664821757
  stderr: 0.009040114472057525
- name: gamma_q.wall_to_wall.ratio_1.q_12
  value: 0.8601892977982024
  stderr: 0.009095667422493046
- name: gamma_q.wall_to_wall.ratio_1.q_13
  value: 0.8659953513925741
  stderr: 0.008512761584893284
- name: gamma_q.wall_to_wall.ratio_1.q_14
  value: 0.8646296417764636
  stderr: 0.008824672687491505
- name: gamma_q.wall_to_wall.ratio_1.q_15
  value: 0.8445724341237694
  stderr: 0.010582390361043609
- name: gamma_q.wall_to_wall.ratio_1.q_16
  value: 0.8761765442974351
  stderr: 0.009278857592223536
- name: gamma_q.wall_to_wall.ratio_1.q_17
  value: 0.8679784503682907
  stderr: 0.01118699521540361
- name: gamma_q.wall_to_wall.ratio_1.q_18
  value: 0.871805314995272
  stderr: 0.010068573231816515
- name: gamma_q.wall_to_wall.ratio_1.q_19
  value: 0.8813665583329601
  stderr: 0.010567622677634269
- name: gamma_q.wall_to_wall.ratio_1.q_20
  value: 0.8771933424727615
  stderr: 0.013102846646662914
- name: gamma_q.wall_to_wall.ratio_1.q_21
  value: 0.8684206002369772
  stderr: 0.012809001879015562
- name: gamma_q.wall_to_wall.ratio_1.q_22
  value: 0.8614153986578357
  stderr: 0.013846725838894774
- name: gamma_q.wall_to_wall.ratio_1.q_23
  value: 0.8725149393808072
  stderr: 0.013276906063905443
- name: gamma_q.wall_to_wall.ratio_1.q_24
  value: 0.8831639623598112
  stderr: 0.012313890452520904
- name: gamma_q.wall_to_wall.ratio_1.q_25
  value: 0.885201195819947
  stderr: 0.01050150400888955
- name: gamma_q.wall_to_wall.ratio_1.q_26
  value: 0.8705029423809562
  stderr: 0.012093359871835681
- name: gamma_q.wall_to_wall.ratio_1.q_27
  value: 0.8804842733426012
  stderr: 0.011820752577471234
- name: gamma_q.wall_to_wall.ratio_1.q_28
  value: 0.8734959342136384
  stderr: 0.009034553494801248
- name: gamma_q.wall_to_wall.ratio_1.q_29
  value: 0.8821001718446985
  stderr: 0.006967542053084063
- name: gamma_q.wall_to_wall.ratio_1.q_30
  value: 0.8681958164830111
  stderr: 0.013472280687691976
- name: gamma_q.wall_to_wall.ratio_1.q_31
  value: 0.8941111005613005
  stderr: 0.012362844890479927
- name: gamma_q.wall_to_wall.ratio_1.q_32
  value: 0.8850550284289065
  stderr: 0.012038865462421333
- name: gamma_q.wall_to_wall.ratio_1.q_33
  value: 0.8712679841329155
  stderr: 0.011314105726637403
- name: gamma_q.wall_to_wall.ratio_1.q_34
  value: 0.879140954688286
  stderr: 0.008468752135836975
- name: gamma_q.wall_to_wall.ratio_1.q_35
  value: 0.8841998741498169
  stderr: 0.01373657706904426
- name: gamma_q.wall_to_wall.ratio_1.q_36
  value: 0.8996951933078116
  stderr: 0.011583821544716084
- name: gamma_q.wall_to_wall.ratio_1.q_37
  value: 0.8684131782295724
  stderr: 0.015080626648108579
- name: gamma_q.wall_to_wall.ratio_1.q_38
  value: 0.8762849928717871
  stderr: 0.012080557413718256
- name: gamma_q.wall_to_wall.ratio_1.q_39
  value: 0.8843823757028915
  stderr: 0.013119815693383413
- name: gamma_q.wall_to_wall.ratio_1.q_40
  value: 0.8786824842695918
  stderr: 0.010019433163057735
- name: gamma_q.wall_to_wall.ratio_1.q_41
  value: 0.8959853675730606
  stderr: 0.012408444139161224
- name: gamma_q.wall_to_wall.ratio_1.q_42
  value: 0.8834227727588115
  stderr: 0.008883816309171353
- name: gamma_q.wall_to_wall.ratio_1.q_43
  value: 0.8744833992266641
  stderr: 0.011032682055783028
- name: gamma_q.wall_to_wall.ratio_1.q_44
  value: 0.8660468726045414
  stderr: 0.015272384207921805
- name: gamma_q.wall_to_wall.ratio_1.q_45
  value: 0.8802375345385811
  stderr: 0.01117485713096462
- name: gamma_q.wall_to_wall.ratio_1.q_46
  value: 0.8801848826209268
  stderr: 0.017937505443134986
- name: gamma_q.wall_to_wall.ratio_1.q_47
  value: 0.8845567998094368
  stderr: 0.015059944727962411
- name: gamma_q.wall_to_wall.ratio_1.q_48
  value: 0.8741575544575729
  stderr: 0.014874558220138511
- name: gamma_q.wall_to_wall.ratio_1.q_49
  value: 0.8683061908654034
  stderr: 0.014972551042656396
- name: gamma_q.wall_to_wall.ratio_1.q_50
  value: 0.8884547791781431
  stderr: 0.01708523538895511
- name: gamma_q.wall_to_wall.ratio_1.q_51
  value: 0.8750621993820692
  stderr: 0.013385545557070035
- name: gamma_q.wall_to_wall.ratio_1.q_52
  value: 0.8751794619982872
  stderr: 0.013850759543895835
- name: gamma_q.wall_to_wall.ratio_1.q_53
  value: 0.8901881958937582
  stderr: 0.017808527378622614
- name: gamma_q.wall_to_wall.ratio_1.q_54
  value: 0.8768009447945625
  stderr: 0.017945962733800832
- name: gamma_q.wall_to_wall.ratio_1.q_55
  value: 0.8673813907537357
  stderr: 0.021233690131945464
- name: gamma_q.wall_to_wall.ratio_1.q_56
  value: 0.8876034512323796
  stderr: 0.014321897726569811
- name: gamma_q.wall_to_wall.ratio_1.q_57
  value: 0.8961171762902824
  stderr: 0.01778757636861102
- name: gamma_q.wall_to_wall.ratio_1.q_58
  value: 0.8916735191681765
  stderr: 0.016289382312811105
- name: gamma_q.wall_to_wall.ratio_1.q_59
  value: 0.8915731262203842
  stderr: 0.014940244528887245
- name: gamma_q.wall_to_wall.ratio_1.q_60_plus
  value: 0.8878129275958048
  stderr: 0.0031060522956814635
- name: plateau_energy_a.ratio_5
  value: 1.1822546773315215
  stderr: 0.003606816785203336
- name: plateau_energy_b.ratio_5
  value: 1.4082218353883216
  stderr: 0.005501663083097865
- name: plateau_gamma.ratio_5
  value: 0.8395372430832327
  stderr: 0.002457972018426741
  headline: true
- name: stationarity_z.plateau_gamma.ratio_5
  value: 0.4635019503529523
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_5
  value: 1.6327665143818755
  stderr: 1.0
- name: gamma_q0.ratio_5
  value: 0.19920291172767735
  stderr: 0.00113942089479306
  headline: true
- name: gamma_q0_exact.ratio_5
  value: 0.2
  stderr: 0.0
- name: emission_energy_over_heating.a.ratio_5
  value: 2.0026190613426644
  stderr: 0.0025372431059366837
- name: wall_power.a.ratio_5
  value: -0.10865479541758305
  stderr: 0.01685589809601646
- name: emission_energy_over_heating.b.ratio_5
  value: 1.9983370486508416
  stderr: 0.006226064885287939
- name: wall_power.b.ratio_5
  value: 9.466291285938082
  stderr: 0.04722524732504032
- name: emission_energy_over_heating_exact.ratio_5
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_5
  value: 0.8363540551042532
  stderr: 0.0045975288883704155
  headline: true
- name: wall_to_wall_minus_all.ratio_5
  value: -0.002981595973411244
  stderr: 0.0032828681650986704
  headline: true
- name: gamma_q.all.ratio_5.q_0
  value: 0.19920291172767735
  stderr: 0.00113942089479306
- name: gamma_q.all.ratio_5.q_1
  value: 0.3225582283228762
  stderr: 0.0018974069279662968
- name: gamma_q.all.ratio_5.q_2
  value: 0.4692887136940586
  stderr: 0.002667597807408254
- name: gamma_q.all.ratio_5.q_3
  value: 0.6005301611272899
  stderr: 0.0031523077727042327
- name: gamma_q.all.ratio_5.q_4
  value: 0.6975594115015196
  stderr: 0.00428709288346982
- name: gamma_q.all.ratio_5.q_5
  value: 0.7649085282506269
  stderr: 0.00534923239532218
- name: gamma_q.all.ratio_5.q_6
  value: 0.7992238567520863
  stderr: 0.005073834184414712
- name: gamma_q.all.ratio_5.q_7
  value: 0.8331137434109953
  stderr: 0.003174967534470296
- name: gamma_q.all.ratio_5.q_8
  value: 0.8381098735794126
  stderr: 0.005688180619484818
- name: gamma_q.all.ratio_5.q_9
  value: 0.8284955534574374
  stderr: 0.005598759238356906
- name: gamma_q.all.ratio_5.q_10
  value: 0.837787982106291
  stderr: 0.005921006963971366
- name: gamma_q.all.ratio_5.q_11
  value: 0.8302026216711866
  stderr: 0.0065384184532801095
- name: gamma_q.all.ratio_5.q_12
  value: 0.8483606018478861
  stderr: 0.005148151319861042
- name: gamma_q.all.ratio_5.q_13
  value: 0.8325165494013522
  stderr: 0.005823572958617291
- name: gamma_q.all.ratio_5.q_14
  value: 0.8363179782477398
  stderr: 0.005030554857842965
- name: gamma_q.all.ratio_5.q_15
  value: 0.8338913059826617
  stderr: 0.007034821777902876
- name: gamma_q.all.ratio_5.q_16
  value: 0.840838235629075
  stderr: 0.006899276469325179
- name: gamma_q.all.ratio_5.q_17
  value: 0.8327847509024311
  stderr: 0.005758245157328459
- name: gamma_q.all.ratio_5.q_18
  value: 0.8429973221408202
  stderr: 0.007727932810901272
- name: gamma_q.all.ratio_5.q_19
  value: 0.8371271687159358
  stderr: 0.006904385585563782
- name: gamma_q.all.ratio_5.q_20
  value: 0.8364526438709762
  stderr: 0.006313964997898642
- name: gamma_q.all.ratio_5.q_21
  value: 0.8390155706996358
  stderr: 0.006986274031009368
- name: gamma_q.all.ratio_5.q_22
  value: 0.8262333173729105
  stderr: 0.009491621788576763
- name: gamma_q.all.ratio_5.q_23
  value: 0.8318467681219758
  stderr: 0.009135069251744269
- name: gamma_q.all.ratio_5.q_24
  value: 0.8329499046750835
  stderr: 0.007403022951757389
- name: gamma_q.all.ratio_5.q_25
  value: 0.8459918393658477
  stderr: 0.008196654455066465
- name: gamma_q.all.ratio_5.q_26
  value: 0.8452263428869753
  stderr: 0.010965697554367774
- name: gamma_q.all.ratio_5.q_27
  value: 0.8364963364015743
  stderr: 0.00783923591039675
- name: gamma_q.all.ratio_5.q_28
  value: 0.8357615715440982
  stderr: 0.00901631748988098
- name: gamma_q.all.ratio_5.q_29
  value: 0.8327421265779072
  stderr: 0.007870622016765439
- name: gamma_q.all.ratio_5.q_30
  value: 0.8364441245450877
  stderr: 0.005239853954405137
- name: gamma_q.all.ratio_5.q_31
  value: 0.850280945359452
  stderr: 0.006000839391494818
- name: gamma_q.all.ratio_5.q_32
  value: 0.8394445193111719
  stderr: 0.006613304626126038
- name: gamma_q.all.ratio_5.q_33
  value: 0.8405840334857266
  stderr: 0.008850889279085008
- name: gamma_q.all.ratio_5.q_34
  value: 0.8277734260007065
  stderr: 0.005101355883403149
- name: gamma_q.all.ratio_5.q_35
  value: 0.8316600533903689
  stderr: 0.009144558012742799
- name: gamma_q.all.ratio_5.q_36
  value: 0.8445144589286591
  stderr: 0.009596383179479686
- name: gamma_q.all.ratio_5.q_37
  value: 0.8528817112721538
  stderr: 0.006736320015332876
- name: gamma_q.all.ratio_5.q_38
  value: 0.8728002640698549
  stderr: 0.009613552818000248
- name: gamma_q.all.ratio_5.q_39
  value: 0.8375672938559884
  stderr: 0.008229164329138795
- name: gamma_q.all.ratio_5.q_40
  value: 0.8473989673787392
  stderr: 0.007723147084504857
- name: gamma_q.all.ratio_5.q_41
  value: 0.8278487465820595
  stderr: 0.006704722787534034
- name: gamma_q.all.ratio_5.q_42
  value: 0.8469479913413878
  stderr: 0.009733636980335528
- name: gamma_q.all.ratio_5.q_43
  value: 0.8324493929297627
  stderr: 0.009850451738464603
- name: gamma_q.all.ratio_5.q_44
  value: 0.8475274482136735
  stderr: 0.010582018804903176
- name: gamma_q.all.ratio_5.q_45
  value: 0.840947832412126
  stderr: 0.009036950808436436
- name: gamma_q.all.ratio_5.q_46
  value: 0.8548046633395178
  stderr: 0.01051222596270054
- name: gamma_q.all.ratio_5.q_47
  value: 0.8366480992897013
  stderr: 0.009487365073509167
- name: gamma_q.all.ratio_5.q_48
  value: 0.8630708346616893
  stderr: 0.01074405745690734
- name: gamma_q.all.ratio_5.q_49
  value: 0.8435086345216067
  stderr: 0.009394018182778303
- name: gamma_q.all.ratio_5.q_50
  value: 0.835774362863138
  stderr: 0.008549083324035148
- name: gamma_q.all.ratio_5.q_51
  value: 0.868291004623626
  stderr: 0.009371849159826718
- name: gamma_q.all.ratio_5.q_52
  value: 0.8500120613371583
  stderr: 0.012369757812781771
- name: gamma_q.all.ratio_5.q_53
  value: 0.8579757631201542
  stderr: 0.009482608980370455
- name: gamma_q.all.ratio_5.q_54
  value: 0.8448183320350006
  stderr: 0.009874250795404058
- name: gamma_q.all.ratio_5.q_55
  value: 0.8348975280961821
  stderr: 0.009496673197496962
- name: gamma_q.all.ratio_5.q_56
  value: 0.8430858952436086
  stderr: 0.010237520152485352
- name: gamma_q.all.ratio_5.q_57
  value: 0.839047374416138
  stderr: 0.009066730590211566
- name: gamma_q.all.ratio_5.q_58
  value: 0.8499920221271027
  stderr: 0.01075927778307653
- name: gamma_q.all.ratio_5.q_59
  value: 0.8421225850197533
  stderr: 0.008065134158966116
- name: gamma_q.all.ratio_5.q_60_plus
  value: 0.8350641936247407
  stderr: 0.00341940673508513
- name: gamma_q.wall_to_wall.ratio_5.q_0
  value: 0.19114974830373752
  stderr: 0.0021183366539702002
- name: gamma_q.wall_to_wall.ratio_5.q_1
  value: 0.28347244928074833
  stderr: 0.003489094757381102
- name: gamma_q.wall_to_wall.ratio_5.q_2
  value: 0.40564572079020117
  stderr: 0.006010024862557088
- name: gamma_q.wall_to_wall.ratio_5.q_3
  value: 0.5230385037716521
  stderr: 0.006633092926554015
- name: gamma_q.wall_to_wall.ratio_5.q_4
  value: 0.6333842902716824
  stderr: 0.008550011724626877
- name: gamma_q.wall_to_wall.ratio_5.q_5
  value: 0.6938603324656866
  stderr: 0.009335266490200559
- name: gamma_q.wall_to_wall.ratio_5.q_6
  value: 0.7252647113735147
  stderr: 0.008920006849949825
- name: gamma_q.wall_to_wall.ratio_5.q_7
  value: 0.7930311664572358
  stderr: 0.00831515153066944
- name: gamma_q.wall_to_wall.ratio_5.q_8
  value: 0.8099933691119532
  stderr: 0.01075229522525605
- name: gamma_q.wall_to_wall.ratio_5.q_9
  value: 0.8115875300204062
  stderr: 0.01044848313596569
- name: gamma_q.wall_to_wall.ratio_5.q_10
  value: 0.8057515204941602
  stderr: 0.012644329620556173
- name: gamma_q.wall_to_wall.ratio_5.q_11
  value: 0.808334856758052
  stderr: 0.01145064874944191
- name: gamma_q.wall_to_wall.ratio_5.q_12
  value: 0.8469973819010125
  stderr: 0.009306400895750815
- name: gamma_q.wall_to_wall.ratio_5.q_13
  value: 0.8260835400766093
  stderr: 0.011686986264508353
- name: gamma_q.wall_to_wall.ratio_5.q_14
  value: 0.832857615712049
  stderr: 0.008348403973981922
- name: gamma_q.wall_to_wall.ratio_5.q_15
  value: 0.8244205311710789
  stderr: 0.008738125504760807
- name: gamma_q.wall_to_wall.ratio_5.q_16
  value: 0.8251375740602006
  stderr: 0.011085937759770651
- name: gamma_q.wall_to_wall.ratio_5.q_17
  value: 0.8084369927273878
  stderr: 0.013038968723131013
- name: gamma_q.wall_to_wall.ratio_5.q_18
  value: 0.8359467255668839
  stderr: 0.013009849138696825
- name: gamma_q.wall_to_wall.ratio_5.q_19
  value: 0.8330047579093004
  stderr: 0.0103111433712605
- name: gamma_q.wall_to_wall.ratio_5.q_20
  value: 0.8395621739422598
  stderr: 0.01129829765719022
- name: gamma_q.wall_to_wall.ratio_5.q_21
  value: 0.8346535543223021
  stderr: 0.015711948546480833
- name: gamma_q.wall_to_wall.ratio_5.q_22
  value: 0.8190201771957053
  stderr: 0.015522341319276451
- name: gamma_q.wall_to_wall.ratio_5.q_23
  value: 0.8168010276922196
  stderr: 0.012277643962697121
- name: gamma_q.wall_to_wall.ratio_5.q_24
  value: 0.8173395455180579
  stderr: 0.010293409816216903
- name: gamma_q.wall_to_wall.ratio_5.q_25
  value: 0.8313639277451658
  stderr: 0.010241797511677104
- name: gamma_q.wall_to_wall.ratio_5.q_26
  value: 0.8252170619394162
  stderr: 0.014571671332077006
- name: gamma_q.wall_to_wall.ratio_5.q_27
  value: 0.8396755701957433
  stderr: 0.011632797097883438
- name: gamma_q.wall_to_wall.ratio_5.q_28
  value: 0.8323253205359182
  stderr: 0.009862315895878233
- name: gamma_q.wall_to_wall.ratio_5.q_29
  value: 0.8259756746590664
  stderr: 0.009678060200809267
- name: gamma_q.wall_to_wall.ratio_5.q_30
  value: 0.8387296831519415
  stderr: 0.012684260936188442
- name: gamma_q.wall_to_wall.ratio_5.q_31
  value: 0.8387820232820341
  stderr: 0.011708748075702546
- name: gamma_q.wall_to_wall.ratio_5.q_32
  value: 0.8408344693095995
  stderr: 0.014266382702148176
- name: gamma_q.wall_to_wall.ratio_5.q_33
  value: 0.832705944357681
  stderr: 0.015010302064215221
- name: gamma_q.wall_to_wall.ratio_5.q_34
  value: 0.8344493435165028
  stderr: 0.010734020782031966
- name: gamma_q.wall_to_wall.ratio_5.q_35
  value: 0.8362205375232705
  stderr: 0.015515938366743339
- name: gamma_q.wall_to_wall.ratio_5.q_36
  value: 0.8458585271429967
  stderr: 0.011089222390179976
- name: gamma_q.wall_to_wall.ratio_5.q_37
  value: 0.8562142981893518
  stderr: 0.014177836187524958
- name: gamma_q.wall_to_wall.ratio_5.q_38
  value: 0.8765333018884817
  stderr: 0.01628558867041521
- name: gamma_q.wall_to_wall.ratio_5.q_39
  value: 0.8576569189691724
  stderr: 0.015982815094193508
- name: gamma_q.wall_to_wall.ratio_5.q_40
  value: 0.8500126818966524
  stderr: 0.008740763544108915
- name: gamma_q.wall_to_wall.ratio_5.q_41
  value: 0.820186710982056
  stderr: 0.013170314400078474
- name: gamma_q.wall_to_wall.ratio_5.q_42
  value: 0.8275405731384442
  stderr: 0.012359588114658645
- name: gamma_q.wall_to_wall.ratio_5.q_43
  value: 0.816795025568506
  stderr: 0.013869181544567958
- name: gamma_q.wall_to_wall.ratio_5.q_44
  value: 0.834910318401496
  stderr: 0.015213476452964395
- name: gamma_q.wall_to_wall.ratio_5.q_45
  value: 0.8317823181639669
  stderr: 0.012337363050162375
- name: gamma_q.wall_to_wall.ratio_5.q_46
  value: 0.8484896497144724
  stderr: 0.019974492902327532
- name: gamma_q.wall_to_wall.ratio_5.q_47
  value: 0.8419254265820771
  stderr: 0.014679794804580882
- name: gamma_q.wall_to_wall.ratio_5.q_48
  value: 0.8730527694359949
  stderr: 0.016354208251943007
- name: gamma_q.wall_to_wall.ratio_5.q_49
  value: 0.8517710122617983
  stderr: 0.01824371083333599
- name: gamma_q.wall_to_wall.ratio_5.q_50
  value: 0.8397020122109606
  stderr: 0.012958872962462691
- name: gamma_q.wall_to_wall.ratio_5.q_51
  value: 0.8544436148715003
  stderr: 0.015628027642391875
- name: gamma_q.wall_to_wall.ratio_5.q_52
  value: 0.8675215523629223
  stderr: 0.017579777235969932
- name: gamma_q.wall_to_wall.ratio_5.q_53
  value: 0.8553799608664059
  stderr: 0.011693482886860562
- name: gamma_q.wall_to_wall.ratio_5.q_54
  value: 0.8504651852259629
  stderr: 0.018831688364063688
- name: gamma_q.wall_to_wall.ratio_5.q_55
  value: 0.8251892951937939
  stderr: 0.013068389967224371
- name: gamma_q.wall_to_wall.ratio_5.q_56
  value: 0.8206530540278297
  stderr: 0.017195107093084288
- name: gamma_q.wall_to_wall.ratio_5.q_57
  value: 0.8359213835494744
  stderr: 0.013842595093947025
- name: gamma_q.wall_to_wall.ratio_5.q_58
  value: 0.8316937959864193
  stderr: 0.013788612348221109
- name: gamma_q.wall_to_wall.ratio_5.q_59
  value: 0.8359107241634364
  stderr: 0.015513569651291954
- name: gamma_q.wall_to_wall.ratio_5.q_60_plus
  value: 0.8373180122692099
  stderr: 0.004581829346367573
- name: plateau_energy_a.ratio_25
  value: 4.828197615204577
  stderr: 0.015173051177929647
- name: plateau_energy_b.ratio_25
  value: 6.153156623522452
  stderr: 0.022702302511076175
- name: plateau_gamma.ratio_25
  value: 0.7846700337103746
  stderr: 0.0022410815181363613
  headline: true
- name: stationarity_z.plateau_gamma.ratio_25
  value: -0.039788087442842526
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_25
  value: 0.44782728218401807
  stderr: 1.0
- name: gamma_q0.ratio_25
  value: 0.045730249129226304
  stderr: 0.00020082304453357655
  headline: true
- name: emission_energy_over_heating.a.ratio_25
  value: 1.996039699872464
  stderr: 0.0024921607733898836
- name: wall_power.a.ratio_25
  value: -40.683710777168315
  stderr: 0.2039166487343219
- name: emission_energy_over_heating.b.ratio_25
  value: 2.00445889227221
  stderr: 0.006593047129759961
- name: wall_power.b.ratio_25
  value: 111.8174177547973
  stderr: 0.4731280881201306
- name: emission_energy_over_heating_exact.ratio_25
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_25
  value: 0.788058226100481
  stderr: 0.0034439487785081825
  headline: true
- name: wall_to_wall_minus_all.ratio_25
  value: 0.0034589873378089164
  stderr: 0.0027272701933895036
  headline: true
- name: gamma_q.all.ratio_25.q_0
  value: 0.045730249129226304
  stderr: 0.00020082304453357655
- name: gamma_q.all.ratio_25.q_1
  value: 0.14454599987215355
  stderr: 0.0008716464438949529
- name: gamma_q.all.ratio_25.q_2
  value: 0.2834730370568775
  stderr: 0.0016403227487669203
- name: gamma_q.all.ratio_25.q_3
  value: 0.4304448658543556
  stderr: 0.0030113515793905037
- name: gamma_q.all.ratio_25.q_4
  value: 0.5532363056435072
  stderr: 0.0042183200749567945
- name: gamma_q.all.ratio_25.q_5
  value: 0.6398878581009619
  stderr: 0.004354381045810928
- name: gamma_q.all.ratio_25.q_6
  value: 0.6935562970317778
  stderr: 0.005502383169624276
- name: gamma_q.all.ratio_25.q_7
  value: 0.7239945786168642
  stderr: 0.006558713260029008
- name: gamma_q.all.ratio_25.q_8
  value: 0.7399754553262444
  stderr: 0.0057590276967304935
- name: gamma_q.all.ratio_25.q_9
  value: 0.737507303909875
  stderr: 0.005611281856603105
- name: gamma_q.all.ratio_25.q_10
  value: 0.7460555328912113
  stderr: 0.006021506378896545
- name: gamma_q.all.ratio_25.q_11
  value: 0.7507850838324935
  stderr: 0.005111703506430346
- name: gamma_q.all.ratio_25.q_12
  value: 0.7616591725700602
  stderr: 0.0072897429626397146
- name: gamma_q.all.ratio_25.q_13
  value: 0.7710699714756
  stderr: 0.007214626480030877
- name: gamma_q.all.ratio_25.q_14
  value: 0.7674425070340418
  stderr: 0.0064630348837025715
- name: gamma_q.all.ratio_25.q_15
  value: 0.7678756245785876
  stderr: 0.005147607421955797
- name: gamma_q.all.ratio_25.q_16
  value: 0.7779177499655129
  stderr: 0.005360611892950633
- name: gamma_q.all.ratio_25.q_17
  value: 0.7781383814492736
  stderr: 0.006846626082003782
- name: gamma_q.all.ratio_25.q_18
  value: 0.7702017548604168
  stderr: 0.008056554031407889
- name: gamma_q.all.ratio_25.q_19
  value: 0.7767148248394293
  stderr: 0.007096714205520166
- name: gamma_q.all.ratio_25.q_20
  value: 0.7628380359607676
  stderr: 0.007195404167429416
- name: gamma_q.all.ratio_25.q_21
  value: 0.7657405707112938
  stderr: 0.00604996341142669
- name: gamma_q.all.ratio_25.q_22
  value: 0.780202077138724
  stderr: 0.005408878454070845
- name: gamma_q.all.ratio_25.q_23
  value: 0.7858695373153097
  stderr: 0.0070662794537870235
- name: gamma_q.all.ratio_25.q_24
  value: 0.7995551280905485
  stderr: 0.007929674899325171
- name: gamma_q.all.ratio_25.q_25
  value: 0.7772451184448957
  stderr: 0.007390283437263269
- name: gamma_q.all.ratio_25.q_26
  value: 0.7869889666240207
  stderr: 0.007108352520159774
- name: gamma_q.all.ratio_25.q_27
  value: 0.7909433349158943
  stderr: 0.006821841396695891
- name: gamma_q.all.ratio_25.q_28
  value: 0.7770484335362581
  stderr: 0.007602327065150442
- name: gamma_q.all.ratio_25.q_29
  value: 0.7950365816878275
  stderr: 0.008031470502645566
- name: gamma_q.all.ratio_25.q_30
  value: 0.7877536880969016
  stderr: 0.008770209708455557
- name: gamma_q.all.ratio_25.q_31
  value: 0.7903809783139129
  stderr: 0.007985562498418964
- name: gamma_q.all.ratio_25.q_32
  value: 0.7918557700469566
  stderr: 0.008895070983709872
- name: gamma_q.all.ratio_25.q_33
  value: 0.7973730190313406
  stderr: 0.007811820945804745
- name: gamma_q.all.ratio_25.q_34
  value: 0.7839640678905149
  stderr: 0.009910742188266665
- name: gamma_q.all.ratio_25.q_35
  value: 0.788753954409249
  stderr: 0.01212199479621217
- name: gamma_q.all.ratio_25.q_36
  value: 0.7886986118820397
  stderr: 0.0100120988515784
- name: gamma_q.all.ratio_25.q_37
  value: 0.7881395602715366
  stderr: 0.009913981639577019
- name: gamma_q.all.ratio_25.q_38
  value: 0.7945943033373454
  stderr: 0.008337597775333638
- name: gamma_q.all.ratio_25.q_39
  value: 0.7817549883961524
  stderr: 0.007061859391048966
- name: gamma_q.all.ratio_25.q_40
  value: 0.7806524725969627
  stderr: 0.011844685594457212
- name: gamma_q.all.ratio_25.q_41
  value: 0.7983968597047731
  stderr: 0.010792442174659146
- name: gamma_q.all.ratio_25.q_42
  value: 0.7847742115599569
  stderr: 0.011432958972583635
- name: gamma_q.all.ratio_25.q_43
  value: 0.8061677937725642
  stderr: 0.01316770780490704
- name: gamma_q.all.ratio_25.q_44
  value: 0.7888457849165634
  stderr: 0.011004058253054274
- name: gamma_q.all.ratio_25.q_45
  value: 0.811684450417395
  stderr: 0.011504913832843957
- name: gamma_q.all.ratio_25.q_46
  value: 0.791337794572853
  stderr: 0.009684364219677374
- name: gamma_q.all.ratio_25.q_47
  value: 0.7981360422617508
  stderr: 0.011327059969837964
- name: gamma_q.all.ratio_25.q_48
  value: 0.7989042512738053
  stderr: 0.00790792488547134
- name: gamma_q.all.ratio_25.q_49
  value: 0.7766720481996618
  stderr: 0.011174509800716385
- name: gamma_q.all.ratio_25.q_50
  value: 0.7846206086260142
  stderr: 0.01196024127890946
- name: gamma_q.all.ratio_25.q_51
  value: 0.7694915426352089
  stderr: 0.014206229175232525
- name: gamma_q.all.ratio_25.q_52
  value: 0.7933174936708459
  stderr: 0.014345384412700163
- name: gamma_q.all.ratio_25.q_53
  value: 0.7869455211851385
  stderr: 0.009565964732776709
- name: gamma_q.all.ratio_25.q_54
  value: 0.7834184193064194
  stderr: 0.008202679597580935
- name: gamma_q.all.ratio_25.q_55
  value: 0.80585197108655
  stderr: 0.013362752483415086
- name: gamma_q.all.ratio_25.q_56
  value: 0.8054177606325679
  stderr: 0.00931575793272144
- name: gamma_q.all.ratio_25.q_57
  value: 0.8002494857003883
  stderr: 0.01102191154086545
- name: gamma_q.all.ratio_25.q_58
  value: 0.8093257517353522
  stderr: 0.012846668533438537
- name: gamma_q.all.ratio_25.q_59
  value: 0.7723697213486558
  stderr: 0.008919779160549514
- name: gamma_q.all.ratio_25.q_60_plus
  value: 0.7950945963438119
  stderr: 0.0029347328362231517
- name: gamma_q.wall_to_wall.ratio_25.q_0
  value: 0.04620223228173207
  stderr: 0.0003679078303548669
- name: gamma_q.wall_to_wall.ratio_25.q_1
  value: 0.13259868100438835
  stderr: 0.0015950085166017427
- name: gamma_q.wall_to_wall.ratio_25.q_2
  value: 0.25388334032395005
  stderr: 0.0046273285895490545
- name: gamma_q.wall_to_wall.ratio_25.q_3
  value: 0.3932053741971947
  stderr: 0.006214064073423155
- name: gamma_q.wall_to_wall.ratio_25.q_4
  value: 0.5109200900521957
  stderr: 0.007866222028041256
- name: gamma_q.wall_to_wall.ratio_25.q_5
  value: 0.6145456615777816
  stderr: 0.00960317383040144
- name: gamma_q.wall_to_wall.ratio_25.q_6
  value: 0.6689141019655425
  stderr: 0.010358446566000915
- name: gamma_q.wall_to_wall.ratio_25.q_7
  value: 0.7132360639880612
  stderr: 0.01009590491148264
- name: gamma_q.wall_to_wall.ratio_25.q_8
  value: 0.7313623680502598
  stderr: 0.011423772522524574
- name: gamma_q.wall_to_wall.ratio_25.q_9
  value: 0.7236107262396279
  stderr: 0.014443634250984397
- name: gamma_q.wall_to_wall.ratio_25.q_10
  value: 0.727096905107869
  stderr: 0.011091990733852565
- name: gamma_q.wall_to_wall.ratio_25.q_11
  value: 0.7352557316638244
  stderr: 0.00821929620331996
- name: gamma_q.wall_to_wall.ratio_25.q_12
  value: 0.7498144910083352
  stderr: 0.009263666316408872
- name: gamma_q.wall_to_wall.ratio_25.q_13
  value: 0.7665923783159255
  stderr: 0.01168643570154875
- name: gamma_q.wall_to_wall.ratio_25.q_14
  value: 0.7694308536239215
  stderr: 0.008787047558279233
- name: gamma_q.wall_to_wall.ratio_25.q_15
  value: 0.7612004783054429
  stderr: 0.008224083872798132
- name: gamma_q.wall_to_wall.ratio_25.q_16
  value: 0.7754696657886359
  stderr: 0.012153057592293267
- name: gamma_q.wall_to_wall.ratio_25.q_17
  value: 0.7781508995538711
  stderr: 0.00943489839447602
- name: gamma_q.wall_to_wall.ratio_25.q_18
  value: 0.7565117229658389
  stderr: 0.014970166712342208
- name: gamma_q.wall_to_wall.ratio_25.q_19
  value: 0.7972960178847879
  stderr: 0.009799266975660774
- name: gamma_q.wall_to_wall.ratio_25.q_20
  value: 0.7566956564995789
  stderr: 0.013075185868705017
- name: gamma_q.wall_to_wall.ratio_25.q_21
  value: 0.7750474789262392
  stderr: 0.013236100218122014
- name: gamma_q.wall_to_wall.ratio_25.q_22
  value: 0.8015760214323787
  stderr: 0.01036460458385197
- name: gamma_q.wall_to_wall.ratio_25.q_23
  value: 0.7912936939801491
  stderr: 0.013617875459997427
- name: gamma_q.wall_to_wall.ratio_25.q_24
  value: 0.8111386231322121
  stderr: 0.011888162927057553
- name: gamma_q.wall_to_wall.ratio_25.q_25
  value: 0.7836368869851206
  stderr: 0.012374443056185215
- name: gamma_q.wall_to_wall.ratio_25.q_26
  value: 0.789374877185341
  stderr: 0.014520615289010887
- name: gamma_q.wall_to_wall.ratio_25.q_27
  value: 0.795300972343128
  stderr: 0.010192357416817864
- name: gamma_q.wall_to_wall.ratio_25.q_28
  value: 0.7661245640031651
  stderr: 0.009537540748995064
- name: gamma_q.wall_to_wall.ratio_25.q_29
  value: 0.790685522417429
  stderr: 0.010233078144966636
- name: gamma_q.wall_to_wall.ratio_25.q_30
  value: 0.7931376239486176
  stderr: 0.012313838126564914
- name: gamma_q.wall_to_wall.ratio_25.q_31
  value: 0.7904927767223234
  stderr: 0.009938029235362392
- name: gamma_q.wall_to_wall.ratio_25.q_32
  value: 0.79636876267616
  stderr: 0.00936298259143561
- name: gamma_q.wall_to_wall.ratio_25.q_33
  value: 0.7937654682077718
  stderr: 0.015547832031294987
- name: gamma_q.wall_to_wall.ratio_25.q_34
  value: 0.7880846118038084
  stderr: 0.01380630120434327
- name: gamma_q.wall_to_wall.ratio_25.q_35
  value: 0.7862003388528577
  stderr: 0.01139522198647573
- name: gamma_q.wall_to_wall.ratio_25.q_36
  value: 0.7960164090027951
  stderr: 0.016014211535878033
- name: gamma_q.wall_to_wall.ratio_25.q_37
  value: 0.7849713030626206
  stderr: 0.013510512383900409
- name: gamma_q.wall_to_wall.ratio_25.q_38
  value: 0.7964114387524396
  stderr: 0.011225498466212023
- name: gamma_q.wall_to_wall.ratio_25.q_39
  value: 0.7971013200797746
  stderr: 0.010721262251445597
- name: gamma_q.wall_to_wall.ratio_25.q_40
  value: 0.7745498950084866
  stderr: 0.016810136844339133
- name: gamma_q.wall_to_wall.ratio_25.q_41
  value: 0.7808551427924951
  stderr: 0.015750553660451767
- name: gamma_q.wall_to_wall.ratio_25.q_42
  value: 0.7808969417933231
  stderr: 0.01593993482593196
- name: gamma_q.wall_to_wall.ratio_25.q_43
  value: 0.8247436428190003
  stderr: 0.017910711269112894
- name: gamma_q.wall_to_wall.ratio_25.q_44
  value: 0.7989435101717898
  stderr: 0.011877531347906825
- name: gamma_q.wall_to_wall.ratio_25.q_45
  value: 0.8304528984687058
  stderr: 0.012978210536776506
- name: gamma_q.wall_to_wall.ratio_25.q_46
  value: 0.7857525874498541
  stderr: 0.01762124054628198
- name: gamma_q.wall_to_wall.ratio_25.q_47
  value: 0.7941986203065154
  stderr: 0.016703232237050763
- name: gamma_q.wall_to_wall.ratio_25.q_48
  value: 0.8248403345829667
  stderr: 0.013600442694825375
- name: gamma_q.wall_to_wall.ratio_25.q_49
  value: 0.7666564927570062
  stderr: 0.017129105886695778
- name: gamma_q.wall_to_wall.ratio_25.q_50
  value: 0.7859020671222956
  stderr: 0.015816568805244378
- name: gamma_q.wall_to_wall.ratio_25.q_51
  value: 0.7632681105364989
  stderr: 0.017931032722691198
- name: gamma_q.wall_to_wall.ratio_25.q_52
  value: 0.7879744958923144
  stderr: 0.01652237615981978
- name: gamma_q.wall_to_wall.ratio_25.q_53
  value: 0.7709803239713863
  stderr: 0.019831062805026403
- name: gamma_q.wall_to_wall.ratio_25.q_54
  value: 0.7763310319648966
  stderr: 0.015097545926736598
- name: gamma_q.wall_to_wall.ratio_25.q_55
  value: 0.8152637207252263
  stderr: 0.017117468637917372
- name: gamma_q.wall_to_wall.ratio_25.q_56
  value: 0.8254571072015563
  stderr: 0.016342775264488546
- name: gamma_q.wall_to_wall.ratio_25.q_57
  value: 0.830414991980323
  stderr: 0.01905377433719373
- name: gamma_q.wall_to_wall.ratio_25.q_58
  value: 0.7983931362204799
  stderr: 0.018885853326773977
- name: gamma_q.wall_to_wall.ratio_25.q_59
  value: 0.7770690894994274
  stderr: 0.014038857343644424
- name: gamma_q.wall_to_wall.ratio_25.q_60_plus
  value: 0.7968604923155178
  stderr: 0.004195958461556194
- name: mean_l.ratio_5.q_0_3
  value: 3.0508893089013167
  stderr: 0.0035196367826842573
- name: mean_l.ratio_5.q_3_10
  value: 7.425941990498484
  stderr: 0.008448754194347024
- name: mean_l.ratio_5.q_10_20
  value: 11.129844168957355
  stderr: 0.009594829028426195
- name: mean_l.ratio_5.q_20_40
  value: 14.051745544818004
  stderr: 0.01718375256716517
- name: mean_l.ratio_5.q_40_100000
  value: 15.819263472383497
  stderr: 0.01923122961475925
