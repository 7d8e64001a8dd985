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

use crate::models::random_collision::{
    EnergyAverages, MEAN_COS2_IMPACT, PairSelection, RandomCollisionModel, uncorrelated_peculiar,
};
use crate::models::recursion::{self, OneStepRecursion};
use crate::models::stochastic::{PartnerRule, StochasticModel};
use crate::output::{
    FigureData, Geometry, Legend, Mark, Note, Panel, Point, Series, Statistic, geometry,
};
use crate::scene::{
    ByQuality, FieldError, Physics, Quality, Validate, check,
    keys::{fig4 as keys, quality},
};
use crate::seeds;
use crate::stats::{Estimate, RatioOfReplicaMeans};
use crate::target::{Figure, scene_file};
use anyhow::{Result, bail};
use serde::{Deserialize, Serialize};
use std::ops::Range;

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

/// A model-2 run's mean energies `[a, b]` in each sampling phase
/// ([`EnergyAverages`]).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Phases {
    after_heating: [f64; 2],
    before_heating: [f64; 2],
    event_average: [f64; 2],
    peculiar: [f64; 2],
}

impl From<EnergyAverages> for Phases {
    fn from(e: EnergyAverages) -> Self {
        Self {
            after_heating: e.mean_energy,
            before_heating: e.before_heating,
            event_average: e.event_average,
            peculiar: e.peculiar,
        }
    }
}

/// Where in a step model 2 is sampled (CONVENTIONS.md, "Model 2 sampling
/// phase and the one-step recursion").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    /// Right after the step's heatings: the symbols of the figure.
    AfterHeating,
    /// After the step's collisions, before its heatings.
    BeforeHeating,
    /// After every event of the step, each weighing the same.
    EventAverage,
    /// As `EventAverage`, in the centre-of-mass frame of all 2N particles.
    Peculiar,
}

