//! Model 3: the Shokef-Levine type stochastic model (CONVENTIONS.md, "Model 3: stochastic model";
//! the paper's Eq. 1 and the smooth curves of Fig. 4).
//!
//! A particle's energy stays (prob. `1 - P dt`), is updated by a collision
//! with a partner (prob. `(1 - f) P dt`) or is reset to its species' heating
//! energy (prob. `f P dt`), with `f = 1 / (1 + q_avg)`. The mean energies then
//! obey a closed 2x2 linear system, solved here in closed form.

use super::mixture::{A, B, Mixture};
use crate::models::dense_lu::{Lu, Singular};
use crate::seeds::ReplicaRng;
use rand::RngExt;

/// How the collision partner is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PartnerRule {
    /// Uniformly from the other `2N - 1` particles: the partner is of the
    /// other species with probability `N / (2N - 1)`. This reproduces the
    /// caption's asymptotes to three digits (CONVENTIONS.md, "Model 3: stochastic model").
    OtherParticles {
        /// Particles per species, N.
        n_per_species: usize,
    },
    /// The partner's species is a fair coin (`p = 1/2`, the large-N limit).
    Half,
}

impl PartnerRule {
    /// Probability that the partner is of the other species.
    pub(crate) fn p_other(self) -> f64 {
        match self {
            Self::OtherParticles { n_per_species } => {
                n_per_species as f64 / (2 * n_per_species - 1) as f64
            }
            Self::Half => 0.5,
        }
    }
}

/// The collision update of one particle's mean energy in a 1D inelastic
/// collision with uncorrelated velocities (CONVENTIONS.md, "Model 3:
/// stochastic model"): `<E_i'> = A(lambda) E_i + B(lambda) E_j`, with
/// `lambda = m_i / m_j`, `A(lambda) = ((lambda - eta)/(1 + lambda))^2` and
/// `B(lambda) = lambda (1 + eta)^2 / (1 + lambda)^2`. Returns `(A, B)`.
pub fn one_dimensional(lambda: f64, eta: f64) -> (f64, f64) {
    let l1 = (1.0 + lambda).powi(2);
    let s = ((lambda - eta) / (1.0 + lambda)).powi(2);
    (s, lambda * (1.0 + eta).powi(2) / l1)
}

/// The stationary mean energies from the dense per-particle system.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct DenseStationary {
    /// Mean energy of each species.
    pub energy: [f64; 2],
    /// Unknowns of the system (`2N`).
    pub unknowns: usize,
    /// 1-norm condition number of the system matrix.
    pub condition: f64,
    /// Pivot growth factor of its LU factorisation.
    pub growth: f64,
}

/// The model's 2x2 mean-energy collision matrix `M` and its solutions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StochasticModel {
    /// `M[s][t]`: mean energy of species `s` after a collision, per unit of
    /// the mean energy of species `t` before it.
    pub matrix: [[f64; 2]; 2],
    /// `(A, B)` of [`one_dimensional`], `[s][t]` for a collision of `s`
    /// with `t`: the per-particle process behind `matrix`, which
    /// [`StochasticModel::monte_carlo`] and the dense system run.
    coeff: [[(f64, f64); 2]; 2],
    partner: PartnerRule,
}

impl StochasticModel {
    /// Builds `M_ss = (1-p)(A(1) + B(1)) + p A(m_s/m_t)`,
    /// `M_st = p B(m_s/m_t)` from the 1D rule ([`one_dimensional`]), `p`
    /// the probability that the partner is of the other species `t`.
    pub fn new(mixture: &Mixture, partner: PartnerRule) -> Self {
        let p = partner.p_other();
        let coeff = Self::one_dimensional_coefficients(mixture);
        let mut matrix = [[0.0; 2]; 2];
        for s in [A, B] {
            let t = 1 - s;
            let (same_self, same_cross) = coeff[s][s];
            matrix[s][s] = (1.0 - p) * (same_self + same_cross) + p * coeff[s][t].0;
            matrix[s][t] = p * coeff[s][t].1;
        }
        Self {
            matrix,
            coeff,
            partner,
        }
    }

