//! The six ride metrics of SPEC §3 and the evaluation of a design on a road.
//!
//! Comfort: SA = max|z̈p|, PA = max|θ̈|, RA = max|φ̈|. Safety, each a sum over the four wheels
//! of that wheel's own maximum: TF = Σ max|k_t(r_i − z_i) + c_t(ṙ_i − ż_i)|,
//! TV = Σ max|ż_i|, SD = Σ max|u_i − z_i|. All maxima are over continuous time t ≥ 0.

use serde::{Deserialize, Serialize};

use crate::error::RideError;
use crate::model::evaluate::{outputs_of, peaks_of};
use crate::model::Family;
use crate::models::{FullCar, FullCarSimulator};
use crate::outputs::{RideOutput, RIDE_OUTPUTS};
use crate::road::Road;
use crate::sim::{Peak, PeakResult, SimOptions};
use crate::vehicle::{Design, Vehicle};

pub use crate::names::Metric;

/// The six metric values of one design on one road (also used for any value per metric,
/// such as the scales and weights of the weighted sums).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct RideMetrics {
    /// Seat acceleration, m/s².
    pub SA: f64,
    /// Pitch acceleration, rad/s².
    pub PA: f64,
    /// Roll acceleration, rad/s².
    pub RA: f64,
    /// Tyre force, N.
    pub TF: f64,
    /// Wheel velocity, m/s.
    pub TV: f64,
    /// Suspension deflection, m.
    pub SD: f64,
}

/// The paper's Table 4: the metrics of design W on the step road (SPEC §5). An independent
/// reference: the model reproduces each within 0.35 %.
pub const PAPER_TABLE_4: RideMetrics =
    RideMetrics { SA: 5.2355, PA: 2.9660, RA: 5.4177, TF: 39246.0, TV: 6.4802, SD: 0.1758 };

/// suspopt's own metrics of W on the paper's step road (full precision, as computed and
/// checked against [`PAPER_TABLE_4`], RK4 and step halving when they were pinned). A
/// **regression pin**, not an independent reference: tests compare with it to notice any
/// change of the model or the simulation, within the tolerance they state.
pub const W_STEP_REGRESSION: RideMetrics = RideMetrics {
    SA: 5.235720779718631,
    PA: 2.965125865389381,
    RA: 5.434463807601021,
    TF: 39250.47031004751,
    TV: 6.491437583475204,
    SD: 0.17597600322704027,
};

impl RideMetrics {
    /// The same value for all six metrics.
    pub fn splat(v: f64) -> Self {
        Self::from_array([v; 6])
    }

    /// The value of one metric.
    pub fn get(&self, m: Metric) -> f64 {
        self.to_array()[m as usize]
    }

    /// Sets the value of one metric.
    pub fn set(&mut self, m: Metric, v: f64) {
        let mut a = self.to_array();
        a[m as usize] = v;
        *self = Self::from_array(a);
    }

    /// Values in the order SA PA RA TF TV SD.
    pub fn to_array(self) -> [f64; 6] {
        [self.SA, self.PA, self.RA, self.TF, self.TV, self.SD]
    }

    /// From values in the order SA PA RA TF TV SD.
    pub fn from_array(v: [f64; 6]) -> Self {
        Self { SA: v[0], PA: v[1], RA: v[2], TF: v[3], TV: v[4], SD: v[5] }
    }
}

impl RideMetrics {
    /// The six metrics from per-output values (SPEC §3): SA, PA, RA are their output's
    /// value, TF, TV, SD the sum over the four wheels of each wheel's own.
    pub fn from_outputs(values: &[f64; RIDE_OUTPUTS]) -> Self {
        let mut m = Self::splat(0.0);
        for metric in Metric::ALL {
            m.set(metric, RideOutput::of(metric).map(|o| values[o.index()]).sum());
        }
        m
    }
}

/// The full result of evaluating one design: metrics, per-output peaks and the solver's work.
#[derive(Debug, Clone, PartialEq)]
pub struct PeakEvaluation {
    /// The six metrics.
    pub metrics: RideMetrics,
    /// Peaks of the 15 ride outputs, indexed by [`RideOutput::index`].
    pub peaks: [Peak; RIDE_OUTPUTS],
    /// Time after which no metric can change, s.
    pub decay_time: f64,
    /// Grid step, s.
    pub step: f64,
    /// Grid steps taken.
    pub steps: usize,
}

impl PeakEvaluation {
    /// From the `full-seat` evaluator's peaks: its first fifteen outputs are the paper's
    /// ([`RideOutput::ALL`]), `BA` the sixteenth.
    fn from_paper(r: &PeakResult<16>) -> Self {
        let peaks: [Peak; RIDE_OUTPUTS] = std::array::from_fn(|j| r.peaks[j]);
        Self {
            metrics: RideMetrics::from_outputs(&peaks.map(|p| p.value)),
            peaks,
            decay_time: r.decay_time,
            step: r.step,
            steps: r.steps,
        }
    }

    /// The peak of one ride output.
    pub fn peak(&self, o: RideOutput) -> Peak {
        self.peaks[o.index()]
    }
}

/// Builds the simulator of a design's full car with its 15 ride outputs.
#[inline(always)]
pub fn simulator(
    vehicle: &Vehicle,
    design: &Design,
    opts: SimOptions,
) -> Result<FullCarSimulator, RideError> {
    FullCar::new(vehicle, design)?.simulator(opts)
}

/// Evaluates one design on one road: the six ride metrics (SPEC §3), exact in continuous time.
/// The `full-seat` model's evaluator ([`crate::model::Model::peaks`]) on the paper's car.
///
/// ```
/// use ride::{evaluate, Design, Road, SimOptions, Vehicle};
/// let e = evaluate(&Vehicle::default(), &Design::W, &Road::paper_step(), SimOptions::default())?;
/// assert!((e.metrics.SA - 5.2355).abs() / 5.2355 < 0.005); // the paper's Table 4
/// # Ok::<(), ride::RideError>(())
/// ```
pub fn evaluate(
    vehicle: &Vehicle,
    design: &Design,
    road: &Road,
    opts: SimOptions,
) -> Result<PeakEvaluation, RideError> {
    road.validate(vehicle.tyre_damping)?;
    let car = FullCar::new(vehicle, design)?;
    let outputs = outputs_of::<16>(Family::FullSeat);
    let r = peaks_of::<8, 16, 16, 4>(&car.mechanism, &outputs, &road.input(vehicle), opts)?;
    Ok(PeakEvaluation::from_paper(&r))
}
