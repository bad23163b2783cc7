//! Errors of the ride crate: every message names the parameter, its value and what is valid.

use thiserror::Error;

/// An error from building, simulating or reading a ride model.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum RideError {
    /// A parameter is outside its physical range (NaN, non-positive mass, negative stiffness…).
    #[error("invalid {name} = {value}: expected {expected}")]
    InvalidParameter {
        /// The parameter's name as the user spells it.
        name: String,
        /// The rejected value.
        value: f64,
        /// What would have been accepted.
        expected: String,
    },
    /// The model cannot be simulated as given (e.g. a coordinate not held by any spring).
    #[error("invalid model: {0}")]
    InvalidModel(String),
    /// A design given as numbers has the wrong count.
    #[error(
        "a design has 6 variables (k_front, k_rear, c_front, c_rear, k_seat, c_seat), got {got}"
    )]
    DesignLength {
        /// How many were given.
        got: usize,
    },
    /// The road description is unusable.
    #[error("invalid road: {0}")]
    InvalidRoad(String),
    /// The response did not decay within the simulated time limit.
    #[error(
        "the response did not decay within {max_time} s of simulated time; is every mode damped?"
    )]
    NotDecayed {
        /// The time limit that was reached, s.
        max_time: f64,
    },
    /// A road profile file could not be read.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// What went wrong, with the line where known.
        message: String,
    },
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(name: &str, value: f64) -> Result<(), RideError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(RideError::InvalidParameter {
            name: name.to_string(),
            value,
            expected: "a finite number > 0".into(),
        })
    }
}

/// Checks that `value` is finite and not negative.
pub(crate) fn non_negative(name: &str, value: f64) -> Result<(), RideError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(RideError::InvalidParameter {
            name: name.to_string(),
            value,
            expected: "a finite number >= 0".into(),
        })
    }
}

/// Checks that `value` is finite (any sign).
pub(crate) fn finite(name: &str, value: f64) -> Result<(), RideError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(RideError::InvalidParameter {
            name: name.to_string(),
            value,
            expected: "a finite number".into(),
        })
    }
}
