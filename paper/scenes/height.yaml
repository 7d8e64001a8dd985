# The box-height study the paper leaves open: centre and bulk gamma, and the
# heavy discs' share of the central half, in boxes 48 d wide and 16 to 128 d
# tall at the area fraction of Figs. 1-2 (paper/CONVENTIONS.md, "The
# box-height study"). Lz = 256 runs from this scene with one override:
#   repro run height --set 'boxes.heights=[256]'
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
quality:
  quick:
    replicas: 4
    warmup_collisions_per_disc_per_lz2: 0.05
    sample_collisions_per_disc: 300
  paper:
    replicas: 16
    warmup_collisions_per_disc_per_lz2: 0.1
    sample_collisions_per_disc: 3000
