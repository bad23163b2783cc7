//! The frequency-domain responses of a random-road study's chosen points and W: the seat's
//! heave transmissibility and the Wk-weighted seat-acceleration PSD on the study's first
//! random road (`responses/spectra.csv`), with each design's stochastic `aw_SA` and `av`
//! for the summary — so that the report draws them without model work. The file's name
//! and columns are [`crate::studydir::spectra`]'s.

use ride::model::{Model, RmsMetric};
use ride::spectral::RandomRoad;

use crate::config::Car;
use crate::error::{Error, Result};
use crate::spectra::{comfort_spectra, log_grid};
use crate::studydir::spectra::{
    design_columns, lift_off_column, lift_off_speeds, FREQUENCY, LIFT_OFF, SPECTRA, SPEED,
};
use crate::studydir::summary::RandomRoadResponses;
use crate::studydir::{Series, StudyDir};

/// Frequencies of the spectra: 0.1–100 Hz, 241 points (80 per decade).
pub fn grid() -> Vec<f64> {
    log_grid(0.1, 100.0, 241).expect("a valid grid")
}

/// Writes the spectra of `designs` (named; W is added last) on `road`.
pub fn write(
    dir: &StudyDir,
    car: &Car,
    model: &Model,
    road: &RandomRoad,
    road_name: &str,
    designs: &[(String, Vec<f64>)],
) -> Result<RandomRoadResponses> {
    let mut all = designs.to_vec();
    all.push(("W".into(), car.reference()));
    let f = grid();
    let mut series = Series { time: f.clone(), columns: Vec::new() };
    let (mut aw, mut av) = (Vec::new(), Vec::new());
    for (name, d) in &all {
        let what = |e| Error::model(format!("spectra of {name} on {road_name}"), e);
        let m = car.variables.with(model, d).map_err(what)?;
        let (t, wpsd) = comfort_spectra(&m, road, &f)?;
        let [t_name, wpsd_name] = design_columns(name);
        series.columns.push((t_name, t));
        series.columns.push((wpsd_name, wpsd));
        let st = m.stochastic(road).map_err(what)?;
        let weighted =
            if m.family().has_seat() { RmsMetric::WeightedSeat } else { RmsMetric::WeightedBody };
        aw.push(st.metric(weighted).unwrap_or(f64::NAN));
        av.push(st.metric(RmsMetric::ComfortTotal).unwrap_or(f64::NAN));
    }
    series.write_axis(
        &dir.response(SPECTRA),
        &format!(
            "suspopt {}: {} heave transmissibility (all wheels together) and its Wk-weighted acceleration PSD [(m/s²)²/Hz] on {road_name}",
            env!("CARGO_PKG_VERSION"),
            if model.family().has_seat() { "seat" } else { "body" }
        ),
        FREQUENCY,
        None,
    )?;
    // P_LO against speed for the knee Z and W: how much margin the design keeps.
    let chosen: Vec<&(String, Vec<f64>)> =
        all.iter().filter(|(n, _)| n == "Z" || n == "W").collect();
    let speeds = lift_off_speeds();
    let mut lift = Series { time: speeds.clone(), columns: Vec::new() };
    for (name, d) in &chosen {
        let what = |e| Error::model(format!("lift-off of {name} on {road_name}"), e);
        let m = car.variables.with(model, d).map_err(what)?;
        let p = speeds
            .iter()
            .map(|&v| {
                let r = RandomRoad { speed: v, ..*road };
                m.stochastic(&r)
                    .map(|s| s.metric(RmsMetric::LiftOffProbability).unwrap_or(f64::NAN))
            })
            .collect::<std::result::Result<Vec<f64>, _>>()
            .map_err(what)?;
        lift.columns.push((lift_off_column(name), p));
    }
    lift.write_axis(
        &dir.response(LIFT_OFF),
        &format!(
            "suspopt {}: P_LO, the worst wheel's probability of lift-off, against speed on {road_name} at other speeds",
            env!("CARGO_PKG_VERSION")
        ),
        SPEED,
        Some(0),
    )?;
    Ok(RandomRoadResponses {
        road: road_name.to_string(),
        designs: all.iter().map(|(n, _)| n.clone()).collect(),
        aw_sa: aw,
        av,
        output: model.family().comfort_signal().code(),
        lift_off: chosen.iter().map(|(n, _)| n.clone()).collect(),
    })
}
