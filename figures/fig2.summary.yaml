target: fig2
quality: paper
seed: 2007103202
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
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
  value: 0.9179086709998823
  stderr: 0.0016008432567987839
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.8774185828772163
  stderr: 0.0024644156009712022
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9641694856696792
  stderr: 0.0022598331883437813
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: 0.08531632110571055
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: -0.5723818987519514
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: 2.445072142553827
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: 0.9284733537690995
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 2.003013985090545
  stderr: 0.0032518976944886685
- name: wall_power.a.gaussian.ratio_1
  value: 1.6494231882299921
  stderr: 0.005884645634350899
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 1.9975854314331734
  stderr: 0.005931690667272305
- name: wall_power.b.gaussian.ratio_1
  value: 0.3423761731087009
  stderr: 0.0023060822156886515
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9339568802439849
  stderr: 0.008039879429611402
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.050835442535012154
  stderr: 0.002875138027120388
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.016048209244102662
  stderr: 0.008194474773395575
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 3.1676707202514187
  stderr: 1.7141727350460458
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.016048209244102662
  stderr: 0.008194474773395575
- name: wall_density_ratio.gaussian.ratio_1
  value: 2.3113221597234253
  stderr: 0.015087760480099358
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.6596505483392794
  stderr: 0.00560642228235102
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8723770419230222
  stderr: 0.0015736981146936592
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8564138103752992
  stderr: 0.0018044006490071604
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.9019078756480784
  stderr: 0.0016508880183961525
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: 0.06044067932912794
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: -0.7141980870700385
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: -1.627177021264532
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: -0.03236835313161409
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 1.9985537724162519
  stderr: 0.0030906926353784694
- name: wall_power.a.gaussian.ratio_5
  value: 1.368159953940691
  stderr: 0.01214383441450722
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 1.9905786725142176
  stderr: 0.009801805566887029
- name: wall_power.b.gaussian.ratio_5
  value: 3.350580201010203
  stderr: 0.02595664070329272
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.32687578811803397
  stderr: 0.002143257253189613
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: -0.012892767902803803
  stderr: 0.002354441891521008
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.5455012538049883
  stderr: 0.002992752061007419
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: -0.02363471726760293
  stderr: 0.004265571093479572
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.5455012538049882
  stderr: 0.0029927520610072795
- name: wall_density_ratio.gaussian.ratio_5
  value: 3.8745246579222035
  stderr: 0.028966562693728357
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.6520865159273722
  stderr: 0.0040249753019904275
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.8200086814408757
  stderr: 0.0015758868694849789
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.8236000638425054
  stderr: 0.0018904305658725684
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.8316097326967037
  stderr: 0.0017046463543910772
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: -0.9742679312121675
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: 0.2159704607202388
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: -0.35924728043049037
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: 0.16593819565061424
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 2.0006018253472497
  stderr: 0.0028042497617967186
- name: wall_power.a.gaussian.ratio_25
  value: -8.606596355178667
  stderr: 0.10334305349896808
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 1.997505649172923
  stderr: 0.007241951496542669
- name: wall_power.b.gaussian.ratio_25
  value: 42.159764758075674
  stderr: 0.40447167111153953
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.12284311511205394
  stderr: 0.0005920120295486935
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.012685157591646679
  stderr: 0.0016566178285393944
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6971655663288218
  stderr: 0.001500554972501752
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.018195330068358048
  stderr: 0.002387797428581013
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6971655663288217
  stderr: 0.0015005549725017782
- name: wall_density_ratio.gaussian.ratio_25
  value: 5.503781218443865
  stderr: 0.043945211935898655
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.6662595383889681
  stderr: 0.004226029139163035
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.045531629076860036
  stderr: 0.002244821794492497
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.05236836048214655
  stderr: 0.0022270934380051377
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9298683666941787
  stderr: 0.009428358811129644
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 2.3500919090064563
  stderr: 0.03263637125951728
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9231864125542205
  stderr: 0.005886431637599483
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 2.303913955292456
  stderr: 0.03478054699339323
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9264614262583715
  stderr: 0.004816042165193077
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 2.197892743522566
  stderr: 0.03491424179190628
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9280826136631336
  stderr: 0.0057684616279699745
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 2.1193879149150674
  stderr: 0.03811568808504668
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9268213069693803
  stderr: 0.004925051021740228
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 2.054892124151319
  stderr: 0.035811785569605945
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9334901586732899
  stderr: 0.006458577626154714
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.953145073869477
  stderr: 0.0290719626392517
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9299783479635199
  stderr: 0.0046775441698777235
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.8932988057355615
  stderr: 0.02459039744546417
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9300294510579725
  stderr: 0.004543869765451274
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.812772759566881
  stderr: 0.027792085959142336
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9281112942898415
  stderr: 0.0045692385909191745
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 1.7414066907160508
  stderr: 0.02959527711987837
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9330641003708694
  stderr: 0.00497086518818541
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 1.6640640366309918
  stderr: 0.02513708686899802
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9441218854216653
  stderr: 0.004091249830292393
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 1.582070161495717
  stderr: 0.02492585680798501
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9458370157375355
  stderr: 0.0032696786795555896
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 1.5193258147307531
  stderr: 0.024842448613044566
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9465677080450399
  stderr: 0.0042414542045284154
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 1.4463305828718271
  stderr: 0.02394124071873816
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.944100920051249
  stderr: 0.004986722899972663
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 1.3766776655748862
  stderr: 0.021383458910173053
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.9478681537978833
  stderr: 0.005027119592700079
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 1.3003903760782076
  stderr: 0.017303370883618344
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9582417059906218
  stderr: 0.005287900312075097
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 1.230279336450093
  stderr: 0.014934913785073998
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9520090972399121
  stderr: 0.005354699297658038
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 1.1700074147354416
  stderr: 0.01544841461306568
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9483824836674248
  stderr: 0.005197619009906007
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 1.1088193784130802
  stderr: 0.011477611170913426
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9443856007317641
  stderr: 0.0048579316654419795
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 1.0547469642557608
  stderr: 0.010258971147594326
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9413252954230781
  stderr: 0.003793972522831665
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 1.0039457415911337
  stderr: 0.010041012284120842
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9407004545238696
  stderr: 0.0038517210758295
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9527585424938593
  stderr: 0.009172370325873667
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9408553237423726
  stderr: 0.004131975395179341
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.898294837298819
  stderr: 0.008192452414918037
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9306874195682922
  stderr: 0.004045041110920408
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.8593943273540564
  stderr: 0.007826025378404327
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9219108072465734
  stderr: 0.0024270097108405847
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.8246938421717922
  stderr: 0.00802941024669393
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9137709451783023
  stderr: 0.002548876512654066
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.7921926690194289
  stderr: 0.007505973172733012
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9028925148755571
  stderr: 0.003559417674620523
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 0.762354546741491
  stderr: 0.006635089878202624
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9020999031539976
  stderr: 0.003407180036502348
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 0.7316501019621942
  stderr: 0.007085660246854318
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.8962956363979967
  stderr: 0.00435749103391868
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 0.7047192753650616
  stderr: 0.007250509133598268
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.8898643485183273
  stderr: 0.0032715367322456675
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 0.6854587323119683
  stderr: 0.006464512985222112
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.8782275699950619
  stderr: 0.002952538693773251
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 0.6742360226472053
  stderr: 0.006020719846282509
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.8801270253625225
  stderr: 0.003135742148985089
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 0.65815209465545
  stderr: 0.005444023630364682
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.8769076768862208
  stderr: 0.0030316393289900765
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 0.6592970989733119
  stderr: 0.006083150679277794
- name: gamma_z.gaussian.ratio_1.bin_32
  value: 0.8736117843222287
  stderr: 0.0030029471282910784
- name: density_ratio_z.gaussian.ratio_1.bin_32
  value: 0.6600036689539343
  stderr: 0.005832848093079955
- name: gamma_z.gaussian.ratio_1.bin_33
  value: 0.8790278449378933
  stderr: 0.00356595958662588
- name: density_ratio_z.gaussian.ratio_1.bin_33
  value: 0.6631721661727824
  stderr: 0.004604625235625648
- name: gamma_z.gaussian.ratio_1.bin_34
  value: 0.8812339734520154
  stderr: 0.003785813499103848
- name: density_ratio_z.gaussian.ratio_1.bin_34
  value: 0.6711090995594926
  stderr: 0.004510064191310113
- name: gamma_z.gaussian.ratio_1.bin_35
  value: 0.8866094084492713
  stderr: 0.004062395712502488
- name: density_ratio_z.gaussian.ratio_1.bin_35
  value: 0.6813777318006095
  stderr: 0.004742966722941403
- name: gamma_z.gaussian.ratio_1.bin_36
  value: 0.8926700502768362
  stderr: 0.0029222858628106
- name: density_ratio_z.gaussian.ratio_1.bin_36
  value: 0.7006471040252824
  stderr: 0.005745272247387168
- name: gamma_z.gaussian.ratio_1.bin_37
  value: 0.898623914790812
  stderr: 0.0035907702745573604
- name: density_ratio_z.gaussian.ratio_1.bin_37
  value: 0.7226968703007911
  stderr: 0.006388175598588406
- name: gamma_z.gaussian.ratio_1.bin_38
  value: 0.9095447908690892
  stderr: 0.0023770104233084874
- name: density_ratio_z.gaussian.ratio_1.bin_38
  value: 0.7408298011730362
  stderr: 0.007350765699881826
- name: gamma_z.gaussian.ratio_1.bin_39
  value: 0.918347808251891
  stderr: 0.0033722687561742876
- name: density_ratio_z.gaussian.ratio_1.bin_39
  value: 0.7732883258975574
  stderr: 0.007162814822851591
- name: gamma_z.gaussian.ratio_1.bin_40
  value: 0.9303584835457784
  stderr: 0.0029590010792412288
- name: density_ratio_z.gaussian.ratio_1.bin_40
  value: 0.8071514890067759
  stderr: 0.008232706637167802
- name: gamma_z.gaussian.ratio_1.bin_41
  value: 0.9354151369380704
  stderr: 0.003917652321027878
- name: density_ratio_z.gaussian.ratio_1.bin_41
  value: 0.8454979073806237
  stderr: 0.010182848201991843
