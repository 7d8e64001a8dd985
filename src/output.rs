//! What a target produces: a [`Summary`] of named statistics and the
//! [`FigureData`] it plots, and their atomic writing to disk.

use crate::scene::Quality;
use crate::stats::Estimate;
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Whether `name` starts with `pattern`, where each `*` of the pattern
/// stands for any run of characters.
pub(crate) fn selects(pattern: &str, name: &str) -> bool {
    let mut parts = pattern.split('*');
    let first = parts.next().unwrap_or("");
    let Some(mut rest) = name.strip_prefix(first) else {
        return false;
    };
    for part in parts {
        match rest.find(part) {
            Some(i) => rest = &rest[i + part.len()..],
            None => return false,
        }
    }
    true
}

/// One named statistic of a summary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Statistic {
    /// Dotted name, stable across runs (the key of golden comparisons).
    pub name: String,
    /// Estimate.
    pub value: f64,
    /// Standard error; 0 for an exact (closed-form) value.
    pub stderr: f64,
    /// The value the paper quotes, where it quotes one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub paper: Option<f64>,
    /// Shown in the report's headline table.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub headline: bool,
}

impl Statistic {
    /// A statistic from an estimate.
    pub fn new(name: impl Into<String>, e: Estimate) -> Self {
        Self {
            name: name.into(),
            value: e.value,
            stderr: e.stderr,
            paper: None,
            headline: false,
        }
    }

    /// Attaches the paper's quoted value (and marks the statistic headline).
    pub fn paper(mut self, value: f64) -> Self {
        self.paper = Some(value);
        self.headline = true;
        self
    }

    /// Marks the statistic for the report's headline table.
    pub(crate) fn headline(mut self) -> Self {
        self.headline = true;
        self
    }

    /// The estimate.
    pub fn estimate(&self) -> Estimate {
        Estimate {
            value: self.value,
            stderr: self.stderr,
        }
    }
}

/// A target's summary: provenance and named statistics
/// (written as `<id>.summary.yaml`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Summary {
    /// Target id.
    pub target: String,
    /// Quality profile run.
    pub quality: Quality,
    /// Base seed of the scene.
    pub seed: u64,
    /// How the per-replica seeds derive from the base seed.
    pub seeds: String,
    /// Version of the code that produced it (crate version and git commit).
    pub code_version: String,
    /// The code versions that computed the replicas' records, where not
    /// `code_version` alone: a merge of parts from earlier code, each
    /// vouched for by a replica recomputed by `code_version`
    /// (`pipeline::partial::merge`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub records_from: Vec<String>,
    /// Independent replicas behind every statistical error (the degrees of
    /// freedom of a golden comparison: see `stats::tolerance`). Stamped by
    /// [`crate::target::Target`] when the replicas are aggregated.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub replicas: Option<u64>,
    /// The scene file run, where it is not the committed
    /// `paper/scenes/<id>.yaml` or was overridden (the effective scene is
    /// written beside the summary as `<id>.scene.yaml`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scene: Option<String>,
    /// The `--set` overrides applied to the scene, in order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub overrides: Vec<String>,
    /// What the verdict rules need to know of the scene run (box size,
    /// bins, windows, the heating cases), so that a summary of any scene can
    /// be judged without its scene file.
    #[serde(default, skip_serializing_if = "Geometry::is_empty")]
    pub geometry: Geometry,
    /// Named statistics.
    pub statistics: Vec<Statistic>,
}

impl Summary {
    /// The statistic called `name`.
    pub fn get(&self, name: &str) -> Option<&Statistic> {
        self.statistics.iter().find(|s| s.name == name)
    }

    /// A hand-made summary for the unit tests: `statistics` of target `id`
    /// at quick quality, seed `seed`, 4 replicas, nothing else recorded.
    #[cfg(test)]
    pub(crate) fn for_test(id: &str, seed: u64, statistics: Vec<Statistic>) -> Self {
        Self {
            target: id.into(),
            quality: crate::scene::Quality::Quick,
            seed,
            seeds: String::new(),
            code_version: String::new(),
            records_from: Vec::new(),
            replicas: Some(4),
            scene: None,
            overrides: Vec::new(),
            geometry: Geometry::default(),
            statistics,
        }
    }
}

