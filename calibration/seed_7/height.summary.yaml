target: height
quality: paper
seed: 17783921313242284076
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+fef48ebe6ea3.src-e950daf99cd5ea3d
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=17783921313242284076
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
  value: 0.912328268402706
  stderr: 0.0022445382182155796
  headline: true
- name: bulk_gamma.lz_16.ratio_1
  value: 0.9119715420827766
  stderr: 0.002180224366501878
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_1
  value: 0.5091474408860313
  stderr: 0.00044927064393603447
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_1
  value: 0.009147440886031255
  stderr: 0.00044927064393603447
- name: stationarity_z.centre_gamma.lz_16.ratio_1
  value: 1.4586338380070514
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_1
  value: 1.3438640291531565
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_1
  value: -0.10729829554117734
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_5
  value: 0.7207902462427049
  stderr: 0.0011532056939886754
  headline: true
- name: bulk_gamma.lz_16.ratio_5
  value: 0.7033552358765657
  stderr: 0.0010641935104647908
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_5
  value: 0.5372818938502396
  stderr: 0.0004207643666411865
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_5
  value: 0.03728189385023961
  stderr: 0.0004207643666411865
- name: stationarity_z.centre_gamma.lz_16.ratio_5
  value: 2.3362463783606064
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_5
  value: 2.870887409654628
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_5
  value: 0.013119350837695245
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_25
  value: 0.6052346849728513
  stderr: 0.0016175427797762657
  headline: true
- name: bulk_gamma.lz_16.ratio_25
  value: 0.5805393290770102
  stderr: 0.0016997000878200407
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_25
  value: 0.5723206586575968
  stderr: 0.0004809561965357854
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_25
  value: 0.07232065865759685
  stderr: 0.0004809561965357854
- name: stationarity_z.centre_gamma.lz_16.ratio_25
  value: 1.5947284444005514
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_25
  value: 1.0146945512363172
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_25
  value: 2.0157401804983537
  stderr: 1.0
- name: centre_gamma_spread.lz_16.ratio_25_minus_ratio_1
  value: -0.3070935834298547
  stderr: 0.002766657994302277
  headline: true
- name: centre_gamma.lz_32.ratio_1
  value: 0.9010815597340094
  stderr: 0.0014428628460696799
  headline: true
- name: bulk_gamma.lz_32.ratio_1
  value: 0.9085761157081998
  stderr: 0.0011514404184812903
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_1
  value: 0.525101558392304
  stderr: 0.0005522334553466024
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_1
  value: 0.02510155839230399
  stderr: 0.0005522334553466024
- name: stationarity_z.centre_gamma.lz_32.ratio_1
  value: 1.5421625034794086
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_1
  value: 1.8824877417737222
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_1
  value: -0.9719773698202989
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_5
  value: 0.8350125611055832
  stderr: 0.0018526146799815889
  headline: true
- name: bulk_gamma.lz_32.ratio_5
  value: 0.8188817768349846
  stderr: 0.001241317934070423
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_5
  value: 0.543301764304498
  stderr: 0.0006353475349888024
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_5
  value: 0.04330176430449795
  stderr: 0.0006353475349888024
- name: stationarity_z.centre_gamma.lz_32.ratio_5
  value: 0.08408581263554327
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_5
  value: -0.5803547024992316
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_5
  value: -1.2096457391983655
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_25
  value: 0.7851819230168204
  stderr: 0.002589678102677277
  headline: true
- name: bulk_gamma.lz_32.ratio_25
  value: 0.7583988211615549
  stderr: 0.001614475756835667
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_25
  value: 0.5637003868932359
  stderr: 0.0005409917170998235
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_25
  value: 0.06370038689323587
  stderr: 0.0005409917170998235
- name: stationarity_z.centre_gamma.lz_32.ratio_25
  value: -0.8355635748556767
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_25
  value: -0.1695682886855883
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_25
  value: -0.0249821887180143
  stderr: 1.0
- name: centre_gamma_spread.lz_32.ratio_25_minus_ratio_1
  value: -0.11589963671718895
  stderr: 0.002964504320802127
  headline: true
