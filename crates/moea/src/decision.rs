//! Picking designs on a front: the extremes, the knee (largest distance to the hyperplane
//! through the normalised extremes) and the point closest to the normalised utopia point.

use serde::{Deserialize, Serialize};

use crate::dominance::lexicographic;

/// How to pick the trade-off point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum KneeMethod {
    /// The point farthest below the hyperplane through the normalised extremes (for two
    /// objectives, the line through X and Y).
    Distance,
    /// The point closest to the normalised utopia point (0, …, 0).
    Utopia,
}

/// Index of the best point of each objective (ties: lexicographically by the others).
pub fn extremes(front: &[Vec<f64>]) -> Vec<usize> {
    let m = front.first().map_or(0, |p| p.len());
    (0..m)
        .map(|k| {
            (0..front.len())
                .min_by(|&a, &b| {
                    front[a][k].total_cmp(&front[b][k]).then_with(|| {
                        let key = |i: usize| {
                            (0..m).filter(|&j| j != k).map(|j| front[i][j]).collect::<Vec<_>>()
                        };
                        lexicographic(&key(a), &key(b))
                    })
                })
                .expect("non-empty front")
        })
        .collect()
}

/// The smallest and the largest value of each of the `m` objectives over `points`.
pub(crate) fn extent<P: AsRef<[f64]>>(points: &[P], m: usize) -> (Vec<f64>, Vec<f64>) {
    let column = |k: usize| points.iter().map(move |p| p.as_ref()[k]);
    let lo = (0..m).map(|k| column(k).fold(f64::INFINITY, f64::min)).collect();
    let hi = (0..m).map(|k| column(k).fold(f64::NEG_INFINITY, f64::max)).collect();
    (lo, hi)
}

/// The front scaled to [0, 1] per objective (min → 0, max → 1; a constant objective → 0).
pub fn normalise(front: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let m = front.first().map_or(0, |p| p.len());
    let (lo, hi) = extent(front, m);
    front
        .iter()
        .map(|p| {
            (0..m)
                .map(|k| if hi[k] > lo[k] { (p[k] - lo[k]) / (hi[k] - lo[k]) } else { 0.0 })
                .collect()
        })
        .collect()
}

/// The trade-off point by `method`; `None` for an empty front.
pub fn knee(front: &[Vec<f64>], method: KneeMethod) -> Option<usize> {
    if front.is_empty() {
        return None;
    }
    let z = normalise(front);
    let best = |score: &dyn Fn(&[f64]) -> f64| {
        (0..z.len()).max_by(|&a, &b| score(&z[a]).total_cmp(&score(&z[b])).then(b.cmp(&a)))
    };
    match method {
        KneeMethod::Utopia => best(&|p| -p.iter().map(|v| v * v).sum::<f64>()),
        KneeMethod::Distance => {
            let m = z[0].len();
            let ext: Vec<Vec<f64>> = extremes(front).iter().map(|&i| z[i].clone()).collect();
            // Hyperplane n·p = 1 through the extremes; fall back to Σp = 1 if degenerate.
            let normal = solve(ext, vec![1.0; m], 1e-12).unwrap_or_else(|| vec![1.0; m]);
            let norm = normal.iter().map(|v| v * v).sum::<f64>().sqrt();
            best(&|p| (1.0 - normal.iter().zip(p).map(|(a, b)| a * b).sum::<f64>()) / norm)
        }
    }
}

/// Solves `A x = b` by Gaussian elimination with partial pivoting (A given by rows);
/// `None` if a pivot is zero or smaller than `min_pivot` in magnitude.
pub(crate) fn solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>, min_pivot: f64) -> Option<Vec<f64>> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if a[p][c] == 0.0 || a[p][c].abs() < min_pivot {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..n {
            let f = a[r][c] / a[c][c];
            for k in c..n {
                a[r][k] -= f * a[c][k];
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for c in (0..n).rev() {
        let s: f64 = (c + 1..n).map(|k| a[c][k] * x[k]).sum();
        x[c] = (b[c] - s) / a[c][c];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knee_of_a_convex_front_is_its_bend() {
        // f2 = 1/f1 on [0.2, 5]: symmetric, knee at (1, 1).
        let front: Vec<Vec<f64>> = (0..=48)
            .map(|i| {
                let f1 = 0.2 * (25f64).powf(i as f64 / 48.0);
                vec![f1, 1.0 / f1]
            })
            .collect();
        let k = knee(&front, KneeMethod::Distance).unwrap();
        assert!((front[k][0] - 1.0).abs() < 0.07, "{:?}", front[k]);
        assert_eq!(extremes(&front), vec![0, 48]);
        // Normalised, the utopia point is closest to the same bend here.
        let u = knee(&front, KneeMethod::Utopia).unwrap();
        assert!(u.abs_diff(k) <= 3, "utopia {u} vs distance {k}");
    }

    #[test]
    fn three_objective_knee_is_below_the_plane() {
        let front = vec![
            vec![1.0, 0.0, 0.0],
            vec![0.0, 1.0, 0.0],
            vec![0.0, 0.0, 1.0],
            vec![0.2, 0.2, 0.2],
            vec![0.4, 0.4, 0.3],
        ];
        assert_eq!(knee(&front, KneeMethod::Distance), Some(3));
    }
}
