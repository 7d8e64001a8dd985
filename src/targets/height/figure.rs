//! The height study's panels: centre gamma against 1/Lz with the fitted
//! limits, the spread against Lz on log axes with its fit, gamma(z) against
//! z/Lz, and the band's diagnostics (peak area fraction, transverse mode
//! power, aligned transverse density, heavy share, recollisions).

use super::estimates::{
    CLUSTER_MODE_POWER, CLUSTER_PEAK, Family, GAS_MODE_POWER, GAS_PEAK, Observables, StudyResult,
};
use super::{MAIN, Scene};
use crate::models::edmd::observers::profile;
use crate::output::{FigureData, Legend, Mark, Panel, Point, Series};
use crate::stats::Estimate;

const LINES: [Mark; 3] = [Mark::Dotted, Mark::Solid, Mark::Dashed];
const SYMBOLS: [Mark; 3] = [Mark::Circle, Mark::Cross, Mark::Square];
/// The controls' symbols in the spread panel: never the cross, which marks
/// the heights left out of a fit as not stationary.
const CONTROL_SYMBOLS: [Mark; 2] = [Mark::Square, Mark::Circle];

/// A thin level line at `y` across `x`: a threshold or a reference value.
fn reference(name: &str, label: String, color: usize, x: (f64, f64), y: f64) -> Series {
    Series::new(
        name,
        label,
        color,
        Mark::Thin,
        Point::curve(&[x.0, x.1], |_| y),
    )
}

/// A panel whose y range covers its series' points and error bars.
fn panel(
    id: &str,
    title: String,
    x: (&str, (f64, f64), bool),
    y_label: &str,
    y_log: bool,
    series: Vec<Series>,
) -> Panel {
    let (lo, hi) = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p.y.is_finite() && (!y_log || p.y > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            let low = if y_log && p.y - p.y_err <= 0.0 {
                p.y
            } else {
                p.y - p.y_err
            };
            (a.min(low), b.max(p.y + p.y_err))
        });
    let y_range = if !lo.is_finite() {
        (0.0, 1.0)
    } else if y_log {
        (lo / 1.5, hi * 1.5)
    } else {
        let pad = 0.08 * (hi - lo).max(0.01);
        (lo - pad, hi + pad)
    };
    Panel {
        id: id.into(),
        title,
        x_label: x.0.into(),
        y_label: y_label.into(),
        x_log: x.2,
        y_log,
        x_range: x.1,
        y_range,
        series,
        notes: Vec::new(),
        legend: Legend::Right,
        equal_aspect: false,
    }
}

/// Per case of study `s`, the series of `pick` against `x(lz)`.
fn by_case(
    s: &StudyResult,
    id: &str,
    x: &dyn Fn(f64) -> f64,
    pick: &dyn Fn(&Observables) -> Estimate,
    symbols_only: bool,
) -> Vec<Series> {
    s.study
        .ratios()
        .iter()
        .enumerate()
        .map(|(c, &r)| {
            let label = if s.study.name == MAIN {
                format!("E_b/E_a = {r}")
            } else {
                format!("{}, E_b/E_a = {r}", s.study.name)
            };
            Series::new(
                format!("{id}_{}_ratio_{r}", s.study.name),
                label,
                c,
                if symbols_only {
                    Mark::Square
                } else {
                    SYMBOLS[c % 3]
                },
                s.points
                    .iter()
                    .map(|row| Point::new(x(row[c].lz), pick(&row[c].whole)))
                    .collect(),
            )
            .joined((!symbols_only).then_some(LINES[c % 3]))
            .case(r)
        })
        .collect()
}

/// The smallest and the largest box height of every study of `family`.
fn height_range(family: &Family) -> (f64, f64) {
    let heights = || {
        family
            .studies
            .iter()
            .flat_map(|s| s.study.heights.iter().copied())
    };
    (
        heights().fold(f64::INFINITY, f64::min),
        heights().fold(0.0, f64::max),
    )
}

