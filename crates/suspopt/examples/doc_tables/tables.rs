//! The tables of figures in docs/, made from study directories: each table is the Markdown
//! that [`generate`] returns for its arguments, the same whether the `doc_tables` example
//! prints it or the docs test (`tests/docs.rs`) compares it with the text in a doc.
//!
//! | arguments | the table |
//! |---|---|
//! | `convergence DIR` | hypervolume of each study of DIR at 0, ¼, ½, ¾ and all of its generations (`history/<study>.csv`), and the relative change over the last quarter |
//! | `extremes DIR` | each two-objective front's best value of each of its objectives against that metric's minimum by a separate single-objective search (GA from two seeds, each polished by a compass search) on DIR's car, bounds and road |
//! | `bumps DIR` | the peak seat acceleration and the vibration dose value of DIR's response point (Z1) and of W on the paper's two bump roads (a `reproduce` directory) |
//! | `schemes DIR...` | the final hypervolume of each study in runs that differ in their variation scheme only, the largest in bold |
//! | `projection PAIRS SIX...` | the X and Y points of the five pairs of PAIRS (a `reproduce` directory) against the front of each six-objective run SIX |
//!
//! Numbers are rounded to significant digits as the table states; nothing depends on the
//! machine or the wall time.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use moea::{run, Algorithm, Evaluation, Nsga2, Outcome, Problem, SbxPm, Termination, Variation};
use rand::SeedableRng;
use ride::{AnyRoad, Design, DesignBounds, Metric, Road, SimOptions, Vehicle};
use suspopt::studydir::csvfile::CsvFile;
use suspopt::studydir::{StudyDir, Summary};

/// What went wrong, for a person: the file or argument and why.
pub type Result<T> = std::result::Result<T, String>;

/// The usage line of the generator.
pub const USAGE: &str =
    "doc_tables convergence DIR | extremes DIR | bumps DIR | schemes DIR DIR... | projection PAIRS SIX...";

/// The Markdown of the table that `args` name, its directories relative to `base`. Ends with
/// a newline.
pub fn generate(base: &Path, args: &[String]) -> Result<String> {
    let dirs: Vec<PathBuf> = args.iter().skip(1).map(|a| base.join(a)).collect();
    let named = |i: usize| args.get(i + 1).map(String::as_str).unwrap_or("");
    match (args.first().map(String::as_str), dirs.len()) {
        (Some("convergence"), 1) => convergence(&dirs[0]),
        (Some("extremes"), 1) => extremes(&dirs[0]),
        (Some("bumps"), 1) => bumps(&dirs[0]),
        (Some("schemes"), n) if n >= 2 => schemes(&dirs),
        (Some("projection"), n) if n >= 2 => {
            let names: Vec<&str> = (1..n).map(named).collect();
            projection(&dirs[0], &dirs[1..], &names)
        }
        _ => Err(format!("usage: {USAGE} (got {args:?})")),
    }
}

fn summary(dir: &Path) -> Result<Summary> {
    Summary::read(&StudyDir::new(dir).summary()).map_err(|e| e.to_string())
}

fn csv(path: &Path) -> Result<CsvFile> {
    CsvFile::read(path).map_err(|e| e.to_string())
}

/// The numbers of one column of a CSV file.
fn column(file: &CsvFile, name: &str) -> Result<Vec<f64>> {
    let c = file.column(name).map_err(|e| e.to_string())?;
    file.rows().map(|r| r.number(c).map_err(|e| e.to_string())).collect()
}

/// `v` to `digits` significant digits, in fixed notation.
fn sig(v: f64, digits: i32) -> String {
    let magnitude = if v == 0.0 { 0 } else { v.abs().log10().floor() as i32 };
    let decimals = (digits - 1 - magnitude).max(0) as usize;
    format!("{v:.decimals$}")
}

/// A relative change in scientific notation with two significant digits.
fn relative(change: f64) -> String {
    format!("{change:.1e}")
}

