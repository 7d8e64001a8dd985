target: fig3
quality: paper
seed: 2007103203
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+303a1bf719bb-dirty.src-192ba05c347a7069
replicas: 16
statistics:
- name: plateau_energy_a.ratio_1
  value: 0.5371956938020497
  stderr: 0.0013025687150165321
- name: plateau_energy_b.ratio_1
  value: 0.6020532991506514
  stderr: 0.0016736833433897795
- name: plateau_gamma.ratio_1
  value: 0.8922726518730155
  stderr: 0.0016324430321808248
  headline: true
- name: plateau_gamma_wall_to_wall.ratio_1
  value: 0.8846780680611358
  stderr: 0.0036797150516754058
  headline: true
- name: wall_to_wall_minus_all.ratio_1
  value: -0.007528869596035909
  stderr: 0.002668336460692145
  headline: true
- name: gamma_q.all.ratio_1.q_0
  value: 0.8524910757882345
  stderr: 0.003121719287097339
- name: gamma_q.all.ratio_1.q_1
  value: 0.850770632513065
  stderr: 0.004255044177431719
- name: gamma_q.all.ratio_1.q_2
  value: 0.8688443054701889
  stderr: 0.0034567886542368155
- name: gamma_q.all.ratio_1.q_3
  value: 0.8609520531777314
  stderr: 0.00539559850383995
- name: gamma_q.all.ratio_1.q_4
  value: 0.8765932191228042
  stderr: 0.007271092926015492
- name: gamma_q.all.ratio_1.q_5
  value: 0.8796058037871445
  stderr: 0.0053667465529575326
- name: gamma_q.all.ratio_1.q_6
  value: 0.8838896596673583
  stderr: 0.005471874184930419
- name: gamma_q.all.ratio_1.q_7
  value: 0.8917058024999618
  stderr: 0.006481221316626355
- name: gamma_q.all.ratio_1.q_8
  value: 0.897513822117696
  stderr: 0.005942065318051309
- name: gamma_q.all.ratio_1.q_9
  value: 0.9023685065236365
  stderr: 0.005864614416234338
- name: gamma_q.all.ratio_1.q_10
  value: 0.898079871734838
  stderr: 0.006270396022729371
- name: gamma_q.all.ratio_1.q_11
  value: 0.8860558956091118
  stderr: 0.006911549343866238
- name: gamma_q.all.ratio_1.q_12
  value: 0.9033462096929014
  stderr: 0.005731482118620174
- name: gamma_q.all.ratio_1.q_13
  value: 0.893627749282622
  stderr: 0.007625579559242331
- name: gamma_q.all.ratio_1.q_14
  value: 0.9001205164755323
  stderr: 0.007491757271157729
- name: gamma_q.all.ratio_1.q_15
  value: 0.8953153064980377
  stderr: 0.007593078665472738
- name: gamma_q.all.ratio_1.q_16
  value: 0.895521591740915
  stderr: 0.005915571349788991
- name: gamma_q.all.ratio_1.q_17
  value: 0.9060988186357231
  stderr: 0.00726447306846318
- name: gamma_q.all.ratio_1.q_18
  value: 0.8959703561051334
  stderr: 0.008673766633789291
- name: gamma_q.all.ratio_1.q_19
  value: 0.8870738332832229
  stderr: 0.005894602630677645
- name: gamma_q.all.ratio_1.q_20
  value: 0.888161358974173
  stderr: 0.007889808296918406
- name: gamma_q.all.ratio_1.q_21
  value: 0.8914511093203137
  stderr: 0.004794143729065089
- name: gamma_q.all.ratio_1.q_22
  value: 0.8899695593674608
  stderr: 0.0055912400293478895
- name: gamma_q.all.ratio_1.q_23
  value: 0.8947257918609289
  stderr: 0.005731623828026527
- name: gamma_q.all.ratio_1.q_24
  value: 0.8939226671189086
  stderr: 0.00958104088946886
- name: gamma_q.all.ratio_1.q_25
  value: 0.8978853874739527
  stderr: 0.009304053980546246
- name: gamma_q.all.ratio_1.q_26
  value: 0.9037609356446135
  stderr: 0.006795130217059519
- name: gamma_q.all.ratio_1.q_27
  value: 0.8955260244150566
  stderr: 0.008571117307104437
- name: gamma_q.all.ratio_1.q_28
  value: 0.8970745891605257
  stderr: 0.00864579868903885
- name: gamma_q.all.ratio_1.q_29
  value: 0.9000665081826434
  stderr: 0.007503390175224691
- name: gamma_q.all.ratio_1.q_30
  value: 0.8925501684659806
  stderr: 0.010410042192782758
- name: gamma_q.all.ratio_1.q_31
  value: 0.9022933120418449
  stderr: 0.009418585227945463
- name: gamma_q.all.ratio_1.q_32
  value: 0.8925871840215023
  stderr: 0.009338925781902731
- name: gamma_q.all.ratio_1.q_33
  value: 0.8875465051527184
  stderr: 0.007394001765561138
- name: gamma_q.all.ratio_1.q_34
  value: 0.8873949641041616
  stderr: 0.0075755494086842965
- name: gamma_q.all.ratio_1.q_35
  value: 0.8959185171116539
  stderr: 0.006873900370041243
- name: gamma_q.all.ratio_1.q_36
  value: 0.8707474076706704
  stderr: 0.009026743322363025
- name: gamma_q.all.ratio_1.q_37
  value: 0.8853642194048713
  stderr: 0.009027434997092092
- name: gamma_q.all.ratio_1.q_38
  value: 0.8937218714469403
  stderr: 0.004995759139668975
- name: gamma_q.all.ratio_1.q_39
  value: 0.8727041996049796
  stderr: 0.005396859915004522
- name: gamma_q.all.ratio_1.q_40
  value: 0.8913553014505557
  stderr: 0.005909724357820947
- name: gamma_q.all.ratio_1.q_41
  value: 0.8861168731754946
  stderr: 0.008424690679707634
- name: gamma_q.all.ratio_1.q_42
  value: 0.8764111614499243
  stderr: 0.012262335310114223
- name: gamma_q.all.ratio_1.q_43
  value: 0.875963735025096
  stderr: 0.009208419233094189
