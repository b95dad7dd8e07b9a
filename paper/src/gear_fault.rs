//! `paper gear-fault DIR`: the motor current signature of the gears' excitations, from a
//! run of `scenarios/gear-fault.toml` (two coupled systems, `h_` healthy and `f_` with a
//! tooth fault, each recording motor 1's stator current and rotor speed and drive 1's mesh
//! force in `mcsa.csv`). For each system: the lines a gear puts in the stator current of a
//! drive whose torque it modulates, at the mesh frequency f_c = z_p·f_p and its sidebands
//! f_c ∓ f₁, and at the rotation sidebands f₁ ∓ f_g, f₁ ∓ 2 f_g (gear) and f₁ ∓ f_p
//! (pinion = rotor), and the gear's modulation of the mesh sidebands (f_c ∓ f₁) ∓ f_g, each
//! in dB below the fundamental and over the noise around it; and the mesh force's lines at
//! f_c, its gear sidebands f_c ∓ f_g, and the rotation orders of gear and pinion; then the
//! gear's rotation comb, which a damaged tooth fills, faulty against healthy.

use crate::analysis::{dominant_frequency, line, mean, window};
use crate::error::{Error, Result};
use crate::recording::{Table, parameters};
use std::f64::consts::PI;
use std::fmt::Write;
use std::path::Path;

/// Half width of the window a line is looked for in, Hz: the gear's rotation sidebands lie
/// 10 Hz from the fundamental, and the noise around them is read within ±15 %.
const TOL: f64 = 0.5;
/// The motors settle in the first second.
const FROM: f64 = 1.0;
/// A line is visible at this ratio over the noise around it (10 dB).
pub const VISIBLE: f64 = 3.0;

/// The systems of the scenario: instance prefix and name.
const SYSTEMS: [(&str, &str); 2] = [("h", "healthy"), ("f", "faulty")];

/// What one system shows: its frequencies and, per line, (name, Hz, amplitude, ratio).
struct Signature {
    f1: f64,
    fg: f64,
    fundamental: f64,
    /// The stator current and the mesh force after the settling, and their step.
    i_s: Vec<f64>,
    mesh_force: Vec<f64>,
    dt: f64,
    current: Vec<(String, f64, f64, f64)>,
    mesh: Vec<(String, f64, f64, f64)>,
    described: String,
}

fn signature(dir: &Path, table: &Table, prefix: &str) -> Result<Signature> {
    let t = table.col("time")?;
    let r = window(t, FROM, f64::INFINITY);
    let dt = table.step()?;
    let col =
        |name: &str| -> Result<&[f64]> { Ok(&table.col(&format!("{prefix}_{name}"))?[r.clone()]) };
    let (i_s, omega, force) = (
        col("motor1.i_s_a")?,
        col("motor1.omega_rotor")?,
        col("car.F_mesh1")?,
    );
    let params = parameters(dir)?;
    let p = |name: &str| {
        params
            .get(&format!("{prefix}_car.{name}"))
            .copied()
            .ok_or_else(|| Error::Data(format!("parameters.csv has no '{prefix}_car.{name}'")))
    };
    let (zp, zg) = (p("z_p")?, p("z_g")?);
    let fp = mean(omega) / (2.0 * PI);
    let fg = fp * zp / zg;
    let fc = zp * fp;
    let f1 = dominant_frequency(i_s, dt, 35.0, 65.0, 0.05);
    let (fundamental, _) = line(i_s, dt, f1, TOL).map_err(Error::Data)?;
    let measure = |x: &[f64], lines: &[(&str, f64)]| -> Result<Vec<(String, f64, f64, f64)>> {
        lines
            .iter()
            .map(|&(name, f)| {
                let (a, ratio) = line(x, dt, f, TOL).map_err(Error::Data)?;
                Ok((name.to_string(), f, a, ratio))
            })
            .collect()
    };
    let current = measure(
        i_s,
        &[
            ("f_c", fc),
            ("f_c − f₁", fc - f1),
            ("f_c + f₁", fc + f1),
            ("f₁ − f_g", f1 - fg),
            ("f₁ + f_g", f1 + fg),
            ("f₁ − 2 f_g", f1 - 2.0 * fg),
            ("f₁ + 2 f_g", f1 + 2.0 * fg),
            ("f₁ − f_p", f1 - fp),
            ("f₁ + f_p", f1 + fp),
            ("f_c − f₁ − f_g", fc - f1 - fg),
            ("f_c − f₁ + f_g", fc - f1 + fg),
            ("f_c + f₁ − f_g", fc + f1 - fg),
            ("f_c + f₁ + f_g", fc + f1 + fg),
        ],
    )?;
    let mesh = measure(
        force,
        &[
            ("f_c", fc),
            ("f_g", fg),
            ("2 f_g", 2.0 * fg),
            ("3 f_g", 3.0 * fg),
            ("f_p", fp),
            ("f_c − f_g", fc - fg),
            ("f_c + f_g", fc + fg),
        ],
    )?;
    let described = format!(
        "te_grade {}, tooth fault: stiffness loss {}, spall {} µm, run-out {} / {} µm; f₁ = {f1:.2} Hz, f_p = {fp:.2} Hz, f_g = {fg:.2} Hz, f_c = {fc:.1} Hz",
        p("te_grade")?,
        p("fault_k_loss")?,
        p("fault_depth")? * 1e6,
        p("runout_p")? * 1e6,
        p("runout_g")? * 1e6
    );
    Ok(Signature {
        f1,
        fg,
        fundamental,
        i_s: i_s.to_vec(),
        mesh_force: force.to_vec(),
        dt,
        current,
        mesh,
        described,
    })
}

