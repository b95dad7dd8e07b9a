//! Integer and Boolean variables in the master, in both FMI versions: recorded as integers
//! and 0 / 1, connected between like types only, set by a phase and watched by its `until`,
//! swept over as a phase's set-point, reduced by metrics (the status-bit metrics against a
//! recording of the same run), exported to SSP; and the drive's own `status`, `vector` and
//! the car's `mesh_reversal` recorded from a start from rest.

#[allow(dead_code)]
mod common;

use common::{c_fmu, coupling, csv, fields, fmus, fmus3, run, system_of, tmp};
use cosim::master::{Observe, System};
use cosim::metrics::{MetricSpec, Metrics};
use cosim::scenario::Scenario;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

/// A test FMU of either version from one C source: `count` (Integer) is the number of steps
/// taken, `odd` (Boolean) whether it is odd, `x` (Real) half of it; each step latches the
/// inputs `n_in` (Integer) and `b_in` (Boolean) into `n_out` and `b_out`.
const FLAGS_C: &str = r#"
#include <stdlib.h>
#include <stddef.h>
#include <stdbool.h>
typedef struct { int count, n_in, n_out; bool b_in, b_out; } flags_t;
static int get_int(const flags_t *m, unsigned vr) {
    return vr == 1 ? m->count : vr == 2 ? m->n_in : m->n_out;
}
static bool get_bool(const flags_t *m, unsigned vr) {
    return vr == 4 ? m->b_in : vr == 5 ? m->b_out : (m->count & 1);
}
static void set_int(flags_t *m, unsigned vr, int v) { if (vr == 2) m->n_in = v; }
static void set_bool(flags_t *m, unsigned vr, bool v) { if (vr == 4) m->b_in = v; }
static void step(flags_t *m) { m->count++; m->n_out = m->n_in; m->b_out = m->b_in; }
#define EACH for (size_t i = 0; i < n; i++)
#ifdef FMI3
const char *fmi3GetVersion(void) { return "3.0"; }
void *fmi3InstantiateCoSimulation(void) { return calloc(1, sizeof(flags_t)); }
void fmi3FreeInstance(void *c) { free(c); }
int fmi3GetFloat64(void *c, const unsigned *vr, size_t n, double *v, size_t nv) {
    EACH v[i] = ((flags_t *)c)->count * 0.5; return 0;
}
int fmi3GetInt32(void *c, const unsigned *vr, size_t n, int *v, size_t nv) {
    EACH v[i] = get_int(c, vr[i]); return 0;
}
int fmi3SetInt32(void *c, const unsigned *vr, size_t n, const int *v, size_t nv) {
    EACH set_int(c, vr[i], v[i]); return 0;
}
int fmi3GetBoolean(void *c, const unsigned *vr, size_t n, bool *v, size_t nv) {
    EACH v[i] = get_bool(c, vr[i]); return 0;
}
int fmi3SetBoolean(void *c, const unsigned *vr, size_t n, const bool *v, size_t nv) {
    EACH set_bool(c, vr[i], v[i]); return 0;
}
int fmi3DoStep(void *c, double t, double h, bool np, bool *event, bool *terminate,
               bool *early, double *last) {
    *event = *terminate = *early = false;
    *last = t + h;
    step(c);
    return 0;
}
#else
const char *fmi2GetTypesPlatform(void) { return "default"; }
const char *fmi2GetVersion(void) { return "2.0"; }
void *fmi2Instantiate(void) { return calloc(1, sizeof(flags_t)); }
void fmi2FreeInstance(void *c) { free(c); }
int fmi2GetReal(void *c, const unsigned *vr, size_t n, double *v) {
    EACH v[i] = ((flags_t *)c)->count * 0.5; return 0;
}
int fmi2GetInteger(void *c, const unsigned *vr, size_t n, int *v) {
    EACH v[i] = get_int(c, vr[i]); return 0;
}
int fmi2SetInteger(void *c, const unsigned *vr, size_t n, const int *v) {
    EACH set_int(c, vr[i], v[i]); return 0;
}
int fmi2GetBoolean(void *c, const unsigned *vr, size_t n, int *v) {
    EACH v[i] = get_bool(c, vr[i]); return 0;
}
int fmi2SetBoolean(void *c, const unsigned *vr, size_t n, const int *v) {
    EACH set_bool(c, vr[i], v[i] != 0); return 0;
}
int fmi2DoStep(void *c, double t, double h, int np) { step(c); return 0; }
#endif
"#;

