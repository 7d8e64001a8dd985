//! Part 1, equilibrium. Elastic discs (`eta = 1`) between flux-weighted
//! walls that heat both species alike (`E_a = E_b = E`, wall temperature
//! `T = 2E`) are in equilibrium: `gamma(z) = 1` and `n_a(z)/n_b(z) = 1` in
//! every bin, and the velocity components are Gaussian with variance
//! `T/m_s`. Started at the wall temperature.

use super::plot::{level, panel, point, series};
use super::{Lengths, SPECIES, Scene, chi2_per_dof, pair_collisions, score};
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::{SnapshotProfile, VelocityHistogram, VelocityMoments};
use crate::models::edmd::{Config, Edmd, WallKind, init};
use crate::output::{Mark, Panel, Point, Statistic};
use crate::scene::FieldError;
use crate::scene::Physics;
use crate::scene::event_driven::System;
use crate::scene::keys::{common, validation as keys};
use crate::seeds;
use crate::stats::{Estimate, MeanOfReplicas, RatioOfReplicaMeans};
use anyhow::Result;
use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, Normal};

/// The box, the heating energy `E` of both species and the sampling.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct EquilibriumPart {
    system: System,
    /// `E_a = E_b`; the wall temperature is `2E`.
    energy: f64,
    /// z-bins of the profiles.
    bins: usize,
    /// Time between snapshots.
    sample_interval: f64,
    /// Bins of the velocity histogram over `[-range, range]` (even).
    velocity_bins: usize,
    /// Half-width of the velocity histogram, in units of `sqrt(T/m)`.
    velocity_range: f64,
}

impl EquilibriumPart {
    pub(super) fn validate(&self, physics: &Physics) -> Result<(), FieldError> {
        self.system.validate_at("equilibrium.system", physics)?;
        keys::ENERGY.check(self.energy)?;
        common::BINS.check_at("equilibrium.bins", self.bins)?;
        common::SAMPLE_INTERVAL.check_at("equilibrium.sample_interval", self.sample_interval)?;
        keys::VELOCITY_BINS.check(self.velocity_bins)?;
        keys::VELOCITY_RANGE.check(self.velocity_range)
    }

    /// The system: the paper's masses, `eta = 1`, both species heated with
    /// `E`.
    fn config(&self, physics: &Physics) -> Config {
        let physics = Physics {
            eta: 1.0,
            energy_a: self.energy,
            energy_ratios: vec![1.0],
            ..physics.clone()
        };
        self.system.config(&physics, WallKind::Maxwell, 1.0)
    }

    /// Collisions of one run.
    pub(super) fn work(&self, q: &Lengths) -> u64 {
        pair_collisions(
            q.warmup_collisions_per_disc + q.sample_equilibrium_collisions_per_disc,
            self.system.n_total() as usize,
        )
    }

    fn bin_centre(&self, k: usize) -> f64 {
        (k as f64 + 0.5) * (self.system.lz / self.bins as f64)
    }
}

/// One run's sums.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct EquilibriumRun {
    /// Snapshot counts per species and z-bin.
    count: [Vec<f64>; 2],
    /// Snapshot kinetic energies per species and z-bin.
    energy: [Vec<f64>; 2],
    /// `[count, sum v_c^2, sum v_c^4]` per species.
    moments: [[f64; 3]; 2],
    /// The velocity histogram folded about 0: bin `k` counts bins `k` and
    /// `velocity_bins - 1 - k` (k = 0 the outermost), per species.
    folded: [Vec<u64>; 2],
    /// Every component sampled, per species (histogrammed or outside).
    components: [u64; 2],
}

impl EquilibriumRun {
    /// Whether the run has the scene's bins.
    pub(super) fn fits(&self, eq: &EquilibriumPart) -> bool {
        self.count
            .iter()
            .chain(&self.energy)
            .all(|v| v.len() == eq.bins)
            && self.folded.iter().all(|v| v.len() == eq.velocity_bins / 2)
    }

    /// The species' mean energies in bin `k`.
    fn energies(&self, k: usize) -> [f64; 2] {
        [
            self.energy[0][k] / self.count[0][k],
            self.energy[1][k] / self.count[1][k],
        ]
    }
}

