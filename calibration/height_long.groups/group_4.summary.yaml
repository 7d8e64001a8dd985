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
  value: 0.9081056233103828
  stderr: 0.0013445850659851394
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9096350261745968
  stderr: 0.0010305808763031157
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5087274574386382
  stderr: 0.0002038766683610852
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008727457438638231
  stderr: 0.0002038766683610852
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10749054144464741
  stderr: 0.0000703256655778934
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8262160966954173
  stderr: 0.0034972100681712067
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08060685185185185
  stderr: 0.00008215163116276595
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
  value: -0.4925095534787836
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -1.5738346115843196
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.3673095280571619
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 0.21235971610972496
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 1.0098918948088371
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.9243077511010785
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 69.93248422385494
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7189013290150313
  stderr: 0.0009775768471966763
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7015503700058207
  stderr: 0.000700896526686721
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5377633300917938
  stderr: 0.0002343487534835144
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03776333009179378
  stderr: 0.0002343487534835144
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11105185537968949
  stderr: 0.00009395482643830176
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9783881975255531
  stderr: 0.004477288880835847
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08408981481481481
  stderr: 0.00011112017029154755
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
  value: -0.6462762619328122
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -0.9802232235984674
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -1.0863332469807923
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.1599553785540601
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.4972689928430317
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -0.7111904111004301
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6046793573864249
  stderr: 0.0008950553782557971
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5794002805882327
  stderr: 0.0005956709969596053
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.572218762922338
  stderr: 0.00023209542616480308
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07221876292233798
  stderr: 0.00023209542616480308
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12529961552462815
  stderr: 0.00012073686940077829
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.143145499414846
  stderr: 0.005674529690940283
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08685722222222222
  stderr: 0.00010083646171707664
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
  value: -1.325630670224536
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -1.0188994666424618
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 1.2667397360719213
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.4573913219011703
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 0.9618024437055512
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -0.8293029944560072
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8996842661314918
  stderr: 0.0010724705925039767
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9062168239520199
  stderr: 0.0008301685094879626
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5255342528125566
  stderr: 0.00028100659787409077
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025534252812556613
  stderr: 0.00028100659787409077
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12012262309063353
  stderr: 0.0000938416103791367
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9110819589906527
  stderr: 0.004653017046081701
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08696569444444445
  stderr: 0.00007739829957702346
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
  value: -0.5439477667990368
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.036264860426660585
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.535946341358932
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 0.007144250918458753
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -1.075573399683038
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.788072716795993
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 84.40998820427257
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8346449574997301
  stderr: 0.0012282765259658244
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8188915384412759
  stderr: 0.0008464211755140643
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5426333417294319
  stderr: 0.0002982637204328875
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042633341729431895
  stderr: 0.0002982637204328875
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11375604504686228
  stderr: 0.00011838278864558383
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0618834417360745
  stderr: 0.005141214147566871
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08815671296296296
  stderr: 0.000046332715794923005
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
  value: 1.7140177567010448
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 1.170051530571338
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -1.77286287450357
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.1811762787780193
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 0.5240373577054732
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.5040106974392002
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7885535958053461
  stderr: 0.001176339036197806
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7594251631627925
  stderr: 0.0007055075733439771
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5642782067763514
  stderr: 0.00023997547844250812
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06427820677635143
  stderr: 0.00023997547844250812
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12402757852352507
  stderr: 0.00019810991970496184
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.215772012638088
  stderr: 0.0052216346014700675
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.0894738425925926
  stderr: 0.00006440841407736968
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
  value: 0.4493486645080651
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.9294416821696139
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.23332907301955322
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.4661093476450747
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.16325354523181193
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 1.3531158607781737
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8741086582249348
  stderr: 0.0014472234930467103
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9172907210897804
  stderr: 0.0008022101921101949
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5560226818699232
  stderr: 0.0003016626299148629
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05602268186992321
  stderr: 0.0003016626299148629
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17429154783336243
  stderr: 0.00019031869918576452
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6673463583390469
  stderr: 0.014638728206009944
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10042488425925926
  stderr: 0.000048297633094315425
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
  value: -1.6289370257487275
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -1.3304088980945619
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.500907061567987
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 1.2678462369975212
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.3677688511466592
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.9690530358924242
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 94.07894586872436
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8536547901205104
  stderr: 0.0012133898796747758
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8699318231345479
  stderr: 0.0007523808014440317
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5638973312696784
  stderr: 0.0002723815224363664
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06389733126967845
  stderr: 0.0002723815224363664
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.1610757142240693
  stderr: 0.0002143614281171277
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.74788755792849
  stderr: 0.011804308532899158
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09915194444444445
  stderr: 0.000059305708622049184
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
  value: -1.3231965040423497
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.29608448488037564
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -0.3291230293142493
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.4721263976490888
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -1.2688564980113428
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 1.6280800536006481
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8264157082606567
  stderr: 0.0014686466822923505
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.820950856400249
  stderr: 0.0009682435521092701
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5739978347209383
  stderr: 0.0002072378371877487
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07399783472093835
  stderr: 0.0002072378371877487
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13564711366392615
  stderr: 0.00020298426774820056
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6832851211040911
  stderr: 0.014197196289724438
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09554847222222222
  stderr: 0.0000526716985200007
