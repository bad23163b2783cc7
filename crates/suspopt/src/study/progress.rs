//! Progress of a study on stderr: a bar on a terminal, a plain line every 10 % otherwise,
//! nothing when quiet. Progress is advisory: a line that cannot be written (a full or
//! closed stderr) is dropped and the study goes on.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressStyle};

use crate::output::advise;

/// How a study reports progress.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Progress {
    /// Nothing.
    Quiet,
    /// A bar per study if stderr is a terminal, else a plain line every 10 % of the budget.
    Auto,
}

pub(crate) enum Bar {
    Quiet,
    Terminal(ProgressBar),
    Lines { name: String, step: usize, total: usize },
}

impl Bar {
    pub(crate) fn new(progress: Progress, name: &str, generations: usize) -> Self {
        match progress {
            Progress::Quiet => Bar::Quiet,
            Progress::Auto if std::io::stderr().is_terminal() => {
                let pb = ProgressBar::new(generations as u64);
                pb.set_style(
                    ProgressStyle::with_template(
                        "{prefix:>8} [{bar:30}] gen {pos}/{len}  {msg}  ETA {eta}",
                    )
                    .expect("valid template")
                    .progress_chars("=> "),
                );
                pb.set_prefix(name.to_string());
                Bar::Terminal(pb)
            }
            Progress::Auto => Bar::Lines {
                name: name.to_string(),
                step: (generations / 10).max(1),
                total: generations,
            },
        }
    }

    /// Reports a generation.
    pub(crate) fn update(&self, generation: usize, evaluations: usize, hv: f64) {
        match self {
            Bar::Quiet => {}
            Bar::Terminal(pb) => {
                pb.set_position(generation as u64);
                pb.set_message(format!("{evaluations} evaluations  hypervolume {hv:.6e}"));
            }
            Bar::Lines { name, step, total } => {
                if generation.is_multiple_of(*step) && generation < *total {
                    advise(&format!(
                        "{name}: generation {generation}/{total}, {evaluations} evaluations, hypervolume {hv:.6e}"
                    ));
                }
            }
        }
    }

    /// Reports the end of the study.
    pub(crate) fn finish(&self, generation: usize, evaluations: usize, hv: f64) {
        match self {
            Bar::Quiet => {}
            Bar::Terminal(pb) => pb.finish(),
            Bar::Lines { name, .. } => advise(&format!(
                "{name}: done, {generation} generations, {evaluations} evaluations, hypervolume {hv:.6e}"
            )),
        }
    }
}