- name: gamma_z.gaussian.ratio_1.bin_42
  value: 0.9377596509462023
  stderr: 0.0040503213015054915
- name: density_ratio_z.gaussian.ratio_1.bin_42
  value: 0.8886831939096095
  stderr: 0.00873787620395059
- name: gamma_z.gaussian.ratio_1.bin_43
  value: 0.9465949659699688
  stderr: 0.004651288595157667
- name: density_ratio_z.gaussian.ratio_1.bin_43
  value: 0.9329250809604107
  stderr: 0.009546168762413496
- name: gamma_z.gaussian.ratio_1.bin_44
  value: 0.9530167646687495
  stderr: 0.004297851747584882
- name: density_ratio_z.gaussian.ratio_1.bin_44
  value: 0.979458166024953
  stderr: 0.011943532511131836
- name: gamma_z.gaussian.ratio_1.bin_45
  value: 0.9509628431175564
  stderr: 0.004724320597947475
- name: density_ratio_z.gaussian.ratio_1.bin_45
  value: 1.039767489562426
  stderr: 0.015427398080568418
- name: gamma_z.gaussian.ratio_1.bin_46
  value: 0.9572434528637512
  stderr: 0.005474054952662871
- name: density_ratio_z.gaussian.ratio_1.bin_46
  value: 1.0862449667172849
  stderr: 0.016231025820237444
- name: gamma_z.gaussian.ratio_1.bin_47
  value: 0.9616144960848547
  stderr: 0.004462469189387416
- name: density_ratio_z.gaussian.ratio_1.bin_47
  value: 1.140322917187726
  stderr: 0.016661826379067428
- name: gamma_z.gaussian.ratio_1.bin_48
  value: 0.9528316720331975
  stderr: 0.0036294565436059455
- name: density_ratio_z.gaussian.ratio_1.bin_48
  value: 1.2030470765757781
  stderr: 0.019247440247666316
- name: gamma_z.gaussian.ratio_1.bin_49
  value: 0.950456351432507
  stderr: 0.004011254832274119
- name: density_ratio_z.gaussian.ratio_1.bin_49
  value: 1.2693330708302741
  stderr: 0.01871416664937091
- name: gamma_z.gaussian.ratio_1.bin_50
  value: 0.9522151587142778
  stderr: 0.004088977734689205
- name: density_ratio_z.gaussian.ratio_1.bin_50
  value: 1.330495807844508
  stderr: 0.018079503502180707
- name: gamma_z.gaussian.ratio_1.bin_51
  value: 0.9485111017721686
  stderr: 0.003948750660472628
- name: density_ratio_z.gaussian.ratio_1.bin_51
  value: 1.4040506852599048
  stderr: 0.01832747359127013
- name: gamma_z.gaussian.ratio_1.bin_52
  value: 0.9447302228252947
  stderr: 0.004163995518878335
- name: density_ratio_z.gaussian.ratio_1.bin_52
  value: 1.4842231382412225
  stderr: 0.020535323504521967
- name: gamma_z.gaussian.ratio_1.bin_53
  value: 0.943536809229276
  stderr: 0.00566553684483009
- name: density_ratio_z.gaussian.ratio_1.bin_53
  value: 1.5528149185564208
  stderr: 0.021992625886168148
- name: gamma_z.gaussian.ratio_1.bin_54
  value: 0.9503002639038972
  stderr: 0.005244188673392567
- name: density_ratio_z.gaussian.ratio_1.bin_54
  value: 1.6074658361336451
  stderr: 0.027262540797378106
- name: gamma_z.gaussian.ratio_1.bin_55
  value: 0.9470828126041795
  stderr: 0.004304392481273231
- name: density_ratio_z.gaussian.ratio_1.bin_55
  value: 1.686192156584048
  stderr: 0.029298249682330777
- name: gamma_z.gaussian.ratio_1.bin_56
  value: 0.9429550257472454
  stderr: 0.003151215018075204
- name: density_ratio_z.gaussian.ratio_1.bin_56
  value: 1.7540242825648986
  stderr: 0.02932771159344358
- name: gamma_z.gaussian.ratio_1.bin_57
  value: 0.9349001975266322
  stderr: 0.004933654021592684
- name: density_ratio_z.gaussian.ratio_1.bin_57
  value: 1.826340391900347
  stderr: 0.03352871899316207
- name: gamma_z.gaussian.ratio_1.bin_58
  value: 0.9317494943897214
  stderr: 0.004455598913466219
- name: density_ratio_z.gaussian.ratio_1.bin_58
  value: 1.9005239714682827
  stderr: 0.041727265725652385
- name: gamma_z.gaussian.ratio_1.bin_59
  value: 0.9400345953088661
  stderr: 0.004991709994919249
- name: density_ratio_z.gaussian.ratio_1.bin_59
  value: 1.9724275420112432
  stderr: 0.04008523134168047
- name: gamma_z.gaussian.ratio_1.bin_60
  value: 0.9387554834001137
  stderr: 0.00626514106119223
- name: density_ratio_z.gaussian.ratio_1.bin_60
  value: 2.052274471684807
  stderr: 0.03656585546763294
- name: gamma_z.gaussian.ratio_1.bin_61
  value: 0.9408620505372718
  stderr: 0.006138406150662362
- name: density_ratio_z.gaussian.ratio_1.bin_61
  value: 2.128424009964928
  stderr: 0.03976797509127675
- name: gamma_z.gaussian.ratio_1.bin_62
  value: 0.9296947809160779
  stderr: 0.005895390498045804
- name: density_ratio_z.gaussian.ratio_1.bin_62
  value: 2.227917074019435
  stderr: 0.042819920762880666
- name: gamma_z.gaussian.ratio_1.bin_63
  value: 0.9366520184875635
  stderr: 0.010899879196738703
- name: density_ratio_z.gaussian.ratio_1.bin_63
  value: 2.273286867948063
  stderr: 0.04805790284605973
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.3288894212539193
  stderr: 0.0037740903655334762
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 3.8251465034322076
  stderr: 0.05292590022567773
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.41660669523049015
  stderr: 0.0034657492299875613
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 3.0488876769583566
  stderr: 0.03364364184188408
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.49890731954255574
  stderr: 0.004237759175370373
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 2.5821481804171205
  stderr: 0.029053802217760723
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.5502300022497543
  stderr: 0.004142788507666238
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 2.334763316275411
  stderr: 0.02239951314653556
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6021752464766661
  stderr: 0.004174055358315185
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 2.1314617375814002
  stderr: 0.020386028776912986
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.6404293098091115
  stderr: 0.004960446618100387
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.983067725177001
  stderr: 0.024998522104501878
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.6770736185540367
  stderr: 0.004052645518883829
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 1.8480461781355808
  stderr: 0.023001185508762307
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7098493660317936
  stderr: 0.004353075415179565
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 1.731084787525718
  stderr: 0.023850350999731287
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7336385554063873
  stderr: 0.005101545243628244
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 1.6425231064976467
  stderr: 0.023119557691628465
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.7579395944723489
  stderr: 0.0032007422823229583
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 1.544387647109799
  stderr: 0.02000515569962425
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.782302256165109
  stderr: 0.0034250191208081322
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 1.4513410250471903
  stderr: 0.019623589330303403
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8058278294241779
  stderr: 0.004608652540482792
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 1.3672302915158476
  stderr: 0.018978407947749777
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8216315093146278
  stderr: 0.0039008259801008556
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 1.2964203370032716
  stderr: 0.018348608636976616
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8317187868482235
  stderr: 0.004268906233027393
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 1.236940082598328
  stderr: 0.015104868981416834
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8468175932028101
  stderr: 0.004286439808267473
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 1.163966521492043
  stderr: 0.015053662804678666
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8577980706593229
  stderr: 0.004168349968814497
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 1.108827185935306
  stderr: 0.013673360738433083
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8703457116297334
  stderr: 0.004475808160238397
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 1.0477929154397005
  stderr: 0.010575996693688939
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8790875397236637
  stderr: 0.004639547023580539
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 0.9962202654751201
  stderr: 0.0115304906503241
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8809907967538899
  stderr: 0.004762249858619472
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.9518024822245303
  stderr: 0.008943034355835027
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8846159182440746
  stderr: 0.0037128510172084036
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.9066971019851381
  stderr: 0.008165972711329447
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8836808360400653
  stderr: 0.0038486446584223848
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8673085421483635
  stderr: 0.007952974197502837
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8794798206569263
  stderr: 0.003945102017662274
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8392429459512584
  stderr: 0.006596823288123436
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8742951086087978
  stderr: 0.004384457981962554
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8081731204135736
  stderr: 0.0070005898359392586
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.876231353653201
  stderr: 0.0033177219703500057
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.7761829877013866
  stderr: 0.006272233047536863
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.8695135932471512
  stderr: 0.003878898661604786
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.7512701274321191
  stderr: 0.0060339770087841525
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.8698870069073699
  stderr: 0.0026697247082864734
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.7274769585827009
  stderr: 0.003035269291759995
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.8678115655126122
  stderr: 0.0027458468938697782
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 0.7077930768079895
  stderr: 0.004233920684521786
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.8664073999216879
  stderr: 0.0031550316813736827
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 0.6901497305805862
  stderr: 0.0045081608359507815
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.8608449571430928
  stderr: 0.0035648901575110288
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 0.6794055859518974
  stderr: 0.003969043747757932
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.8577923946778137
  stderr: 0.003071973242715822
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 0.6692121015177546
  stderr: 0.0033793693224113026
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.8533221354426751
  stderr: 0.002362578046793195
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 0.6616704794220426
  stderr: 0.003658985903257537
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.8539488021120873
  stderr: 0.0030093092807500967
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 0.6559926926326947
  stderr: 0.0038161647808851837
- name: gamma_z.gaussian.ratio_5.bin_32
  value: 0.8614270869312486
  stderr: 0.0025441864312135544
- name: density_ratio_z.gaussian.ratio_5.bin_32
  value: 0.6481995476532881
  stderr: 0.004606925055581203
- name: gamma_z.gaussian.ratio_5.bin_33
  value: 0.8569572170151859
  stderr: 0.0030582915273606355
- name: density_ratio_z.gaussian.ratio_5.bin_33
  value: 0.656951523752752
  stderr: 0.005532085275969371
