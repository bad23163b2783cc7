//! `suspopt report` on a study directory whose files were damaged or hand-edited: every
//! damage of every file is one clear line and exit code 1 or 2 — never a panic — and
//! nothing else in the directory is written. Benign edits (a trailing blank line) still
//! give the same report.

use std::path::PathBuf;

mod common;
use common::snapshot;

/// The ways one text file is damaged: (what, new content or None for "delete the file").
fn damages(name: &str, text: &str) -> Vec<(String, Option<String>)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out: Vec<(String, Option<String>)> = vec![
        ("deleted".into(), None),
        ("emptied".into(), Some(String::new())),
        ("garbage".into(), Some("\u{1}\u{2}garbage ☃ \"unclosed,{[\n;;;\n".into())),
    ];
    if name.ends_with(".json") {
        out.push(("truncated".into(), Some(text[..text.len() / 2].to_string())));
        let v: serde_json::Value = serde_json::from_str(text).unwrap();
        for (what, edit) in [
            ("format_version 1", ("format_version", serde_json::json!(1))),
            ("studies a string", ("studies", serde_json::json!("SA-TF"))),
            ("W is NaN text", ("W", serde_json::json!({"SA": "NaN"}))),
            ("seed negative", ("seed", serde_json::json!(-1))),
            (
                "a study named ../x",
                ("studies", {
                    let mut s = v["studies"].clone();
                    s[0]["study"] = serde_json::json!("../x");
                    s
                }),
            ),
        ] {
            let mut w = v.clone();
            w[edit.0] = edit.1;
            out.push((what.into(), Some(serde_json::to_string_pretty(&w).unwrap())));
        }
        let mut w = v.clone();
        w.as_object_mut().unwrap().remove("config");
        out.push(("config removed".into(), Some(serde_json::to_string_pretty(&w).unwrap())));
        return out;
    }
    // CSV files: the header is the first line that is not a comment.
    let h = lines.iter().position(|l| !l.starts_with('#')).unwrap();
    let data: Vec<usize> = (h + 1..lines.len()).collect();
    let join = |ls: Vec<String>| ls.join("\n") + "\n";
    let mid = data[data.len() / 2];
    // Truncated in the middle of a row.
    let cut: usize = lines[..mid].iter().map(|l| l.len() + 1).sum::<usize>() + lines[mid].len() / 2;
    out.push(("truncated mid-row".into(), Some(text[..cut].to_string())));
    // A column deleted from every line.
    let del = |l: &str| {
        let mut c: Vec<&str> = l.split(',').collect();
        if c.len() > 1 {
            c.remove(1);
        }
        c.join(",")
    };
    let edited: Vec<String> = lines
        .iter()
        .enumerate()
        .map(|(i, l)| if i >= h { del(l) } else { l.to_string() })
        .collect();
    out.push(("a column deleted".into(), Some(join(edited))));
    // Blank lines and one short row.
    let mut short: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    short.insert(mid, String::new());
    short.insert(mid + 1, "1,2".into());
    short.push(String::new());
    out.push(("blank lines and a short row".into(), Some(join(short))));
    // A number replaced by NaN, by inf, by text.
    for (what, cell) in [("NaN", "NaN"), ("inf", "inf"), ("text", "abc")] {
        let mut ls: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
        let mut cells: Vec<String> = ls[mid].split(',').map(String::from).collect();
        let last = cells.len() - 1;
        cells[last] = cell.into();
        ls[mid] = cells.join(",");
        out.push((format!("a cell {what}"), Some(join(ls))));
    }
    // The header renamed.
    let mut ls: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    ls[h] = ls[h].replacen(',', ",renamed_", 1);
    out.push(("a header renamed".into(), Some(join(ls))));
    // No rows.
    out.push((
        "header only".into(),
        Some(join(lines[..=h].iter().map(|l| l.to_string()).collect())),
    ));
    out
}

#[test]
fn report_on_a_damaged_directory_never_panics_and_writes_nothing() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("paper");
    let o = out.to_str().unwrap();
    common::run_ok(&["reproduce", "--out", o, "--pop", "12", "--generations", "3", "--quiet"]);
    let before = snapshot(&out);
    let targets: Vec<PathBuf> = before
        .keys()
        .filter(|p| {
            let s = p.to_string_lossy();
            (s.ends_with(".csv") || s == "summary.json") && !s.starts_with("checkpoints")
        })
        .cloned()
        .collect();
    assert!(targets.len() >= 18, "{targets:?}");
    let (mut cases, mut panics, mut failures) = (0, 0, Vec::new());
    for rel in &targets {
        let path = out.join(rel);
        let original = before[rel].clone();
        let text = String::from_utf8(original.clone()).unwrap();
        for (what, content) in damages(&rel.to_string_lossy(), &text) {
            match &content {
                None => std::fs::remove_file(&path).unwrap(),
                Some(c) => std::fs::write(&path, c).unwrap(),
            }
            let r = common::bin().args(["report", o]).output().unwrap();
            cases += 1;
            let err = String::from_utf8_lossy(&r.stderr).into_owned();
            let code = r.status.code();
            if code == Some(101) || err.contains("panicked") {
                panics += 1;
            }
            let mut after = snapshot(&out);
            after.remove(rel);
            let mut expected = before.clone();
            expected.remove(rel);
            let problem = if !matches!(code, Some(1) | Some(2)) {
                Some(format!("exit {code:?}"))
            } else if err.trim().lines().count() != 1 || !err.starts_with("error: ") {
                Some(format!("not one error line: {err:?}"))
            } else if after != expected {
                Some("other files were written".into())
            } else {
                None
            };
            if let Some(p) = problem {
                failures.push(format!("{} {what}: {p}: {}", rel.display(), err.trim()));
            }
            // Put everything back, so that one failure does not cascade.
            std::fs::write(&path, &original).unwrap();
            for (p, bytes) in &before {
                if out.join(p).is_dir() {
                    continue;
                }
                if std::fs::read(out.join(p)).ok().as_ref() != Some(bytes) {
                    std::fs::write(out.join(p), bytes).unwrap();
                }
            }
        }
    }
    eprintln!("damaged-directory cases: {cases}, panics: {panics}, failures: {}", failures.len());
    assert_eq!(panics, 0, "{failures:#?}");
    assert!(failures.is_empty(), "{failures:#?}");
    assert!(cases >= 150, "{cases} cases");
    // A benign edit: a trailing blank line in a front gives the same report.
    let front = out.join("fronts").join("SA-TF.csv");
    let mut text = std::fs::read_to_string(&front).unwrap();
    text.push('\n');
    std::fs::write(&front, &text).unwrap();
    let report = std::fs::read(out.join("report.html")).unwrap();
    common::run_ok(&["report", o]);
    assert_eq!(std::fs::read(out.join("report.html")).unwrap(), report);
}

/// Regression: one short row in points.csv made `report` panic (exit 101).
#[test]
fn a_short_row_in_points_csv_is_an_error_naming_file_and_line() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("opt");
    let o = out.to_str().unwrap();
    common::run_ok(&["optimize", "--out", o, "--pop", "12", "--generations", "2", "--quiet"]);
    let points = out.join("points.csv");
    let mut text = std::fs::read_to_string(&points).unwrap();
    text.push_str("SA-TF,Z\n");
    std::fs::write(&points, text).unwrap();
    let r = common::bin().args(["report", o]).output().unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(err.contains("points.csv: line 5: 2 fields where the header has"), "{err}");
}
