target: system
quality: paper
seed: 891845267498283427
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/system.yaml
overrides:
- seed=891845267498283427
statistics:
- name: heavy_fraction_in_central_half.48x32
  value: 0.53875
  stderr: 0.01139718532504115
  headline: true
- name: all_fraction_in_central_half.48x32
  value: 0.4790625
  stderr: 0.006633544018848449
- name: heavy_fraction_minus_all_fraction_in_central_half.48x32
  value: 0.059687500000000004
  stderr: 0.008284885208418198
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x32
  value: 0.48676280834892666
  stderr: 1.0
- name: heavy_fraction_in_central_half.48x64
  value: 0.6840624999999999
  stderr: 0.011394614499110238
  headline: true
- name: all_fraction_in_central_half.48x64
  value: 0.59234375
  stderr: 0.007740816972118208
- name: heavy_fraction_minus_all_fraction_in_central_half.48x64
  value: 0.09171874999999999
  stderr: 0.005172638098285377
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x64
  value: 0.9916770879462314
  stderr: 1.0
