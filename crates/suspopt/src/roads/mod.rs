//! Roads as the user names them: the `--road` spellings ([`from_flag`]: `step`,
//! `bumps-low`, `bumps-high`, `iso8608:C`, `iso8608:256e-6`, a profile file of one or two
//! tracks) and the `[road]` section of a configuration ([`config`]), resolved into
//! [`ride::AnyRoad`]; and a one-line description of any road.

pub mod config;
pub mod spec;

use std::path::Path;

use ride::spectral::{Coherence, RandomRoad, RoadSpectrum};
use ride::{AnyRoad, Road, RoadProfile};

pub use config::RoadConfig;

use crate::error::{Error, Result};

/// The `--road` spellings, for messages.
pub const NAMED_ROADS: &str =
    "step, bumps-low, bumps-high, iso8608:CLASS (A–H) or iso8608:G_d(n0) (m³, e.g. 256e-6)";

/// Overrides of a random road's spectrum given as flags (`--coherence`, `--band`,
/// `--waviness`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SpectrumFlags {
    /// Coherence of the two tracks.
    pub coherence: Option<Coherence>,
    /// Band [n_min, n_max], cycles/m.
    pub band: Option<(f64, f64)>,
    /// Waviness w.
    pub waviness: Option<f64>,
}

impl SpectrumFlags {
    /// Whether any is given.
    pub fn any(&self) -> bool {
        self.coherence.is_some() || self.band.is_some() || self.waviness.is_some()
    }

    /// The error for these flags given with a road that is not random, `road` saying which
    /// (`--road step`): it names the flags given (`--band, --waviness apply to …`).
    pub fn not_random(&self, road: &str) -> Error {
        let names = [
            (self.coherence.is_some(), "--coherence"),
            (self.band.is_some(), "--band"),
            (self.waviness.is_some(), "--waviness"),
        ];
        let given: Vec<&str> = names.iter().filter(|n| n.0).map(|n| n.1).collect();
        let verb = if given.len() > 1 { "apply" } else { "applies" };
        Error::input(format!(
            "{} {verb} to random roads (--road iso8608:…), not to {road}",
            given.join(", ")
        ))
    }

    /// The spectrum with the flags applied.
    pub fn apply(&self, mut s: RoadSpectrum) -> RoadSpectrum {
        if let Some(c) = self.coherence {
            s.coherence = c;
        }
        if let Some(b) = self.band {
            s.band = b;
        }
        if let Some(w) = self.waviness {
            s.waviness = w;
        }
        s
    }
}

/// The spectrum of `iso8608:X`: a class letter or a numeric G_d(n0) in m³.
pub fn spectrum_of(spec: &str) -> Result<RoadSpectrum> {
    spec::iso8608(spec)
        .map_err(|e| Error::input(format!("--road iso8608:{}: expected {e}", spec.trim())))
}

/// A road given on the command line at `speed`: a name of the paper's roads, a random
/// road `iso8608:…` (with the spectrum flags applied), or a profile CSV file.
pub fn from_flag(spec: &str, speed: f64, flags: &SpectrumFlags) -> Result<AnyRoad> {
    if let Some(rest) = spec.strip_prefix("iso8608:") {
        let road = RandomRoad { speed, spectrum: flags.apply(spectrum_of(rest)?) };
        road.validate()?;
        return Ok(AnyRoad::Random(road));
    }
    if flags.any() {
        return Err(flags.not_random(&format!("--road {}", crate::output::excerpt(spec))));
    }
    let mut road = match spec {
        "step" => Road::paper_step(),
        "bumps-low" => Road::paper_bumps_low(),
        "bumps-high" => Road::paper_bumps_high(),
        file => {
            let p = Path::new(file);
            if !p.is_file() {
                return Err(Error::input(format!(
                    "--road {file:?}: expected {NAMED_ROADS}, or an existing CSV file"
                )));
            }
            Road::from_csv(p, speed)?
        }
    };
    road.speed = speed;
    Ok(AnyRoad::Time(road))
}

/// The International Roughness Index of each track of a road (ASTM E1926, m/km): of a
/// sampled profile, or the expectation on a random road; a step or bumps is refused,
/// naming the road as `given`.
pub fn iri(road: &AnyRoad, given: &str) -> Result<Vec<ride::iri::TrackIri>> {
    if let AnyRoad::Time(r) = road {
        if !matches!(r.profile, RoadProfile::Profile { .. } | RoadProfile::TwoTrack { .. }) {
            return Err(Error::input(format!(
                "{given}: the IRI is of a sampled profile (a CSV file of distance,height or distance,left,right) or of a random road's spectrum (iso8608:…), not of {}",
                describe(road)
            )));
        }
    }
    ride::iri::road_iri(road).map_err(|e| Error::input(format!("{given}: {e}")))
}

/// Whether a string is a road spelling rather than a scenario name (it has the form of
/// `iso8608:…`, names a paper road, or is a file that exists).
pub fn is_road_spelling(s: &str) -> bool {
    s.starts_with("iso8608:")
        || matches!(s, "step" | "bumps-low" | "bumps-high")
        || Path::new(s).is_file()
}

/// A one-line description of a road, e.g. `step h = 0.05 m, ideal, v = 20 m/s`.
pub fn describe(r: &AnyRoad) -> String {
    match r {
        AnyRoad::Time(r) => describe_time(r),
        AnyRoad::Random(r) => r.describe(),
    }
}

/// A one-line description of a road of a given shape.
pub fn describe_time(r: &Road) -> String {
    match &r.profile {
        RoadProfile::Step { height, ramp_length } if *ramp_length == 0.0 => {
            format!("step h = {height} m, ideal, v = {} m/s", r.speed)
        }
        RoadProfile::Step { height, ramp_length } => {
            format!("step h = {height} m, ramp {ramp_length} m, v = {} m/s", r.speed)
        }
        RoadProfile::Bumps { height, wavelength, count } => {
            format!("{count} bumps h = {height} m, λ = {wavelength} m, v = {} m/s", r.speed)
        }
        RoadProfile::Profile { points } => {
            format!("profile of {} points, v = {} m/s", points.len(), r.speed)
        }
        RoadProfile::TwoTrack { points } => {
            format!("two-track profile of {} points, v = {} m/s", points.len(), r.speed)
        }
    }
}

/// Whether `r` is the paper's step road (SPEC §2: h = 5 cm, ideal, 20 m/s): the road of
/// its Table 4 and Figs. 3–14.
pub fn is_paper_step(r: &AnyRoad) -> bool {
    *r == AnyRoad::Time(Road::paper_step())
}
