//! A model's stochastic metrics on a random road (SPEC §7, §8) and the RMS values of its
//! outputs, from the variances of its layout's integrands: `rms = √σ²`; `aw_*` of the
//! weighted ones; the safety metrics the worst wheel's; `av` the comfort total of the seat's
//! (else the body's) weighted acceleration with the pitch and roll terms where the model has
//! them, `√(aw² + (0.40·aw_PA)² + (0.63·aw_RA)²)`; `P_LO`, `N_SD`, `P_D` from these and the
//! static tyre loads ([`super::holding`]).

use crate::model::{Family, RmsMetric, Signal, MAX_WHEELS};
use crate::outputs::{RideOutput, RIDE_OUTPUTS};
use crate::spectral::layouts::{Integrand, Layout, Weight};
use crate::spectral::metrics::{StochasticMetrics, AV_FACTORS};
use crate::spectral::quadrature::Integral;

/// One wheel's RMS values on a random road.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelRms {
    /// σ of the dynamic tyre force, N.
    pub tyre_force: f64,
    /// σ of the wheel's velocity, m/s.
    pub wheel_velocity: f64,
    /// σ of the strut deflection, m.
    pub deflection: f64,
    /// σ' of the strut deflection: the RMS of its velocity, m/s.
    pub deflection_velocity: f64,
}

/// A model's stochastic evaluation on a random road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelStochastic {
    family: Family,
    /// By [`RmsMetric`] (those the family lacks are never read).
    metrics: [f64; RmsMetric::ALL.len()],
    wheels: [WheelRms; MAX_WHEELS],
    /// σ' of the seat strut's deflection (the RMS of its velocity), m/s, where the model has
    /// a seat.
    pub seat_deflection_velocity: Option<f64>,
    /// The quadrature's stopping measure, `|K − G|` relative to each driving variance (the
    /// worst).
    pub relative_error: f64,
    /// Frequencies at which the response was evaluated.
    pub frequencies: usize,
}

