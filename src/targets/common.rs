//! Statistics that several figures share, built from records of the same
//! observers: what the thermal walls emit (CONVENTIONS.md, "Thermal walls").

use crate::models::edmd::WallKind;
use crate::models::edmd::observers::WallEmissions;
use crate::output::Statistic;
use crate::stats::{Estimate, MeanOfReplicas, RatioOfReplicaMeans};
use serde::{Deserialize, Serialize};

/// The wall sums of a run (see [`WallEmissions`]) and its sampled time.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct WallRecord {
    emissions: [f64; 2],
    emitted_energy: [f64; 2],
    gain: [f64; 2],
    duration: f64,
}

impl WallRecord {
    /// The sums of `w` over a run of length `duration`.
    pub(crate) fn new(w: WallEmissions, duration: f64) -> Self {
        Self {
            emissions: w.emissions,
            emitted_energy: w.emitted_energy,
            gain: w.gain,
            duration,
        }
    }
}

/// Per species, over the replicas `runs` of walls of form `wall` heating
/// with energies `energy`: the mean kinetic energy a disc leaves a wall
/// with, in units of its heating energy (`emission_energy_over_heating`, a
/// ratio of replica means, against its exact value for the wall form), and
/// the net power the walls put into the species (`wall_power`, the mean of
/// the replicas' energy gain per unit time).
pub(crate) fn wall_statistics(
    runs: &[&WallRecord],
    wall: WallKind,
    energy: [f64; 2],
    tag: &str,
) -> Vec<Statistic> {
    let mut stats = Vec::new();
    for (sp, name) in [(0, "a"), (1, "b")] {
        let emitted = RatioOfReplicaMeans::of(
            runs.iter()
                .map(|x| (x.emitted_energy[sp] / energy[sp], x.emissions[sp])),
        );
        stats.push(Statistic::new(
            format!("emission_energy_over_heating.{name}.{tag}"),
            emitted,
        ));
        let mut power = MeanOfReplicas::new();
        for x in runs {
            power.push(x.gain[sp] / x.duration);
        }
        stats.push(Statistic::new(
            format!("wall_power.{name}.{tag}"),
            power.estimate(),
        ));
    }
    stats.push(Statistic::new(
        format!("emission_energy_over_heating_exact.{tag}"),
        Estimate::exact(wall.emission_energy_over_heating()),
    ));
    stats
}
