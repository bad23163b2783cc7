//! `suspopt evaluate`: the metrics of one design or of many (in parallel, in input order)
//! on one road as a table, JSON or CSV — the six peak metrics on a road of a given shape,
//! the ten stochastic metrics of SPEC §7 on a random road.

use rayon::prelude::*;
use ride::Design;

use crate::cli::args::{EvaluateArgs, Format};
use crate::cli::emit;
use crate::cli::inputs::{load_config, road, single_design, thread_pool};
use crate::designs;
use crate::error::{Error, Result};
use crate::measure::Scenarios;
use crate::output::{sig, text_table};
use crate::roads::describe;
use crate::scenarios::Scenario;
use crate::studydir::{Front, FrontRow};

/// Runs the command.
pub fn run(a: &EvaluateArgs) -> Result<()> {
    let config = load_config(&a.config)?;
    let road = road(&a.road, &config)?;
    let named: Vec<(String, Design)> = match &a.designs {
        Some(path) => designs::read_csv(path)?
            .into_iter()
            .enumerate()
            .map(|(i, d)| (format!("{}", i + 1), d))
            .collect(),
        None => vec![single_design(&a.design)?],
    };
    let scenario = Scenario {
        name: "road".into(),
        vehicle: config.vehicle,
        road: road.clone(),
        weight: 1.0,
        declared: false,
    };
    let scenarios = Scenarios::new(vec![scenario])?;
    let columns = scenarios.columns();
    let pool = thread_pool(a.threads)?;
    let results: Vec<Vec<f64>> = pool.install(|| {
        named
            .par_iter()
            .map(|(name, d)| {
                let m = scenarios.measure(d).map_err(|f| {
                    let what = match &a.designs {
                        Some(path) => format!("{}, design {name}", path.display()),
                        None => format!("design {name}"),
                    };
                    Error::user_design(what, f.error)
                })?;
                Ok(columns.iter().map(|c| scenarios.value(c, &m, None)).collect())
            })
            .collect::<Result<_>>()
    })?;
    let out = match a.format {
        Format::Table => {
            let mut header = vec!["design".to_string()];
            header.extend(columns.iter().map(|c| format!("{} [{}]", c.code(), c.quantity.unit())));
            let rows: Vec<Vec<String>> = named
                .iter()
                .zip(&results)
                .map(|((n, _), values)| {
                    let mut r = vec![n.clone()];
                    r.extend(values.iter().map(|v| sig(*v, 5)));
                    r
                })
                .collect();
            format!("on {}\n{}", describe(&road), text_table(&header, &rows))
        }
        Format::Csv => Front {
            columns: columns.clone(),
            rows: named
                .iter()
                .zip(&results)
                .map(|((_, d), values)| FrontRow { design: *d, values: values.clone() })
                .collect(),
        }
        .to_csv(),
        Format::Json => {
            let v: Vec<serde_json::Value> = named
                .iter()
                .zip(&results)
                .map(|((n, d), values)| {
                    let metrics: serde_json::Map<String, serde_json::Value> = columns
                        .iter()
                        .zip(values)
                        .map(|(c, v)| (c.code(), serde_json::json!(v)))
                        .collect();
                    serde_json::json!({ "design": n, "variables": d, "metrics": metrics })
                })
                .collect();
            let doc = serde_json::json!({
                "suspopt": env!("CARGO_PKG_VERSION"), "road": describe(&road), "results": v,
            });
            serde_json::to_string_pretty(&doc).map_err(|e| Error::Failed(e.to_string()))? + "\n"
        }
    };
    emit(&out)
}