impl Phase {
    /// The statistic prefix: `model2` for the figure's symbols.
    fn prefix(self) -> &'static str {
        match self {
            Self::AfterHeating => "model2",
            Self::BeforeHeating => "model2_before_heating",
            Self::EventAverage => "model2_event_average",
            Self::Peculiar => "model2_peculiar",
        }
    }

    fn of(self, p: &Phases) -> [f64; 2] {
        match self {
            Self::AfterHeating => p.after_heating,
            Self::BeforeHeating => p.before_heating,
            Self::EventAverage => p.event_average,
            Self::Peculiar => p.peculiar,
        }
    }
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Scene {
    target: String,
    seed: u64,
    physics: Physics,
    model2: Model2,
    model3: Model3,
    quality: ByQuality<Fig4RunLengths>,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
enum Selection {
    Uniform,
    RelativeSpeed,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Model2 {
    n_total: u64,
    n_total_large: u64,
    heatings_per_step: u64,
    pair_selection: Selection,
    q_avg: Vec<f64>,
    #[serde(default)]
    heating_study: Option<HeatingStudy>,
}

/// Model 2 at one `q_avg` and 2N = `model2.n_total` with several numbers
/// `H` of particles heated a step. The paper does not give H; at a fixed
/// `q_avg = 2C/H` a larger H heats more particles at once, between the
/// same number of collisions per particle, so the symbols' after-heating
/// sample weighs more freshly heated particles.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct HeatingStudy {
    q_avg: f64,
    heatings_per_step: Vec<u64>,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
enum Partner {
    OtherParticles,
    Half,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Model3 {
    partner: Partner,
    curve_points: u64,
    monte_carlo_q_avg: Vec<f64>,
}

/// Run lengths of one quality.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Fig4RunLengths {
    replicas: u64,
    /// Warm-up, in heatings per particle (the relaxation time is about one).
    warmup_heatings: f64,
    /// Sampled heating events in all, whatever 2N: the variance of gamma
    /// falls as 1/(N x heatings per particle), so a fixed total gives both
    /// system sizes about the same error for the same collision count.
    sample_heating_events: f64,
    /// Floor on sampled collisions per replica: cheap low-q_avg points get
    /// more heating events, since there gamma fluctuates most per event.
    sample_collisions: f64,
    monte_carlo_sweeps: u64,
}

impl Validate for Scene {
    fn validate(&self) -> Result<(), FieldError> {
        self.physics.validate("physics")?;
        let m2 = &self.model2;
        keys::N_TOTAL.check(m2.n_total)?;
        keys::N_TOTAL_LARGE.check(m2.n_total_large)?;
        keys::HEATINGS_PER_STEP.check(m2.heatings_per_step)?;
        keys::Q_AVG.require("model2.q_avg", "[]", !m2.q_avg.is_empty())?;
        for (k, &q) in m2.q_avg.iter().enumerate() {
            let field = format!("model2.q_avg[{k}]");
            keys::Q_AVG.check_at(&field, q)?;
            let c = q * m2.heatings_per_step as f64 / 2.0;
            check(
                &field,
                q,
                c.fract() == 0.0,
                "values with q_avg * heatings_per_step / 2 whole (C = q_avg H / 2 collisions a step)",
            )?;
        }
        if let Some(study) = &m2.heating_study {
            study.validate(m2.n_total)?;
        }
        keys::CURVE_POINTS.check(self.model3.curve_points)?;
        for (k, &q) in self.model3.monte_carlo_q_avg.iter().enumerate() {
            keys::MONTE_CARLO_Q_AVG.check_at(&format!("model3.monte_carlo_q_avg[{k}]"), q)?;
        }
        self.quality.validate(|at, s| {
            quality::REPLICAS.check_at(&format!("{at}.replicas"), s.replicas)?;
            quality::WARMUP.check_at(&format!("{at}.warmup_heatings"), s.warmup_heatings)?;
            quality::SAMPLE.check_at(
                &format!("{at}.sample_heating_events"),
                s.sample_heating_events,
            )?;
            quality::SAMPLE_COLLISIONS
                .check_at(&format!("{at}.sample_collisions"), s.sample_collisions)?;
            quality::MONTE_CARLO_SWEEPS
                .check_at(&format!("{at}.monte_carlo_sweeps"), s.monte_carlo_sweeps)
        })
    }
}

impl HeatingStudy {
    fn validate(&self, n_total: u64) -> Result<(), FieldError> {
        let at = "model2.heating_study";
        let hs = &self.heatings_per_step;
        check(
            &format!("{at}.heatings_per_step"),
            "[]",
            !hs.is_empty(),
            "a non-empty, strictly increasing list of whole numbers in [1, model2.n_total]",
        )?;
        for (k, &h) in hs.iter().enumerate() {
            check(
                &format!("{at}.heatings_per_step[{k}]"),
                h,
                (1..=n_total).contains(&h) && (k == 0 || hs[k - 1] < h),
                &format!("whole numbers in [1, {n_total}] (model2.n_total), strictly increasing"),
            )?;
        }
        let q = self.q_avg;
        keys::STUDY_Q_AVG.check(q)?;
        for &h in hs {
            check(
                &format!("{at}.q_avg"),
                q,
                (q * h as f64 / 2.0).fract() == 0.0,
                &format!(
                    "values with q_avg * H / 2 whole for every H of {at}.heatings_per_step \
                     (C = q_avg H / 2 collisions a step; H = {h} gives {})",
                    q * h as f64 / 2.0
                ),
            )?;
        }
        Ok(())
    }
}

scene_file!(Scene);

impl Scene {
    /// Model 2 with the scene's `H` (`model2.heatings_per_step`).
    fn model2(&self, ratio: f64, n_total: u64, q: f64) -> RandomCollisionModel {
        self.model2_heated(ratio, n_total, q, self.model2.heatings_per_step)
    }

    /// Model 2 with `h` particles heated a step; `C = q h / 2` is whole
    /// (validated).
    fn model2_heated(&self, ratio: f64, n_total: u64, q: f64, h: u64) -> RandomCollisionModel {
        RandomCollisionModel {
            mixture: self.physics.mixture(ratio),
            n_per_species: (n_total / 2) as usize,
            collisions_per_step: (q * h as f64 / 2.0) as u64,
            heatings_per_step: h,
            selection: match self.model2.pair_selection {
                Selection::Uniform => PairSelection::Uniform,
                Selection::RelativeSpeed => PairSelection::RelativeSpeed,
            },
        }
    }

    fn sizes(&self) -> [u64; 2] {
        [self.model2.n_total, self.model2.n_total_large]
    }

    fn partner(&self, n_total: u64) -> PartnerRule {
        match self.model3.partner {
            Partner::OtherParticles => PartnerRule::OtherParticles {
                n_per_species: (n_total / 2) as usize,
            },
            Partner::Half => PartnerRule::Half,
        }
    }

    fn model3(&self, ratio: f64, n_total: u64) -> StochasticModel {
        StochasticModel::new(&self.physics.mixture(ratio), self.partner(n_total))
    }

    /// The large-N closure of model 2: model 3 with p = 1/2 at q_eff = (2/3) q_avg.
    fn closure(&self, ratio: f64) -> StochasticModel {
        StochasticModel::new(&self.physics.mixture(ratio), PartnerRule::Half)
    }

    /// The heating study's `H` values (none without a study).
    fn study_heatings(&self) -> &[u64] {
        self.model2
            .heating_study
            .as_ref()
            .map_or(&[], |s| &s.heatings_per_step)
    }
}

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
    fn model(&self, scene: &Scene) -> RandomCollisionModel {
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
    fn seed_path(&self, scene: &Scene) -> Vec<u64> {
        match self.at {
            Model2Point::Curve { size, point } => {
                vec![0, size as u64, self.case as u64, point as u64, self.replica]
            }
            Model2Point::Heatings { k } => {
                vec![2, scene.study_heatings()[k], self.case as u64, self.replica]
            }
        }
    }

    fn steps(&self, scene: &Scene, s: &Fig4RunLengths) -> (u64, u64) {
        let m = self.model(scene);
        let events = s
            .sample_heating_events
            .max(s.sample_collisions / (m.q_avg() / 2.0));
        let per_particle = events / (2 * m.n_per_species) as f64;
        (m.steps_for(s.warmup_heatings), m.steps_for(per_particle))
    }

    fn collisions(&self, scene: &Scene, s: &Fig4RunLengths) -> u64 {
        let (w, n) = self.steps(scene, s);
        (w + n) * self.model(scene).collisions_per_step
    }
}

/// The model-2 curve runs of the replicas in `replicas`, replica by replica.
fn jobs(scene: &Scene, replicas: Range<u64>) -> Vec<Job> {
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
fn study_jobs(scene: &Scene, replica: u64) -> Vec<Job> {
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

/// Model-3 Monte Carlo warm-up: the slowest relaxation takes about
/// `1/f = 1 + q_avg` sweeps; twenty of those are discarded.
fn mc_warmup_sweeps(q: f64) -> u64 {
    (20.0 * (1.0 + q)).ceil() as u64
}

fn ratio_tag(r: f64) -> String {
    format!("ratio_{r}")
}

fn q_tag(q: f64) -> String {
    format!("q_{q}")
}

fn log_grid(x0: f64, x1: f64, n: u64) -> Vec<f64> {
    (0..n)
        .map(|k| x0 * (x1 / x0).powf(k as f64 / (n - 1) as f64))
        .collect()
}

fn exact_points(xs: &[f64], f: impl Fn(f64) -> f64) -> Vec<Point> {
    xs.iter()
        .map(|&x| Point {
            x,
            y: f(x),
            y_err: 0.0,
        })
        .collect()
}

/// The paper's symbols for the three heating cases (Fig. 4 caption).
const SYMBOLS: [Mark; 3] = [Mark::Circle, Mark::Cross, Mark::Square];

/// One run of a replica index: a model-2 run (of a curve point or of the
/// heating study), or a model-3 Monte Carlo run of heating case `case` at
/// Monte Carlo point `point`.
pub enum Run {
    Model2(Job),
    MonteCarlo {
        case: usize,
        point: usize,
        replica: u64,
    },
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

    fn jobs(scene: &Scene, _: Quality, replica: u64) -> Vec<Run> {
        let mc = (0..scene.physics.energy_ratios.len()).flat_map(|case| {
            (0..scene.model3.monte_carlo_q_avg.len()).map(move |point| Run::MonteCarlo {
                case,
                point,
                replica,
            })
        });
        jobs(scene, replica..replica + 1)
            .into_iter()
            .map(Run::Model2)
            .chain(mc)
            .chain(study_jobs(scene, replica).into_iter().map(Run::Model2))
            .collect()
    }

    fn work(scene: &Scene, quality: Quality, run: &Run) -> u64 {
        let set = scene.quality.get(quality);
        match run {
            Run::Model2(j) => j.collisions(scene, set),
            Run::MonteCarlo { point, .. } => {
                let q = scene.model3.monte_carlo_q_avg[*point];
                (mc_warmup_sweeps(q) + set.monte_carlo_sweeps) * scene.model2.n_total
            }
        }
    }

    fn run(scene: &Scene, quality: Quality, run: &Run) -> Result<Outcome> {
        let set = scene.quality.get(quality);
        Ok(match *run {
            Run::Model2(j) => {
                let (warm, samples) = j.steps(scene, set);
                let mut rng = seeds::rng(scene.seed, &j.seed_path(scene));
                Outcome::Model2(j.model(scene).run(warm, samples, &mut rng).into())
            }
            Run::MonteCarlo {
                case,
                point,
                replica,
            } => {
                let n_mc = scene.model2.n_total;
                let ratio = scene.physics.energy_ratios[case];
                let q = scene.model3.monte_carlo_q_avg[point];
                let model = scene.model3(ratio, n_mc);
                let mut rng = seeds::rng(scene.seed, &[1, case as u64, point as u64, replica]);
                Outcome::MonteCarlo(model.monte_carlo(
                    (n_mc / 2) as usize,
                    q,
                    scene.physics.mixture(ratio).energy,
                    mc_warmup_sweeps(q),
                    set.monte_carlo_sweeps,
                    &mut rng,
                ))
            }
        })
    }

    fn finish(
        scene: &Scene,
        _: Quality,
        records: &[Record],
    ) -> Result<(Vec<Statistic>, FigureData)> {
        Ok(finish(scene, &split(scene, records)?))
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

fn finish(scene: &Scene, replicas: &[Replica]) -> (Vec<Statistic>, FigureData) {
    let ratios = &scene.physics.energy_ratios;
    let qs = &scene.model2.q_avg;
    let n_mc_points = scene.model3.monte_carlo_q_avg.len();
    let energies = |size: usize, case: usize, point: usize, phase: Phase| {
        let at = (size * ratios.len() + case) * qs.len() + point;
        replicas.iter().map(move |r| phase.of(&r.model2[at]))
    };
    let gamma_in = |size: usize, case: usize, point: usize, phase: Phase| {
        RatioOfReplicaMeans::gamma(energies(size, case, point, phase))
    };
    let gamma2 =
        |size: usize, case: usize, point: usize| gamma_in(size, case, point, Phase::AfterHeating);

    let mut stats = Vec::new();
    // The caption's asymptotes are those of the paper's stochastic model:
    // the figures' (partner from the other 2N - 1) and Eq. 1 as printed
    // (p = 1/2) are each set beside them.
    let paper_limits = [(1.0, 0.926), (5.0, 0.798), (25.0, 0.755)];
    let with_paper = |s: Statistic, r: f64| match paper_limits.iter().find(|(pr, _)| *pr == r) {
        Some(&(_, p)) => s.paper(p),
        None => s,
    };
    for &r in ratios {
        let mixture = scene.physics.mixture(r);
        let m3 = scene.model3(r, scene.model2.n_total);
        stats.push(with_paper(
            Statistic::new(
                format!("model3.gamma_inf.{}", ratio_tag(r)),
                Estimate::exact(m3.gamma_limit(mixture.energy)),
            ),
            r,
        ));
        let eq1 = StochasticModel::paper_eq1(&mixture);
        stats.push(with_paper(
            Statistic::new(
                format!("model3_eq1.gamma_inf.{}", ratio_tag(r)),
                Estimate::exact(eq1.gamma_limit(mixture.energy)),
            )
            .headline(),
            r,
        ));
    }
    let n_total = scene.model2.n_total;
    for (c, &r) in ratios.iter().enumerate() {
        let e0 = scene.physics.mixture(r).energy;
        for (size, &n) in scene.sizes().iter().enumerate() {
            for (k, &q) in qs.iter().enumerate() {
                let mut s = Statistic::new(
                    format!("model2.n{n}.{}.{}", ratio_tag(r), q_tag(q)),
                    gamma2(size, c, k),
                );
                if q == 10.0 || q == 100.0 {
                    s = s.headline();
                }
                stats.push(s);
            }
        }
        // Model 3 beside model 2 at every q_avg: the partner drawn from the
        // other 2N - 1 of 2N = n_total, the symbols' system; the difference
        // carries model 2's error alone, model 3 being exact.
        let m3 = scene.model3(r, n_total);
        for (k, &q) in qs.iter().enumerate() {
            let at = format!("{}.{}", ratio_tag(r), q_tag(q));
            let exact = m3.gamma(q, e0);
            stats.push(Statistic::new(
                format!("model3.gamma.{at}"),
                Estimate::exact(exact),
            ));
            stats.push(Statistic::new(
                format!("closure.gamma.{at}"),
                Estimate::exact(scene.closure(r).gamma(MEAN_COS2_IMPACT * q, e0)),
            ));
            stats.push(Statistic::new(
                format!("model2_minus_model3.{at}"),
                gamma2(0, c, k).minus(Estimate::exact(exact)),
            ));
        }
        for (k, &q) in scene.model3.monte_carlo_q_avg.iter().enumerate() {
            let at = c * n_mc_points + k;
            stats.push(Statistic::new(
                format!("model3_monte_carlo.gamma.{}.{}", ratio_tag(r), q_tag(q)),
                RatioOfReplicaMeans::gamma(replicas.iter().map(|rep| rep.monte_carlo[at])),
            ));
        }
    }
    stats.extend(phase_statistics(scene, &|size, case, point, phase| {
        energies(size, case, point, phase).collect()
    }));
    let study = heating_study(scene, replicas);
    stats.extend(study.iter().flat_map(|s| s.statistics(scene)));

    (stats, figure(scene, &gamma2, study.as_ref()))
}

/// The heating study's gamma, after heating as the symbols, by case and H.
struct StudyGammas {
    q_avg: f64,
    heatings: Vec<u64>,
    /// `gamma[case][k]` for `H = heatings[k]`.
    gamma: Vec<Vec<Estimate>>,
}

fn heating_study(scene: &Scene, replicas: &[Replica]) -> Option<StudyGammas> {
    let study = scene.model2.heating_study.as_ref()?;
    let hs = &study.heatings_per_step;
    let gamma = (0..scene.physics.energy_ratios.len())
        .map(|c| {
            (0..hs.len())
                .map(|k| {
                    let at = c * hs.len() + k;
                    RatioOfReplicaMeans::gamma(
                        replicas.iter().map(|rep| rep.heatings[at].after_heating),
                    )
                })
                .collect()
        })
        .collect();
    Some(StudyGammas {
        q_avg: study.q_avg,
        heatings: hs.clone(),
        gamma,
    })
}

impl StudyGammas {
    /// `model2_heatings.h_<H>.ratio_<r>.q_<q>` and, for every pair `H1 <
    /// H2` of the list, `model2_heatings_diff.h_<H1>_minus_h_<H2>.ratio_<r>`.
    /// The runs of two H have their own seed paths, so the difference's
    /// error is the two errors in quadrature.
    fn statistics(&self, scene: &Scene) -> Vec<Statistic> {
        let mut stats = Vec::new();
        for (c, &r) in scene.physics.energy_ratios.iter().enumerate() {
            let g = &self.gamma[c];
            for (k, &h) in self.heatings.iter().enumerate() {
                stats.push(Statistic::new(
                    format!(
                        "model2_heatings.h_{h}.{}.{}",
                        ratio_tag(r),
                        q_tag(self.q_avg)
                    ),
                    g[k],
                ));
            }
            for i in 0..self.heatings.len() {
                for j in i + 1..self.heatings.len() {
                    let (h1, h2) = (self.heatings[i], self.heatings[j]);
                    stats.push(Statistic::new(
                        format!("model2_heatings_diff.h_{h1}_minus_h_{h2}.{}", ratio_tag(r)),
                        g[i].minus(g[j]),
                    ));
                }
            }
        }
        stats
    }
}

/// Model 2's mean energies `[a, b]` at (size, case, point) in a phase, one
/// entry a replica in replica order.
type EnergiesIn<'a> = dyn Fn(usize, usize, usize, Phase) -> Vec<[f64; 2]> + 'a;

/// The sampling-phase statistics: for each (size, case, q_avg) model 2's
/// gamma in the other three phases and the
/// recursion's fixed point in three; and at `2N = n_total` the
/// decomposition of the deviation from the closure,
/// `total = phase + centre_of_mass + left_over`:
///
/// - `total = after - closure`,
/// - `phase = after - event_average`,
/// - `centre_of_mass = event_average - peculiar`,
/// - `left_over = peculiar - closure`,
///
/// and `centre_of_mass_floor`, the part of `centre_of_mass` that
/// independent velocities at the measured event-average energies would
/// give ([`uncorrelated_peculiar`]): the centre of mass's share that the
/// closure contains too. `centre_of_mass - centre_of_mass_floor` is the
/// undissipated excess; `left_over + centre_of_mass_floor` is the deviation
/// of the event average from the closure beyond both.
///
/// `phase`, `centre_of_mass` and `centre_of_mass_floor` are differences of
/// two gammas from the same runs; their errors are the delta-method errors
/// of the difference over paired replicas
/// ([`RatioOfReplicaMeans::gamma_difference`]), which keep the
/// correlation within a run. `total` and `left_over` carry the error of
/// their measured gamma (the closure is exact). The values add up exactly.
fn phase_statistics(scene: &Scene, energies: &EnergiesIn) -> Vec<Statistic> {
    let ratios = &scene.physics.energy_ratios;
    let qs = &scene.model2.q_avg;
    let gamma_in =
        |size, case, point, phase| RatioOfReplicaMeans::gamma(energies(size, case, point, phase));
    let paired = |first: Vec<[f64; 2]>, second: Vec<[f64; 2]>| {
        RatioOfReplicaMeans::gamma_difference(first.into_iter().zip(second).map(|(x, y)| [x, y]))
    };
    let difference = |size, case, point, [p1, p2]: [Phase; 2]| {
        paired(
            energies(size, case, point, p1),
            energies(size, case, point, p2),
        )
    };
    let mut stats = Vec::new();
    for (c, &r) in ratios.iter().enumerate() {
        let e0 = scene.physics.mixture(r).energy;
        let closure = |q: f64| scene.closure(r).gamma(MEAN_COS2_IMPACT * q, e0);
        for (size, &n) in scene.sizes().iter().enumerate() {
            for (k, &q) in qs.iter().enumerate() {
                let at = format!("n{n}.{}.{}", ratio_tag(r), q_tag(q));
                for phase in [Phase::BeforeHeating, Phase::EventAverage, Phase::Peculiar] {
                    stats.push(Statistic::new(
                        format!("{}.{at}", phase.prefix()),
                        gamma_in(size, c, k, phase),
                    ));
                }
                let [after, before, events] =
                    OneStepRecursion::new(&scene.model2(r, n, q)).gammas();
                for (name, g) in [
                    ("recursion", after),
                    ("recursion_before_heating", before),
                    ("recursion_event_average", events),
                ] {
                    stats.push(Statistic::new(
                        format!("{name}.gamma.{at}"),
                        Estimate::exact(g),
                    ));
                }
            }
        }
        let n = scene.model2.n_total;
        let mass = scene.physics.mixture(r).mass;
        for (k, &q) in qs.iter().enumerate() {
            let at = format!("n{n}.{}.{}", ratio_tag(r), q_tag(q));
            let closure = Estimate::exact(closure(q));
            let events = energies(0, c, k, Phase::EventAverage);
            let floor = events
                .iter()
                .map(|&e| uncorrelated_peculiar(mass, (n / 2) as usize, e))
                .collect();
            let parts = [
                (
                    "total",
                    gamma_in(0, c, k, Phase::AfterHeating).minus(closure),
                ),
                (
                    "phase",
                    difference(0, c, k, [Phase::AfterHeating, Phase::EventAverage]),
                ),
                (
                    "centre_of_mass",
                    difference(0, c, k, [Phase::EventAverage, Phase::Peculiar]),
                ),
                (
                    "left_over",
                    gamma_in(0, c, k, Phase::Peculiar).minus(closure),
                ),
                ("centre_of_mass_floor", paired(events, floor)),
            ];
            for (part, e) in parts {
                let s = Statistic::new(format!("deviation.{part}.{at}"), e);
                stats.push(if q == 100.0 { s.headline() } else { s });
            }
        }
    }
    stats
}

/// The caption's line styles of the smooth (model 3) curves, by heating
/// case: `E_a = E_b` dotted, `E_b/5` solid, `E_b/25` dashed.
const CURVES: [Mark; 3] = [Mark::Dotted, Mark::Solid, Mark::Dashed];

/// `p`, the probability that a partner is of the other species, as the
/// figure states it.
fn p_text(rule: PartnerRule) -> String {
    match rule {
        PartnerRule::OtherParticles { n_per_species: n } => {
            format!("p = N/(2N-1) = {n}/{}", 2 * n - 1)
        }
        PartnerRule::Half => "p = 1/2".into(),
    }
}

fn figure(
    scene: &Scene,
    gamma2: &dyn Fn(usize, usize, usize) -> Estimate,
    study: Option<&StudyGammas>,
) -> FigureData {
    let ratios = &scene.physics.energy_ratios;
    let qs = &scene.model2.q_avg;
    let q_min = qs.iter().cloned().fold(f64::INFINITY, f64::min);
    let q_max = qs.iter().cloned().fold(0.0, f64::max);
    let x_range = (q_min / 1.5, q_max * 1.5);
    let grid = log_grid(x_range.0, x_range.1, scene.model3.curve_points);
    let mut panels = Vec::new();
    for (size, &n) in scene.sizes().iter().enumerate() {
        let mut series = Vec::new();
        // The asymptotes depend on N through p: state both.
        let mut notes = vec![Note {
            x: x_range.0 * 1.1,
            y: 1.19,
            text: format!("model 3 as q_avg → ∞, {}:", p_text(scene.partner(n))),
            color: 5,
        }];
        let mut y_lo = f64::INFINITY;
        for (c, &r) in ratios.iter().enumerate() {
            let e0 = scene.physics.mixture(r).energy;
            let m3 = scene.model3(r, n);
            let pts: Vec<Point> = (0..qs.len())
                .map(|k| {
                    let g = gamma2(size, c, k);
                    Point {
                        x: qs[k],
                        y: g.value,
                        y_err: g.stderr,
                    }
                })
                .collect();
            y_lo = pts.iter().map(|p| p.y - p.y_err).fold(y_lo, f64::min);
            series.push(Series {
                name: "model2".into(),
                label: Some(format!("model 2, E_b/E_a = {r}")),
                e_ratio: r,
                color: c,
                mark: SYMBOLS[c % SYMBOLS.len()],
                join: Some(Mark::Thin),
                points: pts,
            });
            series.push(Series {
                name: "model3".into(),
                label: Some(format!("model 3, E_b/E_a = {r}")),
                e_ratio: r,
                color: c,
                mark: CURVES[c % CURVES.len()],
                join: None,
                points: exact_points(&grid, |q| m3.gamma(q, e0)),
            });
            let recursion_points = exact_points(&grid, |q| {
                recursion::gamma_after_heating(
                    &scene.physics.mixture(r),
                    n,
                    scene.model2.heatings_per_step,
                    q,
                )
            });
            y_lo = recursion_points.iter().map(|p| p.y).fold(y_lo, f64::min);
            series.push(Series {
                name: "recursion".into(),
                label: (c + 1 == ratios.len())
                    .then(|| format!("thin: one-step recursion, 2N = {n}")),
                e_ratio: r,
                color: c,
                mark: Mark::Thin,
                join: None,
                points: recursion_points,
            });
            notes.push(Note {
                x: x_range.0 * 1.1,
                y: 1.145 - 0.045 * c as f64,
                text: format!("E_b/E_a = {r}: γ → {:.3}", m3.gamma_limit(e0)),
                color: c,
            });
            y_lo = y_lo.min(m3.gamma(x_range.0, e0));
        }
        panels.push(Panel {
            id: ["a", "b"][size].into(),
            title: format!("({}) 2N = {n}", ["a", "b"][size]),
            x_label: "q_avg = 2C/H".into(),
            y_label: "γ = T_a / T_b".into(),
            x_log: true,
            y_log: false,
            x_range,
            y_range: ((y_lo - 0.05).max(0.0), 1.2),
            series,
            notes,
            legend: Legend::LowerRight,
            equal_aspect: false,
        });
    }
    panels.extend(study.map(|s| study_panel(scene, s)));
    FigureData {
        target: Fig4::ID.into(),
        panels,
    }
}

/// Panel (c): the heating study, gamma against H at the study's q_avg and
/// 2N = n_total, with the one-step recursion of the same phase at whole H
/// (thin) and model 3, which does not depend on H (flat lines). A linear
/// H axis from 0: H is a small whole number.
fn study_panel(scene: &Scene, study: &StudyGammas) -> Panel {
    let n = scene.model2.n_total;
    let q = study.q_avg;
    let (h_min, h_max) = (study.heatings[0], study.heatings[study.heatings.len() - 1]);
    let x_range = (0.0, h_max as f64 + 1.0);
    let whole_h: Vec<f64> = (h_min..=h_max).map(|h| h as f64).collect();
    let mut series = Vec::new();
    let (mut y_lo, mut y_hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (c, &r) in scene.physics.energy_ratios.iter().enumerate() {
        let mixture = scene.physics.mixture(r);
        let pts: Vec<Point> = study
            .heatings
            .iter()
            .zip(&study.gamma[c])
            .map(|(&h, g)| Point {
                x: h as f64,
                y: g.value,
                y_err: g.stderr,
            })
            .collect();
        let recursion_points = exact_points(&whole_h, |h| {
            recursion::gamma_after_heating(&mixture, n, h as u64, q)
        });
        let m3 = scene.model3(r, n).gamma(q, mixture.energy);
        for p in pts.iter().chain(&recursion_points) {
            y_lo = y_lo.min(p.y - p.y_err).min(m3);
            y_hi = y_hi.max(p.y + p.y_err).max(m3);
        }
        series.push(Series {
            name: "model2_heatings".into(),
            label: None,
            e_ratio: r,
            color: c,
            mark: SYMBOLS[c % SYMBOLS.len()],
            // Unjoined: the thin lines are the recursion.
            join: None,
            points: pts,
        });
        series.push(Series {
            name: "recursion_heatings".into(),
            label: None,
            e_ratio: r,
            color: c,
            mark: Mark::Thin,
            join: None,
            points: recursion_points,
        });
        series.push(Series {
            name: "model3".into(),
            label: None,
            e_ratio: r,
            color: c,
            mark: CURVES[c % CURVES.len()],
            join: None,
            points: exact_points(&[x_range.0, x_range.1], |_| m3),
        });
    }
    // Headroom above the data for the notes, as panels (a) and (b) have.
    let span = y_hi - y_lo;
    let y_range = (y_lo - 0.05 * span, y_hi + 0.35 * span);
    let line = 0.06 * (y_range.1 - y_range.0);
    let notes = [
        "symbols: model 2, sampled after heating".to_string(),
        "thin: one-step recursion".to_string(),
        format!("flat: model 3 at q_avg = {q}, which has no H"),
    ]
    .into_iter()
    .enumerate()
    .map(|(k, text)| Note {
        x: x_range.0 + 0.03 * x_range.1,
        y: y_range.1 - line * (0.6 + k as f64),
        text,
        color: 5,
    })
    .collect();
    Panel {
        id: "c".into(),
        title: format!("(c) 2N = {n}, q_avg = {q}: H heated a step"),
        x_label: "H, particles heated a step".into(),
        y_label: "γ = T_a / T_b".into(),
        x_log: false,
        y_log: false,
        x_range,
        y_range,
        series,
        notes,
        legend: Legend::LowerRight,
        equal_aspect: false,
    }
}
