//! NSGA-III (Deb & Jain, IEEE TEC 18(4), 2014) as a step-wise state machine, on the same
//! [`Problem`], [`State`], variation schemes, checkpoints and [`crate::run`] loop as NSGA-II:
//! only the survival differs ([`crate::niching`]: constrained fronts, then niching on
//! reference directions of the normalised objective space).
//!
//! Deb and Jain's settings — SBX with η_c = 30 and probability 1, polynomial mutation with
//! η_m = 20 and probability 1/n, random mating among feasible designs (a binary tournament
//! by violation only) — are [`crate::SbxPm::nsga3`]. All randomness, niching's included,
//! comes from the run's one stream: a seed gives the same run with any number of threads,
//! and [`Nsga3::resume`] continues a saved one bit-identically.

use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{invalid, MoeaError};
use crate::niching::{reference_survival, Normalization};
use crate::problem::Problem;
use crate::state::State;
use crate::termination::{Algorithm, Checkpoint};
use crate::variation::Variation;

/// Saved NSGA-III state: the shared [`State`], the scheme, the directions and the
/// normalisation memory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Nsga3State {
    /// Population, counters, bounds, random stream.
    pub state: State,
    /// The variation scheme.
    pub variation: Variation,
    /// The reference directions.
    pub directions: Vec<Vec<f64>>,
    /// Ideal, worst and extreme points so far.
    pub normalization: Normalization,
}

/// NSGA-III on a problem it owns.
#[derive(Debug)]
pub struct Nsga3<P> {
    problem: P,
    variation: Variation,
    directions: Vec<Vec<f64>>,
    normalization: Normalization,
    state: State,
}

/// Checks reference directions for `m` objectives and a population of `n`.
fn check_directions(directions: &[Vec<f64>], m: usize, n: usize) -> Result<(), MoeaError> {
    if directions.len() < m {
        return Err(invalid(
            "reference directions",
            directions.len(),
            &format!("at least as many as objectives ({m}): give more partitions"),
        ));
    }
    for (k, d) in directions.iter().enumerate() {
        let ok = d.len() == m
            && d.iter().all(|v| v.is_finite() && *v >= 0.0)
            && d.iter().sum::<f64>() > 0.0;
        if !ok {
            return Err(invalid(
                &format!("reference direction {k}"),
                format!("{d:?}"),
                &format!("{m} non-negative finite values, not all zero"),
            ));
        }
    }
    if n < directions.len() {
        return Err(invalid(
            "population",
            n,
            &format!("at least the number of reference directions ({})", directions.len()),
        ));
    }
    Ok(())
}

impl<P: Problem> Nsga3<P> {
    /// Validates the settings, samples N designs uniformly in the bounds, evaluates them and
    /// applies the first survival. N must be at least the number of directions, which must
    /// be at least the number of objectives.
    pub fn new(
        problem: P,
        population_size: usize,
        directions: Vec<Vec<f64>>,
        variation: Variation,
        rng: ChaCha8Rng,
    ) -> Result<Self, MoeaError> {
        variation.validate()?;
        check_directions(&directions, problem.objectives(), population_size)?;
        let mut state = State::initial(&problem, population_size, 4, rng)?;
        let mut normalization = Normalization::new(problem.objectives());
        let pop = state.take_population();
        let survivors =
            reference_survival(pop, population_size, &directions, &mut normalization, state.rng());
        state.set_population(survivors);
        Ok(Self { problem, variation, directions, normalization, state })
    }

    /// Continues a saved run on `problem`; refuses a state that does not fit it.
    pub fn resume(problem: P, saved: Nsga3State) -> Result<Self, MoeaError> {
        saved.variation.validate()?;
        saved.state.check_against(&problem)?;
        let m = problem.objectives();
        check_directions(&saved.directions, m, saved.state.population_size())
            .map_err(|e| MoeaError::InvalidState(e.to_string()))?;
        let n = &saved.normalization;
        let fits = n.ideal.len() == m
            && n.worst.len() == m
            && n.extremes.as_ref().is_none_or(|e| e.len() == m && e.iter().all(|p| p.len() == m));
        if !fits {
            return Err(MoeaError::InvalidState(format!(
                "its normalisation memory does not have {m} objectives"
            )));
        }
        Ok(Self {
            problem,
            variation: saved.variation,
            directions: saved.directions,
            normalization: saved.normalization,
            state: saved.state,
        })
    }

    /// The state to save (a checkpoint).
    pub fn save(&self) -> Nsga3State {
        Nsga3State {
            state: self.state.clone(),
            variation: self.variation,
            directions: self.directions.clone(),
            normalization: self.normalization.clone(),
        }
    }

    /// The problem.
    pub fn problem(&self) -> &P {
        &self.problem
    }

    /// The reference directions.
    pub fn directions(&self) -> &[Vec<f64>] {
        &self.directions
    }
}

/// Rounds of variation to replace duplicate children before giving up (pymoo's 100).
const DUPLICATE_ROUNDS: usize = 100;

/// Whether `x` equals (within 1e-16 in Euclidean distance, as pymoo's default duplicate
/// elimination) any of `others`.
fn duplicates<O: AsRef<[f64]>>(x: &[f64], others: &[O]) -> bool {
    others
        .iter()
        .any(|o| o.as_ref().iter().zip(x).map(|(a, b)| (a - b) * (a - b)).sum::<f64>() <= 1e-32)
}

impl<P: Problem> Nsga3<P> {
    /// `n` children none of which repeats a member of the population or another child: the
    /// variation runs again for the places of duplicates, up to [`DUPLICATE_ROUNDS`] times
    /// (Deb & Jain's reference implementation and pymoo eliminate duplicates; on a
    /// converged population they are frequent).
    fn distinct_children(&mut self) -> Vec<Vec<f64>> {
        let n = self.variation.children(self.state.population_size());
        let mut kept: Vec<Vec<f64>> = Vec::with_capacity(n);
        for _ in 0..DUPLICATE_ROUNDS {
            let batch = self.variation.offspring(&mut self.state);
            let pop: Vec<&[f64]> = self.state.population().iter().map(|i| i.x.as_slice()).collect();
            for c in batch {
                if kept.len() == n {
                    break;
                }
                if !duplicates(&c, &pop) && !duplicates(&c, &kept) {
                    kept.push(c);
                }
            }
            if kept.len() == n {
                break;
            }
        }
        kept
    }
}

impl<P: Problem> Checkpoint for Nsga3<P> {
    type Saved = Nsga3State;

    fn save(&self) -> Nsga3State {
        Nsga3::save(self)
    }
}

impl<P: Problem> Algorithm for Nsga3<P> {
    fn step(&mut self) -> Result<(), MoeaError> {
        let children = self.distinct_children();
        let children = self.state.evaluate(&self.problem, children)?;
        let mut merged = self.state.take_population();
        merged.extend(children);
        let n = self.state.population_size();
        let survivors = reference_survival(
            merged,
            n,
            &self.directions,
            &mut self.normalization,
            self.state.rng(),
        );
        self.state.advance(survivors);
        Ok(())
    }

    fn state(&self) -> &State {
        &self.state
    }
}
