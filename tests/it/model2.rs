//! Model 2 (random-collision model): the large-N closure of CONVENTIONS.md and
//! the finite-size drift of 2N = 200.

use repro::models::Mixture;
use repro::models::random_collision::{PairSelection, RandomCollisionModel};
use repro::models::stochastic::{PartnerRule, StochasticModel, UpdateRule};
use repro::seeds;
use repro::stats::{Estimate, RatioOfReplicaMeans};

/// Number of standard errors allowed.
const K: f64 = 4.0;

fn mixture(ratio: f64) -> Mixture {
    Mixture {
        eta: 0.93,
        mass: [1.0, 5.0],
        energy: [1.0, ratio],
    }
}

fn gamma(n_total: usize, ratio: f64, q: u64, events: f64, seed: u64) -> Estimate {
    let model = RandomCollisionModel {
        mixture: mixture(ratio),
        n_per_species: n_total / 2,
        collisions_per_step: q,
        heatings_per_step: 2,
        selection: PairSelection::Uniform,
    };
    let mut est = RatioOfReplicaMeans::new();
    for rep in 0..8 {
        let mut rng = seeds::rng(seed, &[rep]);
        let out = model.run(
            model.steps_for(2.0),
            model.steps_for(events / n_total as f64),
            &mut rng,
        );
        est.push(out.mean_energy[0], out.mean_energy[1]);
    }
    est.estimate()
}

/// `E = [I + (2/3) q_avg (I - M)]^-1 E0` with p = 1/2.
fn closure(ratio: f64, q: f64) -> f64 {
    let m = StochasticModel::new(
        &mixture(ratio),
        PartnerRule::Half,
        UpdateRule::OneDimensional,
    );
    m.gamma(2.0 / 3.0 * q, mixture(ratio).energy)
}

#[test]
fn large_n_agrees_with_the_closure() {
    for (c, ratio) in [1.0, 5.0, 25.0].into_iter().enumerate() {
        for q in [3, 30] {
            let e = gamma(20_000, ratio, q, 80_000.0, 10 + c as u64 * 100 + q);
            let exact = closure(ratio, q as f64);
            assert!(
                (e.value - exact).abs() <= K * e.stderr,
                "2N = 20000, E_b/E_a = {ratio}, q = {q}: {} ± {} vs closure {exact}",
                e.value,
                e.stderr
            );
        }
    }
}

#[test]
fn two_hundred_particles_drift_below_the_closure_at_large_q() {
    // Collisions conserve momentum, so the centre-of-mass energy is not
    // dissipated: at large q_avg gamma falls toward m_a/m_b (CONVENTIONS.md, "Model 2 sampling phase and the one-step recursion").
    let e = gamma(200, 25.0, 300, 20_000.0, 7);
    let exact = closure(25.0, 300.0);
    assert!(
        exact - e.value > 10.0 * e.stderr,
        "2N = 200, q = 300: {} ± {} not below closure {exact}",
        e.value,
        e.stderr
    );
}
