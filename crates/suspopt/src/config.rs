//! The TOML configuration: vehicle, design bounds and road (`--config FILE`).
//!
//! Every key is optional and defaults to the paper's car (SPEC §1–2); unknown keys are
//! errors. `suspopt config --default` prints [`DEFAULT_CONFIG`], which parses to
//! [`Config::default`] (tested).

use std::path::Path;

use anyhow::{Context, Result};
use ride::{DesignBounds, Road, Vehicle};
use serde::{Deserialize, Serialize};

/// Vehicle, bounds and road of a run, and the settings of studies.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Config {
    /// Fixed vehicle parameters.
    pub vehicle: Vehicle,
    /// Design-variable bounds.
    pub bounds: DesignBounds,
    /// The road of the study (the step road by default).
    pub road: Road,
    /// Settings of `reproduce` and `optimize`.
    pub study: StudySettings,
    /// Objectives and constraints of `optimize`.
    pub optimize: OptimizeSettings,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            vehicle: Vehicle::default(),
            bounds: DesignBounds::default(),
            road: Road::paper_step(),
            study: StudySettings::default(),
            optimize: OptimizeSettings::default(),
        }
    }
}

/// A value per ride metric, as `{ SA = …, PA = …, … }` (weights, scales).
pub type PerMetric = ride::RideMetrics;

/// The variation scheme, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Scheme {
    /// Tournament, SBX, polynomial mutation.
    SbxPm,
    /// The seed paper's: random parents, arithmetic crossover, Gaussian mutation.
    Paper,
}

/// The knee method, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Knee {
    /// Farthest from the line through X and Y (normalised).
    Distance,
    /// Closest to the normalised utopia point.
    Utopia,
}

/// Settings shared by `reproduce` and `optimize`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StudySettings {
    /// Base seed; study k of a run uses seed + k.
    pub seed: u64,
    /// Population size N.
    pub population: usize,
    /// Generations per study.
    pub generations: usize,
    /// Variation scheme.
    pub scheme: Scheme,
    /// How Z is picked.
    pub knee: Knee,
    /// The double-objective studies of `reproduce` (comfort metric, safety metric).
    pub pairs: Vec<[String; 2]>,
    /// Weights w_q of SNC and SNS.
    pub weights: PerMetric,
}

/// The default number of generations per study (converged: see docs/STUDY.md).
pub const DEFAULT_GENERATIONS: usize = 200;

impl Default for StudySettings {
    fn default() -> Self {
        let pair = |a: &str, b: &str| [a.to_string(), b.to_string()];
        Self {
            seed: 1,
            population: 200,
            generations: DEFAULT_GENERATIONS,
            scheme: Scheme::SbxPm,
            knee: Knee::Distance,
            pairs: vec![
                pair("SA", "TF"),
                pair("SA", "TV"),
                pair("SA", "SD"),
                pair("PA", "TF"),
                pair("RA", "TF"),
            ],
            weights: PerMetric::splat(1.0),
        }
    }
}

/// Objectives and constraints of `optimize`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OptimizeSettings {
    /// Two or more of SA PA RA TF TV SD SNC SNS.
    pub objectives: Vec<String>,
    /// Constraints such as `SD<=0.2`.
    pub constraints: Vec<String>,
    /// Scales s_q, needed when SNC or SNS is an objective or constrained.
    pub scales: Option<PerMetric>,
}

impl Default for OptimizeSettings {
    fn default() -> Self {
        Self { objectives: vec!["SA".into(), "TF".into()], constraints: Vec::new(), scales: None }
    }
}

/// The built-in configuration, commented: the paper's car, bounds and step road.
pub const DEFAULT_CONFIG: &str = r#"# suspopt configuration: the paper's car (Table 1), bounds (Table 2) and step road.
# Every key is optional; a missing key keeps the value shown here. SI units throughout.

[vehicle]
track_width = 1.45              # d, m (wheels at ±d/2)
cg_to_front_axle = 1.524        # a, m
cg_to_rear_axle = 1.156         # b, m
sprung_mass = 2160.0            # m_s, kg
pitch_inertia = 4140.0          # I_x, kg·m² (about the lateral axis)
roll_inertia = 946.0            # I_y, kg·m² (about the longitudinal axis)
seat_mass = 100.0               # m_p, kg
front_wheel_mass = 85.0         # m1 = m2, kg
rear_wheel_mass = 60.0          # m3 = m4, kg
tyre_stiffness = 200000.0       # k_t, N/m
tyre_damping = 0.0              # c_t, N·s/m (> 0 needs a ramped step)
seat_lateral_offset = 0.375     # e, m (positive to the right)
seat_longitudinal_offset = 0.234  # f, m (positive forward)

