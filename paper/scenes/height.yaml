# The box-height study the paper leaves open, at the cost of a figure:
# centre gamma in boxes 48 d wide and 16 to 128 d tall at the area fraction
# of Figs. 1-2, each heating case, with elastic controls (paper/CONVENTIONS.md,
# "The box-height study"). The run that decides the question is
# height_long (paper/scenes/height_long.yaml, `make height-long`).
target: height
seed: 2007103205
physics:
  eta: 0.93
  mass_a: 1.0
  mass_b: 5.0
  energy_a: 1.0
  energy_ratios: [1, 5, 25]
boxes:
  lx: 48.0
  heights: [16, 32, 64, 128]
  # 200 discs in 48 x 32, as in Fig. 1: 200 pi / (4 x 48 x 32).
  area_fraction: 0.102265
  cell_size: 1.0
wall: gaussian
profile:
  bins_per_diameter: 1.0
  # About one mean free time of the dilute gas; the snapshots only sample
  # the transverse structure, whose means do not need them independent.
  snapshot_interval: 1.0
  x_bins_per_diameter: 0.5
controls:
  # Pure mixing by collisions: how fast elastic discs forget the walls.
  - name: elastic
    eta: 1.0
    heights: [16, 32, 64]
  # The exact check: elastic discs between flux-weighted walls at one
  # heating energy are in equilibrium, gamma(z) = 1 in every bin.
  - name: elastic_maxwell
    eta: 1.0
    wall: maxwell
    energy_ratios: [1]
    heights: [16, 64]
quality:
  quick:
    replicas: 4
    warmup_collisions_per_disc_per_lz2: 0.05
    sample_collisions_per_disc: 300
  paper:
    replicas: 16
    warmup_collisions_per_disc_per_lz2: 0.1
    sample_collisions_per_disc: 3000
