//! Error bars calibrated across seeds (`repro calibrate`): a target rerun
//! at `K` further base seeds, and for every statistic with a quoted
//! standard error the seed-to-seed scatter against it
//! ([`crate::stats::Scatter`]: the ratio `sqrt(chi2/dof)`, chi-squared and
//! its p-value over the `K + 1` seeds).
//!
//! Seed `k` of a target is the scene's `seed` for `k = 0` (the committed
//! run, read from `figures/<id>.summary.yaml`) and [`seed`] of it for
//! `k = 1..=K`, set through the scene override path of `--set seed=...`,
//! so that each rerun is an ordinary run of the target on the committed
//! scene with another seed (CONVENTIONS.md, "Seeds and determinism").
//! Its summary names the committed scene (`paper/scenes/<id>.yaml`, relative
//! to the root) and the override `seed=...`, which together are its
//! effective scene, so no `<id>.scene.yaml` is written beside it.
//!
//! Layout below the output directory (`calibration/` by default):
//! `seed_<k>/<id>.summary.yaml` for `k = 1..=K` (and `seed_0/` only when
//! the committed seed is recomputed on request), `<id>.calibration.yaml`
//! ([`Calibration`]) and `<id>.calibration.md` (the table).
//!
//! Invariants: every summary is written atomically as soon as its run is
//! done, and a summary already there from the same code, quality and seed
//! is reused, so a run can be interrupted, resumed or split into shards; a
//! table is written only from the summaries of every seed, all from the
//! same code (else an error names the files).

use crate::output::{Summary, write_atomic};
use crate::provenance;
use crate::scene::{self, Quality, overrides};
use crate::seeds;
use crate::stats::Scatter;
use crate::target::{RunContext, Target};
use anyhow::{Context, Result, bail};
use indicatif::ProgressBar;
use serde::{Deserialize, Serialize};
use statrs::distribution::{ChiSquared, ContinuousCDF};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The largest number of further seeds `--seeds` accepts.
pub const MAX_SEEDS: u64 = 64;

/// Further seeds when `--seeds` is not given.
pub const DEFAULT_SEEDS: u64 = 7;

/// The first coordinate of the calibration seeds' path below the base
/// seed: apart from the sweep points' `2^32 - 1`, and above any position a
/// scene list can have, so no calibration seed is another stream's.
const SEED_TAG: u64 = u32::MAX as u64 - 1;

/// A statistic is an exception when its p-value is below this...
pub const EXCEPTION_P: f64 = 0.05;

/// ...or its ratio above this.
pub const EXCEPTION_RATIO: f64 = 1.3;

/// The base seed of calibration seed `k` of a scene with base seed `base`:
/// `base` itself for `k = 0`, else `seeds::derive(base, [2^32 - 2, k])`.
pub fn seed(base: u64, k: u64) -> u64 {
    if k == 0 {
        base
    } else {
        seeds::derive(base, &[SEED_TAG, k])
    }
}

/// `<dir>/seed_<k>/<id>.summary.yaml`.
pub fn summary_path(dir: &Path, k: u64, id: &str) -> PathBuf {
    dir.join(format!("seed_{k}"))
        .join(format!("{id}.summary.yaml"))
}

/// `<dir>/<id>.calibration.yaml`.
pub fn table_path(dir: &Path, id: &str) -> PathBuf {
    dir.join(format!("{id}.calibration.yaml"))
}

/// `<dir>/<id>.calibration.md`.
pub fn markdown_path(dir: &Path, id: &str) -> PathBuf {
    dir.join(format!("{id}.calibration.md"))
}

/// One statistic across the seeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Row {
    /// The statistic's name in the summaries.
    pub name: String,
    /// Whether the summaries mark it for the report's headline table.
    pub headline: bool,
    /// Its value at seed `k = 0..=K`.
    pub values: Vec<f64>,
    /// Its quoted standard error at each seed.
    pub stderrs: Vec<f64>,
    /// The scatter of the values against the errors.
    #[serde(flatten)]
    pub scatter: Scatter,
}