- name: gamma_q.all.ratio_1.q_44
  value: 0.8841284900336067
  stderr: 0.008916135922625702
- name: gamma_q.all.ratio_1.q_45
  value: 0.9001893525810267
  stderr: 0.008681268124318357
- name: gamma_q.all.ratio_1.q_46
  value: 0.8915488471626027
  stderr: 0.01008848446338085
- name: gamma_q.all.ratio_1.q_47
  value: 0.8784049279677725
  stderr: 0.008734307576385473
- name: gamma_q.all.ratio_1.q_48
  value: 0.8950761326252809
  stderr: 0.011622988078314009
- name: gamma_q.all.ratio_1.q_49
  value: 0.8865808932808596
  stderr: 0.008530481867734174
- name: gamma_q.all.ratio_1.q_50
  value: 0.8808150941623817
  stderr: 0.010304783983786677
- name: gamma_q.all.ratio_1.q_51
  value: 0.8825038401852371
  stderr: 0.010704245228115304
- name: gamma_q.all.ratio_1.q_52
  value: 0.8850048185403608
  stderr: 0.007955614190093495
- name: gamma_q.all.ratio_1.q_53
  value: 0.8850284393455556
  stderr: 0.011417192508183361
- name: gamma_q.all.ratio_1.q_54
  value: 0.8718541835325616
  stderr: 0.010583473106096633
- name: gamma_q.all.ratio_1.q_55
  value: 0.8697151772870101
  stderr: 0.009338807792020044
- name: gamma_q.all.ratio_1.q_56
  value: 0.8712970168015935
  stderr: 0.010569057787666114
- name: gamma_q.all.ratio_1.q_57
  value: 0.8846606579998916
  stderr: 0.012331134094097565
- name: gamma_q.all.ratio_1.q_58
  value: 0.8908463927573947
  stderr: 0.007331610936554999
- name: gamma_q.all.ratio_1.q_59
  value: 0.8862658552902247
  stderr: 0.014006622786187403
- name: gamma_q.all.ratio_1.q_60
  value: 0.8905285782716842
  stderr: 0.0028490760103383533
- name: gamma_q.wall_to_wall.ratio_1.q_0
  value: 0.7887527137857674
  stderr: 0.00878236751164347
- name: gamma_q.wall_to_wall.ratio_1.q_1
  value: 0.777834920262155
  stderr: 0.008785550621996673
- name: gamma_q.wall_to_wall.ratio_1.q_2
  value: 0.7639861712616716
  stderr: 0.00879292879512603
- name: gamma_q.wall_to_wall.ratio_1.q_3
  value: 0.7615344181217414
  stderr: 0.008077228426592153
- name: gamma_q.wall_to_wall.ratio_1.q_4
  value: 0.8005300367176048
  stderr: 0.010951800032649598
- name: gamma_q.wall_to_wall.ratio_1.q_5
  value: 0.8073582765199029
  stderr: 0.008938393184665482
- name: gamma_q.wall_to_wall.ratio_1.q_6
  value: 0.8183087782425394
  stderr: 0.011098153985366826
- name: gamma_q.wall_to_wall.ratio_1.q_7
  value: 0.8330952553457687
  stderr: 0.008286871239827956
- name: gamma_q.wall_to_wall.ratio_1.q_8
  value: 0.848308999897147
  stderr: 0.009046093118174354
- name: gamma_q.wall_to_wall.ratio_1.q_9
  value: 0.8623516453631305
  stderr: 0.01016718913722066
- name: gamma_q.wall_to_wall.ratio_1.q_10
  value: 0.8596869910133148
  stderr: 0.01343663154560841
- name: gamma_q.wall_to_wall.ratio_1.q_11
  value: 0.8633547585400759
  stderr: 0.009841631431235833
- name: gamma_q.wall_to_wall.ratio_1.q_12
  value: 0.8783853720650554
  stderr: 0.008923486548519596
- name: gamma_q.wall_to_wall.ratio_1.q_13
  value: 0.8739118706486545
  stderr: 0.015330028661213616
- name: gamma_q.wall_to_wall.ratio_1.q_14
  value: 0.8875933973286348
  stderr: 0.009235339779546438
- name: gamma_q.wall_to_wall.ratio_1.q_15
  value: 0.8775364724738794
  stderr: 0.009047551067608775
- name: gamma_q.wall_to_wall.ratio_1.q_16
  value: 0.8878833108666015
  stderr: 0.0101142439884887
- name: gamma_q.wall_to_wall.ratio_1.q_17
  value: 0.8865176199507703
  stderr: 0.012679560840719058
- name: gamma_q.wall_to_wall.ratio_1.q_18
  value: 0.8653320602963548
  stderr: 0.011139860709424415
- name: gamma_q.wall_to_wall.ratio_1.q_19
  value: 0.871742898099656
  stderr: 0.010100722356532876
- name: gamma_q.wall_to_wall.ratio_1.q_20
  value: 0.8705415747675119
  stderr: 0.012878407900925436
- name: gamma_q.wall_to_wall.ratio_1.q_21
  value: 0.8759979750197162
  stderr: 0.01078739223740444
- name: gamma_q.wall_to_wall.ratio_1.q_22
  value: 0.880925389856583
  stderr: 0.009849979854574295
- name: gamma_q.wall_to_wall.ratio_1.q_23
  value: 0.8858179511263218
  stderr: 0.012442776307520897
- name: gamma_q.wall_to_wall.ratio_1.q_24
  value: 0.9127118413749318
  stderr: 0.01224323408495984
- name: gamma_q.wall_to_wall.ratio_1.q_25
  value: 0.8958171670598074
  stderr: 0.016641979252574105
- name: gamma_q.wall_to_wall.ratio_1.q_26
  value: 0.9147989103179217
  stderr: 0.011692079277167613
- name: gamma_q.wall_to_wall.ratio_1.q_27
  value: 0.8817647169877977
  stderr: 0.009074911316772027
- name: gamma_q.wall_to_wall.ratio_1.q_28
  value: 0.8841814649133729
  stderr: 0.013292173108431738
- name: gamma_q.wall_to_wall.ratio_1.q_29
  value: 0.8825811399543333
  stderr: 0.013321317015152493
- name: gamma_q.wall_to_wall.ratio_1.q_30
  value: 0.888575164013859
  stderr: 0.009243828552852437
