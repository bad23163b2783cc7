//! `suspopt`: the command-line tool. `main` maps errors to exit codes: 0 ok, 2 bad input
//! (one line naming the field, the value and what is valid), 1 any other failure.

use std::fmt;
use std::process::ExitCode;

use clap::Parser;

mod cli;
mod commands;
mod config;
mod designs;
mod objectives;
mod output;
mod plots;
mod report;
mod reproduce;
mod study;
mod tables;

/// An error in what the user gave us (exit code 2).
#[derive(Debug)]
pub struct InputError(String);

impl InputError {
    /// A new input error with this message.
    pub fn error(msg: impl Into<String>) -> anyhow::Error {
        anyhow::Error::new(InputError(msg.into()))
    }

    /// Marks an error as an input error, keeping its whole message.
    pub fn wrap(e: impl Into<anyhow::Error>) -> anyhow::Error {
        let e: anyhow::Error = e.into();
        Self::error(format!("{e:#}"))
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InputError {}

fn run(cli: cli::Cli) -> anyhow::Result<()> {
    use cli::Command::*;
    match cli.command {
        Evaluate(a) => commands::evaluate_cmd(&a),
        Simulate(a) => commands::simulate_cmd(&a),
        Modes(a) => commands::modes_cmd(&a),
        Reproduce(a) => reproduce::reproduce_cmd(&a),
        Optimize(a) => reproduce::optimize_cmd(&a),
        Report(a) => report::write_report(&a.dir),
        Config(a) => commands::config_cmd(a.default_study),
    }
}

fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // A closed pipe (`suspopt evaluate … | head`) is not an error.
            if e.chain().any(|c| {
                c.downcast_ref::<std::io::Error>()
                    .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
            }) {
                return ExitCode::SUCCESS;
            }
            eprintln!("error: {e:#}");
            if e.chain().any(|c| c.is::<InputError>()) {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}
