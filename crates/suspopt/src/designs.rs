//! Designs from a CSV file whose header names the six design variables (any order, other
//! columns ignored): `suspopt evaluate --designs FILE`, and the fronts it re-checks.

use std::path::Path;

use ride::model::Model;

use crate::config::Car;
use crate::error::{Error, Result};
use crate::studydir::csvfile::CsvFile;

/// Reads and validates every design of `path` for `car`, row by row (a file of a million
/// designs holds its values, not its text); errors name the file, the line and the field.
/// The header names the car's design variables in any order; other columns (a front's
/// metrics) are ignored, but a parameter of the model that is not a design variable is an
/// error (it would be silently replaced by the model's value).
pub fn read_csv(path: &Path, car: &Car) -> Result<Vec<Vec<f64>>> {
    let mut out = Vec::new();
    let mut checked = false;
    let names = car.names();
    CsvFile::stream(path, |row| {
        if !checked {
            check_header(path, row.header(), car)?;
            checked = true;
        }
        let d = row.design(names)?;
        let mut m: Model = car.model;
        for (n, v) in names.iter().zip(&d) {
            m.set(n, *v).map_err(|e| row.damaged(e))?;
        }
        out.push(d);
        Ok(())
    })
    .and_then(|file| if checked { Ok(()) } else { check_header(path, file.header(), car) })?;
    if out.is_empty() {
        return Err(Error::input(format!(
            "{}: no designs (the file has a header but no rows)",
            path.display()
        )));
    }
    Ok(out)
}

fn check_header(path: &Path, header: &[String], car: &Car) -> Result<()> {
    let family = car.model.family();
    for name in car.names() {
        if !header.iter().any(|h| h == name) {
            return Err(Error::input(format!(
                "{}: the header has no column {name:?}: the design variables of model {family} are {} (any order)",
                path.display(),
                car.names().join(",")
            )));
        }
    }
    let elsewhere = |h: &str| ride::model::Family::ALL.iter().any(|f| f.spec(h).is_some());
    if let Some(h) = header.iter().find(|h| family.spec(h).is_none() && elsewhere(h)) {
        return Err(Error::input(format!(
            "{}: column {h:?} is a parameter of another model, not of model {family} (its parameters: {}): is the file for model {family}?",
            path.display(),
            family.parameter_list()
        )));
    }
    if let Some(h) =
        header.iter().find(|h| family.spec(h).is_some() && !car.names().contains(&h.as_str()))
    {
        return Err(Error::input(format!(
            "{}: column {h:?} is a parameter of model {family} but not a design variable (the variables: {}); give it with --variables, or in [suspension]/[vehicle]",
            path.display(),
            car.names().join(",")
        )));
    }
    Ok(())
}
