//! Estimators over independent replicas.

use serde::{Deserialize, Serialize};

/// A value with its standard error (0 where the value is exact).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// Best estimate.
    pub value: f64,
    /// One standard error of `value`; 0 for a value computed exactly.
    pub stderr: f64,
}

impl Estimate {
    /// An exact value (closed form), with zero standard error.
    pub fn exact(value: f64) -> Self {
        Self { value, stderr: 0.0 }
    }

    /// The stationarity check of a statistic: its estimates from the first
    /// (`self`) and the second half of every replica's sampling window, as
    /// the normal score `(second - first) / sqrt(se_1^2 + se_2^2)`. The
    /// halves of one replica are positively correlated, so the score is
    /// conservative. A z has unit standard deviation, its stated error.
    pub fn stationarity_z(self, second: Estimate) -> Estimate {
        Estimate {
            value: (second.value - self.value) / self.stderr.hypot(second.stderr),
            stderr: 1.0,
        }
    }

    /// The estimate of `factor` times the quantity.
    pub fn scaled(self, factor: f64) -> Estimate {
        Estimate {
            value: self.value * factor,
            stderr: self.stderr * factor.abs(),
        }
    }

    /// `self - other` for independent estimates (errors add in quadrature).
    pub fn minus(self, other: Estimate) -> Estimate {
        Estimate {
            value: self.value - other.value,
            stderr: self.stderr.hypot(other.stderr),
        }
    }
}

/// Mean of independent replica values, with the standard error of the mean.
#[derive(Clone, Debug, Default)]
pub struct MeanOfReplicas {
    values: Vec<f64>,
}

impl MeanOfReplicas {
    /// An empty estimator.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds one replica's value.
    pub fn push(&mut self, x: f64) {
        self.values.push(x);
    }

    /// Number of replicas.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// True when no replica has been added.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Mean and standard error (sample standard deviation / sqrt(n)).
    /// With a single replica the error is unknown and reported as NaN.
    pub fn estimate(&self) -> Estimate {
        let n = self.values.len() as f64;
        let mean = self.values.iter().sum::<f64>() / n;
        let var = self.values.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
        Estimate {
            value: mean,
            stderr: (var / n).sqrt(),
        }
    }
}

/// Ratio of two pooled means, `sum(x_r) / sum(y_r)`, over replicas `r` of equal
/// weight (e.g. gamma = mean energy of a / mean energy of b).
///
/// The standard error is the delta-method (linearised) error of a ratio
/// estimator, computed from the replica residuals `x_r - R y_r`; it is
/// asymptotically the same as the jackknife error and needs no resampling.
#[derive(Clone, Debug, Default)]
pub struct RatioOfReplicaMeans {
    pairs: Vec<(f64, f64)>,
}

impl RatioOfReplicaMeans {
    /// An empty estimator.
    pub fn new() -> Self {
        Self::default()
    }

    /// The estimate from every replica's (numerator, denominator), pushed
    /// in the iterator's order.
    pub fn of(pairs: impl IntoIterator<Item = (f64, f64)>) -> Estimate {
        let mut e = Self::new();
        for (x, y) in pairs {
            e.push(x, y);
        }
        e.estimate()
    }

    /// gamma from the replicas' mean energies `[a, b]` (CONVENTIONS.md,
    /// "Estimators and errors").
    pub fn gamma(energies: impl IntoIterator<Item = [f64; 2]>) -> Estimate {
        Self::of(energies.into_iter().map(|[a, b]| (a, b)))
    }

