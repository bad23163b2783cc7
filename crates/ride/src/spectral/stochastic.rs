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
use crate::model::{Family, Model};
use crate::models::FullCar;
use crate::outputs::{Output, RideOutput, RIDE_OUTPUTS};
use crate::road::spectrum::RandomRoad;
pub use crate::spectral::band::{band_integral, resonances, MAX_PERIODS_PER_PANEL};
use crate::spectral::band::{band_integral_ln_driving, in_ln_f_scaled};
use crate::spectral::frf::FrequencyResponse;
use crate::spectral::lanes::Lanes;
#[cfg(test)]
use crate::spectral::layouts::PaperLayout;
use crate::spectral::layouts::{
    FullLayout, FullSeatLayout, HalfLayout, Layout, Policy, QuarterLayout, Weight,
};
pub use crate::spectral::metrics::{
    iso_weighting, StochasticMetric, StochasticMetrics, AV_FACTORS, STOCHASTIC_CODES,
    STOCHASTIC_UNITS,
};
pub use crate::spectral::outcome::{ModelStochastic, WheelRms};
pub use crate::spectral::prepared::PreparedRoad;
use crate::spectral::quadrature::Integral;
use crate::vehicle::{Design, Vehicle};

/// The frequency response of the full car's fifteen ride outputs to its four wheels.
pub type FullCarResponse = FrequencyResponse<8, RIDE_OUTPUTS, 4>;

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

/// The quadrature's stopping rule: the summed `|K − G|` of every variance at most this
/// fraction of it. That bounds the Gauss estimates (0.75 % of an RMS value); the Kronrod
/// estimate returned is of far higher order, and its error is what the tests
/// measure: at most 1.1·10⁻⁴ of an RMS value over 1000 random designs and roads (the
/// `stochastic_accuracy` example; SPEC §7 asks 10⁻³), the same at 1 % (which made 39 % of
/// the designs on a class-C front split the panel above the wheel hop for the roll
/// acceleration's 1.1–1.4 %: 177 instead of 165 frequencies per design).
pub const VARIANCE_TOLERANCE: f64 = 1.5e-2;

/// `$body` for every `$k` in `0..$n` (at most 32), unrolled: each `$k` a constant.
macro_rules! unrolled {
    ($n:expr, |$k:ident| $body:block) => {
        unrolled!(@each $n, $k, $body;
            0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31)
    };
    (@each $n:expr, $k:ident, $body:block; $($i:literal)*) => {
        const { assert!($n <= 32) };
        $( if $i < $n { let $k: usize = $i; $body } )*
    };
}

