target: height
quality: paper
seed: 17996534563672330186
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=17996534563672330186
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
  lx: 48.0
statistics:
- name: cooling_gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
  headline: true
- name: centre_gamma.main.lz_16.ratio_1
  value: 0.9128864215353606
  stderr: 0.0018372812905131373
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9146497978720881
  stderr: 0.0014646779090526588
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5092091239225591
  stderr: 0.0004527099345036423
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.009209123922559126
  stderr: 0.0004527099345036423
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10766948964601417
  stderr: 0.00020579507248791727
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.826365185118435
  stderr: 0.007219528356590172
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08054708333333334
  stderr: 0.0002250131426202742
- name: sampled_collisions.main.lz_16.ratio_1
  value: 2400000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: 0.6102720249845521
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -0.07772383763570358
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.7426441314114035
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -1.001178368113309
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.6141789179632215
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.6552705753582119
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 32.2484876121069
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7204840426554404
  stderr: 0.0015094351649641113
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7034364058148792
  stderr: 0.001295825053212886
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5376905566773192
  stderr: 0.0003556580949665615
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03769055667731924
  stderr: 0.0003556580949665615
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11134598115838922
  stderr: 0.00024210888807804987
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9801812354229356
  stderr: 0.009327419974308039
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08401583333333333
  stderr: 0.000224421787910374
- name: sampled_collisions.main.lz_16.ratio_5
  value: 2400000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: -0.11814305096427481
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.6419828751791911
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 2.281353014791589
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -0.48252859041465657
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.014261035340068888
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.5612695933764639
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6083697094520673
  stderr: 0.0015494894913073755
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5826077644632474
  stderr: 0.001487243373917324
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5717464902892982
  stderr: 0.0004435469292074072
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07174649028929825
  stderr: 0.0004435469292074072
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12538228766795217
  stderr: 0.00029846511090216124
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.131928428973485
  stderr: 0.011567190050931632
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08696166666666667
  stderr: 0.0001648731274287843
- name: sampled_collisions.main.lz_16.ratio_25
  value: 2400000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: -0.5559586579483148
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.05608561213999401
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -1.1754572029032033
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.41105007105968433
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -2.6778040321244316
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -1.2130213321326735
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8975143111259346
  stderr: 0.0025744242056369524
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9056037692912982
  stderr: 0.0019349530844193186
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5243065346280819
  stderr: 0.0005860394277982532
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.024306534628081855
  stderr: 0.0005860394277982532
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12024146586198894
  stderr: 0.00022084984890787248
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.923518749707907
  stderr: 0.010702004780274357
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.087415
  stderr: 0.00012362765182715515
- name: sampled_collisions.main.lz_32.ratio_1
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: 1.6496863865627254
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 1.6508103980717637
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.9980280475313617
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 0.2679309389304469
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -0.053698686829456305
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.4825404769768997
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 39.76163494714858
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8342147313264555
  stderr: 0.00166972207817821
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8204512238617241
  stderr: 0.0014930271294094886
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5425556459943873
  stderr: 0.00043197935119353
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042555645994387326
  stderr: 0.00043197935119353
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11379020256033992
  stderr: 0.00021286018652375826
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0630297882583384
  stderr: 0.014127829685027364
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08792416666666666
  stderr: 0.00012171555334436896
- name: sampled_collisions.main.lz_32.ratio_5
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: 0.2798020345576089
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.9799198529674307
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.6145903681743745
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.4849917315262678
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -0.12961811576186685
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.17018809696453696
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7893005863628719
  stderr: 0.0021036252206231513
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7609268256745689
  stderr: 0.0012807212028022141
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.565019754931323
  stderr: 0.00037678754559544026
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06501975493132295
  stderr: 0.00037678754559544026
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12403735835235849
  stderr: 0.000509877980435724
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2042262420804066
  stderr: 0.01471314885485552
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.0892375
  stderr: 0.0001695753137606917
- name: sampled_collisions.main.lz_32.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: 0.5569360042154359
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: 1.5041296342132897
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.8097051469696008
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.050809101036026795
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -1.5808919578642304
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.4774126809008169
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8766943594282033
  stderr: 0.002408275554829287
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9190194317160437
  stderr: 0.0015678084691549442
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5560278231824235
  stderr: 0.0005364698930357219
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.0560278231824235
  stderr: 0.0005364698930357219
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.1740050743834281
  stderr: 0.00029451985320236887
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.641361630750495
  stderr: 0.03285480572967267
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10026125
  stderr: 0.00010171168174651181
