target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d55532ec08bd.src-83bbb8e2e9998111
replicas: 56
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
  value: 0.9119146942750274
  stderr: 0.0006739785936186052
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9127231908809067
  stderr: 0.000544435553267848
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5087856567462661
  stderr: 0.00012163988004844049
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.00878565674626608
  stderr: 0.00012163988004844049
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10741457583810472
  stderr: 0.000044083940775798163
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8344026000409576
  stderr: 0.002304669623855355
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08063565476190476
  stderr: 0.00005442523497725496
- name: sampled_collisions.main.lz_16.ratio_1
  value: 33600000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: 1.567059310919085
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 0.6498738210455203
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.11166076388706615
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 0.44639212876943113
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -1.0482718088426306
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.009606589131085879
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 112.79981067507887
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7201051636522083
  stderr: 0.000540871533366237
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7031341867214581
  stderr: 0.0004425401154278329
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5377382838760245
  stderr: 0.0001535445718394577
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.037738283876024514
  stderr: 0.0001535445718394577
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11097078485781375
  stderr: 0.000058661700127322226
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9722682963114772
  stderr: 0.0025051619087819617
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08410616071428571
  stderr: 0.00005292439814062813
- name: sampled_collisions.main.lz_16.ratio_5
  value: 33600000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: -0.0017738064800994736
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.030036447755924033
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.3061985149988367
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.006184151341983109
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.8529943703181707
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.28924542386788993
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6046818777666388
  stderr: 0.0004854006873224917
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5794883613192187
  stderr: 0.00037719834485855613
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5720206979562839
  stderr: 0.00013597305446483044
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07202069795628385
  stderr: 0.00013597305446483044
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12529470168056311
  stderr: 0.00007121932358699768
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1444176282278138
  stderr: 0.0029091867340168298
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08689648809523809
  stderr: 0.00004679642748254228
- name: sampled_collisions.main.lz_16.ratio_25
  value: 33600000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: 0.09945758727975079
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.6398976630865832
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.7229244642330268
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.38351388712915824
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.64964656952961
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.08511480751633703
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8987662907155898
  stderr: 0.0006595251031962575
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.906602606628228
  stderr: 0.0004584302022316187
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5254176142852405
  stderr: 0.00013804940436849144
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025417614285240475
  stderr: 0.00013804940436849144
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.1200365225138265
  stderr: 0.00004559647479113795
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9227933969718571
  stderr: 0.002755783851518763
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08697863095238095
  stderr: 0.00003872092208685423
- name: sampled_collisions.main.lz_32.ratio_1
  value: 67200000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: -0.11927314767954984
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 1.037357986784972
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 1.3445266044024118
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 0.025034199321772182
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.5879640407529889
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.2017890115997518
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 127.28062091025797
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8360580906319288
  stderr: 0.0006621448921592353
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8199826995439865
  stderr: 0.00040200150270854046
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5428602391995186
  stderr: 0.0001391347129363074
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042860239199518646
  stderr: 0.0001391347129363074
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11367794028602209
  stderr: 0.00005767930126606843
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.066648627948105
  stderr: 0.003138851047717598
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08815876488095238
  stderr: 0.000043339550581459845
- name: sampled_collisions.main.lz_32.ratio_5
  value: 67200000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: -0.8486156076510134
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.5311317747581783
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.19550852496355028
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.29580565835051603
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.763082925348923
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.0050022192347093895
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7883332146137554
  stderr: 0.0006517653362894668
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7599392977008389
  stderr: 0.0003897464531088945
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5643302631119865
  stderr: 0.00015442864768620455
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06433026311198653
  stderr: 0.00015442864768620455
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12399598510942209
  stderr: 0.00009270680298354758
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2202480875010375
  stderr: 0.003198616265668811
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.0893745386904762
  stderr: 0.00004186916658149002
