target: system
quality: paper
seed: 17159900783204863286
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/system.yaml
overrides:
- seed=17159900783204863286
statistics:
- name: heavy_fraction_in_central_half.48x32
  value: 0.524375
  stderr: 0.012482279105462539
  headline: true
- name: all_fraction_in_central_half.48x32
  value: 0.47281249999999997
  stderr: 0.008873752846644612
- name: heavy_fraction_minus_all_fraction_in_central_half.48x32
  value: 0.05156250000000001
  stderr: 0.008584369880777506
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x32
  value: -1.600690487870369
  stderr: 1.0
- name: heavy_fraction_in_central_half.48x64
  value: 0.6931249999999999
  stderr: 0.011446205703201387
  headline: true
- name: all_fraction_in_central_half.48x64
  value: 0.6103124999999999
  stderr: 0.009647093150270708
- name: heavy_fraction_minus_all_fraction_in_central_half.48x64
  value: 0.08281249999999998
  stderr: 0.006609947522484575
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x64
  value: 1.849049228886952
  stderr: 1.0
