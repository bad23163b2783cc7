//! The findings of a hostile sweep of about 1 300 bad inputs, each a regression test:
//! refusals that must name the field ([`finding_cases`], run by the table test of
//! `hostile.rs`), and the data-loss, hang, panic and resource findings as tests of their own.

use std::path::{Path, PathBuf};
use std::process::Stdio;
use std::time::{Duration, Instant};

use crate::common::{bin, run_ok, snapshot};
use crate::{case, small_optimize, Case};

/// Bad input that used to be accepted, or refused without naming the field.
pub fn finding_cases() -> Vec<Case> {
    let paper_pairs_twice = "[study]\npairs = [[\"SA\", \"TF\"], [\"SA\", \"TF\"], [\"SA\", \"TV\"], [\"SA\", \"SD\"], [\"PA\", \"TF\"], [\"RA\", \"TF\"]]\n";
    let two_names = "[[scenario]]\nname = \"a\"\n[[scenario]]\nname = \"a\"\nspeed = 30.0\n";
    let heavy_weight = "[optimize]\nobjectives = [\"SA@mean\", \"TF@max\"]\n[[scenario]]\nname = \"a\"\nweight = 1e308\n[[scenario]]\nname = \"b\"\nspeed = 30.0\n";
    let design = "k_front,k_rear,c_front,c_rear,k_seat,c_seat";
    let dup_column = format!("{design},k_front\n96861,52310,2460,2281,98935,615,nan\n");
    let semicolons =
        "k_front;k_rear;c_front;c_rear;k_seat;c_seat\n96861;52310;2460;2281;98935;615\n";
    let w = ["--design", "w"];
    let with = |cmd: &str, rest: &[&str]| -> Vec<String> {
        let mut a = vec![cmd.to_string()];
        a.extend(rest.iter().map(|s| s.to_string()));
        a
    };
    let ev = |rest: &[&str]| {
        let mut a = with("evaluate", &w);
        a.extend(rest.iter().map(|s| s.to_string()));
        a
    };
    let mut out = vec![
        case(
            "pairs listed twice",
            &["reproduce", "--out", "o", "--config", "c.toml"],
            &[("c.toml", paper_pairs_twice)],
            "repeats study.pairs[0]",
        ),
        case(
            "simulate sample 1e307",
            &["simulate", "--design", "w", "--sample", "1e307", "--out", "s.csv"],
            &[],
            "--sample",
        ),
        case(
            "simulate sample 1e308",
            &["simulate", "--design", "w", "--sample", "1e308", "--out", "s.csv"],
            &[],
            "--sample",
        ),
        case(
            "simulate sample 1e307 over 1e308 s",
            &[
                "simulate",
                "--design",
                "w",
                "--sample",
                "1e307",
                "--duration",
                "1e308",
                "--out",
                "s.csv",
            ],
            &[],
            "--duration",
        ),
        case(
            "simulate sample 1e9: one row",
            &["simulate", "--design", "w", "--sample", "1e9", "--out", "s.csv"],
            &[],
            "--sample",
        ),
        case(
            "frf fmax 1e308",
            &["frf", "--design", "w", "--fmax", "1e308", "--out", "f.csv"],
            &[],
            "--fmax",
        ),
        case(
            "frf fmax 1e154",
            &["frf", "--design", "w", "--fmax", "1e154", "--out", "f.csv"],
            &[],
            "--fmax",
        ),
        case(
            "road length 0.01: one point",
            &["road", "--length", "0.01", "--out", "r.csv"],
            &[],
            "--length",
        ),
        case(
            "designs with a duplicated column",
            &["evaluate", "--designs", "d.csv"],
            &[("d.csv", &dup_column)],
            "appears twice",
        ),
        case(
            "designs separated by semicolons",
            &["evaluate", "--designs", "d.csv"],
            &[("d.csv", semicolons)],
            "semicolons",
        ),
        case(
            "seat beside the car",
            &["evaluate", "--design", "w", "--config", "c.toml"],
            &[("c.toml", "[vehicle]\nseat_lateral_offset = 5.0\n")],
            "seat_lateral_offset",
        ),
        case(
            "seat behind the car",
            &["evaluate", "--design", "w", "--config", "c.toml"],
            &[("c.toml", "[vehicle]\nseat_longitudinal_offset = -9.0\n")],
            "seat_longitudinal_offset",
        ),
        case(
            "partitions 0 under NSGA-II",
            &["optimize", "--out", "o", "--config", "c.toml"],
            &[("c.toml", "[study]\npartitions = 0\n")],
            "partitions",
        ),
        case(
            "partitions 100000 under NSGA-II",
            &["optimize", "--out", "o", "--partitions", "100000"],
            &[],
            "--partitions",
        ),
        case(
            "partitions under NSGA-II",
            &["optimize", "--out", "o", "--partitions", "4"],
            &[],
            "NSGA-III",
        ),
        case(
            "one objective under two spellings",
            &["optimize", "--out", "o", "--config", "c.toml"],
            &[("c.toml", "[optimize]\nobjectives = [\"SA@step\", \"SA\"]\n")],
            "same objective",
        ),
        case(
            "two scenarios of one name, evaluate",
            &["evaluate", "--design", "w", "--config", "c.toml"],
            &[("c.toml", two_names)],
            "used twice",
        ),
        case(
            "scenario weight 1e308",
            &["optimize", "--out", "o", "--config", "c.toml"],
            &[("c.toml", heavy_weight)],
            "weight",
        ),
        case(
            "a stochastic code on the step suggests its road",
            &["optimize", "--out", "o", "--objectives", "SA,aw_SA"],
            &[],
            "aw_SA@iso8608:C",
        ),
        case(
            "--speed 200 names the flag",
            &ev(&["--speed", "200"]).iter().map(String::as_str).collect::<Vec<_>>(),
            &[],
            "'200' for '--speed",
        ),
        case(
            "--band 10,0.01 names the flag",
            &ev(&["--road", "iso8608:C", "--band", "10,0.01"])
                .iter()
                .map(String::as_str)
                .collect::<Vec<_>>(),
            &[],
            "n_min below n_max",
        ),
        case(
            "a missing --out is one clear line",
            &["optimize", "--objectives", "SA,TF"],
            &[],
            "not provided: --out <DIR>",
        ),
    ];
    // A value after a flag that starts with '-' reaches the flag's check.
    for (args, flag) in [
        (ev(&["--speed", "-inf"]), "--speed"),
        (
            with(
                "evaluate",
                &[
                    "--k-front",
                    "-inf",
                    "--k-rear",
                    "5e4",
                    "--c-front",
                    "2e3",
                    "--c-rear",
                    "2e3",
                    "--k-seat",
                    "1e5",
                    "--c-seat",
                    "600",
                ],
            ),
            "--k-front",
        ),
        (with("optimize", &["--out", "o", "--pop", "-1"]), "--pop"),
        (with("optimize", &["--out", "o", "--seed", "-1"]), "--seed"),
        (with("optimize", &["--out", "o", "--threads", "-1"]), "--threads"),
        (ev(&["--road", "iso8608:C", "--band", "-1,10"]), "--band"),
        (with("frf", &["--design", "w", "--points", "-1", "--out", "f.csv"]), "--points"),
        (with("road", &["--per-decade", "-1", "--out", "r.csv"]), "--per-decade"),
    ] {
        out.push(Case {
            name: format!("{flag} with a negative value"),
            args,
            files: vec![],
            expect: flag.to_string(),
        });
    }
    out
}

