//! The box-height study the paper leaves open ("It is straightforward to
//! simulate substantially taller systems"): centre and bulk gamma, and the
//! heavy discs' share of the central half, for boxes of growing height at
//! one area fraction, against the homogeneous-cooling gamma of kinetic
//! theory (CONVENTIONS.md, "The box-height study"). Each (height, heating
//! case) is the ratio-profile run of Figs. 1-2 in its own box, its warm-up
//! scaled with the square of the height.

use super::ratio_profiles::{ProfileRecord, ProfileRun, case_of, count, profile_run};
use crate::models::edmd::WallKind;
use crate::models::edmd::observers::profile;
use crate::models::kinetic_theory::{self as theory, Mixture2d};
use crate::output::{
    FigureData, Geometry, Legend, Mark, Panel, Point, Series, Statistic, geometry,
};
use crate::scene::event_driven::{NOMINAL_COLLISIONS_PER_SECOND, RunLengths, Sampling, System};
use crate::scene::{ByQuality, FieldError, Physics, Quality, Validate, check};
use crate::seeds;
use crate::stats::{Estimate, RatioOfReplicaMeans};
use crate::target::{Figure, scene_file};
use anyhow::{Result, anyhow};
use serde::Deserialize;

/// The target.
pub(crate) struct Height;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Scene {
    target: String,
    seed: u64,
    physics: Physics,
    boxes: Boxes,
    wall: WallKind,
    profile: HeightProfile,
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
}

impl Scene {
    fn system(&self, k: usize) -> System {
        let b = &self.boxes;
        System {
            lx: b.lx,
            lz: b.heights[k],
            n_per_species: None,
            area_fraction: Some(b.area_fraction),
            heavy_fraction: b.heavy_fraction,
            cell_size: b.cell_size,
        }
    }

    fn bins(&self, k: usize) -> usize {
        (self.boxes.heights[k] * self.profile.bins_per_diameter).round() as usize
    }

    /// The Garzó-Dufty homogeneous-cooling gamma of the boxes' mixture (the
    /// same for every height: the area fraction and composition are fixed).
    fn cooling_gamma(&self) -> Result<f64> {
        let sys = self.system(0);
        let [a, b] = sys.counts();
        let area = sys.lx * sys.lz;
        let m = self.physics.mixture(1.0);
        let mix = Mixture2d {
            density: [a as f64 / area, b as f64 / area],
            mass: m.mass,
            diameter: 1.0,
            chi: theory::henderson_chi(self.boxes.area_fraction),
            eta: m.eta,
        };
        theory::hcs_gamma(&mix).ok_or_else(|| anyhow!("no root of zeta_a = zeta_b for {mix:?}"))
    }
}

impl Validate for Scene {
    fn validate(&self) -> Result<(), FieldError> {
        self.physics.validate("physics")?;
        let b = &self.boxes;
        check(
            "boxes.heights",
            format!("{:?}", b.heights),
            !b.heights.is_empty()
                && b.heights
                    .iter()
                    .all(|h| h.is_finite() && (4.0..=1e5).contains(h))
                && b.heights.windows(2).all(|w| w[0] < w[1]),
            "a non-empty, strictly increasing list of heights from 4 to 1e5 diameters",
        )?;
        check(
            "profile.bins_per_diameter",
            self.profile.bins_per_diameter,
            self.profile.bins_per_diameter.is_finite() && self.profile.bins_per_diameter > 0.0,
            "(0, inf)",
        )?;
        for k in 0..b.heights.len() {
            // The box fields are checked as a `system` block would be, and
            // reported under `boxes`.
            self.system(k).validate(&self.physics).map_err(|e| {
                FieldError::new(
                    if e.field == "system.lz" {
                        "boxes.heights".to_string()
                    } else {
                        e.field.replacen("system.", "boxes.", 1)
                    },
                    format!("{} (height {})", e.value, b.heights[k]),
                    e.allowed,
                )
            })?;
            check(
                "profile.bins_per_diameter",
                format!(
                    "{} ({} bins in height {})",
                    self.profile.bins_per_diameter,
                    self.bins(k),
                    b.heights[k]
                ),
                (8..=100_000).contains(&self.bins(k)),
                "values giving 8 to 1e5 bins in every box",
            )?;
        }
        check(
            "boxes",
            "the mixture of the boxes",
            self.cooling_gamma().is_ok(),
            "a mixture whose cooling rates balance at some gamma (Garzó-Dufty)",
        )?;
        RunLengths::validate_all(&self.quality)
    }
}

