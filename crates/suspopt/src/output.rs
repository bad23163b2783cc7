//! Writing results: atomic files, aligned text tables, number formats, HTML escaping.

use std::io::Write;
use std::path::Path;

use crate::error::{Error, Result};

/// Writes `contents` to `path` atomically: a temporary file in the same directory, then a
/// rename, so a reader (or a crash) never sees a partial file. An existing `path` must be
/// a regular file ([`check_replaceable`]): a rename would put a file where a device, FIFO,
/// directory or symbolic link was.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<()> {
    check_replaceable(path, "")?;
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io("create", dir, e))?;
    let name = path
        .file_name()
        .ok_or_else(|| Error::input(format!("{}: not a file name", path.display())))?
        .to_string_lossy();
    let tmp = dir.join(format!(".{name}.tmp{}", std::process::id()));
    // A leftover of this name is ours (this process id); `create_new` never opens what is
    // there (a FIFO would block).
    let _ = std::fs::remove_file(&tmp);
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::OpenOptions::new().write(true).create_new(true).open(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(|e| Error::io("write", path, e))
}

/// What is at `path` for a message (`a directory`, `a FIFO`, …), not following a symbolic
/// link; `None` when nothing is there.
pub fn file_kind(path: &Path) -> Option<&'static str> {
    use std::os::unix::fs::FileTypeExt;
    let t = std::fs::symlink_metadata(path).ok()?.file_type();
    Some(if t.is_file() {
        "a regular file"
    } else if t.is_dir() {
        "a directory"
    } else if t.is_symlink() {
        "a symbolic link"
    } else if t.is_fifo() {
        "a FIFO"
    } else if t.is_socket() {
        "a socket"
    } else if t.is_char_device() {
        "a character device"
    } else if t.is_block_device() {
        "a block device"
    } else {
        "not a regular file"
    })
}

/// Refuses (bad input) an existing `path` that suspopt may not replace by a file: a
/// symbolic link (never written through), or anything but a regular file. `flag` names
/// where the path came from (`"--out"`), or is empty for a file of a study directory.
pub fn check_replaceable(path: &Path, flag: &str) -> Result<()> {
    let shown = if flag.is_empty() {
        path.display().to_string()
    } else {
        format!("{flag} {}", path.display())
    };
    match file_kind(path) {
        None | Some("a regular file") => Ok(()),
        Some("a symbolic link") => Err(Error::input(format!(
            "{shown}: is a symbolic link; suspopt never writes through links: give the file itself or another path"
        ))),
        Some(kind) => Err(Error::input(format!(
            "{shown}: is {kind}, not a regular file; suspopt writes only regular files and never replaces anything else: give another path"
        ))),
    }
}

/// Opens a file to read it, without blocking on a FIFO or device (`O_NONBLOCK`), and
/// refuses one that is not a regular file once open (it may have been swapped since it was
/// looked at).
pub fn open_regular(path: &Path) -> Result<std::fs::File> {
    use std::os::unix::fs::OpenOptionsExt;
    let f = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
        .map_err(|e| Error::io("read", path, e))?;
    let meta = f.metadata().map_err(|e| Error::io("read", path, e))?;
    if !meta.is_file() {
        return Err(Error::input(format!("{}: not a regular file", path.display())));
    }
    Ok(f)
}

/// Writes one line to stderr (what was written): a stderr that cannot be written
/// (`2>/dev/full`) is an error, never a panic.
pub fn note(line: &str) -> Result<()> {
    let mut err = std::io::stderr().lock();
    writeln!(err, "{}", printable(line))
        .and_then(|()| err.flush())
        .map_err(|e| Error::io("write", Path::new("stderr"), e))
}

/// Writes an advisory line to stderr (a study's progress, what a run resumes): one that
/// cannot be written is dropped, so a full or closed stderr never stops a run.
pub fn advise(line: &str) {
    let _ = note(line);
}

/// Reads a whole regular file of at most `max` bytes. A missing file, a directory or device
/// (`/dev/zero`), or a file over the limit is bad input naming the path and the limit.
pub fn read_limited(path: &Path, max: u64) -> Result<Vec<u8>> {
    let meta = std::fs::metadata(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => Error::input(format!("{}: no such file", path.display())),
        _ => Error::io("read", path, e),
    })?;
    if !meta.is_file() {
        return Err(Error::input(format!("{}: not a regular file", path.display())));
    }
    if meta.len() > max {
        return Err(Error::input(format!(
            "{}: {} bytes, over the limit of {max} bytes for this kind of file",
            path.display(),
            meta.len()
        )));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    let f = open_regular(path)?;
    std::io::Read::read_to_end(&mut std::io::Read::take(f, max + 1), &mut bytes)
        .map_err(|e| Error::io("read", path, e))?;
    if bytes.len() as u64 > max {
        return Err(Error::input(format!(
            "{}: grew over the limit of {max} bytes while it was read",
            path.display()
        )));
    }
    Ok(bytes)
}

