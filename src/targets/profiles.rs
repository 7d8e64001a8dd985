//! Figs. 1 and 2: temperature-ratio and density-ratio profiles across the
//! box from the event-driven engine (PHYSICS.md, model 1, "profiles" and
//! "bulk gamma"). One module serves both: the scene sets the box.

use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::{ProfileSums, Sampling};
use crate::models::edmd::{Boundary, Config, Edmd, WallKind, init};
use crate::output::{FigureData, Legend, Mark, Panel, Point, Series, Statistic};
use crate::registry::{self, Cost, ReplicaSet, RunContext, Target, TargetOutput};
use crate::scene::{
    self, FieldError, Physics, Profiles, SceneError, Validate, check, check_at_least,
    check_positive,
};
use crate::seeds;
use crate::stats::{Estimate, RatioOfReplicaMeans};
use anyhow::Result;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::ops::Range;
use std::path::Path;

/// Fig. 1: the 48 x 32 box. A replica index stands for one run of every
/// (wall form, heating case).
pub const FIG1: Target = Target {
    id: "fig1",
    description: "gamma(z) and n_a/n_b(z), 48 x 32 box, 200 discs (event-driven)",
    replicas: |ctx| replicas(ctx, "fig1"),
    simulate: |ctx, range| registry::encode(simulate(ctx, range, "fig1")?),
    finish: |ctx, records| finish(ctx, &registry::decode(records)?, "fig1"),
    cost: |text, path, q| cost(text, path, q, "fig1"),
};

/// Fig. 2: the 48 x 64 box, replicas as in Fig. 1.
pub const FIG2: Target = Target {
    id: "fig2",
    description: "gamma(z) and n_a/n_b(z), 48 x 64 box, 400 discs (event-driven)",
    replicas: |ctx| replicas(ctx, "fig2"),
    simulate: |ctx, range| registry::encode(simulate(ctx, range, "fig2")?),
    finish: |ctx, records| finish(ctx, &registry::decode(records)?, "fig2"),
    cost: |text, path, q| cost(text, path, q, "fig2"),
};

/// Event-driven engine speed assumed by `repro list` for every event-driven
/// target (collisions per core-second at the paper's density; `repro bench
/// edmd` measures it).
pub(crate) const NOMINAL_COLLISIONS_PER_SECOND: f64 = 4.0e5;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Scene {
    target: String,
    seed: u64,
    physics: Physics,
    system: System,
    /// Wall forms: the first is the paper's, the others labelled variants.
    walls: Vec<WallKind>,
    profile: ProfileSettings,
    quality: Profiles<Settings>,
}

/// The box of an event-driven scene (shared with Fig. 3).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct System {
    pub(crate) lx: f64,
    pub(crate) lz: f64,
    pub(crate) n_per_species: u64,
    pub(crate) cell_size: f64,
}

impl System {
    /// Checks the box fields.
    pub(crate) fn validate(&self, physics: &Physics) -> Result<(), FieldError> {
        check(
            "system.lx",
            self.lx,
            self.lx.is_finite() && self.lx >= 4.0,
            "[4, inf) diameters",
        )?;
        check(
            "system.lz",
            self.lz,
            self.lz.is_finite() && self.lz >= 2.0,
            "[2, inf) diameters",
        )?;
        check_at_least("system.n_per_species", self.n_per_species, 2)?;
        check(
            "system.cell_size",
            self.cell_size,
            self.cell_size >= 1.0,
            "[1, inf) diameters",
        )?;
        let phi = self
            .config(physics, WallKind::Gaussian, 1.0)
            .area_fraction();
        check(
            "system.n_per_species",
            self.n_per_species,
            phi < 0.7,
            "values giving an area fraction below 0.7",
        )
    }

