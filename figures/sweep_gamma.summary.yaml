target: sweep_gamma
quality: paper
seed: 2007103210
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+303a1bf719bb-dirty.src-192ba05c347a7069
replicas: 16
statistics:
- name: q_bulk.energy_ratio_1
  value: 52.325235192802204
  stderr: 0.14070226442644526
  headline: true
- name: q_bulk_a.energy_ratio_1
  value: 44.27200820782453
  stderr: 0.15828324630350954
- name: q_bulk_b.energy_ratio_1
  value: 59.59187794459364
  stderr: 0.287998453209411
- name: gamma.edmd.energy_ratio_1
  value: 0.9081636203414143
  stderr: 0.0015592334662465727
  headline: true
- name: gamma.model2.energy_ratio_1
  value: 0.9236113392955893
  stderr: 0.0006018057326198749
  headline: true
- name: gamma.model3.energy_ratio_1
  value: 0.9280725487797247
  stderr: 5.9004858402563375e-6
  headline: true
- name: gamma_limit.model3.energy_ratio_1
  value: 0.9258192993456205
  stderr: 0.0
- name: q_bulk.energy_ratio_2
  value: 50.46405706621889
  stderr: 0.11982370300236472
  headline: true
- name: q_bulk_a.energy_ratio_2
  value: 43.5778418309825
  stderr: 0.24732166939984845
- name: q_bulk_b.energy_ratio_2
  value: 56.50050285988353
  stderr: 0.22360751375170265
- name: gamma.edmd.energy_ratio_2
  value: 0.8761240478567688
  stderr: 0.0011671038849728076
  headline: true
- name: gamma.model2.energy_ratio_2
  value: 0.82403207726619
  stderr: 0.0003832406776898005
  headline: true
- name: gamma.model3.energy_ratio_2
  value: 0.8447297360490034
  stderr: 0.00003231906580389414
  headline: true
- name: gamma_limit.model3.energy_ratio_2
  value: 0.8589583894424995
  stderr: 0.0
- name: q_bulk.energy_ratio_5
  value: 48.38059563684693
  stderr: 0.15592482431739638
  headline: true
- name: q_bulk_a.energy_ratio_5
  value: 43.3256615040175
  stderr: 0.13351320510604286
- name: q_bulk_b.energy_ratio_5
  value: 52.636587499291
  stderr: 0.2710011464693974
- name: gamma.edmd.energy_ratio_5
  value: 0.8232832926511076
  stderr: 0.0015902438469092353
  headline: true
- name: gamma.model2.energy_ratio_5
  value: 0.7356950297484632
  stderr: 0.00042937914575457044
  headline: true
- name: gamma.model3.energy_ratio_5
  value: 0.7688528004733381
  stderr: 0.0000890885715003636
  headline: true
- name: gamma_limit.model3.energy_ratio_5
  value: 0.7980947787290491
  stderr: 0.0
- name: q_bulk.energy_ratio_10
  value: 46.032991872282565
  stderr: 0.14500272056237679
  headline: true
- name: q_bulk_a.energy_ratio_10
  value: 43.61413725316543
  stderr: 0.13299207390087214
- name: q_bulk_b.energy_ratio_10
  value: 48.01725449228457
  stderr: 0.20357578367642024
- name: gamma.edmd.energy_ratio_10
  value: 0.7834951740712316
  stderr: 0.0016892523381447384
  headline: true
- name: gamma.model2.energy_ratio_10
  value: 0.6983721435137629
  stderr: 0.00042529377066945326
  headline: true
- name: gamma.model3.energy_ratio_10
  value: 0.7354919350868049
  stderr: 0.00010917784727519944
  headline: true
- name: gamma_limit.model3.energy_ratio_10
  value: 0.7721981894230224
  stderr: 0.0
- name: q_bulk.energy_ratio_25
  value: 44.37817146023933
  stderr: 0.1414631369219056
  headline: true
- name: q_bulk_a.energy_ratio_25
  value: 44.33569835425258
  stderr: 0.17279491186283538
- name: q_bulk_b.energy_ratio_25
  value: 44.41008192013566
  stderr: 0.2222507044486964
- name: gamma.edmd.energy_ratio_25
  value: 0.7564857181497864
  stderr: 0.0014063766440075127
  headline: true
- name: gamma.model2.energy_ratio_25
  value: 0.6721855083094139
  stderr: 0.00028499877271601814
  headline: true
- name: gamma.model3.energy_ratio_25
  value: 0.7128125452322801
  stderr: 0.00012649208350963876
  headline: true
- name: gamma_limit.model3.energy_ratio_25
  value: 0.7548676718920458
  stderr: 0.0
- name: q_bulk.energy_ratio_50
  value: 43.39828639084972
  stderr: 0.13115688243491128
  headline: true
- name: q_bulk_a.energy_ratio_50
  value: 44.789102559292836
  stderr: 0.21867666695246676
- name: q_bulk_b.energy_ratio_50
  value: 42.37765032904121
  stderr: 0.1472239843240618
- name: gamma.edmd.energy_ratio_50
  value: 0.7534872972450212
  stderr: 0.0014095958581247278
  headline: true
- name: gamma.model2.energy_ratio_50
  value: 0.6620182167149852
  stderr: 0.00038363637159337204
  headline: true
- name: gamma.model3.energy_ratio_50
  value: 0.7043699572807066
  stderr: 0.00012571768556566946
  headline: true
- name: gamma_limit.model3.energy_ratio_50
  value: 0.7487527292576425
  stderr: 0.0
- name: q_bulk.energy_ratio_100
  value: 42.90499561260535
  stderr: 0.12815432202903
  headline: true
- name: q_bulk_a.energy_ratio_100
  value: 45.62471804055953
  stderr: 0.2321928754197668
- name: q_bulk_b.energy_ratio_100
  value: 41.026499108826364
  stderr: 0.21023324131776905
- name: gamma.edmd.energy_ratio_100
  value: 0.7519060838169576
  stderr: 0.0014191748960746785
  headline: true
- name: gamma.model2.energy_ratio_100
  value: 0.6574668658121788
  stderr: 0.00033263630169467074
  headline: true
- name: gamma.model3.energy_ratio_100
  value: 0.7000298791447679
  stderr: 0.00012750755264725883
  headline: true
- name: gamma_limit.model3.energy_ratio_100
  value: 0.7456276586807602
  stderr: 0.0
- name: gamma_drop.edmd.energy_ratio_1_to_energy_ratio_100
  value: 0.15625753652445673
  stderr: 0.0021083800387766615
  headline: true
- name: gamma_drop.model2.energy_ratio_1_to_energy_ratio_100
  value: 0.2661444734834104
  stderr: 0.0006876169347967314
  headline: true
- name: gamma_drop.model3.energy_ratio_1_to_energy_ratio_100
  value: 0.22804266963495678
  stderr: 0.0001276440038358424
  headline: true
