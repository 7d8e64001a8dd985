target: height
quality: paper
seed: 3301696367863338714
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+fef48ebe6ea3.src-e950daf99cd5ea3d
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=3301696367863338714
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
  value: 0.9143894896715059
  stderr: 0.0021693419084719123
  headline: true
- name: bulk_gamma.lz_16.ratio_1
  value: 0.913011673292464
  stderr: 0.001600576402310079
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_1
  value: 0.5086861316418773
  stderr: 0.0005336922752858924
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_1
  value: 0.00868613164187726
  stderr: 0.0005336922752858924
- name: stationarity_z.centre_gamma.lz_16.ratio_1
  value: -0.7545507367289547
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_1
  value: -1.3667766369291197
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_1
  value: -0.7011376687417418
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_5
  value: 0.7189181572482096
  stderr: 0.002160420978521541
  headline: true
- name: bulk_gamma.lz_16.ratio_5
  value: 0.7009643001083403
  stderr: 0.0018610931797100375
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_5
  value: 0.538083529634873
  stderr: 0.0006204224439782585
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_5
  value: 0.03808352963487305
  stderr: 0.0006204224439782585
- name: stationarity_z.centre_gamma.lz_16.ratio_5
  value: 0.605393901194216
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_5
  value: 1.1167418904895556
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_5
  value: -0.31668522551813194
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_25
  value: 0.606015448143754
  stderr: 0.002480216018779754
  headline: true
- name: bulk_gamma.lz_16.ratio_25
  value: 0.5811288014988681
  stderr: 0.0017056668209961315
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_25
  value: 0.5722243864916412
  stderr: 0.0006242510423388773
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_25
  value: 0.0722243864916412
  stderr: 0.0006242510423388773
- name: stationarity_z.centre_gamma.lz_16.ratio_25
  value: 0.9373512847624691
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_25
  value: 0.5265401133359201
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_25
  value: 1.4910112104799085
  stderr: 1.0
- name: centre_gamma_spread.lz_16.ratio_25_minus_ratio_1
  value: -0.30837404152775194
  stderr: 0.0032950744780147613
  headline: true
- name: centre_gamma.lz_32.ratio_1
  value: 0.900837680321556
  stderr: 0.0026385965916352985
  headline: true
- name: bulk_gamma.lz_32.ratio_1
  value: 0.9074316938961992
  stderr: 0.0024837484142932755
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_1
  value: 0.5259146954008973
  stderr: 0.0006029425910401206
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_1
  value: 0.025914695400897303
  stderr: 0.0006029425910401206
- name: stationarity_z.centre_gamma.lz_32.ratio_1
  value: 0.8566406299563397
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_1
  value: 0.3837285079608262
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_1
  value: 0.14323323849554795
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_5
  value: 0.8331814868497934
  stderr: 0.0016350762800419257
  headline: true
- name: bulk_gamma.lz_32.ratio_5
  value: 0.8197204052159427
  stderr: 0.0010965818443220083
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_5
  value: 0.5421370588957025
  stderr: 0.0004833349631975674
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_5
  value: 0.04213705889570252
  stderr: 0.0004833349631975674
- name: stationarity_z.centre_gamma.lz_32.ratio_5
  value: -0.9530669357444286
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_5
  value: 0.560087849263409
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_5
  value: 1.8500022493350148
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_25
  value: 0.7892254832667703
  stderr: 0.0022940812516465624
  headline: true
- name: bulk_gamma.lz_32.ratio_25
  value: 0.7624720773520276
  stderr: 0.0014254267794085282
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_25
  value: 0.5644163286183064
  stderr: 0.0006250534706951129
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_25
  value: 0.06441632861830637
  stderr: 0.0006250534706951129
- name: stationarity_z.centre_gamma.lz_32.ratio_25
  value: -0.6890887059107187
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_25
  value: -0.2193177865962699
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_25
  value: -1.7911818753799589
  stderr: 1.0
- name: centre_gamma_spread.lz_32.ratio_25_minus_ratio_1
  value: -0.11161219705478564
  stderr: 0.0034964268564558407
  headline: true
