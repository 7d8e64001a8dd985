//! The ratio-profile statistics: per (wall, case) the bulk, centre and wall
//! values with their stationarity checks, what the walls emit and the
//! profile's shape; per wall form the spread of the bulk gamma across
//! cases; and every bin of gamma(z) and n_a/n_b(z).

use super::estimates::{CaseEstimates, ProfileRecord, ProfileShape, case_of};
use super::{ProfileRun, Record, Scene};
use crate::output::Statistic;
use crate::targets::common::{WallRecord, wall_statistics};

/// The estimates of every (wall, case), in that nesting order, from the
/// whole sampling window and from each half of it.
pub(super) struct Estimates {
    cases: usize,
    whole: Vec<CaseEstimates>,
    halves: [Vec<CaseEstimates>; 2],
}

impl Estimates {
    pub(super) fn of(scene: &Scene, records: &[Record]) -> Self {
        let cases = scene.physics.energy_ratios.len();
        let lz = scene.system.lz;
        let estimates = |pick: &dyn Fn(&ProfileRun) -> ProfileRecord| -> Vec<CaseEstimates> {
            let mut out = Vec::new();
            for w in 0..scene.walls.len() {
                for c in 0..cases {
                    let runs: Vec<ProfileRecord> =
                        records.iter().map(|r| pick(&r[w * cases + c])).collect();
                    out.push(case_of(&runs.iter().collect::<Vec<_>>(), lz));
                }
            }
            out
        };
        Self {
            cases,
            whole: estimates(&|r| r.whole()),
            halves: [0, 1].map(|h| estimates(&|r: &ProfileRun| r.halves[h].clone())),
        }
    }

    /// The position of (wall `w`, case `c`) in a record.
    fn at(&self, w: usize, c: usize) -> usize {
        w * self.cases + c
    }

    /// The estimates of (wall `w`, case `c`) over the whole window.
    pub(super) fn case(&self, w: usize, c: usize) -> &CaseEstimates {
        &self.whole[self.at(w, c)]
    }
}

/// Every statistic, wall form by wall form: its cases', then its spread,
/// then its profiles' bins.
pub(super) fn statistics(scene: &Scene, records: &[Record], est: &Estimates) -> Vec<Statistic> {
    let mut stats = Vec::new();
    for w in 0..scene.walls.len() {
        for c in 0..scene.physics.energy_ratios.len() {
            stats.extend(case_statistics(scene, records, est, w, c));
        }
        stats.extend(spread_statistics(scene, est, w));
        stats.extend(bin_statistics(scene, est, w));
    }
    stats
}

/// The statistics of (wall `w`, case `c`).
fn case_statistics(
    scene: &Scene,
    records: &[Record],
    est: &Estimates,
    w: usize,
    c: usize,
) -> Vec<Statistic> {
    let wall = scene.walls[w];
    let wn = wall.name();
    let r = scene.physics.energy_ratios[c];
    let k = est.case(w, c);
    let tag = format!("{wn}.ratio_{r}");
    let mut stats = vec![
        Statistic::new(format!("bulk_gamma.{tag}"), k.bulk_gamma).headline(),
        Statistic::new(format!("centre_gamma.{tag}"), k.centre_gamma).headline(),
        Statistic::new(
            format!("pooled_central_gamma.{tag}"),
            k.pooled_central_gamma,
        ),
    ];
    stats.extend(stationarity_statistics(est, w, c, &tag));
    let at = est.at(w, c);
    let runs: Vec<&WallRecord> = records.iter().map(|rec| &rec[at].walls).collect();
    stats.extend(wall_statistics(
        &runs,
        wall,
        scene.physics.mixture(r).energy,
        &tag,
    ));
    stats.push(Statistic::new(format!("wall_gamma.{tag}"), k.wall_gamma).headline());
    stats.extend(shape_statistics(scene, records, at, r, &tag));
    stats.push(Statistic::new(
        format!("wall_density_ratio.{tag}"),
        k.wall_density_ratio,
    ));
    stats.push(
        Statistic::new(
            format!("centre_density_ratio.{tag}"),
            k.centre_density_ratio,
        )
        .headline(),
    );
    if w > 0 {
        stats.push(
            Statistic::new(
                format!(
                    "bulk_gamma_shift.{wn}_minus_{}.ratio_{r}",
                    scene.walls[0].name()
                ),
                k.bulk_gamma.minus(est.case(0, c).bulk_gamma),
            )
            .headline(),
        );
    }
    stats
}

