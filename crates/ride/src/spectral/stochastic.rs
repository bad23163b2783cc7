//! The stochastic ride metrics of SPEC §7: stationary RMS values of the full car's outputs
//! on a random road, the integrals of their response spectra over the road's band.
//!
//! For output y with frequency response `H_w(jω)` to wheel input w (FR, FL, RR, RL), the
//! right track feeds wheels FR and RR, the left FL and RL, and a rear wheel sees its front
//! wheel's track `τ = (a+b)/v` later. With each track's one-sided PSD `G_t(f)` and their
//! coherence γ, the output's one-sided PSD is
//!
//! `G_y(f) = G_t(f) · (|h_R|² + |h_L|² + 2γ Re(h_R h̄_L))`,
//! `h_R = H_FR + e^{−jωτ} H_RR`, `h_L = H_FL + e^{−jωτ} H_RL`,
//!
//! exact for the linear model: the delay and the coherence enter as they are, with no
//! rational approximation. Weighted metrics multiply `G_y` by `|W(f)|²` (ISO 2631-1). The
//! variance `∫ G_y df` over `[v n_min, v n_max]` is integrated in `ln f` by adaptive
//! Gauss–Kronrod ([`super::quadrature`]), from panels with an edge near every peak of the
//! response ([`FrequencyResponse::peaks`]) and none spanning more than eight periods `1/τ`
//! of the delay's cross term — a 7- or 11-point rule where every pole is far from a panel,
//! the 15-point one elsewhere — until the difference of each panel's Kronrod and Gauss rules
//! is 1.5 % of every variance ([`VARIANCE_TOLERANCE`]). The Kronrod estimate returned is far
//! better: within 1.1·10⁻⁴ of a converged integral for every RMS value over 1000 random
//! designs and roads, within 10⁻⁴ of a brute-force integral of the definition (tests). The
//! response is evaluated at four frequencies at once, in the lanes of a vector register.

use num_complex::Complex64;

use crate::error::RideError;
use crate::models::FullCar;
use crate::outputs::{Output, RideOutput, RIDE_OUTPUTS};
use crate::road::spectrum::{Coherence, RandomRoad, N0};
pub use crate::spectral::band::{band_integral, resonances, MAX_PERIODS_PER_PANEL};
use crate::spectral::band::{band_integral_ln, in_ln_f, pole_in_ln_f};
use crate::spectral::coherence::{isotropic_table, IsotropicTable};
use crate::spectral::frf::FrequencyResponse;
use crate::spectral::lanes::Lanes;
use crate::spectral::metrics::{integrands, K};
pub use crate::spectral::metrics::{
    iso_weighting, StochasticMetric, StochasticMetrics, AV_FACTORS, STOCHASTIC_CODES,
    STOCHASTIC_UNITS,
};
use crate::spectral::quadrature::Integral;
use crate::vehicle::{Design, Vehicle};
use crate::weighting::{PowerForm, Weighting};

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

/// A random road prepared for one vehicle: the band, the delay, the track width.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedRoad {
    road: RandomRoad,
    delay: f64,
    track: f64,
    /// The band in Hz, and `G_t(f) = scale·f^(−w)` inside it: `scale = G_d(n0)·(v·n0)^w / v`.
    band_hz: (f64, f64),
    psd_scale: f64,
    /// `x = 2π·n·d = f·(2π·d/v)` of the coherence.
    coherence_x: f64,
    /// The isotropic coherence's table, for a road of that coherence.
    isotropic: Option<&'static IsotropicTable>,
    /// The ISO 2631 weightings' powers: Wk (seat), We (pitch, roll).
    wk: PowerForm,
    we: PowerForm,
    /// The weightings' poles in `ln f` ([`pole_in_ln_f`]), for the quadrature's choice of rule:
    /// at most four sections each, so eight at most.
    weighting_poles: ([(f64, f64); 8], usize),
}

impl PreparedRoad {
    /// Checks the road and takes the vehicle's wheelbase and track width.
    pub fn new(vehicle: &Vehicle, road: &RandomRoad) -> Result<Self, RideError> {
        road.validate()?;
        vehicle.validate()?;
        let (v, w) = (road.speed, road.spectrum.waviness);
        let (wk, we) = (Weighting::Wk.power_form(), Weighting::We.power_form());
        let mut weighting_poles = ([(0.0, 0.0); 8], 0);
        for (slot, pole) in weighting_poles.0.iter_mut().zip(wk.poles().chain(we.poles())) {
            *slot = pole_in_ln_f(pole);
            weighting_poles.1 += 1;
        }
        Ok(Self {
            road: *road,
            delay: vehicle.wheelbase() / v,
            track: vehicle.track_width,
            band_hz: road.frequency_band(),
            psd_scale: road.spectrum.gd0 * (v * N0).powf(w) / v,
            coherence_x: 2.0 * std::f64::consts::PI * vehicle.track_width / v,
            isotropic: (road.spectrum.coherence == Coherence::Isotropic).then(isotropic_table),
            wk,
            we,
            weighting_poles,
        })
    }

