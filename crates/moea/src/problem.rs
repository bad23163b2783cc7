//! The problem vocabulary (as pymoo's): variables with bounds, objectives F to minimise,
//! inequality constraints G satisfied when ≤ 0; and parallel, in-order batch evaluation.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::error::MoeaError;

/// Objective and constraint values of one design.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// Objectives, all minimised.
    pub f: Vec<f64>,
    /// Inequality constraints, satisfied when ≤ 0.
    pub g: Vec<f64>,
}

impl Evaluation {
    /// Objectives only, no constraints.
    pub fn objectives(f: Vec<f64>) -> Self {
        Self { f, g: Vec::new() }
    }

    /// Total constraint violation `Σ max(0, g_j)`; 0 for a feasible design.
    pub fn violation(&self) -> f64 {
        self.g.iter().map(|&g| g.max(0.0)).sum()
    }
}

/// What evaluating one design gave: its values, or why it has none.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// The design's objectives and constraints.
    Evaluated(Evaluation),
    /// The design could not be evaluated (a model that does not settle, say), for this
    /// reason: it is infeasible and ranks after every evaluated design, whatever their
    /// constraints. The run goes on (an error of [`Problem::evaluate`] stops it).
    Unmeasurable(String),
}

impl Outcome {
    /// The values, if the design was evaluated.
    pub fn evaluated(self) -> Option<Evaluation> {
        match self {
            Outcome::Evaluated(e) => Some(e),
            Outcome::Unmeasurable(_) => None,
        }
    }
}

impl From<Evaluation> for Outcome {
    fn from(e: Evaluation) -> Self {
        Outcome::Evaluated(e)
    }
}

/// A multi-objective minimisation problem.
pub trait Problem: Sync {
    /// The problem's own evaluation error (kept as the source of [`MoeaError::Evaluation`]).
    type Error: std::error::Error + Send + Sync + 'static;

    /// Lower and upper bound of each variable.
    fn bounds(&self) -> Vec<(f64, f64)>;

    /// Number of objectives.
    fn objectives(&self) -> usize;

    /// Number of inequality constraints (default 0).
    fn constraints(&self) -> usize {
        0
    }

    /// Evaluates one design: its values, or [`Outcome::Unmeasurable`] with the reason; an
    /// error stops the run.
    fn evaluate(&self, x: &[f64]) -> Result<Outcome, Self::Error>;

    /// Whether batches are worth evaluating in parallel (default true; trivial test
    /// functions say no, since scheduling would cost more than the work).
    fn parallel(&self) -> bool {
        true
    }
}

/// A borrowed problem is a problem: an optimizer may own `&P` when the caller keeps `P`.
impl<P: Problem + ?Sized> Problem for &P {
    type Error = P::Error;
    fn bounds(&self) -> Vec<(f64, f64)> {
        (**self).bounds()
    }
    fn objectives(&self) -> usize {
        (**self).objectives()
    }
    fn constraints(&self) -> usize {
        (**self).constraints()
    }
    fn evaluate(&self, x: &[f64]) -> Result<Outcome, Self::Error> {
        (**self).evaluate(x)
    }
    fn parallel(&self) -> bool {
        (**self).parallel()
    }
}

/// Evaluates a batch, in parallel when the problem asks for it, results in input order.
/// A failure, a wrong length, or a NaN/infinite value is an error naming the design.
pub fn evaluate_batch<P: Problem>(p: &P, xs: &[Vec<f64>]) -> Result<Vec<Outcome>, MoeaError> {
    let one = |(index, x): (usize, &Vec<f64>)| -> Result<Outcome, MoeaError> {
        let e = p.evaluate(x).map_err(|err| MoeaError::Evaluation {
            index,
            x: x.clone(),
            source: Box::new(err),
        })?;
        check(p, index, x, &e)?;
        Ok(e)
    };
    if p.parallel() && xs.len() > 1 {
        xs.par_iter().enumerate().map(one).collect()
    } else {
        xs.iter().enumerate().map(one).collect()
    }
}

fn check<P: Problem>(p: &P, index: usize, x: &[f64], e: &Outcome) -> Result<(), MoeaError> {
    let Outcome::Evaluated(e) = e else { return Ok(()) };
    for (what, got, expected) in
        [("objectives", e.f.len(), p.objectives()), ("constraints", e.g.len(), p.constraints())]
    {
        if got != expected {
            return Err(MoeaError::WrongLength { index, what, expected, got });
        }
    }
    for (what, values) in [("objective", &e.f), ("constraint", &e.g)] {
        if values.iter().any(|v| !v.is_finite()) {
            return Err(MoeaError::NonFinite {
                index,
                x: x.to_vec(),
                what,
                values: values.clone(),
            });
        }
    }
    Ok(())
}
