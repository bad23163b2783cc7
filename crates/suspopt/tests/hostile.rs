//! Hostile input: hundreds of bad flags, configuration values, files and directories driven
//! through the binary. Every one must end within 10 s with exit code 2 and one line
//! `error: …` that names the field (or file) at fault, without a panic or an abort, and
//! without writing anything.

use std::path::Path;
use std::time::{Duration, Instant};

mod common;
#[path = "hostile/dirs.rs"]
mod dirs;
#[path = "hostile/findings.rs"]
mod findings;
#[path = "hostile/random.rs"]
mod random;
use common::{bin, run_ok, snapshot};

/// One bad input: the arguments, the files to create first (name, content), and a fragment
/// the error line must contain.
struct Case {
    name: String,
    args: Vec<String>,
    files: Vec<(String, Vec<u8>)>,
    expect: String,
}

fn case(name: &str, args: &[&str], files: &[(&str, &str)], expect: &str) -> Case {
    Case {
        name: name.into(),
        args: args.iter().map(|s| s.to_string()).collect(),
        files: files.iter().map(|(n, c)| (n.to_string(), c.as_bytes().to_vec())).collect(),
        expect: expect.into(),
    }
}

/// Runs one case in `dir` (which holds its files); `None` if it kept the contract, else
/// what went wrong.
fn check(c: &Case, dir: &Path) -> Option<String> {
    let before = snapshot(dir);
    let start = Instant::now();
    let mut child = bin()
        .args(&c.args)
        .current_dir(dir)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if start.elapsed() > Duration::from_secs(10) {
            let _ = child.kill();
            let _ = child.wait();
            return Some("ran over 10 s".into());
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    let lines: Vec<&str> = err.lines().collect();
    let problem = if o.status.code() != Some(2) {
        Some(format!("exit {:?}", o.status.code()))
    } else if err.contains("panicked") || lines.len() != 1 {
        Some(format!("{} lines", lines.len()))
    } else if !lines[0].starts_with("error: ") || !lines[0].contains(&c.expect) {
        Some(format!("the line does not name {:?}", c.expect))
    } else if snapshot(dir) != before {
        Some("it wrote or changed files".into())
    } else {
        None
    };
    problem.map(|p| format!("{}: {p}: {:?}\n    stderr: {}", c.name, c.args, err.trim()))
}

/// Runs every case, four at a time, each in its own directory under `root`; returns the
/// failures.
fn run_all(cases: Vec<Case>, root: &Path) -> Vec<String> {
    let cases = std::sync::Mutex::new(cases.into_iter().enumerate().collect::<Vec<_>>());
    let failures = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..4 {
            s.spawn(|| loop {
                let Some((k, c)) = cases.lock().unwrap().pop() else { break };
                let dir = root.join(format!("case{k}"));
                std::fs::create_dir_all(&dir).unwrap();
                for (name, content) in &c.files {
                    let p = dir.join(name);
                    std::fs::create_dir_all(p.parent().unwrap()).unwrap();
                    std::fs::write(p, content).unwrap();
                }
                if let Some(f) = check(&c, &dir) {
                    failures.lock().unwrap().push(f);
                }
            });
        }
    });
    failures.into_inner().unwrap()
}

const VEHICLE_KEYS: [&str; 13] = [
    "track_width",
    "cg_to_front_axle",
    "cg_to_rear_axle",
    "sprung_mass",
    "pitch_inertia",
    "roll_inertia",
    "seat_mass",
    "front_wheel_mass",
    "rear_wheel_mass",
    "tyre_stiffness",
    "tyre_damping",
    "seat_lateral_offset",
    "seat_longitudinal_offset",
];
const VARIABLES: [&str; 6] = ["k_front", "k_rear", "c_front", "c_rear", "k_seat", "c_seat"];

/// Bad TOML values of a number key, each with whether it is bad for every key (some keys
/// accept 0 or negatives).
const BAD_NUMBERS: [&str; 8] = ["nan", "inf", "-inf", "1e300", "1e-300", "'abc'", "true", "[1.0]"];

