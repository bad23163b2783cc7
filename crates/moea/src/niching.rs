//! NSGA-III's survival (Deb & Jain, IEEE TEC 18(4), 2014, §IV): fronts under
//! constraint-domination until the one that does not fit, then members of that front chosen
//! by *niching* on reference directions of the normalised objective space.
//!
//! - **Normalisation** ([`Normalization`]): the ideal point z* (the smallest value of each
//!   objective seen so far) and, per axis, the extreme point minimising the achievement
//!   scalarising function `max_j (f_j − z*_j)/w_j` with `w = e_i` (other weights 10⁻⁶),
//!   kept across generations. The hyperplane through the extremes cuts the axes at the
//!   intercepts `a_i`; the nadir estimate is `z* + a`, capped by the worst value seen. When
//!   the extremes do not span a hyperplane (singular, or an intercept ≤ 10⁻⁶) the worst
//!   point of the first front is used instead (the intercept fallback); a nadir coordinate
//!   within 10⁻⁶ of the ideal takes the population's worst. These are the details of the
//!   reference implementation (pymoo 0.6's `ReferenceDirectionSurvival` and
//!   `HyperplaneNormalization`), followed as it runs.
//! - **Association**: each member goes to the reference line (through the origin of the
//!   normalised space) nearest it in perpendicular distance.
//! - **Niching**: repeatedly, among the directions that still have unselected members of the
//!   last front, take those with the fewest members already kept (ρ), in random order;
//!   each adds its nearest member if ρ = 0, else a random one.
//!
//! Only feasible members shape the normalisation; infeasible ones follow all feasible ones,
//! by violation (their fronts under constraint-domination). All randomness comes from the
//! run's stream.

use rand::seq::SliceRandom;
use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::decision::{extent, solve};
use crate::dominance::non_dominated_sort;
use crate::state::Individual;
use crate::survival::take;

/// The normalisation memory of a run: ideal point, worst point, extreme points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Normalization {
    /// The smallest value of each objective among feasible members seen so far.
    pub ideal: Vec<f64>,
    /// The largest value of each objective among feasible members seen so far.
    pub worst: Vec<f64>,
    /// The extreme point of each axis (rows), once there is one.
    pub extremes: Option<Vec<Vec<f64>>>,
}

impl Normalization {
    /// Memory of `m` objectives with nothing seen yet.
    pub fn new(m: usize) -> Self {
        Self { ideal: vec![f64::INFINITY; m], worst: vec![f64::NEG_INFINITY; m], extremes: None }
    }

