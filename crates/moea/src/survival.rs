//! NSGA-II's elitist (μ+λ) survival: keep the best N by non-domination rank under
//! constraint-domination, the last front admitted cut by crowding distance (Deb et al. 2002).

use crate::dominance::{crowding_distance, non_dominated_sort};
use crate::state::Individual;

/// Keeps the best `n` of `pop` by rank, then crowding distance (descending), ties broken by
/// position; sets rank and crowding; returns them in that order.
pub fn rank_and_crowding(pop: Vec<Individual>, n: usize) -> Vec<Individual> {
    let f: Vec<&[f64]> = pop.iter().map(|i| i.f.as_slice()).collect();
    let cv: Vec<f64> = pop.iter().map(|i| i.cv).collect();
    let fronts = non_dominated_sort(&f, &cv);
    let mut keep: Vec<(usize, usize, f64)> = Vec::with_capacity(n);
    for (rank, front) in fronts.iter().enumerate() {
        if keep.len() >= n {
            break;
        }
        let d = crowding_distance(&f, front);
        let mut members: Vec<(usize, usize, f64)> =
            front.iter().zip(d).map(|(&i, c)| (i, rank, c)).collect();
        if keep.len() + members.len() > n {
            members.sort_unstable_by(|a, b| b.2.total_cmp(&a.2).then(a.0.cmp(&b.0)));
            members.truncate(n - keep.len());
        }
        keep.extend(members);
    }
    keep.sort_unstable_by(|a, b| a.1.cmp(&b.1).then(b.2.total_cmp(&a.2)).then(a.0.cmp(&b.0)));
    take(pop, keep)
}

/// The individuals at the kept indices, in the kept order, with their rank and distance set.
pub(crate) fn take(pop: Vec<Individual>, keep: Vec<(usize, usize, f64)>) -> Vec<Individual> {
    let mut slots: Vec<Option<Individual>> = pop.into_iter().map(Some).collect();
    keep.into_iter()
        .map(|(i, rank, crowding)| {
            let mut ind = slots[i].take().expect("each index kept once");
            ind.rank = rank;
            ind.crowding = crowding;
            ind
        })
        .collect()
}
