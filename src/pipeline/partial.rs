//! Partial results: the replica records of one range of a target's replica
//! set, as written by `repro run <id> --replicas A..B` (or `--shard K/M`) to
//! `<dir>/<id>.partial-<A>-<B>.json`, and their merging by `repro merge`.
//!
//! A file records everything that decides its numbers: the scene text and
//! its hash, quality, base seed and code version. Merging checks that the
//! files agree on the quality, the seed and the scene (apart from its
//! replica count, so that a set can grow) and cover the largest replica set
//! exactly once, recomputes a replica of every part this binary did not
//! compute under that scene, then hands the records to the target's
//! aggregation in replica order, so the merged outputs are bit-identical
//! to those of a single run.
//!
//! A scene edited after its shards ran keeps them: `repro merge
//! --rerun-changed` computes, for every replica, only the jobs whose key
//! ([`crate::target::Figure::job_key`]) the edit changed, into one rerun
//! file (`<id>.partial-0-<count>.rerun.json`), and the merge takes the
//! other jobs from the parts by key. One replica of every part is then
//! recomputed whole under the edited scene, so that a key missing an input
//! stops the merge rather than reusing a stale job.
//!
//! Floats survive the JSON text exactly: serde_json writes the shortest representation that
//! reads back to the same value, and the crate enables serde_json's
//! `float_roundtrip` parser, without which some values read back one unit in
//! the last place off (see the test below).

use super::fingerprint::Fingerprint;
use crate::output::write_atomic;
use crate::provenance;
use crate::scene::{self, Quality};
use crate::target::{RunContext, Target, TargetOutput};
use crate::targets;
use anyhow::{Context, Result, bail};
use indicatif::ProgressBar;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::BTreeMap;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// Version of the file layout; a reader refuses any other.
pub(crate) const FORMAT: u32 = 1;

/// One partial-results file.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Partial {
    /// `FORMAT`.
    pub format: u32,
    /// Target id.
    pub target: String,
    /// Quality profile run.
    pub quality: Quality,
    /// Base seed of the scene.
    pub seed: u64,
    /// Code version that computed the records (`provenance::code_version`).
    pub code_version: String,
    /// The scene file the shard read (provenance and error messages).
    pub scene_file: PathBuf,
    /// `scene_hash` of `scene_text`.
    pub scene_hash: String,
    /// The scene text, so that a merge aggregates exactly what was simulated.
    pub scene_text: String,
    /// The overrides behind `scene_text` (`RunContext::overrides`).
    #[serde(default)]
    pub overrides: Vec<String>,
    /// Whether `scene_text` is not the committed scene (`RunContext::custom`).
    #[serde(default)]
    pub custom: bool,
    /// Size of the whole replica set.
    pub replica_count: u64,
    /// The replicas held, `[start, end)`.
    pub replicas: [u64; 2],
    /// One record per replica, in index order (the target's own type).
    pub records: Vec<Value>,
    /// When given, a rerun: each record holds only the outcomes of these
    /// jobs (ascending positions in its replica's job list), the jobs an
    /// edit of the scene changed; the others come from the parts of the
    /// scene before the edit ([`rerun_changed`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub jobs: Option<Vec<usize>>,
}

/// The hash of a scene text recorded in partial results and cache keys.
pub fn scene_hash(text: &str) -> String {
    Fingerprint::new().bytes(text.as_bytes()).hex()
}

/// The file name of target `id`'s records of `replicas`.
pub(crate) fn file_name(id: &str, replicas: &Range<u64>) -> String {
    format!("{id}.partial-{}-{}.json", replicas.start, replicas.end)
}

/// The file name of target `id`'s rerun of `replicas`.
fn rerun_name(id: &str, replicas: &Range<u64>) -> String {
    format!(
        "{id}.partial-{}-{}.rerun.json",
        replicas.start, replicas.end
    )
}

/// Whether `name` is a partial-results file name.
fn is_partial_name(name: &str) -> bool {
    name.ends_with(".json") && name.contains(".partial-")
}

/// Parses `A..B` (end exclusive, A < B).
pub fn parse_range(s: &str) -> Result<Range<u64>, String> {
    let bad = || format!("`{s}`: expected A..B with whole numbers A < B (B exclusive), e.g. 0..4");
    let (a, b) = s.split_once("..").ok_or_else(bad)?;
    let (a, b): (u64, u64) = (a.parse().map_err(|_| bad())?, b.parse().map_err(|_| bad())?);
    if a >= b {
        return Err(bad());
    }
    Ok(a..b)
}

