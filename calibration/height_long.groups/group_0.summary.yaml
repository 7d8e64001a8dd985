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
  value: 0.9096518532139554
  stderr: 0.0016525000048760758
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9116998259322248
  stderr: 0.0014316303191688738
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5082144669062497
  stderr: 0.0004468656449933057
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008214466906249718
  stderr: 0.0004468656449933057
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10739358761833838
  stderr: 0.00010709229378513372
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8391371414890046
  stderr: 0.006574716677925032
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08079375
  stderr: 0.00017361948392508457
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
  value: 1.0073901668964105
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 1.1592965093961023
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.15058475655515502
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 0.016304203776907528
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.4262751571282888
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.242887186472816
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 54.49217870935637
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7218243198967894
  stderr: 0.0010156968054022748
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7041142467036915
  stderr: 0.0009276603201664227
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5379374053452124
  stderr: 0.0003123400004222458
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.037937405345212394
  stderr: 0.0003123400004222458
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.1109400773602631
  stderr: 0.0001602228891624906
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9632170916613213
  stderr: 0.005449039406707739
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.083949375
  stderr: 0.00017520507754180121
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
  value: 0.11914015547099374
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -0.046637502132494575
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -0.36781279476403067
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 1.3344573538822944
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.8816886247455374
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 1.036967732212686
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6046658077317817
  stderr: 0.0013839705794157513
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5794176543140702
  stderr: 0.0010564527068715839
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5720266543799933
  stderr: 0.0003150299415817278
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07202665437999334
  stderr: 0.0003150299415817278
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.1254747504864885
  stderr: 0.00015358245738585774
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1448923165776437
  stderr: 0.012587655978503661
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.086904375
  stderr: 0.00009023389882974066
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
  value: -0.8826837836446612
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.5770376706921492
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.09912929358191765
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.3907079905956007
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.7532294137791327
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -1.195030932756986
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8967836384948185
  stderr: 0.0015317094492826315
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9065519876335336
  stderr: 0.0011281578171755567
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5252053971756707
  stderr: 0.0002816459870723859
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02520539717567072
  stderr: 0.0002816459870723859
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.11998677995056276
  stderr: 0.00013509352589275038
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9179775828455535
  stderr: 0.006745256397533025
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08700041666666666
  stderr: 0.00013654820286751931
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
  value: -1.3466151070931998
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -0.32990746497460227
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 1.6430514698215881
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.045499753386695915
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -0.7325606742373033
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 0.45680748930648535
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 65.23350210415165
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8351532687622081
  stderr: 0.0014303695265485124
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8197396978375348
  stderr: 0.000958236434654186
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5428900712015636
  stderr: 0.0003853776389735237
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04289007120156363
  stderr: 0.0003853776389735237
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11378052019301274
  stderr: 0.0001382907842763989
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0690304855916741
  stderr: 0.00674957636425643
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.0881290625
  stderr: 0.0001095600687666577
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
  value: 0.606034068498011
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 0.8609105543096219
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 1.3048913609292638
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 1.1321837083027624
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 0.5111878684110012
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.4322152760618368
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7906601824734617
  stderr: 0.0014116259322075268
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7607983413290283
  stderr: 0.0007523734145607579
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5646909608342489
  stderr: 0.0004375560123585262
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06469096083424886
  stderr: 0.0004375560123585262
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12411094543373179
  stderr: 0.00039156885381660153
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2125896838060746
  stderr: 0.009077862746178162
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.089268125
  stderr: 0.00009590444437249415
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
  value: -1.4868702071833764
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -1.3845252711343818
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.21499713324274444
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.7158865336216413
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.8857172625945731
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 0.8717657875491773
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8733694735731292
  stderr: 0.0016698839043639104
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9179517206602353
  stderr: 0.0011289737972238457
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5568395460887231
  stderr: 0.00026139343218292986
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.0568395460887231
  stderr: 0.00026139343218292986
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.1743629988759169
  stderr: 0.0002580850060211225
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6518132945022481
  stderr: 0.018106955130890993
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.1002921875
  stderr: 0.00007702796233606875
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
  value: -1.7120066610058287
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 0.6788336128784211
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5953488478845812
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 0.20623060963923773
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.173832477149052
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.7297417149275988
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 71.04811637078707
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8535375352597974
  stderr: 0.0016311081109774371
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8692608756078261
  stderr: 0.0011391565675043177
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5636417134579806
  stderr: 0.0004078864956732929
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06364171345798064
  stderr: 0.0004078864956732929
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16087412932975842
  stderr: 0.00031451085631895584
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7720837312477924
  stderr: 0.0228832580823079
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09914817708333333
  stderr: 0.0000873770017561137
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
  value: 0.35765865128488417
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.743644909083752
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.6585177794228285
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.8549820384324393
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -1.241896074657077
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.3764381809379944
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8274151227504724
  stderr: 0.0017003688716308247
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8207891711339973
  stderr: 0.001107164872161691
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.574027302045628
  stderr: 0.00037458647194718304
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07402730204562802
  stderr: 0.00037458647194718304
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13573876728506235
  stderr: 0.00015470334478716994
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6911263427942134
  stderr: 0.022447831297653965
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09558848958333334
  stderr: 0.00004273111598343161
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
  value: 2.329638161223747
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 1.7763594647877534
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.1558947157298965
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 1.3013632482437183
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.3528289138177496
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 0.0028675916336104003
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9594912392057913
  stderr: 0.009156514435990568
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0939431105638788
  stderr: 0.004688397264618167
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.562840745456478
  stderr: 0.0004440375003880858
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.062840745456478
  stderr: 0.0004440375003880858
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.34803999576370503
  stderr: 0.0017128106163860819
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.861730404631683
  stderr: 0.10859055078868626
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.15025901041666667
  stderr: 0.00022834318275675132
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
  value: -0.8472332810160415
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.10861408364222488
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.4776721717236332
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 1.2592771524127377
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 0.7638437648224963
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 1.086329071010055
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 49.37551982491638
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9688186426967302
  stderr: 0.004817910120667741
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0950396840891023
  stderr: 0.005714610772950588
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5675708475986648
  stderr: 0.00037553878585530506
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06757084759866483
  stderr: 0.00037553878585530506
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3088525406349904
  stderr: 0.002960489788772973
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.145899148947243
  stderr: 0.11264210079092328
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.149003359375
  stderr: 0.0001919579681629904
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
  value: 1.3940185404133685
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -1.858309566558714
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -1.7803784463355992
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 1.7578667006592845
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.8849418636913075
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.5534754800293642
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9179763579424202
  stderr: 0.014499196478338494
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0448860289296524
  stderr: 0.00931471029082563
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5766514335949117
  stderr: 0.0004098362655432386
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07665143359491167
  stderr: 0.0004098362655432386
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20228045950404205
  stderr: 0.002122351106464183
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.6820258967738
  stderr: 0.13622581866144504
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.142162890625
  stderr: 0.00019409661391131747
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
  value: -0.8013305034390824
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.722435332189729
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.004810646022241601
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 1.8968214788546252
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 0.7455665486724432
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -2.656131561588281
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.0052836004026537
  stderr: 0.3006855213031509
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.4660900536506776
  stderr: 0.15444568843782897
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5462057966143605
  stderr: 0.0002390366287933286
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04620579661436053
  stderr: 0.0002390366287933286
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5335459223059191
  stderr: 0.016305412064219656
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.4520838825431195
  stderr: 0.04856230256080045
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19497305989583333
  stderr: 0.0009163756633892533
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
  value: 1.468985257619229
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 1.6411342609390376
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 1.3992020261543403
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -0.8606335567518929
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -2.1668110960139537
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.143843792787173
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 20.598205433678157
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 2.7475183281732107
  stderr: 0.29305504793942966
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.2070355164398894
  stderr: 0.11751538629240305
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5460009224357029
  stderr: 0.00018431273712397658
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04600092243570286
  stderr: 0.00018431273712397658
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5489066590994084
  stderr: 0.017587388005920735
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.4348851086882126
  stderr: 0.10479013329251348
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19570930989583332
  stderr: 0.0005832625328850177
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
  value: 0.02204206666377745
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 0.2793944435378475
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.9903855291987926
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -1.5114252280741143
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.23573293889349517
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 2.6715146682017243
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 2.797357310088136
  stderr: 0.07675918514013759
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.5900905159084546
  stderr: 0.25734516523133144
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5565568690325031
  stderr: 0.0031513499173433904
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05655686903250312
  stderr: 0.0031513499173433904
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.31945639039283713
  stderr: 0.023967732442818752
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.435356170594955
  stderr: 0.12316890352172595
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20119904947916667
  stderr: 0.0012953045153657626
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
  value: -1.0215602033327704
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -0.5600632977862917
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 1.0665219044977368
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -1.4788323923044695
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 0.27502113170062925
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.5808007011141746
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3049860454821737
  stderr: 0.0021554885364584524
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.10612345602135675
  stderr: 0.0020829838236295717
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.045954350822656864
  stderr: 0.0023832260811061843
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.041514881263371106
  stderr: 0.017148424275541092
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.20792629031451781
  stderr: 0.31032846344595194
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.02089092170375869
  stderr: 0.005348932652998722
  headline: true
