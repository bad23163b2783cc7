//! Checks of the frequency-domain code against independent methods: the dense state-space
//! formula for H(jω), a Lyapunov equation for the quarter car on a white road velocity,
//! brute-force quadrature of the full car's spectra, and the √v scaling.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use super::frf::FrequencyResponse;
use super::stochastic::{band_integral, resonances, stochastic, PreparedRoad};
use crate::models::{quarter_car, FullCar};
use crate::outputs::{LinearOutput, Output, RideOutput, RIDE_OUTPUTS};
use crate::road::spectrum::{Coherence, RandomRoad, RoadClass, RoadSpectrum};
use crate::vehicle::{Design, DesignBounds, Vehicle};
use crate::weighting::Weighting;

fn random_designs(n: usize) -> Vec<Design> {
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    (0..n).map(|_| DesignBounds::default().sample(&mut rng)).collect()
}

/// `C (jωI − A)⁻¹ (B_r + jω B_v) + D_r + jω D_v` by a dense complex LU of the state space.
fn dense_response(car: &FullCar, omega: f64) -> Vec<[Complex64; 4]> {
    let mech = &car.mechanism;
    let ss = mech.state_space();
    let n2 = ss.a.nrows();
    let s = Complex64::new(0.0, omega);
    let m = DMatrix::from_fn(n2, n2, |i, j| {
        (if i == j { s } else { Complex64::new(0.0, 0.0) }) - ss.a[(i, j)]
    });
    let lu = m.lu();
    let a: [[f64; 16]; 16] = std::array::from_fn(|j| std::array::from_fn(|i| ss.a[(i, j)]));
    let br: [[f64; 16]; 4] = std::array::from_fn(|j| std::array::from_fn(|i| ss.b_r[(i, j)]));
    let bv: [[f64; 16]; 4] = std::array::from_fn(|j| std::array::from_fn(|i| ss.b_v[(i, j)]));
    let outputs: Vec<LinearOutput<16, 4>> =
        RideOutput::ALL.iter().map(|o| LinearOutput::new(o.output(), mech, &a, &br, &bv)).collect();
    let mut h = vec![[Complex64::new(0.0, 0.0); 4]; RIDE_OUTPUTS];
    for w in 0..4 {
        let b = DVector::from_fn(n2, |i, _| Complex64::new(ss.b_r[(i, w)], omega * ss.b_v[(i, w)]));
        let x = lu.solve(&b).unwrap();
        for (k, o) in outputs.iter().enumerate() {
            let y: Complex64 = (0..n2).map(|i| x[i] * o.c[i]).sum();
            h[k][w] = y + Complex64::new(o.d_r[w], omega * o.d_v[w]);
        }
    }
    h
}

#[test]
fn the_sparse_response_equals_the_dense_state_space_formula() {
    let v = Vehicle::default();
    let mut designs = random_designs(5);
    designs.push(Design::W);
    for d in designs {
        let car = FullCar::new(&v, &d).unwrap();
        let frf = car.frequency_response().unwrap();
        // The wheels (coordinates 3–6) and the seat (7) couple to the body only: leaves.
        let (order, leaves) = frf.solve_order();
        assert_eq!((leaves, &order[..5]), (5, &[3, 4, 5, 6, 7][..]));
        for f in [0.05, 0.7, 1.3, 5.1, 9.5, 40.0, 400.0] {
            let omega = 2.0 * std::f64::consts::PI * f;
            let (ours, theirs) = (frf.at(omega), dense_response(&car, omega));
            for k in 0..RIDE_OUTPUTS {
                let scale = theirs[k].iter().map(|c| c.norm()).fold(0.0, f64::max);
                for w in 0..4 {
                    let e = (ours[k][w] - theirs[k][w]).norm();
                    assert!(
                        e <= 1e-10 * scale,
                        "{d:?} {f} Hz output {k} wheel {w}: {} vs {}",
                        ours[k][w],
                        theirs[k][w]
                    );
                }
            }
        }
    }
}

