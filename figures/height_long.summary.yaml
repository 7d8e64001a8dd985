target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+4561b7d48474.src-097cd55617e596d3
records_from:
- 0.1.0+d55532ec08bd.src-83bbb8e2e9998111
- 0.1.0+5efdf7f4c542.src-8ac7dcb6e0edaf40
replicas: 112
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
  value: 0.9111578088593085
  stderr: 0.0004984897785131792
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9122646211663482
  stderr: 0.0003915442784146735
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5088189697088595
  stderr: 0.0000795498416231469
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008818969708859536
  stderr: 0.0000795498416231469
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10744995907373568
  stderr: 0.000030350684642643118
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8304024420216197
  stderr: 0.0015952170609619897
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08061236607142858
  stderr: 0.000035507549493986185
- name: sampled_collisions.main.lz_16.ratio_1
  value: 67200000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: 0.7910996350032415
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -0.30971542279809416
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.013870943876960687
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.5515068462837519
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.5020317668395552
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 0.1302817966207266
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 152.67917655737537
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7200916092737886
  stderr: 0.0003965646155397393
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.702856393543074
  stderr: 0.0003141539921993053
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5377883306466164
  stderr: 0.00010325698477740867
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03778833064661635
  stderr: 0.00010325698477740867
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11097207672087664
  stderr: 0.0000385809801009186
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9742751606571295
  stderr: 0.0017297338625790364
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08413046130952381
  stderr: 0.000038811739043941826
- name: sampled_collisions.main.lz_16.ratio_5
  value: 67200000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: 0.09986474645997194
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.17186054933607714
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -0.5019545393241445
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 1.1879024964426337
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.19519461064001353
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -1.0251760536045416
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6043589909200694
  stderr: 0.00037731556145462013
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5792925542075177
  stderr: 0.00028640500624241326
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.571981867375206
  stderr: 0.00009789971733641683
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07198186737520595
  stderr: 0.00009789971733641683
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12526206970238676
  stderr: 0.000045191100512766324
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1424827772650366
  stderr: 0.002168824646224589
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08692638392857142
  stderr: 0.000036759830847145124
- name: sampled_collisions.main.lz_16.ratio_25
  value: 67200000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: -1.19006098797735
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.6369165299457686
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.9575501341303903
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.0331101898903521
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 0.574291775133689
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.4962365110234355
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8988657866252325
  stderr: 0.0004875753318240235
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9064005897950551
  stderr: 0.0003210605740205019
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5253585140543673
  stderr: 0.00009601892148208224
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025358514054367287
  stderr: 0.00009601892148208224
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12004978258211851
  stderr: 0.00004138753219328281
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.922795612998465
  stderr: 0.0019753252569608844
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08699786458333333
  stderr: 0.00002792602303328449
- name: sampled_collisions.main.lz_32.ratio_1
  value: 134400000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: 0.34007975400445706
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.9039293194968835
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.32085273782706486
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.8758509897139842
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.29871743814626506
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.565612674754562
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 164.157890082855
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8357925240447834
  stderr: 0.0004463433136271389
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8198968532432289
  stderr: 0.00028874588886464733
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5428411001419312
  stderr: 0.00009848014541267056
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04284110014193121
  stderr: 0.00009848014541267056
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11369801791622977
  stderr: 0.00004342213174390579
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0668098095042848
  stderr: 0.002336660233841142
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08818383184523809
  stderr: 0.000028657091085358697
- name: sampled_collisions.main.lz_32.ratio_5
  value: 134400000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: 0.9731551541118019
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 1.1509917962676188
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.10594563146423633
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.32410583814556443
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.7481061702836067
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.5819419498273982
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7880922773982931
  stderr: 0.00045168031520151624
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7598022683715454
  stderr: 0.0002652303587070601
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5642592486524475
  stderr: 0.00010585799056233843
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06425924865244748
  stderr: 0.00010585799056233843
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12400230138713154
  stderr: 0.00006130006507129659
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.21751546099139
  stderr: 0.0022276612681556745
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08938659970238096
  stderr: 0.000028193345779870163
