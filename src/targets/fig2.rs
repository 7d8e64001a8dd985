//! Fig. 2: gamma(z) and n_a/n_b(z) in the 48 x 64 box, double the height of
//! Fig. 1 at the same area fraction (scene `paper/scenes/fig2.yaml`).

use super::ratio_profiles::{ProfileBox, RatioProfiles};

/// The 48 x 64 box.
pub(crate) struct Box64;

impl ProfileBox for Box64 {
    const ID: &'static str = "fig2";
    const DESCRIPTION: &'static str =
        "gamma(z) and n_a/n_b(z), 48 x 64 box, 400 discs (event-driven)";
}

/// The figure.
pub(crate) type Fig2 = RatioProfiles<Box64>;
