//! The time responses of a chosen design against W: on the study road (the paper's
//! Figs. 9–14, wheel quantities summed as Σ_i |·|) and on the paper's two bump roads
//! (Figs. 16, 18), with their exact peak seat accelerations.

use ride::{Design, Road, SimOptions, Vehicle};

use crate::error::{Error, Result};
use crate::roads::describe;
use crate::studydir::series::{QUANTITIES, STUDY_ROAD};
use crate::studydir::summary::{BumpPeak, BumpRoads};
use crate::studydir::{Series, StudyDir};

fn history(
    vehicle: &Vehicle,
    d: &Design,
    road: &Road,
    sample: f64,
    duration: f64,
) -> Result<(ride::History, f64)> {
    let what = |e| Error::model(format!("responses on {}", describe(road)), e);
    let sim = ride::simulator(vehicle, d, SimOptions::default()).map_err(what)?;
    let input = road.input(vehicle);
    let h = sim.history(&input, sample, duration).map_err(what)?;
    let sa = sim.peaks(&input).map_err(what)?.peaks[0].value;
    Ok((h, sa))
}

/// Writes `responses/study-road.csv` and the two bump-road files for the design `point`
/// (named `label`) and W; returns the bump roads' peak seat accelerations.
pub fn write(
    dir: &StudyDir,
    vehicle: &Vehicle,
    road: &Road,
    label: &str,
    point: &Design,
) -> Result<BumpRoads> {
    let designs = [(label, *point), ("W", Design::W)];
    let sums = |o: &[f64]| -> [f64; 6] {
        let s = |from: usize| o[from..from + 4].iter().map(|v| v.abs()).sum::<f64>();
        [o[0], o[1], o[2], s(3), s(7), s(11)]
    };
    let mut series = Series { time: Vec::new(), columns: Vec::new() };
    for (name, d) in &designs {
        let (h, _) = history(vehicle, d, road, 0.001, 3.0)?;
        let rows: Vec<[f64; 6]> = h.outputs.iter().map(|o| sums(o)).collect();
        for (q, quantity) in QUANTITIES.iter().enumerate() {
            series
                .columns
                .push((format!("{name}_{quantity}"), rows.iter().map(|r| r[q]).collect()));
        }
        series.time = h.time;
    }
    series.write(
        &dir.response(STUDY_ROAD),
        &format!(
            "suspopt {}: {label} and W on the study road ({}); wheel quantities are Σ_i |·| over the four wheels",
            env!("CARGO_PKG_VERSION"),
            describe(road)
        ),
    )?;
    let mut peaks = Vec::new();
    for (name, road, sample, duration) in [
        ("bumps-low", Road::paper_bumps_low(), 0.001, 4.0),
        ("bumps-high", Road::paper_bumps_high(), 0.0002, 1.5),
    ] {
        let mut s = Series { time: Vec::new(), columns: Vec::new() };
        let mut sa = Vec::new();
        for (who, d) in &designs {
            let (h, peak) = history(vehicle, d, &road, sample, duration)?;
            if s.columns.is_empty() {
                s.columns.push(("r1".into(), h.road.iter().map(|r| r[0]).collect()));
            }
            s.columns.push((format!("{who}_SA"), h.outputs.iter().map(|o| o[0]).collect()));
            s.time = h.time;
            sa.push(peak);
        }
        s.write(
            &dir.response(name),
            &format!(
                "suspopt {}: seat acceleration of {label} and W on {}",
                env!("CARGO_PKG_VERSION"),
                describe(&road)
            ),
        )?;
        peaks.push(BumpPeak {
            point_sa: sa[0],
            w_sa: sa[1],
            improvement_percent: 100.0 * (sa[1] - sa[0]) / sa[1],
        });
    }
    Ok(BumpRoads { low: peaks[0], high: peaks[1] })
}
