target: system
quality: paper
seed: 2007103204
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+9ca854510f33
statistics:
- name: heavy_share_in_central_half.48x32
  value: 0.5349999999999999
  stderr: 0.012247448713915888
  headline: true
- name: heavy_share_in_central_half.48x64
  value: 0.6825000000000001
  stderr: 0.009151502608861559
  headline: true