- name: gamma_q.wall_to_wall.ratio_1.q_31
  value: 0.8919931271258705
  stderr: 0.011729611340521683
- name: gamma_q.wall_to_wall.ratio_1.q_32
  value: 0.8958162373857288
  stderr: 0.010070616259262085
- name: gamma_q.wall_to_wall.ratio_1.q_33
  value: 0.8699457146282688
  stderr: 0.014210321434073744
- name: gamma_q.wall_to_wall.ratio_1.q_34
  value: 0.862254388217893
  stderr: 0.012185231909145899
- name: gamma_q.wall_to_wall.ratio_1.q_35
  value: 0.8863321942644939
  stderr: 0.00956116627560577
- name: gamma_q.wall_to_wall.ratio_1.q_36
  value: 0.8733220014946532
  stderr: 0.010517247033779025
- name: gamma_q.wall_to_wall.ratio_1.q_37
  value: 0.8751943482767565
  stderr: 0.01022106043120031
- name: gamma_q.wall_to_wall.ratio_1.q_38
  value: 0.8655496204271987
  stderr: 0.007601227431874622
- name: gamma_q.wall_to_wall.ratio_1.q_39
  value: 0.8867066753842902
  stderr: 0.013317119699744279
- name: gamma_q.wall_to_wall.ratio_1.q_40
  value: 0.8929752744042806
  stderr: 0.013522599595963873
- name: gamma_q.wall_to_wall.ratio_1.q_41
  value: 0.8887046362475998
  stderr: 0.013320493042066577
- name: gamma_q.wall_to_wall.ratio_1.q_42
  value: 0.871646053746889
  stderr: 0.01830387962144002
- name: gamma_q.wall_to_wall.ratio_1.q_43
  value: 0.8721578620646736
  stderr: 0.011468765877437705
- name: gamma_q.wall_to_wall.ratio_1.q_44
  value: 0.8971850478804976
  stderr: 0.010850838066461012
- name: gamma_q.wall_to_wall.ratio_1.q_45
  value: 0.8955728691943904
  stderr: 0.014159241919364428
- name: gamma_q.wall_to_wall.ratio_1.q_46
  value: 0.8959913867879911
  stderr: 0.01443060726965793
- name: gamma_q.wall_to_wall.ratio_1.q_47
  value: 0.8767639432997096
  stderr: 0.010867774996044514
- name: gamma_q.wall_to_wall.ratio_1.q_48
  value: 0.8786724856053648
  stderr: 0.014890585007881539
- name: gamma_q.wall_to_wall.ratio_1.q_49
  value: 0.8978484810979417
  stderr: 0.016634719019013536
- name: gamma_q.wall_to_wall.ratio_1.q_50
  value: 0.8560989828657991
  stderr: 0.010692927601046684
- name: gamma_q.wall_to_wall.ratio_1.q_51
  value: 0.8724298851867199
  stderr: 0.015361108409684236
- name: gamma_q.wall_to_wall.ratio_1.q_52
  value: 0.8876192981659583
  stderr: 0.01206168435650383
- name: gamma_q.wall_to_wall.ratio_1.q_53
  value: 0.8672820237170381
  stderr: 0.013026710364259878
- name: gamma_q.wall_to_wall.ratio_1.q_54
  value: 0.8713471456364665
  stderr: 0.015554133295457219
- name: gamma_q.wall_to_wall.ratio_1.q_55
  value: 0.8783524036284642
  stderr: 0.017169192487880253
- name: gamma_q.wall_to_wall.ratio_1.q_56
  value: 0.8661253820764803
  stderr: 0.01681371651989815
- name: gamma_q.wall_to_wall.ratio_1.q_57
  value: 0.8810645716066723
  stderr: 0.018146320957146193
- name: gamma_q.wall_to_wall.ratio_1.q_58
  value: 0.8937115340759104
  stderr: 0.01403707111145814
- name: gamma_q.wall_to_wall.ratio_1.q_59
  value: 0.8854972494607225
  stderr: 0.01844537478265406
- name: gamma_q.wall_to_wall.ratio_1.q_60
  value: 0.8904769069532468
  stderr: 0.004036573104113426
- name: plateau_energy_a.ratio_5
  value: 1.1831967583392158
  stderr: 0.0037600825462608093
- name: plateau_energy_b.ratio_5
  value: 1.411915561708458
  stderr: 0.007447075932741596
- name: plateau_gamma.ratio_5
  value: 0.838008157447825
  stderr: 0.002494615716314687
  headline: true
- name: plateau_gamma_wall_to_wall.ratio_5
  value: 0.834043829461366
  stderr: 0.003447901342286672
  headline: true
- name: wall_to_wall_minus_all.ratio_5
  value: -0.0038928592337819368
  stderr: 0.0028745368630539447
  headline: true
- name: gamma_q.all.ratio_5.q_0
  value: 0.19844981886082763
  stderr: 0.0008159646793269547
- name: gamma_q.all.ratio_5.q_1
  value: 0.3214105188922521
  stderr: 0.001220383688286901
- name: gamma_q.all.ratio_5.q_2
  value: 0.47510525096278133
  stderr: 0.002815690533647207
- name: gamma_q.all.ratio_5.q_3
  value: 0.6048393654290366
  stderr: 0.004196478796594205
- name: gamma_q.all.ratio_5.q_4
  value: 0.6997036180679294
  stderr: 0.006078912157861579
- name: gamma_q.all.ratio_5.q_5
  value: 0.7608637876033129
  stderr: 0.006216161764702193
- name: gamma_q.all.ratio_5.q_6
  value: 0.797231178891282
  stderr: 0.005341899493099179
- name: gamma_q.all.ratio_5.q_7
  value: 0.8224782938932279
  stderr: 0.006835060437856876
- name: gamma_q.all.ratio_5.q_8
  value: 0.8237833429793129
  stderr: 0.008332654975029701
- name: gamma_q.all.ratio_5.q_9
  value: 0.8212764826293523
  stderr: 0.0068572743937813365
- name: gamma_q.all.ratio_5.q_10
  value: 0.8324649783824898
  stderr: 0.00941296701314601
- name: gamma_q.all.ratio_5.q_11
  value: 0.8373204405633226
  stderr: 0.006381269321092437