    /// `R_1 - R_2` for two ratios of pooled means measured on the same
    /// replicas: replica `r` gives `[(x1_r, y1_r), (x2_r, y2_r)]`. The value
    /// is exactly the difference of the two [`RatioOfReplicaMeans::estimate`]
    /// values. The error is the delta-method one of the difference: each
    /// replica's linearised residuals of the two ratios,
    /// `u_r = (x1_r - R_1 y1_r)/ybar_1 - (x2_r - R_2 y2_r)/ybar_2`, are
    /// subtracted before squaring, `SE^2 = sum u_r^2 / (n (n-1))`, so the
    /// correlation of the two within a replica is kept (it cancels most of
    /// the error when both come from the same run).
    pub fn paired_difference(pairs: impl IntoIterator<Item = [(f64, f64); 2]>) -> Estimate {
        let (mut first, mut second) = (Self::new(), Self::new());
        for [(x1, y1), (x2, y2)] in pairs {
            first.push(x1, y1);
            second.push(x2, y2);
        }
        let (r1, r2) = (first.estimate().value, second.estimate().value);
        let n = first.len() as f64;
        let ybar = |e: &Self| e.pairs.iter().map(|p| p.1).sum::<f64>() / n;
        let (y1, y2) = (ybar(&first), ybar(&second));
        let ss: f64 = first
            .pairs
            .iter()
            .zip(&second.pairs)
            .map(|(a, b)| ((a.0 - r1 * a.1) / y1 - (b.0 - r2 * b.1) / y2).powi(2))
            .sum();
        Estimate {
            value: r1 - r2,
            stderr: (ss / (n * (n - 1.0))).sqrt(),
        }
    }

    /// `gamma_1 - gamma_2` from each replica's two pairs of mean energies
    /// `[[a_1, b_1], [a_2, b_2]]` ([`RatioOfReplicaMeans::paired_difference`]).
    pub fn gamma_difference(energies: impl IntoIterator<Item = [[f64; 2]; 2]>) -> Estimate {
        Self::paired_difference(
            energies
                .into_iter()
                .map(|[[a1, b1], [a2, b2]]| [(a1, b1), (a2, b2)]),
        )
    }

    /// Adds one replica's (numerator, denominator) means.
    pub fn push(&mut self, x: f64, y: f64) {
        self.pairs.push((x, y));
    }

    /// Number of replicas.
    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    /// True when no replica has been added.
    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// The pooled ratio and its standard error. Sums run in replica order,
    /// so the result does not depend on which thread ran which replica.
    pub fn estimate(&self) -> Estimate {
        let n = self.pairs.len() as f64;
        let sx: f64 = self.pairs.iter().map(|p| p.0).sum();
        let sy: f64 = self.pairs.iter().map(|p| p.1).sum();
        let r = sx / sy;
        let ybar = sy / n;
        let ss: f64 = self.pairs.iter().map(|(x, y)| (x - r * y).powi(2)).sum();
        let var = ss / (n * (n - 1.0) * ybar * ybar);
        Estimate {
            value: r,
            stderr: var.sqrt(),
        }
    }
}

/// The mean over `K` cells (z-bins, say) of each cell's ratio of pooled
/// means, `(1/K) sum_k sum_r x_rk / sum_r y_rk`, over replicas `r` of equal
/// weight: the average of a plotted ratio profile over a region.
///
/// The standard error is the delta-method error from the replica residuals
/// `u_r = (1/K) sum_k (x_rk - R_k y_rk) / ybar_k`; with one cell it is
/// [`RatioOfReplicaMeans`]'s.
#[derive(Clone, Debug, Default)]
pub struct MeanOfRatios {
    replicas: Vec<Vec<(f64, f64)>>,
}

impl MeanOfRatios {
    /// An empty estimator.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds one replica's (numerator, denominator) of every cell, the same
    /// cells in the same order for every replica.
    pub fn push(&mut self, cells: Vec<(f64, f64)>) {
        self.replicas.push(cells);
    }

