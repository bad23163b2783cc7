//! Which files of a study directory are a run's: those its marker lists, or (for a
//! directory without a list) the files a run writes by their names and places; checked
//! before they are replaced or removed.

use std::path::Path;

use crate::error::{Error, Result};
use crate::output::{file_kind, is_temporary};
use crate::studydir::state::{Marker, MARKER, SUBDIRS};

/// The files a run writes at the top of the directory.
pub(super) const TOP_FILES: [&str; 4] = ["summary.json", "points.csv", "modes.csv", "report.html"];

/// Whether `rel` names a file a run may have written: `name` at the top (not a
/// subdirectory's name) or `subdir/name`, a name of `A–Z a–z 0–9 _ . -` not starting with
/// `.` (so never a temporary, the marker, `..` or a path elsewhere).
pub(super) fn is_run_file(rel: &str) -> bool {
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
pub(super) fn run_files(dir: &Path) -> Result<Vec<String>> {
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
pub(super) fn previous_files(root: &Path, marker: Option<&Marker>) -> Result<Vec<String>> {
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
pub(super) fn check_destinations<'a>(
    root: &Path,
    files: impl IntoIterator<Item = &'a str>,
) -> Result<()> {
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
pub(super) fn remove_any(path: &Path) -> Result<()> {
    match file_kind(path) {
        None => Ok(()),
        Some("a directory") => std::fs::remove_dir_all(path),
        Some(_) => std::fs::remove_file(path),
    }
    .map_err(|e| Error::io("remove", path, e))
}

/// Removes the temporary files an interrupted run may have left from a directory of ours
/// and its subdirectories.
pub(super) fn remove_stale_temporaries(dir: &Path) -> Result<()> {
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
