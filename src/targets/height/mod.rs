//! The box-height study the paper leaves open ("It is straightforward to
//! simulate substantially taller systems"): is the boundary ever
//! forgotten? Centre gamma of boxes of growing height at one area
//! fraction, for each heating case, with controls in the same family
//! (elastic discs, other widths, the flux-weighted walls), the spread
//! between the heating cases fitted against the height with a free limit,
//! and the diagnostics that say whether a point is a gas, a band or a
//! cluster (CONVENTIONS.md, "The box-height study").
//!
//! Two targets share this code: `height`, the study at the cost of a
//! figure, and `height_long`, the same scene schema run long enough to
//! decide the question (`make height-long`, in shards).
//!
//! Invariant: a job's stream is keyed by its study's name, its height's
//! value and its case's index, never by positions in the scene's lists, so
//! adding a height or a control leaves every other job's numbers alone.

mod estimates;
mod figure;
mod run;

pub use estimates::STATIONARY_Z;

use crate::models::edmd::WallKind;
use crate::models::kinetic_theory::{self as theory, Mixture2d};
use crate::output::{FigureData, Geometry, Statistic, geometry};
use crate::scene::event_driven::{NOMINAL_COLLISIONS_PER_SECOND, RunLengths, System};
use crate::scene::keys::height as keys;
use crate::scene::{ByQuality, FieldError, Physics, Quality, Validate, check};
use crate::target::{Figure, scene_file};
use anyhow::{Result, anyhow};
use serde::Deserialize;

pub use run::HeightRun;

/// The targets: `Height<false>` is `height`, `Height<true>` is
/// `height_long`, which `--all` leaves out.
pub(crate) struct Height<const LONG: bool>;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Scene {
    target: String,
    seed: u64,
    physics: Physics,
    boxes: Boxes,
    wall: WallKind,
    profile: HeightProfile,
    /// Runs beside the study, each differing from it in the fields given.
    #[serde(default)]
    controls: Vec<Control>,
    quality: ByQuality<RunLengths>,
}

/// The boxes: one width and area fraction, several heights; each box holds
/// as many discs as the area fraction asks.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Boxes {
    lx: f64,
    heights: Vec<f64>,
    area_fraction: f64,
    #[serde(default)]
    heavy_fraction: Option<f64>,
    cell_size: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct HeightProfile {
    /// Profile bins per diameter of height.
    bins_per_diameter: f64,
    /// Time between the snapshots of the transverse structure.
    snapshot_interval: f64,
    /// Bins of the aligned transverse density, per diameter of width.
    x_bins_per_diameter: f64,
}

/// A control: the study with some fields replaced.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Control {
    /// Its name in the statistics (`centre_gamma.<name>.lz_...`).
    name: String,
    #[serde(default)]
    eta: Option<f64>,
    #[serde(default)]
    wall: Option<WallKind>,
    #[serde(default)]
    lx: Option<f64>,
    #[serde(default)]
    heights: Option<Vec<f64>>,
    #[serde(default)]
    energy_ratios: Option<Vec<f64>>,
}

/// The name of the study itself among the controls.
pub(crate) const MAIN: &str = "main";

/// One family member, its fields resolved.
#[derive(Clone, Debug)]
pub(crate) struct Study {
    pub(crate) name: String,
    pub(crate) physics: Physics,
    pub(crate) wall: WallKind,
    pub(crate) lx: f64,
    pub(crate) heights: Vec<f64>,
}

impl Study {
    pub(crate) fn ratios(&self) -> &[f64] {
        &self.physics.energy_ratios
    }
}

impl Scene {
    /// The study, then its controls, in scene order.
    pub(crate) fn studies(&self) -> Vec<Study> {
        let main = Study {
            name: MAIN.into(),
            physics: self.physics.clone(),
            wall: self.wall,
            lx: self.boxes.lx,
            heights: self.boxes.heights.clone(),
        };
        let mut all = vec![main.clone()];
        for c in &self.controls {
            let mut physics = main.physics.clone();
            if let Some(eta) = c.eta {
                physics.eta = eta;
            }
            if let Some(r) = &c.energy_ratios {
                physics.energy_ratios = r.clone();
            }
            all.push(Study {
                name: c.name.clone(),
                physics,
                wall: c.wall.unwrap_or(main.wall),
                lx: c.lx.unwrap_or(main.lx),
                heights: c.heights.clone().unwrap_or_else(|| main.heights.clone()),
            });
        }
        all
    }

    pub(crate) fn system(&self, study: &Study, lz: f64) -> System {
        let b = &self.boxes;
        System {
            lx: study.lx,
            lz,
            n_per_species: None,
            area_fraction: Some(b.area_fraction),
            heavy_fraction: b.heavy_fraction,
            cell_size: b.cell_size,
        }
    }

    pub(crate) fn bins(&self, lz: f64) -> usize {
        (lz * self.profile.bins_per_diameter).round() as usize
    }

    pub(crate) fn x_bins(&self, lx: f64) -> usize {
        ((lx * self.profile.x_bins_per_diameter).round() as usize).max(1)
    }

