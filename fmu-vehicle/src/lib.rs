//! # MotorCar
//!
//! The paper's motor car (Section 2.1, Tables 1–2) as an FMI 2.0 Co-Simulation FMU: 66
//! mechanical DOF ([`dynamics::dof`]), force elements and geometry ([`setup`]), the helical
//! gear pair after ISO 21771 / ISO 6336-1 ([`gear`]), Hertz contact ([`hertz`]) and Polach
//! creep forces ([`creep`]), integrated by fixed-step RK4 inside `doStep` ([`model`]).
//! The formulation follows `vehicle-model.md`; the equation sheet is `doc/equations.html`.
//!
//! Coupling interface: inputs `T_m1…T_m4` (N·m, positive = traction); outputs
//! `omega_m1…omega_m4` (rad/s), `v` (m/s), `x` (m), and many diagnostics.

pub mod creep;
pub mod dynamics;
pub mod gear;
pub mod hertz;
pub mod model;
pub mod setup;
pub mod variables;

pub use model::MotorCar;

/// The equation sheet, the fixed part of `documentation/index.html`.
pub const EQUATIONS_HTML: &str = include_str!("../doc/equations.html");

fmi2::export_fmu!(MotorCar);
