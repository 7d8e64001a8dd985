//! The ratio-profile figures (Figs. 1 and 2): temperature-ratio and
//! density-ratio profiles across the box from the event-driven engine
//! (CONVENTIONS.md, "Profiles and binning", "Bulk and centre gamma"). One
//! implementation serves both; a `ProfileBox` names the figure and its
//! scene sets the box.

mod estimates;
mod figure;
mod statistics;

pub(crate) use estimates::{ProfileRecord, case_of, count};

use super::common::WallRecord;
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::WallEmissions;
use crate::models::edmd::{Config, WallKind};
use crate::output::{FigureData, Geometry, Statistic, geometry};
use crate::scene::event_driven::{
    NOMINAL_COLLISIONS_PER_SECOND, RunLengths, Sampling, System, warmed_up,
};
use crate::scene::{
    ByQuality, FieldError, Physics, Quality, Validate, check, keys::ratio_profiles as keys,
};
use crate::seeds::{self, ReplicaRng};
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

/// Every statistic of the replicas `records`, and the figure `id`.
fn finish(scene: &Scene, records: &[Record], id: &str) -> (Vec<Statistic>, FigureData) {
    let estimates = statistics::Estimates::of(scene, records);
    (
        statistics::statistics(scene, records, &estimates),
        figure::figure(scene, &estimates, id),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const FIG1: &str = include_str!("../../../paper/scenes/fig1.yaml");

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
