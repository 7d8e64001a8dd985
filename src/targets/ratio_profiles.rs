//! The ratio-profile figures (Figs. 1 and 2): temperature-ratio and
//! density-ratio profiles across the box from the event-driven engine
//! (CONVENTIONS.md, "Profiles and binning", "Bulk and centre gamma"). One
//! implementation serves both; a `ProfileBox` names the figure and its
//! scene sets the box.

use super::common::{WallRecord, wall_statistics};
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::{ProfileSums, WallEmissions, profile};
use crate::models::edmd::{Config, WallKind};
use crate::output::{
    FigureData, Geometry, Legend, Mark, Panel, Point, Series, Statistic, geometry,
};
use crate::scene::event_driven::{
    NOMINAL_COLLISIONS_PER_SECOND, RunLengths, Sampling, System, warmed_up,
};
use crate::scene::{
    ByQuality, FieldError, Physics, Quality, Validate, check, keys::ratio_profiles as keys,
};
use crate::seeds::{self, ReplicaRng};
use crate::stats::{Estimate, RatioOfReplicaMeans, jackknife};
use crate::target::{Figure, scene_file};
use anyhow::Result;
use serde::{Deserialize, Serialize};
use std::marker::PhantomData;

/// Names one ratio-profile figure.
pub(crate) trait ProfileBox: Sync + 'static {
    /// The target id.
    const ID: &'static str;
    /// One-line description.
    const DESCRIPTION: &'static str;
}

/// The ratio-profile figure of box `B`. A replica index stands for one run
/// of every (wall form, heating case).
pub(crate) struct RatioProfiles<B>(PhantomData<B>);

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Scene {
    target: String,
    seed: u64,
    physics: Physics,
    system: System,
    /// Wall forms: the first is the paper's, the others labelled variants.
    walls: Vec<WallKind>,
    profile: ProfileSettings,
    quality: ByQuality<RunLengths>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ProfileSettings {
    bins: u64,
    sampling: SamplingKind,
    /// Time between snapshots (snapshots only).
    #[serde(default)]
    sample_interval: Option<f64>,
}

/// The scene's `profile.sampling` (CONVENTIONS.md, "Sampling"; the choice
/// is measured in the engineering report, "Sampling strategy").
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(rename_all = "snake_case")]
enum SamplingKind {
    TimeAverage,
    Snapshots,
}

impl ProfileSettings {
    fn validate(&self) -> Result<(), FieldError> {
        keys::BINS.check(self.bins)?;
        match (self.sampling, self.sample_interval) {
            (SamplingKind::Snapshots, Some(dt)) => keys::SAMPLE_INTERVAL.check(dt),
            (SamplingKind::Snapshots, None) => check(
                "profile.sample_interval",
                "(absent)",
                false,
                "(0, inf), required with `sampling: snapshots`",
            ),
            (SamplingKind::TimeAverage, Some(dt)) => check(
                "profile.sample_interval",
                dt,
                false,
                "absent with `sampling: time_average` (it has no interval)",
            ),
            (SamplingKind::TimeAverage, None) => Ok(()),
        }
    }

    /// The validated sampling.
    fn sampling(&self) -> Sampling {
        match (self.sampling, self.sample_interval) {
            (SamplingKind::Snapshots, Some(dt)) => Sampling::Snapshots(dt),
            _ => Sampling::TimeAverage,
        }
    }
}

impl Validate for Scene {
    fn validate(&self) -> Result<(), FieldError> {
        self.physics.validate("physics")?;
        self.system.validate(&self.physics)?;
        keys::WALLS.require("walls", "[]", !self.walls.is_empty())?;
        self.profile.validate()?;
        RunLengths::validate_all(&self.quality)
    }
}

scene_file!(Scene);

/// The sums of one run's profile that the estimates need (see [`ProfileSums`]).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ProfileRecord {
    count: [Vec<f64>; 2],
    energy: [Vec<f64>; 2],
    bulk: [[f64; 2]; 2],
}

impl ProfileRecord {
    /// Profile bins.
    pub(crate) fn bins(&self) -> usize {
        self.count[0].len()
    }

