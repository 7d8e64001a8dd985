//! Beyond the paper: the bulk gamma against a swept parameter (E_b/E_a from
//! 1 to 100 in the committed scene) from the three models side by side.
//!
//! 1. The event-driven hard discs between thermal walls (model 1): the bulk
//!    gamma over Lz/4 <= z <= 3Lz/4, as in Figs. 1 and 2, and the mean
//!    collision count q of the discs found there (CONVENTIONS.md, "Collision
//!    count q").
//! 2. The random-collision model (model 2) with `q_avg` matched to that
//!    bulk mean q.
//! 3. The stochastic model (model 3, closed form) at the same `q_avg`.
//!
//! **Matching.** In models 2 and 3 heating strikes a particle at random,
//! whatever its history, so the number of collisions since its last heating,
//! seen at a random sampling time, has mean `q_avg` (model 3 exactly;
//! model 2 up to `1 - H/(4N)`, 0.5% at H = 2, 2N = 200, from heating after
//! the collisions of a step). The event-driven counterpart is the mean q of
//! the discs found in the bulk at the snapshots, pooled over both species
//! (only discs that have touched a wall have a q). Each replica is matched
//! to its own event-driven run: `q_r` is that run's bulk mean q, model 2 runs
//! at the two neighbouring whole collision numbers per step, `2C/H` just
//! below and just above `q_r`, and its mean energies are interpolated
//! linearly to `q_r` (gamma(q_avg) is smooth; the curvature error over one
//! step of `2/H` is far below the statistical one); model 3 is evaluated at
//! `q_r`. So a replica index stands for one event-driven run and two model-2
//! runs at every point, and every point's error comes from the replicas.

use super::common::mean_gamma;
use crate::models::edmd::WallKind;
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::{SnapshotProfile, profile};
use crate::models::random_collision::{PairSelection, RandomCollisionModel};
use crate::models::stochastic::{PartnerRule, StochasticModel};
use crate::output::{FigureData, Legend, Mark, Panel, Point, Series, Statistic};
use crate::scene::event_driven::{NOMINAL_COLLISIONS_PER_SECOND, RunLengths, System, warmed_up};
use crate::scene::{
    ByQuality, FieldError, Physics, Quality, Spacing, Sweep, SweepPoint, Validate, check,
    keys::{common, fig4, quality},
};
use crate::seeds;
use crate::stats::{Estimate, MeanOfReplicas, RatioOfReplicaMeans};
use crate::target::{Figure, scene_file};
use anyhow::{Result, bail};
use serde::{Deserialize, Serialize};

/// The sweep target.
pub(crate) struct SweepGamma;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Scene {
    target: String,
    seed: u64,
    physics: Physics,
    sweep: Sweep,
    system: System,
    wall: WallKind,
    /// Time between the event-driven snapshots.
    sample_interval: f64,
    /// z-bins of the event-driven profile (the bulk gamma is the mean of
    /// gamma(z) over the bins of the central half).
    bins: u64,
    model2: Model2,
    quality: ByQuality<SweepRunLengths>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Model2 {
    /// H; `q_avg = 2C/H` takes steps of `2/H`.
    heatings_per_step: u64,
}

/// Run lengths of one quality: the event-driven runs' and model 2's.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepRunLengths {
    replicas: u64,
    warmup_collisions_per_disc_per_lz2: f64,
    sample_collisions_per_disc: f64,
    /// Model-2 warm-up, in heatings per particle.
    model2_warmup_heatings: f64,
    /// Model-2 sampled heatings per particle, each of the two runs.
    sample_model2_heatings: f64,
}

impl SweepRunLengths {
    /// The event-driven part, as every event-driven target reads it.
    fn edmd(&self) -> RunLengths {
        RunLengths {
            replicas: self.replicas,
            warmup_collisions_per_disc_per_lz2: self.warmup_collisions_per_disc_per_lz2,
            sample_collisions_per_disc: self.sample_collisions_per_disc,
        }
    }
}

