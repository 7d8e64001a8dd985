target: fig2
quality: paper
seed: 11614121911727699552
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig2.yaml
overrides:
- seed=11614121911727699552
geometry:
  bins: 64.0
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  lx: 48.0
  lz: 64.0
statistics:
- name: bulk_gamma.gaussian.ratio_1
  value: 0.9173647625232291
  stderr: 0.001729590698229105
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.8720011369004472
  stderr: 0.0030166287320347192
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9633508282484434
  stderr: 0.0024681940624355536
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: -0.5709731081747239
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: -1.0124214851341218
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: -1.1535834828332145
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: -0.4450660025697226
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 1.9983534725173377
  stderr: 0.0026194393870970817
- name: wall_power.a.gaussian.ratio_1
  value: 1.6576505570314493
  stderr: 0.0064519300234631765
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 2.008047201836289
  stderr: 0.007279605877280569
- name: wall_power.b.gaussian.ratio_1
  value: 0.3385712655538318
  stderr: 0.0037459001470756107
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9291605716428694
  stderr: 0.0036111220559828065
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.05305596937942236
  stderr: 0.0022393346697742525
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.011795809119640288
  stderr: 0.00421502973339527
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 4.49786605067074
  stderr: 1.3916331016074834
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.011795809119640288
  stderr: 0.00421502973339527
- name: wall_density_ratio.gaussian.ratio_1
  value: 2.3995197339598127
  stderr: 0.0306083939220215
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.6611095417269277
  stderr: 0.00428622292955613
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8702975074009254
  stderr: 0.0014935680577524062
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8530125660113004
  stderr: 0.002708332134167466
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.900092957463156
  stderr: 0.0019412901113226516
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: -2.2427846315050144
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: 0.29007168240238956
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: -0.6246899709287693
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: -0.21178086210022243
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 1.9958827356751798
  stderr: 0.0035725477640456927
- name: wall_power.a.gaussian.ratio_5
  value: 1.3397924738729807
  stderr: 0.009398755617401989
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 1.9989420840572896
  stderr: 0.0055406993118554335
- name: wall_power.b.gaussian.ratio_5
  value: 3.3480553589928954
  stderr: 0.0281074361780311
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.32299400839762615
  stderr: 0.0017259871623001774
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: -0.015659904549040427
  stderr: 0.0022027829974776134
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.5473034990032992
  stderr: 0.002607851629032125
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: -0.028612834702425365
  stderr: 0.0040267081293683836
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.5473034990032992
  stderr: 0.002607851629032156
- name: wall_density_ratio.gaussian.ratio_5
  value: 3.8494711621659476
  stderr: 0.036772580242963274
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.6531701864970043
  stderr: 0.0025214268782141848
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.8207202226692518
  stderr: 0.0017822862383457972
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.8242428945116341
  stderr: 0.0024744236709609946
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.8323929364389284
  stderr: 0.0019422578719267905
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: 0.38647142542249446
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: 0.7187256308805166
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: -1.1781038305744653
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: -0.9118320702702057
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 1.9984965982582545
  stderr: 0.0037567336118189878
- name: wall_power.a.gaussian.ratio_25
  value: -8.561594767177862
  stderr: 0.07764086691035446
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 1.9972737666533553
  stderr: 0.005087871617924618
- name: wall_power.b.gaussian.ratio_25
  value: 41.69772667740919
  stderr: 0.32192562456575463
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.12226765827165677
  stderr: 0.0006958693784370179
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.011683477372653517
  stderr: 0.0019549729508841563
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6984525643975951
  stderr: 0.0016568576064657625
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.016727660500080406
  stderr: 0.0028000811057003285
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.698452564397595
  stderr: 0.0016568576064657419
- name: wall_density_ratio.gaussian.ratio_25
  value: 5.592497401212508
  stderr: 0.03841569835282854
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.6595860684565942
  stderr: 0.0033396798385567955
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.0470672551223037
  stderr: 0.002285219798299266
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.049577284731673554
  stderr: 0.0023253579893287627
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9331518049581853
  stderr: 0.00583856417570852
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 2.3941454933084354
  stderr: 0.03642241111937108
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9160992420582497
  stderr: 0.004810437082032087
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 2.339482750630485
  stderr: 0.03666802381203852
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9130641423688847
  stderr: 0.005683212680627146
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 2.2284684605740983
  stderr: 0.03573118114277837
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9276169628332362
  stderr: 0.0037690311595712216
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 2.1309361396277406
  stderr: 0.031939191099035036
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9330882762873646
  stderr: 0.004944796597599543
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 2.0132926299272635
  stderr: 0.025457757412604955
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9410297850716913
  stderr: 0.00524728395331082
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.9191719697935683
  stderr: 0.026272640736083486
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9429784509423491
  stderr: 0.004308452227569654
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.8268100291177862
  stderr: 0.024749121725067474
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9433122036985997
  stderr: 0.0067219603848084186
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.7761747320981205
  stderr: 0.02250585061272681
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9406178881803343
  stderr: 0.0039161225912520475
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 1.7120781404894203
  stderr: 0.026289490459796633
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9510891904689638
  stderr: 0.0049873336008186536
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 1.633638618774404
  stderr: 0.021551642323889376
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9454181522557528
  stderr: 0.004686310781497447
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 1.5687597096416983
  stderr: 0.020302772746945565
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9540333805051786
  stderr: 0.005510343075887918
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 1.4911033795603097
  stderr: 0.01608962471137367
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9524007213193982
  stderr: 0.004483306900472967
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 1.4173239552804777
  stderr: 0.01744841914262154
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.9572877658056804
  stderr: 0.003484135995503987
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 1.3457974047362544
  stderr: 0.019011032416799415
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.9571330140614479
  stderr: 0.0031490264750994
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 1.2751187453547108
  stderr: 0.015549891692997555
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9533144248825813
  stderr: 0.0021287981021744806
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 1.2268503694450235
  stderr: 0.011870391533321973
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9520291296404054
  stderr: 0.003814682657916748
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 1.1643588647116314
  stderr: 0.009000263858692223
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9564504370635977
  stderr: 0.004527586835287154
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 1.1031958123307435
  stderr: 0.008610865075103601
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9550643429860003
  stderr: 0.005015206854241032
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 1.035139994116987
  stderr: 0.011492169123540886
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9558128501261214
  stderr: 0.004266673456319985
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.9700789856464891
  stderr: 0.01042064438217446
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9448709381989715
  stderr: 0.003970546089628521
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9286952828044133
  stderr: 0.008306912497853272
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9379297004090918
  stderr: 0.004891078085050682
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.88634946506399
  stderr: 0.0059771827645792724
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9264721117325138
  stderr: 0.0037656417660762312
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.8448982902523625
  stderr: 0.005078433156919949
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9254429300998127
  stderr: 0.0036053292728071428
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.8033753046949458
  stderr: 0.007358093920827376
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9210662993406525
  stderr: 0.0029541993456905806
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.7712700569393617
  stderr: 0.00685172393894289
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9098695455370415
  stderr: 0.004142383719278116
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 0.7466480026674942
  stderr: 0.006571635105443202
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9006477913082666
  stderr: 0.0036131982706393453
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 0.7163321161335261
  stderr: 0.006800337228516996
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.8909671674844237
  stderr: 0.0029222171209470995
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 0.6961203110105793
  stderr: 0.005914865050093575
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.8866034277944005
  stderr: 0.003255886886497674
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 0.6802908967190665
  stderr: 0.0035719894525872674
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.8789753743269674
  stderr: 0.004297674405912675
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 0.6697637558273273
  stderr: 0.004688267594255934
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.8738825118943747
  stderr: 0.0033981989081518955
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 0.6597945264224763
  stderr: 0.004519496154624293
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.8684408911470978
  stderr: 0.003190049009436833
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 0.6617845471519954
  stderr: 0.004272203703397722
- name: gamma_z.gaussian.ratio_1.bin_32
  value: 0.8710208706467681
  stderr: 0.003704246361632673
- name: density_ratio_z.gaussian.ratio_1.bin_32
  value: 0.6604349628961564
  stderr: 0.0047610658831139475
- name: gamma_z.gaussian.ratio_1.bin_33
  value: 0.8746602739135483
  stderr: 0.0041485263784676145
- name: density_ratio_z.gaussian.ratio_1.bin_33
  value: 0.6629151222964733
  stderr: 0.004715701344338248
- name: gamma_z.gaussian.ratio_1.bin_34
  value: 0.8830812160201374
  stderr: 0.0023832261929415044
- name: density_ratio_z.gaussian.ratio_1.bin_34
  value: 0.6656878974435877
  stderr: 0.00398035586133633
- name: gamma_z.gaussian.ratio_1.bin_35
  value: 0.8831545916849306
  stderr: 0.0025984994819475624
- name: density_ratio_z.gaussian.ratio_1.bin_35
  value: 0.6855934819732808
  stderr: 0.003944157040830306
- name: gamma_z.gaussian.ratio_1.bin_36
  value: 0.8857220041862122
  stderr: 0.004392811756577273
- name: density_ratio_z.gaussian.ratio_1.bin_36
  value: 0.7043401073777463
  stderr: 0.0058127689585810395
- name: gamma_z.gaussian.ratio_1.bin_37
  value: 0.8987343354509569
  stderr: 0.004461971682148529
- name: density_ratio_z.gaussian.ratio_1.bin_37
  value: 0.7248955263597348
  stderr: 0.007550753322189414
- name: gamma_z.gaussian.ratio_1.bin_38
  value: 0.9096662697754666
  stderr: 0.003203477918820731
- name: density_ratio_z.gaussian.ratio_1.bin_38
  value: 0.7520464823041724
  stderr: 0.0053441065206694975
- name: gamma_z.gaussian.ratio_1.bin_39
  value: 0.9168958748250423
  stderr: 0.0029566234959331394
- name: density_ratio_z.gaussian.ratio_1.bin_39
  value: 0.7808858987791109
  stderr: 0.007081962161999848
- name: gamma_z.gaussian.ratio_1.bin_40
  value: 0.9242615921746425
  stderr: 0.003931838365755277
- name: density_ratio_z.gaussian.ratio_1.bin_40
  value: 0.8108247757540055
  stderr: 0.00735330655984658
