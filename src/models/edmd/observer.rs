//! The observer interface: the event records the engine reports, the
//! read-only [`View`] of the system an observer is shown, and the
//! [`Observer`] trait. Observers see events; they never drive the engine.
//!
//! Invariant: a [`View`] is taken at one instant of simulated time. Every
//! disc it shows is at its own local time; `View::position` advances it to
//! the view's instant. At a sample every disc has been synchronised; at
//! `before_velocity_change(i)` disc `i` is at the event.

use super::clock::{LocalTime, SimTime};
use super::config::Config;
use super::state::Disc;
use super::thermal_wall::WallSide;

/// The system as an observer sees it: read-only, at one instant.
#[derive(Clone, Copy, Debug)]
pub struct View<'a> {
    cfg: &'a Config,
    discs: &'a [Disc],
    /// The instant, counted from the engine's last rebase.
    local_time: LocalTime,
    /// Absolute time of that rebase.
    origin: SimTime,
}

impl<'a> View<'a> {
    /// A view of `discs` at local time `local_time` after a rebase at `origin`.
    pub fn new(cfg: &'a Config, discs: &'a [Disc], local_time: LocalTime, origin: SimTime) -> Self {
        Self {
            cfg,
            discs,
            local_time,
            origin,
        }
    }

    /// The configuration.
    #[inline]
    pub fn config(&self) -> &'a Config {
        self.cfg
    }

    /// The discs, each at its own local time (see `View::position`).
    #[inline]
    pub fn discs(&self) -> &'a [Disc] {
        self.discs
    }

    /// Absolute simulated time.
    #[inline]
    pub fn time(&self) -> f64 {
        self.origin.at(self.local_time).get()
    }

    /// Position of disc `i` now, wrapped into the box in x.
    #[inline]
    pub(crate) fn position(&self, i: usize) -> [f64; 2] {
        let r = self.discs[i].position_at(self.local_time);
        [r[0].rem_euclid(self.cfg.lx), r[1]]
    }

    /// Kinetic energy of disc `i`.
    #[inline]
    pub fn kinetic(&self, i: usize) -> f64 {
        0.5 * self.cfg.mass[self.discs[i].species as usize] * self.discs[i].speed2()
    }
}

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
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallHit {
    /// The disc.
    pub i: usize,
    /// The wall.
    pub wall: WallSide,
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
    fn before_velocity_change(&mut self, _sim: &View<'_>, _i: usize) {}
    /// Called after every disc-disc collision.
    #[inline(always)]
    fn pair_collision(&mut self, _c: &PairCollision) {}
    /// Called after every wall hit, once the disc has its new velocity.
    #[inline(always)]
    fn wall_hit(&mut self, _sim: &View<'_>, _w: &WallHit) {}
    /// Called at each sampling time with every disc advanced to it.
    fn sample(&mut self, _sim: &View<'_>) {}
    /// Called when a run stops normally (at its end time, or at the
    /// collision that completes its count).
    fn run_end(&mut self, _sim: &View<'_>) {}
}

impl Observer for () {}

/// An observer borrowed for a run, so that one can be composed with others
/// and read afterwards.
impl<T: Observer> Observer for &mut T {
    fn sample_interval(&self) -> Option<f64> {
        (**self).sample_interval()
    }
    #[inline(always)]
    fn before_velocity_change(&mut self, sim: &View<'_>, i: usize) {
        (**self).before_velocity_change(sim, i);
    }
    #[inline(always)]
    fn pair_collision(&mut self, c: &PairCollision) {
        (**self).pair_collision(c);
    }
    #[inline(always)]
    fn wall_hit(&mut self, sim: &View<'_>, w: &WallHit) {
        (**self).wall_hit(sim, w);
    }
    fn sample(&mut self, sim: &View<'_>) {
        (**self).sample(sim);
    }
    fn run_end(&mut self, sim: &View<'_>) {
        (**self).run_end(sim);
    }
}

/// Two observers as one. Both sample at the smaller of their intervals.
impl<A: Observer, B: Observer> Observer for (A, B) {
    fn sample_interval(&self) -> Option<f64> {
        match (self.0.sample_interval(), self.1.sample_interval()) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }
    #[inline(always)]
    fn before_velocity_change(&mut self, sim: &View<'_>, i: usize) {
        self.0.before_velocity_change(sim, i);
        self.1.before_velocity_change(sim, i);
    }
    #[inline(always)]
    fn pair_collision(&mut self, c: &PairCollision) {
        self.0.pair_collision(c);
        self.1.pair_collision(c);
    }
    #[inline(always)]
    fn wall_hit(&mut self, sim: &View<'_>, w: &WallHit) {
        self.0.wall_hit(sim, w);
        self.1.wall_hit(sim, w);
    }
    fn sample(&mut self, sim: &View<'_>) {
        self.0.sample(sim);
        self.1.sample(sim);
    }
    fn run_end(&mut self, sim: &View<'_>) {
        self.0.run_end(sim);
        self.1.run_end(sim);
    }
}
