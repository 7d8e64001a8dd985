# Fig. 2 of Wang & Menon: the profiles of Fig. 1 in a box twice as high,
# 48 x 64 with 400 discs (same area fraction), event-driven (PHYSICS.md,
# model 1). Snapshots at fixed time intervals, as the paper samples.
target: fig2
seed: 2007103202
physics:
  eta: 0.93
  mass_a: 1.0
  mass_b: 5.0
  energy_a: 1.0
  energy_ratios: [1, 5, 25]
system:
  lx: 48.0
  lz: 64.0
  n_per_species: 200
  cell_size: 1.0
# The paper's gaussian wall first; the flux-weighted maxwell wall as a variant.
walls: [gaussian, maxwell]
profile:
  bins: 64
  sampling: snapshots
  sample_interval: 1.0
quality:
  quick:
    replicas: 4
    warmup_collisions_per_disc: 50
    sample_collisions_per_disc: 300
  paper:
    replicas: 16
    warmup_collisions_per_disc: 100
    sample_collisions_per_disc: 3000
