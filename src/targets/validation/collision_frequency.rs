//! Part 3, collision frequency. Elastic discs in a periodic box collide at
//! the Enskog rate with Henderson's contact value, each replica against its
//! own species temperatures.

use super::periodic_box::{PeriodicBox, periodic_start};
use super::{Lengths, SPECIES, Scene, pair_collisions};
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::{CollisionCount, SpeciesEnergy};
use crate::models::kinetic_theory as theory;
use crate::output::Statistic;
use crate::scene::FieldError;
use crate::scene::keys::{common, validation as keys};
use crate::seeds;
use crate::stats::{Estimate, MeanOfReplicas};
use anyhow::{Result, bail};
use serde::{Deserialize, Serialize};

/// Elastic discs at the mean energy `temperature`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FrequencyPart {
    #[serde(rename = "box")]
    periodic: PeriodicBox,
    temperature: f64,
    /// Time between the snapshots of the species temperatures.
    sample_interval: f64,
}

impl FrequencyPart {
    pub(super) fn validate(&self) -> Result<(), FieldError> {
        self.periodic.validate("collision_frequency.box")?;
        keys::TEMPERATURE.check(self.temperature)?;
        common::SAMPLE_INTERVAL
            .check_at("collision_frequency.sample_interval", self.sample_interval)
    }

    /// Collisions of one run.
    pub(super) fn work(&self, q: &Lengths) -> u64 {
        pair_collisions(
            q.warmup_collisions_per_disc + q.sample_frequency_collisions_per_disc,
            self.periodic.discs,
        )
    }
}

/// One run's sums.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct FrequencyRun {
    /// Collisions suffered by the discs of each species.
    suffered: [u64; 2],
    duration: f64,
    /// The species' mean energies, averaged over snapshots.
    temperature: [f64; 2],
}

pub(super) fn run(scene: &Scene, q: &Lengths, path: &[u64]) -> Result<FrequencyRun> {
    let f = &scene.collision_frequency;
    let cfg = f.periodic.config(scene.mass(), 1.0);
    let n = cfg.n_total();
    let mut sim = periodic_start(&cfg, f.temperature, seeds::rng(scene.seed, path))?;
    sim.run(
        Stop::Collisions(pair_collisions(q.warmup_collisions_per_disc, n)),
        &mut (),
    )?;
    let t0 = sim.time();
    let mut obs = (
        CollisionCount::default(),
        SpeciesEnergy::new(f.sample_interval),
    );
    sim.run(
        Stop::Collisions(pair_collisions(q.sample_frequency_collisions_per_disc, n)),
        &mut obs,
    )?;
    let (count, series) = obs;
    if series.series.is_empty() {
        bail!("collision_frequency: no snapshot in the run (raise its length)");
    }
    let mut temperature = [0.0; 2];
    for (_, e) in &series.series {
        temperature[0] += e[0];
        temperature[1] += e[1];
    }
    let k = series.series.len() as f64;
    Ok(FrequencyRun {
        suffered: [count.suffered_by(0), count.suffered_by(1)],
        duration: sim.time() - t0,
        temperature: [temperature[0] / k, temperature[1] / k],
    })
}

/// The measured and the Enskog frequencies and their ratio, per species.
pub(super) fn statistics(scene: &Scene, runs: &[&FrequencyRun], stats: &mut Vec<Statistic>) {
    let f = &scene.collision_frequency;
    let mix = f.periodic.mixture(scene.mass(), 1.0);
    let cfg = f.periodic.config(scene.mass(), 1.0);
    stats.push(Statistic::new(
        "collision_frequency.chi_henderson",
        Estimate::exact(mix.chi),
    ));
    for (s, name) in SPECIES.iter().enumerate() {
        let (mut measured, mut predicted, mut ratio) = (
            MeanOfReplicas::new(),
            MeanOfReplicas::new(),
            MeanOfReplicas::new(),
        );
        for r in runs {
            // Each replica against Enskog at its own species temperatures.
            let omega = r.suffered[s] as f64 / (cfg.n[s] as f64 * r.duration);
            let enskog = theory::enskog_collision_frequency(&mix, s, r.temperature);
            measured.push(omega);
            predicted.push(enskog);
            ratio.push(omega / enskog);
        }
        stats.push(Statistic::new(
            format!("collision_frequency.omega.{name}"),
            measured.estimate(),
        ));
        stats.push(Statistic::new(
            format!("collision_frequency.omega_enskog.{name}"),
            predicted.estimate(),
        ));
        stats.push(
            Statistic::new(
                format!("collision_frequency.ratio_to_enskog.{name}"),
                ratio.estimate(),
            )
            .headline(),
        );
    }
}
