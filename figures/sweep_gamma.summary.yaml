target: sweep_gamma
quality: paper
seed: 2007103210
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
statistics:
- name: q_bulk.energy_ratio_1
  value: 51.85929894696271
  stderr: 0.20229052490861146
  headline: true
- name: q_bulk_a.energy_ratio_1
  value: 43.99526755316933
  stderr: 0.17952517932991932
- name: q_bulk_b.energy_ratio_1
  value: 58.977080967496406
  stderr: 0.30478392810342
- name: gamma.edmd.energy_ratio_1
  value: 0.9042634003426654
  stderr: 0.0017154850199507892
  headline: true
- name: gamma.model2.energy_ratio_1
  value: 0.9245741395199989
  stderr: 0.0006567016908783262
  headline: true
- name: gamma.model3.energy_ratio_1
  value: 0.9280924285570086
  stderr: 8.608523021042096e-6
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_1
  value: 0.8597512694396922
  stderr: 0.0004208550317705244
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_1
  value: -0.06482287008030674
  stderr: 0.0007637121207647839
- name: centre_gamma.edmd.energy_ratio_1
  value: 0.8944638445240526
  stderr: 0.0018786348849935592
- name: pooled_central_gamma.edmd.energy_ratio_1
  value: 0.9062102597026253
  stderr: 0.0017292648896136164
- name: stationarity_z.gamma.edmd.energy_ratio_1
  value: 0.33888814339100326
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_1
  value: 0.9258192993456205
  stderr: 0.0
- name: q_bulk.energy_ratio_2
  value: 50.947481794350914
  stderr: 0.14650031851707404
  headline: true
- name: q_bulk_a.energy_ratio_2
  value: 43.61441266147877
  stderr: 0.17443871820785317
- name: q_bulk_b.energy_ratio_2
  value: 57.317652879736414
  stderr: 0.278183511672697
- name: gamma.edmd.energy_ratio_2
  value: 0.8742084841104676
  stderr: 0.001203956010203264
  headline: true
- name: gamma.model2.energy_ratio_2
  value: 0.8246471123006919
  stderr: 0.0004142474030778378
  headline: true
- name: gamma.model3.energy_ratio_2
  value: 0.8448589282459602
  stderr: 0.000038902239697678665
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_2
  value: 0.7964609753456667
  stderr: 0.00041769802992430515
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_2
  value: -0.028186136955025143
  stderr: 0.0005410491279588451
- name: centre_gamma.edmd.energy_ratio_2
  value: 0.8767501452903373
  stderr: 0.002340641196062509
- name: pooled_central_gamma.edmd.energy_ratio_2
  value: 0.8762025804679612
  stderr: 0.001195222898798557
- name: stationarity_z.gamma.edmd.energy_ratio_2
  value: -0.12596696454844128
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_2
  value: 0.8589583894424995
  stderr: 0.0
- name: q_bulk.energy_ratio_5
  value: 48.52332060961217
  stderr: 0.16591163729376668
  headline: true
- name: q_bulk_a.energy_ratio_5
  value: 43.86708758375601
  stderr: 0.17982527348752056
- name: q_bulk_b.energy_ratio_5
  value: 52.43558109575946
  stderr: 0.22698893699741782
- name: gamma.edmd.energy_ratio_5
  value: 0.8215493121443478
  stderr: 0.0011640833302350182
  headline: true
- name: gamma.model2.energy_ratio_5
  value: 0.7358627332242259
  stderr: 0.0004290091538488038
  headline: true
- name: gamma.model3.energy_ratio_5
  value: 0.7689340877001919
  stderr: 0.00009461650640935047
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_5
  value: 0.7333821510402981
  stderr: 0.0002287297359932487
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_5
  value: -0.002480582183927771
  stderr: 0.0005131399816247183
- name: centre_gamma.edmd.energy_ratio_5
  value: 0.8398391665350542
  stderr: 0.0016201370739222158
- name: pooled_central_gamma.edmd.energy_ratio_5
  value: 0.8226062323890374
  stderr: 0.0011549100151919808
- name: stationarity_z.gamma.edmd.energy_ratio_5
  value: 1.6057012664804913
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_5
  value: 0.7980947787290491
  stderr: 0.0
- name: q_bulk.energy_ratio_10
  value: 46.414451420968774
  stderr: 0.12468566483927065
  headline: true
- name: q_bulk_a.energy_ratio_10
  value: 43.8874393986268
  stderr: 0.1715940254718617
- name: q_bulk_b.energy_ratio_10
  value: 48.48220298029423
  stderr: 0.1746103786185429
- name: gamma.edmd.energy_ratio_10
  value: 0.7831931894100435
  stderr: 0.0014207407386080768
  headline: true
- name: gamma.model2.energy_ratio_10
  value: 0.6981701911899637
  stderr: 0.00039999826027581234
  headline: true
- name: gamma.model3.energy_ratio_10
  value: 0.7357785654810084
  stderr: 0.00009282602413142324
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_10
  value: 0.7001851229809334
  stderr: 0.0002708420769352832
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_10
  value: 0.0020149317909696762
  stderr: 0.00046678264790909644
