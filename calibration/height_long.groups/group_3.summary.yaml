target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+4561b7d48474.src-097cd55617e596d3
replicas: 8
geometry:
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  heights:
  - 16.0
  - 32.0
  - 64.0
  - 128.0
  - 256.0
  lx: 48.0
statistics:
- name: cooling_gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
  headline: true
- name: centre_gamma.main.lz_16.ratio_1
  value: 0.9131396630581912
  stderr: 0.001206552535651688
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9141157454419456
  stderr: 0.0008804026902589292
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5094020408304561
  stderr: 0.0002897629512770032
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.009402040830456149
  stderr: 0.0002897629512770032
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10744061832099193
  stderr: 0.00002986854035322991
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.838272381076804
  stderr: 0.00791917422049648
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08048479166666667
  stderr: 0.0000922763477558509
- name: sampled_collisions.main.lz_16.ratio_1
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: 1.0599099889209567
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -0.0427287987526729
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 1.6617381684132484
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.4134307469041876
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.12668184795631754
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -1.0688595530253209
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 79.34856507997426
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7170884630098385
  stderr: 0.0009405732013418849
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7004180476904993
  stderr: 0.0006152108977898388
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5371218638607236
  stderr: 0.0004420877708936467
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03712186386072358
  stderr: 0.0004420877708936467
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11107778537145654
  stderr: 0.000186175391392754
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9742017466103692
  stderr: 0.007176778235126467
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08413979166666667
  stderr: 0.00016491563424566756
- name: sampled_collisions.main.lz_16.ratio_5
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: -0.47516688240570293
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -1.3938432521193695
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -1.108027752968214
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.09665146640205838
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.8152340786262746
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -1.7527651859850686
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6052147836216404
  stderr: 0.0014847915965999145
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5800587892166152
  stderr: 0.0010216790063128113
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.572261539865228
  stderr: 0.00016599122233050868
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07226153986522799
  stderr: 0.00016599122233050868
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12540007006473464
  stderr: 0.00019665215383977283
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1438510340098633
  stderr: 0.008066416533136975
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08693041666666666
  stderr: 0.0001989515549830127
- name: sampled_collisions.main.lz_16.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: -0.8236198159276652
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.19227970066380712
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.7078672303035892
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.361451568137142
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 0.12280470293134071
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.46529214359440885
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8976414852681524
  stderr: 0.002358256106007271
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.905305122449312
  stderr: 0.0011092765723048033
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5250952441246393
  stderr: 0.0004605141975062802
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02509524412463926
  stderr: 0.0004605141975062802
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.1201111484215279
  stderr: 0.0001626551942667889
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.923021102440322
  stderr: 0.010486596186210432
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08712625
  stderr: 0.0000977550591391647
- name: sampled_collisions.main.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: -0.02428909512603031
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.9721638287430286
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.6894662417588399
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.21699860280144367
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -0.7119745818996729
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -0.5850014010211163
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 69.8362672464699
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8356021426282918
  stderr: 0.0016848992335552432
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.819723786753965
  stderr: 0.0011277468030523239
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5432238184202501
  stderr: 0.00032481367096135085
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04322381842025014
  stderr: 0.00032481367096135085
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11376316311125813
  stderr: 0.0001285759606986402
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0697991287501916
  stderr: 0.006344347700821293
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08835395833333333
  stderr: 0.00010408684441636011
- name: sampled_collisions.main.lz_32.ratio_5
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: -0.9508927169755196
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 0.6639010745524622
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.02710052688158618
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -1.662869405918934
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0056163797270659
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.21494894710910145
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7864098470333254
  stderr: 0.002630566280536505
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7594822211971856
  stderr: 0.0015719517956456937
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5634716294959025
  stderr: 0.00046178754462331754
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06347162949590246
  stderr: 0.00046178754462331754
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12427744356572155
  stderr: 0.00030668734130297307
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2125203620752931
  stderr: 0.008492932719861193
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08942947916666667
  stderr: 0.00009830948781447922
