//! `repro scene`: the effective scene of a target, after `--scene` and
//! `--set`, validated, with every key's meaning and allowed values.

use super::run::context;
use anyhow::{Context, Result, bail};
use clap::Args;
use repro::scene::overrides::Override;
use repro::scene::{self, Quality, keys};
use repro::targets;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Args)]
pub(crate) struct SceneArgs {
    /// Target id (see `repro list`); optional with --scene.
    id: Option<String>,
    /// Read the scene from FILE instead of paper/scenes/<id>.yaml.
    #[arg(long, value_name = "FILE")]
    scene: Option<PathBuf>,
    /// Override a scene field, as for `repro run` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
}

pub(crate) fn show(root: &Path, a: &SceneArgs) -> Result<ExitCode> {
    let sets = a
        .sets
        .iter()
        .map(|s| Override::parse(s))
        .collect::<Result<Vec<_>, _>>()?;
    let (file, text) = match (&a.scene, &a.id) {
        (Some(f), _) => (f.clone(), scene::read(f)?),
        (None, Some(id)) => {
            let p = scene::path(root, targets::find(id)?.id);
            let t = scene::read(&p)?;
            (p, t)
        }
        (None, None) => bail!("name a target or give --scene FILE"),
    };
    let tree: serde_yaml_ng::Value = serde_yaml_ng::from_str(&text)
        .map_err(|e| scene::SceneError::Parse(file.clone(), e.to_string()))?;
    let id = tree
        .get("target")
        .and_then(|t| t.as_str())
        .with_context(|| format!("{}: no `target`", file.display()))?;
    let target = targets::find(id)?;
    if let Some(named) = &a.id
        && named != id
    {
        bail!(
            "--scene {}: field `target` is `{id}`, not the `{named}` named",
            file.display()
        );
    }
    let ctx = context(root, target, &file, &text, &sets, Quality::Paper)?;
    println!(
        "# The effective scene of `{id}` ({}{}), validated.",
        file.display(),
        if sets.is_empty() {
            String::new()
        } else {
            format!(
                " with --set {}",
                sets.iter()
                    .map(Override::text)
                    .collect::<Vec<_>>()
                    .join(" --set ")
            )
        }
    );
    println!("{}", ctx.scene_text.trim_end());
    println!("\n# Every key: value; meaning; allowed values.");
    for (key, value) in keys::leaves(&ctx.scene_text)? {
        let (meaning, allowed) =
            keys::lookup(&key).unwrap_or(("(undocumented)", "see the scene's schema"));
        println!("{key} = {value}\n    {meaning}; allowed: {allowed}");
    }
    Ok(ExitCode::SUCCESS)
}
