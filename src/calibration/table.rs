//! The table of a calibration: every statistic's scatter across the
//! seeds against its quoted errors, and which of them are exceptions.

use super::{markdown_path, table_path};
use crate::output::{Summary, write_atomic};
use crate::provenance;
use crate::scene::Quality;
use crate::stats::Scatter;
use anyhow::{Context, Result, bail};
use serde::{Deserialize, Serialize};
use statrs::distribution::{ChiSquared, ContinuousCDF};
use std::path::Path;

/// A statistic is an exception when its p-value is below this...
pub const EXCEPTION_P: f64 = 0.05;

/// ...or its ratio above this.
pub const EXCEPTION_RATIO: f64 = 1.3;

/// One statistic across the seeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Row {
    /// The statistic's name in the summaries.
    pub name: String,
    /// Whether the summaries mark it for the report's headline table.
    pub headline: bool,
    /// Its value at seed `k = 0..=K`.
    pub values: Vec<f64>,
    /// Its quoted standard error at each seed.
    pub stderrs: Vec<f64>,
    /// The scatter of the values against the errors.
    #[serde(flatten)]
    pub scatter: Scatter,
}

impl Row {
    /// Whether the scatter flags the quoted errors (p < 0.05 or ratio > 1.3).
    pub fn exception(&self) -> bool {
        self.scatter.p < EXCEPTION_P || self.scatter.ratio > EXCEPTION_RATIO
    }

    /// The root mean square of the quoted errors.
    pub fn typical_stderr(&self) -> f64 {
        (self.stderrs.iter().map(|s| s * s).sum::<f64>() / self.stderrs.len() as f64).sqrt()
    }
}

/// A target's calibration: `<id>.calibration.yaml`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Calibration {
    /// Target id.
    pub target: String,
    /// Quality profile of every run.
    pub quality: Quality,
    /// The code that made every summary (one code; see [`provenance::same_code`]).
    pub code_version: String,
    /// Independent replicas of each run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub replicas: Option<u64>,
    /// The base seed of seed `k = 0..=K`.
    pub seeds: Vec<u64>,
    /// The summary of each seed, as given to [`Calibration::of`].
    pub files: Vec<String>,
    /// Every statistic with a quoted error at every seed, in summary order.
    pub statistics: Vec<Row>,
    /// Statistics with an error at some seed but not a usable one at all
    /// (zero, infinite or NaN at some seed), so with no scatter.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub undefined: Vec<String>,
}

/// The root mean square of the ratios of `rows`, NaN when there are none.
pub fn rms_ratio<'a>(rows: impl IntoIterator<Item = &'a Row>) -> f64 {
    let (sum, n) = rows.into_iter().fold((0.0, 0usize), |(s, n), r| {
        (s + r.scatter.ratio.powi(2), n + 1)
    });
    (sum / n as f64).sqrt()
}

impl Calibration {
    /// The calibration from the summaries of seeds `0..=K`, in order, each
    /// with the name of its file. Refuses summaries of different targets,
    /// qualities or code, or with different statistics, naming the files.
    pub fn of(summaries: &[(String, Summary)]) -> Result<Self> {
        let Some((first_file, first)) = summaries.first() else {
            bail!("no summaries to calibrate");
        };
        if summaries.len() < 2 {
            bail!("{first_file}: one seed has no scatter (at least one further seed is needed)");
        }
        for (file, s) in &summaries[1..] {
            if s.target != first.target || s.quality != first.quality {
                bail!(
                    "{file} is of {} at {} quality, {first_file} of {} at {}: one table is of one target at one quality",
                    s.target,
                    s.quality,
                    first.target,
                    first.quality
                );
            }
            if !provenance::same_code(&s.code_version, &first.code_version) {
                bail!(
                    "{file} was made by code {}, {first_file} by {}: one table mixes no code versions (rerun `repro calibrate {}` with one binary)",
                    s.code_version,
                    first.code_version,
                    first.target
                );
            }
            let names = |s: &Summary| {
                s.statistics
                    .iter()
                    .map(|t| t.name.clone())
                    .collect::<Vec<_>>()
            };
            if names(s) != names(first) {
                bail!("{file} and {first_file} have different statistics");
            }
        }
        let mut statistics = Vec::new();
        let mut undefined = Vec::new();
        for (i, stat) in first.statistics.iter().enumerate() {
            let values: Vec<f64> = summaries
                .iter()
                .map(|(_, s)| s.statistics[i].value)
                .collect();
            let stderrs: Vec<f64> = summaries
                .iter()
                .map(|(_, s)| s.statistics[i].stderr)
                .collect();
            if stderrs.iter().all(|&s| s == 0.0) {
                continue;
            }
            match Scatter::of(&values, &stderrs) {
                Some(scatter) => statistics.push(Row {
                    name: stat.name.clone(),
                    headline: stat.headline,
                    values,
                    stderrs,
                    scatter,
                }),
                None => undefined.push(stat.name.clone()),
            }
        }
        Ok(Self {
            target: first.target.clone(),
            quality: first.quality,
            code_version: first.code_version.clone(),
            replicas: first.replicas,
            seeds: summaries.iter().map(|(_, s)| s.seed).collect(),
            files: summaries.iter().map(|(f, _)| f.clone()).collect(),
            statistics,
            undefined,
        })
    }

