target: fig1
quality: paper
seed: 2007103201
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
geometry:
  bins: 32.0
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  lx: 48.0
  lz: 32.0
statistics:
- name: bulk_gamma.gaussian.ratio_1
  value: 0.90772115389679
  stderr: 0.0014270640081277906
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.899028905732344
  stderr: 0.002064518638959548
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9098134661033316
  stderr: 0.0014342886656860871
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: 0.2791057762684121
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: 0.9449708067208828
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: 0.755638338922426
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: -1.0380062255253693
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 1.9997764703696055
  stderr: 0.002894553066001354
- name: wall_power.a.gaussian.ratio_1
  value: 2.212097913135919
  stderr: 0.00784121265279183
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 2.007493588388046
  stderr: 0.005088553571420337
- name: wall_power.b.gaussian.ratio_1
  value: 0.8075259750783329
  stderr: 0.006296982624652929
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9330808546915241
  stderr: 0.0043009374008846
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.012926986680025676
  stderr: 0.0027031712905351414
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.025359700794734152
  stderr: 0.004152138515845768
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 0.5097452365333078
  stderr: 0.14639948974968084
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.025359700794734152
  stderr: 0.004152138515845768
- name: wall_density_ratio.gaussian.ratio_1
  value: 1.3334318103894274
  stderr: 0.008549048866826232
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.8663951319072887
  stderr: 0.003480736385871885
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8200891729443882
  stderr: 0.0014559040112187146
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8361003671972701
  stderr: 0.002533672757581558
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.8210022775036058
  stderr: 0.0014870999420640361
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: 0.40494977422327255
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: -0.875605634956251
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: -0.27255681144023947
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: 0.6964076197293435
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 2.0042530748560456
  stderr: 0.0032926035767048205
- name: wall_power.a.gaussian.ratio_5
  value: -0.13756122205995144
  stderr: 0.022308739548124505
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 1.9987030796638383
  stderr: 0.006736272301769497
- name: wall_power.b.gaussian.ratio_5
  value: 9.521779762053614
  stderr: 0.06085905955032497
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.3377326363516184
  stderr: 0.0010246720532809794
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: 0.025215695270978555
  stderr: 0.0019582693786812885
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.48235653659276984
  stderr: 0.0018975223191996066
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: 0.05227605175436223
  stderr: 0.004001840614750601
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.4823565365927699
  stderr: 0.001897522319199611
- name: wall_density_ratio.gaussian.ratio_5
  value: 2.1964647482195425
  stderr: 0.008418844318509597
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.8100186490588875
  stderr: 0.005372595788317769
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.7593236511427979
  stderr: 0.0011914558350861063
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.7880785302361324
  stderr: 0.0024289446271321654
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.758902171261117
  stderr: 0.0011920860537000888
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: 1.2376922352376547
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: 0.7458432887692599
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: 0.3479166878483844
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: -0.6077930170616022
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 1.9954831947790186
  stderr: 0.0024977995164299277
- name: wall_power.a.gaussian.ratio_25
  value: -40.31680811668178
  stderr: 0.23360422821414992
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 1.998701342741554
  stderr: 0.003930524334667875
- name: wall_power.b.gaussian.ratio_25
  value: 111.31884418314168
  stderr: 0.5648332677068101
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.13579647762341657
  stderr: 0.0005084178084867758
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.04509196822192274
  stderr: 0.0017306648304538596
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6235271735193813
  stderr: 0.001474920618240807
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.0723175671196648
  stderr: 0.0026997485473057884
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6235271735193813
  stderr: 0.0014749206182407993
