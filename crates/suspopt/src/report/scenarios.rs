//! The per-scenario view of a study over several scenarios: a table of every objective's
//! quantity in every scenario for the chosen points and W, and a figure per quantity
//! comparing the scenarios, so that a reader sees where each design is weakest.

use plotters::prelude::*;

use crate::error::Result;
use crate::objectives::{At, Objective, Quantity};
use crate::output::sig;
use crate::report::figures::Figure;
use crate::report::palette;
use crate::report::plots::{category_labels, err, with_strip, Key, Swatch};
use crate::report::tables::Cells;
use crate::studydir::{Point, Summary};

/// The quantities of the run's objectives that are taken per scenario, with the
/// scenarios measuring each (in the order of the columns).
fn quantities(summary: &Summary) -> Vec<(Quantity, Vec<String>)> {
    let mut out: Vec<(Quantity, Vec<String>)> = Vec::new();
    let objectives = summary.studies.iter().flat_map(|s| s.objectives.iter());
    for o in objectives {
        if out.iter().any(|(q, _)| *q == o.quantity) {
            continue;
        }
        let names: Vec<String> = summary
            .columns
            .iter()
            .filter(|c| c.quantity == o.quantity)
            .filter_map(|c| match &c.at {
                At::Named(n) => Some(n.clone()),
                _ => None,
            })
            .collect();
        if names.len() >= 2 {
            out.push((o.quantity, names));
        }
    }
    out
}

/// The designs shown: the chosen points of every study (a design chosen twice once, with
/// both names), then W, with their colours and values of the run's columns.
fn rows<'a>(points: &'a [Point], summary: &'a Summary) -> Vec<(String, RGBColor, &'a [f64])> {
    let several = summary.studies.len() > 1;
    let mut r: Vec<(String, RGBColor, &[f64])> = summary
        .studies
        .iter()
        .flat_map(|st| palette::chosen(points, &st.study, &st.objectives))
        .map(|c| {
            let p = c.point;
            let name = if several { format!("{} {}", p.study, c.label) } else { c.label };
            (name, c.colour, p.values.as_slice())
        })
        .collect();
    r.push(("W".into(), palette::W, summary.w.as_slice()));
    r
}

/// The per-scenario table, if the run takes an objective in two or more scenarios.
pub fn table(points: &[Point], summary: &Summary) -> Option<Cells> {
    let qs = quantities(summary);
    if qs.is_empty() {
        return None;
    }
    let mut header = vec!["point".to_string()];
    let mut cols: Vec<Objective> = Vec::new();
    for (q, names) in &qs {
        for n in names {
            header.push(format!("{}@{n} [{}]", q.code(), q.unit()));
            cols.push(Objective::in_scenario(*q, n));
        }
    }
    let body = rows(points, summary)
        .into_iter()
        .map(|(name, _, values)| {
            let mut r = vec![name];
            for c in &cols {
                let v = summary.columns.iter().position(|x| x == c).and_then(|k| values.get(k));
                r.push(v.map_or("–".into(), |v| sig(*v, 5)));
            }
            r
        })
        .collect();
    Some(Cells::new(header, body))
}

/// One figure per quantity: its value in every scenario for the chosen points and W.
pub fn figures(points: &[Point], summary: &Summary) -> Result<Vec<Figure>> {
    let mut out = Vec::new();
    for (q, names) in quantities(summary) {
        let designs = rows(points, summary);
        let series: Vec<(String, RGBColor, Vec<f64>)> = designs
            .iter()
            .map(|(d, colour, values)| {
                let v = names
                    .iter()
                    .map(|n| {
                        let c = Objective::in_scenario(q, n);
                        summary
                            .columns
                            .iter()
                            .position(|x| *x == c)
                            .and_then(|k| values.get(k))
                            .copied()
                            .unwrap_or(f64::NAN)
                    })
                    .collect();
                (d.clone(), *colour, v)
            })
            .collect();
        let title = format!("{} in every scenario", q.code());
        let svg = scenario_chart(&title, &format!("{} [{}]", q.name(), q.unit()), &names, &series)?;
        out.push(Figure {
            overlay: None,
            file: format!("scenarios-{}.svg", q.code()),
            svg,
            caption: format!(
                "{title}: {} of the chosen points and W in each of the scenarios {} (lines only join the markers).",
                q.name(),
                names.join(", ")
            ),
        });
    }
    Ok(out)
}

fn scenario_chart(
    title: &str,
    y_label: &str,
    names: &[String],
    series: &[(String, RGBColor, Vec<f64>)],
) -> Result<String> {
    let all = series.iter().flat_map(|s| s.2.iter().copied());
    let yr = crate::report::plots::range(all);
    let n = names.len();
    let keys: Vec<Key> = series
        .iter()
        .map(|(name, c, _)| {
            if name == "W" {
                crate::report::figures::w_key()
            } else {
                Key::new(name.clone(), Swatch::Dot(*c))
            }
        })
        .collect();
    with_strip((720, 480), &keys, |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(title, ("sans-serif", 20))
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(-0.3..(n as f64 - 0.7), yr)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_labels(n)
            .x_label_formatter(&category_labels(names))
            .x_desc("scenario")
            .y_desc(y_label)
            .y_label_formatter(&|v: &f64| sig(*v, 4))
            .disable_x_mesh()
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 15))
            .draw()
            .map_err(err)?;
        for (_, c, v) in series {
            let c = *c;
            let pts: Vec<(f64, f64)> = v
                .iter()
                .enumerate()
                .map(|(i, y)| (i as f64, *y))
                .filter(|p| p.1.is_finite())
                .collect();
            chart
                .draw_series(LineSeries::new(pts.clone(), c.mix(0.5).stroke_width(1)))
                .map_err(err)?;
            chart
                .draw_series(pts.into_iter().map(|p| Circle::new(p, 5, c.filled())))
                .map_err(err)?;
        }
        Ok(())
    })
}
