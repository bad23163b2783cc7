//! Every parameter of every family, as data: one static table per family
//! ([`Family::parameters`]) of [`ParamSpec`]s — the key as files spell it, its unit, whether
//! it is a `[vehicle]` key or a `[suspension]` element's, its default, its plausible range
//! and, for element parameters, its default bounds as a design variable.
//!
//! The defaults come from the paper's car (SPEC §1): the quarter car carries the share of the
//! sprung mass on one front wheel, `m_s·b/(2(a+b))`, on a front wheel's mass; the half car
//! half the body, `m_s/2` and `I_x/2`, on a front and a rear wheel. The suspension defaults
//! are design W's values (the quarter car's `k`, `c` the front ones); inerters and anti-roll
//! bars default to 0, so every family's default model is its reference design W.

/// A model parameter by what it is, whatever the family calls it (the quarter car's `k` is
/// [`Parameter::FrontStiffness`], its `wheel_mass` [`Parameter::FrontWheelMass`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[allow(missing_docs)]
pub enum Parameter {
    TrackWidth,
    FrontAxle,
    RearAxle,
    SprungMass,
    PitchInertia,
    RollInertia,
    SeatMass,
    FrontWheelMass,
    RearWheelMass,
    TyreStiffness,
    TyreDamping,
    SeatLateralOffset,
    SeatLongitudinalOffset,
    RattleSpace,
    FrontStiffness,
    RearStiffness,
    FrontDamping,
    RearDamping,
    FrontInertance,
    RearInertance,
    FrontAntiRoll,
    RearAntiRoll,
    SeatStiffness,
    SeatDamping,
}

impl Parameter {
    /// How many there are.
    pub const COUNT: usize = 24;
}

/// Whether a parameter describes the vehicle (`[vehicle]`) or a suspension element
/// (`[suspension]`, whose values make a model's reference design W).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ParamKind {
    /// A fixed parameter of the vehicle (a mass, a length, the tyre).
    Vehicle,
    /// A suspension element's parameter (a spring, damper, inerter or anti-roll bar).
    Suspension,
}

impl ParamKind {
    /// The config section that holds it: `vehicle` or `suspension`.
    pub fn section(self) -> &'static str {
        match self {
            ParamKind::Vehicle => "vehicle",
            ParamKind::Suspension => "suspension",
        }
    }
}

/// One parameter of a family's table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSpec {
    /// What it is.
    pub parameter: Parameter,
    /// The key as files and flags spell it, e.g. `k_front`, `sprung_mass`.
    pub name: &'static str,
    /// Vehicle or suspension.
    pub kind: ParamKind,
    /// SI unit.
    pub unit: &'static str,
    /// The default value (SPEC §8).
    pub default: f64,
    /// The physically plausible range `[lower, upper]` every value is checked against.
    pub range: (f64, f64),
    /// The default bounds when it is a design variable; `None` for a vehicle key, whose
    /// bounds must be given.
    pub bounds: Option<(f64, f64)>,
    /// What it means, with the paper's symbol.
    pub meaning: &'static str,
}

/// Inertance of an inerter, kg: plausible range and default design bounds.
pub const INERTANCE_RANGE: (f64, f64) = (0.0, 1e4);
/// Default bounds of an inertance as a design variable, kg.
pub const INERTANCE_BOUNDS: (f64, f64) = (0.0, 500.0);
/// Roll stiffness of an anti-roll bar, N·m/rad: plausible range.
pub const ANTI_ROLL_RANGE: (f64, f64) = (0.0, 1e6);
/// Default bounds of an anti-roll bar's roll stiffness as a design variable, N·m/rad.
pub const ANTI_ROLL_BOUNDS: (f64, f64) = (0.0, 60_000.0);
