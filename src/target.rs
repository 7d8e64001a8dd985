//! The figure interface: what a figure target is, and the one adapter that
//! turns any [`Figure`] into the type-erased [`Target`] the command line,
//! the shards and the tests drive.
//!
//! A run is split in two so that replicas can be computed on many machines
//! and merged: [`Figure::jobs`] lists the independent runs that one replica
//! index stands for, `fan_out` runs them (in parallel, each with its own
//! seed path); one replica's outcomes, in job order, are its serialisable
//! record of sufficient statistics (`pipeline::partial` writes them).
//! [`Figure::finish`] aggregates the records of the complete replica set,
//! in index order. A whole run is exactly `simulate(0..count)` then `finish`,
//! so a merge of shards gives bit-identical numbers.
//!
//! Invariant: the outcome of a job depends only on the scene, the quality
//! and the job itself (its seed path), never on the thread that ran it or on
//! the other jobs of the call.
//!
//! May import: the scene schema, output types, statistics, provenance.
//! Must never know: any particular figure (the table is in
//! [`crate::targets`]).

use crate::output::{FigureData, Geometry, Statistic, Summary};
use crate::provenance;
use crate::scene::{self, Quality, SceneError, Validate};
use anyhow::{Context, Result, bail};
use indicatif::ProgressBar;
use rayon::prelude::*;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// A scene schema: strictly parsed and validated, with the fields every
/// scene shares.
pub trait SceneFile: DeserializeOwned + Validate + Sync {
    /// The `target` field: the id the scene is for.
    fn target(&self) -> &str;
    /// The scene's base seed.
    fn seed(&self) -> u64;
    /// Replicas at `quality` (`quality.<name>.replicas`).
    fn replicas(&self, quality: Quality) -> u64;
}

/// Implements [`SceneFile`] for a scene struct with the shared fields
/// `target: String`, `seed: u64` and `quality: ByQuality<L>`, where `L` has
/// a `replicas: u64` field.
macro_rules! scene_file {
    ($scene:ty) => {
        impl $crate::target::SceneFile for $scene {
            fn target(&self) -> &str {
                &self.target
            }
            fn seed(&self) -> u64 {
                self.seed
            }
            fn replicas(&self, quality: $crate::scene::Quality) -> u64 {
                self.quality.get(quality).replicas
            }
        }
    };
}
pub(crate) use scene_file;

/// A figure of the paper, or beyond it: scene, jobs, records, estimates.
pub trait Figure: Sync + 'static {
    /// Id, also the scene and output file stem (`fig4`).
    const ID: &'static str;
    /// One-line description (`repro list`).
    const DESCRIPTION: &'static str;
    /// Work units (see [`Figure::work`]) a core does in a second, for the
    /// cost estimate of `repro list`.
    const WORK_PER_SECOND: f64;
    /// Whether `--all` (`make figures`, `make calibrate`, the golden tests)
    /// runs it; a study too long for a figure is run by name.
    const IN_ALL: bool = true;
    /// The scene schema.
    type Scene: SceneFile;
    /// One independent run of a replica index.
    type Job: Sync;
    /// What one job returns: sufficient statistics, serialisable, since a
    /// replica's record (written to partial results) is the list of its
    /// jobs' outcomes.
    type Outcome: Send + Serialize + DeserializeOwned;

    /// The jobs replica index `replica` stands for, in record order. Each
    /// job derives its own seed from the scene seed and its coordinates.
    /// Neither the jobs nor their outcomes depend on the scene's replica
    /// count, so that a replica set can grow (`pipeline::partial::merge`).
    fn jobs(scene: &Self::Scene, quality: Quality, replica: u64) -> Vec<Self::Job>;
    /// The work of a job (collisions, say), for progress and cost.
    fn work(scene: &Self::Scene, quality: Quality, job: &Self::Job) -> u64;
    /// Runs one job.
    fn run(scene: &Self::Scene, quality: Quality, job: &Self::Job) -> Result<Self::Outcome>;
    /// Everything that decides the job's outcome, as text: two scenes
    /// giving a job the same key give it the same outcome, so a merge
    /// under an edited scene reuses the jobs the edit left alone
    /// (`pipeline::partial`). `None`, the default, keys a job by the whole
    /// scene: any edit reruns every job.
    fn job_key(_scene: &Self::Scene, _quality: Quality, _job: &Self::Job) -> Option<String> {
        None
    }
    /// The statistics and figure from the records of every replica, in
    /// index order; a record is its replica's outcomes in [`Figure::jobs`] order.
    fn finish(
        scene: &Self::Scene,
        quality: Quality,
        records: &[Vec<Self::Outcome>],
    ) -> Result<(Vec<Statistic>, FigureData)>;
    /// What the verdict rules need to know of the scene (recorded in the
    /// summary): none unless a rule reads this target.
    fn geometry(_scene: &Self::Scene) -> Geometry {
        Geometry::new()
    }
}

