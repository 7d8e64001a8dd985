//! The reruns of a calibration: a request checked before anything runs,
//! then every seed not already done, then the table once every seed's
//! summary is there.

use super::table::Calibration;
use super::{MAX_SEEDS, markdown_path, read_summary, relative, seed, summary_path, table_path};
use crate::output::{Summary, write_atomic};
use crate::provenance;
use crate::scene::{self, Quality, overrides};
use crate::target::{RunContext, Target};
use anyhow::{Context, Result, bail};
use indicatif::ProgressBar;
use std::path::{Path, PathBuf};
use std::time::Instant;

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
    let committed = committed_summary(&figures, id, request.quality, base);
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
    writable(request.out, &runs)?;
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
        let id = req.target.id;
        if let Err(why) = &self.committed {
            on(Event::Recompute { why: why.clone() });
        }
        for run in &self.runs {
            self.run_seed(run, &progress, &mut on)?;
        }
        let Some(summaries) = self.summaries(&mut on)? else {
            return Ok(None);
        };
        let calibration = Calibration::of(&summaries)?;
        calibration.write(req.out)?;
        on(Event::Written {
            yaml: table_path(req.out, id),
            markdown: markdown_path(req.out, id),
        });
        Ok(Some(calibration))
    }

    /// Runs one seed unless a summary from this code, quality and seed is
    /// there already, and writes its summary.
    fn run_seed(
        &self,
        run: &SeedRun,
        progress: &impl Fn(u64) -> ProgressBar,
        on: &mut impl FnMut(Event),
    ) -> Result<()> {
        let req = &self.request;
        let (t, id) = (req.target, req.target.id);
        if let Ok(s) = read_summary(&run.path) {
            match mismatch(&s, id, req.quality, run.seed, &run.overrides) {
                None => {
                    on(Event::Skipped {
                        k: run.k,
                        seed: run.seed,
                        path: run.path.clone(),
                    });
                    return Ok(());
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
        Ok(())
    }

    /// Every seed's summary with its file, from this code, or none while
    /// some are missing (another shard's).
    fn summaries(&self, on: &mut impl FnMut(Event)) -> Result<Option<Vec<(String, Summary)>>> {
        let req = &self.request;
        let id = req.target.id;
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
        Ok(Some(summaries))
    }
}

/// The committed summary at `figures` if it is seed 0 of this calibration
/// (this code, quality and base seed, on the committed scene), else why not.
fn committed_summary(
    figures: &Path,
    id: &str,
    quality: Quality,
    base: u64,
) -> Result<(PathBuf, Summary), String> {
    match read_summary(figures) {
        Ok(s) => match mismatch(&s, id, quality, base, &[]) {
            None if s.scene.is_none() => Ok((figures.to_path_buf(), s)),
            None => Err(format!("it is of the scene {:?}", s.scene)),
            Some(why) => Err(why),
        },
        Err(e) => Err(format!("{e:#}")),
    }
}

/// Whether `out` and every directory a summary of `runs` goes to is
/// writable: a probe in each, removed at once.
fn writable(out: &Path, runs: &[SeedRun]) -> Result<()> {
    let mut dirs: Vec<PathBuf> = vec![out.to_path_buf()];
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
    Ok(())
}
