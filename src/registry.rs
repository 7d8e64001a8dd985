//! The table of figure targets. Adding a figure = one scene file
//! (`paper/scenes/<id>.yaml`), one file in `src/targets/`, one line here.
//!
//! A run is split in two so that replicas can be computed on many machines
//! and merged: `simulate` turns a range of replica indices into one record
//! of sufficient statistics per replica (serialisable, see
//! [`crate::partial`]), and `finish` aggregates the records of the complete
//! replica set, in index order, into the summary and figure. A single run is
//! exactly `simulate(0..count)` then `finish`, so a merge of shards gives
//! bit-identical numbers: each replica's seed depends only on its
//! coordinates ([`crate::seeds`]).

use crate::output::{FigureData, Summary, write_atomic};
use crate::scene::{Profiles, Quality, SceneError};
use anyhow::{Context, Result, bail};
use indicatif::ProgressBar;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// Everything a target run needs.
pub struct RunContext {
    /// The scene file (for error messages and provenance).
    pub scene_file: PathBuf,
    /// The scene file's text.
    pub scene_text: String,
    /// Which quality profile to run.
    pub quality: Quality,
    /// Progress of the run; the target sets its length and advances it.
    pub progress: ProgressBar,
}

/// What a target run produces.
pub struct TargetOutput {
    /// Named statistics with standard errors.
    pub summary: Summary,
    /// The plotted data.
    pub figure: FigureData,
}

impl TargetOutput {
    /// The output of target `id`: its statistics with the run's provenance
    /// (quality, seed, seed derivation, code version), and its figure.
    pub fn new(
        id: &str,
        quality: Quality,
        seed: u64,
        statistics: Vec<crate::output::Statistic>,
        figure: FigureData,
    ) -> Self {
        Self {
            summary: Summary {
                target: id.into(),
                quality,
                seed,
                seeds: crate::seeds::DERIVATION.into(),
                code_version: code_version(),
                replicas: None,
                statistics,
            },
            figure,
        }
    }
}

impl TargetOutput {
    /// The files a run writes for target `id` in `dir`, by extension.
    pub const FILES: [&'static str; 4] = ["png", "svg", "csv", "summary.yaml"];

    /// The path of output `ext` (one of [`Self::FILES`]) of target `id` in `dir`.
    pub fn file(dir: &Path, id: &str, ext: &str) -> PathBuf {
        dir.join(format!("{id}.{ext}"))
    }

    /// Writes `<id>.{png,svg,csv,summary.yaml}` to `dir`, each atomically.
    pub fn write(&self, dir: &Path) -> Result<()> {
        let id = &self.summary.target;
        let file = |ext| Self::file(dir, id, ext);
        crate::render::png(&self.figure, &file("png"))?;
        let svg = crate::render::svg(&self.figure)?;
        let summary = serde_yaml_ng::to_string(&self.summary)?;
        for (ext, bytes) in [
            ("svg", svg.into_bytes()),
            ("csv", self.figure.to_csv()?),
            ("summary.yaml", summary.into_bytes()),
        ] {
            write_atomic(&file(ext), &bytes)
                .with_context(|| format!("writing {}", file(ext).display()))?;
        }
        Ok(())
    }
}

/// A rough cost estimate of a run.
#[derive(Clone, Copy, Debug)]
pub struct Cost {
    /// Core-seconds, from the work count and the measured engine speed.
    pub core_seconds: f64,
}

/// The replicas of a run: what shards divide.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ReplicaSet {
    /// Replica indices run from 0 to `count` (the scene's `replicas` at the
    /// run's quality).
    pub count: u64,
    /// The scene's base seed (provenance of partial results).
    pub seed: u64,
}

/// A registered figure target.
pub struct Target {
    /// Id, also the scene and output file stem (`fig4`).
    pub id: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// The replica set the scene asks for at the run's quality.
    pub replicas: fn(&RunContext) -> Result<ReplicaSet>,
    /// Simulates the replicas in a range: one record of sufficient
    /// statistics per replica index, in index order.
    pub simulate: fn(&RunContext, Range<u64>) -> Result<Vec<Value>>,
    /// Aggregates the records of the complete replica set (index order).
    pub finish: fn(&RunContext, &[Value]) -> Result<TargetOutput>,
    /// Estimates the cost of a run from the scene text.
    pub cost: fn(&str, &Path, Quality) -> Result<Cost, SceneError>,
}

impl Target {
    /// A whole run: every replica, then the aggregation.
    pub fn run(&self, ctx: &RunContext) -> Result<TargetOutput> {
        let set = (self.replicas)(ctx)?;
        let records = (self.simulate)(ctx, 0..set.count)?;
        self.aggregate(ctx, &records)
    }

    /// The output from the records of the complete replica set, in index order.
    pub fn aggregate(&self, ctx: &RunContext, records: &[Value]) -> Result<TargetOutput> {
        let set = (self.replicas)(ctx)?;
        if records.len() as u64 != set.count {
            bail!(
                "{}: {} replica records for a replica set of {}",
                self.id,
                records.len(),
                set.count
            );
        }
        let mut out = (self.finish)(ctx, records)?;
        out.summary.replicas = Some(set.count);
        Ok(out)
    }
}

