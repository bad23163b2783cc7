//! `modes.csv`: the natural frequencies and damping ratios of every chosen point and of W,
//! computed once by the run (the report reads them).

use std::fmt::Write as _;
use std::path::Path;

use ride::modal::Mode;

use crate::error::Result;
use crate::output::{exact, write_atomic};
use crate::studydir::csvfile::CsvFile;

/// The modes of one design: its name, and per mode label (in the order of its family's
/// [`ride::model::Family::mode_labels`]) the natural frequency (Hz), damped frequency (Hz)
/// and damping ratio.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignModes {
    /// `SA-TF X1`, `W`, …
    pub name: String,
    /// Per label: natural frequency, damped frequency (Hz), damping ratio.
    pub modes: Vec<[f64; 3]>,
}

impl DesignModes {
    /// From the modal analysis, ordered by `labels`.
    pub fn new(name: String, labels: &[&str], modes: &[Mode]) -> Self {
        let modes = labels
            .iter()
            .map(|l| {
                modes.iter().find(|m| m.label == *l).map_or([f64::NAN; 3], |m| {
                    [m.natural_frequency, m.damped_frequency, m.damping_ratio]
                })
            })
            .collect();
        Self { name, modes }
    }
}

const HEADER: &str = "design,mode,natural_hz,damped_hz,damping_ratio";

/// Writes `modes.csv`, one row per design and mode (`labels` in order).
pub fn write(path: &Path, labels: &[&str], designs: &[DesignModes]) -> Result<()> {
    let mut text = format!("{HEADER}\n");
    for d in designs {
        for (label, m) in labels.iter().zip(&d.modes) {
            let _ = writeln!(
                text,
                "{},{label},{},{},{}",
                d.name,
                exact(m[0]),
                exact(m[1]),
                exact(m[2])
            );
        }
    }
    write_atomic(path, text.as_bytes())
}

/// Reads `modes.csv`: exactly the `designs` named, in order, each with a mode of every one
/// of `labels`.
pub fn read(path: &Path, designs: &[String], labels: &[&'static str]) -> Result<Vec<DesignModes>> {
    let file = CsvFile::read(path)?;
    file.expect_header(&HEADER.split(',').map(String::from).collect::<Vec<_>>())?;
    let mut out: Vec<DesignModes> = Vec::new();
    for row in file.rows() {
        let name = row.text(0);
        let label = row.text(1);
        let k = labels.iter().position(|l| *l == label).ok_or_else(|| {
            row.damaged(format!(
                "mode {label:?} is not a mode of the study's model ({})",
                labels.join(", ")
            ))
        })?;
        let values = [row.number(2)?, row.number(3)?, row.number(4)?];
        if let Some(k) = values.iter().position(|v| *v < 0.0) {
            return Err(row.damaged(format!(
                "{} = {} is negative: frequencies and damping ratios are >= 0",
                ["natural_hz", "damped_hz", "damping_ratio"][k],
                values[k]
            )));
        }
        if out.last().is_none_or(|d| d.name != name) {
            out.push(DesignModes {
                name: name.to_string(),
                modes: vec![[f64::NAN; 3]; labels.len()],
            });
        }
        let d = out.last_mut().expect("just pushed");
        if !d.modes[k][0].is_nan() {
            return Err(row.damaged(format!("mode {label:?} of {name} appears twice")));
        }
        d.modes[k] = values;
    }
    if let Some(d) = out.iter().find(|d| d.modes.iter().any(|m| m[0].is_nan())) {
        return Err(file.damaged(format!(
            "design {} lacks some of its {} modes",
            d.name,
            labels.len()
        )));
    }
    let found: Vec<&str> = out.iter().map(|d| d.name.as_str()).collect();
    if found != designs.iter().map(String::as_str).collect::<Vec<_>>() {
        return Err(file.damaged(format!(
            "modes of {} designs ({}), expected those of the {} points and W",
            found.len(),
            found.join(", "),
            designs.len() - 1
        )));
    }
    Ok(out)
}
