//! Who wrote a study directory and how far its run got, and the lock that keeps two runs
//! out of one directory.
//!
//! - `.suspopt-study` (the marker) says which command wrote the directory and its state:
//!   `running` from the start of a run, `complete` once its report is written, `failed`
//!   with the error when it stopped on one. A run killed midway leaves `running` behind;
//!   with no process holding the lock that reads as interrupted.
//! - `.suspopt-lock` is held (an exclusive `flock`) by the one process writing the
//!   directory; a second run or `report` into it is refused, not mixed in.
//! - A fresh run (without `--resume`) into a directory that holds a previous run writes
//!   into `.suspopt-next/` inside it ([`Workspace`]) and replaces the previous run's files
//!   only when it has succeeded: a run that fails leaves the previous result as it was, and
//!   a directory always holds one run.
//! - The marker records a digest of the run's settings: `--resume` continues only a run of
//!   the same settings.
//! - suspopt never writes through a symbolic link: a link where one of its files or
//!   subdirectories goes is refused before anything is written.

use std::fs::{File, OpenOptions, TryLockError};
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::output::{is_temporary, read_limited, write_atomic};
use crate::studydir::summary::RunKind;
use crate::studydir::StudyDir;

/// The marker file.
pub const MARKER: &str = ".suspopt-study";
/// The lock file.
pub const LOCK: &str = ".suspopt-lock";
/// The directory a fresh run writes into while a previous run's result is kept.
pub const STAGING: &str = ".suspopt-next";
/// The subdirectories a run writes.
pub const SUBDIRS: [&str; 5] = ["fronts", "history", "responses", "figures", "checkpoints"];
/// The files a run writes at the top of the directory.
const TOP_FILES: [&str; 4] = ["summary.json", "points.csv", "modes.csv", "report.html"];

/// How far a directory's run got.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RunState {
    /// Started and not finished: still running (the lock is held) or interrupted.
    Running,
    /// Finished: every file is written.
    Complete,
    /// Stopped on an error (recorded).
    Failed,
}

/// The content of the marker.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Marker {
    /// The program version that wrote it.
    pub suspopt: String,
    /// The command whose run this is (`None`: a directory of an older version).
    pub command: Option<RunKind>,
    /// How far it got.
    pub state: RunState,
    /// The error it stopped on, when failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// A digest of the run's settings (`None`: a directory of an older version).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub settings: Option<String>,
}

impl Marker {
    /// The command's name for messages.
    pub fn command_name(&self) -> &'static str {
        match self.command {
            Some(RunKind::Reproduce) => "reproduce",
            Some(RunKind::Optimize) => "optimize",
            None => "earlier",
        }
    }
}

fn command_name(kind: RunKind) -> &'static str {
    match kind {
        RunKind::Reproduce => "reproduce",
        RunKind::Optimize => "optimize",
    }
}

impl StudyDir {
    /// The marker, if suspopt wrote this directory. The one-line marker of earlier versions
    /// reads as a complete run of an unknown command.
    pub fn marker(&self) -> Result<Option<Marker>> {
        let path = self.root().join(MARKER);
        if !path.is_file() {
            return Ok(None);
        }
        let bytes = read_limited(&path, 64 << 10)?;
        if bytes.starts_with(b"written by suspopt") {
            return Ok(Some(Marker {
                suspopt: "0.1.0".into(),
                command: None,
                state: RunState::Complete,
                error: None,
                settings: None,
            }));
        }
        serde_json::from_slice(&bytes)
            .map(Some)
            .map_err(|e| Error::damaged(&path, format!("not a suspopt marker ({e})")))
    }

    /// Checks, reading only, that a run of `command` may write here: a directory (or
    /// nothing yet), no symbolic link where suspopt writes, ours or empty unless `force`,
    /// and for `resume` a run of the same command to continue.
    pub fn check_for_run(&self, command: RunKind, resume: bool, force: bool) -> Result<()> {
        let dir = self.root();
        if !dir.exists() {
            if resume {
                return Err(Error::input(format!(
                    "--resume: {} does not exist: there is no run to resume",
                    dir.display()
                )));
            }
            return Ok(());
        }
        if !dir.is_dir() {
            return Err(Error::input(format!(
                "--out {}: exists and is a file, not a directory: give a directory to write the study into",
                dir.display()
            )));
        }
        self.check_no_links()?;
        let marker = self.marker()?;
        let empty = std::fs::read_dir(dir).map_err(|e| Error::io("read", dir, e))?.next().is_none();
        match (&marker, resume) {
            (None, true) => Err(Error::input(format!(
                "--resume: {} holds no suspopt study to resume",
                dir.display()
            ))),
            (None, false) if !empty && !force => Err(Error::input(format!(
                "--out {}: the directory is not empty and was not written by suspopt; give --force to write into it anyway",
                dir.display()
            ))),
            (Some(m), true) if m.command.is_some_and(|c| c != command) => {
                Err(Error::input(format!(
                    "--resume: {} holds a `{}` run, not an `{}` one: resume it with suspopt {} --resume, or give another --out",
                    dir.display(),
                    m.command_name(),
                    command_name(command),
                    m.command_name()
                )))
            }
            _ => Ok(()),
        }
    }

