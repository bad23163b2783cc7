//! The time responses of a chosen design against W: on the study road (the paper's
//! Figs. 9–14, wheel quantities summed as Σ_i |·|) and on the paper's two bump roads
//! (Figs. 16, 18), with their exact peak seat accelerations and time-domain comfort
//! (ISO 2631-1 VDV, MTVV: shocks are what they are for). The files' names and columns are
//! [`crate::studydir::responses`]'s.

use ride::{Design, FullCarHistory, Metric, RideOutput, Road, SimOptions, Vehicle};

use crate::error::{Error, Result};
use crate::roads::describe_time as describe;
use crate::studydir::responses::{bump_columns, study_road_columns, BUMP_ROADS, STUDY_ROAD};
use crate::studydir::summary::{BumpPeak, BumpRoads};
use crate::studydir::{Series, StudyDir};

fn history(
    vehicle: &Vehicle,
    d: &Design,
    road: &Road,
    sample: f64,
    duration: f64,
) -> Result<(FullCarHistory, f64)> {
    let what = |e| Error::model(format!("responses on {}", describe(road)), e);
    let sim = ride::simulator(vehicle, d, SimOptions::default()).map_err(what)?;
    let input = road.input(vehicle);
    let h = sim.history(&input, sample, duration).map_err(what)?;
    let sa = sim.peaks(&input).map_err(what)?.peaks[RideOutput::SeatAcc.index()].value;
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
    let designs = [*point, Design::W];
    let mut series = Series { time: Vec::new(), columns: Vec::new() };
    let mut names = study_road_columns(label).into_iter();
    for d in &designs {
        let (h, _) = history(vehicle, d, road, 0.001, 3.0)?;
        for (m, name) in Metric::ALL.into_iter().zip(names.by_ref()) {
            let values = (0..h.time.len()).map(|k| h.quantity(k, m)).collect();
            series.columns.push((name, values));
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
    let [input, point_sa, w_sa] = bump_columns(label);
    for (name, road, sample, duration) in [
        (BUMP_ROADS[0], Road::paper_bumps_low(), 0.001, 4.0),
        (BUMP_ROADS[1], Road::paper_bumps_high(), 0.0002, 1.5),
    ] {
        let mut s = Series { time: Vec::new(), columns: Vec::new() };
        let mut sa = Vec::new();
        let mut comfort = Vec::new();
        for (d, seat_column) in designs.iter().zip([&point_sa, &w_sa]) {
            let c = ride::comfort::seat_comfort(vehicle, d, &road, sample)
                .map_err(|e| Error::model(format!("comfort on {}", describe(&road)), e))?;
            comfort.push(c.to_array());
            let (h, peak) = history(vehicle, d, &road, sample, duration)?;
            if s.columns.is_empty() {
                let front_right = ride::Wheel::FrontRight.index();
                s.columns.push((input.clone(), h.road.iter().map(|r| r[front_right]).collect()));
            }
            let seat = (0..h.time.len()).map(|k| h.ride(k, RideOutput::SeatAcc)).collect();
            s.columns.push((seat_column.clone(), seat));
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
            point_comfort: Some(comfort[0]),
            w_comfort: Some(comfort[1]),
        });
    }
    Ok(BumpRoads { low: peaks[0], high: peaks[1] })
}
