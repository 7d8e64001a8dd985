//! A picture of the system itself: one configuration of each box, drawn to
//! scale, discs coloured by species, walls marked, after the system has
//! reached its steady state (for the report and for readers new to the
//! paper). Its statistic is the segregation it shows: the fraction of the
//! heavy discs found in the central half of the box, against the fraction of
//! all discs found there (its value without segregation), over independent
//! replicas.

use crate::models::edmd::engine::Stop;
use crate::models::edmd::{Edmd, WallKind};
use crate::output::{FigureData, Legend, Mark, Panel, Point, Series, Statistic};
use crate::scene::event_driven::{NOMINAL_COLLISIONS_PER_SECOND, RunLengths, System, warmed_up};
use crate::scene::{ByQuality, FieldError, Physics, Quality, Validate, check};
use crate::seeds;
use crate::stats::MeanOfReplicas;
use crate::target::{Figure, scene_file};
use anyhow::Result;
use serde::{Deserialize, Serialize};

/// The `system` target. A replica index stands for one run of every box;
/// replica 0's configurations are the pictures.
pub(crate) struct SystemPicture;

/// What one run of one box contributes.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct BoxRun {
    /// Heavy discs in the central half of the box.
    heavy_in_central_half: u64,
    /// Discs of both species in the central half: what the heavy fraction
    /// would be without segregation.
    all_in_central_half: u64,
    /// The same at the end of the warm-up: the stationarity check compares
    /// the two.
    heavy_after_warmup: u64,
    /// Positions and species of every disc, kept for replica 0 only (the
    /// picture drawn).
    picture: Option<Vec<([f64; 2], u8)>>,
}

/// One replica index's record: a run of each box.
type Record = Vec<BoxRun>;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Scene {
    target: String,
    seed: u64,
    /// One heating case: `energy_ratios` must hold exactly one value.
    physics: Physics,
    wall: WallKind,
    boxes: Vec<System>,
    quality: ByQuality<RunLengths>,
}

impl Validate for Scene {
    fn validate(&self) -> Result<(), FieldError> {
        self.physics.validate("physics")?;
        check(
            "physics.energy_ratios",
            format!("{:?}", self.physics.energy_ratios),
            self.physics.energy_ratios.len() == 1,
            "a list of exactly one value",
        )?;
        check(
            "boxes",
            "[]",
            !self.boxes.is_empty(),
            "a non-empty list of boxes",
        )?;
        for (k, b) in self.boxes.iter().enumerate() {
            b.validate_at(&format!("boxes[{k}]"), &self.physics)?;
        }
        RunLengths::validate_all(&self.quality)
    }
}

scene_file!(Scene);

/// One run: box `bx` of replica `replica`.
pub struct Job {
    bx: usize,
    replica: u64,
}

impl Figure for SystemPicture {
    const ID: &'static str = "system";
    const DESCRIPTION: &'static str =
        "one steady-state configuration of each box, to scale (E_b/E_a = 25)";
    const WORK_PER_SECOND: f64 = NOMINAL_COLLISIONS_PER_SECOND;
    type Scene = Scene;
    type Job = Job;
    type Outcome = BoxRun;

    fn jobs(scene: &Scene, _: Quality, replica: u64) -> Vec<Job> {
        (0..scene.boxes.len())
            .map(|bx| Job { bx, replica })
            .collect()
    }

    /// The picture is the configuration after the warm-up and the "sample"
    /// collisions of the quality; the stationarity check compares the
    /// heavy share at the two ends of the sample collisions.
    fn work(scene: &Scene, quality: Quality, job: &Job) -> u64 {
        let (w, s) = scene.quality.get(quality).collisions(&scene.boxes[job.bx]);
        w + s
    }

    fn run(scene: &Scene, quality: Quality, job: &Job) -> Result<BoxRun> {
        let bx = &scene.boxes[job.bx];
        let cfg = bx.config(&scene.physics, scene.wall, scene.physics.energy_ratios[0]);
        let path = [job.bx as u64, job.replica];
        let (warm, more) = scene.quality.get(quality).collisions(bx);
        let mut sim = warmed_up(&cfg, seeds::rng(scene.seed, &path), warm)?;
        let central = |z: f64| (0.25 * bx.lz..=0.75 * bx.lz).contains(&z);
        let inside = |sim: &Edmd, species: &[u8]| {
            (0..sim.discs().len())
                .filter(|&i| {
                    species.contains(&sim.discs()[i].species) && central(sim.position(i)[1])
                })
                .count() as u64
        };
        let heavy_after_warmup = inside(&sim, &[1]);
        sim.run(Stop::Collisions(more), &mut ())?;
        sim.synchronise();
        let discs: Vec<([f64; 2], u8)> = (0..sim.discs().len())
            .map(|i| (sim.position(i), sim.discs()[i].species))
            .collect();
        Ok(BoxRun {
            heavy_in_central_half: inside(&sim, &[1]),
            all_in_central_half: inside(&sim, &[0, 1]),
            heavy_after_warmup,
            picture: (job.replica == 0).then_some(discs),
        })
    }

