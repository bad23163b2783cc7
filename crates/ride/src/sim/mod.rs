//! Exact simulation of `ẋ = A x + B_r r(t) + B_v ṙ(t)` over piecewise road inputs, and the
//! continuous-time maxima of linear outputs.
//!
//! # Method
//! Between two input events ([`segments`](mod@segments)) every road input is `α + βτ + γ cos ωτ + η sin ωτ`
//! ([`crate::road`]). On such a segment the response splits into an analytic particular
//! solution ([`particular`]) and a homogeneous part `e = x − x_p` with `ė = A e`. Only `e` is
//! stepped, by the exact transition matrix `Φ = e^{AΔt}` (one matrix exponential per design
//! and road, [`linear::expm`]). Events are placed exactly: `e` is carried to the event time
//! by the Taylor series of `e^{Aτ} e` (τ < Δt, summed to machine precision), the particular
//! solution is replaced, and the grid restarts at the event. The state is continuous across
//! events; outputs may jump (an ideal step jumps the tyre force), and both one-sided limits
//! count. The solves with A and iωI − A use the n × n second-order matrices ([`system`]).
//!
//! # Maxima in continuous time
//! At every grid point each output y and its derivative ẏ are exact. Where ẏ changes sign
//! inside a step, the peak is located on the degree-7 Hermite interpolant built from the
//! exact y, ẏ, ÿ, y⃛ at both ends ([`hermite`], [`scan`]); its error is below
//! `(ωΔt)⁸/(8!·4⁴)` of the amplitude of the fastest component, 1.1e-5 at the default
//! `ωΔt ≤ 1.8` (ω: 5 % above the highest undamped natural frequency, or the road's frequency
//! if higher). Halving the step moves no metric by more than 2e-6 relative on the step road
//! and 3.3e-5 on the 50 Hz bump road (tested to 1e-4; the contract is 5e-4).
//!
//! # Until the response has decayed
//! After the last event an energy bound ([`decay`]) shows when no later time can change a
//! maximum: the simulation stops there, so the maxima are those of the infinite horizon.
//!
//! # Work
//! Every run has a budget of grid steps ([`SimOptions::max_steps`]) and of time after the
//! last input ([`SimOptions::max_time`]); exceeding either is an error naming the cause,
//! never a hang. Histories are limited to [`MAX_SAMPLES`] samples.

pub mod decay;
pub mod hermite;
mod history;
pub mod mass;
pub mod particular;
mod peaks;
pub mod scan;
pub mod segments;
pub mod system;
pub mod weighted;

pub use history::{History, MAX_SAMPLES};
pub use scan::Peak;

use crate::elements::Mechanism;
use crate::error::RideError;
pub use crate::linear;
use crate::outputs::{LinearOutput, Output};
use crate::road::RoadInput;
use decay::DecayBound;
use linear::{dot, expm_state_form, mul, Mat};
use particular::{Gains, Harmonic};
use segments::segments;
use system::System;

/// Options of the simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimOptions {
    /// Grid step, s; `None` chooses `radians_per_step / ω_max` from a bound on the fastest
    /// mode and the road frequency.
    pub step: Option<f64>,
    /// Largest phase advance of the fastest component per step, rad (default 1.8).
    pub radians_per_step: f64,
    /// Simulated time after the road's last input within which the response must have
    /// decayed, s (default 600).
    pub max_time: f64,
    /// Most grid steps (and events) one run may take (default 2 000 000, about a second).
    pub max_steps: usize,
}

impl Default for SimOptions {
    fn default() -> Self {
        Self { step: None, radians_per_step: 1.8, max_time: 600.0, max_steps: 2_000_000 }
    }
}

/// The result of [`Simulator::peaks`].
#[derive(Debug, Clone, PartialEq)]
pub struct PeakResult<const O: usize> {
    /// Per output, in the order given to the simulator.
    pub peaks: [Peak; O],
    /// Time at which the decay bound proved every maximum final, s.
    pub decay_time: f64,
    /// Grid steps taken.
    pub steps: usize,
    /// The grid step used, s.
    pub step: f64,
}

/// A linear system with `N` coordinates (`S = 2N` states), `O` outputs and `W` road inputs,
/// prepared for exact simulation (one per design). Everything lives on the stack.
#[derive(Debug, Clone)]
pub struct Simulator<const N: usize, const S: usize, const O: usize, const W: usize> {
    sys: System<N, S, W>,
    /// The outputs `y = C x + D_r r + D_v ṙ`: C, D_r, D_v column-major.
    c: Mat<O, S>,
    d_r: Mat<O, W>,
    d_v: Mat<O, W>,
    /// Per output, the rows c, cA, cA², cA³ side by side (S columns of 4): the exact
    /// derivatives of the homogeneous part in one product.
    deriv: [Mat<4, S>; O],
    gains: Gains<S, O, W>,
    decay: DecayBound<O>,
    omega_bound: f64,
    opts: SimOptions,
}

