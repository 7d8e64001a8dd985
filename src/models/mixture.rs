//! The binary mixture shared by every model: two species of equal size.

/// Species index of the light discs (CONVENTIONS.md: `a`).
pub const A: usize = 0;
/// Species index of the heavy discs (CONVENTIONS.md: `b`).
pub const B: usize = 1;

/// Masses, restitution and heating energies of a binary mixture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mixture {
    /// Normal restitution coefficient, the same for every pair.
    pub eta: f64,
    /// Masses `[m_a, m_b]`.
    pub mass: [f64; 2],
    /// Heating energies `[E_a, E_b]`.
    pub energy: [f64; 2],
}

impl Mixture {
    /// Temperature ratio of a pair of species energies.
    pub fn gamma(energy: [f64; 2]) -> f64 {
        energy[A] / energy[B]
    }
}
