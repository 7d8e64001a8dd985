target: sweep_gamma
quality: paper
seed: 4154410306274465815
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/sweep_gamma.yaml
overrides:
- seed=4154410306274465815
statistics:
- name: q_bulk.energy_ratio_1
  value: 51.849579786552205
  stderr: 0.16779551778318147
  headline: true
- name: q_bulk_a.energy_ratio_1
  value: 43.93847828712228
  stderr: 0.16255252280134497
- name: q_bulk_b.energy_ratio_1
  value: 59.021700808595
  stderr: 0.2577105123392672
- name: gamma.edmd.energy_ratio_1
  value: 0.9100532519545663
  stderr: 0.0015168280896052538
  headline: true
- name: gamma.model2.energy_ratio_1
  value: 0.9240639515206095
  stderr: 0.0004346423761889513
  headline: true
- name: gamma.model3.energy_ratio_1
  value: 0.9280926866367192
  stderr: 7.0836015561379854e-6
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_1
  value: 0.8590063594191729
  stderr: 0.00029757211333598585
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_1
  value: -0.06505759210143658
  stderr: 0.00048019749713960343
- name: centre_gamma.edmd.energy_ratio_1
  value: 0.9069323347366692
  stderr: 0.002116706406014305
- name: pooled_central_gamma.edmd.energy_ratio_1
  value: 0.9120391870974568
  stderr: 0.0015161286180142386
- name: stationarity_z.gamma.edmd.energy_ratio_1
  value: -1.1245864712216536
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_1
  value: 0.9258192993456205
  stderr: 0.0
- name: q_bulk.energy_ratio_2
  value: 50.54455918657951
  stderr: 0.1587213983034443
  headline: true
- name: q_bulk_a.energy_ratio_2
  value: 43.43017395879626
  stderr: 0.24173033180209064
- name: q_bulk_b.energy_ratio_2
  value: 56.75668841276903
  stderr: 0.29059432993624384
- name: gamma.edmd.energy_ratio_2
  value: 0.8745964574008738
  stderr: 0.0019091255533941116
  headline: true
- name: gamma.model2.energy_ratio_2
  value: 0.8246208061584704
  stderr: 0.0005733821622981333
  headline: true
- name: gamma.model3.energy_ratio_2
  value: 0.8447506534695229
  stderr: 0.00004313937951682888
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_2
  value: 0.796693125303358
  stderr: 0.000359501061548043
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_2
  value: -0.027927680855112436
  stderr: 0.0004913990097633358
- name: centre_gamma.edmd.energy_ratio_2
  value: 0.8770411912163364
  stderr: 0.002666032601446962
- name: pooled_central_gamma.edmd.energy_ratio_2
  value: 0.8764227326362896
  stderr: 0.001946274144412274
- name: stationarity_z.gamma.edmd.energy_ratio_2
  value: 0.5202274519100584
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_2
  value: 0.8589583894424995
  stderr: 0.0
- name: q_bulk.energy_ratio_5
  value: 48.19928151300427
  stderr: 0.133328847661482
  headline: true
- name: q_bulk_a.energy_ratio_5
  value: 43.706258164644474
  stderr: 0.14637254404726843
- name: q_bulk_b.energy_ratio_5
  value: 51.99105687862617
  stderr: 0.23995580728607777
- name: gamma.edmd.energy_ratio_5
  value: 0.8196040052451
  stderr: 0.0009789620121077552
  headline: true
- name: gamma.model2.energy_ratio_5
  value: 0.7360435349170614
  stderr: 0.000337956493988251
  headline: true
- name: gamma.model3.energy_ratio_5
  value: 0.7687492725816022
  stderr: 0.00007689395126892406
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_5
  value: 0.7323823634825211
  stderr: 0.0003153219012357932
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_5
  value: -0.0036611714345403668
  stderr: 0.00032649340489703215
- name: centre_gamma.edmd.energy_ratio_5
  value: 0.8353498940719839
  stderr: 0.0019872907201567733
- name: pooled_central_gamma.edmd.energy_ratio_5
  value: 0.8205131610142932
  stderr: 0.0009640532355034265
- name: stationarity_z.gamma.edmd.energy_ratio_5
  value: -0.979011297833177
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_5
  value: 0.7980947787290491
  stderr: 0.0
- name: q_bulk.energy_ratio_10
  value: 46.3477421854234
  stderr: 0.145468147006835
  headline: true
- name: q_bulk_a.energy_ratio_10
  value: 43.77501250428798
  stderr: 0.15663236700538086
- name: q_bulk_b.energy_ratio_10
  value: 48.44906583573151
  stderr: 0.1974923710787507
- name: gamma.edmd.energy_ratio_10
  value: 0.7865063426078253
  stderr: 0.0016665046338155405
  headline: true
- name: gamma.model2.energy_ratio_10
  value: 0.6980784643126854
  stderr: 0.0003544016382748692
  headline: true
- name: gamma.model3.energy_ratio_10
  value: 0.7357276564542998
  stderr: 0.00010951627944945872
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_10
  value: 0.7005935288396917
  stderr: 0.0003317251983957563
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_10
  value: 0.0025150645270063388
  stderr: 0.00038645240280267107