- name: wall_density_ratio.gaussian.ratio_25
  value: 3.41592601971764
  stderr: 0.01843497427649973
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.7437686258927048
  stderr: 0.005299236808105565
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.08763198095240177
  stderr: 0.0020386682351909292
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.06076552180159034
  stderr: 0.0018812824075197943
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9341184749604736
  stderr: 0.0064347306610894476
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 1.303538488406182
  stderr: 0.014377086396335947
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9313705498545354
  stderr: 0.0031242616157692036
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 1.26328095611457
  stderr: 0.013099596408841044
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9327635982774782
  stderr: 0.003987364616175982
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 1.2055390056961488
  stderr: 0.010281322386616689
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9254212884491579
  stderr: 0.0034440989729050036
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 1.155962096734113
  stderr: 0.00927206940590642
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9263530937276272
  stderr: 0.0033242079845026734
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 1.1058209835991122
  stderr: 0.007825112966723472
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9264291349727922
  stderr: 0.0034864364918436737
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.0667277088469156
  stderr: 0.005668613874102976
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9240140447847287
  stderr: 0.003333555854021103
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.0251207512534433
  stderr: 0.005840271789576689
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9230727474207762
  stderr: 0.00280467492249314
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 0.9954745703670265
  stderr: 0.0042640795491794845
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.922330736368278
  stderr: 0.003493629093350208
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 0.9643000211521762
  stderr: 0.005519490629772094
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9204305483295571
  stderr: 0.0032885526294810135
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 0.9382105965631367
  stderr: 0.005975931540723972
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9115703242476234
  stderr: 0.0029156070352548526
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 0.9156421579903068
  stderr: 0.005699103601197741
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.906900066984977
  stderr: 0.0024657647378173372
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 0.8969637233486076
  stderr: 0.006293758964333121
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9042872061981224
  stderr: 0.002802128452624051
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 0.8831772692106127
  stderr: 0.0056338254583829135
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.9007817290639628
  stderr: 0.003346173418533244
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 0.876076863299748
  stderr: 0.0038887446089265736
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.8994206138215353
  stderr: 0.0031251923348299122
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 0.8673425069808762
  stderr: 0.004464541261948295
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.8981936130303046
  stderr: 0.0028237042344099327
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 0.8659967407295724
  stderr: 0.004431163898841218
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.8970198633079879
  stderr: 0.0022474361120974817
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 0.8667945767471851
  stderr: 0.0033804100667133457
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9014815327695481
  stderr: 0.0028410347811499478
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 0.8650064040887364
  stderr: 0.0033746962725664438
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9041920904998262
  stderr: 0.0021442185911442844
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 0.8727109439724144
  stderr: 0.004426580463745181
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9046846357629299
  stderr: 0.00397385653892164
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.8879426671389165
  stderr: 0.005198543791580914
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9055507214486881
  stderr: 0.0036085361711070112
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9041230035081397
  stderr: 0.004943642444332172
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9115276874621067
  stderr: 0.004074982458416925
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9196856150222528
  stderr: 0.004988610877536366
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9184599437572538
  stderr: 0.0043089495473315744
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.9442026613551703
  stderr: 0.004995132340703474
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9167071492959392
  stderr: 0.003878448465029896
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.9777138833619218
  stderr: 0.005754659032527387
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9272182306502041
  stderr: 0.0037277365740704884
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 1.013252874864368
  stderr: 0.005765968180255256
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9256166218188564
  stderr: 0.00298515115253503
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 1.0546787267079314
  stderr: 0.004929364651778267
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.931754324080713
  stderr: 0.0032845039597392722
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 1.096596866328072
  stderr: 0.008859965315163318
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.9262992451637642
  stderr: 0.002524419389643383
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 1.1568376149059743
  stderr: 0.008816973676759222
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.9254903681925901
  stderr: 0.0030307309704293585
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 1.2088083636902356
  stderr: 0.009066412752409464
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.9269112998028439
  stderr: 0.0029325815770026202
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 1.2511701614679083
  stderr: 0.009305119784700043
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.924542754047081
  stderr: 0.004136962044077773
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 1.3201755071808237
  stderr: 0.01080493041021637
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.9316841562197397
  stderr: 0.005230875035852863
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 1.364345627943842
  stderr: 0.017144800041615407
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.33634302437763763
  stderr: 0.002107707950139518
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 2.195351587389734
  stderr: 0.01971980639770485
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.4607956826209647
  stderr: 0.0021709407775977892
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 1.6316732920284522
  stderr: 0.012420011338714891
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.5617213848813386
  stderr: 0.002369015518589653
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 1.3429496959364946
  stderr: 0.009153424606399983
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.6321274807438623
  stderr: 0.0017263339054314527
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 1.201156476086917
  stderr: 0.0076160488456980075
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6789966984594843
  stderr: 0.002867870604642754
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 1.1157598712845964
  stderr: 0.009225353739289377
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.7162133003724467
  stderr: 0.002589803476789852
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.0454558179276785
  stderr: 0.0078085717187884015
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.746395010254247
  stderr: 0.003663210410187065
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 0.9972903621253358
  stderr: 0.008632860105764008
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7720850410260587
  stderr: 0.002725528123253417
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 0.949422565030236
  stderr: 0.007275801028834351
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7930617934469487
  stderr: 0.002939575130876203
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 0.9161170080382661
  stderr: 0.007528850350749891
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.801149891994911
  stderr: 0.0038522560615045255
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 0.8898825115232903
  stderr: 0.007309772058710713
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.8137573889207568
  stderr: 0.003036347938065775
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 0.867567536407798
  stderr: 0.00645468622571703
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.826949385001422
  stderr: 0.0030976480391223366
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 0.849017240215054
  stderr: 0.004141655493686698
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8295772016611809
  stderr: 0.0033750797710397095
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 0.8290345843247635
  stderr: 0.004092532398480832
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8297140211659085
  stderr: 0.003180606108661728
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 0.8265782102452134
  stderr: 0.0037304387233214557
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8348508898896181
  stderr: 0.003234033202629141
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 0.8179391693212624
  stderr: 0.004244966106337146
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8365050331138735
  stderr: 0.004045695982528812
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 0.8105750513090428
  stderr: 0.006014871260937861
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8347972730150629
  stderr: 0.0034736012703905864
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 0.8094620615482928
  stderr: 0.005038767967525963
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8382482727705259
  stderr: 0.0031872815429066087
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 0.81091790556355
  stderr: 0.004174993163898918
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8340706198680824
  stderr: 0.002484805867516679
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.8178435685448893
  stderr: 0.0029678145028347288
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8238128531547683
  stderr: 0.0031547941789101665
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.8319117411390344
  stderr: 0.004738078021302739
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.822774899069843
  stderr: 0.00234630034567954
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8426387010544836
  stderr: 0.004328413279016232
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8111703600553131
  stderr: 0.0033663119812652486
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8590976988096595
  stderr: 0.004890398092380285
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.7996584869156089
  stderr: 0.002590789967279781
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8891812457525365
  stderr: 0.004595268232172572
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.7913283970663878
  stderr: 0.001966507235777929
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.9051355512078524
  stderr: 0.006110688727228507
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.7716520171595266
  stderr: 0.003239603923246736
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.934129902294974
  stderr: 0.0060469093188575285
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.7497252930171955
  stderr: 0.0030203780386078433
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.974277525947715
  stderr: 0.007160049121331856
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.7216418549034486
  stderr: 0.0016727611216395529
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 1.029449648770915
  stderr: 0.006672747948649611
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.680934080280954
  stderr: 0.0026668596276952622
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 1.0994112279552692
  stderr: 0.00850884244866114
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.6319496781400655
  stderr: 0.0029618937616644188
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 1.1947373372096055
  stderr: 0.010606844833379384
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.5661186210924165
  stderr: 0.002731878070854785
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 1.330863890670751
  stderr: 0.01130918841051533
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.45919416040000155
  stderr: 0.0022174326778383337
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 1.6244520069585673
  stderr: 0.013601605880191747
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.33899122517092284
  stderr: 0.0017894778100712206
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 2.197573473544335
  stderr: 0.02217976156182114
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.13679752474222553
  stderr: 0.0011082224912526122
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 3.4344101056565837
  stderr: 0.03271250274217594
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2684517408356053
  stderr: 0.001588200657104284
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 1.7842808715636598
  stderr: 0.01460743706237158
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.39553178671965006
  stderr: 0.0019350746970631502
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 1.3187634312688437
  stderr: 0.010247682842481369
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.47682907743332037
  stderr: 0.0020303911161648103
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 1.1482156522255165
  stderr: 0.010685473220695494
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.5438880174987494
  stderr: 0.0016182257100453663
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.039494182962311
  stderr: 0.0070061291496758635
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.6002204948199568
  stderr: 0.0031919039096485824
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 0.9622738547330184
  stderr: 0.007539479501156077
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.6472513221523709
  stderr: 0.0037148471989652244
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 0.9019723070220783
  stderr: 0.007003362593593502
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.6815641440893232
  stderr: 0.003201560598215617
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 0.8629604401127603
  stderr: 0.006304016672565245
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.7136585222155556
  stderr: 0.0029556218276757164
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 0.8317424880427753
  stderr: 0.005689571553600112
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.7353570840303801
  stderr: 0.0029017091052911718
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 0.8059888115466626
  stderr: 0.005486513403978791
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.7527589053699127
  stderr: 0.0019673501964780917
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 0.7836409322693905
  stderr: 0.00416127713747975
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.7642401086393801
  stderr: 0.0021695651401025203
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 0.7686636806070675
  stderr: 0.004328035533446904
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.775481316032832
  stderr: 0.003055516932925844
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 0.7608152214150683
  stderr: 0.004743159751945453
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7783704771318245
  stderr: 0.0029867421326995876
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 0.7544143475931833
  stderr: 0.00545198798936729
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7855068775643432
  stderr: 0.0035381458998651636
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 0.747685097235479
  stderr: 0.0056907242026117905
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7908997272633326
  stderr: 0.002672056915913362
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.7433120182946883
  stderr: 0.005500396436206105
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7916304981005023
  stderr: 0.0035907281862955854
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.7442273476658791
  stderr: 0.005309358576399346
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7842770180163516
  stderr: 0.003915667947460124
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.7512428376430234
  stderr: 0.005285593414046161
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.7794391339568078
  stderr: 0.004149220984357032
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.7563506411271878
  stderr: 0.0059241474479505025
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.7693520339640799
  stderr: 0.00260986578023448
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.7592428470681629
  stderr: 0.004056852833261842
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.760642653490583
  stderr: 0.002688645549746366
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.7716067602464146
  stderr: 0.004935216400350424
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.7436879996617105
  stderr: 0.0023948263554726197
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7894370810525548
  stderr: 0.005162426150809704
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.7239843943007486
  stderr: 0.0027266825294099384
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.8095103978880094
  stderr: 0.004936328431376246
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.6998916685464205
  stderr: 0.0029431155345442227
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.837218620966953
  stderr: 0.005495561116213457
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.6724078210286502
  stderr: 0.0028554491335703457
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.8661337208543645
  stderr: 0.0038510737398195737
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.6425366218681079
  stderr: 0.002726494389969331
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.9013233075531718
  stderr: 0.004899635336505247
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.5952935940163163
  stderr: 0.0031468544547770564
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.9574132971908501
  stderr: 0.007619632530958509
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.5409394230321561
  stderr: 0.002268490756035216
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 1.0388743469517734
  stderr: 0.007559738666666165
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.4757910415554948
  stderr: 0.0023992746304283934
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 1.1417537063261947
  stderr: 0.008412812929046743
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.38955523082890126
  stderr: 0.001889699721321706
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 1.326340443814993
  stderr: 0.012478017141849495
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.2660943104045615
  stderr: 0.0014733466543840308
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 1.7855616113508275
  stderr: 0.01758160727818902
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.13484522418078607
  stderr: 0.0006848949964373524
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 3.3975891375487577
  stderr: 0.032271020666862174
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9202089291778196
  stderr: 0.0021515250998933927
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.9068067722063144
  stderr: 0.002889936888129445
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.922922388823738
  stderr: 0.0022078493906954964
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -0.4507743314534443
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: -0.8083238660925717
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: 1.5869207059223587
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: -0.06501291972355522
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.0056919659796932
  stderr: 0.00326376979578414
