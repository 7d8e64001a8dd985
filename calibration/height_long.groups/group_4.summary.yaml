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
  value: 0.9088892020393916
  stderr: 0.0017419136215323764
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.909839031487694
  stderr: 0.0015520821525408961
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.508646847100351
  stderr: 0.00020090524083839152
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008646847100351018
  stderr: 0.00020090524083839152
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10743415818237691
  stderr: 0.00012799799740714326
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8364525883919486
  stderr: 0.005936456471126245
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.080679375
  stderr: 0.00015304966562789193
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
  value: -0.14386020510706393
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -0.6198664681866507
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.6696026541448934
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.45035547977643936
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.8970404993974573
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -1.3560856299466724
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 70.22132192771677
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7195599709459943
  stderr: 0.00121939929758577
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7026206421247145
  stderr: 0.0012443816397909849
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5380183464030697
  stderr: 0.00034867098366106106
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03801834640306967
  stderr: 0.00034867098366106106
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11105879515174118
  stderr: 0.0001643933789184445
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9691750655742473
  stderr: 0.005905105598698076
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08426104166666666
  stderr: 0.0001717561999239084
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
  value: -0.20320859070628972
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.23615860687412965
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 2.7097112427711414
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.432841893369886
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -1.566151241573868
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.3081579709538781
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6054910245854669
  stderr: 0.001115643417367881
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5806342635732455
  stderr: 0.0007606427060518749
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5724975310132638
  stderr: 0.000258446032503189
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07249753101326384
  stderr: 0.000258446032503189
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12529260583761487
  stderr: 0.00014484825944875983
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1500320878614216
  stderr: 0.003877867329299514
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08700333333333334
  stderr: 0.00010600941482597681
- name: sampled_collisions.main.lz_16.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: 1.1035859573010078
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.33515963059628784
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -3.176725453195083
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.15186252712808793
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.40486837186352176
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.2096723285172093
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.9003312127003782
  stderr: 0.0018316939080530398
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9073942544233508
  stderr: 0.0013023291040396186
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5252816189820703
  stderr: 0.0002916246780989225
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025281618982070264
  stderr: 0.0002916246780989225
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12009097833215497
  stderr: 0.00015274518988447628
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9237557646143342
  stderr: 0.005482194887554292
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08709510416666667
  stderr: 0.00007005904494971276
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
  value: 1.2992922749455247
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.8954162183801332
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.1874818338968443
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.8005799203328612
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9024742589251361
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.1250371356555258
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 64.27999846198408
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8374121059958136
  stderr: 0.0011971554276357839
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.81977063381853
  stderr: 0.0011027301787526452
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5427098105102294
  stderr: 0.0005634827100014827
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042709810510229373
  stderr: 0.0005634827100014827
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11359158413730465
  stderr: 0.00014019809639298261
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0704395489228447
  stderr: 0.013147198938379288
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08807479166666667
  stderr: 0.00007885665333878716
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
  value: 0.21088178946363872
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 0.1605755847157831
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.33052705224617757
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 1.493739276145727
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -0.7221866715320245
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.7495445796922945
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7867376691340151
  stderr: 0.0014491634417605136
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7590405959502102
  stderr: 0.0011322362003851124
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5642672986617726
  stderr: 0.0002780944871766719
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06426729866177261
  stderr: 0.0002780944871766719
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.124575538374435
  stderr: 0.00017658104857897622
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.217262844305631
  stderr: 0.00330192213967311
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.089365
  stderr: 0.00015668012226918165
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
  value: -0.5278210252716363
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.438725891257007
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 1.193283770609305
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.938655420624763
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.5749961505045583
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.6026614533554422
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8726663256732753
  stderr: 0.0011733875282873717
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9176261876873618
  stderr: 0.0008475811531306398
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5555772931007537
  stderr: 0.0002819533932016139
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.055577293100753655
  stderr: 0.0002819533932016139
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.1744755545719535
  stderr: 0.0002947625555871532
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6336159014851366
  stderr: 0.018306254597573145
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10056666666666667
  stderr: 0.00009004972722343957
