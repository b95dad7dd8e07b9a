//! `report.md` for a run of the paper cycle: the paper's results, a data table
//! (`paper/expected.toml`: quantity, paper value, band, basis, how it is measured and over
//! which window of which phase), each computed from the recorded run (`cycle.csv`,
//! `currents.csv`, `phases.csv`, `parameters.csv`, `run.csv` written by `cosim simulate`).
//! A phase the run does not have leaves its rows "not in this run"; nothing else about the
//! cycle is assumed.

use crate::analysis::{
    crossing, dominant_frequency, harmonic, line, mean, peak, peak_ratio, rms, window,
};
use crate::error::{Error, Result};
use crate::recording::{Table, parameters, phases};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// The table shipped with the crate: the paper's quantities.
pub const EXPECTED: &str = include_str!("../expected.toml");

/// The data table of expected results.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Expected {
    pub quantity: Vec<Quantity>,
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
    /// The paper's comparison with another row: this value must also come out above that
    /// row's.
    #[serde(default)]
    pub above: Option<Above>,
}

/// A row whose value the paper places above another's (braking currents above traction's).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Above {
    /// The other row's name.
    pub quantity: String,
    /// By how much: the value must exceed the other's by this fraction of it.
    pub margin: f64,
}

/// What a reason says of a row whose paper effect the model does not give: such a row is
/// never within (a run that gives "within" refuses the table as out of date).
const NOT_REPRODUCED: &str = "not reproduced";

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
    /// The fall of a three-phase set's RMS over the window: over its first `seconds` less
    /// over its last `seconds`.
    Rms3Fall {
        signal: String,
        seconds: f64,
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
    /// A line's ratio over the noise around it, at `teeth` times the rotation frequency of
    /// `rotation_of`.
    Line {
        signal: String,
        tolerance: f64,
        /// A tooth count, named as `instance.parameter` of `parameters.csv`.
        teeth: String,
        rotation_of: String,
    },
    /// A harmonic's amplitude, % of the fundamental (the dominant frequency in [lo, hi]),
    /// at `order` times it, within ±`tolerance` Hz.
    Harmonic {
        signal: String,
        order: f64,
        lo: f64,
        hi: f64,
        tolerance: f64,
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

impl Expected {
    /// Reads and checks a table: bands ordered, windows that name a length or an end, and
    /// comparisons with other rows that exist.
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
        for q in &e.quantity {
            if let Some(above) = &q.above
                && (above.quantity == q.name
                    || !e.quantity.iter().any(|o| o.name == above.quantity))
            {
                return Err(format!(
                    "'{}': above '{}', which is no other quantity",
                    q.name, above.quantity
                ));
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

    /// The RMS of the three phases `signal_a`, `_b`, `_c` within `[a, b)`: per phase,
    /// sqrt((a² + b² + c²)/3), exact for a balanced set whatever the window length.
    fn rms3(&self, signal: &str, a: f64, b: f64) -> Result<f64> {
        let [x, y, z] = self.three(signal, a, b)?;
        Ok(((rms(x).powi(2) + rms(y).powi(2) + rms(z).powi(2)) / 3.0).sqrt())
    }

    /// The value of `m` over the window `[a, b)` of a phase that starts at `phase_start`,
    /// with what the table's cell adds to it; or why this run cannot give it.
    fn measure(&self, m: &Measure, (a, b): (f64, f64), phase_start: f64) -> Result<Measured> {
        let value = |v: f64| Ok(Ok((v, None)));
        match m {
            Measure::Mean { signal } => value(mean(self.samples(signal, a, b)?.1)),
            Measure::HalfRange { signal } => {
                let x = self.samples(signal, a, b)?.1;
                let (lo, hi) = x
                    .iter()
                    .fold((f64::MAX, f64::MIN), |(l, h), &v| (l.min(v), h.max(v)));
                value((hi - lo) / 2.0)
            }
            Measure::Rms3 { signal } => value(self.rms3(signal, a, b)?),
            Measure::Peak3 { signal } => {
                let [x, y, z] = self.three(signal, a, b)?;
                value(peak(x).max(peak(y)).max(peak(z)))
            }
            Measure::Rms3Fall { signal, seconds } => {
                let (first, last) = (
                    self.rms3(signal, a, a + seconds)?,
                    self.rms3(signal, b - seconds, b)?,
                );
                Ok(Ok((
                    first - last,
                    Some(format!(
                        "{first:.1} A over {:.1}–{:.1} s, {last:.1} A over {:.1}–{:.1} s of the phase",
                        a - phase_start,
                        a + seconds - phase_start,
                        b - seconds - phase_start,
                        b - phase_start
                    )),
                )))
            }
            Measure::Frequency { signal, lo, hi } => value(dominant_frequency(
                self.samples(signal, a, b)?.1,
                self.step(signal)?,
                *lo,
                *hi,
                0.05,
            )),
            Measure::Rotation { signal } => value(mean(self.samples(signal, a, b)?.1) / (2.0 * PI)),
            Measure::Crossing { signal, level } => {
                // From the window's start on: the level may be reached as the phase ends.
                let (t, x) = self.samples(signal, a, f64::INFINITY)?;
                value(crossing(t, x, *level, true).map_or(f64::NAN, |tc| tc - phase_start))
            }
            Measure::Line {
                signal,
                tolerance,
                teeth,
                rotation_of,
            } => {
                let params = match &self.parameters {
                    Ok(p) => p,
                    Err(e) => return Ok(Err(e.clone())),
                };
                let z = params
                    .get(teeth)
                    .ok_or_else(|| Error::Data(format!("parameters.csv has no '{teeth}'")))?;
                let f = z * mean(self.samples(rotation_of, a, b)?.1) / (2.0 * PI);
                let x = self.samples(signal, a, b)?.1;
                Ok(line(x, self.step(signal)?, f, *tolerance).map(|(_, ratio)| (ratio, None)))
            }
            Measure::Harmonic {
                signal,
                order,
                lo,
                hi,
                tolerance,
            } => {
                let x = self.samples(signal, a, b)?.1;
                Ok(
                    harmonic(x, self.step(signal)?, *order, (*lo, *hi), *tolerance).map(
                        |(amp, fundamental)| {
                            (
                                100.0 * amp / fundamental,
                                Some(format!(
                                    "{amp:.2} A of {fundamental:.1} A, {:.1} dB",
                                    20.0 * (amp / fundamental).log10()
                                )),
                            )
                        },
                    ),
                )
            }
        }
    }
}

/// A row's value and what the table's cell adds to it, or why the run cannot give it.
type Measured = std::result::Result<(f64, Option<String>), String>;

/// What the run gives for a row of the table.
enum Outcome {
    /// The run has no phase of the row's window.
    Absent,
    /// The run has the phase but cannot give the value: why.
    Unmeasured(String),
    Measured {
        value: f64,
        /// What the table's cell adds to the value.
        detail: Option<String>,
        within: bool,
        /// Why a value inside its band is not within: the paper's comparison fails.
        why_not: Option<String>,
    },
}

/// One row of the report.
struct Row<'a> {
    q: &'a Quantity,
    outcome: Outcome,
}

impl Row<'_> {
    fn within(&self) -> Option<bool> {
        match self.outcome {
            Outcome::Measured { within, .. } => Some(within),
            _ => None,
        }
    }
}

/// Whether `value` of `q` is within: inside its band and, for a row the paper places above
/// another, above `other` (that row's value) by the margin; and why not, when the
/// comparison fails. A row whose reason says the paper's effect is [`NOT_REPRODUCED`] and
/// that comes out within is refused: the table no longer says what the run shows.
fn verdict(
    q: &Quantity,
    value: f64,
    other: Option<f64>,
) -> std::result::Result<(bool, Option<String>), String> {
    let [lo, hi] = q.band;
    let inside = value >= lo && value <= hi;
    let why_not = match (&q.above, other) {
        (Some(above), Some(o)) if value <= o + above.margin * o.abs() => Some(format!(
            "{:+.1} % against {o:.1} {} ('{}'): the paper's effect needs more than {:+.0} %",
            100.0 * (value - o) / o.abs(),
            q.unit,
            above.quantity,
            100.0 * above.margin
        )),
        _ => None,
    };
    let within = inside && why_not.is_none();
    if within
        && q.reason
            .as_deref()
            .is_some_and(|r| r.contains(NOT_REPRODUCED))
    {
        return Err(format!(
            "'{}' is within ({value} {}) though its reason says the paper's effect is {NOT_REPRODUCED}: the table is out of date",
            q.name, q.unit
        ));
    }
    Ok((within, why_not))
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
    // The values first, then the verdicts: a row may be compared with any other.
    let mut measured = Vec::new();
    for q in &expected.quantity {
        let m = match run.span(&q.window) {
            Some(span) => Some(
                run.measure(&q.measure, span, span.0 - q.window.after)
                    .map_err(|e| Error::Data(format!("'{}': {e}", q.name)))?,
            ),
            None => None,
        };
        measured.push(m);
    }
    let value_of = |name: &str| {
        let k = expected.quantity.iter().position(|q| q.name == name)?;
        measured[k].as_ref()?.as_ref().ok().map(|(v, _)| *v)
    };
    let mut rows = Vec::new();
    for (q, m) in expected.quantity.iter().zip(&measured) {
        let outcome = match (m, &q.above) {
            (None, _) => Outcome::Absent,
            (Some(Err(why)), _) => Outcome::Unmeasured(why.clone()),
            (Some(Ok(_)), Some(above)) if value_of(&above.quantity).is_none() => {
                Outcome::Unmeasured(format!("'{}' is not in this run", above.quantity))
            }
            (Some(Ok((value, detail))), above) => {
                let other = above.as_ref().and_then(|a| value_of(&a.quantity));
                let (within, why_not) = verdict(q, *value, other).map_err(Error::Expected)?;
                Outcome::Measured {
                    value: *value,
                    detail: detail.clone(),
                    within,
                    why_not,
                }
            }
        };
        rows.push(Row { q, outcome });
    }

    let mut md = String::new();
    let _ = writeln!(md, "# Paper cycle: results against the paper\n");
    let starts: Vec<String> = run
        .phases
        .iter()
        .map(|(n, t)| format!("{n} at {t:.2} s"))
        .collect();
    let measured: Vec<&Row> = rows.iter().filter(|r| r.within().is_some()).collect();
    let within = measured.iter().filter(|r| r.within() == Some(true)).count();
    let count = |b: Basis| {
        let of: Vec<&&Row> = measured.iter().filter(|r| r.q.basis == b).collect();
        let ok = of.iter().filter(|r| r.within() == Some(true)).count();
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
    // A parameter of parameters.csv, or an input the phases set (a speed reference),
    // recorded: its mean over the row's window.
    let parameter = |name: &str, w: &Window| {
        let given = run.parameters.as_ref().ok().and_then(|p| p.get(name));
        let set = || {
            let (a, b) = run.span(w)?;
            let x = run.samples(name, a, b).ok()?.1;
            (!x.is_empty()).then(|| mean(x))
        };
        match (given, &run.parameters) {
            (Some(x), _) => format!("{name} = {}", fmi_core::error::show(*x)),
            (None, _) if let Some(x) = set() => {
                format!("{name} = {} in this window", fmi_core::error::show(x))
            }
            (None, Ok(_)) => format!("{name} (not in parameters.csv or the recordings)"),
            (None, Err(_)) => name.to_string(),
        }
    };
    for r in &rows {
        let (ours, ok) = match &r.outcome {
            Outcome::Measured {
                value,
                detail,
                within,
                why_not,
            } => (
                format!(
                    "{value:.1} {}{}",
                    r.q.unit,
                    detail.as_ref().map_or(String::new(), |d| format!(" ({d})"))
                ),
                match (within, why_not) {
                    (true, _) => "yes".to_string(),
                    (false, Some(why)) => format!("**no**: {why}"),
                    (false, None) => "**no**".to_string(),
                },
            ),
            Outcome::Unmeasured(why) => (format!("not measured: {why}"), "—".to_string()),
            Outcome::Absent => (
                format!("not in this run (no phase '{}')", r.q.window.phase),
                "—".to_string(),
            ),
        };
        let named: Vec<String> =
            r.q.parameters
                .iter()
                .map(|p| parameter(p, &r.q.window))
                .collect();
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
                teeth,
                rotation_of: rot,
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
    sign_section(md, run);
    Ok(())
}

/// Of the blocks of `block` samples of `p_m` and `p_dc` (their means), how many brake
/// (P_M < 0) while the DC link draws (P_dc > 0), how many motor while it feeds back, and
/// how many blocks there are.
fn disagreements(p_m: &[f64], p_dc: &[f64], block: usize) -> (usize, usize, usize) {
    let (mut drawn, mut fed, mut n) = (0, 0, 0);
    for (m, d) in p_m.chunks_exact(block).zip(p_dc.chunks_exact(block)) {
        let (m, d) = (mean(m), mean(d));
        drawn += usize::from(m < 0.0 && d > 0.0);
        fed += usize::from(d < 0.0 && m > 0.0);
        n += 1;
    }
    (drawn, fed, n)
}

/// Where Eq. (12) on the sign of the mechanical power and on the sign of the power the DC
/// link exchanges differ: the samples and 0.1 s means of each phase in which P_M and P_dc
/// of motor 1 have opposite signs, and, for a braking phase, the speed below which the
/// drive would draw while it brakes (its losses above the braking power).
fn sign_section(md: &mut String, run: &Run) {
    let (Ok((t, p_m)), Ok((_, p_dc)), Ok(dt)) = (
        run.series("motor1.P_mech"),
        run.series("motor1.P_dc"),
        run.step("motor1.P_mech"),
    ) else {
        return;
    };
    let block = ((0.1 / dt).round() as usize).max(1);
    let _ = writeln!(
        md,
        "\n### Where the two ways differ in sign\n\nEq. (12) has a line for power drawn and one for power fed back. Taken on the sign of the mechanical power P_M (as the paper writes it) and on the sign of the power the DC link exchanges, P_dc, the two differ only where P_M and P_dc of a motor have opposite signs: a drive that brakes while its DC link draws (below some speed its losses exceed the braking power), or one that motors while the field gives energy back. Motor 1, in the recorded samples ({:.1} ms apart, each the mean of one communication step) and in their 0.1 s means:\n\n| phase | samples: P_M < 0 < P_dc | samples: P_dc < 0 < P_M | 0.1 s means: P_M < 0 < P_dc | 0.1 s means: P_dc < 0 < P_M | P_dc: mean ± standard deviation |\n|---|---|---|---|---|---|",
        dt * 1e3
    );
    let share =
        |k: usize, n: usize| format!("{k} of {n} ({:.1} %)", 100.0 * k as f64 / n.max(1) as f64);
    let (mut braking, mut agree, mut differ) = (Vec::new(), Vec::new(), Vec::new());
    for (k, (name, start)) in run.phases.iter().enumerate() {
        let end = run.phases.get(k + 1).map_or(run.end, |p| p.1);
        let r = window(t, *start, end);
        if r.is_empty() {
            continue;
        }
        let (m, d) = (&p_m[r.clone()], &p_dc[r.clone()]);
        let (drawn, fed, n) = disagreements(m, d, 1);
        let (drawn_b, fed_b, n_b) = disagreements(m, d, block);
        let spread = (d.iter().map(|x| (x - mean(d)).powi(2)).sum::<f64>() / d.len() as f64).sqrt();
        let _ = writeln!(
            md,
            "| {name} | {} | {} | {} | {} | {:.0} ± {:.0} kW |",
            share(drawn, n),
            share(fed, n),
            share(drawn_b, n_b),
            share(fed_b, n_b),
            mean(d) / 1e3,
            spread / 1e3
        );
        if drawn_b + fed_b == 0 {
            agree.push(name.clone());
        } else {
            differ.push(format!("{name} ({} of {n_b})", drawn_b + fed_b));
        }
        if mean(m) < 0.0 {
            braking.push((name, r));
        }
    }
    let names = |of: &[String]| match of {
        [] => "none".to_string(),
        _ => of.join(", "),
    };
    let _ = writeln!(
        md,
        "\nMost samples that disagree are the switching ripple of the field energy the machine exchanges with its DC link every DTC period (P_dc's spread, last column), which the DC link's capacitor averages. The 0.1 s means agree in sign throughout: {}; some differ in: {}. Where a phase's power is near zero (at constant speed the shaft carries only the running resistance) P_M and P_dc both hover about zero, and the two ways count those few kW on different lines of Eq. (12).",
        names(&agree),
        names(&differ)
    );
    let (Ok((_, torque)), Ok((_, omega)), Ok((_, v))) = (
        run.series("motor1.T_e"),
        run.series("motor1.omega_rotor"),
        run.series("car.v"),
    ) else {
        return;
    };
    for (name, r) in braking {
        let losses = mean(&p_dc[r.clone()]) - mean(&p_m[r.clone()]);
        let t_brake = mean(&torque[r.clone()]);
        let km_h_per_rad_s = 3.6 * mean(&v[r.clone()]) / mean(&omega[r.clone()]);
        let below = losses / t_brake.abs();
        let lowest = omega[r].iter().cloned().fold(f64::INFINITY, f64::min);
        let verdict = if lowest > below {
            "so no braking in this run draws from the line: the paper's cycle brakes only to its 60 rad/s reference"
        } else {
            "so this run brakes where the DC link draws"
        };
        // The drive's own guard against it (the brake fade), where the run has the parameter.
        let fade = run
            .parameters
            .as_ref()
            .ok()
            .and_then(|p| p.get("motor1.omega_fade_start"))
            .map_or(String::new(), |f| {
                format!(
                    " Below omega_fade_start = {f:.2} rad/s ({:.1} km/h) the drive fades its electric brake and applies a braking torque only where it feeds power back, handing the rest of the demand to the friction brake (`T_brake_undelivered`, status bit 256) instead of drawing (README, the drive at its edges).",
                    f * km_h_per_rad_s
                )
            });
        let _ = writeln!(
            md,
            "\nIn '{name}' the motor's losses are P_dc − P_M = {:.1} kW at a mean torque of {t_brake:.0} N·m, so a drive braking at that torque draws from its DC link below ω = {below:.1} rad/s ({:.1} km/h); the rotor's lowest speed in the phase is {lowest:.1} rad/s ({:.1} km/h), {verdict}.{fade}",
            losses / 1e3,
            below * km_h_per_rad_s,
            lowest * km_h_per_rad_s
        );
    }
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
    fn the_shipped_table_says_what_each_row_rests_on() {
        let e = Expected::parse(EXPECTED).unwrap();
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
        // A row whose effect is not reproduced is judged on that effect, not on a band
        // that holds the value without it.
        for q in &e.quantity {
            if q.reason
                .as_deref()
                .is_some_and(|r| r.contains(NOT_REPRODUCED))
            {
                assert!(q.above.is_some(), "{}: judged on its band alone", q.name);
            }
        }
        // Every band contains the paper's value: the first number it prints, or both ends
        // of a range it prints ("71–73 A"); a statement without a number has none.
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
                    let statements = [
                        "visible",
                        "falls as the speed rises",
                        "falls as the speed falls",
                    ];
                    assert!(
                        statements.contains(&q.paper.as_str()),
                        "{}: no number in '{}'",
                        q.name,
                        q.paper
                    );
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
        for other in ["nope", "q"] {
            let above = format!(
                "{}above = {{ quantity = \"{other}\", margin = 0.01 }}\n",
                row("[0.0, 1.0]", good, "\"prediction\"")
            );
            let e = Expected::parse(&above).unwrap_err();
            assert!(
                e.contains(&format!("above '{other}', which is no other quantity")),
                "{e}"
            );
        }
    }

    /// A construction row with the paper's comparison and a reason: its band, 196–216 A.
    fn braking_row(reason: &str) -> Quantity {
        let text = format!(
            "[[quantity]]\nname = \"braking\"\npaper = \"p\"\nfigure = \"f\"\nunit = \"A\"\nband = [196.0, 216.0]\nreading = \"r\"\nbasis = \"construction\"\nparameters = [\"m.Lm\"]\nreason = \"{reason}\"\nmeasure = {{ kind = \"mean\", signal = \"x\" }}\nwindow = {{ phase = \"a\", after = 0.0, length = 1.0 }}\nabove = {{ quantity = \"traction\", margin = 0.01 }}\n[[quantity]]\nname = \"traction\"\npaper = \"p\"\nfigure = \"f\"\nunit = \"A\"\nband = [190.0, 210.0]\nreading = \"r\"\nbasis = \"prediction\"\nmeasure = {{ kind = \"mean\", signal = \"x\" }}\nwindow = {{ phase = \"a\", after = 0.0, length = 1.0 }}\n"
        );
        Expected::parse(&text).unwrap().quantity.remove(0)
    }

    #[test]
    fn a_row_is_within_only_inside_its_band_and_above_the_row_the_paper_puts_below_it() {
        let q = braking_row("the same current");
        // 200.9 A is inside 196–216 A, but 0.1 % above 200.7 A, not the 1 % the row asks.
        let (within, why) = verdict(&q, 200.9, Some(200.7)).unwrap();
        assert!(!within);
        let why = why.unwrap();
        assert!(
            why.contains(&format!("{:+.1} %", 100.0 * 0.2 / 200.7)),
            "{why}"
        );
        assert!(why.contains("'traction'"), "{why}");
        // 206 A against 200 A is 3 % above: within; outside the band it is not.
        assert_eq!(verdict(&q, 206.0, Some(200.0)).unwrap(), (true, None));
        assert_eq!(verdict(&q, 230.0, Some(200.0)).unwrap(), (false, None));
    }

    #[test]
    fn a_within_whose_reason_says_not_reproduced_is_refused() {
        let q = braking_row(
            "the same torque gives the same current: the paper's gap is not reproduced",
        );
        // Not within: what the reason says.
        assert!(!verdict(&q, 200.9, Some(200.7)).unwrap().0);
        // Within: the table no longer says what the run shows.
        let e = verdict(&q, 206.0, Some(200.0)).unwrap_err();
        assert!(e.contains("'braking' is within (206 A) though its reason says the paper's effect is not reproduced"), "{e}");
    }
}
