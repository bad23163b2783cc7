//! The four vehicle families (SPEC §8) and what each has: its coordinates, wheels and
//! tracks, its outputs, its peak and stochastic metrics in file order, its mode labels and
//! its default design variables.
//!
//! | family | coordinates | wheels | tracks |
//! |---|---|---|---|
//! | `quarter` | z, z1 | 1 | 1 |
//! | `half` | z, θ, z1 (front), z2 (rear) | 2 | 1, the rear wheel `(a+b)/v` later |
//! | `full` | z, θ, φ, z1..z4 (FR, FL, RR, RL) | 4 | 2 |
//! | `full-seat` | the full car's and zp (the paper's car) | 4 | 2 |
//!
//! Peak metrics, in file order (SPEC §6's order, `BA` after `SD`): `full-seat` SA PA RA TF
//! TV SD BA; `full` PA RA TF TV SD BA; `half` PA TF TV SD BA; `quarter` TF TV SD BA.
//! Stochastic metrics: SPEC §7's ten, then `aw_BA`, `rms_BA`, less those of the
//! accelerations a family lacks (`av` is in every family), then `P_LO`, `N_SD`, `P_D` in
//! every family (appended: the columns before them keep their order).

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::error::RideError;
use crate::model::signals::{PeakMetric, RmsMetric, Signal};

/// A vehicle family; in files and flags by its name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Family {
    /// The 2-DOF quarter car: body and one wheel.
    Quarter,
    /// The 4-DOF half car in the pitch plane: body heave and pitch, front and rear wheel.
    Half,
    /// The 7-DOF full car: body heave, pitch, roll, four wheels.
    Full,
    /// The 8-DOF full car with the passenger seat: the paper's car (the default).
    #[default]
    FullSeat,
}

/// Most wheels of any family.
pub const MAX_WHEELS: usize = 4;

/// The front or the rear axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axle {
    /// The front axle (the quarter car's one wheel counts as front).
    Front,
    /// The rear axle.
    Rear,
}

use PeakMetric as PM;
use RmsMetric as RM;
use Signal::*;

const QUARTER_OUTPUTS: [Signal; 4] = [TyreForce(0), WheelVel(0), SuspDefl(0), BodyAcc];
const HALF_OUTPUTS: [Signal; 8] = [
    PitchAcc,
    TyreForce(0),
    TyreForce(1),
    WheelVel(0),
    WheelVel(1),
    SuspDefl(0),
    SuspDefl(1),
    BodyAcc,
];
const FULL_OUTPUTS: [Signal; 15] = [
    PitchAcc,
    RollAcc,
    TyreForce(0),
    TyreForce(1),
    TyreForce(2),
    TyreForce(3),
    WheelVel(0),
    WheelVel(1),
    WheelVel(2),
    WheelVel(3),
    SuspDefl(0),
    SuspDefl(1),
    SuspDefl(2),
    SuspDefl(3),
    BodyAcc,
];
/// The paper's fifteen ride outputs in [`crate::RideOutput::ALL`]'s order, then `BA`.
const FULL_SEAT_OUTPUTS: [Signal; 16] = [
    SeatAcc,
    PitchAcc,
    RollAcc,
    TyreForce(0),
    TyreForce(1),
    TyreForce(2),
    TyreForce(3),
    WheelVel(0),
    WheelVel(1),
    WheelVel(2),
    WheelVel(3),
    SuspDefl(0),
    SuspDefl(1),
    SuspDefl(2),
    SuspDefl(3),
    BodyAcc,
];

impl Family {
    /// All four, from the smallest.
    pub const ALL: [Family; 4] = [Family::Quarter, Family::Half, Family::Full, Family::FullSeat];

