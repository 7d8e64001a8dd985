//! The `validation` target: the engines held to exact results and to kinetic
//! theory (CONVENTIONS.md, "Independent checks"), every estimate with a
//! standard error from independent replicas, so that the tests assert on
//! this summary (`tests/it/edmd_physics.rs`) and the report can show it.
//!
//! Six parts, a module each, each with its scene part, its run and its
//! statistics; a replica index stands for one job of each (several for
//! parts 5 and 6, pooled into one replica value):
//!
//! 1. `equilibrium`: elastic discs between flux-weighted walls.
//! 2. `energy_balance`: wall input against collision loss.
//! 3. `collision_frequency`: the Enskog rate in a periodic box.
//! 4. `haff`: Haff's law of one species.
//! 5. `cooling`: the homogeneous cooling state of the mixture against
//!    Garzó-Dufty and part 6.
//! 6. `dsmc`: the same state by model 2.
//!
//! This module holds the scene, the jobs, their seed paths and the
//! assembly of the statistics and the figure. Invariant: a job's stream is
//! keyed by its part's index (and the wall's, case's, run's) and the
//! replica (`Job::path`), and the statistics come in the parts' order, so
//! both are fixed by the golden outputs.

mod collision_frequency;
mod cooling;
mod dsmc;
mod energy_balance;
mod equilibrium;
mod haff;
mod periodic_box;
mod plot;

use crate::models::kinetic_theory as theory;
use crate::output::{FigureData, Statistic};
use crate::scene::event_driven::NOMINAL_COLLISIONS_PER_SECOND;
use crate::scene::keys::quality;
use crate::scene::{ByQuality, FieldError, Physics, Quality, Validate, check};
use crate::stats::Estimate;
use crate::stats::tolerance::normal_score;
use crate::target::{Figure, scene_file};
use anyhow::{Result, bail};
use collision_frequency::{FrequencyPart, FrequencyRun};
use cooling::{CoolingPart, CoolingRun};
use dsmc::{DsmcPart, DsmcRun};
use energy_balance::{BalancePart, BalanceRun};
use equilibrium::{EquilibriumPart, EquilibriumRun};
use haff::{HaffPart, HaffRun};
use serde::{Deserialize, Serialize};

/// The `validation` target.
pub(crate) struct Validation;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Scene {
    target: String,
    seed: u64,
    /// The paper's point: restitution and masses of the energy balance, the
    /// cooling state and the DSMC; one heating case for the energy balance.
    physics: Physics,
    equilibrium: EquilibriumPart,
    energy_balance: BalancePart,
    collision_frequency: FrequencyPart,
    haff: HaffPart,
    cooling: CoolingPart,
    dsmc: DsmcPart,
    quality: ByQuality<Lengths>,
}

/// Run lengths of a quality. The cooling parts are fixed by their windows;
/// the steady-state parts sample for as long as the quality asks.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Lengths {
    replicas: u64,
    /// Warm-up of parts 1 and 3, in collisions per disc (both start at
    /// their steady state's temperature).
    warmup_collisions_per_disc: u64,
    /// Warm-up of part 2 from the heating Gaussians, in collisions per disc:
    /// long enough for the total energy to settle, else the window sees
    /// the walls' input fall short of the loss.
    warmup_balance_collisions_per_disc: u64,
    /// Sampled collisions per disc of part 1.
    sample_equilibrium_collisions_per_disc: u64,
    /// Sampled collisions per disc of part 2, each wall form.
    sample_balance_collisions_per_disc: u64,
    /// Sampled collisions per disc of part 3.
    sample_frequency_collisions_per_disc: u64,
    /// Independent boxes of part 5 per replica index (pooled: one replica
    /// value).
    sample_cooling_runs: u64,
    /// Independent runs of part 6 per replica index and `eta` (pooled).
    sample_dsmc_runs: u64,
}

