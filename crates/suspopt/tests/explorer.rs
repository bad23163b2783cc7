//! The report's front explorer driven in a real browser over the DevTools protocol: hover a
//! design and read its tooltip, click it and read the selection (its command line and CSV
//! row), brush an axis and count what remains, all against the study's own front file;
//! and no table wider than the page, on screen and in print. Skipped without a browser
//! unless `SUSPOPT_REQUIRE_BROWSER=1` (see `browser`).

use std::path::Path;

use headless_chrome::browser::tab::point::Point;
use headless_chrome::protocol::cdp::{Emulation, Input};
use headless_chrome::Tab;

mod browser;
mod common;

/// A front file as text: its header and each row's fields, as written.
struct FrontFile {
    header: Vec<String>,
    lines: Vec<String>,
}

impl FrontFile {
    fn read(path: &Path) -> Self {
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines().map(String::from);
        let header = lines.next().unwrap().split(',').map(String::from).collect();
        Self { header, lines: lines.collect() }
    }

    fn value(&self, row: usize, column: &str) -> f64 {
        let c = self.header.iter().position(|h| h == column).unwrap();
        self.lines[row].split(',').nth(c).unwrap().parse().unwrap()
    }
}

/// Evaluates `js` in the page; its value, which must be a string.
fn eval(tab: &Tab, js: &str) -> String {
    let r = tab.evaluate(js, false).unwrap_or_else(|e| panic!("{js}: {e}"));
    match r.value {
        Some(serde_json::Value::String(s)) => s,
        other => panic!("{js}: {other:?}"),
    }
}

fn eval_json(tab: &Tab, js: &str) -> serde_json::Value {
    serde_json::from_str(&eval(tab, &format!("JSON.stringify({js})"))).unwrap()
}

fn mouse(tab: &Tab, kind: Input::DispatchMouseEventTypeOption, x: f64, y: f64) {
    let pressed = !matches!(kind, Input::DispatchMouseEventTypeOption::MouseMoved);
    let event: Input::DispatchMouseEvent = serde_json::from_value(serde_json::json!({
        "type": kind, "x": x, "y": y,
        "button": if pressed { "left" } else { "none" },
        "buttons": if matches!(kind, Input::DispatchMouseEventTypeOption::MouseReleased) { 0 } else if pressed { 1 } else { 0 },
        "clickCount": if pressed { 1 } else { 0 },
    }))
    .unwrap();
    tab.call_method(event).unwrap();
}

/// Every table within the viewport and the document no wider than it.
fn assert_tables_fit(tab: &Tab, what: &str) {
    let r = eval_json(
        tab,
        "(() => { const w = document.documentElement.clientWidth; \
         const wide = [...document.querySelectorAll('table')].filter(t => t.offsetParent !== null) \
           .map(t => [t.getBoundingClientRect().right, t.scrollWidth, t.clientWidth]) \
           .filter(([right, s, c]) => right > w + 0.5 || s > c + 0.5); \
         return {page: document.documentElement.scrollWidth, width: w, wide, \
           tables: document.querySelectorAll('table').length}; })()",
    );
    assert!(r["tables"].as_u64().unwrap() > 0, "{what}: no tables");
    assert!(r["page"].as_f64() <= r["width"].as_f64(), "{what}: the page scrolls sideways: {r}");
    assert_eq!(r["wide"].as_array().unwrap().len(), 0, "{what}: tables wider than the page: {r}");
}

