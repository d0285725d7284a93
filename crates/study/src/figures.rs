//! Line and bar figures as SVG and PNG (plotters, with an embedded DejaVu Sans
//! so the PNGs need no system fonts).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

const FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
const F: &str = "sans-serif";

/// Registers the embedded font (idempotent).
pub fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // An invalid embedded font would be a build defect; fall back to none silently is worse.
        plotters::style::register_font(F, FontStyle::Normal, FONT)
            .unwrap_or_else(|_| panic!("embedded DejaVu Sans is a valid TTF"));
    });
}

/// The palette: one colour per series, readable in print.
pub const COLORS: [RGBColor; 6] = [
    RGBColor(0, 0, 0),
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
];

/// A line of a line plot.
pub struct Line {
    /// Legend label.
    pub label: String,
    /// Points.
    pub points: Vec<(f64, f64)>,
    /// Colour index.
    pub color: usize,
    /// Dashed (reference curves).
    pub dashed: bool,
}

/// A line-plot panel.
pub struct LinePanel {
    /// Title.
    pub title: String,
    /// Axis labels with units.
    pub x_label: String,
    /// Y label.
    pub y_label: String,
    /// Lines.
    pub lines: Vec<Line>,
    /// Equal axis scales (trajectories).
    pub equal: bool,
}

/// One bar.
pub struct Bar {
    /// Legend label (the same label, the same colour).
    pub label: String,
    /// Height.
    pub value: f64,
    /// Error bar half-height (standard deviation), 0 for none.
    pub err: f64,
    /// Significance mark drawn above it.
    pub mark: Option<String>,
    /// Colour index.
    pub color: usize,
}

/// Bars sharing an x label.
pub struct Group {
    /// Label under the group.
    pub label: String,
    /// Bars.
    pub bars: Vec<Bar>,
}

/// A bar-chart panel.
pub struct BarPanel {
    /// Title.
    pub title: String,
    /// Y label with units.
    pub y_label: String,
    /// Groups.
    pub groups: Vec<Group>,
}

/// A panel of either kind.
pub enum Panel {
    /// Lines.
    Lines(LinePanel),
    /// Bars.
    Bars(BarPanel),
}

/// Width of a full-width figure [px].
pub const MIN_WIDTH: u32 = 1600;
const PANEL_HEIGHT: u32 = 560;
const TITLE_HEIGHT: u32 = 70;
const MARGIN: u32 = 14;
const X_LABEL_AREA: u32 = 50;
const Y_LABEL_AREA: u32 = 80;
const LEGEND_ROW: u32 = 26;

