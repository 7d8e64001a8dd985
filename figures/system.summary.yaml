target: system
quality: paper
seed: 2007103204
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+303a1bf719bb-dirty.src-192ba05c347a7069
replicas: 16
statistics:
- name: heavy_share_in_central_half.48x32
  value: 0.53375
  stderr: 0.01087332362558324
  headline: true
- name: heavy_share_in_central_half.48x64
  value: 0.681875
  stderr: 0.008574125319821255
  headline: true