- name: sampled_collisions.main.lz_64.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: 0.8421761550084573
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 0.05472774108341418
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -0.2475518158795876
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -0.41221380288505804
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 3.247293797006464
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 1.897928563185355
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9589284869362532
  stderr: 0.005158358263191072
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.09548304550061
  stderr: 0.004342861606557143
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5633392825324252
  stderr: 0.0002637923501556965
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06333928253242516
  stderr: 0.0002637923501556965
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.34847949299040865
  stderr: 0.0013350194750228303
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.5876844836692845
  stderr: 0.07339856638056891
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14984306712962964
  stderr: 0.00011285074002253959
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
  value: -0.8860161352359818
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -1.441880355598517
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.6719354182371783
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.9311972636338907
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 1.1964083111402417
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.027882676657618476
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 47.51837668504268
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9628550559585425
  stderr: 0.0055695766153580975
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0851643801554698
  stderr: 0.004922466658108148
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.567523600053945
  stderr: 0.0002193536985821934
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06752360005394498
  stderr: 0.0002193536985821934
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31485680411891837
  stderr: 0.0023155210836949603
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.037015353792412
  stderr: 0.11333617548948725
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14871961805555556
  stderr: 0.00011960091169347082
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
  value: 2.288219379712868
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 1.6778957849756104
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 1.0633475202003746
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.7218773122233214
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -1.1872841960454956
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.29432811101141654
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.926438620389426
  stderr: 0.005878069192435672
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.045375055059414
  stderr: 0.004263790837999332
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5768001136790895
  stderr: 0.000264462512829175
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07680011367908945
  stderr: 0.000264462512829175
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.2034776561180519
  stderr: 0.0019882887238283167
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.841306578303577
  stderr: 0.12456620181472586
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.1423485185185185
  stderr: 0.00015462655150273388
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
  value: -0.3183170564757643
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.46144180852443933
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5145953747930785
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.7229191999854466
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 0.7605575049613952
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -0.013743559572183069
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.284383716550448
  stderr: 0.08290717070871638
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.7127762011613754
  stderr: 0.07286187584078829
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5460446440073086
  stderr: 0.0002112972212795508
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.046044644007308566
  stderr: 0.0002112972212795508
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5052244278929839
  stderr: 0.013431234181643178
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.331566568079878
  stderr: 0.05263648917398336
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.1963542013888889
  stderr: 0.0009110738893553117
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
  value: 1.3147181018936787
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 0.7995515185880364
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 1.2514627662843043
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -1.2076313896416497
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -1.1659705330165966
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: 0.1258185788348865
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 33.097977986539014
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.3480091358610995
  stderr: 0.11709779077461793
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.702882933057603
  stderr: 0.10778410222108793
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5463879478744311
  stderr: 0.0001653023266578301
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.046387947874431124
  stderr: 0.0001653023266578301
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5135307712360926
  stderr: 0.014156214846060671
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.357632705100142
  stderr: 0.08499072124999546
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19473151620370371
  stderr: 0.0006542043475197973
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
  value: -1.0317927218815262
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -1.4207526184739756
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.04460899006193579
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: 0.9010925436594671
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 0.7793599198967952
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 1.4558829285582262
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.0436957910836173
  stderr: 0.16496262819693688
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 3.2308506293010804
  stderr: 0.1450783188530777
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5512738506284257
  stderr: 0.0005826295989939158
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05127385062842571
  stderr: 0.0005826295989939158
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.36093900317173155
  stderr: 0.010571908934292792
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.5558986671072477
  stderr: 0.06631302128464901
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20256656828703704
  stderr: 0.0009237247504246263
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
  value: 0.4401299229805598
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -0.6224310778451767
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: -0.7994411619227956
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: 0.6337848419961974
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: -0.1307200338678283
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: -0.9966501691506162
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30342626592395794
  stderr: 0.0016152501756120906
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11113067032614565
  stderr: 0.0015918438051104808
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.047692949964278086
  stderr: 0.002061887221997035
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.03248986654682717
  stderr: 0.007820508768775403
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.2406879254668306
  stderr: 0.1846246669775333
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.024610984340026593
  stderr: 0.010150306924463727
  headline: true
