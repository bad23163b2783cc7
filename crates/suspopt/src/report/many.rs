//! Figures of a study of three or more objectives: the front in parallel coordinates
//! (normalised axes, the chosen points and W highlighted) and a scatter matrix of every
//! pair of objectives; the chosen points in [`super::palette`]'s colours, a design chosen
//! twice drawn once, the legend in a strip below.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::{Error, Result};
use crate::objectives::Objective;
use crate::output::sig;
use crate::report::figures::w_key;
use crate::report::figures::Figure;
use crate::report::palette::{self, chosen};
use crate::report::plots::{category_labels, err, with_strip, Key, Swatch};
use crate::report::study::Study;
use crate::studydir::{Point, Summary};

const GREY: RGBColor = RGBColor(175, 175, 175);

/// A highlighted design: name, objective values, colour.
struct Highlight {
    name: String,
    f: Vec<f64>,
    colour: RGBColor,
}

fn highlights(st: &Study, points: &[Point], summary: &Summary) -> Vec<Highlight> {
    let mut out: Vec<Highlight> = chosen(points, &st.name, &st.objectives)
        .into_iter()
        .map(|c| Highlight { name: c.label, f: c.point.f.clone(), colour: c.colour })
        .collect();
    let w =
        summary.studies.iter().find(|s| s.study == st.name).and_then(|s| s.w_objectives.clone());
    if let Some(f) = w {
        out.push(Highlight { name: "W".into(), f, colour: palette::W });
    }
    out
}

/// The legend: the front, each highlighted design, W.
fn keys(marks: &[Highlight], line: bool) -> Vec<Key> {
    let mut keys =
        vec![Key::new("front", if line { Swatch::Line(GREY, 1) } else { Swatch::Dot(GREY) })];
    for h in marks {
        if h.name == "W" && !line {
            keys.push(w_key());
        } else if h.name == "W" {
            keys.push(Key::new(w_key().name, Swatch::Line(h.colour, 3)));
        } else if line {
            keys.push(Key::new(h.name.clone(), Swatch::Line(h.colour, 3)));
        } else {
            keys.push(Key::new(h.name.clone(), Swatch::Dot(h.colour)));
        }
    }
    keys
}

/// The front's objective vectors, in the study's objective order.
fn front_objectives(st: &Study) -> Result<Vec<Vec<f64>>> {
    let cols: Vec<usize> = st
        .objectives
        .iter()
        .map(|o| {
            st.front
                .column(o)
                .ok_or_else(|| Error::Failed(format!("front {} lacks its objective {o}", st.name)))
        })
        .collect::<Result<_>>()?;
    Ok(st.front.rows.iter().map(|r| cols.iter().map(|&c| r.values[c]).collect()).collect())
}

/// Per objective, the range over the front and the highlighted designs.
fn ranges(front: &[Vec<f64>], marks: &[Highlight], m: usize) -> Vec<(f64, f64)> {
    (0..m)
        .map(|j| {
            let all = front.iter().map(|f| f[j]).chain(marks.iter().map(|h| h.f[j]));
            let (lo, hi) =
                all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
            if hi > lo {
                (lo, hi)
            } else {
                (lo - 0.5, lo + 0.5)
            }
        })
        .collect()
}

