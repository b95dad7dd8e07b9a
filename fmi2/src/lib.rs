//! # fmi2: FMI 2.0 Co-Simulation export, written once for every model of this project
//!
//! A model implements [`Model`] (physics only, no pointers) and declares its variables once
//! with [`variable_table!`]; `fmi2::export_fmu!(MyModel)` in its cdylib crate then generates
//! all 34 FMI 2.0 common and Co-Simulation functions. Each of them
//! - catches panics (a panic never crosses the C boundary),
//! - checks null pointers and array lengths,
//! - checks the call sequence against [`instance::CALL_TABLE`],
//! - logs every error through the importer's logger, naming the function and the culprit,
//!   with `%` escaped, and returns `fmi2Error`.
//!
//! Instances are independent heap objects (no globals), so several may live in one process
//! and be driven from different threads. FMU states are full snapshots; serialized states
//! store floats by their bit patterns, so a restored state continues bit-identically.
//! [`xml::model_description`] writes modelDescription.xml from the same tables, and
//! [`guid::guid`] derives the GUID from the interface.

pub mod doc;
pub mod error;
pub mod ffi;
pub mod fuzz;
pub mod golden;
pub mod guid;
pub mod instance;
pub mod logger;
pub mod model;
pub mod params_file;
pub mod serial;
pub mod structure;
pub mod types;
pub mod units;
pub mod variables;
pub mod xml;

pub use error::{CallError, ModelError, StateError};
pub use logger::Logger;
pub use model::{Context, DefaultExperiment, Model, ModelInfo};
pub use serial::{StateReader, StateWriter};
pub use variables::{Causality, Initial, Kind, Start, Values, Variability, Variable};