    /// The sums of two runs (two halves of one window, say).
    pub(crate) fn plus(&self, other: &ProfileRecord) -> ProfileRecord {
        ProfileRecord {
            count: profile::add_bins(&self.count, &other.count),
            energy: profile::add_bins(&self.energy, &other.energy),
            bulk: [0, 1].map(|s| [0, 1].map(|k| self.bulk[s][k] + other.bulk[s][k])),
        }
    }
}

/// One run of one (wall, case): its profile in each half of the sampling
/// window, and what the walls emitted over the whole window.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileRun {
    pub(crate) halves: [ProfileRecord; 2],
    pub(crate) walls: WallRecord,
}

impl ProfileRun {
    /// The sums of the whole window.
    pub(crate) fn whole(&self) -> ProfileRecord {
        self.halves[0].plus(&self.halves[1])
    }
}

impl From<ProfileSums> for ProfileRecord {
    fn from(p: ProfileSums) -> Self {
        Self {
            count: p.count,
            energy: p.energy,
            bulk: p.bulk,
        }
    }
}

/// One replica index's record: the sums of each (wall, case), in that
/// nesting order.
type Record = Vec<ProfileRun>;

/// One run of box `cfg` from `rng`: `warm` collisions of warm-up, then
/// `sample` collisions in two halves, each profiled on its own in `bins`
/// bins (their comparison is the stationarity check), with the walls
/// watched over the whole window.
pub(crate) fn profile_run(
    cfg: &Config,
    rng: ReplicaRng,
    (warm, sample): (u64, u64),
    bins: usize,
    sampling: Sampling,
) -> Result<ProfileRun> {
    let mut sim = warmed_up(cfg, rng, warm)?;
    let start = sim.time();
    let mut walls = WallEmissions::default();
    let first = sample / 2;
    let halves = [first, sample - first].map(|n| {
        sampling
            .run_with(&mut sim, Stop::Collisions(n), bins, &mut walls)
            .map(ProfileRecord::from)
    });
    let [a, b] = halves;
    Ok(ProfileRun {
        halves: [a?, b?],
        walls: WallRecord::new(walls, sim.time() - start),
    })
}

/// Per-bin and pooled estimates of one (wall, ratio) case.
pub(crate) struct CaseEstimates {
    pub(crate) gamma: Vec<Estimate>,
    pub(crate) density_ratio: Vec<Estimate>,
    /// Each species' temperature (mean kinetic energy per disc) by bin.
    temperature: [Vec<Estimate>; 2],
    /// Each species' share of its discs found in each bin.
    bin_share: [Vec<Estimate>; 2],
    /// The mean of gamma(z) over the bins of the central half.
    pub(crate) bulk_gamma: Estimate,
    /// The mean of gamma(z) over the bins within `CENTRE_HALF_WIDTH` of
    /// the mid-plane.
    pub(crate) centre_gamma: Estimate,
    /// The pooled central-half ratio: each species' mean energy over every
    /// disc found in the central half (weighted by its own density).
    pub(crate) pooled_central_gamma: Estimate,
    wall_gamma: Estimate,
    wall_density_ratio: Estimate,
    centre_density_ratio: Estimate,
}

/// The quantities the wall and bulk verdicts judge, each a function of the
/// same replicas' sums with a jackknife error (CONVENTIONS.md, "Bulk and
/// centre gamma").
struct ProfileShape {
    /// Mean gamma(z) of the inner central-half bins minus that of the outer
    /// ones (`profile::central_half_split`): positive for a dome.
    bulk_dome: Estimate,
    /// The bulk gamma minus the wall gamma: the change from the walls in.
    wall_to_bulk_change: Estimate,
    /// `bulk_dome / wall_to_bulk_change`.
    dome_over_change: Estimate,
    /// `|bulk - E_a/E_b| - |wall - E_a/E_b|`: positive where the wall gamma
    /// lies nearer the heating ratio than the bulk gamma does.
    wall_nearer: Estimate,
}

