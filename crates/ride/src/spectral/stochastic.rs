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
//! Gauss–Kronrod ([`super::quadrature`]), from panels with an edge at every mode's undamped
//! frequency and none spanning more than eight periods `1/τ` of the delay's cross term,
//! until the embedded Gauss rule's error bound is 0.2 % of every variance
//! ([`VARIANCE_TOLERANCE`]: 0.1 % of an RMS value even for the cruder rule). The 15-point
//! Kronrod estimate used is far better: within 10⁻⁴ of a brute-force integral of the
//! definition over random designs and roads (test). The
//! response is evaluated at four frequencies at once, in the lanes of a vector register.

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::RideError;
use crate::models::FullCar;
use crate::outputs::{Output, RideOutput, RIDE_OUTPUTS};
#[cfg(doc)]
use crate::road::spectrum::Coherence;
use crate::road::spectrum::{RandomRoad, N0};
pub use crate::spectral::band::{band_integral, resonances, MAX_PERIODS_PER_PANEL};
use crate::spectral::frf::FrequencyResponse;
use crate::spectral::lanes::Lanes;
use crate::spectral::quadrature::Integral;
use crate::vehicle::{Design, Vehicle};
use crate::weighting::Weighting;

/// The frequency response of the full car's fifteen ride outputs to its four wheels.
pub type FullCarResponse = FrequencyResponse<8, RIDE_OUTPUTS, 4>;

impl FullCar {
    /// The frequency response of this car's fifteen ride outputs ([`RideOutput::ALL`]).
    pub fn frequency_response(&self) -> Result<FullCarResponse, RideError> {
        let outputs: [Output; RIDE_OUTPUTS] = RideOutput::ALL.map(RideOutput::output);
        FrequencyResponse::new(&self.mechanism, &outputs)
    }
}

/// The codes of the ten stochastic metrics, in the order of [`StochasticMetrics::to_array`].
pub const STOCHASTIC_CODES: [&str; 10] =
    ["aw_SA", "aw_PA", "aw_RA", "av", "rms_SA", "rms_PA", "rms_RA", "rms_TF", "rms_TV", "rms_SD"];

/// The units of the ten stochastic metrics, in the same order.
pub const STOCHASTIC_UNITS: [&str; 10] =
    ["m/s²", "rad/s²", "rad/s²", "m/s²", "m/s²", "rad/s²", "rad/s²", "N", "m/s", "m"];

/// One of the ten stochastic metrics of SPEC §7, by its code.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct StochasticMetric(u8);

impl StochasticMetric {
    /// All ten, in the order of [`STOCHASTIC_CODES`].
    pub const ALL: [StochasticMetric; 10] = {
        let mut out = [StochasticMetric(0); 10];
        let mut k = 0;
        while k < 10 {
            out[k] = StochasticMetric(k as u8);
            k += 1;
        }
        out
    };

    /// Its code, e.g. `aw_SA`.
    pub fn code(self) -> &'static str {
        STOCHASTIC_CODES[self.0 as usize]
    }

    /// Its unit.
    pub fn unit(self) -> &'static str {
        STOCHASTIC_UNITS[self.0 as usize]
    }

    /// The metric of a code (exactly as written, e.g. `rms_TF`).
    pub fn from_code(code: &str) -> Option<Self> {
        STOCHASTIC_CODES.iter().position(|c| *c == code).map(|k| Self(k as u8))
    }

    /// A readable name.
    pub fn name(self) -> &'static str {
        [
            "Wk-weighted RMS seat acceleration",
            "We-weighted RMS pitch acceleration",
            "We-weighted RMS roll acceleration",
            "ISO 2631 comfort total",
            "RMS seat acceleration",
            "RMS pitch acceleration",
            "RMS roll acceleration",
            "RMS dynamic tyre force, worst wheel",
            "RMS wheel velocity, worst wheel",
            "RMS suspension deflection, worst wheel",
        ][self.0 as usize]
    }

    /// Whether it belongs to ride comfort (the accelerations and `av`).
    pub fn is_comfort(self) -> bool {
        self.0 < 7
    }
}

/// ISO 2631-1 factors of pitch (ry) and roll (rx) acceleration in the comfort total `av`.
pub const AV_FACTORS: (f64, f64) = (0.40, 0.63);

