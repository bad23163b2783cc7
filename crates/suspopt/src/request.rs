//! One typed request from the command line and from Python: the configuration (a file or
//! the built-in default) and the typed overrides a caller gives on top of it — the road, the
//! speed, a random road's spectrum, vehicle keys, bounds, the study settings, objectives and
//! constraints. Each front end checks its own values as it reads them (so a message names
//! `--speed` or `speed=`), builds [`Overrides`], and [`Overrides::apply`] checks the whole
//! once. Nothing here knows clap, PyO3 or TOML text.

use ride::model::{Family, Model, ParamKind};
use ride::spectral::{RandomRoad, RoadSpectrum};
use ride::AnyRoad;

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
    /// The model's family (`[vehicle] model`): another family than the configuration's
    /// starts from its own defaults.
    pub model: Option<Family>,
    /// `[vehicle]` keys and values, in order.
    pub vehicle: Vec<(String, f64)>,
    /// `[suspension]` keys and values, in order.
    pub suspension: Vec<(String, f64)>,
    /// The design variables (`[design] variables`), in order.
    pub variables: Option<Vec<String>>,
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
        if flags.coherence.is_some() && config.model.family().tracks() == 1 {
            return Err(Error::input(format!(
                "--coherence: model {} drives one track, so the coherence of two has no effect: leave it out",
                config.model.family()
            )));
        }
        crate::scenarios::check_road(&config.model, &road).map_err(|e| {
            match (&self.road, &config.road.file) {
                (Some(RoadChoice::Spelling(spec)), _) => {
                    Error::input(format!("--road {spec}: {e}"))
                }
                (None, Some(file)) => Error::input(format!("road.file = {}: {e}", file.display())),
                _ => e,
            }
        })?;
        Ok(road)
    }

    /// The configuration with every override applied, checked as a whole.
    pub fn apply(&self, mut config: Config) -> Result<Config> {
        if let Some(f) = self.model {
            if f != config.model.family() {
                config.model = Model::new(f);
            }
        }
        let table = |kv: &[(String, f64)]| -> toml::Table {
            kv.iter().map(|(k, v)| (k.clone(), toml::Value::Float(*v))).collect()
        };
        if !self.vehicle.is_empty() {
            config.model = vehicle_with(&config.model, &table(&self.vehicle), "vehicle")?;
        }
        if !self.suspension.is_empty() {
            let t = table(&self.suspension);
            crate::config::car::set_parameters(
                &mut config.model,
                &t,
                ParamKind::Suspension,
                "suspension",
            )
            .map_err(|e| Error::input(e.to_string()))?;
        }
        if let Some(v) = &self.variables {
            config.variables = Some(v.clone());
        }
        for (name, lower, upper) in &self.bounds {
            let slot = config.bounds.entry(name.clone()).or_insert((None, None));
            *slot = (lower.or(slot.0), upper.or(slot.1));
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
        config.validate().map_err(|e| match e {
            Error::Key { message, .. } => Error::input(message),
            e => e,
        })?;
        Ok(config)
    }
}
