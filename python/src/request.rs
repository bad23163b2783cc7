//! Python values into the library's typed request: every keyword read by its type — a real
//! number (not a bool, not text, finite), a whole number, a name, a mapping of
//! `[vehicle]` keys, bounds as pairs — and checked by the same functions as the command
//! line, with messages that name the keyword. No TOML text is written from Python values;
//! a `config` given as text is a whole configuration document, read as a file is.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{
    PyBool, PyByteArray, PyBytes, PyComplex, PyFloat, PyFrozenSet, PyInt, PyMapping, PySet,
    PyString,
};
use suspopt::config::{Config, Named};
use suspopt::output::excerpt;
use suspopt::request::{Overrides, RoadChoice, StudyOverrides};
use suspopt::roads::{spec, SpectrumFlags};

use crate::value_error;

/// The `repr` of a value, shortened, for messages.
fn shown(v: &Bound<'_, PyAny>) -> String {
    let r = v.repr().map(|r| r.to_string()).unwrap_or_else(|_| "?".into());
    excerpt(&r)
}

/// `field["key"]`, the key escaped and shortened, for messages.
fn keyed(field: &str, key: &str) -> String {
    format!("{field}[\"{}\"]", excerpt(key))
}

/// What keeps `v` from being one real number although Python or numpy would convert it:
/// a bool (Python's or numpy's), text or bytes, a complex number, a masked value, an array
/// that is not 0-d or not of real numbers. `None` when nothing does.
fn not_a_real(v: &Bound<'_, PyAny>) -> PyResult<Option<&'static str>> {
    if v.is_exact_instance_of::<PyFloat>() || v.is_exact_instance_of::<PyInt>() {
        return Ok(None);
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(Some("not a bool"));
    }
    if v.is_instance_of::<PyString>()
        || v.is_instance_of::<PyBytes>()
        || v.is_instance_of::<PyByteArray>()
    {
        return Ok(Some("not text"));
    }
    if v.is_instance_of::<PyComplex>() {
        return Ok(Some("not a complex number"));
    }
    let masked = v.py().import("numpy")?.getattr("ma")?.getattr("MaskedArray")?;
    if v.is_instance(&masked)? {
        return Ok(Some("not a masked value"));
    }
    // numpy scalars and arrays: only a 0-d value of a float or integer dtype.
    let (Ok(dtype), Ok(ndim)) = (v.getattr("dtype"), v.getattr("ndim")) else { return Ok(None) };
    if ndim.extract::<usize>().ok() != Some(0) {
        return Ok(Some("not an array"));
    }
    let kind: String = dtype.getattr("kind").and_then(|k| k.extract()).unwrap_or_default();
    Ok(match kind.as_str() {
        "f" | "i" | "u" => None,
        "b" => Some("not a bool"),
        "c" => Some("not a complex number"),
        _ => Some("not this dtype"),
    })
}

/// `v` as a finite real number: a bool (numpy's too), text, a complex number, an array or a
/// non-number is a `TypeError`, NaN or ±inf a `ValueError`, each naming `field`.
pub(crate) fn real(v: &Bound<'_, PyAny>, field: &str) -> PyResult<f64> {
    let type_error = |why: &str| {
        let why = if why.is_empty() { String::new() } else { format!(", {why}") };
        PyTypeError::new_err(format!("{field} = {}: expected a real number{why}", shown(v)))
    };
    if let Some(why) = not_a_real(v)? {
        return Err(type_error(why));
    }
    let x: f64 = v.extract().map_err(|_| type_error(""))?;
    if !x.is_finite() {
        return Err(PyValueError::new_err(format!("{field} = {x}: expected a finite number")));
    }
    Ok(x)
}

/// An optional keyword as a real number (`None` is absent).
pub(crate) fn opt_real(v: Option<&Bound<'_, PyAny>>, field: &str) -> PyResult<Option<f64>> {
    v.filter(|v| !v.is_none()).map(|v| real(v, field)).transpose()
}

/// An optional whole number (an int or a numpy integer; not a bool, not a float, not an
/// array) checked by `check`. A whole number beyond `u64` (negative, or `2**200`) is out of
/// range, a `ValueError` with the range `check` gives.
fn opt_whole<T>(
    v: Option<&Bound<'_, PyAny>>,
    field: &str,
    check: impl Fn(u64) -> Result<T, String>,
) -> PyResult<Option<T>> {
    let Some(v) = v.filter(|v| !v.is_none()) else { return Ok(None) };
    let type_error =
        || PyTypeError::new_err(format!("{field} = {}: expected a whole number", shown(v)));
    if not_a_real(v)?.is_some() {
        return Err(type_error());
    }
    let n = v.call_method0("__index__").map_err(|_| type_error())?;
    let range = |shown_n: String| {
        let e = check(u64::MAX).err().unwrap_or_else(|| format!("0 to {}", u64::MAX));
        value_error(format!("{field} = {shown_n}: expected {e}"))
    };
    let n: u64 = n.extract().map_err(|_| range(shown(&n)))?;
    check(n).map(Some).map_err(|_| range(n.to_string()))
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
            parse(&s)
                .map_err(|e| value_error(format!("{field} = \"{}\": expected {e}", excerpt(&s))))
        })
        .transpose()
}