    /// The matrix of the paper's Eq. 1 as printed. Its second line is the
    /// update of `E^i` by a collision, already averaged over the partner's
    /// species, each with probability 1/2; `lambda_ij = m_i/m_j` and `E^j`
    /// belong to the other species (the same-species half, with
    /// `lambda = 1`, is the constant `(1 + eta^2)/4`, partner and particle
    /// having the same mean energy):
    ///
    /// `E^i(t+dt) = lambda (1+eta)^2 / (2 (1+lambda)^2) E^j
    ///   - (2 (1+eta) lambda + 1 - eta^2) / (2 (1+lambda)^2) E^i
    ///   + ((1+eta^2)/4 + 1/2) E^i`.
    ///
    /// Expanded, the `E^i` coefficient is `(A(1) + B(1))/2 + A(lambda)/2`
    /// and the `E^j` coefficient `B(lambda)/2`: this is
    /// [`StochasticModel::new`] with [`PartnerRule::Half`] (to rounding),
    /// and its per-particle process, run by [`StochasticModel::monte_carlo`],
    /// is the 1D rule with a fair coin for the partner's species.
    pub fn paper_eq1(mixture: &Mixture) -> Self {
        let eta = mixture.eta;
        let mut matrix = [[0.0; 2]; 2];
        for s in [A, B] {
            let t = 1 - s;
            let lambda = mixture.mass[s] / mixture.mass[t];
            let l1 = (1.0 + lambda).powi(2);
            // The three printed terms, in the paper's order.
            let e_j = lambda * (1.0 + eta).powi(2) / (2.0 * l1);
            let e_i_collision = -(2.0 * (1.0 + eta) * lambda + 1.0 - eta * eta) / (2.0 * l1);
            let e_i_constant = (1.0 + eta * eta) / 4.0 + 1.0 / 2.0;
            matrix[s][t] = e_j;
            matrix[s][s] = e_i_collision + e_i_constant;
        }
        Self {
            matrix,
            coeff: Self::one_dimensional_coefficients(mixture),
            partner: PartnerRule::Half,
        }
    }

    fn one_dimensional_coefficients(mixture: &Mixture) -> [[(f64, f64); 2]; 2] {
        [A, B].map(|s| {
            [A, B].map(|t| one_dimensional(mixture.mass[s] / mixture.mass[t], mixture.eta))
        })
    }

    /// Mean energies up to a common positive factor, solving
    /// `[eps I + (I - M)] x = E0` by Cramer's rule with `eps = 1/q_avg`.
    /// Dividing the steady-state system `[I + q (I - M)] T = E0` by `q`
    /// keeps it well conditioned as `q -> infinity`; `eps = 0` is the limit.
    fn scaled_solution(&self, eps: f64, e0: [f64; 2]) -> [f64; 2] {
        let m = &self.matrix;
        let (a11, a12) = (eps + 1.0 - m[A][A], -m[A][B]);
        let (a21, a22) = (-m[B][A], eps + 1.0 - m[B][B]);
        // Common factor 1/det dropped: it cancels in every ratio.
        [a22 * e0[A] - a12 * e0[B], a11 * e0[B] - a21 * e0[A]]
    }

    /// Steady-state mean energies `T = [I + q (I - M)]^-1 E0`.
    pub(crate) fn steady_state(&self, q_avg: f64, e0: [f64; 2]) -> [f64; 2] {
        let m = &self.matrix;
        let (a11, a12) = (1.0 + q_avg * (1.0 - m[A][A]), -q_avg * m[A][B]);
        let (a21, a22) = (-q_avg * m[B][A], 1.0 + q_avg * (1.0 - m[B][B]));
        let det = a11 * a22 - a12 * a21;
        [
            (a22 * e0[A] - a12 * e0[B]) / det,
            (a11 * e0[B] - a21 * e0[A]) / det,
        ]
    }

    /// gamma = T_a / T_b in the steady state at `q_avg`.
    pub fn gamma(&self, q_avg: f64, e0: [f64; 2]) -> f64 {
        Mixture::gamma(self.scaled_solution(1.0 / q_avg, e0))
    }

    /// The `q_avg -> infinity` limit in closed form: T is proportional to
    /// `(I - M)^-1 E0`, so gamma = `((1 - M_bb) E_a + M_ab E_b) /
    /// (M_ba E_a + (1 - M_aa) E_b)`.
    pub fn gamma_limit(&self, e0: [f64; 2]) -> f64 {
        Mixture::gamma(self.scaled_solution(0.0, e0))
    }

