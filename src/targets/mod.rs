//! Figure targets: one file a figure. A target reads its scene, asks the
//! models for the observables it draws, and returns a summary and figure data.

pub mod fig3;
pub mod fig4;
pub mod profiles;
pub mod snapshot;
pub mod sweep_gamma;
