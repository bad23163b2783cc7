//! The frequency-domain responses of a random-road study's chosen points and W: the seat's
//! heave transmissibility and the Wk-weighted seat-acceleration PSD on the study's first
//! random road (`responses/spectra.csv`), with each design's stochastic `aw_SA` and `av`
//! for the summary — so that the report draws them without model work. The file's name
//! and columns are [`crate::studydir::spectra`]'s.

use ride::spectral::{stochastic, RandomRoad};
use ride::{Design, Vehicle};

use crate::error::{Error, Result};
use crate::spectra::{log_grid, seat_spectra};
use crate::studydir::spectra::{design_columns, FREQUENCY, SPECTRA};
use crate::studydir::summary::RandomRoadResponses;
use crate::studydir::{Series, StudyDir};

/// Frequencies of the spectra: 0.1–100 Hz, 241 points (80 per decade).
pub fn grid() -> Vec<f64> {
    log_grid(0.1, 100.0, 241).expect("a valid grid")
}

/// Writes the spectra of `designs` (named; W is added last) on `road`.
pub fn write(
    dir: &StudyDir,
    vehicle: &Vehicle,
    road: &RandomRoad,
    road_name: &str,
    designs: &[(String, Design)],
) -> Result<RandomRoadResponses> {
    let mut all = designs.to_vec();
    all.push(("W".into(), Design::W));
    let f = grid();
    let mut series = Series { time: f.clone(), columns: Vec::new() };
    let (mut aw, mut av) = (Vec::new(), Vec::new());
    for (name, d) in &all {
        let model = |e| Error::model(format!("spectra of {name} on {road_name}"), e);
        let (t, wpsd) = seat_spectra(vehicle, d, road, &f)?;
        let [t_name, wpsd_name] = design_columns(name);
        series.columns.push((t_name, t));
        series.columns.push((wpsd_name, wpsd));
        let m = stochastic(vehicle, d, road).map_err(model)?.metrics;
        aw.push(m.aw_SA);
        av.push(m.av);
    }
    series.write_axis(
        &dir.response(SPECTRA),
        &format!(
            "suspopt {}: seat heave transmissibility |z̈p/z̈_road| (all wheels together) and Wk-weighted seat-acceleration PSD [(m/s²)²/Hz] on {road_name}",
            env!("CARGO_PKG_VERSION")
        ),
        FREQUENCY,
        None,
    )?;
    Ok(RandomRoadResponses {
        road: road_name.to_string(),
        designs: all.into_iter().map(|(n, _)| n).collect(),
        aw_sa: aw,
        av,
    })
}
