target: fig2
quality: paper
seed: 6584094785198406902
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig2.yaml
overrides:
- seed=6584094785198406902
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
  value: 0.9172396825488149
  stderr: 0.001089834322706644
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.8731213776130963
  stderr: 0.001672247955251157
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9617024210563632
  stderr: 0.0013106247098284335
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: -1.1904870867656492
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: 0.6270206445256349
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: -0.7451849454293213
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: -0.3350529847834334
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 1.9986958421086405
  stderr: 0.004036161256111834
- name: wall_power.a.gaussian.ratio_1
  value: 1.652610000603921
  stderr: 0.007633169298410894
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 1.9962314956713803
  stderr: 0.009426802557164384
- name: wall_power.b.gaussian.ratio_1
  value: 0.34046119561269056
  stderr: 0.003850409319657297
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9321482145206863
  stderr: 0.0039018722445375307
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.054517061081049145
  stderr: 0.0019373929543785745
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.014908531971871364
  stderr: 0.004015543101174002
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 3.6567692368309017
  stderr: 1.052595875287077
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.014908531971871364
  stderr: 0.004015543101174002
- name: wall_density_ratio.gaussian.ratio_1
  value: 2.3389243350022735
  stderr: 0.02364779734714358
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.6636608246714006
  stderr: 0.003944134047566628
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8714232885762596
  stderr: 0.0015334309047640576
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8524507712402057
  stderr: 0.0015658110447627207
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.9012392687632456
  stderr: 0.001890236534384022
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: -0.7866980429917433
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: -1.4684647950812129
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: 0.31732272584943594
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: 0.16929248728859392
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 2.00389251734119
  stderr: 0.0037538070940772387
- name: wall_power.a.gaussian.ratio_5
  value: 1.3691332416682593
  stderr: 0.011219224609134947
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 2.0018622205680834
  stderr: 0.006477487705878158
- name: wall_power.b.gaussian.ratio_5
  value: 3.3748178086747727
  stderr: 0.030798035912459977
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.3226038130342758
  stderr: 0.002526002382659052
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: -0.014138594792288628
  stderr: 0.0021704387433992564
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.5488194755419837
  stderr: 0.002978368610306976
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: -0.02576183138968626
  stderr: 0.003980365334886684
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.5488194755419838
  stderr: 0.002978368610307074
- name: wall_density_ratio.gaussian.ratio_5
  value: 3.8824797794751906
  stderr: 0.02795562586586794
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.6507818361307688
  stderr: 0.0023806565945887377
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.818636262596106
  stderr: 0.001363119147621236
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.8258231803872609
  stderr: 0.0023892092798308033
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.8298853940827166
  stderr: 0.0014499327620608007
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: 1.9927415128571968
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: 1.5494287073467576
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: -1.184191045654562
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: -1.0318786667517776
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 2.004414945838656
  stderr: 0.0036585972459243056
- name: wall_power.a.gaussian.ratio_25
  value: -8.71047482226519
  stderr: 0.10490135431658833
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 1.9992969283548367
  stderr: 0.007442256312678378
- name: wall_power.b.gaussian.ratio_25
  value: 42.562394381070305
  stderr: 0.33379079294654845
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.12339259328191939
  stderr: 0.0006521726615149873
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.013886058618980512
  stderr: 0.0010567878564618448
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6952436693141866
  stderr: 0.0015739638240586699
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.019972937880438697
  stderr: 0.0014942463187593608
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6952436693141866
  stderr: 0.001573963824058621
- name: wall_density_ratio.gaussian.ratio_25
  value: 5.462976199512779
  stderr: 0.04034680970586974
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.6650296539467629
  stderr: 0.005658996101959027
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.045816393972555325
  stderr: 0.0018812626585979336
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.05278702598015361
  stderr: 0.0020517076181310926
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9316007958174838
  stderr: 0.0060596083696554046
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 2.3418432145295207
  stderr: 0.03686857691821178
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9267164401441865
  stderr: 0.007478136295303025
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 2.3081913093298714
  stderr: 0.03040161465292055
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9296079097984324
  stderr: 0.0060334303506581815
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 2.2012235759560586
  stderr: 0.026524334080724517
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9358625349682806
  stderr: 0.006927221017172457
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 2.0954348408217913
  stderr: 0.03432935243558034
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9368490554917164
  stderr: 0.00848984553326467
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 2.0156818638266136
  stderr: 0.03451677990338564
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9433477304791542
  stderr: 0.007225310374857818
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.9166785597268585
  stderr: 0.03212126687170002
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9520234579298403
  stderr: 0.005905286531038403
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.8339076574873567
  stderr: 0.029256088016347645
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.952105390421593
  stderr: 0.004144621792554919
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.7711124622438594
  stderr: 0.02447661074616415
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9593396120229678
  stderr: 0.005049166601226464
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 1.6885766760568046
  stderr: 0.02381378679094991
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9594701495154334
  stderr: 0.004681318324377892
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 1.6124992773066757
  stderr: 0.023156812072987337
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9566212294781702
  stderr: 0.004226146328705269
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 1.5319600741995227
  stderr: 0.01973372612932376
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9575589116892953
  stderr: 0.004098327473738015
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 1.4655215833973865
  stderr: 0.020998207930453188
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9523600734253186
  stderr: 0.004185153228651267
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 1.4083412548060652
  stderr: 0.021495784560389912
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.9451765116723622
  stderr: 0.003999032335982895
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 1.3551822467889176
  stderr: 0.018176780268728362
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.9513033459534839
  stderr: 0.0027530133838943
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 1.2863400141130257
  stderr: 0.015220417036860133
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9549110708067001
  stderr: 0.0034281104114016335
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 1.2177516101276153
  stderr: 0.011937231259741424
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.95271191192815
  stderr: 0.005553918831451644
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 1.1570141919496288
  stderr: 0.011327324483392505
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9563638168416045
  stderr: 0.0046506156562509
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 1.1023222266452701
  stderr: 0.010253661054408891
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9584261073471837
  stderr: 0.004357601897408169
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 1.034316597955153
  stderr: 0.010116395385530016
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9498747933145404
  stderr: 0.004708563640941503
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.9849438805674471
  stderr: 0.007915396201718395
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9497291345969366
  stderr: 0.004177752000497266
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9415093897848232
  stderr: 0.008680321202390547
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.939958891520568
  stderr: 0.0042808257312424184
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.8982078793371584
  stderr: 0.008747290912823882
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.934000145321585
  stderr: 0.0037735196358623653
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.8515857848428285
  stderr: 0.0075674509608462965
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9244138414408769
  stderr: 0.003708952234734153
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.8176443828550052
  stderr: 0.005456959256522705
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9129056449983131
  stderr: 0.003057556842127429
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.7838076693679941
  stderr: 0.006653054222829111
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9063859286777067
  stderr: 0.002691735054836351
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 0.7540531728495222
  stderr: 0.007176881562022691
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9009506156660579
  stderr: 0.002313119937614324
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 0.7267164843768904
  stderr: 0.0063033438646789
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.8950361968961565
  stderr: 0.004105546785984772
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 0.7076003569902702
  stderr: 0.006229799225585703
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.8843488816021106
  stderr: 0.002358272662954602
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 0.6929079786211826
  stderr: 0.006055094580873548
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.8802333319910846
  stderr: 0.002957355467027797
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 0.6738542932012623
  stderr: 0.004104604681238957
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.8741277093063149
  stderr: 0.002709618374012111
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 0.6683042391334202
  stderr: 0.0047258050703592085
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.8730058284066358
  stderr: 0.002608773386365309
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 0.6642983500739337
  stderr: 0.004247722084630988
- name: gamma_z.gaussian.ratio_1.bin_32
  value: 0.8714507098300912
  stderr: 0.002107894059738849
- name: density_ratio_z.gaussian.ratio_1.bin_32
  value: 0.663024983941911
  stderr: 0.004027766343366066
- name: gamma_z.gaussian.ratio_1.bin_33
  value: 0.8739012629093432
  stderr: 0.0021250165966023734
- name: density_ratio_z.gaussian.ratio_1.bin_33
  value: 0.6683678370225377
  stderr: 0.0035813453019956946
- name: gamma_z.gaussian.ratio_1.bin_34
  value: 0.8774995653410397
  stderr: 0.0028406506632122196
- name: density_ratio_z.gaussian.ratio_1.bin_34
  value: 0.6780765258290469
  stderr: 0.004807858465715065
- name: gamma_z.gaussian.ratio_1.bin_35
  value: 0.8823140982822248
  stderr: 0.0024370267930634466
- name: density_ratio_z.gaussian.ratio_1.bin_35
  value: 0.6916007586964528
  stderr: 0.005947127216209295
- name: gamma_z.gaussian.ratio_1.bin_36
  value: 0.8886581256910455
  stderr: 0.0022659385710486306
- name: density_ratio_z.gaussian.ratio_1.bin_36
  value: 0.709170469721117
  stderr: 0.007677895472439624
- name: gamma_z.gaussian.ratio_1.bin_37
  value: 0.8975760166094793
  stderr: 0.0029131700477537893
- name: density_ratio_z.gaussian.ratio_1.bin_37
  value: 0.7259808769842155
  stderr: 0.007826310130102885
- name: gamma_z.gaussian.ratio_1.bin_38
  value: 0.9050346194748499
  stderr: 0.00349678654270096
- name: density_ratio_z.gaussian.ratio_1.bin_38
  value: 0.7486984790367591
  stderr: 0.008874503054998985
- name: gamma_z.gaussian.ratio_1.bin_39
  value: 0.9162698964501896
  stderr: 0.003694823743766863
- name: density_ratio_z.gaussian.ratio_1.bin_39
  value: 0.7788295028774406
  stderr: 0.008983823571593734
- name: gamma_z.gaussian.ratio_1.bin_40
  value: 0.9261968850809836
  stderr: 0.0030630018779716204
- name: density_ratio_z.gaussian.ratio_1.bin_40
  value: 0.8073847433378534
  stderr: 0.010775325713369541
- name: gamma_z.gaussian.ratio_1.bin_41
  value: 0.9347412378728057
  stderr: 0.003302157080997411
- name: density_ratio_z.gaussian.ratio_1.bin_41
  value: 0.8492392142892797
  stderr: 0.010935877730431592