- name: spread_fit.main.amplitude
  value: -35.31118535374465
  stderr: 7.943046221710701
- name: spread_fit.main.exponent
  value: 1.7393768467529622
  stderr: 0.08682727631657693
- name: spread_fit.main.chi2
  value: 0.9642634722698245
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.6174657138599835
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8576260925713817
  stderr: 0.019990936864793665
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.29497930352321305
  stderr: 0.1799515600363337
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.6171369115583355
  stderr: 0.3484639103696036
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 167.04272951515793
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 5.33497224978693e-37
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.89858784355404
  stderr: 0.004629018199592507
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -6.91504976263751
  stderr: 1.3176562210147573
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.3236560041133065
  stderr: 0.07724089293626218
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 457.59135339068064
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 4.3181738978750987e-100
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8419108056770893
  stderr: 0.0029259945329211112
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -102.26967569160273
  stderr: 23.225764621990923
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.1880656720150324
  stderr: 0.08558493467635456
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 682.3005869506251
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 6.923250472470575e-149
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9716118098154306
  stderr: 0.0014852504455679673
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9712632888963464
  stderr: 0.001324956695469179
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5012239120190046
  stderr: 0.0003095312247015957
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0012239120190046249
  stderr: 0.0003095312247015957
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11328348457329228
  stderr: 0.0001778291059084095
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7233140705691613
  stderr: 0.0048405747460666376
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07764104166666666
  stderr: 0.0001960404015444225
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
  value: 2.8830952606688167
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 2.4958208946239475
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 1.7035259986662892
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.7706608729348071
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.10439828203193324
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -0.8389907631212637
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 24.713371999639577
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6948364529410369
  stderr: 0.0015464232024011756
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6668187101561001
  stderr: 0.0012786716674632994
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.575661995149001
  stderr: 0.000323129290010812
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07566199514900096
  stderr: 0.000323129290010812
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13050797407707937
  stderr: 0.00015805723409408924
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9478448804004638
  stderr: 0.0042006285947360665
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08355583333333333
  stderr: 0.00012782987205843627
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
  value: 0.07731912326739107
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 0.19027977232733703
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.28447244483260337
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.7105483220041185
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.25359800886812084
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.6893503631655078
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9913450731867013
  stderr: 0.001619521677309338
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9915131335281548
  stderr: 0.0013624956195822761
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.501538763021108
  stderr: 0.0006150091092395665
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0015387630211080028
  stderr: 0.0006150091092395665
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11433585905445058
  stderr: 0.00014265680496826924
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6806004356442786
  stderr: 0.002765763478897445
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08159333333333334
  stderr: 0.0000758712621003395
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -3.0291607751855834
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -1.777220361608955
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.14509878288057962
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.5198976233374806
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.7209678930576859
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.16390798168872794
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 30.26983837312755
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9245999825607418
  stderr: 0.0024375612661462448
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9013843322150463
  stderr: 0.0016938315458727175
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5559787202008836
  stderr: 0.0005082490514607801
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05597872020088357
  stderr: 0.0005082490514607801
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.1484225727591441
  stderr: 0.00018654658522038477
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8321339597523217
  stderr: 0.004098681189982321
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08523708333333334
  stderr: 0.0001234780360907372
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
  value: -0.0843893737106453
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -0.14149590246417798
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: -0.1527085839508865
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.04340267626378307
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.5310692082520213
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.8987316155532711
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9995298740845848
  stderr: 0.001785307406476556
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9990038268685578
  stderr: 0.00043327899089142137
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5005620774310157
  stderr: 0.0005310352698148964
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0005620774310156618
  stderr: 0.0005310352698148964
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11515583848094463
  stderr: 0.00017573779618728602
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6639330077366564
  stderr: 0.0032852982112327378
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08369239583333334
  stderr: 0.00006019158349562102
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
  value: -0.4074247294293618
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -1.2500249689228133
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.10673667178812214
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 1.6955352563614017
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.5736365030570967
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 0.9900061554509991
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 25.10656364815429
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9929464928417199
  stderr: 0.0016659149681276446
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9866064651488775
  stderr: 0.0008520568379423018
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5319379562742447
  stderr: 0.000763349570369653
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03193795627424467
  stderr: 0.000763349570369653
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16087105737425028
  stderr: 0.0004210428567702556
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7145855167529597
  stderr: 0.0053830962129029465
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.086060625
  stderr: 0.00008089486642972186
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
  value: 0.31728477105996084
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.7847827342575927
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 1.0835608039312494
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.07226728239195442
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 1.2239569459765622
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -1.6061442049224617
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 0.9992879706316609
  stderr: 0.0006010796188654803
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9991327297661946
  stderr: 0.0003206474113077848
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.49928773973787244
  stderr: 0.000699675879300071
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: -0.000712260262127562
  stderr: 0.000699675879300071
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11588224801318026
  stderr: 0.000208845931743037
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6625592243845948
  stderr: 0.007268204910985455
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.084783671875
  stderr: 0.000042256079207656266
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
  value: 0.03688837884826826
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -2.6268154567356508
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.7105261055915221
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.42857281071258324
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.11706289057143122
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -1.9260881237536358
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 24.167059968897394
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9996582811055704
  stderr: 0.002534208002017894
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9966060194447033
  stderr: 0.0004045356274918439
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5142577757806415
  stderr: 0.0009934486940217583
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014257775780641468
  stderr: 0.0009934486940217583
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16799000200913217
  stderr: 0.0005568323012545945
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6711951809350318
  stderr: 0.004408541196497825
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08608700520833333
  stderr: 0.00004192429537277544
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
  value: -1.8654242131973813
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: 0.28376247428668033
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -1.29061995235128
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.7300075800853468
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -2.555492421568239
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 0.9831078596927055
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2767753568743937
  stderr: 0.0021441533543533104
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06674509062595946
  stderr: 0.002926526164156291
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.00658338124286495
  stderr: 0.002441842586378528
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: 0.00037031047390956306
  stderr: 0.0026045166357132367
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.0018331765000998547
  stderr: 0.003613897072846167
