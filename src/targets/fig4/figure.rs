//! Fig. 4's panels (a) and (b): gamma against q_avg at each system size,
//! model 2's symbols, model 3's curves and the one-step recursion (panel
//! (c) is the heating study's).

use super::Fig4;
use super::scene::Scene;
use crate::models::recursion;
use crate::models::stochastic::PartnerRule;
use crate::output::{FigureData, Legend, Mark, Note, Panel, Point, Series};
use crate::stats::Estimate;
use crate::target::Figure;

/// The paper's symbols for the three heating cases (Fig. 4 caption).
pub(super) const SYMBOLS: [Mark; 3] = [Mark::Circle, Mark::Cross, Mark::Square];

/// The caption's line styles of the smooth (model 3) curves, by heating
/// case: `E_a = E_b` dotted, `E_b/5` solid, `E_b/25` dashed.
pub(super) const CURVES: [Mark; 3] = [Mark::Dotted, Mark::Solid, Mark::Dashed];

/// `p`, the probability that a partner is of the other species, as the
/// figure states it.
fn p_text(rule: PartnerRule) -> String {
    match rule {
        PartnerRule::OtherParticles { n_per_species: n } => {
            format!("p = N/(2N-1) = {n}/{}", 2 * n - 1)
        }
        PartnerRule::Half => "p = 1/2".into(),
    }
}

/// Panels (a) and (b): gamma against q_avg at each system size, one
/// symbol series, model 3 curve and recursion curve a heating case.
pub(super) fn figure(
    scene: &Scene,
    gamma2: &dyn Fn(usize, usize, usize) -> Estimate,
) -> FigureData {
    let qs = &scene.model2.q_avg;
    let q_min = qs.iter().cloned().fold(f64::INFINITY, f64::min);
    let q_max = qs.iter().cloned().fold(0.0, f64::max);
    let x_range = (q_min / 1.5, q_max * 1.5);
    let grid = log_grid(x_range.0, x_range.1, scene.model3.curve_points);
    let panels = scene
        .sizes()
        .iter()
        .enumerate()
        .map(|(size, &n)| size_panel(scene, gamma2, size, n, x_range, &grid))
        .collect();
    FigureData {
        target: Fig4::ID.into(),
        panels,
    }
}

/// The panel of system size `size` (2N = `n`) over `x_range`, the curves
/// drawn at the q_avg of `grid`; model 3's limit of each case as a note.
fn size_panel(
    scene: &Scene,
    gamma2: &dyn Fn(usize, usize, usize) -> Estimate,
    size: usize,
    n: u64,
    x_range: (f64, f64),
    grid: &[f64],
) -> Panel {
    let mut series = Vec::new();
    // The asymptotes depend on N through p: state both.
    let mut notes = vec![Note {
        x: x_range.0 * 1.1,
        y: 1.19,
        text: format!("model 3 as q_avg → ∞, {}:", p_text(scene.partner(n))),
        color: 5,
    }];
    let mut y_lo = f64::INFINITY;
    for (c, &r) in scene.physics.energy_ratios.iter().enumerate() {
        let (case, lo) = case_series(scene, gamma2, size, n, c, x_range.0, grid);
        series.extend(case);
        y_lo = y_lo.min(lo);
        let m3 = scene.model3(r, n);
        notes.push(Note {
            x: x_range.0 * 1.1,
            y: 1.145 - 0.045 * c as f64,
            text: format!(
                "E_b/E_a = {r}: γ → {:.3}",
                m3.gamma_limit(scene.physics.mixture(r).energy)
            ),
            color: c,
        });
    }
    Panel {
        id: ["a", "b"][size].into(),
        title: format!("({}) 2N = {n}", ["a", "b"][size]),
        x_label: "q_avg = 2C/H".into(),
        y_label: "γ = T_a / T_b".into(),
        x_log: true,
        y_log: false,
        x_range,
        y_range: ((y_lo - 0.05).max(0.0), 1.2),
        series,
        notes,
        legend: Legend::LowerRight,
        equal_aspect: false,
    }
}

/// The series of heating case `c` at system size `size` (2N = `n`): model
/// 2's symbols with their errors, model 3's curve and the one-step
/// recursion's on `grid`; and the lowest value they reach, counting model
/// 3 at the axis' left end `x0` (the bottom of error bars included).
fn case_series(
    scene: &Scene,
    gamma2: &dyn Fn(usize, usize, usize) -> Estimate,
    size: usize,
    n: u64,
    c: usize,
    x0: f64,
    grid: &[f64],
) -> (Vec<Series>, f64) {
    let ratios = &scene.physics.energy_ratios;
    let qs = &scene.model2.q_avg;
    let r = ratios[c];
    let e0 = scene.physics.mixture(r).energy;
    let m3 = scene.model3(r, n);
    let pts: Vec<Point> = (0..qs.len())
        .map(|k| Point::new(qs[k], gamma2(size, c, k)))
        .collect();
    let mut y_lo = pts
        .iter()
        .map(|p| p.y - p.y_err)
        .fold(f64::INFINITY, f64::min);
    let recursion_points = Point::curve(grid, |q| {
        recursion::gamma_after_heating(
            &scene.physics.mixture(r),
            n,
            scene.model2.heatings_per_step,
            q,
        )
    });
    y_lo = recursion_points.iter().map(|p| p.y).fold(y_lo, f64::min);
    y_lo = y_lo.min(m3.gamma(x0, e0));
    let series = vec![
        Series::new(
            "model2",
            format!("model 2, E_b/E_a = {r}"),
            c,
            SYMBOLS[c % SYMBOLS.len()],
            pts,
        )
        .case(r)
        .joined(Mark::Thin),
        Series::new(
            "model3",
            format!("model 3, E_b/E_a = {r}"),
            c,
            CURVES[c % CURVES.len()],
            Point::curve(grid, |q| m3.gamma(q, e0)),
        )
        .case(r),
        Series::new(
            "recursion",
            (c + 1 == ratios.len()).then(|| format!("thin: one-step recursion, 2N = {n}")),
            c,
            Mark::Thin,
            recursion_points,
        )
        .case(r),
    ];
    (series, y_lo)
}

/// `n` points from `x0` to `x1`, evenly spaced on a log axis.
fn log_grid(x0: f64, x1: f64, n: u64) -> Vec<f64> {
    (0..n)
        .map(|k| x0 * (x1 / x0).powf(k as f64 / (n - 1) as f64))
        .collect()
}
