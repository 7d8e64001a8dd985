//! A picture of the system itself: one configuration of each box, drawn to
//! scale, discs coloured by species, walls marked, after the system has
//! reached its steady state (for the report and for readers new to the
//! paper). Its statistic is the segregation it shows: the share of heavy
//! discs in the central half of the box, over independent replicas.

use super::profiles::{NOMINAL_COLLISIONS_PER_SECOND, Settings, System, warmed_up};
use crate::models::edmd::WallKind;
use crate::output::{FigureData, Legend, Mark, Panel, Point, Series, Statistic};
use crate::registry::{self, Cost, RunContext, Target, TargetOutput};
use crate::scene::{self, FieldError, Physics, Profiles, SceneError, Validate, check};
use crate::seeds;
use crate::stats::MeanOfReplicas;
use anyhow::Result;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::ops::Range;
use std::path::Path;

/// The registry entry. A replica index stands for one run of every box;
/// replica 0's configurations are the pictures.
pub const TARGET: Target = Target {
    id: "system",
    description: "one steady-state configuration of each box, to scale (E_b/E_a = 25)",
    replicas: registry::replicas_of::<Scene>,
    simulate: |ctx, range| registry::encode(simulate(ctx, range)?),
    finish: |ctx, records| finish(ctx, &registry::decode(records)?),
    cost,
};

/// What one run of one box contributes.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct BoxRun {
    /// Heavy discs in the central half of the box.
    heavy_in_central_half: u64,
    /// Positions and species of every disc, kept for replica 0 only (the
    /// picture drawn).
    picture: Option<Vec<([f64; 2], u8)>>,
}

/// One replica index's record: a run of each box.
type Record = Vec<BoxRun>;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Scene {
    target: String,
    seed: u64,
    /// One heating case: `energy_ratios` must hold exactly one value.
    physics: Physics,
    wall: WallKind,
    boxes: Vec<System>,
    quality: Profiles<Settings>,
}

impl Validate for Scene {
    fn validate(&self) -> Result<(), FieldError> {
        check("target", &self.target, self.target == "system", "`system`")?;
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
        for b in &self.boxes {
            b.validate(&self.physics)?;
        }
        Settings::validate(&self.quality)
    }
}

fn cost(text: &str, path: &Path, quality: scene::Quality) -> Result<Cost, SceneError> {
    let scene: Scene = scene::parse(text, path)?;
    let q = scene.quality.get(quality);
    let collisions: u64 = scene
        .boxes
        .iter()
        .map(|b| {
            let (w, s) = q.collisions(2.0 * b.n_per_species as f64);
            (w + s) * q.replicas
        })
        .sum();
    Ok(Cost {
        core_seconds: collisions as f64 / NOMINAL_COLLISIONS_PER_SECOND,
    })
}

fn simulate(ctx: &RunContext, replicas: Range<u64>) -> Result<Vec<Record>> {
    let scene: Scene = scene::parse(&ctx.scene_text, &ctx.scene_file)?;
    let q = scene.quality.get(ctx.quality);
    let ratio = scene.physics.energy_ratios[0];
    let jobs: Vec<(usize, u64)> = replicas
        .clone()
        .flat_map(|r| (0..scene.boxes.len()).map(move |b| (b, r)))
        .collect();
    // The picture is the configuration after the warm-up and the "sample"
    // collisions of the quality profile.
    let warm = |b: usize| {
        let (w, s) = q.collisions(2.0 * scene.boxes[b].n_per_species as f64);
        w + s
    };
    ctx.progress
        .set_length(jobs.iter().map(|&(b, _)| warm(b)).sum());
    let runs: Vec<BoxRun> = jobs
        .par_iter()
        .map(|&(b, r)| -> Result<BoxRun> {
            let bx = &scene.boxes[b];
            let cfg = bx.config(&scene.physics, scene.wall, ratio);
            let mut sim = warmed_up(&cfg, seeds::rng(scene.seed, &[b as u64, r]), warm(b))?;
            sim.synchronise();
            ctx.progress.inc(warm(b));
            let discs: Vec<([f64; 2], u8)> = (0..sim.discs().len())
                .map(|i| (sim.position(i), sim.discs()[i].species))
                .collect();
            let central = |z: f64| (0.25 * bx.lz..=0.75 * bx.lz).contains(&z);
            Ok(BoxRun {
                heavy_in_central_half: discs
                    .iter()
                    .filter(|(p, s)| *s == 1 && central(p[1]))
                    .count() as u64,
                picture: (r == 0).then_some(discs),
            })
        })
        .collect::<Result<_>>()?;
    Ok(registry::by_replica(
        &runs,
        (replicas.end - replicas.start) as usize,
    ))
}

fn finish(ctx: &RunContext, records: &[Record]) -> Result<TargetOutput> {
    let scene: Scene = scene::parse(&ctx.scene_text, &ctx.scene_file)?;
    let ratio = scene.physics.energy_ratios[0];
    let mut stats = Vec::new();
    let mut panels = Vec::new();
    for (b, bx) in scene.boxes.iter().enumerate() {
        let mut share = MeanOfReplicas::new();
        for r in records {
            share.push(r[b].heavy_in_central_half as f64 / bx.n_per_species as f64);
        }
        let picture = records[0][b]
            .picture
            .as_deref()
            .ok_or_else(|| anyhow::anyhow!("replica 0 of box {b} carries no picture"))?;
        let tag = format!("{}x{}", bx.lx, bx.lz);
        stats.push(
            Statistic::new(
                format!("heavy_share_in_central_half.{tag}"),
                share.estimate(),
            )
            .headline(),
        );
        let mut series = Vec::new();
        for (s, name) in [(0u8, "a (light)"), (1, "b (heavy, m_b = 5 m_a)")] {
            series.push(Series {
                name: format!("species_{}", if s == 0 { "a" } else { "b" }),
                label: Some(format!("species {name}")),
                e_ratio: ratio,
                color: s as usize,
                mark: Mark::Disc,
                points: picture
                    .iter()
                    .filter(|(_, sp)| *sp == s)
                    .map(|(r, _)| Point {
                        x: r[0],
                        y: r[1],
                        y_err: 0.0,
                    })
                    .collect(),
            });
        }
        for (k, z) in [0.0, bx.lz].into_iter().enumerate() {
            series.push(Series {
                name: "wall".into(),
                label: (k == 0).then(|| format!("{} thermal walls", scene.wall.name())),
                e_ratio: ratio,
                color: 5,
                mark: Mark::Solid,
                points: vec![
                    Point {
                        x: 0.0,
                        y: z,
                        y_err: 0.0,
                    },
                    Point {
                        x: bx.lx,
                        y: z,
                        y_err: 0.0,
                    },
                ],
            });
        }
        panels.push(Panel {
            id: ["a", "b", "c", "d"][b.min(3)].into(),
            title: format!(
                "{} x {} box, {} discs, E_b/E_a = {ratio}",
                bx.lx,
                bx.lz,
                2 * bx.n_per_species
            ),
            x_label: "x / d (periodic)".into(),
            y_label: "z / d".into(),
            x_log: false,
            x_range: (0.0, bx.lx),
            y_range: (-0.5, bx.lz + 0.5),
            series,
            notes: Vec::new(),
            legend: Legend::UpperRight,
            equal_aspect: true,
        });
    }
    Ok(TargetOutput::new(
        TARGET.id,
        ctx.quality,
        scene.seed,
        stats,
        FigureData {
            target: TARGET.id.into(),
            panels,
        },
    ))
}
