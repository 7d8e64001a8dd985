target: height
quality: paper
seed: 9954182707246275466
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+fef48ebe6ea3.src-e950daf99cd5ea3d
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=9954182707246275466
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
  value: 0.9137001626496067
  stderr: 0.0024462958047231217
  headline: true
- name: bulk_gamma.lz_16.ratio_1
  value: 0.9131134195878522
  stderr: 0.0022141290606338534
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_1
  value: 0.5090007250380889
  stderr: 0.0005743291109002502
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_1
  value: 0.009000725038088908
  stderr: 0.0005743291109002502
- name: stationarity_z.centre_gamma.lz_16.ratio_1
  value: 0.2430736710953709
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_1
  value: 0.16923739040655705
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_1
  value: -0.30905794296176625
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_5
  value: 0.717394637266194
  stderr: 0.0030851906059354084
  headline: true
- name: bulk_gamma.lz_16.ratio_5
  value: 0.7001744161657024
  stderr: 0.0023471763918555054
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_5
  value: 0.5380816162855081
  stderr: 0.0005293368208310097
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_5
  value: 0.0380816162855081
  stderr: 0.0005293368208310097
- name: stationarity_z.centre_gamma.lz_16.ratio_5
  value: 0.5124629544708509
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_5
  value: 0.5044313900949116
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_5
  value: -1.431406755063657
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_25
  value: 0.6058603982083957
  stderr: 0.001521300031428374
  headline: true
- name: bulk_gamma.lz_16.ratio_25
  value: 0.5818867202885225
  stderr: 0.0014217019637852932
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_25
  value: 0.5722136690235752
  stderr: 0.0006825705653117418
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_25
  value: 0.07221366902357518
  stderr: 0.0006825705653117418
- name: stationarity_z.centre_gamma.lz_16.ratio_25
  value: 0.6202735429077281
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_25
  value: 0.6510733375722918
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_25
  value: 0.19993299673484635
  stderr: 1.0
- name: centre_gamma_spread.lz_16.ratio_25_minus_ratio_1
  value: -0.3078397644412111
  stderr: 0.002880749372963555
  headline: true
- name: centre_gamma.lz_32.ratio_1
  value: 0.8999208713951746
  stderr: 0.002955461925361991
  headline: true
- name: bulk_gamma.lz_32.ratio_1
  value: 0.9052894616659671
  stderr: 0.001434102433180982
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_1
  value: 0.5253789152159002
  stderr: 0.00048064804749493786
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_1
  value: 0.02537891521590019
  stderr: 0.00048064804749493786
- name: stationarity_z.centre_gamma.lz_32.ratio_1
  value: 0.3795742125318398
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_1
  value: 0.36666163172289196
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_1
  value: 1.0689848580831252
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_5
  value: 0.8371010092586376
  stderr: 0.0024330301650360023
  headline: true
- name: bulk_gamma.lz_32.ratio_5
  value: 0.8185043925118503
  stderr: 0.0015816184795218841
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_5
  value: 0.5429451766012072
  stderr: 0.0007535209839418658
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_5
  value: 0.042945176601207224
  stderr: 0.0007535209839418658
- name: stationarity_z.centre_gamma.lz_32.ratio_5
  value: 0.6640071261739903
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_5
  value: 0.6156708600900507
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_5
  value: 0.1751169613069044
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_25
  value: 0.7851535795363176
  stderr: 0.0023011580688029436
  headline: true
- name: bulk_gamma.lz_32.ratio_25
  value: 0.7579742751255647
  stderr: 0.0014217522068090823
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_25
  value: 0.5632806518817057
  stderr: 0.0004506722386122418
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_25
  value: 0.06328065188170573
  stderr: 0.0004506722386122418
- name: stationarity_z.centre_gamma.lz_32.ratio_25
  value: -0.665880357506176
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_25
  value: 0.012727770280026347
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_25
  value: 1.0253400442237692
  stderr: 1.0