- name: gamma_z.gaussian.ratio_1.bin_42
  value: 0.9375611771169238
  stderr: 0.0035036797643419916
- name: density_ratio_z.gaussian.ratio_1.bin_42
  value: 0.8924198167293533
  stderr: 0.012081774609532527
- name: gamma_z.gaussian.ratio_1.bin_43
  value: 0.9464327566553928
  stderr: 0.005488925034443955
- name: density_ratio_z.gaussian.ratio_1.bin_43
  value: 0.9354168543087926
  stderr: 0.011206073907243276
- name: gamma_z.gaussian.ratio_1.bin_44
  value: 0.9465197212091295
  stderr: 0.005558012003255045
- name: density_ratio_z.gaussian.ratio_1.bin_44
  value: 0.9867689456608162
  stderr: 0.013373487613481104
- name: gamma_z.gaussian.ratio_1.bin_45
  value: 0.9454590073049977
  stderr: 0.0036823706356996725
- name: density_ratio_z.gaussian.ratio_1.bin_45
  value: 1.0433773004362332
  stderr: 0.012623839420573917
- name: gamma_z.gaussian.ratio_1.bin_46
  value: 0.9531322924868516
  stderr: 0.0037537221500149676
- name: density_ratio_z.gaussian.ratio_1.bin_46
  value: 1.09225416242718
  stderr: 0.011753608257475864
- name: gamma_z.gaussian.ratio_1.bin_47
  value: 0.9564496893909025
  stderr: 0.002721623146071396
- name: density_ratio_z.gaussian.ratio_1.bin_47
  value: 1.151587202013455
  stderr: 0.011947484139035942
- name: gamma_z.gaussian.ratio_1.bin_48
  value: 0.9581109532015217
  stderr: 0.0045142646586607445
- name: density_ratio_z.gaussian.ratio_1.bin_48
  value: 1.209228073901408
  stderr: 0.011764689734991866
- name: gamma_z.gaussian.ratio_1.bin_49
  value: 0.959266863271541
  stderr: 0.004250825964940734
- name: density_ratio_z.gaussian.ratio_1.bin_49
  value: 1.2732969275610129
  stderr: 0.015167460191666444
- name: gamma_z.gaussian.ratio_1.bin_50
  value: 0.9547744240286768
  stderr: 0.0039277063638074525
- name: density_ratio_z.gaussian.ratio_1.bin_50
  value: 1.3342625265083812
  stderr: 0.017755073545324258
- name: gamma_z.gaussian.ratio_1.bin_51
  value: 0.9492700016828991
  stderr: 0.004126017334967278
- name: density_ratio_z.gaussian.ratio_1.bin_51
  value: 1.402910309029348
  stderr: 0.015857449149189837
- name: gamma_z.gaussian.ratio_1.bin_52
  value: 0.9537456394992657
  stderr: 0.003913593202727288
- name: density_ratio_z.gaussian.ratio_1.bin_52
  value: 1.4718407203315422
  stderr: 0.015282994965279852
- name: gamma_z.gaussian.ratio_1.bin_53
  value: 0.9435805872375463
  stderr: 0.003964979695581507
- name: density_ratio_z.gaussian.ratio_1.bin_53
  value: 1.5483409444333958
  stderr: 0.014932653856631966
- name: gamma_z.gaussian.ratio_1.bin_54
  value: 0.9445396910505934
  stderr: 0.005068072800803089
- name: density_ratio_z.gaussian.ratio_1.bin_54
  value: 1.6200717118014287
  stderr: 0.019642993278218297
- name: gamma_z.gaussian.ratio_1.bin_55
  value: 0.9515019278321762
  stderr: 0.0044381423168571976
- name: density_ratio_z.gaussian.ratio_1.bin_55
  value: 1.6847896956264803
  stderr: 0.020725892946673135
- name: gamma_z.gaussian.ratio_1.bin_56
  value: 0.9362989323113302
  stderr: 0.005473205094441411
- name: density_ratio_z.gaussian.ratio_1.bin_56
  value: 1.7579659147232989
  stderr: 0.02320329862416551
- name: gamma_z.gaussian.ratio_1.bin_57
  value: 0.9351814087528422
  stderr: 0.006363473980372824
- name: density_ratio_z.gaussian.ratio_1.bin_57
  value: 1.8326313454080703
  stderr: 0.025112564560172655
- name: gamma_z.gaussian.ratio_1.bin_58
  value: 0.9359457523294228
  stderr: 0.004866714706499197
- name: density_ratio_z.gaussian.ratio_1.bin_58
  value: 1.9005368079676048
  stderr: 0.02363966678946323
- name: gamma_z.gaussian.ratio_1.bin_59
  value: 0.9335993145611906
  stderr: 0.004632397150845858
- name: density_ratio_z.gaussian.ratio_1.bin_59
  value: 1.9933347504762782
  stderr: 0.031249035653732042
- name: gamma_z.gaussian.ratio_1.bin_60
  value: 0.926668061641999
  stderr: 0.0064398119398254485
- name: density_ratio_z.gaussian.ratio_1.bin_60
  value: 2.0780974779934067
  stderr: 0.03577280783602894
- name: gamma_z.gaussian.ratio_1.bin_61
  value: 0.9271145733024927
  stderr: 0.005760133440173457
- name: density_ratio_z.gaussian.ratio_1.bin_61
  value: 2.1587181965381044
  stderr: 0.03534817383668548
- name: gamma_z.gaussian.ratio_1.bin_62
  value: 0.9197408158093413
  stderr: 0.006031728076815886
- name: density_ratio_z.gaussian.ratio_1.bin_62
  value: 2.283209889126835
  stderr: 0.030172001583891033
- name: gamma_z.gaussian.ratio_1.bin_63
  value: 0.9325072286241157
  stderr: 0.006128329274495997
- name: density_ratio_z.gaussian.ratio_1.bin_63
  value: 2.3360155705789545
  stderr: 0.033370954915615654
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.32271424638994956
  stderr: 0.003133865729489434
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 3.8658599668741345
  stderr: 0.034209827108942964
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.4133602692893859
  stderr: 0.0028326430506232956
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 3.1102755145844023
  stderr: 0.031929296333177835
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.49819658375429665
  stderr: 0.004207225903262264
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 2.6277226258304065
  stderr: 0.03063652064746736
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.554225569652889
  stderr: 0.002950165697479954
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 2.3590262919243186
  stderr: 0.022678981470317636
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6018827302987751
  stderr: 0.004510350365757604
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 2.162305259374387
  stderr: 0.02021714446506744
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.6427450203120219
  stderr: 0.0037821011509983804
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 2.0096018273001164
  stderr: 0.01919337469551242
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.6770663617770579
  stderr: 0.0035872616524138656
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 1.8658418173720666
  stderr: 0.019366558888420198
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7029758843396432
  stderr: 0.0044764149999713876
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 1.7611447651225167
  stderr: 0.0198972897180438
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7320433984672897
  stderr: 0.004028292886906405
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 1.647818104766583
  stderr: 0.019584002549414784
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.7567034674442306
  stderr: 0.005442043371033217
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 1.5535118877985483
  stderr: 0.019283344003843163
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.7799927873176326
  stderr: 0.004365762057339697
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 1.4727489182766624
  stderr: 0.019673422834496444
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8035330931087542
  stderr: 0.0028248971346477307
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 1.3806501429066655
  stderr: 0.017958242216261595
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8183229370283353
  stderr: 0.003045454096127453
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 1.3166262562363065
  stderr: 0.014126573848547163
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8307549518353501
  stderr: 0.0030547326090838963
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 1.2564488882552094
  stderr: 0.014058375492696371
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8402040396994255
  stderr: 0.0033451912099313284
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 1.1883812234892372
  stderr: 0.011703715512754202
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8564061768375814
  stderr: 0.004127641548723836
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 1.1233945440318376
  stderr: 0.01049787450056842
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8659112024505018
  stderr: 0.004430892043118649
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 1.0696345952810271
  stderr: 0.010480114562172214
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.869706595636015
  stderr: 0.003917585147483954
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 1.015790686827949
  stderr: 0.009088531785121198
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.880312460234684
  stderr: 0.004770467360024582
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.9619493066639235
  stderr: 0.008451242535637898
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8771794526910923
  stderr: 0.00433040398660871
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.9263089791230386
  stderr: 0.00835411413577257
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8848578855533514
  stderr: 0.0036071746259156226
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8832953493170295
  stderr: 0.00884877104612979
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8836127276578671
  stderr: 0.004679263274113141
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8382131509409135
  stderr: 0.008040353720535316
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.882013636971263
  stderr: 0.003864283105068223
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8057070012804995
  stderr: 0.00647271749641149
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.8855038783765224
  stderr: 0.004231242566467669
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.7724515138610639
  stderr: 0.005064203400395527
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.8820900200277139
  stderr: 0.00470297735151121
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.7460206680619424
  stderr: 0.004927525561403321
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.876467740839082
  stderr: 0.003035068914725112
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.7258696855980502
  stderr: 0.003737955132739066
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.8711120575334534
  stderr: 0.0022818554528490358
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 0.7020047266698689
  stderr: 0.0038516142932411607
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.867113409646013
  stderr: 0.002730180327048449
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 0.6850823558985828
  stderr: 0.003493504381883125
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.8595947489079332
  stderr: 0.004128987126305102
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 0.6749156697681952
  stderr: 0.004476919666618461
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.8552352123761181
  stderr: 0.003160269118663511
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 0.6649890487609942
  stderr: 0.004211746217787609
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.8520214915785765
  stderr: 0.0026383576805465506
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 0.6550263986809963
  stderr: 0.003907235745519459
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.8502708409542212
  stderr: 0.002729117357056544
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 0.6502152678854631
  stderr: 0.002399061552259318
- name: gamma_z.gaussian.ratio_5.bin_32
  value: 0.8542255198853437
  stderr: 0.002198004387868916
- name: density_ratio_z.gaussian.ratio_5.bin_32
  value: 0.6513485627501558
  stderr: 0.002978082032752156
- name: gamma_z.gaussian.ratio_5.bin_33
  value: 0.8532852325426815
  stderr: 0.0028316822819359757
- name: density_ratio_z.gaussian.ratio_5.bin_33
  value: 0.658833042050388
  stderr: 0.0044263360725592515