/// A scene's geometry as its summary records it: named numbers and lists
/// of numbers, in name order.
pub type Geometry = std::collections::BTreeMap<String, Param>;

/// One entry of a [`Geometry`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Param {
    /// A number (a length, a count).
    Number(f64),
    /// A list of numbers (heating cases, window edges).
    List(Vec<f64>),
}

impl From<f64> for Param {
    fn from(x: f64) -> Self {
        Param::Number(x)
    }
}

impl From<Vec<f64>> for Param {
    fn from(x: Vec<f64>) -> Self {
        Param::List(x)
    }
}

/// Builds a [`Geometry`] from `(name, value)` pairs.
pub fn geometry<const N: usize>(entries: [(&str, Param); N]) -> Geometry {
    entries
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect()
}

/// How long a target's last computed run took, written beside its outputs
/// as `<id>.time.yaml` (a run skipped as up to date leaves it alone). It is
/// a measurement of the machine, so it stays out of the summary, which must
/// be reproducible bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunTime {
    /// Target id.
    pub target: String,
    /// Quality profile run.
    pub quality: Quality,
    /// Wall time of simulation, aggregation and writing, in seconds.
    pub seconds: f64,
    /// Worker threads.
    pub threads: usize,
}

impl RunTime {
    /// `<dir>/<id>.time.yaml`.
    pub fn path(dir: &Path, id: &str) -> PathBuf {
        dir.join(format!("{id}.time.yaml"))
    }
}

/// Colours in the renderer's palette; [`Series::color`] wraps around it.
pub(crate) const COLOURS: usize = 6;

/// A panel's plotted series style.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mark {
    /// Open circles with error bars.
    Circle,
    /// Crosses with error bars.
    Cross,
    /// Filled squares with error bars.
    Square,
    /// A solid line.
    Solid,
    /// A dashed line.
    Dashed,
    /// A dotted line.
    Dotted,
    /// A thin solid line (a secondary reference beside the solid curves).
    Thin,
    /// Filled discs of diameter 1 in data units, centred at the points
    /// (pictures of configurations).
    Disc,
    /// A shaded band of one standard error about the points, without a
    /// line (under the line of the same points: an overlay's error band).
    Band,
    /// Not drawn: a series the CSV exports beside the plotted ones (the
    /// species' own profiles behind a plotted ratio, say).
    Data,
}

impl Mark {
    /// Whether the series is drawn as symbols (with error bars) rather than a line.
    pub(crate) fn is_symbol(self) -> bool {
        matches!(self, Self::Circle | Self::Cross | Self::Square)
    }
}

/// One plotted point; `y_err` is a standard error (0 where exact).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// Abscissa.
    pub x: f64,
    /// Ordinate.
    pub y: f64,
    /// Standard error of `y`.
    pub y_err: f64,
}

impl Point {
    /// A point of an estimate at `x`, its error bar the estimate's error.
    pub fn new(x: f64, e: Estimate) -> Self {
        Self {
            x,
            y: e.value,
            y_err: e.stderr,
        }
    }

    /// An exact point (no error bar).
    pub fn exact(x: f64, y: f64) -> Self {
        Self { x, y, y_err: 0.0 }
    }

    /// The exact points of `f` at `xs` (a closed-form curve).
    pub fn curve(xs: &[f64], f: impl Fn(f64) -> f64) -> Vec<Self> {
        xs.iter().map(|&x| Self::exact(x, f(x))).collect()
    }
}

/// A plotted series.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Series name (CSV `series` column), e.g. `model2`.
    pub name: String,
    /// Legend label; `None` keeps it out of the legend.
    pub label: Option<String>,
    /// Heating case `E_b/E_a`, which also picks the colour.
    pub e_ratio: f64,
    /// Colour index into the palette.
    pub color: usize,
    /// Symbol or line style.
    pub mark: Mark,
    /// For a symbol series, the line style joining its points (and shown
    /// with the symbol in the legend key); `None` draws symbols alone.
    pub join: Option<Mark>,
    /// The data.
    pub points: Vec<Point>,
}