- name: sampled_collisions.main.lz_64.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: -1.3751301373441773
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.7425222203120431
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 2.0632034680319364
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -0.5438505253840641
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.8476997643460802
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.6766553572125172
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 85.31957609275459
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.853299904220001
  stderr: 0.0011875590619303555
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8684501873697043
  stderr: 0.0009978555376947548
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5636195818213204
  stderr: 0.00028608503822744855
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06361958182132044
  stderr: 0.00028608503822744855
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.1609955007062587
  stderr: 0.00016543246460271188
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.749589962688349
  stderr: 0.029002485717374713
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09927854166666666
  stderr: 0.00012106840332526964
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
  value: -0.4040343518699596
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.12266128936714929
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.36912491045576457
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 1.6495334107694821
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.2780279557935936
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 0.21705535183816432
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8243537247273307
  stderr: 0.0019368646618844975
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8193981261786556
  stderr: 0.0009642254552784355
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5740555904104345
  stderr: 0.00036647494951751213
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07405559041043452
  stderr: 0.00036647494951751213
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13564908971957182
  stderr: 0.00014474092803571238
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6663678550549466
  stderr: 0.027384108577045332
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09561296875
  stderr: 0.000060869629862992746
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
  value: 0.10541017157895276
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 0.7753323084820704
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -1.433283881768179
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.1707352875308148
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -0.43331659937602685
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.43849256814935683
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9523852120380824
  stderr: 0.006949617955462174
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0902504471592769
  stderr: 0.004942466679024376
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5637466492864374
  stderr: 0.00044871020228132304
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06374664928643736
  stderr: 0.00044871020228132304
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3510368662526994
  stderr: 0.0009265158139379288
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.5333097836192335
  stderr: 0.15189597788025444
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14978841145833333
  stderr: 0.00011551016483153542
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
  value: -0.6544717425013854
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.8128674643024555
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.06981126826313751
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -1.583534436687727
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -0.4333305130267235
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.20180807727330108
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 57.05551209946778
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9914006513626852
  stderr: 0.010101158020482507
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0955632942279578
  stderr: 0.010585791858603776
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5676975562221592
  stderr: 0.0003241390279046671
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06769755622215923
  stderr: 0.0003241390279046671
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3151911487588334
  stderr: 0.003871915498474004
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.1945038857724
  stderr: 0.18663260049598662
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14862848958333333
  stderr: 0.00019432653815657717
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
  value: 0.6160594537269993
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.041490387732953174
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.8986915917626551
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.11022930300399138
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -1.496602442165818
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: -0.6261495580607578
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9322136756124854
  stderr: 0.008821202370353004
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0556559248261814
  stderr: 0.006957805294542059
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.576920321546154
  stderr: 0.00037503863595946164
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07692032154615402
  stderr: 0.00037503863595946164
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20130410992386766
  stderr: 0.003890406245061357
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.8101295995285085
  stderr: 0.1613450983050241
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14254697916666667
  stderr: 0.0003176931787954765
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
  value: -0.9379260120151043
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.9752174431218494
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.18970663244564012
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.6081129510119271
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 1.5875560016737371
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 1.2123664929910136
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.2398984421027928
  stderr: 0.15383159926474177
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.7565718241470325
  stderr: 0.1882543521419822
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5463272596929852
  stderr: 0.00023585661071450317
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.046327259692985234
  stderr: 0.00023585661071450317
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.4913859535303037
  stderr: 0.023864102188119258
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.342439344891026
  stderr: 0.12051026736038337
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19528856770833333
  stderr: 0.0012886443606568
- name: sampled_collisions.main.lz_256.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: 0.6054957885539493
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: -1.3710879972863672
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: -0.1258944855057955
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: 0.7631162014807036
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.4358979936792498
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: 0.26390092744660526
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 31.36518382034588
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.164887296805892
  stderr: 0.19592353139530044
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.433438565379716
  stderr: 0.2013569518983148
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5460541105108364
  stderr: 0.0002913211795948854
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04605411051083641
  stderr: 0.0002913211795948854
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5313997120089607
  stderr: 0.025550331214608542
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.250957965827612
  stderr: 0.05779445967407109
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.1950139453125
  stderr: 0.0011875898474386511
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
  value: -0.37646877262011513
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 0.5046980874541718
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.6729639633914936
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.536900870406303
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 1.1384632634150986
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.8109996537368718
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.5394047630910563
  stderr: 0.11992465807063953
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 3.1320928136983053
  stderr: 0.1961798384793642
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5499220007507656
  stderr: 0.0007941758474286825
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.04992200075076558
  stderr: 0.0007941758474286825
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3938295001613379
  stderr: 0.023717825445601692
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.3855056228528353
  stderr: 0.1174883174328212
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.19698522135416666
  stderr: 0.0014872784195372611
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
  value: 0.23335552346578284
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: 0.18168152670258908
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.1759495131499077
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -0.1343274601491009
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 1.0743866980069314
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.3329864912442352
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3033981774539247
  stderr: 0.0020685558487979782
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11359354356636309
  stderr: 0.0023356320886932934
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.048312600945944584
  stderr: 0.0022645712640580106
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.020171536425596992
  stderr: 0.011229906543938987
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: 0.2995063209882636
  stderr: 0.1950540554454275
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: 0.007620899076825424
  stderr: 0.039240539376811295
  headline: true
