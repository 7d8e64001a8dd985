//! The model-3 Monte Carlo runs: model 3 simulated at the points of
//! `model3.monte_carlo_q_avg`, beside its closed-form curves.

use super::scene::{Fig4RunLengths, Scene};
use crate::seeds;

/// Model-3 Monte Carlo warm-up: the slowest relaxation takes about
/// `1/f = 1 + q_avg` sweeps; twenty of those are discarded.
fn mc_warmup_sweeps(q: f64) -> u64 {
    (20.0 * (1.0 + q)).ceil() as u64
}

/// One Monte Carlo run: heating case `case` at point `point` of
/// `model3.monte_carlo_q_avg`, replica `replica`, at 2N = `model2.n_total`.
#[derive(Clone, Copy)]
pub struct MonteCarloJob {
    case: usize,
    point: usize,
    replica: u64,
}

/// The Monte Carlo runs of replica `replica`, in (case, point) order.
pub(super) fn jobs(scene: &Scene, replica: u64) -> impl Iterator<Item = MonteCarloJob> {
    let points = scene.model3.monte_carlo_q_avg.len();
    (0..scene.physics.energy_ratios.len()).flat_map(move |case| {
        (0..points).map(move |point| MonteCarloJob {
            case,
            point,
            replica,
        })
    })
}

impl MonteCarloJob {
    /// Model-3 events: warm-up and sampled sweeps of all 2N particles.
    pub(super) fn work(&self, scene: &Scene, set: &Fig4RunLengths) -> u64 {
        let q = scene.model3.monte_carlo_q_avg[self.point];
        (mc_warmup_sweeps(q) + set.monte_carlo_sweeps) * scene.model2.n_total
    }

    /// The run's mean energies `[a, b]`; its seed path is `[1, case,
    /// point, replica]`.
    pub(super) fn run(&self, scene: &Scene, set: &Fig4RunLengths) -> [f64; 2] {
        let n_mc = scene.model2.n_total;
        let ratio = scene.physics.energy_ratios[self.case];
        let q = scene.model3.monte_carlo_q_avg[self.point];
        let model = scene.model3(ratio, n_mc);
        let path = [1, self.case as u64, self.point as u64, self.replica];
        let mut rng = seeds::rng(scene.seed, &path);
        model.monte_carlo(
            (n_mc / 2) as usize,
            q,
            scene.physics.mixture(ratio).energy,
            mc_warmup_sweeps(q),
            set.monte_carlo_sweeps,
            &mut rng,
        )
    }
}
