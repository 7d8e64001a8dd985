//! The parameters of one event-driven system: box, species, restitution,
//! boundary and the engine's tuning. Lengths are in disc diameters when
//! `diameter` is 1 (CONVENTIONS.md, "Units and parameters").

use super::thermal_wall::WallKind;

/// What bounds the box in z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Boundary {
    /// Thermal walls at z = 0 and z = Lz heating species s with energy `energy[s]`.
    Walls {
        /// Form of the wall.
        kind: WallKind,
        /// Heating energies `[E_a, E_b]`.
        energy: [f64; 2],
    },
    /// Periodic in z too (validation runs: equilibrium, homogeneous cooling).
    Periodic,
}

/// Parameters of one event-driven system.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Box width (periodic), at least 4 diameters.
    pub lx: f64,
    /// Box height (at least 4 diameters when periodic).
    pub lz: f64,
    /// Disc diameter (both species).
    pub diameter: f64,
    /// Discs of each species `[N_a, N_b]`.
    pub n: [usize; 2],
    /// Masses `[m_a, m_b]`.
    pub mass: [f64; 2],
    /// Restitution coefficient per species pair.
    pub eta: [[f64; 2]; 2],
    /// The z boundary.
    pub boundary: Boundary,
    /// TC-model guard (Luding and McNamara): a collision within `tc` of
    /// either disc's previous one is elastic. `None` disables it.
    pub tc: Option<f64>,
    /// Minimum cell width, at least the diameter.
    pub cell_size: f64,
}

impl Config {
    /// Total number of discs.
    pub fn n_total(&self) -> usize {
        self.n[0] + self.n[1]
    }

    /// Area fraction `N pi d^2 / 4 / (Lx Lz)`.
    pub(crate) fn area_fraction(&self) -> f64 {
        self.n_total() as f64 * std::f64::consts::PI * self.diameter.powi(2)
            / 4.0
            / (self.lx * self.lz)
    }
}

/// Default minimum cell width, in diameters (chosen by `repro bench edmd
/// --cell-size`: wider cells mean fewer crossings but more pair tests).
pub const DEFAULT_CELL_SIZE: f64 = 1.0;

#[cfg(test)]
impl Config {
    /// The box of the observers' hand-built event tests: 8 x 8, gaussian
    /// walls at unit energy, masses 1 and 4 (so that hand-set velocities
    /// give dyadic energies), `n` discs of each species.
    pub(crate) fn test_box(n: [usize; 2]) -> Self {
        Config {
            lx: 8.0,
            lz: 8.0,
            diameter: 1.0,
            n,
            mass: [1.0, 4.0],
            eta: [[0.93; 2]; 2],
            boundary: Boundary::Walls {
                kind: WallKind::Gaussian,
                energy: [1.0, 1.0],
            },
            tc: None,
            cell_size: 1.0,
        }
    }
}
