//! `repro scene`: the effective scene of a target, after `--scene` and
//! `--set`, validated, with every key's meaning and allowed values.

use anyhow::{Result, bail};
use clap::Args;
use indicatif::ProgressBar;
use repro::pipeline::plan::Base;
use repro::scene::overrides::Override;
use repro::scene::{Quality, keys};
use repro::targets;
use std::io::Write;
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
    let ids: Vec<String> = a.id.iter().cloned().collect();
    let base = match (&a.scene, &a.id) {
        (Some(f), _) => Base::from_file(f, &ids)?,
        (None, Some(id)) => Base::committed(root, targets::find(id)?)?,
        (None, None) => bail!("name a target or give --scene FILE"),
    };
    let (id, file) = (base.target.id, &base.file);
    let ctx = base.context(root, &sets, Quality::Paper, ProgressBar::hidden())?;
    let mut out = format!(
        "# The effective scene of `{id}` ({}{}), validated.\n",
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
    out.push_str(ctx.scene_text.trim_end());
    out.push_str("\n\n# Every key: value; meaning; allowed values.\n");
    for (key, value) in keys::leaves(&ctx.scene_text)? {
        let (meaning, allowed) =
            keys::lookup(&key).unwrap_or(("(undocumented)", "see the scene's schema".into()));
        out.push_str(&format!(
            "{key} = {value}\n    {meaning}; allowed: {allowed}\n"
        ));
    }
    // A reader that stops early (`| head`) is not an error.
    match std::io::stdout().write_all(out.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => return Err(e.into()),
        _ => {}
    }
    Ok(ExitCode::SUCCESS)
}