/// Whether `v` is text, bytes, a set or a mapping: iterable, but not a sequence of values.
fn not_a_sequence(v: &Bound<'_, PyAny>) -> bool {
    v.is_instance_of::<PyString>()
        || v.is_instance_of::<PyBytes>()
        || v.is_instance_of::<PyByteArray>()
        || v.is_instance_of::<PySet>()
        || v.is_instance_of::<PyFrozenSet>()
        || v.downcast::<PyMapping>().is_ok()
}

/// A sequence of exactly two real numbers.
fn pair(v: &Bound<'_, PyAny>, field: &str) -> PyResult<(f64, f64)> {
    let bad = || {
        PyTypeError::new_err(format!("{field} = {}: expected two numbers (lower, upper)", shown(v)))
    };
    if not_a_sequence(v) {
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

/// A bounds entry: two numbers `(lower, upper)`, or a dict with `lower`, `upper` or both
/// (the TOML form `{ lower = …, upper = … }`; a missing end keeps the configuration's).
fn bound(v: &Bound<'_, PyAny>, field: &str) -> PyResult<(Option<f64>, Option<f64>)> {
    if v.downcast::<PyMapping>().is_err() {
        let (lo, hi) = pair(v, field)?;
        return Ok((Some(lo), Some(hi)));
    }
    let (mut lower, mut upper) = (None, None);
    for (k, x) in entries(Some(v), field)? {
        match k.as_str() {
            "lower" => lower = Some(real(&x, &keyed(field, "lower"))?),
            "upper" => upper = Some(real(&x, &keyed(field, "upper"))?),
            _ => {
                return Err(value_error(format!(
                    "{field}: unknown key \"{}\" (expected lower, upper or both)",
                    excerpt(&k)
                )))
            }
        }
    }
    Ok((lower, upper))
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
    pub model: Option<&'a Bound<'py, PyAny>>,
    pub variables: Option<&'a Bound<'py, PyAny>>,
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
                let x = real(&v, &keyed("vehicle", &k))?;
                Ok((k, x))
            })
            .collect::<PyResult<_>>()?;
        let bounds = entries(self.bounds, "bounds")?
            .into_iter()
            .map(|(k, v)| {
                let (lower, upper) = bound(&v, &keyed("bounds", &k))?;
                Ok((k, lower, upper))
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
            model: opt_name(self.model, "model", |s| {
                ride::model::Family::from_name(s)
                    .map_err(|_| format!("one of {}", suspopt::config::family_names()))
            })?,
            vehicle,
            suspension: Vec::new(),
            variables: self
                .variables
                .filter(|v| !v.is_none())
                .map(|v| names(v, "variables"))
                .transpose()?,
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

/// A list of names (`variables=["k", "c"]`): a list or tuple of strings.
fn names(v: &Bound<'_, PyAny>, field: &str) -> PyResult<Vec<String>> {
    if v.is_instance_of::<pyo3::types::PyString>() {
        return Err(value_error(format!(
            "{field}: expected a list of parameter names, e.g. [\"k\", \"c\"], not one string"
        )));
    }
    let list: Vec<Bound<'_, PyAny>> = v
        .try_iter()
        .map_err(|_| value_error(format!("{field}: expected a list of parameter names")))?
        .collect::<PyResult<_>>()?;
    list.iter()
        .map(|x| {
            x.extract::<String>()
                .map_err(|_| value_error(format!("{field}: expected names (strings)")))
        })
        .collect()
}

/// The configuration document given as text (`config=`), or the built-in default.
pub(crate) fn base_config(text: Option<&str>) -> PyResult<Config> {
    match text {
        Some(t) => Config::parse(t).map_err(|e| value_error(format!("config: {e}"))),
        None => Ok(Config::default()),
    }
}
