//! A converged reference for the stochastic metrics, by a path independent of the fast one:
//! the scalar complex solve ([`FrequencyResponse::combined`]), the library's sine, cosine and
//! Bessel function, the weightings' magnitudes, on 600 fixed panels refined to 10⁻¹¹. For
//! tests and accuracy studies (`cargo run --release -p ride --example stochastic_accuracy`);
//! about a hundred times the cost of [`stochastic_on`]. [`accuracy_over`] measures the one
//! against the other over random designs and roads.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::error::RideError;
use crate::models::FullCar;
use crate::outputs::RideOutput;
use crate::road::spectrum::{Coherence, RandomRoad, RoadClass, RoadSpectrum};
#[cfg(doc)]
use crate::spectral::frf::FrequencyResponse;
use crate::spectral::metrics::{integrands, StochasticMetrics, STOCHASTIC_CODES};
use crate::spectral::quadrature::{integrate_each, Integral};
use crate::spectral::stochastic::{stochastic_on, PreparedRoad, StochasticEvaluation};
use crate::vehicle::{DesignBounds, Vehicle};
use crate::weighting::Weighting;

/// Panels, evenly spaced in `ln f` over the band, before refinement.
const PANELS: usize = 600;

/// The ten metrics of a car on a prepared road, converged to 10⁻¹¹ of every variance.
pub fn stochastic_reference(
    road: &PreparedRoad,
    car: &FullCar,
) -> Result<StochasticEvaluation, RideError> {
    let frf = car.frequency_response()?;
    let (lo, hi) = road.band();
    let (lo, hi) = (lo.ln(), hi.ln());
    let breaks: Vec<f64> =
        (0..=PANELS).map(|i| lo + (hi - lo) * i as f64 / PANELS as f64).collect();
    let Integral { value, relative_error, evaluations } = integrate_each(
        |u| {
            let f = u.exp();
            let g = road.response_psd(&frf, f);
            let (wk, we) = (Weighting::Wk.magnitude(f).powi(2), Weighting::We.magnitude(f).powi(2));
            integrands(|o| g[o], wk, we).map(|y| y * f)
        },
        &breaks,
        1e-11,
        1e-12,
        20 * PANELS,
    );
    let (metrics, rms) = StochasticMetrics::from_variances(&value);
    Ok(StochasticEvaluation { metrics, rms, relative_error, frequencies: evaluations })
}

/// The worst error of the fast path against [`stochastic_reference`] over random cases.
#[derive(Debug, Clone, PartialEq)]
pub struct Accuracy {
    /// The worst relative error of an RMS value (the ten metrics and every output's).
    pub worst: f64,
    /// Where it occurred: the value, the case and its road.
    pub at: String,
    /// Frequencies the fast path evaluated per design, on average.
    pub frequencies: f64,
}

/// [`stochastic_on`] against [`stochastic_reference`] for the default
/// vehicle over `cases` designs drawn uniformly within the default bounds, on class-C roads
/// of the three coherences in turn, at the speed and waviness `road(case, rng)` draws.
pub fn accuracy_over(
    cases: usize,
    seed: u64,
    mut road: impl FnMut(usize, &mut ChaCha8Rng) -> (f64, f64),
) -> Result<Accuracy, RideError> {
    let v = Vehicle::default();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Accuracy { worst: 0.0, at: String::new(), frequencies: 0.0 };
    for case in 0..cases {
        let design = DesignBounds::default().sample(&mut rng);
        let (speed, waviness) = road(case, &mut rng);
        let coherence =
            [Coherence::Isotropic, Coherence::Independent, Coherence::Identical][case % 3];
        let spectrum = RoadSpectrum { coherence, waviness, ..RoadSpectrum::class(RoadClass::C) };
        let prepared = PreparedRoad::new(&v, &RandomRoad { speed, spectrum })?;
        let car = FullCar::new(&v, &design)?;
        let (ours, reference) =
            (stochastic_on(&prepared, &car)?, stochastic_reference(&prepared, &car)?);
        if reference.relative_error > 1e-11 {
            return Err(RideError::InvalidModel(format!(
                "the reference of case {case} did not converge"
            )));
        }
        out.frequencies += ours.frequencies as f64 / cases as f64;
        let values = ours.metrics.to_array().into_iter().chain(ours.rms);
        let references = reference.metrics.to_array().into_iter().chain(reference.rms);
        for (k, (a, b)) in values.zip(references).enumerate() {
            let e = (a / b - 1.0).abs();
            if e > out.worst || e.is_nan() {
                let name = match STOCHASTIC_CODES.get(k) {
                    Some(code) => code.to_string(),
                    None => {
                        format!("RMS of {}", RideOutput::ALL[k - STOCHASTIC_CODES.len()].code())
                    }
                };
                out.worst = e;
                out.at = format!(
                    "{name}, case {case}, {speed:.1} m/s, waviness {waviness:.2}, {coherence:?}"
                );
            }
        }
    }
    Ok(out)
}
