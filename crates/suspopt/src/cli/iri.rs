//! `suspopt iri`: the International Roughness Index of each track of a profile file (ASTM
//! E1926's simulation of its golden car at 80 km/h), or its expectation on a random road,
//! as CSV `track,IRI` (m/km), a table or JSON.

use std::fmt::Write as _;

use crate::cli::args::{Format, IriArgs};
use crate::cli::emit;
use crate::error::{Error, Result};
use crate::output::{exact, text_table};
use crate::roads::{from_flag, iri, SpectrumFlags};

/// Runs the command.
pub fn run(a: &IriArgs) -> Result<()> {
    let flags = SpectrumFlags { coherence: None, band: a.band, waviness: a.waviness };
    // The speed of a road does not enter the IRI (80 km/h by definition).
    let road = from_flag(&a.road, 20.0, &flags)?;
    let tracks = iri(&road, &format!("--road {}", a.road))?;
    let text = match a.format {
        Format::Csv => {
            let mut out = String::from("track,IRI\n");
            for t in &tracks {
                let _ = writeln!(out, "{},{}", t.track.name(), exact(t.iri));
            }
            out
        }
        Format::Table => {
            let header = vec!["track".to_string(), "IRI [m/km]".to_string()];
            let rows: Vec<Vec<String>> = tracks
                .iter()
                .map(|t| vec![t.track.name().to_string(), format!("{:.4}", t.iri)])
                .collect();
            format!("IRI (ASTM E1926, 80 km/h) of {}\n{}", a.road, text_table(&header, &rows))
        }
        Format::Json => {
            let map: serde_json::Map<String, serde_json::Value> = tracks
                .iter()
                .map(|t| (t.track.name().to_string(), serde_json::json!(t.iri)))
                .collect();
            let doc = serde_json::json!({ "road": a.road, "iri_m_per_km": map });
            serde_json::to_string_pretty(&doc).map_err(|e| Error::Failed(e.to_string()))? + "\n"
        }
    };
    emit(&text)
}
