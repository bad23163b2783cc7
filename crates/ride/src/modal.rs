//! Modal analysis: natural frequencies, damping ratios and labels of a mechanism's modes.
//!
//! The eigenvalues λ of the state matrix A come in conjugate pairs `−ζω_n ± iω_n√(1−ζ²)`;
//! each pair is one mode with natural frequency `ω_n = |λ|` and damping ratio `ζ = −Re λ/|λ|`
//! (an overdamped mode is a pair of real eigenvalues, `ω_n = √(λ1λ2)`). The eigenvector of
//! each mode comes from one step of inverse iteration, and the mode is labelled by the
//! coordinate that holds the largest share of its modal kinetic energy `m_j |q_j|²`,
//! assigned one-to-one (largest shares first).

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::elements::Mechanism;
use crate::error::RideError;

/// One mode of vibration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mode {
    /// The label of its dominant coordinate, e.g. `heave` or `wheel hop FR`.
    pub label: String,
    /// Undamped-equivalent natural frequency ω_n/2π, Hz.
    pub natural_frequency: f64,
    /// Damped frequency ω_d/2π, Hz (0 if overdamped).
    pub damped_frequency: f64,
    /// Damping ratio ζ.
    pub damping_ratio: f64,
    /// Share of the modal kinetic energy in each coordinate (sums to 1).
    pub participation: Vec<f64>,
}

/// Labels of the full car's coordinates as mode names, in coordinate order.
pub const FULL_CAR_MODE_LABELS: [&str; 8] = [
    "heave",
    "pitch",
    "roll",
    "wheel hop FR",
    "wheel hop FL",
    "wheel hop RR",
    "wheel hop RL",
    "seat",
];

/// The modes of a mechanism, sorted by natural frequency; `labels[j]` names coordinate j.
pub fn modes(mech: &Mechanism, labels: &[&str]) -> Result<Vec<Mode>, RideError> {
    mech.validate()?;
    let n = mech.dof();
    if labels.len() != n {
        return Err(RideError::InvalidModel(format!(
            "{} labels for {n} coordinates",
            labels.len()
        )));
    }
    let a = mech.state_space().a;
    let eig = a.clone().complex_eigenvalues();
    let mut complex: Vec<Complex64> = eig.iter().copied().filter(|l| l.im > 0.0).collect();
    let mut real: Vec<f64> = eig.iter().filter(|l| l.im == 0.0).map(|l| l.re).collect();
    real.sort_by(f64::total_cmp);
    if !real.len().is_multiple_of(2) || complex.len() + real.len() / 2 != n {
        return Err(RideError::InvalidModel(format!(
            "unexpected spectrum: {} complex pairs and {} real eigenvalues for {n} coordinates",
            complex.len(),
            real.len()
        )));
    }
    complex.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
    let masses: Vec<f64> = mech.coordinates.iter().map(|c| c.inertia).collect();
    let mut raw: Vec<(f64, f64, f64, Vec<f64>)> = Vec::with_capacity(n);
    for l in complex {
        let share = energy_shares(&a, l, &masses);
        raw.push((l.norm(), l.im, -l.re / l.norm(), share));
    }
    for pair in real.chunks(2) {
        let (l1, l2) = (pair[0], pair[1]);
        let wn = (l1 * l2).sqrt();
        let share = energy_shares(&a, Complex64::new(l2, 0.0), &masses);
        raw.push((wn, 0.0, -(l1 + l2) / (2.0 * wn), share));
    }
    // One-to-one labels: the largest energy shares claim their coordinate first.
    let mut claims: Vec<(f64, usize, usize)> = raw
        .iter()
        .enumerate()
        .flat_map(|(m, r)| r.3.iter().enumerate().map(move |(j, &s)| (s, m, j)))
        .collect();
    claims.sort_by(|x, y| y.0.total_cmp(&x.0));
    let mut label_of = vec![None; raw.len()];
    let mut taken = vec![false; n];
    for (_, m, j) in claims {
        if label_of[m].is_none() && !taken[j] {
            label_of[m] = Some(j);
            taken[j] = true;
        }
    }
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut out: Vec<Mode> = raw
        .into_iter()
        .zip(label_of)
        .map(|((wn, wd, zeta, share), j)| Mode {
            label: labels[j.expect("every mode gets a coordinate")].to_string(),
            natural_frequency: wn / two_pi,
            damped_frequency: wd / two_pi,
            damping_ratio: zeta,
            participation: share,
        })
        .collect();
    out.sort_by(|x, y| x.natural_frequency.total_cmp(&y.natural_frequency));
    Ok(out)
}

