target: fig3
quality: paper
seed: 2007103203
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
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
  value: -0.4466067105047551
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
  value: 0.8788860319752605
  stderr: 0.004034011677181182
  headline: true
- name: wall_to_wall_minus_all.ratio_1
  value: -0.008825201708554511
  stderr: 0.0034845846764391883
  headline: true
- name: gamma_q_window_minus_plateau.ratio_1.q_0_1
  value: -0.033398102376344774
  stderr: 0.0031078200978272305
- name: gamma_q_window_minus_plateau.ratio_1.q_2_4
  value: -0.014497055248462676
  stderr: 0.0039019680285606894
- name: gamma_q_window_minus_plateau.ratio_1.q_5_9
  value: -0.00296465799898582
  stderr: 0.0033924100267344126
- name: gamma_q_window_minus_plateau.ratio_1.q_10_14
  value: 0.008413203562373739
  stderr: 0.00424995625014594
- name: gamma_q_window_minus_plateau.ratio_1.q_15_19
  value: 0.0045053885568843155
  stderr: 0.004081871488721054
- name: gamma_q_window_minus_plateau.ratio_1.q_41_59
  value: -0.000861937316479322
  stderr: 0.003908894845705519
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
  value: 0.784820639657506
  stderr: 0.007670031593477108
- name: gamma_q.wall_to_wall.ratio_1.q_1
  value: 0.7675178609800377
  stderr: 0.007599269265746881
- name: gamma_q.wall_to_wall.ratio_1.q_2
  value: 0.7570454559614223
  stderr: 0.00914438837580345
- name: gamma_q.wall_to_wall.ratio_1.q_3
  value: 0.7671901866722346
  stderr: 0.007552410952911727
- name: gamma_q.wall_to_wall.ratio_1.q_4
  value: 0.7796585338083465
  stderr: 0.008725115266906185
- name: gamma_q.wall_to_wall.ratio_1.q_5
  value: 0.7941131566691678
  stderr: 0.011171926369382815
- name: gamma_q.wall_to_wall.ratio_1.q_6
  value: 0.8093476529834286
  stderr: 0.008156375078033015
- name: gamma_q.wall_to_wall.ratio_1.q_7
  value: 0.8209963685367163
  stderr: 0.011122629481273008
- name: gamma_q.wall_to_wall.ratio_1.q_8
  value: 0.8477417103870211
  stderr: 0.012296442234701242
- name: gamma_q.wall_to_wall.ratio_1.q_9
  value: 0.8578586890695827
  stderr: 0.007699564651259625
- name: gamma_q.wall_to_wall.ratio_1.q_10
  value: 0.8517367531289235
  stderr: 0.011313363894729658
- name: gamma_q.wall_to_wall.ratio_1.q_11
  value: 0.8586531941387564
  stderr: 0.009554593087133655
- name: gamma_q.wall_to_wall.ratio_1.q_12
  value: 0.8607625553274554
  stderr: 0.009170875937229057
- name: gamma_q.wall_to_wall.ratio_1.q_13
  value: 0.8662088780123398
  stderr: 0.00789806942671294
- name: gamma_q.wall_to_wall.ratio_1.q_14
  value: 0.8655372905390798
  stderr: 0.008600823833746609
- name: gamma_q.wall_to_wall.ratio_1.q_15
  value: 0.8457174644557541
  stderr: 0.010743682002639992
- name: gamma_q.wall_to_wall.ratio_1.q_16
  value: 0.8785000780147209
  stderr: 0.009438838166774093
- name: gamma_q.wall_to_wall.ratio_1.q_17
  value: 0.8678885539197904
  stderr: 0.01205008242777769
- name: gamma_q.wall_to_wall.ratio_1.q_18
  value: 0.8712733448405475
  stderr: 0.009545623783385361
- name: gamma_q.wall_to_wall.ratio_1.q_19
  value: 0.8844044130598055
  stderr: 0.011188087429159345
- name: gamma_q.wall_to_wall.ratio_1.q_20
  value: 0.8811105738563634
  stderr: 0.01331594561244043
- name: gamma_q.wall_to_wall.ratio_1.q_21
  value: 0.8699950110911224
  stderr: 0.012886734941410485
- name: gamma_q.wall_to_wall.ratio_1.q_22
  value: 0.8600451324614327
  stderr: 0.01367417813792775
