//! Designs from a CSV file whose header names the six design variables (any order, other
//! columns ignored): `suspopt evaluate --designs FILE`, and the fronts it re-checks.

use std::path::Path;

use ride::{Design, DESIGN_VARIABLES};

use crate::error::{Error, Result};
use crate::studydir::csvfile::CsvFile;

/// Reads and validates every design of `path`, row by row (a file of a million designs
/// holds 48 MB of designs, not its text); errors name the file, the line and the field.
pub fn read_csv(path: &Path) -> Result<Vec<Design>> {
    let mut out = Vec::new();
    let mut checked = false;
    CsvFile::stream(path, |row| {
        if !checked {
            check_header(path, row.header())?;
            checked = true;
        }
        let d = row.design()?;
        d.validate().map_err(|e| row.damaged(e))?;
        out.push(d);
        Ok(())
    })
    .and_then(|file| if checked { Ok(()) } else { check_header(path, file.header()) })?;
    if out.is_empty() {
        return Err(Error::input(format!(
            "{}: no designs (the file has a header but no rows)",
            path.display()
        )));
    }
    Ok(out)
}

fn check_header(path: &Path, header: &[String]) -> Result<()> {
    for name in DESIGN_VARIABLES {
        if !header.iter().any(|h| h == name) {
            return Err(Error::input(format!(
                "{}: the header has no column {name:?} (expected the columns {})",
                path.display(),
                DESIGN_VARIABLES.join(",")
            )));
        }
    }
    Ok(())
}