- name: sampled_collisions.main.lz_32.ratio_25
  value: 134400000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: -1.6950149013575357
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -1.3937617644173639
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.5230517508384346
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.49855208832064185
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.35879266963059575
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.007144086609709536
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8744491602633051
  stderr: 0.0004945664606605145
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9178121016367793
  stderr: 0.00031036725085158417
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5561210905325049
  stderr: 0.00009744951369546192
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.056121090532504914
  stderr: 0.00009744951369546192
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17410603790384377
  stderr: 0.00006839962899845371
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6483091456615764
  stderr: 0.006289104786061722
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10042292782738095
  stderr: 0.000026014500233704105
- name: sampled_collisions.main.lz_64.ratio_1
  value: 268800000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: -1.8092571508768973
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -1.1284894641668937
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.015330238839896355
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -0.5613622753734294
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.07786411114127659
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.4372501170658257
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 205.7760333865761
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8520045554388991
  stderr: 0.00046338271820924455
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8689416917096735
  stderr: 0.0003010307405782363
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5636325486884987
  stderr: 0.00010382433936878809
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06363254868849866
  stderr: 0.00010382433936878809
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16107293667866887
  stderr: 0.00007219161768823802
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7573513484315109
  stderr: 0.005921677771272693
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09914492559523809
  stderr: 0.000023070660242427978
- name: sampled_collisions.main.lz_64.ratio_5
  value: 268800000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: -0.5166227469536486
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.04866528183466133
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.44973246222847507
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -1.628845637890308
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.5981330314853723
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.18294292796546224
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8251193015155536
  stderr: 0.0004978873855626228
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8195207664889964
  stderr: 0.00033883075920836716
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5738114502486358
  stderr: 0.0000993568340477398
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07381145024863578
  stderr: 0.0000993568340477398
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1355707209134189
  stderr: 0.000059088817002557954
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6789510296515475
  stderr: 0.005622944805748957
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.0956152269345238
  stderr: 0.000022091103734231714
- name: sampled_collisions.main.lz_64.ratio_25
  value: 268800000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: 1.51356679376003
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 1.3904592375506595
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.8644934441605033
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.7819972794648652
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 2.0438440225202017
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.3045975398948104
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.953667800411456
  stderr: 0.00197462388344209
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0892073142793581
  stderr: 0.0016718293351086128
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5634097622912233
  stderr: 0.00009271337295563434
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.0634097622912233
  stderr: 0.00009271337295563434
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.35016137011972337
  stderr: 0.0005944107847790474
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.587402365326422
  stderr: 0.043666109411754264
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14986001674107144
  stderr: 0.00004417141987496104
- name: sampled_collisions.main.lz_128.ratio_1
  value: 537600000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: -1.0408782769707354
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.816996284759731
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -1.5352806053034806
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -0.059116451513518124
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 0.8527476978413528
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.7840435128832688
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 89.46676199254296
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9746464527014972
  stderr: 0.0021524478436081057
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0944338990884848
  stderr: 0.0018675813746447188
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.567674732912272
  stderr: 0.00008550852764619588
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.067674732912272
  stderr: 0.00008550852764619588
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3119647933655827
  stderr: 0.0008694841944919839
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.144816518664665
  stderr: 0.042325337938595255
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.1487673828125
  stderr: 0.00004432557840595501
- name: sampled_collisions.main.lz_128.ratio_5
  value: 537600000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: 0.37005375407972185
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.5206827486350306
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -1.1068796185567236
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.461823591243641
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.20106058124745402
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 1.525026608052952
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9283093271976969
  stderr: 0.002786131300403168
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0505298737774063
  stderr: 0.002209947636552403
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5769165895331038
  stderr: 0.00012365934768591473
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07691658953310376
  stderr: 0.00012365934768591473
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20176155432265067
  stderr: 0.0007324343016222287
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.8049029888032
  stderr: 0.04065620798317994
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14236178013392858
  stderr: 0.00006192561259512502