scene_file!(Scene);

/// One run: height `height`, heating case `case`, replica `replica`.
pub(crate) struct Job {
    height: usize,
    case: usize,
    replica: u64,
}

/// Estimates of one (height, case).
struct Point3 {
    centre: Estimate,
    bulk: Estimate,
    share: Estimate,
}

/// The heavy discs' share of the discs found in the central half of each
/// replica's profile, as a ratio of replica means (without segregation it
/// is the mixture's heavy fraction).
fn heavy_share(profiles: &[ProfileRecord], lz: f64) -> Estimate {
    let bins = profiles[0].bins();
    let ks = profile::central_half_bins(lz, bins);
    RatioOfReplicaMeans::of(profiles.iter().map(|p| {
        let b = count(p, 1, &ks);
        (b, count(p, 0, &ks) + b)
    }))
}

fn estimates(profiles: &[ProfileRecord], lz: f64) -> Point3 {
    let refs: Vec<_> = profiles.iter().collect();
    let case = case_of(&refs, lz);
    Point3 {
        centre: case.centre_gamma,
        bulk: case.bulk_gamma,
        share: heavy_share(profiles, lz),
    }
}

impl Figure for Height {
    const ID: &'static str = "height";
    const DESCRIPTION: &'static str =
        "centre and bulk gamma against the box height at one area fraction (event-driven)";
    const WORK_PER_SECOND: f64 = NOMINAL_COLLISIONS_PER_SECOND;
    type Scene = Scene;
    type Job = Job;
    type Outcome = ProfileRun;

    fn jobs(scene: &Scene, _: Quality, replica: u64) -> Vec<Job> {
        let cases = scene.physics.energy_ratios.len();
        (0..scene.boxes.heights.len())
            .flat_map(|height| {
                (0..cases).map(move |case| Job {
                    height,
                    case,
                    replica,
                })
            })
            .collect()
    }

    fn work(scene: &Scene, quality: Quality, job: &Job) -> u64 {
        let (warm, sample) = scene
            .quality
            .get(quality)
            .collisions(&scene.system(job.height));
        warm + sample
    }

    fn run(scene: &Scene, quality: Quality, job: &Job) -> Result<ProfileRun> {
        let system = scene.system(job.height);
        let cfg = system.config(
            &scene.physics,
            scene.wall,
            scene.physics.energy_ratios[job.case],
        );
        // The height itself, not its index, keys the stream: a run of one
        // more height shares no stream with the committed ones.
        let path = [
            scene.boxes.heights[job.height].to_bits(),
            job.case as u64,
            job.replica,
        ];
        profile_run(
            &cfg,
            seeds::rng(scene.seed, &path),
            scene.quality.get(quality).collisions(&system),
            scene.bins(job.height),
            Sampling::TimeAverage,
        )
    }

    fn finish(
        scene: &Scene,
        _: Quality,
        records: &[Vec<ProfileRun>],
    ) -> Result<(Vec<Statistic>, FigureData)> {
        finish(scene, records)
    }

    fn geometry(scene: &Scene) -> Geometry {
        geometry([
            ("lx", scene.boxes.lx.into()),
            ("heights", scene.boxes.heights.clone().into()),
            ("energy_ratios", scene.physics.energy_ratios.clone().into()),
        ])
    }
}

