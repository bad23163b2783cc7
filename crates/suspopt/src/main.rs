//! `suspopt`: parses the command line, runs it, and maps the outcome to an exit code:
//! 0 ok, 2 bad input (one line naming the field, the value and what is valid), 1 any other
//! failure.

use std::process::ExitCode;

use clap::Parser;
use suspopt::cli::{run, Cli};

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        // A closed pipe (`suspopt evaluate … | head`) is not an error.
        Err(e) if e.is_broken_pipe() => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
