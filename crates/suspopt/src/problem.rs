//! The suspension design problem for the optimizer: the design variables within their
//! bounds, and
//! the study's [`Plan`] — its objectives and constraints, each design measured in every
//! scenario. A design that cannot be measured in some scenario (it does not decay, or needs
//! too many steps) is [`Outcome::Unmeasurable`] with the reason: infeasible, ranked after
//! every measured design, never a crash.

use moea::{Evaluation, Outcome, Problem};
use ride::model::DesignVariables;
use ride::RideError;

use crate::config::Car;
use crate::error::Result;
use crate::measure::{Failure, Values};
use crate::objectives::{Constraint, Objective, Weighting};
use crate::plan::Plan;
use crate::scenarios::Scenario;

/// The problem a study solves.
#[derive(Debug, Clone)]
pub struct SuspensionProblem {
    car: Car,
    plan: Plan,
}

impl SuspensionProblem {
    /// Builds the plan ([`Plan::new`]) for designs of the car's variables.
    pub fn new(
        scenarios: Vec<Scenario>,
        car: Car,
        objectives: Vec<Objective>,
        constraints: Vec<Constraint>,
        weighting: Option<Weighting>,
    ) -> Result<Self> {
        let plan = Plan::new(scenarios, car.variables.clone(), objectives, constraints, weighting)?;
        Ok(Self { car, plan })
    }

    /// The study's car: its model (with the reference design W) and design variables.
    pub fn car(&self) -> &Car {
        &self.car
    }

    /// The reference design W.
    pub fn reference(&self) -> Vec<f64> {
        self.car.reference()
    }

    /// The plan.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// The measurements of a design in every scenario.
    pub fn measure(&self, design: &[f64]) -> std::result::Result<Vec<Values>, Failure> {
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

    /// The design variables and their bounds.
    pub fn variables(&self) -> &DesignVariables {
        self.plan.variables()
    }
}

impl Problem for SuspensionProblem {
    type Error = RideError;

    fn bounds(&self) -> Vec<(f64, f64)> {
        self.variables().bounds().to_vec()
    }

    fn objectives(&self) -> usize {
        self.plan.objective_count()
    }

    fn constraints(&self) -> usize {
        self.plan.constraint_count()
    }

    fn evaluate(&self, x: &[f64]) -> std::result::Result<Outcome, RideError> {
        Ok(match self.measure(x) {
            Ok(m) => {
                let v = self.plan.values(&m);
                Outcome::Evaluated(Evaluation { f: v.f, g: v.g })
            }
            Err(failure) => Outcome::Unmeasurable(failure.to_string()),
        })
    }
}