/// The quarter car in coordinates relative to the road, x = [z_s − r, z_u − r, ż_s, ż_u],
/// driven by the white road velocity w = ṙ: `ẋ = A x + b w`. Outputs: body acceleration,
/// deflection z_s − z_u, tyre force −k_t (z_u − r).
fn quarter_car_lyapunov(ms: f64, mu: f64, k: f64, c: f64, kt: f64, sv: f64) -> [f64; 3] {
    let a = DMatrix::from_row_slice(
        4,
        4,
        &[
            0.0,
            0.0,
            1.0,
            0.0, //
            0.0,
            0.0,
            0.0,
            1.0, //
            -k / ms,
            k / ms,
            -c / ms,
            c / ms, //
            k / mu,
            -(k + kt) / mu,
            c / mu,
            -c / mu,
        ],
    );
    let b = DVector::from_vec(vec![-1.0, -1.0, 0.0, 0.0]);
    // E[w(t)w(t+τ)] = q δ(τ) with the one-sided PSD sv = 2q.
    let q = sv / 2.0;
    // A P + P Aᵀ + q b bᵀ = 0 as (I⊗A + A⊗I) vec(P) = −q vec(b bᵀ).
    let n = 4;
    let eye = DMatrix::<f64>::identity(n, n);
    let big = eye.kronecker(&a) + a.kronecker(&eye);
    let rhs = -(&b * b.transpose() * q);
    let p = big.lu().solve(&DVector::from_column_slice(rhs.as_slice())).unwrap();
    let p = DMatrix::from_column_slice(n, n, p.as_slice());
    let rows = [
        DVector::from_vec(vec![-k / ms, k / ms, -c / ms, c / ms]),
        DVector::from_vec(vec![1.0, -1.0, 0.0, 0.0]),
        DVector::from_vec(vec![0.0, -kt, 0.0, 0.0]),
    ];
    rows.map(|r| (r.transpose() * &p * &r)[(0, 0)])
}

fn quarter_car_variances(
    ms: f64,
    mu: f64,
    k: f64,
    c: f64,
    kt: f64,
    sv: f64,
    band: (f64, f64),
) -> [f64; 3] {
    let mech = quarter_car(ms, mu, k, c, kt);
    let outputs = [Output::Acceleration(0), Output::Deflection(0), Output::TyreForce(0)];
    let frf = FrequencyResponse::<2, 3, 1>::new(&mech, &outputs).unwrap();
    let res = resonances::<2>(&mech).unwrap();
    let r = band_integral(band, &res, f64::INFINITY, 1e-7, |f: &[f64], y: &mut [[f64; 3]]| {
        for (f, y) in f.iter().zip(y) {
            let omega = 2.0 * std::f64::consts::PI * f;
            // Road displacement PSD of a white velocity: sv / ω².
            let g = sv / (omega * omega);
            *y = frf.at(omega).map(|h| h[0].norm_sqr() * g);
        }
    });
    assert!(r.relative_error <= 1e-7, "{r:?}");
    r.value
}

#[test]
fn the_quarter_car_on_a_white_road_velocity_matches_its_lyapunov_variances() {
    for (ms, mu, k, c, kt) in [
        (400.0, 40.0, 20_000.0, 1_500.0, 200_000.0),
        (250.0, 35.0, 15_000.0, 600.0, 180_000.0),
        (540.0, 85.0, 96_861.0, 2_460.0, 200_000.0),
    ] {
        let sv = 1e-3;
        let exact = quarter_car_lyapunov(ms, mu, k, c, kt, sv);
        let ours = quarter_car_variances(ms, mu, k, c, kt, sv, (1e-6, 1e8));
        for (o, (a, b)) in
            ["acceleration", "deflection", "tyre force"].iter().zip(ours.iter().zip(exact))
        {
            assert!((a / b - 1.0).abs() < 1e-6, "{o}: {a} vs Lyapunov {b}");
        }
    }
}

