//! The driver: reproducibility across thread counts, checkpoint/resume, termination,
//! error reporting.

use moea::problems::Zdt;
use moea::{
    run, Algorithm, ArithmeticGaussian, Evaluation, MoeaError, Nsga2, Outcome, Problem, SbxPm,
    Termination, TerminationReason, Variation,
};
use rand::SeedableRng;

/// ZDT1 evaluated in parallel batches, with a constraint f1 ≥ 0.2 (g = 0.2 − f1 ≤ 0).
#[derive(Debug)]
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
    fn evaluate(&self, x: &[f64]) -> Result<Outcome, Self::Error> {
        let f = Zdt::Zdt1.evaluate(x)?.evaluated().expect("ZDT1 evaluates every design").f;
        Ok(Evaluation { g: vec![0.2 - f[0]], f }.into())
    }
}

fn rng(seed: u64) -> rand_chacha::ChaCha8Rng {
    rand_chacha::ChaCha8Rng::seed_from_u64(seed)
}

fn run_with_threads(threads: usize, variation: Variation) -> Nsga2<Parallel> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    pool.install(|| {
        let mut alg = Nsga2::new(Parallel, 40, variation, rng(3)).unwrap();
        run(&mut alg, &[Termination::Generations(30)], |_| {}).unwrap();
        alg
    })
}

#[test]
fn the_same_seed_gives_bit_identical_populations_with_1_and_2_threads() {
    for v in [
        Variation::SbxPm(SbxPm::default()),
        Variation::ArithmeticGaussian(ArithmeticGaussian::default()),
    ] {
        let a = run_with_threads(1, v);
        let b = run_with_threads(2, v);
        assert_eq!(
            serde_json::to_string(&a.save()).unwrap(),
            serde_json::to_string(&b.save()).unwrap()
        );
        // The constraint is respected by the final front.
        assert!(a.state().front().iter().all(|i| i.f[0] >= 0.2 - 1e-12 && i.cv == 0.0));
    }
}

#[test]
fn a_resumed_run_is_bit_identical_to_an_uninterrupted_one() {
    let v = Variation::SbxPm(SbxPm::default());
    let mut whole = Nsga2::new(Parallel, 40, v, rng(9)).unwrap();
    run(&mut whole, &[Termination::Generations(20)], |_| {}).unwrap();

    let mut first = Nsga2::new(Parallel, 40, v, rng(9)).unwrap();
    run(&mut first, &[Termination::Generations(8)], |_| {}).unwrap();
    let saved = serde_json::to_string(&first.save()).unwrap();
    drop(first);
    let mut resumed = Nsga2::resume(Parallel, serde_json::from_str(&saved).unwrap()).unwrap();
    run(&mut resumed, &[Termination::Generations(20)], |_| {}).unwrap();
    assert_eq!(resumed.save(), whole.save());
}

#[test]
fn a_saved_state_that_does_not_fit_the_problem_is_refused() {
    let v = Variation::SbxPm(SbxPm::default());
    let alg = Nsga2::new(Parallel, 12, v, rng(2)).unwrap();
    let good = alg.save();
    // Another problem (other bounds), a cut population, a design outside the bounds.
    let e = Nsga2::resume(Zdt::Zdt4, good.clone()).unwrap_err();
    assert!(e.to_string().contains("bounds differ"), "{e}");
    let mut cut: serde_json::Value = serde_json::to_value(&good).unwrap();
    cut["state"]["population"].as_array_mut().unwrap().truncate(3);
    let e = Nsga2::resume(Parallel, serde_json::from_value(cut).unwrap()).unwrap_err();
    assert!(e.to_string().contains("3 individuals for a population of 12"), "{e}");
    let mut out: serde_json::Value = serde_json::to_value(&good).unwrap();
    out["state"]["population"][0]["x"][0] = serde_json::json!(7.0);
    let e = Nsga2::resume(Parallel, serde_json::from_value(out).unwrap()).unwrap_err();
    assert!(e.to_string().contains("individual 0"), "{e}");
    let mut short: serde_json::Value = serde_json::to_value(&good).unwrap();
    short["state"]["population"][1]["x"].as_array_mut().unwrap().truncate(5);
    let e = Nsga2::resume(Parallel, serde_json::from_value(short).unwrap()).unwrap_err();
    assert!(e.to_string().contains("individual 1 has 5 variables"), "{e}");
}

#[test]
fn termination_reasons_are_typed() {
    let v = Variation::SbxPm(SbxPm::default());
    let mut a = Nsga2::new(Zdt::Zdt1, 20, v, rng(1)).unwrap();
    assert_eq!(
        run(&mut a, &[Termination::Evaluations(200)], |_| {}).unwrap(),
        TerminationReason::Evaluations
    );
    assert_eq!(a.state().evaluations(), 200);
}

