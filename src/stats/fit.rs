//! The weighted least-squares fit of a finite-size law, `y(L) = s_inf + c
//! L^(-p)`, to estimates `y_k ± sigma_k` at sizes `L_k`: the limit `s_inf`
//! of a statistic as the system grows, with its standard error.
//!
//! The errors `sigma_k` are taken as known (independent replicas), so the
//! covariance of `(s_inf, c, p)` is `(J^T W J)^-1` at the optimum, with `W =
//! diag(1 / sigma_k^2)`, not rescaled by `chi2 / dof`; `chi2` then tests the
//! law itself, on `dof = n - 3` degrees of freedom.
//!
//! Invariant: a returned fit has its exponent strictly inside `(P_MIN,
//! P_MAX)`, finite errors and a covariance from a nonsingular normal
//! matrix. A fit whose best exponent lies on either limit is refused
//! (`FitError::ExponentAtLimit`): there the data do not determine a power
//! law, and the curvature at a constraint would not be its error.
//!
//! The method: for fixed `p` the model is linear in `(s_inf, c)`, solved
//! exactly, so `chi2` is first minimised over `p` alone (the profile, on a
//! grid in `ln p` fine enough that no minimum hides between its points,
//! then golden-section search). That replaces any set of starting values,
//! every one of which lies on the grid. Levenberg-Marquardt on all three
//! parameters then polishes the optimum, and the Newton step left there
//! must be negligible, or the fit has not converged.

use std::cmp::Ordering;
use std::fmt;

use statrs::distribution::{ChiSquared, ContinuousCDF};

use super::estimate::Estimate;

/// The largest exponent allowed.
const P_MAX: f64 = 10.0;
/// The smallest exponent tried: below it, over any span of sizes a
/// simulation can reach, `L^-p` is `1 - p ln L` to within rounding and the
/// law is a logarithm with a diverging amplitude, not a power.
const P_MIN: f64 = 1e-3;
/// Points of the profile grid, evenly spaced in `ln p`: a step of 0.08 in
/// `ln p`, well below the width of any minimum of the profile.
const GRID: usize = 120;
/// The Newton decrease of `chi2` still possible at a converged optimum: the
/// optimum is then within 1e-3 standard errors in every direction.
const CONVERGED: f64 = 1e-6;
/// Pivot below which a normal matrix scaled to unit diagonal is singular:
/// its parameters are then not all determined by the data.
const SINGULAR_PIVOT: f64 = 1e-12;

/// The fitted law, its covariance and its goodness of fit.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PowerLawFit {
    /// The limit at infinite size.
    pub s_inf: Estimate,
    /// The amplitude of the finite-size correction.
    pub c: Estimate,
    /// The exponent of the correction.
    pub p: Estimate,
    /// The covariance of `(s_inf, c, p)`, in that order: `(J^T W J)^-1`.
    pub covariance: [[f64; 3]; 3],
    /// `sum((y_k - y(L_k))^2 / sigma_k^2)` at the optimum.
    pub chi2: f64,
    /// Degrees of freedom, `n - 3`.
    pub dof: usize,
    /// `P(X >= chi2)` for `X` chi-squared on `dof` degrees of freedom; NaN
    /// when `dof` is 0, since three points are fitted exactly and leave
    /// nothing to test the law with.
    pub p_value: f64,
}

impl PowerLawFit {
    /// The fitted curve at size `l`, `s_inf + c l^-p` (for plotting).
    pub(crate) fn at(&self, l: f64) -> f64 {
        self.s_inf.value + self.c.value * l.powf(-self.p.value)
    }
}

/// Why a power law could not be fitted.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum FitError {
    /// Fewer than three points for three parameters.
    TooFewPoints(usize),
    /// A point with a size that is not finite and positive, a value that
    /// is not finite, or an error that is not finite and positive with a
    /// finite inverse square.
    BadPoint(usize),
    /// The normal matrix is singular: the sizes cannot separate the three
    /// parameters (all equal, only two distinct, or no correction, `c = 0`).
    Singular,
    /// The best exponent lies on a limit of `[P_MIN, P_MAX]` (module doc).
    ExponentAtLimit(f64),
    /// No finite optimum was found, or the one found is not a minimum.
    NoConvergence,
}

