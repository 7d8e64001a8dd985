//! Model 3 under stress: the closed form against a dense linear solve of
//! the per-particle stationary equations as the heating fraction
//! f = 1/(1 + q_avg) goes to 0, down to 1e-12.
//!
//! The dense system `I - (1 - f) K` of the 2N = 200 particle energies tends
//! to `I - K` as f -> 0, which is singular when collisions conserve energy
//! (eta = 1): its condition number kappa_1 then grows as 1/f, and so does
//! that of the closed form's 2x2 system `I + q_avg (I - M)` (its determinant
//! loses its q_avg^2 term). Each solve keeps about -log10(kappa u) digits of
//! the energies, and the table shows the two drifting apart as f -> 0. gamma
//! does not: the lost digits lie along the near-null vector, a common factor
//! of every energy, which cancels in the ratio; the closed form's gamma
//! (Cramer's rule on `eps I + (I - M)`, eps = 1/q_avg, all terms positive)
//! is good to a few roundings at every f.
//!
//! Checks, with n the unknowns, rho the pivot growth and u the unit
//! round-off (the backward error of Gaussian elimination with partial
//! pivoting is about n u rho, Higham, "Accuracy and Stability of Numerical
//! Algorithms", section 9.4; kappa turns it into a forward error):
//! - gamma: relative difference within `2 n u rho kappa_1 + 8 u` (a ratio of
//!   two means);
//! - T_a: relative difference within `n u rho kappa_1 + 4 u kappa_2x2 + 8 u`.

use super::{Outcome, Row};
use crate::models::Mixture;
use crate::models::dense_lu::Lu;
use crate::models::stochastic::{PartnerRule, StochasticModel};

/// Particles a species (the paper's).
const N_PER_SPECIES: usize = 100;
/// Unit round-off of f64.
const U: f64 = f64::EPSILON / 2.0;

/// Mixtures `(eta, m_b/m_a, E_b/E_a)`: the paper's middle case, the
/// matrix's near-elastic extreme corner, and the elastic (singular) limit.
pub(crate) const MIXTURES: [(f64, f64, f64); 3] =
    [(0.93, 5.0, 5.0), (0.99, 50.0, 1000.0), (1.0, 5.0, 5.0)];

/// One model-3 case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Case {
    /// Restitution coefficient.
    pub eta: f64,
    /// m_b / m_a.
    pub mass_ratio: f64,
    /// E_b / E_a.
    pub energy_ratio: f64,
    /// Heating fraction f = 1/(1 + q_avg).
    pub f: f64,
}

/// Every mixture of `MIXTURES` at f = 1e-1, 1e-2, ..., 1e-12.
pub fn cases() -> Vec<Case> {
    MIXTURES
        .iter()
        .flat_map(|&(eta, mass_ratio, energy_ratio)| {
            (1..=12).map(move |k| Case {
                eta,
                mass_ratio,
                energy_ratio,
                f: 10f64.powi(-k),
            })
        })
        .collect()
}

/// Runs `case`: closed form, dense solve, comparison.
pub fn run_case(case: &Case) -> Row {
    let mixture = Mixture {
        eta: case.eta,
        mass: [1.0, case.mass_ratio],
        energy: [1.0, case.energy_ratio],
    };
    let model = StochasticModel::new(
        &mixture,
        PartnerRule::OtherParticles {
            n_per_species: N_PER_SPECIES,
        },
    );
    let q = (1.0 - case.f) / case.f;
    let closed = model.gamma(q, mixture.energy);
    let limit = model.gamma_limit(mixture.energy);
    let name = format!(
        "model3 eta={} mb/ma={} Eb/Ea={} f={:.0e}",
        case.eta, case.mass_ratio, case.energy_ratio, case.f
    );
    let row = |outcome, detail| Row {
        case: name.clone(),
        outcome,
        detail,
        events: 0,
        collisions: 0,
        seconds: 0.0,
    };
    let dense = match model.stationary_dense(N_PER_SPECIES, case.f, mixture.energy) {
        Ok(d) => d,
        Err(e) => return row(Outcome::Fail(format!("dense solve: {e}")), String::new()),
    };
    let solved = Mixture::gamma(dense.energy);
    let steady = model.steady_state(q, mixture.energy);
    let m = &model.matrix;
    let small = [
        1.0 + q * (1.0 - m[0][0]),
        -q * m[0][1],
        -q * m[1][0],
        1.0 + q * (1.0 - m[1][1]),
    ];
    let kappa_small = match Lu::factor(2, small.to_vec()) {
        Ok(lu) => lu.condition_1(),
        Err(e) => return row(Outcome::Fail(format!("2x2 system: {e}")), String::new()),
    };
    let n = dense.unknowns as f64;
    let gamma_diff = (solved / closed - 1.0).abs();
    let gamma_bound = 2.0 * n * U * dense.growth * dense.condition + 8.0 * U;
    let energy_diff = (dense.energy[0] / steady[0] - 1.0).abs();
    let energy_bound = n * U * dense.growth * dense.condition + 4.0 * U * kappa_small + 8.0 * U;
    let detail = format!(
        "gamma {closed:.12}: dense/closed - 1 = {gamma_diff:.1e} (bound {gamma_bound:.1e}); \
         T_a: {energy_diff:.1e} (bound {energy_bound:.1e}); kappa_1 {:.1e} dense, {kappa_small:.1e} 2x2; \
         rho {:.2}; gamma - gamma_inf = {:.1e}",
        dense.condition,
        dense.growth,
        closed - limit
    );
    let finite = [closed, solved, steady[0], dense.energy[0]]
        .iter()
        .all(|x| x.is_finite());
    let outcome = if !finite {
        Outcome::Fail(format!(
            "not finite: gamma {closed} vs {solved}, T_a {} vs {}",
            steady[0], dense.energy[0]
        ))
    } else if gamma_diff > gamma_bound {
        Outcome::Fail(format!(
            "gamma: closed form {closed} vs dense solve {solved}"
        ))
    } else if energy_diff > energy_bound {
        Outcome::Fail(format!(
            "T_a: closed form {} vs dense solve {}",
            steady[0], dense.energy[0]
        ))
    } else {
        Outcome::Pass
    };
    row(outcome, detail)
}