- name: gamma_q.all.ratio_5.q_12
  value: 0.8354239843450116
  stderr: 0.006070735373844864
- name: gamma_q.all.ratio_5.q_13
  value: 0.8311285330089557
  stderr: 0.005756117864084416
- name: gamma_q.all.ratio_5.q_14
  value: 0.8385278732070883
  stderr: 0.0047614540445624085
- name: gamma_q.all.ratio_5.q_15
  value: 0.8344178599076605
  stderr: 0.005613699032505472
- name: gamma_q.all.ratio_5.q_16
  value: 0.8365189164243866
  stderr: 0.007571722530482566
- name: gamma_q.all.ratio_5.q_17
  value: 0.8298217306721614
  stderr: 0.008241961689411957
- name: gamma_q.all.ratio_5.q_18
  value: 0.8306010741971784
  stderr: 0.008653088898445327
- name: gamma_q.all.ratio_5.q_19
  value: 0.8349165144468562
  stderr: 0.005689456373515926
- name: gamma_q.all.ratio_5.q_20
  value: 0.8326350012460637
  stderr: 0.00764252244026246
- name: gamma_q.all.ratio_5.q_21
  value: 0.8426986243558036
  stderr: 0.0066268770964360395
- name: gamma_q.all.ratio_5.q_22
  value: 0.8480727611652464
  stderr: 0.00812663926961005
- name: gamma_q.all.ratio_5.q_23
  value: 0.8450426648602497
  stderr: 0.00894034168718406
- name: gamma_q.all.ratio_5.q_24
  value: 0.8459839305357989
  stderr: 0.00704233471320085
- name: gamma_q.all.ratio_5.q_25
  value: 0.8270057164552489
  stderr: 0.007405413277583546
- name: gamma_q.all.ratio_5.q_26
  value: 0.821797720359091
  stderr: 0.005763001749354953
- name: gamma_q.all.ratio_5.q_27
  value: 0.8234501203824616
  stderr: 0.007246874189711083
- name: gamma_q.all.ratio_5.q_28
  value: 0.8389597938261432
  stderr: 0.00701135850524377
- name: gamma_q.all.ratio_5.q_29
  value: 0.8337443960452481
  stderr: 0.006749694474456095
- name: gamma_q.all.ratio_5.q_30
  value: 0.8483281716492365
  stderr: 0.00972359461652164
- name: gamma_q.all.ratio_5.q_31
  value: 0.8318153411797722
  stderr: 0.009622429928966104
- name: gamma_q.all.ratio_5.q_32
  value: 0.8340215574698214
  stderr: 0.00940436786542409
- name: gamma_q.all.ratio_5.q_33
  value: 0.8504611451527841
  stderr: 0.009797198851210257
- name: gamma_q.all.ratio_5.q_34
  value: 0.8442942712218531
  stderr: 0.008340664158952482
- name: gamma_q.all.ratio_5.q_35
  value: 0.8479602321900171
  stderr: 0.008898805988105978
- name: gamma_q.all.ratio_5.q_36
  value: 0.8285278815757425
  stderr: 0.008685836453626281
- name: gamma_q.all.ratio_5.q_37
  value: 0.8400581133874355
  stderr: 0.00894547212840677
- name: gamma_q.all.ratio_5.q_38
  value: 0.8391946555759769
  stderr: 0.009979502001380971
- name: gamma_q.all.ratio_5.q_39
  value: 0.8437264990860589
  stderr: 0.008728394919412573
- name: gamma_q.all.ratio_5.q_40
  value: 0.8297156251475934
  stderr: 0.0074778371158433585
- name: gamma_q.all.ratio_5.q_41
  value: 0.8250935701229616
  stderr: 0.006921397912922559
- name: gamma_q.all.ratio_5.q_42
  value: 0.83845930793667
  stderr: 0.008877302867025316
- name: gamma_q.all.ratio_5.q_43
  value: 0.8200738490813502
  stderr: 0.008984596161888294
- name: gamma_q.all.ratio_5.q_44
  value: 0.8279687243330894
  stderr: 0.008226215918568699
- name: gamma_q.all.ratio_5.q_45
  value: 0.8146606076472365
  stderr: 0.008724652237779521
- name: gamma_q.all.ratio_5.q_46
  value: 0.8358894967159769
  stderr: 0.010169944854484496
- name: gamma_q.all.ratio_5.q_47
  value: 0.8249185556431442
  stderr: 0.009447474117419405
- name: gamma_q.all.ratio_5.q_48
  value: 0.8432481864631055
  stderr: 0.009026619721782557
- name: gamma_q.all.ratio_5.q_49
  value: 0.8511761750443434
  stderr: 0.009831042117478142
- name: gamma_q.all.ratio_5.q_50
  value: 0.8768032620883577
  stderr: 0.011360082341388055
- name: gamma_q.all.ratio_5.q_51
  value: 0.8540376071469755
  stderr: 0.0070660515148522896
- name: gamma_q.all.ratio_5.q_52
  value: 0.8326223641637375
  stderr: 0.011099256524864579
- name: gamma_q.all.ratio_5.q_53
  value: 0.8432904752459821
  stderr: 0.007836427958742674
- name: gamma_q.all.ratio_5.q_54
  value: 0.8509300655395866
  stderr: 0.008349310642111763
- name: gamma_q.all.ratio_5.q_55
  value: 0.8355305321539669
  stderr: 0.01090681709330742
- name: gamma_q.all.ratio_5.q_56
  value: 0.8363632558522853
  stderr: 0.011788918168210285
- name: gamma_q.all.ratio_5.q_57
  value: 0.8608751519152661
  stderr: 0.008362306405644511
- name: gamma_q.all.ratio_5.q_58
  value: 0.8505012019334949
  stderr: 0.009477290853052803
- name: gamma_q.all.ratio_5.q_59
  value: 0.8536070424403006
  stderr: 0.013039701965178813
- name: gamma_q.all.ratio_5.q_60
  value: 0.8404679061819024
  stderr: 0.0021654051938952736
- name: gamma_q.wall_to_wall.ratio_5.q_0
  value: 0.19268469206266106
  stderr: 0.0019426127133283287
- name: gamma_q.wall_to_wall.ratio_5.q_1
  value: 0.29158623685687896
  stderr: 0.002764075347348129
