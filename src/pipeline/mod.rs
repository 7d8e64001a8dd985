//! Running targets at scale: [`cache`] (skipping up-to-date targets),
//! [`partial`] (sharded replicas and their merging) and [`slurm`] (batch
//! scripts for sharded runs on a cluster), keyed with [`fingerprint`].

pub mod cache;
pub mod fingerprint;
pub mod partial;
pub mod slurm;
pub mod sweep;
