//! The International Roughness Index (IRI, ASTM E1926) of a measured profile, and its
//! expectation on a random road (ISO 8608).
//!
//! # The golden car
//! E1926's quarter car, every parameter per unit sprung mass ([`GOLDEN_CAR`]):
//! k1 = k_t/m_s = 653 s⁻², k2 = k_s/m_s = 63.3 s⁻², c = c_s/m_s = 6 s⁻¹, μ = m_u/m_s = 0.15,
//! driven at v = 80 km/h ([`SPEED`]) by definition. With x = (z_s, ż_s, z_u, ż_u) and the
//! road height y under the tyre,
//!
//! ```text
//! z̈_s   = −k2 (z_s − z_u) − c (ż_s − ż_u)
//! μ z̈_u =  k2 (z_s − z_u) + c (ż_s − ż_u) − k1 (z_u − y)          ẋ = A x + B y
//! ```
//!
//! and the IRI is the mean rectified suspension slope |ż_s − ż_u|/v over the profile, in
//! m/km (= mm/m).
//!
//! # A profile ([`profile_iri`], [`tracks_iri`])
//! Heights p_1 … p_n at a uniform interval dx ≤ 0.25 m ([`MAX_INTERVAL`]) are simulated at
//! that interval, never resampled, in the standard's four steps:
//! 1. the moving average of base 0.25 m ([`BASE_LENGTH`]) over k = max(1, ⌊0.25/dx + ½⌋)
//!    points, taken as the standard takes it, on the slope:
//!    Y'_i = (p_{i+k} − p_i)/(k·dx), i = 1 … n − k, the slope between points i and i + 1
//!    of the smoothed profile P_i = (p_i + … + p_{i+k−1})/k (which has k − 1 fewer points);
//! 2. the 11 m initialisation ([`LEAD_IN`]): Z = (Y'_0, 0, Y'_0, 0) with
//!    Y'_0 = (p_a − p_1)/11 m, a = ⌊11/dx + ½⌋ + 1, from the unsmoothed profile;
//! 3. the exact step of a profile linear between its points, Z ← ST·Z + PR·Y'_i, with
//!    ST = e^{A·dx/v} and PR = A⁻¹(ST − I)·B = ∫₀^{dx/v} e^{Aτ} dτ·B, both from one
//!    exponential of the augmented matrix [[A, B], [0, 0]]·dx/v ([`crate::linear::expm`]);
//! 4. IRI = 1000/(n − k) · Σ_i |Z₁ − Z₃| after each step, m/km: the rectangle rule of
//!    (1/L)∫|ż_s − ż_u|/v ds.
//!
//! The standard's state Z is x's slope along the road, d/ds (the same equations, driven by
//! the road's slope), so Z₁ − Z₃ = (ż_s − ż_u)/v, and step 2 is, in x, z_s = z_u = P_1 and
//! ż_s = ż_u = v·Y'_0: the car moving steadily along the average slope of the first 11 m.
//! Halfway counts (dx = 0.1 m: 2.5 points, so k = 3 and a base of 0.3 m) round up, as the
//! program's `INT(x + .5)`; each ratio is rounded after adding 10⁻⁹ of it, so that a grid read
//! from decimal text rounds as its nominal interval does. A grid is uniform when every
//! interval is within [`GRID_TOLERANCE`] of the mean one, dx = (s_n − s_1)/(n − 1).
//!
//! Source: E1926 (§1.3) is based on the World Bank's algorithm; its text was not at hand, so
//! these steps are those of the World Bank's program (Sayers, Gillespie & Paterson,
//! *Guidelines for Conducting and Calibrating Road Roughness Measurements*, WTP 46, 1986;
//! Sayers, *On the Calculation of IRI from Longitudinal Road Profile*, TRR 1501, 1995), read
//! in public transcriptions of it: the slope over `K − 1 = k` intervals, the 11 m initial
//! slope from the raw profile, ST and PR from A. `tests/iri.rs` checks ST and PR against
//! WTP 46's table of them (p. 36) at dx = 0.25, 0.2, 0.1 and 0.05 m.
//!
//! # A random road ([`spectrum_iri`])
//! On a Gaussian road of one-sided height PSD G_d(n) ([`RoadSpectrum::gd`], m³, zero outside
//! its band) the suspension slope Z₁ − Z₃ is Gaussian with zero mean, so its mean magnitude is
//! √(2/π)·σ and the expected IRI is `1000·√(2/π)·σ` m/km, with
//!
//! ```text
//! σ² = ∫_{n_min}^{n_max} |H(2π v n)|² · (2πn)² G_d(n) · sinc²(n b) dn,   sinc x = sin(πx)/(πx)
//! ```
//!
//! where (2πn)²G_d is the PSD of the road's slope, sinc²(n b) the response of the moving
//! average of base b = 0.25 m (the difference quotient over b of step 1 has exactly this gain),
//! and H(ω) the response of (ż_s − ż_u)/v to the road's slope at ω = 2π v n, which equals that
//! of the deflection z_s − z_u to the height: from ẋ = A x + B y at y = e^{jωt}, with s = jω,
//! `H = −k1 s² / (μ s⁴ + c(1+μ) s³ + (k1 + k2(1+μ)) s² + k1 c s + k1 k2)`
//! ([`GoldenCar::slope_gain_squared`]). The integral is the crate's adaptive Gauss–Kronrod
//! quadrature in ln n, from panels split at the car's two modes and the sinc's zeros, to a
//! relative error bound of 10⁻¹¹ (an error above [`SPECTRUM_TOLERANCE`] is refused). It is the
//! stationary expectation: the initial transient (time constant ≈ 0.39 s, 9 m) is left out.