/// The parallel-coordinates and scatter-matrix figures of every study of three or more
/// objectives.
pub fn many_objective(
    studies: &[Study],
    points: &[Point],
    summary: &Summary,
) -> Result<Vec<Figure>> {
    let mut out = Vec::new();
    for st in studies.iter().filter(|s| s.objectives.len() >= 3) {
        let front = front_objectives(st)?;
        let marks = highlights(st, points, summary);
        let m = st.objectives.len();
        let r = ranges(&front, &marks, m);
        let names: Vec<String> = st.objectives.iter().map(|o| o.code()).collect();
        let span: Vec<String> = names
            .iter()
            .zip(&r)
            .map(|(n, (lo, hi))| format!("{n} {}–{}", sig(*lo, 4), sig(*hi, 4)))
            .collect();
        out.push(Figure {
            overlay: None,
            file: format!("parallel-{}.svg", crate::studydir::names::file_stem(&st.name)),
            svg: parallel(&format!("Front {} in parallel coordinates", st.name), &names, &front, &marks, &r)?,
            caption: format!(
                "The {} designs of the front (grey) and the chosen points and W, each objective scaled to [0, 1] over the front and W ({}). Best of each objective, U nearest the normalised utopia point, Z the knee.",
                front.len(),
                span.join(", ")
            ),
        });
        out.push(Figure {
            overlay: None,
            file: format!("scatter-{}.svg", crate::studydir::names::file_stem(&st.name)),
            svg: scatter_matrix(&format!("Front {}: every pair of objectives", st.name), &st.objectives, &front, &marks)?,
            caption: format!(
                "Every pair of the {m} objectives of {}: the front (grey), the chosen points and W; panel (row, column) plots the row's objective against the column's.",
                st.name
            ),
        });
    }
    Ok(out)
}

fn parallel(
    title: &str,
    names: &[String],
    front: &[Vec<f64>],
    marks: &[Highlight],
    r: &[(f64, f64)],
) -> Result<String> {
    let m = names.len();
    let scale = |f: &[f64]| -> Vec<(f64, f64)> {
        (0..m).map(|j| (j as f64, (f[j] - r[j].0) / (r[j].1 - r[j].0))).collect()
    };
    with_strip((820, 480), &keys(marks, true), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(title, ("sans-serif", 20))
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(-0.2..(m as f64 - 0.8), -0.05..1.05)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_labels(m)
            .x_label_formatter(&category_labels(names))
            .y_desc("normalised value (0: best on the front)")
            .y_label_formatter(&|v: &f64| format!("{v:.1}"))
            .disable_x_mesh()
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 15))
            .draw()
            .map_err(err)?;
        for f in front {
            chart
                .draw_series(LineSeries::new(scale(f), GREY.mix(0.45).stroke_width(1)))
                .map_err(err)?;
        }
        for h in marks {
            chart
                .draw_series(LineSeries::new(scale(&h.f), h.colour.stroke_width(3)))
                .map_err(err)?;
        }
        Ok(())
    })
}

/// The tick values plotters draws on `r` with at most `n` labels.
fn tick_values(r: &std::ops::Range<f64>, n: usize) -> Vec<f64> {
    use plotters::coord::ranged1d::Ranged;
    plotters::coord::types::RangedCoordf64::from(r.clone()).key_points(n)
}

/// Short tick labels for `ticks`, one format for all: thousands as `39.2k` (millions as
/// `1.5M`), with the fewest decimals (at most six) that show every tick exactly.
pub(crate) fn compact(ticks: &[f64]) -> impl Fn(&f64) -> String {
    let top = ticks.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let (scale, suffix) = match top {
        t if t >= 1e7 => (1e6, "M"),
        t if t >= 1e4 => (1e3, "k"),
        _ => (1.0, ""),
    };
    let exact = |d: usize| {
        let f = 10f64.powi(d as i32);
        ticks.iter().all(|t| {
            let v = t / scale * f;
            (v - v.round()).abs() <= 1e-6 * v.abs().max(1.0)
        })
    };
    let decimals = (0..=6).find(|&d| exact(d)).unwrap_or(6);
    move |v: &f64| {
        let x = v / scale;
        // No "-0.0".
        let x = if x.abs() < 0.5 * 10f64.powi(-(decimals as i32)) { 0.0 } else { x };
        format!("{x:.decimals$}{suffix}")
    }
}

/// Tick labels of each panel's axes: at most this many per axis, or the fewest above it
/// that give at least two.
const PANEL_TICKS: usize = 3;