- name: gamma_z.gaussian.ratio_5.bin_34
  value: 0.8553315465899515
  stderr: 0.003343767220345806
- name: density_ratio_z.gaussian.ratio_5.bin_34
  value: 0.6646980387455059
  stderr: 0.003936040095947723
- name: gamma_z.gaussian.ratio_5.bin_35
  value: 0.861801834070028
  stderr: 0.00420278725755835
- name: density_ratio_z.gaussian.ratio_5.bin_35
  value: 0.6741817052107181
  stderr: 0.004557268142305471
- name: gamma_z.gaussian.ratio_5.bin_36
  value: 0.8655799186132167
  stderr: 0.004526812964208449
- name: density_ratio_z.gaussian.ratio_5.bin_36
  value: 0.6864034843187138
  stderr: 0.005524848038322088
- name: gamma_z.gaussian.ratio_5.bin_37
  value: 0.8709845183940979
  stderr: 0.0032498241209383077
- name: density_ratio_z.gaussian.ratio_5.bin_37
  value: 0.7067547314421649
  stderr: 0.005977200590999379
- name: gamma_z.gaussian.ratio_5.bin_38
  value: 0.8777978159418127
  stderr: 0.0031593384009428833
- name: density_ratio_z.gaussian.ratio_5.bin_38
  value: 0.7257925372956133
  stderr: 0.0043156504383740565
- name: gamma_z.gaussian.ratio_5.bin_39
  value: 0.8767519509816011
  stderr: 0.0032354136390186053
- name: density_ratio_z.gaussian.ratio_5.bin_39
  value: 0.7536459907806421
  stderr: 0.004189254305931101
- name: gamma_z.gaussian.ratio_5.bin_40
  value: 0.8814582835677911
  stderr: 0.0036986085611042684
- name: density_ratio_z.gaussian.ratio_5.bin_40
  value: 0.7804571377520721
  stderr: 0.0054604324991547135
- name: gamma_z.gaussian.ratio_5.bin_41
  value: 0.8867991419765939
  stderr: 0.004446565459468309
- name: density_ratio_z.gaussian.ratio_5.bin_41
  value: 0.8116486268054092
  stderr: 0.007668668757664202
- name: gamma_z.gaussian.ratio_5.bin_42
  value: 0.8840064969466602
  stderr: 0.0032880026879532017
- name: density_ratio_z.gaussian.ratio_5.bin_42
  value: 0.8481769432014031
  stderr: 0.007172324955971649
- name: gamma_z.gaussian.ratio_5.bin_43
  value: 0.880741998064116
  stderr: 0.0035931553016074255
- name: density_ratio_z.gaussian.ratio_5.bin_43
  value: 0.8858445979575026
  stderr: 0.009271324960505641
- name: gamma_z.gaussian.ratio_5.bin_44
  value: 0.8827563389805416
  stderr: 0.002683410556143404
- name: density_ratio_z.gaussian.ratio_5.bin_44
  value: 0.9256317168107681
  stderr: 0.009345011296256782
- name: gamma_z.gaussian.ratio_5.bin_45
  value: 0.8813041930416566
  stderr: 0.003984836233888959
- name: density_ratio_z.gaussian.ratio_5.bin_45
  value: 0.9621005139101486
  stderr: 0.007783947878339767
- name: gamma_z.gaussian.ratio_5.bin_46
  value: 0.8668673774685727
  stderr: 0.003894021040946823
- name: density_ratio_z.gaussian.ratio_5.bin_46
  value: 1.0198882664370128
  stderr: 0.008645221002638266
- name: gamma_z.gaussian.ratio_5.bin_47
  value: 0.8628497059412303
  stderr: 0.0033718828720322477
- name: density_ratio_z.gaussian.ratio_5.bin_47
  value: 1.071710588304069
  stderr: 0.011079591248316709
- name: gamma_z.gaussian.ratio_5.bin_48
  value: 0.8545239452701039
  stderr: 0.003995783449977036
- name: density_ratio_z.gaussian.ratio_5.bin_48
  value: 1.1320140485459598
  stderr: 0.012472275181173935
- name: gamma_z.gaussian.ratio_5.bin_49
  value: 0.8415999286281017
  stderr: 0.0038184714967033325
- name: density_ratio_z.gaussian.ratio_5.bin_49
  value: 1.1938025274948476
  stderr: 0.012440570917508931
- name: gamma_z.gaussian.ratio_5.bin_50
  value: 0.82574046386673
  stderr: 0.004021228481568519
- name: density_ratio_z.gaussian.ratio_5.bin_50
  value: 1.263407673289298
  stderr: 0.01296704612938275
- name: gamma_z.gaussian.ratio_5.bin_51
  value: 0.8125945727935162
  stderr: 0.003951839402252555
- name: density_ratio_z.gaussian.ratio_5.bin_51
  value: 1.329079967093215
  stderr: 0.016723973280238374
- name: gamma_z.gaussian.ratio_5.bin_52
  value: 0.7951685358100217
  stderr: 0.005167709443269497
- name: density_ratio_z.gaussian.ratio_5.bin_52
  value: 1.4015453475724384
  stderr: 0.01721129276221147
- name: gamma_z.gaussian.ratio_5.bin_53
  value: 0.7821964791301205
  stderr: 0.003478369424144671
- name: density_ratio_z.gaussian.ratio_5.bin_53
  value: 1.4728454532531725
  stderr: 0.014704349253643289
- name: gamma_z.gaussian.ratio_5.bin_54
  value: 0.7618385490109876
  stderr: 0.003716671749212126
- name: density_ratio_z.gaussian.ratio_5.bin_54
  value: 1.5531268406425576
  stderr: 0.01865934154464731
- name: gamma_z.gaussian.ratio_5.bin_55
  value: 0.7350648056087535
  stderr: 0.0044723672060063184
- name: density_ratio_z.gaussian.ratio_5.bin_55
  value: 1.6551945098645808
  stderr: 0.01744422746257197
- name: gamma_z.gaussian.ratio_5.bin_56
  value: 0.7087183483885068
  stderr: 0.0052018345822991505
- name: density_ratio_z.gaussian.ratio_5.bin_56
  value: 1.7544994852270237
  stderr: 0.02003832302763183
- name: gamma_z.gaussian.ratio_5.bin_57
  value: 0.6753341067140188
  stderr: 0.004804644921534118
- name: density_ratio_z.gaussian.ratio_5.bin_57
  value: 1.86957721282297
  stderr: 0.022008174416915174
- name: gamma_z.gaussian.ratio_5.bin_58
  value: 0.6425687205765386
  stderr: 0.004494298709226004
- name: density_ratio_z.gaussian.ratio_5.bin_58
  value: 2.012645898829181
  stderr: 0.024009103106989282
- name: gamma_z.gaussian.ratio_5.bin_59
  value: 0.6032053975110985
  stderr: 0.0042387358264156455
- name: density_ratio_z.gaussian.ratio_5.bin_59
  value: 2.159398034929257
  stderr: 0.017801056280032267
- name: gamma_z.gaussian.ratio_5.bin_60
  value: 0.5585974184966264
  stderr: 0.0039553435668937195
- name: density_ratio_z.gaussian.ratio_5.bin_60
  value: 2.364744725427534
  stderr: 0.025712071952717314
- name: gamma_z.gaussian.ratio_5.bin_61
  value: 0.5029746244482391
  stderr: 0.002752445074868745
- name: density_ratio_z.gaussian.ratio_5.bin_61
  value: 2.6295510842426375
  stderr: 0.03414994615979069
- name: gamma_z.gaussian.ratio_5.bin_62
  value: 0.41665260374790014
  stderr: 0.0026969165022944263
- name: density_ratio_z.gaussian.ratio_5.bin_62
  value: 3.1261898370187065
  stderr: 0.03618557260349933
- name: gamma_z.gaussian.ratio_5.bin_63
  value: 0.3226220638526585
  stderr: 0.004007022967093853
- name: density_ratio_z.gaussian.ratio_5.bin_63
  value: 3.8991911763309237
  stderr: 0.046173706860800585
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.1234132467465687
  stderr: 0.0011395750962622832
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 5.4942635948530825
  stderr: 0.04513297567176163
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2161427881681681
  stderr: 0.0017471050606371508
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 3.3326146960572673
  stderr: 0.02482866868870247
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.3088403601864009
  stderr: 0.0027818228601478702
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 2.512581767755189
  stderr: 0.018943850683493097
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.3750680562686708
  stderr: 0.003345351570258203
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 2.1408267974035606
  stderr: 0.01750506597177796
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.43115790072584687
  stderr: 0.003947761962863765
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.9029622980987317
  stderr: 0.01902511298981119
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.4796307453467939
  stderr: 0.003867370212983867
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 1.7439228425688869
  stderr: 0.017013156844597765
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.526151948114438
  stderr: 0.003935578714859159
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 1.6059216740295723
  stderr: 0.01607387808210741
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.565164657574563
  stderr: 0.0035331654034031117
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 1.4989459525539155
  stderr: 0.010549602426362431
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.6017125660218811
  stderr: 0.0037760321494810815
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 1.4024530081863034
  stderr: 0.009052921337857591
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.630437833970814
  stderr: 0.0036400094949195147
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 1.3162267897140565
  stderr: 0.011079317641731756
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.666423390258313
  stderr: 0.0036586519676115596
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 1.250423893168349
  stderr: 0.010268792581550367
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.6879486567463299
  stderr: 0.003739981971319487
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 1.189024790654545
  stderr: 0.009356326943675334
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.708570624367885
  stderr: 0.002930473756673395
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 1.1319704595745264
  stderr: 0.007719425607232437
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7346651335667762
  stderr: 0.0033709675631619623
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 1.073163069395767
  stderr: 0.00816478614670491
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7522761576436748
  stderr: 0.0026246862628220057
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 1.022712698212004
  stderr: 0.007312350066198083
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7624963754483812
  stderr: 0.003503188431581887
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.9825723289494933
  stderr: 0.008049765320997241
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7765616107848798
  stderr: 0.0030982195107414176
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.943488338862235
  stderr: 0.006579575317446518
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7911031580812808
  stderr: 0.0035506702998177138
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.903441949224817
  stderr: 0.006486917624832308
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.8065730609322165
  stderr: 0.003698449168576895
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.8677023709122795
  stderr: 0.005836197065092244
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.8130531787935765
  stderr: 0.002142365604695671
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.8343602929677113
  stderr: 0.005482919497022542
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.8156983705962232
  stderr: 0.0022871215385204357
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.8033317906294879
  stderr: 0.005172233890427492
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.8259068880387986
  stderr: 0.0030114951082225376
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7768066984045636
  stderr: 0.004627107307444226
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.8293377695495672
  stderr: 0.0032889254119577633
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.7540028917069436
  stderr: 0.004332114154123418
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.8268436410537381
  stderr: 0.002819509650267869
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.7395869717815338
  stderr: 0.0036781779547383152
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.8233362825522439
  stderr: 0.0031242398190081495
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.7211953689485076
  stderr: 0.003989347409931932
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.8274992125968027
  stderr: 0.004411771042952607
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.7040289480833717
  stderr: 0.004396928637974814
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.8252617879093744
  stderr: 0.0035922372421302875
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.6920590106668325
  stderr: 0.004560427336539954
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.8216698450767068
  stderr: 0.0035256817032111375
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 0.6855696800343077
  stderr: 0.0034731136465480476
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.8227224238989636
  stderr: 0.0025293795177510937
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 0.6755541942902376
  stderr: 0.004032028550010134
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.822721565796424
  stderr: 0.003790214986594669
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 0.6725761119791621
  stderr: 0.004956190178144139
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.8240718285410276
  stderr: 0.0031888544899130603
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 0.6654636550454702
  stderr: 0.00497388360185795
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.8293412633898778
  stderr: 0.003503506749361025
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 0.6653744802714064
  stderr: 0.0052533753931814095
