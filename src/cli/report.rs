//! `repro report`: rewrite the generated parts of the report, of its
//! engineering part and of the README.

use anyhow::Result;
use clap::Args;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Args)]
pub(crate) struct ReportArgs {
    /// Directory holding the summaries [default: <root>/figures].
    #[arg(long)]
    figures: Option<PathBuf>,
}

pub(crate) fn report(root: &Path, a: &ReportArgs) -> Result<ExitCode> {
    let figures = a.figures.clone().unwrap_or_else(|| root.join("figures"));
    let scenes = root.join("paper").join("scenes");
    for doc in repro::check::report::DOCUMENTS {
        let path = root.join(doc);
        repro::check::report::update(&path, root, &figures, &scenes)?;
        eprintln!("updated {} from {}", path.display(), figures.display());
    }
    Ok(ExitCode::SUCCESS)
}