    /// The Garzó-Dufty homogeneous-cooling gamma of the boxes' mixture at
    /// restitution `eta` (the same for every height and width: the area
    /// fraction and composition are fixed).
    pub(crate) fn cooling_gamma(&self, eta: f64) -> Result<f64> {
        let sys = self.system(&self.studies()[0], self.boxes.heights[0]);
        let [a, b] = sys.counts();
        let area = sys.lx * sys.lz;
        let m = self.physics.mixture(1.0);
        let mix = Mixture2d {
            density: [a as f64 / area, b as f64 / area],
            mass: m.mass,
            diameter: 1.0,
            chi: theory::henderson_chi(self.boxes.area_fraction),
            eta,
        };
        theory::hcs_gamma(&mix).ok_or_else(|| anyhow!("no root of zeta_a = zeta_b for {mix:?}"))
    }
}

fn check_heights(field: &str, heights: &[f64]) -> Result<(), FieldError> {
    keys::HEIGHTS.require(
        field,
        format!("{heights:?}"),
        !heights.is_empty()
            && heights.iter().all(|&h| keys::HEIGHTS.range.contains(h))
            && heights.windows(2).all(|w| w[0] < w[1]),
    )
}

impl Validate for Scene {
    fn validate(&self) -> Result<(), FieldError> {
        self.physics.validate("physics")?;
        check_heights("boxes.heights", &self.boxes.heights)?;
        keys::BINS_PER_DIAMETER.check(self.profile.bins_per_diameter)?;
        keys::SNAPSHOT_INTERVAL.check(self.profile.snapshot_interval)?;
        keys::X_BINS_PER_DIAMETER.check(self.profile.x_bins_per_diameter)?;
        for (k, c) in self.controls.iter().enumerate() {
            let at = format!("controls[{k}]");
            check(
                &format!("{at}.name"),
                &c.name,
                !c.name.is_empty()
                    && c.name != MAIN
                    && c.name
                        .chars()
                        .all(|ch| ch.is_ascii_lowercase() || ch.is_ascii_digit() || ch == '_')
                    && self.controls[..k].iter().all(|o| o.name != c.name),
                "a new name of lower-case letters, digits and _, not `main`",
            )?;
            if let Some(h) = &c.heights {
                check_heights(&format!("{at}.heights"), h)?;
            }
        }
        for (k, study) in self.studies().iter().enumerate() {
            // The control's fields are checked as the study's would be, and
            // reported under the control.
            let at = if k == 0 {
                "boxes".to_string()
            } else {
                format!("controls[{}]", k - 1)
            };
            study.physics.validate("physics").map_err(|e| {
                FieldError::new(e.field.replacen("physics", &at, 1), e.value, e.allowed)
            })?;
            for &lz in &study.heights {
                self.system(study, lz)
                    .validate_at(&at, &study.physics)
                    .map_err(|e| {
                        FieldError::new(e.field, format!("{} (height {lz})", e.value), e.allowed)
                    })?;
                check(
                    "profile.bins_per_diameter",
                    format!(
                        "{} ({} bins in height {lz})",
                        self.profile.bins_per_diameter,
                        self.bins(lz)
                    ),
                    (8..=100_000).contains(&self.bins(lz)),
                    "values giving 8 to 1e5 bins in every box",
                )?;
            }
            check(
                &at,
                format!("eta {}", study.physics.eta),
                self.cooling_gamma(study.physics.eta).is_ok(),
                "a mixture whose cooling rates balance at some gamma (Garzó-Dufty)",
            )?;
        }
        RunLengths::validate_all(&self.quality)
    }
}

scene_file!(Scene);

/// One run: study `study`, its height `height`, its heating case `case`,
/// replica `replica` (indices into [`Scene::studies`]).
pub(crate) struct Job {
    study: usize,
    height: usize,
    case: usize,
    replica: u64,
}

impl<const LONG: bool> Figure for Height<LONG> {
    const ID: &'static str = if LONG { "height_long" } else { "height" };
    const DESCRIPTION: &'static str = if LONG {
        "the height study run to decide whether the boundary is forgotten (make height-long)"
    } else {
        "centre gamma against the box height at one area fraction, with controls (event-driven)"
    };
    const WORK_PER_SECOND: f64 = NOMINAL_COLLISIONS_PER_SECOND;
    const IN_ALL: bool = !LONG;
    type Scene = Scene;
    type Job = Job;
    type Outcome = HeightRun;

    fn jobs(scene: &Scene, _: Quality, replica: u64) -> Vec<Job> {
        let mut jobs = Vec::new();
        for (study, s) in scene.studies().iter().enumerate() {
            for height in 0..s.heights.len() {
                for case in 0..s.ratios().len() {
                    jobs.push(Job {
                        study,
                        height,
                        case,
                        replica,
                    });
                }
            }
        }
        jobs
    }

    fn work(scene: &Scene, quality: Quality, job: &Job) -> u64 {
        let study = &scene.studies()[job.study];
        let (warm, sample) = scene
            .quality
            .get(quality)
            .collisions(&scene.system(study, study.heights[job.height]));
        warm + sample
    }

    fn run(scene: &Scene, quality: Quality, job: &Job) -> Result<HeightRun> {
        run::run(scene, quality, job)
    }

    fn finish(
        scene: &Scene,
        _: Quality,
        records: &[Vec<HeightRun>],
    ) -> Result<(Vec<Statistic>, FigureData)> {
        let family = estimates::family(scene, records)?;
        let stats = estimates::statistics(scene, &family)?;
        Ok((stats, figure::figure(Self::ID, scene, &family)))
    }

    fn geometry(scene: &Scene) -> Geometry {
        geometry([
            ("lx", scene.boxes.lx.into()),
            ("heights", scene.boxes.heights.clone().into()),
            ("energy_ratios", scene.physics.energy_ratios.clone().into()),
        ])
    }
}