- name: gamma_z.gaussian.ratio_5.bin_34
  value: 0.861861742763457
  stderr: 0.0031610509210192837
- name: density_ratio_z.gaussian.ratio_5.bin_34
  value: 0.661168709898797
  stderr: 0.006145730202139878
- name: gamma_z.gaussian.ratio_5.bin_35
  value: 0.8653827921662101
  stderr: 0.002968797671654607
- name: density_ratio_z.gaussian.ratio_5.bin_35
  value: 0.6719033721877333
  stderr: 0.005470175847222975
- name: gamma_z.gaussian.ratio_5.bin_36
  value: 0.8725671005872749
  stderr: 0.0025766431935367
- name: density_ratio_z.gaussian.ratio_5.bin_36
  value: 0.6823070630702559
  stderr: 0.0059835747138111735
- name: gamma_z.gaussian.ratio_5.bin_37
  value: 0.8768057280092745
  stderr: 0.002245854160637635
- name: density_ratio_z.gaussian.ratio_5.bin_37
  value: 0.6994320269874682
  stderr: 0.006347934461217513
- name: gamma_z.gaussian.ratio_5.bin_38
  value: 0.8786841658630057
  stderr: 0.0022404460722330924
- name: density_ratio_z.gaussian.ratio_5.bin_38
  value: 0.7271966753843357
  stderr: 0.006807085426838702
- name: gamma_z.gaussian.ratio_5.bin_39
  value: 0.881676839245778
  stderr: 0.0027013698730310788
- name: density_ratio_z.gaussian.ratio_5.bin_39
  value: 0.7524023439717812
  stderr: 0.008719628288218914
- name: gamma_z.gaussian.ratio_5.bin_40
  value: 0.8813299541362943
  stderr: 0.002788511136526856
- name: density_ratio_z.gaussian.ratio_5.bin_40
  value: 0.7820347896214667
  stderr: 0.007309986028769139
- name: gamma_z.gaussian.ratio_5.bin_41
  value: 0.8833895348354536
  stderr: 0.0023877878608780903
- name: density_ratio_z.gaussian.ratio_5.bin_41
  value: 0.8135624821108961
  stderr: 0.008997358819822861
- name: gamma_z.gaussian.ratio_5.bin_42
  value: 0.8864456118614881
  stderr: 0.0027061892869444516
- name: density_ratio_z.gaussian.ratio_5.bin_42
  value: 0.8479002422770222
  stderr: 0.007804008039876749
- name: gamma_z.gaussian.ratio_5.bin_43
  value: 0.8832816717158996
  stderr: 0.003769190465598676
- name: density_ratio_z.gaussian.ratio_5.bin_43
  value: 0.8935034584951954
  stderr: 0.006755902590241861
- name: gamma_z.gaussian.ratio_5.bin_44
  value: 0.8818997674782765
  stderr: 0.004054214525282409
- name: density_ratio_z.gaussian.ratio_5.bin_44
  value: 0.9329236148267676
  stderr: 0.007367270773854532
- name: gamma_z.gaussian.ratio_5.bin_45
  value: 0.8778515237631083
  stderr: 0.0036206917520549076
- name: density_ratio_z.gaussian.ratio_5.bin_45
  value: 0.9814900417491984
  stderr: 0.006312385901685161
- name: gamma_z.gaussian.ratio_5.bin_46
  value: 0.873940956586181
  stderr: 0.004132350390240517
- name: density_ratio_z.gaussian.ratio_5.bin_46
  value: 1.0285760273836067
  stderr: 0.007923563889936314
- name: gamma_z.gaussian.ratio_5.bin_47
  value: 0.8643087083037317
  stderr: 0.003236654393381061
- name: density_ratio_z.gaussian.ratio_5.bin_47
  value: 1.0782455382260647
  stderr: 0.008636847790517951
- name: gamma_z.gaussian.ratio_5.bin_48
  value: 0.8528413249638793
  stderr: 0.0038607659106770584
- name: density_ratio_z.gaussian.ratio_5.bin_48
  value: 1.140523977753323
  stderr: 0.011968453077952511
- name: gamma_z.gaussian.ratio_5.bin_49
  value: 0.8480738397962045
  stderr: 0.004075421713905042
- name: density_ratio_z.gaussian.ratio_5.bin_49
  value: 1.1959367078187484
  stderr: 0.012141877245116393
- name: gamma_z.gaussian.ratio_5.bin_50
  value: 0.8286521156487175
  stderr: 0.003906717886237557
- name: density_ratio_z.gaussian.ratio_5.bin_50
  value: 1.2671607994734577
  stderr: 0.01438016113716583
- name: gamma_z.gaussian.ratio_5.bin_51
  value: 0.815227226094951
  stderr: 0.004129286132751632
- name: density_ratio_z.gaussian.ratio_5.bin_51
  value: 1.3471048062675262
  stderr: 0.01536239458072065
- name: gamma_z.gaussian.ratio_5.bin_52
  value: 0.796589529330255
  stderr: 0.004122010771853171
- name: density_ratio_z.gaussian.ratio_5.bin_52
  value: 1.420365332813231
  stderr: 0.0159877350079692
- name: gamma_z.gaussian.ratio_5.bin_53
  value: 0.7778112531461099
  stderr: 0.004171949562376364
- name: density_ratio_z.gaussian.ratio_5.bin_53
  value: 1.4953465804177422
  stderr: 0.017201252513947277
- name: gamma_z.gaussian.ratio_5.bin_54
  value: 0.7572785160993618
  stderr: 0.0033464886051895186
- name: density_ratio_z.gaussian.ratio_5.bin_54
  value: 1.5765437285419164
  stderr: 0.016025258809460746
- name: gamma_z.gaussian.ratio_5.bin_55
  value: 0.7345160657672563
  stderr: 0.003998490864621485
- name: density_ratio_z.gaussian.ratio_5.bin_55
  value: 1.674937925205936
  stderr: 0.017397406972666028
- name: gamma_z.gaussian.ratio_5.bin_56
  value: 0.7099722523267541
  stderr: 0.003753953373784336
- name: density_ratio_z.gaussian.ratio_5.bin_56
  value: 1.7828073067329762
  stderr: 0.02102829239476955
- name: gamma_z.gaussian.ratio_5.bin_57
  value: 0.6780933847727515
  stderr: 0.004991987412313145
- name: density_ratio_z.gaussian.ratio_5.bin_57
  value: 1.9114296532551134
  stderr: 0.02013447028255347
- name: gamma_z.gaussian.ratio_5.bin_58
  value: 0.6412868138405036
  stderr: 0.0036319168982225864
- name: density_ratio_z.gaussian.ratio_5.bin_58
  value: 2.0296976150700217
  stderr: 0.01816198679359004
- name: gamma_z.gaussian.ratio_5.bin_59
  value: 0.6033614789510711
  stderr: 0.0029917546809118184
- name: density_ratio_z.gaussian.ratio_5.bin_59
  value: 2.1889770644216053
  stderr: 0.018344634550430814
- name: gamma_z.gaussian.ratio_5.bin_60
  value: 0.5586136585343601
  stderr: 0.0036639903692954096
- name: density_ratio_z.gaussian.ratio_5.bin_60
  value: 2.378980685636462
  stderr: 0.02576064287760673
- name: gamma_z.gaussian.ratio_5.bin_61
  value: 0.5007363663145382
  stderr: 0.0025405797872662356
- name: density_ratio_z.gaussian.ratio_5.bin_61
  value: 2.655295421215226
  stderr: 0.027613322723782897
- name: gamma_z.gaussian.ratio_5.bin_62
  value: 0.4135455358308312
  stderr: 0.002885381704937266
- name: density_ratio_z.gaussian.ratio_5.bin_62
  value: 3.1459999890067123
  stderr: 0.03291005908146657
- name: gamma_z.gaussian.ratio_5.bin_63
  value: 0.32474588591946457
  stderr: 0.0027978405332734994
- name: density_ratio_z.gaussian.ratio_5.bin_63
  value: 3.9247725012946444
  stderr: 0.044568148123877015
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.12291990586303972
  stderr: 0.0007499535373949274
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 5.57927124535466
  stderr: 0.06227135337931504
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.21833012444838232
  stderr: 0.0012808916493775569
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 3.3974810849817287
  stderr: 0.03655989207035383
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.3101089541779442
  stderr: 0.002348663549552491
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 2.5530298010891226
  stderr: 0.027944509037983345
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.3791326595601414
  stderr: 0.0019324037823236896
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 2.173014874478549
  stderr: 0.02508406069234576
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.4375884557122446
  stderr: 0.002814505518521834
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.9315752926821452
  stderr: 0.022497052192344043
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.4864873094073234
  stderr: 0.002527195544246143
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 1.75329992756918
  stderr: 0.01707211949422637
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.531596786586792
  stderr: 0.0025419620197588153
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 1.624972522024021
  stderr: 0.015078700727946003
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.5723394126527263
  stderr: 0.002715364617701981
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 1.5069544289854202
  stderr: 0.013445102233580013
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.6090561657837056
  stderr: 0.00258121245137626
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 1.404038951341277
  stderr: 0.014066093821538964
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.643104541963452
  stderr: 0.0035391479347513053
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 1.309919639905976
  stderr: 0.012376777602820827
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.6707239822399697
  stderr: 0.002662688365730554
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 1.2482938036830955
  stderr: 0.01024413713576542
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.6988181119807739
  stderr: 0.0020419202224349117
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 1.1745822783941455
  stderr: 0.008773567975214724
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7241273239554483
  stderr: 0.0038196513570276877
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 1.1177846166919099
  stderr: 0.007673315150311351
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7437291778456518
  stderr: 0.0034191537296656294
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 1.0682979272287505
  stderr: 0.008797834584679311
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7614325009833891
  stderr: 0.003459602902466672
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 1.0154195334201492
  stderr: 0.008151192531788937
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7815465291814647
  stderr: 0.0029523662548620357
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.9693343986368732
  stderr: 0.00767013357495392
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7885373640671056
  stderr: 0.0033692187040013934
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.9336964867560444
  stderr: 0.007045700594769074
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.8007552806412445
  stderr: 0.0029353193800232906
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.8954657856354855
  stderr: 0.005592036477389177
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.8096997458407508
  stderr: 0.002702421481434136
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.8558034375292034
  stderr: 0.00531764623393075
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.8165135372023291
  stderr: 0.0026486599722528228
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.8270588390400394
  stderr: 0.004681436338985792
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.8209073356634369
  stderr: 0.0036050196463262856
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.8054281754616428
  stderr: 0.005250425252252707
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.8241147217541122
  stderr: 0.003454864205549143
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7822885013419251
  stderr: 0.005355962339147324
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.8315461239841342
  stderr: 0.0024657753680384542
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.7540324352399219
  stderr: 0.0052021687351438105
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.8355264572872261
  stderr: 0.003147538639367988
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.7312733211087578
  stderr: 0.0058222259969608805
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.833940989688737
  stderr: 0.003511187557634171
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.7168029773136514
  stderr: 0.006077700042897856
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.8354527513949767
  stderr: 0.003759818161506056
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.7020774150648987
  stderr: 0.004719057963687327
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.8285407973269426
  stderr: 0.002959010875266056
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.6874091219327187
  stderr: 0.006224493744752647
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.8245596241901934
  stderr: 0.003312187854804572
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 0.6812982748689802
  stderr: 0.0056581888742229134
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.822267964083741
  stderr: 0.0032759163102708336
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 0.6728683352754218
  stderr: 0.004091917132106229
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.8170448859144025
  stderr: 0.0035332215572756905
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 0.6732262287736585
  stderr: 0.005005598385624012
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.8195672706323097
  stderr: 0.0034006667154616466
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 0.6731439246874892
  stderr: 0.003671383378022393
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.8221125399012557
  stderr: 0.0029372069191022847
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 0.6684152022845558
  stderr: 0.004500985094511377
