//! The findings of a second hostile sweep around output files and study directories: a
//! lock or output that is not a regular file, a replacement of a previous result that
//! fails, a rerun that removed files of the user's, a file-size limit, a full stderr, and
//! a failed run's error on two lines. Each test names the finding it pins.

use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use crate::common::{bin, run_ok, snapshot};
use crate::small_optimize;

/// Runs `cmd` with no stdin, stdout captured and `stderr`, killed after 60 s: a hang fails
/// the test instead of stalling it.
fn within_60s(mut cmd: Command, stderr: Stdio, what: &str) -> Output {
    let mut child = cmd.stdin(Stdio::null()).stdout(Stdio::piped()).stderr(stderr).spawn().unwrap();
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{what}: still running after 60 s");
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    child.wait_with_output().unwrap()
}

/// [`within_60s`] with stderr captured.
fn within(cmd: Command, what: &str) -> Output {
    within_60s(cmd, Stdio::piped(), what)
}

fn run(args: &[String], what: &str) -> Output {
    let mut c = bin();
    c.args(args);
    within(c, what)
}

fn strings(args: &[&str]) -> Vec<String> {
    args.iter().map(|s| s.to_string()).collect()
}

/// Checks a refusal: exit `code`, one line `error: …` that contains `says`.
fn refused(o: &Output, code: i32, says: &str, what: &str) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(code), "{what}: {err}");
    assert_eq!(err.lines().count(), 1, "{what}: {err}");
    assert!(err.starts_with("error: ") && err.contains(says), "{what}: {err}");
}

/// A finished SA-TF study in `t/name`.
fn good_study(t: &Path, name: &str) -> PathBuf {
    let out = t.join(name);
    let a = small_optimize(&out);
    run_ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
    out
}

fn marker(dir: &Path) -> String {
    std::fs::read_to_string(dir.join(".suspopt-study")).unwrap()
}

/// A special file made with `mknod` in a temporary directory (never one in /dev), or
/// `None` where that is not permitted.
fn mknod_full(path: &Path) -> Option<PathBuf> {
    let ok = Command::new("mknod")
        .args(["-m", "666"])
        .arg(path)
        .args(["c", "1", "7"])
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !ok || !std::fs::metadata(path).is_ok_and(|m| m.file_type().is_char_device()) {
        eprintln!("mknod is not permitted here: the device cases are skipped");
        return None;
    }
    Some(path.to_path_buf())
}

fn mkfifo(path: &Path) {
    let ok = Command::new("mkfifo").arg(path).status().unwrap().success();
    assert!(ok, "mkfifo {}", path.display());
}

/// Regression (sweep 2, item 1): a FIFO as `.suspopt-lock` (or as the marker) blocked
/// `report`, `optimize --resume` and a fresh run forever, opening it to lock it.
#[test]
fn a_lock_or_marker_that_is_not_a_regular_file_is_refused_at_once() {
    let t = tempfile::tempdir().unwrap();
    let out = good_study(t.path(), "o");
    let earlier = marker(&out);
    let front = std::fs::read(out.join("fronts/SA-TF.csv")).unwrap();
    let lock = out.join(".suspopt-lock");
    std::fs::remove_file(&lock).unwrap();
    mkfifo(&lock);
    let o = out.to_str().unwrap();
    let mut resume = small_optimize(&out);
    resume.push("--resume".into());
    for (what, args) in [
        ("report", strings(&["report", o])),
        ("optimize --resume", resume),
        ("a fresh run", small_optimize(&out)),
    ] {
        refused(&run(&args, what), 2, ".suspopt-lock: is a FIFO", what);
    }
    assert_eq!(marker(&out), earlier);
    assert_eq!(std::fs::read(out.join("fronts/SA-TF.csv")).unwrap(), front);
    std::fs::remove_file(&lock).unwrap();
    let m = out.join(".suspopt-study");
    std::fs::remove_file(&m).unwrap();
    mkfifo(&m);
    let mut force = small_optimize(&out);
    force.push("--force".into());
    refused(&run(&force, "a FIFO marker"), 2, ".suspopt-study: is a FIFO", "a FIFO marker");
    assert!(std::fs::symlink_metadata(&m).unwrap().file_type().is_fifo());
}

