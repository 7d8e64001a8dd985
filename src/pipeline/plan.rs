//! The plan of `repro run`: which targets on which effective scenes, which
//! replicas, which points of a sweep, and where every output goes. The
//! command line reads its arguments into a [`Request`] and hands it here
//! once; [`plan`] reads each scene once, applies the overrides, validates
//! every run with its output directory and returns the [`Plan`], so that a
//! bad scene, override or replica range is reported before a file is
//! written and the project root goes no further down than this module.

use super::{partial, sweep};
use crate::scene::overrides::{self, Override, Sweep};
use crate::scene::{self, Quality};
use crate::target::{RunContext, Target};
use crate::targets;
use anyhow::{Context, Result, bail};
use indicatif::ProgressBar;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// A target's base scene: the file it is read from and its text.
#[derive(Clone)]
pub struct Base {
    /// The target.
    pub target: &'static Target,
    /// The scene file.
    pub file: PathBuf,
    /// Its text (before overrides).
    pub text: String,
}

impl Base {
    /// The committed scene of `target`, `paper/scenes/<id>.yaml` below `root`.
    pub fn committed(root: &Path, target: &'static Target) -> Result<Self> {
        let file = scene::path(root, target.id);
        let text = scene::read(&file)?;
        Ok(Self { target, file, text })
    }

    /// The scene at `file` with its target, which the ids named (none, or
    /// that target's) must agree with.
    pub fn from_file(file: &Path, ids: &[String]) -> Result<Self> {
        let text = scene::read(file)?;
        let target = target_of(file, &text)?;
        match ids {
            [] => {}
            [id] if id == target.id => {}
            [id] => bail!(
                "--scene {}: field `target` is `{}`, not the `{id}` named (a scene file belongs to one target)",
                file.display(),
                target.id
            ),
            _ => bail!("--scene reads one target's scene: name at most that target"),
        }
        Ok(Self {
            target,
            file: file.to_path_buf(),
            text,
        })
    }

    /// The context of this scene with `overrides` at `quality`, validated
    /// (every error a scene file can have is reported here).
    pub fn context(
        &self,
        root: &Path,
        overrides: &[Override],
        quality: Quality,
        progress: ProgressBar,
    ) -> Result<RunContext> {
        context(root, self, overrides, quality, progress)
    }
}

/// The `target:` of the scene file at `path`.
fn target_of(path: &Path, text: &str) -> Result<&'static Target> {
    let tree: serde_yaml_ng::Value = serde_yaml_ng::from_str(text)
        .map_err(|e| scene::SceneError::Parse(path.into(), e.to_string()))?;
    let Some(id) = tree.get("target").and_then(|t| t.as_str()) else {
        bail!(
            "{}: invalid scene: no `target` (one of: {})",
            path.display(),
            targets::TARGETS
                .iter()
                .map(|t| t.id)
                .collect::<Vec<_>>()
                .join(", ")
        );
    };
    targets::find(id).with_context(|| format!("--scene {}: field `target`", path.display()))
}

/// The context of `base` with `overrides`, validated: every error a scene
/// file can have is reported here, before anything is written. It is
/// `custom` when the effective scene is not the committed one.
fn context(
    root: &Path,
    base: &Base,
    overrides: &[Override],
    quality: Quality,
    progress: ProgressBar,
) -> Result<RunContext> {
    let (target, file) = (base.target, &base.file);
    let effective = overrides::apply(&base.text, overrides)
        .with_context(|| format!("{}: applying the overrides", file.display()))?;
    // Errors name the file and the overrides: their line numbers are those
    // of the effective scene.
    let shown = if overrides.is_empty() {
        file.clone()
    } else {
        let list: Vec<&str> = overrides.iter().map(Override::text).collect();
        PathBuf::from(format!(
            "{} with --set {}",
            file.display(),
            list.join(" --set ")
        ))
    };
    target.load(&effective, &shown)?;
    let committed = scene::read(&scene::path(root, target.id)).ok();
    Ok(RunContext {
        scene_file: file.clone(),
        custom: committed.as_deref() != Some(effective.as_str()),
        scene_text: effective,
        quality,
        progress,
        overrides: overrides.iter().map(|o| o.text().to_string()).collect(),
    })
}

/// What the command line asks of a run, as data.
pub struct Request<'a> {
    /// The project root.
    pub root: &'a Path,
    /// The base scene of every target to run.
    pub bases: Vec<Base>,
    /// Quality profile.
    pub quality: Quality,
    /// `--set`, in order.
    pub overrides: Vec<Override>,
    /// `--sweep`.
    pub sweep: Option<Sweep>,
    /// `--out`.
    pub out: Option<PathBuf>,
    /// `--replicas`.
    pub replicas: Option<Range<u64>>,
    /// `--shard K/M`.
    pub shard: Option<(u64, u64)>,
    /// The progress bar of a run of the target named.
    pub progress: &'a dyn Fn(&str) -> ProgressBar,
}