- name: gamma_z.gaussian.ratio_25.bin_32
  value: 0.8281481166823501
  stderr: 0.0021587274573063586
- name: density_ratio_z.gaussian.ratio_25.bin_32
  value: 0.6641117804507431
  stderr: 0.0044308039027579306
- name: gamma_z.gaussian.ratio_25.bin_33
  value: 0.8245723281541059
  stderr: 0.002466944356681762
- name: density_ratio_z.gaussian.ratio_25.bin_33
  value: 0.671287928622407
  stderr: 0.004371910521416942
- name: gamma_z.gaussian.ratio_25.bin_34
  value: 0.82497466082635
  stderr: 0.003512038367406492
- name: density_ratio_z.gaussian.ratio_25.bin_34
  value: 0.674813873325047
  stderr: 0.004533924186605681
- name: gamma_z.gaussian.ratio_25.bin_35
  value: 0.8271863244178171
  stderr: 0.0037386189276918547
- name: density_ratio_z.gaussian.ratio_25.bin_35
  value: 0.6802743035529719
  stderr: 0.005656153571028811
- name: gamma_z.gaussian.ratio_25.bin_36
  value: 0.8308084969653041
  stderr: 0.0027796706414548724
- name: density_ratio_z.gaussian.ratio_25.bin_36
  value: 0.6864418145816464
  stderr: 0.0053206996969683935
- name: gamma_z.gaussian.ratio_25.bin_37
  value: 0.828306088549361
  stderr: 0.0033685804601220654
- name: density_ratio_z.gaussian.ratio_25.bin_37
  value: 0.6997819170518934
  stderr: 0.003958114436689166
- name: gamma_z.gaussian.ratio_25.bin_38
  value: 0.8269824314411359
  stderr: 0.003969924111935659
- name: density_ratio_z.gaussian.ratio_25.bin_38
  value: 0.7120443034658964
  stderr: 0.004859141939557708
- name: gamma_z.gaussian.ratio_25.bin_39
  value: 0.8271548936182024
  stderr: 0.004168986416262162
- name: density_ratio_z.gaussian.ratio_25.bin_39
  value: 0.7228922529923452
  stderr: 0.0046505855845984595
- name: gamma_z.gaussian.ratio_25.bin_40
  value: 0.8306991687702383
  stderr: 0.0040986186982407595
- name: density_ratio_z.gaussian.ratio_25.bin_40
  value: 0.7357803662852337
  stderr: 0.005630870627903032
- name: gamma_z.gaussian.ratio_25.bin_41
  value: 0.8288184881703631
  stderr: 0.004966311403503437
- name: density_ratio_z.gaussian.ratio_25.bin_41
  value: 0.7588367243288409
  stderr: 0.006220821854119592
- name: gamma_z.gaussian.ratio_25.bin_42
  value: 0.8241518158509717
  stderr: 0.003928366155296599
- name: density_ratio_z.gaussian.ratio_25.bin_42
  value: 0.7809122020237556
  stderr: 0.008176062659256201
- name: gamma_z.gaussian.ratio_25.bin_43
  value: 0.817073074218313
  stderr: 0.004404398574350113
- name: density_ratio_z.gaussian.ratio_25.bin_43
  value: 0.809735099502272
  stderr: 0.007333555255002682
- name: gamma_z.gaussian.ratio_25.bin_44
  value: 0.807847924792288
  stderr: 0.0030733362454316462
- name: density_ratio_z.gaussian.ratio_25.bin_44
  value: 0.8432911342416473
  stderr: 0.006658926223566474
- name: gamma_z.gaussian.ratio_25.bin_45
  value: 0.8013382311376875
  stderr: 0.00261582502175573
- name: density_ratio_z.gaussian.ratio_25.bin_45
  value: 0.872987335427764
  stderr: 0.006249264491192873
- name: gamma_z.gaussian.ratio_25.bin_46
  value: 0.793037584423322
  stderr: 0.0029578290136489343
- name: density_ratio_z.gaussian.ratio_25.bin_46
  value: 0.9045934141926713
  stderr: 0.006908223857712897
- name: gamma_z.gaussian.ratio_25.bin_47
  value: 0.7880907885173163
  stderr: 0.0040368183080978556
- name: density_ratio_z.gaussian.ratio_25.bin_47
  value: 0.930660802579311
  stderr: 0.006790726286080765
- name: gamma_z.gaussian.ratio_25.bin_48
  value: 0.7694205039092176
  stderr: 0.004207490582504894
- name: density_ratio_z.gaussian.ratio_25.bin_48
  value: 0.9753970362131286
  stderr: 0.006949150384086019
- name: gamma_z.gaussian.ratio_25.bin_49
  value: 0.750279353463534
  stderr: 0.0043927596772412045
- name: density_ratio_z.gaussian.ratio_25.bin_49
  value: 1.0213825318580683
  stderr: 0.007932033663523047
- name: gamma_z.gaussian.ratio_25.bin_50
  value: 0.7317229485736096
  stderr: 0.0037023303574848267
- name: density_ratio_z.gaussian.ratio_25.bin_50
  value: 1.0718120611644832
  stderr: 0.00884027925214464
- name: gamma_z.gaussian.ratio_25.bin_51
  value: 0.7132947196607675
  stderr: 0.0031894324533041436
- name: density_ratio_z.gaussian.ratio_25.bin_51
  value: 1.1184428041449335
  stderr: 0.00860205002485789
- name: gamma_z.gaussian.ratio_25.bin_52
  value: 0.6904727766547343
  stderr: 0.004366871416551602
- name: density_ratio_z.gaussian.ratio_25.bin_52
  value: 1.1740402126525853
  stderr: 0.009351711113947959
- name: gamma_z.gaussian.ratio_25.bin_53
  value: 0.6638211866304878
  stderr: 0.00316687392796776
- name: density_ratio_z.gaussian.ratio_25.bin_53
  value: 1.246671777961557
  stderr: 0.012153902041851636
- name: gamma_z.gaussian.ratio_25.bin_54
  value: 0.6336276402337161
  stderr: 0.003867055117330506
- name: density_ratio_z.gaussian.ratio_25.bin_54
  value: 1.322513643388497
  stderr: 0.01233147946994702
- name: gamma_z.gaussian.ratio_25.bin_55
  value: 0.5972446558943841
  stderr: 0.00367755818077553
- name: density_ratio_z.gaussian.ratio_25.bin_55
  value: 1.4128067099704005
  stderr: 0.0147492224443358
- name: gamma_z.gaussian.ratio_25.bin_56
  value: 0.5632115921924532
  stderr: 0.002799608737851542
- name: density_ratio_z.gaussian.ratio_25.bin_56
  value: 1.5065499467537304
  stderr: 0.013835006816539147
- name: gamma_z.gaussian.ratio_25.bin_57
  value: 0.5188487297865532
  stderr: 0.0040350457396377565
- name: density_ratio_z.gaussian.ratio_25.bin_57
  value: 1.618161927262877
  stderr: 0.019736421150090562
- name: gamma_z.gaussian.ratio_25.bin_58
  value: 0.4774192565778838
  stderr: 0.0026504997542473535
- name: density_ratio_z.gaussian.ratio_25.bin_58
  value: 1.743798606743625
  stderr: 0.01887757286519737
- name: gamma_z.gaussian.ratio_25.bin_59
  value: 0.4257672565475195
  stderr: 0.0017125993127465463
- name: density_ratio_z.gaussian.ratio_25.bin_59
  value: 1.920762070305099
  stderr: 0.02019944023207654
- name: gamma_z.gaussian.ratio_25.bin_60
  value: 0.3735572086385344
  stderr: 0.001867368863981918
- name: density_ratio_z.gaussian.ratio_25.bin_60
  value: 2.140170951052697
  stderr: 0.021781279886490253
- name: gamma_z.gaussian.ratio_25.bin_61
  value: 0.3064770770117791
  stderr: 0.00175175313383538
- name: density_ratio_z.gaussian.ratio_25.bin_61
  value: 2.493404289503405
  stderr: 0.027213890358900563
- name: gamma_z.gaussian.ratio_25.bin_62
  value: 0.21416227385383688
  stderr: 0.0014623512119695539
- name: density_ratio_z.gaussian.ratio_25.bin_62
  value: 3.363475260530167
  stderr: 0.043926699441160635
- name: gamma_z.gaussian.ratio_25.bin_63
  value: 0.12282921878119192
  stderr: 0.0009537651836294788
