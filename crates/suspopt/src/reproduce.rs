//! `suspopt reproduce` (the paper's study, SPEC §5) and `suspopt optimize` (custom studies):
//! running the studies and writing every output file.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use ride::{Design, Metric, RideMetrics, Road, SimOptions, DESIGN_VARIABLES};
use serde_json::json;

use crate::cli::{OptimizeArgs, ReproduceArgs, StudyArgs};
use crate::commands::{front_header, load_config, road as road_from_args};
use crate::config::{Config, PerMetric};
use crate::objectives::{Constraint, Objective, SuspensionProblem, Weighting};
use crate::output::write_atomic;
use crate::study::{Progress, StudyResult, StudyRun};
use crate::tables::{self, PointRow};
use crate::InputError;

/// Marks an output directory as written by suspopt (so it may be overwritten or resumed).
const MARKER: &str = ".suspopt-study";

/// Prepares the output directory: refuses a non-empty directory that is not ours.
pub fn prepare_out_dir(dir: &Path, force: bool) -> Result<()> {
    if dir.exists() {
        let ours = dir.join(MARKER).exists();
        let empty = std::fs::read_dir(dir)
            .with_context(|| format!("cannot read {}", dir.display()))?
            .next()
            .is_none();
        if !ours && !empty && !force {
            return Err(InputError::error(format!(
                "--out {}: the directory is not empty and was not written by suspopt; give --force to write into it anyway",
                dir.display()
            )));
        }
    }
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    remove_stale_temporaries(dir)?;
    write_atomic(&dir.join(MARKER), b"written by suspopt\n")
}

/// Removes the temporary files an interrupted run may have left (`.NAME.tmpPID`, see
/// [`write_atomic`]) from a directory of ours and its subdirectories.
fn remove_stale_temporaries(dir: &Path) -> Result<()> {
    for e in std::fs::read_dir(dir).with_context(|| format!("cannot read {}", dir.display()))? {
        let p = e?.path();
        let name = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        if p.is_dir() {
            remove_stale_temporaries(&p)?;
        } else if name.starts_with('.')
            && name
                .rsplit_once(".tmp")
                .is_some_and(|(_, pid)| pid.chars().all(|c| c.is_ascii_digit()) && !pid.is_empty())
        {
            std::fs::remove_file(&p).with_context(|| format!("cannot remove {}", p.display()))?;
        }
    }
    Ok(())
}

/// Applies the command-line overrides to the config's study settings.
fn apply_overrides(config: &mut Config, a: &StudyArgs) -> Result<()> {
    let s = &mut config.study;
    if let Some(v) = a.seed {
        s.seed = v;
    }
    if let Some(v) = a.pop {
        s.population = v;
    }
    if let Some(v) = a.generations {
        s.generations = v;
    }
    if let Some(v) = a.scheme {
        s.scheme = v;
    }
    if let Some(v) = a.knee {
        s.knee = v;
    }
    config.validate().map_err(InputError::wrap)
}

fn progress(quiet: bool) -> Progress {
    if quiet {
        Progress::Quiet
    } else {
        Progress::Auto
    }
}

fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool> {
    Ok(rayon::ThreadPoolBuilder::new().num_threads(threads.unwrap_or(0)).build()?)
}

/// `suspopt reproduce`.
pub fn reproduce_cmd(a: &ReproduceArgs) -> Result<()> {
    let mut config = load_config(&a.study.config)?;
    apply_overrides(&mut config, &a.study)?;
    if a.study.resume && !a.out.join(MARKER).exists() {
        return Err(InputError::error(format!(
            "--resume: {} holds no suspopt study to resume",
            a.out.display()
        )));
    }
    prepare_out_dir(&a.out, a.study.force || a.study.resume)?;
    let pool = thread_pool(a.study.threads)?;
    pool.install(|| reproduce(&config, &a.out, a.study.resume, progress(a.study.quiet)))
}

