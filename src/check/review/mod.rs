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
use crate::output::{Point, Summary};
use anyhow::{Context, Result};
use std::collections::BTreeMap;

mod markdown;
mod overlay;

pub use markdown::{line, markdown};
pub use overlay::overlays;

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

#[cfg(test)]
mod tests {
    use super::markdown::z_text;
    use super::*;
    use std::fmt::Write;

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