/// Runs the jobs of the replicas in `replicas` in parallel and returns one
/// list of outcomes per replica, in replica then job order. The only place
/// where replicas are fanned out: results do not depend on the thread count.
pub(crate) fn fan_out<J: Sync, O: Send>(
    replicas: Range<u64>,
    jobs_of: impl Fn(u64) -> Vec<J>,
    work: impl Fn(&J) -> u64 + Sync,
    run: impl Fn(&J) -> Result<O> + Sync,
    progress: &ProgressBar,
) -> Result<Vec<Vec<O>>> {
    let per_replica: Vec<Vec<J>> = replicas.map(jobs_of).collect();
    let counts: Vec<usize> = per_replica.iter().map(Vec::len).collect();
    let jobs: Vec<J> = per_replica.into_iter().flatten().collect();
    progress.set_length(jobs.iter().map(&work).sum());
    let outcomes: Vec<O> = jobs
        .par_iter()
        .map(|j| {
            let o = run(j)?;
            progress.inc(work(j));
            Ok(o)
        })
        .collect::<Result<_>>()?;
    let mut it = outcomes.into_iter();
    Ok(counts
        .into_iter()
        .map(|n| it.by_ref().take(n).collect())
        .collect())
}

/// Everything a target run needs.
pub struct RunContext {
    /// The scene file (for error messages and provenance).
    pub scene_file: PathBuf,
    /// The scene file's text.
    pub scene_text: String,
    /// Which quality profile to run.
    pub quality: Quality,
    /// Progress of the run; the run sets its length and advances it.
    pub progress: ProgressBar,
    /// The overrides applied to the scene file's text (`--set`, a sweep's
    /// point), recorded in the summary; `scene_text` is the effective scene.
    pub overrides: Vec<String>,
    /// Whether `scene_text` differs from the committed scene of the target.
    pub custom: bool,
}

impl RunContext {
    /// The context of scene `scene_text` read from `scene_file`, with a
    /// hidden progress bar (as the tests and the accuracy bench run).
    pub fn quiet(scene_file: &Path, scene_text: String, quality: Quality) -> Self {
        Self {
            scene_file: scene_file.to_path_buf(),
            scene_text,
            quality,
            progress: ProgressBar::hidden(),
            overrides: Vec::new(),
            custom: false,
        }
    }

    /// The context of target `id`'s committed scene below `root`.
    pub fn committed(
        root: &Path,
        id: &str,
        quality: Quality,
        progress: ProgressBar,
    ) -> Result<Self> {
        let scene_file = scene::path(root, id);
        let scene_text = scene::read(&scene_file)?;
        Ok(Self {
            scene_file,
            scene_text,
            quality,
            progress,
            overrides: Vec::new(),
            custom: false,
        })
    }
}

/// What a target run produces.
pub struct TargetOutput {
    /// Named statistics with standard errors.
    pub summary: Summary,
    /// The plotted data.
    pub figure: FigureData,
}

