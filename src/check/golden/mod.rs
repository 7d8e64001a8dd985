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

mod insta;
mod joint;

pub use insta::{read, text, write};
pub use joint::{FAMILY_ALPHA, Family, IndependentChi2, ROTATIONS, family, independent_chi2};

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

/// Whether a comparison passes: every row within k sigma and the family
/// test. Under the null its false-alarm rate is at most
/// `FAMILY_ALPHA + m * 6.3e-5` for `m` statistical rows (union bound).
pub fn passes(rows: &[Row]) -> bool {
    rows.iter().all(|r| r.cmp.pass) && family(rows).pass
}

/// The golden test's rule, which `repro diff` and `repro golden accept`
/// also call "within noise": every row within k sigma, and the joint test
/// over the rows that carry replica deviations on both sides. A row
/// without them (a fit that some leave-one-out replica set cannot make; a
/// committed summary, which stores no deviations) is judged by its own z
/// alone. Where every row has them this is [`passes`].
pub fn within_noise(rows: &[Row]) -> bool {
    let paired: Vec<Row> = rows
        .iter()
        .filter(|r| r.spread.is_some())
        .cloned()
        .collect();
    rows.iter().all(|r| r.cmp.pass) && family(&paired).pass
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
mod fixtures {
    //! Hand-made snapshots for the tests of the comparison and the joint
    //! test.

    use super::*;

    pub(super) fn snap(values: &[(&str, f64, f64)]) -> Snapshot {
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
    pub(super) fn replicated(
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
        let summary = Summary::for_test("t", 1, stats);
        Snapshot::jackknifed(&summary, &loo)
    }
}

#[cfg(test)]
mod tests {
    use super::fixtures::{replicated, snap};
    use super::*;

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
