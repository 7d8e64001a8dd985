target: sweep_gamma
quality: paper
seed: 1346960784743498640
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/sweep_gamma.yaml
overrides:
- seed=1346960784743498640
statistics:
- name: q_bulk.energy_ratio_1
  value: 51.77159255682701
  stderr: 0.17841184840064253
  headline: true
- name: q_bulk_a.energy_ratio_1
  value: 43.79460544485674
  stderr: 0.22392860988397728
- name: q_bulk_b.energy_ratio_1
  value: 58.97838534078619
  stderr: 0.36293283632747897
- name: gamma.edmd.energy_ratio_1
  value: 0.9056780127707683
  stderr: 0.0014436559152984335
  headline: true
- name: gamma.model2.energy_ratio_1
  value: 0.9238637924897218
  stderr: 0.0007268887361569153
  headline: true
- name: gamma.model3.energy_ratio_1
  value: 0.9280960525614937
  stderr: 7.589963719719121e-6
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_1
  value: 0.8599563331604083
  stderr: 0.0004939957691411723
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_1
  value: -0.06390745932931352
  stderr: 0.000840219365534231
- name: centre_gamma.edmd.energy_ratio_1
  value: 0.9011547674519772
  stderr: 0.0017708089569888348
- name: pooled_central_gamma.edmd.energy_ratio_1
  value: 0.9076811836906595
  stderr: 0.001496239939962082
- name: stationarity_z.gamma.edmd.energy_ratio_1
  value: 0.6258603550722678
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_1
  value: 0.9258192993456205
  stderr: 0.0
- name: q_bulk.energy_ratio_2
  value: 50.87392380486426
  stderr: 0.13848980508413591
  headline: true
- name: q_bulk_a.energy_ratio_2
  value: 43.88787925707414
  stderr: 0.15548143472666828
- name: q_bulk_b.energy_ratio_2
  value: 56.98710195848557
  stderr: 0.26894207015040705
- name: gamma.edmd.energy_ratio_2
  value: 0.8747899944770194
  stderr: 0.0015081317692370493
  headline: true
- name: gamma.model2.energy_ratio_2
  value: 0.8246379367025389
  stderr: 0.00046427721687576797
  headline: true
- name: gamma.model3.energy_ratio_2
  value: 0.8448395107877855
  stderr: 0.000036893930862811136
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_2
  value: 0.7972055407191927
  stderr: 0.0005393895708213855
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_2
  value: -0.027432395983346236
  stderr: 0.0007717842706984666
- name: centre_gamma.edmd.energy_ratio_2
  value: 0.8793092360076313
  stderr: 0.0026462528346774257
- name: pooled_central_gamma.edmd.energy_ratio_2
  value: 0.8766591162155754
  stderr: 0.0015243613217408682
- name: stationarity_z.gamma.edmd.energy_ratio_2
  value: -0.5831308312972426
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_2
  value: 0.8589583894424995
  stderr: 0.0
- name: q_bulk.energy_ratio_5
  value: 48.15446139581694
  stderr: 0.17460080083201693
  headline: true
- name: q_bulk_a.energy_ratio_5
  value: 43.610970711184486
  stderr: 0.2423826408482889
- name: q_bulk_b.energy_ratio_5
  value: 51.97141804933066
  stderr: 0.28648974702847896
- name: gamma.edmd.energy_ratio_5
  value: 0.8196635493523469
  stderr: 0.0018431040787779346
  headline: true
- name: gamma.model2.energy_ratio_5
  value: 0.736221125178646
  stderr: 0.0003790612620866541
  headline: true
- name: gamma.model3.energy_ratio_5
  value: 0.768721185944095
  stderr: 0.0000996126487256385
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_5
  value: 0.7326704482089847
  stderr: 0.00042507234586896403
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_5
  value: -0.0035506769696612706
  stderr: 0.0005936858807412735
- name: centre_gamma.edmd.energy_ratio_5
  value: 0.8371850898675016
  stderr: 0.002446410205509253
- name: pooled_central_gamma.edmd.energy_ratio_5
  value: 0.8205516305265638
  stderr: 0.0018913800841396005
- name: stationarity_z.gamma.edmd.energy_ratio_5
  value: 0.3194863603799903
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_5
  value: 0.7980947787290491
  stderr: 0.0
- name: q_bulk.energy_ratio_10
  value: 46.34918305932236
  stderr: 0.17048518218700282
  headline: true
- name: q_bulk_a.energy_ratio_10
  value: 43.692815436834344
  stderr: 0.1742877024275673
- name: q_bulk_b.energy_ratio_10
  value: 48.52267689493365
  stderr: 0.29969035665023647
- name: gamma.edmd.energy_ratio_10
  value: 0.7842595859691494
  stderr: 0.0015721969726587624
  headline: true
- name: gamma.model2.energy_ratio_10
  value: 0.6975241422328704
  stderr: 0.00027962906381611276
  headline: true
- name: gamma.model3.energy_ratio_10
  value: 0.7357269930043878
  stderr: 0.00012671153644095456
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_10
  value: 0.7000891019408679
  stderr: 0.0004156447242674331
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_10
  value: 0.0025649597079975273
  stderr: 0.0005879672803794685
