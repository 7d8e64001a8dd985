target: fig1
quality: paper
seed: 10339052812597116887
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig1.yaml
overrides:
- seed=10339052812597116887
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
  value: 0.9061802584974679
  stderr: 0.001410877588291695
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.9011455348402078
  stderr: 0.0022152182370883235
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9082797433777461
  stderr: 0.0014569469955250298
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: -0.3158272820773107
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: -0.7262688540466335
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: 0.8855137453829115
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: 1.3117298624888891
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 2.0059782429234376
  stderr: 0.0029568505527493693
- name: wall_power.a.gaussian.ratio_1
  value: 2.209151954915322
  stderr: 0.00900993486779261
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 2.0022164271327227
  stderr: 0.005418349015263008
- name: wall_power.b.gaussian.ratio_1
  value: 0.8061021977302161
  stderr: 0.006098420433653751
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9374882536572373
  stderr: 0.0038582665145701065
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.009963307265087207
  stderr: 0.002462717997281831
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.03130799515976945
  stderr: 0.0035588934909258204
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 0.31823523717321844
  stderr: 0.08503633177233197
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.03130799515976945
  stderr: 0.0035588934909258204
- name: wall_density_ratio.gaussian.ratio_1
  value: 1.324151442420346
  stderr: 0.0075427737469635535
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.8700724146282875
  stderr: 0.005132633201766272
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8188980990989327
  stderr: 0.001280756226463446
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.830878206726594
  stderr: 0.0029659549142721747
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.8197482106084322
  stderr: 0.0013181202416679707
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: 0.1894177822819919
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: 0.7140860680157681
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: 0.33616494825856175
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: -0.8798026655965322
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 1.996705336010096
  stderr: 0.0026161759773076286
- name: wall_power.a.gaussian.ratio_5
  value: -0.1537812321475066
  stderr: 0.02247555753000223
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 2.0060241145966398
  stderr: 0.006182924047522206
- name: wall_power.b.gaussian.ratio_5
  value: 9.55106123266518
  stderr: 0.05170432739929416
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.33812760051692
  stderr: 0.001285170058286019
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: 0.019446334203056748
  stderr: 0.002743158329009481
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.48077049858201276
  stderr: 0.0015869925779201173
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: 0.04044826847822792
  stderr: 0.005660616196408039
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.4807704985820128
  stderr: 0.0015869925779200438
- name: wall_density_ratio.gaussian.ratio_5
  value: 2.2120605205952306
  stderr: 0.008742079085473737
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.8111191992580469
  stderr: 0.004410972245859845
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.7605806484018055
  stderr: 0.0016400346243266733
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.7885714663810117
  stderr: 0.003119620593285575
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.7601902734375483
  stderr: 0.0016200570254446915
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: -1.6119114937667145
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: -1.7634327254531574
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: 1.366400091537198
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: 1.004377820853977
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 2.0033136892185133
  stderr: 0.003673836558704317
- name: wall_power.a.gaussian.ratio_25
  value: -40.46760005269913
  stderr: 0.25706791179879857
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 2.0062476053609832
  stderr: 0.006033145257583135
- name: wall_power.b.gaussian.ratio_25
  value: 111.31693600928757
  stderr: 0.6680096481383767
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.13598835911313997
  stderr: 0.0004214179039528253
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.043816500240909884
  stderr: 0.0021447265093842145
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6245922892886655
  stderr: 0.0017475970035211042
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.07015216324686227
  stderr: 0.0033840781249860606
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6245922892886655
  stderr: 0.0017475970035210914
