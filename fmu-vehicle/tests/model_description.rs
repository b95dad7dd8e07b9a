//! The generated modelDescription.xml and documentation page must equal the checked-in ones
//! (`modelDescription/`). Regenerate with `scripts/regen-model-description`.

use fmu_vehicle::{EQUATIONS_HTML, MotorCar};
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
        "{} is out of date: run scripts/regen-model-description",
        path.display()
    );
}

#[test]
fn model_description_is_current() {
    check(
        "MotorCar.xml",
        &fmi2::xml::model_description::<MotorCar>().expect("valid declarations"),
    );
}

#[test]
fn documentation_is_current() {
    check(
        "MotorCar.html",
        &fmi2::doc::documentation_html::<MotorCar>(EQUATIONS_HTML),
    );
}

#[test]
fn every_parameter_names_its_source() {
    for v in fmu_vehicle::variables::REALS
        .iter()
        .chain(fmu_vehicle::variables::INTEGERS)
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
