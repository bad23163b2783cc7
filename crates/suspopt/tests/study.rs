//! End-to-end tests of `suspopt reproduce` and `suspopt optimize` at a reduced budget: every
//! output file's content, re-evaluation of every row, thread-count independence, kill and
//! resume, and the output-directory rules.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Stdio;
use std::time::{Duration, Instant};

mod common;

use common::{bin, run_ok as run};

const SMALL: [&str; 5] = ["--pop", "24", "--generations", "8", "--quiet"];

fn reproduce_small(out: &Path, threads: &str) {
    let mut args = vec!["reproduce", "--out", out.to_str().unwrap(), "--threads", threads];
    args.extend(SMALL);
    run(&args);
}

/// Everything below `dir` (relative path → bytes), the wall times of summary.json and
/// report.html removed (the only content that depends on the machine's speed).
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = common::snapshot(dir);
    if let Some(bytes) = out.get_mut(Path::new("summary.json")) {
        let mut v: serde_json::Value = serde_json::from_slice(bytes).unwrap();
        v.as_object_mut().unwrap().remove("wall_time_s");
        *bytes = serde_json::to_vec_pretty(&v).unwrap();
    }
    if let Some(bytes) = out.get_mut(Path::new("report.html")) {
        let text = String::from_utf8(bytes.clone()).unwrap();
        let start = text.find("<td id=\"wall-time\">").expect("wall time cell");
        let end = start + text[start..].find("</td>").unwrap();
        *bytes = format!("{}{}", &text[..start], &text[end..]).into_bytes();
    }
    out
}

fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines.map(|l| l.split(',').map(String::from).collect()).collect();
    (header, rows)
}

const STUDIES: [&str; 6] = ["SA-TF", "SA-TV", "SA-SD", "PA-TF", "RA-TF", "SNC-SNS"];
const HEADER: &str = "k_front,k_rear,c_front,c_rear,k_seat,c_seat,SA,PA,RA,TF,TV,SD,BA";