impl Validate for Scene {
    fn validate(&self) -> Result<(), FieldError> {
        self.sweep.validate("sweep", &self.physics)?;
        for p in self.points() {
            self.system.validate(&p.physics)?;
            let [a, b] = self.system.counts();
            check(
                if self.system.heavy_fraction.is_some() {
                    "system.heavy_fraction"
                } else if self.system.area_fraction.is_some() {
                    "system.area_fraction"
                } else {
                    "system.n_per_species"
                },
                format!("{a} and {b} discs of species a and b"),
                a == b,
                "values giving as many discs of each species (models 2 and 3 here have equal species)",
            )?;
        }
        common::SAMPLE_INTERVAL.check(self.sample_interval)?;
        common::BINS.check(self.bins)?;
        fig4::HEATINGS_PER_STEP.check(self.model2.heatings_per_step)?;
        self.quality.validate(|at, q| {
            q.edmd().validate(at)?;
            quality::MODEL2_WARMUP.check_at(
                &format!("{at}.model2_warmup_heatings"),
                q.model2_warmup_heatings,
            )?;
            quality::SAMPLE.check_at(
                &format!("{at}.sample_model2_heatings"),
                q.sample_model2_heatings,
            )
        })
    }
}

scene_file!(Scene);

impl Scene {
    fn points(&self) -> Vec<SweepPoint> {
        self.sweep.points(&self.physics)
    }

    /// Model 2 of point `p` with `c` collisions a step, on as many particles
    /// as the event-driven box, its pairs chosen by `selection`.
    fn model2(&self, p: &SweepPoint, c: u64, selection: PairSelection) -> RandomCollisionModel {
        RandomCollisionModel {
            mixture: p.physics.mixture(p.ratio()),
            n_per_species: self.system.counts()[0] as usize,
            collisions_per_step: c,
            heatings_per_step: self.model2.heatings_per_step,
            selection,
        }
    }

    /// Model 3 of point `p`, the partner drawn from the other 2N - 1
    /// particles of the box (as in Fig. 4).
    fn model3(&self, p: &SweepPoint) -> StochasticModel {
        StochasticModel::new(
            &p.physics.mixture(p.ratio()),
            PartnerRule::OtherParticles {
                n_per_species: self.system.counts()[0] as usize,
            },
        )
    }

    /// The two whole numbers of collisions a step whose `q_avg = 2C/H`
    /// bracket `q`.
    fn bracket(&self, q: f64) -> [u64; 2] {
        let lower = (q * self.model2.heatings_per_step as f64 / 2.0).floor() as u64;
        [lower, lower + 1]
    }

    /// The model-3 limit `q_avg -> infinity` at point `p`.
    fn model3_limit(&self, p: &SweepPoint) -> f64 {
        self.model3(p)
            .gamma_limit(p.physics.mixture(p.ratio()).energy)
    }
}

/// One model-2 run: its collisions a step and its mean energies `[a, b]`.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Model2Run {
    collisions_per_step: u64,
    mean_energy: [f64; 2],
}

/// One replica's results at one sweep point.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PointRecord {
    /// Event-driven per-bin `count` and `energy` sums per species, of the
    /// first and the second half of the sampling window.
    halves: [Halves; 2],
    /// Event-driven bulk sums `[count, energy]` per species ([`profile::ProfileSums::bulk`]).
    bulk: [[f64; 2]; 2],
    /// Event-driven bulk `[count, q]` per species ([`SnapshotProfile::bulk_q`]).
    bulk_q: [[f64; 2]; 2],
    /// Model 2 at the two whole collision numbers a step around the bulk q:
    /// the paper's uniform pairs, then pairs weighted by their relative
    /// speed (the hard-disc kernel).
    model2: [[Model2Run; 2]; 2],
}

/// Per-bin sums of one half of a sampling window.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Halves {
    count: [Vec<f64>; 2],
    energy: [Vec<f64>; 2],
}

/// The bulk mean q from `[count, q]` sums per species: of species `s`, or
/// of both pooled (`None`).
fn mean_q(bulk_q: &[[f64; 2]; 2], s: Option<usize>) -> f64 {
    let [a, b] = bulk_q;
    match s {
        Some(s) => bulk_q[s][1] / bulk_q[s][0],
        None => (a[1] + b[1]) / (a[0] + b[0]),
    }
}

