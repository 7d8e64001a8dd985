//! Model 3 (stochastic model): the caption's asymptotes with the partner
//! drawn from the other 2N - 1 particles and from the paper's Eq. 1 as
//! printed, and the closed form against a Monte Carlo of the same process.

use repro::models::Mixture;
use repro::models::stochastic::{PartnerRule, StochasticModel};
use repro::seeds;
use repro::stats::RatioOfReplicaMeans;

fn mixture(ratio: f64) -> Mixture {
    Mixture {
        eta: 0.93,
        mass: [1.0, 5.0],
        energy: [1.0, ratio],
    }
}

const PAPER: [(f64, f64); 3] = [(1.0, 0.926), (5.0, 0.798), (25.0, 0.755)];
const PAPER_PARTNER: PartnerRule = PartnerRule::OtherParticles { n_per_species: 100 };

/// The partner drawn from the other 2N - 1 discs (p = N/(2N - 1)) gives
/// all three of the caption's digits.
#[test]
fn other_particles_give_the_caption_to_half_a_unit_in_the_last_digit() {
    for (r, paper) in PAPER {
        let m = StochasticModel::new(&mixture(r), PAPER_PARTNER);
        let g = m.gamma_limit(mixture(r).energy);
        assert!(
            (g - paper).abs() <= 0.0005,
            "E_b/E_a = {r}: {g} vs caption {paper}"
        );
    }
}

/// The paper's Eq. 1 as printed (partner's species a fair coin): its
/// limits, 0.9259, 0.7976 and 0.7542, are the caption's first two values
/// and 0.754 for the third (CONVENTIONS.md, "Model 3: stochastic model").
#[test]
fn eq1_as_printed_gives_its_limits() {
    let expected = [0.9259, 0.7976, 0.7542];
    for ((r, _), want) in PAPER.iter().zip(expected) {
        let g = StochasticModel::paper_eq1(&mixture(*r)).gamma_limit(mixture(*r).energy);
        assert!(
            (g - want).abs() <= 5e-5,
            "E_b/E_a = {r}: Eq. 1 as printed gives {g}, expected {want}"
        );
    }
}

/// The closed form against a Monte Carlo run of the same stochastic process,
/// within K = 4 standard errors from 8 independent replicas.
#[test]
fn closed_form_agrees_with_monte_carlo() {
    const K: f64 = 4.0;
    for (c, (r, _)) in PAPER.iter().enumerate() {
        let mix = mixture(*r);
        let m = StochasticModel::new(&mix, PAPER_PARTNER);
        for (k, q) in [3.0, 30.0].into_iter().enumerate() {
            let mut est = RatioOfReplicaMeans::new();
            for rep in 0..8 {
                let mut rng = seeds::rng(99, &[c as u64, k as u64, rep]);
                let e = m.monte_carlo(
                    100,
                    q,
                    mix.energy,
                    (20.0 * (1.0 + q)) as u64,
                    6000,
                    &mut rng,
                );
                est.push(e[0], e[1]);
            }
            let e = est.estimate();
            let exact = m.gamma(q, mix.energy);
            assert!(
                (e.value - exact).abs() <= K * e.stderr,
                "E_b/E_a = {r}, q = {q}: MC {} ± {} vs closed form {exact}",
                e.value,
                e.stderr
            );
        }
    }
}
