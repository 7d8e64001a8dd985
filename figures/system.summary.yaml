target: system
quality: paper
seed: 2007103204
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
statistics:
- name: heavy_fraction_in_central_half.48x32
  value: 0.52375
  stderr: 0.012808688457449499
  headline: true
- name: all_fraction_in_central_half.48x32
  value: 0.48624999999999996
  stderr: 0.006777720855862981
- name: heavy_fraction_minus_all_fraction_in_central_half.48x32
  value: 0.037500000000000006
  stderr: 0.009365272731390865
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x32
  value: -1.567206503514387
  stderr: 1.0
- name: heavy_fraction_in_central_half.48x64
  value: 0.6875
  stderr: 0.007416198487095658
  headline: true
- name: all_fraction_in_central_half.48x64
  value: 0.589375
  stderr: 0.00756396335704151
- name: heavy_fraction_minus_all_fraction_in_central_half.48x64
  value: 0.09812500000000002
  stderr: 0.005146297212559726
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x64
  value: 1.1739191864117067
  stderr: 1.0