- name: sampled_collisions.main.lz_32.ratio_25
  value: 67200000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: -1.8904548843184665
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.8676034949686231
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.27495634647455847
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.13018448546388012
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.35860457001352325
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 0.6030294008699416
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8746281630469931
  stderr: 0.0006498941426818113
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9178615605270936
  stderr: 0.0004218221502259138
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5560229773944942
  stderr: 0.0001306430911435309
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.056022977394494244
  stderr: 0.0001306430911435309
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17411641651526105
  stderr: 0.00009527475332287122
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6388228643690217
  stderr: 0.009201899373581563
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10042470982142856
  stderr: 0.00004198401458913074
- name: sampled_collisions.main.lz_64.ratio_1
  value: 134400000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: -1.021514815898236
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.1808019620737117
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.2308798110408464
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -1.8677781867890817
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.6616865297022758
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.4381922340352463
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 153.4918161732171
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8517196917240702
  stderr: 0.0005634278315058176
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8685834824778447
  stderr: 0.00041315202727156653
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.563515876370026
  stderr: 0.00012650662793635447
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06351587637002598
  stderr: 0.00012650662793635447
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.1608997943399633
  stderr: 0.00008966656825916708
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7605965653425668
  stderr: 0.008168551964296875
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09915705357142857
  stderr: 0.00003295990238414139
- name: sampled_collisions.main.lz_64.ratio_5
  value: 134400000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: 0.16344814793063067
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.42110056200343976
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.3101166765218201
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -1.3745853254533988
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.8912017068541821
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -1.8254359971723737
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8244196347883279
  stderr: 0.0005702102571692291
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8192922992919041
  stderr: 0.000513387784226556
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5736944946356404
  stderr: 0.00014596575873075305
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07369449463564037
  stderr: 0.00014596575873075305
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13561962664271146
  stderr: 0.0000749065457282955
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6868623968219205
  stderr: 0.008692316625228163
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09565238095238095
  stderr: 0.000030047194333960967
- name: sampled_collisions.main.lz_64.ratio_25
  value: 134400000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: 2.0595210267866393
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 1.759577397697467
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 1.5691428587318228
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 1.395175823996307
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.23846549112088336
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -1.0309293949341902
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9553465410569718
  stderr: 0.0027837723961666875
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0901080163039532
  stderr: 0.00235727065471974
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5633827727728741
  stderr: 0.00012851288243639195
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06338277277287407
  stderr: 0.00012851288243639195
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3497731990808878
  stderr: 0.0009011974074018121
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.603110401474604
  stderr: 0.063735412550712
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.1498395238095238
  stderr: 0.0000687861161191884
- name: sampled_collisions.main.lz_128.ratio_1
  value: 268800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: -1.4117831389990816
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.679507105415333
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -1.356258363873391
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -0.1772052080403868
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 0.5797434109597913
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 1.1856738565445157
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 69.90765087487668
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9761304362838048
  stderr: 0.0031273252557656173
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.095856176564747
  stderr: 0.002625133740955793
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5677152349512524
  stderr: 0.0001288328567760271
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06771523495125242
  stderr: 0.0001288328567760271
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3120126029258956
  stderr: 0.0011104369032841701
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.127377194291397
  stderr: 0.05796499235256008
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.1487126636904762
  stderr: 0.00006039585207259884
- name: sampled_collisions.main.lz_128.ratio_5
  value: 268800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: -1.0924337737744074
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -1.2709180338020494
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -1.9556211856885055
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.5351740015091369
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.7549114449393426
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 1.6711668410380214
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9266463351587142
  stderr: 0.0044001623339921725
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0499511514067656
  stderr: 0.0034003976276256644
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5770180180547835
  stderr: 0.00019127299471541738
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07701801805478348
  stderr: 0.00019127299471541738
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.201747490060594
  stderr: 0.0011831695663375263
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.800594123177264
  stderr: 0.057441456913240596
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.1423517299107143
  stderr: 0.00009083517046073414
