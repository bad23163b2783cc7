//! The browser of the report's tests: Debian's chromium, found on the PATH, or none. Where
//! `SUSPOPT_REQUIRE_BROWSER=1` (`scripts/test`, and so CI) a missing browser fails the
//! test; elsewhere the test is skipped with a loud notice on stderr.

#![allow(dead_code)] // each test binary uses its own subset

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::Command;

use headless_chrome::{Browser, LaunchOptions};

/// The browser, or `None` (and a loud notice) where there is none and none is required.
pub fn chromium(test: &str) -> Option<PathBuf> {
    for c in ["chromium", "chromium-browser", "google-chrome"] {
        if let Ok(o) = Command::new("which").arg(c).output() {
            if o.status.success() {
                return Some(PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
            }
        }
    }
    if std::env::var_os("SUSPOPT_REQUIRE_BROWSER").is_some_and(|v| v == "1") {
        panic!("no chromium on this machine, and SUSPOPT_REQUIRE_BROWSER=1: `apt-get install chromium` (scripts/test does it)");
    }
    eprintln!("\n*** SKIPPED: {test}: no chromium on this machine. scripts/test installs it; `cargo test` alone does not. ***\n");
    None
}

/// The flags every run of the browser gets: headless, no sandbox (tests run as root), and
/// nothing that reaches out to the network.
pub const FLAGS: [&str; 8] = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
];

/// Runs the browser once on `page` with `extra` flags (`--dump-dom`, `--screenshot=…`) and
/// a fresh profile in `profile`; its standard output.
pub fn headless(browser: &Path, profile: &Path, extra: &[&str], page: &Path) -> Vec<u8> {
    let mut args: Vec<String> = FLAGS.iter().map(|s| s.to_string()).collect();
    args.push(format!("--user-data-dir={}", profile.display()));
    args.extend(extra.iter().map(|s| s.to_string()));
    args.push(format!("file://{}", page.display()));
    let o = Command::new(browser).args(&args).output().expect("chromium runs");
    assert!(o.status.success(), "chromium failed: {}", String::from_utf8_lossy(&o.stderr));
    o.stdout
}

/// The browser driven over the DevTools protocol, with a fresh profile in `profile` and a
/// window of `size` px.
pub fn launch(browser: &Path, profile: &Path, size: (u32, u32)) -> Browser {
    // --headless, --no-sandbox and --disable-gpu are the launch options'.
    let args: Vec<&OsStr> = FLAGS[3..].iter().map(OsStr::new).collect();
    let options = LaunchOptions::default_builder()
        .path(Some(browser.to_path_buf()))
        .user_data_dir(Some(profile.to_path_buf()))
        .headless(true)
        .sandbox(false)
        .enable_gpu(false)
        .window_size(Some(size))
        .args(args)
        .build()
        .expect("launch options");
    Browser::new(options).expect("chromium starts under the DevTools protocol")
}
