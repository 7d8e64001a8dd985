//! `repro calibrate`: targets rerun at further seeds, and their error bars
//! checked against the seed-to-seed scatter (`repro::calibration`).

use super::{Jobs, progress_bar, selected};
use anyhow::{Context, Result, bail};
use clap::Args;
use repro::calibration::{self, DEFAULT_SEEDS, Event, MAX_SEEDS, Request, rms_ratio};
use repro::output::Summary;
use repro::pipeline::partial;
use repro::scene::Quality;
use repro::targets;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

#[derive(Args)]
pub(crate) struct CalibrateArgs {
    /// Target ids (see `repro list`).
    ids: Vec<String>,
    /// Calibrate every registered target.
    #[arg(long, conflicts_with = "ids")]
    all: bool,
    /// K: further base seeds beside the committed one (1..=64).
    #[arg(long, value_name = "K", default_value_t = DEFAULT_SEEDS,
          value_parser = clap::value_parser!(u64).range(1..=MAX_SEEDS))]
    seeds: u64,
    /// Quality profile of every run.
    #[arg(long, value_parser = super::quality_parser(), default_value_t = Quality::Paper)]
    quality: Quality,
    /// Output directory [default: <root>/calibration].
    #[arg(long)]
    out: Option<PathBuf>,
    #[command(flatten)]
    jobs: Jobs,
    /// Recompute the committed seed into <out>/seed_0/ when
    /// figures/<id>.summary.yaml is not from this code and quality (else
    /// that is an error).
    #[arg(long)]
    rerun_committed: bool,
    /// Run only shard K (from 0) of M of the further seeds (seed k when
    /// (k - 1) mod M = K); the table is written once every seed is there.
    #[arg(long, value_parser = partial::parse_shard)]
    shard: Option<(u64, u64)>,
    /// Calibrate from the kept shards of one run instead of reruns: the
    /// partial results in DIR, split into --groups independent runs
    /// (for a study too long to rerun at further seeds).
    #[arg(long, value_name = "DIR", conflicts_with_all = ["all", "seeds", "rerun_committed", "shard"])]
    from_parts: Option<PathBuf>,
    /// With --from-parts: the number of groups of consecutive replicas.
    #[arg(long, value_name = "G", requires = "from_parts", default_value_t = 7)]
    groups: u64,
}

pub(crate) fn calibrate(root: &Path, a: &CalibrateArgs) -> Result<ExitCode> {
    a.jobs.apply()?;
    let out = a.out.clone().unwrap_or_else(|| root.join("calibration"));
    if let Some(dir) = &a.from_parts {
        return from_parts(root, a, dir, &out);
    }
    // Every target is checked before anything runs.
    let prepared = selected(&a.ids, a.all)?
        .into_iter()
        .map(|target| {
            calibration::prepare(Request {
                root,
                target,
                quality: a.quality,
                seeds: a.seeds,
                out: &out,
                rerun_committed: a.rerun_committed,
                shard: a.shard,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let threads = rayon::current_num_threads();
    let start = Instant::now();
    for p in prepared {
        let id = p.id();
        let k_max = a.seeds;
        let table = p.run(
            |k| progress_bar(&format!("{id} seed {k}/{k_max}")),
            |e| match e {
                Event::Committed { path } => {
                    eprintln!("{id} seed 0: the committed run, {}", path.display());
                }
                Event::Recompute { why } => {
                    eprintln!("{id} seed 0: {why}; recomputing the committed seed");
                }
                Event::Skipped { k, seed, path } => eprintln!(
                    "{id} seed {k} (seed {seed}): up to date, skipped ({})",
                    path.display()
                ),
                Event::Stale { k, path, why } => {
                    eprintln!("{id} seed {k}: {} is stale ({why}), recomputing", path.display());
                }
                Event::Computed {
                    k,
                    seed,
                    seconds,
                    path,
                } => eprintln!(
                    "{id} seed {k} (seed {seed}): {} quality in {seconds:.1} s on {threads} threads -> {}",
                    a.quality,
                    path.display()
                ),
                Event::Waiting { missing } => eprintln!(
                    "{id}: seeds {missing:?} not computed yet (other shards); no table written"
                ),
                Event::Written { yaml, markdown } => {
                    eprintln!("{id}: -> {}, {}", yaml.display(), markdown.display());
                }
            },
        )?;
        if let Some(c) = table {
            eprintln!(
                "{id}: rms ratio {:.2} over {} headline statistics, {:.2} over all {}; {} exceptions",
                rms_ratio(c.headline()),
                c.headline().count(),
                rms_ratio(&c.statistics),
                c.statistics.len(),
                c.exceptions().count()
            );
        }
    }
    eprintln!(
        "calibrate: {:.1} s in all on {threads} threads",
        start.elapsed().as_secs_f64()
    );
    Ok(ExitCode::SUCCESS)
}

/// `--from-parts`: the kept shards of one run, in `--groups` independent
/// groups, against the committed summary they must reproduce.
fn from_parts(root: &Path, a: &CalibrateArgs, dir: &Path, out: &Path) -> Result<ExitCode> {
    let [id] = a.ids.as_slice() else {
        bail!("--from-parts: name the one target whose parts DIR holds");
    };
    let target = targets::find(id)?;
    let merged = partial::merge_recorded(partial::read_all(&[dir.to_path_buf()])?, root)?;
    let Some(m) = merged.into_iter().find(|m| m.target.id == target.id) else {
        bail!(
            "--from-parts: {} holds no partial results of {id}",
            dir.display()
        );
    };
    let committed_path = root.join("figures").join(format!("{id}.summary.yaml"));
    let text = std::fs::read_to_string(&committed_path)
        .with_context(|| format!("reading {}", committed_path.display()))?;
    let committed: Summary = serde_yaml_ng::from_str(&text)
        .with_context(|| format!("parsing {}", committed_path.display()))?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let start = Instant::now();
    let c = calibration::calibrate_groups(&calibration::Groups {
        root,
        target,
        context: &m.context,
        records: &m.records,
        recorded: &m.code_versions,
        committed: &committed,
        groups: a.groups,
        out,
    })?;
    eprintln!(
        "{id}: {} replicas (computed by {}) reproduce {} bit for bit; {} groups of {}",
        m.records.len(),
        m.code_versions.join(", "),
        committed_path.display(),
        a.groups,
        m.records.len() as u64 / a.groups
    );
    eprintln!(
        "{id}: rms ratio {:.2} over {} headline statistics, {:.2} over all {}; {} exceptions \
         -> {} ({:.1} s)",
        rms_ratio(c.headline()),
        c.headline().count(),
        rms_ratio(&c.statistics),
        c.statistics.len(),
        c.exceptions().count(),
        calibration::table_path(out, id).display(),
        start.elapsed().as_secs_f64()
    );
    Ok(ExitCode::SUCCESS)
}
