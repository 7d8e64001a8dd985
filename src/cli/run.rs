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
    let base = context(root, t, file, text, sets, a.quality)?;
    let (first, max) = replica_bounds(t, a, &key, &base, &at)?;
    let start = Instant::now();
    let last = rounds(t, a, se, first, max, &at)?;
    let (out, seconds) = write_until_se(root, a, t, &key, &last, start)?;
    report_until_se(t, se, max, &last, &out, seconds);
    Ok(ExitCode::SUCCESS)
}

/// The last round of `--until-se`: its context and outputs, the statistic
/// with the largest error, and why the rounds stopped.
struct LastRound {
    ctx: RunContext,
    result: TargetOutput,
    largest: until_se::Largest,
    step: Step,
    count: u64,
}

/// The replica counts `--until-se` runs between: the scene's own (of
/// `base`) and `--max-replicas` (16 times that without it); an error when
/// the cap is below the start, or is not a count the scene allows (`at` a
/// count's context, `key` the overridden field). Every count between is
/// then allowed too.
fn replica_bounds(
    t: &Target,
    a: &RunArgs,
    key: &str,
    base: &RunContext,
    at: &dyn Fn(u64) -> Result<RunContext>,
) -> Result<(u64, u64)> {
    let first = t.replicas(base)?.count;
    let max = a.max_replicas.unwrap_or(first.saturating_mul(16));
    if max < first {
        bail!(
            "--max-replicas {max}: {} at {} quality starts from its {first} replicas ({key}); \
             allowed: whole numbers >= {first}",
            t.id,
            a.quality
        );
    }
    at(max).with_context(|| format!("--max-replicas {max}"))?;
    Ok((first, max))
}

/// Runs rounds of `--until-se` from `first` replicas, each adding the
/// replicas [`until_se::next`] asks for, until the error reaches `se` or
/// the count reaches `max`; `at` a count's context. The last round.
fn rounds(
    t: &Target,
    a: &RunArgs,
    se: f64,
    first: u64,
    max: u64,
    at: &dyn Fn(u64) -> Result<RunContext>,
) -> Result<LastRound> {
    let mut records = Vec::new();
    let mut count = first;
    loop {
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
            step => {
                return Ok(LastRound {
                    ctx,
                    result,
                    largest,
                    step,
                    count,
                });
            }
        }
    }
}

/// Writes the outputs of `--until-se`'s last round (with its scene, when
/// custom; `key` the overridden field); the output directory and the
/// seconds since `start`, the start of the first round.
fn write_until_se(
    root: &Path,
    a: &RunArgs,
    t: &Target,
    key: &str,
    last: &LastRound,
    start: Instant,
) -> Result<(PathBuf, f64)> {
    let LastRound {
        ctx, result, count, ..
    } = last;
    let out = out_dir(root, a, t.id, ctx, "");
    if ctx.custom {
        eprintln!(
            "{}: the scene with {key}={count} differs from the committed one; writing to {}",
            t.id,
            out.display()
        );
    }
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let seed = t.replicas(ctx)?.seed;
    let stamp = cache::Stamp::new(t.id, a.quality, seed, &ctx.scene_text);
    write_scene(&out, t.id, ctx)?;
    let seconds = start.elapsed().as_secs_f64();
    write_result(&out, t.id, result, &stamp, a.quality, seconds)?;
    Ok((out, seconds))
}

