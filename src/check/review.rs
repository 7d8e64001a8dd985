//! The review of a change: a target's committed outputs at two revisions
//! (its summary, its CSV and its scene file), compared statistic by
//! statistic in combined standard errors, with one verdict per target, the
//! Markdown of a pull-request comment and overlay figures of the panels
//! that changed. The caller reads the files (from git or the working
//! tree); everything here computes from their text.
//!
//! The verdict is the golden test's own rule ([`golden::within_noise`]):
//! a committed summary holds hundreds of statistics, so a plain 3-sigma
//! rule would flag most redraws of an unchanged physics, while the union
//! bound of 4 sigma keeps the false alarm of a whole summary small.

use super::golden::{self, K_SIGMA, Row, Snapshot};
use crate::output::{FigureData, Legend, Mark, Panel, Point, Series, Summary};
use anyhow::{Context, Result};
use std::collections::BTreeMap;
use std::fmt::Write;

/// One file of one side, with the name an error message gives it
/// (`HEAD~1:figures/fig1.summary.yaml`, say).
#[derive(Clone, Debug)]
pub struct File {
    /// Where the text came from.
    pub origin: String,
    /// Its contents.
    pub text: String,
}

/// A target's committed outputs at one revision; `None` where the file is
/// not there.
#[derive(Clone, Debug, Default)]
pub struct Outputs {
    /// `figures/<id>.summary.yaml`.
    pub summary: Option<File>,
    /// `figures/<id>.csv`.
    pub csv: Option<File>,
    /// `paper/scenes/<id>.yaml`.
    pub scene: Option<File>,
}

impl Outputs {
    /// Whether the revision has the target's results at all.
    pub fn exists(&self) -> bool {
        self.summary.is_some()
    }
}

/// The verdict on one target.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// Every statistic and every plotted point bit for bit the same.
    Identical,
    /// Something changed, and the golden test's rule accepts it as a
    /// redraw of the same physics.
    WithinNoise,
    /// A statistic beyond the rule, added or removed, or the target itself
    /// added or removed.
    Moved,
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Identical => "identical",
            Self::WithinNoise => "within noise",
            Self::Moved => "moved",
        })
    }
}

/// A target's review.
#[derive(Clone, Debug)]
pub struct Review {
    /// Target id.
    pub id: String,
    /// The verdict.
    pub status: Status,
    /// What else changed that a reader must know to read the numbers: the
    /// scene, the seed, the quality, the target added or removed.
    pub notes: Vec<String>,
    /// Statistics compared.
    pub statistics: usize,
    /// The statistics whose value or error changed, or that one side lacks
    /// (`golden` is the base, `new` the head), largest |z| first.
    pub changed: Vec<Row>,
    /// Plotted points (CSV rows) that changed, were added or were removed.
    pub points_changed: usize,
}

impl Review {
    /// The changed statistics beyond the rule: outside k sigma, or on one
    /// side only.
    pub fn flagged(&self) -> impl Iterator<Item = &Row> {
        self.changed.iter().filter(|r| !r.cmp.pass)
    }
}

/// Parses a summary, naming its origin on error.
pub fn summary(f: &File) -> Result<Summary> {
    serde_yaml_ng::from_str(&f.text)
        .with_context(|| format!("{}: not a summary of this harness", f.origin))
}

/// One row of a target's CSV.
#[derive(Clone, Debug, PartialEq)]
pub struct CsvPoint {
    /// Panel id.
    pub panel: String,
    /// Series name.
    pub series: String,
    /// Heating case, as written.
    pub e_ratio: String,
    /// Abscissa, as written (the key that pairs base and head points).
    pub x_text: String,
    /// The point.
    pub point: Point,
}

/// Parses a target's CSV (`target,panel,series,e_ratio,x,y,y_err`).
pub fn csv(f: &File) -> Result<Vec<CsvPoint>> {
    let mut r = csv::Reader::from_reader(f.text.as_bytes());
    let want = ["target", "panel", "series", "e_ratio", "x", "y", "y_err"];
    let header = r.headers().with_context(|| f.origin.clone())?.clone();
    anyhow::ensure!(
        header.iter().eq(want),
        "{}: the header is not `{}`",
        f.origin,
        want.join(",")
    );
    let mut out = Vec::new();
    for (k, rec) in r.records().enumerate() {
        let rec = rec.with_context(|| format!("{}: row {}", f.origin, k + 2))?;
        let num = |i: usize| {
            rec[i].parse::<f64>().with_context(|| {
                format!(
                    "{}: row {}, field `{}`: `{}` is not a number",
                    f.origin,
                    k + 2,
                    want[i],
                    &rec[i]
                )
            })
        };
        out.push(CsvPoint {
            panel: rec[1].to_string(),
            series: rec[2].to_string(),
            e_ratio: rec[3].to_string(),
            x_text: rec[4].to_string(),
            point: Point {
                x: num(4)?,
                y: num(5)?,
                y_err: num(6)?,
            },
        });
    }
    Ok(out)
}

