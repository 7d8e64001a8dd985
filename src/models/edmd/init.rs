//! Initial states: random non-overlapping placement, or a lattice when the
//! box is too dense for random insertion; velocities from the heating
//! Gaussians.

use super::config::{Boundary, Config};
use super::state::Disc;
use crate::seeds::ReplicaRng;
use rand::RngExt;
use rand::seq::SliceRandom;
use rand_distr::StandardNormal;

/// Random insertion attempts per disc before falling back to a lattice.
const ATTEMPTS_PER_DISC: usize = 2000;

/// An initial state.
#[derive(Clone, Debug)]
pub struct Placement {
    /// The discs, species a first.
    pub discs: Vec<Disc>,
    /// Whether random insertion failed and a lattice was used.
    pub lattice: bool,
}

/// The box cannot hold the discs even on a lattice.
#[derive(Clone, Debug, PartialEq)]
pub struct TooDense {
    /// Discs asked for.
    pub discs: usize,
    /// Lattice sites available.
    pub sites: usize,
}

impl std::fmt::Display for TooDense {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} discs do not fit in the box: a square lattice holds {} (lower the area fraction)",
            self.discs, self.sites
        )
    }
}

impl std::error::Error for TooDense {}

/// The z range open to disc centres.
fn z_range(cfg: &Config) -> (f64, f64) {
    match cfg.boundary {
        Boundary::Walls { .. } => (0.5 * cfg.diameter, cfg.lz - 0.5 * cfg.diameter),
        Boundary::Periodic => (0.0, cfg.lz),
    }
}

/// Places `cfg.n` discs and draws their velocities so that each species'
/// mean kinetic energy is `energy[s]` (v components ~ N(0, E_s / m_s)).
pub fn place(cfg: &Config, energy: [f64; 2], rng: &mut ReplicaRng) -> Result<Placement, TooDense> {
    let n = cfg.n_total();
    let (positions, lattice) = match random_positions(cfg, rng) {
        Some(p) => (p, false),
        None => (lattice_positions(cfg, rng)?, true),
    };
    let discs = positions
        .into_iter()
        .enumerate()
        .map(|(k, r)| {
            let s = usize::from(k >= cfg.n[0]);
            let sigma = (energy[s] / cfg.mass[s]).sqrt();
            let v = [
                sigma * rng.sample::<f64, _>(StandardNormal),
                sigma * rng.sample::<f64, _>(StandardNormal),
            ];
            Disc::new(r, v, s as u8)
        })
        .collect::<Vec<_>>();
    debug_assert_eq!(discs.len(), n);
    Ok(Placement { discs, lattice })
}

/// Random sequential insertion with a grid of cells one diameter wide.
fn random_positions(cfg: &Config, rng: &mut ReplicaRng) -> Option<Vec<[f64; 2]>> {
    let d = cfg.diameter;
    let (z0, z1) = z_range(cfg);
    let nx = ((cfg.lx / d).floor() as usize).max(1);
    let nz = ((cfg.lz / d).floor() as usize).max(1);
    let (wx, wz) = (cfg.lx / nx as f64, cfg.lz / nz as f64);
    let mut grid: Vec<Vec<usize>> = vec![Vec::new(); nx * nz];
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(cfg.n_total());
    let periodic_z = matches!(cfg.boundary, Boundary::Periodic);
    for _ in 0..cfg.n_total() {
        let mut placed = false;
        for _ in 0..ATTEMPTS_PER_DISC {
            let r = [
                rng.random::<f64>() * cfg.lx,
                z0 + rng.random::<f64>() * (z1 - z0),
            ];
            let cx = ((r[0] / wx) as usize).min(nx - 1);
            let cz = ((r[1] / wz) as usize).min(nz - 1);
            let mut ok = true;
            'scan: for dz in -1..=1isize {
                let z = cz as isize + dz;
                let z = if periodic_z {
                    z.rem_euclid(nz as isize)
                } else if z < 0 || z >= nz as isize {
                    continue;
                } else {
                    z
                } as usize;
                for dx in -1..=1isize {
                    let x = (cx as isize + dx).rem_euclid(nx as isize) as usize;
                    for &k in &grid[z * nx + x] {
                        let mut sx = r[0] - out[k][0];
                        sx -= cfg.lx * (sx / cfg.lx).round();
                        let mut sz = r[1] - out[k][1];
                        if periodic_z {
                            sz -= cfg.lz * (sz / cfg.lz).round();
                        }
                        if sx * sx + sz * sz < d * d {
                            ok = false;
                            break 'scan;
                        }
                    }
                }
            }
            if ok {
                grid[cz * nx + cx].push(out.len());
                out.push(r);
                placed = true;
                break;
            }
        }
        if !placed {
            return None;
        }
    }
    Some(out)
}

/// A square lattice with spacing at least the diameter, sites shuffled.
fn lattice_positions(cfg: &Config, rng: &mut ReplicaRng) -> Result<Vec<[f64; 2]>, TooDense> {
    let d = cfg.diameter * (1.0 + 1e-9);
    let (z0, z1) = z_range(cfg);
    let ncol = (cfg.lx / d).floor() as usize;
    let nrow = match cfg.boundary {
        Boundary::Walls { .. } => ((z1 - z0) / d).floor() as usize + 1,
        Boundary::Periodic => (cfg.lz / d).floor() as usize,
    };
    let sites = ncol * nrow;
    if sites < cfg.n_total() {
        return Err(TooDense {
            discs: cfg.n_total(),
            sites,
        });
    }
    let dz = if nrow > 1 {
        ((z1 - z0) / (nrow - 1) as f64)
            .min(cfg.lz / nrow as f64)
            .max(d)
    } else {
        0.0
    };
    let mut all: Vec<[f64; 2]> = (0..sites)
        .map(|k| {
            let (c, r) = (k % ncol, k / ncol);
            [(c as f64 + 0.5) * cfg.lx / ncol as f64, z0 + r as f64 * dz]
        })
        .collect();
    all.shuffle(rng);
    all.truncate(cfg.n_total());
    Ok(all)
}