- name: gamma_q.wall_to_wall.ratio_5.q_2
  value: 0.4074739133852838
  stderr: 0.003643833461899555
- name: gamma_q.wall_to_wall.ratio_5.q_3
  value: 0.5301991429826368
  stderr: 0.00690990553745627
- name: gamma_q.wall_to_wall.ratio_5.q_4
  value: 0.6362703450734342
  stderr: 0.009987211789875237
- name: gamma_q.wall_to_wall.ratio_5.q_5
  value: 0.6977848352117934
  stderr: 0.00872294219367979
- name: gamma_q.wall_to_wall.ratio_5.q_6
  value: 0.7327498934813085
  stderr: 0.01218724500719644
- name: gamma_q.wall_to_wall.ratio_5.q_7
  value: 0.7831563385377815
  stderr: 0.009941523018607186
- name: gamma_q.wall_to_wall.ratio_5.q_8
  value: 0.7897609746438278
  stderr: 0.011492971454996935
- name: gamma_q.wall_to_wall.ratio_5.q_9
  value: 0.7759217743103153
  stderr: 0.009373357410169468
- name: gamma_q.wall_to_wall.ratio_5.q_10
  value: 0.8003842317412696
  stderr: 0.011918955736546973
- name: gamma_q.wall_to_wall.ratio_5.q_11
  value: 0.816055799524608
  stderr: 0.010970552614153643
- name: gamma_q.wall_to_wall.ratio_5.q_12
  value: 0.8197204639249608
  stderr: 0.009925692842119001
- name: gamma_q.wall_to_wall.ratio_5.q_13
  value: 0.8088563065199681
  stderr: 0.0110227874684928
- name: gamma_q.wall_to_wall.ratio_5.q_14
  value: 0.8275295707856041
  stderr: 0.007855301065805193
- name: gamma_q.wall_to_wall.ratio_5.q_15
  value: 0.8130867025324835
  stderr: 0.012372385055977998
- name: gamma_q.wall_to_wall.ratio_5.q_16
  value: 0.8188993956315181
  stderr: 0.014492169955515118
- name: gamma_q.wall_to_wall.ratio_5.q_17
  value: 0.8265987415736358
  stderr: 0.007968718587292714
- name: gamma_q.wall_to_wall.ratio_5.q_18
  value: 0.8268128326847455
  stderr: 0.011846755027483806
- name: gamma_q.wall_to_wall.ratio_5.q_19
  value: 0.8258501317440758
  stderr: 0.0080387174655489
- name: gamma_q.wall_to_wall.ratio_5.q_20
  value: 0.8250032458243418
  stderr: 0.009033866817267602
- name: gamma_q.wall_to_wall.ratio_5.q_21
  value: 0.837111415159764
  stderr: 0.009091014734576708
- name: gamma_q.wall_to_wall.ratio_5.q_22
  value: 0.8543442390987089
  stderr: 0.01064091086235809
- name: gamma_q.wall_to_wall.ratio_5.q_23
  value: 0.828031055876565
  stderr: 0.011734941028107834
- name: gamma_q.wall_to_wall.ratio_5.q_24
  value: 0.845201546069968
  stderr: 0.009067825045236564
- name: gamma_q.wall_to_wall.ratio_5.q_25
  value: 0.8314609454692775
  stderr: 0.009347597255374472
- name: gamma_q.wall_to_wall.ratio_5.q_26
  value: 0.8180745931043817
  stderr: 0.008712605761909683
- name: gamma_q.wall_to_wall.ratio_5.q_27
  value: 0.8169751752576093
  stderr: 0.011567612937204957
- name: gamma_q.wall_to_wall.ratio_5.q_28
  value: 0.8277338788558738
  stderr: 0.010632188460803037
- name: gamma_q.wall_to_wall.ratio_5.q_29
  value: 0.8247958209688433
  stderr: 0.009472190881501943
- name: gamma_q.wall_to_wall.ratio_5.q_30
  value: 0.8462448607810986
  stderr: 0.01630018642920597
- name: gamma_q.wall_to_wall.ratio_5.q_31
  value: 0.8147508519543452
  stderr: 0.013612319809929576
- name: gamma_q.wall_to_wall.ratio_5.q_32
  value: 0.8167433646318305
  stderr: 0.009300305192665646
- name: gamma_q.wall_to_wall.ratio_5.q_33
  value: 0.8668404000880972
  stderr: 0.00929711038501701
- name: gamma_q.wall_to_wall.ratio_5.q_34
  value: 0.8392021616883909
  stderr: 0.012910568244313317
- name: gamma_q.wall_to_wall.ratio_5.q_35
  value: 0.8522176107603453
  stderr: 0.011490619853972874
- name: gamma_q.wall_to_wall.ratio_5.q_36
  value: 0.8350332112211707
  stderr: 0.015787976330012093
- name: gamma_q.wall_to_wall.ratio_5.q_37
  value: 0.8401081823299572
  stderr: 0.016367419729912878
- name: gamma_q.wall_to_wall.ratio_5.q_38
  value: 0.8323766480179007
  stderr: 0.015149424225088231
- name: gamma_q.wall_to_wall.ratio_5.q_39
  value: 0.8437909145436885
  stderr: 0.013180662530820278
- name: gamma_q.wall_to_wall.ratio_5.q_40
  value: 0.8264900155477414
  stderr: 0.011014268223887567
- name: gamma_q.wall_to_wall.ratio_5.q_41
  value: 0.8121648001737948
  stderr: 0.009420727793526729
- name: gamma_q.wall_to_wall.ratio_5.q_42
  value: 0.8203225536157246
  stderr: 0.010954581523620818
- name: gamma_q.wall_to_wall.ratio_5.q_43
  value: 0.8139087086522238
  stderr: 0.011469068569315547
- name: gamma_q.wall_to_wall.ratio_5.q_44
  value: 0.8377848963733365
  stderr: 0.011921193139779561
- name: gamma_q.wall_to_wall.ratio_5.q_45
  value: 0.8227808120927783
  stderr: 0.015060931720523717
- name: gamma_q.wall_to_wall.ratio_5.q_46
  value: 0.8378998634727525
  stderr: 0.01828955710547357
- name: gamma_q.wall_to_wall.ratio_5.q_47
  value: 0.8238882228697967
  stderr: 0.01394567613196916
