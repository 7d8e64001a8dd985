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
  value: 0.9102191053365322
  stderr: 0.0011082798793122096
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9125895092554539
  stderr: 0.001077808822985101
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5085999762687624
  stderr: 0.00034110957593559655
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.00859997626876241
  stderr: 0.00034110957593559655
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10753268818958661
  stderr: 0.00008135832166461586
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8285839237940923
  stderr: 0.0036476587579568702
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.0806
  stderr: 0.00008309257159268365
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
  value: 0.951824594721944
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 0.9566943671407699
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.052539637242993834
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 0.7272502801237376
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.9002097194604908
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 0.8224622977563003
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 78.37365029735845
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7201864518004557
  stderr: 0.0008003448880072867
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7030566167999749
  stderr: 0.0007451174649889472
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5379377560212987
  stderr: 0.00019792431264271595
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.037937756021298674
  stderr: 0.00019792431264271595
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11101300419642013
  stderr: 0.00008630418533511716
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9808586465360294
  stderr: 0.0029984864432797925
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08410768518518519
  stderr: 0.00010513229025743162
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
  value: 1.8651715373158266
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 1.4380993466504115
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -0.7809860538048554
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -0.3292204281611697
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.9718210495633535
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.042424741173700764
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6054402055257868
  stderr: 0.0010652325695168921
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5799600049414722
  stderr: 0.0007796931958393424
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5721461230381775
  stderr: 0.00022428530558815066
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07214612303817747
  stderr: 0.00022428530558815066
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12520219445127992
  stderr: 0.00012196333751279564
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.141860306805272
  stderr: 0.007038902280958452
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08715537037037037
  stderr: 0.00009051590570629403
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
  value: -0.8775607931980911
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.7272898826752058
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 2.465798658782398
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.19079284440378513
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.10549167278351616
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.14016077714589914
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.9005268535380858
  stderr: 0.0010913840687979944
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9064055548156229
  stderr: 0.0008441284031166794
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.525130147261187
  stderr: 0.00034478275133992373
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025130147261187008
  stderr: 0.00034478275133992373
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12009218551123384
  stderr: 0.0000846923886171779
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9222770597146576
  stderr: 0.004737711906507633
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08690666666666666
  stderr: 0.00007678755151887799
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
  value: 0.3258689235747771
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -0.47929234874496457
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.1785506154070697
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 0.5461715820064769
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 1.6998943733204537
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -0.8563899418916276
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 75.77249668171983
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8367767926106687
  stderr: 0.001181485416788806
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8203626949976691
  stderr: 0.000718548828436347
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5431672401510179
  stderr: 0.00024942999196016284
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.043167240151017916
  stderr: 0.00024942999196016284
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.1137631526327155
  stderr: 0.0000962340699153995
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.066284422701215
  stderr: 0.005880483925988763
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08815787037037037
  stderr: 0.0000514499382213812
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
  value: -0.9702630612266382
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.7550070254117988
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.8741192672812521
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 1.213145723438037
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.1561272605343829
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.10428545207790652
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7907251019154432
  stderr: 0.0013274718223493134
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7613797372566933
  stderr: 0.000749143061700481
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5640444415939805
  stderr: 0.0003107469830420068
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06404444159398048
  stderr: 0.0003107469830420068
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12414440454988575
  stderr: 0.0001903445406925502
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2166799256177743
  stderr: 0.007631083236131432
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08934657407407408
  stderr: 0.00010026448975220042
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
  value: -0.7604170491639737
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.20569869449928585
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.42377664439372925
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.7977292911517039
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.24895495038113377
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.20141395247408284
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8752996536098103
  stderr: 0.0012459704914092777
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9176448335725618
  stderr: 0.0007537159746044285
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.556252631021145
  stderr: 0.00021837777421169105
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05625263102114497
  stderr: 0.00021837777421169105
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17407028772449362
  stderr: 0.00010559529540563268
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.657626668350414
  stderr: 0.015341260976521722
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10037108796296296
  stderr: 0.000054991253130407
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
  value: -1.0280385712813727
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.9833544573825306
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.009961328897449377
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 0.1438130494814776
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 0.3953657599524746
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.032491975640916236
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 124.40347477520375
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8534619493774318
  stderr: 0.0018104555157351485
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8690691228007427
  stderr: 0.0008367438940175524
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5633141044051486
  stderr: 0.00022946060871886656
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06331410440514862
  stderr: 0.00022946060871886656
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16098524516196494
  stderr: 0.0001758839793837755
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7422778467544737
  stderr: 0.014754513721455993
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09919180555555555
  stderr: 0.00006242211923267994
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
  value: -0.14850553110370918
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.4082554429194301
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 1.7331178207944853
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.8080623274882497
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.06628604007578902
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.23741260943882783
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8229571597431016
  stderr: 0.001282718112770214
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.818129474686206
  stderr: 0.0006549819630910865
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5737415393895433
  stderr: 0.0002432895798184229
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07374153938954331
  stderr: 0.0002432895798184229
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13543292492245282
  stderr: 0.00014063243825201125
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6868822457345054
  stderr: 0.012146137407449138
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09563641203703703
  stderr: 0.00008318884627476903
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
  value: 1.1033422099631962
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -0.2002607435806502
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.4936933662756655
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.6171596420529181
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -0.009334740551143972
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 0.2691014257550901
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9535493428017221
  stderr: 0.00528963626530973
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0887377553544142
  stderr: 0.0044644006613792885
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5634379881955619
  stderr: 0.00020409949244306653
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.0634379881955619
  stderr: 0.00020409949244306653
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3496867230954255
  stderr: 0.0017461852513125495
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.613688141226148
  stderr: 0.08512015682068184
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14986224537037038
  stderr: 0.00010307000821842351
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
  value: 0.13419218430020274
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.25227913073433056
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 2.2070222048060106
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -0.36162980697290953
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -2.1893175182998275
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -1.6043776390744589
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 36.69389987100033
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.977599155937597
  stderr: 0.0057675115672989165
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0930809137166169
  stderr: 0.003916301661343558
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5677171356788032
  stderr: 0.00018494741365840753
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06771713567880322
  stderr: 0.00018494741365840753
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3113221498842782
  stderr: 0.001727234582403418
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.196548801357364
  stderr: 0.09926507798765588
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14865891203703704
  stderr: 0.00009067788185459208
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
  value: 1.0186632071789008
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 1.8908459873314027
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.34128851629476986
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 1.1946411819986424
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -0.3464236751101598
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.9847544640109629
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9266227611781462
  stderr: 0.006290481950412822
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0443404343907905
  stderr: 0.0050469737920601256
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5768967998577609
  stderr: 0.00026063763647045526
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07689679985776088
  stderr: 0.00026063763647045526
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.2027664914209376
  stderr: 0.0012743358681489509
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 7.004571285061829
  stderr: 0.10006643613166943
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.1421389236111111
  stderr: 0.00009473051795140137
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
  value: -0.5353350368186752
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.6383049776463292
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.9361634508127296
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 0.6569181546571795
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -0.68530982239371
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -1.9776296568980118
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.0601522983077003
  stderr: 0.09168933587788039
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.397192910737301
  stderr: 0.07460389127387758
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5458082367027267
  stderr: 0.00014216670909480161
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04580823670272671
  stderr: 0.00014216670909480161
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.534205958639128
  stderr: 0.013307397650007715
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.367298726566419
  stderr: 0.06972200474897601
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19629355324074074
  stderr: 0.0008121397017990435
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
  value: -2.3609597265643285
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: -2.3756767560965777
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: -0.6691411018730196
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: 0.9416178924276017
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 0.9857006658948073
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: 0.7229114428222833
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 23.9067664036144
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.2471908406035634
  stderr: 0.09736979868555265
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.568150349825155
  stderr: 0.0905047339889739
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5459908917455784
  stderr: 0.0001276551913274786
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.045990891745578355
  stderr: 0.0001276551913274786
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5290176894056358
  stderr: 0.012482482540873495
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.3838263135123614
  stderr: 0.06403531645871396
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.195198125
  stderr: 0.0007555047462682636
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
  value: -0.9517197176582487
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -1.0012391734716564
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: -1.2113289713543764
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: 1.3245826432410535
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.49320695432113276
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: -1.6586678553552099
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 2.984370391886182
  stderr: 0.14587950890194995
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.8460746596549917
  stderr: 0.10915215078174176
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5516316124241524
  stderr: 0.0007621739861156819
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05163161242415237
  stderr: 0.0007621739861156819
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3505061990264905
  stderr: 0.01780176745974691
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.4042685511960555
  stderr: 0.04996051219644277
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20183423611111112
  stderr: 0.001100746250372298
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
  value: -0.2669568648785489
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -0.6706274814195375
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5663032009541266
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -0.681947814095857
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 0.2521865875110709
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.7321684010963824
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30477889981074535
  stderr: 0.001537206790919116
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.10980175162264261
  stderr: 0.001718516984134132
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.05234249386670875
  stderr: 0.0017882416565697871
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.026926581623575863
  stderr: 0.00821890594834552
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.07578190642151839
  stderr: 0.17230137965553513
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.026946154594826494
  stderr: 0.00394103215101776
  headline: true
