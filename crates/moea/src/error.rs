//! Errors of the optimizer: every message names the parameter or design and what is valid.

use thiserror::Error;

/// The problem's own error, kept whole as the [`MoeaError::Evaluation`] source.
pub type ProblemError = Box<dyn std::error::Error + Send + Sync + 'static>;

/// An error from configuring or running an optimizer.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum MoeaError {
    /// A parameter is outside its valid range.
    #[error("invalid {name} = {value}: expected {expected}")]
    InvalidParameter {
        /// The parameter's name.
        name: String,
        /// The rejected value, as text.
        value: String,
        /// What would have been accepted.
        expected: String,
    },
    /// The problem failed to evaluate a design.
    #[error("evaluation of design {index} {x:?} failed: {source}")]
    Evaluation {
        /// Index of the design in its batch.
        index: usize,
        /// The design.
        x: Vec<f64>,
        /// The problem's error.
        #[source]
        source: ProblemError,
    },
    /// An objective or constraint came back NaN or infinite.
    #[error("design {index} {x:?} has a non-finite {what}: {values:?}")]
    NonFinite {
        /// Index of the design in its batch.
        index: usize,
        /// The design.
        x: Vec<f64>,
        /// `objective` or `constraint`.
        what: &'static str,
        /// The values returned.
        values: Vec<f64>,
    },
    /// The problem returned the wrong number of objectives or constraints.
    #[error("design {index}: expected {expected} {what}, got {got}")]
    WrongLength {
        /// Index of the design in its batch.
        index: usize,
        /// `objectives` or `constraints`.
        what: &'static str,
        /// Declared count.
        expected: usize,
        /// Returned count.
        got: usize,
    },
    /// A saved state does not fit the problem or is internally inconsistent.
    #[error("invalid saved state: {0}")]
    InvalidState(String),
}

pub(crate) fn invalid(name: &str, value: impl std::fmt::Display, expected: &str) -> MoeaError {
    MoeaError::InvalidParameter {
        name: name.into(),
        value: value.to_string(),
        expected: expected.into(),
    }
}