/// Study `index` of a run: its seed is the base seed + index; checkpoints go to `checkpoints`.
fn study_run<'a>(
    config: &Config,
    name: String,
    problem: SuspensionProblem,
    index: u64,
    checkpoints: &'a Path,
    resume: bool,
    progress: Progress,
) -> StudyRun<'a> {
    StudyRun {
        name,
        problem,
        seed: config.study.seed + index,
        population: config.study.population,
        generations: config.study.generations,
        scheme: config.study.scheme,
        knee: config.study.knee,
        checkpoint_dir: Some(checkpoints),
        resume,
        progress,
    }
}

/// Runs the paper's whole study into `out`.
pub fn reproduce(config: &Config, out: &Path, resume: bool, progress: Progress) -> Result<()> {
    let start = Instant::now();
    let checkpoints = out.join("checkpoints");
    let mut results: Vec<StudyResult> = Vec::new();
    let problem = |objectives: Vec<Objective>, weighting: Option<Weighting>| SuspensionProblem {
        vehicle: config.vehicle,
        bounds: config.bounds,
        road: config.road.clone(),
        objectives,
        constraints: Vec::new(),
        weighting,
    };
    for (k, pair) in config.study.pairs.iter().enumerate() {
        let objectives: Vec<Objective> = pair.iter().map(|c| c.parse()).collect::<Result<_>>()?;
        let name = format!("{}-{}", pair[0], pair[1]);
        let run = study_run(
            config,
            name,
            problem(objectives, None),
            k as u64,
            &checkpoints,
            resume,
            progress,
        );
        let r = run.run()?;
        write_study_files(out, &r, None)?;
        results.push(r);
    }
    // Scales: each metric's minimum over the fronts that optimise it.
    let mut scales = [f64::NAN; 6];
    for m in Metric::ALL {
        let best = results
            .iter()
            .filter(|r| r.objectives.contains(&Objective::Metric(m)))
            .flat_map(|r| r.front.iter().map(move |p| p.metrics.get(m)))
            .fold(f64::INFINITY, f64::min);
        if !best.is_finite() {
            bail!(
                "no double-objective study minimises {}: the weighted sums need its scale",
                m.code()
            );
        }
        scales[m as usize] = best;
    }
    let weighting = Weighting { scales, weights: config.study.weights.to_array() };
    let run = study_run(
        config,
        "SNC-SNS".into(),
        problem(vec![Objective::Snc, Objective::Sns], Some(weighting)),
        config.study.pairs.len() as u64,
        &checkpoints,
        resume,
        progress,
    );
    let weighted = run.run()?;
    write_study_files(out, &weighted, Some(&weighting))?;
    results.push(weighted);

    let w =
        ride::evaluate(&config.vehicle, &Design::W, &config.road, SimOptions::default())?.metrics;
    write_tables(out, &results, &w)?;
    let bumps = write_responses(config, out, &results[0])?;
    let total = start.elapsed().as_secs_f64();
    let summary = json!({
        "suspopt": env!("CARGO_PKG_VERSION"),
        "command": "reproduce",
        "seed": config.study.seed,
        "seeds": results.iter().map(|r| json!({"study": r.name, "seed": r.seed})).collect::<Vec<_>>(),
        "population": config.study.population,
        "generations": config.study.generations,
        "variation_scheme": config.study.scheme,
        "knee_method": config.study.knee,
        "scales": PerMetric::from_array(scales),
        "weights": config.study.weights,
        "studies": results.iter().map(study_summary).collect::<Vec<_>>(),
        "W": w,
        "bump_roads": bumps,
        "wall_time_s": { "total": total, "per_study": results.iter().map(|r| json!({"study": r.name, "seconds": r.wall_time})).collect::<Vec<_>>() },
        "config": config,
    });
    write_atomic(
        &out.join("summary.json"),
        (serde_json::to_string_pretty(&summary)? + "\n").as_bytes(),
    )?;
    crate::report::write_report(out)?;
    if progress != Progress::Quiet {
        eprintln!("wrote {} in {total:.1} s", out.display());
    }
    Ok(())
}

fn study_summary(r: &StudyResult) -> serde_json::Value {
    let last = r.history.last().expect("history");
    json!({
        "study": r.name,
        "objectives": r.objectives.iter().map(|o| o.code()).collect::<Vec<_>>(),
        "seed": r.seed,
        "generations": last.generation,
        "evaluations": r.evaluations,
        "front_size": r.front.len(),
        "reference_point": r.reference,
        "final_hypervolume": last.hypervolume,
    })
}

