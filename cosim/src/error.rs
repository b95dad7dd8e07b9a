//! Errors of the master, each naming its culprit; the operating system's error is kept as
//! the source.

use std::path::PathBuf;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum Error {
    #[error("{path}: {message}")]
    Fmu { path: String, message: String },
    #[error("{path}: modelDescription.xml: {message}")]
    ModelDescription { path: String, message: String },
    #[error("{instance}: {function} returned {status}{log}")]
    Call {
        instance: String,
        function: &'static str,
        status: String,
        log: String,
    },
    #[error("scenario {path}: {message}")]
    Scenario { path: String, message: String },
    #[error("sweep {path}: {message}")]
    Sweep { path: String, message: String },
    /// A sweep was asked to stop (a signal) between cases.
    #[error("interrupted with {done} of {total} cases in the table")]
    SweepInterrupted { done: usize, total: usize },
    /// A file or folder could not be created, read, written or locked.
    #[error("cannot {action} {}: {source}", path.display())]
    File {
        action: &'static str,
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// Another run holds the output folder.
    #[error("{} is in use by another cosim run (it holds {lock})", dir.display())]
    Busy { dir: PathBuf, lock: &'static str },
    #[error("cannot write to standard output: {0}")]
    Stdout(#[source] std::io::Error),
    /// A thread of the run could not be started.
    #[error("cannot start the {what} thread: {source}")]
    Thread {
        what: &'static str,
        #[source]
        source: std::io::Error,
    },
    /// A thread of the run ended in a panic.
    #[error("the {0} thread failed")]
    ThreadFailed(String),
    /// The run was asked to stop (a signal) between steps.
    #[error("interrupted at t = {t:.4} s")]
    Interrupted { t: f64 },
    /// A string an FMI call must carry as a C string holds a NUL.
    #[error("{what} '{value}' contains NUL")]
    Nul { what: &'static str, value: String },
    /// A recording or table that cannot be read back or analysed as asked.
    #[error("{path}: {message}")]
    Data { path: String, message: String },
    /// The SSP file could not be written.
    #[error("ssp: {0}")]
    Ssp(String),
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