impl PointRecord {
    /// The bulk mean q of species `s`, or of both pooled (`None`).
    fn mean_q(&self, s: Option<usize>) -> f64 {
        mean_q(&self.bulk_q, s)
    }

    /// Model 2's mean energies (pair selection `sel`: 0 uniform, 1 by
    /// relative speed) interpolated linearly in `q_avg = 2C/H` between its
    /// two runs to the bulk mean q.
    fn model2_at_q(&self, sel: usize, heatings_per_step: u64) -> [f64; 2] {
        let q_of =
            |run: &Model2Run| 2.0 * run.collisions_per_step as f64 / heatings_per_step as f64;
        let [lo, hi] = &self.model2[sel];
        let w = (self.mean_q(None) - q_of(lo)) / (q_of(hi) - q_of(lo));
        [0, 1].map(|s| (1.0 - w) * lo.mean_energy[s] + w * hi.mean_energy[s])
    }
}

/// One replica index's record: one entry a sweep point, in sweep order.
type Record = Vec<PointRecord>;

/// One run: sweep point `point` of replica `replica`.
pub struct Job {
    point: usize,
    replica: u64,
}

impl Figure for SweepGamma {
    const ID: &'static str = "sweep_gamma";
    const DESCRIPTION: &'static str =
        "bulk gamma vs E_b/E_a: event-driven, model 2 and model 3 at the matched q_avg";
    /// Event-driven collisions; model 2's share grows with the measured q,
    /// unknown beforehand: at the bulk q ~ 50 of the committed scene it is
    /// about a tenth.
    const WORK_PER_SECOND: f64 = NOMINAL_COLLISIONS_PER_SECOND;
    type Scene = Scene;
    type Job = Job;
    type Outcome = PointRecord;

    fn jobs(scene: &Scene, _: Quality, replica: u64) -> Vec<Job> {
        (0..scene.points().len())
            .map(|point| Job { point, replica })
            .collect()
    }

    fn work(scene: &Scene, quality: Quality, _: &Job) -> u64 {
        let (warm, sample) = scene.quality.get(quality).edmd().collisions(&scene.system);
        warm + sample
    }

    fn run(scene: &Scene, quality: Quality, job: &Job) -> Result<PointRecord> {
        let set = scene.quality.get(quality);
        let (warm, sample) = set.edmd().collisions(&scene.system);
        let (p, r) = (job.point, job.replica);
        let point = &scene.points()[p];
        let cfg = scene
            .system
            .config(&point.physics, scene.wall, point.ratio());
        let mut sim = warmed_up(&cfg, seeds::rng(scene.seed, &[0, p as u64, r]), warm)?;
        let first = sample / 2;
        let mut half = |n: u64| -> Result<SnapshotProfile> {
            let mut snapshots =
                SnapshotProfile::new(cfg.lz, scene.bins as usize, scene.sample_interval);
            sim.run(Stop::Collisions(n), &mut snapshots)?;
            Ok(snapshots)
        };
        let h1 = half(first)?;
        let h2 = half(sample - first)?;
        let bulk = [0, 1].map(|s| [0, 1].map(|k| h1.sums.bulk[s][k] + h2.sums.bulk[s][k]));
        let bulk_q = [0, 1].map(|s| [0, 1].map(|k| h1.bulk_q[s][k] + h2.bulk_q[s][k]));
        let q = mean_q(&bulk_q, None);
        if !q.is_finite() {
            bail!(
                "no disc in the bulk had touched a wall at point {p} of replica {r}; \
                 lengthen the warm-up"
            );
        }
        let cs = scene.bracket(q);
        // Seed paths [1, ...] for uniform pairs, [2, ...] for relative-speed ones.
        let selections = [PairSelection::Uniform, PairSelection::RelativeSpeed];
        let model2 = [0, 1].map(|sel| {
            [0, 1].map(|k| {
                let m = scene.model2(point, cs[k], selections[sel]);
                let mut rng = seeds::rng(scene.seed, &[1 + sel as u64, p as u64, r, k as u64]);
                let out = m.run(
                    m.steps_for(set.model2_warmup_heatings),
                    m.steps_for(set.sample_model2_heatings),
                    &mut rng,
                );
                Model2Run {
                    collisions_per_step: cs[k],
                    mean_energy: out.mean_energy,
                }
            })
        });
        Ok(PointRecord {
            halves: [h1, h2].map(|h| Halves {
                count: h.sums.count,
                energy: h.sums.energy,
            }),
            bulk,
            bulk_q,
            model2,
        })
    }

