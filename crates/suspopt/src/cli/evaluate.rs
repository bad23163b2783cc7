//! `suspopt evaluate`: the six ride metrics of one design or of many (in parallel, in
//! input order) as a table, JSON or CSV.

use rayon::prelude::*;
use ride::{evaluate, Design, Metric, PeakEvaluation, SimOptions};

use crate::cli::args::{EvaluateArgs, Format};
use crate::cli::emit;
use crate::cli::inputs::{load_config, road, single_design, thread_pool};
use crate::designs;
use crate::error::{Error, Result};
use crate::objectives::Objective;
use crate::output::{sig, text_table};
use crate::studydir::{Front, FrontRow};

/// Runs the command.
pub fn run(a: &EvaluateArgs) -> Result<()> {
    let config = load_config(&a.config)?;
    let road = road(&a.road, &config)?;
    let named: Vec<(String, Design)> = match &a.designs {
        Some(path) => designs::read_csv(path)?
            .into_iter()
            .enumerate()
            .map(|(i, d)| (format!("{}", i + 1), d))
            .collect(),
        None => vec![single_design(&a.design)?],
    };
    let pool = thread_pool(a.threads)?;
    let results: Vec<PeakEvaluation> = pool.install(|| {
        named
            .par_iter()
            .map(|(name, d)| {
                evaluate(&config.vehicle, d, &road, SimOptions::default()).map_err(|e| {
                    let what = match &a.designs {
                        Some(path) => format!("{}, design {name}", path.display()),
                        None => format!("design {name}"),
                    };
                    Error::user_design(what, e)
                })
            })
            .collect::<Result<_>>()
    })?;
    let out = match a.format {
        Format::Table => {
            let mut header = vec!["design".to_string()];
            header.extend(Metric::ALL.iter().map(|m| format!("{} [{}]", m.code(), m.unit())));
            let rows: Vec<Vec<String>> = named
                .iter()
                .zip(&results)
                .map(|((n, _), e)| {
                    let mut r = vec![n.clone()];
                    r.extend(e.metrics.to_array().iter().map(|v| sig(*v, 5)));
                    r
                })
                .collect();
            text_table(&header, &rows)
        }
        Format::Csv => Front {
            columns: Metric::ALL.into_iter().map(Objective::Metric).collect(),
            rows: named
                .iter()
                .zip(&results)
                .map(|((_, d), e)| FrontRow { design: *d, values: e.metrics.to_array().to_vec() })
                .collect(),
        }
        .to_csv(),
        Format::Json => {
            let v: Vec<serde_json::Value> = named
                .iter()
                .zip(&results)
                .map(|((n, d), e)| {
                    serde_json::json!({
                        "design": n, "variables": d, "metrics": e.metrics,
                        "decay_time_s": e.decay_time,
                    })
                })
                .collect();
            let doc = serde_json::json!({
                "suspopt": env!("CARGO_PKG_VERSION"), "road": road, "results": v,
            });
            serde_json::to_string_pretty(&doc).map_err(|e| Error::Failed(e.to_string()))? + "\n"
        }
    };
    emit(&out)
}
