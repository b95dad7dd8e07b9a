//! The generated modelDescription.xml and documentation page must equal the checked-in ones
//! (`modelDescription/`). Regenerate with `scripts/regen-model-description`
//! (`FMI_REGENERATE=1 cargo test -p fmu-motor --test model_description`).

use fmu_motor::{EQUATIONS_HTML, TractionMotor};
use std::path::PathBuf;

fn check(file: &str, generated: &str) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../modelDescription")
        .join(file);
    if std::env::var_os("FMI_REGENERATE").is_some() {
        std::fs::write(&path, generated).expect("write generated file");
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == generated,
        "{} is out of date with the variable table: run scripts/regen-model-description",
        path.display()
    );
}

#[test]
fn model_description_is_current() {
    check(
        "TractionMotor.xml",
        &fmi2::xml::model_description::<TractionMotor>().expect("valid declarations"),
    );
}

#[test]
fn documentation_is_current() {
    check(
        "TractionMotor.html",
        &fmi2::doc::documentation_html::<TractionMotor>(EQUATIONS_HTML),
    );
}

#[test]
fn every_parameter_names_its_source() {
    for v in fmu_motor::variables::REALS
        .iter()
        .chain(fmu_motor::variables::INTEGERS)
        .chain(fmu_motor::variables::BOOLEANS)
    {
        if v.causality == fmi2::Causality::Parameter {
            assert!(
                ["[P]", "[S]", "[M]", "[E]"]
                    .iter()
                    .any(|t| v.description.contains(t)),
                "parameter {} has no source tag",
                v.name
            );
        }
    }
}
