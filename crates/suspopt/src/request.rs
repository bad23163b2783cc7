//! One typed request from the command line and from Python: the configuration (a file or
//! the built-in default) and the typed overrides a caller gives on top of it — the road, the
//! speed, a random road's spectrum, vehicle keys, bounds, the study settings, objectives and
//! constraints. Each front end checks its own values as it reads them (so a message names
//! `--speed` or `speed=`), builds [`Overrides`], and [`Overrides::apply`] checks the whole
//! once. Nothing here knows clap, PyO3 or TOML text.

use ride::spectral::{RandomRoad, RoadSpectrum};
use ride::{AnyRoad, DesignBounds, Range, DESIGN_VARIABLES};

use crate::config::{AlgorithmChoice, Config, Knee, Scheme};
use crate::error::{Error, Result};
use crate::objectives::{Constraint, Objective};
use crate::roads::{self, SpectrumFlags};
use crate::scenarios::vehicle_with;

/// Overrides of a study's settings (`--seed`, `seed=`, …), each checked by its front end.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StudyOverrides {
    /// Base seed.
    pub seed: Option<u64>,
    /// Population size.
    pub population: Option<usize>,
    /// Generations per study.
    pub generations: Option<usize>,
    /// Variation scheme.
    pub scheme: Option<Scheme>,
    /// Knee method.
    pub knee: Option<Knee>,
    /// The optimizer.
    pub algorithm: Option<AlgorithmChoice>,
    /// NSGA-III's partitions.
    pub partitions: Option<usize>,
}

/// Where the road comes from, when a caller names one.
#[derive(Debug, Clone, PartialEq)]
pub enum RoadChoice {
    /// A `--road` spelling: `step`, `bumps-low`, `bumps-high`, `iso8608:C`, or a profile file.
    Spelling(String),
    /// A random road's spectrum given as values (Python's `road_class=`, `gd0=`).
    Spectrum(RoadSpectrum),
}

/// The typed overrides of a request.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    /// The road, if one is named.
    pub road: Option<RoadChoice>,
    /// The speed, m/s.
    pub speed: Option<f64>,
    /// A random road's coherence, band and waviness.
    pub spectrum: SpectrumFlags,
    /// `[vehicle]` keys and values, in order.
    pub vehicle: Vec<(String, f64)>,
    /// Bounds of design variables: name, lower, upper (a missing end keeps the
    /// configuration's, as in `[bounds] k_front = { lower = … }`).
    pub bounds: Vec<(String, Option<f64>, Option<f64>)>,
    /// The study settings.
    pub study: StudyOverrides,
    /// The objectives of `optimize`.
    pub objectives: Option<Vec<Objective>>,
    /// The constraints of `optimize`.
    pub constraints: Option<Vec<Constraint>>,
}

impl Overrides {
    /// Whether any road setting is given (the road, the speed or a spectrum flag).
    pub fn names_a_road(&self) -> bool {
        self.road.is_some() || self.speed.is_some() || self.spectrum.any()
    }

    /// The road these overrides give on `config`: the named one, or the configuration's with
    /// the speed and spectrum flags applied; checked against the vehicle.
    pub fn road(&self, config: &Config) -> Result<AnyRoad> {
        let speed = self.speed.unwrap_or(config.road().speed());
        let flags = &self.spectrum;
        let road = match &self.road {
            None => match config.road() {
                AnyRoad::Random(r) => {
                    AnyRoad::Random(RandomRoad { speed, spectrum: flags.apply(r.spectrum) })
                }
                time if !flags.any() => time.at_speed(speed),
                _ => return Err(flags.not_random("the configuration's road")),
            },
            Some(RoadChoice::Spelling(spec)) => roads::from_flag(spec, speed, flags)?,
            Some(RoadChoice::Spectrum(s)) => {
                AnyRoad::Random(RandomRoad { speed, spectrum: flags.apply(*s) })
            }
        };
        road.validate(config.vehicle.tyre_damping)?;
        Ok(road)
    }

    /// The configuration with every override applied, checked as a whole.
    pub fn apply(&self, mut config: Config) -> Result<Config> {
        if !self.vehicle.is_empty() {
            let table: toml::Table =
                self.vehicle.iter().map(|(k, v)| (k.clone(), toml::Value::Float(*v))).collect();
            config.vehicle = vehicle_with(&config.vehicle, &table, "vehicle")?;
        }
        for (name, lower, upper) in &self.bounds {
            set_bound(&mut config.bounds, name, *lower, *upper)?;
        }
        if self.names_a_road() {
            config.road.road = self.road(&config)?;
            config.road.file = None;
        }
        let o = &self.study;
        let s = &mut config.study;
        s.seed = o.seed.unwrap_or(s.seed);
        s.population = o.population.unwrap_or(s.population);
        s.generations = o.generations.unwrap_or(s.generations);
        s.scheme = o.scheme.unwrap_or(s.scheme);
        s.knee = o.knee.unwrap_or(s.knee);
        s.algorithm = o.algorithm.unwrap_or(s.algorithm);
        if o.partitions.is_some() {
            s.partitions = o.partitions;
        }
        if let Some(v) = &self.objectives {
            config.optimize.objectives = v.clone();
        }
        if let Some(v) = &self.constraints {
            config.optimize.constraints = v.clone();
        }
        config.validate()?;
        Ok(config)
    }
}

/// Sets the bounds of one design variable by name; a missing end keeps its value.
fn set_bound(
    bounds: &mut DesignBounds,
    name: &str,
    lower: Option<f64>,
    upper: Option<f64>,
) -> Result<()> {
    let slot = match name {
        "k_front" => &mut bounds.k_front,
        "k_rear" => &mut bounds.k_rear,
        "c_front" => &mut bounds.c_front,
        "c_rear" => &mut bounds.c_rear,
        "k_seat" => &mut bounds.k_seat,
        "c_seat" => &mut bounds.c_seat,
        _ => {
            return Err(Error::input(format!(
                "bounds.{}: unknown design variable (expected one of {})",
                crate::output::excerpt(name),
                DESIGN_VARIABLES.join(", ")
            )))
        }
    };
    *slot = Range { lower: lower.unwrap_or(slot.lower), upper: upper.unwrap_or(slot.upper) };
    Ok(())
}
