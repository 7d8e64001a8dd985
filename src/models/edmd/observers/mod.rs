//! Observers: what the engine reports to, on events and at sampling times.
//! The scene chooses which run; an observer not asked for costs nothing,
//! since the engine is generic over them and `()` observes nothing. Each
//! sees the engine only through [`View`](super::observer::View).

pub mod collision_count;
pub mod energy_ledger;
pub mod profile;
pub mod q_stats;
pub mod recollisions;
pub mod species_energy;
pub mod time_average_profile;
pub mod transverse_structure;
pub mod velocity_histogram;
pub mod velocity_moments;
pub mod wall_emissions;

pub use collision_count::CollisionCount;
pub use energy_ledger::EnergyLedger;
pub use profile::{ProfileSums, SnapshotProfile};
pub use q_stats::QStats;
pub use recollisions::Recollisions;
pub use species_energy::SpeciesEnergy;
pub use time_average_profile::TimeAverageProfile;
pub use transverse_structure::TransverseStructure;
pub use velocity_histogram::VelocityHistogram;
pub use velocity_moments::VelocityMoments;
pub use wall_emissions::WallEmissions;
