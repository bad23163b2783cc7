//! Every family on every kind of road and every kind of evaluation: peaks on the step, the
//! paper's two bump roads and a profile of one track, the stochastic metrics on class C,
//! histories, comfort, modes, the frequency response — each run finite and decayed, each
//! family's design W; and the road features a family lacks refused, naming it.

use ride::model::{Family, Model, PeakMetric, RmsMetric, Signal};
use ride::spectral::{RandomRoad, RoadClass};
use ride::{Road, RoadProfile, SimOptions};

fn roads() -> Vec<(&'static str, Road)> {
    // A measured-like profile of one track: a ramp up, a dip and a ramp back down.
    let points = vec![(0.0, 0.0), (5.0, 0.02), (6.0, -0.01), (8.0, 0.03), (12.0, 0.0), (40.0, 0.0)];
    vec![
        ("step", Road::paper_step()),
        ("bumps-low", Road::paper_bumps_low()),
        ("bumps-high", Road::paper_bumps_high()),
        ("profile", Road { speed: 15.0, profile: RoadProfile::Profile { points } }),
    ]
}

#[test]
fn every_family_runs_design_w_on_every_road_to_finite_decayed_peaks() {
    for f in Family::ALL {
        let w = Model::new(f);
        for (name, road) in roads() {
            let p = w.peaks(&road, SimOptions::default()).unwrap();
            let codes: Vec<&str> = p.metrics().map(|(m, _)| m.code()).collect();
            assert_eq!(codes, f.peak_metrics().iter().map(|m| m.code()).collect::<Vec<_>>());
            for (m, v) in p.metrics() {
                assert!(v.is_finite() && v > 0.0, "{f} on {name}: {} = {v}", m.code());
            }
            // Decayed: proven final within seconds of the road's last input.
            let last = w.road_input(&road).unwrap().last_event();
            assert!(
                p.decay_time > last && p.decay_time < last + 10.0,
                "{f} {name} {}",
                p.decay_time
            );
            // The safety metrics are sums over the family's wheels.
            let tf: f64 =
                (0..f.wheels()).map(|i| p.peak(Signal::TyreForce(i as u8)).unwrap().value).sum();
            assert_eq!(tf, p.metric(PeakMetric::TyreForce).unwrap());
            eprintln!(
                "{f} on {name}: {:?}",
                p.metrics().map(|(m, v)| format!("{} {v:.5}", m.code())).collect::<Vec<_>>()
            );
        }
        let s = w.stochastic(&RandomRoad::class(RoadClass::C, 20.0)).unwrap();
        let codes: Vec<RmsMetric> = s.metrics().map(|(m, _)| m).collect();
        assert_eq!(codes, f.rms_metrics());
        for (m, v) in s.metrics() {
            assert!(v.is_finite() && v > 0.0, "{f} on class C: {} = {v}", m.code());
        }
        assert_eq!(s.wheels().len(), f.wheels());
        assert!(s
            .wheels()
            .iter()
            .all(|w| w.deflection_velocity > 0.0 && w.deflection_velocity.is_finite()));
        assert_eq!(s.seat_deflection_velocity.is_some(), f.has_seat());
        // av is the seat's weighted value (else the body's) with pitch and roll where present.
        let m = |x: RmsMetric| s.metric(x).unwrap_or(0.0);
        let aw = if f.has_seat() { m(RmsMetric::WeightedSeat) } else { m(RmsMetric::WeightedBody) };
        let av = (aw * aw
            + (0.4 * m(RmsMetric::WeightedPitch)).powi(2)
            + (0.63 * m(RmsMetric::WeightedRoll)).powi(2))
        .sqrt();
        assert!((m(RmsMetric::ComfortTotal) - av).abs() <= 1e-15 * av);
    }
}

