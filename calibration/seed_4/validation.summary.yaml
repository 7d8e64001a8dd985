target: validation
quality: paper
seed: 1346960784743498640
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 32
scene: paper/scenes/validation.yaml
overrides:
- seed=1346960784743498640
statistics:
- name: equilibrium.gamma_z.bin_0
  value: 1.0009913962967922
  stderr: 0.001447287381337046
- name: equilibrium.density_ratio_z.bin_0
  value: 0.9982649447569814
  stderr: 0.005041762153380264
- name: equilibrium.gamma_z.bin_1
  value: 0.9974685923625363
  stderr: 0.0018413598595144914
- name: equilibrium.density_ratio_z.bin_1
  value: 0.998087996163222
  stderr: 0.00398263049014484
- name: equilibrium.gamma_z.bin_2
  value: 0.9984974488362368
  stderr: 0.001998494934667112
- name: equilibrium.density_ratio_z.bin_2
  value: 0.9970295441088561
  stderr: 0.004061696435832353
- name: equilibrium.gamma_z.bin_3
  value: 0.997502903602954
  stderr: 0.0017320855445715126
- name: equilibrium.density_ratio_z.bin_3
  value: 0.9984185526207451
  stderr: 0.002712087231455306
- name: equilibrium.gamma_z.bin_4
  value: 0.9978079171727644
  stderr: 0.0016892178851608383
- name: equilibrium.density_ratio_z.bin_4
  value: 0.998104492678674
  stderr: 0.003034379067748571
- name: equilibrium.gamma_z.bin_5
  value: 0.9987376113294899
  stderr: 0.0013569082796722554
- name: equilibrium.density_ratio_z.bin_5
  value: 1.0012700920319484
  stderr: 0.0033186947287310656
- name: equilibrium.gamma_z.bin_6
  value: 0.9990946735629664
  stderr: 0.0013002410962118416
- name: equilibrium.density_ratio_z.bin_6
  value: 1.0050597438713915
  stderr: 0.00412495749897749
- name: equilibrium.gamma_z.bin_7
  value: 0.9986588942524481
  stderr: 0.0017706419428279668
- name: equilibrium.density_ratio_z.bin_7
  value: 1.0040306996624815
  stderr: 0.004878856757283786
- name: equilibrium.bulk_gamma
  value: 0.9981903512742984
  stderr: 0.001095073311341604
  headline: true
- name: equilibrium.bulk_density_ratio
  value: 0.9989133778881994
  stderr: 0.0013583575174281332
- name: equilibrium.gamma_z.chi2_per_dof
  value: 1.0351325683117472
  stderr: 0.5
- name: equilibrium.density_ratio_z.chi2_per_dof
  value: 0.47904775468481264
  stderr: 0.5
- name: equilibrium.temperature_over_wall.a
  value: 0.9990281237222539
  stderr: 0.0009418792472483717
- name: equilibrium.kurtosis_over_gaussian.a
  value: 0.999940733028487
  stderr: 0.0003031887972978394
- name: equilibrium.velocity_shape.chi2_per_dof.a
  value: 0.8842021004026993
  stderr: 0.5345224838248488
- name: equilibrium.temperature_over_wall.b
  value: 1.0004277769491519
  stderr: 0.0009469130375942766
- name: equilibrium.kurtosis_over_gaussian.b
  value: 0.9992109431422661
  stderr: 0.0005475738742939534
- name: equilibrium.velocity_shape.chi2_per_dof.b
  value: 2.124642777344531
  stderr: 0.5345224838248488
- name: equilibrium.velocity_shape.dof
  value: 7.0
  stderr: 0.0
- name: energy_balance.gaussian.wall_power
  value: 9.392668221205572
  stderr: 0.04946821218636286
- name: energy_balance.gaussian.collision_power
  value: 9.395839286960678
  stderr: 0.0501748949418176
- name: energy_balance.gaussian.relative_difference
  value: -0.0003221417273082864
  stderr: 0.0004377806684114487
  headline: true
- name: energy_balance.maxwell.wall_power
  value: 16.450697074330556
  stderr: 0.07882816006962402
- name: energy_balance.maxwell.collision_power
  value: 16.462299569920493
  stderr: 0.08220628784837138
- name: energy_balance.maxwell.relative_difference
  value: -0.0006689583043752159
  stderr: 0.0005616851017488754
  headline: true
- name: collision_frequency.chi_henderson
  value: 1.1805555555555556
  stderr: 0.0
- name: collision_frequency.omega.a
  value: 0.4725889226470292
  stderr: 0.00025084154239130257
- name: collision_frequency.omega_enskog.a
  value: 0.472640687390616
  stderr: 0.00013659451082187457
- name: collision_frequency.ratio_to_enskog.a
  value: 0.9998910694753149
  stderr: 0.0004860725469752867
  headline: true
- name: collision_frequency.omega.b
  value: 0.32511872863287505
  stderr: 0.00016769836662487966
- name: collision_frequency.omega_enskog.b
  value: 0.32551087108638393
  stderr: 6.245926694608831e-6
- name: collision_frequency.ratio_to_enskog.b
  value: 0.9987951900513088
  stderr: 0.0005077952304656636
  headline: true
- name: haff.zeta0_theory
  value: 0.010550345212343064
  stderr: 0.0
- name: haff.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: haff.zeta_ratio
  value: 0.9917371741393105
  stderr: 0.0014266608429684146
  headline: true
- name: haff.end_temperature_ratio
  value: 1.007760926997471
  stderr: 0.0014010821102538199
- name: cooling.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: cooling.box_mean_free_paths
  value: 37.6778820379131
  stderr: 0.0
- name: cooling.gamma
  value: 0.96691927883524
  stderr: 0.0009077435872684567
- name: cooling.gamma_ratio
  value: 1.0033388569437203
  stderr: 0.0009419342784695046
  headline: true
- name: dsmc.eta_0.98.gamma_garzo_dufty
  value: 0.9637016169996463
  stderr: 0.0
- name: dsmc.eta_0.98.gamma
  value: 0.9673506604798239
  stderr: 0.0007773984099960801
- name: dsmc.eta_0.98.gamma_ratio
  value: 1.0037864868293345
  stderr: 0.0008066795741366546
  headline: true
- name: dsmc.eta_0.93.gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
- name: dsmc.eta_0.93.gamma
  value: 0.8863463996592386
  stderr: 0.000822137387230713
- name: dsmc.eta_0.93.gamma_ratio
  value: 1.009629140947045
  stderr: 0.0009364892375366022
  headline: true
- name: cooling.gamma_minus_dsmc
  value: -0.0004313816445838947
  stderr: 0.0011951345983157878
  headline: true
