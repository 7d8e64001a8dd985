//! The ratio-profile panels: one row a wall form, gamma(z) then
//! n_a/n_b(z), each with the species' own profiles exported beside it.

use super::Scene;
use super::statistics::Estimates;
use crate::models::edmd::observers::ProfileSums;
use crate::output::{FigureData, Legend, Mark, Panel, Point, Series};

pub(super) fn figure(scene: &Scene, est: &Estimates, id: &str) -> FigureData {
    let ratios = &scene.physics.energy_ratios;
    let centres = ProfileSums::new(scene.system.lz, scene.profile.bins as usize).centres();
    // One row of panels a wall form, gamma(z) then n_a/n_b(z); within a
    // panel the caption's line styles: E_b/E_a = 1 dotted, 5 solid, 25
    // dashed (other cases cycle through them).
    let style = |r: f64| match r {
        1.0 => Mark::Dotted,
        5.0 => Mark::Solid,
        25.0 => Mark::Dashed,
        _ => [Mark::Dotted, Mark::Solid, Mark::Dashed]
            [ratios.iter().position(|&x| x == r).unwrap_or(0) % 3],
    };
    let letters = "abcdefghijklmnopqrstuvwxyz";
    let mut panels = Vec::new();
    for (w, &wall) in scene.walls.iter().enumerate() {
        for (pick, title, ylabel, legend) in [
            (
                0usize,
                "temperature ratio",
                "γ(z) = T_a / T_b",
                Legend::LowerMiddle,
            ),
            (
                1,
                "number density ratio",
                "n_a(z) / n_b(z)",
                Legend::UpperMiddle,
            ),
        ] {
            let mut series = Vec::new();
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for (c, &r) in ratios.iter().enumerate() {
                let k = est.case(w, c);
                let est = if pick == 0 {
                    &k.gamma
                } else {
                    &k.density_ratio
                };
                let points: Vec<Point> = centres
                    .iter()
                    .zip(est)
                    .map(|(&x, &e)| Point::new(x, e))
                    .collect();
                for p in &points {
                    lo = lo.min(p.y - p.y_err);
                    hi = hi.max(p.y + p.y_err);
                }
                series.push(
                    Series::new(
                        format!("{}_walls", wall.name()),
                        format!("E_b/E_a = {r}"),
                        c,
                        style(r),
                        points,
                    )
                    .case(r),
                );
            }
            // The species' own profiles behind the ratio, exported, not drawn:
            // T_s(z) in the temperature panel, n_s(z) (discs per unit area)
            // in the density panel.
            let counts = scene.system.counts();
            let bin_area = scene.system.lx * scene.system.lz / centres.len() as f64;
            for (c, &r) in ratios.iter().enumerate() {
                let k = est.case(w, c);
                for (s, sp) in [(0, "a"), (1, "b")] {
                    let (name, scale, est) = if pick == 0 {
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
