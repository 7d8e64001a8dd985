//! Fig. 3: gamma against the number of collisions q since the last wall hit,
//! for all discs and for flights from one wall to the other, and the
//! distribution of the distance l from the last wall for ranges of q
//! (CONVENTIONS.md, "gamma(q) and the wall-to-wall subset", "P(l | q range)").

use crate::models::edmd::WallKind;
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::QStats;
use crate::output::{FigureData, Legend, Mark, Panel, Point, Series, Statistic};
use crate::scene::event_driven::{NOMINAL_COLLISIONS_PER_SECOND, RunLengths, System, warmed_up};
use crate::scene::{ByQuality, FieldError, Physics, Quality, Validate, check, check_positive};
use crate::seeds;
use crate::stats::{Estimate, MeanOfReplicas, RatioOfReplicaMeans};
use crate::target::{Figure, scene_file};
use anyhow::Result;
use serde::{Deserialize, Serialize};

/// Fig. 3. A replica index stands for one run of every heating case.
pub(crate) struct Fig3;

/// The sums of one run's [`QStats`] that the estimates need.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct QRecord {
    all: [Vec<[f64; 2]>; 2],
    wall_to_wall: [Vec<[f64; 2]>; 2],
    l_hist: Vec<Vec<f64>>,
}

impl From<QStats> for QRecord {
    fn from(q: QStats) -> Self {
        Self {
            all: q.all,
            wall_to_wall: q.wall_to_wall,
            l_hist: q.l_hist,
        }
    }
}

