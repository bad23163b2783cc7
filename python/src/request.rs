//! Python values into the library's typed request: every keyword read by its type — a real
//! number (not a bool, not text, finite), a whole number, a name, a mapping of
//! `[vehicle]` keys, bounds as pairs — and checked by the same functions as the command
//! line, with messages that name the keyword. No TOML text is written from Python values;
//! a `config` given as text is a whole configuration document, read as a file is.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyMapping, PyString};
use suspopt::config::{Config, Named};
use suspopt::request::{Overrides, RoadChoice, StudyOverrides};
use suspopt::roads::{spec, SpectrumFlags};

use crate::value_error;

/// The `repr` of a value, shortened, for messages.
fn shown(v: &Bound<'_, PyAny>) -> String {
    let r = v.repr().map(|r| r.to_string()).unwrap_or_else(|_| "?".into());
    suspopt::output::excerpt(&r)
}

/// `v` as a finite real number; a bool, text or a non-number is a `TypeError`, NaN or ±inf
/// a `ValueError`, each naming `field`.
pub(crate) fn real(v: &Bound<'_, PyAny>, field: &str) -> PyResult<f64> {
    if v.is_instance_of::<PyBool>() || v.is_instance_of::<PyString>() {
        return Err(PyTypeError::new_err(format!("{field} = {}: expected a number", shown(v))));
    }
    let x: f64 = v
        .extract()
        .map_err(|_| PyTypeError::new_err(format!("{field} = {}: expected a number", shown(v))))?;
    if !x.is_finite() {
        return Err(PyValueError::new_err(format!("{field} = {x}: expected a finite number")));
    }
    Ok(x)
}

/// An optional keyword as a real number (`None` is absent).
pub(crate) fn opt_real(v: Option<&Bound<'_, PyAny>>, field: &str) -> PyResult<Option<f64>> {
    v.filter(|v| !v.is_none()).map(|v| real(v, field)).transpose()
}

/// A whole number ≥ 0 (an int or a numpy integer; not a bool, not a float).
pub(crate) fn whole(v: &Bound<'_, PyAny>, field: &str) -> PyResult<u64> {
    let type_error =
        || PyTypeError::new_err(format!("{field} = {}: expected a whole number", shown(v)));
    if v.is_instance_of::<PyBool>() || !v.hasattr("__index__")? {
        return Err(type_error());
    }
    let n: i128 = v.call_method0("__index__")?.extract().map_err(|_| type_error())?;
    u64::try_from(n)
        .map_err(|_| PyValueError::new_err(format!("{field} = {n}: expected a whole number >= 0")))
}

/// An optional whole number checked by `check`.
fn opt_whole<T>(
    v: Option<&Bound<'_, PyAny>>,
    field: &str,
    check: impl Fn(u64) -> Result<T, String>,
) -> PyResult<Option<T>> {
    v.filter(|v| !v.is_none())
        .map(|v| {
            let n = whole(v, field)?;
            check(n).map_err(|e| value_error(format!("{field} = {n}: expected {e}")))
        })
        .transpose()
}

/// An optional name (a `str`), read by `parse`.
pub(crate) fn opt_name<T>(
    v: Option<&Bound<'_, PyAny>>,
    field: &str,
    parse: impl Fn(&str) -> Result<T, String>,
) -> PyResult<Option<T>> {
    v.filter(|v| !v.is_none())
        .map(|v| {
            let s: String = v.extract().map_err(|_| {
                PyTypeError::new_err(format!("{field} = {}: expected a str", shown(v)))
            })?;
            parse(&s).map_err(|e| value_error(format!("{field} = {s:?}: expected {e}")))
        })
        .transpose()
}

/// A sequence of exactly two real numbers.
fn pair(v: &Bound<'_, PyAny>, field: &str) -> PyResult<(f64, f64)> {
    let bad = || {
        PyTypeError::new_err(format!("{field} = {}: expected two numbers (lower, upper)", shown(v)))
    };
    if v.is_instance_of::<PyString>() {
        return Err(bad());
    }
    let items: Vec<Bound<'_, PyAny>> = v.try_iter().map_err(|_| bad())?.collect::<PyResult<_>>()?;
    match &items[..] {
        [a, b] => Ok((real(a, &format!("{field}[0]"))?, real(b, &format!("{field}[1]"))?)),
        _ => Err(PyValueError::new_err(format!(
            "{field} = {}: expected two numbers, got {}",
            shown(v),
            items.len()
        ))),
    }
}

/// The entries of a mapping keyword (`vehicle=`, `bounds=`), keys as `str`.
fn entries<'py>(
    v: Option<&Bound<'py, PyAny>>,
    field: &str,
) -> PyResult<Vec<(String, Bound<'py, PyAny>)>> {
    let Some(v) = v.filter(|v| !v.is_none()) else { return Ok(Vec::new()) };
    let m = v
        .downcast::<PyMapping>()
        .map_err(|_| PyTypeError::new_err(format!("{field} = {}: expected a dict", shown(v))))?;
    let mut out = Vec::new();
    for item in m.items()?.iter() {
        let (k, value): (Bound<'py, PyAny>, Bound<'py, PyAny>) = item.extract()?;
        let key: String = k.extract().map_err(|_| {
            PyTypeError::new_err(format!("{field}: the key {} is not a str", shown(&k)))
        })?;
        out.push((key, value));
    }
    Ok(out)
}

