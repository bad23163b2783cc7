//! The TOML configuration: vehicle, design bounds, road, and the settings of studies
//! (`--config FILE`).
//!
//! Every key is optional and takes the value `suspopt config --default-study` prints (the
//! paper's car, SPEC §1–2, and its study, SPEC §5); unknown keys are errors. An error names
//! the file, the line and the key. [`DEFAULT_CONFIG`] and [`DEFAULT_STUDY`] parse to
//! [`Config::default`] (tested).

pub mod car;
mod defaults;
mod lines;
mod settings;
mod shape;

use std::path::Path;

use ride::model::{DesignVariables, Model};
use ride::{AnyRoad, Metric};
use serde::{Deserialize, Deserializer, Serialize};

pub use car::{family_names, Car, GivenBounds};
pub use defaults::{DEFAULT_CONFIG, DEFAULT_STUDY};
pub use settings::{
    check_generations, check_partitions, check_population, check_seed, AlgorithmChoice, Knee,
    Named, OptimizeSettings, Scheme, StudySettings, DEFAULT_GENERATIONS, MAX_GENERATIONS,
    MAX_PARTITIONS, MAX_POPULATION, MAX_SEED, PAPER_PAIRS,
};

use crate::error::{Error, Result};
use crate::output::{read_limited, shown};
use lines::{line_of, line_of_key};

/// Largest weight of a metric in SNC and SNS (`[study] weights`).
pub const MAX_WEIGHT: f64 = 1e6;

/// The range of a scale s_q of SNC and SNS (`[optimize] scales`), in the metric's unit.
pub const SCALES: (f64, f64) = (1e-6, 1e9);

/// Largest configuration file read, bytes (a profile of 40 000 inline points is about 1 MB).
pub const MAX_CONFIG_BYTES: u64 = 16 << 20;
use crate::roads::RoadConfig;
use crate::scenarios::ScenarioConfig;

/// Model, design variables, bounds and road of a run, and the settings of studies.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Config {
    /// The model: its family (`[vehicle] model`), vehicle parameters and suspension values
    /// (`[suspension]`, the reference design W).
    pub model: Model,
    /// The design variables (`[design] variables`; none given: the family's defaults).
    pub variables: Option<Vec<String>>,
    /// Bounds as given (`[bounds]`); a design variable without them takes its defaults.
    pub bounds: GivenBounds,
    /// The road of the study (the paper's step road by default).
    pub road: RoadConfig,
    /// Settings of `reproduce` and `optimize`.
    pub study: StudySettings,
    /// Objectives and constraints of `optimize`.
    pub optimize: OptimizeSettings,
    /// The `[[scenario]]` tables (none: the vehicle on the road is the one scenario).
    pub scenarios: Vec<ScenarioConfig>,
    /// The directory the configuration was read from (scenario roads' files are relative
    /// to it).
    pub base: std::path::PathBuf,
}

/// `[design]`: the design variables.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct DesignSection {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    variables: Option<Vec<String>>,
}

/// The file's sections as read: the model, bounds and road stay tables until the family is
/// known and the road's files can be found.
#[derive(Deserialize)]
#[serde(deny_unknown_fields, default)]
struct Sections {
    vehicle: toml::Table,
    suspension: toml::Table,
    design: DesignSection,
    bounds: toml::Table,
    road: toml::Table,
    study: StudySettings,
    optimize: OptimizeSettings,
    scenario: Vec<ScenarioConfig>,
}

impl Default for Sections {
    fn default() -> Self {
        let c = Config::default();
        Self {
            vehicle: toml::Table::new(),
            suspension: toml::Table::new(),
            design: DesignSection::default(),
            bounds: toml::Table::new(),
            road: toml::Table::new(),
            study: c.study,
            optimize: c.optimize,
            scenario: Vec::new(),
        }
    }
}

/// The sections as written (and in `summary.json`): the whole model, the design variables
/// and the bounds of each (with those given for other keys).
#[derive(Serialize)]
struct Written<'a> {
    vehicle: toml::Table,
    suspension: toml::Table,
    design: DesignSection,
    bounds: toml::Table,
    road: toml::Table,
    study: &'a StudySettings,
    optimize: &'a OptimizeSettings,
    #[serde(skip_serializing_if = "<[ScenarioConfig]>::is_empty")]
    scenario: &'a [ScenarioConfig],
}

impl Serialize for Config {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let (vehicle, suspension) = car::tables_of(&self.model);
        let mut bounds = self.bounds.clone();
        let mut design = DesignSection { variables: self.variables.clone() };
        if let Ok(v) = self.design_variables() {
            design.variables = Some(v.names().iter().map(|n| n.to_string()).collect());
            for (n, (lo, hi)) in v.names().iter().zip(v.bounds()) {
                bounds.insert(n.to_string(), (Some(*lo), Some(*hi)));
            }
        }
        Written {
            vehicle,
            suspension,
            design,
            bounds: car::bounds_table(&bounds),
            road: self.road.to_table(),
            study: &self.study,
            optimize: &self.optimize,
            scenario: &self.scenarios,
        }
        .serialize(s)
    }
}

