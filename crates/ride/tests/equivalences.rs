//! Families against each other and against hand calculations:
//!
//! - the half car is half of the full car on identical left and right tracks (twice its
//!   masses and pitch inertia, no roll excited): every shared metric equal, the full car's
//!   peak sums twice the half car's;
//! - an anti-roll bar does nothing on identical tracks (the struts' deflections are equal)
//!   and rolls the paper's car, whose seat sits off the centre line; the roll mode's
//!   frequency is that of the coupled roll problem solved by hand;
//! - the static tyre loads and strut deflections are those of the lever rule and moment
//!   balance.

use nalgebra::{Matrix3, SymmetricEigen};
use ride::model::{Family, Model, PeakMetric, RmsMetric, Signal};
use ride::spectral::stochastic::resonances;
use ride::spectral::{Coherence, PreparedRoad, RandomRoad, RoadClass, RoadSpectrum};
use ride::{Road, RoadProfile, SimOptions};

/// A one-track profile and the same under both sides as two tracks.
fn profiles() -> (Road, Road) {
    let points = [(0.0, 0.0), (3.0, 0.03), (3.5, -0.01), (6.0, 0.02), (9.0, 0.0), (30.0, 0.0)];
    let one = Road { speed: 18.0, profile: RoadProfile::Profile { points: points.to_vec() } };
    let two = Road {
        speed: 18.0,
        profile: RoadProfile::TwoTrack { points: points.iter().map(|&(s, h)| (s, h, h)).collect() },
    };
    (one, two)
}

/// A design of the half car and the full car made of two of it.
fn half_and_full() -> (Model, Model) {
    let mut half = Model::new(Family::Half);
    for (k, v) in [("k_front", 80_000.0), ("c_rear", 1900.0), ("b_front", 35.0), ("b_rear", 12.0)] {
        half.set(k, v).unwrap();
    }
    let mut full = Model::new(Family::Full);
    for (spec, v) in half.parameters() {
        let v = match spec.name {
            "sprung_mass" | "pitch_inertia" => 2.0 * v,
            _ => v,
        };
        full.set(spec.name, v).unwrap();
    }
    (half, full)
}

fn close(a: f64, b: f64, rel: f64, what: &str) {
    assert!((a - b).abs() <= rel * b.abs(), "{what}: {a} vs {b} ({:.1e})", a / b - 1.0);
}

#[test]
fn the_half_car_is_half_of_the_full_car_on_identical_tracks() {
    let (half, full) = half_and_full();
    let (one, two) = profiles();
    // One grid for both, so that their maxima are searched at the same samples.
    let opts = SimOptions { step: Some(0.003), ..SimOptions::default() };
    let (h, f) = (half.peaks(&one, opts).unwrap(), full.peaks(&two, opts).unwrap());
    for m in [PeakMetric::PitchAcceleration, PeakMetric::BodyAcceleration] {
        close(f.metric(m).unwrap(), h.metric(m).unwrap(), 1e-9, m.code());
    }
    for m in [PeakMetric::TyreForce, PeakMetric::WheelVelocity, PeakMetric::SuspensionDeflection] {
        close(f.metric(m).unwrap(), 2.0 * h.metric(m).unwrap(), 1e-9, m.code());
    }
    for (fw, hw) in [(0, 0), (1, 0), (2, 1), (3, 1)] {
        let (a, b) =
            (f.peak(Signal::TyreForce(fw)).unwrap(), h.peak(Signal::TyreForce(hw)).unwrap());
        close(a.value, b.value, 1e-9, "TF per wheel");
    }
    assert!(
        f.metric(PeakMetric::RollAcceleration).unwrap()
            < 1e-9 * f.metric(PeakMetric::PitchAcceleration).unwrap()
    );
    // On a random road with identical tracks, by the converged reference (the fast paths,
    // whose panels differ, agree to their own accuracy).
    let spectrum =
        RoadSpectrum { coherence: Coherence::Identical, ..RoadSpectrum::class(RoadClass::C) };
    let road = RandomRoad { speed: 15.0, spectrum };
    let reference =
        |m: &Model| m.stochastic_reference(&PreparedRoad::for_model(m, &road).unwrap()).unwrap();
    let (hr, fr) = (reference(&half), reference(&full));
    let (hf, ff) = (half.stochastic(&road).unwrap(), full.stochastic(&road).unwrap());
    for &m in Family::Half.rms_metrics() {
        // Two half cars' dampers dissipate twice one's power; the rest is per wheel or body.
        let twice = if m == RmsMetric::DamperPower { 2.0 } else { 1.0 };
        let (a, b) = (fr.metric(m).unwrap(), twice * hr.metric(m).unwrap());
        close(a, b, 1e-9, m.code());
        close(ff.metric(m).unwrap(), twice * hf.metric(m).unwrap(), 2e-4, m.code());
    }
    for (fw, hw) in [(0, 0), (1, 0), (2, 1), (3, 1)] {
        let (a, b) = (fr.wheels()[fw], hr.wheels()[hw]);
        close(a.deflection_velocity, b.deflection_velocity, 1e-9, "SD velocity");
        close(a.wheel_velocity, b.wheel_velocity, 1e-9, "TV per wheel");
    }
    assert!(fr.metric(RmsMetric::Roll).unwrap() < 1e-8 * fr.metric(RmsMetric::Pitch).unwrap());
}

