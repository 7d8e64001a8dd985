target: sweep_gamma
quality: paper
seed: 8276715913962869785
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/sweep_gamma.yaml
overrides:
- seed=8276715913962869785
statistics:
- name: q_bulk.energy_ratio_1
  value: 51.82241419654989
  stderr: 0.1890335641275653
  headline: true
- name: q_bulk_a.energy_ratio_1
  value: 43.896774527441046
  stderr: 0.20550026606744215
- name: q_bulk_b.energy_ratio_1
  value: 59.001738183083596
  stderr: 0.31233014020726996
- name: gamma.edmd.energy_ratio_1
  value: 0.9060073960173555
  stderr: 0.0013132103964249508
  headline: true
- name: gamma.model2.energy_ratio_1
  value: 0.923750316152038
  stderr: 0.0005672184448777553
  headline: true
- name: gamma.model3.energy_ratio_1
  value: 0.9280939365727005
  stderr: 8.074824784671326e-6
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_1
  value: 0.859707855899773
  stderr: 0.000402450027916145
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_1
  value: -0.0640424602522649
  stderr: 0.0006179062242425103
- name: centre_gamma.edmd.energy_ratio_1
  value: 0.8972130431370833
  stderr: 0.002535625057314189
- name: pooled_central_gamma.edmd.energy_ratio_1
  value: 0.9078654976439333
  stderr: 0.001341642999739026
- name: stationarity_z.gamma.edmd.energy_ratio_1
  value: 1.0894380333867293
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_1
  value: 0.9258192993456205
  stderr: 0.0
- name: q_bulk.energy_ratio_2
  value: 50.785080040660475
  stderr: 0.19853812720258218
  headline: true
- name: q_bulk_a.energy_ratio_2
  value: 43.68861358412783
  stderr: 0.2033595022352209
- name: q_bulk_b.energy_ratio_2
  value: 56.97389448005387
  stderr: 0.2554638553393767
- name: gamma.edmd.energy_ratio_2
  value: 0.8738699470527658
  stderr: 0.0016127619476053877
  headline: true
- name: gamma.model2.energy_ratio_2
  value: 0.8246053413609419
  stderr: 0.000416416217940365
  headline: true
- name: gamma.model3.energy_ratio_2
  value: 0.8448142398069481
  stderr: 0.000053156891381083526
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_2
  value: 0.7965773323342038
  stderr: 0.00046614189371655773
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_2
  value: -0.028028009026738077
  stderr: 0.0006573019659486465
- name: centre_gamma.edmd.energy_ratio_2
  value: 0.8727070628144808
  stderr: 0.0032855505907045967
- name: pooled_central_gamma.edmd.energy_ratio_2
  value: 0.8757493982556235
  stderr: 0.0016066417387515448
- name: stationarity_z.gamma.edmd.energy_ratio_2
  value: 0.2634715157922301
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_2
  value: 0.8589583894424995
  stderr: 0.0
- name: q_bulk.energy_ratio_5
  value: 48.23203191163058
  stderr: 0.15646438686847067
  headline: true
- name: q_bulk_a.energy_ratio_5
  value: 43.51451212154208
  stderr: 0.19236847416166952
- name: q_bulk_b.energy_ratio_5
  value: 52.19188468130562
  stderr: 0.17364157502632965
- name: gamma.edmd.energy_ratio_5
  value: 0.8229865831528438
  stderr: 0.001292887037473062
  headline: true
- name: gamma.model2.energy_ratio_5
  value: 0.7356366849458983
  stderr: 0.00034387046186105854
  headline: true
- name: gamma.model3.energy_ratio_5
  value: 0.7687670804294853
  stderr: 0.00009019282813531886
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_5
  value: 0.7324100930589068
  stderr: 0.0003309259371442454
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_5
  value: -0.003226591886991481
  stderr: 0.0005548963441805192
- name: centre_gamma.edmd.energy_ratio_5
  value: 0.8398350249812284
  stderr: 0.0019557444547905487
- name: pooled_central_gamma.edmd.energy_ratio_5
  value: 0.8239345689956085
  stderr: 0.0012732396015448864
- name: stationarity_z.gamma.edmd.energy_ratio_5
  value: 1.6050417220111586
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_5
  value: 0.7980947787290491
  stderr: 0.0
- name: q_bulk.energy_ratio_10
  value: 46.46467272987284
  stderr: 0.16648280661496243
  headline: true
- name: q_bulk_a.energy_ratio_10
  value: 43.93442064341827
  stderr: 0.21574987223924308
- name: q_bulk_b.energy_ratio_10
  value: 48.536030280145894
  stderr: 0.24129606365252562
- name: gamma.edmd.energy_ratio_10
  value: 0.7856030264525085
  stderr: 0.00114459934131923
  headline: true
- name: gamma.model2.energy_ratio_10
  value: 0.6977898576802869
  stderr: 0.000402683610966167
  headline: true
- name: gamma.model3.energy_ratio_10
  value: 0.7358130515245356
  stderr: 0.0001235793014896677
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_10
  value: 0.6996449657734893
  stderr: 0.0004541124962610362
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_10
  value: 0.00185510809320244
  stderr: 0.0005914323282898418
