//! `suspopt modes`: natural frequencies, damping ratios and mode labels of one design.

use std::fmt::Write as _;

use crate::cli::args::{Format, ModesArgs};
use crate::cli::emit;
use crate::cli::inputs::{load_config, single_design};
use crate::error::{Error, Result};
use crate::output::text_table;

/// Runs the command.
pub fn run(a: &ModesArgs) -> Result<()> {
    let config = load_config(&a.config)?;
    let (name, car, design) = single_design(&a.design, &config)?;
    let m = car
        .with(&design)
        .and_then(|m| m.modes())
        .map_err(|e| Error::user_design(format!("modes of {name}"), e))?;
    match a.format {
        Format::Table => {
            let header: Vec<String> = ["mode", "natural [Hz]", "damped [Hz]", "damping ratio"]
                .iter()
                .map(|s| s.to_string())
                .collect();
            let rows: Vec<Vec<String>> = m
                .iter()
                .map(|x| {
                    vec![
                        x.label.clone(),
                        format!("{:.3}", x.natural_frequency),
                        format!("{:.3}", x.damped_frequency),
                        format!("{:.3}", x.damping_ratio),
                    ]
                })
                .collect();
            emit(&format!(
                "modes of {name} (model {})\n{}",
                car.model.family(),
                text_table(&header, &rows)
            ))
        }
        Format::Csv => {
            let mut out = String::from("mode,natural_hz,damped_hz,damping_ratio\n");
            for x in &m {
                let _ = writeln!(
                    out,
                    "{},{},{},{}",
                    x.label, x.natural_frequency, x.damped_frequency, x.damping_ratio
                );
            }
            emit(&out)
        }
        Format::Json => emit(
            &(serde_json::to_string_pretty(&m).map_err(|e| Error::Failed(e.to_string()))? + "\n"),
        ),
    }
}
