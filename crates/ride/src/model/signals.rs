//! What a family's model reports, by type: its outputs ([`Signal`]: an acceleration, a
//! wheel's tyre force, velocity or strut deflection), its peak metrics ([`PeakMetric`],
//! SPEC §3 and the body acceleration `BA`) and its stochastic metrics ([`RmsMetric`],
//! SPEC §7 with `rms_BA` and `aw_BA`, then the road-holding, rattle-space and energy
//! metrics `P_LO`, `N_SD`, `P_D`). Codes are for files and flags only.

use serde::{Deserialize, Serialize};

use crate::names::Metric;
use crate::outputs::Output;
use crate::spectral::StochasticMetric;

/// One output of a family's model. Wheels are numbered from 0 in the family's order
/// ([`super::Family::wheel_labels`]); in codes from 1 (`TF1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Signal {
    /// Seat acceleration z̈p, m/s².
    SeatAcc,
    /// Body pitch acceleration θ̈, rad/s².
    PitchAcc,
    /// Body roll acceleration φ̈, rad/s².
    RollAcc,
    /// Dynamic tyre force `k_t (r_i − z_i) + c_t (ṙ_i − ż_i)` of wheel i, N.
    TyreForce(u8),
    /// Wheel velocity ż_i, m/s.
    WheelVel(u8),
    /// Strut deflection `δ_i = u_i − z_i` of wheel i, m.
    SuspDefl(u8),
    /// Body heave acceleration z̈ at the centre of gravity, m/s².
    BodyAcc,
    /// Seat strut deflection `u_p − z_p`, m.
    SeatDefl,
}

impl Signal {
    /// The column name in files: `SA`, `PA`, `RA`, `TF1` …, `SD1` …, `BA`, `SDp`.
    pub fn code(self) -> String {
        match self {
            Signal::TyreForce(i) => format!("TF{}", i + 1),
            Signal::WheelVel(i) => format!("TV{}", i + 1),
            Signal::SuspDefl(i) => format!("SD{}", i + 1),
            Signal::SeatAcc => "SA".into(),
            Signal::PitchAcc => "PA".into(),
            Signal::RollAcc => "RA".into(),
            Signal::BodyAcc => "BA".into(),
            Signal::SeatDefl => "SDp".into(),
        }
    }

    /// The peak metric it contributes to, if any.
    pub fn metric(self) -> Option<PeakMetric> {
        Some(match self {
            Signal::SeatAcc => PeakMetric::SeatAcceleration,
            Signal::PitchAcc => PeakMetric::PitchAcceleration,
            Signal::RollAcc => PeakMetric::RollAcceleration,
            Signal::TyreForce(_) => PeakMetric::TyreForce,
            Signal::WheelVel(_) => PeakMetric::WheelVelocity,
            Signal::SuspDefl(_) => PeakMetric::SuspensionDeflection,
            Signal::BodyAcc => PeakMetric::BodyAcceleration,
            Signal::SeatDefl => return None,
        })
    }

    /// The wheel of a per-wheel output.
    pub fn wheel(self) -> Option<usize> {
        match self {
            Signal::TyreForce(i) | Signal::WheelVel(i) | Signal::SuspDefl(i) => Some(i as usize),
            _ => None,
        }
    }

    /// What the simulator computes for it, on a model whose wheels' coordinates start at
    /// `first_wheel` (heave 0, pitch 1, roll 2), whose seat is coordinate `seat` and whose
    /// springs are the `wheels` struts, then the seat's.
    pub(crate) fn output(self, first_wheel: usize, wheels: usize, seat: usize) -> Output {
        match self {
            Signal::SeatAcc => Output::Acceleration(seat),
            Signal::PitchAcc => Output::Acceleration(1),
            Signal::RollAcc => Output::Acceleration(2),
            Signal::BodyAcc => Output::Acceleration(0),
            Signal::TyreForce(i) => Output::TyreForce(i as usize),
            Signal::WheelVel(i) => Output::Velocity(first_wheel + i as usize),
            Signal::SuspDefl(i) => Output::Deflection(i as usize),
            Signal::SeatDefl => Output::Deflection(wheels),
        }
    }
}

/// A peak ride metric: the maximum absolute value over continuous time (SPEC §3), summed
/// over the model's wheels for the safety metrics; `BA` the body's heave acceleration at its
/// centre of gravity (SPEC §8). In files and flags by its code.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum PeakMetric {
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
    /// Body heave acceleration BA at the centre of gravity, m/s².
    #[serde(rename = "BA")]
    BodyAcceleration,
}

