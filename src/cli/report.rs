//! `repro report`: rewrite the generated parts of the report and of its
//! engineering part.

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
    for name in ["REPRODUCTION.md", "ENGINEERING.md"] {
        let report = root.join("paper").join(name);
        let ids =
            repro::check::report::update(&report, &figures, &root.join("paper").join("scenes"))?;
        eprintln!("updated {} from {}", report.display(), ids.join(", "));
    }
    Ok(ExitCode::SUCCESS)
}