#[test]
fn an_anti_roll_bar_does_nothing_on_identical_tracks_and_rolls_the_paper_car() {
    let (_, two) = profiles();
    let opts = SimOptions { step: Some(0.003), ..SimOptions::default() };
    let plain = Model::new(Family::Full);
    let barred =
        Model::with(Family::Full, &[("k_arb_front", 40_000.0), ("k_arb_rear", 15_000.0)]).unwrap();
    let (a, b) = (plain.peaks(&two, opts).unwrap(), barred.peaks(&two, opts).unwrap());
    for &m in Family::Full.peak_metrics().iter().filter(|m| **m != PeakMetric::RollAcceleration) {
        close(b.metric(m).unwrap(), a.metric(m).unwrap(), 1e-12, m.code());
    }
    // Its frequency response to both tracks moving together: unchanged.
    let grid = [0.7, 1.9, 6.0, 11.0];
    let (ta, tb) = (
        plain.frequency_response(&grid, None).unwrap(),
        barred.frequency_response(&grid, None).unwrap(),
    );
    for k in 0..grid.len() {
        let sum = |t: &ride::model::ResponseTable, o: usize| {
            (0..4).map(|w| t.at(k, o, w)).sum::<num_complex::Complex64>()
        };
        let pitch = ta.outputs().iter().position(|s| *s == Signal::PitchAcc).unwrap();
        for (o, s) in ta.outputs().iter().enumerate() {
            let (x, y) = (sum(&ta, o), sum(&tb, o));
            if *s == Signal::RollAcc {
                // Zero to rounding, with the bar or without.
                assert!(x.norm().max(y.norm()) <= 1e-12 * sum(&ta, pitch).norm(), "{x} {y}");
            } else {
                assert!((x - y).norm() <= 1e-12 * x.norm(), "{s:?}: {x} vs {y}");
            }
        }
    }
    let spectrum =
        RoadSpectrum { coherence: Coherence::Identical, ..RoadSpectrum::class(RoadClass::C) };
    let road = RandomRoad { speed: 20.0, spectrum };
    let reference =
        |m: &Model| m.stochastic_reference(&PreparedRoad::for_model(m, &road).unwrap()).unwrap();
    let (ra, rb) = (reference(&plain), reference(&barred));
    for (m, v) in
        ra.metrics().filter(|(m, _)| !matches!(m, RmsMetric::Roll | RmsMetric::WeightedRoll))
    {
        close(rb.metric(m).unwrap(), v, 1e-9, m.code());
    }
    // On the paper's car the seat's lateral offset rolls the body: the bar acts.
    let paper = Model::new(Family::FullSeat);
    let paper_barred = Model::with(Family::FullSeat, &[("k_arb_front", 40_000.0)]).unwrap();
    let (p, q) = (paper.peaks(&two, opts).unwrap(), paper_barred.peaks(&two, opts).unwrap());
    let ra = |x: &ride::model::ModelPeaks| x.metric(PeakMetric::RollAcceleration).unwrap();
    assert!((ra(&q) / ra(&p) - 1.0).abs() > 0.01, "{} vs {}", ra(&q), ra(&p));
}

