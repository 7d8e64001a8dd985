//! Reference reproduction of Wang & Menon, "Heating mechanism affects
//! equipartition in a binary granular system" (arXiv:0710.3758).
//!
//! The code map, with what each module may import and must never know, is
//! `ARCHITECTURE.md`; every definition the code relies on is in
//! `paper/CONVENTIONS.md`. Layers, from the bottom: [`models`] (the
//! physics, no I/O), [`stats`] (estimates with standard errors),
//! [`paper`] (the paper's parameter point), [`scene`] (validated scene
//! files), [`target`] (the figure interface) and [`targets`] (one file a
//! figure, and the table), [`output`] (summaries and figure data),
//! [`render`] (plots), [`check`] (golden snapshots and the report),
//! [`provenance`] (the code version on every output),
//! [`pipeline`] (cache, sharded replicas, SLURM), [`calibration`] (error
//! bars checked across seeds), [`tools`]
//! (benchmarks) and [`stress`] (every model at the edges of its
//! parameters).

#![deny(unsafe_code)]
#![warn(unreachable_pub)]

pub mod calibration;
pub mod check;
pub mod models;
pub mod output;
pub mod paper;
pub mod pipeline;
pub mod provenance;
pub mod render;
pub mod scene;
pub mod seeds;
pub mod stats;
pub mod stress;
pub mod target;
pub mod targets;
pub mod tools;
