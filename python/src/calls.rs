//! The evaluation calls: peak metrics, stochastic metrics, time histories, modes, and the
//! batch evaluation of a study problem (F and G for pymoo). Large batches run in chunks,
//! with the interpreter's signals checked between them (Ctrl-C stops a long call).

use numpy::{IntoPyArray, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use rayon::prelude::*;
use ride::AnyRoad;
use suspopt::config::{Car, Config};
use suspopt::measure::Scenarios;
use suspopt::objectives::{Constraint, Objective};
use suspopt::optimize::{problem, Goals};
use suspopt::simulate::{history, Names};

use crate::request::{base_config, Keywords};
use crate::{design, designs, guarded, value_error};

/// Designs per chunk of a long call: about a tenth of a second of work on two cores.
const CHUNK: usize = 8192;

/// Rows × columns as a 2-D array.
pub(crate) fn matrix<'py>(
    py: Python<'py>,
    rows: &[Vec<f64>],
    cols: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    flat.into_pyarray(py).reshape([rows.len(), cols])
}

/// `f` of every item, in parallel and in order, chunk by chunk without the GIL, the
/// interpreter's signals checked between chunks.
pub(crate) fn in_chunks<T: Sync, R: Send>(
    py: Python<'_>,
    items: &[T],
    f: impl Fn(usize, &T) -> PyResult<R> + Sync,
) -> PyResult<Vec<R>> {
    let mut out = Vec::with_capacity(items.len());
    for (c, chunk) in items.chunks(CHUNK).enumerate() {
        let start = c * CHUNK;
        let part = guarded(py, || {
            chunk.par_iter().enumerate().map(|(i, x)| f(start + i, x)).collect::<PyResult<Vec<R>>>()
        })?;
        out.extend(part);
        py.check_signals()?;
    }
    Ok(out)
}

/// The configuration of a call: its `config` document with the keywords' overrides.
pub(crate) fn call_config(
    config: Option<&str>,
    kw: &Keywords<'_, '_>,
) -> PyResult<(Config, suspopt::request::Overrides)> {
    let o = kw.overrides()?;
    let mut without_road = o.clone();
    without_road.road = None;
    without_road.speed = None;
    without_road.spectrum = Default::default();
    let cfg = without_road.apply(base_config(config)?).map_err(value_error)?;
    Ok((cfg, o))
}

/// The car of a call that takes no road: `config` with the `vehicle`, `model` and
/// `variables` keywords, its variables bounded for evaluation (a vehicle key by its range).
pub(crate) fn call_car(
    vehicle: Option<&Bound<'_, PyAny>>,
    config: Option<&str>,
    model: Option<&Bound<'_, PyAny>>,
    variables: Option<&Bound<'_, PyAny>>,
) -> PyResult<Car> {
    let kw = Keywords { vehicle, model, variables, ..Keywords::default() };
    let (cfg, _) = call_config(config, &kw)?;
    cfg.evaluation_car(None).map_err(value_error)
}

/// The values of every column for every design on one road, in input order (the CLI's
/// `evaluate`, bit for bit).
fn measure_all(
    py: Python<'_>,
    car: &Car,
    road: AnyRoad,
    ds: &[Vec<f64>],
) -> PyResult<Vec<Vec<f64>>> {
    let scenarios =
        Scenarios::on_road(car.model, car.variables.clone(), road).map_err(value_error)?;
    in_chunks(py, ds, |i, d| {
        scenarios.column_values(d).map_err(|f| {
            value_error(suspopt::error::Error::user_design(format!("X[{i}]"), f.error))
        })
    })
}

