//! The `[road]` section of a configuration (and the `road` of a `[[scenario]]`): its speed
//! and the keys of its kind, every key optional (a missing one takes the default that
//! `suspopt config --default` shows).
//!
//! - `kind = "step"`: `height`, `ramp_length`;
//! - `kind = "bumps"`: `height`, `wavelength`, `count`;
//! - `kind = "profile"`: `file = "road.csv"` (relative to the configuration file; columns
//!   `distance,height` or `distance,left,right`) or `points = [[s, h], …]` or
//!   `[[s, left, right], …]`;
//! - `kind = "iso8608"`: `class = "C"` or `gd0 = 256e-6` (m³), `waviness`, `band = [n_min,
//!   n_max]` (cycles/m), `coherence = "isotropic" | "independent" | "identical"`.
//!
//! The shape keys may also sit in a `[road.profile]` table, the form of suspopt 0.1.

use std::path::{Path, PathBuf};

use ride::spectral::{Coherence, RandomRoad, RoadClass, RoadSpectrum};
use ride::{AnyRoad, Road, RoadProfile};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// The kinds of road of the `[road]` section.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
enum Kind {
    Step,
    Bumps,
    Profile,
    Iso8608,
}

/// The keys of a road, every one optional.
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
    points: Option<Vec<Vec<f64>>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    class: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    gd0: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    waviness: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    band: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    coherence: Option<Coherence>,
}

impl Shape {
    /// The keys given, by name.
    fn given(&self) -> Vec<&'static str> {
        let keys = [
            ("height", self.height.is_some()),
            ("ramp_length", self.ramp_length.is_some()),
            ("wavelength", self.wavelength.is_some()),
            ("count", self.count.is_some()),
            ("file", self.file.is_some()),
            ("points", self.points.is_some()),
            ("class", self.class.is_some()),
            ("gd0", self.gd0.is_some()),
            ("waviness", self.waviness.is_some()),
            ("band", self.band.is_some()),
            ("coherence", self.coherence.is_some()),
        ];
        keys.iter().filter(|k| k.1).map(|k| k.0).collect()
    }
}

/// The road of a configuration, with a profile's points loaded.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadConfig {
    /// The road, profile points loaded.
    pub road: AnyRoad,
    /// The profile file it was read from, if any.
    pub file: Option<PathBuf>,
}

impl Default for RoadConfig {
    fn default() -> Self {
        Self { road: AnyRoad::Time(Road::paper_step()), file: None }
    }
}

/// The keys each kind accepts.
fn keys_of(kind: Kind) -> &'static [&'static str] {
    match kind {
        Kind::Step => &["height", "ramp_length"],
        Kind::Bumps => &["height", "wavelength", "count"],
        Kind::Profile => &["file", "points"],
        Kind::Iso8608 => &["class", "gd0", "waviness", "band", "coherence"],
    }
}

fn kind_name(kind: Kind) -> &'static str {
    match kind {
        Kind::Step => "step",
        Kind::Bumps => "bumps",
        Kind::Profile => "profile",
        Kind::Iso8608 => "iso8608",
    }
}

