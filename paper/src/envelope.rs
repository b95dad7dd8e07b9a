//! `paper envelope FMU --output-dir DIR`: the drive's torque–speed envelope as a user asks
//! for it. The TractionMotor FMU runs in torque control at fixed rotor speeds from standstill
//! to its `omega_max`, motoring and braking at a command beyond the drive's torque (1.2 ×
//! `T_max`), each from an unmagnetised start (a flying start); after [`SETTLE`] seconds the
//! means over [`WINDOW`] seconds are what the drive delivers there. Writes `envelope.csv`
//! and `envelope.png` (torque, power, current and flux over speed with the FMU's own
//! `T_limit`).

use crate::error::{Error, Result};
use cosim::fmu::Fmu;
use cosim::instance::Instance;
use cosim::md::Kind;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Communication step, s.
const STEP: f64 = 1e-4;
/// Time to magnetise and settle at each speed, s.
pub const SETTLE: f64 = 0.3;
/// Averaging window, s.
pub const WINDOW: f64 = 0.2;

/// The columns of `envelope.csv`, in order.
pub const COLUMNS: [&str; 13] = [
    "omega_m",
    "direction",
    "T_e",
    "T_limit",
    "P_mech",
    "P_dc",
    "i_s_rms",
    "i_s_peak_steady",
    "psi_s",
    "psi_ref_fw",
    "f_s",
    "limit",
    "status",
];

/// The FMU's outputs read after each step.
const READ: [&str; 11] = [
    "T_e_avg",
    "T_limit",
    "P_mech",
    "P_dc",
    "i_s_a",
    "i_s_b",
    "i_s_c",
    "i_s_peak",
    "psi_s",
    "psi_ref_fw",
    "f_s",
];

fn vr(fmu: &Fmu, name: &str) -> Result<u32> {
    fmu.md()
        .variable(name)
        .map(|v| v.value_reference)
        .ok_or_else(|| {
            Error::Usage(format!(
                "{}: no variable '{name}' (paper envelope needs a TractionMotor FMU)",
                fmu.md().model_name
            ))
        })
}

fn start(fmu: &Fmu, name: &str) -> Result<f64> {
    vr(fmu, name)?;
    let v = fmu.md().variable(name).expect("checked");
    v.start
        .as_deref()
        .and_then(|s| s.parse().ok())
        .ok_or_else(|| Error::Usage(format!("parameter '{name}' has no numeric start value")))
}

/// One operating point: the columns of [`COLUMNS`].
pub type Row = [f64; 13];

/// Runs one speed and direction from an unmagnetised start.
fn point(fmu: &Arc<Fmu>, overrides: &[(u32, f64)], omega: f64, command: f64) -> Result<Row> {
    let mut inst = Instance::new(fmu.clone(), "envelope")?;
    inst.setup_experiment(0.0)?;
    inst.enter_initialization_mode()?;
    inst.set_integer(&[vr(fmu, "control_mode")?], &[1])?;
    for &(r, x) in overrides {
        inst.set_real(&[r], &[x])?;
    }
    inst.exit_initialization_mode()?;
    inst.set_real(
        &[vr(fmu, "omega_m")?, vr(fmu, "T_ref_in")?],
        &[omega, command],
    )?;
    // At standstill a negative command is reverse motoring: the direction selector says so
    // (a braking command at rest brakes nothing).
    if omega == 0.0 && command < 0.0 {
        inst.set_boolean(&[vr(fmu, "reverse")?], &[true])?;
    }
    let reads: Vec<u32> = READ.iter().map(|n| vr(fmu, n)).collect::<Result<_>>()?;
    let ints = [vr(fmu, "limit")?, vr(fmu, "status")?];
    let (n_settle, n_window) = (
        (SETTLE / STEP).round() as usize,
        (WINDOW / STEP).round() as usize,
    );
    let mut y = [0.0; READ.len()];
    let mut sum = [0.0; 8];
    let mut peak: f64 = 0.0;
    let mut status = 0;
    let mut flags = [0i32; 2];
    for k in 0..n_settle + n_window {
        inst.do_step(k as f64 * STEP, STEP)?;
        inst.get_real(&reads, &mut y)?;
        if k >= n_settle {
            peak = peak.max(y[7]);
            inst.get_integer(&ints, &mut flags)?;
            status |= flags[1];
            let i2 = (y[4] * y[4] + y[5] * y[5] + y[6] * y[6]) / 3.0;
            for (s, x) in sum
                .iter_mut()
                .zip([y[0], y[1], y[2], y[3], i2, y[8], y[9], y[10]])
            {
                *s += x;
            }
        }
    }
    inst.terminate()?;
    let m = sum.map(|s| s / n_window as f64);
    Ok([
        omega,
        command.signum(),
        m[0],
        m[1],
        m[2],
        m[3],
        m[4].sqrt(),
        peak,
        m[5],
        m[6],
        m[7],
        f64::from(flags[0]),
        f64::from(status),
    ])
}

