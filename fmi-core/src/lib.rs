//! # fmi-core: the model contract under every FMI version's layer
//!
//! A model implements [`Model`] (physics only, no pointers) and declares its variables once
//! with [`variable_table!`]. This crate knows no FMI version: it keeps the variable values
//! and the lifecycle of an instance ([`instance::Instance`]), checks values against their
//! declarations, saves and serializes FMU states (floats by their bit patterns, so a restored
//! state continues bit-identically), derives the instantiation token from the interface
//! ([`guid`]) and the ModelStructure dependencies by probing ([`structure`]), writes the
//! documentation page ([`doc`]), and guards a C boundary ([`boundary`]: panics caught, null
//! pointers and absurd counts refused).
//!
//! The layers on top, `fmi2` and `fmi3`, each own their C types, call-sequence table,
//! exported functions and modelDescription.xml writer; `ARCHITECTURE.md` shows the map.

pub mod boundary;
pub mod calls;
pub mod doc;
pub mod error;
pub mod golden;
pub mod guid;
pub mod instance;
pub mod logger;
pub mod model;
pub mod params_file;
pub mod serial;
pub mod structure;
pub mod units;
pub mod variables;
pub mod xml;

pub use error::{CallError, ModelError, StateError};
pub use logger::Logger;
pub use model::{Context, DefaultExperiment, Model, ModelInfo};
pub use serial::{StateReader, StateWriter};
pub use variables::{Causality, Initial, Kind, Start, Values, Variability, Variable};
