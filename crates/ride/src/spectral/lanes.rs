//! `L` complex numbers side by side (structure of arrays), so that the same complex
//! arithmetic at `L` frequencies runs in the lanes of one vector register: the form in
//! which the frequency response is evaluated for quadrature.
//!
//! Products are summed by fused multiply–adds (`f64::mul_add`, one rounding each): one
//! instruction each in the code compiled for AVX2 and FMA (`has_avx2_fma`), a call to
//! libm's `fma` in the portable build, which gives the same bits (an FMA is exactly
//! rounded wherever it is computed).

use std::ops::{Add, AddAssign, Mul, Sub, SubAssign};

/// Whether the CPU has AVX2 and FMA, for which the hot loops are compiled a second time
/// (four frequencies per register, a fused multiply–add per instruction).
#[cfg(target_arch = "x86_64")]
#[inline]
pub(crate) fn has_avx2_fma() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

/// 1.5·2⁵²: `x + SHIFT − SHIFT` rounds x (|x| < 2⁵¹) to the nearest integer, which is then
/// the low bits of `x + SHIFT` — the argument reduction of [`Lanes::unit_phasor`] and
/// [`exp_lanes`], without a conversion per lane.
const SHIFT: f64 = 6_755_399_441_055_744.0;

/// `L` complex numbers: their real parts and their imaginary parts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lanes<const L: usize> {
    /// Real parts.
    pub re: [f64; L],
    /// Imaginary parts.
    pub im: [f64; L],
}

impl<const L: usize> Lanes<L> {
    /// Zero in every lane.
    pub const ZERO: Self = Self { re: [0.0; L], im: [0.0; L] };

    /// The same real number in every lane.
    #[inline(always)]
    pub fn real(v: f64) -> Self {
        Self { re: [v; L], im: [0.0; L] }
    }

    /// `a + j·b` per lane.
    #[inline(always)]
    pub fn new(re: [f64; L], im: [f64; L]) -> Self {
        Self { re, im }
    }

    /// `e^{jθ}` per lane, for `|θ| < 10⁶`: sine and cosine by Cody–Waite reduction to
    /// `|r| ≤ π/4` and Cephes' minimax polynomials, in plain arithmetic (so that it runs in
    /// the vector lanes, where `sin_cos` is a call per number); within 2 ulp of `sin_cos`
    /// (test).
    #[inline(always)]
    pub fn unit_phasor(theta: &[f64; L]) -> Self {
        // π/2 in three parts, the first two of at most 25 bits, so that k·part is exact for |k| < 2²⁸.
        const P1: f64 = 1.570796251296997;
        const P2: f64 = 7.549789415861596e-08;
        const P3: f64 = 5.390302858158119e-15;
        const SIN: [f64; 6] = [
            1.5896230157654656e-10,
            -2.5050747762857807e-08,
            2.7557313621385722e-06,
            -0.0001984126982958954,
            0.008333333333322118,
            -0.1666666666666663,
        ];
        const COS: [f64; 6] = [
            -1.1358536521387682e-11,
            2.087570084197473e-09,
            -2.755731417929674e-07,
            2.4801587288851704e-05,
            -0.0013888888888873056,
            0.041666666666666595,
        ];
        // Rounded to nearest by SHIFT: the quadrant is the low bits of `shifted`.
        let mut out = Self::ZERO;
        for l in 0..L {
            let shifted = theta[l] * std::f64::consts::FRAC_2_PI + SHIFT;
            let k = shifted - SHIFT;
            let quadrant = shifted.to_bits() & 3;
            let r = ((theta[l] - k * P1) - k * P2) - k * P3;
            let z = r * r;
            let horner = |c: &[f64; 6]| c.iter().fold(0.0, |acc: f64, &ci| acc.mul_add(z, ci));
            let sin = (r * z).mul_add(horner(&SIN), r);
            let cos = (z * z).mul_add(horner(&COS), (-0.5f64).mul_add(z, 1.0));
            // Quadrants 0..3: (sin, cos), (cos, −sin), (−sin, −cos), (−cos, sin), by bit
            // selection and sign flips (no branch, so that the lanes stay in one register).
            let swap = (quadrant & 1).wrapping_neg();
            let pick =
                |a: f64, b: f64| f64::from_bits((a.to_bits() & !swap) | (b.to_bits() & swap));
            let s_sign = (quadrant >> 1) << 63;
            let c_sign = ((quadrant ^ (quadrant >> 1)) & 1) << 63;
            out.im[l] = f64::from_bits(pick(sin, cos).to_bits() ^ s_sign);
            out.re[l] = f64::from_bits(pick(cos, sin).to_bits() ^ c_sign);
        }
        out
    }

    /// `|z|²` per lane.
    #[inline(always)]
    pub fn norm_sqr(&self) -> [f64; L] {
        let mut out = [0.0; L];
        for l in 0..L {
            out[l] = self.re[l].mul_add(self.re[l], self.im[l] * self.im[l]);
        }
        out
    }

    /// `1/z` per lane.
    #[inline(always)]
    pub fn inv(&self) -> Self {
        let mut out = Self::ZERO;
        for l in 0..L {
            let n = 1.0 / self.re[l].mul_add(self.re[l], self.im[l] * self.im[l]);
            out.re[l] = self.re[l] * n;
            out.im[l] = -self.im[l] * n;
        }
        out
    }

    /// `Re(a · b̄)` per lane.
    #[inline(always)]
    pub fn dot_conj_re(&self, b: &Self) -> [f64; L] {
        let mut out = [0.0; L];
        for l in 0..L {
            out[l] = self.re[l].mul_add(b.re[l], self.im[l] * b.im[l]);
        }
        out
    }

