//! The paper's parameter point, stated once (CONVENTIONS.md, "Units and
//! parameters"). Scenes carry their own copy of these values as data; code
//! outside the scenes (benchmarks, the stress suite) takes them from here.
//!
//! Units: the disc diameter d, the mass of a light disc m_a and its heating
//! energy E_a are 1; times are in d / sqrt(E_a / m_a).

use crate::models::Mixture;
use crate::models::edmd::{Boundary, Config, WallKind};

/// Normal restitution coefficient of every pair.
pub(crate) const ETA: f64 = 0.93;
/// Masses `[m_a, m_b]`.
pub(crate) const MASS: [f64; 2] = [1.0, 5.0];
/// Heating energy of the light species.
pub(crate) const ENERGY_A: f64 = 1.0;
/// The box of Figs. 1 and 3, `[Lx, Lz]` in diameters.
pub(crate) const BOX: [f64; 2] = [48.0, 32.0];
/// Discs of each species in [`BOX`].
pub(crate) const N_PER_SPECIES: usize = 100;
/// The area fraction `2N (pi/4) / (Lx Lz)` of every box of the paper.
pub(crate) const AREA_FRACTION: f64 =
    2.0 * N_PER_SPECIES as f64 * std::f64::consts::FRAC_PI_4 / (BOX[0] * BOX[1]);

/// The paper's mixture at heating case `E_b/E_a = ratio`.
pub fn mixture(ratio: f64) -> Mixture {
    Mixture {
        eta: ETA,
        mass: MASS,
        energy: [ENERGY_A, ratio * ENERGY_A],
    }
}

/// The paper's event-driven system scaled to `n` discs at the paper's
/// area fraction and aspect ratio (48 x 32 for 200 discs), gaussian walls,
/// heating case `ratio`.
pub fn edmd_config(n: usize, ratio: f64, cell_size: f64) -> Config {
    let scale = (n as f64 / (2 * N_PER_SPECIES) as f64).sqrt();
    let m = mixture(ratio);
    Config {
        lx: BOX[0] * scale,
        lz: BOX[1] * scale,
        diameter: 1.0,
        n: [n / 2, n - n / 2],
        mass: m.mass,
        eta: [[m.eta; 2]; 2],
        boundary: Boundary::Walls {
            kind: WallKind::Gaussian,
            energy: m.energy,
        },
        tc: None,
        cell_size,
    }
}
