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
  value: 0.9111835224996852
  stderr: 0.0011951407592867204
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9121237912579909
  stderr: 0.0011174286579549951
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5087264558779274
  stderr: 0.00017552327713629218
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.00872645587792742
  stderr: 0.00017552327713629218
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10753794042546275
  stderr: 0.00006954065199592595
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8309639779559257
  stderr: 0.0028901329712909957
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08072685185185186
  stderr: 0.00011412313618288176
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
  value: -1.4039395675782793
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -0.8684110748955719
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -1.2807844306409
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -1.4850983884954538
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.06970931110020641
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.38493540738493437
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 58.67275737220766
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7207588750967251
  stderr: 0.0008980859728103782
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7035859340642004
  stderr: 0.0006220804532520479
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5380742401638919
  stderr: 0.00019559859335288254
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03807424016389194
  stderr: 0.00019559859335288254
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11099290026255122
  stderr: 0.00011349946029201175
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9809002707678011
  stderr: 0.004925813089806392
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.0842450925925926
  stderr: 0.00008932678822621793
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
  value: -1.5293392643891928
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -1.865708562667211
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -0.5645346950543407
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -0.15758978361031925
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.3443760361034399
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.9498617386135215
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6049253287818434
  stderr: 0.001014678371206507
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5798983238559565
  stderr: 0.0007725967485457479
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5719133880489573
  stderr: 0.00024809057903053366
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.0719133880489573
  stderr: 0.00024809057903053366
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12537246141070302
  stderr: 0.00012696410532372787
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1451294139319514
  stderr: 0.005903148123773019
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08697166666666667
  stderr: 0.00007394206647031027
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
  value: 0.17419548546882324
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.9056852352034148
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.2741328407645334
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.0361534537241909
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.9722094919550408
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -1.657390487886681
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.9001192668187115
  stderr: 0.0010572558396031002
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9074356534828159
  stderr: 0.0005415350012166773
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.525593182319563
  stderr: 0.0002270262873952522
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02559318231956298
  stderr: 0.0002270262873952522
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12009512204245297
  stderr: 0.00010856990224695556
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9311026608112873
  stderr: 0.0047108048818542475
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08709458333333334
  stderr: 0.00004328718266842558