- name: wall_power.a.maxwell.ratio_1
  value: 3.9553641593391013
  stderr: 0.011102869377610444
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 2.993068244824775
  stderr: 0.006022116811539192
- name: wall_power.b.maxwell.ratio_1
  value: 1.3627909567365268
  stderr: 0.009532477510475977
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9903640860717995
  stderr: 0.003674382744019193
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.01923967832477891
  stderr: 0.0017933003619677035
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.07015515689397989
  stderr: 0.003991982334988879
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 0.2742446767506252
  stderr: 0.021596225482449792
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.07015515689397989
  stderr: 0.003991982334988879
- name: wall_density_ratio.maxwell.ratio_1
  value: 1.3243270402698017
  stderr: 0.00618472760616122
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.8629519738160704
  stderr: 0.0043874318744824845
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.012487775281029623
  stderr: 0.0025817768956215075
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8200349814297812
  stderr: 0.0017356785570565591
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8347592819071119
  stderr: 0.002667752849076674
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.821149466892943
  stderr: 0.0017624505385609337
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: -1.870490887407724
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: -0.8367270826215898
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: -1.2025585157040852
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: 0.08386810021025332
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 3.0016693841442166
  stderr: 0.0034612290805514406
- name: wall_power.a.maxwell.ratio_5
  value: 0.47297462230459675
  stderr: 0.03622838268221546
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 3.0093945932751205
  stderr: 0.008369286266667369
