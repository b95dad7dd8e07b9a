//! The master against hostile input (issue 9): scenarios that would write outside their
//! folder, destroy earlier results, run silently wrong or break references; a concurrent
//! run into the same folder; model descriptions and FMUs that lie (a huge or a shared value
//! reference, no instance, invalid statuses) (the report's hostile recordings are in
//! `paper/tests/cli.rs`);
//! a closed standard output. Every input is written into a scratch folder removed
//! afterwards.

// Each test file uses some of the shared helpers.
#[allow(dead_code)]
mod common;

use common::{c_fmu, coupling, csv, fmus, repack, run, scenario, tmp, wait_for};
use cosim::fmu::Fmu;
use cosim::scenario::Scenario;
use std::os::fd::{FromRawFd, OwnedFd};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const COSIM: &str = env!("CARGO_BIN_EXE_cosim");

/// A 10 ms run recording `car.v` every millisecond into r.csv.
const SHORT: &str = "[simulation]\nstep = 1e-4\nstop_time = 0.01\n[[record]]\nfile = \"r.csv\"\ninterval = 1e-3\nvariables = [\"car.v\"]\n";

/// The error of loading the scenario `body` (paper-cycle instances, no connections).
fn refused(dir: &Path, body: &str) -> String {
    let p = scenario(dir, body, "");
    Scenario::load(&p).expect_err(body).to_string()
}

