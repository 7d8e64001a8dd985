target: system
quality: paper
seed: 14953364122369945552
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/system.yaml
overrides:
- seed=14953364122369945552
statistics:
- name: heavy_fraction_in_central_half.48x32
  value: 0.541875
  stderr: 0.01394090952317435
  headline: true
- name: all_fraction_in_central_half.48x32
  value: 0.48625
  stderr: 0.010978198091368789
- name: heavy_fraction_minus_all_fraction_in_central_half.48x32
  value: 0.055625
  stderr: 0.0069951620186144816
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x32
  value: 0.09553623359163413
  stderr: 1.0
- name: heavy_fraction_in_central_half.48x64
  value: 0.6784374999999999
  stderr: 0.008174130305420874
  headline: true
- name: all_fraction_in_central_half.48x64
  value: 0.595625
  stderr: 0.00856804868878167
- name: heavy_fraction_minus_all_fraction_in_central_half.48x64
  value: 0.08281250000000002
  stderr: 0.0068839903338591855
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x64
  value: 0.4200687724434797
  stderr: 1.0
