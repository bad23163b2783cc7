//! The time-response files of a chosen design against W: `responses/study-road.csv` (every
//! metric's signal on the study road, wheel quantities summed as Σ_i |·| over the four
//! wheels) and `responses/bumps-low.csv`, `bumps-high.csv` (the seat acceleration on the
//! paper's two bump roads, with the front-right wheel's road input `r1`).

use crate::error::Result;
use crate::studydir::{Series, StudyDir};

/// File stem of the responses on the study road (`responses/study-road.csv`).
pub const STUDY_ROAD: &str = "study-road";

/// File stems of the responses on the paper's bump roads: two bumps λ = 20 m (1 Hz at
/// 20 m/s) and ten bumps λ = 0.4 m (50 Hz).
pub const BUMP_ROADS: [&str; 2] = ["bumps-low", "bumps-high"];

/// The columns of the study-road responses of `label` and W, after `time`: one per
/// design and metric code (wheel quantities summed as Σ_i |·| over the four wheels).
pub fn study_road_columns(label: &str) -> Vec<String> {
    [label, "W"]
        .iter()
        .flat_map(|who| ride::Metric::ALL.iter().map(move |m| format!("{who}_{}", m.code())))
        .collect()
}

/// The column of `who`'s signal of metric `code` in the study-road responses.
pub fn study_road_column(who: &str, code: &str) -> String {
    format!("{who}_{code}")
}

/// The columns of a bump-road file of `label` and W, after `time`: the road under the
/// front-right wheel `r1` (m), then each design's seat acceleration `<who>_SA` (m/s²).
pub fn bump_columns(label: &str) -> [String; 3] {
    ["r1".to_string(), format!("{label}_SA"), "W_SA".to_string()]
}

/// Reads `responses/study-road.csv` of `label` and W.
pub fn read_study_road(dir: &StudyDir, label: &str) -> Result<Series> {
    let names = study_road_columns(label);
    let columns: Vec<&str> = names.iter().map(String::as_str).collect();
    Series::read(&dir.response(STUDY_ROAD), &columns)
}

/// Reads the bump-road file `stem` (one of [`BUMP_ROADS`]) of `label` and W.
pub fn read_bumps(dir: &StudyDir, stem: &str, label: &str) -> Result<Series> {
    let names = bump_columns(label);
    let columns: Vec<&str> = names.iter().map(String::as_str).collect();
    Series::read(&dir.response(stem), &columns)
}
