//! The parts every event-driven scene shares: the box ([`System`]), the
//! run lengths of a quality (`RunLengths`), the warm-up from the heating
//! Gaussians (`warmed_up`) and the two ways of sampling a profile
//! ([`Sampling`]; CONVENTIONS.md, "Sampling").
//!
//! Invariant: a validated [`System`] gives an engine configuration the
//! engine accepts (area fraction below 0.7, box at least 4 x 2 diameters).

use super::keys::{self, MAX_DISCS};
use super::{ByQuality, FieldError, Physics, check};
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::{ProfileSums, SnapshotProfile, TimeAverageProfile};
use crate::models::edmd::{Boundary, Config, Edmd, EngineError, Observer, WallKind, init};
use crate::seeds;
use anyhow::Result;
use serde::Deserialize;

/// Event-driven engine speed assumed by `repro list` for every event-driven
/// target (collisions per core-second at the paper's density; `repro bench
/// edmd` measures it).
pub(crate) const NOMINAL_COLLISIONS_PER_SECOND: f64 = 4.0e5;

/// Most cells of the cell list.
const MAX_CELLS: f64 = 1e8;

/// The box of an event-driven scene (`system`). The disc count is given
/// either directly (`n_per_species`) or by the area fraction it fills
/// (`area_fraction`), so that a change of box size at a fixed
/// `area_fraction` keeps the density; `heavy_fraction` is the share of
/// heavy discs (species b), one half unless given.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct System {
    /// Width, periodic, in diameters.
    pub lx: f64,
    /// Height between the walls, in diameters.
    pub lz: f64,
    /// Discs of each species (with the default `heavy_fraction`).
    #[serde(default)]
    pub n_per_species: Option<u64>,
    /// Area fraction of the discs, `N pi d^2 / (4 lx lz)`.
    #[serde(default)]
    pub area_fraction: Option<f64>,
    /// Share of species b among the discs.
    #[serde(default)]
    pub heavy_fraction: Option<f64>,
    /// Minimum cell width of the engine's cell list, in diameters.
    pub cell_size: f64,
}

impl System {
    /// Checks the box fields, named under `system`.
    pub fn validate(&self, physics: &Physics) -> Result<(), FieldError> {
        self.validate_at("system", physics)
    }

    /// Checks the box fields, named under `at` (`equilibrium.system`, say).
    pub fn validate_at(&self, at: &str, physics: &Physics) -> Result<(), FieldError> {
        let field = |name: &str| format!("{at}.{name}");
        keys::system::LX.check_at(&field("lx"), self.lx)?;
        keys::system::LZ.check_at(&field("lz"), self.lz)?;
        keys::system::CELL_SIZE.check_at(&field("cell_size"), self.cell_size)?;
        let cells = (self.lx / self.cell_size).floor() * (self.lz / self.cell_size).floor();
        check(
            &field("cell_size"),
            self.cell_size,
            cells <= MAX_CELLS,
            "values leaving at most 1e8 cells in the box (the cell list's size)",
        )?;
        match (self.n_per_species, self.area_fraction) {
            (Some(n), None) => keys::system::N_PER_SPECIES.check_at(&field("n_per_species"), n)?,
            (None, Some(phi)) => {
                keys::system::AREA_FRACTION.check_at(&field("area_fraction"), phi)?
            }
            (Some(n), Some(_)) => check(
                &field("n_per_species"),
                n,
                false,
                &format!(
                    "absent when `{at}.area_fraction` is given (give one of them; \
                     `--set {at}.n_per_species=null` removes it)"
                ),
            )?,
            (None, None) => check(
                &field("n_per_species"),
                "(absent)",
                false,
                &format!(
                    "{}, or give `{at}.area_fraction` instead",
                    keys::system::N_PER_SPECIES.range.text()
                ),
            )?,
        }
        if let Some(x) = self.heavy_fraction {
            keys::system::HEAVY_FRACTION.check_at(&field("heavy_fraction"), x)?;
        }
        // The key that sets the disc count, for the errors below.
        let count_key = field(if self.area_fraction.is_some() {
            "area_fraction"
        } else {
            "n_per_species"
        });
        let total = self.area_fraction.map_or(0.0, |phi| {
            phi * self.lx * self.lz / (std::f64::consts::PI / 4.0)
        });
        check(
            &count_key,
            format!("{total:.0} discs"),
            total <= MAX_DISCS as f64,
            "values giving at most 1e7 discs (the engine's 32-bit indices and memory)",
        )?;
        let n = self.counts();
        check(
            &if self.heavy_fraction.is_some() {
                field("heavy_fraction")
            } else {
                count_key.clone()
            },
            format!("{n:?} discs of species a and b"),
            n[0] >= 2 && n[1] >= 2,
            "values leaving at least 2 discs of each species",
        )?;
        let phi = self
            .config(physics, WallKind::Gaussian, 1.0)
            .area_fraction();
        check(
            &count_key,
            format!("area fraction {phi:.3}"),
            phi < 0.7,
            "values giving an area fraction below 0.7",
        )
    }

