//! Bad random roads, synthetic-road and frequency-response flags, and two-track profiles.

use super::{case, Case};

pub fn random_cases() -> Vec<Case> {
    let mut out = Vec::new();
    let ev = |road: &str| {
        vec!["evaluate".to_string(), "--design".into(), "w".into(), "--road".into(), road.into()]
    };
    for (name, road, expect) in [
        ("class letter", "iso8608:Q", "iso8608:Q"),
        ("class two letters", "iso8608:CD", "iso8608:CD"),
        ("gd0 zero", "iso8608:0", "G_d(n0)"),
        ("gd0 negative", "iso8608:-1e-4", "G_d(n0)"),
        ("gd0 NaN", "iso8608:NaN", "G_d(n0)"),
        ("gd0 inf", "iso8608:inf", "G_d(n0)"),
        ("class empty", "iso8608:", "iso8608"),
    ] {
        let args = ev(road);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        out.push(case(name, &args, &[], expect));
    }
    for (name, extra, expect) in [
        ("band reversed", &["--band", "1,0.5"][..], "band"),
        ("band zero", &["--band", "0,10"], "band"),
        ("band negative", &["--band=-1,10"], "band"),
        ("band one number", &["--band", "0.5"], "--band"),
        ("band NaN", &["--band", "NaN,10"], "band"),
        ("waviness zero", &["--waviness", "0"], "waviness"),
        ("waviness negative", &["--waviness", "-2"], "waviness"),
        ("waviness NaN", &["--waviness", "NaN"], "waviness"),
        ("coherence unknown", &["--coherence", "partial"], "--coherence"),
        ("speed zero", &["--speed", "0"], "speed"),
        ("speed negative", &["--speed", "-20"], "speed"),
        ("speed NaN", &["--speed", "NaN"], "speed"),
    ] {
        let mut args = ev("iso8608:C");
        args.extend(extra.iter().map(|s| s.to_string()));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        out.push(case(name, &args, &[], expect));
    }
    out.push(case(
        "spectrum flags on a step",
        &["evaluate", "--design", "w", "--road", "step", "--band", "0.1,1"],
        &[],
        "random roads",
    ));
    out.push(case(
        "comfort on a spectrum",
        &["evaluate", "--design", "w", "--road", "iso8608:C", "--comfort"],
        &[],
        "--comfort",
    ));
    out.push(case(
        "simulate on a spectrum",
        &["simulate", "--design", "w", "--road", "iso8608:C", "--out", "s.csv"],
        &[],
        "suspopt road",
    ));
    out.push(case(
        "random objective without a random road",
        &["optimize", "--objectives", "aw_SA,rms_TF", "--out", "o", "--pop", "8"],
        &[],
        "aw_SA",
    ));
    out.push(case(
        "random constraint on a step",
        &[
            "optimize",
            "--objectives",
            "SA,TF",
            "--constraint",
            "rms_SD<=0.02",
            "--out",
            "o",
            "--pop",
            "8",
        ],
        &[],
        "rms_SD",
    ));
    for (name, extra, expect) in [
        ("road class", &["--class", "Z"][..], "--class"),
        ("road gd0", &["--gd0", "0"], "--gd0"),
        ("road band", &["--band", "2,1"], "band"),
        ("road band above spacing", &["--band", "0.01,20"], "spacing"),
        ("road waviness", &["--waviness", "0"], "waviness"),
        ("road length", &["--length", "0"], "--length"),
        ("road length NaN", &["--length", "NaN"], "--length"),
        ("road too many points", &["--length", "1e6", "--spacing", "0.001"], "points"),
        ("road spacing", &["--spacing", "-0.05"], "--spacing"),
        ("road seed", &["--seed", "9007199254740992"], "--seed"),
        ("road per decade", &["--per-decade", "0"], "--per-decade"),
        ("road coherence", &["--coherence", "x"], "--coherence"),
    ] {
        let mut args = vec!["road", "--out", "r.csv"];
        args.extend(extra.iter().copied());
        out.push(case(name, &args, &[], expect));
    }
    for (name, extra, expect) in [
        ("frf fmin", &["--fmin", "0"][..], "--fmin"),
        ("frf fmax below fmin", &["--fmin", "10", "--fmax", "1"], "frequency"),
        ("frf fmax NaN", &["--fmax", "NaN"], "--fmax"),
        ("frf points", &["--points", "1"], "--points"),
        ("frf too many points", &["--points", "100001"], "--points"),
        ("frf no design", &["--k-front", "1e5"], "--k-rear"),
        ("frf bad road", &["--road", "iso8608:J"], "iso8608:J"),
    ] {
        let mut args = vec!["frf", "--out", "f.csv"];
        if !extra.contains(&"--k-front") {
            args.extend(["--design", "w"]);
        }
        args.extend(extra.iter().copied());
        out.push(case(name, &args, &[], expect));
    }
    let two = |body: &str| format!("distance,left,right\n{body}");
    for (name, body, expect) in [
        ("two-track distances repeat", two("0,0,0\n1,0.01,0\n1,0.02,0\n2,0,0\n"), "increase"),
        ("two-track distances fall", two("0,0,0\n2,0.01,0\n1,0.02,0\n"), "increase"),
        ("two-track short row", two("0,0,0\n1,0.01\n2,0,0\n"), "p.csv"),
        ("two-track NaN", two("0,0,0\n1,NaN,0\n2,0,0\n"), "left"),
        ("two-track right garbage", two("0,0,0\n1,0,x\n2,0,0\n"), "right"),
        ("two-track one point", two("0,0,0\n"), "2 points"),
        ("two-track huge height", two("0,0,0\n1,0,1e9\n"), "height"),
        ("mixed header", "distance,height,right\n0,0,0\n1,0,0\n".to_string(), "header"),
    ] {
        out.push(case(
            name,
            &["evaluate", "--design", "w", "--road", "p.csv"],
            &[("p.csv", &body)],
            expect,
        ));
    }
    out.push(case(
        "config iso8608 bad class",
        &["evaluate", "--design", "w", "--config", "c.toml"],
        &[("c.toml", "[road]\nkind = \"iso8608\"\nclass = \"K\"\n")],
        "class",
    ));
    out.push(case(
        "config iso8608 gd0 negative",
        &["evaluate", "--design", "w", "--config", "c.toml"],
        &[("c.toml", "[road]\nkind = \"iso8608\"\ngd0 = -1.0\n")],
        "gd0",
    ));
    out.push(case(
        "config iso8608 band reversed",
        &["evaluate", "--design", "w", "--config", "c.toml"],
        &[("c.toml", "[road]\nkind = \"iso8608\"\nband = [10.0, 0.01]\n")],
        "band",
    ));
    out.push(case(
        "config iso8608 unknown coherence",
        &["evaluate", "--design", "w", "--config", "c.toml"],
        &[("c.toml", "[road]\nkind = \"iso8608\"\ncoherence = \"some\"\n")],
        "coherence",
    ));
    out
}