- name: sampled_collisions.main.lz_32.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: 0.4599396121379929
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: 0.38261840452905876
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.169182000151138
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.3178727378285704
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -1.1916366735411172
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 2.295875366270861
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8770214460498231
  stderr: 0.001318477813449669
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9173346796050277
  stderr: 0.0007068200724274458
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5558810766083745
  stderr: 0.0002623445084125763
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05588107660837449
  stderr: 0.0002623445084125763
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17441923082011485
  stderr: 0.00019443626570479384
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6705890454557537
  stderr: 0.013211052308067869
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10049354166666667
  stderr: 0.00007949914519855913
- name: sampled_collisions.main.lz_64.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: -0.08665022696311343
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.5886190415664138
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.3166415976918036
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -1.1714144082634295
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -3.617057262476355
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.441734924749991
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 89.9763392559901
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8507811052502906
  stderr: 0.0012267880229137585
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8674203553549531
  stderr: 0.0012500019048825588
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5633196333075574
  stderr: 0.00033276597552149735
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06331963330755741
  stderr: 0.00033276597552149735
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16039571423293422
  stderr: 0.00022548548799281316
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7645996135725597
  stderr: 0.017756009501263288
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09907859375
  stderr: 0.0000783800969164617
- name: sampled_collisions.main.lz_64.ratio_5
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: 0.5454059714117009
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.3348085486203452
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.47990478121910823
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.9616064052932703
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.3506884240048845
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -1.091006950873659
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.824710066487736
  stderr: 0.0010355786822296605
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8195580396371377
  stderr: 0.0014004545410752848
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5730376033166993
  stderr: 0.0005307207691121014
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07303760331669928
  stderr: 0.0005307207691121014
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1356957139078757
  stderr: 0.000244796695489217
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6910720426019916
  stderr: 0.015396577832871851
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09562255208333334
  stderr: 0.00007679383529464401
- name: sampled_collisions.main.lz_64.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: -0.7600600045324152
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -0.9630222058250899
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 1.2369066614057824
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -1.1120704133840793
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.7782348624584836
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 0.42480455814831725
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9530533437419635
  stderr: 0.007794831301556444
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0919297770040113
  stderr: 0.005380115230203309
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5633025361153998
  stderr: 0.00019551183045444015
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06330253611539982
  stderr: 0.00019551183045444015
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3509658409342977
  stderr: 0.001994397016390182
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.630425010589149
  stderr: 0.17250879703114708
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14979729166666667
  stderr: 0.00011434261782464168
- name: sampled_collisions.main.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: -0.15314732583338558
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.8277139026485527
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5257992911438416
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.7158424679332769
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 0.3137201259171653
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.17188880054592917
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 42.581823846212465
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9743729170367775
  stderr: 0.005955766102795147
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0925474499695869
  stderr: 0.006317189299559359
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.56763382163584
  stderr: 0.0003742739129929769
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06763382163583997
  stderr: 0.0003742739129929769
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3145131330860902
  stderr: 0.0036195411952819182
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 5.922617133612573
  stderr: 0.1637588779236866
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.148740234375
  stderr: 0.00011004963029050635
- name: sampled_collisions.main.lz_128.ratio_5
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: -1.3338230888673213
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -1.18736251884511
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -2.406043264990616
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.6947247222232856
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.04054039577121118
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 2.0830116645372305
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9145380451220593
  stderr: 0.015345923966102218
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.042386376143373
  stderr: 0.00985364957520833
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5765807771855135
  stderr: 0.0006255256956263035
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07658077718551348
  stderr: 0.0006255256956263035
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.19949186612634032
  stderr: 0.002967517838686072
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.7609004928221825
  stderr: 0.18035290635311316
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14241263020833334
  stderr: 0.00018515061226222058
