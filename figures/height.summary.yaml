target: height
quality: paper
seed: 2007103205
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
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
  value: 0.9113118069073711
  stderr: 0.002453273358880363
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9120160314143109
  stderr: 0.0016509506462919013
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5088835043817562
  stderr: 0.0003819819388090624
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008883504381756224
  stderr: 0.0003819819388090624
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10755188147410023
  stderr: 0.00019890851800297114
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8282097922159797
  stderr: 0.009881743454565418
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08066125
  stderr: 0.00018983932655645248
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
  value: 1.6898038882722528
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 0.7534678788859188
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.9769466977758833
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.34110262445995254
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.9635203980744607
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.9282786494854027
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 40.42193247986907
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7210236350248782
  stderr: 0.0022486656950999615
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7038926076291275
  stderr: 0.0017821222512845235
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5379111897327818
  stderr: 0.0005036712989528347
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03791118973278185
  stderr: 0.0005036712989528347
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11097206753605364
  stderr: 0.00019837730126289136
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9801205581521492
  stderr: 0.007603930394562544
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08413125
  stderr: 0.00021355432889288124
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
  value: -1.2093721250563192
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -1.8040618015545904
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -1.5937777222204157
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -0.7295192193145634
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.0056590896223104835
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.03660573675896597
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6017662232491332
  stderr: 0.0013533673857380284
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5779851861613112
  stderr: 0.0010540264140283533
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5720785281622552
  stderr: 0.0003444081564636307
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07207852816225524
  stderr: 0.0003444081564636307
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12572849793127183
  stderr: 0.0002892827248929589
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1260864798180839
  stderr: 0.009167378713112592
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.0872775
  stderr: 0.00020269743461622794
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
  value: 1.6128829126148163
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 1.8222019428802818
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.8581465567366606
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.7610646827376083
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.046456837494301594
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.45936907506877867
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8980966808440656
  stderr: 0.003012857615346679
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9060391870869434
  stderr: 0.0018206505559906795
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.525283861027651
  stderr: 0.0006379170044537931
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02528386102765101
  stderr: 0.0006379170044537931
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.11987055116794551
  stderr: 0.00023780995834013185
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9359080072894649
  stderr: 0.01172431838309422
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08681708333333334
  stderr: 0.0001786235631567538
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
  value: -0.19790430359326194
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -0.18786580168484426
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.6600693968169853
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -1.0580831388389123
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -1.5580874390203918
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.0881879232709821
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 43.35904135726992
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8349098946331575
  stderr: 0.001941552180371571
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8179966242348232
  stderr: 0.0017018630534812696
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5429792061907791
  stderr: 0.0005785743047512144
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04297920619077911
  stderr: 0.0005785743047512144
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.113514216280391
  stderr: 0.00018043877375100426
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0532951744164984
  stderr: 0.010585042148548864
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08817770833333333
  stderr: 0.0001385893610468364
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
  value: -0.3098209519297526
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.510399419510734
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.04217969786339016
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.5018346438651042
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.252697624129697
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.4941520346604817
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7815351946500494
  stderr: 0.002139711924043099
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7570033199719738
  stderr: 0.0009824776209448908
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5647117873213414
  stderr: 0.0008054474666582514
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06471178732134142
  stderr: 0.0008054474666582514
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12420653679360699
  stderr: 0.00036149678232025615
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2083946587966958
  stderr: 0.009529700051680407
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08935375
  stderr: 0.00018166306698778211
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
  value: 0.8096638807604941
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.5093338389760793
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.0022539194710094242
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.013294144997369192
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.7877317631407043
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 1.6441542163629876
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8690064258523347
  stderr: 0.0029295209932784705
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9133768629044073
  stderr: 0.001647833681588722
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5560045759375677
  stderr: 0.00047878324615804565
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05600457593756769
  stderr: 0.00047878324615804565
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17387999849363597
  stderr: 0.00043195829022294336
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6892280850503725
  stderr: 0.041673902086807275
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10044385416666667
  stderr: 0.00010945537721233454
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
  value: 1.1670698483423405
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 1.3721351052232753
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -1.9426297914409811
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 0.07869007867467796
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.6123224280154728
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -1.237688532466278
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 43.38541296313038
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8462543321364956
  stderr: 0.002968967158581031
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8657246034064295
  stderr: 0.0013675801653760505
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5628038215034946
  stderr: 0.00044101683148076295
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06280382150349462
  stderr: 0.00044101683148076295
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16149433857344442
  stderr: 0.00048198310299762086
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.733590253850321
  stderr: 0.025667672665615253
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09925177083333334
  stderr: 0.00010258549604521388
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
  value: -0.07291160495221109
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -1.2257085627267057
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.565694729672657
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.006459876536535409
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.3209190348579136
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 0.5779249185490691
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8217475163554679
  stderr: 0.00395403636771963
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8177899882349865
  stderr: 0.0021868452271127377
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5739915213359407
  stderr: 0.0007296744472825849
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07399152133594067
  stderr: 0.0007296744472825849
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1353309869855849
  stderr: 0.00046908289618749764
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6538498413982268
  stderr: 0.027094028747506257
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09556947916666667
  stderr: 0.00017948071434813453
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
  value: 0.9362108359747469
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 1.3509667548342745
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 1.5156390744930486
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.07476797045762112
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.015933911581267043
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.04146173040123746
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9541363335482591
  stderr: 0.011640018983123453
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.083106079491366
  stderr: 0.008566490228732787
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.56327741964381
  stderr: 0.0005868972302231377
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06327741964380995
  stderr: 0.0005868972302231377
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3532538836259699
  stderr: 0.0036806446260703417
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.562704664926766
  stderr: 0.23450669113480485
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14965333333333333
  stderr: 0.0002553475413982836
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
  value: -0.34202587407446944
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.12832216203126437
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.28153789828161746
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.39084105951994896
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 2.427101014983248
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 2.483475005099422
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 17.131714073477408
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9766268940181081
  stderr: 0.010529929916552598
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0939106428924326
  stderr: 0.010721028461859678
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5678093842412704
  stderr: 0.0004609253852918665
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06780938424127037
  stderr: 0.0004609253852918665
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31131331905952436
  stderr: 0.00275778782659674
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 5.961254129099965
  stderr: 0.24044577717298085
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.148175625
  stderr: 0.00027365123260544887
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
  value: 0.7385914335742626
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.24046539787701673
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.06753032126421113
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.9942141990640475
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.34999993252529515
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 1.1036161224264798
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9457142985112331
  stderr: 0.011043736076746262
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0522081211377028
  stderr: 0.008189049589052253
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5774008246338711
  stderr: 0.0006454971170959659
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.0774008246338711
  stderr: 0.0006454971170959659
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.19985858601739656
  stderr: 0.0033874776400228644
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.883944832795374
  stderr: 0.229583036896918
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14194963541666666
  stderr: 0.0003068976048545368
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
  value: 2.1534222016398905
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 1.4199311827938867
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 1.5106836692483654
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 0.252868307968858
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -1.3853784852395
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -0.0948022780050555
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3095455836582379
  stderr: 0.0028018125301617746
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11656148619401618
  stderr: 0.0036953589985608565
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04725890949686673
  stderr: 0.004921025995390465
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.008422035037025988
  stderr: 0.016045377791136652
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.003230982295458984
  stderr: 0.012461234316424395
  headline: true
