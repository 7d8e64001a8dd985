target: validation
quality: paper
seed: 791887688147548210
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 32
scene: paper/scenes/validation.yaml
overrides:
- seed=791887688147548210
statistics:
- name: equilibrium.gamma_z.bin_0
  value: 1.0027098693754164
  stderr: 0.0016532981797523789
- name: equilibrium.density_ratio_z.bin_0
  value: 1.0089618803292106
  stderr: 0.004949673845028245
- name: equilibrium.gamma_z.bin_1
  value: 1.0037998784465683
  stderr: 0.0018448758327907083
- name: equilibrium.density_ratio_z.bin_1
  value: 1.000445734491532
  stderr: 0.004045813687405475
- name: equilibrium.gamma_z.bin_2
  value: 0.9996639660968482
  stderr: 0.0016605816113227133
- name: equilibrium.density_ratio_z.bin_2
  value: 1.0032498715845402
  stderr: 0.004053789764744379
- name: equilibrium.gamma_z.bin_3
  value: 0.9984297431655419
  stderr: 0.001755178619758225
- name: equilibrium.density_ratio_z.bin_3
  value: 1.0037547824033168
  stderr: 0.0036276190112297453
- name: equilibrium.gamma_z.bin_4
  value: 0.9998521922152922
  stderr: 0.0015274782553753533
- name: equilibrium.density_ratio_z.bin_4
  value: 1.0003695318174002
  stderr: 0.0029088019920014063
- name: equilibrium.gamma_z.bin_5
  value: 0.9998063519908094
  stderr: 0.0016496114643425746
- name: equilibrium.density_ratio_z.bin_5
  value: 0.9932450516817273
  stderr: 0.0034401445657445398
- name: equilibrium.gamma_z.bin_6
  value: 0.9997610763694422
  stderr: 0.0016906685488152552
- name: equilibrium.density_ratio_z.bin_6
  value: 0.9967509978368374
  stderr: 0.005247826226491633
- name: equilibrium.gamma_z.bin_7
  value: 0.9996773515734493
  stderr: 0.002053592072515652
- name: equilibrium.density_ratio_z.bin_7
  value: 0.9935834319788475
  stderr: 0.006231933735184281
- name: equilibrium.bulk_gamma
  value: 0.9995135515440579
  stderr: 0.0011166801294650417
  headline: true
- name: equilibrium.bulk_density_ratio
  value: 1.0003929645947665
  stderr: 0.001765227436117826
- name: equilibrium.gamma_z.chi2_per_dof
  value: 0.9166583273455773
  stderr: 0.5
- name: equilibrium.density_ratio_z.chi2_per_dof
  value: 1.2167697080869977
  stderr: 0.5
- name: equilibrium.temperature_over_wall.a
  value: 1.0004578572672354
  stderr: 0.0010785444241624548
- name: equilibrium.kurtosis_over_gaussian.a
  value: 1.0003158459798716
  stderr: 0.00048684239745302906
- name: equilibrium.velocity_shape.chi2_per_dof.a
  value: 1.0676135063915295
  stderr: 0.5345224838248488
- name: equilibrium.temperature_over_wall.b
  value: 0.9999649709848346
  stderr: 0.001240070925512304
- name: equilibrium.kurtosis_over_gaussian.b
  value: 0.9995233783872025
  stderr: 0.0005938996479162474
- name: equilibrium.velocity_shape.chi2_per_dof.b
  value: 1.3898257753638223
  stderr: 0.5345224838248488
- name: equilibrium.velocity_shape.dof
  value: 7.0
  stderr: 0.0
- name: energy_balance.gaussian.wall_power
  value: 9.427017953589791
  stderr: 0.043885393020396915
- name: energy_balance.gaussian.collision_power
  value: 9.422904531513261
  stderr: 0.04564570848676138
- name: energy_balance.gaussian.relative_difference
  value: 0.0004685454409651768
  stderr: 0.0005460540850682724
  headline: true
- name: energy_balance.maxwell.wall_power
  value: 16.303052056435394
  stderr: 0.0779077804191635
- name: energy_balance.maxwell.collision_power
  value: 16.31120379443382
  stderr: 0.07888320460778063
- name: energy_balance.maxwell.relative_difference
  value: -0.000486394652098358
  stderr: 0.0005388639093715837
  headline: true
- name: collision_frequency.chi_henderson
  value: 1.1805555555555556
  stderr: 0.0
- name: collision_frequency.omega.a
  value: 0.4723885301734362
  stderr: 0.00028661761847749835
- name: collision_frequency.omega_enskog.a
  value: 0.4729569387146931
  stderr: 0.00011483757986816486
- name: collision_frequency.ratio_to_enskog.a
  value: 0.9987982762781811
  stderr: 0.0005606689400062255
  headline: true
- name: collision_frequency.omega.b
  value: 0.32533800424026776
  stderr: 0.00016421215770797456
- name: collision_frequency.omega_enskog.b
  value: 0.3255253975913325
  stderr: 5.187049749819525e-6
- name: collision_frequency.ratio_to_enskog.b
  value: 0.9994242710746882
  stderr: 0.0005000396749568451
  headline: true
- name: haff.zeta0_theory
  value: 0.010550345212343064
  stderr: 0.0
- name: haff.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: haff.zeta_ratio
  value: 0.9944133364900085
  stderr: 0.0013805730639306262
  headline: true
- name: haff.end_temperature_ratio
  value: 1.0070696732934774
  stderr: 0.001444872061216678
- name: cooling.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: cooling.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: cooling.gamma
  value: 0.9662397089688961
  stderr: 0.0014244554243979704
- name: cooling.gamma_ratio
  value: 1.0026336906823419
  stderr: 0.0014781083680577586
  headline: true
- name: dsmc.eta_0.98.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: dsmc.eta_0.98.gamma
  value: 0.9682048285929901
  stderr: 0.0007991522485279894
- name: dsmc.eta_0.98.gamma_ratio
  value: 1.0046728276822487
  stderr: 0.000829252783673894
  headline: true
- name: dsmc.eta_0.93.gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
- name: dsmc.eta_0.93.gamma
  value: 0.88552103562633
  stderr: 0.0006956949912740969
- name: dsmc.eta_0.93.gamma_ratio
  value: 1.008688976266696
  stderr: 0.0007924598516689053
  headline: true
- name: cooling.gamma_minus_dsmc
  value: -0.0019651196240939584
  stderr: 0.0016333149030190544
  headline: true