/// Kinetic-energy shares of the coordinates in the eigenvector of eigenvalue `l`.
fn energy_shares(a: &DMatrix<f64>, l: Complex64, masses: &[f64]) -> Vec<f64> {
    let n2 = a.nrows();
    let shift = l * (1.0 + 1e-9) + Complex64::new(1e-12, 0.0);
    let m = DMatrix::from_fn(n2, n2, |i, j| {
        Complex64::new(a[(i, j)], 0.0) - if i == j { shift } else { Complex64::new(0.0, 0.0) }
    });
    let lu = m.lu();
    // Two steps of inverse iteration from a generic start vector.
    let mut v = DVector::from_fn(n2, |i, _| Complex64::new(1.0 + 0.1 * i as f64, 0.3));
    for _ in 0..2 {
        v = lu.solve(&v).unwrap_or(v.clone());
        let norm = v.norm();
        if norm > 0.0 {
            v /= Complex64::new(norm, 0.0);
        }
    }
    let n = n2 / 2;
    let e: Vec<f64> = (0..n).map(|j| masses[j] * v[j].norm_sqr()).collect();
    let total: f64 = e.iter().sum();
    e.into_iter().map(|x| x / total).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::{half_car, quarter_car, HalfCarParams};

    fn quarter_closed_form(ms: f64, mu: f64, k: f64, kt: f64) -> (f64, f64) {
        // ω⁴ − ω²(k/ms + (k+kt)/mu) + k kt/(ms mu) = 0
        let b = k / ms + (k + kt) / mu;
        let c = k * kt / (ms * mu);
        let d = (b * b - 4.0 * c).sqrt();
        let two_pi = 2.0 * std::f64::consts::PI;
        (((b - d) / 2.0).sqrt() / two_pi, ((b + d) / 2.0).sqrt() / two_pi)
    }

    #[test]
    fn quarter_car_matches_closed_form() {
        let (ms, mu, k, kt) = (540.0, 42.5, 24_000.0, 200_000.0);
        let modes = modes(&quarter_car(ms, mu, k, 0.0, kt), &["body", "wheel"]).unwrap();
        let (f1, f2) = quarter_closed_form(ms, mu, k, kt);
        assert_eq!(modes[0].label, "body");
        assert_eq!(modes[1].label, "wheel");
        assert!((modes[0].natural_frequency - f1).abs() < 1e-9 * f1);
        assert!((modes[1].natural_frequency - f2).abs() < 1e-9 * f2);
        assert!(modes.iter().all(|m| m.damping_ratio.abs() < 1e-9));
    }

    #[test]
    fn damped_quarter_car_matches_characteristic_polynomial() {
        // det(λ²M + λC + K) = 0 for every eigenvalue: check via the damped frequency.
        let (ms, mu, k, c, kt) = (400.0, 40.0, 20_000.0, 1500.0, 180_000.0);
        for m in modes(&quarter_car(ms, mu, k, c, kt), &["body", "wheel"]).unwrap() {
            let wn = 2.0 * std::f64::consts::PI * m.natural_frequency;
            let l =
                Complex64::new(-m.damping_ratio * wn, wn * (1.0 - m.damping_ratio.powi(2)).sqrt());
            let p11 = l * l * ms + l * c + k;
            let p22 = l * l * mu + l * c + k + kt;
            let p12 = -(l * c + k);
            let det = p11 * p22 - p12 * p12;
            assert!(det.norm() < 1e-6 * (k * kt), "det = {det}");
        }
    }

    #[test]
    fn half_car_matches_closed_form_when_heave_and_pitch_decouple() {
        // Symmetric car (a = b, equal corners): heave is a quarter car of half the body on
        // each corner, pitch is I θ̈ + 2k a²θ − 2k a w = 0, mu ẅ + (k + kt) w − k a θ = 0 for
        // the antisymmetric wheel motion w = (zf − zr)/2.
        let p = HalfCarParams {
            ms: 1200.0,
            iy: 1500.0,
            a: 1.3,
            b: 1.3,
            mu: [45.0, 45.0],
            k: [30_000.0, 30_000.0],
            c: [0.0, 0.0],
            kt: 190_000.0,
        };
        let labels = ["heave", "pitch", "wheel front", "wheel rear"];
        let got: Vec<f64> =
            modes(&half_car(&p), &labels).unwrap().iter().map(|m| m.natural_frequency).collect();
        let (h1, h2) = quarter_closed_form(p.ms / 2.0, p.mu[0], p.k[0], p.kt);
        // Pitch: ω⁴ − ω²(2ka²/I + (k+kt)/mu) + (2ka²(k+kt) − 2k²a²)/(I mu) = 0
        let (k, a, kt, i, mu) = (p.k[0], p.a, p.kt, p.iy, p.mu[0]);
        let bb = 2.0 * k * a * a / i + (k + kt) / mu;
        let cc = (2.0 * k * a * a * (k + kt) - 2.0 * k * k * a * a) / (i * mu);
        let d = (bb * bb - 4.0 * cc).sqrt();
        let two_pi = 2.0 * std::f64::consts::PI;
        let (p1, p2) = (((bb - d) / 2.0).sqrt() / two_pi, ((bb + d) / 2.0).sqrt() / two_pi);
        let mut want = vec![h1, h2, p1, p2];
        want.sort_by(f64::total_cmp);
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() < 1e-9 * w, "got {got:?}, want {want:?}");
        }
    }
}
