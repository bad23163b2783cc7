//! The state every generational algorithm of this crate shares: the population, the
//! generation and evaluation counters, the variable bounds and the random stream. It
//! serialises whole after any generation (checkpoints) and is checked when it is read back.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{invalid, MoeaError};
use crate::problem::{evaluate_batch, Outcome, Problem};

/// One member of the population.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Individual {
    /// Design variables.
    pub x: Vec<f64>,
    /// Objectives.
    pub f: Vec<f64>,
    /// Constraints (≤ 0 satisfied).
    pub g: Vec<f64>,
    /// Total constraint violation; +∞ for a design that could not be evaluated (`"inf"` in
    /// JSON), which ranks it after every evaluated one.
    #[serde(with = "extended_f64")]
    pub cv: f64,
    /// Non-domination rank in the last survival (0 = first front).
    pub rank: usize,
    /// Crowding distance (NSGA-II) or niche distance (NSGA-III) in the last survival
    /// (+∞ at a front's ends; `"inf"` in JSON).
    #[serde(with = "extended_f64")]
    pub crowding: f64,
    /// Why the design could not be evaluated ([`crate::Outcome::Unmeasurable`]); its `f`
    /// and `g` are then zeros that nothing compares (its infinite `cv` ranks it last).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unmeasurable: Option<String>,
}

impl Individual {
    /// Whether it was evaluated and satisfies every constraint.
    pub fn is_feasible(&self) -> bool {
        self.cv <= 0.0
    }
}

/// f64 that may be infinite, for formats without infinities (JSON): non-finite values are
/// written as the strings `"inf"`, `"-inf"`, `"nan"`.
mod extended_f64 {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    #[derive(Serialize, Deserialize)]
    #[serde(untagged)]
    enum Repr {
        Number(f64),
        Text(String),
    }

    pub fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        if v.is_finite() {
            s.serialize_f64(*v)
        } else {
            s.serialize_str(&v.to_string())
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        match Repr::deserialize(d)? {
            Repr::Number(v) => Ok(v),
            Repr::Text(t) => t.parse().map_err(serde::de::Error::custom),
        }
    }
}

/// Population, counters, bounds and random stream of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct State {
    population_size: usize,
    bounds: Vec<(f64, f64)>,
    population: Vec<Individual>,
    generation: usize,
    evaluations: usize,
    rng: ChaCha8Rng,
}