- name: centre_gamma.edmd.energy_ratio_10
  value: 0.808891813596602
  stderr: 0.002101106480705627
- name: pooled_central_gamma.edmd.energy_ratio_10
  value: 0.7857082819387536
  stderr: 0.00115587907200106
- name: stationarity_z.gamma.edmd.energy_ratio_10
  value: 0.6900669784572889
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_10
  value: 0.7721981894230224
  stderr: 0.0
- name: q_bulk.energy_ratio_25
  value: 44.41765161092592
  stderr: 0.1411690198423393
  headline: true
- name: q_bulk_a.energy_ratio_25
  value: 44.341767911890464
  stderr: 0.2216663201457889
- name: q_bulk_b.energy_ratio_25
  value: 44.47330657969961
  stderr: 0.2004531699415586
- name: gamma.edmd.energy_ratio_25
  value: 0.7616001516816353
  stderr: 0.0016111691925854976
  headline: true
- name: gamma.model2.energy_ratio_25
  value: 0.6723741636577281
  stderr: 0.000491961726782804
  headline: true
- name: gamma.model3.energy_ratio_25
  value: 0.7128476930055421
  stderr: 0.00012755435158758158
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_25
  value: 0.6734893977796558
  stderr: 0.0002704274725807567
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_25
  value: 0.0011152341219277107
  stderr: 0.0005356032007663033
- name: centre_gamma.edmd.energy_ratio_25
  value: 0.7903462915716883
  stderr: 0.0030853572806283217
- name: pooled_central_gamma.edmd.energy_ratio_25
  value: 0.7611907077646276
  stderr: 0.0015935901671582078
- name: stationarity_z.gamma.edmd.energy_ratio_25
  value: -0.7648877627166826
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_25
  value: 0.7548676718920458
  stderr: 0.0
- name: q_bulk.energy_ratio_50
  value: 43.238997204094886
  stderr: 0.14189165187139494
  headline: true
- name: q_bulk_a.energy_ratio_50
  value: 44.45824775373986
  stderr: 0.23008611093547476
- name: q_bulk_b.energy_ratio_50
  value: 42.344351619734894
  stderr: 0.18966472710773516
- name: gamma.edmd.energy_ratio_50
  value: 0.7539300791852496
  stderr: 0.0020680646258678242
  headline: true
- name: gamma.model2.energy_ratio_50
  value: 0.6623637318867632
  stderr: 0.00034345975392510264
  headline: true
- name: gamma.model3.energy_ratio_50
  value: 0.704215463817807
  stderr: 0.00013745061331633972
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_50
  value: 0.662201315368788
  stderr: 0.0003014932628084437
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_50
  value: -0.00016241651797521683
  stderr: 0.00037365637317283886
- name: centre_gamma.edmd.energy_ratio_50
  value: 0.7858057167697885
  stderr: 0.0031284387373352158
- name: pooled_central_gamma.edmd.energy_ratio_50
  value: 0.7532682522629993
  stderr: 0.002051553613590705
- name: stationarity_z.gamma.edmd.energy_ratio_50
  value: -0.4441014748988902
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_50
  value: 0.7487527292576425
  stderr: 0.0
- name: q_bulk.energy_ratio_100
  value: 42.87288341433778
  stderr: 0.1190540450671933
  headline: true
- name: q_bulk_a.energy_ratio_100
  value: 45.65590812365959
  stderr: 0.20694234856208368
- name: q_bulk_b.energy_ratio_100
  value: 40.961430609739814
  stderr: 0.1614806887795177
- name: gamma.edmd.energy_ratio_100
  value: 0.7497745044242137
  stderr: 0.0019934504168323693
  headline: true
- name: gamma.model2.energy_ratio_100
  value: 0.6569228426137497
  stderr: 0.0003775845027908955
  headline: true
- name: gamma.model3.energy_ratio_100
  value: 0.6999985631474115
  stderr: 0.00011884708030058866
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_100
  value: 0.654998824159368
  stderr: 0.00026238034876788143
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_100
  value: -0.0019240184543816152
  stderr: 0.00032336567666288967
- name: centre_gamma.edmd.energy_ratio_100
  value: 0.7794251764544797
  stderr: 0.0029959827348429347
- name: pooled_central_gamma.edmd.energy_ratio_100
  value: 0.7490107528131724
  stderr: 0.001982688555125312
- name: stationarity_z.gamma.edmd.energy_ratio_100
  value: 1.1179099447002345
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_100
  value: 0.7456276586807602
  stderr: 0.0
- name: gamma_drop.edmd.energy_ratio_1_to_energy_ratio_100
  value: 0.1562328915931418
  stderr: 0.0023871250720579607
  headline: true
- name: gamma_drop.model2.energy_ratio_1_to_energy_ratio_100
  value: 0.2668274735382883
  stderr: 0.0006814006317559346
  headline: true
- name: gamma_drop.model3.energy_ratio_1_to_energy_ratio_100
  value: 0.22809537342528896
  stderr: 0.00011912107828288708
  headline: true