impl ProfileShape {
    fn of(profiles: &[&ProfileRecord], lz: f64, heating_ratio: f64) -> Self {
        let bins = profiles[0].bins();
        let (inner, outer) = profile::central_half_split(lz, bins);
        let bulk = profile::central_half_bins(lz, bins);
        let walls = [0, bins - 1];
        // The figures' estimators on a subset of replicas: the mean over
        // bins of the ratio of replica-mean temperatures, and the ratio of
        // replica-mean energies pooled over the wall bins.
        let mean_of_gamma = |rs: &[usize], ks: &[usize]| {
            ks.iter()
                .map(|&k| {
                    let t = |s: usize| -> f64 {
                        rs.iter()
                            .map(|&r| profiles[r].energy[s][k] / profiles[r].count[s][k])
                            .sum()
                    };
                    t(0) / t(1)
                })
                .sum::<f64>()
                / ks.len() as f64
        };
        let wall_gamma = |rs: &[usize]| {
            let e = |s: usize| -> f64 {
                rs.iter()
                    .map(|&r| mean_energy(profiles[r], s, &walls))
                    .sum()
            };
            e(0) / e(1)
        };
        let n = profiles.len();
        let dome = |rs: &[usize]| mean_of_gamma(rs, &inner) - mean_of_gamma(rs, &outer);
        let change = |rs: &[usize]| mean_of_gamma(rs, &bulk) - wall_gamma(rs);
        Self {
            bulk_dome: jackknife(n, dome),
            wall_to_bulk_change: jackknife(n, change),
            dome_over_change: jackknife(n, |rs| dome(rs) / change(rs)),
            wall_nearer: jackknife(n, |rs| {
                (mean_of_gamma(rs, &bulk) - heating_ratio).abs()
                    - (wall_gamma(rs) - heating_ratio).abs()
            }),
        }
    }
}

/// Ratio of pooled means over replicas of `(x, y) = f(replica's profile)`.
fn ratio_over(profiles: &[&ProfileRecord], f: impl Fn(&ProfileRecord) -> (f64, f64)) -> Estimate {
    RatioOfReplicaMeans::of(profiles.iter().map(|p| f(p)))
}

/// Mean kinetic energy of species `s` over the bins `ks` of one profile.
fn mean_energy(p: &ProfileRecord, s: usize, ks: &[usize]) -> f64 {
    let (e, n) = ks.iter().fold((0.0, 0.0), |(e, n), &k| {
        (e + p.energy[s][k], n + p.count[s][k])
    });
    e / n
}

/// Discs of species `s` found in the bins `ks` of one profile.
pub(crate) fn count(p: &ProfileRecord, s: usize, ks: &[usize]) -> f64 {
    ks.iter().map(|&k| p.count[s][k]).sum()
}

/// The estimates of one case from its replicas' sums (also used by `repro
/// bench sampling`, so that it measures the figures' own estimators).
pub(crate) fn case_of(profiles: &[&ProfileRecord], lz: f64) -> CaseEstimates {
    let bins = profiles[0].count[0].len();
    let gamma_in =
        |ks: &[usize]| ratio_over(profiles, |p| (mean_energy(p, 0, ks), mean_energy(p, 1, ks)));
    let density_in = |ks: &[usize]| ratio_over(profiles, |p| (count(p, 0, ks), count(p, 1, ks)));
    let walls = [0, bins - 1];
    let centre = [bins / 2 - 1, bins / 2];
    let mean_of_gamma =
        |ks: &[usize]| profile::mean_gamma(profiles.iter().map(|p| (&p.count, &p.energy)), ks);
    let all: Vec<usize> = (0..bins).collect();
    CaseEstimates {
        temperature: [0, 1].map(|s| {
            (0..bins)
                .map(|k| ratio_over(profiles, |p| (p.energy[s][k], p.count[s][k])))
                .collect()
        }),
        bin_share: [0, 1].map(|s| {
            (0..bins)
                .map(|k| ratio_over(profiles, |p| (p.count[s][k], count(p, s, &all))))
                .collect()
        }),
        gamma: (0..bins).map(|k| gamma_in(&[k])).collect(),
        density_ratio: (0..bins).map(|k| density_in(&[k])).collect(),
        bulk_gamma: mean_of_gamma(&profile::central_half_bins(lz, bins)),
        centre_gamma: mean_of_gamma(&profile::centre_bins(lz, bins, profile::CENTRE_HALF_WIDTH)),
        pooled_central_gamma: pooled_central_gamma(profiles.iter().map(|p| &p.bulk)),
        wall_gamma: gamma_in(&walls),
        wall_density_ratio: density_in(&walls),
        centre_density_ratio: density_in(&centre),
    }
}

