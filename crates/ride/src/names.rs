//! Names that every layer of the crate shares and that depend on nothing: the six ride
//! metrics of SPEC §3 by their codes, and the coordinate indices of the full car (SPEC §1).
//! They sit below the outputs, the models and the metrics so that no import runs back up.

use serde::{Deserialize, Serialize};

/// One of the six ride metrics; in files and flags by its code (`SA` … `SD`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Metric {
    /// Seat acceleration SA, m/s².
    #[serde(rename = "SA")]
    SeatAcceleration,
    /// Body pitch acceleration PA, rad/s².
    #[serde(rename = "PA")]
    PitchAcceleration,
    /// Body roll acceleration RA, rad/s².
    #[serde(rename = "RA")]
    RollAcceleration,
    /// Dynamic tyre force TF (sum over wheels), N.
    #[serde(rename = "TF")]
    TyreForce,
    /// Wheel velocity TV (sum over wheels), m/s.
    #[serde(rename = "TV")]
    WheelVelocity,
    /// Suspension deflection SD (sum over wheels), m.
    #[serde(rename = "SD")]
    SuspensionDeflection,
}

impl Metric {
    /// All six, in the order SA PA RA TF TV SD.
    pub const ALL: [Metric; 6] = [
        Metric::SeatAcceleration,
        Metric::PitchAcceleration,
        Metric::RollAcceleration,
        Metric::TyreForce,
        Metric::WheelVelocity,
        Metric::SuspensionDeflection,
    ];

    /// The code used in files and flags (SPEC §6).
    pub fn code(self) -> &'static str {
        ["SA", "PA", "RA", "TF", "TV", "SD"][self as usize]
    }

    /// The metric for a code (case-insensitive).
    pub fn from_code(code: &str) -> Option<Metric> {
        Self::ALL.into_iter().find(|m| m.code().eq_ignore_ascii_case(code))
    }

    /// SI unit.
    pub fn unit(self) -> &'static str {
        ["m/s²", "rad/s²", "rad/s²", "N", "m/s", "m"][self as usize]
    }

    /// A readable name.
    pub fn name(self) -> &'static str {
        [
            "seat acceleration",
            "body pitch acceleration",
            "body roll acceleration",
            "dynamic tyre force",
            "wheel velocity",
            "suspension deflection",
        ][self as usize]
    }

    /// Whether it belongs to the ride comfort group (SA, PA, RA).
    pub fn is_comfort(self) -> bool {
        (self as usize) < 3
    }
}

/// Coordinate indices of the full car (SPEC §1).
pub mod coord {
    /// Body heave z, m.
    pub const HEAVE: usize = 0;
    /// Body pitch θ, rad.
    pub const PITCH: usize = 1;
    /// Body roll φ, rad.
    pub const ROLL: usize = 2;
    /// Wheel heave z1..z4 (FR, FL, RR, RL) are `WHEEL + i`, m.
    pub const WHEEL: usize = 3;
    /// Seat heave zp, m.
    pub const SEAT: usize = 7;
}
