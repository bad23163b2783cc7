//! Variation schemes: how a generation's children are made from the population.
//!
//! - [`SbxPm`]: binary tournament, simulated binary crossover and polynomial mutation, the
//!   reference scheme of NSGA-II (Deb et al. 2002) and pymoo's default.
//! - [`ArithmeticGaussian`]: parents drawn uniformly at random, arithmetic crossover and
//!   Gaussian mutation of a few genes, as in the widely used MATLAB NSGA-II code.

use rand::seq::SliceRandom;
use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::dominance::constrained_dominates;
use crate::error::{invalid, MoeaError};
use crate::operators::{arithmetic_crossover, gaussian_mutation, polynomial_mutation, sbx};
use crate::state::{Individual, State};

/// How the binary tournament of [`SbxPm`] compares two candidates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Tournament {
    /// Constraint-domination, then the larger crowding distance, then a coin (NSGA-II;
    /// pymoo's `comp_by_dom_and_crowding`).
    #[default]
    DominanceCrowding,
    /// The smaller constraint violation, then a coin (NSGA-III; pymoo's
    /// `comp_by_cv_then_random`).
    ViolationRandom,
}

/// Binary tournament, SBX and polynomial mutation with bounds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SbxPm {
    /// Probability that a pair of parents is crossed (default 0.9).
    pub crossover_probability: f64,
    /// SBX distribution index η_c (default 15).
    pub eta_c: f64,
    /// Per-variable mutation probability; `None` is 1/n (default).
    pub mutation_probability: Option<f64>,
    /// Probability that a child is mutated at all (default 1; pymoo's `PM(prob=0.9)` is
    /// 0.9, which [`SbxPm::nsga3`] takes).
    pub mutation_individual_probability: f64,
    /// Polynomial-mutation distribution index η_m (default 20).
    pub eta_m: f64,
    /// How parents are picked.
    pub tournament: Tournament,
}

impl Default for SbxPm {
    fn default() -> Self {
        Self {
            crossover_probability: 0.9,
            eta_c: 15.0,
            mutation_probability: None,
            mutation_individual_probability: 1.0,
            eta_m: 20.0,
            tournament: Tournament::DominanceCrowding,
        }
    }
}

impl SbxPm {
    /// The settings of Deb & Jain's NSGA-III as pymoo runs it: every pair crossed with
    /// η_c = 30, a child mutated with probability 0.9 (then each variable with 1/n, η_m =
    /// 20), tournament on violation then at random.
    pub fn nsga3() -> Self {
        Self {
            crossover_probability: 1.0,
            eta_c: 30.0,
            mutation_individual_probability: 0.9,
            tournament: Tournament::ViolationRandom,
            ..Self::default()
        }
    }
}

/// Random parents, arithmetic crossover and Gaussian mutation: 2·round(p_c·N/2) children
/// by arithmetic crossover (`y1 = αx1 + (1−α)x2`, α ~ U[0, 1] per gene) and round(p_m·N)
/// by Gaussian mutation of ceil(genes·n) genes with σ = sigma·(upper − lower), clipped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ArithmeticGaussian {
    /// Fraction of N made by crossover, p_c (default 0.7).
    pub crossover_fraction: f64,
    /// Fraction of N made by mutation, p_m (default 0.3).
    pub mutation_fraction: f64,
    /// Fraction of the genes mutated (default 0.02).
    pub mutated_genes: f64,
    /// σ as a fraction of each variable's range (default 0.1).
    pub sigma: f64,
}

impl Default for ArithmeticGaussian {
    fn default() -> Self {
        Self { crossover_fraction: 0.7, mutation_fraction: 0.3, mutated_genes: 0.02, sigma: 0.1 }
    }
}

/// The variation scheme of a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Variation {
    /// Tournament, SBX, polynomial mutation.
    SbxPm(SbxPm),
    /// Random parents, arithmetic crossover, Gaussian mutation.
    ArithmeticGaussian(ArithmeticGaussian),
}

impl Variation {
    /// Checks every probability, fraction and distribution index.
    pub fn validate(&self) -> Result<(), MoeaError> {
        let unit = |name: &str, v: f64| {
            if (0.0..=1.0).contains(&v) {
                Ok(())
            } else {
                Err(invalid(name, v, "a probability in [0, 1]"))
            }
        };
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(invalid(name, v, "a finite number > 0"))
            }
        };
        match self {
            Variation::SbxPm(s) => {
                unit("crossover_probability", s.crossover_probability)?;
                if let Some(p) = s.mutation_probability {
                    unit("mutation_probability", p)?;
                }
                unit("mutation_individual_probability", s.mutation_individual_probability)?;
                positive("eta_c", s.eta_c)?;
                positive("eta_m", s.eta_m)
            }
            Variation::ArithmeticGaussian(p) => {
                unit("crossover_fraction", p.crossover_fraction)?;
                unit("mutation_fraction", p.mutation_fraction)?;
                unit("mutated_genes", p.mutated_genes)?;
                positive("sigma", p.sigma)
            }
        }
    }

    /// How many children one generation makes from a population of `n`.
    pub fn children(&self, n: usize) -> usize {
        match self {
            Variation::SbxPm(_) => n,
            Variation::ArithmeticGaussian(p) => {
                2 * (p.crossover_fraction * n as f64 / 2.0).round() as usize
                    + (p.mutation_fraction * n as f64).round() as usize
            }
        }
    }

    /// The children of one generation, drawn from `state`'s random stream.
    pub(crate) fn offspring(&self, state: &mut State) -> Vec<Vec<f64>> {
        match self {
            Variation::SbxPm(s) => sbx_pm(s, state),
            Variation::ArithmeticGaussian(p) => arithmetic_gaussian(p, state),
        }
    }
}