- name: sampled_collisions.main.lz_128.ratio_25
  value: 537600000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -0.7673136433175017
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.15005397869213652
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.6849577148307651
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.8254211696637536
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 1.485933290452175
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 1.0532427511132239
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.239628413118239
  stderr: 0.04922932403705156
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.569072745169989
  stderr: 0.043666074578094786
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5460692719648644
  stderr: 0.00006723145206769536
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04606927196486443
  stderr: 0.00006723145206769536
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5188642656727077
  stderr: 0.005520068863924618
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.3572837058728866
  stderr: 0.024702629521412073
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.1956637620907738
  stderr: 0.00029466149717253046
- name: sampled_collisions.main.lz_256.ratio_1
  value: 1075200000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: 1.1775160551467438
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 0.009301511683994734
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 1.3786461206168876
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -0.5415335653022535
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -0.06466330051592285
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.7610589906948272
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 56.3571289630055
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.197775131672353
  stderr: 0.052368561792632856
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.55404986500718
  stderr: 0.04466275466099817
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5462139235826843
  stderr: 0.00006595895908455882
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04621392358268428
  stderr: 0.00006595895908455882
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5194345236673917
  stderr: 0.005594769408529129
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.3782864855090815
  stderr: 0.026718853518801673
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19531900111607142
  stderr: 0.00026353189796791764
- name: sampled_collisions.main.lz_256.ratio_5
  value: 1075200000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: -0.5470533650460274
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -0.13917027571768484
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 1.3856381154385058
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.3762290338028271
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.17369606528185685
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.8037779168515639
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.052055899161909
  stderr: 0.04838904282751446
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.8011778611218143
  stderr: 0.09569235843898649
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5516355140438942
  stderr: 0.00036174657367935936
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.051635514043894215
  stderr: 0.00036174657367935936
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.36712306610646794
  stderr: 0.0069564891014273775
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.481907919182668
  stderr: 0.029309076274355698
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.2011407765997024
  stderr: 0.0004682852931315573
- name: sampled_collisions.main.lz_256.ratio_25
  value: 1075200000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: -0.9071816915904429
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -1.4620082671933403
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.828138844195536
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -0.7193700450598213
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 1.0187123803679634
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.37306094836086473
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30679881793923913
  stderr: 0.0006251872457095824
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.1107735092269394
  stderr: 0.000664638857834725
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04932985874775153
  stderr: 0.0007017747734940691
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.02535847321375917
  stderr: 0.0034149183158819723
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.1875725139563298
  stderr: 0.06902916637848129
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.020592624434861817
  stderr: 0.0016455579318343883
  headline: true
- name: spread_fit.main.amplitude
  value: -28.90147039580197
  stderr: 1.8907377769398679
- name: spread_fit.main.exponent
  value: 1.6645010231855824
  stderr: 0.02534721197211275