    /// The band in Hz, `[v·n_min, v·n_max]`.
    pub fn band(&self) -> (f64, f64) {
        self.band_hz
    }

    /// [`RandomRoad::temporal_psd`] with no division but one (test: the same to rounding).
    #[inline(always)]
    pub fn temporal_psd(&self, f: f64) -> f64 {
        self.temporal_psd_lanes(&[f])[0]
    }

    /// The tracks' coherence at `f` (Hz): [`Coherence::at`] of `n = f/v` (the isotropic
    /// one from its table, test: the same within 4·10⁻¹⁵).
    #[inline(always)]
    pub fn coherence(&self, f: f64) -> f64 {
        self.coherence_lanes(&[f])[0]
    }

    /// [`PreparedRoad::coherence`] at `L` frequencies at once (the same bits).
    #[inline(always)]
    fn coherence_lanes<const L: usize>(&self, f: &[f64; L]) -> [f64; L] {
        let x = f.map(|f| f * self.coherence_x);
        match self.isotropic {
            Some(table) => table.at_lanes(&x),
            None => x.map(|x| self.road.spectrum.coherence.at_argument(x)),
        }
    }

    /// [`PreparedRoad::temporal_psd`] at `L` frequencies at once (the same bits).
    #[inline(always)]
    fn temporal_psd_lanes<const L: usize>(&self, f: &[f64; L]) -> [f64; L] {
        let (w, (lo, hi)) = (self.road.spectrum.waviness, self.band_hz);
        let mut g = if w == 2.0 {
            f.map(|f| self.psd_scale / (f * f))
        } else {
            f.map(|f| self.psd_scale * f.powf(-w))
        };
        for (g, f) in g.iter_mut().zip(f) {
            if *f < lo || *f > hi {
                *g = 0.0;
            }
        }
        g
    }

    /// The complex amplitudes at the four wheels of a unit harmonic on the right track
    /// (FR now, RR τ later) and on the left track (FL, RL), at angular frequency ω.
    pub fn track_inputs(&self, omega: f64) -> [[Complex64; 4]; 2] {
        let (zero, one) = (Complex64::new(0.0, 0.0), Complex64::new(1.0, 0.0));
        let delay = Complex64::from_polar(1.0, -omega * self.delay);
        [[one, zero, delay, zero], [zero, one, zero, delay]]
    }

    /// The output PSDs at frequency `f` (Hz), unweighted, from the responses to the two
    /// tracks ([`PreparedRoad::track_inputs`]).
    pub fn output_psd(&self, h: &[[Complex64; 2]; RIDE_OUTPUTS], f: f64) -> [f64; RIDE_OUTPUTS] {
        let gt = self.road.temporal_psd(f);
        let gamma = self.road.spectrum.coherence.at(f / self.road.speed, self.track);
        let mut out = [0.0; RIDE_OUTPUTS];
        for (o, [hr, hl]) in out.iter_mut().zip(h) {
            *o = gt * (hr.norm_sqr() + hl.norm_sqr() + 2.0 * gamma * (hr * hl.conj()).re);
        }
        out
    }

    /// The output PSDs of a car's response at frequency `f` (Hz).
    #[inline(always)]
    pub fn response_psd(&self, frf: &FullCarResponse, f: f64) -> [f64; RIDE_OUTPUTS] {
        let omega = 2.0 * std::f64::consts::PI * f;
        self.output_psd(&frf.combined(omega, &self.track_inputs(omega)), f)
    }

    /// The band integral of the [`K`] integrands for a car's response with panels on its
    /// `peaks`, the quadrature's own arithmetic compiled for AVX2 and FMA too where the CPU
    /// has them (dispatched once per design; the same bits either way).
    pub(crate) fn integrate(&self, frf: &FullCarResponse, peaks: &[(f64, f64)]) -> Integral<K> {
        #[cfg(target_arch = "x86_64")]
        if crate::spectral::lanes::has_avx2_fma() {
            // SAFETY: the CPU supports AVX2 and FMA, checked just above.
            return unsafe { self.integrate_avx2(frf, peaks) };
        }
        self.integrate_portable(frf, peaks)
    }