- name: centre_gamma.edmd.energy_ratio_10
  value: 0.8049094887873581
  stderr: 0.0019623352553246767
- name: pooled_central_gamma.edmd.energy_ratio_10
  value: 0.7844335090964802
  stderr: 0.0015871741064157668
- name: stationarity_z.gamma.edmd.energy_ratio_10
  value: -0.6358306817611022
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_10
  value: 0.7721981894230224
  stderr: 0.0
- name: q_bulk.energy_ratio_25
  value: 44.32789292568432
  stderr: 0.09951178030175556
  headline: true
- name: q_bulk_a.energy_ratio_25
  value: 44.27311238012926
  stderr: 0.14149145543676048
- name: q_bulk_b.energy_ratio_25
  value: 44.369244615373475
  stderr: 0.1926392092127622
- name: gamma.edmd.energy_ratio_25
  value: 0.757699839761468
  stderr: 0.0016859615786437633
  headline: true
- name: gamma.model2.energy_ratio_25
  value: 0.6716801653821074
  stderr: 0.00025696724719687726
  headline: true
- name: gamma.model3.energy_ratio_25
  value: 0.7127705483151652
  stderr: 0.0000884559934995149
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_25
  value: 0.6732423012138938
  stderr: 0.00042570397122316037
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_25
  value: 0.0015621358317864376
  stderr: 0.0005446591080925078
- name: centre_gamma.edmd.energy_ratio_25
  value: 0.7835982874375026
  stderr: 0.0029897736877050815
- name: pooled_central_gamma.edmd.energy_ratio_25
  value: 0.7572568734034949
  stderr: 0.0016833483979920587
- name: stationarity_z.gamma.edmd.energy_ratio_25
  value: -0.6746558822637119
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_25
  value: 0.7548676718920458
  stderr: 0.0
- name: q_bulk.energy_ratio_50
  value: 43.171935247345886
  stderr: 0.12899487905841361
  headline: true
- name: q_bulk_a.energy_ratio_50
  value: 44.764265868639484
  stderr: 0.15432735882114576
- name: q_bulk_b.energy_ratio_50
  value: 42.005421910155036
  stderr: 0.15832884684670723
- name: gamma.edmd.energy_ratio_50
  value: 0.7532906696401578
  stderr: 0.0012210992636305738
  headline: true
- name: gamma.model2.energy_ratio_50
  value: 0.6621550041549313
  stderr: 0.00035677474178566254
  headline: true
- name: gamma.model3.energy_ratio_50
  value: 0.7041516135780858
  stderr: 0.0001250681214553492
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_50
  value: 0.6618931528340848
  stderr: 0.0002692769906079884
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_50
  value: -0.00026185132084655116
  stderr: 0.0004864592749191843
- name: centre_gamma.edmd.energy_ratio_50
  value: 0.7824035841322796
  stderr: 0.0025290980930757576
- name: pooled_central_gamma.edmd.energy_ratio_50
  value: 0.7526792672050561
  stderr: 0.0012281597486335151
- name: stationarity_z.gamma.edmd.energy_ratio_50
  value: -0.2607597964567748
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_50
  value: 0.7487527292576425
  stderr: 0.0
- name: q_bulk.energy_ratio_100
  value: 42.76564636616613
  stderr: 0.13328398588436713
  headline: true
- name: q_bulk_a.energy_ratio_100
  value: 45.80676305141526
  stderr: 0.18502198084482835
- name: q_bulk_b.energy_ratio_100
  value: 40.66110424085763
  stderr: 0.17097276050027035
- name: gamma.edmd.energy_ratio_100
  value: 0.7539269065191581
  stderr: 0.002042526758352076
  headline: true
- name: gamma.model2.energy_ratio_100
  value: 0.6569447993336047
  stderr: 0.00038228152655910886
  headline: true
- name: gamma.model3.energy_ratio_100
  value: 0.6998900868344875
  stderr: 0.0001328987491361961
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_100
  value: 0.6551352702115516
  stderr: 0.0003016386732473529
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_100
  value: -0.0018095291220531218
  stderr: 0.00041916540839733444
- name: centre_gamma.edmd.energy_ratio_100
  value: 0.7806334570136868
  stderr: 0.002930067997051632
- name: pooled_central_gamma.edmd.energy_ratio_100
  value: 0.7531010717153234
  stderr: 0.002035820847779756
- name: stationarity_z.gamma.edmd.energy_ratio_100
  value: -0.09495982631483227
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_100
  value: 0.7456276586807602
  stderr: 0.0
- name: gamma_drop.edmd.energy_ratio_1_to_energy_ratio_100
  value: 0.15175110625161026
  stderr: 0.0025012112986232083
  headline: true
- name: gamma_drop.model2.energy_ratio_1_to_energy_ratio_100
  value: 0.2669189931561171
  stderr: 0.0008212833861099106
  headline: true
- name: gamma_drop.model3.energy_ratio_1_to_energy_ratio_100
  value: 0.22820596572700624
  stderr: 0.00013311530742642725
  headline: true
