//! Models as data from the command line: every family evaluates, optimizes and reports with
//! its own codes and design variables; a study of any variables re-evaluates bit for bit;
//! every model-shaped bad input is one clear error.

use std::path::{Path, PathBuf};
use std::process::Output;

mod common;

use common::bin;

fn run(args: &[&str], dir: &Path) -> Output {
    bin().args(args).current_dir(dir).output().expect("suspopt runs")
}

fn ok(args: &[&str], dir: &Path) -> String {
    let o = run(args, dir);
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// The header and rows of CSV text (comment lines skipped).
fn table(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    (header, lines.map(|l| l.split(',').map(String::from).collect()).collect())
}

fn model(dir: &Path, family: &str) -> String {
    let name = format!("{family}.toml");
    write(dir, &name, &format!("[vehicle]\nmodel = \"{family}\"\n"));
    name
}

#[test]
fn every_family_evaluates_its_reference_design_with_its_own_codes() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path();
    for (family, header) in [
        ("quarter", "k,c,TF,TV,SD,BA"),
        ("half", "k_front,k_rear,c_front,c_rear,PA,TF,TV,SD,BA"),
        ("full", "k_front,k_rear,c_front,c_rear,PA,RA,TF,TV,SD,BA"),
        ("full-seat", "k_front,k_rear,c_front,c_rear,k_seat,c_seat,SA,PA,RA,TF,TV,SD,BA"),
    ] {
        let cfg = model(d, family);
        let out = ok(&["evaluate", "--config", &cfg, "--design", "w", "--format", "csv"], d);
        let (h, rows) = table(&out);
        assert_eq!(h.join(","), header, "{family}");
        let values: Vec<f64> = rows[0].iter().map(|c| c.parse().unwrap()).collect();
        assert!(values.iter().all(|v| v.is_finite() && *v > 0.0), "{family}: {values:?}");
        // On the ideal step the first wheel's tyre force jumps to k_t·h = 200 000 × 0.05 N
        // before the wheel moves: the quarter car's whole TF, whatever its design.
        if family == "quarter" {
            let tf = h.iter().position(|c| c == "TF").unwrap();
            assert_eq!(values[tf], 10_000.0);
        }
        let random = ok(
            &[
                "evaluate",
                "--config",
                &cfg,
                "--design",
                "w",
                "--road",
                "iso8608:C",
                "--format",
                "csv",
            ],
            d,
        );
        let (h, _) = table(&random);
        for code in ["av", "rms_TF", "aw_BA", "P_LO", "N_SD", "P_D"] {
            assert!(h.iter().any(|c| c == code), "{family}: no {code} in {h:?}");
        }
        assert_eq!(h.iter().any(|c| c == "aw_SA"), family == "full-seat", "{family}");
        // The other single-design commands take the family too.
        ok(&["modes", "--config", &cfg, "--design", "w"], d);
        let frf = format!("{family}-frf.csv");
        ok(&["frf", "--config", &cfg, "--design", "w", "--points", "5", "--out", &frf], d);
        let sim = format!("{family}-sim.csv");
        ok(
            &["simulate", "--config", &cfg, "--design", "w", "--road", "bumps-low", "--out", &sim],
            d,
        );
        let (h, _) = table(&std::fs::read_to_string(d.join(&sim)).unwrap());
        assert_eq!(h.last().unwrap(), "BA", "{family}: {h:?}");
    }
}

#[test]
fn set_changes_one_parameter_of_the_reference_design() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path();
    let cfg = model(d, "quarter");
    let w = ok(&["evaluate", "--config", &cfg, "--design", "w", "--format", "csv"], d);
    let with =
        ok(&["evaluate", "--config", &cfg, "--design", "w", "--set", "b=50", "--format", "csv"], d);
    let (_, a) = table(&w);
    let (_, b) = table(&with);
    assert_eq!(a[0][..2], b[0][..2], "k and c stay W's");
    assert_ne!(a[0][2..], b[0][2..], "an inerter changes the response");
    // --set on a design variable is that design.
    let k = ok(
        &["evaluate", "--config", &cfg, "--design", "w", "--set", "k=80000", "--format", "csv"],
        d,
    );
    assert_eq!(table(&k).1[0][0], "80000.0");
}