impl Validate for Scene {
    fn validate(&self) -> Result<(), FieldError> {
        self.physics.validate("physics")?;
        check(
            "physics.energy_ratios",
            format!("{:?}", self.physics.energy_ratios),
            self.physics.energy_ratios.len() == 1,
            "a list of exactly one value (the energy balance's heating case)",
        )?;
        self.equilibrium.validate(&self.physics)?;
        self.energy_balance.validate(&self.physics)?;
        self.collision_frequency.validate()?;
        self.haff.validate()?;
        self.cooling.validate()?;
        self.dsmc.validate(self.cooling.eta)?;
        self.quality.validate(|at, q| {
            quality::REPLICAS.check_at(&format!("{at}.replicas"), q.replicas)?;
            for (name, v) in [
                (
                    "sample_equilibrium_collisions_per_disc",
                    q.sample_equilibrium_collisions_per_disc,
                ),
                (
                    "sample_balance_collisions_per_disc",
                    q.sample_balance_collisions_per_disc,
                ),
                (
                    "sample_frequency_collisions_per_disc",
                    q.sample_frequency_collisions_per_disc,
                ),
                ("sample_cooling_runs", q.sample_cooling_runs),
                ("sample_dsmc_runs", q.sample_dsmc_runs),
            ] {
                quality::SAMPLE.check_at(&format!("{at}.{name}"), v)?;
            }
            Ok(())
        })
    }
}

scene_file!(Scene);

impl Scene {
    fn mass(&self) -> [f64; 2] {
        [self.physics.mass_a, self.physics.mass_b]
    }

    /// The Garzó-Dufty gamma of the cooling box's mixture at `eta` (the
    /// reference of parts 5 and 6).
    fn garzo_dufty(&self, eta: f64) -> Result<f64> {
        let mix = self.cooling.periodic.mixture(self.mass(), eta);
        theory::hcs_gamma(&mix)
            .ok_or_else(|| anyhow::anyhow!("no root of zeta_a = zeta_b for {mix:?}"))
    }
}

/// Which part a job runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Part {
    Equilibrium,
    /// Index into `energy_balance.walls`.
    EnergyBalance(usize),
    CollisionFrequency,
    Haff,
    /// Run `k` of the replica's `sample_cooling_runs`.
    Cooling(usize),
    /// Index into `dsmc.eta`, and run `k` of the replica's
    /// `sample_dsmc_runs`.
    Dsmc(usize, usize),
}

/// One run: a part, replica `replica`.
pub struct Job {
    part: Part,
    replica: u64,
}

impl Job {
    /// The seed path: the part's index (and the wall's), then the replica.
    fn path(&self) -> Vec<u64> {
        match self.part {
            Part::Equilibrium => vec![0, self.replica],
            Part::EnergyBalance(w) => vec![1, w as u64, self.replica],
            Part::CollisionFrequency => vec![2, self.replica],
            Part::Haff => vec![3, self.replica],
            Part::Cooling(k) => vec![4, k as u64, self.replica],
            Part::Dsmc(e, k) => vec![5, e as u64, k as u64, self.replica],
        }
    }
}

/// What one job returns.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub(crate) enum Outcome {
    Equilibrium(EquilibriumRun),
    EnergyBalance(BalanceRun),
    CollisionFrequency(FrequencyRun),
    Haff(HaffRun),
    Cooling(CoolingRun),
    Dsmc(DsmcRun),
}

/// Pair collisions of `n` discs for `per_disc` collisions per disc.
fn pair_collisions(per_disc: u64, n: usize) -> u64 {
    (per_disc * n as u64).div_ceil(2)
}

impl Figure for Validation {
    const ID: &'static str = "validation";
    const DESCRIPTION: &'static str = "the engines against equilibrium, energy balance, Enskog, Haff \
         and the Garzó-Dufty cooling state (event-driven and DSMC)";
    const WORK_PER_SECOND: f64 = NOMINAL_COLLISIONS_PER_SECOND;
    type Scene = Scene;
    type Job = Job;
    type Outcome = Outcome;

