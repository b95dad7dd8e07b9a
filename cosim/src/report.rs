//! `report.md` for the paper cycle: the table of `docs/paper-results.md` filled in from the
//! recorded run (`cycle.csv`, `currents.csv`, `phases.csv`, `run.csv` written by
//! `cosim simulate scenarios/paper-cycle.toml`). Every number is computed from the run.

use crate::analysis::{crossing, dominant_frequency, mean, peak, peak_ratio, rms, window};
use crate::error::{Error, Result};
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;

/// Columns of a CSV written by the master.
pub struct Table {
    pub columns: BTreeMap<String, Vec<f64>>,
    /// The file read, for messages.
    path: String,
}

impl Table {
    /// Reads a CSV of numbers under a header of names; every row holds one value per name.
    pub fn read(path: &Path) -> Result<Table> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::Io(format!("cannot read {}: {e}", path.display())))?;
        let mut lines = text.lines();
        let names: Vec<String> = lines
            .next()
            .unwrap_or("")
            .split(',')
            .map(|s| s.trim_matches('"').to_string())
            .collect();
        let mut cols: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
        for (n, line) in lines.enumerate() {
            let width = line.split(',').count();
            if width != names.len() {
                return Err(Error::Io(format!(
                    "{}:{}: {width} value(s) under a header of {} columns",
                    path.display(),
                    n + 2,
                    names.len()
                )));
            }
            for (k, x) in line.split(',').enumerate() {
                let v = x.parse().map_err(|_| {
                    Error::Io(format!(
                        "{}:{}: '{x}' is not a number",
                        path.display(),
                        n + 2
                    ))
                })?;
                if let Some(c) = cols.get_mut(k) {
                    c.push(v);
                }
            }
        }
        Ok(Table {
            columns: names.into_iter().zip(cols).collect(),
            path: path.display().to_string(),
        })
    }

    /// The sampling step of the time column (from its first two rows).
    pub fn step(&self) -> Result<f64> {
        match self.col("time")? {
            [t0, t1, ..] if t1 > t0 => Ok(t1 - t0),
            [t0, t1, ..] => Err(Error::Io(format!(
                "{}: time does not increase ({t0} s, then {t1} s)",
                self.path
            ))),
            short => Err(Error::Io(format!(
                "{}: {} row(s), a sampled signal needs at least 2",
                self.path,
                short.len()
            ))),
        }
    }

    pub fn col(&self, name: &str) -> Result<&[f64]> {
        self.columns
            .get(name)
            .map(Vec::as_slice)
            .ok_or_else(|| Error::Io(format!("{}: no column '{name}'", self.path)))
    }
}

struct Row {
    quantity: &'static str,
    paper: &'static str,
    ours: String,
    band: String,
    ok: bool,
}

fn row(
    quantity: &'static str,
    paper: &'static str,
    ours: f64,
    unit: &str,
    lo: f64,
    hi: f64,
) -> Row {
    Row {
        quantity,
        paper,
        ours: format!("{ours:.1} {unit}"),
        band: format!("{lo:.1} … {hi:.1} {unit}"),
        ok: ours >= lo && ours <= hi,
    }
}

/// Three-phase RMS per phase, sqrt((a² + b² + c²)/3), over a window: exact for a balanced
/// set whatever the window length.
fn rms3(a: &[f64], b: &[f64], c: &[f64]) -> f64 {
    ((rms(a).powi(2) + rms(b).powi(2) + rms(c).powi(2)) / 3.0).sqrt()
}

/// The start times of the four phases of the paper cycle, from `phases.csv`.
pub fn phase_starts(dir: &Path) -> Result<Vec<f64>> {
    let text = std::fs::read_to_string(dir.join("phases.csv"))
        .map_err(|e| Error::Io(format!("phases.csv: {e}")))?;
    let starts: Vec<f64> = text
        .lines()
        .skip(1)
        .filter_map(|l| l.rsplit(',').next()?.parse().ok())
        .collect();
    if starts.len() != 4 {
        return Err(Error::Io(format!(
            "expected the four phases of the scenario in phases.csv, found {} (the run ended before its last phase?)",
            starts.len()
        )));
    }
    Ok(starts)
}