    /// Takes in the feasible objective vectors `f` (first front: `first`) and returns the
    /// ideal and nadir points to normalise with.
    pub fn update(&mut self, f: &[&[f64]], first: &[usize]) -> (Vec<f64>, Vec<f64>) {
        let m = self.ideal.len();
        for p in f {
            for j in 0..m {
                self.ideal[j] = self.ideal[j].min(p[j]);
                self.worst[j] = self.worst[j].max(p[j]);
            }
        }
        // Extreme points among the previous extremes and the first front.
        let mut candidates: Vec<Vec<f64>> = self.extremes.clone().unwrap_or_default();
        candidates.extend(first.iter().map(|&i| f[i].to_vec()));
        let ideal = self.ideal.clone();
        let asf = |p: &[f64], axis: usize| -> f64 {
            (0..m)
                .map(|j| {
                    let d = p[j] - ideal[j];
                    let d = if d < 1e-3 { 0.0 } else { d };
                    d * if j == axis { 1.0 } else { 1e6 }
                })
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let extremes: Vec<Vec<f64>> = (0..m)
            .map(|axis| {
                let best = (0..candidates.len())
                    .min_by(|&a, &b| {
                        asf(&candidates[a], axis).total_cmp(&asf(&candidates[b], axis))
                    })
                    .expect("a non-empty first front");
                candidates[best].clone()
            })
            .collect();
        let worst_of = |ids: &mut dyn Iterator<Item = usize>| -> Vec<f64> {
            let mut w = vec![f64::NEG_INFINITY; m];
            for i in ids {
                for j in 0..m {
                    w[j] = w[j].max(f[i][j]);
                }
            }
            w
        };
        let worst_front = worst_of(&mut first.iter().copied());
        let worst_population = worst_of(&mut (0..f.len()));
        let shifted: Vec<Vec<f64>> =
            extremes.iter().map(|e| (0..m).map(|j| e[j] - ideal[j]).collect()).collect();
        let plane =
            solve(shifted.clone(), vec![1.0; m], 0.0).filter(|x| x.iter().all(|v| v.is_finite()));
        let mut nadir = match plane {
            Some(plane) => {
                let intercepts: Vec<f64> = plane.iter().map(|v| 1.0 / v).collect();
                let consistent = shifted.iter().all(|row| {
                    let s: f64 = row.iter().zip(&plane).map(|(a, b)| a * b).sum();
                    (s - 1.0).abs() <= 1e-8 + 1e-5
                });
                if consistent && intercepts.iter().all(|&a| a > 1e-6 && a.is_finite()) {
                    (0..m).map(|j| (ideal[j] + intercepts[j]).min(self.worst[j])).collect()
                } else {
                    worst_front
                }
            }
            None => worst_front,
        };
        for j in 0..m {
            if nadir[j] - ideal[j] <= 1e-6 {
                nadir[j] = worst_population[j];
            }
        }
        self.extremes = Some(extremes);
        (ideal, nadir)
    }
}

/// Each point's nearest reference line and its perpendicular distance, in the space
/// normalised by `ideal` and `nadir`.
pub fn associate(
    f: &[&[f64]],
    directions: &[Vec<f64>],
    ideal: &[f64],
    nadir: &[f64],
) -> Vec<(usize, f64)> {
    let m = ideal.len();
    let denom: Vec<f64> = (0..m)
        .map(|j| if nadir[j] - ideal[j] == 0.0 { 1e-12 } else { nadir[j] - ideal[j] })
        .collect();
    let norms: Vec<f64> = directions.iter().map(|u| u.iter().map(|v| v * v).sum()).collect();
    f.iter()
        .map(|p| {
            let z: Vec<f64> = (0..m).map(|j| (p[j] - ideal[j]) / denom[j]).collect();
            let zz: f64 = z.iter().map(|v| v * v).sum();
            let mut best = (0, f64::INFINITY);
            for (k, u) in directions.iter().enumerate() {
                let dot: f64 = z.iter().zip(u).map(|(a, b)| a * b).sum();
                let d2 = (zz - dot * dot / norms[k]).max(0.0);
                if d2 < best.1 {
                    best = (k, d2);
                }
            }
            (best.0, best.1.sqrt())
        })
        .collect()
}

/// Chooses `n` of the last front's members (`niche`, `distance` per member) given the
/// niche counts of the members already kept.
pub fn niching(
    n: usize,
    niche_count: &mut [usize],
    niche: &[usize],
    distance: &[f64],
    rng: &mut impl Rng,
) -> Vec<usize> {
    let mut available = vec![true; niche.len()];
    let mut chosen = Vec::with_capacity(n);
    while chosen.len() < n {
        let mut open: Vec<usize> =
            (0..niche.len()).filter(|&i| available[i]).map(|i| niche[i]).collect();
        open.sort_unstable();
        open.dedup();
        let least = open.iter().map(|&j| niche_count[j]).min().expect("members left");
        let mut next: Vec<usize> = open.into_iter().filter(|&j| niche_count[j] == least).collect();
        next.shuffle(rng);
        next.truncate(n - chosen.len());
        for j in next {
            let mut members: Vec<usize> =
                (0..niche.len()).filter(|&i| available[i] && niche[i] == j).collect();
            members.shuffle(rng);
            let pick = if niche_count[j] == 0 {
                *members
                    .iter()
                    .min_by(|&&a, &&b| distance[a].total_cmp(&distance[b]))
                    .expect("a member of the niche")
            } else {
                members[0]
            };
            available[pick] = false;
            chosen.push(pick);
            niche_count[j] += 1;
        }
    }
    chosen
}

/// Keeps `n` of `pop` by constrained fronts and niching on `directions`; sets each member's
/// rank and (in `crowding`) its distance to its reference line.
pub fn reference_survival(
    pop: Vec<Individual>,
    n: usize,
    directions: &[Vec<f64>],
    norm: &mut Normalization,
    rng: &mut impl Rng,
) -> Vec<Individual> {
    let f: Vec<&[f64]> = pop.iter().map(|i| i.f.as_slice()).collect();
    let cv: Vec<f64> = pop.iter().map(|i| i.cv).collect();
    let fronts = non_dominated_sort(&f, &cv);
    let feasible: Vec<usize> = (0..pop.len()).filter(|&i| cv[i] <= 0.0).collect();
    let (ideal, nadir) = if feasible.is_empty() {
        // Nothing feasible: normalise by the population itself, remembering nothing.
        extent(&f, norm.ideal.len())
    } else {
        let ff: Vec<&[f64]> = feasible.iter().map(|&i| f[i]).collect();
        // The first front is feasible whenever anything is (constraint-domination).
        let position: Vec<usize> = fronts[0]
            .iter()
            .map(|i| feasible.binary_search(i).expect("the first front is feasible"))
            .collect();
        norm.update(&ff, &position)
    };
    // Fronts until the one that does not fit.
    let mut kept: Vec<usize> = Vec::with_capacity(n);
    let mut last: &[usize] = &[];
    let mut rank_of = vec![usize::MAX; pop.len()];
    for (r, front) in fronts.iter().enumerate() {
        for &i in front {
            rank_of[i] = r;
        }
        if kept.len() + front.len() <= n {
            kept.extend_from_slice(front);
            if kept.len() == n {
                break;
            }
        } else {
            last = front;
            break;
        }
    }
    let considered: Vec<usize> = kept.iter().chain(last).copied().collect();
    let cf: Vec<&[f64]> = considered.iter().map(|&i| f[i]).collect();
    let assoc = associate(&cf, directions, &ideal, &nadir);
    // Positions in `considered`: every kept member, then the picks of the last front.
    let mut chosen: Vec<usize> = (0..kept.len()).collect();
    if !last.is_empty() {
        let mut count = vec![0usize; directions.len()];
        for a in &assoc[..kept.len()] {
            count[a.0] += 1;
        }
        let niche: Vec<usize> = assoc[kept.len()..].iter().map(|a| a.0).collect();
        let dist: Vec<f64> = assoc[kept.len()..].iter().map(|a| a.1).collect();
        let picks = niching(n - kept.len(), &mut count, &niche, &dist, rng);
        chosen.extend(picks.into_iter().map(|k| kept.len() + k));
    }
    let keep: Vec<(usize, usize, f64)> =
        chosen.into_iter().map(|p| (considered[p], rank_of[considered[p]], assoc[p].1)).collect();
    take(pop, keep)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn normalisation_of_a_hand_made_front_finds_its_intercepts() {
        // Points on the plane f1/2 + f2/4 + f3/5 = 1 shifted by the ideal (1, 1, 1): the
        // extremes are the axis points, the intercepts 2, 4, 5, the nadir (3, 5, 6).
        let pts: Vec<Vec<f64>> = vec![
            vec![3.0, 1.0, 1.0],
            vec![1.0, 5.0, 1.0],
            vec![1.0, 1.0, 6.0],
            vec![2.0, 3.0, 1.0],
            vec![1.5, 2.0, 3.5],
        ];
        let f: Vec<&[f64]> = pts.iter().map(Vec::as_slice).collect();
        let mut norm = Normalization::new(3);
        let (ideal, nadir) = norm.update(&f, &[0, 1, 2, 3, 4]);
        assert_eq!(ideal, vec![1.0, 1.0, 1.0]);
        for (a, b) in nadir.iter().zip([3.0, 5.0, 6.0]) {
            assert!((a - b).abs() < 1e-12, "{nadir:?}");
        }
        assert_eq!(norm.extremes.as_ref().unwrap()[1], vec![1.0, 5.0, 1.0]);
    }

    #[test]
    fn degenerate_extremes_fall_back_to_the_worst_of_the_front() {
        // All points on a line: the extremes cannot span a plane. The dominated fourth
        // point is the population's worst, not the front's.
        let pts: Vec<Vec<f64>> = vec![
            vec![0.0, 2.0, 2.0],
            vec![1.0, 1.0, 1.0],
            vec![2.0, 0.0, 0.0],
            vec![3.0, 2.5, 2.5],
        ];
        let f: Vec<&[f64]> = pts.iter().map(Vec::as_slice).collect();
        let (ideal, nadir) = Normalization::new(3).update(&f, &[0, 1, 2]);
        assert_eq!(ideal, vec![0.0, 0.0, 0.0]);
        assert_eq!(nadir, vec![2.0, 2.0, 2.0]);
    }

    #[test]
    fn association_picks_the_nearest_line() {
        let dirs = vec![vec![1.0, 0.0], vec![0.5, 0.5], vec![0.0, 1.0]];
        let pts: Vec<Vec<f64>> = vec![vec![0.9, 0.1], vec![0.4, 0.45], vec![0.0, 0.3]];
        let f: Vec<&[f64]> = pts.iter().map(Vec::as_slice).collect();
        let a = associate(&f, &dirs, &[0.0, 0.0], &[1.0, 1.0]);
        assert_eq!(a.iter().map(|x| x.0).collect::<Vec<_>>(), vec![0, 1, 2]);
        assert!((a[0].1 - 0.1).abs() < 1e-12);
        assert!((a[1].1 - 0.05 / 2f64.sqrt()).abs() < 1e-12);
        assert!(a[2].1.abs() < 1e-12);
    }

    #[test]
    fn niching_fills_empty_niches_first_with_their_nearest_member() {
        // Niche 0 already holds two kept members, niche 1 one, niche 2 none. The last front
        // has members in niches 0, 1, 1, 2, 2: the first pick is niche 2's nearest (member 4,
        // distance 0.1 against member 3's 0.3), the second niche 1 or 2 (both then hold one).
        let count = vec![2, 1, 0];
        let niche = [0, 1, 1, 2, 2];
        let dist = [0.0, 0.2, 0.1, 0.3, 0.1];
        for seed in 0..20 {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            let mut c = count.clone();
            let picks = niching(1, &mut c, &niche, &dist, &mut rng);
            assert_eq!(picks, vec![4]);
            let mut c = count.clone();
            let picks = niching(3, &mut c, &niche, &dist, &mut rng);
            assert_eq!(picks[0], 4);
            assert!(picks[1..].iter().all(|&p| p != 0), "niche 0 is fullest: {picks:?}");
            // Then niches 1 and 2 (one kept member each) get one more each, a random one.
            assert!(picks.contains(&3) && (picks.contains(&1) || picks.contains(&2)), "{picks:?}");
            assert_eq!(c, vec![2, 2, 2]);
        }
    }
}
