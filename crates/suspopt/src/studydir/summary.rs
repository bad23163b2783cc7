//! `summary.json`: what a run was (command, settings, scales, seeds, budgets, the whole
//! configuration), what it found per study, and W's metrics on the study road: everything
//! the report needs besides the CSV files. It carries a format version.

use std::path::Path;

use ride::RideMetrics;
use serde::{Deserialize, Serialize};

use crate::config::{Config, Knee, Scheme};
use crate::error::{Error, Result};
use crate::objectives::{Constraint, Objective};
use crate::output::{read_limited, write_atomic};

/// Largest `summary.json` read, bytes (it embeds the configuration, profile points and all).
pub const MAX_SUMMARY_BYTES: u64 = 64 << 20;

/// The version of the `summary.json` format this program writes and reads.
pub const SUMMARY_FORMAT: u32 = 4;

/// Which command made the directory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RunKind {
    /// `suspopt reproduce`: the paper's study.
    Reproduce,
    /// `suspopt optimize`: one custom study.
    Optimize,
}

/// One study of the run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudySummary {
    /// Name (file stem), e.g. `SA-TF`.
    pub study: String,
    /// Its objectives, in order.
    pub objectives: Vec<Objective>,
    /// Its seed.
    pub seed: u64,
    /// Generations run.
    pub generations: usize,
    /// Designs evaluated.
    pub evaluations: usize,
    /// Designs on the final front.
    pub front_size: usize,
    /// The fixed hypervolume reference point (1.1 × the worst of the initial population).
    pub reference_point: Vec<f64>,
    /// Hypervolume of the final front.
    pub final_hypervolume: f64,
    /// Designs of the final population that could not be measured in some scenario.
    #[serde(default)]
    pub unmeasured: usize,
    /// Why the first of them could not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unmeasured_reason: Option<String>,
    /// W's objective values (aggregates over scenarios included).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub w_objectives: Option<Vec<f64>>,
    /// The optimizer that ran: `nsga2` or `nsga3`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub algorithm: Option<String>,
    /// NSGA-III's number of reference directions.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub directions: Option<usize>,
}

/// One scenario of the run, described.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSummary {
    /// Its name.
    pub name: String,
    /// Its road, described.
    pub road: String,
    /// Its weight in `@mean`.
    pub weight: f64,
    /// Its vehicle: the model's `[vehicle]` table (its `model` and vehicle keys).
    pub vehicle: toml::Table,
}

/// The peak seat acceleration of the response point and of W on one bump road.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BumpPeak {
    /// The response point's exact peak |z̈p|, m/s².
    pub point_sa: f64,
    /// W's, m/s².
    pub w_sa: f64,
    /// 100 (W − point)/W.
    pub improvement_percent: f64,
    /// The response point's time-domain comfort `aw_SA VDV_SA MTVV_SA CF_SA` on this road
    /// ([`ride::comfort`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub point_comfort: Option<[f64; 4]>,
    /// W's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub w_comfort: Option<[f64; 4]>,
}

/// The chosen points and W on a random-road study's road (`responses/spectra.csv`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomRoadResponses {
    /// The road, described.
    pub road: String,
    /// The designs of the spectra, W last.
    pub designs: Vec<String>,
    /// Their stochastic `aw_SA`, m/s².
    pub aw_sa: Vec<f64>,
    /// Their stochastic `av`, m/s².
    pub av: Vec<f64>,
    /// The comfort output of the spectra: `SA` (the seat) or, for a model without a seat,
    /// `BA` (the body's heave acceleration).
    #[serde(default = "seat")]
    pub output: String,
    /// The designs of `responses/lift_off.csv` (the knee Z and W): P_LO against speed.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lift_off: Vec<String>,
}

fn seat() -> String {
    "SA".into()
}

/// The paper's two bump roads (SPEC §2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BumpRoads {
    /// Two bumps, λ = 20 m, 1 Hz.
    #[serde(rename = "bumps-low")]
    pub low: BumpPeak,
    /// Ten bumps, λ = 0.4 m, 50 Hz.
    #[serde(rename = "bumps-high")]
    pub high: BumpPeak,
}

/// Which design the time responses compare with W.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResponsePoint {
    /// Its study.
    pub study: String,
    /// Its label, e.g. `Z1`.
    pub point: String,
}

