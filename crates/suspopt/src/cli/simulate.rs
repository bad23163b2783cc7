//! `suspopt simulate`: the time history of one design on one road as CSV, with the
//! Wk-weighted seat acceleration if asked (`--comfort`).

use std::fmt::Write as _;

use ride::{Design, FullCarHistory, FullCarSimulator, Road, SimOptions, Vehicle, DESIGN_VARIABLES};

use crate::cli::args::SimulateArgs;
use crate::cli::inputs::{load_config, road, single_design};
use crate::error::{Error, Result};
use crate::output::{shown, write_atomic};
use crate::roads::{describe, describe_time};
use crate::studydir::series::time_decimals;

/// Runs the command.
pub fn run(a: &SimulateArgs) -> Result<()> {
    let config = load_config(&a.config)?;
    let any = road(&a.road, &config)?;
    let Some(road) = any.time().cloned() else {
        return Err(Error::input(format!(
            "--road: {} has a spectrum, not one time history: write a realisation with suspopt road --out road.csv and simulate on road.csv",
            describe(&any)
        )));
    };
    let (name, design) = single_design(&a.design)?;
    if !(a.sample.is_finite() && a.sample > 0.0) {
        return Err(Error::input(format!("--sample {}: expected a step > 0 s", shown(a.sample))));
    }
    if let Some(d) = a.duration {
        if !(d.is_finite() && d > 0.0) {
            return Err(Error::input(format!(
                "--duration {}: expected a duration > 0 s",
                shown(d)
            )));
        }
    }
    let text = history_csv(&config.vehicle, &design, &road, a.sample, a.duration, a.comfort)?;
    write_atomic(&a.out, text.as_bytes())?;
    eprintln!("wrote {} ({name} on {})", a.out.display(), describe_time(&road));
    Ok(())
}

/// The CSV time history: time, coordinates, road per wheel, SA PA RA and per-wheel TF TV SD.
fn history_csv(
    vehicle: &Vehicle,
    design: &Design,
    road: &Road,
    sample: f64,
    duration: Option<f64>,
    comfort: bool,
) -> Result<String> {
    let model = |e| Error::user_design(format!("simulating on {}", describe_time(road)), e);
    let sim = ride::simulator(vehicle, design, SimOptions::default())?;
    let input = road.input(vehicle);
    let (duration, given) = match duration {
        Some(d) => (d, format!("--duration {}", shown(d))),
        None => {
            let d = (sim.peaks(&input).map_err(model)?.decay_time + 1.0).ceil();
            (d, format!("the default duration of {} s", shown(d)))
        }
    };
    // Too many rows is the user's choice of --sample and --duration, not a model failure.
    FullCarSimulator::samples(sample, duration)
        .map_err(|e| Error::input(format!("--sample {} with {given}: {e}", shown(sample))))?;
    let h = sim.history(&input, sample, duration).map_err(model)?;
    let weighted = if comfort {
        Some(ride::comfort::weighted_seat_of(&sim, &input, sample, duration).map_err(model)?)
    } else {
        None
    };
    let mut out = String::new();
    let variables: Vec<String> =
        DESIGN_VARIABLES.iter().zip(design.to_array()).map(|(n, v)| format!("{n} = {v}")).collect();
    let _ = writeln!(
        out,
        "# suspopt {} simulate: design {}; road {}; sample {sample} s",
        env!("CARGO_PKG_VERSION"),
        variables.join(", "),
        describe_time(road),
    );
    let mut header = FullCarHistory::columns();
    if weighted.is_some() {
        header.push("SA_Wk".into());
    }
    out.push_str(&header.join(","));
    out.push('\n');
    let decimals = time_decimals(sample);
    for k in 0..h.time.len() {
        let values = h.row(k);
        let mut row = vec![format!("{:.decimals$}", values[0])];
        row.extend(values[1..].iter().map(|v| format!("{v:e}")));
        if let Some(w) = &weighted {
            row.push(format!("{:e}", w[k]));
        }
        out.push_str(&row.join(","));
        out.push('\n');
    }
    Ok(out)
}
