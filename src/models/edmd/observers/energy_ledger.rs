//! The energy ledger of a run (CONVENTIONS.md, "Independent checks").

use crate::models::edmd::observer::{Observer, PairCollision, View, WallHit};

/// Energy put in by the walls and lost in collisions (CONVENTIONS.md,
/// "Independent checks").
#[derive(Clone, Copy, Debug, Default)]
pub struct EnergyLedger {
    /// Total energy the walls put in.
    pub wall_input: f64,
    /// Total energy lost in collisions.
    pub collision_loss: f64,
}

impl Observer for EnergyLedger {
    #[inline(always)]
    fn pair_collision(&mut self, c: &PairCollision) {
        self.collision_loss += c.loss;
    }
    #[inline(always)]
    fn wall_hit(&mut self, _sim: &View<'_>, w: &WallHit) {
        self.wall_input += w.gain;
    }
}