- name: sampled_collisions.main.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: 3.0875648660844863
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 2.8148162264089875
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 1.2915592923506412
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -1.155921923466529
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -0.5407979840289621
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.371288154674977
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 81.80538344673566
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8363546388651247
  stderr: 0.0011851769581811558
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8200740942049809
  stderr: 0.0009142372391175044
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5427165665307008
  stderr: 0.00023368579067406251
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04271656653070077
  stderr: 0.00023368579067406251
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11357361656189968
  stderr: 0.00013977527901017046
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0754536483361101
  stderr: 0.005474083337766652
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08824916666666667
  stderr: 0.00006843120282953653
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
  value: 0.26436603011860155
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.6277267240068294
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.3116934516903
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.7599011878491113
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.134639645173426
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 2.1448633772716086
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7886593214568073
  stderr: 0.0010854110785384976
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7598955146440199
  stderr: 0.0007046666416112462
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5646816105094845
  stderr: 0.0001960760998259585
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06468161050948451
  stderr: 0.0001960760998259585
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.1240366162761679
  stderr: 0.00014147423204367897
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2016048578481817
  stderr: 0.007455522766368304
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08930796296296296
  stderr: 0.00008076556528088444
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
  value: 0.47591927019308594
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.5528661894318702
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5968719155796705
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.4140921907894298
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.8711591695153161
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 0.34376693537927744
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8732888022515677
  stderr: 0.0012385680121514019
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9171444459405395
  stderr: 0.0008114809704952463
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5565615549032169
  stderr: 0.0002033852814188205
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.056561554903216904
  stderr: 0.0002033852814188205
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17381667833057388
  stderr: 0.00013867037112307964
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6288426862889647
  stderr: 0.017656296745827835
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10045358796296296
  stderr: 0.00003465388927855917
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
  value: -0.7157914555723122
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.3864378252850428
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -1.141026145827506
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -0.799525284471266
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -2.098554048723557
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.41149371509927113
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 100.85570804118838
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8535934616293719
  stderr: 0.00116821941729761
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8697532302291154
  stderr: 0.0008236202652815109
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5638180627854316
  stderr: 0.00017028954016593779
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06381806278543156
  stderr: 0.00017028954016593779
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16106176018241952
  stderr: 0.0001926599211938258
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7517131459464168
  stderr: 0.015840997986989725
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09913078703703704
  stderr: 0.000054988774363678326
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
  value: 0.5175552148404856
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.9551239399925715
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.6635402593941624
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.1961104237569339
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.1532332014165791
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.1420715488666066
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8259476806077655
  stderr: 0.0014469021870017946
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8205201099970689
  stderr: 0.000693294380962108
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5740357348475936
  stderr: 0.00021279591731622905
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07403573484759363
  stderr: 0.00021279591731622905
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13564678589233062
  stderr: 0.00014799791896504894
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6836621499121427
  stderr: 0.013396771057606168
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.0957188425925926
  stderr: 0.00006849151377102138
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
  value: -0.7434646829267354
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -0.506590399297626
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -0.4752827295519969
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.8562852507879511
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -0.6761695415568488
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 1.264875374969766
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9423665998225107
  stderr: 0.008340162211472065
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0834954112472874
  stderr: 0.005697266944894222
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5628908062764141
  stderr: 0.0001790273125352294
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06289080627641408
  stderr: 0.0001790273125352294
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3507114263796922
  stderr: 0.0014871955544601642
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.799772118895544
  stderr: 0.10795975503385134
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.15009418981481482
  stderr: 0.00008171696104138322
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
  value: -0.17739175413812797
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.708181684103967
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -1.4415003674272386
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -0.2563154095440002
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 1.143170991992626
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.7737766472057372
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 30.481393451820896
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9663465982592472
  stderr: 0.003740888362063022
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0899385299610556
  stderr: 0.00444194711925938
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5674268926833046
  stderr: 0.0002276684311222809
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.0674268926833046
  stderr: 0.0002276684311222809
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31252157899233624
  stderr: 0.0016617743236854846
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.097255556784145
  stderr: 0.08202367068506998
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14878252314814816
  stderr: 0.00012454116597459243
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
  value: -0.4835333109773565
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.4756355781866106
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.23862699031965817
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.4151457456200889
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -1.1987845372126031
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: -0.42310372929858653
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.944373529119243
  stderr: 0.006278958449098164
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0598135628484977
  stderr: 0.005297672440250059
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5769657329626563
  stderr: 0.00034465912671097297
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.0769657329626563
  stderr: 0.00034465912671097297
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20388977900259425
  stderr: 0.0019757527542062954
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.68172399168036
  stderr: 0.11508058213951672
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14245822916666667
  stderr: 0.00016983970480907628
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
  value: -0.4272636809878349
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 0.3110466434679102
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.7970565655300528
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 0.9841196768724166
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 0.06559583772232516
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -0.7336498954376525
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.0034302909808512
  stderr: 0.11438706135934058
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.457164262064184
  stderr: 0.1114535290480189
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.545966886536584
  stderr: 0.00017209594657802257
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.045966886536583984
  stderr: 0.00017209594657802257
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5209123603743141
  stderr: 0.015413594109480915
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.4350828088244456
  stderr: 0.06660477855839046
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19587237268518518
  stderr: 0.000580020971305784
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
  value: 0.5719525687289575
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 0.8713963503013438
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 1.3888396043031077
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -1.1110605439692842
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -0.2329055581938134
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.4565604686476909
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 22.612494454895796
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.0616963674881754
  stderr: 0.11136552336986943
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.5017174267775943
  stderr: 0.07848967174889586
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5462384973939507
  stderr: 0.00011044083691987644
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.046238497393950695
  stderr: 0.00011044083691987644
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5177908643902873
  stderr: 0.009372415117467862
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.374524360971677
  stderr: 0.0511203412135932
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.1958586863425926
  stderr: 0.0006226546733526094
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
  value: -1.0693828093915139
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -2.4884846955165063
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: -2.2911406420902933
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: 1.9275910049669998
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 1.991306206865361
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.36913305586069817
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.029644964211653
  stderr: 0.13415091692024603
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.8104410506069133
  stderr: 0.14898972657198975
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5499839508286937
  stderr: 0.000321820559426044
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.04998395082869367
  stderr: 0.000321820559426044
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.38989366087054483
  stderr: 0.012069728794058944
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.4661478145443927
  stderr: 0.0913587458451555
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20121694444444443
  stderr: 0.0011806815717237157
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
  value: -2.126429642008227
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: 0.05168767575032489
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 1.3666482096243409
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -1.4972898490107767
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: -1.1687265936885112
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 1.223004835569117
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3062581937178418
  stderr: 0.0015677798415283724
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11145994536190418
  stderr: 0.0015152251053189955
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04734112164380222
  stderr: 0.0019046198201938494
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: 0.002006929296732296
  stderr: 0.010439522255312637
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: 0.026214673230801733
  stderr: 0.17629766962999907
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: 0.060377735184862
  stderr: 0.03935139569604745
  headline: true