- name: spread_fit.main.amplitude
  value: -5.76712577153009
  stderr: 9.346234607101131
- name: spread_fit.main.exponent
  value: 1.1144659165976958
  stderr: 0.5597014010471925
- name: spread_fit.main.chi2
  value: 2.4564899165986325
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.11704006677973708
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8599150254057609
  stderr: 0.014034757111225362
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.39685372552237225
  stderr: 0.280272871219867
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.7396519075910549
  stderr: 0.3479961663537629
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 428.3261836072147
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 9.77577061279789e-94
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8595832386027282
  stderr: 0.001764039133029943
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -196.49243255523075
  stderr: 73.10537845057911
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.613788710744826
  stderr: 0.13764209741047406
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 315.2766060411359
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 3.4558498230574303e-69
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9715653810284873
  stderr: 0.0017714724267109902
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9713586231857689
  stderr: 0.0015068604970618908
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5018967966485075
  stderr: 0.000417190699601861
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0018967966485075038
  stderr: 0.000417190699601861
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11318419780000633
  stderr: 0.0001452363738767092
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7089404692189667
  stderr: 0.0055193037990490836
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07765354166666667
  stderr: 0.00016722390105878245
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
  value: -0.7981482913663321
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -1.2615407998982051
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: -0.29964452865259944
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -0.34300334021588386
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.4078528321272172
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 1.7242014877825997
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 27.53828200688494
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6976537124874407
  stderr: 0.001507730060505213
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6674489829053498
  stderr: 0.001022912430613699
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.574940728701363
  stderr: 0.0004678402421995325
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07494072870136304
  stderr: 0.0004678402421995325
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.1303781780211016
  stderr: 0.00018624751598794197
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9413817473768292
  stderr: 0.006694051094777464
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08342145833333334
  stderr: 0.00013278512206144562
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
  value: -1.6872413221094889
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -1.7846215758004351
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -0.7598870684651805
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.014937304314440633
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 1.0009723469199303
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -0.0891800636794923
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.994020140150134
  stderr: 0.0013723027847769775
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9914409058651793
  stderr: 0.0008811169921916419
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5011843848021801
  stderr: 0.0005331495510502902
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.001184384802180083
  stderr: 0.0005331495510502902
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11444284201560749
  stderr: 0.0001418509590074013
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6880184464220306
  stderr: 0.004740665417304322
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08170552083333334
  stderr: 0.0000656444958758134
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
  value: 0.5680737689077643
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -1.1878044234771705
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.19623915046805984
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.5729012275297133
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -0.03383311383837412
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -1.1763062935062574
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 27.533746727536897
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9281444320938654
  stderr: 0.0024645877047316743
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9026149449980587
  stderr: 0.0011024571553406009
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5560265984877745
  stderr: 0.0005052989178759529
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05602659848777447
  stderr: 0.0005052989178759529
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14802647002668307
  stderr: 0.0002506470813508761
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8366221389381203
  stderr: 0.0028333456842537723
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08519010416666667
  stderr: 0.0000824105812760109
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
  value: -0.6504636897204528
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -0.538920551752936
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 2.127535288264335
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.5210120047838103
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -1.2930445435888438
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -0.21825118749568853
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9984914667746347
  stderr: 0.0026321582341539123
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9985400801046542
  stderr: 0.0015150500823839762
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5011233231115079
  stderr: 0.0005854065953768281
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.001123323111507868
  stderr: 0.0005854065953768281
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11504093290646909
  stderr: 0.00016298765741438708
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6586901211359286
  stderr: 0.004423140275388937
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08365546875
  stderr: 0.000055197406684889676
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
  value: 0.6505994958063893
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 0.1786799742464592
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -1.0166610216528642
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -0.5685313328913546
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -1.7692982817495682
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 0.9838246767611298
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 22.139059146590238
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9905692554279265
  stderr: 0.0014736523267497527
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9843732591427643
  stderr: 0.0012597522801600315
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5313407761046062
  stderr: 0.0007934495740449232
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03134077610460617
  stderr: 0.0007934495740449232
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16123843005108723
  stderr: 0.00045546045351404655
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.715733804589412
  stderr: 0.004467666787688504
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08599598958333333
  stderr: 0.00003506070570735022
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
  value: 0.3955560099571154
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.5712827169829494
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.24462038332595581
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.3051295468863581
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -1.1773663532438239
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: 1.3988239067399137
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 0.9971441444219462
  stderr: 0.0013556117807233766
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9992919482557728
  stderr: 0.00037393483642553433
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5027361927895213
  stderr: 0.0003119412830258755
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.002736192789521308
  stderr: 0.0003119412830258755
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11569595130650843
  stderr: 0.0001626093694699102
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6567432180550531
  stderr: 0.007505199584194133
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.084814609375
  stderr: 0.00005179842367324977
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
  value: 1.3324219330076665
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 0.23319055737298755
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 1.4822945635208185
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.882332845942916
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6345777304811682
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -0.6108680933846626
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 25.234927930901303
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9968207333665482
  stderr: 0.0017572835307821714
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9971699777181947
  stderr: 0.0006667858508414974
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5156946504409117
  stderr: 0.0007420652572058781
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.015694650440911673
  stderr: 0.0007420652572058781
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16814843321733633
  stderr: 0.00023467037152316662
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6774738328524387
  stderr: 0.005542644763098716
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08610458333333333
  stderr: 0.000048061827224015435
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: 0.7611774377270222
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.7635556826390746
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.181208001741287
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -1.0063839408758946
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -0.8290357302808364
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -3.282447395271457
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27391166854104665
  stderr: 0.0023262339723141303
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06587570805626852
  stderr: 0.0028208877126573452
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.00792221134670823
  stderr: 0.0030166054017320863
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.0003234110553980152
  stderr: 0.002219398276018583
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.014456204468048739
  stderr: 0.006544771373609773
