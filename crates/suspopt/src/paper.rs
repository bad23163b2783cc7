//! The paper's study (SPEC §5), end to end: the double-objective studies, their X/Y/Z
//! points, the scales s_q, the weighted-sum study, W on the study road, the responses of Z1
//! against W, the modal table, `summary.json` and the report.

use std::time::Instant;

use ride::{Metric, RideMetrics};

use crate::config::Config;
use crate::error::{Error, Result};
use crate::objectives::{Objective, Quantity, Weighting};
use crate::problem::SuspensionProblem;
use crate::roads::describe;
use crate::scenarios::{self, Scenario};
use crate::study::setup::{
    measured_columns, run_summary, study_name, study_run, RunExtras, RunOptions,
};
use crate::study::{choose_points, files, responses, StudyResult, StudyRun};
use crate::studydir::summary::{ResponsePoint, RunKind};
use crate::studydir::{StudyDir, Summary};

/// Each metric's minimum over the fronts of the studies that minimise it (SPEC §5 step 3).
fn scales(results: &[StudyResult]) -> Result<RideMetrics> {
    let mut s = RideMetrics::splat(f64::NAN);
    for m in Metric::ALL {
        let o = Objective::metric(m);
        let best = results
            .iter()
            .filter(|r| r.objectives.contains(&o))
            .flat_map(|r| {
                let k = r.columns.iter().position(|c| *c == o);
                r.front.iter().filter_map(move |p| k.map(|k| p.values[k]))
            })
            .fold(f64::INFINITY, f64::min);
        if !(best.is_finite() && best > 0.0) {
            return Err(Error::Failed(format!(
                "the scale of {} is {best}: the weighted sums need a positive minimum",
                m.code()
            )));
        }
        s.set(m, best);
    }
    Ok(s)
}

/// The one scenario of the paper's study: the configuration's vehicle on its road, which
/// must be a road of a given shape (the paper's metrics are peaks).
fn paper_scenario(config: &Config) -> Result<Vec<Scenario>> {
    if !config.scenarios.is_empty() {
        return Err(Error::input(
            "scenario: reproduce runs the paper's study on the one [road]; [[scenario]] tables are for optimize",
        ));
    }
    if config.road().random().is_some() {
        return Err(Error::input(format!(
            "road: reproduce runs the paper's study of peak metrics; {} is a random road (use optimize with aw_SA, rms_TF, … on it)",
            describe(config.road())
        )));
    }
    config.check_study_road()?;
    scenarios::resolve(&[], &config.model, config.road(), &[], &config.base)
}

/// The paper's double-objective studies, checked and set up before anything is written.
pub fn plan(config: &Config, dir: &StudyDir, opts: RunOptions) -> Result<Vec<StudyRun>> {
    config.validate_paper_study()?;
    let names: Vec<String> = config
        .study
        .pairs
        .iter()
        .map(|pair| study_name(&pair.map(Objective::metric)))
        .chain([WEIGHTED_STUDY.to_string()])
        .collect();
    crate::studydir::names::check_stems(names.iter().map(String::as_str))?;
    let mut runs = Vec::new();
    for (k, pair) in config.study.pairs.iter().enumerate() {
        let objectives: Vec<Objective> = pair.iter().map(|&m| Objective::metric(m)).collect();
        let name = study_name(&objectives);
        runs.push(study_run(
            config,
            dir,
            name,
            problem(config, objectives, None)?,
            k as u64,
            opts,
        )?);
    }
    Ok(runs)
}

/// The name of the weighted-sum study.
pub const WEIGHTED_STUDY: &str = "SNC-SNS";

fn problem(
    config: &Config,
    objectives: Vec<Objective>,
    weighting: Option<Weighting>,
) -> Result<SuspensionProblem> {
    SuspensionProblem::new(
        paper_scenario(config)?,
        config.car()?,
        objectives,
        Vec::new(),
        weighting,
    )
}

/// Runs the paper's whole study into `dir` (already locked and started): the planned
/// double-objective studies, then the weighted-sum study on their scales, the points, the
/// responses, the summary and the report.
pub fn reproduce(
    config: &Config,
    runs: Vec<StudyRun>,
    dir: &StudyDir,
    opts: RunOptions,
) -> Result<Summary> {
    let start = Instant::now();
    let weighted_index = runs.len() as u64;
    let mut results: Vec<StudyResult> = Vec::new();
    for run in runs {
        let r = run.run()?;
        files::write_study(dir, &r)?;
        results.push(r);
    }
    let weighting = Weighting { scales: scales(&results)?, weights: config.study.weights };
    let weighted = problem(
        config,
        vec![Objective::only(Quantity::Snc), Objective::only(Quantity::Sns)],
        Some(weighting),
    )?;
    let results_problem = weighted.clone();
    let run = study_run(config, dir, WEIGHTED_STUDY.into(), weighted, weighted_index, opts)?;
    let r = run.run()?;
    files::write_study(dir, &r)?;
    results.push(r);

    let weighted_problem = &results_problem;
    let measured = measured_columns(weighted_problem);
    let points = choose_points(&results, measured);
    let columns = weighted_problem.columns()[..measured].to_vec();
    files::write_points(dir, weighted_problem.car(), &points, &columns)?;
    let first = &results[0];
    let z1 = points
        .iter()
        .find(|p| p.study == first.name && p.label.is_tradeoff())
        .ok_or_else(|| Error::Failed("the first study has no trade-off point".into()))?;
    let road = config.road().time().expect("the paper's road is checked to be a shape");
    let bumps =
        responses::write(dir, weighted_problem.car(), road, &z1.label.to_string(), &z1.design)?;
    let summary = run_summary(
        config,
        weighted_problem,
        &results,
        RunExtras {
            command: RunKind::Reproduce,
            constraints: Vec::new(),
            scales: Some(weighting.scales),
            response_point: Some(ResponsePoint {
                study: first.name.clone(),
                point: z1.label.to_string(),
            }),
            bump_roads: Some(bumps),
            random_road: None,
            start,
        },
    )?;
    summary.write(&dir.summary())?;
    crate::report::write(dir)?;
    Ok(summary)
}
