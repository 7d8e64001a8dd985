target: height
quality: paper
seed: 4779314235227307824
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+fef48ebe6ea3.src-e950daf99cd5ea3d
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=4779314235227307824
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
  value: 0.9107552632181395
  stderr: 0.0022809013210276165
  headline: true
- name: bulk_gamma.lz_16.ratio_1
  value: 0.9104963936244413
  stderr: 0.00209911829598968
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_1
  value: 0.5081045313378826
  stderr: 0.0004828611956357523
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_1
  value: 0.008104531337882581
  stderr: 0.0004828611956357523
- name: stationarity_z.centre_gamma.lz_16.ratio_1
  value: -0.4068230906753107
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_1
  value: -0.4796177241798378
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_1
  value: -0.5530959868560991
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_5
  value: 0.7218785281808647
  stderr: 0.002120127444715922
  headline: true
- name: bulk_gamma.lz_16.ratio_5
  value: 0.704467527790374
  stderr: 0.0015459575997808536
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_5
  value: 0.5382516045445457
  stderr: 0.00044030247532565243
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_5
  value: 0.03825160454454568
  stderr: 0.00044030247532565243
- name: stationarity_z.centre_gamma.lz_16.ratio_5
  value: 2.1769792485588653
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_5
  value: 1.3298482479925675
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_5
  value: 0.2208971466719461
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_25
  value: 0.603793534286586
  stderr: 0.002292384618985322
  headline: true
- name: bulk_gamma.lz_16.ratio_25
  value: 0.5789369172264898
  stderr: 0.0017716086063389563
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_25
  value: 0.5712833972501342
  stderr: 0.0006051060825850351
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_25
  value: 0.07128339725013422
  stderr: 0.0006051060825850351
- name: stationarity_z.centre_gamma.lz_16.ratio_25
  value: -0.1358629064601332
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_25
  value: -0.24299742499940982
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_25
  value: -0.017138854320505204
  stderr: 1.0
- name: centre_gamma_spread.lz_16.ratio_25_minus_ratio_1
  value: -0.3069617289315535
  stderr: 0.0032338116948310404
  headline: true
- name: centre_gamma.lz_32.ratio_1
  value: 0.903110205011745
  stderr: 0.0021621585477294013
  headline: true
- name: bulk_gamma.lz_32.ratio_1
  value: 0.9067293568067305
  stderr: 0.0013729081865051394
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_1
  value: 0.5245154396325331
  stderr: 0.0005092904226468431
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_1
  value: 0.02451543963253311
  stderr: 0.0005092904226468431
- name: stationarity_z.centre_gamma.lz_32.ratio_1
  value: 1.7979540527066746
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_1
  value: 0.7505503442209893
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_1
  value: 2.4949905601797706
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_5
  value: 0.836311266743281
  stderr: 0.0029492029093089477
  headline: true
- name: bulk_gamma.lz_32.ratio_5
  value: 0.8178725466502331
  stderr: 0.0020725111909119013
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_5
  value: 0.5421614495565141
  stderr: 0.0005565614483212143
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_5
  value: 0.04216144955651413
  stderr: 0.0005565614483212143
- name: stationarity_z.centre_gamma.lz_32.ratio_5
  value: -0.05484230398704521
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_5
  value: 0.7446801055528763
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_5
  value: -0.931856778174192
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_25
  value: 0.788889831096193
  stderr: 0.002272758679341954
  headline: true
- name: bulk_gamma.lz_32.ratio_25
  value: 0.760104588868297
  stderr: 0.0014369770788371856
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_25
  value: 0.5636461066739127
  stderr: 0.0006708942883850732
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_25
  value: 0.06364610667391268
  stderr: 0.0006708942883850732
- name: stationarity_z.centre_gamma.lz_32.ratio_25
  value: 1.6369823327336956
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_25
  value: 1.0964040193947893
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_25
  value: 1.6683929230940382
  stderr: 1.0
- name: centre_gamma_spread.lz_32.ratio_25_minus_ratio_1
  value: -0.11422037391555195
  stderr: 0.003136935064683918
  headline: true