/// The ten metrics of SPEC §7 of one design on one random road.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[allow(non_snake_case, missing_docs)]
pub struct StochasticMetrics {
    /// Wk-weighted RMS seat acceleration, m/s².
    pub aw_SA: f64,
    /// We-weighted RMS pitch acceleration, rad/s².
    pub aw_PA: f64,
    /// We-weighted RMS roll acceleration, rad/s².
    pub aw_RA: f64,
    /// Comfort total `√(aw_SA² + (0.40 aw_PA)² + (0.63 aw_RA)²)`, m/s².
    pub av: f64,
    pub rms_SA: f64,
    pub rms_PA: f64,
    pub rms_RA: f64,
    /// RMS dynamic tyre force of the worst wheel, N.
    pub rms_TF: f64,
    /// RMS wheel velocity of the worst wheel, m/s.
    pub rms_TV: f64,
    /// RMS suspension deflection of the worst wheel, m.
    pub rms_SD: f64,
}

impl StochasticMetrics {
    /// The values in the order of [`STOCHASTIC_CODES`].
    pub fn to_array(&self) -> [f64; 10] {
        [
            self.aw_SA,
            self.aw_PA,
            self.aw_RA,
            self.av,
            self.rms_SA,
            self.rms_PA,
            self.rms_RA,
            self.rms_TF,
            self.rms_TV,
            self.rms_SD,
        ]
    }

    /// The value of one metric.
    pub fn get(&self, m: StochasticMetric) -> f64 {
        self.to_array()[m.0 as usize]
    }

    /// The metrics from values in the order of [`STOCHASTIC_CODES`].
    pub fn from_array(v: [f64; 10]) -> Self {
        Self {
            aw_SA: v[0],
            aw_PA: v[1],
            aw_RA: v[2],
            av: v[3],
            rms_SA: v[4],
            rms_PA: v[5],
            rms_RA: v[6],
            rms_TF: v[7],
            rms_TV: v[8],
            rms_SD: v[9],
        }
    }
}

/// The stochastic metrics with the quadrature's account.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StochasticEvaluation {
    /// The ten metrics.
    pub metrics: StochasticMetrics,
    /// Per ride output ([`RideOutput::ALL`]), the RMS value (unweighted).
    pub rms: [f64; RIDE_OUTPUTS],
    /// The quadrature's error bound on the variances, relative (an RMS value's is half).
    pub relative_error: f64,
    /// Frequencies at which the response was evaluated.
    pub frequencies: usize,
}

/// The bound on the embedded Gauss rule's error that every variance is integrated to,
/// relative: 10⁻³ (SPEC §7's 0.1 %) on an RMS value even if the Kronrod estimate used were
/// no better. It is far better — within 10⁻⁴ of a brute-force integral over random designs
/// and roads (test).
pub const VARIANCE_TOLERANCE: f64 = 2e-3;

/// Integrands: SA, aw SA, PA, aw PA, RA, aw RA, then TF1..4, TV1..4, SD1..4.
const K: usize = 18;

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
}

impl PreparedRoad {
    /// Checks the road and takes the vehicle's wheelbase and track width.
    pub fn new(vehicle: &Vehicle, road: &RandomRoad) -> Result<Self, RideError> {
        road.validate()?;
        vehicle.validate()?;
        let (v, w) = (road.speed, road.spectrum.waviness);
        Ok(Self {
            road: *road,
            delay: vehicle.wheelbase() / v,
            track: vehicle.track_width,
            band_hz: road.frequency_band(),
            psd_scale: road.spectrum.gd0 * (v * N0).powf(w) / v,
            coherence_x: 2.0 * std::f64::consts::PI * vehicle.track_width / v,
        })
    }

    /// [`RandomRoad::temporal_psd`] with no division but one (test: the same to rounding).
    #[inline(always)]
    pub fn temporal_psd(&self, f: f64) -> f64 {
        let w = self.road.spectrum.waviness;
        if f < self.band_hz.0 || f > self.band_hz.1 {
            0.0
        } else if w == 2.0 {
            self.psd_scale / (f * f)
        } else {
            self.psd_scale * f.powf(-w)
        }
    }

