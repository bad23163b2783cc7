//! `suspopt simulate`: the time history of one design on one road as CSV, with the
//! Wk-weighted seat acceleration if asked (`--comfort`).

use std::fmt::Write as _;

use crate::cli::args::SimulateArgs;
use crate::cli::inputs::{load_config, out_file, road, single_design};
use crate::error::{Error, Result};
use crate::output::{note, write_atomic};
use crate::roads::{describe, describe_time};
use crate::simulate::{history, Names};
use crate::studydir::series::time_decimals;

/// Runs the command.
pub fn run(a: &SimulateArgs) -> Result<()> {
    let config = load_config(&a.config)?;
    out_file(&a.out)?;
    let any = road(&a.road, &config)?;
    let Some(road) = any.time().cloned() else {
        return Err(Error::input(format!(
            "--road: {} has a spectrum, not one time history: write a realisation with suspopt road --out road.csv and simulate on road.csv",
            describe(&any)
        )));
    };
    let (name, car, design) = single_design(&a.design, &config)?;
    let names = Names { sample: "--sample", duration: "--duration" };
    let model = car.with(&design)?;
    crate::scenarios::check_road(&model, &any)?;
    let table = history(&model, &road, a.sample, a.duration, a.comfort, names)?;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# suspopt {} simulate: model {}, design {}; road {}; sample {} s",
        env!("CARGO_PKG_VERSION"),
        model.family(),
        car.describe(&design),
        describe_time(&road),
        a.sample,
    );
    out.push_str(&table.columns.join(","));
    out.push('\n');
    let decimals = time_decimals(a.sample);
    for values in &table.rows {
        let mut row = vec![format!("{:.decimals$}", values[0])];
        row.extend(values[1..].iter().map(|v| format!("{v:e}")));
        out.push_str(&row.join(","));
        out.push('\n');
    }
    write_atomic(&a.out, out.as_bytes())?;
    note(&format!("wrote {} ({name} on {})", a.out.display(), describe_time(&road)))
}
