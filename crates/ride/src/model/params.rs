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

use crate::model::tables::{FULL, FULL_SEAT, HALF, QUARTER};
use crate::model::Family;

pub use crate::model::tables::{QUARTER_SPRUNG_MASS, RATTLE_SPACE, RATTLE_SPACE_RANGE};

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
