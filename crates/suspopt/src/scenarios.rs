//! Scenarios: the load cases, speeds and roads a design is judged in.
//!
//! ```toml
//! [[scenario]]
//! name = "driver"                       # required, unique, [A-Za-z0-9_-]
//! road = "step"                         # a --road spelling; default: the [road] section
//! speed = 20.0                          # m/s; default: the [road] section's
//! vehicle = { sprung_mass = 2160.0 }    # overrides of [vehicle] keys
//! weight = 1.0                          # in METRIC@mean; default 1
//! ```
//!
//! Without `[[scenario]]` a study has one scenario, the configuration's vehicle on its road.
//! A code `METRIC@ROAD` whose ROAD is a `--road` spelling and no scenario's name adds a
//! scenario of its own: the study's vehicle on that road, at the study road's speed.

use std::path::Path;

use ride::model::{Model, ParamKind, Parameter};
use ride::AnyRoad;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::objectives::{At, Objective};
use crate::roads::{from_flag, is_road_spelling, SpectrumFlags};

/// Most scenarios a study may have.
pub const MAX_SCENARIOS: usize = 64;

/// A `[[scenario]]` table as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioConfig {
    /// Its name, `[A-Za-z0-9_-]`.
    pub name: String,
    /// A `--road` spelling.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub road: Option<String>,
    /// Speed, m/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<f64>,
    /// Overrides of vehicle keys.
    #[serde(default, skip_serializing_if = "toml::Table::is_empty")]
    pub vehicle: toml::Table,
    /// Weight in `@mean` (> 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weight: Option<f64>,
}

/// A scenario resolved: a model on a road, with its weight.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Its name.
    pub name: String,
    /// The model (the study's, with the scenario's vehicle keys).
    pub model: Model,
    /// The road at its speed.
    pub road: AnyRoad,
    /// Weight in `@mean`.
    pub weight: f64,
    /// Whether it was declared with `[[scenario]]` (else the study's own scenario, or one
    /// a `METRIC@ROAD` code added); only declared ones enter `@max` and `@mean`.
    pub declared: bool,
}

impl Serialize for Scenario {
    /// Name, road, weight and the whole model (for fingerprints and records).
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let (vehicle, suspension) = crate::config::car::tables_of(&self.model);
        let mut st = s.serialize_struct("Scenario", 6)?;
        st.serialize_field("name", &self.name)?;
        st.serialize_field("vehicle", &vehicle)?;
        st.serialize_field("suspension", &suspension)?;
        st.serialize_field("road", &self.road)?;
        st.serialize_field("weight", &self.weight)?;
        st.serialize_field("declared", &self.declared)?;
        st.end()
    }
}

/// The base model with overrides of its `[vehicle]` keys (typed values, not text); keys the
/// model lacks are refused, and messages name each key under `prefix` (`vehicle`,
/// `scenario[0].vehicle`).
pub fn vehicle_with(base: &Model, overrides: &toml::Table, prefix: &str) -> Result<Model> {
    let mut m = *base;
    crate::config::car::set_parameters(&mut m, overrides, ParamKind::Vehicle, prefix)
        .map_err(|e| Error::input(e.to_string()))?;
    check_seat(&m, prefix)?;
    Ok(m)
}

/// Checks that a road suits a model: an ideal step with tyre damping is refused (its tyre
/// force would be infinite), and a two-track profile on a model of one track.
pub fn check_road(model: &Model, road: &AnyRoad) -> Result<()> {
    let damping = model.value(Parameter::TyreDamping).unwrap_or(0.0);
    road.validate(damping)?;
    let family = model.family();
    match road {
        AnyRoad::Time(r) => {
            model
                .road_input(r)
                .map_err(|e| Error::input(format!("road {}: {e}", crate::roads::describe(road))))?;
        }
        AnyRoad::Random(r)
            if family.tracks() == 1
                && r.spectrum.coherence != ride::spectral::Coherence::Isotropic =>
        {
            return Err(Error::input(format!(
                "road {}: coherence = {}: model {family} drives one track, so the coherence of two has no effect: leave it out",
                crate::roads::describe(road),
                r.spectrum.coherence.name()
            )));
        }
        AnyRoad::Random(_) => {}
    }
    Ok(())
}

/// Checks that the seat of a model that has one sits on the body: laterally within the
/// track (|e| ≤ d/2) and longitudinally between the axles (−b ≤ f ≤ a); messages name the
/// key under `prefix`.
pub fn check_seat(m: &Model, prefix: &str) -> Result<()> {
    let Some(v) = m.vehicle() else { return Ok(()) };
    let half = v.track_width / 2.0;
    if v.seat_lateral_offset.abs() > half {
        return Err(Error::input(format!(
            "{prefix}.seat_lateral_offset = {}: expected a seat on the body, within ±track_width/2 = ±{} m",
            crate::output::shown(v.seat_lateral_offset),
            crate::output::shown(half)
        )));
    }
    let (a, b) = (v.cg_to_front_axle, v.cg_to_rear_axle);
    if !(-b..=a).contains(&v.seat_longitudinal_offset) {
        return Err(Error::input(format!(
            "{prefix}.seat_longitudinal_offset = {}: expected a seat on the body, between the rear axle (-cg_to_rear_axle = -{} m) and the front axle (cg_to_front_axle = {} m)",
            crate::output::shown(v.seat_longitudinal_offset),
            crate::output::shown(b),
            crate::output::shown(a)
        )));
    }
    Ok(())
}

