//! `fronts/<study>.csv`: every non-dominated design of a study's final population with the
//! values the study computed (SPEC §6: the six design variables, then the metric codes).

use std::path::Path;

use crate::error::Result;
use crate::objectives::Objective;
use crate::output::{exact, write_atomic};
use crate::studydir::csvfile::CsvFile;

/// One design of a front and its values, in the order of [`Front::columns`].
#[derive(Debug, Clone, PartialEq)]
pub struct FrontRow {
    /// The design variables' values, in [`Front::variables`]' order.
    pub design: Vec<f64>,
    /// Its values.
    pub values: Vec<f64>,
}

/// A front file: which values it carries, and its rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Front {
    /// The design variables' names, the first columns.
    pub variables: Vec<String>,
    /// The value columns after the design variables.
    pub columns: Vec<Objective>,
    /// The designs, sorted by the study's first objective.
    pub rows: Vec<FrontRow>,
}

impl Front {
    /// The header line (SPEC §6).
    pub fn header(&self) -> String {
        let mut h = self.variables.clone();
        h.extend(self.columns.iter().map(|c| c.code().to_string()));
        h.join(",")
    }

    /// The column of objective `o`, if the front carries it.
    pub fn column(&self, o: &Objective) -> Option<usize> {
        self.columns.iter().position(|c| c == o)
    }

    /// The CSV text: the header, then one row a design, full precision.
    pub fn to_csv(&self) -> String {
        let mut text = self.header();
        text.push('\n');
        for r in &self.rows {
            let cells: Vec<String> = r.design.iter().chain(&r.values).map(|v| exact(*v)).collect();
            text.push_str(&cells.join(","));
            text.push('\n');
        }
        text
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        write_atomic(path, self.to_csv().as_bytes())
    }

    /// Reads a front file of the design `variables`; `needed` columns must be present.
    pub fn read(path: &Path, variables: &[&str], needed: &[Objective]) -> Result<Self> {
        let file = CsvFile::read(path)?;
        let h = file.header();
        let n = variables.len();
        if h.len() < n || h[..n].iter().zip(variables).any(|(a, b)| a != b) {
            return Err(file.damaged(format!("the header must start with {}", variables.join(","))));
        }
        let columns = h[n..]
            .iter()
            .map(|c| c.parse::<Objective>().map_err(|e| file.damaged(format!("column {c:?}: {e}"))))
            .collect::<Result<Vec<_>>>()?;
        for o in needed {
            if !columns.contains(o) {
                return Err(file.damaged(format!("no column {:?}", o.code())));
            }
        }
        let mut rows = Vec::with_capacity(file.len());
        for row in file.rows() {
            let values = (n..h.len()).map(|c| row.number(c)).collect::<Result<Vec<f64>>>()?;
            rows.push(FrontRow { design: row.design(variables)?, values });
        }
        if rows.is_empty() {
            return Err(file.damaged("no designs"));
        }
        let variables = variables.iter().map(|v| v.to_string()).collect();
        Ok(Self { variables, columns, rows })
    }
}