fn finish(scene: &Scene, records: &[Vec<ProfileRun>]) -> Result<(Vec<Statistic>, FigureData)> {
    let ratios = &scene.physics.energy_ratios;
    let heights = &scene.boxes.heights;
    let at = |k: usize, c: usize| k * ratios.len() + c;
    let hcs = scene.cooling_gamma()?;
    let mut stats =
        vec![Statistic::new("cooling_gamma_garzo_dufty", Estimate::exact(hcs)).headline()];
    // points[k][c]: whole window; halves[h][k][c]: each half.
    let mut points: Vec<Vec<Point3>> = Vec::new();
    for (k, &lz) in heights.iter().enumerate() {
        let [na, nb] = scene.system(k).counts();
        let heavy_fraction = nb as f64 / (na + nb) as f64;
        let mut row = Vec::new();
        for (c, &r) in ratios.iter().enumerate() {
            let pick = |f: &dyn Fn(&ProfileRun) -> ProfileRecord| {
                records
                    .iter()
                    .map(|rec| f(&rec[at(k, c)]))
                    .collect::<Vec<_>>()
            };
            let whole = estimates(&pick(&|r| r.whole()), lz);
            let [h1, h2] = [0, 1].map(|h| estimates(&pick(&|r| r.halves[h].clone()), lz));
            let tag = format!("lz_{lz}.ratio_{r}");
            stats.push(Statistic::new(format!("centre_gamma.{tag}"), whole.centre).headline());
            stats.push(Statistic::new(format!("bulk_gamma.{tag}"), whole.bulk).headline());
            stats.push(
                Statistic::new(format!("heavy_share_of_central_half.{tag}"), whole.share)
                    .headline(),
            );
            stats.push(Statistic::new(
                format!("heavy_share_of_central_half_minus_mixture.{tag}"),
                Estimate {
                    value: whole.share.value - heavy_fraction,
                    stderr: whole.share.stderr,
                },
            ));
            for (name, a, b) in [
                ("centre_gamma", h1.centre, h2.centre),
                ("bulk_gamma", h1.bulk, h2.bulk),
                ("heavy_share_of_central_half", h1.share, h2.share),
            ] {
                stats.push(Statistic::new(
                    format!("stationarity_z.{name}.{tag}"),
                    a.stationarity_z(b),
                ));
            }
            row.push(whole);
        }
        if ratios.len() > 1 {
            let spread = row[ratios.len() - 1].centre.minus(row[0].centre);
            stats.push(
                Statistic::new(
                    format!(
                        "centre_gamma_spread.lz_{lz}.ratio_{}_minus_ratio_{}",
                        ratios[ratios.len() - 1],
                        ratios[0]
                    ),
                    spread,
                )
                .headline(),
            );
        }
        points.push(row);
    }
    Ok((stats, figure(scene, &points, hcs)))
}

/// The caption convention of Figs. 1, 2 and 4 for the heating cases' lines:
/// `E_a = E_b` dotted, `E_b/5` solid, `E_b/25` dashed.
const LINES: [Mark; 3] = [Mark::Dotted, Mark::Solid, Mark::Dashed];
const SYMBOLS: [Mark; 3] = [Mark::Circle, Mark::Cross, Mark::Square];

