target: height
quality: paper
seed: 2007103205
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+f4af45107265.src-e950daf99cd5ea3d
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
- name: centre_gamma.lz_16.ratio_1
  value: 0.912091396513721
  stderr: 0.003737052940305673
  headline: true
- name: bulk_gamma.lz_16.ratio_1
  value: 0.9122092672751524
  stderr: 0.0027702602240330157
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_1
  value: 0.5082090580426483
  stderr: 0.000538259014009027
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_1
  value: 0.008209058042648265
  stderr: 0.000538259014009027
- name: stationarity_z.centre_gamma.lz_16.ratio_1
  value: 0.17193967206807992
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_1
  value: 0.15742063691302055
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_1
  value: -0.3185992825105566
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_5
  value: 0.7206084419161773
  stderr: 0.0018187511465666928
  headline: true
- name: bulk_gamma.lz_16.ratio_5
  value: 0.704292149871987
  stderr: 0.001385499728065818
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_5
  value: 0.5381630816966713
  stderr: 0.00045836122010573617
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_5
  value: 0.038163081696671264
  stderr: 0.00045836122010573617
- name: stationarity_z.centre_gamma.lz_16.ratio_5
  value: -0.39666630700825356
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_5
  value: 0.8259216994606596
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_5
  value: -1.4412802103577143
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_25
  value: 0.6068669185420423
  stderr: 0.001729204248709666
  headline: true
- name: bulk_gamma.lz_16.ratio_25
  value: 0.5797963195384007
  stderr: 0.0012700756080715686
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_25
  value: 0.5720139127557917
  stderr: 0.0005652242358856089
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_25
  value: 0.07201391275579172
  stderr: 0.0005652242358856089
- name: stationarity_z.centre_gamma.lz_16.ratio_25
  value: -0.21985258829381285
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_25
  value: 0.38318693908233065
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_25
  value: -0.1648481854532702
  stderr: 1.0
- name: centre_gamma_spread.lz_16.ratio_25_minus_ratio_1
  value: -0.3052244779716786
  stderr: 0.004117731415768012
  headline: true
- name: centre_gamma.lz_32.ratio_1
  value: 0.8965265339229455
  stderr: 0.0017772896969085556
  headline: true
- name: bulk_gamma.lz_32.ratio_1
  value: 0.9056893295531304
  stderr: 0.0014252937515020704
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_1
  value: 0.525065293777601
  stderr: 0.000610551698386054
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_1
  value: 0.025065293777601028
  stderr: 0.000610551698386054
- name: stationarity_z.centre_gamma.lz_32.ratio_1
  value: 1.142119125453468
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_1
  value: 0.3445144565434261
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_1
  value: -1.3338483553679106
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_5
  value: 0.8339885739803958
  stderr: 0.002193755720492001
  headline: true
- name: bulk_gamma.lz_32.ratio_5
  value: 0.8191917952991006
  stderr: 0.0015486853357607581
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_5
  value: 0.5427171271418859
  stderr: 0.0004961035342979933
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_5
  value: 0.04271712714188591
  stderr: 0.0004961035342979933
- name: stationarity_z.centre_gamma.lz_32.ratio_5
  value: 0.17556221995663893
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_5
  value: -0.009515701561631307
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_5
  value: 0.7422933443142697
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_25
  value: 0.7854881255951
  stderr: 0.0022945492656252092
  headline: true
- name: bulk_gamma.lz_32.ratio_25
  value: 0.7589812417749261
  stderr: 0.0015331531728851602
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_25
  value: 0.5643299709511831
  stderr: 0.0005258857837710916
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_25
  value: 0.06432997095118309
  stderr: 0.0005258857837710916
- name: stationarity_z.centre_gamma.lz_32.ratio_25
  value: -0.3828631088968307
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_25
  value: -0.6620183812728997
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_25
  value: 1.7452319959055396
  stderr: 1.0
- name: centre_gamma_spread.lz_32.ratio_25_minus_ratio_1
  value: -0.1110384083278455
  stderr: 0.0029023636917379072
  headline: true
