//! `paper high-speed-report DIR`: figures and report.md of a `scenarios/high-speed.toml` run
//! (traction from rest to the maximum speed, cruise, regenerative braking): times to
//! 100 / 200 / 300 km/h, the torque and power delivered over speed against the envelope
//! (`T_limit`, the FMU's own), stator current and flux over speed, and the energy drawn
//! from and fed back into the DC link.

use crate::error::{Error, Result};
use crate::plots::{PHASES, Series, Xy, figure, panel, xy_panel};
use crate::recording::{Table, phase_starts};
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// ∫ f dt by the trapezoidal rule over samples `t`, restricted to `keep(t)`.
fn integral(t: &[f64], f: &[f64], keep: impl Fn(f64) -> bool) -> f64 {
    t.windows(2)
        .zip(f.windows(2))
        .filter(|(w, _)| keep(w[0]))
        .map(|(w, y)| 0.5 * (y[0] + y[1]) * (w[1] - w[0]))
        .sum()
}

/// Centred running mean over `n` samples (the step means at 100 Hz still carry the
/// hysteresis ripple and the switching of single steps).
fn smooth(y: &[f64], n: usize) -> Vec<f64> {
    let half = n / 2;
    let mut acc = vec![0.0; y.len() + 1];
    for (k, x) in y.iter().enumerate() {
        acc[k + 1] = acc[k] + x;
    }
    (0..y.len())
        .map(|k| {
            let (a, b) = (k.saturating_sub(half), (k + half + 1).min(y.len()));
            (acc[b] - acc[a]) / (b - a) as f64
        })
        .collect()
}

/// Samples in the running means of the figures over speed: 0.5 s at 100 Hz.
const SMOOTH: usize = 50;

/// The figures into `dir`.
fn figures(dir: &Path, tab: &Table) -> Result<Vec<PathBuf>> {
    let t = tab.col("time")?;
    let end = *t.last().unwrap_or(&0.0);
    let kmh: Vec<f64> = tab.col("car.v")?.iter().map(|v| 3.6 * v).collect();
    let omega = tab.col("motor1.omega_rotor")?;
    let kw =
        |name: &str| -> Result<Vec<f64>> { Ok(tab.col(name)?.iter().map(|p| p / 1e3).collect()) };
    let (p_mech, p_dc) = (
        smooth(&kw("motor1.P_mech")?, SMOOTH),
        smooth(&kw("motor1.P_dc")?, SMOOTH),
    );
    let torque = smooth(tab.col("motor1.T_e_avg")?, SMOOTH);
    let limit = tab.col("motor1.T_limit")?;
    let neg: Vec<f64> = limit.iter().map(|x| -x).collect();
    let p_lim: Vec<f64> = limit.iter().zip(omega).map(|(t, w)| t * w / 1e3).collect();
    let p_neg: Vec<f64> = p_lim.iter().map(|p| -p).collect();
    let grey = RGB_GREY;
    let xy = |x, y, label, color, markers| Xy {
        x,
        y,
        label,
        color,
        markers,
    };
    let speed = "car speed [km/h]";
    let mut out = Vec::new();
    let p = dir.join("hs_speed_torque.png");
    figure(&p, 2, 1, |a| {
        panel(
            &a[0],
            "Car speed",
            "speed [km/h]",
            (0.0, end),
            &[Series {
                t,
                y: &kmh,
                label: "car v",
                color: PHASES[2],
            }],
        )?;
        panel(
            &a[1],
            "Motor 1 torque",
            "torque [N·m]",
            (0.0, end),
            &[
                Series {
                    t,
                    y: tab.col("motor1.T_e_avg")?,
                    label: "T_e_avg",
                    color: PHASES[0],
                },
                Series {
                    t,
                    y: limit,
                    label: "T_limit",
                    color: grey,
                },
            ],
        )
    })?;
    out.push(p);
    let p = dir.join("hs_torque_power_over_speed.png");
    figure(&p, 2, 1, |a| {
        xy_panel(
            &a[0],
            "Motor 1 torque over speed against the envelope",
            (speed, "torque [N·m]"),
            &[
                xy(&kmh, &torque, "T_e_avg, 0.5 s mean", PHASES[0], false),
                xy(&kmh, limit, "T_limit", grey, false),
                xy(&kmh, &neg, "-T_limit", grey, false),
            ],
        )?;
        xy_panel(
            &a[1],
            "Motor 1 power over speed",
            (speed, "power [kW]"),
            &[
                xy(
                    &kmh,
                    &p_dc,
                    "P_dc (electrical), 0.5 s mean",
                    PHASES[1],
                    false,
                ),
                xy(
                    &kmh,
                    &p_mech,
                    "P_mech (air gap), 0.5 s mean",
                    PHASES[0],
                    false,
                ),
                xy(&kmh, &p_lim, "T_limit·ω", grey, false),
                xy(&kmh, &p_neg, "-T_limit·ω", grey, false),
            ],
        )
    })?;
    out.push(p);
    let p = dir.join("hs_current_flux_over_speed.png");
    figure(&p, 2, 1, |a| {
        xy_panel(
            &a[0],
            "Motor 1 stator current (largest amplitude in each recorded step)",
            (speed, "current [A]"),
            &[xy(
                &kmh,
                tab.col("motor1.i_s_peak")?,
                "i_s_peak",
                PHASES[0],
                true,
            )],
        )?;
        xy_panel(
            &a[1],
            "Motor 1 stator flux",
            (speed, "flux [Wb]"),
            &[
                xy(
                    &kmh,
                    tab.col("motor1.psi_ref_fw")?,
                    "psi_ref_fw",
                    grey,
                    false,
                ),
                xy(&kmh, tab.col("motor1.psi_s")?, "|psi_s|", PHASES[1], true),
            ],
        )
    })?;
    out.push(p);
    Ok(out)
}