/// The model's peak metrics (the paper's car: SA PA RA TF TV SD BA) of every row of `x` (its
/// columns the design variables) on a road of a given shape.
#[pyfunction]
#[pyo3(signature = (x, road=None, speed=None, vehicle=None, config=None, model=None, variables=None))]
#[allow(clippy::too_many_arguments)]
fn evaluate<'py>(
    py: Python<'py>,
    x: PyReadonlyArray2<'py, f64>,
    road: Option<Bound<'py, PyAny>>,
    speed: Option<Bound<'py, PyAny>>,
    vehicle: Option<Bound<'py, PyAny>>,
    config: Option<&str>,
    model: Option<Bound<'py, PyAny>>,
    variables: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let kw = Keywords {
        road: road.as_ref(),
        speed: speed.as_ref(),
        vehicle: vehicle.as_ref(),
        model: model.as_ref(),
        variables: variables.as_ref(),
        ..Keywords::default()
    };
    let (cfg, o) = call_config(config, &kw)?;
    let car = cfg.evaluation_car(None).map_err(value_error)?;
    let ds = designs(&x, &car)?;
    let r = o.road(&cfg).map_err(value_error)?;
    if r.random().is_some() {
        return Err(value_error(
            "road is a random road: its metrics are suspopt.stochastic(X, road_class=…)",
        ));
    }
    let cols = car.model.family().peak_metrics().len();
    let rows = measure_all(py, &car, r, &ds)?;
    matrix(py, &rows, cols)
}

/// The ten stochastic metrics of every row of `x` on a random road: `road_class` or `gd0`,
/// else the configuration's road if it is random, else class C.
#[pyfunction]
#[pyo3(signature = (x, road_class=None, gd0=None, speed=None, coherence=None, band=None, waviness=None, vehicle=None, config=None, model=None, variables=None))]
#[allow(clippy::too_many_arguments)]
fn stochastic<'py>(
    py: Python<'py>,
    x: PyReadonlyArray2<'py, f64>,
    road_class: Option<Bound<'py, PyAny>>,
    gd0: Option<Bound<'py, PyAny>>,
    speed: Option<Bound<'py, PyAny>>,
    coherence: Option<Bound<'py, PyAny>>,
    band: Option<Bound<'py, PyAny>>,
    waviness: Option<Bound<'py, PyAny>>,
    vehicle: Option<Bound<'py, PyAny>>,
    config: Option<&str>,
    model: Option<Bound<'py, PyAny>>,
    variables: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let kw = Keywords {
        road_class: road_class.as_ref(),
        gd0: gd0.as_ref(),
        speed: speed.as_ref(),
        coherence: coherence.as_ref(),
        band: band.as_ref(),
        waviness: waviness.as_ref(),
        vehicle: vehicle.as_ref(),
        model: model.as_ref(),
        variables: variables.as_ref(),
        ..Keywords::default()
    };
    let (cfg, mut o) = call_config(config, &kw)?;
    // No road_class or gd0: the configuration's road if it is a random one, else class C.
    if o.road.is_none() && cfg.road().random().is_none() {
        let c = ride::spectral::RoadSpectrum::class(ride::spectral::RoadClass::C);
        o.road = Some(suspopt::request::RoadChoice::Spectrum(c));
    }
    let car = cfg.evaluation_car(None).map_err(value_error)?;
    let ds = designs(&x, &car)?;
    let r = o.road(&cfg).map_err(value_error)?;
    let cols = car.model.family().rms_metrics().len();
    let rows = measure_all(py, &car, r, &ds)?;
    matrix(py, &rows, cols)
}

