target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 18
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
  value: 0.9125408256204687
  stderr: 0.0011837558433710881
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9135426618393855
  stderr: 0.0008110293135154568
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5091071909082631
  stderr: 0.00032705143225259485
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.009107190908263063
  stderr: 0.00032705143225259485
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10747455790783039
  stderr: 0.00008200025942166609
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.830868691015014
  stderr: 0.0033953482274527583
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.0805612037037037
  stderr: 0.00008751146885679277
- name: sampled_collisions.main.lz_16.ratio_1
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: 0.34733725535721743
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 0.2251937518653805
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.17081090956589837
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -1.3654244043106296
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 1.3633761414324868
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.8115028276042817
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 100.78917776569503
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7189979278403904
  stderr: 0.000779883508297504
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7020425699610795
  stderr: 0.000559317239026623
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5373295107815956
  stderr: 0.0002675037198482456
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03732951078159563
  stderr: 0.0002675037198482456
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11100076618340873
  stderr: 0.00008370177374179579
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9785205512106876
  stderr: 0.0035704315101691324
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08410138888888889
  stderr: 0.00008025968314968796
- name: sampled_collisions.main.lz_16.ratio_5
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: 0.8072651038857835
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -0.30784317880017
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 1.6114518521108043
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -0.06476366743054081
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 1.2276741470583536
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -2.073866298216653
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6049231799845509
  stderr: 0.0009596377314264688
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5799529506739042
  stderr: 0.0008676833289159041
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5713035909982218
  stderr: 0.0003191417197968014
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07130359099822181
  stderr: 0.0003191417197968014
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12516729387794667
  stderr: 0.00009120117964800593
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.142438068900966
  stderr: 0.006646310065242474
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08699055555555556
  stderr: 0.00008790013809667577
- name: sampled_collisions.main.lz_16.ratio_25
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: 0.1722845686269095
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.07433260511769392
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5055298066012524
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.09205421365620309
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -1.3703940142123665
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -0.4269001599181433
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8970792488103084
  stderr: 0.001338119548052429
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9064375540609766
  stderr: 0.0007308671145388023
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5253219168306416
  stderr: 0.00016976514497829098
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025321916830641555
  stderr: 0.00016976514497829098
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.1200063296017551
  stderr: 0.00010454812004479294
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9178517679665366
  stderr: 0.0050277077619504335
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08705481481481482
  stderr: 0.00006141526196708172
- name: sampled_collisions.main.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: -0.6959307472268039
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -1.1084361236514753
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -1.9010566382207006
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -1.1502429029448362
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -0.6796267950254363
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 1.7279060867486224
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 85.17350461508785
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8361026773754751
  stderr: 0.000990905440153404
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.820496324666038
  stderr: 0.0007133086728526556
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5429891661284476
  stderr: 0.00027186838057185
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04298916612844761
  stderr: 0.00027186838057185
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11377771808132156
  stderr: 0.0000802823992705857
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0615210647505415
  stderr: 0.006718347421662221
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08825592592592593
  stderr: 0.00008041834970889645
- name: sampled_collisions.main.lz_32.ratio_5
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: -0.6820804251349549
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.7476315010336934
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.60467633108614
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.33537757518853456
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -0.43341622840771665
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -1.1713460378180576
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7886726013933382
  stderr: 0.0015923733417649289
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7595877316259223
  stderr: 0.0007658234470730803
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5645110068657646
  stderr: 0.00029425063777186486
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06451100686576461
  stderr: 0.00029425063777186486
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.1240066478234766
  stderr: 0.00014409456058477111
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2138270731781429
  stderr: 0.005506054407192164
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08929569444444445
  stderr: 0.0000852936438051847
- name: sampled_collisions.main.lz_32.ratio_25
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: -0.05257675570688786
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: 1.11796897922735
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.27240199427387224
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.788150513250949
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -1.2222059520490995
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.8136157219759669
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8737222686343666
  stderr: 0.0013765735572875818
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9186557159395589
  stderr: 0.0005029254270309967
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.556470385543628
  stderr: 0.00019745498656909406
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05647038554362804
  stderr: 0.00019745498656909406
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17420567842126786
  stderr: 0.0001479670145919172
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6378088454911042
  stderr: 0.012608482503172272
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.1003601388888889
  stderr: 0.00007418484789759268
