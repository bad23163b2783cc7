//! The points chosen on each front: X (best first objective), Y (best second) and Z (the
//! knee) of a two-objective study; the best point of each objective, U (nearest the
//! normalised utopia point) and Z otherwise.

use crate::study::run::StudyResult;
use crate::studydir::points::labels;
use crate::studydir::Point;

/// The chosen points of every study, in study order, labelled by
/// [`labels`]: the extremes of each objective, then the
/// knee; with the values of the first `measured` columns (those every study of the run
/// shares: the metrics of its scenarios).
pub fn choose_points(results: &[StudyResult], measured: usize) -> Vec<Point> {
    let objectives: Vec<_> = results.iter().map(|r| r.objectives.clone()).collect();
    let mut rows = Vec::new();
    for (r, names) in results.iter().zip(labels(&objectives)) {
        let indices = r.extremes.iter().chain(r.utopia.iter()).chain(std::iter::once(&r.knee));
        for (label, &i) in names.into_iter().zip(indices) {
            let p = &r.front[i];
            rows.push(Point {
                study: r.name.clone(),
                label,
                f: p.f.clone(),
                design: p.design.clone(),
                values: p.values[..measured.min(p.values.len())].to_vec(),
            });
        }
    }
    rows
}
