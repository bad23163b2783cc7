//! `suspopt`: parses the command line, runs it, and maps the outcome to an exit code:
//! 0 ok, 2 bad input (one line naming the field, the value and what is valid), 1 any other
//! failure.

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;
use suspopt::cli::{one_line, printable, run, Cli};

fn main() -> ExitCode {
    // Under a file-size limit (`ulimit -f`) the kernel kills a process that writes past it
    // by SIGXFSZ, midway through a write and with its temporary file left behind; ignored,
    // the write fails with EFBIG and the error path removes the temporary and exits 1.
    // SAFETY: setting a signal's disposition to SIG_IGN before any thread starts.
    unsafe {
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
    suspopt::cli::check_stdout();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version: printed to stdout, success.
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            say(&format!("error: {}", one_line(&e)));
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        // A closed pipe (`suspopt evaluate … | head`) is not an error.
        Err(e) if e.is_broken_pipe() => ExitCode::SUCCESS,
        Err(e) => {
            say(&format!("error: {e}"));
            ExitCode::from(e.exit_code())
        }
    }
}

/// The error line on stderr; a stderr that cannot be written (`2>/dev/full`) leaves the
/// exit code to say it.
fn say(line: &str) {
    let _ = writeln!(std::io::stderr().lock(), "{}", printable(line));
}