/// The test FMU's variables: name, FMI 2.0 type, causality, FMI 2.0 value reference (each
/// type numbered apart: `x` shares 1 with `count`, as FMI 2.0 allows; FMI 3.0's are unique,
/// 1 to 7 in this order).
const FLAGS: [(&str, &str, &str, u32); 7] = [
    ("count", "Integer", "output", 1),
    ("n_in", "Integer", "input", 2),
    ("n_out", "Integer", "output", 3),
    ("b_in", "Boolean", "input", 4),
    ("b_out", "Boolean", "output", 5),
    ("odd", "Boolean", "output", 6),
    ("x", "Real", "output", 1),
];

/// The test FMU of FMI `version` (2 or 3), built into `dir/fmi<version>/Flags.fmu`.
fn flags_fmu(dir: &Path, version: u8) -> PathBuf {
    let fmi3 = version == 3;
    let variables: String = FLAGS
        .iter()
        .enumerate()
        .map(|(k, &(name, ty, causality, vr2))| {
            let start = match (causality, ty) {
                ("input", "Boolean") => " start=\"false\"",
                ("input", _) => " start=\"0\"",
                _ => "",
            };
            let variability = if ty == "Real" { "continuous" } else { "discrete" };
            let attributes = format!(
                "name=\"{name}\" valueReference=\"{}\" causality=\"{causality}\" variability=\"{variability}\"",
                if fmi3 { k as u32 + 1 } else { vr2 }
            );
            if fmi3 {
                let ty = match ty {
                    "Real" => "Float64",
                    "Integer" => "Int32",
                    other => other,
                };
                format!("<{ty} {attributes}{start}/>\n")
            } else {
                format!("<ScalarVariable {attributes}><{ty}{start}/></ScalarVariable>\n")
            }
        })
        .collect();
    let (version_attributes, time) = if fmi3 {
        (
            "fmiVersion=\"3.0\" modelName=\"Flags\" instantiationToken=\"{flags}\"",
            "<Float64 name=\"time\" valueReference=\"0\" causality=\"independent\" variability=\"continuous\"/>\n",
        )
    } else {
        (
            "fmiVersion=\"2.0\" modelName=\"Flags\" guid=\"{flags}\"",
            "",
        )
    };
    let xml = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription {version_attributes}>\n\
         <CoSimulation modelIdentifier=\"Flags\"/>\n<ModelVariables>\n{time}{variables}</ModelVariables>\n\
         </fmiModelDescription>\n"
    );
    let d = dir.join(format!("fmi{version}"));
    std::fs::create_dir_all(&d).unwrap();
    c_fmu(&d, "Flags", FLAGS_C, &xml)
}

/// The communication step and the stop time of the test FMU's runs: 500 steps, past the
/// 200 after which Jacobi steps the instances on two threads.
const H: f64 = 0.01;
const STEPS: usize = 500;
/// The step at whose end phase "one" ends (`until = "a.count >= 100"`).
const SWITCH: usize = 100;

