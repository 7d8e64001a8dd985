target: system
quality: paper
seed: 2007103204
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+a1293d0dccc4.src-16a8adc5fa43871e
replicas: 16
statistics:
- name: heavy_share_in_central_half.48x32
  value: 0.52375
  stderr: 0.012808688457449499
  headline: true
- name: stationarity_z.heavy_share_in_central_half.48x32
  value: -1.567206503514387
  stderr: 1.0
- name: heavy_share_in_central_half.48x64
  value: 0.6875
  stderr: 0.007416198487095658
  headline: true
- name: stationarity_z.heavy_share_in_central_half.48x64
  value: 1.1739191864117067
  stderr: 1.0
