//! Observers: what the engine reports to, on events and at sampling times.
//! The scene chooses which run; an observer not asked for costs nothing,
//! since the engine is generic over them and `()` observes nothing.

use super::engine::Edmd;

pub mod collision_count;
pub mod profile;
pub mod q_stats;
pub mod species_energy;
pub mod time_average_profile;
pub mod velocity_histogram;

pub use collision_count::CollisionCount;
pub use profile::{Profile, ProfileSums, Sampling};
pub use q_stats::QStats;
pub use species_energy::SpeciesEnergy;
pub use time_average_profile::TimeAverageProfile;
pub use velocity_histogram::VelocityHistogram;

/// A disc-disc collision, as reported to observers.
#[derive(Clone, Copy, Debug)]
pub struct PairCollision {
    /// The discs.
    pub i: usize,
    /// The discs.
    pub j: usize,
    /// Their species.
    pub species: [u8; 2],
    /// Kinetic energy lost.
    pub loss: f64,
}

/// A wall hit, as reported to observers.
#[derive(Clone, Copy, Debug)]
pub struct WallHit {
    /// The disc.
    pub i: usize,
    /// The wall: 0 (z = 0) or 1 (z = Lz).
    pub wall: u8,
    /// Kinetic energy the wall put in (negative if it took some).
    pub gain: f64,
    /// The disc's collision count q just before the hit.
    pub q_before: u32,
    /// The wall the disc had last touched before this hit (-1: none yet).
    pub previous_wall: i8,
}

/// Receives the engine's events and samples.
pub trait Observer {
    /// Time between samples (snapshots at fixed intervals), if it samples.
    fn sample_interval(&self) -> Option<f64> {
        None
    }
    /// Called just before disc `i`'s velocity changes (for each disc of a
    /// collision, and at a wall hit before the disc is pinned to the
    /// contact line), with the disc advanced to the event and still moving
    /// as before: the end of its straight flight.
    #[inline(always)]
    fn before_velocity_change(&mut self, _sim: &Edmd, _i: usize) {}
    /// Called after every disc-disc collision.
    #[inline(always)]
    fn pair_collision(&mut self, _c: &PairCollision) {}
    /// Called after every wall hit, once the disc has its new velocity.
    #[inline(always)]
    fn wall_hit(&mut self, _sim: &Edmd, _w: &WallHit) {}
    /// Called at each sampling time with every disc advanced to it.
    fn sample(&mut self, _sim: &Edmd) {}
    /// Called when a run stops normally (at its end time, or at the
    /// collision that completes its count).
    fn run_end(&mut self, _sim: &Edmd) {}
}

impl Observer for () {}

/// Two observers as one. Both sample at the smaller of their intervals.
impl<A: Observer, B: Observer> Observer for (A, B) {
    fn sample_interval(&self) -> Option<f64> {
        match (self.0.sample_interval(), self.1.sample_interval()) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }
    #[inline(always)]
    fn before_velocity_change(&mut self, sim: &Edmd, i: usize) {
        self.0.before_velocity_change(sim, i);
        self.1.before_velocity_change(sim, i);
    }
    #[inline(always)]
    fn pair_collision(&mut self, c: &PairCollision) {
        self.0.pair_collision(c);
        self.1.pair_collision(c);
    }
    #[inline(always)]
    fn wall_hit(&mut self, sim: &Edmd, w: &WallHit) {
        self.0.wall_hit(sim, w);
        self.1.wall_hit(sim, w);
    }
    fn sample(&mut self, sim: &Edmd) {
        self.0.sample(sim);
        self.1.sample(sim);
    }
    fn run_end(&mut self, sim: &Edmd) {
        self.0.run_end(sim);
        self.1.run_end(sim);
    }
}

/// Energy put in by the walls and lost in collisions (PHYSICS.md,
/// "energy balance").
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
    fn wall_hit(&mut self, _sim: &Edmd, w: &WallHit) {
        self.wall_input += w.gain;
    }
}
