//! The report's front explorer: every study's front as data inside the page (the front
//! file's own header and lines), the chosen points and W with their colours, which figures
//! show a stored response of which design, and the command lines that compute a design
//! anew; read by the page's script ([`SCRIPT`], vanilla JavaScript, no file or network).
//!
//! The design variables are the front header's columns before its value columns, so the
//! explorer follows the file: it knows no fixed number of variables.

use serde_json::{json, Value};

use crate::objectives::Weighting;
use crate::report::figures::Figure;
use crate::report::palette::{self, chosen};
use crate::report::study::Study;
use crate::roads::is_road_spelling;
use crate::studydir::values::column_value;
use crate::studydir::{Point, Summary};

/// The explorer's script.
pub const SCRIPT: &str = include_str!("explorer.js");

/// The explorer's page part (filled by [`SCRIPT`]); hidden in print and without script.
pub const SECTION: &str = r#"<section id="explorer" class="screen-only" hidden><h2>Front explorer</h2>
<p>Hover a design of the front for its variables and metrics; click it to select it (its metrics beside W's, its command lines, its response where the directory holds it); drag along an axis of the parallel coordinates to keep only the designs within that range, in every plot and front figure (click the axis to clear it). The figures below are the static ones, for print.</p>
<div class="ex-controls"><label>study <select id="ex-study"></select></label> <label>x <select id="ex-x"></select></label> <label>y <select id="ex-y"></select></label> <button type="button" id="ex-clear">clear brushes</button> <span id="ex-count"></span></div>
<div id="ex-brushes"></div>
<svg id="ex-scatter" width="560" height="400" role="img" aria-label="front scatter"></svg>
<div id="ex-axes"></div>
<svg id="ex-parallel" width="1060" height="330" role="img" aria-label="parallel coordinates"></svg>
<div id="ex-legend"></div>
<div id="ex-tip" hidden></div>
<div id="ex-selected"><p>No design selected.</p></div>
</section>
"#;

/// Escapes JSON text for a `<script>` element: no `<` at all (`</script>` would close it,
/// `<!--` change how it is parsed); in JSON a `<` can only stand in a string, where
/// `\u003c` is the same character.
pub fn script_safe(json: &str) -> String {
    json.replace('<', "\\u003c")
}

/// A number for the data: JSON's null where it is not finite.
fn number(v: f64) -> Value {
    if v.is_finite() {
        json!(v)
    } else {
        Value::Null
    }
}

/// The command-line hints of a run: what `suspopt evaluate`, `simulate` or `frf` needs
/// besides the design to measure it as the study did.
fn hints(s: &Summary) -> Value {
    let default = crate::config::Config::default();
    let config = s.config.model != default.model
        || s.config.design_variables().ok() != default.design_variables().ok()
        || s.config.road != default.road
        || !s.config.scenarios.is_empty();
    let mut lines = Vec::new();
    if s.config.scenarios.is_empty() {
        lines.push(json!({
            "what": if config { "on the study's road and car (study.toml: the full configuration under What was run)" } else { "on the study's road and car" },
            "flags": if config { "--config study.toml" } else { "" },
        }));
    }
    for sc in &s.config.scenarios {
        let mut flags = vec!["--config study.toml".to_string()];
        flags.extend(sc.road.as_ref().map(|r| format!("--road {r}")));
        flags.extend(sc.speed.map(|v| format!("--speed {v}")));
        let changes: Vec<String> = sc.vehicle.iter().map(|(k, v)| format!("{k} = {v}")).collect();
        let what = if changes.is_empty() {
            format!("in scenario {}", sc.name)
        } else {
            format!(
                "in scenario {} (with study.toml's [vehicle] set to {})",
                sc.name,
                changes.join(", ")
            )
        };
        lines.push(json!({"what": what, "flags": flags.join(" ")}));
    }
    for sc in s.scenarios.iter().filter(|sc| is_road_spelling(&sc.name)) {
        let flags = if config {
            format!("--config study.toml --road {}", sc.name)
        } else {
            format!("--road {}", sc.name)
        };
        lines.push(json!({"what": format!("on {}", sc.road), "flags": flags}));
    }
    let random = s.config.road().random().is_some();
    json!({
        "evaluate": lines,
        "response": if random {
            json!({"command": "frf", "flags": if config { "--config study.toml --out frf.csv" } else { "--out frf.csv" }, "what": "its frequency responses and response spectra on the study's random road"})
        } else {
            json!({"command": "simulate", "flags": if config { "--config study.toml --out response.csv" } else { "--out response.csv" }, "what": "its time history on the study road"})
        },
        "config": s.config.to_toml(),
    })
}

/// The explorer's data: one entry per study.
pub fn data(
    studies: &[Study],
    points: &[Point],
    summary: &Summary,
    weighting: Option<&Weighting>,
    figures: &[Figure],
) -> String {
    let has = |f: &str| figures.iter().any(|x| x.file == f);
    let studies: Vec<Value> = studies
        .iter()
        .map(|st| {
            let header = st.front.header();
            let text = st.front.to_csv();
            let rows: Vec<&str> = text.lines().skip(1).collect();
            let variables = &st.front.variables;
            let w_objectives = summary
                .studies
                .iter()
                .find(|s| s.study == st.name)
                .and_then(|s| s.w_objectives.clone());
            let model = summary.config.model;
            let w_variables =
                variables.iter().map(|v| model.get(v).map_or(Value::Null, number));
            let w_values = st
                .front
                .columns
                .iter()
                .map(|c| {
                    let v = column_value(c, &summary.columns, &summary.w, weighting);
                    let o = st.objectives.iter().position(|o| o == c);
                    match (v.is_finite(), o, &w_objectives) {
                        (false, Some(k), Some(w)) => number(w[k]),
                        _ => number(v),
                    }
                });
            let w: Vec<Value> = w_variables.chain(w_values).collect();
            let units: Vec<String> = variables
                .iter()
                .map(|v| model.family().spec(v).map_or("", |p| p.unit).to_string())
                .chain(st.front.columns.iter().map(|c| c.quantity.unit().to_string()))
                .collect();
            let chosen: Vec<Value> = chosen(points, &st.name, &st.objectives)
                .into_iter()
                .map(|c| {
                    let row = st.front.rows.iter().position(|r| r.design == c.point.design);
                    let labels: Vec<String> = points
                        .iter()
                        .filter(|p| p.study == st.name && p.design == c.point.design)
                        .map(|p| p.label.to_string())
                        .collect();
                    let response = summary.response_point.as_ref().is_some_and(|rp| {
                        rp.study == st.name && labels.contains(&rp.point)
                    });
                    let spectra = summary.random_road.as_ref().is_some_and(|rr| {
                        labels.iter().any(|l| rr.designs.contains(&l.replace(' ', "_")))
                    });
                    let mut figs: Vec<String> = Vec::new();
                    if response {
                        figs.extend(figures.iter().filter(|f| f.file.starts_with("study-road-") || f.file.starts_with("bumps-")).map(|f| f.file.clone()));
                    }
                    if spectra {
                        figs.extend(["seat-transmissibility.svg", "weighted-seat-psd.svg", "body-transmissibility.svg", "weighted-body-psd.svg", "comfort-bands.svg", "lift-off.svg"].iter().filter(|f| has(f)).map(|f| f.to_string()));
                    }
                    json!({
                        "label": c.label,
                        "colour": palette::hex(c.colour),
                        "row": row,
                        "figures": figs,
                    })
                })
                .collect();
            let overlays: Vec<Value> = figures
                .iter()
                .filter_map(|f| f.overlay.as_ref().filter(|o| o.study == st.name).map(|o| (f, o)))
                .map(|(f, o)| json!({"figure": f.file, "x": o.x, "y": o.y, "map": {"x": [o.map.x.0, o.map.x.1, o.map.x.2, o.map.x.3], "y": [o.map.y.0, o.map.y.1, o.map.y.2, o.map.y.3]}}))
                .collect();
            json!({
                "name": st.name,
                "file": format!("fronts/{}.csv", crate::studydir::names::file_stem(&st.name)),
                "objectives": st.objectives.iter().map(|o| o.code()).collect::<Vec<_>>(),
                "header": header.split(',').collect::<Vec<_>>(),
                "variables": variables,
                "units": units,
                "rows": rows,
                "w": w,
                "chosen": chosen,
                "overlays": overlays,
            })
        })
        .collect();
    let data = json!({
        "studies": studies,
        "colours": {"front": palette::hex(palette::FRONT), "W": palette::hex(palette::W)},
        "commands": hints(summary),
    });
    script_safe(&data.to_string())
}

#[cfg(test)]
mod tests {
    #[test]
    fn nothing_in_the_data_closes_the_script() {
        let s = super::script_safe(r#"{"a":"</script><!--"}"#);
        assert!(!s.contains('<'));
        assert_eq!(s, r#"{"a":"\u003c/script>\u003c!--"}"#);
        let back: serde_json::Value = serde_json::from_str(&s).unwrap();
        assert_eq!(back["a"], "</script><!--");
    }
}
