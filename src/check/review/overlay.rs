//! The overlay figures of a review: per changed panel, the base and head
//! series with their error bands in one frame and, below, the residuals in
//! combined standard errors.

use super::{CsvPoint, Sides, changed_points};
use crate::check::golden::K_SIGMA;
use crate::output::{FigureData, Legend, Mark, Panel, Point, Series};
use std::collections::BTreeMap;

/// For each panel of the target whose points changed: the panel id and a
/// figure of two panels, the changed base and head series with their one-standard-
/// error bands in one frame, and under it each point's residual
/// `(head - base) / sqrt(se_base^2 + se_head^2)` with the golden rule's
/// +-k lines. Points without an error (exact values, positions) get no
/// residual.
pub fn overlays(
    id: &str,
    base: &[CsvPoint],
    head: &[CsvPoint],
    sides: &Sides,
) -> Vec<(String, FigureData)> {
    let mut panels: Vec<String> = Vec::new();
    for p in base.iter().chain(head) {
        if !panels.contains(&p.panel) {
            panels.push(p.panel.clone());
        }
    }
    panels
        .into_iter()
        .filter_map(|panel| {
            let of = |v: &[CsvPoint]| -> Vec<CsvPoint> {
                v.iter().filter(|p| p.panel == panel).cloned().collect()
            };
            let (b, h) = (of(base), of(head));
            let keys = series_keys(&b, &h);
            (!keys.is_empty()).then(|| {
                let fig = FigureData {
                    target: format!("{id}.{panel}"),
                    panels: vec![
                        overlay_panel(id, &panel, [&b, &h], &keys, sides),
                        residual_panel([&b, &h], &keys),
                    ],
                };
                (panel, fig)
            })
        })
        .collect()
}

/// A series of a panel: (series name, heating case), as the CSV writes them.
type SeriesKey = (String, String);