#[test]
fn rms_scales_as_the_square_root_of_speed_on_a_white_velocity_road() {
    // A white road velocity of PSD ∝ v (G_d ∝ n⁻² at speed v): every variance ∝ v.
    let (ms, mu, k, c, kt) = (400.0, 40.0, 20_000.0, 1_500.0, 200_000.0);
    let gd0 = 256e-6;
    let at = |v: f64| {
        let sv = 4.0 * std::f64::consts::PI.powi(2) * gd0 * 0.01 * v;
        quarter_car_variances(ms, mu, k, c, kt, sv, (1e-6, 1e8))
    };
    let (a, b) = (at(10.0), at(40.0));
    for k in 0..3 {
        let ratio = (b[k] / a[k]).sqrt();
        assert!((ratio / 2.0 - 1.0).abs() < 1e-6, "output {k}: RMS ratio {ratio}, expected 2");
    }
}

/// The full car's variances by a brute-force midpoint rule in ln f (2·10⁵ cells).
fn brute_force(car: &FullCar, road: &PreparedRoad, band: (f64, f64)) -> [f64; 18] {
    let frf = car.frequency_response().unwrap();
    let cells = 200_000;
    let (lo, hi) = (band.0.ln(), band.1.ln());
    let h = (hi - lo) / cells as f64;
    let mut acc = [0.0; 18];
    for i in 0..cells {
        let f = (lo + (i as f64 + 0.5) * h).exp();
        let g = road.response_psd(&frf, f);
        let (wk, we) = (Weighting::Wk.magnitude(f).powi(2), Weighting::We.magnitude(f).powi(2));
        let y = [g[0], g[0] * wk, g[1], g[1] * we, g[2], g[2] * we];
        for k in 0..6 {
            acc[k] += y[k] * f * h;
        }
        for k in 3..RIDE_OUTPUTS {
            acc[k + 3] += g[k] * f * h;
        }
    }
    acc
}

#[test]
fn the_stochastic_metrics_equal_a_brute_force_integral_of_their_definition() {
    let v = Vehicle::default();
    let mut designs = random_designs(7);
    designs.push(Design::W);
    // Speeds, wavinesses and coherences that stress the quadrature: at 5 m/s the
    // wheelbase delay's cross term makes 26 periods over the band, most of them above the
    // wheel hop, and waviness 1.5 keeps them large in the body's accelerations.
    let roads = [
        (20.0, 2.0, Coherence::Isotropic),
        (12.0, 2.0, Coherence::Independent),
        (31.0, 2.0, Coherence::Identical),
        (5.0, 1.5, Coherence::Isotropic),
        (5.0, 2.0, Coherence::Independent),
        (40.0, 3.0, Coherence::Identical),
        (8.0, 1.5, Coherence::Independent),
        (20.0, 2.0, Coherence::Isotropic),
    ];
    for (d, &(speed, waviness, coherence)) in designs.iter().zip(&roads) {
        let road = RandomRoad {
            speed,
            spectrum: RoadSpectrum { coherence, waviness, ..RoadSpectrum::class(RoadClass::C) },
        };
        let prepared = PreparedRoad::new(&v, &road).unwrap();
        let car = FullCar::new(&v, d).unwrap();
        let e = stochastic(&v, d, &road).unwrap();
        let bf = brute_force(&car, &prepared, road.frequency_band());
        let rms = |k: usize| bf[k].sqrt();
        let worst = |from: usize| (from..from + 4).map(rms).fold(0.0, f64::max);
        let m = e.metrics;
        let pairs = [
            ("aw_SA", m.aw_SA, rms(1)),
            ("aw_PA", m.aw_PA, rms(3)),
            ("aw_RA", m.aw_RA, rms(5)),
            ("rms_SA", m.rms_SA, rms(0)),
            ("rms_PA", m.rms_PA, rms(2)),
            ("rms_RA", m.rms_RA, rms(4)),
            ("rms_TF", m.rms_TF, worst(6)),
            ("rms_TV", m.rms_TV, worst(10)),
            ("rms_SD", m.rms_SD, worst(14)),
        ];
        for (code, ours, reference) in pairs {
            assert!(
                (ours / reference - 1.0).abs() < 1e-4,
                "{code} of {d:?}: {ours} vs brute force {reference}"
            );
        }
        let av = (m.aw_SA.powi(2) + (0.4 * m.aw_PA).powi(2) + (0.63 * m.aw_RA).powi(2)).sqrt();
        assert!((m.av - av).abs() <= 1e-15 * av);
        assert!(e.relative_error <= super::stochastic::VARIANCE_TOLERANCE);
    }
}

