//! `repro`: the command line of the reproduction (see README.md).

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use repro::golden;
use repro::output::write_atomic;
use repro::registry::{self, RunContext, TARGETS, Target};
use repro::scene::{self, Quality};
use repro::{cache, partial, slurm};
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

#[derive(Parser)]
#[command(
    name = "repro",
    version,
    about = "Rebuild and check the figures of Wang & Menon (arXiv:0710.3758)"
)]
struct Cli {
    /// Project root holding paper/, figures/ and golden/.
    #[arg(long, global = true, default_value_os_t = registry::project_root())]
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
    Run(RunArgs),
    /// Merge partial results into the outputs a single run writes.
    Merge(MergeArgs),
    /// Write SLURM batch scripts (a job array of shards and a dependent merge)
    /// and submit them with sbatch when it is on the PATH.
    Slurm(SlurmArgs),
    /// Recompute targets at quick quality and compare with golden/<id>.snap (Markdown table).
    Diff(DiffArgs),
    /// Rewrite the generated parts of paper/REPRODUCTION.md from figures/*.summary.yaml.
    Report(ReportArgs),
    /// Benchmark an engine.
    Bench(BenchArgs),
    /// Numerical stress suite: every model at the edges of its parameters
    /// (Markdown table on stdout, CSV in <out>/stress.csv; exit 1 if a case fails).
    Stress(StressArgs),
}

#[derive(Args)]
struct StressArgs {
    /// Instead of the suite, the long run of the paper scene (N = 200), checked
    /// every 1e5 collisions, into <out>/stress_long.csv.
    #[arg(long)]
    long: bool,
    /// Collisions of the long run.
    #[arg(long, default_value_t = 1_000_000_000, requires = "long")]
    collisions: u64,
    /// The fast design of `cargo test` instead of the full one.
    #[arg(long, conflicts_with = "long")]
    fast: bool,
    /// Output directory [default: <root>/figures].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Worker threads [default: all cores]; only the rates depend on it.
    #[arg(long)]
    jobs: Option<usize>,
}

#[derive(Args)]
struct RunArgs {
    /// Target ids (see `repro list`).
    ids: Vec<String>,
    /// Run every registered target.
    #[arg(long, conflicts_with = "ids")]
    all: bool,
    /// Quality profile of the scene.
    #[arg(long, value_enum, default_value_t = Quality::Paper)]
    quality: Quality,
    /// Output directory [default: <root>/figures].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Worker threads [default: all cores]; results do not depend on it.
    #[arg(long)]
    jobs: Option<usize>,
    /// Rebuild even when the outputs are up to date (same scene, quality and code).
    #[arg(long)]
    force: bool,
    /// Compute only these replicas (A..B, end exclusive) and write partial
    /// results <id>.partial-<A>-<B>.json to --out, for `repro merge`.
    #[arg(long, value_parser = partial::parse_range, requires = "out")]
    replicas: Option<Range<u64>>,
    /// Compute shard K (from 0) of M of the replicas (of --replicas, if
    /// given) and write partial results to --out.
    #[arg(long, value_parser = partial::parse_shard, requires = "out")]
    shard: Option<(u64, u64)>,
}

#[derive(Args)]
struct MergeArgs {
    /// Partial-results files, or directories holding them.
    #[arg(required = true)]
    partials: Vec<PathBuf>,
    /// Output directory [default: <root>/figures].
    #[arg(long)]
    out: Option<PathBuf>,
}

#[derive(Args)]
struct SlurmArgs {
    /// Target id (see `repro list`).
    id: String,
    /// Shards (job-array tasks); at most the scene's replica count at the quality.
    #[arg(long)]
    shards: u64,
    /// SLURM partition [default: the cluster's].
    #[arg(long)]
    partition: Option<String>,
    /// Quality profile of the scene.
    #[arg(long, value_enum, default_value_t = Quality::Paper)]
    quality: Quality,
    /// Where the merge job writes the outputs [default: <root>/figures].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Scripts, partial results and logs [default: <root>/target/slurm/<id>-<quality>].
    #[arg(long)]
    work: Option<PathBuf>,
    /// Cores each job asks for (and threads it uses).
    #[arg(long, default_value_t = 1)]
    cpus_per_task: u64,
    /// Time limit of each job, in sbatch's --time format [default: the partition's].
    #[arg(long)]
    time: Option<String>,
    /// Write the scripts only; do not submit.
    #[arg(long)]
    dry_run: bool,
}

