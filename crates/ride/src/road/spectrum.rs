//! Random road spectra (ISO 8608, SPEC §7): one track's displacement PSD
//! `G_d(n) = G_d(n0)·(n/n0)^(−w)` over the band `[n_min, n_max]`, and the coherence of the
//! two tracks.
//!
//! ```
//! use ride::spectral::{RandomRoad, RoadClass};
//! let c = RandomRoad::class(RoadClass::C, 20.0);
//! assert_eq!(c.spectrum.gd0, 256e-6);
//! // At n0 = 0.1 cycles/m the PSD is G_d(n0); at speed v, G_t(f) = G_d(f/v)/v.
//! assert!((c.spectrum.gd(0.1) - 256e-6).abs() < 1e-18);
//! assert!((c.temporal_psd(2.0) - 256e-6 / 20.0).abs() < 1e-18);
//! ```

use serde::{Deserialize, Serialize};

use crate::error::{in_range, shown, RideError};

/// The reference spatial frequency n0, cycles/m.
pub const N0: f64 = 0.1;

/// The ISO 8608 road classes by G_d(n0).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum RoadClass {
    /// 16·10⁻⁶ m³.
    A,
    /// 64·10⁻⁶ m³.
    B,
    /// 256·10⁻⁶ m³.
    C,
    /// 1024·10⁻⁶ m³.
    D,
    /// 4096·10⁻⁶ m³.
    E,
    /// 16 384·10⁻⁶ m³.
    F,
    /// 65 536·10⁻⁶ m³.
    G,
    /// 262 144·10⁻⁶ m³.
    H,
}

impl RoadClass {
    /// Every class, A to H.
    pub const ALL: [RoadClass; 8] = {
        use RoadClass::*;
        [A, B, C, D, E, F, G, H]
    };

    /// G_d(n0) of the class, m³ (16·4^k · 10⁻⁶).
    pub fn gd0(self) -> f64 {
        16e-6 * 4f64.powi(self as i32)
    }

    /// The class letter.
    pub fn letter(self) -> char {
        (b'A' + self as u8) as char
    }

    /// The class of a letter (either case).
    pub fn from_letter(c: char) -> Option<Self> {
        let k = (c.to_ascii_uppercase() as u8).checked_sub(b'A')?;
        Self::ALL.get(k as usize).copied()
    }

    /// The class whose G_d(n0) this is, if any.
    pub fn of_gd0(gd0: f64) -> Option<Self> {
        Self::ALL.into_iter().find(|c| (c.gd0() - gd0).abs() <= 1e-12 * gd0)
    }
}

/// How the left and right tracks are related.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Coherence {
    /// The isotropic surface (w = 2): γ = x·K₁(x), x = 2π·n·d.
    Isotropic,
    /// Uncorrelated tracks, γ = 0.
    Independent,
    /// The same track under both sides, γ = 1.
    Identical,
}

impl Coherence {
    /// The coherence γ(n) of the two tracks at spatial frequency `n` (cycles/m) and track
    /// width `d` (m).
    #[inline(always)]
    pub fn at(self, n: f64, d: f64) -> f64 {
        self.at_argument(2.0 * std::f64::consts::PI * n * d)
    }

    /// The coherence at `x = 2π·n·d`.
    #[inline(always)]
    pub fn at_argument(self, x: f64) -> f64 {
        match self {
            Coherence::Independent => 0.0,
            Coherence::Identical => 1.0,
            Coherence::Isotropic => {
                if x < 1e-300 {
                    1.0
                } else if x > 700.0 {
                    0.0
                } else {
                    x * puruspe::bessel::Kn(1, x)
                }
            }
        }
    }

    /// Its name in files and flags.
    pub fn name(self) -> &'static str {
        match self {
            Coherence::Isotropic => "isotropic",
            Coherence::Independent => "independent",
            Coherence::Identical => "identical",
        }
    }

    /// The coherence of a name.
    pub fn from_name(s: &str) -> Option<Self> {
        match s {
            "isotropic" => Some(Coherence::Isotropic),
            "independent" => Some(Coherence::Independent),
            "identical" => Some(Coherence::Identical),
            _ => None,
        }
    }
}

/// One track's displacement spectrum and the tracks' coherence.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoadSpectrum {
    /// G_d(n0), m³.
    pub gd0: f64,
    /// Waviness w.
    pub waviness: f64,
    /// Band [n_min, n_max], cycles/m.
    pub band: (f64, f64),
    /// Coherence of the two tracks.
    pub coherence: Coherence,
}

impl RoadSpectrum {
    /// The spectrum of a class with SPEC §7's defaults: w = 2, band 0.01–10 cycles/m,
    /// isotropic.
    pub fn class(c: RoadClass) -> Self {
        Self { gd0: c.gd0(), waviness: 2.0, band: (0.01, 10.0), coherence: Coherence::Isotropic }
    }

    /// `G_d(n)`, m³ (zero outside the band).
    #[inline(always)]
    pub fn gd(&self, n: f64) -> f64 {
        if n < self.band.0 || n > self.band.1 {
            0.0
        } else {
            let x = n / N0;
            // w = 2, the standard's, without a power function.
            if self.waviness == 2.0 {
                self.gd0 / (x * x)
            } else {
                self.gd0 * x.powf(-self.waviness)
            }
        }
    }