- name: centre_gamma.edmd.energy_ratio_10
  value: 0.8046424461451308
  stderr: 0.0025730944088964386
- name: pooled_central_gamma.edmd.energy_ratio_10
  value: 0.7833442002044562
  stderr: 0.0014164479226621532
- name: stationarity_z.gamma.edmd.energy_ratio_10
  value: -0.1847604572945628
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_10
  value: 0.7721981894230224
  stderr: 0.0
- name: q_bulk.energy_ratio_25
  value: 44.28811834832045
  stderr: 0.14406560101688018
  headline: true
- name: q_bulk_a.energy_ratio_25
  value: 44.42347825802946
  stderr: 0.13284282562847285
- name: q_bulk_b.energy_ratio_25
  value: 44.18147448826117
  stderr: 0.23392667266829092
- name: gamma.edmd.energy_ratio_25
  value: 0.7598219990958907
  stderr: 0.0014906811353763605
  headline: true
- name: gamma.model2.energy_ratio_25
  value: 0.6716040035744535
  stderr: 0.0003444520215621212
  headline: true
- name: gamma.model3.energy_ratio_25
  value: 0.7127318937657926
  stderr: 0.00012809608545974807
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_25
  value: 0.6739840842839357
  stderr: 0.00040085900522882485
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_25
  value: 0.0023800807094822574
  stderr: 0.0005802197674955223
- name: centre_gamma.edmd.energy_ratio_25
  value: 0.78757969293622
  stderr: 0.0027676269076547322
- name: pooled_central_gamma.edmd.energy_ratio_25
  value: 0.7594438798026193
  stderr: 0.0014986964304800807
- name: stationarity_z.gamma.edmd.energy_ratio_25
  value: 0.3224617659002296
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_25
  value: 0.7548676718920458
  stderr: 0.0
- name: q_bulk.energy_ratio_50
  value: 43.40637072574881
  stderr: 0.11523718834709311
  headline: true
- name: q_bulk_a.energy_ratio_50
  value: 44.71132509088518
  stderr: 0.16113117986706008
- name: q_bulk_b.energy_ratio_50
  value: 42.45682831442217
  stderr: 0.1347060132767888
- name: gamma.edmd.energy_ratio_50
  value: 0.7534230979385154
  stderr: 0.0016398823147235734
  headline: true
- name: gamma.model2.energy_ratio_50
  value: 0.6622981798690222
  stderr: 0.00047854611482914814
  headline: true
- name: gamma.model3.energy_ratio_50
  value: 0.7043789508152875
  stderr: 0.00011017360257589194
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_50
  value: 0.6618698439366425
  stderr: 0.00040165163717033114
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_50
  value: -0.0004283359323796754
  stderr: 0.0006241199312698421
- name: centre_gamma.edmd.energy_ratio_50
  value: 0.7822535317051726
  stderr: 0.0026362294285768926
- name: pooled_central_gamma.edmd.energy_ratio_50
  value: 0.7528167172528141
  stderr: 0.0016414557673253842
- name: stationarity_z.gamma.edmd.energy_ratio_50
  value: 0.3108561451399798
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_50
  value: 0.7487527292576425
  stderr: 0.0
- name: q_bulk.energy_ratio_100
  value: 42.771116960017345
  stderr: 0.1395347975654929
  headline: true
- name: q_bulk_a.energy_ratio_100
  value: 45.59293418646721
  stderr: 0.19557397067600069
- name: q_bulk_b.energy_ratio_100
  value: 40.82506370535672
  stderr: 0.17898411819194632
- name: gamma.edmd.energy_ratio_100
  value: 0.7535170362338308
  stderr: 0.002045926419999551
  headline: true
- name: gamma.model2.energy_ratio_100
  value: 0.6569031323694634
  stderr: 0.0004468452264390709
  headline: true
- name: gamma.model3.energy_ratio_100
  value: 0.6998949599306284
  stderr: 0.0001403052772613784
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_100
  value: 0.6552613729072695
  stderr: 0.00041222376381694494
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_100
  value: -0.0016417594621939147
  stderr: 0.000736048200041064
- name: centre_gamma.edmd.energy_ratio_100
  value: 0.7796804234981947
  stderr: 0.0033418532900057153
- name: pooled_central_gamma.edmd.energy_ratio_100
  value: 0.7528081745720794
  stderr: 0.002050344781300032
- name: stationarity_z.gamma.edmd.energy_ratio_100
  value: 0.10937589151583153
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_100
  value: 0.7456276586807602
  stderr: 0.0
- name: gamma_drop.edmd.energy_ratio_1_to_energy_ratio_100
  value: 0.15074636410883457
  stderr: 0.0026699632525051236
  headline: true
- name: gamma_drop.model2.energy_ratio_1_to_energy_ratio_100
  value: 0.2676710071505355
  stderr: 0.0007943096167073877
  headline: true
- name: gamma_drop.model3.energy_ratio_1_to_energy_ratio_100
  value: 0.22819746862638013
  stderr: 0.00014056911999438596
  headline: true
