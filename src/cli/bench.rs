//! `repro bench`: one subcommand a benchmark, each with its own arguments.

use super::{OutDir, progress_bar, selected, set_threads};
use anyhow::{Result, bail};
use clap::{Args, Subcommand, ValueEnum};
use repro::models::edmd::config::DEFAULT_CELL_SIZE;
use repro::models::random_collision::PairSelection;
use repro::tools::{accuracy, bench, sampling};
use std::path::Path;
use std::process::ExitCode;

#[derive(Subcommand)]
pub(crate) enum Bench {
    /// Model 2, the random-collision model: collisions per second.
    Model2(Model2Args),
    /// Model 1, the event-driven hard-disc engine (paper scene, no observers).
    Edmd(EdmdArgs),
    /// Run time against standard error for every target (one thread;
    /// writes figures/bench_accuracy.*).
    Accuracy(AccuracyArgs),
    /// Profile sampling of Figs. 1-2: snapshots against exact time averages.
    Sampling(SamplingArgs),
}

#[derive(Clone, Copy, ValueEnum)]
enum SelectionArg {
    Uniform,
    RelativeSpeed,
}

#[derive(Args)]
pub(crate) struct Model2Args {
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
    /// Collisions to time.
    #[arg(long, default_value_t = 200_000_000)]
    collisions: u64,
    /// System size 2N.
    #[arg(long, default_value_t = 200)]
    n: usize,
    /// q_avg (collisions a step with H = 2).
    #[arg(long, default_value_t = 100)]
    q_avg: u64,
    /// Pair selection rule.
    #[arg(long, value_enum, default_value_t = SelectionArg::Uniform)]
    selection: SelectionArg,
}

#[derive(Args)]
pub(crate) struct EdmdArgs {
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
    /// Collisions to time.
    #[arg(long, default_value_t = 10_000_000)]
    collisions: u64,
    /// Discs, at the paper's area fraction and aspect ratio.
    #[arg(long, default_value_t = 200)]
    n: usize,
    /// Minimum cell width of the engine, in diameters.
    #[arg(long, default_value_t = DEFAULT_CELL_SIZE)]
    cell_size: f64,
    /// Check the engine's invariants (overlaps, box, finiteness) during the run.
    #[arg(long)]
    check: bool,
}

#[derive(Args)]
pub(crate) struct AccuracyArgs {
    /// Print the fits as JSON instead of a Markdown table.
    #[arg(long)]
    json: bool,
    /// Sampling lengths run, 2^0 to 2^doublings times quick.
    #[arg(long, default_value_t = 3)]
    doublings: u32,
    /// Replicas a run.
    #[arg(long, default_value_t = 8)]
    replicas: u64,
    /// Targets to measure [default: all].
    #[arg(long = "target")]
    targets: Vec<String>,
    #[command(flatten)]
    out: OutDir,
}

#[derive(Args)]
pub(crate) struct SamplingArgs {
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
    /// Replicas of each (ratio, method), as in the report.
    #[arg(long, default_value_t = 128)]
    replicas: u64,
    /// Simulated time each replica samples, d / sqrt(E_a/m_a).
    #[arg(long, default_value_t = 2000.0)]
    time: f64,
    /// Snapshot intervals compared with the time average.
    #[arg(long, value_delimiter = ',', default_values_t = [0.25, 1.0, 4.0])]
    intervals: Vec<f64>,
    /// Heating cases E_b/E_a.
    #[arg(long, value_delimiter = ',', default_values_t = [5.0, 25.0])]
    ratios: Vec<f64>,
    /// Warm-up in collisions per disc (the paper quality's).
    #[arg(long, default_value_t = 100.0)]
    warmup: f64,
}

pub(crate) fn bench(root: &Path, b: &Bench) -> Result<ExitCode> {
    match b {
        Bench::Model2(a) => model2(a),
        Bench::Edmd(a) => edmd(a),
        Bench::Accuracy(a) => accuracy(root, a),
        Bench::Sampling(a) => sampling(a),
    }?;
    Ok(ExitCode::SUCCESS)
}