impl<'de> Deserialize<'de> for Config {
    /// From an already parsed document (a `summary.json`): profile points are inline.
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let s = Sections::deserialize(d)?;
        let road = RoadConfig::from_table(s.road, Path::new("."), "road")
            .map_err(serde::de::Error::custom)?;
        let model = car::model_of(&s.vehicle, &s.suspension).map_err(serde::de::Error::custom)?;
        let bounds = car::bounds_of(&s.bounds).map_err(serde::de::Error::custom)?;
        Ok(Config {
            model,
            variables: s.design.variables,
            bounds,
            road,
            study: s.study,
            optimize: s.optimize,
            scenarios: s.scenario,
            base: Default::default(),
        })
    }
}

impl Config {
    /// Reads and validates a TOML file; a profile file it names is relative to it.
    pub fn load(path: &Path) -> Result<Self> {
        let bytes = read_limited(path, MAX_CONFIG_BYTES).map_err(|e| match e {
            Error::Input(m) => Error::input(format!("--config {m}")),
            e => e,
        })?;
        let text = String::from_utf8(bytes).map_err(|e| {
            Error::input(format!(
                "--config {}: not UTF-8 text (byte {})",
                path.display(),
                e.utf8_error().valid_up_to()
            ))
        })?;
        let base = path.parent().unwrap_or(Path::new("."));
        Self::parse_in(&text, base).map_err(|e| Error::input(format!("{}: {e}", path.display())))
    }

    /// Parses and validates TOML text (profile files relative to the current directory).
    pub fn parse(text: &str) -> Result<Self> {
        Self::parse_in(text, Path::new("."))
    }

    fn parse_in(text: &str, base: &Path) -> Result<Self> {
        if let Ok(doc) = text.parse::<toml::Table>() {
            shape::check(&doc)?;
        }
        let de = toml::Deserializer::new(text);
        let s: Sections = serde_path_to_error::deserialize(de).map_err(|e| {
            let inner = e.inner();
            let path = e.path().to_string();
            let at = inner.span().map(|s| {
                let line = line_of(text, s.start);
                if path == "." {
                    // No key known: show the line itself.
                    let t: String =
                        text.lines().nth(line - 1).unwrap_or("").trim().chars().take(60).collect();
                    format!("line {line} ({t}): ")
                } else {
                    format!("line {line}: ")
                }
            });
            let key = if path == "." { String::new() } else { format!("{path}: ") };
            let msg = inner.message().replace('\n', "; ");
            Error::input(format!("{}{key}{msg}", at.unwrap_or_default()))
        })?;
        let at_line = |e: Error| match e {
            Error::Key { key, message } => match line_of_key(text, &key) {
                Some(line) => Error::input(format!("line {line}: {message}")),
                None => Error::input(message),
            },
            e => e,
        };
        let coherence_given = s.road.contains_key("coherence");
        let road = RoadConfig::from_table(s.road, base, "road").map_err(at_line)?;
        let model = car::model_of(&s.vehicle, &s.suspension).map_err(at_line)?;
        if coherence_given && model.family().tracks() == 1 {
            return Err(at_line(Error::key(
                "road.coherence",
                format!(
                    "road.coherence: model {} drives one track, so the coherence of two has no effect: leave it out",
                    model.family()
                ),
            )));
        }
        let bounds = car::bounds_of(&s.bounds).map_err(at_line)?;
        let c = Config {
            model,
            variables: s.design.variables,
            bounds,
            road,
            study: s.study,
            optimize: s.optimize,
            scenarios: s.scenario,
            // The current directory is the empty base (as in the default configuration).
            base: if base == Path::new(".") { Default::default() } else { base.to_path_buf() },
        };
        c.validate().map_err(at_line)?;
        Ok(c)
    }

    /// The design variables with their bounds ([`car::variables_of`]).
    pub fn design_variables(&self) -> Result<DesignVariables> {
        car::variables_of(self.model.family(), self.variables.as_deref(), &self.bounds)
    }

    /// The car for evaluating designs of `names` (default: the configuration's variables):
    /// a `[vehicle]` key without bounds is bounded by its plausible range.
    pub fn evaluation_car(&self, names: Option<&[String]>) -> Result<Car> {
        let names = names.or(self.variables.as_deref());
        let variables = car::evaluation_variables(self.model.family(), names, &self.bounds)?;
        Ok(Car { model: self.model, variables })
    }

    /// The car: the model and its design variables.
    pub fn car(&self) -> Result<Car> {
        Ok(Car { model: self.model, variables: self.design_variables()? })
    }

    /// The study road.
    pub fn road(&self) -> &AnyRoad {
        &self.road.road
    }

