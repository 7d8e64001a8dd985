//! The model-2 runs of a replica index: the curve points at both system
//! sizes and the heating study's H values, their models, seed paths and
//! run lengths.

use super::phase::Phases;
use super::scene::{Fig4RunLengths, Scene};
use crate::models::random_collision::RandomCollisionModel;
use crate::seeds;
use std::ops::Range;

/// One model-2 replica to run.
#[derive(Clone, Copy)]
pub struct Job {
    at: Model2Point,
    case: usize,
    replica: u64,
}

/// Which model-2 run of a heating case a [`Job`] is.
#[derive(Clone, Copy)]
enum Model2Point {
    /// Point `point` of `model2.q_avg` at size `size` (0: `n_total`, 1:
    /// `n_total_large`), with `model2.heatings_per_step`.
    Curve { size: usize, point: usize },
    /// Entry `k` of `model2.heating_study.heatings_per_step`, at the
    /// study's `q_avg` and 2N = `model2.n_total`.
    Heatings { k: usize },
}

impl Job {
    pub(super) fn model(&self, scene: &Scene) -> RandomCollisionModel {
        let ratio = scene.physics.energy_ratios[self.case];
        match self.at {
            Model2Point::Curve { size, point } => {
                scene.model2(ratio, scene.sizes()[size], scene.model2.q_avg[point])
            }
            Model2Point::Heatings { k } => {
                let study = scene
                    .model2
                    .heating_study
                    .as_ref()
                    .expect("a heating study");
                scene.model2_heated(
                    ratio,
                    scene.model2.n_total,
                    study.q_avg,
                    study.heatings_per_step[k],
                )
            }
        }
    }

    /// The job's seed coordinates. A curve point's path is `[0, size,
    /// case, point, replica]`; a heating-study run's is `[2, H, case,
    /// replica]`, keyed by the value of `H` so that editing the list leaves
    /// the other runs' streams alone (`[1, ...]` are the Monte Carlo runs).
    pub(super) fn seed_path(&self, scene: &Scene) -> Vec<u64> {
        match self.at {
            Model2Point::Curve { size, point } => {
                vec![0, size as u64, self.case as u64, point as u64, self.replica]
            }
            Model2Point::Heatings { k } => {
                vec![2, scene.study_heatings()[k], self.case as u64, self.replica]
            }
        }
    }

    pub(super) fn steps(&self, scene: &Scene, s: &Fig4RunLengths) -> (u64, u64) {
        let m = self.model(scene);
        let events = s
            .sample_heating_events
            .max(s.sample_collisions / (m.q_avg() / 2.0));
        let per_particle = events / (2 * m.n_per_species) as f64;
        (m.steps_for(s.warmup_heatings), m.steps_for(per_particle))
    }

    /// The run's mean energies in each sampling phase.
    pub(super) fn run(&self, scene: &Scene, set: &Fig4RunLengths) -> Phases {
        let (warm, samples) = self.steps(scene, set);
        let mut rng = seeds::rng(scene.seed, &self.seed_path(scene));
        self.model(scene).run(warm, samples, &mut rng).into()
    }

    pub(super) fn collisions(&self, scene: &Scene, s: &Fig4RunLengths) -> u64 {
        let (w, n) = self.steps(scene, s);
        (w + n) * self.model(scene).collisions_per_step
    }
}

/// The model-2 curve runs of the replicas in `replicas`, replica by replica.
pub(super) fn jobs(scene: &Scene, replicas: Range<u64>) -> Vec<Job> {
    let mut jobs = Vec::new();
    for replica in replicas {
        for size in 0..2 {
            for case in 0..scene.physics.energy_ratios.len() {
                for point in 0..scene.model2.q_avg.len() {
                    jobs.push(Job {
                        at: Model2Point::Curve { size, point },
                        case,
                        replica,
                    });
                }
            }
        }
    }
    jobs
}

/// The heating-study runs of replica `replica`, in (case, H) order.
pub(super) fn study_jobs(scene: &Scene, replica: u64) -> Vec<Job> {
    let n_h = scene.study_heatings().len();
    (0..scene.physics.energy_ratios.len())
        .flat_map(|case| {
            (0..n_h).map(move |k| Job {
                at: Model2Point::Heatings { k },
                case,
                replica,
            })
        })
        .collect()
}
