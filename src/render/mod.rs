//! Renders [`FigureData`] to PNG and SVG with plotters, using the bundled
//! DejaVu Sans font (`src/render/fonts/`, Bitstream Vera licence) so that no
//! system font is needed.

use crate::output::{COLOURS, FigureData, Legend, Mark, Panel, Series, write_atomic};
use anyhow::{Result, anyhow};
use plotters::coord::Shift;
use plotters::coord::ranged1d::{BoldPoints, Ranged, ValueFormatter};
use plotters::element::{Drawable, ErrorBar, PointCollection};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters_backend::{BackendCoord, DrawingErrorKind};
use std::path::Path;
use std::sync::Once;

/// The registered font family name.
const FONT: &str = "sans-serif";
static FONT_BYTES: &[u8] = include_bytes!("fonts/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

/// Pixel size of one panel.
const PANEL_SIZE: (u32, u32) = (900, 680);

/// Colour-blind-safe palette (Okabe-Ito), indexed by [`crate::output::Series::color`].
pub(crate) const PALETTE: [RGBColor; COLOURS] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

fn register_font() -> Result<()> {
    let mut ok = true;
    REGISTER.call_once(|| {
        ok = plotters::style::register_font(FONT, FontStyle::Normal, FONT_BYTES).is_ok();
    });
    if ok {
        Ok(())
    } else {
        Err(anyhow!("the bundled font could not be loaded"))
    }
}

/// Rows and columns of panels: one row of up to three, four as two by two.
fn grid(fig: &FigureData) -> (usize, usize) {
    let n = fig.panels.len().max(1);
    let cols = if n == 4 { 2 } else { n.min(3) };
    (n.div_ceil(cols), cols)
}

/// Pixels a panel spends outside its plotting area, (x, y): margins, label
/// areas and caption (see [`draw_panel`]).
const CHROME: (u32, u32) = (90 + 2 * 18, 70 + 2 * 18 + 40);

/// Tick labels per axis; [`tick_decimals`] sees the same ticks the mesh draws.
const N_LABELS: usize = 10;

/// Font size of legend labels, and the width of a legend key.
const LEGEND_FONT: u32 = 20;
const LEGEND_KEY: i32 = 28;

/// Width of a legend drawn beside the plot ([`Legend::Right`]), 0 otherwise.
fn legend_width(panel: &Panel) -> u32 {
    if panel.legend != Legend::Right {
        return 0;
    }
    let font = (FONT, LEGEND_FONT).into_font();
    panel
        .series
        .iter()
        .filter_map(|s| s.label.as_deref())
        .map(|l| font.box_size(l).map_or(0, |(w, _)| w))
        .max()
        .map_or(0, |w| w + LEGEND_KEY as u32 + 48)
}

/// A panel's place in the figure: `(left, top, width, height)` in pixels.
type Cell = (i32, i32, u32, u32);

/// Where each panel goes, and the
/// figure's size. Panels that all keep equal aspect are stacked in one
/// column at one common scale (data units per pixel), each as tall as its
/// y range needs, so that no panel carries empty space; others sit in
/// [`grid`] cells of [`PANEL_SIZE`], widened by any legend beside the plot.
fn layout(fig: &FigureData, arrange: Arrange) -> (Vec<Cell>, (u32, u32)) {
    let legend = fig.panels.iter().map(legend_width).max().unwrap_or(0);
    let width = PANEL_SIZE.0 + legend;
    if arrange == Arrange::Column {
        let mut top = 0;
        let mut cells = Vec::new();
        for k in 0..fig.panels.len() {
            let h = if k == 0 { PANEL_SIZE.1 } else { COLUMN_BELOW };
            cells.push((0, top as i32, width, h));
            top += h;
        }
        return (cells, (width, top));
    }
    if !fig.panels.is_empty() && fig.panels.iter().all(|p| p.equal_aspect) {
        let extent = |r: (f64, f64)| (r.1 - r.0).abs().max(f64::MIN_POSITIVE);
        let widest = fig
            .panels
            .iter()
            .map(|p| extent(p.x_range))
            .fold(0.0, f64::max);
        let pixels_per_unit = f64::from(PANEL_SIZE.0 - CHROME.0) / widest;
        let mut top = 0;
        let mut cells = Vec::new();
        for p in &fig.panels {
            let h = CHROME.1 + (pixels_per_unit * extent(p.y_range)).ceil() as u32;
            cells.push((0, top as i32, width, h));
            top += h;
        }
        return (cells, (width, top));
    }
    let (rows, cols) = grid(fig);
    let cells = (0..fig.panels.len())
        .map(|k| {
            let (r, c) = ((k / cols) as u32, (k % cols) as u32);
            (
                (c * width) as i32,
                (r * PANEL_SIZE.1) as i32,
                width,
                PANEL_SIZE.1,
            )
        })
        .collect();
    (cells, (width * cols as u32, PANEL_SIZE.1 * rows as u32))
}

/// How a figure's panels are placed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arrange {
    /// The figures' layout (`layout`): a row of up to three, four as two
    /// by two, equal-aspect panels stacked.
    Grid,
    /// One column, the first panel full size and the others below it
    /// shorter (a plot over its residuals).
    Column,
}