/// Two instances `a` (of `fa`) and `b` (of `fb`): `a.count -> b.n_in`, `a.odd -> b.b_in`;
/// phase "one" sets `a.n_in` = 7 and `a.b_in` = true until `a.count` reaches 100, phase
/// "two" sets -3 and false; every step recorded into `r.csv`. `extra` is appended (phases'
/// set-points may be edited through it).
fn flags_scenario(dir: &Path, fa: &Path, fb: &Path, algorithm: &str, one: &str) -> PathBuf {
    let s = format!(
        "connections = [\"a.count -> b.n_in\", \"a.odd -> b.b_in\"]\n\
         [fmus]\nfa = \"{}\"\nfb = \"{}\"\n\
         [[instances]]\nname = \"a\"\nfmu = \"fa\"\n[[instances]]\nname = \"b\"\nfmu = \"fb\"\n\
         [simulation]\nstep = {H:?}\nstop_time = {:?}\nalgorithm = \"{algorithm}\"\n\
         [[phases]]\nname = \"one\"\nuntil = \"a.count >= {SWITCH}\"\n[phases.set]\n{one}\n\
         [[phases]]\nname = \"two\"\nduration = 100.0\n[phases.set]\n\"a.n_in\" = -3\n\"a.b_in\" = false\n\
         [[record]]\nfile = \"r.csv\"\ninterval = {H:?}\n\
         variables = [\"a.count\", \"a.x\", \"a.n_out\", \"a.b_out\", \"a.odd\", \"b.n_out\", \"b.b_out\"]\n",
        fa.display(),
        fb.display(),
        STEPS as f64 * H,
    );
    let p = dir.join("s.toml");
    std::fs::write(&p, s).unwrap();
    p
}

const ONE: &str = "\"a.n_in\" = 7\n\"a.b_in\" = true";

/// What the test FMU's system records at the end of step `k` (row k), as the master writes
/// it: a.count, a.x, a.n_out, a.b_out, a.odd, b.n_out, b.b_out. Gauss–Seidel steps `b` after
/// `a`, so `b.n_in` has `a.count` of the same step; Jacobi one step late.
fn flags_row(k: usize, jacobi: bool) -> Vec<String> {
    let seen = if jacobi { k.saturating_sub(1) } else { k };
    let one = (1..=SWITCH).contains(&k);
    let (n_out, b_out) = match k {
        0 => (0, 0),
        _ if one => (7, 1),
        _ => (-3, 0),
    };
    vec![
        k.to_string(),
        format!("{:?}", k as f64 * 0.5),
        n_out.to_string(),
        b_out.to_string(),
        (k % 2).to_string(),
        seen.to_string(),
        (seen % 2).to_string(),
    ]
}

#[test]
fn integers_and_booleans_are_recorded_connected_and_set_by_phases_in_both_versions() {
    let dir = tmp("types-flags");
    let (two, three) = (flags_fmu(&dir, 2), flags_fmu(&dir, 3));
    for (versions, fa, fb) in [
        ("2", &two, &two),
        ("3", &three, &three),
        ("3+2", &three, &two),
    ] {
        for algorithm in ["gauss-seidel", "jacobi"] {
            let case = format!("FMI {versions}, {algorithm}");
            let out = dir.join(format!("out-{versions}-{algorithm}"));
            let summary = run(&flags_scenario(&dir, fa, fb, algorithm, ONE), &out)
                .unwrap_or_else(|e| panic!("{case}: {e}"));
            // The phase ends at the step its Integer condition first holds.
            let starts: Vec<f64> = summary.phases.iter().map(|(_, t)| *t).collect();
            assert_eq!(starts, [0.0, SWITCH as f64 * H], "{case}");
            let (head, rows) = fields(&out.join("r.csv"));
            assert_eq!(
                head,
                [
                    "time", "a.count", "a.x", "a.n_out", "a.b_out", "a.odd", "b.n_out", "b.b_out"
                ],
                "{case}"
            );
            assert_eq!(rows.len(), STEPS + 1, "{case}");
            for (k, row) in rows.iter().enumerate() {
                assert_eq!(row[0].parse::<f64>().unwrap(), k as f64 * H, "{case}");
                assert_eq!(
                    row[1..],
                    flags_row(k, algorithm == "jacobi"),
                    "{case}, row {k}"
                );
            }
        }
    }
}

/// The first line of the error of running `s.toml` after `edit` of the test FMU's scenario.
fn refused(dir: &Path, fmu: &Path, edit: impl Fn(String) -> String) -> String {
    let p = flags_scenario(dir, fmu, fmu, "gauss-seidel", ONE);
    std::fs::write(&p, edit(std::fs::read_to_string(&p).unwrap())).unwrap();
    run(&p, &dir.join("out")).expect_err("refused")
}