impl Series {
    /// A series drawn in `mark` and colour `color`, its points unjoined and
    /// of no heating case (`e_ratio` NaN) until [`Series::case`] sets one;
    /// a `label` of `None` keeps it out of the legend.
    pub fn new(
        name: impl Into<String>,
        label: impl Into<Option<String>>,
        color: usize,
        mark: Mark,
        points: Vec<Point>,
    ) -> Self {
        Self {
            name: name.into(),
            label: label.into(),
            e_ratio: f64::NAN,
            color,
            mark,
            join: None,
            points,
        }
    }

    /// The series of heating case `e_ratio`.
    pub fn case(mut self, e_ratio: f64) -> Self {
        self.e_ratio = e_ratio;
        self
    }

    /// Joins a symbol series' points with the line style `join`; `None`
    /// leaves them unjoined.
    pub fn joined(mut self, join: impl Into<Option<Mark>>) -> Self {
        self.join = join.into();
        self
    }
}

/// A text note drawn at data coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Note {
    /// Position (data coordinates).
    pub x: f64,
    /// Position (data coordinates).
    pub y: f64,
    /// The text.
    pub text: String,
    /// Colour index into the palette.
    pub color: usize,
}

/// One panel of a figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// Panel id (CSV `panel` column), e.g. `a`.
    pub id: String,
    /// Caption drawn above the panel.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// Logarithmic x axis.
    pub x_log: bool,
    /// Logarithmic y axis (points at y <= 0 are not drawn).
    pub y_log: bool,
    /// x range.
    pub x_range: (f64, f64),
    /// y range.
    pub y_range: (f64, f64),
    /// Series, drawn in order.
    pub series: Vec<Series>,
    /// Text notes.
    pub notes: Vec<Note>,
    /// Where the legend goes: a corner of the plot known to be empty of
    /// data, or beside the plot.
    pub legend: Legend,
    /// Draw x and y to the same scale. A figure whose panels all have it
    /// stacks them in one column at one common scale, each panel as tall as
    /// its y range needs; otherwise the ranges are widened to fit the panel.
    pub equal_aspect: bool,
}

/// Legend placement inside a panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Legend {
    /// Top, right.
    UpperRight,
    /// Top, centre.
    UpperMiddle,
    /// Bottom, right.
    LowerRight,
    /// Bottom, centre.
    LowerMiddle,
    /// Beside the plot, to its right: never over data, for panels with no
    /// empty corner.
    Right,
}

/// Everything a figure draws.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureData {
    /// Target id.
    pub target: String,
    /// Panels, laid out side by side.
    pub panels: Vec<Panel>,
}

impl FigureData {
    /// The tidy CSV of every plotted point: `target,panel,series,e_ratio,x,y,y_err`.
    pub(crate) fn to_csv(&self) -> anyhow::Result<Vec<u8>> {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(["target", "panel", "series", "e_ratio", "x", "y", "y_err"])?;
        for p in &self.panels {
            for s in &p.series {
                for pt in &s.points {
                    w.write_record([
                        self.target.clone(),
                        p.id.clone(),
                        s.name.clone(),
                        s.e_ratio.to_string(),
                        pt.x.to_string(),
                        pt.y.to_string(),
                        pt.y_err.to_string(),
                    ])?;
                }
            }
        }
        Ok(w.into_inner()?)
    }
}

/// A temporary path beside `path`, with the same extension (plotters picks
/// the image format from it).
pub(crate) fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ext = path
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.tmp-{}{ext}", std::process::id()))
}

/// Writes `bytes` to `path` atomically: a temporary file beside it, then a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let tmp = temp_path(path);
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Formats an estimate for prose: exact values with 4 decimals, estimates
/// as `value ± stderr` with the error's leading digits.
pub(crate) fn format_estimate(s: &Statistic) -> String {
    if s.stderr == 0.0 {
        format!("{:.4}", s.value)
    } else {
        let digits = (-(s.stderr.log10().floor()) as i32 + 1).clamp(1, 9) as usize;
        format!("{:.*} ± {:.*}", digits, s.value, digits, s.stderr)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_leaves_only_the_target() {
        let dir = std::env::temp_dir().join(format!("repro-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("x.csv");
        write_atomic(&p, b"a,b\n").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"a,b\n");
        let names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