/// Height of a panel below the first in [`Arrange::Column`].
const COLUMN_BELOW: u32 = 420;

/// The fewest decimals that print every tick exactly, so that an axis has
/// one format (`0.80, 0.85, 0.90`, not `0.8, 0.85, 0.9`).
fn tick_decimals(ticks: &[f64]) -> usize {
    let spacing = ticks
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .filter(|d| *d > 0.0)
        .fold(f64::INFINITY, f64::min);
    let tol = if spacing.is_finite() {
        1e-6 * spacing
    } else {
        1e-9
    };
    (0..=6)
        .find(|&d| {
            let scale = 10f64.powi(d as i32);
            ticks
                .iter()
                .all(|t| ((t * scale).round() / scale - t).abs() <= tol)
        })
        .unwrap_or(6)
}

/// A tick label with `decimals` places; never `-0`.
fn tick_label(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

/// Writes the figure as a PNG at `path`: drawn into an RGB buffer, encoded
/// with the `png` crate, and written atomically (temporary file, rename).
pub fn png(fig: &FigureData, path: &Path) -> Result<()> {
    png_arranged(fig, Arrange::Grid, path)
}

/// [`png()`] with the panels placed by `arrange`.
pub fn png_arranged(fig: &FigureData, arrange: Arrange, path: &Path) -> Result<()> {
    register_font()?;
    let (w, h) = layout(fig, arrange).1;
    let mut rgb = vec![0u8; 3 * (w * h) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        draw(&root, fig, arrange)?;
        root.present()
            .map_err(|e| anyhow!("rendering {}: {e}", path.display()))?;
    }
    let mut bytes = Vec::new();
    {
        let mut enc = ::png::Encoder::new(&mut bytes, w, h);
        enc.set_color(::png::ColorType::Rgb);
        enc.set_depth(::png::BitDepth::Eight);
        let mut writer = enc.write_header()?;
        writer.write_image_data(&rgb)?;
    }
    write_atomic(path, &bytes)?;
    Ok(())
}

/// The figure as an SVG document.
pub fn svg(fig: &FigureData) -> Result<String> {
    svg_arranged(fig, Arrange::Grid)
}

/// [`svg`] with the panels placed by `arrange`.
pub fn svg_arranged(fig: &FigureData, arrange: Arrange) -> Result<String> {
    register_font()?;
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, layout(fig, arrange).1).into_drawing_area();
        draw(&root, fig, arrange)?;
        root.present().map_err(|e| anyhow!("rendering svg: {e}"))?;
    }
    Ok(s)
}

fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("plotting: {e}")
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &FigureData,
    arrange: Arrange,
) -> Result<()> {
    root.fill(&WHITE).map_err(err)?;
    for (&(x, y, w, h), panel) in layout(fig, arrange).0.iter().zip(&fig.panels) {
        draw_panel(&root.clone().shrink((x, y), (w, h)), panel)?;
    }
    Ok(())
}

fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, panel: &Panel) -> Result<()> {
    let legend = legend_width(panel);
    let (plot, beside) = area.split_horizontally(area.dim_in_pixel().0.saturating_sub(legend));
    if legend > 0 {
        draw_legend_beside(&beside, panel)?;
    }
    let area = &plot;
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(&panel.title, (FONT, 28))
        .margin(18)
        .x_label_area_size(70)
        .y_label_area_size(90);
    let (mut x0, mut x1) = panel.x_range;
    let (mut y0, mut y1) = panel.y_range;
    if panel.equal_aspect {
        // The plotting area left after the margins, label areas and caption.
        let (w, h) = area.dim_in_pixel();
        let (pw, ph) = (
            f64::from(w.saturating_sub(CHROME.0).max(1)),
            f64::from(h.saturating_sub(CHROME.1).max(1)),
        );
        let scale = ((x1 - x0) / pw).max((y1 - y0) / ph);
        let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        (x0, x1) = (cx - 0.5 * scale * pw, cx + 0.5 * scale * pw);
        (y0, y1) = (cy - 0.5 * scale * ph, cy + 0.5 * scale * ph);
    }
    // One branch per axis pair: plotters types a log axis apart.
    match (panel.x_log, panel.y_log) {
        (false, false) => draw_series(
            builder.build_cartesian_2d(x0..x1, y0..y1).map_err(err)?,
            panel,
        ),
        (true, false) => draw_series(
            builder
                .build_cartesian_2d((x0..x1).log_scale(), y0..y1)
                .map_err(err)?,
            panel,
        ),
        (false, true) => draw_series(
            builder
                .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
                .map_err(err)?,
            panel,
        ),
        (true, true) => draw_series(
            builder
                .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
                .map_err(err)?,
            panel,
        ),
    }
}

/// Draws the panel into `chart`: mesh, series, notes and the legend inside
/// the plot (a [`Legend::Right`] legend is drawn beside it by [`draw_panel`]).
fn draw_series<'a, DB, X, Y>(
    mut chart: ChartContext<'a, DB, Cartesian2d<X, Y>>,
    panel: &Panel,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    draw_mesh(&mut chart, panel)?;
    let mut any_label = false;
    for s in panel.series.iter().filter(|s| s.mark != Mark::Data) {
        any_label |= draw_one_series(&mut chart, panel, s)?;
    }
    draw_notes(&mut chart, panel)?;
    if any_label && panel.legend != Legend::Right {
        draw_series_labels(&mut chart, panel)?;
    }
    Ok(())
}

/// Draws the axes, their labels and the grid; tick labels carry the fewest
/// decimals that print every tick exactly ([`tick_decimals`]).
fn draw_mesh<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    panel: &Panel,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let spec = chart.as_coord_spec();
    let dx = tick_decimals(&spec.x_spec().key_points(BoldPoints(N_LABELS)));
    let dy = tick_decimals(&spec.y_spec().key_points(BoldPoints(N_LABELS)));
    chart
        .configure_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .label_style((FONT, 22))
        .axis_desc_style((FONT, 28))
        .x_labels(N_LABELS)
        .y_labels(N_LABELS)
        .x_label_formatter(&|x| tick_label(*x, dx))
        .y_label_formatter(&|y| tick_label(*y, dy))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(210, 210, 210))
        .draw()
        .map_err(err)
}

/// Draws one series: its error bars, any joining line, its marks, and its
/// legend entry; whether it has a label (and so a legend entry).
fn draw_one_series<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    panel: &Panel,
    s: &Series,
) -> Result<bool>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let color = PALETTE[s.color % PALETTE.len()];
    let pts: Vec<(f64, f64)> = s.points.iter().map(|p| (p.x, p.y)).collect();
    if s.mark != Mark::Band && s.points.iter().any(|p| p.y_err > 0.0) {
        draw_error_bars(chart, s, color)?;
    }
    if let Some(join) = s.join {
        draw_line(chart, pts.clone(), join, color)?;
    }
    let anno = draw_marks(chart, panel, s, pts, color)?;
    let Some(label) = &s.label else {
        return Ok(false);
    };
    let (mark, join) = (s.mark, s.join);
    anno.label(label)
        .legend(move |(x, y)| Symbol::new(mark, join, (x + 14, y), color));
    Ok(true)
}

/// Draws one standard error of each point as a vertical bar: bold bars on
/// symbols, thin ones on lines.
fn draw_error_bars<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    s: &Series,
    color: RGBColor,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let (style, cap) = if s.mark.is_symbol() {
        (color.stroke_width(2), 10)
    } else {
        (color.mix(0.6).stroke_width(1), 4)
    };
    chart
        .draw_series(
            s.points.iter().map(|p| {
                ErrorBar::new_vertical(p.x, p.y - p.y_err, p.y, p.y + p.y_err, style, cap)
            }),
        )
        .map_err(err)?;
    Ok(())
}

