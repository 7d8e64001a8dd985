target: sweep_gamma
quality: paper
seed: 3069723995233946974
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/sweep_gamma.yaml
overrides:
- seed=3069723995233946974
statistics:
- name: q_bulk.energy_ratio_1
  value: 51.83531106081551
  stderr: 0.1374036296356428
  headline: true
- name: q_bulk_a.energy_ratio_1
  value: 43.94174056305566
  stderr: 0.18977122045284242
- name: q_bulk_b.energy_ratio_1
  value: 58.96632758496956
  stderr: 0.2782266244074371
- name: gamma.edmd.energy_ratio_1
  value: 0.9046930180583604
  stderr: 0.0011567132932391291
  headline: true
- name: gamma.model2.energy_ratio_1
  value: 0.9237383320502529
  stderr: 0.0004816945391198591
  headline: true
- name: gamma.model3.energy_ratio_1
  value: 0.9280931850009563
  stderr: 5.841657501059269e-6
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_1
  value: 0.8594326014096166
  stderr: 0.00022273265009405124
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_1
  value: -0.06430573064063627
  stderr: 0.0005051787532917372
- name: centre_gamma.edmd.energy_ratio_1
  value: 0.8992796188224
  stderr: 0.0028593995107606693
- name: pooled_central_gamma.edmd.energy_ratio_1
  value: 0.9068201602349784
  stderr: 0.0012318432165548815
- name: stationarity_z.gamma.edmd.energy_ratio_1
  value: 1.540823471513771
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_1
  value: 0.9258192993456205
  stderr: 0.0
- name: q_bulk.energy_ratio_2
  value: 50.77494349886054
  stderr: 0.13787738890386786
  headline: true
- name: q_bulk_a.energy_ratio_2
  value: 43.862894623929236
  stderr: 0.18642169574681325
- name: q_bulk_b.energy_ratio_2
  value: 56.83070344690145
  stderr: 0.24418799976245179
- name: gamma.edmd.energy_ratio_2
  value: 0.8736565384883979
  stderr: 0.0019954926065565565
  headline: true
- name: gamma.model2.energy_ratio_2
  value: 0.8258052346523227
  stderr: 0.00040218863947699034
  headline: true
- name: gamma.model3.energy_ratio_2
  value: 0.8448130865238285
  stderr: 0.00003668847953570763
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_2
  value: 0.7966890077581783
  stderr: 0.0002567529077943748
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_2
  value: -0.029116226894144392
  stderr: 0.00043811178756018117
- name: centre_gamma.edmd.energy_ratio_2
  value: 0.8740972909503097
  stderr: 0.0029942667132300104
- name: pooled_central_gamma.edmd.energy_ratio_2
  value: 0.8756148382804226
  stderr: 0.0020687103418154614
- name: stationarity_z.gamma.edmd.energy_ratio_2
  value: 0.5917584106773951
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_2
  value: 0.8589583894424995
  stderr: 0.0
- name: q_bulk.energy_ratio_5
  value: 48.27208833468815
  stderr: 0.12477919308043801
  headline: true
- name: q_bulk_a.energy_ratio_5
  value: 43.79656298473261
  stderr: 0.18345001148201867
- name: q_bulk_b.energy_ratio_5
  value: 52.060994870874694
  stderr: 0.24577479393146606
- name: gamma.edmd.energy_ratio_5
  value: 0.8177524738324098
  stderr: 0.0019109942372616444
  headline: true
- name: gamma.model2.energy_ratio_5
  value: 0.7364224542000884
  stderr: 0.0002630519184010896
  headline: true
- name: gamma.model3.energy_ratio_5
  value: 0.7687917485145103
  stderr: 0.0000717555499691844
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_5
  value: 0.7323865090927737
  stderr: 0.0002736643719291659
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_5
  value: -0.004035945107314753
  stderr: 0.00045753601945556225
- name: centre_gamma.edmd.energy_ratio_5
  value: 0.8336509095154991
  stderr: 0.002432396089665594
- name: pooled_central_gamma.edmd.energy_ratio_5
  value: 0.8186496995554708
  stderr: 0.0019150797888199962
- name: stationarity_z.gamma.edmd.energy_ratio_5
  value: 0.7500192065664946
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_5
  value: 0.7980947787290491
  stderr: 0.0
- name: q_bulk.energy_ratio_10
  value: 46.24738330655593
  stderr: 0.1259694995562858
  headline: true
- name: q_bulk_a.energy_ratio_10
  value: 43.580328644002584
  stderr: 0.14815601493037378
- name: q_bulk_b.energy_ratio_10
  value: 48.42727466048642
  stderr: 0.20106885355551454
- name: gamma.edmd.energy_ratio_10
  value: 0.7854799170484885
  stderr: 0.001424110127230768
  headline: true
- name: gamma.model2.energy_ratio_10
  value: 0.6977850950501124
  stderr: 0.0003355705298515398
  headline: true
- name: gamma.model3.energy_ratio_10
  value: 0.7356540572914672
  stderr: 0.00009433243820626792
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_10
  value: 0.7003321616063259
  stderr: 0.00025965049320035664
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_10
  value: 0.0025470665562135064
  stderr: 0.00036729042188180145