- name: spread_fit.main.amplitude
  value: -16.05489005630091
  stderr: 5.146351780857865
- name: spread_fit.main.exponent
  value: 1.4280159280912965
  stderr: 0.12878838439078627
- name: spread_fit.main.chi2
  value: 0.5717779033450702
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.44955328866901634
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8667621124395805
  stderr: 0.01695562780882741
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.5809161687727716
  stderr: 0.8054407758422473
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.9181813705629261
  stderr: 0.6250902722064686
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 66.77535146203743
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 3.042790330999779e-16
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8674030935333513
  stderr: 0.004903605965200049
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -47.048613659269094
  stderr: 24.460777470450015
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.0827704362875483
  stderr: 0.19760179298567362
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 131.67825199074457
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 1.7594468981432247e-30
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8722689359367963
  stderr: 0.00836857355768101
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -19.057502287858895
  stderr: 4.79074246942478
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 1.5348447652236217
  stderr: 0.10098587216103046
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 81.54807365355335
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 1.7104979330363565e-19
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.972321715442916
  stderr: 0.0028493305510514195
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9722029646871233
  stderr: 0.0022400699380070656
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5006064143918016
  stderr: 0.0005700202879263993
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0006064143918016462
  stderr: 0.0005700202879263993
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11342952317850853
  stderr: 0.0002303043025804887
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7268381822183024
  stderr: 0.006141939953478683
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07785833333333333
  stderr: 0.00027418397446213344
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
  value: 0.8531293845080323
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9931498828602245
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 1.2162693693013713
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.060010687038756616
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.024336437606301328
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -1.119811755906766
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 17.81479039735216
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_5
  value: 0.8025647291046445
  stderr: 0.0031486208652212805
