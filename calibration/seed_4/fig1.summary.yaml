target: fig1
quality: paper
seed: 7604565458817064573
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig1.yaml
overrides:
- seed=7604565458817064573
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
  value: 0.9043826565528774
  stderr: 0.0018065622679818984
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.8980845018640893
  stderr: 0.0026030234964451986
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9064950046426725
  stderr: 0.0017679017770807928
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: -0.9716512147975761
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: -0.4781984663180496
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: -1.103674762400333
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: 0.43876701356155584
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 1.99686810683557
  stderr: 0.0043785220478526655
- name: wall_power.a.gaussian.ratio_1
  value: 2.193159143932197
  stderr: 0.011621091339947513
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 1.992513503619605
  stderr: 0.004770580736115769
- name: wall_power.b.gaussian.ratio_1
  value: 0.801982954049508
  stderr: 0.0036590392615923023
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9340117463861033
  stderr: 0.003636675019111965
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.011872626997323277
  stderr: 0.002260529749698156
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.029629089833225875
  stderr: 0.003586621193936683
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 0.4007084613179507
  stderr: 0.07078069797912634
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.029629089833225875
  stderr: 0.003586621193936683
- name: wall_density_ratio.gaussian.ratio_1
  value: 1.3256196787886358
  stderr: 0.008276271299988338
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.8665875196104272
  stderr: 0.004164244745100881
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8192515842976137
  stderr: 0.0016207638676546043
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8365147731560059
  stderr: 0.002538277913006798
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.8201967821370016
  stderr: 0.0016388224735752158
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: -0.4715888245562157
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: -1.2104072480686825
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: 0.755408527799202
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: 1.3249215123663503
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 2.000329720964581
  stderr: 0.004050870654191908
- name: wall_power.a.gaussian.ratio_5
  value: -0.11404981727960394
  stderr: 0.018903779413866513
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 1.9991667388936631
  stderr: 0.004850964096421454
- name: wall_power.b.gaussian.ratio_5
  value: 9.499671500084807
  stderr: 0.0562446687482586
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.3398565736828862
  stderr: 0.0011856175443346903
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: 0.0269346240511793
  stderr: 0.0019828191372943415
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.4793950106147275
  stderr: 0.0018494923544885404
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: 0.05618461488917265
  stderr: 0.004108384244448332
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.47939501061472745
  stderr: 0.0018494923544885799
- name: wall_density_ratio.gaussian.ratio_5
  value: 2.2099712797799205
  stderr: 0.013419918053168759
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.7991408583336275
  stderr: 0.004127035837940732
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.7595496839644855
  stderr: 0.0012699089161204789
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.7885760406760783
  stderr: 0.0025906294033428865
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.7590397571572136
  stderr: 0.0012513702196421984
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: -0.8312459368994788
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: -0.7882874942720529
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: 1.3662609048000522
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: 1.5243098720394337
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 1.9966643990571442
  stderr: 0.0032768602077224585
- name: wall_power.a.gaussian.ratio_25
  value: -40.17254234773017
  stderr: 0.22104486955682978
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 1.9999883432162704
  stderr: 0.005464199893126785
- name: wall_power.b.gaussian.ratio_25
  value: 110.87463216294336
  stderr: 0.5471312941139329
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.1365398546480707
  stderr: 0.0005868131627351144
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.048397403013236806
  stderr: 0.0017338409426922543
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6230098293164148
  stderr: 0.0014744943704913054
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.0776832093746256
  stderr: 0.0026866099349126212
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6230098293164148
  stderr: 0.001474494370491258