/// Reports how `--until-se` ended: the error `se` reached, or the cap
/// `max` reached first; `out` where the outputs went, `seconds` the time.
fn report_until_se(t: &Target, se: f64, max: u64, last: &LastRound, out: &Path, seconds: f64) {
    let LastRound {
        largest,
        step,
        count,
        ..
    } = last;
    let shown = until_se::shown(largest.stderr, se);
    let threads = rayon::current_num_threads();
    match step {
        Step::Capped { needed } => eprintln!(
            "{}: stopped at --max-replicas {max}: largest SE {shown} ({}) > {se} \
             (would need about {needed} replicas); the SE was not reached. \
             {count} replicas in {seconds:.1} s on {threads} threads -> {}",
            t.id,
            largest.name,
            outputs(out, t.id)
        ),
        _ => eprintln!(
            "{}: reached SE {shown} ({}) <= {se} with {count} replicas in {seconds:.1} s \
             on {threads} threads -> {}",
            t.id,
            largest.name,
            outputs(out, t.id)
        ),
    }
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

/// A sweep's plan: its directory and whether its field is a list.
struct SweepPlan {
    sweep: Sweep,
    top: PathBuf,
    list: bool,
}

/// Every run the arguments ask for, each validated with its output
/// directory, before anything runs: a bad scene, override or replica range
/// is reported before a file is written.
fn plan(
    root: &Path,
    a: &RunArgs,
    sets: &[Override],
    bases: &[(&'static Target, PathBuf, String)],
    sweep: Option<Sweep>,
) -> Result<(Vec<Planned>, Option<SweepPlan>)> {
    let mut plan = Vec::new();
    let mut sweep_plan = None;
    for (t, file, text) in bases {
        let base = context(root, t, file, text, sets, a.quality)?;
        let Some(sw) = &sweep else {
            let out = out_dir(root, a, t.id, &base, "");
            plan.push(Planned {
                target: t,
                ctx: base,
                out,
            });
            continue;
        };
        let list = sw.check_numeric(&base.scene_text)?;
        let seed = t.load(&base.scene_text, file)?.replica_set(a.quality).seed;
        let key = sw.key();
        let top = sweep_dir(root, a, t.id, &base, sw);
        for k in 0..sw.values.len() {
            let mut point = sets.to_vec();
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
        sweep_plan = Some(SweepPlan {
            sweep: sw.clone(),
            top,
            list,
        });
    }
    if partial_run(a) {
        for p in &plan {
            replica_range(a, p)?;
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
    Ok((plan, sweep_plan))
}

/// Whether the arguments ask for partial results (`--replicas`, `--shard`).
fn partial_run(a: &RunArgs) -> bool {
    a.replicas.is_some() || a.shard.is_some()
}

/// The replicas `--replicas` and `--shard` select of planned run `p`.
fn replica_range(a: &RunArgs, p: &Planned) -> Result<Range<u64>> {
    let set = p.target.replicas(&p.ctx)?;
    partial::select(
        p.target.id,
        a.quality,
        set.count,
        a.replicas.clone(),
        a.shard,
    )
}

/// Computes the selected replicas of `p` into a partial-results file.
fn run_partial(a: &RunArgs, p: &Planned) -> Result<()> {
    let start = Instant::now();
    let range = replica_range(a, p)?;
    let count = p.target.replicas(&p.ctx)?.count;
    let path = partial::compute(p.target, &p.ctx, range.clone(), &p.out)?;
    p.ctx.progress.finish_and_clear();
    eprintln!(
        "{}: replicas {}..{} of {count} at {} quality in {:.1} s on {} threads -> {}",
        p.target.id,
        range.start,
        range.end,
        a.quality,
        start.elapsed().as_secs_f64(),
        rayon::current_num_threads(),
        path.display()
    );
    Ok(())
}

/// Runs `p` whole unless its outputs are up to date, saying why it runs;
/// returns its summary when `keep` asks for it (a sweep gathers them), read
/// back from disk for a skipped run.
fn run_whole(a: &RunArgs, p: &Planned, keep: bool) -> Result<Option<Summary>> {
    let (t, ctx, out) = (p.target, &p.ctx, &p.out);
    let start = Instant::now();
    let set = t.replicas(ctx)?;
    let stamp = cache::Stamp::new(t.id, a.quality, set.seed, &ctx.scene_text);
    write_scene(out, t.id, ctx)?;
    let stale = if a.force {
        Some("--force".to_string())
    } else {
        cache::stale(out, &stamp)
    };
    let Some(why) = stale else {
        eprintln!(
            "{}: up to date (hash {}), skipped; --force rebuilds",
            t.id, stamp.key
        );
        if !keep {
            return Ok(None);
        }
        let path = out.join(format!("{}.summary.yaml", t.id));
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("reading {}", path.display()))?;
        return Ok(Some(serde_yaml_ng::from_str(&text)?));
    };
    eprintln!("{}: running: {why}", t.id);
    let result = t.run(ctx);
    ctx.progress.finish_and_clear();
    let result = result?;
    let seconds = start.elapsed().as_secs_f64();
    write_result(out, t.id, &result, &stamp, a.quality, seconds)?;
    eprintln!(
        "{}: {} quality in {seconds:.1} s on {} threads -> {}",
        t.id,
        a.quality,
        rayon::current_num_threads(),
        outputs(out, t.id)
    );
    Ok(keep.then_some(result.summary))
}

/// Writes a sweep's table and figure from its points' summaries.
fn write_sweep(id: &str, sp: &SweepPlan, done: &[(f64, Summary)]) -> Result<()> {
    let key = sp.sweep.key();
    let fig = sweep::figure(id, &key, done, sp.list);
    let stem = sp.top.join(format!("{id}.sweep"));
    write_atomic(
        &stem.with_extension("sweep.csv"),
        &sweep::table(&key, done)?,
    )?;
    repro::render::png(&fig, &stem.with_extension("sweep.png"))?;
    write_atomic(
        &stem.with_extension("sweep.svg"),
        repro::render::svg(&fig)?.as_bytes(),
    )?;
    eprintln!(
        "{id}: sweep over {key} ({} points) -> {}",
        done.len(),
        stem.with_extension("sweep.{csv,png,svg}").display()
    );
    Ok(())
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
    let (plan, sweep_plan) = plan(root, a, &sets, &bases, sweep)?;
    let mut done: Vec<(f64, Summary)> = Vec::new();
    for (k, p) in plan.iter().enumerate() {
        std::fs::create_dir_all(&p.out).with_context(|| format!("creating {}", p.out.display()))?;
        if partial_run(a) {
            run_partial(a, p)?;
        } else {
            let summary = run_whole(a, p, sweep_plan.is_some())?;
            if let (Some(summary), Some(sp)) = (summary, &sweep_plan) {
                done.push((sp.sweep.values[k], summary));
            }
        }
    }
    if let (Some(sp), Some((t, _, _))) = (&sweep_plan, bases.first()) {
        write_sweep(t.id, sp, &done)?;
    }
    Ok(ExitCode::SUCCESS)
}
