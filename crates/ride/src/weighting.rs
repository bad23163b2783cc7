//! The frequency weightings of ISO 2631-1 (Annex A): Wk for vertical seat acceleration,
//! We for rotational (pitch, roll) acceleration, as the products of band-limiting,
//! acceleration–velocity transition and upward-step filters of SPEC §7.
//!
//! ```
//! use ride::spectral::Weighting;
//! // ISO 2631-1 Table 3 gives |Wk| = 1.054 at 6.3 Hz.
//! assert!((Weighting::Wk.magnitude(6.3) - 1.054).abs() < 0.005);
//! ```

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// An ISO 2631-1 frequency weighting.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Weighting {
    /// Vertical acceleration at the seat (z-axis, health, comfort, perception).
    Wk,
    /// Rotational acceleration (rx, ry, rz), comfort.
    We,
}

/// The parameters of one weighting: f1..f6 in Hz and the quality factors (SPEC §7 table).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Filters {
    f1: f64,
    f2: f64,
    f3: f64,
    f4: f64,
    q4: f64,
    /// f5, Q5, f6, Q6 of the upward step (Wk only).
    step: Option<(f64, f64, f64, f64)>,
}

/// `|H(j2πf)|²` of a weighting from its second-order sections, computed once
/// ([`Weighting::power_form`]): per frequency, plain arithmetic with no set-up, also in the
/// lanes of a vector register ([`PowerForm::lanes`], the same bits per lane).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerForm {
    sections: [Section; 4],
    n: usize,
}

impl PowerForm {
    /// `|H(j2πf)|²` at frequency `f` (Hz).
    #[inline(always)]
    pub fn at(&self, f: f64) -> f64 {
        self.lanes(&[f])[0]
    }

    /// The poles of the weighting, as natural frequency (Hz) and damping ratio each: its
    /// sections' denominators `s² + a₁ s + a₀`.
    pub fn poles(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.sections[..self.n].iter().filter(|s| s.a[0] > 0.0).map(|s| {
            let w0 = s.a[0].sqrt();
            (w0 / (2.0 * std::f64::consts::PI), s.a[1] / (2.0 * w0))
        })
    }

    /// [`PowerForm::at`] at `L` frequencies at once.
    #[inline(always)]
    pub fn lanes<const L: usize>(&self, f: &[f64; L]) -> [f64; L] {
        let w = f.map(|f| 2.0 * std::f64::consts::PI * f);
        let w2 = w.map(|w| w * w);
        let mut p = [1.0; L];
        for s in &self.sections[..self.n] {
            for l in 0..L {
                let (nr, ni) = ((-s.b[2]).mul_add(w2[l], s.b[0]), s.b[1] * w[l]);
                let (dr, di) = (s.a[0] - w2[l], s.a[1] * w[l]);
                let (num, den) = (nr.mul_add(nr, ni * ni), dr.mul_add(dr, di * di));
                p[l] *= num / den;
            }
        }
        p
    }
}

impl Weighting {
    fn filters(self) -> Filters {
        match self {
            Weighting::Wk => Filters {
                f1: 0.4,
                f2: 100.0,
                f3: 12.5,
                f4: 12.5,
                q4: 0.63,
                step: Some((2.37, 0.91, 3.35, 0.91)),
            },
            Weighting::We => Filters { f1: 0.4, f2: 100.0, f3: 1.0, f4: 1.0, q4: 0.63, step: None },
        }
    }

    /// `H(j2πf)`, the weighting's complex gain at frequency `f` (Hz).
    pub fn response(self, f: f64) -> Complex64 {
        let p = self.filters();
        let w = |fi: f64| 2.0 * std::f64::consts::PI * fi;
        let s = Complex64::new(0.0, w(f));
        let one = Complex64::new(1.0, 0.0);
        let sqrt2 = std::f64::consts::SQRT_2;
        let (w1, w2, w3, w4) = (w(p.f1), w(p.f2), w(p.f3), w(p.f4));
        // H_h = 1/(1 + √2 ω1/s + (ω1/s)²), written as s²/(s² + √2 ω1 s + ω1²) (finite at 0).
        let hh = s * s / (s * s + s * (sqrt2 * w1) + w1 * w1);
        let hl = one / (one + s * (sqrt2 / w2) + (s / w2) * (s / w2));
        let ht = (one + s / w3) / (one + s / (p.q4 * w4) + (s / w4) * (s / w4));
        let hs = match p.step {
            Some((f5, q5, f6, q6)) => {
                let (w5, w6) = (w(f5), w(f6));
                (w5 / w6).powi(2) * (one + s / (q5 * w5) + (s / w5) * (s / w5))
                    / (one + s / (q6 * w6) + (s / w6) * (s / w6))
            }
            None => one,
        };
        hh * hl * ht * hs
    }

