//! The self-contained HTML report of a study directory (`report.html`: inline SVG and CSS,
//! nothing fetched), and its figures as SVG files in `figures/`. Built from the files of the
//! directory alone, so `suspopt report DIR` gives the same report as the run that wrote it.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use anyhow::{bail, Context, Result};
use ride::modal::{modes, FULL_CAR_MODE_LABELS};
use ride::models::FullCar;
use ride::{Design, Metric, RideMetrics, SimOptions};
use serde_json::Value;

use crate::config::Config;
use crate::output::{sig, write_atomic};
use crate::plots::{self, Line, MarkKind, Marked, W_COLOUR, Z_COLOUR};
use crate::tables::{self, PointRow};

/// A CSV file: header and rows of cells (comment lines starting with `#` skipped).
struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    fn read(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        let mut lines = text.lines().filter(|l| !l.starts_with('#'));
        let header = lines
            .next()
            .with_context(|| format!("{} is empty", path.display()))?
            .split(',')
            .map(String::from)
            .collect();
        let rows = lines.map(|l| l.split(',').map(String::from).collect()).collect();
        Ok(Self { header, rows })
    }

    fn col(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    fn num(&self, row: &[String], name: &str) -> Result<f64> {
        let c = self.col(name).with_context(|| format!("no column {name}"))?;
        row[c].parse().with_context(|| format!("column {name}: {:?} is not a number", row[c]))
    }

    fn design(&self, row: &[String]) -> Result<Design> {
        let mut x = [0.0; 6];
        for (k, name) in ride::DESIGN_VARIABLES.iter().enumerate() {
            x[k] = self.num(row, name)?;
        }
        Ok(Design::from_array(x))
    }

    fn metrics(&self, row: &[String]) -> Result<RideMetrics> {
        let mut m = [0.0; 6];
        for (k, q) in Metric::ALL.iter().enumerate() {
            m[k] = self.num(row, q.code())?;
        }
        Ok(RideMetrics::from_array(m))
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn axis(code: &str) -> String {
    match Metric::from_code(code) {
        Some(m) => format!("{code}: {} [{}]", m.name(), m.unit()),
        None if code == "SNC" => "SNC: normalised comfort sum [–]".into(),
        None if code == "SNS" => "SNS: normalised safety sum [–]".into(),
        None => code.into(),
    }
}

/// A row of points.csv as a point: study, point, F1..Fm, design, metrics.
fn point_row(p: &Table, r: &[String]) -> Result<PointRow> {
    let m =
        p.header.iter().filter(|h| h.starts_with('F') && h[1..].parse::<usize>().is_ok()).count();
    let f = (1..=m).map(|k| p.num(r, &format!("F{k}"))).collect::<Result<_>>()?;
    Ok((r[0].clone(), r[1].clone(), f, p.design(r)?, p.metrics(r)?))
}

/// A value of an objective code for a design's metrics (SNC/SNS need scales and weights).
fn objective(code: &str, m: &RideMetrics, sw: Option<&([f64; 6], [f64; 6])>) -> Option<f64> {
    if let Some(q) = Metric::from_code(code) {
        return Some(m.get(q));
    }
    let (s, w) = sw?;
    let v = m.to_array();
    match code {
        "SNC" => Some((0..3).map(|q| w[q] * v[q] / s[q]).sum()),
        "SNS" => Some((3..6).map(|q| w[q] * v[q] / s[q]).sum()),
        _ => None,
    }
}

struct Figure {
    file: String,
    svg: String,
    caption: String,
}

/// Writes `figures/*.svg` and `report.html` for the study in `dir`.
pub fn write_report(dir: &Path) -> Result<()> {
    let summary: Value =
        serde_json::from_slice(&std::fs::read(dir.join("summary.json")).with_context(|| {
            format!("{} has no summary.json: not a suspopt study", dir.display())
        })?)
        .context("summary.json is not valid JSON")?;
    let config: Config =
        serde_json::from_value(summary["config"].clone()).context("summary.json: config")?;
    let command = summary["command"].as_str().unwrap_or("?").to_string();
    let scales: Option<[f64; 6]> = summary["scales"].as_object().map(|o| {
        let mut s = [0.0; 6];
        for (k, q) in Metric::ALL.iter().enumerate() {
            s[k] = o.get(q.code()).and_then(Value::as_f64).unwrap_or(f64::NAN);
        }
        s
    });
    let sw = scales.map(|s| (s, config.study.weights.to_array()));
    let w =
        ride::evaluate(&config.vehicle, &Design::W, &config.road, SimOptions::default())?.metrics;
    let points = if dir.join("points.csv").exists() {
        Some(Table::read(&dir.join("points.csv"))?)
    } else {
        None
    };
    let studies: Vec<(String, Vec<String>)> = summary["studies"]
        .as_array()
        .context("summary.json: studies")?
        .iter()
        .map(|s| {
            (
                s["study"].as_str().unwrap_or("?").to_string(),
                s["objectives"]
                    .as_array()
                    .map(|a| a.iter().filter_map(|o| o.as_str().map(String::from)).collect())
                    .unwrap_or_default(),
            )
        })
        .collect();
    if studies.is_empty() {
        bail!("summary.json lists no studies");
    }
    let mut figures: Vec<Figure> = Vec::new();
    // Fronts.
    for (k, (name, objs)) in studies.iter().enumerate() {
        if objs.len() < 2 {
            continue;
        }
        let front = Table::read(&dir.join("fronts").join(format!("{name}.csv")))?;
        let (a, b) = (&objs[0], &objs[1]);
        let pts: Vec<(f64, f64)> = front
            .rows
            .iter()
            .map(|r| Ok((front.num(r, a)?, front.num(r, b)?)))
            .collect::<Result<_>>()?;
        let mut marks = Vec::new();
        if let Some(p) = &points {
            for r in p.rows.iter().filter(|r| r[0] == *name) {
                let m = p.metrics(r)?;
                let label = r[1].clone();
                let kind = if label.starts_with('X')
                    || label.starts_with("best") && label.ends_with(a.as_str())
                {
                    MarkKind::X
                } else if label.starts_with('Y')
                    || label.starts_with("best") && label.ends_with(b.as_str())
                {
                    MarkKind::Y
                } else if label.starts_with('Z') {
                    MarkKind::Z
                } else {
                    continue;
                };
                if let (Some(x), Some(y)) =
                    (objective(a, &m, sw.as_ref()), objective(b, &m, sw.as_ref()))
                {
                    marks.push(Marked { label, at: (x, y), kind });
                }
            }
            if name == "SNC-SNS" {
                for r in p.rows.iter().filter(|r| r[0] != *name) {
                    let m = p.metrics(r)?;
                    if let (Some(x), Some(y)) =
                        (objective(a, &m, sw.as_ref()), objective(b, &m, sw.as_ref()))
                    {
                        marks.push(Marked {
                            label: r[1].clone(),
                            at: (x, y),
                            kind: MarkKind::Other,
                        });
                    }
                }
            }
        }
        if let (Some(x), Some(y)) = (objective(a, &w, sw.as_ref()), objective(b, &w, sw.as_ref())) {
            marks.push(Marked { label: "W".into(), at: (x, y), kind: MarkKind::W });
        }
        let fig_no =
            if command == "reproduce" { format!("Fig. {}: ", k + 3) } else { String::new() };
        let title = format!("{fig_no}Pareto front {a} vs {b}");
        let caption = format!(
            "{title}. Grey: the {} non-dominated designs of the final population. X is the best {a}, Y the best {b}, Z the trade-off point{}{}",
            pts.len(),
            if name == "SNC-SNS" { "; triangles: the X, Y, Z points of the five double-objective studies" } else { "" },
            if marks.iter().any(|m| m.kind == MarkKind::W) { "; W is the reference design of Shirahatti et al. (2008), dominated by the front." } else { "." },
        );
        figures.push(Figure {
            file: format!("front-{name}.svg"),
            svg: plots::front(&title, &axis(a), &axis(b), &pts, &marks)?,
            caption,
        });
    }
    // Responses of Z1 and W.
    let step = dir.join("responses").join("step.csv");
    if step.exists() {
        let t = Table::read(&step)?;
        let quantities = [
            ("SA", "SA", "seat acceleration z̈p [m/s²]", 9),
            ("PA", "PA", "body pitch acceleration θ̈ [rad/s²]", 10),
            ("RA", "RA", "body roll acceleration φ̈ [rad/s²]", 11),
            ("TF", "Σ|TF_i|", "Σ|dynamic tyre force| [N]", 12),
            ("TV", "Σ|TV_i|", "Σ|wheel velocity| [m/s]", 13),
            ("SD", "Σ|SD_i|", "Σ|suspension deflection| [m]", 14),
        ];
        for (q, shown, label, fig) in quantities {
            let series = |who: &str| -> Result<Vec<(f64, f64)>> {
                t.rows
                    .iter()
                    .map(|r| Ok((t.num(r, "time")?, t.num(r, &format!("{who}_{q}"))?)))
                    .collect()
            };
            let (z, wv) = (series("Z1")?, series("W")?);
            let peak = |s: &[(f64, f64)]| s.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
            let title = format!("Fig. {fig}: {shown} of Z1 and W on the step road");
            let caption = format!(
                "{title}. Peak: Z1 {}, W {} ({:+.1} % for Z1; sampled at 1 ms, the exact maxima are in the tables).",
                sig(peak(&z), 4),
                sig(peak(&wv), 4),
                100.0 * (peak(&z) / peak(&wv) - 1.0)
            );
            let lines = [
                Line { name: "Z1".into(), points: &z, colour: Z_COLOUR },
                Line { name: "W".into(), points: &wv, colour: W_COLOUR },
            ];
            figures.push(Figure {
                file: format!("step-{q}.svg"),
                svg: plots::lines(&title, "time [s]", label, &lines)?,
                caption,
            });
        }
        for (road, fig, what) in [
            ("bumps-low", 16, "two bumps λ = 20 m at 20 m/s (1 Hz)"),
            ("bumps-high", 18, "ten bumps λ = 0.4 m at 20 m/s (50 Hz)"),
        ] {
            let t = Table::read(&dir.join("responses").join(format!("{road}.csv")))?;
            let series = |c: &str| -> Result<Vec<(f64, f64)>> {
                t.rows.iter().map(|r| Ok((t.num(r, "time")?, t.num(r, c)?))).collect()
            };
            let (z, wv) = (series("Z1_SA")?, series("W_SA")?);
            let improvement =
                summary["bump_roads"][road]["improvement_percent"].as_f64().unwrap_or(f64::NAN);
            let title = format!("Fig. {fig}: seat acceleration of Z1 and W, {road}");
            let caption = format!(
                "{title}: {what}, h = 5 cm. Z1 lowers W's peak seat acceleration by {improvement:.1} % (exact maxima; the paper reports about 10 %)."
            );
            let lines = [
                Line { name: "Z1".into(), points: &z, colour: Z_COLOUR },
                Line { name: "W".into(), points: &wv, colour: W_COLOUR },
            ];
            figures.push(Figure {
                file: format!("{road}-SA.svg"),
                svg: plots::lines(&title, "time [s]", "seat acceleration z̈p [m/s²]", &lines)?,
                caption,
            });
        }
    }
    // Convergence.
    let mut hv_series: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for (name, _) in &studies {
        let t = Table::read(&dir.join("history").join(format!("{name}.csv")))?;
        let pts: Vec<(f64, f64)> = t
            .rows
            .iter()
            .map(|r| Ok((t.num(r, "generation")?, t.num(r, "hypervolume")?)))
            .collect::<Result<_>>()?;
        let last = pts.last().map_or(1.0, |p| p.1);
        hv_series.push((name.clone(), pts.iter().map(|&(g, h)| (g, h / last)).collect()));
    }
    let lines: Vec<Line> = hv_series
        .iter()
        .enumerate()
        .map(|(k, (n, p))| Line { name: n.clone(), points: p, colour: plots::palette(k) })
        .collect();
    figures.push(Figure {
        file: "convergence.svg".into(),
        svg: plots::lines("Convergence: hypervolume per generation", "generation", "hypervolume / final hypervolume", &lines)?,
        caption: "Hypervolume of each study's first front per generation, divided by its final value (each study's reference point is in history/<study>.csv). Flat lines at 1: converged.".into(),
    });
    for f in &figures {
        write_atomic(&dir.join("figures").join(&f.file), f.svg.as_bytes())?;
    }
    let html = html(&summary, &config, &command, &w, points.as_ref(), &figures)?;
    write_atomic(&dir.join("report.html"), html.as_bytes())
}

fn html(
    summary: &Value,
    config: &Config,
    command: &str,
    w: &RideMetrics,
    points: Option<&Table>,
    figures: &[Figure],
) -> Result<String> {
    let mut h = String::new();
    let title = if command == "reproduce" {
        "suspopt: the paper's study".to_string()
    } else {
        "suspopt: optimisation study".to_string()
    };
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title><style>{}</style></head><body>\n<h1>{}</h1>\n",
        esc(&title),
        CSS,
        esc(&title)
    );
    // What was run.
    let wall = summary["wall_time_s"]["total"].as_f64().unwrap_or(f64::NAN);
    let _ = write!(h, "<section id=\"run\"><h2>What was run</h2><table class=\"kv\">");
    let kv = |h: &mut String, k: &str, v: String| {
        let _ = write!(h, "<tr><th>{}</th><td>{}</td></tr>", esc(k), esc(&v));
    };
    kv(
        &mut h,
        "program",
        format!("suspopt {} {command}", summary["suspopt"].as_str().unwrap_or("?")),
    );
    kv(&mut h, "seed", format!("{}", summary["seed"]));
    kv(
        &mut h,
        "population × generations",
        format!("{} × {}", summary["population"], summary["generations"]),
    );
    kv(&mut h, "variation scheme", summary["variation_scheme"].as_str().unwrap_or("?").into());
    kv(&mut h, "knee method", summary["knee_method"].as_str().unwrap_or("?").into());
    kv(&mut h, "road", crate::commands::road_label(&config.road));
    // The one machine-dependent value of the report, marked so that comparisons can skip it.
    let _ = write!(h, "<tr><th>wall time</th><td id=\"wall-time\">{wall:.1} s</td></tr>");
    if let Some(s) = summary["scales"].as_object() {
        kv(
            &mut h,
            "scales s_q",
            Metric::ALL
                .iter()
                .map(|q| {
                    format!("{} = {}", q.code(), sig(s[q.code()].as_f64().unwrap_or(f64::NAN), 6))
                })
                .collect::<Vec<_>>()
                .join(", "),
        );
    }
    if let Some(c) = summary["constraints"].as_array() {
        if !c.is_empty() {
            kv(
                &mut h,
                "constraints",
                c.iter().filter_map(Value::as_str).collect::<Vec<_>>().join(", "),
            );
        }
    }
    let _ = writeln!(
        h,
        "</table><details><summary>Full configuration</summary><pre>{}</pre></details></section>",
        esc(&toml::to_string(config).unwrap_or_default())
    );
    // Tables 4, 3 and 5, from the same cells as table3.md … table5.md.
    let rows: Vec<PointRow> = match points {
        Some(p) => p.rows.iter().map(|r| point_row(p, r)).collect::<Result<_>>()?,
        None => Vec::new(),
    };
    let section = |h: &mut String, id: &str, title: &str, note: &str, cells: tables::Cells| {
        let _ = writeln!(
            h,
            "<section id=\"{id}\"><h2>{}</h2>{note}{}</section>",
            esc(title),
            cells.html()
        );
    };
    if command == "reproduce" {
        section(
            &mut h,
            "table4",
            "Table 4: the reference design W on the step road",
            "",
            tables::table4(w),
        );
    }
    if !rows.is_empty() {
        section(
            &mut h,
            "table3",
            "Table 3: the optimum points of every study",
            "<p>F1, F2, …: the study's objectives in the order of its name (SNC and SNS for SNC-SNS). X: best F1, Y: best F2, Z: trade-off. Design variables in whole N/m and N·s/m (full precision in points.csv).</p>",
            tables::table3(&rows),
        );
    }
    if command == "reproduce" {
        section(
            &mut h,
            "table5",
            "Table 5: maximum seat acceleration of W and Z1..Z6",
            "",
            tables::table5(w, &rows),
        );
    }
    // Figures.
    h.push_str("<section id=\"figures\"><h2>Figures</h2>\n");
    for f in figures {
        let _ = writeln!(
            h,
            "<figure id=\"{}\">{}<figcaption>{}</figcaption></figure>",
            esc(&f.file),
            f.svg,
            esc(&f.caption)
        );
    }
    h.push_str("</section>\n");
    // Modal table.
    h.push_str("<section id=\"modes\"><h2>Natural frequencies and damping ratios</h2><p>Undamped-equivalent natural frequency f<sub>n</sub> [Hz] and damping ratio ζ of each mode, labelled by its dominant coordinate.</p><table><tr><th>point</th>");
    for l in FULL_CAR_MODE_LABELS {
        let _ = write!(h, "<th>{}</th>", esc(l));
    }
    h.push_str("</tr>");
    let mut designs: Vec<(String, Design)> = Vec::new();
    if let Some(p) = points {
        for r in &p.rows {
            designs.push((format!("{} {}", r[0], r[1]), p.design(r)?));
        }
    }
    designs.push(("W".into(), Design::W));
    for (name, d) in designs {
        let car = FullCar::new(&config.vehicle, &d)?;
        let ms: BTreeMap<String, (f64, f64)> = modes(&car.mechanism, &FULL_CAR_MODE_LABELS)?
            .into_iter()
            .map(|m| (m.label, (m.natural_frequency, m.damping_ratio)))
            .collect();
        let _ = write!(h, "<tr><td>{}</td>", esc(&name));
        for l in FULL_CAR_MODE_LABELS {
            let (f, z) = ms[l];
            let _ = write!(h, "<td>{f:.2} Hz<br><span class=\"z\">ζ {z:.2}</span></td>");
        }
        h.push_str("</tr>");
    }
    h.push_str("</table></section>\n<footer>Written by suspopt from the files of this directory; regenerate with <code>suspopt report DIR</code>.</footer></body></html>\n");
    Ok(h)
}

const CSS: &str = "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\
h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}\
table{border-collapse:collapse;font-size:.85em;margin:.5em 0;display:block;overflow-x:auto}\
th,td{border:1px solid #ddd;padding:.25em .5em;text-align:right;white-space:nowrap}\
th{background:#f4f4f4}table.kv th,table.kv td{text-align:left}td:first-child,td:nth-child(2){text-align:left}\
figure{margin:1.5em 0}figure svg{max-width:100%;height:auto}figcaption{font-size:.9em;color:#444;max-width:720px}\
.z{color:#777;font-size:.9em}pre{background:#f8f8f8;padding:.5em;font-size:.8em;overflow-x:auto}footer{margin-top:3em;color:#777;font-size:.85em}";
