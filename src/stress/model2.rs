//! Model 2 under stress: the random-collision model at q_avg up to 1e4
//! (2N = 200, the paper's size), where the energies between heatings fall
//! by orders of magnitude and the running energy sums see long runs of
//! collisions.
//!
//! Checks: every replica's species energies finite and positive, and gamma
//! within its physical bracket (within K standard errors). Three limits
//! bound it: the large-N closure gamma at this q_avg (CONVENTIONS.md, "Model 2: random-collision model");
//! m_a/m_b, the undissipated centre-of-mass energy that 2N = 200 keeps at
//! large q_avg; and the heating ratio E_a/E_b, which wins as q_avg grows
//! past 2N: the energy of all but the freshly heated particles then decays
//! between heatings (50 collisions a particle between two heatings at
//! q_avg = 1e4), and the samples, taken just after a step's heatings, are
//! dominated by those particles. The rate is collisions plus heatings per
//! core-second.

use super::{Outcome, Row, SEED};
use crate::models::Mixture;
use crate::models::random_collision::{PairSelection, RandomCollisionModel};
use crate::models::stochastic::{PartnerRule, StochasticModel};
use crate::paper;
use crate::seeds;
use crate::stats::RatioOfReplicaMeans;
use std::time::Instant;

/// q_avg of the cases (C = q_avg collisions and H = 2 heatings a step).
pub(crate) const Q_AVG: [u64; 5] = [1, 10, 100, 1_000, 10_000];
/// Production heatings a particle in `repro stress`.
pub(crate) const FULL_HEATINGS_PER_PARTICLE: f64 = 20.0;
/// Production heatings a particle in `cargo test`.
pub(crate) const FAST_HEATINGS_PER_PARTICLE: f64 = 5.0;
/// Warm-up heatings a particle (memory of the start is lost after one).
const WARMUP_HEATINGS_PER_PARTICLE: f64 = 2.0;
/// Independent replicas a case.
pub const REPLICAS: u64 = 8;
/// Standard errors allowed outside the bracket.
const K: f64 = 4.0;
/// Particles a species: the paper's.
const N_PER_SPECIES: usize = paper::N_PER_SPECIES;

/// The mixture: the paper's, at the matrix's middle heating ratio.
fn mixture() -> Mixture {
    paper::mixture(25.0)
}

/// One model-2 case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Case {
    /// q_avg = 2C/H.
    pub q_avg: u64,
    /// Production length, in heatings a particle.
    pub heatings_per_particle: f64,
}

/// Every q_avg of `Q_AVG` at the given length.
pub fn cases(heatings_per_particle: f64) -> Vec<Case> {
    Q_AVG
        .iter()
        .map(|&q_avg| Case {
            q_avg,
            heatings_per_particle,
        })
        .collect()
}

/// Runs `case`: [`REPLICAS`] replicas, then the checks.
pub fn run_case(case: &Case) -> Row {
    let model = RandomCollisionModel {
        mixture: mixture(),
        n_per_species: N_PER_SPECIES,
        collisions_per_step: case.q_avg,
        heatings_per_step: 2,
        selection: PairSelection::Uniform,
    };
    let warmup = model.steps_for(WARMUP_HEATINGS_PER_PARTICLE);
    let steps = model.steps_for(case.heatings_per_particle);
    let mut gamma = RatioOfReplicaMeans::new();
    let (mut seconds, mut collisions, mut events) = (0.0, 0, 0);
    let mut bad = None;
    for rep in 0..REPLICAS {
        let mut rng = seeds::rng(SEED, &[2, case.q_avg, rep]);
        let start = Instant::now();
        let out = model.run(warmup, steps, &mut rng);
        seconds += start.elapsed().as_secs_f64();
        collisions += out.collisions;
        events += out.collisions + (warmup + steps) * model.heatings_per_step;
        let e = out.mean_energy;
        if bad.is_none() && !e.iter().all(|x| x.is_finite() && *x > 0.0) {
            bad = Some(format!("replica {rep}: species energies {e:?}"));
        }
        gamma.push(e[0], e[1]);
    }
    let g = gamma.estimate();
    let closure = StochasticModel::new(&mixture(), PartnerRule::Half)
        .gamma(2.0 / 3.0 * case.q_avg as f64, mixture().energy);
    let limits = [
        mixture().energy[0] / mixture().energy[1],
        mixture().mass[0] / mixture().mass[1],
        closure,
    ];
    let lo = limits.iter().copied().fold(f64::INFINITY, f64::min) - K * g.stderr;
    let hi = limits.iter().copied().fold(f64::NEG_INFINITY, f64::max) + K * g.stderr;
    let outcome = match bad {
        Some(m) => Outcome::Fail(m),
        None if !(g.value.is_finite() && g.stderr.is_finite()) => {
            Outcome::Fail(format!("gamma {} ± {}", g.value, g.stderr))
        }
        None if !(lo..=hi).contains(&g.value) => Outcome::Fail(format!(
            "gamma {:.4} ± {:.4} outside [{lo:.4}, {hi:.4}]",
            g.value, g.stderr
        )),
        None => Outcome::Pass,
    };
    Row {
        case: format!("model2 2N=200 Eb/Ea=25 q_avg={}", case.q_avg),
        outcome,
        detail: format!(
            "gamma {:.4} ± {:.4} in [{lo:.4}, {hi:.4}] (closure {closure:.4}), {REPLICAS} replicas",
            g.value, g.stderr
        ),
        events,
        collisions,
        seconds,
    }
}