/// Writes `stem.svg` and `stem.png` with the panels side by side (`cols` per row), at least
/// [`MIN_WIDTH`] pixels wide, the title above them and each panel's legend below its axes.
pub fn save(
    dir: &Path,
    stem: &str,
    title: &str,
    panels: &[Panel],
    cols: usize,
) -> Result<(), String> {
    register_font();
    let rows = panels.len().div_ceil(cols);
    let size = (
        MIN_WIDTH.max(620 * cols as u32),
        TITLE_HEIGHT + PANEL_HEIGHT * rows as u32,
    );
    let svg = dir.join(format!("{stem}.svg"));
    let png = dir.join(format!("{stem}.png"));
    let (a, b) = rayon::join(
        || {
            draw(
                SVGBackend::new(&svg, size).into_drawing_area(),
                title,
                panels,
                cols,
            )
            .map_err(|e| format!("{}: {e}", svg.display()))
        },
        || {
            draw(
                BitMapBackend::new(&png, size).into_drawing_area(),
                title,
                panels,
                cols,
            )
            .map_err(|e| format!("{}: {e}", png.display()))
        },
    );
    a.and(b)
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    panels: &[Panel],
    cols: usize,
) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| format!("{x:?}");
    root.fill(&WHITE).map_err(e)?;
    let (top, body) = root.split_vertically(TITLE_HEIGHT);
    let (w, _) = top.dim_in_pixel();
    top.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, TITLE_HEIGHT as i32 / 2),
        (F, 26)
            .into_font()
            .into_text_style(&top)
            .pos(Pos::new(HPos::Center, VPos::Center)),
    ))
    .map_err(e)?;
    let rows = panels.len().div_ceil(cols);
    let areas = body.split_evenly((rows, cols));
    for (area, panel) in areas.iter().zip(panels) {
        let entries = legend_entries(panel);
        // About 9 px per character of the 16 px font, plus the swatch.
        let (aw, _) = area.dim_in_pixel();
        let longest = entries
            .iter()
            .map(|e| e.0.chars().count())
            .max()
            .unwrap_or(1);
        let usable = aw.saturating_sub(2 * MARGIN + Y_LABEL_AREA) as usize;
        let per_row = (usable / (longest * 9 + 48)).clamp(1, 4);
        let legend_h = LEGEND_ROW * entries.len().div_ceil(per_row) as u32 + 20;
        let (_, h) = area.dim_in_pixel();
        let (chart_area, legend_area) = area.split_vertically(h.saturating_sub(legend_h));
        match panel {
            Panel::Lines(p) => lines(&chart_area, p).map_err(e)?,
            Panel::Bars(p) => bars(&chart_area, p).map_err(e)?,
        }
        legend(&legend_area, &entries, per_row).map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

/// (label, colour, dashed, bar) of a panel's series, without repeats.
fn legend_entries(panel: &Panel) -> Vec<(String, usize, bool, bool)> {
    let mut out: Vec<(String, usize, bool, bool)> = Vec::new();
    let mut push = |l: &str, c: usize, d: bool, b: bool| {
        if !out.iter().any(|x| x.0 == l) {
            out.push((l.to_string(), c, d, b));
        }
    };
    match panel {
        Panel::Lines(p) => p
            .lines
            .iter()
            .for_each(|l| push(&l.label, l.color, l.dashed, false)),
        Panel::Bars(p) => p
            .groups
            .iter()
            .flat_map(|g| &g.bars)
            .for_each(|b| push(&b.label, b.color, false, true)),
    }
    out
}

fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(String, usize, bool, bool)],
    per_row: usize,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (w, _) = area.dim_in_pixel();
    let left = (MARGIN + Y_LABEL_AREA) as i32;
    let col_w = (w as i32 - left - MARGIN as i32) / per_row as i32;
    for (i, (label, color, dashed, bar)) in entries.iter().enumerate() {
        let x = left + (i % per_row) as i32 * col_w;
        let y = 4 + (i / per_row) as i32 * LEGEND_ROW as i32 + LEGEND_ROW as i32 / 2;
        let c = COLORS[color % COLORS.len()];
        if *bar {
            area.draw(&Rectangle::new([(x, y - 7), (x + 22, y + 7)], c.filled()))?;
        } else if *dashed {
            for k in 0..3 {
                let x0 = x + k * 9;
                area.draw(&PathElement::new(
                    vec![(x0, y), (x0 + 5, y)],
                    ShapeStyle::from(&c).stroke_width(2),
                ))?;
            }
        } else {
            area.draw(&PathElement::new(
                vec![(x, y), (x + 24, y)],
                ShapeStyle::from(&c).stroke_width(3),
            ))?;
        }
        area.draw(&Text::new(
            label.clone(),
            (x + 32, y),
            (F, 16)
                .into_font()
                .into_text_style(area)
                .pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    Ok(())
}

fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = v
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.06).max(1e-9);
    (lo - pad, hi + pad)
}

/// The panel's title above its chart; returns the area left for the chart.
fn titled<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    area.titled(title, (F, 20))
}

