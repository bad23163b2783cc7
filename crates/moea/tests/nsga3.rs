//! NSGA-III as a whole: it converges onto DTLZ2's sphere and spreads along its reference
//! directions, runs bit-identically on any thread count and across a checkpoint, handles
//! constraints, and refuses settings that cannot work.

use moea::problems::Dtlz;
use moea::reference::{das_dennis, population_for};
use moea::{
    run, Algorithm, Evaluation, MoeaError, Nsga3, Outcome, Problem, SbxPm, Termination, Variation,
};
use rand::SeedableRng;

fn rng(seed: u64) -> rand_chacha::ChaCha8Rng {
    rand_chacha::ChaCha8Rng::seed_from_u64(seed)
}

fn nsga3() -> Variation {
    Variation::SbxPm(SbxPm::nsga3())
}

/// DTLZ2 (3 objectives) with f1 ≥ 0.2 as a constraint (g = 0.2 − f1 ≤ 0), evaluated in
/// parallel batches.
#[derive(Debug)]
struct Constrained;

impl Problem for Constrained {
    type Error = std::convert::Infallible;
    fn bounds(&self) -> Vec<(f64, f64)> {
        Dtlz::dtlz2(3).bounds()
    }
    fn objectives(&self) -> usize {
        3
    }
    fn constraints(&self) -> usize {
        1
    }
    fn evaluate(&self, x: &[f64]) -> Result<Outcome, Self::Error> {
        let f = Dtlz::dtlz2(3).evaluate(x)?.evaluated().expect("DTLZ2 evaluates every design").f;
        Ok(Evaluation { g: vec![0.2 - f[0]], f }.into())
    }
}

#[test]
fn dtlz2_converges_onto_the_unit_sphere_and_covers_the_directions() {
    let directions = das_dennis(3, 12).unwrap();
    let mut alg = Nsga3::new(Dtlz::dtlz2(3), 92, directions.clone(), nsga3(), rng(1)).unwrap();
    run(&mut alg, &[Termination::Generations(250)], |_| {}).unwrap();
    let front = alg.state().front_objectives();
    // On the front |f| = 1 + g(x_M) with g = Σ(x_i − 0.5)² ≥ 0; after 250 generations of
    // 92 (Deb & Jain's budget) NSGA-III reaches g ~ 1e-4: its reported IGD on this problem
    // is 1.3e-3 (best) to 2.6e-3 (median), which bounds mean(|f| − 1) at a few 1e-3.
    let radius: Vec<f64> =
        front.iter().map(|f| f.iter().map(|v| v * v).sum::<f64>().sqrt()).collect();
    let mean = radius.iter().sum::<f64>() / radius.len() as f64 - 1.0;
    assert!(radius.iter().all(|&r| r >= 1.0 - 1e-12), "no point inside the sphere");
    assert!(mean < 2e-3, "mean |f| − 1 = {mean}");
    // Spread: almost every reference direction has a front point within a small angle.
    let covered = directions
        .iter()
        .filter(|w| {
            let wn = w.iter().map(|v| v * v).sum::<f64>().sqrt();
            front.iter().any(|f| {
                let fnorm = f.iter().map(|v| v * v).sum::<f64>().sqrt();
                let cos = f.iter().zip(*w).map(|(a, b)| a * b).sum::<f64>() / (fnorm * wn);
                cos > 0.999
            })
        })
        .count();
    assert!(covered >= 85, "{covered} of 91 directions covered");
    let igd = moea::indicators::igd(&front, &Dtlz::dtlz2(3).front_on(&directions));
    assert!(igd < 5e-3, "IGD {igd}");
}

fn run_constrained(threads: usize, generations: usize) -> Nsga3<Constrained> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    pool.install(|| {
        let mut alg =
            Nsga3::new(Constrained, 92, das_dennis(3, 12).unwrap(), nsga3(), rng(4)).unwrap();
        run(&mut alg, &[Termination::Generations(generations)], |_| {}).unwrap();
        alg
    })
}

#[test]
fn the_same_seed_gives_bit_identical_runs_with_1_and_2_threads_and_constraints_hold() {
    let (a, b) = (run_constrained(1, 40), run_constrained(2, 40));
    assert_eq!(a.save(), b.save());
    let front = a.state().front();
    assert!(!front.is_empty());
    assert!(front.iter().all(|i| i.cv == 0.0 && i.f[0] >= 0.2), "the front is feasible");
}

#[test]
fn a_resumed_run_is_bit_identical_to_an_uninterrupted_one() {
    let whole = run_constrained(2, 30);
    let half = run_constrained(2, 15);
    let saved = serde_json::to_string(&half.save()).unwrap();
    let mut resumed = Nsga3::resume(Constrained, serde_json::from_str(&saved).unwrap()).unwrap();
    run(&mut resumed, &[Termination::Generations(30)], |_| {}).unwrap();
    assert_eq!(resumed.save(), whole.save());
    // A saved state of another problem does not fit.
    let e = Nsga3::resume(Dtlz::dtlz2(5), half.save()).unwrap_err();
    assert!(matches!(e, MoeaError::InvalidState(_)), "{e}");
}

#[test]
fn settings_that_cannot_work_are_refused_with_their_names() {
    // Two directions for three objectives.
    let few = vec![vec![1.0, 0.0, 0.0], vec![0.0, 1.0, 0.0]];
    let e = Nsga3::new(Dtlz::dtlz2(3), 92, few, nsga3(), rng(1)).unwrap_err().to_string();
    assert!(e.contains("reference directions") && e.contains("objectives"), "{e}");
    // A population smaller than the 91 directions.
    let e = Nsga3::new(Dtlz::dtlz2(3), 40, das_dennis(3, 12).unwrap(), nsga3(), rng(1))
        .unwrap_err()
        .to_string();
    assert!(e.contains("population") && e.contains("91"), "{e}");
    // A direction of the wrong length, or negative.
    let bad = vec![vec![1.0, 0.0], vec![0.0, 1.0, 0.0], vec![0.0, 0.0, 1.0]];
    assert!(Nsga3::new(Dtlz::dtlz2(3), 92, bad, nsga3(), rng(1)).is_err());
    let neg = vec![vec![1.0, 0.0, 0.0], vec![0.0, 1.0, 0.0], vec![-1.0, 0.0, 2.0]];
    assert!(Nsga3::new(Dtlz::dtlz2(3), 92, neg, nsga3(), rng(1)).is_err());
    assert_eq!(population_for(91), 92);
}
