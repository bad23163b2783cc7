//! The car of a configuration: its model (`[vehicle] model`, the `[vehicle]` keys and the
//! `[suspension]` values), its design variables (`[design] variables`) and their bounds
//! (`[bounds]`), read from TOML tables and written back to them.
//!
//! Every key is a parameter of the model's family ([`Family::parameters`]): a `[vehicle]`
//! key must be one of its vehicle parameters, a `[suspension]` key one of its suspension
//! parameters, and a `[bounds]` key any of its parameters (bounds of a parameter that is not
//! a design variable are kept, unused, so that one file serves several variable lists). A
//! key the family lacks is an error naming the family and its keys.

use std::collections::BTreeMap;

use ride::model::{DesignVariables, Family, Model, ParamKind};

use crate::error::{Error, Result};
use crate::output::excerpt;

/// Bounds as given, by parameter: `(lower, upper)`, a missing end the parameter's default.
pub type GivenBounds = BTreeMap<String, (Option<f64>, Option<f64>)>;

/// A model and the design variables an optimizer varies on it.
#[derive(Debug, Clone, PartialEq)]
pub struct Car {
    /// The family and every parameter's value (the design variables' values are the
    /// reference design W's).
    pub model: Model,
    /// The design variables, in order, with their bounds.
    pub variables: DesignVariables,
}

impl Car {
    /// The reference design W: the design variables' values in the model.
    pub fn reference(&self) -> Vec<f64> {
        self.variables.values(&self.model)
    }

    /// The design variables' names, in order.
    pub fn names(&self) -> &[&'static str] {
        self.variables.names()
    }

    /// The model with its design variables set to `x`.
    pub fn with(&self, x: &[f64]) -> std::result::Result<Model, ride::RideError> {
        self.variables.with(&self.model, x)
    }

    /// The names as a comma-separated list (a CSV header's first columns).
    pub fn header(&self) -> String {
        self.names().join(",")
    }

    /// `name = value` for each variable of design `x`, for messages and notes.
    pub fn describe(&self, x: &[f64]) -> String {
        self.names().iter().zip(x).map(|(n, v)| format!("{n} = {v}")).collect::<Vec<_>>().join(", ")
    }
}

/// A TOML number as `f64` (integers accepted), or an error naming `key`.
pub fn number(key: &str, v: &toml::Value) -> Result<f64> {
    match v {
        toml::Value::Float(x) => Ok(*x),
        toml::Value::Integer(i) => Ok(*i as f64),
        other => {
            Err(Error::key(key, format!("{key}: expected a number, found {}", other.type_str())))
        }
    }
}

/// The model's family from `[vehicle] model` (default `full-seat`).
fn family_of(vehicle: &toml::Table) -> Result<Family> {
    match vehicle.get("model") {
        None => Ok(Family::FullSeat),
        Some(toml::Value::String(name)) => Family::from_name(name).map_err(|_| {
            Error::key(
                "vehicle.model",
                format!(
                    "vehicle.model = {:?}: unknown model (expected one of {})",
                    excerpt(name),
                    family_names()
                ),
            )
        }),
        Some(other) => Err(Error::key(
            "vehicle.model",
            format!(
                "vehicle.model: expected a model name ({}), found {}",
                family_names(),
                other.type_str()
            ),
        )),
    }
}

/// The families' names, for messages.
pub fn family_names() -> String {
    Family::ALL.iter().map(|f| f.name()).collect::<Vec<_>>().join(", ")
}

/// The names of a family's parameters of one kind, for messages.
fn keys_of(family: Family, kind: ParamKind) -> String {
    let keys: Vec<&str> =
        family.parameters().iter().filter(|p| p.kind == kind).map(|p| p.name).collect();
    keys.join(", ")
}

