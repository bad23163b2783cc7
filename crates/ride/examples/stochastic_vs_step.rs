//! The cost of the ten stochastic metrics against the step simulation, per design, measured
//! in one process that alternates the two round by round (so that the machine's drifting
//! speed affects both alike): BENCHMARKS.md's "stochastic / step" ratio.
//!
//! `cargo run --release -p ride --example stochastic_vs_step [ROUNDS]`

use std::time::Instant;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use ride::models::FullCar;
use ride::spectral::{stochastic_on, PreparedRoad, RandomRoad, RoadClass};
use ride::{evaluate, Design, DesignBounds, Road, SimOptions, Vehicle};

fn main() {
    let rounds: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(300);
    let v = Vehicle::default();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let designs: Vec<Design> = (0..20).map(|_| DesignBounds::default().sample(&mut rng)).collect();
    let road = PreparedRoad::new(&v, &RandomRoad::class(RoadClass::C, 20.0)).unwrap();
    let step = Road::paper_step();
    let (mut stochastic, mut simulation) = (Vec::new(), Vec::new());
    let mut sink = 0.0;
    for _ in 0..rounds {
        let t = Instant::now();
        for d in &designs {
            let car = FullCar::new(&v, d).unwrap();
            sink += stochastic_on(&road, &car).unwrap().metrics.aw_SA;
        }
        stochastic.push(t.elapsed().as_secs_f64() / designs.len() as f64 * 1e6);
        let t = Instant::now();
        for d in &designs {
            sink += evaluate(&v, d, &step, SimOptions::default()).unwrap().metrics.to_array()[0];
        }
        simulation.push(t.elapsed().as_secs_f64() / designs.len() as f64 * 1e6);
    }
    let p10 = |x: &mut Vec<f64>| {
        x.sort_by(f64::total_cmp);
        x[x.len() / 10]
    };
    let (s, t) = (p10(&mut stochastic), p10(&mut simulation));
    println!(
        "per design, 10th percentile of {rounds} rounds of 20 random designs: \
         stochastic (class C, 20 m/s) {s:.2} µs, step {t:.2} µs, ratio {:.2} (checksum {sink:.1})",
        s / t
    );
}
