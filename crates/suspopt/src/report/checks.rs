//! What the report checks across the files of a study directory before it draws anything:
//! each file reads back on its own ([`crate::studydir`]), and together they must agree —
//! a summary's front size with its front file, each chosen point with a row of its study's
//! front, every front design within the study's bounds — and no file may be a symbolic
//! link (the report reads only what suspopt wrote). A disagreement is a damaged directory:
//! one line naming the file and what is wrong (exit code 2).

use crate::config::{check_generations, check_population};
use crate::error::{Error, Result};
use crate::objectives::Weighting;
use crate::report::study::Study;
use crate::studydir::state::SUBDIRS;
use crate::studydir::values::column_value;
use crate::studydir::{Point, StudyDir, Summary};

/// Refuses a symbolic link anywhere among the directory's files and subdirectories.
pub fn no_links(dir: &StudyDir) -> Result<()> {
    let root = dir.root();
    let mut places = vec![root.to_path_buf()];
    places.extend(SUBDIRS.iter().map(|s| root.join(s)));
    for place in places {
        let Ok(entries) = std::fs::read_dir(&place) else { continue };
        for e in entries {
            let p = e.map_err(|e| Error::io("read", &place, e))?.path();
            if std::fs::symlink_metadata(&p).is_ok_and(|m| m.file_type().is_symlink()) {
                return Err(Error::damaged(
                    &p,
                    "is a symbolic link: the report reads only the files suspopt wrote into the directory",
                ));
            }
        }
    }
    Ok(())
}

/// Checks that the summary's settings are ones a run could have had and agree with each
/// other and with the directory's marker: its configuration valid, its population and
/// generations those of its configuration and within their limits, each study's
/// generations at most the run's, W's values non-negative, and the command and version
/// those the marker records.
pub fn settings_agree(dir: &StudyDir, summary: &Summary) -> Result<()> {
    let damaged = |m: String| Error::damaged(&dir.summary(), m);
    let c = &summary.config;
    c.validate().map_err(|e| damaged(format!("field config: {e}")))?;
    check_population(summary.population as u64)
        .map_err(|e| damaged(format!("field population = {}: expected {e}", summary.population)))?;
    check_generations(summary.generations as u64).map_err(|e| {
        damaged(format!("field generations = {}: expected {e}", summary.generations))
    })?;
    let s = &c.study;
    let pairs = [
        ("population", summary.population, s.population),
        ("generations", summary.generations, s.generations),
    ];
    for (key, top, inner) in pairs {
        if top != inner {
            return Err(damaged(format!(
                "field {key} = {top}, but its config's study.{key} = {inner}"
            )));
        }
    }
    if summary.seed != s.seed {
        return Err(damaged(format!(
            "field seed = {}, but its config's study.seed = {}",
            summary.seed, s.seed
        )));
    }
    for st in &summary.studies {
        if st.generations > summary.generations {
            return Err(damaged(format!(
                "study {}: generations = {}, more than the run's {}",
                st.study, st.generations, summary.generations
            )));
        }
    }
    if let Some((o, v)) = summary.columns.iter().zip(&summary.w).find(|(_, v)| **v < 0.0) {
        return Err(damaged(format!("field W: {o} = {v}, but every metric is >= 0")));
    }
    if let Some(m) = dir.marker()? {
        if m.command.is_some_and(|k| k != summary.command) {
            return Err(damaged(format!(
                "field command: {:?}, but {} records a {} run",
                summary.command,
                dir.root().join(crate::studydir::state::MARKER).display(),
                m.command_name()
            )));
        }
        if m.suspopt != summary.suspopt {
            return Err(damaged(format!(
                "field suspopt: version {}, but {} records version {}",
                summary.suspopt,
                dir.root().join(crate::studydir::state::MARKER).display(),
                m.suspopt
            )));
        }
    }
    Ok(())
}

/// Checks that the summary, the fronts and the points agree.
pub fn agree(
    dir: &StudyDir,
    summary: &Summary,
    car: &crate::config::Car,
    studies: &[Study],
    points: &[Point],
    weighting: Option<&Weighting>,
) -> Result<()> {
    let bounds = car.variables.bounds();
    for (st, s) in studies.iter().zip(&summary.studies) {
        let path = dir.front(&st.name);
        if st.front.rows.len() != s.front_size {
            return Err(Error::damaged(
                &dir.summary(),
                format!(
                    "study {}: front_size = {}, but {} holds {} designs",
                    st.name,
                    s.front_size,
                    path.display(),
                    st.front.rows.len()
                ),
            ));
        }
        for (k, row) in st.front.rows.iter().enumerate() {
            for ((name, &v), r) in st.front.variables.iter().zip(&row.design).zip(bounds) {
                if !(r.0..=r.1).contains(&v) {
                    return Err(Error::damaged(
                        &path,
                        format!(
                            "design {} (line {}): {name} = {v} lies outside the study's bounds [{}, {}]",
                            k + 1,
                            k + 2,
                            r.0,
                            r.1
                        ),
                    ));
                }
            }
        }
    }
    for p in points {
        let Some(st) = studies.iter().find(|s| s.name == p.study) else { continue };
        let columns = &st.front.columns;
        let on_front = st.front.rows.iter().any(|row| {
            row.design == p.design
                && st.objectives.iter().zip(&p.f).all(|(o, f)| {
                    column_value(o, columns, &row.values, weighting).to_bits() == f.to_bits()
                })
        });
        if !on_front {
            return Err(Error::damaged(
                &dir.points(),
                format!(
                    "point {} of study {}: its design and objectives are no row of {}",
                    p.label,
                    p.study,
                    dir.front(&p.study).display()
                ),
            ));
        }
    }
    Ok(())
}