- name: gamma_z.gaussian.ratio_25.bin_32
  value: 0.8246744544532469
  stderr: 0.0030498992853294667
- name: density_ratio_z.gaussian.ratio_25.bin_32
  value: 0.6646856044991124
  stderr: 0.006783367714117798
- name: gamma_z.gaussian.ratio_25.bin_33
  value: 0.8252051751648909
  stderr: 0.0025997108512423833
- name: density_ratio_z.gaussian.ratio_25.bin_33
  value: 0.666467052937077
  stderr: 0.0054781774402428126
- name: gamma_z.gaussian.ratio_25.bin_34
  value: 0.8262637113373468
  stderr: 0.0018776324531050942
- name: density_ratio_z.gaussian.ratio_25.bin_34
  value: 0.6676828026739821
  stderr: 0.005439228761357693
- name: gamma_z.gaussian.ratio_25.bin_35
  value: 0.8265502130059024
  stderr: 0.0028043007551233454
- name: density_ratio_z.gaussian.ratio_25.bin_35
  value: 0.6734737224239561
  stderr: 0.004308826560923415
- name: gamma_z.gaussian.ratio_25.bin_36
  value: 0.827647515203816
  stderr: 0.0036397916902400824
- name: density_ratio_z.gaussian.ratio_25.bin_36
  value: 0.6844387667128781
  stderr: 0.00463488983290693
- name: gamma_z.gaussian.ratio_25.bin_37
  value: 0.8271590086366795
  stderr: 0.0036864297500491207
- name: density_ratio_z.gaussian.ratio_25.bin_37
  value: 0.6956393345493359
  stderr: 0.004730143790388319
- name: gamma_z.gaussian.ratio_25.bin_38
  value: 0.8295219592115965
  stderr: 0.0035175518234940016
- name: density_ratio_z.gaussian.ratio_25.bin_38
  value: 0.7062454926687849
  stderr: 0.003574801142889212
- name: gamma_z.gaussian.ratio_25.bin_39
  value: 0.8256224237146382
  stderr: 0.003968533427878517
- name: density_ratio_z.gaussian.ratio_25.bin_39
  value: 0.7247665339234876
  stderr: 0.006065886070853032
- name: gamma_z.gaussian.ratio_25.bin_40
  value: 0.8234520461492182
  stderr: 0.0028231919729293084
- name: density_ratio_z.gaussian.ratio_25.bin_40
  value: 0.7413779904602117
  stderr: 0.00513929352822175
- name: gamma_z.gaussian.ratio_25.bin_41
  value: 0.8231195371903571
  stderr: 0.0039584079951167795
- name: density_ratio_z.gaussian.ratio_25.bin_41
  value: 0.7623250113813458
  stderr: 0.005353414813863601
- name: gamma_z.gaussian.ratio_25.bin_42
  value: 0.8205318115245024
  stderr: 0.0037918460678979444
- name: density_ratio_z.gaussian.ratio_25.bin_42
  value: 0.782174409978661
  stderr: 0.0038556634069956018
- name: gamma_z.gaussian.ratio_25.bin_43
  value: 0.8191197678053237
  stderr: 0.004059513674285598
- name: density_ratio_z.gaussian.ratio_25.bin_43
  value: 0.8064943158328073
  stderr: 0.006290569110565836
- name: gamma_z.gaussian.ratio_25.bin_44
  value: 0.8171695922306508
  stderr: 0.004246191636900568
- name: density_ratio_z.gaussian.ratio_25.bin_44
  value: 0.831098702763626
  stderr: 0.00641602335805595
- name: gamma_z.gaussian.ratio_25.bin_45
  value: 0.8050420738169533
  stderr: 0.003278802621043871
- name: density_ratio_z.gaussian.ratio_25.bin_45
  value: 0.8604988539529849
  stderr: 0.005264064482396361
- name: gamma_z.gaussian.ratio_25.bin_46
  value: 0.8036782411143301
  stderr: 0.003198699645949418
- name: density_ratio_z.gaussian.ratio_25.bin_46
  value: 0.8821893246470743
  stderr: 0.0070354822199889325
- name: gamma_z.gaussian.ratio_25.bin_47
  value: 0.7899009849242359
  stderr: 0.003943782559817943
- name: density_ratio_z.gaussian.ratio_25.bin_47
  value: 0.9206652736027955
  stderr: 0.007979373239781583
- name: gamma_z.gaussian.ratio_25.bin_48
  value: 0.7744882435675955
  stderr: 0.0031189706252764053
- name: density_ratio_z.gaussian.ratio_25.bin_48
  value: 0.9661085481177901
  stderr: 0.009777824317921522
- name: gamma_z.gaussian.ratio_25.bin_49
  value: 0.7553984995939178
  stderr: 0.002979270190434807
- name: density_ratio_z.gaussian.ratio_25.bin_49
  value: 1.0182159994166793
  stderr: 0.008768172967989533
- name: gamma_z.gaussian.ratio_25.bin_50
  value: 0.7341390461513454
  stderr: 0.003598191574100041
- name: density_ratio_z.gaussian.ratio_25.bin_50
  value: 1.0714210716940924
  stderr: 0.009157483285591026
- name: gamma_z.gaussian.ratio_25.bin_51
  value: 0.7131637323044673
  stderr: 0.0034399112824066752
- name: density_ratio_z.gaussian.ratio_25.bin_51
  value: 1.122242664144194
  stderr: 0.008463547101729942
- name: gamma_z.gaussian.ratio_25.bin_52
  value: 0.6892250616146339
  stderr: 0.002980805430006409
- name: density_ratio_z.gaussian.ratio_25.bin_52
  value: 1.1774907207529428
  stderr: 0.01079489730098486
- name: gamma_z.gaussian.ratio_25.bin_53
  value: 0.6642750205064423
  stderr: 0.002545559894907123
- name: density_ratio_z.gaussian.ratio_25.bin_53
  value: 1.246174835278225
  stderr: 0.012142179086854787
- name: gamma_z.gaussian.ratio_25.bin_54
  value: 0.6375662571092853
  stderr: 0.0032942563839231448
- name: density_ratio_z.gaussian.ratio_25.bin_54
  value: 1.3200249540806555
  stderr: 0.013656506888105097
- name: gamma_z.gaussian.ratio_25.bin_55
  value: 0.6018678165345385
  stderr: 0.0037153974911342245
- name: density_ratio_z.gaussian.ratio_25.bin_55
  value: 1.4092036510552266
  stderr: 0.012309957405036721
- name: gamma_z.gaussian.ratio_25.bin_56
  value: 0.5713715717825756
  stderr: 0.00329486198736848
- name: density_ratio_z.gaussian.ratio_25.bin_56
  value: 1.4977824896717036
  stderr: 0.015107047744784767
- name: gamma_z.gaussian.ratio_25.bin_57
  value: 0.5263407175945797
  stderr: 0.0033534619574824257
- name: density_ratio_z.gaussian.ratio_25.bin_57
  value: 1.6138198629660387
  stderr: 0.012286092660250715
- name: gamma_z.gaussian.ratio_25.bin_58
  value: 0.48630506517312033
  stderr: 0.003112468199305115
- name: density_ratio_z.gaussian.ratio_25.bin_58
  value: 1.7296234734456442
  stderr: 0.011830619470481168
- name: gamma_z.gaussian.ratio_25.bin_59
  value: 0.43368646062554966
  stderr: 0.0022069503587166125
- name: density_ratio_z.gaussian.ratio_25.bin_59
  value: 1.9207611539153604
  stderr: 0.01632960580436748
- name: gamma_z.gaussian.ratio_25.bin_60
  value: 0.37759907678767546
  stderr: 0.0025762911553304495
- name: density_ratio_z.gaussian.ratio_25.bin_60
  value: 2.1454540253743097
  stderr: 0.017939153206416723
- name: gamma_z.gaussian.ratio_25.bin_61
  value: 0.30765698350539933
  stderr: 0.002668731892261472
- name: density_ratio_z.gaussian.ratio_25.bin_61
  value: 2.5091503213318065
  stderr: 0.0270478251501993
- name: gamma_z.gaussian.ratio_25.bin_62
  value: 0.2162601284109393
  stderr: 0.0014168080445481346
- name: density_ratio_z.gaussian.ratio_25.bin_62
  value: 3.3309272530470366
  stderr: 0.03763718976305497
- name: gamma_z.gaussian.ratio_25.bin_63
  value: 0.1234900475705092
  stderr: 0.0008841432786000161
- name: density_ratio_z.gaussian.ratio_25.bin_63
  value: 5.4319629526363595
  stderr: 0.07533831094072743
