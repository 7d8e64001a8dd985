//! `repro golden accept`: replace the golden snapshots of the named targets
//! with freshly computed quick runs, after printing what moved, in sigma.

use super::diff::run_snapshot;
use super::{Jobs, selected};
use anyhow::{Result, bail};
use clap::{Args, Subcommand};
use repro::check::golden::{self, K_SIGMA};
use repro::check::review::unchanged;
use repro::scene::Quality;
use std::path::Path;
use std::process::ExitCode;

#[derive(Subcommand)]
pub(crate) enum Golden {
    /// Recompute the named targets at quick quality and write their
    /// golden/<id>.snap (no other snapshot is touched).
    Accept(AcceptArgs),
}

#[derive(Args)]
pub(crate) struct AcceptArgs {
    /// Target ids (required unless --all).
    ids: Vec<String>,
    /// Every target `--all` runs (the ones with golden snapshots).
    #[arg(long, conflicts_with = "ids")]
    all: bool,
    #[command(flatten)]
    jobs: Jobs,
}

pub(crate) fn golden(root: &Path, g: &Golden) -> Result<ExitCode> {
    let Golden::Accept(a) = g;
    if a.ids.is_empty() && !a.all {
        bail!("name the targets whose snapshots to accept, or pass --all");
    }
    a.jobs.apply()?;
    let targets = selected(&a.ids, a.all)?;
    if let Some(t) = targets.iter().find(|t| !t.in_all) {
        bail!(
            "{}: a study run by name has no golden snapshot (its quick profile is too short to be one)",
            t.id
        );
    }
    // Every run first: a failure writes nothing.
    let mut fresh = Vec::new();
    for t in targets {
        fresh.push((t.id, run_snapshot(root, t, Quality::Quick)?));
    }
    for (id, new) in &fresh {
        let path = golden::path(root, id);
        match golden::read(&path) {
            Ok(old) => {
                let rows = golden::compare_all(&old, new, K_SIGMA);
                let changed: Vec<_> = rows.iter().filter(|r| !unchanged(r)).cloned().collect();
                if changed.is_empty() {
                    println!("{id}: identical to golden/{id}.snap");
                } else {
                    let verdict = if golden::within_noise(&rows) {
                        "within noise"
                    } else {
                        "moved"
                    };
                    println!(
                        "{id}: {verdict}: {} of {} statistics changed",
                        changed.len(),
                        rows.len()
                    );
                    println!("{}", golden::markdown(id, &changed, K_SIGMA));
                }
            }
            Err(e) => println!("{id}: no readable snapshot before ({e}); writing a new one"),
        }
    }
    for (id, new) in &fresh {
        let path = golden::path(root, id);
        golden::write(&path, new)?;
        println!("wrote {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}