- name: centre_gamma.lz_64.ratio_1
  value: 0.8762371567804038
  stderr: 0.002898650821121188
  headline: true
- name: bulk_gamma.lz_64.ratio_1
  value: 0.9189639959051189
  stderr: 0.001005274399773424
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_1
  value: 0.5574505812822017
  stderr: 0.0004941691851733657
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_1
  value: 0.05745058128220171
  stderr: 0.0004941691851733657
- name: stationarity_z.centre_gamma.lz_64.ratio_1
  value: 0.5849154903233742
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_1
  value: -0.26435670978286224
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_1
  value: 0.13565002376386473
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_5
  value: 0.8541394973421013
  stderr: 0.0026504276755436795
  headline: true
- name: bulk_gamma.lz_64.ratio_5
  value: 0.8701305492062831
  stderr: 0.0017432282687575205
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_5
  value: 0.5630804559380386
  stderr: 0.0005672996033135324
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_5
  value: 0.06308045593803857
  stderr: 0.0005672996033135324
- name: stationarity_z.centre_gamma.lz_64.ratio_5
  value: 1.929026968306556
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_5
  value: 1.32842816289661
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_5
  value: 0.029029510381426198
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_25
  value: 0.8250052813165698
  stderr: 0.002070256390150389
  headline: true
- name: bulk_gamma.lz_64.ratio_25
  value: 0.8205026144807579
  stderr: 0.0017134138317052904
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_25
  value: 0.5750178385021216
  stderr: 0.0006474899203105873
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_25
  value: 0.07501783850212163
  stderr: 0.0006474899203105873
- name: stationarity_z.centre_gamma.lz_64.ratio_25
  value: -0.729386328942996
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_25
  value: -0.8585855195639607
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_25
  value: -0.07224177598080206
  stderr: 1.0
- name: centre_gamma_spread.lz_64.ratio_25_minus_ratio_1
  value: -0.05123187546383401
  stderr: 0.0035620412832735467
  headline: true
- name: centre_gamma.lz_128.ratio_1
  value: 0.9601010584723281
  stderr: 0.009646258135357607
  headline: true
- name: bulk_gamma.lz_128.ratio_1
  value: 1.083723941382421
  stderr: 0.005363987986418075
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_1
  value: 0.5629837823125213
  stderr: 0.000362111466260801
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_1
  value: 0.06298378231252133
  stderr: 0.000362111466260801
- name: stationarity_z.centre_gamma.lz_128.ratio_1
  value: 0.3187944494988652
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_1
  value: 0.7794688280684711
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_1
  value: 0.32289757040031997
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_5
  value: 0.9611184854751718
  stderr: 0.012896467293956168
  headline: true
- name: bulk_gamma.lz_128.ratio_5
  value: 1.0765373608775226
  stderr: 0.009534726337316009
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_5
  value: 0.567503434173665
  stderr: 0.0005306324976932353
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_5
  value: 0.067503434173665
  stderr: 0.0005306324976932353
- name: stationarity_z.centre_gamma.lz_128.ratio_5
  value: 2.80284943676145
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_5
  value: 2.2290414058397174
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_5
  value: 1.5438360521894527
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_25
  value: 0.9298993577841127
  stderr: 0.013009821470564613
  headline: true
- name: bulk_gamma.lz_128.ratio_25
  value: 1.0496838802902622
  stderr: 0.011443027850817931
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_25
  value: 0.5773979693879089
  stderr: 0.0007545663600049846
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_25
  value: 0.07739796938790888
  stderr: 0.0007545663600049846
- name: stationarity_z.centre_gamma.lz_128.ratio_25
  value: 0.2877816552111611
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_25
  value: -0.5363378853252678
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_25
  value: -1.6425801969382094
  stderr: 1.0
- name: centre_gamma_spread.lz_128.ratio_25_minus_ratio_1
  value: -0.03020170068821537
  stderr: 0.016195855973362965
  headline: true