/// One run to make: a target on its effective scene, where it goes, and
/// for a partial run the replicas it computes.
pub struct Run {
    /// The target.
    pub target: &'static Target,
    /// Its effective scene.
    pub ctx: RunContext,
    /// The output directory.
    pub out: PathBuf,
    /// The replicas of a partial run (`--replicas`, `--shard`); `None` for
    /// a whole run.
    pub replicas: Option<Range<u64>>,
}

/// A sweep: its key and values, its directory, and whether its field is a
/// list (swept as a one-element list).
pub struct SweepPlan {
    /// The swept field and values.
    pub sweep: Sweep,
    /// The directory of the sweep's table and figure; its points go below.
    pub top: PathBuf,
    /// Whether the field is a list.
    pub list: bool,
}

/// Every run the request asks for, in order, and the sweep they make.
pub struct Plan {
    /// The runs.
    pub runs: Vec<Run>,
    /// The sweep, when `--sweep` was given: run `k` is its point `k`.
    pub sweep: Option<SweepPlan>,
}

impl Request<'_> {
    /// Where a run goes: `--out`, else `figures/` for the committed scene,
    /// else `runs/<id><tag>-<hash of the effective scene>/`, so that a
    /// custom scene never writes into `figures/` by accident.
    pub fn out_dir(&self, id: &str, ctx: &RunContext, tag: &str) -> PathBuf {
        match &self.out {
            Some(dir) => dir.clone(),
            None if !ctx.custom && tag.is_empty() => self.root.join("figures"),
            None => {
                let hash = partial::scene_hash(&ctx.scene_text);
                self.root
                    .join("runs")
                    .join(format!("{id}{tag}-{}", &hash[..8]))
            }
        }
    }

    /// The context of `base` with the request's overrides and `more`.
    pub fn context(&self, base: &Base, more: &[Override]) -> Result<RunContext> {
        let mut list = self.overrides.clone();
        list.extend_from_slice(more);
        context(
            self.root,
            base,
            &list,
            self.quality,
            (self.progress)(base.target.id),
        )
    }

    /// Where a sweep goes: `--out`, else `runs/<id>-sweep-<key>-<hash>/`,
    /// the hash covering the base scene and the swept values.
    fn sweep_dir(&self, id: &str, base: &RunContext, sw: &Sweep) -> PathBuf {
        match &self.out {
            Some(dir) => dir.clone(),
            None => {
                let hash = partial::scene_hash(&format!("{}\n{:?}", base.scene_text, sw.values));
                self.root
                    .join("runs")
                    .join(format!("{id}-sweep-{}-{}", sw.key(), &hash[..8]))
            }
        }
    }

    /// The replicas `--replicas` and `--shard` select of `target` on `ctx`,
    /// `None` for a whole run.
    fn replicas(&self, target: &Target, ctx: &RunContext) -> Result<Option<Range<u64>>> {
        if self.replicas.is_none() && self.shard.is_none() {
            return Ok(None);
        }
        let set = target.replicas(ctx)?;
        partial::select(
            target.id,
            self.quality,
            set.count,
            self.replicas.clone(),
            self.shard,
        )
        .map(Some)
    }

    /// The points of a sweep of `base` (whose context is `ctx`): one run
    /// each, each with a seed of its own.
    fn sweep_points(
        &self,
        base: &Base,
        ctx: &RunContext,
        sw: &Sweep,
    ) -> Result<(Vec<Run>, SweepPlan)> {
        let t = base.target;
        let list = sw.check_numeric(&ctx.scene_text)?;
        let seed = t
            .load(&ctx.scene_text, &base.file)?
            .replica_set(self.quality)
            .seed;
        let key = sw.key();
        let top = self.sweep_dir(t.id, ctx, sw);
        let mut runs = Vec::new();
        for k in 0..sw.values.len() {
            let point = [
                sw.point(k, list),
                Override::parse(&format!("seed={}", sweep::point_seed(seed, k)))?,
            ];
            let ctx = self
                .context(base, &point)
                .with_context(|| format!("sweep point {key}={}", sw.values[k]))?;
            runs.push(Run {
                target: t,
                replicas: self.replicas(t, &ctx)?,
                ctx,
                out: top.join(format!("{key}_{}", sw.values[k])),
            });
        }
        let plan = SweepPlan {
            sweep: sw.clone(),
            top,
            list,
        };
        Ok((runs, plan))
    }
}

/// Every run the request asks for, each validated with its output
/// directory, before anything runs.
pub fn plan(req: &Request<'_>) -> Result<Plan> {
    if req.sweep.is_some() && req.bases.len() != 1 {
        bail!("--sweep runs one target: name exactly one");
    }
    let mut runs = Vec::new();
    let mut sweep_plan = None;
    for base in &req.bases {
        let ctx = req.context(base, &[])?;
        match &req.sweep {
            None => runs.push(Run {
                target: base.target,
                replicas: req.replicas(base.target, &ctx)?,
                out: req.out_dir(base.target.id, &ctx, ""),
                ctx,
            }),
            Some(sw) => {
                let (points, sp) = req.sweep_points(base, &ctx, sw)?;
                runs.extend(points);
                sweep_plan = Some(sp);
            }
        }
    }
    Ok(Plan {
        runs,
        sweep: sweep_plan,
    })
}
