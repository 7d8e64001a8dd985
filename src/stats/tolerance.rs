//! Comparisons of the form `|x - ref| <= k * sigma`.

/// Outcome of comparing a new value with a reference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Comparison {
    /// `(x - ref) / sigma`; 0 when both are equal, infinite when sigma is 0
    /// and they differ beyond the exact tolerance.
    pub z: f64,
    /// Whether the comparison passed.
    pub pass: bool,
}

/// Relative tolerance for values that carry no statistical error (closed
/// forms): they must agree to round-off, about 1e-9 relative.
pub(crate) const EXACT_RELATIVE_TOLERANCE: f64 = 1e-9;

/// Compares `x` with `reference` given the combined standard error `sigma`
/// of their difference and the number of standard errors `k` allowed.
/// With `sigma == 0` the values are exact and must agree to
/// `EXACT_RELATIVE_TOLERANCE`; a NaN sigma (an error from one replica) fails.
/// A value undefined on both sides (NaN, a fit that neither run could make)
/// agrees; undefined on one side only, it fails.
pub fn compare(x: f64, reference: f64, sigma: f64, k: f64) -> Comparison {
    let d = x - reference;
    if x.is_nan() && reference.is_nan() {
        return Comparison { z: 0.0, pass: true };
    }
    if !x.is_finite() || !reference.is_finite() || sigma.is_nan() {
        return Comparison {
            z: f64::NAN,
            pass: false,
        };
    }
    if sigma > 0.0 {
        let z = d / sigma;
        Comparison {
            z,
            pass: z.abs() <= k,
        }
    } else {
        let tol = EXACT_RELATIVE_TOLERANCE * reference.abs().max(1e-300);
        let pass = d.abs() <= tol;
        Comparison {
            z: if d == 0.0 {
                0.0
            } else if pass {
                d / tol
            } else {
                f64::INFINITY.copysign(d)
            },
            pass,
        }
    }
}

/// Compares two replica estimates `(value, stderr, replicas)`, `x` against
/// `reference`, allowing `k` standard errors of their difference.
///
/// Each standard error comes from the spread of its replicas, so with few
/// replicas it is itself uncertain and `d / sqrt(se_x^2 + se_r^2)` follows
/// Student's t (Welch's degrees of freedom), not the normal law: with 4
/// replicas a side, |t| > 4 happens 0.7% of the time instead of 0.006%,
/// and a 400-statistic snapshot fails a correct change about every time.
/// The t statistic is therefore mapped to the normal score with the same
/// tail probability, and `|score| <= k` is the test; `z` reports the score.
/// Unknown replica counts count as infinitely many (the plain normal rule).
pub fn compare_replicas(
    x: (f64, f64, Option<u64>),
    reference: (f64, f64, Option<u64>),
    k: f64,
) -> Comparison {
    let sigma = x.1.hypot(reference.1);
    let raw = compare(x.0, reference.0, sigma, k);
    if sigma.is_nan() || sigma <= 0.0 || !raw.z.is_finite() {
        return raw;
    }
    let z = normal_score(raw.z, welch_dof([(x.1, x.2), (reference.1, reference.2)]));
    Comparison {
        z,
        pass: z.abs() <= k,
    }
}

/// Welch-Satterthwaite degrees of freedom of a sum of variances `se^2`,
/// each from `n` replicas (`n - 1` degrees of freedom; `None` or an exact
/// value contributes none).
fn welch_dof(parts: [(f64, Option<u64>); 2]) -> f64 {
    let (mut var, mut denom) = (0.0, 0.0);
    for (se, n) in parts {
        let v = se * se;
        var += v;
        if let Some(n) = n.filter(|&n| n >= 2 && v > 0.0) {
            denom += v * v / (n - 1) as f64;
        }
    }
    if denom > 0.0 {
        var * var / denom
    } else {
        f64::INFINITY
    }
}

/// The normal score with the tail probability of `t` under Student's t
/// with `dof` degrees of freedom (computed from the smaller tail).
pub(crate) fn normal_score(t: f64, dof: f64) -> f64 {
    use statrs::distribution::{ContinuousCDF, Normal, StudentsT};
    if !dof.is_finite() {
        return t;
    }
    let tail = StudentsT::new(0.0, 1.0, dof)
        .expect("positive degrees of freedom")
        .cdf(-t.abs());
    let normal = Normal::standard();
    -normal.inverse_cdf(tail) * t.signum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn few_replicas_widen_the_rule_as_students_t() {
        // Equal errors from 4 + 4 replicas: Welch dof 6. t = 5 has p = 0.0025
        // two-sided, a normal score near 3.0 that passes k = 4; with many
        // replicas it is 5 and fails.
        let se = 0.001 / 2f64.sqrt();
        let few = compare_replicas((1.005, se, Some(4)), (1.0, se, Some(4)), 4.0);
        assert!(few.pass && (few.z - 3.02).abs() < 0.05, "{few:?}");
        let many = compare_replicas((1.005, se, None), (1.0, se, None), 4.0);
        assert!(!many.pass && (many.z - 5.0).abs() < 1e-9, "{many:?}");
        // One side exact-ish: dof 3. t_{3} = 12.92 is the two-sided 0.1%
        // point, normal score 3.29.
        let one = compare_replicas((1.01292, 0.001, Some(4)), (1.0, 0.0, None), 4.0);
        assert!((one.z - 3.29).abs() < 0.01, "{one:?}");
        // Exact values keep the round-off rule.
        assert!(!compare_replicas((0.5, 0.0, Some(4)), (0.5 + 1e-6, 0.0, Some(4)), 4.0).pass);
    }

    #[test]
    fn k_sigma_rule() {
        assert!(compare(1.0, 1.003, 0.001, 4.0).pass);
        assert!(!compare(1.0, 1.005, 0.001, 4.0).pass);
        assert!((compare(1.0, 1.002, 0.001, 4.0).z + 2.0).abs() < 1e-9);
    }

    #[test]
    fn exact_values_need_round_off_agreement() {
        assert!(compare(0.5, 0.5 + 1e-12, 0.0, 4.0).pass);
        assert!(!compare(0.5, 0.5 + 1e-6, 0.0, 4.0).pass);
        assert!(!compare(f64::NAN, 0.5, 1.0, 4.0).pass);
        assert!(!compare(0.5, 0.5, f64::NAN, 4.0).pass);
    }

    #[test]
    fn a_value_undefined_on_both_sides_agrees_and_on_one_side_fails() {
        assert!(compare(f64::NAN, f64::NAN, f64::NAN, 4.0).pass);
        assert!(compare(f64::NAN, f64::NAN, 0.0, 4.0).pass);
        assert!(!compare(0.5, f64::NAN, f64::NAN, 4.0).pass);
        assert!(!compare(f64::NAN, 0.5, 0.0, 4.0).pass);
    }
}
