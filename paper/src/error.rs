//! Errors of the paper's tools, each naming its culprit.

use thiserror::Error;

#[derive(Debug, Error)]
pub enum Error {
    /// From the master: loading or driving an FMU, a run, a file (`cosim::error::Error::file`),
    /// standard output.
    #[error(transparent)]
    Master(#[from] cosim::error::Error),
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

pub type Result<T> = std::result::Result<T, Error>;