- name: spread_fit.main.amplitude
  value: -30.074535037179302
  stderr: 9.095381430104549
- name: spread_fit.main.exponent
  value: 1.6882713463384857
  stderr: 0.12161497168537898
- name: spread_fit.main.chi2
  value: 1.3404980331473682
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.24694615816957177
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8808492138848278
  stderr: 0.005949822436117363
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.5064434751100942
  stderr: 0.4671754722061757
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.0345152907217348
  stderr: 0.3982211145735947
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 1158.6930742625389
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 2.4717003218712617e-252
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8711168527208638
  stderr: 0.0023561659885432762
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -33.731968331617516
  stderr: 8.341542287726796
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.9484688442329812
  stderr: 0.09385482907040066
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 776.281105092778
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 2.7083190606087384e-169
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.9799530295906191
  stderr: 0.012269052443233293
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -5.5384403210692845
  stderr: 0.5582868138950704
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 0.9708759463503835
  stderr: 0.04772047290279428
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 160.78365522546255
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 7.628368150117598e-37
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9760942729257818
  stderr: 0.0012434716707533237
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9744891451136455
  stderr: 0.0008509875440824879
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5017374933741134
  stderr: 0.0001553009872871232
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0017374933741134413
  stderr: 0.0001553009872871232
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11316144494267778
  stderr: 0.00008880415992181554
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7153115635683592
  stderr: 0.002704049715459568
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07762629629629629
  stderr: 0.00008463735227894814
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
  value: -1.3273343671304552
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -2.1686088947040356
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: -1.5452897878686733
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -0.9464351796941031
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.7298010885729252
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.4135963822692613
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 37.3016044804133
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.694470726585277
  stderr: 0.0006801770851983468
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6667516406641494
  stderr: 0.0006242117686153342
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5754323584604721
  stderr: 0.0002450171858263839
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07543235846047214
  stderr: 0.0002450171858263839
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13045182252531706
  stderr: 0.00011471122788686581
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9478890641576448
  stderr: 0.00425386111729506
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08330398148148148
  stderr: 0.00011460425250823741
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
  value: -0.13243196001784457
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.04228926301381101
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 1.2092631813455976
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.16428611948958963
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.48569563186353626
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.485079135683965
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9937490992807755
  stderr: 0.001768535967869432
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.991082097665781
  stderr: 0.001016013869743354
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5011716965214812
  stderr: 0.00025103139123751724
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0011716965214811914
  stderr: 0.00025103139123751724
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11451999670990193
  stderr: 0.00010534206844348182
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6827731834190458
  stderr: 0.0031303139097609515
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08167430555555556
  stderr: 0.000059780570751988904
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
  value: 1.0195275937778083
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 0.8747884922880645
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -1.2254254768679906
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.2980838456999702
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -0.3537181700678362
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.14465294948576504
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 44.20646343881208
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9235646854085529
  stderr: 0.001312205453740909
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9008852739634373
  stderr: 0.0008282656956047482
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5550515228304852
  stderr: 0.00035062196544294777
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.0550515228304852
  stderr: 0.00035062196544294777
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14810107584316742
  stderr: 0.0002068599389897076
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8353110159197414
  stderr: 0.0042531450419117465
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08520240740740741
  stderr: 0.00006068762539612543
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
  value: 0.9173860020620503
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 1.29452232027457
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.16299451180878202
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.4859405369482354
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 1.620395354370212
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 1.8133584169255843
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9963417751728089
  stderr: 0.0011799002236076344
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9984604304123581
  stderr: 0.0005619013171894167
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5005309650145356
  stderr: 0.00042210696245206087
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0005309650145356448
  stderr: 0.00042210696245206087
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.1153760193319741
  stderr: 0.0000908765955920952
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6665326710472982
  stderr: 0.003787508869605658
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08374189814814814
  stderr: 0.00004280839376120185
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
  value: 1.4795608222822876
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 1.167148493191316
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.09127871835152901
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -0.544965686038502
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.5962158792689887
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 1.7187959127417112
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 41.62222997008366
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9931676505001708
  stderr: 0.001240050367821266
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.985334746894017
  stderr: 0.0005148836392886762
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5313356729279349
  stderr: 0.0003693542452619292
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03133567292793493
  stderr: 0.0003693542452619292
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16063871037364758
  stderr: 0.0002996176238635545
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7139131444394992
  stderr: 0.00400917648021447
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08599983796296297
  stderr: 0.000052862324125222074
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
  value: 0.5797349478676667
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.6335713074507183
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.13777927708158064
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.49741486999183393
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.2344321171563087
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -1.582708827408252
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0012699665216709
  stderr: 0.0009618034371837256
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 1.000391368379309
  stderr: 0.00038272495716681497
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5000949818723495
  stderr: 0.0005165371131818411
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.00009498187234946442
  stderr: 0.0005165371131818411
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11573212237774022
  stderr: 0.00012446727703862217
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6564068628850558
  stderr: 0.003463611364498563
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08471765046296297
  stderr: 0.00003509030718644018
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
  value: 1.7315514925658528
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 0.670196032447692
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 1.6005255011768555
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.08355803820977276
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 2.5670630821858436
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -1.0633592516920343
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 35.71313043738727
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9989499599836605
  stderr: 0.001377699030741678
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9976927859905057
  stderr: 0.000591152406509723
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5148784025611379
  stderr: 0.0005200826393465953
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014878402561137927
  stderr: 0.0005200826393465953
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16773958105282635
  stderr: 0.00031750664571596817
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6670918823626084
  stderr: 0.003298143995009692
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08613598379629629
  stderr: 0.000028041622789933382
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
  value: -0.25686917007096216
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -2.216238351906089
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.33300208107826007
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.10850251514666807
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 1.3839764417879064
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -2.767381130165996
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2816235463405048
  stderr: 0.0014173435233545118
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.07018441387222263
  stderr: 0.002202181332786938
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.0031741246726381123
  stderr: 0.0017116919852599073
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.002320006538010344
  stderr: 0.0016802144122358277
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.007255455933708998
  stderr: 0.0018829795601313748
