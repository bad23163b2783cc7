//! `suspopt road`: a seeded synthetic pair of ISO 8608 tracks (SPEC §7) as a profile CSV
//! that `--road FILE` reads back. The phases come from one seeded stream in a fixed
//! order: the same arguments give the same bytes on any machine and thread count.

use std::fmt::Write as _;

use ride::spectral::synthesis::{synthesize, SynthesisOptions};
use ride::spectral::{RoadClass, RoadSpectrum};

use crate::cli::args::RoadCommandArgs;
use crate::cli::inputs::{load_config, out_file, spectrum_flags};
use crate::error::{Error, Result};
use crate::output::{exact, note, shown, write_atomic};

/// Runs the command.
pub fn run(a: &RoadCommandArgs) -> Result<()> {
    let config = load_config(&a.config)?;
    out_file(&a.out)?;
    let base = match (&a.class, a.gd0) {
        (Some(c), _) => RoadSpectrum::class(*c),
        (None, Some(g)) => RoadSpectrum { gd0: g, ..RoadSpectrum::class(RoadClass::C) },
        (None, None) => RoadSpectrum::class(RoadClass::C),
    };
    let spectrum = spectrum_flags(&a.spectrum).apply(base);
    let nyquist = 0.5 / spectrum.band.1;
    if a.spacing > nyquist {
        return Err(Error::input(format!(
            "--spacing {}: expected at most 1/(2 n_max) = {} m for the band's n_max = {} cycles/m",
            shown(a.spacing),
            shown(nyquist),
            shown(spectrum.band.1)
        )));
    }
    if a.length < a.spacing {
        return Err(Error::input(format!(
            "--length {}: expected at least the spacing, {} m (a profile has two points or more)",
            shown(a.length),
            shown(a.spacing)
        )));
    }
    let opts = SynthesisOptions {
        length: a.length,
        spacing: a.spacing,
        seed: a.seed,
        per_decade: a.per_decade,
    };
    // A model of one track is driven on the right track of the two the road writes.
    let track = config.model.track_width().unwrap_or(ride::Vehicle::default().track_width);
    let points = synthesize(&spectrum, track, &opts).map_err(|e| match e {
        ride::RideError::WorkBudget { what, limit, cause } => Error::input(format!(
            "--length {} with --spacing {} and --per-decade {}: {cause} would be more than {limit} {what}",
            shown(a.length),
            shown(a.spacing),
            a.per_decade
        )),
        e => Error::input(e.to_string()),
    })?;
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
        shown(track),
    );
    out.push_str("distance,left,right\n");
    for (s, l, r) in &points {
        let _ = writeln!(out, "{},{},{}", exact(*s), exact(*l), exact(*r));
    }
    write_atomic(&a.out, out.as_bytes())?;
    note(&format!(
        "wrote {} ({} points of two tracks, {})",
        a.out.display(),
        points.len(),
        spectrum.describe()
    ))
}