use std::f64::consts::PI;

use crate::error::{shown, RideError};
use crate::linear::{expm, mul, Mat};
use crate::road::spectrum::RoadSpectrum;
use crate::road::{AnyRoad, RoadProfile};
use crate::spectral::quadrature::integrate_each;

/// E1926's golden quarter car, every parameter per unit sprung mass m_s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoldenCar {
    /// Tyre stiffness k1 = k_t/m_s, s⁻².
    pub k1: f64,
    /// Suspension stiffness k2 = k_s/m_s, s⁻².
    pub k2: f64,
    /// Suspension damping c = c_s/m_s, s⁻¹.
    pub c: f64,
    /// Unsprung over sprung mass μ = m_u/m_s.
    pub mu: f64,
}

/// The golden car's parameters (E1926).
pub const GOLDEN_CAR: GoldenCar = GoldenCar { k1: 653.0, k2: 63.3, c: 6.0, mu: 0.15 };

/// The simulation speed v = 80 km/h, m/s.
pub const SPEED: f64 = 80.0 / 3.6;

/// Base length b of the moving average, m.
pub const BASE_LENGTH: f64 = 0.25;

/// Largest profile interval simulated, m.
pub const MAX_INTERVAL: f64 = 0.25;

/// Length of profile whose average slope starts the car, m.
pub const LEAD_IN: f64 = 11.0;

/// How far, relative to the mean interval, any interval of a uniform grid may be from it
/// (and the interval over [`MAX_INTERVAL`]).
pub const GRID_TOLERANCE: f64 = 1e-6;

/// Largest relative error bound accepted of the spectral integral.
pub const SPECTRUM_TOLERANCE: f64 = 1e-9;

impl GoldenCar {
    /// The state matrix A (column-major) and input vector B of ẋ = A x + B y,
    /// x = (z_s, ż_s, z_u, ż_u), y the road height.
    pub fn state_space(&self) -> (Mat<4, 4>, [f64; 4]) {
        let GoldenCar { k1, k2, c, mu } = *self;
        // Columns: the derivatives of ẋ by z_s, ż_s, z_u, ż_u.
        let a = [
            [0.0, -k2, 0.0, k2 / mu],
            [1.0, -c, 0.0, c / mu],
            [0.0, k2, 0.0, -(k1 + k2) / mu],
            [0.0, c, 1.0, -c / mu],
        ];
        (a, [0.0, 0.0, 0.0, k1 / mu])
    }

