//! The one-step mean-field recursion of model 2 (CONVENTIONS.md, "Model 2
//! sampling phase and the one-step recursion"): what the sampling phase
//! does to the species' mean energies when a particle has of order one
//! collision a step.
//!
//! With `E` the mean energies per particle right after a step's heatings,
//! `h = H/2N`, `n_c = 2C/2N` and `K = (2/3)(I - M)` (`M` the model-3 matrix,
//! partner of the other species with probability `p`), one step is
//!
//! ```text
//! E' = (1 - h) exp(-n_c K) E + h E0:
//! ```
//!
//! the step's collisions relax the energies as a linear flow for a time
//! `n_c` (collisions a particle), then its heatings replace a fraction `h`
//! of each species by fresh particles of mean energy `E0`. It neglects the
//! velocity correlations that molecular chaos neglects, the `O(C/N^2)`
//! difference between `(I - K/N)^C` and `exp(-n_c K)`, and the `O(h^2)` of
//! drawing heated particles with replacement; it holds for uniform pairs
//! only. As `N -> infinity` at fixed `q_avg = n_c/h` its fixed point is the
//! large-N closure `[I + q_avg K]^-1 E0`.

use super::mixture::{A, B, Mixture};
use super::random_collision::{MEAN_COS2_IMPACT, RandomCollisionModel};
use super::stochastic::{PartnerRule, StochasticModel};

/// A 2x2 matrix, row-major.
pub(crate) type Mat2 = [[f64; 2]; 2];

const IDENTITY: Mat2 = [[1.0, 0.0], [0.0, 1.0]];

fn mul(x: Mat2, y: Mat2) -> Mat2 {
    let e = |r: usize, c: usize| x[r][0] * y[0][c] + x[r][1] * y[1][c];
    [[e(0, 0), e(0, 1)], [e(1, 0), e(1, 1)]]
}

fn apply(x: Mat2, v: [f64; 2]) -> [f64; 2] {
    [
        x[0][0] * v[0] + x[0][1] * v[1],
        x[1][0] * v[0] + x[1][1] * v[1],
    ]
}

fn add(x: Mat2, y: Mat2) -> Mat2 {
    [
        [x[0][0] + y[0][0], x[0][1] + y[0][1]],
        [x[1][0] + y[1][0], x[1][1] + y[1][1]],
    ]
}

/// `x^-1 v` by Cramer's rule (the matrices here are far from singular:
/// `I - (1-h) X` with `X` a contraction).
fn solve(x: Mat2, v: [f64; 2]) -> [f64; 2] {
    let det = x[0][0] * x[1][1] - x[0][1] * x[1][0];
    [
        (x[1][1] * v[0] - x[0][1] * v[1]) / det,
        (x[0][0] * v[1] - x[1][0] * v[0]) / det,
    ]
}

/// `exp(a)` of a 2x2 matrix in closed form.
///
/// Write `a = s I + b` with `s = tr(a)/2`, so that `b` is traceless and
/// `b^2 = delta I`, `delta = b_00^2 + a_01 a_10`. Then, with `d = sqrt(delta)`,
/// `exp(a) = e^s [cosh(d) I + (sinh(d)/d) b]`, or with `cos` and `sin` of
/// `sqrt(-delta)` when `delta < 0`. For `d >= 1/2` the real case is
/// evaluated in its spectral form,
/// `[e^(s+d) (b + d I) - e^(s-d) (b - d I)] / 2d`, with `d + b_00` and
/// `d - b_00` each taken from whichever of the two does not cancel
/// (`(d + b_00)(d - b_00) = a_01 a_10`): when the off-diagonal product is
/// non-negative, as for `-n_c K`, every entry is then a sum of non-negative
/// terms, accurate to a few ulps however far apart the eigenvalues are.
pub(crate) fn exp_2x2(a: Mat2) -> Mat2 {
    let s = 0.5 * (a[0][0] + a[1][1]);
    let b00 = a[0][0] - s;
    let offdiag = a[0][1] * a[1][0];
    let delta = b00 * b00 + offdiag;
    if delta > 0.25 {
        let d = delta.sqrt();
        // Both are >= 0 when offdiag >= 0; the larger is computed directly.
        let (d_plus, d_minus) = if b00 >= 0.0 {
            (d + b00, offdiag / (d + b00))
        } else {
            (offdiag / (d - b00), d - b00)
        };
        let (up, down) = ((s + d).exp(), (s - d).exp());
        // (e^(s+d) - e^(s-d)) / 2d without cancellation.
        let sinh_term = up * -(-2.0 * d).exp_m1() / (2.0 * d);
        [
            [
                (up * d_plus + down * d_minus) / (2.0 * d),
                a[0][1] * sinh_term,
            ],
            [
                a[1][0] * sinh_term,
                (up * d_minus + down * d_plus) / (2.0 * d),
            ],
        ]
    } else {
        let (c, sinc) = if delta >= 0.0 {
            let d = delta.sqrt();
            (d.cosh(), if d == 0.0 { 1.0 } else { d.sinh() / d })
        } else {
            let w = (-delta).sqrt();
            (w.cos(), w.sin() / w)
        };
        let e = s.exp();
        [
            [e * (c + sinc * b00), e * sinc * a[0][1]],
            [e * sinc * a[1][0], e * (c - sinc * b00)],
        ]
    }
}