/// Runs a study into `out` and drives its report's explorer; `hint` is what its command
/// lines add to the design, `response` the command that computes an unstored response.
fn drive(args: &[&str], out: &Path, hint: &str, response: &str) {
    let Some(path) = browser::chromium("the explorer's browser test") else { return };
    let mut run = args.to_vec();
    run.extend(["--pop", "24", "--generations", "6", "--quiet", "--out", out.to_str().unwrap()]);
    common::run_ok(&run);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let study = summary["studies"][0]["study"].as_str().unwrap().to_string();
    let front = FrontFile::read(&out.join("fronts").join(format!("{study}.csv")));
    let n = front.lines.len();
    let profile = out.parent().unwrap().join(format!("profile-{study}"));
    let b = browser::launch(&path, &profile, (1280, 1000));
    let tab = b.new_tab().unwrap();
    tab.navigate_to(&format!("file://{}", out.join("report.html").display())).unwrap();
    tab.wait_until_navigated().unwrap();
    tab.wait_for_element("#ex-scatter circle").unwrap();

    // Hover: a design whose dot is on top at its centre; its tooltip holds every column.
    let at = eval_json(
        &tab,
        &format!(
            "(() => {{ for (let k = {half}; k < {n}; k++) {{ \
               const c = document.querySelector(`#ex-scatter circle[data-row=\"${{k}}\"]`); \
               c.scrollIntoView({{block: 'center'}}); const r = c.getBoundingClientRect(); \
               const x = r.x + r.width / 2, y = r.y + r.height / 2; \
               if (document.elementFromPoint(x, y) === c) return [k, x, y]; }} }})()",
            half = n / 2
        ),
    );
    let (row, x, y) =
        (at[0].as_u64().unwrap() as usize, at[1].as_f64().unwrap(), at[2].as_f64().unwrap());
    tab.move_mouse_to_point(Point { x, y }).unwrap();
    let tip = eval_json(
        &tab,
        "[!document.getElementById('ex-tip').hidden, document.querySelector('#ex-tip b').textContent, \
          [...document.querySelectorAll('#ex-tip tr[data-col]')].map(t => [t.dataset.col, t.querySelector('td').textContent])]",
    );
    assert_eq!(tip[0], true, "no tooltip: {tip}");
    assert!(tip[1].as_str().unwrap().starts_with(&format!("design {} of {n}", row + 1)), "{tip}");
    let cells = tip[2].as_array().unwrap();
    assert_eq!(cells.len(), front.header.len(), "every column in the tooltip: {tip}");
    for cell in cells {
        let (column, shown) = (cell[0].as_str().unwrap(), cell[1].as_str().unwrap());
        let (want, got) = (front.value(row, column), shown.parse::<f64>().unwrap());
        assert!((got - want).abs() <= 1e-4 * want.abs(), "{column}: tooltip {shown}, file {want}");
    }

    // Click: the selection's command line, CSV row and metrics are the file's.
    tab.click_point(Point { x, y }).unwrap();
    let fields: Vec<&str> = front.lines[row].split(',').collect();
    let mut command = String::from("suspopt evaluate");
    for (name, value) in front.header.iter().zip(&fields).take(6) {
        command.push_str(&format!(" --{} {value}", name.replace('_', "-")));
    }
    command.push_str(hint);
    assert_eq!(eval(&tab, "document.getElementById('ex-cmd').value"), command);
    let csv = format!("{}\n{}", front.header.join(","), front.lines[row]);
    assert_eq!(eval(&tab, "document.getElementById('ex-csv').value"), csv);
    let objective = summary["studies"][0]["objectives"][0].as_str().unwrap();
    let shown = eval(
        &tab,
        &format!("document.querySelector('#ex-metrics tr[data-col=\"{objective}\"] td:nth-child(2)').textContent"),
    );
    let want = front.value(row, objective);
    assert!((shown.parse::<f64>().unwrap() - want).abs() <= 1e-4 * want.abs(), "{shown} vs {want}");
    assert_eq!(
        eval(&tab, "String(document.querySelectorAll('figure .ex-selected-mark').length)"),
        "1"
    );
    let unstored = eval(&tab, "String(!!document.getElementById('ex-response-note'))");
    if unstored == "true" {
        let cmd = eval(&tab, "document.getElementById('ex-response-cmd').value");
        assert!(cmd.starts_with(&format!("suspopt {response} --k-front ")), "{cmd}");
    }

    // Brush the first axis over its middle half: the designs shown are the file's within it.
    let axis = eval_json(
        &tab,
        "(() => { const a = document.querySelector('#ex-parallel rect.ex-axis'); \
           a.scrollIntoView({block: 'center'}); const r = a.getBoundingClientRect(); \
           return [r.x + r.width / 2, r.y, r.height]; })()",
    );
    let (ax, top, h) =
        (axis[0].as_f64().unwrap(), axis[1].as_f64().unwrap(), axis[2].as_f64().unwrap());
    use Input::DispatchMouseEventTypeOption::{MouseMoved, MousePressed, MouseReleased};
    mouse(&tab, MouseMoved, ax, top + 0.25 * h);
    mouse(&tab, MousePressed, ax, top + 0.25 * h);
    mouse(&tab, MouseMoved, ax, top + 0.5 * h);
    mouse(&tab, MouseMoved, ax, top + 0.75 * h);
    mouse(&tab, MouseReleased, ax, top + 0.75 * h);
    let brush = eval_json(
        &tab,
        "(() => { const b = document.querySelector('#ex-brushes .ex-brush'); \
           return [b.dataset.col, +b.dataset.lo, +b.dataset.hi, \
             +document.getElementById('ex-count').dataset.shown]; })()",
    );
    let (column, lo, hi) =
        (brush[0].as_str().unwrap(), brush[1].as_f64().unwrap(), brush[2].as_f64().unwrap());
    let inside = (0..n).filter(|&r| (lo..=hi).contains(&front.value(r, column))).count();
    assert_eq!(brush[3].as_u64().unwrap() as usize, inside, "brushed {column} in [{lo}, {hi}]");
    assert!(0 < inside && inside < n, "the brush keeps some designs, not all: {inside} of {n}");
    let drawn = eval(
        &tab,
        "String(document.querySelectorAll('#ex-scatter circle.ex-point:not(.ex-out)').length)",
    );
    assert_eq!(drawn, inside.to_string());

    // Every table on the page, at 1280 px and at a print-like width in print media.
    assert_tables_fit(&tab, "1280 px");
    let metrics: Emulation::SetDeviceMetricsOverride = serde_json::from_value(serde_json::json!({
        "width": 700, "height": 1000, "deviceScaleFactor": 1.0, "mobile": false
    }))
    .unwrap();
    tab.call_method(metrics).unwrap();
    tab.call_method(Emulation::SetEmulatedMedia { media: Some("print".into()), features: None })
        .unwrap();
    assert_tables_fit(&tab, "print, 700 px");
}

#[test]
fn the_explorer_of_a_step_study_shows_selects_and_filters_its_front() {
    let t = tempfile::tempdir().unwrap();
    drive(&["optimize", "--objectives", "SA,TF"], &t.path().join("step"), "", "simulate");
}

#[test]
fn the_explorer_of_a_class_c_study_shows_selects_and_filters_its_front() {
    let t = tempfile::tempdir().unwrap();
    let args = ["optimize", "--objectives", "aw_SA,rms_TF", "--road", "iso8608:C"];
    drive(&args, &t.path().join("class-c"), " --config study.toml", "frf");
}
