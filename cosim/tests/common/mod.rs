//! Helpers of the master's tests (`master.rs`, `hostile.rs`, …): the project's FMUs of both
//! FMI versions, scratch
//! folders, the paper-cycle system as a scenario, running it, reading its CSVs, and FMUs
//! repacked with an edited model description, test FMUs built from C, waiting for a file.

use cosim::fmu::TempDir;
use cosim::master::System;
use cosim::scenario::Scenario;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::sync::Once;
use std::sync::atomic::AtomicBool;

pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

pub fn fmus() -> (PathBuf, PathBuf) {
    static BUILD: Once = Once::new();
    let dir = root().join("target/fmu");
    BUILD.call_once(|| {
        if !dir.join("MotorCar.fmu").exists() || !dir.join("TractionMotor.fmu").exists() {
            let ok = std::process::Command::new(root().join("scripts/build-fmus"))
                .status()
                .map(|s| s.success())
                .unwrap_or(false);
            assert!(ok, "scripts/build-fmus failed");
        }
    });
    (dir.join("TractionMotor.fmu"), dir.join("MotorCar.fmu"))
}

/// The FMI 3.0 FMUs of the same models (`scripts/build-fmus` writes both versions).
pub fn fmus3() -> (PathBuf, PathBuf) {
    fmus();
    let dir = root().join("target/fmu/fmi3");
    (dir.join("TractionMotor.fmu"), dir.join("MotorCar.fmu"))
}