- name: bulk_gamma.elastic.lz_16.ratio_5
  value: 0.7804196687384587
  stderr: 0.0025068695290173283
- name: heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: 0.5358633992409989
  stderr: 0.00048331310059597683
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_5
  value: 0.035863399240998906
  stderr: 0.00048331310059597683
- name: peak_area_fraction.elastic.lz_16.ratio_5
  value: 0.11735693057643032
  stderr: 0.00025136919161346136
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: 0.8246981844243036
  stderr: 0.005330188641255863
- name: recollision_fraction.elastic.lz_16.ratio_5
  value: 0.0813675
  stderr: 0.0002540865083071191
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
  value: 0.048068688792023896
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_5
  value: -0.16844302197553215
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: 2.61205961004663
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_5
  value: -0.1742831447347363
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: -0.6850680952794063
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_5
  value: 0.3333474431211275
  stderr: 1.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6940296712186762
  stderr: 0.0024817861905518882
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6661136777801184
  stderr: 0.0019070060775743477
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5748442252747077
  stderr: 0.000623022817250759
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07484422527470769
  stderr: 0.000623022817250759
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13062531080663484
  stderr: 0.0002692617449125154
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9247945791017795
  stderr: 0.009210985922522959
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08322333333333333
  stderr: 0.00015278646439951317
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
  value: 0.9895213763858556
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 0.9920749334991431
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.7756927137083431
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.1419911278908971
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.28328714915321235
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -0.23399803269145802
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9928111440139102
  stderr: 0.00289233467371921
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.990190044706195
  stderr: 0.0011925007033660822
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5011975330044434
  stderr: 0.0009579010922040107
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.001197533004443363
  stderr: 0.0009579010922040107
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11452741258630883
  stderr: 0.00022126033899280353
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6847975070040273
  stderr: 0.006887424406917864
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.081276875
  stderr: 0.00014153734906573444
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
  value: -0.01127932677849939
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.9974118712309229
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.41611822936908666
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 1.4259699376534483
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -0.8220079158762449
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -0.38638338012719187
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 19.88988287111397
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_5
  value: 0.9586512898368378
  stderr: 0.0034382058081563953
- name: bulk_gamma.elastic.lz_32.ratio_5
  value: 0.9411579810148666
  stderr: 0.0023166866764794012
- name: heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 0.5276064613274754
  stderr: 0.0007316780085558651
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_5
  value: 0.02760646132747535
  stderr: 0.0007316780085558651
- name: peak_area_fraction.elastic.lz_32.ratio_5
  value: 0.12305491971088428
  stderr: 0.0001825673074669301
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 0.7570948219754579
  stderr: 0.005713084753530908
- name: recollision_fraction.elastic.lz_32.ratio_5
  value: 0.08308166666666666
  stderr: 0.000142338277301593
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
  value: -0.7718910616716418
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_5
  value: 0.16226279473380248
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 0.31498728064887005
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_5
  value: -0.013394741325480347
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 1.5767238505845282
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_5
  value: -0.18113008048699436
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9233681323516614
  stderr: 0.003197280759218928
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.8990105542179374
  stderr: 0.0016876658982445374
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5557787951089959
  stderr: 0.0005634296268527529
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05577879510899586
  stderr: 0.0005634296268527529
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14832548079849842
  stderr: 0.0003245739032788388
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8273789407959488
  stderr: 0.011228920551722395
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.0851675
  stderr: 0.00015228977617005654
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
  value: -2.0171893217265975
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -2.887394374663621
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 2.0459694939034123
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.06349626464585324
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -0.2158928052441038
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 1.4986528879794256
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9980867301924387
  stderr: 0.002847571007134428
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.998945586053923
  stderr: 0.000923840561901504
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5021073405920151
  stderr: 0.0007995625805732273
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0021073405920151167
  stderr: 0.0007995625805732273
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11534372562742756
  stderr: 0.000199841006363337
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6632603751628987
  stderr: 0.009143987071321852
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08373770833333333
  stderr: 0.00010787304727643372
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
  value: 1.1230420559066165
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 0.3686988814830454
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.654274586200401
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 1.0700274477838274
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -1.15888563649886
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.2616874453751658
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 19.880982857943142
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_5
  value: 0.9972277944620284
  stderr: 0.0031013971072984385