/// Files below `dir`, as paths relative to it.
fn files_below(dir: &Path) -> Vec<PathBuf> {
    snapshot(dir).into_keys().collect()
}

/// Regression: a study named by its objectives was used as a file name, so a road file's
/// path in an objective (`SA@prof/../../x.csv`) wrote history and checkpoint files outside
/// `--out`, overwriting what was there.
#[test]
fn a_road_path_in_an_objective_names_a_road_never_a_place_to_write() {
    let t = tempfile::tempdir().unwrap();
    let root = t.path();
    let work = root.join("a").join("b");
    std::fs::create_dir_all(work.join("prof")).unwrap();
    let profile = "distance,height\n0,0\n1,0.02\n40,0.02\n";
    std::fs::write(root.join("v.csv"), profile).unwrap();
    std::fs::write(root.join("a").join("x.csv"), profile).unwrap();
    let abs = root.join("v.csv");
    let spellings = [
        "SA@prof/../../../v.csv,TF".to_string(),
        format!("SA@{},TF", abs.display()),
        "SA@../x.csv,TF".to_string(),
    ];
    for (k, objectives) in spellings.iter().enumerate() {
        let before = snapshot(root);
        let out = work.join(format!("T{k}"));
        let o = bin()
            .current_dir(&work)
            .args(["optimize", "--objectives", objectives, "--pop", "8", "--generations", "3"])
            .args(["--quiet", "--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(o.status.success(), "{objectives}: {}", String::from_utf8_lossy(&o.stderr));
        // Nothing outside --out changed.
        let mut after = snapshot(root);
        after.retain(|p, _| !root.join(p).starts_with(&out));
        let changed: Vec<_> = after.keys().filter(|k| after.get(*k) != before.get(*k)).collect();
        assert!(after == before, "{objectives}: files outside --out changed: {changed:?}");
        // Inside: only the directories a run writes, and names of [A-Za-z0-9_.-].
        for rel in files_below(&out) {
            let parts: Vec<_> = rel.components().collect();
            assert!(parts.len() <= 2, "{objectives}: nested path {}", rel.display());
            let name = rel.file_name().unwrap().to_string_lossy();
            assert!(
                name.chars().all(|c| c.is_ascii_alphanumeric() || "_.-".contains(c)),
                "{objectives}: file name {name:?}"
            );
        }
        let fronts: Vec<_> = std::fs::read_dir(out.join("fronts")).unwrap().collect();
        assert_eq!(fronts.len(), 1, "{objectives}");
    }
}

fn sa_tf(out: &Path) -> Vec<String> {
    small_optimize(out)
}

/// Regression: `--resume --objectives SA,TV` on a finished SA-TF directory exited 0 and
/// left the stale SA-TF front, history, checkpoint and figure beside the new files.
#[test]
fn resuming_a_finished_directory_with_other_objectives_is_refused() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("d");
    let a: Vec<String> = sa_tf(&out);
    run_ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let before = snapshot(&out);
    let mut other = a.clone();
    other[2] = "SA,TV".into();
    other.push("--resume".into());
    let o = bin().args(&other).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("other settings") && err.lines().count() == 1, "{err}");
    assert!(snapshot(&out) == before, "the directory changed");
}