    fn finish(
        scene: &Scene,
        _: Quality,
        records: &[Record],
    ) -> Result<(Vec<Statistic>, FigureData)> {
        Ok(finish(scene, records))
    }
}

/// The estimates of one sweep point.
struct PointEstimates {
    q: Estimate,
    q_species: [Estimate; 2],
    /// The bulk gamma: the mean of gamma(z) over the central half.
    edmd: Estimate,
    /// The mean of gamma(z) within 2 d of the mid-plane.
    edmd_centre: Estimate,
    /// The pooled central-half ratio (not the bulk gamma).
    edmd_pooled: Estimate,
    /// The stationarity z of the bulk gamma (first against second half).
    edmd_stationarity: Estimate,
    model2: Estimate,
    /// Model 2 with relative-speed pairs.
    model2_relative_speed: Estimate,
    /// Relative-speed minus uniform pairs, paired by replica.
    model2_selection_shift: Estimate,
    model3: Estimate,
    model3_limit: f64,
}

fn point_estimates(scene: &Scene, point: &SweepPoint, runs: &[&PointRecord]) -> PointEstimates {
    let mean_of = |f: &dyn Fn(&PointRecord) -> f64| {
        let mut m = MeanOfReplicas::new();
        for r in runs {
            m.push(f(r));
        }
        m.estimate()
    };
    let m3 = scene.model3(point);
    let e0 = point.physics.mixture(point.ratio()).energy;
    let (lz, bins) = (scene.system.lz, scene.bins as usize);
    let h = scene.model2.heatings_per_step;
    let half = |h: usize| -> Vec<Halves> { runs.iter().map(|r| r.halves[h].clone()).collect() };
    let whole: Vec<Halves> = runs
        .iter()
        .map(|r| {
            let [a, b] = &r.halves;
            Halves {
                count: profile::add_bins(&a.count, &b.count),
                energy: profile::add_bins(&a.energy, &b.energy),
            }
        })
        .collect();
    let bulk = |hs: &[Halves]| {
        mean_gamma(
            hs.iter().map(|h| (&h.count, &h.energy)),
            &profile::central_half_bins(lz, bins),
        )
    };
    PointEstimates {
        q: mean_of(&|r| r.mean_q(None)),
        q_species: [0, 1].map(|s| mean_of(&|r| r.mean_q(Some(s)))),
        edmd: bulk(&whole),
        edmd_centre: mean_gamma(
            whole.iter().map(|h| (&h.count, &h.energy)),
            &profile::centre_bins(lz, bins, profile::CENTRE_HALF_WIDTH),
        ),
        edmd_pooled: RatioOfReplicaMeans::gamma(
            runs.iter().map(|r| profile::mean_energies(&r.bulk)),
        ),
        edmd_stationarity: bulk(&half(0)).stationarity_z(bulk(&half(1))),
        model2: RatioOfReplicaMeans::gamma(runs.iter().map(|r| r.model2_at_q(0, h))),
        model2_relative_speed: RatioOfReplicaMeans::gamma(runs.iter().map(|r| r.model2_at_q(1, h))),
        model2_selection_shift: RatioOfReplicaMeans::gamma_difference(
            runs.iter()
                .map(|r| [r.model2_at_q(1, h), r.model2_at_q(0, h)]),
        ),
        model3: mean_of(&|r| m3.gamma(r.mean_q(None), e0)),
        model3_limit: scene.model3_limit(point),
    }
}