- name: density_ratio_z.gaussian.ratio_25.bin_63
  value: 5.428840185619856
  stderr: 0.0776413953685423
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9281745046718306
  stderr: 0.0013710936192776956
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.8798085384097349
  stderr: 0.002530987576710152
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9811083837313956
  stderr: 0.0019024027117118412
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -1.8824041663120246
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: -0.9422342720324998
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: 0.12353092738061171
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: 1.9510848848645408
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.0063118571593725
  stderr: 0.0055417306171971275
- name: wall_power.a.maxwell.ratio_1
  value: 2.95104007162723
  stderr: 0.01080623428075698
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 2.9880756056875906
  stderr: 0.00899372327845423
- name: wall_power.b.maxwell.ratio_1
  value: 0.5646576856494127
  stderr: 0.003421905963345682
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9677334441239377
  stderr: 0.004041791962273335
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.05971947549031564
  stderr: 0.002355618233145392
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.03955893945210709
  stderr: 0.003971406196215425
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 1.5096328748301344
  stderr: 0.16154255021910421
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.03955893945210709
  stderr: 0.003971406196215425
- name: wall_density_ratio.maxwell.ratio_1
  value: 2.416129738303557
  stderr: 0.020728723521543178
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.6622262560002224
  stderr: 0.00345748026596745
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.010265833671948332
  stderr: 0.0021077468647022458
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8730968532013261
  stderr: 0.0016913367562791984
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.856893839703733
  stderr: 0.0027970143135313268
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.9058907770774436
  stderr: 0.0022096068401239607
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: -1.2284952586433628
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: -0.8610215878551732
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: 0.08495216394714067
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: 0.4535184867102351
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 2.9958470776181305
  stderr: 0.0051007524854840645
- name: wall_power.a.maxwell.ratio_5
  value: 2.6641423109017173
  stderr: 0.020520391981390915
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 3.0015319381639007
  stderr: 0.011343452306148319
- name: wall_power.b.maxwell.ratio_5
  value: 5.587488019331835
  stderr: 0.052883383290834494
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.3849244924979949
  stderr: 0.0017806288335290902
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: -0.014662811110938478
  stderr: 0.0025470540302417106
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.48817236070333125
  stderr: 0.002474920540786815
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: -0.03003613537196806
  stderr: 0.005217732033415793
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.4881723607033313
  stderr: 0.0024749205407867876
- name: wall_density_ratio.maxwell.ratio_5
  value: 3.7376341082732836
  stderr: 0.0339401007982619
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.6493401595715936
  stderr: 0.004644166857395474
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.0007198112783038946
  stderr: 0.002310226348073153
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.8186724814984544
  stderr: 0.001717739960109824
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.8232541734053214
  stderr: 0.0025716595748564645
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.8308793220462414
  stderr: 0.0018785118159556603
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: 0.0861184180383314
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: -0.08904034757950263
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: -0.3806379360475752
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: -0.29565048255570403
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 3.0001381202445643
  stderr: 0.002909038183299951
- name: wall_power.a.maxwell.ratio_25
  value: -11.266900194434468
  stderr: 0.11969928620702529
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 3.0001606456551895
  stderr: 0.007522714431727856
- name: wall_power.b.maxwell.ratio_25
  value: 71.34558850266869
  stderr: 0.4973753615008288
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.15646597616095284
  stderr: 0.0007198297820625235
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.018590349323397315
  stderr: 0.0023835780518425835
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.6622065053375016
  stderr: 0.0020813914843594897
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.02807334143285487
  stderr: 0.003589457893432892
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.6622065053375015
  stderr: 0.0020813914843594785
- name: wall_density_ratio.maxwell.ratio_25
  value: 5.200326498870938
  stderr: 0.03450962762438013
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.6628318366953221
  stderr: 0.004557438216510669
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.00133619994242129
  stderr: 0.0023311048873813607
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.055077651470504474
  stderr: 0.002177273004463393
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.05442437170287173
  stderr: 0.002410653561526239
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9679695025813452
  stderr: 0.0054333588266796025
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 2.462708400458524
  stderr: 0.0416633690756084
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9750153631331888
  stderr: 0.005185384235008416
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 2.386507282318249
  stderr: 0.035590775730393674
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9715776307908721
  stderr: 0.008232827522231164
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 2.3016692916957067
  stderr: 0.040887781372166504
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9723640531517658
  stderr: 0.007091328425398575
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 2.2191970582471816
  stderr: 0.038125875349598194
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9787864298391046
  stderr: 0.007109087469017188
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 2.124537052977913
  stderr: 0.03364742223720256
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.983768089658218
  stderr: 0.00482601502651904
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 2.036677932567455
  stderr: 0.026932251558890653
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9836506663191792
  stderr: 0.00497361148561174
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.9543025962272202
  stderr: 0.027171937558390983
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9827471130804116
  stderr: 0.00476465025395986
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.8813171943717972
  stderr: 0.026737262319239938
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9887620322957027
  stderr: 0.004816587470974187
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 1.7930338376824522
  stderr: 0.02429131316127812
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9841339294185553
  stderr: 0.004743512136510237
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 1.7212865403567776
  stderr: 0.02480319968592829
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.989602848495311
  stderr: 0.004457302678218918
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 1.637017620634786
  stderr: 0.02070083172998291
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9809308294745424
  stderr: 0.0036911162103160054
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 1.5576966276368658
  stderr: 0.019932613980302317
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9827237123303272
  stderr: 0.004052969808683368
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 1.4808491921570448
  stderr: 0.022818216482822763
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9793694611838326
  stderr: 0.0037808483036157474
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 1.4098067046495681
  stderr: 0.022432141750244796
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9790178983400264
  stderr: 0.0035907569397851604
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 1.3308706196235727
  stderr: 0.019868123223219666
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9821639184693305
  stderr: 0.004143442839269503
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 1.2624463670436972
  stderr: 0.016600728056756917
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9762017041628526
  stderr: 0.003991090170423423
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 1.1956504899367528
  stderr: 0.013944863188027859
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9744335671537472
  stderr: 0.005344289710336196
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 1.1337809061477777
  stderr: 0.014871123267249636
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.971230422644112
  stderr: 0.00427983673968294
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 1.0666217481584706
  stderr: 0.012205810837459186
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9680547332903047
  stderr: 0.004963184178086746
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 1.0139089933627625
  stderr: 0.010767284269895826
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9642070646318919
  stderr: 0.003539864494239807
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9610538493262387
  stderr: 0.01105052614748489
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9536782566671365
  stderr: 0.0038628579937882847
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9123995413977253
  stderr: 0.010420681196738425
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9432045852805827
  stderr: 0.0038256943399960705
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.8663387287829766
  stderr: 0.008251547486067545
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9381215727919796
  stderr: 0.004173846487993009
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.8191558570081735
  stderr: 0.006912439709882849
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9239710890853002
  stderr: 0.0037881084740287404
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 0.788164433897001
  stderr: 0.0060528579378929335
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9172808998100624
  stderr: 0.003798366216130445
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 0.753463130000885
  stderr: 0.005100267380174906
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9101155661279415
  stderr: 0.004119665689835186
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 0.7257432316609588
  stderr: 0.004384098257333106
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.8978114510009456
  stderr: 0.003408628783705555
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 0.704843428208073
  stderr: 0.0039822325031415974
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.8925561586985
  stderr: 0.003352727169734905
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 0.681124136841263
  stderr: 0.004371696729865603
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.8853761012376017
  stderr: 0.0038762014320142127
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 0.6707441748435308
  stderr: 0.003825116417612526
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.8818749967290109
  stderr: 0.0035360875372841072
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 0.6632603108538078
  stderr: 0.004421982802641033
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.8768892071611322
  stderr: 0.0030740668580039815
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 0.6656901440058626
  stderr: 0.003844058950246768
- name: gamma_z.maxwell.ratio_1.bin_32
  value: 0.8781254920726265
  stderr: 0.0030375146940523497
- name: density_ratio_z.maxwell.ratio_1.bin_32
  value: 0.6587771349214739
  stderr: 0.004083017650556158
- name: gamma_z.maxwell.ratio_1.bin_33
  value: 0.8823444576761701
  stderr: 0.0034784400991218637
- name: density_ratio_z.maxwell.ratio_1.bin_33
  value: 0.6543773589389107
  stderr: 0.003997564642482955
- name: gamma_z.maxwell.ratio_1.bin_34
  value: 0.8846024412124253
  stderr: 0.0036291642579093174
- name: density_ratio_z.maxwell.ratio_1.bin_34
  value: 0.6651417189329463
  stderr: 0.005247747503025656
- name: gamma_z.maxwell.ratio_1.bin_35
  value: 0.8932193716610402
  stderr: 0.0032250686649143868
- name: density_ratio_z.maxwell.ratio_1.bin_35
  value: 0.6802224330936533
  stderr: 0.00537362795566961
- name: gamma_z.maxwell.ratio_1.bin_36
  value: 0.8980340557421336
  stderr: 0.004040029483942595
- name: density_ratio_z.maxwell.ratio_1.bin_36
  value: 0.6999133619335072
  stderr: 0.005674277900839472
- name: gamma_z.maxwell.ratio_1.bin_37
  value: 0.9082692361952487
  stderr: 0.004050214622656773
- name: density_ratio_z.maxwell.ratio_1.bin_37
  value: 0.7225717419137929
  stderr: 0.00579992021238088
- name: gamma_z.maxwell.ratio_1.bin_38
  value: 0.9176964571605496
  stderr: 0.0037621998784952058
- name: density_ratio_z.maxwell.ratio_1.bin_38
  value: 0.7492112818732242
  stderr: 0.005591117074489809
- name: gamma_z.maxwell.ratio_1.bin_39
  value: 0.9248692892560773
  stderr: 0.0032953208060558523
- name: density_ratio_z.maxwell.ratio_1.bin_39
  value: 0.7811958636478973
  stderr: 0.007584806950049022
- name: gamma_z.maxwell.ratio_1.bin_40
  value: 0.9368548578312405
  stderr: 0.002533407261260457
- name: density_ratio_z.maxwell.ratio_1.bin_40
  value: 0.8155783342220828
  stderr: 0.008009198256580148
- name: gamma_z.maxwell.ratio_1.bin_41
  value: 0.9418514695655772
  stderr: 0.0025779775096643823
- name: density_ratio_z.maxwell.ratio_1.bin_41
  value: 0.8683575737900986
  stderr: 0.010960116268758174