/// Bad scenarios, aggregates and NSGA-III settings.
pub fn scenario_cases() -> Vec<Case> {
    let opt = ["optimize", "--config", "c.toml", "--out", "o", "--pop", "8", "--generations", "1"];
    let mut out = Vec::new();
    for (name, toml, expect) in [
        ("scenario name twice", "[[scenario]]\nname = \"a\"\n[[scenario]]\nname = \"a\"\n", "twice"),
        ("scenario name with a space", "[[scenario]]\nname = \"a b\"\n", "name"),
        ("scenario name max", "[[scenario]]\nname = \"max\"\n", "name"),
        ("scenario name empty", "[[scenario]]\nname = \"\"\n", "name"),
        ("scenario without a name", "[[scenario]]\nspeed = 20.0\n", "name"),
        ("scenario unknown key", "[[scenario]]\nname = \"a\"\nload = 3\n", "load"),
        ("scenario unknown vehicle key", "[[scenario]]\nname = \"a\"\nvehicle = { mass = 3.0 }\n", "mass"),
        ("scenario negative mass", "[[scenario]]\nname = \"a\"\nvehicle = { sprung_mass = -5.0 }\n", "sprung_mass"),
        ("scenario NaN inertia", "[[scenario]]\nname = \"a\"\nvehicle = { pitch_inertia = nan }\n", "pitch_inertia"),
        ("scenario zero weight", "[[scenario]]\nname = \"a\"\nweight = 0.0\n", "weight"),
        ("scenario negative weight", "[[scenario]]\nname = \"a\"\nweight = -1.0\n", "weight"),
        ("scenario NaN weight", "[[scenario]]\nname = \"a\"\nweight = nan\n", "weight"),
        ("scenario zero speed", "[[scenario]]\nname = \"a\"\nspeed = 0.0\n", "speed"),
        ("scenario bad road", "[[scenario]]\nname = \"a\"\nroad = \"iso8608:Q\"\n", "iso8608:Q"),
        ("scenario missing road file", "[[scenario]]\nname = \"a\"\nroad = \"none.csv\"\n", "none.csv"),
        (
            "objective on an unknown scenario",
            "[[scenario]]\nname = \"a\"\n[optimize]\nobjectives = [\"SA@b\", \"TF@a\"]\n",
            "\"b\"",
        ),
        (
            "aggregate over no scenarios",
            "[optimize]\nobjectives = [\"SA@max\", \"TF\"]\n",
            "no scenarios to aggregate",
        ),
        (
            "mean over no scenarios",
            "[optimize]\nobjectives = [\"SA@mean\", \"TF\"]\n",
            "no scenarios to aggregate",
        ),
        (
            "constraint on an unknown scenario",
            "[[scenario]]\nname = \"a\"\n[optimize]\nobjectives = [\"SA@a\", \"TF@a\"]\nconstraints = [\"SD@z<=0.2\"]\n",
            "\"z\"",
        ),
        (
            "plain code among scenarios",
            "[[scenario]]\nname = \"a\"\n[[scenario]]\nname = \"b\"\n[optimize]\nobjectives = [\"SA\", \"TF@max\"]\n",
            "say where",
        ),
        (
            "random metric in a step scenario",
            "[[scenario]]\nname = \"a\"\n[optimize]\nobjectives = [\"aw_SA@a\", \"TF@a\"]\n",
            "random road",
        ),
        ("partitions zero", "[study]\npartitions = 0\n[optimize]\nobjectives = [\"SA\", \"PA\", \"RA\"]\n", "partitions"),
        (
            "population below the directions",
            "[study]\npartitions = 12\n[optimize]\nobjectives = [\"SA\", \"PA\", \"RA\"]\n",
            "reference directions",
        ),
        ("unknown algorithm", "[study]\nalgorithm = \"nsga4\"\n", "algorithm"),
    ] {
        out.push(case(name, &opt, &[("c.toml", toml)], expect));
    }
    out.push(case(
        "--partitions too many for --pop",
        &[
            "optimize",
            "--objectives",
            "SA,PA,RA",
            "--partitions",
            "12",
            "--pop",
            "40",
            "--out",
            "o",
        ],
        &[],
        "reference directions",
    ));
    out.push(case(
        "--algorithm unknown",
        &["optimize", "--algorithm", "moead", "--out", "o"],
        &[],
        "--algorithm",
    ));
    out.push(case(
        "NSGA-III with too small a population for its objectives",
        &["optimize", "--objectives", "SA,PA,RA,TF,TV,SD", "--pop", "4", "--out", "o"],
        &[],
        "reference directions",
    ));
    out
}