fn finish(scene: &Scene, records: &[Record]) -> (Vec<Statistic>, FigureData) {
    let points = scene.points();
    let est: Vec<PointEstimates> = points
        .iter()
        .enumerate()
        .map(|(p, point)| {
            let runs: Vec<&PointRecord> = records.iter().map(|r| &r[p]).collect();
            point_estimates(scene, point, &runs)
        })
        .collect();

    let mut stats = Vec::new();
    for (point, e) in points.iter().zip(&est) {
        let tag = scene.sweep.tag(point.value);
        stats.push(Statistic::new(format!("q_bulk.{tag}"), e.q).headline());
        for (s, name) in [(0, "a"), (1, "b")] {
            stats.push(Statistic::new(
                format!("q_bulk_{name}.{tag}"),
                e.q_species[s],
            ));
        }
        for (model, g) in [("edmd", e.edmd), ("model2", e.model2), ("model3", e.model3)] {
            stats.push(Statistic::new(format!("gamma.{model}.{tag}"), g).headline());
        }
        stats.push(
            Statistic::new(
                format!("gamma.model2_relative_speed.{tag}"),
                e.model2_relative_speed,
            )
            .headline(),
        );
        stats.push(Statistic::new(
            format!("gamma_shift.model2_relative_speed_minus_uniform.{tag}"),
            e.model2_selection_shift,
        ));
        stats.push(Statistic::new(
            format!("centre_gamma.edmd.{tag}"),
            e.edmd_centre,
        ));
        stats.push(Statistic::new(
            format!("pooled_central_gamma.edmd.{tag}"),
            e.edmd_pooled,
        ));
        stats.push(Statistic::new(
            format!("stationarity_z.gamma.edmd.{tag}"),
            e.edmd_stationarity,
        ));
        stats.push(Statistic::new(
            format!("gamma_limit.model3.{tag}"),
            Estimate::exact(e.model3_limit),
        ));
    }
    let (first, last) = (&est[0], &est[est.len() - 1]);
    for (model, a, b) in [
        ("edmd", first.edmd, last.edmd),
        ("model2", first.model2, last.model2),
        ("model3", first.model3, last.model3),
    ] {
        stats.push(
            Statistic::new(
                format!(
                    "gamma_drop.{model}.{}_to_{}",
                    scene.sweep.tag(points[0].value),
                    scene.sweep.tag(points[points.len() - 1].value)
                ),
                a.minus(b),
            )
            .headline(),
        );
    }

    (stats, figure(scene, &points, &est))
}

/// Points of the closed-form curves.
const CURVE_POINTS: u64 = 80;

/// A series of estimates at the sweep values.
fn series_of(
    name: &str,
    label: &str,
    color: usize,
    mark: Mark,
    points: &[SweepPoint],
    e_ratio: f64,
    pick: impl Fn(usize) -> Estimate,
) -> Series {
    Series::new(
        name,
        label.to_string(),
        color,
        mark,
        points
            .iter()
            .enumerate()
            .map(|(k, p)| Point::new(p.value, pick(k)))
            .collect(),
    )
    .case(e_ratio)
}

/// Padded y range around every point and its error bar.
fn y_range(series: &[Series]) -> (f64, f64) {
    let (lo, hi) = series
        .iter()
        .flat_map(|s| &s.points)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.y - p.y_err), hi.max(p.y + p.y_err))
        });
    let pad = 0.08 * (hi - lo);
    (lo - pad, hi + 3.0 * pad)
}