/// The keywords of a call that shape its request.
#[derive(Default)]
pub(crate) struct Keywords<'a, 'py> {
    pub road: Option<&'a Bound<'py, PyAny>>,
    pub road_class: Option<&'a Bound<'py, PyAny>>,
    pub gd0: Option<&'a Bound<'py, PyAny>>,
    pub speed: Option<&'a Bound<'py, PyAny>>,
    pub coherence: Option<&'a Bound<'py, PyAny>>,
    pub band: Option<&'a Bound<'py, PyAny>>,
    pub waviness: Option<&'a Bound<'py, PyAny>>,
    pub vehicle: Option<&'a Bound<'py, PyAny>>,
    pub bounds: Option<&'a Bound<'py, PyAny>>,
    pub pop: Option<&'a Bound<'py, PyAny>>,
    pub generations: Option<&'a Bound<'py, PyAny>>,
    pub seed: Option<&'a Bound<'py, PyAny>>,
    pub scheme: Option<&'a Bound<'py, PyAny>>,
    pub knee: Option<&'a Bound<'py, PyAny>>,
    pub algorithm: Option<&'a Bound<'py, PyAny>>,
    pub partitions: Option<&'a Bound<'py, PyAny>>,
}

impl Keywords<'_, '_> {
    /// The typed overrides of these keywords.
    pub(crate) fn overrides(&self) -> PyResult<Overrides> {
        let road = match (
            opt_name(self.road, "road", |s| Ok::<_, String>(s.to_string()))?,
            opt_name(self.road_class, "road_class", spec::class)?,
            opt_real(self.gd0, "gd0")?,
        ) {
            (Some(_), Some(_), _) | (Some(_), _, Some(_)) => {
                return Err(value_error("give road, or road_class / gd0, not both"))
            }
            (_, Some(_), Some(_)) => return Err(value_error("give road_class or gd0, not both")),
            (Some(r), None, None) => Some(RoadChoice::Spelling(r)),
            (None, Some(c), None) => {
                Some(RoadChoice::Spectrum(ride::spectral::RoadSpectrum::class(c)))
            }
            (None, None, Some(g)) => {
                let g =
                    spec::gd0(g).map_err(|e| value_error(format!("gd0 = {g}: expected {e}")))?;
                let base = ride::spectral::RoadSpectrum::class(ride::spectral::RoadClass::C);
                Some(RoadChoice::Spectrum(ride::spectral::RoadSpectrum { gd0: g, ..base }))
            }
            (None, None, None) => None,
        };
        let checked = |v: Option<f64>, field: &str, check: fn(f64) -> Result<f64, String>| {
            v.map(|x| check(x).map_err(|e| value_error(format!("{field} = {x}: expected {e}"))))
                .transpose()
        };
        let band = match self.band.filter(|v| !v.is_none()) {
            None => None,
            Some(v) => {
                let (lo, hi) = pair(v, "band")?;
                Some(
                    spec::band(lo, hi)
                        .map_err(|e| value_error(format!("band = ({lo}, {hi}): expected {e}")))?,
                )
            }
        };
        let vehicle = entries(self.vehicle, "vehicle")?
            .into_iter()
            .map(|(k, v)| {
                let x = real(&v, &format!("vehicle[{k:?}]"))?;
                Ok((k, x))
            })
            .collect::<PyResult<_>>()?;
        let bounds = entries(self.bounds, "bounds")?
            .into_iter()
            .map(|(k, v)| {
                let (lo, hi) = pair(&v, &format!("bounds[{k:?}]"))?;
                Ok((k, lo, hi))
            })
            .collect::<PyResult<_>>()?;
        use suspopt::config::{check_generations, check_partitions, check_population, check_seed};
        Ok(Overrides {
            road,
            speed: checked(opt_real(self.speed, "speed")?, "speed", spec::speed)?,
            spectrum: SpectrumFlags {
                coherence: opt_name(self.coherence, "coherence", spec::coherence)?,
                band,
                waviness: checked(
                    opt_real(self.waviness, "waviness")?,
                    "waviness",
                    spec::waviness,
                )?,
            },
            vehicle,
            bounds,
            study: StudyOverrides {
                seed: opt_whole(self.seed, "seed", check_seed)?,
                population: opt_whole(self.pop, "pop", check_population)?,
                generations: opt_whole(self.generations, "generations", check_generations)?,
                scheme: opt_name(self.scheme, "scheme", Named::from_name)?,
                knee: opt_name(self.knee, "knee", Named::from_name)?,
                algorithm: opt_name(self.algorithm, "algorithm", Named::from_name)?,
                partitions: opt_whole(self.partitions, "partitions", check_partitions)?,
            },
            objectives: None,
            constraints: None,
        })
    }
}

/// The configuration document given as text (`config=`), or the built-in default.
pub(crate) fn base_config(text: Option<&str>) -> PyResult<Config> {
    match text {
        Some(t) => Config::parse(t).map_err(|e| value_error(format!("config: {e}"))),
        None => Ok(Config::default()),
    }
}