/// One replica index's record: the sums of each heating case.
type Record = Vec<QRecord>;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Scene {
    target: String,
    seed: u64,
    physics: Physics,
    system: System,
    wall: WallKind,
    q: QSettings,
    sample_interval: f64,
    quality: ByQuality<RunLengths>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct QSettings {
    /// Largest q drawn.
    q_max: usize,
    /// The plateau window `[lo, hi]` of q.
    plateau: [usize; 2],
    /// Bounds of the q ranges of the P(l) panel: range k is
    /// `p_l_q_bounds[k] <= q < p_l_q_bounds[k + 1]`.
    p_l_q_bounds: Vec<u32>,
    /// Width of the l bins.
    l_bin: f64,
    /// The heating case drawn in the P(l) panel.
    l_ratio: f64,
}

impl Validate for Scene {
    fn validate(&self) -> Result<(), FieldError> {
        self.physics.validate("physics")?;
        self.system.validate(&self.physics)?;
        let q = &self.q;
        check("q.q_max", q.q_max, q.q_max >= 2, "whole numbers >= 2")?;
        check(
            "q.plateau",
            format!("{:?}", q.plateau),
            q.plateau[0] <= q.plateau[1] && q.plateau[1] <= q.q_max,
            "[lo, hi] with lo <= hi <= q_max",
        )?;
        check(
            "q.p_l_q_bounds",
            format!("{:?}", q.p_l_q_bounds),
            q.p_l_q_bounds.len() >= 2 && q.p_l_q_bounds.windows(2).all(|w| w[0] < w[1]),
            "an increasing list of at least two bounds",
        )?;
        check_positive("q.l_bin", q.l_bin)?;
        check(
            "q.l_ratio",
            q.l_ratio,
            self.physics.energy_ratios.contains(&q.l_ratio),
            "one of physics.energy_ratios",
        )?;
        check_positive("sample_interval", self.sample_interval)?;
        RunLengths::validate_all(&self.quality)
    }
}

scene_file!(Scene);

fn gamma_of(stats: &[&QRecord], pick: impl Fn(&QRecord) -> [[f64; 2]; 2]) -> Estimate {
    RatioOfReplicaMeans::gamma(stats.iter().map(|s| {
        let [a, b] = pick(s);
        [a[1] / a[0], b[1] / b[0]]
    }))
}

/// One run: heating case `case`, replica `replica`.
pub struct Job {
    case: usize,
    replica: u64,
}

impl Figure for Fig3 {
    const ID: &'static str = "fig3";
    const DESCRIPTION: &'static str =
        "gamma(q) for all discs and wall-to-wall flights, P(l | q) (event-driven)";
    const WORK_PER_SECOND: f64 = NOMINAL_COLLISIONS_PER_SECOND;
    type Scene = Scene;
    type Job = Job;
    type Outcome = QRecord;

    fn jobs(scene: &Scene, _: Quality, replica: u64) -> Vec<Job> {
        (0..scene.physics.energy_ratios.len())
            .map(|case| Job { case, replica })
            .collect()
    }

    fn work(scene: &Scene, quality: Quality, _: &Job) -> u64 {
        let (warm, sample) = scene
            .quality
            .get(quality)
            .collisions(scene.system.n_total());
        warm + sample
    }

    fn run(scene: &Scene, quality: Quality, job: &Job) -> Result<QRecord> {
        let (warm, sample) = scene
            .quality
            .get(quality)
            .collisions(scene.system.n_total());
        let ratio = scene.physics.energy_ratios[job.case];
        let cfg = scene.system.config(&scene.physics, scene.wall, ratio);
        let path = [job.case as u64, job.replica];
        let mut sim = warmed_up(&cfg, seeds::rng(scene.seed, &path), warm)?;
        let q = &scene.q;
        let mut obs = QStats::new(
            cfg.n_total(),
            q.q_max,
            q.p_l_q_bounds.clone(),
            q.l_bin,
            cfg.lz,
            scene.sample_interval,
        );
        sim.run(Stop::Collisions(sample), &mut obs)?;
        Ok(obs.into())
    }

    fn finish(
        scene: &Scene,
        _: Quality,
        records: &[Record],
    ) -> Result<(Vec<Statistic>, FigureData)> {
        Ok(finish(scene, records))
    }
}

fn finish(scene: &Scene, records: &[Record]) -> (Vec<Statistic>, FigureData) {
    let ratios = &scene.physics.energy_ratios;
    let q = &scene.q;
    let cases: Vec<Vec<&QRecord>> = (0..ratios.len())
        .map(|c| records.iter().map(|r| &r[c]).collect())
        .collect();
    let case = |c: usize| cases[c].as_slice();
    let [lo, hi] = q.plateau;

    let mut stats = Vec::new();
    let mut gamma_series = Vec::new();
    for (c, &r) in ratios.iter().enumerate() {
        let runs = case(c);
        let plateau = gamma_of(runs, |s| {
            [
                QStats::pooled(&s.all, 0, lo, hi),
                QStats::pooled(&s.all, 1, lo, hi),
            ]
        });
        let plateau_w2w = gamma_of(runs, |s| {
            [
                QStats::pooled(&s.wall_to_wall, 0, lo, hi),
                QStats::pooled(&s.wall_to_wall, 1, lo, hi),
            ]
        });
        // Paired difference: both come from the same replicas.
        let mut diff = MeanOfReplicas::new();
        for &s in runs {
            let g = |sums: &[Vec<[f64; 2]>; 2]| {
                let (a, b) = (
                    QStats::pooled(sums, 0, lo, hi),
                    QStats::pooled(sums, 1, lo, hi),
                );
                (a[1] / a[0]) / (b[1] / b[0])
            };
            diff.push(g(&s.wall_to_wall) - g(&s.all));
        }
        let tag = format!("ratio_{r}");
        // The species' mean energies on the plateau: set by the balance of
        // heating and dissipation, so they move with eta much more than gamma.
        for (sp, name) in [(0, "a"), (1, "b")] {
            let mut e = MeanOfReplicas::new();
            for s in runs {
                let [count, energy] = QStats::pooled(&s.all, sp, lo, hi);
                e.push(energy / count);
            }
            stats.push(Statistic::new(
                format!("plateau_energy_{name}.{tag}"),
                e.estimate(),
            ));
        }
        stats.push(Statistic::new(format!("plateau_gamma.{tag}"), plateau).headline());
        stats.push(
            Statistic::new(format!("plateau_gamma_wall_to_wall.{tag}"), plateau_w2w).headline(),
        );
        stats.push(
            Statistic::new(format!("wall_to_wall_minus_all.{tag}"), diff.estimate()).headline(),
        );
        for (name, subset, mark) in [
            ("all", false, Mark::Solid),
            ("wall_to_wall", true, Mark::Dotted),
        ] {
            let mut points = Vec::new();
            for k in 0..=q.q_max {
                let g = gamma_of(runs, |s| {
                    let sums = if subset { &s.wall_to_wall } else { &s.all };
                    [sums[0][k], sums[1][k]]
                });
                if g.value.is_finite() && g.stderr.is_finite() {
                    stats.push(Statistic::new(format!("gamma_q.{name}.{tag}.q_{k}"), g));
                    points.push(Point {
                        x: k as f64,
                        y: g.value,
                        y_err: g.stderr,
                    });
                }
            }
            gamma_series.push(Series {
                name: format!("gamma_q_{name}"),
                label: Some(format!(
                    "E_b/E_a = {r}{}",
                    if subset { ", wall to wall" } else { "" }
                )),
                e_ratio: r,
                color: c,
                mark,
                points,
            });
        }
    }

    // P(l | q range) for one heating case, normalised to a density.
    let lc = ratios
        .iter()
        .position(|&r| r == q.l_ratio)
        .expect("validated");
    let mut l_series = Vec::new();
    let mut l_top: f64 = 0.0;
    for k in 0..q.p_l_q_bounds.len() - 1 {
        let nb = case(lc)[0].l_hist[k].len();
        let total: f64 = case(lc)
            .iter()
            .map(|s| s.l_hist[k].iter().sum::<f64>())
            .sum();
        let mut mean_l = MeanOfReplicas::new();
        for s in case(lc) {
            let t: f64 = s.l_hist[k].iter().sum();
            let m: f64 = s.l_hist[k]
                .iter()
                .enumerate()
                .map(|(b, c)| (b as f64 + 0.5) * q.l_bin * c)
                .sum();
            mean_l.push(m / t);
        }
        let (q0, q1) = (q.p_l_q_bounds[k], q.p_l_q_bounds[k + 1]);
        let label = if k + 2 == q.p_l_q_bounds.len() && q1 as usize > 100 * q.q_max {
            format!("q ≥ {q0}")
        } else {
            format!("{q0} ≤ q < {q1}")
        };
        stats.push(Statistic::new(
            format!(
                "mean_l.ratio_{}.q_{}_{}",
                q.l_ratio,
                q.p_l_q_bounds[k],
                q.p_l_q_bounds[k + 1]
            ),
            mean_l.estimate(),
        ));
        let points: Vec<Point> = (0..nb)
            .map(|b| {
                let c: f64 = case(lc).iter().map(|s| s.l_hist[k][b]).sum();
                let y = c / (total * q.l_bin);
                l_top = l_top.max(y);
                Point {
                    x: (b as f64 + 0.5) * q.l_bin,
                    y,
                    y_err: 0.0,
                }
            })
            .collect();
        l_series.push(Series {
            name: "p_l".into(),
            label: Some(label),
            e_ratio: q.l_ratio,
            color: k,
            mark: Mark::Solid,
            points,
        });
    }

    let panels = vec![
        Panel {
            id: "a".into(),
            title: format!("(a) γ against q, {} walls", scene.wall.name()),
            x_label: "q (collisions since the last wall)".into(),
            y_label: "γ(q) = T_a / T_b".into(),
            x_log: false,
            x_range: (0.0, q.q_max as f64),
            y_range: (0.0, 1.15),
            series: gamma_series,
            notes: Vec::new(),
            legend: Legend::LowerRight,
            equal_aspect: false,
        },
        Panel {
            id: "b".into(),
            title: format!("(b) P(l) for ranges of q, E_b/E_a = {}", q.l_ratio),
            x_label: "l / d (distance from the last wall)".into(),
            y_label: "P(l)".into(),
            x_log: false,
            x_range: (0.0, scene.system.lz),
            y_range: (0.0, 1.15 * l_top),
            series: l_series,
            notes: Vec::new(),
            legend: Legend::UpperRight,
            equal_aspect: false,
        },
    ];
    (
        stats,
        FigureData {
            target: Fig3::ID.into(),
            panels,
        },
    )
}
