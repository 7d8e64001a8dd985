target: sweep_gamma
quality: paper
seed: 12312941116672818466
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/sweep_gamma.yaml
overrides:
- seed=12312941116672818466
statistics:
- name: q_bulk.energy_ratio_1
  value: 51.84219102848449
  stderr: 0.236908504006656
  headline: true
- name: q_bulk_a.energy_ratio_1
  value: 44.009104582200834
  stderr: 0.18264825191249615
- name: q_bulk_b.energy_ratio_1
  value: 58.93850732457447
  stderr: 0.3919265200233959
- name: gamma.edmd.energy_ratio_1
  value: 0.9059661784801791
  stderr: 0.001997906546217033
  headline: true
- name: gamma.model2.energy_ratio_1
  value: 0.924656873905214
  stderr: 0.0003917995738572376
  headline: true
- name: gamma.model3.energy_ratio_1
  value: 0.9280933392158539
  stderr: 0.000010112236184914187
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_1
  value: 0.859874066769392
  stderr: 0.00036171733195743296
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_1
  value: -0.06478280713582196
  stderr: 0.0006332793377375252
- name: centre_gamma.edmd.energy_ratio_1
  value: 0.895073442065742
  stderr: 0.0033863164874041837
- name: pooled_central_gamma.edmd.energy_ratio_1
  value: 0.9079603230254019
  stderr: 0.00203512922487261
- name: stationarity_z.gamma.edmd.energy_ratio_1
  value: 0.49037997374669046
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_1
  value: 0.9258192993456205
  stderr: 0.0
- name: q_bulk.energy_ratio_2
  value: 50.78722800061249
  stderr: 0.1364818217546179
  headline: true
- name: q_bulk_a.energy_ratio_2
  value: 43.84361464019882
  stderr: 0.16593874560716812
- name: q_bulk_b.energy_ratio_2
  value: 56.85484080670762
  stderr: 0.2502270786017742
- name: gamma.edmd.energy_ratio_2
  value: 0.8746492568937945
  stderr: 0.0018121596190650425
  headline: true
- name: gamma.model2.energy_ratio_2
  value: 0.8252936116893967
  stderr: 0.0004549059063998528
  headline: true
- name: gamma.model3.energy_ratio_2
  value: 0.8448163703935864
  stderr: 0.000037137414442329454
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_2
  value: 0.7966271844789256
  stderr: 0.00039569295190978207
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_2
  value: -0.02866642721047119
  stderr: 0.0006516428570817206
- name: centre_gamma.edmd.energy_ratio_2
  value: 0.880002410191701
  stderr: 0.0025619387190269982
- name: pooled_central_gamma.edmd.energy_ratio_2
  value: 0.8764922990134802
  stderr: 0.0018218017949937924
- name: stationarity_z.gamma.edmd.energy_ratio_2
  value: -0.7894845872017119
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_2
  value: 0.8589583894424995
  stderr: 0.0
- name: q_bulk.energy_ratio_5
  value: 48.552245901960205
  stderr: 0.16927436525166306
  headline: true
- name: q_bulk_a.energy_ratio_5
  value: 44.11187056166196
  stderr: 0.21841335178110374
- name: q_bulk_b.energy_ratio_5
  value: 52.30318937470049
  stderr: 0.2508589761465448
- name: gamma.edmd.energy_ratio_5
  value: 0.820007790314116
  stderr: 0.0014184225384917394
  headline: true
- name: gamma.model2.energy_ratio_5
  value: 0.7359365054718362
  stderr: 0.00040977530637171025
  headline: true
- name: gamma.model3.energy_ratio_5
  value: 0.768950350990514
  stderr: 0.00009802128763087166
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_5
  value: 0.7327268386623119
  stderr: 0.0003216917205634622
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_5
  value: -0.003209666809524281
  stderr: 0.0005536328344062407
- name: centre_gamma.edmd.energy_ratio_5
  value: 0.8368119799993656
  stderr: 0.002560058416071916
- name: pooled_central_gamma.edmd.energy_ratio_5
  value: 0.8208995410610135
  stderr: 0.0014229571583529647
- name: stationarity_z.gamma.edmd.energy_ratio_5
  value: -0.2709943750420983
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_5
  value: 0.7980947787290491
  stderr: 0.0
- name: q_bulk.energy_ratio_10
  value: 46.53603333355759
  stderr: 0.14352978999671195
  headline: true
- name: q_bulk_a.energy_ratio_10
  value: 44.000272447585026
  stderr: 0.19201662782358278
- name: q_bulk_b.energy_ratio_10
  value: 48.60881540842821
  stderr: 0.23499118056671503
- name: gamma.edmd.energy_ratio_10
  value: 0.78555303137237
  stderr: 0.0013326275874235719
  headline: true
- name: gamma.model2.energy_ratio_10
  value: 0.6976669023909581
  stderr: 0.000541189651403534
  headline: true
- name: gamma.model3.energy_ratio_10
  value: 0.7358674060046612
  stderr: 0.00010734770798768202
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_10
  value: 0.7004245545563413
  stderr: 0.0003552060229093001
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_10
  value: 0.002757652165383262
  stderr: 0.000668234722042777
