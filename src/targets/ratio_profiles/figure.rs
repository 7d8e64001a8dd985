//! The ratio-profile panels: one row a wall form, gamma(z) then
//! n_a/n_b(z), each with the species' own profiles exported beside it.

use super::Scene;
use super::statistics::Estimates;
use crate::models::edmd::observers::ProfileSums;
use crate::output::{FigureData, Legend, Mark, Panel, Point, Series};

/// The figure: for each wall form, a gamma(z) panel and an n_a/n_b(z) panel,
/// one line a heating case, with the species' own profiles exported beside.
pub(super) fn figure(scene: &Scene, est: &Estimates, id: &str) -> FigureData {
    let centres = ProfileSums::new(scene.system.lz, scene.profile.bins as usize).centres();
    let letters = "abcdefghijklmnopqrstuvwxyz";
    let mut panels = Vec::new();
    // One row of panels a wall form, gamma(z) then n_a/n_b(z).
    for (w, &wall) in scene.walls.iter().enumerate() {
        for (temperature, title, ylabel, legend) in [
            (
                true,
                "temperature ratio",
                "γ(z) = T_a / T_b",
                Legend::LowerMiddle,
            ),
            (
                false,
                "number density ratio",
                "n_a(z) / n_b(z)",
                Legend::UpperMiddle,
            ),
        ] {
            let mut series = ratio_series(scene, est, w, temperature, &centres);
            let (lo, hi) = value_range(&series);
            series.extend(species_series(scene, est, w, temperature, &centres));
            let pad = 0.05 * (hi - lo);
            let letter = &letters[panels.len()..panels.len() + 1];
            panels.push(Panel {
                id: letter.into(),
                title: format!(
                    "({letter}) {title}, {} walls{}, {} x {} box",
                    wall.name(),
                    if w == 0 { "" } else { " (variant)" },
                    scene.system.lx,
                    scene.system.lz
                ),
                x_label: "z / d".into(),
                y_label: ylabel.into(),
                x_log: false,
                y_log: false,
                x_range: (0.0, scene.system.lz),
                y_range: (lo - pad, hi + 3.0 * pad),
                series,
                notes: Vec::new(),
                legend,
                equal_aspect: false,
            });
        }
    }
    FigureData {
        target: id.into(),
        panels,
    }
}

/// The caption's line style of heating case `r` among `ratios`:
/// E_b/E_a = 1 dotted, 5 solid, 25 dashed (other cases cycle through them).
fn line_style(ratios: &[f64], r: f64) -> Mark {
    match r {
        1.0 => Mark::Dotted,
        5.0 => Mark::Solid,
        25.0 => Mark::Dashed,
        _ => [Mark::Dotted, Mark::Solid, Mark::Dashed]
            [ratios.iter().position(|&x| x == r).unwrap_or(0) % 3],
    }
}

/// The drawn series of wall form `w`, one per heating case: gamma(z) (with
/// `temperature`) or n_a/n_b(z) at the bin centres.
fn ratio_series(
    scene: &Scene,
    est: &Estimates,
    w: usize,
    temperature: bool,
    centres: &[f64],
) -> Vec<Series> {
    let ratios = &scene.physics.energy_ratios;
    let wall = scene.walls[w];
    ratios
        .iter()
        .enumerate()
        .map(|(c, &r)| {
            let k = est.case(w, c);
            let est = if temperature {
                &k.gamma
            } else {
                &k.density_ratio
            };
            let points: Vec<Point> = centres
                .iter()
                .zip(est)
                .map(|(&x, &e)| Point::new(x, e))
                .collect();
            Series::new(
                format!("{}_walls", wall.name()),
                format!("E_b/E_a = {r}"),
                c,
                line_style(ratios, r),
                points,
            )
            .case(r)
        })
        .collect()
}

/// The lowest and highest value of `series` with its error bar.
fn value_range(series: &[Series]) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for p in series.iter().flat_map(|s| &s.points) {
        lo = lo.min(p.y - p.y_err);
        hi = hi.max(p.y + p.y_err);
    }
    (lo, hi)
}

/// The species' own profiles behind the ratio of wall form `w`, exported,
/// not drawn: T_s(z) (with `temperature`), or n_s(z) in discs per unit area.
fn species_series(
    scene: &Scene,
    est: &Estimates,
    w: usize,
    temperature: bool,
    centres: &[f64],
) -> Vec<Series> {
    let wall = scene.walls[w];
    let counts = scene.system.counts();
    let bin_area = scene.system.lx * scene.system.lz / centres.len() as f64;
    let mut series = Vec::new();
    for (c, &r) in scene.physics.energy_ratios.iter().enumerate() {
        let k = est.case(w, c);
        for (s, sp) in [(0, "a"), (1, "b")] {
            let (name, scale, est) = if temperature {
                (format!("T_{sp}"), 1.0, &k.temperature[s])
            } else {
                (
                    format!("n_{sp}"),
                    counts[s] as f64 / bin_area,
                    &k.bin_share[s],
                )
            };
            series.push(
                Series::new(
                    format!("{name}.{}_walls", wall.name()),
                    None,
                    c,
                    Mark::Data,
                    centres
                        .iter()
                        .zip(est)
                        .map(|(&x, e)| Point::new(x, e.scaled(scale)))
                        .collect(),
                )
                .case(r),
            );
        }
    }
    series
}