/// Parses `K/M`: shard K (from 0) of M.
pub fn parse_shard(s: &str) -> Result<(u64, u64), String> {
    let bad = || format!("`{s}`: expected K/M with whole numbers 0 <= K < M, e.g. 0/4");
    let (k, m) = s.split_once('/').ok_or_else(bad)?;
    let (k, m): (u64, u64) = (k.parse().map_err(|_| bad())?, m.parse().map_err(|_| bad())?);
    if k >= m {
        return Err(bad());
    }
    Ok((k, m))
}

/// Shard `k` of `m` of `range`: the k-th of m contiguous pieces whose sizes
/// differ by at most one.
pub fn shard(range: &Range<u64>, k: u64, m: u64) -> Range<u64> {
    let n = range.end - range.start;
    range.start + k * n / m..range.start + (k + 1) * n / m
}

/// The replicas a run computes: `replicas` (default: all `count`), then
/// shard `k/m` of those. Errors name the flag and the allowed range.
pub fn select(
    id: &str,
    quality: Quality,
    count: u64,
    replicas: Option<Range<u64>>,
    shard_of: Option<(u64, u64)>,
) -> Result<Range<u64>> {
    let range = replicas.unwrap_or(0..count);
    if range.end > count {
        bail!(
            "--replicas {}..{}: {id} at {quality} quality has {count} replicas (0..{count})",
            range.start,
            range.end
        );
    }
    let Some((k, m)) = shard_of else {
        return Ok(range);
    };
    check_shard_count(
        &format!("--shard {k}/{m}"),
        id,
        quality,
        range.end - range.start,
        m,
    )?;
    Ok(shard(&range, k, m))
}

/// Checks that `shards` shards of `replicas` replicas leave none empty;
/// `flag` names the option in the error.
pub fn check_shard_count(
    flag: &str,
    id: &str,
    quality: Quality,
    replicas: u64,
    shards: u64,
) -> Result<()> {
    if shards == 0 || shards > replicas {
        bail!(
            "{flag}: {shards} shards of {id}'s {replicas} replicas at {quality} quality; \
             use 1 to {replicas} shards (for more, raise quality.{quality}.replicas in the scene)"
        );
    }
    Ok(())
}

/// Simulates `replicas` of `target` and writes them to `dir`; returns the
/// file written.
pub fn compute(
    target: &Target,
    ctx: &RunContext,
    replicas: Range<u64>,
    dir: &Path,
) -> Result<PathBuf> {
    let scene = target.load(&ctx.scene_text, &ctx.scene_file)?;
    let set = scene.replica_set(ctx.quality);
    let records = scene.simulate(ctx.quality, replicas.clone(), &ctx.progress)?;
    let partial = Partial {
        format: FORMAT,
        target: target.id.into(),
        quality: ctx.quality,
        seed: set.seed,
        code_version: provenance::code_version(),
        scene_file: ctx.scene_file.clone(),
        scene_hash: scene_hash(&ctx.scene_text),
        scene_text: ctx.scene_text.clone(),
        overrides: ctx.overrides.clone(),
        custom: ctx.custom,
        replica_count: set.count,
        replicas: [replicas.start, replicas.end],
        records,
        jobs: None,
    };
    let path = dir.join(file_name(target.id, &replicas));
    write_atomic(&path, &serde_json::to_vec(&partial)?)
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(path)
}

/// Reads one partial-results file.
pub fn read(path: &Path) -> Result<Partial> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("{}: cannot read partial results", path.display()))?;
    let p: Partial = serde_json::from_str(&text)
        .with_context(|| format!("{}: not a partial-results file", path.display()))?;
    if p.format != FORMAT {
        bail!(
            "{}: partial-results format {} (this repro reads format {FORMAT})",
            path.display(),
            p.format
        );
    }
    Ok(p)
}

