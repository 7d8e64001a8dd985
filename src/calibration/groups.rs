//! A sharded run's replicas as independent runs: `repro calibrate <id>
//! --from-parts DIR --groups G`. A run too long to repeat at further seeds
//! (the height study at Lz = 256 costs hours a seed) is made of independent
//! replicas already; split into `G` groups of consecutive replicas, each
//! group aggregated alone is an independent run of `N / G` replicas, and
//! the scatter of the groups against their own quoted errors checks the
//! errors exactly as further seeds would, at no further cost.
//!
//! The records may come from earlier code versions (the shards of a
//! study are kept). So that this binary's aggregation is known to be what
//! the merge's was, the records of every group together must give the
//! committed summary bit for bit, or nothing is written.
//!
//! Layout below the output directory: `<id>.groups/group_<g>.summary.yaml`
//! for `g = 0..G`, then `<id>.calibration.{yaml,md}`.

use super::{Calibration, relative};
use crate::output::{Summary, write_atomic};
use crate::target::{RunContext, Target};
use anyhow::{Context, Result, bail};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// What to calibrate: the merged records of the parts and the committed
/// summary they must reproduce.
pub struct Groups<'a> {
    /// The project root (file names in the table are relative to it).
    pub root: &'a Path,
    /// The target.
    pub target: &'a Target,
    /// The parts' scene, as merged.
    pub context: &'a RunContext,
    /// Every replica's record, replica 0 first.
    pub records: &'a [Value],
    /// The code versions that computed the records.
    pub recorded: &'a [String],
    /// The summary the records must give together (`figures/<id>.summary.yaml`).
    pub committed: &'a Summary,
    /// Groups: at least 2, dividing the replica count, at least 2 replicas each.
    pub groups: u64,
    /// Output directory.
    pub out: &'a Path,
}

/// `<dir>/<id>.groups/group_<g>.summary.yaml`.
pub fn group_path(dir: &Path, id: &str, g: u64) -> PathBuf {
    dir.join(format!("{id}.groups"))
        .join(format!("group_{g}.summary.yaml"))
}

/// The first statistic in which two summaries differ (name, value or error;
/// NaN equal to NaN), or `None` when they agree bit for bit.
fn first_difference(a: &Summary, b: &Summary) -> Option<String> {
    if a.statistics.len() != b.statistics.len() {
        return Some(format!(
            "{} statistics against {}",
            a.statistics.len(),
            b.statistics.len()
        ));
    }
    a.statistics
        .iter()
        .zip(&b.statistics)
        .find(|(x, y)| {
            x.name != y.name
                || x.value.to_bits() != y.value.to_bits()
                || x.stderr.to_bits() != y.stderr.to_bits()
        })
        .map(|(x, y)| {
            format!(
                "`{}` = {} ± {} against `{}` = {} ± {}",
                x.name, x.value, x.stderr, y.name, y.value, y.stderr
            )
        })
}

/// The calibration from the groups, each group's summary written first.
pub fn calibrate(g: &Groups<'_>) -> Result<Calibration> {
    let id = g.target.id;
    let n = g.records.len() as u64;
    if g.groups < 2 || !n.is_multiple_of(g.groups) || n / g.groups < 2 {
        bail!(
            "--groups: {} does not split {n} replicas into at least 2 equal groups of at least 2 \
             (allowed: a divisor of {n} from 2 to {})",
            g.groups,
            n / 2
        );
    }
    let all = g.target.aggregate(g.context, g.records)?;
    if let Some(diff) = first_difference(&all.summary, g.committed) {
        bail!(
            "{id}: this binary's aggregation of the parts (computed by {}) is not the committed \
             summary ({diff}); calibrate with the binary that made it ({}), or rerun the shards",
            g.recorded.join(", "),
            g.committed.code_version
        );
    }
    let size = (n / g.groups) as usize;
    let mut summaries = Vec::new();
    for (k, chunk) in g.records.chunks(size).enumerate() {
        let out = g.target.aggregate_group(g.context, chunk)?;
        let path = group_path(g.out, id, k as u64);
        if let Some(d) = path.parent() {
            std::fs::create_dir_all(d).with_context(|| format!("creating {}", d.display()))?;
        }
        write_atomic(&path, serde_yaml_ng::to_string(&out.summary)?.as_bytes())
            .with_context(|| format!("writing {}", path.display()))?;
        summaries.push((relative(g.root, &path), out.summary));
    }
    let table = Calibration::of(&summaries)?;
    table.write(g.out)?;
    Ok(table)
}