fn convergence(dir: &Path) -> Result<String> {
    let s = summary(dir)?;
    let g = s.generations;
    let at = [0, g / 4, g / 2, 3 * g / 4, g];
    let mut out = format!(
        "| study | gen {} | {} | {} | {} | {} | change {}→{} |\n|---|---|---|---|---|---|---|\n",
        at[0], at[1], at[2], at[3], at[4], at[3], at[4]
    );
    for st in &s.studies {
        let file = csv(&StudyDir::new(dir).history(&st.study))?;
        let generation = column(&file, "generation")?;
        let hypervolume = column(&file, "hypervolume")?;
        let hv = |n: usize| -> Result<f64> {
            generation.iter().position(|&x| x == n as f64).map(|k| hypervolume[k]).ok_or_else(
                || {
                    format!(
                        "{}: no generation {n}",
                        StudyDir::new(dir).history(&st.study).display()
                    )
                },
            )
        };
        let values: Vec<f64> = at.iter().map(|&n| hv(n)).collect::<Result<_>>()?;
        let _ = write!(out, "| {} |", st.study);
        for v in &values {
            let _ = write!(out, " {} |", sig(*v, 6));
        }
        let _ = writeln!(out, " {} |", relative(values[4] / values[3] - 1.0));
    }
    Ok(out)
}

/// The bounds of a run of the paper's six design variables.
fn paper_bounds(s: &Summary) -> Result<DesignBounds> {
    let car = s.config.car().map_err(|e| e.to_string())?;
    if car.names() != ride::DESIGN_VARIABLES {
        return Err(format!("the run designs {}, not the paper's six variables", car.header()));
    }
    let b = car.variables.bounds();
    let r = |k: usize| ride::Range { lower: b[k].0, upper: b[k].1 };
    Ok(DesignBounds {
        k_front: r(0),
        k_rear: r(1),
        c_front: r(2),
        c_rear: r(3),
        k_seat: r(4),
        c_seat: r(5),
    })
}

/// One metric of the run's car on its road, minimised over its bounds.
struct OneMetric {
    metric: Metric,
    vehicle: Vehicle,
    road: Road,
    bounds: DesignBounds,
}

impl OneMetric {
    fn value(&self, x: &[f64]) -> std::result::Result<f64, ride::RideError> {
        let d = Design::try_from(x)?;
        Ok(ride::evaluate(&self.vehicle, &d, &self.road, SimOptions::default())?
            .metrics
            .get(self.metric))
    }