- name: centre_gamma.lz_64.ratio_1
  value: 0.8733641805259755
  stderr: 0.0021609196979686645
  headline: true
- name: bulk_gamma.lz_64.ratio_1
  value: 0.9153955554051272
  stderr: 0.00184644051963077
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_1
  value: 0.5556651730709388
  stderr: 0.00046643650448394076
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_1
  value: 0.05566517307093877
  stderr: 0.00046643650448394076
- name: stationarity_z.centre_gamma.lz_64.ratio_1
  value: 0.9312969973115229
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_1
  value: 1.0895999833976122
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_1
  value: -0.4020907713674717
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_5
  value: 0.8514303846703022
  stderr: 0.0029263947304092987
  headline: true
- name: bulk_gamma.lz_64.ratio_5
  value: 0.8695844732970468
  stderr: 0.0015240743031255278
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_5
  value: 0.5641017593762095
  stderr: 0.0003658877669920207
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_5
  value: 0.06410175937620954
  stderr: 0.0003658877669920207
- name: stationarity_z.centre_gamma.lz_64.ratio_5
  value: -0.26392640863091515
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_5
  value: -0.4453525516702064
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_5
  value: 1.8273152800997665
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_25
  value: 0.8243412630434463
  stderr: 0.003082426603791158
  headline: true
- name: bulk_gamma.lz_64.ratio_25
  value: 0.8181350473038078
  stderr: 0.0013224248310662468
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_25
  value: 0.5743625498209513
  stderr: 0.0005054102728864813
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_25
  value: 0.07436254982095125
  stderr: 0.0005054102728864813
- name: stationarity_z.centre_gamma.lz_64.ratio_25
  value: -1.2842166789615692
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_25
  value: -0.6466587229939685
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_25
  value: -1.1233588300603792
  stderr: 1.0
- name: centre_gamma_spread.lz_64.ratio_25_minus_ratio_1
  value: -0.04902291748252918
  stderr: 0.0037644292673429895
  headline: true
- name: centre_gamma.lz_128.ratio_1
  value: 0.9599390335355702
  stderr: 0.00942865696572509
  headline: true
- name: bulk_gamma.lz_128.ratio_1
  value: 1.0953739702094765
  stderr: 0.008541720196179181
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_1
  value: 0.5636999806651384
  stderr: 0.0004698202091407142
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_1
  value: 0.06369998066513838
  stderr: 0.0004698202091407142
- name: stationarity_z.centre_gamma.lz_128.ratio_1
  value: 1.4653434511874233
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_1
  value: 1.7261923953982832
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_1
  value: -0.9685151263513416
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_5
  value: 0.9833272317549252
  stderr: 0.01267217431412269
  headline: true
- name: bulk_gamma.lz_128.ratio_5
  value: 1.1100538104065176
  stderr: 0.011028513808926542
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_5
  value: 0.5677901317031535
  stderr: 0.0004622431290300681
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_5
  value: 0.06779013170315351
  stderr: 0.0004622431290300681
- name: stationarity_z.centre_gamma.lz_128.ratio_5
  value: -0.7188327794406401
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_5
  value: -0.6697121814319621
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_5
  value: -0.7358078491155978
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_25
  value: 0.9454938229898825
  stderr: 0.01298495907765813
  headline: true
- name: bulk_gamma.lz_128.ratio_25
  value: 1.0610426308016987
  stderr: 0.011923102092060928
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_25
  value: 0.5773140794039378
  stderr: 0.0006373296365191176
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_25
  value: 0.07731407940393775
  stderr: 0.0006373296365191176
- name: stationarity_z.centre_gamma.lz_128.ratio_25
  value: -0.1492596854491934
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_25
  value: -0.7455404850934335
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_25
  value: 0.2396799569612062
  stderr: 1.0
- name: centre_gamma_spread.lz_128.ratio_25_minus_ratio_1
  value: -0.014445210545687703
  stderr: 0.016047078688215265
  headline: true
