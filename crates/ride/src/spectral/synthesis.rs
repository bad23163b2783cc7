//! Synthetic random roads (SPEC §7): a seeded pair of tracks by the sum of sinusoids over
//! the band, with exactly the PSD and coherence of a [`RoadSpectrum`].
//!
//! Component k has spatial frequency `n_k` (evenly spaced in `ln n` over the band, at the
//! centre of a cell of width `Δn_k`), amplitude `A_k = √(2·G_d(n_k)·Δn_k)` and phase φ_k;
//! the left track is `Σ A_k cos(2π n_k s + φ_k)`, the right track
//! `Σ A_k [γ_k cos(2π n_k s + φ_k) + √(1−γ_k²) cos(2π n_k s + ψ_k)]` with ψ_k independent,
//! so that each track has PSD G_d and their coherence is γ. All phases come from one
//! `ChaCha8Rng` stream in a fixed order: a seed gives the same profile, bit for bit, on any
//! machine and thread count.

use std::f64::consts::PI;

use rand::Rng;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::error::{in_range, shown, RideError};
use crate::road::spectrum::RoadSpectrum;

/// How a synthetic profile is laid out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SynthesisOptions {
    /// Length of the profile, m.
    pub length: f64,
    /// Distance between points, m (at most half the shortest wavelength, 1/(2 n_max)).
    pub spacing: f64,
    /// Seed of the phases.
    pub seed: u64,
    /// Sinusoids per decade of spatial frequency.
    pub per_decade: usize,
}

impl Default for SynthesisOptions {
    fn default() -> Self {
        Self { length: 1000.0, spacing: 0.05, seed: 1, per_decade: 500 }
    }
}

/// Most points a synthetic profile may have.
pub const MAX_POINTS: usize = 10_000_000;

/// Most point-by-sinusoid terms a synthetic profile may sum (about 10 s of work).
pub const MAX_TERMS: f64 = 1e10;

/// The lengths a synthetic profile may have, m.
pub const LENGTH_RANGE: (f64, f64) = (1e-3, 1e6);

/// The smallest spacing of a synthetic profile's points, m (the largest is 1/(2 n_max)).
pub const MIN_SPACING: f64 = 1e-5;

/// The numbers of sinusoids per decade a synthetic profile may have.
pub const PER_DECADE_RANGE: (usize, usize) = (1, 100_000);

/// A synthetic pair of tracks: `(distance, left, right)` per point, m.
pub fn synthesize(
    spectrum: &RoadSpectrum,
    track_width: f64,
    opts: &SynthesisOptions,
) -> Result<Vec<(f64, f64, f64)>, RideError> {
    spectrum.validate()?;
    in_range("length", opts.length, LENGTH_RANGE.0, LENGTH_RANGE.1, "m")?;
    let (n_min, n_max) = spectrum.band;
    in_range("spacing", opts.spacing, MIN_SPACING, 0.5 / n_max, "m (at most 1/(2 n_max))")?;
    let points = (opts.length / opts.spacing).floor() as usize + 1;
    if points > MAX_POINTS {
        return Err(RideError::WorkBudget {
            what: "profile points",
            limit: MAX_POINTS,
            cause: format!(
                "a length of {} m at a spacing of {} m",
                shown(opts.length),
                shown(opts.spacing)
            ),
        });
    }
    if !(PER_DECADE_RANGE.0..=PER_DECADE_RANGE.1).contains(&opts.per_decade) {
        return Err(RideError::InvalidParameter {
            name: "per_decade".into(),
            value: opts.per_decade as f64,
            expected: format!(
                "{} to {} sinusoids per decade",
                PER_DECADE_RANGE.0, PER_DECADE_RANGE.1
            ),
        });
    }
    let decades = (n_max / n_min).log10();
    let count = ((decades * opts.per_decade as f64).ceil() as usize).max(1);
    if points as f64 * count as f64 > MAX_TERMS {
        return Err(RideError::WorkBudget {
            what: "terms (points × sinusoids)",
            limit: MAX_TERMS as usize,
            cause: format!(
                "{points} points × {count} sinusoids ({} per decade over {} decades)",
                opts.per_decade,
                shown(decades)
            ),
        });
    }
    let h = (n_max / n_min).ln() / count as f64;
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
    let mut left = vec![0.0; points];
    let mut right = vec![0.0; points];
    for k in 0..count {
        let (a, b) = (n_min * (k as f64 * h).exp(), n_min * ((k + 1) as f64 * h).exp());
        let n = (a * b).sqrt();
        let amp = (2.0 * spectrum.gd(n) * (b - a)).sqrt();
        let gamma = spectrum.coherence.at(n, track_width).clamp(-1.0, 1.0);
        let phi: f64 = rng.gen_range(0.0..2.0 * PI);
        let psi: f64 = rng.gen_range(0.0..2.0 * PI);
        let rest = (1.0 - gamma * gamma).max(0.0).sqrt();
        // cos(2π n s_j + φ) by a rotating phasor, re-anchored every 1024 points.
        let step = 2.0 * PI * n * opts.spacing;
        let (ds, dc) = step.sin_cos();
        let mut j = 0;
        while j < points {
            let end = (j + 1024).min(points);
            let theta = step * j as f64;
            let (mut s1, mut c1) = (theta + phi).sin_cos();
            let (mut s2, mut c2) = (theta + psi).sin_cos();
            for i in j..end {
                left[i] += amp * c1;
                right[i] += amp * (gamma * c1 + rest * c2);
                (c1, s1) = (c1 * dc - s1 * ds, s1 * dc + c1 * ds);
                (c2, s2) = (c2 * dc - s2 * ds, s2 * dc + c2 * ds);
            }
            j = end;
        }
    }
    Ok((0..points).map(|i| (i as f64 * opts.spacing, left[i], right[i])).collect())
}
