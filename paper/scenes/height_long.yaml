# The height study run to decide whether the boundary is forgotten
# (paper/CONVENTIONS.md, "The box-height study"): heights 16 to 256 at the
# area fraction of Figs. 1-2 (1600 discs at 256), with the controls of
# the same family. `make height-long` runs it in shards and merges them.
# Lz = 512 runs from this scene with two overrides (its cost is in
# paper/ENGINEERING.md, "The cost of taller boxes"):
#   repro run height_long --set 'boxes.heights=[512]' --set 'controls=[]'
target: height_long
seed: 2007103206
physics:
  eta: 0.93
  mass_a: 1.0
  mass_b: 5.0
  energy_a: 1.0
  energy_ratios: [1, 5, 25]
boxes:
  lx: 48.0
  heights: [16, 32, 64, 128, 256]
  area_fraction: 0.102265
  cell_size: 1.0
wall: gaussian
profile:
  bins_per_diameter: 1.0
  snapshot_interval: 1.0
  x_bins_per_diameter: 0.5
# The controls run the two extreme heating cases, all the spread needs.
controls:
  - name: elastic
    eta: 1.0
    heights: [16, 32, 64, 128]
    energy_ratios: [1, 25]
  - name: elastic_maxwell
    eta: 1.0
    wall: maxwell
    energy_ratios: [1]
    heights: [32, 128]
  # Does the transverse size, and with it the band's structure, move
  # centre gamma?
  - name: lx_24
    lx: 24.0
    heights: [128]
    energy_ratios: [1, 25]
  - name: lx_96
    lx: 96.0
    heights: [128]
    energy_ratios: [1, 25]
  # The wall form: flux-weighted walls at two heights.
  - name: maxwell
    wall: maxwell
    heights: [32, 128]
    energy_ratios: [1, 25]
# A point whose first run failed its stationarity check is rerun with a
# longer warm-up, not reported (paper/CONVENTIONS.md, "The box-height
# study"): between the flux-weighted walls at Lz = 32 the band's peak area
# fraction still drifted after 0.5 Lz^2 (z = 3.11 at E_b/E_a = 1), so both
# cases there warm up four times as long. `make height-long` computes only
# these jobs when the other parts are kept (`repro merge --rerun-changed`).
reruns:
  - study: maxwell
    height: 32
    warmup_factor: 4
quality:
  quick:
    replicas: 3
    warmup_collisions_per_disc_per_lz2: 0.02
    sample_collisions_per_disc: 100
  # 216 replicas: the 2 core-hours a case the study allows at Lz = 256
  # (216 x 33.5 core-seconds a job there); one count for every point, so
  # the set grows by whole replicas (paper/ENGINEERING.md, "The cost of
  # taller boxes"). A warm-up of 0.5 Lz^2 because at Lz = 256
  # the cluster of 0.1 Lz^2 was still forming (paper/ENGINEERING.md, "The
  # cost of taller boxes").
  paper:
    replicas: 216
    warmup_collisions_per_disc_per_lz2: 0.5
    sample_collisions_per_disc: 12000