- name: spread_fit.main.amplitude
  value: -4.247406701368587
  stderr: 1.7654115537973092
- name: spread_fit.main.exponent
  value: 0.883540533000967
  stderr: 0.1884502295566641
- name: spread_fit.main.chi2
  value: 0.00020603769138009427
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.9885475478554112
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
  value: 0.8913910092229295
  stderr: 0.003155647264719168
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -9.17098249729967
  stderr: 1.517717913809208
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.4384869820062471
  stderr: 0.06556132364204942
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 1078.9750869875625
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 5.0528546450155156e-235
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8510679997757387
  stderr: 0.002678025826066806
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -52.8136473650265
  stderr: 8.028946437192692
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 1.9365922382039276
  stderr: 0.05817592944454037
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 542.1757883671316
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 1.85363168866678e-118
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9758214095101332
  stderr: 0.0011914162696355923
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.973811588636234
  stderr: 0.0009737935782895145
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5016678923866101
  stderr: 0.0002795591361157728
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.001667892386610137
  stderr: 0.0002795591361157728
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.1130298070481251
  stderr: 0.00007271950187392147
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7093619349228124
  stderr: 0.0025808003601708956
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07757157407407407
  stderr: 0.00008740774493583514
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
  value: -0.38198513546200197
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.44939545284102805
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: -0.16032057469219488
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.5093905393831769
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.19959336056014265
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.006165429931960252
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 30.626176899064184
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6963239827194156
  stderr: 0.001088151767617495
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6680738326137666
  stderr: 0.0008795881054013665
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5749216760960401
  stderr: 0.00019268521582241712
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07492167609604006
  stderr: 0.00019268521582241712
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13052227832702698
  stderr: 0.00013884264916979536
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9456946716785908
  stderr: 0.0033465101510781674
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08347398148148148
  stderr: 0.00010308707557442969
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
  value: -0.6998979307072865
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.360899266429358
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 1.216819209494365
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.705900165501842
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9878982347275439
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.2933861886113638
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9936420951637445
  stderr: 0.0008784354437408167
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9911551084702208
  stderr: 0.0006801245262475104
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5013560242704146
  stderr: 0.00031477530792988417
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0013560242704145908
  stderr: 0.00031477530792988417
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11447350989687231
  stderr: 0.00009164391802867659
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6763275151047721
  stderr: 0.002316615114064474
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08167060185185185
  stderr: 0.00004948577280429119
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
  value: -2.122194439724135
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -1.295220582311211
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -1.5111426099300282
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.7689308815250288
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -0.712293053650746
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.762720042671899
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 37.22654951597134
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.92821062051348
  stderr: 0.001313224389721077
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9028524350367068
  stderr: 0.0007194588679035003
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5554236627698443
  stderr: 0.00036115473949696744
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05542366276984434
  stderr: 0.00036115473949696744
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14832921064942164
  stderr: 0.00018240610321792905
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8319495712187003
  stderr: 0.0036297185711066503
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08519981481481481
  stderr: 0.00005623181363213277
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
  value: -1.5399749690378255
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -1.3483807402380552
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 1.2010871554522358
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.35334885860128296
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -0.011294812882604205
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -1.2350518020421448
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9996394370563866
  stderr: 0.0014838434247737963
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.998187225047638
  stderr: 0.000471966734916811
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5010976399446108
  stderr: 0.0004075595002604073
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.001097639944610762
  stderr: 0.0004075595002604073
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11515772173592528
  stderr: 0.00008771109016762195
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6624150067893608
  stderr: 0.002938606680429034
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08377356481481482
  stderr: 0.000039173158941104025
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
  value: -0.40410162633124996
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.4055002366022099
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.356732731724984
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.31897746990097164
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -0.8326349430202024
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.551639213398055
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 40.080634604600895
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9917543781148191
  stderr: 0.0011156634201073953
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9854732296895703
  stderr: 0.0006846529923594481
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.531599917917197
  stderr: 0.0004630127839030896
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03159991791719696
  stderr: 0.0004630127839030896
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16083408545693847
  stderr: 0.0002582133909308457
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7114182437788056
  stderr: 0.0039558511667722104
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08601731481481481
  stderr: 0.00003844772264180914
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
  value: 0.31338115138156836
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -1.8134579430318887
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -1.5632565401541805
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -1.4305647531213563
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.04877965841687532
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: 0.7802262452882458
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0001827651307307
  stderr: 0.0013182750261007726
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 1.000178042183186
  stderr: 0.0005209222533908034
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5004248542506741
  stderr: 0.0005450905365931929
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0004248542506740671
  stderr: 0.0005450905365931929
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.1158328781647125
  stderr: 0.00010845779347155634
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6590574317963546
  stderr: 0.003827680954461069
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08472835648148148
  stderr: 0.000027612497914926706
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
  value: 0.3281520287440863
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 2.0544285605805515
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: -1.8505899877451972
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.7538221218651158
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6941698768733428
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: 1.2836125244854966
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 39.208412302356564
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9992459661663956
  stderr: 0.0012465648639767876
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9980551705117409
  stderr: 0.0003372770897355348
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5148860051231484
  stderr: 0.0005339099106178212
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014886005123148416
  stderr: 0.0005339099106178212
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16787932457032043
  stderr: 0.0002572682610478766
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.67371323214969
  stderr: 0.003159716039252469
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.0861278587962963
  stderr: 0.00003291314084749014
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
  value: -1.8260925641251673
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: 0.09624629828093917
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.4931805071837182
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.6922073199910834
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.8755169972117446
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 1.367292201180313
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27949742679071754
  stderr: 0.0016135510518485213
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06543147465026444
  stderr: 0.001579938962928132
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.007885058941567435
  stderr: 0.0018564741248426166
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.0009367989643350727
  stderr: 0.0018143243934154829
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.0056560205247145195
  stderr: 0.0018963846988912616