/// Reviews target `id` from its outputs at the base and the head. An error
/// names the file that does not parse.
pub fn review(id: &str, base: &Outputs, head: &Outputs) -> Result<Review> {
    let mut notes = Vec::new();
    let (old, new) = match (&base.summary, &head.summary) {
        (Some(o), Some(n)) => (summary(o)?, summary(n)?),
        (o, n) => {
            let (side, f) = if o.is_none() {
                ("added (no summary at the base)", n)
            } else {
                ("removed (no summary at the head)", o)
            };
            let statistics = match f {
                Some(f) => summary(f)?.statistics.len(),
                None => 0,
            };
            return Ok(Review {
                id: id.to_string(),
                status: Status::Moved,
                notes: vec![format!("target {side}")],
                statistics,
                changed: Vec::new(),
                points_changed: 0,
            });
        }
    };
    provenance(&old, &new, base, head, &mut notes);
    let rows: Vec<Row> = golden::compare_all(&Snapshot::from(&old), &Snapshot::from(&new), K_SIGMA)
        .into_iter()
        .filter(|r| r.golden.is_some() || r.new.is_some())
        .collect();
    let points_changed = match (&base.csv, &head.csv) {
        (Some(o), Some(n)) if o.text == n.text => 0,
        (Some(o), Some(n)) => changed_points(&csv(o)?, &csv(n)?),
        (None, None) => 0,
        (Some(f), None) | (None, Some(f)) => csv(f)?.len(),
    };
    let mut changed: Vec<Row> = rows.iter().filter(|r| !unchanged(r)).cloned().collect();
    changed.sort_by(|a, b| severity(b).total_cmp(&severity(a)));
    let status = if changed.is_empty() && points_changed == 0 {
        Status::Identical
    } else if golden::within_noise(&rows) {
        Status::WithinNoise
    } else {
        Status::Moved
    };
    Ok(Review {
        id: id.to_string(),
        status,
        notes,
        statistics: rows.len(),
        changed,
        points_changed,
    })
}

/// What changed besides the numbers: a changed scene or seed means the two
/// sides are independent draws, compared as such, not draw for draw.
fn provenance(
    old: &Summary,
    new: &Summary,
    base: &Outputs,
    head: &Outputs,
    notes: &mut Vec<String>,
) {
    let text = |f: &Option<File>| f.as_ref().map(|f| f.text.clone());
    let (so, sn) = (text(&base.scene), text(&head.scene));
    if so != sn {
        let lines = |s: &Option<String>| -> Vec<String> {
            s.iter()
                .flat_map(|t| t.lines())
                .map(str::trim_end)
                .filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty())
                .map(str::to_string)
                .collect()
        };
        let (lo, ln) = (lines(&so), lines(&sn));
        let moved: Vec<String> = ln
            .iter()
            .filter(|l| !lo.contains(l))
            .map(|l| format!("`{}`", l.trim()))
            .take(4)
            .collect();
        notes.push(if moved.is_empty() {
            "scene file changed (comments or removed keys only)".to_string()
        } else {
            format!(
                "scene changed ({}): independent draws, not compared draw for draw",
                moved.join(", ")
            )
        });
    }
    if old.seed != new.seed {
        notes.push(format!(
            "seed changed ({} -> {}): independent draws, not compared draw for draw",
            old.seed, new.seed
        ));
    }
    if old.quality != new.quality {
        notes.push(format!(
            "quality changed ({} -> {})",
            old.quality, new.quality
        ));
    }
    if old.overrides != new.overrides || old.scene != new.scene {
        notes.push(format!(
            "run overrides changed ({:?} -> {:?})",
            old.overrides, new.overrides
        ));
    }
    if old.replicas != new.replicas {
        notes.push(format!(
            "replicas changed ({} -> {})",
            count(old.replicas),
            count(new.replicas)
        ));
    }
}

fn count(n: Option<u64>) -> String {
    n.map_or("unknown".to_string(), |n| n.to_string())
}