fn scatter_matrix(
    title: &str,
    objectives: &[Objective],
    front: &[Vec<f64>],
    marks: &[Highlight],
) -> Result<String> {
    let m = objectives.len();
    let cell = 165u32;
    let size = (cell * m as u32 + 40, cell * m as u32 + 60);
    // Per objective, its axis range and tick labels (shared by its row and its column).
    let axes: Vec<(std::ops::Range<f64>, Vec<f64>)> = (0..m)
        .map(|j| {
            let all = front.iter().map(|f| f[j]).chain(marks.iter().map(|h| h.f[j]));
            let r = crate::report::plots::range(all);
            let n = (PANEL_TICKS..=8).find(|&n| tick_values(&r, n).len() >= 2).unwrap_or(8);
            let t = tick_values(&r, n);
            (r, t)
        })
        .collect();
    let labels: Vec<_> = axes.iter().map(|(_, t)| compact(t)).collect();
    // The panel of each row and column that carries its ticks: the row's leftmost and the
    // column's lowest that is not on the diagonal.
    let y_ticks_at = |row: usize| if row == 0 { 1 } else { 0 };
    let x_ticks_at = |col: usize| if col == m - 1 { m - 2 } else { m - 1 };
    with_strip(size, &keys(marks, false), |root| {
        let root = root.titled(title, ("sans-serif", 20)).map_err(err)?;
        let panels = root.split_evenly((m, m));
        for (k, area) in panels.iter().enumerate() {
            let (row, col) = (k / m, k % m);
            if row == col {
                let o = &objectives[row];
                let (w, h) = (cell as i32, cell as i32);
                let centre = |size| {
                    ("sans-serif", size)
                        .into_font()
                        .color(&BLACK)
                        .pos(Pos::new(HPos::Center, VPos::Center))
                };
                area.draw(&Text::new(o.code(), (w / 2 + 20, h / 2 - 12), centre(18)))
                    .map_err(err)?;
                area.draw(&Text::new(
                    format!("[{}]", o.quantity.unit()),
                    (w / 2 + 20, h / 2 + 10),
                    centre(14),
                ))
                .map_err(err)?;
                continue;
            }
            let (xr, yr) = (axes[col].0.clone(), axes[row].0.clone());
            // Every panel keeps room for tick labels, so that the panels line up; only
            // the outer ones write them.
            let (x_on, y_on) = (x_ticks_at(col) == row, y_ticks_at(row) == col);
            let mut chart = ChartBuilder::on(area)
                .margin(5)
                .x_label_area_size(20)
                .y_label_area_size(44)
                .build_cartesian_2d(xr, yr)
                .map_err(err)?;
            let none = |_: &f64| String::new();
            let x_fmt: &dyn Fn(&f64) -> String = if x_on { &labels[col] } else { &none };
            let y_fmt: &dyn Fn(&f64) -> String = if y_on { &labels[row] } else { &none };
            chart
                .configure_mesh()
                .x_labels(axes[col].1.len())
                .y_labels(axes[row].1.len())
                .x_label_formatter(x_fmt)
                .y_label_formatter(y_fmt)
                .light_line_style(WHITE.mix(0.0))
                .label_style(("sans-serif", 12))
                .draw()
                .map_err(err)?;
            chart
                .draw_series(front.iter().map(|f| Circle::new((f[col], f[row]), 1, GREY.filled())))
                .map_err(err)?;
            for h in marks {
                chart
                    .draw_series(std::iter::once(Circle::new(
                        (h.f[col], h.f[row]),
                        3,
                        h.colour.filled(),
                    )))
                    .map_err(err)?;
            }
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::compact;

    #[test]
    fn tick_labels_are_short_and_share_one_format() {
        let shown = |ticks: &[f64]| ticks.iter().map(compact(ticks)).collect::<Vec<_>>();
        assert_eq!(shown(&[39000.0, 39500.0]), ["39.0k", "39.5k"]);
        assert_eq!(shown(&[39200.0, 39400.0, 39600.0]), ["39.2k", "39.4k", "39.6k"]);
        assert_eq!(shown(&[0.16, 0.18, 0.2]), ["0.16", "0.18", "0.20"]);
        assert_eq!(shown(&[4.5, 5.0, 5.5]), ["4.5", "5.0", "5.5"]);
        assert_eq!(shown(&[6.0, 7.0, 8.0]), ["6", "7", "8"]);
        assert_eq!(shown(&[-0.5, 0.0, 0.5]), ["-0.5", "0.0", "0.5"]);
        assert_eq!(shown(&[1.5e7, 2e7]), ["15M", "20M"]);
    }
}