#[test]
fn unlike_types_are_not_connected_and_a_set_point_has_its_variables_type() {
    let dir = tmp("types-refused");
    for version in [2, 3] {
        let fmu = flags_fmu(&dir, version);
        for (from, to, types) in [
            ("a.x", "b.n_in", "'a.x' is Real and 'b.n_in' is Integer"),
            (
                "a.odd",
                "b.n_in",
                "'a.odd' is Boolean and 'b.n_in' is Integer",
            ),
            (
                "a.count",
                "b.b_in",
                "'a.count' is Integer and 'b.b_in' is Boolean",
            ),
        ] {
            let e = refused(&dir, &fmu, |s| {
                s.replace(
                    "\"a.count -> b.n_in\", \"a.odd -> b.b_in\"",
                    &format!("\"{from} -> {to}\""),
                )
            });
            assert_eq!(
                e,
                format!(
                    "scenario {}: connection '{from} -> {to}': {types}, only like types can be connected",
                    dir.join("s.toml").display()
                ),
                "FMI {version}"
            );
        }
        // TOML tells 7 from 7.0 and true from 1: a set-point is of its variable's type, as
        // a parameter is.
        for (value, needle) in [
            (
                "\"a.n_in\" = 7.0",
                "phase 'one': set 'a.n_in' = 7.0 has the wrong type (Integer)",
            ),
            (
                "\"a.b_in\" = 1",
                "phase 'one': set 'a.b_in' = 1 has the wrong type (Boolean)",
            ),
            (
                "\"a.n_in\" = 3000000000",
                "phase 'one': set 'a.n_in' = 3000000000 is beyond an FMI Integer's range",
            ),
            (
                "\"a.n_in\" = \"7\"",
                "is not a finite number, an integer or a boolean",
            ),
            ("\"b.n_in\" = 7", "set 'b.n_in' is a connected input"),
        ] {
            let e = refused(&dir, &fmu, |s| s.replace(ONE, value));
            assert!(e.contains(needle), "FMI {version}: {e} lacks {needle}");
        }
    }
}

/// The metrics of `text` (`[[metrics]]` tables).
fn specs(text: &str) -> Vec<MetricSpec> {
    #[derive(serde::Deserialize)]
    struct File {
        metrics: Vec<MetricSpec>,
    }
    toml::from_str::<File>(text).unwrap().metrics
}

/// Runs `scenario` with `metrics` computed as it steps, recording into `out`.
fn run_with_metrics(
    scenario: &Path,
    out: &Path,
    metrics: &[MetricSpec],
) -> Vec<(String, Option<f64>)> {
    let s = Scenario::load(scenario).unwrap();
    let mut sys = System::build(s, scenario).unwrap();
    let observe = Observe {
        out: Some(out),
        metrics,
        progress: false,
    };
    sys.run_with("test", &observe, &AtomicBool::new(false))
        .unwrap()
        .metrics
}

/// The phases of a run's `phases.csv`.
fn phases(out: &Path) -> Vec<(String, f64)> {
    let (_, rows) = fields(&out.join("phases.csv"));
    rows.iter()
        .map(|r| (r[0].trim_matches('"').to_string(), r[1].parse().unwrap()))
        .collect()
}

