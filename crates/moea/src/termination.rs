//! When a run stops, and the loop that runs an algorithm until then.
//!
//! The loop is separate from the algorithm (as in argmin): an [`Algorithm`] defines one
//! generation, [`run_with`] steps it until a [`Termination`] criterion holds and calls an
//! observer with the algorithm after every generation (and once before the first) — the
//! observer may record, report progress or save a [`Checkpoint`], and an error of its own
//! stops the run. [`run`] is the same loop with an observer of the state alone.

use serde::{Deserialize, Serialize};

use crate::error::{invalid, MoeaError};
use crate::indicators::hypervolume;
use crate::state::State;

/// A generational algorithm: one step is one generation.
pub trait Algorithm {
    /// Runs one generation.
    fn step(&mut self) -> Result<(), MoeaError>;

    /// The population and counters after the last generation.
    fn state(&self) -> &State;
}

/// An algorithm whose state can be saved after any generation and continued from it.
pub trait Checkpoint {
    /// The saved state (serialisable).
    type Saved;

    /// The state to save.
    fn save(&self) -> Self::Saved;
}

/// When to stop.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Termination {
    /// After this many generations.
    Generations(usize),
    /// Once this many designs have been evaluated (checked after each generation).
    Evaluations(usize),
    /// When the hypervolume of the feasible front (reference point given) is positive and
    /// changed by at most `tol` relative over the last `window` generations. A front that
    /// dominates nothing of the reference box (hypervolume 0) has not stagnated: it has not
    /// started.
    Stagnation {
        /// Reference point of the hypervolume.
        reference: Vec<f64>,
        /// Window in generations (≥ 1).
        window: usize,
        /// Relative tolerance (≥ 0).
        tol: f64,
    },
}

/// Why a run stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TerminationReason {
    /// The generation budget was reached.
    Generations,
    /// The evaluation budget was reached.
    Evaluations,
    /// The hypervolume stagnated.
    Stagnation,
}

impl Termination {
    fn validate(&self, objectives: usize) -> Result<(), MoeaError> {
        if let Termination::Stagnation { reference, window, tol } = self {
            if reference.len() != objectives || reference.iter().any(|v| !v.is_finite()) {
                return Err(invalid(
                    "stagnation reference point",
                    format!("{reference:?}"),
                    &format!("{objectives} finite values"),
                ));
            }
            if *window == 0 {
                return Err(invalid("stagnation window", 0, "at least 1 generation"));
            }
            if !(tol.is_finite() && *tol >= 0.0) {
                return Err(invalid("stagnation tolerance", tol, "a finite number >= 0"));
            }
        }
        Ok(())
    }
}

/// Each criterion with its own memory: two stagnation criteria keep two histories.
struct Monitor<'a> {
    stop: &'a [Termination],
    histories: Vec<Vec<f64>>,
}

impl<'a> Monitor<'a> {
    fn new(stop: &'a [Termination]) -> Self {
        Self { stop, histories: vec![Vec::new(); stop.len()] }
    }

    /// The first criterion that holds for `s`, recording what the stagnation ones need.
    fn check(&mut self, s: &State) -> Option<TerminationReason> {
        let mut reason = None;
        for (t, history) in self.stop.iter().zip(&mut self.histories) {
            let holds = match t {
                Termination::Generations(g) => {
                    (s.generation() >= *g).then_some(TerminationReason::Generations)
                }
                Termination::Evaluations(e) => {
                    (s.evaluations() >= *e).then_some(TerminationReason::Evaluations)
                }
                Termination::Stagnation { reference, window, tol } => {
                    let feasible: Vec<Vec<f64>> =
                        s.front().iter().filter(|i| i.is_feasible()).map(|i| i.f.clone()).collect();
                    history.push(hypervolume(&feasible, reference));
                    let stalled = history.len() > *window && {
                        let new = history[history.len() - 1];
                        let old = history[history.len() - 1 - window];
                        new > 0.0 && (new - old).abs() <= tol * new
                    };
                    stalled.then_some(TerminationReason::Stagnation)
                }
            };
            reason = reason.or(holds);
        }
        reason
    }
}

/// Steps `alg` until any of `stop` holds, calling `observer` with the state after every
/// generation (and once before the first). Returns why it stopped. An empty `stop` is an
/// error (it would never end).
pub fn run<A: Algorithm>(
    alg: &mut A,
    stop: &[Termination],
    mut observer: impl FnMut(&State),
) -> Result<TerminationReason, MoeaError> {
    run_with(alg, stop, |a: &A| {
        observer(a.state());
        Ok::<(), MoeaError>(())
    })
}

/// [`run`] with an observer of the whole algorithm (to save a [`Checkpoint`], say) that may
/// fail: its error, or the algorithm's turned into `E`, stops the run.
pub fn run_with<A: Algorithm, E: From<MoeaError>>(
    alg: &mut A,
    stop: &[Termination],
    mut observer: impl FnMut(&A) -> Result<(), E>,
) -> Result<TerminationReason, E> {
    if stop.is_empty() {
        return Err(invalid("termination", "none", "at least one criterion").into());
    }
    let objectives = alg.state().population().first().map_or(0, |i| i.f.len());
    for t in stop {
        t.validate(objectives)?;
    }
    let mut monitor = Monitor::new(stop);
    observer(alg)?;
    loop {
        if let Some(reason) = monitor.check(alg.state()) {
            return Ok(reason);
        }
        alg.step()?;
        observer(alg)?;
    }
}
