//! The stochastic ride metrics of SPEC §7 and §8: stationary RMS values of a model's
//! outputs on a random road, the integrals of their response spectra over the road's band.
//!
//! For output y with frequency response `H_w(jω)` to wheel input w, the full cars' right
//! track feeds wheels FR and RR, the left FL and RL, and a rear wheel sees its front wheel's
//! track `τ = (a+b)/v` later. With each track's one-sided PSD `G_t(f)` and their coherence γ,
//! the output's one-sided PSD is
//!
//! `G_y(f) = G_t(f) · (|h_R|² + |h_L|² + 2γ Re(h_R h̄_L))`,
//! `h_R = H_FR + e^{−jωτ} H_RR`, `h_L = H_FL + e^{−jωτ} H_RL`;
//!
//! on one track (the quarter and half car) `G_y = G_t |h|²`, `h = H_front + e^{−jωτ} H_rear`
//! (the quarter car's `h = H`). Exact for the linear model: the delay and the coherence enter
//! as they are, with no rational approximation. Weighted metrics multiply `G_y` by `|W(f)|²`
//! (ISO 2631-1), a rate's PSD is `ω² G_y`. Each family's integrands are one table
//! ([`super::layouts`]). The variance `∫ G_y df` over `[v n_min, v n_max]` is integrated in
//! `ln f` by adaptive Gauss–Kronrod ([`super::quadrature`]), from panels with an edge near
//! every peak of the response ([`FrequencyResponse::peaks`]) and none spanning more than
//! eight periods `1/τ` of the delay's cross term — a 7- or 11-point rule where every pole is
//! far from a panel, the 15-point one elsewhere — until the difference of each panel's
//! Kronrod and Gauss rules is 1.5 % of every driving variance ([`VARIANCE_TOLERANCE`]). The
//! Kronrod estimate returned is far better: within 1.1·10⁻⁴ of a converged integral for every
//! RMS value of the paper's car over 1000 random designs and roads, within 10⁻⁴ of a
//! brute-force integral of the definition (tests). The response is evaluated at four
//! frequencies at once, in the lanes of a vector register.

use crate::elements::Mechanism;
use crate::error::RideError;
use crate::model::statics::static_tyre_loads;
use crate::model::{Family, Model, Parameter};
use crate::models::FullCar;
use crate::outputs::{Output, RideOutput, RIDE_OUTPUTS};
use crate::road::spectrum::RandomRoad;
pub use crate::spectral::band::{band_integral, resonances, MAX_PERIODS_PER_PANEL};
use crate::spectral::frf::FrequencyResponse;
use crate::spectral::layouts::{
    FullLayout, FullSeatLayout, HalfLayout, Layout, Policy, QuarterLayout,
};
pub use crate::spectral::metrics::{
    iso_weighting, StochasticMetric, StochasticMetrics, AV_FACTORS, STOCHASTIC_CODES,
    STOCHASTIC_UNITS,
};
pub use crate::spectral::outcome::{ModelStochastic, WheelRms};
pub use crate::spectral::prepared::PreparedRoad;
use crate::spectral::quadrature::Integral;
use crate::vehicle::{Design, Vehicle};

pub use crate::spectral::frf::FullCarResponse;
pub use crate::spectral::layouts::VARIANCE_TOLERANCE;

impl FullCar {
    /// The frequency response of this car's fifteen ride outputs ([`RideOutput::ALL`]).
    pub fn frequency_response(&self) -> Result<FullCarResponse, RideError> {
        let outputs: [Output; RIDE_OUTPUTS] = RideOutput::ALL.map(RideOutput::output);
        FrequencyResponse::new(&self.mechanism, &outputs)
    }
}

/// The stochastic metrics with the quadrature's account.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StochasticEvaluation {
    /// The ten metrics.
    pub metrics: StochasticMetrics,
    /// Per ride output ([`RideOutput::ALL`]), the RMS value (unweighted).
    pub rms: [f64; RIDE_OUTPUTS],
    /// The quadrature's stopping measure, `|K − G|` relative to each variance (the worst):
    /// a bound on the cruder Gauss rules, not on the returned values (see
    /// [`VARIANCE_TOLERANCE`]).
    pub relative_error: f64,
    /// Frequencies at which the response was evaluated.
    pub frequencies: usize,
}