    /// Refuses a symbolic link where suspopt writes (its files and subdirectories).
    fn check_no_links(&self) -> Result<()> {
        let names = SUBDIRS.iter().chain(&TOP_FILES).chain(&[MARKER, LOCK, STAGING]);
        for name in names {
            let p = self.root().join(name);
            if std::fs::symlink_metadata(&p).is_ok_and(|m| m.file_type().is_symlink()) {
                return Err(Error::input(format!(
                    "{}: is a symbolic link; suspopt never writes through links: remove it or give another --out",
                    p.display()
                )));
            }
        }
        Ok(())
    }

    /// Takes the directory's lock (creating the directory), or says that another run
    /// holds it.
    pub fn lock(&self) -> Result<DirLock> {
        let dir = self.root();
        std::fs::create_dir_all(dir).map_err(|e| Error::io("create", dir, e))?;
        self.check_no_links()?;
        let path = dir.join(LOCK);
        let file = OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&path)
            .map_err(|e| Error::io("open", &path, e))?;
        match file.try_lock() {
            Ok(()) => Ok(DirLock { _file: file, dir: self.clone() }),
            Err(TryLockError::WouldBlock) => Err(Error::input(format!(
                "{}: another suspopt run is writing this directory; wait for it to finish or give another --out",
                dir.display()
            ))),
            Err(TryLockError::Error(e)) => Err(Error::io("lock", &path, e)),
        }
    }

    /// Checks that the directory holds a finished run to read (for `report`), naming its
    /// state otherwise.
    pub fn check_complete(&self) -> Result<()> {
        let Some(m) = self.marker()? else { return Ok(()) };
        let dir = self.root().display();
        let cmd = m.command_name();
        match m.state {
            RunState::Complete => Ok(()),
            RunState::Running => Err(Error::input(format!(
                "{dir}: its `{cmd}` run did not finish (it was interrupted); continue it with suspopt {cmd} --resume --out {dir}"
            ))),
            RunState::Failed => Err(Error::input(format!(
                "{dir}: its `{cmd}` run failed ({}); run it again",
                m.error.as_deref().unwrap_or("no error recorded")
            ))),
        }
    }
}

/// The held lock of a directory being written; released when dropped.
#[derive(Debug)]
pub struct DirLock {
    _file: File,
    dir: StudyDir,
}

/// Where a run writes: the directory itself, or its staging directory `.suspopt-next/`
/// when a previous run's result must stay until the new run has succeeded.
#[derive(Debug, Clone)]
pub struct Workspace {
    dir: StudyDir,
    staged: bool,
}

impl Workspace {
    /// The study directory the run writes.
    pub fn dir(&self) -> &StudyDir {
        &self.dir
    }

    /// Whether it is the staging directory of a directory that holds a previous run.
    pub fn is_staged(&self) -> bool {
        self.staged
    }
}

impl DirLock {
    /// Where a run writes: a resumed run continues where it was (the staging directory if
    /// it holds an interrupted run, else the directory); a fresh run writes into the staging
    /// directory when the directory holds a previous run, else into the directory.
    pub fn workspace(&self, resume: bool) -> Result<Workspace> {
        let staging = StudyDir::new(self.dir.root().join(STAGING));
        let staged =
            if resume { staging.marker()?.is_some() } else { self.dir.marker()?.is_some() };
        Ok(Workspace { dir: if staged { staging } else { self.dir.clone() }, staged })
    }

    /// Starts a run of `command` with the `settings` digest in `ws`: a resumed run must
    /// have the settings of the run it continues; a fresh staged run starts from an empty
    /// staging directory; either way the temporaries of an interrupted write go, and the
    /// marker says `running`.
    pub fn start(
        &self,
        ws: &Workspace,
        command: RunKind,
        resume: bool,
        settings: &str,
    ) -> Result<()> {
        let root = ws.dir.root();
        if resume {
            let recorded = ws.dir.marker()?.and_then(|m| m.settings);
            if recorded.is_some_and(|r| r != settings) {
                return Err(Error::input(format!(
                    "--resume: {} was made with other settings (command, vehicle, bounds, road, scenarios, objectives, constraints, seed, population, scheme or algorithm); run without --resume to start a new study there",
                    self.dir.root().display()
                )));
            }
        } else if ws.staged {
            if root.exists() {
                std::fs::remove_dir_all(root).map_err(|e| Error::io("remove", root, e))?;
            }
            std::fs::create_dir(root).map_err(|e| Error::io("create", root, e))?;
        }
        remove_stale_temporaries(root)?;
        mark(&ws.dir, command, RunState::Running, None, settings)
    }

