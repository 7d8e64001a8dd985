//! `repro diff`: recompute targets at quick quality and compare them with
//! their golden snapshots.

use super::{Jobs, progress_bar, selected};
use anyhow::Result;
use clap::Args;
use repro::check::golden;
use repro::scene::Quality;
use repro::target::{RunContext, Target};
use std::path::Path;
use std::process::ExitCode;

#[derive(Args)]
pub(crate) struct DiffArgs {
    /// Target ids [default: all].
    ids: Vec<String>,
    #[command(flatten)]
    jobs: Jobs,
}

pub(crate) fn diff(root: &Path, a: &DiffArgs) -> Result<ExitCode> {
    a.jobs.apply()?;
    let mut all_pass = true;
    for t in selected(&a.ids, true)? {
        let golden = golden::read(&golden::path(root, t.id))?;
        let new = run_snapshot(root, t, Quality::Quick)?;
        let rows = golden::compare_all(&golden, &new, golden::K_SIGMA);
        all_pass &= golden::passes(&rows);
        println!("{}", golden::markdown(t.id, &rows, golden::K_SIGMA));
    }
    Ok(if all_pass {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// A quick run of `t` and its snapshot with the replicas' jackknife
/// deviations, which the joint test needs.
fn run_snapshot(root: &Path, t: &Target, quality: Quality) -> Result<golden::Snapshot> {
    let ctx = RunContext::committed(root, t.id, quality, progress_bar(t.id))?;
    let out = golden::run(t, &ctx);
    ctx.progress.finish_and_clear();
    Ok(out?.1)
}