- name: sampled_collisions.main.lz_128.ratio_25
  value: 268800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -1.7512262787324828
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -1.1027109034597926
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.943412288256434
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -1.165916986081727
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 2.276080254002655
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 1.1651969997529081
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.238486648957627
  stderr: 0.08149680225650445
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.613830229953235
  stderr: 0.06432581419661604
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5462066860193469
  stderr: 0.00009125455466560227
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.046206686019346854
  stderr: 0.00009125455466560227
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.512637780883424
  stderr: 0.007293655458358731
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.4020349578054527
  stderr: 0.03842663581872132
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19580733072916667
  stderr: 0.0003856872942258226
- name: sampled_collisions.main.lz_256.ratio_1
  value: 537600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: 2.011188868741373
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 1.668365085502352
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 1.9602049767649592
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -1.4247977150180553
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 0.009738205978456179
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.4745866810085665
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 39.07452686960465
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.153031288177076
  stderr: 0.08179323280134533
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.5332791971600894
  stderr: 0.06578577661373297
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5462254327060841
  stderr: 0.0000911132477523374
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.046225432706084146
  stderr: 0.0000911132477523374
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5176284564224239
  stderr: 0.008042176710942766
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.385945901235798
  stderr: 0.03566246657592233
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19542153645833332
  stderr: 0.0003854212738775065
- name: sampled_collisions.main.lz_256.ratio_5
  value: 537600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: -0.3306083460550617
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 0.37526884202049215
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 1.8672307360274834
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -1.3514090441269453
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 0.005833446693333491
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.8997208053105185
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.076060211263446
  stderr: 0.0630539687362266
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.6264620018170226
  stderr: 0.134517937548361
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5521910524608016
  stderr: 0.0006320506342094983
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05219105246080158
  stderr: 0.0006320506342094983
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3645682549827952
  stderr: 0.010769653354791619
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.475870302841282
  stderr: 0.04501629018733488
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20077587611607142
  stderr: 0.0006961547316397223
- name: sampled_collisions.main.lz_256.ratio_25
  value: 537600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: -0.6900529955027699
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -1.0498071625324894
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 1.5330302105371216
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -1.2932228564802106
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 1.6655217250081424
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.4708104423157426
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3072328165083885
  stderr: 0.0008305786969994237
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.1104330761018344
  stderr: 0.0009272385967670651
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.050208528258665175
  stderr: 0.0008645820574550023
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.028700205898257614
  stderr: 0.005206804905039468
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.1624264376941813
  stderr: 0.1030414079456644
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.02335638079707364
  stderr: 0.002073505045401751
  headline: true
- name: spread_fit.main.amplitude
  value: -31.98491069484177
  stderr: 2.9040651239705237
- name: spread_fit.main.exponent
  value: 1.7040031474909012
  stderr: 0.03496490498241684