#[test]
fn a_study_of_any_variables_re_evaluates_bit_for_bit() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path();
    let cfg = write(
        d,
        "study.toml",
        "[design]\nvariables = [\"k_front\", \"c_front\", \"b_front\", \"tyre_stiffness\"]\n\n\
         [bounds]\ntyre_stiffness = { lower = 150000.0, upper = 250000.0 }\n",
    );
    let cfg = cfg.to_str().unwrap();
    ok(
        &[
            "optimize",
            "--config",
            cfg,
            "--objectives",
            "aw_SA,rms_TF",
            "--road",
            "iso8608:C",
            "--pop",
            "12",
            "--generations",
            "3",
            "--out",
            "out",
            "--quiet",
        ],
        d,
    );
    let front = d.join("out/fronts/aw_SA-rms_TF.csv");
    let (h, rows) = table(&std::fs::read_to_string(&front).unwrap());
    assert_eq!(h[..4].join(","), "k_front,c_front,b_front,tyre_stiffness");
    assert_eq!(h[4], "aw_SA");
    assert!(h.iter().any(|c| c == "P_LO"), "{h:?}");
    assert!(!rows.is_empty());
    for r in &rows {
        let k_t: f64 = r[3].parse().unwrap();
        assert!((150_000.0..=250_000.0).contains(&k_t), "{r:?}");
    }
    let front_s = front.to_str().unwrap();
    // The configuration names the variables ...
    let again = ok(
        &[
            "evaluate",
            "--config",
            cfg,
            "--designs",
            front_s,
            "--road",
            "iso8608:C",
            "--format",
            "csv",
        ],
        d,
    );
    let (h2, rows2) = table(&again);
    assert_eq!(h2, h[..h2.len()]);
    for (a, b) in rows.iter().zip(&rows2) {
        assert_eq!(a[..b.len()], b[..], "a front row re-evaluates to other bits");
    }
    // ... or --variables does, in any order: the same values under its columns.
    let reordered = ok(
        &[
            "evaluate",
            "--designs",
            front_s,
            "--road",
            "iso8608:C",
            "--format",
            "csv",
            "--variables",
            "tyre_stiffness,b_front,k_front,c_front",
        ],
        d,
    );
    let (h3, rows3) = table(&reordered);
    assert_eq!(h3[..4].join(","), "tyre_stiffness,b_front,k_front,c_front");
    for (a, b) in rows.iter().zip(&rows3) {
        assert_eq!([&a[3], &a[2], &a[0], &a[1]], [&b[0], &b[1], &b[2], &b[3]]);
        assert_eq!(a[4..b.len()], b[4..]);
    }
    // The points carry the same variables, and the report is written.
    let (ph, _) = table(&std::fs::read_to_string(d.join("out/points.csv")).unwrap());
    assert_eq!(ph[4..8].join(","), "k_front,c_front,b_front,tyre_stiffness");
    assert!(d.join("out/report.html").is_file());
}

#[test]
fn a_quarter_car_study_writes_its_own_columns_and_modes() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path();
    let cfg = model(d, "quarter");
    ok(
        &[
            "optimize",
            "--config",
            &cfg,
            "--objectives",
            "BA,SD",
            "--road",
            "bumps-low",
            "--pop",
            "8",
            "--generations",
            "2",
            "--out",
            "q",
            "--quiet",
        ],
        d,
    );
    let (h, _) = table(&std::fs::read_to_string(d.join("q/fronts/BA-SD.csv")).unwrap());
    assert_eq!(h.join(","), "k,c,TF,TV,SD,BA");
    let modes = std::fs::read_to_string(d.join("q/modes.csv")).unwrap();
    let w: Vec<&str> = modes.lines().filter(|l| l.starts_with("W,")).collect();
    assert_eq!(w.len(), 2, "the quarter car has two modes: {modes}");
    assert!(d.join("q/report.html").is_file());
}

