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
  value: 0.910460227751651
  stderr: 0.0011010075171133046
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9127739857896391
  stderr: 0.0008267024502193503
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5086781695341653
  stderr: 0.0001462877572508565
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008678169534165336
  stderr: 0.0001462877572508565
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.1074280232101645
  stderr: 0.00006076596162405014
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8228041522091136
  stderr: 0.004468171576730715
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08056398148148149
  stderr: 0.00008221285263794655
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
  value: -0.32746562036340005
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -0.07457663686043278
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.879244471442958
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.5230844864485031
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.13643567321253208
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.949611719608254
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 72.46326065854485
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.71921185620797
  stderr: 0.000903351355873681
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7018139504953756
  stderr: 0.0006443942127337457
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5376487559144966
  stderr: 0.00023941358414378993
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03764875591449657
  stderr: 0.00023941358414378993
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11103703043893917
  stderr: 0.00007480246709226173
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9824373481699998
  stderr: 0.0035287526365143334
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08414703703703703
  stderr: 0.00010085244471793331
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
  value: -0.24298535490108986
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -0.035482115671173334
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -0.6787347036621312
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.9469555369457257
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.14935096790903832
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -1.7942303713563459
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6030579861101308
  stderr: 0.0011793324172587277
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5784921550426398
  stderr: 0.0008836440376290268
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5718163129431174
  stderr: 0.00026001348937597786
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07181631294311741
  stderr: 0.00026001348937597786
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12527730471196635
  stderr: 0.00009044355299718304
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.138045785173978
  stderr: 0.005575141994679891
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08711074074074074
  stderr: 0.00008192272584924457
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
  value: -0.6831132057131067
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.5282109759261229
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -1.5195100374670771
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.687713088490602
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 0.16179461261691194
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.5155749876883465
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8974268025685531
  stderr: 0.001513010446262637
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9055520837349716
  stderr: 0.000645524098175733
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5254040454405623
  stderr: 0.0001435829384733405
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025404045440562295
  stderr: 0.0001435829384733405
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12011984306450306
  stderr: 0.00010588396740955192
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9297774445332746
  stderr: 0.004684636472824841
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08707851851851851
  stderr: 0.000048981898470699516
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
  value: -0.036568307993993215
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.052900528969137724
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -1.3158889310394326
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.706303677290359
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -0.9910833687414993
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 0.5186923983857059
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 89.41515789881086
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.83734049518556
  stderr: 0.0008066333336010184
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8204845743860412
  stderr: 0.0005833242856175594
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5430944397336472
  stderr: 0.00024465611112142136
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04309443973364724
  stderr: 0.00024465611112142136
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11354052348557818
  stderr: 0.00011398013142731864
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0612923019943221
  stderr: 0.006622543791475903
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08828962962962963
  stderr: 0.00007690229202802766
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
  value: 1.7787215792261801
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 1.30275744405081
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.3143825473093131
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -1.0082234704155164
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.122968083363261
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.41091317164555086
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7863093623329159
  stderr: 0.0011856270172290906
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7590961219449801
  stderr: 0.0006370909749231151
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5637236163178275
  stderr: 0.00024507974659087814
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06372361631782753
  stderr: 0.00024507974659087814
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12403462829568151
  stderr: 0.00016627571349257008
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2081383764526532
  stderr: 0.004500529833802907
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.0894587962962963
  stderr: 0.00008003228237947327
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
  value: -0.08806391107473767
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.9392412648008286
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 1.1022216188105234
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.27858109805496173
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.12861028340198302
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.5990060938098857
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8737480847090516
  stderr: 0.0014429386595089444
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9175373529676748
  stderr: 0.0008060992894862001
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5564839488908045
  stderr: 0.0002528007602400132
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05648394889080455
  stderr: 0.0002528007602400132
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17398924091237078
  stderr: 0.00020409361311395278
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.643618705193884
  stderr: 0.016313367767610203
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.1004025925925926
  stderr: 0.00005463447598605922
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
  value: -0.360892984373254
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.27192212225913853
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.45720730935526716
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 0.11741353983236465
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 0.40319467131473247
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.259837661586737
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 88.20214508320666
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8506798529777977
  stderr: 0.001257825839148516
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8680198668095549
  stderr: 0.0008014031060144112
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5637743219717077
  stderr: 0.0003068204329634393
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06377432197170774
  stderr: 0.0003068204329634393
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16122864937156944
  stderr: 0.00021015862093639803
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7609837546784015
  stderr: 0.0176748880381125
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09917599537037038
  stderr: 0.00004473216888546962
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
  value: -1.4225841501367478
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.39240646511361
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.08508293104074077
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.4662878159367025
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.5989122336253495
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 1.2290476328327447
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8265170886482749
  stderr: 0.0014339300185365904
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8197621072505777
  stderr: 0.0006821367513747926
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5740576089489453
  stderr: 0.0002710727287039114
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07405760894894531
  stderr: 0.0002710727287039114
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13550616567919455
  stderr: 0.00016959455634497277
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6575401756460646
  stderr: 0.011477443101141797
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09549618055555556
  stderr: 0.00005583630298495412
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
  value: -1.4033577380208029
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -0.7864360307345668
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -1.473546553755055
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 1.4950903379183405
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.7711786691723643
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 0.025884389716431422
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9424648792372832
  stderr: 0.004180302605478101
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0801775532181284
  stderr: 0.0026711685037079397
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5635170451113252
  stderr: 0.00024399536832634902
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06351704511132517
  stderr: 0.00024399536832634902
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3533483379507558
  stderr: 0.0012415728157947432
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.505760124855666
  stderr: 0.141522945218727
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14992701388888888
  stderr: 0.00010699589602441554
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
  value: 0.10117984208151257
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.3069903519347041
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.759593634175898
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.43979839859310965
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 0.20870826600004033
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.5590843387493307
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 61.16134836272559
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9777243529912537
  stderr: 0.004258483920809563
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0982514697505277
  stderr: 0.004804107281985433
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5676937119629023
  stderr: 0.00016757447644899715
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.0676937119629023
  stderr: 0.00016757447644899715
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.30965419821211426
  stderr: 0.0025922153054938534
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.376296168612694
  stderr: 0.11554149113671418
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14897395833333332
  stderr: 0.00011283509110260057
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
  value: 0.4026463285979612
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -1.7792359740754786
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.3686662741873866
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 1.4953627105959604
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.3782482372435642
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: -0.07456236318549106
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9308561656648047
  stderr: 0.006656020337736589
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0525488152434994
  stderr: 0.005718915600678492
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5766043959958368
  stderr: 0.00033854766204168967
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.0766043959958368
  stderr: 0.00033854766204168967
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20156369131024013
  stderr: 0.0016170673623729012
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.730478694545151
  stderr: 0.10046676184542483
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14240447916666665
  stderr: 0.000167529916707808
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
  value: 0.7317000713060006
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 0.8500623433305824
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.21910268350788936
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 1.1502324103886903
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -1.2333463113246081
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.4703662414202026
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.091088061485966
  stderr: 0.09859292603488379
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.4710308668916316
  stderr: 0.0936922291615389
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5457897314325109
  stderr: 0.00016088671568772187
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04578973143251086
  stderr: 0.00016088671568772187
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5301831634554007
  stderr: 0.01476694641557094
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.305879762323223
  stderr: 0.05526375284397852
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.1954885300925926
  stderr: 0.0008710173835166439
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
  value: -1.9119847452686887
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: -2.08010310701755
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: -1.8286833324781275
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: 2.173064366779475
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -0.10418993697058043
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.4994880913954613
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 28.710990133760493
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.2615693641095675
  stderr: 0.09672340942709655
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.555649463777011
  stderr: 0.09168787016537581
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5461518942559271
  stderr: 0.00016575394086094434
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04615189425592714
  stderr: 0.00016575394086094434
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5243592724450054
  stderr: 0.014353795546851967
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.3146167534377815
  stderr: 0.06324531073186158
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19506346643518518
  stderr: 0.0006389081327805175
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
  value: 0.7497334473677097
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 0.6379644772962114
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 1.4503493239256555
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.7452156708951378
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.6683659100490659
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: -0.5138562704221634
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.107164665283271
  stderr: 0.11646559809029353
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.983143082522192
  stderr: 0.1677625685978781
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.551202846123419
  stderr: 0.0007401597037214898
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.051202846123418966
  stderr: 0.0007401597037214898
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3721384353400303
  stderr: 0.016005881320621446
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.4358224796910033
  stderr: 0.06618724134509664
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20116114583333333
  stderr: 0.0012022144196249867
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
  value: -0.8277291303908004
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -1.7502566411946432
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: -0.5286140770258905
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: 0.9612865421682698
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: -1.0463152197067365
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: -0.547993758723351
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3074022416415202
  stderr: 0.001613394713991997
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11111744023563719
  stderr: 0.0019222153975253175
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04723099606077674
  stderr: 0.0020342633244410163
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.011608713572478502
  stderr: 0.007859868739980973
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: 0.016076603797305022
  stderr: 0.152593579821203
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.012481908059930158
  stderr: 0.00497188175097812
  headline: true
