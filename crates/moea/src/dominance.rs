//! Pareto dominance, constraint-domination, fast non-dominated sorting and crowding distance
//! (Deb, Pratap, Agarwal & Meyarivan, "A fast and elitist multiobjective genetic algorithm:
//! NSGA-II", IEEE TEC 6(2), 2002).

use std::cmp::Ordering;

/// Whether `a` Pareto-dominates `b` (minimisation): no worse in all, better in one.
#[inline]
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    let mut better = false;
    for (x, y) in a.iter().zip(b) {
        if x > y {
            return false;
        }
        if x < y {
            better = true;
        }
    }
    better
}

/// Constraint-domination (Deb 2000): a feasible design beats an infeasible one; of two
/// infeasible designs the one with less total violation wins; of two feasible ones, Pareto
/// dominance decides.
#[inline]
pub fn constrained_dominates(fa: &[f64], cva: f64, fb: &[f64], cvb: f64) -> bool {
    match (cva > 0.0, cvb > 0.0) {
        (false, true) => true,
        (true, false) => false,
        (true, true) => cva < cvb,
        (false, false) => dominates(fa, fb),
    }
}

/// Non-dominated fronts under constraint-domination: `fronts[0]` holds the indices of the
/// non-dominated points, `fronts[1]` those dominated only by front 0, … Equal points share
/// a front. Two objectives (with all points feasible) use an O(n log n) sweep; otherwise the
/// sequential-search variant of efficient non-dominated sorting (Zhang et al. 2015), which
/// gives the same fronts as Deb's fast sort.
pub fn non_dominated_sort<F: AsRef<[f64]>>(f: &[F], cv: &[f64]) -> Vec<Vec<usize>> {
    let n = f.len();
    if n == 0 {
        return Vec::new();
    }
    // Infeasible points form fronts of their own after all feasible ones, ordered by
    // violation (equal violations share a front).
    let (feasible, mut infeasible): (Vec<usize>, Vec<usize>) = (0..n).partition(|&i| cv[i] <= 0.0);
    let mut fronts =
        if f[0].as_ref().len() == 2 { sort_2d(f, &feasible) } else { sort_ens(f, &feasible) };
    infeasible.sort_unstable_by(|&a, &b| cv[a].total_cmp(&cv[b]).then(a.cmp(&b)));
    let mut k = 0;
    while k < infeasible.len() {
        let mut front = vec![infeasible[k]];
        while k + front.len() < infeasible.len()
            && cv[infeasible[k + front.len()]] == cv[infeasible[k]]
        {
            front.push(infeasible[k + front.len()]);
        }
        k += front.len();
        fronts.push(front);
    }
    fronts
}

/// The lexicographic order of two vectors by `f64::total_cmp` (a total order: NaN sorts
/// last, −0 before +0); a shorter prefix sorts first.
pub fn lexicographic(a: &[f64], b: &[f64]) -> Ordering {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.total_cmp(y))
        .find(|o| o.is_ne())
        .unwrap_or_else(|| a.len().cmp(&b.len()))
}

/// An integer whose order is `f64::total_cmp`'s (the IEEE 754 total order).
#[inline(always)]
fn total_key(x: f64) -> i64 {
    let b = x.to_bits() as i64;
    b ^ (((b >> 63) as u64) >> 1) as i64
}

/// Lexicographic order of the objective vectors (ties by index, for determinism): the
/// order of [`lexicographic`], on integer keys formed once per point.
fn lex_sorted<F: AsRef<[f64]>>(f: &[F], idx: &[usize]) -> Vec<usize> {
    let m = idx.first().map_or(0, |&i| f[i].as_ref().len());
    let mut keys: Vec<(usize, Vec<i64>)> = Vec::new();
    if m == 2 {
        let mut pairs: Vec<(i64, i64, usize)> = idx
            .iter()
            .map(|&i| {
                let v = f[i].as_ref();
                (total_key(v[0]), total_key(v[1]), i)
            })
            .collect();
        pairs.sort_unstable();
        return pairs.into_iter().map(|p| p.2).collect();
    }
    keys.extend(idx.iter().map(|&i| (i, f[i].as_ref().iter().map(|&v| total_key(v)).collect())));
    keys.sort_unstable_by(|a, b| a.1.cmp(&b.1).then(a.0.cmp(&b.0)));
    keys.into_iter().map(|k| k.0).collect()
}

