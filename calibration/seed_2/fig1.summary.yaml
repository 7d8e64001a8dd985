target: fig1
quality: paper
seed: 12932524451038020245
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig1.yaml
overrides:
- seed=12932524451038020245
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
  value: 0.9063797202106134
  stderr: 0.0013645268815704323
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.9007258999625055
  stderr: 0.0023849171090542633
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9084318317940069
  stderr: 0.0014024773582602076
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: 0.7437434191256144
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: -0.6104279155247847
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: 1.3374082579705548
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: -2.1233156049829005
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 2.00279211145293
  stderr: 0.002960415794128369
- name: wall_power.a.gaussian.ratio_1
  value: 2.2091030260940308
  stderr: 0.009093111628394627
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 2.0057750680835946
  stderr: 0.004016668096020715
- name: wall_power.b.gaussian.ratio_1
  value: 0.811127460106001
  stderr: 0.004326426470262887
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9423406822998553
  stderr: 0.0038313812903718295
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.011046905499416781
  stderr: 0.0019355969941334463
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.03596096208924193
  stderr: 0.003928564243771078
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 0.3071916004917335
  stderr: 0.05173059192064111
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.03596096208924193
  stderr: 0.003928564243771078
- name: wall_density_ratio.gaussian.ratio_1
  value: 1.3390273907059727
  stderr: 0.006011881772645988
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.8652849522088424
  stderr: 0.004124453475878236
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8200054501198946
  stderr: 0.0016167289474921297
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8359349700123273
  stderr: 0.002751993498492443
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.820896386327783
  stderr: 0.001626952704485229
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: 0.4496010121909111
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: 0.6045697753713253
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: 1.8991244377053251
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: 0.43810986935186275
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 2.001508746634536
  stderr: 0.002640954378258056
- name: wall_power.a.gaussian.ratio_5
  value: -0.1275580023646531
  stderr: 0.02311131600463613
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 2.0083777051215583
  stderr: 0.005994001257842838
- name: wall_power.b.gaussian.ratio_5
  value: 9.537931761060465
  stderr: 0.0603488487216835
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.33832325582394285
  stderr: 0.0014717860458592256
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: 0.025285017755682704
  stderr: 0.0019424882009406205
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.4816821942959517
  stderr: 0.0025587199510514395
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: 0.05249315431441351
  stderr: 0.0038863381295105395
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.48168219429595177
  stderr: 0.0025587199510514963
- name: wall_density_ratio.gaussian.ratio_5
  value: 2.2019406738592195
  stderr: 0.013205399046143146
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.80533854267619
  stderr: 0.004477824332498427
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.7593441528257927
  stderr: 0.0013410126646233452
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.7899266410940906
  stderr: 0.0019632630184275683
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.7588761902350364
  stderr: 0.0013413621026194195
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: 0.9775575887662817
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: 0.8459154507915344
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: -1.3019863652258479
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: -0.03979300229606531
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 2.0025761507781277
  stderr: 0.0033710138975829363
- name: wall_power.a.gaussian.ratio_25
  value: -40.46115195707561
  stderr: 0.20961224713306173
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 1.9958600916997506
  stderr: 0.005284864296956161
- name: wall_power.b.gaussian.ratio_25
  value: 111.48444436182065
  stderr: 0.5359920745944934
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.13768138548099942
  stderr: 0.0004677467600036963
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.048982972881442155
  stderr: 0.001926882724002803
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6216627673447933
  stderr: 0.0015847321455467116
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.07879348008994512
  stderr: 0.003171752488818038
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6216627673447932
  stderr: 0.0015847321455466179
