//! The HTML page of the report and the Markdown tables beside it: what was run (every
//! scenario with its road and its vehicle's changes), the tables (split so that every
//! column is on the page), the front explorer, the figures and the modes.

use std::fmt::Write as _;

use ride::Metric;

use crate::objectives::Objective;
use crate::output::{html_escape as esc, sig};
use crate::report::explorer;
use crate::report::figures::Figure;
use crate::report::tables::{self, Cells};
use crate::studydir::summary::RunKind;
use crate::studydir::values::peak_metrics;
use crate::studydir::{DesignModes, Point, Summary};

/// The tables of a run: Table 3 always, Tables 4 and 5 for the paper's study.
pub struct Tables {
    paper: bool,
    t3: Cells,
    t4: Option<(String, Cells)>,
    t5: Option<Cells>,
    t6: Option<Cells>,
    t7: Option<Cells>,
    t8: Option<Cells>,
}

impl Tables {
    pub fn new(s: &Summary, car: &crate::config::Car, points: &[Point], paper: bool) -> Self {
        // The paper's tables need the six peak metrics of the study road (a reproduce run
        // always has them).
        let w = (s.command == RunKind::Reproduce).then(|| peak_metrics(&s.columns, &s.w)).flatten();
        let t4 = w.map(|w| {
            let title = if paper {
                "Table 4: the reference design W on the paper's step road".to_string()
            } else {
                format!("Table 4: the reference design W on the study road ({})", s.road)
            };
            (title, tables::table4(&w, paper))
        });
        let sa = Objective::metric(Metric::SeatAcceleration);
        let with_sa: Vec<(&Point, f64)> =
            points.iter().filter_map(|p| p.value(&s.columns, &sa).map(|v| (p, v))).collect();
        Self {
            paper,
            t3: tables::table3(points, car, &s.columns),
            t4,
            t5: w.map(|w| tables::table5(&w, &with_sa)),
            t6: s
                .response_point
                .as_ref()
                .zip(s.bump_roads.as_ref())
                .and_then(|(rp, b)| tables::comfort_table(rp.point.as_str(), b)),
            t7: crate::report::scenarios::table(points, s),
            t8: tables::holding(points, s),
        }
    }

    fn table4_note(paper: bool) -> &'static str {
        if paper {
            ""
        } else {
            "The paper's Table 4 is for its car on the 5 cm ideal step at 20 m/s; this study's car or road differs, so there is nothing to compare with."
        }
    }

    /// `(n, text)` of `table<n>.md`.
    pub fn markdown(&self, s: &Summary) -> Vec<(u32, String)> {
        let footer = format!(
            "\n_Written by suspopt {}; seeds, budgets and the whole configuration are in summary.json._\n",
            s.suspopt
        );
        let mut out = vec![(
            3,
            format!(
                "# Table 3: optimum points of every study\n\nF1, F2, …: the study's objectives in the order of its name (SNC and SNS for the weighted study).\n\n{}{footer}",
                self.t3.markdown()
            ),
        )];
        if let Some((title, t4)) = &self.t4 {
            let note = Self::table4_note(self.paper);
            let note = if note.is_empty() { String::new() } else { format!("{note}\n\n") };
            out.push((4, format!("# {title}\n\n{note}{}{footer}", t4.markdown())));
        }
        if let Some(t5) = &self.t5 {
            out.push((
                5,
                format!(
                    "# Table 5: maximum seat acceleration of W and of every trade-off point\n\n{}{footer}",
                    t5.markdown()
                ),
            ));
        }
        if let Some(t6) = &self.t6 {
            out.push((6, format!("# {T6_TITLE}\n\n{T6_NOTE}\n\n{}{footer}", t6.markdown())));
        }
        if let Some(t7) = &self.t7 {
            out.push((7, format!("# {T7_TITLE}\n\n{T7_NOTE}\n\n{}{footer}", t7.markdown())));
        }
        if let Some(t8) = &self.t8 {
            out.push((8, format!("# {T8_TITLE}\n\n{T8_NOTE}\n\n{}{footer}", t8.markdown())));
        }
        out
    }
}

