target: validation
quality: paper
seed: 12312941116672818466
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 32
scene: paper/scenes/validation.yaml
overrides:
- seed=12312941116672818466
statistics:
- name: equilibrium.gamma_z.bin_0
  value: 0.9981533208860199
  stderr: 0.0016986684764951402
- name: equilibrium.density_ratio_z.bin_0
  value: 1.0041270541979557
  stderr: 0.004818617079683701
- name: equilibrium.gamma_z.bin_1
  value: 0.9993824868830584
  stderr: 0.001604528492083312
- name: equilibrium.density_ratio_z.bin_1
  value: 1.0022325226438022
  stderr: 0.003703344060909212
- name: equilibrium.gamma_z.bin_2
  value: 0.9963171440475225
  stderr: 0.0017824065689226035
- name: equilibrium.density_ratio_z.bin_2
  value: 1.0013278842898556
  stderr: 0.0028365241306409815
- name: equilibrium.gamma_z.bin_3
  value: 0.9993051591334646
  stderr: 0.0013328871822619287
- name: equilibrium.density_ratio_z.bin_3
  value: 1.001613089229604
  stderr: 0.002844159109040291
- name: equilibrium.gamma_z.bin_4
  value: 1.0017006894827538
  stderr: 0.0020699372620662775
- name: equilibrium.density_ratio_z.bin_4
  value: 1.0000937815713529
  stderr: 0.003181164983951776
- name: equilibrium.gamma_z.bin_5
  value: 1.001166142528759
  stderr: 0.0016475428919955303
- name: equilibrium.density_ratio_z.bin_5
  value: 0.997410292489209
  stderr: 0.0035452995709286013
- name: equilibrium.gamma_z.bin_6
  value: 1.0002416846778301
  stderr: 0.0021140033807774536
- name: equilibrium.density_ratio_z.bin_6
  value: 0.9967841668091119
  stderr: 0.003544146626090797
- name: equilibrium.gamma_z.bin_7
  value: 1.0002424978961708
  stderr: 0.0014704765459077546
- name: equilibrium.density_ratio_z.bin_7
  value: 0.9965013455449754
  stderr: 0.005320507309553342
- name: equilibrium.bulk_gamma
  value: 0.9996831452261918
  stderr: 0.00098320428666076
  headline: true
- name: equilibrium.bulk_density_ratio
  value: 1.0002698227213491
  stderr: 0.001573306034287069
- name: equilibrium.gamma_z.chi2_per_dof
  value: 0.8344165680721334
  stderr: 0.5
- name: equilibrium.density_ratio_z.chi2_per_dof
  value: 0.41779411745931744
  stderr: 0.5
- name: equilibrium.temperature_over_wall.a
  value: 1.0006634167393227
  stderr: 0.0008457343652255607
- name: equilibrium.kurtosis_over_gaussian.a
  value: 1.000487080581942
  stderr: 0.00048691279902472945
- name: equilibrium.velocity_shape.chi2_per_dof.a
  value: 0.5251197394176491
  stderr: 0.5345224838248488
- name: equilibrium.temperature_over_wall.b
  value: 1.0010790085916679
  stderr: 0.0009472650196802544
- name: equilibrium.kurtosis_over_gaussian.b
  value: 1.0002614350643804
  stderr: 0.0006744896294281924
- name: equilibrium.velocity_shape.chi2_per_dof.b
  value: 1.7858165115338116
  stderr: 0.5345224838248488
- name: equilibrium.velocity_shape.dof
  value: 7.0
  stderr: 0.0
- name: energy_balance.gaussian.wall_power
  value: 9.420923197347454
  stderr: 0.04544067875281645
- name: energy_balance.gaussian.collision_power
  value: 9.427089155373679
  stderr: 0.046450001212859124
- name: energy_balance.gaussian.relative_difference
  value: -0.0006302339264835619
  stderr: 0.0007375030808386052
  headline: true
- name: energy_balance.maxwell.wall_power
  value: 16.386433616961895
  stderr: 0.06253722000940781
- name: energy_balance.maxwell.collision_power
  value: 16.38584021817641
  stderr: 0.06283940817345701
- name: energy_balance.maxwell.relative_difference
  value: 0.00004030657557431564
  stderr: 0.0003424029370834014
  headline: true
- name: collision_frequency.chi_henderson
  value: 1.1805555555555556
  stderr: 0.0
- name: collision_frequency.omega.a
  value: 0.4727543330777322
  stderr: 0.0002414861172139003
- name: collision_frequency.omega_enskog.a
  value: 0.472936359958865
  stderr: 0.00008783612451842525
- name: collision_frequency.ratio_to_enskog.a
  value: 0.9996154862846149
  stderr: 0.0005004538792029459
  headline: true
- name: collision_frequency.omega.b
  value: 0.3256299623577005
  stderr: 0.00017018705595351678
- name: collision_frequency.omega_enskog.b
  value: 0.32552456390036416
  stderr: 3.970353283510314e-6
- name: collision_frequency.ratio_to_enskog.b
  value: 1.0003237875018118
  stderr: 0.000523107864341878
  headline: true
- name: haff.zeta0_theory
  value: 0.010550345212343064
  stderr: 0.0
- name: haff.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: haff.zeta_ratio
  value: 0.992723638370618
  stderr: 0.0018910621409303126
  headline: true
- name: haff.end_temperature_ratio
  value: 1.006710809532482
  stderr: 0.001989399486634284
- name: cooling.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: cooling.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: cooling.gamma
  value: 0.9662113242017037
  stderr: 0.0011341370511669933
- name: cooling.gamma_ratio
  value: 1.0026042367863521
  stderr: 0.0011768549841163227
  headline: true
- name: dsmc.eta_0.98.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: dsmc.eta_0.98.gamma
  value: 0.9680516348004319
  stderr: 0.000734659317230175
- name: dsmc.eta_0.98.gamma_ratio
  value: 1.0045138637562203
  stderr: 0.0007623306885355622
  headline: true
- name: dsmc.eta_0.93.gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
- name: dsmc.eta_0.93.gamma
  value: 0.8856481332015999
  stderr: 0.0007491577503024001
- name: dsmc.eta_0.93.gamma_ratio
  value: 1.0088337519613741
  stderr: 0.0008533587953450534
  headline: true
- name: cooling.gamma_minus_dsmc
  value: -0.0018403105987281343
  stderr: 0.0013512924047824994
  headline: true