/// Whether a row's two sides are bit for bit the same (NaN included).
pub fn unchanged(r: &Row) -> bool {
    match (r.golden, r.new) {
        (Some((a, ea)), Some((b, eb))) => {
            a.to_bits() == b.to_bits() && ea.to_bits() == eb.to_bits()
        }
        _ => false,
    }
}

/// The order of the listing: one-sided rows, then |z|.
fn severity(r: &Row) -> f64 {
    if r.golden.is_none() || r.new.is_none() {
        f64::INFINITY
    } else if r.cmp.z.is_nan() {
        f64::MAX
    } else {
        r.cmp.z.abs()
    }
}

type PointKey = (String, String, String, String);

fn key(p: &CsvPoint) -> PointKey {
    (
        p.panel.clone(),
        p.series.clone(),
        p.e_ratio.clone(),
        p.x_text.clone(),
    )
}

fn changed_points(old: &[CsvPoint], new: &[CsvPoint]) -> usize {
    let o: BTreeMap<PointKey, Point> = old.iter().map(|p| (key(p), p.point)).collect();
    let n: BTreeMap<PointKey, Point> = new.iter().map(|p| (key(p), p.point)).collect();
    let differ = |a: &Point, b: &Point| {
        a.y.to_bits() != b.y.to_bits() || a.y_err.to_bits() != b.y_err.to_bits()
    };
    o.iter()
        .filter(|(k, p)| n.get(*k).is_none_or(|q| differ(p, q)))
        .count()
        + n.keys().filter(|k| !o.contains_key(*k)).count()
}

/// The labels of the two sides in figures and tables.
#[derive(Clone, Debug)]
pub struct Sides {
    /// The base revision as given.
    pub base: String,
    /// The head revision, or `working tree`.
    pub head: String,
}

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
            (changed_points(&b, &h) > 0).then(|| {
                let fig = FigureData {
                    target: format!("{id}.{panel}"),
                    panels: vec![
                        overlay_panel(id, &panel, &b, &h, sides),
                        residual_panel(&b, &h),
                    ],
                };
                (panel, fig)
            })
        })
        .collect()
}

