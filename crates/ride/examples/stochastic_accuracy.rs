//! The stochastic metrics' accuracy: over random designs (uniform within the bounds) and
//! random roads (every other one class C at 20 m/s; the rest 5–40 m/s, waviness 1.5–3; the
//! three coherences in turn), the worst relative error of every RMS value against the
//! converged reference, and the frequencies evaluated per design: docs/MODEL.md's figures.
//!
//! `cargo run --release -p ride --example stochastic_accuracy [CASES]` (default 1000)

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use ride::models::FullCar;
use ride::spectral::{
    stochastic_on, stochastic_reference, Coherence, PreparedRoad, RandomRoad, RoadClass,
    RoadSpectrum, STOCHASTIC_CODES,
};
use ride::{DesignBounds, Vehicle};

fn main() {
    let cases: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(1000);
    let v = Vehicle::default();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let (mut worst, mut at, mut frequencies) = (0.0f64, String::new(), 0);
    for case in 0..cases {
        let design = DesignBounds::default().sample(&mut rng);
        let (speed, waviness) = if case % 2 == 0 {
            (20.0, 2.0)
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
        frequencies += ours.frequencies;
        let pairs = ours.metrics.to_array().into_iter().zip(reference.metrics.to_array());
        let named = STOCHASTIC_CODES.iter().map(|c| c.to_string());
        let per_output = ours.rms.into_iter().zip(reference.rms);
        let outputs = (0..ours.rms.len()).map(|o| format!("output {o}"));
        for (name, (a, b)) in named.chain(outputs).zip(pairs.chain(per_output)) {
            let e = (a / b - 1.0).abs();
            if e > worst {
                worst = e;
                at = format!(
                    "{name}, case {case}, {speed:.1} m/s, waviness {waviness:.2}, {coherence:?}"
                );
            }
        }
    }
    println!(
        "{cases} designs and roads: worst relative error of an RMS value {worst:.2e} ({at}); \
         {:.1} frequencies per design",
        frequencies as f64 / cases as f64
    );
}