    /// The standard's ST = e^{A·dt} and PR = ∫₀^dt e^{Aτ} dτ·B for a step of `dt` s, from
    /// the exponential of [[A, B], [0, 0]]·dt.
    pub fn transition(&self, dt: f64) -> (Mat<4, 4>, [f64; 4]) {
        let (a, b) = self.state_space();
        let mut augmented: Mat<5, 5> = [[0.0; 5]; 5];
        for j in 0..4 {
            for i in 0..4 {
                augmented[j][i] = a[j][i] * dt;
            }
            augmented[4][j] = b[j] * dt;
        }
        let e = expm(&augmented);
        (
            std::array::from_fn(|j| std::array::from_fn(|i| e[j][i])),
            std::array::from_fn(|i| e[4][i]),
        )
    }

    /// |H(ω)|², H the response of (ż_s − ż_u)/v to the road's slope (the deflection's to the
    /// height) at `omega` rad/s.
    pub fn slope_gain_squared(&self, omega: f64) -> f64 {
        let GoldenCar { k1, k2, c, mu } = *self;
        let w2 = omega * omega;
        let re = mu * w2 * w2 - (k1 + k2 * (1.0 + mu)) * w2 + k1 * k2;
        let im = k1 * c * omega - c * (1.0 + mu) * w2 * omega;
        (k1 * w2).powi(2) / (re * re + im * im)
    }

    /// The undamped natural frequencies (body bounce, wheel hop), rad/s: the eigenvalues
    /// ω² of M⁻¹K, M = diag(1, μ), K = [[k2, −k2], [−k2, k1 + k2]].
    pub fn natural_frequencies(&self) -> [f64; 2] {
        let GoldenCar { k1, k2, mu, .. } = *self;
        let half_trace = 0.5 * (k2 + (k1 + k2) / mu);
        let det = k1 * k2 / mu;
        let root = (half_trace * half_trace - det).sqrt();
        [(half_trace - root).sqrt(), (half_trace + root).sqrt()]
    }
}

/// A track whose IRI is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Track {
    /// The one track of a `distance,height` profile.
    Height,
    /// The left track of a two-track profile.
    Left,
    /// The right track of a two-track profile.
    Right,
    /// Either track of a random road (the expectation).
    Spectrum,
}

impl Track {
    /// Its name: the profile's column (`height`, `left`, `right`), or `spectrum`.
    pub fn name(self) -> &'static str {
        match self {
            Track::Height => "height",
            Track::Left => "left",
            Track::Right => "right",
            Track::Spectrum => "spectrum",
        }
    }
}

/// The IRI of one track.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackIri {
    /// Which track.
    pub track: Track,
    /// Its IRI, m/km.
    pub iri: f64,
}

/// The IRI (m/km) of one track: `height` (m) at each `distance` (m), a uniform grid of
/// interval at most 0.25 m covering the 11 m lead-in and the moving average's span.
pub fn profile_iri(distance: &[f64], height: &[f64]) -> Result<f64, RideError> {
    if height.len() != distance.len() {
        return Err(RideError::InvalidParameter {
            name: "height".into(),
            value: height.len() as f64,
            expected: format!("one height per distance: {} of them", distance.len()),
        });
    }
    track_iri(distance.len(), |i| distance[i], |i| height[i], Track::Height)
}

/// The IRI of each track of a profile road: `height` of a [`RoadProfile::Profile`], `left`
/// and `right` of a [`RoadProfile::TwoTrack`]. A step or bumps is refused: it has no samples.
pub fn tracks_iri(profile: &RoadProfile) -> Result<Vec<TrackIri>, RideError> {
    let of = |track, iri| TrackIri { track, iri };
    match profile {
        RoadProfile::Profile { points } => {
            let iri = track_iri(points.len(), |i| points[i].0, |i| points[i].1, Track::Height)?;
            Ok(vec![of(Track::Height, iri)])
        }
        RoadProfile::TwoTrack { points } => {
            let left = track_iri(points.len(), |i| points[i].0, |i| points[i].1, Track::Left)?;
            let right = track_iri(points.len(), |i| points[i].0, |i| points[i].2, Track::Right)?;
            Ok(vec![of(Track::Left, left), of(Track::Right, right)])
        }
        RoadProfile::Step { .. } | RoadProfile::Bumps { .. } => Err(RideError::InvalidRoad(
            "the IRI is defined on a sampled profile (kind profile or two_track) or a random road's spectrum, not on a step or bumps: sample it into a profile".into(),
        )),
    }
}

