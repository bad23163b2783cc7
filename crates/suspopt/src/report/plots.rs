//! SVG figures of a study (plotters): the common frame, legend and colours, time responses
//! of Z1 against W (Figs. 9–14, 16, 18) and convergence; the Pareto fronts (Figs. 3–8) are
//! [`super::front_figure`]'s.
//!
//! One colour per design everywhere: W red, Z (and Z1 in the responses) blue, X green,
//! Y orange; front points grey.

use plotters::prelude::*;

use crate::error::{Error, Result};

/// Colour of design W.
pub const W_COLOUR: RGBColor = RGBColor(214, 39, 40);
/// Colour of the trade-off point Z and of Z1's responses.
pub const Z_COLOUR: RGBColor = RGBColor(31, 119, 180);
/// Colour of X.
pub const X_COLOUR: RGBColor = RGBColor(44, 160, 44);
/// Colour of Y.
pub const Y_COLOUR: RGBColor = RGBColor(255, 127, 14);
const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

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

/// The legend box, upper right.
pub(crate) fn legend<'a, DB: DrawingBackend + 'a>(chart: &mut FloatChart<'a, DB>) -> Result<()> {
    legend_at(chart, SeriesLabelPosition::UpperRight, 14)
}

/// The legend box at `position`, its labels `font` px high.
pub(crate) fn legend_at<'a, DB: DrawingBackend + 'a>(
    chart: &mut FloatChart<'a, DB>,
    position: SeriesLabelPosition,
    font: u32,
) -> Result<()> {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .label_font(("sans-serif", font))
        .draw()
        .map_err(err)
}

/// Draws each line, 2 px, with its legend entry.
pub(crate) fn draw_lines<'a, DB: DrawingBackend + 'a>(
    chart: &mut FloatChart<'a, DB>,
    series: &[Line<'_>],
) -> Result<()> {
    for s in series {
        let c = s.colour;
        chart
            .draw_series(LineSeries::new(s.points.iter().copied(), c.stroke_width(2)))
            .map_err(err)?
            .label(s.name.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    Ok(())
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

/// A line chart.
pub fn lines(title: &str, x_label: &str, y_label: &str, series: &[Line<'_>]) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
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
        let yr = range(all.map(|p| p.1));
        let mut chart = axes(&root, title, x_label, y_label, xr, yr)?;
        draw_lines(&mut chart, series)?;
        legend(&mut chart)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// The palette colour of series `k`.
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