# Design-variable bounds [lower, upper].
[bounds]
k_front = { lower = 75000.0, upper = 100000.0 }   # k1 = k2, N/m
k_rear = { lower = 32000.0, upper = 70000.0 }     # k3 = k4, N/m
c_front = { lower = 875.0, upper = 3000.0 }       # c1 = c2, N·s/m
c_rear = { lower = 875.0, upper = 3000.0 }        # c3 = c4, N·s/m
k_seat = { lower = 90000.0, upper = 120000.0 }    # k_p, N/m
c_seat = { lower = 400.0, upper = 900.0 }         # c_p, N·s/m

[road]
speed = 20.0                    # v, m/s
[road.profile]
kind = "step"                   # "step", "bumps" or "profile"
height = 0.05                   # h, m
ramp_length = 0.0               # m; 0 is an ideal step
# kind = "bumps": height = 0.05, wavelength = 20.0 (λ, m), count = 2
# kind = "profile": points = [[0.0, 0.0], [1.0, 0.02], ...] (distance m, height m)
"#;

impl Config {
    /// Reads and validates a TOML file.
    pub fn load(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        Self::parse(&text).with_context(|| format!("in {}", path.display()))
    }

    /// Parses and validates TOML text.
    pub fn parse(text: &str) -> Result<Self> {
        let c: Config = toml::from_str(text).map_err(|e| anyhow::anyhow!("{}", e.message()))?;
        c.validate()?;
        Ok(c)
    }

    /// Checks the vehicle, the bounds, the road and the study settings.
    pub fn validate(&self) -> Result<()> {
        self.vehicle.validate()?;
        self.bounds.validate()?;
        self.road.validate(self.vehicle.tyre_damping)?;
        let s = &self.study;
        if s.population < 4 {
            anyhow::bail!("invalid study.population = {}: expected at least 4", s.population);
        }
        if s.generations < 1 {
            anyhow::bail!("invalid study.generations = 0: expected at least 1");
        }
        for (name, w) in ride::Metric::ALL.iter().zip(s.weights.to_array()) {
            if !(w.is_finite() && w >= 0.0) {
                anyhow::bail!(
                    "invalid study.weights.{} = {w}: expected a finite number >= 0",
                    name.code()
                );
            }
        }
        for p in &s.pairs {
            for code in p {
                if ride::Metric::from_code(code).is_none() {
                    anyhow::bail!(
                        "invalid study.pairs entry {code:?}: expected one of SA PA RA TF TV SD"
                    );
                }
            }
        }
        if let Some(sc) = &self.optimize.scales {
            for (name, v) in ride::Metric::ALL.iter().zip(sc.to_array()) {
                if !(v.is_finite() && v > 0.0) {
                    anyhow::bail!(
                        "invalid optimize.scales.{} = {v}: expected a finite number > 0",
                        name.code()
                    );
                }
            }
        }
        Ok(())
    }
}

/// The study sections, appended to [`DEFAULT_CONFIG`] by `config --default-study`.
pub const DEFAULT_STUDY: &str = r#"
# Settings of `suspopt reproduce` and `suspopt optimize` (flags override them).
[study]
seed = 1                        # study k of a run uses seed + k
population = 200                # N
generations = 200               # per study
scheme = "sbx-pm"               # "sbx-pm" (tournament, SBX, polynomial mutation) or "paper"
knee = "distance"               # Z: "distance" (farthest from the line X–Y) or "utopia"
# The double-objective studies of `reproduce`: (comfort, safety).
pairs = [["SA", "TF"], ["SA", "TV"], ["SA", "SD"], ["PA", "TF"], ["RA", "TF"]]
# Weights w_q of SNC = Σ w f/s over SA PA RA and SNS = Σ w f/s over TF TV SD.
weights = { SA = 1.0, PA = 1.0, RA = 1.0, TF = 1.0, TV = 1.0, SD = 1.0 }

[optimize]
objectives = ["SA", "TF"]       # two or more of SA PA RA TF TV SD SNC SNS
constraints = []                # e.g. ["SD<=0.2", "TF<=40000"]
# scales = { SA = 3.9, PA = 1.8, RA = 4.5, TF = 37000.0, TV = 4.3, SD = 0.11 }  # for SNC/SNS
"#;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_printed_default_is_the_built_in_default() {
        assert_eq!(Config::parse(DEFAULT_CONFIG).unwrap(), Config::default());
    }

    #[test]
    fn the_printed_default_study_is_the_built_in_default() {
        assert_eq!(
            Config::parse(&format!("{DEFAULT_CONFIG}{DEFAULT_STUDY}")).unwrap(),
            Config::default()
        );
    }

    #[test]
    fn an_empty_file_is_the_default() {
        assert_eq!(Config::parse("").unwrap(), Config::default());
    }

    #[test]
    fn unknown_keys_are_named() {
        let e = Config::parse("[vehicle]\nsprung_mas = 1.0\n").unwrap_err();
        assert!(format!("{e:#}").contains("sprung_mas"), "{e:#}");
    }
}