/// Regression: a run that failed at its end (no feasible design; nothing measurable) had
/// already deleted the previous good result in its directory.
#[test]
fn a_run_that_fails_keeps_the_previous_result() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("d");
    let a = sa_tf(&out);
    run_ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let before = snapshot(&out);
    let o = out.to_str().unwrap();
    std::fs::write(
        t.path().join("c.toml"),
        "[bounds]\nk_front = { lower = 1e8, upper = 1e8 }\nk_rear = { lower = 1e8, upper = 1e8 }\nc_front = { lower = 10.0, upper = 10.0 }\nc_rear = { lower = 10.0, upper = 10.0 }\nk_seat = { lower = 1e8, upper = 1e8 }\nc_seat = { lower = 10.0, upper = 10.0 }\n",
    )
    .unwrap();
    let config = t.path().join("c.toml");
    for (what, extra) in [
        ("no feasible design", vec!["--constraint", "SD<=0"]),
        ("nothing measurable", vec!["--config", config.to_str().unwrap()]),
    ] {
        let mut args = vec!["optimize", "--objectives", "SA,TF", "--out", o, "--pop", "8"];
        args.extend(["--generations", "2", "--quiet"]);
        args.extend(extra);
        let r = bin().args(&args).output().unwrap();
        assert!(!r.status.success(), "{what}: it succeeded");
        assert!(snapshot(&out) == before, "{what}: the previous result changed");
        run_ok(&["report", o]);
    }
}

/// Regression: with stderr unwritable the program panicked (exit 101), and `optimize` left
/// its directory marked `running`.
#[test]
fn an_unwritable_stderr_is_an_exit_code_never_a_panic() {
    if !Path::new("/dev/full").exists() {
        return;
    }
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("d");
    let full = || std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
    let mut a = sa_tf(&out);
    a.retain(|s| s != "--quiet");
    let code = bin().args(&a).stderr(full()).status().unwrap().code();
    assert!(matches!(code, Some(1 | 2)), "optimize: exit {code:?}");
    let marker = std::fs::read_to_string(out.join(".suspopt-study")).unwrap();
    assert!(!marker.contains("\"running\""), "{marker}");
    let code = bin().args(["evaluate", "--design", "q"]).stderr(full()).status().unwrap().code();
    assert_eq!(code, Some(2), "a bad design");
    let code = bin().args(["evaluate", "--frobnicate"]).stderr(full()).status().unwrap().code();
    assert_eq!(code, Some(2), "a bad flag");
}

/// Regression: `evaluate … >&-` (stdout closed) exited 0 having written nothing.
#[test]
fn a_closed_stdout_is_an_error() {
    let exe = std::env::var_os("SUSPOPT_TEST_BIN")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_BIN_EXE_suspopt")));
    let o = std::process::Command::new("sh")
        .arg("-c")
        .arg(format!("'{}' evaluate --design w >&-", exe.display()))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("stdout"), "{err}");
}

