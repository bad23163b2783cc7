//! The model families from Python: their names, a model's parameter table, and the car of
//! a call (its design variables, codes and reference design), for the wrappers to shape X.

use pyo3::prelude::*;

use crate::calls::call_car;
use crate::value_error;

/// The design variables, peak codes and random-road codes of a call's car: its model
/// (`model=`, else `config`'s) and variables (`variables=`, else `config`'s, else the
/// model's).
#[pyfunction]
#[pyo3(signature = (vehicle=None, config=None, model=None, variables=None))]
#[allow(clippy::type_complexity)]
fn layout(
    vehicle: Option<Bound<'_, PyAny>>,
    config: Option<&str>,
    model: Option<Bound<'_, PyAny>>,
    variables: Option<Bound<'_, PyAny>>,
) -> PyResult<(String, Vec<String>, Vec<String>, Vec<String>)> {
    let car = call_car(vehicle.as_ref(), config, model.as_ref(), variables.as_ref())?;
    let f = car.model.family();
    let codes = |c: Vec<&str>| c.into_iter().map(String::from).collect::<Vec<_>>();
    Ok((
        f.name().to_string(),
        car.names().iter().map(|n| n.to_string()).collect(),
        codes(f.peak_metrics().iter().map(|m| m.code()).collect()),
        codes(f.rms_metrics().iter().map(|m| m.code()).collect()),
    ))
}

/// The reference design W of a call's car over its design variables (the CLI's
/// `--design w`).
#[pyfunction]
#[pyo3(signature = (vehicle=None, config=None, model=None, variables=None))]
fn reference(
    vehicle: Option<Bound<'_, PyAny>>,
    config: Option<&str>,
    model: Option<Bound<'_, PyAny>>,
    variables: Option<Bound<'_, PyAny>>,
) -> PyResult<Vec<f64>> {
    Ok(call_car(vehicle.as_ref(), config, model.as_ref(), variables.as_ref())?.reference())
}

/// The names of the model families.
#[pyfunction]
fn models() -> Vec<&'static str> {
    ride::model::Family::ALL.iter().map(|f| f.name()).collect()
}

/// A model's parameters: dicts of name, section (`vehicle` or `suspension`), unit, default,
/// plausible range, default bounds (None for a vehicle key) and meaning; its peak and
/// random-road codes and default design variables.
#[pyfunction]
fn parameters<'py>(py: Python<'py>, model: &str) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    use pyo3::types::PyDict;
    let f = ride::model::Family::from_name(model).map_err(|_| {
        value_error(format!(
            "model = \"{}\": expected one of {}",
            suspopt::output::excerpt(model),
            suspopt::config::family_names()
        ))
    })?;
    let out = PyDict::new(py);
    let params = f
        .parameters()
        .iter()
        .map(|p| {
            let d = PyDict::new(py);
            d.set_item("name", p.name)?;
            d.set_item("section", p.kind.section())?;
            d.set_item("unit", p.unit)?;
            d.set_item("default", p.default)?;
            d.set_item("range", p.range)?;
            d.set_item("bounds", p.bounds)?;
            d.set_item("meaning", p.meaning)?;
            Ok(d)
        })
        .collect::<PyResult<Vec<_>>>()?;
    out.set_item("model", f.name())?;
    out.set_item("parameters", params)?;
    out.set_item("peak_codes", f.peak_metrics().iter().map(|m| m.code()).collect::<Vec<_>>())?;
    out.set_item("random_codes", f.rms_metrics().iter().map(|m| m.code()).collect::<Vec<_>>())?;
    out.set_item("variables", f.default_variables().to_vec())?;
    Ok(out)
}

/// Registers the functions.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(models, m)?)?;
    m.add_function(wrap_pyfunction!(parameters, m)?)?;
    m.add_function(wrap_pyfunction!(layout, m)?)?;
    m.add_function(wrap_pyfunction!(reference, m)?)?;
    Ok(())
}
