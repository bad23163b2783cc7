//! `suspopt evaluate`: the metrics of one design or of many (in parallel, in input order)
//! on one road as a table, JSON or CSV — the six peak metrics on a road of a given shape,
//! the ten stochastic metrics on a random road, and with `--comfort` the time-domain comfort
//! of the run ([`ride::comfort`]). Every design is measured before anything is printed (an
//! error prints nothing), and the output is written as it is formatted: a million designs
//! cost their values (8 bytes each), not their text.

use rayon::prelude::*;
use ride::comfort::COMFORT_UNITS;
use ride::model::ModelComfort;

use crate::cli::args::{EvaluateArgs, Format};
use crate::cli::inputs::{design_car, load_config, road, single_design, thread_pool};
use crate::cli::stdout_writer;
use crate::designs;
use crate::error::{Error, Result};
use crate::measure::Scenarios;
use crate::output::{exact, sig, text_table_line, text_table_widths};
use crate::roads::describe;

/// Sample step of `--comfort` runs, s.
const COMFORT_SAMPLE: f64 = 1e-3;

/// Designs measured per parallel batch.
const BATCH: usize = 4096;

/// Runs the command.
pub fn run(a: &EvaluateArgs) -> Result<()> {
    let config = load_config(&a.config)?;
    let road = road(&a.road, &config)?;
    let (names, car, designs) = match &a.designs {
        Some(path) => {
            let mut args =
                crate::cli::args::DesignArgs { set: a.design.set.clone(), ..Default::default() };
            args.variables = a.design.variables.clone();
            let car = design_car(&args, &config)?;
            if let Some(k) = crate::cli::inputs::set_keys(&a.design)?
                .into_iter()
                .find(|k| car.names().contains(&k.as_str()))
            {
                return Err(Error::input(format!(
                    "--set {k}: {k} is a design variable, a column of {}: leave it out of --set (or of --variables)",
                    path.display()
                )));
            }
            let d = designs::read_csv(path, &car)?;
            (None, car, d)
        }
        None => {
            let (name, car, d) = single_design(&a.design, &config)?;
            (Some(name), car, vec![d])
        }
    };
    let name = |i: usize| names.clone().unwrap_or_else(|| format!("{}", i + 1));
    let scenarios = Scenarios::on_road(car.model, car.variables.clone(), road.clone())?;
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
    let signal = car.model.family().comfort_signal().metric().expect("an acceleration's metric");
    let mut extra: Vec<(String, &str)> = match comfort_road {
        Some(_) => ModelComfort::codes_of(signal).into_iter().zip(COMFORT_UNITS).collect(),
        None => Vec::new(),
    };
    if a.statics {
        let wheels = car.model.family().wheels();
        extra.extend((1..=wheels).map(|i| (format!("F_s{i}"), "N")));
        extra.extend((1..=wheels).map(|i| (format!("delta_s{i}"), "m")));
    }
    let width = columns.len() + extra.len();
    let pool = thread_pool(a.threads)?;
    let mut values: Vec<f64> = Vec::with_capacity(designs.len() * width);
    for (b, batch) in designs.chunks(BATCH).enumerate() {
        let part: Vec<Vec<f64>> = pool.install(|| {
            batch
                .par_iter()
                .enumerate()
                .map(|(k, d)| {
                    let i = b * BATCH + k;
                    let what = || match &a.designs {
                        Some(path) => format!("{}, design {}", path.display(), name(i)),
                        None => format!("design {}", name(i)),
                    };
                    let mut v = scenarios
                        .column_values(d)
                        .map_err(|f| Error::user_design(what(), f.error))?;
                    if let Some(r) = &comfort_road {
                        let c = car.with(d).and_then(|m| m.comfort(r, COMFORT_SAMPLE)).map_err(
                            |e| Error::user_design(format!("{}, comfort run", what()), e),
                        )?;
                        v.extend(c.values.to_array());
                    }
                    if a.statics {
                        let s = car.with(d).and_then(|m| m.statics()).map_err(|e| {
                            Error::user_design(format!("{}, static equilibrium", what()), e)
                        })?;
                        v.extend(&s.tyre_loads);
                        v.extend(&s.strut_deflections);
                    }
                    Ok(v)
                })
                .collect::<Result<_>>()
        })?;
        values.extend(part.into_iter().flatten());
    }
    let rows = || values.chunks(width).enumerate();
    let codes: Vec<String> =
        columns.iter().map(|c| c.code()).chain(extra.iter().map(|e| e.0.clone())).collect();
    match a.format {
        Format::Table => {
            let mut header = vec!["design".to_string()];
            header.extend(columns.iter().map(|c| format!("{} [{}]", c.code(), c.quantity.unit())));
            header.extend(extra.iter().map(|(c, u)| format!("{c} [{u}]")));
            let cells = |i: usize, v: &[f64]| {
                std::iter::once(name(i)).chain(v.iter().map(|x| sig(*x, 5))).collect::<Vec<_>>()
            };
            let widths = text_table_widths(&header, rows().map(|(i, v)| cells(i, v)));
            let mut out = stdout_writer()?;
            let mut write = |text: &str| out.write_all(text.as_bytes());
            let result = (|| {
                write(&format!("on {}\n", describe(&road)))?;
                write(&text_table_line(&header, &widths))?;
                for (i, v) in rows() {
                    write(&text_table_line(&cells(i, v), &widths))?;
                }
                Ok(())
            })();
            out.finish(result)
        }
        Format::Csv => {
            let mut out = stdout_writer()?;
            let mut header: Vec<String> = car.names().iter().map(|s| s.to_string()).collect();
            header.extend(codes);
            let result = (|| {
                out.write_all((header.join(",") + "\n").as_bytes())?;
                for ((_, v), d) in rows().zip(&designs) {
                    let cells: Vec<String> = d.iter().chain(v).map(|x| exact(*x)).collect();
                    out.write_all((cells.join(",") + "\n").as_bytes())?;
                }
                Ok(())
            })();
            out.finish(result)
        }
        Format::Json => {
            // The bytes of serde_json's pretty print of
            // {"results": [...], "road": …, "suspopt": …}, one result at a time.
            let json = |v: &serde_json::Value| {
                serde_json::to_string_pretty(v).map_err(|e| Error::Failed(e.to_string()))
            };
            let mut out = stdout_writer()?;
            let mut body = || -> Result<std::io::Result<()>> {
                if let Err(e) = out.write_all(b"{\n  \"results\": [\n") {
                    return Ok(Err(e));
                }
                for ((i, v), d) in rows().zip(&designs) {
                    let metrics: serde_json::Map<String, serde_json::Value> =
                        codes.iter().cloned().zip(v.iter().map(|x| serde_json::json!(x))).collect();
                    let variables: serde_json::Map<String, serde_json::Value> = car
                        .names()
                        .iter()
                        .zip(d)
                        .map(|(n, x)| (n.to_string(), serde_json::json!(x)))
                        .collect();
                    let one = json(&serde_json::json!({
                        "design": name(i), "variables": variables, "metrics": metrics,
                    }))?;
                    let mut text = String::with_capacity(one.len() + 64);
                    if i > 0 {
                        text.push_str(",\n");
                    }
                    for (k, line) in one.lines().enumerate() {
                        if k > 0 {
                            text.push('\n');
                        }
                        text.push_str("    ");
                        text.push_str(line);
                    }
                    if let Err(e) = out.write_all(text.as_bytes()) {
                        return Ok(Err(e));
                    }
                }
                let tail = format!(
                    "\n  ],\n  \"model\": {},\n  \"road\": {},\n  \"suspopt\": {}\n}}\n",
                    json(&serde_json::json!(car.model.family().name()))?,
                    json(&serde_json::json!(describe(&road)))?,
                    json(&serde_json::json!(env!("CARGO_PKG_VERSION")))?
                );
                Ok(out.write_all(tail.as_bytes()))
            };
            let result = body()?;
            out.finish(result)
        }
    }
}
