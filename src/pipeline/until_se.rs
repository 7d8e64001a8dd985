//! Replicas until a standard error: the rule `repro run --until-se X` grows
//! a target's replica set by, round after round, until the largest standard
//! error of the chosen statistics is at most `X`.
//!
//! An error estimated from `R` independent replicas falls as `1/sqrt(R)`,
//! so a run at error `se` needs about `R (se/X)^2` replicas for error `X`.
//! The next round asks [`MARGIN`] times that, so that the noise of `se`
//! itself (an error from a few replicas is uncertain by tens of percent)
//! rarely costs one more round, and never fewer than `R + 1`, so that every
//! round adds a replica and the loop ends.
//!
//! Pure: the caller simulates the replicas, reports and writes.

use crate::output::{Statistic, selects};

/// The factor by which a round asks for more replicas than the
/// `1/sqrt(R)` law predicts.
pub const MARGIN: f64 = 1.1;

/// The statistic whose error decides the next round.
#[derive(Clone, Debug, PartialEq)]
pub struct Largest {
    /// Its name.
    pub name: String,
    /// Its standard error.
    pub stderr: f64,
}

/// Of `statistics`, the one with the largest standard error among those
/// `pattern` selects (a prefix with `*` wildcards, as the report's
/// statistic patterns), or among the headline statistics without a
/// pattern; `None` when no such statistic has an error to shrink. An exact
/// value (stderr 0) and a non-finite error are left out: neither falls
/// with more replicas. Ties go to the first in summary order.
pub fn largest(statistics: &[Statistic], pattern: Option<&str>) -> Option<Largest> {
    statistics
        .iter()
        .filter(|s| match pattern {
            Some(p) => selects(p, &s.name),
            None => s.headline,
        })
        .filter(|s| s.stderr.is_finite() && s.stderr > 0.0)
        .fold(None, |best: Option<&Statistic>, s| match best {
            Some(b) if b.stderr >= s.stderr => Some(b),
            _ => Some(s),
        })
        .map(|s| Largest {
            name: s.name.clone(),
            stderr: s.stderr,
        })
}

/// What to do after a round of `replicas` replicas.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// The error is at most the target: the run is done.
    Reached,
    /// Run this many replicas in all (more than now, at most the cap).
    Grow(u64),
    /// The cap is reached and the error is still above the target; about
    /// `needed` replicas would reach it.
    Capped {
        /// The `1/sqrt(R)` estimate of the replicas the target needs.
        needed: u64,
    },
}

/// The step after a round of `replicas` replicas whose largest error is
/// `stderr`, for the error `target` and at most `max_replicas` replicas:
/// `Grow(min(max_replicas, max(replicas + 1, ceil(replicas (stderr /
/// target)^2 MARGIN))))` while `stderr > target` and `replicas <
/// max_replicas`. Needs `stderr` finite and `target` finite and positive
/// (the command line checks `target`, [`largest`] `stderr`).
pub fn next(replicas: u64, stderr: f64, target: f64, max_replicas: u64) -> Step {
    if stderr <= target {
        return Step::Reached;
    }
    if replicas >= max_replicas {
        return Step::Capped {
            needed: needed(replicas, stderr, target),
        };
    }
    // `as u64` saturates, so a huge ratio gives the cap, not a wrap.
    let grown = (replicas as f64 * (stderr / target).powi(2) * MARGIN).ceil() as u64;
    Step::Grow(grown.max(replicas + 1).min(max_replicas))
}

/// About how many replicas reach `target` from `replicas` at `stderr`, by
/// the `1/sqrt(R)` law alone (no margin), for the message of a run stopped
/// by the cap; at least `replicas + 1` while `stderr > target`.
pub fn needed(replicas: u64, stderr: f64, target: f64) -> u64 {
    let n = (replicas as f64 * (stderr / target).powi(2)).round() as u64;
    if stderr > target {
        n.max(replicas + 1)
    } else {
        n.min(replicas)
    }
}