/// Regression: stagnation was detected as soon as the hypervolume had not changed, even
/// when it was 0 throughout (a front outside the reference box), and every stagnation
/// criterion shared one history, so a criterion listed twice fired at generation 2.
#[test]
fn stagnation_needs_a_positive_hypervolume_and_each_criterion_keeps_its_own_history() {
    let v = Variation::SbxPm(SbxPm::default());
    // ZDT1's initial f2 is about 4–6: with the reference point at (1.1, 1.1) the initial
    // fronts' hypervolume is 0, later positive.
    let stagnation = Termination::Stagnation { reference: vec![1.1, 1.1], window: 5, tol: 1e-3 };
    let mut hv = Vec::new();
    let mut a = Nsga2::new(Zdt::Zdt1, 20, v, rng(1)).unwrap();
    let stop = [stagnation.clone(), stagnation.clone(), Termination::Generations(2000)];
    let why = run(&mut a, &stop, |s| {
        hv.push(moea::indicators::hypervolume(&s.front_objectives(), &[1.1, 1.1]))
    })
    .unwrap();
    assert_eq!(why, TerminationReason::Stagnation);
    let g = a.state().generation();
    assert_eq!(hv.len(), g + 1, "the observer sees every generation, the initial one first");
    assert_eq!(hv[0], 0.0, "the test needs a zero hypervolume at the start");
    let first_positive = hv.iter().position(|&h| h > 0.0).unwrap();
    assert!(first_positive > 5, "zero hypervolume for more than a window: {first_positive}");
    // It stopped exactly when the last window of positive values first changed ≤ 1e-3.
    let stalled = |k: usize| k >= 5 && hv[k] > 0.0 && (hv[k] - hv[k - 5]).abs() <= 1e-3 * hv[k];
    assert!(stalled(g), "generation {g}: {:?}", &hv[g - 5..=g]);
    assert!((0..g).all(|k| !stalled(k)), "it should have stopped before {g}");
    // A reference point nothing dominates: hypervolume 0 throughout, so never stagnation.
    let never = Termination::Stagnation { reference: vec![-1.0, -1.0], window: 1, tol: 0.5 };
    let mut b = Nsga2::new(Zdt::Zdt1, 20, v, rng(1)).unwrap();
    let why = run(&mut b, &[never, Termination::Generations(30)], |_| {}).unwrap();
    assert_eq!(why, TerminationReason::Generations);
    assert_eq!(b.state().generation(), 30);
}

/// f = (x0, x1) on [0, 1]²; x0 below 0.002 gives NaN. Minimising x0 gets there.
#[derive(Debug)]
struct NanBelow;
impl Problem for NanBelow {
    type Error = std::convert::Infallible;
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0); 2]
    }
    fn objectives(&self) -> usize {
        2
    }
    fn evaluate(&self, x: &[f64]) -> Result<Outcome, Self::Error> {
        let f0 = if x[0] < 0.002 { f64::NAN } else { x[0] };
        Ok(Evaluation::objectives(vec![f0, x[1]]).into())
    }
    fn parallel(&self) -> bool {
        false
    }
}

/// Regression: with seed 1 the initialisation itself failed, so the asserts on the `run`
/// path never ran. Here the initial population is clean and the run must reach the NaN.
#[test]
fn a_nan_objective_during_the_run_is_an_error_naming_the_design() {
    let mut alg = Nsga2::new(NanBelow, 30, Variation::SbxPm(SbxPm::default()), rng(4)).unwrap();
    let e = run(&mut alg, &[Termination::Generations(200)], |_| {}).unwrap_err();
    match &e {
        MoeaError::NonFinite { x, what, .. } => {
            assert_eq!(*what, "objective");
            assert!(x[0] < 0.002);
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("non-finite objective"));
    assert!(alg.state().generation() > 0, "the failure came from a generation, not the start");
}

#[derive(Debug, thiserror::Error)]
#[error("the model refused x = {0}")]
struct Refused(f64);

#[derive(Debug)]
struct Failing;
impl Problem for Failing {
    type Error = Refused;
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0)]
    }
    fn objectives(&self) -> usize {
        1
    }
    fn evaluate(&self, x: &[f64]) -> Result<Outcome, Refused> {
        Err(Refused(x[0]))
    }
}

#[test]
fn the_problems_own_error_is_kept_as_the_source() {
    let e = Nsga2::new(Failing, 4, Variation::SbxPm(SbxPm::default()), rng(1)).unwrap_err();
    let source = std::error::Error::source(&e).expect("a source");
    assert!(source.downcast_ref::<Refused>().is_some(), "{source}");
    assert!(e.to_string().contains("the model refused"), "{e}");
}

