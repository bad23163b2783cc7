//! `points.csv`: the chosen designs of every study (the paper's Table 3), and their labels.

use std::fmt;
use std::path::Path;
use std::str::FromStr;

use crate::error::{Error, Result};
use crate::objectives::Objective;
use crate::output::{exact, write_atomic};
use crate::studydir::csvfile::CsvFile;

/// Which point of a front a design is.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum PointLabel {
    /// Best first objective of a two-objective study, with the study's number in a
    /// multi-study run (X1 … X6) or none (X).
    X(Option<u32>),
    /// Best second objective.
    Y(Option<u32>),
    /// The trade-off (knee) point.
    Z(Option<u32>),
    /// The point nearest the normalised utopia point (studies of three or more objectives).
    U(Option<u32>),
    /// Best value of one objective of a study with three or more.
    Best(Objective),
}

impl PointLabel {
    /// Whether this is a trade-off point (the rows of Table 5).
    pub fn is_tradeoff(&self) -> bool {
        matches!(self, PointLabel::Z(_))
    }
}

impl fmt::Display for PointLabel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = |k: &Option<u32>| k.map(|k| k.to_string()).unwrap_or_default();
        match self {
            PointLabel::X(k) => write!(f, "X{}", n(k)),
            PointLabel::Y(k) => write!(f, "Y{}", n(k)),
            PointLabel::Z(k) => write!(f, "Z{}", n(k)),
            PointLabel::U(k) => write!(f, "U{}", n(k)),
            PointLabel::Best(o) => write!(f, "best {o}"),
        }
    }
}

impl FromStr for PointLabel {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        if let Some(code) = s.strip_prefix("best ") {
            return code.parse().map(PointLabel::Best).map_err(|e: Error| e.to_string());
        }
        let bad = || {
            format!(
                "{s:?} is not a point label (X, Y, Z, U with an optional number, or \"best CODE\")"
            )
        };
        let mut chars = s.chars();
        let kind = chars.next().ok_or_else(bad)?;
        let rest = chars.as_str();
        let n = if rest.is_empty() { None } else { Some(rest.parse::<u32>().map_err(|_| bad())?) };
        match kind {
            'X' => Ok(PointLabel::X(n)),
            'Y' => Ok(PointLabel::Y(n)),
            'Z' => Ok(PointLabel::Z(n)),
            'U' => Ok(PointLabel::U(n)),
            _ => Err(bad()),
        }
    }
}

/// The labels of the chosen points of every study of a run, in order: X, Y, Z for two
/// objectives (numbered X1 … Z6 in a run of several studies), else the best point of each
/// objective, U (nearest the normalised utopia point), then Z.
pub fn labels(studies: &[Vec<Objective>]) -> Vec<Vec<PointLabel>> {
    studies
        .iter()
        .enumerate()
        .map(|(k, objectives)| {
            let n = (studies.len() > 1).then_some(k as u32 + 1);
            let mut l: Vec<PointLabel> = if objectives.len() == 2 {
                vec![PointLabel::X(n), PointLabel::Y(n)]
            } else {
                let mut b: Vec<PointLabel> =
                    objectives.iter().map(|o| PointLabel::Best(o.clone())).collect();
                b.push(PointLabel::U(n));
                b
            };
            l.push(PointLabel::Z(n));
            l
        })
        .collect()
}

/// One chosen design of a study: its label, objective values, variables and metrics.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// The study's name, e.g. `SA-TF`.
    pub study: String,
    /// Which point.
    pub label: PointLabel,
    /// The study's objective values F1..Fm.
    pub f: Vec<f64>,
    /// The design: the values of the run's design variables, in order.
    pub design: Vec<f64>,
    /// Its values of the run's measured columns (the metrics of its scenarios).
    pub values: Vec<f64>,
}

impl Point {
    /// Its value of column `o` among the run's `columns`.
    pub fn value(&self, columns: &[Objective], o: &Objective) -> Option<f64> {
        columns.iter().position(|c| c == o).and_then(|k| self.values.get(k).copied())
    }
}

fn header(m: usize, variables: &[&str], columns: &[Objective]) -> Vec<String> {
    let mut h = vec!["study".to_string(), "point".to_string()];
    h.extend((1..=m).map(|k| format!("F{k}")));
    h.extend(variables.iter().map(|s| s.to_string()));
    h.extend(columns.iter().map(|c| c.code()));
    h
}

/// Writes `points.csv`: study, point, F1..Fm, the design (its `variables`) and the run's
/// measured `columns`, full precision.
pub fn write(
    path: &Path,
    points: &[Point],
    variables: &[&str],
    columns: &[Objective],
) -> Result<()> {
    let m = points.iter().map(|p| p.f.len()).max().unwrap_or(2);
    let mut csv = header(m, variables, columns).join(",");
    csv.push('\n');
    for p in points {
        let mut cells = vec![p.study.clone(), p.label.to_string()];
        cells.extend((0..m).map(|k| p.f.get(k).map_or(String::new(), |v| exact(*v))));
        cells.extend(p.design.iter().map(|v| exact(*v)));
        cells.extend(p.values.iter().map(|v| exact(*v)));
        csv.push_str(&cells.join(","));
        csv.push('\n');
    }
    write_atomic(path, csv.as_bytes())
}

/// Reads `points.csv` back: exactly the points of [`labels`] for `studies` (name and
/// objectives), in order, with the run's design `variables` and measured `columns`.
pub fn read(
    path: &Path,
    studies: &[(String, Vec<Objective>)],
    variables: &[&str],
    columns: &[Objective],
) -> Result<Vec<Point>> {
    let file = CsvFile::read(path)?;
    let m = file
        .header()
        .iter()
        .filter(|h| h.strip_prefix('F').is_some_and(|k| k.parse::<usize>().is_ok()))
        .count();
    file.expect_header(&header(m, variables, columns))?;
    let objectives: Vec<Vec<Objective>> = studies.iter().map(|s| s.1.clone()).collect();
    let expected: Vec<(&str, PointLabel)> = studies
        .iter()
        .zip(labels(&objectives))
        .flat_map(|((name, _), ls)| ls.into_iter().map(move |l| (name.as_str(), l)))
        .collect();
    if file.len() != expected.len() {
        return Err(file.damaged(format!(
            "{} points where the studies of summary.json have {}",
            file.len(),
            expected.len()
        )));
    }
    let mut out = Vec::with_capacity(file.len());
    for (row, (study, want)) in file.rows().zip(expected) {
        let label: PointLabel = row.text(1).parse().map_err(|e| row.damaged(e))?;
        if row.text(0) != study || label != want {
            return Err(row.damaged(format!(
                "point {} {} where {study} {want} was expected",
                row.text(0),
                row.text(1)
            )));
        }
        let m = studies.iter().find(|s| s.0 == study).map_or(0, |s| s.1.len());
        let study = study.to_string();
        let f = (0..m).map(|k| row.number(2 + k)).collect::<Result<Vec<f64>>>()?;
        let values =
            columns.iter().map(|c| row.number_of(&c.code())).collect::<Result<Vec<f64>>>()?;
        out.push(Point { study, label, f, design: row.design(variables)?, values });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_round_trip() {
        for s in ["X1", "Y6", "Z", "Z12", "best SA", "best SNS"] {
            assert_eq!(s.parse::<PointLabel>().unwrap().to_string(), s);
        }
        for bad in ["", "Q1", "X-1", "best XX", "Zed"] {
            assert!(bad.parse::<PointLabel>().is_err(), "{bad}");
        }
    }
}