/// `stderr` in two significant digits, or more when two would print it
/// equal to `target` or on its other side (so that "0.0030 > 0.003" is
/// never printed).
pub fn shown(stderr: f64, target: f64) -> String {
    if !(stderr.is_finite() && stderr > 0.0) {
        return stderr.to_string();
    }
    let magnitude = stderr.log10().floor() as i32;
    for digits in 2..=17 {
        let decimals = (digits - 1 - magnitude).max(0) as usize;
        let text = format!("{stderr:.decimals$}");
        let rounded: f64 = text.parse().unwrap_or(stderr);
        if (rounded > target) == (stderr > target) && rounded != target {
            return text;
        }
    }
    stderr.to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::Estimate;

    fn stat(name: &str, stderr: f64, headline: bool) -> Statistic {
        let s = Statistic::new(name, Estimate { value: 1.0, stderr });
        if headline { s.headline() } else { s }
    }

    #[test]
    fn grows_by_the_square_of_the_error_ratio_with_the_margin() {
        // 16 (0.0041/0.003)^2 1.1 = 32.87.
        assert_eq!(next(16, 0.0041, 0.003, 256), Step::Grow(33));
        // 4 (0.02/0.01)^2 1.1 = 17.6.
        assert_eq!(next(4, 0.02, 0.01, 64), Step::Grow(18));
    }

    #[test]
    fn every_round_adds_at_least_one_replica() {
        // 5 (1.0001)^2 1.1 = 5.5: the margin alone gives the sixth.
        assert_eq!(next(5, 0.010001, 0.01, 64), Step::Grow(6));
        // Just above the target, from two replicas.
        assert_eq!(next(2, 0.01 + 1e-15, 0.01, 64), Step::Grow(3));
    }

    #[test]
    fn stops_at_the_target() {
        assert_eq!(next(16, 0.003, 0.003, 64), Step::Reached);
        assert_eq!(next(16, 0.0029, 0.003, 16), Step::Reached);
    }

    #[test]
    fn the_cap_bounds_the_growth_and_then_stops_the_loop() {
        // 48 (0.004/0.003)^2 1.1 = 93.9, capped at 64.
        assert_eq!(next(48, 0.004, 0.003, 64), Step::Grow(64));
        // At the cap: 64 (0.0035/0.003)^2 = 87.1.
        assert_eq!(next(64, 0.0035, 0.003, 64), Step::Capped { needed: 87 });
        // A cap equal to the first round's count stops after it.
        assert_eq!(next(4, 0.02, 0.01, 4), Step::Capped { needed: 16 });
        // A huge ratio saturates instead of wrapping.
        assert_eq!(next(4, 1e300, 1e-300, 100), Step::Grow(100));
    }

    #[test]
    fn the_estimate_of_a_stopped_run_is_more_than_it_ran() {
        assert_eq!(needed(64, 0.0030001, 0.003), 65);
        assert_eq!(needed(10, 0.02, 0.01), 40);
    }

    #[test]
    fn the_largest_error_among_the_selected_statistics() {
        let stats = [
            stat("gamma.a", 0.02, true),
            stat("gamma.b", 0.05, false),
            stat("gamma.c", 0.03, true),
            stat("ratio.a", 0.09, true),
        ];
        let l = largest(&stats, Some("gamma.*")).unwrap();
        assert_eq!((l.name.as_str(), l.stderr), ("gamma.b", 0.05));
        // Without a pattern: the headline statistics.
        assert_eq!(largest(&stats, None).unwrap().name, "ratio.a");
        // A pattern is a prefix: `gamma` selects every `gamma.*`.
        assert_eq!(largest(&stats, Some("gamma")).unwrap().name, "gamma.b");
        assert_eq!(largest(&stats, Some("*.a")).unwrap().name, "ratio.a");
        assert_eq!(largest(&stats, Some("missing")), None);
    }

    #[test]
    fn exact_values_and_non_finite_errors_are_left_out() {
        let stats = [
            stat("exact", 0.0, true),
            stat("broken", f64::NAN, true),
            stat("unbounded", f64::INFINITY, true),
            stat("estimated", 0.01, true),
        ];
        assert_eq!(largest(&stats, None).unwrap().name, "estimated");
        assert_eq!(largest(&stats[..3], None), None);
        assert_eq!(largest(&stats, Some("exact")), None);
    }

    #[test]
    fn ties_go_to_the_first_statistic() {
        let stats = [stat("first", 0.01, true), stat("second", 0.01, true)];
        assert_eq!(largest(&stats, None).unwrap().name, "first");
    }

    #[test]
    fn an_error_is_shown_on_its_side_of_the_target() {
        assert_eq!(shown(0.0041, 0.003), "0.0041");
        assert_eq!(shown(0.00289, 0.003), "0.0029");
        // Two digits would print 0.0030, equal to the target.
        assert_eq!(shown(0.003012, 0.003), "0.00301");
        assert_eq!(shown(0.0029996, 0.003), "0.0029996");
        assert_eq!(shown(0.035414, 0.02), "0.035");
        assert_eq!(shown(12.34, 1.0), "12");
    }
}
