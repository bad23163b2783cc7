//! Turning arguments into checked inputs: the configuration, one design, the road, the
//! study settings with their overrides, the thread pool.

use ride::{AnyRoad, Design, DESIGN_VARIABLES};

use crate::cli::args::{ConfigFile, DesignArgs, RoadArgs, SpectrumArgs, StudyArgs};
use crate::config::{Car, Config};
use crate::error::{Error, Result};
use crate::request::{Overrides, RoadChoice, StudyOverrides};
use crate::roads::SpectrumFlags;

/// Checks, before any work, that `--out FILE` may be written: nothing there yet, or a
/// regular file to replace. A device, FIFO, directory or symbolic link is refused (a
/// rename over it would replace it by a file).
pub fn out_file(path: &std::path::Path) -> Result<()> {
    crate::output::check_replaceable(path, "--out")
}

/// The configuration file, or the built-in default.
pub fn load_config(c: &ConfigFile) -> Result<Config> {
    match &c.config {
        Some(p) => Config::load(p),
        None => Ok(Config::default()),
    }
}

/// `--variables NAMES`: comma-separated names, each written exactly (no spaces).
pub fn variable_list(text: &str) -> Result<Vec<String>> {
    let names: Vec<String> = text.split(',').map(String::from).collect();
    if let Some(n) = names.iter().find(|n| n.is_empty() || n.trim() != n.as_str()) {
        return Err(Error::input(format!(
            "--variables {}: {:?} is not a parameter name (expected names separated by commas, without spaces, e.g. k_front,c_front)",
            crate::output::excerpt(text),
            crate::output::excerpt(n)
        )));
    }
    Ok(names)
}

/// The `--set KEY=VALUE` pairs, each value a number and each key given once.
fn settings(a: &DesignArgs) -> Result<Vec<(String, f64)>> {
    let mut out: Vec<(String, f64)> = Vec::new();
    for kv in &a.set {
        let (k, v) = kv.split_once('=').ok_or_else(|| {
            Error::input(format!(
                "--set {}: expected KEY=VALUE, e.g. --set b_front=100",
                crate::output::excerpt(kv)
            ))
        })?;
        let x: f64 = v.parse().map_err(|_| {
            Error::input(format!(
                "--set {}: {:?} is not a number",
                crate::output::excerpt(kv),
                crate::output::excerpt(v)
            ))
        })?;
        if out.iter().any(|(o, _)| o == k) {
            return Err(Error::input(format!(
                "--set {}: {k} is set twice: give each parameter once",
                crate::output::excerpt(kv)
            )));
        }
        out.push((k.to_string(), x));
    }
    Ok(out)
}

/// The `--set` keys, for the commands that check them against other inputs.
pub fn set_keys(a: &DesignArgs) -> Result<Vec<String>> {
    Ok(settings(a)?.into_iter().map(|(k, _)| k).collect())
}

/// The car of a command on one design or many: the configuration's model with `--set`
/// applied, and the `--variables` (default: the configuration's, else the model's).
pub fn design_car(a: &DesignArgs, config: &Config) -> Result<Car> {
    let mut model = config.model;
    for (k, x) in settings(a)? {
        let p = model.family().spec(&k).ok_or_else(|| {
            Error::input(format!(
                "--set {}: model {} has no parameter {:?} (its parameters: {})",
                crate::output::excerpt(&k),
                model.family(),
                crate::output::excerpt(&k),
                model.family().parameter_list()
            ))
        })?;
        model.set(p.name, x).map_err(|e| Error::input(format!("--set: {e}")))?;
    }
    crate::scenarios::check_seat(&model, "--set")?;
    let config = Config { model, ..config.clone() };
    let names = a.variables.as_deref().map(variable_list).transpose()?;
    config.evaluation_car(names.as_deref()).map_err(|e| match &a.variables {
        Some(_) => Error::input(format!("--variables: {e}")),
        None => e,
    })
}