- name: sampled_collisions.main.lz_64.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: 0.4599814613915559
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 0.2261279773730649
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.027624958252554756
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 0.5286453709900727
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 0.5937844477935347
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.7205460331608414
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 108.34749015313253
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8504695415044985
  stderr: 0.0010608822647938385
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8680209646279996
  stderr: 0.0008891805341769504
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5634571286373378
  stderr: 0.00025327262794682775
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06345712863733777
  stderr: 0.00025327262794682775
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16087865069108814
  stderr: 0.00020124709374725827
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7444553206586386
  stderr: 0.017811269297302024
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09916486111111111
  stderr: 0.000045570025001630593
- name: sampled_collisions.main.lz_64.ratio_5
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: 0.7961440648498372
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 1.1104492497661045
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.6573125915875212
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.5324890166786113
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.7768589135465118
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 0.16567714798613656
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8234960742928451
  stderr: 0.0017092680233636547
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8186497298054624
  stderr: 0.001121730334002707
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5737871667187943
  stderr: 0.00025489798742409233
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07378716671879426
  stderr: 0.00025489798742409233
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13557735046831149
  stderr: 0.0002127515230977357
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.7095944404384833
  stderr: 0.014147335257954561
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09558328703703704
  stderr: 0.00007498931696555653
- name: sampled_collisions.main.lz_64.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: -0.25259935014503887
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -0.4488913336636029
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -0.6065685993819104
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.2314549630405892
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.9128074902719835
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 1.132724318310761
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.941414872864633
  stderr: 0.005886780391167819
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.084529963886805
  stderr: 0.004123780677080692
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5636129917387301
  stderr: 0.00018674774833394436
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06361299173873014
  stderr: 0.00018674774833394436
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.35056445009677184
  stderr: 0.0012517751835105294
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.7081536980976075
  stderr: 0.10336153574760334
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14982332175925925
  stderr: 0.00010711706803792406
- name: sampled_collisions.main.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: -0.1893221042478461
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.26169251560549567
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5776568938036816
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 1.2249753216266717
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 0.37420932632034287
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.4010235898885338
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 39.988125638745196
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9734730232238049
  stderr: 0.004741439227306398
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0969885716677654
  stderr: 0.005174171624088338
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5674751613625734
  stderr: 0.0002384185565166238
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06747516136257337
  stderr: 0.0002384185565166238
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31253660340198247
  stderr: 0.001823862951224833
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.24098748464915
  stderr: 0.10624746839563169
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14897917824074075
  stderr: 0.00009655416992408448
- name: sampled_collisions.main.lz_128.ratio_5
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: 0.544186428935415
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 1.2779378306728566
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.7688785069430671
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.9896675408730414
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -0.787449719887148
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.38643905952187957
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9214412070588056
  stderr: 0.006241479677258011
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.043584849793742
  stderr: 0.004845513199413963
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5765826185536885
  stderr: 0.00038261290736645053
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07658261855368853
  stderr: 0.00038261290736645053
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20545733418848403
  stderr: 0.0015841214369060072
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.743602129097056
  stderr: 0.0772567828359928
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.1424198263888889
  stderr: 0.00018515539676077883
- name: sampled_collisions.main.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -1.14854072983454
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.8121391044168836
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.4977349427514124
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.6725215140993778
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 1.9834432338220462
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -0.660883759363919
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.2399371360620846
  stderr: 0.08335938721330345
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.680075800577763
  stderr: 0.09608577550623217
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5459415465778474
  stderr: 0.00010969101445103824
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.045941546577847436
  stderr: 0.00010969101445103824
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5120815671259344
  stderr: 0.01281200667205657
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.0970376747456876
  stderr: 0.06180249884487891
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.1948101388888889
  stderr: 0.0005480464574084195
- name: sampled_collisions.main.lz_256.ratio_1
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: -1.5181782291766004
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: -0.6477685176329655
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: -0.9283739967912132
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -0.035488048014975744
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -0.9547880435769656
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: 0.4278239054156647
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 27.9782517185618
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.2753817954667133
  stderr: 0.15507781747431718
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.499249884617186
  stderr: 0.11423144648139565
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5461334187012593
  stderr: 0.00016306225695376749
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04613341870125931
  stderr: 0.00016306225695376749
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.526536109535487
  stderr: 0.013101274786692997
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.3311433459797097
  stderr: 0.0653306223754974
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19468458333333333
  stderr: 0.000530989279398188
- name: sampled_collisions.main.lz_256.ratio_5
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: -0.7436690695154213
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 0.07956221315551688
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5710612792733786
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.6322190841225797
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.5458326349613809
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 2.0964308918562065
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.2969340399670353
  stderr: 0.14519374503834942
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 3.203012750011672
  stderr: 0.1698141199362863
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5503742180417651
  stderr: 0.0005398289959519827
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05037421804176512
  stderr: 0.0005398289959519827
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.37980683165397594
  stderr: 0.014876415454602459
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.549184570658473
  stderr: 0.05668942221016751
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20011138888888888
  stderr: 0.0012192447406234783
