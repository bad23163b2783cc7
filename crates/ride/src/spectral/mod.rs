//! Random roads and frequency-domain ride: ISO 8608 road spectra ([`spectrum`]), the
//! ISO 2631-1 weightings ([`weighting`]), the exact frequency response of the car
//! ([`frf`]) and the stationary RMS metrics of SPEC §7 ([`stochastic`](mod@stochastic)), integrated over the band
//! ([`band`]) by adaptive Gauss–Kronrod quadrature ([`quadrature`]); and the synthesis of random
//! two-track profiles ([`synthesis`]).

pub mod band;
mod coherence;
mod dense;
pub mod frf;
pub mod holding;
mod kernel;
pub mod lanes;
mod layouts;
mod metrics;
mod outcome;
mod output_form;
mod peaks;
mod prepared;
pub mod quadrature;
mod reference;
mod rules;
mod solve;
pub mod stochastic;
pub mod synthesis;

/// The road spectra and the weightings live below the models that both the time and the
/// frequency domain use (`road::spectrum`, `weighting`); they are re-exported here, where
/// the frequency-domain code has always named them.
pub use crate::{road::spectrum, weighting};

pub use frf::FrequencyResponse;
pub use reference::{
    accuracy_over, family_accuracy, stochastic_reference, Accuracy, FamilyAccuracy,
};
pub use spectrum::{Coherence, RandomRoad, RoadClass, RoadSpectrum};
pub use stochastic::{
    iso_weighting, stochastic, stochastic_on, FullCarResponse, ModelStochastic, PreparedRoad,
    StochasticEvaluation, StochasticMetric, StochasticMetrics, WheelRms, STOCHASTIC_CODES,
    STOCHASTIC_UNITS,
};
pub use weighting::Weighting;

#[cfg(test)]
mod accuracy_tests;
#[cfg(test)]
mod layout_tests;
#[cfg(test)]
mod tests;
