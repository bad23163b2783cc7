//! `suspopt reproduce` and `suspopt optimize`: check everything, take the directory, run in
//! a thread pool, record how the run ended, say where the results are.
//!
//! Everything that can be refused is refused before the first byte is written: the
//! settings, the problems, the directory (ours, unlocked, no links) and, with `--resume`,
//! every checkpoint.

use std::time::Instant;

use crate::cli::args::{OptimizeArgs, ReproduceArgs, StudyArgs};
use crate::cli::inputs::{study_config, thread_pool, with_road};
use crate::config::Config;
use crate::error::{Error, Result};
use crate::objectives::{Constraint, Objective};
use crate::optimize::{self, Goals};
use crate::paper;
use crate::roads::describe;
use crate::study::{Progress, RunOptions, StudyRun};
use crate::studydir::checkpoint::Checkpoint;
use crate::studydir::summary::RunKind;
use crate::studydir::{DirLock, StudyDir};

/// A study needs a road that moves the car: on a flat one every metric of every design is 0
/// and there is nothing to trade off.
fn check_study_road(config: &Config) -> Result<()> {
    if config.road().is_flat() {
        return Err(Error::input(format!(
            "road: {} never leaves height 0, so every metric of every design would be 0: a study needs a road with a step, bumps or a profile that is not flat",
            describe(config.road())
        )));
    }
    Ok(())
}

fn options(a: &StudyArgs) -> RunOptions {
    RunOptions {
        resume: a.resume,
        progress: if a.quiet { Progress::Quiet } else { Progress::Auto },
    }
}

/// Takes the directory for a run whose studies are planned: checks it, locks it, checks
/// every checkpoint a resumed run will read (and any `extra` one it cannot check against
/// settings yet), then starts it.
fn take_dir(
    dir: &StudyDir,
    a: &StudyArgs,
    command: RunKind,
    runs: &[&StudyRun],
    extra: &[&str],
) -> Result<DirLock> {
    dir.check_for_run(command, a.resume, a.force)?;
    let lock = dir.lock()?;
    if a.resume {
        for run in runs {
            run.checkpoint_to_resume()?;
        }
        for name in extra {
            let path = dir.checkpoint(name);
            if path.exists() {
                Checkpoint::read(&path)?;
            }
        }
        if !a.quiet {
            if let Some(m) = dir.marker()? {
                eprintln!(
                    "resuming {} (its {} run is {:?})",
                    dir.root().display(),
                    m.command_name(),
                    m.state
                );
            }
        }
    }
    lock.start(command, a.resume)?;
    Ok(lock)
}

/// `suspopt reproduce`.
pub fn reproduce(a: &ReproduceArgs) -> Result<()> {
    let config = study_config(&a.study)?;
    check_study_road(&config)?;
    let dir = StudyDir::new(&a.out);
    let pool = thread_pool(a.study.threads)?;
    let runs = paper::plan(&config, &dir, options(&a.study))?;
    let planned: Vec<&StudyRun> = runs.iter().collect();
    let lock = take_dir(&dir, &a.study, RunKind::Reproduce, &planned, &[paper::WEIGHTED_STUDY])?;
    let start = Instant::now();
    let outcome = pool.install(|| paper::reproduce(&config, runs, &dir, options(&a.study)));
    lock.finish(RunKind::Reproduce, &outcome)?;
    outcome?;
    if !a.study.quiet {
        eprintln!("wrote {} in {:.1} s", dir.root().display(), start.elapsed().as_secs_f64());
    }
    Ok(())
}

/// `suspopt optimize`.
pub fn optimize(a: &OptimizeArgs) -> Result<()> {
    let config = with_road(study_config(&a.study)?, &a.road)?;
    check_study_road(&config)?;
    let goals = Goals {
        objectives: a
            .objectives
            .as_ref()
            .map(|list| list.split(',').map(str::parse).collect::<Result<Vec<Objective>>>())
            .transpose()
            .map_err(|e| Error::input(format!("--objectives: {e}")))?,
        constraints: if a.constraint.is_empty() {
            None
        } else {
            Some(a.constraint.iter().map(|s| s.parse()).collect::<Result<Vec<Constraint>>>()?)
        },
    };
    let problem = optimize::problem(&config, &goals)?;
    let dir = StudyDir::new(&a.out);
    let pool = thread_pool(a.study.threads)?;
    let run = optimize::plan(&config, problem, &dir, options(&a.study))?;
    let lock = take_dir(&dir, &a.study, RunKind::Optimize, &[&run], &[])?;
    let outcome = pool.install(|| optimize::optimize(&config, run, &dir));
    lock.finish(RunKind::Optimize, &outcome)?;
    let summary = outcome?;
    if !a.study.quiet {
        let size = summary.studies.first().map_or(0, |s| s.front_size);
        eprintln!("wrote {} ({size} designs on the front)", dir.root().display());
    }
    Ok(())
}
