//! One Pareto study: NSGA-II on the suspension problem with history, checkpoints and
//! progress, and the front it finds with its X, Y and Z points.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use moea::decision::{extremes, knee, KneeMethod};
use moea::indicators::hypervolume;
use moea::{Nsga2, PaperScheme, SbxPm, Variation};
use rand::SeedableRng;
use rayon::prelude::*;
use ride::{Design, RideMetrics};
use serde::{Deserialize, Serialize};

use crate::config::{Knee, Scheme};
use crate::objectives::{Objective, SuspensionProblem};
use crate::output::write_atomic;

/// A design of a front with its six metrics and objective values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrontPoint {
    /// The design variables.
    pub design: Design,
    /// The six metrics (re-evaluated, the same function as `suspopt evaluate`).
    pub metrics: RideMetrics,
    /// The study's objective values.
    pub f: Vec<f64>,
}

/// One generation's record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HistoryRow {
    /// Generation (0 = initial population).
    pub generation: usize,
    /// Designs evaluated so far.
    pub evaluations: usize,
    /// Hypervolume of the first front for the study's fixed reference point.
    pub hypervolume: f64,
    /// Best value of each objective in the population.
    pub best: Vec<f64>,
}

/// What a finished study gives.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyResult {
    /// Name, e.g. `SA-TF`.
    pub name: String,
    /// Objectives in order.
    pub objectives: Vec<Objective>,
    /// Seed of this study.
    pub seed: u64,
    /// Every non-dominated (feasible) design of the final population, sorted by the first
    /// objective; exact duplicates removed.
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
    /// Evaluations used.
    pub evaluations: usize,
    /// Wall time, s (not part of any compared output).
    pub wall_time: f64,
}

/// A checkpoint of a study in progress.
#[derive(Serialize, Deserialize)]
struct Checkpoint {
    /// What the study is (problem, seed, population, scheme): a checkpoint only resumes the
    /// study that wrote it.
    settings: serde_json::Value,
    state: Nsga2,
    history: Vec<HistoryRow>,
    reference: Vec<f64>,
    wall_time: f64,
}

/// How a study reports progress.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Progress {
    /// Nothing.
    Quiet,
    /// A bar per study if stderr is a terminal, else a plain line every 10 % of the budget.
    Auto,
}

/// Settings of one study run.
pub struct StudyRun<'a> {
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
    /// Where checkpoints go (`None`: none).
    pub checkpoint_dir: Option<&'a Path>,
    /// Continue from a checkpoint if there is one.
    pub resume: bool,
    /// Progress reporting.
    pub progress: Progress,
}

/// Variation of a scheme with the reference defaults.
pub fn variation(s: Scheme) -> Variation {
    match s {
        Scheme::SbxPm => Variation::SbxPm(SbxPm::default()),
        Scheme::Paper => Variation::Paper(PaperScheme::default()),
    }
}

