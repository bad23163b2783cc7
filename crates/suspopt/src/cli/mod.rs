//! The command line: arguments ([`args`]), their checking ([`inputs`]), and one module per
//! command. Commands are leaves: nothing imports from them.

pub mod args;
pub mod evaluate;
pub mod inputs;
pub mod modes;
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
        Command::Reproduce(a) => study::reproduce(&a),
        Command::Optimize(a) => study::optimize(&a),
        Command::Report(a) => crate::report::write(&StudyDir::new(a.dir)),
        Command::Config(a) => {
            if a.default_study {
                emit(&format!("{DEFAULT_CONFIG}{DEFAULT_STUDY}"))
            } else {
                emit(DEFAULT_CONFIG)
            }
        }
    }
}

/// Writes to stdout; a closed pipe comes back as an error that `main` treats as success.
pub fn emit(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| Error::io("write", std::path::Path::new("stdout"), e))
}