/// The time history of one design: (column names, samples × columns).
#[pyfunction]
#[pyo3(signature = (d, road=None, speed=None, sample=None, duration=None, comfort=false, vehicle=None, config=None, model=None, variables=None))]
#[allow(clippy::too_many_arguments)]
fn simulate<'py>(
    py: Python<'py>,
    d: PyReadonlyArray1<'py, f64>,
    road: Option<Bound<'py, PyAny>>,
    speed: Option<Bound<'py, PyAny>>,
    sample: Option<Bound<'py, PyAny>>,
    duration: Option<Bound<'py, PyAny>>,
    comfort: bool,
    vehicle: Option<Bound<'py, PyAny>>,
    config: Option<&str>,
    model: Option<Bound<'py, PyAny>>,
    variables: Option<Bound<'py, PyAny>>,
) -> PyResult<(Vec<String>, Bound<'py, PyArray2<f64>>)> {
    let kw = Keywords {
        road: road.as_ref(),
        speed: speed.as_ref(),
        vehicle: vehicle.as_ref(),
        model: model.as_ref(),
        variables: variables.as_ref(),
        ..Keywords::default()
    };
    let (cfg, o) = call_config(config, &kw)?;
    let car = cfg.evaluation_car(None).map_err(value_error)?;
    let d = design(&d, &car)?;
    let sample = crate::request::opt_real(sample.as_ref(), "sample")?.unwrap_or(1e-3);
    let duration = crate::request::opt_real(duration.as_ref(), "duration")?;
    let any = o.road(&cfg).map_err(value_error)?;
    let Some(r) = any.time().cloned() else {
        return Err(value_error(
            "road is a spectrum, not one history: synthesise a realisation first (suspopt road)",
        ));
    };
    let m = car.with(&d).map_err(value_error)?;
    suspopt::scenarios::check_road(&m, &any).map_err(value_error)?;
    let names = Names { sample: "sample =", duration: "duration =" };
    let table =
        guarded(py, || history(&m, &r, sample, duration, comfort, names).map_err(value_error))?;
    let cols = table.columns.len();
    Ok((table.columns, matrix(py, &table.rows, cols)?))
}

/// The modes of one design: (label, natural Hz, damped Hz, damping ratio) each.
#[pyfunction]
#[pyo3(signature = (d, vehicle=None, config=None, model=None, variables=None))]
fn modes(
    d: PyReadonlyArray1<'_, f64>,
    vehicle: Option<Bound<'_, PyAny>>,
    config: Option<&str>,
    model: Option<Bound<'_, PyAny>>,
    variables: Option<Bound<'_, PyAny>>,
) -> PyResult<Vec<(String, f64, f64, f64)>> {
    let car = call_car(vehicle.as_ref(), config, model.as_ref(), variables.as_ref())?;
    let d = design(&d, &car)?;
    let m = car.with(&d).and_then(|m| m.modes()).map_err(value_error)?;
    Ok(m.into_iter()
        .map(|x| (x.label, x.natural_frequency, x.damped_frequency, x.damping_ratio))
        .collect())
}

/// The study problem of `objectives` and `constraints` (the CLI's codes): the configuration
/// with the keywords' overrides (the road as the study road) and the problem.
pub(crate) fn study_problem(
    objectives: &[String],
    constraints: &[String],
    kw: &Keywords<'_, '_>,
    config: Option<&str>,
) -> PyResult<(Config, suspopt::problem::SuspensionProblem)> {
    let cfg = kw.overrides()?.apply(base_config(config)?).map_err(value_error)?;
    let parse_o = |s: &String| s.parse::<Objective>().map_err(value_error);
    let parse_c = |s: &String| s.parse::<Constraint>().map_err(value_error);
    let goals = Goals {
        objectives: Some(objectives.iter().map(parse_o).collect::<PyResult<_>>()?),
        constraints: Some(constraints.iter().map(parse_c).collect::<PyResult<_>>()?),
    };
    let p = problem(&cfg, &goals).map_err(value_error)?;
    Ok((cfg, p))
}

