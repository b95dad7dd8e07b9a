//! # paper: the paper's study on top of the master
//!
//! Everything that knows the paper's models and cycle, kept apart from the master (`cosim`,
//! which knows no model): [`recording`] reads a run's files back; [`report`] compares a paper-cycle run with the paper's results,
//! from the data table `expected.toml`; [`plots`] draws the paper's figures; [`high_speed`]
//! reports the high-speed run; [`gear_fault`] the motor current signature of the gears'
//! excitations; [`envelope`] sweeps the motor's torque–speed envelope;
//! [`analysis`] holds the signal tools (RMS, windows, Welch spectra, spectral lines).

pub mod analysis;
pub mod envelope;
pub mod error;
pub mod gear_fault;
pub mod high_speed;
pub mod plots;
pub mod recording;
pub mod report;