/// The pooled central-half ratio from each replica's pooled bulk sums
/// `[count, energy]` per species (CONVENTIONS.md, "Bulk and centre gamma"):
/// a ratio of the replicas' mean energies of a and b pooled over the
/// central half. Not the bulk gamma where density and temperature vary.
fn pooled_central_gamma<'a>(replicas: impl Iterator<Item = &'a [[f64; 2]; 2]>) -> Estimate {
    RatioOfReplicaMeans::gamma(replicas.map(profile::mean_energies))
}

/// One run: wall form `wall`, heating case `case`, replica `replica`.
pub struct Job {
    wall: usize,
    case: usize,
    replica: u64,
}

impl<B: ProfileBox> Figure for RatioProfiles<B> {
    const ID: &'static str = B::ID;
    const DESCRIPTION: &'static str = B::DESCRIPTION;
    const WORK_PER_SECOND: f64 = NOMINAL_COLLISIONS_PER_SECOND;
    type Scene = Scene;
    type Job = Job;
    type Outcome = ProfileRun;

    fn jobs(scene: &Scene, _: Quality, replica: u64) -> Vec<Job> {
        let cases = scene.physics.energy_ratios.len();
        (0..scene.walls.len())
            .flat_map(|wall| {
                (0..cases).map(move |case| Job {
                    wall,
                    case,
                    replica,
                })
            })
            .collect()
    }

    fn work(scene: &Scene, quality: Quality, _: &Job) -> u64 {
        let (warm, sample) = scene.quality.get(quality).collisions(&scene.system);
        warm + sample
    }

    fn run(scene: &Scene, quality: Quality, job: &Job) -> Result<ProfileRun> {
        let cfg = scene.system.config(
            &scene.physics,
            scene.walls[job.wall],
            scene.physics.energy_ratios[job.case],
        );
        let path = [job.wall as u64, job.case as u64, job.replica];
        profile_run(
            &cfg,
            seeds::rng(scene.seed, &path),
            scene.quality.get(quality).collisions(&scene.system),
            scene.profile.bins as usize,
            scene.profile.sampling(),
        )
    }

    fn finish(
        scene: &Scene,
        _: Quality,
        records: &[Record],
    ) -> Result<(Vec<Statistic>, FigureData)> {
        Ok(finish(scene, records, B::ID))
    }

    fn geometry(scene: &Scene) -> Geometry {
        geometry([
            ("lx", scene.system.lx.into()),
            ("lz", scene.system.lz.into()),
            ("bins", (scene.profile.bins as f64).into()),
            ("energy_ratios", scene.physics.energy_ratios.clone().into()),
        ])
    }
}

