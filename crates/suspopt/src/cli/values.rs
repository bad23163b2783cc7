//! Value parsers of the flags: each reads its text and checks it with the same function the
//! configuration and the Python package use, so that clap's message names the flag, the
//! value and what was expected (`invalid value '200' for '--speed <m/s>': expected 0.1 to
//! 100 m/s`). Value flags accept a leading hyphen, so `--speed -1` reaches the check.

use ride::spectral::{Coherence, RoadClass};
use ride::LIMITS;

use crate::config::{check_generations, check_partitions, check_population, check_seed, Named};
use crate::roads::spec;

/// A finite number.
fn number(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err("a finite number".into()),
        Err(_) => Err("a number".into()),
    }
}

/// A whole number checked by `check` (a negative one is refused with the range `check`
/// states).
fn whole<T>(text: &str, check: impl Fn(u64) -> Result<T, String>) -> Result<T, String> {
    match text.trim().parse::<i128>() {
        Ok(n) if n >= 0 => check(u64::try_from(n).unwrap_or(u64::MAX)),
        Ok(_) => check(u64::MAX),
        Err(_) => match check(u64::MAX) {
            Err(range) => Err(format!("a whole number, {range}")),
            Ok(_) => Err("a whole number".into()),
        },
    }
}

fn expecting<T>(r: Result<T, String>) -> Result<T, String> {
    r.map_err(|e| format!("expected {e}"))
}

/// `--speed`, m/s.
pub fn speed(text: &str) -> Result<f64, String> {
    expecting(number(text).and_then(spec::speed))
}

/// `--band NMIN,NMAX`, cycles/m.
pub fn band(text: &str) -> Result<(f64, f64), String> {
    expecting(spec::band_text(text))
}

/// `--coherence`.
pub fn coherence(text: &str) -> Result<Coherence, String> {
    expecting(spec::coherence(text))
}

/// `--waviness`.
pub fn waviness(text: &str) -> Result<f64, String> {
    expecting(number(text).and_then(spec::waviness))
}

/// `--class`.
pub fn class(text: &str) -> Result<RoadClass, String> {
    expecting(spec::class(text))
}

/// `--gd0`, m³.
pub fn gd0(text: &str) -> Result<f64, String> {
    expecting(number(text).and_then(spec::gd0))
}

/// A suspension stiffness flag (`--k-front`, …), N/m.
pub fn stiffness(text: &str) -> Result<f64, String> {
    expecting(number(text).and_then(|v| in_limits(v, LIMITS.stiffness)))
}

/// A suspension damping flag (`--c-front`, …), N·s/m.
pub fn damping(text: &str) -> Result<f64, String> {
    expecting(number(text).and_then(|v| in_limits(v, LIMITS.damping)))
}

fn in_limits(v: f64, (lo, hi, unit): (f64, f64, &str)) -> Result<f64, String> {
    (lo..=hi)
        .contains(&v)
        .then_some(v)
        .ok_or_else(|| format!("{} to {} {unit}", ride::error::shown(lo), ride::error::shown(hi)))
}

/// `--pop`.
pub fn population(text: &str) -> Result<usize, String> {
    expecting(whole(text, check_population))
}

/// `--generations`.
pub fn generations(text: &str) -> Result<usize, String> {
    expecting(whole(text, check_generations))
}

/// `--seed`.
pub fn seed(text: &str) -> Result<u64, String> {
    expecting(whole(text, check_seed))
}

/// `--partitions`.
pub fn partitions(text: &str) -> Result<usize, String> {
    expecting(whole(text, check_partitions))
}

/// `--threads`, 1 to [`MAX_THREADS`].
pub fn threads(text: &str) -> Result<usize, String> {
    expecting(whole(text, |n| {
        usize::try_from(n)
            .ok()
            .filter(|n| (1..=MAX_THREADS).contains(n))
            .ok_or_else(|| format!("1 to {MAX_THREADS} threads (leave it out to use every core)"))
    }))
}

/// The most worker threads a run accepts.
pub const MAX_THREADS: usize = 256;

/// A positive number of seconds (`--sample`, `--duration`).
pub fn seconds(text: &str) -> Result<f64, String> {
    expecting(
        number(text).and_then(|v| {
            (v > 0.0).then_some(v).ok_or_else(|| "a number of seconds > 0".to_string())
        }),
    )
}

/// A frequency in Hz (`--fmin`, `--fmax`), 10⁻⁴ to [`MAX_FREQUENCY`].
pub fn frequency(text: &str) -> Result<f64, String> {
    expecting(number(text).and_then(|v| {
        (1e-4..=MAX_FREQUENCY).contains(&v).then_some(v).ok_or_else(|| {
            format!("1e-4 to {MAX_FREQUENCY} Hz (a vehicle's responses lie far below)")
        })
    }))
}

/// The highest frequency `frf` evaluates, Hz.
pub const MAX_FREQUENCY: f64 = 1e5;

/// `--points` of `frf`: 2 to 100 000.
pub fn points(text: &str) -> Result<usize, String> {
    expecting(whole(text, |n| {
        usize::try_from(n)
            .ok()
            .filter(|n| (2..=100_000).contains(n))
            .ok_or_else(|| "2 to 100000 frequencies".to_string())
    }))
}

/// `--length` of `road`, m.
pub fn length(text: &str) -> Result<f64, String> {
    use ride::spectral::synthesis::LENGTH_RANGE as R;
    expecting(number(text).and_then(|v| {
        (R.0..=R.1)
            .contains(&v)
            .then_some(v)
            .ok_or_else(|| format!("{} to {} m", ride::error::shown(R.0), ride::error::shown(R.1)))
    }))
}

/// `--spacing` of `road`, m (its upper limit, 1/(2 n_max), is checked with the band).
pub fn spacing(text: &str) -> Result<f64, String> {
    use ride::spectral::synthesis::MIN_SPACING;
    expecting(number(text).and_then(|v| {
        (v >= MIN_SPACING)
            .then_some(v)
            .ok_or_else(|| format!("at least {} m", ride::error::shown(MIN_SPACING)))
    }))
}

/// `--per-decade` of `road`.
pub fn per_decade(text: &str) -> Result<usize, String> {
    use ride::spectral::synthesis::PER_DECADE_RANGE as R;
    expecting(whole(text, |n| {
        usize::try_from(n)
            .ok()
            .filter(|n| (R.0..=R.1).contains(n))
            .ok_or_else(|| format!("{} to {} sinusoids per decade", R.0, R.1))
    }))
}

/// A named choice (`--scheme`, `--knee`, `--algorithm`).
pub fn choice<T: Named>(text: &str) -> Result<T, String> {
    expecting(T::from_name(text))
}
