//! suspopt designs passive car suspensions: the paper's study and custom Pareto studies on
//! the 8-DOF ride model, their typed output directory, tables, figures and report.
//!
//! The data flows one way: [`config`] and its [`roads`] and [`scenarios`] → the ride model
//! (`ride`) measured per scenario ([`measure`]) → [`problem`] and [`objectives`] → the optimizer (`moea`) in a [`study`] → [`paper`] and [`optimize`] runs →
//! the [`studydir`] files → the [`report`]. The [`cli`] sits on top; `main` only parses,
//! dispatches and maps errors to exit codes.
//!
//! ```
//! use suspopt::objectives::Objective;
//! let o: Objective = "SA".parse()?;
//! assert_eq!(o.to_string(), "SA");
//! # Ok::<(), suspopt::Error>(())
//! ```
#![warn(missing_docs)]

pub mod cli;
pub mod config;
pub mod designs;
pub mod error;
pub mod measure;
pub mod objectives;
pub mod optimize;
pub mod output;
pub mod paper;
pub mod plan;
pub mod problem;
pub mod report;
pub mod request;
pub mod roads;
pub mod scenarios;
pub mod simulate;
pub mod spectra;
pub mod study;
pub mod studydir;

pub use error::{Error, Result};
