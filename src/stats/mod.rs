//! Statistical estimates with honest standard errors.
//!
//! Every estimate in this project is built from *independent replicas*: each
//! replica is one run with its own seed, and its time average is one sample.
//! Correlated samples inside a run are never treated as independent
//! (CONVENTIONS.md, "Estimators and errors"). Replica-level sums are kept, so results from
//! different threads or machines merge by concatenation.

pub mod estimate;
pub mod fit;
pub mod jackknife;
pub mod scatter;
pub mod tolerance;

pub use estimate::{Estimate, MeanOfRatios, MeanOfReplicas, RatioOfReplicaMeans};
pub use jackknife::jackknife;
pub use scatter::Scatter;
pub use tolerance::{Comparison, compare, compare_replicas};
