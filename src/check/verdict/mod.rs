//! The verdict table: each claim of the paper, in its order, with the
//! paper's statement or value, the reproduced numbers with their errors,
//! and a verdict computed from them by a rule fixed before the numbers were
//! seen (each rule's reason: CONVENTIONS.md, "Verdict rules").
//!
//! Invariant: a rule reads only statistics and the geometry a summary
//! records of its scene, never a constant of a committed scene, so that
//! the summaries of any run can be judged; a row that cannot be computed
//! says why instead of judging.
//!
//! The claims are the table `CLAIMS`, in the order of its rows; their rules
//! are grouped by what they judge: `profiles` (Figs. 1 and 2),
//! `trajectories` (Fig. 3), `models` (Fig. 4 and the sweep) and `height`,
//! with the comparisons they share in `shared`.

use crate::output::{Param, Statistic, Summary};
use crate::stats::Estimate;

mod height;
mod models;
mod profiles;
mod shared;
mod trajectories;

pub(crate) use models::pair_selection;

use profiles::FLAT_FRACTION;
use trajectories::{PEAK_BINS, PLATEAU_ONSET};

/// Combined standard errors a difference must exceed to count as one.
const DISTINCT_SIGMA: f64 = 5.0;
/// Standard errors within which two values coincide.
const COINCIDE_SIGMA: f64 = 3.0;

/// What a rule says of one part of a claim (one heating case, say).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Outcome {
    /// The rule's condition holds beyond its error band.
    Holds,
    /// Its negation holds beyond the error band.
    Fails,
    /// The numbers lie within the error band of the threshold.
    Undecided,
    /// Nothing here can test it.
    NotTestable,
}

impl Outcome {
    fn word(self) -> &'static str {
        match self {
            Outcome::Holds => "holds",
            Outcome::Fails => "does not hold",
            Outcome::Undecided => "undecided",
            Outcome::NotTestable => "not testable here",
        }
    }

    /// `Holds` if `x` exceeds `threshold` by more than `k` errors, `Fails`
    /// if it is below by more, else `Undecided`.
    fn above(e: Estimate, threshold: f64, k: f64) -> Self {
        if e.value - k * e.stderr > threshold {
            Outcome::Holds
        } else if e.value + k * e.stderr < threshold {
            Outcome::Fails
        } else {
            Outcome::Undecided
        }
    }
}

/// One computed row: the numbers, the verdict sentence, and the outcome of
/// each part (compared across seeds).
pub(crate) struct Judged {
    reproduced: String,
    verdict: String,
    pub(crate) parts: Vec<(String, Outcome)>,
}

impl Judged {
    /// A verdict sentence from labelled parts: `label: outcome (detail)`.
    fn of(reproduced: String, parts: Vec<(String, Outcome, String)>) -> Self {
        let verdict = parts
            .iter()
            .map(|(label, o, detail)| {
                let head = if label.is_empty() {
                    o.word().to_string()
                } else {
                    format!("{label}: {}", o.word())
                };
                if detail.is_empty() {
                    head
                } else {
                    format!("{head} ({detail})")
                }
            })
            .collect::<Vec<_>>()
            .join("; ");
        Self {
            reproduced,
            verdict,
            parts: parts.into_iter().map(|(l, o, _)| (l, o)).collect(),
        }
    }
}

/// One claim of the paper and how it is judged.
pub(crate) struct Claim {
    /// Its row in the table, counted from 1.
    number: usize,
    /// The paper's sentence, shortened.
    claim: &'static str,
    /// What the paper states or quotes.
    paper: &'static str,
    judge: fn(&Results) -> Result<Judged, String>,
    /// The rule's text, fixed before the numbers were seen (a function
    /// because it quotes the thresholds).
    rule: fn() -> String,
}

/// The summaries a table is built from, with where they came from (for the
/// messages of rows that cannot be computed).
pub(crate) struct Results<'a> {
    summaries: &'a [(&'a str, &'a Summary)],
    source: &'a str,
    /// Every `(target, statistic)` a rule has read, for the calibration of
    /// the verdicts' inputs.
    read: std::cell::RefCell<std::collections::BTreeSet<(String, String)>>,
}