    /// The engine configuration for one wall form and heating case.
    pub(crate) fn config(&self, physics: &Physics, wall: WallKind, ratio: f64) -> Config {
        let m = physics.mixture(ratio);
        let n = self.n_per_species as usize;
        Config {
            lx: self.lx,
            lz: self.lz,
            diameter: 1.0,
            n: [n, n],
            mass: m.mass,
            eta: [[m.eta; 2]; 2],
            boundary: Boundary::Walls {
                kind: wall,
                energy: m.energy,
            },
            tc: None,
            cell_size: self.cell_size,
        }
    }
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

/// The scene's `profile.sampling` (PHYSICS.md, "Sampling"; the choice is
/// measured in paper/REPRODUCTION.md, "Sampling strategy").
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(rename_all = "snake_case")]
enum SamplingKind {
    TimeAverage,
    Snapshots,
}

impl ProfileSettings {
    fn validate(&self) -> Result<(), FieldError> {
        check_at_least("profile.bins", self.bins, 4)?;
        match (self.sampling, self.sample_interval) {
            (SamplingKind::Snapshots, Some(dt)) => check_positive("profile.sample_interval", dt),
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

/// Run lengths of an event-driven quality profile (shared with Fig. 3).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Settings {
    pub(crate) replicas: u64,
    pub(crate) warmup_collisions_per_disc: f64,
    pub(crate) sample_collisions_per_disc: f64,
}

impl Settings {
    /// Checks both profiles.
    pub(crate) fn validate(profiles: &Profiles<Settings>) -> Result<(), FieldError> {
        for (name, q) in [("quick", &profiles.quick), ("paper", &profiles.paper)] {
            let at = format!("quality.{name}");
            check_at_least(&format!("{at}.replicas"), q.replicas, 2)?;
            check(
                &format!("{at}.warmup_collisions_per_disc"),
                q.warmup_collisions_per_disc,
                q.warmup_collisions_per_disc >= 0.0,
                "[0, inf)",
            )?;
            check_positive(
                &format!("{at}.sample_collisions_per_disc"),
                q.sample_collisions_per_disc,
            )?;
        }
        Ok(())
    }

    /// Warm-up and sampled collisions of a run of `n_total` discs.
    pub(crate) fn collisions(&self, n_total: f64) -> (u64, u64) {
        (
            (self.warmup_collisions_per_disc * n_total / 2.0).ceil() as u64,
            (self.sample_collisions_per_disc * n_total / 2.0).ceil() as u64,
        )
    }
}

impl Scene {
    fn validate_for(&self, id: &str) -> Result<(), FieldError> {
        check(
            "target",
            &self.target,
            self.target == id,
            &format!("`{id}`"),
        )?;
        self.physics.validate("physics")?;
        self.system.validate(&self.physics)?;
        check(
            "walls",
            "[]",
            !self.walls.is_empty(),
            "a non-empty list of gaussian/maxwell",
        )?;
        self.profile.validate()?;
        Settings::validate(&self.quality)
    }

    fn n_total(&self) -> f64 {
        2.0 * self.system.n_per_species as f64
    }
}

struct Checked<'a>(&'a Scene, &'a str);

impl Validate for Checked<'_> {
    fn validate(&self) -> Result<(), FieldError> {
        self.0.validate_for(self.1)
    }
}

fn parse(text: &str, path: &Path, id: &str) -> Result<Scene, SceneError> {
    let scene: Scene =
        serde_yaml_ng::from_str(text).map_err(|e| SceneError::Parse(path.into(), e.to_string()))?;
    Checked(&scene, id)
        .validate()
        .map_err(|e| SceneError::Field(path.into(), e))?;
    Ok(scene)
}

fn cost(text: &str, path: &Path, quality: scene::Quality, id: &str) -> Result<Cost, SceneError> {
    let scene = parse(text, path, id)?;
    let q = scene.quality.get(quality);
    let (warm, sample) = q.collisions(scene.n_total());
    let per_run = (warm + sample) as f64;
    let runs = (q.replicas as usize * scene.walls.len() * scene.physics.energy_ratios.len()) as f64;
    Ok(Cost {
        core_seconds: runs * per_run / NOMINAL_COLLISIONS_PER_SECOND,
    })
}

/// The sums of one run's profile that the estimates need (see [`ProfileSums`]).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Sums {
    count: [Vec<f64>; 2],
    energy: [Vec<f64>; 2],
    bulk: [[f64; 2]; 2],
}

