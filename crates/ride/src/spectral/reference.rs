//! A converged reference for the stochastic metrics, by a path independent of the fast one:
//! the scalar complex solve ([`FrequencyResponse::combined`]), the library's sine, cosine and
//! Bessel function, the weightings' magnitudes, on 600 fixed panels refined to 10⁻¹¹. For
//! tests and accuracy studies (`cargo run --release -p ride --example stochastic_accuracy`);
//! about a hundred times the cost of [`stochastic_on`](super::stochastic_on).

use crate::error::RideError;
use crate::models::FullCar;
#[cfg(doc)]
use crate::spectral::frf::FrequencyResponse;
use crate::spectral::metrics::{integrands, StochasticMetrics};
use crate::spectral::quadrature::{integrate_each, Integral};
use crate::spectral::stochastic::{PreparedRoad, StochasticEvaluation};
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
