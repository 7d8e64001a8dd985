//! Golden snapshots: `golden/<id>.snap`, insta YAML files holding a target's
//! `quick` summary and, for every statistical value, its replicas' jackknife
//! deviations. A new run passes when every statistic is within `k` combined
//! standard errors of the snapshot and the joint rotation test over all
//! statistics, which estimates their correlations from the pooled replicas
//! of both runs, does not reject.

use crate::output::{Statistic, Summary};
use crate::scene::Quality;
use crate::stats::{Comparison, compare_replicas};
use crate::target::{RunContext, Target, TargetOutput};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Number of combined standard errors a statistic may move before the golden
/// test fails. Per statistic the two-sided normal tail beyond 4 is 6.3e-5,
/// so a snapshot of `m` statistics raises a false alarm from an independent
/// re-draw with probability at most `m * 6.3e-5` whatever their correlation
/// (the union bound; correlation only makes it smaller), while a change of
/// the physics (eta by 0.01, say) moves many statistics by tens of sigma.
pub const K_SIGMA: f64 = 4.0;

/// One statistic of a snapshot: the summary's statistic and its replicas'
/// jackknife deviations.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    /// Dotted name, the key of the comparison.
    pub name: String,
    /// Estimate (NaN where the target could not make it, a fit say).
    #[serde(deserialize_with = "read_number")]
    pub value: f64,
    /// Standard error; 0 for an exact (closed-form) value.
    #[serde(deserialize_with = "read_number")]
    pub stderr: f64,
    /// The value the paper quotes, where it quotes one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub paper: Option<f64>,
    /// Shown in the report's headline table.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub headline: bool,
    /// Replica by replica, the jackknife pseudo-value's deviation from the
    /// pseudo-values' mean, in units of `stderr`, rounded to 0.01 (written
    /// as one line of numbers). For a mean of replicas it is each replica's
    /// deviation from the mean; the pattern across replicas, shared between
    /// statistics, is what carries their correlation. Empty for exact
    /// values and for snapshots written without replicas.
    #[serde(
        default,
        skip_serializing_if = "Vec::is_empty",
        serialize_with = "write_spread",
        deserialize_with = "read_spread"
    )]
    pub jackknife: Vec<f64>,
}

impl From<&Statistic> for Entry {
    fn from(s: &Statistic) -> Self {
        Self {
            name: s.name.clone(),
            value: s.value,
            stderr: s.stderr,
            paper: s.paper,
            headline: s.headline,
            jackknife: Vec::new(),
        }
    }
}

fn write_spread<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
    let words: Vec<String> = v.iter().map(|x| format!("{x:.2}")).collect();
    s.serialize_str(&words.join(" "))
}

/// A number, or the word insta's YAML writes for a non-finite one (`NaN`,
/// `inf`, `-inf`), which a YAML reader takes for a string.
fn read_number<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Number {
        Float(f64),
        Word(String),
    }
    match Number::deserialize(d)? {
        Number::Float(x) => Ok(x),
        Number::Word(w) => match w.as_str() {
            "NaN" | ".nan" => Ok(f64::NAN),
            "inf" | ".inf" => Ok(f64::INFINITY),
            "-inf" | "-.inf" => Ok(f64::NEG_INFINITY),
            _ => Err(serde::de::Error::custom(format!("`{w}` is not a number"))),
        },
    }
}

fn read_spread<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
    let text = String::deserialize(d)?;
    text.split_whitespace()
        .map(|w| {
            w.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| serde::de::Error::custom(format!("`{w}` is not a finite number")))
        })
        .collect()
}

/// What a golden snapshot holds: the summary without its code version
/// (which changes with every commit and is not a result), with replica
/// deviations.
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
    pub statistics: Vec<Entry>,
}

impl From<&Summary> for Snapshot {
    /// The snapshot without replica deviations (the joint test cannot use
    /// it: see [`family`]).
    fn from(s: &Summary) -> Self {
        Self {
            target: s.target.clone(),
            quality: s.quality,
            seed: s.seed,
            replicas: s.replicas,
            statistics: s.statistics.iter().map(Entry::from).collect(),
        }
    }
}