- name: wall_density_ratio.gaussian.ratio_25
  value: 3.466713502794274
  stderr: 0.017164522458169334
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.7372696343982927
  stderr: 0.0042091756671931765
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.08728215939853512
  stderr: 0.0019054952324182486
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.05831745069712724
  stderr: 0.0020808772382375704
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.933001521144724
  stderr: 0.005535994883376428
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 1.3264324850803395
  stderr: 0.01242853390115102
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9279602734224244
  stderr: 0.002948187038747625
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 1.2842950000133875
  stderr: 0.007637707186337743
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.929663155468014
  stderr: 0.004020145705003527
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 1.2205169986810085
  stderr: 0.009010553468273869
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9360752409528666
  stderr: 0.003698090147775003
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 1.1596142709884163
  stderr: 0.008851055538031548
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.934898450333039
  stderr: 0.0030144743936491385
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 1.1195166343257377
  stderr: 0.009285138152678177
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9317301833774558
  stderr: 0.002981243526922748
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.0736491324329345
  stderr: 0.0102899800500007
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9248117440178029
  stderr: 0.0033375756081539306
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.0343277121562622
  stderr: 0.008643916952037492
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.918984908039392
  stderr: 0.003970578667654332
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.008322048980618
  stderr: 0.01046332646901759
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.917845441655183
  stderr: 0.0038993108111717357
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 0.9776614371607671
  stderr: 0.00843320685444089
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9175094987868339
  stderr: 0.0036197458102368465
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 0.945569895341933
  stderr: 0.007549437612940249
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9122331904437
  stderr: 0.0034447980051530657
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 0.9255583109710703
  stderr: 0.004720215624285231
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.902070408246787
  stderr: 0.0033081933013563423
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 0.9144487837627255
  stderr: 0.005485779858706566
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.901097737297159
  stderr: 0.003941950594049999
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 0.8875283787957059
  stderr: 0.006350965086524135
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.8979951921357411
  stderr: 0.0032645614927349353
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 0.8827611736173887
  stderr: 0.0050201886448321955
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.901425586112423
  stderr: 0.0029282734659000684
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 0.8738223788098299
  stderr: 0.0042124011513072004
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.8985382914977064
  stderr: 0.00282891689859837
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 0.8738103160002744
  stderr: 0.005315322692934374
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9023672904485363
  stderr: 0.0026984766934638744
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 0.8663627249588354
  stderr: 0.005610980194813801
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9022509713021654
  stderr: 0.0034462835018515235
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 0.8733220435019927
  stderr: 0.005646559201542615
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9004013454374202
  stderr: 0.00363339352319752
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 0.8787281697024145
  stderr: 0.0064837937131626226
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9055124246882437
  stderr: 0.003434816264824011
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.8825230142856629
  stderr: 0.005204383794441341
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9025803929954052
  stderr: 0.003025859490849677
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9069370989981523
  stderr: 0.005155553337835785
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9046354605773974
  stderr: 0.0029334857455146583
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9238938902295848
  stderr: 0.0060899388256541575
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.912544185769239
  stderr: 0.003766909764199497
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.9441040443879093
  stderr: 0.008117224068926085
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9198767185655471
  stderr: 0.0036750898529383175
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.9698422244010327
  stderr: 0.006843483743003259
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9211399244036362
  stderr: 0.002817385161047385
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 1.0009226875498274
  stderr: 0.006752838340059264
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9243930915075018
  stderr: 0.0028729935909299403
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 1.0375507006372808
  stderr: 0.0081871026697404
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9262150954901136
  stderr: 0.002571056736277575
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 1.0752987455571563
  stderr: 0.00642168205813354
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.9312249214640944
  stderr: 0.00292192013286361
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 1.1156856973673757
  stderr: 0.007380724800632533
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.9302106489755262
  stderr: 0.003844496122292536
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 1.1647474848705834
  stderr: 0.008642427383400774
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.9309561692294468
  stderr: 0.003878052971910266
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 1.2156966475214368
  stderr: 0.01080365878710726
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.9320454306074639
  stderr: 0.0030339584661408067
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 1.2827779123132894
  stderr: 0.012427589862385605
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.9418367021944878
  stderr: 0.0035560073373832974
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 1.3218662682771471
  stderr: 0.014124446178265292
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.33763513645288484
  stderr: 0.0021159505519133984
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 2.233076397866648
  stderr: 0.009917362887261747
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.45348896141963324
  stderr: 0.001897506602610014
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 1.653075627246902
  stderr: 0.009057413469610408
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.5656483405690419
  stderr: 0.002228098667849295
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 1.3489671433835686
  stderr: 0.008443003325447819
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.6317909454692798
  stderr: 0.0021700724033299128
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 1.2135914894725943
  stderr: 0.005930170909739206
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6793265050591816
  stderr: 0.0030660560689742024
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 1.1221735565083977
  stderr: 0.00770347302593432
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.7163053992918433
  stderr: 0.003150210213222627
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.0469899570692207
  stderr: 0.007956334686546437
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.7457899379777087
  stderr: 0.002842100033724247
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 0.9905713471436878
  stderr: 0.007087697392287246
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7734247953900861
  stderr: 0.0020965621838798403
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 0.9390420398650478
  stderr: 0.005220487117857531
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7931034652562853
  stderr: 0.0038605267348505237
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 0.9052233982353859
  stderr: 0.006146174389190213
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.8071834085087006
  stderr: 0.003366734219055698
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 0.8805632785892118
  stderr: 0.004778532341025895
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.8219984210327205
  stderr: 0.0022762513234776812
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 0.8519796434616559
  stderr: 0.003939713768075947
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8206089009993097
  stderr: 0.001897217797008165
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 0.8395333480437303
  stderr: 0.0034621991915202025
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8260613491789359
  stderr: 0.002892381555040832
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 0.8217725128267132
  stderr: 0.004723998350914442
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8265471862449639
  stderr: 0.0030313874821329997
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 0.8212106802214426
  stderr: 0.0036928888921391088
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.830770416234257
  stderr: 0.0035800915618151336
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 0.8154959860823019
  stderr: 0.0033650721800231667
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8315161955070731
  stderr: 0.0034602119105226698
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 0.8112832089818041
  stderr: 0.004901630112631199
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8320862073748446
  stderr: 0.0038433859566326745
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 0.8109552965938444
  stderr: 0.004971405609091794
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.829140007790201
  stderr: 0.0048826609767412075
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 0.8151575340482813
  stderr: 0.005638654875076051
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8285337425797148
  stderr: 0.003244015329031747
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.8216268997204225
  stderr: 0.00513324131275068
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8243150246936974
  stderr: 0.002576778637376086
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.8275423219207609
  stderr: 0.003537678645942068
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8215090086951604
  stderr: 0.002960345109881281
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8405928727733216
  stderr: 0.005136464426010171
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8167421277011772
  stderr: 0.0040888956126149
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8526645091163592
  stderr: 0.004995030952911969
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8043404012151697
  stderr: 0.0018659898057954477
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8759356127799476
  stderr: 0.004447166481335279
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.7879137225707105
  stderr: 0.00233966521055185
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.9072748786227907
  stderr: 0.006515514912746092
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.7749135834853421
  stderr: 0.002667854554611225
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.9351676064246479
  stderr: 0.007062308447041457
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.7484750073762252
  stderr: 0.003759710154036033
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.975322118567154
  stderr: 0.0064539507846717685
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.7136259155396175
  stderr: 0.0035923062477107954
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 1.0398225166622814
  stderr: 0.006981364608210719
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.675047073249834
  stderr: 0.003042349039167606
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 1.1157300686560454
  stderr: 0.0054216906097323886
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.623371419060442
  stderr: 0.0027033888066027387
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 1.2009422818504654
  stderr: 0.007623020378220871
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.5598802624556802
  stderr: 0.00200756716318565
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 1.3421790140918965
  stderr: 0.009568738959961657
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.45604094769760445
  stderr: 0.00216185836247298
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 1.6361619485594747
  stderr: 0.009184796829906182
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.33859070729871066
  stderr: 0.0020842456382527985
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 2.191370299249275
  stderr: 0.01596654584433067
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.1361887538056367
  stderr: 0.0005168576303083901
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 3.4637726713883894
  stderr: 0.026235661938507297
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2648878902944167
  stderr: 0.0009809264482935338
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 1.8120732535086188
  stderr: 0.012910495643363001
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.39024258886238405
  stderr: 0.0018947916707230945
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 1.3336712128470025
  stderr: 0.007294160437427335
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.47355562818398605
  stderr: 0.0021760824054868817
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 1.1578424019574496
  stderr: 0.005789110451470121
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.5447225765280576
  stderr: 0.0022075193522906903
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.0367370276517864
  stderr: 0.005632432619732449
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.5975737679983466
  stderr: 0.002182379002158275
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 0.9573411034439192
  stderr: 0.006056608447394098
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.6385536132511836
  stderr: 0.003008735782084337
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 0.9100986496641346
  stderr: 0.004874330838747118
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.6753347195160657
  stderr: 0.0033328516735979126
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 0.866813757464948
  stderr: 0.004246033715825018
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.7071630730665743
  stderr: 0.002361141928933284
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 0.8328684504427097
  stderr: 0.004401504020452257
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.7334309608952845
  stderr: 0.0022451039449930105
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 0.8030639596398976
  stderr: 0.0033965174732956908
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.7530201128678167
  stderr: 0.00352664357731192
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 0.7814949645058022
  stderr: 0.005205990551673713
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.7626799015895168
  stderr: 0.003600033075712361
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 0.7650515418107464
  stderr: 0.0052225468452428364
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7686344473737794
  stderr: 0.0034154255685074353
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 0.7566053083170756
  stderr: 0.003357096974769116
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7762440316691444
  stderr: 0.002696576178808672
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 0.7440366250682298
  stderr: 0.0043946648072882575
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.781892688192426
  stderr: 0.0036371000921268646
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 0.7404709593569584
  stderr: 0.004927640431123017
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7870487611140794
  stderr: 0.003190961795084056
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.7372889423251404
  stderr: 0.004050276113865778
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7934675638042683
  stderr: 0.003148362186095273
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.7372503758854964
  stderr: 0.004721539524636835
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7918768524132731
  stderr: 0.004955268398833595
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.74124853126719
  stderr: 0.004890054099906415
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.7855558575785824
  stderr: 0.0036584849564237324
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.7460378477839403
  stderr: 0.005319927074628476
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.7751909860325304
  stderr: 0.00283480542136015
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.7585684954984145
  stderr: 0.002953943228820576
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.7632910183914438
  stderr: 0.0037880538813250837
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.7697791131028432
  stderr: 0.003436967716270873
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.7502683217963125
  stderr: 0.0027305405215733705
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7818167259337825
  stderr: 0.004827840048241708
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.7321267931297792
  stderr: 0.003270661020629757
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.8003912685290957
  stderr: 0.003901527478473091
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.7073990045140769
  stderr: 0.0034041860859085294
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.8290847795540415
  stderr: 0.005251139244934592
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.675394575978695
  stderr: 0.0039121843076920905
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.8650647589030744
  stderr: 0.0057658103943638355
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.6353517428560548
  stderr: 0.002733964705146009
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.9157802281699289
  stderr: 0.0050709943851420915
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.5952733620181595
  stderr: 0.0024268375926955327
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.9660779860530377
  stderr: 0.005343172370008006
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.546113402879321
  stderr: 0.002174086612905623
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 1.0360268915980249
  stderr: 0.0059110853963318995
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.476029096518249
  stderr: 0.002011018434283817
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 1.1570153070578408
  stderr: 0.007778655302609278
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.392546492731408
  stderr: 0.0015374883950489957
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 1.3358203592313862
  stderr: 0.010222700138505687
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.26779482789100295
  stderr: 0.0014137792408828365
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 1.7955228042015918
  stderr: 0.018814694933706747
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.13577435417965
  stderr: 0.0006555292764636679
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 3.469655973564835
  stderr: 0.03293997150970833
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9190870813735739
  stderr: 0.002252059142685274
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.9046068916540239
  stderr: 0.0032279770727597886
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9217166088729433
  stderr: 0.002315472991629128
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -0.5338906524620428
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: -0.5181360217458487
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: 1.7660121374865616
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: -0.7253869542231096
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.0043836600918614
  stderr: 0.004311795011000122