    /// Whether the runs are groups of one run's replicas (`--from-parts`,
    /// their summaries under `<id>.groups/`) rather than reruns at further
    /// seeds.
    pub fn grouped(&self) -> bool {
        self.files.iter().any(|f| f.contains(".groups/"))
    }

    /// Further seeds: `K`.
    pub fn further_seeds(&self) -> usize {
        self.seeds.len() - 1
    }

    /// The headline statistics.
    pub fn headline(&self) -> impl Iterator<Item = &Row> {
        self.statistics.iter().filter(|r| r.headline)
    }

    /// The exceptions: p < 0.05 or ratio > 1.3.
    pub fn exceptions(&self) -> impl Iterator<Item = &Row> {
        self.statistics.iter().filter(|r| r.exception())
    }

    /// The statistic called `name`.
    pub fn get(&self, name: &str) -> Option<&Row> {
        self.statistics.iter().find(|r| r.name == name)
    }

    /// Writes `<id>.calibration.{yaml,md}` to `dir`, each atomically.
    pub fn write(&self, dir: &Path) -> Result<()> {
        for (path, bytes) in [
            (
                table_path(dir, &self.target),
                serde_yaml_ng::to_string(self)?.into_bytes(),
            ),
            (
                markdown_path(dir, &self.target),
                self.markdown().into_bytes(),
            ),
        ] {
            write_atomic(&path, &bytes).with_context(|| format!("writing {}", path.display()))?;
        }
        Ok(())
    }
}

/// The chance that a statistic with right errors is an exception on `dof`
/// degrees of freedom: `P(chi2 > min(q_0.95, 1.3^2 dof))`, the larger of
/// the two criteria's chances.
pub fn exception_probability(dof: f64) -> f64 {
    let by_ratio = ChiSquared::new(dof).map_or(f64::NAN, |c| c.sf(EXCEPTION_RATIO.powi(2) * dof));
    by_ratio.max(EXCEPTION_P)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::Statistic;
    use crate::stats::Estimate;

    fn summary(seed: u64, code: &str, values: &[(f64, f64)]) -> Summary {
        Summary {
            code_version: code.into(),
            records_from: Vec::new(),
            ..Summary::for_test(
                "fig4",
                seed,
                vec![
                    Statistic::new(
                        "x",
                        Estimate {
                            value: values[0].0,
                            stderr: values[0].1,
                        },
                    )
                    .headline(),
                    Statistic::new("exact", Estimate::exact(1.0)),
                    Statistic::new(
                        "y",
                        Estimate {
                            value: values[1].0,
                            stderr: values[1].1,
                        },
                    ),
                ],
            )
        }
    }

    #[test]
    fn a_table_from_hand_made_summaries() {
        let code = "0.1.0+abc.src-00ff";
        let s = [
            summary(1, code, &[(1.0, 1.0), (0.0, 0.1)]),
            summary(2, "0.1.0+def.src-00ff", &[(4.0, 2.0), (0.0, f64::NAN)]),
            summary(3, code, &[(3.0, 1.0), (0.0, 0.1)]),
        ];
        let files: Vec<(String, Summary)> = s
            .iter()
            .enumerate()
            .map(|(k, s)| (format!("seed_{k}"), s.clone()))
            .collect();
        let c = Calibration::of(&files).unwrap();
        assert_eq!(c.seeds, [1, 2, 3]);
        assert_eq!(c.statistics.len(), 1, "exact skipped, y undefined");
        assert_eq!(c.undefined, ["y"]);
        let x = c.get("x").unwrap();
        assert!((x.scatter.chi2 - 26.0 / 9.0).abs() < 1e-14);
        assert!(x.headline && !x.exception());
        assert!((rms_ratio(c.headline()) - (13.0f64 / 9.0).sqrt()).abs() < 1e-14);
        let md = c.markdown();
        assert!(md.contains("| `x` | 2.222222 |"), "{md}");
        let back: Calibration =
            serde_yaml_ng::from_str(&serde_yaml_ng::to_string(&c).unwrap()).unwrap();
        assert_eq!(back, c);
    }

    #[test]
    fn the_chance_of_an_exception() {
        // On 2 degrees of freedom the upper tail is exp(-chi2/2).
        assert!((exception_probability(2.0) - (-1.69f64).exp()).abs() < 1e-12);
        // On many, p < 0.05 is the looser criterion.
        assert_eq!(exception_probability(64.0), EXCEPTION_P);
    }

    #[test]
    fn mixed_code_is_refused_naming_the_files() {
        let files = vec![
            (
                "a.yaml".to_string(),
                summary(1, "0.1.0+abc.src-00ff", &[(1.0, 1.0), (0.0, 0.1)]),
            ),
            (
                "b.yaml".to_string(),
                summary(2, "0.1.0+abc.src-0abc", &[(1.0, 1.0), (0.0, 0.1)]),
            ),
        ];
        let e = Calibration::of(&files).unwrap_err().to_string();
        assert!(e.contains("b.yaml") && e.contains("a.yaml"), "{e}");
    }
}
