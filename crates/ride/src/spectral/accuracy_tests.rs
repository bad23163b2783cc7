//! The quadrature's accuracy over many designs and roads, and the peak estimates it starts
//! from, against independent references.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::band::resonances;
use super::{stochastic_on, stochastic_reference, Coherence, PreparedRoad, RandomRoad};
use super::{RoadClass, RoadSpectrum};
use crate::models::FullCar;
use crate::{DesignBounds, Vehicle};

#[test]
fn every_rms_value_is_within_3e_4_of_the_converged_reference_over_random_designs_and_roads() {
    // SPEC §7 asks 10⁻³. Every other road is slow and wavy, where the wheelbase delay's
    // cross term oscillates most over the band. The worst here is 5.7·10⁻⁵; without the
    // period cap on the starting panels this test fails (and the example stochastic_accuracy
    // finds 1.05·10⁻³ over 1000 cases; 1.1·10⁻⁴ with it).
    let v = Vehicle::default();
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    for case in 0..150 {
        let design = DesignBounds::default().sample(&mut rng);
        let (speed, waviness) = if case % 2 == 0 {
            (rng.gen_range(5.0..10.0), rng.gen_range(1.5..1.8))
        } else {
            (rng.gen_range(5.0..40.0), rng.gen_range(1.5..3.0))
        };
        let coherence =
            [Coherence::Isotropic, Coherence::Independent, Coherence::Identical][case % 3];
        let spectrum = RoadSpectrum { coherence, waviness, ..RoadSpectrum::class(RoadClass::C) };
        let road = PreparedRoad::new(&v, &RandomRoad { speed, spectrum }).unwrap();
        let car = FullCar::new(&v, &design).unwrap();
        let (ours, reference) =
            (stochastic_on(&road, &car).unwrap(), stochastic_reference(&road, &car).unwrap());
        assert!(reference.relative_error <= 1e-11, "the reference did not converge");
        let values = ours.metrics.to_array().into_iter().chain(ours.rms);
        let references = reference.metrics.to_array().into_iter().chain(reference.rms);
        for (k, (a, b)) in values.zip(references).enumerate() {
            assert!(
                (a / b - 1.0).abs() <= 3e-4,
                "value {k} of case {case} ({speed} m/s, waviness {waviness}, {coherence:?}): \
                 {a} vs {b}"
            );
        }
    }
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