- name: spread_fit.elastic.amplitude
  value: -78.23117070533223
  stderr: 10.634263270874467
- name: spread_fit.elastic.exponent
  value: 2.0248227925834787
  stderr: 0.05048815789427459
- name: spread_fit.elastic.chi2
  value: 6.0271263195361
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 0.014087650137994337
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0011427902539396
  stderr: 0.0015200224381048664
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -3.481369964729287
  stderr: 2.9119209518797304
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.7754629909913646
  stderr: 0.3146155345606625
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.2720598954096931
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.6019533123994207
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0070692152105436
  stderr: 0.0013073896372088434
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -82.88388087129586
  stderr: 7.995280910957161
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 2.0146353900299645
  stderr: 0.03576791273452241
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 19.5365740505471
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 9.869190900906875e-6
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0005909077905781
  stderr: 0.0010872887614777676
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0004172834324994
  stderr: 0.0006970548525120431
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5000930230330182
  stderr: 0.00027597008783284565
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.00009302303301816917
  stderr: 0.00027597008783284565
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.105712668148573
  stderr: 0.00011859841084904714
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6542246874526231
  stderr: 0.0034414795973223135
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08281222222222222
  stderr: 0.000056565493431986125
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
  value: -0.06572927478744163
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.4124033830855784
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.3172777342057867
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.1775161215223223
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 1.0548623776179953
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.11710907405759863
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 3.064344695552258
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9978362391765216
  stderr: 0.001461987593352674
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9990487604649662
  stderr: 0.0005527936582367148
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.4989966935299777
  stderr: 0.0003722912976291199
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.0010033064700222805
  stderr: 0.0003722912976291199
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.1036050853234646
  stderr: 0.0001148671413163465
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6565260811397506
  stderr: 0.004014550936707202
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08507356481481482
  stderr: 0.00002742042342495978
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
  value: -0.416165763949359
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.32771605562954476
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.16314027217160243
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.8783286996749124
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 2.118915916427247
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -1.0768697398207594
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.8218061969360893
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
  value: 1.0752506945670688
  stderr: 0.008858045400155345
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2434627505519908
  stderr: 0.008672989768200518
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5725750961953431
  stderr: 0.00024563276859909075
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07257509619534308
  stderr: 0.00024563276859909075
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.31177853979103204
  stderr: 0.002128682406809746
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0076352238262407
  stderr: 0.010228824993393091
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.1471097222222222
  stderr: 0.00014530753719241046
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
  value: 0.7895419927157415
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 0.3652556122784602
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.2721115724126775
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.08271030760185452
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -1.3884106906417606
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 1.245164561577129
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 37.63064816544167
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9851146242365825
  stderr: 0.01179431659426045
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1347437416831545
  stderr: 0.011735933485123438
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5844507140732564
  stderr: 0.0003127528665498395
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08445071407325644
  stderr: 0.0003127528665498395
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17963659697475082
  stderr: 0.0017474660987866074
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9599669208612073
  stderr: 0.009785383997400216
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14435087962962964
  stderr: 0.00021143684260028844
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
  value: -1.2658097801776285
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: -0.9492972347737512
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.06354923600056837
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -0.8424494692695099
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.574216302702654
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.3125977648841097
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.09013607033048632
  stderr: 0.014750283801909056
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
  value: 1.0020268334953126
  stderr: 0.004072104069023898
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.08443350587346
  stderr: 0.002144791985671338
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5579106425926815
  stderr: 0.00026489405468754855
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05791064259268153
  stderr: 0.00026489405468754855
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35604105404613956
  stderr: 0.0010546855099748623
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 29.415061228364085
  stderr: 0.8910931739307976
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15647278935185185
  stderr: 0.00022108968396954858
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
  value: 1.2388320186930333
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: 0.7550068788311919
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.9654706818839731
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.20698574660159966
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: -0.14605564668486995
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -0.713276227281865
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 46.761690235080515
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9845152797795995
  stderr: 0.0037063654751071785
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0252926769931758
  stderr: 0.002244808630612927
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5708636230980247
  stderr: 0.0002923076306563005
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07086362309802474
  stderr: 0.0002923076306563005
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23736428137944793
  stderr: 0.0012975171320874508
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 43.988655698892714
  stderr: 0.8441483824842706
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.1482588599537037
  stderr: 0.0002282703051104804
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
  value: -0.7527895916102199
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: -0.3473073342402743
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.7076072627862293
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -0.6165415662665904
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 0.7089804551047427
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.009308823834672103
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.017511553715713113
  stderr: 0.00550628518912955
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
  value: 0.9072198169818761
  stderr: 0.0013532739174318361
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9211802452058565
  stderr: 0.0008341183743915798
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5243538739101221
  stderr: 0.00026724214509735747
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024353873910122115
  stderr: 0.00026724214509735747
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12560563822143292
  stderr: 0.00011056136665233924
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8718830300067929
  stderr: 0.004931200751033466
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08864162037037036
  stderr: 0.00006897825455598023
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
  value: 0.31413805117505234
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.25035469256255727
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.16805565874571246
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -1.1364296042714068
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 1.2070470456349565
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: -0.2765419023642493
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 63.94535948546565
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7893416286337649
  stderr: 0.001054569315922317
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7558997815186987
  stderr: 0.000988907065220701
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.567251619211193
  stderr: 0.0002315338563562992
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06725161921119305
  stderr: 0.0002315338563562992
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.1179011441941194
  stderr: 0.00018635192053239528
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1737497344594297
  stderr: 0.006436334555108703
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09031861111111111
  stderr: 0.0000731157335587024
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
  value: 0.4956489473163752
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.9939126692953912
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 1.201281017106836
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.027181801999828753
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.2350883151643723
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.4411782827961027
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.945807199664768
  stderr: 0.003526573546655008
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0860728022552633
  stderr: 0.0037692903909954147
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5602717008634566
  stderr: 0.00022478863003154946
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06027170086345657
  stderr: 0.00022478863003154946
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36515990344532784
  stderr: 0.0015325613058782943
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.490477739829036
  stderr: 0.06482956459266118
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15198990740740742
  stderr: 0.00010229193597772786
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
  value: -0.7756347021414244
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -0.2716743970521709
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: -1.0009680372277772
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 1.0160710257553562
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 1.2491719929730496
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 1.3610716526938047
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 47.078034930509624
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9421339654978255
  stderr: 0.00395041313739053
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.048878166014584
  stderr: 0.003265643498502019
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5756802446424762
  stderr: 0.00033956495348438047
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07568024464247625
  stderr: 0.00033956495348438047
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.2089041251899572
  stderr: 0.0017717857397940196
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.191600765382455
  stderr: 0.12641372646934604
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14288962962962962
  stderr: 0.00016233842691160426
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
  value: -1.3825112973974563
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.5434440018973036
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.8576372885991385
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -1.9938868847197457
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -1.1136922030913556
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.4375317076637073
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11787818834811126
  stderr: 0.0017156534433521741
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.0036732341669425406
  stderr: 0.005295515549598034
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
