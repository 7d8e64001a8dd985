//! The table of figure targets. Adding a figure = one scene file
//! (`paper/scenes/<id>.yaml`), one file in `src/targets/`, one line here.

use crate::output::{FigureData, Summary};
use crate::scene::{Quality, SceneError};
use anyhow::Result;
use indicatif::ProgressBar;
use std::path::{Path, PathBuf};

/// Everything a target run needs.
pub struct RunContext {
    /// The scene file (for error messages and provenance).
    pub scene_file: PathBuf,
    /// The scene file's text.
    pub scene_text: String,
    /// Which quality profile to run.
    pub quality: Quality,
    /// Progress of the run; the target sets its length and advances it.
    pub progress: ProgressBar,
}

/// What a target run produces.
pub struct TargetOutput {
    /// Named statistics with standard errors.
    pub summary: Summary,
    /// The plotted data.
    pub figure: FigureData,
}

impl TargetOutput {
    /// The output of target `id`: its statistics with the run's provenance
    /// (quality, seed, seed derivation, code version), and its figure.
    pub fn new(
        id: &str,
        quality: Quality,
        seed: u64,
        statistics: Vec<crate::output::Statistic>,
        figure: FigureData,
    ) -> Self {
        Self {
            summary: Summary {
                target: id.into(),
                quality,
                seed,
                seeds: crate::seeds::DERIVATION.into(),
                code_version: code_version(),
                statistics,
            },
            figure,
        }
    }
}

/// A rough cost estimate of a run.
#[derive(Clone, Copy, Debug)]
pub struct Cost {
    /// Core-seconds, from the work count and the measured engine speed.
    pub core_seconds: f64,
}

/// A registered figure target.
pub struct Target {
    /// Id, also the scene and output file stem (`fig4`).
    pub id: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// Runs the target.
    pub run: fn(&RunContext) -> Result<TargetOutput>,
    /// Estimates the cost of a run from the scene text.
    pub cost: fn(&str, &Path, Quality) -> Result<Cost, SceneError>,
}

/// Every registered target, in the order `--all` runs them.
pub static TARGETS: &[Target] = &[
    crate::targets::profiles::FIG1,
    crate::targets::profiles::FIG2,
    crate::targets::fig3::TARGET,
    crate::targets::fig4::TARGET,
    crate::targets::snapshot::TARGET,
];

/// An id that is not registered.
#[derive(Debug)]
pub struct UnknownTarget(pub String);

impl std::fmt::Display for UnknownTarget {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let ids: Vec<_> = TARGETS.iter().map(|t| t.id).collect();
        write!(
            f,
            "unknown target `{}`; registered targets: {}",
            self.0,
            ids.join(", ")
        )
    }
}

impl std::error::Error for UnknownTarget {}

/// The target called `id`.
pub fn find(id: &str) -> Result<&'static Target, UnknownTarget> {
    TARGETS
        .iter()
        .find(|t| t.id == id)
        .ok_or_else(|| UnknownTarget(id.to_string()))
}

/// The project root: where `paper/`, `figures/` and `golden/` live.
pub fn project_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The scene file of target `id` below `root`.
pub fn scene_path(root: &Path, id: &str) -> PathBuf {
    root.join("paper").join("scenes").join(format!("{id}.yaml"))
}

/// The code version recorded in summaries: crate version and git commit
/// (from the build script; `unknown` outside a git checkout).
pub fn code_version() -> String {
    format!("{}+{}", env!("CARGO_PKG_VERSION"), env!("REPRO_GIT_COMMIT"))
}

/// Runs `target` on the scene text at `scene_file` with a hidden progress bar
/// (as the tests do).
pub fn run_quiet(
    target: &Target,
    scene_file: &Path,
    scene_text: String,
    quality: Quality,
) -> Result<TargetOutput> {
    (target.run)(&RunContext {
        scene_file: scene_file.to_path_buf(),
        scene_text,
        quality,
        progress: ProgressBar::hidden(),
    })
}