/// Panel (a): centre gamma against 1/Lz (`x` its range) per case of the
/// main study, the fitted limits at 1/Lz = 0 over heights up to 16 times
/// `h_hi`, the controls at eta = 1 and the main study's walls, and the
/// homogeneous-cooling reference.
fn centre_gamma_series(family: &Family, (h_lo, h_hi): (f64, f64), x: (f64, f64)) -> Vec<Series> {
    let main = &family.studies[0];
    let ratios = main.study.ratios();
    let mut a = by_case(
        main,
        "centre_gamma",
        &|lz| 1.0 / lz,
        &|o| o.centre_gamma,
        false,
    );
    for (c, f) in main.limit_fits.iter().enumerate() {
        if let Some(f) = f {
            let pts = (0..=40)
                .map(|k| h_lo * 2f64.powf(k as f64 * (h_hi.log2() + 4.0 - h_lo.log2()) / 40.0))
                .map(|lz| Point::exact(1.0 / lz, f.at(lz)))
                .chain(std::iter::once(Point::exact(0.0, f.s_inf.value)))
                .collect();
            a.push(Series::new(
                format!("centre_gamma_fit_ratio_{}", ratios[c]),
                format!("fit, limit {:.4} ± {:.4}", f.s_inf.value, f.s_inf.stderr),
                c,
                Mark::Thin,
                pts,
            ));
        }
    }
    for s in family.studies[1..]
        .iter()
        .filter(|s| s.study.physics.eta == 1.0 && s.study.wall == main.study.wall)
    {
        a.extend(by_case(
            s,
            "centre_gamma",
            &|lz| 1.0 / lz,
            &|o| o.centre_gamma,
            true,
        ));
    }
    a.push(reference(
        "cooling_gamma",
        "homogeneous cooling (Garzó-Dufty), a reference".to_string(),
        5,
        x,
        family.cooling_gamma,
    ));
    a
}

/// Study `s`'s |spread| against Lz: its stationary heights, then (crosses)
/// those left out of its fit.
fn study_spread(s: &StudyResult, color: usize, mark: Mark) -> Vec<Series> {
    let part = |settled: bool| {
        s.spread
            .iter()
            .filter(|x| x.2 == settled)
            .map(|&(lz, e, _)| {
                Point::new(
                    lz,
                    Estimate {
                        value: e.value.abs(),
                        stderr: e.stderr,
                    },
                )
            })
            .collect::<Vec<_>>()
    };
    let mut out = vec![
        Series::new(
            format!("abs_spread_{}", s.study.name),
            s.study.name.clone(),
            color,
            mark,
            part(true),
        )
        .joined((s.study.name == MAIN).then_some(Mark::Thin)),
    ];
    let unsettled = part(false);
    if !unsettled.is_empty() {
        out.push(Series::new(
            format!("abs_spread_{}_not_stationary", s.study.name),
            format!("{}, not stationary (not fitted)", s.study.name),
            color,
            Mark::Cross,
            unsettled,
        ));
    }
    out
}

/// Panel (b): |spread| against Lz (`x` its range, log), the main study
/// with its fit, then the controls that measured one.
fn spread_series(family: &Family, x: (f64, f64)) -> Vec<Series> {
    let main = &family.studies[0];
    let mut b = study_spread(main, 0, Mark::Circle);
    if let Some(f) = &main.spread_fit {
        let pts = (0..=40)
            .map(|k| x.0 * (x.1 / x.0).powf(k as f64 / 40.0))
            .map(|lz| Point::exact(lz, f.at(lz).abs()))
            .collect();
        b.push(Series::new(
            "abs_spread_fit",
            format!(
                "fit |s_inf + c Lz^-p|: s_inf = {:.4} ± {:.4}, exponent p = {:.2} ± {:.2}",
                f.s_inf.value, f.s_inf.stderr, f.p.value, f.p.stderr
            ),
            0,
            Mark::Dashed,
            pts,
        ));
    }
    for (k, s) in family.studies[1..]
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.spread.is_empty())
    {
        b.extend(study_spread(s, k + 1, CONTROL_SYMBOLS[k % 2]));
    }
    b
}