    /// The mean ratio and its standard error. Sums run in replica order.
    pub fn estimate(&self) -> Estimate {
        let n = self.replicas.len();
        let k = self.replicas.first().map_or(0, Vec::len);
        assert!(
            self.replicas.iter().all(|r| r.len() == k),
            "every replica needs the same cells"
        );
        let sum = |c: usize, pick: fn(&(f64, f64)) -> f64| -> f64 {
            self.replicas.iter().map(|r| pick(&r[c])).sum()
        };
        let ratio: Vec<f64> = (0..k).map(|c| sum(c, |p| p.0) / sum(c, |p| p.1)).collect();
        let ybar: Vec<f64> = (0..k).map(|c| sum(c, |p| p.1) / n as f64).collect();
        let value = ratio.iter().sum::<f64>() / k as f64;
        let ss: f64 = self
            .replicas
            .iter()
            .map(|r| {
                let u: f64 = (0..k)
                    .map(|c| (r[c].0 - ratio[c] * r[c].1) / ybar[c])
                    .sum::<f64>()
                    / k as f64;
                u * u
            })
            .sum();
        let nf = n as f64;
        Estimate {
            value,
            stderr: (ss / (nf * (nf - 1.0))).sqrt(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_of_replicas_matches_textbook() {
        let mut m = MeanOfReplicas::new();
        for x in [1.0, 2.0, 3.0, 4.0] {
            m.push(x);
        }
        let e = m.estimate();
        assert_eq!(e.value, 2.5);
        // sample variance 5/3, stderr sqrt(5/12)
        assert!((e.stderr - (5.0f64 / 12.0).sqrt()).abs() < 1e-15);
    }

    #[test]
    fn mean_of_ratios_of_one_cell_is_the_ratio_of_means() {
        let pairs = [(1.0, 2.0), (2.5, 2.0), (1.7, 3.1), (0.9, 1.4)];
        let mut m = MeanOfRatios::new();
        for &p in &pairs {
            m.push(vec![p]);
        }
        let (a, b) = (m.estimate(), RatioOfReplicaMeans::of(pairs));
        assert!((a.value - b.value).abs() < 1e-15);
        assert!((a.stderr - b.stderr).abs() < 1e-15);
    }

    #[test]
    fn mean_of_ratios_weighs_cells_equally_not_by_their_denominators() {
        // Cell 0: ratio 1 with large denominators; cell 1: ratio 3, small.
        let mut m = MeanOfRatios::new();
        for r in 0..4 {
            let e = 0.01 * r as f64;
            m.push(vec![(100.0 + e, 100.0), (3.0 + e, 1.0)]);
        }
        let e = m.estimate();
        assert!(
            (e.value - (1.0 + 3.0 + 0.015 + 0.0015) / 2.0).abs() < 1e-3,
            "{e:?}"
        );
        // The pooled ratio would be (400 + 12) / 404, near 1.02.
        let pooled = RatioOfReplicaMeans::of((0..4).map(|_| (103.0, 101.0)));
        assert!(pooled.value < 1.1);
    }

    #[test]
    fn paired_difference_is_the_difference_with_the_paired_error() {
        let first = [(1.0, 2.0), (1.3, 2.1), (0.9, 1.8), (1.1, 2.2)];
        let exact_second = [(2.0, 4.0), (1.0, 2.0), (3.0, 6.0), (0.5, 1.0)];
        let r1 = RatioOfReplicaMeans::of(first);
        // Against a ratio without residuals the error is the first one's.
        let d = RatioOfReplicaMeans::paired_difference(
            first.iter().zip(&exact_second).map(|(a, b)| [*a, *b]),
        );
        assert_eq!(d.value, r1.value - 0.5);
        assert!((d.stderr - r1.stderr).abs() < 1e-15);
        // Against itself the difference and its error vanish.
        let d = RatioOfReplicaMeans::paired_difference(first.iter().map(|a| [*a, *a]));
        assert_eq!((d.value, d.stderr), (0.0, 0.0));
        // A second ratio perfectly anticorrelated with the first: errors add.
        let mirror: Vec<(f64, f64)> = first
            .iter()
            .map(|&(x, y)| (2.0 * r1.value * y - x, y))
            .collect();
        let r2 = RatioOfReplicaMeans::of(mirror.iter().copied());
        let d = RatioOfReplicaMeans::paired_difference(
            first.iter().zip(&mirror).map(|(a, b)| [*a, *b]),
        );
        assert!((d.value - (r1.value - r2.value)).abs() < 1e-15);
        assert!((d.stderr - (r1.stderr + r2.stderr)).abs() < 1e-12);
    }

    #[test]
    fn ratio_error_reduces_to_mean_error_for_constant_denominator() {
        let mut r = RatioOfReplicaMeans::new();
        let mut m = MeanOfReplicas::new();
        for x in [1.0, 2.0, 3.0, 4.0] {
            r.push(2.0 * x, 2.0);
            m.push(x);
        }
        let (a, b) = (r.estimate(), m.estimate());
        assert!((a.value - b.value).abs() < 1e-15);
        assert!((a.stderr - b.stderr).abs() < 1e-15);
    }
}
