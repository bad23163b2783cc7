//! `responses/spectra.csv`: the seat's heave transmissibility and Wk-weighted seat PSD of a
//! random-road study's chosen points and W, on a frequency grid. The study writes it (with
//! each design's `aw_SA` and `av` in the summary's `random_road`); the report reads it.

use crate::error::Result;
use crate::studydir::{Series, StudyDir};

/// File stem of the spectra (`responses/spectra.csv`).
pub const SPECTRA: &str = "spectra";

/// Name of the spectra's first column: the frequency, Hz.
pub const FREQUENCY: &str = "f_hz";

/// A design's two columns: `<name>_T` (seat heave transmissibility |z̈p/z̈_road|, all wheels
/// together) and `<name>_wpsd` (Wk-weighted seat-acceleration PSD, (m/s²)²/Hz).
pub fn design_columns(name: &str) -> [String; 2] {
    [format!("{name}_T"), format!("{name}_wpsd")]
}

/// The columns after `f_hz`: each design's [`design_columns`], in order.
pub fn spectra_columns(names: &[String]) -> Vec<String> {
    names.iter().flat_map(|n| design_columns(n)).collect()
}

/// Reads `responses/spectra.csv` of `designs` (the summary's `random_road.designs`).
pub fn read(dir: &StudyDir, designs: &[String]) -> Result<Series> {
    let names = spectra_columns(designs);
    let columns: Vec<&str> = names.iter().map(String::as_str).collect();
    Series::read_axis(&dir.response(SPECTRA), FREQUENCY, &columns)
}

/// File stem of the lift-off probabilities against speed (`responses/lift_off.csv`).
pub const LIFT_OFF: &str = "lift_off";

/// Name of the lift-off file's first column: the speed, m/s.
pub const SPEED: &str = "speed_m_s";

/// The speeds of the lift-off file: 10 to 40 m/s in steps of 1.
pub fn lift_off_speeds() -> Vec<f64> {
    (10..=40).map(f64::from).collect()
}

/// A design's column of the lift-off file: `<name>_P_LO`.
pub fn lift_off_column(name: &str) -> String {
    format!("{name}_P_LO")
}

/// Reads `responses/lift_off.csv` of `designs` (the summary's `random_road.lift_off`).
pub fn read_lift_off(dir: &StudyDir, designs: &[String]) -> Result<Series> {
    let names: Vec<String> = designs.iter().map(|d| lift_off_column(d)).collect();
    let columns: Vec<&str> = names.iter().map(String::as_str).collect();
    Series::read_axis(&dir.response(LIFT_OFF), SPEED, &columns)
}
