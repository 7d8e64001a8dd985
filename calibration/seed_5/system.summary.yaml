target: system
quality: paper
seed: 13525438965332527556
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/system.yaml
overrides:
- seed=13525438965332527556
statistics:
- name: heavy_fraction_in_central_half.48x32
  value: 0.5556249999999999
  stderr: 0.0143169116199456
  headline: true
- name: all_fraction_in_central_half.48x32
  value: 0.49124999999999996
  stderr: 0.008891709621889374
- name: heavy_fraction_minus_all_fraction_in_central_half.48x32
  value: 0.06437499999999999
  stderr: 0.01112312718318609
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x32
  value: 1.0870722646905624
  stderr: 1.0
- name: heavy_fraction_in_central_half.48x64
  value: 0.6996875
  stderr: 0.008247079659895774
  headline: true
- name: all_fraction_in_central_half.48x64
  value: 0.613125
  stderr: 0.008831465997594434
- name: heavy_fraction_minus_all_fraction_in_central_half.48x64
  value: 0.08656249999999999
  stderr: 0.005158301359620883
  headline: true
- name: stationarity_z.heavy_fraction_in_central_half.48x64
  value: 1.2819021075633252
  stderr: 1.0
