target: system
quality: paper
seed: 4062676666728764649
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/system.yaml
overrides:
- seed=4062676666728764649
statistics:
- name: heavy_fraction_in_central_half.48x32
  value: 0.546875
  stderr: 0.014280486394610888
  headline: true
- name: all_fraction_in_central_half.48x32
  value: 0.48812500000000003
  stderr: 0.012186698691606357
- name: heavy_fraction_minus_all_fraction_in_central_half.48x32
  value: 0.058750000000000004
  stderr: 0.007925433742073678
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x32
  value: 0.4549228592054587
  stderr: 1.0
- name: heavy_fraction_in_central_half.48x64
  value: 0.67
  stderr: 0.010606601717798212
  headline: true
- name: all_fraction_in_central_half.48x64
  value: 0.5834374999999999
  stderr: 0.008788234914740654
- name: heavy_fraction_minus_all_fraction_in_central_half.48x64
  value: 0.08656249999999999
  stderr: 0.004500434006848673
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x64
  value: -1.163980541090436
  stderr: 1.0