#[test]
fn model_shaped_bad_input_is_one_line_exit_2_and_nothing_written() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path();
    write(d, "van.toml", "[vehicle]\nmodel = \"van\"\n");
    write(d, "seat.toml", "[vehicle]\nmodel = \"quarter\"\n\n[suspension]\nk_seat = 1.0e5\n");
    write(d, "arb.toml", "[vehicle]\nmodel = \"half\"\n\n[suspension]\nk_arb_front = 1000.0\n");
    write(d, "neg.toml", "[suspension]\nb_front = -1.0\n");
    write(d, "rattle.toml", "[vehicle]\nrattle_space = 0.0\n");
    write(d, "q.toml", "[vehicle]\nmodel = \"quarter\"\n");
    write(d, "two.csv", "k_front,c_front\n80000,1500\n");
    write(d, "extra.csv", "k_front,c_front,k_rear\n80000,1500,50000\n");
    write(d, "sm.toml", "[[scenario]]\nname = \"a\"\nvehicle = { model = \"banana\" }\n");
    write(d, "sv.toml", "[[scenario]]\nname = \"a\"\nvehicle = { sprung_mass = -1.0 }\n");
    write(d, "p2.csv", "distance,left,right\n0,0,0\n10,0.01,0.02\n");
    write(
        d,
        "qc.toml",
        "[vehicle]\nmodel = \"quarter\"\n[road]\nkind = \"iso8608\"\nclass = \"C\"\ncoherence = \"identical\"\n",
    );
    write(
        d,
        "qb.toml",
        "[vehicle]\nmodel = \"quarter\"\n[bounds]\nb = { lower = 400.0, upper = 100.0 }\n",
    );
    write(d, "six.csv", "k_front,k_rear,c_front,c_rear,k_seat,c_seat\n8e4,5e4,2e3,2e3,9e4,600\n");
    write(d, "h.toml", "[vehicle]\nmodel = \"half\"\n");
    write(
        d,
        "qi.toml",
        "[vehicle]\nmodel = \"quarter\"\n[road]\nkind = \"iso8608\"\nclass = \"C\"\ncoherence = \"isotropic\"\n",
    );
    write(
        d,
        "qf.toml",
        "[vehicle]\nmodel = \"quarter\"\n[road]\nkind = \"profile\"\nfile = \"p2.csv\"\n",
    );
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["evaluate", "--config", "van.toml", "--design", "w"],
            &["vehicle.model", "unknown model", "quarter, half, full, full-seat"],
        ),
        (
            &["evaluate", "--config", "seat.toml", "--design", "w"],
            &["suspension.k_seat", "model quarter", "k, c, b"],
        ),
        (
            &["evaluate", "--config", "arb.toml", "--design", "w"],
            &["suspension.k_arb_front", "model half"],
        ),
        (&["evaluate", "--config", "neg.toml", "--design", "w"], &["suspension.b_front", "-1"]),
        (&["evaluate", "--config", "rattle.toml", "--design", "w"], &["vehicle.rattle_space", "0"]),
        (&["evaluate", "--design", "w", "--set", "b_front=-1"], &["b_front", "-1"]),
        (&["evaluate", "--design", "w", "--set", "k=1"], &["--set", "model full-seat", "k_front"]),
        (&["evaluate", "--design", "w", "--set", "k_front"], &["--set", "KEY=VALUE"]),
        (&["evaluate", "--designs", "two.csv"], &["two.csv", "no column", "k_rear"]),
        (
            &["evaluate", "--designs", "extra.csv", "--variables", "k_front,c_front"],
            &["extra.csv", "k_rear", "not a design variable"],
        ),
        (
            &[
                "evaluate",
                "--config",
                "q.toml",
                "--design",
                "w",
                "--road",
                "iso8608:C",
                "--coherence",
                "identical",
            ],
            &["--coherence", "model quarter"],
        ),
        (
            &["optimize", "--variables", "k_front,sprung_mass", "--out", "o"],
            &["bounds.sprung_mass", "no default bounds"],
        ),
        (
            &["optimize", "--variables", "k_front,k_front", "--out", "o"],
            &["k_front", "listed twice"],
        ),
        (
            &["optimize", "--variables", "k_front,k_seat2", "--out", "o"],
            &["k_seat2", "model full-seat"],
        ),
        (
            &["optimize", "--config", "q.toml", "--objectives", "SA,TF", "--out", "o"],
            &["SA", "model quarter", "BA"],
        ),
        (
            &["optimize", "--config", "q.toml", "--objectives", "SNC,TF", "--out", "o"],
            &["SNC", "model quarter"],
        ),
        (&["optimize", "--objectives", "P_LO,BA", "--out", "o"], &["P_LO", "random road"]),
        (&["reproduce", "--config", "q.toml", "--out", "o"], &["reproduce", "quarter"]),
        // Found by a hostile sweep of these inputs:
        (
            &["evaluate", "--config", "sm.toml", "--design", "w"],
            &["scenario[0]", "vehicle.model", "keeps the study's model"],
        ),
        (
            &["evaluate", "--config", "sv.toml", "--design", "w"],
            &["scenario[0] (\"a\").vehicle.sprung_mass", "-1"],
        ),
        (
            &["evaluate", "--config", "q.toml", "--design", "w", "--road", "p2.csv"],
            &["two-track profile", "model quarter drives one track"],
        ),
        (
            &["evaluate", "--config", "qc.toml", "--design", "w"],
            &["road.coherence", "model quarter"],
        ),
        (&["evaluate", "--design", "w", "--set", "k_front =9e4"], &["--set", "\"k_front \""]),
        (
            &["evaluate", "--design", "w", "--set", "k_front=9e4", "--set", "k_front=8e4"],
            &["k_front is set twice"],
        ),
        (
            &["evaluate", "--config", "qb.toml", "--design", "w"],
            &["bounds.b.lower = 400", "bounds.b.upper = 100"],
        ),
        (
            &["evaluate", "--config", "q.toml", "--k-front", "80000"],
            &["six variables", "model quarter", "--set"],
        ),
        (
            &["evaluate", "--config", "h.toml", "--designs", "six.csv"],
            &["six.csv", "k_seat", "another model", "model half"],
        ),
        (
            &["evaluate", "--designs", "six.csv", "--set", "k_front=9e4"],
            &["--set k_front", "design variable"],
        ),
        (
            &["evaluate", "--design", "w", "--variables", "k_front", "--variables", "c_front"],
            &["--variables", "multiple times"],
        ),
        (
            &["evaluate", "--design", "w", "--variables", "k_front, c_front"],
            &["--variables", "\" c_front\""],
        ),
        (
            &["evaluate", "--config", "qi.toml", "--design", "w"],
            &["line 6: road.coherence", "model quarter"],
        ),
        (
            &["evaluate", "--config", "qf.toml", "--design", "w"],
            &["road.file", "p2.csv", "one track"],
        ),
        (&["frf", "--config", "qf.toml", "--design", "w", "--out", "o"], &["p2.csv", "one track"]),
        (&["optimize", "--config", "qf.toml", "--out", "o"], &["road.file = p2.csv", "one track"]),
        (
            &["optimize", "--config", "q.toml", "--road", "p2.csv", "--out", "o"],
            &["--road p2.csv", "one track"],
        ),
        (&["evaluate", "--config", "q.toml"], &["no design", "model quarter"]),
    ];
    for (args, needles) in cases {
        let o = run(args, d);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: one error line: {err:?}");
        for n in *needles {
            assert!(err.contains(n), "{args:?}: {err:?} does not name {n:?}");
        }
        assert!(o.stdout.is_empty(), "{args:?} printed {:?}", String::from_utf8_lossy(&o.stdout));
        assert!(!d.join("o").exists(), "{args:?} created its --out directory");
        if args.iter().any(|a| a.starts_with('q')) {
            assert!(
                !err.contains("--k-seat"),
                "{args:?}: a quarter car is not told of seats: {err}"
            );
        }
    }
}