/// Sets `model`'s parameters of `kind` from a table's keys (`section.key` in messages).
pub fn set_parameters(
    model: &mut Model,
    table: &toml::Table,
    kind: ParamKind,
    section: &str,
) -> Result<()> {
    let family = model.family();
    for (k, v) in table {
        let key = format!("{section}.{}", excerpt(k));
        if kind == ParamKind::Vehicle && k == "model" {
            if section == "vehicle" {
                continue;
            }
            return Err(Error::key(
                &key,
                format!("{key}: a scenario keeps the study's model ([vehicle] model = \"{family}\"); give it vehicle keys only"),
            ));
        }
        match family.spec(k) {
            Some(p) if p.kind == kind => {}
            Some(p) => {
                return Err(Error::key(
                    &key,
                    format!(
                        "{key}: {k} is a {} parameter of model {family}: write it under [{}]",
                        p.kind.section(),
                        p.kind.section()
                    ),
                ))
            }
            None => {
                return Err(Error::key(
                    &key,
                    format!(
                        "{key}: model {family} has no {} parameter {:?} (its {} keys: {})",
                        kind.section(),
                        excerpt(k),
                        kind.section(),
                        keys_of(family, kind)
                    ),
                ))
            }
        }
        let x = number(&key, v)?;
        model.set(k, x).map_err(|e| {
            let own = format!("{}.{k}", kind.section());
            Error::key(&key, e.to_string().replacen(&own, &key, 1))
        })?;
    }
    Ok(())
}

/// The model of a `[vehicle]` and a `[suspension]` table.
pub fn model_of(vehicle: &toml::Table, suspension: &toml::Table) -> Result<Model> {
    let mut model = Model::new(family_of(vehicle)?);
    set_parameters(&mut model, vehicle, ParamKind::Vehicle, "vehicle")?;
    set_parameters(&mut model, suspension, ParamKind::Suspension, "suspension")?;
    Ok(model)
}

/// The `[vehicle]` table of a model (its `model` key first) and its `[suspension]` table.
pub fn tables_of(model: &Model) -> (toml::Table, toml::Table) {
    let mut vehicle = toml::Table::new();
    let mut suspension = toml::Table::new();
    vehicle.insert("model".into(), toml::Value::String(model.family().name().into()));
    for (p, v) in model.parameters() {
        let t = if p.kind == ParamKind::Vehicle { &mut vehicle } else { &mut suspension };
        t.insert(p.name.into(), toml::Value::Float(v));
    }
    (vehicle, suspension)
}

/// The `[bounds]` table as given: each key a table `{ lower = …, upper = … }` (either may
/// be missing).
pub fn bounds_of(table: &toml::Table) -> Result<GivenBounds> {
    let mut out = GivenBounds::new();
    for (name, v) in table {
        let key = format!("bounds.{}", excerpt(name));
        let t = v.as_table().ok_or_else(|| {
            Error::key(&key, format!("{key}: expected a table {{ lower = …, upper = … }}"))
        })?;
        let end = |e: &str| -> Result<Option<f64>> {
            t.get(e).map(|v| number(&format!("{key}.{e}"), v)).transpose()
        };
        let (lower, upper) = (end("lower")?, end("upper")?);
        if let Some(k) = t.keys().find(|k| *k != "lower" && *k != "upper") {
            return Err(Error::key(
                &key,
                format!("{key}.{}: unknown key (expected lower, upper)", excerpt(k)),
            ));
        }
        out.insert(name.clone(), (lower, upper));
    }
    Ok(out)
}

/// The `[bounds]` table of given bounds.
pub fn bounds_table(bounds: &GivenBounds) -> toml::Table {
    bounds
        .iter()
        .map(|(name, (lo, hi))| {
            let mut t = toml::Table::new();
            if let Some(lo) = lo {
                t.insert("lower".into(), toml::Value::Float(*lo));
            }
            if let Some(hi) = hi {
                t.insert("upper".into(), toml::Value::Float(*hi));
            }
            (name.clone(), toml::Value::Table(t))
        })
        .collect()
}

