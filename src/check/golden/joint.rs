//! The joint test over a snapshot's statistics: a rotation test whose null
//! law holds for any correlation between them, and the independence
//! chi-squared it replaces, kept for the null experiment.

use super::Row;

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

#[cfg(test)]
mod tests {
    use super::super::fixtures::{replicated, snap};
    use super::super::{K_SIGMA, compare_all};
    use super::*;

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
}