- name: wall_power.b.maxwell.ratio_5
  value: 16.032959634333206
  stderr: 0.0960591421666956
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.38666867125132665
  stderr: 0.0010779214835038686
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: 0.02658728745309158
  stderr: 0.00209629137313175
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.4333663101784545
  stderr: 0.0018072899536828735
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: 0.061350609931222586
  stderr: 0.004792509465909504
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.43336631017845456
  stderr: 0.0018072899536828524
- name: wall_density_ratio.maxwell.ratio_5
  value: 2.176681941558208
  stderr: 0.00989674816079459
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.8011401541301414
  stderr: 0.0034990690999799185
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: -0.0000541915146070604
  stderr: 0.002265444005776502
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.7563583601106234
  stderr: 0.001399904620262454
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.7904605228266884
  stderr: 0.0023112688250921526
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.7557060843951742
  stderr: 0.0013910293660132258
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: -0.8439521468890143
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: 0.3393278304483263
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: -0.4195997126355329
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: 0.7093296294864143
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 2.9990154529029542
  stderr: 0.003138297898245282
- name: wall_power.a.maxwell.ratio_25
  value: -63.12859889494886
  stderr: 0.28799046636721204
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 3.0049345525260995
  stderr: 0.006852763583058498
- name: wall_power.b.maxwell.ratio_25
  value: 191.84689301105217
  stderr: 0.7940018920217201
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.16089043811281875
  stderr: 0.0003682062484369987
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.05548616977397536
  stderr: 0.0019323549423625058
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.5954679219978046
  stderr: 0.0016166961232683377
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.09318078728375216
  stderr: 0.0031670475634018934
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.5954679219978046
  stderr: 0.0016166961232683273