/// Regression: a 300 MB file of NUL bytes given as `--road` was read whole and echoed as a
/// 629 MB error line.
#[test]
fn a_huge_binary_road_file_is_refused_at_once_in_a_short_line() {
    let t = tempfile::tempdir().unwrap();
    for (name, bytes) in [("big.csv", 300_000_000u64), ("nul.csv", 200_000_000)] {
        let path = t.path().join(name);
        std::fs::File::create(&path).unwrap().set_len(bytes).unwrap();
        let start = Instant::now();
        let o = bin()
            .args(["evaluate", "--design", "w", "--road", path.to_str().unwrap()])
            .stdout(Stdio::null())
            .output()
            .unwrap();
        assert!(start.elapsed() < Duration::from_secs(5), "{name}: {:?}", start.elapsed());
        assert_eq!(o.status.code(), Some(2));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.len() < 400 && err.lines().count() == 1, "{name}: {} bytes", err.len());
    }
}

/// A spreadsheet on Windows writes CRLF: a front, a points file and a designs file with
/// CRLF line ends read as they are.
#[test]
fn crlf_files_read_as_they_are() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("d");
    let a = sa_tf(&out);
    run_ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
    for f in ["fronts/SA-TF.csv", "points.csv", "history/SA-TF.csv", "modes.csv"] {
        let p = out.join(f);
        let text = std::fs::read_to_string(&p).unwrap().replace('\n', "\r\n");
        std::fs::write(&p, text).unwrap();
    }
    run_ok(&["report", out.to_str().unwrap()]);
    let front = out.join("fronts/SA-TF.csv");
    let o = run_ok(&["evaluate", "--designs", front.to_str().unwrap(), "--format", "csv"]);
    assert!(String::from_utf8_lossy(&o.stdout).lines().count() > 1);
}

/// Regression: `report` accepted a study whose files disagree with each other.
#[test]
fn a_report_refuses_files_that_disagree() {
    let t = tempfile::tempdir().unwrap();
    let good = t.path().join("good");
    let a = sa_tf(&good);
    run_ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let copy = |name: &str| {
        let d = t.path().join(name);
        let o = std::process::Command::new("cp").arg("-a").arg(&good).arg(&d).status().unwrap();
        assert!(o.success());
        d
    };
    let edit = |d: &Path, file: &str, f: &dyn Fn(String) -> String| {
        let p = d.join(file);
        let text = std::fs::read_to_string(&p).unwrap();
        std::fs::write(&p, f(text)).unwrap();
    };
    let mut cases: Vec<(PathBuf, &str)> = Vec::new();
    // front_size against the front file.
    let d = copy("size");
    edit(&d, "summary.json", &|s| s.replacen("\"front_size\": ", "\"front_size\": 1", 1));
    cases.push((d, "front_size"));
    // A point's design moved off its front.
    let d = copy("point");
    edit(&d, "points.csv", &|s| {
        let mut lines: Vec<String> = s.lines().map(String::from).collect();
        let cells: Vec<String> = lines[1].split(',').map(String::from).collect();
        let k = cells.len() - 12; // the first design variable (k_front), six before the metrics
        let mut cells = cells;
        cells[k] = (cells[k].parse::<f64>().unwrap() + 1.0).to_string();
        lines[1] = cells.join(",");
        lines.join("\n") + "\n"
    });
    cases.push((d, "no row of"));
    // A front design outside the study's bounds.
    let d = copy("bounds");
    edit(&d, "fronts/SA-TF.csv", &|s| {
        let mut lines: Vec<String> = s.lines().map(String::from).collect();
        let rest = lines[1].split_once(',').unwrap().1.to_string();
        lines[1] = format!("1000.0,{rest}");
        lines.join("\n") + "\n"
    });
    cases.push((d, "outside the study's bounds"));
    // A front file that is a symbolic link (to a copy of itself).
    let d = copy("link");
    let front = d.join("fronts/SA-TF.csv");
    std::fs::rename(&front, t.path().join("elsewhere.csv")).unwrap();
    std::os::unix::fs::symlink(t.path().join("elsewhere.csv"), &front).unwrap();
    cases.push((d, "symbolic link"));
    // A negative natural frequency.
    let d = copy("modes");
    edit(&d, "modes.csv", &|s| {
        let mut lines: Vec<String> = s.lines().map(String::from).collect();
        let mut cells: Vec<String> = lines[1].split(',').map(String::from).collect();
        cells[2] = "-1.5".into();
        lines[1] = cells.join(",");
        lines.join("\n") + "\n"
    });
    cases.push((d, "negative"));
    let mut failures = Vec::new();
    for (d, says) in &cases {
        let before = snapshot(d);
        let o = bin().args(["report", d.to_str().unwrap()]).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        if o.status.code() != Some(2) || !err.contains(says) || snapshot(d) != before {
            failures.push(format!("{}: exit {:?}: {}", d.display(), o.status.code(), err.trim()));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
