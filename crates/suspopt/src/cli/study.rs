//! `suspopt reproduce` and `suspopt optimize`: check everything, prepare the directory,
//! run in a thread pool, say where the results are.

use std::time::Instant;

use crate::cli::args::{OptimizeArgs, ReproduceArgs, StudyArgs};
use crate::cli::inputs::{study_config, thread_pool, with_road};
use crate::error::{Error, Result};
use crate::objectives::{Constraint, Objective};
use crate::optimize::{self, Goals};
use crate::paper;
use crate::study::{Progress, RunOptions};
use crate::studydir::StudyDir;

fn options(a: &StudyArgs) -> RunOptions {
    RunOptions {
        resume: a.resume,
        progress: if a.quiet { Progress::Quiet } else { Progress::Auto },
    }
}

fn prepare(dir: &StudyDir, a: &StudyArgs) -> Result<()> {
    if a.resume && !dir.is_ours() {
        return Err(Error::input(format!(
            "--resume: {} holds no suspopt study to resume",
            dir.root().display()
        )));
    }
    dir.prepare(a.force || a.resume)
}

/// `suspopt reproduce`.
pub fn reproduce(a: &ReproduceArgs) -> Result<()> {
    let config = study_config(&a.study)?;
    config.validate_paper_study()?;
    let dir = StudyDir::new(&a.out);
    let pool = thread_pool(a.study.threads)?;
    prepare(&dir, &a.study)?;
    let start = Instant::now();
    pool.install(|| paper::reproduce(&config, &dir, options(&a.study)))?;
    if !a.study.quiet {
        eprintln!("wrote {} in {:.1} s", dir.root().display(), start.elapsed().as_secs_f64());
    }
    Ok(())
}

/// `suspopt optimize`.
pub fn optimize(a: &OptimizeArgs) -> Result<()> {
    let config = with_road(study_config(&a.study)?, &a.road)?;
    let goals = Goals {
        objectives: a
            .objectives
            .as_ref()
            .map(|list| list.split(',').map(str::parse).collect::<Result<Vec<Objective>>>())
            .transpose()?,
        constraints: if a.constraint.is_empty() {
            None
        } else {
            Some(a.constraint.iter().map(|s| s.parse()).collect::<Result<Vec<Constraint>>>()?)
        },
    };
    let problem = optimize::problem(&config, &goals)?;
    let dir = StudyDir::new(&a.out);
    let pool = thread_pool(a.study.threads)?;
    prepare(&dir, &a.study)?;
    let summary = pool.install(|| optimize::optimize(&config, problem, &dir, options(&a.study)))?;
    if !a.study.quiet {
        let size = summary.studies.first().map_or(0, |s| s.front_size);
        eprintln!("wrote {} ({size} designs on the front)", dir.root().display());
    }
    Ok(())
}
