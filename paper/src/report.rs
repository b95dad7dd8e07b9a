//! `report.md` for a run of the paper cycle: the paper's results, a data table
//! (`paper/expected.toml`: quantity, paper value, band, basis, how it is measured and over
//! which window of which phase), each computed from the recorded run (`cycle.csv`,
//! `currents.csv`, `phases.csv`, `parameters.csv`, `run.csv` written by `cosim simulate`).
//! A phase the run does not have leaves its rows "not in this run"; nothing else about the
//! cycle is assumed.

use crate::analysis::{crossing, dominant_frequency, mean, peak, peak_ratio, rms, window};
use crate::error::{Error, Result};
use crate::recording::{Table, parameters, phases};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// The table shipped with the crate: the paper's 21 quantities and one comparison.
pub const EXPECTED: &str = include_str!("../expected.toml");

/// The data table of expected results.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Expected {
    pub quantity: Vec<Quantity>,
    #[serde(default)]
    pub comparison: Vec<Comparison>,
}

/// One quantity the paper reports.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Quantity {
    pub name: String,
    pub paper: String,
    pub figure: String,
    pub unit: String,
    pub band: [f64; 2],
    /// The precision the paper's value can be read to, which the band follows.
    pub reading: String,
    pub basis: Basis,
    /// The parameters (`instance.parameter` of `parameters.csv`) the value follows from or
    /// was fitted with, for construction and calibrated rows.
    #[serde(default)]
    pub parameters: Vec<String>,
    /// How the value follows from them, or what they were fitted to.
    #[serde(default)]
    pub reason: Option<String>,
    pub measure: Measure,
    pub window: Window,
}

/// What our value rests on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Basis {
    /// It follows from a chosen parameter or the kinematics: agreement shows the choice
    /// holds, nothing more.
    Construction,
    /// A parameter was fitted to this very figure.
    Calibrated,
    /// It emerges from the model.
    Prediction,
}

impl Basis {
    const ALL: [Basis; 3] = [Basis::Prediction, Basis::Calibrated, Basis::Construction];

    fn text(self) -> &'static str {
        match self {
            Basis::Construction => "by construction",
            Basis::Calibrated => "calibrated",
            Basis::Prediction => "predicted",
        }
    }
}

/// How a value is computed from the run (see `expected.toml`).
#[derive(Debug, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Measure {
    Mean {
        signal: String,
    },
    HalfRange {
        signal: String,
    },
    Rms3 {
        signal: String,
    },
    Peak3 {
        signal: String,
    },
    Frequency {
        signal: String,
        lo: f64,
        hi: f64,
    },
    Rotation {
        signal: String,
    },
    Crossing {
        signal: String,
        level: f64,
    },
    Line {
        signal: String,
        tolerance: f64,
        /// A tooth count, named as `instance.parameter` of `parameters.csv`.
        #[serde(default)]
        teeth: Option<String>,
        #[serde(default)]
        rotation_of: Option<String>,
        #[serde(default)]
        order: Option<f64>,
        #[serde(default)]
        lo: Option<f64>,
        #[serde(default)]
        hi: Option<f64>,
    },
}

/// A window of a phase: `after` seconds from its start, for `length` seconds or until
/// `before_end` seconds before its end.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Window {
    pub phase: String,
    pub after: f64,
    #[serde(default)]
    pub length: Option<f64>,
    #[serde(default)]
    pub before_end: Option<f64>,
}

/// Two rows of which the first must come out above the second, for each pair.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Comparison {
    pub name: String,
    pub paper: String,
    pub basis: Basis,
    pub above: Vec<[String; 2]>,
    /// How far above: the first value must exceed the second by this fraction of it.
    #[serde(default)]
    pub margin: f64,
}