/// The full car's roll mode by hand. In the antisymmetric motions (no heave or pitch, by
/// symmetry) the coordinates are the roll φ and each axle's wheel motion w (`z_R = w`,
/// `z_L = −w`); with h = d/2 an axle's struts store `k (hφ − w)²`, its bar
/// `½ (k_arb/d²)(2(hφ − w))² = (k_arb/(2h²)) (hφ − w)²`, its tyres `k_t w²`; the kinetic
/// energy is `½ I_y φ̇² + m ẇ²` per axle. With `κ = k + k_arb/(2h²)`:
/// `K = [[2h²(κ_f + κ_r), −2hκ_f, −2hκ_r], [−2hκ_f, 2(κ_f + k_t), 0], [−2hκ_r, 0, 2(κ_r + k_t)]]`,
/// `M = diag(I_y, 2m_f, 2m_r)`; wheels held, the roll stiffness is `K_φφ = Σ (k_arb + k d²/2)`.
fn roll_by_hand(m: &Model) -> (f64, f64) {
    let v = |k: &str| m.get(k).unwrap();
    let h = v("track_width") / 2.0;
    let kt = v("tyre_stiffness");
    let kf = v("k_front") + v("k_arb_front") / (2.0 * h * h);
    let kr = v("k_rear") + v("k_arb_rear") / (2.0 * h * h);
    let k = Matrix3::new(
        2.0 * h * h * (kf + kr),
        -2.0 * h * kf,
        -2.0 * h * kr,
        -2.0 * h * kf,
        2.0 * (kf + kt),
        0.0,
        -2.0 * h * kr,
        0.0,
        2.0 * (kr + kt),
    );
    let mass = [v("roll_inertia"), 2.0 * v("front_wheel_mass"), 2.0 * v("rear_wheel_mass")];
    let kn = Matrix3::from_fn(|i, j| k[(i, j)] / (mass[i] * mass[j]).sqrt());
    let lowest = SymmetricEigen::new(kn).eigenvalues.min();
    let two_pi = 2.0 * std::f64::consts::PI;
    let held = (v("k_arb_front") + v("k_arb_rear") + (v("k_front") + v("k_rear")) * 2.0 * h * h)
        / v("roll_inertia");
    (lowest.sqrt() / two_pi, held.sqrt() / two_pi)
}

#[test]
fn the_roll_mode_is_the_hand_calculated_one() {
    // Nearly undamped (the least damping the model allows), so that |λ| is the undamped
    // frequency to ~ζ².
    let base = [("c_front", 10.0), ("c_rear", 10.0)];
    for bars in [(0.0, 0.0), (30_000.0, 0.0), (25_000.0, 12_000.0)] {
        let mut m = Model::with(Family::Full, &base).unwrap();
        m.set("k_arb_front", bars.0).unwrap();
        m.set("k_arb_rear", bars.1).unwrap();
        for kt in [200_000.0, 1e8] {
            // With stiff tyres the wheels stay put: the roll stiffness k_arb + k d²/2 per axle.
            m.set("tyre_stiffness", kt).unwrap();
            let (coupled, held) = roll_by_hand(&m);
            // The model's undamped modes (its eigenproblem Kφ = ω²Mφ), one the roll mode.
            let undamped = resonances::<7>(&m.mechanism()).unwrap();
            let distance = |f: f64| (f - coupled).abs();
            let nearest = undamped
                .iter()
                .map(|r| r.0)
                .min_by(|x, y| distance(*x).total_cmp(&distance(*y)))
                .unwrap();
            close(nearest, coupled, 1e-10, "undamped roll mode");
            // Its damped mode labelled roll: |λ| within ~ζ² of it.
            let roll = m.modes().unwrap().into_iter().find(|x| x.label == "roll").unwrap();
            close(roll.natural_frequency, coupled, 1e-6, "roll mode");
            if kt > 1e7 {
                close(coupled, held, 2e-3, "roll mode, wheels held");
            }
            let f = roll.natural_frequency;
            eprintln!(
                "bars {bars:?}, k_t {kt}: roll {f:.9} Hz, by hand {coupled:.9}, held {held:.6}"
            );
        }
    }
}