/// Regression (sweep 2, items 5 and 25): when the new run's files could not replace the
/// old ones (a directory where `report.html` goes, `checkpoints/SA-TF.json` a directory,
/// `figures` or `checkpoints` a file), the old result was already deleted, `.suspopt-next`
/// stayed, the state stayed `running`; and a failed run's error took two lines.
#[test]
fn a_replacement_that_cannot_be_done_keeps_the_earlier_result_as_it_was() {
    let t = tempfile::tempdir().unwrap();
    let good = good_study(t.path(), "good");
    let mut k = 0;
    let mut copy = || {
        k += 1;
        let d = t.path().join(format!("c{k}"));
        assert!(Command::new("cp").arg("-a").arg(&good).arg(&d).status().unwrap().success());
        d
    };
    type Damage = fn(&Path);
    let cases: [(&str, Damage, &str, &str); 5] = [
        (
            "report.html a directory",
            |d| {
                std::fs::remove_file(d.join("report.html")).unwrap();
                std::fs::create_dir_all(d.join("report.html/x")).unwrap();
            },
            "SA,TF",
            "report.html: is a directory",
        ),
        (
            "the checkpoint a directory",
            |d| {
                std::fs::remove_file(d.join("checkpoints/SA-TF.json")).unwrap();
                std::fs::create_dir(d.join("checkpoints/SA-TF.json")).unwrap();
            },
            "SA,TF",
            "SA-TF.json: is a directory",
        ),
        (
            "figures a file",
            |d| {
                std::fs::remove_dir_all(d.join("figures")).unwrap();
                std::fs::write(d.join("figures"), "mine").unwrap();
            },
            "SA,TF",
            "figures: is a regular file",
        ),
        (
            "checkpoints a file",
            |d| {
                std::fs::remove_dir_all(d.join("checkpoints")).unwrap();
                std::fs::write(d.join("checkpoints"), "mine").unwrap();
            },
            "SA,TF",
            "checkpoints: is a regular file",
        ),
        (
            // Found only when the new run's files are moved in, after the run.
            "the new run's front a directory",
            |d| std::fs::create_dir(d.join("fronts/SA-TV.csv")).unwrap(),
            "SA,TV",
            "SA-TV.csv: is a directory",
        ),
    ];
    for (what, damage, objectives, says) in cases {
        let d = copy();
        damage(&d);
        let before = snapshot(&d);
        let mut args = small_optimize(&d);
        args[2] = objectives.into();
        let o = run(&args, what);
        refused(&o, 2, says, what);
        let err = String::from_utf8_lossy(&o.stderr);
        if objectives == "SA,TV" {
            assert!(err.trim_end().ends_with("; the directory keeps its previous result"), "{err}");
        }
        assert!(snapshot(&d) == before, "{what}: the directory changed");
        assert!(marker(&d).contains("\"complete\""), "{what}");
    }
    // A run that fails after a good one: one line, saying what became of the directory.
    let mut args = small_optimize(&good);
    args.extend(strings(&["--constraint", "SD<=0"]));
    let o = run(&args, "no feasible design");
    refused(&o, 1, "no feasible design", "no feasible design");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.trim_end().ends_with("; the directory keeps its previous result"), "{err}");
}