- name: wall_density_ratio.gaussian.ratio_25
  value: 3.409247439113299
  stderr: 0.0195091482818964
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.7466175882854394
  stderr: 0.005648088252158235
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.08637427009071885
  stderr: 0.002115595920819318
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.06066129729410186
  stderr: 0.002100506476147887
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9407717552408627
  stderr: 0.006271255176672772
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 1.3409886473658044
  stderr: 0.012443548639136992
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9290625190622872
  stderr: 0.005332270726404907
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 1.2927832782879745
  stderr: 0.01069508692700969
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9264635392632075
  stderr: 0.0043032002858151355
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 1.2293111608475327
  stderr: 0.009820371906594306
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9299729425590291
  stderr: 0.0038239324592891535
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 1.1692966738881425
  stderr: 0.008327198444489106
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9274836113298837
  stderr: 0.004860510045935759
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 1.1200195832327915
  stderr: 0.008381934264950115
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.922181417768788
  stderr: 0.0029814930250676645
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.0734033094668063
  stderr: 0.009315047315500992
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9224569466440926
  stderr: 0.0028559659042830536
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.034841029868835
  stderr: 0.007839176208185339
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9212316572846915
  stderr: 0.0025002224821704215
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.0074221949036013
  stderr: 0.007295037616009906
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9128584836887361
  stderr: 0.0036207588986604923
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 0.9827887633553748
  stderr: 0.007190475803020379
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9129408586390562
  stderr: 0.0028811422075291915
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 0.9527253349794154
  stderr: 0.007300642812432512
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9075975415702906
  stderr: 0.0031979590141522963
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 0.9201784009924318
  stderr: 0.0047196657881509434
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.905872977961512
  stderr: 0.0038492172645610834
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 0.8985237175500129
  stderr: 0.004109868442139458
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.902904714541912
  stderr: 0.002506979363963633
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 0.887310356431125
  stderr: 0.004077816653612665
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.8999069769569961
  stderr: 0.003340882047887228
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 0.8839311031941561
  stderr: 0.004747623307596976
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.8994611305432728
  stderr: 0.0032018428735885703
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 0.8703321563540503
  stderr: 0.004930201394129497
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9044692948072178
  stderr: 0.0030259922809550218
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 0.8646504200455294
  stderr: 0.004111121955834645
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9021633976663052
  stderr: 0.003228221108966384
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 0.8659198498130256
  stderr: 0.00484702911283844
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.8968097768332263
  stderr: 0.0027279053374860023
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 0.8747845243956122
  stderr: 0.0033656539572265412
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.897953511218729
  stderr: 0.0030390965704581567
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 0.8825298225524616
  stderr: 0.004546711267997936
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9031813371195806
  stderr: 0.002559517277019179
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.8861968613967572
  stderr: 0.004606747809889807
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9091345401933232
  stderr: 0.002524836166088203
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9035935222774993
  stderr: 0.004725427974670453
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.911625187178543
  stderr: 0.0030213939638677437
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9218505720848925
  stderr: 0.004654994127866257
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9170546419269324
  stderr: 0.002996358138279916
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.9446666609973902
  stderr: 0.006846727307494363
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9181411525241808
  stderr: 0.00299059295880362
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.9667545470749592
  stderr: 0.00880840362914794
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9282370233982534
  stderr: 0.003459755869890957
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.9904015301004057
  stderr: 0.008548918083764309
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.931204570502398
  stderr: 0.00400396676551806
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 1.0229343793046566
  stderr: 0.009913635378385252
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9281444489571288
  stderr: 0.00403947031148327
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 1.0703571935139269
  stderr: 0.009442161125705052
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.9272945885080431
  stderr: 0.004234638582807769
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 1.1133837911149995
  stderr: 0.00965287652411508
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.932742959273978
  stderr: 0.0034458116651624043
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 1.1684816492235999
  stderr: 0.006377232138484824
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.9286783719720949
  stderr: 0.004508958069908514
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 1.2333345943291463
  stderr: 0.009004983576254264
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.9355722552292038
  stderr: 0.004903941715110437
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 1.2974633664680668
  stderr: 0.01123463510887322
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.9437941827576877
  stderr: 0.004792286861925436
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 1.3370770475732323
  stderr: 0.009634871833575365
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.3354705146215381
  stderr: 0.0024379593564555135
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 2.1830642872215726
  stderr: 0.013223650733101304
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.45677374616652433
  stderr: 0.0020664042878547253
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 1.629733127549769
  stderr: 0.011574116067548957
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.5660416947554062
  stderr: 0.00193228222533554
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 1.3356267023407455
  stderr: 0.00999193548962897
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.6329377156015104
  stderr: 0.0023354042207636328
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 1.1938688026777668
  stderr: 0.008404535146484272
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6785547843318379
  stderr: 0.0033346606548293805
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 1.112824550816102
  stderr: 0.007597457518746856
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.7158075951777657
  stderr: 0.002873704325570345
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.0469543143017452
  stderr: 0.006754021713585412
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.7473685935345514
  stderr: 0.0031471260876880223
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 0.9911512663951801
  stderr: 0.006379932784894074
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7719023065598041
  stderr: 0.0033232559290532473
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 0.9438978958258691
  stderr: 0.006404550160036011
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7887691680234459
  stderr: 0.002944441231421373
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 0.9102586920839953
  stderr: 0.006600020447418235
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.8037027583759176
  stderr: 0.0027366743235706587
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 0.8781464792515847
  stderr: 0.006367109354087906
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.8116179954191693
  stderr: 0.0024759187324521
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 0.8612716800920229
  stderr: 0.004045339311417438
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8184476545379958
  stderr: 0.0030305751718186147
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 0.8414938897485817
  stderr: 0.0035723876665577103
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8261943678111102
  stderr: 0.0036549195491589253
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 0.8263681323366692
  stderr: 0.004981434778887773
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8288396960379261
  stderr: 0.0049239563424734985
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 0.8139330149908575
  stderr: 0.005843108670722907
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8327721348201494
  stderr: 0.004279514740802766
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 0.8101048794510042
  stderr: 0.0044870238873746795
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8357223132957098
  stderr: 0.0037841134692953495
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 0.8056055941499414
  stderr: 0.004967434715190106
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8389671436357679
  stderr: 0.004457756229370717
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 0.8050720300427708
  stderr: 0.004567246869560734
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8362782882976821
  stderr: 0.0024102419722887374
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 0.8107121559033813
  stderr: 0.0045491213581897085
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8330466505155617
  stderr: 0.0028084148240248717
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.8191412754656059
  stderr: 0.004559049878924144
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8293630775679816
  stderr: 0.0027653212396518243
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.8244988558832795
  stderr: 0.004533678528907904
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8261050067634081
  stderr: 0.0035058459999077213
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.830278039704615
  stderr: 0.00453194646380782
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8166997938371998
  stderr: 0.003718533946975232
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8581070441517809
  stderr: 0.005009432402566611
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8045645246387934
  stderr: 0.0025692897378512772
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8794062625721066
  stderr: 0.005461027780751317
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.7889966283404951
  stderr: 0.00250632169780818
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.9134720101310158
  stderr: 0.005614968886353419
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.771296486686015
  stderr: 0.002693225343211441
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.9508662332620903
  stderr: 0.005748367149149415
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.7495787271183451
  stderr: 0.002987876228082069
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.9946059596350973
  stderr: 0.005535717305833676
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.7178500107662891
  stderr: 0.002046155644344361
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 1.0477815415724985
  stderr: 0.006007224251639294
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.6784638843052899
  stderr: 0.0021881525790602247
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 1.1218421525835807
  stderr: 0.007693057872308085
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.6297355335173298
  stderr: 0.002035133960919104
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 1.2180954950481504
  stderr: 0.008403602518212455
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.5628924071879031
  stderr: 0.002829292854516388
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 1.3589421267529678
  stderr: 0.010236715431108287
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.4596764467164396
  stderr: 0.0019233118809039694
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 1.6448683139931926
  stderr: 0.010844889136211566
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.3412109357509942
  stderr: 0.0026162235083820873
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 2.220969048975594
  stderr: 0.021251864525561256
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.13649959896794034
  stderr: 0.0006761758396022628
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 3.4158881043973803
  stderr: 0.026360799451193975
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2682138419806967
  stderr: 0.000851654560236112
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 1.779188737726119
  stderr: 0.010428964853629194
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.3917175460862099
  stderr: 0.0021465508011756836
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 1.324875429885341
  stderr: 0.007466027795862315
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.4782077903760628
  stderr: 0.0024563543152722666
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 1.1411207894726791
  stderr: 0.006870617026836402
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.5450412316083643
  stderr: 0.0016837799670329674
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.033092629796042
  stderr: 0.005336357104456532
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.5968461396935684
  stderr: 0.0019959783478267767
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 0.9623194104256881
  stderr: 0.00480574013123988
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.6380922050044173
  stderr: 0.003085728581852992
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 0.9102716196403303
  stderr: 0.004127955868645724
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.6736669854742502
  stderr: 0.0039282213245810296
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 0.8682811167133819
  stderr: 0.00541542848303582
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.7058884830941585
  stderr: 0.003163561222558363
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 0.8359654773844517
  stderr: 0.005203157248478558
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.7307434335252325
  stderr: 0.0027124681057514415
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 0.8090365691033568
  stderr: 0.004287251158854383
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.7420509320929944
  stderr: 0.0032308130065942737
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 0.7941881073989098
  stderr: 0.0047528131981419515
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.7584311054835232
  stderr: 0.0034524723648069744
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 0.7738009927916998
  stderr: 0.004421219258262665
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7737587443804692
  stderr: 0.001995265764497306
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 0.7598412965630178
  stderr: 0.00531343160660961
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7792614898397079
  stderr: 0.002678696494391506
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 0.7544080485080829
  stderr: 0.005243015179360434
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7868910269309011
  stderr: 0.002267988107596216
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 0.7444235409865867
  stderr: 0.0055680257994604925
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7920518791433493
  stderr: 0.0033550320117995097
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.745725979302465
  stderr: 0.007072805430290346
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.790481156264628
  stderr: 0.002771078114418742
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.7475115001858968
  stderr: 0.005104019055594959
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7902825020374838
  stderr: 0.0027296551987205167
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.7459475208229562
  stderr: 0.003231664290796168
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.7840339066128489
  stderr: 0.0028385129658645364
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.7509993753760053
  stderr: 0.003881535431775255
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.7739244089227231
  stderr: 0.0027766309183814334
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.7554516304750472
  stderr: 0.004027731551314821
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.7597357733377467
  stderr: 0.0023092751948606727
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.770713394134661
  stderr: 0.0037113220170315255
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.7501290989785122
  stderr: 0.0023225508514462282
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.778274009559425
  stderr: 0.0025502721841939736
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.727822903360073
  stderr: 0.0027248398213008647
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.8051213173770858
  stderr: 0.004640189159885383
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.7040196012083332
  stderr: 0.0025975182532798073
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.835449006467906
  stderr: 0.003918341083414191
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.6783766311426943
  stderr: 0.002856408862888558
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.8622223428619497
  stderr: 0.0045040889676994525
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.6428419944396334
  stderr: 0.0023929867641928186
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.9056447873018446
  stderr: 0.0059435563738748035
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.601099152617326
  stderr: 0.0013745718263648372
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.957051743337852
  stderr: 0.0038956785094555616
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.5467171455749779
  stderr: 0.002207533636337456
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 1.0378828818785857
  stderr: 0.006214411778046986
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.47831732799316223
  stderr: 0.0014952040514154862
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 1.1488846313376877
  stderr: 0.008595560206401046
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.3937366577557116
  stderr: 0.0018868132642580783
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 1.323132970854481
  stderr: 0.011055858486728324
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.27015631288122377
  stderr: 0.0013976676392228628
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 1.783278632854287
  stderr: 0.013012468161417592
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.13887657881333965
  stderr: 0.0006192954452692044
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 3.402678441949431
  stderr: 0.03099570030453714
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9238404145346945
  stderr: 0.0016104891421496084
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.9129668751416519
  stderr: 0.002578954439494412
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9266445514179146
  stderr: 0.0016563466318265166
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: 0.004777343153823421
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: 0.16938072735092288
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: -0.6333662008036777
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: 1.1238862310906932
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.0007623187000063
  stderr: 0.002900034042911457