/// Whether a file name is a temporary file left by an interrupted [`write_atomic`].
pub fn is_temporary(name: &str) -> bool {
    name.starts_with('.')
        && name
            .rsplit_once(".tmp")
            .is_some_and(|(_, pid)| !pid.is_empty() && pid.chars().all(|c| c.is_ascii_digit()))
}

/// A plain-text table: the first column left-aligned, the others right-aligned.
pub fn text_table(header: &[String], rows: &[Vec<String>]) -> String {
    let widths = text_table_widths(header, rows.iter().cloned());
    let mut out = text_table_line(header, &widths);
    for r in rows {
        out.push_str(&text_table_line(r, &widths));
    }
    out
}

/// The width of each column of a [`text_table`]: its widest cell, the header's included
/// (the rows are looked at one by one, so a table of a million rows need not be held).
pub fn text_table_widths(header: &[String], rows: impl Iterator<Item = Vec<String>>) -> Vec<usize> {
    let mut width: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
    for r in rows {
        for (w, cell) in width.iter_mut().zip(&r) {
            *w = (*w).max(cell.chars().count());
        }
    }
    width
}

/// One line of a [`text_table`] with the given column widths, ending in a newline.
pub fn text_table_line(cells: &[String], width: &[usize]) -> String {
    let mut s = String::new();
    for (c, cell) in cells.iter().enumerate() {
        let pad = " ".repeat(width[c].saturating_sub(cell.chars().count()));
        if c == 0 {
            s.push_str(cell);
            s.push_str(&pad);
        } else {
            s.push_str("  ");
            s.push_str(&pad);
            s.push_str(cell);
        }
    }
    let mut line = s.trim_end().to_string();
    line.push('\n');
    line
}

/// A number with `sig` significant digits, without exponent for the ranges we print.
pub fn sig(v: f64, sig: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let mag = v.abs().log10().floor() as i32;
    if !(-6..=15).contains(&mag) {
        return format!("{v:.*e}", sig.saturating_sub(1));
    }
    let decimals = (sig as i32 - 1 - mag).max(0) as usize;
    format!("{v:.decimals$}")
}

/// A number in full precision that reads back to the same bits (`{:?}`).
pub fn exact(v: f64) -> String {
    format!("{v:?}")
}

/// A number for a message: plain where it reads well, `1e300`-style where it is extreme.
pub use ride::error::{excerpt, shown};

/// An error message as the one line it is printed on: control characters escaped (a path or
/// a key with a newline in it stays on the line) and any run of more than
/// [`LONGEST_WORD`] characters without a space shortened to its start and its length (a
/// 4 MB value is not echoed back).
///
/// ```
/// let line = suspopt::output::printable(&format!("x\ny: {}", "9".repeat(5000)));
/// assert_eq!(line.lines().count(), 1);
/// assert!(line.starts_with("x\\ny: 999") && line.len() < 200);
/// ```
pub fn printable(message: &str) -> String {
    let escaped: String = message
        .chars()
        .flat_map(|c| {
            let e: Vec<char> = if c.is_control() { c.escape_default().collect() } else { vec![c] };
            e
        })
        .collect();
    let mut out = String::with_capacity(escaped.len().min(4096));
    for (i, word) in escaped.split(' ').enumerate() {
        if i > 0 {
            out.push(' ');
        }
        let n = word.chars().count();
        if n > LONGEST_WORD {
            out.extend(word.chars().take(60));
            out.push_str(&format!("… ({} more characters)", n - 60));
        } else {
            out.push_str(word);
        }
    }
    out
}

/// The longest run of characters without a space an error line shows whole.
pub const LONGEST_WORD: usize = 200;

/// Escapes text for HTML element content and attribute values.
pub fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits_and_extremes() {
        assert_eq!(sig(5.235720779718631, 5), "5.2357");
        assert_eq!(sig(39250.47, 5), "39250");
        assert_eq!(sig(0.17597600322704027, 5), "0.17598");
        assert_eq!(sig(1e300, 3), "1.00e300");
        assert_eq!(shown(1e300), "1e300");
        assert_eq!(shown(-615.0), "-615");
        assert_eq!(shown(f64::NAN), "NaN");
    }

    #[test]
    fn temporary_names() {
        assert!(is_temporary(".SA-TF.csv.tmp1234"));
        assert!(!is_temporary("SA-TF.csv"));
        assert!(!is_temporary(".hidden.tmp"));
    }
}
