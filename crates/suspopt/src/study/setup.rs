//! Setting a run's studies up: their names, seeds, budgets and checkpoint files, and what
//! `summary.json` records of each.

use ride::{Design, RideMetrics, SimOptions};

use crate::config::Config;
use crate::error::{Error, Result};
use crate::objectives::Objective;
use crate::problem::SuspensionProblem;
use crate::roads::describe;
use crate::study::progress::Progress;
use crate::study::run::{StudyResult, StudyRun};
use crate::studydir::summary::StudySummary;
use crate::studydir::StudyDir;

/// How a run goes: where to, whether it resumes, how it reports progress.
#[derive(Debug, Clone, Copy)]
pub struct RunOptions {
    /// Continue from the directory's checkpoints.
    pub resume: bool,
    /// Progress on stderr.
    pub progress: Progress,
}

/// Study `index` of a run: seed + index, the run's budgets, its checkpoint file.
pub fn study_run(
    config: &Config,
    dir: &StudyDir,
    name: String,
    problem: SuspensionProblem,
    index: u64,
    opts: RunOptions,
) -> Result<StudyRun> {
    let seed = config.study.seed.checked_add(index).ok_or_else(|| {
        Error::input(format!(
            "study.seed = {}: study {index} would need seed + {index}, beyond the largest seed {}",
            config.study.seed,
            u64::MAX
        ))
    })?;
    Ok(StudyRun {
        name: name.clone(),
        problem,
        seed,
        population: config.study.population,
        generations: config.study.generations,
        scheme: config.study.scheme,
        knee: config.study.knee,
        checkpoint: Some(dir.checkpoint(&name)),
        resume: opts.resume,
        progress: opts.progress,
    })
}

/// The name of a study: its objective codes joined by `-`.
pub fn study_name(objectives: &[Objective]) -> String {
    objectives.iter().map(|o| o.code()).collect::<Vec<_>>().join("-")
}

/// What `summary.json` records of a finished study.
pub fn study_summary(r: &StudyResult) -> StudySummary {
    let last = r.history.last();
    StudySummary {
        study: r.name.clone(),
        objectives: r.objectives.clone(),
        seed: r.seed,
        generations: last.map_or(0, |h| h.generation),
        evaluations: r.evaluations,
        front_size: r.front.len(),
        reference_point: r.reference.clone(),
        final_hypervolume: last.map_or(0.0, |h| h.hypervolume),
    }
}

/// W's six metrics on the study road.
pub fn w_metrics(config: &Config) -> Result<RideMetrics> {
    ride::evaluate(&config.vehicle, &Design::W, config.road(), SimOptions::default())
        .map(|e| e.metrics)
        .map_err(|e| Error::model(format!("design W on {}", describe(config.road())), e))
}