- name: bulk_gamma.elastic.lz_64.ratio_5
  value: 0.9922602735496028
  stderr: 0.000998049796681188
- name: heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.5156927334752023
  stderr: 0.0007333444344250032
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_5
  value: 0.01569273347520228
  stderr: 0.0007333444344250032
- name: peak_area_fraction.elastic.lz_64.ratio_5
  value: 0.12726874109108655
  stderr: 0.0003552775213495508
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: 0.6800283835133099
  stderr: 0.0072218000606483436
- name: recollision_fraction.elastic.lz_64.ratio_5
  value: 0.08481614583333333
  stderr: 0.00008397264749083698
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
  value: 0.3635462983732971
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_5
  value: -0.6507206990113973
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.5677655540023477
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_5
  value: 0.26215312926653794
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: -0.20432931581294317
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_5
  value: 0.36068291499104843
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9918357674919275
  stderr: 0.0026127187914369177
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9830898019708394
  stderr: 0.0011259626133496834
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5309198991951044
  stderr: 0.0009540997656539157
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.030919899195104406
  stderr: 0.0009540997656539157
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16101194516789413
  stderr: 0.0003622591257742974
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7171742213555385
  stderr: 0.00895314809084902
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.0859946875
  stderr: 0.0000749453842422131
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
  value: 0.6954935521272443
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.14430441565407445
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5419098263357587
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.39182513432745136
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.6534541394794445
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -1.9182569141472574
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2782920442242398
  stderr: 0.0037786171127502503
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06944301166224887
  stderr: 0.004311403961364555
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.006250962700511176
  stderr: 0.0038645776125988424
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.021164372653005623
  stderr: 0.009612665608323417
- name: spread_fit.elastic.amplitude
  value: -35.72841464249225
  stderr: 14.659234919040747
- name: spread_fit.elastic.exponent
  value: 1.7246455104690233
  stderr: 0.15781130062450768
- name: spread_fit.elastic.chi2
  value: 1.327416041289694e-28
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
  value: 0.9999161043116858
  stderr: 0.005838739693494253
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -6.278519960252741
  stderr: 21.1813410561128
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.957476441722261
  stderr: 1.279021855995852
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 2.6390209266622443e-28
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.limit
  value: 1.009891789003417
  stderr: 0.006248815738818151
- name: centre_gamma_fit.elastic.ratio_5.amplitude
  value: -55.56822669553131
  stderr: 29.45916548431719
- name: centre_gamma_fit.elastic.ratio_5.exponent
  value: 2.0165519912287233
  stderr: 0.20003975637822793
- name: centre_gamma_fit.elastic.ratio_5.chi2
  value: 2.941443199980033e-29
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
  value: 1.0209760235499947
  stderr: 0.006591762317181235
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -41.156910075367094
  stderr: 11.216479074390035
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.7439842339398997
  stderr: 0.1045369071587379
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 1.9517355194370296e-28
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.9984880630837707
  stderr: 0.002867539793919542
- name: bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.9998213264851235
  stderr: 0.002014076832716811
- name: heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: 0.49973141883252975
  stderr: 0.0006635400806928101
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_16.ratio_1
  value: -0.00026858116747024985
  stderr: 0.0006635400806928101
- name: peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.10871016294707149
  stderr: 0.0001916155087401031
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: 0.6578701515764491
  stderr: 0.004941784654579712
- name: recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.07968041666666667
  stderr: 0.00019351855949848937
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
  value: 0.8247642343533214
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.9021425826447623
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: 0.25735883096635714
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.08960088372087961
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: 2.8611498536798488
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: -1.130955723173716
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_16.ratio_1
  value: 1.7906524323642736
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_64.ratio_1
  value: 0.9997385850827596
  stderr: 0.0022822420343376437
- name: bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: 0.9998524356890777
  stderr: 0.0011338106912756488
- name: heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: 0.5005826806714985
  stderr: 0.0007435532479310434
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_64.ratio_1
  value: 0.00058268067149847
  stderr: 0.0007435532479310434
- name: peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.10413799911588432
  stderr: 0.00018943282446664736
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: 0.6510190843634791
  stderr: 0.00629734012862643
- name: recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.08416020833333333
  stderr: 0.0000874875487172635
- name: sampled_collisions.elastic_maxwell.lz_64.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_64.ratio_1
  value: 2.073174689482574
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: 0.29334556981285875
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: 1.5789773547303263
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.13861271698271727
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: 0.5114149820358771
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: 2.632885781501359
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_64.ratio_1
  value: 3.8362837587073937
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
