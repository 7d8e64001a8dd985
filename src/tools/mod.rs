//! Measurements of the method itself, behind `repro bench`: [`mod@bench`]
//! (engine throughput), [`accuracy`] (run time against standard error) and
//! [`sampling`] (profile snapshots against exact time averages).

pub mod accuracy;
pub mod bench;
pub mod sampling;