impl TargetOutput {
    /// The files a run writes for target `id` in `dir`, by extension.
    pub const FILES: [&'static str; 4] = ["png", "svg", "csv", "summary.yaml"];

    /// The path of output `ext` (one of [`Self::FILES`]) of target `id` in `dir`.
    pub fn file(dir: &Path, id: &str, ext: &str) -> PathBuf {
        dir.join(format!("{id}.{ext}"))
    }
}

/// A rough cost estimate of a run.
#[derive(Clone, Copy, Debug)]
pub struct Cost {
    /// Core-seconds, from the work count and the nominal engine speed.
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

/// A scene parsed and validated for one target: what every caller of a
/// target works with, whatever the figure's own types.
pub trait LoadedScene: Sync {
    /// The replica set at `quality`.
    fn replica_set(&self, quality: Quality) -> ReplicaSet;
    /// The cost of a whole run at `quality`.
    fn cost(&self, quality: Quality) -> Cost;
    /// One record per replica of `replicas`, in index order.
    fn simulate(
        &self,
        quality: Quality,
        replicas: Range<u64>,
        progress: &ProgressBar,
    ) -> Result<Vec<Value>> {
        self.simulate_jobs(quality, replicas, None, progress)
    }
    /// As [`LoadedScene::simulate`], each record holding only the outcomes
    /// of the jobs at positions `which` (ascending) of its replica's job
    /// list, when given.
    fn simulate_jobs(
        &self,
        quality: Quality,
        replicas: Range<u64>,
        which: Option<&[usize]>,
        progress: &ProgressBar,
    ) -> Result<Vec<Value>>;
    /// The [`Figure::job_key`] of each job of `replica`, in record order;
    /// `None` when the figure keys its jobs by the whole scene.
    fn job_keys(&self, quality: Quality, replica: u64) -> Option<Vec<String>>;
    /// The statistics and figure from the records of the complete replica set.
    fn finish(&self, quality: Quality, records: &[Value]) -> Result<(Vec<Statistic>, FigureData)>;
    /// The scene's geometry, as [`Figure::geometry`].
    fn geometry(&self) -> Geometry;
}

/// A registered figure target: the type-erased face of a [`Figure`].
pub struct Target {
    /// Id, also the scene and output file stem (`fig4`).
    pub id: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// Whether `--all` runs it ([`Figure::IN_ALL`]).
    pub in_all: bool,
    load: Loader,
}

/// Parses and validates a scene's text for one figure.
type Loader = fn(&str, &Path) -> Result<Box<dyn LoadedScene>, SceneError>;

impl Target {
    /// The entry of figure `F`.
    pub const fn of<F: Figure>() -> Self {
        Self {
            id: F::ID,
            description: F::DESCRIPTION,
            in_all: F::IN_ALL,
            load: load::<F>,
        }
    }

    /// Parses and validates scene `text` (read from `path`) for this target.
    pub fn load(&self, text: &str, path: &Path) -> Result<Box<dyn LoadedScene>, SceneError> {
        (self.load)(text, path)
    }

    /// The replica set the context's scene asks for.
    pub fn replicas(&self, ctx: &RunContext) -> Result<ReplicaSet> {
        Ok(self
            .load(&ctx.scene_text, &ctx.scene_file)?
            .replica_set(ctx.quality))
    }

    /// A whole run: every replica, then the aggregation.
    pub fn run(&self, ctx: &RunContext) -> Result<TargetOutput> {
        let scene = self.load(&ctx.scene_text, &ctx.scene_file)?;
        let set = scene.replica_set(ctx.quality);
        let records = scene.simulate(ctx.quality, 0..set.count, &ctx.progress)?;
        self.finish(&*scene, ctx, set, &records)
    }

    /// Every replica's record, in index order: what [`Target::aggregate`]
    /// reduces.
    pub fn simulate(&self, ctx: &RunContext) -> Result<Vec<Value>> {
        let scene = self.load(&ctx.scene_text, &ctx.scene_file)?;
        let set = scene.replica_set(ctx.quality);
        scene.simulate(ctx.quality, 0..set.count, &ctx.progress)
    }

    /// The statistics of the replica set with replica `r` left out, for each
    /// `r` in index order: the leave-one-out estimates of the jackknife, which
    /// carry every statistic's replica-to-replica covariance with every
    /// other (`check::golden`). Needs at least three records.
    pub fn leave_one_out(
        &self,
        ctx: &RunContext,
        records: &[Value],
    ) -> Result<Vec<Vec<Statistic>>> {
        if records.len() < 3 {
            bail!(
                "{}: a jackknife needs 3 replicas or more, not {}",
                self.id,
                records.len()
            );
        }
        let scene = self.load(&ctx.scene_text, &ctx.scene_file)?;
        (0..records.len())
            .map(|r| {
                let rest: Vec<Value> = records
                    .iter()
                    .enumerate()
                    .filter(|&(i, _)| i != r)
                    .map(|(_, v)| v.clone())
                    .collect();
                Ok(scene.finish(ctx.quality, &rest)?.0)
            })
            .collect()
    }

    /// The output from the records of the complete replica set, in index order.
    pub fn aggregate(&self, ctx: &RunContext, records: &[Value]) -> Result<TargetOutput> {
        let scene = self.load(&ctx.scene_text, &ctx.scene_file)?;
        let set = scene.replica_set(ctx.quality);
        self.finish(&*scene, ctx, set, records)
    }