- name: gamma_q.wall_to_wall.ratio_5.q_48
  value: 0.8532582483144545
  stderr: 0.013425275567926793
- name: gamma_q.wall_to_wall.ratio_5.q_49
  value: 0.8483892206242268
  stderr: 0.014631333276251567
- name: gamma_q.wall_to_wall.ratio_5.q_50
  value: 0.8596234643694616
  stderr: 0.011737178867947637
- name: gamma_q.wall_to_wall.ratio_5.q_51
  value: 0.8351824438227727
  stderr: 0.009726599091012818
- name: gamma_q.wall_to_wall.ratio_5.q_52
  value: 0.8374309094678448
  stderr: 0.013794008677307866
- name: gamma_q.wall_to_wall.ratio_5.q_53
  value: 0.8489010649397881
  stderr: 0.01136012299833637
- name: gamma_q.wall_to_wall.ratio_5.q_54
  value: 0.8644931627275693
  stderr: 0.016559587106606044
- name: gamma_q.wall_to_wall.ratio_5.q_55
  value: 0.8296311606747105
  stderr: 0.01418763590847455
- name: gamma_q.wall_to_wall.ratio_5.q_56
  value: 0.8322117455347237
  stderr: 0.019943154364919252
- name: gamma_q.wall_to_wall.ratio_5.q_57
  value: 0.8584422172632838
  stderr: 0.012387246354550959
- name: gamma_q.wall_to_wall.ratio_5.q_58
  value: 0.8455611059248714
  stderr: 0.01759018640103222
- name: gamma_q.wall_to_wall.ratio_5.q_59
  value: 0.8648446755806806
  stderr: 0.019938933513296807
- name: gamma_q.wall_to_wall.ratio_5.q_60
  value: 0.838501443900855
  stderr: 0.003931338733573794
- name: plateau_energy_a.ratio_25
  value: 4.822804966430251
  stderr: 0.018682201526959017
- name: plateau_energy_b.ratio_25
  value: 6.1253206524678045
  stderr: 0.021058081580765747
- name: plateau_gamma.ratio_25
  value: 0.7873555100314972
  stderr: 0.001767198903324834
  headline: true
- name: plateau_gamma_wall_to_wall.ratio_25
  value: 0.7893580207046454
  stderr: 0.002091728158874796
  headline: true
- name: wall_to_wall_minus_all.ratio_25
  value: 0.001997647308041646
  stderr: 0.0018246975741069795
  headline: true
- name: gamma_q.all.ratio_25.q_0
  value: 0.045699551394177716
  stderr: 0.0002497506394855813
- name: gamma_q.all.ratio_25.q_1
  value: 0.14417899864761632
  stderr: 0.0006153252078378235
- name: gamma_q.all.ratio_25.q_2
  value: 0.28133610461346753
  stderr: 0.0022121084780224185
- name: gamma_q.all.ratio_25.q_3
  value: 0.43192435812234586
  stderr: 0.0026825841450881425
- name: gamma_q.all.ratio_25.q_4
  value: 0.5560978632172395
  stderr: 0.0031741797628840654
- name: gamma_q.all.ratio_25.q_5
  value: 0.6403777635888461
  stderr: 0.00509831327693379
- name: gamma_q.all.ratio_25.q_6
  value: 0.6924927765173611
  stderr: 0.003908873140829767
- name: gamma_q.all.ratio_25.q_7
  value: 0.7196790468662925
  stderr: 0.006832943227027738
- name: gamma_q.all.ratio_25.q_8
  value: 0.740602923286831
  stderr: 0.006508386675842112
- name: gamma_q.all.ratio_25.q_9
  value: 0.7417998643153124
  stderr: 0.0063307772599281095
- name: gamma_q.all.ratio_25.q_10
  value: 0.7564666539830366
  stderr: 0.005521416162799243
- name: gamma_q.all.ratio_25.q_11
  value: 0.7553897654259973
  stderr: 0.0068311345348794714
- name: gamma_q.all.ratio_25.q_12
  value: 0.7594201358474892
  stderr: 0.008270625036060962
- name: gamma_q.all.ratio_25.q_13
  value: 0.7689662874667124
  stderr: 0.006052390182395478
- name: gamma_q.all.ratio_25.q_14
  value: 0.7540611278830135
  stderr: 0.005691804051903625
- name: gamma_q.all.ratio_25.q_15
  value: 0.770782291557294
  stderr: 0.006701394470564903
- name: gamma_q.all.ratio_25.q_16
  value: 0.7707172463526359
  stderr: 0.0051936595068346365
- name: gamma_q.all.ratio_25.q_17
  value: 0.7691283930757978
  stderr: 0.006665250738439806
- name: gamma_q.all.ratio_25.q_18
  value: 0.7697900295954938
  stderr: 0.0072342771040463695
- name: gamma_q.all.ratio_25.q_19
  value: 0.7760997365332509
  stderr: 0.008848549249405853
- name: gamma_q.all.ratio_25.q_20
  value: 0.7783046550487693
  stderr: 0.008590222462401645
- name: gamma_q.all.ratio_25.q_21
  value: 0.7858329980630571
  stderr: 0.00707168960051979
- name: gamma_q.all.ratio_25.q_22
  value: 0.7937450749778521
  stderr: 0.008759047000118257
- name: gamma_q.all.ratio_25.q_23
  value: 0.7915559915173692
  stderr: 0.006335488726957621
- name: gamma_q.all.ratio_25.q_24
  value: 0.7769633994055637
  stderr: 0.007979822268531804
- name: gamma_q.all.ratio_25.q_25
  value: 0.7851887244944536
  stderr: 0.007829595983645864
- name: gamma_q.all.ratio_25.q_26
  value: 0.7769371152616329
  stderr: 0.005979202812956175
- name: gamma_q.all.ratio_25.q_27
  value: 0.7644659697022076
  stderr: 0.007491541732737959
- name: gamma_q.all.ratio_25.q_28
  value: 0.7976108431657546
  stderr: 0.010227678870600387
- name: gamma_q.all.ratio_25.q_29
  value: 0.788490034002513
  stderr: 0.007038339153882839
- name: gamma_q.all.ratio_25.q_30
  value: 0.7883517524620228
  stderr: 0.006865005915407667
- name: gamma_q.all.ratio_25.q_31
  value: 0.7945824788798862
  stderr: 0.0092572280610258
