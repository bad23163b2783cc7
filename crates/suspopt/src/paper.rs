//! The paper's study (SPEC §5), end to end: the double-objective studies, their X/Y/Z
//! points, the scales s_q, the weighted-sum study, W on the study road, the responses of Z1
//! against W, the modal table, `summary.json` and the report.

use std::time::Instant;

use ride::{Metric, RideMetrics};

use crate::config::Config;
use crate::error::{Error, Result};
use crate::objectives::{Objective, Weighting};
use crate::problem::SuspensionProblem;
use crate::roads::describe;
use crate::study::setup::{study_name, study_run, study_summary, w_metrics, RunOptions};
use crate::study::{choose_points, files, responses, StudyResult, StudyRun};
use crate::studydir::summary::{ResponsePoint, RunKind, WallTime};
use crate::studydir::{StudyDir, Summary, SUMMARY_FORMAT};

/// Each metric's minimum over the fronts of the studies that minimise it (SPEC §5 step 3).
fn scales(results: &[StudyResult]) -> Result<RideMetrics> {
    let mut s = RideMetrics::splat(f64::NAN);
    for m in Metric::ALL {
        let best = results
            .iter()
            .filter(|r| r.objectives.contains(&Objective::Metric(m)))
            .flat_map(|r| r.front.iter().map(move |p| p.metrics.get(m)))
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

/// The paper's double-objective studies, checked and set up before anything is written.
pub fn plan(config: &Config, dir: &StudyDir, opts: RunOptions) -> Result<Vec<StudyRun>> {
    config.validate_paper_study()?;
    let mut runs = Vec::new();
    for (k, pair) in config.study.pairs.iter().enumerate() {
        let objectives: Vec<Objective> = pair.iter().map(|&m| Objective::Metric(m)).collect();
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
        config.vehicle,
        config.bounds,
        config.road().clone(),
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
        files::write_study(dir, &r, None)?;
        results.push(r);
    }
    let weighting = Weighting { scales: scales(&results)?, weights: config.study.weights };
    let weighted = problem(config, vec![Objective::Snc, Objective::Sns], Some(weighting))?;
    let run = study_run(config, dir, WEIGHTED_STUDY.into(), weighted, weighted_index, opts)?;
    let r = run.run()?;
    files::write_study(dir, &r, Some(&weighting))?;
    results.push(r);

    let w = w_metrics(config)?;
    let points = choose_points(&results);
    files::write_points(dir, &config.vehicle, &points)?;
    let first = &results[0];
    let z1 = points
        .iter()
        .find(|p| p.study == first.name && p.label.is_tradeoff())
        .ok_or_else(|| Error::Failed("the first study has no trade-off point".into()))?;
    let bumps =
        responses::write(dir, &config.vehicle, config.road(), &z1.label.to_string(), &z1.design)?;
    let summary = Summary {
        format_version: SUMMARY_FORMAT,
        suspopt: env!("CARGO_PKG_VERSION").into(),
        command: RunKind::Reproduce,
        seed: config.study.seed,
        population: config.study.population,
        generations: config.study.generations,
        variation_scheme: config.study.scheme,
        knee_method: config.study.knee,
        road: describe(config.road()),
        constraints: Vec::new(),
        scales: Some(weighting.scales),
        weights: config.study.weights,
        studies: results.iter().map(study_summary).collect(),
        w,
        response_point: Some(ResponsePoint {
            study: first.name.clone(),
            point: z1.label.to_string(),
        }),
        bump_roads: Some(bumps),
        wall_time_s: WallTime {
            total: start.elapsed().as_secs_f64(),
            per_study: results.iter().map(|r| (r.name.clone(), r.wall_time)).collect(),
        },
        config: config.clone(),
    };
    summary.write(&dir.summary())?;
    crate::report::write(dir)?;
    Ok(summary)
}
