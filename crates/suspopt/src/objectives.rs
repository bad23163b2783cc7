//! What a study minimises and constrains, parsed once from its codes into types.
//!
//! A code names a quantity — a peak metric (`SA` … `SD`, `BA`), a stochastic metric on a
//! random road (`aw_SA` … `rms_SD`, `aw_BA`, `rms_BA`, and the road-holding `P_LO`, `N_SD`,
//! `P_D`), or a weighted sum `SNC`, `SNS` of the paper's six peak metrics — each model has
//! its own codes ([`ride::model::Family::peak_metrics`]), checked when a plan is resolved —
//! and, after an `@`, where it is taken: `SA@laden` in one
//! scenario, `SA@max` / `SA@mean` over all of them (the mean weighted by each scenario's
//! `weight`), or `aw_SA@iso8608:C` on a road of its own (any `--road` spelling: the
//! study's vehicle on that road). A bare code is taken in the study's only scenario.
//! Constraints are `CODE<=VALUE` or `CODE>=VALUE`.

use std::fmt;
use std::str::FromStr;

use ride::model::{PeakMetric, RmsMetric};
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
    fn sum(&self, m: impl Fn(Metric) -> f64, comfort: bool) -> f64 {
        Metric::ALL
            .into_iter()
            .filter(|q| q.is_comfort() == comfort)
            .map(|q| self.weights.get(q) * m(q) / self.scales.get(q))
            .sum()
    }

    /// SNC = Σ_{SA,PA,RA} w_q f_q / s_q, with `m` each metric's value f_q.
    pub fn snc(&self, m: impl Fn(Metric) -> f64) -> f64 {
        self.sum(m, true)
    }

    /// SNS = Σ_{TF,TV,SD} w_q f_q / s_q, with `m` each metric's value f_q.
    pub fn sns(&self, m: impl Fn(Metric) -> f64) -> f64 {
        self.sum(m, false)
    }
}

/// What is measured of a design in one scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Quantity {
    /// A peak metric on a road of a given shape.
    Peak(PeakMetric),
    /// A stochastic metric on a random road.
    Stochastic(RmsMetric),
    /// The weighted comfort sum SNC of the peak metrics.
    Snc,
    /// The weighted safety sum SNS of the peak metrics.
    Sns,
}

impl Quantity {
    /// Every code, for messages.
    pub const CODES: &'static str = "SA PA RA TF TV SD BA SNC SNS (peak, on a step, bumps or profile road), aw_SA aw_PA aw_RA av rms_SA rms_PA rms_RA rms_TF rms_TV rms_SD aw_BA rms_BA P_LO N_SD P_D (on a random road); each model has its own";

    /// Its code.
    pub fn code(self) -> &'static str {
        match self {
            Quantity::Peak(m) => m.code(),
            Quantity::Stochastic(m) => m.code(),
            Quantity::Snc => "SNC",
            Quantity::Sns => "SNS",
        }
    }

    /// Its unit.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Peak(m) => m.unit(),
            Quantity::Stochastic(m) => m.unit(),
            Quantity::Snc | Quantity::Sns => "–",
        }
    }

    /// A readable name.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Peak(m) => m.name(),
            Quantity::Stochastic(m) => m.name(),
            Quantity::Snc => "normalised comfort sum",
            Quantity::Sns => "normalised safety sum",
        }
    }

    /// Whether it needs the scales s_q (SNC, SNS).
    pub fn is_weighted(self) -> bool {
        matches!(self, Quantity::Snc | Quantity::Sns)
    }

    /// Whether it is measured on a random road (else on a road of a given shape).
    pub fn is_stochastic(self) -> bool {
        matches!(self, Quantity::Stochastic(_))
    }

    /// Whether it is a comfort quantity (else safety).
    pub fn is_comfort(self) -> bool {
        match self {
            Quantity::Peak(m) => m.is_comfort(),
            Quantity::Stochastic(m) => m.is_comfort(),
            Quantity::Snc => true,
            Quantity::Sns => false,
        }
    }
}

impl FromStr for Quantity {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        let t = s.trim();
        if let Some(m) = RmsMetric::from_code(t) {
            return Ok(Quantity::Stochastic(m));
        }
        match t.to_ascii_uppercase().as_str() {
            "SNC" => Ok(Quantity::Snc),
            "SNS" => Ok(Quantity::Sns),
            _ => PeakMetric::from_code(t).map(Quantity::Peak).ok_or_else(|| {
                Error::input(format!("unknown metric {t:?}: expected one of {}", Self::CODES))
            }),
        }
    }
}

/// Where a quantity is taken.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum At {
    /// The study's only scenario (a bare code).
    Only,
    /// A named scenario, or a road spelling for a scenario of its own.
    Named(String),
    /// The largest value over the scenarios.
    Max,
    /// The mean over the scenarios, weighted by their weights.
    Mean,
}