#[test]
fn reproduce_writes_every_file_with_consistent_content() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("paper");
    reproduce_small(&out, "2");
    let col = |h: &[String], name: &str| h.iter().position(|c| c == name).unwrap();
    let mut fronts = BTreeMap::new();
    for s in STUDIES {
        let path = out.join("fronts").join(format!("{s}.csv"));
        let (h, rows) = read_csv(&path);
        let want = if s == "SNC-SNS" { format!("{HEADER},SNC,SNS") } else { HEADER.to_string() };
        assert_eq!(h.join(","), want);
        assert!(!rows.is_empty(), "{s}: empty front");
        let (a, b) = s.split_once('-').unwrap();
        let (ia, ib) = (col(&h, a), col(&h, b));
        let f: Vec<(f64, f64)> =
            rows.iter().map(|r| (r[ia].parse().unwrap(), r[ib].parse().unwrap())).collect();
        // Sorted by the first objective; no member dominates another.
        assert!(f.windows(2).all(|w| w[0].0 <= w[1].0), "{s}: not sorted");
        for p in &f {
            assert!(
                !f.iter().any(|q| q.0 <= p.0 && q.1 <= p.1 && q != p),
                "{s}: dominated point {p:?}"
            );
        }
        // Every design within the bounds.
        for r in &rows {
            let x: Vec<f64> = r[..6].iter().map(|v| v.parse().unwrap()).collect();
            assert!((75000.0..=100000.0).contains(&x[0]) && (400.0..=900.0).contains(&x[5]));
        }
        fronts.insert(s, (h, rows));
        // History: one row per generation 0..=8, reference point stated.
        let hist = std::fs::read_to_string(out.join("history").join(format!("{s}.csv"))).unwrap();
        assert!(
            hist.starts_with("# suspopt ")
                && hist.lines().next().unwrap().contains("hypervolume reference point: "),
            "{hist}"
        );
        let (hh, hrows) = read_csv(&out.join("history").join(format!("{s}.csv")));
        assert_eq!(hh[..3].join(","), "generation,evaluations,hypervolume");
        assert_eq!(hrows.len(), 9);
        assert_eq!(hrows[8][1], (24 * 9).to_string());
        let hv: Vec<f64> = hrows.iter().map(|r| r[2].parse().unwrap()).collect();
        assert!(hv.iter().all(|&v| v > 0.0));
    }
    // Every front row re-evaluates to the same metrics with `suspopt evaluate`.
    for s in STUDIES {
        let path = out.join("fronts").join(format!("{s}.csv"));
        let o = run(&["evaluate", "--designs", path.to_str().unwrap(), "--format", "csv"]);
        let again = String::from_utf8(o.stdout).unwrap();
        let rows: Vec<String> = fronts[s].1.iter().map(|r| r[..13].join(",")).collect();
        assert_eq!(again.lines().skip(1).collect::<Vec<_>>(), rows, "{s}: re-evaluation differs");
    }
    // points.csv: X has the front's best first objective, Y the best second; rows re-evaluate.
    let (ph, prow) = read_csv(&out.join("points.csv"));
    assert_eq!(ph[..4].join(","), "study,point,F1,F2");
    assert_eq!(prow.len(), 18);
    for (k, s) in STUDIES.iter().enumerate() {
        let mine: Vec<&Vec<String>> = prow.iter().filter(|r| r[0] == *s).collect();
        let names: Vec<&str> = mine.iter().map(|r| r[1].as_str()).collect();
        assert_eq!(names, [format!("X{}", k + 1), format!("Y{}", k + 1), format!("Z{}", k + 1)]);
        let f1: Vec<f64> = mine.iter().map(|r| r[2].parse().unwrap()).collect();
        let f2: Vec<f64> = mine.iter().map(|r| r[3].parse().unwrap()).collect();
        assert!(f1[0] <= f1[2] && f1[2] <= f1[1], "{s}: X ≤ Z ≤ Y in F1");
        assert!(f2[1] <= f2[2] && f2[2] <= f2[0], "{s}: Y ≤ Z ≤ X in F2");
        let (h, rows) = &fronts[s];
        let first =
            if *s == "SNC-SNS" { col(h, "SNC") } else { col(h, s.split_once('-').unwrap().0) };
        let best: f64 =
            rows.iter().map(|r| r[first].parse::<f64>().unwrap()).fold(f64::INFINITY, f64::min);
        assert_eq!(f1[0], best);
        for r in &mine {
            assert!(
                rows.iter().any(|fr| fr[..12] == r[4..16]),
                "{s}: point {} is not on the front",
                r[1]
            );
        }
    }
    // Tables.
    let t3 = std::fs::read_to_string(out.join("table3.md")).unwrap();
    assert_eq!(t3.lines().filter(|l| l.starts_with("| SA-TF |")).count(), 3);
    let t4 = std::fs::read_to_string(out.join("table4.md")).unwrap();
    let w = ride::W_STEP_REGRESSION;
    let pinned = format!(
        "| W (suspopt) | {:.4} | {:.4} | {:.4} | {:.0} | {:.4} | {:.5} |",
        w.SA, w.PA, w.RA, w.TF, w.TV, w.SD
    );
    assert!(t4.contains(&pinned), "{t4} lacks {pinned}");
    assert!(t4.contains("| W (paper) | 5.2355 | 2.9660 | 5.4177 | 39246 | 6.4802 | 0.17580 |"));
    let t5 = std::fs::read_to_string(out.join("table5.md")).unwrap();
    for z in ["Z1", "Z2", "Z3", "Z4", "Z5", "Z6"] {
        assert!(t5.contains(&format!("| {z} |")), "{t5}");
    }
    // Summary: scales are the minima over the fronts of each metric's studies.
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    let sa_min = ["SA-TF", "SA-TV", "SA-SD"]
        .iter()
        .flat_map(|s| fronts[s].1.iter().map(|r| r[6].parse::<f64>().unwrap()))
        .fold(f64::INFINITY, f64::min);
    assert_eq!(v["scales"]["SA"].as_f64().unwrap(), sa_min);
    assert_eq!(v["variation_scheme"], "sbx-pm");
    assert_eq!(v["studies"].as_array().unwrap().len(), 6);
    assert!(v["config"]["vehicle"]["sprung_mass"].as_f64() == Some(2160.0));
    assert!(v["wall_time_s"]["total"].as_f64().unwrap() > 0.0);
    // SNC and SNS columns follow from the scales.
    let sc: Vec<f64> = ["SA", "PA", "RA", "TF", "TV", "SD"]
        .iter()
        .map(|c| v["scales"][c].as_f64().unwrap())
        .collect();
    let (h, rows) = &fronts["SNC-SNS"];
    for r in rows {
        let m: Vec<f64> = r[6..12].iter().map(|x| x.parse().unwrap()).collect();
        let snc: f64 = (0..3).map(|q| m[q] / sc[q]).sum();
        let got: f64 = r[col(h, "SNC")].parse().unwrap();
        assert!((got - snc).abs() <= 1e-12 * snc);
    }
    // Responses: Z1 and W, step road over 3 s at 1 ms; bump roads.
    let (h, rows) = read_csv(&out.join("responses").join("study-road.csv"));
    assert_eq!(h.len(), 13);
    assert_eq!(rows.len(), 3001);
    let w_sa = rows.iter().map(|r| r[7].parse::<f64>().unwrap().abs()).fold(0.0, f64::max);
    assert!((w_sa / ride::W_STEP_REGRESSION.SA - 1.0).abs() < 2e-3, "{w_sa}");
    for road in ["bumps-low", "bumps-high"] {
        let (h, rows) = read_csv(&out.join("responses").join(format!("{road}.csv")));
        assert_eq!(h.join(","), "time,r1,Z1_SA,W_SA");
        assert!(rows.len() > 1000);
    }
}