- name: centre_gamma.lz_64.ratio_1
  value: 0.8775724925991097
  stderr: 0.0020078223228185126
  headline: true
- name: bulk_gamma.lz_64.ratio_1
  value: 0.9202248185089839
  stderr: 0.000980400530495156
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_1
  value: 0.5557922822068557
  stderr: 0.0005020751709793389
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_1
  value: 0.055792282206855726
  stderr: 0.0005020751709793389
- name: stationarity_z.centre_gamma.lz_64.ratio_1
  value: 3.4299228477711905
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_1
  value: 2.3982462763037384
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_1
  value: -0.4385589477262619
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_5
  value: 0.8520004392255782
  stderr: 0.002368995239836487
  headline: true
- name: bulk_gamma.lz_64.ratio_5
  value: 0.8698274301966792
  stderr: 0.0012980444326603396
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_5
  value: 0.563257126091878
  stderr: 0.0004880188653331286
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_5
  value: 0.06325712609187795
  stderr: 0.0004880188653331286
- name: stationarity_z.centre_gamma.lz_64.ratio_5
  value: 0.5168482655165878
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_5
  value: -1.083162476054287
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_5
  value: -1.3177404798589694
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_25
  value: 0.8240489199227392
  stderr: 0.002791298995954125
  headline: true
- name: bulk_gamma.lz_64.ratio_25
  value: 0.8173763264706437
  stderr: 0.0022108320991272258
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_25
  value: 0.5733216195354267
  stderr: 0.00048552066378486114
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_25
  value: 0.07332161953542671
  stderr: 0.00048552066378486114
- name: stationarity_z.centre_gamma.lz_64.ratio_25
  value: 0.0532035864592383
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_25
  value: -1.619984423881645
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_25
  value: -0.05948018738003375
  stderr: 1.0
- name: centre_gamma_spread.lz_64.ratio_25_minus_ratio_1
  value: -0.053523572676370534
  stderr: 0.0034384154148128804
  headline: true
- name: centre_gamma.lz_128.ratio_1
  value: 0.9583130819075711
  stderr: 0.00871116208933558
  headline: true
- name: bulk_gamma.lz_128.ratio_1
  value: 1.0894374194818022
  stderr: 0.006190737412705351
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_1
  value: 0.5632769319016486
  stderr: 0.00048100489344252113
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_1
  value: 0.06327693190164863
  stderr: 0.00048100489344252113
- name: stationarity_z.centre_gamma.lz_128.ratio_1
  value: -0.34572395590713084
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_1
  value: -1.4220602177393062
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_1
  value: -1.964616701179889
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_5
  value: 0.9637538412385417
  stderr: 0.009936198684709144
  headline: true
- name: bulk_gamma.lz_128.ratio_5
  value: 1.0802330417880908
  stderr: 0.008345507605415923
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_5
  value: 0.5673335377588375
  stderr: 0.0004725819776942755
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_5
  value: 0.06733353775883755
  stderr: 0.0004725819776942755
- name: stationarity_z.centre_gamma.lz_128.ratio_5
  value: -1.223107763621535
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_5
  value: -0.5263573714784971
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_5
  value: -1.4124578462480528
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_25
  value: 0.9233175824569223
  stderr: 0.015784432227354366
  headline: true
- name: bulk_gamma.lz_128.ratio_25
  value: 1.0412326551236357
  stderr: 0.01090424942549955
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_25
  value: 0.5767010670187368
  stderr: 0.00043334939405154023
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_25
  value: 0.0767010670187368
  stderr: 0.00043334939405154023
- name: stationarity_z.centre_gamma.lz_128.ratio_25
  value: 0.08884388085397557
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_25
  value: -0.09811403576429091
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_25
  value: 0.5081054332844186
  stderr: 1.0
- name: centre_gamma_spread.lz_128.ratio_25_minus_ratio_1
  value: -0.03499549945064884
  stderr: 0.018028661783022624
  headline: true
