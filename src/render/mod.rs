//! Renders [`FigureData`] to PNG and SVG with plotters, using the bundled
//! DejaVu Sans font (`src/render/fonts/`, Bitstream Vera licence) so that no
//! system font is needed.

use crate::output::{FigureData, Legend, Mark, Panel, write_atomic};
use anyhow::{Result, anyhow};
use plotters::coord::Shift;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::element::{Drawable, ErrorBar, PointCollection};
use plotters::prelude::*;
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
pub(crate) const PALETTE: [RGBColor; 6] = [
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

fn size(fig: &FigureData) -> (u32, u32) {
    let (rows, cols) = grid(fig);
    (PANEL_SIZE.0 * cols as u32, PANEL_SIZE.1 * rows as u32)
}

/// Writes the figure as a PNG at `path`: drawn into an RGB buffer, encoded
/// with the `png` crate, and written atomically (temporary file, rename).
pub fn png(fig: &FigureData, path: &Path) -> Result<()> {
    register_font()?;
    let (w, h) = size(fig);
    let mut rgb = vec![0u8; 3 * (w * h) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        draw(&root, fig)?;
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
    register_font()?;
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, size(fig)).into_drawing_area();
        draw(&root, fig)?;
        root.present().map_err(|e| anyhow!("rendering svg: {e}"))?;
    }
    Ok(s)
}

fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("plotting: {e}")
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &FigureData) -> Result<()> {
    root.fill(&WHITE).map_err(err)?;
    let areas = root.split_evenly(grid(fig));
    for (area, panel) in areas.iter().zip(&fig.panels) {
        draw_panel(area, panel)?;
    }
    Ok(())
}

fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, panel: &Panel) -> Result<()> {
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
            (w as f64 - 90.0 - 36.0).max(1.0),
            (h as f64 - 70.0 - 36.0 - 40.0).max(1.0),
        );
        let scale = ((x1 - x0) / pw).max((y1 - y0) / ph);
        let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        (x0, x1) = (cx - 0.5 * scale * pw, cx + 0.5 * scale * pw);
        (y0, y1) = (cy - 0.5 * scale * ph, cy + 0.5 * scale * ph);
    }
    if panel.x_log {
        let chart = builder
            .build_cartesian_2d((x0..x1).log_scale(), y0..y1)
            .map_err(err)?;
        draw_series(chart, panel)
    } else {
        let chart = builder.build_cartesian_2d(x0..x1, y0..y1).map_err(err)?;
        draw_series(chart, panel)
    }
}

fn draw_series<'a, DB, X>(
    mut chart: ChartContext<'a, DB, Cartesian2d<X, RangedCoordf64>>,
    panel: &Panel,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .configure_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .label_style((FONT, 22))
        .axis_desc_style((FONT, 28))
        // Rounded: tick positions like 0.4 arrive as 0.4000000000001.
        .x_label_formatter(&|x| format!("{}", (x * 1e6).round() / 1e6))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(210, 210, 210))
        .draw()
        .map_err(err)?;
    let mut any_label = false;
    for s in &panel.series {
        let color = PALETTE[s.color % PALETTE.len()];
        let pts: Vec<(f64, f64)> = s.points.iter().map(|p| (p.x, p.y)).collect();
        let line = color.stroke_width(3);
        if s.points.iter().any(|p| p.y_err > 0.0) {
            // One standard error: bold bars on symbols, thin ones on lines.
            let (style, cap) = if s.mark.is_symbol() {
                (color.stroke_width(2), 10)
            } else {
                (color.mix(0.6).stroke_width(1), 4)
            };
            chart
                .draw_series(s.points.iter().map(|p| {
                    ErrorBar::new_vertical(p.x, p.y - p.y_err, p.y, p.y + p.y_err, style, cap)
                }))
                .map_err(err)?;
        }
        let anno = match s.mark {
            Mark::Solid => chart.draw_series(LineSeries::new(pts, line)).map_err(err)?,
            Mark::Thin => chart
                .draw_series(LineSeries::new(pts, color.stroke_width(1)))
                .map_err(err)?,
            Mark::Dashed => chart
                .draw_series(DashedLineSeries::new(pts, 14, 9, line))
                .map_err(err)?,
            Mark::Dotted => chart
                .draw_series(DashedLineSeries::new(pts, 3, 6, line))
                .map_err(err)?,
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
            Mark::Circle | Mark::Cross | Mark::Square => {
                let mark = s.mark;
                chart
                    .draw_series(
                        s.points
                            .iter()
                            .map(move |p| Symbol::new(mark, (p.x, p.y), color)),
                    )
                    .map_err(err)?
            }
        };
        if let Some(label) = &s.label {
            any_label = true;
            let mark = s.mark;
            anno.label(label)
                .legend(move |(x, y)| Symbol::new(mark, (x + 14, y), color));
        }
    }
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
    if any_label {
        chart
            .configure_series_labels()
            .position(match panel.legend {
                Legend::UpperRight => SeriesLabelPosition::UpperRight,
                Legend::UpperMiddle => SeriesLabelPosition::UpperMiddle,
                Legend::LowerRight => SeriesLabelPosition::LowerRight,
                Legend::LowerMiddle => SeriesLabelPosition::LowerMiddle,
            })
            .label_font((FONT, 20))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

/// A symbol drawn at a coordinate: circle, cross or square, or a line
/// style's legend swatch.
struct Symbol<C> {
    mark: Mark,
    at: C,
    color: RGBColor,
}

impl<C> Symbol<C> {
    fn new(mark: Mark, at: C, color: RGBColor) -> Self {
        Self { mark, at, color }
    }
}

impl<'b, C: 'b> PointCollection<'b, C> for &'b Symbol<C> {
    type Point = &'b C;
    type IntoIter = std::iter::Once<&'b C>;
    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.at)
    }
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
                // Legend swatch of a line style: a short stroke, gapped for dashes/dots.
                let s = self
                    .color
                    .stroke_width(if self.mark == Mark::Thin { 1 } else { 3 });
                let (len, gap) = match self.mark {
                    Mark::Solid | Mark::Thin => (28, 0),
                    Mark::Dashed => (9, 5),
                    _ => (3, 5),
                };
                let mut x0 = x - 14;
                while x0 < x + 14 {
                    backend.draw_line((x0, y), ((x0 + len).min(x + 14), y), &s)?;
                    x0 += len + gap.max(1);
                }
            }
        }
        Ok(())
    }
}