- name: spread_fit.elastic.amplitude
  value: -72.75505846689529
  stderr: 11.680652615308006
- name: spread_fit.elastic.exponent
  value: 1.9938296991679967
  stderr: 0.05948182999899965
- name: spread_fit.elastic.chi2
  value: 34.47556978756447
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 4.3163501423764706e-9
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.002494510488185
  stderr: 0.0020781839536425637
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -0.9060689033499486
  stderr: 0.7904235621755924
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.2776495750458683
  stderr: 0.3361134648249878
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 3.8559361535290084
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.049570256487697126
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0094432047583715
  stderr: 0.001487112504107919
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -64.32457644004786
  stderr: 5.892622116469365
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9184090962228768
  stderr: 0.03432784308672094
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 36.85678444299326
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 1.2713291694434975e-9
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9990443647444357
  stderr: 0.001347953183685997
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9998021959354544
  stderr: 0.000712361803876061
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5002089443674868
  stderr: 0.0002692853589484586
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.00020894436748675194
  stderr: 0.0002692853589484586
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10568926618829003
  stderr: 0.00010524188531549855
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6543252848510395
  stderr: 0.0026457578377259727
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08285402777777778
  stderr: 0.00006025338539924306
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
  value: -0.13635951438791657
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -1.5908775404025555
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -1.3854729666240513
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.6611157523583427
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -0.45633153483657235
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.6403458243386041
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 1.7529046736613478
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0002865399646723
  stderr: 0.0012948663729090845
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9998690602129972
  stderr: 0.00032122386698959566
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5006963879727078
  stderr: 0.0004944141963860489
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.0006963879727077682
  stderr: 0.0004944141963860489
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10352322089307683
  stderr: 0.00012612245884446226
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6572610492529134
  stderr: 0.004099453131394608
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08512520833333333
  stderr: 0.00003993014705673402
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
  value: 0.43318994655580845
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.5417936520975132
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.04582127382213724
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.6046872704495574
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: -1.8701600180478928
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.1785222874209755
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 2.9101677133644803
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
  value: 1.068279881834059
  stderr: 0.008909753406775625
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2303441187581343
  stderr: 0.007217776598106058
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5723621641615636
  stderr: 0.00023063815849483604
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.0723621641615636
  stderr: 0.00023063815849483604
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.31559653427412204
  stderr: 0.001974833548169229
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.9988365155716147
  stderr: 0.008104380474982308
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.1469000462962963
  stderr: 0.0001735158296998258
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
  value: 0.9549076575713681
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 0.8931281910788984
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.33710691922068603
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -1.6418946961623628
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -0.36290607250256673
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.13992915238153616
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 60.4162514930407
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9748495330269872
  stderr: 0.013345261647320262
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1371471909677415
  stderr: 0.010412851190015483
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5842411443315557
  stderr: 0.00039504673477916343
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08424114433155572
  stderr: 0.00039504673477916343
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.1771758197073337
  stderr: 0.0017186035081636457
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9729905368900548
  stderr: 0.00892375126597392
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14468868055555556
  stderr: 0.0003349876809380683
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
  value: 1.2599146030538306
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 2.0815305436519917
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 1.908662882904573
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.7311142337976329
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: -0.9483020222154992
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -1.546043178332457
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.0934303488070719
  stderr: 0.016046174441435784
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
  value: 1.0107683207695202
  stderr: 0.004194138194587757
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0870622151678855
  stderr: 0.002984086939021158
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5579755975413879
  stderr: 0.00020617074703570306
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.057975597541387924
  stderr: 0.00020617074703570306
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3559468535957142
  stderr: 0.0012387727471030272
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.404791536450084
  stderr: 0.8155113506200634
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15626642939814814
  stderr: 0.00019681529617521272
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
  value: 0.7242305914719793
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: 2.402480798705427
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: -0.3484598865519412
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: -1.3820253431969203
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.42350860762646864
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.6553909316024651
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 45.7479909900045
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9897387122122554
  stderr: 0.0034606894188685677
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0299387941789901
  stderr: 0.0027045923759716722
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5709269417966724
  stderr: 0.0002595865803761598
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07092694179667236
  stderr: 0.0002595865803761598
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.2328512113905555
  stderr: 0.0017797425345900907
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 44.819889280549056
  stderr: 0.6226961787103306
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14855688078703705
  stderr: 0.00017590591635939154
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
  value: -0.6537309779842515
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: -0.7904114713635259
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.9114605156930022
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -0.3400637017805977
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -1.6167376517502308
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -0.7193944356410612
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.021029608557264767
  stderr: 0.00543756990292251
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
  value: 0.9102964219984441
  stderr: 0.0011021979855951594
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9218877929535381
  stderr: 0.000690671809517117
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5245520717996657
  stderr: 0.00013850280190784014
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024552071799665676
  stderr: 0.00013850280190784014
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12559216206641202
  stderr: 0.00013128046011463295
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8747365116403466
  stderr: 0.00546044573050374
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08894222222222223
  stderr: 0.00006921012756413412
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
  value: 0.7319323930481253
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.6883686679423917
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.41157118494696665
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -0.37763337596373475
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.9177480478007315
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.07928522375645512
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 72.58569957465438
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7895928733050547
  stderr: 0.0007799452261954445
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7561991361678022
  stderr: 0.0007259604362340753
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5668283461370349
  stderr: 0.00020781027344104574
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06682834613703492
  stderr: 0.00020781027344104574
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11801593161535438
  stderr: 0.00010923454423546628
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1705903984248125
  stderr: 0.006571242491109336
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09035421296296296
  stderr: 0.00008687047826359926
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
  value: -0.27777769422692195
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -0.5198150659919929
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: -1.4331639592347787
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.5186694497359037
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.1922952118605271
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 1.1384412181762869
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9368012710758954
  stderr: 0.00618462422681813
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0788917722624192
  stderr: 0.004245717723834989
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5601574152308544
  stderr: 0.000271053592606089
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06015741523085438
  stderr: 0.000271053592606089
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36583510329684304
  stderr: 0.0012732654590320918
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.647688582874207
  stderr: 0.12434039036489168
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.1518517824074074
  stderr: 0.0001147046919001303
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
  value: 1.842719581713836
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.13215914464671794
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: -0.563389309611094
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: -0.5006514479626786
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 1.5397813051344682
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 1.1108753780114242
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 40.862430266205955
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.945639690587269
  stderr: 0.005616998615019858
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0524826779113654
  stderr: 0.0040473444642776975
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5762526860368694
  stderr: 0.0002635694572871554
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07625268603686941
  stderr: 0.0002635694572871554
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.21268885373906418
  stderr: 0.0012153135808896506
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.718693078495451
  stderr: 0.07964439051858975
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14270483796296296
  stderr: 0.0001368975727702434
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
  value: -1.2667460617609143
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -1.366353298911695
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -0.04936178433353023
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.37272595854689855
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 1.4317133016417383
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.26620668025931304
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.1207035486933894
  stderr: 0.0013502425542527869
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: 0.008838419511373652
  stderr: 0.008354654407459399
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
