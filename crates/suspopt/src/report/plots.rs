//! SVG figures of a study (plotters): the common frame, the legend strip below the plot
//! (a legend never covers data), time responses of Z1 against W (Figs. 9–14, 16, 18) and
//! convergence; the Pareto fronts (Figs. 3–8) are [`super::front_figure`]'s. Colours are
//! [`super::palette`]'s, one per named design in every figure.

use plotters::prelude::*;

use crate::error::{Error, Result};

pub(crate) const SIZE: (u32, u32) = (720, 480);

/// The axis range of `values` with a margin: finite values only, and a valid range (start
/// below end, both finite) whatever they are — none, one, all equal or extreme.
pub(crate) fn range(values: impl Iterator<Item = f64> + Clone) -> std::ops::Range<f64> {
    let finite = values.filter(|v| v.is_finite());
    let lo = finite.clone().fold(f64::INFINITY, f64::min);
    let hi = finite.fold(f64::NEG_INFINITY, f64::max);
    if lo > hi {
        return 0.0..1.0;
    }
    let span = hi - lo;
    let pad = if span > 0.0 && span.is_finite() { 0.06 * span } else { 0.05 * lo.abs().max(1e-9) };
    let r = (lo - pad)..(hi + pad);
    if r.start.is_finite() && r.end.is_finite() && r.start < r.end {
        r
    } else {
        // Near the largest doubles: no margin outside them.
        let half = f64::MAX / 2.0;
        let (a, b) = (lo.clamp(-half, half), hi.clamp(-half, half));
        if a < b {
            a..b
        } else {
            (a - a.abs() * 0.05 - 1.0)..(a + a.abs() * 0.05 + 1.0)
        }
    }
}

/// Tick labels with as many decimals as the span needs.
fn ticks(span: f64) -> impl Fn(&f64) -> String {
    let decimals = (2 - span.abs().max(1e-12).log10().floor() as i32).clamp(0, 8) as usize;
    move |v: &f64| format!("{v:.decimals$}")
}

pub(crate) fn err(e: impl std::fmt::Display) -> Error {
    Error::Failed(format!("drawing a figure: {e}"))
}

type Chart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// The common frame of every figure: title, axes with names, ticks fitted to the span.
pub(crate) fn axes<'a, 'b>(
    root: &'a DrawingArea<SVGBackend<'b>, plotters::coord::Shift>,
    title: &str,
    x_label: &str,
    y_label: &str,
    xr: std::ops::Range<f64>,
    yr: std::ops::Range<f64>,
) -> Result<Chart<'a, 'b>> {
    let (xs, ys) = (xr.end - xr.start, yr.end - yr.start);
    framed(root, title, (x_label, &ticks(xs)), (y_label, &ticks(ys)), xr, yr)
}

/// The frame of [`axes`] with each axis's name and tick labels given.
pub(crate) fn framed<'a, 'b>(
    root: &'a DrawingArea<SVGBackend<'b>, plotters::coord::Shift>,
    title: &str,
    x: (&str, &dyn Fn(&f64) -> String),
    y: (&str, &dyn Fn(&f64) -> String),
    xr: std::ops::Range<f64>,
    yr: std::ops::Range<f64>,
) -> Result<Chart<'a, 'b>> {
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 20))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(80)
        .build_cartesian_2d(xr, yr)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(x.0)
        .y_desc(y.0)
        .x_label_formatter(x.1)
        .y_label_formatter(y.1)
        .light_line_style(WHITE.mix(0.0))
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()
        .map_err(err)?;
    Ok(chart)
}

/// A chart on `f64` axes.
pub(crate) type FloatChart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// Where a chart's data lie in its SVG: the pixels of the ends of each axis range, for the
/// explorer to draw on the figure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlotMap {
    /// x range (data) and the pixel columns of its ends.
    pub x: (f64, f64, i32, i32),
    /// y range (data) and the pixel rows of its ends.
    pub y: (f64, f64, i32, i32),
}

impl PlotMap {
    /// The mapping of `chart`, drawn on ranges `xr`, `yr`.
    pub(crate) fn of<DB: DrawingBackend>(
        chart: &FloatChart<'_, DB>,
        xr: &std::ops::Range<f64>,
        yr: &std::ops::Range<f64>,
    ) -> Self {
        let a = chart.backend_coord(&(xr.start, yr.start));
        let b = chart.backend_coord(&(xr.end, yr.end));
        Self { x: (xr.start, xr.end, a.0, b.0), y: (yr.start, yr.end, a.1, b.1) }
    }
}