- name: gamma_z.gaussian.ratio_1.bin_41
  value: 0.930128520282652
  stderr: 0.005377952897543542
- name: density_ratio_z.gaussian.ratio_1.bin_41
  value: 0.848369686541767
  stderr: 0.008511644740695618
- name: gamma_z.gaussian.ratio_1.bin_42
  value: 0.9412607787768348
  stderr: 0.004391128430301571
- name: density_ratio_z.gaussian.ratio_1.bin_42
  value: 0.8880877150008141
  stderr: 0.006765541704281298
- name: gamma_z.gaussian.ratio_1.bin_43
  value: 0.9488020859638422
  stderr: 0.005502349104376246
- name: density_ratio_z.gaussian.ratio_1.bin_43
  value: 0.9340642135403491
  stderr: 0.008761350415491823
- name: gamma_z.gaussian.ratio_1.bin_44
  value: 0.9491998325305513
  stderr: 0.004021815800431375
- name: density_ratio_z.gaussian.ratio_1.bin_44
  value: 0.9927747596389415
  stderr: 0.011175593608317836
- name: gamma_z.gaussian.ratio_1.bin_45
  value: 0.9499412402516569
  stderr: 0.002341552325058171
- name: density_ratio_z.gaussian.ratio_1.bin_45
  value: 1.0450535474324665
  stderr: 0.010894512663139837
- name: gamma_z.gaussian.ratio_1.bin_46
  value: 0.9494547114460863
  stderr: 0.003248939867220459
- name: density_ratio_z.gaussian.ratio_1.bin_46
  value: 1.1113042847839085
  stderr: 0.010498859197676059
- name: gamma_z.gaussian.ratio_1.bin_47
  value: 0.9551627537242627
  stderr: 0.004381921967861282
- name: density_ratio_z.gaussian.ratio_1.bin_47
  value: 1.1561790385334698
  stderr: 0.013672652349953282
- name: gamma_z.gaussian.ratio_1.bin_48
  value: 0.9593578893930763
  stderr: 0.003943467396420368
- name: density_ratio_z.gaussian.ratio_1.bin_48
  value: 1.2243841698985238
  stderr: 0.012581993278867401
- name: gamma_z.gaussian.ratio_1.bin_49
  value: 0.9581373560696106
  stderr: 0.0039743574594730356
- name: density_ratio_z.gaussian.ratio_1.bin_49
  value: 1.2885146012046411
  stderr: 0.01584266526332625
- name: gamma_z.gaussian.ratio_1.bin_50
  value: 0.9580571447718912
  stderr: 0.0036841041282094254
- name: density_ratio_z.gaussian.ratio_1.bin_50
  value: 1.359469925157296
  stderr: 0.019829804915682748
- name: gamma_z.gaussian.ratio_1.bin_51
  value: 0.9521608538145195
  stderr: 0.005204675566860002
- name: density_ratio_z.gaussian.ratio_1.bin_51
  value: 1.4409232463679698
  stderr: 0.022486111004604053
- name: gamma_z.gaussian.ratio_1.bin_52
  value: 0.9529061091249899
  stderr: 0.00475896202153679
- name: density_ratio_z.gaussian.ratio_1.bin_52
  value: 1.5041516085246625
  stderr: 0.020932893197602286
- name: gamma_z.gaussian.ratio_1.bin_53
  value: 0.9453792554200194
  stderr: 0.004170739463238371
- name: density_ratio_z.gaussian.ratio_1.bin_53
  value: 1.5946928196558838
  stderr: 0.022023573550927995
- name: gamma_z.gaussian.ratio_1.bin_54
  value: 0.9439027632624362
  stderr: 0.0053143148554376145
- name: density_ratio_z.gaussian.ratio_1.bin_54
  value: 1.659350155640042
  stderr: 0.024879576611353798
- name: gamma_z.gaussian.ratio_1.bin_55
  value: 0.9465139361199483
  stderr: 0.00507376594219845
- name: density_ratio_z.gaussian.ratio_1.bin_55
  value: 1.7284757045650332
  stderr: 0.03041122000152877
- name: gamma_z.gaussian.ratio_1.bin_56
  value: 0.9446841055919866
  stderr: 0.00572822940314629
- name: density_ratio_z.gaussian.ratio_1.bin_56
  value: 1.7970140612212695
  stderr: 0.028687165887338512
- name: gamma_z.gaussian.ratio_1.bin_57
  value: 0.9388592552439643
  stderr: 0.006273159609773821
- name: density_ratio_z.gaussian.ratio_1.bin_57
  value: 1.8809349332046503
  stderr: 0.02764930916902903
- name: gamma_z.gaussian.ratio_1.bin_58
  value: 0.9265317936593321
  stderr: 0.0054425091220768875
- name: density_ratio_z.gaussian.ratio_1.bin_58
  value: 1.9819323197535268
  stderr: 0.027021361174279376
- name: gamma_z.gaussian.ratio_1.bin_59
  value: 0.9328809416499128
  stderr: 0.0062578924213965844
- name: density_ratio_z.gaussian.ratio_1.bin_59
  value: 2.0536722686618587
  stderr: 0.033152212375998844
- name: gamma_z.gaussian.ratio_1.bin_60
  value: 0.9250387855647227
  stderr: 0.0065528805301615835
- name: density_ratio_z.gaussian.ratio_1.bin_60
  value: 2.133529428822957
  stderr: 0.034590179323819706
- name: gamma_z.gaussian.ratio_1.bin_61
  value: 0.9273786355501347
  stderr: 0.00647954961593782
- name: density_ratio_z.gaussian.ratio_1.bin_61
  value: 2.242191064865034
  stderr: 0.04640334431690244
- name: gamma_z.gaussian.ratio_1.bin_62
  value: 0.9180161512063679
  stderr: 0.00572765314150219
- name: density_ratio_z.gaussian.ratio_1.bin_62
  value: 2.3671624473963364
  stderr: 0.048507454183947384
- name: gamma_z.gaussian.ratio_1.bin_63
  value: 0.9243633219074238
  stderr: 0.007149136068531208
- name: density_ratio_z.gaussian.ratio_1.bin_63
  value: 2.4049739224922315
  stderr: 0.0544386077087414
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.321942097547577
  stderr: 0.002236229399512859
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 3.8497375668160183
  stderr: 0.05577139902625798
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.4150587005481135
  stderr: 0.0026689510090519494
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 3.065292217879699
  stderr: 0.04158615281916472
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.4998787207964294
  stderr: 0.002326740159423138
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 2.593633865114539
  stderr: 0.035089026272753204
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.5525073349085556
  stderr: 0.0025179319926703515
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 2.3476868477656763
  stderr: 0.03275599228910764
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.602178176325958
  stderr: 0.002904223693067847
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 2.1622559779405965
  stderr: 0.0275602193285327
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.6406696097581998
  stderr: 0.0032895321977436565
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 2.003890197799565
  stderr: 0.02843107876338934
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.6759790468842093
  stderr: 0.0037866786142753037
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 1.8723432547281529
  stderr: 0.02521398786594976
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7093223439845421
  stderr: 0.003948670025382543
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 1.7360438634990272
  stderr: 0.01797416866728392
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7355123253658787
  stderr: 0.003989997352800666
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 1.6441863295077948
  stderr: 0.020678623525369935
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.7596476686825347
  stderr: 0.003844739236895883
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 1.5466326724790391
  stderr: 0.01486044377410177
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.7818705043681421
  stderr: 0.003823053172607231
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 1.4672569344428397
  stderr: 0.013487472732830345
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8027053311163459
  stderr: 0.00475825771089788
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 1.3952708180745785
  stderr: 0.0121775721234592
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8199566544541144
  stderr: 0.0038675504131880064
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 1.327241461244215
  stderr: 0.01111092314174146
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8282800942587462
  stderr: 0.0049153437835782335
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 1.2590686434802756
  stderr: 0.011162324996194371
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8386764968762734
  stderr: 0.0049773762139838345
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 1.2004330978606665
  stderr: 0.009941110519256939
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8504655536765844
  stderr: 0.004202926591983118
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 1.140834270911499
  stderr: 0.009804745224445764
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8612393439972909
  stderr: 0.003354584776553669
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 1.0778571846993987
  stderr: 0.00928139486778856
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8686713676278194
  stderr: 0.003843539496464057
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 1.0297717450564974
  stderr: 0.007356350663828483
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8729497113520944
  stderr: 0.0038835580975245475
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.9763138547816316
  stderr: 0.007235381130769927
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8827061080357833
  stderr: 0.0036384865203504748
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.9199737007797367
  stderr: 0.005930351222983694
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8865682655363437
  stderr: 0.004530720029416332
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8748979476302173
  stderr: 0.007397255033700507
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8902299747304133
  stderr: 0.0033687464449247816
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8380062520819367
  stderr: 0.004374272824906977
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.883235540097515
  stderr: 0.004004671797626788
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8136298917320605
  stderr: 0.004675419642223071
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.8885449426145214
  stderr: 0.0028770707373389983
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.7790933851254098
  stderr: 0.0045665131863958704
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.873134893044283
  stderr: 0.004350284624065997
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.7556957417021712
  stderr: 0.006076556395594375
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.8727937480706852
  stderr: 0.0043523170994229825
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.7289065647569849
  stderr: 0.006787194529755814
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.8631598591029486
  stderr: 0.003703909339274532
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 0.7104858343721904
  stderr: 0.00545916975293672
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.8655730371150869
  stderr: 0.002964543926295253
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 0.6858066541477666
  stderr: 0.0038020310664466503
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.8618386693942717
  stderr: 0.00392103559331811
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 0.6745408621817764
  stderr: 0.004928735349731577
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.8562683337978821
  stderr: 0.0027750115248250137
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 0.6658940251869339
  stderr: 0.004411655325198408
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.8570730124976643
  stderr: 0.0033529769349300957
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 0.6563512140557621
  stderr: 0.0031780994181797944
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.8535967443941713
  stderr: 0.0034226615429338225
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 0.6537431964309823
  stderr: 0.0027977306041535245
- name: gamma_z.gaussian.ratio_5.bin_32
  value: 0.8502826183218751
  stderr: 0.003769139284111037
- name: density_ratio_z.gaussian.ratio_5.bin_32
  value: 0.6525994282670298
  stderr: 0.0033123693931400877
