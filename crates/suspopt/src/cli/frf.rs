//! `suspopt frf`: the frequency response of every ride output to a unit input at each
//! wheel on a log grid, and on a random road each output's PSD (weighted where SPEC §7
//! weights it). Columns: [`crate::spectra::frf_columns`].

use std::fmt::Write as _;

use crate::cli::args::FrfArgs;
use crate::cli::inputs::{load_config, out_file, road, road_overrides, single_design};
use crate::error::Result;
use crate::output::{exact, note, write_atomic};
use crate::roads::describe;
use crate::spectra::{frf_columns, frf_table, log_grid};

/// Runs the command.
pub fn run(a: &FrfArgs) -> Result<()> {
    let config = load_config(&a.config)?;
    out_file(&a.out)?;
    let (name, car, design) = single_design(&a.design, &config)?;
    let model = car.with(&design)?;
    let random = if road_overrides(&a.road).names_a_road() || config.road().random().is_some() {
        let r = road(&a.road, &config)?;
        r.random().copied().map(|rr| (rr, describe(&r)))
    } else {
        // The configuration's road of a given shape is not used, but one the model cannot
        // drive (two tracks under a one-track model) is still refused.
        if let ride::AnyRoad::Time(r) = config.road() {
            config.model.road_input(r).map_err(|e| {
                let at = config
                    .road
                    .file
                    .as_ref()
                    .map_or(String::new(), |f| format!("road.file = {}: ", f.display()));
                crate::error::Error::input(format!("{at}road {}: {e}", describe(config.road())))
            })?;
        }
        None
    };
    let grid = log_grid(a.fmin, a.fmax, a.points)?;
    if let Some((r, _)) = &random {
        crate::scenarios::check_road(&model, &ride::AnyRoad::Random(*r))?;
    }
    let rows = frf_table(&model, random.as_ref().map(|r| &r.0), &grid)?;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# suspopt {} frf: model {}, design {name} ({}); {}; magnitude per unit input at one wheel (m, or rad, or N per m of road), phase in degrees; PSDs one-sided per Hz",
        env!("CARGO_PKG_VERSION"),
        model.family(),
        car.describe(&design),
        random.as_ref().map_or("no road PSD (give --road iso8608:…)".to_string(), |r| format!("road {}", r.1)),
    );
    out.push_str(&frf_columns(model.family(), random.is_some()).join(","));
    out.push('\n');
    for row in rows {
        out.push_str(&row.iter().map(|v| exact(*v)).collect::<Vec<_>>().join(","));
        out.push('\n');
    }
    write_atomic(&a.out, out.as_bytes())?;
    note(&format!("wrote {} ({} frequencies, {name})", a.out.display(), grid.len()))
}