    /// [`PreparedRoad::integrate`] compiled for the baseline instruction set.
    pub(crate) fn integrate_portable(
        &self,
        frf: &FullCarResponse,
        peaks: &[(f64, f64)],
    ) -> Integral<K> {
        self.integrate_with(peaks, |u, out| {
            in_ln_f(u, out, |f, y| self.integrands_lanes_inline(frf, f, y))
        })
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn integrate_avx2(&self, frf: &FullCarResponse, peaks: &[(f64, f64)]) -> Integral<K> {
        // SAFETY (of the call): this function runs only where AVX2 and FMA are.
        self.integrate_with(peaks, |u, out| unsafe { self.integrands_ln_avx2(frf, u, out) })
    }

    /// The quadrature over the band in `ln f` with `integrand` for `f·G(f)` at `f = e^u`.
    #[inline(always)]
    fn integrate_with(
        &self,
        peaks: &[(f64, f64)],
        integrand: impl FnMut(&[f64], &mut [[f64; K]]),
    ) -> Integral<K> {
        let (poles, count) = &self.weighting_poles;
        let (band, period) = (self.band_hz, 1.0 / self.delay);
        band_integral_ln(band, peaks, &poles[..*count], period, VARIANCE_TOLERANCE, integrand)
    }

    /// The integrands in `ln f` at the abscissae `u`, into `out`, compiled for AVX2 and FMA:
    /// the frequencies `e^u`, the kernel four at a time, the factor `f` of `d f = f d(ln f)`.
    /// (Its own function so that this loop, too, is vector code: as a closure of the
    /// quadrature it was compiled for the baseline.)
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn integrands_ln_avx2(&self, frf: &FullCarResponse, u: &[f64], out: &mut [[f64; K]]) {
        // SAFETY (of the kernel's call): this function runs only where AVX2 and FMA are.
        in_ln_f(u, out, |f, y| unsafe { self.integrands_lanes_avx2(frf, f, y) })
    }

    /// The [`K`] integrands of the stochastic metrics (output PSDs, weighted and not) at four
    /// frequencies at once, into `out`: [`PreparedRoad::response_psd`] and the ISO 2631
    /// weightings in one piece of vector code, the entry that the AVX2 loop of
    /// `integrands_ln_avx2` calls (the same body inlined into the quadrature's own loop once cost 45 %
    /// more instructions).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn integrands_lanes_avx2<const L: usize>(
        &self,
        frf: &FullCarResponse,
        f: &[f64; L],
        out: &mut [[f64; K]; L],
    ) {
        self.integrands_lanes_inline(frf, f, out)
    }

    #[inline(always)]
    fn integrands_lanes_inline<const L: usize>(
        &self,
        frf: &FullCarResponse,
        f: &[f64; L],
        out: &mut [[f64; K]; L],
    ) {
        let omega = f.map(|f| 2.0 * std::f64::consts::PI * f);
        let delay = Lanes::unit_phasor(&omega.map(|w| -w * self.delay));
        let (zero, one) = (Lanes::ZERO, Lanes::real(1.0));
        let inputs = [[one, zero, delay, zero], [zero, one, zero, delay]];
        let gamma = self.coherence_lanes(f);
        let gt = self.temporal_psd_lanes(f);
        let g = frf.coherent_psd_lanes_inline(&omega, &inputs, &gamma, &gt);
        let (wk, we) = (self.wk.lanes(f), self.we.lanes(f));
        for (l, out) in out.iter_mut().enumerate() {
            *out = integrands(|o| g[o][l], wk[l], we[l]);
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

/// [`stochastic`] on a prepared road (the vehicle it was prepared for).
pub fn stochastic_on(
    road: &PreparedRoad,
    car: &FullCar,
) -> Result<StochasticEvaluation, RideError> {
    let frf = car.frequency_response()?;
    let peaks = match frf.peaks() {
        Some(peaks) => peaks,
        None => resonances::<8>(&car.mechanism)?,
    };
    let Integral { value, relative_error, evaluations } = road.integrate(&frf, &peaks);
    if !value.iter().all(|v| v.is_finite() && *v >= 0.0) {
        return Err(RideError::InvalidModel(
            "the response spectrum is not finite on the road's band".into(),
        ));
    }
    let (metrics, per_output) = StochasticMetrics::from_variances(&value);
    Ok(StochasticEvaluation { metrics, rms: per_output, relative_error, frequencies: evaluations })
}
