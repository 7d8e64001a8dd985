target: system
quality: paper
seed: 5475155808113723686
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/system.yaml
overrides:
- seed=5475155808113723686
statistics:
- name: heavy_fraction_in_central_half.48x32
  value: 0.5593749999999998
  stderr: 0.01209230988410954
  headline: true
- name: all_fraction_in_central_half.48x32
  value: 0.4846875
  stderr: 0.010098151130281225
- name: heavy_fraction_minus_all_fraction_in_central_half.48x32
  value: 0.0746875
  stderr: 0.008867881534880055
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x32
  value: -1.3772001295689822e-14
  stderr: 1.0
- name: heavy_fraction_in_central_half.48x64
  value: 0.686875
  stderr: 0.011760412053438718
  headline: true
- name: all_fraction_in_central_half.48x64
  value: 0.59578125
  stderr: 0.009142160661599643
- name: heavy_fraction_minus_all_fraction_in_central_half.48x64
  value: 0.09109374999999999
  stderr: 0.006324426645620402
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x64
  value: 0.9591891427711599
  stderr: 1.0