- name: wall_density_ratio.maxwell.ratio_25
  value: 3.438943124244739
  stderr: 0.011469437428697547
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.7234834394414541
  stderr: 0.0031253840367235436
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.0029652910321744663
  stderr: 0.0018382872334847175
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.10017394774803845
  stderr: 0.0027643516977579412
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.06367662131915774
  stderr: 0.0022298683815997087
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9875068932862733
  stderr: 0.004690863547497234
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 1.3254088150253742
  stderr: 0.014989303493174315
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.991606450123173
  stderr: 0.0031089000024009127
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 1.2854836548882185
  stderr: 0.014552389513365864
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9856937008246798
  stderr: 0.0030370413029125786
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 1.2401263069250255
  stderr: 0.010095725838018607
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.979901341763109
  stderr: 0.004990741074936888
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 1.1874770489057382
  stderr: 0.010871777056308835
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9727849740298359
  stderr: 0.0042804194797164945
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 1.137063977363391
  stderr: 0.009663532079571368
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9630037327620745
  stderr: 0.003261073685592712
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.0970255035158942
  stderr: 0.0066686699629330375
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9506441700507207
  stderr: 0.0031854421055268977
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.0611746566356808
  stderr: 0.006117690481111081
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9475452212071518
  stderr: 0.00361821313733025
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.0179511067957627
  stderr: 0.006673477505541335
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.940596919364798
  stderr: 0.003694288674395548
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 0.9826802044029381
  stderr: 0.005220441856166491
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9327725184868957
  stderr: 0.005129507105246963
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 0.9568287911713316
  stderr: 0.006591042918528176
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9315182621033138
  stderr: 0.004569005644135994
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 0.9276957739343621
  stderr: 0.005760754669348496
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9201928788176995
  stderr: 0.003269671648084442
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 0.9100200076454024
  stderr: 0.0050205575887043346
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9171853142452262
  stderr: 0.003561343065969925
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 0.8832635325611332
  stderr: 0.0050522525092007884
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9109691705327504
  stderr: 0.005150482472083612
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 0.8736091342109836
  stderr: 0.004913892302205984
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9047086813318617
  stderr: 0.004701746735566859
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 0.8733873549851072
  stderr: 0.006341225863760659
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.906312681985908
  stderr: 0.003858012290745484
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 0.8643867181922792
  stderr: 0.004824552428558163
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9061899317741197
  stderr: 0.003681991963238075
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 0.8615207608132676
  stderr: 0.004770640622099121
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9100157937333682
  stderr: 0.0037545048524018723
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 0.8690748173118045
  stderr: 0.0048849206967385836
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9134432699849729
  stderr: 0.0037101376585815258
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 0.8785491471569642
  stderr: 0.0061817506917749235
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9158878765352342
  stderr: 0.003286318209163365
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 0.8925171817932636
  stderr: 0.0049130754861703395
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9179629046164133
  stderr: 0.004477576135156142
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.910120728733943
  stderr: 0.004769574700005272
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9263826429150068
  stderr: 0.004330367509049311
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9343924481124355
  stderr: 0.005807789158702501
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9314419415209578
  stderr: 0.003914154670117534
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.958170877902181
  stderr: 0.006570802688484951
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9377620788965884
  stderr: 0.0036966537214624907
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.9929347820603808
  stderr: 0.006216031779767973
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9465880245841377
  stderr: 0.0038280413667307776
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 1.0228100068968407
  stderr: 0.007000541095750475
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9543515081928202
  stderr: 0.0032522811990149023
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 1.0565019376014395
  stderr: 0.007422862391221195
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9634307815335215
  stderr: 0.003954066566940507
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 1.0927319154322988
  stderr: 0.007403785582256139
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9701217135603658
  stderr: 0.004623235809708878
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 1.13461678474848
  stderr: 0.008372760043957941
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.9829228934017502
  stderr: 0.003916174192529992
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 1.1910254179032853
  stderr: 0.009702980177942789
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.988041281058332
  stderr: 0.003190383357063327
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 1.2455652049072548
  stderr: 0.010889993016000767
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.9951876150766751
  stderr: 0.004679262400366598
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 1.2904702560686914
  stderr: 0.01184701963432858
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.9934215312603645
  stderr: 0.00519107120651926
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 1.3232438882886117
  stderr: 0.01288964827070103
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.38849770979813614
  stderr: 0.0014796605307799044
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 2.144684868648197
  stderr: 0.018190455742717614
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.46156582214712927
  stderr: 0.001790195658625499
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 1.7540669885566742
  stderr: 0.012857023723455858
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.5548781137410861
  stderr: 0.0019009982407712945
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 1.4332320140514936
  stderr: 0.01232562414164064
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.6231763476910839
  stderr: 0.0025509147815497464
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 1.2642256733583157
  stderr: 0.011404060339284842
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.6726887670391071
  stderr: 0.0028138171661324005
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 1.1523624871018368
  stderr: 0.010174390499552698
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.7084882753593207
  stderr: 0.003262251817662757
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 1.066748682024151
  stderr: 0.009402099233239333
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.7410348913892213
  stderr: 0.00313372232093028
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.0053210788469464
  stderr: 0.00808396274062912
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.7696698262581073
  stderr: 0.002754951805896678
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 0.9511525633141291
  stderr: 0.006437430789789236
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7849800314537041
  stderr: 0.0036411501906555913
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 0.918193910425586
  stderr: 0.0046313994454541966
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.8027578750794903
  stderr: 0.003218652861567461
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 0.8802646260118331
  stderr: 0.004543105777721221
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.8142355619182284
  stderr: 0.0030735577455586
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 0.8527810062200201
  stderr: 0.004818270148252413
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.8224493495067962
  stderr: 0.0038410515626537056
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 0.8381375850029532
  stderr: 0.0041237803612214005
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8278968180434964
  stderr: 0.0030905950674508446
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 0.8246806264390775
  stderr: 0.0036314891581214143
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8351037144337347
  stderr: 0.003120039153340188
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 0.8097680044037192
  stderr: 0.004455008437178601
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8359267523385574
  stderr: 0.003772084507117883
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 0.8043368470091696
  stderr: 0.003290857108846619
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8361281008433492
  stderr: 0.003086712656978979
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 0.7998394640099219
  stderr: 0.0035346529069233087
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8322214135729317
  stderr: 0.0030003441701984715
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 0.8024382743432532
  stderr: 0.004158478162291658
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8347608608736093
  stderr: 0.0034863198021831627
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 0.8057292674827629
  stderr: 0.00405291884880413
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.834051151600935
  stderr: 0.0034958170100465834
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.8185276187334039
  stderr: 0.005690519467407667
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8305401895440023
  stderr: 0.003776152589331198
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.8311710027695974
  stderr: 0.00498025299399437
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8245365678407139
  stderr: 0.003451389052532291
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8467429816060942
  stderr: 0.004779439541922524
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8166483513509747
  stderr: 0.004439080505927714
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8661695609749918
  stderr: 0.004910172428098242
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8031814668685419
  stderr: 0.0030721791529507362
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.89268446431425
  stderr: 0.006168196146681305
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.7851414976074338
  stderr: 0.0035693357452264607
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.9199034035517768
  stderr: 0.007640423108708491
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.7673140464142599
  stderr: 0.0031326815767551796
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.9634624333555324
  stderr: 0.006166192885748932
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.7435928865160122
  stderr: 0.002617474345753767
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 1.0214169513349072
  stderr: 0.0067567851330055505
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.7115064449829529
  stderr: 0.002523935525089484
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 1.0857250013016688
  stderr: 0.005794792810057118
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.6712225037871102
  stderr: 0.0030656623940427956
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 1.1730845705886188
  stderr: 0.008077095902912381
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.6176613993975401
  stderr: 0.00331816520841735
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 1.2870024203704875
  stderr: 0.010168380787898513
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.5512486723559911
  stderr: 0.003228474763959974
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 1.4588539870735595
  stderr: 0.012391853894723035
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.45729398333751786
  stderr: 0.002333100683449875
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 1.7926492702922614
  stderr: 0.014883280655794466
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.3848508291071199
  stderr: 0.0022379020070084636
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 2.20915409132352
  stderr: 0.018074289205093002
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.16059159670507592
  stderr: 0.0007258178925818869
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 3.429072562492638
  stderr: 0.019650994217463292
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.2463420999938002
  stderr: 0.0009715839918447463
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 2.0647985214755344
  stderr: 0.012769689468454151
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.360708746890246
  stderr: 0.001688031545007716
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 1.4602051106537721
  stderr: 0.010381805583115475
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.44142911871451473
  stderr: 0.002251418569722671
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 1.2371967948718896
  stderr: 0.010219240409772998
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.5088579488778244
  stderr: 0.0008329195256359524
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 1.1033879468285988
  stderr: 0.0061910517931758205
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.5696986734631267
  stderr: 0.002031622108402958
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.0034487493528232
  stderr: 0.005497259560767447
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.6213620214725831
  stderr: 0.0017802209825993273
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 0.9292052724726215
  stderr: 0.005236730284266559
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.6610801241484419
  stderr: 0.0027445514380475167
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 0.8751365557113019
  stderr: 0.005134181521832166
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.6950737390200589
  stderr: 0.002900238000128955
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 0.8379949803528733
  stderr: 0.006134808200524345
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.7209801495777033
  stderr: 0.0033594309919527596
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 0.804085037652051
  stderr: 0.005670286412249838
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.7431546079909431
  stderr: 0.003560447854813973
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 0.778894914836689
  stderr: 0.005933950709497649
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.7555680954224491
  stderr: 0.002680312326131125
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 0.7632885046183622
  stderr: 0.0036587784944969943
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.7683570916902603
  stderr: 0.0035621032759913375
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 0.7514532074509596
  stderr: 0.004069632518238722
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.781841723970197
  stderr: 0.003693139042824511
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 0.7355059973202688
  stderr: 0.002806225089378053
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7884432301878497
  stderr: 0.0034260943463210436
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 0.7266394224378319
  stderr: 0.003358412911719933
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7928925533717993
  stderr: 0.0029470584376224828
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.7222418176824302
  stderr: 0.0033539892905708113
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.79268319661595
  stderr: 0.0020727736779134914
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.7247266979908513
  stderr: 0.0033684179419721213
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7878231111311548
  stderr: 0.003597364507294969
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.7298825637304653
  stderr: 0.004491787463701169
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7843129591191866
  stderr: 0.0032024720953366275
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.7355665383103747
  stderr: 0.003869223395003798
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.7764576938944913
  stderr: 0.0026132623954701786
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.7472007139252266
  stderr: 0.0040653355990776865
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.7588484769039847
  stderr: 0.002893106809841037
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.7614598520886644
  stderr: 0.004404230990037877
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.7400705786215509
  stderr: 0.0030312629683367496
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7844921353988543
  stderr: 0.005043401956499583
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.7194227941059985
  stderr: 0.0030116589243260497
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.8033149057030363
  stderr: 0.00570008004453195
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.6958037601463974
  stderr: 0.0030894181092055097
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.8328841970286796
  stderr: 0.006143221039918392
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.6607871762160565
  stderr: 0.002096243435067633
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.880695845195426
  stderr: 0.005234116262357928
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.6195233514981576
  stderr: 0.0018203234279611585
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.9318853901922276
  stderr: 0.00630498016821878
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.5709441995215813
  stderr: 0.0016511895307981942
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 1.0049630550873543
  stderr: 0.007311194515111124
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.5132264223129719
  stderr: 0.002318527037295845
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 1.1051088160825022
  stderr: 0.008361455753851828
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.44371659811546854
  stderr: 0.0022550645961124174
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 1.2411434804063661
  stderr: 0.009828175956808285
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.3591609084677864
  stderr: 0.0016777468169186893
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 1.4730637307670327
  stderr: 0.00983097396686675
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.2470805042631586
  stderr: 0.0009477465087405889
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 2.0701086363216805
  stderr: 0.01407572931911592
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.16117171039311975
  stderr: 0.0007700993209092147
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 3.448799321302956
  stderr: 0.02616444274232981
