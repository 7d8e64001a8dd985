//! The integration tests, one binary (so the crate links once), one module
//! per concern. Long validation runs are not here: they are `repro stress`
//! and the validation commands.

mod architecture;
mod bad_input;
mod cache;
mod calibrate;
mod cli;
mod common;
mod custom_runs;
mod determinism;
mod edmd_physics;
mod edmd_robustness;
mod golden;
mod golden_bites;
mod golden_size;
mod height;
mod merge;
mod model2;
mod model3;
mod provenance;
mod references;
mod review;
mod sampling;
mod scene_keys;
mod stress;
mod sweep_gamma;
mod until_se;
mod walls_and_bulk;
