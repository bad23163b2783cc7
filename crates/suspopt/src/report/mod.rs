//! The report of a study directory, from its files alone: `table3.md` … `table5.md`,
//! `figures/*.svg` and the self-contained `report.html` (inline SVG and CSS, nothing
//! fetched). `suspopt report DIR` writes the same bytes as the run that made the directory.
//!
//! No model work is redone: W's metrics, the bump roads' peaks and the modes are read from
//! `summary.json` and `modes.csv`; only arithmetic on them (SNC, SNS) is done here. The
//! page carries an explorer of the fronts (inline script and data, [`explorer`]); the
//! figures stay static SVG for print.

mod checks;
mod convergence;
mod explorer;
mod figures;
pub mod front_figure;
mod html;
mod many;
pub mod palette;
pub mod plots;
mod responses;
mod scenarios;
mod spectra;
mod spectrum_plots;
mod study;
pub mod tables;

use crate::config::PAPER_PAIRS;
use crate::error::Result;
use crate::objectives::{Objective, Weighting};
use crate::output::write_atomic;
use crate::roads::is_paper_step;
use crate::studydir::responses::{read_bumps, read_study_road, BUMP_ROADS};
use crate::studydir::summary::RunKind;
use crate::studydir::values::column_value;
use crate::studydir::{self, Front, StudyDir, Summary};
use study::Study;

/// Whether the run is the paper's study under the paper's conditions: its car, its step
/// road and its five pairs. Only then do Table 4 and the figures compare with and number
/// as the paper.
pub fn is_paper_study(s: &Summary) -> bool {
    s.command == RunKind::Reproduce
        && s.config.model == ride::model::Model::default()
        && s.config.variables.as_deref().is_none_or(|v| v == ride::DESIGN_VARIABLES)
        && is_paper_step(s.config.road())
        && s.config.study.pairs == PAPER_PAIRS
}

/// Reads `dir` and writes its tables, figures and report.
pub fn write(dir: &StudyDir) -> Result<()> {
    checks::no_links(dir)?;
    let summary = Summary::read(&dir.summary())?;
    checks::settings_agree(dir, &summary)?;
    let car = summary
        .config
        .car()
        .map_err(|e| crate::error::Error::damaged(&dir.summary(), e.to_string()))?;
    let studies = summary
        .studies
        .iter()
        .map(|s| {
            Ok(Study {
                name: s.study.clone(),
                objectives: s.objectives.clone(),
                front: Front::read(&dir.front(&s.study), car.names(), &s.objectives[..2])?,
                history: studydir::history::read(&dir.history(&s.study), &s.objectives)?,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let names: Vec<(String, Vec<Objective>)> =
        summary.studies.iter().map(|s| (s.study.clone(), s.objectives.clone())).collect();
    let points = studydir::points::read(&dir.points(), &names, car.names(), &summary.columns)?;
    let mut designs: Vec<String> =
        points.iter().map(|p| format!("{} {}", p.study, p.label)).collect();
    designs.push("W".into());
    let modes = studydir::modes::read(&dir.modes(), &designs, car.model.family().mode_labels())?;
    let paper = is_paper_study(&summary);
    let weighting = summary.scales.map(|scales| Weighting { scales, weights: summary.weights });
    checks::agree(dir, &summary, &car, &studies, &points, weighting.as_ref())?;
    let mut figs = figures::fronts(&studies, &points, &summary, weighting.as_ref(), paper)?;
    if let Some(rp) = &summary.response_point {
        let label = rp.point.as_str();
        let road = read_study_road(dir, label)?;
        let point = points.iter().find(|p| p.study == rp.study && p.label.to_string() == rp.point);
        let exact = point.map(|p| {
            ride::Metric::ALL.map(|m| {
                let o = Objective::metric(m);
                let v = |values: &[f64]| column_value(&o, &summary.columns, values, None);
                (v(&p.values), v(&summary.w))
            })
        });
        let exact = exact.filter(|e| e.iter().all(|(a, b)| a.is_finite() && b.is_finite()));
        figs.extend(responses::study_road(&road, label, &summary.road, paper, exact)?);
        if let Some(bumps) = &summary.bump_roads {
            let low = read_bumps(dir, BUMP_ROADS[0], label)?;
            let high = read_bumps(dir, BUMP_ROADS[1], label)?;
            figs.extend(responses::bump_roads(&low, &high, bumps, label, paper)?);
        }
    }
    if let Some(rr) = &summary.random_road {
        let spectra = studydir::spectra::read(dir, &rr.designs)?;
        let objectives = studies.first().map_or(&[][..], |s| &s.objectives[..]);
        figs.extend(spectra::random_road(&spectra, rr, objectives)?);
        if !rr.lift_off.is_empty() {
            let lift = studydir::spectra::read_lift_off(dir, &rr.lift_off)?;
            figs.push(spectra::lift_off(&lift, rr, objectives)?);
        }
    }
    figs.extend(many::many_objective(&studies, &points, &summary)?);
    figs.extend(scenarios::figures(&points, &summary)?);
    figs.push(convergence::convergence(&studies, &summary)?);
    let tables = html::Tables::new(&summary, &car, &points, paper);
    for (n, text) in tables.markdown(&summary) {
        write_atomic(&dir.table(n), text.as_bytes())?;
    }
    for f in &figs {
        write_atomic(&dir.figure(&f.file), f.svg.as_bytes())?;
    }
    let data = explorer::data(&studies, &points, &summary, weighting.as_ref(), &figs);
    let page = html::page(&summary, &tables, &figs, &modes, &data);
    write_atomic(&dir.report(), page.as_bytes())
}