- name: spread_fit.main.chi2
  value: 2.0780518782385515
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.3537991360699879
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8738557724750338
  stderr: 0.003187714854191779
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.6709031659609331
  stderr: 0.25312826566912067
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.0240618809126791
  stderr: 0.16237610319991916
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 1857.2712367713534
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
  value: 0.8632739283942106
  stderr: 0.0009631686404287865
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -77.43891962160848
  stderr: 12.252208244491896
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.270184694505557
  stderr: 0.05898178295758598
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 2221.4326654809593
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
  value: 0.8379363070746526
  stderr: 0.0010207116337550167
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -104.18591427317209
  stderr: 9.80923717009513
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.2008550601470307
  stderr: 0.035245616590034
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 1711.1889410916742
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 0.0
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9738169151356901
  stderr: 0.0007886992203672925
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9725723728089499
  stderr: 0.0006040681325807938
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5017621608946926
  stderr: 0.00014763085128252808
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0017621608946926104
  stderr: 0.00014763085128252808
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11310868334496729
  stderr: 0.00005104844706000878
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7147053755442615
  stderr: 0.001806533962229464
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07762761904761904
  stderr: 0.00005308756714722586
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 33600000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: 1.7965164509584648
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 1.045744118040872
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 1.4960608691944208
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.04606245745705207
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.8346851561374621
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.051378956721281475
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 61.99124344444755
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6963218696699218
  stderr: 0.0005773803961527479
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6674473302225403
  stderr: 0.00045971365078833587
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5750501071866526
  stderr: 0.0001271635189094755
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07505010718665261
  stderr: 0.0001271635189094755
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13042732371291477
  stderr: 0.00007195814741912278
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.943217115928219
  stderr: 0.00224422544369824
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08340991071428572
  stderr: 0.00005078648077931207
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 33600000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: -1.3202142788390663
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -1.5028207117258925
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -0.41522987393428695
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.810797181669221
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.6701066790004242
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.1646300663656455
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9928077481889475
  stderr: 0.0008036944169808577
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.991081548537434
  stderr: 0.0004908712319966603
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.501334761990987
  stderr: 0.0002011540294548617
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0013347619909870323
  stderr: 0.0002011540294548617
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11437385527715037
  stderr: 0.000050009748615809285
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6829733662330003
  stderr: 0.0014299886670612577
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08169120535714286
  stderr: 0.000026165266593045194
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 67200000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -1.8711221902569224
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -1.4988121548662996
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -1.3833447564474999
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.07293408299473773
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -0.2600466938996964
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -0.3998015389846878
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 70.73194516658887
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9273827366833101
  stderr: 0.0007894783554462397
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9025630171196475
  stderr: 0.0004912039105792995
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5558540016084238
  stderr: 0.0001986332845858626
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.0558540016084238
  stderr: 0.0001986332845858626
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.148280498292398
  stderr: 0.00009965335255769933
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.833900384286967
  stderr: 0.001957637556083398
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08520002976190476
  stderr: 0.00004217105406976912
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 67200000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: -1.217650436915592
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -0.3496181112387531
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 1.0762920480430693
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.06110685693902124
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.19520716175986869
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.6705149304722865
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9992251874980311
  stderr: 0.0006855113382699559
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.998664881609147
  stderr: 0.0003622042838707785
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.500757962752915
  stderr: 0.00020906889763414805
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0007579627529149535
  stderr: 0.00020906889763414805
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11526760218612431
  stderr: 0.000062426545159384
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6630547275142838
  stderr: 0.0016611389540987962
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08369863095238095
  stderr: 0.00002402180495618339
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 134400000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: -0.25474254603273344
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.7602583616355575
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5550447941287769
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.23452136708634144
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -2.3729805912645747
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 0.5601715568899209
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 64.03901072999089
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.99341097363811
  stderr: 0.0007155123331975113
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9854796236552157
  stderr: 0.0003612228211893311
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5315221804908637
  stderr: 0.00026551593553013976
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03152218049086375
  stderr: 0.00026551593553013976
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16065051031424987
  stderr: 0.000148444492299102
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.714941488521357
  stderr: 0.002137530394610632
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08599750744047618
  stderr: 0.000025286976828707255
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 134400000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 1.0566759311055045
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -1.0585968746400467
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.9026329024422689
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.19956483407706918
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.5154711643584141
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -1.2991274874094438
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0000371830131847
  stderr: 0.0005742241407659983
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.999825011459825
  stderr: 0.00018861377334762389
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.500411715888253
  stderr: 0.0002864208583865434
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.00041171588825295036
  stderr: 0.0002864208583865434
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11578869607976905
  stderr: 0.00007865483512430502
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6590263634878794
  stderr: 0.0020573250801421707
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08478644717261904
  stderr: 0.00001672063891842663
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 268800000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: 1.4843802998392428
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 0.5510198688553486
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.33870050821721
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.3347304129303249
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -1.260430485357049
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -2.282254542191164
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 68.24110447789319
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.998258192623428
  stderr: 0.000852268510027106
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9972230896907904
  stderr: 0.00024735184593359833
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5148262747302501
  stderr: 0.0003231141815223082
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.01482627473025011
  stderr: 0.0003231141815223082
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16781476060655864
  stderr: 0.00017819088452105395
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6734713056103614
  stderr: 0.0019480618571921721
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08614662946428571
  stderr: 0.000018568850539571467
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 268800000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: 0.3870300282306576
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: 0.04165137717577466
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -2.012822672926486
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.46788897458891104
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.02641996473495853
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -0.2462190754241685
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2774950454657683
  stderr: 0.0009774531099083369
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.0654250115056374
  stderr: 0.0011265881188812085
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.005814213859921091
  stderr: 0.0009909004459855754
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.0017789903897567072
  stderr: 0.0010276648174488959
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.005936636688358678
  stderr: 0.0010869003824224158