impl Expected {
    /// Reads and checks a table: bands ordered, windows that name a length or an end, and
    /// comparisons of rows that exist.
    pub fn parse(text: &str) -> std::result::Result<Expected, String> {
        let e: Expected = toml::from_str(text).map_err(|e| e.to_string())?;
        for q in &e.quantity {
            let [lo, hi] = q.band;
            if lo.is_nan() || hi.is_nan() || lo > hi {
                return Err(format!("'{}': band [{lo}, {hi}] is not a range", q.name));
            }
            if q.window.length.is_some() == q.window.before_end.is_some() {
                return Err(format!(
                    "'{}': the window needs exactly one of length and before_end",
                    q.name
                ));
            }
            match (q.basis, q.parameters.is_empty(), &q.reason) {
                (Basis::Prediction, true, None) => {}
                (Basis::Prediction, ..) => {
                    return Err(format!(
                        "'{}': a prediction names no parameters and no reason: it rests on none",
                        q.name
                    ));
                }
                (_, false, Some(_)) => {
                    if let Some(p) = q.parameters.iter().find(|p| !p.contains('.')) {
                        return Err(format!(
                            "'{}': parameter '{p}' is not instance.parameter",
                            q.name
                        ));
                    }
                }
                (b, ..) => {
                    return Err(format!(
                        "'{}': a {} row names the parameters it rests on and the reason",
                        q.name,
                        b.text()
                    ));
                }
            }
            if q.reading.trim().is_empty() {
                return Err(format!(
                    "'{}': the band needs its reading (the precision of the paper's value)",
                    q.name
                ));
            }
        }
        for c in &e.comparison {
            for name in c.above.iter().flatten() {
                if !e.quantity.iter().any(|q| &q.name == name) {
                    return Err(format!("comparison '{}': no quantity '{name}'", c.name));
                }
            }
        }
        Ok(e)
    }
}

/// The recorded run: its tables, phases and parameters.
struct Run {
    tables: Vec<Table>,
    phases: Vec<(String, f64)>,
    /// `parameters.csv`, or why it cannot be read (only a row that needs it fails).
    parameters: std::result::Result<BTreeMap<String, f64>, String>,
    end: f64,
}

impl Run {
    /// The time column and values of `signal`, from the first table that has it.
    fn series(&self, signal: &str) -> Result<(&[f64], &[f64])> {
        for t in &self.tables {
            if let Some(x) = t.columns.get(signal) {
                return Ok((t.col("time")?, x));
            }
        }
        Err(Error::Data(format!(
            "no recording has the signal '{signal}' (cycle.csv, currents.csv)"
        )))
    }

    /// The start and end of a window, `None` when the run has no such phase.
    fn span(&self, w: &Window) -> Option<(f64, f64)> {
        let k = self.phases.iter().position(|(n, _)| *n == w.phase)?;
        let start = self.phases[k].1;
        let end = self.phases.get(k + 1).map_or(self.end, |p| p.1);
        let a = start + w.after;
        let b = match (w.length, w.before_end) {
            (Some(l), _) => a + l,
            (None, Some(e)) => end - e,
            (None, None) => end,
        };
        Some((a, b))
    }

    /// The samples of `signal` within `[a, b)`.
    fn samples(&self, signal: &str, a: f64, b: f64) -> Result<(&[f64], &[f64])> {
        let (t, x) = self.series(signal)?;
        let r = window(t, a, b);
        Ok((&t[r.clone()], &x[r]))
    }

    /// The three phases `signal_a`, `_b`, `_c` within `[a, b)`.
    fn three(&self, signal: &str, a: f64, b: f64) -> Result<[&[f64]; 3]> {
        Ok([
            self.samples(&format!("{signal}_a"), a, b)?.1,
            self.samples(&format!("{signal}_b"), a, b)?.1,
            self.samples(&format!("{signal}_c"), a, b)?.1,
        ])
    }

    /// The sampling step of `signal`'s table.
    fn step(&self, signal: &str) -> Result<f64> {
        for t in &self.tables {
            if t.columns.contains_key(signal) {
                return t.step();
            }
        }
        Err(Error::Data(format!(
            "no recording has the signal '{signal}'"
        )))
    }

