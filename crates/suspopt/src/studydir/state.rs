//! Who wrote a study directory and how far its run got, and the lock that keeps two runs
//! out of one directory.
//!
//! - `.suspopt-study` (the marker) says which command wrote the directory and its state:
//!   `running` from the start of a run, `complete` once its report is written, `failed`
//!   with the error when it stopped on one. A run killed midway leaves `running` behind;
//!   with no process holding the lock that reads as interrupted.
//! - `.suspopt-lock` is held (an exclusive `flock`) by the one process writing the
//!   directory; a second run or `report` into it is refused, not mixed in.
//! - A fresh run (without `--resume`) into a directory that is not empty writes into
//!   `.suspopt-next/` inside it ([`Workspace`]) and replaces the previous run's files only
//!   when it has succeeded: a run that fails leaves the previous result as it was, and a
//!   directory always holds one run.
//! - The replacement ([`DirLock::finish`]) first checks that every file it replaces or
//!   removes is a regular file (and every subdirectory a directory), then moves the
//!   previous run's files aside into `.suspopt-prev/`, moves the new ones in and writes the
//!   marker; if a move fails, every move is undone and the earlier marker put back.
//! - The marker of a finished or failed run lists the files the run wrote: a later run
//!   removes those and nothing else, so a file of the user's in the directory stays (a
//!   marker without the list, of an older version or an interrupted run, counts the
//!   files a run writes by their names and places).
//! - The marker records a digest of the run's settings: `--resume` continues only a run of
//!   the same settings.
//! - suspopt never writes through a symbolic link: the directory itself, or a link where
//!   one of its files or subdirectories goes, is refused before anything is written; a
//!   lock, marker or file in the way that is not a regular file (a FIFO, a device) is
//!   refused too, without opening it.

use std::fs::{OpenOptions, TryLockError};
use std::os::unix::fs::OpenOptionsExt;
use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::output::{file_kind, read_limited};
use crate::studydir::summary::RunKind;
use crate::studydir::StudyDir;

/// The marker file.
pub const MARKER: &str = ".suspopt-study";
/// The lock file.
pub const LOCK: &str = ".suspopt-lock";
/// The directory a fresh run writes into while a previous run's result is kept.
pub const STAGING: &str = ".suspopt-next";
/// The directory the previous run's files are moved into while the new run's replace them.
pub const PREVIOUS: &str = ".suspopt-prev";
/// The subdirectories a run writes.
pub const SUBDIRS: [&str; 5] = ["fronts", "history", "responses", "figures", "checkpoints"];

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
    /// The files the run wrote, relative to the directory (`subdir/name` or `name`), when
    /// it finished or failed (`None`: a run going on or interrupted, or an older version).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub files: Option<Vec<String>>,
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
        match file_kind(&path) {
            None => return Ok(None),
            Some("a regular file") => {}
            Some(kind) => {
                return Err(Error::input(format!(
                    "{}: is {kind}, not the regular file suspopt writes; remove it or give another --out",
                    path.display()
                )))
            }
        }
        let bytes = read_limited(&path, 64 << 10)?;
        if bytes.starts_with(b"written by suspopt") {
            return Ok(Some(Marker {
                suspopt: "0.1.0".into(),
                command: None,
                state: RunState::Complete,
                error: None,
                settings: None,
                files: None,
            }));
        }
        serde_json::from_slice(&bytes)
            .map(Some)
            .map_err(|e| Error::damaged(&path, format!("not a suspopt marker ({e})")))
    }

    /// Checks, reading only, that a run of `command` may write here: a directory (or
    /// nothing yet) that is not a symbolic link, no link where suspopt writes, ours or
    /// empty unless `force`, for `resume` a run of the same command to continue, and for a
    /// fresh run nothing but regular files where it will replace files
    /// (`check_destinations`).
    pub fn check_for_run(&self, command: RunKind, resume: bool, force: bool) -> Result<()> {
        let dir = self.root();
        self.check_not_a_link("--out ")?;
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
        let marker = match self.marker()? {
            // A run staged in a directory that was not ours has its marker there alone.
            None if resume => StudyDir::new(dir.join(STAGING)).marker()?,
            m => m,
        };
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
            // Whatever a fresh run will replace must be replaceable.
            (m, false) => {
                let earlier = previous_files(dir, m.as_ref())?;
                let files = TOP_FILES.iter().copied().chain(earlier.iter().map(String::as_str));
                check_destinations(dir, files)
            }
            _ => Ok(()),
        }
    }

    /// Refuses a directory that is itself a symbolic link (`flag` names where it came
    /// from, e.g. `"--out "`): suspopt never writes through a link.
    pub fn check_not_a_link(&self, flag: &str) -> Result<()> {
        // Without a trailing `/`, which would resolve the link.
        let path: PathBuf = self.root().components().collect();
        if file_kind(&path) == Some("a symbolic link") {
            return Err(Error::input(format!(
                "{flag}{}: is a symbolic link; suspopt never writes through links: give the directory it points to, or another directory",
                self.root().display()
            )));
        }
        Ok(())
    }

    /// Refuses a symbolic link where suspopt writes (its files and subdirectories).
    fn check_no_links(&self) -> Result<()> {
        let names = SUBDIRS.iter().chain(&TOP_FILES).chain(&[MARKER, LOCK, STAGING, PREVIOUS]);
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
        let not_regular = |kind: &str| {
            Error::input(format!(
                "{}: is {kind}, not the regular file suspopt locks; remove it and run again",
                path.display()
            ))
        };
        match file_kind(&path) {
            None | Some("a regular file") => {}
            Some(kind) => return Err(not_regular(kind)),
        }
        // Never blocks (a FIFO swapped in since the look above) nor follows a link.
        let file = OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .custom_flags(libc::O_NONBLOCK | libc::O_NOFOLLOW)
            .open(&path)
            .map_err(|e| Error::io("open", &path, e))?;
        if !file.metadata().map_err(|e| Error::io("open", &path, e))?.is_file() {
            return Err(not_regular("not a regular file"));
        }
        match file.try_lock() {
            Ok(()) => Ok(DirLock::held(file, self.clone())),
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

pub use crate::studydir::lock::{DirLock, Workspace};
use crate::studydir::runfiles::{check_destinations, previous_files, TOP_FILES};
