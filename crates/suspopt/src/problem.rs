//! The suspension design problem for the optimizer: six variables within the bounds, and
//! the study's [`Plan`] — its objectives and constraints, each design measured in every
//! scenario. A design that cannot be measured in some scenario (it does not decay, or needs
//! too many steps) is [`Outcome::Unmeasurable`] with the reason: infeasible, ranked after
//! every measured design, never a crash.

use moea::{Evaluation, Outcome, Problem};
use ride::{Design, DesignBounds, RideError};

use crate::error::Result;
use crate::measure::{Failure, Values};
use crate::objectives::{Constraint, Objective, Weighting};
use crate::plan::Plan;
use crate::scenarios::Scenario;

/// The problem a study solves.
#[derive(Debug, Clone)]
pub struct SuspensionProblem {
    bounds: DesignBounds,
    plan: Plan,
}

impl SuspensionProblem {
    /// Checks the bounds and builds the plan ([`Plan::new`]).
    pub fn new(
        scenarios: Vec<Scenario>,
        bounds: DesignBounds,
        objectives: Vec<Objective>,
        constraints: Vec<Constraint>,
        weighting: Option<Weighting>,
    ) -> Result<Self> {
        bounds.validate()?;
        let plan = Plan::new(scenarios, objectives, constraints, weighting)?;
        Ok(Self { bounds, plan })
    }

    /// The plan.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// The measurements of a design in every scenario.
    pub fn measure(&self, design: &Design) -> std::result::Result<Vec<Values>, Failure> {
        self.plan.measure(design)
    }

    /// The objective values of measurements.
    pub fn objective_values(&self, m: &[Values]) -> Vec<f64> {
        self.plan.objective_values(m)
    }

    /// The columns of this study's files ([`Plan::columns`]).
    pub fn columns(&self) -> Vec<Objective> {
        self.plan.columns()
    }

    /// The objectives, in order.
    pub fn objectives(&self) -> Vec<Objective> {
        self.plan.objectives()
    }

    /// The constraints.
    pub fn constraints(&self) -> Vec<Constraint> {
        self.plan.constraints()
    }

    /// The weighting of SNC and SNS, if any.
    pub fn weighting(&self) -> Option<&Weighting> {
        self.plan.weighting()
    }

    /// The scenarios.
    pub fn scenarios(&self) -> &[Scenario] {
        self.plan.scenarios()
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
        self.plan.objective_count()
    }

    fn constraints(&self) -> usize {
        self.plan.constraint_count()
    }

    fn evaluate(&self, x: &[f64]) -> std::result::Result<Outcome, RideError> {
        let design = Design::try_from(x)?;
        Ok(match self.measure(&design) {
            Ok(m) => {
                let v = self.plan.values(&m);
                Outcome::Evaluated(Evaluation { f: v.f, g: v.g })
            }
            Err(failure) => Outcome::Unmeasurable(failure.to_string()),
        })
    }
}
