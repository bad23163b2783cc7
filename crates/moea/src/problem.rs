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

/// A multi-objective minimisation problem.
pub trait Problem: Sync {
    /// The problem's own evaluation error.
    type Error: std::fmt::Display;

    /// Lower and upper bound of each variable.
    fn bounds(&self) -> Vec<(f64, f64)>;

    /// Number of objectives.
    fn objectives(&self) -> usize;

    /// Number of inequality constraints (default 0).
    fn constraints(&self) -> usize {
        0
    }

    /// Evaluates one design.
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error>;

    /// Whether batches are worth evaluating in parallel (default true; trivial test
    /// functions say no, since scheduling would cost more than the work).
    fn parallel(&self) -> bool {
        true
    }
}

/// Evaluates a batch, in parallel when the problem asks for it, results in input order.
/// A failure, a wrong length, or a NaN/infinite value is an error naming the design.
pub fn evaluate_batch<P: Problem>(p: &P, xs: &[Vec<f64>]) -> Result<Vec<Evaluation>, MoeaError> {
    let one = |(index, x): (usize, &Vec<f64>)| -> Result<Evaluation, MoeaError> {
        let e = p.evaluate(x).map_err(|err| MoeaError::Evaluation {
            index,
            x: x.clone(),
            message: err.to_string(),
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

fn check<P: Problem>(p: &P, index: usize, x: &[f64], e: &Evaluation) -> Result<(), MoeaError> {
    if e.f.len() != p.objectives() {
        return Err(MoeaError::WrongLength {
            index,
            what: "objectives",
            expected: p.objectives(),
            got: e.f.len(),
        });
    }
    if e.g.len() != p.constraints() {
        return Err(MoeaError::WrongLength {
            index,
            what: "constraints",
            expected: p.constraints(),
            got: e.g.len(),
        });
    }
    if e.f.iter().any(|v| !v.is_finite()) {
        return Err(MoeaError::NonFinite {
            index,
            x: x.to_vec(),
            what: "objective",
            values: e.f.clone(),
        });
    }
    if e.g.iter().any(|v| !v.is_finite()) {
        return Err(MoeaError::NonFinite {
            index,
            x: x.to_vec(),
            what: "constraint",
            values: e.g.clone(),
        });
    }
    Ok(())
}