/// The gear's rotation orders a damaged tooth fills: k·f_g (k = 1 … [`COMB`]) in the mesh
/// force and k·f_g ∓ f₁ in the stator current, faulty against healthy. A comb of lines
/// 10 Hz apart is its own neighbourhood, so the fault is read as the change of each line's
/// amplitude, not as its ratio over the noise around it.
fn comb_section(md: &mut String, sigs: &[Signature]) -> Result<()> {
    let (h, f) = (&sigs[0], &sigs[1]);
    // Healthy: its amplitude and the noise floor around it; faulty: its amplitude.
    let healthy = |x: &[f64], dt: f64, freq: f64| line(x, dt, freq, TOL).map(|(a, r)| (a, a / r));
    let amplitude = |x: &[f64], dt: f64, freq: f64| line(x, dt, freq, TOL).map(|(a, _)| a);
    let mut current = Vec::new();
    let mut force = Vec::new();
    for k in 1..=COMB {
        let kg = k as f64 * h.fg;
        for freq in [kg - h.f1, kg + h.f1] {
            // Away from the fundamental and from 0 Hz, where the lines cannot be read.
            if freq.abs() < 6.0 || (freq.abs() - h.f1).abs() < 2.0 {
                continue;
            }
            let (a, b) = (
                healthy(&h.i_s, h.dt, freq.abs()).map_err(Error::Data)?,
                amplitude(&f.i_s, f.dt, freq.abs()).map_err(Error::Data)?,
            );
            current.push((
                format!("{k} f_g {} f₁", if freq < kg { "−" } else { "+" }),
                freq.abs(),
                a,
                b,
            ));
        }
        let (a, b) = (
            healthy(&h.mesh_force, h.dt, kg).map_err(Error::Data)?,
            amplitude(&f.mesh_force, f.dt, kg).map_err(Error::Data)?,
        );
        force.push((format!("{k} f_g"), kg, a, b));
    }
    let db = |a: f64, b: f64| 20.0 * (b / a).log10();
    let _ = writeln!(
        md,
        "\n## The gear's rotation comb, faulty against healthy\n\nThe lines k·f_g (k = 1 … {COMB}) of the mesh force and k·f_g ∓ f₁ of the stator current, where the faulty one is at least {RISE} dB above the healthy one and {VISIBLE}× above the healthy noise floor around it (dB of the stator current below its fundamental):\n"
    );
    for (what, lines, unit, reference) in [
        ("mesh force", &force, "N", None),
        ("stator current", &current, "A", Some(f.fundamental)),
    ] {
        // Risen by RISE over the healthy line, and VISIBLE times above the healthy noise
        // floor around it (two noise readings differ by a few dB).
        let mut up: Vec<&(String, f64, (f64, f64), f64)> = lines
            .iter()
            .filter(|(_, _, (a, floor), b)| db(*a, *b) >= RISE && *b >= VISIBLE * floor)
            .collect();
        let count = up.len();
        up.sort_by(|x, y| db(y.2.0, y.3).total_cmp(&db(x.2.0, x.3)));
        let risen: Vec<String> = up
            .into_iter()
            .take(SHOWN)
            .map(|(name, freq, (a, _), b)| {
                let below = reference.map_or(String::new(), |r| {
                    format!(", {:.1} dB", 20.0 * (b / r).log10())
                });
                format!(
                    "{name} ({freq:.1} Hz): {a:.3} → {b:.3} {unit} ({:+.1} dB{below})",
                    db(*a, *b)
                )
            })
            .collect();
        let _ = writeln!(
            md,
            "- {what}: {}",
            if risen.is_empty() {
                "none".to_string()
            } else {
                format!(
                    "{count} of {} lines, the largest rises: {}",
                    lines.len(),
                    risen.join("; ")
                )
            }
        );
    }
    Ok(())
}