- name: wall_density_ratio.gaussian.ratio_25
  value: 3.462853211573484
  stderr: 0.018744834910351612
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.7445603331226519
  stderr: 0.0034786481479190806
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.08513107225526373
  stderr: 0.0024270440339620152
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.059701900333128166
  stderr: 0.002059015339898419
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9315909960097256
  stderr: 0.004509604846133897
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 1.3628258837543994
  stderr: 0.014086558276211084
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9323119675529842
  stderr: 0.003144246743164728
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 1.3182503609899796
  stderr: 0.011828266877338131
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9317408261215716
  stderr: 0.0032641954368911592
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 1.2534474514919678
  stderr: 0.01342025842121898
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9336548056457622
  stderr: 0.0030830717483447487
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 1.1854822430865781
  stderr: 0.010653794670040352
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9285590146088246
  stderr: 0.004256696078324465
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 1.1413997590254423
  stderr: 0.010076242469360569
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9272073062799044
  stderr: 0.003855891659720884
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.0995593385254578
  stderr: 0.008822704438846002
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9284040480539782
  stderr: 0.0035097096620945742
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.0473411286272547
  stderr: 0.008054820621335114
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9227858878169467
  stderr: 0.003373098730357122
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.0109969175450084
  stderr: 0.007040810056520452
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9203633438356218
  stderr: 0.003604068163329902
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 0.9818182753060779
  stderr: 0.005867085327190918
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9158027344667521
  stderr: 0.00385301120616513
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 0.9535070268318155
  stderr: 0.005860069418441669
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9118589555784486
  stderr: 0.003467523675561519
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 0.9296279090725037
  stderr: 0.004587441287730849
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9052637611030405
  stderr: 0.003296180778567077
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 0.908817870270948
  stderr: 0.003598840772121363
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9011280879537492
  stderr: 0.0028837788725390614
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 0.8966663782613218
  stderr: 0.004791297223812909
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.897790466135867
  stderr: 0.0034594763976966048
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 0.882343282948543
  stderr: 0.00434600647818217
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.8987911419281017
  stderr: 0.003829482133421116
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 0.866767484993468
  stderr: 0.004084365988404994
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.894710106028088
  stderr: 0.0037069510610240517
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 0.8669981158619597
  stderr: 0.005261935888310075
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.897301839050596
  stderr: 0.002998986650626515
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 0.866177720262526
  stderr: 0.003618126641968875
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9015349204495715
  stderr: 0.0029158929088666952
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 0.8647544336318328
  stderr: 0.003947575848317871
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.8959365700811598
  stderr: 0.0034700655844929003
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 0.8740517969102657
  stderr: 0.004105795330590996
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9003776128065928
  stderr: 0.0043537934195583055
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.885706273786315
  stderr: 0.00473335041756182
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9060786219142191
  stderr: 0.0032816825579527996
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.904896564769667
  stderr: 0.004708525816950485
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9059779976445951
  stderr: 0.003417271031685596
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9334094033670118
  stderr: 0.006265057683509564
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9107641979220275
  stderr: 0.003450357682894168
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.9475490804396187
  stderr: 0.006170839918995349
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9064421479476075
  stderr: 0.0037813816204872565
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.9693830359937017
  stderr: 0.006866235963263283
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9155049195823228
  stderr: 0.003843904266644308
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.9881534848165564
  stderr: 0.00506726047834409
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.920646951036769
  stderr: 0.003543851493510634
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 1.0187803974991474
  stderr: 0.005156693247160617
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9178033178433016
  stderr: 0.004107445972207471
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 1.0616365654661266
  stderr: 0.007950560787615657
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.924643289868227
  stderr: 0.003586755624034851
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 1.0972345139467492
  stderr: 0.008060665643052878
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.9297781913557343
  stderr: 0.004424082341927484
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 1.135120457479605
  stderr: 0.009212208983232814
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.9306037960661845
  stderr: 0.004085451784702266
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 1.188056802022649
  stderr: 0.010247493465449753
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.9332561787552366
  stderr: 0.0037040667442156624
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 1.2508961477593985
  stderr: 0.010881328195182657
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.9363455866626215
  stderr: 0.005626444345565672
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 1.2895533861795185
  stderr: 0.011630430666579438
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.33776506941676615
  stderr: 0.0022473471517919148
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 2.2225661165119805
  stderr: 0.024790616968707702
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.457686450650713
  stderr: 0.002575638031365811
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 1.6463981140677892
  stderr: 0.014169964229481991
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.5671408550928758
  stderr: 0.0024779624384456723
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 1.3452022531985888
  stderr: 0.010687305852551147
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.6350308355294663
  stderr: 0.002696420115771547
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 1.195498602491806
  stderr: 0.006615351075454599
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6810414222240396
  stderr: 0.002875322600815665
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 1.1056853372328888
  stderr: 0.007692183542319261
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.7138623047741269
  stderr: 0.003936285839532119
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.0470050645136149
  stderr: 0.0066637724741398585
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.743999630085028
  stderr: 0.0035332105492578607
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 0.990052055073679
  stderr: 0.005418533740441324
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7666307277170686
  stderr: 0.003469873030823592
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 0.9428009749639331
  stderr: 0.005856759333389143
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7839735732286379
  stderr: 0.003309480860221181
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 0.905528368284705
  stderr: 0.006161605193045152
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.8022577347376787
  stderr: 0.0036839543329427247
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 0.8761283466286383
  stderr: 0.005077124899825243
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.8171302462081318
  stderr: 0.002739674410177573
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 0.8528643698107357
  stderr: 0.003782863174994016
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8240133287366307
  stderr: 0.003088284154931148
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 0.8356206788935815
  stderr: 0.004151153214504132
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.828752912876829
  stderr: 0.003441853400893139
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 0.823471289290573
  stderr: 0.004887824652686034
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8340607503589407
  stderr: 0.0030935870732094607
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 0.8172543588944748
  stderr: 0.00480975832105171
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8386560888441186
  stderr: 0.003118482753496095
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 0.8029035711059381
  stderr: 0.003913840713811685
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8353712779300657
  stderr: 0.0031803354155927025
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 0.8017048076201756
  stderr: 0.003540383300844921
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8374003485281052
  stderr: 0.002661909008935815
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 0.7965881305610704
  stderr: 0.005483843225135789
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8346313773217335
  stderr: 0.0038744499556647473
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 0.8063279944947486
  stderr: 0.005434259841267001
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8284103337648394
  stderr: 0.004111747834209751
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.8183651438629846
  stderr: 0.004710895473206951
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8244680809609938
  stderr: 0.003362878994823259
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.8322981850333687
  stderr: 0.00419268016817597
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8193894363928599
  stderr: 0.001857332557308344
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8439940066028992
  stderr: 0.0026496168544142837
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8109293838539521
  stderr: 0.002248946866660509
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8646427673686954
  stderr: 0.004213577130960909
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.7997025557869949
  stderr: 0.0028383021393385203
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8908679402599453
  stderr: 0.005894458460484076
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.7888779192313063
  stderr: 0.0032135006646468152
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.9175610594799902
  stderr: 0.0062203434475337094
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.7685009438317907
  stderr: 0.0029486916053326003
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.9577566194583733
  stderr: 0.007248253650356565
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.7481276719081918
  stderr: 0.002723941819366083
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 1.0006471239543324
  stderr: 0.00758384327263877
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.7182542609799358
  stderr: 0.00215113590435514
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 1.0473861252917498
  stderr: 0.006026566782895862
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.680053966614965
  stderr: 0.0022732331191304394
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 1.1142502571142847
  stderr: 0.0062924507865348206
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.6285985855238151
  stderr: 0.0024168113509679657
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 1.2087068628381632
  stderr: 0.006573613912134314
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.5619305159801552
  stderr: 0.0021252289786214645
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 1.3426077855466285
  stderr: 0.008994172692631967
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.45778899231248554
  stderr: 0.0021202274547017794
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 1.634393769248268
  stderr: 0.012617572983267263
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.34190157358538614
  stderr: 0.0016283963854609284
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 2.1974354814854244
  stderr: 0.018410817108272783
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.1363026897225125
  stderr: 0.0007863065714178729
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 3.502385456048273
  stderr: 0.023348594247954
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2665325376652458
  stderr: 0.0008769607768597023
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 1.8154687514256689
  stderr: 0.013907661725500786
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.39188609896444
  stderr: 0.0012641551340101891
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 1.3358798985669371
  stderr: 0.010277498415486561
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.4785854214134246
  stderr: 0.0018140719808318881
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 1.1529301680801687
  stderr: 0.008143159723388454
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.5426292033899729
  stderr: 0.0019795581079579037
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.040129737435943
  stderr: 0.006626228034545903
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.5944671175581424
  stderr: 0.0019388249750629742
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 0.9656183194920556
  stderr: 0.005600844358301715
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.6413110359440858
  stderr: 0.002184884388824285
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 0.9117003152188642
  stderr: 0.005843264988340553
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.6769625154548949
  stderr: 0.002747179821277756
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 0.8645203823677159
  stderr: 0.004285490473622377
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.7074063502033333
  stderr: 0.0024766485949284938
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 0.8309306758257714
  stderr: 0.004810206264426938
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.7286766026790511
  stderr: 0.0021672490480595667
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 0.8057203106334551
  stderr: 0.004513687858996004
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.7440590548386065
  stderr: 0.0032891718913714914
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 0.7911133147824071
  stderr: 0.004401277770351482
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.7582522814004903
  stderr: 0.0027295397583502108
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 0.7775545309475247
  stderr: 0.002929542768551646
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7679453958573231
  stderr: 0.002243107567671604
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 0.766080606323073
  stderr: 0.0036721935325959394
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7814125956105056
  stderr: 0.0030363258733621303
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 0.7532759181403558
  stderr: 0.004128018863596026
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7865833510467309
  stderr: 0.0030130543144599614
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 0.7490709070877354
  stderr: 0.004872508385044151
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7902903492802726
  stderr: 0.003830229533380133
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.7436482144822496
  stderr: 0.004941125828550445
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7894321267532125
  stderr: 0.0030373243996946087
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.7454732953597137
  stderr: 0.0028245616331730415
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7879983356240973
  stderr: 0.0027689145582074546
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.7450974819355729
  stderr: 0.0029694299437302758
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.7838215606819939
  stderr: 0.0026429490386019445
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.7474117341677098
  stderr: 0.0027817497346762318
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.7825033689146966
  stderr: 0.002906333467887173
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.7487099870757704
  stderr: 0.0045629248473561534
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.7639976624607461
  stderr: 0.003311399776295972
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.762708523928089
  stderr: 0.005762604726641225
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.7483797182404804
  stderr: 0.002793476687221485
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7796186770700371
  stderr: 0.004983000131493584
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.7275464345606214
  stderr: 0.003604988348679601
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.7999330230315886
  stderr: 0.005117963926918295
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.7044897552796081
  stderr: 0.0021721137551770032
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.826486580563669
  stderr: 0.003503013939528789
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.6774530666983654
  stderr: 0.0021609304979077126
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.8580807124709628
  stderr: 0.003987721028039482
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.6410555016561148
  stderr: 0.002345009641730563
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.8970098943120562
  stderr: 0.00400704530480549
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.5936948460051507
  stderr: 0.0029323730985434913
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.9566536777797638
  stderr: 0.00640512168318488
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.53868024804988
  stderr: 0.002523665054650016
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 1.0404999833272723
  stderr: 0.006568771522098501
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.474010547203283
  stderr: 0.0014477719634547414
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 1.141282386106539
  stderr: 0.0074828851617796755
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.38974695117929786
  stderr: 0.0016593317215193933
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 1.3157814947910837
  stderr: 0.00877871806690296
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.2673090041488803
  stderr: 0.0015510128793232542
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 1.777525264060267
  stderr: 0.014862773981102136
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.13681907367325005
  stderr: 0.0007170910240369174
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 3.423651687451464
  stderr: 0.04002520630733854
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9237805783981087
  stderr: 0.0019877392720745258
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.9130504308781423
  stderr: 0.0023605669508940568
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9264630183011265
  stderr: 0.0020050616537058523
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -0.6121045574359714
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: -0.5714514486650818
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: 0.17689429611960877
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: 1.039628236055045
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.0019484711099724
  stderr: 0.0036483596278472394
