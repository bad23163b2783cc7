//! The paper's car as the crate has always named it: [`FullCar`] (a vehicle and a design,
//! the `full-seat` model of [`crate::model`] without inerters or anti-roll bars), its
//! simulator of the fifteen ride outputs and their histories; and the quarter car (2-DOF)
//! and half car (4-DOF pitch plane) as bare mechanisms, for tests against closed forms.

use crate::elements::Mechanism;
use crate::error::RideError;
use crate::model::{Family, Model, Parameter};
use crate::outputs::{Output, RideOutput, Wheel, RIDE_OUTPUTS};
use crate::sim::{History, SimOptions, Simulator};
use crate::vehicle::{Design, Vehicle};

/// The simulator of the full car: 8 coordinates, 16 states, the 15 ride outputs of
/// [`RideOutput::ALL`], 4 road inputs.
pub type FullCarSimulator = Simulator<8, 16, RIDE_OUTPUTS, 4>;

/// A sampled history of the full car: 16 states, the 15 ride outputs, 4 road inputs.
pub type FullCarHistory = History<16, RIDE_OUTPUTS, 4>;

impl FullCarHistory {
    /// The names of the values of [`FullCarHistory::row`]: `time`, the eight coordinates,
    /// the road inputs `r1`..`r4` and the fifteen ride outputs (`SA` … `SD4`).
    pub fn columns() -> Vec<String> {
        let mut c = vec!["time".to_string()];
        c.extend(COORDINATE_NAMES.iter().map(|s| s.to_string()));
        c.extend(Wheel::ALL.iter().map(|w| format!("r{}", w.number())));
        c.extend(RideOutput::ALL.iter().map(|o| o.code()));
        c
    }

    /// Sample `k` as one row of [`FullCarHistory::columns`].
    pub fn row(&self, k: usize) -> Vec<f64> {
        let mut row = vec![self.time[k]];
        row.extend(&self.states[k][..COORDINATE_NAMES.len()]);
        row.extend(&self.road[k]);
        row.extend(&self.outputs[k]);
        row
    }

    /// Ride output `o` at sample `k`.
    pub fn ride(&self, k: usize, o: RideOutput) -> f64 {
        self.outputs[k][o.index()]
    }

    /// The paper's time-response quantity of metric `m` at sample `k` (SPEC §5 step 6):
    /// the output itself for SA, PA, RA, and `Σ_i |·|` over the four wheels for TF, TV, SD.
    pub fn quantity(&self, k: usize, m: crate::names::Metric) -> f64 {
        let mut outputs = RideOutput::of(m);
        match (m.is_comfort(), outputs.next()) {
            (true, Some(o)) => self.ride(k, o),
            (_, first) => first.into_iter().chain(outputs).map(|o| self.ride(k, o).abs()).sum(),
        }
    }
}

pub use crate::names::coord;

/// Names of the eight coordinates of the full car, in order.
pub const COORDINATE_NAMES: [&str; 8] = ["z", "theta", "phi", "z1", "z2", "z3", "z4", "zp"];

/// The 8-DOF full car of SPEC §1 for one vehicle and one design.
#[derive(Debug, Clone, PartialEq)]
pub struct FullCar {
    /// The fixed parameters.
    pub vehicle: Vehicle,
    /// The design variables.
    pub design: Design,
    /// The assembled elements: springs 0..4 are the suspensions FR, FL, RR, RL, spring 4 the
    /// seat; tyres 0..4 the tyres FR, FL, RR, RL on road inputs 0..4.
    pub mechanism: Mechanism,
}

impl FullCar {
    /// Builds the full car from elements after validating the vehicle and the design: the
    /// `full-seat` model of [`Model::paper`] (no inerters, no anti-roll bars).
    pub fn new(vehicle: &Vehicle, design: &Design) -> Result<Self, RideError> {
        vehicle.validate()?;
        design.validate()?;
        Ok(Self::checked(vehicle, design))
    }

    /// [`FullCar::new`] of a vehicle and a design already validated.
    pub(crate) fn checked(vehicle: &Vehicle, design: &Design) -> Self {
        // Valid by construction from a valid vehicle and design; the simulator and the modal
        // analysis validate every mechanism they are given.
        let mechanism = Model::paper(vehicle, design).mechanism();
        Self { vehicle: *vehicle, design: *design, mechanism }
    }

    /// The `full-seat` model of this car.
    pub fn model(&self) -> Model {
        Model::paper(&self.vehicle, &self.design)
    }

    /// The simulator of this car with its fifteen ride outputs ([`RideOutput::ALL`]).
    #[inline(always)]
    pub fn simulator(&self, opts: SimOptions) -> Result<FullCarSimulator, RideError> {
        let outputs: [Output; RIDE_OUTPUTS] = RideOutput::ALL.map(RideOutput::output);
        Simulator::new(&self.mechanism, &outputs, opts)
    }
}

/// Longitudinal and lateral offsets (l, s) of the four suspension points, in the order of
/// [`Wheel::ALL`].
pub fn wheel_points(v: &Vehicle) -> [(f64, f64); 4] {
    let (a, b, h) = (v.cg_to_front_axle, v.cg_to_rear_axle, v.track_width / 2.0);
    [(a, h), (a, -h), (-b, h), (-b, -h)]
}

/// A quarter car: sprung mass `ms` on suspension (k, c), unsprung mass `mu` on a tyre `kt`:
/// the `quarter` model's elements (its values not checked).
pub fn quarter_car(ms: f64, mu: f64, k: f64, c: f64, kt: f64) -> Mechanism {
    let mut m = Model::new(Family::Quarter);
    for (p, v) in [
        (Parameter::SprungMass, ms),
        (Parameter::FrontWheelMass, mu),
        (Parameter::FrontStiffness, k),
        (Parameter::FrontDamping, c),
        (Parameter::TyreStiffness, kt),
        (Parameter::TyreDamping, 0.0),
    ] {
        m.put(p, v);
    }
    m.mechanism()
}

/// Parameters of the 4-DOF half car (pitch plane): body heave/pitch, front and rear wheel.
#[derive(Debug, Clone, Copy)]
pub struct HalfCarParams {
    /// Body mass, kg.
    pub ms: f64,
    /// Pitch inertia, kg·m².
    pub iy: f64,
    /// CG to front axle, m.
    pub a: f64,
    /// CG to rear axle, m.
    pub b: f64,
    /// Front and rear unsprung masses, kg.
    pub mu: [f64; 2],
    /// Front and rear suspension stiffness, N/m.
    pub k: [f64; 2],
    /// Front and rear suspension damping, N·s/m.
    pub c: [f64; 2],
    /// Tyre stiffness, N/m.
    pub kt: f64,
}

/// The half car as elements: coordinates z, θ, z_front, z_rear (the `half` model's, its
/// values not checked).
pub fn half_car(p: &HalfCarParams) -> Mechanism {
    let mut m = Model::new(Family::Half);
    use Parameter::*;
    for (q, v) in [
        (SprungMass, p.ms),
        (PitchInertia, p.iy),
        (FrontAxle, p.a),
        (RearAxle, p.b),
        (FrontWheelMass, p.mu[0]),
        (RearWheelMass, p.mu[1]),
        (FrontStiffness, p.k[0]),
        (RearStiffness, p.k[1]),
        (FrontDamping, p.c[0]),
        (RearDamping, p.c[1]),
        (TyreStiffness, p.kt),
        (TyreDamping, 0.0),
    ] {
        m.put(q, v);
    }
    m.mechanism()
}