/// The IRI of a road: each track of a profile ([`tracks_iri`]), or a random road's
/// expectation ([`spectrum_iri`], track `spectrum`). The road's speed is not used: the IRI
/// is at 80 km/h by definition.
pub fn road_iri(road: &AnyRoad) -> Result<Vec<TrackIri>, RideError> {
    match road {
        AnyRoad::Time(r) => tracks_iri(&r.profile),
        AnyRoad::Random(r) => {
            Ok(vec![TrackIri { track: Track::Spectrum, iri: spectrum_iri(&r.spectrum)? }])
        }
    }
}

/// The expected IRI (m/km) of either track of a random road of spectrum `spectrum`.
pub fn spectrum_iri(spectrum: &RoadSpectrum) -> Result<f64, RideError> {
    spectrum.validate()?;
    let car = GOLDEN_CAR;
    let (lo, hi) = spectrum.band;
    let inside = |n: &f64| *n > lo && *n < hi;
    let mut breaks = vec![lo.ln(), hi.ln()];
    let modes = car.natural_frequencies().map(|w| w / (2.0 * PI * SPEED));
    breaks.extend(modes.iter().filter(|n| inside(n)).map(|n| n.ln()));
    let sinc_zeros = (1..).map(|j| j as f64 / BASE_LENGTH).take_while(|n| *n < hi);
    breaks.extend(sinc_zeros.filter(inside).map(f64::ln));
    breaks.sort_by(f64::total_cmp);
    let integrand = |u: f64| {
        let n = u.exp();
        let w = 2.0 * PI * n;
        let x = PI * n * BASE_LENGTH;
        let sinc = x.sin() / x;
        [n * car.slope_gain_squared(SPEED * w) * w * w * spectrum.gd(n) * sinc * sinc]
    };
    let panels = 4000;
    let r = integrate_each(integrand, &breaks, 1e-11, 0.0, panels);
    if r.relative_error.is_nan() || r.relative_error > SPECTRUM_TOLERANCE {
        return Err(RideError::WorkBudget {
            what: "quadrature panels",
            limit: panels,
            cause: format!(
                "the IRI integral over {} reached a relative error of only {}",
                spectrum.describe(),
                shown(r.relative_error)
            ),
        });
    }
    Ok(1000.0 * (2.0 / PI * r.value[0]).sqrt())
}

/// `⌊x + ½⌋` after adding 10⁻⁹ of x: the program's round-half-up of a ratio known to
/// [`GRID_TOLERANCE`].
fn round_half_up(x: f64) -> usize {
    (x * (1.0 + 1e-9) + 0.5).floor() as usize
}

/// A length for a message, m: to 10⁻⁹ m, so that 0.05 read as 0.05000000000000001 reads 0.05.
fn metres(x: f64) -> String {
    shown((x * 1e9).round() / 1e9)
}

/// How a profile of interval `dx` is simulated.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Plan {
    /// Interval, m.
    dx: f64,
    /// Points averaged, k.
    k: usize,
    /// Index (from 0) of the point 11 m on, a − 1.
    lead_in: usize,
    /// Steps simulated, n − k.
    steps: usize,
}

impl Plan {
    /// The plan for `n` points at `dx`, or the error naming the profile's length if they do
    /// not cover the 11 m lead-in after smoothing (n − k steps at least a − 1).
    fn new(dx: f64, n: usize) -> Result<Self, RideError> {
        let k = round_half_up(BASE_LENGTH / dx).max(1);
        let lead_in = round_half_up(LEAD_IN / dx);
        if n < lead_in + k {
            return Err(RideError::InvalidParameter {
                name: "profile length".into(),
                value: (n - 1) as f64 * dx,
                expected: format!(
                    "at least {} m at an interval of {} m: the {LEAD_IN} m lead-in of E1926's initialisation and the {} m span of its {k}-point moving average",
                    metres((lead_in + k - 1) as f64 * dx),
                    metres(dx),
                    metres((k - 1) as f64 * dx)
                ),
            });
        }
        Ok(Self { dx, k, lead_in, steps: n - k })
    }