/// The stationarity checks of (wall `w`, case `c`), `tag` naming it: the
/// z-score of the difference between the two halves of the sampling window
/// for the bulk, centre and wall gamma and the centre density ratio.
fn stationarity_statistics(est: &Estimates, w: usize, c: usize, tag: &str) -> Vec<Statistic> {
    let [h1, h2] = [&est.halves[0][est.at(w, c)], &est.halves[1][est.at(w, c)]];
    [
        ("bulk_gamma", h1.bulk_gamma, h2.bulk_gamma),
        ("centre_gamma", h1.centre_gamma, h2.centre_gamma),
        ("wall_gamma", h1.wall_gamma, h2.wall_gamma),
        (
            "centre_density_ratio",
            h1.centre_density_ratio,
            h2.centre_density_ratio,
        ),
    ]
    .into_iter()
    .map(|(name, first, second)| {
        Statistic::new(
            format!("stationarity_z.{name}.{tag}"),
            first.stationarity_z(second),
        )
    })
    .collect()
}

/// The shape of the gamma(z) profile at record position `at` (heating case
/// E_b/E_a = `r`, `tag` naming it): the bulk dome, the change from the
/// walls in, their ratio, and whether the wall is nearer the heating ratio
/// than the bulk.
fn shape_statistics(
    scene: &Scene,
    records: &[Record],
    at: usize,
    r: f64,
    tag: &str,
) -> Vec<Statistic> {
    let runs: Vec<ProfileRecord> = records.iter().map(|rec| rec[at].whole()).collect();
    let e = scene.physics.mixture(r).energy;
    let shape = ProfileShape::of(
        &runs.iter().collect::<Vec<_>>(),
        scene.system.lz,
        e[0] / e[1],
    );
    [
        ("bulk_dome", shape.bulk_dome),
        ("wall_to_bulk_change", shape.wall_to_bulk_change),
        ("bulk_dome_over_wall_change", shape.dome_over_change),
        ("wall_nearer_heating_ratio_than_bulk", shape.wall_nearer),
    ]
    .into_iter()
    .map(|(name, e)| Statistic::new(format!("{name}.{tag}"), e))
    .collect()
}

/// The bulk gamma of each case of wall form `w` minus that of the case
/// before it.
fn spread_statistics(scene: &Scene, est: &Estimates, w: usize) -> Vec<Statistic> {
    let ratios = &scene.physics.energy_ratios;
    (1..ratios.len())
        .map(|c| {
            Statistic::new(
                format!(
                    "bulk_gamma_spread.{}.ratio_{}_minus_ratio_{}",
                    scene.walls[w].name(),
                    ratios[c],
                    ratios[c - 1]
                ),
                est.case(w, c)
                    .bulk_gamma
                    .minus(est.case(w, c - 1).bulk_gamma),
            )
        })
        .collect()
}

/// gamma(z) and n_a/n_b(z) of every case of wall form `w`, bin by bin.
fn bin_statistics(scene: &Scene, est: &Estimates, w: usize) -> Vec<Statistic> {
    let wn = scene.walls[w].name();
    let mut stats = Vec::new();
    for (c, &r) in scene.physics.energy_ratios.iter().enumerate() {
        let k = est.case(w, c);
        for (b, (g, d)) in k.gamma.iter().zip(&k.density_ratio).enumerate() {
            stats.push(Statistic::new(
                format!("gamma_z.{wn}.ratio_{r}.bin_{b}"),
                *g,
            ));
            stats.push(Statistic::new(
                format!("density_ratio_z.{wn}.ratio_{r}.bin_{b}"),
                *d,
            ));
        }
    }
    stats
}