- name: spread_fit.elastic.amplitude
  value: -305.2911590315419
  stderr: 339.3198716862155
- name: spread_fit.elastic.exponent
  value: 2.52443266233504
  stderr: 0.40486167952754193
- name: spread_fit.elastic.chi2
  value: 1.562343580213646e-29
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
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0111623661907856
  stderr: 0.0025719680830157384
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -65.58417116205403
  stderr: 11.149756451743132
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.92377966208637
  stderr: 0.06353467095664128
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 11.87360656036682
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 0.0005693505151569463
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9986225813874126
  stderr: 0.0013509069296224925
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9994749518601205
  stderr: 0.0007800074614993655
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.4995291218736117
  stderr: 0.00045612865719888015
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.0004708781263882966
  stderr: 0.00045612865719888015
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10562307014192586
  stderr: 0.00015261942327854275
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6460061644738447
  stderr: 0.004022049835141233
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08274125
  stderr: 0.00006985333984357217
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
  value: 0.022586459924670378
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.6016872469825748
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.38272104101648646
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.12391492043849221
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -0.26139772927744215
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.05979352013153192
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 3.396061074828559
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0006483190294735
  stderr: 0.0025369398068757726
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0000254568589662
  stderr: 0.0005002033925569418
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.49859428120575083
  stderr: 0.0006260075901360453
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.0014057187942491667
  stderr: 0.0006260075901360453
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10390932026026896
  stderr: 0.00019603364077534587
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6451541873884082
  stderr: 0.00365022262986537
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.085040859375
  stderr: 0.00004169848928944042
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
  value: 2.5662339659682267
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.2945884889974613
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 1.9653217144691337
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 1.1184464197788595
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.9601594769518107
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.20054511606679323
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 4.175351893880322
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
  value: 1.0521954255809167
  stderr: 0.006938839605482889
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2060560294784322
  stderr: 0.006623498691724557
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5715557681141439
  stderr: 0.0003494744970479331
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07155576811414388
  stderr: 0.0003494744970479331
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.32410654083772683
  stderr: 0.0035291747800588968
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.9961482107937784
  stderr: 0.008174992564415024
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14713177083333334
  stderr: 0.0002060179031688539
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
  value: 0.955843634204453
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 0.543655065466296
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.6350968050914273
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.1309983338430939
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -3.1426405011662686
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: -1.178293129734164
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 30.795928116557544
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9681889308677976
  stderr: 0.02011403955537734
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1214548645991764
  stderr: 0.02212127613365285
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5844744842962631
  stderr: 0.0005556488952028831
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08447448429626314
  stderr: 0.0005556488952028831
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17566630104187106
  stderr: 0.00391557691948352
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.938512899303402
  stderr: 0.011699260257568038
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14453625
  stderr: 0.00035927853260123296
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
  value: -0.5729201376585862
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: -0.38159075545073823
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: -0.04421974601785615
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -1.5606289566383738
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.1996881562499997
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.17804272226244378
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.08400649471311916
  stderr: 0.02127726679594685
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
  value: 1.02352364575724
  stderr: 0.00950014444147584
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0940218720885029
  stderr: 0.002933923387946142
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5581217977968222
  stderr: 0.0003482327357377472
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05812179779682225
  stderr: 0.0003482327357377472
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3548067670628445
  stderr: 0.0010701891693868652
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 31.83865425661929
  stderr: 1.073621758893772
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15672397135416666
  stderr: 0.0002256507726308229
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
  value: 0.9029438768396679
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.8559888915371198
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.9104557264968807
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.7699772640658257
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 1.2174608284106045
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.4650402830650049
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 37.49844350542387
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9974954398378537
  stderr: 0.010643438417325271
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0300850277661655
  stderr: 0.004018914843946958
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5704553412901712
  stderr: 0.0003907884745471875
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07045534129017117
  stderr: 0.0003907884745471875
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23806958373873063
  stderr: 0.0023612389635933517
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 45.82008085232188
  stderr: 1.800045251808533
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14892270833333332
  stderr: 0.00018723400858480313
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
  value: 0.7319194666538955
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 2.3432686487325687
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.7446301763702055
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -2.108016884024383
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 0.6366169371453185
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: 1.023000202059905
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.02602820591938637
  stderr: 0.014266587740321782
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
  value: 0.9096125946910146
  stderr: 0.001529479466748057
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9206467460423694
  stderr: 0.0011156689452267764
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5242016139828549
  stderr: 0.0004258060280354671
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.02420161398285492
  stderr: 0.0004258060280354671
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12607732608625608
  stderr: 0.00012476315128026448
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8760876904660716
  stderr: 0.0060051470870322796
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08879083333333333
  stderr: 0.00011322112354795071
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
  value: 0.2062747036985415
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.1923130589861809
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 1.3324831939350041
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -1.220989750202364
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.2590265810475577
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 1.0875614823256394
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 62.53270125043059
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7898553210638289
  stderr: 0.0010104478526157265
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7567336490136201
  stderr: 0.0011584453062006518
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5672787186521286
  stderr: 0.0003823050279231951
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06727871865212864
  stderr: 0.0003823050279231951
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11816669887617763
  stderr: 0.0002959334560566128
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1778284458322783
  stderr: 0.0088559827279197
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.0904075
  stderr: 0.00006444051027947688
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
  value: 1.975941964193735
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 1.6806629946718936
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 2.1792567353478756
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.6193186394250543
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.2841021017623609
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.5011846162795783
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9459814480101134
  stderr: 0.00647412342562747
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.086917137927864
  stderr: 0.0064991624961165916
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5604851647742677
  stderr: 0.00037902909996406406
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.060485164774267686
  stderr: 0.00037902909996406406
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36198680571520475
  stderr: 0.0031270816310844042
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.445692745419448
  stderr: 0.20230004797850923
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.151951484375
  stderr: 0.00009640573296390257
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
  value: 2.1042673568177523
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0447556160412124
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: -1.0380039232545215
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: -0.2902776024170979
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 0.7374984648471448
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -0.32912091717921166
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 27.961427945059956
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9541615586461809
  stderr: 0.009932277477052335
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.068474046721332
  stderr: 0.008343615573796547
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5767211347145282
  stderr: 0.0005682979401787631
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07672113471452824
  stderr: 0.0005682979401787631
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20846411192645603
  stderr: 0.0022940970168197658
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.920037514243997
  stderr: 0.10669042280976222
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14267015625
  stderr: 0.00028963784641816573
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
  value: -1.6706112718787853
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -1.138390157307505
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5737492573121894
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -0.9078573786718285
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 0.610003362419747
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.032654553534893674
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11975727362718569
  stderr: 0.0018331154633736669
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: 0.008180110636067495
  stderr: 0.01185598625216053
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
