//! The study directory as typed files: one model used by the runs that write it and by the
//! report that reads it. A study's files are named by the stem of its name
//! ([`names::file_stem`]: `A–Z a–z 0–9 _ . -` only), so they never leave the directory. Every reader checks what it reads, and a damaged or hand-edited
//! file gives one line naming the file, the row and the field (exit code 2).
//!
//! | file | type |
//! |---|---|
//! | `summary.json` | [`Summary`] |
//! | `fronts/<stem>.csv` | [`Front`] |
//! | `points.csv` | [`Point`] with its [`PointLabel`] |
//! | `history/<stem>.csv` | [`HistoryRow`] |
//! | `responses/*.csv` | [`Series`]; their names and columns in [`responses`] (time) and [`spectra`] (frequency) |
//! | `modes.csv` | [`DesignModes`] |
//! | `table3.md` … `table6.md`, `report.html`, `figures/*.svg` | written by the report |
//! | `checkpoints/<stem>.json` | [`checkpoint::Checkpoint`], for `--resume` |
//! | `.suspopt-study`, `.suspopt-lock` | [`Marker`] (command and state), [`DirLock`] |
//! | `.suspopt-next/`, `.suspopt-prev/` | a new run staged, the previous run's files while they are replaced ([`Workspace`]) |
//!
//! Besides the files: [`values`] reads a value off a row by its column, [`comfort`] the
//! ISO 2631-1 reaction bands of the random-road studies' comfort values.

pub mod checkpoint;
pub mod comfort;
pub mod csvfile;
pub mod fronts;
pub mod history;
pub mod modes;
pub mod names;
pub mod points;
pub mod responses;
pub mod series;
pub mod spectra;
pub mod state;
pub mod summary;
pub mod values;

use std::path::{Path, PathBuf};

pub use fronts::{Front, FrontRow};
pub use history::HistoryRow;
pub use modes::DesignModes;
pub use points::{Point, PointLabel};
pub use series::Series;
pub use state::{DirLock, Marker, RunState, Workspace};
pub use summary::{Summary, SUMMARY_FORMAT};

/// A study directory: where each of its files is.
#[derive(Debug, Clone)]
pub struct StudyDir {
    root: PathBuf,
}

impl StudyDir {
    /// The directory at `root` (nothing is read or created).
    pub fn new(root: impl Into<PathBuf>) -> Self {
        Self { root: root.into() }
    }

    /// Its path.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// `summary.json`.
    pub fn summary(&self) -> PathBuf {
        self.root.join("summary.json")
    }

    /// `fronts/<stem>.csv`, the stem of the study's name ([`names::file_stem`]).
    pub fn front(&self, study: &str) -> PathBuf {
        self.root.join("fronts").join(format!("{}.csv", names::file_stem(study)))
    }

    /// `history/<stem>.csv`.
    pub fn history(&self, study: &str) -> PathBuf {
        self.root.join("history").join(format!("{}.csv", names::file_stem(study)))
    }

    /// `points.csv`.
    pub fn points(&self) -> PathBuf {
        self.root.join("points.csv")
    }

    /// `modes.csv`.
    pub fn modes(&self) -> PathBuf {
        self.root.join("modes.csv")
    }

    /// `responses/<name>.csv`.
    pub fn response(&self, name: &str) -> PathBuf {
        self.root.join("responses").join(format!("{name}.csv"))
    }

    /// `table<n>.md`.
    pub fn table(&self, n: u32) -> PathBuf {
        self.root.join(format!("table{n}.md"))
    }

    /// `report.html`.
    pub fn report(&self) -> PathBuf {
        self.root.join("report.html")
    }

    /// `figures/<file>`.
    pub fn figure(&self, file: &str) -> PathBuf {
        self.root.join("figures").join(file)
    }

    /// `checkpoints/<stem>.json`.
    pub fn checkpoint(&self, study: &str) -> PathBuf {
        self.root.join("checkpoints").join(format!("{}.json", names::file_stem(study)))
    }

    /// Whether suspopt wrote this directory.
    pub fn is_ours(&self) -> bool {
        self.root.join(state::MARKER).is_file()
    }
}
