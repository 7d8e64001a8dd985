//! `repro run`: targets to their outputs, or some replicas to partial
//! results; a scene from any file, fields overridden, a sweep over one, or
//! replicas added until a standard error is reached.

use super::{Jobs, OutDir, outputs, progress_bar, selected};
use anyhow::{Context, Result, bail};
use clap::Args;
use repro::output::{RunTime, Statistic, Summary, write_atomic};
use repro::pipeline::until_se::{self, Step};
use repro::pipeline::{cache, partial, sweep};
use repro::scene::overrides::{self, Override, Sweep};
use repro::scene::{self, Quality};
use repro::target::{RunContext, Target, TargetOutput};
use repro::targets;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

#[derive(Args)]
pub(crate) struct RunArgs {
    /// Target ids (see `repro list`).
    ids: Vec<String>,
    /// Run every registered target.
    #[arg(long, conflicts_with = "ids")]
    all: bool,
    /// Quality profile of the scene.
    #[arg(long, value_parser = super::quality_parser(), default_value_t = Quality::Paper)]
    quality: Quality,
    #[command(flatten)]
    out: OutDir,
    #[command(flatten)]
    jobs: Jobs,
    /// Rebuild even when the outputs are up to date (same scene, quality and code).
    #[arg(long)]
    force: bool,
    /// Compute only these replicas (A..B, end exclusive) and write partial
    /// results <id>.partial-<A>-<B>.json to --out, for `repro merge`.
    #[arg(long, value_parser = partial::parse_range, requires = "out")]
    replicas: Option<Range<u64>>,
    /// Compute shard K (from 0) of M of the replicas (of --replicas, if
    /// given) and write partial results to --out.
    #[arg(long, value_parser = partial::parse_shard, requires = "out")]
    shard: Option<(u64, u64)>,
    /// Read the scene from FILE instead of paper/scenes/<id>.yaml; the
    /// target is the file's `target` (name it too, and it must agree).
    #[arg(long, value_name = "FILE", conflicts_with = "all")]
    scene: Option<PathBuf>,
    /// Override a scene field, validated as the scene file would be
    /// (repeatable; `null` removes an optional key), e.g.
    /// --set physics.mass_b=2 --set system.lz=64.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Run the target once per value of a numeric scene field, each point
    /// with a seed of its own, e.g. --sweep system.lz=16,32,64; writes every
    /// point's outputs and <id>.sweep.{csv,png,svg}.
    #[arg(long, value_name = "KEY=V1,V2,...", conflicts_with_all = ["replicas", "shard", "all"])]
    sweep: Option<String>,
    /// Add replicas, round after round, until the largest standard error of
    /// the --statistic statistics is at most SE; writes the run of the scene
    /// with quality.<q>.replicas set to the count reached (a custom run).
    #[arg(
        long,
        value_name = "SE",
        value_parser = parse_until_se,
        conflicts_with_all = ["replicas", "shard", "sweep", "all"]
    )]
    until_se: Option<f64>,
    /// With --until-se: the statistics whose errors count, a name prefix
    /// with `*` wildcards, e.g. 'gamma.*' [default: the headline statistics].
    #[arg(long, value_name = "PATTERN", requires = "until_se")]
    statistic: Option<String>,
    /// With --until-se: at most this many replicas [default: 16 times the
    /// scene's replicas].
    #[arg(long, value_name = "N", requires = "until_se")]
    max_replicas: Option<u64>,
}

/// `--until-se`: a finite standard error > 0.
fn parse_until_se(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
        _ => Err(format!(
            "`{text}` is not an allowed standard error: allowed are finite numbers in (0, inf)"
        )),
    }
}

/// One run to make: a target, its effective scene, and where it goes.
struct Planned {
    target: &'static Target,
    ctx: RunContext,
    out: PathBuf,
}

