//! FMI 3.0 import: the model description read into the master's shape (Float64, Int32 and
//! Boolean as reals, integers and booleans; the instantiation token; arrays and the other
//! types refused for coupling), and the paper's coupled system with the FMI 3.0 FMUs, or
//! with FMI 3.0 motors and the FMI 2.0 car, giving the FMI 2.0 results byte for byte.

#[allow(dead_code)]
mod common;

use common::{coupling, fmus, fmus3, root, run, system_of, tmp};
use cosim::md::{self, Kind};
use std::path::{Path, PathBuf};

const FMI3_DESCRIPTION: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{abc}">
  <CoSimulation modelIdentifier="m" canHandleVariableCommunicationStepSize="true"
                canBeInstantiatedOnlyOncePerProcess="1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="1" causality="output" unit="m">
      <Alias name="x_alias" description="x by another name"/>
      <Annotations><Annotation type="vendor"><Float64 value="no variable"/></Annotation></Annotations>
    </Float64>
    <Int32 name="n" valueReference="2" causality="parameter" variability="fixed" start="3"/>
    <Boolean name="b" valueReference="3" causality="input" start="true"/>
    <Float32 name="f" valueReference="4" causality="output"/>
    <Float64 name="v" valueReference="5" causality="output">
      <Dimension start="3"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1"/>
  </ModelStructure>
  <Annotations><Annotation type="vendor"><Unit name="free-form"/><String/></Annotation></Annotations>
</fmiModelDescription>
"#;

#[test]
fn an_fmi3_description_reads_into_the_masters_shape() {
    let m = md::parse(FMI3_DESCRIPTION).unwrap();
    assert_eq!((m.fmi_version.as_str(), m.guid.as_str()), ("3.0", "{abc}"));
    assert_eq!(m.cs_model_identifier.as_deref(), Some("m"));
    let kind = |n: &str| m.variable(n).unwrap().kind;
    assert_eq!(
        [kind("x"), kind("n"), kind("b"), kind("f"), kind("v")],
        [
            Kind::Real,
            Kind::Integer,
            Kind::Boolean,
            Kind::Other,
            Kind::Real
        ]
    );
    let x = m.variable("x").unwrap();
    assert_eq!((x.value_reference, x.unit.as_deref()), (1, Some("m")));
    assert_eq!(m.variable("n").unwrap().start.as_deref(), Some("3"));
    assert!(m.variable("v").unwrap().array && !x.array);
    // An alias is another name of the same value; annotations hold no variables or units.
    let alias = m.variable("x_alias").unwrap();
    assert!(alias.alias && alias.value_reference == 1 && alias.kind == Kind::Real);
    assert_eq!(m.variables.len(), 7);
    assert!(m.units.is_empty());
    // xs:boolean "1" is true; Float32 is continuous unless declared otherwise.
    assert!(m.once_per_process);
    assert_eq!(
        m.variable("f").unwrap().variability,
        cosim::md::Variability::Continuous
    );
}

#[test]
fn the_reader_parses_the_writers_schema_and_names_an_unknown_spelling() {
    use cosim::md::{Causality, Initial};
    // Our FMUs' own descriptions, written by fmi2 and fmi3, read back into the same enums.
    let m = md::parse(
        &std::fs::read_to_string(root().join("modelDescription/fmi3/TractionMotor.xml")).unwrap(),
    )
    .unwrap();
    let omega_base = m.variable("omega_base").unwrap();
    assert_eq!(omega_base.causality, Causality::CalculatedParameter);
    assert_eq!(omega_base.initial, Some(Initial::Calculated));
    assert_eq!(
        m.variable("time").unwrap().causality,
        Causality::Independent
    );
    let bad = FMI3_DESCRIPTION.replace(
        r#"name="b" valueReference="3" causality="input""#,
        r#"name="b" valueReference="3" causality="inptu""#,
    );
    let e = md::parse(&bad).unwrap_err();
    assert!(e.contains("variable 'b': unknown causality 'inptu'"), "{e}");
}

#[test]
fn an_fmi3_value_reference_used_twice_is_refused() {
    let twice = FMI3_DESCRIPTION.replace(
        r#"name="n" valueReference="2""#,
        r#"name="n" valueReference="1""#,
    );
    let e = md::parse(&twice).unwrap_err();
    assert!(
        e.contains("valueReference 1 of 'n' is declared twice"),
        "{e}"
    );
    let no_token = FMI3_DESCRIPTION.replace(r#" instantiationToken="{abc}""#, "");
    assert!(
        md::parse(&no_token)
            .unwrap_err()
            .contains("instantiationToken")
    );
}

/// The paper-cycle system from `motor` and `car` for 0.3 s at speed control, recording the
/// coupling at every step.
fn system(dir: &Path, motor: &Path, car: &Path) -> PathBuf {
    let mut s = String::from("[simulation]\nstep = 1e-4\nstop_time = 0.3\n");
    s += "[[phases]]\nname = \"traction\"\nduration = 0.3\n[phases.set]\n";
    for k in 1..=4 {
        s += &format!("\"motor{k}.omega_ref\" = 153.0\n");
    }
    s += "[[record]]\nfile = \"r.csv\"\ninterval = 1e-4\n";
    s += "variables = [\"car.v\", \"car.omega_m1\", \"motor1.T_e\", \"motor1.i_s_a\", \"car.F_mesh1\"]\n";
    system_of(dir, motor, car, &coupling(), &s)
}

#[test]
fn the_coupled_system_with_fmi3_fmus_equals_fmi2_byte_for_byte() {
    let d = tmp("fmi3-coupled");
    let ((m2, c2), (m3, c3)) = (fmus(), fmus3());
    let mut recorded = Vec::new();
    for (name, motor, car) in [("two", &m2, &c2), ("three", &m3, &c3), ("mixed", &m3, &c2)] {
        let dir = d.join(name);
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join("out");
        run(&system(&dir, motor, car), &out).unwrap_or_else(|e| panic!("{name}: {e}"));
        recorded.push(std::fs::read(out.join("r.csv")).unwrap());
    }
    assert!(recorded[0].len() > 3000 * 20, "a recording of every step");
    assert!(recorded[0] == recorded[1], "FMI 3.0 differs from FMI 2.0");
    assert!(
        recorded[0] == recorded[2],
        "FMI 3.0 motors with the FMI 2.0 car differ"
    );
}
