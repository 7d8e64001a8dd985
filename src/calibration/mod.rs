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
//! A sharded study too long to rerun at further seeds is calibrated from
//! its own replicas instead, split into independent groups (module `groups`).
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

use crate::output::Summary;
use crate::seeds;
use anyhow::{Context, Result};
use std::path::{Path, PathBuf};

mod groups;
mod markdown;
mod run;
mod table;

pub use groups::{Groups, calibrate as calibrate_groups, group_path};
pub use run::{Event, Prepared, Request, prepare};
pub use table::{Calibration, EXCEPTION_P, EXCEPTION_RATIO, Row, exception_probability, rms_ratio};

/// The largest number of further seeds `--seeds` accepts.
pub const MAX_SEEDS: u64 = 64;

/// Further seeds when `--seeds` is not given.
pub const DEFAULT_SEEDS: u64 = 7;

/// The first coordinate of the calibration seeds' path below the base
/// seed: apart from the sweep points' `2^32 - 1`, and above any position a
/// scene list can have, so no calibration seed is another stream's.
const SEED_TAG: u64 = u32::MAX as u64 - 1;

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

/// The calibration of target `id` stored in `dir` (`<id>.calibration.yaml`).
pub fn load(dir: &Path, id: &str) -> Result<Calibration> {
    let path = table_path(dir, id);
    let text =
        std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    serde_yaml_ng::from_str(&text).with_context(|| format!("parsing {}", path.display()))
}

/// `path` relative to `root` where it lies below it, for the table's record
/// of its files.
fn relative(root: &Path, path: &Path) -> String {
    path.strip_prefix(root)
        .unwrap_or(path)
        .display()
        .to_string()
}

/// Reads the summary at `path`.
fn read_summary(path: &Path) -> Result<Summary> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    serde_yaml_ng::from_str(&text).with_context(|| format!("parsing {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calibration_seeds_are_distinct_from_the_base_and_each_other() {
        let base = 2007103210;
        assert_eq!(seed(base, 0), base);
        let all: std::collections::BTreeSet<u64> = (0..=MAX_SEEDS).map(|k| seed(base, k)).collect();
        assert_eq!(all.len(), MAX_SEEDS as usize + 1);
        assert_ne!(seed(base, 1), crate::pipeline::sweep::point_seed(base, 1));
    }
}