    /// Records how the run in `ws` ended. A staged run that succeeded replaces the previous
    /// run's files; one that failed is removed, leaving the directory as it was (the error
    /// is the caller's to report).
    pub fn finish<T>(
        &self,
        ws: &Workspace,
        command: RunKind,
        settings: &str,
        outcome: &Result<T>,
    ) -> Result<()> {
        match outcome {
            // A staged run that failed goes: the directory keeps the previous run as it was.
            Err(_) if ws.staged => std::fs::remove_dir_all(ws.dir.root())
                .map_err(|e| Error::io("remove", ws.dir.root(), e)),
            Err(e) => mark(&ws.dir, command, RunState::Failed, Some(e.to_string()), settings),
            Ok(_) if !ws.staged => mark(&ws.dir, command, RunState::Complete, None, settings),
            Ok(_) => {
                // Complete where it was written first: if the move below is interrupted,
                // `--resume` finishes it from there.
                mark(&ws.dir, command, RunState::Complete, None, settings)?;
                mark(&self.dir, command, RunState::Running, None, settings)?;
                let root = self.dir.root();
                remove_previous_run(root)?;
                move_run(ws.dir.root(), root)?;
                mark(&self.dir, command, RunState::Complete, None, settings)?;
                std::fs::remove_dir_all(ws.dir.root())
                    .map_err(|e| Error::io("remove", ws.dir.root(), e))
            }
        }
    }
}

fn mark(
    dir: &StudyDir,
    command: RunKind,
    state: RunState,
    error: Option<String>,
    settings: &str,
) -> Result<()> {
    let m = Marker {
        suspopt: env!("CARGO_PKG_VERSION").into(),
        command: Some(command),
        state,
        error,
        settings: Some(settings.to_string()),
    };
    let text =
        serde_json::to_string_pretty(&m).map_err(|e| Error::Failed(format!("marker: {e}")))?;
    write_atomic(&dir.root().join(MARKER), (text + "\n").as_bytes())
}

/// Moves the files a run wrote in `from` (its staging directory) into `to`.
fn move_run(from: &Path, to: &Path) -> Result<()> {
    let rename = |a: &Path, b: &Path| std::fs::rename(a, b).map_err(|e| Error::io("move", a, e));
    for e in std::fs::read_dir(from).map_err(|e| Error::io("read", from, e))? {
        let p = e.map_err(|e| Error::io("read", from, e))?.path();
        let name = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        if name == MARKER || name == LOCK || p.is_symlink() {
            continue;
        }
        if p.is_dir() {
            let sub = to.join(&name);
            std::fs::create_dir_all(&sub).map_err(|e| Error::io("create", &sub, e))?;
            for f in std::fs::read_dir(&p).map_err(|e| Error::io("read", &p, e))? {
                let f = f.map_err(|e| Error::io("read", &p, e))?.path();
                if f.is_file() && !f.is_symlink() {
                    rename(&f, &sub.join(f.file_name().expect("a file name")))?;
                }
            }
        } else if p.is_file() {
            rename(&p, &to.join(&name))?;
        }
    }
    Ok(())
}

/// Removes the files a run writes (and nothing else) from a directory of ours.
fn remove_previous_run(root: &Path) -> Result<()> {
    let remove = |p: &Path| std::fs::remove_file(p).map_err(|e| Error::io("remove", p, e));
    for name in TOP_FILES {
        let p = root.join(name);
        if p.is_file() {
            remove(&p)?;
        }
    }
    for e in std::fs::read_dir(root).map_err(|e| Error::io("read", root, e))? {
        let p = e.map_err(|e| Error::io("read", root, e))?.path();
        let name = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        if name.starts_with("table") && name.ends_with(".md") && p.is_file() {
            remove(&p)?;
        }
    }
    for sub in SUBDIRS {
        let d = root.join(sub);
        if !d.is_dir() {
            continue;
        }
        for e in std::fs::read_dir(&d).map_err(|e| Error::io("read", &d, e))? {
            let p = e.map_err(|e| Error::io("read", &d, e))?.path();
            let ours = matches!(
                p.extension().and_then(|x| x.to_str()),
                Some("csv" | "svg" | "json" | "png")
            );
            if ours && p.is_file() && !p.is_symlink() {
                remove(&p)?;
            }
        }
        // Left in place if the user keeps something of their own there.
        let _ = std::fs::remove_dir(&d);
    }
    Ok(())
}

/// Removes the temporary files an interrupted run may have left from a directory of ours
/// and its subdirectories.
fn remove_stale_temporaries(dir: &Path) -> Result<()> {
    for e in std::fs::read_dir(dir).map_err(|e| Error::io("read", dir, e))? {
        let p = e.map_err(|e| Error::io("read", dir, e))?.path();
        let name = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        if p.is_dir() && !p.is_symlink() {
            remove_stale_temporaries(&p)?;
        } else if is_temporary(&name) {
            std::fs::remove_file(&p).map_err(|e| Error::io("remove", &p, e))?;
        }
    }
    Ok(())
}