#[test]
fn metrics_reduce_integers_and_booleans_and_time_a_status_bit() {
    let dir = tmp("types-metrics");
    let metrics = specs(
        r#"
        [[metrics]]
        name = "count_max"
        max = "a.count"
        [[metrics]]
        name = "b_final"
        final = "b.n_out"
        [[metrics]]
        name = "n_out_min"
        min = ["a.n_out", "b.n_out"]
        [[metrics]]
        name = "odd_steps"
        bit_steps = "a.count"
        bit = 1
        [[metrics]]
        name = "odd_time"
        bit_time = "a.odd"
        bit = 1
        [[metrics]]
        name = "four_time"
        bit_time = "a.count"
        bit = 4
        phase = "two"
        from = 0.5
        to = 2.0
        [[metrics]]
        name = "n_out_two"
        bit_steps = ["a.n_out", "b.b_out"]
        bit = 2
        phase = "one"
        "#,
    );
    for version in [2, 3] {
        let fmu = flags_fmu(&dir, version);
        let out = dir.join(format!("out{version}"));
        let p = flags_scenario(&dir, &fmu, &fmu, "gauss-seidel", ONE);
        let got = run_with_metrics(&p, &out, &metrics);
        // Closed forms over the steps k = 1 … 500 of the system (flags_row).
        let odd = (1..=STEPS).filter(|k| k % 2 == 1).count();
        // Phase "two" from step 100: the window's samples 0.5 … 2.0 s into it, its steps
        // those ending after the first.
        let (lo, hi) = (SWITCH + 50, SWITCH + 200);
        let mut four_time = 0.0;
        for k in lo + 1..=hi {
            if k & 4 != 0 {
                four_time += k as f64 * H - (k - 1) as f64 * H;
            }
        }
        let mut odd_time = 0.0;
        for k in 1..=STEPS {
            if k % 2 == 1 {
                odd_time += k as f64 * H - (k - 1) as f64 * H;
            }
        }
        // In phase "one" (steps 1 … 100) a.n_out is 7 (bit 2 set), b.b_out is 0 or 1.
        let expected = [
            ("count_max", STEPS as f64),
            ("b_final", STEPS as f64),
            ("n_out_min", -3.0),
            ("odd_steps", odd as f64),
            ("odd_time", odd_time),
            ("four_time", four_time),
            ("n_out_two", SWITCH as f64),
        ];
        for ((name, value), (want, x)) in got.iter().zip(expected) {
            assert_eq!(name, want);
            assert_eq!(*value, Some(x), "FMI {version}: {name}");
        }
        assert!((four_time - (lo + 1..=hi).filter(|k| k & 4 != 0).count() as f64 * H).abs() < 1e-9);
        // The same from the recording, bit for bit.
        let (columns, rows) = csv(&out.join("r.csv"));
        let again =
            Metrics::from_recording(&metrics, &phases(&out), &columns, rows.into_iter()).unwrap();
        assert_eq!(again, got, "FMI {version}");
    }
}

#[test]
fn a_status_bit_metric_needs_a_power_of_two_and_an_integer() {
    for (text, needle) in [
        ("bit_time = \"a.n\"", "bit_time needs a bit"),
        (
            "bit_steps = \"a.n\"\nbit = 3",
            "bit = 3 is not a power of two",
        ),
        (
            "bit_steps = \"a.n\"\nbit = 0",
            "bit = 0 is not a power of two",
        ),
        (
            "bit_steps = \"a.n\"\nbit = 2147483648",
            "bit = 2147483648 is not a power of two",
        ),
        ("bit_steps = []\nbit = 1", "bit_steps names no variable"),
        (
            "max = \"a.n\"\nbit = 1",
            "bit belongs to bit_time or bit_steps",
        ),
        ("bit_time = \"a.n\"\nbit = 1\nabs = true", "abs applies"),
        (
            "bit_time = \"a.n\"\nbit_steps = \"a.n\"\nbit = 1",
            "more than one kind",
        ),
    ] {
        let m = specs(&format!("[[metrics]]\nname = \"m\"\n{text}\n"));
        let e = Metrics::new(&m, &[], |_| Ok(0))
            .err()
            .unwrap_or_else(|| panic!("{text}"));
        assert!(
            e.starts_with("metric 'm'") && e.contains(needle),
            "{text}: {e}"
        );
    }
    let m = &specs("[[metrics]]\nname = \"m\"\nbit_time = \"a.x\"\nbit = 1\n")[0];
    let e = m
        .check_type("a.x", Some(cosim::md::Type::Real))
        .unwrap_err();
    assert!(
        e.contains("'a.x' is Real: bit_time and bit_steps watch an Integer"),
        "{e}"
    );
    assert!(m.check_type("a.x", Some(cosim::md::Type::Boolean)).is_ok());
}