impl State {
    /// Checks the problem and the population size, samples N designs uniformly in the
    /// bounds and evaluates them (generation 0; rank and crowding still unset).
    pub(crate) fn initial<P: Problem>(
        problem: &P,
        population_size: usize,
        minimum_population: usize,
        mut rng: ChaCha8Rng,
    ) -> Result<Self, MoeaError> {
        if population_size < minimum_population {
            return Err(invalid(
                "population",
                population_size,
                &format!("at least {minimum_population}"),
            ));
        }
        let bounds = problem.bounds();
        if bounds.is_empty() {
            return Err(invalid("variables", 0, "at least one variable"));
        }
        for (i, &(lo, hi)) in bounds.iter().enumerate() {
            if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                return Err(invalid(
                    &format!("bounds of variable {i}"),
                    format!("[{lo}, {hi}]"),
                    "finite bounds with lower <= upper",
                ));
            }
        }
        if problem.objectives() == 0 {
            return Err(invalid("objectives", 0, "at least one objective"));
        }
        let xs: Vec<Vec<f64>> = (0..population_size)
            .map(|_| {
                bounds
                    .iter()
                    .map(|&(lo, hi)| if hi > lo { rng.gen_range(lo..=hi) } else { lo })
                    .collect()
            })
            .collect();
        let mut s = Self {
            population_size,
            bounds,
            population: Vec::new(),
            generation: 0,
            evaluations: 0,
            rng,
        };
        s.population = s.evaluate(problem, xs)?;
        Ok(s)
    }

    /// Checks a state read back (a checkpoint) against the problem it is to continue:
    /// same bounds, a full population of the right shapes, finite values, counters that fit.
    pub fn check_against<P: Problem>(&self, problem: &P) -> Result<(), MoeaError> {
        let bad = |m: String| Err(MoeaError::InvalidState(m));
        if self.bounds != problem.bounds() {
            return bad("its variable bounds differ from the problem's".into());
        }
        if self.population_size == 0 || self.population.len() != self.population_size {
            return bad(format!(
                "it holds {} individuals for a population of {}",
                self.population.len(),
                self.population_size
            ));
        }
        let (n, m, c) = (self.bounds.len(), problem.objectives(), problem.constraints());
        for (i, ind) in self.population.iter().enumerate() {
            if ind.x.len() != n || ind.f.len() != m || ind.g.len() != c {
                return bad(format!(
                    "individual {i} has {} variables, {} objectives and {} constraints (expected {n}, {m}, {c})",
                    ind.x.len(),
                    ind.f.len(),
                    ind.g.len()
                ));
            }
            let inside = ind.x.iter().zip(&self.bounds).all(|(v, &(lo, hi))| lo <= *v && *v <= hi);
            let finite = ind.f.iter().chain(&ind.g).all(|v| v.is_finite());
            let cv_fits = match ind.unmeasurable {
                Some(_) => ind.cv == f64::INFINITY,
                None => ind.cv.is_finite() && ind.cv >= 0.0,
            };
            if !inside || !finite || !cv_fits {
                return bad(format!("individual {i} is outside the bounds or not finite"));
            }
        }
        if self.evaluations < self.population_size {
            return bad(format!(
                "{} evaluations cannot have made a population of {}",
                self.evaluations, self.population_size
            ));
        }
        Ok(())
    }

    /// Evaluates designs (in parallel, in order) into individuals, counting the evaluations.
    pub(crate) fn evaluate<P: Problem>(
        &mut self,
        problem: &P,
        xs: Vec<Vec<f64>>,
    ) -> Result<Vec<Individual>, MoeaError> {
        let outcomes = evaluate_batch(problem, &xs)?;
        self.evaluations += xs.len();
        let (m, c) = (problem.objectives(), problem.constraints());
        Ok(xs
            .into_iter()
            .zip(outcomes)
            .map(|(x, outcome)| match outcome {
                Outcome::Evaluated(e) => {
                    let cv = e.violation();
                    Individual { x, f: e.f, g: e.g, cv, rank: 0, crowding: 0.0, unmeasurable: None }
                }
                Outcome::Unmeasurable(reason) => Individual {
                    x,
                    f: vec![0.0; m],
                    g: vec![0.0; c],
                    cv: f64::INFINITY,
                    rank: 0,
                    crowding: 0.0,
                    unmeasurable: Some(reason),
                },
            })
            .collect())
    }

    /// Replaces the population after a survival and counts the generation.
    pub(crate) fn advance(&mut self, survivors: Vec<Individual>) {
        self.population = survivors;
        self.generation += 1;
    }

    /// The run's random stream.
    pub(crate) fn rng(&mut self) -> &mut ChaCha8Rng {
        &mut self.rng
    }

    pub(crate) fn set_population(&mut self, p: Vec<Individual>) {
        self.population = p;
    }

    pub(crate) fn take_population(&mut self) -> Vec<Individual> {
        std::mem::take(&mut self.population)
    }

    /// The population, the bounds and the random stream, borrowed together for variation.
    pub(crate) fn parts(&mut self) -> (&[Individual], &[(f64, f64)], &mut ChaCha8Rng) {
        (&self.population, &self.bounds, &mut self.rng)
    }

    /// Population size N.
    pub fn population_size(&self) -> usize {
        self.population_size
    }

    /// The variable bounds.
    pub fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    /// The current population, sorted by the last survival's preference.
    pub fn population(&self) -> &[Individual] {
        &self.population
    }

    /// Generations completed (0 after initialisation).
    pub fn generation(&self) -> usize {
        self.generation
    }

    /// Designs evaluated so far.
    pub fn evaluations(&self) -> usize {
        self.evaluations
    }

    /// The non-dominated members of the population (rank 0; feasible ones if any exist).
    pub fn front(&self) -> Vec<&Individual> {
        self.population.iter().filter(|i| i.rank == 0).collect()
    }

    /// Objective vectors of [`Self::front`].
    pub fn front_objectives(&self) -> Vec<Vec<f64>> {
        self.front().iter().map(|i| i.f.clone()).collect()
    }
}
