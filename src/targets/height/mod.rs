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
    /// Points rerun with a longer warm-up after failing their stationarity
    /// check (CONVENTIONS.md, "The box-height study").
    #[serde(default)]
    reruns: Vec<Rerun>,
    quality: ByQuality<RunLengths>,
}

/// A point of the family, every heating case of one height of one study,
/// run with its warm-up multiplied by `warmup_factor`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Rerun {
    /// `main` or a control's name.
    study: String,
    /// One of that study's heights.
    height: f64,
    warmup_factor: f64,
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

    /// Warm-up and sampled collisions of `study` at height `lz`: the
    /// quality's, the warm-up multiplied by the point's rerun factor.
    pub(crate) fn collisions(&self, quality: Quality, study: &Study, lz: f64) -> (u64, u64) {
        let mut lengths = self.quality.get(quality).clone();
        if let Some(r) = self
            .reruns
            .iter()
            .find(|r| r.study == study.name && r.height == lz)
        {
            lengths.warmup_collisions_per_disc_per_lz2 *= r.warmup_factor;
        }
        lengths.collisions(&self.system(study, lz))
    }

    /// Everything that decides job `job`'s numbers, and nothing else: two
    /// scenes whose keys of a job agree give it the same outcome, so a
    /// merge reuses it (`pipeline::partial`, which vouches for the key by
    /// recomputing a whole replica). The other heights and cases of the
    /// study, and the other studies, are not in it.
    fn job_key(&self, quality: Quality, job: &Job) -> String {
        let study = &self.studies()[job.study];
        let lz = study.heights[job.height];
        let ratio = study.ratios()[job.case];
        let physics = Physics {
            energy_ratios: vec![ratio],
            ..study.physics.clone()
        };
        let b = &self.boxes;
        format!(
            "{:?}",
            (
                (self.seed, &study.name, study.wall, study.lx, lz),
                (physics, job.case, job.replica),
                (b.area_fraction, b.heavy_fraction, b.cell_size),
                &self.profile,
                self.collisions(quality, study, lz),
            )
        )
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
        let studies = self.studies();
        for (k, r) in self.reruns.iter().enumerate() {
            let at = format!("reruns[{k}]");
            let study = studies.iter().find(|s| s.name == r.study);
            check(
                &format!("{at}.study"),
                &r.study,
                study.is_some(),
                "main or the name of a control",
            )?;
            check(
                &format!("{at}.height"),
                r.height,
                study.is_some_and(|s| s.heights.contains(&r.height))
                    && self.reruns[..k]
                        .iter()
                        .all(|o| (o.study.as_str(), o.height) != (r.study.as_str(), r.height)),
                "one of the study's heights, each study and height once",
            )?;
            keys::WARMUP_FACTOR.check_at(&format!("{at}.warmup_factor"), r.warmup_factor)?;
        }
        for (k, study) in studies.iter().enumerate() {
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
        let (warm, sample) = scene.collisions(quality, study, study.heights[job.height]);
        warm + sample
    }

    fn job_key(scene: &Scene, quality: Quality, job: &Job) -> Option<String> {
        Some(scene.job_key(quality, job))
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene;
    use crate::target::Figure;

    fn scene_of(edit: impl Fn(&str) -> String) -> Scene {
        let path = scene::path(&scene::project_root(), "height_long");
        let text = scene::read(&path).unwrap();
        scene::parse(&edit(&text), &path).unwrap()
    }

    /// (study, height, ratio) of every job of replica 3 whose key differs
    /// between the committed scene edited by `before` and by `after`.
    fn changed_between(
        before: impl Fn(&str) -> String,
        after: impl Fn(&str) -> String,
    ) -> Vec<(String, f64, f64)> {
        let (a, b) = (scene_of(before), scene_of(after));
        let keys = |s: &Scene| -> Vec<String> {
            Height::<true>::jobs(s, Quality::Paper, 3)
                .iter()
                .map(|j| s.job_key(Quality::Paper, j))
                .collect()
        };
        let was = keys(&a);
        let studies = b.studies();
        Height::<true>::jobs(&b, Quality::Paper, 3)
            .iter()
            .zip(keys(&b))
            .filter(|(_, k)| !was.contains(k))
            .map(|(j, _)| {
                let s = &studies[j.study];
                (s.name.clone(), s.heights[j.height], s.ratios()[j.case])
            })
            .collect()
    }

    /// As [`changed_between`], from the committed scene to its edit.
    fn changed(edit: impl Fn(&str) -> String) -> Vec<(String, f64, f64)> {
        changed_between(|t| t.into(), edit)
    }

    #[test]
    fn a_rerun_changes_the_keys_of_its_point_alone() {
        let rerun = "reruns:\n  - study: maxwell\n    height: 32\n    warmup_factor: 4\n";
        let without = |t: &str| {
            assert!(t.contains(rerun), "the committed scene has no `{rerun}`");
            t.replace(rerun, "")
        };
        let m = |r| ("maxwell".to_string(), 32.0, r);
        assert_eq!(changed_between(without, |t| t.into()), [m(1.0), m(25.0)]);
    }

    #[test]
    fn a_new_control_or_height_leaves_the_other_keys_alone() {
        let control = "controls:\n  - name: extra\n    eta: 0.9\n    heights: [16]\n";
        for ((from, to), (study, lz)) in [
            (("controls:\n", control), ("extra", 16.0)),
            (
                (
                    "heights: [16, 32, 64, 128, 256]",
                    "heights: [16, 24, 32, 64, 128, 256]",
                ),
                ("main", 24.0),
            ),
        ] {
            let added: Vec<_> = [1.0, 5.0, 25.0].map(|r| (study.to_string(), lz, r)).into();
            assert_eq!(changed(|t| t.replace(from, to)), added, "{to}");
        }
    }

    #[test]
    fn what_decides_every_job_changes_every_key() {
        let all = Height::<true>::jobs(&scene_of(|t| t.into()), Quality::Paper, 3).len();
        for edit in [
            ("seed: 2007103206", "seed: 7"),
            ("area_fraction: 0.102265", "area_fraction: 0.1"),
            ("cell_size: 1.0", "cell_size: 1.5"),
            ("snapshot_interval: 1.0", "snapshot_interval: 2.0"),
            ("x_bins_per_diameter: 0.5", "x_bins_per_diameter: 1.0"),
            (
                "sample_collisions_per_disc: 12000",
                "sample_collisions_per_disc: 11000",
            ),
            ("mass_b: 5.0", "mass_b: 4.0"),
        ] {
            let n = changed(|t| {
                assert!(t.contains(edit.0), "{}", edit.0);
                t.replace(edit.0, edit.1)
            })
            .len();
            assert_eq!(n, all, "{edit:?}");
        }
    }
}