- name: spread_fit.elastic.amplitude
  value: -47.883065217839956
  stderr: 14.751794642787877
- name: spread_fit.elastic.exponent
  value: 1.8438653138473433
  stderr: 0.11815675291895548
- name: spread_fit.elastic.chi2
  value: 1.2988111598708862e-28
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 0.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 0.9975035471291116
  stderr: 0.0013234457561888617
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -88.28754745826919
  stderr: 193.7741492874674
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 2.933106870112402
  stderr: 0.800476756760369
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.3496008366446186
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.5543391737629818
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0137557474808625
  stderr: 0.003745661445201008
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -58.750528695200124
  stderr: 12.519144244244687
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.884516925321718
  stderr: 0.08055188229933262
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 3.00979537993905e-27
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0034922334458882
  stderr: 0.000741225877776828
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0009516881249028
  stderr: 0.0007648036553072846
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5006309028370847
  stderr: 0.00044537021324233086
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.0006309028370846681
  stderr: 0.00044537021324233086
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10541722990554175
  stderr: 0.00016134917944997783
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6566252638243371
  stderr: 0.005509317742858138
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08287375
  stderr: 0.00007767661008288309
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 4.931423019379426
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.6489361951475308
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 1.882933448182823
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.02849589122380343
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6158404256969998
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -2.4489188142284677
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 5.454563875708093
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0022648922132382
  stderr: 0.001978935842975852
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9988630950301157
  stderr: 0.0005439117819355511
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.4997577662057264
  stderr: 0.0006815255753374273
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.00024223379427362746
  stderr: 0.0006815255753374273
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10371970188339133
  stderr: 0.0002183277687979104
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6648852794818433
  stderr: 0.0031043291156675765
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08514205729166667
  stderr: 0.00009348553502559408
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
  value: -0.010967237138127488
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.046273360686107365
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -1.0298106084301504
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.526321944922921
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.9837471709226153
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.6821711060130048
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.7749031150126933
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
  value: 1.0532089746402993
  stderr: 0.009131279921046113
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2208527115218815
  stderr: 0.01090764100234497
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5727224321758787
  stderr: 0.00038431809461564163
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.0727224321758787
  stderr: 0.00038431809461564163
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.31548135012622014
  stderr: 0.003430459498573467
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.9915558978747989
  stderr: 0.02389926556220591
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.1465603125
  stderr: 0.00013104454701013418
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: 3.065513781583623
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.8468492006746475
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 1.7522524550038103
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -0.14537676038072747
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.7647174230686452
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: -0.3720586347734433
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 28.96328291062845
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9736541914116259
  stderr: 0.02163476191017229
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1311658368864197
  stderr: 0.015634918003775106
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5835558459713481
  stderr: 0.0005519200821199095
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08355584597134813
  stderr: 0.0005519200821199095
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.18192816470431625
  stderr: 0.002319739983182135
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9555773056030985
  stderr: 0.010955819287902692
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.1445796875
  stderr: 0.0002728647459472425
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
  value: 0.3941947094691896
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.7223310688451636
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.7330533328917224
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -1.6094512851148428
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.6028981352809449
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 1.1495558326032995
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.07955478322867338
  stderr: 0.023482827681229994
