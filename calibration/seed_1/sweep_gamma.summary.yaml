target: sweep_gamma
quality: paper
seed: 6907617802115694547
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/sweep_gamma.yaml
overrides:
- seed=6907617802115694547
statistics:
- name: q_bulk.energy_ratio_1
  value: 51.69286708718646
  stderr: 0.10159935020314448
  headline: true
- name: q_bulk_a.energy_ratio_1
  value: 43.775625952696444
  stderr: 0.14838867553845309
- name: q_bulk_b.energy_ratio_1
  value: 58.83065625578595
  stderr: 0.19620533982696184
- name: gamma.edmd.energy_ratio_1
  value: 0.9089879569469883
  stderr: 0.001364197825637374
  headline: true
- name: gamma.model2.energy_ratio_1
  value: 0.9235629046343181
  stderr: 0.0006041972281533729
  headline: true
- name: gamma.model3.energy_ratio_1
  value: 0.9280991558591898
  stderr: 4.3141925697491775e-6
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_1
  value: 0.8596708712026938
  stderr: 0.00040132843472884293
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_1
  value: -0.0638920334316243
  stderr: 0.0008336448741733264
- name: centre_gamma.edmd.energy_ratio_1
  value: 0.9036482579342229
  stderr: 0.002641931395006262
- name: pooled_central_gamma.edmd.energy_ratio_1
  value: 0.9112383294837487
  stderr: 0.0013431283934535704
- name: stationarity_z.gamma.edmd.energy_ratio_1
  value: -1.358217919117009
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_1
  value: 0.9258192993456205
  stderr: 0.0
- name: q_bulk.energy_ratio_2
  value: 50.80719144621215
  stderr: 0.15352498962024325
  headline: true
- name: q_bulk_a.energy_ratio_2
  value: 43.82715492976435
  stderr: 0.14342082366972753
- name: q_bulk_b.energy_ratio_2
  value: 56.920572482956864
  stderr: 0.27291157427571144
- name: gamma.edmd.energy_ratio_2
  value: 0.8746612812847719
  stderr: 0.0016103789800501259
  headline: true
- name: gamma.model2.energy_ratio_2
  value: 0.8236294750239405
  stderr: 0.0005411055559614533
  headline: true
- name: gamma.model3.energy_ratio_2
  value: 0.8448213784800581
  stderr: 0.00004059030195518013
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_2
  value: 0.7966065148020774
  stderr: 0.0003779389616004557
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_2
  value: -0.027022960221863013
  stderr: 0.0006735891062036924
- name: centre_gamma.edmd.energy_ratio_2
  value: 0.8757090872465665
  stderr: 0.0016731049194562166
- name: pooled_central_gamma.edmd.energy_ratio_2
  value: 0.8765920900298532
  stderr: 0.0015647335865789636
- name: stationarity_z.gamma.edmd.energy_ratio_2
  value: -1.0138712276279507
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_2
  value: 0.8589583894424995
  stderr: 0.0
- name: q_bulk.energy_ratio_5
  value: 48.23180596911725
  stderr: 0.16116851408605906
  headline: true
- name: q_bulk_a.energy_ratio_5
  value: 43.85423017226449
  stderr: 0.14994099012568893
- name: q_bulk_b.energy_ratio_5
  value: 51.9255608982217
  stderr: 0.29013052242045023
- name: gamma.edmd.energy_ratio_5
  value: 0.820531716717988
  stderr: 0.0010416365722920777
  headline: true
- name: gamma.model2.energy_ratio_5
  value: 0.7362848231983443
  stderr: 0.000273466103304818
  headline: true
- name: gamma.model3.energy_ratio_5
  value: 0.7687667147607514
  stderr: 0.00009249122873543246
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_5
  value: 0.7324387841712752
  stderr: 0.00029697584941499336
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_5
  value: -0.003846039027069148
  stderr: 0.00045720803209412203
- name: centre_gamma.edmd.energy_ratio_5
  value: 0.8344515211139508
  stderr: 0.002251149119177338
- name: pooled_central_gamma.edmd.energy_ratio_5
  value: 0.8213325563925005
  stderr: 0.0010528490306571476
- name: stationarity_z.gamma.edmd.energy_ratio_5
  value: 1.484956428906003
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_5
  value: 0.7980947787290491
  stderr: 0.0
- name: q_bulk.energy_ratio_10
  value: 46.33847093883234
  stderr: 0.1625066881996714
  headline: true
- name: q_bulk_a.energy_ratio_10
  value: 43.76254143850889
  stderr: 0.24598235893229925
- name: q_bulk_b.energy_ratio_10
  value: 48.44292709513094
  stderr: 0.2303933905719484
- name: gamma.edmd.energy_ratio_10
  value: 0.7852233964642532
  stderr: 0.0008867869018088984
  headline: true
- name: gamma.model2.energy_ratio_10
  value: 0.6975839386892734
  stderr: 0.00044312145883390565
  headline: true
- name: gamma.model3.energy_ratio_10
  value: 0.7357195846114336
  stderr: 0.0001215686862094008
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_10
  value: 0.6999898198261877
  stderr: 0.00022681109963205556
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_10
  value: 0.002405881136914312
  stderr: 0.0004453658923835549