/// The `target:` of the scene file at `path`.
fn target_of(path: &Path, text: &str) -> Result<&'static Target> {
    let tree: serde_yaml_ng::Value = serde_yaml_ng::from_str(text)
        .map_err(|e| scene::SceneError::Parse(path.into(), e.to_string()))?;
    let Some(id) = tree.get("target").and_then(|t| t.as_str()) else {
        bail!(
            "{}: invalid scene: no `target` (one of: {})",
            path.display(),
            targets::TARGETS
                .iter()
                .map(|t| t.id)
                .collect::<Vec<_>>()
                .join(", ")
        );
    };
    targets::find(id).with_context(|| format!("--scene {}: field `target`", path.display()))
}

/// The base scene of each target: (target, scene file, text).
pub(crate) fn scenes(root: &Path, a: &RunArgs) -> Result<Vec<(&'static Target, PathBuf, String)>> {
    let Some(file) = &a.scene else {
        return selected(&a.ids, a.all)?
            .into_iter()
            .map(|t| {
                let path = scene::path(root, t.id);
                let text = scene::read(&path)?;
                Ok((t, path, text))
            })
            .collect();
    };
    Ok(vec![scene_file(file, &a.ids)?])
}

/// The scene at `file` with its target, which the ids named (none, or
/// that target's) must agree with.
pub(crate) fn scene_file(
    file: &Path,
    ids: &[String],
) -> Result<(&'static Target, PathBuf, String)> {
    let text = scene::read(file)?;
    let t = target_of(file, &text)?;
    match ids {
        [] => {}
        [id] if id == t.id => {}
        [id] => bail!(
            "--scene {}: field `target` is `{}`, not the `{id}` named (a scene file belongs to one target)",
            file.display(),
            t.id
        ),
        _ => bail!("--scene reads one target's scene: name at most that target"),
    }
    Ok((t, file.to_path_buf(), text))
}

/// The context of `target` on `text` (read from `file`) with `overrides`,
/// validated: every error a scene file can have is reported here, before
/// anything is written.
pub(crate) fn context(
    root: &Path,
    target: &Target,
    file: &Path,
    text: &str,
    overrides: &[Override],
    quality: Quality,
) -> Result<RunContext> {
    let effective = overrides::apply(text, overrides)
        .with_context(|| format!("{}: applying the overrides", file.display()))?;
    // Errors name the file and the overrides: their line numbers are those
    // of the effective scene.
    let shown = if overrides.is_empty() {
        file.to_path_buf()
    } else {
        let list: Vec<&str> = overrides.iter().map(Override::text).collect();
        PathBuf::from(format!(
            "{} with --set {}",
            file.display(),
            list.join(" --set ")
        ))
    };
    target.load(&effective, &shown)?;
    let committed = scene::read(&scene::path(root, target.id)).ok();
    Ok(RunContext {
        scene_file: file.to_path_buf(),
        custom: committed.as_deref() != Some(effective.as_str()),
        scene_text: effective,
        quality,
        progress: progress_bar(target.id),
        overrides: overrides.iter().map(|o| o.text().to_string()).collect(),
    })
}

/// Where a run goes: `--out`, else `figures/` for the committed scene, else
/// `runs/<id>-<hash of the effective scene>/`, so that a custom scene never
/// writes into `figures/` by accident.
fn out_dir(root: &Path, a: &RunArgs, id: &str, ctx: &RunContext, tag: &str) -> PathBuf {
    match &a.out.out {
        Some(dir) => dir.clone(),
        None if !ctx.custom && tag.is_empty() => a.out.resolve(root),
        None => {
            let hash = partial::scene_hash(&ctx.scene_text);
            root.join("runs").join(format!("{id}{tag}-{}", &hash[..8]))
        }
    }
}