- name: gamma_q.all.ratio_25.q_32
  value: 0.793018752547048
  stderr: 0.009545062976855706
- name: gamma_q.all.ratio_25.q_33
  value: 0.7901871596237853
  stderr: 0.007924967459184631
- name: gamma_q.all.ratio_25.q_34
  value: 0.7894073533871235
  stderr: 0.006885386174494305
- name: gamma_q.all.ratio_25.q_35
  value: 0.7691632132194521
  stderr: 0.007195822018034934
- name: gamma_q.all.ratio_25.q_36
  value: 0.8001769030101017
  stderr: 0.00873785711102222
- name: gamma_q.all.ratio_25.q_37
  value: 0.8063162777114901
  stderr: 0.011683339851017447
- name: gamma_q.all.ratio_25.q_38
  value: 0.7875653926906419
  stderr: 0.012507600178729428
- name: gamma_q.all.ratio_25.q_39
  value: 0.8048532922128718
  stderr: 0.010675485829290503
- name: gamma_q.all.ratio_25.q_40
  value: 0.7857877808116783
  stderr: 0.011774885386346374
- name: gamma_q.all.ratio_25.q_41
  value: 0.7943098498713159
  stderr: 0.007465921060297865
- name: gamma_q.all.ratio_25.q_42
  value: 0.7796135813058778
  stderr: 0.009278551888060286
- name: gamma_q.all.ratio_25.q_43
  value: 0.7844735962383562
  stderr: 0.009456436075876288
- name: gamma_q.all.ratio_25.q_44
  value: 0.7914599059726625
  stderr: 0.00968921018216121
- name: gamma_q.all.ratio_25.q_45
  value: 0.7830197593628608
  stderr: 0.011953445453617234
- name: gamma_q.all.ratio_25.q_46
  value: 0.7956802312080984
  stderr: 0.014767573631701267
- name: gamma_q.all.ratio_25.q_47
  value: 0.7992043919238299
  stderr: 0.012202617862388437
- name: gamma_q.all.ratio_25.q_48
  value: 0.788272052306159
  stderr: 0.010452094480951087
- name: gamma_q.all.ratio_25.q_49
  value: 0.8009933698957208
  stderr: 0.011186755257741559
- name: gamma_q.all.ratio_25.q_50
  value: 0.7677315860308782
  stderr: 0.01091139784607721
- name: gamma_q.all.ratio_25.q_51
  value: 0.7887471581228614
  stderr: 0.008310192685077477
- name: gamma_q.all.ratio_25.q_52
  value: 0.7911033998403059
  stderr: 0.011330372417672116
- name: gamma_q.all.ratio_25.q_53
  value: 0.7794809893875722
  stderr: 0.010112324826070686
- name: gamma_q.all.ratio_25.q_54
  value: 0.7779150593675336
  stderr: 0.01263112171272941
- name: gamma_q.all.ratio_25.q_55
  value: 0.7869683957477857
  stderr: 0.012682397877105244
- name: gamma_q.all.ratio_25.q_56
  value: 0.7757494873665297
  stderr: 0.01441067154741271
- name: gamma_q.all.ratio_25.q_57
  value: 0.7879636789648512
  stderr: 0.00996940985722525
- name: gamma_q.all.ratio_25.q_58
  value: 0.8005158364257339
  stderr: 0.014356594043228182
- name: gamma_q.all.ratio_25.q_59
  value: 0.7865210200877514
  stderr: 0.009136220396596098
- name: gamma_q.all.ratio_25.q_60
  value: 0.7909073664289955
  stderr: 0.003193541203180559
- name: gamma_q.wall_to_wall.ratio_25.q_0
  value: 0.046602057426753635
  stderr: 0.0006206257717366674
- name: gamma_q.wall_to_wall.ratio_25.q_1
  value: 0.13184285760701472
  stderr: 0.0015174392624828273
- name: gamma_q.wall_to_wall.ratio_25.q_2
  value: 0.2482142545345999
  stderr: 0.0033061094872212067
- name: gamma_q.wall_to_wall.ratio_25.q_3
  value: 0.3931631865280707
  stderr: 0.006444616024728213
- name: gamma_q.wall_to_wall.ratio_25.q_4
  value: 0.5221889102945902
  stderr: 0.006039386926102613
- name: gamma_q.wall_to_wall.ratio_25.q_5
  value: 0.6152449931840683
  stderr: 0.010590647131283108
- name: gamma_q.wall_to_wall.ratio_25.q_6
  value: 0.6544952103732931
  stderr: 0.007983612438860095
- name: gamma_q.wall_to_wall.ratio_25.q_7
  value: 0.6961727068309356
  stderr: 0.010644064235696851
- name: gamma_q.wall_to_wall.ratio_25.q_8
  value: 0.738637645456889
  stderr: 0.011573578805967297
- name: gamma_q.wall_to_wall.ratio_25.q_9
  value: 0.733317950255144
  stderr: 0.01135402387102666
- name: gamma_q.wall_to_wall.ratio_25.q_10
  value: 0.7435399248320279
  stderr: 0.0136423816727883
- name: gamma_q.wall_to_wall.ratio_25.q_11
  value: 0.7583121817930957
  stderr: 0.011253090158509513
- name: gamma_q.wall_to_wall.ratio_25.q_12
  value: 0.7548076303255299
  stderr: 0.011198845346785011
- name: gamma_q.wall_to_wall.ratio_25.q_13
  value: 0.7685939057891248
  stderr: 0.009595203360221903
- name: gamma_q.wall_to_wall.ratio_25.q_14
  value: 0.7493112784849651
  stderr: 0.01047945579567363
- name: gamma_q.wall_to_wall.ratio_25.q_15
  value: 0.7736187475011227
  stderr: 0.010759564394444926
- name: gamma_q.wall_to_wall.ratio_25.q_16
  value: 0.777028371480914
  stderr: 0.009646847028179313
- name: gamma_q.wall_to_wall.ratio_25.q_17
  value: 0.7659103236308361
  stderr: 0.011830881778935907
- name: gamma_q.wall_to_wall.ratio_25.q_18
  value: 0.769214236299296
  stderr: 0.009785154508390239
- name: gamma_q.wall_to_wall.ratio_25.q_19
  value: 0.7808522223932508
  stderr: 0.012358264460375756
