//! `fronts/<study>.csv`: every non-dominated design of a study's final population with the
//! values the study computed (SPEC §6: the six design variables, then the metric codes).

use std::path::Path;

use ride::{Design, DESIGN_VARIABLES};

use crate::error::Result;
use crate::objectives::Objective;
use crate::output::{exact, write_atomic};
use crate::studydir::csvfile::CsvFile;

/// One design of a front and its values, in the order of [`Front::columns`].
#[derive(Debug, Clone, PartialEq)]
pub struct FrontRow {
    /// The design variables.
    pub design: Design,
    /// Its values.
    pub values: Vec<f64>,
}

/// A front file: which values it carries, and its rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Front {
    /// The value columns after the design variables.
    pub columns: Vec<Objective>,
    /// The designs, sorted by the study's first objective.
    pub rows: Vec<FrontRow>,
}

impl Front {
    /// The header line (SPEC §6).
    pub fn header(&self) -> String {
        let mut h = self.variables();
        h.extend(self.columns.iter().map(|c| c.code().to_string()));
        h.join(",")
    }

    /// The design-variable columns, before the value columns.
    pub fn variables(&self) -> Vec<String> {
        DESIGN_VARIABLES.iter().map(|s| s.to_string()).collect()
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
            let cells: Vec<String> =
                r.design.to_array().iter().chain(&r.values).map(|v| exact(*v)).collect();
            text.push_str(&cells.join(","));
            text.push('\n');
        }
        text
    }

    /// Writes the file.
    pub fn write(&self, path: &Path) -> Result<()> {
        write_atomic(path, self.to_csv().as_bytes())
    }

    /// Reads a front file; `needed` columns must be present.
    pub fn read(path: &Path, needed: &[Objective]) -> Result<Self> {
        let file = CsvFile::read(path)?;
        let h = file.header();
        if h.len() < 6 || h[..6] != DESIGN_VARIABLES.map(String::from) {
            return Err(
                file.damaged(format!("the header must start with {}", DESIGN_VARIABLES.join(",")))
            );
        }
        let columns = h[6..]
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
            let values = (6..h.len()).map(|c| row.number(c)).collect::<Result<Vec<f64>>>()?;
            rows.push(FrontRow { design: row.design()?, values });
        }
        if rows.is_empty() {
            return Err(file.damaged("no designs"));
        }
        Ok(Self { columns, rows })
    }
}