/// Panel (a): gamma of the event-driven discs, model 2 (both pair
/// selections) and model 3 at the sweep values, and model 3's limit on a
/// fine grid over them (`x_log`: log spaced).
fn gamma_series(
    scene: &Scene,
    points: &[SweepPoint],
    est: &[PointEstimates],
    e_ratio: f64,
    x_log: bool,
) -> Vec<Series> {
    let sweep = &scene.sweep;
    let (x0, x1) = (points[0].value, points[points.len() - 1].value);
    let mut gamma = vec![
        series_of(
            "edmd",
            "event-driven discs, bulk",
            0,
            Mark::Circle,
            points,
            e_ratio,
            |k| est[k].edmd,
        ),
        series_of(
            "model2",
            "model 2 at the bulk q",
            1,
            Mark::Cross,
            points,
            e_ratio,
            |k| est[k].model2,
        ),
        series_of(
            "model2_relative_speed",
            "model 2, relative-speed pairs",
            3,
            Mark::Cross,
            points,
            e_ratio,
            |k| est[k].model2_relative_speed,
        ),
        series_of(
            "model3",
            "model 3 at the bulk q",
            2,
            Mark::Square,
            points,
            e_ratio,
            |k| est[k].model3,
        ),
    ];
    // The limit in closed form, on a fine grid over the swept values.
    let grid = Sweep {
        parameter: sweep.parameter,
        values: None,
        from: Some(x0),
        to: Some(x1),
        points: Some(CURVE_POINTS),
        spacing: Some(if x_log { Spacing::Log } else { Spacing::Linear }),
    };
    let limit = Series::new(
        "model3_limit",
        "model 3, q_avg → ∞".to_string(),
        2,
        Mark::Dotted,
        grid.points(&scene.physics)
            .iter()
            .map(|p| Point::exact(p.value, scene.model3_limit(p)))
            .collect(),
    )
    .case(e_ratio);
    gamma.push(limit);
    gamma
}

/// Panel (b): the mean q of the discs in the bulk, both species and each.
fn q_series(points: &[SweepPoint], est: &[PointEstimates], e_ratio: f64) -> Vec<Series> {
    vec![
        series_of(
            "q_bulk",
            "both species",
            0,
            Mark::Circle,
            points,
            e_ratio,
            |k| est[k].q,
        ),
        series_of(
            "q_bulk_a",
            "light discs a",
            3,
            Mark::Cross,
            points,
            e_ratio,
            |k| est[k].q_species[0],
        ),
        series_of(
            "q_bulk_b",
            "heavy discs b",
            4,
            Mark::Square,
            points,
            e_ratio,
            |k| est[k].q_species[1],
        ),
    ]
}

/// Panels (a) and (b) against the swept parameter.
fn figure(scene: &Scene, points: &[SweepPoint], est: &[PointEstimates]) -> FigureData {
    let sweep = &scene.sweep;
    let (x0, x1) = (points[0].value, points[points.len() - 1].value);
    let x_log = sweep.log_axis();
    let x_range = if x_log {
        (x0 / 1.3, x1 * 1.3)
    } else {
        let pad = 0.05 * (x1 - x0);
        (x0 - pad, x1 + pad)
    };
    // The heating case of every series: one for an eta or mass_b sweep;
    // an E_b/E_a sweep runs over several, so the CSV column is NaN there.
    let e_ratio = if points.iter().all(|p| p.ratio() == points[0].ratio()) {
        points[0].ratio()
    } else {
        f64::NAN
    };
    let gamma = gamma_series(scene, points, est, e_ratio, x_log);
    let range = y_range(&gamma);
    let q = q_series(points, est, e_ratio);
    let box_size = format!("{} x {} box", scene.system.lx, scene.system.lz);
    let panel = |id: &str, title: String, y_label: &str, series: Vec<Series>, y, legend| Panel {
        id: id.into(),
        title,
        x_label: sweep.parameter.label().into(),
        y_label: y_label.into(),
        x_log,
        y_log: false,
        x_range,
        y_range: y,
        series,
        notes: Vec::new(),
        legend,
        equal_aspect: false,
    };
    let q_range = y_range(&q);
    FigureData {
        target: SweepGamma::ID.into(),
        panels: vec![
            panel(
                "a",
                format!("(a) bulk γ, {box_size}, {} walls", scene.wall.name()),
                "γ = T_a / T_b",
                gamma,
                range,
                Legend::UpperRight,
            ),
            panel(
                "b",
                "(b) mean q of the discs in the bulk".into(),
                "q (collisions since the last wall)",
                q,
                (0.0, q_range.1),
                Legend::LowerRight,
            ),
        ],
    }
}