impl fmt::Display for FitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::TooFewPoints(n) => write!(f, "{n} points cannot fit 3 parameters"),
            Self::BadPoint(k) => write!(
                f,
                "point {k} needs a finite positive size, a finite value and a finite positive error"
            ),
            Self::Singular => write!(
                f,
                "the sizes do not determine s_inf, c and p (singular normal matrix)"
            ),
            Self::ExponentAtLimit(p) => write!(
                f,
                "the best exponent p = {p} lies on a limit of [{P_MIN}, {P_MAX}]: the data do not determine a power law"
            ),
            Self::NoConvergence => write!(f, "the fit did not converge"),
        }
    }
}

impl std::error::Error for FitError {}

/// One point, as the fit uses it: size, value, weight `1 / sigma^2`.
#[derive(Clone, Copy)]
struct Point {
    l: f64,
    y: f64,
    w: f64,
}

/// Fits `y(L) = s_inf + c L^(-p)` to `points`, each `(L_k, y_k ± sigma_k)`
/// (module doc for the method and the meaning of the errors).
pub(crate) fn fit_power_law_with_limit(
    points: &[(f64, Estimate)],
) -> Result<PowerLawFit, FitError> {
    let data = fit_data(points)?;
    let q = profile_minimum(&data)?;
    let start = linear(&data, q.exp()).ok_or(FitError::Singular)?;
    let theta = polish(&data, [start.s, start.c, q.exp()]);

    let p = theta[2];
    let edge = 1e-6;
    if p.ln() < P_MIN.ln() + edge || p.ln() > P_MAX.ln() - edge {
        return Err(FitError::ExponentAtLimit(p));
    }
    let normal = Normal::at(&data, theta);
    if !normal.chi2.is_finite() {
        return Err(FitError::NoConvergence);
    }
    let covariance = converged_covariance(&normal)?;
    let dof = data.len() - 3;
    let p_value = if dof == 0 {
        f64::NAN
    } else {
        ChiSquared::new(dof as f64).map_or(f64::NAN, |d| d.sf(normal.chi2))
    };
    let estimate = |i: usize| Estimate {
        value: theta[i],
        stderr: covariance[i][i].sqrt(),
    };
    Ok(PowerLawFit {
        s_inf: estimate(0),
        c: estimate(1),
        p: estimate(2),
        covariance,
        chi2: normal.chi2,
        dof,
        p_value,
    })
}

/// `points` as the fit uses them, checked: at least three, each with a
/// finite positive size, a finite value and a finite positive error with a
/// finite inverse square, at three distinct sizes or more.
fn fit_data(points: &[(f64, Estimate)]) -> Result<Vec<Point>, FitError> {
    if points.len() < 3 {
        return Err(FitError::TooFewPoints(points.len()));
    }
    let mut data = Vec::with_capacity(points.len());
    for (k, &(l, e)) in points.iter().enumerate() {
        let w = 1.0 / (e.stderr * e.stderr);
        let good = l.is_finite()
            && l > 0.0
            && e.value.is_finite()
            && e.stderr.is_finite()
            && e.stderr > 0.0
            && w.is_finite()
            && w > 0.0;
        if !good {
            return Err(FitError::BadPoint(k));
        }
        data.push(Point { l, y: e.value, w });
    }
    // Three parameters need three distinct sizes. With two the normal
    // matrix is singular in exact arithmetic, but near p = 0 rounding can
    // hide it from the pivot test, so it is decided here exactly.
    let mut sizes: Vec<f64> = data.iter().map(|d| d.l).collect();
    sizes.sort_by(f64::total_cmp);
    sizes.dedup();
    if sizes.len() < 3 {
        return Err(FitError::Singular);
    }
    Ok(data)
}

