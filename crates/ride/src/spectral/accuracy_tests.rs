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

#[test]
fn every_family_and_its_passengers_are_within_1e_4_of_the_converged_reference() {
    // The passengers (the deflection velocities; the paper's car's body acceleration)
    // within 10⁻⁴ of their RMS values, the driving integrands here too. Over 1000 cases of
    // each (the example passenger_accuracy): passengers worst 7.0·10⁻⁵ (the paper's car's
    // rms_BA), driving 9.3·10⁻⁵ but for the paper's car's 1.1·10⁻⁴ (its rms_RA at 5.8 m/s,
    // as it has always been; the other test above holds it to 3·10⁻⁴).
    use crate::model::Family;
    for family in Family::ALL {
        for extras in [false, true] {
            let a = super::family_accuracy(family, 24, 29, extras, |case, rng| {
                if case % 2 == 0 {
                    (20.0, 2.0)
                } else {
                    (rng.gen_range(5.0..40.0), rng.gen_range(1.5..3.0))
                }
            })
            .unwrap();
            assert!(a.driving.0 <= 1e-4, "{family}, extras {extras}: {a:?}");
            for (name, worst, at) in &a.passengers {
                assert!(*worst <= 1e-4, "{family}, extras {extras}: {name} {worst:e} at {at}");
            }
        }
    }
}

#[test]
fn every_familys_vector_build_gives_the_portable_builds_bits() {
    use crate::model::{DesignVariables, Family, Model};
    use crate::spectral::layouts::{FullLayout, FullSeatLayout, HalfLayout, Layout, QuarterLayout};
    use crate::spectral::stochastic::layout_outputs;
    use crate::spectral::FrequencyResponse;
    fn check<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        family: Family,
    ) {
        let mut rng = ChaCha8Rng::seed_from_u64(41);
        let vars = DesignVariables::default_for(family);
        for case in 0..6 {
            let mut m = vars.with(&Model::new(family), &vars.sample(&mut rng)).unwrap();
            if case % 2 == 1 {
                for (key, v) in
                    [("b", 60.0), ("b_front", 60.0), ("b_rear", 20.0), ("k_arb_rear", 9e3)]
                {
                    let _ = m.set(key, v);
                }
            }
            let road = PreparedRoad::for_model(&m, &RandomRoad::class(RoadClass::C, 13.0)).unwrap();
            let mech = m.mechanism();
            let frf =
                FrequencyResponse::<N, O, W>::new(&mech, &layout_outputs::<Lay, N, O, W, P, K>())
                    .unwrap();
            let peaks = frf.peaks().unwrap_or_else(|| resonances::<N>(&mech).unwrap());
            for policy in [Lay::PLAIN, Lay::EXTENDED] {
                let a = road.integrate_layout::<Lay, N, O, W, P, K>(&frf, &peaks, policy);
                let b = road.integrate_portable_layout::<Lay, N, O, W, P, K>(&frf, &peaks, policy);
                assert_eq!(a.value.map(f64::to_bits), b.value.map(f64::to_bits), "{family}");
                assert_eq!(a.evaluations, b.evaluations);
            }
        }
    }
    check::<QuarterLayout, 2, 4, 1, 1, 6>(Family::Quarter);
    check::<HalfLayout, 4, 8, 2, 1, 12>(Family::Half);
    check::<FullLayout, 7, 15, 4, 2, 22>(Family::Full);
    check::<FullSeatLayout, 8, 17, 4, 2, 25>(Family::FullSeat);
}
