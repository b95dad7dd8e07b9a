//! The TOML scenario: FMUs, instances with parameter overrides, connections, the
//! algorithm and step, phases (each sets inputs and ends on a duration or a condition), and
//! what to record how often.

use crate::error::{Error, Result};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    /// Instances step one after the other in `order`, each seeing the outputs its
    /// predecessors produced in this step.
    #[default]
    GaussSeidel,
    /// All instances step from the outputs of the previous communication point.
    Jacobi,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InstanceSpec {
    pub name: String,
    pub fmu: String,
    #[serde(default)]
    pub parameters: BTreeMap<String, toml::Value>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    /// Communication step, s.
    pub step: f64,
    #[serde(default)]
    pub algorithm: Algorithm,
    /// Stepping order for Gauss–Seidel (default: the order of `instances`).
    #[serde(default)]
    pub order: Vec<String>,
    /// Hard stop, s, whatever the phases say.
    pub stop_time: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Phase {
    pub name: String,
    /// Inputs set when the phase begins: `"instance.variable" = value`.
    #[serde(default)]
    pub set: BTreeMap<String, f64>,
    /// The phase ends after this many seconds …
    pub duration: Option<f64>,
    /// … or when this condition holds: `"instance.variable >= value"` (also <=, >, <).
    pub until: Option<String>,
    /// With `until`: give up (error) after this many seconds.
    pub timeout: Option<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Record {
    /// CSV file name in the output directory.
    pub file: String,
    /// Sampling interval, s: a multiple of the communication step.
    pub interval: f64,
    pub variables: Vec<String>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// FMU paths, relative to the scenario file.
    pub fmus: BTreeMap<String, PathBuf>,
    pub instances: Vec<InstanceSpec>,
    /// `"source.output -> target.input"`.
    #[serde(default)]
    pub connections: Vec<String>,
    pub simulation: Simulation,
    #[serde(default)]
    pub phases: Vec<Phase>,
    #[serde(default)]
    pub record: Vec<Record>,
}

impl Scenario {
    pub fn load(path: &Path) -> Result<Scenario> {
        let err = |message: String| Error::Scenario {
            path: path.display().to_string(),
            message,
        };
        let text = std::fs::read_to_string(path).map_err(|e| err(format!("cannot read: {e}")))?;
        let mut s: Scenario =
            toml::from_str(&text).map_err(|e| err(e.to_string().replace('\n', " ")))?;
        let base = path.parent().unwrap_or(Path::new("."));
        for p in s.fmus.values_mut() {
            if p.is_relative() {
                *p = base.join(&*p);
            }
        }
        s.check().map_err(err)?;
        Ok(s)
    }

    /// What a scenario must satisfy beyond its TOML shape (checked on loading, and again
    /// after command-line overrides).
    pub fn check(&self) -> std::result::Result<(), String> {
        let sim = &self.simulation;
        if !(sim.step > 0.0 && sim.step.is_finite()) {
            return Err(format!("simulation.step = {} must be > 0", sim.step));
        }
        if !(sim.stop_time > 0.0 && sim.stop_time.is_finite()) {
            return Err(format!(
                "simulation.stop_time = {} must be > 0",
                sim.stop_time
            ));
        }
        match self
            .phases
            .iter()
            .find(|ph| ph.duration.is_none() && ph.until.is_none())
        {
            Some(ph) => Err(format!(
                "phase '{}' needs a duration or an until condition",
                ph.name
            )),
            None => Ok(()),
        }
    }

    /// A command-line override `instance.parameter=value`: the value is read as TOML
    /// (`35100.0`, `1`, `true`) and replaces or adds that instance's parameter.
    pub fn set_parameter(&mut self, assignment: &str) -> std::result::Result<(), String> {
        let bad = || format!("--set '{assignment}' is not instance.parameter=value");
        let (target, value) = assignment.split_once('=').ok_or_else(bad)?;
        let (instance, name) = split_ref(target).ok_or_else(bad)?;
        let value: toml::Value = format!("x = {}", value.trim())
            .parse::<toml::Table>()
            .ok()
            .and_then(|mut t| t.remove("x"))
            .ok_or_else(|| format!("--set '{assignment}': '{}' is not a value", value.trim()))?;
        let spec = self
            .instances
            .iter_mut()
            .find(|i| i.name == instance)
            .ok_or_else(|| format!("--set '{assignment}': unknown instance '{instance}'"))?;
        spec.parameters.insert(name.trim().to_string(), value);
        Ok(())
    }
}

/// `instance.variable` split at the first dot.
pub fn split_ref(s: &str) -> Option<(&str, &str)> {
    s.trim().split_once('.')
}

/// A parsed condition `instance.variable OP value`.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    pub variable: String,
    pub op: Op,
    pub value: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    Ge,
    Le,
    Gt,
    Lt,
}

impl Condition {
    pub fn parse(s: &str) -> std::result::Result<Condition, String> {
        for (tok, op) in [(">=", Op::Ge), ("<=", Op::Le), (">", Op::Gt), ("<", Op::Lt)] {
            if let Some((l, r)) = s.split_once(tok) {
                let value = r
                    .trim()
                    .parse()
                    .map_err(|_| format!("condition '{s}': '{}' is not a number", r.trim()))?;
                return Ok(Condition {
                    variable: l.trim().to_string(),
                    op,
                    value,
                });
            }
        }
        Err(format!("condition '{s}' needs one of >=, <=, >, <"))
    }

    pub fn holds(&self, x: f64) -> bool {
        match self.op {
            Op::Ge => x >= self.value,
            Op::Le => x <= self.value,
            Op::Gt => x > self.value,
            Op::Lt => x < self.value,
        }
    }
}
