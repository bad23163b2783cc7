//! Study objectives and constraints: the six ride metrics and the weighted sums SNC, SNS
//! (SPEC §5 step 4), and the NSGA-II problem that evaluates them on the ride model.

use std::fmt;
use std::str::FromStr;

use anyhow::{anyhow, bail, Result};
use moea::{Evaluation, Problem};
use ride::{evaluate, Design, DesignBounds, Metric, RideMetrics, Road, SimOptions, Vehicle};
use serde::{Deserialize, Serialize};

/// Scales s_q and weights w_q of the weighted sums.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Weighting {
    /// s_q per metric (SA PA RA TF TV SD), the minima over the double-objective fronts.
    pub scales: [f64; 6],
    /// w_q per metric (default 1).
    pub weights: [f64; 6],
}

impl Weighting {
    /// SNC = Σ_{SA,PA,RA} w f / s.
    pub fn snc(&self, m: &RideMetrics) -> f64 {
        (0..3).map(|q| self.weights[q] * m.to_array()[q] / self.scales[q]).sum()
    }

    /// SNS = Σ_{TF,TV,SD} w f / s.
    pub fn sns(&self, m: &RideMetrics) -> f64 {
        (3..6).map(|q| self.weights[q] * m.to_array()[q] / self.scales[q]).sum()
    }
}

/// One objective of a study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Objective {
    /// A ride metric.
    Metric(Metric),
    /// The weighted comfort sum SNC.
    Snc,
    /// The weighted safety sum SNS.
    Sns,
}

impl Objective {
    /// The code used in files and flags.
    pub fn code(self) -> &'static str {
        match self {
            Objective::Metric(m) => m.code(),
            Objective::Snc => "SNC",
            Objective::Sns => "SNS",
        }
    }

    /// The value for a design's metrics.
    pub fn value(self, m: &RideMetrics, w: Option<&Weighting>) -> f64 {
        match self {
            Objective::Metric(q) => m.get(q),
            Objective::Snc => w.expect("SNC needs scales").snc(m),
            Objective::Sns => w.expect("SNS needs scales").sns(m),
        }
    }
}

impl FromStr for Objective {
    type Err = anyhow::Error;
    fn from_str(s: &str) -> Result<Self> {
        let s = s.trim();
        if s.eq_ignore_ascii_case("SNC") {
            return Ok(Objective::Snc);
        }
        if s.eq_ignore_ascii_case("SNS") {
            return Ok(Objective::Sns);
        }
        Metric::from_code(s).map(Objective::Metric).ok_or_else(|| {
            anyhow!("unknown objective {s:?}: expected one of SA PA RA TF TV SD SNC SNS")
        })
    }
}

impl fmt::Display for Objective {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.code())
    }
}

/// An inequality constraint `objective <= bound` or `objective >= bound`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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
    type Err = anyhow::Error;
    fn from_str(s: &str) -> Result<Self> {
        let (lhs, rhs, at_most) = if let Some((a, b)) = s.split_once("<=") {
            (a, b, true)
        } else if let Some((a, b)) = s.split_once(">=") {
            (a, b, false)
        } else {
            bail!("constraint {s:?}: expected METRIC<=VALUE or METRIC>=VALUE, e.g. 'SD<=0.2'");
        };
        let objective: Objective = lhs.parse()?;
        let bound: f64 = rhs
            .trim()
            .parse()
            .map_err(|_| anyhow!("constraint {s:?}: the bound {:?} is not a number", rhs.trim()))?;
        if !bound.is_finite() {
            bail!("constraint {s:?}: the bound must be finite");
        }
        Ok(Self { objective, at_most, bound })
    }
}

impl fmt::Display for Constraint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}{}", self.objective, if self.at_most { "<=" } else { ">=" }, self.bound)
    }
}

/// The suspension design problem: six variables within the bounds, the chosen objectives
/// and constraints, each design simulated on the study's road.
pub struct SuspensionProblem {
    /// The fixed vehicle.
    pub vehicle: Vehicle,
    /// Design bounds.
    pub bounds: DesignBounds,
    /// The road the metrics are taken on.
    pub road: Road,
    /// Objectives, minimised.
    pub objectives: Vec<Objective>,
    /// Constraints.
    pub constraints: Vec<Constraint>,
    /// Scales and weights for SNC/SNS.
    pub weighting: Option<Weighting>,
}

impl SuspensionProblem {
    /// The six metrics of a design.
    pub fn metrics(&self, x: &[f64]) -> Result<RideMetrics, ride::RideError> {
        let d = Design::from_array(x.try_into().expect("six design variables"));
        Ok(evaluate(&self.vehicle, &d, &self.road, SimOptions::default())?.metrics)
    }
}

impl Problem for SuspensionProblem {
    type Error = ride::RideError;

    fn bounds(&self) -> Vec<(f64, f64)> {
        self.bounds.to_array().iter().map(|r| (r.lower, r.upper)).collect()
    }

    fn objectives(&self) -> usize {
        self.objectives.len()
    }

    fn constraints(&self) -> usize {
        self.constraints.len()
    }

    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error> {
        let m = self.metrics(x)?;
        let w = self.weighting.as_ref();
        Ok(Evaluation {
            f: self.objectives.iter().map(|o| o.value(&m, w)).collect(),
            g: self.constraints.iter().map(|c| c.g(c.objective.value(&m, w))).collect(),
        })
    }
}
