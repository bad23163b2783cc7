//! The time responses of a chosen design against W: on the study road (the paper's
//! Figs. 9–14, wheel quantities summed as Σ_i |·|) and on the paper's two bump roads
//! (Figs. 16, 18), with their exact peak seat accelerations and time-domain comfort
//! (ISO 2631-1 VDV, MTVV: shocks are what they are for). The files' names and columns are
//! [`crate::studydir::responses`]'s.

use ride::model::{Model, ModelHistory, PeakMetric, Signal};
use ride::{Metric, Road, SimOptions};

use crate::config::Car;

use crate::error::{Error, Result};
use crate::roads::describe_time as describe;
use crate::studydir::responses::{bump_columns, study_road_columns, BUMP_ROADS, STUDY_ROAD};
use crate::studydir::summary::{BumpPeak, BumpRoads};
use crate::studydir::{Series, StudyDir};
/// A model's history on a road and its peak seat acceleration.
fn history(m: &Model, road: &Road, sample: f64, duration: f64) -> Result<(ModelHistory, f64)> {
    let what = |e| Error::model(format!("responses on {}", describe(road)), e);
    let h = m.history(road, sample, duration).map_err(what)?;
    let sa = m
        .peaks(road, SimOptions::default())
        .map_err(what)?
        .metric(PeakMetric::SeatAcceleration)
        .unwrap_or(f64::NAN);
    Ok((h, sa))
}

/// Writes `responses/study-road.csv` and the two bump-road files for the design `point`
/// (named `label`) and W; returns the bump roads' peak seat accelerations.
pub fn write(
    dir: &StudyDir,
    car: &Car,
    road: &Road,
    label: &str,
    point: &[f64],
) -> Result<BumpRoads> {
    let what = |e| Error::model(format!("{label} on the responses' roads"), e);
    let designs = [car.with(point).map_err(what)?, car.with(&car.reference()).map_err(what)?];
    let mut series = Series { time: Vec::new(), columns: Vec::new() };
    let mut names = study_road_columns(label).into_iter();
    for d in &designs {
        let (h, _) = history(d, road, 0.001, 3.0)?;
        for (m, name) in Metric::ALL.into_iter().zip(names.by_ref()) {
            let values =
                (0..h.len()).map(|k| h.quantity(k, m.into()).unwrap_or(f64::NAN)).collect();
            series.columns.push((name, values));
        }
        series.time = (0..h.len()).map(|k| h.time(k)).collect();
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
            let c = d
                .comfort(&road, sample)
                .map_err(|e| Error::model(format!("comfort on {}", describe(&road)), e))?;
            comfort.push(c.values.to_array());
            let (h, peak) = history(d, &road, sample, duration)?;
            if s.columns.is_empty() {
                // The front right wheel's road input: column r1, after time and the
                // coordinates.
                let r1 = 1 + d.family().dof();
                s.columns.push((input.clone(), (0..h.len()).map(|k| h.row(k)[r1]).collect()));
            }
            let seat =
                (0..h.len()).map(|k| h.output(k, Signal::SeatAcc).unwrap_or(f64::NAN)).collect();
            s.columns.push((seat_column.clone(), seat));
            s.time = (0..h.len()).map(|k| h.time(k)).collect();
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