#[derive(Args)]
struct DiffArgs {
    /// Target ids [default: all].
    ids: Vec<String>,
    /// Worker threads [default: all cores].
    #[arg(long)]
    jobs: Option<usize>,
}

#[derive(Args)]
struct ReportArgs {
    /// Directory holding the summaries [default: <root>/figures].
    #[arg(long)]
    figures: Option<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
enum Engine {
    /// Model 2, the random-collision model.
    Model2,
    /// Model 1, the event-driven hard-disc engine (paper scene, no observers).
    Edmd,
    /// Run time against standard error for every target (one thread;
    /// writes figures/bench_accuracy.*).
    Accuracy,
    /// Profile sampling of Figs. 1-2: snapshots against exact time averages.
    Sampling,
}

#[derive(Clone, Copy, ValueEnum)]
enum SelectionArg {
    Uniform,
    RelativeSpeed,
}

#[derive(Args)]
struct BenchArgs {
    /// Which engine.
    #[arg(value_enum)]
    engine: Engine,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
    /// Collisions to time [default: 2e8 for model2, 1e7 for edmd].
    #[arg(long)]
    collisions: Option<u64>,
    /// System size 2N (discs for edmd).
    #[arg(long, default_value_t = 200)]
    n: usize,
    /// Minimum cell width of the event-driven engine, in diameters.
    #[arg(long, default_value_t = repro::models::edmd::engine::DEFAULT_CELL_SIZE)]
    cell_size: f64,
    /// q_avg (collisions a step with H = 2).
    #[arg(long, default_value_t = 100)]
    q_avg: u64,
    /// Pair selection rule.
    #[arg(long, value_enum, default_value_t = SelectionArg::Uniform)]
    selection: SelectionArg,
    /// Check the engine's invariants (overlaps, box, finiteness) during the run.
    #[arg(long)]
    check: bool,
    /// accuracy: sampling lengths run, 2^0 to 2^doublings times quick.
    #[arg(long, default_value_t = 3)]
    doublings: u32,
    /// accuracy, sampling: replicas a run [default: 8 for accuracy, 128 for
    /// sampling, as in the report].
    #[arg(long)]
    replicas: Option<u64>,
    /// accuracy: targets to measure [default: all].
    #[arg(long = "target")]
    targets: Vec<String>,
    /// accuracy: output directory [default: <root>/figures].
    #[arg(long)]
    out: Option<PathBuf>,
    #[command(flatten)]
    sampling: SamplingArgs,
}

/// Options of `repro bench sampling`.
#[derive(Args)]
struct SamplingArgs {
    /// Sampling bench: simulated time each replica samples, d / sqrt(E_a/m_a).
    #[arg(long, default_value_t = 2000.0)]
    time: f64,
    /// Sampling bench: snapshot intervals compared with the time average.
    #[arg(long, value_delimiter = ',', default_values_t = [0.25, 1.0, 4.0])]
    intervals: Vec<f64>,
    /// Sampling bench: heating cases E_b/E_a.
    #[arg(long, value_delimiter = ',', default_values_t = [5.0, 25.0])]
    ratios: Vec<f64>,
    /// Sampling bench: warm-up in collisions per disc (the paper quality's).
    #[arg(long, default_value_t = 100.0)]
    warmup: f64,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match dispatch(&cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn dispatch(cli: &Cli) -> Result<ExitCode> {
    match &cli.command {
        Command::List => list(&cli.root),
        Command::Run(a) => run(&cli.root, a),
        Command::Merge(a) => merge(&cli.root, a),
        Command::Slurm(a) => submit(&cli.root, a),
        Command::Diff(a) => diff(&cli.root, a),
        Command::Report(a) => {
            let figures = a
                .figures
                .clone()
                .unwrap_or_else(|| cli.root.join("figures"));
            let report = cli.root.join("paper").join("REPRODUCTION.md");
            let ids =
                repro::report::update(&report, &figures, &cli.root.join("paper").join("scenes"))?;
            eprintln!("updated {} from {}", report.display(), ids.join(", "));
            Ok(ExitCode::SUCCESS)
        }
        Command::Bench(a) => bench(&cli.root, a),
        Command::Stress(a) => stress(&cli.root, a),
    }
}

fn set_threads(jobs: Option<usize>) -> Result<()> {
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

fn selected(ids: &[String], all_if_empty: bool) -> Result<Vec<&'static Target>> {
    if ids.is_empty() {
        if all_if_empty {
            return Ok(TARGETS.iter().collect());
        }
        bail!("name at least one target or pass --all (see `repro list`)");
    }
    ids.iter().map(|id| Ok(registry::find(id)?)).collect()
}

fn list(root: &Path) -> Result<ExitCode> {
    println!("{:<8} {:>12} {:>12}  description", "id", "quick", "paper");
    for t in TARGETS {
        let path = registry::scene_path(root, t.id);
        let text = scene::read(&path)?;
        let q = (t.cost)(&text, &path, Quality::Quick)?;
        let p = (t.cost)(&text, &path, Quality::Paper)?;
        println!(
            "{:<8} {:>10.1} s {:>10.1} s  {}",
            t.id, q.core_seconds, p.core_seconds, t.description
        );
    }
    println!("(cost in core-seconds, estimated from the work count at the nominal engine speed)");
    Ok(ExitCode::SUCCESS)
}

fn progress_bar(id: &str) -> ProgressBar {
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

fn context(root: &Path, t: &Target, quality: Quality, progress: ProgressBar) -> Result<RunContext> {
    let scene_file = registry::scene_path(root, t.id);
    let scene_text = scene::read(&scene_file)?;
    Ok(RunContext {
        scene_file,
        scene_text,
        quality,
        progress,
    })
}

fn run_target(root: &Path, t: &Target, quality: Quality) -> Result<registry::TargetOutput> {
    let ctx = context(root, t, quality, progress_bar(t.id))?;
    let out = t.run(&ctx);
    ctx.progress.finish_and_clear();
    out
}

fn run(root: &Path, a: &RunArgs) -> Result<ExitCode> {
    set_threads(a.jobs)?;
    let targets = selected(&a.ids, a.all)?;
    let out = a.out.clone().unwrap_or_else(|| root.join("figures"));
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let threads = rayon::current_num_threads();
    for t in targets {
        let start = Instant::now();
        let ctx = context(root, t, a.quality, progress_bar(t.id))?;
        let set = (t.replicas)(&ctx)?;
        if a.replicas.is_some() || a.shard.is_some() {
            let range = partial::select(t.id, a.quality, set.count, a.replicas.clone(), a.shard)?;
            let path = partial::compute(t, &ctx, range.clone(), &out)?;
            ctx.progress.finish_and_clear();
            eprintln!(
                "{}: replicas {}..{} of {} at {} quality in {:.1} s on {threads} threads -> {}",
                t.id,
                range.start,
                range.end,
                set.count,
                a.quality,
                start.elapsed().as_secs_f64(),
                path.display()
            );
            continue;
        }
        let stamp = cache::Stamp::new(t.id, a.quality, set.seed, &ctx.scene_text);
        if !a.force && cache::up_to_date(&out, &stamp) {
            eprintln!(
                "{}: up to date (hash {}), skipped; --force rebuilds",
                t.id, stamp.key
            );
            continue;
        }
        let result = t.run(&ctx);
        ctx.progress.finish_and_clear();
        cache::write(&out, &result?, &stamp)?;
        eprintln!(
            "{}: {} quality in {:.1} s on {threads} threads -> {}",
            t.id,
            a.quality,
            start.elapsed().as_secs_f64(),
            out.join(format!("{}.{{png,svg,csv,summary.yaml}}", t.id))
                .display()
        );
    }
    Ok(ExitCode::SUCCESS)
}

fn merge(root: &Path, a: &MergeArgs) -> Result<ExitCode> {
    let out = a.out.clone().unwrap_or_else(|| root.join("figures"));
    let merged = partial::merge(partial::read_all(&a.partials)?)?;
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    for m in merged {
        let t = m.target;
        let set = (t.replicas)(&m.context)?;
        let result = t.aggregate(&m.context, &m.records)?;
        let stamp = cache::Stamp::new(t.id, m.context.quality, set.seed, &m.context.scene_text);
        cache::write(&out, &result, &stamp)?;
        eprintln!(
            "{}: merged {} replicas at {} quality -> {}",
            t.id,
            set.count,
            m.context.quality,
            out.join(format!("{}.{{png,svg,csv,summary.yaml}}", t.id))
                .display()
        );
    }
    Ok(ExitCode::SUCCESS)
}

fn submit(root: &Path, a: &SlurmArgs) -> Result<ExitCode> {
    let t = registry::find(&a.id)?;
    let ctx = context(root, t, a.quality, ProgressBar::hidden())?;
    let set = (t.replicas)(&ctx)?;
    partial::check_shard_count("--shards", t.id, a.quality, set.count, a.shards)?;
    if a.cpus_per_task == 0 {
        bail!("--cpus-per-task must be at least 1");
    }
    let absolute =
        |p: PathBuf| std::path::absolute(&p).with_context(|| format!("resolving {}", p.display()));
    let plan = slurm::Plan {
        target: t.id.into(),
        quality: a.quality,
        shards: a.shards,
        partition: a.partition.clone(),
        cpus_per_task: a.cpus_per_task,
        time: a.time.clone(),
        exe: std::env::current_exe().context("locating the repro binary")?,
        root: absolute(root.to_path_buf())?,
        work: absolute(a.work.clone().unwrap_or_else(|| {
            root.join("target")
                .join("slurm")
                .join(format!("{}-{}", t.id, a.quality))
        }))?,
        out: absolute(a.out.clone().unwrap_or_else(|| root.join("figures")))?,
    };
    let (shards, merge, stale) = plan.write()?;
    if stale > 0 {
        println!(
            "removed {stale} partial results of an earlier submission from {}",
            plan.partials().display()
        );
    }
    println!("wrote {}", shards.display());
    println!("wrote {}", merge.display());
    let why = if a.dry_run {
        "--dry-run"
    } else if !slurm::sbatch_available() {
        "sbatch is not on the PATH"
    } else {
        let (array, merged) = slurm::submit(&shards, &merge)?;
        println!(
            "shards job {array} (array 0-{} of {}, {} quality)",
            a.shards - 1,
            t.id,
            a.quality
        );
        println!(
            "merge job {merged} (after all shards succeed) -> {}",
            plan.out.display()
        );
        return Ok(ExitCode::SUCCESS);
    };
    let [dep, kill] = slurm::merge_dependency("$id");
    println!(
        "not submitted ({why}); to submit:\n  id=$(sbatch --parsable {}) && sbatch {dep} {kill} {}",
        shards.display(),
        merge.display()
    );
    Ok(ExitCode::SUCCESS)
}

fn diff(root: &Path, a: &DiffArgs) -> Result<ExitCode> {
    set_threads(a.jobs)?;
    let mut all_pass = true;
    for t in selected(&a.ids, true)? {
        let golden = golden::read(&golden::path(root, t.id))?;
        let new = run_target(root, t, Quality::Quick)?;
        let rows = golden::compare_all(
            &golden,
            &golden::Snapshot::from(&new.summary),
            golden::K_SIGMA,
        );
        all_pass &= golden::passes(&rows);
        println!("{}", golden::markdown(t.id, &rows, golden::K_SIGMA));
    }
    Ok(if all_pass {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn stress(root: &Path, a: &StressArgs) -> Result<ExitCode> {
    use repro::stress;
    set_threads(a.jobs)?;
    if a.long && a.collisions == 0 {
        bail!("--collisions must be at least 1");
    }
    let out = a.out.clone().unwrap_or_else(|| root.join("figures"));
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let start = Instant::now();
    let (rows, file) = if a.long {
        let progress = progress_bar("long");
        let row = stress::edmd::run_one(&stress::edmd::paper_scene(a.collisions), &progress);
        progress.finish_and_clear();
        (vec![row], "stress_long.csv")
    } else {
        let design = if a.fast {
            stress::Design::fast()
        } else {
            stress::Design::full()
        };
        let progress = progress_bar("stress");
        let rows = stress::run(&design, &progress);
        progress.finish_and_clear();
        (rows, "stress.csv")
    };
    let path = out.join(file);
    write_atomic(&path, &stress::csv(&rows)?)?;
    let table = stress::markdown(&rows);
    // The report includes the table (its `stress:markdown` marker).
    write_atomic(&path.with_extension("md"), table.as_bytes())?;
    println!("{table}");
    eprintln!(
        "stress: {} cases in {:.1} s on {} threads -> {}",
        rows.len(),
        start.elapsed().as_secs_f64(),
        rayon::current_num_threads(),
        path.display()
    );
    Ok(if rows.iter().all(|r| r.outcome.ok()) {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn bench(root: &Path, a: &BenchArgs) -> Result<ExitCode> {
    match a.engine {
        Engine::Accuracy => {
            if a.doublings > 6 {
                bail!("--doublings must be in 0..=6 (64 times the quick length at most)");
            }
            let replicas = a.replicas.unwrap_or(8);
            if replicas < 2 {
                bail!("--replicas must be at least 2 (a standard error needs two)");
            }
            // One thread, so that wall time is core time.
            set_threads(Some(1))?;
            let targets = selected(&a.targets, true)?;
            let pb = progress_bar("accuracy");
            let m = repro::accuracy::measure(root, &targets, a.doublings, replicas, &pb)?;
            pb.finish_and_clear();
            let fits = repro::accuracy::fit(&m);
            let dir = a.out.clone().unwrap_or_else(|| root.join("figures"));
            repro::accuracy::write(&dir, &m, &fits, a.doublings, replicas)?;
            if a.json {
                println!("{}", serde_json::to_string(&fits)?);
            } else {
                println!(
                    "{}",
                    repro::accuracy::markdown(&fits, a.doublings, replicas)
                );
            }
        }
        Engine::Model2 => {
            if a.n < 4 || !a.n.is_multiple_of(2) {
                bail!("--n must be an even number >= 4 (2N, N >= 2 per species)");
            }
            if a.q_avg == 0 {
                bail!("--q-avg must be at least 1");
            }
            let selection = match a.selection {
                SelectionArg::Uniform => repro::models::random_collision::PairSelection::Uniform,
                SelectionArg::RelativeSpeed => {
                    repro::models::random_collision::PairSelection::RelativeSpeed
                }
            };
            let b =
                repro::bench::model2(a.n, a.q_avg, a.collisions.unwrap_or(200_000_000), selection);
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
        }
        Engine::Edmd => {
            if a.n < 2 {
                bail!("--n must be at least 2");
            }
            if a.cell_size.is_nan() || a.cell_size < 1.0 {
                bail!("--cell-size must be at least 1 (diameters)");
            }
            let b = repro::bench::edmd(
                a.n,
                a.collisions.unwrap_or(10_000_000),
                a.cell_size,
                a.check,
            )?;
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
        }
        Engine::Sampling => {
            let s = &a.sampling;
            let settings = repro::sampling_bench::Settings {
                replicas: a.replicas.unwrap_or(128),
                time: s.time,
                intervals: s.intervals.clone(),
                ratios: s.ratios.clone(),
                warmup_collisions_per_disc: s.warmup,
            };
            settings.validate()?;
            let pb = progress_bar("sample");
            let rows = repro::sampling_bench::run(&settings, &pb)?;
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
                    repro::sampling_bench::markdown(&rows)
                );
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}
