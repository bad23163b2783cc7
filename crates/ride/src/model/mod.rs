//! Models as data: a vehicle [`Family`] and a value for every one of its parameters.
//!
//! Each family has a static table of its parameters ([`Family::parameters`]: key, unit,
//! vehicle or suspension, default, plausible range, default design bounds). A [`Model`] is a
//! family and its values, set and read by key (a key the family lacks is an error naming the
//! family and its keys); it is checked once, when it is evaluated. Its *reference design W*
//! is its suspension values ([`Model::suspension`]). An optimizer sets its design variables
//! from `x` through [`DesignVariables`], a list of parameters found once.
//!
//! Everything a model is evaluated for works on every family: peaks on a road of a given
//! shape ([`Model::peaks`]), the stochastic metrics on a random road
//! ([`Model::stochastic`]), time histories, time-domain comfort, modes, the frequency
//! response and the static equilibrium. The model is assembled from elements
//! ([`Model::mechanism`]), and each family has its own fixed-size simulator (quarter
//! `Simulator<2, 4, 4, 1>`, half `<4, 8, 8, 2>`, full `<7, 14, 15, 4>`, full-seat
//! `<8, 16, 16, 4>`).
//!
//! ```
//! use ride::model::{DesignVariables, Family, Model};
//! use ride::{Road, SimOptions};
//! let mut quarter = Model::with(Family::Quarter, &[("b", 50.0)])?;
//! let vars = DesignVariables::new(Family::Quarter, &["k", "c"], |_| None)?;
//! vars.apply(&mut quarter, &[80_000.0, 2_000.0])?;
//! let peaks = quarter.peaks(&Road::paper_bumps_low(), SimOptions::default())?;
//! assert!(peaks.metric(ride::model::PeakMetric::BodyAcceleration).unwrap() > 0.0);
//! # Ok::<(), ride::RideError>(())
//! ```

mod assembly;
mod design;
pub(crate) mod evaluate;
mod family;
mod history;
mod params;
mod response;
mod signals;
pub(crate) mod statics;
mod tables;

pub use design::DesignVariables;
pub use evaluate::{ModelComfort, ModelPeaks};
pub use family::{Axle, Family, MAX_WHEELS};
pub use history::ModelHistory;
pub use params::{
    ParamKind, ParamSpec, Parameter, ANTI_ROLL_BOUNDS, ANTI_ROLL_RANGE, INERTANCE_BOUNDS,
    INERTANCE_RANGE,
};
pub use response::ResponseTable;
pub use signals::{PeakMetric, RmsMetric, Signal};
pub use statics::{Statics, GRAVITY};
pub use tables::{QUARTER_SPRUNG_MASS, RATTLE_SPACE, RATTLE_SPACE_RANGE};

use crate::error::{in_range, RideError};
use crate::vehicle::{Design, Vehicle};

/// A family and the value of each of its parameters (SI units). Two models are equal when
/// their families and the values of the family's parameters are.
#[derive(Debug, Clone, Copy)]
pub struct Model {
    family: Family,
    /// By [`Parameter`]; those the family lacks are NaN and never read.
    values: [f64; Parameter::COUNT],
}

impl PartialEq for Model {
    fn eq(&self, other: &Self) -> bool {
        // The slots of parameters a family lacks hold NaN, which equals nothing: compare the
        // family's own.
        self.family == other.family
            && self.family.parameters().iter().all(|p| {
                let k = p.parameter as usize;
                self.values[k] == other.values[k]
            })
    }
}

impl Default for Model {
    /// The paper's car with design W.
    fn default() -> Self {
        Self::new(Family::FullSeat)
    }
}

impl Model {
    /// The family's default model: its reference design W.
    pub fn new(family: Family) -> Self {
        let mut values = [f64::NAN; Parameter::COUNT];
        for p in family.parameters() {
            values[p.parameter as usize] = p.default;
        }
        Self { family, values }
    }

    /// The family's default model with the values `overrides` (key, value) set, each
    /// checked as [`Model::set`] does.
    pub fn with(family: Family, overrides: &[(&str, f64)]) -> Result<Self, RideError> {
        let mut m = Self::new(family);
        for &(name, value) in overrides {
            m.set(name, value)?;
        }
        Ok(m)
    }

    /// The paper's car (`full-seat`) of a vehicle and a design, without inerters or
    /// anti-roll bars.
    pub fn paper(vehicle: &Vehicle, design: &Design) -> Self {
        let mut m = Self::new(Family::FullSeat);
        let v = vehicle;
        use Parameter::*;
        for (p, x) in [
            (TrackWidth, v.track_width),
            (FrontAxle, v.cg_to_front_axle),
            (RearAxle, v.cg_to_rear_axle),
            (SprungMass, v.sprung_mass),
            (PitchInertia, v.pitch_inertia),
            (RollInertia, v.roll_inertia),
            (SeatMass, v.seat_mass),
            (FrontWheelMass, v.front_wheel_mass),
            (RearWheelMass, v.rear_wheel_mass),
            (TyreStiffness, v.tyre_stiffness),
            (TyreDamping, v.tyre_damping),
            (SeatLateralOffset, v.seat_lateral_offset),
            (SeatLongitudinalOffset, v.seat_longitudinal_offset),
            (FrontStiffness, design.k_front),
            (RearStiffness, design.k_rear),
            (FrontDamping, design.c_front),
            (RearDamping, design.c_rear),
            (SeatStiffness, design.k_seat),
            (SeatDamping, design.c_seat),
        ] {
            m.values[p as usize] = x;
        }
        m
    }

