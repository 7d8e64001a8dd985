//! `repro run`: targets to their outputs, or some replicas to partial results.

use super::{Jobs, OutDir, outputs, progress_bar, selected};
use anyhow::Result;
use clap::Args;
use repro::output::{RunTime, write_atomic};
use repro::pipeline::{cache, partial};
use repro::scene::Quality;
use repro::target::RunContext;
use std::ops::Range;
use std::path::Path;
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
    #[arg(long, value_enum, default_value_t = Quality::Paper)]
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
}

pub(crate) fn run(root: &Path, a: &RunArgs) -> Result<ExitCode> {
    a.jobs.apply()?;
    let targets = selected(&a.ids, a.all)?;
    let out = a.out.create(root)?;
    let threads = rayon::current_num_threads();
    for t in targets {
        let start = Instant::now();
        let ctx = RunContext::committed(root, t.id, a.quality, progress_bar(t.id))?;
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
        if !a.force && cache::up_to_date(&out, &stamp) {
            eprintln!(
                "{}: up to date (hash {}), skipped; --force rebuilds",
                t.id, stamp.key
            );
            continue;
        }
        let result = t.run(&ctx);
        ctx.progress.finish_and_clear();
        cache::write(&out, &result?, &stamp)?;
        let time = RunTime {
            target: t.id.into(),
            quality: a.quality,
            seconds: start.elapsed().as_secs_f64(),
            threads,
        };
        write_atomic(
            &RunTime::path(&out, t.id),
            serde_yaml_ng::to_string(&time)?.as_bytes(),
        )?;
        eprintln!(
            "{}: {} quality in {:.1} s on {threads} threads -> {}",
            t.id,
            a.quality,
            time.seconds,
            outputs(&out, t.id)
        );
    }
    Ok(ExitCode::SUCCESS)
}