/// A sweep file over the test FMU's system: the phase "one" set-points as axes.
#[test]
fn a_sweep_sets_integer_and_boolean_phase_set_points_and_reduces_them() {
    let dir = tmp("types-sweep");
    let fmu = flags_fmu(&dir, 3);
    let scenario = flags_scenario(&dir, &fmu, &fmu, "gauss-seidel", ONE);
    let sweep = dir.join("sweep.toml");
    let write = |values: &str| {
        std::fs::write(
            &sweep,
            format!(
                "scenario = \"{}\"\n\
                 [[axes]]\nname = \"n\"\nphase = \"one\"\nset = [\"a.n_in\"]\nvalues = [{values}]\n\
                 [[axes]]\nname = \"b\"\nphase = \"one\"\nset = [\"a.b_in\"]\nvalues = [true, false]\n\
                 [[metrics]]\nname = \"n_one\"\nmax = \"a.n_out\"\nphase = \"one\"\nfrom = 0.01\n\
                 [[metrics]]\nname = \"b_steps\"\nbit_steps = \"a.b_out\"\nbit = 1\nphase = \"one\"\n",
                scenario.display()
            ),
        )
        .unwrap();
    };
    write("5.0");
    let e = cosim::sweep::Sweep::load(&sweep).err().unwrap().to_string();
    assert!(
        e.contains("axis 'n': value 5.0 does not fit 'a.n_in' (Integer"),
        "{e}"
    );
    write("5, -8");
    let s = cosim::sweep::Sweep::load(&sweep).unwrap();
    let out = dir.join("out");
    cosim::sweep::run_local(&s, &out, 2, false, &AtomicBool::new(false)).unwrap();
    let mut r = ::csv::Reader::from_path(out.join("cases.csv")).unwrap();
    let mut rows: Vec<Vec<String>> = r
        .records()
        .map(|r| r.unwrap().iter().map(String::from).collect())
        .collect();
    rows.sort_by_key(|r| r[0].parse::<usize>().unwrap());
    let got: Vec<&[String]> = rows.iter().map(|r| &r[1..5]).collect();
    // The grid's first axis varies slowest; phase "one" holds steps 1 … 100.
    let want: Vec<Vec<String>> = [(5, true), (5, false), (-8, true), (-8, false)]
        .iter()
        .map(|&(n, b)| {
            let steps = if b { SWITCH } else { 0 };
            vec![
                n.to_string(),
                b.to_string(),
                format!("{:?}", n as f64),
                format!("{:?}", steps as f64),
            ]
        })
        .collect();
    assert_eq!(got, want);
    assert!(rows.iter().all(|r| r[5] == "ok"), "{rows:?}");
}

#[test]
fn ssp_export_carries_integer_and_boolean_connections_and_set_points() {
    let dir = tmp("types-ssp");
    for version in [2, 3] {
        let fmu = flags_fmu(&dir, version);
        let p = flags_scenario(&dir, &fmu, &fmu, "gauss-seidel", ONE);
        let s = Scenario::load(&p).unwrap();
        let mut mds = std::collections::BTreeMap::new();
        for (key, path) in &s.fmus {
            mds.insert(
                key.clone(),
                cosim::fmu::read_model_description(path).unwrap(),
            );
        }
        let ssp = dir.join("s.ssp");
        cosim::ssp::write(&s, &mds, &ssp).unwrap();
        let mut zip = zip::ZipArchive::new(std::fs::File::open(&ssp).unwrap()).unwrap();
        let mut ssd = String::new();
        std::io::Read::read_to_string(&mut zip.by_name("SystemStructure.ssd").unwrap(), &mut ssd)
            .unwrap();
        // Without the indentation.
        let ssd: String = ssd.lines().map(str::trim).collect();
        for needle in [
            r#"startElement="a" startConnector="count" endElement="b" endConnector="n_in""#,
            r#"startElement="a" startConnector="odd" endElement="b" endConnector="b_in""#,
            r#"<ssd:Connector name="n_in" kind="input"><ssc:Integer/>"#,
            r#"<ssd:Connector name="b_in" kind="input"><ssc:Boolean/>"#,
            r#"<ssv:Integer value="7"/>"#,
            r#"<ssv:Boolean value="true"/>"#,
        ] {
            assert!(ssd.contains(needle), "FMI {version}: no {needle} in\n{ssd}");
        }
    }
}