- name: gamma_z.gaussian.ratio_5.bin_33
  value: 0.8510978888314911
  stderr: 0.0036167708841449283
- name: density_ratio_z.gaussian.ratio_5.bin_33
  value: 0.6566077929599828
  stderr: 0.004180453223662541
- name: gamma_z.gaussian.ratio_5.bin_34
  value: 0.8582156770909932
  stderr: 0.0024955627690039926
- name: density_ratio_z.gaussian.ratio_5.bin_34
  value: 0.6628192408004393
  stderr: 0.004001323617634624
- name: gamma_z.gaussian.ratio_5.bin_35
  value: 0.8620579203792585
  stderr: 0.0036097869883774517
- name: density_ratio_z.gaussian.ratio_5.bin_35
  value: 0.6736471418469548
  stderr: 0.004895719684680712
- name: gamma_z.gaussian.ratio_5.bin_36
  value: 0.8595135092442767
  stderr: 0.003007662068015141
- name: density_ratio_z.gaussian.ratio_5.bin_36
  value: 0.6905700815354319
  stderr: 0.005108786437645494
- name: gamma_z.gaussian.ratio_5.bin_37
  value: 0.8655114335868532
  stderr: 0.003545272479611483
- name: density_ratio_z.gaussian.ratio_5.bin_37
  value: 0.7101184361428443
  stderr: 0.004987691691234089
- name: gamma_z.gaussian.ratio_5.bin_38
  value: 0.8723795579058238
  stderr: 0.00379459053509911
- name: density_ratio_z.gaussian.ratio_5.bin_38
  value: 0.7325330897074999
  stderr: 0.006015862890392117
- name: gamma_z.gaussian.ratio_5.bin_39
  value: 0.8769839792449182
  stderr: 0.004708586912247456
- name: density_ratio_z.gaussian.ratio_5.bin_39
  value: 0.7564639967427039
  stderr: 0.00566853113736927
- name: gamma_z.gaussian.ratio_5.bin_40
  value: 0.8771221305495419
  stderr: 0.0041319296967985185
- name: density_ratio_z.gaussian.ratio_5.bin_40
  value: 0.7865548270886077
  stderr: 0.005479421895065594
- name: gamma_z.gaussian.ratio_5.bin_41
  value: 0.8786924350987158
  stderr: 0.004051991192435982
- name: density_ratio_z.gaussian.ratio_5.bin_41
  value: 0.8121460032658386
  stderr: 0.00442793830073812
- name: gamma_z.gaussian.ratio_5.bin_42
  value: 0.8795515896575675
  stderr: 0.005400386553729935
- name: density_ratio_z.gaussian.ratio_5.bin_42
  value: 0.8476520759165698
  stderr: 0.006121355771944881
- name: gamma_z.gaussian.ratio_5.bin_43
  value: 0.8825133692979344
  stderr: 0.005116115547061264
- name: density_ratio_z.gaussian.ratio_5.bin_43
  value: 0.8837979183915166
  stderr: 0.007007472886917135
- name: gamma_z.gaussian.ratio_5.bin_44
  value: 0.886192876637508
  stderr: 0.0044971553350618915
- name: density_ratio_z.gaussian.ratio_5.bin_44
  value: 0.9150832868933914
  stderr: 0.006602629315828938
- name: gamma_z.gaussian.ratio_5.bin_45
  value: 0.880453067152044
  stderr: 0.004116318024146268
- name: density_ratio_z.gaussian.ratio_5.bin_45
  value: 0.9642536851944816
  stderr: 0.007019689956661772
- name: gamma_z.gaussian.ratio_5.bin_46
  value: 0.8676794668238875
  stderr: 0.0033341932137067975
- name: density_ratio_z.gaussian.ratio_5.bin_46
  value: 1.016781419231967
  stderr: 0.007856046540433845
- name: gamma_z.gaussian.ratio_5.bin_47
  value: 0.8636891655981498
  stderr: 0.0034216586453936553
- name: density_ratio_z.gaussian.ratio_5.bin_47
  value: 1.070031688206264
  stderr: 0.009181920009073334
- name: gamma_z.gaussian.ratio_5.bin_48
  value: 0.8587105714553205
  stderr: 0.004187298660295212
- name: density_ratio_z.gaussian.ratio_5.bin_48
  value: 1.1200286575100369
  stderr: 0.00830305393940116
- name: gamma_z.gaussian.ratio_5.bin_49
  value: 0.8445565111297104
  stderr: 0.003907600378360948
- name: density_ratio_z.gaussian.ratio_5.bin_49
  value: 1.175590162549935
  stderr: 0.009814518607874786
- name: gamma_z.gaussian.ratio_5.bin_50
  value: 0.8347043489878
  stderr: 0.004839994100362234
- name: density_ratio_z.gaussian.ratio_5.bin_50
  value: 1.2430196710506534
  stderr: 0.011757056262827177
- name: gamma_z.gaussian.ratio_5.bin_51
  value: 0.8129473443439624
  stderr: 0.00294876119677685
- name: density_ratio_z.gaussian.ratio_5.bin_51
  value: 1.3144435077583703
  stderr: 0.012664370936859095
- name: gamma_z.gaussian.ratio_5.bin_52
  value: 0.7975762147600435
  stderr: 0.00424361309619137
- name: density_ratio_z.gaussian.ratio_5.bin_52
  value: 1.380104043859162
  stderr: 0.015263922771916124
- name: gamma_z.gaussian.ratio_5.bin_53
  value: 0.778403114142559
  stderr: 0.005127789018950566
- name: density_ratio_z.gaussian.ratio_5.bin_53
  value: 1.468426566167769
  stderr: 0.017482250741668176
- name: gamma_z.gaussian.ratio_5.bin_54
  value: 0.754227328150668
  stderr: 0.0043148686081880185
- name: density_ratio_z.gaussian.ratio_5.bin_54
  value: 1.5596055649883598
  stderr: 0.014337585706713816
- name: gamma_z.gaussian.ratio_5.bin_55
  value: 0.7403094679433593
  stderr: 0.0027707027336438027
- name: density_ratio_z.gaussian.ratio_5.bin_55
  value: 1.6433703750938276
  stderr: 0.0183529225356054
- name: gamma_z.gaussian.ratio_5.bin_56
  value: 0.711246898841136
  stderr: 0.003631879763298483
- name: density_ratio_z.gaussian.ratio_5.bin_56
  value: 1.742931311808912
  stderr: 0.02140083075420387
- name: gamma_z.gaussian.ratio_5.bin_57
  value: 0.6745017953865573
  stderr: 0.0036857166635340054
- name: density_ratio_z.gaussian.ratio_5.bin_57
  value: 1.8645011264845943
  stderr: 0.019613627436692323
- name: gamma_z.gaussian.ratio_5.bin_58
  value: 0.6388273792793727
  stderr: 0.005010881593799047
- name: density_ratio_z.gaussian.ratio_5.bin_58
  value: 2.005256276204723
  stderr: 0.026561320575273165
- name: gamma_z.gaussian.ratio_5.bin_59
  value: 0.6007432866094293
  stderr: 0.004117067724529649
- name: density_ratio_z.gaussian.ratio_5.bin_59
  value: 2.1618416860675187
  stderr: 0.023755786308010028
- name: gamma_z.gaussian.ratio_5.bin_60
  value: 0.5541123493626239
  stderr: 0.003505404976695425
- name: density_ratio_z.gaussian.ratio_5.bin_60
  value: 2.3625471123795183
  stderr: 0.028931552632905932
- name: gamma_z.gaussian.ratio_5.bin_61
  value: 0.4990016996839045
  stderr: 0.0033936230183812172
- name: density_ratio_z.gaussian.ratio_5.bin_61
  value: 2.627875825733228
  stderr: 0.02874554444263047
- name: gamma_z.gaussian.ratio_5.bin_62
  value: 0.41845426926623297
  stderr: 0.0022584676712389855
- name: density_ratio_z.gaussian.ratio_5.bin_62
  value: 3.1069190981261094
  stderr: 0.03391523527335236
- name: gamma_z.gaussian.ratio_5.bin_63
  value: 0.32390869479316603
  stderr: 0.002853149271627792
- name: density_ratio_z.gaussian.ratio_5.bin_63
  value: 3.8492045408188247
  stderr: 0.045561832870830384
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.12207058524527009
  stderr: 0.0011158579221337264
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 5.592355357800008
  stderr: 0.07046259511002063
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.21597697222208848
  stderr: 0.0016144985147734832
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 3.4093124720705053
  stderr: 0.03059946105164364
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.30678698146906275
  stderr: 0.0025250191415772142
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 2.5613972634553983
  stderr: 0.021725905079732533
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.3751023457135879
  stderr: 0.0031088722031158505
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 2.19126104650295
  stderr: 0.016277156580434684
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.4312725458630228
  stderr: 0.0027232391374891374
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.9502464508329997
  stderr: 0.015541439101856814
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.47719662184795825
  stderr: 0.003594835846871241
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 1.7894658473792546
  stderr: 0.0122156871735986
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.5241664158207032
  stderr: 0.004655399383324763
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 1.6451804926376048
  stderr: 0.01635381161112307
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.5668469287315455
  stderr: 0.0039701173916258945
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 1.518695762711962
  stderr: 0.011462293159009105
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.6052910629434587
  stderr: 0.004296073537049029
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 1.4146197867781072
  stderr: 0.009449802961697307
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.6332546179727208
  stderr: 0.0036652412663290552
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 1.325639849081412
  stderr: 0.011806626105243518
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.6621413785336638
  stderr: 0.0036557320028373923
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 1.2483957480392007
  stderr: 0.011815292828074156
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.6914785116868449
  stderr: 0.00506068834905741
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 1.1736262528628016
  stderr: 0.010673771550566214
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7079685430558273
  stderr: 0.005127786034080393
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 1.1202510842430393
  stderr: 0.009069709974327284
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7344619576901927
  stderr: 0.0034115558037995618
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 1.0605544744192352
  stderr: 0.007089311486239413
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7595627000247142
  stderr: 0.0035140784281566025
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 1.0078626066826764
  stderr: 0.006794487090633406
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7799004759999117
  stderr: 0.004251573159322752
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.9658584422073854
  stderr: 0.0063371195217436045
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7928786566070939
  stderr: 0.002984951804804294
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.9250827985493
  stderr: 0.0063573920045425685
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.8036768282806448
  stderr: 0.004146854410566817
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.890584482192384
  stderr: 0.005773221719319405
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.8066285772745586
  stderr: 0.004061529775937809
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.8639245233188146
  stderr: 0.005223883612814339
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.8178559109885845
  stderr: 0.003391114844809457
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.8273404756630911
  stderr: 0.004502818556979047
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.8250226310911271
  stderr: 0.00278893372059057
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.7987747543183665
  stderr: 0.004712567164534457
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.827875936495131
  stderr: 0.003036098158570561
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7748938151461459
  stderr: 0.0050320503363517465
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.8346701246270037
  stderr: 0.004662373187384766
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.7497984413200084
  stderr: 0.004750438504639496
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.8316104605914791
  stderr: 0.004699262668701597
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.7325134138099181
  stderr: 0.005036813182192003
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.8274112582767246
  stderr: 0.0033694236788375685
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.7155177788226329
  stderr: 0.004507199026006723
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.8259395056402986
  stderr: 0.0033214938219191395
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.7031691972020147
  stderr: 0.00475122098830506
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.8265313900684674
  stderr: 0.0030874093391460057
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.6903030466090743
  stderr: 0.0038883451448097415
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.8217135827960852
  stderr: 0.0028953457449477304
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 0.6794018088024204
  stderr: 0.00365881203940693
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.8232998323267139
  stderr: 0.004199732323711101
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 0.6697317900703794
  stderr: 0.005708027220942179
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.8234800720959453
  stderr: 0.004186029950764557
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 0.6629656930733674
  stderr: 0.00460392987408223
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.8223745405309477
  stderr: 0.003897322035199319
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 0.6612501449489003
  stderr: 0.0029906026453220672
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.8232123904044875
  stderr: 0.003270876194925515
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 0.6599781016883212
  stderr: 0.004023704601636535
