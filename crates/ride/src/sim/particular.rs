//! Particular solutions of one segment, where every road input is
//! `α + βτ + γ cos ωτ + η sin ωτ`: `x_p(τ) = p0 + p1 τ + pc cos ωτ + ps sin ωτ`, and the same
//! form for every output, `y_p(τ) = g0 + g1 τ + gc cos ωτ + gs sin ωτ`.
//!
//! With `E_α = −A⁻¹B_r` and `E_β = −A⁻²B_r − A⁻¹B_v` (per design), `p1 = E_α β` and
//! `p0 = E_α α + E_β β`; the harmonic part is `Re[H ρ e^{iωτ}]`, `ρ = γ − iη`,
//! `H = (iωI − A)⁻¹(B_r + iωB_v)` (per design and road). The output gains are the same
//! matrices seen through `y = C x + D_r r + D_v ṙ`.

use num_complex::Complex64;

use crate::error::RideError;
use crate::linear::{add, mul, Mat};
use crate::road::Piece;
use crate::sim::system::System;

/// The maps from a segment's road coefficients to its particular solution, for one design.
#[derive(Debug, Clone)]
pub struct Gains<const S: usize, const O: usize, const W: usize> {
    /// `E_α = −A⁻¹B_r`: the equilibrium state per unit road level.
    pub e_alpha: Mat<S, W>,
    /// `E_β = −A⁻²B_r − A⁻¹B_v`: the constant state offset per unit road slope.
    pub e_beta: Mat<S, W>,
    /// `C E_α + D_r`: the equilibrium outputs per unit road level.
    pub g_alpha: Mat<O, W>,
    /// `C E_β + D_v`.
    pub g_beta: Mat<O, W>,
}

/// The harmonic gains of one road frequency ω.
#[derive(Debug, Clone)]
pub struct Harmonic<const S: usize, const O: usize, const W: usize> {
    /// ω, rad/s.
    pub omega: f64,
    /// `H = (iωI − A)⁻¹(B_r + iωB_v)`.
    pub state: [[Complex64; S]; W],
    /// `C H + D_r + iω D_v`.
    pub output: [[Complex64; O]; W],
}

/// The particular solution of one segment in the state and in every output.
#[derive(Debug, Clone, Copy)]
pub struct Particular<const S: usize, const O: usize> {
    /// State coefficients.
    pub p0: [f64; S],
    /// Slope.
    pub p1: [f64; S],
    /// Cosine amplitude.
    pub pc: [f64; S],
    /// Sine amplitude.
    pub ps: [f64; S],
    /// Output coefficients, likewise.
    pub g0: [f64; O],
    /// Output slope.
    pub g1: [f64; O],
    /// Output cosine amplitude.
    pub gc: [f64; O],
    /// Output sine amplitude.
    pub gs: [f64; O],
    /// Whether only p0 and g0 are non-zero (every input constant).
    pub constant: bool,
}

/// `C E + D`, column-major.
#[inline(always)]
fn outputs_of<const S: usize, const O: usize, const W: usize>(
    c: &Mat<O, S>,
    e: &Mat<S, W>,
    d: &Mat<O, W>,
) -> Mat<O, W> {
    let mut g = crate::linear::mul_mat(c, e);
    for (gw, dw) in g.iter_mut().zip(d) {
        for (x, y) in gw.iter_mut().zip(dw) {
            *x += y;
        }
    }
    g
}

impl<const S: usize, const O: usize, const W: usize> Gains<S, O, W> {
    /// The gains of one design whose outputs are `y = C x + D_r r + D_v ṙ`.
    #[inline(always)]
    pub fn new<const N: usize>(
        sys: &System<N, S, W>,
        c: &Mat<O, S>,
        d_r: &Mat<O, W>,
        d_v: &Mat<O, W>,
    ) -> Self {
        let mut e_alpha = [[0.0; S]; W];
        let mut e_beta = [[0.0; S]; W];
        for w in 0..W {
            let a_inv_br = sys.solve(&sys.b_r[w]);
            let a_inv_bv = sys.solve(&sys.b_v[w]);
            let a2 = sys.solve(&a_inv_br);
            for i in 0..S {
                e_alpha[w][i] = -a_inv_br[i];
                e_beta[w][i] = -a2[i] - a_inv_bv[i];
            }
        }
        Self {
            g_alpha: outputs_of(c, &e_alpha, d_r),
            g_beta: outputs_of(c, &e_beta, d_v),
            e_alpha,
            e_beta,
        }
    }