#[test]
fn identical_tracks_under_a_symmetric_car_excite_no_roll_and_classes_scale_by_two() {
    // With the seat on the centre line the car is left–right symmetric: on identical
    // tracks roll is not excited at all.
    let v = Vehicle { seat_lateral_offset: 0.0, ..Vehicle::default() };
    let spectrum =
        RoadSpectrum { coherence: Coherence::Identical, ..RoadSpectrum::class(RoadClass::B) };
    let e = stochastic(&v, &Design::W, &RandomRoad { speed: 20.0, spectrum }).unwrap();
    let iso = stochastic(&v, &Design::W, &RandomRoad::class(RoadClass::B, 20.0)).unwrap();
    assert!(
        e.metrics.rms_RA < 1e-8 * iso.metrics.rms_RA,
        "{} vs {}",
        e.metrics.rms_RA,
        iso.metrics.rms_RA
    );
    // Class C is 4× class B in PSD: every RMS doubles.
    let c = stochastic(&v, &Design::W, &RandomRoad::class(RoadClass::C, 20.0)).unwrap();
    for (a, b) in c.metrics.to_array().iter().zip(iso.metrics.to_array()) {
        assert!((a / b - 2.0).abs() < 1e-9, "{a} vs {b}");
    }
}

#[test]
fn a_core_too_large_to_condense_is_solved_densely_and_exactly() {
    use crate::elements::{Coordinate, Mechanism, Point, SpringDamper, Tyre};
    // Six masses all coupled to each other (by springs and dampers in no common
    // proportion): a core of more than the condensed solve takes, so every frequency goes
    // through the dense fallback.
    let n = 6;
    let mass = |i: usize| 10.0 + 7.0 * i as f64;
    let (kij, cij) = (
        |i: usize, j: usize| 1e4 * (1 + i + 2 * j) as f64,
        |i: usize, j: usize| 30.0 * (2 + i * j) as f64,
    );
    let (kt, ct) = (2e5, 50.0);
    let mut springs = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            springs.push(SpringDamper {
                name: format!("s{i}{j}").into(),
                upper: Point::coordinate(i),
                lower: Point::coordinate(j),
                stiffness: kij(i, j),
                damping: cij(i, j),
            });
        }
    }
    let mech = Mechanism {
        coordinates: (0..n)
            .map(|i| Coordinate { name: format!("q{i}").into(), inertia: mass(i) })
            .collect(),
        springs,
        tyres: vec![Tyre { name: "t".into(), wheel: 0, road: 0, stiffness: kt, damping: ct }],
        ..Mechanism::default()
    };
    let outputs: [Output; 6] = std::array::from_fn(Output::Displacement);
    let frf = FrequencyResponse::<6, 6, 1>::new(&mech, &outputs).unwrap();
    assert!(n - frf.solve_order().1 > 3, "a core of more than three: {:?}", frf.solve_order());
    for f in [0.1, 1.0, 3.0, 10.0, 100.0] {
        let w = 2.0 * std::f64::consts::PI * f;
        // Z(jω) = K − ω²M + jωC assembled by hand from the springs.
        let mut z = DMatrix::from_element(n, n, Complex64::new(0.0, 0.0));
        for i in 0..n {
            z[(i, i)] -= Complex64::new(w * w * mass(i), 0.0);
            for j in 0..n {
                if i != j {
                    let (a, b) = (i.min(j), i.max(j));
                    let e = Complex64::new(kij(a, b), w * cij(a, b));
                    z[(i, i)] += e;
                    z[(i, j)] -= e;
                }
            }
        }
        z[(0, 0)] += Complex64::new(kt, w * ct);
        let mut rhs = DVector::from_element(n, Complex64::new(0.0, 0.0));
        rhs[0] = Complex64::new(kt, w * ct);
        let x = z.lu().solve(&rhs).unwrap();
        let ours = frf.at(w);
        for j in 0..n {
            let e = (ours[j][0] - x[j]).norm();
            assert!(e <= 1e-10 * x[j].norm(), "{f} Hz q{j}: {} vs {}", ours[j][0], x[j]);
        }
    }
}