- name: gamma_z.gaussian.ratio_25.bin_32
  value: 0.8271498411806354
  stderr: 0.002796112254967332
- name: density_ratio_z.gaussian.ratio_25.bin_32
  value: 0.6591934138955314
  stderr: 0.003464695173479304
- name: gamma_z.gaussian.ratio_25.bin_33
  value: 0.824234805930466
  stderr: 0.0030860655469231234
- name: density_ratio_z.gaussian.ratio_25.bin_33
  value: 0.6644959194690382
  stderr: 0.00424933857606476
- name: gamma_z.gaussian.ratio_25.bin_34
  value: 0.8281079636740729
  stderr: 0.003442764706236251
- name: density_ratio_z.gaussian.ratio_25.bin_34
  value: 0.6686256262233795
  stderr: 0.004316341514775339
- name: gamma_z.gaussian.ratio_25.bin_35
  value: 0.8285804654530421
  stderr: 0.004363852767555584
- name: density_ratio_z.gaussian.ratio_25.bin_35
  value: 0.6710699297109342
  stderr: 0.0047593605012953575
- name: gamma_z.gaussian.ratio_25.bin_36
  value: 0.8329142085724418
  stderr: 0.0034131502993086306
- name: density_ratio_z.gaussian.ratio_25.bin_36
  value: 0.6734449692678267
  stderr: 0.004530373775107886
- name: gamma_z.gaussian.ratio_25.bin_37
  value: 0.8322475753002688
  stderr: 0.003559057697284436
- name: density_ratio_z.gaussian.ratio_25.bin_37
  value: 0.6814681108898829
  stderr: 0.004776123246734876
- name: gamma_z.gaussian.ratio_25.bin_38
  value: 0.8283616988132281
  stderr: 0.00391204513392251
- name: density_ratio_z.gaussian.ratio_25.bin_38
  value: 0.6969825887977074
  stderr: 0.005207505904090042
- name: gamma_z.gaussian.ratio_25.bin_39
  value: 0.8294322506254265
  stderr: 0.0034114205814638476
- name: density_ratio_z.gaussian.ratio_25.bin_39
  value: 0.7132283878785118
  stderr: 0.004821564785751037
- name: gamma_z.gaussian.ratio_25.bin_40
  value: 0.8284215211976909
  stderr: 0.003771195035607568
- name: density_ratio_z.gaussian.ratio_25.bin_40
  value: 0.7353978752201726
  stderr: 0.004774619975137362
- name: gamma_z.gaussian.ratio_25.bin_41
  value: 0.8270341771538645
  stderr: 0.0035458743454193325
- name: density_ratio_z.gaussian.ratio_25.bin_41
  value: 0.7566339378129133
  stderr: 0.006207116629554679
- name: gamma_z.gaussian.ratio_25.bin_42
  value: 0.8240724756843768
  stderr: 0.003787314454513613
- name: density_ratio_z.gaussian.ratio_25.bin_42
  value: 0.7792140837450511
  stderr: 0.005607806607880876
- name: gamma_z.gaussian.ratio_25.bin_43
  value: 0.8185085364390622
  stderr: 0.005061074597948837
- name: density_ratio_z.gaussian.ratio_25.bin_43
  value: 0.8057500362591987
  stderr: 0.005468152738017717
- name: gamma_z.gaussian.ratio_25.bin_44
  value: 0.8118303574243321
  stderr: 0.005635042624205326
- name: density_ratio_z.gaussian.ratio_25.bin_44
  value: 0.8342358890377154
  stderr: 0.005256272404921331
- name: gamma_z.gaussian.ratio_25.bin_45
  value: 0.8036215059893362
  stderr: 0.004285831652906965
- name: density_ratio_z.gaussian.ratio_25.bin_45
  value: 0.870504965823583
  stderr: 0.006785257292877681
- name: gamma_z.gaussian.ratio_25.bin_46
  value: 0.7930436533849881
  stderr: 0.004217595772754264
- name: density_ratio_z.gaussian.ratio_25.bin_46
  value: 0.9073588426211595
  stderr: 0.006828833333161071
- name: gamma_z.gaussian.ratio_25.bin_47
  value: 0.7913043904975251
  stderr: 0.003657890345725385
- name: density_ratio_z.gaussian.ratio_25.bin_47
  value: 0.9392257805920032
  stderr: 0.006611016819265012
- name: gamma_z.gaussian.ratio_25.bin_48
  value: 0.7722594880052769
  stderr: 0.004027241768497612
- name: density_ratio_z.gaussian.ratio_25.bin_48
  value: 0.9807931358301731
  stderr: 0.007345403427799656
- name: gamma_z.gaussian.ratio_25.bin_49
  value: 0.7558933600280657
  stderr: 0.0035420909832146164
- name: density_ratio_z.gaussian.ratio_25.bin_49
  value: 1.022690563728525
  stderr: 0.005923363511700135
- name: gamma_z.gaussian.ratio_25.bin_50
  value: 0.7355253149983291
  stderr: 0.0030508803628053176
- name: density_ratio_z.gaussian.ratio_25.bin_50
  value: 1.0763376971101732
  stderr: 0.00840262197829387
- name: gamma_z.gaussian.ratio_25.bin_51
  value: 0.7165204482399835
  stderr: 0.0032975726609593527
- name: density_ratio_z.gaussian.ratio_25.bin_51
  value: 1.1330111024674538
  stderr: 0.009647550562681115
- name: gamma_z.gaussian.ratio_25.bin_52
  value: 0.6924302066375589
  stderr: 0.0036548308122512922
- name: density_ratio_z.gaussian.ratio_25.bin_52
  value: 1.1988022217170435
  stderr: 0.008543614958343416
- name: gamma_z.gaussian.ratio_25.bin_53
  value: 0.6653783436760996
  stderr: 0.0027264910529285497
- name: density_ratio_z.gaussian.ratio_25.bin_53
  value: 1.2585175179103418
  stderr: 0.00805609401780745
- name: gamma_z.gaussian.ratio_25.bin_54
  value: 0.6344518101151387
  stderr: 0.002958475957437586
- name: density_ratio_z.gaussian.ratio_25.bin_54
  value: 1.3430928370975823
  stderr: 0.010789038311174746
- name: gamma_z.gaussian.ratio_25.bin_55
  value: 0.5992536987488384
  stderr: 0.002529092086293878
- name: density_ratio_z.gaussian.ratio_25.bin_55
  value: 1.4259475083100843
  stderr: 0.009875952587713682
- name: gamma_z.gaussian.ratio_25.bin_56
  value: 0.5681346849951935
  stderr: 0.0032686470759309616
- name: density_ratio_z.gaussian.ratio_25.bin_56
  value: 1.5137590227775122
  stderr: 0.008488557219733366
- name: gamma_z.gaussian.ratio_25.bin_57
  value: 0.5265114997216862
  stderr: 0.003586369596358939
- name: density_ratio_z.gaussian.ratio_25.bin_57
  value: 1.6192180926522315
  stderr: 0.0115460388765542
- name: gamma_z.gaussian.ratio_25.bin_58
  value: 0.4790348009314457
  stderr: 0.002298327518820587
- name: density_ratio_z.gaussian.ratio_25.bin_58
  value: 1.7708152283604393
  stderr: 0.010882590262293408
- name: gamma_z.gaussian.ratio_25.bin_59
  value: 0.4321063188766567
  stderr: 0.002511240440587435
- name: density_ratio_z.gaussian.ratio_25.bin_59
  value: 1.943764201541937
  stderr: 0.01790770427992534
- name: gamma_z.gaussian.ratio_25.bin_60
  value: 0.3717486244653772
  stderr: 0.0022044745445726492
- name: density_ratio_z.gaussian.ratio_25.bin_60
  value: 2.1942880679689885
  stderr: 0.01644512028662072
- name: gamma_z.gaussian.ratio_25.bin_61
  value: 0.3069446505010289
  stderr: 0.002123805103434699
- name: density_ratio_z.gaussian.ratio_25.bin_61
  value: 2.5688323844232865
  stderr: 0.02022588685307645
- name: gamma_z.gaussian.ratio_25.bin_62
  value: 0.2148785756177962
  stderr: 0.0014474935243910074
- name: density_ratio_z.gaussian.ratio_25.bin_62
  value: 3.410385882353077
  stderr: 0.02914815291444282
- name: gamma_z.gaussian.ratio_25.bin_63
  value: 0.12245875797388077
  stderr: 0.00089302203794504
