//! The command line: arguments ([`args`]), their checking ([`inputs`]), and one module per
//! command. Commands are leaves: nothing imports from them.

pub mod args;
pub mod evaluate;
pub mod frf;
pub mod inputs;
pub mod iri;
pub mod models;
pub mod modes;
pub mod road;
pub mod simulate;
pub mod study;
pub mod values;

use std::io::Write;

pub use args::{Cli, Command};

use crate::config::{DEFAULT_CONFIG, DEFAULT_STUDY};
use crate::error::{Error, Result};
use crate::studydir::StudyDir;

/// Runs one parsed command line.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Evaluate(a) => evaluate::run(&a),
        Command::Simulate(a) => simulate::run(&a),
        Command::Modes(a) => modes::run(&a),
        Command::Road(a) => road::run(&a),
        Command::Frf(a) => frf::run(&a),
        Command::Iri(a) => iri::run(&a),
        Command::Models(a) => models::run(&a),
        Command::Reproduce(a) => study::reproduce(&a),
        Command::Optimize(a) => study::optimize(&a),
        Command::Report(a) => {
            let dir = StudyDir::new(a.dir);
            report(&dir)?;
            crate::output::note(&format!("wrote {}", dir.report().display()))
        }
        Command::Config(a) => {
            if a.default_study {
                emit(&format!("{DEFAULT_CONFIG}{DEFAULT_STUDY}"))
            } else {
                emit(DEFAULT_CONFIG)
            }
        }
    }
}

/// `suspopt report DIR`: only for a finished run, and never while another run writes it.
fn report(dir: &StudyDir) -> Result<()> {
    dir.check_not_a_link("")?;
    if !dir.root().is_dir() {
        return Err(Error::input(format!(
            "{}: not a directory: give a directory written by suspopt reproduce or optimize",
            dir.root().display()
        )));
    }
    if !dir.is_ours() {
        // A copy without the marker: read what is there.
        return crate::report::write(dir);
    }
    let _lock = dir.lock()?;
    dir.check_complete()?;
    crate::report::write(dir)
}

/// A command-line parsing error as one line: clap's message and its hints joined with "; ",
/// the usage block left out, and where to find help.
///
/// ```
/// use clap::Parser;
/// let e = suspopt::cli::Cli::try_parse_from(["suspopt", "evaluate", "--format", "xml"]).unwrap_err();
/// let line = suspopt::cli::one_line(&e);
/// assert!(!line.contains('\n') && line.contains("--format") && line.contains("table, json, csv"));
/// ```
pub fn one_line(e: &clap::Error) -> String {
    use clap::error::ErrorKind;
    if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
        return "a command is required: one of evaluate, simulate, modes, road, frf, iri, reproduce, optimize, report, config (suspopt --help lists them)".into();
    }
    let text = e.render().to_string();
    let mut line_out = String::new();
    for line in text.lines() {
        let line = line.trim();
        if line.starts_with("Usage:") || line.starts_with("For more information") {
            break;
        }
        if line.is_empty() {
            continue;
        }
        let part = line.strip_prefix("error: ").unwrap_or(line);
        // A line ending in ':' introduces the next ("… were not provided: --out <DIR>").
        if line_out.is_empty() || line_out.ends_with(':') {
            line_out.push_str(if line_out.is_empty() { "" } else { " " });
        } else {
            line_out.push_str("; ");
        }
        line_out.push_str(part);
    }
    line_out.push_str("; see suspopt ");
    line_out.push_str(&help_for(e));
    line_out
}

/// Whether stdout was closed when the program started (`suspopt … >&-`), where the standard
/// library would drop every write silently.
static STDOUT_CLOSED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();

/// Notes whether stdout was closed at start. The standard library reopens a closed
/// descriptor 0–2 on `/dev/null` (read-write) before `main`, so on Linux a stdout that is
/// `/dev/null` opened read-write is one that was closed (a shell's `>/dev/null` opens it
/// write-only); elsewhere nothing is detected.
pub fn check_stdout() {
    #[cfg(target_os = "linux")]
    {
        let target = std::fs::read_link("/proc/self/fd/1").ok();
        let flags = std::fs::read_to_string("/proc/self/fdinfo/1").ok().and_then(|info| {
            let line = info.lines().find(|l| l.starts_with("flags:"))?;
            u32::from_str_radix(line.trim_start_matches("flags:").trim(), 8).ok()
        });
        // O_ACCMODE = 3, O_RDWR = 2.
        let reopened = target.as_deref() == Some(std::path::Path::new("/dev/null"))
            && flags.is_some_and(|f| f & 3 == 2);
        let _ = STDOUT_CLOSED.set(reopened);
    }
}

/// Which help page to point to: the subcommand's where clap says which it was.
fn help_for(e: &clap::Error) -> String {
    use clap::error::ContextKind;
    let usage = e.get(ContextKind::Usage).map(|u| u.to_string()).unwrap_or_default();
    let command = usage.split_whitespace().skip_while(|w| !w.ends_with("suspopt")).nth(1);
    match command {
        Some(c) if c.chars().all(|ch| ch.is_ascii_lowercase()) => format!("{c} --help"),
        _ => "--help".into(),
    }
}

/// A buffered writer on stdout for long outputs, written as they are formatted.
pub struct StdoutWriter(std::io::BufWriter<std::io::StdoutLock<'static>>);

/// A [`StdoutWriter`], or the error of a stdout that was closed at start.
pub fn stdout_writer() -> Result<StdoutWriter> {
    check_open()?;
    Ok(StdoutWriter(std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock())))
}

impl StdoutWriter {
    /// Writes bytes.
    pub fn write_all(&mut self, bytes: &[u8]) -> std::io::Result<()> {
        self.0.write_all(bytes)
    }

    /// Flushes, and turns what writing gave into the command's result (a closed pipe is an
    /// error `main` treats as success).
    pub fn finish(mut self, written: std::io::Result<()>) -> Result<()> {
        written
            .and_then(|()| self.0.flush())
            .map_err(|e| Error::io("write", std::path::Path::new("stdout"), e))
    }
}

fn check_open() -> Result<()> {
    if STDOUT_CLOSED.get() == Some(&true) {
        return Err(Error::io(
            "write",
            std::path::Path::new("stdout"),
            std::io::Error::other(
                "it is closed; give suspopt an open stdout (or --out FILE where the command has one)",
            ),
        ));
    }
    Ok(())
}

/// Writes to stdout; a closed pipe comes back as an error that `main` treats as success, a
/// closed stdout as an error (exit code 1).
pub fn emit(text: &str) -> Result<()> {
    check_open()?;
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| Error::io("write", std::path::Path::new("stdout"), e))
}
