//! The evaluation plan of a study: its scenarios prepared, and every objective, constraint
//! and file column resolved to the scenarios it is read from, once, before any design is
//! measured. A design then gives its values, or a typed [`Failure`] — never a sentinel.

use ride::model::DesignVariables;

use crate::error::{Error, Result};
use crate::measure::{Failure, Reading, Scenarios, Values};
use crate::objectives::{Constraint, Objective, Quantity, Weighting};
use crate::scenarios::Scenario;

/// What a study measures of each design, and where each of its codes is read.
#[derive(Debug, Clone)]
pub struct Plan {
    scenarios: Scenarios,
    objectives: Vec<Reading>,
    constraints: Vec<(Reading, Constraint)>,
    columns: Vec<Reading>,
    weighting: Option<Weighting>,
}

/// A design's values in a plan: objectives F, constraints G (≤ 0 satisfied) and the file
/// columns, each in the plan's order.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanValues {
    /// The objectives.
    pub f: Vec<f64>,
    /// The constraints, `g ≤ 0` when satisfied.
    pub g: Vec<f64>,
}

impl Plan {
    /// Checks that there are two or more objectives, none repeated, that SNC and SNS have a
    /// weighting whose weights are not all zero, and that every objective, constraint and
    /// column can be read off the scenarios; then resolves them.
    pub fn new(
        scenarios: Vec<Scenario>,
        variables: DesignVariables,
        objectives: Vec<Objective>,
        constraints: Vec<Constraint>,
        weighting: Option<Weighting>,
    ) -> Result<Self> {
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
        check_constraints(&constraints)?;
        let scenarios = Scenarios::new(scenarios, variables)?;
        let resolve = |o: &Objective| scenarios.resolve(o);
        let objectives = objectives.iter().map(resolve).collect::<Result<Vec<_>>>()?;
        for (i, a) in objectives.iter().enumerate() {
            if let Some(b) = objectives[..i].iter().find(|b| scenarios.equivalent(a, b)) {
                return Err(Error::input(format!(
                    "objectives: {} and {} are the same objective (the same quantity of the same vehicle on the same road): list it once",
                    b.objective(),
                    a.objective()
                )));
            }
        }
        let constraints = constraints
            .into_iter()
            .map(|c| Ok((resolve(&c.objective)?, c)))
            .collect::<Result<Vec<_>>>()?;
        // Whether SNC and SNS can be weighed, once the models are known to have their metrics.
        let used: Vec<&Objective> = objectives
            .iter()
            .map(|r| r.objective())
            .chain(constraints.iter().map(|c| &c.1.objective))
            .collect();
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
        // Every metric of every scenario, then any objective or constrained value that is
        // not one of them (aggregates, SNC, SNS).
        let mut codes = scenarios.columns();
        for r in objectives.iter().chain(constraints.iter().map(|c| &c.0)) {
            if !codes.contains(r.objective()) {
                codes.push(r.objective().clone());
            }
        }
        let columns = codes.iter().map(resolve).collect::<Result<Vec<_>>>()?;
        Ok(Self { scenarios, objectives, constraints, columns, weighting })
    }

    /// Measures a design in every scenario: its measurements, or why it could not be.
    pub fn measure(&self, design: &[f64]) -> std::result::Result<Vec<Values>, Failure> {
        self.scenarios.measure(design)
    }

    /// The objectives and constraints of measurements `m`.
    pub fn values(&self, m: &[Values]) -> PlanValues {
        PlanValues {
            f: self.objectives.iter().map(|r| self.read(r, m)).collect(),
            g: self.constraints.iter().map(|(r, c)| c.g(self.read(r, m))).collect(),
        }
    }

    /// The objective values of measurements `m`.
    pub fn objective_values(&self, m: &[Values]) -> Vec<f64> {
        self.objectives.iter().map(|r| self.read(r, m)).collect()
    }

    /// The value of every column ([`Plan::columns`]) of measurements `m`.
    pub fn column_values(&self, m: &[Values]) -> Vec<f64> {
        self.columns.iter().map(|r| self.read(r, m)).collect()
    }

    fn read(&self, r: &Reading, m: &[Values]) -> f64 {
        self.scenarios.read(r, m, self.weighting.as_ref())
    }

    /// The columns of the study's files: every metric of every scenario, then any objective
    /// or constrained value that is not one of them (aggregates, SNC, SNS).
    pub fn columns(&self) -> Vec<Objective> {
        self.columns.iter().map(|r| r.objective().clone()).collect()
    }

    /// The number of columns that are the scenarios' own metrics (the first of
    /// [`Plan::columns`], which every study of a run shares).
    pub fn measured_columns(&self) -> usize {
        self.scenarios.columns().len()
    }

    /// The objectives, in order.
    pub fn objectives(&self) -> Vec<Objective> {
        self.objectives.iter().map(|r| r.objective().clone()).collect()
    }

    /// The number of objectives.
    pub fn objective_count(&self) -> usize {
        self.objectives.len()
    }

    /// The constraints.
    pub fn constraints(&self) -> Vec<Constraint> {
        self.constraints.iter().map(|(_, c)| c.clone()).collect()
    }

    /// The number of constraints.
    pub fn constraint_count(&self) -> usize {
        self.constraints.len()
    }

    /// The weighting of SNC and SNS, if any.
    pub fn weighting(&self) -> Option<&Weighting> {
        self.weighting.as_ref()
    }

    /// The scenarios.
    pub fn scenarios(&self) -> &[Scenario] {
        self.scenarios.list()
    }

    /// The design variables.
    pub fn variables(&self) -> &DesignVariables {
        self.scenarios.variables()
    }
}

/// Refuses constraints that no design can meet or that every design meets (every quantity
/// is a magnitude, >= 0), one given twice, and bounds on one quantity that exclude each
/// other.
fn check_constraints(constraints: &[Constraint]) -> Result<()> {
    let shown = |c: &Constraint| {
        format!(
            "{}{}{}",
            c.objective,
            if c.at_most { "<=" } else { ">=" },
            crate::output::shown(c.bound)
        )
    };
    for (i, c) in constraints.iter().enumerate() {
        let q = c.objective.quantity.code();
        if c.at_most && c.bound <= 0.0 {
            return Err(Error::input(format!(
                "constraint {}: {q} is a magnitude, never negative and zero only for a design that does not move, so no design can meet it",
                shown(c)
            )));
        }
        if !c.at_most && c.bound <= 0.0 {
            return Err(Error::input(format!(
                "constraint {}: {q} is never negative, so every design meets it: leave it out",
                shown(c)
            )));
        }
        for d in &constraints[..i] {
            if d.objective != c.objective {
                continue;
            }
            if d.at_most == c.at_most {
                return Err(Error::input(format!(
                    "constraints {} and {}: two {} bounds on {}: give one",
                    shown(d),
                    shown(c),
                    if c.at_most { "upper" } else { "lower" },
                    c.objective
                )));
            }
            let (upper, lower) = if c.at_most { (c, d) } else { (d, c) };
            if upper.bound < lower.bound {
                return Err(Error::input(format!(
                    "constraints {} and {}: no value of {} meets both",
                    shown(d),
                    shown(c),
                    c.objective
                )));
            }
        }
    }
    Ok(())
}
