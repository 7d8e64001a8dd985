//! Model 1: event-driven simulation of smooth inelastic hard discs of two
//! species (CONVENTIONS.md, "Model 1: event-driven hard discs"; Figs. 1-3).
//!
//! Exact event by event, no time step. The parts are kept apart as in DynamO
//! and NaokiHori/Collision: the particle [`state`], event prediction
//! ([`predict`]), the [`event_queue`], the [`cell_list`], the boundaries
//! ([`thermal_wall`]), the initial state ([`init`]), [`invariants`], the
//! [`observer`] interface and the [`observers`] themselves; [`config`] holds
//! a system's parameters, [`clock`] the engine's three clocks as types that
//! do not mix, [`run_limits`] what a run is told and reports, and [`engine`]
//! is the scheduler that ties them together. Observers see a read-only
//! [`View`] and never drive the engine.

pub mod cell_list;
pub mod clock;
pub mod config;
pub mod engine;
pub mod event_queue;
pub mod init;
pub mod invariants;
pub mod observer;
pub mod observers;
pub mod predict;
pub mod run_limits;
pub mod state;
pub mod thermal_wall;

pub use clock::{Epoch, LocalTime, SimTime};
pub use config::{Boundary, Config};
pub use engine::{Edmd, EngineError, EventCounts};
pub use observer::{Observer, View};
pub use thermal_wall::{WallKind, WallSide};
