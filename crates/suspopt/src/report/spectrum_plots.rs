//! SVG figures of frequency-domain responses (plotters): lines on logarithmic axes (the y
//! axis limited to the decades that carry the data), and comfort values against the
//! ISO 2631-1 Annex C reaction bands; legends in a strip below the plot.

use plotters::prelude::*;

use crate::error::Result;
use crate::output::sig;
use crate::report::plots::{
    category_labels, draw_lines, err, framed, line_keys, range, with_strip, Key, Line, Swatch, SIZE,
};
use crate::studydir::comfort::COMFORT_BANDS;

/// Tick labels of a log10 axis: the value 10^v — a whole decade as `0.01`, `1`, `1000`
/// near 1 and `1e-4` far from it, any other tick to two significant digits.
fn decades_label(v: &f64) -> String {
    let whole = (v - v.round()).abs() < 1e-9;
    match (whole, (-2.0..=3.0).contains(v)) {
        (true, true) => format!("{}", 10f64.powi(v.round() as i32)),
        (true, false) => format!("1e{}", v.round() as i32),
        (false, true) => sig(10f64.powf(*v), 2),
        (false, false) => format!("{:.1e}", 10f64.powf(*v)),
    }
}

/// Lines on a log-x axis (and log-y if `log_y`); non-positive values are left out of a
/// log axis, and with `decades` the log-y axis ends that many decades below the highest
/// value (the lines are cut there).
pub fn log_lines(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Line<'_>],
    log_y: bool,
    decades: Option<f64>,
) -> Result<String> {
    let map = |p: &(f64, f64)| -> Option<(f64, f64)> {
        let y = if log_y { (p.1 > 0.0).then(|| p.1.log10())? } else { p.1 };
        (p.0 > 0.0).then(|| (p.0.log10(), y))
    };
    let data: Vec<Vec<(f64, f64)>> =
        series.iter().map(|s| s.points.iter().filter_map(map).collect()).collect();
    let top = data.iter().flatten().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let floor = decades.filter(|_| log_y && top.is_finite()).map(|d| top - d);
    with_strip(SIZE, &line_keys(series), |root| {
        let xr = range(data.iter().flatten().map(|p| p.0));
        let ys = data.iter().flatten().map(|p| floor.map_or(p.1, |f| p.1.max(f)));
        let mut yr = range(ys);
        if let Some(f) = floor {
            yr.start = yr.start.max(f);
        }
        let linear = |v: &f64| sig(*v, 3);
        let y_ticks: &dyn Fn(&f64) -> String = if log_y { &decades_label } else { &linear };
        let mut chart =
            framed(root, title, (x_label, &decades_label), (y_label, y_ticks), xr, yr.clone())?;
        // Cut at the floor: a line below it is left out there (not drawn along the edge).
        let clipped: Vec<Vec<Vec<(f64, f64)>>> = data
            .iter()
            .map(|d| {
                let mut pieces = vec![Vec::new()];
                for &p in d {
                    if p.1 >= yr.start {
                        pieces.last_mut().expect("one piece").push(p);
                    } else if !pieces.last().expect("one piece").is_empty() {
                        pieces.push(Vec::new());
                    }
                }
                pieces
            })
            .collect();
        for (s, pieces) in series.iter().zip(&clipped) {
            for points in pieces {
                let line = [Line { name: s.name.clone(), points, colour: s.colour }];
                draw_lines(&mut chart, &line)?;
            }
        }
        Ok(())
    })
}

/// One design's comfort values for [`comfort_bands`].
pub struct ComfortMark {
    /// Its name.
    pub name: String,
    /// `aw_SA`, m/s².
    pub aw: f64,
    /// `av`, m/s².
    pub av: f64,
    /// Its colour.
    pub colour: RGBColor,
}

/// `aw_SA` (dots) and `av` (triangles) per design over the ISO 2631-1 Annex C reaction
/// bands (shaded, overlapping as in the standard).
pub fn comfort_bands(title: &str, marks: &[ComfortMark]) -> Result<String> {
    let top = marks.iter().map(|m| m.aw.max(m.av)).fold(0.7, f64::max) * 1.15;
    let keys = [
        Key::new("aw_SA (seat, Wk): dots", Swatch::Dot(BLACK)),
        Key::new("av (seat, pitch, roll): open triangles", Swatch::OpenTriangle(BLACK)),
    ];
    with_strip(SIZE, &keys, |root| {
        let n = marks.len().max(1) as f64;
        let mut chart = ChartBuilder::on(root)
            .caption(title, ("sans-serif", 20))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(80)
            .build_cartesian_2d(-0.5..n + 1.5, 0.0..top)
            .map_err(err)?;
        let names: Vec<String> = marks.iter().map(|m| m.name.clone()).collect();
        let label = category_labels(&names);
        chart
            .configure_mesh()
            .x_desc("design")
            .y_desc("m/s²")
            .x_labels(marks.len() * 2 + 4)
            .x_label_formatter(&label)
            // A category axis: the names alone, no tick marks (which also fell in the room
            // to the right of the designs, where the bands' names are, unlabelled).
            .set_tick_mark_size(LabelAreaPosition::Bottom, 0)
            .y_label_formatter(&|v: &f64| sig(*v, 2))
            .disable_x_mesh()
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(err)?;
        let shades = [
            RGBColor(44, 160, 44),
            RGBColor(160, 200, 60),
            RGBColor(230, 200, 40),
            RGBColor(255, 150, 40),
            RGBColor(230, 80, 40),
            RGBColor(180, 30, 30),
        ];
        for ((lo, hi, name), c) in COMFORT_BANDS.iter().zip(shades) {
            if *lo >= top {
                continue;
            }
            let (shown_hi, hi) = (*hi, hi.min(top));
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(-0.5, *lo), (n + 1.5, hi)],
                    c.mix(0.12).filled(),
                )))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    format!(
                        "{name} ({}–{})",
                        sig(*lo, 3),
                        if shown_hi.is_finite() { sig(shown_hi, 3) } else { "…".into() }
                    ),
                    (n - 0.3, 0.5 * (lo + hi)),
                    ("sans-serif", 12).into_font().color(&c),
                )))
                .map_err(err)?;
        }
        for (k, m) in marks.iter().enumerate() {
            let x = k as f64;
            let c = m.colour;
            chart
                .draw_series(std::iter::once(Circle::new((x, m.aw), 6, c.filled())))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(TriangleMarker::new((x, m.av), 7, c.stroke_width(2))))
                .map_err(err)?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn decade_labels_are_plain_near_one_and_powers_of_ten_far_from_it() {
        let l = |v: f64| super::decades_label(&v);
        assert_eq!(
            [l(0.0), l(-2.0), l(3.0), l(-4.0), l(6.0)],
            ["1", "0.01", "1000", "1e-4", "1e6"]
        );
        assert_eq!(l(0.5), "3.2");
    }
}