    fn jobs(scene: &Scene, quality: Quality, replica: u64) -> Vec<Job> {
        let q = scene.quality.get(quality);
        let mut parts = vec![Part::Equilibrium];
        parts.extend((0..scene.energy_balance.walls.len()).map(Part::EnergyBalance));
        parts.extend([Part::CollisionFrequency, Part::Haff]);
        parts.extend((0..q.sample_cooling_runs as usize).map(Part::Cooling));
        for e in 0..scene.dsmc.eta.len() {
            parts.extend((0..q.sample_dsmc_runs as usize).map(|k| Part::Dsmc(e, k)));
        }
        parts
            .into_iter()
            .map(|part| Job { part, replica })
            .collect()
    }

    /// Collisions (estimated for Haff's run; scaled for the DSMC's cheaper
    /// ones).
    fn work(scene: &Scene, quality: Quality, job: &Job) -> u64 {
        let q = scene.quality.get(quality);
        match job.part {
            Part::Equilibrium => scene.equilibrium.work(q),
            Part::EnergyBalance(_) => scene.energy_balance.work(q),
            Part::CollisionFrequency => scene.collision_frequency.work(q),
            Part::Haff => scene.haff.work(),
            Part::Cooling(_) => scene.cooling.work(),
            Part::Dsmc(..) => scene.dsmc.work(),
        }
    }

    fn run(scene: &Scene, quality: Quality, job: &Job) -> Result<Outcome> {
        let q = scene.quality.get(quality);
        let path = job.path();
        Ok(match job.part {
            Part::Equilibrium => Outcome::Equilibrium(equilibrium::run(scene, q, &path)?),
            Part::EnergyBalance(w) => {
                Outcome::EnergyBalance(energy_balance::run(scene, q, w, &path)?)
            }
            Part::CollisionFrequency => {
                Outcome::CollisionFrequency(collision_frequency::run(scene, q, &path)?)
            }
            Part::Haff => Outcome::Haff(haff::run(scene, &path)?),
            Part::Cooling(_) => Outcome::Cooling(cooling::run(scene, &path)?),
            Part::Dsmc(case, _) => Outcome::Dsmc(dsmc::run(scene, case, &path)),
        })
    }

    fn finish(
        scene: &Scene,
        quality: Quality,
        records: &[Vec<Outcome>],
    ) -> Result<(Vec<Statistic>, FigureData)> {
        finish(scene, quality, records)
    }
}

/// The outcomes of every replica, sorted by part, in replica order.
struct ByPart<'a> {
    equilibrium: Vec<&'a EquilibriumRun>,
    /// `[wall][replica]`.
    balance: Vec<Vec<&'a BalanceRun>>,
    frequency: Vec<&'a FrequencyRun>,
    haff: Vec<&'a HaffRun>,
    /// `[replica][run]`.
    cooling: Vec<Vec<&'a CoolingRun>>,
    /// `[case][replica]`: the sum of the replica's runs' mean energies.
    dsmc: Vec<Vec<[f64; 2]>>,
}

