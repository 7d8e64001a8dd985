//! Reference reproduction of Wang & Menon, "Heating mechanism affects
//! equipartition in a binary granular system" (arXiv:0710.3758).
//!
//! Layers, from the bottom: [`models`] (the physics, no I/O), [`stats`]
//! (estimates with standard errors), [`scene`] (validated scene files),
//! [`targets`] (one file a figure, registered in [`registry`]), [`output`]
//! (summaries and figure data), [`render`] (plots), [`golden`] and
//! [`report`] (snapshot comparison and the literate report); [`partial`]
//! (sharded replicas and their merging) and [`cache`] (skipping up-to-date
//! targets), both keyed with [`fingerprint`].

pub mod bench;
pub mod cache;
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
pub mod stats;
pub mod targets;
