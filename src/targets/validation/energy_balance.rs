//! Part 2, energy balance. At the paper's point, once the total energy has
//! settled, the walls put in what the collisions dissipate:
//! `(P_wall - P_loss)/P_loss = 0`, for each wall form.

use super::{Lengths, Scene, pair_collisions};
use crate::models::edmd::WallKind;
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::EnergyLedger;
use crate::output::Statistic;
use crate::scene::event_driven::{System, warmed_up};
use crate::scene::keys::validation as keys;
use crate::scene::{FieldError, Physics};
use crate::seeds;
use crate::stats::MeanOfReplicas;
use anyhow::Result;
use serde::{Deserialize, Serialize};

/// The box and the wall forms, at `physics`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct BalancePart {
    system: System,
    pub(super) walls: Vec<WallKind>,
}

impl BalancePart {
    pub(super) fn validate(&self, physics: &Physics) -> Result<(), FieldError> {
        self.system.validate_at("energy_balance.system", physics)?;
        keys::BALANCE_WALLS.require("energy_balance.walls", "[]", !self.walls.is_empty())
    }

    /// Collisions of one run.
    pub(super) fn work(&self, q: &Lengths) -> u64 {
        pair_collisions(
            q.warmup_balance_collisions_per_disc + q.sample_balance_collisions_per_disc,
            self.system.n_total() as usize,
        )
    }
}

/// One run's sums.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct BalanceRun {
    wall_input: f64,
    collision_loss: f64,
    duration: f64,
}

/// The run with wall form `walls[wall]`.
pub(super) fn run(scene: &Scene, q: &Lengths, wall: usize, path: &[u64]) -> Result<BalanceRun> {
    let b = &scene.energy_balance;
    let cfg = b.system.config(
        &scene.physics,
        b.walls[wall],
        scene.physics.energy_ratios[0],
    );
    let n = cfg.n_total();
    let warm = pair_collisions(q.warmup_balance_collisions_per_disc, n);
    let mut sim = warmed_up(&cfg, seeds::rng(scene.seed, path), warm)?;
    let t0 = sim.time();
    let mut ledger = EnergyLedger::default();
    sim.run(
        Stop::Collisions(pair_collisions(q.sample_balance_collisions_per_disc, n)),
        &mut ledger,
    )?;
    Ok(BalanceRun {
        wall_input: ledger.wall_input,
        collision_loss: ledger.collision_loss,
        duration: sim.time() - t0,
    })
}

/// The powers and their relative difference, per wall form (`runs` is
/// `[wall][replica]`).
pub(super) fn statistics(scene: &Scene, runs: &[Vec<&BalanceRun>], stats: &mut Vec<Statistic>) {
    for (w, wall) in scene.energy_balance.walls.iter().enumerate() {
        let tag = format!("energy_balance.{}", wall.name());
        let (mut input, mut loss, mut diff) = (
            MeanOfReplicas::new(),
            MeanOfReplicas::new(),
            MeanOfReplicas::new(),
        );
        for r in &runs[w] {
            input.push(r.wall_input / r.duration);
            loss.push(r.collision_loss / r.duration);
            diff.push((r.wall_input - r.collision_loss) / r.collision_loss);
        }
        stats.push(Statistic::new(
            format!("{tag}.wall_power"),
            input.estimate(),
        ));
        stats.push(Statistic::new(
            format!("{tag}.collision_power"),
            loss.estimate(),
        ));
        stats
            .push(Statistic::new(format!("{tag}.relative_difference"), diff.estimate()).headline());
    }
}
