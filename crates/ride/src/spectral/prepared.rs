//! A random road prepared for the band integral of one vehicle's geometry: the band in Hz,
//! `G_t(f) = G_d(n0)·(v n0)^w/v · f^(−w)` with no division per frequency, the wheelbase
//! delay `τ = (a+b)/v`, the coherence's argument `x = 2π n d = f·(2π d/v)` and its table, and
//! the ISO 2631 weightings' powers and poles.

use std::sync::OnceLock;

use num_complex::Complex64;

use crate::error::RideError;
use crate::model::Model;
use crate::outputs::RIDE_OUTPUTS;
use crate::road::spectrum::{Coherence, RandomRoad, N0};
use crate::spectral::band::pole_in_ln_f;
use crate::spectral::coherence::{isotropic_table, IsotropicTable};
use crate::spectral::frf::FullCarResponse;
use crate::vehicle::Vehicle;
use crate::weighting::{PowerForm, Weighting};

/// The ISO 2631 weightings' powers (Wk, We) and their poles in `ln f` (at most eight, and
/// how many).
type Weightings = (PowerForm, PowerForm, ([(f64, f64); 8], usize));

/// The ISO 2631 weightings' powers (Wk, We) and their poles in `ln f`, formed once per
/// process (they depend on nothing).
fn weightings() -> &'static Weightings {
    static WEIGHTINGS: OnceLock<Weightings> = OnceLock::new();
    WEIGHTINGS.get_or_init(|| {
        let (wk, we) = (Weighting::Wk.power_form(), Weighting::We.power_form());
        let mut poles = ([(0.0, 0.0); 8], 0);
        for (slot, pole) in poles.0.iter_mut().zip(wk.poles().chain(we.poles())) {
            *slot = pole_in_ln_f(pole);
            poles.1 += 1;
        }
        (wk, we, poles)
    })
}

/// A random road prepared for one vehicle: the band, the delay, the track width.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedRoad {
    pub(super) road: RandomRoad,
    pub(super) delay: f64,
    track: f64,
    /// The band in Hz, and `G_t(f) = scale·f^(−w)` inside it: `scale = G_d(n0)·(v·n0)^w / v`.
    pub(super) band_hz: (f64, f64),
    psd_scale: f64,
    /// `x = 2π·n·d = f·(2π·d/v)` of the coherence.
    coherence_x: f64,
    /// The isotropic coherence's table, for a road of that coherence.
    isotropic: Option<&'static IsotropicTable>,
    /// The ISO 2631 weightings' powers: Wk (seat, body), We (pitch, roll).
    pub(super) wk: PowerForm,
    pub(super) we: PowerForm,
    /// The weightings' poles in `ln f` ([`pole_in_ln_f`]), for the quadrature's choice of rule:
    /// at most four sections each, so eight at most.
    pub(super) weighting_poles: ([(f64, f64); 8], usize),
}

impl PreparedRoad {
    /// Checks the road and takes the vehicle's wheelbase and track width.
    pub fn new(vehicle: &Vehicle, road: &RandomRoad) -> Result<Self, RideError> {
        road.validate()?;
        vehicle.validate()?;
        Ok(Self::with_geometry(road, vehicle.wheelbase(), vehicle.track_width))
    }

    /// Checks the road and takes the model's wheelbase (0 for the quarter car: no delay)
    /// and track width (none for a model of one track).
    pub fn for_model(model: &Model, road: &RandomRoad) -> Result<Self, RideError> {
        road.validate()?;
        model.validate()?;
        Ok(Self::with_geometry(road, model.wheelbase(), model.track_width().unwrap_or(0.0)))
    }

    /// The road prepared for a wheelbase and a track width (m), the road already checked.
    fn with_geometry(road: &RandomRoad, wheelbase: f64, track: f64) -> Self {
        let (v, w) = (road.speed, road.spectrum.waviness);
        let &(wk, we, weighting_poles) = weightings();
        Self {
            road: *road,
            delay: wheelbase / v,
            track,
            band_hz: road.frequency_band(),
            psd_scale: road.spectrum.gd0 * (v * N0).powf(w) / v,
            coherence_x: 2.0 * std::f64::consts::PI * track / v,
            isotropic: (road.spectrum.coherence == Coherence::Isotropic).then(isotropic_table),
            wk,
            we,
            weighting_poles,
        }
    }

    /// The same road for another geometry (a model whose wheelbase or track is a design
    /// variable): the delay and the coherence's argument of that wheelbase and track, the
    /// rest as prepared.
    pub(crate) fn at_geometry(&self, wheelbase: f64, track: f64) -> Self {
        let v = self.road.speed;
        Self {
            delay: wheelbase / v,
            track,
            coherence_x: 2.0 * std::f64::consts::PI * track / v,
            ..*self
        }
    }

    /// The road.
    pub fn road(&self) -> &RandomRoad {
        &self.road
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
    pub(super) fn coherence_lanes<const L: usize>(&self, f: &[f64; L]) -> [f64; L] {
        let x = f.map(|f| f * self.coherence_x);
        match self.isotropic {
            Some(table) => table.at_lanes(&x),
            None => x.map(|x| self.road.spectrum.coherence.at_argument(x)),
        }
    }

    /// [`PreparedRoad::temporal_psd`] at `L` frequencies at once (the same bits).
    #[inline(always)]
    pub(super) fn temporal_psd_lanes<const L: usize>(&self, f: &[f64; L]) -> [f64; L] {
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

    /// The rear wheels' phasor `e^{−jωτ}` at angular frequency ω.
    pub(crate) fn delay_phasor(&self, omega: f64) -> Complex64 {
        Complex64::from_polar(1.0, -omega * self.delay)
    }

    /// The output PSDs at frequency `f` (Hz), unweighted, from the responses to the two
    /// tracks ([`PreparedRoad::track_inputs`]).
    pub fn output_psd(&self, h: &[[Complex64; 2]; RIDE_OUTPUTS], f: f64) -> [f64; RIDE_OUTPUTS] {
        self.psd_of(h, f)
    }

    /// The PSD at frequency `f` (Hz) of outputs of responses `h` to each of `P` tracks:
    /// `G_t |h|²` on one, `G_t (|h_R|² + |h_L|² + 2γ Re(h_R h̄_L))` on two (by the library's
    /// Bessel function: a reference).
    pub(crate) fn psd_of<const P: usize, const O: usize>(
        &self,
        h: &[[Complex64; P]; O],
        f: f64,
    ) -> [f64; O] {
        let gt = self.road.temporal_psd(f);
        let gamma = self.road.spectrum.coherence.at(f / self.road.speed, self.track);
        let mut out = [0.0; O];
        for (o, hp) in out.iter_mut().zip(h) {
            *o = gt
                * match hp.as_slice() {
                    [h] => h.norm_sqr(),
                    [hr, hl] => hr.norm_sqr() + hl.norm_sqr() + 2.0 * gamma * (hr * hl.conj()).re,
                    _ => unreachable!("one track or two"),
                };
        }
        out
    }

    /// The output PSDs of a car's response at frequency `f` (Hz).
    #[inline(always)]
    pub fn response_psd(&self, frf: &FullCarResponse, f: f64) -> [f64; RIDE_OUTPUTS] {
        let omega = 2.0 * std::f64::consts::PI * f;
        self.output_psd(&frf.combined(omega, &self.track_inputs(omega)), f)
    }
}
