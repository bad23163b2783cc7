//! Studies: one NSGA-II run on the suspension problem ([`run`]) set up by [`setup`], its
//! progress, the points chosen on its front ([`points`]), the responses of a chosen design
//! ([`responses`]), and the files a finished study writes ([`files`]).

pub mod files;
pub mod optimizer;
pub mod points;
pub mod progress;
pub mod responses;
pub mod run;
pub mod setup;
pub mod spectra;

pub use points::choose_points;
pub use progress::Progress;
pub use run::{FrontPoint, Interrupt, StudyResult, StudyRun};
pub use setup::RunOptions;