- name: wall_power.a.maxwell.ratio_1
  value: 3.9509984594935648
  stderr: 0.011301616516038244
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 3.0026295830536127
  stderr: 0.00843571182086999
- name: wall_power.b.maxwell.ratio_1
  value: 1.3686140833754963
  stderr: 0.00861456101322585
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9853342884141867
  stderr: 0.0034440694521788323
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.017458169372743693
  stderr: 0.0021635553193126637
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.06155371001607801
  stderr: 0.003911393480894078
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 0.2836249735098594
  stderr: 0.039705618532231056
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.06155371001607801
  stderr: 0.003911393480894078
- name: wall_density_ratio.maxwell.ratio_1
  value: 1.3210685528867598
  stderr: 0.006646135582740454
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.8619197587406233
  stderr: 0.004552364648888164
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.01939792184523126
  stderr: 0.0026860332540464323
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8230283998072627
  stderr: 0.0014107586734906801
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8436927908354157
  stderr: 0.0027515070493280636
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.8243184980352743
  stderr: 0.00143308957414884
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: -0.9993412437832269
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: -0.40304499578966324
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: -0.3472942200603241
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: 0.5079277197336689
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 2.999616939612426
  stderr: 0.0030499048806542834
- name: wall_power.a.maxwell.ratio_5
  value: 0.48611784871478714
  stderr: 0.0313012740537236
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 2.996270613108535
  stderr: 0.007103256166951259
