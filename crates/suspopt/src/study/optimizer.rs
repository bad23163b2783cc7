//! The optimizer of a study: NSGA-II or NSGA-III on the same problem, state and loop, and
//! its saved state for checkpoints. `auto` runs NSGA-II for two objectives and NSGA-III for
//! three or more (Deb & Jain's reference directions keep a many-objective front spread).

use moea::reference::{das_dennis, das_dennis_count};
use moea::{Algorithm, MoeaError, Nsga2, Nsga3, State};
use rand_chacha::ChaCha8Rng;

use crate::config::{AlgorithmChoice, Scheme};
use crate::error::{Error, Result};
use crate::problem::SuspensionProblem;
pub use crate::studydir::checkpoint::SavedOptimizer;

/// A running optimizer.
pub enum Optimizer<'a> {
    /// NSGA-II.
    Nsga2(Nsga2<&'a SuspensionProblem>),
    /// NSGA-III.
    Nsga3(Nsga3<&'a SuspensionProblem>),
}

/// NSGA-III's reference directions for `m` objectives and a population of `n`: Das–Dennis
/// with `partitions` if given (at least `m` and at most `n` directions), else with the most
/// partitions whose directions the population holds.
pub fn directions(m: usize, n: usize, partitions: Option<usize>) -> Result<Vec<Vec<f64>>> {
    let p = match partitions {
        Some(p) => {
            if p == 0 {
                return Err(Error::input(
                    "partitions = 0 (--partitions, [study] partitions): expected at least 1",
                ));
            }
            let h = das_dennis_count(m, p);
            if h > n {
                return Err(Error::input(format!(
                    "population = {n} (--pop, [study] population) is smaller than the {h} reference directions of --partitions {p} with {m} objectives: give a population of at least {h} or fewer partitions"
                )));
            }
            p
        }
        None => {
            if das_dennis_count(m, 1) > n {
                return Err(Error::input(format!(
                    "population = {n} (--pop, [study] population) is smaller than the {m} reference directions NSGA-III needs for {m} objectives"
                )));
            }
            (1..).take_while(|&p| das_dennis_count(m, p) <= n).last().expect("p = 1 fits")
        }
    };
    let d = das_dennis(m, p).map_err(|e| Error::input(format!("--partitions {p}: {e}")))?;
    if d.len() < m {
        return Err(Error::input(format!(
            "--partitions {p} gives {} reference directions, fewer than the {m} objectives",
            d.len()
        )));
    }
    Ok(d)
}

impl<'a> Optimizer<'a> {
    /// A new run of `choice` (resolved for the problem's objectives).
    pub fn new(
        problem: &'a SuspensionProblem,
        choice: AlgorithmChoice,
        population: usize,
        scheme: Scheme,
        partitions: Option<usize>,
        rng: ChaCha8Rng,
    ) -> Result<std::result::Result<Self, MoeaError>> {
        let m = problem.objectives().len();
        Ok(match choice.resolve(m) {
            AlgorithmChoice::Nsga3 => {
                let d = directions(m, population, partitions)?;
                Nsga3::new(problem, population, d, scheme.variation(true), rng)
                    .map(Optimizer::Nsga3)
            }
            _ => {
                Nsga2::new(problem, population, scheme.variation(false), rng).map(Optimizer::Nsga2)
            }
        })
    }

    /// Continues a saved run.
    pub fn resume(
        problem: &'a SuspensionProblem,
        saved: SavedOptimizer,
    ) -> std::result::Result<Self, MoeaError> {
        match saved {
            SavedOptimizer::Nsga3(s) => Nsga3::resume(problem, s).map(Optimizer::Nsga3),
            SavedOptimizer::Nsga2(s) => Nsga2::resume(problem, s).map(Optimizer::Nsga2),
        }
    }

    /// The state to save.
    pub fn save(&self) -> SavedOptimizer {
        match self {
            Optimizer::Nsga2(a) => SavedOptimizer::Nsga2(a.save()),
            Optimizer::Nsga3(a) => SavedOptimizer::Nsga3(a.save()),
        }
    }

    /// The algorithm's name and, for NSGA-III, its number of reference directions.
    pub fn describe(&self) -> (&'static str, Option<usize>) {
        match self {
            Optimizer::Nsga2(_) => ("nsga2", None),
            Optimizer::Nsga3(a) => ("nsga3", Some(a.directions().len())),
        }
    }
}

impl Algorithm for Optimizer<'_> {
    fn step(&mut self) -> std::result::Result<(), MoeaError> {
        match self {
            Optimizer::Nsga2(a) => a.step(),
            Optimizer::Nsga3(a) => a.step(),
        }
    }

    fn state(&self) -> &State {
        match self {
            Optimizer::Nsga2(a) => a.state(),
            Optimizer::Nsga3(a) => a.state(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directions_fit_the_population_or_are_refused() {
        // 3 objectives, population 200: 18 partitions give 190 directions, 19 would give 210.
        assert_eq!(directions(3, 200, None).unwrap().len(), 190);
        // 6 objectives, population 200: 4 partitions (126); 5 would give 252.
        assert_eq!(directions(6, 200, None).unwrap().len(), 126);
        assert_eq!(directions(3, 92, Some(12)).unwrap().len(), 91);
        let e = directions(3, 40, Some(12)).unwrap_err().to_string();
        assert!(e.contains("population") && e.contains("91"), "{e}");
        assert!(directions(8, 6, None).unwrap_err().to_string().contains("8 reference directions"));
        assert!(directions(3, 92, Some(0)).is_err());
    }
}
