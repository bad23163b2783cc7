//! The one place where a road's words and numbers are read: ISO 8608 classes, `G_d(n0)`,
//! bands, coherences, waviness and speed, whether they come from a flag, a configuration
//! key or a Python keyword. Each check returns what was expected as text; the caller names
//! the field in the user's own spelling (`--band`, `road.band`, `band=`).
//!
//! The ranges themselves are the model's (`ride`'s validation of a spectrum and a road): a
//! value is checked by validating a road that differs from a valid one in that value alone,
//! so there is one table of limits.

use ride::spectral::{Coherence, RandomRoad, RoadClass, RoadSpectrum};
use ride::RideError;

/// What was expected of a rejected value, from the model's own error.
fn expected(e: RideError) -> String {
    match e {
        RideError::InvalidParameter { expected, .. } => expected,
        other => other.to_string(),
    }
}

/// A valid random road to vary one value of.
fn reference() -> RandomRoad {
    RandomRoad::class(RoadClass::C, 20.0)
}

/// An ISO 8608 class letter, `A` to `H` (either case).
pub fn class(text: &str) -> Result<RoadClass, String> {
    let t = text.trim();
    (t.chars().count() == 1)
        .then(|| t.chars().next().and_then(RoadClass::from_letter))
        .flatten()
        .ok_or_else(|| "a class letter A, B, C, D, E, F, G or H".to_string())
}

/// `G_d(n0)` in m³.
pub fn gd0(v: f64) -> Result<f64, String> {
    let mut r = reference();
    r.spectrum.gd0 = v;
    r.validate().map(|()| v).map_err(expected)
}

/// The waviness w.
pub fn waviness(v: f64) -> Result<f64, String> {
    let mut r = reference();
    r.spectrum.waviness = v;
    r.validate().map(|()| v).map_err(expected)
}

/// A band `[n_min, n_max]` in cycles/m.
pub fn band(lo: f64, hi: f64) -> Result<(f64, f64), String> {
    let mut r = reference();
    r.spectrum.band = (lo, hi);
    match r.validate() {
        Ok(()) => Ok((lo, hi)),
        Err(RideError::InvalidParameter { name, expected, .. }) if name.ends_with("n_max") => {
            Err(format!("n_max {expected}"))
        }
        Err(RideError::InvalidParameter { name, expected, .. }) if name.ends_with("n_min") => {
            Err(format!("n_min {expected}"))
        }
        Err(e) => Err(expected(e)),
    }
}

/// A band written `NMIN,NMAX` (cycles/m).
pub fn band_text(text: &str) -> Result<(f64, f64), String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    match parts[..] {
        [a, b] => match (a.parse::<f64>(), b.parse::<f64>()) {
            (Ok(lo), Ok(hi)) => band(lo, hi),
            _ => Err("NMIN,NMAX: two numbers of cycles/m, e.g. 0.01,10".into()),
        },
        _ => Err("NMIN,NMAX: two numbers of cycles/m, e.g. 0.01,10".into()),
    }
}

/// A coherence of the two tracks by name.
pub fn coherence(text: &str) -> Result<Coherence, String> {
    Coherence::from_name(text.trim())
        .ok_or_else(|| "isotropic, independent or identical".to_string())
}

/// A speed in m/s.
pub fn speed(v: f64) -> Result<f64, String> {
    RandomRoad { speed: v, ..reference() }.validate().map(|()| v).map_err(expected)
}

/// The spectrum of `iso8608:X`: a class letter or a number `G_d(n0)` in m³.
pub fn iso8608(text: &str) -> Result<RoadSpectrum, String> {
    if let Ok(c) = class(text) {
        return Ok(RoadSpectrum::class(c));
    }
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| "a class A–H or a number G_d(n0) in m³ such as 256e-6".to_string())?;
    let v = gd0(v).map_err(|e| format!("G_d(n0) {e}"))?;
    Ok(RoadSpectrum { gd0: v, ..RoadSpectrum::class(RoadClass::C) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_and_numbers_are_read_or_refused_with_what_is_expected() {
        assert_eq!(class(" c "), Ok(RoadClass::C));
        assert!(class("I").unwrap_err().contains("A, B"));
        assert_eq!(band_text("0.01, 10"), Ok((0.01, 10.0)));
        assert!(band_text("10,0.01").unwrap_err().contains("n_min below n_max"));
        assert!(band_text("0.01").unwrap_err().contains("NMIN,NMAX"));
        assert!(band_text("-1,10").unwrap_err().starts_with("n_min"));
        assert!(band(0.01, 1e9).unwrap_err().starts_with("n_max"));
        assert_eq!(coherence("identical"), Ok(Coherence::Identical));
        assert!(speed(200.0).unwrap_err().contains("m/s"));
        assert!(speed(f64::NEG_INFINITY).is_err());
        assert_eq!(iso8608("256e-6").unwrap().gd0, 256e-6);
        assert!(iso8608("-1").unwrap_err().contains("G_d(n0)"));
        assert!(waviness(0.0).is_err() && gd0(f64::NAN).is_err());
    }
}