#[test]
fn the_prepared_road_spectrum_and_coherence_equal_their_definitions() {
    let v = Vehicle::default();
    for (speed, waviness) in [(20.0, 2.0), (5.0, 1.5), (37.0, 3.0), (0.5, 2.0)] {
        for coherence in [Coherence::Isotropic, Coherence::Independent, Coherence::Identical] {
            let road = RandomRoad {
                speed,
                spectrum: RoadSpectrum { coherence, waviness, ..RoadSpectrum::class(RoadClass::D) },
            };
            let p = PreparedRoad::new(&v, &road).unwrap();
            let (lo, hi) = road.frequency_band();
            for i in 0..=1000 {
                let f = lo * (hi / lo).powf(i as f64 / 1000.0) * (1.0 - 1e-12);
                let (ours, def) = (p.temporal_psd(f), road.temporal_psd(f));
                assert!((ours - def).abs() <= 8.0 * f64::EPSILON * def, "{f}: {ours} vs {def}");
                let def = coherence.at(f / speed, v.track_width);
                assert!((p.coherence(f) - def).abs() <= 1e-14, "{f}: {} vs {def}", p.coherence(f));
            }
            assert_eq!(p.temporal_psd(hi * 1.001), 0.0);
            assert_eq!(p.temporal_psd(lo * 0.999), 0.0);
        }
    }
}

#[test]
fn a_vanishing_pivot_falls_back_to_the_dense_solve() {
    // An undamped quarter car with its coordinates the other way round (the wheel first),
    // so that the wheel, on the road, is the leaf: at ω² = (k + k_t)/m_u its own dynamic
    // stiffness is zero to rounding, and condensing it would divide by nearly nothing. The
    // coupled 2 × 2 system is regular there: its solve by Cramer's rule is the reference.
    let (mu, ms, k, kt) = (40.0, 300.0, 2.0e4, 1.6e5);
    let mut mech = quarter_car(mu, ms, k, 0.0, kt);
    mech.tyres[0].wheel = 0;
    let outputs = [Output::Displacement(0), Output::Displacement(1)];
    let frf = FrequencyResponse::<2, 2, 1>::new(&mech, &outputs).unwrap();
    assert_eq!(frf.solve_order().1, 1, "the wheel is condensed as a leaf");
    let omega = ((k + kt) / mu).sqrt();
    let z00 = Complex64::new(k + kt - omega * omega * mu, 0.0);
    let z11 = Complex64::new(k - omega * omega * ms, 0.0);
    let det = z00 * z11 - k * k;
    let expected = [kt * z11 / det, kt * k / det];
    let h = frf.at(omega);
    for (o, e) in expected.iter().enumerate() {
        assert!((h[o][0] - e).norm() <= 1e-12 * e.norm(), "output {o}: {} against {e}", h[o][0]);
    }
}
