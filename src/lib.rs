//! Reference reproduction of Wang & Menon, "Heating mechanism affects
//! equipartition in a binary granular system" (arXiv:0710.3758).
//!
//! Layers, from the bottom: [`models`] (the physics, no I/O), [`stats`]
//! (estimates with standard errors), [`scene`] (validated scene files),
//! [`targets`] (one file a figure, registered in [`registry`]), [`output`]
//! (summaries and figure data), [`render`] (plots), [`golden`] and
//! [`report`] (snapshot comparison and the literate report). Beside them:
//! [`mod@bench`] and [`stress`] (engine throughput, and every model at the
//! edges of its parameters), [`dense_lu`] (the dense solve the stress suite
//! checks model 3's closed form against).

pub mod bench;
pub mod dense_lu;
pub mod golden;
pub mod models;
pub mod output;
pub mod registry;
pub mod render;
pub mod report;
pub mod scene;
pub mod seeds;
pub mod stats;
pub mod stress;
pub mod targets;
