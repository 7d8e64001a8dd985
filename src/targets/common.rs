//! Statistics that several figures share, built from records of the same
//! observers: what the thermal walls emit (CONVENTIONS.md, "Thermal walls").

use crate::models::edmd::WallKind;
use crate::models::edmd::observers::WallEmissions;
use crate::output::Statistic;
use crate::stats::{Estimate, MeanOfRatios, MeanOfReplicas, RatioOfReplicaMeans};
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

/// The mean of gamma(z) = T_a(z)/T_b(z) over the bins `ks`, each bin
/// weighted equally, from every replica's per-bin `(count, energy)` sums
/// (CONVENTIONS.md, "Bulk and centre gamma").
pub(crate) fn mean_gamma<'a>(
    replicas: impl Iterator<Item = (&'a [Vec<f64>; 2], &'a [Vec<f64>; 2])>,
    ks: &[usize],
) -> Estimate {
    let mut m = MeanOfRatios::new();
    for (count, energy) in replicas {
        let t = |s: usize, k: usize| energy[s][k] / count[s][k];
        m.push(ks.iter().map(|&k| (t(0, k), t(1, k))).collect());
    }
    m.estimate()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::edmd::observers::profile::{
        CENTRE_HALF_WIDTH, central_half_bins, centre_bins,
    };

    #[test]
    fn the_bulk_gamma_is_the_mean_of_the_local_gammas_of_the_central_half() {
        // Two replicas, 6 bins of a 24-high box; T_a/T_b = 0.5, 0.75, 1,
        // 0.25 in the central half and 100 in the two outer bins.
        let gamma = [100.0, 0.5, 0.75, 1.0, 0.25, 100.0];
        let replica = |scale: f64| -> ([Vec<f64>; 2], [Vec<f64>; 2]) {
            let count = [vec![scale; 6], vec![2.0 * scale; 6]];
            let energy = [
                gamma.iter().map(|g| g * scale).collect(),
                vec![2.0 * scale; 6],
            ];
            (count, energy)
        };
        let reps = [replica(1.0), replica(4.0)];
        let of = |ks: &[usize]| mean_gamma(reps.iter().map(|(c, e)| (c, e)), ks);
        let bulk = of(&central_half_bins(24.0, 6));
        assert_eq!(bulk.value, 0.625);
        assert_eq!(bulk.stderr, 0.0);
        assert_eq!(of(&centre_bins(24.0, 6, CENTRE_HALF_WIDTH)).value, 0.875);
    }
}