/// A scratch folder for one test, removed when the test ends.
pub fn tmp(name: &str) -> TempDir {
    let d = std::env::temp_dir().join(format!("cosim-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    TempDir(d)
}

/// The paper-cycle system with the given simulation and phase sections.
pub fn scenario(dir: &Path, body: &str, connections: &str) -> PathBuf {
    let (motor, car) = fmus();
    system_of(dir, &motor, &car, connections, body)
}

/// The paper-cycle system of four instances of `motor` and one of `car` (FMUs of any version)
/// with `connections` and the simulation, phase and record sections `body`, written to
/// `dir/s.toml`.
pub fn system_of(dir: &Path, motor: &Path, car: &Path, connections: &str, body: &str) -> PathBuf {
    let mut s = format!(
        "connections = [{connections}]\n\n[fmus]\nmotor = \"{}\"\ncar = \"{}\"\n",
        motor.display(),
        car.display()
    );
    for k in 1..=4 {
        s += &format!("[[instances]]\nname = \"motor{k}\"\nfmu = \"motor\"\n");
    }
    s += "[[instances]]\nname = \"car\"\nfmu = \"car\"\n";
    s += body;
    let p = dir.join("s.toml");
    std::fs::write(&p, s).unwrap();
    p
}

pub fn coupling() -> String {
    (1..=4)
        .map(|k| {
            format!("\"motor{k}.T_e_avg -> car.T_m{k}\", \"car.omega_m{k} -> motor{k}.omega_m\"")
        })
        .collect::<Vec<_>>()
        .join(", ")
}

pub fn run(path: &Path, out: &Path) -> Result<cosim::master::Summary, String> {
    let s = Scenario::load(path).map_err(|e| e.to_string())?;
    let mut sys = System::build(s, path).map_err(|e| e.to_string())?;
    sys.run("test", out, &AtomicBool::new(false))
        .map_err(|e| e.to_string())
}

/// The header and the fields of each row of a recording, as written.
pub fn fields(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let head = lines
        .next()
        .unwrap()
        .split(',')
        .map(|s| s.trim_matches('"').to_string())
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (head, rows)
}

/// A recording of numbers: [`fields`] parsed.
pub fn csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let (head, rows) = fields(path);
    let parse = |r: Vec<String>| r.iter().map(|x| x.parse().unwrap()).collect();
    (head, rows.into_iter().map(parse).collect())
}

/// `fmu` with its modelDescription.xml passed through `edit`, written to `out`; every other
/// entry (the binary) is copied as it is.
pub fn repack(fmu: &Path, out: &Path, mut edit: impl FnMut(String) -> String) {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut w = zip::ZipWriter::new(std::fs::File::create(out).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    for k in 0..zip.len() {
        let mut entry = zip.by_index(k).unwrap();
        let name = entry.name().to_string();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        if name == "modelDescription.xml" {
            bytes = edit(String::from_utf8(bytes).unwrap()).into_bytes();
        }
        w.start_file(name, options).unwrap();
        w.write_all(&bytes).unwrap();
    }
    w.finish().unwrap();
}

/// An FMU archive `out` of `entries` (name, bytes).
pub fn pack(out: &Path, entries: &[(&str, &[u8])]) {
    let mut z = zip::ZipWriter::new(std::fs::File::create(out).unwrap());
    for (name, bytes) in entries {
        z.start_file(*name, zip::write::SimpleFileOptions::default())
            .unwrap();
        z.write_all(bytes).unwrap();
    }
    z.finish().unwrap();
}

/// The FMI functions of both versions that return a status, each as a weak stub returning
/// OK (taking no arguments: the C calling convention lets the caller pass any), in a
/// translation unit of their own, so that a test FMU from C defines just what it needs and
/// the linker keeps its definitions over these.
const C_OK_STUBS: &str = "
#define OK(f) __attribute__((weak)) int f(void) { return 0; }
OK(fmi2SetDebugLogging) OK(fmi2SetupExperiment) OK(fmi2EnterInitializationMode)
OK(fmi2ExitInitializationMode) OK(fmi2Terminate) OK(fmi2Reset) OK(fmi2GetReal)
OK(fmi2GetInteger) OK(fmi2GetBoolean) OK(fmi2GetString) OK(fmi2SetReal) OK(fmi2SetInteger)
OK(fmi2SetBoolean) OK(fmi2SetString) OK(fmi2GetFMUstate) OK(fmi2SetFMUstate)
OK(fmi2FreeFMUstate) OK(fmi2SerializedFMUstateSize) OK(fmi2SerializeFMUstate)
OK(fmi2DeSerializeFMUstate) OK(fmi2GetDirectionalDerivative) OK(fmi2SetRealInputDerivatives)
OK(fmi2GetRealOutputDerivatives) OK(fmi2DoStep) OK(fmi2CancelStep) OK(fmi2GetStatus)
OK(fmi2GetRealStatus) OK(fmi2GetIntegerStatus) OK(fmi2GetBooleanStatus)
OK(fmi2GetStringStatus)
OK(fmi3SetDebugLogging) OK(fmi3EnterInitializationMode) OK(fmi3ExitInitializationMode)
OK(fmi3Terminate) OK(fmi3Reset) OK(fmi3GetFloat64) OK(fmi3SetFloat64) OK(fmi3GetInt32)
OK(fmi3SetInt32) OK(fmi3GetBoolean) OK(fmi3SetBoolean) OK(fmi3GetFMUState)
OK(fmi3SetFMUState) OK(fmi3FreeFMUState) OK(fmi3SerializedFMUStateSize)
OK(fmi3SerializeFMUState) OK(fmi3DeserializeFMUState) OK(fmi3DoStep)
";

/// A test FMU from C: `c_source` (with [`C_OK_STUBS`] for the status functions it does not
/// define; `FMI3` defined when `xml` declares FMI 3.0, so one source may serve both
/// versions) built with the C compiler into `dir/<id>.so` and packed with `xml` (whose
/// model identifier is `id`) as `dir/<id>.fmu`, in the version's platform folder.
pub fn c_fmu(dir: &Path, id: &str, c_source: &str, xml: &str) -> PathBuf {
    let (c, stubs, so) = (
        dir.join(format!("{id}.c")),
        dir.join(format!("{id}-stubs.c")),
        dir.join(format!("{id}.so")),
    );
    std::fs::write(&c, c_source).unwrap();
    std::fs::write(&stubs, C_OK_STUBS).unwrap();
    let fmi3 = xml.contains("fmiVersion=\"3.0\"");
    let built = std::process::Command::new("cc")
        .args(["-shared", "-fPIC", "-o"])
        .arg(&so)
        .args(fmi3.then_some("-DFMI3"))
        .arg(&c)
        .arg(&stubs)
        .status()
        .unwrap();
    assert!(built.success(), "cc failed on the {id} test FMU");
    let fmu = dir.join(format!("{id}.fmu"));
    let platform = if fmi3 { "x86_64-linux" } else { "linux64" };
    pack(
        &fmu,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            (
                &format!("binaries/{platform}/{id}.so"),
                &std::fs::read(&so).unwrap(),
            ),
        ],
    );
    fmu
}

/// Waits (at most 20 s) for `path` to exist.
pub fn wait_for(path: &Path) {
    let start = std::time::Instant::now();
    while !path.exists() {
        assert!(
            start.elapsed() < std::time::Duration::from_secs(20),
            "no {path:?}"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}
