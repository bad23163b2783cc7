//! What a simulation reports: linear outputs `y = c·x + d_r·r + d_v·ṙ` of the state and
//! the road inputs, and the names of the full car's fifteen ride outputs (SPEC §3).
//!
//! Every ride quantity is such an output: an acceleration is a row of `[A | B_r | B_v]`, a
//! velocity picks a state, a suspension deflection is the element's deflection row `gᵀ q`,
//! and a tyre force is `k_t (r − z) + c_t (ṙ − ż)`. [`RideOutput`] names the full car's
//! outputs; no other place addresses them by position.

use std::fmt;

use crate::elements::Mechanism;
use crate::linear::{row, Mat};
use crate::names::{coord, Metric};

/// A wheel of the full car, in the order of SPEC §1: 1 front right, 2 front left, 3 rear
/// right, 4 rear left.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Wheel {
    /// Wheel 1.
    FrontRight,
    /// Wheel 2.
    FrontLeft,
    /// Wheel 3.
    RearRight,
    /// Wheel 4.
    RearLeft,
}

impl Wheel {
    /// All four, in order 1..4.
    pub const ALL: [Wheel; 4] =
        [Wheel::FrontRight, Wheel::FrontLeft, Wheel::RearRight, Wheel::RearLeft];

    /// 0..3, the position of the wheel's coordinate, tyre, suspension and road input.
    pub fn index(self) -> usize {
        self as usize
    }

    /// 1..4, the wheel's number in SPEC §1 and in file columns (`TF1`).
    pub fn number(self) -> usize {
        self as usize + 1
    }

    /// `FR`, `FL`, `RR`, `RL`.
    pub fn label(self) -> &'static str {
        ["FR", "FL", "RR", "RL"][self as usize]
    }

    /// Whether it is a front wheel.
    pub fn is_front(self) -> bool {
        self.index() < 2
    }
}

/// One of the full car's fifteen ride outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RideOutput {
    /// Seat acceleration z̈p, m/s².
    SeatAcc,
    /// Body pitch acceleration θ̈, rad/s².
    PitchAcc,
    /// Body roll acceleration φ̈, rad/s².
    RollAcc,
    /// Dynamic tyre force `k_t (r_i − z_i) + c_t (ṙ_i − ż_i)`, N.
    TyreForce(Wheel),
    /// Wheel velocity ż_i, m/s.
    WheelVel(Wheel),
    /// Suspension deflection `u_i − z_i`, m.
    SuspDefl(Wheel),
}

/// Number of ride outputs of the full car.
pub const RIDE_OUTPUTS: usize = 15;

impl RideOutput {
    /// All fifteen, in the simulator's order: SA, PA, RA, TF1..4, TV1..4, SD1..4.
    pub const ALL: [RideOutput; RIDE_OUTPUTS] = {
        use RideOutput::*;
        use Wheel::*;
        [
            SeatAcc,
            PitchAcc,
            RollAcc,
            TyreForce(FrontRight),
            TyreForce(FrontLeft),
            TyreForce(RearRight),
            TyreForce(RearLeft),
            WheelVel(FrontRight),
            WheelVel(FrontLeft),
            WheelVel(RearRight),
            WheelVel(RearLeft),
            SuspDefl(FrontRight),
            SuspDefl(FrontLeft),
            SuspDefl(RearRight),
            SuspDefl(RearLeft),
        ]
    };

    /// Its position in [`Self::ALL`] (and in every per-output array).
    pub fn index(self) -> usize {
        match self {
            RideOutput::SeatAcc => 0,
            RideOutput::PitchAcc => 1,
            RideOutput::RollAcc => 2,
            RideOutput::TyreForce(w) => 3 + w.index(),
            RideOutput::WheelVel(w) => 7 + w.index(),
            RideOutput::SuspDefl(w) => 11 + w.index(),
        }
    }

    /// The metric it contributes to (SPEC §3).
    pub fn metric(self) -> Metric {
        match self {
            RideOutput::SeatAcc => Metric::SeatAcceleration,
            RideOutput::PitchAcc => Metric::PitchAcceleration,
            RideOutput::RollAcc => Metric::RollAcceleration,
            RideOutput::TyreForce(_) => Metric::TyreForce,
            RideOutput::WheelVel(_) => Metric::WheelVelocity,
            RideOutput::SuspDefl(_) => Metric::SuspensionDeflection,
        }
    }

    /// The wheel of a per-wheel output.
    pub fn wheel(self) -> Option<Wheel> {
        match self {
            RideOutput::TyreForce(w) | RideOutput::WheelVel(w) | RideOutput::SuspDefl(w) => Some(w),
            _ => None,
        }
    }

    /// The outputs of one metric: one for SA, PA, RA; the four wheels' for TF, TV, SD.
    pub fn of(m: Metric) -> impl Iterator<Item = RideOutput> {
        Self::ALL.into_iter().filter(move |o| o.metric() == m)
    }

