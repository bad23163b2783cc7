//! The four families' parameter tables ([`super::Family::parameters`]): each parameter's
//! key, unit, kind, default, plausible range and default design bounds, built from the
//! paper's car (`Vehicle::PAPER`, design W) and the ranges every value is checked against
//! ([`crate::LIMITS`]; inerters 0–10⁴ kg, anti-roll bars 0–10⁶ N·m/rad). Default design
//! bounds: the paper's Table 2 for the springs and dampers (the quarter car's `k`, `c` the
//! front ones), 0–500 kg for an inerter, 0–60 000 N·m/rad for an anti-roll bar; none for a
//! vehicle key.

use crate::model::params::{
    ParamKind, ParamSpec, Parameter, ANTI_ROLL_BOUNDS, ANTI_ROLL_RANGE, INERTANCE_BOUNDS,
    INERTANCE_RANGE,
};
use crate::model::Family;
use crate::vehicle::{Design, Vehicle, LIMITS};

const P: Vehicle = Vehicle::PAPER;
const W: Design = Design::W;

/// The quarter car's sprung mass: the paper's body on one front wheel, `m_s·b/(2(a+b))`, kg.
pub const QUARTER_SPRUNG_MASS: f64 =
    P.sprung_mass * P.cg_to_rear_axle / (2.0 * (P.cg_to_front_axle + P.cg_to_rear_axle));