    /// `|H(j2πf)|`.
    pub fn magnitude(self, f: f64) -> f64 {
        self.response(f).norm()
    }

    /// `|H(j2πf)|²` in real arithmetic, from the second-order sections (the cheap form the
    /// stochastic metrics use at every frequency).
    #[inline(always)]
    pub fn power(self, f: f64) -> f64 {
        self.power_form().at(f)
    }

    /// The weighting's sections prepared once, for [`PowerForm::at`] at many frequencies.
    pub fn power_form(self) -> PowerForm {
        let (sections, n) = self.sections();
        PowerForm { sections, n }
    }

    /// The weighting as second-order sections `(b0 + b1 s + b2 s²)/(a0 + a1 s + s²)`.
    fn sections(self) -> ([Section; 4], usize) {
        let p = self.filters();
        let w = |fi: f64| 2.0 * std::f64::consts::PI * fi;
        let sqrt2 = std::f64::consts::SQRT_2;
        let (w1, w2, w3, w4) = (w(p.f1), w(p.f2), w(p.f3), w(p.f4));
        let mut out = [
            // High-pass: s² / (s² + √2 ω1 s + ω1²).
            Section { b: [0.0, 0.0, 1.0], a: [w1 * w1, sqrt2 * w1] },
            // Low-pass: ω2² / (s² + √2 ω2 s + ω2²).
            Section { b: [w2 * w2, 0.0, 0.0], a: [w2 * w2, sqrt2 * w2] },
            // Transition: ω4² (1 + s/ω3) / (s² + ω4/Q4 s + ω4²).
            Section { b: [w4 * w4, w4 * w4 / w3, 0.0], a: [w4 * w4, w4 / p.q4] },
            Section { b: [1.0, 0.0, 0.0], a: [1.0, 0.0] },
        ];
        match p.step {
            Some((f5, q5, f6, q6)) => {
                let (w5, w6) = (w(f5), w(f6));
                // (ω5/ω6)² (1 + s/(Q5ω5) + s²/ω5²)/(1 + s/(Q6ω6) + s²/ω6²)
                //   = (s² + ω5/Q5 s + ω5²)/(s² + ω6/Q6 s + ω6²).
                out[3] = Section { b: [w5 * w5, w5 / q5, 1.0], a: [w6 * w6, w6 / q6] };
                (out, 4)
            }
            None => (out, 3),
        }
    }

    /// The weighting as a continuous-time state-space filter `ż = A z + b u`,
    /// `y = c·z + d u` (the cascade of its second-order sections): the exact weighted
    /// signal of any input, used to add it to a simulation's state.
    pub fn state_space(self) -> FilterStateSpace {
        let (sections, n) = self.sections();
        FilterStateSpace::cascade(&sections[..n])
    }
}

/// One second-order section `(b0 + b1 s + b2 s²)/(a0 + a1 s + s²)`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Section {
    b: [f64; 3],
    a: [f64; 2],
}

/// A single-input single-output continuous-time filter `ż = A z + b u`, `y = c·z + d u`.
#[derive(Debug, Clone, PartialEq)]
pub struct FilterStateSpace {
    /// State matrix, row-major.
    pub a: Vec<Vec<f64>>,
    /// Input vector.
    pub b: Vec<f64>,
    /// Output row.
    pub c: Vec<f64>,
    /// Feedthrough.
    pub d: f64,
}

impl FilterStateSpace {
    /// The series connection of second-order sections, each in controllable canonical form
    /// (states z, ż of the section's denominator).
    fn cascade(sections: &[Section]) -> Self {
        let n = 2 * sections.len();
        let mut a = vec![vec![0.0; n]; n];
        let mut b = vec![0.0; n];
        // The input of section k is the output of section k−1: y_{k−1} = c_{k−1}·z + d_{k−1} u_{k−1}.
        // Track the input of the current section as a row over states plus a multiple of u.
        let mut in_row = vec![0.0; n];
        let mut in_d = 1.0;
        let mut out_row = vec![0.0; n];
        let mut out_d = 0.0;
        for (k, s) in sections.iter().enumerate() {
            let (i, j) = (2 * k, 2 * k + 1);
            // x1' = x2; x2' = −a0 x1 − a1 x2 + v, with v the section's input.
            a[i][j] = 1.0;
            a[j][i] = -s.a[0];
            a[j][j] = -s.a[1];
            for m in 0..n {
                a[j][m] += in_row[m];
            }
            b[j] += in_d;
            // y = b0 x1 + b1 x2 + b2 x2' = (b0 − b2 a0) x1 + (b1 − b2 a1) x2 + b2 v.
            let mut row = vec![0.0; n];
            row[i] = s.b[0] - s.b[2] * s.a[0];
            row[j] = s.b[1] - s.b[2] * s.a[1];
            for m in 0..n {
                row[m] += s.b[2] * in_row[m];
            }
            let d = s.b[2] * in_d;
            out_row.clone_from(&row);
            out_d = d;
            in_row = row;
            in_d = d;
        }
        Self { a, b, c: out_row, d: out_d }
    }