    /// Its name in files and flags: `quarter`, `half`, `full`, `full-seat`.
    pub fn name(self) -> &'static str {
        ["quarter", "half", "full", "full-seat"][self as usize]
    }

    /// The family of a name; an unknown name is an error listing the four.
    pub fn from_name(name: &str) -> Result<Self, RideError> {
        Self::ALL.into_iter().find(|f| f.name() == name).ok_or_else(|| RideError::UnknownFamily {
            name: name.to_string(),
            valid: Self::ALL.map(Family::name).join(", "),
        })
    }

    /// Number of generalised coordinates.
    pub fn dof(self) -> usize {
        [2, 4, 7, 8][self as usize]
    }

    /// Number of wheels (and road inputs).
    pub fn wheels(self) -> usize {
        [1, 2, 4, 4][self as usize]
    }

    /// Number of road tracks: one for the quarter and half car, two for the full cars.
    pub fn tracks(self) -> usize {
        if self.has_roll() {
            2
        } else {
            1
        }
    }

    /// Whether the body pitches (a front and a rear axle).
    pub fn has_pitch(self) -> bool {
        self != Family::Quarter
    }

    /// Whether the body rolls (a left and a right side).
    pub fn has_roll(self) -> bool {
        matches!(self, Family::Full | Family::FullSeat)
    }

    /// Whether it has the passenger seat.
    pub fn has_seat(self) -> bool {
        self == Family::FullSeat
    }

    /// The output its ride comfort is judged by: the seat's acceleration where it has a seat,
    /// else the body's heave acceleration (its `aw_*`, time-domain comfort and spectra).
    pub fn comfort_signal(self) -> Signal {
        if self.has_seat() {
            Signal::SeatAcc
        } else {
            Signal::BodyAcc
        }
    }

    /// The index of the first wheel's coordinate (after heave, pitch and roll).
    pub fn first_wheel(self) -> usize {
        1 + self.has_pitch() as usize + self.has_roll() as usize
    }

    /// The index of the seat's coordinate, where there is one.
    pub fn seat(self) -> Option<usize> {
        self.has_seat().then(|| self.first_wheel() + self.wheels())
    }

    /// The axle of wheel `i`.
    pub fn axle(self, i: usize) -> Axle {
        match self {
            Family::Quarter => Axle::Front,
            Family::Half => [Axle::Front, Axle::Rear][i],
            _ => [Axle::Front, Axle::Front, Axle::Rear, Axle::Rear][i],
        }
    }

    /// The names of its coordinates, in order (as file columns).
    pub fn coordinate_names(self) -> &'static [&'static str] {
        const ALL: [&str; 8] = ["z", "theta", "phi", "z1", "z2", "z3", "z4", "zp"];
        match self {
            Family::Quarter => &["z", "z1"],
            Family::Half => &["z", "theta", "z1", "z2"],
            Family::Full => &ALL[..7],
            Family::FullSeat => &ALL,
        }
    }

    /// The wheels' labels: `FR FL RR RL` for the full cars, `front rear` for the half car,
    /// none for the quarter car's one wheel.
    pub fn wheel_labels(self) -> &'static [&'static str] {
        match self {
            Family::Quarter => &[""],
            Family::Half => &["front", "rear"],
            _ => &["FR", "FL", "RR", "RL"],
        }
    }

    /// The labels of its modes, by coordinate (SPEC §1's names for the full cars).
    pub fn mode_labels(self) -> &'static [&'static str] {
        match self {
            Family::Quarter => &["heave", "wheel hop"],
            Family::Half => &["heave", "pitch", "wheel hop front", "wheel hop rear"],
            Family::Full => &crate::modal::FULL_CAR_MODE_LABELS[..7],
            Family::FullSeat => &crate::modal::FULL_CAR_MODE_LABELS,
        }
    }

    /// Its outputs, in the order of its simulator, histories and per-output peaks.
    pub const fn outputs(self) -> &'static [Signal] {
        match self {
            Family::Quarter => &QUARTER_OUTPUTS,
            Family::Half => &HALF_OUTPUTS,
            Family::Full => &FULL_OUTPUTS,
            Family::FullSeat => &FULL_SEAT_OUTPUTS,
        }
    }

    /// Its peak metrics, in file order.
    pub fn peak_metrics(self) -> &'static [PeakMetric] {
        const ALL: [PeakMetric; 7] = PM::ALL;
        match self {
            Family::Quarter => &ALL[3..],
            Family::Half => &[
                PM::PitchAcceleration,
                PM::TyreForce,
                PM::WheelVelocity,
                PM::SuspensionDeflection,
                PM::BodyAcceleration,
            ],
            Family::Full => &ALL[1..],
            Family::FullSeat => &ALL,
        }
    }

    /// Its stochastic metrics, in file order.
    pub fn rms_metrics(self) -> &'static [RmsMetric] {
        use RmsMetric::*;
        match self {
            Family::Quarter => &[
                ComfortTotal,
                TyreForce,
                WheelVelocity,
                SuspensionDeflection,
                WeightedBody,
                Body,
                LiftOffProbability,
                RattleExceedanceRate,
                DamperPower,
            ],
            Family::Half => &[
                WeightedPitch,
                ComfortTotal,
                Pitch,
                TyreForce,
                WheelVelocity,
                SuspensionDeflection,
                WeightedBody,
                Body,
                LiftOffProbability,
                RattleExceedanceRate,
                DamperPower,
            ],
            Family::Full => &[
                WeightedPitch,
                WeightedRoll,
                ComfortTotal,
                Pitch,
                Roll,
                TyreForce,
                WheelVelocity,
                SuspensionDeflection,
                WeightedBody,
                Body,
                LiftOffProbability,
                RattleExceedanceRate,
                DamperPower,
            ],
            Family::FullSeat => &RM::ALL,
        }
    }

    /// Its default design variables: the paper's six for `full-seat`, the four struts' for
    /// `half` and `full`, `k, c` for `quarter`.
    pub fn default_variables(self) -> &'static [&'static str] {
        match self {
            Family::Quarter => &["k", "c"],
            Family::Half | Family::Full => &["k_front", "k_rear", "c_front", "c_rear"],
            Family::FullSeat => &crate::vehicle::DESIGN_VARIABLES,
        }
    }

    /// The peak metric of a code; one the family lacks is an error naming the family and
    /// its codes.
    pub fn peak_metric(self, code: &str) -> Result<PeakMetric, RideError> {
        PeakMetric::from_code(code).filter(|m| self.peak_metrics().contains(m)).ok_or_else(|| {
            self.lacks(code, "peak metrics", self.peak_metrics().iter().map(|m| m.code()))
        })
    }

    /// The stochastic metric of a code; one the family lacks is an error naming the family
    /// and its codes.
    pub fn rms_metric(self, code: &str) -> Result<RmsMetric, RideError> {
        RmsMetric::from_code(code).filter(|m| self.rms_metrics().contains(m)).ok_or_else(|| {
            self.lacks(code, "stochastic metrics", self.rms_metrics().iter().map(|m| m.code()))
        })
    }

    /// The error for a `name` the family does not have among its `what`.
    pub(crate) fn lacks<'a>(
        self,
        name: &str,
        what: &'static str,
        valid: impl Iterator<Item = &'a str>,
    ) -> RideError {
        RideError::NotInModel {
            model: self.name(),
            name: name.to_string(),
            what,
            valid: valid.collect::<Vec<_>>().join(", "),
        }
    }
}

