//! Fig. 4: gamma against q_avg from model 2 (symbols) and model 3 (curves),
//! with the large-N closure of model 2 as a reference and a second panel at
//! larger 2N that separates the finite-size drift (CONVENTIONS.md, "Model 2: random-collision model", "Model 3:
//! stochastic model"), and the one-step recursion of model 2 as a thin
//! line ("Model 2 sampling phase and the one-step recursion"). An optional
//! third panel is the heating study: model 2 at one q_avg with several H,
//! the number of particles heated a step, which the paper does not give.
//!
//! **Convention of the symbols: model 2 sampled once a step, right after
//! the step's heatings** (`model2.*`). The paper does not say where in a
//! step it sampled. Its step is "C pairs collide, then H particles are
//! heated", with statistics accrued step by step, so one sample at the end
//! of each step, after the heatings, is the direct reading of its
//! procedure. At 2N = 200 this phase is not neutral: the particles just
//! heated weigh in at the full heating energy, which lowers gamma at large
//! q_avg (by 0.06-0.08 at q_avg = 300, E_b/E_a = 5 and 25). The figure
//! therefore draws the recursion of this very phase beside the symbols,
//! and the statistics give the same runs sampled in every phase
//! (`model2_before_heating.*`, `model2_event_average.*`,
//! `model2_peculiar.*`) and the deviation from the closure split into its
//! parts (`deviation.*`, see `phase_statistics`). For a comparison with
//! model 3 free of the phase, read `model2_event_average.*`: its
//! mean-field value is the closure within 1e-3 at 2N = 200.

mod figure;
mod heating_study;
mod model2;
mod monte_carlo;
mod phase;
mod scene;
mod statistics;

use crate::output::{FigureData, Geometry, Statistic, geometry};
use crate::scene::Quality;
use crate::target::Figure;
use anyhow::{Result, bail};
use model2::Job;
use monte_carlo::MonteCarloJob;
use phase::Phases;
use serde::{Deserialize, Serialize};

use scene::Scene;

/// Fig. 4. A replica index `r` stands for every model-2 run (size, case,
/// point, `r`), every model-3 Monte Carlo run (case, point, `r`) and every
/// run of the heating study (case, H, `r`): shards split the replica
/// index, so each costs the same.
pub(crate) struct Fig4;

/// One replica index's record: the outcomes of its runs, the model-2 runs
/// first, one per (size, case, point) in that nesting order, then one per
/// model-3 Monte Carlo (case, point), then one per heating-study run
/// (case, H). New kinds of run go at the end, so the positions, and the
/// seed paths, of the others do not move.
type Record = Vec<Outcome>;

/// What one run returns.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum Outcome {
    /// A model-2 run's mean energies in each sampling phase.
    Model2(Phases),
    /// A model-3 Monte Carlo run's mean energies `[a, b]`.
    MonteCarlo([f64; 2]),
}

/// The statistic-name tag of heating case `E_b/E_a = r`.
fn ratio_tag(r: f64) -> String {
    format!("ratio_{r}")
}

/// The statistic-name tag of `q_avg = q`.
fn q_tag(q: f64) -> String {
    format!("q_{q}")
}

/// One run of a replica index: a model-2 run (of a curve point or of the
/// heating study), or a model-3 Monte Carlo run.
pub enum Run {
    Model2(Job),
    MonteCarlo(MonteCarloJob),
}

impl Figure for Fig4 {
    const ID: &'static str = "fig4";
    const DESCRIPTION: &'static str =
        "gamma vs q_avg: random-collision model (symbols) and stochastic model (curves)";
    /// Model-2 collisions (and model-3 events) per core-second; `repro bench
    /// model2` measures the real speed.
    const WORK_PER_SECOND: f64 = 5.0e7;
    type Scene = Scene;
    type Job = Run;
    type Outcome = Outcome;

    /// In [`Record`] order.
    fn jobs(scene: &Scene, _: Quality, replica: u64) -> Vec<Run> {
        model2::jobs(scene, replica..replica + 1)
            .into_iter()
            .map(Run::Model2)
            .chain(monte_carlo::jobs(scene, replica).map(Run::MonteCarlo))
            .chain(
                model2::study_jobs(scene, replica)
                    .into_iter()
                    .map(Run::Model2),
            )
            .collect()
    }

    fn work(scene: &Scene, quality: Quality, run: &Run) -> u64 {
        let set = scene.quality.get(quality);
        match run {
            Run::Model2(j) => j.collisions(scene, set),
            Run::MonteCarlo(j) => j.work(scene, set),
        }
    }

    fn run(scene: &Scene, quality: Quality, run: &Run) -> Result<Outcome> {
        let set = scene.quality.get(quality);
        Ok(match run {
            Run::Model2(j) => Outcome::Model2(j.run(scene, set)),
            Run::MonteCarlo(j) => Outcome::MonteCarlo(j.run(scene, set)),
        })
    }

    fn finish(
        scene: &Scene,
        _: Quality,
        records: &[Record],
    ) -> Result<(Vec<Statistic>, FigureData)> {
        Ok(statistics::finish(scene, &split(scene, records)?))
    }

    fn geometry(scene: &Scene) -> Geometry {
        geometry([
            ("n_total", (scene.model2.n_total as f64).into()),
            ("q_avg", scene.model2.q_avg.clone().into()),
            ("energy_ratios", scene.physics.energy_ratios.clone().into()),
        ])
    }
}

/// One replica's record, checked against the scene's layout and split by
/// kind: model 2 in (size, case, point) order, the Monte Carlo runs in
/// (case, point) order, then the heating study in (case, H) order.
struct Replica {
    model2: Vec<Phases>,
    monte_carlo: Vec<[f64; 2]>,
    heatings: Vec<Phases>,
}

fn split(scene: &Scene, records: &[Record]) -> Result<Vec<Replica>> {
    let cases = scene.physics.energy_ratios.len();
    let n_model2 = scene.sizes().len() * cases * scene.model2.q_avg.len();
    let n_mc = cases * scene.model3.monte_carlo_q_avg.len();
    let n_study = cases * scene.study_heatings().len();
    records
        .iter()
        .enumerate()
        .map(|(r, record)| {
            let (mut model2, mut monte_carlo, mut heatings) = (Vec::new(), Vec::new(), Vec::new());
            for (k, o) in record.iter().enumerate() {
                match (*o, k < n_model2, k < n_model2 + n_mc) {
                    (Outcome::Model2(p), true, _) => model2.push(p),
                    (Outcome::MonteCarlo(e), false, true) => monte_carlo.push(e),
                    (Outcome::Model2(p), false, false) => heatings.push(p),
                    _ => bail!(
                        "fig4 record {r}: outcome {k} is not of the kind the scene puts there"
                    ),
                }
            }
            if model2.len() != n_model2 || monte_carlo.len() != n_mc || heatings.len() != n_study {
                bail!(
                    "fig4 record {r}: {} outcomes, the scene gives {}",
                    record.len(),
                    n_model2 + n_mc + n_study
                );
            }
            Ok(Replica {
                model2,
                monte_carlo,
                heatings,
            })
        })
        .collect()
}
