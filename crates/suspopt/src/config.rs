//! The TOML configuration: vehicle, design bounds and road (`--config FILE`).
//!
//! Every key is optional and defaults to the paper's car (SPEC §1–2); unknown keys are
//! errors. `suspopt config --default` prints [`DEFAULT_CONFIG`], which parses to
//! [`Config::default`] (tested).

use std::path::Path;

use anyhow::{Context, Result};
use ride::{DesignBounds, Road, Vehicle};
use serde::{Deserialize, Serialize};

/// Vehicle, bounds and road of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Config {
    /// Fixed vehicle parameters.
    pub vehicle: Vehicle,
    /// Design-variable bounds.
    pub bounds: DesignBounds,
    /// The road of the study (the step road by default).
    pub road: Road,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            vehicle: Vehicle::default(),
            bounds: DesignBounds::default(),
            road: Road::paper_step(),
        }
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

    /// Checks the vehicle, the bounds and the road.
    pub fn validate(&self) -> Result<()> {
        self.vehicle.validate()?;
        self.bounds.validate()?;
        self.road.validate(self.vehicle.tyre_damping)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_printed_default_is_the_built_in_default() {
        assert_eq!(Config::parse(DEFAULT_CONFIG).unwrap(), Config::default());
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