- name: gamma_q.wall_to_wall.ratio_1.q_23
  value: 0.871337414690671
  stderr: 0.013608866705061864
- name: gamma_q.wall_to_wall.ratio_1.q_24
  value: 0.8820729293609157
  stderr: 0.011276817973776708
- name: gamma_q.wall_to_wall.ratio_1.q_25
  value: 0.8841750667530395
  stderr: 0.009804887575349804
- name: gamma_q.wall_to_wall.ratio_1.q_26
  value: 0.8688474383003375
  stderr: 0.011871286833357086
- name: gamma_q.wall_to_wall.ratio_1.q_27
  value: 0.8803384564013995
  stderr: 0.012206385593123845
- name: gamma_q.wall_to_wall.ratio_1.q_28
  value: 0.8729437152161584
  stderr: 0.00855959593602678
- name: gamma_q.wall_to_wall.ratio_1.q_29
  value: 0.8857219420070094
  stderr: 0.007273967598351765
- name: gamma_q.wall_to_wall.ratio_1.q_30
  value: 0.8710903770930024
  stderr: 0.013160257832446981
- name: gamma_q.wall_to_wall.ratio_1.q_31
  value: 0.8969386478359762
  stderr: 0.01175945119733436
- name: gamma_q.wall_to_wall.ratio_1.q_32
  value: 0.8856650825754794
  stderr: 0.011950775620410716
- name: gamma_q.wall_to_wall.ratio_1.q_33
  value: 0.874482625941354
  stderr: 0.01130291688093373
- name: gamma_q.wall_to_wall.ratio_1.q_34
  value: 0.8806057537853712
  stderr: 0.008466203217848736
- name: gamma_q.wall_to_wall.ratio_1.q_35
  value: 0.885525260788916
  stderr: 0.013775243051499773
- name: gamma_q.wall_to_wall.ratio_1.q_36
  value: 0.9010190204541796
  stderr: 0.012174184551330099
- name: gamma_q.wall_to_wall.ratio_1.q_37
  value: 0.8703278845756487
  stderr: 0.015233016676069855
- name: gamma_q.wall_to_wall.ratio_1.q_38
  value: 0.8779721911961736
  stderr: 0.012531613441106183
- name: gamma_q.wall_to_wall.ratio_1.q_39
  value: 0.8834734531251185
  stderr: 0.013060820368910367
- name: gamma_q.wall_to_wall.ratio_1.q_40
  value: 0.8822137022482434
  stderr: 0.01080117018524142
- name: gamma_q.wall_to_wall.ratio_1.q_41
  value: 0.8996845471255289
  stderr: 0.012292668601709652
- name: gamma_q.wall_to_wall.ratio_1.q_42
  value: 0.8839863460951363
  stderr: 0.009313008284372743
- name: gamma_q.wall_to_wall.ratio_1.q_43
  value: 0.8747351672618713
  stderr: 0.010296861372081282
- name: gamma_q.wall_to_wall.ratio_1.q_44
  value: 0.8660993889812919
  stderr: 0.014275233932174525
- name: gamma_q.wall_to_wall.ratio_1.q_45
  value: 0.8806148519672956
  stderr: 0.011141828036408091
- name: gamma_q.wall_to_wall.ratio_1.q_46
  value: 0.8796994337843762
  stderr: 0.017133104659280467
- name: gamma_q.wall_to_wall.ratio_1.q_47
  value: 0.8851055408194846
  stderr: 0.014303824405918902
- name: gamma_q.wall_to_wall.ratio_1.q_48
  value: 0.8763306337769711
  stderr: 0.014367959368089843
- name: gamma_q.wall_to_wall.ratio_1.q_49
  value: 0.8692791560138512
  stderr: 0.015159759708602394
- name: gamma_q.wall_to_wall.ratio_1.q_50
  value: 0.8896372962998382
  stderr: 0.016774812348967633
- name: gamma_q.wall_to_wall.ratio_1.q_51
  value: 0.8761313254717772
  stderr: 0.013225781208925763
- name: gamma_q.wall_to_wall.ratio_1.q_52
  value: 0.875201425263534
  stderr: 0.013297834108002286
- name: gamma_q.wall_to_wall.ratio_1.q_53
  value: 0.8887362982542725
  stderr: 0.01702657643297456