- name: gamma_z.maxwell.ratio_1.bin_42
  value: 0.9496874372878737
  stderr: 0.004467348435524563
- name: density_ratio_z.maxwell.ratio_1.bin_42
  value: 0.9108007211128744
  stderr: 0.01192693303977412
- name: gamma_z.maxwell.ratio_1.bin_43
  value: 0.957220586091447
  stderr: 0.004138049696858153
- name: density_ratio_z.maxwell.ratio_1.bin_43
  value: 0.9556711009549546
  stderr: 0.011062651937363825
- name: gamma_z.maxwell.ratio_1.bin_44
  value: 0.9621590717987183
  stderr: 0.004855375004241686
- name: density_ratio_z.maxwell.ratio_1.bin_44
  value: 1.010362277717105
  stderr: 0.011759407894765617
- name: gamma_z.maxwell.ratio_1.bin_45
  value: 0.9619223546240093
  stderr: 0.003843375666740019
- name: density_ratio_z.maxwell.ratio_1.bin_45
  value: 1.070852601485949
  stderr: 0.012108502503700413
- name: gamma_z.maxwell.ratio_1.bin_46
  value: 0.9620400958460222
  stderr: 0.0032951064594144786
- name: density_ratio_z.maxwell.ratio_1.bin_46
  value: 1.128635532343903
  stderr: 0.010702442631159841
- name: gamma_z.maxwell.ratio_1.bin_47
  value: 0.9676800990043201
  stderr: 0.003236748664625666
- name: density_ratio_z.maxwell.ratio_1.bin_47
  value: 1.2008259545032878
  stderr: 0.012181391246394488
- name: gamma_z.maxwell.ratio_1.bin_48
  value: 0.9715687805194942
  stderr: 0.004695360567100649
- name: density_ratio_z.maxwell.ratio_1.bin_48
  value: 1.2640757052529332
  stderr: 0.013701479978044218
- name: gamma_z.maxwell.ratio_1.bin_49
  value: 0.9751406295016141
  stderr: 0.0029459838185778306
- name: density_ratio_z.maxwell.ratio_1.bin_49
  value: 1.3309826987380784
  stderr: 0.01468119888549809
- name: gamma_z.maxwell.ratio_1.bin_50
  value: 0.9745497550329753
  stderr: 0.003980552020835786
- name: density_ratio_z.maxwell.ratio_1.bin_50
  value: 1.4061438390819017
  stderr: 0.014746496966066645
- name: gamma_z.maxwell.ratio_1.bin_51
  value: 0.974647663339063
  stderr: 0.0055188490208759695
- name: density_ratio_z.maxwell.ratio_1.bin_51
  value: 1.469621591922427
  stderr: 0.014383245653734802
- name: gamma_z.maxwell.ratio_1.bin_52
  value: 0.9724176764044427
  stderr: 0.004323672658408011
- name: density_ratio_z.maxwell.ratio_1.bin_52
  value: 1.5577500266677753
  stderr: 0.012875820610040823
- name: gamma_z.maxwell.ratio_1.bin_53
  value: 0.97420795611513
  stderr: 0.004829044676015983
- name: density_ratio_z.maxwell.ratio_1.bin_53
  value: 1.6120440847316169
  stderr: 0.01606843963844608
- name: gamma_z.maxwell.ratio_1.bin_54
  value: 0.978079194183224
  stderr: 0.004320241291523447
- name: density_ratio_z.maxwell.ratio_1.bin_54
  value: 1.6776389552662554
  stderr: 0.011985941113175367
- name: gamma_z.maxwell.ratio_1.bin_55
  value: 0.9811987166766791
  stderr: 0.005310022791609374
- name: density_ratio_z.maxwell.ratio_1.bin_55
  value: 1.7623832904356866
  stderr: 0.015781043892714813
- name: gamma_z.maxwell.ratio_1.bin_56
  value: 0.984352509509012
  stderr: 0.0050116264506728896
- name: density_ratio_z.maxwell.ratio_1.bin_56
  value: 1.8427689021553137
  stderr: 0.018200001414131636
- name: gamma_z.maxwell.ratio_1.bin_57
  value: 0.9788572093705424
  stderr: 0.0042613390652834916
- name: density_ratio_z.maxwell.ratio_1.bin_57
  value: 1.9138149670072007
  stderr: 0.01933316940709986
- name: gamma_z.maxwell.ratio_1.bin_58
  value: 0.9864358272420525
  stderr: 0.0048760571153543195
- name: density_ratio_z.maxwell.ratio_1.bin_58
  value: 1.9824430716959804
  stderr: 0.021488927922447304
- name: gamma_z.maxwell.ratio_1.bin_59
  value: 0.9854655582773938
  stderr: 0.005709611713884238
- name: density_ratio_z.maxwell.ratio_1.bin_59
  value: 2.0649780062480243
  stderr: 0.027739536693048475
- name: gamma_z.maxwell.ratio_1.bin_60
  value: 0.9837907331042669
  stderr: 0.006748867281584701
- name: density_ratio_z.maxwell.ratio_1.bin_60
  value: 2.1475766182581797
  stderr: 0.03220587315444599
- name: gamma_z.maxwell.ratio_1.bin_61
  value: 0.97803895593729
  stderr: 0.00787017500544286
- name: density_ratio_z.maxwell.ratio_1.bin_61
  value: 2.228461974516236
  stderr: 0.028894511963537334
- name: gamma_z.maxwell.ratio_1.bin_62
  value: 0.9745628881195444
  stderr: 0.005005351940200543
- name: density_ratio_z.maxwell.ratio_1.bin_62
  value: 2.321633036472213
  stderr: 0.031538618893490154
- name: gamma_z.maxwell.ratio_1.bin_63
  value: 0.9672536174738436
  stderr: 0.005207115087128278
- name: density_ratio_z.maxwell.ratio_1.bin_63
  value: 2.3706571914002508
  stderr: 0.03659172659996958
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.38337180069319704
  stderr: 0.00248630826178909
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 3.7648708269737314
  stderr: 0.06885988898190527
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.42725941436841486
  stderr: 0.0034012123697226664
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 3.311226994626732
  stderr: 0.058821454437631884
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.4903724101484426
  stderr: 0.004437272613868636
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 2.8543988766274886
  stderr: 0.043374507434014574
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.5452283540461228
  stderr: 0.0030993571192642288
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 2.5450040198246837
  stderr: 0.044300887244102055
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.5880733029122143
  stderr: 0.004319974316454192
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 2.32545448603841
  stderr: 0.03571452399590301
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.6266787867487013
  stderr: 0.0049558017036319115
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 2.132591392511468
  stderr: 0.037116291565997696
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.6641082529718877
  stderr: 0.003144877498274576
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.9830688866364972
  stderr: 0.027533188681286236
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.6890824326344016
  stderr: 0.004414157493150663
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 1.8751606855712442
  stderr: 0.020153568362734783
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7186861805257482
  stderr: 0.004136958671844016
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 1.7572335817805866
  stderr: 0.02102621624411981
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.7425985117992351
  stderr: 0.004939899186004268
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 1.6527306353498057
  stderr: 0.020184949176022704
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.7653972093048984
  stderr: 0.0033389197042589264
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 1.5519528839658423
  stderr: 0.01950860659571661
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.7920118556725086
  stderr: 0.0037044393053973865
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 1.4427191341247911
  stderr: 0.019498881566662327
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8101568774040006
  stderr: 0.00432578579304051
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 1.3670134453276055
  stderr: 0.02076137966351549
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8299078086951381
  stderr: 0.004404704639371171
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 1.2879934099301693
  stderr: 0.016983188935126438
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8433146640230986
  stderr: 0.0033911079723089616
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 1.2171235700775338
  stderr: 0.01467903067098715
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8534653739181907
  stderr: 0.004569640234421334
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 1.1466139511680813
  stderr: 0.013267503679319092
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8643244593154206
  stderr: 0.004455613813772936
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 1.0833560071436295
  stderr: 0.011842868776074341
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8738010574418256
  stderr: 0.003418433176420049
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 1.02623748678507
  stderr: 0.010929721753516747
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8819309344833028
  stderr: 0.004127006811563301
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.978771953523568
  stderr: 0.010111440188777314
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8804273274861789
  stderr: 0.003679132854541882
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.9338724909600945
  stderr: 0.00846895917169701
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8873443181799574
  stderr: 0.004112965339380951
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8890673884971809
  stderr: 0.007125392213652499
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.887976586695045
  stderr: 0.004794057867671861
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8459919649330571
  stderr: 0.008017677587787802
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8856425090129412
  stderr: 0.004669252687112877
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8062399384660893
  stderr: 0.007414194226962332
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.880320084193889
  stderr: 0.0034557406535470248
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.7777199133711309
  stderr: 0.00616349485642091
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.8800453972315768
  stderr: 0.004166516967581696
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.7517273986644389
  stderr: 0.006449338026776859
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.8725795112582423
  stderr: 0.0028665531579012953
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 0.729744827723724
  stderr: 0.004377529963428842
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.8710469328854175
  stderr: 0.003012638692698608
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 0.7045108608274999
  stderr: 0.0046037245793448004
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.8656716541483064
  stderr: 0.0022191549695851345
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 0.6864313204550273
  stderr: 0.003750377759631661
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.8622983518569074
  stderr: 0.0035848122651850082
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 0.6715730879899052
  stderr: 0.004563761759627523
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.8593707044203677
  stderr: 0.002971309864989567
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 0.6614943293252443
  stderr: 0.0031906612267846328
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.8562825867182499
  stderr: 0.002411527751689975
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 0.6526972729698969
  stderr: 0.00553391898811547
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.8558414397705062
  stderr: 0.0034179779502329414
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 0.648571962555972
  stderr: 0.005341445115588946
- name: gamma_z.maxwell.ratio_5.bin_32
  value: 0.8557955936372328
  stderr: 0.00327932468182794
- name: density_ratio_z.maxwell.ratio_5.bin_32
  value: 0.650107808382054
  stderr: 0.004972066689399564
- name: gamma_z.maxwell.ratio_5.bin_33
  value: 0.8596557386889435
  stderr: 0.004650762239043387
- name: density_ratio_z.maxwell.ratio_5.bin_33
  value: 0.6538620581607351
  stderr: 0.00561315293102762
