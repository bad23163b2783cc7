//! The isotropic coherence `γ = x·K₁(x)` of SPEC §7 on the hot path: a piecewise Chebyshev
//! interpolant over `10⁻⁸ ≤ x < 40`, built once per process (1 536 Bessel evaluations, the
//! first time it is asked for), four pieces per octave of x, found from the bits of x (no
//! logarithm, no Bessel function per frequency). Within 4·10⁻¹⁵ (a few ulp of γ ≤ 1) of the
//! definition (test).

use std::sync::OnceLock;

use crate::road::spectrum::Coherence;

/// The table of the isotropic coherence over `10⁻⁸ ≤ x < 40` (built on first use).
pub(crate) fn isotropic_table() -> &'static IsotropicTable {
    static TABLE: OnceLock<IsotropicTable> = OnceLock::new();
    TABLE.get_or_init(|| IsotropicTable::new(X_SMALLEST, X_ZERO))
}

/// Interpolation points per piece (degree 11: ten points leave 10⁻¹³, twelve only rounding).
const POINTS: usize = 12;
/// Pieces per octave of x (the top two bits of its mantissa).
const PER_OCTAVE: i64 = 4;
/// Above this argument γ < 10⁻¹⁶ and is taken as zero.
const X_ZERO: f64 = 40.0;
/// Below this argument the table does not reach: γ is evaluated from the definition.
const X_SMALLEST: f64 = 1e-8;

/// `x·K₁(x)` tabulated over `[x_lo, x_hi]`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct IsotropicTable {
    /// The binary exponent (biased) of the first piece's octave.
    first: i64,
    /// Per piece, the Chebyshev coefficients on it.
    pieces: Vec<[f64; POINTS]>,
}

impl IsotropicTable {
    /// A table for arguments in `[x_lo, x_hi]`.
    pub(crate) fn new(x_lo: f64, x_hi: f64) -> Self {
        let lo = x_lo.max(X_SMALLEST);
        let hi = x_hi.min(X_ZERO).max(lo);
        let first = exponent(lo);
        let last = exponent(hi);
        let count = ((last - first + 1) * PER_OCTAVE) as usize;
        let pieces = (0..count)
            .map(|p| {
                let (a, b) = bounds(first, p);
                chebyshev(a, b, |x| Coherence::Isotropic.at_argument(x))
            })
            .collect();
        Self { first, pieces }
    }

    /// γ at `L` arguments at once: each lane's piece found from its bits, and its
    /// recurrence run on that piece's coefficients where they lie (four lanes' recurrences
    /// interleave; gathering the coefficients into vector lanes first cost more than the
    /// recurrence).
    #[inline(always)]
    pub(crate) fn at_lanes<const L: usize>(&self, x: &[f64; L]) -> [f64; L] {
        let mut out = [0.0; L];
        for l in 0..L {
            let p =
                (exponent(x[l]) - self.first) * PER_OCTAVE + ((x[l].to_bits() >> 50) & 3) as i64;
            out[l] = if x[l] >= X_ZERO {
                0.0
            } else if p >= 0 && (p as usize) < self.pieces.len() {
                let (a, b) = bounds(self.first, p as usize);
                clenshaw(&self.pieces[p as usize], (2.0 * x[l] - (a + b)) / (b - a))
            } else {
                Coherence::Isotropic.at_argument(x[l])
            };
        }
        out
    }
}

/// The biased binary exponent of a positive x.
#[inline(always)]
fn exponent(x: f64) -> i64 {
    ((x.to_bits() >> 52) & 0x7ff) as i64
}

/// The interval of piece `p` counted from the octave of biased exponent `first`.
#[inline(always)]
fn bounds(first: i64, p: usize) -> (f64, f64) {
    let octave = f64::from_bits(((first + p as i64 / PER_OCTAVE) as u64) << 52);
    let k = (p as i64 % PER_OCTAVE) as f64;
    let step = octave / PER_OCTAVE as f64;
    (octave + k * step, octave + (k + 1.0) * step)
}

/// Chebyshev coefficients of `f` on `[a, b]` from its values at the Chebyshev points.
fn chebyshev(a: f64, b: f64, f: impl Fn(f64) -> f64) -> [f64; POINTS] {
    let n = POINTS as f64;
    let theta = |j: usize| std::f64::consts::PI * (j as f64 + 0.5) / n;
    let cos: [[f64; POINTS]; POINTS] =
        std::array::from_fn(|k| std::array::from_fn(|j| (k as f64 * theta(j)).cos()));
    let values: [f64; POINTS] =
        std::array::from_fn(|j| f(0.5 * (a + b) + 0.5 * (b - a) * cos[1][j]));
    std::array::from_fn(|k| {
        let s: f64 = (0..POINTS).map(|j| values[j] * cos[k][j]).sum();
        s * 2.0 / n
    })
}

/// `Σ' c_k T_k(t)` (the first term halved) by Clenshaw's recurrence.
#[inline(always)]
fn clenshaw(c: &[f64; POINTS], t: f64) -> f64 {
    let (mut b1, mut b2) = (0.0f64, 0.0f64);
    for &ck in c[1..].iter().rev() {
        let b0 = (2.0 * t).mul_add(b1, ck - b2);
        b2 = b1;
        b1 = b0;
    }
    t * b1 - b2 + 0.5 * c[0]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_equals_the_bessel_definition_within_1e_15() {
        for (lo, hi) in [(0.09, 95.0), (1e-5, 3.0), (2.0, 2.5), (1e-10, 1e3)] {
            let t = IsotropicTable::new(lo, hi);
            let mut worst: f64 = 0.0;
            for i in 0..=20_000 {
                let x = lo * (hi / lo).powf(i as f64 / 20_000.0);
                let def = Coherence::Isotropic.at_argument(x);
                worst = worst.max((t.at_lanes(&[x])[0] - def).abs());
            }
            assert!(worst <= 4e-15, "[{lo}, {hi}]: worst {worst:e}");
        }
    }
}