- name: sampled_collisions.main.lz_64.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: 1.0753102425055177
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 1.9242638318793042
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.1623829335394743
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 0.03252633040595306
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.75974866168475
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.08071501537795724
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 44.70159046663787
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.85155052803267
  stderr: 0.0027692184501389534
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8700139513435723
  stderr: 0.0019132983662901847
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5649837858137775
  stderr: 0.0005041927466221038
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.0649837858137775
  stderr: 0.0005041927466221038
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.1610779105693841
  stderr: 0.00031022672148859156
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7709923384675559
  stderr: 0.022956708009852337
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09895927083333333
  stderr: 0.00014216977402736048
- name: sampled_collisions.main.lz_64.ratio_5
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: 1.980094963507871
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 1.297916885261387
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -1.2567471627559197
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -1.042661077443226
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.044798236440845254
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.26566761224325774
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8244239025688496
  stderr: 0.0023044405260073705
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8174204750206704
  stderr: 0.0011285148188887547
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5748165729983767
  stderr: 0.0005590734561711912
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07481657299837674
  stderr: 0.0005590734561711912
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1353067931088847
  stderr: 0.0003316774387951126
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6631281858411757
  stderr: 0.027806529342620873
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.0954365625
  stderr: 0.00014660837452316314
- name: sampled_collisions.main.lz_64.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: -0.8919481538067163
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -1.8059338525967783
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.10722540656153054
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -0.14430740671677375
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -2.1687414048203637
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 1.3975190132568132
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9355342285461221
  stderr: 0.011572240374096182
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0843130062460142
  stderr: 0.008343047225366131
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.56294075034144
  stderr: 0.0004326330197567864
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06294075034143998
  stderr: 0.0004326330197567864
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.34873275849156227
  stderr: 0.0035900202614586947
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.681046948302822
  stderr: 0.21805785096057523
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.149630625
  stderr: 0.00032833310860821415
- name: sampled_collisions.main.lz_128.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: 0.3759489588444896
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.5770680284282064
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.7603903258612255
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.538756050485103
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -1.210106314930327
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.9626576223412828
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 19.959361272883353
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9445300212527803
  stderr: 0.01336235248528235
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0776689313980234
  stderr: 0.010935006948271084
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5675666014854102
  stderr: 0.0004933110606928626
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06756660148541016
  stderr: 0.0004933110606928626
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3104905024187258
  stderr: 0.004929913255034761
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.32356350589109
  stderr: 0.23152248187346033
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14933807291666668
  stderr: 0.0002808763641483752
- name: sampled_collisions.main.lz_128.ratio_5
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: 1.1735788927932271
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.06972992658124752
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.1484815236654353
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.8187577604972468
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 1.1586677281794664
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.6357649471817889
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9181617004369305
  stderr: 0.017287216204121807
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0510472918360543
  stderr: 0.013413129534846649
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5765579701586129
  stderr: 0.0006048110196923732
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07655797015861288
  stderr: 0.0006048110196923732
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.19639658218566672
  stderr: 0.0038529678919404474
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.865216310291734
  stderr: 0.25537066650417123
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14272942708333333
  stderr: 0.0003110886436463555
- name: sampled_collisions.main.lz_128.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -0.5481007853621507
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.2061837031509996
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.706211049248095
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.6629026827123687
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 0.9032810823245236
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -0.03892090299058336
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30451671208329334
  stderr: 0.002403439249105666
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.10821372476306268
  stderr: 0.003324590058851054
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.05227045685935372
  stderr: 0.0033332022569735305
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.017372528109191654
  stderr: 0.020802994769117098
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.02821879951443132
  stderr: 0.007397498342134336
  headline: true
- name: spread_fit.main.amplitude
  value: -38.72444638236868
  stderr: 13.598339369792566
- name: spread_fit.main.exponent
  value: 1.7827449807127798
  stderr: 0.13502679220867259
- name: spread_fit.main.chi2
  value: 0.7723750076771386
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.37948332604656443
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8681162840127323
  stderr: 0.01711108158072376
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.46994294819636956
  stderr: 0.5563071830418984
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.844233629919079
  stderr: 0.5566005104872629
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 34.386927873587595
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 4.51747225266818e-9
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8624192957861323
  stderr: 0.004302881945926104
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -83.76615357568382
  stderr: 46.24058636881429
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.301358842017107
  stderr: 0.20869637495944113
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 42.27759826389443
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 7.919451607342059e-11
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8365650640089966
  stderr: 0.003877446055948227
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -118.06900683756542
  stderr: 40.799854057677344
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.2538330165478113
  stderr: 0.12977514269950444
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 24.35615269169426
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 8.007059388243277e-7
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9761684866432957
  stderr: 0.00275415419204259
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9737018302134963
  stderr: 0.00229874741454804
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5019025859938553
  stderr: 0.0006911708849011433
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.001902585993855288
  stderr: 0.0006911708849011433
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11318228013841812
  stderr: 0.0001715593477564003
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7184162801986875
  stderr: 0.006795439171790467
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07741458333333333
  stderr: 0.00021024960364607906
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 2400000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: -0.4253482043603426
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 0.5113789627011909
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.10200061939272347
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.87818764475151
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.20383596462666892
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -0.6720984991244414
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 20.621597823489246
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_5
  value: 0.8042302435290756
  stderr: 0.0023622046538188494
