//! Up-to-date outputs: `repro run` (and so `make figures`) skips a target
//! whose outputs in the directory were made from the same scene text (seed
//! included), quality and code. The key is stored beside the outputs as
//! `<dir>/<id>.hash`, written after them; a run removes it before writing,
//! so an interrupted run leaves no key that vouches for half-written
//! outputs.
//!
//! "Same code" is `provenance::source_version`: a hash of the build inputs,
//! so an uncommitted source edit rebuilds, and a commit that touches no
//! build input does not.

use super::fingerprint::Fingerprint;
use super::partial::scene_hash;
use crate::output::write_atomic;
use crate::provenance;
use crate::scene::Quality;
use crate::target::TargetOutput;
use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Version of the key's recipe; changing the recipe changes every key.
const RECIPE: &str = "repro-cache/1";

/// What a target's outputs were made from, and its key.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stamp {
    /// Hash of the fields below.
    pub key: String,
    /// Target id.
    pub target: String,
    /// Quality profile.
    pub quality: Quality,
    /// Base seed (also part of the scene text).
    pub seed: u64,
    /// Hash of the scene text.
    pub scene_hash: String,
    /// `provenance::source_version` of the code.
    pub code: String,
}

impl Stamp {
    /// The stamp of a run of target `id` on `scene_text` by this binary.
    pub fn new(id: &str, quality: Quality, seed: u64, scene_text: &str) -> Self {
        let code = provenance::source_version();
        let key = Fingerprint::new()
            .field(RECIPE.as_bytes())
            .field(id.as_bytes())
            .field(quality.to_string().as_bytes())
            .field(scene_text.as_bytes())
            .field(code.as_bytes())
            .hex();
        Self {
            key,
            target: id.into(),
            quality,
            seed,
            scene_hash: scene_hash(scene_text),
            code,
        }
    }
}

/// The key file of target `id` in `dir`.
pub fn path(dir: &Path, id: &str) -> PathBuf {
    dir.join(format!("{id}.hash"))
}

/// Whether `dir` holds every output of `stamp`'s target, made under the
/// same key.
pub fn up_to_date(dir: &Path, stamp: &Stamp) -> bool {
    let stored = std::fs::read_to_string(path(dir, &stamp.target))
        .ok()
        .and_then(|t| serde_yaml_ng::from_str::<Stamp>(&t).ok());
    stored.is_some_and(|s| s.key == stamp.key)
        && TargetOutput::FILES
            .iter()
            .all(|ext| TargetOutput::file(dir, &stamp.target, ext).is_file())
}

/// Writes `out` to `dir` with its key: key removed, outputs written, key
/// written.
pub fn write(dir: &Path, out: &TargetOutput, stamp: &Stamp) -> Result<()> {
    let key = path(dir, &stamp.target);
    match std::fs::remove_file(&key) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            return Err(e).with_context(|| format!("removing {}", key.display()));
        }
        _ => {}
    }
    write_outputs(dir, out)?;
    write_atomic(&key, serde_yaml_ng::to_string(stamp)?.as_bytes())
        .with_context(|| format!("writing {}", key.display()))
}

/// Writes `<id>.{png,svg,csv,summary.yaml}` of `out` to `dir`, each atomically.
fn write_outputs(dir: &Path, out: &TargetOutput) -> Result<()> {
    let id = &out.summary.target;
    let file = |ext| TargetOutput::file(dir, id, ext);
    crate::render::png(&out.figure, &file("png"))?;
    let svg = crate::render::svg(&out.figure)?;
    let summary = serde_yaml_ng::to_string(&out.summary)?;
    for (ext, bytes) in [
        ("svg", svg.into_bytes()),
        ("csv", out.figure.to_csv()?),
        ("summary.yaml", summary.into_bytes()),
    ] {
        write_atomic(&file(ext), &bytes)
            .with_context(|| format!("writing {}", file(ext).display()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_key_moves_with_scene_quality_and_target() {
        let base = Stamp::new("fig4", Quality::Quick, 1, "seed: 1\n");
        assert_eq!(base, Stamp::new("fig4", Quality::Quick, 1, "seed: 1\n"));
        for other in [
            Stamp::new("fig4", Quality::Quick, 2, "seed: 2\n"),
            Stamp::new("fig4", Quality::Quick, 1, "seed: 1\n\n"),
            Stamp::new("fig4", Quality::Paper, 1, "seed: 1\n"),
            Stamp::new("fig3", Quality::Quick, 1, "seed: 1\n"),
        ] {
            assert_ne!(base.key, other.key, "{other:?}");
        }
    }
}