impl Snapshot {
    /// The snapshot of `summary` with the jackknife deviations computed from
    /// `leave_one_out`, the statistics of the replica set with each replica
    /// left out in turn ([`Target::leave_one_out`]): for `n` replicas the
    /// pseudo-value of replica `r` is `n * theta - (n - 1) * theta_(-r)`,
    /// so its deviation from the pseudo-values' mean is
    /// `(n - 1) * (mean_r theta_(-r) - theta_(-r))`. A statistic with no
    /// error, or with a leave-one-out value that is missing or not finite,
    /// gets none.
    pub fn jackknifed(summary: &Summary, leave_one_out: &[Vec<Statistic>]) -> Self {
        let mut snap = Self::from(summary);
        let n = leave_one_out.len();
        let by_name: Vec<HashMap<&str, f64>> = leave_one_out
            .iter()
            .map(|stats| stats.iter().map(|s| (s.name.as_str(), s.value)).collect())
            .collect();
        for e in &mut snap.statistics {
            if !(e.stderr > 0.0 && e.stderr.is_finite()) || n < 2 {
                continue;
            }
            let loo: Option<Vec<f64>> = by_name
                .iter()
                .map(|m| m.get(e.name.as_str()).copied().filter(|x| x.is_finite()))
                .collect();
            let Some(loo) = loo else { continue };
            let mean = loo.iter().sum::<f64>() / n as f64;
            let spread: Vec<f64> = loo
                .iter()
                .map(|x| ((n - 1) as f64 * (mean - x) / e.stderr * 100.0).round() / 100.0)
                .collect();
            if spread.iter().all(|x| x.is_finite()) {
                e.jackknife = spread;
            }
        }
        snap
    }
}

/// A whole run of `t` in `ctx` and its snapshot with jackknife deviations
/// (the run's summary is the same as [`Target::run`]'s).
pub fn run(t: &Target, ctx: &RunContext) -> anyhow::Result<(TargetOutput, Snapshot)> {
    let records = t.simulate(ctx)?;
    let out = t.aggregate(ctx, &records)?;
    let loo = t.leave_one_out(ctx, &records)?;
    let snap = Snapshot::jackknifed(&out.summary, &loo);
    Ok((out, snap))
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
    /// The replicas' jackknife deviations of golden and new, in the
    /// statistic's own units, where both sides have them.
    pub spread: Option<[Vec<f64>; 2]>,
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
    let units = |e: &Entry| e.jackknife.iter().map(|x| x * e.stderr).collect::<Vec<_>>();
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
        let spread = n
            .filter(|n| !g.jackknife.is_empty() && !n.jackknife.is_empty())
            .map(|n| [units(g), units(n)]);
        rows.push(Row {
            name: g.name.clone(),
            golden: Some((g.value, g.stderr)),
            new: n.map(|n| (n.value, n.stderr)),
            spread,
            cmp,
        });
    }
    for n in &new.statistics {
        if !golden.statistics.iter().any(|g| g.name == n.name) {
            rows.push(Row {
                name: n.name.clone(),
                golden: None,
                new: Some((n.value, n.stderr)),
                spread: None,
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
            spread: None,
            cmp: missing,
        });
    }
    rows
}

/// Significance of the joint test over a snapshot's statistics.
pub const FAMILY_ALPHA: f64 = 1e-3;

/// Random directions drawn for the joint test's p-value: its Monte Carlo
/// error at `FAMILY_ALPHA` is sqrt(1e-3 / 1e5) = 1e-4, a tenth of the level.
pub const ROTATIONS: usize = 100_000;

/// Base seed of the joint test's random directions: the p-value is a
/// deterministic function of the two snapshots.
const ROTATION_SEED: u64 = 0x676f_6c64_656e;

