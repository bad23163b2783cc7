//! The configuration's reading, writing and defaults.

use super::*;
use crate::objectives::Objective;

/// The printed bounds are given where the built-in default gives none: the car they
/// make is the same (the paper's Table 2), and so is everything else.
fn same_as_default(c: Config) {
    let d = Config::default();
    assert_eq!(c.car().unwrap(), d.car().unwrap());
    assert_eq!(c.car().unwrap().variables.bounds(), ride::DesignBounds::default().pairs());
    assert_eq!(c.variables.as_deref(), Some(&ride::DESIGN_VARIABLES.map(String::from)[..]));
    assert_eq!(Config { bounds: GivenBounds::new(), variables: None, ..c }, d);
}

#[test]
fn the_printed_default_is_the_built_in_default() {
    same_as_default(Config::parse(DEFAULT_CONFIG).unwrap());
    assert_eq!(Config::default().model, Model::paper(&ride::Vehicle::default(), &ride::Design::W));
}

#[test]
fn the_printed_default_study_is_the_built_in_default() {
    same_as_default(Config::parse(&format!("{DEFAULT_CONFIG}{DEFAULT_STUDY}")).unwrap());
}

#[test]
fn an_empty_file_is_the_default() {
    assert_eq!(Config::parse("").unwrap(), Config::default());
}

#[test]
fn a_config_reads_back_from_its_toml_and_json() {
    let mut c = Config::default();
    c.study.seed = 7;
    c.road.road = AnyRoad::Time(ride::Road::paper_bumps_high());
    c.model = Model::with(ride::model::Family::Half, &[("b_rear", 30.0)]).unwrap();
    c.variables = Some(vec!["c_front".into(), "b_rear".into()]);
    c.bounds.insert("b_rear".into(), (Some(10.0), None));
    // Written with every variable's bounds in full: the same car, and a fixed point.
    let back = Config::parse(&c.to_toml()).unwrap();
    assert_eq!(back.car().unwrap(), c.car().unwrap());
    assert_eq!(back.to_toml(), c.to_toml());
    assert_eq!(Config { bounds: c.bounds.clone(), ..back.clone() }, c);
    let json = serde_json::to_string(&c).unwrap();
    assert_eq!(serde_json::from_str::<Config>(&json).unwrap(), back);
}

#[test]
fn unknown_keys_are_named_with_their_line() {
    let e = Config::parse("[vehicle]\nsprung_mas = 1.0\n").unwrap_err().to_string();
    assert!(e.contains("line 2: vehicle.sprung_mas"), "{e}");
    let e = Config::parse("[vehicle]\nsprung_mass = \"abc\"\n").unwrap_err().to_string();
    assert!(e.contains("vehicle.sprung_mass") && !e.contains('\n'), "{e}");
    let e = Config::parse("[vehicle]\nmodel = \"quarter\"\n\n[suspension]\nk_seat = 1.0\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("line 5: suspension.k_seat") && e.contains("model quarter"), "{e}");
    let e = Config::parse("[design]\nvariables = [\"k_front\", \"sprung_mass\"]\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("bounds.sprung_mass") && e.contains("no default bounds"), "{e}");
}

#[test]
fn partial_tables_keep_the_defaults_of_the_missing_keys() {
    let c =
        Config::parse("[bounds]\nk_front = { lower = 80000.0 }\n[study]\nweights = { SA = 2.0 }\n")
            .unwrap();
    assert_eq!(c.car().unwrap().variables.bounds()[0], (80000.0, 100000.0));
    assert_eq!(c.study.weights.SA, 2.0);
    assert_eq!(c.study.weights.PA, 1.0);
}

#[test]
fn objectives_and_constraints_are_typed_when_read() {
    let c =
        Config::parse("[optimize]\nobjectives = [\"SA\", \"SD\"]\nconstraints = [\"TF<=40000\"]\n")
            .unwrap();
    assert_eq!(c.optimize.objectives[1], Objective::metric(Metric::SuspensionDeflection));
    assert_eq!(c.optimize.constraints[0].bound, 40000.0);
    let e = Config::parse("[optimize]\nobjectives = [\"XX\"]\n").unwrap_err().to_string();
    assert!(e.contains("optimize.objectives") && e.contains("unknown metric \"XX\""), "{e}");
}