- name: spread_fit.elastic.amplitude
  value: -81.07606048196261
  stderr: 7.391707526807281
- name: spread_fit.elastic.exponent
  value: 2.039785307483478
  stderr: 0.03372917460947521
- name: spread_fit.elastic.chi2
  value: 42.746018091535205
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 6.232862986087935e-11
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0009248140753115
  stderr: 0.0007326791015482248
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -3.9727341468355295
  stderr: 2.2289651143123472
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.7983160253110198
  stderr: 0.20746133682949117
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.9621379536141323
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.3266488091030858
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.007986658119537
  stderr: 0.0008724106180906096
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -78.49251106605092
  stderr: 4.634308266118997
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9939435370286482
  stderr: 0.022002668771362734
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 90.71716793197844
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 1.6574884875461886e-21
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0008540392966707
  stderr: 0.0006155545458821976
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9999437227735523
  stderr: 0.000370800057928615
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.49991255933288736
  stderr: 0.0001590949062408807
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.0000874406671126371
  stderr: 0.0001590949062408807
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10551807218238755
  stderr: 0.00005578508612500805
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6531987489118334
  stderr: 0.0018165839730691117
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08280666666666667
  stderr: 0.00003654805441313233
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 67200000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9337157244746251
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.1351010730403581
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.5133714755810401
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.20720347024506694
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6336836895157932
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -1.537844848358179
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.1384522020149666
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0006136773402357
  stderr: 0.000784824120431274
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9997934582651409
  stderr: 0.00021997948804386243
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.4998189602179179
  stderr: 0.00031169072833406547
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.00018103978208211524
  stderr: 0.00031169072833406547
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10360438655287295
  stderr: 0.00007105874037109537
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6534100950980266
  stderr: 0.0023188323851071994
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08508920014880952
  stderr: 0.000018793966592022112
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 268800000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9042855734408
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.5971344077969274
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.06497691575659856
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 1.1913377540710828
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6264461857920431
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.5827600264479406
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 2.3235435321132862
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
  value: 1.0582977250474983
  stderr: 0.004493837621344232
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2251980496739914
  stderr: 0.004302066369367627
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5724006624506028
  stderr: 0.0001665517473076873
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07240066245060284
  stderr: 0.0001665517473076873
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3154919443212392
  stderr: 0.0013473052663336776
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0046263001843514
  stderr: 0.006150682751128131
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14692293898809525
  stderr: 0.00007172693546719093
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 134400000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: 2.1042322272347826
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.1605873059314828
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.3272683025389561
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.2024706063184785
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -0.6963064702552572
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.04399766730652558
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 63.07079723563672
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9710298876277611
  stderr: 0.007579630169635917
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1223454015966299
  stderr: 0.006551283141456457
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5837628655887811
  stderr: 0.00019422402770674188
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.0837628655887811
  stderr: 0.00019422402770674188
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17723185466436042
  stderr: 0.0011049391077567641
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9533736810099556
  stderr: 0.004465037747124144
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14481988095238096
  stderr: 0.00012527517992973116
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 134400000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: 0.8102899752405478
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.7311518667295382
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.52263200536966
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -1.2346078123989586
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.7598432141949839
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.9200645788950971
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.0872678374197372
  stderr: 0.008811661028175323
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
  value: 1.0055374454916435
  stderr: 0.0029021871705980067
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0875508004705743
  stderr: 0.0013043524962720353
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5577537104343135
  stderr: 0.00013604561298791152
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05775371043431354
  stderr: 0.00013604561298791152
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35474287211029115
  stderr: 0.0005486855051058064
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 29.32232603074098
  stderr: 0.42070699596978034
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.1565604408482143
  stderr: 0.00009686844975902554
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 537600000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: 1.018848899623957
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -1.8330295893659967
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 1.6835243686781907
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 1.554857593033627
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.5795641323477653
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -0.28194237446500275
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 80.77211309881567
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.986311422449971
  stderr: 0.0027342033262632796
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.025498044885503
  stderr: 0.001993033246721771
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.57074047009981
  stderr: 0.00014271809251920018
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07074047009981
  stderr: 0.00014271809251920018
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23676470551129133
  stderr: 0.0008693801462252005
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 45.02055067542784
  stderr: 0.6603182656371971
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.1486133984375
  stderr: 0.0001301729976285576
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 537600000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: 1.4033447112892272
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.3726561157153432
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 1.0857209034352542
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -0.17874117668084197
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -0.5816789593446299
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -0.9858146711120915
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.019226023041672424
  stderr: 0.003987299612837346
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
  value: 0.9088643212990768
  stderr: 0.0007132955565774703
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9210798427213583
  stderr: 0.0004338066171894723
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5246196895711026
  stderr: 0.0001389803251135033
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.02461968957110261
  stderr: 0.0001389803251135033
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.125768766887434
  stderr: 0.00006356229445524778
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8770833500364253
  stderr: 0.002606309365911952
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08873059523809523
  stderr: 0.000031354153376086366
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 67200000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: 0.5108003341601918
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.02239373673229494
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.05575508433098652
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -1.3777232979999363
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.4269866920457298
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.8332370415681845
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 111.11829682903648
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.788948574175185
  stderr: 0.0005203139520364817
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7556917686327587
  stderr: 0.00031316928991091577
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5670022729351425
  stderr: 0.0001335073347032859
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06700227293514249
  stderr: 0.0001335073347032859
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11804132181986739
  stderr: 0.00011222429643498406
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1725113280462256
  stderr: 0.0035147442602139816
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09035778273809524
  stderr: 0.00003574372968948219
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 67200000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: 0.14986069410575245
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -1.9932379529701778
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 1.1137895774381719
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.12746807613990518
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 0.37982471269316076
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.22818039011938454
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9443610483357968
  stderr: 0.0023892410139325342
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0808899385858834
  stderr: 0.0018549969750059677
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5602690718811365
  stderr: 0.00012336091122521137
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.060269071881136504
  stderr: 0.00012336091122521137
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3657067565165899
  stderr: 0.0008907581701560975
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.610811643929267
  stderr: 0.07327478870156272
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15190883556547619
  stderr: 0.0000520436902096077
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 268800000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9878632625137208
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.7256918628862717
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 1.404335669201931
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.32171562325710806
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: -0.010214087799065715
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -0.6417038733745631
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 70.83977568930243
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9414198409740697
  stderr: 0.0043669049816756535
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0565613346728013
  stderr: 0.00319995770133801
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5764226725096051
  stderr: 0.00016650091915269757
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.0764226725096051
  stderr: 0.00016650091915269757
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.2088139817872462
  stderr: 0.0008775212077394762
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.025225069758373
  stderr: 0.05674153952355488
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14281199032738096
  stderr: 0.00007802371156233314
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 268800000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: -1.1589825954146695
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -1.1964181324751189
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.12700449186219026
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -1.4157292302181097
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -0.09693033483408477
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -0.5408643170317119
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11991574712389175
  stderr: 0.0008829026898344943
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.002941207361727094
  stderr: 0.004977783818291128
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