- name: wall_power.b.maxwell.ratio_5
  value: 15.91684212229838
  stderr: 0.05827895807449578
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.38651898801893747
  stderr: 0.001419173296500305
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: 0.03126282055604879
  stderr: 0.0025812397337449298
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.43650941178832525
  stderr: 0.002026052805269022
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: 0.07162003776268847
  stderr: 0.005853969259135604
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.4365094117883253
  stderr: 0.0020260528052690363
- name: wall_density_ratio.maxwell.ratio_5
  value: 2.1803573693448857
  stderr: 0.01353865127530616
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.7929282101494683
  stderr: 0.003027380721391884
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.003776815509649034
  stderr: 0.002148747437351327
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.7557176146960596
  stderr: 0.0012771229640485995
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.7876489739855803
  stderr: 0.0024918196316518937
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.7551681022360838
  stderr: 0.001260754906719025
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: -0.8685916234004941
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: 0.29802050515860823
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: -0.38573401827146103
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: -1.369969631071573
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 3.002661709286408
  stderr: 0.0039346383664339065
- name: wall_power.a.maxwell.ratio_25
  value: -63.30740703075726
  stderr: 0.2942879431979741
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 3.0060186644068665
  stderr: 0.009149675878725165
- name: wall_power.b.maxwell.ratio_25
  value: 192.20381062479424
  stderr: 0.8000781370855978
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.1603145955160124
  stderr: 0.0005451509492463312
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.05362583676072863
  stderr: 0.002196852560441385
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.5954030191800472
  stderr: 0.0013429669105719153
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.09006645084631729
  stderr: 0.0036322066862880713
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.5954030191800471
  stderr: 0.0013429669105719743
