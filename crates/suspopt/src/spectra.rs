//! Frequency-domain views of one design: the frequency response of every ride output to
//! every wheel, the output PSDs on a random road (weighted where SPEC §7 weights them), and
//! the seat's heave transmissibility. Used by `suspopt frf` and by the study's spectra.

use std::f64::consts::PI;

use ride::models::FullCar;
use ride::spectral::stochastic::PreparedRoad;
use ride::spectral::{iso_weighting, RandomRoad, Weighting};
use ride::{Design, RideOutput, Vehicle, Wheel};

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

/// The columns of [`frf_table`]: `f_hz`, then per output and wheel `<out>_r<w>_mag` and
/// `<out>_r<w>_phase_deg`, then, on a random road, `road_psd` and per output `<out>_psd` and
/// for SA PA RA `<out>_wpsd` (weighted).
pub fn frf_columns(random: bool) -> Vec<String> {
    let mut c = vec!["f_hz".to_string()];
    for o in RideOutput::ALL {
        for w in Wheel::ALL {
            c.push(format!("{}_r{}_mag", o.code(), w.number()));
            c.push(format!("{}_r{}_phase_deg", o.code(), w.number()));
        }
    }
    if random {
        c.push("road_psd".into());
        for o in RideOutput::ALL {
            c.push(format!("{}_psd", o.code()));
        }
        for o in RideOutput::ALL {
            if iso_weighting(o).is_some() {
                c.push(format!("{}_wpsd", o.code()));
            }
        }
    }
    c
}

/// The rows of the frequency response table, one per frequency of `grid`.
pub fn frf_table(
    vehicle: &Vehicle,
    design: &Design,
    road: Option<&RandomRoad>,
    grid: &[f64],
) -> Result<Vec<Vec<f64>>> {
    let car = FullCar::new(vehicle, design)?;
    let frf = car.frequency_response()?;
    let prepared = road.map(|r| PreparedRoad::new(vehicle, r)).transpose()?;
    Ok(grid
        .iter()
        .map(|&f| {
            let h = frf.at(2.0 * PI * f);
            let mut row = vec![f];
            for o in RideOutput::ALL {
                for w in Wheel::ALL {
                    let z = h[o.index()][w.index()];
                    row.push(z.norm());
                    row.push(z.arg().to_degrees());
                }
            }
            if let (Some(p), Some(r)) = (&prepared, road) {
                row.push(r.temporal_psd(f));
                let g = p.response_psd(&frf, f);
                row.extend(g);
                for o in RideOutput::ALL {
                    if let Some(wt) = iso_weighting(o) {
                        row.push(g[o.index()] * wt.power(f));
                    }
                }
            }
            row
        })
        .collect())
}

/// Per frequency of `grid`, from one frequency response of the design: the seat's heave
/// transmissibility `|z̈p| / |z̈_road|` with all four wheels moving together
/// (`|Σ_w H_SA,w| / ω²`), and the Wk-weighted seat-acceleration PSD ((m/s²)²/Hz) on `road`.
pub fn seat_spectra(
    vehicle: &Vehicle,
    design: &Design,
    road: &RandomRoad,
    grid: &[f64],
) -> Result<(Vec<f64>, Vec<f64>)> {
    let frf = FullCar::new(vehicle, design)?.frequency_response()?;
    let p = PreparedRoad::new(vehicle, road)?;
    let seat = RideOutput::SeatAcc.index();
    Ok(grid
        .iter()
        .map(|&f| {
            let omega = 2.0 * PI * f;
            let h = frf.at(omega)[seat];
            let t = h.iter().sum::<num_complex::Complex64>().norm() / (omega * omega);
            (t, p.response_psd(&frf, f)[seat] * Weighting::Wk.power(f))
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
    fn the_seat_moves_with_the_road_at_low_frequency() {
        // Far below the body modes the car follows the road: transmissibility → 1.
        let road = RandomRoad::class(ride::spectral::RoadClass::C, 20.0);
        let (t, _) = seat_spectra(&Vehicle::default(), &Design::W, &road, &[0.01]).unwrap();
        assert!((t[0] - 1.0).abs() < 1e-3, "{}", t[0]);
    }

    #[test]
    fn frf_rows_have_their_columns() {
        let road = RandomRoad::class(ride::spectral::RoadClass::C, 20.0);
        let rows = frf_table(&Vehicle::default(), &Design::W, Some(&road), &[1.0, 2.0]).unwrap();
        assert_eq!(rows[0].len(), frf_columns(true).len());
        let rows = frf_table(&Vehicle::default(), &Design::W, None, &[1.0]).unwrap();
        assert_eq!(rows[0].len(), frf_columns(false).len());
    }
}
