//! Small dense kernels: matrix–vector product and the matrix exponential.
//!
//! The simulation spends its time in `y = A x` with a 16 × 16 (or 15 × 16) matrix; a
//! fixed-size accumulator keeps y in registers. The matrix exponential is a Taylor
//! polynomial of degree 18 evaluated by Paterson–Stockmeyer after scaling the matrix to
//! 1-norm ≤ 1 (truncation error ≤ 1/19! < 1e-17), then squared back (Higham, *Functions of
//! Matrices*, 2008, §10.3). It is checked against nalgebra's Padé implementation.

use nalgebra::DMatrix;

/// `y = A x` for a column-major `y.len() × x.len()` matrix: an axpy per column. The common
/// row counts get a fixed-size accumulator that stays in registers.
#[inline(always)]
pub(crate) fn matvec(a: &[f64], x: &[f64], y: &mut [f64]) {
    match y.len() {
        16 => matvec_fixed::<16>(a, x, y),
        15 => matvec_fixed::<15>(a, x, y),
        8 => matvec_fixed::<8>(a, x, y),
        4 => matvec_fixed::<4>(a, x, y),
        m => {
            y.fill(0.0);
            for (col, &xj) in a.chunks_exact(m).zip(x) {
                for (yi, aij) in y.iter_mut().zip(col) {
                    *yi += aij * xj;
                }
            }
        }
    }
}

#[inline(always)]
fn matvec_fixed<const M: usize>(a: &[f64], x: &[f64], y: &mut [f64]) {
    let mut acc = [0.0; M];
    for (col, &xj) in a.chunks_exact(M).zip(x) {
        let col: &[f64; M] = col.try_into().expect("column of M rows");
        for i in 0..M {
            acc[i] += col[i] * xj;
        }
    }
    y.copy_from_slice(&acc);
}

/// `C = A B` for column-major matrices, one [`matvec`] per column of B.
#[inline(always)]
pub fn matmul(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    let (m, k) = a.shape();
    assert_eq!(k, b.nrows(), "inner dimensions");
    let mut c = DMatrix::zeros(m, b.ncols());
    for (bj, cj) in b.as_slice().chunks_exact(k).zip(c.as_mut_slice().chunks_exact_mut(m)) {
        matvec(a.as_slice(), bj, cj);
    }
    c
}

/// The matrix exponential `e^A` of a square matrix.
#[inline(always)]
pub fn expm(a: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    let norm1 =
        (0..n).map(|j| a.column(j).iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max);
    let s = if norm1 > 1.0 { norm1.log2().ceil() as i32 } else { 0 };
    let x = a * 0.5f64.powi(s);
    // Taylor coefficients 1/k!, k = 0..=18, in blocks of four: Σ_b (X⁴)^b · Σ_i c_{4b+i} Xⁱ.
    let mut coef = [1.0f64; 19];
    for k in 1..19 {
        coef[k] = coef[k - 1] / k as f64;
    }
    let x2 = matmul(&x, &x);
    let x3 = matmul(&x2, &x);
    let x4 = matmul(&x2, &x2);
    let powers = [&x, &x2, &x3];
    // Block b: c_{4b} I + c_{4b+1} X + c_{4b+2} X² + c_{4b+3} X³ (terms up to degree 18).
    let block_into = |b: usize, m: &mut DMatrix<f64>| {
        for (i, p) in powers.iter().enumerate() {
            let k = 4 * b + i + 1;
            if k <= 18 {
                for (mi, pi) in m.as_mut_slice().iter_mut().zip(p.as_slice()) {
                    *mi += coef[k] * pi;
                }
            }
        }
        for i in 0..n {
            m[(i, i)] += coef[4 * b];
        }
    };
    // Horner in X⁴ from the highest block.
    let mut r = DMatrix::zeros(n, n);
    block_into(4, &mut r);
    for b in (0..4).rev() {
        r = matmul(&r, &x4);
        block_into(b, &mut r);
    }
    for _ in 0..s {
        r = matmul(&r, &r);
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expm_agrees_with_nalgebra_pade() {
        for (n, scale) in [(16, 3.0), (16, 0.2), (4, 40.0), (8, 1.0)] {
            let a = DMatrix::from_fn(n, n, |i, j| {
                scale * ((i * 7 + j * 13) % 11) as f64 / 11.0 - scale / 2.0
            });
            let ours = expm(&a);
            let theirs = a.clone().exp();
            let err = (&ours - &theirs).amax() / theirs.amax();
            assert!(err < 1e-12, "n = {n}, scale = {scale}: relative error {err}");
        }
    }

    #[test]
    fn expm_of_rotation_generator_is_rotation() {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 2.0, 0.0]);
        let e = expm(&a);
        assert!((e[(0, 0)] - 2f64.cos()).abs() < 1e-15);
        assert!((e[(1, 0)] - 2f64.sin()).abs() < 1e-15);
    }
}
