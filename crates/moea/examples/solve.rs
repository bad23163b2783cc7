//! Solves a test problem with NSGA-II or NSGA-III and writes the final non-dominated
//! objective vectors.
//!
//! `cargo run --release -p moea --example solve -- --problem zdt1 --seed 1 --pop 100
//!  --generations 250 [--scheme sbx-pm|arithmetic-gaussian] --out front.csv`
//!
//! `cargo run --release -p moea --example solve -- --algorithm nsga3 --problem dtlz2
//!  --objectives 5 [--partitions 6] --generations 350 --out front.csv`

use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::Parser;
use moea::dominance::lexicographic;
use moea::indicators::{hypervolume, igd};
use moea::problems::{Dtlz, Zdt};
use moea::{
    reference, run, Algorithm, ArithmeticGaussian, Nsga2, Nsga3, Problem, SbxPm, Termination,
    Variation,
};
use rand::SeedableRng;

#[derive(Parser)]
struct Args {
    /// zdt1, zdt2, zdt3, zdt4, zdt6, dtlz1, dtlz2, dtlz3, dtlz4.
    #[arg(long)]
    problem: String,
    /// nsga2 or nsga3.
    #[arg(long, default_value = "nsga2")]
    algorithm: String,
    /// Objectives of a DTLZ problem.
    #[arg(long, default_value_t = 3)]
    objectives: usize,
    /// Das–Dennis partitions of NSGA-III's reference directions (default: Deb & Jain's for
    /// the number of objectives, e.g. 12 for 3, 6 for 5).
    #[arg(long)]
    partitions: Option<usize>,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Population (default 100; NSGA-III: the multiple of 4 at or above the directions).
    #[arg(long)]
    pop: Option<usize>,
    #[arg(long, default_value_t = 250)]
    generations: usize,
    /// sbx-pm (NSGA-III: Deb & Jain's SBX η 30, probability 1) or arithmetic-gaussian.
    #[arg(long, default_value = "sbx-pm")]
    scheme: String,
    /// Output CSV of the final front (header f1,f2,…).
    #[arg(long)]
    out: Option<std::path::PathBuf>,
}

/// What the front is measured against: the analytic front's hypervolume (ref 1.1) and, for
/// DTLZ, its points on the reference directions (IGD).
struct Reference {
    hypervolume: f64,
    igd_front: Option<Vec<Vec<f64>>>,
}

fn solve<P: Problem>(p: &P, a: &Args, reference: &Reference) -> Result<()> {
    let nsga3 = match a.algorithm.as_str() {
        "nsga2" => false,
        "nsga3" => true,
        s => bail!("unknown --algorithm {s:?}: expected nsga2 or nsga3"),
    };
    let variation = match (a.scheme.as_str(), nsga3) {
        ("sbx-pm", false) => Variation::SbxPm(SbxPm::default()),
        ("sbx-pm", true) => Variation::SbxPm(SbxPm::nsga3()),
        ("arithmetic-gaussian", _) => Variation::ArithmeticGaussian(ArithmeticGaussian::default()),
        (s, _) => bail!("unknown --scheme {s:?}: expected sbx-pm or arithmetic-gaussian"),
    };
    let m = p.objectives();
    let rng = rand_chacha::ChaCha8Rng::seed_from_u64(a.seed);
    let t = Instant::now();
    let (front, evaluations) = if nsga3 {
        let directions = match a.partitions {
            Some(k) => reference::das_dennis(m, k)?,
            None => reference::default_directions(m)?,
        };
        let pop = a.pop.unwrap_or(reference::population_for(directions.len()));
        let mut alg = Nsga3::new(p, pop, directions, variation, rng)?;
        run(&mut alg, &[Termination::Generations(a.generations)], |_| {})?;
        (alg.state().front_objectives(), alg.state().evaluations())
    } else {
        let mut alg = Nsga2::new(p, a.pop.unwrap_or(100), variation, rng)?;
        run(&mut alg, &[Termination::Generations(a.generations)], |_| {})?;
        (alg.state().front_objectives(), alg.state().evaluations())
    };
    let wall = t.elapsed();
    let mut front = front;
    front.sort_by(|x, y| lexicographic(x, y));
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
    let igd_text = reference
        .igd_front
        .as_ref()
        .map(|r| format!(", IGD {:.6}", igd(&front, r)))
        .unwrap_or_default();
    println!(
        "{} ({}, {m} objectives): {} points, hypervolume {:.6} (ref 1.1; analytic front {:.6}, ratio {:.4}){igd_text}, {} evaluations, wall {:.1} ms",
        a.problem,
        a.algorithm,
        front.len(),
        hv,
        reference.hypervolume,
        hv / reference.hypervolume,
        evaluations,
        wall.as_secs_f64() * 1e3
    );
    Ok(())
}

fn main() -> Result<()> {
    let a = Args::parse();
    let zdt = |z: Zdt| (z, Reference { hypervolume: z.front_hypervolume(1.1), igd_front: None });
    let z = match a.problem.as_str() {
        "zdt1" => Some(Zdt::Zdt1),
        "zdt2" => Some(Zdt::Zdt2),
        "zdt3" => Some(Zdt::Zdt3),
        "zdt4" => Some(Zdt::Zdt4),
        "zdt6" => Some(Zdt::Zdt6),
        _ => None,
    };
    if let Some(z) = z {
        let (p, r) = zdt(z);
        return solve(&p, &a, &r);
    }
    let kind = match a.problem.as_str() {
        "dtlz1" => 1,
        "dtlz2" => 2,
        "dtlz3" => 3,
        "dtlz4" => 4,
        s => bail!(
            "unknown --problem {s:?}: expected zdt1, zdt2, zdt3, zdt4, zdt6, dtlz1, dtlz2, dtlz3 or dtlz4"
        ),
    };
    if a.objectives < 2 {
        bail!("--objectives {}: expected at least 2", a.objectives);
    }
    let p = Dtlz::new(kind, a.objectives).expect("a DTLZ kind");
    // IGD against the analytic front on a dense set of directions.
    let dense = reference::das_dennis(a.objectives, if a.objectives <= 3 { 99 } else { 12 })?;
    let r =
        Reference { hypervolume: p.front_hypervolume(1.1), igd_front: Some(p.front_on(&dense)) };
    solve(&p, &a, &r)
}
