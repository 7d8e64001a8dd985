//! Model 2 (random-collision model): the large-N closure of CONVENTIONS.md,
//! the one-step recursion at 2N = 200, and what the finite-size deviation
//! of 2N = 200 is made of (CONVENTIONS.md, "Model 2 sampling phase and the
//! one-step recursion").

use repro::models::Mixture;
use repro::models::random_collision::{
    EnergyAverages, MEAN_COS2_IMPACT, PairSelection, RandomCollisionModel, uncorrelated_peculiar,
};
use repro::models::recursion::OneStepRecursion;
use repro::models::stochastic::{PartnerRule, StochasticModel};
use repro::seeds;
use repro::stats::{Estimate, RatioOfReplicaMeans, compare_replicas};

/// Number of standard errors allowed against the closure.
const K: f64 = 4.0;
/// Replicas of a run.
const REPLICAS: u64 = 8;
/// Replicas of the recursion test: with 16 the Student t of a real
/// deviation is not squeezed much by the mapping to a normal score.
const ORACLE_REPLICAS: u64 = 16;

fn mixture(ratio: f64) -> Mixture {
    Mixture {
        eta: 0.93,
        mass: [1.0, 5.0],
        energy: [1.0, ratio],
    }
}

/// The paper's model 2 at 2N = `n_total`, H = 2, C = q_avg.
fn model(n_total: usize, ratio: f64, q: u64) -> RandomCollisionModel {
    RandomCollisionModel {
        mixture: mixture(ratio),
        n_per_species: n_total / 2,
        collisions_per_step: q,
        heatings_per_step: 2,
        selection: PairSelection::Uniform,
    }
}

/// `count` replicas: two heatings a particle of warm-up, then
/// `heatings_per_particle` sampled.
fn replicas(
    model: &RandomCollisionModel,
    count: u64,
    heatings_per_particle: f64,
    seed: u64,
) -> Vec<EnergyAverages> {
    (0..count)
        .map(|rep| {
            let mut rng = seeds::rng(seed, &[rep]);
            model.run(
                model.steps_for(2.0),
                model.steps_for(heatings_per_particle),
                &mut rng,
            )
        })
        .collect()
}

fn gamma(runs: &[EnergyAverages], phase: Phase) -> Estimate {
    RatioOfReplicaMeans::gamma(runs.iter().map(phase))
}

/// A sampling phase of a run.
type Phase = fn(&EnergyAverages) -> [f64; 2];

/// gamma in `first` minus gamma in `second`, paired within replicas.
fn difference(runs: &[EnergyAverages], first: Phase, second: Phase) -> Estimate {
    RatioOfReplicaMeans::gamma_difference(runs.iter().map(|e| [first(e), second(e)]))
}

fn after(e: &EnergyAverages) -> [f64; 2] {
    e.mean_energy
}
fn before(e: &EnergyAverages) -> [f64; 2] {
    e.before_heating
}
fn events(e: &EnergyAverages) -> [f64; 2] {
    e.event_average
}
fn peculiar(e: &EnergyAverages) -> [f64; 2] {
    e.peculiar
}

/// `E = [I + (2/3) q_avg (I - M)]^-1 E0` with p = 1/2.
fn closure(ratio: f64, q: f64) -> f64 {
    let m = StochasticModel::new(&mixture(ratio), PartnerRule::Half);
    m.gamma(MEAN_COS2_IMPACT * q, mixture(ratio).energy)
}

/// At 2N = 20000 the step's phase and the centre of mass weigh 1/N: every
/// phase is the closure.
#[test]
fn large_n_agrees_with_the_closure() {
    for (c, ratio) in [1.0, 5.0, 25.0].into_iter().enumerate() {
        for q in [3, 30] {
            let runs = replicas(
                &model(20_000, ratio, q),
                REPLICAS,
                4.0,
                10 + c as u64 * 100 + q,
            );
            let exact = closure(ratio, q as f64);
            for (phase, of) in [("after heating", after as Phase), ("event average", events)] {
                let e = gamma(&runs, of);
                assert!(
                    (e.value - exact).abs() <= K * e.stderr,
                    "2N = 20000, E_b/E_a = {ratio}, q = {q}, {phase}: {} ± {} vs closure {exact}",
                    e.value,
                    e.stderr
                );
            }
        }
    }
}

/// Heatings a particle sampled by each replica of the recursion test: with
/// [`ORACLE_REPLICAS`] replicas, standard errors of 0.0005-0.003 in gamma.
const ORACLE_HEATINGS: f64 = 250.0;

/// Relative error allowed the recursion's phase shift beyond 3 standard
/// errors: what the recursion neglects (heated particles drawn with
/// replacement, 1/(4N) = 0.25%; `(I - K/N)^C` against `exp(-n_c K)`;
/// the centre of mass's excess energy, which grows like q_avg/N) is below it
/// at q_avg <= 10.
const SHIFT_MODEL_ERROR: f64 = 0.03;

