//! Convergence at the reference budget: population 100, 250 generations, median over seeds
//! 1–5 of the hypervolume ratio to the analytic front (reference point 1.1), SBX-PM. The
//! thresholds are the level pymoo's NSGA-II reaches on the same budget.

use moea::indicators::hypervolume;
use moea::problems::{Dtlz, Zdt};
use moea::{run, Algorithm, Nsga2, Problem, SbxPm, Termination, Variation};
use rand::SeedableRng;

fn median_ratio<P: Problem>(p: &P, front_hv: f64) -> f64 {
    let mut r: Vec<f64> = (1..=5)
        .map(|seed| {
            let rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            let mut alg = Nsga2::new(p, 100, Variation::SbxPm(SbxPm::default()), rng).unwrap();
            run(&mut alg, &[Termination::Generations(250)], |_| {}).unwrap();
            hypervolume(&alg.state().front_objectives(), &vec![1.1; p.objectives()]) / front_hv
        })
        .collect();
    r.sort_by(f64::total_cmp);
    r[2]
}

#[test]
fn zdt_fronts_reach_the_reference_level() {
    for (p, want) in [
        (Zdt::Zdt1, 0.990),
        (Zdt::Zdt2, 0.985),
        (Zdt::Zdt3, 0.995),
        (Zdt::Zdt4, 0.985),
        (Zdt::Zdt6, 0.965),
    ] {
        let got = median_ratio(&p, p.front_hypervolume(1.1));
        eprintln!("{p:?}: median hypervolume ratio {got:.4} (need {want})");
        assert!(got >= want, "{p:?}: median hypervolume ratio {got:.4} < {want}");
    }
}

#[test]
fn dtlz2_with_three_objectives_reaches_the_reference_level() {
    let p = Dtlz::dtlz2(3);
    let got = median_ratio(&p, p.front_hypervolume(1.1));
    eprintln!("DTLZ2: median hypervolume ratio {got:.4}");
    assert!(got >= 0.86, "DTLZ2: {got:.4} < 0.86");
}

#[test]
fn the_zdt1_front_is_close_to_the_analytic_one_by_igd_igd_plus_and_gd() {
    use moea::indicators::{gd, igd, igd_plus};
    let p = Zdt::Zdt1;
    let rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let mut alg = Nsga2::new(p, 100, Variation::SbxPm(SbxPm::default()), rng).unwrap();
    run(&mut alg, &[Termination::Generations(250)], |_| {}).unwrap();
    let front = alg.state().front_objectives();
    let reference = p.pareto_front(1001);
    let (g, i, ip) =
        (gd(&front, &reference), igd(&front, &reference), igd_plus(&front, &reference));
    eprintln!("ZDT1: GD {g:.2e}, IGD {i:.2e}, IGD+ {ip:.2e}");
    // 100 points spread over a front of length ≈ 1.48: spacing ≈ 0.015, so IGD ≈ 0.004.
    assert!(g < 3e-3 && i < 6e-3 && ip <= i, "GD {g}, IGD {i}, IGD+ {ip}");
    // The initial population is far away.
    let start = Nsga2::new(
        p,
        100,
        Variation::SbxPm(SbxPm::default()),
        rand_chacha::ChaCha8Rng::seed_from_u64(1),
    )
    .unwrap();
    assert!(igd(&start.state().front_objectives(), &reference) > 100.0 * i);
}
