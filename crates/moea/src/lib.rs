//! Generic multi-objective evolutionary optimization. Knows nothing about its problems.
//!
//! - [`problem`]: the [`Problem`] trait (bounds, objectives F, constraints G ≤ 0) and
//!   parallel in-order batch evaluation;
//! - [`dominance`]: dominance, constraint-domination, non-dominated sorting, crowding;
//! - [`operators`]: SBX, polynomial mutation, arithmetic crossover, Gaussian mutation;
//! - [`variation`]: the schemes that make a generation's children from those operators;
//! - [`survival`]: NSGA-II's rank-and-crowding survival;
//! - [`state`]: the population and counters every algorithm shares, and its checkpoints;
//! - [`nsga2`]: NSGA-II as one [`Algorithm`] step per generation;
//! - [`reference`](mod@reference): Das–Dennis and two-layer reference directions;
//! - [`niching`]: NSGA-III's normalisation, association and niching;
//! - [`nsga3`]: NSGA-III on the same state, operators and loop;
//! - [`termination`]: [`run`], termination criteria and why a run stopped;
//! - [`indicators`]: hypervolume, GD, IGD, IGD+;
//! - [`decision`]: extremes, knee and utopia-point selection;
//! - [`problems`]: ZDT1–4, 6 and DTLZ1–4 (any number of objectives) with analytic fronts.
//!
//! ```
//! use moea::{problems::Zdt, run, Algorithm, Nsga2, SbxPm, Termination, Variation};
//! use rand::SeedableRng;
//! let rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
//! let mut alg = Nsga2::new(Zdt::Zdt1, 40, Variation::SbxPm(SbxPm::default()), rng)?;
//! run(&mut alg, &[Termination::Generations(20)], |_| {})?;
//! assert_eq!(alg.state().evaluations(), 40 * 21);
//! # Ok::<(), moea::MoeaError>(())
//! ```
#![warn(missing_docs)]
#![allow(clippy::needless_range_loop)]

pub mod decision;
pub mod dominance;
pub mod error;
pub mod indicators;
pub mod niching;
pub mod nsga2;
pub mod nsga3;
pub mod operators;
pub mod problem;
pub mod problems;
pub mod reference;
pub mod state;
pub mod survival;
pub mod termination;
pub mod variation;

pub use error::MoeaError;
pub use nsga2::{Nsga2, Nsga2State};
pub use nsga3::{Nsga3, Nsga3State};
pub use problem::{evaluate_batch, Evaluation, Outcome, Problem};
pub use state::{Individual, State};
pub use termination::{run, run_with, Algorithm, Checkpoint, Termination, TerminationReason};
pub use variation::{ArithmeticGaussian, SbxPm, Tournament, Variation};