/// The fields every scene shares (the convention of `paper/scenes/`).
#[derive(Deserialize)]
struct SharedFields {
    seed: u64,
    quality: Profiles<SharedQuality>,
}

#[derive(Deserialize)]
struct SharedQuality {
    replicas: u64,
}

/// The replica set of a scene that follows the shared convention: a
/// top-level `seed` and `quality.<quick|paper>.replicas`. Targets call it
/// after validating the scene with their own schema.
pub fn replica_set(ctx: &RunContext) -> Result<ReplicaSet> {
    let shared: SharedFields = serde_yaml_ng::from_str(&ctx.scene_text)
        .with_context(|| format!("{}: reading seed and replicas", ctx.scene_file.display()))?;
    Ok(ReplicaSet {
        count: shared.quality.get(ctx.quality).replicas,
        seed: shared.seed,
    })
}

/// [`replica_set`] after validating the scene as an `S`: the `replicas`
/// entry of most targets.
pub fn replicas_of<S: serde::de::DeserializeOwned + crate::scene::Validate>(
    ctx: &RunContext,
) -> Result<ReplicaSet> {
    crate::scene::parse::<S>(&ctx.scene_text, &ctx.scene_file)?;
    replica_set(ctx)
}

/// Records of a target's own type as the registry's untyped values.
pub fn encode<T: Serialize>(records: Vec<T>) -> Result<Vec<Value>> {
    records
        .into_iter()
        .map(|r| serde_json::to_value(r).context("encoding a replica record"))
        .collect()
}

/// Untyped records decoded into the target's own type.
pub fn decode<T: DeserializeOwned>(records: &[Value]) -> Result<Vec<T>> {
    records
        .iter()
        .enumerate()
        .map(|(i, r)| {
            T::deserialize(r).with_context(|| {
                format!("replica {i}: malformed record (a non-finite number reads as null)")
            })
        })
        .collect()
}

/// Splits results listed replica by replica (the same number of jobs each,
/// in job order) into one list for each of `replicas` replicas.
pub fn by_replica<T: Clone>(results: &[T], replicas: usize) -> Vec<Vec<T>> {
    assert!(
        replicas > 0 && results.len().is_multiple_of(replicas),
        "{} results do not split evenly into {replicas} replicas",
        results.len()
    );
    let per = results.len() / replicas;
    (0..replicas)
        .map(|r| results[r * per..(r + 1) * per].to_vec())
        .collect()
}

/// Every registered target, in the order `--all` runs them.
pub static TARGETS: &[Target] = &[
    crate::targets::profiles::FIG1,
    crate::targets::profiles::FIG2,
    crate::targets::fig3::TARGET,
    crate::targets::fig4::TARGET,
    crate::targets::snapshot::TARGET,
    crate::targets::sweep_gamma::TARGET,
];

/// An id that is not registered.
#[derive(Debug)]
pub struct UnknownTarget(pub String);

impl std::fmt::Display for UnknownTarget {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let ids: Vec<_> = TARGETS.iter().map(|t| t.id).collect();
        write!(
            f,
            "unknown target `{}`; registered targets: {}",
            self.0,
            ids.join(", ")
        )
    }
}

impl std::error::Error for UnknownTarget {}

/// The target called `id`.
pub fn find(id: &str) -> Result<&'static Target, UnknownTarget> {
    TARGETS
        .iter()
        .find(|t| t.id == id)
        .ok_or_else(|| UnknownTarget(id.to_string()))
}

/// The project root: where `paper/`, `figures/` and `golden/` live.
pub fn project_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The scene file of target `id` below `root`.
pub fn scene_path(root: &Path, id: &str) -> PathBuf {
    root.join("paper").join("scenes").join(format!("{id}.yaml"))
}

/// The code version recorded in summaries and partial results: crate
/// version, git commit (`-dirty` when a build input differs from it;
/// `unknown` outside a git checkout) and the hash of the build inputs, all
/// from the build script.
pub fn code_version() -> String {
    format!(
        "{}+{}.src-{}",
        env!("CARGO_PKG_VERSION"),
        env!("REPRO_GIT_COMMIT"),
        env!("REPRO_SOURCE_HASH")
    )
}

/// What decides a build's numbers, for the cache: crate version and the
/// hash of the build inputs (sources, manifest, lock file, build script,
/// compiler flags), not the commit, so a commit that touches no build input
/// (figures, report, README) keeps the cache, and an uncommitted edit of a
/// source file invalidates it.
pub fn source_version() -> String {
    format!(
        "{}+src-{}",
        env!("CARGO_PKG_VERSION"),
        env!("REPRO_SOURCE_HASH")
    )
}

/// Runs `target` on the scene text at `scene_file` with a hidden progress bar
/// (as the tests do).
pub fn run_quiet(
    target: &Target,
    scene_file: &Path,
    scene_text: String,
    quality: Quality,
) -> Result<TargetOutput> {
    target.run(&RunContext {
        scene_file: scene_file.to_path_buf(),
        scene_text,
        quality,
        progress: ProgressBar::hidden(),
    })
}