/// Panels (c), (d): gamma(z) of case `c` against z/Lz, one line a height.
fn gamma_z_series(main: &StudyResult, c: usize) -> Vec<Series> {
    main.points
        .iter()
        .enumerate()
        .map(|(k, row)| {
            let p = &row[c];
            let z = profile::centres(p.lz, p.whole.gamma_z.len());
            Series::new(
                format!("gamma_z_lz_{}_ratio_{}", p.lz, p.ratio),
                format!("Lz = {}", p.lz),
                k,
                Mark::Solid,
                z.iter()
                    .zip(&p.whole.gamma_z)
                    .map(|(&z, &g)| Point::new(z / p.lz, g))
                    .collect(),
            )
        })
        .collect()
}

/// Panels (e), (f): a band diagnostic `pick` against Lz (`x` its range),
/// with the regime thresholds `[gas, cluster]`.
fn diagnostic_series(
    main: &StudyResult,
    id: &str,
    pick: &dyn Fn(&Observables) -> Estimate,
    [gas, cluster]: [f64; 2],
    x: (f64, f64),
) -> Vec<Series> {
    let mut out = by_case(main, id, &|lz| lz, pick, false);
    out.push(reference(
        "gas_below",
        format!("gas below {gas}"),
        5,
        x,
        gas,
    ));
    out.push(reference(
        "cluster_above",
        format!("cluster from {cluster}"),
        4,
        x,
        cluster,
    ));
    out
}

/// Panel (g): the aligned transverse density of the central half in the
/// tallest box, per case.
fn aligned_density_series(main: &StudyResult) -> Vec<Series> {
    let tallest = &main.points[main.study.heights.len() - 1];
    tallest
        .iter()
        .enumerate()
        .map(|(c, p)| {
            let n = p.whole.aligned_density.len();
            Series::new(
                format!("aligned_density_lz_{}_ratio_{}", p.lz, p.ratio),
                format!("E_b/E_a = {}", p.ratio),
                c,
                LINES[c % 3],
                p.whole
                    .aligned_density
                    .iter()
                    .enumerate()
                    .map(|(k, &d)| Point::new((k as f64 + 0.5) / n as f64, d))
                    .collect(),
            )
        })
        .collect()
}

/// Panel (h): the heavy discs' share of the central half against Lz (`x`
/// its range), and the share without segregation.
fn heavy_share_series(scene: &Scene, main: &StudyResult, x: (f64, f64)) -> Vec<Series> {
    let mut h = by_case(main, "heavy_share", &|lz| lz, &|o| o.heavy_share, false);
    let [na, nb] = scene.system(&main.study, main.study.heights[0]).counts();
    let mix = nb as f64 / (na + nb) as f64;
    h.push(reference(
        "no_segregation",
        "without segregation".to_string(),
        5,
        x,
        mix,
    ));
    h
}

/// The nine panels: the gamma panels (a)-(d), then the band's diagnostics
/// (e)-(i).
pub(super) fn figure(id: &str, scene: &Scene, family: &Family) -> FigureData {
    let heights = height_range(family);
    let mut panels = gamma_panels(scene, family, heights);
    panels.extend(band_panels(scene, &family.studies[0], heights));
    FigureData {
        target: id.into(),
        panels,
    }
}

/// The box-height axis on log scale over `(h_lo, h_hi)`, padded.
fn lz_log_axis((h_lo, h_hi): (f64, f64)) -> (&'static str, (f64, f64), bool) {
    ("box height Lz / d", (h_lo / 1.3, h_hi * 1.3), true)
}