    /// Compass search from `x`: ±step of each variable's range, halving the step when no
    /// move improves, down to 1e-5 of every range.
    fn polish(&self, mut x: Vec<f64>) -> std::result::Result<f64, ride::RideError> {
        let bounds = self.bounds();
        let mut best = self.value(&x)?;
        let mut step = 0.1;
        while step > 1e-5 {
            let mut improved = false;
            for i in 0..x.len() {
                for dir in [-1.0, 1.0] {
                    let (lo, hi) = bounds[i];
                    let mut y = x.clone();
                    y[i] = (y[i] + dir * step * (hi - lo)).clamp(lo, hi);
                    let v = self.value(&y)?;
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
        Ok(best)
    }

    /// The least value found by NSGA-II with this one objective (population 40, 80
    /// generations, seeds 101 and 102), each run's best polished by [`OneMetric::polish`].
    fn minimum(&self) -> Result<f64> {
        let mut best = f64::INFINITY;
        for seed in [101, 102] {
            let rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            let mut alg = Nsga2::new(self, 40, Variation::SbxPm(SbxPm::default()), rng)
                .map_err(|e| e.to_string())?;
            run(&mut alg, &[Termination::Generations(80)], |_| {}).map_err(|e| e.to_string())?;
            let start = alg
                .state()
                .population()
                .iter()
                .min_by(|a, b| a.f[0].total_cmp(&b.f[0]))
                .map(|i| i.x.clone())
                .ok_or("an empty population")?;
            best = best.min(self.polish(start).map_err(|e| e.to_string())?);
        }
        Ok(best)
    }
}

impl Problem for OneMetric {
    type Error = ride::RideError;
    fn bounds(&self) -> Vec<(f64, f64)> {
        self.bounds.pairs()
    }
    fn objectives(&self) -> usize {
        1
    }
    fn evaluate(&self, x: &[f64]) -> std::result::Result<Outcome, Self::Error> {
        Ok(Evaluation::objectives(vec![self.value(x)?]).into())
    }
}

/// The studies of a run whose two objectives are both peak metrics, with those metrics.
fn pairs(s: &Summary) -> Vec<(String, [Metric; 2])> {
    s.studies
        .iter()
        .filter_map(|st| {
            let codes: Vec<String> = st.objectives.iter().map(|o| o.to_string()).collect();
            match codes.as_slice() {
                [a, b] => Some((st.study.clone(), [Metric::from_code(a)?, Metric::from_code(b)?])),
                _ => None,
            }
        })
        .collect()
}

fn extremes(dir: &Path) -> Result<String> {
    let s = summary(dir)?;
    let road = match s.config.road() {
        AnyRoad::Time(r) if s.config.scenarios.is_empty() => r.clone(),
        _ => {
            return Err(format!(
                "{}: extremes needs a study on one road of a given shape",
                dir.display()
            ))
        }
    };
    let pairs = pairs(&s);
    let mut minima = [None; 6];
    let mut out = String::from(
        "| front | first metric: front vs single-objective | second metric |\n|---|---|---|\n",
    );
    for (study, metrics) in &pairs {
        let front = csv(&StudyDir::new(dir).front(study))?;
        let _ = write!(out, "| {study} |");
        for m in metrics {
            let single = match minima[*m as usize] {
                Some(v) => v,
                None => {
                    let one = OneMetric {
                        metric: *m,
                        vehicle: s.config.model.vehicle().unwrap_or_default(),
                        road: road.clone(),
                        bounds: paper_bounds(&s)?,
                    };
                    let v = one.minimum()?;
                    minima[*m as usize] = Some(v);
                    v
                }
            };
            let best = column(&front, m.code())?.into_iter().fold(f64::INFINITY, f64::min);
            let _ = write!(
                out,
                " {} {} vs {} ({:+.4} %) |",
                m.code(),
                sig(best, 7),
                sig(single, 7),
                100.0 * (best / single - 1.0)
            );
        }
        out.push('\n');
    }
    Ok(out)
}

fn bumps(dir: &Path) -> Result<String> {
    let s = summary(dir)?;
    let (Some(roads), Some(point)) = (s.bump_roads, s.response_point) else {
        return Err(format!(
            "{}: no bump-road results (a reproduce directory has them)",
            dir.display()
        ));
    };
    let p = point.point;
    let mut out = format!(
        "| road | {p} peak SA [m/s²] | W peak SA [m/s²] | {p} better by | {p} VDV_SA [m/s^1.75] | W VDV_SA [m/s^1.75] |\n|---|---|---|---|---|---|\n"
    );
    for (name, b) in
        [("bumps-low (2 bumps, 1 Hz)", roads.low), ("bumps-high (10 bumps, 50 Hz)", roads.high)]
    {
        let vdv = |c: Option<[f64; 4]>| c.map(|c| sig(c[1], 4)).unwrap_or_else(|| "–".into());
        let _ = writeln!(
            out,
            "| {name} | {} | {} | {:.1} % | {} | {} |",
            sig(b.point_sa, 4),
            sig(b.w_sa, 4),
            b.improvement_percent,
            vdv(b.point_comfort),
            vdv(b.w_comfort)
        );
    }
    Ok(out)
}

fn schemes(dirs: &[PathBuf]) -> Result<String> {
    let runs: Vec<Summary> = dirs.iter().map(|d| summary(d)).collect::<Result<_>>()?;
    let first = &runs[0];
    for (d, r) in dirs.iter().zip(&runs) {
        if (r.seed, r.population, r.generations, r.studies.len())
            != (first.seed, first.population, first.generations, first.studies.len())
        {
            return Err(format!(
                "{}: another seed, population, budget or set of studies than {}",
                d.display(),
                dirs[0].display()
            ));
        }
    }
    let mut out = String::from("| study |");
    for r in &runs {
        let _ = write!(out, " `{}` |", r.variation_scheme.name());
    }
    out.push_str("\n|---|");
    out.push_str(&"---|".repeat(runs.len()));
    out.push('\n');
    let mut wins = vec![0usize; runs.len()];
    for (k, st) in first.studies.iter().enumerate() {
        let hv: Vec<f64> = runs.iter().map(|r| r.studies[k].final_hypervolume).collect();
        let top = (0..hv.len()).max_by(|&a, &b| hv[a].total_cmp(&hv[b])).unwrap_or(0);
        wins[top] += 1;
        let _ = write!(out, "| {} |", st.study);
        for (j, v) in hv.iter().enumerate() {
            let v = sig(*v, 7);
            let _ = if j == top { write!(out, " **{v}** |") } else { write!(out, " {v} |") };
        }
        out.push('\n');
    }
    out.push_str("\nLargest final hypervolume: ");
    let tally: Vec<String> = runs
        .iter()
        .zip(&wins)
        .map(|(r, w)| format!("`{}` in {w} of {}", r.variation_scheme.name(), first.studies.len()))
        .collect();
    out.push_str(&tally.join(", "));
    out.push_str(".\n");
    Ok(out)
}

/// A point's own objective and the pair it is measured in.
struct PairPoint {
    label: String,
    own: &'static str,
    pair: [&'static str; 2],
    values: [f64; 2],
    own_value: f64,
}

fn pair_points(pairs_dir: &Path) -> Result<Vec<PairPoint>> {
    let s = summary(pairs_dir)?;
    let points = csv(&StudyDir::new(pairs_dir).points())?;
    let label_column = points.column("point").map_err(|e| e.to_string())?;
    let mut out = Vec::new();
    for (k, (_, [a, b])) in pairs(&s).into_iter().enumerate() {
        for (prefix, own) in [("X", a), ("Y", b)] {
            let label = format!("{prefix}{}", k + 1);
            let row = points
                .rows()
                .find(|r| r.text(label_column) == label)
                .ok_or_else(|| format!("{}: no point {label}", points.path().display()))?;
            let num = |m: Metric| row.number_of(m.code()).map_err(|e| e.to_string());
            out.push(PairPoint {
                label,
                own: own.code(),
                pair: [a.code(), b.code()],
                values: [num(a)?, num(b)?],
                own_value: num(own)?,
            });
        }
    }
    Ok(out)
}

fn projection(pairs_dir: &Path, six: &[PathBuf], names: &[&str]) -> Result<String> {
    let points = pair_points(pairs_dir)?;
    let mut out = String::from(
        "| run (population × generations, directions, evaluations) | best of each objective on the six-objective front vs the best X or Y of its pairs | X and Y points with a front design within 1 % in both objectives of their pair |\n|---|---|---|\n",
    );
    for (dir, name) in six.iter().zip(names) {
        let s = summary(dir)?;
        let st = s.studies.first().ok_or("no study")?;
        let front = csv(&StudyDir::new(dir).front(&st.study))?;
        let mut best_of = Vec::new();
        for m in Metric::ALL {
            let own: Vec<f64> =
                points.iter().filter(|p| p.own == m.code()).map(|p| p.own_value).collect();
            if own.is_empty() {
                continue;
            }
            let reference = own.into_iter().fold(f64::INFINITY, f64::min);
            let best = column(&front, m.code())?.into_iter().fold(f64::INFINITY, f64::min);
            best_of.push(format!("{} {:+.2} %", m.code(), 100.0 * (best / reference - 1.0)));
        }
        let mut matched = Vec::new();
        let mut missed = Vec::new();
        for p in &points {
            let a = column(&front, p.pair[0])?;
            let b = column(&front, p.pair[1])?;
            let near =
                a.iter().zip(&b).any(|(x, y)| *x <= 1.01 * p.values[0] && *y <= 1.01 * p.values[1]);
            if near { &mut matched } else { &mut missed }.push(p.label.clone());
        }
        let which = if matched.is_empty() {
            "none".to_string()
        } else if matched.len() * 2 <= points.len() {
            matched.join(", ")
        } else if missed.is_empty() {
            "all".to_string()
        } else {
            format!("all but {}", missed.join(", "))
        };
        let directions = st.directions.map(|d| format!(", {d} directions")).unwrap_or_default();
        let _ = writeln!(
            out,
            "| `{name}`: {} × {}{directions}, {} | {} | {} of {}: {which} |",
            s.population,
            s.generations,
            st.evaluations,
            best_of.join(", "),
            matched.len(),
            points.len(),
        );
    }
    Ok(out)
}