#[test]
fn static_loads_carry_the_weight_and_compress_the_springs() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path();
    let q = model(d, "quarter");
    let out = ok(&["evaluate", "--config", &q, "--design", "w", "--static", "--format", "csv"], d);
    let (h, rows) = table(&out);
    let col =
        |name: &str| -> f64 { rows[0][h.iter().position(|c| c == name).unwrap()].parse().unwrap() };
    // The quarter car's tyre carries body and wheel; its spring, the body alone.
    let (ms, mu, g, k) = (2160.0 * 1.156 / (2.0 * 2.68), 85.0, 9.81, 96_861.0);
    assert!((col("F_s1") / ((ms + mu) * g) - 1.0).abs() < 1e-12, "{}", col("F_s1"));
    assert!((col("delta_s1") / (-ms * g / k) - 1.0).abs() < 1e-12, "{}", col("delta_s1"));
    // The paper's car: the four tyres carry its whole weight.
    let out = ok(&["evaluate", "--design", "w", "--static", "--format", "csv"], d);
    let (h, rows) = table(&out);
    let total: f64 = (1..=4)
        .map(|i| {
            rows[0][h.iter().position(|c| *c == format!("F_s{i}")).unwrap()].parse::<f64>().unwrap()
        })
        .sum();
    let weight = (2160.0 + 100.0 + 2.0 * 85.0 + 2.0 * 60.0) * g;
    assert!((total / weight - 1.0).abs() < 1e-12, "{total} vs {weight}");
}