/// Rotation orders of the gear read for a fault's comb.
const COMB: usize = 20;
/// The rise of a comb line, faulty over healthy, that counts as the fault's, dB.
const RISE: f64 = 6.0;
/// Risen lines named in the report, the largest first.
const SHOWN: usize = 6;

/// A table of the lines `pick` gives each system, healthy and faulty side by side: each
/// cell the frequency, the amplitude in `unit`, for the stator current (in A) its dB below
/// the fundamental and whether it is visible, and the ratio over the noise around it.
fn lines_table(
    md: &mut String,
    title: &str,
    sigs: &[Signature],
    pick: impl Fn(&Signature) -> &[(String, f64, f64, f64)],
    unit: &str,
) {
    let _ = writeln!(
        md,
        "\n## {title}\n\n| line | {} | {} |\n|---|---|---|",
        SYSTEMS[0].1, SYSTEMS[1].1
    );
    let current = unit == "A";
    for k in 0..pick(&sigs[0]).len() {
        let cell = |s: &Signature| {
            let (_, f, a, r) = &pick(s)[k];
            if current {
                format!(
                    "{f:.1} Hz: {a:.3} A, {:.1} dB, {r:.1}×{}",
                    20.0 * (a / s.fundamental).log10(),
                    if *r >= VISIBLE { " **visible**" } else { "" }
                )
            } else {
                format!("{f:.1} Hz: {a:.1} {unit}, {r:.1}×")
            }
        };
        let _ = writeln!(
            md,
            "| {} | {} | {} |",
            pick(&sigs[0])[k].0,
            cell(&sigs[0]),
            cell(&sigs[1])
        );
    }
}

/// `DIR/report.md` of a gear-fault run; returns its text.
pub fn report(dir: &Path) -> Result<String> {
    let table = Table::read(&dir.join("mcsa.csv"))?;
    let mut md = String::from("# Motor current signature of the gears\n\n");
    let _ = writeln!(
        md,
        "Computed by `paper gear-fault` from `mcsa.csv` after t = {FROM} s: Welch spectra of 1 s segments, a line's amplitude the largest within ±{TOL} Hz, its ratio over the median of the same statistic around it (noise alone reads about 1×; {VISIBLE}× is a visible line). dB are below the stator current's fundamental; an amplitude between two 1 Hz bins reads up to 1.4 dB low (the Hann window's scalloping).\n"
    );
    let mut sigs = Vec::new();
    for (prefix, name) in SYSTEMS {
        let s = signature(dir, &table, prefix)?;
        let _ = writeln!(md, "- **{name}** (`{prefix}_`): {}", s.described);
        sigs.push(s);
    }
    lines_table(
        &mut md,
        "Stator current of motor 1",
        &sigs,
        |s| &s.current,
        "A",
    );
    let _ = writeln!(
        md,
        "| fundamental f₁ | {:.2} Hz: {:.1} A | {:.2} Hz: {:.1} A |",
        sigs[0].f1, sigs[0].fundamental, sigs[1].f1, sigs[1].fundamental
    );
    lines_table(&mut md, "Mesh force of drive 1", &sigs, |s| &s.mesh, "N");
    comb_section(&mut md, &sigs)?;
    let visible: Vec<String> = SYSTEMS
        .iter()
        .zip(&sigs)
        .map(|((_, name), s)| {
            let lines: Vec<&str> = s
                .current
                .iter()
                .filter(|l| l.3 >= VISIBLE)
                .map(|l| l.0.as_str())
                .collect();
            format!(
                "{name}: {}",
                if lines.is_empty() {
                    "none".to_string()
                } else {
                    lines.join(", ")
                }
            )
        })
        .collect();
    let _ = writeln!(
        md,
        "\nLines of the tables above visible in the stator current ({VISIBLE}× over the noise around them): {}.",
        visible.join("; ")
    );
    let path = dir.join("report.md");
    std::fs::write(&path, &md).map_err(cosim::error::Error::file("write", &path))?;
    Ok(md)
}
