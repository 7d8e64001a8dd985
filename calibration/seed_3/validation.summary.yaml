target: validation
quality: paper
seed: 8276715913962869785
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 32
scene: paper/scenes/validation.yaml
overrides:
- seed=8276715913962869785
statistics:
- name: equilibrium.gamma_z.bin_0
  value: 0.9986722983815906
  stderr: 0.0014157097909507808
- name: equilibrium.density_ratio_z.bin_0
  value: 0.9971027869448097
  stderr: 0.005272253694852654
- name: equilibrium.gamma_z.bin_1
  value: 0.9997395147367745
  stderr: 0.0012499680524691193
- name: equilibrium.density_ratio_z.bin_1
  value: 0.9931489159054547
  stderr: 0.004325364208305686
- name: equilibrium.gamma_z.bin_2
  value: 0.9988859166127609
  stderr: 0.0017692897416249104
- name: equilibrium.density_ratio_z.bin_2
  value: 0.9980554343159067
  stderr: 0.002761624372119942
- name: equilibrium.gamma_z.bin_3
  value: 0.9995943925856914
  stderr: 0.002073884796502409
- name: equilibrium.density_ratio_z.bin_3
  value: 0.9969233566377942
  stderr: 0.0030459641931681993
- name: equilibrium.gamma_z.bin_4
  value: 0.999035047345992
  stderr: 0.0017767251813853029
- name: equilibrium.density_ratio_z.bin_4
  value: 1.0029948676720357
  stderr: 0.0025531925986281524
- name: equilibrium.gamma_z.bin_5
  value: 0.9978864526812002
  stderr: 0.0015421704772828194
- name: equilibrium.density_ratio_z.bin_5
  value: 1.000254054373329
  stderr: 0.0033926431566925594
- name: equilibrium.gamma_z.bin_6
  value: 1.000443593537542
  stderr: 0.001592301940213784
- name: equilibrium.density_ratio_z.bin_6
  value: 1.0059907403510848
  stderr: 0.00459644325707297
- name: equilibrium.gamma_z.bin_7
  value: 0.9991503151988307
  stderr: 0.0015231235678674184
- name: equilibrium.density_ratio_z.bin_7
  value: 1.0059332257458709
  stderr: 0.0050027737957221725
- name: equilibrium.bulk_gamma
  value: 0.9988992298112213
  stderr: 0.0012334286624057279
  headline: true
- name: equilibrium.bulk_density_ratio
  value: 0.9997149616058699
  stderr: 0.0013635528257542361
- name: equilibrium.gamma_z.chi2_per_dof
  value: 0.47323131985247174
  stderr: 0.5
- name: equilibrium.density_ratio_z.chi2_per_dof
  value: 1.0566390808936956
  stderr: 0.5
- name: equilibrium.temperature_over_wall.a
  value: 1.001166923286711
  stderr: 0.0013729736830075114
- name: equilibrium.kurtosis_over_gaussian.a
  value: 1.0001157566729375
  stderr: 0.0003881764726267068
- name: equilibrium.velocity_shape.chi2_per_dof.a
  value: 1.7194297871025117
  stderr: 0.5345224838248488
- name: equilibrium.temperature_over_wall.b
  value: 1.0019535582805517
  stderr: 0.0013096843981875883
- name: equilibrium.kurtosis_over_gaussian.b
  value: 0.998567586638037
  stderr: 0.0006074687767723812
- name: equilibrium.velocity_shape.chi2_per_dof.b
  value: 1.6596161912394574
  stderr: 0.5345224838248488
- name: equilibrium.velocity_shape.dof
  value: 7.0
  stderr: 0.0
- name: energy_balance.gaussian.wall_power
  value: 9.400571590110637
  stderr: 0.039288162320869555
- name: energy_balance.gaussian.collision_power
  value: 9.390497873672954
  stderr: 0.04000089309824862
- name: energy_balance.gaussian.relative_difference
  value: 0.001090688496257986
  stderr: 0.000694042537785994
  headline: true
- name: energy_balance.maxwell.wall_power
  value: 16.457138633541888
  stderr: 0.06661445071804388
- name: energy_balance.maxwell.collision_power
  value: 16.45415303038335
  stderr: 0.06743249133235743
- name: energy_balance.maxwell.relative_difference
  value: 0.00019072216033537496
  stderr: 0.00038739887674738114
  headline: true
- name: collision_frequency.chi_henderson
  value: 1.1805555555555556
  stderr: 0.0
- name: collision_frequency.omega.a
  value: 0.4723865653850507
  stderr: 0.0002036406307782565
- name: collision_frequency.omega_enskog.a
  value: 0.47271553045886305
  stderr: 0.0001423856954116877
- name: collision_frequency.ratio_to_enskog.a
  value: 0.9993062626887019
  stderr: 0.00048455361495632705
  headline: true
- name: collision_frequency.omega.b
  value: 0.32523607847547337
  stderr: 0.0001503100710612279
- name: collision_frequency.omega_enskog.b
  value: 0.32551426609236506
  stderr: 6.5116873888401e-6
- name: collision_frequency.ratio_to_enskog.b
  value: 0.9991453843156599
  stderr: 0.0004608990813288929
  headline: true
- name: haff.zeta0_theory
  value: 0.010550345212343064
  stderr: 0.0
- name: haff.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: haff.zeta_ratio
  value: 0.993633935054902
  stderr: 0.0011045535448320587
  headline: true
- name: haff.end_temperature_ratio
  value: 1.0072025306365702
  stderr: 0.0010037140555012854
- name: cooling.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: cooling.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: cooling.gamma
  value: 0.9648839512724421
  stderr: 0.001128986585981586
- name: cooling.gamma_ratio
  value: 1.0012268675821847
  stderr: 0.001171510523658279
  headline: true
- name: dsmc.eta_0.98.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: dsmc.eta_0.98.gamma
  value: 0.9657984334708405
  stderr: 0.0006774128996608587
- name: dsmc.eta_0.98.gamma_ratio
  value: 1.0021757942854992
  stderr: 0.0007029280512882105
  headline: true
- name: dsmc.eta_0.93.gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
- name: dsmc.eta_0.93.gamma
  value: 0.8872618771191927
  stderr: 0.0008039926337080614
- name: dsmc.eta_0.93.gamma_ratio
  value: 1.0106719530144321
  stderr: 0.0009158207134484876
  headline: true
- name: cooling.gamma_minus_dsmc
  value: -0.0009144821983984031
  stderr: 0.001316624072373466
  headline: true
