//! `repro verdicts`: the verdict table of any directory of summaries.

use anyhow::{Result, bail};
use clap::Args;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Args)]
pub(crate) struct VerdictsArgs {
    /// Directory holding the summaries (`<id>.summary.yaml`) to judge.
    #[arg(long)]
    figures: PathBuf,
    /// Directory of reruns at other seeds (`seed_<k>/`) for the column that
    /// counts the seeds with the same verdict [default: none].
    #[arg(long)]
    calibration: Option<PathBuf>,
}

pub(crate) fn verdicts(_root: &Path, a: &VerdictsArgs) -> Result<ExitCode> {
    if !a.figures.is_dir() {
        bail!("--figures {}: not a directory", a.figures.display());
    }
    if let Some(c) = a.calibration.as_ref().filter(|c| !c.is_dir()) {
        bail!("--calibration {}: not a directory", c.display());
    }
    let table = repro::check::report::verdicts(&a.figures, a.calibration.as_deref())?;
    print!("{table}");
    Ok(ExitCode::SUCCESS)
}
