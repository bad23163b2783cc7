//! `suspopt road`: a seeded synthetic pair of ISO 8608 tracks (SPEC §7) as a profile CSV
//! that `--road FILE` reads back. The phases come from one seeded stream in a fixed
//! order: the same arguments give the same bytes on any machine and thread count.

use std::fmt::Write as _;

use ride::spectral::synthesis::{synthesize, SynthesisOptions};
use ride::spectral::{RoadClass, RoadSpectrum};

use crate::cli::args::RoadCommandArgs;
use crate::cli::inputs::{load_config, spectrum_flags};
use crate::config::MAX_SEED;
use crate::error::{Error, Result};
use crate::output::{exact, shown, write_atomic};

/// Runs the command.
pub fn run(a: &RoadCommandArgs) -> Result<()> {
    let config = load_config(&a.config)?;
    let base = match (&a.class, a.gd0) {
        (Some(c), _) => {
            let class = (c.trim().chars().count() == 1)
                .then(|| c.trim().chars().next().and_then(RoadClass::from_letter))
                .flatten()
                .ok_or_else(|| Error::input(format!("--class {c:?}: expected a letter A to H")))?;
            RoadSpectrum::class(class)
        }
        (None, Some(g)) => {
            if !(g.is_finite() && g > 0.0) {
                return Err(Error::input(format!(
                    "--gd0 {}: expected a positive G_d(n0) in m³, e.g. 256e-6",
                    shown(g)
                )));
            }
            RoadSpectrum { gd0: g, ..RoadSpectrum::class(RoadClass::C) }
        }
        (None, None) => RoadSpectrum::class(RoadClass::C),
    };
    let flags = spectrum_flags(&a.spectrum)?;
    let spectrum = flags.apply(base);
    if a.seed > MAX_SEED {
        return Err(Error::input(format!("--seed {}: expected 0 to {MAX_SEED}", a.seed)));
    }
    let opts = SynthesisOptions {
        length: a.length,
        spacing: a.spacing,
        seed: a.seed,
        per_decade: a.per_decade,
    };
    // The synthesis names its own parameters; here they are flags.
    let flag = |e: ride::RideError| match e {
        ride::RideError::InvalidParameter { name, value, expected }
            if ["length", "spacing", "per_decade"].contains(&name.as_str()) =>
        {
            let name = format!("--{}", name.replace('_', "-"));
            Error::input(ride::RideError::InvalidParameter { name, value, expected }.to_string())
        }
        e => Error::input(e.to_string()),
    };
    let points = synthesize(&spectrum, config.vehicle.track_width, &opts).map_err(flag)?;
    let mut out = String::with_capacity(points.len() * 64);
    let _ = writeln!(
        out,
        "# suspopt {} road: {}; length {} m, spacing {} m, seed {}, {} sinusoids per decade, track width {} m",
        env!("CARGO_PKG_VERSION"),
        spectrum.describe(),
        shown(a.length),
        shown(a.spacing),
        a.seed,
        a.per_decade,
        shown(config.vehicle.track_width),
    );
    out.push_str("distance,left,right\n");
    for (s, l, r) in &points {
        let _ = writeln!(out, "{},{},{}", exact(*s), exact(*l), exact(*r));
    }
    write_atomic(&a.out, out.as_bytes())?;
    eprintln!(
        "wrote {} ({} points of two tracks, {})",
        a.out.display(),
        points.len(),
        spectrum.describe()
    );
    Ok(())
}