#[test]
fn design_variables_of_every_family_reach_its_evaluations() {
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    for f in Family::ALL {
        let vars = ride::DesignVariables::default_for(f);
        let w = Model::new(f);
        for _ in 0..5 {
            let m = vars.with(&w, &vars.sample(&mut rng)).unwrap();
            let p = m.peaks(&Road::paper_bumps_low(), SimOptions::default()).unwrap();
            let q = w.peaks(&Road::paper_bumps_low(), SimOptions::default()).unwrap();
            assert_ne!(
                p.metric(PeakMetric::BodyAcceleration),
                q.metric(PeakMetric::BodyAcceleration)
            );
        }
    }
}

#[test]
fn one_track_families_refuse_a_profile_of_two_tracks_naming_themselves() {
    let two = Road {
        speed: 20.0,
        profile: RoadProfile::TwoTrack {
            points: vec![(0.0, 0.0, 0.0), (1.0, 0.01, 0.02), (9.0, 0.0, 0.0)],
        },
    };
    for f in [Family::Quarter, Family::Half] {
        let e = Model::new(f).peaks(&two, SimOptions::default()).unwrap_err().to_string();
        assert!(
            e.contains(&format!("model {f} drives one track")) && e.contains("distance,height"),
            "{e}"
        );
    }
    for f in [Family::Full, Family::FullSeat] {
        Model::new(f).peaks(&two, SimOptions::default()).unwrap();
    }
}

#[test]
fn histories_name_each_familys_columns_and_its_body_acceleration_is_z_double_dot() {
    for f in Family::ALL {
        let w = Model::new(f);
        let dt = 1e-4;
        let h = w.history(&Road::paper_bumps_low(), dt, 2.0).unwrap();
        let columns = ride::model::ModelHistory::columns(f);
        assert_eq!(h.row(0).len(), columns.len());
        assert_eq!(columns[1], "z");
        assert_eq!(columns.iter().filter(|c| c.starts_with('r')).count(), f.wheels());
        assert_eq!(columns.last().unwrap(), "BA");
        // BA against the second difference of the heave z (column 1), to O(dt²).
        let scale =
            (0..h.len()).map(|k| h.output(k, Signal::BodyAcc).unwrap().abs()).fold(0.0, f64::max);
        for k in (1..h.len() - 1).step_by(997) {
            let z = |k: usize| h.row(k)[1];
            let fd = (z(k + 1) - 2.0 * z(k) + z(k - 1)) / (dt * dt);
            let ba = h.output(k, Signal::BodyAcc).unwrap();
            assert!((fd - ba).abs() < 1e-4 * scale, "{f} at {}: {fd} vs {ba}", h.time(k));
        }
        // The history's maxima are the peaks' (sampled at 0.1 ms, just below).
        let p = w.peaks(&Road::paper_bumps_low(), SimOptions::default()).unwrap();
        for &m in f.peak_metrics() {
            let sampled = (0..h.len()).map(|k| h.quantity(k, m).unwrap().abs()).fold(0.0, f64::max);
            let exact = p.metric(m).unwrap();
            if m.is_comfort() {
                assert!(
                    sampled <= exact * (1.0 + 1e-6) && sampled >= exact * (1.0 - 1e-4),
                    "{f} {m:?}"
                );
            } else {
                // A sum of wheels' maxima bounds the maximum of their sum.
                assert!(sampled <= exact * (1.0 + 1e-6), "{f} {m:?}: {sampled} > {exact}");
            }
        }
    }
}

#[test]
fn comfort_weights_the_seat_where_there_is_one_and_the_body_elsewhere() {
    for f in Family::ALL {
        let c = Model::new(f).comfort(&Road::paper_bumps_low(), 1e-3).unwrap();
        let suffix = if f.has_seat() { "SA" } else { "BA" };
        assert_eq!(c.codes(), ["aw", "VDV", "MTVV", "CF"].map(|x| format!("{x}_{suffix}")));
        let v = c.values;
        assert!(v.aw > 0.0 && v.vdv > 0.0 && v.mtvv >= v.aw && v.crest > 1.0, "{f}: {v:?}");
    }
    // The paper's car's is the seat comfort of the crate's first API, to the bit.
    let legacy = ride::comfort::seat_comfort(
        &ride::Vehicle::default(),
        &ride::Design::W,
        &Road::paper_bumps_low(),
        1e-3,
    )
    .unwrap();
    assert_eq!(
        Model::new(Family::FullSeat).comfort(&Road::paper_bumps_low(), 1e-3).unwrap().values,
        legacy
    );
}

