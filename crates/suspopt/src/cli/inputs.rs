//! Turning arguments into checked inputs: the configuration, one design, the road, the
//! study settings with their overrides, the thread pool.

use ride::{AnyRoad, Design, DESIGN_VARIABLES};

use crate::cli::args::{ConfigFile, DesignArgs, RoadArgs, SpectrumArgs, StudyArgs};
use crate::config::Config;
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

/// The one design given by `--design NAME` or by all six variable flags, with its name.
pub fn single_design(a: &DesignArgs) -> Result<(String, Design)> {
    let flags = [a.k_front, a.k_rear, a.c_front, a.c_rear, a.k_seat, a.c_seat];
    let given = flags.iter().filter(|f| f.is_some()).count();
    if let Some(name) = &a.design {
        if given > 0 {
            return Err(Error::input("give either --design or the six variable flags, not both"));
        }
        let d = Design::named(name).ok_or_else(|| {
            Error::input(format!(
                "unknown design {name:?}: expected `w` or the six flags --k-front … --c-seat"
            ))
        })?;
        return Ok((name.to_uppercase(), d));
    }
    if given == 0 {
        return Err(Error::input("no design: give --design w, or all six of --k-front --k-rear --c-front --c-rear --k-seat --c-seat"));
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
    Ok(("custom".into(), d))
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
