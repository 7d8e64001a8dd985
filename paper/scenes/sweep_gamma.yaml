# Beyond the paper: the bulk gamma = T_a/T_b against E_b/E_a from 1 to 100,
# from three models side by side (CONVENTIONS.md, "Model 3: stochastic model"): (1) event-driven discs in the
# 48 x 32 box of Fig. 1, pooled over Lz/4 <= z <= 3Lz/4; (2) model 2 and
# (3) model 3 with q_avg matched to the mean collision count q of the discs
# found in the bulk at the snapshots (per replica; see
# src/targets/sweep_gamma.rs).
target: sweep_gamma
seed: 2007103210
# The fixed parameters. energy_ratios is left out: the sweep sets E_b/E_a.
physics:
  eta: 0.93
  mass_a: 1.0
  mass_b: 5.0
  energy_a: 1.0
# A sweep varies one parameter, one point (and one summary row a statistic)
# a value. parameter: energy_ratio (E_b/E_a) | eta | mass_b. Either a
# strictly increasing list,
#   values: [1, 2, 5]
# or a range with both ends included,
#   from: 1
#   to: 100
#   points: 8
#   spacing: log        # log | linear
# A sweep over eta or mass_b takes its single heating case from
# physics.energy_ratios (a one-entry list). The list below is log-spaced
# roughly evenly and keeps the paper's 1, 5 and 25.
sweep:
  parameter: energy_ratio
  values: [1, 2, 5, 10, 25, 50, 100]
system:
  lx: 48.0
  lz: 32.0
  n_per_species: 100
  cell_size: 1.0
wall: gaussian
sample_interval: 1.0
# z-bins of one diameter; the bulk gamma is the mean of gamma(z) over the
# bins of the central half, as in Figs. 1-2.
bins: 32
# Model 2 runs on as many particles as the box (2N = 200), uniform pairs.
model2:
  # H; q_avg = 2C/H. Small H keeps the mean q at model 2's sampling times
  # equal to q_avg (to 1 - H/(4N)); the two runs bracketing the bulk q are
  # interpolated.
  heatings_per_step: 2
# Warm-up: q counts collisions since a disc's last wall hit, and its bulk
# mean is about 50, so it is stationary only after a few times that many
# collisions per disc: 50 left it well short; 100, 300 and 1000 agreed
# within error (at E_b/E_a = 25). The paper profile keeps a margin.
quality:
  quick:
    replicas: 4
    warmup_collisions_per_disc_per_lz2: 0.2
    sample_collisions_per_disc: 300
    model2_warmup_heatings: 3
    sample_model2_heatings: 100
  paper:
    replicas: 16
    warmup_collisions_per_disc_per_lz2: 0.3
    sample_collisions_per_disc: 3000
    model2_warmup_heatings: 5
    sample_model2_heatings: 400
