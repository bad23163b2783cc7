//! The command line: arguments ([`args`]), their checking ([`inputs`]), and one module per
//! command. Commands are leaves: nothing imports from them.

pub mod args;
pub mod evaluate;
pub mod frf;
pub mod inputs;
pub mod modes;
pub mod road;
pub mod simulate;
pub mod study;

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
        Command::Reproduce(a) => study::reproduce(&a),
        Command::Optimize(a) => study::optimize(&a),
        Command::Report(a) => report(&StudyDir::new(a.dir)),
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
        return "a command is required: one of evaluate, simulate, modes, road, frf, reproduce, optimize, report, config (suspopt --help lists them)".into();
    }
    let text = e.render().to_string();
    let mut parts = Vec::new();
    for line in text.lines() {
        let line = line.trim();
        if line.starts_with("Usage:") || line.starts_with("For more information") {
            break;
        }
        if !line.is_empty() {
            parts.push(line.strip_prefix("error: ").unwrap_or(line).to_string());
        }
    }
    parts.push("see suspopt --help".into());
    parts.join("; ")
}

/// Writes to stdout; a closed pipe comes back as an error that `main` treats as success.
pub fn emit(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| Error::io("write", std::path::Path::new("stdout"), e))
}