const fn range(limits: (f64, f64, &'static str)) -> (f64, f64) {
    (limits.0, limits.1)
}

const fn vehicle(
    parameter: Parameter,
    name: &'static str,
    limits: (f64, f64, &'static str),
    default: f64,
    meaning: &'static str,
) -> ParamSpec {
    ParamSpec {
        parameter,
        name,
        kind: ParamKind::Vehicle,
        unit: limits.2,
        default,
        range: range(limits),
        bounds: None,
        meaning,
    }
}

const fn element(
    parameter: Parameter,
    name: &'static str,
    unit: &'static str,
    range: (f64, f64),
    default: f64,
    bounds: (f64, f64),
    meaning: &'static str,
) -> ParamSpec {
    ParamSpec {
        parameter,
        name,
        kind: ParamKind::Suspension,
        unit,
        default,
        range,
        bounds: Some(bounds),
        meaning,
    }
}

use Parameter as Q;

const TRACK: ParamSpec =
    vehicle(Q::TrackWidth, "track_width", LIMITS.length, P.track_width, "track width d");
const FRONT_AXLE: ParamSpec = vehicle(
    Q::FrontAxle,
    "cg_to_front_axle",
    LIMITS.length,
    P.cg_to_front_axle,
    "centre of gravity to front axle a",
);
const REAR_AXLE: ParamSpec = vehicle(
    Q::RearAxle,
    "cg_to_rear_axle",
    LIMITS.length,
    P.cg_to_rear_axle,
    "centre of gravity to rear axle b",
);
const fn sprung(default: f64) -> ParamSpec {
    vehicle(Q::SprungMass, "sprung_mass", LIMITS.sprung_mass, default, "sprung mass m_s")
}
const fn pitch(default: f64) -> ParamSpec {
    vehicle(Q::PitchInertia, "pitch_inertia", LIMITS.inertia, default, "pitch inertia I_x")
}
const ROLL: ParamSpec =
    vehicle(Q::RollInertia, "roll_inertia", LIMITS.inertia, P.roll_inertia, "roll inertia I_y");
const SEAT_MASS: ParamSpec =
    vehicle(Q::SeatMass, "seat_mass", LIMITS.small_mass, P.seat_mass, "seat mass m_p");
const FRONT_WHEEL: ParamSpec = vehicle(
    Q::FrontWheelMass,
    "front_wheel_mass",
    LIMITS.small_mass,
    P.front_wheel_mass,
    "front unsprung mass m1 = m2",
);
const REAR_WHEEL: ParamSpec = vehicle(
    Q::RearWheelMass,
    "rear_wheel_mass",
    LIMITS.small_mass,
    P.rear_wheel_mass,
    "rear unsprung mass m3 = m4",
);
const TYRE_K: ParamSpec = vehicle(
    Q::TyreStiffness,
    "tyre_stiffness",
    LIMITS.tyre_stiffness,
    P.tyre_stiffness,
    "tyre stiffness k_t",
);
const TYRE_C: ParamSpec = vehicle(
    Q::TyreDamping,
    "tyre_damping",
    LIMITS.tyre_damping,
    P.tyre_damping,
    "tyre damping c_t",
);
const SEAT_E: ParamSpec = vehicle(
    Q::SeatLateralOffset,
    "seat_lateral_offset",
    LIMITS.offset,
    P.seat_lateral_offset,
    "seat lateral offset e (positive to the right)",
);
const SEAT_F: ParamSpec = vehicle(
    Q::SeatLongitudinalOffset,
    "seat_longitudinal_offset",
    LIMITS.offset,
    P.seat_longitudinal_offset,
    "seat longitudinal offset f (positive forward)",
);

/// The strut travel either side of static equilibrium, m: plausible range 0.1 mm to 10 m
/// (it enters no element: only the stochastic metric `N_SD` reads it).
pub const RATTLE_SPACE_RANGE: (f64, f64) = (1e-4, 10.0);
/// The default rattle space, m.
pub const RATTLE_SPACE: f64 = 0.08;
const RATTLE: ParamSpec = vehicle(
    Q::RattleSpace,
    "rattle_space",
    (RATTLE_SPACE_RANGE.0, RATTLE_SPACE_RANGE.1, "m"),
    RATTLE_SPACE,
    "rattle space s: the strut travel either side of static equilibrium",
);

const STIFF: (f64, f64) = range(LIMITS.stiffness);
const DAMP: (f64, f64) = range(LIMITS.damping);
const K_FRONT_BOUNDS: (f64, f64) = (75_000.0, 100_000.0);
const K_REAR_BOUNDS: (f64, f64) = (32_000.0, 70_000.0);
const C_BOUNDS: (f64, f64) = (875.0, 3000.0);

const fn k_front(name: &'static str) -> ParamSpec {
    element(
        Q::FrontStiffness,
        name,
        "N/m",
        STIFF,
        W.k_front,
        K_FRONT_BOUNDS,
        "front strut stiffness k1 = k2",
    )
}
const fn c_front(name: &'static str) -> ParamSpec {
    element(
        Q::FrontDamping,
        name,
        "N·s/m",
        DAMP,
        W.c_front,
        C_BOUNDS,
        "front strut damping c1 = c2",
    )
}
const fn b_front(name: &'static str) -> ParamSpec {
    element(
        Q::FrontInertance,
        name,
        "kg",
        INERTANCE_RANGE,
        0.0,
        INERTANCE_BOUNDS,
        "front strut inertance b1 = b2",
    )
}
const K_REAR: ParamSpec = element(
    Q::RearStiffness,
    "k_rear",
    "N/m",
    STIFF,
    W.k_rear,
    K_REAR_BOUNDS,
    "rear strut stiffness k3 = k4",
);
const C_REAR: ParamSpec = element(
    Q::RearDamping,
    "c_rear",
    "N·s/m",
    DAMP,
    W.c_rear,
    C_BOUNDS,
    "rear strut damping c3 = c4",
);
const B_REAR: ParamSpec = element(
    Q::RearInertance,
    "b_rear",
    "kg",
    INERTANCE_RANGE,
    0.0,
    INERTANCE_BOUNDS,
    "rear strut inertance b3 = b4",
);
const ARB_FRONT: ParamSpec = element(
    Q::FrontAntiRoll,
    "k_arb_front",
    "N·m/rad",
    ANTI_ROLL_RANGE,
    0.0,
    ANTI_ROLL_BOUNDS,
    "front anti-roll bar roll stiffness",
);
const ARB_REAR: ParamSpec = element(
    Q::RearAntiRoll,
    "k_arb_rear",
    "N·m/rad",
    ANTI_ROLL_RANGE,
    0.0,
    ANTI_ROLL_BOUNDS,
    "rear anti-roll bar roll stiffness",
);
const K_SEAT: ParamSpec = element(
    Q::SeatStiffness,
    "k_seat",
    "N/m",
    STIFF,
    W.k_seat,
    (90_000.0, 120_000.0),
    "seat stiffness k_p",
);
const C_SEAT: ParamSpec =
    element(Q::SeatDamping, "c_seat", "N·s/m", DAMP, W.c_seat, (400.0, 900.0), "seat damping c_p");

/// The quarter car's parameters.
pub(crate) const QUARTER: [ParamSpec; 8] = [
    sprung(QUARTER_SPRUNG_MASS),
    vehicle(
        Q::FrontWheelMass,
        "wheel_mass",
        LIMITS.small_mass,
        P.front_wheel_mass,
        "unsprung mass m_u",
    ),
    TYRE_K,
    TYRE_C,
    RATTLE,
    element(Q::FrontStiffness, "k", "N/m", STIFF, W.k_front, K_FRONT_BOUNDS, "strut stiffness k"),
    element(Q::FrontDamping, "c", "N·s/m", DAMP, W.c_front, C_BOUNDS, "strut damping c"),
    element(
        Q::FrontInertance,
        "b",
        "kg",
        INERTANCE_RANGE,
        0.0,
        INERTANCE_BOUNDS,
        "strut inertance b",
    ),
];

/// The half car's parameters.
pub(crate) const HALF: [ParamSpec; 15] = [
    FRONT_AXLE,
    REAR_AXLE,
    sprung(P.sprung_mass / 2.0),
    pitch(P.pitch_inertia / 2.0),
    FRONT_WHEEL,
    REAR_WHEEL,
    TYRE_K,
    TYRE_C,
    RATTLE,
    k_front("k_front"),
    K_REAR,
    c_front("c_front"),
    C_REAR,
    b_front("b_front"),
    B_REAR,
];

/// The full car's parameters (SPEC §1 without the seat).
pub(crate) const FULL: [ParamSpec; 19] = [
    TRACK,
    FRONT_AXLE,
    REAR_AXLE,
    sprung(P.sprung_mass),
    pitch(P.pitch_inertia),
    ROLL,
    FRONT_WHEEL,
    REAR_WHEEL,
    TYRE_K,
    TYRE_C,
    RATTLE,
    k_front("k_front"),
    K_REAR,
    c_front("c_front"),
    C_REAR,
    b_front("b_front"),
    B_REAR,
    ARB_FRONT,
    ARB_REAR,
];

/// The paper's car's parameters (SPEC §1), the `[vehicle]` keys in the order of
/// [`Vehicle`]'s fields, then `rattle_space`.
pub(crate) const FULL_SEAT: [ParamSpec; 24] = [
    TRACK,
    FRONT_AXLE,
    REAR_AXLE,
    sprung(P.sprung_mass),
    pitch(P.pitch_inertia),
    ROLL,
    SEAT_MASS,
    FRONT_WHEEL,
    REAR_WHEEL,
    TYRE_K,
    TYRE_C,
    SEAT_E,
    SEAT_F,
    RATTLE,
    k_front("k_front"),
    K_REAR,
    c_front("c_front"),
    C_REAR,
    b_front("b_front"),
    B_REAR,
    ARB_FRONT,
    ARB_REAR,
    K_SEAT,
    C_SEAT,
];

impl Family {
    /// Every parameter of the family, vehicle keys first, in file order.
    pub fn parameters(self) -> &'static [ParamSpec] {
        match self {
            Family::Quarter => &QUARTER,
            Family::Half => &HALF,
            Family::Full => &FULL,
            Family::FullSeat => &FULL_SEAT,
        }
    }

    /// The parameter a family calls `name`, if it has one.
    pub fn spec(self, name: &str) -> Option<&'static ParamSpec> {
        self.parameters().iter().find(|p| p.name == name)
    }

    /// The spec of a parameter in this family, if it has it.
    pub fn spec_of(self, parameter: Parameter) -> Option<&'static ParamSpec> {
        self.parameters().iter().find(|p| p.parameter == parameter)
    }

    /// The default bounds of parameter `name` as a design variable: SPEC §8's for element
    /// parameters, `None` for a vehicle key (bounds must be given) or an unknown name.
    pub fn default_bounds(self, name: &str) -> Option<(f64, f64)> {
        self.spec(name).and_then(|p| p.bounds)
    }

    /// The parameters' keys, comma-separated (for messages).
    pub fn parameter_list(self) -> String {
        self.parameters().iter().map(|p| p.name).collect::<Vec<_>>().join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_family_table_names_each_parameter_once_within_its_range() {
        for f in Family::ALL {
            let ps = f.parameters();
            for (i, p) in ps.iter().enumerate() {
                assert!(ps[..i].iter().all(|q| q.name != p.name && q.parameter != p.parameter));
                assert!(p.range.0 <= p.default && p.default <= p.range.1, "{f} {}", p.name);
                if let Some((lo, hi)) = p.bounds {
                    assert!(p.range.0 <= lo && lo <= hi && hi <= p.range.1, "{f} {}", p.name);
                }
                assert_eq!(p.bounds.is_some(), p.kind == ParamKind::Suspension);
            }
            // Vehicle keys first.
            let first = ps.iter().position(|p| p.kind == ParamKind::Suspension).unwrap();
            assert!(ps[first..].iter().all(|p| p.kind == ParamKind::Suspension));
        }
        assert_eq!(FULL_SEAT.len(), Parameter::COUNT);
    }

    #[test]
    fn the_derived_defaults_are_the_papers_car_shared_out() {
        // m_s·b/(2(a+b)) = 2160·1.156/(2·2.68) = 465.8507… kg.
        assert!((QUARTER_SPRUNG_MASS - 465.850_746_268_656_7).abs() < 1e-12);
        assert_eq!(Family::Half.spec("sprung_mass").unwrap().default, 1080.0);
        assert_eq!(Family::Half.spec("pitch_inertia").unwrap().default, 2070.0);
        assert_eq!(Family::Quarter.spec("wheel_mass").unwrap().default, 85.0);
        assert_eq!(Family::Quarter.default_bounds("k"), Some((75_000.0, 100_000.0)));
        assert_eq!(Family::Quarter.default_bounds("c"), Some((875.0, 3000.0)));
        assert_eq!(Family::Full.default_bounds("b_rear"), Some((0.0, 500.0)));
        assert_eq!(Family::FullSeat.default_bounds("k_arb_front"), Some((0.0, 60_000.0)));
        assert_eq!(Family::FullSeat.default_bounds("sprung_mass"), None);
        assert_eq!(Family::Half.spec("k_arb_front"), None);
    }
}