const T8_TITLE: &str = "Table 8: road holding, rattle space and damper power on the random road";
const T8_NOTE: &str = "For the chosen points and W, exact for the linear model on the random road: P_LO the probability that the worst wheel's tyre leaves the road, Φ(−F_s/σ_TF) with F_s its static load; N_SD the expected rate at which the worst strut's deflection leaves ±rattle_space (Rice's formula); P_D the mean power the dampers dissipate.";
const T7_TITLE: &str = "Table 7: the objectives in every scenario";
const T7_NOTE: &str = "Each objective's quantity in each scenario for the chosen points and W: where each design is weakest. @max objectives take the largest of a row's values, @mean their weighted mean.";
const T6_TITLE: &str = "Table 6: time-domain comfort on the paper's bump roads (ISO 2631-1)";
const T6_NOTE: &str = "The Wk-weighted seat acceleration, exact at 1 ms (0.2 ms on the 50 Hz road) samples, from rest until 3 s after the last bump: its RMS aw_SA, vibration dose value VDV_SA, maximum 1 s running RMS MTVV_SA and crest factor CF_SA. A crest factor above 9 is where ISO 2631-1 says the RMS understates a shock and VDV should be used.";

fn section(h: &mut String, id: &str, title: &str, note: &str, cells: &Cells) {
    let _ =
        writeln!(h, "<section id=\"{id}\"><h2>{}</h2>{note}{}</section>", esc(title), cells.html());
}

/// The whole page; `explorer` is the explorer's data ([`explorer::data`]).
pub fn page(
    s: &Summary,
    tables: &Tables,
    figures: &[Figure],
    modes: &[DesignModes],
    explorer: &str,
) -> String {
    let paper = tables.paper;
    let mut h = String::new();
    let title = match s.command {
        RunKind::Reproduce if paper => "suspopt: the paper's study",
        RunKind::Reproduce => "suspopt: the paper's study on another car or road",
        RunKind::Optimize => "suspopt: optimisation study",
    };
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{0}</title><style>{CSS}</style></head><body>\n<h1>{0}</h1>\n",
        esc(title)
    );
    run_section(&mut h, s);
    if let Some((title, t4)) = &tables.t4 {
        let note = Tables::table4_note(paper);
        let note = if note.is_empty() { String::new() } else { format!("<p>{}</p>", esc(note)) };
        section(&mut h, "table4", title, &note, t4);
    }
    section(
        &mut h,
        "table3",
        "Table 3: the optimum points of every study",
        "<p>F1, F2, …: the study's objectives in the order of its name (SNC and SNS for SNC-SNS). X: best F1, Y: best F2, Z: trade-off. Design variables in whole N/m and N·s/m (full precision in points.csv).</p>",
        &tables.t3,
    );
    if let Some(t5) = &tables.t5 {
        section(
            &mut h,
            "table5",
            "Table 5: maximum seat acceleration of W and of every trade-off point",
            "",
            t5,
        );
    }
    if let Some(t6) = &tables.t6 {
        section(&mut h, "table6", T6_TITLE, &format!("<p>{}</p>", esc(T6_NOTE)), t6);
    }
    if let Some(t7) = &tables.t7 {
        section(&mut h, "table7", T7_TITLE, &format!("<p>{}</p>", esc(T7_NOTE)), t7);
    }
    if let Some(t8) = &tables.t8 {
        section(&mut h, "table8", T8_TITLE, &format!("<p>{}</p>", esc(T8_NOTE)), t8);
    }
    h.push_str(explorer::SECTION);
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
    modes_section(&mut h, s, modes);
    let _ = write!(
        h,
        "<footer>Written by suspopt from the files of this directory; regenerate with <code>suspopt report DIR</code>.</footer>\n<script type=\"application/json\" id=\"explorer-data\">{explorer}</script>\n<script>{}</script>\n</body></html>\n",
        explorer::SCRIPT
    );
    h
}

