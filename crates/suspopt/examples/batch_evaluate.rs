//! Times the Rust batch that `suspopt.evaluate` runs (the same `Scenarios::measure` over
//! rayon), for the Python overhead measurement of `python/benchmarks/compare.py`:
//!
//! `cargo run --release -p suspopt --example batch_evaluate -- designs.csv 7`
//! prints the median wall time in ms of 7 repetitions.

use std::time::Instant;

use rayon::prelude::*;
use suspopt::measure::Scenarios;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let car = suspopt::config::Config::default().car().expect("the paper's car");
    let designs =
        suspopt::designs::read_csv(std::path::Path::new(&args[1]), &car).expect("a designs CSV");
    let repeats: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(5);
    let road = ride::AnyRoad::Time(ride::Road::paper_step());
    let scenarios = Scenarios::on_road(car.model, car.variables, road).expect("one scenario");
    let mut times = Vec::new();
    for _ in 0..repeats {
        let t = Instant::now();
        let rows: Vec<Vec<f64>> =
            designs.par_iter().map(|d| scenarios.column_values(d).expect("measurable")).collect();
        std::hint::black_box(rows);
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    println!("{:.3}", times[times.len() / 2]);
}