/// One objective (or constrained or reported value) of a study; in files and flags by its
/// code, e.g. `SA`, `SA@laden`, `TF@max`, `aw_SA@iso8608:C`.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Objective {
    /// What.
    pub quantity: Quantity,
    /// Where.
    pub at: At,
}

impl Objective {
    /// A bare quantity, taken in the only scenario.
    pub fn only(quantity: Quantity) -> Self {
        Self { quantity, at: At::Only }
    }

    /// A peak metric in the only scenario.
    pub fn metric(m: Metric) -> Self {
        Self::only(Quantity::Peak(m.into()))
    }

    /// The quantity in scenario `name`.
    pub fn in_scenario(quantity: Quantity, name: &str) -> Self {
        Self { quantity, at: At::Named(name.to_string()) }
    }

    /// The code used in files and flags.
    pub fn code(&self) -> String {
        let q = self.quantity.code();
        match &self.at {
            At::Only => q.to_string(),
            At::Named(n) => format!("{q}@{n}"),
            At::Max => format!("{q}@max"),
            At::Mean => format!("{q}@mean"),
        }
    }

    /// Whether it needs the scales s_q (SNC, SNS).
    pub fn is_weighted(&self) -> bool {
        self.quantity.is_weighted()
    }

    /// The peak metric it is, if it is a bare peak metric (the paper's objectives).
    pub fn as_metric(&self) -> Option<Metric> {
        match (self.quantity, &self.at) {
            (Quantity::Peak(m), At::Only) => m.paper(),
            _ => None,
        }
    }

    /// An axis label: code, name and unit.
    pub fn label(&self) -> String {
        format!("{}: {} [{}]", self.code(), self.quantity.name(), self.quantity.unit())
    }
}

impl FromStr for Objective {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        let t = s.trim();
        let (q, at) = match t.split_once('@') {
            None => (t, At::Only),
            Some((q, w)) => {
                let w = w.trim();
                let at = match w {
                    "max" => At::Max,
                    "mean" => At::Mean,
                    "" => {
                        return Err(Error::input(format!(
                            "{t:?}: nothing after '@' (expected a scenario name, max, mean or a road such as iso8608:C)"
                        )))
                    }
                    name => At::Named(name.to_string()),
                };
                (q, at)
            }
        };
        if q.trim().is_empty() {
            return Err(Error::input(format!(
                "{t:?}: no metric (expected one of {})",
                Quantity::CODES
            )));
        }
        Ok(Self { quantity: q.parse()?, at })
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
        o.code()
    }
}

impl fmt::Display for Objective {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.code())
    }
}

/// An inequality constraint `value <= bound` or `value >= bound`, written `SD<=0.2`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Constraint {
    /// What is constrained.
    pub objective: Objective,
    /// True for `<=`, false for `>=`.
    pub at_most: bool,
    /// The bound, in the quantity's unit.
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
                Quantity::CODES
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
        for code in [
            "SA",
            "PA",
            "RA",
            "TF",
            "TV",
            "SD",
            "SNC",
            "SNS",
            "aw_SA",
            "rms_TF",
            "av",
            "BA",
            "aw_BA",
            "P_LO",
            "N_SD@rough",
            "P_D",
            "SA@laden",
            "TF@max",
            "SD@mean",
            "aw_SA@iso8608:C",
            "SNC@driver",
        ] {
            let o: Objective = code.parse().unwrap();
            assert_eq!(o.to_string(), code);
        }
        let c: Constraint = " SD <= 0.2".parse().unwrap();
        assert_eq!(c.to_string(), "SD<=0.2");
        assert_eq!(c.g(0.25), 0.25 - 0.2);
        let c: Constraint = "rms_SD@c<=0.02".parse().unwrap();
        assert_eq!(c.objective.at, At::Named("c".into()));
        for (bad, says) in [("<=0.2", "no metric"), ("SD<0.2", "expected METRIC<=VALUE")] {
            let e = bad.parse::<Constraint>().unwrap_err().to_string();
            assert!(e.contains(says), "{bad}: {e}");
        }
        for (bad, says) in
            [("SA@", "nothing after"), ("@max", "no metric"), ("XX", "unknown metric")]
        {
            let e = bad.parse::<Objective>().unwrap_err().to_string();
            assert!(e.contains(says), "{bad}: {e}");
        }
    }

    #[test]
    fn weighted_sums_divide_by_the_scales() {
        let w = Weighting {
            scales: RideMetrics::from_array([2.0, 4.0, 8.0, 1.0, 1.0, 1.0]),
            weights: RideMetrics::from_array([1.0, 1.0, 2.0, 1.0, 0.5, 1.0]),
        };
        let m = RideMetrics::from_array([2.0, 2.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!(w.snc(|q| m.get(q)), 1.0 + 0.5 + 0.5);
        assert_eq!(w.sns(|q| m.get(q)), 3.0 + 2.0 + 5.0);
    }
}