impl Row {
    /// Whether the scatter flags the quoted errors (p < 0.05 or ratio > 1.3).
    pub fn exception(&self) -> bool {
        self.scatter.p < EXCEPTION_P || self.scatter.ratio > EXCEPTION_RATIO
    }

    /// The root mean square of the quoted errors.
    pub fn typical_stderr(&self) -> f64 {
        (self.stderrs.iter().map(|s| s * s).sum::<f64>() / self.stderrs.len() as f64).sqrt()
    }
}

/// A target's calibration: `<id>.calibration.yaml`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Calibration {
    /// Target id.
    pub target: String,
    /// Quality profile of every run.
    pub quality: Quality,
    /// The code that made every summary (one code; see [`provenance::same_code`]).
    pub code_version: String,
    /// Independent replicas of each run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub replicas: Option<u64>,
    /// The base seed of seed `k = 0..=K`.
    pub seeds: Vec<u64>,
    /// The summary of each seed, as given to [`Calibration::of`].
    pub files: Vec<String>,
    /// Every statistic with a quoted error at every seed, in summary order.
    pub statistics: Vec<Row>,
    /// Statistics with an error at some seed but not a usable one at all
    /// (zero, infinite or NaN at some seed), so with no scatter.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub undefined: Vec<String>,
}

/// The root mean square of the ratios of `rows`, NaN when there are none.
pub fn rms_ratio<'a>(rows: impl IntoIterator<Item = &'a Row>) -> f64 {
    let (sum, n) = rows.into_iter().fold((0.0, 0usize), |(s, n), r| {
        (s + r.scatter.ratio.powi(2), n + 1)
    });
    (sum / n as f64).sqrt()
}

impl Calibration {
    /// The calibration from the summaries of seeds `0..=K`, in order, each
    /// with the name of its file. Refuses summaries of different targets,
    /// qualities or code, or with different statistics, naming the files.
    pub fn of(summaries: &[(String, Summary)]) -> Result<Self> {
        let Some((first_file, first)) = summaries.first() else {
            bail!("no summaries to calibrate");
        };
        if summaries.len() < 2 {
            bail!("{first_file}: one seed has no scatter (at least one further seed is needed)");
        }
        for (file, s) in &summaries[1..] {
            if s.target != first.target || s.quality != first.quality {
                bail!(
                    "{file} is of {} at {} quality, {first_file} of {} at {}: one table is of one target at one quality",
                    s.target,
                    s.quality,
                    first.target,
                    first.quality
                );
            }
            if !provenance::same_code(&s.code_version, &first.code_version) {
                bail!(
                    "{file} was made by code {}, {first_file} by {}: one table mixes no code versions (rerun `repro calibrate {}` with one binary)",
                    s.code_version,
                    first.code_version,
                    first.target
                );
            }
            let names = |s: &Summary| {
                s.statistics
                    .iter()
                    .map(|t| t.name.clone())
                    .collect::<Vec<_>>()
            };
            if names(s) != names(first) {
                bail!("{file} and {first_file} have different statistics");
            }
        }
        let mut statistics = Vec::new();
        let mut undefined = Vec::new();
        for (i, stat) in first.statistics.iter().enumerate() {
            let values: Vec<f64> = summaries
                .iter()
                .map(|(_, s)| s.statistics[i].value)
                .collect();
            let stderrs: Vec<f64> = summaries
                .iter()
                .map(|(_, s)| s.statistics[i].stderr)
                .collect();
            if stderrs.iter().all(|&s| s == 0.0) {
                continue;
            }
            match Scatter::of(&values, &stderrs) {
                Some(scatter) => statistics.push(Row {
                    name: stat.name.clone(),
                    headline: stat.headline,
                    values,
                    stderrs,
                    scatter,
                }),
                None => undefined.push(stat.name.clone()),
            }
        }
        Ok(Self {
            target: first.target.clone(),
            quality: first.quality,
            code_version: first.code_version.clone(),
            replicas: first.replicas,
            seeds: summaries.iter().map(|(_, s)| s.seed).collect(),
            files: summaries.iter().map(|(f, _)| f.clone()).collect(),
            statistics,
            undefined,
        })
    }

