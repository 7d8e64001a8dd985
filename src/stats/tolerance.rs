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
pub const EXACT_RELATIVE_TOLERANCE: f64 = 1e-9;

/// Compares `x` with `reference` given the combined standard error `sigma`
/// of their difference and the number of standard errors `k` allowed.
/// With `sigma == 0` the values are exact and must agree to
/// [`EXACT_RELATIVE_TOLERANCE`]; a NaN sigma (an error from one replica) fails.
pub fn compare(x: f64, reference: f64, sigma: f64, k: f64) -> Comparison {
    let d = x - reference;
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

#[cfg(test)]
mod tests {
    use super::*;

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
}
