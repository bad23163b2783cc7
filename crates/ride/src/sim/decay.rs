//! Proving that no later time can raise a maximum. After the last input event the road is
//! constant, the homogeneous part obeys `ė = A e`, and so does every `f_k = Aᵏe`. The
//! mechanical energy of such a state, `E(f) = ½ fᵀP f` with `P = diag(K, M)`, cannot grow
//! (C is positive semi-definite). An output `y = y_∞ + c·e` is also `y_∞ + (cA⁻ᵏ)·f_k`, so for
//! every k and all later times
//!
//! `|y(t)| ≤ |y_∞| + ‖cA⁻ᵏ‖_{P⁻¹} · √(2E(f_k))`.
//!
//! (With inerters M is dense and the energy's kinetic part `½ q̇ᵀM q̇` includes theirs.)
//! The simulation takes the least of these for k = 0…[`ORDERS`]−1. k = 0 is the plain energy
//! bound; the higher ones weigh the fast modes more, and for accelerations they prove decay in
//! a fraction of the time (design W on the step road: from 1.58 s to under 0.8 s).

use crate::outputs::LinearOutput;
use crate::sim::system::System;

/// How many states `f_k = Aᵏe` the bound uses.
pub const ORDERS: usize = 4;

/// The coefficients `‖cA⁻ᵏ‖_{P⁻¹}` of every output and order.
#[derive(Debug, Clone)]
pub struct DecayBound<const O: usize> {
    /// Per output, per order k.
    pub norms: [[f64; ORDERS]; O],
}

/// `√(cᵀP⁻¹c)`, P = diag(K, M): the norm of an output row dual to the energy.
#[inline(always)]
fn energy_norm<const N: usize, const S: usize, const W: usize>(
    sys: &System<N, S, W>,
    c: &[f64; S],
) -> f64 {
    let mut q = [0.0; N];
    q.copy_from_slice(&c[..N]);
    let kq = sys.k_solve(&q);
    let mut s = 0.0;
    if sys.mass.is_diagonal() {
        for i in 0..N {
            s += q[i] * kq[i] + c[N + i] * c[N + i] / sys.m[i];
        }
    } else {
        let mut cv = [0.0; N];
        cv.copy_from_slice(&c[N..]);
        s = crate::linear::dot(&q, &kq) + sys.mass.inverse_quadratic(&cv);
    }
    s.max(0.0).sqrt()
}

/// `2E = qᵀKq + q̇ᵀMq̇` of a state `e`.
#[inline(always)]
pub fn energy2<const N: usize, const S: usize, const W: usize>(
    sys: &System<N, S, W>,
    e: &[f64; S],
) -> f64 {
    let mut s = 0.0;
    if sys.mass.is_diagonal() {
        for j in 0..N {
            let mut kq = 0.0;
            for i in 0..N {
                kq += sys.k[j][i] * e[i];
            }
            s += kq * e[j] + sys.m[j] * e[N + j] * e[N + j];
        }
    } else {
        for j in 0..N {
            let (mut kq, mut mv) = (0.0, 0.0);
            for i in 0..N {
                kq += sys.k[j][i] * e[i];
                mv += sys.mass.entry(i, j) * e[N + i];
            }
            s += kq * e[j] + mv * e[N + j];
        }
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
        let mut norms = [[0.0; ORDERS]; O];
        if !sys.mass.is_diagonal() {
            for (n, o) in norms.iter_mut().zip(outputs) {
                let mut row = o.c;
                for nk in n.iter_mut() {
                    *nk = energy_norm(sys, &row);
                    row = sys.solve_transposed(&row);
                }
            }
            return Self { norms };
        }
        // With M diagonal, all outputs at once: the rows side by side, `rows[i][o]` entry i of
        // output o's row (each output's sums the same, in the same order, as
        // `energy_norm` and `System::solve_transposed` of its row alone, and the solve with
        // K of the one shared by the other).
        let mut rows = [[0.0; O]; S];
        for (o, out) in outputs.iter().enumerate() {
            for (i, r) in rows.iter_mut().enumerate() {
                r[o] = out.c[i];
            }
        }
        for k in 0..ORDERS {
            // w = K⁻¹ q of every row's position part q.
            let mut w = [[0.0; O]; N];
            for j in 0..N {
                for i in 0..N {
                    let kij = sys.k_inv[j][i];
                    for o in 0..O {
                        w[i][o] += kij * rows[j][o];
                    }
                }
            }
            let mut s = [0.0; O];
            for i in 0..N {
                for o in 0..O {
                    s[o] += rows[i][o] * w[i][o] + rows[N + i][o] * rows[N + i][o] / sys.m[i];
                }
            }
            for o in 0..O {
                norms[o][k] = s[o].max(0.0).sqrt();
            }
            if k + 1 < ORDERS {
                // The row times A⁻¹: u_q = c_v − C w, u_v = −M w.
                let mut cw = [[0.0; O]; N];
                for j in 0..N {
                    for i in 0..N {
                        let cij = sys.c[j][i];
                        for o in 0..O {
                            cw[i][o] += cij * w[j][o];
                        }
                    }
                }
                for i in 0..N {
                    for o in 0..O {
                        rows[i][o] = rows[N + i][o] - cw[i][o];
                        rows[N + i][o] = -(sys.m[i] * w[i][o]);
                    }
                }
            }
        }
        Self { norms }
    }

    /// Marks in `settled` every output that can no longer exceed its running maximum:
    /// `y_inf` are the final (constant) particular outputs, `e` the homogeneous state. A
    /// settled output stays settled (the energies cannot grow, the maxima cannot shrink), so
    /// marks are only added. Returns whether every output is settled.
    #[inline(always)]
    pub fn settle<const N: usize, const S: usize, const W: usize>(
        &self,
        sys: &System<N, S, W>,
        e: &[f64; S],
        y_inf: &[f64; O],
        peaks: &[f64; O],
        settled: &mut [bool; O],
    ) -> bool {
        let mut amp = [0.0; ORDERS];
        let mut f = *e;
        for a in amp.iter_mut() {
            *a = energy2(sys, &f).max(0.0).sqrt();
            f = sys.apply(&f);
        }
        let mut all = true;
        for j in 0..O {
            if !settled[j] {
                let mut b = f64::INFINITY;
                for k in 0..ORDERS {
                    b = b.min(self.norms[j][k] * amp[k]);
                }
                settled[j] = y_inf[j].abs() + b <= peaks[j];
                all &= settled[j];
            }
        }
        all
    }
}
