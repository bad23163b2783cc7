//! Profile roads from CSV files: one track (`distance,height`, under every wheel) or two
//! (`distance,left,right`), columns read by name.

use std::path::Path;

use crate::error::{csv_message, excerpt, RideError};
use crate::road::{Road, RoadProfile};

/// Largest profile file read, bytes (about 4 million points of two tracks at full
/// precision; the limit of every CSV file suspopt reads).
pub const MAX_PROFILE_BYTES: u64 = 256 << 20;

impl Road {
    /// A profile road read from a CSV file whose header names its columns: `distance` and
    /// `height` (m) for one track under all four wheels, or `distance`, `left` and `right`
    /// (m) for two tracks, in any order. Any other header is refused, as is a file without
    /// one; `#` lines are comments.
    pub fn from_csv(path: &Path, speed: f64) -> Result<Self, RideError> {
        let io = |message: String| RideError::Io { path: path.display().to_string(), message };
        let meta = std::fs::metadata(path).map_err(|e| io(e.to_string()))?;
        if !meta.is_file() {
            return Err(io("not a regular file".into()));
        }
        if meta.len() > MAX_PROFILE_BYTES {
            return Err(io(format!(
                "{} bytes, over the limit of {MAX_PROFILE_BYTES} for a profile",
                meta.len()
            )));
        }
        // A text file has no NUL byte in its first kilobytes (a binary file given by mistake
        // is refused before it is read whole).
        let mut head = [0u8; 4096];
        let n = std::io::Read::read(
            &mut std::fs::File::open(path).map_err(|e| io(e.to_string()))?,
            &mut head,
        )
        .map_err(|e| io(e.to_string()))?;
        if head[..n].contains(&0) {
            return Err(io("not a text file (it holds NUL bytes): expected a CSV profile".into()));
        }
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_path(path)
            .map_err(|e| io(e.to_string()))?;
        let header = reader.headers().map_err(|e| io(csv_message(&e)))?.clone();
        let names: Vec<&str> = header.iter().collect();
        let column = |name: &str| names.iter().position(|h| *h == name);
        let columns: Vec<(usize, &str)> = match (column("distance"), column("height"), column("left"), column("right"), names.len()) {
            (Some(d), Some(h), None, None, 2) => vec![(d, "distance"), (h, "height")],
            (Some(d), None, Some(l), Some(r), 3) => vec![(d, "distance"), (l, "left"), (r, "right")],
            _ => {
                return Err(io(format!(
                    "the header is \"{}\": expected the column names distance,height (one track) or distance,left,right (two tracks), in m, in any order",
                    excerpt(&names.join(","))
                )))
            }
        };
        let mut rows: Vec<[f64; 3]> = Vec::new();
        for rec in reader.records() {
            let rec = rec.map_err(|e| io(csv_message(&e)))?;
            let line = rec.position().map_or(0, |p| p.line());
            let mut row = [0.0; 3];
            for (slot, &(k, name)) in row.iter_mut().zip(&columns) {
                let s = rec.get(k).unwrap_or("");
                let v: f64 = s.parse().map_err(|_| {
                    io(format!("line {line}: {name} = \"{}\" is not a number", excerpt(s)))
                })?;
                if !v.is_finite() {
                    return Err(io(format!("line {line}: {name} = {v} is not finite")));
                }
                *slot = v;
            }
            rows.push(row);
        }
        let profile = if columns.len() == 2 {
            RoadProfile::Profile { points: rows.iter().map(|r| (r[0], r[1])).collect() }
        } else {
            RoadProfile::TwoTrack { points: rows.iter().map(|r| (r[0], r[1], r[2])).collect() }
        };
        let road = Self { speed, profile };
        road.validate(0.0).map_err(|e| io(e.to_string()))?;
        Ok(road)
    }
}