    fn finish(
        scene: &Scene,
        _: Quality,
        records: &[Record],
    ) -> Result<(Vec<Statistic>, FigureData)> {
        finish(scene, records)
    }
}

/// The statistics and the figure: each box's segregation statistics and its
/// picture, box by box.
fn finish(scene: &Scene, records: &[Record]) -> Result<(Vec<Statistic>, FigureData)> {
    let mut stats = Vec::new();
    let mut panels = Vec::new();
    for (b, bx) in scene.boxes.iter().enumerate() {
        stats.extend(box_statistics(records, b, bx));
        panels.push(box_panel(scene, records, b, bx));
    }
    Ok((
        stats,
        FigureData {
            target: SystemPicture::ID.into(),
            panels,
        },
    ))
}

/// The segregation statistics of box `b` (`bx`) over the replicas: the
/// heavy discs' and all discs' fractions in the central half, their
/// difference, and the heavy fraction's stationarity against the end of
/// the warm-up.
fn box_statistics(records: &[Record], b: usize, bx: &System) -> Vec<Statistic> {
    let share_of = |pick: fn(&BoxRun) -> u64| {
        let mut share = MeanOfReplicas::new();
        for r in records {
            share.push(pick(&r[b]) as f64 / bx.counts()[1] as f64);
        }
        share.estimate()
    };
    let share = share_of(|r| r.heavy_in_central_half);
    let total = (bx.counts()[0] + bx.counts()[1]) as f64;
    let fraction_of = |f: &dyn Fn(&BoxRun) -> f64| {
        let mut m = MeanOfReplicas::new();
        records.iter().for_each(|r| m.push(f(&r[b])));
        m.estimate()
    };
    let all = fraction_of(&|r| r.all_in_central_half as f64 / total);
    let heavy_n = bx.counts()[1] as f64;
    let excess = fraction_of(&|r| {
        r.heavy_in_central_half as f64 / heavy_n - r.all_in_central_half as f64 / total
    });
    let tag = format!("{}x{}", bx.lx, bx.lz);
    vec![
        Statistic::new(format!("heavy_fraction_in_central_half.{tag}"), share).headline(),
        Statistic::new(format!("all_fraction_in_central_half.{tag}"), all),
        Statistic::new(
            format!("heavy_fraction_minus_all_fraction_in_central_half.{tag}"),
            excess,
        )
        .headline(),
        Statistic::new(
            format!("stationarity_z.heavy_fraction_in_central_half.{tag}"),
            share_of(|r| r.heavy_after_warmup).stationarity_z(share),
        ),
    ]
}

/// The picture of box `b` (`bx`), to scale: replica 0's discs by species
/// and the two walls.
fn box_panel(scene: &Scene, records: &[Record], b: usize, bx: &System) -> Panel {
    let ratio = scene.physics.energy_ratios[0];
    // Replica 0 carries the picture; a replica set without it (the
    // jackknife's leave-one-out of replica 0, whose figure is not drawn)
    // has no discs to show.
    let picture = records
        .iter()
        .find_map(|r| r[b].picture.as_deref())
        .unwrap_or(&[]);
    let mut series = Vec::new();
    for (s, name) in [(0u8, "a (light)"), (1, "b (heavy, m_b = 5 m_a)")] {
        series.push(
            Series::new(
                format!("species_{}", if s == 0 { "a" } else { "b" }),
                format!("species {name}"),
                s as usize,
                Mark::Disc,
                picture
                    .iter()
                    .filter(|(_, sp)| *sp == s)
                    .map(|(r, _)| Point::exact(r[0], r[1]))
                    .collect(),
            )
            .case(ratio),
        );
    }
    for (k, z) in [0.0, bx.lz].into_iter().enumerate() {
        series.push(
            Series::new(
                "wall",
                (k == 0).then(|| format!("{} thermal walls", scene.wall.name())),
                5,
                Mark::Solid,
                Point::curve(&[0.0, bx.lx], |_| z),
            )
            .case(ratio),
        );
    }
    Panel {
        id: ["a", "b", "c", "d"][b.min(3)].into(),
        title: format!(
            "{} x {} box, {} discs, E_b/E_a = {ratio}",
            bx.lx,
            bx.lz,
            bx.n_total()
        ),
        x_label: "x / d (periodic)".into(),
        y_label: "z / d".into(),
        x_log: false,
        y_log: false,
        x_range: (0.0, bx.lx),
        y_range: (-0.5, bx.lz + 0.5),
        series,
        notes: Vec::new(),
        legend: Legend::Right,
        equal_aspect: true,
    }
}