/// The names in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// `cosim ARGS` with a deadline: a run still going after it is killed and fails the test.
fn cosim_within(args: &[&str], deadline: Duration) -> Output {
    let mut child = Command::new(COSIM)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > deadline {
            child.kill().unwrap();
            panic!("cosim {args:?} still running after {deadline:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    child.wait_with_output().unwrap()
}

/// A failed command's single line of standard error.
fn one_line_failure(out: &Output) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    stderr
}

#[test]
fn record_files_must_be_plain_names_in_the_output_folder() {
    let dir = tmp("escape");
    let out = dir.join("out");
    let outside = std::env::temp_dir().join(format!("cosim-escape-{}.csv", std::process::id()));
    let absolute = outside.display().to_string();
    for file in [
        "../x.csv",
        absolute.as_str(),
        "sub/x.csv",
        "./x.csv",
        "x.csv/",
        ".hidden.csv",
        "..",
        "",
    ] {
        let body = SHORT.replace("\"r.csv\"", &format!("{file:?}"));
        let p = scenario(&dir, &body, &coupling());
        let e = run(&p, &out).unwrap_err();
        assert!(
            e.contains(&format!("record file '{file}' must be a plain file name")),
            "{file}: {e}"
        );
    }
    assert!(!dir.join("x.csv").exists() && !outside.exists() && !out.exists());
}

#[test]
fn a_bad_scenario_leaves_earlier_results_untouched() {
    let dir = tmp("keep");
    let out = dir.join("out");
    run(&scenario(&dir, SHORT, &coupling()), &out).unwrap();
    let files = ["parameters.csv", "phases.csv", "r.csv", "run.csv"];
    // No temporary file or lock is left behind.
    assert_eq!(listing(&out), files);
    let contents = || -> Vec<Vec<u8>> {
        files
            .iter()
            .map(|f| std::fs::read(out.join(f)).unwrap())
            .collect()
    };
    let earlier = contents();
    assert_eq!(csv(&out.join("r.csv")).1.len(), 11);
    for (bad, needle) in [
        (
            "[[phases]]\nname = \"p\"\nuntil = \"car.vv >= 1\"\n",
            "has no variable 'vv'",
        ),
        (
            "[[phases]]\nname = \"p\"\nduration = 0.01\n[phases.set]\n\"car.T_m9\" = 1.0\n",
            "has no variable 'T_m9'",
        ),
        (
            "[[record]]\nfile = \"s.csv\"\ninterval = 1e-3\nvariables = [\"car.vv\"]\n",
            "has no variable 'vv'",
        ),
    ] {
        let p = scenario(&dir, &format!("{SHORT}{bad}"), &coupling());
        let e = run(&p, &out).unwrap_err();
        assert!(e.contains(needle), "{e}");
        assert_eq!(listing(&out), files, "after {e}");
        assert!(contents() == earlier, "{e} changed the earlier results");
    }
}

#[test]
fn duplicate_and_reserved_record_files_are_refused() {
    let dir = tmp("reserved");
    let record = |file: &str| {
        format!("[[record]]\nfile = \"{file}\"\ninterval = 1e-3\nvariables = [\"car.v\"]\n")
    };
    let sim = "[simulation]\nstep = 1e-4\nstop_time = 0.01\n";
    for (records, needle) in [
        (
            record("a.csv") + &record("a.csv"),
            "record file 'a.csv' is named twice",
        ),
        (record("phases.csv"), "record file 'phases.csv' is reserved"),
        (record("run.csv"), "record file 'run.csv' is reserved"),
    ] {
        let e = refused(&dir, &format!("{sim}{records}"));
        assert!(e.contains(needle), "{e}");
    }
}

#[test]
fn a_second_run_into_a_held_output_folder_fails_and_the_first_replaces_files_whole() {
    let dir = tmp("lock");
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("r.csv"), "earlier\n").unwrap();
    let p = scenario(&dir, &SHORT.replace("0.01", "60.0"), &coupling());
    let simulate = || {
        let mut c = Command::new(COSIM);
        c.arg("simulate")
            .arg(&p)
            .arg("--output-dir")
            .arg(&out)
            .stdout(Stdio::null())
            .stderr(Stdio::piped());
        c
    };
    let first = simulate().spawn().unwrap();
    let lock = out.join(cosim::output::LOCK);
    wait_for(&lock);
    let second = simulate().output().unwrap();
    let e = one_line_failure(&second);
    assert!(
        e.contains(&format!("{} is in use by another cosim run", out.display())),
        "{e}"
    );
    // While the first run records, the earlier file stands: it is replaced when complete.
    assert_eq!(
        std::fs::read_to_string(out.join("r.csv")).unwrap(),
        "earlier\n"
    );
    // SAFETY: signalling our own child process.
    assert_eq!(
        unsafe { libc::kill(first.id() as libc::pid_t, libc::SIGINT) },
        0
    );
    let first = first.wait_with_output().unwrap();
    assert!(one_line_failure(&first).contains("interrupted at t = "));
    assert!(!lock.exists(), "the lock file is left behind");
    assert_eq!(
        listing(&out),
        ["parameters.csv", "phases.csv", "r.csv", "run.csv"]
    );
    assert!(csv(&out.join("r.csv")).1.len() > 1);
}

/// The MotorCar's model description with variable `name`'s value reference set to `vr`.
fn with_value_reference(md: &str, name: &str, vr: &str) -> String {
    let key = format!("name=\"{name}\" valueReference=\"");
    let start = md.find(&key).unwrap() + key.len();
    let end = start + md[start..].find('"').unwrap();
    format!("{}{vr}{}", &md[..start], &md[end..])
}

/// Variable `name`'s value reference in the model description.
fn value_reference<'a>(md: &'a str, name: &str) -> &'a str {
    let key = format!("name=\"{name}\" valueReference=\"");
    let start = md.find(&key).unwrap() + key.len();
    &md[start..start + md[start..].find('"').unwrap()]
}

