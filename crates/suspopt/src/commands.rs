//! The ride subcommands: evaluate, simulate, modes, config.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use rayon::prelude::*;
use ride::modal::{modes, FULL_CAR_MODE_LABELS};
use ride::models::{FullCar, COORDINATE_NAMES};
use ride::{evaluate, Design, Evaluation, Metric, Road, SimOptions, DESIGN_VARIABLES};

use crate::cli::{ConfigFile, DesignArgs, EvaluateArgs, Format, ModesArgs, RoadArgs, SimulateArgs};
use crate::config::{Config, DEFAULT_CONFIG, DEFAULT_STUDY};
use crate::designs;
use crate::output::{sig, table, write_atomic};
use crate::InputError;

/// Loads the config file, or the built-in default.
pub fn load_config(c: &ConfigFile) -> Result<Config> {
    match &c.config {
        Some(p) => Config::load(p).map_err(InputError::wrap),
        None => Ok(Config::default()),
    }
}

/// The one design given by `--design NAME` or by all six variable flags.
pub fn single_design(a: &DesignArgs) -> Result<(String, Design)> {
    let flags = [a.k_front, a.k_rear, a.c_front, a.c_rear, a.k_seat, a.c_seat];
    let given = flags.iter().filter(|f| f.is_some()).count();
    if let Some(name) = &a.design {
        if given > 0 {
            return Err(InputError::error(
                "give either --design or the six variable flags, not both",
            ));
        }
        let d = Design::named(name).ok_or_else(|| {
            InputError::error(format!(
                "unknown design {name:?}: expected `w` or the six flags --k-front … --c-seat"
            ))
        })?;
        return Ok((name.to_uppercase(), d));
    }
    if given == 0 {
        return Err(InputError::error("no design: give --design w, or all six of --k-front --k-rear --c-front --c-rear --k-seat --c-seat"));
    }
    let mut x = [0.0; 6];
    for (k, f) in flags.iter().enumerate() {
        x[k] = f.ok_or_else(|| {
            InputError::error(format!(
                "--{} is missing: a design needs all six variables",
                DESIGN_VARIABLES[k].replace('_', "-")
            ))
        })?;
    }
    let d = Design::from_array(x);
    d.validate().map_err(InputError::wrap)?;
    Ok(("custom".into(), d))
}

/// The road from `--road`/`--speed` or the config.
pub fn road(a: &RoadArgs, config: &Config) -> Result<Road> {
    let speed = a.speed.unwrap_or(config.road.speed);
    let mut road = match a.road.as_deref() {
        None => config.road.clone(),
        Some("step") => Road::paper_step(),
        Some("bumps-low") => Road::paper_bumps_low(),
        Some("bumps-high") => Road::paper_bumps_high(),
        Some(file) => {
            let p = Path::new(file);
            if !p.exists() {
                return Err(InputError::error(format!(
                    "--road {file:?}: expected step, bumps-low, bumps-high or an existing CSV file"
                )));
            }
            Road::from_csv(p, speed).map_err(InputError::wrap)?
        }
    };
    road.speed = speed;
    road.validate(config.vehicle.tyre_damping).map_err(InputError::wrap)?;
    Ok(road)
}

/// `suspopt evaluate`.
pub fn evaluate_cmd(a: &EvaluateArgs) -> Result<()> {
    let config = load_config(&a.config)?;
    let road = road(&a.road, &config)?;
    let named: Vec<(String, Design)> = match &a.designs {
        Some(path) => designs::read_csv(path)
            .map_err(InputError::wrap)?
            .into_iter()
            .enumerate()
            .map(|(i, d)| (format!("{}", i + 1), d))
            .collect(),
        None => vec![single_design(&a.design)?],
    };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(a.threads.unwrap_or(0)).build()?;
    let results: Vec<Result<Evaluation>> = pool.install(|| {
        named
            .par_iter()
            .map(|(name, d)| {
                evaluate(&config.vehicle, d, &road, SimOptions::default()).with_context(|| match &a
                    .designs
                {
                    Some(path) => format!("{}, design {name}", path.display()),
                    None => format!("design {name}"),
                })
            })
            .collect()
    });
    let results: Vec<Evaluation> = results.into_iter().collect::<Result<_>>()?;
    let mut out = String::new();
    match a.format {
        Format::Table => {
            let mut header = vec!["design".to_string()];
            header.extend(Metric::ALL.iter().map(|m| format!("{} [{}]", m.code(), m.unit())));
            let rows: Vec<Vec<String>> = named
                .iter()
                .zip(&results)
                .map(|((n, _), e)| {
                    let mut r = vec![n.clone()];
                    r.extend(e.metrics.to_array().iter().map(|v| sig(*v, 5)));
                    r
                })
                .collect();
            out = table(&header, &rows);
        }
        Format::Csv => {
            out.push_str(&front_header());
            out.push('\n');
            for ((_, d), e) in named.iter().zip(&results) {
                out.push_str(&front_row(d, &e.metrics));
                out.push('\n');
            }
        }
        Format::Json => {
            let v: Vec<serde_json::Value> = named
                .iter()
                .zip(&results)
                .map(|((n, d), e)| {
                    serde_json::json!({
                        "design": n, "variables": d, "metrics": e.metrics,
                        "decay_time_s": e.decay_time,
                    })
                })
                .collect();
            out = serde_json::to_string_pretty(&serde_json::json!({
                "suspopt": env!("CARGO_PKG_VERSION"), "road": road, "results": v,
            }))?;
            out.push('\n');
        }
    }
    emit(&out)
}