impl PeakMetric {
    /// Every peak metric, in file order: SA PA RA TF TV SD BA.
    pub const ALL: [PeakMetric; 7] = [
        PeakMetric::SeatAcceleration,
        PeakMetric::PitchAcceleration,
        PeakMetric::RollAcceleration,
        PeakMetric::TyreForce,
        PeakMetric::WheelVelocity,
        PeakMetric::SuspensionDeflection,
        PeakMetric::BodyAcceleration,
    ];

    /// The code used in files and flags.
    pub fn code(self) -> &'static str {
        ["SA", "PA", "RA", "TF", "TV", "SD", "BA"][self as usize]
    }

    /// The metric of a code (case-insensitive, as [`Metric::from_code`]).
    pub fn from_code(code: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.code().eq_ignore_ascii_case(code))
    }

    /// SI unit.
    pub fn unit(self) -> &'static str {
        ["m/s²", "rad/s²", "rad/s²", "N", "m/s", "m", "m/s²"][self as usize]
    }

    /// A readable name.
    pub fn name(self) -> &'static str {
        match self {
            PeakMetric::BodyAcceleration => "body heave acceleration",
            m => m.paper().expect("one of the paper's six").name(),
        }
    }

    /// Whether it belongs to ride comfort (the accelerations).
    pub fn is_comfort(self) -> bool {
        !matches!(
            self,
            PeakMetric::TyreForce | PeakMetric::WheelVelocity | PeakMetric::SuspensionDeflection
        )
    }

    /// The paper's metric of the same code, for the six it has.
    pub fn paper(self) -> Option<Metric> {
        Metric::ALL.get(self as usize).copied()
    }
}

impl From<Metric> for PeakMetric {
    fn from(m: Metric) -> Self {
        Self::ALL[m as usize]
    }
}

/// A stochastic ride metric on a random road (SPEC §7, and `aw_BA`, `rms_BA` of SPEC §8):
/// RMS values of the response, weighted by ISO 2631-1 where the code starts with `aw`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum RmsMetric {
    /// `aw_SA`: Wk-weighted RMS seat acceleration, m/s².
    #[serde(rename = "aw_SA")]
    WeightedSeat,
    /// `aw_PA`: We-weighted RMS pitch acceleration, rad/s².
    #[serde(rename = "aw_PA")]
    WeightedPitch,
    /// `aw_RA`: We-weighted RMS roll acceleration, rad/s².
    #[serde(rename = "aw_RA")]
    WeightedRoll,
    /// `av`: the comfort total `√(aw² + (0.40·aw_PA)² + (0.63·aw_RA)²)`, `aw` the seat's
    /// where the model has a seat, else the body's; the pitch and roll terms where it has
    /// them, m/s².
    #[serde(rename = "av")]
    ComfortTotal,
    /// `rms_SA`, m/s².
    #[serde(rename = "rms_SA")]
    Seat,
    /// `rms_PA`, rad/s².
    #[serde(rename = "rms_PA")]
    Pitch,
    /// `rms_RA`, rad/s².
    #[serde(rename = "rms_RA")]
    Roll,
    /// `rms_TF`: RMS dynamic tyre force of the worst wheel, N.
    #[serde(rename = "rms_TF")]
    TyreForce,
    /// `rms_TV`: RMS wheel velocity of the worst wheel, m/s.
    #[serde(rename = "rms_TV")]
    WheelVelocity,
    /// `rms_SD`: RMS strut deflection of the worst wheel, m.
    #[serde(rename = "rms_SD")]
    SuspensionDeflection,
    /// `aw_BA`: Wk-weighted RMS body heave acceleration at the centre of gravity, m/s².
    #[serde(rename = "aw_BA")]
    WeightedBody,
    /// `rms_BA`: RMS body heave acceleration, m/s².
    #[serde(rename = "rms_BA")]
    Body,
    /// `P_LO`: the probability that the worst wheel's tyre has lifted off, the largest over
    /// the wheels of `Φ(−F_s,i/σ_TF,i)` (F_s,i its static load, σ_TF,i the RMS of its
    /// dynamic tyre force, Φ the standard normal CDF), 1.
    #[serde(rename = "P_LO")]
    LiftOffProbability,
    /// `N_SD`: the expected rate at which the worst wheel's strut leaves `±s`, the largest
    /// over the wheels of `(1/π)·(σ'_SD,i/σ_SD,i)·exp(−s²/(2σ²_SD,i))` (Rice's formula; s
    /// the model's `rattle_space`), 1/s.
    #[serde(rename = "N_SD")]
    RattleExceedanceRate,
    /// `P_D`: the mean power dissipated by the suspension and seat dampers,
    /// `Σ c_i·σ'²_δ,i` (tyre damping not included), W.
    #[serde(rename = "P_D")]
    DamperPower,
}

