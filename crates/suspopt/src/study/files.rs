//! Writing a run's results into its study directory: each study's front and history, the
//! chosen points and their modes.

use crate::config::Car;
use crate::error::{Error, Result};
use crate::objectives::Objective;
use crate::study::run::StudyResult;
use crate::studydir::{self, DesignModes, Front, FrontRow, Point, StudyDir};

/// The provenance of a study's files.
pub fn provenance(r: &StudyResult) -> String {
    format!("suspopt {}, study {}, seed {}", env!("CARGO_PKG_VERSION"), r.name, r.seed)
}

/// `fronts/<name>.csv` (the study's columns: every metric of every scenario, then the
/// objectives that are not among them) and `history/<name>.csv`.
pub fn write_study(dir: &StudyDir, r: &StudyResult) -> Result<()> {
    let rows = r
        .front
        .iter()
        .map(|p| FrontRow { design: p.design.clone(), values: p.values.clone() })
        .collect();
    let variables = r.variables.iter().map(|v| v.to_string()).collect();
    Front { variables, columns: r.columns.clone(), rows }.write(&dir.front(&r.name))?;
    studydir::history::write(
        &dir.history(&r.name),
        &provenance(r),
        &r.objectives,
        &r.reference,
        &r.history,
    )
}

/// `points.csv` (with the run's measured `columns`) and `modes.csv` (the modes of every
/// point and of W, on the configuration's car).
pub fn write_points(
    dir: &StudyDir,
    car: &Car,
    points: &[Point],
    columns: &[Objective],
) -> Result<()> {
    studydir::points::write(&dir.points(), points, car.names(), columns)?;
    let mut designs: Vec<(String, Vec<f64>)> =
        points.iter().map(|p| (format!("{} {}", p.study, p.label), p.design.clone())).collect();
    designs.push(("W".into(), car.reference()));
    let labels = car.model.family().mode_labels();
    let all = designs
        .into_iter()
        .map(|(name, d)| {
            let what = |e| Error::model(format!("modes of {name}"), e);
            let m = car.with(&d).and_then(|m| m.modes()).map_err(what)?;
            Ok(DesignModes::new(name, labels, &m))
        })
        .collect::<Result<Vec<_>>>()?;
    studydir::modes::write(&dir.modes(), labels, &all)
}