/// The ten stochastic metrics of a design on a random road (SPEC §7).
///
/// ```
/// use ride::spectral::{stochastic, RandomRoad, RoadClass};
/// use ride::{Design, Vehicle};
/// let e = stochastic(&Vehicle::default(), &Design::W, &RandomRoad::class(RoadClass::C, 20.0))?;
/// assert!(e.metrics.aw_SA > 0.1 && e.metrics.aw_SA < 2.0);
/// assert!(e.relative_error <= 1.5e-2);
/// # Ok::<(), ride::RideError>(())
/// ```
pub fn stochastic(
    vehicle: &Vehicle,
    design: &Design,
    road: &RandomRoad,
) -> Result<StochasticEvaluation, RideError> {
    let prepared = PreparedRoad::new(vehicle, road)?;
    // (The vehicle checked once: the road's preparation checked it.)
    design.validate()?;
    stochastic_on(&prepared, &FullCar::checked(vehicle, design))
}

/// [`stochastic`] on a prepared road (the vehicle it was prepared for): the `full-seat`
/// model's evaluation ([`Model::stochastic_on`]), its ten SPEC §7 metrics and fifteen
/// outputs' RMS values.
pub fn stochastic_on(
    road: &PreparedRoad,
    car: &FullCar,
) -> Result<StochasticEvaluation, RideError> {
    let r = integrals_of::<FullSeatLayout, 8, 17, 4, 2, 25>(road, &car.mechanism)?;
    Ok(paper_evaluation(&r))
}

/// The paper's car's evaluation from the band integrals of its layout: its ten SPEC §7
/// metrics and fifteen outputs' RMS values.
pub(crate) fn paper_evaluation(r: &Integral<25>) -> StochasticEvaluation {
    let model = ModelStochastic::from_integral::<FullSeatLayout, 8, 17, 4, 2, 25>(r);
    let (metrics, rms) = model.paper().expect("a full-seat model");
    StochasticEvaluation {
        metrics,
        rms,
        relative_error: r.relative_error,
        frequencies: r.evaluations,
    }
}

/// The band integrals of a layout's integrands for a mechanism of its family on a prepared
/// road: its frequency response, the panels on its peaks (estimated, or the exact undamped
/// modes where the response is not condensed), the adaptive quadrature.
pub(crate) fn integrals_of<
    Lay: Layout<N, O, W, P, K>,
    const N: usize,
    const O: usize,
    const W: usize,
    const P: usize,
    const K: usize,
>(
    road: &PreparedRoad,
    mech: &Mechanism,
) -> Result<Integral<K>, RideError> {
    integrals_with::<Lay, N, O, W, P, K, ()>(road, mech, |_| ()).map(|(r, ())| r)
}

/// [`integrals_of`], and `also` of its frequency response (what else needs its matrices).
#[inline(always)]
pub(crate) fn integrals_with<
    Lay: Layout<N, O, W, P, K>,
    const N: usize,
    const O: usize,
    const W: usize,
    const P: usize,
    const K: usize,
    R,
>(
    road: &PreparedRoad,
    mech: &Mechanism,
    also: impl FnOnce(&FrequencyResponse<N, O, W>) -> R,
) -> Result<(Integral<K>, R), RideError> {
    let frf = FrequencyResponse::<N, O, W>::new(mech, &layout_outputs::<Lay, N, O, W, P, K>())?;
    let policy = policy_of::<Lay, N, O, W, P, K>(mech);
    let peaks = match frf.peaks().filter(|_| !policy.exact_peaks) {
        Some(peaks) => peaks,
        None => resonances::<N>(mech)?,
    };
    let r = road.integrate_layout::<Lay, N, O, W, P, K>(&frf, &peaks, policy);
    // (A variance may be a rounding below zero where it cancels; see `ModelStochastic`.)
    let largest = r.value.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if !r.value.iter().all(|v| v.is_finite() && *v >= -1e-12 * largest) {
        return Err(RideError::InvalidModel(
            "the response spectrum is not finite on the road's band".into(),
        ));
    }
    Ok((r, also(&frf)))
}

