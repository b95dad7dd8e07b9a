//! The master on the project's FMUs (built by `scripts/build-fmus`, which `scripts/test`
//! runs before; the tests build them if missing): import, bad input named by its culprit,
//! a short coupled run against Newton's law, Gauss–Seidel against Jacobi.

use cosim::fmu::{Fmu, TempDir};
use cosim::master::System;
use cosim::scenario::Scenario;
use std::path::{Path, PathBuf};
use std::sync::Once;
use std::sync::atomic::AtomicBool;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn fmus() -> (PathBuf, PathBuf) {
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

/// A scratch folder for one test, removed when the test ends.
fn tmp(name: &str) -> TempDir {
    let d = std::env::temp_dir().join(format!("cosim-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    TempDir(d)
}

/// The paper-cycle system with the given simulation and phase sections.
fn scenario(dir: &Path, body: &str, connections: &str) -> PathBuf {
    let (motor, car) = fmus();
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

fn coupling() -> String {
    (1..=4)
        .map(|k| format!("\"motor{k}.T_e -> car.T_m{k}\", \"car.omega_m{k} -> motor{k}.omega_m\""))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A simulation section (with `algorithm`, if any) and one traction phase of `stop` seconds
/// with the paper's 153 rad/s reference for all four motors, step 1e-4 s.
fn traction(algorithm: &str, stop: f64) -> String {
    let set: String = (1..=4)
        .map(|k| format!("\"motor{k}.omega_ref\" = 153.0\n"))
        .collect();
    format!(
        "[simulation]\nstep = 1e-4\nalgorithm = \"{algorithm}\"\nstop_time = {stop}\n\
         [[phases]]\nname = \"traction\"\nduration = {stop}\n[phases.set]\n{set}"
    )
}

fn run(path: &Path, out: &Path) -> Result<cosim::master::Summary, String> {
    let s = Scenario::load(path).map_err(|e| e.to_string())?;
    let mut sys = System::build(s, path).map_err(|e| e.to_string())?;
    sys.run("test", out, &AtomicBool::new(false))
        .map_err(|e| e.to_string())
}

fn csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let head = lines
        .next()
        .unwrap()
        .split(',')
        .map(|s| s.trim_matches('"').to_string())
        .collect();
    (
        head,
        lines
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect(),
    )
}

#[test]
fn imports_our_fmus_like_any_tool() {
    let (motor, car) = fmus();
    let m = Fmu::load(&motor).unwrap();
    assert_eq!(m.md().cs_model_identifier.as_deref(), Some("TractionMotor"));
    assert!(m.md().variable("T_e").is_some() && m.md().variable("omega_m").is_some());
    let c = Fmu::load(&car).unwrap();
    assert_eq!(
        c.md()
            .variables
            .iter()
            .filter(|v| v.causality == "input")
            .count(),
        4
    );
}

#[test]
fn bad_input_names_the_culprit() {
    let dir = tmp("bad");
    let missing = Fmu::load(Path::new("/nonexistent/X.fmu"))
        .err()
        .unwrap()
        .to_string();
    assert!(
        missing.contains("/nonexistent/X.fmu") && missing.contains("no such file"),
        "{missing}"
    );
    let not_zip = dir.join("bad.fmu");
    std::fs::write(&not_zip, "not a zip").unwrap();
    assert!(
        Fmu::load(&not_zip)
            .err()
            .unwrap()
            .to_string()
            .contains("not a zip archive")
    );
    let sim = "[simulation]\nstep = 1e-4\nstop_time = 0.01\n";
    for (conn, needle) in [
        ("\"motor1.T_e -> car.T_m9\"", "has no variable 'T_m9'"),
        ("\"motor7.T_e -> car.T_m1\"", "unknown instance 'motor7'"),
        (
            "\"car.T_m1 -> motor1.omega_m\"",
            "'car.T_m1' has causality input, expected output",
        ),
        (
            "\"motor1.T_e -> car.v\"",
            "'car.v' has causality output, expected input",
        ),
        ("\"motor1.vector -> car.T_m1\"", "only Real variables"),
        ("\"motor1.T_e car.T_m1\"", "needs 'a.x -> b.y'"),
    ] {
        let p = scenario(&dir, sim, conn);
        let e = run(&p, &dir).err().unwrap();
        assert!(e.contains(needle), "{e} lacks {needle}");
    }
    let p = scenario(
        &dir,
        "[simulation]\nstep = 1e-4\nstop_time = 0.01\norder = [\"motor1\", \"motor1\", \"motor2\", \"motor3\", \"car\"]\n",
        "",
    );
    let e = run(&p, &dir).err().unwrap();
    assert!(e.contains("simulation.order names 'motor1' twice"), "{e}");
    let p = scenario(&dir, "[simulation]\nstep = -1\nstop_time = 1\n", "");
    assert!(
        run(&p, &dir)
            .err()
            .unwrap()
            .contains("simulation.step = -1 must be > 0")
    );
    std::fs::write(dir.join("s.toml"), "[fmus\n").unwrap();
    assert!(
        run(&dir.join("s.toml"), &dir)
            .err()
            .unwrap()
            .contains("TOML parse error")
    );
    // A parameter the FMU refuses: the FMU's own message reaches the user.
    let body = "[simulation]\nstep = 1e-4\nstop_time = 0.01\n";
    let p = scenario(&dir, body, "");
    let text = std::fs::read_to_string(&p).unwrap().replace(
        "name = \"car\"\nfmu = \"car\"\n",
        "name = \"car\"\nfmu = \"car\"\nparameters = { m_c = -1.0 }\n",
    );
    std::fs::write(&p, text).unwrap();
    let e = run(&p, &dir).err().unwrap();
    assert!(
        e.contains("car: fmi2ExitInitializationMode returned fmi2Error")
            && e.contains("'m_c' = -1"),
        "{e}"
    );
}

#[test]
fn an_fmu_that_is_not_co_simulation_or_fails_a_step_is_named() {
    let dir = tmp("notcs");
    // A model-exchange-only FMU (the MotorCar's description without its CoSimulation element).
    let (_, car) = fmus();
    let md = {
        let mut z = zip::ZipArchive::new(std::fs::File::open(&car).unwrap()).unwrap();
        let mut s = String::new();
        std::io::Read::read_to_string(&mut z.by_name("modelDescription.xml").unwrap(), &mut s)
            .unwrap();
        s
    };
    let start = md.find("<CoSimulation").unwrap();
    let end = start + md[start..].find("/>").unwrap() + 2;
    let me = format!(
        "{}<ModelExchange modelIdentifier=\"MotorCar\"/>{}",
        &md[..start],
        &md[end..]
    );
    let path = dir.join("me.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    z.start_file(
        "modelDescription.xml",
        zip::write::SimpleFileOptions::default(),
    )
    .unwrap();
    std::io::Write::write_all(&mut z, me.as_bytes()).unwrap();
    z.finish().unwrap();
    let e = Fmu::load(&path).err().unwrap().to_string();
    assert!(e.contains("not a Co-Simulation FMU"), "{e}");
    // A step that fails: an internal step far beyond the car's stability limit.
    let body = "[simulation]\nstep = 1e-2\nstop_time = 2.0\n";
    let p = scenario(&dir, body, &coupling());
    let text = std::fs::read_to_string(&p).unwrap().replace(
        "name = \"car\"\nfmu = \"car\"\n",
        "name = \"car\"\nfmu = \"car\"\nparameters = { h_int = 1e-3 }\n",
    );
    std::fs::write(&p, text).unwrap();
    let e = run(&p, &dir).err().unwrap();
    assert!(
        e.contains("car: fmi2DoStep returned fmi2Error") && e.contains("diverged"),
        "{e}"
    );
}

#[test]
fn a_failing_phase_keeps_what_was_recorded() {
    let dir = tmp("timeout");
    let body = "[simulation]\nstep = 1e-4\nstop_time = 1.0\n[[phases]]\nname = \"never\"\nuntil = \"car.v >= 100\"\ntimeout = 0.05\n[[record]]\nfile = \"r.csv\"\ninterval = 1e-3\nvariables = [\"car.v\"]\n";
    let p = scenario(&dir, body, &coupling());
    let e = run(&p, &dir).err().unwrap();
    assert!(
        e.contains("phase 'never': 'car.v >= 100' not reached within 0.05 s"),
        "{e}"
    );
    let (_, rows) = csv(&dir.join("r.csv"));
    assert!(rows.len() >= 50, "{} rows kept", rows.len());
}

#[test]
fn short_traction_run_follows_newton_and_shares_the_load() {
    let dir = tmp("traction");
    let body = format!(
        "{}[[record]]\nfile = \"r.csv\"\ninterval = 1e-3\nvariables = [\"car.v\", \"motor1.T_e_avg\", \"motor2.T_e_avg\", \"motor3.T_e_avg\", \"motor4.T_e_avg\", \"car.F_res\"]\n",
        traction("gauss-seidel", 2.0)
    );
    let p = scenario(&dir, &body, &coupling());
    let sum = run(&p, &dir).unwrap();
    // The in-FMU time estimated from the timed steps is most of the wall time and not more.
    assert!(
        sum.in_fmus > 0.5 * sum.wall && sum.in_fmus < sum.wall,
        "in FMUs {} s of {} s",
        sum.in_fmus,
        sum.wall
    );
    let (head, rows) = csv(&dir.join("r.csv"));
    assert_eq!(head[0], "time");
    let window: Vec<&Vec<f64>> = rows.iter().filter(|r| r[0] > 0.5).collect();
    let mean = |k: usize| window.iter().map(|r| r[k]).sum::<f64>() / window.len() as f64;
    let torques: Vec<f64> = (2..=5).map(mean).collect();
    for t in &torques {
        assert!(
            (t - torques[0]).abs() < 0.02 * torques[0],
            "motors share the load: {torques:?}"
        );
    }
    // Newton with the rotating inertia, from the car's parameters (vehicle-model.md §11).
    let (i, r0) = (69.0 / 29.0, 0.43);
    let force: f64 = torques.iter().map(|t| t * i / r0).sum();
    let m_rot = 4.0 * (150.0 + 3.0 + i * i * (0.15 + 2.5)) / (r0 * r0);
    let expected = (force - mean(6)) / (55_940.0 + m_rot);
    let (first, last) = (window[0], window[window.len() - 1]);
    let a = (last[1] - first[1]) / (last[0] - first[0]);
    assert!(
        (a - expected).abs() < 0.01 * expected,
        "a = {a}, expected {expected}"
    );
    assert!(rows.iter().all(|r| r.iter().all(|x| x.is_finite())));
}

#[test]
fn gauss_seidel_and_jacobi_agree_to_the_coupling_delay() {
    let dir = tmp("algorithms");
    let mut v = Vec::new();
    for alg in ["gauss-seidel", "jacobi"] {
        let body = format!(
            "{}[[record]]\nfile = \"{alg}.csv\"\ninterval = 0.5\nvariables = [\"car.v\"]\n",
            traction(alg, 0.5)
        );
        let p = scenario(&dir, &body, &coupling());
        run(&p, &dir).unwrap();
        let (_, rows) = csv(&dir.join(format!("{alg}.csv")));
        v.push(rows.last().unwrap()[1]);
    }
    assert!((v[0] - v[1]).abs() < 1e-3 * v[0], "{v:?}");
}

#[test]
fn lines_command_finds_a_recorded_tone_and_names_a_missing_file() {
    let dir = tmp("lines");
    let mut text = String::from("\"time\",\"a.tone\",\"a.noise\"\n");
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    for k in 0..30_000 {
        let noise = (cosim::analysis::xorshift64(&mut s) >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        let t = k as f64 * 1e-4;
        let tone = 0.5 * (2.0 * std::f64::consts::PI * 706.0 * t).sin() + noise;
        text += &format!("{t},{tone},{noise}\n");
    }
    let csv = dir.join("x.csv");
    std::fs::write(&csv, text).unwrap();
    let cosim = env!("CARGO_BIN_EXE_cosim");
    let out = std::process::Command::new(cosim)
        .args(["lines", csv.to_str().unwrap(), "--from", "0.5", "706"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let stdout = String::from_utf8_lossy(&out.stdout);
    let ratio = |col: &str| -> f64 {
        let l = stdout.lines().find(|l| l.starts_with(col)).unwrap();
        l.split_whitespace()
            .last()
            .unwrap()
            .trim_end_matches('x')
            .parse()
            .unwrap()
    };
    assert!(ratio("a.tone") > 10.0 && ratio("a.noise") < 2.0, "{stdout}");
    let out = std::process::Command::new(cosim)
        .args(["lines", "/nonexistent.csv", "--from", "0", "706"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && stderr.contains("/nonexistent.csv"),
        "{stderr}"
    );
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
}

#[test]
fn simulate_takes_stop_time_and_parameter_overrides_from_the_command_line() {
    let dir = tmp("cli");
    let body = "[simulation]\nstep = 1e-4\nstop_time = 10.0\n[[record]]\nfile = \"r.csv\"\ninterval = 1e-3\nvariables = [\"car.v\"]\n";
    let p = scenario(&dir, body, &coupling());
    let cosim = env!("CARGO_BIN_EXE_cosim");
    let sim = |extra: &[&str]| {
        let mut args = vec!["simulate", p.to_str().unwrap(), "--output-dir"];
        args.push(dir.to_str().unwrap());
        args.extend_from_slice(extra);
        std::process::Command::new(cosim)
            .args(&args)
            .output()
            .unwrap()
    };
    // --stop-time shortens the run; a valid --set is applied (the car starts running).
    let out = sim(&["--stop-time", "0.01", "--set", "car.v0=20.0"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (_, rows) = csv(&dir.join("r.csv"));
    assert_eq!(rows.len(), 11);
    assert!((rows[0][1] - 20.0).abs() < 1e-9, "v(0) = {}", rows[0][1]);
    // Each bad override: non-zero exit, one line naming the culprit.
    for (extra, needle) in [
        (&["--set", "car.m_c=-1.0"][..], "'m_c' = -1"),
        (&["--set", "carx.m_c=1.0"][..], "unknown instance 'carx'"),
        (&["--set", "car.m_c"][..], "is not instance.parameter=value"),
        (&["--set", "car.m_c=abc"][..], "'abc' is not a value"),
        (
            &["--stop-time", "-1"][..],
            "simulation.stop_time = -1 must be > 0",
        ),
        (&["--stop-time"][..], "--stop-time needs a value"),
        (&["--stop-time", "x"][..], "--stop-time 'x' is not a number"),
        (&["--bogus", "1"][..], "unknown option '--bogus'"),
    ] {
        let out = sim(extra);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{extra:?} succeeded");
        assert!(stderr.contains(needle), "{extra:?}: {stderr}");
        assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    }
}

#[test]
fn ctrl_c_stops_with_one_line_and_keeps_what_was_recorded() {
    let dir = tmp("sigint");
    let body = "[simulation]\nstep = 1e-4\nstop_time = 60.0\n[[record]]\nfile = \"r.csv\"\ninterval = 1e-3\nvariables = [\"car.v\", \"motor1.T_e\"]\n";
    let p = scenario(&dir, body, &coupling());
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(["simulate", p.to_str().unwrap(), "--output-dir"])
        .arg(&*dir)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // The handler is installed before the run creates its CSV: wait for the file.
    let csv_path = dir.join("r.csv");
    for _ in 0..200 {
        if csv_path.exists() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    std::thread::sleep(std::time::Duration::from_millis(300));
    // SAFETY: signalling our own child process.
    assert_eq!(
        unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGINT) },
        0
    );
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "exit status {:?}", out.status);
    assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    let t_stop: f64 = stderr
        .split("interrupted at t = ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("{stderr}"));
    assert!(t_stop > 0.0 && t_stop < 60.0, "{t_stop}");
    // Every row up to the interruption is there, complete.
    let (_, rows) = csv(&csv_path);
    assert!(
        rows.iter()
            .all(|r| r.len() == 3 && r.iter().all(|x| x.is_finite()))
    );
    let last = rows.last().unwrap()[0];
    assert!(
        (t_stop - last).abs() < 1.5e-3,
        "last row at {last} s, stopped at {t_stop} s"
    );
}

/// Energy across the FMU boundary over 1 s of traction: the work the four motors report
/// (Σ∫P_mech) equals the work of the torques the master hands to the car on the rotor
/// speeds it hands back, and it goes into the car's mechanical energy, the running
/// resistance (∫F_res·v) and a dissipation (creep, dampers: about 1 % in the first second,
/// the start transient) that cannot be negative.
#[test]
fn coupled_energy_balance_closes_across_the_fmus() {
    let dir = tmp("energy");
    let vars: Vec<String> = ["car.E_mech", "car.F_res", "car.v"]
        .iter()
        .map(|s| format!("\"{s}\""))
        .chain((1..=4).flat_map(|k| {
            [
                format!("\"motor{k}.P_mech\""),
                format!("\"motor{k}.T_e\""),
                format!("\"car.omega_m{k}\""),
            ]
        }))
        .collect();
    let h = 1e-4;
    let body = format!(
        "{}[[record]]\nfile = \"e.csv\"\ninterval = {h}\nvariables = [{}]\n",
        traction("gauss-seidel", 1.0),
        vars.join(", ")
    );
    let p = scenario(&dir, &body, &coupling());
    run(&p, &dir).unwrap();
    let (_, rows) = csv(&dir.join("e.csv"));
    let col = |r: &Vec<f64>, k: usize, m: usize| r[4 + 3 * k + m];
    // Motor side: P_mech is the mean over the step ending at the row's time.
    let w_motors: f64 = rows[1..]
        .iter()
        .map(|r| (0..4).map(|k| col(r, k, 0)).sum::<f64>() * h)
        .sum();
    // Car side (Gauss–Seidel: the car steps t -> t + h with the torques at t + h).
    let w_coupled: f64 = rows
        .windows(2)
        .map(|w| {
            (0..4)
                .map(|k| col(&w[1], k, 1) * 0.5 * (col(&w[0], k, 2) + col(&w[1], k, 2)) * h)
                .sum::<f64>()
        })
        .sum();
    let resistance: f64 = rows
        .windows(2)
        .map(|w| 0.5 * (w[0][2] * w[0][3] + w[1][2] * w[1][3]) * h)
        .sum();
    let e_mech = rows.last().unwrap()[1];
    assert!(w_motors > 2e4, "the motors did work: {w_motors} J");
    assert!(
        (w_coupled - w_motors).abs() < 1e-3 * w_motors,
        "coupled {w_coupled} J vs motors {w_motors} J"
    );
    let dissipated = w_motors - resistance - e_mech;
    assert!(
        dissipated > 0.0 && dissipated < 0.02 * w_motors,
        "motors {w_motors} J = E_mech {e_mech} J + resistance {resistance} J + {dissipated} J"
    );
}
