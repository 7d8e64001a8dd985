# Fig. 4 of Wang & Menon: gamma = T_a/T_b against q_avg = 2C/H.
# Symbols: model 2 (random collisions without space); curves: model 3
# (stochastic model, closed form). Conventions: paper/CONVENTIONS.md.
target: fig4
seed: 20071023
physics:
  eta: 0.93
  mass_a: 1.0
  mass_b: 5.0
  energy_a: 1.0
  energy_ratios: [1, 5, 25]
model2:
  # 2N of the paper, and a larger system that shows the finite-size drift.
  n_total: 200
  n_total_large: 2000
  # H; C = q_avg * H / 2 must be whole.
  heatings_per_step: 2
  # uniform (the paper's) or relative_speed (|g|-weighted, a labelled variant)
  pair_selection: uniform
  q_avg: [1, 2, 3, 5, 10, 20, 30, 50, 100, 200, 300]
  # The paper does not give H: model 2 at 2N = n_total and this q_avg with
  # each H listed (C = q_avg * H / 2 must be whole), every heating case.
  heating_study:
    q_avg: 100
    heatings_per_step: [1, 2, 10]
model3:
  # other_particles: partner from the other 2N-1 (p = N/(2N-1)); half: p = 1/2
  partner: other_particles
  curve_points: 160
  # Monte Carlo check of the closed form at these q_avg (2N = model2.n_total)
  monte_carlo_q_avg: [1, 10, 100]
# Run lengths: warm-up in heatings per particle; samples in heating events in
# all (so both system sizes get about the same error per collision), raised
# where needed to sample at least `sample_collisions` collisions a replica.
quality:
  quick:
    replicas: 4
    warmup_heatings: 2
    sample_heating_events: 4000
    sample_collisions: 50000
    monte_carlo_sweeps: 2000
  paper:
    replicas: 16
    warmup_heatings: 3
    sample_heating_events: 20000
    sample_collisions: 500000
    monte_carlo_sweeps: 4000
