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
    #[command(flatten)]
    out: OutDir,
}

pub(crate) fn merge(root: &Path, a: &MergeArgs) -> Result<ExitCode> {
    let merged = partial::merge(partial::read_all(&a.partials)?)?;
    let out = a.out.create(root)?;
    for m in merged {
        let t = m.target;
        let set = t.replicas(&m.context)?;
        let result = t.aggregate(&m.context, &m.records)?;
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
