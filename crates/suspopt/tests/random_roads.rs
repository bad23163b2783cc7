//! The random-road commands from outside: `road` writes a seeded two-track profile that
//! `--road FILE` reads back, `frf` writes responses whose weighted PSD integrates to the
//! stochastic aw_SA, `evaluate --comfort` adds the time-domain comfort, and an optimisation
//! on a random road writes its spectra and figures.

mod common;

use common::run_ok;

fn text(o: &std::process::Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

/// The rows of a CSV without its `#` lines: header and numbers.
fn csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let body = std::fs::read_to_string(path).unwrap();
    let mut lines = body.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    (header, rows)
}

#[test]
fn road_is_seeded_and_reads_back_as_a_two_track_profile() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b, c) = (dir.path().join("a.csv"), dir.path().join("b.csv"), dir.path().join("c.csv"));
    let args = |out: &std::path::Path, seed: &str| {
        run_ok(&[
            "road",
            "--class",
            "C",
            "--length",
            "200",
            "--spacing",
            "0.05",
            "--seed",
            seed,
            "--out",
            out.to_str().unwrap(),
        ]);
    };
    args(&a, "1");
    args(&b, "1");
    args(&c, "2");
    let (ta, tb, tc) =
        (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap(), std::fs::read(&c).unwrap());
    assert_eq!(ta, tb, "same seed, same bytes");
    assert_ne!(ta, tc, "another seed, another road");
    let (header, rows) = csv(&a);
    assert_eq!(header, ["distance", "left", "right"]);
    assert_eq!(rows.len(), 4001);
    assert_eq!(rows[4000][0], 200.0);
    let first = std::str::from_utf8(&ta).unwrap().lines().next().unwrap().to_string();
    assert!(
        first.starts_with("# suspopt") && first.contains("class C") && first.contains("seed 1"),
        "{first}"
    );
    let out = text(&run_ok(&[
        "evaluate",
        "--design",
        "w",
        "--road",
        a.to_str().unwrap(),
        "--format",
        "csv",
        "--comfort",
    ]));
    let header = out.lines().next().unwrap();
    assert!(header.ends_with("SA,PA,RA,TF,TV,SD,BA,aw_SA,VDV_SA,MTVV_SA,CF_SA"), "{header}");
}

#[test]
fn the_weighted_seat_psd_of_frf_integrates_to_the_stochastic_aw_sa() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("frf.csv");
    // The band 0.01–10 cycles/m at 20 m/s is 0.2–200 Hz.
    run_ok(&[
        "frf",
        "--design",
        "w",
        "--road",
        "iso8608:C",
        "--speed",
        "20",
        "--fmin",
        "0.2",
        "--fmax",
        "200",
        "--points",
        "20001",
        "--out",
        path.to_str().unwrap(),
    ]);
    let (header, rows) = csv(&path);
    // 16 outputs (the 15 of the paper and BA) to 4 wheels; PSDs of each; SA PA RA BA weighted.
    assert_eq!(header.len(), 1 + 16 * 4 * 2 + 1 + 16 + 4);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (f, w, sa) = (col("f_hz"), col("SA_wpsd"), col("SA_psd"));
    let mut integral = 0.0;
    for p in rows.windows(2) {
        integral += 0.5 * (p[0][w] + p[1][w]) * (p[1][f] - p[0][f]);
    }
    let eval =
        text(&run_ok(&["evaluate", "--design", "w", "--road", "iso8608:C", "--format", "csv"]));
    let values: Vec<f64> =
        eval.lines().nth(1).unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    let aw = values[6];
    assert!(
        (integral.sqrt() / aw - 1.0).abs() < 1e-3,
        "∫ SA_wpsd df = {}² vs aw_SA {aw}",
        integral.sqrt()
    );
    // Weighted = unweighted × |Wk|² (1 Hz: |Wk| = 0.482 within 0.5 %, ISO 2631-1 Table 3).
    let k = rows.iter().position(|r| r[f] >= 1.0).unwrap();
    let ratio = (rows[k][w] / rows[k][sa]).sqrt();
    assert!((ratio / 0.482 - 1.0).abs() < 0.01, "{ratio} at {} Hz", rows[k][f]);
}

#[test]
fn a_random_road_study_writes_spectra_and_comfort_figures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rr");
    run_ok(&[
        "optimize",
        "--objectives",
        "aw_SA,rms_TF",
        "--road",
        "iso8608:C",
        "--constraint",
        "rms_SD<=0.02",
        "--pop",
        "16",
        "--generations",
        "5",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    for f in ["seat-transmissibility.svg", "weighted-seat-psd.svg", "comfort-bands.svg"] {
        assert!(out.join("figures").join(f).is_file(), "{f}");
    }
    let (header, rows) = csv(&out.join("responses/spectra.csv"));
    assert_eq!(header[0], "f_hz");
    assert!(
        header.contains(&"W_wpsd".to_string()) && header.contains(&"Z_T".to_string()),
        "{header:?}"
    );
    assert_eq!(rows.len(), 241);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let rr = &summary["random_road"];
    // W's aw_SA on class C at 20 m/s, as `evaluate` prints it.
    let w = rr["aw_sa"].as_array().unwrap().last().unwrap().as_f64().unwrap();
    assert!((w - 1.0307).abs() < 1e-3, "{w}");
    let report = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(report.contains("comfort-bands.svg") && report.contains("Annex C"));
    let points = std::fs::read_to_string(out.join("points.csv")).unwrap();
    assert!(points
        .lines()
        .next()
        .unwrap()
        .ends_with("rms_TF,rms_TV,rms_SD,aw_BA,rms_BA,P_LO,N_SD,P_D"));
}
