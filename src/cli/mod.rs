//! The subcommands of `repro`, one file each. Arguments are validated here,
//! once; the library does the work and no I/O beyond what a subcommand asks
//! of it.

pub(crate) mod bench;
pub(crate) mod calibrate;
pub(crate) mod diff;
pub(crate) mod golden;
pub(crate) mod list;
pub(crate) mod merge;
pub(crate) mod report;
pub(crate) mod run;
pub(crate) mod scene;
pub(crate) mod slurm;
pub(crate) mod stress;
pub(crate) mod verdicts;

use anyhow::{Context, Result, bail};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use repro::scene::Quality;
use repro::target::Target;
use repro::targets::{self, TARGETS};
use std::path::{Path, PathBuf};

/// The command line's names of a [`Quality`]: the library's enum stays free
/// of clap, and `--quality` parses to it through [`quality_parser`].
#[derive(Clone, Copy, clap::ValueEnum)]
enum QualityArg {
    /// Short runs for the golden tests (seconds).
    Quick,
    /// The published figures.
    Paper,
}

/// The value parser of every `--quality`.
pub(crate) fn quality_parser() -> impl clap::builder::TypedValueParser<Value = Quality> {
    use clap::builder::TypedValueParser;
    clap::builder::EnumValueParser::<QualityArg>::new().map(|q| match q {
        QualityArg::Quick => Quality::Quick,
        QualityArg::Paper => Quality::Paper,
    })
}

/// `--out`: where outputs go.
#[derive(Args, Clone)]
pub(crate) struct OutDir {
    /// Output directory [default: <root>/figures].
    #[arg(long)]
    pub(crate) out: Option<PathBuf>,
}

impl OutDir {
    /// The directory, created if missing.
    pub(crate) fn create(&self, root: &Path) -> Result<PathBuf> {
        let out = self.resolve(root);
        std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
        Ok(out)
    }

    /// The directory, `<root>/figures` unless given.
    pub(crate) fn resolve(&self, root: &Path) -> PathBuf {
        self.out.clone().unwrap_or_else(|| root.join("figures"))
    }
}

/// `--jobs`: worker threads.
#[derive(Args, Clone, Copy)]
pub(crate) struct Jobs {
    /// Worker threads [default: all cores]; results do not depend on it.
    #[arg(long)]
    pub(crate) jobs: Option<usize>,
}

impl Jobs {
    /// Sets the global thread pool.
    pub(crate) fn apply(self) -> Result<()> {
        set_threads(self.jobs)
    }
}

/// Sets the global thread pool to `jobs` threads, if given.
pub(crate) fn set_threads(jobs: Option<usize>) -> Result<()> {
    if let Some(n) = jobs {
        if n == 0 {
            bail!("--jobs must be at least 1");
        }
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()?;
    }
    Ok(())
}

/// The targets named by `ids`, or every target `--all` runs when `ids` is
/// empty and `all_if_empty`.
pub(crate) fn selected(ids: &[String], all_if_empty: bool) -> Result<Vec<&'static Target>> {
    if ids.is_empty() {
        if all_if_empty {
            return Ok(TARGETS.iter().filter(|t| t.in_all).collect());
        }
        bail!("name at least one target or pass --all (see `repro list`)");
    }
    ids.iter().map(|id| Ok(targets::find(id)?)).collect()
}

/// The progress bar of a long run.
pub(crate) fn progress_bar(id: &str) -> ProgressBar {
    let pb = ProgressBar::new(0);
    pb.set_style(
        ProgressStyle::with_template(
            "{prefix:>6} [{bar:40}] {percent:>3}% {elapsed_precise} eta {eta}",
        )
        .expect("static template")
        .progress_chars("=> "),
    );
    pb.set_prefix(id.to_string());
    pb
}

/// The files a target writes, for messages: `<dir>/<id>.{png,svg,csv,summary.yaml}`.
pub(crate) fn outputs(dir: &Path, id: &str) -> String {
    dir.join(format!("{id}.{{png,svg,csv,summary.yaml}}"))
        .display()
        .to_string()
}
