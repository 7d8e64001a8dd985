//! Model 3 under stress: the closed form against a dense linear solve of
//! the per-particle stationary equations as the heating fraction
//! f = 1/(1 + q_avg) goes to 0, down to 1e-12.
//!
//! The closed form (Cramer's rule on `[eps I + (I - M)]`, eps = 1/q_avg)
//! adds only positive terms, so it is accurate to a few roundings at every
//! f. The dense system `I - (1 - f) K` of the 2N = 200 particle energies
//! tends to `I - K` as f -> 0, which is singular when collisions conserve
//! energy (eta = 1): its condition number then grows as 1/f, and the solve
//! keeps about -log10(kappa u) digits. The check: the relative difference
//! of the two gammas stays within the solve's error bound
//! `2 n u rho kappa_1 + 8 u` (n unknowns, rho the pivot growth: the
//! backward error of Gaussian elimination with partial pivoting is about
//! n u rho, Higham, "Accuracy and Stability of Numerical Algorithms",
//! section 9.4; kappa turns it into a forward error, and gamma is a ratio of
//! two means).

use super::{Outcome, Row};
use crate::models::Mixture;
use crate::models::stochastic::{PartnerRule, StochasticModel, UpdateRule};

/// Particles a species (the paper's).
const N_PER_SPECIES: usize = 100;
/// Unit round-off of f64.
const U: f64 = f64::EPSILON / 2.0;

/// Mixtures `(eta, m_b/m_a, E_b/E_a)`: the paper's middle case, the
/// matrix's near-elastic extreme corner, and the elastic (singular) limit.
pub const MIXTURES: [(f64, f64, f64); 3] =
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

/// Every mixture of [`MIXTURES`] at f = 1e-1, 1e-2, ..., 1e-12.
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
        UpdateRule::OneDimensional,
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
    let relative = (solved / closed - 1.0).abs();
    let bound = 2.0 * dense.unknowns as f64 * U * dense.growth * dense.condition + 8.0 * U;
    let detail = format!(
        "gamma {closed:.12}, |dense/closed - 1| = {relative:.1e} <= {bound:.1e}, kappa_1 = {:.1e}, rho = {:.2}, gamma - gamma_inf = {:.1e}",
        dense.condition,
        dense.growth,
        closed - limit
    );
    let outcome = if closed.is_finite() && solved.is_finite() && relative <= bound {
        Outcome::Pass
    } else {
        Outcome::Fail(format!("closed form {closed} vs dense solve {solved}"))
    };
    row(outcome, detail)
}