- name: wall_power.a.maxwell.ratio_1
  value: 3.9611422228229785
  stderr: 0.011534887797980736
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 3.0006064046564562
  stderr: 0.006600309627977095
- name: wall_power.b.maxwell.ratio_1
  value: 1.361467186215308
  stderr: 0.008198624958897647
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.989832531959071
  stderr: 0.001880359399528505
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.021785095581139502
  stderr: 0.0026165902470421123
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.07074545058549708
  stderr: 0.003004170149346074
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 0.30793634644833934
  stderr: 0.038110564159184346
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.07074545058549708
  stderr: 0.003004170149346074
- name: wall_density_ratio.maxwell.ratio_1
  value: 1.3330554912341148
  stderr: 0.007486265749802262
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.8651827281302267
  stderr: 0.003882299701889462
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.012906822876106006
  stderr: 0.0026575074696595156
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8193500072428311
  stderr: 0.0017132868170137115
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8369943488045201
  stderr: 0.0024306477676218725
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.8205122302916569
  stderr: 0.0017368577137896312
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: -0.84140169258831
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: -1.1363199829211437
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: -0.11949989197956437
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: 0.851382332832767
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 3.00188358023899
  stderr: 0.003855749931804216
- name: wall_power.a.maxwell.ratio_5
  value: 0.47415487654725447
  stderr: 0.029432635017276294
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 3.0114837957458707
  stderr: 0.007325909410365907