/// The series of one panel that changed, in order of first appearance:
/// (series, case). An unchanged series would only crowd the overlay.
fn series_keys(b: &[CsvPoint], h: &[CsvPoint]) -> Vec<SeriesKey> {
    let mut keys: Vec<SeriesKey> = Vec::new();
    for p in b.iter().chain(h) {
        let k = (p.series.clone(), p.e_ratio.clone());
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    let of = |v: &[CsvPoint], k: &SeriesKey| -> Vec<CsvPoint> {
        v.iter()
            .filter(|p| p.series == k.0 && p.e_ratio == k.1)
            .cloned()
            .collect()
    };
    keys.retain(|k| changed_points(&of(b, k), &of(h, k)) > 0);
    keys
}

fn points_of(v: &[CsvPoint], k: &SeriesKey) -> Vec<Point> {
    v.iter()
        .filter(|p| p.series == k.0 && p.e_ratio == k.1)
        .map(|p| p.point)
        .collect()
}

/// `keys` the series that changed ([`series_keys`]).
fn overlay_panel(
    id: &str,
    panel: &str,
    [b, h]: [&[CsvPoint]; 2],
    keys: &[SeriesKey],
    sides: &Sides,
) -> Panel {
    let mut series = Vec::new();
    for (c, k) in keys.iter().enumerate() {
        let (pb, ph) = (points_of(b, k), points_of(h, k));
        // A series with its x in order is a curve; any other (positions,
        // one point) is drawn as symbols.
        let curve = |p: &[Point]| p.len() > 1 && p.windows(2).all(|w| w[0].x <= w[1].x);
        let label = match k.1.as_str() {
            "NaN" => k.0.clone(),
            case => format!("{} (E_b/E_a = {case})", k.0),
        };
        let (base_mark, head_mark) = if curve(&pb) || curve(&ph) {
            for (side, p) in [("base", &pb), ("head", &ph)] {
                let name = format!("{}.{side}.band", k.0);
                series.push(Series::new(name, None, c, Mark::Band, p.clone()));
            }
            (Mark::Dashed, Mark::Solid)
        } else {
            (Mark::Cross, Mark::Circle)
        };
        series.push(Series::new(format!("{}.base", k.0), None, c, base_mark, pb));
        series.push(Series::new(
            format!("{}.head", k.0),
            label,
            c,
            head_mark,
            ph,
        ));
    }
    let all = shown_points(b, h, keys);
    let x_log = log_axis(all.iter().map(|p| p.x));
    Panel {
        id: panel.to_string(),
        title: format!(
            "{id}, panel {panel}: {} dashed, {} solid (bands: 1 s.e.)",
            sides.base, sides.head
        ),
        x_label: "x".into(),
        y_label: "y".into(),
        x_log,
        y_log: false,
        x_range: range(all.iter().map(|p| p.x), x_log),
        y_range: range(
            all.iter()
                .flat_map(|p| [p.y - p.y_err.max(0.0), p.y + p.y_err.max(0.0)]),
            false,
        ),
        series,
        notes: Vec::new(),
        legend: Legend::Right,
        equal_aspect: false,
    }
}

/// `keys` the series that changed ([`series_keys`]).
fn residual_panel([b, h]: [&[CsvPoint]; 2], keys: &[SeriesKey]) -> Panel {
    let mut series = Vec::new();
    for (c, k) in keys.iter().enumerate() {
        let base: BTreeMap<&str, Point> = b
            .iter()
            .filter(|p| p.series == k.0 && p.e_ratio == k.1)
            .map(|p| (p.x_text.as_str(), p.point))
            .collect();
        let z: Vec<Point> = h
            .iter()
            .filter(|p| p.series == k.0 && p.e_ratio == k.1)
            .filter_map(|p| {
                let o = base.get(p.x_text.as_str())?;
                let s = o.y_err.hypot(p.point.y_err);
                (s > 0.0 && s.is_finite()).then(|| Point::exact(p.point.x, (p.point.y - o.y) / s))
            })
            .filter(|p| p.y.is_finite())
            .collect();
        if !z.is_empty() {
            series.push(Series::new(
                format!("{}.residual", k.0),
                None,
                c,
                Mark::Cross,
                z,
            ));
        }
    }
    let all = shown_points(b, h, keys);
    let x_log = log_axis(all.iter().map(|p| p.x));
    let x_range = range(all.iter().map(|p| p.x), x_log);
    let bound = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.y.abs()))
        .fold(K_SIGMA + 1.0, f64::max);
    for y in [-K_SIGMA, 0.0, K_SIGMA] {
        let line = vec![Point::exact(x_range.0, y), Point::exact(x_range.1, y)];
        series.push(Series::new(format!("z={y}"), None, 5, Mark::Thin, line));
    }
    Panel {
        id: "residual".into(),
        title: format!("residual (head - base) / combined s.e.; lines at 0 and +-{K_SIGMA}"),
        x_label: "x".into(),
        y_label: "z".into(),
        x_log,
        y_log: false,
        x_range,
        y_range: (-1.05 * bound, 1.05 * bound),
        series,
        notes: Vec::new(),
        legend: Legend::UpperRight,
        equal_aspect: false,
    }
}

/// The points of the series an overlay shows, both sides: what its axes
/// must hold.
fn shown_points(b: &[CsvPoint], h: &[CsvPoint], keys: &[SeriesKey]) -> Vec<Point> {
    b.iter()
        .chain(h)
        .filter(|p| keys.iter().any(|k| p.series == k.0 && p.e_ratio == k.1))
        .map(|p| p.point)
        .collect()
}

/// A log axis where every value is positive and they span over two decades.
fn log_axis(v: impl Iterator<Item = f64>) -> bool {
    let (lo, hi, all_positive) = v
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, 0.0_f64, true), |(lo, hi, pos), x| {
            (lo.min(x), hi.max(x), pos && x > 0.0)
        });
    all_positive && lo.is_finite() && hi / lo > 100.0
}

/// The data's range, padded by 5 % (by a factor on a log axis).
fn range(v: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (lo, hi) = v
        .filter(|x| x.is_finite() && (!log || *x > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if log {
        return (lo / 1.2, hi * 1.2);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.05 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}