- name: centre_gamma.edmd.energy_ratio_10
  value: 0.8094826193853477
  stderr: 0.0032558954197530535
- name: pooled_central_gamma.edmd.energy_ratio_10
  value: 0.7857487846447175
  stderr: 0.001348153490708246
- name: stationarity_z.gamma.edmd.energy_ratio_10
  value: 0.24381411167319025
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_10
  value: 0.7721981894230224
  stderr: 0.0
- name: q_bulk.energy_ratio_25
  value: 44.19897988682572
  stderr: 0.12055509384588474
  headline: true
- name: q_bulk_a.energy_ratio_25
  value: 44.148818631189336
  stderr: 0.11570226733585019
- name: q_bulk_b.energy_ratio_25
  value: 44.237099534797856
  stderr: 0.21961250575348326
- name: gamma.edmd.energy_ratio_25
  value: 0.7581005509113766
  stderr: 0.0014025626977914206
  headline: true
- name: gamma.model2.energy_ratio_25
  value: 0.672089887614819
  stderr: 0.0004440869422206108
  headline: true
- name: gamma.model3.energy_ratio_25
  value: 0.712653646420626
  stderr: 0.00010858371584008449
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_25
  value: 0.6737652047542895
  stderr: 0.0003460310100560663
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_25
  value: 0.0016753171394704447
  stderr: 0.000601294839837722
- name: centre_gamma.edmd.energy_ratio_25
  value: 0.785258741615911
  stderr: 0.0019387219491243553
- name: pooled_central_gamma.edmd.energy_ratio_25
  value: 0.7576796979347393
  stderr: 0.001394947945571793
- name: stationarity_z.gamma.edmd.energy_ratio_25
  value: 0.6377873850105803
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_25
  value: 0.7548676718920458
  stderr: 0.0
- name: q_bulk.energy_ratio_50
  value: 43.62304065146389
  stderr: 0.13372433171719558
  headline: true
- name: q_bulk_a.energy_ratio_50
  value: 45.12634467025384
  stderr: 0.1995803840159587
- name: q_bulk_b.energy_ratio_50
  value: 42.521374887342
  stderr: 0.19224490043811002
- name: gamma.edmd.energy_ratio_50
  value: 0.7559302002441358
  stderr: 0.0009038969507456884
  headline: true
- name: gamma.model2.energy_ratio_50
  value: 0.6620069927153573
  stderr: 0.00048129600330381076
  headline: true
- name: gamma.model3.energy_ratio_50
  value: 0.7045846148734068
  stderr: 0.00012685627679026893
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_50
  value: 0.6619079534911044
  stderr: 0.00022772432526670393
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_50
  value: -0.000099039224252917
  stderr: 0.0005885789346961011
- name: centre_gamma.edmd.energy_ratio_50
  value: 0.783911128686648
  stderr: 0.0018096670401173533
- name: pooled_central_gamma.edmd.energy_ratio_50
  value: 0.7551858720265058
  stderr: 0.0009048349663654471
- name: stationarity_z.gamma.edmd.energy_ratio_50
  value: -1.6935077751647951
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_50
  value: 0.7487527292576425
  stderr: 0.0
- name: q_bulk.energy_ratio_100
  value: 42.8084213957551
  stderr: 0.11756091847781011
  headline: true
- name: q_bulk_a.energy_ratio_100
  value: 45.597128418858595
  stderr: 0.137864006960533
- name: q_bulk_b.energy_ratio_100
  value: 40.881602468111915
  stderr: 0.15854470081826583
- name: gamma.edmd.energy_ratio_100
  value: 0.7542118576253758
  stderr: 0.0013748864374697836
  headline: true
- name: gamma.model2.energy_ratio_100
  value: 0.6569072456132647
  stderr: 0.00046279363863593767
  headline: true
- name: gamma.model3.energy_ratio_100
  value: 0.6999342124912237
  stderr: 0.00011799114532983184
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_100
  value: 0.6548162319079753
  stderr: 0.00031016227786376585
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_100
  value: -0.002091013705289413
  stderr: 0.0004704820509064519
- name: centre_gamma.edmd.energy_ratio_100
  value: 0.7840501701131272
  stderr: 0.0033210328119785966
- name: pooled_central_gamma.edmd.energy_ratio_100
  value: 0.7534984212002472
  stderr: 0.0013836066979846838
- name: stationarity_z.gamma.edmd.energy_ratio_100
  value: -1.3067912775070476
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_100
  value: 0.7456276586807602
  stderr: 0.0
- name: gamma_drop.edmd.energy_ratio_1_to_energy_ratio_100
  value: 0.15175432085480334
  stderr: 0.0024252717957695433
  headline: true
- name: gamma_drop.model2.energy_ratio_1_to_energy_ratio_100
  value: 0.26774962829194926
  stderr: 0.00060637023181931
  headline: true
- name: gamma_drop.model3.energy_ratio_1_to_energy_ratio_100
  value: 0.22815912672463023
  stderr: 0.00011842367878471343
  headline: true