- name: wall_power.b.maxwell.ratio_5
  value: 16.030487166253828
  stderr: 0.10011622251070199
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.3863443575752308
  stderr: 0.0010440218579560404
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: 0.028640289869265145
  stderr: 0.0015165629891703762
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.43300564966760036
  stderr: 0.001958362564397763
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: 0.06614299349500648
  stderr: 0.003379939052844053
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.4330056496676003
  stderr: 0.001958362564397812
- name: wall_density_ratio.maxwell.ratio_5
  value: 2.1770540331402666
  stderr: 0.010946560315012208
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.800884445106293
  stderr: 0.004323351640830485
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.00045190814389839407
  stderr: 0.002139085839553397
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.7557424161963349
  stderr: 0.001531288571456048
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.7873587554306063
  stderr: 0.002637854566647738
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.7551767419442321
  stderr: 0.0015132971311876996
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: -0.2190590404447205
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: -0.2816136043686155
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: 2.723460912028817
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: 0.5246688287169413
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 3.0022034570635725
  stderr: 0.00392666234324247
- name: wall_power.a.maxwell.ratio_25
  value: -62.1061986270557
  stderr: 0.39646256022088133
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 2.983981510209395
  stderr: 0.00752352798855664
- name: wall_power.b.maxwell.ratio_25
  value: 189.03435570369066
  stderr: 0.968309296679548
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.16037468513548084
  stderr: 0.0004607484730019044
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.05125053850393313
  stderr: 0.0018834890042031802
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.595367731060854
  stderr: 0.0015323487834880882
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.08608215701010957
  stderr: 0.0031126715784718442
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.595367731060854
  stderr: 0.001532348783488024