    /// The family.
    pub fn family(&self) -> Family {
        self.family
    }

    /// The parameter the family calls `name`; one it lacks is an error naming the family
    /// and its keys.
    pub fn parameter(&self, name: &str) -> Result<Parameter, RideError> {
        self.family.spec(name).map(|p| p.parameter).ok_or_else(|| {
            self.family.lacks(name, "parameters", self.family.parameters().iter().map(|p| p.name))
        })
    }

    /// The value of the parameter called `name`.
    pub fn get(&self, name: &str) -> Result<f64, RideError> {
        Ok(self.values[self.parameter(name)? as usize])
    }

    /// Sets the parameter called `name`; a value outside its plausible range (NaN, a
    /// negative inerter or bar, a non-positive mass) is an error naming the key, the value
    /// and the range.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), RideError> {
        let p = self.parameter(name)?;
        let spec = self.family.spec_of(p).expect("found by name");
        check(spec, value)?;
        self.values[p as usize] = value;
        Ok(())
    }

    /// The value of a parameter, if the family has it.
    pub fn value(&self, p: Parameter) -> Option<f64> {
        self.family.spec_of(p).map(|_| self.values[p as usize])
    }

    /// A parameter's value for the assembly (the family has it, or it is never read).
    #[inline(always)]
    pub(crate) fn v(&self, p: Parameter) -> f64 {
        self.values[p as usize]
    }

    /// Sets a parameter without checking it (an optimizer's inner loop: the model is
    /// checked when it is evaluated).
    #[inline(always)]
    pub(crate) fn put(&mut self, p: Parameter, value: f64) {
        self.values[p as usize] = value;
    }

    /// Every parameter with its value, in the family's table order.
    pub fn parameters(&self) -> impl Iterator<Item = (&'static ParamSpec, f64)> + '_ {
        self.family.parameters().iter().map(|p| (p, self.values[p.parameter as usize]))
    }

    /// The reference design W: every suspension parameter with its value.
    pub fn suspension(&self) -> Vec<(&'static str, f64)> {
        self.parameters()
            .filter(|(p, _)| p.kind == ParamKind::Suspension)
            .map(|(p, v)| (p.name, v))
            .collect()
    }

    /// Checks every value against its plausible range; the error names the key (as
    /// `vehicle.<key>` or `suspension.<key>`), the value and the range.
    pub fn validate(&self) -> Result<(), RideError> {
        for (spec, v) in self.parameters() {
            // Names are formatted only on failure: validation runs once per evaluation.
            if !(spec.range.0..=spec.range.1).contains(&v) {
                check(spec, v)?;
            }
        }
        Ok(())
    }

    /// The wheelbase a + b, m (the quarter car has none: 0).
    pub fn wheelbase(&self) -> f64 {
        if self.family.has_pitch() {
            self.v(Parameter::FrontAxle) + self.v(Parameter::RearAxle)
        } else {
            0.0
        }
    }

    /// The track width d, m, of a family with two tracks.
    pub fn track_width(&self) -> Option<f64> {
        self.family.has_roll().then(|| self.v(Parameter::TrackWidth))
    }

    /// The vehicle of a `full-seat` model, the paper's parameters (its inerters and bars
    /// aside); `None` for the other families.
    pub fn vehicle(&self) -> Option<Vehicle> {
        use Parameter::*;
        (self.family == Family::FullSeat).then(|| Vehicle {
            track_width: self.v(TrackWidth),
            cg_to_front_axle: self.v(FrontAxle),
            cg_to_rear_axle: self.v(RearAxle),
            sprung_mass: self.v(SprungMass),
            pitch_inertia: self.v(PitchInertia),
            roll_inertia: self.v(RollInertia),
            seat_mass: self.v(SeatMass),
            front_wheel_mass: self.v(FrontWheelMass),
            rear_wheel_mass: self.v(RearWheelMass),
            tyre_stiffness: self.v(TyreStiffness),
            tyre_damping: self.v(TyreDamping),
            seat_lateral_offset: self.v(SeatLateralOffset),
            seat_longitudinal_offset: self.v(SeatLongitudinalOffset),
        })
    }
}

/// A value against its spec's range.
fn check(spec: &ParamSpec, value: f64) -> Result<(), RideError> {
    // The name is formatted only for a value out of range (designs are read by the million).
    if value.is_finite() && (spec.range.0..=spec.range.1).contains(&value) {
        return Ok(());
    }
    let name = format!("{}.{}", spec.kind.section(), spec.name);
    in_range(&name, value, spec.range.0, spec.range.1, spec.unit)
}

#[cfg(test)]
mod tests;