fn run_section(h: &mut String, s: &Summary) {
    let _ = write!(h, "<section id=\"run\"><h2>What was run</h2><table class=\"kv\">");
    let kv = |h: &mut String, k: &str, v: String| {
        let _ = write!(h, "<tr><th>{}</th><td>{}</td></tr>", esc(k), esc(&v));
    };
    let command = match s.command {
        RunKind::Reproduce => "reproduce",
        RunKind::Optimize => "optimize",
    };
    kv(h, "program", format!("suspopt {} {command}", s.suspopt));
    kv(h, "seed", s.seed.to_string());
    kv(h, "population × generations", format!("{} × {}", s.population, s.generations));
    let mut optimizers: Vec<String> = s
        .studies
        .iter()
        .filter_map(|st| {
            let name = match st.algorithm.as_deref()? {
                "nsga3" => "NSGA-III",
                "nsga2" => "NSGA-II",
                other => other,
            };
            Some(match st.directions {
                Some(d) => format!("{name} ({d} reference directions)"),
                None => name.to_string(),
            })
        })
        .collect();
    optimizers.dedup();
    if !optimizers.is_empty() {
        kv(h, "optimizer", optimizers.join(", "));
    }
    kv(h, "variation scheme", s.variation_scheme.name().into());
    kv(h, "knee method", s.knee_method.name().into());
    let several = s.scenarios.len() > 1;
    kv(h, if several { "study road" } else { "road" }, s.road.clone());
    let base = crate::config::car::tables_of(&s.config.model).0;
    kv(h, "model", s.config.model.family().name().into());
    if several || s.scenarios.iter().any(|sc| sc.vehicle != base) {
        let _ = write!(h, "<tr><th>scenarios</th><td><ul class=\"scenarios\">");
        for sc in &s.scenarios {
            let changes = vehicle_changes(&base, &sc.vehicle);
            let _ = write!(
                h,
                "<li><b>{}</b>: {}{}{}</li>",
                esc(&sc.name),
                esc(&sc.road),
                if several { format!("; weight {}", sc.weight) } else { String::new() },
                if changes.is_empty() {
                    "; the base vehicle".to_string()
                } else {
                    format!("; vehicle: {}", esc(&changes.join(", ")))
                }
            );
        }
        h.push_str("</ul></td></tr>");
    }
    // The one machine-dependent value of the report, marked so that comparisons can skip it.
    let _ = write!(
        h,
        "<tr><th>wall time</th><td id=\"wall-time\">{:.1} s</td></tr>",
        s.wall_time_s.total
    );
    if let Some(sc) = &s.scales {
        let text: Vec<String> =
            Metric::ALL.iter().map(|&q| format!("{} = {}", q.code(), sig(sc.get(q), 6))).collect();
        kv(h, "scales s_q", text.join(", "));
    }
    if !s.constraints.is_empty() {
        let c: Vec<String> = s.constraints.iter().map(|c| c.to_string()).collect();
        kv(h, "constraints", c.join(", "));
    }
    let _ = writeln!(
        h,
        "</table><details><summary>Full configuration</summary><pre>{}</pre></details></section>",
        esc(&s.config.to_toml())
    );
}

/// The vehicle keys of `scenario` that differ from `base`: `key value (base value)`.
fn vehicle_changes(a: &toml::Table, b: &toml::Table) -> Vec<String> {
    let shown = |v: &toml::Value| match v {
        toml::Value::Float(x) => format!("{x}"),
        toml::Value::String(s) => s.clone(),
        v => v.to_string(),
    };
    b.iter()
        .filter(|(k, v)| a.get(*k) != Some(v))
        .map(|(k, v)| {
            format!("{k} {} (base {})", shown(v), a.get(k).map_or("–".to_string(), shown))
        })
        .collect()
}

/// The order of the modal table's columns: by W's natural frequency, as `suspopt modes
/// --design w` lists its modes (in modes.csv's order where W is missing). One column per
/// mode for every design: another design's own order can differ where two modes are close.
fn mode_order(modes: &[DesignModes]) -> Vec<usize> {
    let n = modes.first().map_or(0, |d| d.modes.len());
    let mut order: Vec<usize> = (0..n).collect();
    if let Some(w) = modes.iter().find(|d| d.name == "W") {
        order.sort_by(|&a, &b| w.modes[a][0].total_cmp(&w.modes[b][0]));
    }
    order
}