- name: sampled_collisions.main.lz_128.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -1.200164414992437
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -1.5602198650927015
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.2688073894790656
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -2.1135481314824185
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 2.6228625936205647
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.4519086970411214
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 2.93582228531365
  stderr: 0.22104913485798436
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.505386145268906
  stderr: 0.07398993539491505
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5458756588053172
  stderr: 0.00015673529473794845
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04587565880531719
  stderr: 0.00015673529473794845
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5327345106087257
  stderr: 0.0034307846984157476
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.4610275602553546
  stderr: 0.13375948558583908
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.1951476953125
  stderr: 0.0009802735650905445
- name: sampled_collisions.main.lz_256.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: 0.7984810310837543
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: -0.1257190369276808
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: -0.7613721719188659
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: 2.1129786730809115
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 1.787499157394744
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: 0.8892776610985323
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 23.993034589233734
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.16486330550644
  stderr: 0.1781387823730999
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.55196100163328
  stderr: 0.1357566314846078
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5464993842220229
  stderr: 0.00040102163504523037
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04649938422202293
  stderr: 0.00040102163504523037
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5184811315553755
  stderr: 0.027308381073638793
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.5001710617587998
  stderr: 0.09282676520642373
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19549451822916666
  stderr: 0.0010387328428039517
- name: sampled_collisions.main.lz_256.ratio_5
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: -1.7570225575033016
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -1.4879162791957388
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.3879452083009846
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: 0.13300435098662683
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.015359498077129505
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: -0.00681660680807566
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.1355315081765007
  stderr: 0.07992653978290909
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 3.0425993337399544
  stderr: 0.3646159933986714
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5518506363908484
  stderr: 0.0015910633486278954
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.051850636390848415
  stderr: 0.0015910633486278954
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3644752525313078
  stderr: 0.028814769865059146
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.5918952213632456
  stderr: 0.08805512128043975
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20137540364583334
  stderr: 0.001928739392433758
- name: sampled_collisions.main.lz_256.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: -1.964510399892812
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -2.47726221039037
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.8116594830664358
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: 0.18756116120924685
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: -0.5450797855914216
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.86992011549793
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3079248794365508
  stderr: 0.001913210680145091
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11123163823482696
  stderr: 0.0035328813761314206
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.05231137956208709
  stderr: 0.0016765461376435603
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.038515298619904215
  stderr: 0.017212111357794387
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: 0.19970922286285075
  stderr: 0.2350552526176182
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.03016270837995197
  stderr: 0.021626363299889078
  headline: true
- name: spread_fit.main.amplitude
  value: -38.25796375378386
  stderr: 27.143248968127487
- name: spread_fit.main.exponent
  value: 1.7764422554694042
  stderr: 0.28305616401110656