/// The minimum of the profile `chi2(q)`, `q = ln p`: the best point of a
/// grid over `[ln P_MIN, ln P_MAX]`, refined by golden-section search
/// between its neighbours.
fn profile_minimum(data: &[Point]) -> Result<f64, FitError> {
    let (q_lo, q_hi) = (P_MIN.ln(), P_MAX.ln());
    let q_at = |k: usize| q_lo + (q_hi - q_lo) * k as f64 / (GRID - 1) as f64;
    let profile: Vec<Option<Linear>> = (0..GRID).map(|k| linear(data, q_at(k).exp())).collect();
    if profile.iter().all(Option::is_none) {
        return Err(FitError::Singular);
    }
    let chi2_at = |q: f64| linear(data, q.exp()).map_or(f64::INFINITY, |s| s.chi2);
    let best = (0..GRID)
        .filter_map(|k| profile[k].map(|s| (k, s.chi2)))
        .filter(|(_, chi2)| chi2.is_finite())
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(k, _)| k)
        .ok_or(FitError::NoConvergence)?;
    let (a, b) = (q_at(best.saturating_sub(1)), q_at((best + 1).min(GRID - 1)));
    Ok(golden_section(chi2_at, a, b))
}

/// The covariance `(J^T W J)^-1` at the optimum `normal`, once the Newton
/// decrease of `chi2` still possible there shows it converged.
fn converged_covariance(normal: &Normal) -> Result<[[f64; 3]; 3], FitError> {
    let covariance = inverse(&normal.a).ok_or(FitError::Singular)?;
    let newton_decrease: f64 = (0..3)
        .map(|i| {
            (0..3)
                .map(|j| normal.g[i] * covariance[i][j] * normal.g[j])
                .sum::<f64>()
        })
        .sum();
    if newton_decrease.is_nan() || newton_decrease > CONVERGED {
        return Err(FitError::NoConvergence);
    }
    Ok(covariance)
}

/// The exact weighted fit of `s + c x` with `x = L^-p` at fixed `p`.
#[derive(Clone, Copy)]
struct Linear {
    s: f64,
    c: f64,
    chi2: f64,
}

/// [`Linear`] at exponent `p`, or `None` when the `x_k` do not spread (all
/// sizes equal, or `L^-p` underflowing): sums are centred on the weighted
/// mean so that a small spread is not lost to cancellation.
fn linear(data: &[Point], p: f64) -> Option<Linear> {
    let x = |d: &Point| d.l.powf(-p);
    let total: f64 = data.iter().map(|d| d.w).sum();
    let x_mean = data.iter().map(|d| d.w * x(d)).sum::<f64>() / total;
    let y_mean = data.iter().map(|d| d.w * d.y).sum::<f64>() / total;
    let (mut sxx, mut sxy, mut x2) = (0.0, 0.0, 0.0);
    for d in data {
        let dx = x(d) - x_mean;
        sxx += d.w * dx * dx;
        sxy += d.w * dx * (d.y - y_mean);
        x2 += d.w * x(d) * x(d);
    }
    if !sxx.is_finite() || sxx <= 1e-14 * x2 {
        return None;
    }
    let c = sxy / sxx;
    let s = y_mean - c * x_mean;
    let chi2 = data
        .iter()
        .map(|d| d.w * (d.y - s - c * x(d)).powi(2))
        .sum();
    Some(Linear { s, c, chi2 })
}

/// The minimum of `f` on `[a, b]` by golden-section search, to rounding.
fn golden_section(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (b - r * (b - a), a + r * (b - a));
    let (mut f1, mut f2) = (f(x1), f(x2));
    // Each step keeps 0.618 of the bracket: 80 take 0.2 to 1e-17.
    for _ in 0..80 {
        if f1 <= f2 {
            b = x2;
            (x2, f2) = (x1, f1);
            x1 = b - r * (b - a);
            f1 = f(x1);
        } else {
            a = x1;
            (x1, f1) = (x2, f2);
            x2 = a + r * (b - a);
            f2 = f(x2);
        }
    }
    if f1 <= f2 { x1 } else { x2 }
}

/// The Gauss-Newton normal equations at `theta = (s_inf, c, p)`: `a = J^T W
/// J`, `g = J^T W r` with `r = y - y(L)`, and `chi2`.
struct Normal {
    a: [[f64; 3]; 3],
    g: [f64; 3],
    chi2: f64,
}

