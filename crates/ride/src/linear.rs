//! Fixed-size dense kernels on the stack: column-major matrices `[[f64; R]; C]` (C columns
//! of R rows), their products, and the matrix exponential.
//!
//! The simulator's hot code is compiled for AVX2, where the CPU has it, by inlining it into
//! one dispatching function ([`crate::metrics::evaluate`]). A function that is not inlined is
//! compiled without AVX2, and closures are not reliably inlined: so the hot code is written
//! as loops and `#[inline(always)]` functions, not closures.
//!
//! The exponential is a Taylor polynomial of degree 18 evaluated by Paterson–Stockmeyer
//! after scaling the matrix to 1-norm ≤ 1 (truncation error ≤ 1/19! < 1e-17), then squared
//! back (Higham, *Functions of Matrices*, 2008, §10.3); it is checked against nalgebra's
//! Padé implementation.

/// A column-major matrix of `C` columns of `R` rows.
pub type Mat<const R: usize, const C: usize> = [[f64; R]; C];

/// `a + b`.
#[inline(always)]
pub fn add<const S: usize>(a: &[f64; S], b: &[f64; S]) -> [f64; S] {
    let mut out = *a;
    for (o, y) in out.iter_mut().zip(b) {
        *o += y;
    }
    out
}

/// `a − b`.
#[inline(always)]
pub fn sub<const S: usize>(a: &[f64; S], b: &[f64; S]) -> [f64; S] {
    let mut out = *a;
    for (o, y) in out.iter_mut().zip(b) {
        *o -= y;
    }
    out
}

/// `y = A x`.
#[inline(always)]
pub fn mul<const R: usize, const C: usize>(a: &Mat<R, C>, x: &[f64; C]) -> [f64; R] {
    let mut y = [0.0; R];
    for (col, &xj) in a.iter().zip(x) {
        for i in 0..R {
            y[i] += col[i] * xj;
        }
    }
    y
}

/// `C = A B`.
#[inline(always)]
pub fn mul_mat<const R: usize, const K: usize, const C: usize>(
    a: &Mat<R, K>,
    b: &Mat<K, C>,
) -> Mat<R, C> {
    let mut c = [[0.0; R]; C];
    for (cj, bj) in c.iter_mut().zip(b) {
        *cj = mul(a, bj);
    }
    c
}

/// `a · b`.
#[inline(always)]
pub fn dot<const S: usize>(a: &[f64; S], b: &[f64; S]) -> f64 {
    let mut s = 0.0;
    for i in 0..S {
        s += a[i] * b[i];
    }
    s
}

/// `max_i |v_i|` (NaN entries ignored), in four independent lanes so that it vectorises;
/// the maximum is exact, so the order does not matter.
#[inline(always)]
pub fn max_abs<const S: usize>(v: &[f64; S]) -> f64 {
    let mut lanes = [0.0f64; 4];
    let chunks = v.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for l in 0..4 {
            let a = c[l].abs();
            lanes[l] = if a > lanes[l] { a } else { lanes[l] };
        }
    }
    for &x in rest {
        let a = x.abs();
        lanes[0] = if a > lanes[0] { a } else { lanes[0] };
    }
    lanes.into_iter().fold(0.0, |m, a| if a > m { a } else { m })
}

/// Row `i` of a column-major matrix.
#[inline(always)]
pub fn row<const R: usize, const C: usize>(a: &Mat<R, C>, i: usize) -> [f64; C] {
    let mut out = [0.0; C];
    for (o, col) in out.iter_mut().zip(a) {
        *o = col[i];
    }
    out
}

/// The transpose.
#[inline(always)]
pub fn transpose<const R: usize, const C: usize>(a: &Mat<R, C>) -> Mat<C, R> {
    let mut out = [[0.0; C]; R];
    for (i, o) in out.iter_mut().enumerate() {
        *o = row(a, i);
    }
    out
}

/// `X Y` for `X = [[0, σI], [X21, X22]]` (the form of a state matrix, balanced or not): the
/// top rows are `σ Y_bottom`, the bottom rows the dense product's; the same sums, in the same
/// order, as the dense product.
#[inline(always)]
fn mul_structured<const S: usize>(x: &Mat<S, S>, y: &Mat<S, S>) -> Mat<S, S> {
    let n = S / 2;
    let mut out = [[0.0; S]; S];
    for (o, yk) in out.iter_mut().zip(y) {
        for i in 0..n {
            o[i] = x[n + i][i] * yk[n + i];
        }
        for (xj, &yjk) in x.iter().zip(yk) {
            for i in n..S {
                o[i] += xj[i] * yjk;
            }
        }
    }
    out
}

/// Whether `a` has the block form `[[0, σI], [·, ·]]` that [`mul_structured`] relies on.
fn is_state_form<const S: usize>(a: &Mat<S, S>) -> bool {
    let n = S / 2;
    S.is_multiple_of(2)
        && (0..S)
            .all(|j| (0..n).all(|i| if j == n + i { a[j][i] == a[n][0] } else { a[j][i] == 0.0 }))
}

