//! Errors of the paper's tools, each naming its culprit.

use std::path::PathBuf;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum Error {
    /// From the master: loading or driving an FMU, a run, standard output.
    #[error(transparent)]
    Master(#[from] cosim::error::Error),
    /// A file or folder could not be created, read or written.
    #[error("cannot {action} {}: {source}", path.display())]
    File {
        action: &'static str,
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A recording that cannot be read back or analysed as asked (the message names the file
    /// or the signal).
    #[error("{0}")]
    Data(String),
    /// The table of expected results is not one the report can measure.
    #[error("paper/expected.toml: {0}")]
    Expected(String),
    /// A figure could not be drawn.
    #[error("plot: {0}")]
    Plot(String),
    /// An argument the command cannot use.
    #[error("{0}")]
    Usage(String),
}

impl Error {
    /// A file error, keeping the operating system's as the source.
    pub fn file(
        action: &'static str,
        path: impl Into<PathBuf>,
    ) -> impl FnOnce(std::io::Error) -> Error {
        let path = path.into();
        move |source| Error::File {
            action,
            path,
            source,
        }
    }
}

pub type Result<T> = std::result::Result<T, Error>;
