//! The estimates of the height study: per point (study, height, case) the
//! gammas, the band's diagnostics and their stationarity; per study the
//! spread between the heating cases and the fits with a free limit
//! (CONVENTIONS.md, "The box-height study").

use super::run::{HalfRecord, HeightRun};
use super::{MAIN, Scene, Study};
use crate::models::edmd::observers::profile;
use crate::output::Statistic;
use crate::stats::fit::{PowerLawFit, fit_power_law_with_limit};
use crate::stats::{Estimate, RatioOfReplicaMeans};
use crate::targets::ratio_profiles::{ProfileRecord, case_of, count};
use anyhow::Result;
use std::f64::consts::PI;

/// A point is stationary when every observable's two half-windows agree
/// within this many combined standard errors.
pub const STATIONARY_Z: f64 = 3.0;

/// The regime of a point (CONVENTIONS.md, "The box-height study").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Regime {
    /// Dilute throughout and even along x.
    Gas,
    /// A denser band at mid-height, neither dilute nor clustered.
    Band,
    /// A dense or transversely broken-up cluster.
    Cluster,
}

/// Peak area fraction below which, with [`GAS_MODE_POWER`], a point is a
/// gas: twice the boxes' mean area fraction.
pub(crate) const GAS_PEAK: f64 = 0.2;
/// First-mode power per disc below which, with [`GAS_PEAK`], a point is a
/// gas: an even gas has about 1.
pub(crate) const GAS_MODE_POWER: f64 = 2.0;
/// Peak area fraction from which a point is a cluster (a dense liquid; hard
/// discs freeze near 0.70).
pub(crate) const CLUSTER_PEAK: f64 = 0.5;
/// First-mode power per disc from which a point is a cluster.
pub(crate) const CLUSTER_MODE_POWER: f64 = 10.0;

impl Regime {
    /// The rule, on the point estimates.
    pub(crate) fn of(peak_area_fraction: f64, mode_power_per_disc: f64) -> Self {
        if peak_area_fraction >= CLUSTER_PEAK || mode_power_per_disc >= CLUSTER_MODE_POWER {
            Self::Cluster
        } else if peak_area_fraction < GAS_PEAK && mode_power_per_disc < GAS_MODE_POWER {
            Self::Gas
        } else {
            Self::Band
        }
    }

    /// The code of the `regime` statistic: 0 gas, 1 band, 2 cluster.
    pub(crate) fn code(self) -> f64 {
        match self {
            Self::Gas => 0.0,
            Self::Band => 1.0,
            Self::Cluster => 2.0,
        }
    }
}

/// The observables of one point from the replicas' sums of one window.
#[derive(Clone, Debug)]
pub(crate) struct Observables {
    pub(crate) centre_gamma: Estimate,
    pub(crate) bulk_gamma: Estimate,
    pub(crate) heavy_share: Estimate,
    pub(crate) peak_area_fraction: Estimate,
    pub(crate) mode_power_per_disc: Estimate,
    pub(crate) recollision_fraction: Estimate,
    /// gamma(z) per bin.
    pub(crate) gamma_z: Vec<Estimate>,
    /// The aligned central-half density along x over its mean, per x-bin.
    pub(crate) aligned_density: Vec<Estimate>,
}

impl Observables {
    /// The observables the stationarity check compares, by name.
    fn checked(&self) -> [(&'static str, Estimate); 6] {
        [
            ("centre_gamma", self.centre_gamma),
            ("bulk_gamma", self.bulk_gamma),
            ("heavy_share_of_central_half", self.heavy_share),
            ("peak_area_fraction", self.peak_area_fraction),
            ("transverse_mode_power_per_disc", self.mode_power_per_disc),
            ("recollision_fraction", self.recollision_fraction),
        ]
    }
}

/// One point.
#[derive(Clone, Debug)]
pub(crate) struct Point {
    pub(crate) lz: f64,
    pub(crate) ratio: f64,
    pub(crate) whole: Observables,
    /// Second half against first, per checked observable.
    pub(crate) stationarity: Vec<(&'static str, Estimate)>,
    /// Pair collisions of the sampling windows, summed over replicas.
    pub(crate) sampled_collisions: u64,
}

impl Point {
    pub(crate) fn stationary(&self) -> bool {
        self.stationarity
            .iter()
            // A score of 0/0 (both halves exactly equal, with no error)
            // shows no drift.
            .all(|(_, z)| z.value.is_nan() || z.value.abs() < STATIONARY_Z)
    }

    pub(crate) fn regime(&self) -> Regime {
        Regime::of(
            self.whole.peak_area_fraction.value,
            self.whole.mode_power_per_disc.value,
        )
    }