fn model2(a: &Model2Args) -> Result<()> {
    if a.n < 4 || !a.n.is_multiple_of(2) {
        bail!("--n must be an even number >= 4 (2N, N >= 2 per species)");
    }
    if a.q_avg == 0 {
        bail!("--q-avg must be at least 1");
    }
    let selection = match a.selection {
        SelectionArg::Uniform => PairSelection::Uniform,
        SelectionArg::RelativeSpeed => PairSelection::RelativeSpeed,
    };
    let b = bench::model2(a.n, a.q_avg, a.collisions, selection);
    if a.json {
        println!("{}", serde_json::to_string(&b)?);
    } else {
        println!(
            "model2 2N={} q_avg={} {}: {} collisions in {:.3} s = {:.1} M collisions/s (one core)",
            b.n_total,
            b.q_avg,
            b.selection,
            b.collisions,
            b.seconds,
            b.collisions_per_second / 1e6
        );
    }
    Ok(())
}

fn edmd(a: &EdmdArgs) -> Result<()> {
    if a.n < 2 {
        bail!("--n must be at least 2");
    }
    if a.cell_size.is_nan() || a.cell_size < 1.0 {
        bail!("--cell-size must be at least 1 (diameters)");
    }
    let b = bench::edmd(a.n, a.collisions, a.cell_size, a.check)?;
    if a.json {
        println!("{}", serde_json::to_string(&b)?);
    } else {
        println!(
            "edmd N={}: {} collisions, {} wall events, {} cell events ({} stale) in {:.3} s = {:.2} M collisions/s (one core){}",
            b.n,
            b.collisions,
            b.wall_events,
            b.cell_events,
            b.stale_events,
            b.seconds,
            b.collisions_per_second / 1e6,
            if a.check {
                format!("; {} invariant checks passed", b.invariant_checks)
            } else {
                String::new()
            }
        );
    }
    Ok(())
}

fn accuracy(root: &Path, a: &AccuracyArgs) -> Result<()> {
    if a.doublings > 6 {
        bail!("--doublings must be in 0..=6 (64 times the quick length at most)");
    }
    if a.replicas < 2 {
        bail!("--replicas must be at least 2 (a standard error needs two)");
    }
    // One thread, so that wall time is core time.
    set_threads(Some(1))?;
    let targets = selected(&a.targets, true)?;
    let pb = progress_bar("accuracy");
    let m = accuracy::measure(root, &targets, a.doublings, a.replicas, &pb)?;
    pb.finish_and_clear();
    let fits = accuracy::fit(&m, a.replicas);
    accuracy::write(&a.out.resolve(root), &m, &fits, a.doublings, a.replicas)?;
    if a.json {
        println!("{}", serde_json::to_string(&fits)?);
    } else {
        println!("{}", accuracy::markdown(&fits, a.doublings, a.replicas));
    }
    Ok(())
}

fn sampling(a: &SamplingArgs) -> Result<()> {
    let settings = sampling::SamplingBench {
        replicas: a.replicas,
        time: a.time,
        intervals: a.intervals.clone(),
        ratios: a.ratios.clone(),
        warmup_collisions_per_disc: a.warmup,
    };
    settings.validate()?;
    let pb = progress_bar("sample");
    let rows = sampling::run(&settings, &pb)?;
    pb.finish_and_clear();
    if a.json {
        println!(
            "{}",
            serde_json::to_string(&serde_json::json!({
                "settings": settings,
                "rows": rows,
            }))?
        );
    } else {
        println!(
            "48 x 32 box, 200 discs, gaussian walls, {} replicas x {} time units each, one thread:\n\n{}",
            settings.replicas,
            settings.time,
            sampling::markdown(&rows)
        );
    }
    Ok(())
}