- name: density_ratio_z.gaussian.ratio_25.bin_63
  value: 5.592639443996667
  stderr: 0.05769120769172827
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9296333815236062
  stderr: 0.0013889388795452016
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.8843475998867462
  stderr: 0.0024670739059700028
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9833824306513178
  stderr: 0.0017185265607524162
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: 0.32198343574243316
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: -0.6222663059165183
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: -0.19441002991931136
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: 0.6766524612681512
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.0015862701429814
  stderr: 0.004531586425228727
- name: wall_power.a.maxwell.ratio_1
  value: 2.929800320760627
  stderr: 0.008637358515957186
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 2.9789953096555033
  stderr: 0.012352796113669072
- name: wall_power.b.maxwell.ratio_1
  value: 0.5640901037665932
  stderr: 0.005216299150511866
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.971299356971491
  stderr: 0.006171384414095788
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.05465405891331687
  stderr: 0.0021215048823506784
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.04166597544788475
  stderr: 0.006819346782780691
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 1.3117191743579228
  stderr: 0.2139551256780618
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.04166597544788475
  stderr: 0.006819346782780691
- name: wall_density_ratio.maxwell.ratio_1
  value: 2.365350764669992
  stderr: 0.019260980456140966
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.6537530318907799
  stderr: 0.00332346870827224
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.012268619000377123
  stderr: 0.00221825048056186
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8742338022467099
  stderr: 0.001881227643185463
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8560349970256832
  stderr: 0.0019937157898542814
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.9071092353809654
  stderr: 0.0022666480779361168
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: 1.12613216539273
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: 2.051970143909153
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: -0.5899094038056532
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: -0.6656837086240746
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 3.0056349653925634
  stderr: 0.0038804875046844775
- name: wall_power.a.maxwell.ratio_5
  value: 2.6876346139682004
  stderr: 0.015574706575876472
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 2.986153912709048
  stderr: 0.008165551796065085
- name: wall_power.b.maxwell.ratio_5
  value: 5.503595675260391
  stderr: 0.04561587217268913
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.3870328092491316
  stderr: 0.0014660695891296014
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: -0.012383562522442437
  stderr: 0.0017634805731449013
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.4872009929975783
  stderr: 0.0019750661991036686
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: -0.02541776946358562
  stderr: 0.0036096603508708933
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.48720099299757824
  stderr: 0.0019750661991036747
- name: wall_density_ratio.maxwell.ratio_5
  value: 3.759360154174271
  stderr: 0.03107405375269838
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.6554606552572569
  stderr: 0.004717941089705275
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.003936294845784505
  stderr: 0.002402033094822681
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.8205283994443807
  stderr: 0.001606401677650258
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.8307285133704474
  stderr: 0.0027891731641812006
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.8332173598850732
  stderr: 0.001639616048675018
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: 1.359587373187688
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: 1.8615116511940497
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: 0.7154903624691277
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: -0.9722210075666388
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 2.9965227928835887
  stderr: 0.0028746417164039256
- name: wall_power.a.maxwell.ratio_25
  value: -11.253479931987206
  stderr: 0.14077791230097642
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 2.9832568512701725
  stderr: 0.008918138810679637
- name: wall_power.b.maxwell.ratio_25
  value: 70.95554177223947
  stderr: 0.5315815016516438
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.15889188891958902
  stderr: 0.0006103547611015906
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.02131146984942245
  stderr: 0.0015708214083340686
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.6616365105247917
  stderr: 0.0015774222232679646
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.032210238568181164
  stderr: 0.0023517408492117874
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.6616365105247917
  stderr: 0.0015774222232680006
- name: wall_density_ratio.maxwell.ratio_25
  value: 5.127266437864831
  stderr: 0.039983927011379705
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.6547227696103233
  stderr: 0.0034724077778327377
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.0001918232248711016
  stderr: 0.0023993896276666648
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.055399579276896316
  stderr: 0.0023384115669824704
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.05370540280232916
  stderr: 0.0024737711687710115
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9699319864088752
  stderr: 0.009838302321736856
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 2.4274183433478966
  stderr: 0.03434662955972227
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9821171755789239
  stderr: 0.005691608692118126
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 2.3825496977854517
  stderr: 0.02994217372149297
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9796845230103147
  stderr: 0.005663571692601051
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 2.3283807888942
  stderr: 0.03237441884872482
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9878156762595003
  stderr: 0.005915889419188125
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 2.22010324274833
  stderr: 0.033342217716199454
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.993508261337101
  stderr: 0.004738151308358672
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 2.1229587034097617
  stderr: 0.036206486085953206
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9825664913890721
  stderr: 0.004483286864604661
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 2.051485048058118
  stderr: 0.03243548123411248
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9863923334564115
  stderr: 0.0035028909573678662
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.9590380085108434
  stderr: 0.029554431160623368
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9813708533091873
  stderr: 0.00545238251779818
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.8948976282233767
  stderr: 0.02178442057001251
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9798266429290496
  stderr: 0.005472279485375353
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 1.8104893532297435
  stderr: 0.022728106200566305
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9859949079664937
  stderr: 0.004978948465222882
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 1.7285546462256518
  stderr: 0.022718558818339632
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9887442875877055
  stderr: 0.00457488028947967
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 1.6530078016186065
  stderr: 0.023475781559167692
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9802950932840144
  stderr: 0.004826684092881095
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 1.5724156950378436
  stderr: 0.02367982504530415
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9736968230584899
  stderr: 0.004011169283736961
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 1.501936197966221
  stderr: 0.019972665458453852
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9766292513926164
  stderr: 0.005485243595273974
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 1.432335031299274
  stderr: 0.020450179973036435
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9706074582686655
  stderr: 0.0028504659901570813
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 1.3653855047116632
  stderr: 0.02057332585159462
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.968855294610059
  stderr: 0.005244029779988658
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 1.2908295325741241
  stderr: 0.019088337357400693
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.970758146443762
  stderr: 0.004313478827775764
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 1.217188734553168
  stderr: 0.017329443532817748
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.965252631777489
  stderr: 0.0036619565709312954
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 1.1563285748480585
  stderr: 0.017417489010230266
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9618237570119089
  stderr: 0.00421531371185772
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 1.0991269465078388
  stderr: 0.014484435126930038
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9567274884393447
  stderr: 0.004568197760289544
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 1.034591737690652
  stderr: 0.01397339352278894
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9516697532936494
  stderr: 0.0051351403923594425
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9816598412178105
  stderr: 0.011301855736308482
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.945331107610092
  stderr: 0.0044862161029879
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9355434234078781
  stderr: 0.009943241142956558
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9451837911120594
  stderr: 0.0032924714065130363
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.8805248979987956
  stderr: 0.008657764050489647
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9374174090323211
  stderr: 0.003639222839106063
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.8371173458138452
  stderr: 0.009384997537964226
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9265664956437389
  stderr: 0.0036574226401427825
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 0.8020843561144013
  stderr: 0.0077171346105343675
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9174526157165711
  stderr: 0.003347326673112249
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 0.7627338993527849
  stderr: 0.005098724081954436
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.907962156126407
  stderr: 0.0038833018779573605
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 0.7316138410760235
  stderr: 0.004494027124708689
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9053749443373585
  stderr: 0.004182479140768311
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 0.6985560400973072
  stderr: 0.0044979289128123795
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.90319280224439
  stderr: 0.0032073099835745245
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 0.6794959137244465
  stderr: 0.004348505584172825
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.8924167067000699
  stderr: 0.0033370963235634203
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 0.6675730382973617
  stderr: 0.004948451070072475
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.8830915959413133
  stderr: 0.003533494774282695
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 0.6578544215254771
  stderr: 0.0043222899337432355
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.8781835694309237
  stderr: 0.0031816065696427683
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 0.6558618140461384
  stderr: 0.004475459837049408
- name: gamma_z.maxwell.ratio_1.bin_32
  value: 0.8895120895923405
  stderr: 0.003419187345264817
- name: density_ratio_z.maxwell.ratio_1.bin_32
  value: 0.6516503364001287
  stderr: 0.0026203243990554994
- name: gamma_z.maxwell.ratio_1.bin_33
  value: 0.8866031445824071
  stderr: 0.002794616300069668
- name: density_ratio_z.maxwell.ratio_1.bin_33
  value: 0.6587346743792138
  stderr: 0.004600526622320789
- name: gamma_z.maxwell.ratio_1.bin_34
  value: 0.8877340444178173
  stderr: 0.002440621336840011
- name: density_ratio_z.maxwell.ratio_1.bin_34
  value: 0.6666949991544128
  stderr: 0.0039637704170805595
- name: gamma_z.maxwell.ratio_1.bin_35
  value: 0.8967293675736802
  stderr: 0.0030901342304776695
- name: density_ratio_z.maxwell.ratio_1.bin_35
  value: 0.6772034061061655
  stderr: 0.0037294872609833296
- name: gamma_z.maxwell.ratio_1.bin_36
  value: 0.905798644282794
  stderr: 0.0043550752454484505
- name: density_ratio_z.maxwell.ratio_1.bin_36
  value: 0.7003199730119843
  stderr: 0.005741235873771062
- name: gamma_z.maxwell.ratio_1.bin_37
  value: 0.913659681826758
  stderr: 0.004440181812290765
- name: density_ratio_z.maxwell.ratio_1.bin_37
  value: 0.7235117216292907
  stderr: 0.005626640957473918
- name: gamma_z.maxwell.ratio_1.bin_38
  value: 0.9188428550906397
  stderr: 0.004218306976435849
- name: density_ratio_z.maxwell.ratio_1.bin_38
  value: 0.7493519554480393
  stderr: 0.004850686351309204
- name: gamma_z.maxwell.ratio_1.bin_39
  value: 0.9237809195639547
  stderr: 0.003529254849395713
- name: density_ratio_z.maxwell.ratio_1.bin_39
  value: 0.7860395902416772
  stderr: 0.005822439955806813
- name: gamma_z.maxwell.ratio_1.bin_40
  value: 0.935278074860231
  stderr: 0.004007963772085798
- name: density_ratio_z.maxwell.ratio_1.bin_40
  value: 0.8172306133292299
  stderr: 0.006576574573819055
- name: gamma_z.maxwell.ratio_1.bin_41
  value: 0.9443948831448111
  stderr: 0.004669489827510555
