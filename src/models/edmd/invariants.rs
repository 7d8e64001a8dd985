//! Invariant checks: no overlap beyond a tolerance, every disc inside the
//! box and filed in the right cell, finite state. Run by the tests and,
//! with `--check`, during runs. Checks are at instants: two discs that
//! passed through each other between checks leave no trace, which is why
//! the tests also check physics (equilibrium, collision rates) that missed
//! collisions would break.

use super::config::Boundary;
use super::engine::Edmd;

/// Overlap and wall tolerance, in diameters.
pub(crate) const TOLERANCE: f64 = 1e-9;

/// A broken invariant.
#[derive(Clone, Debug, PartialEq)]
pub enum Violation {
    /// Two discs closer than `d (1 - TOLERANCE)`.
    Overlap {
        /// The discs.
        i: usize,
        /// The discs.
        j: usize,
        /// Their distance over the diameter.
        distance: f64,
    },
    /// A disc outside the box.
    Outside {
        /// The disc.
        i: usize,
        /// Its position.
        position: [f64; 2],
    },
    /// A non-finite position or velocity.
    NotFinite {
        /// The disc.
        i: usize,
    },
    /// A disc filed in a cell that does not contain it.
    Misfiled {
        /// The disc.
        i: usize,
    },
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Overlap { i, j, distance } => {
                write!(f, "discs {i} and {j} overlap: distance {distance} d")
            }
            Self::Outside { i, position } => {
                write!(f, "disc {i} is outside the box at {position:?}")
            }
            Self::NotFinite { i } => write!(f, "disc {i} has a non-finite position or velocity"),
            Self::Misfiled { i } => {
                write!(f, "disc {i} is filed in a cell that does not contain it")
            }
        }
    }
}

impl std::error::Error for Violation {}

/// Checks every invariant at the simulation's current time.
pub fn check(sim: &Edmd) -> Result<(), Violation> {
    let cfg = sim.config();
    let d = cfg.diameter;
    let n = sim.discs().len();
    let pos: Vec<[f64; 2]> = (0..n).map(|i| sim.position(i)).collect();
    for (i, r) in pos.iter().enumerate() {
        let v = sim.discs()[i].v;
        if !(r[0].is_finite() && r[1].is_finite() && v[0].is_finite() && v[1].is_finite()) {
            return Err(Violation::NotFinite { i });
        }
        let inside = match cfg.boundary {
            Boundary::Walls { .. } => {
                r[1] >= d * (0.5 - TOLERANCE) && r[1] <= cfg.lz - d * (0.5 - TOLERANCE)
            }
            Boundary::Periodic => true,
        };
        if !inside {
            return Err(Violation::Outside { i, position: *r });
        }
    }
    if let Some(i) = sim.misfiled_disc(1e-6) {
        return Err(Violation::Misfiled { i });
    }
    // Grid of cells one diameter wide over the wrapped positions.
    let periodic_z = matches!(cfg.boundary, Boundary::Periodic);
    let nx = ((cfg.lx / d).floor() as usize).max(1);
    let nz = ((cfg.lz / d).floor() as usize).max(1);
    let mut grid: Vec<Vec<usize>> = vec![Vec::new(); nx * nz];
    let cell = |r: [f64; 2]| {
        let cx = ((r[0] / (cfg.lx / nx as f64)) as usize).min(nx - 1);
        let z = if periodic_z {
            r[1].rem_euclid(cfg.lz)
        } else {
            r[1]
        };
        let cz = ((z / (cfg.lz / nz as f64)).max(0.0) as usize).min(nz - 1);
        (cx, cz)
    };
    for (i, r) in pos.iter().enumerate() {
        let (cx, cz) = cell(*r);
        grid[cz * nx + cx].push(i);
    }
    for (i, r) in pos.iter().enumerate() {
        let (cx, cz) = cell(*r);
        for dz in -1..=1isize {
            let z = cz as isize + dz;
            if !periodic_z && (z < 0 || z >= nz as isize) {
                continue;
            }
            let z = z.rem_euclid(nz as isize) as usize;
            for dx in -1..=1isize {
                let x = (cx as isize + dx).rem_euclid(nx as isize) as usize;
                for &j in &grid[z * nx + x] {
                    if j <= i {
                        continue;
                    }
                    let mut sx = r[0] - pos[j][0];
                    sx -= cfg.lx * (sx / cfg.lx).round();
                    let mut sz = r[1] - pos[j][1];
                    if periodic_z {
                        sz -= cfg.lz * (sz / cfg.lz).round();
                    }
                    let dist = sx.hypot(sz);
                    if dist < d * (1.0 - TOLERANCE) {
                        return Err(Violation::Overlap {
                            i,
                            j,
                            distance: dist / d,
                        });
                    }
                }
            }
        }
    }
    Ok(())
}