/// Checks the `[[scenario]]` declarations alone (for every command that reads a
/// configuration): at most [`MAX_SCENARIOS`], names of `[A-Za-z0-9_-]` (not `max` or
/// `mean`) used once, weights in [`WEIGHTS`].
pub fn check_declarations(declared: &[ScenarioConfig]) -> Result<()> {
    if declared.len() > MAX_SCENARIOS {
        return Err(Error::input(format!(
            "scenario: {} given, at most {MAX_SCENARIOS}",
            declared.len()
        )));
    }
    for (k, s) in declared.iter().enumerate() {
        let at = format!("scenario[{k}] ({:?})", crate::output::excerpt(&s.name));
        if s.name.is_empty()
            || !s.name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
            || matches!(s.name.as_str(), "max" | "mean")
        {
            return Err(Error::input(format!(
                "{at}.name: expected letters, digits, _ or - (and not max or mean)"
            )));
        }
        if let Some(j) = declared[..k].iter().position(|o| o.name == s.name) {
            return Err(Error::input(format!(
                "{at}.name: {:?} is used twice (also scenario[{j}]): each scenario needs a name of its own",
                s.name
            )));
        }
        let weight = s.weight.unwrap_or(1.0);
        if !(weight.is_finite() && (WEIGHTS.0..=WEIGHTS.1).contains(&weight)) {
            return Err(Error::input(format!(
                "{at}.weight = {}: expected {} to {} (the weights of @mean are relative)",
                crate::output::shown(weight),
                crate::output::shown(WEIGHTS.0),
                crate::output::shown(WEIGHTS.1)
            )));
        }
    }
    Ok(())
}

/// The range of a scenario's weight in `@mean`.
pub const WEIGHTS: (f64, f64) = (1e-6, 1e6);

/// Checks the `[[scenario]]` declarations ([`check_declarations`]) and each one's own
/// road and vehicle, as every command that reads a configuration does.
/// (A scenario without a road of its own takes the study's, which a `--road` may replace:
/// only its speed is checked here.)
pub fn check_scenarios(
    declared: &[ScenarioConfig],
    model: &Model,
    road: &AnyRoad,
    base: &Path,
) -> Result<()> {
    check_declarations(declared)?;
    for (k, s) in declared.iter().enumerate() {
        let at = format!("scenario[{k}] ({:?})", s.name);
        let model = vehicle_with(model, &s.vehicle, &format!("{at}.vehicle"))?;
        let speed = s.speed.unwrap_or(road.speed());
        match &s.road {
            Some(spec) => {
                let road = scenario_road(spec, speed, base)
                    .map_err(|e| Error::input(format!("{at}.road: {e}")))?;
                check_road(&model, &road)
                    .map_err(|e| Error::input(format!("{at}.road = {spec:?}: {e}")))?;
            }
            None => road
                .at_speed(speed)
                .validate(0.0)
                .map_err(|e| Error::input(format!("{at}: {e}")))?,
        }
    }
    Ok(())
}

/// A scenario's road spelling at `speed`: a file relative to the configuration's directory
/// `base` where one is there.
fn scenario_road(spec: &str, speed: f64, base: &Path) -> Result<AnyRoad> {
    let path = Path::new(spec);
    let spec = if path.is_relative() && base.join(path).is_file() {
        base.join(path).to_string_lossy().into_owned()
    } else {
        spec.to_string()
    };
    from_flag(&spec, speed, &SpectrumFlags::default())
}

/// The scenarios of a study: the declared ones (or the study's own), then one per road
/// spelling that `codes` name with `@` and no scenario has as its name.
pub fn resolve(
    declared: &[ScenarioConfig],
    model: &Model,
    road: &AnyRoad,
    codes: &[&Objective],
    base: &Path,
) -> Result<Vec<Scenario>> {
    check_declarations(declared)?;
    let mut out: Vec<Scenario> = Vec::new();
    for (k, s) in declared.iter().enumerate() {
        let at = format!("scenario[{k}] ({:?})", s.name);
        let weight = s.weight.unwrap_or(1.0);
        let speed = s.speed.unwrap_or(road.speed());
        let road = match &s.road {
            None => road.at_speed(speed),
            Some(spec) => scenario_road(spec, speed, base)
                .map_err(|e| Error::input(format!("{at}.road: {e}")))?,
        };
        let model = vehicle_with(model, &s.vehicle, &format!("{at}.vehicle"))?;
        check_road(&model, &road).map_err(|e| match &s.road {
            Some(spec) => Error::input(format!("{at}.road = {spec:?}: {e}")),
            None => Error::input(format!("{at}: {e}")),
        })?;
        out.push(Scenario { name: s.name.clone(), model, road, weight, declared: true });
    }
    if out.is_empty() {
        check_road(model, road)?;
        out.push(Scenario {
            name: "study".into(),
            model: *model,
            road: road.clone(),
            weight: 1.0,
            declared: false,
        });
    }
    for o in codes {
        if let At::Named(name) = &o.at {
            if out.iter().any(|s| &s.name == name) {
                continue;
            }
            if !is_road_spelling(name) {
                let names: Vec<&str> =
                    out.iter().filter(|s| s.declared).map(|s| s.name.as_str()).collect();
                return Err(Error::input(format!(
                    "{o}: no scenario named {name:?} (scenarios: {}; or a road such as step, bumps-low, iso8608:C)",
                    if names.is_empty() { "none declared".to_string() } else { names.join(", ") }
                )));
            }
            let r = from_flag(name, road.speed(), &SpectrumFlags::default())
                .map_err(|e| Error::input(format!("{o}: {e}")))?;
            check_road(model, &r).map_err(|e| Error::input(format!("{o}: {e}")))?;
            out.push(Scenario {
                name: name.clone(),
                model: *model,
                road: r,
                weight: 1.0,
                declared: false,
            });
        }
    }
    Ok(out)
}
