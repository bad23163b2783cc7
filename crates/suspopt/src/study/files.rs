//! Writing a run's results into its study directory: each study's front and history, the
//! chosen points and their modes.

use ride::modal::{modes, FULL_CAR_MODE_LABELS};
use ride::models::FullCar;
use ride::{Design, Metric, Vehicle};

use crate::error::{Error, Result};
use crate::objectives::{Objective, Weighting};
use crate::study::run::StudyResult;
use crate::studydir::{self, DesignModes, Front, FrontRow, Point, StudyDir};

/// The provenance of a study's files.
pub fn provenance(r: &StudyResult) -> String {
    format!("suspopt {}, study {}, seed {}", env!("CARGO_PKG_VERSION"), r.name, r.seed)
}

/// `fronts/<name>.csv` (the six metrics, then any weighted objective) and
/// `history/<name>.csv`.
pub fn write_study(dir: &StudyDir, r: &StudyResult, weighting: Option<&Weighting>) -> Result<()> {
    let mut columns: Vec<Objective> = Metric::ALL.into_iter().map(Objective::Metric).collect();
    columns.extend(r.objectives.iter().copied().filter(|o| o.is_weighted()));
    let rows = r
        .front
        .iter()
        .map(|p| FrontRow {
            design: p.design,
            values: columns.iter().map(|o| o.value(&p.metrics, weighting)).collect(),
        })
        .collect();
    Front { columns, rows }.write(&dir.front(&r.name))?;
    studydir::history::write(
        &dir.history(&r.name),
        &provenance(r),
        &r.objectives,
        &r.reference,
        &r.history,
    )
}

/// `points.csv` and `modes.csv` (the modes of every point and of W).
pub fn write_points(dir: &StudyDir, vehicle: &Vehicle, points: &[Point]) -> Result<()> {
    studydir::points::write(&dir.points(), points)?;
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
