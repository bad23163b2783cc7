//! One Pareto study: NSGA-II on the suspension problem, with its history, checkpoints and
//! progress, and the feasible front it finds with its extremes and knee.

use std::path::PathBuf;
use std::time::Instant;

use moea::decision::{extremes, knee};
use moea::dominance::lexicographic;
use moea::indicators::hypervolume;
use moea::{Algorithm, State};
use rand::SeedableRng;
use rayon::prelude::*;

use crate::config::{AlgorithmChoice, Knee, Scheme};
use crate::error::{Error, Result};
use crate::measure::Values;
use crate::objectives::Objective;
use crate::problem::SuspensionProblem;
use crate::study::optimizer::Optimizer;
use crate::study::progress::{Bar, Progress};
use crate::studydir::checkpoint::Checkpoint;
use crate::studydir::HistoryRow;

/// A design of a front with its measured values and objective values.
#[derive(Debug, Clone, PartialEq)]
pub struct FrontPoint {
    /// The design variables' values.
    pub design: Vec<f64>,
    /// The values of the study's columns ([`StudyResult::columns`]), re-measured by the
    /// same functions as `suspopt evaluate`.
    pub values: Vec<f64>,
    /// The study's objective values.
    pub f: Vec<f64>,
}

/// What a finished study gives.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyResult {
    /// Name, e.g. `SA-TF`.
    pub name: String,
    /// Objectives in order.
    pub objectives: Vec<Objective>,
    /// The design variables, the first columns of its front file.
    pub variables: Vec<&'static str>,
    /// The columns of its front file after them: every metric of every scenario, then the
    /// objectives that are not among them.
    pub columns: Vec<Objective>,
    /// Seed of this study.
    pub seed: u64,
    /// Every non-dominated feasible design of the final population, sorted by the
    /// objectives (lexicographically); exact duplicates removed.
    pub front: Vec<FrontPoint>,
    /// Per generation.
    pub history: Vec<HistoryRow>,
    /// The fixed hypervolume reference point: 1.1 × the worst value of each objective in
    /// the initial population.
    pub reference: Vec<f64>,
    /// Indices in `front` of the best point of each objective (X, Y, …).
    pub extremes: Vec<usize>,
    /// Index in `front` of the trade-off point Z.
    pub knee: usize,
    /// Index in `front` of the point nearest the normalised utopia point (U), for three or
    /// more objectives.
    pub utopia: Option<usize>,
    /// W's objective values (none if W cannot be measured in some scenario).
    pub w_objectives: Option<Vec<f64>>,
    /// The optimizer's name and NSGA-III's number of reference directions.
    pub algorithm: (&'static str, Option<usize>),
    /// Evaluations used.
    pub evaluations: usize,
    /// Designs of the final population that could not be measured in some scenario, and
    /// the reason for the first of them.
    pub unmeasured: (usize, Option<String>),
    /// Wall time of this process's part of the study, s.
    pub wall_time: f64,
}

/// Settings of one study run.
pub struct StudyRun {
    /// Name (file stem), e.g. `SA-TF`.
    pub name: String,
    /// The problem.
    pub problem: SuspensionProblem,
    /// Seed.
    pub seed: u64,
    /// Population size.
    pub population: usize,
    /// Generations.
    pub generations: usize,
    /// Variation scheme.
    pub scheme: Scheme,
    /// Knee method.
    pub knee: Knee,
    /// The optimizer.
    pub algorithm: AlgorithmChoice,
    /// NSGA-III's partitions, if given.
    pub partitions: Option<usize>,
    /// Where the checkpoint goes (`None`: none).
    pub checkpoint: Option<PathBuf>,
    /// Continue from the checkpoint if there is one.
    pub resume: bool,
    /// Progress reporting.
    pub progress: Progress,
    /// Asked after every generation whether to stop (Python's Ctrl-C): `true` ends the run
    /// with [`Error::Interrupted`]. `None`: the run goes to its budget.
    pub interrupt: Option<Interrupt>,
}

/// Whether a run should stop now; called on the thread that runs the study.
pub type Interrupt = Box<dyn Fn() -> bool + Send + Sync>;

impl StudyRun {
    /// Keeps its checkpoint in `dir` (the directory the run writes: see
    /// [`crate::studydir::Workspace`]).
    pub fn relocate(&mut self, dir: &crate::studydir::StudyDir) {
        if self.checkpoint.is_some() {
            self.checkpoint = Some(dir.checkpoint(&self.name));
        }
    }

    fn context(&self) -> String {
        format!("study {}", self.name)
    }

