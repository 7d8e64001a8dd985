# Fig. 3 of Wang & Menon: gamma against q, the number of collisions a disc
# has had since it last touched a wall, in the 48 x 32 box; dotted: only
# flights that go from one wall to the other (a sample counts once the
# disc's next wall hit is at the opposite wall). Panel (b): the paper's
# inset, P(l) of the distance from the last wall for ranges of q.
target: fig3
seed: 2007103203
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
wall: gaussian
q:
  q_max: 60
  plateau: [20, 40]
  # windows [0, 2), [2, 5), ... compared with the plateau to find its onset
  onset_windows: [0, 2, 5, 10, 15, 20]
  p_l_q_bounds: [0, 3, 10, 20, 40, 100000]
  l_bin: 0.5
  l_ratio: 5
sample_interval: 1.0
quality:
  quick:
    replicas: 4
    warmup_collisions_per_disc_per_lz2: 0.05
    sample_collisions_per_disc: 300
  paper:
    replicas: 16
    warmup_collisions_per_disc_per_lz2: 0.1
    sample_collisions_per_disc: 3000