    /// The stationary mean energies from the per-particle equations, solved
    /// as a dense linear system without the reduction to two species: with
    /// `P_ij` the probability that particle `i`'s partner is `j` (the
    /// [`PartnerRule`]'s draw among `2N` particles, as in
    /// [`StochasticModel::monte_carlo`]),
    /// `x_i = f E0_i + (1 - f) sum_j P_ij (self_ij x_i + cross_ij x_j)`.
    /// An independent check of [`StochasticModel::steady_state`]; its error
    /// grows with the returned condition number as `f -> 0` when `I - M`
    /// is singular (elastic collisions conserve energy).
    pub(crate) fn stationary_dense(
        &self,
        n_per_species: usize,
        f: f64,
        e0: [f64; 2],
    ) -> Result<DenseStationary, Singular> {
        let n = n_per_species;
        let size = 2 * n;
        let species = |i: usize| usize::from(i >= n);
        let mut a = vec![0.0; size * size];
        for i in 0..size {
            let mut diagonal = 1.0;
            for j in (0..size).filter(|&j| j != i) {
                let p = self.partner_probability(n, i, j);
                let (c_self, c_cross) = self.coeff[species(i)][species(j)];
                diagonal -= (1.0 - f) * p * c_self;
                a[i * size + j] = -(1.0 - f) * p * c_cross;
            }
            a[i * size + i] = diagonal;
        }
        let lu = Lu::factor(size, a)?;
        let b: Vec<f64> = (0..size).map(|i| f * e0[species(i)]).collect();
        let x = lu.solve(&b);
        let mean = |r: std::ops::Range<usize>| x[r].iter().sum::<f64>() / n as f64;
        Ok(DenseStationary {
            energy: [mean(0..n), mean(n..size)],
            unknowns: size,
            condition: lu.condition_1(),
            growth: lu.growth(),
        })
    }

    /// Probability that particle `i`'s partner is `j != i` among `2n`.
    fn partner_probability(&self, n: usize, i: usize, j: usize) -> f64 {
        match self.partner {
            PartnerRule::OtherParticles { .. } => 1.0 / (2 * n - 1) as f64,
            PartnerRule::Half if (i < n) == (j < n) => 0.5 / (n - 1) as f64,
            PartnerRule::Half => 0.5 / n as f64,
        }
    }

    /// Monte Carlo of the same stochastic process: `2N` particle energies,
    /// one particle updated per event (heated with probability `f`, else
    /// collided with a partner drawn by the model's [`PartnerRule`]).
    /// Samples the species mean energies once per sweep (`2N` events) after
    /// `warmup_sweeps`, and returns their time averages over `sweeps`.
    pub fn monte_carlo(
        &self,
        n_per_species: usize,
        q_avg: f64,
        e0: [f64; 2],
        warmup_sweeps: u64,
        sweeps: u64,
        rng: &mut ReplicaRng,
    ) -> [f64; 2] {
        let n = n_per_species;
        let f = 1.0 / (1.0 + q_avg);
        let species = |i: usize| usize::from(i >= n);
        let mut energy: Vec<f64> = (0..2 * n).map(|i| e0[species(i)]).collect();
        let mut acc = [0.0; 2];
        for sweep in 0..warmup_sweeps + sweeps {
            for _ in 0..2 * n {
                let i = rng.random_range(0..2 * n);
                let s = species(i);
                if rng.random::<f64>() < f {
                    energy[i] = e0[s];
                    continue;
                }
                let j = self.draw_partner(i, n, rng);
                let (c_self, c_cross) = self.coeff[s][species(j)];
                energy[i] = c_self * energy[i] + c_cross * energy[j];
            }
            if sweep >= warmup_sweeps {
                acc[A] += energy[..n].iter().sum::<f64>() / n as f64;
                acc[B] += energy[n..].iter().sum::<f64>() / n as f64;
            }
        }
        [acc[A] / sweeps as f64, acc[B] / sweeps as f64]
    }