/// The one-step recursion of one model-2 system, and its fixed point in
/// each sampling phase.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OneStepRecursion {
    /// `K = (2/3)(I - M)`: a collision changes a particle's mean energy by
    /// `-(K E)_s` on average.
    k: Mat2,
    /// `h = H/2N`, the fraction of each species a step's heatings replace.
    h: f64,
    /// `n_c = 2C/2N`, collisions a particle a step.
    n_c: f64,
    /// `C` (whole, except for [`gamma_after_heating`]'s curves) and `H`,
    /// and `2N`, for the event average.
    collisions: f64,
    heatings: u64,
    n_total: f64,
    /// Heating energies `E0`.
    e0: [f64; 2],
}

impl OneStepRecursion {
    /// The recursion of `model` with the large-N closure's `M` (`p = 1/2`),
    /// as in CONVENTIONS.md. `model.selection` is not looked at: the
    /// recursion is that of uniform pairs.
    pub fn new(model: &RandomCollisionModel) -> Self {
        Self::with_partner(model, PartnerRule::Half)
    }

    /// The same with `M` built with `partner` (`OtherParticles` gives the
    /// finite-N `p = N/(2N-1)` of uniform pairs).
    pub fn with_partner(model: &RandomCollisionModel, partner: PartnerRule) -> Self {
        Self::from_parts(
            &model.mixture,
            partner,
            (2 * model.n_per_species) as f64,
            model.heatings_per_step,
            model.collisions_per_step as f64,
        )
    }

    fn from_parts(
        mixture: &Mixture,
        partner: PartnerRule,
        n_total: f64,
        heatings: u64,
        collisions: f64,
    ) -> Self {
        let m = StochasticModel::new(mixture, partner).matrix;
        let k = [A, B]
            .map(|r| [A, B].map(|c| MEAN_COS2_IMPACT * (f64::from(u8::from(r == c)) - m[r][c])));
        Self {
            k,
            h: heatings as f64 / n_total,
            n_c: 2.0 * collisions / n_total,
            collisions,
            heatings,
            n_total,
            e0: mixture.energy,
        }
    }

    /// `exp(-t K)`: the collisions' relaxation over `t` collisions a particle.
    fn relaxation(&self, t: f64) -> Mat2 {
        exp_2x2(self.k.map(|row| row.map(|x| -t * x)))
    }

    /// One step from the after-heating energies `e`:
    /// `(1 - h) exp(-n_c K) e + h E0`.
    pub fn step(&self, e: [f64; 2]) -> [f64; 2] {
        let relaxed = apply(self.relaxation(self.n_c), e);
        [A, B].map(|s| (1.0 - self.h) * relaxed[s] + self.h * self.e0[s])
    }

    /// The fixed point sampled right after the heatings,
    /// `E*_after = h [I - (1-h) exp(-n_c K)]^-1 E0`.
    pub fn after_heating(&self) -> [f64; 2] {
        let x = self.relaxation(self.n_c);
        let lhs =
            [A, B].map(|r| [A, B].map(|c| f64::from(u8::from(r == c)) - (1.0 - self.h) * x[r][c]));
        solve(lhs, self.e0.map(|e| self.h * e))
    }

    /// The fixed point sampled after the collisions, before the heatings:
    /// `exp(-n_c K) E*_after`.
    pub fn before_heating(&self) -> [f64; 2] {
        apply(self.relaxation(self.n_c), self.after_heating())
    }

    /// The fixed point averaged over the step's `C + H` events, each state
    /// taken right after its event, as `EnergyAverages::event_average`: after
    /// collision `k` the energies are `exp(-K k/N) E*_after` (a collision
    /// is `1/N` of a collision a particle), after heating `k` they are
    /// `(1 - k/2N) E*_before + (k/2N) E0`.
    pub fn event_average(&self) -> [f64; 2] {
        debug_assert!(self.collisions.fract() == 0.0, "a whole C");
        let after = self.after_heating();
        let before = self.before_heating();
        let x = self.relaxation(2.0 / self.n_total);
        let collisions = apply(geometric_sum(x, self.collisions as u64), after);
        let hf = self.heatings as f64;
        // sum_{k=1}^H k/2N
        let replaced = hf * (hf + 1.0) / (2.0 * self.n_total);
        let events = self.collisions + hf;
        [A, B]
            .map(|s| (collisions[s] + (hf - replaced) * before[s] + replaced * self.e0[s]) / events)
    }

