//! Disc state with lazy updates: a disc's position is stored at its own
//! local time and advanced only when an event involves it.

use super::clock::{Epoch, LocalTime};

/// One disc. Aligned to a cache line (it is 56 bytes): an event touches
/// one line of its disc, not two, which matters once the discs outgrow the
/// caches (ENGINEERING.md, "Engine speed").
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(align(64))]
pub struct Disc {
    /// Position `(x, z)` at local time `t`.
    pub r: [f64; 2],
    /// Velocity `(v_x, v_z)`.
    pub v: [f64; 2],
    /// Local time of `r`.
    pub t: LocalTime,
    /// Species: 0 = a, 1 = b.
    pub species: u8,
    /// Velocity-change counter: events predicted with an older value are stale.
    pub epoch: Epoch,
    /// Collisions since the last wall hit (CONVENTIONS.md, "Collision count q").
    pub q: u32,
    /// The wall last touched: 0 (z = 0), 1 (z = Lz), or -1 for none yet.
    pub last_wall: i8,
    /// Time of the disc's last disc-disc collision (for the TC guard and
    /// collapse detection).
    pub t_last_collision: LocalTime,
    /// Consecutive collisions closer in time than the collapse threshold.
    pub rapid_collisions: u32,
}

impl Disc {
    /// A disc at local time 0.
    pub fn new(r: [f64; 2], v: [f64; 2], species: u8) -> Self {
        Self {
            r,
            v,
            t: LocalTime::ZERO,
            species,
            epoch: Epoch::default(),
            q: 0,
            last_wall: -1,
            t_last_collision: LocalTime::NEG_INFINITY,
            rapid_collisions: 0,
        }
    }

    /// Position at time `t` (free flight from the local time).
    #[inline]
    pub(crate) fn position_at(&self, t: LocalTime) -> [f64; 2] {
        let dt = t.since(self.t);
        [self.r[0] + self.v[0] * dt, self.r[1] + self.v[1] * dt]
    }

    /// Moves the disc to time `t`.
    #[inline]
    pub(crate) fn advance(&mut self, t: LocalTime) {
        self.r = self.position_at(t);
        self.t = t;
    }

    /// `|v|^2`.
    #[inline]
    pub fn speed2(&self) -> f64 {
        self.v[0] * self.v[0] + self.v[1] * self.v[1]
    }
}
