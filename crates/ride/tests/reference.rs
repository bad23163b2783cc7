//! Reference tests of the ride model: the paper's Table 4, an independent RK4 integrator,
//! step-size convergence, and roads described two ways.

use nalgebra::DVector;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use ride::models::{wheel_points, FullCar};
use ride::road::RoadInput;
use ride::{evaluate, Design, DesignBounds, Road, RoadProfile, SimOptions, Vehicle};

fn random_design(rng: &mut ChaCha8Rng) -> Design {
    DesignBounds::default().sample(rng)
}

/// The paper's Table 4: design W on the step road (SPEC §5).
#[test]
fn design_w_reproduces_table_4_within_half_a_percent() {
    let e = evaluate(&Vehicle::default(), &Design::W, &Road::paper_step(), SimOptions::default())
        .unwrap();
    let table4 = ride::PAPER_TABLE_4.to_array();
    for ((got, want), code) in
        e.metrics.to_array().iter().zip(table4).zip(["SA", "PA", "RA", "TF", "TV", "SD"])
    {
        let rel = (got / want - 1.0).abs();
        assert!(rel < 0.005, "{code}: {got} vs the paper's {want} ({:.3} %)", 100.0 * rel);
    }
}

/// The fifteen ride quantities written out from the state and its derivative, without the
/// simulator's output rows: SA, PA, RA, then per wheel TF, TV, SD.
fn quantities(
    car: &FullCar,
    x: &DVector<f64>,
    xdot: &DVector<f64>,
    r: &[f64],
    rd: &[f64],
) -> [f64; 15] {
    let v = &car.vehicle;
    let mut y = [0.0; 15];
    y[0] = xdot[8 + 7];
    y[1] = xdot[8 + 1];
    y[2] = xdot[8 + 2];
    for (i, (l, s)) in wheel_points(v).into_iter().enumerate() {
        let (z, zd) = (x[3 + i], x[8 + 3 + i]);
        y[3 + i] = v.tyre_stiffness * (r[i] - z) + v.tyre_damping * (rd[i] - zd);
        y[7 + i] = zd;
        y[11 + i] = x[0] + l * x[1] + s * x[2] - z;
    }
    y
}

/// Classical RK4 at a fixed small step, landing exactly on every input event, with the
/// outputs sampled at every step (the right limit at events): an independent reference.
fn rk4_metrics(car: &FullCar, input: &RoadInput, dt: f64, t_end: f64) -> [f64; 6] {
    let ss = car.mechanism.state_space();
    let w = input.wheels.len();
    let road = |t: f64| -> (Vec<f64>, Vec<f64>) { (0..w).map(|i| input.eval(i, t)).unzip() };
    let f = |t: f64, x: &DVector<f64>| {
        let (r, rd) = road(t);
        &ss.a * x + &ss.b_r * DVector::from_vec(r) + &ss.b_v * DVector::from_vec(rd)
    };
    let mut events: Vec<f64> =
        input.wheels.iter().flatten().map(|p| p.start).filter(|&t| t < t_end).collect();
    events.push(t_end);
    events.sort_by(f64::total_cmp);
    // Start at rest on the initial level: x = −A⁻¹B_r r0.
    let r0 = DVector::from_vec(input.initial.clone());
    let mut x = -ss.a.clone().lu().solve(&(&ss.b_r * r0)).unwrap();
    let mut peaks = [0.0f64; 15];
    let mut t = 0.0;
    let record = |t: f64, x: &DVector<f64>, peaks: &mut [f64; 15]| {
        let (r, rd) = road(t);
        let y = quantities(car, x, &f(t, x), &r, &rd);
        for (p, v) in peaks.iter_mut().zip(y) {
            *p = p.max(v.abs());
        }
    };
    for &te in &events {
        while t < te - 1e-15 {
            let h = dt.min(te - t);
            // The input is smooth inside (t, te): evaluate it just inside at the ends.
            let k1 = f(t + 1e-13, &x);
            let k2 = f(t + h / 2.0, &(&x + &k1 * (h / 2.0)));
            let k3 = f(t + h / 2.0, &(&x + &k2 * (h / 2.0)));
            let k4 = f(t + h - 1e-13, &(&x + &k3 * h));
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
            t += h;
            record(t - 1e-13, &x, &mut peaks);
        }
        t = te;
        record(t, &x, &mut peaks);
    }
    let sum = |from: usize| peaks[from..from + 4].iter().sum::<f64>();
    [peaks[0], peaks[1], peaks[2], sum(3), sum(7), sum(11)]
}

fn assert_close(got: [f64; 6], want: [f64; 6], rel: f64, what: &str) {
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        let e = (g / w - 1.0).abs();
        assert!(e <= rel, "{what}: metric {i}: exact {g} vs reference {w}, relative {e:e}");
    }
}

