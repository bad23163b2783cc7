//! SVG figures of frequency-domain responses (plotters): lines on logarithmic axes (the y
//! axis limited to the decades that carry the data), and comfort values against the
//! ISO 2631-1 Annex C reaction bands; legends in a strip below the plot.

use plotters::prelude::*;

use crate::error::Result;
use crate::output::sig;
use crate::report::plots::{
    category_labels, draw_lines, err, framed, line_keys, open_triangle, range, ticks, with_strip,
    Key, Line, Swatch, SIZE,
};
use crate::studydir::comfort::COMFORT_BANDS;
use plotters::style::text_anchor::{HPos, Pos, VPos};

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

/// Width of the room right of the designs for the bands' ranges and names, px.
const BAND_ROOM: f64 = 260.0;

/// A band's colour darkened for its name: legible on white.
fn darker(c: RGBColor) -> RGBColor {
    let d = |v: u8| (f64::from(v) * 0.55).round() as u8;
    RGBColor(d(c.0), d(c.1), d(c.2))
}

/// Where the names of bands centred at pixel rows `mids` (lowest band first, so descending
/// rows) go: within the plot (`top` its first row) and at least `gap` px apart, each as
/// near its band as that allows.
fn name_rows(mids: &[i32], top: i32, gap: i32) -> Vec<i32> {
    let mut rows = vec![0; mids.len()];
    let mut above = top + gap / 2;
    for k in (0..mids.len()).rev() {
        rows[k] = mids[k].max(above);
        above = rows[k] + gap;
    }
    rows
}

