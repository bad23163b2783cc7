//! NSGA-II (Deb, Pratap, Agarwal & Meyarivan, IEEE TEC 6(2), 2002) with two variation
//! schemes, as a step-wise state machine: [`Nsga2::new`] samples and evaluates the initial
//! population, [`Nsga2::step`] runs one generation (variation, evaluation, (μ+λ) survival by
//! rank and crowding under constraint-domination), [`run`] loops until a [`Termination`].
//!
//! All randomness comes from the `ChaCha8Rng` passed in and is drawn on the calling thread;
//! only evaluation runs in parallel, so a seed gives bit-identical populations with any
//! number of threads. The whole state serialises after any generation (checkpoints), and a
//! resumed run is bit-identical to an uninterrupted one.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::dominance::{constrained_dominates, crowding_distance, non_dominated_sort};
use crate::error::{invalid, MoeaError};
use crate::indicators::hypervolume;
use crate::operators::{arithmetic_crossover, gaussian_mutation, polynomial_mutation, sbx};
use crate::problem::{evaluate_batch, Problem};

/// Binary tournament on (rank, crowding), SBX and polynomial mutation: the reference
/// scheme (Deb 2002; pymoo's defaults).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SbxPm {
    /// Probability that a pair of parents is crossed (default 0.9).
    pub crossover_probability: f64,
    /// SBX distribution index η_c (default 15).
    pub eta_c: f64,
    /// Per-variable mutation probability; `None` is 1/n (default).
    pub mutation_probability: Option<f64>,
    /// Polynomial-mutation distribution index η_m (default 20).
    pub eta_m: f64,
}

impl Default for SbxPm {
    fn default() -> Self {
        Self { crossover_probability: 0.9, eta_c: 15.0, mutation_probability: None, eta_m: 20.0 }
    }
}

/// The seed paper's scheme (SPEC §4), as the widely used MATLAB NSGA-II code does it:
/// parents drawn uniformly at random, 2·round(p_c·N/2) children by arithmetic crossover,
/// round(p_m·N) children by Gaussian mutation of ceil(genes·n) genes with
/// σ = sigma·(upper − lower), clipped; parents and children merged and the best N kept.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PaperScheme {
    /// Fraction of N made by crossover, p_c (default 0.7).
    pub crossover_fraction: f64,
    /// Fraction of N made by mutation, p_m (default 0.3).
    pub mutation_fraction: f64,
    /// Fraction of the genes mutated (default 0.02).
    pub mutated_genes: f64,
    /// σ as a fraction of each variable's range (default 0.1).
    pub sigma: f64,
}

impl Default for PaperScheme {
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
    Paper(PaperScheme),
}

impl Variation {
    /// The scheme's name as used on the command line: `sbx-pm` or `paper`.
    pub fn name(&self) -> &'static str {
        match self {
            Variation::SbxPm(_) => "sbx-pm",
            Variation::Paper(_) => "paper",
        }
    }

    fn validate(&self) -> Result<(), MoeaError> {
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
                positive("eta_c", s.eta_c)?;
                positive("eta_m", s.eta_m)
            }
            Variation::Paper(p) => {
                unit("crossover_fraction", p.crossover_fraction)?;
                unit("mutation_fraction", p.mutation_fraction)?;
                unit("mutated_genes", p.mutated_genes)?;
                positive("sigma", p.sigma)
            }
        }
    }
}

/// One member of the population.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Individual {
    /// Design variables.
    pub x: Vec<f64>,
    /// Objectives.
    pub f: Vec<f64>,
    /// Constraints (≤ 0 satisfied).
    pub g: Vec<f64>,
    /// Total constraint violation.
    pub cv: f64,
    /// Non-domination rank in the last survival (0 = first front).
    pub rank: usize,
    /// Crowding distance in the last survival (+∞ at a front's ends; `"inf"` in JSON).
    #[serde(with = "extended_f64")]
    pub crowding: f64,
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

/// The optimizer's whole state after a generation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Nsga2 {
    /// Population size N.
    pub population_size: usize,
    /// The variation scheme.
    pub variation: Variation,
    bounds: Vec<(f64, f64)>,
    /// The current population, sorted by (rank, −crowding).
    pub population: Vec<Individual>,
    /// Generations completed (0 after initialisation).
    pub generation: usize,
    /// Designs evaluated so far.
    pub evaluations: usize,
    rng: ChaCha8Rng,
}

