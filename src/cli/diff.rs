//! `repro diff`: recompute targets at quick quality and compare them with
//! their golden snapshots.

use super::{Jobs, run_target, selected};
use anyhow::Result;
use clap::Args;
use repro::check::golden;
use repro::scene::Quality;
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
        let new = run_target(root, t, Quality::Quick)?;
        let rows = golden::compare_all(
            &golden,
            &golden::Snapshot::from(&new.summary),
            golden::K_SIGMA,
        );
        all_pass &= golden::passes(&rows);
        println!("{}", golden::markdown(t.id, &rows, golden::K_SIGMA));
    }
    Ok(if all_pass {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