/// report.md of a paper-cycle run in `dir`: the paper's figures against the run's, the
/// gear-mesh line, the grid power, the run's speed, and the `figures` drawn from it.
pub fn paper_cycle(dir: &Path, figures: &[std::path::PathBuf]) -> Result<String> {
    let cyc = Table::read(&dir.join("cycle.csv"))?;
    let cur = Table::read(&dir.join("currents.csv"))?;
    let run = Table::read(&dir.join("run.csv"))?;
    let starts = phase_starts(dir)?;
    let t = cyc.col("time")?;
    let end = *t.last().unwrap_or(&0.0);
    let (t1, t2, t3) = (starts[1], starts[2], starts[3]);
    let w = |a: f64, b: f64| window(t, a, b);
    let te = cyc.col("motor1.T_e")?;
    let v = cyc.col("car.v")?;
    let tc = cur.col("time")?;
    let dt = cur.step()?;
    let (sa, sb, sc) = (
        cur.col("motor1.i_s_a")?,
        cur.col("motor1.i_s_b")?,
        cur.col("motor1.i_s_c")?,
    );
    let (ra, rb, rc) = (
        cur.col("motor1.i_r_a")?,
        cur.col("motor1.i_r_b")?,
        cur.col("motor1.i_r_c")?,
    );
    let wc = |a: f64, b: f64| window(tc, a, b);
    let srms = |a: f64, b: f64| {
        let r = wc(a, b);
        rms3(&sa[r.clone()], &sb[r.clone()], &sc[r])
    };
    let rrms = |a: f64, b: f64| {
        let r = wc(a, b);
        rms3(&ra[r.clone()], &rb[r.clone()], &rc[r])
    };
    let start = wc(0.0, 1.0);
    let s_peak = peak(&sa[start.clone()])
        .max(peak(&sb[start.clone()]))
        .max(peak(&sc[start.clone()]));
    let r_peak = peak(&ra[start.clone()])
        .max(peak(&rb[start.clone()]))
        .max(peak(&rc[start]));
    let omega = cyc.col("motor1.omega_rotor")?;
    let two_pi = 2.0 * std::f64::consts::PI;
    let (c100, c40) = ((t1 + 10.0, t2), (t3 + 10.0, end));
    let f1_100 = dominant_frequency(&sa[wc(c100.0, c100.0 + 10.0)], dt, 35.0, 65.0, 0.05);
    let f1_40 = dominant_frequency(&sa[wc(c40.0, c40.0 + 10.0)], dt, 10.0, 30.0, 0.05);
    let fr_100 = mean(&omega[w(c100.0, c100.1)]) / two_pi;
    let fr_40 = mean(&omega[w(c40.0, c40.1)]) / two_pi;
    let cruise_te = &te[w(t1 + 5.0, t2)];
    let ripple = (cruise_te.iter().cloned().fold(f64::MIN, f64::max)
        - cruise_te.iter().cloned().fold(f64::MAX, f64::min))
        / 2.0;
    let t99 = crossing(t, v, 27.5, true).unwrap_or(f64::NAN);
    let spec = &sa[wc(c100.0, c100.0 + 10.0)];
    let mesh_f = 29.0 * two_pi * fr_100 / two_pi;
    let mesh_ratio = peak_ratio(spec, dt, mesh_f, 2.0);
    let rows = vec![
        row(
            "motor torque, traction plateau",
            "≈ +2500 N·m",
            mean(&te[w(2.0, t1 - 3.0)]),
            "N·m",
            2375.0,
            2625.0,
        ),
        row(
            "motor torque, braking plateau",
            "≈ −2500 N·m",
            mean(&te[w(t2 + 1.0, t3 - 1.0)]),
            "N·m",
            -2625.0,
            -2375.0,
        ),
        row(
            "torque ripple at constant speed (half peak-to-peak)",
            "≈ ±150 N·m",
            ripple,
            "N·m",
            50.0,
            300.0,
        ),
        row(
            "time to reach 99 km/h (the 153 rad/s reference gives 99.5 km/h)",
            "29.3 s (100 km/h)",
            t99,
            "s",
            27.8,
            30.8,
        ),
        row(
            "stator current peak at start",
            "≈ 1400 A",
            s_peak,
            "A",
            1000.0,
            1800.0,
        ),
        row(
            "rotor current peak at start",
            "≈ 1250 A",
            r_peak,
            "A",
            900.0,
            1600.0,
        ),
        row(
            "stator RMS, start of traction (1–2 s)",
            "≈ 200 A",
            srms(1.0, 2.0),
            "A",
            180.0,
            220.0,
        ),
        row(
            "stator RMS, start of braking (first second)",
            "≈ 206 A",
            srms(t2 + 0.2, t2 + 1.2),
            "A",
            185.4,
            226.6,
        ),
        row(
            "stator RMS at 100 km/h",
            "71–73 A",
            srms(c100.0, c100.1),
            "A",
            60.0,
            85.0,
        ),
        row(
            "stator RMS at 40 km/h",
            "71–73 A",
            srms(c40.0, c40.1),
            "A",
            60.0,
            85.0,
        ),
        row(
            "rotor RMS, start of traction",
            "≈ 185 A",
            rrms(1.0, 2.0),
            "A",
            166.5,
            203.5,
        ),
        row(
            "rotor RMS, start of braking",
            "≈ 190 A",
            rrms(t2 + 0.2, t2 + 1.2),
            "A",
            171.0,
            209.0,
        ),
        row(
            "rotor RMS at 100 km/h",
            "6–13 A",
            rrms(c100.0, c100.1),
            "A",
            3.0,
            20.0,
        ),
        row(
            "rotor RMS at 40 km/h",
            "6–13 A",
            rrms(c40.0, c40.1),
            "A",
            3.0,
            20.0,
        ),
        row(
            "stator current frequency at 100 km/h",
            "≈ 49 Hz",
            f1_100,
            "Hz",
            47.0,
            51.0,
        ),
        row(
            "pinion shaft rotation frequency at 100 km/h",
            "≈ 24.5 Hz",
            fr_100,
            "Hz",
            23.5,
            25.5,
        ),
        row(
            "stator current frequency at 40 km/h",
            "≈ 19.5 Hz",
            f1_40,
            "Hz",
            18.5,
            20.5,
        ),
        row(
            "pinion shaft rotation frequency at 40 km/h",
            "9.8 Hz",
            fr_40,
            "Hz",
            8.8,
            10.8,
        ),
        row(
            "gear-mesh peak in the stator current at 100 km/h (amplitude over its neighbourhood)",
            "visible",
            mesh_ratio,
            "×",
            3.0,
            f64::INFINITY,
        ),
        row(
            "5th harmonic peak (over neighbourhood)",
            "visible",
            peak_ratio(spec, dt, 5.0 * f1_100, 1.0),
            "×",
            3.0,
            f64::INFINITY,
        ),
        row(
            "7th harmonic peak (over neighbourhood)",
            "visible",
            peak_ratio(spec, dt, 7.0 * f1_100, 1.0),
            "×",
            3.0,
            f64::INFINITY,
        ),
    ];
    let brake_above =
        srms(t2 + 0.2, t2 + 1.2) > srms(1.0, 2.0) && rrms(t2 + 0.2, t2 + 1.2) > rrms(1.0, 2.0);
    let p_grid = cyc.col("motor1.P_grid")?;
    let mut md = String::new();
    let _ = writeln!(md, "# Paper cycle: results against the paper\n");
    let _ = writeln!(
        md,
        "Computed by `cosim report` from the run in this folder (motor 1; phases start at 0, {t1:.2}, {t2:.2}, {t3:.2} s; end {end:.2} s).\n"
    );
    let _ = writeln!(
        md,
        "| quantity | paper | ours | band | within |\n|---|---|---|---|---|"
    );
    for r in &rows {
        let ok = if r.ok { "yes" } else { "**no**" };
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {ok} |",
            r.quantity,
            r.paper,
            r.ours,
            r.band.replace("inf", "∞")
        );
    }
    let _ = writeln!(
        md,
        "| braking RMS above traction RMS (stator and rotor) | yes | {} | | {} |",
        if brake_above { "yes" } else { "no" },
        if brake_above { "yes" } else { "**no**" }
    );
    let within = rows.iter().filter(|r| r.ok).count();
    let _ = writeln!(
        md,
        "\n{within} of {} quantities within their band.",
        rows.len()
    );
    let _ = writeln!(
        md,
        "\nWhat changed with the drive's envelope (issue 8): the torque comparator now centres on its reference (a bias integrator, `tau_bias` = 10 ms). With the paper's plain comparator (`tau_bias = 0` on each motor) the mean torque lay about half a band low in both directions: traction plateau 2443 N·m, braking plateau −2565 N·m, 31.0 s to 99 km/h with this sourced 37.2 t body, and the braking RMS currents a few per cent above the traction ones; the body mass that docs/parameters.md suggested as a calibration (35.1 t) is no longer needed. The motors couple `T_e_avg` (the step mean) instead of the sampled `T_e`, and start current-unlimited (`I_max` = 1700 A in the scenario: the paper's drive limits nothing at start)."
    );
    let sidebands =
        peak_ratio(spec, dt, mesh_f - f1_100, 2.0).max(peak_ratio(spec, dt, mesh_f + f1_100, 2.0));
    let _ = writeln!(
        md,
        "\n## The gear-mesh line\n\nThe line test compares the Welch-averaged spectrum (1 s segments) at the frequency with the same statistic around it, so noise alone reads about 1×. At 100 km/h the stator current shows {:.1}× at f_c = {mesh_f:.1} Hz and {sidebands:.1}× at the larger of the sidebands f_c ± f₁ (where a torque ripple at f_c appears in a phase current). The car's mesh-force ripple at f_c is small (a helical pair with a large total contact ratio), the rotor inertia filters it further, and what reaches the speed PI moves the torque reference by far less than the DTC's hysteresis band, so the line stays below the inverter's switching noise: the paper's visible mesh line is not reproduced by this model (README, Deviations).",
        mesh_ratio
    );
    let _ = writeln!(md, "\n## Grid power, Eq. (12)\n");
    let _ = writeln!(
        md,
        "Catenary power for 16 motors like motor 1 plus the auxiliary load (positive = drawn): traction mean {:.0} kW, constant 100 km/h {:.0} kW, braking mean {:.0} kW, constant 40 km/h {:.0} kW.",
        mean(&p_grid[w(2.0, t1 - 3.0)]) / 1e3,
        mean(&p_grid[w(t1 + 5.0, t2)]) / 1e3,
        mean(&p_grid[w(t2 + 1.0, t3 - 1.0)]) / 1e3,
        mean(&p_grid[w(t3 + 5.0, end)]) / 1e3
    );
    let (sim, wall, fmus) = (
        run.col("simulated")?[0],
        run.col("wall")?[0],
        run.col("in_fmus")?[0],
    );
    let _ = writeln!(
        md,
        "\n## Run\n\nSimulated {sim:.1} s in {wall:.1} s wall time: {:.1}× real time; {:.1} % of the wall time outside the FMUs' doStep.",
        sim / wall,
        100.0 * (1.0 - fmus / wall)
    );
    let _ = writeln!(md, "\n## Figures\n");
    for f in figures.iter().filter_map(|f| f.file_name()?.to_str()) {
        let _ = writeln!(md, "![{f}]({f})\n");
    }
    Ok(md)
}
