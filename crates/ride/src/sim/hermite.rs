//! The peak of |y| between two grid samples, located on the degree-7 Hermite interpolant of
//! the exact y, ẏ, ÿ, y⃛ at both ends. Its error is below `(ωΔt)⁸/(8!·4⁴)` of the amplitude
//! of the fastest component: 1.1e-5 at `ωΔt ≤ 1.8`.

/// Largest |p(s)| on s ∈ [0, 1] of the degree-7 Hermite interpolant of p and its first three
/// derivatives at 0 and 1 (the k-th derivative already scaled by h^k), and where; p'
/// changes sign on the interval.
#[inline(always)]
pub fn hermite_peak(a: [f64; 4], b: [f64; 4]) -> (f64, f64) {
    let (c0, c1, c2, c3) = (a[0], a[1], a[2] / 2.0, a[3] / 6.0);
    let r0 = b[0] - (c0 + c1 + c2 + c3);
    let r1 = b[1] - (c1 + 2.0 * c2 + 3.0 * c3);
    let r2 = b[2] - (2.0 * c2 + 6.0 * c3);
    let r3 = b[3] - 6.0 * c3;
    // The inverse of the end conditions on c4..c7: rows p, p', p'', p''' at s = 1.
    let c4 = 35.0 * r0 - 15.0 * r1 + 2.5 * r2 - r3 / 6.0;
    let c5 = -84.0 * r0 + 39.0 * r1 - 7.0 * r2 + r3 / 2.0;
    let c6 = 70.0 * r0 - 34.0 * r1 + 6.5 * r2 - r3 / 2.0;
    let c7 = -20.0 * r0 + 10.0 * r1 - 2.0 * r2 + r3 / 6.0;
    let c = [c0, c1, c2, c3, c4, c5, c6, c7];
    // The coefficients of p' and p'' (k c_k and k(k−1) c_k), each formed once.
    let dc: [f64; 7] = std::array::from_fn(|i| (i + 1) as f64 * c[i + 1]);
    let ddc: [f64; 6] = std::array::from_fn(|i| ((i + 2) * (i + 1)) as f64 * c[i + 2]);
    let horner = |coef: &[f64], s: f64| coef.iter().rev().fold(0.0, |acc, ck| acc * s + ck);
    let p = |s: f64| horner(&c, s);
    let dp = |s: f64| horner(&dc, s);
    let ddp = |s: f64| horner(&ddc, s);
    // Safeguarded Newton on p' = 0 inside the bracket [0, 1] where p' changes sign.
    let (mut lo, mut hi) = (0.0, 1.0);
    let up = dp(lo) > 0.0;
    let (d0, d1) = (a[1], b[1]);
    let mut s = d0 / (d0 - d1);
    for _ in 0..50 {
        let d = dp(s);
        if d == 0.0 {
            break;
        }
        if (d > 0.0) == up {
            lo = s;
        } else {
            hi = s;
        }
        let dd = ddp(s);
        let newton = s - d / dd;
        let next = if dd != 0.0 && newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
        // A step of 1e-9 moves |p| by ~p''·1e-18: converged.
        if (next - s).abs() <= 1e-9 {
            s = next;
            break;
        }
        s = next;
    }
    (p(s).abs(), s)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// p(s) = 1 − (s − 0.3)² + 0.5 (s − 0.3)⁴ s³ in powers of s, peak 1 at s = 0.3.
    fn test_poly() -> [f64; 8] {
        let mut c = [0.91, 0.6, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        // (s − 0.3)⁴ = s⁴ − 1.2 s³ + 0.54 s² − 0.108 s + 0.0081, times 0.5 s³.
        for (i, b) in [0.0081, -0.108, 0.54, -1.2, 1.0].iter().enumerate() {
            c[i + 3] += 0.5 * b;
        }
        c
    }

    fn derivative(c: &[f64; 8], s: f64, k: usize) -> f64 {
        (k..8)
            .map(|i| {
                c[i] * ((i - k + 1)..=i).map(|x| x as f64).product::<f64>() * s.powi((i - k) as i32)
            })
            .sum()
    }

    #[test]
    fn hermite_peak_is_exact_for_polynomials_up_to_degree_7() {
        let c = test_poly();
        let f = |s: f64| 1.0 - (s - 0.3f64).powi(2) + 0.5 * (s - 0.3f64).powi(4) * s.powi(3);
        assert!((derivative(&c, 0.7, 0) - f(0.7)).abs() < 1e-14);
        let at = |s: f64| std::array::from_fn(|k| derivative(&c, s, k));
        let (v, s) = hermite_peak(at(0.0), at(1.0));
        assert!((v - 1.0).abs() < 1e-13 && (s - 0.3).abs() < 1e-9, "{v} at {s}");
    }

    #[test]
    fn the_error_bound_holds_for_the_fastest_component_at_the_default_step() {
        // y = cos(ωt) sampled 1.8 rad apart around its peak at t0: the interpolant's peak
        // is within (ωΔt)⁸/(8!·4⁴) = 1.07e-5 of 1.
        let h: f64 = 1.8;
        let bound = h.powi(8) / (40320.0 * 256.0);
        for shift in [0.1, 0.5, 0.9] {
            let t0 = -shift * h;
            let at = |t: f64| {
                let (s, c) = t.sin_cos();
                [c, -s * h, -c * h * h, s * h * h * h]
            };
            let (v, _) = hermite_peak(at(t0), at(t0 + h));
            assert!((v - 1.0).abs() <= bound, "shift {shift}: {v} vs bound {bound:e}");
        }
    }
}
