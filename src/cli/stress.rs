//! `repro stress`: the numerical stress suite, or the long run.

use super::{Jobs, OutDir, progress_bar};
use anyhow::{Result, bail};
use clap::Args;
use repro::output::write_atomic;
use repro::stress;
use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

#[derive(Args)]
pub(crate) struct StressArgs {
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
    #[command(flatten)]
    out: OutDir,
    /// Worker threads [default: all cores]; only the rates depend on it.
    #[command(flatten)]
    jobs: Jobs,
}

pub(crate) fn stress(root: &Path, a: &StressArgs) -> Result<ExitCode> {
    a.jobs.apply()?;
    if a.long && a.collisions == 0 {
        bail!("--collisions must be at least 1");
    }
    let out = a.out.create(root)?;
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
