//! The default study's X and Y points against a separate single-objective search: each
//! front's best first (second) metric must be within 0.5 % of that metric's minimum over the
//! bounds. The single-objective search is a genetic algorithm (NSGA-II with one objective,
//! 40 × 80) from two seeds, each polished by a compass search down to 1e-5 of every range.

mod common;

use moea::{run, Algorithm, Evaluation, Nsga2, Outcome, Problem, SbxPm, Termination, Variation};
use rand::SeedableRng;
use ride::{evaluate, Design, DesignBounds, Metric, Road, SimOptions, Vehicle};

struct One(Metric);

impl Problem for One {
    type Error = ride::RideError;
    fn bounds(&self) -> Vec<(f64, f64)> {
        DesignBounds::default().pairs()
    }
    fn objectives(&self) -> usize {
        1
    }
    fn evaluate(&self, x: &[f64]) -> Result<Outcome, Self::Error> {
        Ok(Evaluation::objectives(vec![value(self.0, x)]).into())
    }
}

fn value(m: Metric, x: &[f64]) -> f64 {
    let d = Design::try_from(x).unwrap();
    evaluate(&Vehicle::default(), &d, &Road::paper_step(), SimOptions::default())
        .unwrap()
        .metrics
        .get(m)
}

/// Compass search from `x`: ±step on each variable, halving the step when nothing improves.
fn polish(m: Metric, mut x: Vec<f64>, bounds: &[(f64, f64)]) -> (f64, Vec<f64>) {
    let mut best = value(m, &x);
    let mut step = 0.1;
    while step > 1e-5 {
        let mut improved = false;
        for i in 0..x.len() {
            for dir in [-1.0, 1.0] {
                let (lo, hi) = bounds[i];
                let mut y = x.clone();
                y[i] = (y[i] + dir * step * (hi - lo)).clamp(lo, hi);
                let v = value(m, &y);
                if v < best {
                    best = v;
                    x = y;
                    improved = true;
                }
            }
        }
        if !improved {
            step /= 2.0;
        }
    }
    (best, x)
}

fn single_objective_minimum(m: Metric) -> f64 {
    let p = One(m);
    (1..=2)
        .map(|seed| {
            let rng = rand_chacha::ChaCha8Rng::seed_from_u64(100 + seed);
            let mut alg = Nsga2::new(&p, 40, Variation::SbxPm(SbxPm::default()), rng).unwrap();
            run(&mut alg, &[Termination::Generations(80)], |_| {}).unwrap();
            let pop = alg.state().population();
            let best = pop.iter().min_by(|a, b| a.f[0].total_cmp(&b.f[0])).unwrap();
            polish(m, best.x.clone(), &p.bounds()).0
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn x_and_y_of_every_default_front_reach_the_single_objective_minima() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("paper");
    common::run_ok(&["reproduce", "--out", out.to_str().unwrap(), "--quiet"]);
    let minima: Vec<f64> = Metric::ALL.iter().map(|&m| single_objective_minimum(m)).collect();
    let mut worst: f64 = 0.0;
    for pair in ["SA-TF", "SA-TV", "SA-SD", "PA-TF", "RA-TF"] {
        let text = std::fs::read_to_string(out.join("fronts").join(format!("{pair}.csv"))).unwrap();
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let rows: Vec<Vec<f64>> =
            lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
        for code in pair.split('-') {
            let m = Metric::from_code(code).unwrap();
            let c = header.iter().position(|h| *h == code).unwrap();
            let front_best = rows.iter().map(|r| r[c]).fold(f64::INFINITY, f64::min);
            let single = minima[m as usize];
            let excess = front_best / single - 1.0;
            eprintln!("{pair}: best {code} on the front {front_best:.6} vs single-objective {single:.6} ({:+.4} %)", 100.0 * excess);
            worst = worst.max(excess);
            assert!(
                excess <= 0.005,
                "{pair}: {code} {front_best} is {:.3} % above the minimum {single}",
                100.0 * excess
            );
        }
    }
    eprintln!("largest excess over the single-objective minima: {:+.4} %", 100.0 * worst);
}
