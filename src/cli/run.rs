//! `repro run`: targets to their outputs, or some replicas to partial
//! results; a scene from any file, fields overridden, a sweep over one, or
//! replicas added until a standard error is reached.

use super::{Jobs, OutDir, outputs, progress_bar, selected};
use anyhow::{Context, Result, bail};
use clap::Args;
use repro::output::Statistic;
use repro::pipeline::execute::{self, Event};
use repro::pipeline::partial;
use repro::pipeline::plan::{self, Base, Request};
use repro::pipeline::until_se::{self, Step};
use repro::scene::Quality;
use repro::scene::overrides::{Override, Sweep};
use repro::target::{RunContext, Target, TargetOutput};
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

/// `--until-se`: rounds of replicas until the largest standard error of the
/// chosen statistics is at most `se` or `--max-replicas` stops them. Round
/// `k` is a run of the scene with `quality.<q>.replicas` overridden to its
/// count, so the last round's outputs are those of a whole run of that
/// scene (a custom run, its override recorded). A replica's record depends
/// on the scene and its index, never on the replica count, so a round
/// simulates only the replicas the one before did not.
fn until_se(req: &Request<'_>, a: &RunArgs, se: f64) -> Result<ExitCode> {
    let [base] = req.bases.as_slice() else {
        bail!("--until-se runs one target: name exactly one");
    };
    let t = base.target;
    let key = format!("quality.{}.replicas", a.quality);
    let at = |count: u64| -> Result<RunContext> {
        req.context(base, &[Override::parse(&format!("{key}={count}"))?])
    };
    let (first, max) = replica_bounds(t, a, &key, &req.context(base, &[])?, &at)?;
    let start = Instant::now();
    let last = rounds(t, a, se, first, max, &at)?;
    let (out, seconds) = write_until_se(req, t, &key, &last, start)?;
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
    req: &Request<'_>,
    t: &Target,
    key: &str,
    last: &LastRound,
    start: Instant,
) -> Result<(PathBuf, f64)> {
    let LastRound {
        ctx, result, count, ..
    } = last;
    let out = req.out_dir(t.id, ctx, "");
    if ctx.custom {
        eprintln!(
            "{}: the scene with {key}={count} differs from the committed one; writing to {}",
            t.id,
            out.display()
        );
    }
    let seconds = start.elapsed().as_secs_f64();
    execute::write_whole(&out, t, ctx, result, seconds)?;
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

pub(crate) fn run(root: &Path, a: &RunArgs) -> Result<ExitCode> {
    a.jobs.apply()?;
    let req = request(root, a)?;
    if let Some(se) = a.until_se {
        return until_se(&req, a, se);
    }
    let plan = plan::plan(&req)?;
    execute::execute(&plan, a.force, &mut show)?;
    Ok(ExitCode::SUCCESS)
}

/// Prints an event of a plan's execution on the terminal.
fn show(e: Event<'_>) {
    let threads = rayon::current_num_threads();
    match e {
        Event::Custom { id, out } => eprintln!(
            "{id}: the scene differs from the committed one; writing to {}",
            out.display()
        ),
        Event::UpToDate { id, key } => {
            eprintln!("{id}: up to date (hash {key}), skipped; --force rebuilds")
        }
        Event::Running { id, why } => eprintln!("{id}: running: {why}"),
        Event::Written {
            id,
            quality,
            seconds,
            out,
        } => eprintln!(
            "{id}: {quality} quality in {seconds:.1} s on {threads} threads -> {}",
            outputs(out, id)
        ),
        Event::Partial {
            id,
            range,
            count,
            quality,
            seconds,
            path,
        } => eprintln!(
            "{id}: replicas {}..{} of {count} at {quality} quality in {seconds:.1} s on {threads} threads -> {}",
            range.start,
            range.end,
            path.display()
        ),
        Event::Sweep {
            id,
            key,
            points,
            stem,
        } => eprintln!(
            "{id}: sweep over {key} ({points} points) -> {}",
            stem.with_extension("sweep.{csv,png,svg}").display()
        ),
    }
}

/// The arguments as a plan's request: overrides and sweep parsed, every
/// base scene read once.
fn request<'a>(root: &'a Path, a: &RunArgs) -> Result<Request<'a>> {
    let overrides = a
        .sets
        .iter()
        .map(|s| Override::parse(s))
        .collect::<Result<Vec<_>, _>>()?;
    let sweep = a.sweep.as_deref().map(Sweep::parse).transpose()?;
    let bases = match &a.scene {
        Some(file) => vec![Base::from_file(file, &a.ids)?],
        None => selected(&a.ids, a.all)?
            .into_iter()
            .map(|t| Base::committed(root, t))
            .collect::<Result<_>>()?,
    };
    Ok(Request {
        root,
        bases,
        quality: a.quality,
        overrides,
        sweep,
        out: a.out.out.clone(),
        replicas: a.replicas.clone(),
        shard: a.shard,
        progress: &progress_bar,
    })
}
