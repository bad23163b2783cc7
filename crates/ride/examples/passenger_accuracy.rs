//! Every family's stochastic evaluation against the converged reference, integrand by
//! integrand: the worst relative error of the RMS value of a driving integrand, and of each
//! passenger (the integrands carried on the driving ones' panels without refining for them:
//! the deflection velocities, and the paper's car's body acceleration), over random designs
//! (each family's default variables, then with its inerters and anti-roll bars too) and
//! roads (every other one class C at 20 m/s, the rest 5–40 m/s and waviness 1.5–3,
//! the coherences in turn): docs/MODEL.md's figures.
//!
//! `cargo run --release -p ride --example passenger_accuracy [CASES]` (default 1000)

use rand::Rng;
use ride::spectral::family_accuracy;
use ride::Family;

fn main() {
    let cases: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(1000);
    for (family, extras) in Family::ALL.into_iter().flat_map(|f| [(f, false), (f, true)]) {
        let a = family_accuracy(family, cases, 5, extras, |case, rng| {
            if case % 2 == 0 {
                (20.0, 2.0)
            } else {
                (rng.gen_range(5.0..40.0), rng.gen_range(1.5..3.0))
            }
        })
        .expect("the default models on class C");
        let with = if extras { " with inerters and bars" } else { "" };
        println!(
            "{family}{with}: {cases} designs and roads, {:.1} frequencies per design; worst driving {:.2e} ({})",
            a.frequencies, a.driving.0, a.driving.1
        );
        for (name, worst, at) in &a.passengers {
            println!("    passenger {name}: worst {worst:.2e} ({at})");
        }
    }
}