/// The series of one panel that changed, in order of first appearance:
/// (series, case). An unchanged series would only crowd the overlay.
fn series_keys(b: &[CsvPoint], h: &[CsvPoint]) -> Vec<(String, String)> {
    let mut keys: Vec<(String, String)> = Vec::new();
    for p in b.iter().chain(h) {
        let k = (p.series.clone(), p.e_ratio.clone());
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    let of = |v: &[CsvPoint], k: &(String, String)| -> Vec<CsvPoint> {
        v.iter()
            .filter(|p| p.series == k.0 && p.e_ratio == k.1)
            .cloned()
            .collect()
    };
    keys.retain(|k| changed_points(&of(b, k), &of(h, k)) > 0);
    keys
}

fn points_of(v: &[CsvPoint], k: &(String, String)) -> Vec<Point> {
    v.iter()
        .filter(|p| p.series == k.0 && p.e_ratio == k.1)
        .map(|p| p.point)
        .collect()
}

fn overlay_panel(id: &str, panel: &str, b: &[CsvPoint], h: &[CsvPoint], sides: &Sides) -> Panel {
    let mut series = Vec::new();
    for (c, k) in series_keys(b, h).iter().enumerate() {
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
    let all = shown_points(b, h);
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

fn residual_panel(b: &[CsvPoint], h: &[CsvPoint]) -> Panel {
    let mut series = Vec::new();
    let mut xs = Vec::new();
    for (c, k) in series_keys(b, h).iter().enumerate() {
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
        xs.extend(z.iter().map(|p| p.x));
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
    let all = shown_points(b, h);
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
fn shown_points(b: &[CsvPoint], h: &[CsvPoint]) -> Vec<Point> {
    let keys = series_keys(b, h);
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

fn est(e: Option<(f64, f64)>) -> String {
    match e {
        Some((v, 0.0)) => format!("{v}"),
        Some((v, s)) => format!("{v:.6} ± {s:.2e}"),
        None => "—".into(),
    }
}

fn z_text(r: &Row) -> String {
    match (r.golden, r.new) {
        (None, _) => "added".into(),
        (_, None) => "removed".into(),
        _ if r.cmp.z.is_finite() => format!("{:+.2}", r.cmp.z),
        _ => format!("{}", r.cmp.z),
    }
}

fn table(rows: &[&Row]) -> String {
    let mut s = String::from("| statistic | base | head | z |\n|---|---|---|---|\n");
    for r in rows {
        let _ = writeln!(
            s,
            "| `{}` | {} | {} | {} |",
            r.name,
            est(r.golden),
            est(r.new),
            z_text(r)
        );
    }
    s
}

/// A target's one-line summary, for the terminal and the table.
pub fn line(r: &Review) -> String {
    let flagged = r.flagged().count();
    let mut s = format!(
        "{}: {} ({} statistics, {} changed, {flagged} beyond {K_SIGMA} sigma or one-sided; {} plotted points changed)",
        r.id,
        r.status,
        r.statistics,
        r.changed.len(),
        r.points_changed
    );
    for n in &r.notes {
        let _ = write!(s, "; {n}");
    }
    s
}

/// The Markdown of a pull-request comment: a table of the targets, then
/// per changed target its flagged statistics, the others folded, and the
/// overlay images (`images[id]`: paths relative to the Markdown file).
pub fn markdown(
    reviews: &[Review],
    sides: &Sides,
    images: &BTreeMap<String, Vec<String>>,
) -> String {
    let mut s = format!(
        "## repro diff: {} → {}\n\n\
         z: the change in combined standard errors (normal score of Welch's t). \
         \"within noise\" is the golden test's rule: every |z| ≤ {K_SIGMA} and the joint \
         test where replica deviations exist.\n\n\
         | target | result | statistics | changed | flagged | points changed | notes |\n\
         |---|---|---|---|---|---|---|\n",
        sides.base, sides.head
    );
    let mut order: Vec<&Review> = reviews.iter().collect();
    order.sort_by(|a, b| b.status.cmp(&a.status).then(a.id.cmp(&b.id)));
    for r in &order {
        let status = match r.status {
            Status::Moved => "**moved**".to_string(),
            st => st.to_string(),
        };
        let _ = writeln!(
            s,
            "| {} | {status} | {} | {} | {} | {} | {} |",
            r.id,
            r.statistics,
            r.changed.len(),
            r.flagged().count(),
            r.points_changed,
            r.notes.join("; ")
        );
    }
    for r in order.iter().filter(|r| r.status != Status::Identical) {
        let _ = write!(s, "\n### {}: {}\n\n", r.id, r.status);
        let flagged: Vec<&Row> = r.flagged().collect();
        let rest: Vec<&Row> = r.changed.iter().filter(|x| x.cmp.pass).collect();
        if !flagged.is_empty() {
            s.push_str(&table(&flagged));
        }
        if !rest.is_empty() {
            let _ = write!(
                s,
                "\n<details><summary>{} changed statistics within {K_SIGMA} sigma</summary>\n\n{}\n</details>\n",
                rest.len(),
                table(&rest)
            );
        }
        for img in images.get(&r.id).into_iter().flatten() {
            let _ = write!(s, "\n![{img}]({img})\n");
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(origin: &str, text: &str) -> Option<File> {
        Some(File {
            origin: origin.into(),
            text: text.into(),
        })
    }

    fn summary_text(seed: u64, stats: &[(&str, f64, f64)]) -> String {
        let mut s = format!(
            "target: t\nquality: quick\nseed: {seed}\nseeds: x\ncode_version: v\nreplicas: 8\nstatistics:\n"
        );
        for (n, v, e) in stats {
            let _ = writeln!(s, "- name: {n}\n  value: {v}\n  stderr: {e}");
        }
        s
    }

    fn outputs(seed: u64, stats: &[(&str, f64, f64)], csv: &str, scene: &str) -> Outputs {
        Outputs {
            summary: file("s", &summary_text(seed, stats)),
            csv: file("c", csv),
            scene: file("sc", scene),
        }
    }

    const CSV: &str =
        "target,panel,series,e_ratio,x,y,y_err\nt,a,g,1,0.5,0.9,0.01\nt,a,g,1,1.5,0.8,0.01\n";

    #[test]
    fn the_same_outputs_are_identical() {
        let a = outputs(1, &[("x", 1.0, 0.1), ("n", 3.0, 0.0)], CSV, "eta: 0.93\n");
        let r = review("t", &a, &a.clone()).unwrap();
        assert_eq!(
            (r.status, r.changed.len(), r.points_changed),
            (Status::Identical, 0, 0)
        );
        assert!(r.notes.is_empty());
    }

    #[test]
    fn a_move_within_four_sigma_is_noise_and_beyond_is_flagged() {
        let base = outputs(1, &[("x", 1.0, 0.1), ("y", 2.0, 0.1)], CSV, "s\n");
        let noise = outputs(1, &[("x", 1.2, 0.1), ("y", 2.0, 0.1)], CSV, "s\n");
        let r = review("t", &base, &noise).unwrap();
        assert_eq!((r.status, r.changed.len()), (Status::WithinNoise, 1));
        let moved = outputs(1, &[("x", 2.0, 0.1), ("y", 2.0, 0.1)], CSV, "s\n");
        let r = review("t", &base, &moved).unwrap();
        assert_eq!(r.status, Status::Moved);
        assert_eq!(
            r.flagged().map(|r| r.name.as_str()).collect::<Vec<_>>(),
            ["x"]
        );
    }

    #[test]
    fn added_and_removed_statistics_are_flagged() {
        let base = outputs(1, &[("x", 1.0, 0.1)], CSV, "s\n");
        let head = outputs(1, &[("x", 1.0, 0.1), ("new", 1.0, 0.1)], CSV, "s\n");
        let r = review("t", &base, &head).unwrap();
        assert_eq!(r.status, Status::Moved);
        assert_eq!(z_text(&r.changed[0]), "added");
        let r = review("t", &head, &base).unwrap();
        assert_eq!(z_text(&r.changed[0]), "removed");
    }

    #[test]
    fn an_exact_value_that_changes_has_moved() {
        let base = outputs(1, &[("n", 3.0, 0.0)], CSV, "s\n");
        let head = outputs(1, &[("n", 3.0001, 0.0)], CSV, "s\n");
        assert_eq!(review("t", &base, &head).unwrap().status, Status::Moved);
    }

    #[test]
    fn a_scene_or_seed_change_is_said_and_the_numbers_still_compared() {
        let base = outputs(1, &[("x", 1.0, 0.1)], CSV, "physics:\n  eta: 0.93\n");
        let head = outputs(2, &[("x", 1.1, 0.1)], CSV, "physics:\n  eta: 0.94\n");
        let r = review("t", &base, &head).unwrap();
        assert_eq!(r.status, Status::WithinNoise);
        assert!(
            r.notes[0].contains("scene changed (`eta: 0.94`)"),
            "{:?}",
            r.notes
        );
        assert!(
            r.notes[1].contains("seed changed (1 -> 2)"),
            "{:?}",
            r.notes
        );
    }

    #[test]
    fn plotted_points_alone_make_a_change() {
        let base = outputs(1, &[("x", 1.0, 0.1)], CSV, "s\n");
        let moved = CSV.replace("0.8,0.01", "0.81,0.01");
        let head = outputs(1, &[("x", 1.0, 0.1)], &moved, "s\n");
        let r = review("t", &base, &head).unwrap();
        assert_eq!((r.status, r.points_changed), (Status::WithinNoise, 1));
        let sides = Sides {
            base: "b".into(),
            head: "h".into(),
        };
        let figs = overlays(
            "t",
            &csv(&base.csv.unwrap()).unwrap(),
            &csv(&head.csv.unwrap()).unwrap(),
            &sides,
        );
        assert_eq!(figs.len(), 1);
        let residual = &figs[0].1.panels[1].series[0].points;
        // (0.81 - 0.8) / sqrt(2) / 0.01, at the changed point only.
        assert_eq!(residual.len(), 2);
        assert!(
            (residual[1].y - 1.0 / 2f64.sqrt()).abs() < 1e-9,
            "{residual:?}"
        );
        assert_eq!(residual[0].y, 0.0);
    }

    #[test]
    fn a_target_on_one_side_has_moved() {
        let a = outputs(1, &[("x", 1.0, 0.1)], CSV, "s\n");
        let r = review("t", &Outputs::default(), &a).unwrap();
        assert_eq!(
            (r.status, r.notes[0].as_str()),
            (Status::Moved, "target added (no summary at the base)")
        );
    }

    #[test]
    fn malformed_files_name_their_origin() {
        let mut bad = outputs(1, &[("x", 1.0, 0.1)], CSV, "s\n");
        bad.summary = file("REV:figures/t.summary.yaml", "target: [");
        let e = review("t", &bad.clone(), &bad).unwrap_err();
        assert!(
            format!("{e:#}").contains("REV:figures/t.summary.yaml"),
            "{e:#}"
        );
        let e = csv(&File {
            origin: "c.csv".into(),
            text: "target,panel,series,e_ratio,x,y,y_err\nt,a,g,1,x,1,0\n".into(),
        })
        .unwrap_err();
        assert!(
            format!("{e:#}").contains("c.csv: row 2, field `x`"),
            "{e:#}"
        );
    }
}