impl<'a> Results<'a> {
    pub(crate) fn new(summaries: &'a [(&'a str, &'a Summary)], source: &'a str) -> Self {
        Self {
            summaries,
            source,
            read: Default::default(),
        }
    }

    /// The statistics the rules have read so far, by target, in name order.
    pub(crate) fn inputs(&self) -> Vec<(String, String)> {
        self.read.borrow().iter().cloned().collect()
    }

    fn summary(&self, id: &str) -> Result<&'a Summary, String> {
        self.summaries
            .iter()
            .find(|(i, _)| *i == id)
            .map(|(_, s)| *s)
            .ok_or_else(|| format!("needs the {id} summary, which {} lacks", self.source))
    }

    fn get(&self, id: &str, name: &str) -> Result<Estimate, String> {
        let e = self
            .summary(id)?
            .get(name)
            .map(Statistic::estimate)
            .ok_or_else(|| format!("the {id} summary has no statistic `{name}`"))?;
        self.read
            .borrow_mut()
            .insert((id.to_string(), name.to_string()));
        Ok(e)
    }

    fn geometry(&self, id: &str, key: &str) -> Result<&'a Param, String> {
        self.summary(id)?
            .geometry
            .get(key)
            .ok_or_else(|| format!("the {id} summary records no geometry `{key}`"))
    }

    fn number(&self, id: &str, key: &str) -> Result<f64, String> {
        match self.geometry(id, key)? {
            Param::Number(x) => Ok(*x),
            Param::List(_) => Err(format!("the {id} geometry `{key}` is a list, not a number")),
        }
    }

    fn list(&self, id: &str, key: &str) -> Result<Vec<f64>, String> {
        match self.geometry(id, key)? {
            Param::List(v) => Ok(v.clone()),
            Param::Number(x) => Ok(vec![*x]),
        }
    }
}

