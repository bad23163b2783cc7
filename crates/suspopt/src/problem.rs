//! The suspension design problem for the optimizer: six variables within the bounds, the
//! study's objectives and constraints, each design measured in every scenario.
//!
//! The optimizer sees the user's constraints and one more, last: `g = 1` when the design
//! could not be measured in some scenario (it does not decay, or needs too many steps),
//! else 0 — such a design is infeasible, never a crash; its objectives are 0 (they rank
//! after every feasible design under constraint-domination).

use moea::{Evaluation, Problem};
use ride::{Design, DesignBounds, RideError};

use crate::error::{Error, Result};
use crate::measure::{Failure, Scenarios, Values};
use crate::objectives::{Constraint, Objective, Quantity, Weighting};
use crate::scenarios::Scenario;

/// The problem a study solves.
#[derive(Debug, Clone)]
pub struct SuspensionProblem {
    bounds: DesignBounds,
    scenarios: Scenarios,
    objectives: Vec<Objective>,
    constraints: Vec<Constraint>,
    weighting: Option<Weighting>,
}

impl SuspensionProblem {
    /// Checks that every objective and constraint can be measured in the scenarios (SNC and
    /// SNS need a weighting whose weights are not all zero), that objectives are not
    /// repeated, and that the bounds are valid.
    pub fn new(
        scenarios: Vec<Scenario>,
        bounds: DesignBounds,
        objectives: Vec<Objective>,
        constraints: Vec<Constraint>,
        weighting: Option<Weighting>,
    ) -> Result<Self> {
        bounds.validate()?;
        if objectives.len() < 2 {
            return Err(Error::input(format!(
                "objectives: {} given, expected two or more of {}",
                objectives.len(),
                Quantity::CODES
            )));
        }
        for (i, o) in objectives.iter().enumerate() {
            if objectives[..i].contains(o) {
                return Err(Error::input(format!("objectives: {o} is repeated")));
            }
        }
        let used: Vec<&Objective> =
            objectives.iter().chain(constraints.iter().map(|c| &c.objective)).collect();
        if weighting.is_none() && used.iter().any(|o| o.is_weighted()) {
            return Err(Error::input(
                "SNC and SNS need scales: give [optimize] scales = { SA = …, PA = …, RA = …, TF = …, TV = …, SD = … } in --config (reproduce writes them to summary.json)",
            ));
        }
        if let Some(w) = &weighting {
            for (sum, comfort, group) in
                [(Quantity::Snc, true, "SA, PA, RA"), (Quantity::Sns, false, "TF, TV, SD")]
            {
                let zero = ride::Metric::ALL
                    .iter()
                    .filter(|m| m.is_comfort() == comfort)
                    .all(|&m| w.weights.get(m) == 0.0);
                if used.iter().any(|o| o.quantity == sum) && zero {
                    return Err(Error::input(format!(
                        "study.weights: {group} are all 0, so {} would be 0 for every design: give one a weight > 0",
                        sum.code()
                    )));
                }
            }
        }
        let scenarios = Scenarios::new(scenarios)?;
        scenarios.check(&used)?;
        Ok(Self { bounds, scenarios, objectives, constraints, weighting })
    }

    /// The measurements of a design in every scenario.
    pub fn measure(&self, design: &Design) -> std::result::Result<Vec<Values>, Failure> {
        self.scenarios.measure(design)
    }

    /// The value of `o` in measurements `m`.
    pub fn value(&self, o: &Objective, m: &[Values]) -> f64 {
        self.scenarios.value(o, m, self.weighting.as_ref())
    }

    /// The objective values of measurements.
    pub fn objective_values(&self, m: &[Values]) -> Vec<f64> {
        self.objectives.iter().map(|o| self.value(o, m)).collect()
    }

    /// The columns of this study's files: every metric of every scenario, then any
    /// objective or constrained value that is not one of them (aggregates, SNC, SNS).
    pub fn columns(&self) -> Vec<Objective> {
        let mut cols = self.scenarios.columns();
        for o in self.objectives.iter().chain(self.constraints.iter().map(|c| &c.objective)) {
            if !cols.contains(o) {
                cols.push(o.clone());
            }
        }
        cols
    }

    /// The objectives, in order.
    pub fn objectives(&self) -> &[Objective] {
        &self.objectives
    }

    /// The constraints.
    pub fn constraints(&self) -> &[Constraint] {
        &self.constraints
    }

    /// The weighting of SNC and SNS, if any.
    pub fn weighting(&self) -> Option<&Weighting> {
        self.weighting.as_ref()
    }

    /// The scenarios.
    pub fn scenarios(&self) -> &[Scenario] {
        self.scenarios.list()
    }

    /// The bounds.
    pub fn design_bounds(&self) -> &DesignBounds {
        &self.bounds
    }
}

impl Problem for SuspensionProblem {
    type Error = RideError;

    fn bounds(&self) -> Vec<(f64, f64)> {
        self.bounds.pairs()
    }

    fn objectives(&self) -> usize {
        self.objectives.len()
    }

    fn constraints(&self) -> usize {
        self.constraints.len() + 1
    }

    fn evaluate(&self, x: &[f64]) -> std::result::Result<Evaluation, RideError> {
        let design = Design::try_from(x)?;
        match self.measure(&design) {
            Ok(m) => {
                let mut g: Vec<f64> =
                    self.constraints.iter().map(|c| c.g(self.value(&c.objective, &m))).collect();
                g.push(0.0);
                Ok(Evaluation { f: self.objective_values(&m), g })
            }
            Err(_) => {
                let mut g = vec![0.0; self.constraints.len()];
                g.push(1.0);
                Ok(Evaluation { f: vec![0.0; self.objectives.len()], g })
            }
        }
    }
}
