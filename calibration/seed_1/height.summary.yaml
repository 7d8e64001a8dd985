target: height
quality: paper
seed: 17996534563672330186
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+fef48ebe6ea3.src-e950daf99cd5ea3d
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=17996534563672330186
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
  value: 0.9114173463374939
  stderr: 0.003085057370058316
  headline: true
- name: bulk_gamma.lz_16.ratio_1
  value: 0.9119372064970424
  stderr: 0.002305508805043312
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_1
  value: 0.5089692491924398
  stderr: 0.0004900242733360451
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_1
  value: 0.008969249192439799
  stderr: 0.0004900242733360451
- name: stationarity_z.centre_gamma.lz_16.ratio_1
  value: -0.6138838109223657
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_1
  value: -0.5839447965535436
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_1
  value: -0.3570186744036667
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_5
  value: 0.7228100994586246
  stderr: 0.0024674634476416764
  headline: true
- name: bulk_gamma.lz_16.ratio_5
  value: 0.7050725358069779
  stderr: 0.001927102530081672
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_5
  value: 0.5378842335991748
  stderr: 0.0005454866101788674
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_5
  value: 0.03788423359917481
  stderr: 0.0005454866101788674
- name: stationarity_z.centre_gamma.lz_16.ratio_5
  value: 0.5561944965043533
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_5
  value: -0.14544465450997288
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_5
  value: -0.009271534209198056
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_25
  value: 0.6064640755379159
  stderr: 0.0026772107841289434
  headline: true
- name: bulk_gamma.lz_16.ratio_25
  value: 0.580335470579608
  stderr: 0.0017287540607198
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_25
  value: 0.5721758242568229
  stderr: 0.0005960650584133527
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_25
  value: 0.0721758242568229
  stderr: 0.0005960650584133527
- name: stationarity_z.centre_gamma.lz_16.ratio_25
  value: 1.0513962040246425
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_25
  value: 1.3296235310165783
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_25
  value: -0.8056613018779126
  stderr: 1.0
- name: centre_gamma_spread.lz_16.ratio_25_minus_ratio_1
  value: -0.304953270799578
  stderr: 0.0040847321282071174
  headline: true
- name: centre_gamma.lz_32.ratio_1
  value: 0.8992592939653548
  stderr: 0.0027230934832338806
  headline: true
- name: bulk_gamma.lz_32.ratio_1
  value: 0.9078524919184265
  stderr: 0.0019365304059369955
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_1
  value: 0.5253759352595315
  stderr: 0.00036496991548448855
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_1
  value: 0.025375935259531524
  stderr: 0.00036496991548448855
- name: stationarity_z.centre_gamma.lz_32.ratio_1
  value: 0.6031063334649593
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_1
  value: 0.047971746183625874
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_1
  value: -1.4706029147324502
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_5
  value: 0.839501147328843
  stderr: 0.0023289054727091262
  headline: true
- name: bulk_gamma.lz_32.ratio_5
  value: 0.8221443892114899
  stderr: 0.0016719228312559557
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_5
  value: 0.5431545889690124
  stderr: 0.00048632104015216014
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_5
  value: 0.043154588969012364
  stderr: 0.00048632104015216014
- name: stationarity_z.centre_gamma.lz_32.ratio_5
  value: 2.281790604254478
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_5
  value: 0.04272610144207293
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_5
  value: -1.7629593291239045
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_25
  value: 0.789085793504399
  stderr: 0.002448955277903063
  headline: true
- name: bulk_gamma.lz_32.ratio_25
  value: 0.7599826684694316
  stderr: 0.0012292728308459483
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_25
  value: 0.5640509211864823
  stderr: 0.0006979379044320224
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_25
  value: 0.06405092118648226
  stderr: 0.0006979379044320224
- name: stationarity_z.centre_gamma.lz_32.ratio_25
  value: 0.29130337159407
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_25
  value: 0.32552439415300355
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_25
  value: -0.10853399807392884
  stderr: 1.0