/// Panels (a)-(d): centre gamma against 1/Lz, the spread of centre gamma
/// against Lz, and gamma(z) of the first and last heating case at the
/// tallest box; `(h_lo, h_hi)` the range of the heights.
fn gamma_panels(scene: &Scene, family: &Family, (h_lo, h_hi): (f64, f64)) -> Vec<Panel> {
    let main = &family.studies[0];
    let lz_log = lz_log_axis((h_lo, h_hi));
    let inv = ("d / Lz", (0.0, 1.08 / h_lo), false);
    let zx = ("z / Lz", (0.0, 1.0), false);
    let ratios = main.study.ratios();
    let last = ratios.len() - 1;
    let a = centre_gamma_series(family, (h_lo, h_hi), inv.1);
    let b = spread_series(family, lz_log.1);
    vec![
        panel(
            "a",
            format!(
                "(a) centre gamma (|z - Lz/2| ≤ 2 d), area fraction {}",
                scene.boxes.area_fraction
            ),
            inv,
            "γ = T_a / T_b",
            false,
            a,
        ),
        panel(
            "b",
            format!(
                "(b) |centre γ, E_b/E_a = {} minus {}|",
                ratios[last], ratios[0]
            ),
            lz_log,
            "|difference of γ|",
            true,
            b,
        ),
        panel(
            "c",
            format!("(c) γ(z), E_b/E_a = {}", ratios[0]),
            zx,
            "γ = T_a / T_b",
            false,
            gamma_z_series(main, 0),
        ),
        panel(
            "d",
            format!("(d) γ(z), E_b/E_a = {}", ratios[last]),
            zx,
            "γ = T_a / T_b",
            false,
            gamma_z_series(main, last),
        ),
    ]
}

/// Panels (e)-(i) of the main study, the band's diagnostics: peak area
/// fraction, transverse mode power, aligned transverse density at the
/// tallest box, heavy share and recollisions; `(h_lo, h_hi)` the range of
/// the heights.
fn band_panels(scene: &Scene, main: &StudyResult, (h_lo, h_hi): (f64, f64)) -> Vec<Panel> {
    let heights = &main.study.heights;
    let lz_log = lz_log_axis((h_lo, h_hi));
    let lz_lin = ("box height Lz / d", (0.0, h_hi * 1.08), false);
    let e = diagnostic_series(
        main,
        "peak_area_fraction",
        &|o| o.peak_area_fraction,
        [GAS_PEAK, CLUSTER_PEAK],
        lz_log.1,
    );
    let f = diagnostic_series(
        main,
        "mode_power",
        &|o| o.mode_power_per_disc,
        [GAS_MODE_POWER, CLUSTER_MODE_POWER],
        lz_log.1,
    );
    let i = by_case(
        main,
        "recollision_fraction",
        &|lz| lz,
        &|o| o.recollision_fraction,
        false,
    );
    vec![
        panel(
            "e",
            "(e) peak area fraction".into(),
            lz_log,
            "area fraction",
            false,
            e,
        ),
        panel(
            "f",
            "(f) first transverse mode power per disc, central half".into(),
            lz_log,
            "|Σ exp(2πi x/Lx)|² / N",
            true,
            f,
        ),
        panel(
            "g",
            format!(
                "(g) central-half density along x, aligned, Lz = {}",
                heights[heights.len() - 1]
            ),
            ("x / Lx (density maximum at 1/2)", (0.0, 1.0), false),
            "n(x) / mean",
            false,
            aligned_density_series(main),
        ),
        panel(
            "h",
            "(h) heavy discs' share of the central half".into(),
            lz_lin,
            "N_b / N",
            false,
            heavy_share_series(scene, main, lz_lin.1),
        ),
        panel(
            "i",
            "(i) recollisions: a pair meets again before either meets another".into(),
            lz_log,
            "fraction of collisions",
            false,
            i,
        ),
    ]
}