- name: wall_power.a.maxwell.ratio_1
  value: 3.9541549385147117
  stderr: 0.008377210812030137
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 3.0090303054517022
  stderr: 0.007268703624707542
- name: wall_power.b.maxwell.ratio_1
  value: 1.3692720905872853
  stderr: 0.008125286567924871
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9907979182776119
  stderr: 0.0027997266759333425
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.01752719681670012
  stderr: 0.0026756180517359066
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.06695750374291742
  stderr: 0.0035895305443076186
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 0.26176598345116914
  stderr: 0.04194332076796235
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.06695750374291742
  stderr: 0.0035895305443076186
- name: wall_density_ratio.maxwell.ratio_1
  value: 1.3246573438060505
  stderr: 0.006852472369247786
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.8606748088656848
  stderr: 0.0046664212652118885
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.01746069432408104
  stderr: 0.0021108313261627774
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8233751605374511
  stderr: 0.0019794796092828144
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.841165888470891
  stderr: 0.0032592651439404645
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.8244933222228814
  stderr: 0.001999212372788747
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: -0.7689596400696744
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: -0.00233541000289707
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: -1.1940282863326612
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: 1.367947892581777
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 3.0057184314157954
  stderr: 0.003842425710937874
- name: wall_power.a.maxwell.ratio_5
  value: 0.5335168806999778
  stderr: 0.03566750645162891
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 3.003966728377778
  stderr: 0.007473017354371288