- name: centre_gamma.lz_64.ratio_1
  value: 0.8732500738445275
  stderr: 0.0028340936668669508
  headline: true
- name: bulk_gamma.lz_64.ratio_1
  value: 0.9184556968532239
  stderr: 0.001781258602537641
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_1
  value: 0.5559994594660301
  stderr: 0.00045944390844474047
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_1
  value: 0.05599945946603013
  stderr: 0.00045944390844474047
- name: stationarity_z.centre_gamma.lz_64.ratio_1
  value: -1.6235765187764613
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_1
  value: -0.5352152598218678
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_1
  value: 2.0716794664710387
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_5
  value: 0.8488907719807305
  stderr: 0.002096624172220265
  headline: true
- name: bulk_gamma.lz_64.ratio_5
  value: 0.8659823253247886
  stderr: 0.0017922825707525594
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_5
  value: 0.5636964203574947
  stderr: 0.0005302894920769932
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_5
  value: 0.06369642035749468
  stderr: 0.0005302894920769932
- name: stationarity_z.centre_gamma.lz_64.ratio_5
  value: 1.4516098261409591
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_5
  value: 0.8641948649224628
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_5
  value: 0.7322964123212929
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_25
  value: 0.8252188034688289
  stderr: 0.0022411193837659923
  headline: true
- name: bulk_gamma.lz_64.ratio_25
  value: 0.8192966179860067
  stderr: 0.0009553489562805371
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_25
  value: 0.5734702329248235
  stderr: 0.0007011709779509429
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_25
  value: 0.07347023292482346
  stderr: 0.0007011709779509429
- name: stationarity_z.centre_gamma.lz_64.ratio_25
  value: 0.9884988322827277
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_25
  value: 0.537705880675221
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_25
  value: 0.0966571498015382
  stderr: 1.0
- name: centre_gamma_spread.lz_64.ratio_25_minus_ratio_1
  value: -0.04803127037569854
  stderr: 0.0036131292538279084
  headline: true
- name: centre_gamma.lz_128.ratio_1
  value: 0.9430983461285252
  stderr: 0.008980044162854237
  headline: true
- name: bulk_gamma.lz_128.ratio_1
  value: 1.086510694813669
  stderr: 0.00665073997308694
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_1
  value: 0.5635895598640305
  stderr: 0.0005884538062163197
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_1
  value: 0.06358955986403048
  stderr: 0.0005884538062163197
- name: stationarity_z.centre_gamma.lz_128.ratio_1
  value: -2.017040401075963
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_1
  value: -0.7191800384244394
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_1
  value: 0.7216019494034942
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_5
  value: 0.9656672502815942
  stderr: 0.009722242873275938
  headline: true
- name: bulk_gamma.lz_128.ratio_5
  value: 1.0755880864735556
  stderr: 0.009222998229902055
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_5
  value: 0.5678341929194943
  stderr: 0.000410045566122279
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_5
  value: 0.06783419291949433
  stderr: 0.000410045566122279
- name: stationarity_z.centre_gamma.lz_128.ratio_5
  value: 0.9512506562778428
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_5
  value: 0.30820501163659236
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_5
  value: 1.7859116493884035
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_25
  value: 0.9171376121934891
  stderr: 0.016216579936659734
  headline: true
- name: bulk_gamma.lz_128.ratio_25
  value: 1.0303085335656679
  stderr: 0.011367767515751758
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_25
  value: 0.5766121560860487
  stderr: 0.0008461128039536685
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_25
  value: 0.07661215608604866
  stderr: 0.0008461128039536685
- name: stationarity_z.centre_gamma.lz_128.ratio_25
  value: -0.773590590357093
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_25
  value: 0.18217943485140414
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_25
  value: 0.271759214880094
  stderr: 1.0
- name: centre_gamma_spread.lz_128.ratio_25_minus_ratio_1
  value: -0.025960733935036062
  stderr: 0.018536953849240912
  headline: true