/// Where a sweep goes: `--out`, else `runs/<id>-sweep-<key>-<hash>/`, the
/// hash covering the base scene and the swept values.
fn sweep_dir(root: &Path, a: &RunArgs, id: &str, base: &RunContext, sw: &Sweep) -> PathBuf {
    match &a.out.out {
        Some(dir) => dir.clone(),
        None => {
            let hash = partial::scene_hash(&format!("{}\n{:?}", base.scene_text, sw.values));
            root.join("runs")
                .join(format!("{id}-sweep-{}-{}", sw.key(), &hash[..8]))
        }
    }
}

/// Writes the effective scene beside the outputs of a custom run.
fn write_scene(out: &Path, id: &str, ctx: &RunContext) -> Result<()> {
    if ctx.custom {
        write_atomic(
            &out.join(format!("{id}.scene.yaml")),
            ctx.scene_text.as_bytes(),
        )?;
    }
    Ok(())
}

/// Writes a run's outputs with their cache key, and its run time.
fn write_result(
    out: &Path,
    id: &str,
    result: &TargetOutput,
    stamp: &cache::Stamp,
    quality: Quality,
    seconds: f64,
) -> Result<()> {
    cache::write(out, result, stamp)?;
    let time = RunTime {
        target: id.into(),
        quality,
        seconds,
        threads: rayon::current_num_threads(),
    };
    write_atomic(
        &RunTime::path(out, id),
        serde_yaml_ng::to_string(&time)?.as_bytes(),
    )?;
    Ok(())
}