fn config_cases() -> Vec<Case> {
    let mut out = Vec::new();
    let evaluate = ["evaluate", "--design", "w", "--config", "c.toml"];
    for key in VEHICLE_KEYS {
        for v in BAD_NUMBERS {
            // Offsets may be 0 or negative, and tyre damping 0: 1e-300 is fine for them.
            if v == "1e-300" && (key.contains("offset") || key == "tyre_damping") {
                continue;
            }
            let text = format!("[vehicle]\n{key} = {v}\n");
            out.push(Case {
                name: format!("vehicle.{key} = {v}"),
                args: evaluate.iter().map(|s| s.to_string()).collect(),
                files: vec![("c.toml".into(), text.into_bytes())],
                expect: key.into(),
            });
        }
        if !key.contains("offset") && key != "tyre_damping" {
            for v in ["0.0", "-1.0"] {
                let text = format!("[vehicle]\n{key} = {v}\n");
                out.push(Case {
                    name: format!("vehicle.{key} = {v}"),
                    args: evaluate.iter().map(|s| s.to_string()).collect(),
                    files: vec![("c.toml".into(), text.into_bytes())],
                    expect: key.into(),
                });
            }
        }
    }
    for var in VARIABLES {
        for (what, bound) in [
            ("lower above upper", "{ lower = 3000.0, upper = 1000.0 }".to_string()),
            ("lower NaN", "{ lower = nan }".into()),
            ("upper 1e300", "{ upper = 1e300 }".into()),
            ("lower negative", "{ lower = -1.0 }".into()),
            ("lower text", "{ lower = 'x' }".into()),
            ("unknown key", "{ low = 1.0 }".into()),
            ("not a table", "5.0".into()),
        ] {
            let text = format!("[bounds]\n{var} = {bound}\n");
            out.push(Case {
                name: format!("bounds.{var}: {what}"),
                args: ["optimize", "--out", "o", "--config", "c.toml"]
                    .iter()
                    .map(|s| s.to_string())
                    .collect(),
                files: vec![("c.toml".into(), text.into_bytes())],
                expect: var.into(),
            });
        }
    }
    let road = |name: &str, text: &str, expect: &str| {
        case(name, &evaluate, &[("c.toml", &format!("[road]\n{text}\n"))], expect)
    };
    for (name, text, expect) in [
        ("unknown kind", "kind = 'pothole'", "pothole"),
        ("speed 0", "speed = 0.0", "speed"),
        ("speed 1e-300", "speed = 1e-300", "speed"),
        ("speed nan", "speed = nan", "speed"),
        ("speed text", "speed = 'fast'", "speed"),
        ("height 1e300", "height = 1e300", "height"),
        ("height nan", "height = nan", "height"),
        ("ramp 1e300", "ramp_length = 1e300", "ramp_length"),
        ("ramp negative", "ramp_length = -1.0", "ramp_length"),
        ("bumps wavelength 1e-9", "kind = 'bumps'\nwavelength = 1e-9", "wavelength"),
        ("bumps wavelength 1e9", "kind = 'bumps'\nwavelength = 1e9", "wavelength"),
        ("bumps count 0", "kind = 'bumps'\ncount = 0", "count"),
        ("bumps count 1e9", "kind = 'bumps'\ncount = 1000000000", "count"),
        ("bumps count negative", "kind = 'bumps'\ncount = -2", "count"),
        ("bumps count fractional", "kind = 'bumps'\ncount = 2.5", "count"),
        ("profile without points", "kind = 'profile'", "road"),
        ("profile one point", "kind = 'profile'\npoints = [[0.0, 0.0]]", "points"),
        ("profile unsorted", "kind = 'profile'\npoints = [[1.0, 0.0], [0.0, 0.1]]", "distance"),
        ("profile duplicate", "kind = 'profile'\npoints = [[0.0, 0.0], [0.0, 0.1]]", "distance"),
        ("profile nan", "kind = 'profile'\npoints = [[0.0, 0.0], [1.0, nan]]", "points"),
        ("profile triple", "kind = 'profile'\npoints = [[0.0, 0.0, 1.0]]", "points"),
        ("profile missing file", "kind = 'profile'\nfile = 'none.csv'", "none.csv"),
        (
            "ideal step with tyre damping",
            "ramp_length = 0.0\n[vehicle]\ntyre_damping = 100.0",
            "ramp_length",
        ),
        ("unknown key", "bumpiness = 3.0", "bumpiness"),
    ] {
        out.push(road(name, text, expect));
    }
    let study = |name: &str, text: &str, expect: &str| {
        case(
            name,
            &["reproduce", "--out", "o", "--config", "c.toml"],
            &[("c.toml", &format!("[study]\n{text}\n"))],
            expect,
        )
    };
    for (name, text, expect) in [
        ("population 0", "population = 0", "population"),
        ("population 3", "population = 3", "population"),
        ("population 2^31", "population = 2147483648", "population"),
        ("population 10001", "population = 10001", "population"),
        ("population -5", "population = -5", "population"),
        ("population 1e30", "population = 1000000000000000000000000000000", "line 2"),
        ("population text", "population = 'many'", "population"),
        ("generations 0", "generations = 0", "generations"),
        ("generations 1e11", "generations = 100000000000", "generations"),
        ("seed 2^64-1", "seed = 18446744073709551615", "line 2"),
        ("seed 2^53", "seed = 9007199254740992", "seed"),
        ("seed negative", "seed = -1", "seed"),
        ("scheme unknown", "scheme = 'genetic'", "scheme"),
        ("knee unknown", "knee = 'elbow'", "knee"),
        ("pairs empty", "pairs = []", "pairs"),
        ("pairs of one", "pairs = [['SA']]", "pairs"),
        ("pairs of three", "pairs = [['SA', 'TF', 'TV']]", "pairs"),
        ("pairs same", "pairs = [['SA', 'SA']]", "pairs"),
        ("pairs unknown", "pairs = [['SA', 'XX']]", "XX"),
        ("pairs missing a metric", "pairs = [['SA', 'TF']]", "pairs"),
        ("weights negative", "weights = { SA = -1.0 }", "weights"),
        ("weights nan", "weights = { TF = nan }", "weights"),
        ("weights all zero", "weights = { SA = 0.0, PA = 0.0, RA = 0.0 }", "weights"),
        ("weights unknown", "weights = { XY = 1.0 }", "XY"),
        ("unknown key", "populaton = 20", "populaton"),
    ] {
        out.push(study(name, text, expect));
    }
    for (name, text, expect) in [
        ("not TOML", "[vehicle\nsprung_mass = 1", "c.toml"),
        ("unknown section", "[wheels]\ncount = 4", "wheels"),
        ("duplicate key", "[vehicle]\nsprung_mass = 1.0\nsprung_mass = 2.0", "sprung_mass"),
    ] {
        out.push(case(name, &evaluate, &[("c.toml", text)], expect));
    }
    out
}

