//! Model 1: event-driven simulation of smooth inelastic hard discs of two
//! species (PHYSICS.md, model 1; Figs. 1-3).
//!
//! Exact event by event, no time step. The parts are kept apart as in DynamO
//! and NaokiHori/Collision: the particle [`state`], event prediction
//! ([`predict`]), the [`event_queue`], the [`cell_list`], the boundaries
//! ([`thermal_wall`]), the initial state ([`init`]), [`invariants`] and
//! [`observers`]; [`engine`] is the scheduler that ties them together.

pub mod cell_list;
pub mod engine;
pub mod event_queue;
pub mod init;
pub mod invariants;
pub mod observers;
pub mod predict;
pub mod state;
pub mod thermal_wall;

pub use engine::{Boundary, Config, Edmd, EngineError, EventCounts};
pub use observers::Observer;
pub use thermal_wall::WallKind;
