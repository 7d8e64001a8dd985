//! Golden snapshots: `golden/<id>.snap`, insta YAML files holding a target's
//! `quick` summary, compared statistic by statistic within `k` combined
//! standard errors.

use crate::output::{Statistic, Summary};
use crate::scene::Quality;
use crate::stats::{Comparison, compare_replicas};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Number of combined standard errors a statistic may move before the golden
/// test fails. With about a hundred statistics per target, k = 4 keeps the
/// chance of a false alarm from an independent re-draw near 0.6% per target
/// (two-sided normal tail 6.3e-5 per statistic), while a change of the
/// physics (eta by 0.01, say) moves many statistics by tens of sigma.
pub const K_SIGMA: f64 = 4.0;

/// What a golden snapshot holds: the summary without its code version
/// (which changes with every commit and is not a result).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Snapshot {
    /// Target id.
    pub target: String,
    /// Quality profile (always `quick` for the committed snapshots).
    pub quality: Quality,
    /// Base seed.
    pub seed: u64,
    /// Replicas behind the statistical errors (absent: treated as many).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub replicas: Option<u64>,
    /// Named statistics.
    pub statistics: Vec<Statistic>,
}

impl From<&Summary> for Snapshot {
    fn from(s: &Summary) -> Self {
        Self {
            target: s.target.clone(),
            quality: s.quality,
            seed: s.seed,
            replicas: s.replicas,
            statistics: s.statistics.clone(),
        }
    }
}

/// The golden file of target `id` below the project `root`.
pub fn path(root: &Path, id: &str) -> PathBuf {
    root.join("golden").join(format!("{id}.snap"))
}

/// Reads an insta snapshot file: an insta header between `---` lines, then
/// the YAML body.
pub fn read(path: &Path) -> anyhow::Result<Snapshot> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| anyhow::anyhow!("{}: cannot read golden snapshot: {e}", path.display()))?;
    let body = text
        .strip_prefix("---\n")
        .and_then(|rest| rest.split_once("\n---\n"))
        .map(|(_, body)| body)
        .ok_or_else(|| {
            anyhow::anyhow!(
                "{}: not an insta snapshot (no `---` header)",
                path.display()
            )
        })?;
    serde_yaml_ng::from_str(body)
        .map_err(|e| anyhow::anyhow!("{}: invalid golden snapshot: {e}", path.display()))
}

/// One row of a golden comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Statistic name.
    pub name: String,
    /// Golden (value, stderr), if the snapshot has the statistic.
    pub golden: Option<(f64, f64)>,
    /// New (value, stderr), if the new summary has the statistic.
    pub new: Option<(f64, f64)>,
    /// z-score and verdict; a statistic on one side only fails.
    pub cmp: Comparison,
}

/// Compares every statistic of `new` with `golden` at `k` combined standard
/// errors `sqrt(se_golden^2 + se_new^2)`; exact values must agree to about
/// 1e-9 relative. Statistics present on one side only fail.
pub fn compare_all(golden: &Snapshot, new: &Snapshot, k: f64) -> Vec<Row> {
    let mut rows = Vec::new();
    let missing = Comparison {
        z: f64::NAN,
        pass: false,
    };
    for g in &golden.statistics {
        let n = new.statistics.iter().find(|s| s.name == g.name);
        let cmp = match n {
            Some(n) => compare_replicas(
                (n.value, n.stderr, new.replicas),
                (g.value, g.stderr, golden.replicas),
                k,
            ),
            None => missing,
        };
        rows.push(Row {
            name: g.name.clone(),
            golden: Some((g.value, g.stderr)),
            new: n.map(|n| (n.value, n.stderr)),
            cmp,
        });
    }
    for n in &new.statistics {
        if !golden.statistics.iter().any(|g| g.name == n.name) {
            rows.push(Row {
                name: n.name.clone(),
                golden: None,
                new: Some((n.value, n.stderr)),
                cmp: missing,
            });
        }
    }
    if golden.seed != new.seed || golden.quality != new.quality {
        rows.push(Row {
            name: format!(
                "(provenance: seed {} -> {}, quality {} -> {})",
                golden.seed, new.seed, golden.quality, new.quality
            ),
            golden: None,
            new: None,
            cmp: missing,
        });
    }
    rows
}

/// Significance of the joint test over a snapshot's statistics.
pub(crate) const FAMILY_ALPHA: f64 = 1e-3;

/// The joint (family) test: the sum of squared normal scores of every
/// statistical row against the chi-squared quantile at `1 - FAMILY_ALPHA`.
///
/// Why: per statistic, k = 4 with honest few-replica errors misses a
/// change that moves a whole profile by one or two sigma (eta + 0.01 at
/// quick quality), while the sum over hundreds of bins sees it at once.
/// Exact rows (checked to round-off) and unmatched rows are left out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Family {
    /// Sum of squared scores.
    pub chi2: f64,
    /// Rows in the sum.
    pub dof: usize,
    /// The chi-squared quantile it must not exceed.
    pub limit: f64,
    /// Whether it passed.
    pub pass: bool,
}