- name: gamma_q.wall_to_wall.ratio_25.q_20
  value: 0.7945127475282807
  stderr: 0.016860382780069468
- name: gamma_q.wall_to_wall.ratio_25.q_21
  value: 0.791307809654284
  stderr: 0.01355243980736089
- name: gamma_q.wall_to_wall.ratio_25.q_22
  value: 0.7664850049169901
  stderr: 0.011080153855143804
- name: gamma_q.wall_to_wall.ratio_25.q_23
  value: 0.7765435894817702
  stderr: 0.00957699596876841
- name: gamma_q.wall_to_wall.ratio_25.q_24
  value: 0.786887666329146
  stderr: 0.0144001523783356
- name: gamma_q.wall_to_wall.ratio_25.q_25
  value: 0.7937682309731477
  stderr: 0.012466429872956262
- name: gamma_q.wall_to_wall.ratio_25.q_26
  value: 0.7907181928941018
  stderr: 0.010179084282731158
- name: gamma_q.wall_to_wall.ratio_25.q_27
  value: 0.7683188969495421
  stderr: 0.009697454811770232
- name: gamma_q.wall_to_wall.ratio_25.q_28
  value: 0.8080259517652615
  stderr: 0.01095431746655232
- name: gamma_q.wall_to_wall.ratio_25.q_29
  value: 0.7705328756305689
  stderr: 0.011408456296276783
- name: gamma_q.wall_to_wall.ratio_25.q_30
  value: 0.7927591127731799
  stderr: 0.011809084751743925
- name: gamma_q.wall_to_wall.ratio_25.q_31
  value: 0.8056358932383069
  stderr: 0.010428648219381232
- name: gamma_q.wall_to_wall.ratio_25.q_32
  value: 0.7883587095889587
  stderr: 0.012407766574989442
- name: gamma_q.wall_to_wall.ratio_25.q_33
  value: 0.7931628326603958
  stderr: 0.016701259465931102
- name: gamma_q.wall_to_wall.ratio_25.q_34
  value: 0.7785682660769594
  stderr: 0.013318871436449777
- name: gamma_q.wall_to_wall.ratio_25.q_35
  value: 0.7624954989201664
  stderr: 0.011577535724122588
- name: gamma_q.wall_to_wall.ratio_25.q_36
  value: 0.7947036876039779
  stderr: 0.0129281576177929
- name: gamma_q.wall_to_wall.ratio_25.q_37
  value: 0.8085119143475695
  stderr: 0.012156814055258336
- name: gamma_q.wall_to_wall.ratio_25.q_38
  value: 0.8046662983490743
  stderr: 0.02017522354241835
- name: gamma_q.wall_to_wall.ratio_25.q_39
  value: 0.8184965340066196
  stderr: 0.010590238073236002
- name: gamma_q.wall_to_wall.ratio_25.q_40
  value: 0.8062413036967078
  stderr: 0.015914383649442507
- name: gamma_q.wall_to_wall.ratio_25.q_41
  value: 0.7988308206701248
  stderr: 0.01595838940619845
- name: gamma_q.wall_to_wall.ratio_25.q_42
  value: 0.7806960739548933
  stderr: 0.01474461015424526
- name: gamma_q.wall_to_wall.ratio_25.q_43
  value: 0.7959840084077852
  stderr: 0.013776223433751835
- name: gamma_q.wall_to_wall.ratio_25.q_44
  value: 0.7919673366272649
  stderr: 0.009582007137025934
- name: gamma_q.wall_to_wall.ratio_25.q_45
  value: 0.7842767201712052
  stderr: 0.015017555044502003
- name: gamma_q.wall_to_wall.ratio_25.q_46
  value: 0.8036829415963839
  stderr: 0.017442280239355536
- name: gamma_q.wall_to_wall.ratio_25.q_47
  value: 0.8066637279566847
  stderr: 0.016693119944755936
- name: gamma_q.wall_to_wall.ratio_25.q_48
  value: 0.7794020667874517
  stderr: 0.015211595133089615
- name: gamma_q.wall_to_wall.ratio_25.q_49
  value: 0.791512873968214
  stderr: 0.0165065036881551
- name: gamma_q.wall_to_wall.ratio_25.q_50
  value: 0.765060478599112
  stderr: 0.011855472770980416
- name: gamma_q.wall_to_wall.ratio_25.q_51
  value: 0.8018464184789184
  stderr: 0.010810652064600346
- name: gamma_q.wall_to_wall.ratio_25.q_52
  value: 0.8040936675470595
  stderr: 0.018109804841050667
- name: gamma_q.wall_to_wall.ratio_25.q_53
  value: 0.7692833903796655
  stderr: 0.021244365182300586
- name: gamma_q.wall_to_wall.ratio_25.q_54
  value: 0.7825627308783951
  stderr: 0.016811983202460173
- name: gamma_q.wall_to_wall.ratio_25.q_55
  value: 0.7857340443458863
  stderr: 0.016148315523579627
- name: gamma_q.wall_to_wall.ratio_25.q_56
  value: 0.7750724681607641
  stderr: 0.020921397547927698
- name: gamma_q.wall_to_wall.ratio_25.q_57
  value: 0.7856790282995054
  stderr: 0.016056465513982918
- name: gamma_q.wall_to_wall.ratio_25.q_58
  value: 0.7850164511669252
  stderr: 0.030063779702233555
- name: gamma_q.wall_to_wall.ratio_25.q_59
  value: 0.7970868287325034
  stderr: 0.011712502443301158
- name: gamma_q.wall_to_wall.ratio_25.q_60
  value: 0.7939331247187722
  stderr: 0.002679275062251683
- name: mean_l.ratio_5.q_0_3
  value: 3.0567849545046353
  stderr: 0.004854455902859873
- name: mean_l.ratio_5.q_3_10
  value: 7.432467419601952
  stderr: 0.007557570966536199
- name: mean_l.ratio_5.q_10_20
  value: 11.137111845695234
  stderr: 0.017181319976182757
- name: mean_l.ratio_5.q_20_40
  value: 14.032648109321798
  stderr: 0.015683842384077475
- name: mean_l.ratio_5.q_40_100000
  value: 15.780751045425426
  stderr: 0.019964268314090237