impl RmsMetric {
    /// Every stochastic metric, in file order: SPEC §7's ten, then `aw_BA`, `rms_BA`, then
    /// [`RmsMetric::HOLDING`].
    pub const ALL: [RmsMetric; 15] = {
        use RmsMetric::*;
        [
            WeightedSeat,
            WeightedPitch,
            WeightedRoll,
            ComfortTotal,
            Seat,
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
        ]
    };

    /// The road-holding, rattle-space and energy metrics, last in every family's list:
    /// `P_LO`, `N_SD`, `P_D`.
    pub const HOLDING: [RmsMetric; 3] =
        [RmsMetric::LiftOffProbability, RmsMetric::RattleExceedanceRate, RmsMetric::DamperPower];

    /// The code used in files and flags, e.g. `aw_SA`.
    pub fn code(self) -> &'static str {
        match self {
            RmsMetric::WeightedBody => "aw_BA",
            RmsMetric::Body => "rms_BA",
            RmsMetric::LiftOffProbability => "P_LO",
            RmsMetric::RattleExceedanceRate => "N_SD",
            RmsMetric::DamperPower => "P_D",
            m => m.paper().expect("one of SPEC §7's ten").code(),
        }
    }

    /// The metric of a code (exactly as written, as [`StochasticMetric::from_code`]).
    pub fn from_code(code: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.code() == code)
    }

    /// SI unit.
    pub fn unit(self) -> &'static str {
        match self {
            RmsMetric::WeightedBody | RmsMetric::Body => "m/s²",
            RmsMetric::LiftOffProbability => "1",
            RmsMetric::RattleExceedanceRate => "1/s",
            RmsMetric::DamperPower => "W",
            m => m.paper().expect("one of SPEC §7's ten").unit(),
        }
    }

    /// A readable name.
    pub fn name(self) -> &'static str {
        match self {
            RmsMetric::WeightedBody => "Wk-weighted RMS body acceleration",
            RmsMetric::Body => "RMS body acceleration",
            RmsMetric::LiftOffProbability => "probability of lift-off (worst wheel)",
            RmsMetric::RattleExceedanceRate => "rattle-space exceedance rate (worst wheel)",
            RmsMetric::DamperPower => "mean damper power",
            m => m.paper().expect("one of SPEC §7's ten").name(),
        }
    }

    /// Whether it belongs to ride comfort (the accelerations and `av`).
    pub fn is_comfort(self) -> bool {
        !matches!(
            self,
            RmsMetric::TyreForce
                | RmsMetric::WheelVelocity
                | RmsMetric::SuspensionDeflection
                | RmsMetric::LiftOffProbability
                | RmsMetric::RattleExceedanceRate
                | RmsMetric::DamperPower
        )
    }

    /// SPEC §7's metric of the same code, for the ten it has.
    pub fn paper(self) -> Option<StochasticMetric> {
        StochasticMetric::ALL.get(self as usize).copied()
    }
}

impl From<StochasticMetric> for RmsMetric {
    /// (SPEC §7's ten are the first ten, in their order.)
    fn from(m: StochasticMetric) -> Self {
        Self::ALL[StochasticMetric::ALL.iter().position(|x| *x == m).expect("one of the ten")]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_papers_codes_are_the_first_of_each_list_in_their_order() {
        for (k, m) in Metric::ALL.into_iter().enumerate() {
            assert_eq!(PeakMetric::from(m).code(), m.code());
            assert_eq!(PeakMetric::ALL[k].paper(), Some(m));
        }
        for (k, m) in StochasticMetric::ALL.into_iter().enumerate() {
            assert_eq!(RmsMetric::from(m).code(), m.code());
            assert_eq!(RmsMetric::ALL[k].paper(), Some(m));
        }
        assert_eq!(PeakMetric::BodyAcceleration.paper(), None);
        assert_eq!(RmsMetric::from_code("aw_BA"), Some(RmsMetric::WeightedBody));
        for m in RmsMetric::HOLDING {
            assert_eq!(RmsMetric::from_code(m.code()), Some(m));
            assert_eq!(m.paper(), None);
            assert!(!m.is_comfort());
        }
        assert_eq!(RmsMetric::ALL[12..], RmsMetric::HOLDING);
        assert_eq!(PeakMetric::from_code("ba"), Some(PeakMetric::BodyAcceleration));
    }
}
