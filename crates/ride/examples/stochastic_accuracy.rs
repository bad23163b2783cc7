//! The stochastic metrics' accuracy: over random designs (uniform within the bounds) and
//! random roads (every other one class C at 20 m/s; the rest 5–40 m/s, waviness 1.5–3; the
//! three coherences in turn), the worst relative error of every RMS value against the
//! converged reference, and the frequencies evaluated per design: docs/MODEL.md's figures.
//!
//! `cargo run --release -p ride --example stochastic_accuracy [CASES]` (default 1000)

use rand::Rng;
use ride::spectral::accuracy_over;

fn main() {
    let cases: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(1000);
    let a = accuracy_over(cases, 5, |case, rng| {
        if case % 2 == 0 {
            (20.0, 2.0)
        } else {
            (rng.gen_range(5.0..40.0), rng.gen_range(1.5..3.0))
        }
    })
    .expect("the default car on class C");
    println!(
        "{cases} designs and roads: worst relative error of an RMS value {:.2e} ({}); \
         {:.1} frequencies per design",
        a.worst, a.at, a.frequencies
    );
}