impl RoadConfig {
    fn from_keys(speed: Option<f64>, shape: Shape, base: &Path, prefix: &str) -> Result<Self> {
        let speed = speed.unwrap_or(20.0);
        let kind = shape.kind.unwrap_or(if shape.file.is_some() || shape.points.is_some() {
            Kind::Profile
        } else if shape.wavelength.is_some() || shape.count.is_some() {
            Kind::Bumps
        } else if shape.class.is_some() || shape.gd0.is_some() {
            Kind::Iso8608
        } else {
            Kind::Step
        });
        if let Some(k) = shape.given().into_iter().find(|k| !keys_of(kind).contains(k)) {
            return Err(Error::key(
                format!("{prefix}.{k}"),
                format!(
                    "{prefix}.{k} does not apply to a road of kind \"{}\" (its keys: {})",
                    kind_name(kind),
                    keys_of(kind).join(", ")
                ),
            ));
        }
        let time = |profile| AnyRoad::Time(Road { speed, profile });
        let (road, file) = match kind {
            Kind::Step => (
                time(RoadProfile::Step {
                    height: shape.height.unwrap_or(0.05),
                    ramp_length: shape.ramp_length.unwrap_or(0.0),
                }),
                None,
            ),
            Kind::Bumps => (
                time(RoadProfile::Bumps {
                    height: shape.height.unwrap_or(0.05),
                    wavelength: shape.wavelength.unwrap_or(20.0),
                    count: shape.count.unwrap_or(2),
                }),
                None,
            ),
            Kind::Profile => match (shape.file, shape.points) {
                (Some(_), Some(_)) => {
                    return Err(Error::input(format!(
                        "{prefix}: give a profile's file or its points, not both"
                    )))
                }
                (None, None) => {
                    return Err(Error::key(
                        format!("{prefix}.file"),
                        format!("{prefix}.file: a profile road needs file = \"road.csv\" or points = [[s, h], …]"),
                    ))
                }
                (Some(f), None) => {
                    let path = if f.is_relative() { base.join(&f) } else { f.clone() };
                    (AnyRoad::Time(Road::from_csv(&path, speed)?), Some(f))
                }
                (None, Some(points)) => (time(inline_points(&points, prefix)?), None),
            },
            Kind::Iso8608 => {
                let mut s = match (&shape.class, shape.gd0) {
                    (Some(_), Some(_)) => {
                        return Err(Error::input(format!(
                            "{prefix}: give the class or gd0, not both"
                        )))
                    }
                    (Some(c), None) => RoadSpectrum::class(
                        super::spec::class(c)
                            .map_err(|e| {
                                Error::key(
                                    format!("{prefix}.class"),
                                    format!("{prefix}.class = {c:?}: expected {e}"),
                                )
                            })?,
                    ),
                    (None, Some(gd0)) => RoadSpectrum { gd0, ..RoadSpectrum::class(RoadClass::C) },
                    (None, None) => RoadSpectrum::class(RoadClass::C),
                };
                if let Some(w) = shape.waviness {
                    s.waviness = w;
                }
                if let Some([a, b]) = shape.band {
                    s.band = (a, b);
                }
                if let Some(c) = shape.coherence {
                    s.coherence = c;
                }
                (AnyRoad::Random(RandomRoad { speed, spectrum: s }), None)
            }
        };
        road.validate(0.0).map_err(|e| {
            let message = format!("{prefix}: {e}");
            match &e {
                // The model names the road's fields `road.<key>` (`road.band n_min`).
                ride::RideError::InvalidParameter { name, .. } => {
                    let field = name.trim_start_matches("road.").split(' ').next().unwrap_or("");
                    Error::key(format!("{prefix}.{field}"), message)
                }
                _ => Error::input(message),
            }
        })?;
        Ok(Self { road, file })
    }

    /// Reads a road table (`[road]`, or a scenario's `road`); file paths are relative to
    /// `base`; `prefix` names it in messages.
    pub fn from_table(table: toml::Table, base: &Path, prefix: &str) -> Result<Self> {
        let mut table = table;
        let speed = match table.remove("speed") {
            None => None,
            Some(v) => Some(v.as_float().or_else(|| v.as_integer().map(|i| i as f64)).ok_or_else(
                || {
                    Error::key(
                        format!("{prefix}.speed"),
                        format!("{prefix}.speed = {v}: expected a number"),
                    )
                },
            )?),
        };
        let nested = match table.remove("profile") {
            None => None,
            Some(toml::Value::Table(t)) => Some(t),
            Some(v) => {
                return Err(Error::input(format!(
                    "{prefix}.profile = {v}: expected a table of the road's shape"
                )))
            }
        };
        let (prefix, shape_table) = match nested {
            Some(t) if table.is_empty() => (format!("{prefix}.profile"), t),
            Some(_) => {
                let k = table.keys().next().cloned().unwrap_or_default();
                return Err(Error::input(format!(
                    "{prefix}.{k}: give the road's shape in [road] or in [road.profile], not both"
                )));
            }
            None => (prefix.to_string(), table),
        };
        let shape: Shape = serde_path_to_error::deserialize(toml::Value::Table(shape_table))
            .map_err(|e| {
                let path = e.path().to_string();
                let key = if path == "." { String::new() } else { format!(".{path}") };
                let message = format!("{prefix}{key}: {}", e.inner().message().replace('\n', "; "));
                Error::key(format!("{prefix}{key}"), message)
            })?;
        Self::from_keys(speed, shape, base, &prefix)
    }

    /// The table that reads back to this road (points inline for a profile).
    pub fn to_table(&self) -> toml::Table {
        let mut shape = Shape::default();
        match &self.road {
            AnyRoad::Time(r) => match &r.profile {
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
                    shape.points = Some(points.iter().map(|p| vec![p.0, p.1]).collect());
                }
                RoadProfile::TwoTrack { points } => {
                    shape.kind = Some(Kind::Profile);
                    shape.points = Some(points.iter().map(|p| vec![p.0, p.1, p.2]).collect());
                }
            },
            AnyRoad::Random(r) => {
                let s = r.spectrum;
                shape.kind = Some(Kind::Iso8608);
                shape.gd0 = Some(s.gd0);
                shape.waviness = Some(s.waviness);
                shape.band = Some([s.band.0, s.band.1]);
                shape.coherence = Some(s.coherence);
            }
        }
        let mut t = toml::Table::new();
        t.insert("speed".into(), toml::Value::Float(self.road.speed()));
        if let Ok(toml::Value::Table(s)) = toml::Value::try_from(&shape) {
            t.extend(s);
        }
        t
    }
}

