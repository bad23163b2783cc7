//! Time-domain comfort of one run (ISO 2631-1 §6, SPEC §7): the Wk-weighted seat
//! acceleration `a_w(t)`, exact at the samples ([`crate::sim::weighted`]), and its RMS
//! `aw_SA`, vibration dose value `VDV_SA = (∫a_w⁴ dt)^¼`, maximum transient vibration value
//! `MTVV_SA` (the largest 1 s running RMS) and crest factor `CF_SA = max|a_w| / aw_SA`.
//!
//! The integrals are trapezoidal sums over the samples (the samples themselves are exact);
//! the peak is the largest sampled |a_w|. At the default 1 ms sample the Wk-weighted
//! signal, whose content lies below about 20 Hz, loses less than 0.2 % to either.
//!
//! # The run
//! From t = 0 (the car at rest on the road's initial level) until [`COMFORT_TAIL`] after the
//! road's last event at any wheel, so that a shock's decay counts in VDV and MTVV.

use crate::error::{positive, RideError};
use crate::models::{FullCar, FullCarSimulator};
use crate::outputs::RideOutput;
use crate::road::{Road, RoadInput};
use crate::sim::SimOptions;
use crate::vehicle::{Design, Vehicle};
use crate::weighting::Weighting;

/// Time the run goes on after the road's last event, s.
pub const COMFORT_TAIL: f64 = 3.0;

/// Integration time of the running RMS of MTVV, s (ISO 2631-1 §6.3.1).
pub const MTVV_WINDOW: f64 = 1.0;

/// The codes of [`TimeComfort`]'s values, in order.
pub const COMFORT_CODES: [&str; 4] = ["aw_SA", "VDV_SA", "MTVV_SA", "CF_SA"];

/// The units of [`TimeComfort`]'s values, in order.
pub const COMFORT_UNITS: [&str; 4] = ["m/s²", "m/s^1.75", "m/s²", "1"];

/// Time-domain comfort values of one weighted signal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeComfort {
    /// RMS over the run, m/s².
    pub aw: f64,
    /// Vibration dose value, m/s^1.75.
    pub vdv: f64,
    /// Largest running RMS over [`MTVV_WINDOW`], m/s².
    pub mtvv: f64,
    /// Peak over RMS.
    pub crest: f64,
}

impl TimeComfort {
    /// The values in the order of [`COMFORT_CODES`].
    pub fn to_array(self) -> [f64; 4] {
        [self.aw, self.vdv, self.mtvv, self.crest]
    }

    /// The comfort values of samples `a` taken every `step` seconds (at least two).
    ///
    /// ```
    /// // A sinusoid of amplitude 1 over whole periods: RMS 1/√2, crest factor √2.
    /// let step = 1e-3;
    /// let a: Vec<f64> = (0..=4000).map(|k| (2.0 * std::f64::consts::PI * k as f64 * step).sin()).collect();
    /// let c = ride::comfort::TimeComfort::of_samples(&a, step).unwrap();
    /// assert!((c.aw - 0.5f64.sqrt()).abs() < 1e-9);
    /// assert!((c.crest - 2f64.sqrt()).abs() < 1e-3);
    /// ```
    pub fn of_samples(a: &[f64], step: f64) -> Result<Self, RideError> {
        positive("sample step", step)?;
        if a.len() < 2 {
            return Err(RideError::InvalidRoad(format!(
                "a comfort run needs at least 2 samples, found {}",
                a.len()
            )));
        }
        let duration = step * (a.len() - 1) as f64;
        // Cumulative trapezoidal integrals of a² and a⁴.
        let mut squares = Vec::with_capacity(a.len());
        let (mut s2, mut s4) = (0.0, 0.0);
        squares.push(0.0);
        for w in a.windows(2) {
            s2 += 0.5 * step * (w[0] * w[0] + w[1] * w[1]);
            s4 += 0.5 * step * (w[0].powi(4) + w[1].powi(4));
            squares.push(s2);
        }
        let aw = (s2 / duration).sqrt();
        let window = ((MTVV_WINDOW / step).round() as usize).clamp(1, a.len() - 1);
        let span = window as f64 * step;
        let mtvv = (window..a.len())
            .map(|k| ((squares[k] - squares[k - window]) / span).max(0.0).sqrt())
            .fold(0.0, f64::max);
        let peak = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        Ok(Self { aw, vdv: s4.powf(0.25), mtvv, crest: if aw > 0.0 { peak / aw } else { 0.0 } })
    }
}