/// The claims, in the paper's order, then those beyond it.
static CLAIMS: &[Claim] = &[
    Claim {
        number: 1,
        claim: "Fig. 1 profiles are similar to the cited experiment's",
        paper: "stated (E_b/E_a = 5 against Klebert et al.)",
        judge: profiles::not_testable,
        rule: || "not testable: no experimental profile to compare with".into(),
    },
    Claim {
        number: 2,
        claim: "gamma at the boundaries is determined by the heating",
        paper: "stated",
        judge: profiles::walls_set_by_heating,
        rule: || {
            format!(
                "holds if the wall-layer gamma of the cases is ordered as E_a/E_b, each step beyond \
             {DISTINCT_SIGMA} combined standard errors, and in every case lies nearer E_a/E_b \
             than the bulk gamma by more than {COINCIDE_SIGMA} (jackknife) standard errors"
            )
        },
    },
    Claim {
        number: 3,
        claim: "... but changes to a nearly constant value in the bulk (Fig. 1)",
        paper: "stated",
        judge: profiles::nearly_constant,
        rule: || {
            format!(
                "per case: holds if |dome / wall-to-bulk change| is below {FLAT_FRACTION} by more \
             than {COINCIDE_SIGMA} standard errors, fails if above by more, else undecided"
            )
        },
    },
    Claim {
        number: 4,
        claim: "the bulk gamma depends on E_b/E_a (Fig. 1)",
        paper: "stated",
        judge: |r| profiles::bulk_depends(r, "fig1"),
        rule: shared::distinct_rule,
    },
    Claim {
        number: 5,
        claim: "the same holds in the taller box (Fig. 2)",
        paper: "stated",
        judge: |r| profiles::bulk_depends(r, "fig2"),
        rule: shared::distinct_rule,
    },
    Claim {
        number: 6,
        claim: "heavier discs segregate more to the centre in the taller box",
        paper: "stated (Fig. 2 caption)",
        judge: profiles::segregation,
        rule: || {
            format!(
                "holds if n_a/n_b at the centre falls from the lower to the taller box by more than \
             {DISTINCT_SIGMA} combined standard errors in every case"
            )
        },
    },
    Claim {
        number: 7,
        claim: "P(l) broadens and shifts to larger l with q, saturating at the half height",
        paper: "stated (16 d)",
        judge: trajectories::p_of_l,
        rule: || {
            format!(
                "shifts: the mean rises by more than {DISTINCT_SIGMA} combined standard errors from \
             each q range to the next and the peak (the highest bin) never falls by more than \
             one bin; broadens: the full width at half maximum never falls by more than one \
             bin; saturates: the peak of the last range lies within {PEAK_BINS} bins of the \
             half height"
            )
        },
    },
    Claim {
        number: 8,
        claim: "gamma(q) reaches a plateau after a small number of collisions",
        paper: "stated (about 10, after Dahl et al.)",
        judge: trajectories::plateau_onset,
        rule: || {
            format!(
                "per case: the onset is the lower edge of the earliest window of q from which every \
             later window, and the one above the plateau, lies within {COINCIDE_SIGMA} paired \
             standard errors of the plateau; holds if the onset is at most {PLATEAU_ONSET}, \
             fails otherwise or if the window above the plateau differs"
            )
        },
    },
    Claim {
        number: 9,
        claim: "the plateau of gamma(q) remains a function of E_b/E_a (Fig. 3)",
        paper: "stated",
        judge: trajectories::plateau_depends,
        rule: shared::distinct_rule,
    },
    Claim {
        number: 10,
        claim: "the wall-to-wall plateau coincides with the all-trajectory one",
        paper: "stated",
        judge: trajectories::wall_to_wall,
        rule: || {
            format!(
                "per case: coincide if the paired difference is within {COINCIDE_SIGMA} standard \
             errors of 0"
            )
        },
    },
    Claim {
        number: 11,
        claim: "model 2: gamma differs between the heatings even at large q_avg (Fig. 4)",
        paper: "stated",
        judge: models::model2_depends,
        rule: || {
            format!(
                "at the largest q_avg: holds if every pairwise difference exceeds \
             {DISTINCT_SIGMA} combined standard errors"
            )
        },
    },
    Claim {
        number: 12,
        claim: "model 3: gamma(q_avg -> infinity) for E_b/E_a = 1, 5, 25",
        paper: "0.926, 0.798, 0.755",
        judge: models::asymptotes,
        rule: || {
            "per partner rule and case: holds if the value rounds to the caption's digits".into()
        },
    },
    Claim {
        number: 13,
        claim: "models 2 and 3 agree reasonably, follow the same trend and do not converge",
        paper: "stated",
        judge: models::model2_against_model3,
        rule: || {
            format!(
                "same trend: no pair of cases ordered in model 2 against model 3's order by more \
             than {COINCIDE_SIGMA} standard errors at any q_avg; reasonable: the largest \
             |model 2 - model 3| is below the smallest separation of the cases in model 3 at \
             the largest q_avg; no convergence: there model 2's cases differ by more than \
             {DISTINCT_SIGMA} combined standard errors"
            )
        },
    },
    Claim {
        number: 14,
        claim: "beyond the paper: model 2 does not depend on the heated discs per step H",
        paper: "H not given",
        judge: models::heatings_per_step,
        rule: || {
            format!(
                "holds if every difference between the H values, in every case, is within \
             {COINCIDE_SIGMA} combined standard errors"
            )
        },
    },
    Claim {
        number: 15,
        claim: "the effect of the boundary is never forgotten, at the cost of a figure (height)",
        paper: "stated (conclusion); the taller boxes are left open",
        judge: height::height,
        rule: height::height_rule,
    },
    Claim {
        number: 16,
        claim: "the effect of the boundary is never forgotten, decided (height_long)",
        paper: "stated (conclusion); the taller boxes are left open",
        judge: height::height_long,
        rule: height::height_rule,
    },
];

/// Every claim judged on `results`: a row's outcome parts, or why it could
/// not be computed.
pub(crate) fn judge_all(results: &Results) -> Vec<Result<Judged, String>> {
    CLAIMS.iter().map(|c| (c.judge)(results)).collect()
}

