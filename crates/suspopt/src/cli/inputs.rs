//! Turning arguments into checked inputs: the configuration, one design, the road, the
//! study settings with their overrides, the thread pool.

use ride::spectral::{Coherence, RandomRoad};
use ride::{AnyRoad, Design, DESIGN_VARIABLES};

use crate::cli::args::{ConfigFile, DesignArgs, RoadArgs, SpectrumArgs, StudyArgs};
use crate::config::Config;
use crate::error::{Error, Result};
use crate::roads::{self, SpectrumFlags};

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

/// The spectrum flags `--coherence`, `--band`, `--waviness`, checked.
pub fn spectrum_flags(a: &SpectrumArgs) -> Result<SpectrumFlags> {
    let coherence = a
        .coherence
        .as_deref()
        .map(|c| {
            Coherence::from_name(c).ok_or_else(|| {
                Error::input(format!(
                    "--coherence {c:?}: expected isotropic, independent or identical"
                ))
            })
        })
        .transpose()?;
    let band = a
        .band
        .as_deref()
        .map(|b| {
            let parts: Vec<&str> = b.split(',').map(str::trim).collect();
            let nums: Vec<Option<f64>> = parts.iter().map(|p| p.parse().ok()).collect();
            match nums[..] {
                [Some(lo), Some(hi)] => Ok((lo, hi)),
                _ => Err(Error::input(format!(
                    "--band {b:?}: expected NMIN,NMAX in cycles/m, e.g. 0.01,10"
                ))),
            }
        })
        .transpose()?;
    Ok(SpectrumFlags { coherence, band, waviness: a.waviness })
}

/// The road from `--road`/`--speed` (and the spectrum flags) or the config, checked
/// against the vehicle.
pub fn road(a: &RoadArgs, config: &Config) -> Result<AnyRoad> {
    let speed = a.speed.unwrap_or(config.road().speed());
    let flags = spectrum_flags(&a.spectrum)?;
    let road =
        match a.road.as_deref() {
            None => match config.road() {
                AnyRoad::Random(r) => {
                    AnyRoad::Random(RandomRoad { speed, spectrum: flags.apply(r.spectrum) })
                }
                time if !flags.any() => time.at_speed(speed),
                _ => return Err(Error::input(
                    "--coherence, --band and --waviness apply to random roads (--road iso8608:…)",
                )),
            },
            Some(spec) => roads::from_flag(spec, speed, &flags)?,
        };
    road.validate(config.vehicle.tyre_damping)?;
    Ok(road)
}

/// The config with `--road`/`--speed` applied to its study road.
pub fn with_road(mut config: Config, a: &RoadArgs) -> Result<Config> {
    if a.road.is_some()
        || a.speed.is_some()
        || a.spectrum.coherence.is_some()
        || a.spectrum.band.is_some()
        || a.spectrum.waviness.is_some()
    {
        config.road.road = road(a, &config)?;
        config.road.file = None;
    }
    Ok(config)
}

/// The config with the study flags applied, validated.
pub fn study_config(a: &StudyArgs) -> Result<Config> {
    let mut config = load_config(&a.config)?;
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
    if let Some(v) = a.algorithm {
        s.algorithm = v;
    }
    if let Some(v) = a.partitions {
        s.partitions = Some(v);
    }
    config.validate()?;
    Ok(config)
}

/// The most worker threads a run accepts.
pub const MAX_THREADS: usize = 256;

/// A thread pool of `threads` workers, 1 to [`MAX_THREADS`] (default: one per core).
pub fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool> {
    if let Some(t) = threads {
        if !(1..=MAX_THREADS).contains(&t) {
            return Err(Error::input(format!(
                "--threads {t}: expected 1 to {MAX_THREADS} (leave it out to use every core)"
            )));
        }
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| Error::Failed(format!("cannot start the worker threads: {e}")))
}
