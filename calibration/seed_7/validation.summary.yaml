target: validation
quality: paper
seed: 4154410306274465815
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 32
scene: paper/scenes/validation.yaml
overrides:
- seed=4154410306274465815
statistics:
- name: equilibrium.gamma_z.bin_0
  value: 0.9979816559038103
  stderr: 0.001748948082397017
- name: equilibrium.density_ratio_z.bin_0
  value: 0.9999301629979755
  stderr: 0.005288853680995158
- name: equilibrium.gamma_z.bin_1
  value: 1.0012189651271548
  stderr: 0.0019417378293240734
- name: equilibrium.density_ratio_z.bin_1
  value: 0.996616863720513
  stderr: 0.0036671117101442223
- name: equilibrium.gamma_z.bin_2
  value: 0.9978410462715851
  stderr: 0.0017382432944670976
- name: equilibrium.density_ratio_z.bin_2
  value: 1.0006807095312138
  stderr: 0.002925144679353697
- name: equilibrium.gamma_z.bin_3
  value: 0.9972319165110262
  stderr: 0.001390413299388911
- name: equilibrium.density_ratio_z.bin_3
  value: 1.002756499927816
  stderr: 0.0024950493147554774
- name: equilibrium.gamma_z.bin_4
  value: 0.9995106354627206
  stderr: 0.0017767553189670213
- name: equilibrium.density_ratio_z.bin_4
  value: 1.0035998609532382
  stderr: 0.00267643521939267
- name: equilibrium.gamma_z.bin_5
  value: 1.0003494959069126
  stderr: 0.001744567700728514
- name: equilibrium.density_ratio_z.bin_5
  value: 0.9978119650367885
  stderr: 0.0031765503052555186
- name: equilibrium.gamma_z.bin_6
  value: 0.9987849320741423
  stderr: 0.0014000298184206395
- name: equilibrium.density_ratio_z.bin_6
  value: 0.9987910649483329
  stderr: 0.003882588997525203
- name: equilibrium.gamma_z.bin_7
  value: 0.9998220553984245
  stderr: 0.001600973013603328
- name: equilibrium.density_ratio_z.bin_7
  value: 0.9998010488135851
  stderr: 0.004113447903834401
- name: equilibrium.bulk_gamma
  value: 0.9987785185450397
  stderr: 0.0008857807974836954
  headline: true
- name: equilibrium.bulk_density_ratio
  value: 1.0013582867317259
  stderr: 0.001393294714395728
- name: equilibrium.gamma_z.chi2_per_dof
  value: 0.9599096984450299
  stderr: 0.5
- name: equilibrium.density_ratio_z.chi2_per_dof
  value: 0.543609253886354
  stderr: 0.5
- name: equilibrium.temperature_over_wall.a
  value: 0.9985647028477682
  stderr: 0.0011845944450098657
- name: equilibrium.kurtosis_over_gaussian.a
  value: 0.9999517716952054
  stderr: 0.0004722483168085537
- name: equilibrium.velocity_shape.chi2_per_dof.a
  value: 0.471102034736492
  stderr: 0.5345224838248488
- name: equilibrium.temperature_over_wall.b
  value: 0.9994329341007699
  stderr: 0.0011818011331545556
- name: equilibrium.kurtosis_over_gaussian.b
  value: 1.0007984978898508
  stderr: 0.0005549311712309453
- name: equilibrium.velocity_shape.chi2_per_dof.b
  value: 1.5324719517421348
  stderr: 0.5345224838248488
- name: equilibrium.velocity_shape.dof
  value: 7.0
  stderr: 0.0
- name: energy_balance.gaussian.wall_power
  value: 9.35676593719247
  stderr: 0.04821074923345125
- name: energy_balance.gaussian.collision_power
  value: 9.351959837866234
  stderr: 0.04863473386925485
- name: energy_balance.gaussian.relative_difference
  value: 0.0005251465837580929
  stderr: 0.0005094496339146444
  headline: true
- name: energy_balance.maxwell.wall_power
  value: 16.318782746165443
  stderr: 0.07749804098761019
- name: energy_balance.maxwell.collision_power
  value: 16.33113835100236
  stderr: 0.07898911557209913
- name: energy_balance.maxwell.relative_difference
  value: -0.0007389003339293124
  stderr: 0.00058062800184732
  headline: true
- name: collision_frequency.chi_henderson
  value: 1.1805555555555556
  stderr: 0.0
- name: collision_frequency.omega.a
  value: 0.47299244062441953
  stderr: 0.00029765362889989336
- name: collision_frequency.omega_enskog.a
  value: 0.4731846848545579
  stderr: 0.00010982254444793017
- name: collision_frequency.ratio_to_enskog.a
  value: 0.9995923732182489
  stderr: 0.0005046660241425519
  headline: true
- name: collision_frequency.omega.b
  value: 0.3255969220521956
  stderr: 0.00014138001052682147
- name: collision_frequency.omega_enskog.b
  value: 0.32553573354422105
  stderr: 4.962069771815803e-6
- name: collision_frequency.ratio_to_enskog.b
  value: 1.0001879083514618
  stderr: 0.0004300003896434198
  headline: true
- name: haff.zeta0_theory
  value: 0.010550345212343064
  stderr: 0.0
- name: haff.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: haff.zeta_ratio
  value: 0.9917879158249497
  stderr: 0.0017463552133494494
  headline: true
- name: haff.end_temperature_ratio
  value: 1.0082243985686878
  stderr: 0.0016028369271680258
- name: cooling.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: cooling.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: cooling.gamma
  value: 0.963753844934856
  stderr: 0.001047576799199931
- name: cooling.gamma_ratio
  value: 1.0000541951308253
  stderr: 0.001087034389816029
  headline: true
- name: dsmc.eta_0.98.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: dsmc.eta_0.98.gamma
  value: 0.9676254657735558
  stderr: 0.0006883087195463833
- name: dsmc.eta_0.98.gamma_ratio
  value: 1.0040716428245975
  stderr: 0.0007142342685792504
  headline: true
- name: dsmc.eta_0.93.gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
- name: dsmc.eta_0.93.gamma
  value: 0.885762566862361
  stderr: 0.0009822703717548623
- name: dsmc.eta_0.93.gamma_ratio
  value: 1.0089641023059506
  stderr: 0.0011188952671256662
  headline: true
- name: cooling.gamma_minus_dsmc
  value: -0.003871620838699741
  stderr: 0.0012534696021944665
  headline: true
