//! Figures of a run computed while it runs, without keeping its recordings: the value at the
//! end, the minimum, maximum, mean, RMS or standard deviation of one or more variables over
//! a window, their time integral, the first time a condition holds, the ratio of a
//! harmonic of a signal to its fundamental, and the time or the number of steps in which a
//! status bit is set.
//!
//! Every variable is a Real, an Integer or a Boolean (0 or 1), seen as the f64 the master's
//! cache holds it as (exact for the last two).
//!
//! A metric sees the values at every communication point t_k = k·h of its window, the
//! instant of a phase change belonging to both phases, and:
//! - `final`: the last sample; `min` / `max`: the extremum over every sample of every
//!   variable named; `mean`: their arithmetic mean; `rms`: √(mean of squares); `std`: the
//!   population standard deviation (Welford's recurrence), e.g. a torque ripple;
//! - `integral`: the trapezoidal rule over the samples, e.g. `P_dc` to an energy, J;
//! - `first`: the time from the start of the window's phase (of the run, without a phase)
//!   to the first sample of the window where a condition (`car.v >= 27.5`), or any of a
//!   list of them, holds, s; no value if none ever does;
//! - `harmonic`: |X_n| / |X_1| of `x` against a frequency variable f (Hz): the phase
//!   θ advances by 2π·f·Δt from sample to sample with the f of the earlier one, and
//!   X_n = Σ x·e^{-jnθ} over the window (a rectangular window that follows the supply
//!   frequency: the fundamental's leakage into order n is of the order of
//!   1/(π·n·cycles), 3e-4 for the 5th over 200 cycles); no value over less than one period
//!   (a frequency of 0, a window too short);
//! - `bit_time` / `bit_steps`: the time, s, or the number of steps in which `bit` (a power
//!   of two) is set in an Integer variable, or in any of a list (a Boolean counts as 0 or 1,
//!   so `bit = 1` is the time it is true). A step is the interval between two consecutive
//!   samples of the window, and counts when the bit is set in the value at its end (a
//!   status output describes the step it ends, as TractionMotor's `status` does), so the
//!   window's first sample only opens it; `bit_time` sums those steps' lengths.
//!
//! `abs = true` takes |x| before any of the reductions but `first` and `harmonic`.
//! A window is a phase (default: the whole run) less `from` seconds at its start, at most
//! `to` seconds after its start; times are seconds from the phase's start.
//!
//! [`Metrics`] is fed either by the master as it steps (each variable read after each step
//! of its instance) or by [`Metrics::from_recording`] from a recording of every sample, so
//! that both give the same numbers bit for bit.

use crate::md::Type;
use crate::scenario::Condition;
use serde::Deserialize;

/// One or several variables, as the sweep file names them.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum Vars {
    One(String),
    Many(Vec<String>),
}

impl Vars {
    fn list(&self) -> Vec<String> {
        match self {
            Vars::One(v) => vec![v.trim().to_string()],
            Vars::Many(v) => v.iter().map(|s| s.trim().to_string()).collect(),
        }
    }
}

/// A metric as the sweep file writes it: a name, exactly one of the kinds with its
/// variable(s), and a window.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MetricSpec {
    /// Its column in the table of cases.
    pub name: String,
    #[serde(rename = "final")]
    pub final_value: Option<Vars>,
    pub min: Option<Vars>,
    pub max: Option<Vars>,
    pub mean: Option<Vars>,
    pub rms: Option<Vars>,
    pub std: Option<Vars>,
    pub integral: Option<Vars>,
    /// A condition `instance.variable OP value`, or a list of them (any).
    pub first: Option<Vars>,
    /// The signal whose harmonic is measured, with `order` and `frequency`.
    pub harmonic: Option<String>,
    pub order: Option<u32>,
    /// The variable holding the fundamental frequency, Hz.
    pub frequency: Option<String>,
    /// An Integer (or a list: any of them) whose `bit` is watched: the time it is set, s …
    pub bit_time: Option<Vars>,
    /// … or the number of steps in which it is set.
    pub bit_steps: Option<Vars>,
    /// The bit of a `bit_time` or `bit_steps`: a power of two from 1 to 2^30.
    pub bit: Option<i64>,
    #[serde(default)]
    pub abs: bool,
    /// The phase the window lies in (default: the whole run).
    pub phase: Option<String>,
    /// Seconds after the phase's start at which the window opens (default 0).
    pub from: Option<f64>,
    /// Seconds after the phase's start at which the window closes (default: its end).
    pub to: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Reduce {
    Final,
    Min,
    Max,
    Mean,
    Rms,
    Std,
    Integral,
}