- name: bulk_gamma.elastic.lz_16.ratio_5
  value: 0.7827706891238386
  stderr: 0.0017818901700276718
- name: heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: 0.5363796289849522
  stderr: 0.0005105208834912635
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_5
  value: 0.03637962898495217
  stderr: 0.0005105208834912635
- name: peak_area_fraction.elastic.lz_16.ratio_5
  value: 0.11740051965074544
  stderr: 0.00015487129412407576
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: 0.8360869143714535
  stderr: 0.007764192348779516
- name: recollision_fraction.elastic.lz_16.ratio_5
  value: 0.0810875
  stderr: 0.000191491103168248
- name: sampled_collisions.elastic.lz_16.ratio_5
  value: 2400000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_5
  value: 0.6783318997161708
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_5
  value: 0.7082886279867501
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: 0.15766234618300806
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_5
  value: 0.28260444930610407
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: 0.26644611630155257
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_5
  value: 0.6667455418364322
  stderr: 1.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.696506846824763
  stderr: 0.0021285819539780043
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6685267253908399
  stderr: 0.0015487075805132673
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5753242119255682
  stderr: 0.0005307539076841488
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07532421192556815
  stderr: 0.0005307539076841488
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13054168006960903
  stderr: 0.00026805263802012703
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9326690663673843
  stderr: 0.009523123523429412
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08346208333333334
  stderr: 0.00022392104986819364
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 2400000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: -0.7482895660757055
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.45931458888074184
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -1.272927690949133
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.8738130397931313
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.3747667878429873
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.0925782084782034
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9989841543020253
  stderr: 0.001892662606182806
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9969238253445312
  stderr: 0.0010260074016354636
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5016438471671504
  stderr: 0.000600493585477213
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0016438471671503807
  stderr: 0.000600493585477213
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11425484126613308
  stderr: 0.0002155523939321233
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6808531546971451
  stderr: 0.006906844895400978
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.081730625
  stderr: 0.00014269632958437245
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: 0.4309772068907419
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.31764973928024
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.4001904836835651
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.6943880058700445
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.46153028333828844
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -1.5791572940442444
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 18.842003937477926
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_5
  value: 0.9541433852321304
  stderr: 0.0020513030997118668
- name: bulk_gamma.elastic.lz_32.ratio_5
  value: 0.9360931639561979
  stderr: 0.0012688857445289318
- name: heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 0.5273933507163132
  stderr: 0.0004406455776189493
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_5
  value: 0.027393350716313214
  stderr: 0.0004406455776189493
- name: peak_area_fraction.elastic.lz_32.ratio_5
  value: 0.12356911375934301
  stderr: 0.0002956006060002521
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 0.7561517288815673
  stderr: 0.0061838420684738535
- name: recollision_fraction.elastic.lz_32.ratio_5
  value: 0.08350229166666667
  stderr: 0.00013749434963137777
- name: sampled_collisions.elastic.lz_32.ratio_5
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_5
  value: -0.4190295714566713
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_5
  value: -0.8818241309482496
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 0.1778416024790533
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_5
  value: -0.3782596262842389
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 1.7275960265952812
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_5
  value: -0.24837266305248928
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9211880112119657
  stderr: 0.002958882458882306
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9007070152541473
  stderr: 0.0016230666265270274
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5557567808734346
  stderr: 0.0006801700201844535
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05575678087343461
  stderr: 0.0006801700201844535
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14863366990687263
  stderr: 0.0002836830372985311
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8364967904238806
  stderr: 0.00905660107815777
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08519583333333333
  stderr: 0.00013320983864231317
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: -0.7200171788445849
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -1.434242160017849
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.11363707672801221
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.9317261520533855
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -0.43635709328116434
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -1.2148292052744092
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9964554826028443
  stderr: 0.0028700860337793664
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 1.0005135822155917
  stderr: 0.0011854688657227804
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.501331727899074
  stderr: 0.000627071601198523
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0013317278990739867
  stderr: 0.000627071601198523
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11553854492513942
  stderr: 0.00020705611292352015
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.668231072137215
  stderr: 0.00694690822095576
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.083534375
  stderr: 0.00009470016951664597
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: 0.09205592874947706
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 0.8259928590602631
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -0.4939520630754953
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.450816523291849
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 1.6642493543596548
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 1.529902069966394
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 19.769947994209296
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_5
  value: 0.995772110115247
  stderr: 0.003106477496052967
