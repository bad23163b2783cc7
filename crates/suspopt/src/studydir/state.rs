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

use std::fs::{File, OpenOptions, TryLockError};
use std::os::unix::fs::OpenOptionsExt;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::output::{file_kind, is_temporary, read_limited, write_atomic};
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
    /// Files that were in the directory when a run continued in it and that its run had
    /// not written (the user's): never counted among the run's files.
    foreign: Vec<String>,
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

    /// The files the run wrote: those in the directory but the user's.
    fn own_files(&self) -> Result<Vec<String>> {
        let mut files = run_files(self.dir.root())?;
        files.retain(|f| !self.foreign.contains(f));
        Ok(files)
    }
}

impl DirLock {
    /// Where a run writes: a resumed run continues where it was (the staging directory if
    /// it holds an interrupted run, else the directory); a fresh run writes into the staging
    /// directory when the directory holds anything (a previous run, or files of the user's
    /// with `--force`), else into the directory.
    pub fn workspace(&self, resume: bool) -> Result<Workspace> {
        let root = self.dir.root();
        let staging = StudyDir::new(root.join(STAGING));
        let staged = if resume {
            staging.marker()?.is_some()
        } else {
            let mut entries = std::fs::read_dir(root).map_err(|e| Error::io("read", root, e))?;
            self.dir.marker()?.is_some() || entries.any(|e| e.is_ok_and(|e| e.file_name() != LOCK))
        };
        if staged {
            return Ok(Workspace { dir: staging, staged, foreign: Vec::new() });
        }
        let foreign = match self.dir.marker()?.and_then(|m| m.files) {
            Some(ours) => run_files(root)?.into_iter().filter(|f| !ours.contains(f)).collect(),
            None => Vec::new(),
        };
        Ok(Workspace { dir: self.dir.clone(), staged, foreign })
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
            remove_any(root)?;
            std::fs::create_dir(root).map_err(|e| Error::io("create", root, e))?;
        }
        remove_stale_temporaries(root)?;
        mark(&ws.dir, command, RunState::Running, None, settings, None)
    }

    /// Records how the run in `ws` ended, with the files it wrote. A staged run that
    /// succeeded replaces the previous run's files ([`DirLock::promote`]); one that failed
    /// is removed, leaving the directory as it was (the error is the caller's to report).
    pub fn finish<T>(
        &self,
        ws: &Workspace,
        command: RunKind,
        settings: &str,
        outcome: &Result<T>,
    ) -> Result<()> {
        let root = ws.dir.root();
        match outcome {
            // A staged run that failed goes: the directory keeps the previous run as it was.
            Err(_) if ws.staged => {
                std::fs::remove_dir_all(root).map_err(|e| Error::io("remove", root, e))
            }
            Err(e) => {
                let files = ws.own_files().ok();
                mark(&ws.dir, command, RunState::Failed, Some(e.to_string()), settings, files)
            }
            Ok(_) if !ws.staged => {
                mark(&ws.dir, command, RunState::Complete, None, settings, Some(ws.own_files()?))
            }
            Ok(_) => {
                let files = ws.own_files()?;
                // Complete where it was written first: if the replacement below is
                // interrupted, `--resume` finishes it from there.
                mark(&ws.dir, command, RunState::Complete, None, settings, Some(files.clone()))?;
                self.promote(ws, command, settings, &files)
            }
        }
    }

    /// Replaces the previous run's files in the directory by the `new` files of the staged
    /// run in `ws`, and removes the staging directory. Nothing is moved before every file
    /// to replace is known to be a regular file; the previous files are moved aside into
    /// [`PREVIOUS`] and the new ones in, and if a move or the marker fails every move is
    /// undone and the earlier marker put back: the error then says that the directory
    /// keeps its previous result ([`Error::Kept`]).
    fn promote(
        &self,
        ws: &Workspace,
        command: RunKind,
        settings: &str,
        new: &[String],
    ) -> Result<()> {
        let root = self.dir.root();
        let staging = ws.dir.root();
        let aside = root.join(PREVIOUS);
        let marker_path = root.join(MARKER);
        let kept = |e: Error| {
            let _ = std::fs::remove_dir_all(staging);
            Error::Kept(Box::new(e))
        };
        let earlier_marker = match file_kind(&marker_path) {
            Some(_) => Some(read_limited(&marker_path, 64 << 10).map_err(kept)?),
            None => None,
        };
        let earlier =
            previous_files(root, self.dir.marker().map_err(kept)?.as_ref()).map_err(kept)?;
        let mut replaced: Vec<String> = earlier.iter().chain(new).cloned().collect();
        replaced.sort();
        replaced.dedup();
        check_destinations(root, replaced.iter().map(String::as_str)).map_err(kept)?;
        // A leftover of a replacement that was killed: the run it held was being replaced.
        remove_any(&aside).map_err(kept)?;
        let mut moves = Moves::default();
        let result = (|| {
            std::fs::create_dir(&aside).map_err(|e| Error::io("create", &aside, e))?;
            let marked = Some(replaced.clone());
            mark(&self.dir, command, RunState::Running, None, settings, marked)?;
            for rel in &replaced {
                let p = root.join(rel);
                if file_kind(&p).is_some() {
                    moves.rename(&p, &aside.join(rel))?;
                }
            }
            for rel in new {
                moves.rename(&staging.join(rel), &root.join(rel))?;
            }
            mark(&self.dir, command, RunState::Complete, None, settings, Some(new.to_vec()))
        })();
        if let Err(e) = result {
            let undone = moves.undo();
            let restored = match &earlier_marker {
                Some(bytes) => write_atomic(&marker_path, bytes),
                None => std::fs::remove_file(&marker_path)
                    .or_else(
                        |e| if e.kind() == std::io::ErrorKind::NotFound { Ok(()) } else { Err(e) },
                    )
                    .map_err(|e| Error::io("remove", &marker_path, e)),
            };
            return match undone.and(restored) {
                Ok(()) => {
                    let _ = std::fs::remove_dir_all(&aside);
                    Err(kept(e))
                }
                // The earlier files could not all be put back: what is left of them stays
                // in `.suspopt-prev/`, and the marker says what happened.
                Err(u) => {
                    let message = format!(
                        "{e}; then putting the previous result back failed ({u}): its files are in {}",
                        aside.display()
                    );
                    let _ = mark(
                        &self.dir,
                        command,
                        RunState::Failed,
                        Some(message.clone()),
                        settings,
                        None,
                    );
                    Err(Error::Failed(message))
                }
            };
        }
        std::fs::remove_dir_all(&aside).map_err(|e| Error::io("remove", &aside, e))?;
        std::fs::remove_dir_all(staging).map_err(|e| Error::io("remove", staging, e))?;
        for sub in SUBDIRS {
            if !new.iter().any(|f| f.split_once('/').is_some_and(|(d, _)| d == sub)) {
                // Left in place if the user keeps something of their own there.
                let _ = std::fs::remove_dir(root.join(sub));
            }
        }
        Ok(())
    }
}

