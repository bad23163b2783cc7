//! The mass matrix of a system in fixed-size form: diagonal (the coordinates' masses and
//! inertias) unless the mechanism has inerters, which add `b g gᵀ` and make it dense. Every
//! operation on a diagonal M is the plain per-coordinate one (`m_i v_i`, `v_i/m_i`); on a
//! dense M it goes through its Cholesky factor `M = L Lᵀ`: `M⁻¹v` by two triangular solves,
//! `vᵀM⁻¹v = |L⁻¹v|²`, and the congruence `L⁻¹ X L⁻ᵀ` that stands for `M^{-½} X M^{-½}`
//! (the same eigenvalues as `M⁻¹X`).

use crate::linear::Mat;

/// The mass matrix M of `N` coordinates: its diagonal, and where it is not diagonal M
/// itself (its Cholesky factor formed where a solve needs it: in the set-up only). Plain
/// data, no heap: a simulator holding it is moved as cheaply as before.
#[derive(Debug, Clone)]
pub struct MassMatrix<const N: usize> {
    /// The diagonal of M (the masses and inertias themselves when M is diagonal).
    pub diagonal: [f64; N],
    /// M (column-major) where it is not diagonal.
    dense: Option<Mat<N, N>>,
}

/// The Cholesky factor of a symmetric matrix, or `None` if it is not positive definite.
#[inline(always)]
pub(crate) fn cholesky<const N: usize>(k: &Mat<N, N>) -> Option<Mat<N, N>> {
    let mut l = [[0.0; N]; N];
    for j in 0..N {
        let mut d = k[j][j];
        for p in 0..j {
            d -= l[p][j] * l[p][j];
        }
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let d = d.sqrt();
        l[j][j] = d;
        for i in j + 1..N {
            let mut v = k[j][i];
            for p in 0..j {
                v -= l[p][i] * l[p][j];
            }
            l[j][i] = v / d;
        }
    }
    Some(l)
}

/// `L⁻¹ r` by forward substitution.
#[inline(always)]
pub(crate) fn forward<const N: usize>(l: &Mat<N, N>, r: &[f64; N]) -> [f64; N] {
    let mut y = *r;
    for j in 0..N {
        y[j] /= l[j][j];
        for i in j + 1..N {
            y[i] -= l[j][i] * y[j];
        }
    }
    y
}

/// `(L Lᵀ)⁻¹ r` by forward and back substitution with the Cholesky factor `l`.
#[inline(always)]
pub(crate) fn cholesky_solve<const N: usize>(l: &Mat<N, N>, r: &[f64; N]) -> [f64; N] {
    let mut y = forward(l, r);
    for j in (0..N).rev() {
        for i in j + 1..N {
            y[j] -= l[j][i] * y[i];
        }
        y[j] /= l[j][j];
    }
    y
}

impl<const N: usize> MassMatrix<N> {
    /// From M (column-major); `None` if a dense M is not positive definite.
    #[inline(always)]
    pub fn new(full: &Mat<N, N>) -> Option<Self> {
        // (Loops here and below, not `array::from_fn`: its closure is a call per entry where
        // it is not inlined, as in the vector code that calls these.)
        let mut diagonal = [0.0; N];
        for (i, d) in diagonal.iter_mut().enumerate() {
            *d = full[i][i];
        }
        let is_diagonal = (0..N).all(|j| (0..N).all(|i| i == j || full[j][i] == 0.0));
        if is_diagonal {
            return Some(Self { diagonal, dense: None });
        }
        cholesky(full)?;
        Some(Self { diagonal, dense: Some(*full) })
    }

    /// Whether every off-diagonal entry is zero.
    #[inline(always)]
    pub fn is_diagonal(&self) -> bool {
        self.dense.is_none()
    }

    /// `M_ij`.
    #[inline(always)]
    pub fn entry(&self, i: usize, j: usize) -> f64 {
        match &self.dense {
            None if i == j => self.diagonal[i],
            None => 0.0,
            Some(m) => m[j][i],
        }
    }