/// The family test of `rows`.
pub fn family(rows: &[Row]) -> Family {
    use statrs::distribution::{ChiSquared, ContinuousCDF};
    let scores: Vec<f64> = rows
        .iter()
        .filter(|r| {
            let statistical = |e: Option<(f64, f64)>| e.is_some_and(|(_, s)| s > 0.0);
            statistical(r.golden) && statistical(r.new) && r.cmp.z.is_finite()
        })
        .map(|r| r.cmp.z)
        .collect();
    let chi2: f64 = scores.iter().map(|z| z * z).sum();
    let dof = scores.len();
    let limit = if dof == 0 {
        0.0
    } else {
        ChiSquared::new(dof as f64)
            .expect("positive dof")
            .inverse_cdf(1.0 - FAMILY_ALPHA)
    };
    Family {
        chi2,
        dof,
        limit,
        pass: chi2 <= limit,
    }
}

/// Whether a comparison passes: every row within k sigma and the family
/// test.
pub fn passes(rows: &[Row]) -> bool {
    rows.iter().all(|r| r.cmp.pass) && family(rows).pass
}

fn fmt_est(e: Option<(f64, f64)>) -> String {
    match e {
        Some((v, 0.0)) => format!("{v:.9}"),
        Some((v, s)) => format!("{v:.5} ± {s:.5}"),
        None => "—".into(),
    }
}

/// The rows as a Markdown table, for pasting into a pull request.
pub fn markdown(id: &str, rows: &[Row], k: f64) -> String {
    let failed = rows.iter().filter(|r| !r.cmp.pass).count();
    let f = family(rows);
    let mut s = format!(
        "### {id}: {} statistics, {failed} outside {k} sigma; joint chi2 = {:.1} over {} (limit {:.1} at p = {FAMILY_ALPHA}): {}\n\n\
         z is the normal score of Welch's t for the replica counts.\n\n\
         | statistic | golden | new | z | result |\n|---|---|---|---|---|\n",
        rows.len(),
        f.chi2,
        f.dof,
        f.limit,
        if f.pass { "pass" } else { "**FAIL**" }
    );
    for r in rows {
        let z = if r.cmp.z.is_finite() {
            format!("{:+.2}", r.cmp.z)
        } else {
            format!("{}", r.cmp.z)
        };
        s.push_str(&format!(
            "| `{}` | {} | {} | {} | {} |\n",
            r.name,
            fmt_est(r.golden),
            fmt_est(r.new),
            z,
            if r.cmp.pass { "pass" } else { "**FAIL**" }
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn snap(values: &[(&str, f64, f64)]) -> Snapshot {
        Snapshot {
            target: "t".into(),
            quality: Quality::Quick,
            seed: 1,
            replicas: None,
            statistics: values
                .iter()
                .map(|&(n, v, s)| {
                    Statistic::new(
                        n,
                        crate::stats::Estimate {
                            value: v,
                            stderr: s,
                        },
                    )
                })
                .collect(),
        }
    }

    #[test]
    fn tolerance_uses_combined_error() {
        let g = snap(&[("x", 1.0, 0.003), ("e", 0.5, 0.0)]);
        let ok = snap(&[("x", 1.015, 0.003), ("e", 0.5 + 1e-12, 0.0)]);
        assert!(compare_all(&g, &ok, K_SIGMA).iter().all(|r| r.cmp.pass));
        let bad = snap(&[("x", 1.02, 0.003), ("e", 0.5, 0.0)]);
        let rows = compare_all(&g, &bad, K_SIGMA);
        assert!(!rows[0].cmp.pass && rows[1].cmp.pass);
    }

    #[test]
    fn missing_and_extra_statistics_fail() {
        let g = snap(&[("x", 1.0, 0.1)]);
        let n = snap(&[("y", 1.0, 0.1)]);
        let rows = compare_all(&g, &n, K_SIGMA);
        assert_eq!(rows.len(), 2);
        assert!(rows.iter().all(|r| !r.cmp.pass));
    }

    #[test]
    fn reads_an_insta_file() {
        let dir = std::env::temp_dir().join(format!("repro-golden-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("t.snap");
        let body = serde_yaml_ng::to_string(&snap(&[("x", 1.0, 0.1)])).unwrap();
        std::fs::write(&p, format!("---\nsource: tests/golden.rs\n---\n{body}")).unwrap();
        assert_eq!(read(&p).unwrap(), snap(&[("x", 1.0, 0.1)]));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