    /// The tracks' coherence at `f` (Hz): [`Coherence::at`] of `n = f/v`.
    #[inline(always)]
    pub fn coherence(&self, f: f64) -> f64 {
        self.road.spectrum.coherence.at_argument(f * self.coherence_x)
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

    /// The [`K`] integrands of the stochastic metrics (output PSDs, weighted and not) at `L`
    /// frequencies at once: [`PreparedRoad::response_psd`] and the ISO 2631 weightings in
    /// one piece of vector code (compiled for AVX2 where the CPU has it; the same bits
    /// either way).
    fn integrands_lanes<const L: usize>(
        &self,
        frf: &FullCarResponse,
        f: &[f64; L],
    ) -> [[f64; K]; L] {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { self.integrands_lanes_avx2(frf, f) };
        }
        self.integrands_lanes_inline(frf, f)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn integrands_lanes_avx2<const L: usize>(
        &self,
        frf: &FullCarResponse,
        f: &[f64; L],
    ) -> [[f64; K]; L] {
        self.integrands_lanes_inline(frf, f)
    }

    #[inline(always)]
    fn integrands_lanes_inline<const L: usize>(
        &self,
        frf: &FullCarResponse,
        f: &[f64; L],
    ) -> [[f64; K]; L] {
        let omega = f.map(|f| 2.0 * std::f64::consts::PI * f);
        let delay = Lanes::unit_phasor(&omega.map(|w| -w * self.delay));
        let (zero, one) = (Lanes::ZERO, Lanes::real(1.0));
        let inputs = [[one, zero, delay, zero], [zero, one, zero, delay]];
        let gamma = f.map(|f| self.coherence(f));
        let power = frf.coherent_power_lanes_inline(&omega, &inputs, &gamma);
        let gt = f.map(|f| self.temporal_psd(f));
        let (wk, we) = (f.map(|f| Weighting::Wk.power(f)), f.map(|f| Weighting::We.power(f)));
        // SA, aw SA, PA, aw PA, RA, aw RA, then the per-wheel outputs as they come.
        let mut g = [[0.0; L]; RIDE_OUTPUTS];
        for (g, p) in g.iter_mut().zip(&power) {
            for l in 0..L {
                g[l] = gt[l] * p[l];
            }
        }
        let mut out = [[0.0; K]; L];
        for l in 0..L {
            let y = &mut out[l];
            y[0] = g[0][l];
            y[1] = g[0][l] * wk[l];
            y[2] = g[1][l];
            y[3] = g[1][l] * we[l];
            y[4] = g[2][l];
            y[5] = g[2][l] * we[l];
            for o in 3..RIDE_OUTPUTS {
                y[o + 3] = g[o][l];
            }
        }
        out
    }
}

/// The ten stochastic metrics of a design on a random road (SPEC §7).
///
/// ```
/// use ride::spectral::{stochastic, RandomRoad, RoadClass};
/// use ride::{Design, Vehicle};
/// let e = stochastic(&Vehicle::default(), &Design::W, &RandomRoad::class(RoadClass::C, 20.0))?;
/// assert!(e.metrics.aw_SA > 0.1 && e.metrics.aw_SA < 2.0);
/// assert!(e.relative_error <= 2e-3);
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
    let psd = |f: &[f64], out: &mut [[f64; K]]| {
        for (f, out) in f.chunks(4).zip(out.chunks_mut(4)) {
            // Four frequencies at a time (a short last chunk repeats its final one).
            let lanes: [f64; 4] = std::array::from_fn(|l| f[l.min(f.len() - 1)]);
            let y = road.integrands_lanes(&frf, &lanes);
            out.copy_from_slice(&y[..out.len()]);
        }
    };
    let Integral { value, relative_error, evaluations } = band_integral(
        road.road.frequency_band(),
        &resonances::<8>(&car.mechanism)?,
        1.0 / road.delay,
        VARIANCE_TOLERANCE,
        psd,
    );
    if !value.iter().all(|v| v.is_finite() && *v >= 0.0) {
        return Err(RideError::InvalidModel(
            "the response spectrum is not finite on the road's band".into(),
        ));
    }
    let rms = |k: usize| value[k].sqrt();
    let worst = |from: usize| (from..from + 4).map(rms).fold(0.0, f64::max);
    let (aw_sa, aw_pa, aw_ra) = (rms(1), rms(3), rms(5));
    let (fp, fr) = AV_FACTORS;
    let metrics = StochasticMetrics {
        aw_SA: aw_sa,
        aw_PA: aw_pa,
        aw_RA: aw_ra,
        av: (aw_sa * aw_sa + (fp * aw_pa).powi(2) + (fr * aw_ra).powi(2)).sqrt(),
        rms_SA: rms(0),
        rms_PA: rms(2),
        rms_RA: rms(4),
        rms_TF: worst(6),
        rms_TV: worst(10),
        rms_SD: worst(14),
    };
    let mut per_output = [0.0; RIDE_OUTPUTS];
    per_output[0] = rms(0);
    per_output[1] = rms(2);
    per_output[2] = rms(4);
    for k in 3..RIDE_OUTPUTS {
        per_output[k] = rms(k + 3);
    }
    Ok(StochasticEvaluation { metrics, rms: per_output, relative_error, frequencies: evaluations })
}