/// `--until-se`: rounds of replicas until the largest standard error of the
/// chosen statistics is at most `se` or `--max-replicas` stops them. Round
/// `k` is a run of the scene with `quality.<q>.replicas` overridden to its
/// count, so the last round's outputs are those of a whole run of that
/// scene (a custom run, its override recorded). A replica's record depends
/// on the scene and its index, never on the replica count, so a round
/// simulates only the replicas the one before did not.
fn until_se(
    root: &Path,
    a: &RunArgs,
    se: f64,
    sets: &[Override],
    bases: &[(&'static Target, PathBuf, String)],
) -> Result<ExitCode> {
    let [(t, file, text)] = bases else {
        bail!("--until-se runs one target: name exactly one");
    };
    let key = format!("quality.{}.replicas", a.quality);
    let at = |count: u64| -> Result<RunContext> {
        let mut list = sets.to_vec();
        list.push(Override::parse(&format!("{key}={count}"))?);
        context(root, t, file, text, &list, a.quality)
    };
    let first = t
        .replicas(&context(root, t, file, text, sets, a.quality)?)?
        .count;
    let max = a.max_replicas.unwrap_or(first.saturating_mul(16));
    if max < first {
        bail!(
            "--max-replicas {max}: {} at {} quality starts from its {first} replicas ({key}); \
             allowed: whole numbers >= {first}",
            t.id,
            a.quality
        );
    }
    // Counts run from `first` to `max`: both in the scene's range, so is
    // every round's.
    at(max).with_context(|| format!("--max-replicas {max}"))?;
    let start = Instant::now();
    let mut records = Vec::new();
    let mut count = first;
    let (ctx, result, largest, step) = loop {
        let ctx = at(count)?;
        let scene = t.load(&ctx.scene_text, &ctx.scene_file)?;
        let fresh = scene.simulate(a.quality, records.len() as u64..count, &ctx.progress);
        ctx.progress.finish_and_clear();
        records.extend(fresh?);
        let result = t.aggregate(&ctx, &records)?;
        let statistics = &result.summary.statistics;
        let Some(largest) = until_se::largest(statistics, a.statistic.as_deref()) else {
            bail!("{}", no_statistic(t.id, a.statistic.as_deref(), statistics));
        };
        match until_se::next(count, largest.stderr, se, max) {
            Step::Grow(n) => {
                eprintln!(
                    "{}: {count} replicas, largest SE {} ({}) > {se}: running {n} replicas",
                    t.id,
                    until_se::shown(largest.stderr, se),
                    largest.name
                );
                count = n;
            }
            step => break (ctx, result, largest, step),
        }
    };
    let out = out_dir(root, a, t.id, &ctx, "");
    if ctx.custom {
        eprintln!(
            "{}: the scene with {key}={count} differs from the committed one; writing to {}",
            t.id,
            out.display()
        );
    }
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let seed = t.replicas(&ctx)?.seed;
    let stamp = cache::Stamp::new(t.id, a.quality, seed, &ctx.scene_text);
    write_scene(&out, t.id, &ctx)?;
    let seconds = start.elapsed().as_secs_f64();
    write_result(&out, t.id, &result, &stamp, a.quality, seconds)?;
    let shown = until_se::shown(largest.stderr, se);
    let threads = rayon::current_num_threads();
    match step {
        Step::Capped { needed } => eprintln!(
            "{}: stopped at --max-replicas {max}: largest SE {shown} ({}) > {se} \
             (would need about {needed} replicas); the SE was not reached. \
             {count} replicas in {seconds:.1} s on {threads} threads -> {}",
            t.id,
            largest.name,
            outputs(&out, t.id)
        ),
        _ => eprintln!(
            "{}: reached SE {shown} ({}) <= {se} with {count} replicas in {seconds:.1} s \
             on {threads} threads -> {}",
            t.id,
            largest.name,
            outputs(&out, t.id)
        ),
    }
    Ok(ExitCode::SUCCESS)
}

/// Why `--until-se` has no statistic to follow in `statistics` of `id`.
fn no_statistic(id: &str, pattern: Option<&str>, statistics: &[Statistic]) -> String {
    let with_error: Vec<&str> = statistics
        .iter()
        .filter(|s| s.stderr.is_finite() && s.stderr > 0.0)
        .map(|s| s.name.as_str())
        .collect();
    let shown = with_error.len().min(5);
    let examples = format!(
        "{}{} ({} in all)",
        with_error[..shown].join(", "),
        if with_error.len() > shown {
            ", ..."
        } else {
            ""
        },
        with_error.len()
    );
    match pattern {
        Some(p) => format!(
            "--statistic `{p}`: matches no statistic of {id} with a standard error \
             (a name prefix, `*` for any characters; those with one: {examples})"
        ),
        None => format!(
            "--until-se: {id} has no headline statistic with a standard error; \
             choose some with --statistic PATTERN (those with one: {examples})"
        ),
    }
}

pub(crate) fn run(root: &Path, a: &RunArgs) -> Result<ExitCode> {
    a.jobs.apply()?;
    let sets = a
        .sets
        .iter()
        .map(|s| Override::parse(s))
        .collect::<Result<Vec<_>, _>>()?;
    let sweep = a.sweep.as_deref().map(Sweep::parse).transpose()?;
    let bases = scenes(root, a)?;
    if let Some(se) = a.until_se {
        return until_se(root, a, se, &sets, &bases);
    }
    if sweep.is_some() && bases.len() != 1 {
        bail!("--sweep runs one target: name exactly one");
    }
    let mut plan = Vec::new();
    // A sweep's directory, and whether its field is a list.
    let mut sweep_out: Option<(PathBuf, bool)> = None;
    for (t, file, text) in &bases {
        let base = context(root, t, file, text, &sets, a.quality)?;
        match &sweep {
            None => {
                let out = out_dir(root, a, t.id, &base, "");
                plan.push(Planned {
                    target: t,
                    ctx: base,
                    out,
                });
            }
            Some(sw) => {
                let list = sw.check_numeric(&base.scene_text)?;
                let seed = t.load(&base.scene_text, file)?.replica_set(a.quality).seed;
                let key = sw.key();
                let top = sweep_dir(root, a, t.id, &base, sw);
                sweep_out = Some((top.clone(), list));
                for k in 0..sw.values.len() {
                    let mut point = sets.clone();
                    point.push(sw.point(k, list));
                    point.push(Override::parse(&format!(
                        "seed={}",
                        sweep::point_seed(seed, k)
                    ))?);
                    let ctx = context(root, t, file, text, &point, a.quality)
                        .with_context(|| format!("sweep point {key}={}", sw.values[k]))?;
                    plan.push(Planned {
                        target: t,
                        ctx,
                        out: top.join(format!("{key}_{}", sw.values[k])),
                    });
                }
            }
        }
    }
    // Partial runs: every replica range is checked before anything runs.
    if a.replicas.is_some() || a.shard.is_some() {
        for p in &plan {
            let set = p.target.replicas(&p.ctx)?;
            partial::select(
                p.target.id,
                a.quality,
                set.count,
                a.replicas.clone(),
                a.shard,
            )?;
        }
    }
    for p in &plan {
        if p.ctx.custom {
            eprintln!(
                "{}: the scene differs from the committed one; writing to {}",
                p.target.id,
                p.out.display()
            );
        }
    }
    let threads = rayon::current_num_threads();
    let mut done: Vec<(f64, Summary)> = Vec::new();
    for (k, p) in plan.into_iter().enumerate() {
        let (t, ctx, out) = (p.target, p.ctx, p.out);
        std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
        let start = Instant::now();
        let set = t.replicas(&ctx)?;
        if a.replicas.is_some() || a.shard.is_some() {
            let range = partial::select(t.id, a.quality, set.count, a.replicas.clone(), a.shard)?;
            let path = partial::compute(t, &ctx, range.clone(), &out)?;
            ctx.progress.finish_and_clear();
            eprintln!(
                "{}: replicas {}..{} of {} at {} quality in {:.1} s on {threads} threads -> {}",
                t.id,
                range.start,
                range.end,
                set.count,
                a.quality,
                start.elapsed().as_secs_f64(),
                path.display()
            );
            continue;
        }
        let stamp = cache::Stamp::new(t.id, a.quality, set.seed, &ctx.scene_text);
        write_scene(&out, t.id, &ctx)?;
        // The summary a sweep gathers: the one just computed, or the one a
        // skipped run left on disk.
        let summary = if !a.force && cache::up_to_date(&out, &stamp) {
            eprintln!(
                "{}: up to date (hash {}), skipped; --force rebuilds",
                t.id, stamp.key
            );
            if sweep.is_some() {
                let path = out.join(format!("{}.summary.yaml", t.id));
                let text = std::fs::read_to_string(&path)
                    .with_context(|| format!("reading {}", path.display()))?;
                Some(serde_yaml_ng::from_str(&text)?)
            } else {
                None
            }
        } else {
            let result = t.run(&ctx);
            ctx.progress.finish_and_clear();
            let result = result?;
            let seconds = start.elapsed().as_secs_f64();
            write_result(&out, t.id, &result, &stamp, a.quality, seconds)?;
            eprintln!(
                "{}: {} quality in {seconds:.1} s on {threads} threads -> {}",
                t.id,
                a.quality,
                outputs(&out, t.id)
            );
            Some(result.summary)
        };
        if let (Some(sw), Some(summary)) = (&sweep, summary) {
            done.push((sw.values[k], summary));
        }
    }
    if let (Some(sw), Some((top, list)), Some((t, _, _))) = (&sweep, sweep_out, bases.first()) {
        let key = sw.key();
        let fig = sweep::figure(t.id, &key, &done, list);
        let stem = top.join(format!("{}.sweep", t.id));
        write_atomic(
            &stem.with_extension("sweep.csv"),
            &sweep::table(&key, &done)?,
        )?;
        repro::render::png(&fig, &stem.with_extension("sweep.png"))?;
        write_atomic(
            &stem.with_extension("sweep.svg"),
            repro::render::svg(&fig)?.as_bytes(),
        )?;
        eprintln!(
            "{}: sweep over {key} ({} points) -> {}",
            t.id,
            done.len(),
            stem.with_extension("sweep.{csv,png,svg}").display()
        );
    }
    Ok(ExitCode::SUCCESS)
}