- name: bulk_gamma.maxwell.ratio_1
  value: 0.928462019216723
  stderr: 0.0018974575419228226
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.8787872118569693
  stderr: 0.002444449118132859
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9820786090822234
  stderr: 0.0018669881282379957
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: 2.3040179753766754
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: 0.8435205306278238
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: -0.22025878720809172
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: -0.4811561351387202
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.002979161299436
  stderr: 0.004897064997624751
- name: wall_power.a.maxwell.ratio_1
  value: 2.94357255206927
  stderr: 0.008648762898578188
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 3.007825191537369
  stderr: 0.009049870176396477
- name: wall_power.b.maxwell.ratio_1
  value: 0.5765466796697308
  stderr: 0.004409760581757015
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9771896111818421
  stderr: 0.0037663167146287767
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.055120021544003084
  stderr: 0.0026760168957307958
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.04872759196511911
  stderr: 0.003813831955309056
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 1.1311870609871282
  stderr: 0.11685146603485512
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.04872759196511911
  stderr: 0.003813831955309056
- name: wall_density_ratio.maxwell.ratio_1
  value: 2.3874256124029904
  stderr: 0.02273849111760399
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.6553535862265866
  stderr: 0.0032425392774800056
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.011222336667908062
  stderr: 0.0021881690918092345
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8742962097052682
  stderr: 0.001869791829447939
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8591386625268222
  stderr: 0.002096642047883726
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.9072872334327957
  stderr: 0.00224538407430954
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: 0.6312751755745246
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: -1.6703020643839475
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: 0.7250775023699876
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: -0.3931074411238793
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 3.006801769947283
  stderr: 0.003936180341593924
- name: wall_power.a.maxwell.ratio_5
  value: 2.7022713154580784
  stderr: 0.014339930433978822
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 3.0173633073208763
  stderr: 0.011096837391972215
- name: wall_power.b.maxwell.ratio_5
  value: 5.60017900366774
  stderr: 0.03904413958863002
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.3822498961842347
  stderr: 0.0021629141910438025
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: -0.011578100646035039
  stderr: 0.0018095097779741844
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.4920463135210335
  stderr: 0.0023919245389909193
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: -0.023530509888760928
  stderr: 0.0036984028431432904
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.49204631352103356
  stderr: 0.002391924538990851
- name: wall_density_ratio.maxwell.ratio_5
  value: 3.772346336637347
  stderr: 0.03337979571010909
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.6491200867749968
  stderr: 0.00368334902414915
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.00287292112900861
  stderr: 0.0024181670383072768
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.8206747029606231
  stderr: 0.0019441415809000736
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.830698926886875
  stderr: 0.003044484471149845
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.8328611613866042
  stderr: 0.0020260843043472467
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: -1.00871631737234
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: -0.5181670411640338
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: -0.6647639596045988
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: -0.13375961171643483
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 3.0023600415999603
  stderr: 0.0026848736471827895
- name: wall_power.a.maxwell.ratio_25
  value: -11.36094530435244
  stderr: 0.11054795465090053
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 3.0039171688026487
  stderr: 0.006896491100436483
- name: wall_power.b.maxwell.ratio_25
  value: 71.73197809005043
  stderr: 0.4785963093099825
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.15751488299768396
  stderr: 0.0006186064945262493
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.02167709223086467
  stderr: 0.0019799858363451764
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.6631598199629392
  stderr: 0.001837700573958987
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.032687583864891116
  stderr: 0.0029659050422078375
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.663159819962939
  stderr: 0.0018377005739590247
- name: wall_density_ratio.maxwell.ratio_25
  value: 5.223224826838456
  stderr: 0.04568835313600548
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.6586640002340731
  stderr: 0.0037987522502818632
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: 0.002038440364517058
  stderr: 0.00237440103967217
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.05416580951145478
  stderr: 0.0026639194073526454
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.053621506744645164
  stderr: 0.0026973705663210067
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9820111674863531
  stderr: 0.006407372924712569
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 2.427556633615127
  stderr: 0.048718448021132774
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9811633052946349
  stderr: 0.00661579958523397
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 2.3742566297101146
  stderr: 0.04353107383529787
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.977840046138176
  stderr: 0.006045583448333395
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 2.295732744195619
  stderr: 0.03683129138065668
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9861346025087336
  stderr: 0.004483757517664798
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 2.206656536624784
  stderr: 0.03410636867363202
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.985127546836602
  stderr: 0.004897284251535337
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 2.1270464305754566
  stderr: 0.0305881331184335
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9820960738010839
  stderr: 0.005491077656125934
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 2.051869990338617
  stderr: 0.029804230120479766
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9789236478126956
  stderr: 0.0057466079340966906
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.9673151231617472
  stderr: 0.02916917708904788
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9775560439661042
  stderr: 0.00563358640310897
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.8900193433637311
  stderr: 0.02575278249817504
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9827099492864216
  stderr: 0.005915846541744808
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 1.8072919850468898
  stderr: 0.02221332912143745
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9787231976672013
  stderr: 0.004896901797981732
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 1.73086609723386
  stderr: 0.02488086673624847
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9754230890768741
  stderr: 0.00493903181310357
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 1.6506446167148559
  stderr: 0.02320890293682859
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9781683989233171
  stderr: 0.0038122850617975817
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 1.57140002314037
  stderr: 0.021468546108720368
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9802222884896042
  stderr: 0.005709220497941571
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 1.4901217174056725
  stderr: 0.02014963873950811
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9746721188616839
  stderr: 0.004822617069491016
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 1.4229173799424786
  stderr: 0.02009785231204162
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9762575643999652
  stderr: 0.004871158415727944
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 1.346979884803578
  stderr: 0.018594658000366155
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9684193599009225
  stderr: 0.004684476410898977
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 1.2842971674275934
  stderr: 0.01725434189923876
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9680368461109313
  stderr: 0.004491548488774736
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 1.220931539236055
  stderr: 0.015394962271385385
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9717281030782106
  stderr: 0.00576833712234098
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 1.1541533776382313
  stderr: 0.014155477617115038
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9654397466806246
  stderr: 0.005678845683658225
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 1.092019643197277
  stderr: 0.012935668884987664
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9608978897860253
  stderr: 0.004330562824439149
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 1.0386013875642164
  stderr: 0.010378295700425096
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9569670451573011
  stderr: 0.004469714182843569
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9832615611567403
  stderr: 0.010343934819492782
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9488268393194789
  stderr: 0.0037522812095117306
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9331119338064767
  stderr: 0.007891680489753902
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9446467476622062
  stderr: 0.0027831198732202814
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.8799633143360599
  stderr: 0.006363182041384276
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9382905900166492
  stderr: 0.003714763058671789
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.8340058611896323
  stderr: 0.006072235366610813
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9278731259614789
  stderr: 0.00393309676816228
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 0.7943421615439902
  stderr: 0.006406384926800009
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9236044779399897
  stderr: 0.0034172209778618417
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 0.7554387624773093
  stderr: 0.005268675011713695
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9121372725655394
  stderr: 0.004492404536259705
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 0.7308086229154981
  stderr: 0.005368089348917635
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9048595440994945
  stderr: 0.0035827474298089647
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 0.6998693444344728
  stderr: 0.005366307394605482
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.8939553265361966
  stderr: 0.0033427795631050194
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 0.6787338894210472
  stderr: 0.0036858012887959275
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.890497533275526
  stderr: 0.0035585829566670154
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 0.6627730751195535
  stderr: 0.003994799546267997
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.8822199611895828
  stderr: 0.002887438037711933
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 0.6573714647195323
  stderr: 0.004233753891554699
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.873978123988847
  stderr: 0.0035659936458140983
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 0.6556916496763026
  stderr: 0.0038413446389908394
- name: gamma_z.maxwell.ratio_1.bin_32
  value: 0.8771635225405017
  stderr: 0.0029767075813019695
- name: density_ratio_z.maxwell.ratio_1.bin_32
  value: 0.655017111092083
  stderr: 0.0032123016805953733
- name: gamma_z.maxwell.ratio_1.bin_33
  value: 0.8817872397089456
  stderr: 0.0026562877504964695
- name: density_ratio_z.maxwell.ratio_1.bin_33
  value: 0.6570522124233015
  stderr: 0.003638463387734665
- name: gamma_z.maxwell.ratio_1.bin_34
  value: 0.8866562446031129
  stderr: 0.003637262642579264
- name: density_ratio_z.maxwell.ratio_1.bin_34
  value: 0.6673754404360115
  stderr: 0.004785753624933651
- name: gamma_z.maxwell.ratio_1.bin_35
  value: 0.8964399141855108
  stderr: 0.0028473311419799415
- name: density_ratio_z.maxwell.ratio_1.bin_35
  value: 0.6789930234558151
  stderr: 0.005768855779140766
- name: gamma_z.maxwell.ratio_1.bin_36
  value: 0.9039574669256027
  stderr: 0.0034257375210241772
- name: density_ratio_z.maxwell.ratio_1.bin_36
  value: 0.697371478155749
  stderr: 0.005898428946985056
- name: gamma_z.maxwell.ratio_1.bin_37
  value: 0.9135060196681056
  stderr: 0.0032945321903980617
- name: density_ratio_z.maxwell.ratio_1.bin_37
  value: 0.7196633698391227
  stderr: 0.0061628627285421796
- name: gamma_z.maxwell.ratio_1.bin_38
  value: 0.919568764225653
  stderr: 0.004048693658559896
- name: density_ratio_z.maxwell.ratio_1.bin_38
  value: 0.750577846634049
  stderr: 0.005977425366048609
- name: gamma_z.maxwell.ratio_1.bin_39
  value: 0.9262275977014595
  stderr: 0.0038868337792834326
- name: density_ratio_z.maxwell.ratio_1.bin_39
  value: 0.7833605649953775
  stderr: 0.005045566255142018
- name: gamma_z.maxwell.ratio_1.bin_40
  value: 0.9386430350253128
  stderr: 0.0038894500913953197
- name: density_ratio_z.maxwell.ratio_1.bin_40
  value: 0.8154678124791684
  stderr: 0.007970424850883218
- name: gamma_z.maxwell.ratio_1.bin_41
  value: 0.9407886184367851
  stderr: 0.003343555077479178
