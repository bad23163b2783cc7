//! Quality indicators of a set of objective vectors (minimisation): exact hypervolume,
//! generational distance (GD), inverted generational distance (IGD) and IGD+
//! (Ishibuchi et al. 2015).

/// Exact hypervolume dominated by `points` and bounded by `reference`. Points that do not
/// strictly dominate the reference contribute nothing. Two objectives: one sweep,
/// O(n log n). More: slicing along the last objective (Hypervolume by Slicing Objectives,
/// While et al. 2006), O(n^{m−1} log n), exact.
///
/// ```
/// let hv = moea::indicators::hypervolume(&[vec![1.0, 2.0], vec![2.0, 1.0]], &[3.0, 3.0]);
/// assert_eq!(hv, 3.0);
/// ```
pub fn hypervolume(points: &[Vec<f64>], reference: &[f64]) -> f64 {
    let inside: Vec<&[f64]> = points
        .iter()
        .map(|p| p.as_slice())
        .filter(|p| p.iter().zip(reference).all(|(a, r)| a < r))
        .collect();
    hv_rec(inside, reference)
}

fn hv_rec(mut pts: Vec<&[f64]>, r: &[f64]) -> f64 {
    let m = r.len();
    if pts.is_empty() {
        return 0.0;
    }
    match m {
        1 => r[0] - pts.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min),
        2 => {
            pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
            let mut hv = 0.0;
            let mut best = r[1];
            for p in pts {
                if p[1] < best {
                    hv += (r[0] - p[0]) * (best - p[1]);
                    best = p[1];
                }
            }
            hv
        }
        _ => {
            let last = m - 1;
            pts.sort_by(|a, b| a[last].total_cmp(&b[last]));
            let mut hv = 0.0;
            for i in 0..pts.len() {
                let top = if i + 1 < pts.len() { pts[i + 1][last] } else { r[last] };
                let depth = top - pts[i][last];
                if depth > 0.0 {
                    let slice: Vec<&[f64]> = pts[..=i].iter().map(|p| &p[..last]).collect();
                    hv += depth * hv_rec(slice, &r[..last]);
                }
            }
            hv
        }
    }
}

/// The hypervolume by Monte Carlo: the box from the points' componentwise minimum to
/// `reference` sampled at `samples` uniform points of a seeded stream, the dominated
/// fraction times the box's volume. Deterministic for a seed; relative standard error
/// `√((1−q)/(q·samples))` for a dominated fraction q (under 1 % at q ≥ 0.1 and 10⁵
/// samples). For four or more objectives, where the exact methods grow as n^{m−1}.
///
/// ```
/// let pts = vec![vec![0.5, 0.5, 0.5, 0.5]];
/// let hv = moea::indicators::hypervolume_estimate(&pts, &[1.0; 4], 20_000, 1);
/// // The box from the point to the reference is all dominated: exactly 0.5⁴.
/// assert!((hv - 0.0625).abs() < 1e-12);
/// ```
pub fn hypervolume_estimate(
    points: &[Vec<f64>],
    reference: &[f64],
    samples: usize,
    seed: u64,
) -> f64 {
    use rand::{Rng, SeedableRng};
    let inside: Vec<&[f64]> = points
        .iter()
        .map(|p| p.as_slice())
        .filter(|p| p.iter().zip(reference).all(|(a, r)| a < r))
        .collect();
    if inside.is_empty() || samples == 0 {
        return 0.0;
    }
    let m = reference.len();
    let lo: Vec<f64> =
        (0..m).map(|j| inside.iter().map(|p| p[j]).fold(f64::INFINITY, f64::min)).collect();
    let volume: f64 = (0..m).map(|j| reference[j] - lo[j]).product();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut x = vec![0.0; m];
    let mut hits = 0usize;
    for _ in 0..samples {
        for j in 0..m {
            x[j] = lo[j] + rng.gen::<f64>() * (reference[j] - lo[j]);
        }
        if inside.iter().any(|p| p.iter().zip(&x).all(|(a, b)| a <= b)) {
            hits += 1;
        }
    }
    volume * hits as f64 / samples as f64
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt()
}

fn mean_min(from: &[Vec<f64>], to: &[Vec<f64>], d: impl Fn(&[f64], &[f64]) -> f64) -> f64 {
    if from.is_empty() || to.is_empty() {
        return f64::INFINITY;
    }
    from.iter().map(|a| to.iter().map(|b| d(b, a)).fold(f64::INFINITY, f64::min)).sum::<f64>()
        / from.len() as f64
}

/// GD: mean distance from each point of `set` to its nearest point of `reference_front`.
pub fn gd(set: &[Vec<f64>], reference_front: &[Vec<f64>]) -> f64 {
    mean_min(set, reference_front, |b, a| distance(a, b))
}

/// IGD: mean distance from each point of `reference_front` to its nearest point of `set`.
pub fn igd(set: &[Vec<f64>], reference_front: &[Vec<f64>]) -> f64 {
    mean_min(reference_front, set, |b, a| distance(a, b))
}

/// IGD+: as IGD with the dominance-compliant distance `√Σ max(a_i − r_i, 0)²`.
pub fn igd_plus(set: &[Vec<f64>], reference_front: &[Vec<f64>]) -> f64 {
    mean_min(reference_front, set, |a, r| {
        a.iter().zip(r).map(|(x, y)| (x - y).max(0.0).powi(2)).sum::<f64>().sqrt()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed_hypervolumes() {
        // Staircase of three points in 2-D: 1·3 + 1·2 + 1·1 = 6 with reference (4, 4).
        let p = vec![vec![1.0, 3.0], vec![2.0, 2.0], vec![3.0, 1.0]];
        assert_eq!(hypervolume(&p, &[4.0, 4.0]), 6.0);
        // One point in 3-D is a box.
        assert_eq!(hypervolume(&[vec![1.0, 2.0, 3.0]], &[2.0, 4.0, 7.0]), 1.0 * 2.0 * 4.0);
        // Two boxes in 3-D: union = 8 + 8 − overlap 4 = 12.
        let q = vec![vec![0.0, 0.0, 2.0], vec![0.0, 2.0, 0.0]];
        assert_eq!(hypervolume(&q, &[2.0, 4.0, 4.0]), 16.0 + 16.0 - 8.0);
        // A point outside the reference box counts nothing.
        assert_eq!(hypervolume(&[vec![5.0, 0.0]], &[4.0, 4.0]), 0.0);
    }

    #[test]
    fn distances_on_a_known_pair() {
        let r = vec![vec![0.0, 1.0], vec![1.0, 0.0]];
        let a = vec![vec![0.0, 1.0]];
        assert_eq!(gd(&a, &r), 0.0);
        assert!((igd(&a, &r) - 2f64.sqrt() / 2.0).abs() < 1e-15);
        // IGD+ of a point dominated by the reference: only the excess counts.
        assert_eq!(igd_plus(&[vec![0.5, 1.5]], &[vec![0.0, 1.0]]), (0.25f64 + 0.25).sqrt());
    }
}
