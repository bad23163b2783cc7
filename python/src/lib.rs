//! `suspopt._core`: the Rust side of the Python package. Arrays in, arrays out; every call
//! copies its inputs, releases the GIL and works in Rust (rayon inside), and turns every
//! error into the one-line message the CLI prints (`ValueError`, `TypeError` for shapes).
//! A Rust panic never crosses into the interpreter: it becomes a `RuntimeError`.

mod calls;
mod models;
mod request;
mod study;

use std::panic::{catch_unwind, AssertUnwindSafe};

use numpy::{PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use suspopt::config::Car;

/// An error of suspopt as a Python `ValueError` with the CLI's message.
pub(crate) fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(suspopt::output::printable(&e.to_string()))
}

/// Runs `f` without the GIL, a panic turned into a `RuntimeError`.
pub(crate) fn guarded<T: Send>(
    py: Python<'_>,
    f: impl FnOnce() -> PyResult<T> + Send,
) -> PyResult<T> {
    py.allow_threads(|| catch_unwind(AssertUnwindSafe(f))).unwrap_or_else(|p| {
        let what = p
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_else(|| "unknown".into());
        Err(PyRuntimeError::new_err(format!(
            "internal error in suspopt (a Rust panic, caught): {what}; please report it"
        )))
    })
}

/// The most designs one call takes (`suspopt.MAX_DESIGNS`): about what the CLI's largest
/// `--designs` file (256 MB) holds, 0.5 GB of input; more are split into calls
/// (`suspopt.dask` does).
pub(crate) const MAX_DESIGNS: usize = 10_000_000;

/// The error for `rows` designs over [`MAX_DESIGNS`].
pub(crate) fn too_many_rows(rows: usize) -> PyErr {
    PyValueError::new_err(format!(
        "X has {rows} rows: expected at most {MAX_DESIGNS} (suspopt.MAX_DESIGNS) designs per call; evaluate them in parts"
    ))
}

/// The designs of an (n, k) array whose columns are the car's k design variables, each row
/// checked as the CLI checks a `--designs` row.
pub(crate) fn designs(x: &PyReadonlyArray2<'_, f64>, car: &Car) -> PyResult<Vec<Vec<f64>>> {
    let shape = x.shape();
    if shape[0] > MAX_DESIGNS {
        return Err(too_many_rows(shape[0]));
    }
    let k = car.names().len();
    if shape[1] != k {
        return Err(PyTypeError::new_err(format!(
            "X has shape ({}, {}): expected (n, {k}), columns {} (model {}'s design variables; choose them with variables=)",
            shape[0],
            shape[1],
            car.names().join(", "),
            car.model.family()
        )));
    }
    let a = x.as_array();
    (0..shape[0])
        .map(|i| {
            let v: Vec<f64> = (0..k).map(|j| a[[i, j]]).collect();
            check(car, &v).map_err(|e| PyValueError::new_err(format!("X[{i}]: {e}")))?;
            Ok(v)
        })
        .collect()
}

/// Checks a design's values against their parameters' plausible ranges.
fn check(car: &Car, x: &[f64]) -> Result<(), ride::RideError> {
    let mut m = car.model;
    for (n, v) in car.names().iter().zip(x) {
        m.set(n, *v)?;
    }
    Ok(())
}

/// One design of a (k,) array of the car's design variables.
pub(crate) fn design(x: &PyReadonlyArray1<'_, f64>, car: &Car) -> PyResult<Vec<f64>> {
    let a = x.as_slice().map_err(|e| PyTypeError::new_err(e.to_string()))?;
    if a.len() != car.names().len() {
        return Err(PyTypeError::new_err(format!(
            "design has {} values: expected {}, {} (model {}'s design variables; choose them with variables=)",
            a.len(),
            car.names().len(),
            car.names().join(", "),
            car.model.family()
        )));
    }
    check(car, a).map_err(|e| PyValueError::new_err(format!("design: {e}")))?;
    Ok(a.to_vec())
}

/// A panic inside the guard, for the test that proves it is caught.
#[pyfunction]
fn _check_panic_guard(py: Python<'_>) -> PyResult<()> {
    guarded(py, || -> PyResult<()> { panic!("deliberate panic of _check_panic_guard") })
}

/// The package version (the workspace's).
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("MAX_DESIGNS", MAX_DESIGNS)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    m.add_function(wrap_pyfunction!(_check_panic_guard, m)?)?;
    calls::register(m)?;
    models::register(m)?;
    study::register(m)?;
    Ok(())
}
