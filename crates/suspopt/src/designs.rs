//! Designs from a CSV file whose header names the six design variables (any order, other
//! columns ignored): `suspopt evaluate --designs FILE`, and the fronts it re-checks.

use std::path::Path;

use ride::{Design, DESIGN_VARIABLES};

use crate::error::{Error, Result};
use crate::studydir::csvfile::CsvFile;

/// Reads and validates every design of `path`; errors name the file, the line and the field.
pub fn read_csv(path: &Path) -> Result<Vec<Design>> {
    let file = CsvFile::read(path)?;
    for name in DESIGN_VARIABLES {
        if !file.header().iter().any(|h| h == name) {
            return Err(Error::input(format!(
                "{}: the header has no column {name:?} (expected the columns {})",
                path.display(),
                DESIGN_VARIABLES.join(",")
            )));
        }
    }
    let mut out = Vec::with_capacity(file.len());
    for row in file.rows() {
        let d = row.design()?;
        d.validate().map_err(|e| row.damaged(e))?;
        out.push(d);
    }
    if out.is_empty() {
        return Err(Error::input(format!(
            "{}: no designs (the file has a header but no rows)",
            path.display()
        )));
    }
    Ok(out)
}