/// The coupled system of `motor` and `car` starting from rest at 153 rad/s for `stop` s,
/// recording every step of `variables` into `r.csv`.
fn from_rest(dir: &Path, motor: &Path, car: &Path, stop: f64, variables: &[&str]) -> PathBuf {
    let mut s = format!("[simulation]\nstep = 1e-4\nstop_time = {stop}\n");
    s += &format!("[[phases]]\nname = \"start\"\nduration = {stop}\n[phases.set]\n");
    for k in 1..=4 {
        s += &format!("\"motor{k}.omega_ref\" = 153.0\n");
    }
    let quoted: Vec<String> = variables.iter().map(|v| format!("\"{v}\"")).collect();
    s += &format!(
        "[[record]]\nfile = \"r.csv\"\ninterval = 1e-4\nvariables = [{}]\n",
        quoted.join(", ")
    );
    system_of(dir, motor, car, &coupling(), &s)
}

/// A start value of the motor's model description.
fn motor_start(motor: &Path, name: &str) -> f64 {
    let md = cosim::fmu::read_model_description(motor).unwrap();
    let v = md.variable(name).unwrap_or_else(|| panic!("no {name}"));
    v.start.as_deref().unwrap().parse().unwrap()
}

/// Motor 1's `status` flag 1, magnetising (torque held at 0), from a recording.
const MAGNETISING: i64 = 1;

#[test]
fn the_drives_status_vector_and_the_mesh_reversals_are_recorded_from_rest_in_both_versions() {
    let dir = tmp("types-drive");
    let variables = [
        "motor1.status",
        "motor2.status",
        "motor3.status",
        "motor4.status",
        "motor1.vector",
        "motor1.limit",
        "car.mesh_reversal",
        "motor1.T_ref",
        "motor1.psi_s",
    ];
    for (version, (motor, car)) in [("2.0", fmus()), ("3.0", fmus3())] {
        let out = dir.join(version);
        run(&from_rest(&dir, &motor, &car, 0.15, &variables), &out)
            .unwrap_or_else(|e| panic!("FMI {version}: {e}"));
        let (head, rows) = fields(&out.join("r.csv"));
        assert_eq!(head[1..], variables, "FMI {version}");
        let int = |row: &[String], c: usize| -> i64 {
            let f = &row[c + 1];
            f.parse().unwrap_or_else(|_| {
                panic!("FMI {version}: {} = '{f}' is not an integer", head[c + 1])
            })
        };
        let real = |row: &[String], c: usize| -> f64 { row[c + 1].parse().unwrap() };
        for row in &rows {
            assert!(
                (0..=7).contains(&int(row, 4)),
                "FMI {version}: vector {row:?}"
            );
            int(row, 5);
            // No excitation of the gears is set: the mesh is not watched.
            assert_eq!(int(row, 6), 0, "FMI {version}: mesh_reversal {row:?}");
        }
        let h = 1e-4;
        for m in 0..4 {
            let set: Vec<bool> = rows.iter().map(|r| int(r, m) & MAGNETISING != 0).collect();
            // A start from rest magnetises from its first step and is done once, for good.
            assert!(
                set[1],
                "FMI {version}: motor{} not magnetising at the start",
                m + 1
            );
            let end = set.iter().skip(1).position(|&s| !s).map(|k| k + 1);
            let end =
                end.unwrap_or_else(|| panic!("FMI {version}: motor{} never magnetised", m + 1));
            assert!(
                set[end..].iter().all(|&s| !s),
                "FMI {version}: motor{} magnetises again",
                m + 1
            );
            if m > 0 {
                continue;
            }
            // While it magnetises the torque reference is held at 0 …
            for (k, row) in rows.iter().enumerate().take(end - 1).skip(1) {
                assert_eq!(real(row, 7), 0.0, "FMI {version}: T_ref at step {k}");
            }
            // … and the stator flux it reached cannot have risen faster than the inverter's
            // largest voltage (an active vector, sqrt(2/3) Vdc in power-invariant
            // coordinates) plus the resistive drop at the current limit allow.
            let rate = (2.0f64 / 3.0).sqrt() * motor_start(&motor, "Vdc")
                + motor_start(&motor, "Rs") * motor_start(&motor, "I_max");
            let psi = real(&rows[end - 1], 8);
            let t_end = (end - 1) as f64 * h;
            assert!(
                psi > 0.0 && t_end >= psi / rate,
                "FMI {version}: {psi} Wb after {t_end} s"
            );
            assert!(t_end < 0.1, "FMI {version}: magnetised after {t_end} s");
        }
    }
}

