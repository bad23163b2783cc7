//! `suspopt iri`: the IRI of each track of a profile file and the expectation of a random
//! road, as CSV `track,IRI` (m/km), the same numbers as the model's functions; bad roads are
//! one line with exit code 2.

mod common;
use common::{bin, run_ok};

fn csv(out: &[u8]) -> Vec<(String, f64)> {
    let text = String::from_utf8_lossy(out);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("track,IRI"));
    lines
        .map(|l| {
            let (t, v) = l.split_once(',').unwrap();
            (t.to_string(), v.parse().unwrap())
        })
        .collect()
}

#[test]
fn the_iri_of_a_profile_file_and_of_a_random_road() {
    let t = tempfile::tempdir().unwrap();
    let road = t.path().join("road.csv");
    let r = road.to_str().unwrap();
    run_ok(&["road", "--class", "C", "--length", "300", "--seed", "4", "--out", r]);
    let printed = csv(&run_ok(&["iri", "--road", r]).stdout);
    let model = ride::Road::from_csv(&road, 20.0).unwrap();
    let expected = ride::iri::tracks_iri(&model.profile).unwrap();
    assert_eq!(printed.len(), 2);
    for ((name, v), e) in printed.iter().zip(&expected) {
        assert_eq!(name, e.track.name());
        assert_eq!(v.to_bits(), e.iri.to_bits(), "{name}");
    }
    // One track.
    let one = t.path().join("one.csv");
    let text: String = std::iter::once("distance,height".to_string())
        .chain((0..400).map(|i| format!("{},{}", i as f64 * 0.1, (i as f64 * 0.37).sin() * 0.003)))
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(&one, text + "\n").unwrap();
    let printed = csv(&run_ok(&["iri", "--road", one.to_str().unwrap()]).stdout);
    assert_eq!(printed[0].0, "height");
    // A spectrum: its expectation, with the band and waviness flags.
    let printed = csv(&run_ok(&["iri", "--road", "iso8608:D", "--waviness", "2.5"]).stdout);
    let mut s = ride::spectral::RoadSpectrum::class(ride::spectral::RoadClass::D);
    s.waviness = 2.5;
    assert_eq!(printed, [("spectrum".to_string(), ride::iri::spectrum_iri(&s).unwrap())]);
}

#[test]
fn a_road_that_is_no_profile_or_spectrum_is_refused_in_one_line() {
    let t = tempfile::tempdir().unwrap();
    let coarse = t.path().join("coarse.csv");
    std::fs::write(&coarse, "distance,height\n0,0\n0.5,0.01\n1,0\n20,0\n").unwrap();
    for (args, says) in [
        (vec!["iri", "--road", "step"], "--road step"),
        (vec!["iri", "--road", "bumps-low"], "not of 2 bumps"),
        (vec!["iri", "--road", "iso8608:C", "--speed", "20"], "--speed"),
        (vec!["iri", "--road", coarse.to_str().unwrap()], "interval"),
        (vec!["iri", "--road", "iso8608:Q"], "iso8608:Q"),
    ] {
        let o = bin().args(&args).current_dir(t.path()).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.lines().count() == 1 && err.contains(says), "{args:?}: {err}");
        assert!(o.stdout.is_empty());
    }
}
