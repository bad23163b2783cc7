//! Behaviour of the `suspopt` binary: real runs in temporary directories.

use std::path::{Path, PathBuf};
use std::process::Output;

mod common;

use common::bin;

fn run(args: &[&str], dir: &Path) -> Output {
    bin().args(args).current_dir(dir).output().expect("suspopt runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Runs a command that must fail on bad input: exit 2, one error line naming `needle`,
/// and no output file.
fn assert_input_error(args: &[&str], dir: &Path, needle: &str) {
    let o = run(args, dir);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(err.contains(needle), "{args:?}: {err:?} does not name {needle:?}");
    assert_eq!(err.trim().lines().count(), 1, "one error line: {err:?}");
    assert!(!dir.join("out.csv").exists(), "{args:?} wrote an output file");
}

#[test]
fn evaluate_w_prints_the_paper_table_4_values() {
    let t = tempfile::tempdir().unwrap();
    let o = run(&["evaluate", "--design", "w", "--format", "json"], t.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let m = &v["results"][0]["metrics"];
    for (code, want) in [
        ("SA", 5.2355),
        ("PA", 2.9660),
        ("RA", 5.4177),
        ("TF", 39246.0),
        ("TV", 6.4802),
        ("SD", 0.1758),
    ] {
        let got = m[code].as_f64().unwrap();
        assert!((got / want - 1.0).abs() < 0.005, "{code}: {got} vs {want}");
    }
}

#[test]
fn batch_evaluation_keeps_input_order_and_matches_single_runs() {
    let t = tempfile::tempdir().unwrap();
    let rows = [
        "96861,52310,2460,2281,98935,615",
        "75000,32000,875,875,90000,400",
        "100000,70000,3000,3000,120000,900",
        "80000,45000,1500,2500,95000,700",
    ];
    let csv = format!("k_front,k_rear,c_front,c_rear,k_seat,c_seat\n{}\n", rows.join("\n"));
    write(t.path(), "d.csv", &csv);
    let o = run(&["evaluate", "--designs", "d.csv", "--format", "csv", "--threads", "2"], t.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "k_front,k_rear,c_front,c_rear,k_seat,c_seat,SA,PA,RA,TF,TV,SD,BA");
    assert_eq!(lines.len(), 5);
    for (row, line) in rows.iter().zip(&lines[1..]) {
        let x: Vec<&str> = row.split(',').collect();
        let args = [
            "evaluate",
            "--k-front",
            x[0],
            "--k-rear",
            x[1],
            "--c-front",
            x[2],
            "--c-rear",
            x[3],
            "--k-seat",
            x[4],
            "--c-seat",
            x[5],
            "--format",
            "csv",
        ];
        let single = stdout(&run(&args, t.path()));
        assert_eq!(single.lines().nth(1).unwrap(), *line);
    }
}

#[test]
fn simulate_writes_every_column_and_settles() {
    let t = tempfile::tempdir().unwrap();
    let o = run(
        &["simulate", "--design", "w", "--road", "step", "--out", "out.csv", "--sample", "0.002"],
        t.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(t.path().join("out.csv")).unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("# suspopt"));
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    // time, 8 coordinates, 4 road inputs, SA PA RA, 12 wheel outputs, BA.
    assert_eq!(header.len(), 1 + 8 + 4 + 3 + 12 + 1);
    assert_eq!(&header[..3], &["time", "z", "theta"]);
    let rows: Vec<Vec<f64>> =
        lines.map(|l| l.split(',').map(|c| c.parse().unwrap()).collect()).collect();
    // Seat acceleration peak in the file is the evaluated SA to within sampling.
    let sa = rows.iter().map(|r| r[13].abs()).fold(0.0, f64::max);
    assert!((sa / ride::W_STEP_REGRESSION.SA - 1.0).abs() < 2e-3, "{sa}");
    // The road column of wheel 1 is the 5 cm step.
    assert_eq!(rows.last().unwrap()[9], 0.05);
}

#[test]
fn modes_table_lists_eight_labelled_modes() {
    let t = tempfile::tempdir().unwrap();
    let o = run(&["modes", "--design", "w", "--format", "csv"], t.path());
    assert!(o.status.success());
    let out = stdout(&o);
    assert_eq!(out.lines().count(), 9);
    assert!(out.contains("seat,5.17") && out.contains("heave,1.28"), "{out}");
}

#[test]
fn default_config_round_trips_through_a_file() {
    let t = tempfile::tempdir().unwrap();
    let text = stdout(&run(&["config", "--default"], t.path()));
    write(t.path(), "c.toml", &text);
    let a = stdout(&run(
        &["evaluate", "--design", "w", "--config", "c.toml", "--format", "csv"],
        t.path(),
    ));
    let b = stdout(&run(&["evaluate", "--design", "w", "--format", "csv"], t.path()));
    assert_eq!(a, b);
}

#[test]
fn bad_input_is_one_clear_error_with_exit_code_2_and_no_output() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path();
    let sim = |extra: &[&str]| {
        let mut v = vec!["simulate", "--out", "out.csv"];
        v.extend_from_slice(extra);
        v.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    let check = |args: Vec<String>, needle: &str| {
        let a: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
        assert_input_error(&a, d, needle);
    };
    write(d, "unknown.toml", "[vehicle]\nsprung_mas = 2000.0\n");
    check(sim(&["--design", "w", "--config", "unknown.toml"]), "sprung_mas");
    write(d, "mass.toml", "[vehicle]\nsprung_mass = 0.0\n");
    check(sim(&["--design", "w", "--config", "mass.toml"]), "vehicle.sprung_mass = 0");
    write(d, "inertia.toml", "[vehicle]\nroll_inertia = -3.0\n");
    check(sim(&["--design", "w", "--config", "inertia.toml"]), "vehicle.roll_inertia = -3");
    write(d, "nan.toml", "[vehicle]\ntyre_stiffness = nan\n");
    check(sim(&["--design", "w", "--config", "nan.toml"]), "vehicle.tyre_stiffness = NaN");
    write(d, "ct.toml", "[vehicle]\ntyre_damping = 150.0\n");
    check(sim(&["--design", "w", "--config", "ct.toml", "--road", "step"]), "road.ramp_length");
    write(d, "bounds.toml", "[bounds]\nk_rear = { lower = 80000.0, upper = 70000.0 }\n");
    check(sim(&["--design", "w", "--config", "bounds.toml"]), "bounds.k_rear.lower = 80000");
    let w = [
        "--k-front",
        "96861",
        "--k-rear",
        "52310",
        "--c-front",
        "2460",
        "--c-rear",
        "2281",
        "--k-seat",
        "98935",
    ];
    let mut neg = w.to_vec();
    neg.extend(["--c-seat", "-615"]);
    check(sim(&neg), "'-615' for '--c-seat");
    let mut nan = w.to_vec();
    nan.extend(["--c-seat", "NaN"]);
    check(sim(&nan), "'NaN' for '--c-seat");
    let mut neg_k = w.to_vec();
    neg_k[1] = "-1";
    neg_k.extend(["--c-seat", "615"]);
    check(sim(&neg_k), "'-1' for '--k-front");
    check(sim(&w), "--c-seat is missing");
    // CSV designs: a missing field and a non-numeric one, named with their line.
    write(d, "missing.csv", "k_front,k_rear,c_front,c_rear,k_seat,c_seat\n96861,52310,2460,2281,98935,615\n96861,52310,,2281,98935,615\n");
    assert_input_error(
        &["evaluate", "--designs", "missing.csv"],
        d,
        "line 3: field c_front is missing",
    );
    write(
        d,
        "text.csv",
        "k_front,k_rear,c_front,c_rear,k_seat,c_seat\n96861,52310,2460,abc,98935,615\n",
    );
    assert_input_error(
        &["evaluate", "--designs", "text.csv"],
        d,
        "line 2: field c_rear = \"abc\" is not a number",
    );
    write(d, "header.csv", "k_front,k_rear,c_front,c_rear,k_seat\n1,2,3,4,5\n");
    assert_input_error(&["evaluate", "--designs", "header.csv"], d, "no column \"c_seat\"");
    // Road profiles.
    write(d, "road.csv", "distance,height\n0,0\n1,x\n");
    check(sim(&["--design", "w", "--road", "road.csv"]), "line 3: height = \"x\" is not a number");
    write(d, "back.csv", "distance,height\n0,0\n2,0.01\n1,0.0\n");
    check(sim(&["--design", "w", "--road", "back.csv"]), "increase strictly");
    check(sim(&["--design", "w", "--road", "nowhere"]), "expected step, bumps-low, bumps-high");
    check(sim(&["--design", "w", "--speed", "0"]), "'0' for '--speed");
    check(sim(&["--design", "q"]), "unknown design \"q\"");
}

/// Every subcommand's `--help` ends with example command lines, and `report` says what it
/// wrote (it used to print nothing when it succeeded).
#[test]
fn help_pages_end_with_examples_and_report_says_what_it_wrote() {
    for cmd in [
        "evaluate",
        "simulate",
        "modes",
        "road",
        "frf",
        "reproduce",
        "optimize",
        "report",
        "config",
    ] {
        let o = common::run_ok(&[cmd, "--help"]);
        let text = String::from_utf8_lossy(&o.stdout);
        let tail = text.trim_end().rsplit_once("Examples:").map(|(_, t)| t).unwrap_or("");
        assert!(
            tail.lines().any(|l| l.trim_start().starts_with(&format!("suspopt {cmd}"))),
            "{cmd} --help has no example at its end:\n{text}"
        );
    }
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("o");
    let o = out.to_str().unwrap();
    common::run_ok(&[
        "optimize",
        "--objectives",
        "SA,TF",
        "--pop",
        "8",
        "--generations",
        "2",
        "--quiet",
        "--out",
        o,
    ]);
    let r = common::run_ok(&["report", o]);
    let said = String::from_utf8_lossy(&r.stderr);
    assert_eq!(said.trim(), format!("wrote {}", out.join("report.html").display()));
}
