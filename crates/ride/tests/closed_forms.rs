//! The quarter car against closed forms written out here, independent of the crate's
//! assembly, simulation and quadrature:
//!
//! - its step response by the 2-DOF modal solution `x(t) = x_∞ + Σ_k a_k e^{λ_k t} v_k`
//!   (λ_k the roots of det(λ²M + λC + K), v_k = [φ_k; λ_k φ_k]);
//! - its stationary variances on a white road-velocity input (waviness 2), integrated over
//!   the road's band in closed form: `F(s) = N(s)N(−s)/(D(s)D(−s))` in partial fractions,
//!   `∫ dω/(jω − p) = −j ln(±(jω − p))`;
//! - with an inerter, its frequency response and step response from a state space assembled
//!   by hand (`M = [[m_s + b, −b], [−b, m_u + b]]`).

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use ride::model::{Family, Model, PeakMetric, RmsMetric, Signal};
use ride::spectral::{Coherence, PreparedRoad, RandomRoad, RoadClass, RoadSpectrum};
use ride::{Road, SimOptions};

/// The quarter car's parameters: m_s, m_u, k, c, b, k_t.
#[derive(Clone, Copy)]
struct Quarter {
    ms: f64,
    mu: f64,
    k: f64,
    c: f64,
    b: f64,
    kt: f64,
}

impl Quarter {
    fn model(&self) -> Model {
        Model::with(
            Family::Quarter,
            &[
                ("sprung_mass", self.ms),
                ("wheel_mass", self.mu),
                ("k", self.k),
                ("c", self.c),
                ("b", self.b),
                ("tyre_stiffness", self.kt),
            ],
        )
        .unwrap()
    }

    /// The state matrix of x = [z_s, z_u, ż_s, ż_u] and the road-displacement input column,
    /// assembled by hand.
    fn state_space(&self) -> (DMatrix<f64>, DVector<f64>) {
        let m =
            DMatrix::from_row_slice(2, 2, &[self.ms + self.b, -self.b, -self.b, self.mu + self.b]);
        let k = DMatrix::from_row_slice(2, 2, &[self.k, -self.k, -self.k, self.k + self.kt]);
        let c = DMatrix::from_row_slice(2, 2, &[self.c, -self.c, -self.c, self.c]);
        let minv = m.try_inverse().unwrap();
        let (mk, mc) = (-(&minv * k), -(&minv * c));
        let mut a = DMatrix::zeros(4, 4);
        a[(0, 2)] = 1.0;
        a[(1, 3)] = 1.0;
        for i in 0..2 {
            for j in 0..2 {
                a[(2 + i, j)] = mk[(i, j)];
                a[(2 + i, 2 + j)] = mc[(i, j)];
            }
        }
        let force = &minv * DVector::from_vec(vec![0.0, self.kt]);
        let b = DVector::from_vec(vec![0.0, 0.0, force[0], force[1]]);
        (a, b)
    }

    /// The outputs BA, TF, TV, SD of a state x, its derivative and the road r.
    fn outputs(&self, x: &[Complex64], xd: &[Complex64], r: f64) -> [Complex64; 4] {
        [xd[2], (Complex64::new(r, 0.0) - x[1]) * self.kt, x[3], x[0] - x[1]]
    }
}

/// The peak of |y(t)| for t ≥ 0 on a grid of `dt` up to `t_end`, each grid maximum refined by
/// golden-section search on the exact y between its neighbours.
fn peak(y: impl Fn(f64) -> f64, dt: f64, t_end: f64) -> f64 {
    let n = (t_end / dt) as usize;
    let v: Vec<f64> = (0..=n).map(|i| y(i as f64 * dt).abs()).collect();
    let mut best = v[0];
    for i in 1..n {
        if v[i] >= v[i - 1] && v[i] >= v[i + 1] && v[i] > 0.5 * best {
            let (mut a, mut b) = ((i - 1) as f64 * dt, (i + 1) as f64 * dt);
            let g = (5f64.sqrt() - 1.0) / 2.0;
            for _ in 0..80 {
                let (c, d) = (b - g * (b - a), a + g * (b - a));
                if y(c).abs() > y(d).abs() {
                    b = d;
                } else {
                    a = c;
                }
            }
            best = best.max(y(0.5 * (a + b)).abs()).max(v[i]);
        }
    }
    best
}

