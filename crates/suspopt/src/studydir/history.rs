//! `history/<study>.csv`: per generation, the evaluations so far, the hypervolume of the
//! feasible first front (fixed reference point, stated in the first line) and the best
//! value of each objective.

use std::fmt::Write as _;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::objectives::Objective;
use crate::output::{exact, write_atomic};
use crate::studydir::csvfile::CsvFile;

/// One generation's record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HistoryRow {
    /// Generation (0 = initial population).
    pub generation: usize,
    /// Designs evaluated so far.
    pub evaluations: usize,
    /// Hypervolume of the feasible first front for the study's fixed reference point.
    pub hypervolume: f64,
    /// Best value of each objective in the population.
    pub best: Vec<f64>,
}

/// Samples of the Monte Carlo hypervolume estimate of a study of four or more objectives.
pub const MONTE_CARLO_SAMPLES: usize = 20_000;

/// Whether the hypervolume of a study of `objectives` objectives is a Monte Carlo estimate
/// (of [`MONTE_CARLO_SAMPLES`] seeded samples) rather than exact.
pub fn is_estimated(objectives: usize) -> bool {
    objectives > 3
}

fn header(objectives: &[Objective]) -> Vec<String> {
    let mut h: Vec<String> =
        ["generation", "evaluations", "hypervolume"].iter().map(|s| s.to_string()).collect();
    h.extend(objectives.iter().map(|o| format!("best_{o}")));
    h
}

/// Writes the history with its provenance line.
pub fn write(
    path: &Path,
    provenance: &str,
    objectives: &[Objective],
    reference: &[f64],
    rows: &[HistoryRow],
) -> Result<()> {
    let point: Vec<String> =
        objectives.iter().zip(reference).map(|(o, v)| format!("{o}={}", exact(*v))).collect();
    let mut h = format!(
        "# {provenance}; hypervolume reference point: {} (1.1 × the worst of the initial population){}\n",
        point.join(", "),
        if is_estimated(objectives.len()) {
            "; for four or more objectives the hypervolume is a Monte Carlo estimate of 20 000 seeded samples"
        } else {
            ""
        }
    );
    let _ = writeln!(h, "{}", header(objectives).join(","));
    for r in rows {
        let best: Vec<String> = r.best.iter().map(|v| exact(*v)).collect();
        let _ = writeln!(
            h,
            "{},{},{},{}",
            r.generation,
            r.evaluations,
            exact(r.hypervolume),
            best.join(",")
        );
    }
    write_atomic(path, h.as_bytes())
}

/// Reads a history back: generations must count up from 0.
pub fn read(path: &Path, objectives: &[Objective]) -> Result<Vec<HistoryRow>> {
    let file = CsvFile::read(path)?;
    file.expect_header(&header(objectives))?;
    let mut rows: Vec<HistoryRow> = Vec::with_capacity(file.len());
    for row in file.rows() {
        let r = HistoryRow {
            generation: row.count_of("generation")?,
            evaluations: row.count_of("evaluations")?,
            hypervolume: row.number_of("hypervolume")?,
            best: (3..3 + objectives.len()).map(|c| row.number(c)).collect::<Result<_>>()?,
        };
        if r.generation != rows.len() {
            return Err(row.damaged(format!(
                "generation {} where {} was expected",
                r.generation,
                rows.len()
            )));
        }
        rows.push(r);
    }
    if rows.is_empty() {
        return Err(file.damaged("no generations"));
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_estimate_is_the_one_a_study_records() {
        // The studies compute it; the history names it and the report draws its error.
        assert_eq!(super::MONTE_CARLO_SAMPLES, crate::study::run::HYPERVOLUME_SAMPLES);
    }
}