impl Normal {
    fn at(data: &[Point], [s, c, p]: [f64; 3]) -> Self {
        let mut n = Self {
            a: [[0.0; 3]; 3],
            g: [0.0; 3],
            chi2: 0.0,
        };
        for d in data {
            let x = d.l.powf(-p);
            let r = d.y - s - c * x;
            let jac = [1.0, x, -c * d.l.ln() * x];
            for i in 0..3 {
                for j in 0..3 {
                    n.a[i][j] += d.w * jac[i] * jac[j];
                }
                n.g[i] += d.w * jac[i] * r;
            }
            n.chi2 += d.w * r * r;
        }
        n
    }
}

/// Levenberg-Marquardt from `theta`, keeping `p` in `(0, P_MAX]`. It only
/// ever accepts a step that lowers `chi2`, so it returns a point at least
/// as good as `theta`.
fn polish(data: &[Point], mut theta: [f64; 3]) -> [f64; 3] {
    let mut lambda = 1e-3;
    let mut current = Normal::at(data, theta);
    for _ in 0..200 {
        let mut damped = current.a;
        for (i, row) in damped.iter_mut().enumerate() {
            row[i] *= 1.0 + lambda;
        }
        let step = inverse(&damped)
            .map(|inv| [0, 1, 2].map(|i| (0..3).map(|j| inv[i][j] * current.g[j]).sum::<f64>()));
        let trial = step.map(|d| [theta[0] + d[0], theta[1] + d[1], theta[2] + d[2]]);
        let accepted = trial
            .filter(|t| t[2] > 0.0 && t[2] <= P_MAX)
            .map(|t| (t, Normal::at(data, t)))
            .filter(|(_, n)| n.chi2 < current.chi2);
        match accepted {
            Some((t, n)) => {
                let gain = current.chi2 - n.chi2;
                let done = gain <= 1e-15 * current.chi2;
                (theta, current) = (t, n);
                lambda = (lambda * 0.1).max(1e-12);
                if done {
                    break;
                }
            }
            None => {
                lambda *= 10.0;
                // No step lowers chi2 even as a short gradient step: the
                // point is a minimum to rounding.
                if lambda > 1e12 {
                    break;
                }
            }
        }
    }
    theta
}

