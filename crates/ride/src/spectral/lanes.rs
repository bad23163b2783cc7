//! `L` complex numbers side by side (structure of arrays), so that the same complex
//! arithmetic at `L` frequencies runs in the lanes of one vector register: the form in
//! which the frequency response is evaluated for quadrature.

use std::ops::{Add, AddAssign, Mul, Sub, SubAssign};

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

    /// `|z|²` per lane.
    #[inline(always)]
    pub fn norm_sqr(&self) -> [f64; L] {
        let mut out = [0.0; L];
        for l in 0..L {
            out[l] = self.re[l] * self.re[l] + self.im[l] * self.im[l];
        }
        out
    }

    /// `1/z` per lane.
    #[inline(always)]
    pub fn inv(&self) -> Self {
        let mut out = Self::ZERO;
        for l in 0..L {
            let n = self.re[l] * self.re[l] + self.im[l] * self.im[l];
            out.re[l] = self.re[l] / n;
            out.im[l] = -self.im[l] / n;
        }
        out
    }

    /// `Re(a · b̄)` per lane.
    #[inline(always)]
    pub fn dot_conj_re(&self, b: &Self) -> [f64; L] {
        let mut out = [0.0; L];
        for l in 0..L {
            out[l] = self.re[l] * b.re[l] + self.im[l] * b.im[l];
        }
        out
    }

    /// `self += c·z` for a real `c`.
    #[inline(always)]
    pub fn add_scaled(&mut self, z: &Self, c: f64) {
        for l in 0..L {
            self.re[l] += z.re[l] * c;
            self.im[l] += z.im[l] * c;
        }
    }

    /// Whether every lane is zero.
    #[inline(always)]
    pub fn is_zero(&self) -> bool {
        (0..L).all(|l| self.re[l] == 0.0 && self.im[l] == 0.0)
    }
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
            out.re[l] = self.re[l] * b.re[l] - self.im[l] * b.im[l];
            out.im[l] = self.re[l] * b.im[l] + self.im[l] * b.re[l];
        }
        out
    }
}