/// F (n × objectives) and G (n × (constraints + 1), ≤ 0 feasible) of every row of `x`.
/// pymoo needs numbers: G's last column is 1 for a design that cannot be measured (its F is
/// then 0) and 0 otherwise. A row that is not a valid design is a `ValueError`.
#[pyfunction]
#[pyo3(signature = (x, objectives, constraints, road=None, speed=None, vehicle=None, bounds=None, config=None, model=None, variables=None))]
#[allow(clippy::type_complexity, clippy::too_many_arguments)]
fn problem_evaluate<'py>(
    py: Python<'py>,
    x: PyReadonlyArray2<'py, f64>,
    objectives: Vec<String>,
    constraints: Vec<String>,
    road: Option<Bound<'py, PyAny>>,
    speed: Option<Bound<'py, PyAny>>,
    vehicle: Option<Bound<'py, PyAny>>,
    bounds: Option<Bound<'py, PyAny>>,
    config: Option<&str>,
    model: Option<Bound<'py, PyAny>>,
    variables: Option<Bound<'py, PyAny>>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>)> {
    let kw = Keywords {
        road: road.as_ref(),
        speed: speed.as_ref(),
        vehicle: vehicle.as_ref(),
        bounds: bounds.as_ref(),
        model: model.as_ref(),
        variables: variables.as_ref(),
        ..Keywords::default()
    };
    let (_, p) = study_problem(&objectives, &constraints, &kw, config)?;
    let xs = designs(&x, p.car())?;
    let (m, c) = (moea::Problem::objectives(&p), moea::Problem::constraints(&p));
    let out = in_chunks(py, &xs, |i, x| {
        moea::Problem::evaluate(&p, x).map_err(|e| value_error(format!("X[{i}]: {e}")))
    })?;
    let (f, g): (Vec<Vec<f64>>, Vec<Vec<f64>>) = out
        .into_iter()
        .map(|o| match o {
            moea::Outcome::Evaluated(e) => (e.f, e.g.into_iter().chain([0.0]).collect()),
            moea::Outcome::Unmeasurable(_) => (vec![0.0; m], [vec![0.0; c], vec![1.0]].concat()),
        })
        .unzip();
    Ok((matrix(py, &f, m)?, matrix(py, &g, c + 1)?))
}

/// The design variables' bounds (lower, upper) of the configuration, in their order.
#[pyfunction]
#[pyo3(signature = (vehicle=None, bounds=None, config=None, model=None, variables=None))]
fn bounds(
    vehicle: Option<Bound<'_, PyAny>>,
    bounds: Option<Bound<'_, PyAny>>,
    config: Option<&str>,
    model: Option<Bound<'_, PyAny>>,
    variables: Option<Bound<'_, PyAny>>,
) -> PyResult<Vec<(f64, f64)>> {
    let kw = Keywords {
        vehicle: vehicle.as_ref(),
        bounds: bounds.as_ref(),
        model: model.as_ref(),
        variables: variables.as_ref(),
        ..Keywords::default()
    };
    let (cfg, _) = call_config(config, &kw)?;
    Ok(cfg.car().map_err(value_error)?.variables.bounds().to_vec())
}

/// The International Roughness Index of each track of a profile file, or its expectation
/// on a random road: (track, IRI m/km) pairs.
#[pyfunction]
#[pyo3(signature = (road=None, road_class=None, gd0=None, band=None, waviness=None))]
fn iri(
    road: Option<Bound<'_, PyAny>>,
    road_class: Option<Bound<'_, PyAny>>,
    gd0: Option<Bound<'_, PyAny>>,
    band: Option<Bound<'_, PyAny>>,
    waviness: Option<Bound<'_, PyAny>>,
) -> PyResult<Vec<(String, f64)>> {
    let kw = Keywords {
        road: road.as_ref(),
        road_class: road_class.as_ref(),
        gd0: gd0.as_ref(),
        band: band.as_ref(),
        waviness: waviness.as_ref(),
        ..Keywords::default()
    };
    let o = kw.overrides()?;
    if o.road.is_none() {
        return Err(value_error("give road (a profile file or iso8608:…), road_class or gd0"));
    }
    let r = o.road(&Config::default()).map_err(value_error)?;
    let tracks = suspopt::roads::iri(&r, "road").map_err(value_error)?;
    Ok(tracks.into_iter().map(|t| (t.track.name().to_string(), t.iri)).collect())
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(iri, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(stochastic, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(modes, m)?)?;
    m.add_function(wrap_pyfunction!(problem_evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(bounds, m)?)?;
    Ok(())
}