impl From<ProfileSums> for Sums {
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
type Record = Vec<Sums>;

/// Per-bin and pooled estimates of one (wall, ratio) case.
pub(crate) struct Case {
    pub(crate) gamma: Vec<Estimate>,
    pub(crate) density_ratio: Vec<Estimate>,
    pub(crate) bulk_gamma: Estimate,
    wall_gamma: Estimate,
    wall_density_ratio: Estimate,
    centre_density_ratio: Estimate,
}

/// Ratio of pooled means over replicas of `(x, y) = f(replica's profile)`.
fn ratio_over(profiles: &[&Sums], f: impl Fn(&Sums) -> (f64, f64)) -> Estimate {
    let mut e = RatioOfReplicaMeans::new();
    for p in profiles {
        let (x, y) = f(p);
        e.push(x, y);
    }
    e.estimate()
}

/// Mean kinetic energy of species `s` over the bins `ks` of one profile.
fn mean_energy(p: &Sums, s: usize, ks: &[usize]) -> f64 {
    let (e, n) = ks.iter().fold((0.0, 0.0), |(e, n), &k| {
        (e + p.energy[s][k], n + p.count[s][k])
    });
    e / n
}

/// Discs of species `s` found in the bins `ks` of one profile.
fn count(p: &Sums, s: usize, ks: &[usize]) -> f64 {
    ks.iter().map(|&k| p.count[s][k]).sum()
}

/// The estimates of one case from its replicas' sums (also used by `repro
/// bench sampling`, so that it measures the figures' own estimators).
pub(crate) fn case_of(profiles: &[&Sums]) -> Case {
    let bins = profiles[0].count[0].len();
    let gamma_in =
        |ks: &[usize]| ratio_over(profiles, |p| (mean_energy(p, 0, ks), mean_energy(p, 1, ks)));
    let density_in = |ks: &[usize]| ratio_over(profiles, |p| (count(p, 0, ks), count(p, 1, ks)));
    let walls = [0, bins - 1];
    let centre = [bins / 2 - 1, bins / 2];
    Case {
        gamma: (0..bins).map(|k| gamma_in(&[k])).collect(),
        density_ratio: (0..bins).map(|k| density_in(&[k])).collect(),
        bulk_gamma: bulk_gamma(profiles.iter().map(|p| &p.bulk)),
        wall_gamma: gamma_in(&walls),
        wall_density_ratio: density_in(&walls),
        centre_density_ratio: density_in(&centre),
    }
}

/// The bulk gamma from each replica's pooled bulk sums `[count, energy]`
/// per species (PHYSICS.md, "bulk gamma"): a ratio of the replicas' mean
/// energies of a and b in the central half (shared with the sweep target).
pub(crate) fn bulk_gamma<'a>(replicas: impl Iterator<Item = &'a [[f64; 2]; 2]>) -> Estimate {
    super::fig4::gamma_of(replicas.map(|b| [b[0][1] / b[0][0], b[1][1] / b[1][0]]))
}

fn difference(a: Estimate, b: Estimate) -> Estimate {
    Estimate {
        value: a.value - b.value,
        stderr: a.stderr.hypot(b.stderr),
    }
}

fn replicas(ctx: &RunContext, id: &str) -> Result<ReplicaSet> {
    parse(&ctx.scene_text, &ctx.scene_file, id)?;
    registry::replica_set(ctx)
}

fn simulate(ctx: &RunContext, replicas: Range<u64>, id: &str) -> Result<Vec<Record>> {
    let scene = parse(&ctx.scene_text, &ctx.scene_file, id)?;
    let q = scene.quality.get(ctx.quality);
    let ratios = &scene.physics.energy_ratios;
    let walls = scene.walls.len();
    let jobs: Vec<(usize, usize, u64)> = replicas
        .clone()
        .flat_map(|r| (0..walls).flat_map(move |w| (0..ratios.len()).map(move |c| (w, c, r))))
        .collect();
    let (warm, sample) = q.collisions(scene.n_total());
    ctx.progress.set_length(jobs.len() as u64 * (warm + sample));
    let profiles: Vec<Sums> = jobs
        .par_iter()
        .map(|&(w, c, r)| -> Result<Sums> {
            let cfg = scene
                .system
                .config(&scene.physics, scene.walls[w], ratios[c]);
            let mut sim = warmed_up(&cfg, seeds::rng(scene.seed, &[w as u64, c as u64, r]), warm)?;
            ctx.progress.inc(warm);
            let sums = scene.profile.sampling().run(
                &mut sim,
                Stop::Collisions(sample),
                scene.profile.bins as usize,
            )?;
            ctx.progress.inc(sample);
            Ok(sums.into())
        })
        .collect::<Result<_>>()?;
    Ok(registry::by_replica(
        &profiles,
        (replicas.end - replicas.start) as usize,
    ))
}