/// `fronts/<name>.csv` and `history/<name>.csv`.
pub fn write_study_files(out: &Path, r: &StudyResult, weighting: Option<&Weighting>) -> Result<()> {
    let extra: Vec<Objective> =
        r.objectives.iter().copied().filter(|o| !matches!(o, Objective::Metric(_))).collect();
    let mut text = front_header();
    for o in &extra {
        text.push(',');
        text.push_str(o.code());
    }
    text.push('\n');
    for p in &r.front {
        text.push_str(&crate::commands::front_row(&p.design, &p.metrics));
        for o in &extra {
            let _ = write!(text, ",{:?}", o.value(&p.metrics, weighting));
        }
        text.push('\n');
    }
    write_atomic(&out.join("fronts").join(format!("{}.csv", r.name)), text.as_bytes())?;
    let codes: Vec<&str> = r.objectives.iter().map(|o| o.code()).collect();
    let mut h = format!(
        "# suspopt {}, study {}, seed {}; hypervolume reference point: {} (1.1 × the worst of the initial population)\n",
        env!("CARGO_PKG_VERSION"),
        r.name,
        r.seed,
        codes
            .iter()
            .zip(&r.reference)
            .map(|(c, v)| format!("{c}={v:?}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(
        h,
        "generation,evaluations,hypervolume,{}",
        codes.iter().map(|c| format!("best_{c}")).collect::<Vec<_>>().join(",")
    );
    for row in &r.history {
        let _ = writeln!(
            h,
            "{},{},{:?},{}",
            row.generation,
            row.evaluations,
            row.hypervolume,
            row.best.iter().map(|v| format!("{v:?}")).collect::<Vec<_>>().join(",")
        );
    }
    write_atomic(&out.join("history").join(format!("{}.csv", r.name)), h.as_bytes())
}

/// The X, Y, Z points of every study (for more than two objectives: the best point of
/// each objective, then Z).
pub fn points(results: &[StudyResult]) -> Vec<PointRow> {
    let mut rows = Vec::new();
    for (k, r) in results.iter().enumerate() {
        // The paper numbers its studies' points (X1 … Z6); a single study's are X, Y, Z.
        let n = if results.len() > 1 { (k + 1).to_string() } else { String::new() };
        let mut named: Vec<(String, usize)> = if r.objectives.len() == 2 {
            vec![(format!("X{n}"), r.extremes[0]), (format!("Y{n}"), r.extremes[1])]
        } else {
            r.extremes.iter().zip(&r.objectives).map(|(&i, o)| (format!("best {o}"), i)).collect()
        };
        named.push((format!("Z{n}"), r.knee));
        for (name, i) in named {
            let p = &r.front[i];
            rows.push((r.name.clone(), name, p.f.clone(), p.design, p.metrics));
        }
    }
    rows
}

/// `points.csv`: study, point, F1..Fm, the design and the six metrics, full precision.
fn write_points(out: &Path, rows: &[PointRow]) -> Result<()> {
    let m = rows.first().map_or(2, |r| r.2.len());
    let fs: Vec<String> = (1..=m).map(|k| format!("F{k}")).collect();
    let mut csv = format!("study,point,{},{}", fs.join(","), DESIGN_VARIABLES.join(","));
    for q in Metric::ALL {
        csv.push(',');
        csv.push_str(q.code());
    }
    csv.push('\n');
    for (study, point, f, d, metrics) in rows {
        let f: Vec<String> = f.iter().map(|v| format!("{v:?}")).collect();
        let _ = writeln!(
            csv,
            "{study},{point},{},{}",
            f.join(","),
            crate::commands::front_row(d, metrics)
        );
    }
    write_atomic(&out.join("points.csv"), csv.as_bytes())
}

fn write_tables(out: &Path, results: &[StudyResult], w: &RideMetrics) -> Result<()> {
    let rows = points(results);
    write_points(out, &rows)?;
    let footer = format!(
        "\n_Written by suspopt {}; seeds, budgets and the whole configuration are in summary.json._\n",
        env!("CARGO_PKG_VERSION")
    );
    let t3 = format!(
        "# Table 3: optimum points of every study\n\nF1 and F2 are the study's two objectives (SNC and SNS for the weighted study).\n\n{}",
        tables::table3(&rows).markdown()
    );
    let t4 = format!(
        "# Table 4: metrics of the reference design W on the step road\n\n{}",
        tables::table4(w).markdown()
    );
    let t5 = format!(
        "# Table 5: maximum seat acceleration of W and of Z1..Z6\n\n{}",
        tables::table5(w, &rows).markdown()
    );
    for (name, mut text) in [("table3.md", t3), ("table4.md", t4), ("table5.md", t5)] {
        text.push_str(&footer);
        write_atomic(&out.join(name), text.as_bytes())?;
    }
    Ok(())
}

/// Time histories of Z1 and W: the step road (Figs. 9–14) and both bump roads (Figs. 16,
/// 18). Returns the peak seat accelerations on the bump roads.
fn write_responses(config: &Config, out: &Path, first: &StudyResult) -> Result<serde_json::Value> {
    let z1 = first.front[first.knee].design;
    let designs = [("Z1", z1), ("W", Design::W)];
    let sums = |o: &[f64]| -> [f64; 6] {
        let s = |from: usize| o[from..from + 4].iter().map(|v| v.abs()).sum::<f64>();
        [o[0], o[1], o[2], s(3), s(7), s(11)]
    };
    // Step road.
    let step = &config.road;
    let mut hs = Vec::new();
    for (_, d) in &designs {
        let sim = ride::simulator(&config.vehicle, d, SimOptions::default())?;
        hs.push(sim.history(&step.input(&config.vehicle), 0.001, 3.0)?);
    }
    let mut text = format!("# suspopt {}: Z1 and W on the study road; wheel quantities are Σ_i |·| over the four wheels\ntime", env!("CARGO_PKG_VERSION"));
    for (name, _) in &designs {
        for q in ["SA", "PA", "RA", "TF", "TV", "SD"] {
            let _ = write!(text, ",{name}_{q}");
        }
    }
    text.push('\n');
    for k in 0..hs[0].time.len() {
        let _ = write!(text, "{:.4}", hs[0].time[k]);
        for h in &hs {
            for v in sums(&h.outputs[k]) {
                let _ = write!(text, ",{v:e}");
            }
        }
        text.push('\n');
    }
    write_atomic(&out.join("responses").join("step.csv"), text.as_bytes())?;
    // Bump roads.
    let mut peaks = serde_json::Map::new();
    for (name, road, sample, duration) in [
        ("bumps-low", Road::paper_bumps_low(), 0.001, 4.0),
        ("bumps-high", Road::paper_bumps_high(), 0.0002, 1.5),
    ] {
        let input = road.input(&config.vehicle);
        let mut hs = Vec::new();
        let mut sa = Vec::new();
        for (_, d) in &designs {
            let sim = ride::simulator(&config.vehicle, d, SimOptions::default())?;
            hs.push(sim.history(&input, sample, duration)?);
            // Output 0 of the ride simulator is the seat acceleration: its exact peak.
            sa.push(sim.peaks(&input)?.peaks[0].value);
        }
        let mut text = format!(
            "# suspopt {}: seat acceleration of Z1 and W on {}\ntime,r1,Z1_SA,W_SA\n",
            env!("CARGO_PKG_VERSION"),
            crate::commands::road_label(&road)
        );
        for k in 0..hs[0].time.len() {
            let _ = writeln!(
                text,
                "{:.4},{:e},{:e},{:e}",
                hs[0].time[k], hs[0].road[k][0], hs[0].outputs[k][0], hs[1].outputs[k][0]
            );
        }
        write_atomic(&out.join("responses").join(format!("{name}.csv")), text.as_bytes())?;
        peaks.insert(name.into(), json!({"Z1_SA": sa[0], "W_SA": sa[1], "improvement_percent": 100.0 * (sa[1] - sa[0]) / sa[1]}));
    }
    Ok(serde_json::Value::Object(peaks))
}

/// `suspopt optimize`.
pub fn optimize_cmd(a: &OptimizeArgs) -> Result<()> {
    let mut config = load_config(&a.study.config)?;
    apply_overrides(&mut config, &a.study)?;
    let road = road_from_args(&a.road, &config)?;
    let objectives: Vec<Objective> = match &a.objectives {
        Some(list) => list.split(',').map(|s| s.parse()).collect::<Result<_>>(),
        None => config.optimize.objectives.iter().map(|s| s.parse()).collect::<Result<_>>(),
    }
    .map_err(InputError::wrap)?;
    if objectives.len() < 2 {
        return Err(InputError::error(format!(
            "--objectives: {} given, expected two or more",
            objectives.len()
        )));
    }
    let mut sorted = objectives.clone();
    sorted.sort_by_key(|o| o.code());
    sorted.dedup();
    if sorted.len() != objectives.len() {
        return Err(InputError::error("--objectives: an objective is repeated"));
    }
    let constraints: Vec<Constraint> = if a.constraint.is_empty() {
        config.optimize.constraints.clone()
    } else {
        a.constraint.clone()
    }
    .iter()
    .map(|s| s.parse())
    .collect::<Result<_>>()
    .map_err(InputError::wrap)?;
    let weighted = objectives
        .iter()
        .chain(constraints.iter().map(|c| &c.objective))
        .any(|o| matches!(o, Objective::Snc | Objective::Sns));
    let weighting = match (&config.optimize.scales, weighted) {
        (Some(s), _) => Some(Weighting { scales: s.to_array(), weights: config.study.weights.to_array() }),
        (None, true) => {
            return Err(InputError::error(
                "SNC and SNS need scales: give [optimize] scales = { SA = …, PA = …, RA = …, TF = …, TV = …, SD = … } in --config (reproduce writes them to summary.json)",
            ))
        }
        (None, false) => None,
    };
    if a.study.resume && !a.out.join(MARKER).exists() {
        return Err(InputError::error(format!(
            "--resume: {} holds no suspopt study to resume",
            a.out.display()
        )));
    }
    prepare_out_dir(&a.out, a.study.force || a.study.resume)?;
    let name = objectives.iter().map(|o| o.code()).collect::<Vec<_>>().join("-");
    let problem = SuspensionProblem {
        vehicle: config.vehicle,
        bounds: config.bounds,
        road: road.clone(),
        objectives,
        constraints: constraints.clone(),
        weighting,
    };
    let checkpoints: PathBuf = a.out.join("checkpoints");
    let pool = thread_pool(a.study.threads)?;
    let start = Instant::now();
    let r = pool.install(|| {
        let run = study_run(
            &config,
            name,
            problem,
            0,
            &checkpoints,
            a.study.resume,
            progress(a.study.quiet),
        );
        run.run()
    })?;
    write_study_files(&a.out, &r, weighting.as_ref())?;
    write_points(&a.out, &points(std::slice::from_ref(&r)))?;
    let summary = json!({
        "suspopt": env!("CARGO_PKG_VERSION"),
        "command": "optimize",
        "objectives": r.objectives.iter().map(|o| o.code()).collect::<Vec<_>>(),
        "constraints": constraints.iter().map(|c| c.to_string()).collect::<Vec<_>>(),
        "road": road,
        "seed": r.seed,
        "population": config.study.population,
        "generations": config.study.generations,
        "variation_scheme": config.study.scheme,
        "knee_method": config.study.knee,
        "scales": weighting.map(|w| PerMetric::from_array(w.scales)),
        "studies": [study_summary(&r)],
        "wall_time_s": { "total": start.elapsed().as_secs_f64() },
        "config": config,
    });
    write_atomic(
        &a.out.join("summary.json"),
        (serde_json::to_string_pretty(&summary)? + "\n").as_bytes(),
    )?;
    crate::report::write_report(&a.out)?;
    if !a.study.quiet {
        eprintln!("wrote {} ({} designs on the front)", a.out.display(), r.front.len());
    }
    Ok(())
}