- name: wall_density_ratio.maxwell.ratio_25
  value: 3.438749957951649
  stderr: 0.01760898690119819
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.723478720029038
  stderr: 0.0027898213323253036
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.0038320692684259416
  stderr: 0.0018010307383669413
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.10075217859084595
  stderr: 0.0024374879381397047
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.06731078511120314
  stderr: 0.0019029669203981091
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.982368225194432
  stderr: 0.005449185458435569
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 1.3403354638578036
  stderr: 0.013281915953102378
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9851169613923589
  stderr: 0.00426755349664776
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 1.3126525588083948
  stderr: 0.012143022234401129
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9829613662537846
  stderr: 0.003860518948927265
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 1.2505428291621556
  stderr: 0.010139976873144699
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9775852734943982
  stderr: 0.0042212831126807624
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 1.2007902133197357
  stderr: 0.011147165059954913
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9671291587162831
  stderr: 0.0042608750815678565
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 1.1566505726235763
  stderr: 0.011023871546923254
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9583273661000451
  stderr: 0.003608237240521503
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.1105074170272786
  stderr: 0.009645040808761003
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.959856785590747
  stderr: 0.00334397402347478
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.0588324782707388
  stderr: 0.00808516996750313
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9505857118827186
  stderr: 0.0036553268993611827
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.0140225266327894
  stderr: 0.007823970309894655
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9453691155432916
  stderr: 0.0028489124077420904
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 0.9793172715873938
  stderr: 0.007548501649239861
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9360036503370445
  stderr: 0.0030772379169348783
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 0.95288056006251
  stderr: 0.006773723812492119
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9234808609502327
  stderr: 0.0033735241891145024
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 0.9318093280331176
  stderr: 0.007970950083414242
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9251737757902546
  stderr: 0.0038160727943975835
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 0.9086154966145963
  stderr: 0.005636896472314864
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9212560187949954
  stderr: 0.003562065897801618
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 0.8931676511610658
  stderr: 0.006167139628004522
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9141208083617697
  stderr: 0.0033654198233522207
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 0.8795309451734058
  stderr: 0.0039917318790108035
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.913323776227089
  stderr: 0.003863077655717228
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 0.8647348844715308
  stderr: 0.004687634413558403
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9099953645621864
  stderr: 0.003629592094941014
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 0.862248757930742
  stderr: 0.0048670665329638265
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9120463037874912
  stderr: 0.002357021813485651
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 0.8615908863237074
  stderr: 0.004668605926654115
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9168362789358023
  stderr: 0.0032331384175463547
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 0.8623598752221968
  stderr: 0.00459476345106024
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9151709546992379
  stderr: 0.003691682045443423
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 0.8791824641645385
  stderr: 0.004373988183893193
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9176624443253224
  stderr: 0.004023293891476403
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 0.8863501409510738
  stderr: 0.0034723282671590174
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9252020630498087
  stderr: 0.0035929506559827778
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9032320840077717
  stderr: 0.0046082017658766565
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9298934103605688
  stderr: 0.0033750929928098744
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9238420471126121
  stderr: 0.006415014636097953
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9371906655035581
  stderr: 0.003890737622842938
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.9547384451090961
  stderr: 0.00802435431620645
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9377637631410848
  stderr: 0.004211108094109726
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.9796174377706677
  stderr: 0.008179558075747134
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9491379713030982
  stderr: 0.005233222450008817
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 1.011694768481074
  stderr: 0.008368611717451822
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9518574559186257
  stderr: 0.005023237032894797
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 1.0563976109856803
  stderr: 0.008770232708685145
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9584202132594873
  stderr: 0.0041116385361186
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 1.097299635013399
  stderr: 0.007209902259698158
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9638962471181454
  stderr: 0.004663547674640121
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 1.1500902014468712
  stderr: 0.008865148002451353
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.9730385606760866
  stderr: 0.004583344921311244
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 1.1921269473395397
  stderr: 0.009909482427246746
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.9788384989691068
  stderr: 0.004139817138994199
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 1.2478991913808637
  stderr: 0.010001753689038433
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.984619916815326
  stderr: 0.004964047608623851
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 1.290810504461219
  stderr: 0.01299965286761588
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.9880347941019909
  stderr: 0.005548911789003983
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 1.3020376944934204
  stderr: 0.012395923656371042
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.3875206753400757
  stderr: 0.002029759317126997
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 2.1703210537855324
  stderr: 0.02485455869593045
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.45589597786089847
  stderr: 0.001587894681199035
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 1.7806196332843216
  stderr: 0.015979510898410244
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.5485588375532524
  stderr: 0.0016517343577159825
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 1.457599617559222
  stderr: 0.012095822009573983
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.6154345540026558
  stderr: 0.001826414323478745
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 1.289906935587744
  stderr: 0.008699429254589587
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.6634012433633611
  stderr: 0.0016629813674859536
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 1.1765881592978091
  stderr: 0.007020207049347801
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.7012016876647895
  stderr: 0.002382716849829423
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 1.0984700291367737
  stderr: 0.005972904958797618
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.738590906938179
  stderr: 0.0028418168964011743
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.0284432849930576
  stderr: 0.007321116346904664
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.7711203017887688
  stderr: 0.003647434494490605
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 0.9641227363218403
  stderr: 0.004928596323806516
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7873531471122575
  stderr: 0.002973094697484533
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 0.9277080259990146
  stderr: 0.004802030296128263
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.8010226089657255
  stderr: 0.003014122027069615
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 0.8979963499332108
  stderr: 0.006212287407300102
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.8157873591469729
  stderr: 0.0030474952258929505
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 0.8671855660783249
  stderr: 0.0073291992032408935
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.8221070877293128
  stderr: 0.0025253121695693243
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 0.8473144966913242
  stderr: 0.0063895483294431725
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.832809312477384
  stderr: 0.0030736893652726885
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 0.823318250335309
  stderr: 0.003780476198877105
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8369239955741103
  stderr: 0.002430125513762011
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 0.8123708576138304
  stderr: 0.0042179361546125105
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8475366199617329
  stderr: 0.0024037652095898316
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 0.797078420585737
  stderr: 0.003724369509646781
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8479735957976147
  stderr: 0.0034410461854432234
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 0.7905462392642219
  stderr: 0.0033583010841951554
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8418024782346762
  stderr: 0.0036927731299220144
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 0.7953171997817201
  stderr: 0.0045111332296360425
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8374584693476387
  stderr: 0.003488259465864684
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 0.8030950269700081
  stderr: 0.003803692603075159
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8332931970251423
  stderr: 0.0024143538458443027
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.810196719609023
  stderr: 0.004504481022866861
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8314808122639988
  stderr: 0.002690493254940046
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.8160413551150202
  stderr: 0.004460276948223029
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.826390494432435
  stderr: 0.0028675743299022456
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8300778203666525
  stderr: 0.005003974858046369
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8158591064152689
  stderr: 0.00339502293130161
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8504538883879337
  stderr: 0.004182637036860731
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8033276016491769
  stderr: 0.0026199321562146495
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8790139069414438
  stderr: 0.0040342443788375214
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.7873285107827577
  stderr: 0.0026305642670051217
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.9135716888835257
  stderr: 0.005181171099670551
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.7669988432119007
  stderr: 0.0030367661916017715
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.9559958024609294
  stderr: 0.004433489573843319
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.7403022115859971
  stderr: 0.002170856342341193
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 1.0136878143573962
  stderr: 0.006866473460039258
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.70532500657074
  stderr: 0.0030229004897333964
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 1.084461941998817
  stderr: 0.009105303083197522
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.6655779080737297
  stderr: 0.0025205194298791533
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 1.1661181717362787
  stderr: 0.010258928283433732
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.6164378909152227
  stderr: 0.003268848788838737
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 1.2768982988463538
  stderr: 0.01132628057913669
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.5491188502268629
  stderr: 0.0026282757159742346
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 1.4504320127536203
  stderr: 0.013853053131148851
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.4568310241187978
  stderr: 0.002453409665619891
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 1.7795407563726753
  stderr: 0.020320795338546215
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.38544983910119823
  stderr: 0.0018223906918891663
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 2.1904235199510906
  stderr: 0.02359719251499559
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.1600434224724328
  stderr: 0.0005589967399116035
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 3.4551638474063697
  stderr: 0.02554058495432831
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.2479378511100642
  stderr: 0.001077146267897849
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 2.0536921582199805
  stderr: 0.014101293504289139
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.3608889990486052
  stderr: 0.001323826739649584
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 1.4647220513777075
  stderr: 0.007983017277840216
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.4397136480920307
  stderr: 0.0020941200375528125
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 1.2488047267612425
  stderr: 0.007618369994017564
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.5094484228931392
  stderr: 0.0025410045063405107
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 1.1076532128972232
  stderr: 0.007247852545417761
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.5702353259164681
  stderr: 0.00350292934618422
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.0037387023339228
  stderr: 0.006190952211893945
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.6196200189646618
  stderr: 0.0037451571826722357
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 0.9377685816948818
  stderr: 0.0058442056251857616
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.6603596306882076
  stderr: 0.0030735572901063263
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 0.8874968964931125
  stderr: 0.0052156689419861485
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.693277661300457
  stderr: 0.0033260266331629367
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 0.8463370801609253
  stderr: 0.0051670099517853755
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.7217062451692138
  stderr: 0.002840032093515146
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 0.8113125367205786
  stderr: 0.0030200554804195147
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.7416639471296962
  stderr: 0.0021872326787730242
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 0.7872736910977497
  stderr: 0.0032191815413831516
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.7641295827339175
  stderr: 0.003433543686620131
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 0.7617679564228746
  stderr: 0.004202849993336236
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.7748093042998634
  stderr: 0.002713561386683138
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 0.7462915509252463
  stderr: 0.0049685371177597215
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7830699334584508
  stderr: 0.002821422390376611
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 0.7344950733243858
  stderr: 0.004307464735269272
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7845106777775657
  stderr: 0.0025768506802378416
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 0.7309672338707527
  stderr: 0.003631725265333483
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7890876355587976
  stderr: 0.0017416848815882294
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.7217048880697988
  stderr: 0.003631542021651174
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.79020990503582
  stderr: 0.0035922985618330482
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.7252568471080076
  stderr: 0.0029520421564026857
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7867876775701379
  stderr: 0.00407475734733598
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.7299381079324024
  stderr: 0.003328385328983463
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7812567062220861
  stderr: 0.0035370905117489554
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.738017869172677
  stderr: 0.003549642940277456
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.7705124246886689
  stderr: 0.003251155643515182
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.7441276932910746
  stderr: 0.0036175092061960902
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.7567552756699071
  stderr: 0.002733771819498905
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.7653377282769418
  stderr: 0.0038137871649391174
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.7407093288945664
  stderr: 0.0030297085644962873
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7782360925701264
  stderr: 0.003729997704520116
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.7202338353099302
  stderr: 0.0033548556495888336
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.8022038757842681
  stderr: 0.005709862888349472
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.6927616943178744
  stderr: 0.002856119412033501
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.8346651416300375
  stderr: 0.005013116839355584
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.6602558926601778
  stderr: 0.002942470028460164
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.87350572077334
  stderr: 0.0052083815455663115
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.618724001927867
  stderr: 0.0025454403686003386
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.926461927301286
  stderr: 0.005986655358681096
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.5695045476491173
  stderr: 0.0024645567347294697
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 1.0004422237578836
  stderr: 0.006003795665814772
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.5106063882393397
  stderr: 0.0019144756423055548
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 1.1051933079742542
  stderr: 0.0070059109709143174
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.44447896173834883
  stderr: 0.001903440932118469
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 1.2272479223577852
  stderr: 0.009056750486118597
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.3585970239374466
  stderr: 0.0016541565166729418
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 1.4648628990168322
  stderr: 0.01053888153107576
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.2468989275054409
  stderr: 0.0009875179563801938
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 2.0413830890103917
  stderr: 0.014826006364790086
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.16058332993124116
  stderr: 0.0009433921276022461
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 3.422460987851939
  stderr: 0.032551085438853655