#[test]
fn a_sweep_times_the_magnetising_bit_as_the_recording_of_the_same_run_shows() {
    let dir = tmp("types-drive-sweep");
    for (version, (motor, car)) in [("2.0", fmus()), ("3.0", fmus3())] {
        let d = dir.join(version);
        std::fs::create_dir_all(&d).unwrap();
        let variables = ["motor1.status", "motor2.status", "motor1.vector"];
        let scenario = from_rest(&d, &motor, &car, 0.1, &variables);
        let sweep = d.join("sweep.toml");
        std::fs::write(
            &sweep,
            format!(
                "scenario = \"{}\"\nrecord = true\n\
                 [[axes]]\nname = \"w\"\nphase = \"start\"\nset = [\"motor1.omega_ref\"]\nvalues = [153.0, 60.0]\n\
                 [[metrics]]\nname = \"t_mag\"\nbit_time = \"motor1.status\"\nbit = 1\n\
                 [[metrics]]\nname = \"n_mag\"\nbit_steps = \"motor1.status\"\nbit = 1\n\
                 [[metrics]]\nname = \"t_mag_any\"\nbit_time = [\"motor1.status\", \"motor2.status\"]\nbit = 1\n\
                 [[metrics]]\nname = \"status_max\"\nmax = \"motor1.status\"\n\
                 [[metrics]]\nname = \"status_end\"\nfinal = \"motor1.status\"\n\
                 [[metrics]]\nname = \"vector_max\"\nmax = \"motor1.vector\"\n",
                scenario.display()
            ),
        )
        .unwrap();
        let s = cosim::sweep::Sweep::load(&sweep).unwrap();
        let out = d.join("out");
        cosim::sweep::run_local(&s, &out, 2, false, &AtomicBool::new(false)).unwrap();
        let mut r = ::csv::Reader::from_path(out.join("cases.csv")).unwrap();
        let rows: Vec<Vec<String>> = r
            .records()
            .map(|r| r.unwrap().iter().map(String::from).collect())
            .collect();
        assert_eq!(rows.len(), 2, "FMI {version}");
        for row in rows {
            let case = &row[0];
            assert_eq!(row[8], "ok", "FMI {version}, case {case}: {}", row[9]);
            let (_, samples) = csv(&out.join("cases").join(case).join("r.csv"));
            // From the recording of every step: a step counts when the flag is set at its end.
            let (mut t_mag, mut n_mag, mut t_any) = (0.0, 0.0, 0.0);
            for w in samples.windows(2) {
                let bit = |c: usize| w[1][c] as i64 & MAGNETISING != 0;
                if bit(1) {
                    t_mag += w[1][0] - w[0][0];
                    n_mag += 1.0;
                }
                if bit(1) || bit(2) {
                    t_any += w[1][0] - w[0][0];
                }
            }
            let status_max = samples.iter().map(|s| s[1]).fold(f64::MIN, f64::max);
            let vector_max = samples.iter().map(|s| s[3]).fold(f64::MIN, f64::max);
            let status_end = samples.last().unwrap()[1];
            let want =
                [t_mag, n_mag, t_any, status_max, status_end, vector_max].map(|x| format!("{x:?}"));
            assert_eq!(row[2..8], want, "FMI {version}, case {case}");
            assert!(
                n_mag > 0.0 && (t_mag - n_mag * 1e-4).abs() < 1e-9,
                "FMI {version}: {t_mag} s"
            );
            assert!(vector_max <= 7.0);
        }
    }
}