    /// Further seeds: `K`.
    pub fn further_seeds(&self) -> usize {
        self.seeds.len() - 1
    }

    /// The headline statistics.
    pub fn headline(&self) -> impl Iterator<Item = &Row> {
        self.statistics.iter().filter(|r| r.headline)
    }

    /// The exceptions: p < 0.05 or ratio > 1.3.
    pub fn exceptions(&self) -> impl Iterator<Item = &Row> {
        self.statistics.iter().filter(|r| r.exception())
    }

    /// The statistic called `name`.
    pub fn get(&self, name: &str) -> Option<&Row> {
        self.statistics.iter().find(|r| r.name == name)
    }

    /// The Markdown table, `<id>.calibration.md`: the headline statistics,
    /// then the exceptions, and the rms ratios.
    pub fn markdown(&self) -> String {
        let mut md = String::new();
        let n = self.statistics.len();
        let head: Vec<&Row> = self.headline().collect();
        let exceptions: Vec<&Row> = self.exceptions().collect();
        let below = self
            .statistics
            .iter()
            .filter(|r| r.scatter.p < EXCEPTION_P)
            .count();
        let _ = writeln!(md, "# Error bars of `{}` across seeds\n", self.target);
        let _ = writeln!(
            md,
            "Written by `repro calibrate {}` ({} quality{}; code `{}`). The \
             target at {} base seeds: k = 0 is the committed seed ({}), k = 1..{} \
             the derived ones (CONVENTIONS.md, \"Seeds and determinism\"). For \
             each statistic with a quoted standard error, `ratio` = \
             sqrt(chi2/dof) of the seeds' values about their weighted mean, in \
             units of the quoted errors (about 1 when they are right), chi2 on \
             dof = {} and `p` its upper tail.\n",
            self.target,
            self.quality,
            self.replicas
                .map(|r| format!(", {r} replicas a seed"))
                .unwrap_or_default(),
            self.code_version,
            self.seeds.len(),
            self.files.first().map(String::as_str).unwrap_or("?"),
            self.further_seeds(),
            self.further_seeds(),
        );
        let _ = writeln!(
            md,
            "- rms ratio over the {} headline statistics: {}",
            head.len(),
            fmt_ratio(rms_ratio(head.iter().copied()))
        );
        let _ = writeln!(
            md,
            "- rms ratio over all {n} statistics with an error: {}",
            fmt_ratio(rms_ratio(&self.statistics))
        );
        let dof = self.further_seeds() as f64;
        let _ = writeln!(
            md,
            "- p < {EXCEPTION_P}: {below} of {n} ({:.1} expected by chance); \
             exceptions (p < {EXCEPTION_P} or ratio > {EXCEPTION_RATIO}): {} ({:.1} expected \
             by chance on {dof} degrees of freedom)",
            EXCEPTION_P * n as f64,
            exceptions.len(),
            exception_probability(dof) * n as f64
        );
        if let Some(r) = self.replicas.filter(|&r| r > 3) {
            let r = r as f64;
            let _ = writeln!(
                md,
                "- an error from the spread of {r} Gaussian replicas is itself uncertain: \
                 the rms ratio of a right error is then about sqrt((n-1)/(n-3)) = {:.2} \
                 (a z-score or chi-squared per degree of freedom, quoted at its exact \
                 spread, expects 1)",
                ((r - 1.0) / (r - 3.0)).sqrt()
            );
        }
        if !self.undefined.is_empty() {
            let _ = writeln!(
                md,
                "- no scatter (an error zero or undefined at some seed): {}",
                self.undefined
                    .iter()
                    .map(|s| format!("`{s}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        for (title, rows) in [
            ("Headline statistics", head),
            ("Exceptions (p < 0.05 or ratio > 1.3)", exceptions),
        ] {
            let _ = writeln!(md, "\n## {title}\n");
            if rows.is_empty() {
                let _ = writeln!(md, "None.");
                continue;
            }
            let _ = writeln!(
                md,
                "| statistic | weighted mean | rms quoted error | ratio | chi2 / dof | p |"
            );
            let _ = writeln!(md, "|---|---|---|---|---|---|");
            for r in rows {
                let _ = writeln!(
                    md,
                    "| `{}` | {:.6} | {:.2e} | {} | {:.2} / {} | {:.3} |",
                    r.name,
                    r.scatter.weighted_mean,
                    r.typical_stderr(),
                    fmt_ratio(r.scatter.ratio),
                    r.scatter.chi2,
                    r.scatter.dof,
                    r.scatter.p
                );
            }
        }
        md
    }

    /// Writes `<id>.calibration.{yaml,md}` to `dir`, each atomically.
    pub fn write(&self, dir: &Path) -> Result<()> {
        for (path, bytes) in [
            (
                table_path(dir, &self.target),
                serde_yaml_ng::to_string(self)?.into_bytes(),
            ),
            (
                markdown_path(dir, &self.target),
                self.markdown().into_bytes(),
            ),
        ] {
            write_atomic(&path, &bytes).with_context(|| format!("writing {}", path.display()))?;
        }
        Ok(())
    }
}

/// The chance that a statistic with right errors is an exception on `dof`
/// degrees of freedom: `P(chi2 > min(q_0.95, 1.3^2 dof))`, the larger of
/// the two criteria's chances.
pub fn exception_probability(dof: f64) -> f64 {
    let by_ratio = ChiSquared::new(dof).map_or(f64::NAN, |c| c.sf(EXCEPTION_RATIO.powi(2) * dof));
    by_ratio.max(EXCEPTION_P)
}

fn fmt_ratio(r: f64) -> String {
    format!("{r:.2}")
}

/// The calibration of target `id` stored in `dir` (`<id>.calibration.yaml`).
pub fn load(dir: &Path, id: &str) -> Result<Calibration> {
    let path = table_path(dir, id);
    let text =
        std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    serde_yaml_ng::from_str(&text).with_context(|| format!("parsing {}", path.display()))
}

/// Reads the summary at `path`.
fn read_summary(path: &Path) -> Result<Summary> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    serde_yaml_ng::from_str(&text).with_context(|| format!("parsing {}", path.display()))
}

/// A calibration to make: a target, at a quality, over `seeds` further seeds.
pub struct Request<'a> {
    /// Project root: the committed scene and `figures/`.
    pub root: &'a Path,
    /// The target.
    pub target: &'static Target,
    /// Quality of every run.
    pub quality: Quality,
    /// `K`: further seeds, `1..=MAX_SEEDS`.
    pub seeds: u64,
    /// Output directory.
    pub out: &'a Path,
    /// Recompute the committed seed into `<out>/seed_0/` when
    /// `figures/<id>.summary.yaml` is not from this code and quality.
    pub rerun_committed: bool,
    /// Only the further seeds `k` with `(k - 1) % M == K` of shard `(K, M)`.
    pub shard: Option<(u64, u64)>,
}

/// What happened to one seed of a calibration.
#[derive(Clone, Debug)]
pub enum Event {
    /// The committed summary was read.
    Committed { path: PathBuf },
    /// The committed summary is not from this code or quality: the
    /// committed seed is recomputed (on request).
    Recompute { why: String },
    /// A summary from this code, quality and seed was there already.
    Skipped { k: u64, seed: u64, path: PathBuf },
    /// A summary was there from other code or another seed or quality, and
    /// is being recomputed.
    Stale { k: u64, path: PathBuf, why: String },
    /// A run was made and its summary written.
    Computed {
        k: u64,
        seed: u64,
        seconds: f64,
        path: PathBuf,
    },
    /// The table waits for seeds that are not computed (another shard's).
    Waiting { missing: Vec<u64> },
    /// The table was written.
    Written { yaml: PathBuf, markdown: PathBuf },
}

/// One seed's run: its number, the effective scene and where its summary goes.
struct SeedRun {
    k: u64,
    seed: u64,
    /// `--set seed=...` for `k >= 1`; none for a recomputed `k = 0`.
    overrides: Vec<String>,
    scene_text: String,
    path: PathBuf,
}

/// A checked request: everything a run needs, found before anything runs.
pub struct Prepared<'a> {
    request: Request<'a>,
    /// The committed summary (`k = 0`), or why it is not usable (and is
    /// recomputed into `seed_0/`).
    committed: Result<(PathBuf, Summary), String>,
    runs: Vec<SeedRun>,
}