/// The Wk-weighted seat acceleration of a prepared full-car simulation on a road input,
/// sampled every `sample` seconds from 0 to `t_end` (the filter appended to the state).
pub fn weighted_seat_of(
    sim: &FullCarSimulator,
    input: &RoadInput,
    sample: f64,
    t_end: f64,
) -> Result<Vec<f64>, RideError> {
    let mut out = Vec::new();
    sim.weighted_run(
        input,
        RideOutput::SeatAcc.index(),
        &Weighting::Wk.state_space(),
        sample,
        t_end,
        |s| out.push(s.weighted),
    )?;
    Ok(out)
}

/// The Wk-weighted seat acceleration of a car on a road, sampled every `sample` seconds
/// from 0 to `t_end`.
pub fn weighted_seat(
    vehicle: &Vehicle,
    design: &Design,
    road: &Road,
    sample: f64,
    t_end: f64,
) -> Result<Vec<f64>, RideError> {
    let sim = FullCar::new(vehicle, design)?.simulator(SimOptions::default())?;
    weighted_seat_of(&sim, &road.input(vehicle), sample, t_end)
}

/// The duration of a comfort run on `road`: its last event plus [`COMFORT_TAIL`], s.
pub fn run_duration(vehicle: &Vehicle, road: &Road) -> f64 {
    road.input(vehicle).last_event() + COMFORT_TAIL
}

/// `aw_SA`, `VDV_SA`, `MTVV_SA`, `CF_SA` of a design on a road ([`run_duration`]).
pub fn seat_comfort(
    vehicle: &Vehicle,
    design: &Design,
    road: &Road,
    sample: f64,
) -> Result<TimeComfort, RideError> {
    let sim = FullCar::new(vehicle, design)?.simulator(SimOptions::default())?;
    let input = road.input(vehicle);
    let a = weighted_seat_of(&sim, &input, sample, input.last_event() + COMFORT_TAIL)?;
    TimeComfort::of_samples(&a, sample)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_signal_has_known_values() {
        let a = vec![2.0; 3001];
        let c = TimeComfort::of_samples(&a, 1e-3).unwrap();
        assert!((c.aw - 2.0).abs() < 1e-12);
        assert!((c.mtvv - 2.0).abs() < 1e-12);
        assert!((c.crest - 1.0).abs() < 1e-12);
        // ∫ 16 dt over 3 s = 48.
        assert!((c.vdv - 48f64.powf(0.25)).abs() < 1e-12);
    }

    #[test]
    fn mtvv_finds_the_loudest_second() {
        // 1 s of amplitude 3 inside 10 s of amplitude 1 (constant levels).
        let step = 1e-3;
        let a: Vec<f64> =
            (0..=10_000).map(|k| if (4000..=5000).contains(&k) { 3.0 } else { 1.0 }).collect();
        let c = TimeComfort::of_samples(&a, step).unwrap();
        assert!((c.mtvv - 3.0).abs() < 1e-9, "{}", c.mtvv);
        assert!((c.aw - (1.8f64).sqrt()).abs() < 2e-3, "{}", c.aw);
    }

    #[test]
    fn too_short_runs_are_refused() {
        assert!(TimeComfort::of_samples(&[1.0], 1e-3).is_err());
        assert!(TimeComfort::of_samples(&[1.0, 2.0], 0.0).is_err());
    }
}
