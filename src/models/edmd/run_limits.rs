//! What a run is told and what it reports: when it stops ([`Stop`]), the
//! counts of the events it processed ([`EventCounts`]) and why it stopped
//! early ([`EngineError`], with the thresholds of an inelastic collapse).

/// Counts of processed (valid) events.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EventCounts {
    /// Disc-disc collisions.
    pub collisions: u64,
    /// Wall hits.
    pub wall_events: u64,
    /// Cell crossings.
    pub cell_events: u64,
    /// Collisions found stale (the partner changed) when due: the disc
    /// predicted again.
    pub stale_events: u64,
}

/// Why a run stopped early.
#[derive(Clone, Debug, PartialEq)]
pub enum EngineError {
    /// Inelastic collapse: a disc suffered many collisions in vanishing time.
    Collapse {
        /// The disc.
        disc: usize,
        /// Absolute time.
        time: f64,
        /// Its consecutive rapid collisions.
        collisions: u32,
    },
    /// No event is left to process (every disc at rest).
    NoEvents,
}

impl std::fmt::Display for EngineError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Collapse {
                disc,
                time,
                collisions,
            } => write!(
                f,
                "inelastic collapse: disc {disc} had {collisions} collisions less than {COLLAPSE_DT:e} apart \
                 at t = {time:.6}; enable the TC guard (scene key `tc`) or raise eta"
            ),
            Self::NoEvents => write!(f, "no event left to process: every disc is at rest"),
        }
    }
}

impl std::error::Error for EngineError {}

/// Collisions of one disc closer in time than this (in units of d / v, with
/// v the initial speed scale) count as rapid.
pub(crate) const COLLAPSE_DT: f64 = 1e-10;
/// This many consecutive rapid collisions of one disc are a collapse.
pub(crate) const COLLAPSE_COUNT: u32 = 10_000;

/// When a run stops.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stop {
    /// After this many more disc-disc collisions.
    Collisions(u64),
    /// After this much more simulated time.
    Time(f64),
}
