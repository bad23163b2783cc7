//! A custom Pareto study (`suspopt optimize`): any two or more objectives and constraints,
//! measured in the study's scenarios, with its front, points, modes, summary and report.

use std::time::Instant;

use crate::config::Config;
use crate::error::Result;
use crate::objectives::{Constraint, Objective, Weighting};
use crate::problem::SuspensionProblem;
use crate::roads::describe;
use crate::scenarios;
use crate::study::setup::{
    measured_columns, run_summary, study_name, study_run, RunExtras, RunOptions,
};
use crate::study::{choose_points, files, StudyRun};
use crate::studydir::summary::RunKind;
use crate::studydir::{StudyDir, Summary};

/// What to optimise: the objectives and constraints (the config's unless given).
#[derive(Debug, Clone, Default)]
pub struct Goals {
    /// Objectives; `None`: `[optimize] objectives`.
    pub objectives: Option<Vec<Objective>>,
    /// Constraints; `None`: `[optimize] constraints`.
    pub constraints: Option<Vec<Constraint>>,
}

/// The problem of a custom study, checked before anything is written: its scenarios (the
/// declared ones, or the vehicle on the road, plus any road an `@` code names), objectives
/// and constraints.
pub fn problem(config: &Config, goals: &Goals) -> Result<SuspensionProblem> {
    let objectives = goals.objectives.clone().unwrap_or_else(|| config.optimize.objectives.clone());
    let constraints =
        goals.constraints.clone().unwrap_or_else(|| config.optimize.constraints.clone());
    let weighting =
        config.optimize.scales.map(|scales| Weighting { scales, weights: config.study.weights });
    let codes: Vec<&Objective> =
        objectives.iter().chain(constraints.iter().map(|c| &c.objective)).collect();
    if config.scenarios.is_empty() {
        config.check_study_road()?;
    }
    let scenarios =
        scenarios::resolve(&config.scenarios, &config.model, config.road(), &codes, &config.base)?;
    SuspensionProblem::new(scenarios, config.car()?, objectives, constraints, weighting)
}

/// The run of a custom study, set up before anything is written.
pub fn plan(
    config: &Config,
    problem: SuspensionProblem,
    dir: &StudyDir,
    opts: RunOptions,
) -> Result<StudyRun> {
    let name = study_name(&problem.objectives());
    study_run(config, dir, name, problem, 0, opts)
}

/// Runs one custom study into `dir` (already locked and started).
pub fn optimize(config: &Config, run: StudyRun, dir: &StudyDir) -> Result<Summary> {
    let start = Instant::now();
    let problem = run.problem.clone();
    let r = run.run()?;
    files::write_study(dir, &r)?;
    let measured = measured_columns(&problem);
    let points = choose_points(std::slice::from_ref(&r), measured);
    files::write_points(dir, problem.car(), &points, &problem.columns()[..measured])?;
    let random_road = match problem.scenarios().iter().find_map(|s| Some((s, s.road.random()?))) {
        Some((s, road)) => {
            let designs: Vec<(String, Vec<f64>)> = points
                .iter()
                .map(|p| (p.label.to_string().replace(' ', "_"), p.design.clone()))
                .collect();
            let name = describe(&s.road);
            Some(crate::study::spectra::write(dir, problem.car(), &s.model, road, &name, &designs)?)
        }
        None => None,
    };
    let summary = run_summary(
        config,
        &problem,
        std::slice::from_ref(&r),
        RunExtras {
            command: RunKind::Optimize,
            constraints: problem.constraints().to_vec(),
            scales: problem.weighting().map(|w| w.scales),
            response_point: None,
            bump_roads: None,
            random_road,
            start,
        },
    )?;
    summary.write(&dir.summary())?;
    crate::report::write(dir)?;
    Ok(summary)
}
