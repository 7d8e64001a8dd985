//! Figure targets, one module a figure, and the table of them. A target reads
//! its scene, asks the models for the observables it draws, and returns
//! statistics and figure data through the [`Figure`](crate::target::Figure)
//! trait.
//!
//! Imports exactly what ARCHITECTURE.md's table gives it: [`crate::models`],
//! [`crate::output`], [`crate::scene`], [`crate::seeds`], [`crate::stats`],
//! [`crate::target`] (the paper's quoted numbers reach a target through its
//! scene and the verdicts, not through [`crate::paper`]). Must never know:
//! files, the command line, rendering, the pipeline.

use crate::target::Target;

mod common;
pub mod fig1;
pub mod fig2;
pub mod fig3;
pub mod fig4;
pub mod height;
pub mod ratio_profiles;
pub mod sweep_gamma;
pub mod system;
pub mod validation;

/// Every registered target, in the order `--all` runs them.
pub static TARGETS: &[Target] = &[
    Target::of::<fig1::Fig1>(),
    Target::of::<fig2::Fig2>(),
    Target::of::<fig3::Fig3>(),
    Target::of::<fig4::Fig4>(),
    Target::of::<system::SystemPicture>(),
    Target::of::<sweep_gamma::SweepGamma>(),
    Target::of::<validation::Validation>(),
    Target::of::<height::Height<false>>(),
    Target::of::<height::Height<true>>(),
];

/// An id that is not registered.
#[derive(Debug)]
pub struct UnknownTarget(pub String);

impl std::fmt::Display for UnknownTarget {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let ids: Vec<_> = TARGETS.iter().map(|t| t.id).collect();
        write!(
            f,
            "unknown target `{}`; registered targets: {}",
            self.0,
            ids.join(", ")
        )
    }
}

impl std::error::Error for UnknownTarget {}

/// The target called `id`.
pub fn find(id: &str) -> Result<&'static Target, UnknownTarget> {
    TARGETS
        .iter()
        .find(|t| t.id == id)
        .ok_or_else(|| UnknownTarget(id.to_string()))
}
