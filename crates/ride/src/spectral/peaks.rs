//! Where a car's response spectra peak, estimated from the structure the frequency response
//! already found: each leaf (a wheel, the seat) on its own with the core held still, and the
//! core's modes on the leaves' springs in series (the static condensation of the leaves),
//! with the core's own mass block (inerters between the leaves and the core are left out of
//! the estimate but for their share of the leaves' own mass).
//! These place the quadrature's panel edges near the peaks; the adaptive quadrature does
//! not need them exact (docs/MODEL.md, "The integral and its error").

use nalgebra::{DMatrix, Matrix3, SymmetricEigen};

use crate::spectral::frf::{FrequencyResponse, MAX_CORE};

impl<const N: usize, const O: usize, const W: usize> FrequencyResponse<N, O, W> {
    /// Estimated peaks, `(f, ζ)` with f in Hz: per leaf `√(k/m)/2π` and `c/(2√(k m))`;
    /// per core mode, the undamped frequency and modal damping `φᵀCφ/(2ω)` of the core with
    /// the leaves condensed statically (`K_core − Σ β² g gᵀ/k_leaf`). `None` when the core
    /// was not condensed (more than three coordinates) or a stiffness is not positive.
    pub fn peaks(&self) -> Option<Vec<(f64, f64)>> {
        let nl = self.leaves;
        let nc = N - nl;
        if nc > MAX_CORE {
            return None;
        }
        let two_pi = 2.0 * std::f64::consts::PI;
        let mut out = Vec::with_capacity(N);
        for l in 0..nl {
            let (k, c, m) = (self.k[l][l], self.c[l][l], self.m[l]);
            if k.is_nan() || k <= 0.0 {
                return None;
            }
            out.push(((k / m).sqrt() / two_pi, c / (2.0 * (k * m).sqrt())));
        }
        // The core, mass-normalised, with the leaves condensed at ω = 0.
        let s: [f64; MAX_CORE] =
            std::array::from_fn(|a| if a < nc { 1.0 / self.m[nl + a].sqrt() } else { 0.0 });
        let mut kc = [[0.0; MAX_CORE]; MAX_CORE];
        let mut cc = [[0.0; MAX_CORE]; MAX_CORE];
        for a in 0..nc {
            for b in 0..nc {
                let mut k = self.k[nl + b][nl + a];
                for l in 0..nl {
                    let beta = self.link_scale[l].0;
                    k -= beta * beta * self.link_g[l][a] * self.link_g[l][b] / self.k[l][l];
                }
                kc[a][b] = k * s[a] * s[b];
                cc[a][b] = self.c[nl + b][nl + a] * s[a] * s[b];
            }
        }
        // With inerters between core coordinates the core's mass block is dense: normalise
        // by its Cholesky factor instead, `L⁻¹ X L⁻ᵀ` (the same eigenvalues as `M⁻¹X`).
        let core_mass = |a: usize, b: usize| self.mm[nl + b][nl + a];
        if (0..nc).any(|a| (0..nc).any(|b| a != b && core_mass(a, b) != 0.0)) {
            let raw = |x: &[[f64; MAX_CORE]; MAX_CORE]| {
                // Undo the diagonal scaling: X_ab = x_ab / (s_a s_b).
                DMatrix::from_fn(nc, nc, |a, b| x[a][b] / (s[a] * s[b]))
            };
            let chol = DMatrix::from_fn(nc, nc, core_mass).cholesky()?;
            let l = chol.l();
            let congruent = |x: DMatrix<f64>| {
                let y = l.solve_lower_triangular(&x)?;
                l.solve_lower_triangular(&y.transpose())
            };
            let (kd, cd) = (congruent(raw(&kc))?, congruent(raw(&cc))?);
            for a in 0..nc {
                for b in 0..nc {
                    kc[a][b] = kd[(a, b)];
                    cc[a][b] = cd[(a, b)];
                }
            }
        }
        // The undamped modes of the condensed core and their damping `φᵀCφ/(2ω)`.
        let mut push = |lambda: f64, v: &dyn Fn(usize) -> f64| {
            let w = lambda.sqrt();
            let mut vcv = 0.0;
            for a in 0..nc {
                for b in 0..nc {
                    vcv += v(a) * cc[a][b] * v(b);
                }
            }
            out.push((w / two_pi, vcv / (2.0 * w)));
            lambda > 0.0
        };
        let positive = if nc == 3 {
            let e = SymmetricEigen::new(Matrix3::from_fn(|i, j| kc[i][j]));
            (0..3).all(|m| push(e.eigenvalues[m], &|a| e.eigenvectors[(a, m)]))
        } else {
            let e = SymmetricEigen::new(DMatrix::from_fn(nc, nc, |i, j| kc[i][j]));
            (0..nc).all(|m| push(e.eigenvalues[m], &|a| e.eigenvectors[(a, m)]))
        };
        if !positive {
            return None;
        }
        Some(out)
    }
}
