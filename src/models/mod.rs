//! The physical models. They know nothing of figures, files or plots.

pub mod dense_lu;
pub mod edmd;
pub(crate) mod kinetic_theory;
pub mod mixture;
pub mod random_collision;
pub mod recursion;
pub mod stochastic;

pub use mixture::Mixture;