- name: wall_density_ratio.maxwell.ratio_25
  value: 3.449016139004756
  stderr: 0.011893301291525134
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.7296818656890283
  stderr: 0.00350830905325612
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.004838232205470638
  stderr: 0.002243782132485736
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.09973707413074273
  stderr: 0.002829685865870151
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.06360759104649627
  stderr: 0.0022978677956803518
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9948672218140692
  stderr: 0.00322626786228324
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 1.3349611244690374
  stderr: 0.015560501594627347
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9941580605291885
  stderr: 0.00471721029899754
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 1.307970491075384
  stderr: 0.01462276170216413
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9889786978682635
  stderr: 0.0027125744848839734
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 1.2536089266246109
  stderr: 0.013758970972967273
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.981347452829561
  stderr: 0.003771518827897823
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 1.1969792372324508
  stderr: 0.009515469993039089
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9678015986472709
  stderr: 0.0027696703774424234
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 1.1474784923786783
  stderr: 0.010842313110868706
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.961632985102499
  stderr: 0.002443066830960154
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.0987748382362608
  stderr: 0.008480823157421283
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9566024338560319
  stderr: 0.003306342189177365
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.0513384017906753
  stderr: 0.008840856234078917
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9508695711100014
  stderr: 0.003162215616888769
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.006946539228304
  stderr: 0.008218365153118622
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9429426300634377
  stderr: 0.00403277726560817
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 0.9756111482840412
  stderr: 0.006678562073202664
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9291167093407603
  stderr: 0.004439697282360464
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 0.9514583346522638
  stderr: 0.0077943703099861575
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9238477573190316
  stderr: 0.004514886374233988
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 0.9261944870520801
  stderr: 0.00572893535353546
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9178089864199627
  stderr: 0.004045095409380231
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 0.9044093540985824
  stderr: 0.006125085781067632
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9119700223370014
  stderr: 0.003980093907190897
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 0.8849834461888745
  stderr: 0.005673108406043641
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9080537738732122
  stderr: 0.0038155038586375764
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 0.8714315474526521
  stderr: 0.0039889406083089725
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9028104391304184
  stderr: 0.00448115496403624
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 0.8721763615890915
  stderr: 0.005518657109975242
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9065107440345859
  stderr: 0.004202548322432936
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 0.8656820281037787
  stderr: 0.004448845925302047
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9048696372434606
  stderr: 0.004467761459296903
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 0.8646852733736086
  stderr: 0.003946042279198531
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9042367462076303
  stderr: 0.0033613219306156774
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 0.871068458511035
  stderr: 0.003978351734115692
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9128454536840628
  stderr: 0.0032400203224897794
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 0.8717735807197297
  stderr: 0.005180466626950197
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9142594521536601
  stderr: 0.0025897176400786755
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 0.890430718771679
  stderr: 0.004129387348355899
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9225496944475181
  stderr: 0.00261363196087561
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9050379925630603
  stderr: 0.005788806843476543
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9292479837865449
  stderr: 0.002852878562203672
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.928998874602034
  stderr: 0.005290566314199621
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9316947614417899
  stderr: 0.0027016351752697566
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.9553006386938054
  stderr: 0.006882626577932082
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9426285104941021
  stderr: 0.002873227684961478
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.9815887739534541
  stderr: 0.006090449226319507
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9474460861575654
  stderr: 0.003193928229344348
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 1.0210437884226098
  stderr: 0.0076668413190440115
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9586540681563367
  stderr: 0.0024473047788844634
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 1.055593508173343
  stderr: 0.008762760550116804
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9685750124924297
  stderr: 0.00438879284606426
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 1.1013485403084482
  stderr: 0.010116779316390228
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9713266505838235
  stderr: 0.003973645379618331
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 1.1491547560101514
  stderr: 0.010424736851713487
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.9820807196556655
  stderr: 0.005613167252997335
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 1.2042158236789664
  stderr: 0.010613536212054742
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.9832366088013641
  stderr: 0.0050800977579866695
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 1.2581218617669732
  stderr: 0.011399774681410582
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.9912245877408414
  stderr: 0.0031256787401581563
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 1.2958094109347058
  stderr: 0.01052251425443603
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.9846879206216121
  stderr: 0.00398475231713322
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 1.3311541627653858
  stderr: 0.012003938113684281
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.38657398085122613
  stderr: 0.001795267461262508
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 2.20533817383224
  stderr: 0.026667231163240875
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.45786250584485505
  stderr: 0.002258523293349786
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 1.786169747081028
  stderr: 0.021519409302057264
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.5511185983513823
  stderr: 0.0025779069331732605
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 1.4615282621026215
  stderr: 0.017638426223925665
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.6188927030909614
  stderr: 0.002587297773950709
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 1.2852437347085957
  stderr: 0.012274383420094345
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.6705391167454025
  stderr: 0.002913414410847899
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 1.1675713368117258
  stderr: 0.008060039001999182
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.7135395503350341
  stderr: 0.0027193109677486837
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 1.083964072174007
  stderr: 0.0069539097445828375
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.7421267097538383
  stderr: 0.001994442419391563
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.017014685553317
  stderr: 0.005919033689989463
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.761479816203046
  stderr: 0.0018393870575765644
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 0.9682750902054454
  stderr: 0.005944684348902275
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7799923394846039
  stderr: 0.0034310405460048344
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 0.9235109751539868
  stderr: 0.007563428044736719
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.8007742523663393
  stderr: 0.0027678175782638384
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 0.8836017743693563
  stderr: 0.005494414422849819
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.8122794783157755
  stderr: 0.003272196866629471
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 0.861317378365632
  stderr: 0.003923435467473251
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.8202658987193201
  stderr: 0.00406851253465528
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 0.845950184590728
  stderr: 0.004202011056705334
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8272751091272461
  stderr: 0.003960100189645681
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 0.8252691813208453
  stderr: 0.004662716174964703
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8305271337182984
  stderr: 0.0034389518239945197
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 0.8117112749401932
  stderr: 0.004025990093006794
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8338996738747223
  stderr: 0.002928147968340415
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 0.8065342025797583
  stderr: 0.002411219801443291
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8360220366694682
  stderr: 0.003757755432771052
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 0.8037328954713288
  stderr: 0.005093712238752245
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8408253154441742
  stderr: 0.003607961004923443
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 0.7980442476762412
  stderr: 0.00495662612952912
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8372303692297156
  stderr: 0.0023455303537538857
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 0.7998350202344239
  stderr: 0.003884757318018317
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8348405977935022
  stderr: 0.002630144766263019
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.8075452593274408
  stderr: 0.00417502734541277
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8287409815625814
  stderr: 0.002986065876569954
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.8214505449176369
  stderr: 0.004807766041815361
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8251986680279819
  stderr: 0.0034043973137968635
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8362101593806996
  stderr: 0.005225099303799256
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8167916289274171
  stderr: 0.0027805550932888043
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8558170364360264
  stderr: 0.006328543651162183
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.7998008823085767
  stderr: 0.002499014641899121
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8829046509064463
  stderr: 0.006487247639429997
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.7851357503155733
  stderr: 0.0022964130533573396
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.9156510436885079
  stderr: 0.007695066956582384
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.7671534618790136
  stderr: 0.0027731132843033033
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.9607288374948219
  stderr: 0.008298897272546912
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.7414525469176629
  stderr: 0.0024003522095422257
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 1.0145686887633556
  stderr: 0.007621572913598694
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.7087011578824668
  stderr: 0.0025688865547897908
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 1.0813149638247912
  stderr: 0.009517247900085892
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.668614448529973
  stderr: 0.002315817296560561
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 1.1609944701146515
  stderr: 0.010842855521680662
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.6170137887583939
  stderr: 0.0026729757687789795
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 1.2754387023380465
  stderr: 0.009873165944342652
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.5499328501394327
  stderr: 0.0031994031873377716
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 1.445000896486476
  stderr: 0.012602822412516965
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.45618102290660756
  stderr: 0.0029033476968843316
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 1.7615297838465624
  stderr: 0.018464243785549877
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.3861120327519155
  stderr: 0.002255534930552414
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 2.149021731097515
  stderr: 0.020971806854751855
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.16029270699420775
  stderr: 0.0007667686419834188
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 3.4691872562630164
  stderr: 0.026756402961612694
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.24883433609176395
  stderr: 0.0010325947396510296
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 2.0591293860416062
  stderr: 0.013594363028623279
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.36047252274890185
  stderr: 0.0016224488908846374
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 1.4758054047850255
  stderr: 0.012990552509411089
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.44282310145890985
  stderr: 0.0015979588257867777
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 1.248619970538854
  stderr: 0.007851315372665797
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.5119189505747191
  stderr: 0.0019976748004860807
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 1.1067618182908814
  stderr: 0.008746349105465597
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.5701428326598955
  stderr: 0.002772458586295422
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.009859001603406
  stderr: 0.009316829785117785
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.6178744757145072
  stderr: 0.00239582861793189
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 0.9393115965908599
  stderr: 0.007986549661159768
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.6627857877647381
  stderr: 0.0029949165624891375
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 0.874396702136873
  stderr: 0.00753502942737176
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.6952284107096397
  stderr: 0.0027640964532686684
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 0.839063802354465
  stderr: 0.006047955982337283
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.7249348144271321
  stderr: 0.0025544635914810515
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 0.8048549312401766
  stderr: 0.0063027321745717955
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.7448660211688143
  stderr: 0.0029666957921700167
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 0.7800752569603501
  stderr: 0.005771514053417255
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.7619319128700016
  stderr: 0.0031600192641800698
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 0.7670841937909457
  stderr: 0.004773514451911108
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.7715238105614979
  stderr: 0.003278615736585434
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 0.7487548846139858
  stderr: 0.004677764481524984
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7811924296716968
  stderr: 0.003360489554494718
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 0.7350319993836528
  stderr: 0.00483048487394035
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7873133405203092
  stderr: 0.0030569418652137714
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 0.7270172970922694
  stderr: 0.0036866007478354268
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.788699348813687
  stderr: 0.0035594200365225174
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.7292841350332704
  stderr: 0.0037816322660243727
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7866934061272707
  stderr: 0.0026755018324447805
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.7300805718177581
  stderr: 0.003779901374823108
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7867289262611583
  stderr: 0.0028855229623597585
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.7295291658905873
  stderr: 0.0038931034030508234
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7811308474594792
  stderr: 0.0034025884973712633
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.7366531943253457
  stderr: 0.004014310888637195
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.7676593741713135
  stderr: 0.0022020937417525917
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.749067829648451
  stderr: 0.0035378284668623637
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.7578681363383619
  stderr: 0.002922836828246183
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.7619954440811619
  stderr: 0.004538807500319963
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.742627891690305
  stderr: 0.0034818200316898214
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7827374583099079
  stderr: 0.005645128712226924
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.7205367631259817
  stderr: 0.003088266662190636
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.8098842341617183
  stderr: 0.005602011092468012
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.6929432252247106
  stderr: 0.0030431060380885474
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.8392818031936977
  stderr: 0.006297925804771809
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.6586736811816976
  stderr: 0.002473238952079844
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.8813977799718699
  stderr: 0.006767079877549437
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.6186615170543647
  stderr: 0.0026444515631450253
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.9292137119610202
  stderr: 0.006338244731482499
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.5687623208843728
  stderr: 0.0022334378939369154
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 1.0028738863550508
  stderr: 0.00879753541289224
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.5114454423883633
  stderr: 0.0023566157926527068
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 1.0964850954444063
  stderr: 0.010914759360285244
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.44255282061906226
  stderr: 0.001441039822657894
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 1.2297549589951482
  stderr: 0.008240617264770668
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.36037451348747634
  stderr: 0.001663446423360538
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 1.447151819773208
  stderr: 0.010398754306942162
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.24717349499405464
  stderr: 0.0012865527675928671
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 2.0342073311818396
  stderr: 0.014307752321780942
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.16043220202552014
  stderr: 0.0007275967217805075
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 3.4287767490506806
  stderr: 0.024504702234740664