impl PreparedRoad {
    /// The band integral of a layout's integrands for a car's response with panels on its
    /// `peaks`, the quadrature's own arithmetic compiled for AVX2 and FMA too where the CPU
    /// has them (dispatched once per design; the same bits either way).
    pub(crate) fn integrate_layout<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        &self,
        frf: &FrequencyResponse<N, O, W>,
        peaks: &[(f64, f64)],
        policy: Policy,
    ) -> Integral<K> {
        #[cfg(target_arch = "x86_64")]
        if crate::spectral::lanes::has_avx2_fma() {
            // SAFETY: the CPU supports AVX2 and FMA, checked just above.
            return unsafe { self.integrate_avx2::<Lay, N, O, W, P, K>(frf, peaks, policy) };
        }
        self.integrate_portable_layout::<Lay, N, O, W, P, K>(frf, peaks, policy)
    }

    /// [`PreparedRoad::integrate_layout`] compiled for the baseline instruction set.
    pub(crate) fn integrate_portable_layout<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        &self,
        frf: &FrequencyResponse<N, O, W>,
        peaks: &[(f64, f64)],
        policy: Policy,
    ) -> Integral<K> {
        let kernel = |u: &[f64], out: &mut [[f64; K]]| {
            in_ln_f_scaled(u, out, |f, y| {
                self.integrands_lanes_inline::<Lay, N, O, W, P, K, 4>(frf, f, y)
            })
        };
        // (The plain policy a constant where it is the one: its loops unroll.)
        if policy == Lay::PLAIN {
            self.integrate_with(peaks, Lay::PLAIN, kernel)
        } else {
            self.integrate_with(peaks, policy, kernel)
        }
    }

    /// The paper's car's eighteen integrands ([`PaperLayout`]) for its fifteen-output
    /// response, as [`PreparedRoad::integrate_layout`].
    #[cfg(test)]
    pub(crate) fn integrate(&self, frf: &FullCarResponse, peaks: &[(f64, f64)]) -> Integral<18> {
        self.integrate_layout::<PaperLayout, 8, 15, 4, 2, 18>(frf, peaks, PaperLayout::PLAIN)
    }

    /// [`PreparedRoad::integrate`] compiled for the baseline instruction set.
    #[cfg(test)]
    pub(crate) fn integrate_portable(
        &self,
        frf: &FullCarResponse,
        peaks: &[(f64, f64)],
    ) -> Integral<18> {
        self.integrate_portable_layout::<PaperLayout, 8, 15, 4, 2, 18>(
            frf,
            peaks,
            PaperLayout::PLAIN,
        )
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn integrate_avx2<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        &self,
        frf: &FrequencyResponse<N, O, W>,
        peaks: &[(f64, f64)],
        policy: Policy,
    ) -> Integral<K> {
        // SAFETY (of the call): this function runs only where AVX2 and FMA are.
        let kernel = |u: &[f64], out: &mut [[f64; K]]| unsafe {
            self.integrands_ln_avx2::<Lay, N, O, W, P, K>(frf, u, out)
        };
        // (The plain policy a constant where it is the one: its loops unroll.)
        if policy == Lay::PLAIN {
            self.integrate_with(peaks, Lay::PLAIN, kernel)
        } else {
            self.integrate_with(peaks, policy, kernel)
        }
    }

    /// The quadrature over the band in `ln f` with `integrand` for `f·G(f)` at `f = e^u`,
    /// its first `policy.driving` components driving the refinement to its tolerance.
    #[inline(always)]
    fn integrate_with<const K: usize>(
        &self,
        peaks: &[(f64, f64)],
        Policy { driving, tolerance: tol, .. }: Policy,
        integrand: impl FnMut(&[f64], &mut [[f64; K]]),
    ) -> Integral<K> {
        let (poles, count) = &self.weighting_poles;
        let (band, period) = (self.band_hz, 1.0 / self.delay);
        band_integral_ln_driving(band, peaks, &poles[..*count], period, tol, driving, integrand)
    }

    /// The integrands in `ln f` at the abscissae `u`, into `out`, compiled for AVX2 and FMA:
    /// the frequencies `e^u`, the kernel four at a time, the factor `f` of `d f = f d(ln f)`.
    /// (Its own function so that this loop, too, is vector code: as a closure of the
    /// quadrature it was compiled for the baseline.)
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn integrands_ln_avx2<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        &self,
        frf: &FrequencyResponse<N, O, W>,
        u: &[f64],
        out: &mut [[f64; K]],
    ) {
        // SAFETY (of the kernel's call): this function runs only where AVX2 and FMA are.
        in_ln_f_scaled(u, out, |f, y| unsafe {
            self.integrands_lanes_avx2::<Lay, N, O, W, P, K>(frf, f, y)
        })
    }

    /// The integrands of a layout (output PSDs, weighted and not, and rates) at four
    /// frequencies at once, into `out`: the response's PSDs and the ISO 2631 weightings in
    /// one piece of vector code, the entry that the AVX2 loop of `integrands_ln_avx2` calls
    /// (the same body inlined into the quadrature's own loop once cost 45 % more
    /// instructions).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn integrands_lanes_avx2<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
    >(
        &self,
        frf: &FrequencyResponse<N, O, W>,
        f: &[f64; 4],
        out: &mut [[f64; K]; 4],
    ) {
        self.integrands_lanes_inline::<Lay, N, O, W, P, K, 4>(frf, f, out)
    }

    #[inline(always)]
    fn integrands_lanes_inline<
        Lay: Layout<N, O, W, P, K>,
        const N: usize,
        const O: usize,
        const W: usize,
        const P: usize,
        const K: usize,
        const L: usize,
    >(
        &self,
        frf: &FrequencyResponse<N, O, W>,
        f: &[f64; L],
        out: &mut [[f64; K]; L],
    ) {
        let omega = f.map(|f| 2.0 * std::f64::consts::PI * f);
        let delay = Lanes::unit_phasor(&omega.map(|w| -w * self.delay));
        let inputs = Lay::inputs(delay);
        let gamma = if P == 2 { self.coherence_lanes(f) } else { [0.0; L] };
        let gt = self.temporal_psd_lanes(f);
        let g = frf.track_psd_lanes_inline(&omega, &inputs, &gamma, &gt);
        let (wk, we) = (self.wk.lanes(f), self.we.lanes(f));
        let w2 = omega.map(|w| w * w);
        // Lane by lane, integrand by integrand (unrolled: each one's table entry a constant),
        // then each lane's row times f, of `df = f d(ln f)` (contiguous: vector code).
        for (l, out) in out.iter_mut().enumerate() {
            let mut y = [0.0; K];
            unrolled!(K, |k| {
                let it = Lay::INTEGRANDS[k];
                let g = g[it.output][l];
                let weighted = match it.weight {
                    Weight::Plain => g,
                    Weight::Wk => g * wk[l],
                    Weight::We => g * we[l],
                };
                y[k] = if it.rate { weighted * w2[l] } else { weighted };
            });
            for (o, y) in out.iter_mut().zip(y) {
                *o = y * f[l];
            }
        }
    }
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
    stochastic_on(&prepared, &FullCar::new(vehicle, design)?)
}

/// [`stochastic`] on a prepared road (the vehicle it was prepared for): the `full-seat`
/// model's evaluation ([`Model::stochastic_on`]), its ten SPEC §7 metrics and fifteen
/// outputs' RMS values.
pub fn stochastic_on(
    road: &PreparedRoad,
    car: &FullCar,
) -> Result<StochasticEvaluation, RideError> {
    let r = integrals_of::<FullSeatLayout, 8, 17, 4, 2, 25>(road, &car.mechanism)?;
    let model = ModelStochastic::from_variances::<FullSeatLayout, 8, 17, 4, 2, 25>(
        &r.value,
        r.relative_error,
        r.evaluations,
    );
    let (metrics, rms) = model.paper().expect("a full-seat model");
    Ok(StochasticEvaluation {
        metrics,
        rms,
        relative_error: r.relative_error,
        frequencies: r.evaluations,
    })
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
    Ok(r)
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
    /// outputs' RMS values.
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
        ) -> Result<ModelStochastic, RideError> {
            let r = integrals_of::<Lay, N, O, W, P, K>(road, mech)?;
            Ok(ModelStochastic::from_variances::<Lay, N, O, W, P, K>(
                &r.value,
                r.relative_error,
                r.evaluations,
            ))
        }
        by_layout!(self.family(), run(&road, &self.mechanism()))
    }
}