- name: density_ratio_z.maxwell.ratio_1.bin_41
  value: 0.8533481003614128
  stderr: 0.009099581220342712
- name: gamma_z.maxwell.ratio_1.bin_42
  value: 0.9531166826625675
  stderr: 0.0030353817915045713
- name: density_ratio_z.maxwell.ratio_1.bin_42
  value: 0.8948754826313289
  stderr: 0.008950360385607871
- name: gamma_z.maxwell.ratio_1.bin_43
  value: 0.9596935725702608
  stderr: 0.0032866312194312773
- name: density_ratio_z.maxwell.ratio_1.bin_43
  value: 0.9463511067636623
  stderr: 0.008919966874374855
- name: gamma_z.maxwell.ratio_1.bin_44
  value: 0.9663147237062997
  stderr: 0.005166716169703388
- name: density_ratio_z.maxwell.ratio_1.bin_44
  value: 0.9985059523072397
  stderr: 0.009885308545043046
- name: gamma_z.maxwell.ratio_1.bin_45
  value: 0.9734636848543627
  stderr: 0.0041407639059714355
- name: density_ratio_z.maxwell.ratio_1.bin_45
  value: 1.0530369149431413
  stderr: 0.011832287806067222
- name: gamma_z.maxwell.ratio_1.bin_46
  value: 0.9697680101728664
  stderr: 0.005228324390957245
- name: density_ratio_z.maxwell.ratio_1.bin_46
  value: 1.1235630023757286
  stderr: 0.013934946215216003
- name: gamma_z.maxwell.ratio_1.bin_47
  value: 0.9751728589922067
  stderr: 0.004970580849567585
- name: density_ratio_z.maxwell.ratio_1.bin_47
  value: 1.17905576310434
  stderr: 0.013190559324441596
- name: gamma_z.maxwell.ratio_1.bin_48
  value: 0.9763177773592125
  stderr: 0.004776579482491179
- name: density_ratio_z.maxwell.ratio_1.bin_48
  value: 1.2454113882712325
  stderr: 0.015421323161734012
- name: gamma_z.maxwell.ratio_1.bin_49
  value: 0.971299156501687
  stderr: 0.005220920219552002
- name: density_ratio_z.maxwell.ratio_1.bin_49
  value: 1.3072492467790555
  stderr: 0.016895157169166754
- name: gamma_z.maxwell.ratio_1.bin_50
  value: 0.9773730897315418
  stderr: 0.003901142374985268
- name: density_ratio_z.maxwell.ratio_1.bin_50
  value: 1.3726165281278793
  stderr: 0.018698031007961257
- name: gamma_z.maxwell.ratio_1.bin_51
  value: 0.9749677299461867
  stderr: 0.004752914798578622
- name: density_ratio_z.maxwell.ratio_1.bin_51
  value: 1.4581917600871197
  stderr: 0.022867394814768745
- name: gamma_z.maxwell.ratio_1.bin_52
  value: 0.9813544840992838
  stderr: 0.005559039005611213
- name: density_ratio_z.maxwell.ratio_1.bin_52
  value: 1.5117799542636647
  stderr: 0.023858525706711528
- name: gamma_z.maxwell.ratio_1.bin_53
  value: 0.9913075370533603
  stderr: 0.004280725071571969
- name: density_ratio_z.maxwell.ratio_1.bin_53
  value: 1.5658199635335812
  stderr: 0.021561806419469046
- name: gamma_z.maxwell.ratio_1.bin_54
  value: 0.9883577704495715
  stderr: 0.0049233220854886
- name: density_ratio_z.maxwell.ratio_1.bin_54
  value: 1.6431456338834691
  stderr: 0.02351808296908812
- name: gamma_z.maxwell.ratio_1.bin_55
  value: 0.9874321545999767
  stderr: 0.006079490179075928
- name: density_ratio_z.maxwell.ratio_1.bin_55
  value: 1.7136407751298253
  stderr: 0.025268894802964438
- name: gamma_z.maxwell.ratio_1.bin_56
  value: 0.9798440359471025
  stderr: 0.005655079172057783
- name: density_ratio_z.maxwell.ratio_1.bin_56
  value: 1.8056910009959855
  stderr: 0.025865714506761502
- name: gamma_z.maxwell.ratio_1.bin_57
  value: 0.9868369028828389
  stderr: 0.0043898793908400836
- name: density_ratio_z.maxwell.ratio_1.bin_57
  value: 1.881259614121871
  stderr: 0.030705959533153214
- name: gamma_z.maxwell.ratio_1.bin_58
  value: 0.9749468994121926
  stderr: 0.005503069467195813
- name: density_ratio_z.maxwell.ratio_1.bin_58
  value: 1.963524717866881
  stderr: 0.03078801101681422
- name: gamma_z.maxwell.ratio_1.bin_59
  value: 0.9700085899494034
  stderr: 0.004785278860194096
- name: density_ratio_z.maxwell.ratio_1.bin_59
  value: 2.04025244665466
  stderr: 0.02999690174898413
- name: gamma_z.maxwell.ratio_1.bin_60
  value: 0.9773238535891378
  stderr: 0.006713369913104461
- name: density_ratio_z.maxwell.ratio_1.bin_60
  value: 2.115189603886469
  stderr: 0.03764770359956217
- name: gamma_z.maxwell.ratio_1.bin_61
  value: 0.9833163047889839
  stderr: 0.004677368084414013
- name: density_ratio_z.maxwell.ratio_1.bin_61
  value: 2.184179569498435
  stderr: 0.03990800314986398
- name: gamma_z.maxwell.ratio_1.bin_62
  value: 0.9808004508023869
  stderr: 0.005061634421528176
- name: density_ratio_z.maxwell.ratio_1.bin_62
  value: 2.2620259797255176
  stderr: 0.040808797111679014
- name: gamma_z.maxwell.ratio_1.bin_63
  value: 0.972118291428559
  stderr: 0.007706457456876806
- name: density_ratio_z.maxwell.ratio_1.bin_63
  value: 2.3055840576241207
  stderr: 0.04171112098875388
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.3868454940848285
  stderr: 0.001639548759886437
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 3.754241025732338
  stderr: 0.037662223216280315
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.4301928846964655
  stderr: 0.002854630780711455
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 3.3172908825536194
  stderr: 0.035022787128096096
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.4932531710874523
  stderr: 0.0035040478669165443
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 2.894104702177422
  stderr: 0.031005553829677096
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.5447937239840835
  stderr: 0.0031316722003288705
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 2.5647578490302037
  stderr: 0.027819152077251094
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.5887500115317118
  stderr: 0.00443116514906023
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 2.3250323516261373
  stderr: 0.025772956734661213
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.6254552919206844
  stderr: 0.0044221299061302025
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 2.1394798111766082
  stderr: 0.025269952615488034
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.6619501089974782
  stderr: 0.0045427944705818905
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.9877840756772747
  stderr: 0.020673200466014206
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.6907205190845874
  stderr: 0.004721490097195679
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 1.8681122505660575
  stderr: 0.017067113396264034
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.721559985527436
  stderr: 0.0033507588048647488
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 1.750765586715219
  stderr: 0.016708125391153728
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.7472756185431694
  stderr: 0.00416720064738295
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 1.642707166785428
  stderr: 0.01671138638647358
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.7698219927266488
  stderr: 0.004158303925430562
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 1.543783409336713
  stderr: 0.012579506181130634
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.7874504442579384
  stderr: 0.0037693817054956173
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 1.4692189962738158
  stderr: 0.009609314830708194
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8080365673101119
  stderr: 0.005205805115334938
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 1.3774617602700028
  stderr: 0.008880296452871176
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8299041619831559
  stderr: 0.0047509319050186224
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 1.2937430733870934
  stderr: 0.007442464060165081
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8420245985313558
  stderr: 0.0030441661763672533
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 1.2342930913089563
  stderr: 0.00881758394995169
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.857828333617173
  stderr: 0.002041984371193183
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 1.1604542758352805
  stderr: 0.008522999419348271
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8678750822794903
  stderr: 0.003990985379421066
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 1.0989489022488375
  stderr: 0.009043142042403331
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.870284621166188
  stderr: 0.0027953933920798636
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 1.04472583047661
  stderr: 0.008631516460815156
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.88416296528688
  stderr: 0.0026292426161913093
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.9904865340423733
  stderr: 0.006558087029494526
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8894484954640963
  stderr: 0.003145081119394863
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.9358896497705612
  stderr: 0.004906467251271877
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8907156350068773
  stderr: 0.0030752773846042768
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8956322419192279
  stderr: 0.004405968231853869
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.886152419251761
  stderr: 0.004382791279565873
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8601120084584096
  stderr: 0.005594192022950689
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8875684329909894
  stderr: 0.004188864345137424
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8253196550626429
  stderr: 0.005455657173135579
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.8857524025029994
  stderr: 0.005490318908780336
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.7867863301335103
  stderr: 0.007242827779291059
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.8855014193554953
  stderr: 0.004409397244799781
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.7573602433582495
  stderr: 0.005939854580551654
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.8817843982845857
  stderr: 0.003956665938793851
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 0.7284272269866855
  stderr: 0.005294072064400311
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.8778529704495645
  stderr: 0.004199889487554204
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 0.7036143014805575
  stderr: 0.005334436145597095
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.8707206528601803
  stderr: 0.004712055198265491
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 0.6837864426745907
  stderr: 0.005367552123826586
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.867167713772735
  stderr: 0.0045032065064408155
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 0.6725991109670174
  stderr: 0.005587235560099113
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.8612221365303412
  stderr: 0.0042500274378441194
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 0.6658149263278849
  stderr: 0.006232531713965018
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.8576836934122857
  stderr: 0.002464643243644315
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 0.6597979861212958
  stderr: 0.005420096806570138
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.8550240586446585
  stderr: 0.0027159787517661463
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 0.6567861923932641
  stderr: 0.0050650413858091175
- name: gamma_z.maxwell.ratio_5.bin_32
  value: 0.8576409273819231
  stderr: 0.003581984921399351
- name: density_ratio_z.maxwell.ratio_5.bin_32
  value: 0.6541345433561676
  stderr: 0.005208867895840518
- name: gamma_z.maxwell.ratio_5.bin_33
  value: 0.8537913086638652
  stderr: 0.003096854438231722