- name: centre_gamma.edmd.energy_ratio_10
  value: 0.8100568754183646
  stderr: 0.0022345175059646895
- name: pooled_central_gamma.edmd.energy_ratio_10
  value: 0.7853936622453239
  stderr: 0.0008790641694916867
- name: stationarity_z.gamma.edmd.energy_ratio_10
  value: 1.6603417042595656
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_10
  value: 0.7721981894230224
  stderr: 0.0
- name: q_bulk.energy_ratio_25
  value: 44.4836527579465
  stderr: 0.12109077090914352
  headline: true
- name: q_bulk_a.energy_ratio_25
  value: 44.42990619729856
  stderr: 0.20691334385172133
- name: q_bulk_b.energy_ratio_25
  value: 44.52354104381356
  stderr: 0.16324759675328895
- name: gamma.edmd.energy_ratio_25
  value: 0.7598377020515548
  stderr: 0.0016121432540858911
  headline: true
- name: gamma.model2.energy_ratio_25
  value: 0.6718532445409754
  stderr: 0.00025809248974734
  headline: true
- name: gamma.model3.energy_ratio_25
  value: 0.7129079919355338
  stderr: 0.00010675134564353682
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_25
  value: 0.6737498828922611
  stderr: 0.00023161777081110636
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_25
  value: 0.0018966383512857288
  stderr: 0.00034302938625548984
- name: centre_gamma.edmd.energy_ratio_25
  value: 0.789523566566048
  stderr: 0.0031927230767622478
- name: pooled_central_gamma.edmd.energy_ratio_25
  value: 0.7593765867413822
  stderr: 0.0015997488299208712
- name: stationarity_z.gamma.edmd.energy_ratio_25
  value: 0.4275557018555229
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_25
  value: 0.7548676718920458
  stderr: 0.0
- name: q_bulk.energy_ratio_50
  value: 43.32057349233875
  stderr: 0.1396414047991251
  headline: true
- name: q_bulk_a.energy_ratio_50
  value: 44.9946772054966
  stderr: 0.19894369172900256
- name: q_bulk_b.energy_ratio_50
  value: 42.094101970599404
  stderr: 0.15351935833843108
- name: gamma.edmd.energy_ratio_50
  value: 0.754476264033045
  stderr: 0.001292877681265629
  headline: true
- name: gamma.model2.energy_ratio_50
  value: 0.662304351143014
  stderr: 0.0003549246552019745
  headline: true
- name: gamma.model3.energy_ratio_50
  value: 0.7042944600561706
  stderr: 0.00013429272181398537
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_50
  value: 0.6620900411714716
  stderr: 0.00023027504481061117
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_50
  value: -0.0002143099715423702
  stderr: 0.00046214417715409006
- name: centre_gamma.edmd.energy_ratio_50
  value: 0.7833037782118915
  stderr: 0.002871747187879173
- name: pooled_central_gamma.edmd.energy_ratio_50
  value: 0.7537934169831162
  stderr: 0.0012674562186728057
- name: stationarity_z.gamma.edmd.energy_ratio_50
  value: -0.3359151346496052
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_50
  value: 0.7487527292576425
  stderr: 0.0
- name: q_bulk.energy_ratio_100
  value: 42.91626377240282
  stderr: 0.14654961674732123
  headline: true
- name: q_bulk_a.energy_ratio_100
  value: 45.74119483242955
  stderr: 0.1961118838596175
- name: q_bulk_b.energy_ratio_100
  value: 40.96465852731335
  stderr: 0.2052914155533956
- name: gamma.edmd.energy_ratio_100
  value: 0.7519233801106833
  stderr: 0.0017734346821242993
  headline: true
- name: gamma.model2.energy_ratio_100
  value: 0.6574018403102827
  stderr: 0.00037248284589874617
  headline: true
- name: gamma.model3.energy_ratio_100
  value: 0.7000394167590701
  stderr: 0.00014674978865843576
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_100
  value: 0.6554168532561135
  stderr: 0.00028876454121102733
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_100
  value: -0.0019849870541691628
  stderr: 0.000547357542614649
- name: centre_gamma.edmd.energy_ratio_100
  value: 0.7774520134503429
  stderr: 0.0032474382457741
- name: pooled_central_gamma.edmd.energy_ratio_100
  value: 0.7512788403302927
  stderr: 0.001783789722620004
- name: stationarity_z.gamma.edmd.energy_ratio_100
  value: 0.47287730799411676
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_100
  value: 0.7456276586807602
  stderr: 0.0
- name: gamma_drop.edmd.energy_ratio_1_to_energy_ratio_100
  value: 0.15706457683630504
  stderr: 0.0022374329664226933
  headline: true
- name: gamma_drop.model2.energy_ratio_1_to_energy_ratio_100
  value: 0.2661610643240354
  stderr: 0.0007097871237188288
  headline: true
- name: gamma_drop.model3.energy_ratio_1_to_energy_ratio_100
  value: 0.22805973910011967
  stderr: 0.00014681318990071853
  headline: true