    /// The column name in files: `SA`, `PA`, `RA`, `TF1` … `SD4`.
    pub fn code(self) -> String {
        match self.wheel() {
            None => self.metric().code().to_string(),
            Some(w) => format!("{}{}", self.metric().code(), w.number()),
        }
    }

    /// What the simulator computes for it on the full car.
    pub fn output(self) -> Output {
        match self {
            RideOutput::SeatAcc => Output::Acceleration(coord::SEAT),
            RideOutput::PitchAcc => Output::Acceleration(coord::PITCH),
            RideOutput::RollAcc => Output::Acceleration(coord::ROLL),
            RideOutput::TyreForce(w) => Output::TyreForce(w.index()),
            RideOutput::WheelVel(w) => Output::Velocity(coord::WHEEL + w.index()),
            RideOutput::SuspDefl(w) => Output::Deflection(w.index()),
        }
    }
}

impl fmt::Display for RideOutput {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.code())
    }
}

/// A linear output of a mechanism, by what it measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    /// Acceleration q̈_j of coordinate `j`.
    Acceleration(usize),
    /// Velocity q̇_j of coordinate `j`.
    Velocity(usize),
    /// Displacement q_j of coordinate `j`.
    Displacement(usize),
    /// Deflection (upper − lower) of spring–damper `s`.
    Deflection(usize),
    /// Dynamic force of tyre `t`, positive in compression.
    TyreForce(usize),
}

/// One linear output `y = c·x + d_r·r + d_v·ṙ` of a state of `S` entries and `W` road
/// inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearOutput<const S: usize, const W: usize> {
    /// Coefficients on the state x = [q; q̇].
    pub c: [f64; S],
    /// Coefficients on the road displacements r.
    pub d_r: [f64; W],
    /// Coefficients on the road velocities ṙ.
    pub d_v: [f64; W],
    /// `c'` with `y_h = c'·ė` for the homogeneous part (`ė = A e`), where it is known
    /// without inverting A: a velocity is a position entry of ė, an acceleration a velocity
    /// entry. Used for a second, tighter decay bound on fast outputs.
    pub rate: Option<[f64; S]>,
}

impl<const S: usize, const W: usize> LinearOutput<S, W> {
    /// The zero output (a placeholder before an array of outputs is filled).
    pub const ZERO: Self = Self { c: [0.0; S], d_r: [0.0; W], d_v: [0.0; W], rate: None };

    /// The output `o` of `mech`, whose first-order form is `ẋ = A x + B_r r + B_v ṙ`.
    #[inline(always)]
    pub(crate) fn new(
        o: Output,
        mech: &Mechanism,
        a: &Mat<S, S>,
        b_r: &Mat<S, W>,
        b_v: &Mat<S, W>,
    ) -> Self {
        let n = S / 2;
        let mut out = Self { c: [0.0; S], d_r: [0.0; W], d_v: [0.0; W], rate: None };
        match o {
            Output::Acceleration(j) => {
                let mut rate = [0.0; S];
                rate[n + j] = 1.0;
                out = Self {
                    c: row(a, n + j),
                    d_r: row(b_r, n + j),
                    d_v: row(b_v, n + j),
                    rate: Some(rate),
                };
            }
            Output::Velocity(j) => {
                out.c[n + j] = 1.0;
                let mut rate = [0.0; S];
                rate[j] = 1.0;
                out.rate = Some(rate);
            }
            Output::Displacement(j) => out.c[j] = 1.0,
            Output::Deflection(s) => {
                mech.springs[s].deflection_into(&mut out.c[..n]);
            }
            Output::TyreForce(t) => {
                let tyre = &mech.tyres[t];
                out.c[tyre.wheel] = -tyre.stiffness;
                out.c[n + tyre.wheel] = -tyre.damping;
                out.d_r[tyre.road] = tyre.stiffness;
                out.d_v[tyre.road] = tyre.damping;
            }
        }
        out
    }

    /// The value at state `x` and road `r`, `ṙ`.
    pub fn eval(&self, x: &[f64; S], r: &[f64; W], rd: &[f64; W]) -> f64 {
        let mut y = crate::linear::dot(&self.c, x);
        for i in 0..W {
            y += self.d_r[i] * r[i] + self.d_v[i] * rd[i];
        }
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ride_outputs_are_indexed_in_order_and_named_as_in_files() {
        for (k, o) in RideOutput::ALL.iter().enumerate() {
            assert_eq!(o.index(), k);
        }
        let codes: Vec<String> = RideOutput::ALL.iter().map(|o| o.code()).collect();
        assert_eq!(codes.join(","), "SA,PA,RA,TF1,TF2,TF3,TF4,TV1,TV2,TV3,TV4,SD1,SD2,SD3,SD4");
        assert_eq!(RideOutput::of(Metric::TyreForce).count(), 4);
        assert_eq!(
            RideOutput::of(Metric::SeatAcceleration).collect::<Vec<_>>(),
            [RideOutput::SeatAcc]
        );
    }
}