- name: spread_fit.main.amplitude
  value: -23.006820744220622
  stderr: 3.9637935698573283
- name: spread_fit.main.exponent
  value: 1.5714695921894009
  stderr: 0.06738897622401033
- name: spread_fit.main.chi2
  value: 2.9598903271535693
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.22765017156269618
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8832867810026033
  stderr: 0.003000656759273827
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 3.3533488932543274
  stderr: 4.771000935379448
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.7314458510997208
  stderr: 0.546289757870251
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 781.3117862552547
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 2.189279909606947e-170
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8760742015543284
  stderr: 0.0022171252720245777
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -32.91784845331366
  stderr: 6.179077230306416
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.929103442389774
  stderr: 0.07202137885553925
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 1354.1544127271563
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 8.894170567003623e-295
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8510420706229721
  stderr: 0.002775411159255718
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -47.53949207825882
  stderr: 7.41667171806854
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 1.8960002235724953
  stderr: 0.05963424072987005
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 561.1859836552778
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 1.3804223701056957e-122
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9773244918865036
  stderr: 0.001186602759435161
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.974237800913831
  stderr: 0.001140379074214938
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5016998430647986
  stderr: 0.00031077632653514416
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0016998430647986451
  stderr: 0.00031077632653514416
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.1131924256060973
  stderr: 0.00010464590881324914
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7202383345793182
  stderr: 0.0033567615903158966
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07756342592592592
  stderr: 0.00008918002488074881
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
  value: 1.1483392647887725
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 0.6436236810226679
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.17139116908789684
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.14156766674015592
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7855993569858695
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.45810600384419553
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 33.39706309248036
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6959972854360896
  stderr: 0.00113286133785704
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6673751523845923
  stderr: 0.0008745863133410618
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5750183230120768
  stderr: 0.0002748692700903817
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07501832301207678
  stderr: 0.0002748692700903817
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.1305912875907062
  stderr: 0.0001310829442759227
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9424582355887123
  stderr: 0.004101813277577381
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08340759259259259
  stderr: 0.00007597397385062022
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
  value: 0.0008227108285415738
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 0.5110490103790932
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -0.11898757049037828
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.3795260743160268
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.1721818265622923
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 1.725945604732077
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9931290071525332
  stderr: 0.0014353927308839076
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9915169425376649
  stderr: 0.0006880183158714891
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.501252531772858
  stderr: 0.0003370489885136591
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.001252531772858001
  stderr: 0.0003370489885136591
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11456544323106084
  stderr: 0.0001045032910223097
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6873491600731634
  stderr: 0.003459125117245779
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.0816762962962963
  stderr: 0.000047111906045896014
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
  value: 0.7635960468209702
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 0.5608970467623711
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.0011056307389130486
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.3843006596728022
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -0.2955094760094308
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.6250503313047461
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 43.45757825341532
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9273467587424857
  stderr: 0.001458891825185018
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9020599653423383
  stderr: 0.0007775212245535821
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5556491089481755
  stderr: 0.00036907347115286367
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05564910894817554
  stderr: 0.00036907347115286367
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14801934136983141
  stderr: 0.00012799278170971145
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8303099962836843
  stderr: 0.0042461426219581365
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08516652777777778
  stderr: 0.00009178810163057128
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
  value: 0.3183293142478656
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 1.386956663248963
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 1.4319838549389436
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.4416758133894724
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -0.2978647894166828
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -0.36951782935434474
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9999943147381636
  stderr: 0.0011807807238962277
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9992483110786822
  stderr: 0.0004657644722405866
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5018327704234574
  stderr: 0.00037457594106934857
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0018327704234574194
  stderr: 0.00037457594106934857
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11519528734303107
  stderr: 0.00010502797399749398
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6685236554875331
  stderr: 0.0025792450933003145
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08372432870370371
  stderr: 0.00003905183153355074
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: -2.2441108456511967
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -1.056332987674007
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -0.3049103732468147
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 1.3037230709849386
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.8011166704552943
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 3.0604837115746757
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 46.05540614713157
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9972083377431339
  stderr: 0.0011604125662864734
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9866223711648242
  stderr: 0.0008138412556769071
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5314433178904622
  stderr: 0.0003899188693755741
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.031443317890462175
  stderr: 0.0003899188693755741
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16128108941358235
  stderr: 0.0002482459490472363
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7137251911528054
  stderr: 0.003879993966771107
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08603569444444445
  stderr: 0.00006169472143440275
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
  value: 1.7624421834432413
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 0.5569719618736585
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.7274928801058491
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -1.0552479551455274
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.11691650345201107
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.05625848148504908
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0004655282883164
  stderr: 0.0008753138786601017
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9992643904184374
  stderr: 0.0003655522626669458
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5003145084838443
  stderr: 0.0005851828144739007
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0003145084838442891
  stderr: 0.0005851828144739007
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11580425301198528
  stderr: 0.00010447025094137596
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6603840962177335
  stderr: 0.0031732288026031998
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08468402777777778
  stderr: 0.00003081208694323359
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
  value: 0.611965458726012
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -1.2320887988735865
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: -1.0961583999015934
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.9972441502049805
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.9243033032656166
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -0.8946975342087455
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 36.477927943388
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 1.000089788613439
  stderr: 0.0016503501655430396
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9971749331486028
  stderr: 0.0004270854934383798
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5139629367943914
  stderr: 0.0004789764582144232
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.013962936794391423
  stderr: 0.0004789764582144232
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16777984675562208
  stderr: 0.0003431397899873283
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6712368712589865
  stderr: 0.004233803739022684
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08609798611111111
  stderr: 0.00003462310198662839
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
  value: 0.9001731901061655
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.4394835440276123
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.9477744958807371
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.07520237757728733
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.8972963081414325
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -1.1136186698258046
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.281327206450414
  stderr: 0.001640548968946182
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06578224841004743
  stderr: 0.0020466356904603306
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.002785976995029693
  stderr: 0.0016555363003934581
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.00037573967487736226
  stderr: 0.001868108683958974
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.0037626602928065214
  stderr: 0.0022387683999820942