    /// The IRI (m/km) of the heights `height(i)` (m): steps 2–4 of the module docs.
    fn simulate(&self, height: impl Fn(usize) -> f64) -> f64 {
        let (st, pr) = GOLDEN_CAR.transition(self.dx / SPEED);
        let initial = (height(self.lead_in) - height(0)) / LEAD_IN;
        let mut z = [initial, 0.0, initial, 0.0];
        let base = self.k as f64 * self.dx;
        let mut rectified = 0.0;
        for i in 0..self.steps {
            let slope = (height(i + self.k) - height(i)) / base;
            z = mul(&st, &z);
            for (zj, pj) in z.iter_mut().zip(&pr) {
                *zj += pj * slope;
            }
            rectified += (z[0] - z[2]).abs();
        }
        1000.0 * rectified / self.steps as f64
    }
}

/// The IRI of a track of `n` points `(distance(i), height(i))`, its heights named by `track`
/// in errors, after checking the grid and the heights.
fn track_iri(
    n: usize,
    distance: impl Fn(usize) -> f64,
    height: impl Fn(usize) -> f64,
    track: Track,
) -> Result<f64, RideError> {
    let invalid = |name: String, value: f64, expected: String| {
        Err(RideError::InvalidParameter { name, value, expected })
    };
    if n < 2 {
        return invalid(
            "profile length".into(),
            0.0,
            format!("at least {LEAD_IN} m plus the moving average's span; got {n} point(s)"),
        );
    }
    for i in 0..n {
        if !distance(i).is_finite() {
            return invalid(format!("distance[{i}]"), distance(i), "a finite distance, m".into());
        }
        if !height(i).is_finite() {
            let name = format!("{}[{i}]", track.name());
            return invalid(name, height(i), "a finite height, m".into());
        }
    }
    let dx = (distance(n - 1) - distance(0)) / (n - 1) as f64;
    if !(dx > 0.0 && dx <= MAX_INTERVAL * (1.0 + GRID_TOLERANCE)) {
        return invalid(
            "distance interval".into(),
            dx,
            format!("increasing distances at most {MAX_INTERVAL} m apart: E1926 simulates a profile at its own interval, which must resolve the {BASE_LENGTH} m moving average"),
        );
    }
    for i in 1..n {
        let step = distance(i) - distance(i - 1);
        if (step - dx).abs() > GRID_TOLERANCE * dx {
            return invalid(
                format!("distance[{i}] − distance[{}]", i - 1),
                step,
                format!(
                    "the profile's mean interval {} m within {GRID_TOLERANCE:e} of it: E1926 simulates a uniform grid, which is not resampled",
                    metres(dx)
                ),
            );
        }
    }
    Ok(Plan::new(dx, n)?.simulate(height))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_round_half_up_as_the_program_does() {
        let plan = |dx: f64| Plan::new(dx, 10_000).unwrap();
        assert_eq!((plan(0.25).k, plan(0.25).lead_in), (1, 44));
        assert_eq!((plan(0.1).k, plan(0.1).lead_in), (3, 110));
        // 0.1 as a mean interval read from text: still 2.5 points, rounded up.
        assert_eq!(plan(0.1 + 1e-12).k, 3);
        assert_eq!((plan(0.05).k, plan(0.05).lead_in), (5, 220));
        assert_eq!((plan(0.15).k, plan(0.15).lead_in), (2, 73));
    }

    #[test]
    fn a_constant_slope_leaves_the_car_at_rest_on_it() {
        // The 11 m initialisation puts the car in its steady state on a ramp.
        let distance: Vec<f64> = (0..2000).map(|i| i as f64 * 0.05).collect();
        let height: Vec<f64> = distance.iter().map(|s| 0.3 + 0.02 * s).collect();
        let iri = profile_iri(&distance, &height).unwrap();
        assert!(iri.abs() < 1e-9, "{iri}");
    }
}
