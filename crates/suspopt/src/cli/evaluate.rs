//! `suspopt evaluate`: the metrics of one design or of many (in parallel, in input order)
//! on one road as a table, JSON or CSV — the six peak metrics on a road of a given shape,
//! the ten stochastic metrics of SPEC §7 on a random road, and with `--comfort` the
//! time-domain comfort of the run (SPEC §7, [`ride::comfort`]).

use rayon::prelude::*;
use ride::comfort::{seat_comfort, COMFORT_CODES, COMFORT_UNITS};
use ride::{Design, DESIGN_VARIABLES};

use crate::cli::args::{EvaluateArgs, Format};
use crate::cli::emit;
use crate::cli::inputs::{load_config, road, single_design, thread_pool};
use crate::designs;
use crate::error::{Error, Result};
use crate::measure::Scenarios;
use crate::output::{exact, sig, text_table};
use crate::roads::describe;
use crate::studydir::{Front, FrontRow};

/// Sample step of `--comfort` runs, s.
const COMFORT_SAMPLE: f64 = 1e-3;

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
    let scenarios = Scenarios::on_road(config.vehicle, road.clone())?;
    let columns = scenarios.columns();
    let comfort_road = match (a.comfort, road.time()) {
        (false, _) => None,
        (true, Some(r)) => Some(r.clone()),
        (true, None) => {
            return Err(Error::input(format!(
                "--comfort: {} has a spectrum, not one run; its stochastic aw_SA is printed without --comfort, or write a realisation with suspopt road and evaluate on that file",
                describe(&road)
            )))
        }
    };
    let extra: Vec<String> = match comfort_road {
        Some(_) => COMFORT_CODES.iter().map(|c| c.to_string()).collect(),
        None => Vec::new(),
    };
    let pool = thread_pool(a.threads)?;
    let results: Vec<Vec<f64>> = pool.install(|| {
        named
            .par_iter()
            .map(|(name, d)| {
                let mut values = scenarios.column_values(d).map_err(|f| {
                    let what = match &a.designs {
                        Some(path) => format!("{}, design {name}", path.display()),
                        None => format!("design {name}"),
                    };
                    Error::user_design(what, f.error)
                })?;
                if let Some(r) = &comfort_road {
                    let c = seat_comfort(&config.vehicle, d, r, COMFORT_SAMPLE).map_err(|e| {
                        Error::user_design(format!("design {name}, comfort run"), e)
                    })?;
                    values.extend(c.to_array());
                }
                Ok(values)
            })
            .collect::<Result<_>>()
    })?;
    let out = match a.format {
        Format::Table => {
            let mut header = vec!["design".to_string()];
            header.extend(columns.iter().map(|c| format!("{} [{}]", c.code(), c.quantity.unit())));
            header.extend(
                COMFORT_CODES
                    .iter()
                    .zip(COMFORT_UNITS)
                    .take(extra.len())
                    .map(|(c, u)| format!("{c} [{u}]")),
            );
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
        Format::Csv if extra.is_empty() => Front {
            columns: columns.clone(),
            rows: named
                .iter()
                .zip(&results)
                .map(|((_, d), values)| FrontRow { design: *d, values: values.clone() })
                .collect(),
        }
        .to_csv(),
        Format::Csv => {
            let mut text: Vec<String> = DESIGN_VARIABLES.iter().map(|s| s.to_string()).collect();
            text.extend(columns.iter().map(|c| c.code()));
            text.extend(extra.iter().cloned());
            let mut out = text.join(",") + "\n";
            for ((_, d), values) in named.iter().zip(&results) {
                let cells: Vec<String> =
                    d.to_array().iter().chain(values).map(|v| exact(*v)).collect();
                out.push_str(&cells.join(","));
                out.push('\n');
            }
            out
        }
        Format::Json => {
            let v: Vec<serde_json::Value> = named
                .iter()
                .zip(&results)
                .map(|((n, d), values)| {
                    let metrics: serde_json::Map<String, serde_json::Value> = columns
                        .iter()
                        .map(|c| c.code())
                        .chain(extra.iter().cloned())
                        .zip(values)
                        .map(|(c, v)| (c, serde_json::json!(v)))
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