- name: spread_fit.main.chi2
  value: 0.9802847343703387
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.3221285199453756
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8663775783584097
  stderr: 0.002402309071713024
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -45.72105389109781
  stderr: 15.172109998215594
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.06504339234597
  stderr: 0.1245709742468572
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 549.527491150404
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 4.694847280816031e-120
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8392177647348922
  stderr: 0.002788016157328526
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -71.86446826733933
  stderr: 22.333720775973205
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.0658196486239384
  stderr: 0.11579529292593352
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 854.7698760739572
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 2.4495130750186665e-186
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9725464080712946
  stderr: 0.002640039886666793
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9724363226942622
  stderr: 0.002006365967099825
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5018721270264881
  stderr: 0.00046856672945338253
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0018721270264880907
  stderr: 0.00046856672945338253
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11313637536866872
  stderr: 0.00007616354826996163
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7129511323274474
  stderr: 0.005258503645695641
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.077758125
  stderr: 0.00014102284990890154
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: 1.5239135298621262
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 1.2976631147782236
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.054717092302437945
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 1.2519662842022201
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.11528438557257965
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -0.5720793979723371
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 27.7967025353403
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6954330601386014
  stderr: 0.0013567358446290412
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6652561245847737
  stderr: 0.0011952063994497878
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5751382735448867
  stderr: 0.0003685921633934974
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07513827354488667
  stderr: 0.0003685921633934974
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13064007850045797
  stderr: 0.0002102226744235196
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9438127944540469
  stderr: 0.005394475608880183
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08344041666666667
  stderr: 0.00014673927788633545
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: -1.3278835083144673
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -1.0034288881348836
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.16161353577072718
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.7841373388705875
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.8937203075802685
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 0.009680996242133259
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9899753638281258
  stderr: 0.0022121145960054263
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9897409534028578
  stderr: 0.0009513504041132768
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5012132582039712
  stderr: 0.0005438079135175089
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0012132582039712236
  stderr: 0.0005438079135175089
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11453570428812769
  stderr: 0.00013180230228658732
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6833567233415181
  stderr: 0.0028243403304165715
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.081675
  stderr: 0.000059497315532346124
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -0.582331252744174
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 0.16971021734762468
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.4194242781204239
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -1.3668955773267963
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -1.9885113629524904
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 1.1141733549075448
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 29.406628372218172
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.928274591612624
  stderr: 0.0027054830526485954
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9030848030420973
  stderr: 0.0019007248431189075
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5557902645771886
  stderr: 0.0004879429394376635
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05579026457718861
  stderr: 0.0004879429394376635
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14836625941859213
  stderr: 0.0003300232610376489
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8316762796256915
  stderr: 0.00468674687380386
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08534416666666667
  stderr: 0.00011825596900938746
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: -0.3883837744232225
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 0.7233347937625271
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: -0.7731706097898993
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.5512856573009236
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 1.3516966633920524
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -1.0447153815163852
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 1.000347895346864
  stderr: 0.0014125351159839834
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9981070779648413
  stderr: 0.0006476197097694918
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5000323971438022
  stderr: 0.00040770974279839394
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.000032397143802209705
  stderr: 0.00040770974279839394
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11537225241336081
  stderr: 0.00013699352186897633
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6619395294549991
  stderr: 0.0051591434816044305
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08370223958333334
  stderr: 0.00005422815520410295
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: -1.7281722112932179
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -1.6254874001981283
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.07711385895520112
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 2.0275275774347263
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -2.0445718085116282
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.06679556219965915
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 39.444845614288454
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9955787019963676
  stderr: 0.0016553686102817777
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9858517618410456
  stderr: 0.0006328104915255067
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5308131503268736
  stderr: 0.0008033901784773633
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.030813150326873595
  stderr: 0.0008033901784773633
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.1606873796794695
  stderr: 0.000217871269805491
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7128947272899946
  stderr: 0.0056157636342631405
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.086046875
  stderr: 0.0000813976451557707
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 0.6771657573167069
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -1.3166175284377875
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -1.0195745953472113
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.4860981173657852
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.3259438580528285
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.21497072611735984
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0011950885755698
  stderr: 0.0011792610615712553
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9999466564157622
  stderr: 0.00042426589672739303
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.4995276205973982
  stderr: 0.000748294251494801
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: -0.000472379402601808
  stderr: 0.000748294251494801
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11565598153957671
  stderr: 0.00018034879071861582
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6526603882754495
  stderr: 0.005228981342347247
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08480010416666667
  stderr: 0.00004527874016043151
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: -0.986692994220967
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 0.12209740238910531
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: -0.8665821260786358
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.9369568189859129
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -1.5765289438324914
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -0.4910004552741407
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 44.26891442424822
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9953639483372048
  stderr: 0.0024905765081585734
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.997928680576729
  stderr: 0.0006921175841096321
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5148899376361398
  stderr: 0.0008652027759056907
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014889937636139772
  stderr: 0.0008652027759056907
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16802499282572508
  stderr: 0.000596714725781672
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6811806267396688
  stderr: 0.003797183836136061
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08610752604166666
  stderr: 0.00003419128027609383
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: 0.394004788523398
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.1739573836813301
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -1.2532623938081837
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.2781129716688153
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.11358654841925656
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 2.346655440283607
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27711334793269315
  stderr: 0.0029682558439751944
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06170077221550174
  stderr: 0.003494723098333974
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.004769193350496526
  stderr: 0.0021761205595724952
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.005831140238365062
  stderr: 0.002755653823383757
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.0028270144300780453
  stderr: 0.0026652260264673168
