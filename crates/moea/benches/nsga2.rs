//! Benchmarks: non-dominated sorting by size and objectives, and a whole NSGA-II run.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use moea::dominance::non_dominated_sort;
use moea::problems::Zdt;
use moea::{run, Algorithm, Nsga2, SbxPm, Termination, Variation};
use rand::{Rng, SeedableRng};

fn sorting(c: &mut Criterion) {
    let mut g = c.benchmark_group("non_dominated_sort");
    for m in [2usize, 3] {
        for n in [200usize, 400, 800] {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(n as u64);
            // Points around a front, as in a population mid-run.
            let f: Vec<Vec<f64>> = (0..n)
                .map(|_| {
                    let x: Vec<f64> = (0..m).map(|_| rng.gen_range(0.0..1.0)).collect();
                    let s: f64 = x.iter().sum::<f64>() + rng.gen_range(0.0..0.5);
                    x.iter().map(|v| v / s).collect()
                })
                .collect();
            let cv = vec![0.0; n];
            g.bench_function(BenchmarkId::new(format!("{m}obj"), n), |b| {
                b.iter(|| non_dominated_sort(&f, &cv))
            });
        }
    }
    g.finish();
}

fn whole_run(c: &mut Criterion) {
    let mut g = c.benchmark_group("nsga2");
    g.sample_size(20);
    g.bench_function("zdt1_pop100_gen250", |b| {
        b.iter(|| {
            let rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
            let mut alg =
                Nsga2::new(Zdt::Zdt1, 100, Variation::SbxPm(SbxPm::default()), rng).unwrap();
            run(&mut alg, &[Termination::Generations(250)], |_| {}).unwrap();
            alg.state().evaluations()
        })
    });
    g.finish();
}

criterion_group!(benches, sorting, whole_run);
criterion_main!(benches);
