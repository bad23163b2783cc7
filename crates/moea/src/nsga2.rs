//! NSGA-II (Deb, Pratap, Agarwal & Meyarivan, IEEE TEC 6(2), 2002) as a step-wise state
//! machine: [`Nsga2::new`] samples and evaluates the initial population, [`Algorithm::step`]
//! runs one generation (variation, evaluation, (μ+λ) survival by rank and crowding under
//! constraint-domination), [`crate::run`] loops until a [`crate::Termination`].
//!
//! All randomness comes from the `ChaCha8Rng` passed in and is drawn on the calling thread;
//! only evaluation runs in parallel, so a seed gives bit-identical populations with any
//! number of threads. The state ([`State`]) serialises after any generation, and
//! [`Nsga2::resume`] continues it bit-identically to an uninterrupted run.

use rand_chacha::ChaCha8Rng;

use crate::error::MoeaError;
use crate::problem::Problem;
use crate::state::State;
use crate::survival::rank_and_crowding;
use crate::termination::{Algorithm, Checkpoint};
use crate::variation::Variation;

/// Saved NSGA-II state: the shared [`State`] and the variation scheme.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Nsga2State {
    /// Population, counters, bounds, random stream.
    pub state: State,
    /// The variation scheme.
    pub variation: Variation,
}

/// NSGA-II on a problem it owns.
#[derive(Debug)]
pub struct Nsga2<P> {
    problem: P,
    variation: Variation,
    state: State,
}

impl<P: Problem> Nsga2<P> {
    /// Validates the settings, samples N ≥ 4 designs uniformly in the bounds and evaluates
    /// them.
    pub fn new(
        problem: P,
        population_size: usize,
        variation: Variation,
        rng: ChaCha8Rng,
    ) -> Result<Self, MoeaError> {
        variation.validate()?;
        let mut state = State::initial(&problem, population_size, 4, rng)?;
        let survivors = rank_and_crowding(state.take_population(), population_size);
        state.set_population(survivors);
        Ok(Self { problem, variation, state })
    }

    /// Continues a saved run on `problem`; refuses a state that does not fit it.
    pub fn resume(problem: P, saved: Nsga2State) -> Result<Self, MoeaError> {
        saved.variation.validate()?;
        saved.state.check_against(&problem)?;
        Ok(Self { problem, variation: saved.variation, state: saved.state })
    }

    /// The state to save (a checkpoint).
    pub fn save(&self) -> Nsga2State {
        Nsga2State { state: self.state.clone(), variation: self.variation }
    }

    /// The problem.
    pub fn problem(&self) -> &P {
        &self.problem
    }

    /// The variation scheme.
    pub fn variation(&self) -> &Variation {
        &self.variation
    }
}

impl<P: Problem> Checkpoint for Nsga2<P> {
    type Saved = Nsga2State;

    fn save(&self) -> Nsga2State {
        Nsga2::save(self)
    }
}

impl<P: Problem> Algorithm for Nsga2<P> {
    fn step(&mut self) -> Result<(), MoeaError> {
        let children = self.variation.offspring(&mut self.state);
        let children = self.state.evaluate(&self.problem, children)?;
        let mut merged = self.state.take_population();
        merged.extend(children);
        let survivors = rank_and_crowding(merged, self.state.population_size());
        self.state.advance(survivors);
        Ok(())
    }

    fn state(&self) -> &State {
        &self.state
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problems::Zdt;
    use crate::variation::{ArithmeticGaussian, SbxPm};
    use rand::SeedableRng;

    #[test]
    fn the_arithmetic_gaussian_scheme_makes_the_stated_numbers_of_children() {
        // N = 200: 2·round(0.7·100) = 140 crossover children and round(0.3·200) = 60 mutants.
        let rng = ChaCha8Rng::seed_from_u64(5);
        let v = Variation::ArithmeticGaussian(ArithmeticGaussian::default());
        let mut alg = Nsga2::new(Zdt::Zdt1, 200, v, rng).unwrap();
        assert_eq!(v.offspring(&mut alg.state).len(), 200);
        let odd = Variation::ArithmeticGaussian(ArithmeticGaussian {
            crossover_fraction: 0.5,
            mutation_fraction: 0.25,
            ..ArithmeticGaussian::default()
        });
        assert_eq!(odd.offspring(&mut alg.state).len(), 100 + 50);
        assert_eq!(odd.children(200), 150);
        let sbx = Variation::SbxPm(SbxPm::default());
        assert_eq!(sbx.offspring(&mut alg.state).len(), 200);
    }
}