- name: spread_fit.main.amplitude
  value: -34.7425892843099
  stderr: 6.163581541343601
- name: spread_fit.main.exponent
  value: 1.7416157647259722
  stderr: 0.0682955079261503
- name: spread_fit.main.chi2
  value: 1.0069544010766707
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.604425293487767
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8722775812942132
  stderr: 0.008819818705339901
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.35184215573897387
  stderr: 0.21470956028851973
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.7910246085819783
  stderr: 0.29555393167866445
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 854.1573159693168
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 3.3273271107427024e-186
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8889374806167883
  stderr: 0.0038661524572666866
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -14.199359654575309
  stderr: 3.0131347781644315
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.5991831169328157
  stderr: 0.08402843295386032
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 955.3572438600936
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 3.522170478226196e-208
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8396482174898318
  stderr: 0.0021978516365745177
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -104.20798484074467
  stderr: 20.231782534518604
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.1995640500542306
  stderr: 0.07277011524140838
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 439.5957211541267
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 3.491419371934766e-96
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9750777690510054
  stderr: 0.0014399014829051943
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9732394053464939
  stderr: 0.0011218343488214075
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5018028063897796
  stderr: 0.0002717268576987297
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0018028063897795876
  stderr: 0.0002717268576987297
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11311898209684514
  stderr: 0.00008806891203214433
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7174717906677357
  stderr: 0.0025435468286485814
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07761648148148148
  stderr: 0.00007017561342172672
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
  value: -0.3044709311576608
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.19392287829905397
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: -0.10039587426630867
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -0.5871952169492679
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.3971619578937072
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -0.246203124835519
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 45.08942515805349
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6969799630948307
  stderr: 0.0011278621375814517
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6679295528329415
  stderr: 0.0008531088821341023
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5749697959302413
  stderr: 0.0002659458576112845
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07496979593024133
  stderr: 0.0002659458576112845
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13055040757376818
  stderr: 0.0001283781301094549
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9475554038026918
  stderr: 0.005372935516245839
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08337324074074073
  stderr: 0.00008695010549991055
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
  value: -0.6008613361148635
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.7974555064299923
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -1.8637290848755121
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.38339743987232067
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.09670985181594559
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -0.5040100207525282
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9947736843016902
  stderr: 0.001374923698665313
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9915000432299147
  stderr: 0.0009134709724506518
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5014149562753099
  stderr: 0.0003685396135212032
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0014149562753098532
  stderr: 0.0003685396135212032
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11453100440041553
  stderr: 0.00011597579470235962
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6828534843819003
  stderr: 0.0036148292215274964
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08164796296296296
  stderr: 0.00007027991620859244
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
  value: -1.3476982777322748
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -1.1247225502672555
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.3711280736388385
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.24976231907691274
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -0.5127215576219099
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -0.4218781909758361
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 39.462040457514625
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9281200342817858
  stderr: 0.0012637793858624232
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9033732997677404
  stderr: 0.0008267939609236919
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5560950216550361
  stderr: 0.0002810815631145976
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.056095021655036104
  stderr: 0.0002810815631145976
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14834806164208
  stderr: 0.0001678570935738888
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8435166993980328
  stderr: 0.003977031432684239
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08527555555555555
  stderr: 0.0000551320458867629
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
  value: -0.9612569040399624
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -1.0646113860872628
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 1.04368262589141
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -1.0855067230082271
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.029360796019300014
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.1556656117252203
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.997862331941713
  stderr: 0.001404050879172654
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9981913396556686
  stderr: 0.0007245079346085978
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5011686831279917
  stderr: 0.00039070112305294893
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0011686831279916765
  stderr: 0.00039070112305294893
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11531689815413868
  stderr: 0.00012271788995147246
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6638541769932571
  stderr: 0.0024669737345003793
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08380828703703704
  stderr: 0.00004320489713502389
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
  value: 0.145802811501933
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 1.3056533298621584
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -0.533401271397707
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -0.11163854051440268
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.7968838622292027
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.4627660600577284
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 41.90335571290546
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9942411210818218
  stderr: 0.0014773241587785375
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9859803573987026
  stderr: 0.0006045207932788997
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5304615457291203
  stderr: 0.0003191209047696277
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.0304615457291203
  stderr: 0.0003191209047696277
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16093749745271452
  stderr: 0.00028565014790424276
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.716764909922721
  stderr: 0.0036488023109238015
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.0860980324074074
  stderr: 0.00005613789771017223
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
  value: -1.1076330156201089
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.33995259789460824
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -1.1610481110401583
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.6549381049542826
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -1.2233831426503463
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -1.0067211394167048
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0002058291751406
  stderr: 0.0011473537143204583
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9993630061373584
  stderr: 0.0005585801315913021
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5003142429558626
  stderr: 0.0005382456283925938
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0003142429558625759
  stderr: 0.0005382456283925938
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11563745942949862
  stderr: 0.00013125484185766529
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6579064362357462
  stderr: 0.003993595469576047
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08475711805555555
  stderr: 0.000027281947547214335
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
  value: 0.8557189155462419
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -0.05523953784494796
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: -0.785918857656039
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.971725454581711
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.2239801364294193
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: 1.7492069800923917
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 47.12029486585181
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9967355430908189
  stderr: 0.0014818032884894355
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9968718733306655
  stderr: 0.0004938524550689478
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5145329770169492
  stderr: 0.0007339402869666596
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014532977016949222
  stderr: 0.0007339402869666596
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16787362190300725
  stderr: 0.0003487714995252799
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6744340968566195
  stderr: 0.003899489936005762
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08611505787037037
  stderr: 0.000022176997777538275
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
  value: 0.9925427497725885
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -1.5574834201876606
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.059681579098209155
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.5907732664128417
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.45010767885808284
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 0.4221285326928928
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2780978059561747
  stderr: 0.0018290405358718485
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06665365001990442
  stderr: 0.0018674992672775826
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.0036212108598911996
  stderr: 0.002038098511214857
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.00347028608432165
  stderr: 0.0018740761808269848
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.005282701685680027
  stderr: 0.0020054738157104456
