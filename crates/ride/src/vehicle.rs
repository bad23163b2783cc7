//! The paper's vehicle: fixed parameters (Table 1), design variables and bounds (Table 2),
//! and the reference design W.

use serde::{Deserialize, Serialize};

use crate::error::{in_range, RideError};

/// Physically plausible ranges `(lower, upper, unit)` of the model's parameters: generous
/// for any road vehicle, and narrow enough that no value inside makes the simulation take
/// unbounded work (a mass of 1e-300 kg or a damper of 1e300 N·s/m is an input error).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Track width, axle distances, m.
    pub length: (f64, f64, &'static str),
    /// Seat offsets from the centre of gravity (either sign), m.
    pub offset: (f64, f64, &'static str),
    /// Sprung mass, kg.
    pub sprung_mass: (f64, f64, &'static str),
    /// Seat and wheel masses, kg.
    pub small_mass: (f64, f64, &'static str),
    /// Pitch and roll inertias, kg·m².
    pub inertia: (f64, f64, &'static str),
    /// Tyre stiffness, N/m.
    pub tyre_stiffness: (f64, f64, &'static str),
    /// Suspension and seat stiffness (design variables and their bounds), N/m: at least
    /// 1000 (1 N/mm), so that every coordinate is held.
    pub stiffness: (f64, f64, &'static str),
    /// Suspension and seat damping (design variables and their bounds), N·s/m: at least
    /// 10, for a response that decays in minutes, not hours.
    pub damping: (f64, f64, &'static str),
    /// Tyre damping, N·s/m (0, the paper's, is allowed).
    pub tyre_damping: (f64, f64, &'static str),
}

/// The ranges every vehicle, design and bound is checked against.
pub const LIMITS: Limits = Limits {
    length: (0.1, 10.0, "m"),
    offset: (-10.0, 10.0, "m"),
    sprung_mass: (10.0, 1e5, "kg"),
    small_mass: (0.1, 1e4, "kg"),
    inertia: (0.1, 1e7, "kg·m²"),
    tyre_stiffness: (1e3, 1e8, "N/m"),
    stiffness: (1e3, 1e8, "N/m"),
    damping: (10.0, 1e6, "N·s/m"),
    tyre_damping: (0.0, 1e6, "N·s/m"),
};

/// The limits of design variable `k` (in the order of [`DESIGN_VARIABLES`]).
fn variable_limits(k: usize) -> (f64, f64, &'static str) {
    if DESIGN_VARIABLES[k].starts_with('k') {
        LIMITS.stiffness
    } else {
        LIMITS.damping
    }
}

/// Fixed parameters of the full car (the paper's Table 1). Every field is SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Vehicle {
    /// Track width d, m (wheels at ±d/2).
    pub track_width: f64,
    /// Centre of gravity to front axle a, m.
    pub cg_to_front_axle: f64,
    /// Centre of gravity to rear axle b, m.
    pub cg_to_rear_axle: f64,
    /// Sprung mass m_s, kg.
    pub sprung_mass: f64,
    /// Pitch inertia I_x (about the lateral axis), kg·m².
    pub pitch_inertia: f64,
    /// Roll inertia I_y (about the longitudinal axis), kg·m².
    pub roll_inertia: f64,
    /// Seat (with passenger) mass m_p, kg.
    pub seat_mass: f64,
    /// Front unsprung mass m1 = m2, kg.
    pub front_wheel_mass: f64,
    /// Rear unsprung mass m3 = m4, kg.
    pub rear_wheel_mass: f64,
    /// Tyre stiffness k_t, N/m.
    pub tyre_stiffness: f64,
    /// Tyre damping c_t, N·s/m.
    pub tyre_damping: f64,
    /// Seat lateral offset e from the centre of gravity, m (positive to the right).
    pub seat_lateral_offset: f64,
    /// Seat longitudinal offset f from the centre of gravity, m (positive forward).
    pub seat_longitudinal_offset: f64,
}

impl Default for Vehicle {
    /// The paper's car (Table 1, Panzade 2005): [`Vehicle::PAPER`].
    fn default() -> Self {
        Self::PAPER
    }
}

impl Vehicle {
    /// The paper's car (Table 1, Panzade 2005).
    pub const PAPER: Vehicle = Vehicle {
        track_width: 1.450,
        cg_to_front_axle: 1.524,
        cg_to_rear_axle: 1.156,
        sprung_mass: 2160.0,
        pitch_inertia: 4140.0,
        roll_inertia: 946.0,
        seat_mass: 100.0,
        front_wheel_mass: 85.0,
        rear_wheel_mass: 60.0,
        tyre_stiffness: 200_000.0,
        tyre_damping: 0.0,
        seat_lateral_offset: 0.375,
        seat_longitudinal_offset: 0.234,
    };

    /// Checks every parameter against its physically plausible range (see [`LIMITS`]);
    /// the error names the field, the value and the range.
    pub fn validate(&self) -> Result<(), RideError> {
        let l = &LIMITS;
        let fields = [
            ("track_width", self.track_width, l.length),
            ("cg_to_front_axle", self.cg_to_front_axle, l.length),
            ("cg_to_rear_axle", self.cg_to_rear_axle, l.length),
            ("sprung_mass", self.sprung_mass, l.sprung_mass),
            ("pitch_inertia", self.pitch_inertia, l.inertia),
            ("roll_inertia", self.roll_inertia, l.inertia),
            ("seat_mass", self.seat_mass, l.small_mass),
            ("front_wheel_mass", self.front_wheel_mass, l.small_mass),
            ("rear_wheel_mass", self.rear_wheel_mass, l.small_mass),
            ("tyre_stiffness", self.tyre_stiffness, l.tyre_stiffness),
            ("tyre_damping", self.tyre_damping, l.tyre_damping),
            ("seat_lateral_offset", self.seat_lateral_offset, l.offset),
            ("seat_longitudinal_offset", self.seat_longitudinal_offset, l.offset),
        ];
        for (name, v, (lo, hi, unit)) in fields {
            // Names are formatted only on failure: validation runs once per evaluated design.
            if !(lo..=hi).contains(&v) {
                in_range(&format!("vehicle.{name}"), v, lo, hi, unit)?;
            }
        }
        Ok(())
    }

    /// Wheelbase a + b, m.
    pub fn wheelbase(&self) -> f64 {
        self.cg_to_front_axle + self.cg_to_rear_axle
    }
}

/// The six design variables (SPEC §1), SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Design {
    /// Front suspension stiffness k1 = k2, N/m.
    pub k_front: f64,
    /// Rear suspension stiffness k3 = k4, N/m.
    pub k_rear: f64,
    /// Front suspension damping c1 = c2, N·s/m.
    pub c_front: f64,
    /// Rear suspension damping c3 = c4, N·s/m.
    pub c_rear: f64,
    /// Seat stiffness k_p, N/m.
    pub k_seat: f64,
    /// Seat damping c_p, N·s/m.
    pub c_seat: f64,
}

/// The names of the design variables, in the order of [`Design::to_array`].
pub const DESIGN_VARIABLES: [&str; 6] =
    ["k_front", "k_rear", "c_front", "c_rear", "k_seat", "c_seat"];

/// The unit of each design variable, in the order of [`DESIGN_VARIABLES`].
pub const DESIGN_UNITS: [&str; 6] = ["N/m", "N/m", "N·s/m", "N·s/m", "N/m", "N·s/m"];

impl Design {
    /// The reference design W (Shirahatti et al., 2008; SPEC §5).
    pub const W: Design = Design {
        k_front: 96_861.0,
        k_rear: 52_310.0,
        c_front: 2460.0,
        c_rear: 2281.0,
        k_seat: 98_935.0,
        c_seat: 615.0,
    };

    /// A design by name: only `w` (the reference design) is known.
    pub fn named(name: &str) -> Option<Design> {
        match name.to_ascii_lowercase().as_str() {
            "w" => Some(Self::W),
            _ => None,
        }
    }

    /// The variables in the order of [`DESIGN_VARIABLES`].
    pub fn to_array(&self) -> [f64; 6] {
        [self.k_front, self.k_rear, self.c_front, self.c_rear, self.k_seat, self.c_seat]
    }

    /// The design from variables in the order of [`DESIGN_VARIABLES`].
    pub fn from_array(x: [f64; 6]) -> Self {
        Self {
            k_front: x[0],
            k_rear: x[1],
            c_front: x[2],
            c_rear: x[3],
            k_seat: x[4],
            c_seat: x[5],
        }
    }

    /// Checks that every stiffness and damping is finite, non-negative and within
    /// [`LIMITS`].
    pub fn validate(&self) -> Result<(), RideError> {
        for (k, (name, v)) in DESIGN_VARIABLES.iter().zip(self.to_array()).enumerate() {
            let (lo, hi, unit) = variable_limits(k);
            in_range(name, v, lo, hi, unit)?;
        }
        Ok(())
    }
}

/// A design from its six variables in the order of [`DESIGN_VARIABLES`] (an optimizer's
/// `x`); any other length is an error. The values are checked by [`Design::validate`].
impl TryFrom<&[f64]> for Design {
    type Error = RideError;

    fn try_from(x: &[f64]) -> Result<Self, RideError> {
        let x: [f64; 6] = x.try_into().map_err(|_| RideError::DesignLength { got: x.len() })?;
        Ok(Self::from_array(x))
    }
}

/// Lower and upper bound of one variable.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Range {
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
}

/// Bounds of the six design variables (the paper's Table 2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DesignBounds {
    /// Bounds of k_front, N/m.
    pub k_front: Range,
    /// Bounds of k_rear, N/m.
    pub k_rear: Range,
    /// Bounds of c_front, N·s/m.
    pub c_front: Range,
    /// Bounds of c_rear, N·s/m.
    pub c_rear: Range,
    /// Bounds of k_seat, N/m.
    pub k_seat: Range,
    /// Bounds of c_seat, N·s/m.
    pub c_seat: Range,
}

impl Default for DesignBounds {
    /// The paper's bounds (Table 2, Panzade 2005).
    fn default() -> Self {
        let r = |lower, upper| Range { lower, upper };
        Self {
            k_front: r(75_000.0, 100_000.0),
            k_rear: r(32_000.0, 70_000.0),
            c_front: r(875.0, 3000.0),
            c_rear: r(875.0, 3000.0),
            k_seat: r(90_000.0, 120_000.0),
            c_seat: r(400.0, 900.0),
        }
    }
}

impl DesignBounds {
    /// The ranges in the order of [`DESIGN_VARIABLES`].
    pub fn to_array(&self) -> [Range; 6] {
        [self.k_front, self.k_rear, self.c_front, self.c_rear, self.k_seat, self.c_seat]
    }

    /// Lower bounds in the order of [`DESIGN_VARIABLES`].
    pub fn lower(&self) -> [f64; 6] {
        self.to_array().map(|r| r.lower)
    }

    /// Upper bounds in the order of [`DESIGN_VARIABLES`].
    pub fn upper(&self) -> [f64; 6] {
        self.to_array().map(|r| r.upper)
    }

    /// A design drawn uniformly within the bounds, variable by variable in the order of
    /// [`DESIGN_VARIABLES`] (for sweeps, tests and benchmarks over the design space).
    pub fn sample(&self, rng: &mut impl rand::Rng) -> Design {
        let (lo, hi) = (self.lower(), self.upper());
        Design::from_array(std::array::from_fn(|i| rng.gen_range(lo[i]..=hi[i])))
    }

    /// `(lower, upper)` per variable in the order of [`DESIGN_VARIABLES`], as an optimizer's
    /// problem states its bounds.
    pub fn pairs(&self) -> Vec<(f64, f64)> {
        self.to_array().iter().map(|r| (r.lower, r.upper)).collect()
    }

    /// Checks that every bound is within [`LIMITS`] and lower ≤ upper.
    pub fn validate(&self) -> Result<(), RideError> {
        for (k, (name, r)) in DESIGN_VARIABLES.iter().zip(self.to_array()).enumerate() {
            let (lo, hi, unit) = variable_limits(k);
            in_range(&format!("bounds.{name}.lower"), r.lower, lo, hi, unit)?;
            in_range(&format!("bounds.{name}.upper"), r.upper, lo, hi, unit)?;
            if r.lower > r.upper {
                return Err(RideError::InvalidParameter {
                    name: format!("bounds.{name}.lower"),
                    value: r.lower,
                    expected: format!("a value <= bounds.{name}.upper = {}", r.upper),
                });
            }
        }
        Ok(())
    }

    /// Whether `d` lies inside the bounds (inclusive).
    pub fn contains(&self, d: &Design) -> bool {
        self.to_array().iter().zip(d.to_array()).all(|(r, v)| r.lower <= v && v <= r.upper)
    }
}