- name: gamma_q.wall_to_wall.ratio_1.q_54
  value: 0.8759480141824986
  stderr: 0.01700143930033252
- name: gamma_q.wall_to_wall.ratio_1.q_55
  value: 0.8649996595868253
  stderr: 0.021098491389225746
- name: gamma_q.wall_to_wall.ratio_1.q_56
  value: 0.8864010197645776
  stderr: 0.013726856674289474
- name: gamma_q.wall_to_wall.ratio_1.q_57
  value: 0.8931921397974535
  stderr: 0.016735299419515168
- name: gamma_q.wall_to_wall.ratio_1.q_58
  value: 0.8934373344840028
  stderr: 0.01524140021387613
- name: gamma_q.wall_to_wall.ratio_1.q_59
  value: 0.8913081170226425
  stderr: 0.014974706200106627
- name: gamma_q.wall_to_wall.ratio_1.q_60_plus
  value: 0.8881011175148407
  stderr: 0.0029179566237766633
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
  value: 1.705584098079917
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
  value: 0.8364046179541074
  stderr: 0.004443101378054234
  headline: true
- name: wall_to_wall_minus_all.ratio_5
  value: -0.0029456063703839075
  stderr: 0.0032202497663787874
  headline: true
- name: gamma_q_window_minus_plateau.ratio_5.q_0_1
  value: -0.5935167921662877
  stderr: 0.0023848397507941835
- name: gamma_q_window_minus_plateau.ratio_5.q_2_4
  value: -0.26986736146115897
  stderr: 0.003042006835674959
- name: gamma_q_window_minus_plateau.ratio_5.q_5_9
  value: -0.029165514781050117
  stderr: 0.0032000731452804694
- name: gamma_q_window_minus_plateau.ratio_5.q_10_14
  value: -0.002453166908333415
  stderr: 0.003417486578152774
- name: gamma_q_window_minus_plateau.ratio_5.q_15_19
  value: -0.0020963643015005085
  stderr: 0.004289838446633289
- name: gamma_q_window_minus_plateau.ratio_5.q_41_59
  value: 0.005341804537553063
  stderr: 0.00468032526237178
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
  value: 0.19138835366003337
  stderr: 0.0021120602046380095
- name: gamma_q.wall_to_wall.ratio_5.q_1
  value: 0.2835197403797161
  stderr: 0.0035060660412676624
- name: gamma_q.wall_to_wall.ratio_5.q_2
  value: 0.4060240974513049
  stderr: 0.0059893834936896205
- name: gamma_q.wall_to_wall.ratio_5.q_3
  value: 0.5240632432511586
  stderr: 0.006695972841504975
- name: gamma_q.wall_to_wall.ratio_5.q_4
  value: 0.6357075084970175
  stderr: 0.007998004800359887
- name: gamma_q.wall_to_wall.ratio_5.q_5
  value: 0.6956869099495664
  stderr: 0.009087929641647374
- name: gamma_q.wall_to_wall.ratio_5.q_6
  value: 0.7266363298240365
  stderr: 0.008974883628798253
- name: gamma_q.wall_to_wall.ratio_5.q_7
  value: 0.7920925430324386
  stderr: 0.00824620302570078
- name: gamma_q.wall_to_wall.ratio_5.q_8
  value: 0.8098491666101852
  stderr: 0.010212807996742615
- name: gamma_q.wall_to_wall.ratio_5.q_9
  value: 0.812367772433766
  stderr: 0.010823688483488407
- name: gamma_q.wall_to_wall.ratio_5.q_10
  value: 0.8068488863746576
  stderr: 0.012986687059306638
- name: gamma_q.wall_to_wall.ratio_5.q_11
  value: 0.809483561715556
  stderr: 0.011093994853147687
- name: gamma_q.wall_to_wall.ratio_5.q_12
  value: 0.8461022209932477
  stderr: 0.008719744559422106
- name: gamma_q.wall_to_wall.ratio_5.q_13
  value: 0.8271549029532879
  stderr: 0.011575235904160352
- name: gamma_q.wall_to_wall.ratio_5.q_14
  value: 0.8335243486988161
  stderr: 0.007544718019424835
- name: gamma_q.wall_to_wall.ratio_5.q_15
  value: 0.8242466230523203
  stderr: 0.008582774757155255