- name: sampled_collisions.main.lz_256.ratio_25
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: 0.9240201304713782
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: 1.0291113747216356
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: -0.8888906525374404
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: 0.5131404553084937
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: -1.6161212430780847
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: -0.9784239580890749
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30761764563591776
  stderr: 0.00152387088439032
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.10840664741697026
  stderr: 0.002079955957332665
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.050226194341521535
  stderr: 0.0021946644240787433
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.01997366580582738
  stderr: 0.008579641713700095
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: 0.05699690390495071
  stderr: 0.16742165640931486
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.02326786614227533
  stderr: 0.004742649188320183
  headline: true
- name: spread_fit.main.amplitude
  value: -34.60051839923699
  stderr: 7.102012416030298
- name: spread_fit.main.exponent
  value: 1.7317871477210165
  stderr: 0.07923049799236996
- name: spread_fit.main.chi2
  value: 2.2451261324954164
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.3254445886954208
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8734739338246171
  stderr: 0.005870844830945377
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.8405700023724801
  stderr: 0.6449761106699964
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.099860487221206
  stderr: 0.32497080476200996
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 974.3754498567796
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 2.612518729228461e-212
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8653276389724294
  stderr: 0.0017659649781535237
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -67.12912944193994
  stderr: 16.182804163407862
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.210744430569936
  stderr: 0.09053695376518661
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 839.1505243942945
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 6.0364121512906325e-183
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8496194322995584
  stderr: 0.003199218920117455
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -51.70201387851083
  stderr: 10.257959874278168
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 1.9309704377803152
  stderr: 0.07563227881663463
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 467.2142081968666
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 3.5133689324137576e-102
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9769442172273959
  stderr: 0.0013586452771047228
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9742326240759815
  stderr: 0.0011938893939367362
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5013294788043773
  stderr: 0.0002541569017050353
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.001329478804377282
  stderr: 0.0002541569017050353
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11314694081959342
  stderr: 0.0000924808444931653
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7149500684421787
  stderr: 0.002886430789005102
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07773351851851852
  stderr: 0.00006065005651507018
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 10800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: -0.28590215616526876
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.9760009564366657
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 1.1322831100239732
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.5973337050299249
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 1.0108063360386543
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -0.7732728793384804
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 43.38551652592897
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6964247104831832
  stderr: 0.0010346562241460265
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6682035641508993
  stderr: 0.0007574788747050198
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.575234699422802
  stderr: 0.00023437924100703836
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07523469942280203
  stderr: 0.00023437924100703836
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13053911682269198
  stderr: 0.00010199142618887291
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.943845864089435
  stderr: 0.005219233295256575
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08328620370370371
  stderr: 0.00010611605620646674
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 10800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: 0.964645227035045
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 1.0866252680052348
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 1.2141615145762412
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.7829628794777869
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.7621645594765468
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.6824671484063576
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9947448328398139
  stderr: 0.0011013332875252663
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9919532141030731
  stderr: 0.0006116119519413139
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5011164617062464
  stderr: 0.00033567048921542917
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0011164617062463522
  stderr: 0.00033567048921542917
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11446547273622652
  stderr: 0.00009560255125343657
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6847207823213526
  stderr: 0.002920824569366603
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08159111111111111
  stderr: 0.00005877513214204778
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: 1.3777501806780166
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 0.240708759772301
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.6873746737498322
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.34233432355482624
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.30605425202788555
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.09522201110156266
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 40.44711651176444
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9263704091417778
  stderr: 0.0016163099820615903
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9022175310820215
  stderr: 0.0009229983172513151
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5556951435227324
  stderr: 0.00030277483028394697
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.055695143522732415
  stderr: 0.00030277483028394697
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.1484189521942012
  stderr: 0.00020424308914694037
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8403658984647471
  stderr: 0.0038662112753062943
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08518935185185185
  stderr: 0.00004427431467437321
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: 1.3129064949715616
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 0.6713846526344724
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 1.7907586708266747
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.252983021912773
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.7136821253621229
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 1.3163974600367154
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 1.0004278002796678
  stderr: 0.0014092791081415092
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.998781476118268
  stderr: 0.0006955969145484771
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5003916918265383
  stderr: 0.0004708007728340171
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0003916918265383096
  stderr: 0.0004708007728340171
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11544005223613854
  stderr: 0.00011227635476008216
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6632860993461042
  stderr: 0.0038136230355443955
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08369747685185185
  stderr: 0.00004718127636847409
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: -0.32142877330623204
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.21842383346175592
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -0.25783168309769644
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.3323179460045464
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -0.9628568582717908
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.7468444844114287
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 35.47481515114551
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9941803248944773
  stderr: 0.0010185136902728898
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9860319236352285
  stderr: 0.00046032133913978356
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5314361049283682
  stderr: 0.00042695715956921044
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.031436104928368236
  stderr: 0.00042695715956921044
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16079011811665547
  stderr: 0.00023648612308482572
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7080707711982385
  stderr: 0.00422456944713763
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08600694444444444
  stderr: 0.000056304711954109973
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 1.4848194037505993
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 0.7043849009056342
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.7507643099369451
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.3008398323843305
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.01742831904110778
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.6218610062319291
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 0.9996384674900183
  stderr: 0.0012396271341052019
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9991482654902235
  stderr: 0.0003396105004635629
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5003002509684176
  stderr: 0.0005369987288739526
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.00030025096841757026
  stderr: 0.0005369987288739526
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.1157816724918322
  stderr: 0.00014479914010226202
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6550228934686448
  stderr: 0.0033208373210860203
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08472804398148148
  stderr: 0.00003445116067378367
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: 0.0806680607923472
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -0.5684856999533237
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.38098556724330723
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.8229303856859225
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 2.236762222096365
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: 0.07645157340170894
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 47.18851120572682
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9981384421481241
  stderr: 0.0009774434801289656
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9977659694558298
  stderr: 0.0005021141357882643
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5153073970019038
  stderr: 0.0005291551923808873
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.015307397001903755
  stderr: 0.0005291551923808873
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16821219379179556
  stderr: 0.00029756843944123677
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.670179032944921
  stderr: 0.0034777324178601626
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08625313657407407
  stderr: 0.00002862342023860872
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: -0.32727353841089496
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.8334048910860831
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.9936555041028517
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.24637780618540764
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -1.4733233802642927
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -0.35356734999819817
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.28051950674421267
  stderr: 0.0017077559811527762
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06837442369803604
  stderr: 0.001955861183295775
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.0062474753851905485
  stderr: 0.0017388035374697821
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.0015000253418941956
  stderr: 0.0015786295285647293
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.006089916517365207
  stderr: 0.0017659162932368285