#[test]
fn the_quarter_cars_step_peaks_are_its_modal_solutions() {
    // Two designs, one with an inerter (which the modal solution takes through M).
    for q in [
        Quarter { ms: 465.85, mu: 85.0, k: 96_861.0, c: 2460.0, b: 0.0, kt: 200_000.0 },
        Quarter { ms: 400.0, mu: 45.0, k: 30_000.0, c: 1200.0, b: 60.0, kt: 180_000.0 },
    ] {
        let (a, br) = q.state_space();
        let h = 0.05;
        // x_∞ = h on every position; λ_k the eigenvalues of A, v_k = [φ; λφ] with φ in the
        // kernel of Z(λ) = λ²M + λC + K: φ = (−Z12, Z11).
        let lambdas = a.complex_eigenvalues();
        let zc = |l: Complex64| {
            let (m11, m12) = (q.ms + q.b, -q.b);
            let z11 = l * l * m11 + l * q.c + q.k;
            let z12 = l * l * m12 - l * q.c - q.k;
            (z11, z12)
        };
        let v = DMatrix::from_fn(4, 4, |i, k| {
            let l = lambdas[k];
            let (z11, z12) = zc(l);
            let phi = [-z12, z11];
            if i < 2 {
                phi[i]
            } else {
                l * phi[i - 2]
            }
        });
        let x_inf = DVector::from_vec(vec![h, h, 0.0, 0.0]).map(|x| Complex64::new(x, 0.0));
        let coef = v.clone().lu().solve(&(-&x_inf)).unwrap();
        let at = |t: f64| {
            let x: Vec<Complex64> = (0..4)
                .map(|i| {
                    x_inf[i]
                        + (0..4)
                            .map(|k| coef[k] * (lambdas[k] * t).exp() * v[(i, k)])
                            .sum::<Complex64>()
                })
                .collect();
            let xd: Vec<Complex64> = (0..4)
                .map(|i| {
                    (0..4)
                        .map(|k| coef[k] * lambdas[k] * (lambdas[k] * t).exp() * v[(i, k)])
                        .sum::<Complex64>()
                })
                .collect();
            q.outputs(&x, &xd, h)
        };
        // The modal solution satisfies ẋ = A x + B h: a check of the closed form itself.
        let x1: Vec<Complex64> = (0..4)
            .map(|i| {
                x_inf[i]
                    + (0..4)
                        .map(|k| coef[k] * (lambdas[k] * 0.3).exp() * v[(i, k)])
                        .sum::<Complex64>()
            })
            .collect();
        let ax = &a * DVector::from_iterator(4, x1.iter().map(|c| c.re)) + &br * h;
        let xd = at(0.3);
        assert!((ax[2] - xd[0].re).abs() < 1e-9 * ax[2].abs().max(1.0));
        let model = q.model();
        let ours = model.peaks(&Road::paper_step(), SimOptions::default()).unwrap();
        for (j, (m, s)) in [
            (PeakMetric::BodyAcceleration, Signal::BodyAcc),
            (PeakMetric::TyreForce, Signal::TyreForce(0)),
            (PeakMetric::WheelVelocity, Signal::WheelVel(0)),
            (PeakMetric::SuspensionDeflection, Signal::SuspDefl(0)),
        ]
        .into_iter()
        .enumerate()
        {
            let exact = peak(|t| at(t)[j].re, 1e-4, 8.0).max(if j == 1 { q.kt * h } else { 0.0 });
            let got = ours.metric(m).unwrap();
            assert_eq!(ours.peak(s).unwrap().value, got);
            let e = (got / exact - 1.0).abs();
            eprintln!(
                "quarter b = {}: {} exact {exact:.9e}, simulated {got:.9e}, relative {e:.1e}",
                q.b,
                m.code()
            );
            assert!(e < 2e-6, "{}: {got} against the modal solution's {exact}", m.code());
        }
    }
}