impl Nsga2 {
    /// Validates the settings, samples N designs uniformly in the bounds and evaluates them.
    pub fn new<P: Problem>(
        problem: &P,
        population_size: usize,
        variation: Variation,
        mut rng: ChaCha8Rng,
    ) -> Result<Self, MoeaError> {
        if population_size < 4 {
            return Err(invalid("population", population_size, "at least 4"));
        }
        variation.validate()?;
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
            variation,
            bounds,
            population: Vec::new(),
            generation: 0,
            evaluations: 0,
            rng,
        };
        let pop = s.evaluate(problem, xs)?;
        s.population = survive(pop, population_size);
        Ok(s)
    }

    /// The variable bounds.
    pub fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    fn evaluate<P: Problem>(
        &mut self,
        problem: &P,
        xs: Vec<Vec<f64>>,
    ) -> Result<Vec<Individual>, MoeaError> {
        let evals = evaluate_batch(problem, &xs)?;
        self.evaluations += xs.len();
        Ok(xs
            .into_iter()
            .zip(evals)
            .map(|(x, e)| {
                let cv = e.violation();
                Individual { x, f: e.f, g: e.g, cv, rank: 0, crowding: 0.0 }
            })
            .collect())
    }

    /// One generation: offspring, their evaluation, and (μ+λ) survival.
    pub fn step<P: Problem>(&mut self, problem: &P) -> Result<(), MoeaError> {
        let children = match self.variation {
            Variation::SbxPm(s) => self.offspring_sbx_pm(&s),
            Variation::Paper(p) => self.offspring_paper(&p),
        };
        let children = self.evaluate(problem, children)?;
        let mut merged = std::mem::take(&mut self.population);
        merged.extend(children);
        self.population = survive(merged, self.population_size);
        self.generation += 1;
        Ok(())
    }

    fn tournament(&mut self) -> usize {
        let n = self.population.len();
        let (a, b) = (self.rng.gen_range(0..n), self.rng.gen_range(0..n));
        let (pa, pb) = (&self.population[a], &self.population[b]);
        // pymoo's `comp_by_dom_and_crowding`: constraint-domination first, then crowding.
        if constrained_dominates(&pa.f, pa.cv, &pb.f, pb.cv) {
            return a;
        }
        if constrained_dominates(&pb.f, pb.cv, &pa.f, pa.cv) {
            return b;
        }
        if pa.crowding != pb.crowding {
            return if pa.crowding > pb.crowding { a } else { b };
        }
        if self.rng.gen::<bool>() {
            a
        } else {
            b
        }
    }

    fn offspring_sbx_pm(&mut self, s: &SbxPm) -> Vec<Vec<f64>> {
        let n = self.population_size;
        let nvar = self.bounds.len();
        let pm = s.mutation_probability.unwrap_or(1.0 / nvar as f64);
        let mut out = Vec::with_capacity(n);
        while out.len() < n {
            let (a, b) = (self.tournament(), self.tournament());
            let (p1, p2) = (self.population[a].x.clone(), self.population[b].x.clone());
            let (mut c1, mut c2) = if self.rng.gen::<f64>() < s.crossover_probability {
                sbx(&p1, &p2, &self.bounds, s.eta_c, &mut self.rng)
            } else {
                (p1, p2)
            };
            polynomial_mutation(&mut c1, &self.bounds, pm, s.eta_m, &mut self.rng);
            polynomial_mutation(&mut c2, &self.bounds, pm, s.eta_m, &mut self.rng);
            out.push(c1);
            if out.len() < n {
                out.push(c2);
            }
        }
        out
    }

    fn offspring_paper(&mut self, p: &PaperScheme) -> Vec<Vec<f64>> {
        let n = self.population_size;
        let pop = self.population.len();
        let nvar = self.bounds.len();
        let pairs = (p.crossover_fraction * n as f64 / 2.0).round() as usize;
        let mutants = (p.mutation_fraction * n as f64).round() as usize;
        let genes = ((p.mutated_genes * nvar as f64).ceil() as usize).max(1);
        let mut out = Vec::with_capacity(2 * pairs + mutants);
        for _ in 0..pairs {
            let (a, b) = (self.rng.gen_range(0..pop), self.rng.gen_range(0..pop));
            let (c1, c2) =
                arithmetic_crossover(&self.population[a].x, &self.population[b].x, &mut self.rng);
            out.push(c1);
            out.push(c2);
        }
        for _ in 0..mutants {
            let a = self.rng.gen_range(0..pop);
            let mut c = self.population[a].x.clone();
            gaussian_mutation(&mut c, &self.bounds, genes, p.sigma, &mut self.rng);
            out.push(c);
        }
        out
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

/// Keeps the best `n` of `pop` by non-domination rank, then crowding distance (descending),
/// ties broken by position; sets rank and crowding; returns them in that order.
fn survive(pop: Vec<Individual>, n: usize) -> Vec<Individual> {
    let f: Vec<Vec<f64>> = pop.iter().map(|i| i.f.clone()).collect();
    let cv: Vec<f64> = pop.iter().map(|i| i.cv).collect();
    let fronts = non_dominated_sort(&f, &cv);
    let mut keep: Vec<(usize, usize, f64)> = Vec::with_capacity(n);
    for (rank, front) in fronts.iter().enumerate() {
        if keep.len() >= n {
            break;
        }
        let d = crowding_distance(&f, front);
        let mut members: Vec<(usize, usize, f64)> =
            front.iter().zip(d).map(|(&i, c)| (i, rank, c)).collect();
        if keep.len() + members.len() > n {
            members.sort_by(|a, b| b.2.total_cmp(&a.2).then(a.0.cmp(&b.0)));
            members.truncate(n - keep.len());
        }
        keep.extend(members);
    }
    keep.sort_by(|a, b| a.1.cmp(&b.1).then(b.2.total_cmp(&a.2)).then(a.0.cmp(&b.0)));
    let mut slots: Vec<Option<Individual>> = pop.into_iter().map(Some).collect();
    keep.into_iter()
        .map(|(i, rank, crowding)| {
            let mut ind = slots[i].take().expect("each index kept once");
            ind.rank = rank;
            ind.crowding = crowding;
            ind
        })
        .collect()
}

/// When to stop.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Termination {
    /// After this many generations.
    Generations(usize),
    /// Once this many designs have been evaluated (checked after each generation).
    Evaluations(usize),
    /// When the hypervolume of the front (reference point given) changed by less than `tol`
    /// relative over the last `window` generations.
    Stagnation {
        /// Reference point of the hypervolume.
        reference: Vec<f64>,
        /// Window in generations.
        window: usize,
        /// Relative tolerance.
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

/// Steps `alg` until any of `stop` holds, calling `observer` after every generation
/// (and once before the first). Returns why it stopped.
pub fn run<P: Problem>(
    alg: &mut Nsga2,
    problem: &P,
    stop: &[Termination],
    mut observer: impl FnMut(&Nsga2),
) -> Result<TerminationReason, MoeaError> {
    let mut history: Vec<f64> = Vec::new();
    observer(alg);
    loop {
        for t in stop {
            match t {
                Termination::Generations(g) if alg.generation >= *g => {
                    return Ok(TerminationReason::Generations)
                }
                Termination::Evaluations(e) if alg.evaluations >= *e => {
                    return Ok(TerminationReason::Evaluations)
                }
                Termination::Stagnation { reference, window, tol } => {
                    history.push(hypervolume(&alg.front_objectives(), reference));
                    if history.len() > *window {
                        let old = history[history.len() - 1 - window];
                        let new = *history.last().unwrap();
                        if (new - old).abs() <= tol * new.abs().max(f64::MIN_POSITIVE) {
                            return Ok(TerminationReason::Stagnation);
                        }
                    }
                }
                _ => {}
            }
        }
        alg.step(problem)?;
        observer(alg);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problems::Zdt;
    use rand::SeedableRng;

    #[test]
    fn the_paper_scheme_makes_the_stated_numbers_of_children() {
        // N = 200: 2·round(0.7·100) = 140 crossover children and round(0.3·200) = 60 mutants.
        let rng = ChaCha8Rng::seed_from_u64(5);
        let mut alg =
            Nsga2::new(&Zdt::Zdt1, 200, Variation::Paper(PaperScheme::default()), rng).unwrap();
        assert_eq!(alg.offspring_paper(&PaperScheme::default()).len(), 200);
        let odd = PaperScheme {
            crossover_fraction: 0.5,
            mutation_fraction: 0.25,
            ..PaperScheme::default()
        };
        assert_eq!(alg.offspring_paper(&odd).len(), 100 + 50);
        assert_eq!(alg.offspring_sbx_pm(&SbxPm::default()).len(), 200);
    }
}
