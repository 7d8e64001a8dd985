# A picture of the system: one steady-state configuration of each box of
# Figs. 1 and 2, drawn to scale, for E_b/E_a = 25, where the heavy discs
# gather most visibly in the middle.
target: system
seed: 2007103204
physics:
  eta: 0.93
  mass_a: 1.0
  mass_b: 5.0
  energy_a: 1.0
  energy_ratios: [25]
wall: gaussian
boxes:
  - { lx: 48.0, lz: 32.0, n_per_species: 100, cell_size: 1.0 }
  - { lx: 48.0, lz: 64.0, n_per_species: 200, cell_size: 1.0 }
# The picture is the configuration after warm-up + sample collisions.
quality:
  quick:
    replicas: 4
    warmup_collisions_per_disc_per_lz2: 0.05
    sample_collisions_per_disc: 50
  paper:
    replicas: 16
    warmup_collisions_per_disc_per_lz2: 0.2
    sample_collisions_per_disc: 100
