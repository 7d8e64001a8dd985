//! Helpers shared by the event-driven engine tests.

use repro::models::edmd::config::DEFAULT_CELL_SIZE;
use repro::models::edmd::{Boundary, Config, Edmd, init};
use repro::seeds;

/// A simulation of `cfg` from a random start with mean energies `energy`,
/// seeded by the stream `path` below `seed`.
pub fn start(cfg: &Config, energy: [f64; 2], seed: u64, path: &[u64]) -> Edmd {
    let mut rng = seeds::rng(seed, path);
    let p = init::place(cfg, energy, &mut rng).unwrap();
    Edmd::new(cfg.clone(), p.discs, rng)
}

/// A square box, periodic in both directions, of `n` discs (half of each
/// species, m_a = 1) at area fraction `phi`.
pub fn periodic(n: usize, phi: f64, eta: f64, mass_b: f64) -> Config {
    let l = (n as f64 * std::f64::consts::PI / 4.0 / phi).sqrt();
    Config {
        lx: l,
        lz: l,
        diameter: 1.0,
        n: [n / 2, n - n / 2],
        mass: [1.0, mass_b],
        eta: [[eta; 2]; 2],
        boundary: Boundary::Periodic,
        tc: None,
        cell_size: DEFAULT_CELL_SIZE,
    }
}