/// At 2N = 200 and small q_avg the one-step recursion is model 2 sampled
/// after the heatings: within 3 standard errors (the normal score of the
/// replicas' Student t) at every point. The oracle is the recursion with
/// the partner of the other species with probability N/(2N-1), as uniform
/// pairs draw it; with the closure's p = 1/2 (`OneStepRecursion::new`,
/// Fig. 4's `recursion.*`) it is 0.0005-0.001 lower at E_b/E_a = 5 and 25,
/// a finite-N term of its own. The same runs check the phase shift itself,
/// after minus before heating, paired within replicas and so a hundred
/// times sharper, against the recursion's `E*_after - exp(-n_c K) E*_after`.
#[test]
fn the_one_step_recursion_predicts_two_hundred_particles_at_small_q() {
    for (c, ratio) in [1.0, 5.0, 25.0].into_iter().enumerate() {
        for q in [1, 3, 10] {
            let m = model(200, ratio, q);
            let runs = replicas(
                &m,
                ORACLE_REPLICAS,
                ORACLE_HEATINGS,
                500 + 10 * c as u64 + q,
            );
            let partner = PartnerRule::OtherParticles {
                n_per_species: m.n_per_species,
            };
            let [rec_after, rec_before, _] = OneStepRecursion::with_partner(&m, partner).gammas();
            let at = format!("2N = 200, E_b/E_a = {ratio}, q_avg = {q}");
            let measured = gamma(&runs, after);
            let cmp = compare_replicas(
                (measured.value, measured.stderr, Some(ORACLE_REPLICAS)),
                (rec_after, 0.0, None),
                3.0,
            );
            assert!(
                cmp.pass,
                "{at}: after heating {:.5} ± {:.5} vs recursion {rec_after:.5} (z = {:.2})",
                measured.value, measured.stderr, cmp.z
            );
            let shift = difference(&runs, after, before);
            let expected = rec_after - rec_before;
            let tolerance = 3.0 * shift.stderr + SHIFT_MODEL_ERROR * expected.abs();
            assert!(
                (shift.value - expected).abs() <= tolerance,
                "{at}: after - before heating {:.6} ± {:.6} vs recursion {expected:.6}",
                shift.value,
                shift.stderr
            );
        }
    }
}

/// What the deviation of 2N = 200 from the closure is made of at
/// q_avg = 300, measured: `total = phase + centre_of_mass + left_over`,
/// the phase (after heating minus the event average) and the centre of
/// mass (event average minus the peculiar energies) paired within
/// replicas. Both parts are real and neither is the whole. The phase is
/// the larger, about 60-70% of the total, within a quarter of the
/// recursion's (about 10% smaller: the recursion knows nothing of the
/// centre of mass). The centre of mass holds far more than the floor
/// that independent velocities would give it, because only heating
/// removes its energy. Once the phase and the centre of mass's excess are
/// taken out, what is left is the closure within 4 standard errors.
#[test]
fn two_hundred_particles_deviate_by_phase_and_centre_of_mass() {
    for ratio in [5.0, 25.0] {
        let q = 300;
        let m = model(200, ratio, q);
        let runs = replicas(&m, REPLICAS, 100.0, 7 + q + ratio as u64);
        let exact = Estimate::exact(closure(ratio, q as f64));
        let total = gamma(&runs, after).minus(exact);
        let phase = difference(&runs, after, events);
        let centre_of_mass = difference(&runs, events, peculiar);
        let left_over = gamma(&runs, peculiar).minus(exact);
        let floor = RatioOfReplicaMeans::gamma_difference(runs.iter().map(|e| {
            let independent =
                uncorrelated_peculiar(m.mixture.mass, m.n_per_species, e.event_average);
            [e.event_average, independent]
        }));
        let excess = centre_of_mass.value - floor.value;
        let [rec_after, _, rec_events] = OneStepRecursion::new(&m).gammas();
        let rec_phase = rec_after - rec_events;
        let at = format!("2N = 200, E_b/E_a = {ratio}, q_avg = {q}");
        let parts = format!(
            "total {total:?}, phase {phase:?} (recursion {rec_phase}), centre of mass \
             {centre_of_mass:?}, floor {floor:?}, left over {left_over:?}"
        );
        assert!(total.value < -10.0 * total.stderr, "{at}: {parts}");
        assert!(phase.value < -10.0 * phase.stderr, "{at}: {parts}");
        assert!(excess < -5.0 * centre_of_mass.stderr, "{at}: {parts}");
        for part in [phase.value, excess] {
            assert!(part.abs() < 0.9 * total.value.abs(), "{at}: {parts}");
        }
        assert!(
            (phase.value / rec_phase - 1.0).abs() < 0.25,
            "{at}: {parts}"
        );
        let rest = left_over.value + floor.value;
        assert!(rest.abs() <= K * left_over.stderr, "{at}: {parts}");
    }
}