- name: centre_gamma_spread.lz_32.ratio_25_minus_ratio_1
  value: -0.11476729185885703
  stderr: 0.003745675326277132
  headline: true
- name: centre_gamma.lz_64.ratio_1
  value: 0.8762453299092827
  stderr: 0.0029076173643715415
  headline: true
- name: bulk_gamma.lz_64.ratio_1
  value: 0.9185941847498484
  stderr: 0.001827861074094232
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_1
  value: 0.5563334351404391
  stderr: 0.000497038937505718
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_1
  value: 0.05633343514043909
  stderr: 0.000497038937505718
- name: stationarity_z.centre_gamma.lz_64.ratio_1
  value: -0.1956824116537879
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_1
  value: -0.5577022071244869
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_1
  value: 0.10391542885071638
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_5
  value: 0.8511704716346726
  stderr: 0.002851646076734969
  headline: true
- name: bulk_gamma.lz_64.ratio_5
  value: 0.8687073761274671
  stderr: 0.0014841298185908156
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_5
  value: 0.5631419194052482
  stderr: 0.0007372214314032603
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_5
  value: 0.06314191940524816
  stderr: 0.0007372214314032603
- name: stationarity_z.centre_gamma.lz_64.ratio_5
  value: 0.4206678153079541
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_5
  value: -2.564772265653468
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_5
  value: -1.9915110103078195
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_25
  value: 0.8235679540232148
  stderr: 0.002147984359830159
  headline: true
- name: bulk_gamma.lz_64.ratio_25
  value: 0.8167903917535569
  stderr: 0.001295240285947361
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_25
  value: 0.5734774824144186
  stderr: 0.0005259368074750629
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_25
  value: 0.07347748241441865
  stderr: 0.0005259368074750629
- name: stationarity_z.centre_gamma.lz_64.ratio_25
  value: -0.8035279284525435
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_25
  value: 0.7671426030481346
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_25
  value: -1.8826841337652114
  stderr: 1.0
- name: centre_gamma_spread.lz_64.ratio_25_minus_ratio_1
  value: -0.05267737588606791
  stderr: 0.003614979328802571
  headline: true
- name: centre_gamma.lz_128.ratio_1
  value: 0.9417717491691084
  stderr: 0.011402957457932029
  headline: true
- name: bulk_gamma.lz_128.ratio_1
  value: 1.0789108930530888
  stderr: 0.010059033078091834
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_1
  value: 0.5635123534905567
  stderr: 0.0004145157209231036
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_1
  value: 0.06351235349055673
  stderr: 0.0004145157209231036
- name: stationarity_z.centre_gamma.lz_128.ratio_1
  value: -0.921925712571012
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_1
  value: -0.3558591745269447
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_1
  value: 1.3441709313717587
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_5
  value: 0.9752300336391393
  stderr: 0.00940261834616881
  headline: true
- name: bulk_gamma.lz_128.ratio_5
  value: 1.0930223001648265
  stderr: 0.01076280112336734
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_5
  value: 0.5673691299941996
  stderr: 0.0005312825575894167
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_5
  value: 0.06736912999419964
  stderr: 0.0005312825575894167
- name: stationarity_z.centre_gamma.lz_128.ratio_5
  value: -0.3321639076235309
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_5
  value: -1.251409745276469
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_5
  value: -0.09937464377160124
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_25
  value: 0.957014845130506
  stderr: 0.012019852789085175
  headline: true
- name: bulk_gamma.lz_128.ratio_25
  value: 1.0657729870988273
  stderr: 0.010809736486916919
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_25
  value: 0.5780835536134309
  stderr: 0.0006841567288520521
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_25
  value: 0.07808355361343089
  stderr: 0.0006841567288520521
- name: stationarity_z.centre_gamma.lz_128.ratio_25
  value: -1.0517862660617407
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_25
  value: -0.5432318166294393
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_25
  value: 0.7193312100571824
  stderr: 1.0
- name: centre_gamma_spread.lz_128.ratio_25_minus_ratio_1
  value: 0.015243095961397612
  stderr: 0.016568171288910746
  headline: true
