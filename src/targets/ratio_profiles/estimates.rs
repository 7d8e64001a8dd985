//! A run's profile sums and the estimates of one (wall, case) from its
//! replicas' sums: gamma(z), n_a/n_b(z), the bulk, centre and wall values,
//! and the profile's shape (CONVENTIONS.md, "Profiles and binning", "Bulk
//! and centre gamma").

use crate::models::edmd::observers::{ProfileSums, profile};
use crate::stats::{Estimate, RatioOfReplicaMeans, jackknife};
use crate::targets::common::mean_gamma;
use serde::{Deserialize, Serialize};

/// The sums of one run's profile that the estimates need (see [`ProfileSums`]).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ProfileRecord {
    count: [Vec<f64>; 2],
    energy: [Vec<f64>; 2],
    bulk: [[f64; 2]; 2],
}

impl ProfileRecord {
    /// Profile bins.
    pub(crate) fn bins(&self) -> usize {
        self.count[0].len()
    }

    /// The sums of two runs (two halves of one window, say).
    pub(crate) fn plus(&self, other: &ProfileRecord) -> ProfileRecord {
        ProfileRecord {
            count: profile::add_bins(&self.count, &other.count),
            energy: profile::add_bins(&self.energy, &other.energy),
            bulk: [0, 1].map(|s| [0, 1].map(|k| self.bulk[s][k] + other.bulk[s][k])),
        }
    }
}

impl From<ProfileSums> for ProfileRecord {
    fn from(p: ProfileSums) -> Self {
        Self {
            count: p.count,
            energy: p.energy,
            bulk: p.bulk,
        }
    }
}

/// Per-bin and pooled estimates of one (wall, ratio) case.
pub(crate) struct CaseEstimates {
    pub(crate) gamma: Vec<Estimate>,
    pub(crate) density_ratio: Vec<Estimate>,
    /// Each species' temperature (mean kinetic energy per disc) by bin.
    pub(super) temperature: [Vec<Estimate>; 2],
    /// Each species' share of its discs found in each bin.
    pub(super) bin_share: [Vec<Estimate>; 2],
    /// The mean of gamma(z) over the bins of the central half.
    pub(crate) bulk_gamma: Estimate,
    /// The mean of gamma(z) over the bins within `CENTRE_HALF_WIDTH` of
    /// the mid-plane.
    pub(crate) centre_gamma: Estimate,
    /// The pooled central-half ratio: each species' mean energy over every
    /// disc found in the central half (weighted by its own density).
    pub(crate) pooled_central_gamma: Estimate,
    pub(super) wall_gamma: Estimate,
    pub(super) wall_density_ratio: Estimate,
    pub(super) centre_density_ratio: Estimate,
}

/// The quantities the wall and bulk verdicts judge, each a function of the
/// same replicas' sums with a jackknife error (CONVENTIONS.md, "Bulk and
/// centre gamma").
pub(super) struct ProfileShape {
    /// Mean gamma(z) of the inner central-half bins minus that of the outer
    /// ones (`profile::central_half_split`): positive for a dome.
    pub(super) bulk_dome: Estimate,
    /// The bulk gamma minus the wall gamma: the change from the walls in.
    pub(super) wall_to_bulk_change: Estimate,
    /// `bulk_dome / wall_to_bulk_change`.
    pub(super) dome_over_change: Estimate,
    /// `|bulk - E_a/E_b| - |wall - E_a/E_b|`: positive where the wall gamma
    /// lies nearer the heating ratio than the bulk gamma does.
    pub(super) wall_nearer: Estimate,
}