- name: density_ratio_z.maxwell.ratio_1.bin_41
  value: 0.8596708682851537
  stderr: 0.007717166408213525
- name: gamma_z.maxwell.ratio_1.bin_42
  value: 0.9515663937251174
  stderr: 0.004194301912708639
- name: density_ratio_z.maxwell.ratio_1.bin_42
  value: 0.8982845399519652
  stderr: 0.008201640287359362
- name: gamma_z.maxwell.ratio_1.bin_43
  value: 0.9563307376555691
  stderr: 0.002992712267958988
- name: density_ratio_z.maxwell.ratio_1.bin_43
  value: 0.9470403221442808
  stderr: 0.008383027728721728
- name: gamma_z.maxwell.ratio_1.bin_44
  value: 0.95959132836931
  stderr: 0.005428615062602159
- name: density_ratio_z.maxwell.ratio_1.bin_44
  value: 0.997802317506965
  stderr: 0.011696089295757932
- name: gamma_z.maxwell.ratio_1.bin_45
  value: 0.9641564517915668
  stderr: 0.005368531514643616
- name: density_ratio_z.maxwell.ratio_1.bin_45
  value: 1.055202471822602
  stderr: 0.011018804990607683
- name: gamma_z.maxwell.ratio_1.bin_46
  value: 0.9633775830462512
  stderr: 0.005896372006289746
- name: density_ratio_z.maxwell.ratio_1.bin_46
  value: 1.120875244135619
  stderr: 0.01297470913398665
- name: gamma_z.maxwell.ratio_1.bin_47
  value: 0.9670645239582535
  stderr: 0.006077258787232408
- name: density_ratio_z.maxwell.ratio_1.bin_47
  value: 1.1826159388641617
  stderr: 0.014978800285179665
- name: gamma_z.maxwell.ratio_1.bin_48
  value: 0.9684334639677894
  stderr: 0.00600386538523943
- name: density_ratio_z.maxwell.ratio_1.bin_48
  value: 1.248349934979546
  stderr: 0.014461900375662053
- name: gamma_z.maxwell.ratio_1.bin_49
  value: 0.9663233941913844
  stderr: 0.005484371151951694
- name: density_ratio_z.maxwell.ratio_1.bin_49
  value: 1.3182582716142488
  stderr: 0.01482021814198481
- name: gamma_z.maxwell.ratio_1.bin_50
  value: 0.971517130637784
  stderr: 0.005197022223715851
- name: density_ratio_z.maxwell.ratio_1.bin_50
  value: 1.3795704610672574
  stderr: 0.016438046364911023
- name: gamma_z.maxwell.ratio_1.bin_51
  value: 0.9689730319458358
  stderr: 0.004726297000344333
- name: density_ratio_z.maxwell.ratio_1.bin_51
  value: 1.4548106060094734
  stderr: 0.017012518068143107
- name: gamma_z.maxwell.ratio_1.bin_52
  value: 0.9700431609510749
  stderr: 0.004457305489461934
- name: density_ratio_z.maxwell.ratio_1.bin_52
  value: 1.5286302466707298
  stderr: 0.019354502362228777
- name: gamma_z.maxwell.ratio_1.bin_53
  value: 0.9761463329055173
  stderr: 0.0047700836599492685
- name: density_ratio_z.maxwell.ratio_1.bin_53
  value: 1.5848309093084672
  stderr: 0.022283136260906437
- name: gamma_z.maxwell.ratio_1.bin_54
  value: 0.9769844669749611
  stderr: 0.005958039052601909
- name: density_ratio_z.maxwell.ratio_1.bin_54
  value: 1.6594186350077273
  stderr: 0.023227387867002583
- name: gamma_z.maxwell.ratio_1.bin_55
  value: 0.9756854755481289
  stderr: 0.006502801166066195
- name: density_ratio_z.maxwell.ratio_1.bin_55
  value: 1.743090662680991
  stderr: 0.024530761748255893
- name: gamma_z.maxwell.ratio_1.bin_56
  value: 0.9714086575729849
  stderr: 0.005069925788582123
- name: density_ratio_z.maxwell.ratio_1.bin_56
  value: 1.8304804239530568
  stderr: 0.022875622012894933
- name: gamma_z.maxwell.ratio_1.bin_57
  value: 0.9728340611330691
  stderr: 0.0049503812374484075
- name: density_ratio_z.maxwell.ratio_1.bin_57
  value: 1.8967999387463037
  stderr: 0.024798321686219767
- name: gamma_z.maxwell.ratio_1.bin_58
  value: 0.9776552060920375
  stderr: 0.005121801842566266
- name: density_ratio_z.maxwell.ratio_1.bin_58
  value: 1.9658683396141179
  stderr: 0.02378151120131693
- name: gamma_z.maxwell.ratio_1.bin_59
  value: 0.9826082018592889
  stderr: 0.006647309155549533
- name: density_ratio_z.maxwell.ratio_1.bin_59
  value: 2.0351597610593277
  stderr: 0.02523101508199029
- name: gamma_z.maxwell.ratio_1.bin_60
  value: 0.9846922022398787
  stderr: 0.008013623040848702
- name: density_ratio_z.maxwell.ratio_1.bin_60
  value: 2.127457469418193
  stderr: 0.025703757677119517
- name: gamma_z.maxwell.ratio_1.bin_61
  value: 0.9816893940272816
  stderr: 0.00423604614831813
- name: density_ratio_z.maxwell.ratio_1.bin_61
  value: 2.2101529257771553
  stderr: 0.028146061583897392
- name: gamma_z.maxwell.ratio_1.bin_62
  value: 0.9727266144558657
  stderr: 0.005634450742747268
- name: density_ratio_z.maxwell.ratio_1.bin_62
  value: 2.3033913856265067
  stderr: 0.0337321254971168
- name: gamma_z.maxwell.ratio_1.bin_63
  value: 0.971850817540325
  stderr: 0.005569516224766132
- name: density_ratio_z.maxwell.ratio_1.bin_63
  value: 2.348599225150853
  stderr: 0.03593563991491822
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.38031465874012643
  stderr: 0.0035998324069172766
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 3.7829451569392125
  stderr: 0.04638970620237088
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.4279737917632689
  stderr: 0.0035639093159571286
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 3.3180860551907414
  stderr: 0.0404870257329309
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.48910795596243184
  stderr: 0.003175653579792359
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 2.897708901731974
  stderr: 0.028039687846074798
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.5457750022625768
  stderr: 0.004680762055263687
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 2.567330816252826
  stderr: 0.024590754031632984
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.5960782770301919
  stderr: 0.004262429937682985
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 2.3100411600036352
  stderr: 0.024725940582601056
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.6355628345381331
  stderr: 0.00546237236006264
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 2.1450023491082235
  stderr: 0.023793821198901208
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.6678946229469689
  stderr: 0.0048935581809914095
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.9984051335699315
  stderr: 0.022513900104176206
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.697392004340499
  stderr: 0.005141277491549338
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 1.8721758175452048
  stderr: 0.0210825842802642
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7268281841951596
  stderr: 0.0042082831262428375
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 1.7549733423878502
  stderr: 0.018647291303226825
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.7528550443854176
  stderr: 0.003912513546076996
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 1.6429547672562945
  stderr: 0.016206073848586227
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.7747568362622084
  stderr: 0.004150940202241206
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 1.550938096622209
  stderr: 0.013149627063960721
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.7974003734819348
  stderr: 0.0044255051915105485
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 1.4477956372223246
  stderr: 0.013863242251177913
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8184551826789777
  stderr: 0.005133719851683486
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 1.366178299757992
  stderr: 0.015070823289628374
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.830392061953814
  stderr: 0.003981993701195812
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 1.3018097647595377
  stderr: 0.013446938411532524
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.843647600192866
  stderr: 0.0041156559796171385
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 1.2232879611580811
  stderr: 0.012896826997402846
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8554345519160221
  stderr: 0.004140243492538562
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 1.1551006926289515
  stderr: 0.00854212006858366
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8663622627561949
  stderr: 0.004544943277965761
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 1.0949557498301388
  stderr: 0.007530272771754408
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.874225841206284
  stderr: 0.004816788211993418
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 1.0378394253647072
  stderr: 0.006828052751503005
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.876998101237804
  stderr: 0.003958019136405221
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.9878558064449077
  stderr: 0.007588298103168032
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8795930982401904
  stderr: 0.0037931048809957952
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.9365422444058398
  stderr: 0.008753341612502434
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.881140417906784
  stderr: 0.0038247583960622803
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.896358296554225
  stderr: 0.006312190794504875
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8793617225955281
  stderr: 0.004165295240930799
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8645416449100306
  stderr: 0.005813940554024394
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8832070810509818
  stderr: 0.0033178017324248573
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8206777926138654
  stderr: 0.00693973743615547
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.8872071230828367
  stderr: 0.004170959898596172
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.7858817214106188
  stderr: 0.007080252559760197
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.8832498716376161
  stderr: 0.003833691935890013
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.7570757314139986
  stderr: 0.006198933116225322
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.877786799079899
  stderr: 0.004383219786361057
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 0.7320949573035828
  stderr: 0.006642939021117826
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.8779910572600943
  stderr: 0.004307057648964767
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 0.708363307224878
  stderr: 0.006169004899091181
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.870029772365083
  stderr: 0.003985296928968114
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 0.6865704450947911
  stderr: 0.004721830440199484
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.8663088501255082
  stderr: 0.0029353947088688907
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 0.6719580446077277
  stderr: 0.004735119067539129
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.8623982433106203
  stderr: 0.0032072409374411014
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 0.6621651046714283
  stderr: 0.004271072395584682
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.8592348638861008
  stderr: 0.0033108371896767744
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 0.6562203648234893
  stderr: 0.0038463067592859244
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.8600276556370247
  stderr: 0.002852946921602731
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 0.64894423245396
  stderr: 0.0036397675215828823
- name: gamma_z.maxwell.ratio_5.bin_32
  value: 0.8584316142930598
  stderr: 0.002835416252638455
- name: density_ratio_z.maxwell.ratio_5.bin_32
  value: 0.6492962578838852
  stderr: 0.004450439292324085
- name: gamma_z.maxwell.ratio_5.bin_33
  value: 0.8588605162911036
  stderr: 0.0026336823736322268
