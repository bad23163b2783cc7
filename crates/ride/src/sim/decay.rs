//! Proving that no later time can raise a maximum. After the last input event the road is
//! constant and the mechanical energy of the homogeneous part `e`,
//! `E = ½(qᵀK q + q̇ᵀM q̇)`, cannot grow (C is positive semi-definite). Any output then obeys
//! `|y(t)| ≤ |y_∞| + √(2E) · √(cᵀP⁻¹c)`, `P = diag(K, M)`; and because `ė = A e` obeys the
//! same equation, also `|y(t)| ≤ |y_∞| + √(2E') · √(c'ᵀP⁻¹c')` where `y = c'·ė` is known.

use crate::outputs::LinearOutput;
use crate::sim::system::System;

/// The coefficients of both bounds per output.
#[derive(Debug, Clone)]
pub struct DecayBound<const O: usize> {
    /// `√(cᵀP⁻¹c)` of each output.
    pub energy: [f64; O],
    /// `√(c'ᵀP⁻¹c')`, or ∞ where `c'` is not known.
    pub rate: [f64; O],
}

/// `2E = qᵀKq + q̇ᵀMq̇` of a state `e`.
#[inline(always)]
pub fn energy2<const N: usize, const S: usize, const W: usize>(
    sys: &System<N, S, W>,
    e: &[f64; S],
) -> f64 {
    let mut s = 0.0;
    for j in 0..N {
        let kq: f64 = (0..N).map(|i| sys.k[j][i] * e[i]).sum();
        s += kq * e[j] + sys.m[j] * e[N + j] * e[N + j];
    }
    s
}

impl<const O: usize> DecayBound<O> {
    /// The coefficients of a system's outputs.
    #[inline(always)]
    pub fn new<const N: usize, const S: usize, const W: usize>(
        sys: &System<N, S, W>,
        outputs: &[LinearOutput<S, W>; O],
    ) -> Self {
        let norm = |c: &[f64; S]| {
            let q: [f64; N] = std::array::from_fn(|i| c[i]);
            let kq = sys.k_solve(&q);
            let s: f64 = (0..N).map(|i| q[i] * kq[i] + c[N + i] * c[N + i] / sys.m[i]).sum();
            s.max(0.0).sqrt()
        };
        Self {
            energy: std::array::from_fn(|j| norm(&outputs[j].c)),
            rate: std::array::from_fn(|j| outputs[j].rate.as_ref().map_or(f64::INFINITY, norm)),
        }
    }

    /// Marks in `settled` every output that can no longer exceed its running maximum:
    /// `y_inf` are the final (constant) particular outputs, `e` the homogeneous state,
    /// `ae = A e`. A settled output stays settled (E and E' cannot grow, the maxima cannot
    /// shrink), so marks are only added. Returns whether every output is settled.
    #[inline(always)]
    pub fn settle<const N: usize, const S: usize, const W: usize>(
        &self,
        sys: &System<N, S, W>,
        e: &[f64; S],
        ae: &[f64; S],
        y_inf: &[f64; O],
        peaks: &[f64; O],
        settled: &mut [bool; O],
    ) -> bool {
        let amp = energy2(sys, e).max(0.0).sqrt();
        let rate_amp = energy2(sys, ae).max(0.0).sqrt();
        let mut all = true;
        for j in 0..O {
            if !settled[j] {
                let b = (self.energy[j] * amp).min(self.rate[j] * rate_amp);
                settled[j] = y_inf[j].abs() + b <= peaks[j];
                all &= settled[j];
            }
        }
        all
    }
}