- name: spread_fit.elastic.amplitude
  value: -133.1862985940608
  stderr: 40.77378721021297
- name: spread_fit.elastic.exponent
  value: 2.2231229373626435
  stderr: 0.11245383718557908
- name: spread_fit.elastic.chi2
  value: 12.105110016396793
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 0.0005028382979173858
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0033848503680713
  stderr: 0.002226450874161262
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -1.5753562948907216
  stderr: 1.6313476668775533
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.4142662850117524
  stderr: 0.38434257962668894
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 1.7431253961617186
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.1867433051585502
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0078712461724464
  stderr: 0.002409334811460481
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -97.47138862785525
  stderr: 19.492564563521366
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 2.0711551697025294
  stderr: 0.07425528939071424
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 25.490508193663977
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 4.445646708586591e-7
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0030659932532826
  stderr: 0.0017415259630192183
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0017738485492593
  stderr: 0.0016085878213107476
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.49980968344175175
  stderr: 0.00033131334731672894
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.0001903165582482491
  stderr: 0.00033131334731672894
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10564815580456448
  stderr: 0.0000951159190954565
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6524786499125597
  stderr: 0.004365927158753277
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08274520833333333
  stderr: 0.00008519494306244179
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: -0.6249008191224579
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.08238732758030894
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -1.1435044321435268
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 2.2922697768611164
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.5145201266596262
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -1.3846249604848535
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.5607528692389976
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0005051777694605
  stderr: 0.0020883165746614337
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0003143821759608
  stderr: 0.0005835662306513465
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5002351505551306
  stderr: 0.0007591296834538294
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.00023515055513056993
  stderr: 0.0007591296834538294
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10351064950391502
  stderr: 0.00021255602742425024
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6550436612744778
  stderr: 0.0053434347293323595
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08510403645833334
  stderr: 0.00003497514391406096
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.5817321557999761
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.4358988346323316
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.442821900479348
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.1564103766919897
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.25210346344882595
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.16677837637580284
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.3157820374668994
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic_maxwell.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic_maxwell.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic_maxwell.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_1
  value: 1.060454684273159
  stderr: 0.014748142618736988
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2306537586707766
  stderr: 0.011759512325602238
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5726345500055016
  stderr: 0.0003818622776371725
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07263455000550156
  stderr: 0.0003818622776371725
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.31271050456137073
  stderr: 0.0021947074634321266
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.008566941596009
  stderr: 0.010861252636626286
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14701296875
  stderr: 0.00020321041301740755
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: 0.38181676525499775
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: -0.6935403125988415
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.3466427848784697
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 1.0052239075608604
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -2.1176327219961353
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: -0.7524668957137365
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 39.083162309306545
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9624384650108182
  stderr: 0.0168663553317548
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.119194061312036
  stderr: 0.013050345342783438
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5842354216424634
  stderr: 0.0003876462605399846
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08423542164246345
  stderr: 0.0003876462605399846
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17621712576249327
  stderr: 0.002622617868222477
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9620737176668122
  stderr: 0.01523341951460923
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14478697916666666
  stderr: 0.0003311546990604564
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: 0.35598516141051234
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.7013912066904469
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.8307551712604911
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -0.24232781518366586
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: -0.04719797363145723
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -0.4229567676367141
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.09801621926234083
  stderr: 0.022404947062638195
- name: spread_fit.lx_24.points
  value: 1.0
  stderr: 0.0
- name: spread_fit.lx_24.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.lx_24.limit
  value: .nan
  stderr: .nan