const RGB_GREY: plotters::style::RGBColor = plotters::style::RGBColor(120, 120, 120);

/// report.md of a high-speed run in `dir`, with its figures.
pub fn report(dir: &Path) -> Result<(String, Vec<PathBuf>)> {
    let tab = Table::read(&dir.join("high-speed.csv"))?;
    let st = phase_starts(dir)?;
    let t = tab.col("time")?;
    let v = tab.col("car.v")?;
    let reached = |kmh: f64| {
        t.iter()
            .zip(v)
            .find(|(_, v)| 3.6 * **v >= kmh)
            .map_or("not reached".to_string(), |(t, _)| format!("{t:.1} s"))
    };
    let top = v.iter().copied().fold(f64::MIN, f64::max) * 3.6;
    let p_dc = tab.col("motor1.P_dc")?;
    let p_mech = tab.col("motor1.P_mech")?;
    let p_loss = tab.col("motor1.P_loss")?;
    let peak = tab
        .col("motor1.i_s_peak")?
        .iter()
        .copied()
        .fold(0.0, f64::max);
    let mwh = |j: f64| j / 3.6e9;
    let (traction, braking) = (|x: f64| x < st[1], |x: f64| x >= st[2] && x < st[3]);
    let drawn = 4.0 * integral(t, p_dc, traction);
    let fed = -4.0 * integral(t, p_dc, braking);
    let mech_t = 4.0 * integral(t, p_mech, traction);
    let mech_b = -4.0 * integral(t, p_mech, braking);
    let loss = 4.0 * integral(t, p_loss, |_| true);
    let mut md = String::new();
    let w = |md: &mut String, s: String| md.push_str(&s);
    w(
        &mut md,
        format!(
            "# High-speed run: the drive over its whole range\n\nComputed by `paper high-speed-report` from the run in this folder (`scenarios/high-speed.toml`: four motors with their default envelope, phases start at {:.1}, {:.1}, {:.1}, {:.1} s).\n\n",
            st[0], st[1], st[2], st[3]
        ),
    );
    md.push_str("| quantity | value |\n|---|---|\n");
    for kmh in [100.0, 200.0, 300.0] {
        w(
            &mut md,
            format!("| time 0 → {kmh:.0} km/h | {} |\n", reached(kmh)),
        );
    }
    w(&mut md, format!("| top speed | {top:.1} km/h |\n"));
    w(
        &mut md,
        format!(
            "| braking from {:.0} km/h to 40 km/h | {:.1} s |\n",
            3.6 * v_at(t, v, st[2]),
            st[3] - st[2]
        ),
    );
    w(
        &mut md,
        format!("| largest stator current amplitude (motor 1) | {peak:.0} A |\n"),
    );
    w(
        &mut md,
        format!(
            "| energy drawn from the DC links in traction (4 motors) | {:.4} MWh (air gap {:.4} MWh) |\n",
            mwh(drawn),
            mwh(mech_t)
        ),
    );
    w(
        &mut md,
        format!(
            "| energy fed back in braking (4 motors) | {:.4} MWh (from the air gap {:.4} MWh) |\n",
            mwh(fed),
            mwh(mech_b)
        ),
    );
    w(
        &mut md,
        format!(
            "| copper losses over the run (4 motors) | {:.4} MWh |\n",
            mwh(loss)
        ),
    );
    md.push_str("\nEnergies by the trapezoidal rule on the 100 Hz recording of motor 1's step means, times four (the motors share the load equally). The torque follows the envelope `T_limit` (2500 N·m to the base speed, 400 kW above it, flux weakened above 155 km/h); `cargo test -p cosim --test master high_speed` checks the speed profile against Newton's law with that torque.\n\n## Figures\n\n");
    let figs = figures(dir, &tab)?;
    for f in &figs {
        let name = f.file_name().and_then(|n| n.to_str()).unwrap_or_default();
        let _ = writeln!(md, "![{name}]({name})\n");
    }
    if t.is_empty() {
        return Err(Error::Data("high-speed.csv has no rows".into()));
    }
    Ok((md, figs))
}

/// The speed at time `at`.
fn v_at(t: &[f64], v: &[f64], at: f64) -> f64 {
    t.iter().position(|&x| x >= at).map_or(f64::NAN, |k| v[k])
}
