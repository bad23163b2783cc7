//! Solves a test problem with NSGA-II and writes the final non-dominated objective vectors.
//!
//! `cargo run --release -p moea --example solve -- --problem zdt1 --seed 1 --pop 100
//!  --generations 250 [--scheme sbx-pm|paper] --out front.csv`

use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::Parser;
use moea::problems::{Dtlz, Zdt};
use moea::{
    indicators::hypervolume, run, Algorithm, ArithmeticGaussian, Nsga2, Problem, SbxPm,
    Termination, Variation,
};
use rand::SeedableRng;

#[derive(Parser)]
struct Args {
    /// zdt1, zdt2, zdt3, zdt4, zdt6, dtlz1, dtlz2 (3 objectives).
    #[arg(long)]
    problem: String,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    #[arg(long, default_value_t = 100)]
    pop: usize,
    #[arg(long, default_value_t = 250)]
    generations: usize,
    /// sbx-pm or arithmetic-gaussian.
    #[arg(long, default_value = "sbx-pm")]
    scheme: String,
    /// Output CSV of the final front (header f1,f2,…).
    #[arg(long)]
    out: Option<std::path::PathBuf>,
}

fn solve<P: Problem>(p: &P, a: &Args, front_hv: f64) -> Result<()> {
    let variation = match a.scheme.as_str() {
        "sbx-pm" => Variation::SbxPm(SbxPm::default()),
        "arithmetic-gaussian" => Variation::ArithmeticGaussian(ArithmeticGaussian::default()),
        s => bail!("unknown --scheme {s:?}: expected sbx-pm or arithmetic-gaussian"),
    };
    let t = Instant::now();
    let mut alg = Nsga2::new(p, a.pop, variation, rand_chacha::ChaCha8Rng::seed_from_u64(a.seed))?;
    run(&mut alg, &[Termination::Generations(a.generations)], |_| {})?;
    let wall = t.elapsed();
    let mut front = alg.state().front_objectives();
    front.sort_by(|x, y| x[0].total_cmp(&y[0]));
    let m = p.objectives();
    let hv = hypervolume(&front, &vec![1.1; m]);
    if let Some(out) = &a.out {
        let mut text = (1..=m).map(|i| format!("f{i}")).collect::<Vec<_>>().join(",");
        text.push('\n');
        for f in &front {
            text.push_str(&f.iter().map(|v| format!("{v:?}")).collect::<Vec<_>>().join(","));
            text.push('\n');
        }
        std::fs::write(out, text).with_context(|| format!("cannot write {}", out.display()))?;
    }
    println!(
        "{}: {} points, hypervolume {:.6} (ref 1.1; analytic front {:.6}, ratio {:.4}), {} evaluations, wall {:.1} ms",
        a.problem,
        front.len(),
        hv,
        front_hv,
        hv / front_hv,
        alg.state().evaluations(),
        wall.as_secs_f64() * 1e3
    );
    Ok(())
}

fn main() -> Result<()> {
    let a = Args::parse();
    let zdt = |z: Zdt| (z, z.front_hypervolume(1.1));
    match a.problem.as_str() {
        "zdt1" => {
            let (p, h) = zdt(Zdt::Zdt1);
            solve(&p, &a, h)
        }
        "zdt2" => {
            let (p, h) = zdt(Zdt::Zdt2);
            solve(&p, &a, h)
        }
        "zdt3" => {
            let (p, h) = zdt(Zdt::Zdt3);
            solve(&p, &a, h)
        }
        "zdt4" => {
            let (p, h) = zdt(Zdt::Zdt4);
            solve(&p, &a, h)
        }
        "zdt6" => {
            let (p, h) = zdt(Zdt::Zdt6);
            solve(&p, &a, h)
        }
        "dtlz1" => {
            let p = Dtlz::dtlz1(3);
            solve(&p, &a, p.front_hypervolume(1.1))
        }
        "dtlz2" => {
            let p = Dtlz::dtlz2(3);
            solve(&p, &a, p.front_hypervolume(1.1))
        }
        s => {
            bail!("unknown --problem {s:?}: expected zdt1, zdt2, zdt3, zdt4, zdt6, dtlz1 or dtlz2")
        }
    }
}