/// Regression (sweep 2, item 6): a rerun deleted files of the user's that the previous run
/// had not written (`fronts/extra.csv`, `figures/mine.svg`, a front named like a study's),
/// also after a `--resume` in between.
#[test]
fn a_rerun_removes_only_the_files_the_previous_run_wrote() {
    let t = tempfile::tempdir().unwrap();
    let out = good_study(t.path(), "o");
    let mine = [
        "fronts/extra.csv",
        "fronts/PA-TF.csv",
        "figures/mine.svg",
        "checkpoints/other.json",
        "history/old.csv",
        "responses/mine.csv",
        "table9.md",
        "notes.txt",
    ];
    for f in mine {
        let p = out.join(f);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(&p, format!("mine: {f}")).unwrap();
    }
    // A resumed run (in the directory itself) does not count them among its files.
    let mut resume = small_optimize(&out);
    let g = resume.iter().position(|a| a == "--generations").unwrap();
    resume[g + 1] = "12".into();
    resume.push("--resume".into());
    run_ok(&resume.iter().map(String::as_str).collect::<Vec<_>>());
    // Fresh runs, once with the same objectives, once with others (the SA-TF files go).
    for objectives in ["SA,TF", "SA,TV"] {
        let mut a = small_optimize(&out);
        a[2] = objectives.into();
        run_ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
        for f in mine {
            let text = std::fs::read_to_string(out.join(f)).unwrap_or_default();
            assert_eq!(text, format!("mine: {f}"), "{objectives}: {f} was removed or changed");
        }
    }
    for old in ["fronts/SA-TF.csv", "history/SA-TF.csv", "checkpoints/SA-TF.json"] {
        assert!(!out.join(old).exists(), "{old} of the SA-TF run is left behind");
    }
    assert!(out.join("fronts/SA-TV.csv").exists());
    for leftover in [".suspopt-next", ".suspopt-prev"] {
        assert!(!out.join(leftover).exists(), "{leftover} is left behind");
    }
}

/// Files of `dir` (recursively) whose name is a temporary of an atomic write; nothing is
/// opened (a FIFO or device would block or never end).
fn temporaries(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let e = e.unwrap();
            if e.file_type().unwrap().is_dir() {
                stack.push(e.path());
            } else if e.file_name().to_string_lossy().contains(".tmp") {
                out.push(e.path());
            }
        }
    }
    out
}

/// Runs the binary with `args` under `ulimit -f 20` (10 kB), in `dir`.
fn under_file_limit(dir: &Path, args: &[String]) -> Output {
    let exe = std::env::var_os("SUSPOPT_TEST_BIN")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_BIN_EXE_suspopt")));
    let mut c = Command::new("sh");
    c.current_dir(dir).arg("-c").arg("ulimit -f 20 && exec \"$0\" \"$@\"").arg(exe).args(args);
    within(c, "under ulimit -f")
}

/// Regression (sweep 2, item 7): under `ulimit -f` the process was killed by SIGXFSZ,
/// leaving its temporary files (`.s.csv.tmpNNN`, `.suspopt-next/`).
#[test]
fn a_file_size_limit_is_an_io_error_that_leaves_no_temporaries() {
    let t = tempfile::tempdir().unwrap();
    let work = t.path().join("w");
    std::fs::create_dir(&work).unwrap();
    let o = under_file_limit(&work, &strings(&["simulate", "--design", "w", "--out", "s.csv"]));
    refused(&o, 1, "s.csv", "simulate");
    assert!(snapshot(&work).is_empty(), "simulate left {:?}", snapshot(&work).keys());
    // A first run fails and says so; a rerun over a good result keeps it.
    let first = under_file_limit(&work, &small_optimize(Path::new("o")));
    refused(&first, 1, "File too large", "a first run");
    assert!(marker(&work.join("o")).contains("\"failed\""));
    assert!(temporaries(&work).is_empty(), "{:?}", temporaries(&work));
    let good = good_study(t.path(), "good");
    let before = snapshot(&good);
    let rerun = under_file_limit(t.path(), &small_optimize(Path::new("good")));
    refused(&rerun, 1, "keeps its previous result", "a rerun");
    assert!(snapshot(&good) == before, "the rerun changed the earlier result");
}

