//! The linear system of a mechanism in fixed-size form: `M q̈ + C q̇ + K q = F_road`, its
//! first-order form `ẋ = A x + B_r r + B_v ṙ` with `x = [q; q̇]`, and the solves a
//! simulation needs, done on the n × n second-order matrices rather than on A:
//!
//! - `A x = b` (A = [[0, I], [−M⁻¹K, −M⁻¹C]]): `x_v = b_q`, `x_q = −K⁻¹(M b_v + C b_q)`,
//!   one Cholesky solve with K;
//! - `(iωI − A) z = r`: `(K − ω²M + iωC) z_q = M r_v + (iωM + C) r_q`, `z_v = iω z_q − r_q`,
//!   one complex n × n solve with the dynamic stiffness.
//!
//! M is diagonal unless the mechanism has inerters ([`MassMatrix`]): then `M⁻¹K`, `M⁻¹C` and
//! `M⁻¹B` come from its Cholesky factor, and every product with M is the dense one.

use num_complex::Complex64;

use crate::elements::Mechanism;
use crate::error::RideError;
use crate::linear::{mul, Mat};
pub use crate::sim::mass::MassMatrix;
use crate::sim::mass::{cholesky, cholesky_solve};

/// The system matrices of a mechanism with `N` coordinates, `S = 2N` states and `W` road
/// inputs.
#[derive(Debug, Clone)]
pub struct System<const N: usize, const S: usize, const W: usize> {
    /// Masses and inertias: the diagonal of M.
    pub m: [f64; N],
    /// M itself, diagonal or (with inerters) dense.
    pub mass: MassMatrix<N>,
    /// Stiffness matrix K.
    pub k: Mat<N, N>,
    /// Damping matrix C.
    pub c: Mat<N, N>,
    /// State matrix A.
    pub a: Mat<S, S>,
    /// Road-displacement input matrix B_r.
    pub b_r: Mat<S, W>,
    /// Road-velocity input matrix B_v.
    pub b_v: Mat<S, W>,
    /// K⁻¹ (symmetric), from the Cholesky factor of K.
    pub k_inv: Mat<N, N>,
}

impl<const N: usize, const S: usize, const W: usize> System<N, S, W> {
    /// Assembles the mechanism; its sizes must be `N` coordinates and `W` roads, and K
    /// must be positive definite (every coordinate held by a spring).
    #[inline(always)]
    pub fn new(mech: &Mechanism) -> Result<Self, RideError> {
        mech.validate()?;
        if mech.dof() != N || S != 2 * N || mech.roads() != W {
            return Err(RideError::InvalidModel(format!(
                "a mechanism of {} coordinates and {} roads in a simulator of {N} and {W}",
                mech.dof(),
                mech.roads()
            )));
        }
        let mut full = [[0.0; N]; N];
        mech.mass_into(full.as_flattened_mut());
        let mass = MassMatrix::new(&full).ok_or_else(|| {
            RideError::InvalidModel("the mass matrix is not positive definite".into())
        })?;
        let m = mass.diagonal;
        let mut k = [[0.0; N]; N];
        let mut c = [[0.0; N]; N];
        mech.assemble_stiffness_damping_into(k.as_flattened_mut(), c.as_flattened_mut());
        let k_chol = cholesky(&k).ok_or_else(|| {
            RideError::InvalidModel(
                "the stiffness matrix is not positive definite: some coordinate is not held by \
                 any spring (a zero stiffness?)"
                    .into(),
            )
        })?;
        let mut a = [[0.0; S]; S];
        let mut b_r = [[0.0; S]; W];
        let mut b_v = [[0.0; S]; W];
        if mass.is_diagonal() {
            let mut minv = [0.0; N];
            for (v, mi) in minv.iter_mut().zip(&m) {
                *v = 1.0 / mi;
            }
            for i in 0..N {
                a[N + i][i] = 1.0;
                for j in 0..N {
                    a[j][N + i] = -minv[i] * k[j][i];
                    a[N + j][N + i] = -minv[i] * c[j][i];
                }
            }
            for t in &mech.tyres {
                b_r[t.road][N + t.wheel] += minv[t.wheel] * t.stiffness;
                b_v[t.road][N + t.wheel] += minv[t.wheel] * t.damping;
            }
        } else {
            let (mk, mc) = (mass.solve_dense(&k), mass.solve_dense(&c));
            for j in 0..N {
                a[N + j][j] = 1.0;
                for i in 0..N {
                    a[j][N + i] = -mk[j][i];
                    a[N + j][N + i] = -mc[j][i];
                }
            }
            let (mut fr, mut fv) = ([[0.0; N]; W], [[0.0; N]; W]);
            for t in &mech.tyres {
                fr[t.road][t.wheel] += t.stiffness;
                fv[t.road][t.wheel] += t.damping;
            }
            let (mr, mv) = (mass.solve_dense(&fr), mass.solve_dense(&fv));
            for w in 0..W {
                b_r[w][N..].copy_from_slice(&mr[w]);
                b_v[w][N..].copy_from_slice(&mv[w]);
            }
        }
        let mut k_inv = [[0.0; N]; N];
        for (j, col) in k_inv.iter_mut().enumerate() {
            let mut unit = [0.0; N];
            unit[j] = 1.0;
            *col = cholesky_solve(&k_chol, &unit);
        }
        Ok(Self { m, mass, k, c, a, b_r, b_v, k_inv })
    }