- name: spread_fit.elastic.amplitude
  value: -73.09754731389174
  stderr: 10.813498326167496
- name: spread_fit.elastic.exponent
  value: 1.998363074720418
  stderr: 0.05464174263059486
- name: spread_fit.elastic.chi2
  value: 16.211034314756404
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 0.00005666310611259846
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0005629319836509
  stderr: 0.0012948676894966049
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -7.745790233072866
  stderr: 9.225878902542663
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 2.0887095000808187
  stderr: 0.4397993718422161
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.9948705751677074
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.31855486994033166
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0060914137286612
  stderr: 0.0011137116844787537
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -93.70726724223402
  stderr: 10.059650911325114
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 2.06004919788964
  stderr: 0.03954878811648827
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 59.076469944643904
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 1.5166200497002344e-14
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0030265849509716
  stderr: 0.0015289589576077559
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0017343798616072
  stderr: 0.001017976324719981
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5001336612876532
  stderr: 0.0003054216519393883
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.0001336612876532417
  stderr: 0.0003054216519393883
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10559004910260075
  stderr: 0.00009462895908432246
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6588943954695033
  stderr: 0.0031064517600823353
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08276666666666667
  stderr: 0.00007240835115756036
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.2976249484269134
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -1.6497257420035216
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.8872895264013231
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.020011993331444138
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.19825257391253606
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 1.019878896571135
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.959026633757928
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0009597378678634
  stderr: 0.0009847697077023361
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9999256209592184
  stderr: 0.0005375101736223722
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5000196974867995
  stderr: 0.0003806752589401347
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.000019697486799530317
  stderr: 0.0003806752589401347
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10368970677223008
  stderr: 0.00014777515452731878
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6567607900007367
  stderr: 0.002873777599879128
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08511002314814815
  stderr: 0.00003870314788029553
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.8235594165671186
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: -0.03317773666727128
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.894031698169823
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: -1.4899460132805302
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 2.3368032310988207
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.595617870604462
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.2007261868702335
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
  value: 1.0498100655240523
  stderr: 0.008744939352556526
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2218080570056353
  stderr: 0.009136021267579545
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5726180106533127
  stderr: 0.0002148990379628749
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07261801065331275
  stderr: 0.0002148990379628749
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3173926357578078
  stderr: 0.002551594615143717
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0001920953690508
  stderr: 0.006556048083118695
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14702712962962963
  stderr: 0.000135808586907077
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: -0.018373560405985416
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: -0.7037351034481739
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.18437981646629598
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.8399974041369908
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -0.8509426619475764
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: -0.25956528291803427
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 36.49045551081886
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9772254247679212
  stderr: 0.010509208750974308
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.13989945620217
  stderr: 0.008872274853220933
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5842850102721304
  stderr: 0.0003968258116600565
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08428501027213042
  stderr: 0.0003968258116600565
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17589952844147863
  stderr: 0.0017528580238614741
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9559554818913393
  stderr: 0.007934999312758059
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14455085648148147
  stderr: 0.00023231766544186782
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: 1.3939640350353353
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.6653218818250346
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 1.6962795480941266
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -0.5685096844363962
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: -0.1820033120796042
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -0.965448797566271
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.07258464075613114
  stderr: 0.013671775043916087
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
  value: 1.0062689989841611
  stderr: 0.00361142784670659
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0864454861978967
  stderr: 0.0022478414718564424
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5580929973860826
  stderr: 0.00026272343077299364
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.058092997386082645
  stderr: 0.00026272343077299364
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35736317358803865
  stderr: 0.0011084497911671536
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 27.833024398971176
  stderr: 0.5810486982852355
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15604720486111112
  stderr: 0.0001250141417682378
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 172800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: 0.05459920940939865
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: 0.35966225935003504
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.014887456538942481
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3384317599187377
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.3192022353106311
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.2448116916200005
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 41.91216694509983
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9862125429498081
  stderr: 0.004425716367339971
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0298307827212607
  stderr: 0.002736057931213713
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5706905858229756
  stderr: 0.0002425842932966398
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.0706905858229756
  stderr: 0.0002425842932966398
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23420388003064457
  stderr: 0.0011579213722698461
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 44.37842883900965
  stderr: 0.887448012973897
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14857936342592593
  stderr: 0.00018709252615828784
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 172800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: 0.26799341407862737
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 2.5303463953991034
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.880047893703254
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -2.146229115466739
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 0.8230807216103033
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.6648381562164424
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.02005645603435302
  stderr: 0.005712212921111109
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
  value: 0.9100529434382958
  stderr: 0.0010563146159137521
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9217635420698669
  stderr: 0.0007468513135423508
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5247177105477485
  stderr: 0.000294761149228451
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024717710547748517
  stderr: 0.000294761149228451
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12559571936327518
  stderr: 0.00009833436200572905
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8880729184767828
  stderr: 0.0050390813660015415
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08866958333333333
  stderr: 0.00006427957591499172
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: -1.5892202577679542
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -1.32960967495537
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.28832740847070254
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: 1.334516257778969
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -1.4785190492211409
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.9534766823109805
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 92.58202311150723
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7895881258127836
  stderr: 0.001120752232421915
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7568683880672454
  stderr: 0.0006337072927268144
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5673599990822218
  stderr: 0.00024045463924928127
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06735999908222179
  stderr: 0.00024045463924928127
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11829297079677549
  stderr: 0.000171785816836583
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.160828093615881
  stderr: 0.005679614294482273
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09025162037037036
  stderr: 0.00007533158582134983
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 21600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: 1.3812648736425246
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 2.078141821553236
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.8151183712031178
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.17933835645570637
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.9136218843767366
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 1.2836939976602544
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9517266982655368
  stderr: 0.006952295902165391
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0820366509999073
  stderr: 0.004400897076903974
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5601501505891545
  stderr: 0.00020603331623331855
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.060150150589154516
  stderr: 0.00020603331623331855
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36679259214005
  stderr: 0.0016102736215104633
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.482754269924707
  stderr: 0.1367387648620052
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15183006944444444
  stderr: 0.00009235494045434357
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: -1.0394301558023373
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -1.1163942576734818
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: -2.427196837839779
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 1.172128376842577
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: -0.17225811709413433
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.8207308405731445
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 43.84193807975041
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9429010548718574
  stderr: 0.0062921324443134035
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0520187306027806
  stderr: 0.004855188710812739
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5759879620975232
  stderr: 0.0002711413497396625
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07598796209752323
  stderr: 0.0002711413497396625
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.2058163443291015
  stderr: 0.0019216467344734041
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.222068833431085
  stderr: 0.0989517863491392
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14286004629629628
  stderr: 0.00017388720330603388
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: -0.5855572522302076
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.45410714789529416
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.29144376145273004
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -0.5696108490390668
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 1.04247443733872
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -1.4297623154986563
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.1204648176255122
  stderr: 0.0015400928979356161
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.008825643393679417
  stderr: 0.009376851764214204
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