    fn measure(&self, m: &Measure, (a, b): (f64, f64), phase_start: f64) -> Result<f64> {
        Ok(match m {
            Measure::Mean { signal } => mean(self.samples(signal, a, b)?.1),
            Measure::HalfRange { signal } => {
                let x = self.samples(signal, a, b)?.1;
                let (lo, hi) = x
                    .iter()
                    .fold((f64::MAX, f64::MIN), |(l, h), &v| (l.min(v), h.max(v)));
                (hi - lo) / 2.0
            }
            Measure::Rms3 { signal } => {
                let [x, y, z] = self.three(signal, a, b)?;
                // Per phase, sqrt((a² + b² + c²)/3): exact for a balanced set whatever the
                // window length.
                ((rms(x).powi(2) + rms(y).powi(2) + rms(z).powi(2)) / 3.0).sqrt()
            }
            Measure::Peak3 { signal } => {
                let [x, y, z] = self.three(signal, a, b)?;
                peak(x).max(peak(y)).max(peak(z))
            }
            Measure::Frequency { signal, lo, hi } => dominant_frequency(
                self.samples(signal, a, b)?.1,
                self.step(signal)?,
                *lo,
                *hi,
                0.05,
            ),
            Measure::Rotation { signal } => mean(self.samples(signal, a, b)?.1) / (2.0 * PI),
            Measure::Crossing { signal, level } => {
                // From the window's start on: the level may be reached as the phase ends.
                let (t, x) = self.samples(signal, a, f64::INFINITY)?;
                crossing(t, x, *level, true).map_or(f64::NAN, |tc| tc - phase_start)
            }
            Measure::Line {
                signal,
                tolerance,
                teeth,
                rotation_of,
                order,
                lo,
                hi,
            } => {
                let x = self.samples(signal, a, b)?.1;
                let dt = self.step(signal)?;
                let f = match (teeth, rotation_of, order, lo, hi) {
                    (Some(teeth), Some(rot), None, None, None) => {
                        let params = self
                            .parameters
                            .as_ref()
                            .map_err(|e| Error::Data(e.clone()))?;
                        let z = params.get(teeth).ok_or_else(|| {
                            Error::Data(format!("parameters.csv has no '{teeth}'"))
                        })?;
                        z * mean(self.samples(rot, a, b)?.1) / (2.0 * PI)
                    }
                    (None, None, Some(n), Some(lo), Some(hi)) => {
                        n * dominant_frequency(x, dt, *lo, *hi, 0.05)
                    }
                    _ => {
                        return Err(Error::Expected(format!(
                            "a line of '{signal}' needs teeth and rotation_of, or order, lo and hi"
                        )));
                    }
                };
                peak_ratio(x, dt, f, *tolerance)
            }
        })
    }
}

/// One row of the report: `None` for a quantity whose phase the run does not have.
struct Row<'a> {
    q: &'a Quantity,
    value: Option<f64>,
    /// Why a row of a phase the run has could not be measured (a run written before
    /// `parameters.csv` existed has no tooth count).
    unmeasured: Option<String>,
}

impl Row<'_> {
    fn ok(&self) -> Option<bool> {
        let [lo, hi] = self.q.band;
        self.value.map(|v| v >= lo && v <= hi)
    }
}

fn band_text(q: &Quantity) -> String {
    let [lo, hi] = q.band;
    let hi = if hi.is_infinite() {
        "∞".to_string()
    } else {
        format!("{hi:.1}")
    };
    format!("{lo:.1} … {hi} {}", q.unit)
}