#[test]
fn static_loads_are_the_lever_rule_and_moment_balance() {
    let g = ride::model::GRAVITY;
    // Quarter car: the tyre carries both masses; the strut the body.
    let q = Model::with(Family::Quarter, &[("b", 50.0)]).unwrap();
    let s = q.statics().unwrap();
    let (ms, mu, k) =
        (q.get("sprung_mass").unwrap(), q.get("wheel_mass").unwrap(), q.get("k").unwrap());
    close(s.tyre_loads[0], (ms + mu) * g, 1e-12, "quarter F_s");
    close(s.strut_deflections[0], -ms * g / k, 1e-12, "quarter δ_s");
    // Half car: the lever rule, front b/(a+b) and rear a/(a+b) of the body.
    let h = Model::with(Family::Half, &[("b_rear", 80.0), ("k_rear", 40_000.0)]).unwrap();
    let s = h.statics().unwrap();
    let v = |m: &Model, k: &str| m.get(k).unwrap();
    let (a, b, ms) = (v(&h, "cg_to_front_axle"), v(&h, "cg_to_rear_axle"), v(&h, "sprung_mass"));
    let front = ms * g * b / (a + b);
    let rear = ms * g * a / (a + b);
    close(s.tyre_loads[0], front + v(&h, "front_wheel_mass") * g, 1e-12, "half front");
    close(s.tyre_loads[1], rear + v(&h, "rear_wheel_mass") * g, 1e-12, "half rear");
    close(s.strut_deflections[0], -front / v(&h, "k_front"), 1e-12, "half δ front");
    close(s.strut_deflections[1], -rear / v(&h, "k_rear"), 1e-12, "half δ rear");
    // Full car without seat: by symmetry each wheel of an axle carries half its share.
    let f = Model::with(Family::Full, &[("k_arb_front", 20_000.0)]).unwrap();
    let s = f.statics().unwrap();
    let ms = v(&f, "sprung_mass");
    for (i, share, wheel) in [
        (0, b, "front_wheel_mass"),
        (1, b, "front_wheel_mass"),
        (2, a, "rear_wheel_mass"),
        (3, a, "rear_wheel_mass"),
    ] {
        close(
            s.tyre_loads[i],
            ms * g * share / (a + b) / 2.0 + v(&f, wheel) * g,
            1e-12,
            "full F_s",
        );
    }
    // The paper's car: the seat off the centre line. The body (with the seat, which hangs on
    // it) is balanced by the four strut forces F_i = −k_i δ_i: in force, in pitch about the
    // centre of gravity, in roll; and the body is rigid, so the corners' strut-plus-tyre
    // deflections lie in a plane (no warp). The tyres carry the struts and the wheels.
    let p = Model::with(Family::FullSeat, &[("k_arb_rear", 10_000.0), ("b_front", 30.0)]).unwrap();
    let s = p.statics().unwrap();
    let (d, mp, e, fl) = (
        v(&p, "track_width"),
        v(&p, "seat_mass"),
        v(&p, "seat_lateral_offset"),
        v(&p, "seat_longitudinal_offset"),
    );
    let ks = [v(&p, "k_front"), v(&p, "k_front"), v(&p, "k_rear"), v(&p, "k_rear")];
    let points = [(a, d / 2.0), (a, -d / 2.0), (-b, d / 2.0), (-b, -d / 2.0)];
    // The struts' and the bar's forces on the body: the bar's pair of forces ±(k_arb/d²)(δ_R − δ_L)
    // on the rear struts' points.
    let kb = v(&p, "k_arb_rear") / (d * d);
    let bar = kb * (s.strut_deflections[2] - s.strut_deflections[3]);
    let up: Vec<f64> =
        (0..4).map(|i| -ks[i] * s.strut_deflections[i] - [0.0, 0.0, bar, -bar][i]).collect();
    let weight = (v(&p, "sprung_mass") + mp) * g;
    close(up.iter().sum::<f64>(), weight, 1e-12, "force balance");
    let pitch: f64 = up.iter().zip(&points).map(|(f, (l, _))| f * l).sum();
    close(pitch, mp * g * fl, 1e-9, "pitch moment balance");
    let roll: f64 = up.iter().zip(&points).map(|(f, (_, s))| f * s).sum();
    close(roll, mp * g * e, 1e-9, "roll moment balance");
    for (i, wheel) in [
        (0, "front_wheel_mass"),
        (1, "front_wheel_mass"),
        (2, "rear_wheel_mass"),
        (3, "rear_wheel_mass"),
    ] {
        close(s.tyre_loads[i], up[i] + v(&p, wheel) * g, 1e-12, "tyre = strut + wheel");
    }
    let kt = v(&p, "tyre_stiffness");
    let corner: Vec<f64> = (0..4).map(|i| s.strut_deflections[i] - s.tyre_loads[i] / kt).collect();
    let warp = corner[0] - corner[1] - corner[2] + corner[3];
    assert!(warp.abs() < 1e-12 * corner[0].abs(), "warp {warp}");
    close(
        s.tyre_loads.iter().sum::<f64>(),
        (v(&p, "sprung_mass") + mp + 2.0 * 85.0 + 2.0 * 60.0) * g,
        1e-12,
        "total",
    );
}
