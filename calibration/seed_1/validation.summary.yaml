target: validation
quality: paper
seed: 6907617802115694547
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 32
scene: paper/scenes/validation.yaml
overrides:
- seed=6907617802115694547
statistics:
- name: equilibrium.gamma_z.bin_0
  value: 1.001086623532415
  stderr: 0.001698330987107905
- name: equilibrium.density_ratio_z.bin_0
  value: 0.9974801126146465
  stderr: 0.005035339706583975
- name: equilibrium.gamma_z.bin_1
  value: 0.999163548656597
  stderr: 0.0015069502116410362
- name: equilibrium.density_ratio_z.bin_1
  value: 0.9982459065831722
  stderr: 0.004398584517286084
- name: equilibrium.gamma_z.bin_2
  value: 1.0011212885509984
  stderr: 0.0017144151425836013
- name: equilibrium.density_ratio_z.bin_2
  value: 0.9966751289007862
  stderr: 0.0031179244058936123
- name: equilibrium.gamma_z.bin_3
  value: 1.0004389860729406
  stderr: 0.001947050372861786
- name: equilibrium.density_ratio_z.bin_3
  value: 1.001852293476752
  stderr: 0.003312063625026496
- name: equilibrium.gamma_z.bin_4
  value: 0.9990235280914113
  stderr: 0.0018740534089389735
- name: equilibrium.density_ratio_z.bin_4
  value: 1.004076088893959
  stderr: 0.0029163918364467256
- name: equilibrium.gamma_z.bin_5
  value: 1.000268719107692
  stderr: 0.0012897716117288678
- name: equilibrium.density_ratio_z.bin_5
  value: 1.0005577899565081
  stderr: 0.0030878905395497797
- name: equilibrium.gamma_z.bin_6
  value: 1.0005624352619398
  stderr: 0.00165863821584005
- name: equilibrium.density_ratio_z.bin_6
  value: 1.0019149587465206
  stderr: 0.0038703535644818475
- name: equilibrium.gamma_z.bin_7
  value: 1.0021383546840754
  stderr: 0.0018807921307444485
- name: equilibrium.density_ratio_z.bin_7
  value: 0.9988496573565602
  stderr: 0.00557493042866338
- name: equilibrium.bulk_gamma
  value: 1.0002811064025183
  stderr: 0.0009824780960962084
  headline: true
- name: equilibrium.bulk_density_ratio
  value: 1.0009722373685022
  stderr: 0.0015479710663671453
- name: equilibrium.gamma_z.chi2_per_dof
  value: 0.35471610528552644
  stderr: 0.5
- name: equilibrium.density_ratio_z.chi2_per_dof
  value: 0.4981047757270649
  stderr: 0.5
- name: equilibrium.temperature_over_wall.a
  value: 1.0008865770817499
  stderr: 0.0009044720138636571
- name: equilibrium.kurtosis_over_gaussian.a
  value: 0.9996084206162473
  stderr: 0.0004947451173672718
- name: equilibrium.velocity_shape.chi2_per_dof.a
  value: 1.0003598606436257
  stderr: 0.5345224838248488
- name: equilibrium.temperature_over_wall.b
  value: 1.0004054602448533
  stderr: 0.0009195264031166404
- name: equilibrium.kurtosis_over_gaussian.b
  value: 0.9994552766262154
  stderr: 0.0005594530158157927
- name: equilibrium.velocity_shape.chi2_per_dof.b
  value: 0.785407053031623
  stderr: 0.5345224838248488
- name: equilibrium.velocity_shape.dof
  value: 7.0
  stderr: 0.0
- name: energy_balance.gaussian.wall_power
  value: 9.355394597256224
  stderr: 0.05225168865012662
- name: energy_balance.gaussian.collision_power
  value: 9.356947021363958
  stderr: 0.05233245073986379
- name: energy_balance.gaussian.relative_difference
  value: -0.00015950780786865755
  stderr: 0.0005750418597770316
  headline: true
- name: energy_balance.maxwell.wall_power
  value: 16.46285126198405
  stderr: 0.0875497367113391
- name: energy_balance.maxwell.collision_power
  value: 16.46304892083606
  stderr: 0.0897130944459425
- name: energy_balance.maxwell.relative_difference
  value: 0.000012688205447748496
  stderr: 0.0004240713462542158
  headline: true
- name: collision_frequency.chi_henderson
  value: 1.1805555555555556
  stderr: 0.0
- name: collision_frequency.omega.a
  value: 0.47273161858451607
  stderr: 0.0002668130888868095
- name: collision_frequency.omega_enskog.a
  value: 0.47286692197340296
  stderr: 0.00012692002099387375
- name: collision_frequency.ratio_to_enskog.a
  value: 0.9997138324259429
  stderr: 0.0004940634117128032
  headline: true
- name: collision_frequency.omega.b
  value: 0.32543752707943635
  stderr: 0.00016570495482107818
- name: collision_frequency.omega_enskog.b
  value: 0.3255212502415944
  stderr: 5.802449992768972e-6
- name: collision_frequency.ratio_to_enskog.b
  value: 0.9997427483986246
  stderr: 0.0005052911329833051
  headline: true
- name: haff.zeta0_theory
  value: 0.010550345212343064
  stderr: 0.0
- name: haff.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: haff.zeta_ratio
  value: 0.9949126873327473
  stderr: 0.0012383288040398416
  headline: true
- name: haff.end_temperature_ratio
  value: 1.0057531693256467
  stderr: 0.0013669570271488617
- name: cooling.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: cooling.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: cooling.gamma
  value: 0.966670006381731
  stderr: 0.0012361158379792128
- name: cooling.gamma_ratio
  value: 1.0030801954979864
  stderr: 0.001282674861361851
  headline: true
- name: dsmc.eta_0.98.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: dsmc.eta_0.98.gamma
  value: 0.9672676471413238
  stderr: 0.0007848075875650396
- name: dsmc.eta_0.98.gamma_ratio
  value: 1.003700346745064
  stderr: 0.000814367822696439
  headline: true
- name: dsmc.eta_0.93.gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
- name: dsmc.eta_0.93.gamma
  value: 0.8860774844182924
  stderr: 0.0009412267389821796
- name: dsmc.eta_0.93.gamma_ratio
  value: 1.00932282203628
  stderr: 0.0010721428374733755
  headline: true
- name: cooling.gamma_minus_dsmc
  value: -0.000597640759592899
  stderr: 0.001464208084393304
  headline: true