- name: centre_gamma.edmd.energy_ratio_10
  value: 0.8092791216171178
  stderr: 0.002890238380269615
- name: pooled_central_gamma.edmd.energy_ratio_10
  value: 0.7866339783577176
  stderr: 0.0016568921010648705
- name: stationarity_z.gamma.edmd.energy_ratio_10
  value: 0.643698781791085
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_10
  value: 0.7721981894230224
  stderr: 0.0
- name: q_bulk.energy_ratio_25
  value: 44.26966427937332
  stderr: 0.12689482217225354
  headline: true
- name: q_bulk_a.energy_ratio_25
  value: 44.31007139193653
  stderr: 0.17329331986749572
- name: q_bulk_b.energy_ratio_25
  value: 44.23695507848959
  stderr: 0.17016379285835295
- name: gamma.edmd.energy_ratio_25
  value: 0.7612282288827906
  stderr: 0.001639709356635806
  headline: true
- name: gamma.model2.energy_ratio_25
  value: 0.6715814969427816
  stderr: 0.0002597429009119372
  headline: true
- name: gamma.model3.energy_ratio_25
  value: 0.7127166697331739
  stderr: 0.00011316805412192759
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_25
  value: 0.6734000219864529
  stderr: 0.0004011655694536645
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_25
  value: 0.001818525043671304
  stderr: 0.0005729087207204113
- name: centre_gamma.edmd.energy_ratio_25
  value: 0.7890924960645904
  stderr: 0.002566289897660064
- name: pooled_central_gamma.edmd.energy_ratio_25
  value: 0.7608361334460733
  stderr: 0.0016258225773972904
- name: stationarity_z.gamma.edmd.energy_ratio_25
  value: -0.7915422352264015
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_25
  value: 0.7548676718920458
  stderr: 0.0
- name: q_bulk.energy_ratio_50
  value: 43.52155280958995
  stderr: 0.14199469835914624
  headline: true
- name: q_bulk_a.energy_ratio_50
  value: 45.1298305094291
  stderr: 0.25646374216029005
- name: q_bulk_b.energy_ratio_50
  value: 42.34608168157592
  stderr: 0.17268433157073818
- name: gamma.edmd.energy_ratio_50
  value: 0.7528189084239656
  stderr: 0.0019574605302178174
  headline: true
- name: gamma.model2.energy_ratio_50
  value: 0.6627356514618856
  stderr: 0.00029047420518426887
  headline: true
- name: gamma.model3.energy_ratio_50
  value: 0.704487142008005
  stderr: 0.00013540287899423863
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_50
  value: 0.6621823120610749
  stderr: 0.00031023729041981633
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_50
  value: -0.000553339400810704
  stderr: 0.00044419780344220634
- name: centre_gamma.edmd.energy_ratio_50
  value: 0.7825319409620235
  stderr: 0.002759138639299408
- name: pooled_central_gamma.edmd.energy_ratio_50
  value: 0.7521908296724847
  stderr: 0.001963877233877211
- name: stationarity_z.gamma.edmd.energy_ratio_50
  value: 1.3748780291380447
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_50
  value: 0.7487527292576425
  stderr: 0.0
- name: q_bulk.energy_ratio_100
  value: 42.913802672199424
  stderr: 0.10619580769316835
  headline: true
- name: q_bulk_a.energy_ratio_100
  value: 45.58630727167367
  stderr: 0.16987450804446755
- name: q_bulk_b.energy_ratio_100
  value: 41.06998638467252
  stderr: 0.22380424658559356
- name: gamma.edmd.energy_ratio_100
  value: 0.7491898386388518
  stderr: 0.0016672178434096777
  headline: true
- name: gamma.model2.energy_ratio_100
  value: 0.6580333136507821
  stderr: 0.0003362818065788751
  headline: true
- name: gamma.model3.energy_ratio_100
  value: 0.7000403497714606
  stderr: 0.00010525620553462382
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_100
  value: 0.6561094456468717
  stderr: 0.00031667670965962734
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_100
  value: -0.0019238680039104228
  stderr: 0.0005390727734219589
- name: centre_gamma.edmd.energy_ratio_100
  value: 0.7709352536392904
  stderr: 0.0031845026541546663
- name: pooled_central_gamma.edmd.energy_ratio_100
  value: 0.7484441328560283
  stderr: 0.0016623352550957627
- name: stationarity_z.gamma.edmd.energy_ratio_100
  value: 0.10005181191599016
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_100
  value: 0.7456276586807602
  stderr: 0.0
- name: gamma_drop.edmd.energy_ratio_1_to_energy_ratio_100
  value: 0.16086341331571452
  stderr: 0.0022539704502941337
  headline: true
- name: gamma_drop.model2.energy_ratio_1_to_energy_ratio_100
  value: 0.2660306378698274
  stderr: 0.0005495447648873837
  headline: true
- name: gamma_drop.model3.energy_ratio_1_to_energy_ratio_100
  value: 0.2280523368652586
  stderr: 0.00010549429470143443
  headline: true