impl fmt::Display for Family {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Family {
    type Err = RideError;

    fn from_str(s: &str) -> Result<Self, RideError> {
        Self::from_name(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_ones_list_the_families() {
        for f in Family::ALL {
            assert_eq!(f.name().parse::<Family>().unwrap(), f);
            assert_eq!(serde_json::to_string(&f).unwrap(), format!("\"{}\"", f.name()));
        }
        let e = "van".parse::<Family>().unwrap_err().to_string();
        assert!(e.contains("van") && e.contains("quarter, half, full, full-seat"), "{e}");
        assert_eq!(Family::default(), Family::FullSeat);
    }

    #[test]
    fn the_layouts_agree_with_the_outputs_and_codes() {
        for f in Family::ALL {
            assert_eq!(f.coordinate_names().len(), f.dof());
            assert_eq!(f.mode_labels().len(), f.dof());
            assert_eq!(f.first_wheel() + f.wheels() + f.has_seat() as usize, f.dof());
            // Every peak metric has outputs, and every output's metric is the family's.
            for m in f.peak_metrics() {
                assert!(f.outputs().iter().any(|o| o.metric() == Some(*m)), "{f} {m:?}");
            }
            for o in f.outputs() {
                assert!(f.peak_metrics().contains(&o.metric().unwrap()), "{f} {o:?}");
            }
            let codes: Vec<&str> = f.peak_metrics().iter().map(|m| m.code()).collect();
            let want = match f {
                Family::Quarter => "TF TV SD BA",
                Family::Half => "PA TF TV SD BA",
                Family::Full => "PA RA TF TV SD BA",
                Family::FullSeat => "SA PA RA TF TV SD BA",
            };
            assert_eq!(codes.join(" "), want);
        }
        let e = Family::Quarter.peak_metric("SA").unwrap_err().to_string();
        assert!(e.contains("quarter") && e.contains("SA") && e.contains("TF, TV, SD, BA"), "{e}");
        assert_eq!(Family::Half.rms_metric("aw_PA").unwrap(), RmsMetric::WeightedPitch);
        assert!(Family::Half.rms_metric("aw_RA").is_err());
    }
}
