//! Setting a run's studies up: their names, seeds, budgets and checkpoint files, and what
//! `summary.json` records of each.

use crate::config::Config;
use crate::error::{Error, Result};
use crate::objectives::Objective;
use crate::problem::SuspensionProblem;
use crate::roads::describe;
use crate::study::progress::Progress;
use crate::study::run::{StudyResult, StudyRun};
use crate::studydir::summary::{
    BumpRoads, ResponsePoint, RunKind, ScenarioSummary, StudySummary, WallTime,
};
use crate::studydir::StudyDir;
use crate::studydir::{Summary, SUMMARY_FORMAT};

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
    crate::studydir::names::check_stems([name.as_str()])?;
    let seed = config.study.seed.checked_add(index).ok_or_else(|| {
        Error::input(format!(
            "study.seed = {}: study {index} would need seed + {index}, beyond the largest seed {}",
            config.study.seed,
            u64::MAX
        ))
    })?;
    // NSGA-III's directions must fit the population: checked before anything is written.
    let m = problem.objectives().len();
    if config.study.algorithm.resolve(m) == crate::config::AlgorithmChoice::Nsga3 {
        crate::study::optimizer::directions(m, config.study.population, config.study.partitions)?;
    } else if let Some(p) = config.study.partitions {
        return Err(Error::input(format!(
            "partitions = {p} (--partitions, [study] partitions, partitions=) applies to NSGA-III, which runs with three or more objectives or --algorithm nsga3; study {name} of {m} objectives runs NSGA-II: leave partitions out"
        )));
    }
    Ok(StudyRun {
        name: name.clone(),
        problem,
        seed,
        population: config.study.population,
        generations: config.study.generations,
        scheme: config.study.scheme,
        knee: config.study.knee,
        algorithm: config.study.algorithm,
        partitions: config.study.partitions,
        checkpoint: Some(dir.checkpoint(&name)),
        resume: opts.resume,
        progress: opts.progress,
        interrupt: None,
    })
}

/// A digest of what makes a run the run it is — the command, the whole configuration but
/// its generation budget (a resumed run may extend it), and the objectives and constraints —
/// recorded in the directory's marker so that `--resume` continues only the same run.
pub fn settings_digest(
    command: RunKind,
    config: &Config,
    objectives: &[Objective],
    constraints: &[crate::objectives::Constraint],
) -> String {
    use sha2::{Digest, Sha256};
    let mut value = serde_json::to_value(config).unwrap_or_default();
    if let Some(study) = value.get_mut("study").and_then(|s| s.as_object_mut()) {
        study.remove("generations");
    }
    let all = serde_json::json!({
        "command": command,
        "config": value,
        "objectives": objectives,
        "constraints": constraints,
    });
    let bytes = serde_json::to_vec(&all).unwrap_or_default();
    Sha256::digest(&bytes).iter().map(|b| format!("{b:02x}")).collect()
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
        unmeasured: r.unmeasured.0,
        unmeasured_reason: r.unmeasured.1.clone(),
        w_objectives: r.w_objectives.clone(),
        algorithm: Some(r.algorithm.0.to_string()),
        directions: r.algorithm.1,
    }
}

/// W's values of the first `measured` columns of a problem (its scenarios' metrics).
pub fn w_values(problem: &SuspensionProblem, measured: usize) -> Result<Vec<f64>> {
    let m = problem
        .measure(&problem.reference())
        .map_err(|f| Error::model(format!("design W, {}", f.scenario), f.error))?;
    let mut values = problem.plan().column_values(&m);
    values.truncate(measured);
    Ok(values)
}

/// What a run adds to its studies in `summary.json`.
pub struct RunExtras {
    /// The command.
    pub command: RunKind,
    /// Constraints of every study.
    pub constraints: Vec<crate::objectives::Constraint>,
    /// Scales of the weighted sums, if any study uses them.
    pub scales: Option<ride::RideMetrics>,
    /// The design compared with W in `responses/`.
    pub response_point: Option<ResponsePoint>,
    /// Peak seat accelerations on the bump roads.
    pub bump_roads: Option<BumpRoads>,
    /// The spectra of the chosen points on a random road.
    pub random_road: Option<crate::studydir::summary::RandomRoadResponses>,
    /// When the run started.
    pub start: std::time::Instant,
}

/// The `summary.json` of a run: its settings, scenarios, studies, W's measured values.
pub fn run_summary(
    config: &Config,
    problem: &SuspensionProblem,
    results: &[StudyResult],
    extras: RunExtras,
) -> Result<Summary> {
    let measured = measured_columns(problem);
    let columns = problem.columns()[..measured].to_vec();
    Ok(Summary {
        format_version: SUMMARY_FORMAT,
        suspopt: env!("CARGO_PKG_VERSION").into(),
        command: extras.command,
        seed: config.study.seed,
        population: config.study.population,
        generations: config.study.generations,
        variation_scheme: config.study.scheme,
        knee_method: config.study.knee,
        road: describe(config.road()),
        scenarios: problem
            .scenarios()
            .iter()
            .map(|s| ScenarioSummary {
                name: s.name.clone(),
                road: describe(&s.road),
                weight: s.weight,
                vehicle: crate::config::car::tables_of(&s.model).0,
            })
            .collect(),
        constraints: extras.constraints,
        scales: extras.scales,
        weights: config.study.weights,
        studies: results.iter().map(study_summary).collect(),
        w: w_values(problem, measured)?,
        columns,
        response_point: extras.response_point,
        bump_roads: extras.bump_roads,
        random_road: extras.random_road,
        wall_time_s: WallTime {
            total: extras.start.elapsed().as_secs_f64(),
            per_study: results.iter().map(|r| (r.name.clone(), r.wall_time)).collect(),
        },
        config: config.clone(),
    })
}

/// The number of measured columns of a problem (its scenarios' metrics), which every study
/// of a run shares and `points.csv` carries.
pub fn measured_columns(problem: &SuspensionProblem) -> usize {
    problem.plan().measured_columns()
}