- name: spread_fit.lx_24.points
  value: 0.0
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
  value: 1.0051756541495618
  stderr: 0.008038349012847947
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0866885030490352
  stderr: 0.0035692646509725987
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5575581680878263
  stderr: 0.0004506253966649759
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05755816808782632
  stderr: 0.0004506253966649759
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3546860652735181
  stderr: 0.001385825602507899
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 27.97976650615387
  stderr: 1.491589753998504
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15626127604166667
  stderr: 0.000319764111935988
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
  value: 0.7021133733724584
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: 0.4167807179031259
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.07782158625526052
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: -0.7523646525334459
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.0623489149789492
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -0.07480142223068743
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 42.267284731802945
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9850317257883149
  stderr: 0.006744114873790549
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0230894361136094
  stderr: 0.0061105880868172445
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5707069465915573
  stderr: 0.00038655301422505054
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.0707069465915573
  stderr: 0.00038655301422505054
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.24019494241064415
  stderr: 0.0014459202375093115
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 46.5097998926424
  stderr: 2.02985408292215
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14876893229166666
  stderr: 0.00041360059251581503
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
  value: 0.254946738630594
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0829755070969802
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.128132772131384
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -0.8884516922653196
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 0.3107819607844394
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.39504231166519616
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.0201439283612469
  stderr: 0.01049276609303936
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
  value: 0.9094434547018472
  stderr: 0.0025569793884061237
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9200969806038477
  stderr: 0.0014923537178239833
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5249355343072283
  stderr: 0.0004279776248401373
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.02493553430722828
  stderr: 0.0004279776248401373
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12579975675058488
  stderr: 0.00012745237183096875
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8783233058078589
  stderr: 0.008376723861024303
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.0887475
  stderr: 0.000088907193675774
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
  value: 0.6643863598989966
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.798561024185548
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.642886571844882
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -0.4975277336058281
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.16741751142211872
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: -0.5513985816622312
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 81.18843686209415
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7887648024232881
  stderr: 0.001484288224322043
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7558444970568626
  stderr: 0.000821799439114235
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5666512907721014
  stderr: 0.00032508971883081077
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06665129077210141
  stderr: 0.00032508971883081077
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11821869896192674
  stderr: 0.00033595608383441336
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1778838260268756
  stderr: 0.010305490260607394
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09033385416666667
  stderr: 0.00007981873336462149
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
  value: -0.1453858964673933
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -2.540947867678163
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.6475322989607493
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.47204666885662616
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.2052412837062501
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 1.7466077697845503
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9430385304825195
  stderr: 0.006635907923190272
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0842669165121972
  stderr: 0.0023856407262477417
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.560542586729566
  stderr: 0.00024128870118974183
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06054258672956603
  stderr: 0.00024128870118974183
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36492050154105554
  stderr: 0.0019461195942950668
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.7277748294496025
  stderr: 0.13693564223747287
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15179421875
  stderr: 0.00012313391156765625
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
  value: -0.4497722662746486
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -0.07605504575023879
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.6529901699065295
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.5748692401772605
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 0.19449724381342576
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -0.6605969138559391
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 86.2429375046993
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9340296172314025
  stderr: 0.011494693426886964
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.049463141976105
  stderr: 0.010947623900988416
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5761750381987376
  stderr: 0.00041906961078806926
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07617503819873761
  stderr: 0.00041906961078806926
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20636123295832057
  stderr: 0.0025725875426626985
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.84946052263632
  stderr: 0.12500882076315967
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.1429409375
  stderr: 0.0001327171926941161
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
  value: -0.15027436943646333
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.16168262969256114
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.4392136225218878
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -0.30716534071709495
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -1.420390702638431
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -0.9398526328359061
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.12067865227855912
  stderr: 0.0029565613684811006
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.009008913251116968
  stderr: 0.013272650486740686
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