    /// `K⁻¹ r`.
    #[inline(always)]
    pub fn k_solve(&self, r: &[f64; N]) -> [f64; N] {
        mul(&self.k_inv, r)
    }

    /// The solution of `A x = b`.
    #[inline(always)]
    pub fn solve(&self, b: &[f64; S]) -> [f64; S] {
        let mut bv = [0.0; N];
        bv.copy_from_slice(&b[N..]);
        let mut rhs = self.mass.mul(&bv);
        for (col, &bj) in self.c.iter().zip(b) {
            for i in 0..N {
                rhs[i] += col[i] * bj;
            }
        }
        let xq = self.k_solve(&rhs);
        let mut x = [0.0; S];
        for i in 0..N {
            x[i] = -xq[i];
            x[N + i] = b[i];
        }
        x
    }

    /// The solution u of `Aᵀ u = c` (a row vector times A⁻¹): with `w = K⁻¹ c_q`,
    /// `u_v = −M w` and `u_q = c_v − C w`.
    #[inline(always)]
    pub fn solve_transposed(&self, c: &[f64; S]) -> [f64; S] {
        let mut cq = [0.0; N];
        cq.copy_from_slice(&c[..N]);
        let w = self.k_solve(&cq);
        let cw = mul(&self.c, &w);
        let mw = self.mass.mul(&w);
        let mut u = [0.0; S];
        for i in 0..N {
            u[i] = c[N + i] - cw[i];
            u[N + i] = -mw[i];
        }
        u
    }

    /// `A e` by the block structure `[e_v; P e_q + Q e_v]` (P = −M⁻¹K, Q = −M⁻¹C): the same
    /// sums, in the same order, as the dense product, at half its cost.
    #[inline(always)]
    pub fn apply(&self, e: &[f64; S]) -> [f64; S] {
        let mut y = [0.0; S];
        y[..N].copy_from_slice(&e[N..]);
        for (col, &ej) in self.a.iter().zip(e) {
            for i in N..S {
                y[i] += col[i] * ej;
            }
        }
        y
    }

    /// The solution of `(iωI − A) z = r` for complex `r`.
    pub fn solve_shifted(
        &self,
        omega: f64,
        r: &[Complex64; S],
    ) -> Result<[Complex64; S], RideError> {
        let iw = Complex64::new(0.0, omega);
        // Rows of the dynamic stiffness K − ω²M + iωC.
        let mut d: [[Complex64; N]; N] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let mass = -omega * omega * self.mass.entry(i, j);
                Complex64::new(self.k[j][i] + mass, 0.0) + iw * self.c[j][i]
            })
        });
        let mut rhs: [Complex64; N] = std::array::from_fn(|i| {
            let mut v = if self.mass.is_diagonal() {
                r[N + i] * self.m[i] + iw * self.m[i] * r[i]
            } else {
                let mut v = Complex64::new(0.0, 0.0);
                for j in 0..N {
                    v += (r[N + j] + iw * r[j]) * self.mass.entry(i, j);
                }
                v
            };
            for j in 0..N {
                v += r[j] * self.c[j][i];
            }
            v
        });
        let zq = solve_complex(&mut d, &mut rhs).ok_or_else(|| {
            RideError::InvalidModel(format!(
                "the dynamic stiffness is singular at ω = {omega} rad/s: an undamped resonance of the road's frequency"
            ))
        })?;
        Ok(std::array::from_fn(|i| if i < N { zq[i] } else { iw * zq[i - N] - r[i - N] }))
    }
}

