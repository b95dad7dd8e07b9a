//! The generated modelDescription.xml and documentation page of each FMI version equal the
//! checked-in ones in `modelDescription/` (FMI 2.0) and `modelDescription/fmi3/` (regenerate with `scripts/regen-model-description`), and every
//! parameter names its source.

use fmu_motor::{EQUATIONS_HTML, TractionMotor};
use std::path::Path;

#[test]
fn model_description_and_documentation_are_current() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription");
    fmi2::check_model_files::<TractionMotor>(&dir, EQUATIONS_HTML).unwrap();
    fmi3::check_model_files::<TractionMotor>(&dir.join("fmi3"), EQUATIONS_HTML).unwrap();
}

#[test]
fn every_parameter_names_its_source() {
    fmi_core::golden::check_parameter_sources::<TractionMotor>().unwrap();
}