fn finish(ctx: &RunContext, records: &[Record], id: &str) -> Result<TargetOutput> {
    let scene = parse(&ctx.scene_text, &ctx.scene_file, id)?;
    let ratios = &scene.physics.energy_ratios;
    let mut cases = Vec::new();
    for w in 0..scene.walls.len() {
        for c in 0..ratios.len() {
            let runs: Vec<&Sums> = records.iter().map(|r| &r[w * ratios.len() + c]).collect();
            cases.push(case_of(&runs));
        }
    }
    let case = |w: usize, c: usize| &cases[w * ratios.len() + c];
    let mut stats = Vec::new();
    for (w, &wall) in scene.walls.iter().enumerate() {
        let wn = wall.name();
        for (c, &r) in ratios.iter().enumerate() {
            let k = case(w, c);
            let tag = format!("{wn}.ratio_{r}");
            stats.push(Statistic::new(format!("bulk_gamma.{tag}"), k.bulk_gamma).headline());
            stats.push(Statistic::new(format!("wall_gamma.{tag}"), k.wall_gamma).headline());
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
                        difference(k.bulk_gamma, case(0, c).bulk_gamma),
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
                difference(case(w, c).bulk_gamma, case(w, c - 1).bulk_gamma),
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
    let mut panels = Vec::new();
    for (pid, title, ylabel, pick, legend) in [
        (
            "a",
            "(a) temperature ratio",
            "γ(z) = T_a / T_b",
            0usize,
            Legend::LowerMiddle,
        ),
        (
            "b",
            "(b) number density ratio",
            "n_a(z) / n_b(z)",
            1,
            Legend::UpperMiddle,
        ),
    ] {
        let mut series = Vec::new();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for (w, &wall) in scene.walls.iter().enumerate() {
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
                    label: Some(format!("E_b/E_a = {r}, {} walls", wall.name())),
                    e_ratio: r,
                    color: c,
                    mark: if w == 0 { Mark::Solid } else { Mark::Dashed },
                    points,
                });
            }
        }
        let pad = 0.05 * (hi - lo);
        panels.push(Panel {
            id: pid.into(),
            title: format!("{title}, {} x {} box", scene.system.lx, scene.system.lz),
            x_label: "z / d".into(),
            y_label: ylabel.into(),
            x_log: false,
            x_range: (0.0, scene.system.lz),
            y_range: (lo - pad, hi + 3.0 * pad),
            series,
            notes: Vec::new(),
            legend,
            equal_aspect: false,
        });
    }
    Ok(TargetOutput::new(
        id,
        ctx.quality,
        scene.seed,
        stats,
        FigureData {
            target: id.into(),
            panels,
        },
    ))
}

/// A system between thermal walls, started from the heating Gaussians and
/// run for `warmup` collisions (shared with Fig. 3).
pub(crate) fn warmed_up(cfg: &Config, mut rng: seeds::ReplicaRng, warmup: u64) -> Result<Edmd> {
    let Boundary::Walls { energy, .. } = cfg.boundary else {
        anyhow::bail!("figure scenes have thermal walls")
    };
    let start = init::place(cfg, energy, &mut rng)?;
    let mut sim = Edmd::new(cfg.clone(), start.discs, rng);
    sim.run(Stop::Collisions(warmup), &mut ())?;
    Ok(sim)
}

#[cfg(test)]
mod tests {
    use super::*;

    const FIG1: &str = include_str!("../../paper/scenes/fig1.yaml");

    fn sampling_of(text: &str) -> Result<Sampling, String> {
        parse(text, Path::new("fig1.yaml"), "fig1")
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
