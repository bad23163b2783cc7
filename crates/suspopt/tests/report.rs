//! The HTML report in a real browser: headless Chromium renders `report.html`, the test reads
//! the rendered DOM for every table and figure with real numbers, and checks a screenshot
//! is not blank.
//!
//! `scripts/test` (the README's test command, which `.ci/run` calls) installs Debian's
//! `chromium` when it is missing and sets `SUSPOPT_REQUIRE_BROWSER=1`: there a missing
//! browser fails the test. A bare `cargo test` on a machine without a browser skips the
//! browser test and says so loudly on stderr.

mod browser;
mod common;

fn suspopt(args: &[&str]) {
    common::run_ok(args);
}

fn count(hay: &str, needle: &str) -> usize {
    hay.matches(needle).count()
}

#[test]
fn the_report_renders_with_every_table_and_figure() {
    let Some(chromium) = browser::chromium("the report's browser test") else { return };
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("paper");
    suspopt(&[
        "reproduce",
        "--out",
        out.to_str().unwrap(),
        "--pop",
        "24",
        "--generations",
        "6",
        "--quiet",
    ]);
    let page = out.join("report.html");
    let html = std::fs::read_to_string(&page).unwrap();
    // Self-contained: its script and data inline, no stylesheet link, nothing fetched (the
    // only URLs are the SVG namespace, which is a name, not a request, and in-page anchors).
    for bad in ["<link", "@import", "src=", "url(", "<iframe", "<object", "<embed"] {
        assert!(!html.contains(bad), "report.html contains {bad:?}");
    }
    for (k, _) in html.match_indices("href=") {
        let link = &html[k..(k + 40).min(html.len())];
        assert!(link.starts_with("href=\"#"), "report.html links outside the page: {link}");
    }
    assert!(html.contains("<script type=\"application/json\" id=\"explorer-data\">"));
    assert_eq!(
        html.matches("</script>").count(),
        2,
        "the explorer's data and script, nothing else"
    );

    let dom = String::from_utf8(browser::headless(
        &chromium,
        &t.path().join("profile1"),
        &["--dump-dom"],
        &page,
    ))
    .unwrap();
    for id in ["run", "table3", "table4", "table5", "figures", "modes"] {
        assert!(
            dom.contains(&format!("<section id=\"{id}\">")),
            "section {id} missing from the rendered page"
        );
    }
    // Fifteen figures: six fronts, six study-road responses, two bump roads, convergence.
    assert_eq!(count(&dom, "<figure"), 15);
    assert_eq!(count(&dom, "<figcaption>"), 15);
    assert!(count(&dom, "<svg") >= 15);
    for f in [
        "front-SA-TF.svg",
        "front-SNC-SNS.svg",
        "study-road-SA.svg",
        "bumps-high-SA.svg",
        "convergence.svg",
    ] {
        assert!(dom.contains(&format!("id=\"{f}\"")), "{f} missing");
        assert!(out.join("figures").join(f).exists());
    }
    // Real numbers: W's Table 4 row, the points of Table 3 from points.csv, the modes.
    let w = ride::W_STEP_REGRESSION;
    assert!(
        dom.contains(&format!("<td>{:.4}</td>", w.SA))
            && dom.contains(&format!("<td>{:.0}</td>", w.TF)),
        "Table 4 values missing"
    );
    let points = std::fs::read_to_string(out.join("points.csv")).unwrap();
    let z1: Vec<&str> = points.lines().find(|l| l.contains(",Z1,")).unwrap().split(',').collect();
    let sa: f64 = z1[10].parse().unwrap();
    let shown = format!("{sa:.4}");
    assert!(dom.contains(&format!("<td>{shown}</td>")), "Z1's SA {shown} not in the page");
    assert_eq!(count(&dom, "Hz<br>"), 8 * (18 + 1), "modal table: 8 modes of 18 points and W");
    assert!(dom.contains("<td>5.18 Hz<br><span class=\"z\">ζ 0.10</span></td>"), "W's seat mode");

    // A screenshot that is not blank.
    let shot = t.path().join("shot.png");
    browser::headless(
        &chromium,
        &t.path().join("profile2"),
        &[&format!("--screenshot={}", shot.display()), "--window-size=1200,2400"],
        &page,
    );
    let decoder = png::Decoder::new(std::fs::File::open(&shot).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let bytes = &buf[..info.buffer_size()];
    let channels = info.color_type.samples();
    let pixels = bytes.len() / channels;
    let inked = bytes.chunks(channels).filter(|p| p[..3].iter().any(|&c| c < 200)).count();
    assert!(info.width == 1200 && info.height == 2400);
    assert!(
        inked as f64 > 0.02 * pixels as f64,
        "screenshot looks blank: {inked} of {pixels} pixels inked"
    );
}

#[test]
fn report_regenerates_the_same_page_and_works_for_optimize_directories() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("opt");
    suspopt(&[
        "optimize",
        "--objectives",
        "SA,TF",
        "--out",
        out.to_str().unwrap(),
        "--pop",
        "16",
        "--generations",
        "4",
        "--quiet",
    ]);
    let first = std::fs::read(out.join("report.html")).unwrap();
    std::fs::remove_file(out.join("report.html")).unwrap();
    suspopt(&["report", out.to_str().unwrap()]);
    assert_eq!(std::fs::read(out.join("report.html")).unwrap(), first);
    let html = String::from_utf8(first).unwrap();
    assert!(html.contains("id=\"front-SA-TF.svg\"") && html.contains("convergence.svg"));
    // Not a study directory: a clear error, exit code 1 or 2, no report written.
    let empty = t.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    let o = common::bin().args(["report", empty.to_str().unwrap()]).output().unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("summary.json"));
    assert!(!empty.join("report.html").exists());
}
