//! Model 3 (stochastic model): the caption's asymptotes, the Eq. 1
//! discrepancy, and the closed form against a Monte Carlo of the same process.

use repro::models::Mixture;
use repro::models::stochastic::{PartnerRule, StochasticModel, UpdateRule};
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

#[test]
fn asymptotes_match_the_caption_to_half_a_unit_in_the_last_digit() {
    for (r, paper) in PAPER {
        let m = StochasticModel::new(&mixture(r), PAPER_PARTNER, UpdateRule::OneDimensional);
        let g = m.gamma_limit(mixture(r).energy);
        assert!(
            (g - paper).abs() <= 0.0005,
            "E_b/E_a = {r}: {g} vs caption {paper}"
        );
    }
}

#[test]
fn eq1_read_literally_does_not_give_the_caption() {
    // CONVENTIONS.md: about 0.933, 0.712, 0.642.
    let expected = [0.933, 0.712, 0.642];
    for ((r, paper), lit) in PAPER.iter().zip(expected) {
        let m = StochasticModel::new(&mixture(*r), PAPER_PARTNER, UpdateRule::PaperEq1Literal);
        let g = m.gamma_limit(mixture(*r).energy);
        assert!(
            (g - lit).abs() < 0.001,
            "E_b/E_a = {r}: literal Eq. 1 gives {g}"
        );
        assert!(
            (g - paper).abs() > 0.005,
            "literal Eq. 1 unexpectedly gives the caption"
        );
    }
}

#[test]
fn half_partner_probability_moves_the_third_asymptote_to_0_754() {
    let m = StochasticModel::new(
        &mixture(25.0),
        PartnerRule::Half,
        UpdateRule::OneDimensional,
    );
    let g = m.gamma_limit(mixture(25.0).energy);
    assert!((g - 0.754).abs() <= 0.0005, "{g}");
}

/// The closed form against a Monte Carlo run of the same stochastic process,
/// within K = 4 standard errors from 8 independent replicas.
#[test]
fn closed_form_agrees_with_monte_carlo() {
    const K: f64 = 4.0;
    for (c, (r, _)) in PAPER.iter().enumerate() {
        let mix = mixture(*r);
        let m = StochasticModel::new(&mix, PAPER_PARTNER, UpdateRule::OneDimensional);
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
