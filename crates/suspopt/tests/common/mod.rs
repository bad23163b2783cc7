//! Helpers shared by the integration tests: the binary under test, run to success.

#![allow(dead_code)] // each test binary uses its own subset

use std::process::{Command, Output};

/// The `suspopt` binary under test.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_suspopt"))
}

/// Runs `suspopt` with `args` and fails the test, with its stderr, unless it succeeds.
pub fn run_ok(args: &[&str]) -> Output {
    let o = bin().args(args).output().expect("suspopt runs");
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    o
}
