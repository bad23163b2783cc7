//! Figures of a study of three or more objectives: the front in parallel coordinates
//! (normalised axes, the chosen points and W highlighted) and a scatter matrix of every
//! pair of objectives; the chosen points in [`super::palette`]'s colours, a design chosen
//! twice drawn once, the legend in a strip below.

use plotters::prelude::*;

use crate::error::{Error, Result};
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
            svg: scatter_matrix(&format!("Front {}: every pair of objectives", st.name), &names, &front, &marks)?,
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

fn scatter_matrix(
    title: &str,
    names: &[String],
    front: &[Vec<f64>],
    marks: &[Highlight],
) -> Result<String> {
    let m = names.len();
    let cell = 150u32;
    let size = (cell * m as u32 + 40, cell * m as u32 + 60);
    with_strip(size, &keys(marks, false), |root| {
        let root = root.titled(title, ("sans-serif", 20)).map_err(err)?;
        let panels = root.split_evenly((m, m));
        let key: Vec<&Highlight> = marks.iter().collect();
        for (k, area) in panels.iter().enumerate() {
            let (row, col) = (k / m, k % m);
            if row == col {
                area.draw(&Text::new(
                    names[row].clone(),
                    (cell as i32 / 3, cell as i32 / 2 - 10),
                    ("sans-serif", 18),
                ))
                .map_err(err)?;
                continue;
            }
            let xs = front.iter().map(|f| f[col]).chain(key.iter().map(|h| h.f[col]));
            let ys = front.iter().map(|f| f[row]).chain(key.iter().map(|h| h.f[row]));
            let (xr, yr) = (crate::report::plots::range(xs), crate::report::plots::range(ys));
            let mut chart = ChartBuilder::on(area)
                .margin(6)
                .x_label_area_size(if row == m - 1 { 18 } else { 0 })
                .y_label_area_size(if col == 0 { 34 } else { 0 })
                .build_cartesian_2d(xr, yr)
                .map_err(err)?;
            chart
                .configure_mesh()
                .x_labels(3)
                .y_labels(3)
                .x_label_formatter(&|v: &f64| sig(*v, 3))
                .y_label_formatter(&|v: &f64| sig(*v, 3))
                .light_line_style(WHITE.mix(0.0))
                .label_style(("sans-serif", 9))
                .draw()
                .map_err(err)?;
            chart
                .draw_series(front.iter().map(|f| Circle::new((f[col], f[row]), 1, GREY.filled())))
                .map_err(err)?;
            for h in &key {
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