- name: gamma_q.wall_to_wall.ratio_5.q_16
  value: 0.8260031107399533
  stderr: 0.010700292211172812
- name: gamma_q.wall_to_wall.ratio_5.q_17
  value: 0.8120872943198132
  stderr: 0.01306002619024961
- name: gamma_q.wall_to_wall.ratio_5.q_18
  value: 0.8375949454182184
  stderr: 0.012813768765392653
- name: gamma_q.wall_to_wall.ratio_5.q_19
  value: 0.8337845563352091
  stderr: 0.009910719093984223
- name: gamma_q.wall_to_wall.ratio_5.q_20
  value: 0.8402786133864129
  stderr: 0.010868268835369755
- name: gamma_q.wall_to_wall.ratio_5.q_21
  value: 0.8349191660179808
  stderr: 0.015349921228120776
- name: gamma_q.wall_to_wall.ratio_5.q_22
  value: 0.8170275812837133
  stderr: 0.0150792477516651
- name: gamma_q.wall_to_wall.ratio_5.q_23
  value: 0.8186344900615435
  stderr: 0.012222955018867736
- name: gamma_q.wall_to_wall.ratio_5.q_24
  value: 0.8182456873812072
  stderr: 0.010019794976591825
- name: gamma_q.wall_to_wall.ratio_5.q_25
  value: 0.8311988321015423
  stderr: 0.010617875163930961
- name: gamma_q.wall_to_wall.ratio_5.q_26
  value: 0.8256372288171214
  stderr: 0.014401211600571161
- name: gamma_q.wall_to_wall.ratio_5.q_27
  value: 0.8405498712008782
  stderr: 0.011847488237988058
- name: gamma_q.wall_to_wall.ratio_5.q_28
  value: 0.8343521265985986
  stderr: 0.009537536781400471
- name: gamma_q.wall_to_wall.ratio_5.q_29
  value: 0.8259889121624433
  stderr: 0.009859708611673897
- name: gamma_q.wall_to_wall.ratio_5.q_30
  value: 0.8395039609862315
  stderr: 0.01245662196577522
- name: gamma_q.wall_to_wall.ratio_5.q_31
  value: 0.8410282769129241
  stderr: 0.011713312641188899
- name: gamma_q.wall_to_wall.ratio_5.q_32
  value: 0.8429404352301672
  stderr: 0.014034066517568222
- name: gamma_q.wall_to_wall.ratio_5.q_33
  value: 0.8306665053090899
  stderr: 0.015541952223687712
- name: gamma_q.wall_to_wall.ratio_5.q_34
  value: 0.8300480499204858
  stderr: 0.010087650282934435
- name: gamma_q.wall_to_wall.ratio_5.q_35
  value: 0.8356758144153867
  stderr: 0.01503185150073073
- name: gamma_q.wall_to_wall.ratio_5.q_36
  value: 0.8453521425715097
  stderr: 0.010854984197432546
- name: gamma_q.wall_to_wall.ratio_5.q_37
  value: 0.8563246098825108
  stderr: 0.014449230034666987
- name: gamma_q.wall_to_wall.ratio_5.q_38
  value: 0.8741301177400642
  stderr: 0.015205641078363906
- name: gamma_q.wall_to_wall.ratio_5.q_39
  value: 0.8573899745044699
  stderr: 0.015560224948572666
- name: gamma_q.wall_to_wall.ratio_5.q_40
  value: 0.8503522870036199
  stderr: 0.009175555159363127
- name: gamma_q.wall_to_wall.ratio_5.q_41
  value: 0.8208779451602222
  stderr: 0.01284480850495057
- name: gamma_q.wall_to_wall.ratio_5.q_42
  value: 0.8256690259082785
  stderr: 0.011994108387824491
- name: gamma_q.wall_to_wall.ratio_5.q_43
  value: 0.8168521874920684
  stderr: 0.013483226000599412
- name: gamma_q.wall_to_wall.ratio_5.q_44
  value: 0.8330495572997914
  stderr: 0.015213659284606596
- name: gamma_q.wall_to_wall.ratio_5.q_45
  value: 0.8341349113410553
  stderr: 0.01216007864726741
- name: gamma_q.wall_to_wall.ratio_5.q_46
  value: 0.8512292156790339
  stderr: 0.0195296229557179