    fn draw_partner(&self, i: usize, n: usize, rng: &mut ReplicaRng) -> usize {
        match self.partner {
            PartnerRule::OtherParticles { .. } => {
                let j = rng.random_range(0..2 * n - 1);
                if j >= i { j + 1 } else { j }
            }
            PartnerRule::Half => {
                let t = usize::from(rng.random::<bool>());
                let base = t * n;
                if base <= i && i < base + n {
                    let j = base + rng.random_range(0..n - 1);
                    if j >= i { j + 1 } else { j }
                } else {
                    base + rng.random_range(0..n)
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper_mixture(ratio: f64) -> Mixture {
        Mixture {
            eta: 0.93,
            mass: [1.0, 5.0],
            energy: [1.0, ratio],
        }
    }

    #[test]
    fn elastic_equal_masses_is_equipartition() {
        let mix = Mixture {
            eta: 1.0,
            mass: [1.0, 1.0],
            energy: [1.0, 1.0],
        };
        let m = StochasticModel::new(&mix, PartnerRule::Half);
        // Elastic equal-mass collisions conserve the mean energy: rows sum to 1.
        for row in m.matrix {
            assert!((row[0] + row[1] - 1.0).abs() < 1e-15);
        }
        assert!((m.gamma(10.0, mix.energy) - 1.0).abs() < 1e-14);
    }

    #[test]
    fn steady_state_satisfies_its_equation() {
        let mix = paper_mixture(5.0);
        let model = StochasticModel::new(&mix, PartnerRule::OtherParticles { n_per_species: 100 });
        let q = 7.0;
        let t = model.steady_state(q, mix.energy);
        let f = 1.0 / (1.0 + q);
        for s in [A, B] {
            let mt = model.matrix[s][A] * t[A] + model.matrix[s][B] * t[B];
            let rhs = (1.0 - f) * mt + f * mix.energy[s];
            assert!((t[s] - rhs).abs() < 1e-13);
        }
        assert!((Mixture::gamma(t) - model.gamma(q, mix.energy)).abs() < 1e-14);
    }

    #[test]
    fn limit_is_the_large_q_end_of_the_curve() {
        let mix = paper_mixture(25.0);
        let model = StochasticModel::new(&mix, PartnerRule::Half);
        let g = model.gamma(1e9, mix.energy);
        assert!((g - model.gamma_limit(mix.energy)).abs() < 1e-8);
    }

    #[test]
    fn dense_stationary_system_reduces_to_the_two_species_one() {
        let mix = paper_mixture(5.0);
        for (rule, n) in [
            (PartnerRule::OtherParticles { n_per_species: 20 }, 20),
            (PartnerRule::Half, 20),
        ] {
            let model = StochasticModel::new(&mix, rule);
            let q = 7.0;
            let dense = model
                .stationary_dense(n, 1.0 / (1.0 + q), mix.energy)
                .unwrap();
            let t = model.steady_state(q, mix.energy);
            for s in [A, B] {
                assert!((dense.energy[s] / t[s] - 1.0).abs() < 1e-12, "{rule:?}");
            }
            assert!(dense.condition >= 1.0 && dense.growth.is_finite() && dense.growth > 0.0);
        }
    }

    /// Eq. 1 as printed is the 1D rule averaged over a partner of either
    /// species with probability 1/2: the same matrix, entry by entry.
    #[test]
    fn paper_eq1_is_the_one_dimensional_rule_with_half_partners() {
        for mass_b in [5.0, 2.0] {
            let mix = Mixture {
                eta: 0.93,
                mass: [1.0, mass_b],
                energy: [1.0, 5.0],
            };
            let eq1 = StochasticModel::paper_eq1(&mix).matrix;
            let half = StochasticModel::new(&mix, PartnerRule::Half).matrix;
            for s in [A, B] {
                for t in [A, B] {
                    assert!(
                        (eq1[s][t] - half[s][t]).abs() <= 1e-14,
                        "m_b/m_a = {mass_b}, M[{s}][{t}]: Eq. 1 {} vs p = 1/2 {}",
                        eq1[s][t],
                        half[s][t]
                    );
                }
            }
        }
    }

    #[test]
    fn partner_probability() {
        let p = PartnerRule::OtherParticles { n_per_species: 100 }.p_other();
        assert!((p - 100.0 / 199.0).abs() < 1e-16);
    }
}