- name: density_ratio_z.maxwell.ratio_5.bin_33
  value: 0.6628093168817688
  stderr: 0.004255554272268168
- name: gamma_z.maxwell.ratio_5.bin_34
  value: 0.8569799370950006
  stderr: 0.003374348533000352
- name: density_ratio_z.maxwell.ratio_5.bin_34
  value: 0.6704741685045389
  stderr: 0.004560547095895483
- name: gamma_z.maxwell.ratio_5.bin_35
  value: 0.8613558672465915
  stderr: 0.003449524623056404
- name: density_ratio_z.maxwell.ratio_5.bin_35
  value: 0.6786723777018696
  stderr: 0.004957285670528496
- name: gamma_z.maxwell.ratio_5.bin_36
  value: 0.8668397716682373
  stderr: 0.001594653976251465
- name: density_ratio_z.maxwell.ratio_5.bin_36
  value: 0.6875164235231607
  stderr: 0.004708205051345628
- name: gamma_z.maxwell.ratio_5.bin_37
  value: 0.8758143187930374
  stderr: 0.003252298546286154
- name: density_ratio_z.maxwell.ratio_5.bin_37
  value: 0.7072633859982065
  stderr: 0.004998930651861294
- name: gamma_z.maxwell.ratio_5.bin_38
  value: 0.8792562320257425
  stderr: 0.003814942410891474
- name: density_ratio_z.maxwell.ratio_5.bin_38
  value: 0.7248902219932435
  stderr: 0.005011582703088191
- name: gamma_z.maxwell.ratio_5.bin_39
  value: 0.880036929583577
  stderr: 0.004111238241886997
- name: density_ratio_z.maxwell.ratio_5.bin_39
  value: 0.7557993389081907
  stderr: 0.004509895940355919
- name: gamma_z.maxwell.ratio_5.bin_40
  value: 0.886040524485489
  stderr: 0.004000598459857923
- name: density_ratio_z.maxwell.ratio_5.bin_40
  value: 0.7819834489659145
  stderr: 0.004034798524386898
- name: gamma_z.maxwell.ratio_5.bin_41
  value: 0.8831202438087019
  stderr: 0.003910582702680247
- name: density_ratio_z.maxwell.ratio_5.bin_41
  value: 0.8171269890509905
  stderr: 0.003855554915569211
- name: gamma_z.maxwell.ratio_5.bin_42
  value: 0.8818686478570172
  stderr: 0.00310701315671853
- name: density_ratio_z.maxwell.ratio_5.bin_42
  value: 0.8550128165461377
  stderr: 0.004195176592647387
- name: gamma_z.maxwell.ratio_5.bin_43
  value: 0.8850299790239555
  stderr: 0.004393125569311225
- name: density_ratio_z.maxwell.ratio_5.bin_43
  value: 0.8935013267345535
  stderr: 0.00520190447293658
- name: gamma_z.maxwell.ratio_5.bin_44
  value: 0.8781418401232708
  stderr: 0.004390167993582668
- name: density_ratio_z.maxwell.ratio_5.bin_44
  value: 0.9389659716063327
  stderr: 0.005241488770497351
- name: gamma_z.maxwell.ratio_5.bin_45
  value: 0.8744661895109116
  stderr: 0.004171695093980559
- name: density_ratio_z.maxwell.ratio_5.bin_45
  value: 0.9866923700380252
  stderr: 0.0073196664352866755
- name: gamma_z.maxwell.ratio_5.bin_46
  value: 0.8740201520450852
  stderr: 0.00417112518083598
- name: density_ratio_z.maxwell.ratio_5.bin_46
  value: 1.040890545786724
  stderr: 0.007154271152846068
- name: gamma_z.maxwell.ratio_5.bin_47
  value: 0.8621617053231886
  stderr: 0.00428003593606969
- name: density_ratio_z.maxwell.ratio_5.bin_47
  value: 1.094689770462395
  stderr: 0.007859246970691389
- name: gamma_z.maxwell.ratio_5.bin_48
  value: 0.855519584177846
  stderr: 0.00486115186524118
- name: density_ratio_z.maxwell.ratio_5.bin_48
  value: 1.1442437719654046
  stderr: 0.008748713963046667
- name: gamma_z.maxwell.ratio_5.bin_49
  value: 0.8468806347463734
  stderr: 0.003997283224641279
- name: density_ratio_z.maxwell.ratio_5.bin_49
  value: 1.2076819204451927
  stderr: 0.008989026686545196
- name: gamma_z.maxwell.ratio_5.bin_50
  value: 0.8263710370555204
  stderr: 0.004228077509307005
- name: density_ratio_z.maxwell.ratio_5.bin_50
  value: 1.285003421418833
  stderr: 0.010181542800527969
- name: gamma_z.maxwell.ratio_5.bin_51
  value: 0.8139076015178139
  stderr: 0.004621695537414501
- name: density_ratio_z.maxwell.ratio_5.bin_51
  value: 1.3564045544947423
  stderr: 0.011918597100781423
- name: gamma_z.maxwell.ratio_5.bin_52
  value: 0.8022320112516035
  stderr: 0.005175782980028835
- name: density_ratio_z.maxwell.ratio_5.bin_52
  value: 1.425927433863756
  stderr: 0.015280116813458148
- name: gamma_z.maxwell.ratio_5.bin_53
  value: 0.7763966266422351
  stderr: 0.004435538912809217
- name: density_ratio_z.maxwell.ratio_5.bin_53
  value: 1.517925726745581
  stderr: 0.015882044065497612
- name: gamma_z.maxwell.ratio_5.bin_54
  value: 0.7540657642603599
  stderr: 0.005098901441385737
- name: density_ratio_z.maxwell.ratio_5.bin_54
  value: 1.6129771611508705
  stderr: 0.01634290391629663
- name: gamma_z.maxwell.ratio_5.bin_55
  value: 0.728517749969288
  stderr: 0.006532293038301529
- name: density_ratio_z.maxwell.ratio_5.bin_55
  value: 1.7109761944053934
  stderr: 0.01804854093682119
- name: gamma_z.maxwell.ratio_5.bin_56
  value: 0.7002096855559546
  stderr: 0.004760807158085596
- name: density_ratio_z.maxwell.ratio_5.bin_56
  value: 1.837934696567052
  stderr: 0.0214925552745933
- name: gamma_z.maxwell.ratio_5.bin_57
  value: 0.6710195640202551
  stderr: 0.0029064749005716724
- name: density_ratio_z.maxwell.ratio_5.bin_57
  value: 1.9668779658696238
  stderr: 0.02448776407468452
- name: gamma_z.maxwell.ratio_5.bin_58
  value: 0.6417187009654839
  stderr: 0.0033635593563561004
- name: density_ratio_z.maxwell.ratio_5.bin_58
  value: 2.0893401570345516
  stderr: 0.027010299505545527
- name: gamma_z.maxwell.ratio_5.bin_59
  value: 0.6048944086906627
  stderr: 0.0025316229386589157
- name: density_ratio_z.maxwell.ratio_5.bin_59
  value: 2.2706432603145985
  stderr: 0.027254012802524145
- name: gamma_z.maxwell.ratio_5.bin_60
  value: 0.557895821685142
  stderr: 0.003002825029429931
- name: density_ratio_z.maxwell.ratio_5.bin_60
  value: 2.5105870314310224
  stderr: 0.034157170747825656
- name: gamma_z.maxwell.ratio_5.bin_61
  value: 0.505767992196667
  stderr: 0.0017357849616406436
- name: density_ratio_z.maxwell.ratio_5.bin_61
  value: 2.8054751341262825
  stderr: 0.03648734216499445
- name: gamma_z.maxwell.ratio_5.bin_62
  value: 0.4354166586293954
  stderr: 0.0024593794386748072
- name: density_ratio_z.maxwell.ratio_5.bin_62
  value: 3.2953394698531446
  stderr: 0.048962201697823636
- name: gamma_z.maxwell.ratio_5.bin_63
  value: 0.387103460288744
  stderr: 0.002440504929010236
- name: density_ratio_z.maxwell.ratio_5.bin_63
  value: 3.764520362008513
  stderr: 0.05024199703591016
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.15791856890457184
  stderr: 0.0009401271919984659
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 5.174405645408472
  stderr: 0.060019659074668434
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.2100726832229274
  stderr: 0.001025995304769663
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 3.7797521845404582
  stderr: 0.04639055363011698
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.28569880353539645
  stderr: 0.0022491986723458144
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 2.8366673091732797
  stderr: 0.03400466667698638
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.34833641126635034
  stderr: 0.00289388164739615
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 2.412031913799819
  stderr: 0.02402682359760978
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.40387422888926017
  stderr: 0.0027575307868535535
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 2.11575310843114
  stderr: 0.018987327889491427
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.45498786584382045
  stderr: 0.003790174496708161
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.8958921611753474
  stderr: 0.016127162771815834
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.4966485652992912
  stderr: 0.0029890768529230033
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 1.733063546086354
  stderr: 0.017800127852806373
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.5407328451319307
  stderr: 0.00399215716736203
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 1.5905913547786033
  stderr: 0.015871158731089147
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.5782458959170175
  stderr: 0.003965478014685461
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 1.4796855902568764
  stderr: 0.013420951501381697
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.6131854916709437
  stderr: 0.004275155925977997
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 1.372850212679319
  stderr: 0.01128198555460857
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.6445014703782262
  stderr: 0.004037089902822071
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 1.2955120982373203
  stderr: 0.013171660572000737
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.6794752338075417
  stderr: 0.0035894557382876798
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 1.2059525018361203
  stderr: 0.011970945996838026
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.7025316627352323
  stderr: 0.003839138724822158
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 1.1527205284641473
  stderr: 0.00925901735220015
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7272457969191959
  stderr: 0.004222562985100689
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 1.0898824338348432
  stderr: 0.010120963330341367
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7452374867526224
  stderr: 0.0033567959824219893
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 1.0438078287569723
  stderr: 0.011096195482138953
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7654620510889794
  stderr: 0.0034287246489203864
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.9968001262423677
  stderr: 0.008528049340784535
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7823174325768268
  stderr: 0.00452867651372387
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.945270282938968
  stderr: 0.008343450224427095
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7956250426014918
  stderr: 0.003356211490930868
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.900121111847879
  stderr: 0.00796773966339654
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.8060535819162861
  stderr: 0.003456548780303569
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.8650799903025467
  stderr: 0.007184316190087977
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.8115455610060709
  stderr: 0.002981269358906908
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.8357678824194937
  stderr: 0.005795287346219385
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.8162056084512299
  stderr: 0.0032810037184965203
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.8125605281147202
  stderr: 0.00471085701450246
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.8203784143852757
  stderr: 0.003376042294288049
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7853020053811571
  stderr: 0.005256637473578445
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.8242956505549108
  stderr: 0.0038576849426092998
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.7595536215734235
  stderr: 0.004862287725287323
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.8251127551334411
  stderr: 0.0029525839018773657
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.7354104366012433
  stderr: 0.003713550915185618
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.8261263509703557
  stderr: 0.00391054781606478
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.7165527390015418
  stderr: 0.004252867965232256
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.8267337041885773
  stderr: 0.0046051985340599165
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.7043082138754903
  stderr: 0.004009338145018222
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.826952491439328
  stderr: 0.003792203478627734
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 0.6915042358363432
  stderr: 0.003990639424304241
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.83009723461579
  stderr: 0.0033341562402617536
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 0.6737653214126078
  stderr: 0.004216831960673173
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.8312448338052403
  stderr: 0.002823823627273302
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 0.6632445641326761
  stderr: 0.004328594854295597
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.8257587473078724
  stderr: 0.0021369662852978415
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 0.6630088015032494
  stderr: 0.004589287803639977
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.8323676324506986
  stderr: 0.002738811996040096
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 0.6570596985416512
  stderr: 0.003963187005718676
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.8306424479899862
  stderr: 0.002804262828672858
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 0.6534431888752359
  stderr: 0.0033218830596294163