#[derive(Debug, Clone)]
enum Kind {
    Reduce(Reduce),
    First(Vec<Condition>),
    Harmonic(u32),
    /// The steps in which `mask` is set: their total length if `time`, else their number.
    Bit {
        mask: i32,
        time: bool,
    },
}

/// The highest bit a `bit` metric watches: an Int32's highest positive power of two.
const HIGHEST_BIT: i64 = 1 << 30;

impl MetricSpec {
    /// The kind and the variables it reads (for `harmonic`: the signal, then the
    /// frequency), or why the spec is not one metric.
    fn kind(&self) -> Result<(Kind, Vec<String>), String> {
        let name = &self.name;
        let mut kinds = Vec::new();
        let reductions = [
            (Reduce::Final, &self.final_value, "final"),
            (Reduce::Min, &self.min, "min"),
            (Reduce::Max, &self.max, "max"),
            (Reduce::Mean, &self.mean, "mean"),
            (Reduce::Rms, &self.rms, "rms"),
            (Reduce::Std, &self.std, "std"),
            (Reduce::Integral, &self.integral, "integral"),
        ];
        for (r, vars, word) in reductions {
            if let Some(v) = vars {
                let list = v.list();
                if list.is_empty() {
                    return Err(format!("metric '{name}': {word} names no variable"));
                }
                if list.len() > 1 && !matches!(r, Reduce::Min | Reduce::Max) {
                    return Err(format!(
                        "metric '{name}': {word} takes one variable (min and max take a list)"
                    ));
                }
                kinds.push((Kind::Reduce(r), list));
            }
        }
        if let Some(c) = &self.first {
            let c = c
                .list()
                .iter()
                .map(|c| Condition::parse(c).map_err(|m| format!("metric '{name}': {m}")))
                .collect::<Result<Vec<_>, _>>()?;
            if c.is_empty() {
                return Err(format!("metric '{name}': first names no condition"));
            }
            let v = c.iter().map(|c| c.variable.clone()).collect();
            kinds.push((Kind::First(c), v));
        }
        if let Some(x) = &self.harmonic {
            let order = self
                .order
                .filter(|&n| (2..=1000).contains(&n))
                .ok_or_else(|| {
                    format!("metric '{name}': harmonic needs an order from 2 to 1000")
                })?;
            let f = self.frequency.as_deref().ok_or_else(|| {
                format!("metric '{name}': harmonic needs a frequency variable (Hz)")
            })?;
            kinds.push((
                Kind::Harmonic(order),
                vec![x.trim().to_string(), f.trim().to_string()],
            ));
        } else if self.order.is_some() || self.frequency.is_some() {
            return Err(format!(
                "metric '{name}': order and frequency belong to a harmonic"
            ));
        }
        for (vars, time, word) in [
            (&self.bit_time, true, "bit_time"),
            (&self.bit_steps, false, "bit_steps"),
        ] {
            let Some(v) = vars else { continue };
            let list = v.list();
            if list.is_empty() {
                return Err(format!("metric '{name}': {word} names no variable"));
            }
            let mask = match self.bit {
                Some(b) if (1..=HIGHEST_BIT).contains(&b) && b & (b - 1) == 0 => b as i32,
                Some(b) => {
                    return Err(format!(
                        "metric '{name}': bit = {b} is not a power of two from 1 to 2^30 ({HIGHEST_BIT})"
                    ));
                }
                None => {
                    return Err(format!(
                        "metric '{name}': {word} needs a bit (a power of two: 1, 2, 4, …)"
                    ));
                }
            };
            kinds.push((Kind::Bit { mask, time }, list));
        }
        if self.bit.is_some() && self.bit_time.is_none() && self.bit_steps.is_none() {
            return Err(format!(
                "metric '{name}': bit belongs to bit_time or bit_steps"
            ));
        }
        if self.abs && !matches!(kinds.first(), Some((Kind::Reduce(_), _))) {
            return Err(format!(
                "metric '{name}': abs applies to final, min, max, mean, rms, std and integral"
            ));
        }
        let from = self.from.unwrap_or(0.0);
        if !(from >= 0.0 && from.is_finite()) {
            return Err(format!(
                "metric '{name}': from = {from} must be >= 0 and finite"
            ));
        }
        if let Some(to) = self.to {
            if !(to > from && to.is_finite()) {
                return Err(format!(
                    "metric '{name}': to = {to} must be finite and after from = {from}"
                ));
            }
        }
        match kinds.len() {
            1 => Ok(kinds.remove(0)),
            0 => Err(format!(
                "metric '{name}' needs one of final, min, max, mean, rms, std, integral, first, harmonic, bit_time, bit_steps"
            )),
            _ => Err(format!("metric '{name}' names more than one kind")),
        }
    }