/// One binary tournament of two members drawn at random, by constraint-domination, then
/// the larger crowding distance, then a coin (Deb's NSGA-II): the index of the winner.
fn crowded_tournament(pop: &[Individual], rng: &mut impl Rng) -> usize {
    let n = pop.len();
    let (a, b) = (rng.gen_range(0..n), rng.gen_range(0..n));
    let (pa, pb) = (&pop[a], &pop[b]);
    if constrained_dominates(&pa.f, pa.cv, &pb.f, pb.cv) {
        return a;
    }
    if constrained_dominates(&pb.f, pb.cv, &pa.f, pa.cv) {
        return b;
    }
    if pa.crowding != pb.crowding {
        return if pa.crowding > pb.crowding { a } else { b };
    }
    if rng.gen::<bool>() {
        a
    } else {
        b
    }
}

/// The contestants of `count` binary tournaments on random permutations of the population
/// (pymoo's `TournamentSelection`): every member meets the same number of rivals, give or
/// take one.
fn permuted_pairs(count: usize, size: usize, rng: &mut impl Rng) -> Vec<(usize, usize)> {
    let mut slots = Vec::with_capacity(2 * count + size);
    while slots.len() < 2 * count {
        let mut p: Vec<usize> = (0..size).collect();
        p.shuffle(rng);
        slots.extend(p);
    }
    slots.chunks(2).take(count).map(|c| (c[0], c[1])).collect()
}

/// The winner of a tournament by violation, then at random.
fn violation_then_random(pop: &[Individual], a: usize, b: usize, rng: &mut impl Rng) -> usize {
    let (pa, pb) = (&pop[a], &pop[b]);
    if (pa.cv > 0.0 || pb.cv > 0.0) && pa.cv != pb.cv {
        return if pa.cv < pb.cv { a } else { b };
    }
    if rng.gen::<bool>() {
        a
    } else {
        b
    }
}

fn sbx_pm(s: &SbxPm, state: &mut State) -> Vec<Vec<f64>> {
    let n = state.population_size();
    let (pop, bounds, rng) = state.parts();
    let pm = s.mutation_probability.unwrap_or(1.0 / bounds.len() as f64);
    let mut out = Vec::with_capacity(n);
    // Violation-then-random tournaments run on permutations, all drawn first (pymoo);
    // dominance-and-crowding ones pick contestants one at a time (Deb's NSGA-II).
    let mut drawn = match s.tournament {
        Tournament::ViolationRandom => {
            let pairs = permuted_pairs(2 * n.div_ceil(2), pop.len(), rng);
            let winners: Vec<usize> =
                pairs.into_iter().map(|(a, b)| violation_then_random(pop, a, b, rng)).collect();
            Some(winners.into_iter())
        }
        Tournament::DominanceCrowding => None,
    };
    while out.len() < n {
        let (a, b) = match drawn.as_mut() {
            Some(w) => (w.next().expect("enough winners"), w.next().expect("enough winners")),
            None => (crowded_tournament(pop, rng), crowded_tournament(pop, rng)),
        };
        let (p1, p2) = (&pop[a].x, &pop[b].x);
        let (mut c1, mut c2) = if rng.gen::<f64>() < s.crossover_probability {
            sbx(p1, p2, bounds, s.eta_c, rng)
        } else {
            (p1.clone(), p2.clone())
        };
        for c in [&mut c1, &mut c2] {
            // No coin at probability 1: NSGA-II's stream is that of a plain mutation.
            let p = s.mutation_individual_probability;
            if p >= 1.0 || rng.gen::<f64>() < p {
                polynomial_mutation(c, bounds, pm, s.eta_m, rng);
            }
        }
        out.push(c1);
        if out.len() < n {
            out.push(c2);
        }
    }
    out
}

fn arithmetic_gaussian(p: &ArithmeticGaussian, state: &mut State) -> Vec<Vec<f64>> {
    let n = state.population_size();
    let (pop, bounds, rng) = state.parts();
    let size = pop.len();
    let pairs = (p.crossover_fraction * n as f64 / 2.0).round() as usize;
    let mutants = (p.mutation_fraction * n as f64).round() as usize;
    let genes = ((p.mutated_genes * bounds.len() as f64).ceil() as usize).max(1);
    let mut out = Vec::with_capacity(2 * pairs + mutants);
    for _ in 0..pairs {
        let (a, b) = (rng.gen_range(0..size), rng.gen_range(0..size));
        let (c1, c2) = arithmetic_crossover(&pop[a].x, &pop[b].x, rng);
        out.push(c1);
        out.push(c2);
    }
    for _ in 0..mutants {
        let mut c = pop[rng.gen_range(0..size)].x.clone();
        gaussian_mutation(&mut c, bounds, genes, p.sigma, rng);
        out.push(c);
    }
    out
}