- name: gamma_z.maxwell.ratio_25.bin_32
  value: 0.8296554095278157
  stderr: 0.003541500721553334
- name: density_ratio_z.maxwell.ratio_25.bin_32
  value: 0.6560008578769587
  stderr: 0.004454000548488787
- name: gamma_z.maxwell.ratio_25.bin_33
  value: 0.8302485635132897
  stderr: 0.0045421114424259315
- name: density_ratio_z.maxwell.ratio_25.bin_33
  value: 0.6567461031956523
  stderr: 0.003931014126921174
- name: gamma_z.maxwell.ratio_25.bin_34
  value: 0.8320689300909976
  stderr: 0.004206279434951537
- name: density_ratio_z.maxwell.ratio_25.bin_34
  value: 0.661829422451385
  stderr: 0.0043590659328635786
- name: gamma_z.maxwell.ratio_25.bin_35
  value: 0.8360042523209981
  stderr: 0.0040455179390859195
- name: density_ratio_z.maxwell.ratio_25.bin_35
  value: 0.6626659429450222
  stderr: 0.0040899358788154885
- name: gamma_z.maxwell.ratio_25.bin_36
  value: 0.8352136740230949
  stderr: 0.003060439314724091
- name: density_ratio_z.maxwell.ratio_25.bin_36
  value: 0.6704845627074105
  stderr: 0.0043010892464448005
- name: gamma_z.maxwell.ratio_25.bin_37
  value: 0.837623164584443
  stderr: 0.0039029067253606
- name: density_ratio_z.maxwell.ratio_25.bin_37
  value: 0.6791563487330378
  stderr: 0.004501270822054108
- name: gamma_z.maxwell.ratio_25.bin_38
  value: 0.8344698851264242
  stderr: 0.003654651929165145
- name: density_ratio_z.maxwell.ratio_25.bin_38
  value: 0.6948100094989579
  stderr: 0.00556044828997698
- name: gamma_z.maxwell.ratio_25.bin_39
  value: 0.833738827950562
  stderr: 0.0033419705507939015
- name: density_ratio_z.maxwell.ratio_25.bin_39
  value: 0.7158813740789944
  stderr: 0.0054494558097612925
- name: gamma_z.maxwell.ratio_25.bin_40
  value: 0.8299205931745149
  stderr: 0.0032927064252745715
- name: density_ratio_z.maxwell.ratio_25.bin_40
  value: 0.7423907257519186
  stderr: 0.004541818768095431
- name: gamma_z.maxwell.ratio_25.bin_41
  value: 0.8286093430166627
  stderr: 0.003014860107149352
- name: density_ratio_z.maxwell.ratio_25.bin_41
  value: 0.7602477673852829
  stderr: 0.0049927014812911
- name: gamma_z.maxwell.ratio_25.bin_42
  value: 0.8198669549079377
  stderr: 0.004235064914054467
- name: density_ratio_z.maxwell.ratio_25.bin_42
  value: 0.7890844600749515
  stderr: 0.007330289494384732
- name: gamma_z.maxwell.ratio_25.bin_43
  value: 0.817278522883555
  stderr: 0.0030155417962424796
- name: density_ratio_z.maxwell.ratio_25.bin_43
  value: 0.8119560011839164
  stderr: 0.006292424857572793
- name: gamma_z.maxwell.ratio_25.bin_44
  value: 0.8084816432638285
  stderr: 0.0033633372952488034
- name: density_ratio_z.maxwell.ratio_25.bin_44
  value: 0.8447790043607246
  stderr: 0.007264480227155267
- name: gamma_z.maxwell.ratio_25.bin_45
  value: 0.799794721297102
  stderr: 0.0035427487372023565
- name: density_ratio_z.maxwell.ratio_25.bin_45
  value: 0.8772428428373885
  stderr: 0.006701089408538817
- name: gamma_z.maxwell.ratio_25.bin_46
  value: 0.7930601833651322
  stderr: 0.00365507301119708
- name: density_ratio_z.maxwell.ratio_25.bin_46
  value: 0.9060300311493399
  stderr: 0.00737208938789248
- name: gamma_z.maxwell.ratio_25.bin_47
  value: 0.779416623780449
  stderr: 0.003962112240842509
- name: density_ratio_z.maxwell.ratio_25.bin_47
  value: 0.9406669610920685
  stderr: 0.007398753382325345
- name: gamma_z.maxwell.ratio_25.bin_48
  value: 0.7586096482047768
  stderr: 0.00426419501855214
- name: density_ratio_z.maxwell.ratio_25.bin_48
  value: 0.9935140153726649
  stderr: 0.008252079817016847
- name: gamma_z.maxwell.ratio_25.bin_49
  value: 0.7406794873849133
  stderr: 0.0035231572024317856
- name: density_ratio_z.maxwell.ratio_25.bin_49
  value: 1.0488385310952144
  stderr: 0.006097926164865476
- name: gamma_z.maxwell.ratio_25.bin_50
  value: 0.7174384207363106
  stderr: 0.005125152787466867
- name: density_ratio_z.maxwell.ratio_25.bin_50
  value: 1.1031000222752008
  stderr: 0.009019856592194649
- name: gamma_z.maxwell.ratio_25.bin_51
  value: 0.6904608852971676
  stderr: 0.004069434535866639
- name: density_ratio_z.maxwell.ratio_25.bin_51
  value: 1.1672837615835987
  stderr: 0.008801107192010715
- name: gamma_z.maxwell.ratio_25.bin_52
  value: 0.6644854636263855
  stderr: 0.0027442805740234143
- name: density_ratio_z.maxwell.ratio_25.bin_52
  value: 1.2294935123953015
  stderr: 0.011266911131781325
- name: gamma_z.maxwell.ratio_25.bin_53
  value: 0.636650590647996
  stderr: 0.0023243578667258022
- name: density_ratio_z.maxwell.ratio_25.bin_53
  value: 1.303382725742388
  stderr: 0.011902284497789035
- name: gamma_z.maxwell.ratio_25.bin_54
  value: 0.6038702521914233
  stderr: 0.002441217949939261
- name: density_ratio_z.maxwell.ratio_25.bin_54
  value: 1.3885289959671894
  stderr: 0.011488171316136848
- name: gamma_z.maxwell.ratio_25.bin_55
  value: 0.5726880250441762
  stderr: 0.002338413187656793
- name: density_ratio_z.maxwell.ratio_25.bin_55
  value: 1.47435932214249
  stderr: 0.013447326417724748
- name: gamma_z.maxwell.ratio_25.bin_56
  value: 0.5348215239605096
  stderr: 0.0027401262259429365
- name: density_ratio_z.maxwell.ratio_25.bin_56
  value: 1.5920218691143704
  stderr: 0.014207886972339101
- name: gamma_z.maxwell.ratio_25.bin_57
  value: 0.49631674502327394
  stderr: 0.0028198203140205806
- name: density_ratio_z.maxwell.ratio_25.bin_57
  value: 1.7133936538162335
  stderr: 0.017610802475616735
- name: gamma_z.maxwell.ratio_25.bin_58
  value: 0.45244015285556094
  stderr: 0.0017764955513773406
- name: density_ratio_z.maxwell.ratio_25.bin_58
  value: 1.8778453073337589
  stderr: 0.01374844367139269
- name: gamma_z.maxwell.ratio_25.bin_59
  value: 0.40407972898875943
  stderr: 0.0023648226168700966
- name: density_ratio_z.maxwell.ratio_25.bin_59
  value: 2.082227441426557
  stderr: 0.017974818353332797
- name: gamma_z.maxwell.ratio_25.bin_60
  value: 0.35157154905242394
  stderr: 0.0026977187479641784
- name: density_ratio_z.maxwell.ratio_25.bin_60
  value: 2.365382322822278
  stderr: 0.027769402700438706
- name: gamma_z.maxwell.ratio_25.bin_61
  value: 0.2909592313878911
  stderr: 0.001681998949132512
- name: density_ratio_z.maxwell.ratio_25.bin_61
  value: 2.7786966661223076
  stderr: 0.0288183927641465
- name: gamma_z.maxwell.ratio_25.bin_62
  value: 0.21354403711492456
  stderr: 0.0009819830021367524
- name: density_ratio_z.maxwell.ratio_25.bin_62
  value: 3.666266767966252
  stderr: 0.02923684859843116
- name: gamma_z.maxwell.ratio_25.bin_63
  value: 0.15991214144730673
  stderr: 0.0008121536252589888
- name: density_ratio_z.maxwell.ratio_25.bin_63
  value: 5.080601081470804
  stderr: 0.04690923092625611
