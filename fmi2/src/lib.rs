//! # fmi2: the FMI 2.0 Co-Simulation layer over `fmi-core`
//!
//! A model implements [`fmi_core::Model`] and declares its variables once with
//! [`fmi_core::variable_table!`]; `fmi2::export_fmu!(MyModel)` in its cdylib crate then
//! generates all 34 FMI 2.0 common and Co-Simulation functions. Each of them
//! - catches panics (a panic never crosses the C boundary),
//! - checks null pointers and array lengths,
//! - checks the call sequence against [`calls::CALL_TABLE`] (keyed by [`calls::Call`]),
//! - logs every error through the importer's logger, naming the function and the culprit,
//!   with `%` escaped, and returns `fmi2Error`.
//!
//! Instances are independent heap objects (no globals), so several may live in one process
//! and be driven from different threads. [`xml::model_description`] writes
//! modelDescription.xml from the model's tables; [`types`] holds the C types and the
//! function-pointer types, which the importer in `cosim` uses too.

pub mod calls;
pub mod driver;
pub mod ffi;
pub mod fuzz;
pub mod types;
pub mod xml;

pub use ffi::{Fmi2, Inst};

/// The FMI 2.0 golden files `<dir>/<modelIdentifier>.xml` and `.html` against the code.
pub fn check_model_files<M: fmi_core::Model>(
    dir: &std::path::Path,
    equations_html: &str,
) -> Result<(), String> {
    fmi_core::golden::check_model_files::<M, Fmi2>(
        dir,
        equations_html,
        &xml::model_description::<M>()?,
    )
}
