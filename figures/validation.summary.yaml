target: validation
quality: paper
seed: 2007103210
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 32
statistics:
- name: equilibrium.gamma_z.bin_0
  value: 0.9986796417585745
  stderr: 0.0018725927294499308
- name: equilibrium.density_ratio_z.bin_0
  value: 1.005627668428247
  stderr: 0.005278160172498882
- name: equilibrium.gamma_z.bin_1
  value: 0.998223585037016
  stderr: 0.0018965133498633185
- name: equilibrium.density_ratio_z.bin_1
  value: 1.008122626940165
  stderr: 0.0043900816814182635
- name: equilibrium.gamma_z.bin_2
  value: 1.0000336558854541
  stderr: 0.001622518815288398
- name: equilibrium.density_ratio_z.bin_2
  value: 1.0060381964644536
  stderr: 0.0029663651565712532
- name: equilibrium.gamma_z.bin_3
  value: 0.9963979689824294
  stderr: 0.0015264877435157839
- name: equilibrium.density_ratio_z.bin_3
  value: 0.9994390409023184
  stderr: 0.00260273504553177
- name: equilibrium.gamma_z.bin_4
  value: 0.9982763703924232
  stderr: 0.0018402009161798424
- name: equilibrium.density_ratio_z.bin_4
  value: 0.9954748434922943
  stderr: 0.0029858046614999224
- name: equilibrium.gamma_z.bin_5
  value: 1.0012465634070238
  stderr: 0.001399046104578191
- name: equilibrium.density_ratio_z.bin_5
  value: 0.9942636765933188
  stderr: 0.003890653886380534
- name: equilibrium.gamma_z.bin_6
  value: 0.9995701612334221
  stderr: 0.0018673893517675542
- name: equilibrium.density_ratio_z.bin_6
  value: 0.9959384047031241
  stderr: 0.003934231405020324
- name: equilibrium.gamma_z.bin_7
  value: 0.9982618002813495
  stderr: 0.001470533016037945
- name: equilibrium.density_ratio_z.bin_7
  value: 0.9953175882892282
  stderr: 0.005197431724082622
- name: equilibrium.bulk_gamma
  value: 0.9990359238701132
  stderr: 0.0010081434999576833
  headline: true
- name: equilibrium.bulk_density_ratio
  value: 0.9989728705309091
  stderr: 0.001528435468900063
- name: equilibrium.gamma_z.chi2_per_dof
  value: 1.174605741369388
  stderr: 0.5
- name: equilibrium.density_ratio_z.chi2_per_dof
  value: 1.7793960630925654
  stderr: 0.5
- name: equilibrium.temperature_over_wall.a
  value: 1.0020613802357754
  stderr: 0.0009143248699139186
- name: equilibrium.kurtosis_over_gaussian.a
  value: 0.9999554827194689
  stderr: 0.0004614624505689424
- name: equilibrium.velocity_shape.chi2_per_dof.a
  value: 0.8904628524398436
  stderr: 0.5345224838248488
- name: equilibrium.temperature_over_wall.b
  value: 1.003208422130038
  stderr: 0.0009570455187320934
- name: equilibrium.kurtosis_over_gaussian.b
  value: 0.9996247065085214
  stderr: 0.000559224916051552
- name: equilibrium.velocity_shape.chi2_per_dof.b
  value: 1.8806532055208165
  stderr: 0.5345224838248488
- name: equilibrium.velocity_shape.dof
  value: 7.0
  stderr: 0.0
- name: energy_balance.gaussian.wall_power
  value: 9.40637049349975
  stderr: 0.040467917217998924
- name: energy_balance.gaussian.collision_power
  value: 9.40036464238359
  stderr: 0.04063956955056777
- name: energy_balance.gaussian.relative_difference
  value: 0.0006449529373523722
  stderr: 0.000487991396428555
  headline: true
- name: energy_balance.maxwell.wall_power
  value: 16.348359673431357
  stderr: 0.06722636045141733
- name: energy_balance.maxwell.collision_power
  value: 16.342997408481207
  stderr: 0.06711889790982446
- name: energy_balance.maxwell.relative_difference
  value: 0.00033216560643972313
  stderr: 0.0005401051061467048
  headline: true
- name: collision_frequency.chi_henderson
  value: 1.1805555555555556
  stderr: 0.0
- name: collision_frequency.omega.a
  value: 0.47307214506175344
  stderr: 0.0002564941255568834
- name: collision_frequency.omega_enskog.a
  value: 0.47319292201132795
  stderr: 0.00012912191171965978
- name: collision_frequency.ratio_to_enskog.a
  value: 0.9997442881014467
  stderr: 0.00043464144093409006
  headline: true
- name: collision_frequency.omega.b
  value: 0.32574662406845434
  stderr: 0.0001451198216240505
- name: collision_frequency.omega_enskog.b
  value: 0.3255360198940182
  stderr: 5.828553073014901e-6
- name: collision_frequency.ratio_to_enskog.b
  value: 1.0006468931528498
  stderr: 0.0004415980357154941
  headline: true
- name: haff.zeta0_theory
  value: 0.010550345212343064
  stderr: 0.0
- name: haff.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: haff.zeta_ratio
  value: 0.9911830240753059
  stderr: 0.0016900991750110502
  headline: true
- name: haff.end_temperature_ratio
  value: 1.0095842502888617
  stderr: 0.001649356576884391
- name: cooling.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: cooling.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: cooling.gamma
  value: 0.962593491099206
  stderr: 0.0011134839302824006
- name: cooling.gamma_ratio
  value: 0.9988501358917604
  stderr: 0.0011554239513980283
  headline: true
- name: dsmc.eta_0.98.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: dsmc.eta_0.98.gamma
  value: 0.9657504836857945
  stderr: 0.0008385464659404856
- name: dsmc.eta_0.98.gamma_ratio
  value: 1.0021260384438568
  stderr: 0.0008701308072421688
  headline: true
- name: dsmc.eta_0.93.gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
- name: dsmc.eta_0.93.gamma
  value: 0.8853679778663359
  stderr: 0.0007083593857366247
- name: dsmc.eta_0.93.gamma_ratio
  value: 1.008514629561167
  stderr: 0.0008068857484816325
  headline: true
- name: cooling.gamma_minus_dsmc
  value: -0.003156992586588525
  stderr: 0.0013939177301901357
  headline: true