fn mark(
    dir: &StudyDir,
    command: RunKind,
    state: RunState,
    error: Option<String>,
    settings: &str,
    files: Option<Vec<String>>,
) -> Result<()> {
    let m = Marker {
        suspopt: env!("CARGO_PKG_VERSION").into(),
        command: Some(command),
        state,
        error,
        settings: Some(settings.to_string()),
        files,
    };
    let text =
        serde_json::to_string_pretty(&m).map_err(|e| Error::Failed(format!("marker: {e}")))?;
    write_atomic(&dir.root().join(MARKER), (text + "\n").as_bytes())
}

/// Renames done so far, and the directories made for them, to undo in reverse order.
#[derive(Default)]
struct Moves {
    done: Vec<(PathBuf, PathBuf)>,
    made: Vec<PathBuf>,
}

impl Moves {
    fn rename(&mut self, from: &Path, to: &Path) -> Result<()> {
        if let Some(parent) = to.parent().filter(|p| !p.exists()) {
            std::fs::create_dir_all(parent).map_err(|e| Error::io("create", parent, e))?;
            self.made.push(parent.to_path_buf());
        }
        std::fs::rename(from, to).map_err(|e| Error::io("move", from, e))?;
        self.done.push((from.to_path_buf(), to.to_path_buf()));
        Ok(())
    }

    /// Moves everything back (each move is tried; the first failure is given).
    fn undo(self) -> Result<()> {
        let mut first = None;
        for (from, to) in self.done.into_iter().rev() {
            if let Err(e) = std::fs::rename(&to, &from) {
                first.get_or_insert(Error::io("move back", &to, e));
            }
        }
        for dir in self.made.into_iter().rev() {
            let _ = std::fs::remove_dir(dir);
        }
        first.map_or(Ok(()), Err)
    }
}

/// Whether `rel` names a file a run may have written: `name` at the top (not a
/// subdirectory's name) or `subdir/name`, a name of `A–Z a–z 0–9 _ . -` not starting with
/// `.` (so never a temporary, the marker, `..` or a path elsewhere).
fn is_run_file(rel: &str) -> bool {
    let plain = |n: &str| {
        !n.is_empty()
            && !n.starts_with('.')
            && n.chars().all(|c| c.is_ascii_alphanumeric() || "_.-".contains(c))
    };
    match rel.split_once('/') {
        None => plain(rel) && !SUBDIRS.contains(&rel),
        Some((sub, name)) => SUBDIRS.contains(&sub) && plain(name),
    }
}

/// The files of a run in `dir` (a directory it wrote from empty), relative and sorted:
/// the regular files at its top and in its subdirectories, but for the marker, the lock
/// and temporaries.
fn run_files(dir: &Path) -> Result<Vec<String>> {
    let mut out = Vec::new();
    let mut list = |d: &Path, prefix: &str| -> Result<()> {
        for e in std::fs::read_dir(d).map_err(|e| Error::io("read", d, e))? {
            let e = e.map_err(|e| Error::io("read", d, e))?;
            let rel = format!("{prefix}{}", e.file_name().to_string_lossy());
            if e.file_type().is_ok_and(|t| t.is_file()) && is_run_file(&rel) {
                out.push(rel);
            }
        }
        Ok(())
    };
    list(dir, "")?;
    for sub in SUBDIRS {
        let d = dir.join(sub);
        if file_kind(&d) == Some("a directory") {
            list(&d, &format!("{sub}/"))?;
        }
    }
    out.sort();
    Ok(out)
}

