//! The findings of the second hostile sweep that are refusals (each must be one line naming
//! the field, exit 2, nothing written; run by the table test of `hostile.rs`): flags that
//! had no effect, configuration tables that were not tables, settings no design can meet,
//! a road without a work budget, a summary whose settings disagree, and error lines that
//! spanned lines or echoed megabytes.

use std::path::Path;

use crate::common::{bin, run_ok};
use crate::{case, small_optimize, Case};

/// Bad input the second sweep found accepted, or refused without naming the field.
pub fn second_cases() -> Vec<Case> {
    let long = "9".repeat(5000);
    let scenario = |body: &str| format!("[[scenario]]\nname = \"a\"\n{body}");
    let mut out = vec![
        case("frf band on a step road", &["frf", "--design", "w", "--band", "0.1,5", "--out", "f.csv"], &[], "--band applies to random roads"),
        case("frf waviness on a step road", &["frf", "--design", "w", "--waviness", "3", "--out", "f.csv"], &[], "--waviness"),
        case("frf coherence on a step road", &["frf", "--design", "w", "--coherence", "identical", "--out", "f.csv"], &[], "--coherence"),
        case("iri waviness on a profile names only waviness", &["iri", "--road", "p.csv", "--waviness", "3"], &[("p.csv", "distance,height\n0,0\n0.25,0.01\n")], "--waviness applies"),
        case("evaluate --designs with a variable flag", &["evaluate", "--designs", "d.csv", "--k-front", "90000"], &[("d.csv", "k_front,k_rear,c_front,c_rear,k_seat,c_seat\n96861,52310,2460,2281,98935,615\n")], "--k-front"),
        case("vehicle as an array", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", "vehicle = [1, 2]\n")], "vehicle: expected a table"),
        case("vehicle as an empty array", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", "vehicle = []\n")], "vehicle: expected a table"),
        case("study as a number", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", "study = 3\n")], "study: expected a table"),
        case("optimize as an array", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", "optimize = [\"SA\"]\n")], "optimize: expected a table"),
        case("a bound of three values", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", "[bounds]\nk_front = [1.0, 2.0, 3.0]\n")], "bounds.k_front"),
        case("weights as an array", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", "[study]\nweights = [1.0]\n")], "study.weights"),
        case("a weight of the wrong type names its metric", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", "[study]\nweights = { SA = \"x\" }\n")], "study.weights.SA"),
        case("a weight of an unknown metric", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", "[study]\nweights = { XX = 1.0 }\n")], "unknown metric \"XX\""),
        case("a weight of 1e308", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", "[study]\nweights = { SA = 1e308 }\n")], "study.weights.SA = 1e308"),
        case("a scale of 1e-300", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", "[optimize]\nscales = { SA = 1e-300, PA = 1.0, RA = 1.0, TF = 1.0, TV = 1.0, SD = 1.0 }\n")], "optimize.scales.SA"),
        case("a scenario's road that is nowhere, under modes", &["modes", "--design", "w", "--config", "c.toml"], &[("c.toml", &scenario("road = \"nowhere\"\n"))], "scenario[0] (\"a\").road"),
        case("a scenario's negative seat mass, under simulate", &["simulate", "--design", "w", "--config", "c.toml", "--out", "s.csv"], &[("c.toml", &scenario("vehicle = { seat_mass = -1.0 }\n"))], "seat_mass"),
        case("a scenario's vehicle as an array", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", &scenario("vehicle = [2]\n"))], "scenario[0].vehicle"),
        case("a scenario's speed of 500 m/s", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", &scenario("speed = 500.0\n"))], "speed"),
        case("a constraint below zero", &["optimize", "--objectives", "SA,TF", "--constraint", "SD<=-1", "--out", "o"], &[], "no design can meet it"),
        case("a constraint every design meets", &["optimize", "--objectives", "SA,TF", "--constraint", "SD>=0", "--out", "o"], &[], "every design meets it"),
        case("constraints that exclude each other", &["optimize", "--objectives", "SA,TF", "--constraint", "SD<=0.1", "--constraint", "SD>=0.2", "--out", "o"], &[], "no value of SD meets both"),
        case("two upper bounds on one metric", &["optimize", "--objectives", "SA,TF", "--constraint", "SD<=0.2", "--constraint", "SD<=0.3", "--out", "o"], &[], "two upper bounds"),
        case("a pair and its reverse", &["reproduce", "--out", "o", "--config", "c.toml"], &[("c.toml", "[study]\npairs = [[\"SA\", \"TF\"], [\"TF\", \"SA\"], [\"SA\", \"TV\"], [\"SA\", \"SD\"], [\"PA\", \"TF\"], [\"RA\", \"TF\"]]\n")], "in either order"),
        case("road without a work budget", &["road", "--length", "1000", "--spacing", "0.01", "--per-decade", "100000", "--out", "r.csv"], &[], "--per-decade 100000"),
        case("a tiny tyre damping is shown as a number", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", "[vehicle]\ntyre_damping = 5e-324\n")], "c_t = 5e-324"),
        case("a CSV record error is whole", &["evaluate", "--design", "w", "--road", "p.csv"], &[("p.csv", "distance,height\n0,0\n1,0,9\n")], "line 3: 3 fields where the header has 2"),
        case("a path with a newline stays on the line", &["evaluate", "--designs", "x\ny.csv"], &[], "x\\ny.csv"),
        case("a CR-only config stays on the line", &["evaluate", "--design", "w", "--config", "c.toml"], &[("c.toml", "[vehicle]\rsprung_mass = 2000.0\r")], "\\r"),
    ];
    out.push(case(
        "a constraint at zero",
        &["optimize", "--objectives", "SA,TF", "--constraint", "SD<=-0", "--out", "o"],
        &[],
        "no design can meet it",
    ));
    out.push(case(
        "a profile with a 100 m wall",
        &["evaluate", "--design", "w", "--road", "p.csv"],
        &[("p.csv", "distance,height\n0,0\n0.25,100\n0.5,0\n")],
        "the height changes by 100 m over 0.25 m",
    ));
    out.push(case(
        "inline points with a 100 m wall",
        &["evaluate", "--design", "w", "--config", "c.toml"],
        &[(
            "c.toml",
            "[road]\nkind = \"profile\"\npoints = [[0.0, 0.0], [0.25, 100.0], [0.5, 0.0]]\n",
        )],
        "the height changes by 100 m",
    ));
    let huge = case(
        "a 5000-digit speed is not echoed whole",
        &["evaluate", "--design", "w", "--speed", &long],
        &[],
        "more characters)",
    );
    out.push(huge);
    out
}

/// Edits `summary.json` of a finished study with `edit` and expects `report` to refuse it,
/// naming `expect`.
fn refuses_edited_summary(
    t: &Path,
    name: &str,
    edit: impl Fn(&mut serde_json::Value),
    expect: &str,
) {
    let dir = t.join(name);
    let args = small_optimize(&dir);
    run_ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let path = dir.join("summary.json");
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    edit(&mut v);
    std::fs::write(&path, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    let before = std::fs::read(dir.join("report.html")).unwrap();
    let out = bin().arg("report").arg(&dir).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{name}: {err}");
    assert!(err.contains(expect) && err.lines().count() == 1, "{name}: {err}");
    assert_eq!(std::fs::read(dir.join("report.html")).unwrap(), before, "{name}: report rewritten");
}

#[test]
fn report_refuses_a_summary_whose_settings_disagree() {
    let t = tempfile::tempdir().unwrap();
    let t = t.path();
    refuses_edited_summary(t, "pop0", |v| v["population"] = 0.into(), "field population = 0");
    refuses_edited_summary(
        t,
        "gens",
        |v| v["generations"] = 3.into(),
        "field generations = 3, but its config's study.generations",
    );
    refuses_edited_summary(
        t,
        "mass",
        |v| v["config"]["vehicle"]["sprung_mass"] = (-5.0).into(),
        "sprung_mass",
    );
    refuses_edited_summary(t, "w", |v| v["W"][0] = (-1.0).into(), "field W");
    refuses_edited_summary(t, "cmd", |v| v["command"] = "reproduce".into(), "field command");
    refuses_edited_summary(t, "ver", |v| v["suspopt"] = "9.9.9".into(), "field suspopt");
    // The unedited directory still reports.
    let ok = t.join("ok");
    let args = small_optimize(&ok);
    run_ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
    run_ok(&["report", ok.to_str().unwrap()]);
}