impl ProfileShape {
    pub(super) fn of(profiles: &[&ProfileRecord], lz: f64, heating_ratio: f64) -> Self {
        let bins = profiles[0].bins();
        let (inner, outer) = profile::central_half_split(lz, bins);
        let bulk = profile::central_half_bins(lz, bins);
        let walls = [0, bins - 1];
        // The figures' estimators on a subset of replicas: the mean over
        // bins of the ratio of replica-mean temperatures, and the ratio of
        // replica-mean energies pooled over the wall bins.
        let mean_of_gamma = |rs: &[usize], ks: &[usize]| {
            ks.iter()
                .map(|&k| {
                    let t = |s: usize| -> f64 {
                        rs.iter()
                            .map(|&r| profiles[r].energy[s][k] / profiles[r].count[s][k])
                            .sum()
                    };
                    t(0) / t(1)
                })
                .sum::<f64>()
                / ks.len() as f64
        };
        let wall_gamma = |rs: &[usize]| {
            let e = |s: usize| -> f64 {
                rs.iter()
                    .map(|&r| mean_energy(profiles[r], s, &walls))
                    .sum()
            };
            e(0) / e(1)
        };
        let n = profiles.len();
        let dome = |rs: &[usize]| mean_of_gamma(rs, &inner) - mean_of_gamma(rs, &outer);
        let change = |rs: &[usize]| mean_of_gamma(rs, &bulk) - wall_gamma(rs);
        Self {
            bulk_dome: jackknife(n, dome),
            wall_to_bulk_change: jackknife(n, change),
            dome_over_change: jackknife(n, |rs| dome(rs) / change(rs)),
            wall_nearer: jackknife(n, |rs| {
                (mean_of_gamma(rs, &bulk) - heating_ratio).abs()
                    - (wall_gamma(rs) - heating_ratio).abs()
            }),
        }
    }
}

/// Ratio of pooled means over replicas of `(x, y) = f(replica's profile)`.
fn ratio_over(profiles: &[&ProfileRecord], f: impl Fn(&ProfileRecord) -> (f64, f64)) -> Estimate {
    RatioOfReplicaMeans::of(profiles.iter().map(|p| f(p)))
}

/// Mean kinetic energy of species `s` over the bins `ks` of one profile.
fn mean_energy(p: &ProfileRecord, s: usize, ks: &[usize]) -> f64 {
    let (e, n) = ks.iter().fold((0.0, 0.0), |(e, n), &k| {
        (e + p.energy[s][k], n + p.count[s][k])
    });
    e / n
}

/// Discs of species `s` found in the bins `ks` of one profile.
pub(crate) fn count(p: &ProfileRecord, s: usize, ks: &[usize]) -> f64 {
    ks.iter().map(|&k| p.count[s][k]).sum()
}

/// The estimates of one case from its replicas' sums (also used by `repro
/// bench sampling`, so that it measures the figures' own estimators).
pub(crate) fn case_of(profiles: &[&ProfileRecord], lz: f64) -> CaseEstimates {
    let bins = profiles[0].count[0].len();
    let gamma_in =
        |ks: &[usize]| ratio_over(profiles, |p| (mean_energy(p, 0, ks), mean_energy(p, 1, ks)));
    let density_in = |ks: &[usize]| ratio_over(profiles, |p| (count(p, 0, ks), count(p, 1, ks)));
    let walls = [0, bins - 1];
    let centre = [bins / 2 - 1, bins / 2];
    let mean_of_gamma =
        |ks: &[usize]| mean_gamma(profiles.iter().map(|p| (&p.count, &p.energy)), ks);
    let all: Vec<usize> = (0..bins).collect();
    CaseEstimates {
        temperature: [0, 1].map(|s| {
            (0..bins)
                .map(|k| ratio_over(profiles, |p| (p.energy[s][k], p.count[s][k])))
                .collect()
        }),
        bin_share: [0, 1].map(|s| {
            (0..bins)
                .map(|k| ratio_over(profiles, |p| (p.count[s][k], count(p, s, &all))))
                .collect()
        }),
        gamma: (0..bins).map(|k| gamma_in(&[k])).collect(),
        density_ratio: (0..bins).map(|k| density_in(&[k])).collect(),
        bulk_gamma: mean_of_gamma(&profile::central_half_bins(lz, bins)),
        centre_gamma: mean_of_gamma(&profile::centre_bins(lz, bins, profile::CENTRE_HALF_WIDTH)),
        pooled_central_gamma: pooled_central_gamma(profiles.iter().map(|p| &p.bulk)),
        wall_gamma: gamma_in(&walls),
        wall_density_ratio: density_in(&walls),
        centre_density_ratio: density_in(&centre),
    }
}

/// The pooled central-half ratio from each replica's pooled bulk sums
/// `[count, energy]` per species (CONVENTIONS.md, "Bulk and centre gamma"):
/// a ratio of the replicas' mean energies of a and b pooled over the
/// central half. Not the bulk gamma where density and temperature vary.
fn pooled_central_gamma<'a>(replicas: impl Iterator<Item = &'a [[f64; 2]; 2]>) -> Estimate {
    RatioOfReplicaMeans::gamma(replicas.map(profile::mean_energies))
}