/// The layout's policy for a mechanism: [`Layout::EXTENDED`] where it has inerters or
/// anti-roll bars, [`Layout::PLAIN`] elsewhere.
pub(crate) fn policy_of<
    Lay: Layout<N, O, W, P, K>,
    const N: usize,
    const O: usize,
    const W: usize,
    const P: usize,
    const K: usize,
>(
    mech: &Mechanism,
) -> Policy {
    if mech.has_diagonal_mass() && mech.bars.iter().all(|b| b.roll_stiffness == 0.0) {
        Lay::PLAIN
    } else {
        Lay::EXTENDED
    }
}

/// A layout's outputs as the frequency response's.
pub(crate) fn layout_outputs<
    Lay: Layout<N, O, W, P, K>,
    const N: usize,
    const O: usize,
    const W: usize,
    const P: usize,
    const K: usize,
>() -> [Output; O] {
    let f = Lay::FAMILY;
    let (first, wheels, seat) = (f.first_wheel(), f.wheels(), f.seat().unwrap_or(0));
    Lay::OUTPUTS.map(|s| s.output(first, wheels, seat))
}

/// Runs `$f` with a family's spectral layout and sizes.
macro_rules! by_layout {
    ($family:expr, $f:ident($($arg:expr),*)) => {
        match $family {
            Family::Quarter => $f::<QuarterLayout, 2, 4, 1, 1, 6>($($arg),*),
            Family::Half => $f::<HalfLayout, 4, 8, 2, 1, 12>($($arg),*),
            Family::Full => $f::<FullLayout, 7, 15, 4, 2, 22>($($arg),*),
            Family::FullSeat => $f::<FullSeatLayout, 8, 17, 4, 2, 25>($($arg),*),
        }
    };
}
pub(crate) use by_layout;

impl Model {
    /// The stochastic metrics of the model's family on a random road (SPEC §7, §8) and its
    /// outputs' RMS values, with the road-holding, rattle-space and energy metrics `P_LO`,
    /// `N_SD`, `P_D` ([`crate::spectral::holding`]; the static tyre loads solved once).
    ///
    /// ```
    /// use ride::model::{Family, Model, RmsMetric};
    /// use ride::spectral::{RandomRoad, RoadClass};
    /// let e = Model::new(Family::Half).stochastic(&RandomRoad::class(RoadClass::C, 20.0))?;
    /// assert!(e.metric(RmsMetric::WeightedBody).unwrap() > 0.1);
    /// assert_eq!(e.metric(RmsMetric::WeightedRoll), None);
    /// # Ok::<(), ride::RideError>(())
    /// ```
    pub fn stochastic(&self, road: &RandomRoad) -> Result<ModelStochastic, RideError> {
        self.stochastic_on(&PreparedRoad::for_model(self, road)?)
    }

    /// [`Model::stochastic`] on a prepared road (its geometry taken from this model).
    pub fn stochastic_on(&self, road: &PreparedRoad) -> Result<ModelStochastic, RideError> {
        self.validate()?;
        let road = road.at_geometry(self.wheelbase(), self.track_width().unwrap_or(0.0));
        fn run<
            Lay: Layout<N, O, W, P, K>,
            const N: usize,
            const O: usize,
            const W: usize,
            const P: usize,
            const K: usize,
        >(
            road: &PreparedRoad,
            mech: &Mechanism,
            rattle: f64,
        ) -> Result<ModelStochastic, RideError> {
            let (r, k) =
                integrals_with::<Lay, N, O, W, P, K, _>(road, mech, |frf| frf.stiffness())?;
            let loads = static_tyre_loads::<N>(mech, Lay::FAMILY, Some(&k))?;
            Ok(ModelStochastic::from_integral::<Lay, N, O, W, P, K>(&r)
                .with_holding(&loads, rattle, mech))
        }
        let rattle = self.value(Parameter::RattleSpace).expect("every family has it");
        by_layout!(self.family(), run(&road, &self.mechanism(), rattle))
    }
}
