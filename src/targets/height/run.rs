//! One job of the height study: a box warmed up, then sampled in two
//! halves, each with its own exact time-averaged z-profile, transverse
//! structure and recollision count (their comparison is the stationarity
//! check of every observable, the band's own included).

use super::{Job, Scene};
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::{Recollisions, TransverseStructure};
use crate::scene::Quality;
use crate::scene::event_driven::{Sampling, warmed_up};
use crate::seeds;
use crate::targets::ratio_profiles::ProfileRecord;
use anyhow::Result;
use serde::{Deserialize, Serialize};

/// The sums of one half of a job's sampling window.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct HalfRecord {
    pub(crate) profile: ProfileRecord,
    /// Snapshots of the transverse structure.
    pub(crate) snapshots: f64,
    /// Central-half discs summed over snapshots.
    pub(crate) discs: f64,
    /// First transverse mode power summed over snapshots.
    pub(crate) mode_power: f64,
    /// Aligned central-half discs per x-bin, summed over snapshots.
    pub(crate) aligned: Vec<f64>,
    /// Pair collisions.
    pub(crate) collisions: u64,
    /// Of which recollisions (the pair's discs met no one else between).
    pub(crate) recollisions: u64,
}

/// What one job returns.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeightRun {
    pub(crate) halves: [HalfRecord; 2],
}

/// A stable key of a study's name, for the seed path (FNV-1a).
fn name_key(name: &str) -> u64 {
    name.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

pub(super) fn run(scene: &Scene, quality: Quality, job: &Job) -> Result<HeightRun> {
    let study = &scene.studies()[job.study];
    let lz = study.heights[job.height];
    let system = scene.system(study, lz);
    let cfg = system.config(&study.physics, study.wall, study.ratios()[job.case]);
    let rng = seeds::rng(
        scene.seed,
        &[
            name_key(&study.name),
            lz.to_bits(),
            job.case as u64,
            job.replica,
        ],
    );
    let (warm, sample) = scene.collisions(quality, study, lz);
    let mut sim = warmed_up(&cfg, rng, warm)?;
    let first = sample / 2;
    let mut half = |n: u64| -> Result<HalfRecord> {
        let mut band = (
            TransverseStructure::new(scene.profile.snapshot_interval, scene.x_bins(study.lx)),
            Recollisions::new(cfg.n_total()),
        );
        let profile = Sampling::TimeAverage.run_with(
            &mut sim,
            Stop::Collisions(n),
            scene.bins(lz),
            &mut band,
        )?;
        let (t, r) = band;
        Ok(HalfRecord {
            profile: profile.into(),
            snapshots: t.snapshots,
            discs: t.discs,
            mode_power: t.mode_power,
            aligned: t.aligned,
            collisions: r.collisions,
            recollisions: r.recollisions,
        })
    };
    let a = half(first)?;
    let b = half(sample - first)?;
    Ok(HeightRun { halves: [a, b] })
}
