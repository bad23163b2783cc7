//! `optimize`: suspopt's own study in Rust, the same code path as `suspopt optimize` (so
//! the same front, bit for bit, for the same settings), returned in memory.

use std::sync::{Arc, Mutex};

use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use suspopt::optimize::plan;
use suspopt::study::setup::measured_columns;
use suspopt::study::{choose_points, Progress, RunOptions};
use suspopt::studydir::StudyDir;

use crate::calls::{matrix, study_problem};
use crate::request::Keywords;
use crate::{guarded, value_error};

/// Runs one study; returns a dict of the front (X, F, columns, values), the chosen points
/// and the history.
#[pyfunction]
#[pyo3(signature = (objectives, constraints, road=None, speed=None, vehicle=None, bounds=None, config=None, pop=None, generations=None, seed=None, scheme=None, knee=None, algorithm=None, partitions=None, model=None, variables=None))]
#[allow(clippy::too_many_arguments)]
fn optimize<'py>(
    py: Python<'py>,
    objectives: Vec<String>,
    constraints: Vec<String>,
    road: Option<Bound<'py, PyAny>>,
    speed: Option<Bound<'py, PyAny>>,
    vehicle: Option<Bound<'py, PyAny>>,
    bounds: Option<Bound<'py, PyAny>>,
    config: Option<&str>,
    pop: Option<Bound<'py, PyAny>>,
    generations: Option<Bound<'py, PyAny>>,
    seed: Option<Bound<'py, PyAny>>,
    scheme: Option<Bound<'py, PyAny>>,
    knee: Option<Bound<'py, PyAny>>,
    algorithm: Option<Bound<'py, PyAny>>,
    partitions: Option<Bound<'py, PyAny>>,
    model: Option<Bound<'py, PyAny>>,
    variables: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let kw = Keywords {
        road: road.as_ref(),
        speed: speed.as_ref(),
        vehicle: vehicle.as_ref(),
        bounds: bounds.as_ref(),
        pop: pop.as_ref(),
        generations: generations.as_ref(),
        seed: seed.as_ref(),
        scheme: scheme.as_ref(),
        knee: knee.as_ref(),
        algorithm: algorithm.as_ref(),
        partitions: partitions.as_ref(),
        model: model.as_ref(),
        variables: variables.as_ref(),
        ..Keywords::default()
    };
    let (cfg, problem) = study_problem(&objectives, &constraints, &kw, config)?;
    // Nothing is written: the run keeps no checkpoint.
    let dir = StudyDir::new(std::path::Path::new("."));
    let mut run =
        plan(&cfg, problem.clone(), &dir, RunOptions { resume: false, progress: Progress::Quiet })
            .map_err(value_error)?;
    run.checkpoint = None;
    // Ctrl-C: the interpreter's signal handlers run between generations (the GIL taken
    // back for a moment); a KeyboardInterrupt they raise ends the run and is re-raised.
    let raised: Arc<Mutex<Option<PyErr>>> = Arc::default();
    let slot = Arc::clone(&raised);
    run.interrupt = Some(Box::new(move || {
        let err = Python::with_gil(|py| py.check_signals().err());
        let stop = err.is_some();
        if let (Some(e), Ok(mut slot)) = (err, slot.lock()) {
            *slot = Some(e);
        }
        stop
    }));
    // numpy's API is fetched now, with no signal pending: fetched first after a run that a
    // Ctrl-C ended, it met the KeyboardInterrupt and panicked ("Failed to access NumPy
    // array API capsule").
    py.check_signals()?;
    let _ = PyArray1::<f64>::zeros(py, 0, false);
    let result = guarded(py, || run.run().map_err(value_error));
    if let Some(e) = raised.lock().ok().and_then(|mut e| e.take()) {
        return Err(e);
    }
    let result = result?;
    py.check_signals()?;
    let measured = measured_columns(&problem);
    let points = choose_points(std::slice::from_ref(&result), measured);
    let m = result.objectives.len();
    let k = result.variables.len();
    let x: Vec<Vec<f64>> = result.front.iter().map(|p| p.design.clone()).collect();
    let f: Vec<Vec<f64>> = result.front.iter().map(|p| p.f.clone()).collect();
    let values: Vec<Vec<f64>> = result.front.iter().map(|p| p.values.clone()).collect();
    let out = PyDict::new(py);
    out.set_item("study", &result.name)?;
    out.set_item("objectives", result.objectives.iter().map(|o| o.code()).collect::<Vec<_>>())?;
    out.set_item("variables", result.variables.clone())?;
    out.set_item("X", matrix(py, &x, k)?)?;
    out.set_item("F", matrix(py, &f, m)?)?;
    out.set_item("columns", result.columns.iter().map(|c| c.code()).collect::<Vec<_>>())?;
    out.set_item("values", matrix(py, &values, result.columns.len())?)?;
    let labels: Vec<String> = points.iter().map(|p| p.label.to_string()).collect();
    let px: Vec<Vec<f64>> = points.iter().map(|p| p.design.clone()).collect();
    let pf: Vec<Vec<f64>> = points.iter().map(|p| p.f.clone()).collect();
    out.set_item("point_labels", labels)?;
    out.set_item("point_X", matrix(py, &px, k)?)?;
    out.set_item("point_F", matrix(py, &pf, m)?)?;
    let h = &result.history;
    out.set_item(
        "generation",
        h.iter().map(|r| r.generation as f64).collect::<Vec<_>>().into_pyarray(py),
    )?;
    out.set_item(
        "evaluations",
        h.iter().map(|r| r.evaluations as f64).collect::<Vec<_>>().into_pyarray(py),
    )?;
    out.set_item(
        "hypervolume",
        h.iter().map(|r| r.hypervolume).collect::<Vec<_>>().into_pyarray(py),
    )?;
    out.set_item("reference_point", PyArray1::from_vec(py, result.reference.clone()))?;
    out.set_item("algorithm", result.algorithm.0)?;
    out.set_item("seed", result.seed)?;
    Ok(out)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(optimize, m)?)?;
    Ok(())
}