#[test]
fn outputs_are_byte_identical_with_one_and_two_threads() {
    let t = tempfile::tempdir().unwrap();
    let (a, b) = (t.path().join("one"), t.path().join("two"));
    reproduce_small(&a, "1");
    reproduce_small(&b, "2");
    let (sa, sb) = (snapshot(&a), snapshot(&b));
    assert_eq!(sa.keys().collect::<Vec<_>>(), sb.keys().collect::<Vec<_>>());
    for (k, v) in &sa {
        assert!(v == &sb[k], "{} differs between 1 and 2 threads", k.display());
    }
}

#[test]
fn a_killed_run_resumes_to_exactly_the_uninterrupted_files() {
    let t = tempfile::tempdir().unwrap();
    let (whole, killed) = (t.path().join("whole"), t.path().join("killed"));
    let args = |out: &Path| -> Vec<String> {
        [
            "reproduce",
            "--out",
            out.to_str().unwrap(),
            "--pop",
            "40",
            "--generations",
            "60",
            "--quiet",
            "--threads",
            "2",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect()
    };
    run(&args(&whole).iter().map(|s| s.as_str()).collect::<Vec<_>>());
    let mut child =
        bin().args(args(&killed)).stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
    // Kill it while the third study is under way (its checkpoint exists, its front does not).
    let started = Instant::now();
    loop {
        if killed.join("checkpoints").join("SA-SD.json").exists()
            || started.elapsed() > Duration::from_secs(60)
        {
            break;
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(!killed.join("summary.json").exists(), "the run finished before it was killed");
    // Nothing half-written: every checkpoint present is a sealed, complete JSON body (a
    // write interrupted by the kill can only leave a `.NAME.tmpPID` file, which the next
    // run removes). The directory says its run did not finish.
    for e in std::fs::read_dir(killed.join("checkpoints")).unwrap() {
        let p = e.unwrap().path();
        if p.file_name().unwrap().to_string_lossy().starts_with('.') {
            continue;
        }
        let text = std::fs::read_to_string(&p).unwrap();
        let (seal, body) = text.split_once('\n').unwrap();
        assert!(seal.starts_with("suspopt-checkpoint sha256:"), "{seal}");
        let _: serde_json::Value = serde_json::from_str(body).unwrap();
    }
    let o = bin().args(["report", killed.to_str().unwrap()]).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("did not finish") && err.contains("--resume"), "{err}");
    // Resuming with other settings is refused, and changes nothing.
    let mut other = args(&killed);
    other[4] = "41".into();
    other.push("--resume".into());
    let o = bin().args(&other).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("other settings"),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let mut resume = args(&killed);
    resume.push("--resume".into());
    run(&resume.iter().map(|s| s.as_str()).collect::<Vec<_>>());
    for dir in [&whole, &killed] {
        assert!(!std::fs::read_dir(dir.join("fronts")).unwrap().any(|e| e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .starts_with('.')));
    }
    let (a, b) = (snapshot(&whole), snapshot(&killed));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for (k, v) in &a {
        assert!(v == &b[k], "{} differs after resume", k.display());
    }
}

#[test]
fn a_foreign_non_empty_directory_is_refused_without_force() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("mine");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("notes.txt"), "keep me").unwrap();
    let mut args = vec!["reproduce", "--out", out.to_str().unwrap()];
    args.extend(SMALL);
    let o = bin().args(&args).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--force"));
    assert!(!out.join("summary.json").exists());
    args.push("--force");
    run(&args);
    assert!(out.join("summary.json").exists() && out.join("notes.txt").exists());
    // Its own directory is fine to overwrite.
    args.pop();
    run(&args);
}