impl ModelStochastic {
    /// From the band integrals of a layout's integrands: their variances, the quadrature's
    /// error measure and the frequencies it evaluated.
    pub(crate) fn from_integral<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        r: &Integral<K>,
    ) -> Self {
        let (value, relative_error, frequencies) = (&r.value, r.relative_error, r.evaluations);
        let f = Lay::FAMILY;
        let mut wheels = [WheelRms::default(); MAX_WHEELS];
        let mut seat_deflection_velocity = None;
        // By metric, in RmsMetric::ALL's order; those of no integrand stay 0 (the holding
        // metrics are set by `with_holding`, from the static loads).
        let mut by = [0.0; RmsMetric::ALL.len()];
        for (&Integrand { output, weight, rate }, &v) in Lay::INTEGRANDS.iter().zip(value) {
            // A variance that cancels (roll on identical tracks under a symmetric car) may
            // come out a rounding below zero: it is zero.
            let rms = v.max(0.0).sqrt();
            let set = |by: &mut [f64; RmsMetric::ALL.len()], m: RmsMetric| by[m as usize] = rms;
            match (Lay::OUTPUTS[output], weight, rate) {
                (Signal::SeatAcc, Weight::Wk, false) => set(&mut by, RmsMetric::WeightedSeat),
                (Signal::SeatAcc, Weight::Plain, false) => set(&mut by, RmsMetric::Seat),
                (Signal::PitchAcc, Weight::We, false) => set(&mut by, RmsMetric::WeightedPitch),
                (Signal::PitchAcc, Weight::Plain, false) => set(&mut by, RmsMetric::Pitch),
                (Signal::RollAcc, Weight::We, false) => set(&mut by, RmsMetric::WeightedRoll),
                (Signal::RollAcc, Weight::Plain, false) => set(&mut by, RmsMetric::Roll),
                (Signal::BodyAcc, Weight::Wk, false) => set(&mut by, RmsMetric::WeightedBody),
                (Signal::BodyAcc, Weight::Plain, false) => set(&mut by, RmsMetric::Body),
                (Signal::TyreForce(i), Weight::Plain, false) => wheels[i as usize].tyre_force = rms,
                (Signal::WheelVel(i), Weight::Plain, false) => {
                    wheels[i as usize].wheel_velocity = rms
                }
                (Signal::SuspDefl(i), Weight::Plain, false) => wheels[i as usize].deflection = rms,
                (Signal::SuspDefl(i), Weight::Plain, true) => {
                    wheels[i as usize].deflection_velocity = rms
                }
                (Signal::SeatDefl, Weight::Plain, true) => seat_deflection_velocity = Some(rms),
                (s, w, r) => unreachable!("no metric of {s:?} weighted {w:?}, rate {r}"),
            }
        }
        let worst =
            |of: fn(&WheelRms) -> f64| wheels[..f.wheels()].iter().map(of).fold(0.0, f64::max);
        by[RmsMetric::TyreForce as usize] = worst(|w| w.tyre_force);
        by[RmsMetric::WheelVelocity as usize] = worst(|w| w.wheel_velocity);
        by[RmsMetric::SuspensionDeflection as usize] = worst(|w| w.deflection);
        let aw = if f.has_seat() {
            by[RmsMetric::WeightedSeat as usize]
        } else {
            by[RmsMetric::WeightedBody as usize]
        };
        let (aw_pa, aw_ra) =
            (by[RmsMetric::WeightedPitch as usize], by[RmsMetric::WeightedRoll as usize]);
        let (fp, fr) = AV_FACTORS;
        by[RmsMetric::ComfortTotal as usize] =
            (aw * aw + (fp * aw_pa).powi(2) + (fr * aw_ra).powi(2)).sqrt();
        Self {
            family: f,
            metrics: by,
            wheels,
            seat_deflection_velocity,
            relative_error,
            frequencies,
        }
    }

    /// The family.
    pub fn family(&self) -> Family {
        self.family
    }

    /// Sets the value of a metric computed beside the variances.
    pub(crate) fn set(&mut self, m: RmsMetric, value: f64) {
        self.metrics[m as usize] = value;
    }

    /// The value of a metric, if the family has it.
    pub fn metric(&self, m: RmsMetric) -> Option<f64> {
        self.family.rms_metrics().contains(&m).then(|| self.metrics[m as usize])
    }

    /// The family's metrics with their values, in file order.
    pub fn metrics(&self) -> impl Iterator<Item = (RmsMetric, f64)> + '_ {
        self.family.rms_metrics().iter().map(|&m| (m, self.metrics[m as usize]))
    }

    /// SPEC §7's ten metrics and the RMS values of the fifteen ride outputs of
    /// [`crate::RideOutput::ALL`], for a `full-seat` model.
    pub fn paper(&self) -> Option<(StochasticMetrics, [f64; RIDE_OUTPUTS])> {
        if self.family != Family::FullSeat {
            return None;
        }
        // (SPEC §7's ten are the first ten of RmsMetric's, in order.)
        let m = |x: RmsMetric| self.metrics[x as usize];
        let mut ten = [0.0; 10];
        ten.copy_from_slice(&self.metrics[..10]);
        let metrics = StochasticMetrics::from_array(ten);
        let mut rms = [0.0; RIDE_OUTPUTS];
        for (r, o) in rms.iter_mut().zip(RideOutput::ALL) {
            *r = match o {
                RideOutput::SeatAcc => m(RmsMetric::Seat),
                RideOutput::PitchAcc => m(RmsMetric::Pitch),
                RideOutput::RollAcc => m(RmsMetric::Roll),
                RideOutput::TyreForce(w) => self.wheels[w.index()].tyre_force,
                RideOutput::WheelVel(w) => self.wheels[w.index()].wheel_velocity,
                RideOutput::SuspDefl(w) => self.wheels[w.index()].deflection,
            };
        }
        Some((metrics, rms))
    }

    /// Each wheel's RMS values, in the family's wheel order.
    pub fn wheels(&self) -> &[WheelRms] {
        &self.wheels[..self.family.wheels()]
    }
}
