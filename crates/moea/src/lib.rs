//! Generic multi-objective evolutionary optimization. Knows nothing about cars.
//!
//! - [`problem`]: the [`Problem`] trait (bounds, objectives F, constraints G ≤ 0) and
//!   parallel in-order batch evaluation;
//! - [`dominance`]: dominance, constraint-domination, non-dominated sorting, crowding;
//! - [`operators`]: SBX, polynomial mutation, arithmetic crossover, Gaussian mutation;
//! - [`nsga2`]: NSGA-II as a step-wise state machine with [`run`], termination and observers;
//! - [`indicators`]: hypervolume, GD, IGD, IGD+;
//! - [`decision`]: extremes, knee and utopia-point selection;
//! - [`problems`]: ZDT1–4, 6 and DTLZ1, 2 with analytic fronts.
//!
//! ```
//! use moea::{problems::Zdt, run, Nsga2, SbxPm, Termination, Variation};
//! use rand::SeedableRng;
//! let rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
//! let mut alg = Nsga2::new(&Zdt::Zdt1, 40, Variation::SbxPm(SbxPm::default()), rng)?;
//! run(&mut alg, &Zdt::Zdt1, &[Termination::Generations(20)], |_| {})?;
//! assert_eq!(alg.evaluations, 40 * 21);
//! # Ok::<(), moea::MoeaError>(())
//! ```
#![warn(missing_docs)]
#![allow(clippy::needless_range_loop)]

pub mod decision;
pub mod dominance;
pub mod error;
pub mod indicators;
pub mod nsga2;
pub mod operators;
pub mod problem;
pub mod problems;

pub use error::MoeaError;
pub use nsga2::{
    run, Individual, Nsga2, PaperScheme, SbxPm, Termination, TerminationReason, Variation,
};
pub use problem::{evaluate_batch, Evaluation, Problem};
