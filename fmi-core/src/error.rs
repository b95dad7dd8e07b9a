//! Errors inside the export layer and the models. The FMI status appears only at the C
//! boundary; inside, everything is a `Result`.

use thiserror::Error;

/// A number for a message: plain in the everyday range, else in exponent form (1e300 and
/// 1e-12, not 301 digits or twelve zeros).
pub fn show(x: f64) -> String {
    let a = x.abs();
    if x.is_finite() && a != 0.0 && !(1e-4..1e7).contains(&a) {
        format!("{x:e}")
    } else {
        x.to_string()
    }
}

/// What a model reports to the export layer. Every variant names its culprit.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    /// A parameter outside its physical range, found when Initialization Mode ends.
    #[error("parameter '{name}' = {value} is invalid: expected {expected}")]
    Parameter {
        name: &'static str,
        value: String,
        expected: String,
    },
    /// A non-finite or out-of-range input found at a step; nothing was stepped.
    #[error("input '{name}' = {value} is invalid: expected {expected}")]
    Input {
        name: &'static str,
        value: String,
        expected: String,
    },
    /// The integration produced a non-finite state; the instance cannot continue.
    #[error("integration diverged at t = {time} s: {what} is not finite")]
    Diverged { time: f64, what: &'static str },
    /// Anything else, stated in words.
    #[error("{0}")]
    Other(String),
}

impl ModelError {
    /// Whether the instance may continue after this error (nothing was changed).
    pub fn is_recoverable(&self) -> bool {
        matches!(
            self,
            ModelError::Parameter { .. } | ModelError::Input { .. }
        )
    }
}

/// A call that the export layer refuses before the model sees it.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CallError {
    #[error("illegal call sequence: {function} is not allowed in state {state}")]
    IllegalState {
        function: &'static str,
        state: &'static str,
    },
    #[error("{function}: argument '{argument}' is a null pointer")]
    Null {
        function: &'static str,
        argument: &'static str,
    },
    #[error("{function}: unknown {kind} value reference {vr}")]
    UnknownVr {
        function: &'static str,
        kind: &'static str,
        vr: u32,
    },
    #[error("{function}: variable '{name}' ({causality}, {variability}) cannot be set {when}")]
    NotSettable {
        function: &'static str,
        name: &'static str,
        causality: &'static str,
        variability: &'static str,
        when: &'static str,
    },
    #[error("{function}: {message}")]
    Invalid {
        function: &'static str,
        message: String,
    },
    #[error("{function}: {error}")]
    Model {
        function: &'static str,
        error: ModelError,
    },
    #[error("{function}: {message}")]
    Unsupported {
        function: &'static str,
        message: &'static str,
    },
}

/// Errors reading a serialized FMU state.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StateError {
    #[error("serialized FMU state is truncated: needed {needed} more bytes at offset {offset}")]
    Truncated { offset: usize, needed: usize },
    #[error("serialized FMU state is not for this model (expected GUID {expected}, found {found})")]
    WrongModel { expected: String, found: String },
    #[error("serialized FMU state is malformed: {0}")]
    Malformed(String),
}
