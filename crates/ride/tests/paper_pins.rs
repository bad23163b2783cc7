//! **Regression pins**, not independent references: the paper's car's values as computed
//! at commit 4da694e, before the models became data, to the bit. The `full-seat` model and
//! the crate's first API over it must give them unchanged: the six peak metrics and fifteen
//! output peaks of W on the step, W's ten class-C metrics and fifteen RMS values, and a hash
//! of the bits of 30 random designs on the step, both bump roads and class-C roads of every
//! coherence. (The independent references are Table 4, RK4, step halving and the converged
//! stochastic reference, in the other tests.)

use rand::SeedableRng;
use ride::model::{Family, Model, PeakMetric, RmsMetric};
use ride::spectral::{stochastic, Coherence, RandomRoad, RoadClass, RoadSpectrum};
use ride::{evaluate, Design, DesignBounds, RideOutput, Road, SimOptions, Vehicle};

/// W on the step road at 4da694e: SA PA RA TF TV SD.
const STEP_METRICS: [f64; 6] = [
    5.2357207797186165,
    2.9651258653893784,
    5.434463807601028,
    39250.470310047516,
    6.491437583475214,
    0.17597600322704032,
];

/// W's fifteen output peaks on the step road at 4da694e, in the order of `RideOutput::ALL`.
const STEP_PEAKS: [f64; 15] = [
    5.2357207797186165,
    2.9651258653893784,
    5.434463807601028,
    10000.0,
    9608.882420316993,
    9520.645159036465,
    10120.942730694058,
    1.4507242259461912,
    1.4976118663940639,
    1.7421489135636428,
    1.8009525775713167,
    0.04377872618703382,
    0.03752379925033114,
    0.04326735003450649,
    0.05140612775516887,
];

/// W on class C at 20 m/s, isotropic, at 4da694e: the ten codes of SPEC §7 in order.
const CLASS_C_METRICS: [f64; 10] = [
    1.030724403447072,
    0.549244294304213,
    0.42335269712131696,
    1.087104079758834,
    1.354537061606157,
    0.9787919650226049,
    1.0233927307322264,
    1316.2136997649561,
    0.1908319137490613,
    0.01201962565062126,
];

/// W's fifteen RMS values on class C at 4da694e.
const CLASS_C_RMS: [f64; 15] = [
    1.354537061606157,
    0.9787919650226049,
    1.0233927307322264,
    1301.4512259162857,
    1316.2136997649561,
    987.2967626902446,
    977.4586168894825,
    0.17372958309205488,
    0.17427658851804254,
    0.1908319137490613,
    0.19075735546116246,
    0.01067173484498238,
    0.010807214679879619,
    0.01201962565062126,
    0.011807553186402473,
];

fn bits<const N: usize>(x: [f64; N]) -> [u64; N] {
    x.map(f64::to_bits)
}

#[test]
fn w_on_the_step_has_the_bits_it_had() {
    let e = evaluate(&Vehicle::default(), &Design::W, &Road::paper_step(), SimOptions::default())
        .unwrap();
    assert_eq!(bits(e.metrics.to_array()), bits(STEP_METRICS));
    assert_eq!(bits(e.peaks.map(|p| p.value)), bits(STEP_PEAKS));
    assert_eq!((e.steps, e.decay_time.to_bits()), (33, 0.8402330745396296f64.to_bits()));
    // The model of the new layer, the same numbers.
    let m = Model::new(Family::FullSeat).peaks(&Road::paper_step(), SimOptions::default()).unwrap();
    for (k, metric) in ride::Metric::ALL.into_iter().enumerate() {
        assert_eq!(
            m.metric(PeakMetric::from(metric)).unwrap().to_bits(),
            STEP_METRICS[k].to_bits()
        );
    }
    for (o, want) in RideOutput::ALL.iter().zip(STEP_PEAKS) {
        let s = ride::model::Family::FullSeat.outputs()[o.index()];
        assert_eq!(s.code(), o.code());
        assert_eq!(m.peak(s).unwrap().value.to_bits(), want.to_bits());
    }
}

#[test]
fn w_on_class_c_has_the_bits_it_had() {
    let road = RandomRoad::class(RoadClass::C, 20.0);
    let e = stochastic(&Vehicle::default(), &Design::W, &road).unwrap();
    assert_eq!(bits(e.metrics.to_array()), bits(CLASS_C_METRICS));
    assert_eq!(bits(e.rms), bits(CLASS_C_RMS));
    assert_eq!(e.frequencies, 141);
    let m = Model::new(Family::FullSeat).stochastic(&road).unwrap();
    for (k, s) in ride::spectral::StochasticMetric::ALL.into_iter().enumerate() {
        assert_eq!(m.metric(RmsMetric::from(s)).unwrap().to_bits(), CLASS_C_METRICS[k].to_bits());
    }
    assert_eq!(m.frequencies, 141);
}

fn fnv(h: &mut u64, x: f64) {
    for b in x.to_bits().to_le_bytes() {
        *h ^= b as u64;
        *h = h.wrapping_mul(0x100000001b3);
    }
}

#[test]
fn thirty_random_designs_on_every_paper_road_and_class_c_have_the_bits_they_had() {
    let v = Vehicle::default();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2024);
    let (mut hp, mut hs) = (0xcbf29ce484222325u64, 0xcbf29ce484222325u64);
    for k in 0..30 {
        let d = DesignBounds::default().sample(&mut rng);
        for r in [Road::paper_step(), Road::paper_bumps_low(), Road::paper_bumps_high()] {
            for p in evaluate(&v, &d, &r, SimOptions::default()).unwrap().peaks {
                fnv(&mut hp, p.value);
            }
        }
        let coherence = [Coherence::Isotropic, Coherence::Independent, Coherence::Identical][k % 3];
        let spectrum = RoadSpectrum {
            coherence,
            waviness: [2.0, 1.7, 2.6][k % 3],
            ..RoadSpectrum::class(RoadClass::C)
        };
        let s = stochastic(&v, &d, &RandomRoad { speed: 5.0 + k as f64, spectrum }).unwrap();
        for x in s.metrics.to_array().into_iter().chain(s.rms) {
            fnv(&mut hs, x);
        }
    }
    assert_eq!((hp, hs), (0xce5d30be19f07c9a, 0xb9b35d4568bd97b2));
}