fn figure(scene: &Scene, points: &[Vec<Point3>], hcs: f64) -> FigureData {
    let ratios = &scene.physics.energy_ratios;
    let heights = &scene.boxes.heights;
    let h_hi = heights[heights.len() - 1];
    // Linear in Lz: a log axis over less than a decade would carry one tick.
    let x_range = (0.0, h_hi * 1.08);
    let flat = |name: &str, y: f64, label: &str| Series {
        name: name.into(),
        label: Some(label.into()),
        e_ratio: f64::NAN,
        color: 5,
        mark: Mark::Thin,
        join: None,
        points: [x_range.0, x_range.1]
            .iter()
            .map(|&x| Point { x, y, y_err: 0.0 })
            .collect(),
    };
    let panel = |id: &str,
                 title: &str,
                 y_label: &str,
                 pick: &dyn Fn(&Point3) -> Estimate,
                 extra: Option<Series>| {
        let mut series: Vec<Series> = ratios
            .iter()
            .enumerate()
            .map(|(c, &r)| Series {
                name: format!("{id}_ratio_{r}"),
                label: Some(format!("E_b/E_a = {r}")),
                e_ratio: r,
                color: c,
                mark: SYMBOLS[c % 3],
                join: Some(LINES[c % 3]),
                points: heights
                    .iter()
                    .zip(points)
                    .map(|(&x, row)| {
                        let e = pick(&row[c]);
                        Point {
                            x,
                            y: e.value,
                            y_err: e.stderr,
                        }
                    })
                    .collect(),
            })
            .collect();
        series.extend(extra);
        let (lo, hi) = series
            .iter()
            .flat_map(|s| s.points.iter())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.y - p.y_err), b.max(p.y + p.y_err))
            });
        let pad = 0.1 * (hi - lo).max(0.01);
        Panel {
            id: id.into(),
            title: title.into(),
            x_label: "box height Lz / d".into(),
            y_label: y_label.into(),
            x_log: false,
            x_range,
            y_range: (lo - pad, hi + pad),
            series,
            notes: Vec::new(),
            legend: Legend::Right,
            equal_aspect: false,
        }
    };
    let phi = scene.boxes.area_fraction;
    let reference = || {
        Some(flat(
            "cooling_gamma",
            hcs,
            "homogeneous cooling (Garzó-Dufty)",
        ))
    };
    let last = ratios.len() - 1;
    let spread = Panel {
        id: "d".into(),
        title: format!(
            "(d) centre gamma, E_b/E_a = {} minus {}",
            ratios[last], ratios[0]
        ),
        x_label: "box height Lz / d".into(),
        y_label: "difference of γ".into(),
        x_log: false,
        x_range,
        y_range: {
            let ds: Vec<Estimate> = points
                .iter()
                .map(|row| row[last].centre.minus(row[0].centre))
                .collect();
            let (lo, hi) = ds.iter().fold((0.0f64, 0.0f64), |(a, b), d| {
                (a.min(d.value - d.stderr), b.max(d.value + d.stderr))
            });
            let pad = 0.1 * (hi - lo).max(0.01);
            (lo - pad, hi + pad)
        },
        series: vec![
            Series {
                name: "centre_gamma_spread".into(),
                label: Some("difference, ± 1 standard error".into()),
                e_ratio: f64::NAN,
                color: 5,
                mark: Mark::Circle,
                join: Some(Mark::Thin),
                points: heights
                    .iter()
                    .zip(points)
                    .map(|(&x, row)| {
                        let d = row[last].centre.minus(row[0].centre);
                        Point {
                            x,
                            y: d.value,
                            y_err: d.stderr,
                        }
                    })
                    .collect(),
            },
            flat("zero", 0.0, "no dependence on the heating"),
        ],
        notes: Vec::new(),
        legend: Legend::Right,
        equal_aspect: false,
    };
    FigureData {
        target: Height::ID.into(),
        panels: vec![
            panel(
                "a",
                &format!("(a) centre gamma (|z - Lz/2| ≤ 2 d), area fraction {phi}"),
                "γ = T_a / T_b",
                &|p| p.centre,
                reference(),
            ),
            panel(
                "b",
                "(b) bulk gamma (central half)",
                "γ = T_a / T_b",
                &|p| p.bulk,
                reference(),
            ),
            panel(
                "c",
                "(c) heavy discs' share of the central half",
                "N_b / N in the central half",
                &|p| p.share,
                Some(flat(
                    "no_segregation",
                    {
                        let [a, b] = scene.system(0).counts();
                        b as f64 / (a + b) as f64
                    },
                    "without segregation",
                )),
            ),
            spread,
        ],
    }
}