/// The verdict table in Markdown. `seeds`, where given, are the same
/// claims judged on the reruns at other seeds: the last column counts the
/// seeds (the committed one included) whose outcome matches the committed
/// one part by part.
pub(crate) fn table(results: &Results, seeds: &[Vec<Result<Judged, String>>]) -> String {
    let rows = judge_all(results);
    let seeded = !seeds.is_empty();
    let mut s = String::from(
        "| # | claim of the paper | paper | reproduced (± one standard error) | verdict | rule |",
    );
    if seeded {
        s.push_str(" same verdict at |");
    }
    s.push('\n');
    s.push_str("|---|---|---|---|---|---|");
    if seeded {
        s.push_str("---|");
    }
    s.push('\n');
    // A cell may not hold a bare `|` (|x| in a rule, say).
    let cell = |t: &str| t.replace('|', "\\|");
    for (k, (claim, row)) in CLAIMS.iter().zip(&rows).enumerate() {
        let (reproduced, verdict) = match row {
            Ok(j) => (j.reproduced.clone(), format!("**{}**", j.verdict)),
            Err(why) => ("—".to_string(), format!("**not computed: {why}**")),
        };
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} |",
            claim.number,
            cell(claim.claim),
            cell(claim.paper),
            cell(&reproduced),
            cell(&verdict),
            cell(&(claim.rule)())
        ));
        if seeded {
            s.push_str(&format!(" {} |", same_at_seeds(row, seeds, k)));
        }
        s.push('\n');
    }
    s
}

/// The seed column of claim `k`: how many seeds (the committed one
/// included) give the committed outcome part by part. A claim no rerun can
/// judge (its target is one long run, calibrated from groups of its own
/// replicas instead of reruns) says so rather than count a seed that was
/// never run as a disagreement.
fn same_at_seeds(
    row: &Result<Judged, String>,
    seeds: &[Vec<Result<Judged, String>>],
    k: usize,
) -> String {
    if seeds.iter().all(|other| other[k].is_err()) {
        return "committed seed only (not rerun at other seeds)".to_string();
    }
    let same = seeds
        .iter()
        .filter(|other| match (row, &other[k]) {
            (Ok(a), Ok(b)) => a.parts == b.parts,
            _ => false,
        })
        .count()
        + usize::from(row.is_ok());
    format!("{same} of {} seeds", seeds.len() + 1)
}

#[cfg(test)]
mod fixtures {
    //! Hand-made summaries for the rules' tests.

    use crate::output::{Geometry, Statistic, Summary};
    use crate::stats::Estimate;

    pub(super) fn e(value: f64, stderr: f64) -> Estimate {
        Estimate { value, stderr }
    }

    pub(super) fn summary(target: &str, geometry: Geometry, stats: &[(&str, Estimate)]) -> Summary {
        Summary {
            geometry,
            ..Summary::for_test(
                target,
                1,
                stats.iter().map(|(n, v)| Statistic::new(*n, *v)).collect(),
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Also: the rows are numbered in the table's order.
    #[test]
    fn a_missing_summary_is_named_in_every_row_that_needs_it() {
        for (k, c) in CLAIMS.iter().enumerate() {
            assert_eq!(c.number, k + 1, "{}", c.claim);
        }
        let t = table(&Results::new(&[], "DIR"), &[]);
        assert_eq!(t.matches("not computed").count(), CLAIMS.len() - 1, "{t}");
        assert!(t.contains("needs the fig3 summary, which DIR lacks"), "{t}");
        assert!(t.contains("not testable here"), "{t}");
    }

    #[test]
    fn a_claim_no_seed_could_judge_is_not_counted_as_a_disagreement() {
        let ok = || {
            Ok(Judged::of(
                String::new(),
                vec![(String::new(), Outcome::Holds, String::new())],
            ))
        };
        let never = || -> Vec<Vec<Result<Judged, String>>> {
            (0..7).map(|_| vec![Err("no summary".into())]).collect()
        };
        assert_eq!(
            same_at_seeds(&ok(), &never(), 0),
            "committed seed only (not rerun at other seeds)"
        );
        let mut some = never();
        some[2][0] = ok();
        assert_eq!(same_at_seeds(&ok(), &some, 0), "2 of 8 seeds");
    }
}
