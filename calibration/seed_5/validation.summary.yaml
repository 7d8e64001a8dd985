target: validation
quality: paper
seed: 3069723995233946974
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 32
scene: paper/scenes/validation.yaml
overrides:
- seed=3069723995233946974
statistics:
- name: equilibrium.gamma_z.bin_0
  value: 0.9992066127829744
  stderr: 0.0016500351616433933
- name: equilibrium.density_ratio_z.bin_0
  value: 0.9964036862216228
  stderr: 0.005346171774633567
- name: equilibrium.gamma_z.bin_1
  value: 1.000548416338247
  stderr: 0.001914611694201278
- name: equilibrium.density_ratio_z.bin_1
  value: 0.9989113131876594
  stderr: 0.0044054891864793696
- name: equilibrium.gamma_z.bin_2
  value: 1.0017221869225077
  stderr: 0.0013480006067189132
- name: equilibrium.density_ratio_z.bin_2
  value: 0.998213318549615
  stderr: 0.002857376949210888
- name: equilibrium.gamma_z.bin_3
  value: 1.000942946647881
  stderr: 0.0016562857582027213
- name: equilibrium.density_ratio_z.bin_3
  value: 1.0007513137328352
  stderr: 0.0026846045041234437
- name: equilibrium.gamma_z.bin_4
  value: 1.0011370815715974
  stderr: 0.0017731036632553268
- name: equilibrium.density_ratio_z.bin_4
  value: 1.0037723742411502
  stderr: 0.0027906754754836866
- name: equilibrium.gamma_z.bin_5
  value: 1.0035998549030631
  stderr: 0.0012245307707738726
- name: equilibrium.density_ratio_z.bin_5
  value: 1.0021119151421256
  stderr: 0.003254712414006482
- name: equilibrium.gamma_z.bin_6
  value: 1.0013159650441081
  stderr: 0.0016732105273860876
- name: equilibrium.density_ratio_z.bin_6
  value: 0.9998456391641183
  stderr: 0.00449859569800191
- name: equilibrium.gamma_z.bin_7
  value: 0.9986563249789221
  stderr: 0.0020662752742794527
- name: equilibrium.density_ratio_z.bin_7
  value: 0.9995902500108976
  stderr: 0.005381839398114741
- name: equilibrium.bulk_gamma
  value: 1.0018921655042834
  stderr: 0.0009316247308001332
  headline: true
- name: equilibrium.bulk_density_ratio
  value: 1.0013579665698231
  stderr: 0.0012603292533156527
- name: equilibrium.gamma_z.chi2_per_dof
  value: 1.3889685712212096
  stderr: 0.5
- name: equilibrium.density_ratio_z.chi2_per_dof
  value: 0.39087469110392764
  stderr: 0.5
- name: equilibrium.temperature_over_wall.a
  value: 1.0001786794509604
  stderr: 0.00079316781541395
- name: equilibrium.kurtosis_over_gaussian.a
  value: 0.9990393544460051
  stderr: 0.0004998655248183996
- name: equilibrium.velocity_shape.chi2_per_dof.a
  value: 1.6853152442834936
  stderr: 0.5345224838248488
- name: equilibrium.temperature_over_wall.b
  value: 0.9992043829007248
  stderr: 0.0009608631191992157
- name: equilibrium.kurtosis_over_gaussian.b
  value: 0.9998059855571843
  stderr: 0.0005337456622050377
- name: equilibrium.velocity_shape.chi2_per_dof.b
  value: 1.3102012759841177
  stderr: 0.5345224838248488
- name: equilibrium.velocity_shape.dof
  value: 7.0
  stderr: 0.0
- name: energy_balance.gaussian.wall_power
  value: 9.466264265985007
  stderr: 0.032380424808827454
- name: energy_balance.gaussian.collision_power
  value: 9.458440094912062
  stderr: 0.031046739959398113
- name: energy_balance.gaussian.relative_difference
  value: 0.0008173645175318263
  stderr: 0.00056293526481618
  headline: true
- name: energy_balance.maxwell.wall_power
  value: 16.238285594592046
  stderr: 0.07608307651789682
- name: energy_balance.maxwell.collision_power
  value: 16.24439998226836
  stderr: 0.07683007931060921
- name: energy_balance.maxwell.relative_difference
  value: -0.0003626457399607839
  stderr: 0.0006520813413712617
  headline: true
- name: collision_frequency.chi_henderson
  value: 1.1805555555555556
  stderr: 0.0
- name: collision_frequency.omega.a
  value: 0.4725138725081621
  stderr: 0.00024284340010139832
- name: collision_frequency.omega_enskog.a
  value: 0.47278571469061736
  stderr: 0.00014616962931297828
- name: collision_frequency.ratio_to_enskog.a
  value: 0.9994250375534539
  stderr: 0.00041142422224402534
  headline: true
- name: collision_frequency.omega.b
  value: 0.32554556828777753
  stderr: 0.0001649536677044686
- name: collision_frequency.omega_enskog.b
  value: 0.3255174515784053
  stderr: 6.690666688203623e-6
- name: collision_frequency.ratio_to_enskog.b
  value: 1.000086385405127
  stderr: 0.0005069609296985041
  headline: true
- name: haff.zeta0_theory
  value: 0.010550345212343064
  stderr: 0.0
- name: haff.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: haff.zeta_ratio
  value: 0.9943978191563527
  stderr: 0.0015673122081512833
  headline: true
- name: haff.end_temperature_ratio
  value: 1.0060483886716935
  stderr: 0.0018292896862091164
- name: cooling.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: cooling.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: cooling.gamma
  value: 0.9648765275685972
  stderr: 0.0011031809784680883
- name: cooling.gamma_ratio
  value: 1.0012191642602084
  stderr: 0.001144732932899596
  headline: true
- name: dsmc.eta_0.98.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: dsmc.eta_0.98.gamma
  value: 0.9659783723777549
  stderr: 0.0006861452057725157
- name: dsmc.eta_0.98.gamma_ratio
  value: 1.0023625106962017
  stderr: 0.0007119892647983048
  headline: true
- name: dsmc.eta_0.93.gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
- name: dsmc.eta_0.93.gamma
  value: 0.886290650812884
  stderr: 0.0006339451269973745
- name: dsmc.eta_0.93.gamma_ratio
  value: 1.00956563794204
  stderr: 0.0007221211416033231
  headline: true
- name: cooling.gamma_minus_dsmc
  value: -0.0011018448091576483
  stderr: 0.0012991549232706685
  headline: true