- name: gamma_q.wall_to_wall.ratio_5.q_47
  value: 0.8440097087302262
  stderr: 0.01479128448551836
- name: gamma_q.wall_to_wall.ratio_5.q_48
  value: 0.8713804835124206
  stderr: 0.016601681642703387
- name: gamma_q.wall_to_wall.ratio_5.q_49
  value: 0.8522943226645712
  stderr: 0.017840061077395754
- name: gamma_q.wall_to_wall.ratio_5.q_50
  value: 0.8384105421804933
  stderr: 0.013718861105392884
- name: gamma_q.wall_to_wall.ratio_5.q_51
  value: 0.8547052695283245
  stderr: 0.015279544681486658
- name: gamma_q.wall_to_wall.ratio_5.q_52
  value: 0.8670052799569972
  stderr: 0.01712598310844166
- name: gamma_q.wall_to_wall.ratio_5.q_53
  value: 0.8558347279758991
  stderr: 0.010993591736006548
- name: gamma_q.wall_to_wall.ratio_5.q_54
  value: 0.856738163584246
  stderr: 0.01836377255039515
- name: gamma_q.wall_to_wall.ratio_5.q_55
  value: 0.824750477445369
  stderr: 0.013743813525999026
- name: gamma_q.wall_to_wall.ratio_5.q_56
  value: 0.8204263235660898
  stderr: 0.01751837414819264
- name: gamma_q.wall_to_wall.ratio_5.q_57
  value: 0.8335012748024281
  stderr: 0.013358013693076666
- name: gamma_q.wall_to_wall.ratio_5.q_58
  value: 0.8347693121944431
  stderr: 0.013451719436999207
- name: gamma_q.wall_to_wall.ratio_5.q_59
  value: 0.8335311712222558
  stderr: 0.014447737727767595
- name: gamma_q.wall_to_wall.ratio_5.q_60_plus
  value: 0.8374611851509474
  stderr: 0.0044913487753269745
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
  value: 0.3915344922495389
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
  value: 0.787850622079365
  stderr: 0.003312407511990966
  headline: true
- name: wall_to_wall_minus_all.ratio_25
  value: 0.0032348435291485664
  stderr: 0.0026491550120468672
  headline: true
- name: gamma_q_window_minus_plateau.ratio_25.q_0_1
  value: -0.7062957173145434
  stderr: 0.002349529147459636
- name: gamma_q_window_minus_plateau.ratio_25.q_2_4
  value: -0.39170451637806025
  stderr: 0.003198538152907342
- name: gamma_q_window_minus_plateau.ratio_25.q_5_9
  value: -0.08173780415636211
  stderr: 0.0032542833388408935
- name: gamma_q_window_minus_plateau.ratio_25.q_10_14
  value: -0.025799726220019026
  stderr: 0.0038404997100064575
- name: gamma_q_window_minus_plateau.ratio_25.q_15_19
  value: -0.010657485060520888
  stderr: 0.0043488990898141195
- name: gamma_q_window_minus_plateau.ratio_25.q_41_59
  value: 0.008205177659676766
  stderr: 0.004012787333391881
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
  value: 0.046383753651833545
  stderr: 0.00035961750755839994
- name: gamma_q.wall_to_wall.ratio_25.q_1
  value: 0.1326490413897354
  stderr: 0.0015534335685321368
- name: gamma_q.wall_to_wall.ratio_25.q_2
  value: 0.2549048120170944
  stderr: 0.004612453321606992
- name: gamma_q.wall_to_wall.ratio_25.q_3
  value: 0.3943856631485161
  stderr: 0.006344710139075303
- name: gamma_q.wall_to_wall.ratio_25.q_4
  value: 0.5142742079448611
  stderr: 0.007798240281798986
- name: gamma_q.wall_to_wall.ratio_25.q_5
  value: 0.6159520157634539
  stderr: 0.009493878699881149
- name: gamma_q.wall_to_wall.ratio_25.q_6
  value: 0.6699224273920696
  stderr: 0.010352120887249513
- name: gamma_q.wall_to_wall.ratio_25.q_7
  value: 0.7139697714454353
  stderr: 0.00997667669758706
- name: gamma_q.wall_to_wall.ratio_25.q_8
  value: 0.7338834359555635
  stderr: 0.011409594049293417