    /// `M v`.
    #[inline(always)]
    pub fn mul(&self, v: &[f64; N]) -> [f64; N] {
        match &self.dense {
            None => {
                let mut y = *v;
                for (y, m) in y.iter_mut().zip(&self.diagonal) {
                    *y *= m;
                }
                y
            }
            Some(m) => crate::linear::mul(m, v),
        }
    }

    /// The Cholesky factor L of a dense M (checked positive definite when made).
    fn factor(&self) -> Mat<N, N> {
        let m = self.dense.as_ref().expect("a dense mass matrix");
        cholesky(m).expect("checked when made")
    }

    /// `M⁻¹ v` for each column of `v`, for a dense M (the diagonal case is written where it
    /// is used, as the product with the reciprocal of each mass).
    pub fn solve_dense<const C: usize>(&self, v: &Mat<N, C>) -> Mat<N, C> {
        let l = self.factor();
        v.map(|col| cholesky_solve(&l, &col))
    }

    /// `vᵀ M⁻¹ v`.
    #[inline(always)]
    pub fn inverse_quadratic(&self, v: &[f64; N]) -> f64 {
        if self.dense.is_none() {
            let mut s = 0.0;
            for i in 0..N {
                s += v[i] * v[i] / self.diagonal[i];
            }
            return s;
        }
        let y = forward(&self.factor(), v);
        crate::linear::dot(&y, &y)
    }

    /// `M^{-½} X M^{-½}` of a symmetric X: `X_ij/√(m_i m_j)` for a diagonal M, the
    /// congruence `L⁻¹ X L⁻ᵀ` (the same eigenvalues as `M⁻¹X`) for a dense one.
    #[inline(always)]
    pub fn normalised(&self, x: &Mat<N, N>) -> Mat<N, N> {
        let m = &self.diagonal;
        if self.dense.is_none() {
            let mut out = *x;
            for (j, col) in out.iter_mut().enumerate() {
                for (i, v) in col.iter_mut().enumerate() {
                    *v /= (m[i] * m[j]).sqrt();
                }
            }
            return out;
        }
        // Y = L⁻¹ X column by column; then L⁻¹ Yᵀ = L⁻¹ X L⁻ᵀ (X symmetric).
        let l = self.factor();
        let y: Mat<N, N> = std::array::from_fn(|j| forward(&l, &x[j]));
        let yt = crate::linear::transpose(&y);
        std::array::from_fn(|j| forward(&l, &yt[j]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dense_operations_agree_with_nalgebra() {
        let a: Mat<3, 3> = [[4.0, 1.0, 0.5], [1.0, 3.0, -0.4], [0.5, -0.4, 2.0]];
        let m = MassMatrix::new(&a).unwrap();
        assert!(!m.is_diagonal());
        let dense = nalgebra::Matrix3::from_fn(|i, j| a[j][i]);
        let v = [0.3, -1.1, 2.0];
        let nv = nalgebra::Vector3::from_column_slice(&v);
        let solved = dense.try_inverse().unwrap() * nv;
        let ours = m.solve_dense(&[v])[0];
        for i in 0..3 {
            assert!((ours[i] - solved[i]).abs() < 1e-14);
        }
        assert!((m.inverse_quadratic(&v) - nv.dot(&solved)).abs() < 1e-13);
        // The congruence has the eigenvalues of M⁻¹X.
        let x: Mat<3, 3> = [[5.0, -2.0, 0.0], [-2.0, 6.0, 1.0], [0.0, 1.0, 3.0]];
        let xn = nalgebra::Matrix3::from_fn(|i, j| m.normalised(&x)[j][i]);
        let mut ours = xn.symmetric_eigenvalues().as_slice().to_vec();
        let general = dense.try_inverse().unwrap() * nalgebra::Matrix3::from_fn(|i, j| x[j][i]);
        let mut theirs: Vec<f64> = general.complex_eigenvalues().iter().map(|c| c.re).collect();
        ours.sort_by(f64::total_cmp);
        theirs.sort_by(f64::total_cmp);
        for (a, b) in ours.iter().zip(&theirs) {
            assert!((a - b).abs() < 1e-12 * b.abs(), "{ours:?} vs {theirs:?}");
        }
    }
}
