//! Road holding, rattle space and energy (`P_LO`, `N_SD`, `P_D`) against checks that do not
//! use the formulas: the lift-off time fraction and the rattle-space exits of long
//! time-domain runs on synthetic random roads; the damper power against the power balance
//! (the closed form of the quarter car on a road of white velocity, and for every family the
//! mean power the road puts into the tyres, by a dense frequency-response integral written
//! here).

use std::f64::consts::PI;

use nalgebra::DMatrix;
use num_complex::Complex64;
use ride::model::{Family, Model, RmsMetric, Signal, GRAVITY};
use ride::road::spectrum::N0;
use ride::spectral::holding::normal_cdf;
use ride::spectral::synthesis::{synthesize, SynthesisOptions};
use ride::spectral::{Coherence, PreparedRoad, RandomRoad, RoadClass, RoadSpectrum};
use ride::{Road, RoadProfile};

/// The mean of `batches` and its standard error (their standard deviation over √count).
fn mean_and_error(batches: &[f64]) -> (f64, f64) {
    let n = batches.len() as f64;
    let mean = batches.iter().sum::<f64>() / n;
    let var = batches.iter().map(|b| (b - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (var / n).sqrt())
}

/// Per wheel, the time fraction with the dynamic tyre force below `−loads[i]` and the rate
/// of exits from `±s` of the strut deflection, each as batch means over `batches` equal
/// segments of a run of `duration` s on a synthetic profile of `spectrum`, after `settle` s.
struct TimeDomain {
    /// Per wheel: (mean, standard error) of the lift-off fraction.
    lift_off: Vec<(f64, f64)>,
    /// Per wheel: (mean, standard error) of the exits per second.
    exits: Vec<(f64, f64)>,
    /// Per wheel: lift-offs (entries into lift-off) and exits counted in all.
    counts: Vec<(usize, usize)>,
}

fn time_domain(
    model: &Model,
    spectrum: &RoadSpectrum,
    speed: f64,
    loads: &[f64],
    s: f64,
    (duration, settle, batches): (f64, f64, usize),
) -> TimeDomain {
    let wheels = model.family().wheels();
    // The rear wheel needs the wheelbase more road.
    let length = speed * (settle + duration) + model.wheelbase() + 1.0;
    // 0.01 m between points: 25 points on the shortest wavelength (1/4 m), so the linear
    // interpolation between them keeps the PSD within 1 % there and 10⁻⁵ at the wheel hop.
    let opts = SynthesisOptions { length, spacing: 0.01, seed: 11, per_decade: 200 };
    let points = synthesize(spectrum, 1.45, &opts).unwrap();
    let road = Road {
        speed,
        profile: RoadProfile::Profile { points: points.iter().map(|p| (p.0, p.1)).collect() },
    };
    let dt = 2e-3;
    let h = model.history(&road, dt, settle + duration).unwrap();
    let start = (settle / dt).round() as usize;
    let per_batch = (h.len() - start) / batches;
    let span = per_batch as f64 * dt;
    let mut out = TimeDomain { lift_off: vec![], exits: vec![], counts: vec![] };
    for (w, &load) in loads.iter().enumerate().take(wheels) {
        let tf = |k: usize| h.output(k, Signal::TyreForce(w as u8)).unwrap();
        let sd = |k: usize| h.output(k, Signal::SuspDefl(w as u8)).unwrap();
        let (mut fractions, mut rates, mut total) = (vec![], vec![], (0, 0));
        for b in 0..batches {
            let range = start + b * per_batch..start + (b + 1) * per_batch;
            let lifted = range.clone().filter(|&k| tf(k) < -load).count();
            let entries = range.clone().filter(|&k| tf(k - 1) >= -load && tf(k) < -load).count();
            // Up through +s or down through −s between samples k − 1 and k.
            let exits = range
                .filter(|&k| {
                    let (a, b) = (sd(k - 1), sd(k));
                    (a < s && b >= s) || (a > -s && b <= -s)
                })
                .count();
            fractions.push(lifted as f64 / per_batch as f64);
            rates.push(exits as f64 / span);
            total = (total.0 + entries, total.1 + exits);
        }
        out.lift_off.push(mean_and_error(&fractions));
        out.exits.push(mean_and_error(&rates));
        out.counts.push(total);
    }
    out
}

/// Checks each wheel's lift-off fraction and exit rate against `Φ(−F_s/σ_TF)` and Rice's
/// formula from the stochastic RMS values, within four standard errors, and the model's
/// `P_LO`, `N_SD` against the worst wheel's.
fn check_against_time_domain(
    model: &Model,
    spectrum: RoadSpectrum,
    speed: f64,
    loads: &[f64],
    duration: f64,
) {
    let road = RandomRoad { speed, spectrum };
    let e = model.stochastic_reference(&PreparedRoad::for_model(model, &road).unwrap()).unwrap();
    let s = model.get("rattle_space").unwrap();
    let td = time_domain(model, &spectrum, speed, loads, s, (duration, 5.0, 20));
    let (mut p_lo, mut n_sd) = (0.0f64, 0.0f64);
    for (i, w) in e.wheels().iter().enumerate() {
        let p = normal_cdf(-loads[i] / w.tyre_force);
        let z = s / w.deflection;
        let nu = (w.deflection_velocity / w.deflection) / PI * (-0.5 * z * z).exp();
        p_lo = p_lo.max(p);
        n_sd = n_sd.max(nu);
        let (fraction, fe) = td.lift_off[i];
        let (rate, re) = td.exits[i];
        eprintln!(
            "{} wheel {i}: σ_TF {:.1} N, F_s {:.1} N: lift-off {fraction:.5} ± {fe:.5} (time \
             domain, {} lift-offs) vs Φ {p:.5} ({:+.2} σ); σ_SD {:.4} m, σ'_SD {:.4} m/s, s {s} m: \
             exits {rate:.4} ± {re:.4} /s ({} counted) vs Rice {nu:.4} /s ({:+.2} σ)",
            model.family(),
            w.tyre_force,
            loads[i],
            td.counts[i].0,
            (fraction - p) / fe,
            w.deflection,
            w.deflection_velocity,
            td.counts[i].1,
            (rate - nu) / re,
        );
        // The counts are meaningful: hundreds of events at least.
        assert!(td.counts[i].0 > 300 && td.counts[i].1 > 300, "{:?}", td.counts[i]);
        assert!((fraction - p).abs() < 4.0 * fe, "lift-off {fraction} ± {fe} vs {p}");
        assert!((rate - nu).abs() < 4.0 * re, "exits {rate} ± {re} vs {nu}");
    }
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(rel(e.metric(RmsMetric::LiftOffProbability).unwrap(), p_lo) < 1e-12);
    assert!(rel(e.metric(RmsMetric::RattleExceedanceRate).unwrap(), n_sd) < 1e-12);
}

/// A rough road at 30 m/s on a soft tyre (150 kN/m), with a small rattle space (5 cm):
/// lift-offs and exits a few times a second, often enough to count. The band keeps the
/// body and the wheel hop (0.6–120 Hz).
fn rough(class: RoadClass) -> RoadSpectrum {
    RoadSpectrum { band: (0.02, 4.0), ..RoadSpectrum::class(class) }
}

#[test]
fn the_quarter_cars_lift_off_fraction_and_exit_rate_are_the_gaussian_ones() {
    let m = Model::with(Family::Quarter, &[("tyre_stiffness", 150_000.0), ("rattle_space", 0.05)])
        .unwrap();
    // The tyre carries the body and the wheel.
    let load = (m.get("sprung_mass").unwrap() + m.get("wheel_mass").unwrap()) * GRAVITY;
    // Class D: lift-off beyond 1.8 σ of the tyre force, exits beyond 1.9 σ of the travel.
    check_against_time_domain(&m, rough(RoadClass::D), 30.0, &[load], 600.0);
}

#[test]
fn the_half_cars_lift_off_fraction_and_exit_rate_are_the_gaussian_ones_on_each_wheel() {
    let m = Model::with(Family::Half, &[("tyre_stiffness", 150_000.0), ("rattle_space", 0.05)])
        .unwrap();
    // The lever rule: the front axle carries b/(a+b) of the body, the rear a/(a+b).
    let v = |k: &str| m.get(k).unwrap();
    let (a, b, ms) = (v("cg_to_front_axle"), v("cg_to_rear_axle"), v("sprung_mass"));
    let loads = [
        (ms * b / (a + b) + v("front_wheel_mass")) * GRAVITY,
        (ms * a / (a + b) + v("rear_wheel_mass")) * GRAVITY,
    ];
    // Class E: the rear wheel, heavier and on the same tyre, lifts off beyond 1.6 σ.
    check_against_time_domain(&m, rough(RoadClass::E), 30.0, &loads, 400.0);
}

/// The mean power the road puts into the tyres, `Σ_w E[F_w ṙ_w]` (F_w = k_t (r_w − z_w),
/// no tyre damping), by Simpson's rule in `ln f` over the band on `intervals` intervals, from
/// the dense solve of `(K − ω²M + jωC) q = k_t r` at each frequency: wheel w meets its
/// track's height `τ_w` later, and the one-sided cross spectrum of wheels u and w is
/// `G_t(f)·γ_uw·e^{−jω(τ_u − τ_w)}` (γ = 1 on one track, the road's coherence between two).
fn tyre_input_power(model: &Model, road: &RandomRoad, intervals: usize) -> f64 {
    let f = model.family();
    let mech = model.mechanism();
    let (m, k, c) = (mech.mass_matrix(), mech.stiffness_matrix(), mech.damping_matrix());
    let n = f.dof();
    let wheels = f.wheels();
    let tau = model.wheelbase() / road.speed;
    let (delays, tracks): (Vec<f64>, Vec<usize>) = match f {
        Family::Quarter => (vec![0.0], vec![0]),
        Family::Half => (vec![0.0, tau], vec![0, 0]),
        _ => (vec![0.0, 0.0, tau, tau], vec![0, 1, 0, 1]),
    };
    let d = model.track_width().unwrap_or(0.0);
    let density = |hz: f64| -> f64 {
        let omega = 2.0 * PI * hz;
        let jw = Complex64::new(0.0, omega);
        let a = DMatrix::from_fn(n, n, |i, j| {
            Complex64::new(k[(i, j)] - omega * omega * m[(i, j)], omega * c[(i, j)])
        });
        let mut rhs = DMatrix::<Complex64>::zeros(n, wheels);
        for (w, t) in mech.tyres.iter().enumerate() {
            rhs[(t.wheel, w)] = Complex64::new(t.stiffness, 0.0);
        }
        let q = a.lu().solve(&rhs).expect("regular");
        let gt = road.temporal_psd(hz);
        let gamma = road.spectrum.coherence.at(hz / road.speed, d);
        let mut p = 0.0;
        for (w, t) in mech.tyres.iter().enumerate() {
            for u in 0..wheels {
                // F_w per unit road height at wheel u.
                let a_wu = t.stiffness * (if u == w { 1.0 } else { 0.0 } - q[(t.wheel, u)]);
                let g = if tracks[u] == tracks[w] { 1.0 } else { gamma };
                let cross = Complex64::from_polar(gt * g, -omega * (delays[u] - delays[w]));
                p += (a_wu * cross * jw.conj()).re;
            }
        }
        p
    };
    let (lo, hi) = road.frequency_band();
    let (a, b) = (lo.ln(), hi.ln());
    let h = (b - a) / intervals as f64;
    let g = |i: usize| {
        let hz = (a + h * i as f64).exp();
        density(hz) * hz
    };
    let mut sum = g(0) + g(intervals);
    for i in 1..intervals {
        sum += g(i) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    sum * h / 3.0
}

#[test]
fn the_quarter_cars_damper_power_is_the_white_velocity_roads_input_whatever_the_design() {
    // On a road of waviness 2 the road's vertical velocity is white, of one-sided PSD
    // (2π)²·G_d(n0)·n0²·v, and with no tyre damping the tyre force has no jump, so the mean
    // power into the tyre, all of it dissipated in the damper, is k_t/4 times that PSD:
    // π²·G_d(n0)·n0²·v·k_t, whatever k, c, b and the masses. The band 10⁻⁴–100 cycles/m
    // (the widest a road may have) leaves out above v·100 Hz a share of about
    // 4 c k_t / (3 (2π)⁴ m_u² f_max³) (the wheel moving as k_t r/(m_u ω²)), below 10⁻⁷ at
    // 10 m/s, and below v·10⁻⁴ Hz one of order ω⁵: negligible at 10⁻⁶.
    let spectrum = RoadSpectrum { band: (1e-4, 100.0), ..RoadSpectrum::class(RoadClass::D) };
    let designs: [&[(&str, f64)]; 4] = [
        &[],
        &[("k", 75_000.0), ("c", 875.0)],
        &[("k", 100_000.0), ("c", 3000.0), ("b", 200.0)],
        &[("tyre_stiffness", 150_000.0), ("wheel_mass", 40.0), ("sprung_mass", 300.0)],
    ];
    let mut worst = 0.0f64;
    for design in designs {
        let m = Model::with(Family::Quarter, design).unwrap();
        for speed in [10.0, 20.0, 40.0] {
            let road = RandomRoad { speed, spectrum };
            let prepared = PreparedRoad::for_model(&m, &road).unwrap();
            let p_d = m.stochastic_reference(&prepared).unwrap();
            let p_d = p_d.metric(RmsMetric::DamperPower).unwrap();
            let v = |k: &str| m.get(k).unwrap();
            let kt = v("tyre_stiffness");
            let want = PI * PI * spectrum.gd0 * N0 * N0 * speed * kt;
            let e = (p_d / want - 1.0).abs();
            worst = worst.max(e);
            // The share above the band: far above the wheel hop the body stays put but for
            // the inerter's pull, ü = ρ z̈1 with ρ = b/(m_s + b); the wheel moves as
            // k_t r/(m_eff ω²), m_eff = m_u + b·m_s/(m_s + b); the damper sees (1 − ρ) ż1.
            let (ms, mu, b, c) = (v("sprung_mass"), v("wheel_mass"), v("b"), v("c"));
            let (rho, m_eff) = (b / (ms + b), mu + b * ms / (ms + b));
            let f_max = speed * spectrum.band.1;
            let tail = 4.0 * c * kt * (1.0 - rho).powi(2)
                / (3.0 * (2.0 * PI).powi(4) * m_eff * m_eff * f_max.powi(3));
            eprintln!(
                "quarter {design:?} at {speed} m/s: P_D {p_d:.9} W, closed form {want:.9} W, \
                 short by {e:.3e}; the tail above the band {tail:.3e}"
            );
            assert!(e < 1e-6, "{design:?} at {speed} m/s: {p_d} vs {want}");
            // The residual is that tail (to its leading order).
            assert!((1.0 - p_d / want - tail).abs() < 0.02 * tail, "{e} vs tail {tail}");
            // The fast path's, its deflection velocity a passenger of the quadrature.
            let fast = m.stochastic(&road).unwrap().metric(RmsMetric::DamperPower).unwrap();
            assert!((fast / p_d - 1.0).abs() < 1e-3, "fast {fast} vs {p_d}");
        }
    }
    eprintln!("worst residual against the closed form: {worst:.2e}");
}

#[test]
fn every_familys_damper_power_is_the_power_the_road_puts_into_its_tyres() {
    // With no tyre damping all the power the road puts into the tyres is dissipated in the
    // suspension (and seat) dampers, frequency by frequency, so over the same band the two
    // agree to the quadratures' accuracy: the reference path's to 10⁻⁸ here, the fast
    // path's to its own (10⁻³).
    // (family, its design, the tracks' coherence, the road's waviness)
    type Case = (Family, &'static [(&'static str, f64)], Coherence, f64);
    let cases: [Case; 6] = [
        (Family::Quarter, &[], Coherence::Isotropic, 2.0),
        (Family::Half, &[("b_rear", 100.0)], Coherence::Isotropic, 2.5),
        (Family::Full, &[], Coherence::Isotropic, 2.0),
        (
            Family::Full,
            &[("k_arb_front", 30_000.0), ("c_rear", 1200.0)],
            Coherence::Independent,
            3.0,
        ),
        (Family::FullSeat, &[], Coherence::Isotropic, 2.0),
        (
            Family::FullSeat,
            &[("b_front", 50.0), ("k_arb_rear", 10_000.0)],
            Coherence::Identical,
            2.0,
        ),
    ];
    for (family, design, coherence, waviness) in cases {
        let m = Model::with(family, design).unwrap();
        let spectrum = RoadSpectrum { coherence, waviness, ..RoadSpectrum::class(RoadClass::C) };
        let road = RandomRoad { speed: 20.0, spectrum };
        let prepared = PreparedRoad::for_model(&m, &road).unwrap();
        let p_d = m.stochastic_reference(&prepared).unwrap();
        let p_d = p_d.metric(RmsMetric::DamperPower).unwrap();
        let input = tyre_input_power(&m, &road, 60_000);
        let e = (p_d / input - 1.0).abs();
        let fast = m.stochastic(&road).unwrap().metric(RmsMetric::DamperPower).unwrap();
        eprintln!(
            "{family} {design:?} {coherence:?} w {waviness}: P_D {p_d:.9} W, tyre input {input:.9} W, \
             {e:.2e}; fast {:.2e}",
            (fast / p_d - 1.0).abs()
        );
        assert!(e < 1e-8, "{family} {design:?}: P_D {p_d} vs input {input}");
        assert!((fast / p_d - 1.0).abs() < 1e-3, "{family}: fast {fast} vs {p_d}");
    }
}