#[test]
fn optimize_honours_objectives_and_constraints() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("opt");
    run(&[
        "optimize",
        "--objectives",
        "SA,TF,SD",
        "--constraint",
        "SD<=0.2",
        "--out",
        out.to_str().unwrap(),
        "--pop",
        "24",
        "--generations",
        "6",
        "--quiet",
    ]);
    let (h, rows) = read_csv(&out.join("fronts").join("SA-TF-SD.csv"));
    assert_eq!(h.join(","), HEADER);
    assert!(!rows.is_empty());
    for r in &rows {
        assert!(r[11].parse::<f64>().unwrap() <= 0.2, "constraint violated: {r:?}");
    }
    let (ph, prow) = read_csv(&out.join("points.csv"));
    assert_eq!(ph[..5].join(","), "study,point,F1,F2,F3");
    assert_eq!(
        prow.iter().map(|r| r[1].as_str()).collect::<Vec<_>>(),
        ["best SA", "best TF", "best SD", "U", "Z"]
    );
    // U is the front's design nearest the utopia point of the front normalised to [0, 1]
    // (brute force over the front file: SA, TF, SD are columns 6, 9, 11).
    let f: Vec<[f64; 3]> =
        rows.iter().map(|r| [6, 9, 11].map(|c| r[c].parse::<f64>().unwrap())).collect();
    let lo: Vec<f64> =
        (0..3).map(|j| f.iter().map(|p| p[j]).fold(f64::INFINITY, f64::min)).collect();
    let hi: Vec<f64> =
        (0..3).map(|j| f.iter().map(|p| p[j]).fold(f64::NEG_INFINITY, f64::max)).collect();
    let dist = |p: &[f64; 3]| -> f64 {
        (0..3)
            .map(|j| if hi[j] > lo[j] { ((p[j] - lo[j]) / (hi[j] - lo[j])).powi(2) } else { 0.0 })
            .sum()
    };
    let best = f.iter().map(dist).fold(f64::INFINITY, f64::min);
    let u: [f64; 3] = [2, 3, 4].map(|c| prow[3][c].parse::<f64>().unwrap());
    assert!((dist(&u) - best).abs() < 1e-12, "U at {} vs the nearest {best}", dist(&u));
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(v["constraints"][0], "SD<=0.2");
    // Three objectives run NSGA-III by default, with the most Das–Dennis directions the
    // population of 24 holds: 5 partitions, C(7, 2) = 21.
    assert_eq!(v["studies"][0]["algorithm"], "nsga3");
    assert_eq!(v["studies"][0]["directions"], 21);
    // SNC without scales is an input error.
    let o = bin()
        .args([
            "optimize",
            "--objectives",
            "SNC,SNS",
            "--out",
            t.path().join("x").to_str().unwrap(),
            "--quiet",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("scales"));
    let o = bin()
        .args(["optimize", "--objectives", "SA", "--out", t.path().join("y").to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let o = bin()
        .args(["optimize", "--constraint", "SD<0.2", "--out", t.path().join("z").to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
}

/// Regression: Table 4, its caption and the figure captions said "on the step road" and
/// compared with the paper whatever road the config named (a bump road gave a "difference"
/// of −65 %), and the figures were numbered as the paper's for any pairs.
#[test]
fn labels_name_the_study_road_and_compare_with_the_paper_only_under_its_conditions() {
    let t = tempfile::tempdir().unwrap();
    let cfg = t.path().join("bumps.toml");
    std::fs::write(&cfg, "[road]\nkind = \"bumps\"\nwavelength = 0.4\ncount = 10\n").unwrap();
    let out = t.path().join("bumps");
    let mut args =
        vec!["reproduce", "--out", out.to_str().unwrap(), "--config", cfg.to_str().unwrap()];
    args.extend(SMALL);
    run(&args);
    let t4 = std::fs::read_to_string(out.join("table4.md")).unwrap();
    assert!(t4.contains("on the study road (10 bumps h = 0.05 m, λ = 0.4 m, v = 20 m/s)"), "{t4}");
    assert!(!t4.contains("W (paper)") && !t4.contains("difference"), "{t4}");
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(!html.contains("Fig. "), "paper figure numbers on another road");
    assert!(!html.contains("step road"), "a caption names the step road");
    assert!(html.contains("study road"));
    // The paper's own study keeps the paper's labels.
    let paper = t.path().join("paper");
    reproduce_small(&paper, "2");
    let t4 = std::fs::read_to_string(paper.join("table4.md")).unwrap();
    assert!(t4.contains("paper's step road") && t4.contains("W (paper)"), "{t4}");
    let html = std::fs::read_to_string(paper.join("report.html")).unwrap();
    assert!(html.contains("Fig. 3: Pareto front SA vs TF") && html.contains("Fig. 18: "));
}

#[test]
fn an_nsga3_study_resumed_to_a_larger_budget_equals_an_uninterrupted_one() {
    let t = tempfile::tempdir().unwrap();
    let (whole, part) = (t.path().join("whole"), t.path().join("part"));
    let args = |out: &Path, generations: &str| -> Vec<String> {
        [
            "optimize",
            "--objectives",
            "SA,PA,TF",
            "--pop",
            "24",
            "--generations",
            generations,
            "--quiet",
        ]
        .iter()
        .map(|s| s.to_string())
        .chain(["--out".to_string(), out.to_str().unwrap().to_string()])
        .collect()
    };
    run(&args(&whole, "20").iter().map(|s| s.as_str()).collect::<Vec<_>>());
    run(&args(&part, "10").iter().map(|s| s.as_str()).collect::<Vec<_>>());
    let mut resume = args(&part, "20");
    resume.push("--resume".into());
    run(&resume.iter().map(|s| s.as_str()).collect::<Vec<_>>());
    let checkpoint =
        std::fs::read_to_string(part.join("checkpoints").join("SA-PA-TF.json")).unwrap();
    assert!(checkpoint.contains("\"nsga3\""), "the checkpoint holds NSGA-III's state");
    for file in
        ["fronts/SA-PA-TF.csv", "points.csv", "history/SA-PA-TF.csv", "checkpoints/SA-PA-TF.json"]
    {
        let (a, b) =
            (std::fs::read(whole.join(file)).unwrap(), std::fs::read(part.join(file)).unwrap());
        assert!(a == b, "{file} differs after resume");
    }
}