- name: wall_power.b.maxwell.ratio_5
  value: 15.858760506939632
  stderr: 0.11312745877404294
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.38441216527979144
  stderr: 0.0016364835774344347
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: 0.03057058308859084
  stderr: 0.0015877246655759808
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.43896299525765964
  stderr: 0.0022937618524282435
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: 0.06964273394081139
  stderr: 0.0034418210228635664
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.4389629952576597
  stderr: 0.0022937618524282713
- name: wall_density_ratio.maxwell.ratio_5
  value: 2.201988635951775
  stderr: 0.012997334772570982
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.8063412299356468
  stderr: 0.004347759321628416
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.003369710417556515
  stderr: 0.0025558075070758854
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.755381836376103
  stderr: 0.001323536414260708
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.7876018576269764
  stderr: 0.0017618531566705182
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.7548081123310797
  stderr: 0.0013087189093547087
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: -0.6180771732230377
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: -0.6132254755064136
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: -0.6338337677762413
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: -1.1566322020333824
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 2.9965946698657415
  stderr: 0.0027352368918462495
- name: wall_power.a.maxwell.ratio_25
  value: -63.2572277405877
  stderr: 0.3206438183223865
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 3.0076764230631143
  stderr: 0.006080918623988887
- name: wall_power.b.maxwell.ratio_25
  value: 192.2408954834458
  stderr: 0.8458536815575886
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.16040828222322687
  stderr: 0.0005504121181514952
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.05276262841313972
  stderr: 0.0014513350836474087
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.5949735541528761
  stderr: 0.0015303762669566128
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.08868062797894136
  stderr: 0.0023955277734547253
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.5949735541528761
  stderr: 0.001530376266956614