/// `X A` for the rows X of outputs (column-major), by the block structure of
/// A = [[0, I], [P, Q]]: column k is `X[:, k−N]` (for k ≥ N) plus `Σ_{i≥N} X[:, i] A_ik`, the
/// sums of the dense product in the same order.
#[inline(always)]
fn times_a<const N: usize, const S: usize, const O: usize, const W: usize>(
    sys: &System<N, S, W>,
    x: &Mat<O, S>,
) -> Mat<O, S> {
    let mut out = [[0.0; O]; S];
    for (k, (o, col)) in out.iter_mut().zip(&sys.a).enumerate() {
        if k >= N {
            *o = x[k - N];
        }
        for i in N..S {
            let a = col[i];
            for j in 0..O {
                o[j] += x[i][j] * a;
            }
        }
    }
    out
}

impl<const N: usize, const S: usize, const O: usize, const W: usize> Simulator<N, S, O, W> {
    /// Prepares the mechanism and its outputs; fails if K is not positive definite or the
    /// sizes do not match.
    #[inline(always)]
    pub fn new(
        mech: &Mechanism,
        outputs: &[Output; O],
        opts: SimOptions,
    ) -> Result<Self, RideError> {
        if let Some(s) = opts.step {
            crate::error::positive("step", s)?;
        }
        crate::error::positive("radians_per_step", opts.radians_per_step)?;
        crate::error::positive("max_time", opts.max_time)?;
        let sys = System::<N, S, W>::new(mech)?;
        let mut lin = [LinearOutput::ZERO; O];
        for (l, &o) in lin.iter_mut().zip(outputs) {
            *l = LinearOutput::new(o, mech, &sys.a, &sys.b_r, &sys.b_v);
        }
        let (mut c, mut d_r, mut d_v) = ([[0.0; O]; S], [[0.0; O]; W], [[0.0; O]; W]);
        for (j, l) in lin.iter().enumerate() {
            for k in 0..S {
                c[k][j] = l.c[k];
            }
            for w in 0..W {
                d_r[w][j] = l.d_r[w];
                d_v[w][j] = l.d_v[w];
            }
        }
        let ca = times_a(&sys, &c);
        let ca2 = times_a(&sys, &ca);
        let ca3 = times_a(&sys, &ca2);
        let mut deriv = [[[0.0; 4]; S]; O];
        for (j, d) in deriv.iter_mut().enumerate() {
            for k in 0..S {
                d[k] = [c[k][j], ca[k][j], ca2[k][j], ca3[k][j]];
            }
        }
        let omega_bound = frequency_scale(&sys).max(damping_scale(&sys));
        Ok(Self {
            gains: Gains::new(&sys, &c, &d_r, &d_v),
            decay: DecayBound::new(&sys, &lin),
            d_r,
            d_v,
            sys,
            c,
            deriv,
            omega_bound,
            opts,
        })
    }

    /// The outputs `y = C x + D_r r + D_v ṙ` at state `x` and road `r`, `ṙ`.
    #[inline(always)]
    pub fn outputs_at(&self, x: &[f64; S], r: &[f64; W], rd: &[f64; W]) -> [f64; O] {
        let mut y = mul(&self.c, x);
        let (yr, yv) = (mul(&self.d_r, r), mul(&self.d_v, rd));
        for j in 0..O {
            y[j] += yr[j] + yv[j];
        }
        y
    }

    /// The system matrices.
    pub fn system(&self) -> &System<N, S, W> {
        &self.sys
    }

    /// The frequency scale of the fastest mode that sets the step, rad/s.
    pub fn omega_bound(&self) -> f64 {
        self.omega_bound
    }

    /// The grid step for a road of angular frequency `omega`, s.
    pub fn step_for(&self, omega: f64) -> f64 {
        self.opts.step.unwrap_or(self.opts.radians_per_step / self.omega_bound.max(omega))
    }

    /// `Φ = e^{A dt}`, computed on the balanced matrix `D A D⁻¹` (positions scaled by the
    /// frequency bound), whose norm is close to its spectral radius: fewer squarings, and
    /// the same result `D⁻¹ e^{D A D⁻¹ dt} D`.
    #[inline(always)]
    pub fn transition(&self, dt: f64) -> Mat<S, S> {
        let s = self.omega_bound.max(1e-300);
        let scale = |i: usize| if i < N { s } else { 1.0 };
        let mut balanced = [[0.0; S]; S];
        for (j, col) in balanced.iter_mut().enumerate() {
            for (i, v) in col.iter_mut().enumerate() {
                *v = self.sys.a[j][i] * scale(i) / scale(j) * dt;
            }
        }
        let e = expm_state_form(&balanced);
        let mut phi = e;
        for (j, col) in phi.iter_mut().enumerate() {
            for (i, v) in col.iter_mut().enumerate() {
                *v = *v * scale(j) / scale(i);
            }
        }
        phi
    }

