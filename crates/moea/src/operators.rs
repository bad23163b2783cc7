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

/// The powers `x^n` and roots `x^(1/n)` of one distribution index `n = η + 1`, decided once
/// per operator call: by repeated multiplication when n is a whole number of moderate size
/// and by square roots when it is a power of two (SBX's default η_c = 15 makes n = 16), else
/// as `e^{±ln x / n}`. Within a few ulps of `powf` at a fraction of its cost; the operators
/// draw random numbers, so the last ulps carry no meaning.
#[derive(Clone, Copy)]
struct Index {
    n: f64,
    whole: Option<u32>,
    square_roots: Option<u32>,
}

impl Index {
    fn new(n: f64) -> Self {
        let w = n as u32;
        let whole = (w as f64 == n && (1..=64).contains(&w)).then_some(w);
        Self {
            n,
            whole,
            square_roots: whole.filter(|w| w.is_power_of_two()).map(|w| w.trailing_zeros()),
        }
    }

    /// `x^n`.
    #[inline(always)]
    fn power(self, x: f64) -> f64 {
        match self.whole {
            Some(w) if w.is_power_of_two() => (0..w.trailing_zeros()).fold(x, |r, _| r * r),
            Some(w) => {
                // Exponentiation by squaring.
                let (mut result, mut base, mut e) = (1.0, x, w);
                while e > 0 {
                    if e & 1 == 1 {
                        result *= base;
                    }
                    base *= base;
                    e >>= 1;
                }
                result
            }
            None => (self.n * x.ln()).exp(),
        }
    }

    /// `x^(1/n)`.
    #[inline(always)]
    fn root(self, x: f64) -> f64 {
        match self.square_roots {
            Some(k) => (0..k).fold(x, |r, _| r.sqrt()),
            None => (x.ln() / self.n).exp(),
        }
    }
}

/// Fair coins drawn 64 at a time from one random word (the same distribution as a draw per
/// coin, at a 64th of the random numbers).
struct Coins {
    bits: u64,
    left: u32,
}

impl Coins {
    fn new() -> Self {
        Self { bits: 0, left: 0 }
    }

    /// Heads with probability exactly 1/2.
    #[inline(always)]
    fn flip<R: Rng>(&mut self, rng: &mut R) -> bool {
        if self.left == 0 {
            self.bits = rng.next_u64();
            self.left = 64;
        }
        let heads = self.bits & 1 == 1;
        self.bits >>= 1;
        self.left -= 1;
        heads
    }
}

/// SBX of two parents into two children, each variable crossing with probability 1/2 (and
/// the children swapping places with probability 1/2, as in pymoo).
pub fn sbx<R: Rng>(
    p1: &[f64],
    p2: &[f64],
    bounds: &[(f64, f64)],
    eta: f64,
    rng: &mut R,
) -> (Vec<f64>, Vec<f64>) {
    let mut c1 = p1.to_vec();
    let mut c2 = p2.to_vec();
    let index = Index::new(eta + 1.0);
    let mut coins = Coins::new();
    for ((v1, v2), &(lo, hi)) in c1.iter_mut().zip(c2.iter_mut()).zip(bounds) {
        let (x1, x2) = (*v1, *v2);
        if coins.flip(rng) || (x1 - x2).abs() <= 1e-14 || hi <= lo {
            continue;
        }
        let (y1, y2) = if x1 < x2 { (x1, x2) } else { (x2, x1) };
        let u: f64 = rng.gen();
        let spread = |beta: f64| {
            let alpha = 2.0 - 1.0 / index.power(beta);
            if u <= 1.0 / alpha {
                index.root(u * alpha)
            } else {
                index.root(1.0 / (2.0 - u * alpha))
            }
        };
        let dy = y2 - y1;
        let bq1 = spread(1.0 + 2.0 * (y1 - lo) / dy);
        let bq2 = spread(1.0 + 2.0 * (hi - y2) / dy);
        let mut a = (0.5 * ((y1 + y2) - bq1 * dy)).clamp(lo, hi);
        let mut b = (0.5 * ((y1 + y2) + bq2 * dy)).clamp(lo, hi);
        if coins.flip(rng) {
            std::mem::swap(&mut a, &mut b);
        }
        *v1 = a;
        *v2 = b;
    }
    (c1, c2)
}

/// Polynomial mutation in place: each variable mutates with probability `prob`, independently.
/// The mutated variables are found by geometric skips (one random number per mutation, not
/// one per variable), the same distribution as a coin per variable.
pub fn polynomial_mutation<R: Rng>(
    x: &mut [f64],
    bounds: &[(f64, f64)],
    prob: f64,
    eta: f64,
    rng: &mut R,
) {
    if prob <= 0.0 {
        return;
    }
    let index = Index::new(eta + 1.0);
    let log_keep = (1.0 - prob).ln();
    let n = x.len();
    // Variables passed over before the next mutated one: floor(ln U / ln(1 − p)).
    let skip = |rng: &mut R| -> usize {
        if prob >= 1.0 {
            return 0;
        }
        let u: f64 = 1.0 - rng.gen::<f64>();
        let k = (u.ln() / log_keep).floor();
        if k < n as f64 {
            k as usize
        } else {
            n
        }
    };
    let mut i = skip(rng);
    while i < n {
        let (lo, hi) = bounds[i];
        if hi > lo {
            let y = x[i];
            let d1 = (y - lo) / (hi - lo);
            let d2 = (hi - y) / (hi - lo);
            let u: f64 = rng.gen();
            let dq = if u < 0.5 {
                let v = 2.0 * u + (1.0 - 2.0 * u) * index.power(1.0 - d1);
                index.root(v) - 1.0
            } else {
                let v = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * index.power(1.0 - d2);
                1.0 - index.root(v)
            };
            x[i] = (y + dq * (hi - lo)).clamp(lo, hi);
        }
        i = i.saturating_add(1).saturating_add(skip(rng));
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