/// Which car modes.csv's modes are of: the configuration's `[vehicle]`, which the run's
/// scenarios may change.
fn modes_vehicle(s: &Summary) -> String {
    let base: Vec<&str> = s
        .scenarios
        .iter()
        .filter(|sc| sc.vehicle == crate::config::car::tables_of(&s.config.model).0)
        .map(|sc| sc.name.as_str())
        .collect();
    let mut others: Vec<(Vec<&str>, Vec<String>)> = Vec::new();
    let base_table = crate::config::car::tables_of(&s.config.model).0;
    for sc in s.scenarios.iter().filter(|sc| sc.vehicle != base_table) {
        let changes = vehicle_changes(&base_table, &sc.vehicle);
        match others.iter_mut().find(|o| o.1 == changes) {
            Some(o) => o.0.push(&sc.name),
            None => others.push((vec![&sc.name], changes)),
        }
    }
    if others.is_empty() {
        return "Computed for the study's car (the [vehicle] of the full configuration under What was run).".into();
    }
    let used = match base.as_slice() {
        [] => String::new(),
        [one] => format!(", which scenario {one} uses"),
        many => format!(", which scenarios {} use", many.join(", ")),
    };
    let other: Vec<String> = others
        .iter()
        .map(|(names, changes)| format!("{} ({})", names.join(", "), changes.join(", ")))
        .collect();
    format!(
        "Computed for the base car, the [vehicle] of the full configuration{used}; not for the changed car of {}, whose modes differ.",
        other.join("; ")
    )
}

fn modes_section(h: &mut String, s: &Summary, modes: &[DesignModes]) {
    let _ = write!(
        h,
        "<section id=\"modes\"><h2>Natural frequencies and damping ratios</h2><p>Undamped-equivalent natural frequency f<sub>n</sub> [Hz] and damping ratio ζ of each mode, labelled by its dominant coordinate; the columns in order of W's natural frequency, as <code>suspopt modes</code> lists W's (another design's modes can come in another order where two are close, as pitch and roll). {}</p>",
        esc(&modes_vehicle(s))
    );
    let order = mode_order(modes);
    let mut header = vec!["point".to_string()];
    let labels = s.config.model.family().mode_labels();
    header.extend(order.iter().map(|&k| labels.get(k).copied().unwrap_or("?").to_string()));
    // One study: its points by label alone.
    let prefix = match s.studies.as_slice() {
        [one] => format!("{} ", one.study),
        _ => String::new(),
    };
    let rows = modes
        .iter()
        .map(|d| {
            let mut r = vec![d.name.strip_prefix(&prefix).unwrap_or(&d.name).to_string()];
            r.extend(order.iter().map(|&k| {
                let m = d.modes[k];
                format!("{:.2} Hz\nζ {:.2}", m[0], m[2])
            }));
            r
        })
        .collect();
    h.push_str(&Cells::new(header, rows).html());
    h.push_str("</section>\n");
}

const CSS: &str = "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\
h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}\
table{border-collapse:collapse;font-size:.85em;margin:.5em 0}caption{text-align:left;color:#666;font-size:.9em;padding:.2em 0}\
th,td{border:1px solid #ddd;padding:.25em .5em;text-align:right;white-space:nowrap}\
th{background:#f4f4f4;white-space:normal}table.kv th,table.kv td{text-align:left}table.kv td{white-space:normal}td:first-child,td:nth-child(2){text-align:left}\
ul.scenarios{margin:0;padding-left:1.2em}\
figure{margin:1.5em 0}figure svg{max-width:100%;height:auto}figcaption{font-size:.9em;color:#444;max-width:720px}\
.z{color:#777;font-size:.9em}pre{background:#f8f8f8;padding:.5em;font-size:.8em;white-space:pre-wrap}footer{margin-top:3em;color:#777;font-size:.85em}\
#explorer svg{border:1px solid #eee;max-width:100%;height:auto;display:block;margin:.5em 0}\
#ex-tip{position:absolute;background:#fff;border:1px solid #999;padding:.3em .5em;font-size:.8em;box-shadow:0 2px 6px #0003;pointer-events:none}\
#ex-tip table{font-size:1em;margin:0}#ex-tip hr{border:0;border-top:1px solid #ccc;margin:0}\
.ex-controls label,#ex-axes label{margin-right:.8em;font-size:.9em;white-space:nowrap;display:inline-block}#ex-legend{font-size:.85em;margin:.2em 0 .8em}.ex-key{margin-right:1.2em;white-space:nowrap}.ex-swatch{display:inline-block;width:22px;vertical-align:middle;margin-right:.35em}.ex-brush{margin-right:1em;font-size:.9em;color:#1f77b4}\
.ex-copy{margin:.4em 0}.ex-copy label{display:block;font-size:.85em;color:#555}.ex-copy textarea{width:90%;font-family:monospace;font-size:.8em}\
.ex-point{cursor:pointer}\
@page{margin:12mm}@media print{.screen-only{display:none}body{max-width:none;margin:0;padding:0}table{font-size:8.5pt}figure{break-inside:avoid}}";