    /// The output of `records` alone, some replicas of the set taken as an
    /// independent run of their own (a group of a sharded run's replicas,
    /// which `repro calibrate --from-parts` sets against the other groups).
    pub fn aggregate_group(&self, ctx: &RunContext, records: &[Value]) -> Result<TargetOutput> {
        let scene = self.load(&ctx.scene_text, &ctx.scene_file)?;
        let set = ReplicaSet {
            count: records.len() as u64,
            ..scene.replica_set(ctx.quality)
        };
        self.finish(&*scene, ctx, set, records)
    }

    fn finish(
        &self,
        scene: &dyn LoadedScene,
        ctx: &RunContext,
        set: ReplicaSet,
        records: &[Value],
    ) -> Result<TargetOutput> {
        let quality = ctx.quality;
        if records.len() as u64 != set.count {
            bail!(
                "{}: {} replica records for a replica set of {}",
                self.id,
                records.len(),
                set.count
            );
        }
        let (statistics, figure) = scene.finish(quality, records)?;
        Ok(TargetOutput {
            summary: Summary {
                target: self.id.into(),
                quality,
                seed: set.seed,
                seeds: crate::seeds::DERIVATION.into(),
                code_version: provenance::code_version(),
                records_from: Vec::new(),
                replicas: Some(set.count),
                scene: ctx.custom.then(|| ctx.scene_file.display().to_string()),
                overrides: ctx.overrides.clone(),
                geometry: scene.geometry(),
                statistics,
            },
            figure,
        })
    }

    /// Runs on the scene text at `scene_file` with a hidden progress bar
    /// (as the tests and the accuracy bench do).
    pub fn run_quiet(
        &self,
        scene_file: &Path,
        scene_text: String,
        quality: Quality,
    ) -> Result<TargetOutput> {
        self.run(&RunContext::quiet(scene_file, scene_text, quality))
    }
}

/// The scene of figure `F`.
struct Loaded<F: Figure>(F::Scene);

fn load<F: Figure>(text: &str, path: &Path) -> Result<Box<dyn LoadedScene>, SceneError> {
    let scene: F::Scene = scene::parse(text, path)?;
    if scene.target() != F::ID {
        return Err(SceneError::Field(
            path.into(),
            scene::FieldError::new("target", scene.target(), format!("`{}`", F::ID)),
        ));
    }
    Ok(Box::new(Loaded::<F>(scene)))
}

impl<F: Figure> LoadedScene for Loaded<F> {
    fn replica_set(&self, quality: Quality) -> ReplicaSet {
        ReplicaSet {
            count: self.0.replicas(quality),
            seed: self.0.seed(),
        }
    }

    fn cost(&self, quality: Quality) -> Cost {
        let work: u64 = (0..self.0.replicas(quality))
            .flat_map(|r| F::jobs(&self.0, quality, r))
            .map(|j| F::work(&self.0, quality, &j))
            .sum();
        Cost {
            core_seconds: work as f64 / F::WORK_PER_SECOND,
        }
    }

    fn simulate_jobs(
        &self,
        quality: Quality,
        replicas: Range<u64>,
        which: Option<&[usize]>,
        progress: &ProgressBar,
    ) -> Result<Vec<Value>> {
        let scene = &self.0;
        let chosen = |r| -> Vec<F::Job> {
            let all = F::jobs(scene, quality, r);
            match which {
                None => all,
                Some(w) => all
                    .into_iter()
                    .enumerate()
                    .filter(|(i, _)| w.binary_search(i).is_ok())
                    .map(|(_, j)| j)
                    .collect(),
            }
        };
        fan_out(
            replicas,
            chosen,
            |j| F::work(scene, quality, j),
            |j| F::run(scene, quality, j),
            progress,
        )?
        .into_iter()
        .map(|outcomes| serde_json::to_value(outcomes).context("encoding a replica record"))
        .collect()
    }

    fn job_keys(&self, quality: Quality, replica: u64) -> Option<Vec<String>> {
        F::jobs(&self.0, quality, replica)
            .iter()
            .map(|j| F::job_key(&self.0, quality, j))
            .collect()
    }

    fn finish(&self, quality: Quality, records: &[Value]) -> Result<(Vec<Statistic>, FigureData)> {
        let records: Vec<Vec<F::Outcome>> = records
            .iter()
            .enumerate()
            .map(|(i, r)| {
                Vec::<F::Outcome>::deserialize(r).with_context(|| {
                    format!("replica {i}: malformed record (a non-finite number reads as null)")
                })
            })
            .collect::<Result<_>>()?;
        F::finish(&self.0, quality, &records)
    }

    fn geometry(&self) -> Geometry {
        F::geometry(&self.0)
    }
}
