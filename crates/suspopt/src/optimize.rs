//! A custom Pareto study (`suspopt optimize`): any two or more objectives and constraints on
//! the configured road, with its front, points, modes, summary and report.

use std::time::Instant;

use crate::config::Config;
use crate::error::Result;
use crate::objectives::{Constraint, Objective, Weighting};
use crate::problem::SuspensionProblem;
use crate::roads::describe;
use crate::study::setup::{study_name, study_run, study_summary, w_metrics, RunOptions};
use crate::study::{choose_points, files, StudyRun};
use crate::studydir::summary::{RunKind, WallTime};
use crate::studydir::{StudyDir, Summary, SUMMARY_FORMAT};

/// What to optimise: the objectives and constraints (the config's unless given).
#[derive(Debug, Clone, Default)]
pub struct Goals {
    /// Objectives; `None`: `[optimize] objectives`.
    pub objectives: Option<Vec<Objective>>,
    /// Constraints; `None`: `[optimize] constraints`.
    pub constraints: Option<Vec<Constraint>>,
}

/// The problem of a custom study, checked before anything is written.
pub fn problem(config: &Config, goals: &Goals) -> Result<SuspensionProblem> {
    let objectives = goals.objectives.clone().unwrap_or_else(|| config.optimize.objectives.clone());
    let constraints =
        goals.constraints.clone().unwrap_or_else(|| config.optimize.constraints.clone());
    let weighting =
        config.optimize.scales.map(|scales| Weighting { scales, weights: config.study.weights });
    SuspensionProblem::new(
        config.vehicle,
        config.bounds,
        config.road().clone(),
        objectives,
        constraints,
        weighting,
    )
}

/// The run of a custom study, set up before anything is written.
pub fn plan(
    config: &Config,
    problem: SuspensionProblem,
    dir: &StudyDir,
    opts: RunOptions,
) -> Result<StudyRun> {
    let name = study_name(problem.objectives());
    study_run(config, dir, name, problem, 0, opts)
}

/// Runs one custom study into `dir` (already locked and started).
pub fn optimize(config: &Config, run: StudyRun, dir: &StudyDir) -> Result<Summary> {
    let start = Instant::now();
    let weighting = run.problem.weighting().copied();
    let constraints = run.problem.constraints().to_vec();
    let r = run.run()?;
    files::write_study(dir, &r, weighting.as_ref())?;
    let points = choose_points(std::slice::from_ref(&r));
    files::write_points(dir, &config.vehicle, &points)?;
    let summary = Summary {
        format_version: SUMMARY_FORMAT,
        suspopt: env!("CARGO_PKG_VERSION").into(),
        command: RunKind::Optimize,
        seed: r.seed,
        population: config.study.population,
        generations: config.study.generations,
        variation_scheme: config.study.scheme,
        knee_method: config.study.knee,
        road: describe(config.road()),
        constraints,
        scales: weighting.map(|w| w.scales),
        weights: config.study.weights,
        studies: vec![study_summary(&r)],
        w: w_metrics(config)?,
        response_point: None,
        bump_roads: None,
        wall_time_s: WallTime {
            total: start.elapsed().as_secs_f64(),
            per_study: vec![(r.name.clone(), r.wall_time)],
        },
        config: config.clone(),
    };
    summary.write(&dir.summary())?;
    crate::report::write(dir)?;
    Ok(summary)
}
