target: system
quality: paper
seed: 4444185935129118556
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/system.yaml
overrides:
- seed=4444185935129118556
statistics:
- name: heavy_fraction_in_central_half.48x32
  value: 0.54875
  stderr: 0.011542493953503572
  headline: true
- name: all_fraction_in_central_half.48x32
  value: 0.48375
  stderr: 0.007819580125130334
- name: heavy_fraction_minus_all_fraction_in_central_half.48x32
  value: 0.06499999999999997
  stderr: 0.009196919774214258
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x32
  value: -6.350615098387212e-15
  stderr: 1.0
- name: heavy_fraction_in_central_half.48x64
  value: 0.68
  stderr: 0.010358169078880042
  headline: true
- name: all_fraction_in_central_half.48x64
  value: 0.5912499999999998
  stderr: 0.009337424698491551
- name: heavy_fraction_minus_all_fraction_in_central_half.48x64
  value: 0.08875000000000002
  stderr: 0.008016909213240058
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x64
  value: -0.06296169945528879
  stderr: 1.0