/// The one design given by `--design NAME`, by `--set` on the model's reference design, or
/// by all six variable flags of the paper's car: its name, its car and its values of the
/// car's variables.
pub fn single_design(a: &DesignArgs, config: &Config) -> Result<(String, Car, Vec<f64>)> {
    let flags = [a.k_front, a.k_rear, a.c_front, a.c_rear, a.k_seat, a.c_seat];
    let given = flags.iter().filter(|f| f.is_some()).count();
    if let Some(name) = &a.design {
        if given > 0 {
            return Err(Error::input("give either --design or the six variable flags, not both"));
        }
        if !name.trim().eq_ignore_ascii_case("w") {
            return Err(Error::input(format!(
                "unknown design {:?}: expected `w` (the model's reference design), --set KEY=VALUE on it, or the six flags --k-front … --c-seat",
                crate::output::excerpt(name)
            )));
        }
        let car = design_car(a, config)?;
        let x = car.reference();
        let label = if a.set.is_empty() { "W" } else { "custom" };
        return Ok((label.into(), car, x));
    }
    if given == 0 {
        if !a.set.is_empty() {
            let car = design_car(a, config)?;
            let x = car.reference();
            return Ok(("custom".into(), car, x));
        }
        if config.model.family() != ride::model::Family::FullSeat {
            return Err(Error::input(format!(
                "no design: give --design w (model {}'s reference design), optionally with --set KEY=VALUE",
                config.model.family()
            )));
        }
        return Err(Error::input("no design: give --design w (optionally with --set KEY=VALUE), or all six of --k-front --k-rear --c-front --c-rear --k-seat --c-seat"));
    }
    if config.model.family() != ride::model::Family::FullSeat {
        return Err(Error::input(format!(
            "--k-front … --c-seat are the paper's car's six variables; model {} takes --design w with --set KEY=VALUE",
            config.model.family()
        )));
    }
    let mut x = [0.0; 6];
    for (k, f) in flags.iter().enumerate() {
        x[k] = f.ok_or_else(|| {
            Error::input(format!(
                "--{} is missing: a design needs all six variables",
                DESIGN_VARIABLES[k].replace('_', "-")
            ))
        })?;
    }
    let d = Design::from_array(x);
    d.validate()?;
    let mut car = design_car(a, config)?;
    for (n, v) in DESIGN_VARIABLES.iter().zip(x) {
        car.model.set(n, v)?;
    }
    let values = car.reference();
    Ok(("custom".into(), car, values))
}

/// The spectrum flags `--coherence`, `--band`, `--waviness` (checked as they were parsed).
pub fn spectrum_flags(a: &SpectrumArgs) -> SpectrumFlags {
    SpectrumFlags { coherence: a.coherence, band: a.band, waviness: a.waviness }
}

/// The typed overrides of `--road`, `--speed` and the spectrum flags.
pub fn road_overrides(a: &RoadArgs) -> Overrides {
    Overrides {
        road: a.road.clone().map(RoadChoice::Spelling),
        speed: a.speed,
        spectrum: spectrum_flags(&a.spectrum),
        ..Overrides::default()
    }
}

/// The road from `--road`/`--speed` (and the spectrum flags) or the config, checked
/// against the vehicle.
pub fn road(a: &RoadArgs, config: &Config) -> Result<AnyRoad> {
    road_overrides(a).road(config)
}

/// The config with `--road`/`--speed` applied to its study road.
pub fn with_road(config: Config, a: &RoadArgs) -> Result<Config> {
    road_overrides(a).apply(config)
}

/// The typed overrides of the study flags.
pub fn study_overrides(a: &StudyArgs) -> StudyOverrides {
    StudyOverrides {
        seed: a.seed,
        population: a.pop,
        generations: a.generations,
        scheme: a.scheme,
        knee: a.knee,
        algorithm: a.algorithm,
        partitions: a.partitions,
    }
}

/// The config with the study flags applied, validated.
pub fn study_config(a: &StudyArgs) -> Result<Config> {
    let o = Overrides { study: study_overrides(a), ..Overrides::default() };
    o.apply(load_config(&a.config)?)
}

/// A thread pool of `threads` workers (checked by `--threads`; default: one per core).
pub fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| Error::Failed(format!("cannot start the worker threads: {e}")))
}