pub(super) fn run(scene: &Scene, q: &Lengths, path: &[u64]) -> Result<EquilibriumRun> {
    let eq = &scene.equilibrium;
    let cfg = eq.config(&scene.physics);
    let t_wall = 2.0 * eq.energy;
    let mut rng = seeds::rng(scene.seed, path);
    let start = init::place(&cfg, [t_wall; 2], &mut rng)?;
    let mut sim = Edmd::new(cfg.clone(), start.discs, rng);
    let n = cfg.n_total();
    sim.run(
        Stop::Collisions(pair_collisions(q.warmup_collisions_per_disc, n)),
        &mut (),
    )?;
    let dt = eq.sample_interval;
    let mut obs = (
        SnapshotProfile::new(cfg.lz, eq.bins, dt),
        (
            VelocityHistogram::new(t_wall, eq.velocity_range, eq.velocity_bins, dt),
            VelocityMoments::new(dt),
        ),
    );
    sim.run(
        Stop::Collisions(pair_collisions(q.sample_equilibrium_collisions_per_disc, n)),
        &mut obs,
    )?;
    let (profile, (hist, moments)) = obs;
    let nb = eq.velocity_bins;
    let folded = [0, 1].map(|s| {
        (0..nb / 2)
            .map(|k| hist.counts[s][k] + hist.counts[s][nb - 1 - k])
            .collect()
    });
    let components = [0, 1].map(|s| hist.counts[s].iter().sum::<u64>() + hist.outside[s]);
    Ok(EquilibriumRun {
        count: profile.sums.count,
        energy: profile.sums.energy,
        moments: moments.sums,
        folded,
        components,
    })
}

/// The profiles' and the velocities' statistics, and panel (d).
pub(super) fn statistics(
    scene: &Scene,
    runs: &[&EquilibriumRun],
    replicas: usize,
    stats: &mut Vec<Statistic>,
) -> Panel {
    let [gamma, density] = profiles(&scene.equilibrium, runs, replicas, stats);
    velocities(scene, runs, replicas, stats);
    profile_panel(&scene.equilibrium, gamma, density)
}

/// Per bin, `gamma(z) = (E_a/N_a)/(E_b/N_b)` and `n_a/n_b` as ratios of
/// pooled replica means and their chi-squared against 1, then the bulk
/// values; the points of both profiles.
fn profiles(
    eq: &EquilibriumPart,
    runs: &[&EquilibriumRun],
    replicas: usize,
    stats: &mut Vec<Statistic>,
) -> [Vec<Point>; 2] {
    let mut gamma_points = Vec::new();
    let mut density_points = Vec::new();
    let (mut z_gamma, mut z_density) = (Vec::new(), Vec::new());
    for k in 0..eq.bins {
        let g = RatioOfReplicaMeans::of(runs.iter().map(|r| {
            let [a, b] = r.energies(k);
            (a, b)
        }));
        let d = RatioOfReplicaMeans::of(runs.iter().map(|r| (r.count[0][k], r.count[1][k])));
        z_gamma.push(score(g, 1.0, replicas));
        z_density.push(score(d, 1.0, replicas));
        stats.push(Statistic::new(format!("equilibrium.gamma_z.bin_{k}"), g));
        stats.push(Statistic::new(
            format!("equilibrium.density_ratio_z.bin_{k}"),
            d,
        ));
        gamma_points.push(point(eq.bin_centre(k), g));
        density_points.push(point(eq.bin_centre(k), d));
    }
    bulk(eq, runs, stats);
    stats.push(Statistic::new(
        "equilibrium.gamma_z.chi2_per_dof",
        chi2_per_dof(&z_gamma, z_gamma.len()),
    ));
    stats.push(Statistic::new(
        "equilibrium.density_ratio_z.chi2_per_dof",
        chi2_per_dof(&z_density, z_density.len()),
    ));
    [gamma_points, density_points]
}

/// The bulk values: the mean over the central half's bins of each
/// replica's local ratios, each bin weighted equally (CONVENTIONS.md).
fn bulk(eq: &EquilibriumPart, runs: &[&EquilibriumRun], stats: &mut Vec<Statistic>) {
    let lz = eq.system.lz;
    let central: Vec<usize> = (0..eq.bins)
        .filter(|&k| (0.25 * lz..=0.75 * lz).contains(&eq.bin_centre(k)))
        .collect();
    let bulk = |num: &dyn Fn(&EquilibriumRun, usize) -> f64| {
        let mut m = MeanOfReplicas::new();
        for r in runs {
            m.push(central.iter().map(|&k| num(r, k)).sum::<f64>() / central.len() as f64);
        }
        m.estimate()
    };
    stats.push(
        Statistic::new(
            "equilibrium.bulk_gamma",
            bulk(&|r, k| {
                let [a, b] = r.energies(k);
                a / b
            }),
        )
        .headline(),
    );
    stats.push(Statistic::new(
        "equilibrium.bulk_density_ratio",
        bulk(&|r, k| r.count[0][k] / r.count[1][k]),
    ));
}

