//! Roads as the user names them: the `--road` spellings (`step`, `bumps-low`, `bumps-high`,
//! a profile file) and the `[road]` section of a configuration, resolved into
//! [`ride::Road`]; and a one-line description of any road.

use std::path::{Path, PathBuf};

use ride::{Road, RoadProfile};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// The `--road` values naming the paper's roads.
pub const NAMED_ROADS: &str = "step, bumps-low, bumps-high";

/// A road given on the command line: a name of the paper's roads or a profile CSV file.
pub fn from_flag(spec: &str, speed: f64) -> Result<Road> {
    let mut road = match spec {
        "step" => Road::paper_step(),
        "bumps-low" => Road::paper_bumps_low(),
        "bumps-high" => Road::paper_bumps_high(),
        file => {
            let p = Path::new(file);
            if !p.is_file() {
                return Err(Error::input(format!(
                    "--road {file:?}: expected {NAMED_ROADS} or an existing CSV file"
                )));
            }
            Road::from_csv(p, speed)?
        }
    };
    road.speed = speed;
    Ok(road)
}

/// A one-line description of a road, e.g. `step h = 0.05 m, ideal, v = 20 m/s`.
pub fn describe(r: &Road) -> String {
    match &r.profile {
        RoadProfile::Step { height, ramp_length } if *ramp_length == 0.0 => {
            format!("step h = {height} m, ideal, v = {} m/s", r.speed)
        }
        RoadProfile::Step { height, ramp_length } => {
            format!("step h = {height} m, ramp {ramp_length} m, v = {} m/s", r.speed)
        }
        RoadProfile::Bumps { height, wavelength, count } => {
            format!("{count} bumps h = {height} m, λ = {wavelength} m, v = {} m/s", r.speed)
        }
        RoadProfile::Profile { points } => {
            format!("profile of {} points, v = {} m/s", points.len(), r.speed)
        }
    }
}

/// Whether `r` is the paper's step road (SPEC §2: h = 5 cm, ideal, 20 m/s): the road of
/// its Table 4 and Figs. 3–14.
pub fn is_paper_step(r: &Road) -> bool {
    *r == Road::paper_step()
}

/// The kinds of road of the `[road]` section.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
enum Kind {
    Step,
    Bumps,
    Profile,
}

/// The keys of a road's shape, every one optional: a missing key takes the default that
/// `suspopt config --default` shows (the paper's step; for bumps the 1 Hz road).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Shape {
    #[serde(skip_serializing_if = "Option::is_none")]
    kind: Option<Kind>,
    #[serde(skip_serializing_if = "Option::is_none")]
    height: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    ramp_length: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    wavelength: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    count: Option<u32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    file: Option<PathBuf>,
    #[serde(skip_serializing_if = "Option::is_none")]
    points: Option<Vec<(f64, f64)>>,
}

/// The road of a configuration: its speed and shape, with a profile's points loaded.
///
/// Written as `[road]` with `speed` and the shape keys (`kind`, `height`, …); the shape
/// keys may also sit in a `[road.profile]` table, the form of suspopt 0.1. A profile is
/// `file = "road.csv"` (relative to the configuration file) or `points = [[s, h], …]`.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadConfig {
    /// The road, profile points loaded.
    pub road: Road,
    /// The profile file it was read from, if any.
    pub file: Option<PathBuf>,
}

impl Default for RoadConfig {
    fn default() -> Self {
        Self { road: Road::paper_step(), file: None }
    }
}

impl RoadConfig {
    fn from_keys(speed: Option<f64>, shape: Shape, base: &Path) -> Result<Self> {
        let speed = speed.unwrap_or(20.0);
        let kind = shape.kind.unwrap_or(match (&shape.file, &shape.points) {
            (None, None) if shape.wavelength.is_some() || shape.count.is_some() => Kind::Bumps,
            (None, None) => Kind::Step,
            _ => Kind::Profile,
        });
        let unused = |keys: &[(&str, bool)]| -> Result<()> {
            match keys.iter().find(|(_, given)| *given) {
                Some((k, _)) => Err(Error::input(format!(
                    "road.{k} does not apply to a road of kind {kind:?}",
                    kind = format!("{kind:?}").to_lowercase()
                ))),
                None => Ok(()),
            }
        };
        let (profile, file) = match kind {
            Kind::Step => {
                unused(&[
                    ("wavelength", shape.wavelength.is_some()),
                    ("count", shape.count.is_some()),
                    ("file", shape.file.is_some()),
                    ("points", shape.points.is_some()),
                ])?;
                let profile = RoadProfile::Step {
                    height: shape.height.unwrap_or(0.05),
                    ramp_length: shape.ramp_length.unwrap_or(0.0),
                };
                (profile, None)
            }
            Kind::Bumps => {
                unused(&[
                    ("ramp_length", shape.ramp_length.is_some()),
                    ("file", shape.file.is_some()),
                    ("points", shape.points.is_some()),
                ])?;
                let profile = RoadProfile::Bumps {
                    height: shape.height.unwrap_or(0.05),
                    wavelength: shape.wavelength.unwrap_or(20.0),
                    count: shape.count.unwrap_or(2),
                };
                (profile, None)
            }
            Kind::Profile => {
                unused(&[
                    ("height", shape.height.is_some()),
                    ("ramp_length", shape.ramp_length.is_some()),
                    ("wavelength", shape.wavelength.is_some()),
                    ("count", shape.count.is_some()),
                ])?;
                match (shape.file, shape.points) {
                    (Some(_), Some(_)) => {
                        return Err(Error::input(
                            "road: give a profile's file or its points, not both",
                        ))
                    }
                    (None, None) => {
                        return Err(Error::input(
                            "road.file: a profile road needs file = \"road.csv\" or points = [[s, h], …]",
                        ))
                    }
                    (Some(f), None) => {
                        let path = if f.is_relative() { base.join(&f) } else { f.clone() };
                        let road = Road::from_csv(&path, speed)?;
                        (road.profile, Some(f))
                    }
                    (None, Some(points)) => {
                        let road = Road { speed, profile: RoadProfile::Profile { points } };
                        road.validate(0.0).map_err(|e| Error::input(format!("road.points: {e}")))?;
                        (road.profile, None)
                    }
                }
            }
        };
        let road = Road { speed, profile };
        road.validate(0.0)?;
        Ok(Self { road, file })
    }

