//! Variation operators. Every operator keeps children inside the variable bounds.
//!
//! - SBX, simulated binary crossover with bounds (Deb & Agrawal 1995; Deb 2001), as in the
//!   reference implementations (pymoo, Deb's NSGA-II C code): each variable crosses with
//!   probability 1/2, the spread factor accounts for the distance to the nearer bound.
//! - Polynomial mutation with bounds (Deb & Goyal 1996), the same form.
//! - Arithmetic crossover `y1 = αx1 + (1−α)x2`, `y2 = αx2 + (1−α)x1`, α ~ U[0, 1] per gene.
//! - Gaussian mutation of `k` random genes with σ = scale·(upper − lower), clipped.

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

/// SBX of two parents into two children, each variable crossing with probability 1/2.
pub fn sbx<R: Rng>(
    p1: &[f64],
    p2: &[f64],
    bounds: &[(f64, f64)],
    eta: f64,
    rng: &mut R,
) -> (Vec<f64>, Vec<f64>) {
    let mut c1 = p1.to_vec();
    let mut c2 = p2.to_vec();
    for i in 0..p1.len() {
        let (lo, hi) = bounds[i];
        if rng.gen::<f64>() > 0.5 || (p1[i] - p2[i]).abs() <= 1e-14 || hi <= lo {
            continue;
        }
        let (y1, y2) = if p1[i] < p2[i] { (p1[i], p2[i]) } else { (p2[i], p1[i]) };
        let u: f64 = rng.gen();
        let spread = |beta: f64| {
            let alpha = 2.0 - beta.powf(-(eta + 1.0));
            if u <= 1.0 / alpha {
                (u * alpha).powf(1.0 / (eta + 1.0))
            } else {
                (1.0 / (2.0 - u * alpha)).powf(1.0 / (eta + 1.0))
            }
        };
        let dy = y2 - y1;
        let bq1 = spread(1.0 + 2.0 * (y1 - lo) / dy);
        let bq2 = spread(1.0 + 2.0 * (hi - y2) / dy);
        let mut a = (0.5 * ((y1 + y2) - bq1 * dy)).clamp(lo, hi);
        let mut b = (0.5 * ((y1 + y2) + bq2 * dy)).clamp(lo, hi);
        if rng.gen::<f64>() <= 0.5 {
            std::mem::swap(&mut a, &mut b);
        }
        c1[i] = a;
        c2[i] = b;
    }
    (c1, c2)
}

/// Polynomial mutation in place: each variable mutates with probability `prob`.
pub fn polynomial_mutation<R: Rng>(
    x: &mut [f64],
    bounds: &[(f64, f64)],
    prob: f64,
    eta: f64,
    rng: &mut R,
) {
    for i in 0..x.len() {
        let (lo, hi) = bounds[i];
        if rng.gen::<f64>() > prob || hi <= lo {
            continue;
        }
        let y = x[i];
        let d1 = (y - lo) / (hi - lo);
        let d2 = (hi - y) / (hi - lo);
        let u: f64 = rng.gen();
        let pow = 1.0 / (eta + 1.0);
        let dq = if u < 0.5 {
            let v = 2.0 * u + (1.0 - 2.0 * u) * (1.0 - d1).powf(eta + 1.0);
            v.powf(pow) - 1.0
        } else {
            let v = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * (1.0 - d2).powf(eta + 1.0);
            1.0 - v.powf(pow)
        };
        x[i] = (y + dq * (hi - lo)).clamp(lo, hi);
    }
}

/// Arithmetic crossover with α ~ U[0, 1] drawn per gene. Children of in-bound parents are
/// in bounds (convex combinations).
pub fn arithmetic_crossover<R: Rng>(p1: &[f64], p2: &[f64], rng: &mut R) -> (Vec<f64>, Vec<f64>) {
    let mut c1 = Vec::with_capacity(p1.len());
    let mut c2 = Vec::with_capacity(p1.len());
    for (a, b) in p1.iter().zip(p2) {
        let alpha: f64 = rng.gen();
        c1.push(alpha * a + (1.0 - alpha) * b);
        c2.push(alpha * b + (1.0 - alpha) * a);
    }
    (c1, c2)
}

/// Gaussian mutation of `genes` distinct random variables with σ = `scale`·(upper − lower),
/// clipped to the bounds.
pub fn gaussian_mutation<R: Rng>(
    x: &mut [f64],
    bounds: &[(f64, f64)],
    genes: usize,
    scale: f64,
    rng: &mut R,
) {
    let n = x.len();
    let chosen = rand::seq::index::sample(rng, n, genes.min(n));
    for i in chosen.iter() {
        let (lo, hi) = bounds[i];
        let z: f64 = StandardNormal.sample(rng);
        x[i] = (x[i] + scale * (hi - lo) * z).clamp(lo, hi);
    }
}