- name: spread_fit.main.chi2
  value: 7.338192300205836
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.025499507260989082
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8759818231804297
  stderr: 0.0021523342681106653
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.7310482362089675
  stderr: 0.22273034265879982
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.0826802088161505
  stderr: 0.1288715050266293
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 4223.679730546142
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8678214561461414
  stderr: 0.0008241005060726387
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -48.73815537264154
  stderr: 4.921888457646907
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.092009095630601
  stderr: 0.03806275428265976
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 4841.597916994055
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8428905894408549
  stderr: 0.0008938324127426702
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -77.45274001073842
  stderr: 5.0470481587028075
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.0859008568758006
  stderr: 0.024630916391515986
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 3187.893256847136
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 0.0
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.97497471056201
  stderr: 0.0005255673818506823
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9732909568845733
  stderr: 0.0004182522645547441
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5017186849258017
  stderr: 0.00009602701230005005
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.001718684925801739
  stderr: 0.00009602701230005005
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11311581228125703
  stderr: 0.00003719334178796336
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7157760611500618
  stderr: 0.0012087535223961237
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07761622023809524
  stderr: 0.000034826308911394574
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 67200000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: 1.0784660987207153
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.17876541457160242
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.6976315262949888
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -0.35336334420195475
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -1.099322735734255
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.5223314719160367
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 83.03242889460101
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6961335640273059
  stderr: 0.0004087038229697017
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6675351951583053
  stderr: 0.00032543190945974747
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5751676587686142
  stderr: 0.00009524235803920655
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.0751676587686142
  stderr: 0.00009524235803920655
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13045108856499074
  stderr: 0.00004996871275776153
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9448018312081586
  stderr: 0.0016097898426868562
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.0833915625
  stderr: 0.00003641334115561229
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 67200000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: -0.871385417891729
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.8244205599392063
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -0.1019435710081459
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.5329166395677689
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.05483449515164602
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -0.4170717484940558
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9931324932995957
  stderr: 0.0005782753056031643
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9912332379763475
  stderr: 0.00034059037640243997
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5012251857210709
  stderr: 0.00013097508435441055
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0012251857210708872
  stderr: 0.00013097508435441055
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11443183660202681
  stderr: 0.000038101372383391436
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6845872980215497
  stderr: 0.0011263852143231859
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08167723958333334
  stderr: 0.000021199635365602414
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 134400000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -0.5250631607546098
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.8962456139655195
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -1.4825283611196627
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.5574579542590097
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.25475025108023447
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.12661875366410863
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 96.4278988432311
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9264236753228956
  stderr: 0.0005572789835572539
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9020025742193643
  stderr: 0.0003279990538431153
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5557086790986139
  stderr: 0.00014137412926019672
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05570867909861388
  stderr: 0.00014137412926019672
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14819286163911585
  stderr: 0.00006942312894633849
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.834201596086063
  stderr: 0.0014985625710466355
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08521105654761904
  stderr: 0.00002947924977049431
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 134400000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: -0.6141846182195618
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 0.36464597706275365
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 1.5700732585664665
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.12536948289178432
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.5106710366039285
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.6312758250453917
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9987357363397725
  stderr: 0.000488964518267307
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9987511338199342
  stderr: 0.00024395052688227034
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5009157531131377
  stderr: 0.00015314116252342
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0009157531131377405
  stderr: 0.00015314116252342
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11524838046847234
  stderr: 0.00004925289738785747
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6641196308139462
  stderr: 0.0012346333136471826
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08370651041666667
  stderr: 0.000016577562654993405
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 268800000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: -0.8325393187038921
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.692674449500519
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -0.05088835058286115
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.48413380456776567
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -1.0178910983733414
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 2.314351620171692
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 92.13195399628133
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.993710119446031
  stderr: 0.0005139879054288454
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9854863163017323
  stderr: 0.00026298105471981795
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5312808097791559
  stderr: 0.0001707902329530737
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03128080977915593
  stderr: 0.0001707902329530737
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.1607353159289829
  stderr: 0.00010568866181292119
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.713772099011323
  stderr: 0.0014686062062810826
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08601147693452381
  stderr: 0.000020810059721334187
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 268800000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 1.1435128931315774
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.7200522715613711
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.658060970452115
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16675553367071724
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.8648457284271588
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -1.5880266331220287
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0004847573025542
  stderr: 0.0004221235229930279
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9997829139043992
  stderr: 0.00015217891963834894
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5003340471430442
  stderr: 0.0002031517413168121
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0003340471430441916
  stderr: 0.0002031517413168121
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11574127808798991
  stderr: 0.00005224015725180309
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6583510842827544
  stderr: 0.0013999628579768985
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08475696056547619
  stderr: 0.000012241622071814779
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 537600000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: 1.7986512587826045
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -0.25466184435892036
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.4674464497022031
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.39267351591599536
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.1224563814557991
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -1.878890102490778
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 83.37862219530513
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.99835404633815
  stderr: 0.0005797562718981425
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9972336472872363
  stderr: 0.00018192955585634874
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5147261985362968
  stderr: 0.00021366920296978718
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014726198536296753
  stderr: 0.00021366920296978718
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16768260085773842
  stderr: 0.00012983953998713815
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6723031037672391
  stderr: 0.0013960895697491939
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08613412946428571
  stderr: 0.000012370477226843836
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 537600000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: 0.20191977327135718
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -1.536066493937917
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -1.5274861209806994
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.009623622263722752
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.41079264471645277
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -1.3306094133516797
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27884114653470415
  stderr: 0.0006657776564104792
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06670881797670014
  stderr: 0.0008030953832422641
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.00502561689374148
  stderr: 0.0007094151584590728
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.0021307109644042033
  stderr: 0.0007171510325372741
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.006199959658304943
  stderr: 0.0007688390766990386
