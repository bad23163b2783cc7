//! A design's time history on a road of a given shape, as a table: the rows `suspopt
//! simulate` writes and `suspopt.simulate` returns, with the checks of the sample step and
//! the duration that both share.

use ride::model::{Model, ModelHistory};
use ride::{FullCarSimulator, Road, SimOptions};

use crate::error::{Error, Result};
use crate::output::shown;
use crate::roads::describe_time;

/// The longest history, s (a day; the response of a car decays within minutes of the road's
/// last input).
pub const MAX_DURATION: f64 = 86_400.0;

/// A sampled history: column names and rows (time first).
#[derive(Debug, Clone, PartialEq)]
pub struct HistoryTable {
    /// `time`, the coordinates, the road inputs, every ride output (and `SA_Wk`).
    pub columns: Vec<String>,
    /// One row per sample.
    pub rows: Vec<Vec<f64>>,
}

/// How the caller names the sample step and the duration in messages (`--sample`,
/// `sample=`).
#[derive(Debug, Clone, Copy)]
pub struct Names {
    /// The sample step's.
    pub sample: &'static str,
    /// The duration's.
    pub duration: &'static str,
}

/// The history of `design` on `road` at `sample` steps for `duration` s (default: until no
/// metric can change, plus 1 s), with the Wk-weighted seat acceleration if `comfort`. The
/// sample step must be positive and at most the duration (a history has two samples or
/// more), the duration at most [`MAX_DURATION`].
pub fn history(
    model: &Model,
    road: &Road,
    sample: f64,
    duration: Option<f64>,
    comfort: bool,
    names: Names,
) -> Result<HistoryTable> {
    if !(sample.is_finite() && sample > 0.0) {
        return Err(Error::input(format!(
            "{} {}: expected a step > 0 s",
            names.sample,
            shown(sample)
        )));
    }
    if let Some(d) = duration {
        if !(d.is_finite() && d > 0.0 && d <= MAX_DURATION) {
            return Err(Error::input(format!(
                "{} {}: expected a duration > 0 and at most {} s",
                names.duration,
                shown(d),
                shown(MAX_DURATION)
            )));
        }
    }
    let what = |e| Error::user_design(format!("simulating on {}", describe_time(road)), e);
    let (duration, given) = match duration {
        Some(d) => (d, format!("{} {}", names.duration, shown(d))),
        None => {
            let peaks = model.peaks(road, SimOptions::default()).map_err(what)?;
            let d = (peaks.decay_time + 1.0).ceil();
            (d, format!("the default duration of {} s", shown(d)))
        }
    };
    if sample > duration {
        return Err(Error::input(format!(
            "{} {}: expected at most the duration ({given}), so that the history has two samples or more",
            names.sample,
            shown(sample)
        )));
    }
    // Too many rows is the caller's choice of sample step and duration, not a model failure.
    FullCarSimulator::samples(sample, duration).map_err(|e| {
        Error::input(format!("{} {} with {given}: {e}", names.sample, shown(sample)))
    })?;
    let h = model.history(road, sample, duration).map_err(what)?;
    let weighted = if comfort {
        Some(model.weighted_acceleration(road, sample, duration).map_err(what)?)
    } else {
        None
    };
    let mut columns = ModelHistory::columns(model.family());
    if weighted.is_some() {
        columns.push(format!("{}_Wk", model.family().comfort_signal().code()));
    }
    let rows = (0..h.len())
        .map(|k| {
            let mut row = h.row(k).to_vec();
            if let Some(w) = &weighted {
                row.push(w[k]);
            }
            row
        })
        .collect();
    Ok(HistoryTable { columns, rows })
}
