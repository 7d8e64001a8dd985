//! What the rules share: the formatting of estimates and heating cases,
//! and the two comparisons most rules are made of.

use super::{COINCIDE_SIGMA, DISTINCT_SIGMA, Outcome, Results};
use crate::output::Statistic;
use crate::stats::Estimate;

pub(super) fn fmt(e: Estimate) -> String {
    crate::output::format_estimate(&Statistic::new("", e))
}

pub(super) fn z(e: Estimate) -> f64 {
    e.value / e.stderr
}

pub(super) fn case_label(r: f64) -> String {
    format!("E_b/E_a = {r}")
}

pub(super) fn listing(values: &[(String, Estimate)]) -> String {
    values
        .iter()
        .map(|(k, e)| format!("{k}: {}", fmt(*e)))
        .collect::<Vec<_>>()
        .join("; ")
}

/// Every pairwise difference of independent estimates beyond
/// [`DISTINCT_SIGMA`] combined errors; fails if one is within
/// [`COINCIDE_SIGMA`], else undecided.
pub(super) fn distinct(values: &[(String, Estimate)]) -> (Outcome, String) {
    let mut worst = f64::INFINITY;
    for (i, (_, a)) in values.iter().enumerate() {
        for (_, b) in &values[i + 1..] {
            worst = worst.min(z(a.minus(*b)).abs());
        }
    }
    let o = if worst > DISTINCT_SIGMA {
        Outcome::Holds
    } else if worst < COINCIDE_SIGMA {
        Outcome::Fails
    } else {
        Outcome::Undecided
    };
    (o, format!("smallest pairwise difference {worst:.1} sigma"))
}

/// Coincide within [`COINCIDE_SIGMA`], else differ.
pub(super) fn coincide(d: Estimate) -> (Outcome, String) {
    let zz = z(d);
    if zz.abs() < COINCIDE_SIGMA {
        (Outcome::Holds, format!("z = {zz:.1}"))
    } else {
        (Outcome::Fails, format!("differ by {zz:.1} sigma"))
    }
}

/// The heating cases a summary records.
pub(super) fn cases(r: &Results, id: &str) -> Result<Vec<f64>, String> {
    r.list(id, "energy_ratios")
}

/// Each heating case of `id`, labelled, with its statistic `name(case)`.
pub(super) fn per_case(
    r: &Results,
    id: &str,
    name: impl Fn(f64) -> String,
) -> Result<Vec<(String, Estimate)>, String> {
    cases(r, id)?
        .into_iter()
        .map(|c| Ok((case_label(c), r.get(id, &name(c))?)))
        .collect()
}

/// The rule of [`distinct`].
pub(super) fn distinct_rule() -> String {
    format!(
        "holds if every pairwise difference exceeds {DISTINCT_SIGMA} combined standard errors, \
         fails if one is within {COINCIDE_SIGMA}"
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::verdict::fixtures::e;

    #[test]
    fn rules_judge_by_their_stated_thresholds() {
        let far = [("x".into(), e(1.0, 0.01)), ("y".into(), e(0.8, 0.01))];
        assert_eq!(distinct(&far).0, Outcome::Holds);
        let near = [("x".into(), e(1.0, 0.05)), ("y".into(), e(0.9, 0.05))];
        assert_eq!(distinct(&near).0, Outcome::Fails);
        let between = [("x".into(), e(1.0, 0.01)), ("y".into(), e(0.94, 0.01))];
        assert_eq!(distinct(&between).0, Outcome::Undecided);
        assert_eq!(coincide(e(0.02, 0.01)).0, Outcome::Holds);
        assert_eq!(coincide(e(0.04, 0.01)).0, Outcome::Fails);
        assert_eq!(Outcome::above(e(0.2, 0.01), 0.1, 3.0), Outcome::Holds);
        assert_eq!(Outcome::above(e(0.05, 0.01), 0.1, 3.0), Outcome::Fails);
        assert_eq!(Outcome::above(e(0.11, 0.01), 0.1, 3.0), Outcome::Undecided);
    }
}
