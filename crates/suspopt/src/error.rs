//! The library's error: what went wrong, in one line, and which exit code it maps to
//! (0 ok, 1 a failure, 2 bad input: ripgrep's convention).

use std::path::{Path, PathBuf};

use moea::MoeaError;
use ride::RideError;
use thiserror::Error;

/// The result type of the library.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// An error of suspopt. Every message is one line that names the field, file or study.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum Error {
    /// Bad input: a flag, a configuration key, a file the user gave (exit code 2).
    #[error("{0}")]
    Input(String),
    /// Bad input at a configuration key (exit code 2): the key's dotted path, so that the
    /// configuration can say on which line it is, and the whole message.
    #[error("{message}")]
    Key {
        /// The key, e.g. `road.count` or `road.profile.height`.
        key: String,
        /// The message, naming the key.
        message: String,
    },
    /// A file of a study directory is damaged or was edited into something unreadable
    /// (exit code 2): the message names the file, the row and the field.
    #[error("{}: {message}", file.display())]
    Damaged {
        /// The file.
        file: PathBuf,
        /// What is wrong, with the row and field.
        message: String,
    },
    /// A file could not be read or written (exit code 1).
    #[error("cannot {action} {}: {source}", path.display())]
    Io {
        /// `read`, `write`, `create`, …
        action: &'static str,
        /// The path.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
    /// The ride model failed on a design the optimizer or a study chose (exit code 1).
    #[error("{context}: {source}")]
    Model {
        /// Where: the study, the design, the road.
        context: String,
        /// The model's error.
        #[source]
        source: RideError,
    },
    /// The optimizer failed (exit code 1).
    #[error("{context}: {source}")]
    Optimizer {
        /// Which study.
        context: String,
        /// The optimizer's error.
        #[source]
        source: MoeaError,
    },
    /// A run stopped on request before its budget (Python's Ctrl-C), exit code 1: which
    /// study.
    #[error("{0}: interrupted")]
    Interrupted(String),
    /// Any other failure (exit code 1).
    #[error("{0}")]
    Failed(String),
    /// A run that failed in a directory that keeps its previous result as it was: the
    /// error and that, in one line (the exit code is the error's).
    #[error("{0}; the directory keeps its previous result")]
    Kept(Box<Error>),
}

impl Error {
    /// A bad-input error with this message.
    pub fn input(message: impl Into<String>) -> Self {
        Error::Input(message.into())
    }

    /// Bad input at configuration key `key`.
    pub fn key(key: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Key { key: key.into(), message: message.into() }
    }

    /// A damaged study-directory file.
    pub fn damaged(file: &Path, message: impl Into<String>) -> Self {
        Error::Damaged { file: file.to_path_buf(), message: message.into() }
    }

    /// An I/O error on `path`.
    pub fn io(action: &'static str, path: &Path, source: std::io::Error) -> Self {
        Error::Io { action, path: path.to_path_buf(), source }
    }

    /// A model error on a design the user gave (`evaluate`, `simulate`, `modes`): the
    /// design is bad input for this road (it does not decay, or needs too many steps).
    pub fn user_design(context: impl std::fmt::Display, source: RideError) -> Self {
        Error::Input(format!("{context}: {source}"))
    }

    /// A model error on a design the program chose (not the user's input).
    pub fn model(context: impl Into<String>, source: RideError) -> Self {
        Error::Model { context: context.into(), source }
    }

    /// The process exit code: 2 for bad input (including a damaged study directory), 1 for
    /// any other failure.
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Input(_) | Error::Key { .. } | Error::Damaged { .. } => 2,
            Error::Kept(e) => e.exit_code(),
            _ => 1,
        }
    }

    /// Whether this is a closed pipe on stdout (`suspopt evaluate … | head`): not an error.
    pub fn is_broken_pipe(&self) -> bool {
        matches!(self, Error::Io { source, .. } if source.kind() == std::io::ErrorKind::BrokenPipe)
    }
}

/// The ride model's complaint about parameters the user gave is bad input.
impl From<RideError> for Error {
    fn from(e: RideError) -> Self {
        Error::Input(e.to_string())
    }
}