/// Draws a series' points `pts` in its mark (line, discs half a data unit
/// across, shaded band of one standard error, or symbols); the drawn
/// series' annotation, for its legend entry.
fn draw_marks<'a, 'b, DB, X, Y>(
    chart: &'b mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    panel: &Panel,
    s: &Series,
    pts: Vec<(f64, f64)>,
    color: RGBColor,
) -> Result<&'b mut plotters::chart::SeriesAnno<'a, DB>>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    Ok(match s.mark {
        Mark::Solid | Mark::Thin | Mark::Dashed | Mark::Dotted | Mark::Data => {
            draw_line(chart, pts, s.mark, color)?
        }
        Mark::Disc => {
            let (xa, _) = chart.backend_coord(&(panel.x_range.0, 0.0));
            let (xb, _) = chart.backend_coord(&(panel.x_range.0 + 0.5, 0.0));
            let r = (xb - xa).unsigned_abs().max(1);
            chart
                .draw_series(
                    s.points
                        .iter()
                        .map(|p| Circle::new((p.x, p.y), r, color.filled())),
                )
                .map_err(err)?
        }
        Mark::Band => {
            let band: Vec<(f64, f64)> = s
                .points
                .iter()
                .map(|p| (p.x, p.y + p.y_err))
                .chain(s.points.iter().rev().map(|p| (p.x, p.y - p.y_err)))
                .collect();
            chart
                .draw_series(std::iter::once(Polygon::new(
                    band,
                    color.mix(0.18).filled(),
                )))
                .map_err(err)?
        }
        Mark::Circle | Mark::Cross | Mark::Square => {
            let mark = s.mark;
            chart
                .draw_series(
                    s.points
                        .iter()
                        .map(move |p| Symbol::new(mark, None, (p.x, p.y), color)),
                )
                .map_err(err)?
        }
    })
}

/// Draws the panel's text notes at their data coordinates.
fn draw_notes<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    panel: &Panel,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    for n in &panel.notes {
        let color = PALETTE[n.color % PALETTE.len()];
        chart
            .draw_series(std::iter::once(Text::new(
                n.text.clone(),
                (n.x, n.y),
                (FONT, 20).into_font().color(&color),
            )))
            .map_err(err)?;
    }
    Ok(())
}

/// Draws the legend inside the plot, at the corner `panel.legend` names.
fn draw_series_labels<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    panel: &Panel,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .configure_series_labels()
        .position(match panel.legend {
            Legend::UpperRight => SeriesLabelPosition::UpperRight,
            Legend::UpperMiddle => SeriesLabelPosition::UpperMiddle,
            Legend::LowerRight => SeriesLabelPosition::LowerRight,
            Legend::LowerMiddle | Legend::Right => SeriesLabelPosition::LowerMiddle,
        })
        .label_font((FONT, 20))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(160, 160, 160))
        .draw()
        .map_err(err)
}

/// Draws `pts` as a line in one of the line styles.
fn draw_line<'a, 'b, DB, X, Y>(
    chart: &'b mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    pts: Vec<(f64, f64)>,
    mark: Mark,
    color: RGBColor,
) -> Result<&'b mut plotters::chart::SeriesAnno<'a, DB>>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let line = color.stroke_width(3);
    match mark {
        Mark::Thin => chart.draw_series(LineSeries::new(pts, color.stroke_width(1))),
        Mark::Dashed => chart.draw_series(DashedLineSeries::new(pts, 14, 9, line)),
        Mark::Dotted => chart.draw_series(DashedLineSeries::new(pts, 3, 6, line)),
        _ => chart.draw_series(LineSeries::new(pts, line)),
    }
    .map_err(err)
}