/// The committed scene's file, relative to the root (for summaries, which
/// must not record a machine's path).
fn scene_file(id: &str) -> PathBuf {
    scene::path(Path::new(""), id)
}

/// Why the summary at `path` is not the run of `id` at `quality`, seed
/// `seed` with `overrides` by this code, if it is not.
fn mismatch(
    s: &Summary,
    id: &str,
    quality: Quality,
    seed: u64,
    overrides: &[String],
) -> Option<String> {
    let here = provenance::code_version();
    if s.target != id {
        Some(format!("it is of target {}", s.target))
    } else if s.quality != quality {
        Some(format!("it is at {} quality, not {quality}", s.quality))
    } else if s.seed != seed || s.overrides != overrides {
        Some(format!(
            "it has seed {} and overrides {:?}, not seed {seed} and {:?}",
            s.seed, s.overrides, overrides
        ))
    } else if !provenance::same_code(&s.code_version, &here) {
        Some(format!(
            "it was made by code {}, this binary is {here}",
            s.code_version
        ))
    } else {
        None
    }
}

/// Checks a request before anything runs: the scene of every seed is
/// valid, the committed summary is usable (or will be recomputed), and the
/// output directory is writable.
pub fn prepare(request: Request<'_>) -> Result<Prepared<'_>> {
    let t = request.target;
    let id = t.id;
    if !(1..=MAX_SEEDS).contains(&request.seeds) {
        bail!(
            "--seeds {}: allowed 1..={MAX_SEEDS} further seeds",
            request.seeds
        );
    }
    let file = scene::path(request.root, id);
    let text = scene::read(&file)?;
    let base = t.load(&text, &file)?.replica_set(request.quality).seed;
    let figures = request
        .root
        .join("figures")
        .join(format!("{id}.summary.yaml"));
    let committed = match read_summary(&figures) {
        Ok(s) => match mismatch(&s, id, request.quality, base, &[]) {
            None if s.scene.is_none() => Ok((figures.clone(), s)),
            None => Err(format!("it is of the scene {:?}", s.scene)),
            Some(why) => Err(why),
        },
        Err(e) => Err(format!("{e:#}")),
    };
    let mut runs = Vec::new();
    let committed = match committed {
        Ok(c) => Ok(c),
        Err(why) if request.rerun_committed => {
            runs.push(SeedRun {
                k: 0,
                seed: base,
                overrides: Vec::new(),
                scene_text: text.clone(),
                path: summary_path(request.out, 0, id),
            });
            Err(format!("{}: {why}", figures.display()))
        }
        Err(why) => bail!(
            "{}: not usable as seed 0 of the calibration: {why}; run `repro run {id} --quality {}` \
             (`make figures`) first, or pass --rerun-committed to recompute the committed seed into {}",
            figures.display(),
            request.quality,
            summary_path(request.out, 0, id).display()
        ),
    };
    for k in 1..=request.seeds {
        if let Some((i, m)) = request.shard
            && (k - 1) % m != i
        {
            continue;
        }
        let seed = seed(base, k);
        let set = overrides::Override::parse(&format!("seed={seed}"))?;
        let effective = overrides::apply(&text, std::slice::from_ref(&set))
            .with_context(|| format!("{}: applying --set seed={seed}", file.display()))?;
        t.load(&effective, &file)?;
        runs.push(SeedRun {
            k,
            seed,
            overrides: vec![set.text().to_string()],
            scene_text: effective,
            path: summary_path(request.out, k, id),
        });
    }
    // Writable: a probe in every directory a summary will go to.
    let mut dirs: Vec<PathBuf> = vec![request.out.to_path_buf()];
    dirs.extend(
        runs.iter()
            .filter_map(|r| r.path.parent().map(Path::to_path_buf)),
    );
    for dir in dirs {
        let probe = dir.join(format!(".probe-{}", std::process::id()));
        std::fs::create_dir_all(&dir)
            .and_then(|()| write_atomic(&probe, b""))
            .and_then(|()| std::fs::remove_file(&probe))
            .with_context(|| format!("--out {}: not writable", dir.display()))?;
    }
    Ok(Prepared {
        request,
        committed,
        runs,
    })
}

impl Prepared<'_> {
    /// The target's id.
    pub fn id(&self) -> &'static str {
        self.request.target.id
    }

    /// Runs every seed not already done (each through [`Target::run`],
    /// exactly as `repro run` would with `--set seed=...`), writing each
    /// summary as soon as it is done, then writes the table when every
    /// seed's summary is there. `progress` makes the bar of a run;
    /// `on` hears of every seed.
    pub fn run(
        self,
        progress: impl Fn(u64) -> ProgressBar,
        mut on: impl FnMut(Event),
    ) -> Result<Option<Calibration>> {
        let req = &self.request;
        let (t, id) = (req.target, req.target.id);
        if let Err(why) = &self.committed {
            on(Event::Recompute { why: why.clone() });
        }
        for run in &self.runs {
            if let Ok(s) = read_summary(&run.path) {
                match mismatch(&s, id, req.quality, run.seed, &run.overrides) {
                    None => {
                        on(Event::Skipped {
                            k: run.k,
                            seed: run.seed,
                            path: run.path.clone(),
                        });
                        continue;
                    }
                    Some(why) => on(Event::Stale {
                        k: run.k,
                        path: run.path.clone(),
                        why,
                    }),
                }
            }
            let start = Instant::now();
            let ctx = RunContext {
                scene_file: scene_file(id),
                scene_text: run.scene_text.clone(),
                quality: req.quality,
                progress: progress(run.k),
                overrides: run.overrides.clone(),
                custom: run.k != 0,
            };
            let out = t.run(&ctx);
            ctx.progress.finish_and_clear();
            let summary = out?.summary;
            write_atomic(&run.path, serde_yaml_ng::to_string(&summary)?.as_bytes())
                .with_context(|| format!("writing {}", run.path.display()))?;
            on(Event::Computed {
                k: run.k,
                seed: run.seed,
                seconds: start.elapsed().as_secs_f64(),
                path: run.path.clone(),
            });
        }
        // The table: every seed's summary, from this code.
        let mut summaries = Vec::new();
        let mut missing = Vec::new();
        match &self.committed {
            Ok((path, s)) => {
                on(Event::Committed { path: path.clone() });
                summaries.push((relative(req.root, path), s.clone()));
            }
            Err(_) => {
                let path = summary_path(req.out, 0, id);
                summaries.push((relative(req.root, &path), read_summary(&path)?));
            }
        }
        let base = summaries[0].1.seed;
        for k in 1..=req.seeds {
            let path = summary_path(req.out, k, id);
            if !path.is_file() {
                missing.push(k);
                continue;
            }
            let s = read_summary(&path)?;
            let set = format!("seed={}", seed(base, k));
            if let Some(why) = mismatch(&s, id, req.quality, seed(base, k), &[set]) {
                bail!(
                    "{}: {why}; rerun its shard (or the whole calibration) so that one table \
                     mixes no code versions, seeds or qualities",
                    path.display()
                );
            }
            summaries.push((relative(req.root, &path), s));
        }
        if !missing.is_empty() {
            on(Event::Waiting { missing });
            return Ok(None);
        }
        let calibration = Calibration::of(&summaries)?;
        calibration.write(req.out)?;
        on(Event::Written {
            yaml: table_path(req.out, id),
            markdown: markdown_path(req.out, id),
        });
        Ok(Some(calibration))
    }
}

