//! A `--sweep` over one numeric scene field: the tidy table of every
//! point's statistics and the figure of the headline statistics against the
//! swept value. Each point is a whole run of the target on its own scene
//! (the base scene with the point's value and a seed of its own); this
//! module only gathers their summaries, in the order of the values given.

use crate::output::{FigureData, Legend, Mark, Panel, Point, Series, Summary};
use anyhow::Result;

/// The seed path of sweep point `k` below the scene's base seed: every
/// point draws independent replicas.
pub fn point_seed(base: u64, k: usize) -> u64 {
    crate::seeds::derive(base, &[u64::from(u32::MAX), k as u64])
}

/// The tidy CSV of every statistic of every point:
/// `target,statistic,<key>,value,stderr`, the swept key as a column.
pub fn table(key: &str, points: &[(f64, Summary)]) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(["target", "statistic", key, "value", "stderr"])?;
    for (x, s) in points {
        for st in &s.statistics {
            w.write_record([
                s.target.clone(),
                st.name.clone(),
                x.to_string(),
                st.value.to_string(),
                st.stderr.to_string(),
            ])?;
        }
    }
    Ok(w.into_inner()?)
}

/// The name of statistic `name` at a point of value `x` of a sweep over a
/// list field (`list`, the energy ratios): the point's own heating case is
/// written as `ratio_*`, so that one series runs across the points.
fn canonical(name: &str, x: f64, list: bool) -> String {
    let own = format!("ratio_{x}");
    if !list {
        return name.to_string();
    }
    name.split('.')
        .map(|seg| if seg == own { "ratio_*" } else { seg })
        .collect::<Vec<_>>()
        .join(".")
}

/// The headline statistics against the swept value: one panel for each
/// leading name (`bulk_gamma`, `centre_gamma`, ...), one series for each
/// rest of the name, symbols with their standard errors joined by lines.
pub fn figure(id: &str, key: &str, points: &[(f64, Summary)], list: bool) -> FigureData {
    let Some((x0, first)) = points.first() else {
        return FigureData {
            target: format!("{id}.sweep"),
            panels: Vec::new(),
        };
    };
    let names = plotted_names(first, *x0, list);
    let (x_log, x_range) = x_axis(points);
    let panels = groups(&names)
        .iter()
        .enumerate()
        .map(|(g, (head, members))| {
            let series: Vec<Series> = members
                .iter()
                .enumerate()
                .map(|(c, (name, rest))| series(points, name, head, rest, c, list))
                .collect();
            let letter = &LETTERS[g % 26..g % 26 + 1];
            Panel {
                id: letter.to_string(),
                title: format!("({letter}) {head}"),
                x_label: key.to_string(),
                y_label: head.to_string(),
                x_log,
                y_log: false,
                x_range,
                y_range: y_range(&series),
                series,
                notes: Vec::new(),
                legend: Legend::Right,
                equal_aspect: false,
            }
        })
        .collect();
    FigureData {
        target: format!("{id}.sweep"),
        panels,
    }
}

/// Panel letters, in order.
const LETTERS: &str = "abcdefghijklmnopqrstuvwxyz";

/// The canonical names of the statistics the figure plots: the first
/// point's headline statistics, or its first six when it has none.
fn plotted_names(first: &Summary, x0: f64, list: bool) -> Vec<String> {
    let names: Vec<String> = first
        .statistics
        .iter()
        .filter(|s| s.headline)
        .map(|s| canonical(&s.name, x0, list))
        .collect();
    if !names.is_empty() {
        return names;
    }
    first
        .statistics
        .iter()
        .take(6)
        .map(|s| canonical(&s.name, x0, list))
        .collect()
}

/// `names` grouped by their leading segment, in order of first appearance:
/// `(head, [(name, rest)])`, `rest` the name after the first `.` (empty
/// when there is none).
fn groups(names: &[String]) -> Vec<(&str, Vec<(&str, &str)>)> {
    let mut groups: Vec<(&str, Vec<(&str, &str)>)> = Vec::new();
    for name in names {
        let name = name.as_str();
        let (head, rest) = name.split_once('.').unwrap_or((name, ""));
        match groups.iter_mut().find(|(h, _)| *h == head) {
            Some((_, members)) => members.push((name, rest)),
            None => groups.push((head, vec![(name, rest)])),
        }
    }
    groups
}

/// Whether the swept axis is logarithmic (positive values spanning a
/// decade or more), and its range: the values padded on either side.
fn x_axis(points: &[(f64, Summary)]) -> (bool, (f64, f64)) {
    let (x_lo, x_hi) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &(x, _)| {
            (a.min(x), b.max(x))
        });
    let x_log = x_lo > 0.0 && x_hi / x_lo >= 10.0;
    let x_range = if x_log {
        (x_lo / 1.3, x_hi * 1.3)
    } else {
        let pad = 0.08 * (x_hi - x_lo).max(x_hi.abs().max(1.0) * 0.1);
        (x_lo - pad, x_hi + pad)
    };
    (x_log, x_range)
}

/// The series of statistic `name` (canonical) across the points, the
/// `c`-th of its panel `head`: the points where it is finite, labelled by
/// `rest` (or `head` when the name has no rest).
fn series(
    points: &[(f64, Summary)],
    name: &str,
    head: &str,
    rest: &str,
    c: usize,
    list: bool,
) -> Series {
    let pts: Vec<Point> = points
        .iter()
        .filter_map(|(x, s)| {
            let at = s
                .statistics
                .iter()
                .find(|st| canonical(&st.name, *x, list) == name);
            at.map(|st| Point {
                x: *x,
                y: st.value,
                y_err: st.stderr,
            })
        })
        .filter(|p| p.y.is_finite())
        .collect();
    Series {
        name: name.to_string(),
        label: Some(if rest.is_empty() {
            head.to_string()
        } else {
            rest.to_string()
        }),
        e_ratio: f64::NAN,
        color: c,
        mark: [Mark::Circle, Mark::Cross, Mark::Square][(c / crate::output::COLOURS) % 3],
        join: Some(Mark::Thin),
        points: pts,
    }
}

/// The y range of a panel: every point with its error bar, padded; `(0, 1)`
/// when the panel has no points.
fn y_range(series: &[Series]) -> (f64, f64) {
    let mut y = (f64::INFINITY, f64::NEG_INFINITY);
    for p in series.iter().flat_map(|s| &s.points) {
        y = (y.0.min(p.y - p.y_err), y.1.max(p.y + p.y_err));
    }
    let pad = 0.08 * (y.1 - y.0).max(1e-9 + 0.02 * y.1.abs());
    if y.0.is_finite() {
        (y.0 - pad, y.1 + pad)
    } else {
        (0.0, 1.0)
    }
}
