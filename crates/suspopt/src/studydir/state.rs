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

pub(super) fn command_name(kind: RunKind) -> &'static str {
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