/// The operating points and the current limit they ran with.
pub struct Sweep {
    pub rows: Vec<Row>,
    /// `I_max` of the FMU (phase amplitude), A.
    pub i_max: f64,
}

/// The sweep: `speeds` speeds from 0 to `omega_max`, both directions. `overrides` are
/// `name=value` real parameters.
pub fn sweep(fmu_path: &Path, overrides: &[String], speeds: usize) -> Result<Sweep> {
    let fmu = Arc::new(Fmu::load(fmu_path)?);
    let mut set = Vec::new();
    for o in overrides {
        let (name, value) = o
            .split_once('=')
            .ok_or_else(|| Error::Usage(format!("--set '{o}' is not parameter=value")))?;
        let x: f64 = value
            .trim()
            .parse()
            .map_err(|_| Error::Usage(format!("--set {o}: '{value}' is not a number")))?;
        let r = vr(&fmu, name.trim())?;
        let v = fmu.md().variable(name.trim()).expect("checked");
        // A parameter, or an input the runs hold at that value (Vdc).
        let settable = matches!(
            v.causality,
            cosim::md::Causality::Parameter | cosim::md::Causality::Input
        );
        if v.kind != Kind::Real || !settable {
            return Err(Error::Usage(format!(
                "--set {o}: '{name}' is not a real parameter or input"
            )));
        }
        set.push((r, x));
    }
    let value = |name: &str| -> Result<f64> {
        let r = vr(&fmu, name)?;
        Ok(set
            .iter()
            .find(|(v, _)| *v == r)
            .map(|&(_, x)| x)
            .unwrap_or(start(&fmu, name)?))
    };
    let (omega_max, torque_max) = (value("omega_max")?, value("T_max")?);
    if speeds < 2 {
        return Err(Error::Usage("--speeds needs at least 2".into()));
    }
    let mut rows = Vec::with_capacity(2 * speeds);
    for k in 0..speeds {
        let omega = omega_max * k as f64 / (speeds - 1) as f64;
        for sign in [1.0, -1.0] {
            rows.push(point(&fmu, &set, omega, sign * 1.2 * torque_max)?);
        }
    }
    Ok(Sweep {
        rows,
        i_max: value("I_max")?,
    })
}

/// Writes `envelope.csv` and `envelope.png` into `out`.
pub fn write(sweep: &Sweep, out: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(out).map_err(cosim::error::Error::file("create", out))?;
    let csv = out.join("envelope.csv");
    let columns: Vec<String> = COLUMNS.iter().map(|c| c.to_string()).collect();
    let mut w = cosim::csv::CsvWriter::create(&csv, &columns)?;
    for r in &sweep.rows {
        w.row(r.iter().copied())?;
    }
    w.finish()?;
    let png = out.join("envelope.png");
    crate::plots::envelope_figure(&png, &sweep.rows, sweep.i_max)?;
    Ok(vec![csv, png])
}
