//! Part 4, Haff's law. One species (both species of one mass) cooling in a
//! periodic box: `T^(-1/2)` grows linearly with slope `zeta0/(2 sqrt T0)`.

use super::Scene;
use super::periodic_box::{PeriodicBox, periodic_start};
use super::plot::{panel, point, series};
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::SpeciesEnergy;
use crate::models::kinetic_theory as theory;
use crate::output::{Mark, Note, Panel, Point, Statistic};
use crate::scene::keys::validation as keys;
use crate::scene::{FieldError, check};
use crate::seeds;
use crate::stats::{Estimate, MeanOfReplicas};
use anyhow::{Result, bail};
use serde::{Deserialize, Serialize};

/// One mass, restitution `eta`, from `T0 = 1`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct HaffPart {
    #[serde(rename = "box")]
    periodic: PeriodicBox,
    eta: f64,
    /// The mass of every disc.
    mass: f64,
    /// The fit window `[start, end]` in units of `zeta0 t`; the run ends
    /// at `end`.
    fit: [f64; 2],
    /// Snapshots of the temperature over `[0, end]`.
    samples: usize,
}

impl HaffPart {
    pub(super) fn validate(&self) -> Result<(), FieldError> {
        self.periodic.validate("haff.box")?;
        keys::ETA.check_at("haff.eta", self.eta)?;
        keys::HAFF_MASS.check(self.mass)?;
        check(
            "haff.fit",
            format!("{:?}", self.fit),
            self.fit[0] >= 0.0 && self.fit[0] < self.fit[1] && self.fit[1].is_finite(),
            "[start, end] with 0 <= start < end",
        )?;
        keys::HAFF_SAMPLES.check(self.samples)
    }

    /// Collisions of one run, estimated.
    pub(super) fn work(&self) -> u64 {
        // Collisions per disc to zeta0 t = end: (2 omega0/zeta0)
        // ln(1 + end/2), with omega0/zeta0 = 2/(1 - eta^2).
        let per_disc = 4.0 / (1.0 - self.eta * self.eta) * (1.0 + 0.5 * self.fit[1]).ln();
        (0.5 * per_disc * self.periodic.discs as f64).ceil() as u64
    }

    /// Haff's `zeta0` at `T0 = 1`.
    fn zeta0(&self) -> f64 {
        let n = self.periodic.discs as f64 / self.periodic.side().powi(2);
        theory::haff_zeta0(
            self.eta,
            n,
            1.0,
            theory::henderson_chi(self.periodic.area_fraction),
            1.0,
            self.mass,
        )
    }

    /// The time between snapshots.
    fn interval(&self, zeta0: f64) -> f64 {
        self.fit[1] / zeta0 / self.samples as f64
    }
}

/// The temperature at `k zeta0^-1 fit_end / samples`, k = 0..=samples.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct HaffRun {
    temperature: Vec<f64>,
}

impl HaffRun {
    /// Whether the run has the scene's snapshots.
    pub(super) fn fits(&self, h: &HaffPart) -> bool {
        self.temperature.len() == h.samples + 1
    }
}

pub(super) fn run(scene: &Scene, path: &[u64]) -> Result<HaffRun> {
    let h = &scene.haff;
    let cfg = h.periodic.config([h.mass; 2], h.eta);
    let mut sim = periodic_start(&cfg, 1.0, seeds::rng(scene.seed, path))?;
    let dt = h.interval(h.zeta0());
    let mut series = SpeciesEnergy::new(dt);
    // Half an interval past the last snapshot, so that round-off in the
    // sampling clock cannot drop it.
    sim.run(Stop::Time((h.samples as f64 + 0.5) * dt), &mut series)?;
    if series.series.len() < h.samples {
        bail!(
            "haff: {} snapshots for {} asked",
            series.series.len(),
            h.samples
        );
    }
    let mean =
        |e: [f64; 2]| (cfg.n[0] as f64 * e[0] + cfg.n[1] as f64 * e[1]) / cfg.n_total() as f64;
    let mut temperature = vec![1.0];
    temperature.extend(series.series[..h.samples].iter().map(|(_, e)| mean(*e)));
    Ok(HaffRun { temperature })
}