#[test]
fn the_rattle_space_is_a_checked_vehicle_key_that_leaves_the_dynamics_alone() {
    for f in Family::ALL {
        let m = Model::new(f);
        assert_eq!(m.get("rattle_space").unwrap(), 0.08);
        for bad in [0.0, -0.01, f64::NAN, f64::INFINITY] {
            let e = Model::with(f, &[("rattle_space", bad)]).unwrap_err().to_string();
            assert!(e.contains("rattle_space"), "{e}");
        }
        let road = RandomRoad::class(RoadClass::C, 20.0);
        let (a, b) = (
            m.stochastic(&road).unwrap(),
            Model::with(f, &[("rattle_space", 0.03)]).unwrap().stochastic(&road).unwrap(),
        );
        // Only N_SD moves, and it grows as the space shrinks.
        for &metric in f.rms_metrics() {
            let (x, y) = (a.metric(metric).unwrap(), b.metric(metric).unwrap());
            if metric == RmsMetric::RattleExceedanceRate {
                assert!(y > x, "{f}: {y} vs {x}");
            } else {
                assert_eq!(x.to_bits(), y.to_bits(), "{f} {metric:?}");
            }
        }
        assert_eq!(
            m.peaks(&Road::paper_bumps_low(), Default::default()).unwrap(),
            Model::with(f, &[("rattle_space", 0.03)])
                .unwrap()
                .peaks(&Road::paper_bumps_low(), Default::default())
                .unwrap()
        );
        // The holding codes are the last three of every family's list.
        let codes: Vec<&str> = f.rms_metrics().iter().map(|m| m.code()).collect();
        assert_eq!(codes[codes.len() - 3..], ["P_LO", "N_SD", "P_D"], "{f}");
    }
}
