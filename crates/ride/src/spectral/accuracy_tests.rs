//! The quadrature's accuracy over many designs and roads, and the peak estimates it starts
//! from, against independent references.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::band::resonances;
use super::{accuracy_over, Coherence, PreparedRoad, RandomRoad, RoadClass, RoadSpectrum};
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
fn the_vector_unit_and_the_baseline_instruction_set_give_the_same_bits() {
    // On a CPU with AVX2 and FMA `integrate` runs the quadrature and the integrands compiled
    // for them; the portable build of the same code must agree bit for bit (its fused
    // multiply–adds are libm's `fma`, exactly rounded like the instruction).
    let v = Vehicle::default();
    let mut rng = ChaCha8Rng::seed_from_u64(23);
    for coherence in [Coherence::Isotropic, Coherence::Independent, Coherence::Identical] {
        let spectrum = RoadSpectrum { coherence, ..RoadSpectrum::class(RoadClass::C) };
        let road = PreparedRoad::new(&v, &RandomRoad { speed: 17.0, spectrum }).unwrap();
        for _ in 0..10 {
            let car = FullCar::new(&v, &DesignBounds::default().sample(&mut rng)).unwrap();
            let frf = car.frequency_response().unwrap();
            let peaks = frf.peaks().unwrap();
            let (a, b) = (road.integrate(&frf, &peaks), road.integrate_portable(&frf, &peaks));
            assert_eq!(a.value.map(f64::to_bits), b.value.map(f64::to_bits));
            assert_eq!(a.evaluations, b.evaluations);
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
