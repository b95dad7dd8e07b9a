//! The generated modelDescription.xml and documentation page of each FMI version equal the
//! checked-in ones in `modelDescription/` (FMI 2.0) and `modelDescription/fmi3/` (regenerate with `scripts/regen-model-description`), every parameter
//! names its source, and the per-wheel outputs are declared in the runs the model writes.

use fmu_vehicle::{EQUATIONS_HTML, MotorCar};
use std::path::Path;

#[test]
fn model_description_and_documentation_are_current() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription");
    fmi2::check_model_files::<MotorCar>(&dir, EQUATIONS_HTML).unwrap();
    fmi3::check_model_files::<MotorCar>(&dir.join("fmi3"), EQUATIONS_HTML).unwrap();
}

#[test]
fn every_parameter_names_its_source() {
    fmi_core::golden::check_parameter_sources::<MotorCar>().unwrap();
}

#[test]
fn per_wheel_outputs_are_declared_in_runs() {
    use fmu_vehicle::variables::{R, REALS};
    let wheels: Vec<String> = (1..=4)
        .flat_map(|j| ["L", "R"].map(|s| format!("{j}{s}")))
        .collect();
    let drives: Vec<String> = (1..=4).map(|j| j.to_string()).collect();
    let bogies: Vec<String> = (1..=2)
        .flat_map(|k| ["L", "R"].map(|s| format!("{k}{s}")))
        .collect();
    let runs: [(R, &str, &[String]); 18] = [
        (R::omega_m1, "omega_m", &drives),
        (R::omega_w1, "omega_w", &drives),
        (R::theta_gb1, "theta_gb", &drives),
        (R::theta_ab1L, "theta_ab", &wheels),
        (R::N1L, "N", &wheels),
        (R::nu_x1L, "nu_x", &wheels),
        (R::F_x1L, "F_x", &wheels),
        (R::mu_x1, "mu_x", &drives),
        (R::F_mesh1, "F_mesh", &drives),
        (R::delta_mesh1, "delta_mesh", &drives),
        (R::k_mesh1, "k_mesh", &drives),
        (R::F_axial1, "F_axial", &drives),
        (R::T_coupling1, "T_coupling", &drives),
        (R::T_gear_axle1, "T_gear_axle", &drives),
        (R::F_as1L, "F_as", &bogies),
        (R::F_pz1L, "F_pz", &wheels),
        (R::F_tr1, "F_tr", &drives[..2]),
        (R::F_yd1L, "F_yd", &bogies),
    ];
    for (first, stem, suffixes) in runs {
        for (k, suffix) in suffixes.iter().enumerate() {
            assert_eq!(REALS[first as usize + k].name, format!("{stem}{suffix}"));
        }
    }
}