/// The SPEC §6 header of a front/designs CSV.
pub fn front_header() -> String {
    let mut h: Vec<&str> = DESIGN_VARIABLES.to_vec();
    h.extend(Metric::ALL.iter().map(|m| m.code()));
    h.join(",")
}

/// One CSV row: six design variables, six metrics, full precision (round-trips exactly).
pub fn front_row(d: &Design, m: &ride::RideMetrics) -> String {
    d.to_array()
        .iter()
        .chain(m.to_array().iter())
        .map(|v| format!("{v:?}"))
        .collect::<Vec<_>>()
        .join(",")
}

/// `suspopt simulate`.
pub fn simulate_cmd(a: &SimulateArgs) -> Result<()> {
    let config = load_config(&a.config)?;
    let road = road(&a.road, &config)?;
    let (name, design) = single_design(&a.design)?;
    if !(a.sample.is_finite() && a.sample > 0.0) {
        return Err(InputError::error(format!("--sample = {}: expected a step > 0 s", a.sample)));
    }
    if let Some(d) = a.duration {
        if !(d.is_finite() && d > 0.0) {
            return Err(InputError::error(format!("--duration = {d}: expected a duration > 0 s")));
        }
    }
    let text = history_csv(&config, &design, &road, a.sample, a.duration)?;
    write_atomic(&a.out, text.as_bytes())?;
    eprintln!("wrote {} ({name} on {})", a.out.display(), road_label(&road));
    Ok(())
}

/// A short description of a road.
pub fn road_label(r: &Road) -> String {
    match &r.profile {
        ride::RoadProfile::Step { height, ramp_length } => {
            format!("step h = {height} m, ramp {ramp_length} m, v = {} m/s", r.speed)
        }
        ride::RoadProfile::Bumps { height, wavelength, count } => {
            format!("{count} bumps h = {height} m, λ = {wavelength} m, v = {} m/s", r.speed)
        }
        ride::RoadProfile::Profile { points } => {
            format!("profile of {} points, v = {} m/s", points.len(), r.speed)
        }
    }
}

/// The CSV time history: time, coordinates, road per wheel, SA PA RA and per-wheel TF TV SD.
pub fn history_csv(
    config: &Config,
    design: &Design,
    road: &Road,
    sample: f64,
    duration: Option<f64>,
) -> Result<String> {
    let sim = ride::simulator(&config.vehicle, design, SimOptions::default())?;
    let input = road.input(&config.vehicle);
    let duration = match duration {
        Some(d) => d,
        None => (sim.peaks(&input)?.decay_time + 1.0).ceil(),
    };
    let h = sim.history(&input, sample, duration)?;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# suspopt {} simulate: design {}; road {}; sample {} s",
        env!("CARGO_PKG_VERSION"),
        ride::DESIGN_VARIABLES
            .iter()
            .zip(design.to_array())
            .map(|(n, v)| format!("{n} = {v}"))
            .collect::<Vec<_>>()
            .join(", "),
        road_label(road),
        sample
    );
    let mut header = vec!["time".to_string()];
    header.extend(COORDINATE_NAMES.iter().map(|s| s.to_string()));
    header.extend((1..=4).map(|i| format!("r{i}")));
    header.extend(["SA", "PA", "RA"].iter().map(|s| s.to_string()));
    for q in ["TF", "TV", "SD"] {
        header.extend((1..=4).map(|i| format!("{q}{i}")));
    }
    out.push_str(&header.join(","));
    out.push('\n');
    for k in 0..h.time.len() {
        let mut row = vec![format!("{:.6}", h.time[k])];
        row.extend(h.states[k][..8].iter().map(|v| format!("{v:e}")));
        row.extend(h.road[k].iter().map(|v| format!("{v:e}")));
        row.extend(h.outputs[k].iter().map(|v| format!("{v:e}")));
        out.push_str(&row.join(","));
        out.push('\n');
    }
    Ok(out)
}

/// `suspopt modes`.
pub fn modes_cmd(a: &ModesArgs) -> Result<()> {
    let config = load_config(&a.config)?;
    let (name, design) = single_design(&a.design)?;
    let car = FullCar::new(&config.vehicle, &design).map_err(InputError::wrap)?;
    let m = modes(&car.mechanism, &FULL_CAR_MODE_LABELS)?;
    match a.format {
        Format::Table => {
            let header: Vec<String> = ["mode", "natural [Hz]", "damped [Hz]", "damping ratio"]
                .iter()
                .map(|s| s.to_string())
                .collect();
            let rows: Vec<Vec<String>> = m
                .iter()
                .map(|x| {
                    vec![
                        x.label.clone(),
                        format!("{:.3}", x.natural_frequency),
                        format!("{:.3}", x.damped_frequency),
                        format!("{:.3}", x.damping_ratio),
                    ]
                })
                .collect();
            emit(&format!("modes of {name}\n{}", table(&header, &rows)))?;
        }
        Format::Csv => {
            let mut out = String::from("mode,natural_hz,damped_hz,damping_ratio\n");
            for x in &m {
                let _ = writeln!(
                    out,
                    "{},{},{},{}",
                    x.label, x.natural_frequency, x.damped_frequency, x.damping_ratio
                );
            }
            emit(&out)?;
        }
        Format::Json => emit(&(serde_json::to_string_pretty(&m)? + "\n"))?,
    }
    Ok(())
}

/// `suspopt config --default`.
pub fn config_cmd(study: bool) -> Result<()> {
    if study {
        emit(&format!("{DEFAULT_CONFIG}{DEFAULT_STUDY}"))
    } else {
        emit(DEFAULT_CONFIG)
    }
}

/// Writes to stdout; a closed pipe comes back as an error that `main` treats as success.
pub fn emit(text: &str) -> Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    out.flush()?;
    Ok(())
}
