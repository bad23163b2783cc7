//! Property tests of sorting, crowding, operators and dominance laws.

use moea::dominance::{constrained_dominates, crowding_distance, dominates, non_dominated_sort};
use moea::indicators::hypervolume;
use moea::operators::{arithmetic_crossover, gaussian_mutation, polynomial_mutation, sbx};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};

/// Brute-force O(n²) reference: peel off the points no remaining point dominates.
fn brute_force_fronts(f: &[Vec<f64>], cv: &[f64]) -> Vec<Vec<usize>> {
    let mut left: Vec<usize> = (0..f.len()).collect();
    let mut fronts = Vec::new();
    while !left.is_empty() {
        let front: Vec<usize> = left
            .iter()
            .copied()
            .filter(|&i| !left.iter().any(|&j| constrained_dominates(&f[j], cv[j], &f[i], cv[i])))
            .collect();
        left.retain(|i| !front.contains(i));
        fronts.push(front);
    }
    fronts
}

/// Objective vectors from a small grid, so that ties and duplicates are common.
fn population(m: usize) -> impl Strategy<Value = (Vec<Vec<f64>>, Vec<f64>)> {
    (1usize..60).prop_flat_map(move |n| {
        (
            prop::collection::vec(prop::collection::vec((0i32..6).prop_map(f64::from), m), n),
            prop::collection::vec(
                prop_oneof![3 => Just(0.0), 1 => (1i32..4).prop_map(f64::from)],
                n,
            ),
        )
    })
}

fn sorted(mut v: Vec<Vec<usize>>) -> Vec<Vec<usize>> {
    for f in &mut v {
        f.sort();
    }
    v
}

