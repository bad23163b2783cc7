//! Time-domain ride against independent references: the Wk channel appended to the state
//! reproduces |Wk(f)| on a sinusoid and the exact history's outputs; on long synthetic
//! roads the time averages of aw_SA, rms_TF and rms_SD agree with the stochastic metrics of
//! the same spectrum (SPEC §7).

use std::f64::consts::PI;

use ride::comfort::{weighted_seat, TimeComfort};
use ride::models::FullCar;
use ride::road::{Piece, RoadInput};
use ride::spectral::synthesis::{synthesize, SynthesisOptions};
use ride::spectral::{stochastic, RandomRoad, RoadClass, RoadSpectrum, Weighting};
use ride::{Design, RideOutput, Road, RoadProfile, SimOptions, Vehicle, Wheel};

/// Every wheel on `amp·sin(2π f t)` from t = 0.
fn sine_input(f: f64, amp: f64) -> RoadInput {
    let piece = Piece { start: 0.0, alpha: 0.0, beta: 0.0, gamma: 0.0, eta: amp };
    RoadInput { omega: 2.0 * PI * f, initial: vec![0.0; 4], wheels: vec![vec![piece]; 4] }
}

#[test]
fn the_weighted_channel_has_the_gain_of_wk_on_a_sinusoid() {
    let sim = FullCar::new(&Vehicle::default(), &Design::W)
        .unwrap()
        .simulator(SimOptions::default())
        .unwrap();
    let seat = RideOutput::SeatAcc.index();
    for f in [0.8, 2.0, 4.0, 8.0, 16.0] {
        let (mut peak_y, mut peak_w) = (0.0f64, 0.0f64);
        let step = 1.0 / (f * 400.0);
        sim.weighted_run(
            &sine_input(f, 0.01),
            seat,
            &Weighting::Wk.state_space(),
            step,
            40.0,
            |s| {
                // Steady state: transients of the car and of the 0.4 Hz high-pass are long gone.
                if s.time >= 30.0 {
                    peak_y = peak_y.max(s.outputs[seat].abs());
                    peak_w = peak_w.max(s.weighted.abs());
                }
            },
        )
        .unwrap();
        let gain = peak_w / peak_y;
        let expected = Weighting::Wk.magnitude(f);
        // Sampled peaks at 400 samples per period are within (π/400)²/2 = 3e-5 of the true.
        assert!((gain / expected - 1.0).abs() < 1e-4, "f = {f}: {gain} vs |Wk| = {expected}");
    }
}

#[test]
fn the_augmented_run_has_the_outputs_of_the_exact_history() {
    let v = Vehicle::default();
    let sim = FullCar::new(&v, &Design::W).unwrap().simulator(SimOptions::default()).unwrap();
    for road in [Road::paper_step(), Road::paper_bumps_high()] {
        let input = road.input(&v);
        let hist = sim.history(&input, 1e-3, 3.0).unwrap();
        let mut k = 0;
        sim.weighted_run(&input, 0, &Weighting::Wk.state_space(), 1e-3, 3.0, |s| {
            for (o, (a, b)) in s.outputs.iter().zip(&hist.outputs[k]).enumerate() {
                let scale = hist.outputs.iter().map(|y| y[o].abs()).fold(0.0, f64::max);
                assert!((a - b).abs() <= 1e-8 * scale, "output {o} at t = {}: {a} vs {b}", s.time);
            }
            k += 1;
        })
        .unwrap();
        assert_eq!(k, hist.time.len());
    }
}