- name: wall_density_ratio.maxwell.ratio_25
  value: 3.432204496189825
  stderr: 0.013779385465458748
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.7247719405819621
  stderr: 0.0031515771858967438
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.003962316449689696
  stderr: 0.0018841612474929785
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.10046525399724338
  stderr: 0.002551864965186878
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.06799332416134807
  stderr: 0.00238119469246858
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9941242864338128
  stderr: 0.004568675966123583
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 1.3290673244639912
  stderr: 0.016539659749880004
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9919481151032953
  stderr: 0.004118179443160818
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 1.3187944424288394
  stderr: 0.014131427515657706
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9861345761618255
  stderr: 0.004656576092730809
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 1.2657664789100214
  stderr: 0.014564386154883369
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9812257167614457
  stderr: 0.004210301403643546
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 1.2033976658910663
  stderr: 0.013932385837665377
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9737498163569708
  stderr: 0.002989063542838026
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 1.1491922739970253
  stderr: 0.01364672387254063
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9624808846243001
  stderr: 0.00299855095816548
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.107135649594145
  stderr: 0.011436094859498066
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9596479379320353
  stderr: 0.0032977810805664928
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.0646750634070485
  stderr: 0.009337061139784397
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.95445738264633
  stderr: 0.003963643993965491
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.0251589360155235
  stderr: 0.008243704059869537
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9404255536661863
  stderr: 0.0030514909805226444
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 0.9921507490112073
  stderr: 0.008187017842703925
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9364370286210264
  stderr: 0.003338664197945248
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 0.9570248505622119
  stderr: 0.00615886423557603
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9283797624940178
  stderr: 0.002853512630374417
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 0.9275291678879023
  stderr: 0.005356535186937648
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9202113438474393
  stderr: 0.0027243791360522726
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 0.9070491949230323
  stderr: 0.003921839130713464
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9127614194540263
  stderr: 0.0037743876289915903
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 0.8928389799191355
  stderr: 0.003339702423122623
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9130669579039702
  stderr: 0.004025412885603938
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 0.8743758613105523
  stderr: 0.004868295474482629
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.911706241559222
  stderr: 0.0035438886434613335
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 0.8683666688504034
  stderr: 0.004101803645763217
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9124549879777184
  stderr: 0.0033510420598444387
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 0.8621188298641165
  stderr: 0.004984395672160748
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9117948011625735
  stderr: 0.0026359730088058387
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 0.8592347898108686
  stderr: 0.005017643389042766
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9159114698670937
  stderr: 0.004088152263430367
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 0.8620762572405293
  stderr: 0.005885490569154118
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9204620253505763
  stderr: 0.00416474031623159
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 0.8697253505012194
  stderr: 0.0058699827251953085
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.922456625735575
  stderr: 0.0030368247947431186
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 0.8851035566676753
  stderr: 0.005535735533193306
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.922415585355649
  stderr: 0.003183028375219087
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9001048728300348
  stderr: 0.005789478185825022
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9352097128161947
  stderr: 0.003328812163149501
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9188504025699623
  stderr: 0.00641453646879847
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9364972068134325
  stderr: 0.0025873537125942754
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.9496497128734539
  stderr: 0.007135672773325567
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9412559099304098
  stderr: 0.003698185522602531
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.9841980257957624
  stderr: 0.007241922476790526
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9538955864043829
  stderr: 0.0037517603908536344
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 1.0139708015353663
  stderr: 0.006809851131287652
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9593033560808619
  stderr: 0.0028372816781437682
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 1.0491848374925392
  stderr: 0.007670046160698939
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9625334747381478
  stderr: 0.003941470500940978
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 1.099475350732924
  stderr: 0.009821431696156386
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9729764716279008
  stderr: 0.0035401753122343907
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 1.1399237085499705
  stderr: 0.008401328188398477
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.9765461393396578
  stderr: 0.004318842803903316
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 1.1943081126897157
  stderr: 0.012110688979755622
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.9811750704809575
  stderr: 0.003644929443103062
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 1.2493914168524514
  stderr: 0.010245214796078735
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.9906865091845218
  stderr: 0.004418515521594991
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 1.2941760105292
  stderr: 0.010150699206559128
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.9874405928897607
  stderr: 0.004149280017752913
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 1.3202505822245987
  stderr: 0.009184140374539893
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.38552224912734434
  stderr: 0.001676117536225797
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 2.185145206273015
  stderr: 0.017657328816226964
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.4582105457598882
  stderr: 0.00205227217111285
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 1.776202715263977
  stderr: 0.014565610569911189
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.5539250205025555
  stderr: 0.002713905419666866
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 1.4401972705707327
  stderr: 0.01042240300804041
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.6193909993670725
  stderr: 0.0021938146022425693
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 1.2780727860254621
  stderr: 0.007340571278989765
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.6695251292135719
  stderr: 0.002495077534155231
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 1.1602932684890628
  stderr: 0.008303166897505876
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.7075754384791314
  stderr: 0.0020376919795364688
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 1.0782580609112835
  stderr: 0.008952524543030183
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.7410467112685197
  stderr: 0.002185694559081432
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.011098287947357
  stderr: 0.007321467829013868
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.7679037349058088
  stderr: 0.0028279402121805623
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 0.9625940559817213
  stderr: 0.005426008351007678
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7867817944883744
  stderr: 0.0022055885912421382
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 0.9178270924288207
  stderr: 0.004240274539716205
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.8033322387641674
  stderr: 0.0020285423652946044
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 0.8868886545131858
  stderr: 0.004799633097294494
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.8172121568326232
  stderr: 0.0026610022373216606
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 0.8614435680824263
  stderr: 0.004728223680710873
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.830123821804644
  stderr: 0.003386296660905567
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 0.8423815347838284
  stderr: 0.00229482231507747
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8365532274495728
  stderr: 0.004325239905476217
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 0.8228069435801832
  stderr: 0.0032554509941322505
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8394544426642062
  stderr: 0.003047875902172051
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 0.8124020301025441
  stderr: 0.004373572895142519
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8401701337768138
  stderr: 0.0037044496668846485
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 0.8091631215624683
  stderr: 0.004209185384947699
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8400262404629193
  stderr: 0.004085087454007792
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 0.8120877776056683
  stderr: 0.0051074976344583365
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.843453050307206
  stderr: 0.00418937009971432
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 0.8006443885833696
  stderr: 0.004308794757525229
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8410141293366251
  stderr: 0.0032226043437331015
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 0.8045027095612094
  stderr: 0.00387409818286485
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8357407680753233
  stderr: 0.0037260686280624522
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.8107307097623976
  stderr: 0.003830087301711944
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.832871624581305
  stderr: 0.0028170074095748595
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.8208881330528188
  stderr: 0.003989008035305802
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.826536216643389
  stderr: 0.0034403106013282396
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8365386130824178
  stderr: 0.004275863522757228
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8158336249622683
  stderr: 0.003264520332930531
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8602128489136094
  stderr: 0.0044985327922996395
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8020499324029071
  stderr: 0.0025852437701287733
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8908264515266943
  stderr: 0.003816548913427287
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.7828491660468723
  stderr: 0.002983397197749868
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.9252317706593259
  stderr: 0.003540194327376556
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.7688320800009215
  stderr: 0.002689845999963855
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.9576381324279446
  stderr: 0.003536302646877253
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.7417062765527599
  stderr: 0.0027539703400199125
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 1.011166750229969
  stderr: 0.005011923308516296
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.7119353640668385
  stderr: 0.002028107389617673
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 1.065250121803687
  stderr: 0.006471582776867444
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.6687114264111641
  stderr: 0.0018142196382115968
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 1.1576049303359937
  stderr: 0.006417765346491659
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.6195304400979105
  stderr: 0.003264500704485664
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 1.2809786397418834
  stderr: 0.009568750239875861
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.5520710512728069
  stderr: 0.002155044242984046
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 1.460829294049287
  stderr: 0.011483359590631017
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.45643164741410386
  stderr: 0.0024369708154625136
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 1.790388636979775
  stderr: 0.018983370106176473
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.3833241129038701
  stderr: 0.002345138512287099
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 2.2190338185702996
  stderr: 0.019949815585128212
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.1604690130897216
  stderr: 0.0006554577429342805
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 3.4321775558291243
  stderr: 0.020290508960889433
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.24563646939692765
  stderr: 0.0012634121165327767
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 2.05788789289081
  stderr: 0.010609401675343442
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.3556884828013562
  stderr: 0.0016028917808465287
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 1.4763580378156218
  stderr: 0.007624140182404322
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.4403836862612293
  stderr: 0.0014917123264974806
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 1.239145676732396
  stderr: 0.006482665956838083
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.5093288149593176
  stderr: 0.0022347957697641425
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 1.098453219449135
  stderr: 0.0067504908688486576
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.5695756035727009
  stderr: 0.0031541396726125336
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 0.9970456023873349
  stderr: 0.006276210004165449
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.6178630600153415
  stderr: 0.0022315421003390964
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 0.9294864031868315
  stderr: 0.004954301753893124
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.6597277663026643
  stderr: 0.0013556933751646323
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 0.8754827051928653
  stderr: 0.004710649132957939
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.6921215502462282
  stderr: 0.0020904094574474806
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 0.8396327540747989
  stderr: 0.005589076889677984
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.7196969847334663
  stderr: 0.001553362899210136
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 0.8081270115712117
  stderr: 0.0036605856226055587
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.7397621734155296
  stderr: 0.0032160400272719337
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 0.7826306822242384
  stderr: 0.004358229945066272
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.7606415632769669
  stderr: 0.00325435480001735
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 0.7598854142948583
  stderr: 0.004181121570709394
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.7699568735167881
  stderr: 0.002333659634929396
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 0.7468622005106489
  stderr: 0.0037282994577452003
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7810306696099026
  stderr: 0.003739438158174431
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 0.7354193294030653
  stderr: 0.004572034178330729
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.784506123488329
  stderr: 0.003544434412539998
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 0.7271279341145566
  stderr: 0.004096045485100385
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7915487162015994
  stderr: 0.0026784655367501566
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.724331994027757
  stderr: 0.0035542568891025316
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7899419835044867
  stderr: 0.0016406898362695825
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.725211904896515
  stderr: 0.0036888753920424856
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.784410607313491
  stderr: 0.0026501132886266395
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.7317798879200781
  stderr: 0.0051974156211326075
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7807630727062408
  stderr: 0.002636188209314138
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.7342795693152155
  stderr: 0.004824773289156255
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.7719471583205443
  stderr: 0.0029408880622526423
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.7441034856839233
  stderr: 0.005237890883391262
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.7611177660165597
  stderr: 0.002826471845949651
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.7599256005790838
  stderr: 0.004499320176552636
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.7450717895337483
  stderr: 0.002676399856659708
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7791142028773985
  stderr: 0.004083388838337954
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.7196506905702649
  stderr: 0.0025663114306987062
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.8045562907628929
  stderr: 0.0037475683062863545
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.6939416595635006
  stderr: 0.003455751663711101
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.8350324084480353
  stderr: 0.006767093352514759
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.6603995978273831
  stderr: 0.0030850840091304014
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.8785575795637689
  stderr: 0.006246321712189112
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.6178798855825491
  stderr: 0.0034457270377670837
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.9389249601692832
  stderr: 0.007987830682209644
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.5659564253428532
  stderr: 0.002396157068736038
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 1.0166865897275532
  stderr: 0.006547535422939358
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.5071628836165312
  stderr: 0.00291487206107409
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 1.1111809844752585
  stderr: 0.007368580579558662
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.4396732495274245
  stderr: 0.0026519406636635887
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 1.2454355044322718
  stderr: 0.011350628607046399
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.36288644033257955
  stderr: 0.0019945765108638465
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 1.4620545753764058
  stderr: 0.013776572564969333
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.247563008639682
  stderr: 0.0009680991414248328
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 2.04673671039069
  stderr: 0.016709543058596836
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.1603552813859518
  stderr: 0.0007046646925445032
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 3.43223150997783
  stderr: 0.02470889625022266