- name: spread_fit.elastic.amplitude
  value: -80.50957603070349
  stderr: 13.196637633122032
- name: spread_fit.elastic.exponent
  value: 2.0353999551022333
  stderr: 0.06075520973793397
- name: spread_fit.elastic.chi2
  value: 5.654210965429407e-29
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
  value: 1.0014574276766914
  stderr: 0.0014059321406491418
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -1.7013756148102963
  stderr: 1.673581464043593
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.5348886100819112
  stderr: 0.3665706378538166
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 4.557393295562586e-28
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0130057263447332
  stderr: 0.001647369439728022
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -70.11325938261326
  stderr: 7.431389052427003
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9469894767846285
  stderr: 0.03956290262817891
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 48.22545025855869
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 3.799251201649231e-12
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9992093637178387
  stderr: 0.001516272585460476
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9987338280095772
  stderr: 0.0007498761132150575
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.4997799885887863
  stderr: 0.0003231881904150139
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.00022001141121369416
  stderr: 0.0003231881904150139
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10574686805703558
  stderr: 0.0001046937588405903
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6566082031969463
  stderr: 0.0023274314907377426
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08290953703703703
  stderr: 0.00006378103364926628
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
  value: -1.1371051158353243
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -0.4584596905952247
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.15855560156136153
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 2.347468682951882
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -1.7858563750319012
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 1.3565420606738343
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.901398846269467
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.001517505578856
  stderr: 0.0013241887429396935
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0002342218785927
  stderr: 0.0004382085134041299
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.4996748669128681
  stderr: 0.000713421151199551
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.00032513308713189026
  stderr: 0.000713421151199551
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10350275407103741
  stderr: 0.00011553842223355556
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6509243939816622
  stderr: 0.0030927904732551757
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08505538194444444
  stderr: 0.000028151697215672666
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
  value: 1.3766679876348373
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.6935006440255488
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.2695197594005145
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.41336436213492
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.12049788417054243
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.03151015538765526
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 2.9327003702748633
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
  value: 1.0605289486082836
  stderr: 0.010149005620170088
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2288899445658457
  stderr: 0.00882570882950814
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5723799658586031
  stderr: 0.0003155279646659381
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07237996585860307
  stderr: 0.0003155279646659381
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3136949367220228
  stderr: 0.0026246020358239044
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.9918423730644549
  stderr: 0.008205822847276575
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.146819375
  stderr: 0.00014622312616589147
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
  value: -0.3609067468649863
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: -0.2704341686115737
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.22042861030054176
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -0.15634042216904734
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 2.914332825189994
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.7820821435271688
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 42.14480435344959
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9742673236020647
  stderr: 0.01566899235767177
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1305153615273997
  stderr: 0.014498550896900454
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5840451515669282
  stderr: 0.0003640344245015866
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08404515156692816
  stderr: 0.0003640344245015866
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17662422901023128
  stderr: 0.0017675469718281506
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9527463343454974
  stderr: 0.006858411986065917
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14482210648148147
  stderr: 0.00030270339313881824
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
  value: 0.256087129942653
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.07454823089026415
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: -0.8682178832056283
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: 1.9025239225217123
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.2064745478006136
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -0.828727542264274
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.08626162500621892
  stderr: 0.018668680633162602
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
  value: 1.004497892322241
  stderr: 0.005468196353074653
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.084965857919997
  stderr: 0.0024468743143938885
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5580045935489588
  stderr: 0.00019744609361211084
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.058004593548958816
  stderr: 0.00019744609361211084
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35543340319175826
  stderr: 0.0013687155393354042
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.778934062572336
  stderr: 0.727196939299845
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15649739583333333
  stderr: 0.00018104407834041057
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
  value: 1.3745007494994108
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.04319288490745961
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.8482660706745869
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: -0.1395701160475311
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: -0.6953365043179002
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -1.1388832454669349
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 46.499387317776325
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9864967379870607
  stderr: 0.003730261023313611
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.029253131669651
  stderr: 0.002557311454987943
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5708139288175685
  stderr: 0.000267510604332755
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07081392881756854
  stderr: 0.000267510604332755
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23438537023893616
  stderr: 0.001313542667698386
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 44.625810870692014
  stderr: 1.175317320314
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14857420138888888
  stderr: 0.00027927445596937406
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
  value: -0.14042168292182558
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.2287144033218669
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5042189881760453
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -0.3797825951508643
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -2.6849491110154142
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -2.0690638175733413
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.018001154335180236
  stderr: 0.006619366937844709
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
  value: 0.9087026183224953
  stderr: 0.0011917845192660472
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9209024027387314
  stderr: 0.0007052902277035482
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5247103485293123
  stderr: 0.00017964185097589833
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.02471034852931231
  stderr: 0.00017964185097589833
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12574396387871709
  stderr: 0.00011465032651257938
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8695314470778713
  stderr: 0.004010391118832381
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08871962962962963
  stderr: 0.00005800182890268062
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
  value: 0.17240647599638395
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.07306195454334213
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.1860342843041879
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -0.04448185053539483
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.0005335444285312119
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.6068621294242537
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 76.53887341459117
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7889498898901406
  stderr: 0.001130826196084401
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7560991215384116
  stderr: 0.000644209382263973
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5666343122823335
  stderr: 0.00023748346045556802
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06663431228233352
  stderr: 0.00023748346045556802
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11814802710195803
  stderr: 0.00020230801771739946
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1663650463503894
  stderr: 0.006761364064843613
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09025805555555555
  stderr: 0.00005542652499663509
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
  value: 0.8402787460377246
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.05493818783879888
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: -2.0842634045490303
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.04254387796497272
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.8501001615540142
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.39273674114472884
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9396410407770455
  stderr: 0.0034342603608918704
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0791689721469837
  stderr: 0.00352251664776155
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5603768645032816
  stderr: 0.00019808096731202996
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06037686450328161
  stderr: 0.00019808096731202996
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3671684824116737
  stderr: 0.0016212039897040887
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.485801265035927
  stderr: 0.10407154115317073
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15191592592592593
  stderr: 0.0001431607852928479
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
  value: -1.6505131716903665
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -1.4615884144563898
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: -0.29977650597678945
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 1.0562595312929932
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 0.4881884373495145
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.25281551961763515
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 54.63319612824565
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9377174569600301
  stderr: 0.0051189399355283886
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0515178574960138
  stderr: 0.0055968792123724685
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5755945313981371
  stderr: 0.0003016100384544963
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.0755945313981371
  stderr: 0.0003016100384544963
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20984091587719553
  stderr: 0.0017783527378779243
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.033195658457076
  stderr: 0.08134208925476039
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.1429704398148148
  stderr: 0.0001400704924046519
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
  value: 0.05135360753855582
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.3372434530994967
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.03603706611078448
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -0.5285012776551773
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 1.253737347135847
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 1.263804423754368
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11975272843235474
  stderr: 0.0016428993353559188
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.0019235838170154063
  stderr: 0.006164226657898016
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
