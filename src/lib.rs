//! Reference reproduction of Wang & Menon, "Heating mechanism affects
//! equipartition in a binary granular system" (arXiv:0710.3758).
//!
//! Benchmarks: [`mod@bench`] (engine speed) and [`accuracy`] (run time against
//! standard error).
//!
//! Layers, from the bottom: [`models`] (the physics, no I/O), [`stats`]
//! (estimates with standard errors), [`scene`] (validated scene files),
//! [`targets`] (one file a figure, registered in [`registry`]), [`output`]
//! (summaries and figure data), [`render`] (plots), [`golden`] and
//! [`report`] (snapshot comparison and the literate report); [`partial`]
//! (sharded replicas and their merging) and [`cache`] (skipping up-to-date
//! targets), both keyed with [`fingerprint`]; [`slurm`] (batch scripts
//! for sharded runs on a cluster). Beside them: [`stress`] (every model at
//! the edges of its parameters) and [`dense_lu`] (the dense solve the
//! stress suite checks model 3's closed form against).

pub mod accuracy;
pub mod bench;
pub mod cache;
pub mod dense_lu;
pub mod fingerprint;
pub mod golden;
pub mod models;
pub mod output;
pub mod partial;
pub mod registry;
pub mod render;
pub mod report;
pub mod sampling_bench;
pub mod scene;
pub mod seeds;
pub mod slurm;
pub mod stats;
pub mod stress;
pub mod targets;