/// `path` relative to `root` where it lies below it, for the table's record
/// of its files.
fn relative(root: &Path, path: &Path) -> String {
    path.strip_prefix(root)
        .unwrap_or(path)
        .display()
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::Statistic;
    use crate::stats::Estimate;

    fn summary(seed: u64, code: &str, values: &[(f64, f64)]) -> Summary {
        Summary {
            target: "fig4".into(),
            quality: Quality::Quick,
            seed,
            seeds: String::new(),
            code_version: code.into(),
            replicas: Some(4),
            scene: None,
            overrides: Vec::new(),
            geometry: Default::default(),
            statistics: vec![
                Statistic::new(
                    "x",
                    Estimate {
                        value: values[0].0,
                        stderr: values[0].1,
                    },
                )
                .headline(),
                Statistic::new("exact", Estimate::exact(1.0)),
                Statistic::new(
                    "y",
                    Estimate {
                        value: values[1].0,
                        stderr: values[1].1,
                    },
                ),
            ],
        }
    }

    #[test]
    fn a_table_from_hand_made_summaries() {
        let code = "0.1.0+abc.src-00ff";
        let s = [
            summary(1, code, &[(1.0, 1.0), (0.0, 0.1)]),
            summary(2, "0.1.0+def.src-00ff", &[(4.0, 2.0), (0.0, f64::NAN)]),
            summary(3, code, &[(3.0, 1.0), (0.0, 0.1)]),
        ];
        let files: Vec<(String, Summary)> = s
            .iter()
            .enumerate()
            .map(|(k, s)| (format!("seed_{k}"), s.clone()))
            .collect();
        let c = Calibration::of(&files).unwrap();
        assert_eq!(c.seeds, [1, 2, 3]);
        assert_eq!(c.statistics.len(), 1, "exact skipped, y undefined");
        assert_eq!(c.undefined, ["y"]);
        let x = c.get("x").unwrap();
        assert!((x.scatter.chi2 - 26.0 / 9.0).abs() < 1e-14);
        assert!(x.headline && !x.exception());
        assert!((rms_ratio(c.headline()) - (13.0f64 / 9.0).sqrt()).abs() < 1e-14);
        let md = c.markdown();
        assert!(md.contains("| `x` | 2.222222 |"), "{md}");
        let back: Calibration =
            serde_yaml_ng::from_str(&serde_yaml_ng::to_string(&c).unwrap()).unwrap();
        assert_eq!(back, c);
    }

    #[test]
    fn the_chance_of_an_exception() {
        // On 2 degrees of freedom the upper tail is exp(-chi2/2).
        assert!((exception_probability(2.0) - (-1.69f64).exp()).abs() < 1e-12);
        // On many, p < 0.05 is the looser criterion.
        assert_eq!(exception_probability(64.0), EXCEPTION_P);
    }

    #[test]
    fn mixed_code_is_refused_naming_the_files() {
        let files = vec![
            (
                "a.yaml".to_string(),
                summary(1, "0.1.0+abc.src-00ff", &[(1.0, 1.0), (0.0, 0.1)]),
            ),
            (
                "b.yaml".to_string(),
                summary(2, "0.1.0+abc.src-0abc", &[(1.0, 1.0), (0.0, 0.1)]),
            ),
        ];
        let e = Calibration::of(&files).unwrap_err().to_string();
        assert!(e.contains("b.yaml") && e.contains("a.yaml"), "{e}");
    }

    #[test]
    fn calibration_seeds_are_distinct_from_the_base_and_each_other() {
        let base = 2007103210;
        assert_eq!(seed(base, 0), base);
        let all: std::collections::BTreeSet<u64> = (0..=MAX_SEEDS).map(|k| seed(base, k)).collect();
        assert_eq!(all.len(), MAX_SEEDS as usize + 1);
        assert_ne!(seed(base, 1), crate::pipeline::sweep::point_seed(base, 1));
    }
}
