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

/// Why `dir`'s outputs of `stamp`'s target must be rebuilt, or `None` when
/// it holds every output made under the same key. The reason names the
/// first input of the key that changed, in the order a user edits them.
pub fn stale(dir: &Path, stamp: &Stamp) -> Option<String> {
    let file = path(dir, &stamp.target);
    let stored = match std::fs::read_to_string(&file) {
        Err(_) => return Some(format!("no key {} (never built here)", file.display())),
        Ok(text) => match serde_yaml_ng::from_str::<Stamp>(&text) {
            Ok(s) => s,
            Err(_) => return Some(format!("the key {} is unreadable", file.display())),
        },
    };
    let why = if stored.key == stamp.key {
        None
    } else if stored.target != stamp.target {
        Some(format!("the key is of target {}", stored.target))
    } else if stored.quality != stamp.quality {
        Some(format!(
            "the quality changed ({} -> {})",
            stored.quality, stamp.quality
        ))
    } else if stored.seed != stamp.seed {
        Some(format!(
            "the seed changed ({} -> {})",
            stored.seed, stamp.seed
        ))
    } else if stored.scene_hash != stamp.scene_hash {
        Some(format!(
            "the scene changed (scene hash {} -> {}; a `--set` counts as a change)",
            stored.scene_hash, stamp.scene_hash
        ))
    } else if stored.code != stamp.code {
        Some(format!(
            "the code changed ({} -> {}: a build input differs)",
            stored.code, stamp.code
        ))
    } else {
        Some("the key's recipe changed".to_string())
    };
    why.or_else(|| {
        TargetOutput::FILES
            .iter()
            .find(|ext| !TargetOutput::file(dir, &stamp.target, ext).is_file())
            .map(|ext| format!("{}.{ext} is missing", stamp.target))
    })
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

    #[test]
    fn a_stale_key_names_the_input_that_changed() {
        let dir = std::env::temp_dir().join(format!("repro-cache-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let base = Stamp::new("fig4", Quality::Quick, 1, "seed: 1\n");
        assert!(stale(&dir, &base).unwrap().contains("never built"));
        std::fs::write(path(&dir, "fig4"), serde_yaml_ng::to_string(&base).unwrap()).unwrap();
        let why = |s: &Stamp| stale(&dir, s).unwrap();
        assert!(why(&base).contains("fig4.png is missing"), "{}", why(&base));
        for ext in TargetOutput::FILES {
            std::fs::write(TargetOutput::file(&dir, "fig4", ext), "").unwrap();
        }
        assert_eq!(stale(&dir, &base), None);
        let paper = Stamp::new("fig4", Quality::Paper, 1, "seed: 1\n");
        assert!(why(&paper).contains("quality changed (quick -> paper)"));
        let seed = Stamp::new("fig4", Quality::Quick, 2, "seed: 2\n");
        assert!(why(&seed).contains("seed changed (1 -> 2)"));
        let scene = Stamp::new("fig4", Quality::Quick, 1, "seed: 1\nx: 2\n");
        assert!(why(&scene).contains("scene changed"));
        let code = Stamp {
            key: "k".into(),
            code: "0.1.0+src-other".into(),
            ..base.clone()
        };
        assert!(why(&code).contains("code changed ("), "{}", why(&code));
        assert!(why(&code).contains(" -> 0.1.0+src-other"), "{}", why(&code));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
