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
    pub basis: Basis,
    /// Which parameter was chosen to give the figure (for `basis = "set"`).
    #[serde(default)]
    pub reason: Option<String>,
    pub measure: Measure,
    pub window: Window,
}

/// Whether our value is a prediction, or a parameter was chosen to give it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Basis {
    Set,
    Prediction,
}

impl Basis {
    fn text(self) -> &'static str {
        match self {
            Basis::Set => "set",
            Basis::Prediction => "prediction",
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
            if q.basis == Basis::Set && q.reason.is_none() {
                return Err(format!(
                    "'{}': a quantity set by a parameter says which (reason)",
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
    let _ = writeln!(
        md,
        "Computed by `paper report` from the run in this folder against `paper/expected.toml` (phases: {}; end {end:.2} s). Basis: **set** where a parameter was chosen to give the paper's figure (no prediction: the reason says which), **prediction** otherwise.\n",
        starts.join(", ")
    );
    let _ = writeln!(
        md,
        "| quantity | paper | ours | band | within | basis |\n|---|---|---|---|---|---|"
    );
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
        let basis = match (&r.q.basis, &r.q.reason) {
            (Basis::Set, Some(why)) => format!("set: {why}"),
            (b, _) => b.text().to_string(),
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
            .map(|[a, b]| Some(value_of(a)? > value_of(b)?))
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
    let measured: Vec<&Row> = rows.iter().filter(|r| r.value.is_some()).collect();
    let within = measured.iter().filter(|r| r.ok() == Some(true)).count();
    let predictions = measured
        .iter()
        .filter(|r| r.q.basis == Basis::Prediction)
        .count();
    let predicted_within = measured
        .iter()
        .filter(|r| r.q.basis == Basis::Prediction && r.ok() == Some(true))
        .count();
    let _ = writeln!(
        md,
        "\n{within} of {} quantities within their band ({predicted_within} of the {predictions} predictions; the other {} rows were set by a parameter).{}",
        measured.len(),
        measured.len() - predictions,
        if measured.len() < rows.len() {
            format!(
                " {} not in this run or not measured.",
                rows.len() - measured.len()
            )
        } else {
            String::new()
        }
    );
    mesh_section(&mut md, &run, expected)?;
    grid_section(&mut md, &run)?;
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

/// The catenary power of Eq. (12) in each phase the run has.
fn grid_section(md: &mut String, run: &Run) -> Result<()> {
    let Ok((t, p)) = run.series("motor1.P_grid") else {
        return Ok(());
    };
    let _ = writeln!(md, "\n## Grid power, Eq. (12)\n");
    let _ = writeln!(
        md,
        "Catenary power for the motors Eq. (12) counts (`n_grid_motors`) like motor 1, plus the auxiliary load (positive = drawn), mean over each phase after its first second:\n"
    );
    for (k, (name, start)) in run.phases.iter().enumerate() {
        let end = run.phases.get(k + 1).map_or(run.end, |p| p.1);
        let r = window(t, start + 1.0, end);
        if !r.is_empty() {
            let _ = writeln!(md, "- {name}: {:.0} kW", mean(&p[r]) / 1e3);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_table_has_the_papers_21_quantities_and_says_what_was_set() {
        let e = Expected::parse(EXPECTED).unwrap();
        assert_eq!(e.quantity.len(), 21);
        assert_eq!(e.comparison.len(), 1);
        let set = e.quantity.iter().filter(|q| q.basis == Basis::Set).count();
        assert!(set > 0 && set < 21);
    }

    #[test]
    fn a_table_that_cannot_be_measured_is_refused_naming_the_row() {
        let row = |band: &str, window: &str, basis: &str| {
            format!(
                "[[quantity]]\nname = \"q\"\npaper = \"p\"\nfigure = \"f\"\nunit = \"A\"\nband = {band}\nbasis = {basis}\nmeasure = {{ kind = \"mean\", signal = \"x\" }}\nwindow = {window}\n"
            )
        };
        let good = "{ phase = \"a\", after = 0.0, length = 1.0 }";
        assert!(Expected::parse(&row("[0.0, 1.0]", good, "\"prediction\"")).is_ok());
        let e = Expected::parse(&row("[2.0, 1.0]", good, "\"prediction\"")).unwrap_err();
        assert!(e.contains("'q': band [2, 1] is not a range"), "{e}");
        let both = "{ phase = \"a\", after = 0.0, length = 1.0, before_end = 1.0 }";
        let e = Expected::parse(&row("[0.0, 1.0]", both, "\"prediction\"")).unwrap_err();
        assert!(e.contains("exactly one of length and before_end"), "{e}");
        let e = Expected::parse(&row("[0.0, 1.0]", good, "\"set\"")).unwrap_err();
        assert!(e.contains("says which (reason)"), "{e}");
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