fn finish(scene: &Scene, records: &[Record], id: &str) -> (Vec<Statistic>, FigureData) {
    let ratios = &scene.physics.energy_ratios;
    let lz = scene.system.lz;
    let at = |w: usize, c: usize| w * ratios.len() + c;
    let estimates = |pick: &dyn Fn(&ProfileRun) -> ProfileRecord| -> Vec<CaseEstimates> {
        let mut cases = Vec::new();
        for w in 0..scene.walls.len() {
            for c in 0..ratios.len() {
                let runs: Vec<ProfileRecord> = records.iter().map(|r| pick(&r[at(w, c)])).collect();
                cases.push(case_of(&runs.iter().collect::<Vec<_>>(), lz));
            }
        }
        cases
    };
    let cases = estimates(&|r| r.whole());
    let halves = [0, 1].map(|h| estimates(&|r: &ProfileRun| r.halves[h].clone()));
    let case = |w: usize, c: usize| &cases[at(w, c)];
    let mut stats = Vec::new();
    for (w, &wall) in scene.walls.iter().enumerate() {
        let wn = wall.name();
        for (c, &r) in ratios.iter().enumerate() {
            let k = case(w, c);
            let tag = format!("{wn}.ratio_{r}");
            stats.push(Statistic::new(format!("bulk_gamma.{tag}"), k.bulk_gamma).headline());
            stats.push(Statistic::new(format!("centre_gamma.{tag}"), k.centre_gamma).headline());
            stats.push(Statistic::new(
                format!("pooled_central_gamma.{tag}"),
                k.pooled_central_gamma,
            ));
            let [h1, h2] = [&halves[0][at(w, c)], &halves[1][at(w, c)]];
            for (name, first, second) in [
                ("bulk_gamma", h1.bulk_gamma, h2.bulk_gamma),
                ("centre_gamma", h1.centre_gamma, h2.centre_gamma),
                ("wall_gamma", h1.wall_gamma, h2.wall_gamma),
                (
                    "centre_density_ratio",
                    h1.centre_density_ratio,
                    h2.centre_density_ratio,
                ),
            ] {
                stats.push(Statistic::new(
                    format!("stationarity_z.{name}.{tag}"),
                    first.stationarity_z(second),
                ));
            }
            let runs: Vec<&WallRecord> = records.iter().map(|rec| &rec[at(w, c)].walls).collect();
            stats.extend(wall_statistics(
                &runs,
                wall,
                scene.physics.mixture(r).energy,
                &tag,
            ));
            stats.push(Statistic::new(format!("wall_gamma.{tag}"), k.wall_gamma).headline());
            let runs: Vec<ProfileRecord> =
                records.iter().map(|rec| rec[at(w, c)].whole()).collect();
            let e = scene.physics.mixture(r).energy;
            let shape = ProfileShape::of(&runs.iter().collect::<Vec<_>>(), lz, e[0] / e[1]);
            for (name, e) in [
                ("bulk_dome", shape.bulk_dome),
                ("wall_to_bulk_change", shape.wall_to_bulk_change),
                ("bulk_dome_over_wall_change", shape.dome_over_change),
                ("wall_nearer_heating_ratio_than_bulk", shape.wall_nearer),
            ] {
                stats.push(Statistic::new(format!("{name}.{tag}"), e));
            }
            stats.push(Statistic::new(
                format!("wall_density_ratio.{tag}"),
                k.wall_density_ratio,
            ));
            stats.push(
                Statistic::new(
                    format!("centre_density_ratio.{tag}"),
                    k.centre_density_ratio,
                )
                .headline(),
            );
            if w > 0 {
                stats.push(
                    Statistic::new(
                        format!(
                            "bulk_gamma_shift.{wn}_minus_{}.ratio_{r}",
                            scene.walls[0].name()
                        ),
                        k.bulk_gamma.minus(case(0, c).bulk_gamma),
                    )
                    .headline(),
                );
            }
        }
        for c in 1..ratios.len() {
            stats.push(Statistic::new(
                format!(
                    "bulk_gamma_spread.{wn}.ratio_{}_minus_ratio_{}",
                    ratios[c],
                    ratios[c - 1]
                ),
                case(w, c).bulk_gamma.minus(case(w, c - 1).bulk_gamma),
            ));
        }
        for (c, &r) in ratios.iter().enumerate() {
            for (b, (g, d)) in case(w, c)
                .gamma
                .iter()
                .zip(&case(w, c).density_ratio)
                .enumerate()
            {
                stats.push(Statistic::new(
                    format!("gamma_z.{wn}.ratio_{r}.bin_{b}"),
                    *g,
                ));
                stats.push(Statistic::new(
                    format!("density_ratio_z.{wn}.ratio_{r}.bin_{b}"),
                    *d,
                ));
            }
        }
    }

    let centres = ProfileSums::new(scene.system.lz, scene.profile.bins as usize).centres();
    // One row of panels a wall form, gamma(z) then n_a/n_b(z); within a
    // panel the caption's line styles: E_b/E_a = 1 dotted, 5 solid, 25
    // dashed (other cases cycle through them).
    let style = |r: f64| match r {
        1.0 => Mark::Dotted,
        5.0 => Mark::Solid,
        25.0 => Mark::Dashed,
        _ => [Mark::Dotted, Mark::Solid, Mark::Dashed]
            [ratios.iter().position(|&x| x == r).unwrap_or(0) % 3],
    };
    let letters = "abcdefghijklmnopqrstuvwxyz";
    let mut panels = Vec::new();
    for (w, &wall) in scene.walls.iter().enumerate() {
        for (pick, title, ylabel, legend) in [
            (
                0usize,
                "temperature ratio",
                "γ(z) = T_a / T_b",
                Legend::LowerMiddle,
            ),
            (
                1,
                "number density ratio",
                "n_a(z) / n_b(z)",
                Legend::UpperMiddle,
            ),
        ] {
            let mut series = Vec::new();
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for (c, &r) in ratios.iter().enumerate() {
                let k = case(w, c);
                let est = if pick == 0 {
                    &k.gamma
                } else {
                    &k.density_ratio
                };
                let points: Vec<Point> = centres
                    .iter()
                    .zip(est)
                    .map(|(&x, e)| Point {
                        x,
                        y: e.value,
                        y_err: e.stderr,
                    })
                    .collect();
                for p in &points {
                    lo = lo.min(p.y - p.y_err);
                    hi = hi.max(p.y + p.y_err);
                }
                series.push(Series {
                    name: format!("{}_walls", wall.name()),
                    label: Some(format!("E_b/E_a = {r}")),
                    e_ratio: r,
                    color: c,
                    mark: style(r),
                    join: None,
                    points,
                });
            }
            // The species' own profiles behind the ratio, exported, not drawn:
            // T_s(z) in the temperature panel, n_s(z) (discs per unit area)
            // in the density panel.
            let counts = scene.system.counts();
            let bin_area = scene.system.lx * scene.system.lz / centres.len() as f64;
            for (c, &r) in ratios.iter().enumerate() {
                let k = case(w, c);
                for (s, sp) in [(0, "a"), (1, "b")] {
                    let (name, scale, est) = if pick == 0 {
                        (format!("T_{sp}"), 1.0, &k.temperature[s])
                    } else {
                        (
                            format!("n_{sp}"),
                            counts[s] as f64 / bin_area,
                            &k.bin_share[s],
                        )
                    };
                    series.push(Series {
                        name: format!("{name}.{}_walls", wall.name()),
                        label: None,
                        e_ratio: r,
                        color: c,
                        mark: Mark::Data,
                        join: None,
                        points: centres
                            .iter()
                            .zip(est)
                            .map(|(&x, e)| Point {
                                x,
                                y: scale * e.value,
                                y_err: scale * e.stderr,
                            })
                            .collect(),
                    });
                }
            }
            let pad = 0.05 * (hi - lo);
            let letter = &letters[panels.len()..panels.len() + 1];
            panels.push(Panel {
                id: letter.into(),
                title: format!(
                    "({letter}) {title}, {} walls{}, {} x {} box",
                    wall.name(),
                    if w == 0 { "" } else { " (variant)" },
                    scene.system.lx,
                    scene.system.lz
                ),
                x_label: "z / d".into(),
                y_label: ylabel.into(),
                x_log: false,
                y_log: false,
                x_range: (0.0, scene.system.lz),
                y_range: (lo - pad, hi + 3.0 * pad),
                series,
                notes: Vec::new(),
                legend,
                equal_aspect: false,
            });
        }
    }
    (
        stats,
        FigureData {
            target: id.into(),
            panels,
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const FIG1: &str = include_str!("../../paper/scenes/fig1.yaml");

    fn sampling_of(text: &str) -> Result<Sampling, String> {
        crate::scene::parse::<Scene>(text, std::path::Path::new("fig1.yaml"))
            .map(|s| s.profile.sampling())
            .map_err(|e| e.to_string())
    }

    #[test]
    fn sampling_key_reads_both_methods() {
        let time_average = "  sampling: time_average\n";
        assert!(FIG1.contains(time_average));
        assert_eq!(sampling_of(FIG1), Ok(Sampling::TimeAverage));
        let snapshots = FIG1.replace(
            time_average,
            "  sampling: snapshots\n  sample_interval: 0.5\n",
        );
        assert_eq!(sampling_of(&snapshots), Ok(Sampling::Snapshots(0.5)));
    }

    #[test]
    fn an_interval_belongs_to_snapshots_only() {
        let time_average = "  sampling: time_average\n";
        for (text, range) in [
            (
                "  sampling: snapshots\n",
                "required with `sampling: snapshots`",
            ),
            ("  sampling: snapshots\n  sample_interval: -1\n", "(0, inf)"),
            (
                "  sampling: time_average\n  sample_interval: 1.0\n",
                "absent with `sampling: time_average`",
            ),
        ] {
            let err = sampling_of(&FIG1.replace(time_average, text)).unwrap_err();
            assert!(
                err.contains("profile.sample_interval") && err.contains(range),
                "{text:?}: {err}"
            );
        }
        let err = sampling_of(&FIG1.replace(time_average, "  sampling: hourly\n")).unwrap_err();
        assert!(
            err.contains("time_average") && err.contains("snapshots"),
            "{err}"
        );
    }
}