/// The legend of a [`Legend::Right`] panel: its keys in a column beside
/// the plot, from the level of the plot's top.
fn draw_legend_beside<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
) -> Result<()> {
    let font = (FONT, LEGEND_FONT)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    let mut y = 18 + 40 + 12;
    for s in panel.series.iter().filter(|s| s.mark != Mark::Data) {
        let Some(label) = &s.label else { continue };
        let color = PALETTE[s.color % PALETTE.len()];
        area.draw(&Symbol::new(s.mark, s.join, (8 + LEGEND_KEY / 2, y), color))
            .map_err(err)?;
        area.draw(&Text::new(
            label.clone(),
            (8 + LEGEND_KEY + 12, y),
            font.clone(),
        ))
        .map_err(err)?;
        y += 30;
    }
    Ok(())
}

/// A symbol drawn at a coordinate (circle, cross, square or disc), or a
/// line style's legend key; with `join`, the key of symbols joined by a
/// line: the line's swatch with the symbol on it.
struct Symbol<C> {
    mark: Mark,
    join: Option<Mark>,
    at: C,
    color: RGBColor,
}

impl<C> Symbol<C> {
    fn new(mark: Mark, join: Option<Mark>, at: C, color: RGBColor) -> Self {
        Self {
            mark,
            join,
            at,
            color,
        }
    }
}

impl<'b, C: 'b> PointCollection<'b, C> for &'b Symbol<C> {
    type Point = &'b C;
    type IntoIter = std::iter::Once<&'b C>;
    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.at)
    }
}

/// A line style's legend key centred at `(x, y)`: a short stroke, gapped
/// for dashes and dots.
fn swatch<DB: DrawingBackend>(
    backend: &mut DB,
    (x, y): BackendCoord,
    mark: Mark,
    color: RGBColor,
) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
    let s = color.stroke_width(if mark == Mark::Thin { 1 } else { 3 });
    let (len, gap) = match mark {
        Mark::Dashed => (9, 5),
        Mark::Dotted => (3, 5),
        _ => (LEGEND_KEY, 0),
    };
    let half = LEGEND_KEY / 2;
    let mut x0 = x - half;
    while x0 < x + half {
        backend.draw_line((x0, y), ((x0 + len).min(x + half), y), &s)?;
        x0 += len + gap.max(1);
    }
    Ok(())
}

impl<C, DB: DrawingBackend> Drawable<DB> for Symbol<C> {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        mut pos: I,
        backend: &mut DB,
        _: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        let Some((x, y)) = pos.next() else {
            return Ok(());
        };
        if let Some(join) = self.join {
            swatch(backend, (x, y), join, self.color)?;
        }
        let r = 8;
        match self.mark {
            Mark::Circle => {
                backend.draw_circle((x, y), r as u32, &WHITE, true)?;
                backend.draw_circle((x, y), r as u32, &self.color.stroke_width(2), false)?;
            }
            Mark::Cross => {
                let s = self.color.stroke_width(3);
                backend.draw_line((x - r, y - r), (x + r, y + r), &s)?;
                backend.draw_line((x - r, y + r), (x + r, y - r), &s)?;
            }
            Mark::Disc => {
                backend.draw_circle((x, y), r as u32, &self.color.filled(), true)?;
            }
            Mark::Square => {
                backend.draw_rect(
                    (x - r + 1, y - r + 1),
                    (x + r - 1, y + r - 1),
                    &self.color,
                    true,
                )?;
            }
            Mark::Solid | Mark::Dashed | Mark::Dotted | Mark::Thin => {
                swatch(backend, (x, y), self.mark, self.color)?;
            }
            Mark::Band => {
                let half = LEGEND_KEY / 2;
                backend.draw_rect(
                    (x - half, y - r + 2),
                    (x + half, y + r - 2),
                    &self.color.mix(0.18),
                    true,
                )?;
            }
            Mark::Data => {}
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_share_one_format_and_never_read_minus_zero() {
        let ticks = [0.8, 0.85, 0.9000000000000001, 0.95];
        let d = tick_decimals(&ticks);
        assert_eq!(d, 2);
        let labels: Vec<_> = ticks.iter().map(|&t| tick_label(t, d)).collect();
        assert_eq!(labels, ["0.80", "0.85", "0.90", "0.95"]);
        assert_eq!(tick_decimals(&[1.0, 10.0, 100.0]), 0);
        assert_eq!(
            tick_label(-1e-17, tick_decimals(&[-0.2, -1e-17, 0.2])),
            "0.0"
        );
        assert_eq!(tick_label(-0.2, 1), "-0.2");
    }
}
