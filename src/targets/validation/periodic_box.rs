//! The square periodic box of the collision frequency, Haff's law and the
//! cooling state, and its start.
//!
//! The runs start with the total momentum of each species set to zero
//! (collisions conserve it, so its kinetic energy would never cool and
//! would end up a growing share of a cooling gas, mostly the heavy
//! species'), then each species' velocities are scaled to the mean energy
//! `T0` exactly. The total momentum stays zero, which constrains a finite
//! system: with velocities otherwise independent, species `s` keeps
//! `T_s (1 - m_s T_s / sum_i m_i T_i)`, raising `gamma` by about 0.14% in
//! the 1000-disc cooling box (within the tests' allowance).

use crate::models::edmd::{Boundary, Config, Edmd, init};
use crate::models::kinetic_theory::{self as theory, Mixture2d};
use crate::scene::keys::validation as keys;
use crate::scene::{FieldError, check};
use crate::seeds;
use anyhow::Result;
use serde::Deserialize;

/// A square periodic box.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct PeriodicBox {
    /// Discs in all, half of each species.
    pub(super) discs: usize,
    pub(super) area_fraction: f64,
    /// Minimum cell width of the engine.
    cell_size: f64,
}

impl PeriodicBox {
    pub(super) fn side(&self) -> f64 {
        (self.discs as f64 * std::f64::consts::FRAC_PI_4 / self.area_fraction).sqrt()
    }

    pub(super) fn config(&self, mass: [f64; 2], eta: f64) -> Config {
        let l = self.side();
        Config {
            lx: l,
            lz: l,
            diameter: 1.0,
            n: [self.discs / 2, self.discs - self.discs / 2],
            mass,
            eta: [[eta; 2]; 2],
            boundary: Boundary::Periodic,
            tc: None,
            cell_size: self.cell_size,
        }
    }

    /// The homogeneous mixture of the box for the kinetic theory.
    pub(super) fn mixture(&self, mass: [f64; 2], eta: f64) -> Mixture2d {
        let cfg = self.config(mass, eta);
        let area = cfg.lx * cfg.lz;
        Mixture2d {
            density: [cfg.n[0] as f64 / area, cfg.n[1] as f64 / area],
            mass,
            diameter: 1.0,
            chi: theory::henderson_chi(self.area_fraction),
            eta,
        }
    }

    /// The side in Enskog mean free paths.
    pub(super) fn mean_free_paths(&self) -> f64 {
        let n = self.discs as f64 / self.side().powi(2);
        self.side() / theory::mean_free_path(n, 1.0, theory::henderson_chi(self.area_fraction))
    }

    pub(super) fn validate(&self, at: &str) -> Result<(), FieldError> {
        keys::BOX_DISCS.check_at(&format!("{at}.discs"), self.discs)?;
        keys::BOX_AREA_FRACTION.check_at(&format!("{at}.area_fraction"), self.area_fraction)?;
        keys::BOX_CELL_SIZE.check_at(&format!("{at}.cell_size"), self.cell_size)?;
        check(
            &format!("{at}.discs"),
            self.discs,
            self.side() >= 4.0,
            "values giving a box side of at least 4 diameters",
        )
    }
}

/// A periodic system of `cfg` at mean energy `t0` per disc for both
/// species, with each species' momentum zero (see the module doc).
pub(super) fn periodic_start(cfg: &Config, t0: f64, mut rng: seeds::ReplicaRng) -> Result<Edmd> {
    let mut p = init::place(cfg, [t0, t0], &mut rng)?;
    for s in 0..2u8 {
        let m = cfg.mass[s as usize];
        let mut v_sum = [0.0; 2];
        let mut count = 0.0;
        for d in p.discs.iter().filter(|d| d.species == s) {
            v_sum[0] += d.v[0];
            v_sum[1] += d.v[1];
            count += 1.0;
        }
        let mean = [v_sum[0] / count, v_sum[1] / count];
        let mut e = 0.0;
        for d in p.discs.iter_mut().filter(|d| d.species == s) {
            d.v = [d.v[0] - mean[0], d.v[1] - mean[1]];
            e += 0.5 * m * d.speed2();
        }
        let scale = (t0 * count / e).sqrt();
        for d in p.discs.iter_mut().filter(|d| d.species == s) {
            d.v = [d.v[0] * scale, d.v[1] * scale];
        }
    }
    Ok(Edmd::new(cfg.clone(), p.discs, rng))
}
