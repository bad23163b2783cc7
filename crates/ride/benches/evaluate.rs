//! Benchmarks of one design's full evaluation (all six metrics) on the paper's roads, the
//! average over 400 random designs, batch throughput on one and two threads, and the ten
//! stochastic metrics of SPEC §7 on a class C road; the quarter and half car's design W
//! (their models' peaks on the step, their stochastic metrics on class C), and the paper's
//! car through the model layer.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use ride::model::{Family, Model};
use ride::{evaluate, Design, DesignBounds, Road, SimOptions, Vehicle};

fn designs(n: usize) -> Vec<Design> {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    (0..n).map(|_| DesignBounds::default().sample(&mut rng)).collect()
}

fn single(c: &mut Criterion) {
    let v = Vehicle::default();
    let mut g = c.benchmark_group("evaluate");
    for (name, road) in [
        ("step", Road::paper_step()),
        ("bumps-low", Road::paper_bumps_low()),
        ("bumps-high", Road::paper_bumps_high()),
    ] {
        g.bench_function(BenchmarkId::new("design_w", name), |b| {
            b.iter(|| evaluate(&v, &Design::W, &road, SimOptions::default()).unwrap())
        });
    }
    let step = Road::paper_step();
    for (name, family) in [
        ("quarter_w", Family::Quarter),
        ("half_w", Family::Half),
        ("full_seat_w", Family::FullSeat),
    ] {
        let w = Model::new(family);
        g.bench_function(BenchmarkId::new(name, "step"), |b| {
            b.iter(|| w.peaks(&step, SimOptions::default()).unwrap())
        });
    }
    g.finish();
}

fn batch(c: &mut Criterion) {
    let v = Vehicle::default();
    let road = Road::paper_step();
    let ds = designs(400);
    let mut g = c.benchmark_group("batch_step_400");
    g.throughput(Throughput::Elements(ds.len() as u64));
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        g.bench_function(BenchmarkId::new("threads", threads), |b| {
            b.iter(|| {
                pool.install(|| {
                    ds.par_iter()
                        .map(|d| evaluate(&v, d, &road, SimOptions::default()).unwrap().metrics)
                        .collect::<Vec<_>>()
                })
            })
        });
    }
    g.finish();
}

fn stochastic(c: &mut Criterion) {
    use ride::spectral::{stochastic, RandomRoad, RoadClass};
    let v = Vehicle::default();
    let road = RandomRoad::class(RoadClass::C, 20.0);
    let mut g = c.benchmark_group("stochastic");
    g.bench_function("design_w/class_c", |b| {
        b.iter(|| stochastic(&v, &Design::W, &road).unwrap().metrics)
    });
    for (name, family) in [
        ("quarter_w", Family::Quarter),
        ("half_w", Family::Half),
        ("full_seat_w", Family::FullSeat),
    ] {
        let w = Model::new(family);
        g.bench_function(BenchmarkId::new(name, "class_c"), |b| {
            b.iter(|| w.stochastic(&road).unwrap().frequencies)
        });
    }
    let ds = designs(100);
    g.throughput(Throughput::Elements(ds.len() as u64));
    g.bench_function("random_100/class_c", |b| {
        b.iter(|| ds.iter().map(|d| stochastic(&v, d, &road).unwrap().metrics.aw_SA).sum::<f64>())
    });
    g.finish();
}

criterion_group!(benches, single, batch, stochastic);
criterion_main!(benches);