/// `aw_SA` (or, for a car without a seat, `aw_BA`: `seat` false) as dots and `av` as open
/// triangles per design over the ISO 2631-1 Annex C reaction bands: shaded behind the
/// designs (overlapping as in the standard), and to their right each band's range as a bar
/// in a lane of its own, with its name.
pub fn comfort_bands(title: &str, marks: &[ComfortMark], seat: bool) -> Result<String> {
    let top = marks.iter().map(|m| m.aw.max(m.av)).fold(0.7, f64::max) * 1.15;
    let (aw, av) = if seat {
        ("aw_SA (seat, Wk): dots", "av (seat, pitch, roll): open triangles")
    } else {
        ("aw_BA (body, Wk): dots", "av (body, and pitch, roll where it has them): open triangles")
    };
    let keys = [Key::new(aw, Swatch::Dot(BLACK)), Key::new(av, Swatch::OpenTriangle(BLACK))];
    with_strip(SIZE, &keys, |root| {
        let n = marks.len().max(1) as f64;
        // The plot's width (the figure's less its margins and y labels) split between the
        // designs, one unit each, and the bands' room.
        let plot = f64::from(SIZE.0) - 2.0 * 16.0 - 80.0;
        let room = n * BAND_ROOM / (plot - BAND_ROOM);
        let edge = n - 0.5;
        let mut chart = ChartBuilder::on(root)
            .caption(title, ("sans-serif", 20))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(80)
            .build_cartesian_2d(-0.5..edge + room, 0.0..top)
            .map_err(err)?;
        let names: Vec<String> = marks.iter().map(|m| m.name.clone()).collect();
        let label = category_labels(&names);
        let y_ticks = ticks(top);
        chart
            .configure_mesh()
            .x_desc("design")
            .y_desc("m/s²")
            .x_labels(marks.len() * 2 + 4)
            .x_label_formatter(&label)
            // A category axis: the names alone, no tick marks (which also fell in the room
            // to the right of the designs, where the bands' names are, unlabelled).
            .set_tick_mark_size(LabelAreaPosition::Bottom, 0)
            .y_label_formatter(&y_ticks)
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
        let shown: Vec<((f64, f64, &str), RGBColor)> = COMFORT_BANDS
            .iter()
            .zip(shades)
            .filter(|((lo, _, _), _)| *lo < top)
            .map(|(b, c)| (*b, c))
            .collect();
        let row = |y: f64| chart.backend_coord(&(0.0, y)).1;
        // Each band's pixel rows: its top, its bottom, its middle.
        let rows: Vec<(i32, i32, i32)> = shown
            .iter()
            .map(|((lo, hi, _), _)| (row(hi.min(top)), row(*lo), row(0.5 * (lo + hi.min(top)))))
            .collect();
        let names = name_rows(&rows.iter().map(|r| r.2).collect::<Vec<_>>(), row(top), 17);
        let lane0 = chart.backend_coord(&(edge, 0.0)).0 + 10;
        let (lane, bar) = (11, 7);
        let text_x = lane0 + lane * shown.len() as i32 + 6;
        let font = ("sans-serif", 13).into_font();
        for (k, (((lo, hi, name), c), (&(y0, y1, _), name_row))) in
            shown.iter().zip(rows.iter().zip(&names)).enumerate()
        {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(-0.5, *lo), (edge, hi.min(top))],
                    c.mix(0.12).filled(),
                )))
                .map_err(err)?;
            let x = lane0 + lane * k as i32;
            root.draw(&Rectangle::new([(x, y0), (x + bar, y1)], c.mix(0.75).filled()))
                .map_err(err)?;
            let range = if hi.is_finite() { format!("{lo}–{hi}") } else { format!("≥ {lo}") };
            let style = font.color(&darker(*c)).pos(Pos::new(HPos::Left, VPos::Center));
            root.draw(&Text::new(format!("{name} ({range})"), (text_x, *name_row), style))
                .map_err(err)?;
        }
        for (k, m) in marks.iter().enumerate() {
            let x = k as f64;
            let c = m.colour;
            chart
                .draw_series(std::iter::once(Circle::new((x, m.aw), 6, c.filled())))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((x, m.av))
                        + PathElement::new(open_triangle(7.0), c.stroke_width(2)),
                ))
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

    /// The figure's text elements' contents.
    fn texts(svg: &str) -> Vec<&str> {
        svg.split("<text")
            .skip(1)
            .filter_map(|t| t.split_once('>')?.1.split_once('<'))
            .map(|t| t.0.trim())
            .collect()
    }

    #[test]
    fn the_av_markers_are_open_triangles_as_the_legend_says_and_the_ticks_share_a_format() {
        // Filled triangles under the legend "open triangles" (class-C report): plotters'
        // TriangleMarker fills whatever its style, so a triangle drawn by it is a polygon.
        let marks: Vec<super::ComfortMark> = [("X", 0.76, 0.81), ("W", 1.03, 1.08)]
            .iter()
            .map(|&(name, aw, av)| super::ComfortMark {
                name: name.into(),
                aw,
                av,
                colour: plotters::style::RGBColor(200, 30, 30),
            })
            .collect();
        let svg = super::comfort_bands("comfort", &marks, true).unwrap();
        assert!(svg.contains("av (seat, pitch, roll): open triangles"));
        assert!(!svg.contains("<polygon"), "a filled triangle");
        // One format on the y axis: 1.20, 1.00, 0.80, not 1.2, 1.0, 0.80.
        let ticks: Vec<&str> =
            texts(&svg).into_iter().filter(|t| t.parse::<f64>().is_ok()).collect();
        assert!(ticks.len() >= 4, "{ticks:?}");
        let decimals = |t: &str| t.split_once('.').map_or(0, |(_, d)| d.len());
        assert!(ticks.iter().all(|t| decimals(t) == decimals(ticks[0])), "{ticks:?}");
        // The bands' names in order, each at least 17 px from the next, none above the plot.
        assert_eq!(super::name_rows(&[300, 200, 195, 100], 40, 17), [300, 212, 195, 100]);
        assert_eq!(super::name_rows(&[100, 45], 40, 17), [100, 48]);
    }
}