/// Solves `D z = b` (D given by rows) by Gaussian elimination with partial pivoting;
/// `None` if D is singular.
fn solve_complex<const N: usize>(
    d: &mut [[Complex64; N]; N],
    b: &mut [Complex64; N],
) -> Option<[Complex64; N]> {
    let scale = d.iter().flatten().map(|v| v.norm()).fold(0.0, f64::max);
    for c in 0..N {
        let p = (c..N).max_by(|&i, &j| d[i][c].norm().total_cmp(&d[j][c].norm()))?;
        if d[p][c].norm().is_nan() || d[p][c].norm() <= 1e-14 * scale {
            return None;
        }
        d.swap(c, p);
        b.swap(c, p);
        for r in c + 1..N {
            let f = d[r][c] / d[c][c];
            for k in c..N {
                let v = d[c][k];
                d[r][k] -= f * v;
            }
            let v = b[c];
            b[r] -= f * v;
        }
    }
    let mut z = [Complex64::new(0.0, 0.0); N];
    for c in (0..N).rev() {
        let s: Complex64 = (c + 1..N).map(|k| d[c][k] * z[k]).sum();
        z[c] = (b[c] - s) / d[c][c];
    }
    Some(z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::quarter_car;

    fn dense(a: &Mat<4, 4>) -> nalgebra::Matrix4<f64> {
        nalgebra::Matrix4::from_fn(|i, j| a[j][i])
    }

    #[test]
    fn block_solves_agree_with_dense_ones() {
        let mut mech = quarter_car(400.0, 40.0, 20_000.0, 1_500.0, 180_000.0);
        block_solves_agree_for(&mech);
        // With an inerter in the strut M is dense.
        mech.inerters.push(crate::elements::Inerter {
            name: "inerter".into(),
            upper: crate::elements::Point::coordinate(0),
            lower: crate::elements::Point::coordinate(1),
            inertance: 55.0,
        });
        block_solves_agree_for(&mech);
    }

    fn block_solves_agree_for(mech: &Mechanism) {
        let sys = System::<2, 4, 1>::new(mech).unwrap();
        assert_eq!(sys.mass.is_diagonal(), mech.inerters.is_empty());
        let ss = mech.state_space();
        for i in 0..4 {
            for j in 0..4 {
                assert!((sys.a[j][i] - ss.a[(i, j)]).abs() <= 1e-12 * ss.a.amax());
            }
        }
        let b = [0.3, -1.2, 2.5, 0.7];
        let x = sys.solve(&b);
        let ax = dense(&sys.a) * nalgebra::Vector4::from_column_slice(&x);
        for i in 0..4 {
            assert!((ax[i] - b[i]).abs() < 1e-12, "{ax:?} vs {b:?}");
        }
        let c = [0.4, 1.1, -0.2, 0.9];
        let u = sys.solve_transposed(&c);
        let atu = dense(&sys.a).transpose() * nalgebra::Vector4::from_column_slice(&u);
        for i in 0..4 {
            assert!((atu[i] - c[i]).abs() < 1e-12, "{atu:?} vs {c:?}");
        }
        let omega = 7.3;
        let r = [0.2, -0.4, 1.0, 0.5].map(|v| Complex64::new(v, 0.3 * v));
        let z = sys.solve_shifted(omega, &r).unwrap();
        let a = dense(&sys.a).map(|v| Complex64::new(v, 0.0));
        let shifted = nalgebra::Matrix4::<Complex64>::identity() * Complex64::new(0.0, omega) - a;
        let back = shifted * nalgebra::Vector4::from_column_slice(&z);
        for i in 0..4 {
            assert!((back[i] - r[i]).norm() < 1e-12, "{back:?} vs {r:?}");
        }
    }
}
