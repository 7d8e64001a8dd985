//! The scatter of independent estimates of one quantity against their
//! quoted standard errors: what `repro calibrate` measures across seeds.
//!
//! With values `v_k` quoted at `s_k` (k = 0..K), the weighted mean is
//! `m = sum(v_k / s_k^2) / sum(1 / s_k^2)`, `chi2 = sum((v_k - m)^2 / s_k^2)`
//! on `dof = K` degrees of freedom (one taken by the mean), `ratio =
//! sqrt(chi2 / dof)` (1 when the errors are right, in the mean) and `p` the
//! upper tail of the chi-squared distribution at `chi2`.

use serde::{Deserialize, Serialize};
use statrs::distribution::{ChiSquared, ContinuousCDF};

/// The scatter of a set of estimates about their weighted mean.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scatter {
    /// The inverse-variance weighted mean.
    pub weighted_mean: f64,
    /// `sum((v_k - weighted_mean)^2 / s_k^2)`.
    pub chi2: f64,
    /// Degrees of freedom: the number of estimates less one.
    pub dof: u64,
    /// `sqrt(chi2 / dof)`: the scatter in units of the quoted errors.
    pub ratio: f64,
    /// `P(X >= chi2)` for `X` chi-squared on `dof` degrees of freedom.
    pub p: f64,
}

impl Scatter {
    /// The scatter of `values` quoted at `stderrs` (same length), or `None`
    /// when there are fewer than two, or a value is not finite, or an error
    /// is not finite and positive (an exact value has no scatter to test).
    pub fn of(values: &[f64], stderrs: &[f64]) -> Option<Self> {
        if values.len() != stderrs.len()
            || values.len() < 2
            || !values.iter().all(|v| v.is_finite())
            || !stderrs.iter().all(|s| s.is_finite() && *s > 0.0)
        {
            return None;
        }
        let weights: Vec<f64> = stderrs.iter().map(|s| 1.0 / (s * s)).collect();
        let total: f64 = weights.iter().sum();
        let weighted_mean = values.iter().zip(&weights).map(|(v, w)| v * w).sum::<f64>() / total;
        let chi2: f64 = values
            .iter()
            .zip(&weights)
            .map(|(v, w)| (v - weighted_mean).powi(2) * w)
            .sum();
        let dof = values.len() as u64 - 1;
        let p = ChiSquared::new(dof as f64).ok()?.sf(chi2);
        Some(Self {
            weighted_mean,
            chi2,
            dof,
            ratio: (chi2 / dof as f64).sqrt(),
            p,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scatter_of_hand_made_numbers() {
        // Weights 1, 1/4, 1: mean (1 + 4/4 + 3) / (9/4) = 20/9; residuals
        // -11/9, 16/9, 7/9 give chi2 = (121 + 256/4 + 49)/81 = 26/9.
        let s = Scatter::of(&[1.0, 4.0, 3.0], &[1.0, 2.0, 1.0]).unwrap();
        assert!((s.weighted_mean - 20.0 / 9.0).abs() < 1e-15, "{s:?}");
        assert!((s.chi2 - 26.0 / 9.0).abs() < 1e-14, "{s:?}");
        assert_eq!(s.dof, 2);
        assert!((s.ratio - (13.0f64 / 9.0).sqrt()).abs() < 1e-14, "{s:?}");
        // On 2 degrees of freedom the upper tail is exp(-chi2/2).
        assert!((s.p - (-13.0f64 / 9.0).exp()).abs() < 1e-12, "{s:?}");
    }

    #[test]
    fn equal_values_have_no_scatter_and_p_one() {
        let s = Scatter::of(&[2.0; 4], &[0.1, 0.2, 0.3, 0.4]).unwrap();
        assert_eq!((s.chi2, s.ratio, s.p, s.dof), (0.0, 0.0, 1.0, 3));
    }

    #[test]
    fn exact_unknown_or_single_estimates_have_no_scatter() {
        assert!(Scatter::of(&[1.0, 2.0], &[0.0, 0.0]).is_none());
        assert!(Scatter::of(&[1.0, 2.0], &[0.1, f64::NAN]).is_none());
        assert!(Scatter::of(&[1.0, f64::INFINITY], &[0.1, 0.1]).is_none());
        assert!(Scatter::of(&[1.0], &[0.1]).is_none());
        assert!(Scatter::of(&[1.0, 2.0], &[0.1]).is_none());
    }
}