/// A scenario of one instance `m` of `fmu`, without phases, into `dir/s.toml`.
fn single(dir: &Path, fmu: &Path, body: &str) -> PathBuf {
    let p = dir.join("s.toml");
    let text = format!(
        "[fmus]\nf = \"{}\"\n[[instances]]\nname = \"m\"\nfmu = \"f\"\n{body}",
        fmu.display()
    );
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_huge_value_reference_does_not_size_the_cache() {
    let dir = tmp("huge-vr");
    let (_, car) = fmus();
    let fmu = dir.join("car.fmu");
    // An output the run does not read: its reference used to size the cache (32 GB).
    repack(&car, &fmu, |md| {
        with_value_reference(&md, "E_mech", "4294967295")
    });
    let body = SHORT.replace("car.v", "m.v");
    run(&single(&dir, &fmu, &body), &dir.join("out")).unwrap();
    let (head, rows) = csv(&dir.join("out/r.csv"));
    assert_eq!((head[1].as_str(), rows.len()), ("m.v", 11));
    assert!(
        rows.iter().all(|r| r[1].abs() < 1e-3),
        "the car stays at rest"
    );
}

#[test]
fn value_references_shared_within_a_type_are_aliases_unless_their_starts_differ() {
    let dir = tmp("shared-vr");
    let (_, car) = fmus();
    // Two outputs on one value reference: an FMI 2.0 alias, honoured.
    let alias = dir.join("alias.fmu");
    let mut v = String::new();
    repack(&car, &alias, |md| {
        v = value_reference(&md, "v").to_string();
        with_value_reference(&md, "E_mech", &v)
    });
    let fmu = Fmu::load(&alias).unwrap();
    let (a, b) = (
        fmu.md().variable("v").unwrap(),
        fmu.md().variable("E_mech").unwrap(),
    );
    assert_eq!(a.value_reference, b.value_reference);
    // Two parameters with different defaults on one value reference: refused.
    let clash = dir.join("clash.fmu");
    let mut m_c = String::new();
    repack(&car, &clash, |md| {
        m_c = value_reference(&md, "m_c").to_string();
        with_value_reference(&md, "m_f", &m_c)
    });
    let e = Fmu::load(&clash).err().unwrap().to_string();
    assert!(
        e.contains(&format!(
            "aliases 'm_c' and 'm_f' (the Real valueReference {m_c}) declare different start values"
        )),
        "{e}"
    );
}

/// A C FMU whose instance `refused` is not created (a NULL instance, with a logged reason),
/// whose fmi2FreeInstance aborts the process when handed NULL, and whose fmi2DoStep returns
/// the status set in its Integer parameter `step_status`, logging with printf arguments:
/// a 1 kB warning on each step with status 1, the reason of an error (3). Its Integer and
/// Real variables share value reference 0, as FMI allows across types.
const MOCK_C: &str = r#"
#include <stdlib.h>
#include <string.h>
typedef void (*logger_t)(void *, const char *, int, const char *, const char *, ...);
typedef struct { logger_t logger; void *allocate, *free, *step_finished, *env; } callbacks_t;
typedef struct { int step_status; logger_t logger; void *env; } mock_t;
const char *fmi2GetTypesPlatform(void) { return "default"; }
const char *fmi2GetVersion(void) { return "2.0"; }
void *fmi2Instantiate(const char *name, int type, const char *guid, const char *res,
                      const callbacks_t *f, int visible, int logging) {
    if (strcmp(name, "refused") == 0) {
        f->logger(f->env, name, 3, "logError", "mock refuses this instance");
        return NULL;
    }
    mock_t *m = calloc(1, sizeof(mock_t));
    m->logger = f->logger;
    m->env = f->env;
    return m;
}
void fmi2FreeInstance(void *c) {
    if (c == NULL) abort();
    free(c);
}
int fmi2SetInteger(void *c, const unsigned *vr, size_t n, const int *v) {
    for (size_t i = 0; i < n; i++) if (vr[i] == 0) ((mock_t *)c)->step_status = v[i];
    return 0;
}
int fmi2GetReal(void *c, const unsigned *vr, size_t n, double *v) {
    for (size_t i = 0; i < n; i++) v[i] = 1.0;
    return 0;
}
int fmi2DoStep(void *c, double t, double h, int no_prior) {
    mock_t *m = c;
    char kb[1024];
    memset(kb, 'w', sizeof kb - 1);
    kb[sizeof kb - 1] = 0;
    if (m->step_status == 1) m->logger(m->env, "m", 1, "logWarning", "%s", kb);
    if (m->step_status == 3)
        m->logger(m->env, "m", 3, "logError", "%s at t = %g s (%d%%)", "the mock fails", t, 100);
    return m->step_status;
}
"#;

const MOCK_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Mock" guid="{mock}">
  <CoSimulation modelIdentifier="Mock"/>
  <ModelVariables>
    <ScalarVariable name="step_status" valueReference="0" causality="parameter" variability="fixed"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="0" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
"#;

/// [`MOCK_C`] built with the C compiler and packed as `dir/Mock.fmu`.
fn mock_fmu(dir: &Path) -> PathBuf {
    c_fmu(dir, "Mock", MOCK_C, MOCK_XML)
}

#[test]
fn an_instance_the_fmu_does_not_create_is_not_freed() {
    let dir = tmp("null-instance");
    let fmu = mock_fmu(&dir);
    let body = "[simulation]\nstep = 0.1\nstop_time = 1.0\n";
    let p = single(&dir, &fmu, body);
    std::fs::write(
        &p,
        std::fs::read_to_string(&p)
            .unwrap()
            .replace("name = \"m\"", "name = \"refused\""),
    )
    .unwrap();
    // fmi2FreeInstance(NULL) would abort the process (a signal, no exit code).
    let out = cosim_within(
        &[
            "simulate",
            p.to_str().unwrap(),
            "--output-dir",
            dir.join("out").to_str().unwrap(),
        ],
        Duration::from_secs(60),
    );
    let e = one_line_failure(&out);
    assert!(
        e.contains(
            "refused: fmi2Instantiate returned NULL: [error] [logError] mock refuses this instance"
        ),
        "{e}"
    );
}

#[test]
fn a_step_status_other_than_ok_or_warning_is_a_failure() {
    let dir = tmp("statuses");
    let fmu = mock_fmu(&dir);
    for (status, outcome) in [
        (0, None),
        (1, None),
        (2, Some("fmi2Discard")),
        // The FMU's reason, its printf arguments expanded.
        (
            3,
            Some("fmi2Error: [error] [logError] the mock fails at t = 0 s (100%)"),
        ),
        (5, Some("fmi2Pending")),
        (-1, Some("an invalid status -1")),
        (7, Some("an invalid status 7")),
    ] {
        let body = format!(
            "parameters = {{ step_status = {status} }}\n[simulation]\nstep = 0.1\nstop_time = 1.0\n[[record]]\nfile = \"r.csv\"\ninterval = 0.1\nvariables = [\"m.y\"]\n"
        );
        let r = run(&single(&dir, &fmu, &body), &dir.join("out"));
        match outcome {
            None => assert_eq!(r.unwrap().simulated, 1.0, "status {status}"),
            Some(name) => {
                let e = r
                    .err()
                    .unwrap_or_else(|| panic!("status {status} taken as success"));
                assert_eq!(e, format!("m: fmi2DoStep returned {name}"));
            }
        }
    }
}

/// Runs `cosim ARGS` to its end; its exit status and its own peak resident size, bytes.
// The child is reaped by wait4, which also gives its resource usage.
#[allow(clippy::zombie_processes)]
fn peak_rss(args: &[&str]) -> (i32, u64) {
    let child = Command::new(COSIM)
        .args(args)
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let (mut status, mut usage) = (0, unsafe { std::mem::zeroed::<libc::rusage>() });
    // SAFETY: our child's pid, valid out-pointers.
    let pid = unsafe { libc::wait4(child.id() as libc::pid_t, &mut status, 0, &mut usage) };
    assert_eq!(pid, child.id() as libc::pid_t);
    (status, usage.ru_maxrss as u64 * 1024)
}

#[test]
fn an_fmu_that_logs_every_step_does_not_grow_the_master() {
    // 100 000 steps with a 1 kB warning each: 100 MB if the master kept every message. The
    // bound is against the same run without the messages (the master's own size, about
    // 40 MB, moves with the build and the machine).
    let dir = tmp("chatty");
    let fmu = mock_fmu(&dir);
    let rss = |step_status: i32, out: &Path| {
        let body = format!(
            "parameters = {{ step_status = {step_status} }}\n[simulation]\nstep = 1e-3\nstop_time = 100.0\n"
        );
        let p = single(&dir, &fmu, &body);
        let (status, rss) = peak_rss(&[
            "simulate",
            p.to_str().unwrap(),
            "--output-dir",
            out.to_str().unwrap(),
        ]);
        assert_eq!(status, 0);
        rss
    };
    let quiet = rss(0, &dir.join("quiet"));
    let out = dir.join("out");
    let chatty = rss(1, &out);
    assert!(
        chatty < quiet + (16 << 20),
        "peak RSS {} MB logging, {} MB quiet",
        chatty >> 20,
        quiet >> 20
    );
    // Every message is in the log file.
    let log = std::fs::read_to_string(out.join(cosim::output::LOG)).unwrap();
    assert_eq!(log.lines().count(), 100_000);
}

#[test]
fn scenario_numbers_that_would_run_silently_wrong_are_refused() {
    let dir = tmp("nonsense");
    let sim = "[simulation]\nstep = 1e-4\nstop_time = 1.0\n";
    let record = |interval: &str| {
        format!(
            "{sim}[[record]]\nfile = \"r.csv\"\ninterval = {interval}\nvariables = [\"car.v\"]\n"
        )
    };
    let phase = |fields: &str| format!("{sim}[[phases]]\nname = \"p\"\n{fields}\n");
    for (body, needle) in [
        (
            record("nan"),
            "record 'r.csv': interval = NaN must be > 0 and finite",
        ),
        (
            record("inf"),
            "record 'r.csv': interval = inf must be > 0 and finite",
        ),
        (
            record("0.0"),
            "record 'r.csv': interval = 0 must be > 0 and finite",
        ),
        (
            record("1e300"),
            "record 'r.csv': interval 1e300 s is longer than the run (stop_time 1 s)",
        ),
        (
            record("1.5e-4"),
            "record 'r.csv': interval 0.00015 is not a multiple of the step 0.0001",
        ),
        (
            phase("duration = nan"),
            "phase 'p': duration = NaN must be finite and at least the step (0.0001 s)",
        ),
        (
            phase("duration = 0.0"),
            "phase 'p': duration = 0 must be finite",
        ),
        (
            phase("duration = -1.0"),
            "phase 'p': duration = -1 must be finite",
        ),
        (
            phase("duration = inf"),
            "phase 'p': duration = inf must be finite",
        ),
        (
            phase("until = \"car.v >= nan\""),
            "phase 'p': condition 'car.v >= nan': NaN is not a finite number",
        ),
        (
            phase("until = \"car.v < -inf\""),
            "condition 'car.v < -inf': -inf is not a finite number",
        ),
        (
            phase("until = \"car.v >= 1\"\ntimeout = nan"),
            "phase 'p': timeout = NaN must be finite",
        ),
        (
            phase("duration = 1.0\ntimeout = 2.0"),
            "phase 'p': timeout needs an until condition",
        ),
        (
            phase("duration = 1.0\nuntil = \"car.v >= 1\""),
            "phase 'p' has both a duration and an until condition",
        ),
        (
            phase("duration = 1.0\n[phases.set]\n\"car.T_m1\" = nan"),
            "phase 'p': set 'car.T_m1' = NaN is not a finite number",
        ),
        (
            "[simulation]\nstep = 1e-4\nstop_time = nan\n".to_string(),
            "simulation.stop_time = NaN must be > 0 and finite",
        ),
    ] {
        let e = refused(&dir, &body);
        assert!(e.contains(needle), "{e} lacks {needle}");
    }
}

#[test]
fn instance_names_that_break_references_or_headers_are_refused() {
    let dir = tmp("names");
    for (name, needle) in [
        ("mo.tor", "instance name \"mo.tor\" contains '.'"),
        ("a\\\"b", "instance name \"a\\\"b\" contains '\"'"),
        ("a,b", "instance name \"a,b\" contains ','"),
        ("a\\nb", "instance name \"a\\nb\" contains '\\n'"),
        ("a>=b", "contains '>'"),
        (
            " car",
            "instance name \" car\" is empty or starts or ends with a space",
        ),
        ("", "instance name \"\" is empty"),
    ] {
        let p = scenario(&dir, "[simulation]\nstep = 1e-4\nstop_time = 1.0\n", "");
        let text = std::fs::read_to_string(&p)
            .unwrap()
            .replace("name = \"motor1\"", &format!("name = \"{name}\""));
        std::fs::write(&p, text).unwrap();
        let e = Scenario::load(&p).err().unwrap().to_string();
        assert!(e.contains(needle), "{name}: {e} lacks {needle}");
        assert_eq!(e.lines().count(), 1, "{e}");
    }
}

/// A pipe whose reader has gone: every write to it fails with EPIPE.
fn closed_pipe() -> Stdio {
    let mut fds = [0; 2];
    // SAFETY: pipe2 fills two descriptors this test owns; the read end is closed at once.
    unsafe {
        assert_eq!(libc::pipe2(fds.as_mut_ptr(), libc::O_CLOEXEC), 0);
        libc::close(fds[0]);
        Stdio::from(OwnedFd::from_raw_fd(fds[1]))
    }
}

#[test]
fn a_closed_standard_output_neither_panics_nor_loses_files() {
    let dir = tmp("pipe");
    let (_, car) = fmus();
    let out = Command::new(COSIM)
        .arg("info")
        .arg(&car)
        .stdout(closed_pipe())
        .output()
        .unwrap();
    assert!(out.status.success() && out.stderr.is_empty(), "{out:?}");
    let p = scenario(&dir, SHORT, &coupling());
    let out_dir = dir.join("out");
    let out = Command::new(COSIM)
        .arg("simulate")
        .arg(&p)
        .arg("--output-dir")
        .arg(&out_dir)
        .stdout(closed_pipe())
        .output()
        .unwrap();
    assert!(out.status.success() && out.stderr.is_empty(), "{out:?}");
    assert_eq!(
        listing(&out_dir),
        ["parameters.csv", "phases.csv", "r.csv", "run.csv"]
    );
}

#[test]
fn co_simulation_flags_are_honoured_and_integers_beyond_i32_named() {
    let dir = tmp("flags");
    let (_, car) = fmus();
    let flag = |md: String, name: &str| {
        md.replace(&format!("{name}=\"false\""), &format!("{name}=\"true\""))
    };
    // An FMU that needs its exporting tool cannot run here.
    let tool = dir.join("tool.fmu");
    repack(&car, &tool, |md| flag(md, "needsExecutionTool"));
    let e = Fmu::load(&tool).err().unwrap().to_string();
    assert!(e.contains("needsExecutionTool"), "{e}");
    // One instance per process: a second one is refused before it is made.
    let once = dir.join("once.fmu");
    repack(&car, &once, |md| {
        flag(md, "canBeInstantiatedOnlyOncePerProcess")
    });
    let body = format!(
        "[fmus]\nf = \"{}\"\n[[instances]]\nname = \"a\"\nfmu = \"f\"\n[[instances]]\nname = \"b\"\nfmu = \"f\"\n[simulation]\nstep = 1e-4\nstop_time = 1e-3\n",
        once.display()
    );
    let p = dir.join("once.toml");
    std::fs::write(&p, body).unwrap();
    let e = run(&p, &dir.join("out")).unwrap_err();
    assert!(
        e.contains("instance 'b'") && e.contains("canBeInstantiatedOnlyOncePerProcess"),
        "{e}"
    );
    // An integer beyond i32 is named as such, not as a wrong type.
    let p = single(
        &dir,
        &car,
        "parameters = { adhesion = 9223372036854775807 }\n[simulation]\nstep = 1e-4\nstop_time = 1e-3\n",
    );
    let e = run(&p, &dir.join("out")).unwrap_err();
    assert!(e.contains("beyond an FMI Integer's range"), "{e}");
}