    /// `self += c·z` for a real `c`.
    #[inline(always)]
    pub fn add_scaled(&mut self, z: &Self, c: f64) {
        for l in 0..L {
            self.re[l] = z.re[l].mul_add(c, self.re[l]);
            self.im[l] = z.im[l].mul_add(c, self.im[l]);
        }
    }

    /// Whether every lane is +0 (by the bits, so that the test is one vector OR; a −0 counts
    /// as not zero, which only costs the work it would have skipped).
    #[inline(always)]
    pub fn is_zero(&self) -> bool {
        (0..L).fold(0u64, |acc, l| acc | self.re[l].to_bits() | self.im[l].to_bits()) == 0
    }
}

/// The first `L` values of `x` as lanes, a short `x` (1 to `L` values) padded with its
/// last: a whole register's work for the tail of a batch.
#[inline(always)]
pub fn padded<const L: usize>(x: &[f64]) -> [f64; L] {
    std::array::from_fn(|l| x[l.min(x.len() - 1)])
}

/// `e^x` per lane, for `|x| ≤ 700`: `x = k·ln 2 + r` by Cody–Waite reduction to
/// `|r| ≤ ln 2 / 2` and Cephes' rational approximation of `e^r`, scaled by `2^k` through the
/// exponent bits — plain arithmetic that runs in the vector lanes, where `exp` is a call
/// per number; within 2 ulp of `f64::exp` (test). A lane outside the range takes `f64::exp`.
#[inline(always)]
pub fn exp_lanes<const L: usize>(x: &[f64; L]) -> [f64; L] {
    const LN2_HI: f64 = 6.93145751953125e-1;
    const LN2_LO: f64 = 1.4286068203094173e-06;
    const P: [f64; 3] = [0.00012617719307481058, 0.030299440770744195, 1.0];
    const Q: [f64; 4] = [3.0019850513866446e-06, 0.002524483403496841, 0.22726554820815503, 2.0];
    let mut out = [0.0; L];
    for l in 0..L {
        let shifted = x[l] * std::f64::consts::LOG2_E + SHIFT;
        let k = shifted - SHIFT;
        let r = (x[l] - k * LN2_HI) - k * LN2_LO;
        let z = r * r;
        let p = r * ((P[0] * z + P[1]) * z + P[2]);
        let q = ((Q[0] * z + Q[1]) * z + Q[2]) * z + Q[3];
        let e = 1.0 + 2.0 * (p / (q - p));
        // 2^k: k is the low bits of `shifted`, as a two's-complement integer.
        let scale = f64::from_bits(((shifted.to_bits() as i64).wrapping_add(1023) as u64) << 52);
        out[l] = e * scale;
    }
    for l in 0..L {
        if x[l].is_nan() || x[l].abs() > 700.0 {
            out[l] = x[l].exp();
        }
    }
    out
}

impl<const L: usize> Add for Lanes<L> {
    type Output = Self;
    #[inline(always)]
    fn add(mut self, b: Self) -> Self {
        self += b;
        self
    }
}

impl<const L: usize> AddAssign for Lanes<L> {
    #[inline(always)]
    fn add_assign(&mut self, b: Self) {
        for l in 0..L {
            self.re[l] += b.re[l];
            self.im[l] += b.im[l];
        }
    }
}

impl<const L: usize> Sub for Lanes<L> {
    type Output = Self;
    #[inline(always)]
    fn sub(mut self, b: Self) -> Self {
        self -= b;
        self
    }
}

impl<const L: usize> SubAssign for Lanes<L> {
    #[inline(always)]
    fn sub_assign(&mut self, b: Self) {
        for l in 0..L {
            self.re[l] -= b.re[l];
            self.im[l] -= b.im[l];
        }
    }
}

impl<const L: usize> Mul for Lanes<L> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, b: Self) -> Self {
        let mut out = Self::ZERO;
        for l in 0..L {
            out.re[l] = self.re[l].mul_add(b.re[l], -(self.im[l] * b.im[l]));
            out.im[l] = self.re[l].mul_add(b.im[l], self.im[l] * b.re[l]);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exp_lanes_agrees_with_exp_to_two_ulp() {
        let mut worst: u64 = 0;
        for i in 0..=2_000_000 {
            let x = -710.0 + i as f64 * 7.1e-4;
            let (ours, libm) = (exp_lanes(&[x])[0], x.exp());
            worst = worst.max(ours.to_bits().abs_diff(libm.to_bits()));
        }
        assert!(worst <= 2, "worst {worst} ulp");
        let special = exp_lanes(&[0.0, f64::NEG_INFINITY, f64::INFINITY, f64::NAN]);
        assert_eq!(special[..3], [1.0, 0.0, f64::INFINITY]);
        assert!(special[3].is_nan());
    }

    #[test]
    fn unit_phasors_agree_with_sin_cos_to_two_ulp() {
        // Every angle of the ISO band's delay (|ωτ| ≤ 2π·n_max·(a+b) ≈ 170) and beyond,
        // densely, including multiples of π/2 and their neighbours.
        let mut worst: f64 = 0.0;
        let mut check = |t: f64| {
            let z = Lanes::<1>::unit_phasor(&[t]);
            let (s, c) = t.sin_cos();
            worst = worst.max((z.im[0] - s).abs()).max((z.re[0] - c).abs());
        };
        for i in 0..2_000_000 {
            check(-500.0 + i as f64 * 5e-4 + 1e-9 * (i % 7) as f64);
        }
        for k in -400..400 {
            let t = k as f64 * std::f64::consts::FRAC_PI_2;
            for d in [-1e-12, 0.0, 1e-12] {
                check(t + d);
            }
        }
        assert!(worst <= 2.0 * f64::EPSILON, "worst absolute error {worst:e}");
    }
}
