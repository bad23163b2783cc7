//! The quadrature's accuracy over many designs and roads, and the peak estimates it starts
//! from, against independent references.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::accuracy_over;
use super::band::resonances;
use crate::models::FullCar;
use crate::{DesignBounds, Vehicle};

#[test]
fn every_rms_value_is_within_3e_4_of_the_converged_reference_over_random_designs_and_roads() {
    // SPEC §7 asks 10⁻³. Every other road is slow and wavy, where the wheelbase delay's
    // cross term oscillates most over the band. The worst here is 5.7·10⁻⁵; without the
    // period cap on the starting panels this test fails (and the example stochastic_accuracy
    // finds 1.05·10⁻³ over 1000 cases; 1.1·10⁻⁴ with it).
    let a = accuracy_over(150, 17, |case, rng| {
        if case % 2 == 0 {
            (rng.gen_range(5.0..10.0), rng.gen_range(1.5..1.8))
        } else {
            (rng.gen_range(5.0..40.0), rng.gen_range(1.5..3.0))
        }
    })
    .unwrap();
    assert!(a.worst <= 3e-4, "{a:?}");
}

#[test]
fn the_peak_estimates_lie_within_ten_percent_of_the_undamped_modes() {
    let v = Vehicle::default();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for _ in 0..200 {
        let car = FullCar::new(&v, &DesignBounds::default().sample(&mut rng)).unwrap();
        let mut exact = resonances::<8>(&car.mechanism).unwrap();
        let mut estimate = car.frequency_response().unwrap().peaks().unwrap();
        exact.sort_by(|a, b| a.0.total_cmp(&b.0));
        estimate.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(exact.len(), estimate.len());
        for (e, x) in estimate.iter().zip(&exact) {
            assert!((e.0 / x.0 - 1.0).abs() < 0.1, "{estimate:?} against {exact:?}");
            assert!(e.1 > 0.0 && e.1 < 4.0 * x.1.max(0.01), "{estimate:?} against {exact:?}");
        }
    }
}
