//! Vehicle ride models and their exact simulation.
//!
//! - [`elements`]: linear multibody elements (points, spring–dampers, tyres, inerters,
//!   anti-roll bars) assembled into M, C, K and a state space;
//! - [`model`]: models as data — the families `quarter`, `half`, `full`, `full-seat`, each a
//!   table of parameters; a [`Model`] of any family evaluated for peaks, stochastic metrics,
//!   histories, comfort, modes, frequency response and statics; design variables from `x`;
//! - [`models`]: the paper's car as [`models::FullCar`] (the `full-seat` model), and bare
//!   quarter/half car mechanisms;
//! - [`vehicle`]: the paper's parameters, design variables, bounds and design W;
//! - [`road`]: step, cosine bumps and measured profiles with per-wheel delays (SPEC §2);
//! - [`outputs`]: linear outputs, and [`RideOutput`], the names of the fifteen ride outputs;
//! - [`sim`]: exact LTI simulation and continuous-time maxima;
//! - [`metrics`]: the six ride metrics (SPEC §3);
//! - [`iri`]: the International Roughness Index (ASTM E1926) of a profile, and its expectation
//!   on a random road;
//! - [`modal`]: natural frequencies, damping ratios and mode labels;
//! - [`spectral`]: random roads (ISO 8608), ISO 2631 weightings, frequency response and the
//!   stochastic ride metrics of SPEC §7.
//!
//! ```
//! use ride::{Family, Model, PeakMetric, Road, SimOptions};
//! let half = Model::with(Family::Half, &[("b_front", 30.0)])?;
//! let p = half.peaks(&Road::paper_step(), SimOptions::default())?;
//! println!("BA = {:.3} m/s²", p.metric(PeakMetric::BodyAcceleration).unwrap());
//! # Ok::<(), ride::RideError>(())
//! ```
//!
//! ```
//! use ride::{evaluate, Design, Road, SimOptions, Vehicle};
//! let w = evaluate(&Vehicle::default(), &Design::W, &Road::paper_step(), SimOptions::default())?;
//! println!("SA = {:.4} m/s², TF = {:.0} N", w.metrics.SA, w.metrics.TF);
//! # Ok::<(), ride::RideError>(())
//! ```
#![warn(missing_docs)]
// Index loops read best in the numerical kernels.
#![allow(clippy::needless_range_loop)]

pub mod comfort;
pub mod elements;
pub mod error;
pub mod iri;
pub mod linear;
pub mod metrics;
pub mod modal;
pub mod model;
pub mod models;
pub mod names;
pub mod outputs;
pub mod road;
pub mod sim;
pub mod spectral;
pub mod vehicle;
pub mod weighting;

pub use error::RideError;
pub use metrics::{
    evaluate, simulator, Metric, PeakEvaluation, RideMetrics, PAPER_TABLE_4, W_STEP_REGRESSION,
};
pub use model::{DesignVariables, Family, Model, PeakMetric, RmsMetric, Signal};
pub use models::{FullCarHistory, FullCarSimulator};
pub use outputs::{RideOutput, Wheel};
pub use road::{AnyRoad, Road, RoadProfile};
pub use sim::{History, SimOptions, Simulator};
pub use vehicle::{
    Design, DesignBounds, Limits, Range, Vehicle, DESIGN_UNITS, DESIGN_VARIABLES, LIMITS,
};