- name: gamma_q.wall_to_wall.ratio_25.q_9
  value: 0.7274525931784619
  stderr: 0.014283368647090277
- name: gamma_q.wall_to_wall.ratio_25.q_10
  value: 0.7282396245844586
  stderr: 0.011174156343221735
- name: gamma_q.wall_to_wall.ratio_25.q_11
  value: 0.7350653927973807
  stderr: 0.00834123357662232
- name: gamma_q.wall_to_wall.ratio_25.q_12
  value: 0.7490834788201496
  stderr: 0.00918631777758418
- name: gamma_q.wall_to_wall.ratio_25.q_13
  value: 0.76713194940168
  stderr: 0.011728095851999965
- name: gamma_q.wall_to_wall.ratio_25.q_14
  value: 0.7725306147996298
  stderr: 0.009127568218245103
- name: gamma_q.wall_to_wall.ratio_25.q_15
  value: 0.761068074239721
  stderr: 0.009315003955959139
- name: gamma_q.wall_to_wall.ratio_25.q_16
  value: 0.7757126787561974
  stderr: 0.012543127377105215
- name: gamma_q.wall_to_wall.ratio_25.q_17
  value: 0.7797698296422512
  stderr: 0.009969232427499065
- name: gamma_q.wall_to_wall.ratio_25.q_18
  value: 0.7547792455674062
  stderr: 0.015206708659448212
- name: gamma_q.wall_to_wall.ratio_25.q_19
  value: 0.7972022386764256
  stderr: 0.009581531625324985
- name: gamma_q.wall_to_wall.ratio_25.q_20
  value: 0.7567878378685337
  stderr: 0.012558104283519472
- name: gamma_q.wall_to_wall.ratio_25.q_21
  value: 0.7743008503134393
  stderr: 0.012794910082750561
- name: gamma_q.wall_to_wall.ratio_25.q_22
  value: 0.7989582952002632
  stderr: 0.010038758444260899
- name: gamma_q.wall_to_wall.ratio_25.q_23
  value: 0.7913789761612245
  stderr: 0.013345551318569886
- name: gamma_q.wall_to_wall.ratio_25.q_24
  value: 0.8104458916895043
  stderr: 0.011476194347028007
- name: gamma_q.wall_to_wall.ratio_25.q_25
  value: 0.7835727261967067
  stderr: 0.012077489749204426
- name: gamma_q.wall_to_wall.ratio_25.q_26
  value: 0.7886739128345475
  stderr: 0.013814661060081878
- name: gamma_q.wall_to_wall.ratio_25.q_27
  value: 0.796177820460902
  stderr: 0.010230499916068392
- name: gamma_q.wall_to_wall.ratio_25.q_28
  value: 0.7668125429572831
  stderr: 0.008759142797675366
- name: gamma_q.wall_to_wall.ratio_25.q_29
  value: 0.7902135356460883
  stderr: 0.010260413562869178
- name: gamma_q.wall_to_wall.ratio_25.q_30
  value: 0.7894500392453209
  stderr: 0.012330178084145743
- name: gamma_q.wall_to_wall.ratio_25.q_31
  value: 0.7897525133762032
  stderr: 0.01021006138296348
- name: gamma_q.wall_to_wall.ratio_25.q_32
  value: 0.7948018393795421
  stderr: 0.009374730228468063
- name: gamma_q.wall_to_wall.ratio_25.q_33
  value: 0.7932560865948823
  stderr: 0.01574440124821357
- name: gamma_q.wall_to_wall.ratio_25.q_34
  value: 0.7888133606265958
  stderr: 0.013669320429461158
- name: gamma_q.wall_to_wall.ratio_25.q_35
  value: 0.789398287577739
  stderr: 0.011501890304707614
- name: gamma_q.wall_to_wall.ratio_25.q_36
  value: 0.7970755152830808
  stderr: 0.0155794454042413
- name: gamma_q.wall_to_wall.ratio_25.q_37
  value: 0.7864685322818193
  stderr: 0.012823302733536678
- name: gamma_q.wall_to_wall.ratio_25.q_38
  value: 0.7943215513835733
  stderr: 0.010964384987553104
- name: gamma_q.wall_to_wall.ratio_25.q_39
  value: 0.79931567629939
  stderr: 0.011232996813181606