#[test]
fn modes_carry_each_familys_labels() {
    for f in Family::ALL {
        let modes = Model::new(f).modes().unwrap();
        let mut labels: Vec<&str> = modes.iter().map(|m| m.label.as_str()).collect();
        labels.sort();
        let mut want = f.mode_labels().to_vec();
        want.sort();
        assert_eq!(labels, want, "{f}");
        assert!(modes
            .iter()
            .all(|m| (0.5..15.0).contains(&m.natural_frequency) && m.damping_ratio > 0.0));
        // Heave first, wheel hop last.
        assert_eq!(modes[0].label, "heave");
        assert!(modes.last().unwrap().label.starts_with("wheel hop"));
    }
    let car = ride::models::FullCar::new(&ride::Vehicle::default(), &ride::Design::W).unwrap();
    let legacy = ride::modal::modes(&car.mechanism, &ride::modal::FULL_CAR_MODE_LABELS).unwrap();
    assert_eq!(Model::new(Family::FullSeat).modes().unwrap(), legacy);
}

#[test]
fn the_frequency_response_of_every_family_is_the_dense_state_space_formula() {
    use nalgebra::DMatrix;
    use num_complex::Complex64;
    // With inerters and (for the full cars) anti-roll bars: the condensed solve, the
    // inertance in the leaves' coupling, the dense fallback.
    for f in Family::ALL {
        let mut m = Model::new(f);
        for (key, v) in [("b", 40.0), ("b_front", 40.0), ("b_rear", 25.0), ("k_arb_front", 2e4)] {
            let _ = m.set(key, v);
        }
        let mech = m.mechanism();
        let ss = mech.state_space();
        let n2 = ss.a.nrows();
        let grid = [0.3, 1.1, 4.0, 9.7, 30.0];
        let table = m.frequency_response(&grid, None).unwrap();
        for (k, &fk) in grid.iter().enumerate() {
            let w = 2.0 * std::f64::consts::PI * fk;
            let shifted = DMatrix::from_fn(n2, n2, |i, j| {
                (if i == j { Complex64::new(0.0, w) } else { Complex64::new(0.0, 0.0) })
                    - ss.a[(i, j)]
            });
            let lu = shifted.lu();
            for wheel in 0..f.wheels() {
                let b = ss.b_r.column(wheel).map(|v| Complex64::new(v, 0.0));
                let x = lu.solve(&b).unwrap();
                let n = n2 / 2;
                for (o, s) in table.outputs().iter().enumerate() {
                    let want = match *s {
                        Signal::BodyAcc => x[n] * Complex64::new(0.0, w),
                        Signal::PitchAcc => x[n + 1] * Complex64::new(0.0, w),
                        Signal::RollAcc => x[n + 2] * Complex64::new(0.0, w),
                        Signal::SeatAcc => x[n + n - 1] * Complex64::new(0.0, w),
                        Signal::WheelVel(i) => x[n + f.first_wheel() + i as usize],
                        Signal::TyreForce(i) => {
                            let r = if i as usize == wheel { 1.0 } else { 0.0 };
                            (Complex64::new(r, 0.0) - x[f.first_wheel() + i as usize]) * 200_000.0
                        }
                        Signal::SuspDefl(i) => {
                            let g = mech.springs[i as usize].deflection_row(n);
                            (0..n).map(|j| x[j] * g[j]).sum()
                        }
                        Signal::SeatDefl => unreachable!("not a peak output"),
                    };
                    let got = table.at(k, o, wheel);
                    let scale = (0..f.wheels())
                        .map(|w| table.at(k, o, w).norm())
                        .fold(want.norm(), f64::max);
                    assert!(
                        (got - want).norm() <= 1e-9 * scale,
                        "{f} {fk} Hz {s:?} wheel {wheel}: {got} vs {want}"
                    );
                }
            }
        }
    }
}
