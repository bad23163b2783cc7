//! Prints the metrics of design W on the paper's step road, at several grid steps, and the
//! cost of the pieces of one evaluation.
use ride::{evaluate, Design, Road, SimOptions, Vehicle};
use std::hint::black_box;
fn main() {
    for step in [None, Some(0.005), Some(0.0025), Some(0.00125)] {
        let e = evaluate(&Vehicle::default(), &Design::W, &Road::paper_step(), SimOptions { step, ..Default::default() }).unwrap();
        println!("{step:?} {:?} decay {:.3} s, {} steps of {:.5} s", e.metrics, e.decay_time, e.steps, e.step);
    }
    let v = Vehicle::default();
    let road = Road::paper_step();
    let n = 5000;
    let t = std::time::Instant::now();
    for _ in 0..n { black_box(evaluate(&v, &Design::W, &road, SimOptions::default()).unwrap()); }
    println!("{:?} per evaluation", t.elapsed() / n);
    let t = std::time::Instant::now();
    for _ in 0..n { black_box(ride::simulator(&v, &Design::W, SimOptions::default()).unwrap()); }
    println!("{:?} per simulator", t.elapsed() / n);
    let sim = ride::simulator(&v, &Design::W, SimOptions::default()).unwrap();
    let input = road.input(&v);
    let t = std::time::Instant::now();
    for _ in 0..n { black_box(sim.peaks(&input).unwrap()); }
    println!("{:?} per peaks", t.elapsed() / n);
    let a = sim.state_space().a.clone() * 0.0176;
    let t = std::time::Instant::now();
    for _ in 0..n { black_box(ride::kernels::expm(black_box(&a))); }
    println!("{:?} per expm (portable)", t.elapsed() / n);
}