    /// Every variable the metric reads (checked against the model descriptions).
    pub fn variables(&self) -> Result<Vec<String>, String> {
        self.kind().map(|(_, v)| v)
    }

    /// Whether `variable`, one the metric reads, may be of the type `ty` (`None`: a type
    /// the master does not exchange): any exchanged type, an Integer or a Boolean for the
    /// bits of `bit_time` and `bit_steps`.
    pub fn check_type(&self, variable: &str, ty: Option<Type>) -> Result<(), String> {
        let name = &self.name;
        let bits = matches!(self.kind(), Ok((Kind::Bit { .. }, _)));
        match ty {
            Some(Type::Real) if bits => Err(format!(
                "metric '{name}': '{variable}' is Real: bit_time and bit_steps watch an Integer (or a Boolean)"
            )),
            Some(_) => Ok(()),
            None => Err(format!(
                "metric '{name}': '{variable}' is not a scalar Real, Integer or Boolean"
            )),
        }
    }
}

/// What a metric has seen so far.
#[derive(Debug, Clone, Default)]
struct Acc {
    n: u64,
    mean: f64,
    /// Welford's sum of squared deviations.
    m2: f64,
    sum_sq: f64,
    min: f64,
    max: f64,
    last: f64,
    integral: f64,
    /// The previous sample's time and value (integral), or frequency (harmonic).
    prev: Option<(f64, f64)>,
    first: Option<f64>,
    /// Steps in which a bit was set (`bit_steps`).
    steps: u64,
    theta: f64,
    fundamental: (f64, f64),
    harmonic: (f64, f64),
}

struct Metric {
    kind: Kind,
    /// Where each variable's value is in the values given to [`Metrics::observe`].
    slots: Vec<usize>,
    abs: bool,
    phase: Option<usize>,
    from: f64,
    to: Option<f64>,
    acc: Acc,
}

/// The metrics of one run.
pub struct Metrics {
    names: Vec<String>,
    metrics: Vec<Metric>,
}

/// How close a time must be to a window's edge to count as on it (times are k·h).
fn on_or_after(t: f64, edge: f64) -> bool {
    t >= edge - 1e-9 * edge.abs().max(1.0)
}

impl Metrics {
    /// The metrics of `specs`, with `phases` the run's phase names in order and `slot`
    /// giving each variable's place in the values [`Metrics::observe`] receives.
    pub fn new(
        specs: &[MetricSpec],
        phases: &[String],
        mut slot: impl FnMut(&str) -> Result<usize, String>,
    ) -> Result<Metrics, String> {
        let mut metrics = Vec::new();
        for s in specs {
            let (kind, vars) = s.kind()?;
            let phase =
                match &s.phase {
                    Some(p) => Some(phases.iter().position(|q| q == p).ok_or_else(|| {
                        format!("metric '{}': the run has no phase '{p}'", s.name)
                    })?),
                    None => None,
                };
            let slots = vars
                .iter()
                .map(|v| slot(v))
                .collect::<Result<Vec<_>, _>>()?;
            metrics.push(Metric {
                kind,
                slots,
                abs: s.abs,
                phase,
                from: s.from.unwrap_or(0.0),
                to: s.to,
                acc: Acc {
                    min: f64::INFINITY,
                    max: f64::NEG_INFINITY,
                    ..Acc::default()
                },
            });
        }
        Ok(Metrics {
            names: specs.iter().map(|s| s.name.clone()).collect(),
            metrics,
        })
    }

    /// The sample at time `t`: `phases` are the phases that hold this instant with their
    /// start times (two at a phase change: the one ending, then the one beginning).
    pub fn observe(&mut self, t: f64, phases: &[(usize, f64)], values: &[f64]) {
        for m in &mut self.metrics {
            let start = match m.phase {
                None => Some(0.0),
                Some(p) => phases.iter().find(|(q, _)| *q == p).map(|&(_, s)| s),
            };
            let Some(start) = start else { continue };
            if !on_or_after(t, start + m.from) {
                continue;
            }
            if m.to.is_some_and(|to| !on_or_after(start + to, t)) {
                continue;
            }
            // A phase change shows its instant twice to a whole-run metric: once is enough.
            if m.phase.is_none() && m.acc.n > 0 && m.acc.prev.is_some_and(|(tp, _)| tp == t) {
                continue;
            }
            m.sample(t, start, values);
        }
    }

    /// Each metric's name and value (`None`: no sample in its window, a condition that
    /// never held, a harmonic of a signal without fundamental).
    pub fn values(&self) -> Vec<(String, Option<f64>)> {
        self.names
            .iter()
            .zip(&self.metrics)
            .map(|(n, m)| (n.clone(), m.value()))
            .collect()
    }