- name: gamma_q.wall_to_wall.ratio_25.q_40
  value: 0.7749887975997258
  stderr: 0.0165129965028554
- name: gamma_q.wall_to_wall.ratio_25.q_41
  value: 0.7809426695450645
  stderr: 0.014984213825461456
- name: gamma_q.wall_to_wall.ratio_25.q_42
  value: 0.7818422077104227
  stderr: 0.015422439566350896
- name: gamma_q.wall_to_wall.ratio_25.q_43
  value: 0.8232180943422048
  stderr: 0.01784692987968499
- name: gamma_q.wall_to_wall.ratio_25.q_44
  value: 0.7978546957535211
  stderr: 0.011890831586522292
- name: gamma_q.wall_to_wall.ratio_25.q_45
  value: 0.8330130216461106
  stderr: 0.012971066750904746
- name: gamma_q.wall_to_wall.ratio_25.q_46
  value: 0.7852298366503745
  stderr: 0.016738328898644312
- name: gamma_q.wall_to_wall.ratio_25.q_47
  value: 0.7959921634700086
  stderr: 0.016519731815676956
- name: gamma_q.wall_to_wall.ratio_25.q_48
  value: 0.8239562656541743
  stderr: 0.012576656802764813
- name: gamma_q.wall_to_wall.ratio_25.q_49
  value: 0.7658125781741868
  stderr: 0.015799070765102046
- name: gamma_q.wall_to_wall.ratio_25.q_50
  value: 0.7865515644030271
  stderr: 0.015608954891973434
- name: gamma_q.wall_to_wall.ratio_25.q_51
  value: 0.7611870146326648
  stderr: 0.01752163489907588
- name: gamma_q.wall_to_wall.ratio_25.q_52
  value: 0.786539802437185
  stderr: 0.016615821610212793
- name: gamma_q.wall_to_wall.ratio_25.q_53
  value: 0.770969069836736
  stderr: 0.020067565804115763
- name: gamma_q.wall_to_wall.ratio_25.q_54
  value: 0.7758649657837661
  stderr: 0.015280862114026891
- name: gamma_q.wall_to_wall.ratio_25.q_55
  value: 0.8145542234527468
  stderr: 0.017916442712054836
- name: gamma_q.wall_to_wall.ratio_25.q_56
  value: 0.8221467345851791
  stderr: 0.016020527396557738
- name: gamma_q.wall_to_wall.ratio_25.q_57
  value: 0.8303845030943525
  stderr: 0.01891674936847923
- name: gamma_q.wall_to_wall.ratio_25.q_58
  value: 0.7964552936676305
  stderr: 0.018631079706475814
- name: gamma_q.wall_to_wall.ratio_25.q_59
  value: 0.7771035736279975
  stderr: 0.014280859227916592
- name: gamma_q.wall_to_wall.ratio_25.q_60_plus
  value: 0.7967594556466358
  stderr: 0.004135033753515052
- name: mean_l.ratio_5.q_0_3
  value: 3.0508893089013167
  stderr: 0.0035196367826842573
- name: mode_l.ratio_5.q_0_3
  value: 0.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_0_3
  value: 1.0
  stderr: 0.0
- name: mean_l.ratio_5.q_3_10
  value: 7.425941990498484
  stderr: 0.008448754194347024
- name: mode_l.ratio_5.q_3_10
  value: 3.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_3_10
  value: 10.0
  stderr: 0.0
- name: mean_l.ratio_5.q_10_20
  value: 11.129844168957355
  stderr: 0.009594829028426195
- name: mode_l.ratio_5.q_10_20
  value: 7.75
  stderr: 0.46875
- name: fwhm_l.ratio_5.q_10_20
  value: 15.5
  stderr: 0.755836663902989
- name: mean_l.ratio_5.q_20_40
  value: 14.051745544818004
  stderr: 0.01718375256716517
- name: mode_l.ratio_5.q_20_40
  value: 11.25
  stderr: 0.0
- name: fwhm_l.ratio_5.q_20_40
  value: 20.5
  stderr: 0.46875
- name: mean_l.ratio_5.q_40_100000
  value: 15.819263472383497
  stderr: 0.01923122961475925
- name: mode_l.ratio_5.q_40_100000
  value: 15.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_40_100000
  value: 22.5
  stderr: 0.0
