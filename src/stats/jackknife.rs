//! The delete-one jackknife over independent replicas: the standard error
//! of any smooth function of replica-level sums (a fitted curvature, the
//! difference of two windows of one profile, a distance between two
//! ratios of the same runs), where no closed delta-method form is at hand.

use super::Estimate;

/// `f` evaluated on all `n` replicas, and its jackknife standard error
/// `sqrt((n-1)/n sum_i (f_(i) - mean f_(.))^2)`, where `f_(i)` is `f` on
/// every replica but `i`. `f` receives the replica indices to use, in
/// increasing order, so that its sums run in replica order.
///
/// Invariant: for `f` a ratio of pooled means this agrees with
/// [`super::RatioOfReplicaMeans`]'s delta-method error to first order;
/// with fewer than two replicas the error is NaN (no spread to measure).
pub fn jackknife(n: usize, f: impl Fn(&[usize]) -> f64) -> Estimate {
    let all: Vec<usize> = (0..n).collect();
    let value = f(&all);
    if n < 2 {
        return Estimate {
            value,
            stderr: f64::NAN,
        };
    }
    let leave_one_out: Vec<f64> = (0..n)
        .map(|i| {
            let rest: Vec<usize> = (0..n).filter(|&j| j != i).collect();
            f(&rest)
        })
        .collect();
    let mean = leave_one_out.iter().sum::<f64>() / n as f64;
    let ss: f64 = leave_one_out.iter().map(|x| (x - mean).powi(2)).sum();
    Estimate {
        value,
        stderr: ((n as f64 - 1.0) / n as f64 * ss).sqrt(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::{MeanOfReplicas, RatioOfReplicaMeans};

    #[test]
    fn a_mean_gets_the_standard_error_of_the_mean_exactly() {
        let x = [1.0, 4.0, 2.0, 7.0, 3.0];
        let j = jackknife(x.len(), |ks| {
            ks.iter().map(|&k| x[k]).sum::<f64>() / ks.len() as f64
        });
        let mut m = MeanOfReplicas::new();
        x.iter().for_each(|&v| m.push(v));
        let e = m.estimate();
        assert!((j.value - e.value).abs() < 1e-15);
        assert!((j.stderr - e.stderr).abs() < 1e-12, "{j:?} vs {e:?}");
    }

    #[test]
    fn a_ratio_agrees_with_the_delta_method_to_first_order() {
        let pairs: Vec<(f64, f64)> = (0..40)
            .map(|i| {
                let u = (i as f64 * 0.7).sin();
                (2.0 + 0.05 * u, 1.0 + 0.03 * (i as f64 * 1.3).cos())
            })
            .collect();
        let j = jackknife(pairs.len(), |ks| {
            let (x, y) = ks
                .iter()
                .fold((0.0, 0.0), |(x, y), &k| (x + pairs[k].0, y + pairs[k].1));
            x / y
        });
        let d = RatioOfReplicaMeans::of(pairs.iter().copied());
        assert!((j.value - d.value).abs() < 1e-15);
        assert!((j.stderr / d.stderr - 1.0).abs() < 0.02, "{j:?} vs {d:?}");
    }

    #[test]
    fn one_replica_has_no_error() {
        assert!(jackknife(1, |_| 1.0).stderr.is_nan());
    }
}