    /// The metrics of `specs` from recorded samples: `columns` are the recording's column
    /// names (`time` first), `rows` its rows, `phase_starts` the phases' names and start
    /// times in order (`phases.csv`). Gives what the run itself would have given if the
    /// recording holds every communication point.
    pub fn from_recording(
        specs: &[MetricSpec],
        phase_starts: &[(String, f64)],
        columns: &[String],
        rows: impl Iterator<Item = Vec<f64>>,
    ) -> Result<Vec<(String, Option<f64>)>, String> {
        let names: Vec<String> = phase_starts.iter().map(|(n, _)| n.clone()).collect();
        let mut m = Metrics::new(specs, &names, |v| {
            columns
                .iter()
                .position(|c| c == v)
                .ok_or_else(|| format!("the recording has no column '{v}'"))
        })?;
        let mut current = 0usize;
        for row in rows {
            let t = row[0];
            while phase_starts.get(current + 1).is_some_and(|(_, s)| *s <= t) {
                current += 1;
            }
            let mut holding = Vec::with_capacity(2);
            let start = phase_starts.get(current).map_or(0.0, |p| p.1);
            // The instant of a change belongs to the phase that ends there too.
            if current > 0 && start == t {
                holding.push((current - 1, phase_starts[current - 1].1));
            }
            holding.push((current, start));
            m.observe(t, &holding, &row);
        }
        Ok(m.values())
    }
}

impl Metric {
    fn sample(&mut self, t: f64, start: f64, values: &[f64]) {
        let a = &mut self.acc;
        match &self.kind {
            Kind::Reduce(r) => {
                for &s in &self.slots {
                    let x = if self.abs { values[s].abs() } else { values[s] };
                    a.n += 1;
                    let d = x - a.mean;
                    a.mean += d / a.n as f64;
                    a.m2 += d * (x - a.mean);
                    a.sum_sq += x * x;
                    a.min = a.min.min(x);
                    a.max = a.max.max(x);
                    a.last = x;
                    if *r == Reduce::Integral {
                        if let Some((tp, xp)) = a.prev {
                            a.integral += 0.5 * (x + xp) * (t - tp);
                        }
                    }
                    a.prev = Some((t, x));
                }
            }
            Kind::First(conditions) => {
                a.n += 1;
                let holds = conditions
                    .iter()
                    .zip(&self.slots)
                    .any(|(c, &s)| c.holds(values[s]));
                if a.first.is_none() && holds {
                    a.first = Some(t - start);
                }
                a.prev = Some((t, 0.0));
            }
            Kind::Bit { mask, .. } => {
                let set = self.slots.iter().any(|&s| (values[s] as i32) & mask != 0);
                // A step of the window ends here (the first sample only opens it).
                if let Some((tp, _)) = a.prev.filter(|_| set) {
                    a.steps += 1;
                    a.integral += t - tp;
                }
                a.n += 1;
                a.prev = Some((t, 0.0));
            }
            Kind::Harmonic(order) => {
                let (x, f) = (values[self.slots[0]], values[self.slots[1]]);
                if let Some((tp, fp)) = a.prev {
                    a.theta += std::f64::consts::TAU * fp * (t - tp);
                }
                a.n += 1;
                let (s1, c1) = a.theta.sin_cos();
                let (sn, cn) = (f64::from(*order) * a.theta).sin_cos();
                a.fundamental.0 += x * c1;
                a.fundamental.1 -= x * s1;
                a.harmonic.0 += x * cn;
                a.harmonic.1 -= x * sn;
                a.prev = Some((t, f));
            }
        }
    }

    fn value(&self) -> Option<f64> {
        let a = &self.acc;
        if a.n == 0 {
            return None;
        }
        match &self.kind {
            Kind::Reduce(r) => Some(match r {
                Reduce::Final => a.last,
                Reduce::Min => a.min,
                Reduce::Max => a.max,
                Reduce::Mean => a.mean,
                Reduce::Rms => (a.sum_sq / a.n as f64).sqrt(),
                Reduce::Std => (a.m2 / a.n as f64).sqrt(),
                Reduce::Integral => a.integral,
            }),
            Kind::First(_) => a.first,
            Kind::Bit { time: true, .. } => Some(a.integral),
            Kind::Bit { time: false, .. } => Some(a.steps as f64),
            // Less than one period of the fundamental (a frequency of 0, a window too
            // short) resolves no harmonic.
            Kind::Harmonic(_) => {
                let one = a.fundamental.0.hypot(a.fundamental.1);
                (one > 0.0 && a.theta.abs() >= std::f64::consts::TAU)
                    .then(|| a.harmonic.0.hypot(a.harmonic.1) / one)
            }
        }
    }
}