- name: spread_fit.elastic.amplitude
  value: -78.34561238596294
  stderr: 4.982785194001441
- name: spread_fit.elastic.exponent
  value: 2.0253648061799105
  stderr: 0.023544362406999166
- name: spread_fit.elastic.chi2
  value: 116.53472780622818
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 3.629675323338585e-27
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0012594802602464
  stderr: 0.0005716562152522555
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -2.8689078854120025
  stderr: 1.1302423519855829
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.6925400861290725
  stderr: 0.14672097811408813
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.00040692096326199644
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.9839059391022301
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0082130303806305
  stderr: 0.000608096530484325
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -75.12001374587263
  stderr: 3.0653401751590006
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9776092572011321
  stderr: 0.015205029576126758
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 207.34355554065613
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 5.217276877077861e-47
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0002641231224985
  stderr: 0.0004936860510100317
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9998639229097886
  stderr: 0.0002860454949952327
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.49992846121583556
  stderr: 0.00011463807469143339
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.00007153878416443771
  stderr: 0.00011463807469143339
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10559111521095707
  stderr: 0.0000393641909319401
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6539966087351283
  stderr: 0.0011589452129811535
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08282412946428572
  stderr: 0.00002473285243314555
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 134400000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: -0.6265095348793441
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -1.2402453897395318
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.2391381087156494
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 1.7497709075281593
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -0.47593838581478076
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.16500457703734528
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 1.702331563585575
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.001072780171306
  stderr: 0.0005401584094321824
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0000021564543173
  stderr: 0.00016427507377046757
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5000031319699784
  stderr: 0.00023135833880499955
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 3.131969978364957e-6
  stderr: 0.00023135833880499955
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.1035762107766746
  stderr: 0.00005082869729491315
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6538877379257197
  stderr: 0.0015185175502664835
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08508630394345239
  stderr: 0.000014240261644080438
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 537600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.09805646469105564
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0119613297427847
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.10879142462949903
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.5909287924675021
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: -0.27217394233912834
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.49799296413017613
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 2.449694261201174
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
  value: 1.0608143201534066
  stderr: 0.003520772901373389
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2278272406661601
  stderr: 0.0030838548621870735
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5723785598383412
  stderr: 0.00010863241789525166
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07237855983834118
  stderr: 0.00010863241789525166
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3145446880739072
  stderr: 0.0009171104887132795
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0016569615671445
  stderr: 0.003812549029284965
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.1469321130952381
  stderr: 0.00005422621954025539
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 268800000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: 1.7589738387730818
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.015916667782325
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.04389998978305141
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -0.2889355893993531
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.07875186576655323
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.49291803727506195
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 94.00442280912641
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9703655655182721
  stderr: 0.005335818640598755
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1260605798821803
  stderr: 0.004544291032680832
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5839498360708116
  stderr: 0.00014906047857027926
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08394983607081163
  stderr: 0.00014906047857027926
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17663897400695316
  stderr: 0.0007402925003729883
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9561652509080659
  stderr: 0.003320627177469461
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.1448164099702381
  stderr: 0.00010537625986920251
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 268800000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: 0.40149363950154754
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.6418180575585953
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.3298788181213838
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.14032489215537283
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.715985083010948
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -0.5091501459126699
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.09044875463513447
  stderr: 0.006392714790165938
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
  value: 1.0063204859246297
  stderr: 0.0019232082081243461
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0871153941775533
  stderr: 0.0009523563295003418
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5579051183139699
  stderr: 0.00009049340277391196
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05790511831396994
  stderr: 0.00009049340277391196
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3552125683147285
  stderr: 0.0004274373837571439
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.8621697183697
  stderr: 0.3144248552607946
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.1564447665550595
  stderr: 0.00007420984239398213
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 1075200000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: 1.6725435137222864
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.40020633719925625
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 1.007177249446177
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.11575153715456744
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.47297368404025014
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.14054997904652555
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 111.93741541429907
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9866147882101646
  stderr: 0.0017787217352138204
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.027630657734358
  stderr: 0.0013187525874743275
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5707531499510475
  stderr: 0.0001042269840001159
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07075314995104753
  stderr: 0.0001042269840001159
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.2351004320350792
  stderr: 0.0006223531412862046
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 44.81344987693238
  stderr: 0.4165257907983405
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14860678199404762
  stderr: 0.00008901216632135372
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 1075200000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9971328808208916
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.929842821081819
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5061494845788119
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -1.4657476598879506
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -1.9790465999374538
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -1.2580037347802795
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.019705697714465176
  stderr: 0.002619652805834949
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
  value: 0.9091864458800769
  stderr: 0.0004965517198107707
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9210706297510147
  stderr: 0.0002982399528710625
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5245326695439969
  stderr: 0.000100851773143623
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.02453266954399691
  stderr: 0.000100851773143623
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12573566234545785
  stderr: 0.00004382231845187537
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8779763254963666
  stderr: 0.0018132452445381374
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08873715773809523
  stderr: 0.000024441614995982808
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 134400000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: 0.5145807087532592
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.24551731456297748
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.5662952337167765
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -2.605341636814452
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.4754941901140345
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 1.5151692325352768
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 151.66180201035527
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7891687693530139
  stderr: 0.00044703172679917523
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7557365816600747
  stderr: 0.0002488331108026357
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5668317400411387
  stderr: 0.00010150394951880029
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06683174004113868
  stderr: 0.00010150394951880029
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11800838544122742
  stderr: 0.00007642821613440547
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1707505833721268
  stderr: 0.0025709817182174646
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09033383184523809
  stderr: 0.000024225119999875423
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 134400000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: -0.37001638919265517
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -2.015036656190492
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.9509568972633984
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.31995797815089433
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 0.43547829277007216
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.37453145858680764
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9421838729880766
  stderr: 0.0018264627872342416
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0798215010378271
  stderr: 0.0013886850773997194
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5603054455661091
  stderr: 0.00008866478876180244
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06030544556610906
  stderr: 0.00008866478876180244
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3662018796833063
  stderr: 0.0006037025200683157
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.612180835057867
  stderr: 0.048389823441025284
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15188697172619048
  stderr: 0.00004296447208634193
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 537600000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: 1.3629134213864889
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.23018584019111873
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.6705023333104666
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.2748343750213654
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 1.337084482369214
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.23890008236013835
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 98.39814190193756
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9409497350564516
  stderr: 0.0026096072178349266
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0540391615141558
  stderr: 0.002088046422554068
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5762357023633843
  stderr: 0.00011831580056964302
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07623570236338428
  stderr: 0.00011831580056964302
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20918194761596381
  stderr: 0.0006053396361618984
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.969308793443117
  stderr: 0.040189964176635964
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14284742001488096
  stderr: 0.000056229293954345376
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 537600000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: -1.2635380127981055
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -1.1891709574557008
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.24251998461623034
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -1.2922868183624718
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 0.7341857760183494
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.3912082829493821
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.12001767652706297
  stderr: 0.0006681324533444596
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.0012341379316249679
  stderr: 0.0031852811719733035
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
