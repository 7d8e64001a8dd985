//! Part 5, the homogeneous cooling state of the mixture. In a periodic box
//! below the size at which the shear mode grows, `gamma` settles at the
//! root of `zeta_a = zeta_b` (Garzó-Dufty, Maxwellian approximation,
//! computed by `models::kinetic_theory`), and at part 6's DSMC value. The
//! box is the Haff box and `eta = 0.98`: a cooling gas shears once the box
//! is wider than `2 pi / k_c`, `k_c = n d sqrt(pi chi (1 - eta^2))` (shear
//! viscosity of dilute discs against half the cooling rate), about 55 mean
//! free paths at `eta = 0.98` and 30 at the paper's 0.93, where the same
//! box would shear and the flow energy, mostly the heavy discs', would
//! lower `gamma`.

use super::periodic_box::{PeriodicBox, periodic_start};
use super::plot::{level, panel, point, series};
use super::{Scene, dsmc, pair_collisions, relative};
use crate::models::edmd::Edmd;
use crate::models::edmd::engine::Stop;
use crate::output::{Legend, Mark, Panel, Point, Statistic};
use crate::scene::keys::validation as keys;
use crate::scene::{FieldError, check};
use crate::seeds;
use crate::stats::{Estimate, RatioOfReplicaMeans};
use anyhow::Result;
use serde::{Deserialize, Serialize};

/// The mixture at `eta` from `T_a = T_b = 1`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct CoolingPart {
    #[serde(rename = "box")]
    pub(super) periodic: PeriodicBox,
    pub(super) eta: f64,
    /// Snapshots of the species energies per collision per disc.
    pub(super) snapshots_per_collision: usize,
    /// The window `[start, end]` of the gamma estimate, in collisions per
    /// disc; the run ends at `end`.
    pub(super) window: [usize; 2],
}

impl CoolingPart {
    pub(super) fn validate(&self) -> Result<(), FieldError> {
        self.periodic.validate("cooling.box")?;
        keys::SNAPSHOTS_PER_COLLISION.check(self.snapshots_per_collision)?;
        check(
            "cooling.box.discs",
            self.periodic.discs,
            self.periodic
                .discs
                .is_multiple_of(2 * self.snapshots_per_collision),
            "multiples of 2 snapshots_per_collision (whole pair collisions a snapshot)",
        )?;
        check(
            "cooling.window",
            format!("{:?}", self.window),
            self.window[0] < self.window[1],
            "[start, end] with start < end",
        )?;
        keys::ETA.check_at("cooling.eta", self.eta)
    }

    /// Collisions of one run.
    pub(super) fn work(&self) -> u64 {
        pair_collisions(self.window[1] as u64, self.periodic.discs)
    }
}

/// The species' mean energies at `k / snapshots_per_collision` collisions
/// per disc, k = 0..=end * snapshots_per_collision.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct CoolingRun {
    energy: Vec<[f64; 2]>,
}

impl CoolingRun {
    /// Whether the run has the scene's snapshots.
    pub(super) fn fits(&self, c: &CoolingPart) -> bool {
        self.energy.len() == c.window[1] * c.snapshots_per_collision + 1
    }
}

/// The species' mean kinetic energies now.
fn species_energies(sim: &Edmd) -> [f64; 2] {
    let mut e = [0.0; 2];
    let mut n = [0.0; 2];
    for (i, d) in sim.discs().iter().enumerate() {
        e[d.species as usize] += sim.kinetic(i);
        n[d.species as usize] += 1.0;
    }
    [e[0] / n[0], e[1] / n[1]]
}

pub(super) fn run(scene: &Scene, path: &[u64]) -> Result<CoolingRun> {
    let c = &scene.cooling;
    let cfg = c.periodic.config(scene.mass(), c.eta);
    let mut sim = periodic_start(&cfg, 1.0, seeds::rng(scene.seed, path))?;
    // Validated: a whole number of pair collisions a snapshot.
    let chunk = (c.periodic.discs / (2 * c.snapshots_per_collision)) as u64;
    let snapshots = c.window[1] * c.snapshots_per_collision;
    let mut energy = Vec::with_capacity(snapshots + 1);
    energy.push(species_energies(&sim));
    for _ in 0..snapshots {
        sim.run(Stop::Collisions(chunk), &mut ())?;
        energy.push(species_energies(&sim));
    }
    Ok(CoolingRun { energy })
}

/// The event-driven gamma against Garzó-Dufty and against DSMC (whose
/// statistics come between), and panels (b) and (c). `runs` is
/// `[replica][run]`, `dsmc_sums` as [`dsmc::statistics`] takes it.
pub(super) fn statistics(
    scene: &Scene,
    runs: &[Vec<&CoolingRun>],
    dsmc_sums: &[Vec<[f64; 2]>],
    stats: &mut Vec<Statistic>,
) -> Result<[Panel; 2]> {
    let c = &scene.cooling;
    let theory = scene.garzo_dufty(c.eta)?;
    let gamma = window_gamma(c, runs);
    stats.push(Statistic::new(
        "cooling.gamma_garzo_dufty",
        Estimate::exact(theory),
    ));
    stats.push(Statistic::new(
        "cooling.box_mean_free_paths",
        Estimate::exact(c.periodic.mean_free_paths()),
    ));
    stats.push(Statistic::new("cooling.gamma", gamma));
    stats.push(Statistic::new("cooling.gamma_ratio", relative(gamma, theory)).headline());
    let (dsmc_points, oracle) = dsmc::statistics(scene, dsmc_sums, stats)?;
    stats.push(Statistic::new("cooling.gamma_minus_dsmc", gamma.minus(oracle)).headline());
    Ok([
        time_panel(scene, runs, theory, gamma, oracle),
        eta_panel(scene, gamma, dsmc_points)?,
    ])
}