fn flag_cases() -> Vec<Case> {
    let mut out = Vec::new();
    for flag in ["--k-front", "--k-rear", "--c-front", "--c-rear", "--k-seat", "--c-seat"] {
        for v in ["nan", "inf", "-1", "0", "1e300", "1e-300", "abc", ""] {
            let mut args = vec!["evaluate"];
            for f in ["--k-front", "--k-rear", "--c-front", "--c-rear", "--k-seat", "--c-seat"] {
                args.push(f);
                args.push(if f == flag { v } else { "90000" });
            }
            // Every value is checked as it is parsed, by the flag's name.
            let expect = flag.to_string();
            out.push(Case {
                name: format!("{flag} {v:?}"),
                args: args.iter().map(|s| s.to_string()).collect(),
                files: vec![],
                expect,
            });
        }
    }
    let w = ["--design", "w"];
    let with_w = |cmd: &str, rest: &[&str]| -> Vec<String> {
        let mut a = vec![cmd.to_string()];
        a.extend(w.iter().map(|s| s.to_string()));
        a.extend(rest.iter().map(|s| s.to_string()));
        a
    };
    for (name, args, expect) in [
        ("no command", vec![], "command"),
        ("unknown command", vec!["frobnicate".to_string()], "frobnicate"),
        ("unknown flag", with_w("evaluate", &["--bogus"]), "--bogus"),
        ("unknown design", vec!["evaluate".into(), "--design".into(), "q".into()], "\"q\""),
        ("design and flags", with_w("evaluate", &["--k-front", "1000"]), "--design"),
        (
            "five of six flags",
            [
                "evaluate",
                "--k-front",
                "9e4",
                "--k-rear",
                "5e4",
                "--c-front",
                "2e3",
                "--c-rear",
                "2e3",
                "--k-seat",
                "1e5",
            ]
            .iter()
            .map(|s| s.to_string())
            .collect(),
            "--c-seat",
        ),
        ("format xml", with_w("evaluate", &["--format", "xml"]), "--format"),
        ("threads 0", with_w("evaluate", &["--threads", "0"]), "--threads"),
        ("threads 100000", with_w("evaluate", &["--threads", "100000"]), "--threads"),
        ("threads -1", with_w("evaluate", &["--threads", "-1"]), "-1"),
        ("speed 1e-300", with_w("evaluate", &["--speed", "1e-300"]), "speed"),
        ("speed -20", with_w("evaluate", &["--speed", "-20"]), "speed"),
        ("speed nan", with_w("evaluate", &["--speed", "nan"]), "speed"),
        ("road unknown", with_w("evaluate", &["--road", "cobbles"]), "cobbles"),
        (
            "simulate duration 1e9",
            with_w("simulate", &["--duration", "1e9", "--sample", "1", "--out", "s.csv"]),
            "--duration",
        ),
        (
            "simulate duration 1e19",
            with_w("simulate", &["--duration", "1e19", "--out", "s.csv"]),
            "--duration",
        ),
        (
            "simulate duration 1e20",
            with_w("simulate", &["--duration", "1e20", "--out", "s.csv"]),
            "--duration",
        ),
        (
            "simulate duration 0",
            with_w("simulate", &["--duration", "0", "--out", "s.csv"]),
            "--duration",
        ),
        (
            "simulate duration nan",
            with_w("simulate", &["--duration", "nan", "--out", "s.csv"]),
            "--duration",
        ),
        (
            "simulate sample 1e-20",
            with_w("simulate", &["--sample", "1e-20", "--out", "s.csv"]),
            "--sample",
        ),
        ("simulate sample 0", with_w("simulate", &["--sample", "0", "--out", "s.csv"]), "--sample"),
        (
            "simulate sample -1",
            with_w("simulate", &["--sample", "-1", "--out", "s.csv"]),
            "--sample",
        ),
        (
            "simulate sample inf",
            with_w("simulate", &["--sample", "inf", "--out", "s.csv"]),
            "--sample",
        ),
        ("simulate without --out", with_w("simulate", &[]), "--out"),
        (
            "optimize pop 2^31",
            vec![
                "optimize".into(),
                "--out".into(),
                "o".into(),
                "--pop".into(),
                "2147483648".into(),
            ],
            "--pop",
        ),
        (
            "optimize pop 3",
            vec!["optimize".into(), "--out".into(), "o".into(), "--pop".into(), "3".into()],
            "--pop",
        ),
        (
            "optimize generations 1e11",
            vec![
                "optimize".into(),
                "--out".into(),
                "o".into(),
                "--generations".into(),
                "100000000000".into(),
            ],
            "generations",
        ),
        (
            "optimize seed 2^64-1",
            vec![
                "optimize".into(),
                "--out".into(),
                "o".into(),
                "--seed".into(),
                "18446744073709551615".into(),
            ],
            "seed",
        ),
        (
            "optimize seed 2^64",
            vec![
                "optimize".into(),
                "--out".into(),
                "o".into(),
                "--seed".into(),
                "18446744073709551616".into(),
            ],
            "--seed",
        ),
        (
            "optimize threads 0",
            vec!["optimize".into(), "--out".into(), "o".into(), "--threads".into(), "0".into()],
            "--threads",
        ),
        (
            "optimize scheme",
            vec!["optimize".into(), "--out".into(), "o".into(), "--scheme".into(), "ga".into()],
            "--scheme",
        ),
        ("optimize without --out", vec!["optimize".into()], "--out"),
        (
            "reproduce pop -3",
            vec!["reproduce".into(), "--out".into(), "o".into(), "--pop".into(), "-3".into()],
            "-3",
        ),
        ("report missing dir", vec!["report".into(), "nowhere".into()], "nowhere"),
        ("report a file", vec!["report".into(), "f.txt".into()], "f.txt"),
        ("config without a choice", vec!["config".into()], "--default"),
    ] {
        let files: &[(&str, &str)] = if name == "report a file" { &[("f.txt", "x")] } else { &[] };
        out.push(Case {
            name: name.into(),
            args,
            files: files.iter().map(|(n, c)| (n.to_string(), c.as_bytes().to_vec())).collect(),
            expect: expect.into(),
        });
    }
    let opt = |name: &str, objectives: &str, constraint: Option<&str>, expect: &str| {
        let mut args = vec!["optimize", "--out", "o", "--objectives", objectives];
        if let Some(c) = constraint {
            args.push("--constraint");
            args.push(c);
        }
        case(name, &args, &[], expect)
    };
    for (name, objectives, constraint, expect) in [
        ("one objective", "SA", None, "objectives"),
        ("no objectives", "", None, "objective"),
        ("unknown objective", "SA,XX", None, "XX"),
        ("duplicate objective", "SA,SA", None, "SA"),
        ("lowercase junk", "sa;tf", None, "sa;tf"),
        ("SNC without scales", "SNC,SNS", None, "scales"),
        ("constraint without metric", "SA,TF", Some("<=0.2"), "<=0.2"),
        ("constraint without bound", "SA,TF", Some("SD<="), "SD<="),
        ("constraint nan", "SA,TF", Some("SD<=nan"), "nan"),
        ("constraint operator", "SA,TF", Some("SD=0.2"), "SD=0.2"),
        ("constraint unknown metric", "SA,TF", Some("XY<=1"), "XY"),
        ("constraint text", "SA,TF", Some("SD<=small"), "small"),
        ("constraint on an objective twice", "SA,TF", Some("SD<=0.2,TF<=1"), "SD<=0.2,TF<=1"),
    ] {
        out.push(opt(name, objectives, constraint, expect));
    }
    out
}

