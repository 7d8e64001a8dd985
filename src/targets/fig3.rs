//! Fig. 3: gamma against the number of collisions q since the last wall hit,
//! for all discs and for flights from one wall to the other, and the
//! distribution of the distance l from the last wall for ranges of q
//! (CONVENTIONS.md, "gamma(q) and the wall-to-wall subset", "P(l | q range)").

use super::common::{WallRecord, wall_statistics};
use crate::models::edmd::WallKind;
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::{QStats, WallEmissions};
use crate::output::{
    FigureData, Geometry, Legend, Mark, Panel, Point, Series, Statistic, geometry,
};
use crate::scene::event_driven::{NOMINAL_COLLISIONS_PER_SECOND, RunLengths, System, warmed_up};
use crate::scene::keys::{common, fig3 as keys};
use crate::scene::{ByQuality, FieldError, Physics, Quality, Validate, check};
use crate::seeds;
use crate::stats::{Estimate, MeanOfReplicas, RatioOfReplicaMeans, jackknife};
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
impl QRecord {
    /// The sums of two runs (two halves of one window, say).
    fn plus(&self, other: &QRecord) -> QRecord {
        let add = |a: &[Vec<[f64; 2]>; 2], b: &[Vec<[f64; 2]>; 2]| {
            [0, 1].map(|s| {
                a[s].iter()
                    .zip(&b[s])
                    .map(|(x, y)| [x[0] + y[0], x[1] + y[1]])
                    .collect()
            })
        };
        QRecord {
            all: add(&self.all, &other.all),
            wall_to_wall: add(&self.wall_to_wall, &other.wall_to_wall),
            l_hist: self
                .l_hist
                .iter()
                .zip(&other.l_hist)
                .map(|(a, b)| a.iter().zip(b).map(|(x, y)| x + y).collect())
                .collect(),
        }
    }
}

/// One run of one heating case: its sums in each half of the sampling
/// window, and what the walls emitted over the whole window.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fig3Run {
    halves: [QRecord; 2],
    walls: WallRecord,
}

type Record = Vec<Fig3Run>;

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
    /// Edges of the windows of q compared with the plateau to find where
    /// gamma(q) reaches it: window k is `onset_windows[k] <= q <
    /// onset_windows[k + 1]`; the last edge is the plateau's lower end. The
    /// window from just above the plateau to `q_max - 1` is compared too.
    onset_windows: Vec<usize>,
}