    /// `e^{Aτ} e` by the Taylor series, for `τ` up to a few grid steps.
    #[inline(always)]
    pub(crate) fn advance_taylor(&self, e: &[f64; S], tau: f64) -> [f64; S] {
        let mut out = *e;
        if tau == 0.0 {
            return out;
        }
        let mut term = *e;
        let mut small = 0;
        for k in 1..200 {
            term = self.sys.apply(&term);
            let f = tau / k as f64;
            for (oi, ti) in out.iter_mut().zip(term.iter_mut()) {
                *ti *= f;
                *oi += *ti;
            }
            let t = linear::max_abs(&term);
            if t <= 1e-17 * linear::max_abs(&out) || t == 0.0 {
                small += 1;
                if small == 2 {
                    break;
                }
            } else {
                small = 0;
            }
        }
        out
    }

    /// The harmonic gains of the road's frequency, if it has one.
    #[inline(always)]
    pub(crate) fn harmonic(
        &self,
        input: &RoadInput,
    ) -> Result<Option<Harmonic<S, O, W>>, RideError> {
        if input.omega > 0.0 {
            Ok(Some(Gains::harmonic(&self.sys, &self.c, &self.d_r, &self.d_v, input.omega)?))
        } else {
            Ok(None)
        }
    }

    /// The initial equilibrium state on the roads' initial levels.
    #[inline(always)]
    pub(crate) fn initial_state(&self, input: &RoadInput) -> [f64; S] {
        let mut level = [0.0; W];
        level.copy_from_slice(&input.initial[..W]);
        mul(&self.gains.e_alpha, &level)
    }

    /// The continuous-time maxima of |y| of every output over t ≥ 0, starting at rest
    /// (`peaks`).
    #[inline(always)]
    pub fn peaks(&self, input: &RoadInput) -> Result<PeakResult<O>, RideError> {
        let mut search = peaks::PeakSearch::new(self, input)?;
        let segments = segments::<W>(input);
        if segments.len() > self.opts.max_steps {
            return Err(search.budget("road events"));
        }
        let mut x = self.initial_state(input);
        let (last, events) = segments.split_last().expect("a road has at least one event");
        for (k, seg) in events.iter().enumerate() {
            x = search.segment(x, seg, segments[k + 1].start - seg.start)?;
        }
        let decay_time = search.free_decay(x, last)?;
        Ok(search.result(decay_time))
    }
}

/// 5 % above the largest undamped natural frequency √λ_max(M^{-½}KM^{-½}), rad/s, by power
/// iteration (the Rayleigh quotient converges from below; the margin covers the rest). With
/// a dense M the congruence `L⁻¹ K L⁻ᵀ` (M = L Lᵀ) has the same eigenvalues.
#[inline(always)]
fn frequency_scale<const N: usize, const S: usize, const W: usize>(sys: &System<N, S, W>) -> f64 {
    let kt: Mat<N, N> = sys.mass.normalised(&sys.k);
    let mut v: [f64; N] = std::array::from_fn(|i| 1.0 + 0.01 * i as f64);
    let mut lambda = 0.0;
    for _ in 0..40 {
        let w = mul(&kt, &v);
        let next = dot(&v, &w) / dot(&v, &v);
        let norm = dot(&w, &w).sqrt();
        v = w.map(|x| x / norm);
        if (next - lambda).abs() <= 1e-3 * next {
            lambda = next;
            break;
        }
        lambda = next;
    }
    1.05 * lambda.max(0.0).sqrt()
}

/// A Gershgorin bound of M^{-½}CM^{-½} (with a dense M, of `L⁻¹ C L⁻ᵀ`): the fastest decay
/// an overdamped mode can have, rad/s.
#[inline(always)]
fn damping_scale<const N: usize, const S: usize, const W: usize>(sys: &System<N, S, W>) -> f64 {
    let m = &sys.m;
    if !sys.mass.is_diagonal() {
        let ct = sys.mass.normalised(&sys.c);
        return (0..N).map(|i| (0..N).map(|j| ct[j][i].abs()).sum::<f64>()).fold(0.0, f64::max);
    }
    (0..N)
        .map(|i| (0..N).map(|j| sys.c[j][i].abs() / (m[i] * m[j]).sqrt()).sum::<f64>())
        .fold(0.0, f64::max)
}