#[test]
fn invalid_settings_are_rejected_with_their_names() {
    let bad = Variation::SbxPm(SbxPm { crossover_probability: 1.5, ..SbxPm::default() });
    let e = Nsga2::new(Zdt::Zdt1, 20, bad, rng(1)).unwrap_err().to_string();
    assert!(e.contains("crossover_probability = 1.5"), "{e}");
    let v = Variation::ArithmeticGaussian(ArithmeticGaussian::default());
    let e = Nsga2::new(Zdt::Zdt1, 2, v, rng(1)).unwrap_err().to_string();
    assert!(e.contains("population = 2"), "{e}");
    let mut alg = Nsga2::new(Zdt::Zdt1, 8, v, rng(1)).unwrap();
    let e = run(&mut alg, &[], |_| {}).unwrap_err().to_string();
    assert!(e.contains("termination"), "{e}");
    let bad = Termination::Stagnation { reference: vec![1.0], window: 3, tol: 0.1 };
    let e = run(&mut alg, &[bad], |_| {}).unwrap_err().to_string();
    assert!(e.contains("reference point"), "{e}");
}

/// f = (x0, 1 − x0) with a constraint x0 ≥ 0.9 (violated by up to 0.9); designs with
/// x1 > 0.5 cannot be evaluated.
#[derive(Debug)]
struct HalfUnmeasurable;
impl Problem for HalfUnmeasurable {
    type Error = std::convert::Infallible;
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0); 2]
    }
    fn objectives(&self) -> usize {
        2
    }
    fn constraints(&self) -> usize {
        1
    }
    fn evaluate(&self, x: &[f64]) -> Result<Outcome, Self::Error> {
        if x[1] > 0.5 {
            return Ok(Outcome::Unmeasurable(format!("x1 = {} > 0.5", x[1])));
        }
        Ok(Evaluation { f: vec![x[0], 1.0 - x[0]], g: vec![100.0 * (0.9 - x[0])] }.into())
    }
}

/// Regression: an unmeasurable design used to be a sentinel constraint of 1, which ranked it
/// *before* measured designs whose violation exceeded 1.
#[test]
fn an_unmeasurable_design_ranks_after_every_evaluated_one_and_keeps_its_reason() {
    let v = Variation::SbxPm(SbxPm::default());
    let alg = Nsga2::new(HalfUnmeasurable, 40, v, rng(6)).unwrap();
    let pop = alg.state().population();
    let failed: Vec<_> = pop.iter().filter(|i| i.unmeasurable.is_some()).collect();
    let measured: Vec<_> = pop.iter().filter(|i| i.unmeasurable.is_none()).collect();
    assert!(!failed.is_empty() && !measured.is_empty(), "the test needs both kinds");
    assert!(measured.iter().any(|i| i.cv > 1.0), "the test needs violations above 1");
    let worst_measured = measured.iter().map(|i| i.rank).max().unwrap();
    assert!(failed.iter().all(|i| i.rank > worst_measured && i.cv == f64::INFINITY));
    assert!(failed[0].unmeasurable.as_ref().unwrap().starts_with("x1 = "));
    // Survives a checkpoint (an infinite violation is "inf" in JSON) and resumes.
    let json = serde_json::to_string(&alg.save()).unwrap();
    assert!(json.contains("\"cv\":\"inf\""), "{}", &json[..200]);
    let back: moea::Nsga2State = serde_json::from_str(&json).unwrap();
    assert_eq!(back, alg.save());
    Nsga2::resume(HalfUnmeasurable, back).unwrap();
}

#[test]
fn run_with_hands_the_algorithm_to_the_observer_and_stops_on_its_error() {
    use moea::Checkpoint;
    let v = Variation::SbxPm(SbxPm::default());
    let mut alg = Nsga2::new(Zdt::Zdt1, 12, v, rng(1)).unwrap();
    let mut saved = Vec::new();
    #[derive(Debug)]
    enum Stop {
        Full,
        Moea,
    }
    impl From<MoeaError> for Stop {
        fn from(_: MoeaError) -> Self {
            Stop::Moea
        }
    }
    let e = moea::run_with(&mut alg, &[Termination::Generations(50)], |a: &Nsga2<Zdt>| {
        if saved.len() == 4 {
            return Err(Stop::Full);
        }
        saved.push(Checkpoint::save(a));
        Ok(())
    })
    .unwrap_err();
    assert!(matches!(e, Stop::Full));
    // Saved before the first generation and after each of the next three; stopped at the
    // fifth call, after generation 4.
    let generations: Vec<usize> = saved.iter().map(|s| s.state.generation()).collect();
    assert_eq!(generations, [0, 1, 2, 3]);
    assert_eq!(alg.state().generation(), 4);
}