impl Validate for Scene {
    fn validate(&self) -> Result<(), FieldError> {
        self.physics.validate("physics")?;
        self.system.validate(&self.physics)?;
        let q = &self.q;
        keys::Q_MAX.check(q.q_max)?;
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
        check(
            "q.onset_windows",
            format!("{:?}", q.onset_windows),
            q.onset_windows.len() >= 2
                && q.onset_windows.windows(2).all(|w| w[0] < w[1])
                && q.onset_windows.last() == Some(&q.plateau[0])
                && q.plateau[1] + 1 < q.q_max,
            "an increasing list of at least two edges ending at q.plateau's lower end, \
             with q.plateau's upper end below q_max - 1",
        )?;
        keys::L_BIN.check(q.l_bin)?;
        check(
            "q.l_ratio",
            q.l_ratio,
            self.physics.energy_ratios.contains(&q.l_ratio),
            "one of physics.energy_ratios",
        )?;
        common::SAMPLE_INTERVAL.check(self.sample_interval)?;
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
    type Outcome = Fig3Run;

    fn jobs(scene: &Scene, _: Quality, replica: u64) -> Vec<Job> {
        (0..scene.physics.energy_ratios.len())
            .map(|case| Job { case, replica })
            .collect()
    }

    fn work(scene: &Scene, quality: Quality, _: &Job) -> u64 {
        let (warm, sample) = scene.quality.get(quality).collisions(&scene.system);
        warm + sample
    }

    /// The sampling window runs in two halves, each with its own sums (the
    /// stationarity check); the walls are watched over the whole window.
    /// One observer watches both halves, so that a flight crossing from the
    /// first into the second keeps its first samples (`QStats::take_sums`).
    fn run(scene: &Scene, quality: Quality, job: &Job) -> Result<Fig3Run> {
        let (warm, sample) = scene.quality.get(quality).collisions(&scene.system);
        let ratio = scene.physics.energy_ratios[job.case];
        let cfg = scene.system.config(&scene.physics, scene.wall, ratio);
        let path = [job.case as u64, job.replica];
        let mut sim = warmed_up(&cfg, seeds::rng(scene.seed, &path), warm)?;
        let q = &scene.q;
        let start = sim.time();
        let mut walls = WallEmissions::default();
        let mut obs = QStats::new(
            cfg.n_total(),
            q.q_max,
            q.p_l_q_bounds.clone(),
            q.l_bin,
            cfg.lz,
            scene.sample_interval,
        );
        sim.run(Stop::Collisions(sample / 2), &mut (&mut obs, &mut walls))?;
        let first = obs.take_sums().into();
        sim.run(
            Stop::Collisions(sample - sample / 2),
            &mut (&mut obs, &mut walls),
        )?;
        Ok(Fig3Run {
            halves: [first, obs.into()],
            walls: WallRecord::new(walls, sim.time() - start),
        })
    }

    fn finish(
        scene: &Scene,
        _: Quality,
        records: &[Record],
    ) -> Result<(Vec<Statistic>, FigureData)> {
        Ok(finish(scene, records))
    }

    fn geometry(scene: &Scene) -> Geometry {
        let q = &scene.q;
        let list = |v: &[usize]| v.iter().map(|&x| x as f64).collect::<Vec<_>>().into();
        geometry([
            ("lz", scene.system.lz.into()),
            ("q_max", (q.q_max as f64).into()),
            ("plateau", list(&q.plateau)),
            ("onset_windows", list(&q.onset_windows)),
            (
                "p_l_q_bounds",
                q.p_l_q_bounds
                    .iter()
                    .map(|&x| f64::from(x))
                    .collect::<Vec<_>>()
                    .into(),
            ),
            ("l_bin", q.l_bin.into()),
            ("l_ratio", q.l_ratio.into()),
            ("energy_ratios", scene.physics.energy_ratios.clone().into()),
        ])
    }
}

/// The windows of q compared with the plateau, `(lo, hi)` inclusive: those
/// of `q.onset_windows`, then the one above the plateau up to `q_max - 1`
/// (`q_max` pools every larger q).
fn onset_windows(q: &QSettings) -> Vec<(usize, usize)> {
    let mut w: Vec<(usize, usize)> = q
        .onset_windows
        .windows(2)
        .map(|e| (e[0], e[1] - 1))
        .collect();
    w.push((q.plateau[1] + 1, q.q_max - 1));
    w
}

/// gamma(q) pooled over each onset window minus the plateau gamma, from the
/// same replicas (jackknife error): where gamma(q) reaches its plateau
/// (CONVENTIONS.md, "gamma(q) and the wall-to-wall subset").
fn onset_statistics(runs: &[&QRecord], q: &QSettings, tag: &str) -> Vec<Statistic> {
    let gamma = |rs: &[usize], lo: usize, hi: usize| {
        let mean = |s: usize| -> f64 {
            rs.iter()
                .map(|&r| {
                    let [count, energy] = QStats::pooled(&runs[r].all, s, lo, hi);
                    energy / count
                })
                .sum()
        };
        mean(0) / mean(1)
    };
    let [plo, phi] = q.plateau;
    onset_windows(q)
        .into_iter()
        .map(|(lo, hi)| {
            Statistic::new(
                format!("gamma_q_window_minus_plateau.{tag}.q_{lo}_{hi}"),
                jackknife(runs.len(), |rs| gamma(rs, lo, hi) - gamma(rs, plo, phi)),
            )
        })
        .collect()
}

/// The peak of P(l) and its full width at half maximum from the pooled
/// histogram `counts` of the replicas `rs`, in units of `l_bin`: the centre
/// of the highest bin, and the span from the first to the last bin at or
/// above half its height.
fn peak_and_width(hists: &[&Vec<f64>], rs: &[usize], l_bin: f64) -> (f64, f64) {
    let nb = hists[0].len();
    let pooled: Vec<f64> = (0..nb)
        .map(|b| rs.iter().map(|&r| hists[r][b]).sum())
        .collect();
    let (mode, top) =
        pooled.iter().enumerate().fold(
            (0, f64::NEG_INFINITY),
            |(m, t), (b, &c)| if c > t { (b, c) } else { (m, t) },
        );
    let above: Vec<usize> = (0..nb).filter(|&b| pooled[b] >= 0.5 * top).collect();
    let width = (above.last().unwrap_or(&mode) - above.first().unwrap_or(&mode) + 1) as f64;
    ((mode as f64 + 0.5) * l_bin, width * l_bin)
}

/// gamma pooled over `lo <= q <= hi` of the sums `pick` of every replica.
fn plateau_of(
    runs: &[&QRecord],
    lo: usize,
    hi: usize,
    pick: fn(&QRecord) -> &[Vec<[f64; 2]>; 2],
) -> Estimate {
    gamma_of(runs, |s| {
        [
            QStats::pooled(pick(s), 0, lo, hi),
            QStats::pooled(pick(s), 1, lo, hi),
        ]
    })
}

/// Every statistic of the replicas `records`, and the figure.
fn finish(scene: &Scene, records: &[Record]) -> (Vec<Statistic>, FigureData) {
    let ratios = &scene.physics.energy_ratios;
    let q = &scene.q;
    let whole: Vec<Vec<QRecord>> = records
        .iter()
        .map(|r| {
            r.iter()
                .map(|run| run.halves[0].plus(&run.halves[1]))
                .collect()
        })
        .collect();
    let cases: Vec<Vec<&QRecord>> = (0..ratios.len())
        .map(|c| whole.iter().map(|r| &r[c]).collect())
        .collect();

    let mut stats = Vec::new();
    let mut gamma_series = Vec::new();
    for (c, &r) in ratios.iter().enumerate() {
        let runs = cases[c].as_slice();
        stats.extend(plateau_statistics(scene, records, runs, c));
        for (name, subset, mark) in [
            ("all", false, Mark::Solid),
            ("wall_to_wall", true, Mark::Dotted),
        ] {
            let (s, points) = gamma_q(runs, q, subset, &format!("{name}.ratio_{r}"));
            stats.extend(s);
            gamma_series.push(
                Series::new(
                    format!("gamma_q_{name}"),
                    format!(
                        "E_b/E_a = {r}{}",
                        if subset { ", wall to wall" } else { "" }
                    ),
                    c,
                    mark,
                    points,
                )
                .case(r),
            );
        }
    }

    // P(l | q range) for one heating case.
    let lc = ratios
        .iter()
        .position(|&r| r == q.l_ratio)
        .expect("validated");
    let mut l_series = Vec::new();
    let mut l_top: f64 = 0.0;
    for k in 0..q.p_l_q_bounds.len() - 1 {
        let (s, series, top) = p_l(scene, &cases[lc], k);
        stats.extend(s);
        l_series.push(series);
        l_top = l_top.max(top);
    }
    (stats, figure(scene, gamma_series, l_series, l_top))
}

/// The plateau and wall statistics of heating case `c`, whose replicas'
/// whole-window sums are `runs`.
fn plateau_statistics(
    scene: &Scene,
    records: &[Record],
    runs: &[&QRecord],
    c: usize,
) -> Vec<Statistic> {
    let r = scene.physics.energy_ratios[c];
    let q = &scene.q;
    let [lo, hi] = q.plateau;
    let plateau = plateau_of(runs, lo, hi, |s| &s.all);
    let plateau_w2w = plateau_of(runs, lo, hi, |s| &s.wall_to_wall);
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
    let mut stats = Vec::new();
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
    let halves: [Vec<&QRecord>; 2] =
        [0, 1].map(|h| records.iter().map(|r| &r[c].halves[h]).collect());
    for (name, pick) in [
        (
            "plateau_gamma",
            (|s| &s.all) as fn(&QRecord) -> &[Vec<[f64; 2]>; 2],
        ),
        ("plateau_gamma_wall_to_wall", |s| &s.wall_to_wall),
    ] {
        let [first, second] = [0, 1].map(|h| plateau_of(&halves[h], lo, hi, pick));
        stats.push(Statistic::new(
            format!("stationarity_z.{name}.{tag}"),
            first.stationarity_z(second),
        ));
    }
    // gamma of the discs that have not collided since their last wall
    // hit. Where E_b/E_a = m_b/m_a both species leave the walls with the
    // same velocity law, and a flight's length does not depend on the
    // mass, so gamma(q = 0) is m_a/m_b exactly.
    let q0 = gamma_of(runs, |s| [s.all[0][0], s.all[1][0]]);
    stats.push(Statistic::new(format!("gamma_q0.{tag}"), q0).headline());
    let [ma, mb] = [scene.physics.mass_a, scene.physics.mass_b];
    if r * scene.physics.energy_a / mb == scene.physics.energy_a / ma {
        stats.push(Statistic::new(
            format!("gamma_q0_exact.{tag}"),
            Estimate::exact(ma / mb),
        ));
    }
    let walls: Vec<&WallRecord> = records.iter().map(|rec| &rec[c].walls).collect();
    stats.extend(wall_statistics(
        &walls,
        scene.wall,
        scene.physics.mixture(r).energy,
        &tag,
    ));
    let w2w = Statistic::new(format!("plateau_gamma_wall_to_wall.{tag}"), plateau_w2w);
    stats.push(w2w.headline());
    stats.push(Statistic::new(format!("wall_to_wall_minus_all.{tag}"), diff.estimate()).headline());
    stats.extend(onset_statistics(runs, q, &tag));
    stats
}

/// gamma(q) of every disc, or of the wall-to-wall flights (`subset`), at
/// each q: the statistics `gamma_q.<tag>.q_<k>` and the points drawn. The
/// last bin pools every q >= q_max: a statistic, not a point at q = q_max.
fn gamma_q(
    runs: &[&QRecord],
    q: &QSettings,
    subset: bool,
    tag: &str,
) -> (Vec<Statistic>, Vec<Point>) {
    let mut stats = Vec::new();
    let mut points = Vec::new();
    for k in 0..=q.q_max {
        let g = gamma_of(runs, |s| {
            let sums = if subset { &s.wall_to_wall } else { &s.all };
            [sums[0][k], sums[1][k]]
        });
        if !(g.value.is_finite() && g.stderr.is_finite()) {
            continue;
        }
        if k == q.q_max {
            stats.push(Statistic::new(format!("gamma_q.{tag}.q_{k}_plus"), g));
            continue;
        }
        stats.push(Statistic::new(format!("gamma_q.{tag}.q_{k}"), g));
        points.push(Point::new(k as f64, g));
    }
    (stats, points)
}

/// P(l) for q range `k` of the heating case whose replicas' sums are
/// `runs`, normalised to a density: its statistics (mean, mode and width
/// of l), its series, and the top of its error bars.
fn p_l(scene: &Scene, runs: &[&QRecord], k: usize) -> (Vec<Statistic>, Series, f64) {
    let q = &scene.q;
    let mut stats = Vec::new();
    let mut l_top: f64 = 0.0;
    let nb = runs[0].l_hist[k].len();
    let total: f64 = runs.iter().map(|s| s.l_hist[k].iter().sum::<f64>()).sum();
    let mut mean_l = MeanOfReplicas::new();
    for s in runs {
        let t: f64 = s.l_hist[k].iter().sum();
        let m: f64 = s.l_hist[k]
            .iter()
            .enumerate()
            .map(|(b, c)| (b as f64 + 0.5) * q.l_bin * c)
            .sum();
        mean_l.push(m / t);
    }
    let (q0, q1) = (q.p_l_q_bounds[k], q.p_l_q_bounds[k + 1]);
    let open_ended = k + 2 == q.p_l_q_bounds.len() && q1 as usize > 100 * q.q_max;
    let (label, range) = if open_ended {
        (format!("q ≥ {q0}"), format!("q_{q0}_plus"))
    } else {
        (format!("{q0} ≤ q < {q1}"), format!("q_{q0}_{q1}"))
    };
    let range_tag = format!(
        "ratio_{}.q_{}_{}",
        q.l_ratio,
        q.p_l_q_bounds[k],
        q.p_l_q_bounds[k + 1]
    );
    stats.push(Statistic::new(
        format!("mean_l.{range_tag}"),
        mean_l.estimate(),
    ));
    let hists: Vec<&Vec<f64>> = runs.iter().map(|s| &s.l_hist[k]).collect();
    let n = hists.len();
    stats.push(Statistic::new(
        format!("mode_l.{range_tag}"),
        jackknife(n, |rs| peak_and_width(&hists, rs, q.l_bin).0),
    ));
    stats.push(Statistic::new(
        format!("fwhm_l.{range_tag}"),
        jackknife(n, |rs| peak_and_width(&hists, rs, q.l_bin).1),
    ));
    // A disc's centre is at least d/2 from either wall, so bins wholly
    // outside [d/2, Lz - d/2] are empty by construction: not drawn.
    let half = 0.5;
    let points: Vec<Point> = (0..nb)
        .filter(|&b| {
            let (l0, l1) = (b as f64 * q.l_bin, (b + 1) as f64 * q.l_bin);
            l1 > half && l0 < scene.system.lz - half
        })
        .map(|b| {
            // The density in bin b: a ratio of replica means (counts in
            // the bin over the replica's total times the bin width).
            let p = RatioOfReplicaMeans::of(runs.iter().map(|s| {
                let t: f64 = s.l_hist[k].iter().sum();
                (s.l_hist[k][b], t * q.l_bin)
            }));
            let c: f64 = runs.iter().map(|s| s.l_hist[k][b]).sum();
            let y = c / (total * q.l_bin);
            debug_assert!((y - p.value).abs() <= 1e-12 * y.abs().max(1.0));
            l_top = l_top.max(y + p.stderr);
            Point::new(
                (b as f64 + 0.5) * q.l_bin,
                Estimate {
                    value: y,
                    stderr: p.stderr,
                },
            )
        })
        .collect();
    let series = Series::new(format!("p_l.{range}"), label, k, Mark::Solid, points);
    (stats, series.case(q.l_ratio), l_top)
}

/// Panel (a), gamma(q) of every case, and panel (b), P(l) of the q ranges
/// (`l_top`, the top of its error bars, sets its y range).
fn figure(
    scene: &Scene,
    gamma_series: Vec<Series>,
    l_series: Vec<Series>,
    l_top: f64,
) -> FigureData {
    let q = &scene.q;
    let panels = vec![
        Panel {
            id: "a".into(),
            title: format!("(a) γ against q, {} walls", scene.wall.name()),
            x_label: "q (collisions since the last wall)".into(),
            y_label: "γ(q) = T_a / T_b".into(),
            x_log: false,
            y_log: false,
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
            y_log: false,
            x_range: (0.0, scene.system.lz),
            y_range: (0.0, 1.15 * l_top),
            series: l_series,
            notes: Vec::new(),
            legend: Legend::UpperRight,
            equal_aspect: false,
        },
    ];
    FigureData {
        target: Fig3::ID.into(),
        panels,
    }
}