    /// `H(jω) = c (jωI − A)⁻¹ b + d` (for tests).
    pub fn response(&self, f: f64) -> Complex64 {
        let n = self.b.len();
        let s = Complex64::new(0.0, 2.0 * std::f64::consts::PI * f);
        let m = nalgebra::DMatrix::from_fn(n, n, |i, j| {
            let diag = if i == j { s } else { Complex64::new(0.0, 0.0) };
            diag - self.a[i][j]
        });
        let rhs = nalgebra::DVector::from_fn(n, |i, _| Complex64::new(self.b[i], 0.0));
        let x = m.lu().solve(&rhs).expect("the filter's poles are off the axis");
        (0..n).map(|i| x[i] * self.c[i]).sum::<Complex64>() + self.d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ISO 2631-1:1997 Table 3 (Wk) and Table 4 (We) at the tabulated frequencies.
    #[test]
    fn magnitudes_match_the_standard_tables() {
        let f = [0.5, 1.0, 2.0, 4.0, 6.3, 8.0, 10.0, 16.0, 31.5, 80.0];
        let wk = [0.418, 0.482, 0.531, 0.967, 1.054, 1.036, 0.988, 0.769, 0.405, 0.132];
        for (fi, want) in f.iter().zip(wk) {
            let got = Weighting::Wk.magnitude(*fi);
            assert!((got - want).abs() / want < 0.005, "Wk({fi} Hz) = {got}, table {want}");
        }
        // We by its magnitude written out in real arithmetic (f1 = 0.4, f2 = 100, f3 = f4 =
        // 1 Hz, Q4 = 0.63): |H_h|² = f⁴/((f1² − f²)² + 2f1²f²), |H_l|² = f2⁴/((f2² − f²)² +
        // 2f2²f²), |H_t|² = (1 + f²/f3²)/((1 − f²/f4²)² + f²/(Q4 f4)²).
        for f in [0.2f64, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 31.5, 80.0] {
            let (f1, f2, f3, f4, q4) = (0.4f64, 100.0f64, 1.0f64, 1.0f64, 0.63f64);
            let f2_ = f * f;
            let hh = f2_ * f2_ / ((f1 * f1 - f2_).powi(2) + 2.0 * f1 * f1 * f2_);
            let hl = f2.powi(4) / ((f2 * f2 - f2_).powi(2) + 2.0 * f2 * f2 * f2_);
            let ht = (1.0 + f2_ / (f3 * f3))
                / ((1.0 - f2_ / (f4 * f4)).powi(2) + f2_ / (q4 * f4).powi(2));
            let want = (hh * hl * ht).sqrt();
            let got = Weighting::We.magnitude(f);
            assert!((got - want).abs() <= 1e-12 * want, "We({f} Hz) = {got}, {want}");
        }
        // Above its transition We falls as 1/f: |We(16 Hz)| ≈ 1/16 within H_l's droop.
        assert!((Weighting::We.magnitude(16.0) * 16.0 - 1.0).abs() < 0.03);
    }

    #[test]
    fn the_state_space_filter_and_the_power_have_the_same_response() {
        for w in [Weighting::Wk, Weighting::We] {
            let ss = w.state_space();
            for f in [0.1, 0.5, 2.0, 7.3, 30.0, 150.0] {
                let p = w.power(f);
                assert!((p / w.response(f).norm_sqr() - 1.0).abs() < 1e-12, "{w:?} {f} Hz");
                let (a, b) = (w.response(f), ss.response(f));
                assert!(
                    (a - b).norm() <= 1e-12 * a.norm().max(1e-6),
                    "{w:?} at {f} Hz: {a} vs {b}"
                );
            }
        }
    }
}