/// A legend entry's sample.
#[derive(Clone, Copy)]
pub enum Swatch {
    /// A line of this width, px.
    Line(RGBColor, u32),
    /// A filled dot.
    Dot(RGBColor),
    /// A filled triangle.
    Triangle(RGBColor),
    /// An open triangle.
    OpenTriangle(RGBColor),
    /// A shaded band.
    Band(RGBColor),
}

/// A legend entry.
pub struct Key {
    /// Its text.
    pub name: String,
    /// Its sample.
    pub swatch: Swatch,
}

impl Key {
    /// An entry of `name` and its sample.
    pub fn new(name: impl Into<String>, swatch: Swatch) -> Self {
        Self { name: name.into(), swatch }
    }
}

const KEY_FONT: u32 = 13;
const KEY_ROW: u32 = 20;

/// Width of an entry, px: its sample, its text (about 7 px a character) and a gap.
fn key_width(k: &Key) -> i32 {
    30 + 7 * k.name.chars().count() as i32 + 18
}

/// The entries laid out in rows of at most `width` px: (row, x offset) per entry.
fn key_layout(keys: &[Key], width: i32) -> Vec<(i32, i32)> {
    let (mut row, mut x) = (0, 0);
    keys.iter()
        .map(|k| {
            let w = key_width(k);
            if x > 0 && x + w > width {
                row += 1;
                x = 0;
            }
            let at = (row, x);
            x += w;
            at
        })
        .collect()
}

/// Height of the legend strip of `keys` below a figure `width` px wide.
pub(crate) fn strip_height(keys: &[Key], width: u32) -> u32 {
    let rows = key_layout(keys, width as i32 - 100).last().map_or(0, |l| l.0 + 1);
    if rows == 0 {
        0
    } else {
        rows as u32 * KEY_ROW + 12
    }
}

/// Draws the legend strip in `area` (its whole width, entries from 80 px in).
pub(crate) fn draw_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    keys: &[Key],
) -> Result<()> {
    let width = area.dim_in_pixel().0 as i32;
    let font = ("sans-serif", KEY_FONT).into_font();
    for (k, (row, x)) in keys.iter().zip(key_layout(keys, width - 100)) {
        let (x, y) = (80 + x, 4 + row * KEY_ROW as i32 + KEY_ROW as i32 / 2);
        match k.swatch {
            Swatch::Line(c, w) => {
                area.draw(&PathElement::new(vec![(x, y), (x + 22, y)], c.stroke_width(w)))
            }
            Swatch::Dot(c) => area.draw(&Circle::new((x + 11, y), 5, c.filled())),
            Swatch::Triangle(c) => area.draw(&TriangleMarker::new((x + 11, y), 6, c.filled())),
            Swatch::OpenTriangle(c) => {
                area.draw(&TriangleMarker::new((x + 11, y), 6, c.stroke_width(2)))
            }
            Swatch::Band(c) => {
                area.draw(&Rectangle::new([(x, y - 6), (x + 22, y + 6)], c.mix(0.25).filled()))
            }
        }
        .map_err(err)?;
        area.draw(&Text::new(
            k.name.clone(),
            (x + 28, y - KEY_FONT as i32 / 2 - 1),
            font.clone().color(&BLACK),
        ))
        .map_err(err)?;
    }
    Ok(())
}