- name: spread_fit.elastic.amplitude
  value: -79.00605467636387
  stderr: 12.271274349641219
- name: spread_fit.elastic.exponent
  value: 2.030436251161159
  stderr: 0.057509827955719586
- name: spread_fit.elastic.chi2
  value: 23.588554706215767
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 1.1929497654512865e-6
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0000537971212957
  stderr: 0.0012185279434933794
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -9.885865957996053
  stderr: 13.182436192699516
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 2.157664648964227
  stderr: 0.48945977592983336
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.6405770052999226
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.42350193241616063
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0059991242659418
  stderr: 0.0015372717963661664
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -84.67258261248438
  stderr: 8.493736092446765
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 2.0243228963153577
  stderr: 0.03735911436113498
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 34.13400031361235
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 5.144448868514854e-9
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0024197099048313
  stderr: 0.0014082221514870397
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0019001853718508
  stderr: 0.0007830134259937605
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5003248190264614
  stderr: 0.00027742585253627056
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.00032481902646142036
  stderr: 0.00027742585253627056
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10563072989745785
  stderr: 0.00009875958605010881
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6550403067747622
  stderr: 0.0036099505455879245
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08271564814814815
  stderr: 0.00007179390196188175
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
  value: -0.8081091767962534
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.3787806388020725
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 2.6801302255316024
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.772056272096772
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -0.8113314845459395
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -1.1646872588731267
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.945322142106876
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0029061066714022
  stderr: 0.001221619322848447
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0001656843668911
  stderr: 0.0005263860347791525
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5002410073244181
  stderr: 0.0005425237595458061
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.00024100732441811878
  stderr: 0.0005425237595458061
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.1035371016407578
  stderr: 0.000107763104758073
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6534651547386559
  stderr: 0.003529843880046247
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08507047453703703
  stderr: 0.0000398242646334021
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
  value: -0.566125428205967
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: -0.7868943823002962
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.10180758613345711
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.2575414433687986
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.26163531328107636
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -1.5972778547566095
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.3766594724613612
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
  value: 1.0571797139138726
  stderr: 0.007355837056767803
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2281547262468415
  stderr: 0.006698695683140076
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5727871720121188
  stderr: 0.0001930818421620651
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07278717201211882
  stderr: 0.0001930818421620651
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.31302984192534794
  stderr: 0.0019737825949314356
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.9939154784326767
  stderr: 0.008650001732747803
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14694
  stderr: 0.0001227342124672219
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
  value: -0.8737164292522905
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: -1.197441009436989
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.3406618450513338
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 1.0110255892565756
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -1.271769103953148
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.7835325208714068
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 49.68938727931666
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9671427343317862
  stderr: 0.010338632455681332
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.118770895110386
  stderr: 0.009299488467808191
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5839474664532432
  stderr: 0.0004719707973185847
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08394746645324325
  stderr: 0.0004719707973185847
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17614142372112274
  stderr: 0.0022624453691487225
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9585582950823806
  stderr: 0.009731659514368721
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.1448523148148148
  stderr: 0.000338902198626688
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
  value: -0.4213348388121876
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.11801107697540666
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: -1.0064675079977845
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -1.3671903375078487
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: -1.2637855931919741
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.9174041816718741
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.09003697958208634
  stderr: 0.012688406513797774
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
  value: 1.006968925954368
  stderr: 0.0028092782956985907
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.088870061535849
  stderr: 0.0016835383651280836
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5583396308153851
  stderr: 0.00027667424768787686
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05833963081538507
  stderr: 0.00027667424768787686
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35548977515871594
  stderr: 0.0007604228468113005
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 27.95392537354943
  stderr: 0.8334830602759199
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15615277199074074
  stderr: 0.00024863327950552805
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
  value: 1.7202264646689118
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.2373397901966192
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: -0.07907760036651333
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: -0.0946735755545156
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: -0.055355480976250024
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -0.6576336539980827
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 51.5252212744945
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9799647485921142
  stderr: 0.003497985590421079
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0286701738335398
  stderr: 0.003678159138996335
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5705751150002569
  stderr: 0.0002715892769758605
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07057511500025693
  stderr: 0.0002715892769758605
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23404776628901894
  stderr: 0.0016563250713434769
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 43.78064906603575
  stderr: 0.980135054804243
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14840500578703703
  stderr: 0.000181337367598909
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
  value: -0.2866904201864087
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 0.4189822747215351
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -1.6992647307391455
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -0.9488640330408132
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 1.9573581342253223
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: 2.2691481721188818
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.02700417736225369
  stderr: 0.0044864181407306076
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
  value: 0.9101597576820497
  stderr: 0.0009546886034361997
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.920759381836813
  stderr: 0.0005018346333329846
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5242506574602218
  stderr: 0.00019954961726346957
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024250657460221814
  stderr: 0.00019954961726346957
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12571991034717536
  stderr: 0.00009685797991502293
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8779772548722613
  stderr: 0.005568461303754467
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08878115740740741
  stderr: 0.00007562083093440295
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
  value: -0.34623631594872295
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.31911213088963736
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.40298768291928094
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.1533280097126411
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.18552898764727319
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: -0.5534139055979036
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 74.00128724921699
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7898783159087952
  stderr: 0.0011831535511037023
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7566109076110954
  stderr: 0.0007748644649284959
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5667605081078979
  stderr: 0.00032020825159392223
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06676050810789791
  stderr: 0.00032020825159392223
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11804517135380604
  stderr: 0.00018672150643780783
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.174959107162236
  stderr: 0.006646607022234874
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09028287037037037
  stderr: 0.00005427278118631002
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
  value: 0.2428228694632189
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.10095478158521441
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: -0.5434551644788548
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.0674005497169616
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 0.2048911486620097
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -0.7408522560032275
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.94077820667122
  stderr: 0.004958993270397877
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0777383844486084
  stderr: 0.0037123483887394814
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5599048580528251
  stderr: 0.00015880844390976537
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.05990485805282508
  stderr: 0.00015880844390976537
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3675261415025683
  stderr: 0.001543211578966158
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.618154797353901
  stderr: 0.11403991236432076
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15204135416666667
  stderr: 0.00010510900454932592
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
  value: 0.10283301170223574
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.4534529484233001
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 2.7684521934237893
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: -0.17823439256271162
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: -1.234626520432389
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -2.2722007235155117
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 40.558982793678695
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9354197800659759
  stderr: 0.0036679316524361617
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0542372897231307
  stderr: 0.004706139286891388
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5761861308494348
  stderr: 0.00036892931041624695
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07618613084943482
  stderr: 0.00036892931041624695
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20623591160807406
  stderr: 0.0016889815110664073
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.14558908626182
  stderr: 0.09102183493186372
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.1429954050925926
  stderr: 0.00012150207883299123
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
  value: 1.3077749363689146
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: 0.9487549796637624
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 1.3100739225269171
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.8608644378241023
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -1.0342868776274678
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -1.4861226092392792
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.1202814417732545
  stderr: 0.0015202903193207089
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.005358426605244104
  stderr: 0.006168090211953332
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