- name: gamma_z.maxwell.ratio_5.bin_34
  value: 0.8646003854085037
  stderr: 0.0039378002998486554
- name: density_ratio_z.maxwell.ratio_5.bin_34
  value: 0.6617894842621568
  stderr: 0.0056825223996887515
- name: gamma_z.maxwell.ratio_5.bin_35
  value: 0.8608657825587142
  stderr: 0.004204820813537932
- name: density_ratio_z.maxwell.ratio_5.bin_35
  value: 0.6735201578394887
  stderr: 0.0057588386293232225
- name: gamma_z.maxwell.ratio_5.bin_36
  value: 0.8625065090413793
  stderr: 0.003455210565621498
- name: density_ratio_z.maxwell.ratio_5.bin_36
  value: 0.6966675395138624
  stderr: 0.004809076983170842
- name: gamma_z.maxwell.ratio_5.bin_37
  value: 0.8695366710930956
  stderr: 0.003891883796193127
- name: density_ratio_z.maxwell.ratio_5.bin_37
  value: 0.7123041927139835
  stderr: 0.004981674491607096
- name: gamma_z.maxwell.ratio_5.bin_38
  value: 0.8730635943582669
  stderr: 0.0035085155081778425
- name: density_ratio_z.maxwell.ratio_5.bin_38
  value: 0.7303364397177887
  stderr: 0.005027254971422744
- name: gamma_z.maxwell.ratio_5.bin_39
  value: 0.8830863092580055
  stderr: 0.004625115440661744
- name: density_ratio_z.maxwell.ratio_5.bin_39
  value: 0.7561966605658135
  stderr: 0.006533220528408319
- name: gamma_z.maxwell.ratio_5.bin_40
  value: 0.8861862735446646
  stderr: 0.003775211121804036
- name: density_ratio_z.maxwell.ratio_5.bin_40
  value: 0.7828777428467978
  stderr: 0.005473271349644954
- name: gamma_z.maxwell.ratio_5.bin_41
  value: 0.8859615239712811
  stderr: 0.0035823807949179457
- name: density_ratio_z.maxwell.ratio_5.bin_41
  value: 0.8181302300240555
  stderr: 0.004844376870019383
- name: gamma_z.maxwell.ratio_5.bin_42
  value: 0.887827032128951
  stderr: 0.0035791053536601974
- name: density_ratio_z.maxwell.ratio_5.bin_42
  value: 0.8588739450404268
  stderr: 0.005235696099043416
- name: gamma_z.maxwell.ratio_5.bin_43
  value: 0.8833761994675069
  stderr: 0.0031628258125661088
- name: density_ratio_z.maxwell.ratio_5.bin_43
  value: 0.9082475316025076
  stderr: 0.0058398201745462315
- name: gamma_z.maxwell.ratio_5.bin_44
  value: 0.8823591081022291
  stderr: 0.0035357585621580085
- name: density_ratio_z.maxwell.ratio_5.bin_44
  value: 0.9427483564402585
  stderr: 0.009537062650585878
- name: gamma_z.maxwell.ratio_5.bin_45
  value: 0.879717926889388
  stderr: 0.005143857591719954
- name: density_ratio_z.maxwell.ratio_5.bin_45
  value: 0.9828326516000776
  stderr: 0.011609774147225107
- name: gamma_z.maxwell.ratio_5.bin_46
  value: 0.8750881524344876
  stderr: 0.004135002350686564
- name: density_ratio_z.maxwell.ratio_5.bin_46
  value: 1.0412156311361314
  stderr: 0.0102665466005133
- name: gamma_z.maxwell.ratio_5.bin_47
  value: 0.8645686467616617
  stderr: 0.004246768810619734
- name: density_ratio_z.maxwell.ratio_5.bin_47
  value: 1.1048389526161877
  stderr: 0.011351014767842355
- name: gamma_z.maxwell.ratio_5.bin_48
  value: 0.8537644649247669
  stderr: 0.0035242716443927274
- name: density_ratio_z.maxwell.ratio_5.bin_48
  value: 1.1616104539225702
  stderr: 0.012883455967662013
- name: gamma_z.maxwell.ratio_5.bin_49
  value: 0.8414845513493922
  stderr: 0.0030600472809214963
- name: density_ratio_z.maxwell.ratio_5.bin_49
  value: 1.2300266821100871
  stderr: 0.012823105936775178
- name: gamma_z.maxwell.ratio_5.bin_50
  value: 0.8287554606487235
  stderr: 0.0031336085737830423
- name: density_ratio_z.maxwell.ratio_5.bin_50
  value: 1.2999291266248902
  stderr: 0.015246974937699023
- name: gamma_z.maxwell.ratio_5.bin_51
  value: 0.8133423393640021
  stderr: 0.0034711864953998646
- name: density_ratio_z.maxwell.ratio_5.bin_51
  value: 1.3802473277054237
  stderr: 0.01766897591582456
- name: gamma_z.maxwell.ratio_5.bin_52
  value: 0.7952585385679733
  stderr: 0.00508539681719605
- name: density_ratio_z.maxwell.ratio_5.bin_52
  value: 1.464010028933559
  stderr: 0.018169212600439907
- name: gamma_z.maxwell.ratio_5.bin_53
  value: 0.7722095677740332
  stderr: 0.004309784423648769
- name: density_ratio_z.maxwell.ratio_5.bin_53
  value: 1.5527731153119242
  stderr: 0.02286277834109792
- name: gamma_z.maxwell.ratio_5.bin_54
  value: 0.7473393627013669
  stderr: 0.00440706161733219
- name: density_ratio_z.maxwell.ratio_5.bin_54
  value: 1.6549034659848627
  stderr: 0.023806671949959262
- name: gamma_z.maxwell.ratio_5.bin_55
  value: 0.7248399226201548
  stderr: 0.005263307511203674
- name: density_ratio_z.maxwell.ratio_5.bin_55
  value: 1.7698686350121662
  stderr: 0.02331801671228948
- name: gamma_z.maxwell.ratio_5.bin_56
  value: 0.6950263847671746
  stderr: 0.0048029170521623876
- name: density_ratio_z.maxwell.ratio_5.bin_56
  value: 1.8907499601296924
  stderr: 0.02180303208443716
- name: gamma_z.maxwell.ratio_5.bin_57
  value: 0.6614614423542851
  stderr: 0.0037300717009133345
- name: density_ratio_z.maxwell.ratio_5.bin_57
  value: 2.0050242829166938
  stderr: 0.024500051771117328
- name: gamma_z.maxwell.ratio_5.bin_58
  value: 0.6302883387116225
  stderr: 0.0032851716205036154
- name: density_ratio_z.maxwell.ratio_5.bin_58
  value: 2.1443408418525034
  stderr: 0.023578142683733417
- name: gamma_z.maxwell.ratio_5.bin_59
  value: 0.5895649855047266
  stderr: 0.004140324276383714
- name: density_ratio_z.maxwell.ratio_5.bin_59
  value: 2.343279256040311
  stderr: 0.027407488705574235
- name: gamma_z.maxwell.ratio_5.bin_60
  value: 0.5475675714521928
  stderr: 0.003615132104380573
- name: density_ratio_z.maxwell.ratio_5.bin_60
  value: 2.5337108844421765
  stderr: 0.03452338513789201
- name: gamma_z.maxwell.ratio_5.bin_61
  value: 0.49523462537337437
  stderr: 0.003890997838859066
- name: density_ratio_z.maxwell.ratio_5.bin_61
  value: 2.8366387309703507
  stderr: 0.03431621053943841
- name: gamma_z.maxwell.ratio_5.bin_62
  value: 0.4330678176527441
  stderr: 0.003042434563909037
- name: density_ratio_z.maxwell.ratio_5.bin_62
  value: 3.2894097068986548
  stderr: 0.03746478188144904
- name: gamma_z.maxwell.ratio_5.bin_63
  value: 0.38678454435422904
  stderr: 0.0019325717695774728
- name: density_ratio_z.maxwell.ratio_5.bin_63
  value: 3.7107708152787047
  stderr: 0.05080371367821877
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.15672760617027645
  stderr: 0.0011648957586439244
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 5.187837089372781
  stderr: 0.03990772968676288
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.21136307237594892
  stderr: 0.0011932498052541452
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 3.7252969425064144
  stderr: 0.028857248532452123
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.2900619166433278
  stderr: 0.0019052580482201854
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 2.7640463274717035
  stderr: 0.024479344010212734
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.34688788145055593
  stderr: 0.0020247118168435023
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 2.3806796133116572
  stderr: 0.023221845832023
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.4032241483614617
  stderr: 0.003101735279618942
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 2.082036303349888
  stderr: 0.020803062366571253
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.4496414876287156
  stderr: 0.003628736074575053
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.8850942150512011
  stderr: 0.01290016839390422
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.4927955948029214
  stderr: 0.002960681576644545
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 1.7282711047413937
  stderr: 0.012335354349442013
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.5372752779764429
  stderr: 0.0037228170242674967
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 1.5879122409236677
  stderr: 0.014093076786411923
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.5786579710909008
  stderr: 0.004336700457529282
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 1.4656128245968216
  stderr: 0.01504031783096364
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.6119519999044761
  stderr: 0.002785623938416041
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 1.374712036702629
  stderr: 0.011111807603608607
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.6456101246139219
  stderr: 0.0036604682383777117
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 1.2842581242478768
  stderr: 0.01180664768474946
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.6689574792625408
  stderr: 0.005378784670613282
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 1.2121877810042416
  stderr: 0.012530415203162858
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.6938715113579976
  stderr: 0.004367299191101913
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 1.1511209554655755
  stderr: 0.009999455576778768
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7194041264647117
  stderr: 0.0030077283658518526
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 1.079570434903363
  stderr: 0.007790922115353236
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7364295610056896
  stderr: 0.002585461544951892
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 1.0276788999454978
  stderr: 0.0066349718684252075
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7557619441972047
  stderr: 0.0032354531745757997
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.9794228825695923
  stderr: 0.008996806140530158
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7768830111996718
  stderr: 0.0032157262308110672
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.9310668664777251
  stderr: 0.007758563100418344
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7909675791347874
  stderr: 0.004644072210867052
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.8990021296124033
  stderr: 0.0073368265872685145
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7964105579823151
  stderr: 0.004443053403370262
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.8682944548554195
  stderr: 0.008491557404397049
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.8061017711528918
  stderr: 0.0033841977989167416
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.8372971125384642
  stderr: 0.006566167768026762
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.8167422642212052
  stderr: 0.0032567826533917705
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.8064184403549228
  stderr: 0.005778408214059656
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.8243042441584723
  stderr: 0.00398222431683272
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7737851057311033
  stderr: 0.0059990922313511805
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.8233964041486784
  stderr: 0.002570467330138119
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.7484854954910845
  stderr: 0.004365567461406398
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.8246009360513725
  stderr: 0.0048302472956660465
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.7318823537514044
  stderr: 0.004167149021194704
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.8279776896097067
  stderr: 0.0036800352857699866
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.7172913718636297
  stderr: 0.004553666492386961
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.8347689993245674
  stderr: 0.0036905986960109
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.6990759408279401
  stderr: 0.004795808966971005
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.8296036446174783
  stderr: 0.0032826419596632453
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 0.690456124626283
  stderr: 0.004653502744682741
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.8259988578259213
  stderr: 0.003290200117948722
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 0.680405549601908
  stderr: 0.003720329535279966
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.8296398482096409
  stderr: 0.0038329296186736554
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 0.6689836905695569
  stderr: 0.003404866688000962
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.8283158073404768
  stderr: 0.0028012597391454657
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 0.6625620834018191
  stderr: 0.004352100048227199
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.8220540592366
  stderr: 0.0029578136285560728
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 0.6665235434977441
  stderr: 0.004750457029237448
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.8193406718462951
  stderr: 0.0028247378657111077
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 0.66607852199261
  stderr: 0.005534828994599272