    /// The checkpoint to resume from, checked against this study: `None` when not resuming
    /// or when the study has none yet. Reads only; a run checks every study's checkpoint
    /// this way before it writes anything.
    pub fn checkpoint_to_resume(&self) -> Result<Option<Checkpoint>> {
        let Some(path) = self.checkpoint.as_ref().filter(|p| self.resume && p.exists()) else {
            return Ok(None);
        };
        let c = Checkpoint::read(path)?;
        if c.settings != self.fingerprint() {
            return Err(Error::input(format!(
                "--resume: the checkpoint of study {} ({}) was made with other settings (vehicle, bounds, road, objectives, seed, population or scheme); run without --resume",
                self.name,
                path.display()
            )));
        }
        let generation = c.state.state().generation();
        if generation > self.generations {
            return Err(Error::input(format!(
                "--resume: the checkpoint of study {} is at generation {generation}, beyond --generations {}; run without --resume",
                self.name, self.generations
            )));
        }
        if c.history.len() != generation + 1 || c.reference.len() != self.problem.objectives().len()
        {
            return Err(Error::damaged(path, "its history does not match its state"));
        }
        c.state
            .state()
            .check_against(&self.problem)
            .map_err(|e| Error::damaged(path, e.to_string()))?;
        Ok(Some(c))
    }

    /// Runs (or resumes) the study to its generation budget, through the optimizer's
    /// driver: after every generation the observer records the history, reports progress
    /// and, every ten generations and at the end, saves the checkpoint.
    pub fn run(self) -> Result<StudyResult> {
        let start = Instant::now();
        let m = self.problem.objectives().len();
        let optimizer = |e| Error::Optimizer { context: self.context(), source: e };
        let (mut alg, mut history, reference) = match self.checkpoint_to_resume()? {
            Some(c) => {
                let path = self.checkpoint.as_ref().expect("a checkpoint was read");
                let alg = Optimizer::resume(&self.problem, c.state)
                    .map_err(|e| Error::damaged(path, e.to_string()))?;
                (alg, c.history, c.reference)
            }
            None => {
                let rng = rand_chacha::ChaCha8Rng::seed_from_u64(self.seed);
                let alg = Optimizer::new(
                    &self.problem,
                    self.algorithm,
                    self.population,
                    self.scheme,
                    self.partitions,
                    rng,
                )?
                .map_err(optimizer)?;
                // Over the measured designs (all of them if none is).
                let pop = alg.state().population();
                let measured: Vec<&moea::Individual> =
                    pop.iter().filter(|i| i.unmeasurable.is_none()).collect();
                let pool = if measured.is_empty() { pop.iter().collect() } else { measured };
                let reference: Vec<f64> = (0..m)
                    .map(|k| 1.1 * pool.iter().map(|i| i.f[k]).fold(f64::NEG_INFINITY, f64::max))
                    .collect();
                (alg, Vec::new(), reference)
            }
        };
        let bar = Bar::new(self.progress, &self.name, self.generations);
        let resumed_at = history.last().map(|h| h.generation);
        let stop = [moea::Termination::Generations(self.generations)];
        moea::run_with(&mut alg, &stop, |a: &Optimizer<'_>| {
            if self.interrupt.as_ref().is_some_and(|stop| stop()) {
                return Err(StudyStop::Other(Error::Interrupted(self.context())));
            }
            let s = a.state();
            if resumed_at == Some(s.generation()) {
                // The resumed state: recorded and saved before.
                return Ok(());
            }
            history.push(record(s, &reference));
            let hv = history.last().map_or(0.0, |h| h.hypervolume);
            if s.generation() > 0 {
                bar.update(s.generation(), s.evaluations(), hv);
            }
            let due = s.generation().is_multiple_of(10) || s.generation() == self.generations;
            if s.generation() > 0 && due {
                self.save(a, &history, &reference)?;
            }
            Ok::<(), StudyStop>(())
        })
        .map_err(|e| match e {
            StudyStop::Optimizer(e) => optimizer(e),
            StudyStop::Other(e) => e,
        })?;
        let s = alg.state();
        bar.finish(s.generation(), s.evaluations(), history.last().map_or(0.0, |h| h.hypervolume));
        let front = self.final_front(s)?;
        let objs: Vec<Vec<f64>> = front.iter().map(|p| p.f.clone()).collect();
        let Some(z) = knee(&objs, self.knee.method()) else {
            return Err(Error::Failed(format!(
                "study {}: no feasible design in the final population; the constraints may be too tight",
                self.name
            )));
        };
        let unmeasured = unmeasured(s);
        let algorithm = alg.describe();
        Ok(StudyResult {
            name: self.name.clone(),
            objectives: self.problem.objectives().to_vec(),
            variables: self.problem.variables().names().to_vec(),
            columns: self.problem.columns(),
            unmeasured,
            seed: self.seed,
            extremes: extremes(&objs),
            knee: z,
            utopia: (m >= 3).then(|| knee(&objs, moea::decision::KneeMethod::Utopia)).flatten(),
            algorithm,
            w_objectives: self
                .problem
                .measure(&self.problem.reference())
                .ok()
                .map(|m| self.problem.objective_values(&m)),
            front,
            history,
            reference,
            evaluations: s.evaluations(),
            wall_time: start.elapsed().as_secs_f64(),
        })
    }

    fn save(&self, alg: &Optimizer<'_>, history: &[HistoryRow], reference: &[f64]) -> Result<()> {
        let Some(path) = &self.checkpoint else { return Ok(()) };
        Checkpoint {
            settings: self.fingerprint(),
            state: alg.save(),
            history: history.to_vec(),
            reference: reference.to_vec(),
        }
        .write(path)
    }

    /// The settings that make the study what it is (not its generation budget, which a
    /// resumed run may extend).
    fn fingerprint(&self) -> serde_json::Value {
        let p = &self.problem;
        let mut value = serde_json::json!({
            "suspopt": env!("CARGO_PKG_VERSION"),
            "scenarios": p.scenarios(),
            "variables": p.variables().names(),
            "bounds": p.variables().bounds(),
            "objectives": p.objectives(),
            "constraints": p.constraints(),
            "weighting": p.weighting(),
            "seed": self.seed,
            "population": self.population,
            "scheme": self.scheme,
        });
        // NSGA-II runs keep the fingerprint of earlier releases (their checkpoints resume).
        let algorithm = self.algorithm.resolve(p.objectives().len());
        if algorithm == AlgorithmChoice::Nsga3 {
            value["algorithm"] = serde_json::json!(algorithm.name());
            value["partitions"] = serde_json::json!(self.partitions);
        }
        value
    }

    /// The feasible first front of the final population, duplicates removed, re-measured
    /// for every column, sorted by the objectives.
    fn final_front(&self, state: &State) -> Result<Vec<FrontPoint>> {
        let mut xs: Vec<Vec<f64>> =
            state.front().iter().filter(|i| i.is_feasible()).map(|i| i.x.clone()).collect();
        xs.sort_by(|a, b| lexicographic(a, b));
        xs.dedup();
        let designs = xs;
        let measured: Vec<Vec<Values>> =
            designs.par_iter().map(|d| self.problem.measure(d)).collect::<Result<_, _>>().map_err(
                |f| Error::model(format!("{}, {}", self.context(), f.scenario), f.error),
            )?;
        let plan = self.problem.plan();
        let mut front: Vec<FrontPoint> = designs
            .into_iter()
            .zip(measured)
            .map(|(design, m)| FrontPoint {
                design,
                f: plan.objective_values(&m),
                values: plan.column_values(&m),
            })
            .collect();
        front.sort_by(|a, b| lexicographic(&a.f, &b.f));
        Ok(front)
    }
}