/// The joint (family) test over every statistical row: a rotation test
/// (Langsrud 2005, "Rotation tests", Statistics and Computing 15:53) whose
/// null law holds for any correlation between statistics.
///
/// Why: per statistic, k = 4 with honest few-replica errors misses a change
/// that moves a whole profile by one or two sigma (eta + 0.01 at quick
/// quality), and a sum over hundreds of bins sees it; but neighbouring
/// profile bins and the statistics derived from them share replicas, so a
/// sum of squared scores is not chi-squared with one degree of freedom per
/// statistic, and read as one it rejects a correct run far more often than
/// its level (paper/ENGINEERING.md, "Size of the golden test").
///
/// How: the `n_g + n_n` replicas (jackknife pseudo-values) of golden and new
/// span, per statistic `i`, a vector in `n_g + n_n - 1` orthonormal
/// contrasts: the golden-new contrast `c_i = d_i sqrt(n_g n_n / (n_g + n_n))`
/// and, by Helmert's basis, `n_g - 1` and `n_n - 1` within-run contrasts.
/// Under the null (same code, independent replicas, jointly Gaussian with
/// any covariance across statistics) the rows of these contrasts are
/// independent draws of one law, so the whole matrix is invariant under
/// rotations of the contrast space, and the golden-new direction is no
/// different from a uniformly random one. The statistic is
/// `T = sum_i c_i^2 / |Z_i|^2`, each statistic's share of its replica
/// variance along the golden-new direction; with the unit columns `z_i`,
/// `T(v) = v' A v` for `A = sum_i z_i z_i'`, and the p-value is the
/// fraction of `ROTATIONS` random unit directions `v` with `T(v) >= T`
/// (plus one, so that the test is exact at any number of directions).
/// `(tr A)^2 / tr(A^2)`, the effective dimension of the rows' contrasts,
/// is `n_g + n_n - 1` for many independent statistics and 1 when one
/// replica-level fluctuation drives them all. A statistical row without
/// replica deviations on both sides (a snapshot written without them, a
/// new replica count) fails the test: it would otherwise leave the joint
/// test silently.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Family {
    /// Statistical rows in the test.
    pub statistics: usize,
    /// Statistical rows without replica deviations on both sides.
    pub unpaired: usize,
    /// Replica contrasts: `n_g + n_n - 1`.
    pub directions: usize,
    /// Effective dimension of the rows' contrasts, `(tr A)^2 / tr(A^2)`:
    /// from 1 (one fluctuation drives every statistic) to `directions`.
    pub effective: f64,
    /// `T` over the number of statistics: 1/directions on average under
    /// the null, 1 when every statistic moves only between the runs.
    pub share: f64,
    /// Rotation p-value.
    pub p_value: f64,
    /// Whether it passed: no unpaired row and `p_value > FAMILY_ALPHA`.
    pub pass: bool,
}

/// The statistical rows: both sides carry a standard error and a finite
/// score (exact rows are checked to round-off, unmatched rows fail apart).
fn statistical(rows: &[Row]) -> impl Iterator<Item = &Row> {
    let has_error = |e: Option<(f64, f64)>| e.is_some_and(|(_, s)| s > 0.0);
    rows.iter()
        .filter(move |r| has_error(r.golden) && has_error(r.new) && r.cmp.z.is_finite())
}

/// Helmert contrasts of `x`: `n - 1` orthonormal combinations orthogonal
/// to the constant, so that their sum of squares is `x`'s about its mean.
fn helmert(x: &[f64]) -> impl Iterator<Item = f64> + '_ {
    (1..x.len()).map(move |j| {
        let head: f64 = x[..j].iter().sum();
        (head - j as f64 * x[j]) / ((j * (j + 1)) as f64).sqrt()
    })
}

/// The family test of `rows`.
pub fn family(rows: &[Row]) -> Family {
    let rows: Vec<&Row> = statistical(rows).collect();
    let sizes = rows
        .iter()
        .find_map(|r| r.spread.as_ref().map(|[g, n]| (g.len(), n.len())));
    let mut columns: Vec<Vec<f64>> = Vec::new();
    let mut unpaired = 0;
    for r in &rows {
        let column = match (&r.spread, sizes, r.golden, r.new) {
            (Some([g, n]), Some((ng, nn)), Some((gv, _)), Some((nv, _)))
                if g.len() == ng && n.len() == nn && ng >= 2 && nn >= 2 =>
            {
                let (a, b) = (ng as f64, nn as f64);
                let c = (nv - gv) * (a * b / (a + b)).sqrt();
                let z: Vec<f64> = std::iter::once(c)
                    .chain(helmert(g))
                    .chain(helmert(n))
                    .collect();
                let norm = z.iter().map(|x| x * x).sum::<f64>().sqrt();
                (norm > 0.0 && norm.is_finite()).then(|| z.iter().map(|x| x / norm).collect())
            }
            _ => None,
        };
        match column {
            Some(z) => columns.push(z),
            None => unpaired += 1,
        }
    }
    let (share, p_value, effective, directions) = rotation_test(&columns);
    Family {
        statistics: rows.len(),
        unpaired,
        directions,
        effective,
        share,
        p_value,
        pass: unpaired == 0 && p_value > FAMILY_ALPHA,
    }
}