/// An SVG of `size` px plus the legend strip of `keys` below it: `draw` fills the upper
/// area.
pub(crate) fn with_strip(
    size: (u32, u32),
    keys: &[Key],
    draw: impl FnOnce(&DrawingArea<SVGBackend<'_>, plotters::coord::Shift>) -> Result<()>,
) -> Result<String> {
    let strip = strip_height(keys, size.0);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (size.0, size.1 + strip)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (upper, lower) = root.split_vertically(size.1);
        draw(&upper)?;
        draw_strip(&lower, keys)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// Draws each line, 2 px.
pub(crate) fn draw_lines<'a, DB: DrawingBackend + 'a>(
    chart: &mut FloatChart<'a, DB>,
    series: &[Line<'_>],
) -> Result<()> {
    for s in series {
        chart
            .draw_series(LineSeries::new(s.points.iter().copied(), s.colour.stroke_width(2)))
            .map_err(err)?;
    }
    Ok(())
}

/// The legend entries of lines.
pub(crate) fn line_keys(series: &[Line<'_>]) -> Vec<Key> {
    series.iter().map(|s| Key::new(s.name.clone(), Swatch::Line(s.colour, 2))).collect()
}

/// Tick labels of a category axis: `names[k]` at the integer k, nothing between.
pub(crate) fn category_labels(names: &[String]) -> impl Fn(&f64) -> String {
    let names = names.to_vec();
    move |v: &f64| {
        let k = v.round();
        if (v - k).abs() < 1e-6 && k >= 0.0 {
            names.get(k as usize).cloned().unwrap_or_default()
        } else {
            String::new()
        }
    }
}

/// Lines against a shared x axis (time, generation).
pub struct Line<'a> {
    /// Legend entry.
    pub name: String,
    /// Points.
    pub points: &'a [(f64, f64)],
    /// Colour.
    pub colour: RGBColor,
}

/// A shaded band about a line: its lower and upper edge at the same x.
pub struct Band {
    /// Legend entry.
    pub name: String,
    /// (x, lower, upper).
    pub points: Vec<(f64, f64, f64)>,
    /// Colour.
    pub colour: RGBColor,
}

/// A line chart.
pub fn lines(title: &str, x_label: &str, y_label: &str, series: &[Line<'_>]) -> Result<String> {
    lines_with_bands(title, x_label, y_label, series, &[])
}

/// A line chart with shaded bands behind the lines (the y range holds the bands too).
pub fn lines_with_bands(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Line<'_>],
    bands: &[Band],
) -> Result<String> {
    let mut keys = line_keys(series);
    keys.extend(bands.iter().map(|b| Key::new(b.name.clone(), Swatch::Band(b.colour))));
    with_strip(SIZE, &keys, |root| {
        let all = series.iter().flat_map(|s| s.points.iter().copied());
        let xr = {
            let r = range(all.clone().map(|p| p.0));
            let lo = series
                .iter()
                .flat_map(|s| s.points.first())
                .map(|p| p.0)
                .fold(f64::INFINITY, f64::min);
            let hi = series
                .iter()
                .flat_map(|s| s.points.last())
                .map(|p| p.0)
                .fold(f64::NEG_INFINITY, f64::max);
            if hi > lo {
                lo..hi
            } else {
                r
            }
        };
        let edges = bands.iter().flat_map(|b| b.points.iter().flat_map(|p| [p.1, p.2]));
        let yr = range(all.map(|p| p.1).chain(edges));
        let mut chart = axes(root, title, x_label, y_label, xr, yr)?;
        for b in bands {
            let mut outline: Vec<(f64, f64)> = b.points.iter().map(|p| (p.0, p.2)).collect();
            outline.extend(b.points.iter().rev().map(|p| (p.0, p.1)));
            chart
                .draw_series(std::iter::once(Polygon::new(outline, b.colour.mix(0.2).filled())))
                .map_err(err)?;
        }
        draw_lines(&mut chart, series)
    })
}

/// Colours of series that are no named design (each study's convergence).
const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// The colour of series `k` that is no named design.
pub fn palette(k: usize) -> RGBColor {
    PALETTE[k % PALETTE.len()]
}

#[cfg(test)]
mod tests {
    use super::range;

    #[test]
    fn every_range_is_valid() {
        let cases: [&[f64]; 8] = [
            &[],
            &[f64::NAN],
            &[1.0, 1.0],
            &[0.0],
            &[1e300, 1e300],
            &[-f64::MAX, f64::MAX],
            &[f64::MAX],
            &[f64::INFINITY, 2.0, f64::NAN, 3.0],
        ];
        for c in cases {
            let r = range(c.iter().copied());
            assert!(r.start.is_finite() && r.end.is_finite() && r.start < r.end, "{c:?}: {r:?}");
            // Beyond ±MAX/2 the span itself would overflow: such values are clipped.
            for v in c.iter().filter(|v| v.is_finite() && v.abs() <= f64::MAX / 2.0) {
                assert!(r.start <= *v && *v <= r.end, "{c:?}: {r:?}");
            }
        }
        assert_eq!(range([2.0, 3.0].into_iter()), 1.94..3.06);
    }
}