fn file_cases() -> Vec<Case> {
    let header = "k_front,k_rear,c_front,c_rear,k_seat,c_seat\n";
    let designs = |name: &str, text: &str, expect: &str| {
        case(name, &["evaluate", "--designs", "d.csv"], &[("d.csv", text)], expect)
    };
    let mut out = vec![
        case("designs /dev/zero", &["evaluate", "--designs", "/dev/zero"], &[], "/dev/zero"),
        case("designs a directory", &["evaluate", "--designs", "."], &[], "regular file"),
        case("designs missing", &["evaluate", "--designs", "none.csv"], &[], "none.csv"),
        designs("designs empty", "", "d.csv"),
        designs("designs header only", header, "no designs"),
        designs(
            "designs five columns",
            "k_front,k_rear,c_front,c_rear,k_seat\n1,2,3,4,5\n",
            "c_seat",
        ),
        designs("designs short row", &format!("{header}96861,52310,2460,2281,98935\n"), "d.csv"),
        designs(
            "designs NaN cell",
            &format!("{header}96861,52310,NaN,2281,98935,615\n"),
            "c_front",
        ),
        designs(
            "designs text cell",
            &format!("{header}96861,52310,soft,2281,98935,615\n"),
            "c_front",
        ),
        designs(
            "designs negative",
            &format!("{header}96861,52310,-2460,2281,98935,615\n"),
            "c_front",
        ),
        designs("designs 1e300", &format!("{header}1e300,52310,2460,2281,98935,615\n"), "k_front"),
        designs("designs binary", "\u{0}\u{1}\u{2}\u{ff}garbage", "d.csv"),
        case(
            "config /dev/zero",
            &["evaluate", "--design", "w", "--config", "/dev/zero"],
            &[],
            "/dev/zero",
        ),
        case(
            "config a directory",
            &["evaluate", "--design", "w", "--config", "."],
            &[],
            "regular file",
        ),
        case(
            "config missing",
            &["evaluate", "--design", "w", "--config", "none.toml"],
            &[],
            "none.toml",
        ),
    ];
    let mut bad_utf8 = case(
        "config not UTF-8",
        &["evaluate", "--design", "w", "--config", "c.toml"],
        &[],
        "UTF-8",
    );
    bad_utf8.files.push(("c.toml".into(), vec![b'#', 0xff, 0xfe, b'\n']));
    out.push(bad_utf8);
    let profile = |name: &str, text: &str, expect: &str| {
        case(name, &["evaluate", "--design", "w", "--road", "p.csv"], &[("p.csv", text)], expect)
    };
    for (name, text, expect) in [
        ("profile without header", "0,0\n1,0.1\n2,0\n", "header"),
        ("profile unknown header", "foo,bar\n0,0\n1,0.1\n", "header"),
        ("profile three columns", "distance,height,x\n0,0,1\n1,0.1,1\n", "header"),
        ("profile NaN", "distance,height\n0,0\n1,NaN\n", "height"),
        ("profile text", "distance,height\n0,0\n1,high\n", "height"),
        ("profile decreasing", "distance,height\n0,0\n2,0.1\n1,0\n", "distance"),
        ("profile one point", "distance,height\n0,0\n", "p.csv"),
        ("profile empty", "", "p.csv"),
        ("profile short row", "distance,height\n0,0\n1\n", "p.csv"),
        ("profile 1e300 height", "distance,height\n0,0\n1,1e300\n", "p.csv"),
    ] {
        out.push(profile(name, text, expect));
    }
    for (name, road) in [
        ("a flat step in a study", "[road]\nkind = 'step'\nheight = 0.0\n"),
        ("flat bumps in a study", "[road]\nkind = 'bumps'\nheight = 0.0\n"),
        (
            "a flat profile in a study",
            "[road]\nkind = 'profile'\npoints = [[0.0, 0.0], [1.0, 0.0]]\n",
        ),
    ] {
        out.push(case(
            name,
            &["optimize", "--out", "o", "--config", "c.toml"],
            &[("c.toml", road)],
            "height 0",
        ));
        out.push(case(
            &format!("{name} (reproduce)"),
            &["reproduce", "--out", "o", "--config", "c.toml"],
            &[("c.toml", road)],
            "height 0",
        ));
    }
    out.push(case(
        "SNC with all comfort weights 0",
        &["optimize", "--out", "o", "--objectives", "SNC,SNS", "--config", "c.toml"],
        &[(
            "c.toml",
            "[study]\nweights = { SA = 0.0, PA = 0.0, RA = 0.0 }\n[optimize]\nscales = { SA = 3.9, PA = 1.8, RA = 4.5, TF = 37000.0, TV = 4.3, SD = 0.11 }\n",
        )],
        "weights",
    ));
    out.push(case(
        "--out names a file",
        &["optimize", "--out", "f", "--pop", "8"],
        &[("f", "x")],
        "not a directory",
    ));
    out.push(case(
        "--out a foreign non-empty directory",
        &["optimize", "--out", "mine", "--pop", "8"],
        &[("mine/notes.txt", "keep")],
        "--force",
    ));
    out.push(case(
        "--resume into nothing",
        &["optimize", "--out", "o", "--resume"],
        &[],
        "--resume",
    ));
    out.push(case(
        "--resume into a foreign directory",
        &["optimize", "--out", "mine", "--resume"],
        &[("mine/notes.txt", "keep")],
        "--resume",
    ));
    out
}