    /// The variance of one track's height over the band, m² (closed form).
    pub fn height_variance(&self) -> f64 {
        let (a, b) = self.band;
        let w = self.waviness;
        let c = self.gd0 * N0.powf(w);
        if (w - 1.0).abs() < 1e-12 {
            c * (b / a).ln()
        } else {
            c * (b.powf(1.0 - w) - a.powf(1.0 - w)) / (1.0 - w)
        }
    }

    /// Checks the spectrum: G_d(n0) > 0, w > 0, 0 < n_min < n_max, all finite and within
    /// plausible ranges.
    pub fn validate(&self) -> Result<(), RideError> {
        in_range("road.gd0", self.gd0, 1e-12, 1.0, "m³")?;
        in_range("road.waviness", self.waviness, 0.1, 5.0, "")?;
        let (lo, hi) = self.band;
        in_range("road.band n_min", lo, 1e-4, 100.0, "cycles/m")?;
        in_range("road.band n_max", hi, 1e-4, 100.0, "cycles/m")?;
        if lo >= hi {
            return Err(RideError::InvalidParameter {
                name: "road.band".into(),
                value: lo,
                expected: format!("n_min below n_max, got [{}, {}] cycles/m", shown(lo), shown(hi)),
            });
        }
        Ok(())
    }

    /// A one-line description: the class (if it is one), G_d(n0), w, band, coherence.
    pub fn describe(&self) -> String {
        let class = RoadClass::of_gd0(self.gd0)
            .map(|c| format!("class {} ", c.letter()))
            .unwrap_or_default();
        format!(
            "ISO 8608 {class}(G_d(n0) = {:e} m³), w = {}, n = {}–{} cycles/m, {}",
            self.gd0,
            self.waviness,
            self.band.0,
            self.band.1,
            self.coherence.name()
        )
    }
}

/// A random road driven at a constant speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomRoad {
    /// Forward speed v, m/s.
    pub speed: f64,
    /// The road's spectrum.
    pub spectrum: RoadSpectrum,
}

impl RandomRoad {
    /// A class's road with SPEC §7's defaults at `speed`.
    pub fn class(c: RoadClass, speed: f64) -> Self {
        Self { speed, spectrum: RoadSpectrum::class(c) }
    }

    /// The one-sided temporal PSD `G_t(f) = G_d(f/v)/v`, m²/Hz.
    #[inline(always)]
    pub fn temporal_psd(&self, f: f64) -> f64 {
        self.spectrum.gd(f / self.speed) / self.speed
    }

    /// The temporal band `[v·n_min, v·n_max]`, Hz.
    pub fn frequency_band(&self) -> (f64, f64) {
        (self.speed * self.spectrum.band.0, self.speed * self.spectrum.band.1)
    }

    /// Checks the speed and the spectrum.
    pub fn validate(&self) -> Result<(), RideError> {
        in_range("road.speed", self.speed, 0.1, 100.0, "m/s")?;
        self.spectrum.validate()
    }

    /// The spectrum's description with the speed.
    pub fn describe(&self) -> String {
        format!("{}, v = {} m/s", self.spectrum.describe(), self.speed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_are_four_times_apart() {
        assert_eq!(RoadClass::A.gd0(), 16e-6);
        assert_eq!(RoadClass::H.gd0(), 262_144e-6);
        for w in RoadClass::ALL.windows(2) {
            assert!((w[1].gd0() / w[0].gd0() - 4.0).abs() < 1e-12);
        }
        assert_eq!(RoadClass::from_letter('c'), Some(RoadClass::C));
        assert_eq!(RoadClass::from_letter('I'), None);
        assert_eq!(RoadClass::of_gd0(1024e-6), Some(RoadClass::D));
    }

    #[test]
    fn isotropic_coherence_is_one_at_long_wavelengths_and_vanishes_at_short() {
        let d = 1.45;
        assert!((Coherence::Isotropic.at(1e-6, d) - 1.0).abs() < 1e-9);
        // x K1(x) at x = 1: 0.6019072301972346 (scipy.special.k1(1.0)).
        let n = 1.0 / (2.0 * std::f64::consts::PI * d);
        assert!((Coherence::Isotropic.at(n, d) - 0.601_907_230_197_234_6).abs() < 1e-13);
        assert!(Coherence::Isotropic.at(10.0, d) < 1e-30);
    }

    #[test]
    fn height_variance_is_the_integral_of_the_psd() {
        let s = RoadSpectrum::class(RoadClass::C);
        // Midpoint rule in ln n, 200 000 cells.
        let (a, b) = s.band;
        let k = 200_000;
        let h = (b / a).ln() / k as f64;
        let num: f64 = (0..k)
            .map(|i| {
                let n = a * ((i as f64 + 0.5) * h).exp();
                s.gd(n) * n * h
            })
            .sum();
        assert!((num / s.height_variance() - 1.0).abs() < 1e-8);
    }
}
