//! One study of a directory as the report reads it: its name, objectives, front and
//! history.

use crate::objectives::Objective;
use crate::studydir::{Front, HistoryRow};

/// One study's files, read.
pub struct Study {
    /// Its name.
    pub name: String,
    /// Its objectives.
    pub objectives: Vec<Objective>,
    /// Its front.
    pub front: Front,
    /// Its history.
    pub history: Vec<HistoryRow>,
}
