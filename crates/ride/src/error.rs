//! Errors of the ride crate: every message names the parameter, its value and what is valid.

use thiserror::Error;

/// An error from building, simulating or reading a ride model.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum RideError {
    /// A parameter is outside its physical range (NaN, non-positive mass, negative stiffness…).
    #[error("invalid {name} = {}: expected {expected}", shown(*value))]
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
    /// A model family that does not exist.
    #[error("unknown model {name:?}: the models are {valid}")]
    UnknownFamily {
        /// The name given.
        name: String,
        /// The families' names.
        valid: String,
    },
    /// A parameter, metric or road feature that the model's family does not have.
    #[error("model {model} has no {name}: its {what} are {valid}")]
    NotInModel {
        /// The family's name.
        model: &'static str,
        /// What was asked for, as given.
        name: String,
        /// What kind of thing it is: `parameters`, `peak metrics`, …
        what: &'static str,
        /// What the family has, comma-separated.
        valid: String,
    },
    /// A design variable without bounds (a `[vehicle]` key has no default bounds).
    #[error(
        "the design variable {name} is a vehicle key of model {model}: it needs explicit bounds"
    )]
    MissingBounds {
        /// The family's name.
        model: &'static str,
        /// The variable.
        name: String,
    },
    /// A design given as numbers has the wrong count for its variables.
    #[error("a design of model {model} has {expected} variables ({names}), got {got}")]
    VariableCount {
        /// The family's name.
        model: &'static str,
        /// How many variables there are.
        expected: usize,
        /// Their names, comma-separated.
        names: String,
        /// How many values were given.
        got: usize,
    },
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
    /// The response did not decay within the time allowed after the road's last input.
    #[error(
        "the response did not decay within {max_time} s after the road's last input (at t = {} s); is every mode damped?",
        shown(*last_input)
    )]
    NotDecayed {
        /// The time allowed after the last input, s.
        max_time: f64,
        /// When the road's last input came, s.
        last_input: f64,
    },
    /// The simulation would take more work than its budget allows.
    #[error("the simulation needs more than {limit} {what}: {cause}")]
    WorkBudget {
        /// What was counted: `grid steps`, `road events`, `samples`.
        what: &'static str,
        /// The budget.
        limit: usize,
        /// Why it is that much work, in the user's terms.
        cause: String,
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

/// A number for a message: `1e300`-style where plain digits would not read.
pub fn shown(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e9).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Input shown in a message: at most 60 characters of it (and a count of the rest), control
/// characters escaped, so a message never echoes a file or a key whole.
pub fn excerpt(text: &str) -> String {
    const MAX: usize = 60;
    let shown: String = text.chars().take(MAX).flat_map(char::escape_debug).collect();
    let total = text.chars().count();
    if total > MAX {
        format!("{shown}… ({} more characters)", total - MAX)
    } else {
        shown
    }
}

/// One line of a csv crate error, with its line number where it has one: what is wrong,
/// whole (a CSV error holds no input text beyond a field's position).
pub fn csv_message(e: &csv::Error) -> String {
    let line = e.position().map(|p| format!("line {}: ", p.line())).unwrap_or_default();
    match e.kind() {
        csv::ErrorKind::UnequalLengths { expected_len, len, .. } => {
            format!("{line}{len} fields where the header has {expected_len}")
        }
        csv::ErrorKind::Utf8 { .. } => format!("{line}not UTF-8 text"),
        _ => format!("{line}{}", e.to_string().replace('\n', " ")),
    }
}

/// Checks that `value` lies in the physically plausible range `[lo, hi]` (its unit named).
pub(crate) fn in_range(
    name: &str,
    value: f64,
    lo: f64,
    hi: f64,
    unit: &str,
) -> Result<(), RideError> {
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(())
    } else {
        Err(RideError::InvalidParameter {
            name: name.to_string(),
            value,
            expected: format!("{} to {} {unit}", shown(lo), shown(hi)),
        })
    }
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