    /// Discs of species a and b.
    pub fn counts(&self) -> [u64; 2] {
        let total = match (self.n_per_species, self.area_fraction) {
            (Some(n), _) => n.saturating_mul(2),
            (None, Some(phi)) => {
                (phi * self.lx * self.lz / (std::f64::consts::PI / 4.0)).round() as u64
            }
            (None, None) => 0,
        };
        let b = match self.heavy_fraction {
            None if self.n_per_species.is_some() => total / 2,
            x => (x.unwrap_or(0.5) * total as f64).round() as u64,
        };
        [total - b, b]
    }

    /// Discs in all.
    pub fn n_total(&self) -> f64 {
        let [a, b] = self.counts();
        (a + b) as f64
    }

    /// The engine configuration for one wall form and heating case.
    pub fn config(&self, physics: &Physics, wall: WallKind, ratio: f64) -> Config {
        let m = physics.mixture(ratio);
        let [a, b] = self.counts();
        Config {
            lx: self.lx,
            lz: self.lz,
            diameter: 1.0,
            n: [a as usize, b as usize],
            mass: m.mass,
            eta: [[m.eta; 2]; 2],
            boundary: Boundary::Walls {
                kind: wall,
                energy: m.energy,
            },
            tc: None,
            cell_size: self.cell_size,
        }
    }
}

/// Run lengths of an event-driven quality (`quality.<name>`).
///
/// The warm-up scales with the square of the box height: a disturbance
/// relaxes across the box by diffusion, in a number of collisions per disc
/// that grows as (Lz / mean free path)^2, and at a fixed area fraction the
/// mean free path is fixed. Its key is the number of collisions per disc
/// per (Lz/d)^2; that it suffices is measured by the stationarity check of
/// every event-driven target (CONVENTIONS.md, "Sampling").
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RunLengths {
    /// Independent replicas.
    pub replicas: u64,
    /// Warm-up, discarded: collisions per disc per (Lz/d)^2.
    pub warmup_collisions_per_disc_per_lz2: f64,
    /// Sampled collisions per disc.
    pub sample_collisions_per_disc: f64,
}

impl RunLengths {
    /// Checks the lengths at `at` (`quality.quick`, say).
    pub(crate) fn validate(&self, at: &str) -> Result<(), FieldError> {
        keys::quality::REPLICAS.check_at(&format!("{at}.replicas"), self.replicas)?;
        keys::quality::WARMUP_PER_LZ2.check_at(
            &format!("{at}.warmup_collisions_per_disc_per_lz2"),
            self.warmup_collisions_per_disc_per_lz2,
        )?;
        keys::quality::SAMPLE.check_at(
            &format!("{at}.sample_collisions_per_disc"),
            self.sample_collisions_per_disc,
        )
    }

    /// Checks both qualities.
    pub(crate) fn validate_all(lengths: &ByQuality<RunLengths>) -> Result<(), FieldError> {
        lengths.validate(|at, q| q.validate(at))
    }

    /// Warm-up and sampled collisions of a run in box `system`.
    pub(crate) fn collisions(&self, system: &System) -> (u64, u64) {
        let per_disc = |c: f64| (c * system.n_total() / 2.0).ceil() as u64;
        (
            per_disc(self.warmup_collisions_per_disc_per_lz2 * system.lz * system.lz),
            per_disc(self.sample_collisions_per_disc),
        )
    }
}

/// A system between thermal walls, started from the heating Gaussians and
/// run for `warmup` collisions.
pub(crate) fn warmed_up(cfg: &Config, mut rng: seeds::ReplicaRng, warmup: u64) -> Result<Edmd> {
    let Boundary::Walls { energy, .. } = cfg.boundary else {
        anyhow::bail!("figure scenes have thermal walls")
    };
    let start = init::place(cfg, energy, &mut rng)?;
    let mut sim = Edmd::new(cfg.clone(), start.discs, rng);
    sim.run(Stop::Collisions(warmup), &mut ())?;
    Ok(sim)
}

/// How a profile is sampled (CONVENTIONS.md, "Sampling").
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sampling {
    /// Snapshots of every disc at this fixed time interval ([`SnapshotProfile`]).
    Snapshots(f64),
    /// Exact time averages between events ([`TimeAverageProfile`]).
    TimeAverage,
}

impl Sampling {
    /// Runs `sim` until `stop`, profiling in `bins` z-bins this way.
    pub fn run(self, sim: &mut Edmd, stop: Stop, bins: usize) -> Result<ProfileSums, EngineError> {
        self.run_with(sim, stop, bins, &mut ())
    }

    /// [`Sampling::run`] with `other` observing the same run.
    pub fn run_with(
        self,
        sim: &mut Edmd,
        stop: Stop,
        bins: usize,
        other: &mut impl Observer,
    ) -> Result<ProfileSums, EngineError> {
        match self {
            Self::Snapshots(interval) => {
                let mut p = SnapshotProfile::new(sim.config().lz, bins, interval);
                sim.run(stop, &mut (&mut p, other))?;
                Ok(p.sums)
            }
            Self::TimeAverage => {
                let mut p = TimeAverageProfile::new(&sim.view(), bins);
                sim.run(stop, &mut (&mut p, other))?;
                Ok(p.sums)
            }
        }
    }
}