- name: bulk_gamma.elastic.lz_64.ratio_5
  value: 0.9907042860787378
  stderr: 0.0019680549871708935
- name: heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.5154294796762546
  stderr: 0.0007138135482938069
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_5
  value: 0.015429479676254632
  stderr: 0.0007138135482938069
- name: peak_area_fraction.elastic.lz_64.ratio_5
  value: 0.12712998527101035
  stderr: 0.00040909016580649226
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: 0.6804661245646962
  stderr: 0.0059156563125325
- name: recollision_fraction.elastic.lz_64.ratio_5
  value: 0.0845334375
  stderr: 0.00008237609505117143
- name: sampled_collisions.elastic.lz_64.ratio_5
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_5
  value: 0.8800128317171528
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_5
  value: 0.3474096726396298
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 1.4761464564400475
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_5
  value: -0.6251899074913202
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: 0.6313336721824087
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_5
  value: 0.9099232386957539
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.992428303887622
  stderr: 0.003120478766573966
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9862715594538675
  stderr: 0.0017721399769431102
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5312356336672464
  stderr: 0.0009798220271921127
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.031235633667246354
  stderr: 0.0009798220271921127
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16097275104472283
  stderr: 0.0004911100831580684
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7156078158364221
  stderr: 0.006751433915126733
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08592677083333333
  stderr: 0.00009263022224369683
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: -2.054007369461891
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -1.987099043896975
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.812280140276427
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.09019610324137316
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.271136567406914
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: 0.2937686260538141
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27966163981853265
  stderr: 0.0034808370327187956
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.07779614309005956
  stderr: 0.0035124289524948536
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.00402717871522229
  stderr: 0.004239667625408194
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.03845531479922093
  stderr: 0.012362586682686541
- name: spread_fit.elastic.amplitude
  value: -17.837765453168966
  stderr: 5.701208957371927
- name: spread_fit.elastic.exponent
  value: 1.4523084560435755
  stderr: 0.1276371827509743
- name: spread_fit.elastic.chi2
  value: 6.512188852061356e-29
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 0.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.limit
  value: 1.0117758047029537
  stderr: 0.006351453223259234
- name: centre_gamma_fit.elastic.ratio_5.amplitude
  value: -34.90598026612033
  stderr: 12.887742466377441
- name: centre_gamma_fit.elastic.ratio_5.exponent
  value: 1.848475585015828
  stderr: 0.14267977159047024
- name: centre_gamma_fit.elastic.ratio_5.chi2
  value: 2.266853746960596e-29
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0255041020364621
  stderr: 0.007820616847371144
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -32.550387142306136
  stderr: 8.519788297114241
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.657113836096928
  stderr: 0.10202220084151636
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_16.ratio_1
  value: 1.0040844115444245
  stderr: 0.002605743944486723
- name: bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: 1.0042462705992377
  stderr: 0.0019192909961911755
- name: heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: 0.5001162952216346
  stderr: 0.0004973592907968762
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_16.ratio_1
  value: 0.00011629522163458805
  stderr: 0.0004973592907968762
- name: peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.1084212480051581
  stderr: 0.00017351723207609197
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: 0.6537641580502929
  stderr: 0.006425839201051962
- name: recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.07951666666666667
  stderr: 0.00015730013774098653
- name: sampled_collisions.elastic_maxwell.lz_16.ratio_1
  value: 2400000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_16.ratio_1
  value: -0.1350583759849693
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: -0.5799813215732751
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: 0.9931264462877495
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 1.20587821717589
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: 0.3206313158270836
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.056490909167449255
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_16.ratio_1
  value: 2.4717030563453664
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.0030887539421405
  stderr: 0.002732238489311334
- name: bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.0006886781725222
  stderr: 0.0011580386007754146
- name: heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: 0.49990902095092765
  stderr: 0.0007659761678878618
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_64.ratio_1
  value: -0.00009097904907234833
  stderr: 0.0007659761678878618
- name: peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.10443008008835945
  stderr: 0.0002279312832886992
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: 0.6652218378385402
  stderr: 0.00829115149135234
- name: recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.08431302083333334
  stderr: 0.00006145877471592915
- name: sampled_collisions.elastic_maxwell.lz_64.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_64.ratio_1
  value: -0.7857685390964221
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: 0.03470099818193844
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: -0.7822864636927518
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: -0.5557559497970999
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: 1.3664796417972143
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: 3.6685654681326727
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_64.ratio_1
  value: 3.005161848972872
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
