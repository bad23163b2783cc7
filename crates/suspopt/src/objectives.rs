//! What a study minimises and constrains: the six ride metrics and the weighted sums SNC,
//! SNS (SPEC §5 step 4), parsed once from their codes (`SA`, `SNC`, `SD<=0.2`) into types.

use std::fmt;
use std::str::FromStr;

use ride::{Metric, RideMetrics};
use serde::{Deserialize, Serialize};

use crate::error::Error;

/// Scales s_q and weights w_q of the weighted sums.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Weighting {
    /// s_q per metric, the minima over the double-objective fronts.
    pub scales: RideMetrics,
    /// w_q per metric (default 1).
    pub weights: RideMetrics,
}

impl Weighting {
    fn sum(&self, m: &RideMetrics, comfort: bool) -> f64 {
        Metric::ALL
            .into_iter()
            .filter(|q| q.is_comfort() == comfort)
            .map(|q| self.weights.get(q) * m.get(q) / self.scales.get(q))
            .sum()
    }

    /// SNC = Σ_{SA,PA,RA} w_q f_q / s_q.
    pub fn snc(&self, m: &RideMetrics) -> f64 {
        self.sum(m, true)
    }

    /// SNS = Σ_{TF,TV,SD} w_q f_q / s_q.
    pub fn sns(&self, m: &RideMetrics) -> f64 {
        self.sum(m, false)
    }
}

/// One objective of a study; in files and flags by its code.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum Objective {
    /// A ride metric.
    Metric(Metric),
    /// The weighted comfort sum SNC.
    Snc,
    /// The weighted safety sum SNS.
    Sns,
}

impl Objective {
    /// Every code, for messages.
    pub const CODES: &'static str = "SA PA RA TF TV SD SNC SNS";

    /// The code used in files and flags.
    pub fn code(self) -> &'static str {
        match self {
            Objective::Metric(m) => m.code(),
            Objective::Snc => "SNC",
            Objective::Sns => "SNS",
        }
    }

    /// Whether it needs the scales s_q (SNC, SNS).
    pub fn is_weighted(self) -> bool {
        matches!(self, Objective::Snc | Objective::Sns)
    }

    /// The value for a design's metrics; a weighted sum without a weighting is NaN (the
    /// optimizer refuses NaN, and studies check for the weighting before they start).
    pub fn value(self, m: &RideMetrics, w: Option<&Weighting>) -> f64 {
        match self {
            Objective::Metric(q) => m.get(q),
            Objective::Snc => w.map_or(f64::NAN, |w| w.snc(m)),
            Objective::Sns => w.map_or(f64::NAN, |w| w.sns(m)),
        }
    }

    /// An axis label: code, name and unit.
    pub fn label(self) -> String {
        match self {
            Objective::Metric(m) => format!("{}: {} [{}]", m.code(), m.name(), m.unit()),
            Objective::Snc => "SNC: normalised comfort sum [–]".into(),
            Objective::Sns => "SNS: normalised safety sum [–]".into(),
        }
    }
}

impl FromStr for Objective {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        let t = s.trim();
        match t.to_ascii_uppercase().as_str() {
            "SNC" => Ok(Objective::Snc),
            "SNS" => Ok(Objective::Sns),
            _ => Metric::from_code(t).map(Objective::Metric).ok_or_else(|| {
                Error::input(format!("unknown objective {t:?}: expected one of {}", Self::CODES))
            }),
        }
    }
}

impl TryFrom<String> for Objective {
    type Error = Error;
    fn try_from(s: String) -> Result<Self, Error> {
        s.parse()
    }
}

impl From<Objective> for String {
    fn from(o: Objective) -> String {
        o.code().to_string()
    }
}

impl fmt::Display for Objective {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.code())
    }
}

/// An inequality constraint `objective <= bound` or `objective >= bound`, written
/// `SD<=0.2`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Constraint {
    /// What is constrained.
    pub objective: Objective,
    /// True for `<=`, false for `>=`.
    pub at_most: bool,
    /// The bound, in the objective's unit.
    pub bound: f64,
}

impl Constraint {
    /// `g ≤ 0` when satisfied.
    pub fn g(&self, v: f64) -> f64 {
        if self.at_most {
            v - self.bound
        } else {
            self.bound - v
        }
    }
}

impl FromStr for Constraint {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        let (lhs, rhs, at_most) = if let Some((a, b)) = s.split_once("<=") {
            (a, b, true)
        } else if let Some((a, b)) = s.split_once(">=") {
            (a, b, false)
        } else {
            return Err(Error::input(format!(
                "constraint {s:?}: expected METRIC<=VALUE or METRIC>=VALUE, e.g. 'SD<=0.2'"
            )));
        };
        if lhs.trim().is_empty() {
            return Err(Error::input(format!(
                "constraint {s:?}: no metric before the comparison (expected one of {})",
                Objective::CODES
            )));
        }
        let objective: Objective =
            lhs.parse().map_err(|e: Error| Error::input(format!("constraint {s:?}: {e}")))?;
        let bound: f64 = rhs.trim().parse().map_err(|_| {
            Error::input(format!("constraint {s:?}: the bound {:?} is not a number", rhs.trim()))
        })?;
        if !bound.is_finite() {
            return Err(Error::input(format!("constraint {s:?}: the bound must be finite")));
        }
        Ok(Self { objective, at_most, bound })
    }
}

impl TryFrom<String> for Constraint {
    type Error = Error;
    fn try_from(s: String) -> Result<Self, Error> {
        s.parse()
    }
}

impl From<Constraint> for String {
    fn from(c: Constraint) -> String {
        c.to_string()
    }
}

impl fmt::Display for Constraint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}{}", self.objective, if self.at_most { "<=" } else { ">=" }, self.bound)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip() {
        for code in ["SA", "PA", "RA", "TF", "TV", "SD", "SNC", "SNS"] {
            let o: Objective = code.parse().unwrap();
            assert_eq!(o.to_string(), code);
        }
        let c: Constraint = " SD <= 0.2".parse().unwrap();
        assert_eq!(c.to_string(), "SD<=0.2");
        assert_eq!(c.g(0.25), 0.25 - 0.2);
        let e = "<=0.2".parse::<Constraint>().unwrap_err().to_string();
        assert!(e.contains("no metric"), "{e}");
        assert!("SD<0.2".parse::<Constraint>().is_err());
    }

    #[test]
    fn weighted_sums_divide_by_the_scales() {
        let w = Weighting {
            scales: RideMetrics::from_array([2.0, 4.0, 8.0, 1.0, 1.0, 1.0]),
            weights: RideMetrics::from_array([1.0, 1.0, 2.0, 1.0, 0.5, 1.0]),
        };
        let m = RideMetrics::from_array([2.0, 2.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!(w.snc(&m), 1.0 + 0.5 + 0.5);
        assert_eq!(w.sns(&m), 3.0 + 2.0 + 5.0);
        assert!(Objective::Snc.value(&m, None).is_nan());
    }
}
