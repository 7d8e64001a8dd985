//! `repro slurm`: batch scripts for a sharded run on a cluster, submitted
//! when sbatch is on the PATH.

use super::OutDir;
use anyhow::{Context, Result, bail};
use clap::Args;
use indicatif::ProgressBar;
use repro::pipeline::{partial, slurm};
use repro::scene::Quality;
use repro::target::RunContext;
use repro::targets;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Args)]
pub(crate) struct SlurmArgs {
    /// Target id (see `repro list`).
    id: String,
    /// Shards (job-array tasks); at most the scene's replica count at the quality.
    #[arg(long)]
    shards: u64,
    /// SLURM partition [default: the cluster's].
    #[arg(long)]
    partition: Option<String>,
    /// Quality profile of the scene.
    #[arg(long, value_parser = super::quality_parser(), default_value_t = Quality::Paper)]
    quality: Quality,
    /// Where the merge job writes the outputs.
    #[command(flatten)]
    out: OutDir,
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

pub(crate) fn submit(root: &Path, a: &SlurmArgs) -> Result<ExitCode> {
    let t = targets::find(&a.id)?;
    let ctx = RunContext::committed(root, t.id, a.quality, ProgressBar::hidden())?;
    let set = t.replicas(&ctx)?;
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
        out: absolute(a.out.resolve(root))?,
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
