//! Modal analysis of the full car over the design bounds.

use ride::modal::{modes, FULL_CAR_MODE_LABELS};
use ride::models::FullCar;
use ride::{Design, DesignBounds, Vehicle};

#[test]
fn design_w_has_one_mode_per_label_in_a_plausible_order() {
    let car = FullCar::new(&Vehicle::default(), &Design::W).unwrap();
    let m = modes(&car.mechanism, &FULL_CAR_MODE_LABELS).unwrap();
    let mut labels: Vec<&str> = m.iter().map(|x| x.label.as_str()).collect();
    // Body modes first, then the seat, then the four wheel hops.
    assert!(labels[..3].contains(&"heave"));
    assert_eq!(labels[3], "seat");
    assert!(labels[4..].iter().all(|l| l.starts_with("wheel hop")));
    labels.sort();
    labels.dedup();
    assert_eq!(labels.len(), 8);
    // Values cross-checked against numpy.linalg.eig of the same A (damped frequencies
    // 1.270, 1.715, 1.807, 5.152, 9.052, 9.096, 9.739, 9.760 Hz).
    let damped: Vec<f64> = m.iter().map(|x| x.damped_frequency).collect();
    let want = [1.2698, 1.7152, 1.8067, 5.1524, 9.0520, 9.0963, 9.7392, 9.7604];
    for (g, w) in damped.iter().zip(want) {
        assert!((g - w).abs() < 1e-3, "damped {damped:?}");
    }
}

/// The paper: "the natural frequencies of the present vehicle model with design variable
/// ranges in Table 2 are about 1–10 Hz". Over all 64 corners of the bounds we find the
/// natural frequencies between 1.04 and 10.70 Hz (see docs/MODEL.md): the claim holds,
/// the top wheel-hop frequency slightly above 10 Hz with the stiffest rear springs. The bounds
/// 1.038 and 10.697 Hz are this model's own values: a regression pin.
#[test]
fn natural_frequencies_over_the_bounds_lie_in_about_1_to_10_hz() {
    let b = DesignBounds::default();
    let (lo, hi) = (b.lower(), b.upper());
    let (mut fmin, mut fmax) = (f64::INFINITY, 0.0f64);
    for corner in 0..64u32 {
        let x = std::array::from_fn(|i| if corner >> i & 1 == 1 { hi[i] } else { lo[i] });
        let car = FullCar::new(&Vehicle::default(), &Design::from_array(x)).unwrap();
        for m in modes(&car.mechanism, &FULL_CAR_MODE_LABELS).unwrap() {
            fmin = fmin.min(m.natural_frequency);
            fmax = fmax.max(m.natural_frequency);
        }
    }
    eprintln!("natural frequencies over the bounds: {fmin:.3} .. {fmax:.3} Hz");
    assert!((fmin - 1.038).abs() < 0.001, "lowest {fmin}");
    assert!((fmax - 10.697).abs() < 0.001, "highest {fmax}");
}