/// Regression (sweep 2, item 8): `--out` naming a device, a FIFO or a link to one was
/// replaced by a regular file (run as root, `--out /dev/full` replaced /dev/full).
#[test]
fn an_out_file_that_is_not_a_regular_file_is_refused_and_left_alone() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path();
    mkfifo(&d.join("fifo"));
    std::fs::create_dir(d.join("dir")).unwrap();
    std::fs::write(d.join("file.csv"), "mine").unwrap();
    std::os::unix::fs::symlink(d.join("file.csv"), d.join("link.csv")).unwrap();
    let mut targets =
        vec![("fifo", "is a FIFO"), ("dir", "is a directory"), ("link.csv", "is a symbolic link")];
    if mknod_full(&d.join("full")).is_some() {
        std::os::unix::fs::symlink(d.join("full"), d.join("link-full")).unwrap();
        targets.extend([("full", "is a character device"), ("link-full", "is a symbolic link")]);
    }
    for (target, says) in targets {
        let before = std::fs::symlink_metadata(d.join(target)).unwrap().file_type();
        for cmd in [
            strings(&["simulate", "--design", "w", "--out", target]),
            strings(&["road", "--length", "10", "--out", target]),
            strings(&["frf", "--design", "w", "--out", target]),
        ] {
            let mut c = bin();
            c.current_dir(d).args(&cmd);
            let what = format!("{} --out {target}", cmd[0]);
            refused(&within(c, &what), 2, &format!("--out {target}: {says}"), &what);
            let after = std::fs::symlink_metadata(d.join(target)).unwrap().file_type();
            assert_eq!(after, before, "{what}: the target was replaced");
        }
    }
    assert_eq!(std::fs::read_to_string(d.join("file.csv")).unwrap(), "mine");
    assert_eq!(temporaries(d), Vec::<PathBuf>::new());
}

/// Regression (sweep 2, item 9): `--out o` where `o` is a symbolic link to a directory
/// wrote the whole study through it, although a link inside `o` is refused.
#[test]
fn a_study_directory_that_is_a_symbolic_link_is_refused() {
    let t = tempfile::tempdir().unwrap();
    let real = good_study(t.path(), "real");
    let before = snapshot(&real);
    let link = t.path().join("link");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    let slash = format!("{}/", link.display());
    for (what, args) in [
        ("optimize", small_optimize(&link)),
        ("optimize into link/", small_optimize(Path::new(&slash))),
        ("report", strings(&["report", link.to_str().unwrap()])),
    ] {
        refused(&run(&args, what), 2, "is a symbolic link", what);
    }
    assert!(snapshot(&real) == before, "the directory behind the link changed");
}

/// Regression (sweep 2, item 10): with stderr full, a study failed (`state: failed`,
/// exit 1) when a progress line could not be written. Progress is advisory: the run
/// completes and its result is in place; the exit code is still 1, for the closing line
/// that says what was written (the rule of `an_unwritable_stderr_is_an_exit_code_…`).
#[test]
fn a_full_stderr_drops_progress_and_the_run_completes() {
    let t = tempfile::tempdir().unwrap();
    let Some(full) = mknod_full(&t.path().join("full")) else { return };
    let out = t.path().join("o");
    let mut a = small_optimize(&out);
    a.retain(|s| s != "--quiet");
    for what in ["a first run", "a rerun"] {
        let stderr = std::fs::OpenOptions::new().write(true).open(&full).unwrap();
        let mut c = bin();
        c.args(&a);
        let o = within_60s(c, stderr.into(), what);
        assert_eq!(o.status.code(), Some(1), "{what}");
        let m = marker(&out);
        assert!(m.contains("\"complete\""), "{what}: {m}");
        assert!(!out.join(".suspopt-next").exists(), "{what}");
        run_ok(&["report", out.to_str().unwrap()]);
    }
}