proptest! {
    #[test]
    fn fast_sort_equals_brute_force_2d((f, cv) in population(2)) {
        prop_assert_eq!(sorted(non_dominated_sort(&f, &cv)), sorted(brute_force_fronts(&f, &cv)));
    }

    #[test]
    fn fast_sort_equals_brute_force_3d((f, cv) in population(3)) {
        prop_assert_eq!(sorted(non_dominated_sort(&f, &cv)), sorted(brute_force_fronts(&f, &cv)));
    }

    #[test]
    fn no_front_member_dominates_another((f, cv) in population(3)) {
        for front in non_dominated_sort(&f, &cv) {
            for &a in &front {
                for &b in &front {
                    prop_assert!(!constrained_dominates(&f[a], cv[a], &f[b], cv[b]));
                }
            }
        }
    }

    #[test]
    fn crowding_of_boundary_points_is_infinite((f, _) in population(2)) {
        let all: Vec<usize> = (0..f.len()).collect();
        let d = crowding_distance(&f, &all);
        for k in 0..2 {
            let lo = f.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
            let hi = f.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max);
            // Some point holding each extreme value is a boundary point.
            prop_assert!(all.iter().any(|&i| f[i][k] == lo && d[i].is_infinite()));
            prop_assert!(all.iter().any(|&i| f[i][k] == hi && d[i].is_infinite()));
        }
        prop_assert!(d.iter().all(|&v| v >= 0.0));
    }

    #[test]
    fn operators_keep_children_inside_the_bounds(seed in any::<u64>(), n in 1usize..12) {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let bounds: Vec<(f64, f64)> = (0..n).map(|_| {
            let lo: f64 = rng.gen_range(-10.0..10.0);
            (lo, lo + rng.gen_range(0.0..5.0))
        }).collect();
        let inside = |x: &[f64]| x.iter().zip(&bounds).all(|(v, (lo, hi))| lo <= v && v <= hi);
        let draw = |rng: &mut rand_chacha::ChaCha8Rng| -> Vec<f64> {
            bounds.iter().map(|&(lo, hi)| if hi > lo { rng.gen_range(lo..=hi) } else { lo }).collect()
        };
        for _ in 0..20 {
            let (p1, p2) = (draw(&mut rng), draw(&mut rng));
            let (c1, c2) = sbx(&p1, &p2, &bounds, 15.0, &mut rng);
            prop_assert!(inside(&c1) && inside(&c2));
            let (a1, a2) = arithmetic_crossover(&p1, &p2, &mut rng);
            prop_assert!(inside(&a1) && inside(&a2));
            let mut m = p1.clone();
            polynomial_mutation(&mut m, &bounds, 1.0, 20.0, &mut rng);
            prop_assert!(inside(&m));
            let mut g = p2.clone();
            gaussian_mutation(&mut g, &bounds, n, 0.5, &mut rng);
            prop_assert!(inside(&g));
        }
    }

    #[test]
    fn constraint_domination_laws(
        a in prop::collection::vec(0i32..4, 2), b in prop::collection::vec(0i32..4, 2), c in prop::collection::vec(0i32..4, 2),
        va in 0i32..3, vb in 0i32..3, vc in 0i32..3,
    ) {
        let f = |v: &Vec<i32>| v.iter().map(|&x| x as f64).collect::<Vec<f64>>();
        let (fa, fb, fc) = (f(&a), f(&b), f(&c));
        let (va, vb, vc) = (va as f64, vb as f64, vc as f64);
        // Irreflexive and asymmetric.
        prop_assert!(!constrained_dominates(&fa, va, &fa, va));
        prop_assert!(!(constrained_dominates(&fa, va, &fb, vb) && constrained_dominates(&fb, vb, &fa, va)));
        // Transitive.
        if constrained_dominates(&fa, va, &fb, vb) && constrained_dominates(&fb, vb, &fc, vc) {
            prop_assert!(constrained_dominates(&fa, va, &fc, vc));
        }
        // Feasible beats infeasible; among infeasible less violation wins; among feasible, Pareto.
        if va == 0.0 && vb > 0.0 { prop_assert!(constrained_dominates(&fa, va, &fb, vb)); }
        if va > 0.0 && vb > 0.0 { prop_assert_eq!(constrained_dominates(&fa, va, &fb, vb), va < vb); }
        if va == 0.0 && vb == 0.0 { prop_assert_eq!(constrained_dominates(&fa, va, &fb, vb), dominates(&fa, &fb)); }
    }

    #[test]
    fn hypervolume_ignores_order_and_dominated_points(seed in any::<u64>()) {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let mut pts: Vec<Vec<f64>> = (0..25).map(|_| (0..3).map(|_| rng.gen_range(0.0..1.0)).collect()).collect();
        let r = [1.1, 1.1, 1.1];
        let hv = hypervolume(&pts, &r);
        pts.reverse();
        prop_assert!((hypervolume(&pts, &r) - hv).abs() <= 1e-12);
        // A point dominated by an existing one adds nothing.
        let extra: Vec<f64> = pts[0].iter().map(|v| (v + 0.05).min(1.05)).collect();
        pts.push(extra);
        prop_assert!((hypervolume(&pts, &r) - hv).abs() <= 1e-12);
    }
}

#[test]
fn three_d_hypervolume_agrees_with_monte_carlo() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(42);
    let pts: Vec<Vec<f64>> = (0..40)
        .map(|_| {
            // Points near the sphere octant, like a DTLZ2 front.
            let (a, b): (f64, f64) = (rng.gen_range(0.0..1.0), rng.gen_range(0.0..1.0));
            let (t, p) = (a * std::f64::consts::FRAC_PI_2, b * std::f64::consts::FRAC_PI_2);
            vec![t.cos() * p.cos(), t.cos() * p.sin(), t.sin()]
        })
        .collect();
    let r = [1.1, 1.1, 1.1];
    let exact = hypervolume(&pts, &r);
    let n = 400_000;
    let hits = (0..n)
        .filter(|_| {
            let y: Vec<f64> = (0..3).map(|_| rng.gen_range(0.0..1.1)).collect();
            pts.iter().any(|p| p.iter().zip(&y).all(|(a, b)| a <= b))
        })
        .count();
    let p = hits as f64 / n as f64;
    let mc = p * 1.331;
    let sigma = (p * (1.0 - p) / n as f64).sqrt() * 1.331;
    assert!((exact - mc).abs() < 4.0 * sigma, "exact {exact}, Monte Carlo {mc} ± {sigma}");
}
