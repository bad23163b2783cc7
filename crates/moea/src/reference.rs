//! Reference directions on the unit simplex for NSGA-III: Das and Dennis's structured
//! points (1998) and Deb and Jain's two-layer set for many objectives (2014, §V).
//!
//! With `p` divisions on each of `m` axes the points are every `w = k/p` with
//! non-negative integers `k` summing to `p`: `C(p+m−1, m−1)` of them, in lexicographic
//! order of `k` (descending first component), each summing to 1.

use crate::error::{invalid, MoeaError};

/// Most reference directions a set may have.
pub const MAX_DIRECTIONS: usize = 100_000;

/// `C(n, k)` in floating point (exact for the sizes used here).
fn binomial(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |acc, i| acc * (n - i) as f64 / (i + 1) as f64)
}

/// The number of Das–Dennis points of `m` objectives and `p` divisions.
///
/// ```
/// assert_eq!(moea::reference::das_dennis_count(3, 12), 91);
/// assert_eq!(moea::reference::das_dennis_count(5, 6), 210);
/// ```
pub fn das_dennis_count(m: usize, p: usize) -> usize {
    binomial(p + m - 1, m - 1).round() as usize
}

/// Das and Dennis's points: every `k/p` with integer `k ≥ 0`, `Σk = p`, in `m` dimensions.
pub fn das_dennis(m: usize, p: usize) -> Result<Vec<Vec<f64>>, MoeaError> {
    if m < 2 {
        return Err(invalid("objectives of the reference directions", m, "at least 2"));
    }
    if p < 1 {
        return Err(invalid("partitions", p, "at least 1"));
    }
    let count = binomial(p + m - 1, m - 1);
    if count > MAX_DIRECTIONS as f64 {
        return Err(invalid(
            "reference directions",
            format!("{count} ({m} objectives, {p} partitions)"),
            &format!("at most {MAX_DIRECTIONS}"),
        ));
    }
    let mut out = Vec::with_capacity(count as usize);
    let mut k = vec![0usize; m];
    fill(&mut out, &mut k, 0, p, p);
    Ok(out)
}

fn fill(out: &mut Vec<Vec<f64>>, k: &mut [usize], axis: usize, left: usize, p: usize) {
    let m = k.len();
    if axis == m - 1 {
        k[axis] = left;
        out.push(k.iter().map(|&v| v as f64 / p as f64).collect());
        return;
    }
    for v in (0..=left).rev() {
        k[axis] = v;
        fill(out, k, axis + 1, left - v, p);
    }
}

/// Deb and Jain's two layers: the outer Das–Dennis set of `p_outer` divisions and the inner
/// one of `p_inner` divisions shrunk towards the centre, `w ← (w + 1/m)/2`.
pub fn two_layer(m: usize, p_outer: usize, p_inner: usize) -> Result<Vec<Vec<f64>>, MoeaError> {
    let mut out = das_dennis(m, p_outer)?;
    let inner = das_dennis(m, p_inner)?;
    out.extend(inner.into_iter().map(|w| w.iter().map(|v| 0.5 * v + 0.5 / m as f64).collect()));
    Ok(out)
}

/// Deb and Jain's sets by number of objectives (their Table I): 3 → p = 12 (91), 5 → 6 (210),
/// 8 → two layers (3, 2) (156), 10 → (3, 2) (275), 15 → (2, 1) (135); otherwise one layer
/// with the most divisions that stay within about 300 directions (two layers (2, 1) from 11
/// objectives on, where one layer of p ≥ m would be far larger).
pub fn default_directions(m: usize) -> Result<Vec<Vec<f64>>, MoeaError> {
    match m {
        2 => das_dennis(2, 99),
        3 => das_dennis(3, 12),
        4 => das_dennis(4, 8),
        5 => das_dennis(5, 6),
        6 => das_dennis(6, 5),
        7 => das_dennis(7, 4),
        8..=10 => two_layer(m, 3, 2),
        _ => two_layer(m, 2, 1),
    }
}

/// The population Deb and Jain use for `h` directions: the smallest multiple of 4 above or
/// at `h` (92 for 91).
pub fn population_for(h: usize) -> usize {
    h.div_ceil(4) * 4
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_and_sums() {
        for (m, p, n) in [(2, 4, 5), (3, 12, 91), (5, 6, 210), (8, 3, 120), (10, 3, 220)] {
            let d = das_dennis(m, p).unwrap();
            assert_eq!(d.len(), n, "m = {m}, p = {p}");
            assert_eq!(das_dennis_count(m, p), n);
            for w in &d {
                assert_eq!(w.len(), m);
                assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
                assert!(w.iter().all(|&v| (0.0..=1.0).contains(&v)));
            }
            // All distinct.
            let mut keys: Vec<Vec<i64>> = d
                .iter()
                .map(|w| w.iter().map(|v| (v * p as f64).round() as i64).collect())
                .collect();
            keys.sort();
            keys.dedup();
            assert_eq!(keys.len(), n);
        }
        assert_eq!(two_layer(8, 3, 2).unwrap().len(), 156);
        assert_eq!(two_layer(10, 3, 2).unwrap().len(), 275);
        assert_eq!(two_layer(15, 2, 1).unwrap().len(), 135);
        for w in two_layer(8, 3, 2).unwrap() {
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
        assert_eq!(population_for(91), 92);
        assert_eq!(population_for(210), 212);
        assert_eq!(population_for(156), 156);
    }

    #[test]
    fn bad_sizes_are_refused() {
        assert!(das_dennis(1, 3).is_err());
        assert!(das_dennis(3, 0).is_err());
        assert!(das_dennis(20, 30).is_err());
    }
}