#[test]
fn every_bad_flag_value_and_file_is_refused_in_one_line_with_nothing_written() {
    let t = tempfile::tempdir().unwrap();
    let cases: Vec<Case> = [
        config_cases(),
        flag_cases(),
        file_cases(),
        random::random_cases(),
        random::scenario_cases(),
        findings::finding_cases(),
    ]
    .into_iter()
    .flatten()
    .collect();
    let n = cases.len();
    assert!(n >= 300, "only {n} cases");
    let failures = run_all(cases, t.path());
    eprintln!("{n} hostile inputs, {} failures", failures.len());
    assert!(
        failures.is_empty(),
        "{} of {n} cases broke the contract:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

const SMALL: [&str; 6] = ["--pop", "8", "--generations", "10", "--quiet", "--threads"];

fn small_optimize(out: &Path) -> Vec<String> {
    let mut a: Vec<String> = ["optimize", "--objectives", "SA,TF", "--out", out.to_str().unwrap()]
        .iter()
        .map(|s| s.to_string())
        .collect();
    a.extend(SMALL.iter().map(|s| s.to_string()));
    a.push("2".into());
    a
}

/// Runs `args` on an existing directory and checks the contract against its snapshot.
fn refused_on(dir: &Path, args: &[String], expect: &str, name: &str) -> Option<String> {
    let c = Case { name: name.into(), args: args.to_vec(), files: vec![], expect: expect.into() };
    check(&c, dir.parent().unwrap())
}

#[test]
fn damaged_checkpoints_and_foreign_runs_are_refused_before_anything_is_written() {
    let t = tempfile::tempdir().unwrap();
    let good = t.path().join("good");
    let args = small_optimize(&good);
    run_ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let checkpoint = good.join("checkpoints").join("SA-TF.json");
    let text = std::fs::read_to_string(&checkpoint).unwrap();
    let (seal, body) = text.split_once('\n').unwrap();
    let v: serde_json::Value = serde_json::from_str(body).unwrap();
    // Each damage is written with its seal recomputed or not: a body edit under the old
    // seal is caught by the digest.
    let edits: Vec<(&str, serde_json::Value)> = vec![
        ("generation rewound", {
            let mut w = v.clone();
            w["state"]["nsga2"]["state"]["generation"] = serde_json::json!(3);
            w
        }),
        ("population cut to 3", {
            let mut w = v.clone();
            w["state"]["nsga2"]["state"]["population"].as_array_mut().unwrap().truncate(3);
            w
        }),
        ("bounds swapped", {
            let mut w = v.clone();
            let b = w["state"]["nsga2"]["state"]["bounds"][0].clone();
            w["state"]["nsga2"]["state"]["bounds"][0] = serde_json::json!([b[1], b[0]]);
            w
        }),
        ("random stream moved", {
            let mut w = v.clone();
            let rng = &mut w["state"]["nsga2"]["state"]["rng"];
            let word = rng["word_pos"].as_u64().unwrap_or(0) + 4;
            rng["word_pos"] = serde_json::json!(word);
            w
        }),
        ("population emptied", {
            let mut w = v.clone();
            w["state"]["nsga2"]["state"]["population"] = serde_json::json!([]);
            w
        }),
        ("a design with 5 values", {
            let mut w = v.clone();
            w["state"]["nsga2"]["state"]["population"][0]["x"].as_array_mut().unwrap().pop();
            w
        }),
    ];
    let mut failures = Vec::new();
    let mut n = 0;
    for (what, edited) in &edits {
        let body = serde_json::to_string(edited).unwrap();
        assert_ne!(body, serde_json::to_string(&v).unwrap(), "{what}: the edit changed nothing");
        std::fs::write(&checkpoint, format!("{seal}\n{body}")).unwrap();
        let mut resume = small_optimize(&good);
        resume.push("--resume".into());
        n += 1;
        failures.extend(refused_on(&good, &resume, "SA-TF.json", what));
    }
    for (what, content) in [
        ("seal removed", body.to_string()),
        ("truncated", text[..text.len() / 2].to_string()),
        ("emptied", String::new()),
        ("garbage", "\u{0}\u{1}{{{".to_string()),
    ] {
        std::fs::write(&checkpoint, content).unwrap();
        let mut resume = small_optimize(&good);
        resume.push("--resume".into());
        n += 1;
        failures.extend(refused_on(&good, &resume, "SA-TF.json", what));
    }
    std::fs::write(&checkpoint, &text).unwrap();

    // A front with a cell that is not a finite number is refused by report.
    let front = good.join("fronts").join("SA-TF.csv");
    let front_text = std::fs::read_to_string(&front).unwrap();
    let last = front_text.lines().last().unwrap().to_string();
    let cell = last.split(',').nth(7).unwrap().to_string();
    for bad in ["inf", "NaN", "abc", "-inf", "1e999", ""] {
        let edited = last.replacen(&cell, bad, 1);
        std::fs::write(&front, front_text.replace(&last, &edited)).unwrap();
        n += 1;
        let report = vec!["report".to_string(), good.to_str().unwrap().to_string()];
        failures.extend(refused_on(&good, &report, "SA-TF.csv", &format!("a front cell {bad:?}")));
    }
    std::fs::write(&front, &front_text).unwrap();

    // A reproduce directory is not resumed by optimize, nor reported while unfinished.
    let marker = good.join(".suspopt-study");
    let m = std::fs::read_to_string(&marker).unwrap();
    std::fs::write(&marker, m.replace("\"optimize\"", "\"reproduce\"")).unwrap();
    let mut resume = small_optimize(&good);
    resume.push("--resume".into());
    n += 1;
    failures.extend(refused_on(
        &good,
        &resume,
        "reproduce",
        "optimize --resume into a reproduce run",
    ));
    for (state, expect) in [("running", "did not finish"), ("failed", "failed")] {
        std::fs::write(&marker, m.replace("\"complete\"", &format!("\"{state}\""))).unwrap();
        n += 1;
        let report = vec!["report".to_string(), good.to_str().unwrap().to_string()];
        failures.extend(refused_on(&good, &report, expect, &format!("report of a {state} run")));
    }
    std::fs::write(&marker, &m).unwrap();

    // A second run while one holds the lock is refused, and so is a report.
    let lock = std::fs::OpenOptions::new().write(true).open(good.join(".suspopt-lock")).unwrap();
    lock.try_lock().unwrap();
    n += 2;
    failures.extend(refused_on(
        &good,
        &small_optimize(&good),
        "another suspopt run",
        "a concurrent run",
    ));
    let report = vec!["report".to_string(), good.to_str().unwrap().to_string()];
    failures.extend(refused_on(&good, &report, "another suspopt run", "a report during a run"));
    drop(lock);

    // A symbolic link where suspopt writes is never followed, even with --force.
    let outside = t.path().join("outside");
    std::fs::create_dir(&outside).unwrap();
    std::fs::write(outside.join("SA-TF.csv"), "precious").unwrap();
    std::fs::remove_dir_all(good.join("fronts")).unwrap();
    std::os::unix::fs::symlink(&outside, good.join("fronts")).unwrap();
    let mut force = small_optimize(&good);
    force.push("--force".into());
    n += 1;
    failures.extend(refused_on(&good, &force, "symbolic link", "a symlinked fronts/ with --force"));
    assert_eq!(std::fs::read_to_string(outside.join("SA-TF.csv")).unwrap(), "precious");

    eprintln!("{n} damaged or foreign directories, {} failures", failures.len());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn a_fresh_run_into_an_old_directory_keeps_nothing_of_the_old_run() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("o");
    let mut args: Vec<String> =
        ["reproduce", "--out", out.to_str().unwrap()].iter().map(|s| s.to_string()).collect();
    args.extend(SMALL.iter().map(|s| s.to_string()));
    args.push("2".into());
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    run_ok(&a);
    assert!(out.join("fronts").join("SA-TV.csv").exists() && out.join("table5.md").exists());
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let o = small_optimize(&out);
    let a: Vec<&str> = o.iter().map(String::as_str).collect();
    run_ok(&a);
    let fronts: Vec<String> = std::fs::read_dir(out.join("fronts"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(fronts, ["SA-TF.csv"], "old fronts are left behind");
    for old in ["table5.md", "responses", "history/SA-TV.csv", "checkpoints/SNC-SNS.json"] {
        assert!(!out.join(old).exists(), "{old} of the old run is left behind");
    }
    assert_eq!(std::fs::read_to_string(out.join("notes.txt")).unwrap(), "mine");
    let marker = std::fs::read_to_string(out.join(".suspopt-study")).unwrap();
    assert!(marker.contains("\"optimize\"") && marker.contains("\"complete\""), "{marker}");
}