/// report.md of a paper-cycle run in `dir` against `expected`, with the `figures` drawn
/// from it.
pub fn paper_cycle(dir: &Path, expected: &Expected, figures: &[PathBuf]) -> Result<String> {
    let tables = vec![
        Table::read(&dir.join("cycle.csv"))?,
        Table::read(&dir.join("currents.csv"))?,
    ];
    for t in &tables {
        t.step()?;
    }
    let end = tables[0].col("time")?.last().copied().unwrap_or(0.0);
    let run = Run {
        tables,
        phases: phases(dir)?,
        parameters: parameters(dir).map_err(|e| e.to_string()),
        end,
    };
    let mut rows = Vec::new();
    for q in &expected.quantity {
        let needs_parameters = matches!(q.measure, Measure::Line { teeth: Some(_), .. });
        let (value, unmeasured) = match (run.span(&q.window), &run.parameters) {
            (Some(_), Err(e)) if needs_parameters => (None, Some(e.clone())),
            (Some(span), _) => {
                let start = span.0 - q.window.after;
                let v = run
                    .measure(&q.measure, span, start)
                    .map_err(|e| Error::Data(format!("'{}': {e}", q.name)))?;
                (Some(v), None)
            }
            (None, _) => (None, None),
        };
        rows.push(Row {
            q,
            value,
            unmeasured,
        });
    }
    let value_of = |name: &str| rows.iter().find(|r| r.q.name == name).and_then(|r| r.value);

    let mut md = String::new();
    let _ = writeln!(md, "# Paper cycle: results against the paper\n");
    let starts: Vec<String> = run
        .phases
        .iter()
        .map(|(n, t)| format!("{n} at {t:.2} s"))
        .collect();
    let measured: Vec<&Row> = rows.iter().filter(|r| r.value.is_some()).collect();
    let within = measured.iter().filter(|r| r.ok() == Some(true)).count();
    let count = |b: Basis| {
        let of: Vec<&&Row> = measured.iter().filter(|r| r.q.basis == b).collect();
        let ok = of.iter().filter(|r| r.ok() == Some(true)).count();
        (ok, of.len())
    };
    let _ = writeln!(
        md,
        "Computed by `paper report` from the run in this folder against `paper/expected.toml` (phases: {}; end {end:.2} s). Each row says what our value rests on: **predicted** (it emerges from the model), **calibrated** (a parameter, named with its value in this run, was fitted to this very figure) or **by construction** (it follows from a chosen parameter or the kinematics: agreement shows the choice holds, nothing more). Each band is the paper's value to the precision its statement and figure can be read to ([how each was read](#how-the-bands-were-read)).\n",
        starts.join(", ")
    );
    let counts: Vec<String> = Basis::ALL
        .iter()
        .map(|&b| {
            let (ok, n) = count(b);
            format!("{} {ok} of {n}", b.text())
        })
        .collect();
    let (ok, n) = count(Basis::Prediction);
    let _ = writeln!(
        md,
        "**{ok} of the {n} predicted quantities are within their band.** Within their band by basis: {}; {within} of {} quantities within their band in all.{}\n",
        counts.join(", "),
        measured.len(),
        if measured.len() < rows.len() {
            format!(
                " {} not in this run or not measured.",
                rows.len() - measured.len()
            )
        } else {
            String::new()
        }
    );
    let _ = writeln!(
        md,
        "| quantity | paper | ours | band | within | basis |\n|---|---|---|---|---|---|"
    );
    let parameter = |name: &str| match &run.parameters {
        Ok(p) => p
            .get(name)
            .map_or(format!("{name} (not in parameters.csv)"), |x| {
                format!("{name} = {}", fmi_core::error::show(*x))
            }),
        Err(_) => name.to_string(),
    };
    for r in &rows {
        let (ours, ok) = match (r.value, r.ok(), &r.unmeasured) {
            (Some(v), Some(ok), _) => (
                format!("{v:.1} {}", r.q.unit),
                if ok { "yes" } else { "**no**" },
            ),
            (_, _, Some(why)) => (format!("not measured: {why}"), "—"),
            _ => (
                format!("not in this run (no phase '{}')", r.q.window.phase),
                "—",
            ),
        };
        let named: Vec<String> = r.q.parameters.iter().map(|p| parameter(p)).collect();
        let basis = match (r.q.basis, &r.q.reason) {
            (Basis::Prediction, _) => "predicted".to_string(),
            (Basis::Calibrated, Some(why)) => format!(
                "calibrated: {} fitted to {} ({why})",
                named.join(", "),
                r.q.figure
            ),
            (b, why) => format!(
                "{}: {} ({})",
                b.text(),
                why.clone().unwrap_or_default(),
                named.join(", ")
            ),
        };
        let _ = writeln!(
            md,
            "| {} | {} ({}) | {ours} | {} | {ok} | {basis} |",
            r.q.name,
            r.q.paper,
            r.q.figure,
            band_text(r.q)
        );
    }
    for c in &expected.comparison {
        let holds: Option<bool> = c
            .above
            .iter()
            .map(|[a, b]| {
                let (a, b) = (value_of(a)?, value_of(b)?);
                Some(a > b + c.margin * b.abs())
            })
            .collect::<Option<Vec<bool>>>()
            .map(|v| v.iter().all(|&x| x));
        let (ours, ok) = match holds {
            Some(true) => ("yes", "yes"),
            Some(false) => ("no", "**no**"),
            None => ("not in this run", "—"),
        };
        let _ = writeln!(
            md,
            "| {} | {} | {ours} | | {ok} | {} |",
            c.name,
            c.paper,
            c.basis.text()
        );
    }
    let _ = writeln!(md, "\n### How the bands were read\n");
    for q in &expected.quantity {
        let _ = writeln!(md, "- {}: {} → {}.", q.name, q.reading, band_text(q));
    }
    let _ = writeln!(md);
    mesh_section(&mut md, &run, expected)?;
    rotor_frame_section(&mut md, &run);
    grid_section(&mut md, &run)?;
    inconsistencies_section(&mut md, &run);
    let sums = Table::read(&dir.join("run.csv"))?;
    let (sim, wall, fmus) = (
        sums.col("simulated")?[0],
        sums.col("wall")?[0],
        sums.col("in_fmus")?[0],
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

/// The gear-mesh line and its sidebands, for the table's line at a tooth count.
fn mesh_section(md: &mut String, run: &Run, expected: &Expected) -> Result<()> {
    let Some((q, span, signal, tolerance, teeth, rot)) =
        expected.quantity.iter().find_map(|q| match &q.measure {
            Measure::Line {
                signal,
                tolerance,
                teeth: Some(teeth),
                rotation_of: Some(rot),
                ..
            } => Some((q, run.span(&q.window)?, signal, *tolerance, teeth, rot)),
            _ => None,
        })
    else {
        return Ok(());
    };
    let (a, b) = span;
    let x = run.samples(signal, a, b)?.1;
    let dt = run.step(signal)?;
    let z = run
        .parameters
        .as_ref()
        .ok()
        .and_then(|p| p.get(teeth).copied())
        .unwrap_or(f64::NAN);
    let f_mesh = z * mean(run.samples(rot, a, b)?.1) / (2.0 * PI);
    // The supply frequency, searched where the table's frequency row of this phase looks.
    let band = expected.quantity.iter().find_map(|o| match &o.measure {
        Measure::Frequency { lo, hi, .. } if o.window.phase == q.window.phase => Some((*lo, *hi)),
        _ => None,
    });
    let f1 = band.map_or(f64::NAN, |(lo, hi)| dominant_frequency(x, dt, lo, hi, 0.05));
    let ratio = peak_ratio(x, dt, f_mesh, tolerance);
    let sidebands =
        peak_ratio(x, dt, f_mesh - f1, tolerance).max(peak_ratio(x, dt, f_mesh + f1, tolerance));
    let _ = writeln!(
        md,
        "\n## The gear-mesh line\n\nThe line test compares the Welch-averaged spectrum (1 s segments) at the frequency with the same statistic around it, so noise alone reads about 1×. In the window of '{}' ({} teeth × the rotor's rotation frequency: f_c = {f_mesh:.1} Hz) the signal shows {ratio:.1}× at f_c and {sidebands:.1}× at the larger of the sidebands f_c ± f₁ (where a torque ripple at f_c appears in a phase current). The car's mesh-force ripple at f_c is small (a helical pair with a large total contact ratio), the rotor inertia filters it further, and what reaches the speed PI moves the torque reference by far less than the DTC's hysteresis band, so the line stays below the inverter's switching noise: the paper's visible mesh line is not reproduced by this model (README, Deviations).",
        q.name, z
    );
    Ok(())
}

/// The catenary power in each phase the run has, two ways: Eq. (12) as the paper writes it,
/// from the motor's mechanical power with the drive, motor and converter efficiencies
/// (`motor1.P_grid`), and from the motor's own electrical input `P_dc` (its losses are
/// modelled, so only the drive and converter efficiencies apply).
fn grid_section(md: &mut String, run: &Run) -> Result<()> {
    let Ok((t, p)) = run.series("motor1.P_grid") else {
        return Ok(());
    };
    let dc = run.series("motor1.P_dc").ok();
    let get = |name: &str| {
        run.parameters
            .as_ref()
            .ok()
            .and_then(|p| p.get(&format!("motor1.{name}")).copied())
    };
    let grid = match (
        dc,
        get("eta_g"),
        get("eta_i"),
        get("eta_M"),
        get("S_aux"),
        get("cos_phi_aux"),
        get("n_grid_motors"),
    ) {
        (Some(dc), Some(eta_g), Some(eta_i), Some(eta_m), Some(s_aux), Some(cos), Some(n)) => {
            Some((dc, eta_g * eta_i, eta_m, s_aux * cos, n))
        }
        _ => None,
    };
    let _ = writeln!(md, "\n## Grid power, Eq. (12), two ways\n");
    let _ = writeln!(
        md,
        "Catenary power for the motors Eq. (12) counts (`n_grid_motors`) like motor 1, plus the auxiliary load (positive = drawn), mean over each phase after its first second. **Eq. (12)** as the paper writes it: P = n·P_M/(η_g η_M η_i) + S_aux cos φ_aux drawn, n·P_M·η_g η_M η_i − S_aux cos φ_aux fed back, P_M the motor's mechanical power. **From P_dc**: the same with the motor's electrical input P_dc in place of P_M/η_M: the model computes the machine's copper losses itself, so only the drive and converter efficiencies η_g η_i apply, and the motor's efficiency is whatever the model gives (its last column).\n"
    );
    let _ = writeln!(
        md,
        "| phase | Eq. (12) | from P_dc | from P_dc − Eq. (12) | motor efficiency P_M/P_dc (motoring) or P_dc/P_M (generating) |\n|---|---|---|---|---|"
    );
    let p_mech = run.series("motor1.P_mech").ok();
    for (k, (name, start)) in run.phases.iter().enumerate() {
        let end = run.phases.get(k + 1).map_or(run.end, |p| p.1);
        let r = window(t, start + 1.0, end);
        if r.is_empty() {
            continue;
        }
        let eq12 = mean(&p[r.clone()]);
        let (from_dc, efficiency) = match (&grid, &p_mech) {
            (Some(((_, pdc), eta, _, aux, n)), Some((_, pm))) => {
                let pdc = mean(&pdc[r.clone()]);
                let pm = mean(&pm[r.clone()]);
                let drawn = if pdc >= 0.0 {
                    n * pdc / eta
                } else {
                    n * pdc * eta
                };
                let efficiency = if pdc >= 0.0 { pm / pdc } else { pdc / pm };
                (Some(drawn + aux), Some(efficiency))
            }
            _ => (None, None),
        };
        let kw = |x: Option<f64>| x.map_or("—".to_string(), |x| format!("{:.0} kW", x / 1e3));
        let _ = writeln!(
            md,
            "| {name} | {} | {} | {} | {} |",
            kw(Some(eq12)),
            kw(from_dc),
            from_dc.map_or("—".to_string(), |x| format!(
                "{:.0} kW ({:+.1} %)",
                (x - eq12) / 1e3,
                100.0 * (x - eq12) / eq12.abs()
            )),
            efficiency.map_or("—".to_string(), |e| format!("{e:.3}"))
        );
    }
    if let Some((_, _, eta_m, ..)) = grid {
        let _ = writeln!(
            md,
            "\nThe two differ by how far the model's own motor efficiency (last column: what its copper losses leave; it has no iron, friction or stray losses) is from the paper's η_M = {eta_m}, which Eq. (12) applies whatever the load. Where the model's efficiency is the lower, Eq. (12) underestimates the power drawn and overestimates the power fed back; at constant speed the motor delivers little power, its magnetising current's losses are a large share of it, and the auxiliary load S_aux cos φ_aux, the same in both, dominates the catenary power."
        );
    }
    Ok(())
}

/// The rotor currents in rotor coordinates (`motor1.i_rr_a/b/c`, as Figs. 15–17 show
/// them): in each phase, the frequency at which their space vector turns against the slip
/// frequency of the run, the stator current vector's frequency less n_p times the rotor's
/// rotation frequency, and the verdict.
fn rotor_frame_section(md: &mut String, run: &Run) {
    let three = |name: &str| -> Option<(&[f64], [&[f64]; 3])> {
        let (t, a) = run.series(&format!("{name}_a")).ok()?;
        let b = run.series(&format!("{name}_b")).ok()?.1;
        let c = run.series(&format!("{name}_c")).ok()?.1;
        Some((t, [a, b, c]))
    };
    let (Some((t, rr)), Some((_, is)), Ok((tw, omega)), Ok(dt)) = (
        three("motor1.i_rr"),
        three("motor1.i_s"),
        run.series("motor1.omega_rotor"),
        run.step("motor1.i_rr_a"),
    ) else {
        return;
    };
    let n_p = run
        .parameters
        .as_ref()
        .ok()
        .and_then(|p| p.get("motor1.n_p").copied());
    let Some(n_p) = n_p else {
        return;
    };
    let _ = writeln!(
        md,
        "\n## Rotor currents in rotor coordinates\n\nFigs. 15–17 show the rotor currents as the rotor's own phases carry them (`i_rr_a/b/c`): at the slip frequency, well below the stator's. Per phase, from its third second on: the frequency at which the rotor current's space vector turns, against the slip frequency of the run (the stator current vector's frequency less n_p = {n_p} times the rotor's rotation frequency); they agree within 0.01 Hz or 2 %.\n\n| phase | rotor current frequency | slip frequency | stator frequency | agree |\n|---|---|---|---|---|"
    );
    for (k, (name, start)) in run.phases.iter().enumerate() {
        let end = run.phases.get(k + 1).map_or(run.end, |p| p.1);
        let (r, rw) = (window(t, start + 2.0, end), window(tw, start + 2.0, end));
        if r.len() < 4 || rw.is_empty() {
            continue;
        }
        let f_rr = vector_frequency(rr.map(|x| &x[r.clone()]), dt, true);
        let f_s = vector_frequency(is.map(|x| &x[r.clone()]), dt, false);
        let slip = f_s - n_p * mean(&omega[rw]) / (2.0 * PI);
        let agree = (f_rr - slip).abs() <= (0.02 * slip.abs()).max(0.01);
        let _ = writeln!(
            md,
            "| {name} | {f_rr:.3} Hz | {slip:.3} Hz | {f_s:.2} Hz | {} |",
            if agree { "yes" } else { "**no**" }
        );
    }
}

/// The frequency, Hz, at which the space vector of the three phases `abc` (sampled every
/// `dt`) turns: the least-squares slope of its unwrapped angle (positive = forward); with
/// `smoothed` after a 20 ms moving average, for frequencies well below 50 Hz.
fn vector_frequency(abc: [&[f64]; 3], dt: f64, smoothed: bool) -> f64 {
    // With `smoothed`, a 20 ms moving average of each phase first: the switching ripple
    // can carry a small vector (a light load's rotor current) round the origin.
    let m = if smoothed {
        ((0.02 / dt).round() as usize).max(1)
    } else {
        1
    };
    let smooth = |x: &[f64]| -> Vec<f64> {
        let m = m.min(x.len().max(1));
        let mut sum: f64 = x[..m.min(x.len())].iter().sum();
        let mut out = vec![sum / m as f64];
        for k in m..x.len() {
            sum += x[k] - x[k - m];
            out.push(sum / m as f64);
        }
        out
    };
    let [a, b, c] = abc.map(smooth);
    let n = a.len().min(b.len()).min(c.len());
    let (mut last, mut turns) = (0.0, 0.0);
    let (mut st, mut sx, mut stt, mut stx) = (0.0, 0.0, 0.0, 0.0);
    for k in 0..n {
        let angle = (3f64.sqrt() * (b[k] - c[k])).atan2(2.0 * a[k] - b[k] - c[k]);
        if k > 0 {
            let d = angle - last;
            turns -= (d / (2.0 * PI)).round();
        }
        last = angle;
        let (tk, xk) = (k as f64 * dt, angle + 2.0 * PI * turns);
        st += tk;
        sx += xk;
        stt += tk * tk;
        stx += tk * xk;
    }
    let nf = n as f64;
    (nf * stx - st * sx) / (nf * stt - st * st) / (2.0 * PI)
}

/// Where the paper's own numbers disagree, and what we took.
fn inconsistencies_section(md: &mut String, run: &Run) {
    let _ = writeln!(md, "\n## Where the paper disagrees with itself\n");
    let start = |name: &str| run.phases.iter().find(|(n, _)| n == name).map(|p| p.1);
    let braking = start("braking");
    let settled = start("constant 40 km/h");
    let timing = match (braking, settled) {
        (Some(b), Some(s)) => {
            format!(" In this run braking starts at {b:.1} s and 40 km/h is reached at {s:.1} s.")
        }
        _ => String::new(),
    };
    let _ = writeln!(
        md,
        "- **\"stable at around 63 s\"** (Sec. 3, after braking): 100 km/h is reached at 29.3 s and held for 50 s, so braking cannot begin before 79.3 s, and a stable 40 km/h follows it, not 63 s. We take the cycle as the text describes its phases (29.3 s of traction, 50 s at 100 km/h, braking to 40 km/h, 100 s at 40 km/h) and read 63 s as the braking phase's end measured from another origin or a slip of the pen.{timing}\n\
         - **\"153 r/s\" and \"60 r/s\"**: in revolutions per second the car would run at 600 km/h; only rad/s gives 100 and 40 km/h with the gear ratio and a wheel. We take rad/s.\n\
         - **The \"16\" of Eq. (12)** multiplies the traction line only. We read it as the 16 motors of an 8-car train (4 motor cars × 4) and apply it to braking too (`n_grid_motors`).\n\
         - **100 km/h at 153.7 rad/s** needs a 0.86 m wheel with the gear ratio 69/29, which the paper does not give. We take r0 = 0.43 m; the reference of 153 rad/s then gives 99.5 km/h, so our traction phase ends at 99 km/h."
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_table_has_the_papers_21_quantities_and_says_what_each_rests_on() {
        let e = Expected::parse(EXPECTED).unwrap();
        assert_eq!(e.quantity.len(), 21);
        assert_eq!(e.comparison.len(), 1);
        for b in Basis::ALL {
            assert!(e.quantity.iter().any(|q| q.basis == b), "no {b:?} row");
        }
        // At least six motor and DTC parameters were fitted to the paper's figures.
        let mut fitted: Vec<&String> = e
            .quantity
            .iter()
            .filter(|q| q.basis == Basis::Calibrated)
            .flat_map(|q| &q.parameters)
            .collect();
        fitted.sort();
        fitted.dedup();
        assert!(fitted.len() >= 6, "{fitted:?}");
        // Every band contains the paper's value: the first number it prints, or both ends
        // of a range it prints ("71–73 A"); "visible" rows have none.
        for q in &e.quantity {
            let numbers: Vec<f64> = q
                .paper
                .replace('−', "-")
                .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
                .filter_map(|w| w.trim_matches('-').parse::<f64>().ok().map(|x| (w, x)))
                .map(|(w, x)| if w.starts_with('-') { -x } else { x })
                .collect();
            let range = q.paper.contains('–');
            let wanted: &[f64] = match numbers.len() {
                0 => {
                    assert_eq!(q.paper, "visible", "{}: no number in '{}'", q.name, q.paper);
                    &[]
                }
                _ if range => &numbers[..2],
                _ => &numbers[..1],
            };
            let [lo, hi] = q.band;
            for x in wanted {
                assert!(lo <= *x && *x <= hi, "{}: {x} outside [{lo}, {hi}]", q.name);
            }
        }
    }

    #[test]
    fn a_space_vector_turns_at_the_phases_frequency_and_sense() {
        // A balanced set at 2 Hz with a 50 % ripple at 3 kHz, forward and backward.
        let dt = 2e-4;
        for f in [2.0, -2.0, 0.05] {
            let phase = |k: usize, shift: f64| {
                let t = k as f64 * dt;
                10.0 * (2.0 * PI * f * t - shift).cos()
                    + 5.0 * (2.0 * PI * 3000.0 * t + shift).sin()
            };
            let n = 100_000;
            let abc: Vec<Vec<f64>> = [0.0, 2.0 * PI / 3.0, 4.0 * PI / 3.0]
                .iter()
                .map(|&s| (0..n).map(|k| phase(k, s)).collect())
                .collect();
            let got = vector_frequency([&abc[0], &abc[1], &abc[2]], dt, true);
            assert!((got - f).abs() < 1e-3, "{got} Hz against {f} Hz");
        }
    }

    #[test]
    fn a_table_that_cannot_be_measured_is_refused_naming_the_row() {
        let row = |band: &str, window: &str, basis: &str| {
            format!(
                "[[quantity]]\nname = \"q\"\npaper = \"p\"\nfigure = \"f\"\nunit = \"A\"\nband = {band}\nreading = \"r\"\nbasis = {basis}\nmeasure = {{ kind = \"mean\", signal = \"x\" }}\nwindow = {window}\n"
            )
        };
        let good = "{ phase = \"a\", after = 0.0, length = 1.0 }";
        assert!(Expected::parse(&row("[0.0, 1.0]", good, "\"prediction\"")).is_ok());
        let e = Expected::parse(&row("[2.0, 1.0]", good, "\"prediction\"")).unwrap_err();
        assert!(e.contains("'q': band [2, 1] is not a range"), "{e}");
        let both = "{ phase = \"a\", after = 0.0, length = 1.0, before_end = 1.0 }";
        let e = Expected::parse(&row("[0.0, 1.0]", both, "\"prediction\"")).unwrap_err();
        assert!(e.contains("exactly one of length and before_end"), "{e}");
        // A calibrated row that does not name its parameter is refused.
        let e = Expected::parse(&row("[0.0, 1.0]", good, "\"calibrated\"")).unwrap_err();
        assert!(e.contains("names the parameters it rests on"), "{e}");
        let named = "\"calibrated\"\nparameters = [\"T_band\"]\nreason = \"w\"";
        let e = Expected::parse(&row("[0.0, 1.0]", good, named)).unwrap_err();
        assert!(e.contains("'T_band' is not instance.parameter"), "{e}");
        let named = "\"prediction\"\nparameters = [\"m.T_band\"]";
        let e = Expected::parse(&row("[0.0, 1.0]", good, named)).unwrap_err();
        assert!(e.contains("a prediction names no parameters"), "{e}");
        let unknown = format!(
            "{}[[comparison]]\nname = \"c\"\npaper = \"yes\"\nbasis = \"prediction\"\nabove = [[\"q\", \"nope\"]]\n",
            row("[0.0, 1.0]", good, "\"prediction\"")
        );
        assert!(
            Expected::parse(&unknown)
                .unwrap_err()
                .contains("no quantity 'nope'")
        );
    }
}
