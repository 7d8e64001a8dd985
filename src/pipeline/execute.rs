//! Carrying out a [`Plan`]: each run whole (skipped when its outputs carry
//! the same key, else rerun, saying why) or as partial results of its
//! replicas, then a sweep's table and figure. What happens is reported as
//! [`Event`]s; the caller decides how to show them.
//!
//! Invariant: a run's outputs are written with their key by
//! [`cache::write`], its effective scene beside them when it is custom, and
//! its run time last, so that outputs without a key are never trusted.

use super::cache;
use super::partial;
use super::plan::{Plan, Run, SweepPlan};
use super::sweep;
use crate::output::{RunTime, Summary, write_atomic};
use crate::scene::Quality;
use crate::target::{RunContext, Target, TargetOutput};
use anyhow::{Context, Result};
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What a plan's execution reports, in order.
pub enum Event<'a> {
    /// A custom scene's run, and where it goes (reported before any run).
    Custom {
        /// Target id.
        id: &'a str,
        /// Its output directory.
        out: &'a Path,
    },
    /// A whole run skipped: its outputs carry the same key.
    UpToDate {
        /// Target id.
        id: &'a str,
        /// The key.
        key: &'a str,
    },
    /// A whole run starts, and why.
    Running {
        /// Target id.
        id: &'a str,
        /// Which input of its key changed (or `--force`).
        why: &'a str,
    },
    /// A whole run's outputs written.
    Written {
        /// Target id.
        id: &'a str,
        /// Its quality.
        quality: Quality,
        /// Wall time of the run.
        seconds: f64,
        /// The output directory.
        out: &'a Path,
    },
    /// Partial results written.
    Partial {
        /// Target id.
        id: &'a str,
        /// The replicas computed.
        range: &'a Range<u64>,
        /// The replica set's size.
        count: u64,
        /// Their quality.
        quality: Quality,
        /// Wall time.
        seconds: f64,
        /// The partial-results file.
        path: &'a Path,
    },
    /// A sweep's table and figure written.
    Sweep {
        /// Target id.
        id: &'a str,
        /// The swept field.
        key: &'a str,
        /// Points.
        points: usize,
        /// `<dir>/<id>.sweep`, before its extensions.
        stem: &'a Path,
    },
}