    /// Reads the `[road]` table; file paths are relative to `base`.
    pub fn from_table(table: toml::Table, base: &Path) -> Result<Self> {
        let mut table = table;
        let speed = match table.remove("speed") {
            None => None,
            Some(v) => Some(
                v.as_float()
                    .or_else(|| v.as_integer().map(|i| i as f64))
                    .ok_or_else(|| Error::input(format!("road.speed = {v}: expected a number")))?,
            ),
        };
        let nested = match table.remove("profile") {
            None => None,
            Some(toml::Value::Table(t)) => Some(t),
            Some(v) => {
                return Err(Error::input(format!(
                    "road.profile = {v}: expected a table of the road's shape"
                )))
            }
        };
        let (prefix, shape_table) = match nested {
            Some(t) if table.is_empty() => ("road.profile", t),
            Some(_) => {
                let k = table.keys().next().cloned().unwrap_or_default();
                return Err(Error::input(format!(
                    "road.{k}: give the road's shape in [road] or in [road.profile], not both"
                )));
            }
            None => ("road", table),
        };
        let shape: Shape = serde_path_to_error::deserialize(toml::Value::Table(shape_table))
            .map_err(|e| {
                let path = e.path().to_string();
                let key = if path == "." { String::new() } else { format!(".{path}") };
                Error::input(format!("{prefix}{key}: {}", e.inner().message().replace('\n', "; ")))
            })?;
        Self::from_keys(speed, shape, base)
    }

    /// The `[road]` table that reads back to this road (points inline for a profile).
    pub fn to_table(&self) -> toml::Table {
        let r = &self.road;
        let mut shape = Shape::default();
        match &r.profile {
            RoadProfile::Step { height, ramp_length } => {
                shape.kind = Some(Kind::Step);
                shape.height = Some(*height);
                shape.ramp_length = Some(*ramp_length);
            }
            RoadProfile::Bumps { height, wavelength, count } => {
                shape.kind = Some(Kind::Bumps);
                shape.height = Some(*height);
                shape.wavelength = Some(*wavelength);
                shape.count = Some(*count);
            }
            RoadProfile::Profile { points } => {
                shape.kind = Some(Kind::Profile);
                shape.points = Some(points.clone());
            }
        }
        let mut t = toml::Table::new();
        t.insert("speed".into(), toml::Value::Float(r.speed));
        if let Ok(toml::Value::Table(s)) = toml::Value::try_from(&shape) {
            t.extend(s);
        }
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<RoadConfig> {
        RoadConfig::from_table(text.parse::<toml::Table>().unwrap(), Path::new("."))
    }

    #[test]
    fn missing_keys_take_the_printed_defaults() {
        assert_eq!(parse("").unwrap().road, Road::paper_step());
        let ramp = parse("kind = \"step\"\nramp_length = 0.2").unwrap().road;
        assert_eq!(ramp.profile, RoadProfile::Step { height: 0.05, ramp_length: 0.2 });
        let bumps = parse("kind = \"bumps\"\nwavelength = 0.4").unwrap().road;
        assert_eq!(bumps.profile, RoadProfile::Bumps { height: 0.05, wavelength: 0.4, count: 2 });
        // The nested form of 0.1 reads the same.
        let nested = parse("speed = 15.0\n[profile]\nkind = \"step\"\nramp_length = 0.2").unwrap();
        assert_eq!(nested.road.profile, ramp.profile);
        assert_eq!(nested.road.speed, 15.0);
    }

    #[test]
    fn keys_are_named_with_their_path() {
        let e = parse("[profile]\nkind = \"bumps\"\ncount = -1").unwrap_err().to_string();
        assert!(e.starts_with("road.profile.count:"), "{e}");
        let e = parse("heigth = 0.1").unwrap_err().to_string();
        assert!(e.contains("road") && e.contains("heigth"), "{e}");
        let e = parse("kind = \"step\"\ncount = 3").unwrap_err().to_string();
        assert!(e.contains("road.count does not apply"), "{e}");
    }

    #[test]
    fn a_road_reads_back_from_its_table() {
        for road in [Road::paper_step(), Road::paper_bumps_high()] {
            let c = RoadConfig { road: road.clone(), file: None };
            let back = RoadConfig::from_table(c.to_table(), Path::new(".")).unwrap();
            assert_eq!(back.road, road);
        }
    }
}