- name: density_ratio_z.maxwell.ratio_5.bin_33
  value: 0.6518783927565649
  stderr: 0.0046685079050056205
- name: gamma_z.maxwell.ratio_5.bin_34
  value: 0.8613107514755652
  stderr: 0.002233043444894595
- name: density_ratio_z.maxwell.ratio_5.bin_34
  value: 0.6559186377680796
  stderr: 0.002927852963299795
- name: gamma_z.maxwell.ratio_5.bin_35
  value: 0.8634336776474426
  stderr: 0.0037009085694668063
- name: density_ratio_z.maxwell.ratio_5.bin_35
  value: 0.6708646992905679
  stderr: 0.0041258374987861906
- name: gamma_z.maxwell.ratio_5.bin_36
  value: 0.8673780830137552
  stderr: 0.0033032193757729614
- name: density_ratio_z.maxwell.ratio_5.bin_36
  value: 0.6884944979720331
  stderr: 0.004383330621791783
- name: gamma_z.maxwell.ratio_5.bin_37
  value: 0.8692504413821671
  stderr: 0.0030169652676564664
- name: density_ratio_z.maxwell.ratio_5.bin_37
  value: 0.705225993942401
  stderr: 0.004678824491730784
- name: gamma_z.maxwell.ratio_5.bin_38
  value: 0.8768365585991809
  stderr: 0.0031541661986550893
- name: density_ratio_z.maxwell.ratio_5.bin_38
  value: 0.7202302029005883
  stderr: 0.004778980466716348
- name: gamma_z.maxwell.ratio_5.bin_39
  value: 0.883585794111792
  stderr: 0.004659795043143931
- name: density_ratio_z.maxwell.ratio_5.bin_39
  value: 0.7412647866226186
  stderr: 0.005570626752851797
- name: gamma_z.maxwell.ratio_5.bin_40
  value: 0.8867669114979625
  stderr: 0.0040111275769099215
- name: density_ratio_z.maxwell.ratio_5.bin_40
  value: 0.7736855105158048
  stderr: 0.005963861395969972
- name: gamma_z.maxwell.ratio_5.bin_41
  value: 0.8871752584950798
  stderr: 0.004433844237637062
- name: density_ratio_z.maxwell.ratio_5.bin_41
  value: 0.8077850331604233
  stderr: 0.005903151008324161
- name: gamma_z.maxwell.ratio_5.bin_42
  value: 0.8901418370866452
  stderr: 0.004611819865146734
- name: density_ratio_z.maxwell.ratio_5.bin_42
  value: 0.8487906626310208
  stderr: 0.007158247652477051
- name: gamma_z.maxwell.ratio_5.bin_43
  value: 0.8874620831823437
  stderr: 0.00570977459912368
- name: density_ratio_z.maxwell.ratio_5.bin_43
  value: 0.8902421705078297
  stderr: 0.007749714918682127
- name: gamma_z.maxwell.ratio_5.bin_44
  value: 0.8805993100541648
  stderr: 0.005145053231449761
- name: density_ratio_z.maxwell.ratio_5.bin_44
  value: 0.9351402051744524
  stderr: 0.007407538679929986
- name: gamma_z.maxwell.ratio_5.bin_45
  value: 0.8807797323026514
  stderr: 0.004008270029430355
- name: density_ratio_z.maxwell.ratio_5.bin_45
  value: 0.9789203310845287
  stderr: 0.009509719637453829
- name: gamma_z.maxwell.ratio_5.bin_46
  value: 0.8748515277795079
  stderr: 0.004019505441169497
- name: density_ratio_z.maxwell.ratio_5.bin_46
  value: 1.036322718745621
  stderr: 0.009300384178918871
- name: gamma_z.maxwell.ratio_5.bin_47
  value: 0.8654918519776137
  stderr: 0.003619658585059149
- name: density_ratio_z.maxwell.ratio_5.bin_47
  value: 1.0884228945244894
  stderr: 0.008670599741052554
- name: gamma_z.maxwell.ratio_5.bin_48
  value: 0.8503701552893633
  stderr: 0.0028573440451753105
- name: density_ratio_z.maxwell.ratio_5.bin_48
  value: 1.163918458407798
  stderr: 0.010448403277262415
- name: gamma_z.maxwell.ratio_5.bin_49
  value: 0.8414563665386832
  stderr: 0.003959604159396141
- name: density_ratio_z.maxwell.ratio_5.bin_49
  value: 1.227274769019134
  stderr: 0.010489443554149583
- name: gamma_z.maxwell.ratio_5.bin_50
  value: 0.8235621569401739
  stderr: 0.004604072174372671
- name: density_ratio_z.maxwell.ratio_5.bin_50
  value: 1.3052543436795583
  stderr: 0.009531567400762478
- name: gamma_z.maxwell.ratio_5.bin_51
  value: 0.8092805444121667
  stderr: 0.0033581982624407824
- name: density_ratio_z.maxwell.ratio_5.bin_51
  value: 1.383588033135573
  stderr: 0.013352286720851706
- name: gamma_z.maxwell.ratio_5.bin_52
  value: 0.7915629713862214
  stderr: 0.0036041135031172674
- name: density_ratio_z.maxwell.ratio_5.bin_52
  value: 1.4665808929091106
  stderr: 0.01723723344174486
- name: gamma_z.maxwell.ratio_5.bin_53
  value: 0.7783448419631726
  stderr: 0.005302333556162319
- name: density_ratio_z.maxwell.ratio_5.bin_53
  value: 1.54691022378161
  stderr: 0.017875651924614936
- name: gamma_z.maxwell.ratio_5.bin_54
  value: 0.7528400770389928
  stderr: 0.004317138027007336
- name: density_ratio_z.maxwell.ratio_5.bin_54
  value: 1.653295774336008
  stderr: 0.02388614632290539
- name: gamma_z.maxwell.ratio_5.bin_55
  value: 0.7294169990967678
  stderr: 0.0032804174378048053
- name: density_ratio_z.maxwell.ratio_5.bin_55
  value: 1.7498405069441034
  stderr: 0.018631706014440627
- name: gamma_z.maxwell.ratio_5.bin_56
  value: 0.6969676247212818
  stderr: 0.003756626115203198
- name: density_ratio_z.maxwell.ratio_5.bin_56
  value: 1.8678812304228354
  stderr: 0.01962224291241588
- name: gamma_z.maxwell.ratio_5.bin_57
  value: 0.6652692893446003
  stderr: 0.004782165283298979
- name: density_ratio_z.maxwell.ratio_5.bin_57
  value: 1.9945859814616669
  stderr: 0.023459261903785982
- name: gamma_z.maxwell.ratio_5.bin_58
  value: 0.6325691483747272
  stderr: 0.0037338033322540493
- name: density_ratio_z.maxwell.ratio_5.bin_58
  value: 2.1434261052768484
  stderr: 0.022834540607345636
- name: gamma_z.maxwell.ratio_5.bin_59
  value: 0.599194227151156
  stderr: 0.004006950078902137
- name: density_ratio_z.maxwell.ratio_5.bin_59
  value: 2.2986032857976735
  stderr: 0.024392799435173303
- name: gamma_z.maxwell.ratio_5.bin_60
  value: 0.5525302425880037
  stderr: 0.004142460266045553
- name: density_ratio_z.maxwell.ratio_5.bin_60
  value: 2.5328713295176426
  stderr: 0.030217665272925572
- name: gamma_z.maxwell.ratio_5.bin_61
  value: 0.4985684315915971
  stderr: 0.0029563278133481956
- name: density_ratio_z.maxwell.ratio_5.bin_61
  value: 2.828992513845008
  stderr: 0.03794863488925417
- name: gamma_z.maxwell.ratio_5.bin_62
  value: 0.4331432245455904
  stderr: 0.002462470319082199
- name: density_ratio_z.maxwell.ratio_5.bin_62
  value: 3.2982099440613166
  stderr: 0.048405489768411976
- name: gamma_z.maxwell.ratio_5.bin_63
  value: 0.38427458271825005
  stderr: 0.0030290004231513425
- name: density_ratio_z.maxwell.ratio_5.bin_63
  value: 3.761883722497269
  stderr: 0.05336091448413278
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.1577879350505554
  stderr: 0.00108589407976603
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 5.195823813237983
  stderr: 0.06225734704117168
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.21273276405700675
  stderr: 0.0015823638212305272
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 3.7500387636655272
  stderr: 0.039472910173460274
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.28862849479298486
  stderr: 0.0015168814516266648
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 2.835225494220577
  stderr: 0.029114681908044844
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.3504104944336597
  stderr: 0.001997847317371642
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 2.3867394734821037
  stderr: 0.020753115574500686
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.40101806973711107
  stderr: 0.00225622523579562
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 2.1219292528563383
  stderr: 0.021138437080334894
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.4492184055311406
  stderr: 0.002768579950122491
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.907546320944144
  stderr: 0.01723055337001666
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.4955685601379639
  stderr: 0.0028501203852142093
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 1.7428775336766102
  stderr: 0.014144118043055284
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.5379852864088147
  stderr: 0.0017297967868956654
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 1.6131611275790279
  stderr: 0.013594591943946393
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.5724084655038512
  stderr: 0.0029691211251826194
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 1.5146528644191661
  stderr: 0.014542912059979818
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.6073472905987994
  stderr: 0.003364021419099668
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 1.4024533612295191
  stderr: 0.01367812705875891
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.6415505559276996
  stderr: 0.003422360067212997
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 1.3052675753283103
  stderr: 0.010127916306656626
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.6702251577694351
  stderr: 0.0034913566643196884
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 1.2315840184668871
  stderr: 0.009370612379902478
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.6935327039086046
  stderr: 0.003976255310855855
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 1.1616941128714138
  stderr: 0.007562493917107619
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7186203270900082
  stderr: 0.003373911846651729
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 1.1044635386056447
  stderr: 0.007419813878489495
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7398150297956755
  stderr: 0.0035605365151562636
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 1.0466899723917171
  stderr: 0.008548617538252026
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7590593019050402
  stderr: 0.0033110869563599387
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 1.0007907001722631
  stderr: 0.008053157743753899
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7774331829628448
  stderr: 0.004409179996192723
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.9559777406517608
  stderr: 0.005883837703713521
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.786893038554597
  stderr: 0.0036396149704013693
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.9148149343678184
  stderr: 0.00547490198956173
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7934311582113667
  stderr: 0.002946199380189933
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.8779424985699835
  stderr: 0.00423040773048177
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.8066786548651086
  stderr: 0.003942200609189089
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.8416954933044084
  stderr: 0.005156108068426053
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.8112565197023748
  stderr: 0.004957571181074016
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.8098575260720496
  stderr: 0.005950001845876453
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.822559725608382
  stderr: 0.004310151046361642
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7773011008893738
  stderr: 0.004264754037396674
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.8310326576313286
  stderr: 0.004860314150469912
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.7498656759160434
  stderr: 0.004751237367047367
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.837850104880727
  stderr: 0.005334227627399302
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.7286545006379914
  stderr: 0.003999843297711426
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.834952962992193
  stderr: 0.003954755097447575
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.7178557347050813
  stderr: 0.004789444880672708
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.8350555986046683
  stderr: 0.0034765317046667036
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.703763071400734
  stderr: 0.005345443139919862
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.8332450547087092
  stderr: 0.003713472724420108
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 0.693403438549506
  stderr: 0.004899557032950753
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.8324365592037123
  stderr: 0.003161101818902533
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 0.680079418877694
  stderr: 0.0034164578847459713
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.8357664187412358
  stderr: 0.003175312859267271
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 0.6685476366572997
  stderr: 0.0038520401995325174
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.8319545926675017
  stderr: 0.0031654844115024446
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 0.6670921355984955
  stderr: 0.004415507452163752
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.8318313420685168
  stderr: 0.003972383604111603
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 0.6623229354365179
  stderr: 0.004994008533775443
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.8300772078843585
  stderr: 0.0034183391427415814
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 0.6595957306055075
  stderr: 0.0042969461042406815