/// Carries out `plan`; `force` reruns up-to-date whole runs.
pub fn execute(plan: &Plan, force: bool, report: &mut dyn FnMut(Event<'_>)) -> Result<()> {
    for r in plan.runs.iter().filter(|r| r.ctx.custom) {
        report(Event::Custom {
            id: r.target.id,
            out: &r.out,
        });
    }
    let mut done: Vec<(f64, Summary)> = Vec::new();
    for (k, r) in plan.runs.iter().enumerate() {
        std::fs::create_dir_all(&r.out).with_context(|| format!("creating {}", r.out.display()))?;
        match &r.replicas {
            Some(range) => run_partial(r, range, report)?,
            None => {
                let summary = run_whole(r, force, plan.sweep.is_some(), report)?;
                if let (Some(summary), Some(sp)) = (summary, &plan.sweep) {
                    done.push((sp.sweep.values[k], summary));
                }
            }
        }
    }
    if let (Some(sp), Some(r)) = (&plan.sweep, plan.runs.first()) {
        write_sweep(r.target.id, sp, &done, report)?;
    }
    Ok(())
}

/// Computes the replicas `range` of `r` into a partial-results file.
fn run_partial(r: &Run, range: &Range<u64>, report: &mut dyn FnMut(Event<'_>)) -> Result<()> {
    let start = Instant::now();
    let count = r.target.replicas(&r.ctx)?.count;
    let path = partial::compute(r.target, &r.ctx, range.clone(), &r.out)?;
    r.ctx.progress.finish_and_clear();
    report(Event::Partial {
        id: r.target.id,
        range,
        count,
        quality: r.ctx.quality,
        seconds: start.elapsed().as_secs_f64(),
        path: &path,
    });
    Ok(())
}

/// Runs `r` whole unless its outputs are up to date (or `force`), saying
/// why it runs; returns its summary when `keep` asks for it (a sweep
/// gathers them), read back from disk for a skipped run.
fn run_whole(
    r: &Run,
    force: bool,
    keep: bool,
    report: &mut dyn FnMut(Event<'_>),
) -> Result<Option<Summary>> {
    let (t, ctx, out) = (r.target, &r.ctx, &r.out);
    let start = Instant::now();
    let stamp = stamp(t, ctx)?;
    let stale = if force {
        Some("--force".to_string())
    } else {
        cache::stale(out, &stamp)
    };
    let Some(why) = stale else {
        write_scene(out, t.id, ctx)?;
        report(Event::UpToDate {
            id: t.id,
            key: &stamp.key,
        });
        if !keep {
            return Ok(None);
        }
        let path = out.join(format!("{}.summary.yaml", t.id));
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("reading {}", path.display()))?;
        return Ok(Some(serde_yaml_ng::from_str(&text)?));
    };
    report(Event::Running {
        id: t.id,
        why: &why,
    });
    let result = t.run(ctx);
    ctx.progress.finish_and_clear();
    let result = result?;
    let seconds = start.elapsed().as_secs_f64();
    write_keyed(out, t.id, ctx, &result, &stamp, seconds)?;
    report(Event::Written {
        id: t.id,
        quality: ctx.quality,
        seconds,
        out,
    });
    Ok(keep.then_some(result.summary))
}

/// The cache key of a run of `target` on `ctx`.
fn stamp(target: &Target, ctx: &RunContext) -> Result<cache::Stamp> {
    let set = target.replicas(ctx)?;
    Ok(cache::Stamp::new(
        target.id,
        ctx.quality,
        set.seed,
        &ctx.scene_text,
    ))
}

/// Writes the effective scene beside the outputs of a custom run.
fn write_scene(out: &Path, id: &str, ctx: &RunContext) -> Result<()> {
    if ctx.custom {
        let path = out.join(format!("{id}.scene.yaml"));
        write_atomic(&path, ctx.scene_text.as_bytes())
            .with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(())
}

/// Writes a whole run's outputs into `out` (created if missing): the
/// effective scene of a custom run, the outputs with their cache key, and
/// the run time (`seconds` on this pool's threads).
pub fn write_whole(
    out: &Path,
    target: &Target,
    ctx: &RunContext,
    result: &TargetOutput,
    seconds: f64,
) -> Result<()> {
    write_keyed(out, target.id, ctx, result, &stamp(target, ctx)?, seconds)
}

/// [`write_whole`] with the run's key already made.
fn write_keyed(
    out: &Path,
    id: &str,
    ctx: &RunContext,
    result: &TargetOutput,
    stamp: &cache::Stamp,
    seconds: f64,
) -> Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    write_scene(out, id, ctx)?;
    cache::write(out, result, stamp)?;
    let time = RunTime {
        target: id.into(),
        quality: ctx.quality,
        seconds,
        threads: rayon::current_num_threads(),
    };
    let path = RunTime::path(out, id);
    write_atomic(&path, serde_yaml_ng::to_string(&time)?.as_bytes())
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// Writes a sweep's table and figure from its points' summaries.
fn write_sweep(
    id: &str,
    sp: &SweepPlan,
    done: &[(f64, Summary)],
    report: &mut dyn FnMut(Event<'_>),
) -> Result<()> {
    let key = sp.sweep.key();
    let fig = sweep::figure(id, &key, done, sp.list);
    let stem: PathBuf = sp.top.join(format!("{id}.sweep"));
    write_atomic(
        &stem.with_extension("sweep.csv"),
        &sweep::table(&key, done)?,
    )?;
    crate::render::png(&fig, &stem.with_extension("sweep.png"))?;
    write_atomic(
        &stem.with_extension("sweep.svg"),
        crate::render::svg(&fig)?.as_bytes(),
    )?;
    report(Event::Sweep {
        id,
        key: &key,
        points: done.len(),
        stem: &stem,
    });
    Ok(())
}