/// The rotation test of unit columns `z_i` whose first coordinate is the
/// tested direction: (share `T / m`, p-value, effective statistics,
/// effective dimension, directions). No column: nothing to reject (share 0, p-value 1).
fn rotation_test(columns: &[Vec<f64>]) -> (f64, f64, f64, usize) {
    use rand::RngExt;
    use rand_distr::StandardNormal;
    let Some(k) = columns.first().map(Vec::len) else {
        return (0.0, 1.0, 0.0, 0);
    };
    let mut a = vec![0.0; k * k];
    for z in columns {
        for i in 0..k {
            for j in 0..k {
                a[i * k + j] += z[i] * z[j];
            }
        }
    }
    let m = columns.len() as f64;
    let t_obs = a[0];
    // Ties (identical runs: T = 0) count as at least as extreme.
    let tie = 1e-12 * m;
    let mut rng = crate::seeds::rng(ROTATION_SEED, &[k as u64]);
    let mut v = vec![0.0; k];
    let mut exceed = 0usize;
    for _ in 0..ROTATIONS {
        let mut norm2 = 0.0;
        for x in v.iter_mut() {
            *x = rng.sample(StandardNormal);
            norm2 += *x * *x;
        }
        let mut t = 0.0;
        for i in 0..k {
            let row: f64 = (0..k).map(|j| a[i * k + j] * v[j]).sum();
            t += v[i] * row;
        }
        if t / norm2 >= t_obs - tie {
            exceed += 1;
        }
    }
    let frobenius2: f64 = a.iter().map(|x| x * x).sum();
    (
        t_obs / m,
        (exceed + 1) as f64 / (ROTATIONS + 1) as f64,
        m * m / frobenius2,
        k,
    )
}

/// The joint test that reads the sum of squared scores of the statistical
/// rows as chi-squared with one degree of freedom per row, at
/// `FAMILY_ALPHA`: right for independent statistics only. The golden rule
/// does not use it; the null experiment (`tests/it/golden_size.rs`)
/// measures how often it rejects correlated profiles next to [`family`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IndependentChi2 {
    /// Sum of squared scores.
    pub chi2: f64,
    /// Rows in the sum.
    pub dof: usize,
    /// The chi-squared quantile at `1 - FAMILY_ALPHA`.
    pub limit: f64,
    /// Its p-value read from chi-squared with `dof` degrees of freedom.
    pub p_value: f64,
    /// Whether it passed.
    pub pass: bool,
}

/// The independence chi-squared of `rows` (see [`IndependentChi2`]).
pub fn independent_chi2(rows: &[Row]) -> IndependentChi2 {
    use statrs::distribution::{ChiSquared, ContinuousCDF};
    let scores: Vec<f64> = statistical(rows).map(|r| r.cmp.z).collect();
    let chi2: f64 = scores.iter().map(|z| z * z).sum();
    let dof = scores.len();
    let (limit, p_value) = if dof == 0 {
        (0.0, 1.0)
    } else {
        let law = ChiSquared::new(dof as f64).expect("positive dof");
        (law.inverse_cdf(1.0 - FAMILY_ALPHA), law.sf(chi2))
    };
    IndependentChi2 {
        chi2,
        dof,
        limit,
        p_value,
        pass: chi2 <= limit,
    }
}

