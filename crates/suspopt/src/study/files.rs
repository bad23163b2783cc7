//! Writing a run's results into its study directory: each study's front and history, the
//! chosen points and their modes.

use ride::modal::{modes, FULL_CAR_MODE_LABELS};
use ride::models::FullCar;
use ride::{Design, Vehicle};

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
    let rows =
        r.front.iter().map(|p| FrontRow { design: p.design, values: p.values.clone() }).collect();
    Front { columns: r.columns.clone(), rows }.write(&dir.front(&r.name))?;
    studydir::history::write(
        &dir.history(&r.name),
        &provenance(r),
        &r.objectives,
        &r.reference,
        &r.history,
    )
}

/// `points.csv` (with the run's measured `columns`) and `modes.csv` (the modes of every
/// point and of W, on the configuration's vehicle).
pub fn write_points(
    dir: &StudyDir,
    vehicle: &Vehicle,
    points: &[Point],
    columns: &[Objective],
) -> Result<()> {
    studydir::points::write(&dir.points(), points, columns)?;
    let mut designs: Vec<(String, Design)> =
        points.iter().map(|p| (format!("{} {}", p.study, p.label), p.design)).collect();
    designs.push(("W".into(), Design::W));
    let all = designs
        .into_iter()
        .map(|(name, d)| {
            let car = FullCar::new(vehicle, &d)?;
            let m = modes(&car.mechanism, &FULL_CAR_MODE_LABELS)
                .map_err(|e| Error::model(format!("modes of {name}"), e))?;
            Ok(DesignModes::new(name, &m))
        })
        .collect::<Result<Vec<_>>>()?;
    studydir::modes::write(&dir.modes(), &all)
}
