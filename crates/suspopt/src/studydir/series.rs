//! Time series files (`responses/*.csv`): a provenance line, then `time` and named columns.

use std::fmt::Write as _;
use std::path::Path;

use crate::error::Result;
use crate::output::write_atomic;
use crate::studydir::csvfile::CsvFile;

pub use crate::studydir::responses::{study_road_columns, STUDY_ROAD};

/// Sampled signals on one grid: of time, or (`responses/spectra.csv`) of frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Sample times, s (frequencies, Hz, in a spectra file), increasing.
    pub time: Vec<f64>,
    /// Named signals, each as long as `time`.
    pub columns: Vec<(String, Vec<f64>)>,
}

impl Series {
    /// The signal of column `name` paired with time, for a plot.
    pub fn points(&self, name: &str) -> Option<Vec<(f64, f64)>> {
        let (_, v) = self.columns.iter().find(|(n, _)| n == name)?;
        Some(self.time.iter().copied().zip(v.iter().copied()).collect())
    }

    /// Writes the file: the provenance line, the header and the rows (time with the
    /// decimals its sample step needs, signals in full precision).
    pub fn write(&self, path: &Path, provenance: &str) -> Result<()> {
        let step = self.time.get(1).zip(self.time.first()).map_or(1.0, |(b, a)| b - a);
        self.write_axis(path, provenance, "time", Some(time_decimals(step)))
    }

    /// Writes the file with `axis` as the first column's name (the spectra's `f_hz`),
    /// written with `decimals` or in full precision.
    pub fn write_axis(
        &self,
        path: &Path,
        provenance: &str,
        axis: &str,
        decimals: Option<usize>,
    ) -> Result<()> {
        let mut text = format!("# {provenance}\n{axis}");
        for (name, _) in &self.columns {
            let _ = write!(text, ",{name}");
        }
        text.push('\n');
        for (k, t) in self.time.iter().enumerate() {
            match decimals {
                Some(decimals) => write!(text, "{t:.decimals$}"),
                None => write!(text, "{t:e}"),
            }
            .expect("writing to a String");
            for (_, v) in &self.columns {
                let _ = write!(text, ",{:e}", v[k]);
            }
            text.push('\n');
        }
        write_atomic(path, text.as_bytes())
    }

    /// Reads a series whose header is exactly `time` then `columns`; time must increase.
    pub fn read(path: &Path, columns: &[&str]) -> Result<Self> {
        Self::read_axis(path, "time", columns)
    }

    /// Reads a series whose header is exactly `axis` then `columns`; the axis must increase.
    pub fn read_axis(path: &Path, axis: &str, columns: &[&str]) -> Result<Self> {
        let file = CsvFile::read(path)?;
        let mut header = vec![axis.to_string()];
        header.extend(columns.iter().map(|c| c.to_string()));
        file.expect_header(&header)?;
        let t = 0;
        let mut time = Vec::with_capacity(file.len());
        let mut columns: Vec<(String, Vec<f64>)> = file
            .header()
            .iter()
            .enumerate()
            .filter(|&(c, _)| c != t)
            .map(|(_, n)| (n.clone(), Vec::with_capacity(file.len())))
            .collect();
        for row in file.rows() {
            let now = row.number(t)?;
            if time.last().is_some_and(|&last| now <= last) {
                return Err(row.damaged(format!("{axis} {now} does not increase")));
            }
            time.push(now);
            for (name, v) in &mut columns {
                v.push(row.number_of(name)?);
            }
        }
        if time.len() < 2 {
            return Err(file.damaged("fewer than two samples"));
        }
        Ok(Self { time, columns })
    }
}

/// Decimals that write every multiple of `step` seconds exactly enough to tell samples
/// apart and to read back within a thousandth of a step.
pub fn time_decimals(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 6;
    }
    ((-step.log10()).ceil().max(0.0) as usize + 3).min(17)
}
