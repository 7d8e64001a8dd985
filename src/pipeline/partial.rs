//! Partial results: the replica records of one range of a target's replica
//! set, as written by `repro run <id> --replicas A..B` (or `--shard K/M`) to
//! `<dir>/<id>.partial-<A>-<B>.json`, and their merging by `repro merge`.
//!
//! A file records everything that decides its numbers: the scene text and
//! its hash, quality, base seed and code version. Merging checks that the
//! files agree on all of them and cover the replica set exactly once, then
//! hands the records to the target's aggregation in replica order, so the
//! merged outputs are bit-identical to those of a single run. Floats survive
//! the JSON text exactly: serde_json writes the shortest representation that
//! reads back to the same value, and the crate enables serde_json's
//! `float_roundtrip` parser, without which some values read back one unit in
//! the last place off (see the test below).

use super::fingerprint::Fingerprint;
use crate::output::write_atomic;
use crate::provenance;
use crate::scene::Quality;
use crate::target::{RunContext, Target};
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
}

/// The hash of a scene text recorded in partial results and cache keys.
pub fn scene_hash(text: &str) -> String {
    Fingerprint::new().bytes(text.as_bytes()).hex()
}

/// The file name of target `id`'s records of `replicas`.
pub(crate) fn file_name(id: &str, replicas: &Range<u64>) -> String {
    format!("{id}.partial-{}-{}.json", replicas.start, replicas.end)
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
    files
        .into_iter()
        .map(|f| read(&f).map(|p| (f, p)))
        .collect()
}

/// The complete replica set of one target, checked and in index order.
pub struct Merged {
    /// The target.
    pub target: &'static Target,
    /// The context to aggregate in (the scene the shards ran).
    pub context: RunContext,
    /// All records, replica 0 first.
    pub records: Vec<Value>,
}

/// Groups partial results by target and checks each group: one scene,
/// quality, seed and code version (this binary's), and every replica of the
/// set exactly once.
pub fn merge(parts: Vec<(PathBuf, Partial)>) -> Result<Vec<Merged>> {
    by_target(parts).map(|g| merge_one(g, Code::This)).collect()
}

/// [`merge`] of partial results computed by another code version, which
/// each group must share and is returned beside it. Only for a reader that
/// checks what this binary makes of the records against what that code
/// made of them (`repro calibrate --from-parts`): a merge for outputs must
/// be made by the code that ran the shards.
pub fn merge_recorded(parts: Vec<(PathBuf, Partial)>) -> Result<Vec<(Merged, String)>> {
    by_target(parts)
        .map(|g| {
            let code = g[0].1.code_version.clone();
            Ok((merge_one(g, Code::Recorded)?, code))
        })
        .collect()
}

fn by_target(parts: Vec<(PathBuf, Partial)>) -> impl Iterator<Item = Vec<(PathBuf, Partial)>> {
    let mut groups: BTreeMap<String, Vec<(PathBuf, Partial)>> = BTreeMap::new();
    for (f, p) in parts {
        groups.entry(p.target.clone()).or_default().push((f, p));
    }
    groups.into_values()
}

/// Whose code the partial results must come from.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Code {
    /// This binary's.
    This,
    /// Any one version, the same for every part.
    Recorded,
}

/// The replicas of one target's partial results, checked to belong
/// together (one target, scene, seed, quality, code and replica set) and to
/// cover the set once, in replica order.
fn merge_one(mut parts: Vec<(PathBuf, Partial)>, code: Code) -> Result<Merged> {
    let (first_file, first) = &parts[0];
    let id = first.target.clone();
    let target = targets::find(&id).with_context(|| format!("{}", first_file.display()))?;
    check_code(first_file, first, code)?;
    check_belong_together(&id, &parts)?;
    check_record_counts(&parts)?;
    if scene_hash(&first.scene_text) != first.scene_hash {
        bail!(
            "{}: scene text does not match its scene hash",
            first_file.display()
        );
    }
    parts.sort_by_key(|(_, p)| p.replicas);
    check_cover_once(&id, &parts)?;
    let (_, first) = &parts[0];
    let context = RunContext {
        scene_file: first.scene_file.clone(),
        scene_text: first.scene_text.clone(),
        quality: first.quality,
        progress: ProgressBar::hidden(),
        overrides: first.overrides.clone(),
        custom: first.custom,
    };
    let records = parts.into_iter().flat_map(|(_, p)| p.records).collect();
    Ok(Merged {
        target,
        context,
        records,
    })
}

/// With [`Code::This`], an error unless `first` (read from `first_file`)
/// was computed by this binary's code.
fn check_code(first_file: &Path, first: &Partial, code: Code) -> Result<()> {
    let here = provenance::code_version();
    if code == Code::This && first.code_version != here {
        bail!(
            "{}: computed by code version {}, but this repro is {here}; \
             merge with the binary that ran the shards, or rerun them",
            first_file.display(),
            first.code_version
        );
    }
    Ok(())
}

/// An error unless every part of target `id` has the first part's quality,
/// seed, scene hash, code version and replica count.
fn check_belong_together(id: &str, parts: &[(PathBuf, Partial)]) -> Result<()> {
    type Field = (&'static str, fn(&Partial) -> String);
    let fields: [Field; 5] = [
        ("quality", |p| p.quality.to_string()),
        ("seed", |p| p.seed.to_string()),
        ("scene hash", |p| p.scene_hash.clone()),
        ("code version", |p| p.code_version.clone()),
        ("replica count", |p| p.replica_count.to_string()),
    ];
    let (first_file, first) = &parts[0];
    for (f, p) in &parts[1..] {
        for (name, get) in &fields {
            if get(p) != get(first) {
                bail!(
                    "{id}: partial results do not belong together: {} has {name} {}, {} has {}",
                    first_file.display(),
                    get(first),
                    f.display(),
                    get(p)
                );
            }
        }
    }
    Ok(())
}

/// An error unless each part holds one record for each replica of a
/// non-empty range within its replica set.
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
    }
    Ok(())
}

/// An error unless the parts of target `id`, sorted by replica range,
/// cover the replica set with neither gap nor overlap.
fn check_cover_once(id: &str, parts: &[(PathBuf, Partial)]) -> Result<()> {
    let count = parts[0].1.replica_count;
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