/// Wall times, s: the one machine-dependent part of a study directory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallTime {
    /// The whole run.
    pub total: f64,
    /// Per study, in run order.
    pub per_study: Vec<(String, f64)>,
}

/// The content of `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Summary {
    /// [`SUMMARY_FORMAT`].
    pub format_version: u32,
    /// The program version that wrote it.
    pub suspopt: String,
    /// The command.
    pub command: RunKind,
    /// Base seed (study k uses seed + k).
    pub seed: u64,
    /// Population size.
    pub population: usize,
    /// Generations per study.
    pub generations: usize,
    /// Variation scheme.
    pub variation_scheme: Scheme,
    /// Knee method.
    pub knee_method: Knee,
    /// The study road, described.
    pub road: String,
    /// The scenarios every study of the run is measured in.
    pub scenarios: Vec<ScenarioSummary>,
    /// Constraints of every study.
    pub constraints: Vec<Constraint>,
    /// Scales s_q of the weighted sums, if any study uses them.
    pub scales: Option<RideMetrics>,
    /// Weights w_q of the weighted sums.
    pub weights: RideMetrics,
    /// The studies, in run order.
    pub studies: Vec<StudySummary>,
    /// The columns every study of the run measures (the metrics of its scenarios), in the
    /// order of `points.csv`.
    pub columns: Vec<Objective>,
    /// W's values of those columns.
    #[serde(rename = "W")]
    pub w: Vec<f64>,
    /// The design compared with W in `responses/`, if the run wrote responses.
    pub response_point: Option<ResponsePoint>,
    /// Peak seat accelerations on the bump roads (`reproduce`).
    pub bump_roads: Option<BumpRoads>,
    /// The spectra of the chosen points on a random-road study's road.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub random_road: Option<RandomRoadResponses>,
    /// Wall times.
    pub wall_time_s: WallTime,
    /// The whole configuration of the run.
    pub config: Config,
}

impl Summary {
    /// W's value of a column, if the run measured it.
    pub fn w_value(&self, o: &Objective) -> Option<f64> {
        self.columns.iter().position(|c| c == o).map(|k| self.w[k])
    }

    /// Writes `summary.json` (pretty JSON).
    pub fn write(&self, path: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self)
            .map_err(|e| Error::Failed(format!("summary.json: {e}")))?;
        write_atomic(path, (text + "\n").as_bytes())
    }

    /// Reads `summary.json`, refusing another format version with a clear message.
    pub fn read(path: &Path) -> Result<Self> {
        if !path.exists() {
            return Err(Error::input(format!(
                "{}: no summary.json here: not a suspopt study directory",
                path.parent().unwrap_or(path).display()
            )));
        }
        let bytes = read_limited(path, MAX_SUMMARY_BYTES)?;
        let damaged = |m: String| Error::damaged(path, m);
        let value: serde_json::Value =
            serde_json::from_slice(&bytes).map_err(|e| damaged(format!("not valid JSON ({e})")))?;
        match value.get("format_version").and_then(serde_json::Value::as_u64) {
            Some(v) if v == SUMMARY_FORMAT as u64 => {}
            Some(v) => {
                return Err(damaged(format!(
                    "format version {v}; this suspopt reads version {SUMMARY_FORMAT}: run the study again"
                )))
            }
            None => {
                return Err(damaged(format!(
                    "no format_version (written by an older suspopt?); this suspopt reads version {SUMMARY_FORMAT}"
                )))
            }
        }
        let s: Summary = serde_path_to_error::deserialize(value).map_err(|e| {
            damaged(format!("field {}: {}", e.path(), e.inner().to_string().replace('\n', " ")))
        })?;
        if s.studies.is_empty() {
            return Err(damaged("field studies: no studies".into()));
        }
        if s.w.len() != s.columns.len() || s.w.iter().any(|v| !v.is_finite()) {
            return Err(damaged(format!(
                "field W: {} finite values expected, one per column",
                s.columns.len()
            )));
        }
        for st in &s.studies {
            if st.objectives.len() < 2 || st.reference_point.len() != st.objectives.len() {
                return Err(damaged(format!("field studies: study {:?} is malformed", st.study)));
            }
        }
        crate::studydir::names::check_stems(s.studies.iter().map(|st| st.study.as_str()))
            .map_err(|e| damaged(format!("field studies: {e}")))?;
        Ok(s)
    }
}
