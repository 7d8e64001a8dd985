//! Where in a step model 2 is sampled, and the statistics that compare
//! the phases: model 2's gamma in each, the one-step recursion's, and the
//! deviation from the large-N closure split into its parts
//! (CONVENTIONS.md, "Model 2 sampling phase and the one-step recursion").

use super::scene::Scene;
use super::{q_tag, ratio_tag};
use crate::models::random_collision::{EnergyAverages, MEAN_COS2_IMPACT, uncorrelated_peculiar};
use crate::models::recursion::OneStepRecursion;
use crate::output::Statistic;
use crate::stats::{Estimate, RatioOfReplicaMeans};
use serde::{Deserialize, Serialize};

/// A model-2 run's mean energies `[a, b]` in each sampling phase
/// ([`EnergyAverages`]).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Phases {
    after_heating: [f64; 2],
    before_heating: [f64; 2],
    event_average: [f64; 2],
    peculiar: [f64; 2],
}

impl From<EnergyAverages> for Phases {
    fn from(e: EnergyAverages) -> Self {
        Self {
            after_heating: e.mean_energy,
            before_heating: e.before_heating,
            event_average: e.event_average,
            peculiar: e.peculiar,
        }
    }
}

/// Where in a step model 2 is sampled (CONVENTIONS.md, "Model 2 sampling
/// phase and the one-step recursion").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Phase {
    /// Right after the step's heatings: the symbols of the figure.
    AfterHeating,
    /// After the step's collisions, before its heatings.
    BeforeHeating,
    /// After every event of the step, each weighing the same.
    EventAverage,
    /// As `EventAverage`, in the centre-of-mass frame of all 2N particles.
    Peculiar,
}

impl Phase {
    /// The statistic prefix: `model2` for the figure's symbols.
    pub(super) fn prefix(self) -> &'static str {
        match self {
            Self::AfterHeating => "model2",
            Self::BeforeHeating => "model2_before_heating",
            Self::EventAverage => "model2_event_average",
            Self::Peculiar => "model2_peculiar",
        }
    }

    pub(super) fn of(self, p: &Phases) -> [f64; 2] {
        match self {
            Self::AfterHeating => p.after_heating,
            Self::BeforeHeating => p.before_heating,
            Self::EventAverage => p.event_average,
            Self::Peculiar => p.peculiar,
        }
    }
}

/// Model 2's mean energies `[a, b]` at (size, case, point) in a phase, one
/// entry a replica in replica order.
type EnergiesIn<'a> = dyn Fn(usize, usize, usize, Phase) -> Vec<[f64; 2]> + 'a;

/// The sampling-phase statistics: for each (size, case, q_avg) model 2's
/// gamma in the other three phases and the
/// recursion's fixed point in three; and at `2N = n_total` the
/// decomposition of the deviation from the closure,
/// `total = phase + centre_of_mass + left_over`:
///
/// - `total = after - closure`,
/// - `phase = after - event_average`,
/// - `centre_of_mass = event_average - peculiar`,
/// - `left_over = peculiar - closure`,
///
/// and `centre_of_mass_floor`, the part of `centre_of_mass` that
/// independent velocities at the measured event-average energies would
/// give ([`uncorrelated_peculiar`]): the centre of mass's share that the
/// closure contains too. `centre_of_mass - centre_of_mass_floor` is the
/// undissipated excess; `left_over + centre_of_mass_floor` is the deviation
/// of the event average from the closure beyond both.
///
/// `phase`, `centre_of_mass` and `centre_of_mass_floor` are differences of
/// two gammas from the same runs; their errors are the delta-method errors
/// of the difference over paired replicas
/// ([`RatioOfReplicaMeans::gamma_difference`]), which keep the
/// correlation within a run. `total` and `left_over` carry the error of
/// their measured gamma (the closure is exact). The values add up exactly.
pub(super) fn phase_statistics(scene: &Scene, energies: &EnergiesIn) -> Vec<Statistic> {
    let ratios = &scene.physics.energy_ratios;
    let qs = &scene.model2.q_avg;
    let gamma_in =
        |size, case, point, phase| RatioOfReplicaMeans::gamma(energies(size, case, point, phase));
    let paired = |first: Vec<[f64; 2]>, second: Vec<[f64; 2]>| {
        RatioOfReplicaMeans::gamma_difference(first.into_iter().zip(second).map(|(x, y)| [x, y]))
    };
    let difference = |size, case, point, [p1, p2]: [Phase; 2]| {
        paired(
            energies(size, case, point, p1),
            energies(size, case, point, p2),
        )
    };
    let mut stats = Vec::new();
    for (c, &r) in ratios.iter().enumerate() {
        let e0 = scene.physics.mixture(r).energy;
        let closure = |q: f64| scene.closure(r).gamma(MEAN_COS2_IMPACT * q, e0);
        for (size, &n) in scene.sizes().iter().enumerate() {
            for (k, &q) in qs.iter().enumerate() {
                let at = format!("n{n}.{}.{}", ratio_tag(r), q_tag(q));
                for phase in [Phase::BeforeHeating, Phase::EventAverage, Phase::Peculiar] {
                    stats.push(Statistic::new(
                        format!("{}.{at}", phase.prefix()),
                        gamma_in(size, c, k, phase),
                    ));
                }
                let [after, before, events] =
                    OneStepRecursion::new(&scene.model2(r, n, q)).gammas();
                for (name, g) in [
                    ("recursion", after),
                    ("recursion_before_heating", before),
                    ("recursion_event_average", events),
                ] {
                    stats.push(Statistic::new(
                        format!("{name}.gamma.{at}"),
                        Estimate::exact(g),
                    ));
                }
            }
        }
        let n = scene.model2.n_total;
        let mass = scene.physics.mixture(r).mass;
        for (k, &q) in qs.iter().enumerate() {
            let at = format!("n{n}.{}.{}", ratio_tag(r), q_tag(q));
            let closure = Estimate::exact(closure(q));
            let events = energies(0, c, k, Phase::EventAverage);
            let floor = events
                .iter()
                .map(|&e| uncorrelated_peculiar(mass, (n / 2) as usize, e))
                .collect();
            let parts = [
                (
                    "total",
                    gamma_in(0, c, k, Phase::AfterHeating).minus(closure),
                ),
                (
                    "phase",
                    difference(0, c, k, [Phase::AfterHeating, Phase::EventAverage]),
                ),
                (
                    "centre_of_mass",
                    difference(0, c, k, [Phase::EventAverage, Phase::Peculiar]),
                ),
                (
                    "left_over",
                    gamma_in(0, c, k, Phase::Peculiar).minus(closure),
                ),
                ("centre_of_mass_floor", paired(events, floor)),
            ];
            for (part, e) in parts {
                let s = Statistic::new(format!("deviation.{part}.{at}"), e);
                stats.push(if q == 100.0 { s.headline() } else { s });
            }
        }
    }
    stats
}