    fn tag(&self, study: &str) -> String {
        format!("{study}.lz_{}.ratio_{}", self.lz, self.ratio)
    }
}

/// One study's points and fits.
#[derive(Clone, Debug)]
pub(crate) struct StudyResult {
    pub(crate) study: Study,
    /// `points[height][case]`.
    pub(crate) points: Vec<Vec<Point>>,
    /// Per height: last case's centre gamma minus the first's, and whether
    /// both points are stationary.
    pub(crate) spread: Vec<(f64, Estimate, bool)>,
    /// The spread against the height, from the stationary points.
    pub(crate) spread_fit: Option<PowerLawFit>,
    /// Per case: centre gamma against the height, from the stationary points.
    pub(crate) limit_fits: Vec<Option<PowerLawFit>>,
}

/// Every study of the scene.
pub(crate) struct Family {
    pub(crate) studies: Vec<StudyResult>,
    /// The homogeneous cooling gamma at the study's restitution.
    pub(crate) cooling_gamma: f64,
}

fn observables(scene: &Scene, study: &Study, lz: f64, halves: &[&HalfRecord]) -> Observables {
    let profiles: Vec<&ProfileRecord> = halves.iter().map(|h| &h.profile).collect();
    let bins = profiles[0].bins();
    let case = case_of(&profiles, lz);
    let central = profile::central_half_bins(lz, bins);
    let heavy_share = RatioOfReplicaMeans::of(profiles.iter().map(|p| {
        let b = count(p, 1, &central);
        (b, count(p, 0, &central) + b)
    }));
    let all: Vec<usize> = (0..bins).collect();
    let total = |p: &ProfileRecord, ks: &[usize]| count(p, 0, ks) + count(p, 1, ks);
    // The bin of the largest mean occupation, its area fraction from the
    // share of the disc-time spent there.
    let share = |k: usize| {
        RatioOfReplicaMeans::of(profiles.iter().map(|p| (total(p, &[k]), total(p, &all))))
    };
    let peak = (0..bins)
        .map(share)
        .enumerate()
        .fold(
            (0, f64::NEG_INFINITY, Estimate::exact(0.0)),
            |best, (k, e)| {
                if e.value > best.1 {
                    (k, e.value, e)
                } else {
                    best
                }
            },
        )
        .2;
    let n = scene.system(study, lz).n_total();
    let to_area_fraction = n * PI / (4.0 * study.lx * (lz / bins as f64));
    let x_bins = halves[0].aligned.len();
    Observables {
        centre_gamma: case.centre_gamma,
        bulk_gamma: case.bulk_gamma,
        heavy_share,
        peak_area_fraction: peak.scaled(to_area_fraction),
        mode_power_per_disc: RatioOfReplicaMeans::of(
            halves.iter().map(|h| (h.mode_power, h.discs)),
        ),
        recollision_fraction: RatioOfReplicaMeans::of(
            halves
                .iter()
                .map(|h| (h.recollisions as f64, h.collisions as f64)),
        ),
        gamma_z: case.gamma,
        aligned_density: (0..x_bins)
            .map(|k| {
                RatioOfReplicaMeans::of(
                    halves
                        .iter()
                        .map(|h| (h.aligned[k] * x_bins as f64, h.aligned.iter().sum::<f64>())),
                )
            })
            .collect(),
    }
}

/// The estimates of every point of every study from the records of every
/// replica, in job order ([`super::Height::jobs`]).
pub(crate) fn family(scene: &Scene, records: &[Vec<HeightRun>]) -> Result<Family> {
    let mut job = 0;
    let mut studies = Vec::new();
    for study in scene.studies() {
        let mut points = Vec::new();
        for &lz in &study.heights {
            let mut row = Vec::new();
            for &ratio in study.ratios() {
                let runs: Vec<&HeightRun> = records.iter().map(|r| &r[job]).collect();
                job += 1;
                let window: Vec<HalfRecord> = runs
                    .iter()
                    .map(|r| plus(&r.halves[0], &r.halves[1]))
                    .collect();
                let whole = observables(scene, &study, lz, &window.iter().collect::<Vec<_>>());
                let [h1, h2] = [0, 1].map(|h| {
                    observables(
                        scene,
                        &study,
                        lz,
                        &runs.iter().map(|r| &r.halves[h]).collect::<Vec<_>>(),
                    )
                });
                let stationarity = h1
                    .checked()
                    .iter()
                    .zip(h2.checked())
                    .map(|(&(name, a), (_, b))| (name, a.stationarity_z(b)))
                    .collect();
                row.push(Point {
                    lz,
                    ratio,
                    whole,
                    stationarity,
                    sampled_collisions: window.iter().map(|h| h.collisions).sum(),
                });
            }
            points.push(row);
        }
        studies.push(fits(study, points));
    }
    Ok(Family {
        studies,
        cooling_gamma: scene.cooling_gamma(scene.physics.eta)?,
    })
}

/// The sums of two half-windows.
fn plus(a: &HalfRecord, b: &HalfRecord) -> HalfRecord {
    HalfRecord {
        profile: a.profile.plus(&b.profile),
        snapshots: a.snapshots + b.snapshots,
        discs: a.discs + b.discs,
        mode_power: a.mode_power + b.mode_power,
        aligned: a
            .aligned
            .iter()
            .zip(&b.aligned)
            .map(|(x, y)| x + y)
            .collect(),
        collisions: a.collisions + b.collisions,
        recollisions: a.recollisions + b.recollisions,
    }
}

fn fits(study: Study, points: Vec<Vec<Point>>) -> StudyResult {
    let cases = study.ratios().len();
    let spread: Vec<(f64, Estimate, bool)> = if cases > 1 {
        points
            .iter()
            .map(|row| {
                let (a, b) = (&row[0], &row[cases - 1]);
                (
                    a.lz,
                    b.whole.centre_gamma.minus(a.whole.centre_gamma),
                    a.stationary() && b.stationary(),
                )
            })
            .collect()
    } else {
        Vec::new()
    };
    let fit = |pts: Vec<(f64, Estimate)>| fit_power_law_with_limit(&pts).ok();
    let spread_fit = fit(spread
        .iter()
        .filter(|s| s.2)
        .map(|&(lz, e, _)| (lz, e))
        .collect());
    let limit_fits = (0..cases)
        .map(|c| {
            fit(points
                .iter()
                .map(|row| &row[c])
                .filter(|p| p.stationary())
                .map(|p| (p.lz, p.whole.centre_gamma))
                .collect())
        })
        .collect();
    StudyResult {
        study,
        points,
        spread,
        spread_fit,
        limit_fits,
    }
}

/// The largest |gamma(z) - 1| / stderr over the bins, at one heating
/// energy: equipartition in every bin is exact for elastic discs between
/// flux-weighted walls, and how far other runs are from it is their score.
pub(crate) fn equipartition_max_abs_z(gamma_z: &[Estimate]) -> f64 {
    gamma_z
        .iter()
        .map(|g| ((g.value - 1.0) / g.stderr).abs())
        .fold(0.0, f64::max)
}

/// A fit's statistics under `prefix`, the same set whether or not the fit
/// could be made (`prefix.fitted` 1 or 0, the others NaN without a fit), so
/// that every seed's summary has the same statistics.
fn fit_statistics(
    stats: &mut Vec<Statistic>,
    prefix: &str,
    fit: Option<&PowerLawFit>,
    headline: bool,
) {
    let missing = Estimate {
        value: f64::NAN,
        stderr: f64::NAN,
    };
    let exact = |f: fn(&PowerLawFit) -> f64| Estimate::exact(fit.map_or(f64::NAN, f));
    stats.push(Statistic::new(
        format!("{prefix}.fitted"),
        Estimate::exact(if fit.is_some() { 1.0 } else { 0.0 }),
    ));
    let limit = Statistic::new(format!("{prefix}.limit"), fit.map_or(missing, |f| f.s_inf));
    stats.push(if headline { limit.headline() } else { limit });
    stats.push(Statistic::new(
        format!("{prefix}.amplitude"),
        fit.map_or(missing, |f| f.c),
    ));
    stats.push(Statistic::new(
        format!("{prefix}.exponent"),
        fit.map_or(missing, |f| f.p),
    ));
    stats.push(Statistic::new(format!("{prefix}.chi2"), exact(|f| f.chi2)));
    stats.push(Statistic::new(
        format!("{prefix}.dof"),
        exact(|f| f.dof as f64),
    ));
    // NaN also for an exact fit (no degrees of freedom left).
    stats.push(Statistic::new(
        format!("{prefix}.p_value"),
        exact(|f| f.p_value),
    ));
}

/// The summary statistics of the family.
pub(crate) fn statistics(scene: &Scene, family: &Family) -> Result<Vec<Statistic>> {
    let mut stats = vec![
        Statistic::new(
            "cooling_gamma_garzo_dufty",
            Estimate::exact(family.cooling_gamma),
        )
        .headline(),
    ];
    for s in &family.studies {
        let main = s.study.name == MAIN;
        for (k, row) in s.points.iter().enumerate() {
            let lz = s.study.heights[k];
            let [na, nb] = scene.system(&s.study, lz).counts();
            let mixture = nb as f64 / (na + nb) as f64;
            for p in row {
                point_statistics(&mut stats, &s.study.name, p, mixture, main);
            }
        }
        spread_statistics(&mut stats, s, main);
        let ratios = s.study.ratios();
        for (c, f) in s.limit_fits.iter().enumerate() {
            fit_statistics(
                &mut stats,
                &format!("centre_gamma_fit.{}.ratio_{}", s.study.name, ratios[c]),
                f.as_ref(),
                false,
            );
        }
    }
    Ok(stats)
}

/// Pushes the statistics of point `p` of study `name` onto `stats`: its
/// observables, run length, regime and stationarity checks (and, at
/// E_b/E_a = 1, the equipartition check); `mixture` the heavy discs' share
/// of all discs, the heavy share without segregation. Centre gamma is a
/// headline of the `main` study.
fn point_statistics(stats: &mut Vec<Statistic>, name: &str, p: &Point, mixture: f64, main: bool) {
    let tag = p.tag(name);
    let w = &p.whole;
    let centre = Statistic::new(format!("centre_gamma.{tag}"), w.centre_gamma);
    stats.push(if main { centre.headline() } else { centre });
    stats.push(Statistic::new(format!("bulk_gamma.{tag}"), w.bulk_gamma));
    stats.push(Statistic::new(
        format!("heavy_share_of_central_half.{tag}"),
        w.heavy_share,
    ));
    stats.push(Statistic::new(
        format!("heavy_share_of_central_half_minus_mixture.{tag}"),
        w.heavy_share.minus(Estimate::exact(mixture)),
    ));
    stats.push(Statistic::new(
        format!("peak_area_fraction.{tag}"),
        w.peak_area_fraction,
    ));
    stats.push(Statistic::new(
        format!("transverse_mode_power_per_disc.{tag}"),
        w.mode_power_per_disc,
    ));
    stats.push(Statistic::new(
        format!("recollision_fraction.{tag}"),
        w.recollision_fraction,
    ));
    stats.push(Statistic::new(
        format!("sampled_collisions.{tag}"),
        Estimate::exact(p.sampled_collisions as f64),
    ));
    stats.push(Statistic::new(
        format!("regime.{tag}"),
        Estimate::exact(p.regime().code()),
    ));
    stats.push(Statistic::new(
        format!("stationary.{tag}"),
        Estimate::exact(if p.stationary() { 1.0 } else { 0.0 }),
    ));
    for (obs, z) in &p.stationarity {
        stats.push(Statistic::new(format!("stationarity_z.{obs}.{tag}"), *z));
    }
    if p.ratio == 1.0 {
        stats.push(Statistic::new(
            format!("equipartition_max_abs_z.{tag}"),
            Estimate::exact(equipartition_max_abs_z(&w.gamma_z)),
        ));
    }
}

/// Pushes the spread statistics of study `s` onto `stats`: the spread of
/// centre gamma between the last and first heating case at each height,
/// then (when there is a spread) the number of points fitted and the
/// spread's fit, a headline of the `main` study.
fn spread_statistics(stats: &mut Vec<Statistic>, s: &StudyResult, main: bool) {
    let name = &s.study.name;
    let ratios = s.study.ratios();
    let last = ratios.len().saturating_sub(1);
    for &(lz, e, _) in &s.spread {
        stats.push(Statistic::new(
            format!(
                "centre_gamma_spread.{name}.lz_{lz}.ratio_{}_minus_ratio_{}",
                ratios[last], ratios[0]
            ),
            e,
        ));
    }
    if s.spread.is_empty() {
        return;
    }
    stats.push(Statistic::new(
        format!("spread_fit.{name}.points"),
        Estimate::exact(s.spread.iter().filter(|x| x.2).count() as f64),
    ));
    fit_statistics(
        stats,
        &format!("spread_fit.{name}"),
        s.spread_fit.as_ref(),
        main,
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_regime_rule_reads_both_diagnostics() {
        assert_eq!(Regime::of(0.15, 1.0), Regime::Gas);
        assert_eq!(Regime::of(0.25, 1.0), Regime::Band);
        assert_eq!(Regime::of(0.15, 3.0), Regime::Band);
        assert_eq!(Regime::of(0.55, 1.0), Regime::Cluster);
        assert_eq!(Regime::of(0.3, 12.0), Regime::Cluster);
    }

    #[test]
    fn equipartition_score_is_the_worst_bin() {
        let g = [
            Estimate {
                value: 1.01,
                stderr: 0.01,
            },
            Estimate {
                value: 0.97,
                stderr: 0.01,
            },
        ];
        assert!((equipartition_max_abs_z(&g) - 3.0).abs() < 1e-9);
    }
}