impl<'a> ByPart<'a> {
    /// Pairs each replica's outcomes with the jobs that made them (the
    /// record is in [`Figure::jobs`] order) and checks their shapes, so
    /// that a malformed merged record is an error, not a panic.
    fn sort(scene: &Scene, quality: Quality, records: &'a [Vec<Outcome>]) -> Result<Self> {
        let mut by = ByPart {
            equilibrium: Vec::new(),
            balance: vec![Vec::new(); scene.energy_balance.walls.len()],
            frequency: Vec::new(),
            haff: Vec::new(),
            cooling: Vec::new(),
            dsmc: vec![vec![[0.0; 2]; records.len()]; scene.dsmc.eta.len()],
        };
        for (r, record) in records.iter().enumerate() {
            let jobs = Validation::jobs(scene, quality, r as u64);
            if jobs.len() != record.len() {
                bail!(
                    "replica {r}: {} outcomes for {} jobs",
                    record.len(),
                    jobs.len()
                );
            }
            let mut cooling = Vec::new();
            for (job, outcome) in jobs.iter().zip(record) {
                let shaped = match (job.part, outcome) {
                    (Part::Equilibrium, Outcome::Equilibrium(x)) => {
                        by.equilibrium.push(x);
                        x.fits(&scene.equilibrium)
                    }
                    (Part::EnergyBalance(w), Outcome::EnergyBalance(x)) => {
                        by.balance[w].push(x);
                        true
                    }
                    (Part::CollisionFrequency, Outcome::CollisionFrequency(x)) => {
                        by.frequency.push(x);
                        true
                    }
                    (Part::Haff, Outcome::Haff(x)) => {
                        by.haff.push(x);
                        x.fits(&scene.haff)
                    }
                    (Part::Cooling(_), Outcome::Cooling(x)) => {
                        cooling.push(x);
                        x.fits(&scene.cooling)
                    }
                    (Part::Dsmc(e, _), Outcome::Dsmc(x)) => {
                        let sum = &mut by.dsmc[e][r];
                        sum[0] += x.mean_energy[0];
                        sum[1] += x.mean_energy[1];
                        true
                    }
                    (part, _) => bail!("replica {r}: the outcome of {part:?} is of another part"),
                };
                if !shaped {
                    bail!(
                        "replica {r}: the outcome of {:?} does not fit the scene",
                        job.part
                    );
                }
            }
            by.cooling.push(cooling);
        }
        Ok(by)
    }
}

/// The normal score of `(e.value - reference)/e.stderr`, a Student t with
/// `replicas - 1` degrees of freedom (the error is from the replicas'
/// spread), so that squares of scores sum to a chi-squared.
fn score(e: Estimate, reference: f64, replicas: usize) -> f64 {
    normal_score((e.value - reference) / e.stderr, (replicas - 1) as f64)
}

/// The chi-squared per degree of freedom of normal scores over `dof`
/// degrees of freedom, with the standard deviation `sqrt(2/dof)` it has
/// when the scores are N(0, 1) given as its error: not a replica standard
/// error, but the spread of a correct run about 1, which the golden
/// comparison can use as one.
fn chi2_per_dof(scores: &[f64], dof: usize) -> Estimate {
    let dof = dof as f64;
    Estimate {
        value: scores.iter().map(|z| z * z).sum::<f64>() / dof,
        stderr: (2.0 / dof).sqrt(),
    }
}

/// `e / reference`, its error scaled alike.
fn relative(e: Estimate, reference: f64) -> Estimate {
    Estimate {
        value: e.value / reference,
        stderr: e.stderr / reference,
    }
}

const SPECIES: [&str; 2] = ["a", "b"];

/// The statistics in the parts' order, and the figure's panels.
fn finish(
    scene: &Scene,
    quality: Quality,
    records: &[Vec<Outcome>],
) -> Result<(Vec<Statistic>, FigureData)> {
    let by = ByPart::sort(scene, quality, records)?;
    let replicas = records.len();
    let mut stats = Vec::new();
    let equilibrium_panel = equilibrium::statistics(scene, &by.equilibrium, replicas, &mut stats);
    energy_balance::statistics(scene, &by.balance, &mut stats);
    collision_frequency::statistics(scene, &by.frequency, &mut stats);
    let haff_panel = haff::statistics(scene, &by.haff, &mut stats);
    let [cooling_panel, eta_panel] = cooling::statistics(scene, &by.cooling, &by.dsmc, &mut stats)?;
    Ok((
        stats,
        FigureData {
            target: Validation::ID.into(),
            panels: vec![haff_panel, cooling_panel, eta_panel, equilibrium_panel],
        },
    ))
}
