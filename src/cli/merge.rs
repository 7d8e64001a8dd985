//! `repro merge`: partial results to the outputs a single run writes.

use super::{OutDir, outputs};
use anyhow::Result;
use clap::Args;
use repro::pipeline::{cache, partial};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Args)]
pub(crate) struct MergeArgs {
    /// Partial-results files, or directories holding them.
    #[arg(required = true)]
    partials: Vec<PathBuf>,
    /// Where a target's committed scene is not the one its parts ran,
    /// first compute the jobs the edit changed, for every replica, and
    /// write them beside the parts (<id>.partial-0-<count>.rerun.json);
    /// the merge then takes the other jobs from the parts.
    #[arg(long)]
    rerun_changed: bool,
    #[command(flatten)]
    out: OutDir,
}

pub(crate) fn merge(root: &Path, a: &MergeArgs) -> Result<ExitCode> {
    let mut parts = partial::read_all(&a.partials)?;
    if a.rerun_changed {
        let progress = super::progress_bar("rerunning");
        let written = partial::rerun_changed(&mut parts, root, &progress)?;
        progress.finish_and_clear();
        for f in &written {
            eprintln!(
                "rerun of the jobs the scene's edit changed -> {}",
                f.display()
            );
        }
    }
    let progress = super::progress_bar("rechecking");
    let merged = partial::merge(parts, root, &progress)?;
    progress.finish_and_clear();
    let out = a.out.create(root)?;
    for m in merged {
        for c in &m.rechecked {
            eprintln!(
                "{}: replica {} of {} (code {}) recomputed by this repro: the same bit for bit",
                m.target.id,
                c.replica,
                c.file.display(),
                c.code_version
            );
        }
        let t = m.target;
        let set = t.replicas(&m.context)?;
        let result = m.aggregate()?;
        let stamp = cache::Stamp::new(t.id, m.context.quality, set.seed, &m.context.scene_text);
        cache::write(&out, &result, &stamp)?;
        eprintln!(
            "{}: merged {} replicas at {} quality -> {}",
            t.id,
            set.count,
            m.context.quality,
            outputs(&out, t.id)
        );
    }
    Ok(ExitCode::SUCCESS)
}