impl StudyRun<'_> {
    fn checkpoint_path(&self) -> Option<PathBuf> {
        self.checkpoint_dir.map(|d| d.join(format!("{}.json", self.name)))
    }

    /// Runs (or resumes) the study to its generation budget.
    pub fn run(self) -> Result<StudyResult> {
        let start = Instant::now();
        let problem = &self.problem;
        let m = problem.objectives.len();
        let saved: Option<Checkpoint> = match (self.resume, self.checkpoint_path()) {
            (true, Some(p)) if p.exists() => Some(
                serde_json::from_slice(
                    &std::fs::read(&p).with_context(|| format!("cannot read {}", p.display()))?,
                )
                .with_context(|| format!("{} is not a checkpoint of this version", p.display()))?,
            ),
            _ => None,
        };
        let settings = self.fingerprint();
        if let Some(c) = &saved {
            if c.settings != settings {
                return Err(crate::InputError::error(format!(
                    "--resume: the checkpoint of study {} was made with other settings (vehicle, bounds, road, objectives, seed, population or scheme); run without --resume",
                    self.name
                )));
            }
            if c.state.generation > self.generations {
                return Err(crate::InputError::error(format!(
                    "--resume: the checkpoint of study {} is at generation {}, beyond --generations {}; run without --resume",
                    self.name, c.state.generation, self.generations
                )));
            }
        }
        let (mut state, mut history, reference, wall_before) = match saved {
            Some(c) => (c.state, c.history, c.reference, c.wall_time),
            None => {
                let rng = rand_chacha::ChaCha8Rng::seed_from_u64(self.seed);
                let state = Nsga2::new(problem, self.population, variation(self.scheme), rng)
                    .with_context(|| format!("study {}", self.name))?;
                let reference: Vec<f64> = (0..m)
                    .map(|k| {
                        1.1 * state
                            .population
                            .iter()
                            .map(|i| i.f[k])
                            .fold(f64::NEG_INFINITY, f64::max)
                    })
                    .collect();
                (state, Vec::new(), reference, 0.0)
            }
        };
        let bar = self.progress_bar();
        let record = |s: &Nsga2, history: &mut Vec<HistoryRow>| {
            let front: Vec<Vec<f64>> =
                s.front().iter().filter(|i| i.cv <= 0.0).map(|i| i.f.clone()).collect();
            history.push(HistoryRow {
                generation: s.generation,
                evaluations: s.evaluations,
                hypervolume: hypervolume(&front, &reference),
                best: (0..m)
                    .map(|k| s.population.iter().map(|i| i.f[k]).fold(f64::INFINITY, f64::min))
                    .collect(),
            });
        };
        if history.is_empty() {
            record(&state, &mut history);
        }
        let save = |state: &Nsga2, history: &Vec<HistoryRow>, elapsed: f64| -> Result<()> {
            if let Some(p) = self.checkpoint_path() {
                let c = Checkpoint {
                    settings: settings.clone(),
                    state: state.clone(),
                    history: history.clone(),
                    reference: reference.clone(),
                    wall_time: elapsed,
                };
                write_atomic(&p, &serde_json::to_vec(&c)?)?;
            }
            Ok(())
        };
        while state.generation < self.generations {
            state.step(problem).with_context(|| format!("study {}", self.name))?;
            record(&state, &mut history);
            bar.update(&state, history.last().expect("recorded").hypervolume, self.generations);
            if state.generation % 10 == 0 || state.generation == self.generations {
                save(&state, &history, wall_before + start.elapsed().as_secs_f64())?;
            }
        }
        bar.finish(&state, history.last().expect("recorded").hypervolume);
        let front = final_front(problem, &state)?;
        let objs: Vec<Vec<f64>> = front.iter().map(|p| p.f.clone()).collect();
        let ext = extremes(&objs);
        let method = match self.knee {
            Knee::Distance => KneeMethod::Distance,
            Knee::Utopia => KneeMethod::Utopia,
        };
        let Some(z) = knee(&objs, method) else {
            bail!(
                "study {}: no feasible design in the final population; the constraints may be too tight",
                self.name
            );
        };
        Ok(StudyResult {
            name: self.name.clone(),
            objectives: problem.objectives.clone(),
            seed: self.seed,
            front,
            history,
            reference,
            extremes: ext,
            knee: z,
            evaluations: state.evaluations,
            wall_time: wall_before + start.elapsed().as_secs_f64(),
        })
    }

    /// The settings that make the study what it is (not its generation budget, which a
    /// resumed run may extend).
    fn fingerprint(&self) -> serde_json::Value {
        let p = &self.problem;
        serde_json::json!({
            "suspopt": env!("CARGO_PKG_VERSION"),
            "vehicle": p.vehicle,
            "bounds": p.bounds,
            "road": p.road,
            "objectives": p.objectives.iter().map(|o| o.code()).collect::<Vec<_>>(),
            "constraints": p.constraints.iter().map(|c| c.to_string()).collect::<Vec<_>>(),
            "weighting": p.weighting,
            "seed": self.seed,
            "population": self.population,
            "scheme": self.scheme,
        })
    }

    fn progress_bar(&self) -> Bar {
        match self.progress {
            Progress::Quiet => Bar::Quiet,
            Progress::Auto if std::io::stderr().is_terminal() => {
                let pb = ProgressBar::new(self.generations as u64);
                pb.set_style(
                    ProgressStyle::with_template(
                        "{prefix:>8} [{bar:30}] gen {pos}/{len}  {msg}  ETA {eta}",
                    )
                    .expect("valid template")
                    .progress_chars("=> "),
                );
                pb.set_prefix(self.name.clone());
                Bar::Terminal(pb)
            }
            Progress::Auto => {
                Bar::Lines { name: self.name.clone(), step: (self.generations / 10).max(1) }
            }
        }
    }
}

enum Bar {
    Quiet,
    Terminal(ProgressBar),
    Lines { name: String, step: usize },
}

impl Bar {
    fn update(&self, s: &Nsga2, hv: f64, total: usize) {
        match self {
            Bar::Quiet => {}
            Bar::Terminal(pb) => {
                pb.set_position(s.generation as u64);
                pb.set_message(format!("{} evaluations  hypervolume {hv:.6e}", s.evaluations));
            }
            Bar::Lines { name, step } => {
                if s.generation % step == 0 && s.generation < total {
                    eprintln!(
                        "{name}: generation {}/{total}, {} evaluations, hypervolume {hv:.6e}",
                        s.generation, s.evaluations
                    );
                }
            }
        }
    }

    fn finish(&self, s: &Nsga2, hv: f64) {
        match self {
            Bar::Quiet => {}
            Bar::Terminal(pb) => pb.finish(),
            Bar::Lines { name, .. } => {
                eprintln!(
                    "{name}: done, {} generations, {} evaluations, hypervolume {hv:.6e}",
                    s.generation, s.evaluations
                )
            }
        }
    }
}

/// The feasible first front of the final population, duplicates removed, re-evaluated for
/// all six metrics, sorted by the first objective (then the second).
fn final_front(problem: &SuspensionProblem, state: &Nsga2) -> Result<Vec<FrontPoint>> {
    let mut xs: Vec<Vec<f64>> =
        state.front().iter().filter(|i| i.cv <= 0.0).map(|i| i.x.clone()).collect();
    xs.sort_by(|a, b| {
        a.iter()
            .zip(b)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    xs.dedup();
    let metrics: Vec<RideMetrics> =
        xs.par_iter().map(|x| problem.metrics(x)).collect::<Result<_, _>>()?;
    let w = problem.weighting.as_ref();
    let mut front: Vec<FrontPoint> = xs
        .iter()
        .zip(metrics)
        .map(|(x, m)| FrontPoint {
            design: Design::from_array(x.as_slice().try_into().expect("six variables")),
            f: problem.objectives.iter().map(|o| o.value(&m, w)).collect(),
            metrics: m,
        })
        .collect();
    front.sort_by(|a, b| {
        a.f.iter()
            .zip(&b.f)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    Ok(front)
}
