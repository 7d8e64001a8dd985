//! `repro`: the command line of the reproduction (see README.md). It parses
//! the arguments and dispatches to one file of [`cli`] a subcommand.

mod cli;

use clap::{Parser, Subcommand};
use cli::{
    bench, calibrate, diff, golden, list, merge, report, run, scene, slurm, stress, verdicts,
};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "repro",
    version,
    about = "Rebuild and check the figures of Wang & Menon (arXiv:0710.3758)"
)]
struct Cli {
    /// Project root holding paper/, figures/ and golden/.
    #[arg(long, global = true, default_value_os_t = repro::scene::project_root())]
    root: PathBuf,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the registered targets with their rough cost at each quality.
    List,
    /// Run targets and write <id>.{png,svg,csv,summary.yaml}, or with
    /// --replicas/--shard the partial results of some replicas.
    Run(run::RunArgs),
    /// Print a target's effective scene (after --scene and --set), every key
    /// with its meaning and allowed values.
    Scene(scene::SceneArgs),
    /// Merge partial results into the outputs a single run writes.
    Merge(merge::MergeArgs),
    /// Write SLURM batch scripts (a job array of shards and a dependent merge)
    /// and submit them with sbatch when it is on the PATH.
    Slurm(slurm::SlurmArgs),
    /// Rerun targets at further seeds and check their standard errors
    /// against the seed-to-seed scatter (calibration/<id>.calibration.{yaml,md}).
    Calibrate(calibrate::CalibrateArgs),
    /// Compare the committed outputs of --base REV with the working tree in
    /// standard errors (overlays with --plot, a PR comment with --markdown);
    /// without --base, recompute targets at quick quality against golden/.
    Diff(diff::DiffArgs),
    /// Accept new golden snapshots: `repro golden accept <ids>`.
    #[command(subcommand)]
    Golden(golden::Golden),
    /// Rewrite the generated parts of paper/REPRODUCTION.md, paper/ENGINEERING.md and README.md from figures/.
    Report(report::ReportArgs),
    /// Print the verdict table of the summaries in a directory (writes nothing).
    Verdicts(verdicts::VerdictsArgs),
    /// Benchmark an engine or the method.
    #[command(subcommand)]
    Bench(bench::Bench),
    /// Numerical stress suite: every model at the edges of its parameters
    /// (Markdown table on stdout, CSV in <out>/stress.csv; exit 1 if a case fails).
    Stress(stress::StressArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let root = &cli.root;
    let result = match &cli.command {
        Command::List => list::list(root),
        Command::Run(a) => run::run(root, a),
        Command::Scene(a) => scene::show(root, a),
        Command::Merge(a) => merge::merge(root, a),
        Command::Slurm(a) => slurm::submit(root, a),
        Command::Calibrate(a) => calibrate::calibrate(root, a),
        Command::Diff(a) => diff::diff(root, a),
        Command::Golden(g) => golden::golden(root, g),
        Command::Report(a) => report::report(root, a),
        Command::Verdicts(a) => verdicts::verdicts(root, a),
        Command::Bench(b) => bench::bench(root, b),
        Command::Stress(a) => stress::stress(root, a),
    };
    result.unwrap_or_else(|e| {
        eprintln!("error: {e:#}");
        ExitCode::from(2)
    })
}
