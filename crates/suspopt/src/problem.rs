//! The suspension design problem for the optimizer: six variables within the bounds, the
//! study's objectives and constraints, each design simulated exactly on the study's road.

use moea::{Evaluation, Problem};
use ride::{evaluate, Design, DesignBounds, RideError, RideMetrics, Road, SimOptions, Vehicle};

use crate::error::{Error, Result};
use crate::objectives::{Constraint, Objective, Weighting};

/// The problem a study solves.
#[derive(Debug, Clone)]
pub struct SuspensionProblem {
    vehicle: Vehicle,
    bounds: DesignBounds,
    road: Road,
    objectives: Vec<Objective>,
    constraints: Vec<Constraint>,
    weighting: Option<Weighting>,
}

impl SuspensionProblem {
    /// Checks that every objective and constraint can be computed (SNC and SNS need a
    /// weighting), that objectives are not repeated, and that the vehicle, bounds and road
    /// are valid.
    pub fn new(
        vehicle: Vehicle,
        bounds: DesignBounds,
        road: Road,
        objectives: Vec<Objective>,
        constraints: Vec<Constraint>,
        weighting: Option<Weighting>,
    ) -> Result<Self> {
        vehicle.validate()?;
        bounds.validate()?;
        road.validate(vehicle.tyre_damping)?;
        if objectives.len() < 2 {
            return Err(Error::input(format!(
                "objectives: {} given, expected two or more of {}",
                objectives.len(),
                Objective::CODES
            )));
        }
        for (i, o) in objectives.iter().enumerate() {
            if objectives[..i].contains(o) {
                return Err(Error::input(format!("objectives: {o} is repeated")));
            }
        }
        let weighted = objectives.iter().chain(constraints.iter().map(|c| &c.objective));
        if weighting.is_none() && weighted.into_iter().any(|o| o.is_weighted()) {
            return Err(Error::input(
                "SNC and SNS need scales: give [optimize] scales = { SA = …, PA = …, RA = …, TF = …, TV = …, SD = … } in --config (reproduce writes them to summary.json)",
            ));
        }
        if let Some(w) = &weighting {
            let used: Vec<Objective> = objectives
                .iter()
                .chain(constraints.iter().map(|c| &c.objective))
                .copied()
                .collect();
            for (sum, comfort, group) in
                [(Objective::Snc, true, "SA, PA, RA"), (Objective::Sns, false, "TF, TV, SD")]
            {
                let zero = ride::Metric::ALL
                    .iter()
                    .filter(|m| m.is_comfort() == comfort)
                    .all(|&m| w.weights.get(m) == 0.0);
                if used.contains(&sum) && zero {
                    return Err(Error::input(format!(
                        "study.weights: {group} are all 0, so {sum} would be 0 for every design: give one a weight > 0"
                    )));
                }
            }
        }
        Ok(Self { vehicle, bounds, road, objectives, constraints, weighting })
    }

    /// The six metrics of a design (the same function as `suspopt evaluate`).
    pub fn metrics(&self, design: &Design) -> Result<RideMetrics, RideError> {
        Ok(evaluate(&self.vehicle, design, &self.road, SimOptions::default())?.metrics)
    }

    /// The objective values of a design's metrics.
    pub fn objective_values(&self, m: &RideMetrics) -> Vec<f64> {
        self.objectives.iter().map(|o| o.value(m, self.weighting.as_ref())).collect()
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

    /// The vehicle.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// The road.
    pub fn road(&self) -> &Road {
        &self.road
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
        self.constraints.len()
    }

    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, RideError> {
        let m = self.metrics(&Design::try_from(x)?)?;
        let w = self.weighting.as_ref();
        Ok(Evaluation {
            f: self.objective_values(&m),
            g: self.constraints.iter().map(|c| c.g(c.objective.value(&m, w))).collect(),
        })
    }
}