/// Efficient non-dominated sort, sequential search: points in lexicographic order can only
/// be dominated by earlier ones; each goes to the first front with no member dominating it.
fn sort_ens<F: AsRef<[f64]>>(f: &[F], idx: &[usize]) -> Vec<Vec<usize>> {
    let mut fronts: Vec<Vec<usize>> = Vec::new();
    for p in lex_sorted(f, idx) {
        let k = fronts.iter().position(|front| {
            !front.iter().rev().any(|&q| dominates(f[q].as_ref(), f[p].as_ref()))
        });
        match k {
            Some(k) => fronts[k].push(p),
            None => fronts.push(vec![p]),
        }
    }
    fronts
}

/// Two objectives: in lexicographic order each front's last member has the front's smallest
/// f2, so p is dominated by front k iff that f2 is ≤ p's (strictly, or equal with a smaller
/// f1). Fronts' last f2 increase with k: binary search.
fn sort_2d<F: AsRef<[f64]>>(f: &[F], idx: &[usize]) -> Vec<Vec<usize>> {
    let order = lex_sorted(f, idx);
    // The last member of each front so far, and each point's front.
    let mut last: Vec<usize> = Vec::new();
    let mut rank = Vec::with_capacity(order.len());
    for &p in &order {
        // First front that does not dominate p (fronts dominate p as a prefix).
        let (mut lo, mut hi) = (0, last.len());
        while lo < hi {
            let mid = (lo + hi) / 2;
            if dominates(f[last[mid]].as_ref(), f[p].as_ref()) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        if lo == last.len() {
            last.push(p);
        } else {
            last[lo] = p;
        }
        rank.push(lo);
    }
    // The fronts, each allocated once at its size, members in lexicographic order.
    let mut sizes = vec![0usize; last.len()];
    for &r in &rank {
        sizes[r] += 1;
    }
    let mut fronts: Vec<Vec<usize>> = sizes.into_iter().map(Vec::with_capacity).collect();
    for (&p, &r) in order.iter().zip(&rank) {
        fronts[r].push(p);
    }
    fronts
}

/// Crowding distance of each member of one front (same order as `front`): the sum over
/// objectives of the normalised gap between its neighbours; boundary points get +∞.
pub fn crowding_distance<F: AsRef<[f64]>>(f: &[F], front: &[usize]) -> Vec<f64> {
    let n = front.len();
    let mut d = vec![0.0; n];
    if n <= 2 {
        return vec![f64::INFINITY; n];
    }
    let m = f[front[0]].as_ref().len();
    let mut order: Vec<usize> = (0..n).collect();
    let mut keyed: Vec<(i64, usize)> = Vec::with_capacity(n);
    for k in 0..m {
        keyed.clear();
        keyed.extend((0..n).map(|a| (total_key(f[front[a]].as_ref()[k]), a)));
        keyed.sort_unstable();
        for (o, &(_, a)) in order.iter_mut().zip(&keyed) {
            *o = a;
        }
        let at = |w: usize| f[front[order[w]]].as_ref()[k];
        let (lo, hi) = (at(0), at(n - 1));
        d[order[0]] = f64::INFINITY;
        d[order[n - 1]] = f64::INFINITY;
        let range = hi - lo;
        if range <= 0.0 {
            continue;
        }
        for w in 1..n - 1 {
            let gap = at(w + 1) - at(w - 1);
            d[order[w]] += gap / range;
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dominance_basics() {
        assert!(dominates(&[1.0, 2.0], &[1.0, 3.0]));
        assert!(!dominates(&[1.0, 2.0], &[1.0, 2.0]));
        assert!(!dominates(&[1.0, 3.0], &[2.0, 2.0]));
    }

    #[test]
    fn hand_sorted_fronts() {
        let f = vec![
            vec![1.0, 4.0],
            vec![2.0, 2.0],
            vec![4.0, 1.0],
            vec![3.0, 3.0],
            vec![4.0, 4.0],
            vec![2.0, 2.0],
        ];
        let fronts = non_dominated_sort(&f, &[0.0; 6]);
        let mut f0 = fronts[0].clone();
        f0.sort();
        assert_eq!(f0, vec![0, 1, 2, 5]);
        assert_eq!(fronts[1], vec![3]);
        assert_eq!(fronts[2], vec![4]);
    }
}
