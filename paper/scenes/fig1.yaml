# Fig. 1 of Wang & Menon: gamma(z) = T_a/T_b and n_a(z)/n_b(z) across a
# 48 x 32 box of 200 discs between thermal walls, event-driven (paper/CONVENTIONS.md,
# model 1).
target: fig1
seed: 2007103201
physics:
  eta: 0.93
  mass_a: 1.0
  mass_b: 5.0
  energy_a: 1.0
  energy_ratios: [1, 5, 25]
system:
  lx: 48.0
  lz: 32.0
  n_per_species: 100
  cell_size: 1.0
# The paper's gaussian wall first; the flux-weighted maxwell wall as a variant.
walls: [gaussian, maxwell]
# Sampling: exact time averages between events (every disc's straight
# flights integrated bin by bin), not the paper's snapshots. `repro bench
# sampling` (paper/ENGINEERING.md, "Sampling strategy"; 128 replicas of the
# 48 x 32 box, E_b/E_a = 5 and 25) found that they reach a given error in the
# gamma(z) bins with 0.6-0.8 times the CPU time of snapshots every time unit
# and as fast as every 0.25, with no loss for the bulk gamma: its
# autocorrelation time (1.4-2.9 time units) caps what shorter intervals add.
# For snapshots instead: `sampling: snapshots` with `sample_interval: <time>`.
profile:
  bins: 32
  sampling: time_average
quality:
  quick:
    replicas: 4
    warmup_collisions_per_disc_per_lz2: 0.05
    sample_collisions_per_disc: 300
  paper:
    replicas: 16
    warmup_collisions_per_disc_per_lz2: 0.1
    sample_collisions_per_disc: 3000
