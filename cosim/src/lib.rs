//! # cosim: a co-simulation master for FMI 2.0 and 3.0 Co-Simulation FMUs
//!
//! It knows no model: the paper's report and figures are the `paper` crate's. [`fmu`]
//! imports an FMU like any tool (unzip, modelDescription.xml with quick-xml, `dlopen`, the
//! standard's function-pointer types); [`instance`] is a safe handle on one instance; [`scenario`]
//! reads the TOML scenario; [`master`] couples the instances (Gauss–Seidel or Jacobi),
//! runs the phases and streams results to fmpy-readable CSV files in an [`output`] folder
//! it holds for the run.

pub mod cli;
pub mod csv;
pub mod error;
pub mod fmu;
pub mod instance;
pub mod master;
pub mod md;
pub mod metrics;
pub mod output;
pub mod parquet;
pub mod rng;
pub mod scenario;
pub mod ssp;
pub mod sweep;