/// `e^A` of a square matrix.
#[inline(always)]
pub fn expm<const S: usize>(a: &Mat<S, S>) -> Mat<S, S> {
    expm_with(a, is_state_form(a))
}

/// `e^A` of a matrix of the block form `[[0, σI], [·, ·]]` (a state matrix, balanced or
/// not): [`expm`] without testing the form, the same bits.
#[inline(always)]
pub fn expm_state_form<const S: usize>(a: &Mat<S, S>) -> Mat<S, S> {
    debug_assert!(is_state_form(a));
    expm_with(a, true)
}

/// [`expm`], the products of the state form's powers by its structure if `state_form`.
#[inline(always)]
fn expm_with<const S: usize>(a: &Mat<S, S>, state_form: bool) -> Mat<S, S> {
    let norm1 = a.iter().map(|col| col.iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max);
    let s = if norm1 > 1.0 { norm1.log2().ceil() as i32 } else { 0 };
    let scale = 0.5f64.powi(s);
    let mut x = *a;
    for col in x.iter_mut() {
        for v in col.iter_mut() {
            *v *= scale;
        }
    }
    // Taylor coefficients 1/k!, k = 0..=18, in blocks of four: Σ_b (X⁴)^b · Σ_i c_{4b+i} Xⁱ.
    let mut coef = [1.0f64; 19];
    for k in 1..19 {
        coef[k] = coef[k - 1] / k as f64;
    }
    // X² = X·X and X³ = X·X², cheaper for a state matrix (the same values).
    // (Scaling by a power of two keeps the form.)
    let (x2, x3) = if state_form {
        let x2 = mul_structured(&x, &x);
        (x2, mul_structured(&x, &x2))
    } else {
        let x2 = mul_mat(&x, &x);
        (x2, mul_mat(&x2, &x))
    };
    let x4 = mul_mat(&x2, &x2);
    let powers = [&x, &x2, &x3];
    // Horner in X⁴ from the highest block.
    let mut r = [[0.0; S]; S];
    add_block(4, &mut r, &powers, &coef);
    for b in (0..4).rev() {
        r = mul_mat(&r, &x4);
        add_block(b, &mut r, &powers, &coef);
    }
    for _ in 0..s {
        r = mul_mat(&r, &r);
    }
    r
}

/// Adds block b of the Taylor polynomial, `c_{4b} I + c_{4b+1} X + c_{4b+2} X² + c_{4b+3} X³`
/// (terms up to degree 18), to `m`.
#[inline(always)]
fn add_block<const S: usize>(
    b: usize,
    m: &mut Mat<S, S>,
    powers: &[&Mat<S, S>; 3],
    coef: &[f64; 19],
) {
    for (i, p) in powers.iter().enumerate() {
        let k = 4 * b + i + 1;
        if k <= 18 {
            for (mc, pc) in m.iter_mut().zip(p.iter()) {
                for (mi, pi) in mc.iter_mut().zip(pc) {
                    *mi += coef[k] * pi;
                }
            }
        }
    }
    for i in 0..S {
        m[i][i] += coef[4 * b];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    fn check<const S: usize>(scale: f64) {
        let a: Mat<S, S> = std::array::from_fn(|j| {
            std::array::from_fn(|i| scale * ((i * 7 + j * 13) % 11) as f64 / 11.0 - scale / 2.0)
        });
        let ours = expm(&a);
        let theirs = DMatrix::from_fn(S, S, |i, j| a[j][i]).exp();
        let err = (0..S)
            .flat_map(|i| (0..S).map(move |j| (i, j)))
            .map(|(i, j)| (ours[j][i] - theirs[(i, j)]).abs())
            .fold(0.0, f64::max)
            / theirs.amax();
        assert!(err < 1e-12, "S = {S}, scale = {scale}: relative error {err}");
    }

    #[test]
    fn expm_agrees_with_nalgebra_pade() {
        check::<16>(3.0);
        check::<16>(0.2);
        check::<4>(40.0);
        check::<8>(1.0);
    }

    #[test]
    fn expm_of_rotation_generator_is_rotation() {
        let a: Mat<2, 2> = [[0.0, 2.0], [-2.0, 0.0]];
        let e = expm(&a);
        assert!((e[0][0] - 2f64.cos()).abs() < 1e-15);
        assert!((e[0][1] - 2f64.sin()).abs() < 1e-15);
    }

    #[test]
    fn products_and_transposes() {
        let a: Mat<2, 3> = [[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]];
        assert_eq!(mul(&a, &[1.0, 1.0, 1.0]), [9.0, 12.0]);
        assert_eq!(transpose(&a), [[1.0, 3.0, 5.0], [2.0, 4.0, 6.0]]);
        assert_eq!(row(&a, 1), [2.0, 4.0, 6.0]);
        let b: Mat<3, 1> = [[1.0, 0.0, -1.0]];
        assert_eq!(mul_mat(&a, &b), [[-4.0, -4.0]]);
    }
}
