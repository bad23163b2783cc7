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
use crate::output::{advise, note};
use crate::paper;
use crate::roads::describe;
use crate::study::setup::settings_digest;
use crate::study::{Progress, RunOptions, StudyRun};
use crate::studydir::checkpoint::Checkpoint;
use crate::studydir::summary::RunKind;
use crate::studydir::{DirLock, StudyDir, Workspace};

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

/// A directory taken for a run: its lock, where the run writes, and the run's settings.
struct Taken {
    lock: DirLock,
    work: Workspace,
    settings: String,
}

/// Takes the directory for a run whose studies are planned: checks it, locks it, decides
/// where the run writes (its staging directory when it holds a previous run), points the
/// runs' checkpoints there, checks every checkpoint a resumed run will read (and any
/// `extra` one it cannot check against settings yet), then starts it.
fn take_dir(
    dir: &StudyDir,
    a: &StudyArgs,
    command: RunKind,
    runs: &mut [&mut StudyRun],
    extra: &[&str],
    settings: String,
) -> Result<Taken> {
    dir.check_for_run(command, a.resume, a.force)?;
    let lock = dir.lock()?;
    let work = lock.workspace(a.resume)?;
    for run in runs.iter_mut() {
        run.relocate(work.dir());
    }
    if a.resume {
        for run in runs.iter() {
            run.checkpoint_to_resume()?;
        }
        for name in extra {
            let path = work.dir().checkpoint(name);
            if path.exists() {
                Checkpoint::read(&path)?;
            }
        }
        if !a.quiet {
            if let Some(m) = work.dir().marker()? {
                advise(&format!(
                    "resuming {} (its {} run is {:?})",
                    dir.root().display(),
                    m.command_name(),
                    m.state
                ));
            }
        }
    }
    lock.start(&work, command, a.resume, &settings)?;
    Ok(Taken { lock, work, settings })
}

/// `suspopt reproduce`.
pub fn reproduce(a: &ReproduceArgs) -> Result<()> {
    let config = study_config(&a.study)?;
    check_study_road(&config)?;
    let dir = StudyDir::new(&a.out);
    let pool = thread_pool(a.study.threads)?;
    let mut runs = paper::plan(&config, &dir, options(&a.study))?;
    let settings = settings_digest(RunKind::Reproduce, &config, &[], &[]);
    let mut planned: Vec<&mut StudyRun> = runs.iter_mut().collect();
    let taken = take_dir(
        &dir,
        &a.study,
        RunKind::Reproduce,
        &mut planned,
        &[paper::WEIGHTED_STUDY],
        settings,
    )?;
    let start = Instant::now();
    let work = taken.work.dir();
    let outcome = pool.install(|| paper::reproduce(&config, runs, work, options(&a.study)));
    finish(&taken, RunKind::Reproduce, outcome)?;
    if !a.study.quiet {
        note(&format!("wrote {} in {:.1} s", dir.root().display(), start.elapsed().as_secs_f64()))?;
    }
    Ok(())
}

/// Records how a run ended and gives its outcome: the error of a staged run that failed
/// says, on its one line, that the directory keeps its previous result.
fn finish<T>(taken: &Taken, command: RunKind, outcome: Result<T>) -> Result<T> {
    let recorded = taken.lock.finish(&taken.work, command, &taken.settings, &outcome);
    match outcome {
        Err(e) if taken.work.is_staged() => Err(Error::Kept(Box::new(e))),
        Err(e) => Err(e),
        Ok(v) => recorded.map(|()| v),
    }
}

/// `suspopt optimize`.
pub fn optimize(a: &OptimizeArgs) -> Result<()> {
    let mut config = with_road(study_config(&a.study)?, &a.road)?;
    if let Some(v) = &a.variables {
        let v = crate::cli::inputs::variable_list(v)?;
        config = crate::request::Overrides { variables: Some(v), ..Default::default() }
            .apply(config)
            .map_err(|e| Error::input(format!("--variables: {e}")))?;
    }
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
    let settings =
        settings_digest(RunKind::Optimize, &config, &problem.objectives(), &problem.constraints());
    let dir = StudyDir::new(&a.out);
    let pool = thread_pool(a.study.threads)?;
    let mut run = optimize::plan(&config, problem, &dir, options(&a.study))?;
    let taken = take_dir(&dir, &a.study, RunKind::Optimize, &mut [&mut run], &[], settings)?;
    let work = taken.work.dir();
    let outcome = pool.install(|| optimize::optimize(&config, run, work));
    let summary = finish(&taken, RunKind::Optimize, outcome)?;
    if !a.study.quiet {
        let size = summary.studies.first().map_or(0, |s| s.front_size);
        note(&format!("wrote {} ({size} designs on the front)", dir.root().display()))?;
    }
    Ok(())
}
