//! A model as elements ([`crate::elements`]): for every family the same construction, its
//! parts present where the family has them.
//!
//! Coordinates: body heave z (mass m_s), pitch θ (I_x), roll φ (I_y), the wheels
//! (m1…m4, the quarter car's `wheel_mass`), the seat zp (m_p). Wheel i's strut joins the
//! body point `u_i = z + l_i θ + s_i φ` (FR, FL, RR, RL at `(a, d/2)`, `(a, −d/2)`,
//! `(−b, d/2)`, `(−b, −d/2)`; the half car's front and rear at `l = a`, `−b`; the quarter
//! car's body itself) to the wheel: a spring–damper (k, c of its axle) and, where its
//! inertance b is not zero, an inerter beside it. Each wheel's tyre stands on road input i.
//! The seat's spring–damper joins `u_p` at `(f, e)` to the seat. An axle's anti-roll bar,
//! where its roll stiffness is not zero, joins the right and left struts' deflections.
//! Springs 0…n−1 are the struts, spring n the seat's; tyre i is wheel i's.

use std::borrow::Cow;

use crate::elements::{AntiRollBar, Coordinate, Inerter, Mechanism, Point, SpringDamper, Tyre};
use crate::model::{Axle, Family, Model, Parameter, MAX_WHEELS};

/// The struts' and tyres' names by family, wheel by wheel.
fn names(
    family: Family,
) -> (&'static [&'static str], &'static [&'static str], &'static [&'static str]) {
    match family {
        Family::Quarter => (&["suspension"], &["tyre"], &["inerter"]),
        Family::Half => (
            &["suspension front", "suspension rear"],
            &["tyre front", "tyre rear"],
            &["inerter front", "inerter rear"],
        ),
        _ => (
            &["suspension FR", "suspension FL", "suspension RR", "suspension RL"],
            &["tyre FR", "tyre FL", "tyre RR", "tyre RL"],
            &["inerter FR", "inerter FL", "inerter RR", "inerter RL"],
        ),
    }
}

impl Model {
    /// The longitudinal and lateral offsets `(l, s)` of the struts' body points, m, wheel
    /// by wheel (the first [`Family::wheels`] entries).
    pub fn strut_points(&self) -> [(f64, f64); MAX_WHEELS] {
        use Parameter::*;
        let (a, b) = (self.v(FrontAxle), self.v(RearAxle));
        match self.family {
            Family::Quarter => [(0.0, 0.0); MAX_WHEELS],
            Family::Half => [(a, 0.0), (-b, 0.0), (0.0, 0.0), (0.0, 0.0)],
            _ => {
                let h = self.v(TrackWidth) / 2.0;
                [(a, h), (a, -h), (-b, h), (-b, -h)]
            }
        }
    }

    /// A value of the axle's: `front` or `rear`.
    fn of_axle(&self, axle: Axle, front: Parameter, rear: Parameter) -> f64 {
        self.v(if axle == Axle::Front { front } else { rear })
    }

    /// The model as elements (see the module's docs). The values are not checked here
    /// ([`Model::validate`]).
    pub fn mechanism(&self) -> Mechanism {
        use Parameter::*;
        let f = self.family;
        let (n, first) = (f.wheels(), f.first_wheel());
        let mut coordinates = Vec::with_capacity(f.dof());
        let mut push = |name: &'static str, inertia: f64| {
            coordinates.push(Coordinate { name: Cow::Borrowed(name), inertia })
        };
        let names_of = f.coordinate_names();
        push(names_of[0], self.v(SprungMass));
        if f.has_pitch() {
            push(names_of[1], self.v(PitchInertia));
        }
        if f.has_roll() {
            push(names_of[2], self.v(RollInertia));
        }
        for i in 0..n {
            push(names_of[first + i], self.of_axle(f.axle(i), FrontWheelMass, RearWheelMass));
        }
        if f.has_seat() {
            push(names_of[first + n], self.v(SeatMass));
        }
        let body = |l: f64, s: f64| match f {
            Family::Quarter => Point::coordinate(0),
            Family::Half => Point::on_beam(0, 1, l),
            _ => Point::on_body(0, 1, 2, l, s),
        };
        let (struts, tyre_names, inerter_names) = names(f);
        let mut springs = Vec::with_capacity(n + 1);
        let mut tyres = Vec::with_capacity(n);
        let mut inerters = Vec::new();
        for (i, &(l, s)) in self.strut_points()[..n].iter().enumerate() {
            let axle = f.axle(i);
            springs.push(SpringDamper {
                name: Cow::Borrowed(struts[i]),
                upper: body(l, s),
                lower: Point::coordinate(first + i),
                stiffness: self.of_axle(axle, FrontStiffness, RearStiffness),
                damping: self.of_axle(axle, FrontDamping, RearDamping),
            });
            tyres.push(Tyre {
                name: Cow::Borrowed(tyre_names[i]),
                wheel: first + i,
                road: i,
                stiffness: self.v(TyreStiffness),
                damping: self.v(TyreDamping),
            });
            let inertance = self.of_axle(axle, FrontInertance, RearInertance);
            if inertance != 0.0 {
                inerters.push(Inerter {
                    name: Cow::Borrowed(inerter_names[i]),
                    upper: body(l, s),
                    lower: Point::coordinate(first + i),
                    inertance,
                });
            }
        }
        if f.has_seat() {
            springs.push(SpringDamper {
                name: "seat".into(),
                upper: body(self.v(SeatLongitudinalOffset), self.v(SeatLateralOffset)),
                lower: Point::coordinate(first + n),
                stiffness: self.v(SeatStiffness),
                damping: self.v(SeatDamping),
            });
        }
        let mut bars = Vec::new();
        if f.has_roll() {
            for (name, right, stiffness) in [
                ("anti-roll bar front", 0, self.v(FrontAntiRoll)),
                ("anti-roll bar rear", 2, self.v(RearAntiRoll)),
            ] {
                if stiffness != 0.0 {
                    bars.push(AntiRollBar {
                        name: name.into(),
                        right,
                        left: right + 1,
                        roll_stiffness: stiffness,
                        track: self.v(TrackWidth),
                    });
                }
            }
        }
        Mechanism { coordinates, springs, tyres, inerters, bars }
    }
}