- name: centre_gamma.edmd.energy_ratio_10
  value: 0.8073286431884193
  stderr: 0.0026877930300895432
- name: pooled_central_gamma.edmd.energy_ratio_10
  value: 0.7856957232229848
  stderr: 0.0014447731364496737
- name: stationarity_z.gamma.edmd.energy_ratio_10
  value: -0.7247778682658365
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_10
  value: 0.7721981894230224
  stderr: 0.0
- name: q_bulk.energy_ratio_25
  value: 44.11717945607838
  stderr: 0.10382236160874757
  headline: true
- name: q_bulk_a.energy_ratio_25
  value: 43.78696752443974
  stderr: 0.20596673374058633
- name: q_bulk_b.energy_ratio_25
  value: 44.371450519899255
  stderr: 0.14469034213116197
- name: gamma.edmd.energy_ratio_25
  value: 0.7606961275518026
  stderr: 0.001716074835433699
  headline: true
- name: gamma.model2.energy_ratio_25
  value: 0.6718749616943669
  stderr: 0.00036648710996057594
  headline: true
- name: gamma.model3.energy_ratio_25
  value: 0.7125810772675687
  stderr: 0.00009377537614036959
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_25
  value: 0.6732970314279488
  stderr: 0.0003283712633777212
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_25
  value: 0.0014220697335819432
  stderr: 0.0004101072617207336
- name: centre_gamma.edmd.energy_ratio_25
  value: 0.7877548501244603
  stderr: 0.0023252127974589536
- name: pooled_central_gamma.edmd.energy_ratio_25
  value: 0.7602548490151834
  stderr: 0.001727356416686063
- name: stationarity_z.gamma.edmd.energy_ratio_25
  value: 0.4213741864030335
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_25
  value: 0.7548676718920458
  stderr: 0.0
- name: q_bulk.energy_ratio_50
  value: 43.428452576316595
  stderr: 0.12822552335100187
  headline: true
- name: q_bulk_a.energy_ratio_50
  value: 44.92812118653168
  stderr: 0.17827742928778528
- name: q_bulk_b.energy_ratio_50
  value: 42.33067760563139
  stderr: 0.15843845386458297
- name: gamma.edmd.energy_ratio_50
  value: 0.753325104792074
  stderr: 0.0007798579444288363
  headline: true
- name: gamma.model2.energy_ratio_50
  value: 0.6625755899378681
  stderr: 0.00037405548175975403
  headline: true
- name: gamma.model3.energy_ratio_50
  value: 0.7043991670085964
  stderr: 0.00012241302240743694
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_50
  value: 0.6617003556925287
  stderr: 0.00024946632968583256
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_50
  value: -0.000875234245339418
  stderr: 0.0003756999894708475
- name: centre_gamma.edmd.energy_ratio_50
  value: 0.7827310503069914
  stderr: 0.002271871397361177
- name: pooled_central_gamma.edmd.energy_ratio_50
  value: 0.75269672574122
  stderr: 0.0007586522445036607
- name: stationarity_z.gamma.edmd.energy_ratio_50
  value: 0.18080835523677422
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_50
  value: 0.7487527292576425
  stderr: 0.0
- name: q_bulk.energy_ratio_100
  value: 42.78806885882672
  stderr: 0.1109789948081108
  headline: true
- name: q_bulk_a.energy_ratio_100
  value: 45.37462940388666
  stderr: 0.21040315233834272
- name: q_bulk_b.energy_ratio_100
  value: 41.00530828627859
  stderr: 0.166224567148587
- name: gamma.edmd.energy_ratio_100
  value: 0.7517636335967435
  stderr: 0.0017159228940670638
  headline: true
- name: gamma.model2.energy_ratio_100
  value: 0.6573228241356928
  stderr: 0.0004489158174948157
  headline: true
- name: gamma.model3.energy_ratio_100
  value: 0.6999143414568971
  stderr: 0.00011093547287274206
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_100
  value: 0.6550513923861261
  stderr: 0.00031249124279045574
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_100
  value: -0.002271431749566677
  stderr: 0.00044475829788292765
- name: centre_gamma.edmd.energy_ratio_100
  value: 0.779740359298694
  stderr: 0.003168441590810048
- name: pooled_central_gamma.edmd.energy_ratio_100
  value: 0.7510662908095761
  stderr: 0.0017018986026280563
- name: stationarity_z.gamma.edmd.energy_ratio_100
  value: -2.2436421367717987
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_100
  value: 0.7456276586807602
  stderr: 0.0
- name: gamma_drop.edmd.energy_ratio_1_to_energy_ratio_100
  value: 0.15292938446161697
  stderr: 0.002069390495082936
  headline: true
- name: gamma_drop.model2.energy_ratio_1_to_energy_ratio_100
  value: 0.26641550791456015
  stderr: 0.0006584489655356231
  headline: true
- name: gamma_drop.model3.energy_ratio_1_to_energy_ratio_100
  value: 0.22817884354405915
  stderr: 0.0001110891718569302
  headline: true