- name: spread_fit.lx_24.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.lx_24.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.lx_24.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_24.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_24.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_1
  value: 1.001753516066608
  stderr: 0.00819285766271249
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0893934284322289
  stderr: 0.0028958835705754915
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5580050751340091
  stderr: 0.0004152360536346919
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.0580050751340091
  stderr: 0.0004152360536346919
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35457191914223557
  stderr: 0.0013689776801869085
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 29.25580393791769
  stderr: 0.7936891653047864
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15658307291666668
  stderr: 0.00020176863997504904
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: -0.14392257838212433
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.5701360497324954
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: -0.09731662832076564
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.28073696776712054
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: -0.3099177584278596
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -0.8194598328843734
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 43.50680259620065
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9926986795896673
  stderr: 0.008276603429608611
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0376730087799746
  stderr: 0.0037316069640883176
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5712776920213364
  stderr: 0.0003904869578057154
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07127769202133638
  stderr: 0.0003904869578057154
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23602426539188515
  stderr: 0.0018931812587741298
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 44.47740656103401
  stderr: 1.7084241524196706
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.148277734375
  stderr: 0.0003193989948466826
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: 0.00798018136283332
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: -1.2556227093149903
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.09555732917647597
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.8071165201328092
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 0.26589781235414234
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -0.9422715531263314
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.00905483647694072
  stderr: 0.011645818177031435
- name: spread_fit.lx_96.points
  value: 1.0
  stderr: 0.0
- name: spread_fit.lx_96.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.lx_96.limit
  value: .nan
  stderr: .nan
- name: spread_fit.lx_96.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.lx_96.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.lx_96.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_96.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_96.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_1
  value: 0.908498958225719
  stderr: 0.0011849846716093949
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9212588078201044
  stderr: 0.0007487854231301873
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5243785919344649
  stderr: 0.0001515788075881167
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.0243785919344649
  stderr: 0.0001515788075881167
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12567255967089197
  stderr: 0.0001667758498750089
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8718680073213013
  stderr: 0.005299264108604167
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08870052083333334
  stderr: 0.00005302551083306169
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: -2.536340561744715
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -2.098338455221591
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -2.452892611541238
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -0.4598252016823552
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 2.014378682114531
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 2.425342586414563
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 79.92109035865435
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7900480264968814
  stderr: 0.0014554010810189084
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7554645235441709
  stderr: 0.0008502257267687536
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5669264235324402
  stderr: 0.0002986276899433108
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06692642353244016
  stderr: 0.0002986276899433108
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11807170915855873
  stderr: 0.00022130592021798635
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.168193782061935
  stderr: 0.006546879287970934
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09029114583333334
  stderr: 0.0001208957081927419
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: 0.12006909883969315
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -0.32717644589480577
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.07457484469373091
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.30557253775469045
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.06711946124643559
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -1.6153900140690625
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9465360043006049
  stderr: 0.007678240713584984
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0830468770289436
  stderr: 0.004296143005908283
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5596797231488555
  stderr: 0.0003591958719365654
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.0596797231488555
  stderr: 0.0003591958719365654
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36464870339939376
  stderr: 0.002354568224721714
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.58932545067948
  stderr: 0.13847529248258383
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15201658854166666
  stderr: 0.00013554526824787592
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: 0.11726584825707376
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.717447812331912
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.6559291715059996
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: -0.6274052435778731
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 1.2776953519702101
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.7312387872670933
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 47.11130846210116
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9289868152452858
  stderr: 0.008508452146726318
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0493860774760697
  stderr: 0.005478224970851804
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5765567209525786
  stderr: 0.0002925324136215944
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.0765567209525786
  stderr: 0.0002925324136215944
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.21035488119439133
  stderr: 0.002529309021601731
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.3037892175829855
  stderr: 0.14471262417551087
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.142830390625
  stderr: 0.00018902338502918263
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: 0.2534626822006116
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: 0.02517717470122455
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -0.39850710430109504
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -1.2679176548868512
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 0.10280768390682227
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.8292621348283309
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11845093172883758
  stderr: 0.0018768007295875161
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.017549189055319103
  stderr: 0.011460765174668127
- name: spread_fit.maxwell.points
  value: 2.0
  stderr: 0.0
- name: spread_fit.maxwell.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.maxwell.limit
  value: .nan
  stderr: .nan
- name: spread_fit.maxwell.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.maxwell.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.maxwell.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.maxwell.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.maxwell.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.p_value
  value: .nan
  stderr: 0.0