fn lines<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &LinePanel,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let area = titled(area, &p.title)?;
    let (mut x0, mut x1) = range(p.lines.iter().flat_map(|l| l.points.iter().map(|q| q.0)));
    let (mut y0, mut y1) = range(p.lines.iter().flat_map(|l| l.points.iter().map(|q| q.1)));
    if p.equal {
        // One metre is as many pixels along x as along y: the ranges follow the plot's shape.
        let (w, h) = area.dim_in_pixel();
        let pw = w.saturating_sub(2 * MARGIN + Y_LABEL_AREA).max(1) as f64;
        let ph = h.saturating_sub(2 * MARGIN + X_LABEL_AREA).max(1) as f64;
        let per_px = ((x1 - x0) / pw).max((y1 - y0) / ph);
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        (x0, x1) = (cx - per_px * pw / 2.0, cx + per_px * pw / 2.0);
        (y0, y1) = (cy - per_px * ph / 2.0, cy + per_px * ph / 2.0);
    }
    let mut chart = ChartBuilder::on(&area)
        .margin(MARGIN)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(Y_LABEL_AREA)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(&p.x_label)
        .y_desc(&p.y_label)
        .label_style((F, 15))
        .axis_desc_style((F, 16))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for l in &p.lines {
        let c = COLORS[l.color % COLORS.len()];
        let style = ShapeStyle::from(&c).stroke_width(2);
        if l.dashed {
            chart.draw_series(DashedLineSeries::new(l.points.iter().copied(), 9, 6, style))?;
        } else {
            chart.draw_series(LineSeries::new(l.points.iter().copied(), style))?;
        }
    }
    Ok(())
}

fn bars<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &BarPanel,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let area = titled(area, &p.title)?;
    let per = p.groups.iter().map(|g| g.bars.len()).max().unwrap_or(1) as f64;
    let n = p.groups.len() as f64;
    let values = p.groups.iter().flat_map(|g| {
        g.bars
            .iter()
            .flat_map(|b| [b.value + b.err, b.value - b.err, 0.0])
    });
    let (y0, y1) = range(values);
    let y1 = y1 + (y1 - y0) * 0.12; // room for the marks
    let mut chart = ChartBuilder::on(&area)
        .margin(MARGIN)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(Y_LABEL_AREA)
        .build_cartesian_2d(0.0..n, y0..y1)?;
    let labels: Vec<String> = p.groups.iter().map(|g| g.label.clone()).collect();
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(p.groups.len() * 2 + 1)
        .x_label_formatter(&|x| {
            let i = x.floor() as usize;
            if (x - i as f64 - 0.5).abs() < 0.01 && i < labels.len() {
                labels[i].clone()
            } else {
                String::new()
            }
        })
        .y_desc(&p.y_label)
        .label_style((F, 15))
        .axis_desc_style((F, 16))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    let width = 0.8 / per;
    for (gi, g) in p.groups.iter().enumerate() {
        for (bi, b) in g.bars.iter().enumerate() {
            let x = gi as f64 + 0.1 + bi as f64 * width;
            let c = COLORS[b.color % COLORS.len()];
            let v = if b.value.is_finite() { b.value } else { 0.0 };
            chart.draw_series(std::iter::once(Rectangle::new(
                [(x, 0.0), (x + width * 0.9, v)],
                c.filled(),
            )))?;
            if b.err > 0.0 && b.err.is_finite() {
                let xm = x + width * 0.45;
                chart.draw_series(std::iter::once(PathElement::new(
                    vec![(xm, v - b.err), (xm, v + b.err)],
                    BLACK.stroke_width(1),
                )))?;
            }
            if let Some(m) = &b.mark {
                let top = if v >= 0.0 { v + b.err.max(0.0) } else { 0.0 };
                chart.draw_series(std::iter::once(Text::new(
                    m.clone(),
                    (x, top + (y1 - y0) * 0.02),
                    (F, 13).into_font(),
                )))?;
            }
        }
    }
    Ok(())
}

/// A circle of radius r about the origin as a polyline.
pub fn circle(r: f64) -> Vec<(f64, f64)> {
    (0..=180)
        .map(|k| {
            let a = k as f64 * std::f64::consts::PI / 90.0;
            (r * a.cos(), r * a.sin())
        })
        .collect()
}