#[test]
fn a_random_road_study_reports_road_holding_against_w_and_speed() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path();
    let q = model(d, "quarter");
    ok(
        &[
            "optimize",
            "--config",
            &q,
            "--objectives",
            "aw_BA,P_LO",
            "--road",
            "iso8608:D",
            "--constraint",
            "N_SD<=0.01",
            "--pop",
            "12",
            "--generations",
            "3",
            "--out",
            "h",
            "--quiet",
        ],
        d,
    );
    let t8 = std::fs::read_to_string(d.join("h/table8.md")).unwrap();
    assert!(t8.contains("| P_LO [1] | N_SD [1/s] | P_D [W] |") && t8.contains("|  | W |"), "{t8}");
    assert!(d.join("h/figures/lift-off.svg").is_file());
    // A car without a seat is judged by its body, and its figures say so.
    let body = std::fs::read_to_string(d.join("h/figures/body-transmissibility.svg")).unwrap();
    assert!(body.contains("Body heave transmissibility") && !body.contains("Seat"));
    assert!(d.join("h/figures/weighted-body-psd.svg").is_file());
    let html = std::fs::read_to_string(d.join("h/report.html")).unwrap();
    assert!(html.contains("id=\"table8\"") && html.contains("lift-off.svg"));
    let (h, rows) = table(&std::fs::read_to_string(d.join("h/responses/lift_off.csv")).unwrap());
    assert_eq!(h, ["speed_m_s", "Z_P_LO", "W_P_LO"]);
    assert_eq!(rows.len(), 31);
    // W's P_LO at 20 m/s is what evaluate prints for W on class D, and it rises with speed.
    let w: Vec<f64> = rows.iter().map(|r| r[2].parse().unwrap()).collect();
    assert!(w.windows(2).all(|p| p[1] > p[0]), "{w:?}");
    let e = ok(
        &["evaluate", "--config", &q, "--design", "w", "--road", "iso8608:D", "--format", "csv"],
        d,
    );
    let (eh, er) = table(&e);
    let p_lo: f64 = er[0][eh.iter().position(|c| c == "P_LO").unwrap()].parse().unwrap();
    assert!((w[10] / p_lo - 1.0).abs() < 1e-12, "{} vs {p_lo}", w[10]);
    // The constraint holds on the front.
    let (fh, fr) = table(&std::fs::read_to_string(d.join("h/fronts/aw_BA-P_LO.csv")).unwrap());
    let n_sd = fh.iter().position(|c| c == "N_SD").unwrap();
    assert!(fr.iter().all(|r| r[n_sd].parse::<f64>().unwrap() <= 0.01));
}
