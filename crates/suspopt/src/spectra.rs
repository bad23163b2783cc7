//! Frequency-domain views of one design: the frequency response of every ride output to
//! every wheel, the output PSDs on a random road (weighted where SPEC §7 weights them), and
//! the seat's heave transmissibility. Used by `suspopt frf` and by the study's spectra.

use std::f64::consts::PI;

use ride::model::{Family, Model, Signal};
use ride::spectral::{RandomRoad, Weighting};

use crate::error::{Error, Result};

/// Most frequencies of one grid.
pub const MAX_POINTS: usize = 100_000;

/// `points` frequencies from `f_min` to `f_max` (Hz), evenly spaced in log f.
pub fn log_grid(f_min: f64, f_max: f64, points: usize) -> Result<Vec<f64>> {
    if !(f_min.is_finite() && f_min > 0.0 && f_max.is_finite() && f_max > f_min) {
        return Err(Error::input(format!(
            "frequency range {f_min}–{f_max} Hz: expected 0 < FMIN < FMAX"
        )));
    }
    if !(2..=MAX_POINTS).contains(&points) {
        return Err(Error::input(format!(
            "--points {points}: expected 2 to {MAX_POINTS} frequencies"
        )));
    }
    let h = (f_max / f_min).ln() / (points - 1) as f64;
    Ok((0..points)
        .map(|k| if k + 1 == points { f_max } else { f_min * (k as f64 * h).exp() })
        .collect())
}

/// The ISO 2631-1 weighting of an output, where its metrics are weighted (the seat's and
/// the body's heave acceleration Wk, pitch and roll We).
pub fn weighting_of(s: Signal) -> Option<Weighting> {
    match s {
        Signal::SeatAcc | Signal::BodyAcc => Some(Weighting::Wk),
        Signal::PitchAcc | Signal::RollAcc => Some(Weighting::We),
        _ => None,
    }
}

/// The columns of `suspopt frf` for a family: `f_hz`, then per output and wheel its
/// magnitude and phase (`SA_r1_mag`, `SA_r1_phase_deg`, …), and on a random road the road's
/// temporal PSD, every output's PSD and the weighted PSD of the weighted outputs.
pub fn frf_columns(family: Family, random: bool) -> Vec<String> {
    let mut c = vec!["f_hz".to_string()];
    for o in family.outputs() {
        for w in 1..=family.wheels() {
            c.push(format!("{}_r{w}_mag", o.code()));
            c.push(format!("{}_r{w}_phase_deg", o.code()));
        }
    }
    if random {
        c.push("road_psd".into());
        for o in family.outputs() {
            c.push(format!("{}_psd", o.code()));
        }
        for o in family.outputs() {
            if weighting_of(*o).is_some() {
                c.push(format!("{}_wpsd", o.code()));
            }
        }
    }
    c
}

/// The rows of [`frf_columns`] for a model on a grid (Hz), on `road` if given.
pub fn frf_table(model: &Model, road: Option<&RandomRoad>, grid: &[f64]) -> Result<Vec<Vec<f64>>> {
    let t = model.frequency_response(grid, road)?;
    let outputs = model.family().outputs();
    Ok(grid
        .iter()
        .enumerate()
        .map(|(k, &f)| {
            let mut row = vec![f];
            for o in 0..outputs.len() {
                for w in 0..model.family().wheels() {
                    let z = t.at(k, o, w);
                    row.push(z.norm());
                    row.push(z.arg().to_degrees());
                }
            }
            if let Some(r) = road {
                row.push(r.temporal_psd(f));
                row.extend((0..outputs.len()).map(|o| t.psd(k, o).unwrap_or(f64::NAN)));
                for (o, s) in outputs.iter().enumerate() {
                    if let Some(wt) = weighting_of(*s) {
                        row.push(t.psd(k, o).unwrap_or(f64::NAN) * wt.power(f));
                    }
                }
            }
            row
        })
        .collect())
}

/// The heave transmissibility of a model's comfort output ([`Family::comfort_signal`]) — its
/// acceleration over the road's, all wheels driven together, `|Σ_w H_w| / ω²` — and its
/// Wk-weighted PSD on `road`, on a grid (Hz).
pub fn comfort_spectra(
    model: &Model,
    road: &RandomRoad,
    grid: &[f64],
) -> Result<(Vec<f64>, Vec<f64>)> {
    let t = model.frequency_response(grid, Some(road))?;
    let family = model.family();
    let o = family
        .outputs()
        .iter()
        .position(|s| *s == family.comfort_signal())
        .expect("every family has its comfort output");
    Ok(grid
        .iter()
        .enumerate()
        .map(|(k, &f)| {
            let omega = 2.0 * PI * f;
            let h: num_complex::Complex64 = (0..family.wheels()).map(|w| t.at(k, o, w)).sum();
            (h.norm() / (omega * omega), t.psd(k, o).unwrap_or(f64::NAN) * Weighting::Wk.power(f))
        })
        .unzip())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_is_logarithmic_and_ends_exactly() {
        let g = log_grid(0.1, 100.0, 4).unwrap();
        assert_eq!(g[0], 0.1);
        assert_eq!(g[3], 100.0);
        assert!((g[1] - 1.0).abs() < 1e-12 && (g[2] - 10.0).abs() < 1e-12);
        assert!(log_grid(1.0, 1.0, 10).is_err());
        assert!(log_grid(0.0, 1.0, 10).is_err());
        assert!(log_grid(0.1, 1.0, 1).is_err());
    }

    #[test]
    fn the_seat_and_the_body_move_with_the_road_at_low_frequency() {
        // Far below the body modes the car follows the road: transmissibility → 1.
        let road = RandomRoad::class(ride::spectral::RoadClass::C, 20.0);
        for f in Family::ALL {
            let (t, _) = comfort_spectra(&Model::new(f), &road, &[0.01]).unwrap();
            assert!((t[0] - 1.0).abs() < 1e-3, "{f}: {}", t[0]);
        }
    }

    #[test]
    fn frf_rows_have_their_columns() {
        let road = RandomRoad::class(ride::spectral::RoadClass::C, 20.0);
        for f in Family::ALL {
            let m = Model::new(f);
            let rows = frf_table(&m, Some(&road), &[1.0, 2.0]).unwrap();
            assert_eq!(rows[0].len(), frf_columns(f, true).len());
            let rows = frf_table(&m, None, &[1.0]).unwrap();
            assert_eq!(rows[0].len(), frf_columns(f, false).len());
        }
    }
}