- name: gamma_z.maxwell.ratio_25.bin_32
  value: 0.8253358120626407
  stderr: 0.003161703303607934
- name: density_ratio_z.maxwell.ratio_25.bin_32
  value: 0.659604558071784
  stderr: 0.004100134698638005
- name: gamma_z.maxwell.ratio_25.bin_33
  value: 0.8262861504757495
  stderr: 0.0032496442953048738
- name: density_ratio_z.maxwell.ratio_25.bin_33
  value: 0.6568828092790657
  stderr: 0.004164145241870874
- name: gamma_z.maxwell.ratio_25.bin_34
  value: 0.8271331768482523
  stderr: 0.0033287000430073906
- name: density_ratio_z.maxwell.ratio_25.bin_34
  value: 0.6595422718897522
  stderr: 0.0038430333826223228
- name: gamma_z.maxwell.ratio_25.bin_35
  value: 0.8233728827746352
  stderr: 0.0031949083777685953
- name: density_ratio_z.maxwell.ratio_25.bin_35
  value: 0.6671201624159725
  stderr: 0.003655422123805417
- name: gamma_z.maxwell.ratio_25.bin_36
  value: 0.8261415398856927
  stderr: 0.0034421127040274216
- name: density_ratio_z.maxwell.ratio_25.bin_36
  value: 0.6769995269040004
  stderr: 0.005458806197717318
- name: gamma_z.maxwell.ratio_25.bin_37
  value: 0.8326066887757952
  stderr: 0.0037381551869390553
- name: density_ratio_z.maxwell.ratio_25.bin_37
  value: 0.6844068252856179
  stderr: 0.005934746967528407
- name: gamma_z.maxwell.ratio_25.bin_38
  value: 0.8340203282749682
  stderr: 0.003712683785436413
- name: density_ratio_z.maxwell.ratio_25.bin_38
  value: 0.6991308358976736
  stderr: 0.005821161624803197
- name: gamma_z.maxwell.ratio_25.bin_39
  value: 0.8348863414540306
  stderr: 0.003036270399964646
- name: density_ratio_z.maxwell.ratio_25.bin_39
  value: 0.7136599777474535
  stderr: 0.00449299333571649
- name: gamma_z.maxwell.ratio_25.bin_40
  value: 0.8338786846774003
  stderr: 0.0038265275245594754
- name: density_ratio_z.maxwell.ratio_25.bin_40
  value: 0.7364904989941725
  stderr: 0.00448885816008615
- name: gamma_z.maxwell.ratio_25.bin_41
  value: 0.830162758610347
  stderr: 0.003928322808894741
- name: density_ratio_z.maxwell.ratio_25.bin_41
  value: 0.7529745920132256
  stderr: 0.005182659297902267
- name: gamma_z.maxwell.ratio_25.bin_42
  value: 0.8305322123356518
  stderr: 0.003000874058944238
- name: density_ratio_z.maxwell.ratio_25.bin_42
  value: 0.772856129449734
  stderr: 0.005363201041366607
- name: gamma_z.maxwell.ratio_25.bin_43
  value: 0.8138601802321849
  stderr: 0.0034544452148909787
- name: density_ratio_z.maxwell.ratio_25.bin_43
  value: 0.8093361405830671
  stderr: 0.007259998334392128
- name: gamma_z.maxwell.ratio_25.bin_44
  value: 0.807862647200771
  stderr: 0.004770166163596499
- name: density_ratio_z.maxwell.ratio_25.bin_44
  value: 0.8477004044191709
  stderr: 0.006105468807978502
- name: gamma_z.maxwell.ratio_25.bin_45
  value: 0.8017036769782974
  stderr: 0.003930019274502475
- name: density_ratio_z.maxwell.ratio_25.bin_45
  value: 0.8791460860538347
  stderr: 0.007108040802275374
- name: gamma_z.maxwell.ratio_25.bin_46
  value: 0.7954816635452793
  stderr: 0.004914193202230332
- name: density_ratio_z.maxwell.ratio_25.bin_46
  value: 0.9111100914421846
  stderr: 0.006498382734402149
- name: gamma_z.maxwell.ratio_25.bin_47
  value: 0.7771483177587698
  stderr: 0.003854140134389986
- name: density_ratio_z.maxwell.ratio_25.bin_47
  value: 0.9569820601764253
  stderr: 0.005312497713464582
- name: gamma_z.maxwell.ratio_25.bin_48
  value: 0.7514753318774675
  stderr: 0.00522136492380711
- name: density_ratio_z.maxwell.ratio_25.bin_48
  value: 1.0052410547681732
  stderr: 0.007234628339038391
- name: gamma_z.maxwell.ratio_25.bin_49
  value: 0.7370677239750332
  stderr: 0.003205162063190265
- name: density_ratio_z.maxwell.ratio_25.bin_49
  value: 1.0483026799822066
  stderr: 0.00628713977280843
- name: gamma_z.maxwell.ratio_25.bin_50
  value: 0.7191788177698762
  stderr: 0.004137989262734188
- name: density_ratio_z.maxwell.ratio_25.bin_50
  value: 1.0969345151704086
  stderr: 0.007760805832656057
- name: gamma_z.maxwell.ratio_25.bin_51
  value: 0.7002771993656776
  stderr: 0.0030450422329124207
- name: density_ratio_z.maxwell.ratio_25.bin_51
  value: 1.1476717276546908
  stderr: 0.009936728961879636
- name: gamma_z.maxwell.ratio_25.bin_52
  value: 0.6687824004963319
  stderr: 0.0027332129839737463
- name: density_ratio_z.maxwell.ratio_25.bin_52
  value: 1.2230673242115193
  stderr: 0.010464480156895727
- name: gamma_z.maxwell.ratio_25.bin_53
  value: 0.6433066142528889
  stderr: 0.0035719208285968744
- name: density_ratio_z.maxwell.ratio_25.bin_53
  value: 1.2931640945056382
  stderr: 0.00860193748775159
- name: gamma_z.maxwell.ratio_25.bin_54
  value: 0.6104969452576037
  stderr: 0.003211968823720216
- name: density_ratio_z.maxwell.ratio_25.bin_54
  value: 1.379266583067717
  stderr: 0.011193294673557643
- name: gamma_z.maxwell.ratio_25.bin_55
  value: 0.5775554514129516
  stderr: 0.003387103565770207
- name: density_ratio_z.maxwell.ratio_25.bin_55
  value: 1.475777013347491
  stderr: 0.011935959073479092
- name: gamma_z.maxwell.ratio_25.bin_56
  value: 0.5390054816511746
  stderr: 0.0030171282541782795
- name: density_ratio_z.maxwell.ratio_25.bin_56
  value: 1.5918701081308828
  stderr: 0.013197410855048459
- name: gamma_z.maxwell.ratio_25.bin_57
  value: 0.496597452763163
  stderr: 0.002949965463776212
- name: density_ratio_z.maxwell.ratio_25.bin_57
  value: 1.7459534218026573
  stderr: 0.01561569421766444
- name: gamma_z.maxwell.ratio_25.bin_58
  value: 0.4549302649147949
  stderr: 0.002406307695739234
- name: density_ratio_z.maxwell.ratio_25.bin_58
  value: 1.9066190836556294
  stderr: 0.01400110197061762
- name: gamma_z.maxwell.ratio_25.bin_59
  value: 0.40244841176924495
  stderr: 0.002187030206056244
- name: density_ratio_z.maxwell.ratio_25.bin_59
  value: 2.1287407966562033
  stderr: 0.018164910297160195
- name: gamma_z.maxwell.ratio_25.bin_60
  value: 0.3476615640196925
  stderr: 0.0021079216996577883
- name: density_ratio_z.maxwell.ratio_25.bin_60
  value: 2.401697091656024
  stderr: 0.01782736895499664
- name: gamma_z.maxwell.ratio_25.bin_61
  value: 0.28974948720194027
  stderr: 0.0016684602375413693
- name: density_ratio_z.maxwell.ratio_25.bin_61
  value: 2.8070770465712336
  stderr: 0.01682175114010564
- name: gamma_z.maxwell.ratio_25.bin_62
  value: 0.21105333657199454
  stderr: 0.0016102430783455593
- name: density_ratio_z.maxwell.ratio_25.bin_62
  value: 3.754626943953565
  stderr: 0.03081299643443528
- name: gamma_z.maxwell.ratio_25.bin_63
  value: 0.15616791337656094
  stderr: 0.0010239243327480369
- name: density_ratio_z.maxwell.ratio_25.bin_63
  value: 5.212876256748911
  stderr: 0.049486297461115596