/// Why a study's loop stopped early: the optimizer's error, or the observer's own (a
/// checkpoint that could not be written).
enum StudyStop {
    Optimizer(moea::MoeaError),
    Other(Error),
}

impl From<moea::MoeaError> for StudyStop {
    fn from(e: moea::MoeaError) -> Self {
        StudyStop::Optimizer(e)
    }
}

impl From<Error> for StudyStop {
    fn from(e: Error) -> Self {
        StudyStop::Other(e)
    }
}

/// The designs of the final population that could not be measured, and the reason of the
/// first, as the problem gave it.
fn unmeasured(state: &State) -> (usize, Option<String>) {
    let failed: Vec<&moea::Individual> =
        state.population().iter().filter(|i| i.unmeasurable.is_some()).collect();
    let reason = failed
        .first()
        .and_then(|i| Some(format!("design {:?}: {}", i.x, i.unmeasurable.as_ref()?)));
    (failed.len(), reason)
}

/// Samples of the hypervolume estimate for four or more objectives.
pub const HYPERVOLUME_SAMPLES: usize = 20_000;

/// The hypervolume of a front: exact for up to three objectives, else a Monte Carlo
/// estimate of [`HYPERVOLUME_SAMPLES`] seeded samples (exact methods grow as n^{m−1}: a
/// front of 200 in six objectives would take hours per generation).
pub fn front_hypervolume(front: &[Vec<f64>], reference: &[f64]) -> f64 {
    if reference.len() <= 3 {
        hypervolume(front, reference)
    } else {
        moea::indicators::hypervolume_estimate(front, reference, HYPERVOLUME_SAMPLES, 0)
    }
}

/// One generation's record: hypervolume of the feasible first front, best objectives of
/// the feasible designs (NaN while there are none).
fn record(s: &State, reference: &[f64]) -> HistoryRow {
    let front: Vec<Vec<f64>> =
        s.front().iter().filter(|i| i.is_feasible()).map(|i| i.f.clone()).collect();
    let m = reference.len();
    let feasible: Vec<&moea::Individual> =
        s.population().iter().filter(|i| i.is_feasible()).collect();
    HistoryRow {
        generation: s.generation(),
        evaluations: s.evaluations(),
        hypervolume: front_hypervolume(&front, reference),
        best: (0..m)
            .map(|k| feasible.iter().map(|i| i.f[k]).fold(f64::INFINITY, f64::min).min(f64::MAX))
            .collect(),
    }
}