/// Every partial-results file named by `paths`: a directory stands for the
/// `*.partial-*.json` files in it, in name order.
pub fn read_all(paths: &[PathBuf]) -> Result<Vec<(PathBuf, Partial)>> {
    let mut files = Vec::new();
    for p in paths {
        if p.is_dir() {
            let mut found: Vec<PathBuf> = std::fs::read_dir(p)
                .with_context(|| format!("reading {}", p.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|f| {
                    f.file_name()
                        .and_then(|n| n.to_str())
                        .is_some_and(is_partial_name)
                })
                .collect();
            if found.is_empty() {
                bail!(
                    "{}: no partial results (<id>.partial-<A>-<B>.json) in this directory",
                    p.display()
                );
            }
            found.sort();
            files.extend(found);
        } else {
            files.push(p.clone());
        }
    }
    // A file named twice, or by name and through its directory, is read once.
    let mut seen = Vec::new();
    files.retain(|f| {
        let id = same_file_id(f);
        let new = !seen.contains(&id);
        seen.push(id);
        new
    });
    files
        .into_iter()
        .map(|f| read(&f).map(|p| (f, p)))
        .collect()
}

/// The complete replica set of one target, checked and in index order.
pub struct Merged {
    /// The target.
    pub target: &'static Target,
    /// The context to aggregate in: the scene of the largest replica set
    /// among the parts, read as the committed scene when it says the same.
    pub context: RunContext,
    /// All records, replica 0 first.
    pub records: Vec<Value>,
    /// The replicas recomputed here to vouch for parts from another code
    /// version or another replica count ([`merge`]).
    pub rechecked: Vec<Recheck>,
    /// The code versions that computed the records, in part order, each once.
    pub code_versions: Vec<String>,
    /// Whether reruns replaced some jobs of the parts ([`rerun_changed`]).
    pub edited: bool,
}

impl Merged {
    /// The outputs of the merged set, its summary naming the code versions
    /// of the records where they are not (only) this binary's.
    pub fn aggregate(&self) -> Result<TargetOutput> {
        let mut out = self.target.aggregate(&self.context, &self.records)?;
        if self.code_versions != [out.summary.code_version.as_str()] {
            out.summary.records_from = self.code_versions.clone();
        }
        Ok(out)
    }
}

/// One replica recomputed by this binary under the merged scene and found
/// equal, bit for bit, to the record a part holds for it.
#[derive(Clone, Debug)]
pub struct Recheck {
    /// The part holding the record.
    pub file: PathBuf,
    /// The code version that computed it.
    pub code_version: String,
    /// The replica count of the scene it was computed under.
    pub replica_count: u64,
    /// The replica.
    pub replica: u64,
}

/// For each target among `parts` whose committed scene below `root` is
/// not the scene its parts ran, the rerun of the jobs the edit changed
/// ([`crate::target::Figure::job_key`]): every replica of the parts' set,
/// only those jobs, computed under the committed scene and written beside
/// the parts of the largest set as `<id>.partial-0-<count>.rerun.json`,
/// replacing the target's earlier reruns, on disk and in `parts`. A rerun
/// already there of the committed scene and the same jobs is kept. Every
/// target is checked before any is computed. Returns the files written.
pub fn rerun_changed(
    parts: &mut Vec<(PathBuf, Partial)>,
    root: &Path,
    progress: &ProgressBar,
) -> Result<Vec<PathBuf>> {
    let mut ids: Vec<&str> = parts.iter().map(|(_, p)| p.target.as_str()).collect();
    ids.sort_unstable();
    ids.dedup();
    let mut todo = Vec::new();
    for id in ids {
        if let Some(r) = plan_rerun(parts, id, root)? {
            todo.push(r);
        }
    }
    let mut written = Vec::new();
    for r in todo {
        let records = r
            .scene
            .simulate_jobs(r.quality, 0..r.count, Some(&r.jobs), progress)?;
        let rerun = Partial {
            format: FORMAT,
            target: r.id.clone(),
            quality: r.quality,
            seed: r.seed,
            code_version: provenance::code_version(),
            scene_hash: scene_hash(&r.text),
            scene_file: r.scene_file,
            scene_text: r.text,
            overrides: Vec::new(),
            custom: false,
            replica_count: r.count,
            replicas: [0, r.count],
            records,
            jobs: Some(r.jobs),
        };
        write_atomic(&r.path, &serde_json::to_vec(&rerun)?)
            .with_context(|| format!("writing {}", r.path.display()))?;
        let written_id = same_file_id(&r.path);
        for earlier in &r.replaced {
            if same_file_id(earlier) != written_id {
                std::fs::remove_file(earlier).with_context(|| {
                    format!("removing the replaced rerun {}", earlier.display())
                })?;
            }
        }
        parts.retain(|(f, _)| !r.replaced.contains(f));
        parts.push((r.path.clone(), rerun));
        written.push(r.path);
    }
    Ok(written)
}

/// A rerun to compute: target `id`'s changed `jobs` of every replica of
/// its `count`, under the committed scene `text`, into `path`.
struct PlannedRerun {
    id: String,
    scene: Box<dyn crate::target::LoadedScene>,
    scene_file: PathBuf,
    text: String,
    quality: Quality,
    seed: u64,
    count: u64,
    jobs: Vec<usize>,
    path: PathBuf,
    /// The target's earlier reruns, removed once the new one is written.
    replaced: Vec<PathBuf>,
}

/// The canonical path of `f` where it exists, so that two spellings of
/// one file compare equal.
fn same_file_id(f: &Path) -> PathBuf {
    std::fs::canonicalize(f).unwrap_or_else(|_| f.to_path_buf())
}

/// The rerun target `id`'s parts need under its committed scene, if any.
fn plan_rerun(parts: &[(PathBuf, Partial)], id: &str, root: &Path) -> Result<Option<PlannedRerun>> {
    let of_id = |rerun: bool| {
        parts
            .iter()
            .filter(move |(_, p)| p.target == id && p.jobs.is_some() == rerun)
    };
    let Some((file, base)) = of_id(false).max_by_key(|(_, p)| p.replica_count) else {
        return Ok(None);
    };
    let target = targets::find(id).with_context(|| format!("{}", file.display()))?;
    let scene_file = scene::path(root, id);
    let text = scene::read(&scene_file)?;
    let reruns: Vec<&(PathBuf, Partial)> = of_id(true).collect();
    if scene::same_scene(&text, &base.scene_text) {
        if let Some((f, _)) = reruns.first() {
            bail!(
                "{}: {id}'s committed scene is again the one its parts ran, and this rerun \
                 edits it into another; remove it to merge the parts alone",
                f.display()
            );
        }
        return Ok(None);
    }
    let (old, new) = (
        target.load(&base.scene_text, &base.scene_file)?,
        target.load(&text, &scene_file)?,
    );
    let set = new.replica_set(base.quality);
    if set.count != base.replica_count || set.seed != base.seed {
        bail!(
            "{}: {id}'s committed scene asks for {} replicas of seed {}, the parts hold {} \
             of seed {}: a rerun edits the jobs of one set; run the shards of the scene instead",
            scene_file.display(),
            set.count,
            set.seed,
            base.replica_count,
            base.seed
        );
    }
    let whole = || {
        anyhow::anyhow!(
            "{id}: its jobs are keyed by the whole scene, so an edit reruns them all; \
             run the shards of the edited scene instead"
        )
    };
    let changed = |r: u64| -> Result<Vec<usize>> {
        let was = old.job_keys(base.quality, r).ok_or_else(whole)?;
        let now = new.job_keys(base.quality, r).ok_or_else(whole)?;
        Ok((0..now.len()).filter(|&i| !was.contains(&now[i])).collect())
    };
    let jobs = changed(0)?;
    for r in 1..set.count {
        if changed(r)? != jobs {
            bail!(
                "{id}: the edit changes other jobs in replica {r} than in replica 0; \
                 run the shards of the edited scene instead"
            );
        }
    }
    let done = reruns.iter().any(|(_, r)| {
        scene::same_scene(&text, &r.scene_text)
            && r.replica_count == set.count
            && r.jobs.as_ref() == Some(&jobs)
    });
    if done {
        return Ok(None);
    }
    let dir = file.parent().unwrap_or(Path::new("."));
    Ok(Some(PlannedRerun {
        id: id.into(),
        scene: new,
        scene_file,
        text,
        quality: base.quality,
        seed: set.seed,
        count: set.count,
        jobs,
        path: dir.join(rerun_name(id, &(0..set.count))),
        replaced: reruns.iter().map(|(f, _)| f.clone()).collect(),
    }))
}

/// Groups partial results by target and checks each group: one quality,
/// seed and scene apart from its replica count, and every replica of the
/// largest set exactly once. A set may so grow: shards of more replicas
/// are added later, by later code. Each part computed by another code
/// version than this binary's, or under another replica count than the
/// merged scene's, is vouched for by recomputing the first replica of the
/// first part of each such (code version, scene) here, under the merged
/// scene: its record must come out bit for bit, or nothing is merged.
/// `root` holds the committed scenes; `progress` shows the recomputations.
pub fn merge(
    parts: Vec<(PathBuf, Partial)>,
    root: &Path,
    progress: &ProgressBar,
) -> Result<Vec<Merged>> {
    by_target(parts)
        .map(|g| {
            let (mut m, todo) = merge_one(g, root)?;
            m.rechecked = recheck(&m, todo, progress)?;
            Ok(m)
        })
        .collect()
}

/// [`merge`] without the recomputations, whatever code computed the
/// parts. Only for a reader that checks what this binary makes of the
/// records against what a checked merge made of them (`repro calibrate
/// --from-parts` requires the committed summary bit for bit).
pub fn merge_recorded(parts: Vec<(PathBuf, Partial)>, root: &Path) -> Result<Vec<Merged>> {
    by_target(parts)
        .map(|g| Ok(merge_one(g, root)?.0))
        .collect()
}

fn by_target(parts: Vec<(PathBuf, Partial)>) -> impl Iterator<Item = Vec<(PathBuf, Partial)>> {
    let mut groups: BTreeMap<String, Vec<(PathBuf, Partial)>> = BTreeMap::new();
    for (f, p) in parts {
        groups.entry(p.target.clone()).or_default().push((f, p));
    }
    groups.into_values()
}

/// The replicas of one target's partial results, checked to belong
/// together (one target, quality, seed and scene apart from its replica
/// count) and to cover the largest set once, in replica order, reruns
/// assembled in ([`assemble`]); beside them, the replicas [`recheck`] must
/// recompute before they are used.
fn merge_one(group: Vec<(PathBuf, Partial)>, root: &Path) -> Result<(Merged, Vec<Recheck>)> {
    let id = group[0].1.target.clone();
    let target = targets::find(&id).with_context(|| format!("{}", group[0].0.display()))?;
    for (f, p) in &group {
        if scene_hash(&p.scene_text) != p.scene_hash {
            bail!("{}: scene text does not match its scene hash", f.display());
        }
    }
    let (mut reruns, mut parts): (Vec<_>, Vec<_>) =
        group.into_iter().partition(|(_, p)| p.jobs.is_some());
    if parts.is_empty() {
        bail!(
            "{id}: only reruns ({}), none of the parts they edit",
            reruns[0].0.display()
        );
    }
    check_belong_together(&id, &parts)?;
    check_record_counts(&parts)?;
    parts.sort_by_key(|(_, p)| p.replicas);
    let largest = parts
        .iter()
        .map(|(_, p)| p.replica_count)
        .max()
        .unwrap_or(0);
    check_cover_once(&id, &parts, largest)?;
    // The first part of the largest set gives the scene, or the reruns'.
    let set = parts
        .iter()
        .position(|(_, p)| p.replica_count == largest)
        .unwrap_or(0);
    let scene_of = if reruns.is_empty() {
        &parts[set]
    } else {
        check_reruns(&id, &parts[set], &mut reruns)?;
        &reruns[0]
    };
    let context = context_of(root, &id, &scene_of.1)?;
    let edited = !reruns.is_empty();
    let mut todo = recheckable(&parts, largest, edited);
    todo.extend(recheckable(&reruns, largest, false));
    let mut code_versions: Vec<String> = Vec::new();
    for (_, p) in parts.iter().chain(&reruns) {
        if !code_versions.contains(&p.code_version) {
            code_versions.push(p.code_version.clone());
        }
    }
    let base = (
        parts[set].1.scene_text.clone(),
        parts[set].1.scene_file.clone(),
    );
    let records: Vec<Value> = parts.into_iter().flat_map(|(_, p)| p.records).collect();
    let records = if edited {
        assemble(target, &base, &context, records, reruns)?
    } else {
        records
    };
    let merged = Merged {
        target,
        context,
        records,
        rechecked: Vec::new(),
        code_versions,
        edited,
    };
    Ok((merged, todo))
}

/// An error unless `reruns` (sorted here) share one scene, the quality and
/// seed of the parts, of which `base` is one of the largest set, and cover
/// that set once.
fn check_reruns(
    id: &str,
    base: &(PathBuf, Partial),
    reruns: &mut [(PathBuf, Partial)],
) -> Result<()> {
    check_record_counts(reruns)?;
    reruns.sort_by_key(|(_, p)| p.replicas);
    let (f, p) = &base;
    for (g, r) in reruns.iter() {
        let apart = |what: String| {
            anyhow::anyhow!(
                "{id}: the rerun {} does not belong to the parts: it and {} {what}",
                g.display(),
                f.display()
            )
        };
        if let Some(what) = other_run(r, p) {
            return Err(apart(what));
        }
        if r.replica_count != p.replica_count {
            return Err(apart(format!(
                "have sets of {} and {} replicas",
                r.replica_count, p.replica_count
            )));
        }
        if r.scene_text != reruns[0].1.scene_text {
            bail!(
                "{id}: the reruns {} and {} ran different scenes",
                reruns[0].0.display(),
                g.display()
            );
        }
    }
    check_cover_once(id, reruns, p.replica_count)
}

/// The records of the reruns' scene: each replica's jobs, in its job list's
/// order, from the rerun that holds them or else from the parts' record
/// `records` of the job with the same key ([`crate::target::Figure::job_key`]),
/// or an error naming a job that is in neither.
fn assemble(
    target: &Target,
    (base_text, base_file): &(String, PathBuf),
    ctx: &RunContext,
    records: Vec<Value>,
    reruns: Vec<(PathBuf, Partial)>,
) -> Result<Vec<Value>> {
    let old = target.load(base_text, base_file)?;
    let new = target.load(&ctx.scene_text, &ctx.scene_file)?;
    let mut out = Vec::with_capacity(records.len());
    let mut records = records.into_iter();
    for (f, part) in reruns {
        let jobs = part.jobs.unwrap_or_default();
        for (rerun, r) in part.records.into_iter().zip(part.replicas[0]..) {
            let keys = |scene: &dyn crate::target::LoadedScene| {
                scene.job_keys(ctx.quality, r).with_context(|| {
                    format!(
                        "{}: {}'s jobs are keyed by the whole scene, so no rerun can be merged \
                         with parts of another scene; rerun its shards",
                        f.display(),
                        target.id
                    )
                })
            };
            let (was, now) = (keys(&*old)?, keys(&*new)?);
            let held = match records.next() {
                Some(Value::Array(a)) if a.len() == was.len() => a,
                _ => bail!(
                    "{}: replica {r} of the parts is not a list of the {} job outcomes of their scene",
                    target.id,
                    was.len()
                ),
            };
            let rerun = array(rerun, &f, r)?;
            if rerun.len() != jobs.len() || jobs.last().is_some_and(|&j| j >= now.len()) {
                bail!(
                    "{}: replica {r} holds {} outcomes for the rerun jobs {jobs:?} of its {} jobs",
                    f.display(),
                    rerun.len(),
                    now.len()
                );
            }
            let mut record = Vec::with_capacity(now.len());
            for (i, key) in now.iter().enumerate() {
                let outcome = match jobs.binary_search(&i) {
                    Ok(k) => Some(rerun[k].clone()),
                    Err(_) => was.iter().position(|k| k == key).map(|j| held[j].clone()),
                };
                record.push(outcome.with_context(|| {
                    format!(
                        "{}: job {i} of replica {r} changed since the parts were computed and \
                         is not rerun; `repro merge --rerun-changed` reruns it",
                        f.display()
                    )
                })?);
            }
            out.push(Value::Array(record));
        }
    }
    Ok(out)
}

/// Record `v` of replica `r` in `file` as its list of outcomes.
fn array(v: Value, file: &Path, r: u64) -> Result<Vec<Value>> {
    match v {
        Value::Array(a) => Ok(a),
        _ => bail!(
            "{}: the record of replica {r} is not a list of job outcomes",
            file.display()
        ),
    }
}

/// The context of part `set`'s scene: the committed scene of `id` below
/// `root` when the two say the same (overrides that give the committed
/// scene are none), else the part's own, which is then not the committed
/// scene whatever the part recorded (the committed one may have changed).
fn context_of(root: &Path, id: &str, set: &Partial) -> Result<RunContext> {
    let committed = scene::path(root, id);
    if let Ok(text) = scene::read(&committed)
        && scene::same_scene(&text, &set.scene_text)
    {
        return RunContext::committed(root, id, set.quality, ProgressBar::hidden());
    }
    Ok(RunContext {
        scene_file: set.scene_file.clone(),
        scene_text: set.scene_text.clone(),
        quality: set.quality,
        progress: ProgressBar::hidden(),
        overrides: set.overrides.clone(),
        custom: true,
    })
}

/// The first replica of the first part of each (code version, scene) that
/// is not this binary's under the merged scene, for [`recheck`] to
/// recompute: parts of another code, of a set of other than `largest`
/// replicas, or, when `edited` (reruns replace some of their jobs), all.
fn recheckable(parts: &[(PathBuf, Partial)], largest: u64, edited: bool) -> Vec<Recheck> {
    let here = provenance::code_version();
    let mut seen: Vec<(&str, &str)> = Vec::new();
    let mut out = Vec::new();
    for (f, p) in parts {
        let key = (p.code_version.as_str(), p.scene_hash.as_str());
        let native = p.code_version == here && p.replica_count == largest && !edited;
        if native || seen.contains(&key) {
            continue;
        }
        seen.push(key);
        out.push(Recheck {
            file: f.clone(),
            code_version: p.code_version.clone(),
            replica_count: p.replica_count,
            replica: p.replicas[0],
        });
    }
    out
}

/// Recomputes each of `todo` under the merged scene and returns them, or
/// an error naming the first whose record differs.
fn recheck(m: &Merged, todo: Vec<Recheck>, progress: &ProgressBar) -> Result<Vec<Recheck>> {
    let ctx = &m.context;
    let scene = m.target.load(&ctx.scene_text, &ctx.scene_file)?;
    let here = provenance::code_version();
    let mut done: Vec<u64> = Vec::new();
    for c in &todo {
        let r = c.replica;
        if done.contains(&r) {
            continue;
        }
        let again = scene.simulate(ctx.quality, r..r + 1, progress)?;
        let [again] = again.as_slice() else {
            bail!(
                "{}: replica {r} recomputed to {} records",
                m.target.id,
                again.len()
            );
        };
        let held = &m.records[r as usize];
        if serde_json::to_string(again)? == serde_json::to_string(held)? {
            done.push(r);
            continue;
        }
        let merged = m.records.len();
        if m.edited {
            bail!(
                "{}: replica {r}, computed by code version {} and merged with reruns of the \
                 jobs an edit of the scene changed, is not what this repro ({here}) computes \
                 under the edited scene: the code changed its numbers, a record was altered, or \
                 a job the edit changed kept its key ({}'s `job_key` misses an input); run the \
                 shards of the edited scene",
                c.file.display(),
                c.code_version,
                m.target.id
            );
        }
        if c.code_version == here {
            bail!(
                "{}: replica {r}, computed by this code in a set of {}, is not what it computes \
                 in the merged set of {merged}: {}'s jobs depend on the replica count, which they \
                 must not; rerun those shards under the merged scene",
                c.file.display(),
                c.replica_count,
                m.target.id
            );
        }
        bail!(
            "{}: replica {r}, computed by code version {}, is not what this repro ({here}) \
             computes for it under the merged scene; rerun those shards with this binary",
            c.file.display(),
            c.code_version
        );
    }
    Ok(todo)
}

/// An error unless every part of target `id` has the first part's quality
/// and seed, and its scene apart from the replica count.
fn check_belong_together(id: &str, parts: &[(PathBuf, Partial)]) -> Result<()> {
    let (first_file, first) = &parts[0];
    for (f, p) in &parts[1..] {
        let apart = |what: String| {
            anyhow::anyhow!(
                "{id}: partial results do not belong together: {} and {} {what}",
                first_file.display(),
                f.display()
            )
        };
        if let Some(what) = other_run(first, p) {
            return Err(apart(what));
        }
        if !scene::same_apart_from_replicas(&first.scene_text, &p.scene_text) {
            return Err(apart(format!(
                "ran different scenes (hashes {} and {}), not only in their replica counts",
                first.scene_hash, p.scene_hash
            )));
        }
    }
    Ok(())
}

/// How `b` differs from `a` in quality or seed (`have seed 1 and 2`), if
/// it does: parts of one replica set agree in both.
fn other_run(a: &Partial, b: &Partial) -> Option<String> {
    type Field = (&'static str, fn(&Partial) -> String);
    let fields: [Field; 2] = [
        ("quality", |p| p.quality.to_string()),
        ("seed", |p| p.seed.to_string()),
    ];
    fields
        .iter()
        .find(|(_, get)| get(a) != get(b))
        .map(|(name, get)| format!("have {name} {} and {}", get(a), get(b)))
}

/// An error unless each part holds one record for each replica of a
/// non-empty range within its replica set, and a rerun's jobs ascend.
fn check_record_counts(parts: &[(PathBuf, Partial)]) -> Result<()> {
    for (f, p) in parts {
        let [a, b] = p.replicas;
        if a >= b || b > p.replica_count || p.records.len() as u64 != b - a {
            bail!(
                "{}: holds {} records for replicas {a}..{b} of a set of {}",
                f.display(),
                p.records.len(),
                p.replica_count
            );
        }
        if let Some(jobs) = &p.jobs
            && !jobs.windows(2).all(|w| w[0] < w[1])
        {
            bail!("{}: its rerun jobs {jobs:?} do not ascend", f.display());
        }
    }
    Ok(())
}

/// An error unless the parts of target `id`, sorted by replica range,
/// cover the replica set `0..count` with neither gap nor overlap.
fn check_cover_once(id: &str, parts: &[(PathBuf, Partial)], count: u64) -> Result<()> {
    let mut next = 0;
    let mut previous: Option<&Path> = None;
    for (f, p) in parts {
        let [a, b] = p.replicas;
        if a > next {
            bail!(
                "{id}: replicas {next}..{a} of 0..{count} are missing (no partial results cover them)"
            );
        }
        if a < next {
            bail!(
                "{id}: replicas {a}..{} are in both {} and {}",
                next.min(b),
                previous.map_or_else(String::new, |p| p.display().to_string()),
                f.display()
            );
        }
        next = b;
        previous = Some(f);
    }
    if next < count {
        bail!(
            "{id}: replicas {next}..{count} of 0..{count} are missing (no partial results cover them)"
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::RngExt;

    #[test]
    fn floats_survive_the_json_text_bit_for_bit() {
        // 130.65331632653061 reads back one unit in the last place low
        // without serde_json's `float_roundtrip` feature.
        let mut values = vec![
            130.653_316_326_530_61,
            f64::MIN_POSITIVE,
            f64::MAX,
            5e-324,
            -0.0,
        ];
        let mut rng = crate::seeds::rng(7, &[0]);
        values.extend(
            (0..100_000)
                .map(|_| f64::from_bits(rng.random::<u64>()))
                .filter(|x| x.is_finite()),
        );
        values.extend((0..100_000).map(|_| rng.random::<f64>() * 1e3));
        let text = serde_json::to_string(&values).unwrap();
        let back: Vec<f64> = serde_json::from_str(&text).unwrap();
        let bad: Vec<_> = values
            .iter()
            .zip(&back)
            .filter(|(a, b)| a.to_bits() != b.to_bits())
            .take(3)
            .collect();
        assert!(bad.is_empty(), "{bad:?}");
    }

    #[test]
    fn shards_cover_the_range_once_in_near_equal_pieces() {
        for (range, m) in [(0..16, 4), (3..10, 3), (0..5, 5), (0..4, 1)] {
            let pieces: Vec<_> = (0..m).map(|k| shard(&range, k, m)).collect();
            assert_eq!(pieces[0].start, range.start);
            assert_eq!(pieces[m as usize - 1].end, range.end);
            for w in pieces.windows(2) {
                assert_eq!(w[0].end, w[1].start);
            }
            let sizes: Vec<u64> = pieces.iter().map(|p| p.end - p.start).collect();
            assert!(
                sizes.iter().max().unwrap() - sizes.iter().min().unwrap() <= 1,
                "{sizes:?}"
            );
        }
    }

    #[test]
    fn ranges_and_shards_parse_strictly() {
        assert_eq!(parse_range("2..5"), Ok(2..5));
        for bad in ["5..2", "3..3", "a..4", "0-4", "..4"] {
            assert!(parse_range(bad).is_err(), "{bad}");
        }
        assert_eq!(parse_shard("1/4"), Ok((1, 4)));
        for bad in ["4/4", "1/0", "x/2", "1"] {
            assert!(parse_shard(bad).is_err(), "{bad}");
        }
    }
}