    /// gamma of the fixed point in each phase `[after, before, event average]`.
    pub fn gammas(&self) -> [f64; 3] {
        [
            self.after_heating(),
            self.before_heating(),
            self.event_average(),
        ]
        .map(Mixture::gamma)
    }
}

/// gamma of the after-heating fixed point of uniform pairs (`p = 1/2`) at a
/// real `q_avg`, whose `C = q_avg H/2` need not be whole: for curves.
pub(crate) fn gamma_after_heating(
    mixture: &Mixture,
    n_total: u64,
    heatings_per_step: u64,
    q_avg: f64,
) -> f64 {
    let collisions = q_avg * heatings_per_step as f64 / 2.0;
    let r = OneStepRecursion::from_parts(
        mixture,
        PartnerRule::Half,
        n_total as f64,
        heatings_per_step,
        collisions,
    );
    Mixture::gamma(r.after_heating())
}

/// `sum_{k=1}^n x^k` by doubling: `O(log n)` products and no inverse, so
/// it holds when `I - x` is singular (elastic collisions).
fn geometric_sum(x: Mat2, n: u64) -> Mat2 {
    // Invariant: sum = sum_{k=1}^m x^k and power = x^m for the bits of n read so far.
    let (mut sum, mut power) = ([[0.0; 2]; 2], IDENTITY);
    for bit in (0..u64::BITS - n.leading_zeros()).rev() {
        sum = add(sum, mul(power, sum));
        power = mul(power, power);
        if n >> bit & 1 == 1 {
            power = mul(power, x);
            sum = add(sum, power);
        }
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::random_collision::PairSelection;

    /// `exp(a)` by Taylor series after scaling by 2^-20, then squaring.
    fn exp_reference(a: Mat2) -> Mat2 {
        let scale = 2f64.powi(-20);
        let a = a.map(|r| r.map(|x| x * scale));
        let (mut term, mut sum) = (IDENTITY, IDENTITY);
        for k in 1..20 {
            term = mul(term, a).map(|r| r.map(|x| x / k as f64));
            sum = add(sum, term);
        }
        for _ in 0..20 {
            sum = mul(sum, sum);
        }
        sum
    }

    fn close(x: Mat2, y: Mat2, tol: f64) -> bool {
        let scale = y.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        x.iter()
            .flatten()
            .zip(y.iter().flatten())
            .all(|(a, b)| (a - b).abs() <= tol * scale)
    }

    fn model(n_total: usize, ratio: f64, c: u64) -> RandomCollisionModel {
        RandomCollisionModel {
            mixture: Mixture {
                eta: 0.93,
                mass: [1.0, 5.0],
                energy: [1.0, ratio],
            },
            n_per_species: n_total / 2,
            collisions_per_step: c,
            heatings_per_step: 2,
            selection: PairSelection::Uniform,
        }
    }

    #[test]
    fn closed_form_exponential_matches_scaling_and_squaring() {
        let k = OneStepRecursion::new(&model(200, 5.0, 10)).k;
        let cases: Vec<Mat2> = vec![
            k.map(|r| r.map(|x| -x)),
            k.map(|r| r.map(|x| -30.0 * x)),
            [[0.3, 0.0], [0.0, -0.4]],
            [[-1.0, 0.0], [0.0, -9.0]],
            [[0.0, -1.2], [1.2, 0.0]],
            [[0.2, 1.0], [0.0, 0.2]],
            [[0.5, 2.0], [-3.0, -0.1]],
            [[1.0, 1e-9], [1e-9, 1.0]],
            [[0.0; 2]; 2],
        ];
        for a in cases {
            let (x, y) = (exp_2x2(a), exp_reference(a));
            assert!(close(x, y, 1e-9), "{a:?}: {x:?} vs {y:?}");
            // exp(a) exp(-a) = I, to round-off times the condition number.
            let inv = exp_2x2(a.map(|r| r.map(|v| -v)));
            let size = |m: Mat2| m.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()));
            assert!(
                close(mul(x, inv), IDENTITY, 1e-15 * size(x) * size(inv)),
                "{a:?}"
            );
        }
        // A rotation generator gives the rotation.
        let r = exp_2x2([[0.0, -0.7], [0.7, 0.0]]);
        assert!(close(
            r,
            [[0.7f64.cos(), -0.7f64.sin()], [0.7f64.sin(), 0.7f64.cos()]],
            1e-15
        ));
    }

    #[test]
    fn geometric_sum_matches_the_loop() {
        let x = exp_2x2([[-0.01, 0.004], [0.003, -0.002]]);
        for n in [0, 1, 2, 3, 7, 100, 255, 256] {
            let (mut sum, mut p) = ([[0.0; 2]; 2], IDENTITY);
            for _ in 0..n {
                p = mul(p, x);
                sum = add(sum, p);
            }
            assert!(close(geometric_sum(x, n), sum, 1e-13), "n = {n}");
        }
        assert_eq!(geometric_sum(x, 0), [[0.0; 2]; 2]);
    }

    #[test]
    fn fixed_points_are_fixed_and_consistent() {
        for ratio in [1.0, 5.0, 25.0] {
            for c in [1, 10, 100, 300] {
                let r = OneStepRecursion::new(&model(200, ratio, c));
                let after = r.after_heating();
                let next = r.step(after);
                let before = r.before_heating();
                for s in [A, B] {
                    assert!((next[s] / after[s] - 1.0).abs() < 1e-13);
                    // Heating the relaxed state gives the after-heating one.
                    let heated = (1.0 - r.h) * before[s] + r.h * r.e0[s];
                    assert!((heated / after[s] - 1.0).abs() < 1e-13);
                }
                // The heatings put back what the collisions dissipated.
                assert!(before[A] + before[B] < after[A] + after[B]);
                // Iterating from E0 converges to the same point.
                let mut e = r.e0;
                for _ in 0..200_000 {
                    e = r.step(e);
                }
                assert!((Mixture::gamma(e) / Mixture::gamma(after) - 1.0).abs() < 1e-9);
            }
        }
    }

    /// The event average against a replay of the step event by event.
    #[test]
    fn event_average_matches_an_event_by_event_replay() {
        let r = OneStepRecursion::new(&model(200, 25.0, 50));
        let one = r.relaxation(1.0 / 100.0);
        let mut e = r.after_heating();
        let mut sum = [0.0; 2];
        for _ in 0..r.collisions as u64 {
            e = apply(one, e);
            sum = [sum[A] + e[A], sum[B] + e[B]];
        }
        let before = e;
        for k in 1..=r.heatings {
            let f = k as f64 / 200.0;
            sum = [A, B].map(|s| sum[s] + (1.0 - f) * before[s] + f * r.e0[s]);
        }
        let avg = r.event_average();
        for s in [A, B] {
            let replay = sum[s] / (r.collisions + r.heatings as f64);
            assert!((avg[s] / replay - 1.0).abs() < 1e-12, "{avg:?} vs {replay}");
        }
    }

    #[test]
    fn curve_passes_through_the_whole_points() {
        let m = model(200, 25.0, 30);
        let g = gamma_after_heating(&m.mixture, 200, 2, 30.0);
        assert_eq!(g, OneStepRecursion::new(&m).gammas()[0]);
    }

    /// The values quoted in CONVENTIONS.md at 2N = 200, q_avg = 10.
    #[test]
    fn the_paper_point_at_q_avg_10() {
        for (ratio, expected) in [(1.0, 0.9410), (5.0, 0.6299), (25.0, 0.5377)] {
            let g = OneStepRecursion::new(&model(200, ratio, 10)).gammas()[0];
            assert!((g - expected).abs() < 5e-5, "E_b/E_a = {ratio}: {g}");
        }
    }

    /// At fixed q_avg the fixed point tends to the large-N closure as N grows,
    /// every phase alike, with a deviation that falls like 1/N.
    #[test]
    fn large_n_limit_is_the_closure() {
        for ratio in [1.0, 5.0, 25.0] {
            let mix = model(2, ratio, 1).mixture;
            let closure = StochasticModel::new(&mix, PartnerRule::Half)
                .gamma(MEAN_COS2_IMPACT * 30.0, mix.energy);
            let deviation = |n_total: usize| {
                let g = OneStepRecursion::new(&model(n_total, ratio, 30)).gammas();
                g.map(|g| g - closure)
            };
            let (d1, d2) = (deviation(2_000), deviation(2_000_000));
            for phase in 0..3 {
                assert!(d2[phase].abs() < 1e-4, "E_b/E_a = {ratio}: {d2:?}");
                if ratio != 1.0 || phase == 0 {
                    let ratio_of = d1[phase] / d2[phase];
                    assert!((ratio_of / 1000.0 - 1.0).abs() < 0.05, "{d1:?} {d2:?}");
                }
            }
        }
    }
}