/// The files of the previous run in `root`, from its marker: the list a finished or failed
/// run recorded (checked to name only places a run writes), else (an interrupted run, an
/// older version) the regular files at the names and places a run writes: the top files,
/// `table*.md`, and `.csv`, `.svg`, `.json` and `.png` files in the subdirectories.
fn previous_files(root: &Path, marker: Option<&Marker>) -> Result<Vec<String>> {
    let Some(m) = marker else { return Ok(Vec::new()) };
    if let Some(files) = &m.files {
        if let Some(bad) = files.iter().find(|f| !is_run_file(f)) {
            return Err(Error::damaged(
                &root.join(MARKER),
                format!(
                    "files: {:?} is not a file a run writes (subdir/name or name)",
                    crate::output::excerpt(bad)
                ),
            ));
        }
        return Ok(files.clone());
    }
    Ok(run_files(root)?
        .into_iter()
        .filter(|rel| match rel.split_once('/') {
            None => {
                TOP_FILES.contains(&rel.as_str())
                    || (rel.starts_with("table") && rel.ends_with(".md"))
            }
            Some((_, name)) => [".csv", ".svg", ".json", ".png"].iter().any(|x| name.ends_with(x)),
        })
        .collect())
}

/// Refuses, before anything is written, a subdirectory of a run that is not a directory,
/// or a file to replace (`files`, relative to `root`) that is not a regular file.
fn check_destinations<'a>(root: &Path, files: impl IntoIterator<Item = &'a str>) -> Result<()> {
    for sub in SUBDIRS {
        let p = root.join(sub);
        if let Some(kind) = file_kind(&p).filter(|k| *k != "a directory") {
            return Err(Error::input(format!(
                "{}: is {kind} where suspopt keeps its {sub}/ directory; remove it or give another --out",
                p.display()
            )));
        }
    }
    for rel in files {
        let p = root.join(rel);
        if let Some(kind) = file_kind(&p).filter(|k| *k != "a regular file") {
            return Err(Error::input(format!(
                "{}: is {kind} where suspopt writes a file; remove it or give another --out",
                p.display()
            )));
        }
    }
    Ok(())
}

/// Removes whatever is at `path` (a directory with its content), if anything.
fn remove_any(path: &Path) -> Result<()> {
    match file_kind(path) {
        None => Ok(()),
        Some("a directory") => std::fs::remove_dir_all(path),
        Some(_) => std::fs::remove_file(path),
    }
    .map_err(|e| Error::io("remove", path, e))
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A replacement whose move fails midway (a staged file has gone) undoes every move and
    /// puts the earlier marker back: the directory is as it was, with nothing left aside.
    #[test]
    fn a_move_that_fails_puts_the_earlier_result_back() {
        let t = tempfile::tempdir().unwrap();
        let root = t.path().join("o");
        let dir = StudyDir::new(&root);
        let lock = dir.lock().unwrap();
        std::fs::create_dir_all(root.join("fronts")).unwrap();
        std::fs::write(root.join("summary.json"), "old summary").unwrap();
        std::fs::write(root.join("fronts/A-B.csv"), "old front").unwrap();
        let old = vec!["fronts/A-B.csv".to_string(), "summary.json".to_string()];
        mark(&dir, RunKind::Optimize, RunState::Complete, None, "s0", Some(old)).unwrap();
        let marker = std::fs::read(root.join(MARKER)).unwrap();
        let ws = lock.workspace(false).unwrap();
        assert!(ws.is_staged());
        lock.start(&ws, RunKind::Optimize, false, "s1").unwrap();
        std::fs::write(ws.dir().root().join("summary.json"), "new summary").unwrap();
        // Listed but not there: its move fails after the others were done.
        let new = vec!["summary.json".to_string(), "zz.csv".to_string()];
        let err = lock.promote(&ws, RunKind::Optimize, "s1", &new).unwrap_err();
        assert!(matches!(err, Error::Kept(_)), "{err}");
        assert!(err.to_string().ends_with("; the directory keeps its previous result"), "{err}");
        assert_eq!(std::fs::read_to_string(root.join("summary.json")).unwrap(), "old summary");
        assert_eq!(std::fs::read_to_string(root.join("fronts/A-B.csv")).unwrap(), "old front");
        assert_eq!(std::fs::read(root.join(MARKER)).unwrap(), marker);
        assert!(!root.join(STAGING).exists() && !root.join(PREVIOUS).exists());
    }

    #[test]
    fn run_file_names_stay_in_the_directory() {
        for ok in ["summary.json", "fronts/SA-TF.csv", "figures/front-SA_max-TF.svg"] {
            assert!(is_run_file(ok), "{ok}");
        }
        for bad in ["../x", "fronts/../../x", "/etc/passwd", ".suspopt-study", "fronts", "a/b.csv"]
        {
            assert!(!is_run_file(bad), "{bad}");
        }
    }
}
