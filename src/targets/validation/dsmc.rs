//! Part 6, the cooling state by DSMC. Model 2 with pairs weighted by their
//! relative speed and no heating solves the homogeneous Boltzmann equation
//! of the mixture (equal sizes: the Enskog factor cancels from `gamma`).
//! At `cooling.eta` it is part 5's oracle, free of the Maxwellian
//! approximation; at the paper's 0.93 it measures that approximation's
//! error (about +1% in `gamma`, against +0.2% at 0.98).

use super::plot::point;
use super::{Scene, relative};
use crate::models::Mixture;
use crate::models::random_collision::{PairSelection, RandomCollisionModel};
use crate::output::{Point, Statistic};
use crate::scene::keys::validation as keys;
use crate::scene::{FieldError, check};
use crate::seeds;
use crate::stats::{Estimate, RatioOfReplicaMeans};
use anyhow::Result;
use serde::{Deserialize, Serialize};

/// A model-2 collision with relative-speed pairs (its rejection loop
/// included, in a cooling gas) costs about this fraction of an
/// event-driven one (for the work count of `repro list` and progress only).
const DSMC_WORK_PER_COLLISION: f64 = 0.3;

/// Model 2, relative-speed pairs, no heating, at each `eta`; the one equal
/// to `cooling.eta` is the event-driven run's oracle.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct DsmcPart {
    pub(super) eta: Vec<f64>,
    pub(super) n_per_species: usize,
    /// The window `[start, end]`, in collisions per particle.
    pub(super) window: [u64; 2],
}

impl DsmcPart {
    /// `cooling_eta` must be one of the cases.
    pub(super) fn validate(&self, cooling_eta: f64) -> Result<(), FieldError> {
        for (k, &e) in self.eta.iter().enumerate() {
            keys::ETA.check_at(&format!("dsmc.eta[{k}]"), e)?;
        }
        check(
            "dsmc.eta",
            format!("{:?}", self.eta),
            self.eta.contains(&cooling_eta),
            "values in (0, 1), one of them cooling.eta",
        )?;
        keys::DSMC_N_PER_SPECIES.check(self.n_per_species)?;
        check(
            "dsmc.window",
            format!("{:?}", self.window),
            self.window[0] < self.window[1],
            "[start, end] with start < end",
        )
    }

    /// One run's collisions, scaled to event-driven ones.
    pub(super) fn work(&self) -> u64 {
        let collisions = self.window[1] * self.n_per_species as u64;
        (collisions as f64 * DSMC_WORK_PER_COLLISION).ceil() as u64
    }
}

/// The species' mean energies averaged over the window's steps.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct DsmcRun {
    pub(super) mean_energy: [f64; 2],
}

fn model(scene: &Scene, eta: f64) -> RandomCollisionModel {
    let d = &scene.dsmc;
    RandomCollisionModel {
        mixture: Mixture {
            eta,
            mass: scene.mass(),
            // The initial draws: both species at mean energy 1.
            energy: [1.0, 1.0],
        },
        n_per_species: d.n_per_species,
        // One collision per particle a step: 2C/2N = 1.
        collisions_per_step: d.n_per_species as u64,
        // No heating: the homogeneous cooling state. `run` copes with
        // H = 0; `q_avg` and `steps_for` divide by H and are not called.
        heatings_per_step: 0,
        selection: PairSelection::RelativeSpeed,
    }
}

/// The run at `dsmc.eta[case]`.
pub(super) fn run(scene: &Scene, case: usize, path: &[u64]) -> DsmcRun {
    let [w0, w1] = scene.dsmc.window;
    let m = model(scene, scene.dsmc.eta[case]);
    let out = m.run(w0, w1 - w0, &mut seeds::rng(scene.seed, path));
    DsmcRun {
        mean_energy: out.mean_energy,
    }
}

/// Each case's gamma against Garzó-Dufty, from `sums` (`[case][replica]`,
/// the sum of the replica's runs' mean energies): the energy-weighted mean
/// over the window's steps (model 2's sample), the same gamma where gamma
/// has settled. Returns the points of gamma against eta and the oracle,
/// the case at `cooling.eta`.
pub(super) fn statistics(
    scene: &Scene,
    sums: &[Vec<[f64; 2]>],
    stats: &mut Vec<Statistic>,
) -> Result<(Vec<Point>, Estimate)> {
    let mut oracle = None;
    let mut points = Vec::new();
    for (k, &eta) in scene.dsmc.eta.iter().enumerate() {
        let g = RatioOfReplicaMeans::gamma(sums[k].iter().copied());
        let gd = scene.garzo_dufty(eta)?;
        let tag = format!("dsmc.eta_{eta}");
        stats.push(Statistic::new(
            format!("{tag}.gamma_garzo_dufty"),
            Estimate::exact(gd),
        ));
        stats.push(Statistic::new(format!("{tag}.gamma"), g));
        stats.push(Statistic::new(format!("{tag}.gamma_ratio"), relative(g, gd)).headline());
        if eta == scene.cooling.eta {
            oracle = Some(g);
        }
        points.push(point(eta, g));
    }
    let oracle = oracle.expect("validated: dsmc.eta holds cooling.eta");
    Ok((points, oracle))
}