/// The inverse of a symmetric positive definite 3 x 3 matrix, or `None` if
/// it is singular. It is scaled to unit diagonal first, so that parameters
/// of very different sizes do not make a good matrix look singular.
fn inverse(a: &[[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    if !a.iter().flatten().all(|v| v.is_finite()) || !(0..3).all(|i| a[i][i] > 0.0) {
        return None;
    }
    let scale = [0, 1, 2].map(|i| 1.0 / a[i][i].sqrt());
    let b = [0, 1, 2].map(|i| [0, 1, 2].map(|j| a[i][j] * scale[i] * scale[j]));
    // Cholesky, b = L L^T.
    let mut l = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..=i {
            let sum = b[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>();
            if i == j {
                if sum.is_nan() || sum <= SINGULAR_PIVOT {
                    return None;
                }
                l[i][i] = sum.sqrt();
            } else {
                l[i][j] = sum / l[j][j];
            }
        }
    }
    // b^-1 = L^-T L^-1, L^-1 row by row (forward substitution).
    let mut l_inv = [[0.0; 3]; 3];
    for i in 0..3 {
        let row = [0, 1, 2].map(|j| match j.cmp(&i) {
            Ordering::Greater => 0.0,
            Ordering::Equal => 1.0 / l[i][i],
            Ordering::Less => -(j..i).map(|k| l[i][k] * l_inv[k][j]).sum::<f64>() / l[i][i],
        });
        l_inv[i] = row;
    }
    let inv = [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| {
            let b_inv: f64 = (0..3).map(|k| l_inv[k][i] * l_inv[k][j]).sum();
            b_inv * scale[i] * scale[j]
        })
    });
    Some(inv)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seeds;
    use rand::RngExt;
    use rand_distr::StandardNormal;

    const SIZES: [f64; 5] = [16.0, 32.0, 64.0, 128.0, 256.0];
    const TRUTH: [f64; 3] = [0.01, 3.0, 1.2];

    fn law([s, c, p]: [f64; 3], l: f64) -> f64 {
        s + c * l.powf(-p)
    }

    fn exact(sizes: &[f64], sigma: f64) -> Vec<(f64, Estimate)> {
        sizes
            .iter()
            .map(|&l| {
                let e = Estimate {
                    value: law(TRUTH, l),
                    stderr: sigma,
                };
                (l, e)
            })
            .collect()
    }

    fn relative(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    #[test]
    fn exact_data_are_recovered_with_no_chi2() {
        let fit = fit_power_law_with_limit(&exact(&SIZES, 1e-6)).unwrap();
        for (got, want) in [fit.s_inf, fit.c, fit.p].iter().zip(TRUTH) {
            assert!(relative(got.value, want) < 1e-6, "{fit:?}");
            assert!(got.stderr > 0.0 && got.stderr.is_finite(), "{fit:?}");
        }
        assert!(fit.chi2 < 1e-12, "{fit:?}");
        assert_eq!(fit.dof, 2);
        assert!((fit.p_value - 1.0).abs() < 1e-9, "{fit:?}");
        for l in [16.0, 100.0, 1e4] {
            assert!(relative(fit.at(l), law(TRUTH, l)) < 1e-6, "{fit:?}");
        }
        // The covariance is symmetric, its diagonal the squared errors.
        for i in 0..3 {
            for j in 0..3 {
                let (a, b) = (fit.covariance[i][j], fit.covariance[j][i]);
                assert!((a - b).abs() <= 1e-12 * a.abs().max(b.abs()), "{fit:?}");
            }
        }
        assert_eq!(fit.s_inf.stderr, fit.covariance[0][0].sqrt());
    }

    #[test]
    fn the_errors_are_taken_as_known_and_scale_with_sigma() {
        // Exact data: the covariance is (J^T W J)^-1, so it goes as sigma^2
        // whatever chi2 is (no rescaling by chi2 / dof).
        let small = fit_power_law_with_limit(&exact(&SIZES, 1e-6)).unwrap();
        let large = fit_power_law_with_limit(&exact(&SIZES, 1e-4)).unwrap();
        let ratio = large.s_inf.stderr / small.s_inf.stderr;
        assert!(relative(ratio, 100.0) < 1e-4, "{ratio}");
    }

    #[test]
    fn three_points_are_fitted_exactly_and_leave_no_test() {
        let fit = fit_power_law_with_limit(&exact(&[16.0, 64.0, 256.0], 1e-6)).unwrap();
        assert_eq!(fit.dof, 0);
        assert!(fit.p_value.is_nan(), "{fit:?}");
        assert!(relative(fit.s_inf.value, TRUTH[0]) < 1e-6, "{fit:?}");
        assert!(relative(fit.p.value, TRUTH[2]) < 1e-6, "{fit:?}");
    }

    /// Noisy datasets of the law at the five sizes: the quoted error of
    /// `s_inf` covers the truth at the normal rate, and `chi2` is
    /// distributed as it should be (its p-values uniform). Each rate is
    /// checked within 4 binomial standard errors of its expectation.
    #[test]
    fn errors_cover_the_truth_and_p_values_are_uniform_over_noisy_datasets() {
        let trials = 400;
        // The correction is then 8 sigma at the largest size and 200 at
        // the smallest: resolved, so that p is determined.
        let sigma = 5e-4;
        let mut rng = seeds::rng(7, &[]);
        let (mut covered, mut low_p) = (0usize, 0usize);
        for _ in 0..trials {
            let points: Vec<(f64, Estimate)> = SIZES
                .iter()
                .map(|&l| {
                    let noise: f64 = rng.sample(StandardNormal);
                    let e = Estimate {
                        value: law(TRUTH, l) + sigma * noise,
                        stderr: sigma,
                    };
                    (l, e)
                })
                .collect();
            let fit = fit_power_law_with_limit(&points).unwrap();
            covered += usize::from((fit.s_inf.value - TRUTH[0]).abs() < 2.0 * fit.s_inf.stderr);
            low_p += usize::from(fit.p_value < 0.05);
        }
        let band = |rate: f64, hits: usize| {
            let n = trials as f64;
            let se = (rate * (1.0 - rate) / n).sqrt();
            let got = hits as f64 / n;
            assert!(
                (got - rate).abs() < 4.0 * se,
                "rate {got} against {rate} ± 4 x {se}"
            );
        };
        // P(|Z| < 2) for a standard normal Z.
        band(0.9545, covered);
        band(0.05, low_p);
    }

    #[test]
    fn too_few_points_are_an_error() {
        let good = exact(&SIZES, 1e-3);
        assert_eq!(
            fit_power_law_with_limit(&good[..2]),
            Err(FitError::TooFewPoints(2))
        );
        assert_eq!(
            fit_power_law_with_limit(&[]),
            Err(FitError::TooFewPoints(0))
        );
    }

    #[test]
    fn a_bad_size_value_or_error_names_its_point() {
        let good = exact(&SIZES, 1e-3);
        for (k, l, value, stderr) in [
            (1, 0.0, 0.1, 1e-3),
            (2, -4.0, 0.1, 1e-3),
            (0, f64::NAN, 0.1, 1e-3),
            (3, f64::INFINITY, 0.1, 1e-3),
            (4, 8.0, f64::NAN, 1e-3),
            (1, 8.0, 0.1, 0.0),
            (2, 8.0, 0.1, -1e-3),
            (3, 8.0, 0.1, f64::NAN),
            (0, 8.0, 0.1, 1e-200),
        ] {
            let mut points = good.clone();
            points[k] = (l, Estimate { value, stderr });
            assert_eq!(
                fit_power_law_with_limit(&points),
                Err(FitError::BadPoint(k)),
                "{points:?}"
            );
        }
    }

    #[test]
    fn fewer_than_three_distinct_sizes_are_singular() {
        // All sizes equal, or only two distinct: p is not determined.
        let good = exact(&SIZES, 1e-3);
        let same: Vec<_> = (0..4).map(|k| (32.0, good[k].1)).collect();
        assert_eq!(fit_power_law_with_limit(&same), Err(FitError::Singular));
        for sizes in [[16.0, 16.0, 256.0, 256.0], [16.0, 256.0, 16.0, 16.0]] {
            let two = exact(&sizes, 1e-3);
            assert_eq!(fit_power_law_with_limit(&two), Err(FitError::Singular));
        }
    }

    #[test]
    fn no_correction_or_a_growing_one_is_refused() {
        // The exponent runs to a limit.
        let flat = exact(&SIZES, 1e-3)
            .into_iter()
            .map(|(l, e)| (l, Estimate { value: 0.5, ..e }))
            .collect::<Vec<_>>();
        assert!(fit_power_law_with_limit(&flat).is_err());
        let growing: Vec<_> = SIZES
            .iter()
            .map(|&l| {
                (
                    l,
                    Estimate {
                        value: l.ln(),
                        stderr: 1e-3,
                    },
                )
            })
            .collect();
        assert!(matches!(
            fit_power_law_with_limit(&growing),
            Err(FitError::ExponentAtLimit(_))
        ));
    }

    #[test]
    fn an_overflowing_chi2_does_not_converge() {
        let huge: Vec<_> = SIZES
            .iter()
            .map(|&l| {
                (
                    l,
                    Estimate {
                        value: 1e300 / l,
                        stderr: 1e-3,
                    },
                )
            })
            .collect();
        assert_eq!(
            fit_power_law_with_limit(&huge),
            Err(FitError::NoConvergence)
        );
    }

    #[test]
    fn every_error_prints() {
        for e in [
            FitError::TooFewPoints(2),
            FitError::BadPoint(1),
            FitError::Singular,
            FitError::ExponentAtLimit(10.0),
            FitError::NoConvergence,
        ] {
            assert!(!e.to_string().is_empty());
        }
    }
}
