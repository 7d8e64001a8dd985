//! Running targets: [`plan`] (what a `repro run` makes, validated before
//! anything runs) and [`execute`] (carrying it out), [`cache`] (skipping up-to-date targets),
//! [`partial`] (sharded replicas and their merging), [`slurm`] (batch
//! scripts for sharded runs on a cluster), keyed with [`fingerprint`],
//! [`sweep`] (a `--sweep`'s points) and [`until_se`] (how many replicas a
//! standard error asks for).

pub mod cache;
pub mod execute;
pub mod fingerprint;
pub mod partial;
pub mod plan;
pub mod slurm;
pub mod sweep;
pub mod until_se;