    /// The harmonic gains for road frequency `omega`.
    pub fn harmonic<const N: usize>(
        sys: &System<N, S, W>,
        c: &Mat<O, S>,
        d_r: &Mat<O, W>,
        d_v: &Mat<O, W>,
        omega: f64,
    ) -> Result<Harmonic<S, O, W>, RideError> {
        let iw = Complex64::new(0.0, omega);
        let mut state = [[Complex64::new(0.0, 0.0); S]; W];
        for w in 0..W {
            let rhs: [Complex64; S] =
                std::array::from_fn(|i| Complex64::new(sys.b_r[w][i], omega * sys.b_v[w][i]));
            state[w] = sys.solve_shifted(omega, &rhs)?;
        }
        let output = std::array::from_fn(|w| {
            std::array::from_fn(|j| {
                let cz: Complex64 = (0..S).map(|i| state[w][i] * c[i][j]).sum();
                cz + d_r[w][j] + iw * d_v[w][j]
            })
        });
        Ok(Harmonic { omega, state, output })
    }

    /// The particular solution of a segment whose inputs are `pieces` (one per road).
    #[inline(always)]
    pub fn particular(
        &self,
        pieces: &[Piece; W],
        harmonic: Option<&Harmonic<S, O, W>>,
    ) -> Particular<S, O> {
        let (mut alpha, mut beta) = ([0.0; W], [0.0; W]);
        for (w, piece) in pieces.iter().enumerate() {
            alpha[w] = piece.alpha;
            beta[w] = piece.beta;
        }
        let constant = pieces.iter().all(Piece::is_constant);
        let mut p = Particular {
            p0: mul(&self.e_alpha, &alpha),
            p1: [0.0; S],
            pc: [0.0; S],
            ps: [0.0; S],
            g0: mul(&self.g_alpha, &alpha),
            g1: [0.0; O],
            gc: [0.0; O],
            gs: [0.0; O],
            constant,
        };
        if constant {
            return p;
        }
        p.p1 = mul(&self.e_alpha, &beta);
        p.p0 = add(&p.p0, &mul(&self.e_beta, &beta));
        p.g1 = mul(&self.g_alpha, &beta);
        p.g0 = add(&p.g0, &mul(&self.g_beta, &beta));
        let mut rho = [Complex64::new(0.0, 0.0); W];
        for (r, piece) in rho.iter_mut().zip(pieces) {
            *r = Complex64::new(piece.gamma, -piece.eta);
        }
        if let Some(h) = harmonic.filter(|_| rho.iter().any(|r| *r != Complex64::new(0.0, 0.0))) {
            for w in 0..W {
                for i in 0..S {
                    let z = h.state[w][i] * rho[w];
                    p.pc[i] += z.re;
                    p.ps[i] -= z.im;
                }
                for j in 0..O {
                    let y = h.output[w][j] * rho[w];
                    p.gc[j] += y.re;
                    p.gs[j] -= y.im;
                }
            }
        }
        p
    }
}

impl<const S: usize, const O: usize> Particular<S, O> {
    /// `x_p(τ)`.
    #[inline(always)]
    pub fn state(&self, tau: f64, omega: f64) -> [f64; S] {
        if self.constant {
            return self.p0;
        }
        let (s, c) = (omega * tau).sin_cos();
        let mut x = self.p0;
        for i in 0..S {
            x[i] += tau * self.p1[i] + c * self.pc[i] + s * self.ps[i];
        }
        x
    }
}