    /// Checks that the model can drive the study road ([`crate::scenarios::check_road`]),
    /// naming its file where it was read from one.
    pub fn check_study_road(&self) -> Result<()> {
        crate::scenarios::check_road(&self.model, self.road()).map_err(|e| match &self.road.file {
            Some(f) => Error::input(format!("road.file = {}: {e}", f.display())),
            None => e,
        })
    }

    /// Checks the vehicle, the bounds, the road, the scenarios (their names, weights, roads
    /// and vehicles) and the study settings, whatever the command. Whether the study road
    /// suits the vehicle (an ideal step with tyre damping) is checked where the road is
    /// used, after a `--road` may have replaced it.
    pub fn validate(&self) -> Result<()> {
        self.model.validate().map_err(|e| Error::input(e.to_string()))?;
        crate::scenarios::check_seat(&self.model, "vehicle")?;
        crate::scenarios::check_scenarios(&self.scenarios, &self.model, self.road(), &self.base)?;
        self.design_variables()?;
        self.road().validate(0.0)?;
        let s = &self.study;
        let study = |key: &str, v: u64, check: fn(u64) -> std::result::Result<u64, String>| {
            check(v)
                .map(|_| ())
                .map_err(|e| Error::input(format!("study.{key} = {v}: expected {e}")))
        };
        study("population", s.population as u64, |n| check_population(n).map(|n| n as u64))?;
        study("generations", s.generations as u64, |n| check_generations(n).map(|n| n as u64))?;
        study("seed", s.seed, check_seed)?;
        if let Some(p) = s.partitions {
            study("partitions", p as u64, |n| check_partitions(n).map(|n| n as u64))?;
        }
        for m in Metric::ALL {
            let w = s.weights.get(m);
            if !(w.is_finite() && (0.0..=MAX_WEIGHT).contains(&w)) {
                return Err(Error::input(format!(
                    "study.weights.{} = {}: expected 0 to {} (the weights are relative)",
                    m.code(),
                    shown(w),
                    shown(MAX_WEIGHT)
                )));
            }
        }
        if let Some(sc) = &self.optimize.scales {
            for m in Metric::ALL {
                let v = sc.get(m);
                if !(v.is_finite() && (SCALES.0..=SCALES.1).contains(&v)) {
                    return Err(Error::input(format!(
                        "optimize.scales.{} = {}: expected {} to {} (the metric's minimum over its fronts, in its unit)",
                        m.code(),
                        shown(v),
                        shown(SCALES.0),
                        shown(SCALES.1)
                    )));
                }
            }
        }
        Ok(())
    }

    /// Checks the `reproduce` study's pairs and weights: two different metrics per pair,
    /// every metric minimised by some pair (its scale), not every weight of a group zero.
    pub fn validate_paper_study(&self) -> Result<()> {
        if self.model.family() != ride::model::Family::FullSeat {
            return Err(Error::input(format!(
                "vehicle.model = {:?}: reproduce is the paper's study of its full-seat car; run optimize for model {}",
                self.model.family().name(),
                self.model.family()
            )));
        }
        let s = &self.study;
        if s.pairs.is_empty() {
            return Err(Error::input("study.pairs is empty: expected the double-objective studies, e.g. [[\"SA\", \"TF\"]]"));
        }
        for (k, [a, b]) in s.pairs.iter().enumerate() {
            if a == b {
                return Err(Error::input(format!(
                    "study.pairs[{k}] = [{0:?}, {0:?}]: expected two different metrics",
                    a.code()
                )));
            }
            if let Some(j) = s.pairs[..k].iter().position(|p| p == &[*a, *b] || p == &[*b, *a]) {
                return Err(Error::input(format!(
                    "study.pairs[{k}] = [{:?}, {:?}] repeats study.pairs[{j}] (in either order): each pair is one study with its own files; list it once",
                    a.code(),
                    b.code()
                )));
            }
        }
        for m in Metric::ALL {
            if !s.pairs.iter().any(|p| p.contains(&m)) {
                return Err(Error::input(format!(
                    "study.pairs: no pair minimises {}, whose minimum is the scale of the weighted study; every one of SA PA RA TF TV SD must appear",
                    m.code()
                )));
            }
        }
        for (group, comfort) in [("SA, PA, RA", true), ("TF, TV, SD", false)] {
            let all_zero = Metric::ALL
                .iter()
                .filter(|m| m.is_comfort() == comfort)
                .all(|&m| s.weights.get(m) == 0.0);
            if all_zero {
                return Err(Error::input(format!(
                    "study.weights: {group} are all 0, so {} would be 0 for every design: give one a weight > 0",
                    if comfort { "SNC" } else { "SNS" }
                )));
            }
        }
        Ok(())
    }

    /// The configuration as TOML text (reads back to the same configuration).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }
}

#[cfg(test)]
mod tests;