/// Inline profile points: all `[s, h]` (one track) or all `[s, left, right]` (two).
fn inline_points(points: &[Vec<f64>], prefix: &str) -> Result<RoadProfile> {
    let width = points.first().map_or(2, Vec::len);
    if let Some((k, p)) =
        points.iter().enumerate().find(|(_, p)| p.len() != width || !(2..=3).contains(&p.len()))
    {
        return Err(Error::key(
            format!("{prefix}.points"),
            format!(
                "{prefix}.points[{k}] has {} values: expected every point as [s, h] or every point as [s, left, right]",
                p.len()
            ),
        ));
    }
    Ok(if width == 2 {
        RoadProfile::Profile { points: points.iter().map(|p| (p[0], p[1])).collect() }
    } else {
        RoadProfile::TwoTrack { points: points.iter().map(|p| (p[0], p[1], p[2])).collect() }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<RoadConfig> {
        RoadConfig::from_table(text.parse::<toml::Table>().unwrap(), Path::new("."), "road")
    }

    fn time(c: RoadConfig) -> Road {
        c.road.time().cloned().expect("a road of a given shape")
    }

    #[test]
    fn missing_keys_take_the_printed_defaults() {
        assert_eq!(time(parse("").unwrap()), Road::paper_step());
        let ramp = time(parse("kind = \"step\"\nramp_length = 0.2").unwrap());
        assert_eq!(ramp.profile, RoadProfile::Step { height: 0.05, ramp_length: 0.2 });
        let bumps = time(parse("kind = \"bumps\"\nwavelength = 0.4").unwrap());
        assert_eq!(bumps.profile, RoadProfile::Bumps { height: 0.05, wavelength: 0.4, count: 2 });
        // The nested form of 0.1 reads the same.
        let nested =
            time(parse("speed = 15.0\n[profile]\nkind = \"step\"\nramp_length = 0.2").unwrap());
        assert_eq!(nested.profile, ramp.profile);
        assert_eq!(nested.speed, 15.0);
        let random =
            parse("kind = \"iso8608\"\nclass = \"D\"\ncoherence = \"independent\"").unwrap();
        let r = random.road.random().unwrap();
        assert_eq!((r.spectrum.gd0, r.spectrum.coherence), (1024e-6, Coherence::Independent));
        assert_eq!((r.spectrum.band, r.spectrum.waviness, r.speed), ((0.01, 10.0), 2.0, 20.0));
    }

    #[test]
    fn keys_are_named_with_their_path() {
        let e = parse("[profile]\nkind = \"bumps\"\ncount = -1").unwrap_err().to_string();
        assert!(e.starts_with("road.profile.count:"), "{e}");
        let e = parse("heigth = 0.1").unwrap_err().to_string();
        assert!(e.contains("road") && e.contains("heigth"), "{e}");
        let e = parse("kind = \"step\"\ncount = 3").unwrap_err().to_string();
        assert!(e.contains("road.count does not apply"), "{e}");
        for (text, says) in [
            ("kind = \"iso8608\"\nclass = \"I\"", "road.class"),
            ("kind = \"iso8608\"\ngd0 = -1.0", "gd0"),
            ("kind = \"iso8608\"\nband = [1.0, 0.5]", "band"),
            ("kind = \"iso8608\"\nwaviness = 0.0", "waviness"),
            ("kind = \"iso8608\"\ncoherence = \"partial\"", "coherence"),
            ("kind = \"iso8608\"\nheight = 0.1", "road.height does not apply"),
            ("points = [[0.0, 0.0], [1.0, 0.1, 0.2]]", "points[1]"),
        ] {
            let e = parse(text).unwrap_err().to_string();
            assert!(e.contains(says), "{text}: {e}");
        }
    }

    #[test]
    fn a_road_reads_back_from_its_table() {
        let two = Road {
            speed: 12.0,
            profile: RoadProfile::TwoTrack { points: vec![(0.0, 0.0, 0.01), (1.0, 0.02, 0.0)] },
        };
        for road in [
            AnyRoad::Time(Road::paper_step()),
            AnyRoad::Time(Road::paper_bumps_high()),
            AnyRoad::Time(two),
            AnyRoad::Random(RandomRoad::class(RoadClass::B, 30.0)),
        ] {
            let c = RoadConfig { road: road.clone(), file: None };
            let back = RoadConfig::from_table(c.to_table(), Path::new("."), "road").unwrap();
            assert_eq!(back.road, road);
        }
    }
}