#[test]
fn exact_simulation_agrees_with_rk4_on_random_designs() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let v = Vehicle::default();
    let roads = [
        Road::paper_step(),
        Road::paper_step(),
        Road::paper_step(),
        Road::paper_step(),
        Road::paper_bumps_low(),
        Road::paper_bumps_high(),
        Road { speed: 15.0, profile: RoadProfile::Step { height: -0.03, ramp_length: 0.2 } },
    ];
    for (k, road) in roads.iter().enumerate() {
        let d = if k == 0 { Design::W } else { random_design(&mut rng) };
        let exact = evaluate(&v, &d, road, SimOptions::default()).unwrap();
        let car = FullCar::new(&v, &d).unwrap();
        let reference = rk4_metrics(&car, &road.input(&v), 2e-5, exact.decay_time + 0.5);
        let worst = exact
            .metrics
            .to_array()
            .iter()
            .zip(reference)
            .map(|(g, w)| (g / w - 1.0).abs())
            .fold(0.0, f64::max);
        eprintln!("RK4 vs exact on road {k}: largest relative difference {worst:.1e}");
        assert_close(
            exact.metrics.to_array(),
            reference,
            1e-4,
            &format!("design {d:?} on {road:?}"),
        );
    }
}

#[test]
fn halving_the_step_moves_no_metric_by_more_than_0_05_percent() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let v = Vehicle::default();
    let roads = [Road::paper_step(), Road::paper_bumps_low(), Road::paper_bumps_high()];
    for road in &roads {
        for _ in 0..4 {
            let d = random_design(&mut rng);
            let coarse = evaluate(&v, &d, road, SimOptions::default()).unwrap();
            let fine = evaluate(
                &v,
                &d,
                road,
                SimOptions { step: Some(coarse.step / 2.0), ..Default::default() },
            )
            .unwrap();
            // Five times tighter than the 0.05 % of the contract (measured: ≤ 3.3e-5, on the
            // 50 Hz road's tyre force; ≤ 2e-6 on the step road).
            assert_close(
                coarse.metrics.to_array(),
                fine.metrics.to_array(),
                1e-4,
                &format!("{road:?}"),
            );
        }
    }
}

#[test]
fn a_linear_profile_equals_the_ramped_step_it_describes() {
    let v = Vehicle::default();
    let ramp = Road { speed: 20.0, profile: RoadProfile::Step { height: 0.05, ramp_length: 0.3 } };
    let profile = Road {
        speed: 20.0,
        profile: RoadProfile::Profile { points: vec![(10.0, 0.0), (10.3, 0.05), (50.0, 0.05)] },
    };
    let a = evaluate(&v, &Design::W, &ramp, SimOptions::default()).unwrap();
    let b = evaluate(&v, &Design::W, &profile, SimOptions::default()).unwrap();
    assert_close(a.metrics.to_array(), b.metrics.to_array(), 1e-12, "ramp vs profile");
}

#[test]
fn a_very_short_ramp_tends_to_the_ideal_step() {
    let v = Vehicle::default();
    let ideal = evaluate(&v, &Design::W, &Road::paper_step(), SimOptions::default()).unwrap();
    let ramp = Road { speed: 20.0, profile: RoadProfile::Step { height: 0.05, ramp_length: 1e-5 } };
    let r = evaluate(&v, &Design::W, &ramp, SimOptions::default()).unwrap();
    assert_close(r.metrics.to_array(), ideal.metrics.to_array(), 1e-4, "1e-5 m ramp vs ideal step");
}

#[test]
fn history_agrees_with_the_exact_peaks() {
    let v = Vehicle::default();
    let sim = ride::simulator(&v, &Design::W, SimOptions::default()).unwrap();
    let input = Road::paper_step().input(&v);
    let peaks = sim.peaks(&input).unwrap();
    let h = sim.history(&input, 1e-4, 3.0).unwrap();
    for o in ride::RideOutput::ALL {
        let (j, p) = (o.index(), peaks.peaks[o.index()]);
        let sampled = h.outputs.iter().map(|y| y[j].abs()).fold(0.0, f64::max);
        // Sampled at 0.1 ms the maximum is just below the continuous one (which is itself
        // within the degree-7 Hermite interpolation error, ~1e-6, of the true peak).
        assert!(sampled <= p.value * (1.0 + 1e-5), "{o}: sampled {sampled} > exact {}", p.value);
        assert!(sampled >= p.value * (1.0 - 1e-4), "{o}: sampled {sampled} vs exact {}", p.value);
    }
    // Everything settles on the raised road: the car ends up 5 cm higher.
    let long = sim.history(&input, 0.01, 30.0).unwrap();
    let last = long.states.last().unwrap();
    assert!((last[0] - 0.05).abs() < 1e-6 && (last[7] - 0.05).abs() < 1e-6, "{last:?}");
    assert_eq!(h.time.len(), 30001);
}