- name: centre_gamma_spread.lz_32.ratio_25_minus_ratio_1
  value: -0.11017350046095575
  stderr: 0.003662324408295925
  headline: true
- name: centre_gamma.lz_64.ratio_1
  value: 0.8769413960514939
  stderr: 0.002573527436246466
  headline: true
- name: bulk_gamma.lz_64.ratio_1
  value: 0.9205644027526048
  stderr: 0.0014611646599091016
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_1
  value: 0.5560913406607418
  stderr: 0.00045963181646209374
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_1
  value: 0.05609134066074184
  stderr: 0.00045963181646209374
- name: stationarity_z.centre_gamma.lz_64.ratio_1
  value: 0.24390489791997325
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_1
  value: 2.584187188280403
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_1
  value: -0.11021793112532816
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_5
  value: 0.8542378466506266
  stderr: 0.0025739441786206355
  headline: true
- name: bulk_gamma.lz_64.ratio_5
  value: 0.8682464608750106
  stderr: 0.0020221921335743438
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_5
  value: 0.5626474635035315
  stderr: 0.0007465070000666107
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_5
  value: 0.06264746350353145
  stderr: 0.0007465070000666107
- name: stationarity_z.centre_gamma.lz_64.ratio_5
  value: -1.4447235046934916
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_5
  value: -1.2811716406784104
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_5
  value: -0.23380119928584864
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_25
  value: 0.8264565254845145
  stderr: 0.002664284306044235
  headline: true
- name: bulk_gamma.lz_64.ratio_25
  value: 0.8191771914016188
  stderr: 0.001884718127110433
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_25
  value: 0.5738298679777807
  stderr: 0.0005417124365098972
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_25
  value: 0.07382986797778068
  stderr: 0.0005417124365098972
- name: stationarity_z.centre_gamma.lz_64.ratio_25
  value: -0.5693616206526058
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_25
  value: -0.3572603665830371
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_25
  value: -1.6427456986127316
  stderr: 1.0
- name: centre_gamma_spread.lz_64.ratio_25_minus_ratio_1
  value: -0.05048487056697937
  stderr: 0.003704248146189307
  headline: true
- name: centre_gamma.lz_128.ratio_1
  value: 0.9490683369986599
  stderr: 0.010741223924675945
  headline: true
- name: bulk_gamma.lz_128.ratio_1
  value: 1.0844944939113443
  stderr: 0.008457013163449906
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_1
  value: 0.5631688277746396
  stderr: 0.00031223039233626643
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_1
  value: 0.06316882777463961
  stderr: 0.00031223039233626643
- name: stationarity_z.centre_gamma.lz_128.ratio_1
  value: 0.29382198630375794
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_1
  value: 1.5842419382652648
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_1
  value: 0.29812576755524983
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_5
  value: 0.9706382140081935
  stderr: 0.010320768226597055
  headline: true
- name: bulk_gamma.lz_128.ratio_5
  value: 1.0822348176316112
  stderr: 0.008091366960517817
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_5
  value: 0.5680395101760047
  stderr: 0.000575679101023141
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_5
  value: 0.06803951017600474
  stderr: 0.000575679101023141
- name: stationarity_z.centre_gamma.lz_128.ratio_5
  value: 0.1194315212948323
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_5
  value: 0.8906318510727764
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_5
  value: 1.2274877147369263
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_25
  value: 0.9333993240631806
  stderr: 0.014956083826008432
  headline: true
- name: bulk_gamma.lz_128.ratio_25
  value: 1.043106330254783
  stderr: 0.012174125601185467
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_25
  value: 0.5775388950976675
  stderr: 0.0009350262852351234
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_25
  value: 0.07753889509766754
  stderr: 0.0009350262852351234
- name: stationarity_z.centre_gamma.lz_128.ratio_25
  value: 0.6564607273197298
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_25
  value: 0.9585473339616924
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_25
  value: 0.2226863282112425
  stderr: 1.0
- name: centre_gamma_spread.lz_128.ratio_25_minus_ratio_1
  value: -0.015669012935479287
  stderr: 0.01841353672738135
  headline: true
