# The engines against exact results and kinetic theory (CONVENTIONS.md,
# "Independent checks"): equilibrium, energy balance, the Enskog collision
# frequency, Haff's law, and the homogeneous cooling state of the binary
# mixture against the Garzó-Dufty (Maxwellian) temperature ratio and DSMC.
# tests/it/edmd_physics.rs asserts on the quick summary.
target: validation
seed: 2007103210
# The paper's point: masses everywhere; eta and the heating case of the
# energy balance.
physics:
  eta: 0.93
  mass_a: 1.0
  mass_b: 5.0
  energy_a: 1.0
  energy_ratios: [5]
# eta = 1 (not the physics block's), E_a = E_b = energy, flux-weighted
# walls at temperature 2 energy; the run starts at that temperature.
equilibrium:
  system: { lx: 48.0, lz: 32.0, n_per_species: 100, cell_size: 1.0 }
  energy: 1.0
  bins: 8
  sample_interval: 2.0
  velocity_bins: 16
  velocity_range: 4.0
energy_balance:
  system: { lx: 48.0, lz: 32.0, n_per_species: 100, cell_size: 1.0 }
  walls: [gaussian, maxwell]
# Elastic, periodic, the paper's masses.
collision_frequency:
  box: { discs: 1000, area_fraction: 0.1, cell_size: 1.0 }
  temperature: 1.0
  sample_interval: 1.0
# One mass; the box is 38 mean free paths wide, below the ~55 at which the
# shear mode of a gas cooling at eta = 0.98 becomes unstable.
haff:
  box: { discs: 1000, area_fraction: 0.1, cell_size: 1.0 }
  eta: 0.98
  mass: 1.0
  fit: [0.5, 3.0]
  samples: 60
# The mixture in the same box: at eta = 0.98 it stays homogeneous (at
# eta = 0.93 the same box would be above the critical size, about 30 mean
# free paths), and the Maxwellian theory is within 0.3% of DSMC. gamma is
# averaged over the window, after the relaxation from gamma = 1.
cooling:
  box: { discs: 1000, area_fraction: 0.1, cell_size: 1.0 }
  eta: 0.98
  snapshots_per_collision: 4
  window: [12, 32]
# Model 2 with relative-speed pairs and no heating, one step a collision
# per particle: the oracle at cooling.eta, and the paper's eta, where the
# Maxwellian theory is about 1% low.
dsmc:
  eta: [0.98, 0.93]
  n_per_species: 4000
  window: [12, 32]
quality:
  quick:
    replicas: 16
    warmup_collisions_per_disc: 10
    warmup_balance_collisions_per_disc: 80
    sample_equilibrium_collisions_per_disc: 300
    sample_balance_collisions_per_disc: 80
    sample_frequency_collisions_per_disc: 30
    sample_cooling_runs: 4
    sample_dsmc_runs: 1
  paper:
    replicas: 32
    warmup_collisions_per_disc: 20
    warmup_balance_collisions_per_disc: 200
    sample_equilibrium_collisions_per_disc: 4000
    sample_balance_collisions_per_disc: 1000
    sample_frequency_collisions_per_disc: 400
    sample_cooling_runs: 16
    sample_dsmc_runs: 4