/// Whether a comparison passes: every row within k sigma and the family
/// test. Under the null its false-alarm rate is at most
/// `FAMILY_ALPHA + m * 6.3e-5` for `m` statistical rows (union bound).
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
        "### {id}: {} statistics, {failed} outside {k} sigma; joint rotation test over {} \
         (effective dimension {:.1} of {} replica contrasts{}): share {:.3}, p = {:.2e} \
         (limit {FAMILY_ALPHA}): {}\n\n\
         z is the normal score of Welch's t for the replica counts.\n\n\
         | statistic | golden | new | z | result |\n|---|---|---|---|---|\n",
        rows.len(),
        f.statistics,
        f.effective,
        f.directions,
        if f.unpaired > 0 {
            format!(", **{} without replica deviations**", f.unpaired)
        } else {
            String::new()
        },
        f.share,
        f.p_value,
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
                    Entry::from(&Statistic::new(
                        n,
                        crate::stats::Estimate {
                            value: v,
                            stderr: s,
                        },
                    ))
                })
                .collect(),
        }
    }

    /// A snapshot of `m` statistics that are means of 4 replicas: replica
    /// `r`'s value of statistic `i` is `shift + common[r] + own[r][i]`.
    fn replicated(
        m: usize,
        shift: f64,
        common: [f64; 4],
        own: impl Fn(usize, usize) -> f64,
    ) -> Snapshot {
        let stats: Vec<Statistic> = (0..m)
            .map(|i| {
                let x: Vec<f64> = (0..4).map(|r| shift + common[r] + own(r, i)).collect();
                let mean = x.iter().sum::<f64>() / 4.0;
                let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / 3.0;
                Statistic::new(
                    format!("s{i}"),
                    crate::stats::Estimate {
                        value: mean,
                        stderr: (var / 4.0).sqrt(),
                    },
                )
            })
            .collect();
        let loo: Vec<Vec<Statistic>> = (0..4)
            .map(|out| {
                (0..m)
                    .map(|i| {
                        let rest: f64 = (0..4)
                            .filter(|&r| r != out)
                            .map(|r| shift + common[r] + own(r, i))
                            .sum();
                        Statistic::new(
                            format!("s{i}"),
                            crate::stats::Estimate {
                                value: rest / 3.0,
                                stderr: 0.0,
                            },
                        )
                    })
                    .collect()
            })
            .collect();
        let summary = Summary {
            target: "t".into(),
            quality: Quality::Quick,
            seed: 1,
            seeds: String::new(),
            code_version: String::new(),
            replicas: Some(4),
            scene: None,
            overrides: Vec::new(),
            geometry: Default::default(),
            statistics: stats,
        };
        Snapshot::jackknifed(&summary, &loo)
    }

    #[test]
    fn jackknife_of_a_mean_is_the_replica_deviation() {
        let s = replicated(1, 0.0, [0.0; 4], |r, _| [1.0, 2.0, 3.0, 6.0][r]);
        let e = &s.statistics[0];
        let expect: Vec<f64> = [-2.0, -1.0, 0.0, 3.0]
            .iter()
            .map(|d| (d / e.stderr * 100.0_f64).round() / 100.0)
            .collect();
        assert_eq!(e.jackknife, expect);
        // Sum of squares n (n - 1) in units of the standard error.
        let ss: f64 = e.jackknife.iter().map(|x| x * x).sum();
        assert!((ss - 12.0).abs() < 0.05, "{ss}");
    }

    #[test]
    fn rotation_test_sees_correlation_and_shifts() {
        // 200 statistics dominated by one replica-level factor: the
        // independence chi-squared reads the golden-new difference of that
        // factor as 200 independent deviations and rejects; the rotation test
        // sees one effective statistic and passes.
        let wiggle = |r: usize, i: usize| 0.01 * (((r * 7 + i * 13) % 11) as f64 - 5.0);
        let g = replicated(200, 0.0, [-1.0, 0.4, 0.2, 0.4], wiggle);
        let n = replicated(200, 0.0, [1.5, 0.9, 1.2, 1.4], wiggle);
        let rows = compare_all(&g, &n, K_SIGMA);
        let f = family(&rows);
        assert!(
            !independent_chi2(&rows).pass,
            "{:?}",
            independent_chi2(&rows)
        );
        assert!(f.pass && f.effective < 3.0 && f.unpaired == 0, "{f:?}");
        // A shift of every statistic by many within-run spreads rejects.
        let far = replicated(200, 5.0, [-1.0, 0.4, 0.2, 0.4], wiggle);
        let f = family(&compare_all(&g, &far, K_SIGMA));
        assert!(!f.pass && f.p_value < FAMILY_ALPHA, "{f:?}");
        // The same run: nothing moved, p = 1.
        let f = family(&compare_all(&g, &g, K_SIGMA));
        assert!(f.pass && f.p_value == 1.0, "{f:?}");
    }

    #[test]
    fn rows_without_replica_deviations_fail_the_joint_test() {
        let g = snap(&[("x", 1.0, 0.1)]);
        let f = family(&compare_all(&g, &g, K_SIGMA));
        assert_eq!((f.statistics, f.unpaired), (1, 1));
        assert!(!f.pass);
    }

    #[test]
    fn helmert_contrasts_keep_the_sum_of_squares() {
        let x = [1.0, -2.0, 0.5, 0.5];
        let h: Vec<f64> = helmert(&x).collect();
        let ss: f64 = h.iter().map(|v| v * v).sum();
        assert!((ss - 5.5).abs() < 1e-12, "{ss}");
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
        let mut s = snap(&[("x", 1.0, 0.1)]);
        s.statistics[0].jackknife = vec![-1.5, 0.25, 1.25, 0.0];
        let body = serde_yaml_ng::to_string(&s).unwrap();
        assert!(body.contains("jackknife: -1.50 0.25 1.25 0.00"), "{body}");
        std::fs::write(&p, format!("---\nsource: tests/golden.rs\n---\n{body}")).unwrap();
        assert_eq!(read(&p).unwrap(), s);
        // insta writes a non-finite number as a word, which reads back.
        let nan = "---\nsource: x\n---\ntarget: t\nquality: quick\nseed: 1\nstatistics:\n  \
                   - name: f\n    value: NaN\n    stderr: NaN\n";
        std::fs::write(&p, nan).unwrap();
        let back = read(&p).unwrap();
        assert!(back.statistics[0].value.is_nan() && back.statistics[0].stderr.is_nan());
        std::fs::write(&p, nan.replace("value: NaN", "value: many")).unwrap();
        assert!(read(&p).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