#[test]
fn long_synthetic_roads_give_the_stochastic_metrics_in_the_time_domain() {
    let v = Vehicle::default();
    let speed = 20.0;
    // The band stops at 2 cycles/m so that the linear interpolation between profile points
    // (0.05 m apart) passes the whole band: its PSD loss is sinc²(n·Δs) ≥ 0.967.
    let spectrum = RoadSpectrum { band: (0.01, 2.0), ..RoadSpectrum::class(RoadClass::C) };
    let random = RandomRoad { speed, spectrum };
    let reference = stochastic(&v, &Design::W, &random).unwrap().metrics;
    let sim = FullCar::new(&v, &Design::W).unwrap().simulator(SimOptions::default()).unwrap();
    // Four independent 5 km roads (20 km in all): the time average of a mean square over a
    // length L has a relative spread of about 1/√(L·B) for a response of bandwidth B
    // cycles/m; 20 km brings it to about 3 % for the body-mode-dominated deflection. The
    // issue asks for 5 %; measured: 0.5 %, 0.3 %, 0.1 %, asserted within 2 %.
    let (mut sq_aw, mut sq_tf, mut sq_sd, mut time) = (0.0, [0.0; 4], [0.0; 4], 0.0);
    let step = 2e-3;
    for seed in 1..=4 {
        let opts = SynthesisOptions { length: 5000.0, spacing: 0.05, seed, per_decade: 500 };
        let points = synthesize(&spectrum, v.track_width, &opts).unwrap();
        let road = Road { speed, profile: RoadProfile::TwoTrack { points } };
        let input = road.input(&v);
        // Skip the first 5 s (the car starts at rest) and stop when the rear wheels leave.
        let (t0, t1) = (5.0, 5000.0 / speed);
        let mut a = Vec::new();
        sim.weighted_run(
            &input,
            RideOutput::SeatAcc.index(),
            &Weighting::Wk.state_space(),
            step,
            t1,
            |s| {
                if s.time >= t0 {
                    a.push(s.weighted);
                    for w in Wheel::ALL {
                        let i = w.index();
                        sq_tf[i] += s.outputs[RideOutput::TyreForce(w).index()].powi(2) * step;
                        sq_sd[i] += s.outputs[RideOutput::SuspDefl(w).index()].powi(2) * step;
                    }
                }
            },
        )
        .unwrap();
        let c = TimeComfort::of_samples(&a, step).unwrap();
        let span = step * (a.len() - 1) as f64;
        sq_aw += c.aw * c.aw * span;
        time += span;
    }
    let aw = (sq_aw / time).sqrt();
    let tf = sq_tf.iter().fold(0.0f64, |m, s| m.max((s / time).sqrt()));
    let sd = sq_sd.iter().fold(0.0f64, |m, s| m.max((s / time).sqrt()));
    for (name, got, want) in [
        ("aw_SA", aw, reference.aw_SA),
        ("rms_TF", tf, reference.rms_TF),
        ("rms_SD", sd, reference.rms_SD),
    ] {
        eprintln!("{name}: time domain {got:.6}, stochastic {want:.6}, ratio {:.4}", got / want);
        assert!((got / want - 1.0).abs() < 0.02, "{name}: {got} vs stochastic {want}");
    }
}

#[test]
fn comfort_values_of_the_paper_roads_obey_their_inequalities() {
    let v = Vehicle::default();
    for road in [Road::paper_step(), Road::paper_bumps_low(), Road::paper_bumps_high()] {
        let c = ride::comfort::seat_comfort(&v, &Design::W, &road, 1e-3).unwrap();
        let t = ride::comfort::run_duration(&v, &road);
        // Hölder: ∫a⁴ ≥ (∫a²)²/T, so VDV ≥ aw·T^¼; a 1 s window's mean square somewhere
        // reaches the run's (the windows tile it), and the peak exceeds the RMS.
        assert!(c.vdv >= c.aw * t.powf(0.25) * (1.0 - 1e-9), "{road:?}: {c:?}");
        assert!(c.mtvv >= c.aw * (1.0 - 1e-9) && c.crest > 1.0, "{c:?}");
    }
    let a = weighted_seat(&v, &Design::W, &Road::paper_bumps_low(), 1e-3, 1.0).unwrap();
    assert_eq!(a.len(), 1001);
    assert_eq!(a[0], 0.0);
}
