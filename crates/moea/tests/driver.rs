//! The driver: reproducibility across thread counts, checkpoint/resume, termination,
//! error reporting, and the paper scheme's offspring counts.

use moea::problems::Zdt;
use moea::{
    run, Evaluation, MoeaError, Nsga2, PaperScheme, Problem, SbxPm, Termination, TerminationReason,
    Variation,
};
use rand::SeedableRng;

/// ZDT1 evaluated in parallel batches, with a constraint f1 ≥ 0.2 (g = 0.2 − f1 ≤ 0).
struct Parallel;

impl Problem for Parallel {
    type Error = std::convert::Infallible;
    fn bounds(&self) -> Vec<(f64, f64)> {
        Zdt::Zdt1.bounds()
    }
    fn objectives(&self) -> usize {
        2
    }
    fn constraints(&self) -> usize {
        1
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error> {
        let f = Zdt::Zdt1.evaluate(x)?.f;
        Ok(Evaluation { g: vec![0.2 - f[0]], f })
    }
}

fn rng(seed: u64) -> rand_chacha::ChaCha8Rng {
    rand_chacha::ChaCha8Rng::seed_from_u64(seed)
}

fn run_with_threads(threads: usize, variation: Variation) -> Nsga2 {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    pool.install(|| {
        let mut alg = Nsga2::new(&Parallel, 40, variation, rng(3)).unwrap();
        run(&mut alg, &Parallel, &[Termination::Generations(30)], |_| {}).unwrap();
        alg
    })
}

#[test]
fn the_same_seed_gives_bit_identical_populations_with_1_and_2_threads() {
    for v in [Variation::SbxPm(SbxPm::default()), Variation::Paper(PaperScheme::default())] {
        let a = run_with_threads(1, v);
        let b = run_with_threads(2, v);
        assert_eq!(serde_json::to_string(&a).unwrap(), serde_json::to_string(&b).unwrap());
        // The constraint is respected by the final front.
        assert!(a.front().iter().all(|i| i.f[0] >= 0.2 - 1e-12 && i.cv == 0.0));
    }
}

#[test]
fn a_resumed_run_is_bit_identical_to_an_uninterrupted_one() {
    let v = Variation::SbxPm(SbxPm::default());
    let mut whole = Nsga2::new(&Parallel, 40, v, rng(9)).unwrap();
    run(&mut whole, &Parallel, &[Termination::Generations(20)], |_| {}).unwrap();

    let mut first = Nsga2::new(&Parallel, 40, v, rng(9)).unwrap();
    run(&mut first, &Parallel, &[Termination::Generations(8)], |_| {}).unwrap();
    let saved = serde_json::to_string(&first).unwrap();
    drop(first);
    let mut resumed: Nsga2 = serde_json::from_str(&saved).unwrap();
    run(&mut resumed, &Parallel, &[Termination::Generations(20)], |_| {}).unwrap();
    assert_eq!(resumed, whole);
}

#[test]
fn termination_reasons_are_typed() {
    let v = Variation::SbxPm(SbxPm::default());
    let mut a = Nsga2::new(&Zdt::Zdt1, 20, v, rng(1)).unwrap();
    assert_eq!(
        run(&mut a, &Zdt::Zdt1, &[Termination::Evaluations(200)], |_| {}).unwrap(),
        TerminationReason::Evaluations
    );
    assert_eq!(a.evaluations, 200);
    let mut b = Nsga2::new(&Zdt::Zdt1, 20, v, rng(1)).unwrap();
    let mut seen = Vec::new();
    let stop = [
        Termination::Stagnation { reference: vec![1.1, 1.1], window: 5, tol: 1e-3 },
        Termination::Generations(2000),
    ];
    let why = run(&mut b, &Zdt::Zdt1, &stop, |s| seen.push(s.generation)).unwrap();
    assert_eq!(why, TerminationReason::Stagnation);
    assert!(b.generation < 2000);
    // The observer saw every generation, starting with the initial population.
    assert_eq!(seen, (0..=b.generation).collect::<Vec<_>>());
}

struct NanAt;
impl Problem for NanAt {
    type Error = String;
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0); 2]
    }
    fn objectives(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, String> {
        if x[0] > 0.9 {
            Ok(Evaluation::objectives(vec![f64::NAN, 0.0]))
        } else {
            Ok(Evaluation::objectives(vec![x[0], x[1]]))
        }
    }
}

#[test]
fn a_nan_objective_is_an_error_naming_the_design() {
    let mut alg = match Nsga2::new(&NanAt, 50, Variation::SbxPm(SbxPm::default()), rng(1)) {
        Ok(a) => a,
        Err(e) => {
            assert!(matches!(e, MoeaError::NonFinite { .. }), "{e}");
            return;
        }
    };
    let e = run(&mut alg, &NanAt, &[Termination::Generations(50)], |_| {}).unwrap_err();
    match &e {
        MoeaError::NonFinite { x, what, .. } => {
            assert_eq!(*what, "objective");
            assert!(x[0] > 0.9);
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("non-finite objective"));
}

#[test]
fn invalid_settings_are_rejected_with_their_names() {
    let bad = Variation::SbxPm(SbxPm { crossover_probability: 1.5, ..SbxPm::default() });
    let e = Nsga2::new(&Zdt::Zdt1, 20, bad, rng(1)).unwrap_err().to_string();
    assert!(e.contains("crossover_probability = 1.5"), "{e}");
    let e = Nsga2::new(&Zdt::Zdt1, 2, Variation::Paper(PaperScheme::default()), rng(1))
        .unwrap_err()
        .to_string();
    assert!(e.contains("population = 2"), "{e}");
}