/// The design variables `names` (default: the family's) of `family`, bounded by `bounds`
/// where given and by the parameter's default bounds otherwise. A bound on a key the family
/// lacks, a variable the family lacks, one listed twice, a `[vehicle]` key without bounds,
/// or bounds outside the parameter's range are errors naming the key.
pub fn variables_of(
    family: Family,
    names: Option<&[String]>,
    bounds: &GivenBounds,
) -> Result<DesignVariables> {
    for name in bounds.keys() {
        if family.spec(name).is_none() {
            return Err(Error::key(
                format!("bounds.{}", excerpt(name)),
                format!(
                    "bounds.{}: model {family} has no parameter {:?} (its parameters: {})",
                    excerpt(name),
                    excerpt(name),
                    family.parameter_list()
                ),
            ));
        }
    }
    // A bound given, its missing end the parameter's default (a vehicle key has none).
    let resolved = |name: &str| {
        let (lo, hi) = bounds.get(name).copied().unwrap_or((None, None));
        let default = family.default_bounds(name);
        (lo.or(default.map(|d| d.0)), hi.or(default.map(|d| d.1)))
    };
    for name in bounds.keys() {
        let spec = family.spec(name).expect("checked above");
        let (lower, upper) = resolved(name);
        let at = |end: &str| format!("bounds.{name}.{end}");
        for (end, v) in [("lower", lower), ("upper", upper)] {
            if let Some(v) =
                v.filter(|v| !(v.is_finite() && (spec.range.0..=spec.range.1).contains(v)))
            {
                let e = ride::RideError::InvalidParameter {
                    name: at(end),
                    value: v,
                    expected: format!(
                        "{} to {} {}",
                        crate::output::shown(spec.range.0),
                        crate::output::shown(spec.range.1),
                        spec.unit
                    ),
                };
                return Err(Error::key(at(end), e.to_string()));
            }
        }
        if let (Some(lo), Some(hi)) = (lower, upper) {
            if lo > hi {
                return Err(Error::key(
                    at("lower"),
                    format!(
                        "bounds.{name}.lower = {}: expected at most bounds.{name}.upper = {}",
                        crate::output::shown(lo),
                        crate::output::shown(hi)
                    ),
                ));
            }
        }
    }
    let names: Vec<&str> = match names {
        Some(n) => n.iter().map(String::as_str).collect(),
        None => family.default_variables().to_vec(),
    };
    if names.is_empty() {
        return Err(Error::key(
            "design.variables",
            format!(
                "design.variables is empty: expected one or more of model {family}'s parameters ({})",
                family.parameter_list()
            ),
        ));
    }
    for (i, n) in names.iter().enumerate() {
        if family.spec(n).is_none() {
            return Err(Error::key(
                "design.variables",
                format!(
                    "design.variables: model {family} has no parameter {:?} (its parameters: {})",
                    excerpt(n),
                    family.parameter_list()
                ),
            ));
        }
        if names[..i].contains(n) {
            return Err(Error::key(
                "design.variables",
                format!("design.variables: {n} is listed twice (each variable once)"),
            ));
        }
        let spec = family.spec(n).expect("checked");
        if let (None, _) | (_, None) = resolved(n) {
            return Err(Error::key(
                format!("bounds.{n}"),
                format!(
                    "bounds.{n}: the design variable {n} is a [vehicle] key of model {family}, which has no default bounds: give [bounds] {n} = {{ lower = …, upper = … }} ({})",
                    spec.unit
                ),
            ));
        }
    }
    DesignVariables::new(family, &names, |n| match resolved(n) {
        (Some(lo), Some(hi)) => Some((lo, hi)),
        _ => None,
    })
    .map_err(|e| Error::key("bounds", e.to_string()))
}

/// The variables `names` of `family` for evaluating designs, not optimizing them: as
/// [`variables_of`], but a variable without bounds (a `[vehicle]` key) is bounded by its
/// plausible range.
pub fn evaluation_variables(
    family: Family,
    names: Option<&[String]>,
    bounds: &GivenBounds,
) -> Result<DesignVariables> {
    let mut b = bounds.clone();
    let list: Vec<String> = match names {
        Some(n) => n.to_vec(),
        None => family.default_variables().iter().map(|s| s.to_string()).collect(),
    };
    for n in &list {
        if let Some(spec) = family.spec(n) {
            if spec.bounds.is_none() {
                let e = b.entry(n.clone()).or_insert((None, None));
                *e = (e.0.or(Some(spec.range.0)), e.1.or(Some(spec.range.1)));
            }
        }
    }
    variables_of(family, Some(&list), &b)
}

#[cfg(test)]
#[path = "car_tests.rs"]
mod tests;