/// gamma over the window: each snapshot's energies normalised by their
/// sum, so that every snapshot weighs the same while the gas cools, pooled
/// over the window and the replica's runs, then over replicas.
fn window_gamma(c: &CoolingPart, runs: &[Vec<&CoolingRun>]) -> Estimate {
    let spc = c.snapshots_per_collision;
    let window = c.window[0] * spc..=c.window[1] * spc;
    RatioOfReplicaMeans::gamma(runs.iter().map(|replica| {
        let mut s = [0.0; 2];
        for run in replica {
            for e in &run.energy[window.clone()] {
                let total = e[0] + e[1];
                s[0] += e[0] / total;
                s[1] += e[1] / total;
            }
        }
        s
    }))
}

/// gamma(tau) at every whole collision per disc, pooled over runs.
fn gamma_by_collision(c: &CoolingPart, runs: &[Vec<&CoolingRun>]) -> Vec<Point> {
    let spc = c.snapshots_per_collision;
    (0..=c.window[1])
        .map(|tau| {
            let g = RatioOfReplicaMeans::gamma(runs.iter().map(|replica| {
                replica.iter().fold([0.0; 2], |s, run| {
                    let e = run.energy[tau * spc];
                    [s[0] + e[0], s[1] + e[1]]
                })
            }));
            point(tau as f64, g)
        })
        .collect()
}

/// Panel (b): gamma against time with the window's estimates.
fn time_panel(
    scene: &Scene,
    runs: &[Vec<&CoolingRun>],
    theory: f64,
    gamma: Estimate,
    oracle: Estimate,
) -> Panel {
    let c = &scene.cooling;
    let end = c.window[1] as f64;
    let [d0, d1] = scene.dsmc.window;
    let low = (theory - 0.02).min(gamma.value - 0.02);
    panel(
        "b",
        format!(
            "(b) cooling state, η = {}, m_b/m_a = {}, {} discs, L = {:.0} λ",
            c.eta,
            scene.physics.mass_b / scene.physics.mass_a,
            c.periodic.discs,
            c.periodic.mean_free_paths()
        ),
        ["collisions per disc", "γ = T_a / T_b"],
        [(0.0, end), (low, 1.0 + 0.5 * (1.0 - low))],
        vec![
            series(
                "garzo_dufty",
                format!("Garzó-Dufty (Maxwellian) {theory:.4}"),
                5,
                Mark::Solid,
                level(theory, 0.0, end),
            ),
            series(
                "dsmc_window",
                format!(
                    "DSMC, {} particles, {d0}-{d1}: {:.4} ± {:.4}",
                    2 * scene.dsmc.n_per_species,
                    oracle.value,
                    oracle.stderr
                ),
                2,
                Mark::Dashed,
                level(oracle.value, d0 as f64, end),
            ),
            series(
                "edmd_window",
                format!(
                    "event-driven, {}-{}: {:.4} ± {:.4}",
                    c.window[0], c.window[1], gamma.value, gamma.stderr
                ),
                0,
                Mark::Dotted,
                level(gamma.value, c.window[0] as f64, end),
            ),
            series(
                "gamma_edmd",
                "event-driven γ",
                0,
                Mark::Circle,
                gamma_by_collision(c, runs),
            ),
        ],
    )
}

/// Panel (c): gamma against eta, the theory's curve, DSMC and event-driven
/// points.
fn eta_panel(scene: &Scene, gamma: Estimate, dsmc_points: Vec<Point>) -> Result<Panel> {
    let c = &scene.cooling;
    let lowest = scene.dsmc.eta.iter().copied().fold(c.eta, f64::min);
    let eta0 = (lowest - 0.03).max(0.5);
    let curve = (0..=60)
        .map(|k| {
            let eta = eta0 + (1.0 - eta0) * k as f64 / 60.0;
            Ok(Point {
                x: eta,
                y: scene.garzo_dufty(eta)?,
                y_err: 0.0,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let bottom = curve[0]
        .y
        .min(dsmc_points.iter().map(|p| p.y).fold(1.0, f64::min))
        - 0.02;
    Ok(Panel {
        legend: Legend::LowerMiddle,
        ..panel(
            "c",
            format!(
                "(c) cooling-state γ against η, m_b/m_a = {}",
                scene.physics.mass_b / scene.physics.mass_a
            ),
            ["η", "γ = T_a / T_b"],
            [(eta0, 1.0), (bottom, 1.01)],
            vec![
                series(
                    "garzo_dufty_curve",
                    "Garzó-Dufty (Maxwellian)",
                    5,
                    Mark::Solid,
                    curve,
                ),
                series(
                    "dsmc",
                    "DSMC (model 2, |g| pairs, no heating)",
                    2,
                    Mark::Square,
                    dsmc_points,
                ),
                series(
                    "edmd",
                    "event-driven",
                    0,
                    Mark::Circle,
                    vec![point(c.eta, gamma)],
                ),
            ],
        )
    })
}
