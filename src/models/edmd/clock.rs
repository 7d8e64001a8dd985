//! The engine's three clocks, as types that do not mix: absolute simulated
//! time ([`SimTime`]), time since the last rebase ([`LocalTime`]: the
//! engine's now, every disc's local time, every predicted event) and a
//! disc's count of velocity changes ([`Epoch`], which dates predictions).
//! A difference of two local times is a plain `f64` duration; a local time
//! becomes absolute only through the rebase it counts from
//! ([`SimTime::at`]). Every operation is the one `f64` (or `u32`) operation
//! it wraps, in the same order, so the numbers are those of bare floats.

/// Absolute simulated time, from the start of the engine.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(transparent)]
pub struct SimTime(f64);

impl SimTime {
    /// The start.
    pub const ZERO: Self = Self(0.0);

    /// The absolute time of local time `t` counted from a rebase at `self`.
    #[inline(always)]
    #[must_use]
    pub fn at(self, t: LocalTime) -> Self {
        Self(self.0 + t.0)
    }

    /// The time as a number.
    #[inline(always)]
    pub fn get(self) -> f64 {
        self.0
    }
}

/// Time since the engine's last rebase. Kept small by the rebase, so that
/// it keeps its precision however long the run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(transparent)]
pub struct LocalTime(f64);

impl LocalTime {
    /// The instant of the rebase.
    pub const ZERO: Self = Self(0.0);
    /// Never: the time of an empty event slot.
    pub const INFINITY: Self = Self(f64::INFINITY);
    /// Before anything: the last collision of a disc that had none.
    pub const NEG_INFINITY: Self = Self(f64::NEG_INFINITY);

    /// The local time `t` after the rebase.
    #[inline(always)]
    pub const fn new(t: f64) -> Self {
        Self(t)
    }

    /// The time as a number: the time elapsed since the rebase.
    #[inline(always)]
    pub fn get(self) -> f64 {
        self.0
    }

    /// This time plus the duration `dt`.
    #[inline(always)]
    #[must_use]
    pub fn plus(self, dt: f64) -> Self {
        Self(self.0 + dt)
    }

    /// The duration from `earlier` to this time.
    #[inline(always)]
    pub fn since(self, earlier: Self) -> f64 {
        self.0 - earlier.0
    }

    /// This time counted from a new rebase at `origin` instead.
    #[inline(always)]
    #[must_use]
    pub fn rebased(self, origin: Self) -> Self {
        Self(self.0 - origin.0)
    }

    /// The earlier of the two, as `f64::min` (a NaN loses).
    #[inline(always)]
    #[must_use]
    pub fn min(self, other: Self) -> Self {
        Self(self.0.min(other.0))
    }

    /// The later of the two, as `f64::max` (a NaN loses).
    #[inline(always)]
    #[must_use]
    pub fn max(self, other: Self) -> Self {
        Self(self.0.max(other.0))
    }
}

/// The float's own comparisons, written out so that each is the single
/// compare of an `f64` rather than a `partial_cmp` and a match.
impl PartialOrd for LocalTime {
    #[inline(always)]
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        self.0.partial_cmp(&other.0)
    }
    #[inline(always)]
    fn lt(&self, other: &Self) -> bool {
        self.0 < other.0
    }
    #[inline(always)]
    fn le(&self, other: &Self) -> bool {
        self.0 <= other.0
    }
    #[inline(always)]
    fn gt(&self, other: &Self) -> bool {
        self.0 > other.0
    }
    #[inline(always)]
    fn ge(&self, other: &Self) -> bool {
        self.0 >= other.0
    }
}

/// A disc's count of velocity changes. A prediction involving a disc
/// records its epoch; a different one when the event is due means the
/// disc has changed since, and the event is stale.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[repr(transparent)]
pub struct Epoch(u32);

impl Epoch {
    /// The epoch after one more velocity change.
    #[inline(always)]
    #[must_use]
    pub fn next(self) -> Self {
        Self(self.0 + 1)
    }
}