/// The fitted cooling rate against Haff's, the end temperature, and
/// panel (a).
pub(super) fn statistics(scene: &Scene, runs: &[&HaffRun], stats: &mut Vec<Statistic>) -> Panel {
    let h = &scene.haff;
    let zeta0 = h.zeta0();
    let dt = h.interval(zeta0);
    let fitted = zeta_ratio(h, zeta0, runs);
    stats.push(Statistic::new("haff.zeta0_theory", Estimate::exact(zeta0)));
    stats.push(Statistic::new(
        "haff.box_mean_free_paths",
        Estimate::exact(h.periodic.mean_free_paths()),
    ));
    stats.push(Statistic::new("haff.zeta_ratio", fitted).headline());
    let end_time = h.samples as f64 * dt;
    let mut end = MeanOfReplicas::new();
    for r in runs {
        end.push(r.temperature[h.samples] / theory::haff_temperature(end_time, 1.0, zeta0));
    }
    stats.push(Statistic::new("haff.end_temperature_ratio", end.estimate()));
    temperature_panel(h, zeta0, runs, fitted)
}

/// Each replica's least-squares slope of `T^(-1/2)` against `t` over the
/// fit window, against `T^(-1/2) = T0^(-1/2) (1 + zeta0 t/2)`'s slope
/// `zeta0/(2 sqrt T0)`, `T0 = 1`.
fn zeta_ratio(h: &HaffPart, zeta0: f64, runs: &[&HaffRun]) -> Estimate {
    let dt = h.interval(zeta0);
    let time = |k: usize| k as f64 * dt;
    let slope_theory = 0.5 * zeta0;
    let fit: Vec<usize> = (0..=h.samples)
        .filter(|&k| zeta0 * time(k) >= h.fit[0] - 1e-9)
        .collect();
    let mut ratio = MeanOfReplicas::new();
    for r in runs {
        let pts: Vec<(f64, f64)> = fit
            .iter()
            .map(|&k| (time(k), r.temperature[k].powf(-0.5)))
            .collect();
        ratio.push(slope(&pts) / slope_theory);
    }
    ratio.estimate()
}

/// The least-squares slope of `pts`.
fn slope(pts: &[(f64, f64)]) -> f64 {
    let m = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / m,
        pts.iter().map(|p| p.1).sum::<f64>() / m,
    );
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    sxy / sxx
}

/// Panel (a): the mean temperature against Haff's curve, with the fit.
fn temperature_panel(h: &HaffPart, zeta0: f64, runs: &[&HaffRun], fitted: Estimate) -> Panel {
    let dt = h.interval(zeta0);
    let measured: Vec<Point> = (0..=h.samples)
        .map(|k| {
            let mut t = MeanOfReplicas::new();
            for r in runs {
                t.push(r.temperature[k]);
            }
            point(zeta0 * (k as f64 * dt), t.estimate())
        })
        .collect();
    let curve: Vec<Point> = (0..=100)
        .map(|k| {
            let x = h.fit[1] * k as f64 / 100.0;
            Point::exact(x, theory::haff_temperature(x / zeta0, 1.0, zeta0))
        })
        .collect();
    Panel {
        notes: vec![Note {
            x: 0.35 * h.fit[1],
            y: 0.62,
            text: format!(
                "fit over ζ0 t in [{}, {}]: ζ/ζ0 = {:.4} ± {:.4}",
                h.fit[0], h.fit[1], fitted.value, fitted.stderr
            ),
            color: 0,
        }],
        ..panel(
            "a",
            format!(
                "(a) Haff's law, η = {}, {} discs, φ = {}",
                h.eta, h.periodic.discs, h.periodic.area_fraction
            ),
            ["ζ0 t", "T(t) / T0"],
            [(0.0, h.fit[1]), (0.0, 1.05)],
            vec![
                series("haff_theory", "T0 / (1 + ζ0 t/2)^2", 5, Mark::Solid, curve),
                series("haff_edmd", "event-driven", 0, Mark::Circle, measured),
            ],
        )
    }
}
