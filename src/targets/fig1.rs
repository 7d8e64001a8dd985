//! Fig. 1: gamma(z) and n_a/n_b(z) in the 48 x 32 box (scene
//! `paper/scenes/fig1.yaml`; the estimators are those of every ratio-profile
//! figure).

use super::ratio_profiles::{ProfileBox, RatioProfiles};

/// The 48 x 32 box.
pub(crate) struct Box32;

impl ProfileBox for Box32 {
    const ID: &'static str = "fig1";
    const DESCRIPTION: &'static str =
        "gamma(z) and n_a/n_b(z), 48 x 32 box, 200 discs (event-driven)";
}

/// The figure.
pub(crate) type Fig1 = RatioProfiles<Box32>;