/// Polynomials with real coefficients, lowest power first.
type Poly = Vec<f64>;

fn mul(a: &[f64], b: &[f64]) -> Poly {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

fn add(a: &[f64], b: &[f64]) -> Poly {
    (0..a.len().max(b.len())).map(|i| a.get(i).unwrap_or(&0.0) + b.get(i).unwrap_or(&0.0)).collect()
}

fn eval(p: &[f64], s: Complex64) -> Complex64 {
    p.iter().rev().fold(Complex64::new(0.0, 0.0), |acc, c| acc * s + c)
}

fn derivative(p: &[f64]) -> Poly {
    p.iter().enumerate().skip(1).map(|(i, c)| i as f64 * c).collect()
}

/// `∫_{wa}^{wb} N(jω)N(−jω)/(D(jω)D(−jω)) dω` by partial fractions over the roots of D(s)
/// and D(−s) (deg N < deg D, simple roots off the imaginary axis).
fn band_integral(n: &[f64], d: &[f64], (wa, wb): (f64, f64)) -> f64 {
    let deg = d.len() - 1;
    // The roots of D: the eigenvalues of its companion matrix.
    let companion = DMatrix::from_fn(deg, deg, |i, j| {
        if i == deg - 1 {
            -d[j] / d[deg]
        } else if j == i + 1 {
            1.0
        } else {
            0.0
        }
    });
    let dp = derivative(d);
    let mut total = Complex64::new(0.0, 0.0);
    for l in companion.complex_eigenvalues().iter() {
        for (p, residue) in [
            // At a root λ of D: Q'(λ) = D'(λ)D(−λ); at −λ (a root of D(−s)): −D(−λ)D'(λ).
            (*l, eval(n, *l) * eval(n, -*l) / (eval(&dp, *l) * eval(d, -*l))),
            (-*l, eval(n, -*l) * eval(n, *l) / (-eval(d, -*l) * eval(&dp, *l))),
        ] {
            let u = |w: f64| {
                let z = Complex64::new(0.0, w) - p;
                if p.re < 0.0 {
                    z
                } else {
                    -z
                }
            };
            total += residue * Complex64::new(0.0, -1.0) * (u(wb).ln() - u(wa).ln());
        }
    }
    assert!(total.im.abs() < 1e-9 * total.re.abs(), "{total}");
    total.re
}

#[test]
fn the_quarter_cars_variances_on_a_white_road_velocity_are_its_closed_forms() {
    for q in [
        Quarter { ms: 465.85, mu: 85.0, k: 96_861.0, c: 2460.0, b: 0.0, kt: 200_000.0 },
        Quarter { ms: 300.0, mu: 40.0, k: 25_000.0, c: 900.0, b: 120.0, kt: 150_000.0 },
    ] {
        // Z(s) = s²M + sC + K; D = det Z; Y = b s² + c s + k (the strut), Z11 = m_s s² + Y.
        let y: Poly = vec![q.k, q.c, q.b];
        let z11 = add(&y, &[0.0, 0.0, q.ms]);
        let z22 = add(&y, &[q.kt, 0.0, q.mu]);
        let d = add(&mul(&z11, &z22), &mul(&y, &y).iter().map(|v| -v).collect::<Vec<_>>());
        // Per unit road velocity V (R = V/s): BA = s²Z_s, TV = sZ_u, SD = Z_s − Z_u, its
        // velocity s(Z_s − Z_u), TF = k_t(R − Z_u); Z_s = k_t Y/D·R, Z_u = k_t Z11/D·R.
        // D − k_t Z11 = (m_s s² + Y)(m_u s² + Y) − Y² = s²(m_s m_u s² + (m_s + m_u) Y): TF's
        // numerator k_t s (m_s m_u s² + (m_s + m_u) Y).
        let tf = mul(
            &[0.0, q.kt],
            &add(
                &[0.0, 0.0, q.ms * q.mu],
                &y.iter().map(|v| (q.ms + q.mu) * v).collect::<Vec<_>>(),
            ),
        );
        let p = add(&d, &z11.iter().map(|v| -q.kt * v).collect::<Vec<_>>());
        let p_check = mul(&[0.0, 1.0], &tf).iter().map(|v| v / q.kt).collect::<Vec<_>>();
        for (x, y) in p.iter().zip(&p_check) {
            assert!((x - y).abs() <= 1e-9 * p[4].abs().max(p[2].abs()), "{p:?} vs {p_check:?}");
        }
        let numerators: [(RmsMetric, Poly); 4] = [
            (RmsMetric::Body, mul(&[0.0, q.kt], &y)),
            (RmsMetric::TyreForce, tf),
            (RmsMetric::WheelVelocity, z11.iter().map(|v| q.kt * v).collect()),
            (RmsMetric::SuspensionDeflection, vec![0.0, -q.kt * q.ms]),
        ];
        let speed = 20.0;
        let spectrum =
            RoadSpectrum { coherence: Coherence::Identical, ..RoadSpectrum::class(RoadClass::C) };
        let road = RandomRoad { speed, spectrum };
        // The road's velocity PSD (2πf)²·G_d(n0)(f/(v n0))⁻²/v = 4π² G_d(n0) n0² v, white.
        let sv = 4.0 * std::f64::consts::PI.powi(2) * spectrum.gd0 * 0.01 * speed;
        let (fa, fb) = road.frequency_band();
        let two_pi = 2.0 * std::f64::consts::PI;
        let variance = |n: &[f64]| sv / two_pi * band_integral(n, &d, (two_pi * fa, two_pi * fb));
        let model = q.model();
        let fast = model.stochastic(&road).unwrap();
        let reference =
            model.stochastic_reference(&PreparedRoad::for_model(&model, &road).unwrap()).unwrap();
        for (m, n) in &numerators {
            let exact = variance(n).sqrt();
            let (f, r) = (fast.metric(*m).unwrap(), reference.metric(*m).unwrap());
            eprintln!(
                "b = {}: {} exact {exact:.10e}, fast {:.1e}, reference {:.1e}",
                q.b,
                m.code(),
                f / exact - 1.0,
                r / exact - 1.0
            );
            assert!((r / exact - 1.0).abs() < 1e-9, "{}: reference {r} vs {exact}", m.code());
            // The fast path's contract is 10⁻⁴ of an RMS value (measured here ≤ 5·10⁻⁶).
            assert!((f / exact - 1.0).abs() < 2e-5, "{}: {f} vs {exact}", m.code());
        }
        // The deflection velocity, a passenger.
        let exact = variance(&[0.0, 0.0, -q.kt * q.ms]).sqrt();
        let (f, r) =
            (fast.wheels()[0].deflection_velocity, reference.wheels()[0].deflection_velocity);
        eprintln!(
            "b = {}: SD velocity fast {:.1e}, reference {:.1e}",
            q.b,
            f / exact - 1.0,
            r / exact - 1.0
        );
        assert!(
            (r / exact - 1.0).abs() < 1e-9 && (f / exact - 1.0).abs() < 2e-5,
            "{f} {r} {exact}"
        );
    }
}

#[test]
fn a_quarter_car_with_an_inerter_is_its_hand_assembled_state_space() {
    let q = Quarter { ms: 420.0, mu: 60.0, k: 40_000.0, c: 1500.0, b: 80.0, kt: 190_000.0 };
    let (a, br) = q.state_space();
    let model = q.model();
    // The frequency response of BA, TF, TV, SD: C (jωI − A)⁻¹ B + D.
    let grid = [0.05, 0.5, 1.3, 2.7, 6.0, 9.5, 14.0, 40.0, 300.0];
    let table = model.frequency_response(&grid, None).unwrap();
    let outputs = table.outputs();
    for (k, &f) in grid.iter().enumerate() {
        let w = 2.0 * std::f64::consts::PI * f;
        let shifted = DMatrix::from_fn(4, 4, |i, j| {
            (if i == j { Complex64::new(0.0, w) } else { Complex64::new(0.0, 0.0) }) - a[(i, j)]
        });
        let x = shifted.lu().solve(&br.map(|v| Complex64::new(v, 0.0))).unwrap();
        let xd: Vec<Complex64> = x.iter().map(|v| v * Complex64::new(0.0, w)).collect();
        let [ba, tf, tv, sd] = q.outputs(x.as_slice(), &xd, 1.0);
        for (o, want) in [
            (Signal::BodyAcc, ba),
            (Signal::TyreForce(0), tf),
            (Signal::WheelVel(0), tv),
            (Signal::SuspDefl(0), sd),
        ] {
            let j = outputs.iter().position(|s| *s == o).unwrap();
            let got = table.at(k, j, 0);
            assert!((got - want).norm() <= 1e-10 * want.norm(), "{f} Hz {o:?}: {got} vs {want}");
        }
    }
    // The step response through the exact transition matrix of the hand-made A on a fine
    // grid: x_{n+1} − x_∞ = e^{AΔ}(x_n − x_∞).
    let (h, dt) = (0.05, 2e-5);
    let phi = (&a * dt).exp();
    let x_inf = DVector::from_vec(vec![h, h, 0.0, 0.0]);
    let mut e = -x_inf.clone();
    let mut samples = vec![Vec::new(); 4];
    for _ in 0..(6.0 / dt) as usize {
        let x = &e + &x_inf;
        let xd = &a * &x + &br * h;
        let c = |v: &DVector<f64>| v.iter().map(|x| Complex64::new(*x, 0.0)).collect::<Vec<_>>();
        for (s, y) in samples.iter_mut().zip(q.outputs(&c(&x), &c(&xd), h)) {
            s.push(y.re.abs());
        }
        e = &phi * e;
    }
    // Each output's largest sample, refined by the parabola through it and its neighbours.
    let peaks: Vec<f64> = samples
        .iter()
        .map(|v| {
            let i = (0..v.len()).max_by(|&i, &j| v[i].total_cmp(&v[j])).unwrap();
            if i == 0 || i + 1 == v.len() {
                return v[i];
            }
            let (a, b, c) = (v[i - 1], v[i], v[i + 1]);
            b + (a - c).powi(2) / (8.0 * (2.0 * b - a - c))
        })
        .collect();
    assert_eq!(samples[1][0], q.kt * h, "the ideal step's tyre force is k_t h at t = 0");
    let ours = model.peaks(&Road::paper_step(), SimOptions::default()).unwrap();
    for (j, m) in [
        PeakMetric::BodyAcceleration,
        PeakMetric::TyreForce,
        PeakMetric::WheelVelocity,
        PeakMetric::SuspensionDeflection,
    ]
    .into_iter()
    .enumerate()
    {
        let got = ours.metric(m).unwrap();
        // Sampled every 20 µs and refined by a parabola, a maximum is within ~(ωΔ)³ of it.
        let e = got / peaks[j] - 1.0;
        eprintln!("inerter {}: simulated {got:.9e}, sampled {:.9e}, {e:.1e}", m.code(), peaks[j]);
        assert!(e.abs() < 2e-6, "{}: {got} vs {}", m.code(), peaks[j]);
    }
}