/// Maxwellian moments, `m <v_c^2>/T = 1` and `<v_c^4>/(3 <v_c^2>^2) = 1`,
/// and the histogram's shape, per species.
fn velocities(
    scene: &Scene,
    runs: &[&EquilibriumRun],
    replicas: usize,
    stats: &mut Vec<Statistic>,
) {
    let eq = &scene.equilibrium;
    let t_wall = 2.0 * eq.energy;
    let mass = scene.mass();
    let nb = eq.velocity_bins;
    for (s, name) in SPECIES.iter().enumerate() {
        let (mut temp, mut kurt) = (MeanOfReplicas::new(), MeanOfReplicas::new());
        for r in runs {
            let [n, v2, v4] = r.moments[s];
            let m2 = v2 / n;
            temp.push(mass[s] * m2 / t_wall);
            kurt.push(v4 / n / (3.0 * m2 * m2));
        }
        stats.push(Statistic::new(
            format!("equilibrium.temperature_over_wall.{name}"),
            temp.estimate(),
        ));
        stats.push(Statistic::new(
            format!("equilibrium.kurtosis_over_gaussian.{name}"),
            kurt.estimate(),
        ));
        // Fitting the width takes one degree of freedom.
        let scores = shape_scores(eq, mass[s], s, runs, replicas);
        stats.push(Statistic::new(
            format!("equilibrium.velocity_shape.chi2_per_dof.{name}"),
            chi2_per_dof(&scores, nb / 2 - 1),
        ));
    }
    stats.push(Statistic::new(
        "equilibrium.velocity_shape.dof",
        Estimate::exact((nb / 2 - 1) as f64),
    ));
}

/// The scores of species `s`'s folded histogram against the bin
/// probabilities of the Gaussian with the replica's own second moment.
/// Folding cancels the shift of a replica's histogram by its slowly
/// relaxing x momentum (odd in v); the replica's own width removes the
/// fluctuation of the gas's energy, which the walls exchange slowly and
/// which moves every bin of a replica together (the width is
/// `temperature_over_wall`'s to test). Both would correlate the bins'
/// scores and inflate their chi-squared.
fn shape_scores(
    eq: &EquilibriumPart,
    mass: f64,
    s: usize,
    runs: &[&EquilibriumRun],
    replicas: usize,
) -> Vec<f64> {
    let t_wall = 2.0 * eq.energy;
    let normal = Normal::standard();
    let nb = eq.velocity_bins;
    let edge = |k: usize| -eq.velocity_range + 2.0 * eq.velocity_range * k as f64 / nb as f64;
    (0..nb / 2)
        .map(|k| {
            let mut residual = MeanOfReplicas::new();
            for r in runs {
                let [n, v2, _] = r.moments[s];
                let width = (mass * v2 / n / t_wall).sqrt();
                let cdf = |k: usize| normal.cdf(edge(k) / width);
                let expected = 2.0 * (cdf(k + 1) - cdf(k));
                residual.push(r.folded[s][k] as f64 / r.components[s] as f64 - expected);
            }
            score(residual.estimate(), 0.0, replicas)
        })
        .collect()
}

/// Panel (d): `gamma(z)` and `n_a(z)/n_b(z)` against 1.
fn profile_panel(eq: &EquilibriumPart, gamma: Vec<Point>, density: Vec<Point>) -> Panel {
    let lz = eq.system.lz;
    panel(
        "d",
        format!(
            "(d) η = 1, flux-weighted walls, E_a = E_b, {} x {}",
            eq.system.lx, lz
        ),
        ["z / d", "ratio"],
        [(0.0, lz), (0.94, 1.06)],
        vec![
            series(
                "equilibrium",
                "equilibrium: 1",
                5,
                Mark::Solid,
                level(1.0, 0.0, lz),
            ),
            series("gamma_z", "γ(z) = T_a/T_b", 0, Mark::Circle, gamma),
            series("density_ratio_z", "n_a(z)/n_b(z)", 1, Mark::Square, density),
        ],
    )
}