- name: gamma_z.maxwell.ratio_25.bin_32
  value: 0.8308583854278064
  stderr: 0.0034115252793355103
- name: density_ratio_z.maxwell.ratio_25.bin_32
  value: 0.6577355939133831
  stderr: 0.0035823400256728296
- name: gamma_z.maxwell.ratio_25.bin_33
  value: 0.830028772166818
  stderr: 0.0036438061988397926
- name: density_ratio_z.maxwell.ratio_25.bin_33
  value: 0.6601688173028921
  stderr: 0.0037674447943253056
- name: gamma_z.maxwell.ratio_25.bin_34
  value: 0.827264558329149
  stderr: 0.0031484374013022263
- name: density_ratio_z.maxwell.ratio_25.bin_34
  value: 0.6631051843941137
  stderr: 0.00237175685063137
- name: gamma_z.maxwell.ratio_25.bin_35
  value: 0.8267905681576333
  stderr: 0.003928922975202876
- name: density_ratio_z.maxwell.ratio_25.bin_35
  value: 0.6663363229701694
  stderr: 0.002151665805789647
- name: gamma_z.maxwell.ratio_25.bin_36
  value: 0.8276726597152271
  stderr: 0.0036931549719370314
- name: density_ratio_z.maxwell.ratio_25.bin_36
  value: 0.6771312790866907
  stderr: 0.002838460801415236
- name: gamma_z.maxwell.ratio_25.bin_37
  value: 0.830987226328299
  stderr: 0.004220067857904003
- name: density_ratio_z.maxwell.ratio_25.bin_37
  value: 0.683212814776732
  stderr: 0.00431697186176751
- name: gamma_z.maxwell.ratio_25.bin_38
  value: 0.8336636196581214
  stderr: 0.004379790636126452
- name: density_ratio_z.maxwell.ratio_25.bin_38
  value: 0.6948850722479096
  stderr: 0.004155935037929131
- name: gamma_z.maxwell.ratio_25.bin_39
  value: 0.8316264585629359
  stderr: 0.0038150367200687537
- name: density_ratio_z.maxwell.ratio_25.bin_39
  value: 0.7127244991876756
  stderr: 0.004766871069952027
- name: gamma_z.maxwell.ratio_25.bin_40
  value: 0.8294018316421644
  stderr: 0.003983906435430094
- name: density_ratio_z.maxwell.ratio_25.bin_40
  value: 0.7299559818995606
  stderr: 0.006167244027835025
- name: gamma_z.maxwell.ratio_25.bin_41
  value: 0.8296730577278254
  stderr: 0.002745248665197064
- name: density_ratio_z.maxwell.ratio_25.bin_41
  value: 0.748971233074023
  stderr: 0.0051690304590239385
- name: gamma_z.maxwell.ratio_25.bin_42
  value: 0.828035347338107
  stderr: 0.002994307763295196
- name: density_ratio_z.maxwell.ratio_25.bin_42
  value: 0.7695223532773101
  stderr: 0.0057461817480600206
- name: gamma_z.maxwell.ratio_25.bin_43
  value: 0.8207498741225784
  stderr: 0.003708025547541526
- name: density_ratio_z.maxwell.ratio_25.bin_43
  value: 0.7973298741028572
  stderr: 0.0043436777238706975
- name: gamma_z.maxwell.ratio_25.bin_44
  value: 0.8139871486343583
  stderr: 0.00392301031344766
- name: density_ratio_z.maxwell.ratio_25.bin_44
  value: 0.8311675368004945
  stderr: 0.004407190480745147
- name: gamma_z.maxwell.ratio_25.bin_45
  value: 0.8015007935401633
  stderr: 0.004081036478240527
- name: density_ratio_z.maxwell.ratio_25.bin_45
  value: 0.862499614404126
  stderr: 0.005989574000670255
- name: gamma_z.maxwell.ratio_25.bin_46
  value: 0.788584316269117
  stderr: 0.004389138326054154
- name: density_ratio_z.maxwell.ratio_25.bin_46
  value: 0.8968516954083882
  stderr: 0.00632778161726159
- name: gamma_z.maxwell.ratio_25.bin_47
  value: 0.7783110978320047
  stderr: 0.003970405581973069
- name: density_ratio_z.maxwell.ratio_25.bin_47
  value: 0.9337491341275452
  stderr: 0.00618795147134842
- name: gamma_z.maxwell.ratio_25.bin_48
  value: 0.7666760976747818
  stderr: 0.0034438412267383664
- name: density_ratio_z.maxwell.ratio_25.bin_48
  value: 0.9703275258564945
  stderr: 0.005527482745577149
- name: gamma_z.maxwell.ratio_25.bin_49
  value: 0.7497886652985366
  stderr: 0.004149057456423638
- name: density_ratio_z.maxwell.ratio_25.bin_49
  value: 1.0166441166575517
  stderr: 0.006798581324290365
- name: gamma_z.maxwell.ratio_25.bin_50
  value: 0.7259833783057231
  stderr: 0.004331832718059004
- name: density_ratio_z.maxwell.ratio_25.bin_50
  value: 1.0700842958328303
  stderr: 0.007888997270555836
- name: gamma_z.maxwell.ratio_25.bin_51
  value: 0.701436604776581
  stderr: 0.003103929622554218
- name: density_ratio_z.maxwell.ratio_25.bin_51
  value: 1.1337680915778658
  stderr: 0.009049696490628612
- name: gamma_z.maxwell.ratio_25.bin_52
  value: 0.6712796433638611
  stderr: 0.0030514885448495238
- name: density_ratio_z.maxwell.ratio_25.bin_52
  value: 1.2086171778019383
  stderr: 0.00872744359509334
- name: gamma_z.maxwell.ratio_25.bin_53
  value: 0.644160999950281
  stderr: 0.0040259566220192874
- name: density_ratio_z.maxwell.ratio_25.bin_53
  value: 1.2883110166042575
  stderr: 0.008083652383574879
- name: gamma_z.maxwell.ratio_25.bin_54
  value: 0.6125589971811821
  stderr: 0.004262463769509301
- name: density_ratio_z.maxwell.ratio_25.bin_54
  value: 1.3807970236313614
  stderr: 0.010295647555064236
- name: gamma_z.maxwell.ratio_25.bin_55
  value: 0.5740154854979159
  stderr: 0.005314243785076408
- name: density_ratio_z.maxwell.ratio_25.bin_55
  value: 1.4874863175719273
  stderr: 0.012383053883999833
- name: gamma_z.maxwell.ratio_25.bin_56
  value: 0.5359844810044437
  stderr: 0.0038618984392758157
- name: density_ratio_z.maxwell.ratio_25.bin_56
  value: 1.6018910508836133
  stderr: 0.014470489611578066
- name: gamma_z.maxwell.ratio_25.bin_57
  value: 0.4916314886907174
  stderr: 0.003262791681120267
- name: density_ratio_z.maxwell.ratio_25.bin_57
  value: 1.741044067902294
  stderr: 0.017830888526812583
- name: gamma_z.maxwell.ratio_25.bin_58
  value: 0.45085537558434013
  stderr: 0.003703695209018166
- name: density_ratio_z.maxwell.ratio_25.bin_58
  value: 1.888102161675055
  stderr: 0.02326480042532792
- name: gamma_z.maxwell.ratio_25.bin_59
  value: 0.4034357567519483
  stderr: 0.0025561710094800893
- name: density_ratio_z.maxwell.ratio_25.bin_59
  value: 2.0858753406263455
  stderr: 0.02563456262964649
- name: gamma_z.maxwell.ratio_25.bin_60
  value: 0.35051765163114856
  stderr: 0.002462042001002467
- name: density_ratio_z.maxwell.ratio_25.bin_60
  value: 2.3735721785127315
  stderr: 0.028077194114687145
- name: gamma_z.maxwell.ratio_25.bin_61
  value: 0.2920761846240472
  stderr: 0.001861964947530043
- name: density_ratio_z.maxwell.ratio_25.bin_61
  value: 2.806987933037386
  stderr: 0.03410505119076311
- name: gamma_z.maxwell.ratio_25.bin_62
  value: 0.21112361566189045
  stderr: 0.0012782723271272845
- name: density_ratio_z.maxwell.ratio_25.bin_62
  value: 3.7718488605484506
  stderr: 0.052595530786691505
- name: gamma_z.maxwell.ratio_25.bin_63
  value: 0.1573047131374969
  stderr: 0.0008211817219188418
- name: density_ratio_z.maxwell.ratio_25.bin_63
  value: 5.250910630460656
  stderr: 0.07805426416352673
