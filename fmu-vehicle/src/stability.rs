//! Linear lateral stability of the car running on straight, smooth track: the eigenvalues of
//! the model's own equations of motion ([`Vehicle::rhs`]) linearised about the running state
//! at a speed, restricted to the lateral (antisymmetric) motions, and the speed at which the
//! least damped of them loses its damping (the linear critical speed).
//!
//! On a car symmetric about its centre line the lateral motions (sway, roll and yaw of every
//! body) decouple at first order from the vertical, longitudinal and spin motions, so the
//! Jacobian is taken with respect to those coordinates, their velocities and the anti-yaw
//! dampers' Maxwell forces only, the others held at the running state of
//! [`crate::model::running_state`]. The derivatives are central differences of the full
//! right-hand side: every term (creep, gyroscopic moments, suspension, dampers' series
//! stiffness) enters as the FMU computes it.

use crate::dof::{self, I_MAXWELL, NQ, NY};
use crate::dynamics::Vehicle;
use crate::model::running_state;
use nalgebra::{Complex, DMatrix};

/// The lateral coordinates: sway Y, roll Φ and yaw Ψ of the car body, the two frames and the
/// four wheelsets (positions in the state vector).
pub fn lateral_coordinates() -> Vec<usize> {
    let bodies = [dof::BODY, dof::frame(0), dof::frame(1)]
        .into_iter()
        .chain((0..4).map(dof::wheelset));
    bodies.flat_map(|b| [b + 1, b + 3, b + 5]).collect()
}

/// The state indices of the lateral subsystem: the coordinates, their velocities and the
/// four Maxwell (anti-yaw damper) forces.
fn lateral_state() -> Vec<usize> {
    let q = lateral_coordinates();
    let qd = q.iter().map(|&i| NQ + i);
    q.iter()
        .copied()
        .chain(qd)
        .chain(I_MAXWELL..I_MAXWELL + 4)
        .collect()
}

/// The Jacobian of the lateral subsystem about the state `y0` with the motor torques `tm`,
/// by central differences.
pub fn jacobian_at(veh: &Vehicle, y0: &[f64], tm: &[f64; 4]) -> DMatrix<f64> {
    let idx = lateral_state();
    let n = idx.len();
    let (mut fp, mut fm) = (vec![0.0; NY], vec![0.0; NY]);
    let mut j = DMatrix::zeros(n, n);
    for (c, &ic) in idx.iter().enumerate() {
        // Small against the motions (µm, µrad, mm/s, N) and large against round-off.
        let eps = if ic >= I_MAXWELL { 1e-3 } else { 1e-7 };
        let (mut yp, mut ym) = (y0.to_vec(), y0.to_vec());
        yp[ic] += eps;
        ym[ic] -= eps;
        veh.rhs(&yp, tm, &mut fp, None);
        veh.rhs(&ym, tm, &mut fm, None);
        for (r, &ir) in idx.iter().enumerate() {
            j[(r, c)] = (fp[ir] - fm[ir]) / (2.0 * eps);
        }
    }
    j
}

/// The running state at `v` (m/s) without creep ([`running_state`]).
fn running(veh: &Vehicle, v: f64) -> Vec<f64> {
    let mut y = vec![0.0; NY];
    running_state(veh, v, &mut y);
    y
}

/// The eigenvalues of the lateral subsystem about `y0` with the motor torques `tm`, 1/s.
pub fn eigenvalues_at(veh: &Vehicle, y0: &[f64], tm: &[f64; 4]) -> Vec<Complex<f64>> {
    jacobian_at(veh, y0, tm)
        .complex_eigenvalues()
        .iter()
        .copied()
        .collect()
}

/// The eigenvalues of the lateral subsystem coasting at speed `v` (m/s), 1/s.
pub fn eigenvalues(veh: &Vehicle, v: f64) -> Vec<Complex<f64>> {
    eigenvalues_at(veh, &running(veh, v), &[0.0; 4])
}

/// A mode: its eigenvalue's frequency (Hz) and damping ratio `−Re λ / |λ|`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    pub frequency: f64,
    pub damping: f64,
    pub eigenvalue: Complex<f64>,
}

/// The least damped oscillatory lateral mode about `y0` with the motor torques `tm`: of the
/// eigenvalues with a frequency above 0.1 Hz, the one with the smallest damping ratio.
pub fn least_damped_at(veh: &Vehicle, y0: &[f64], tm: &[f64; 4]) -> Mode {
    eigenvalues_at(veh, y0, tm)
        .into_iter()
        .filter(|l| l.im > 2.0 * std::f64::consts::PI * 0.1)
        .map(|l| Mode {
            frequency: l.im / (2.0 * std::f64::consts::PI),
            damping: -l.re / l.norm(),
            eigenvalue: l,
        })
        .min_by(|a, b| a.damping.total_cmp(&b.damping))
        .expect("a lateral subsystem has oscillatory modes")
}

/// The least damped oscillatory lateral mode coasting at speed `v` (m/s).
pub fn least_damped(veh: &Vehicle, v: f64) -> Mode {
    least_damped_at(veh, &running(veh, v), &[0.0; 4])
}

/// The linear critical speed (m/s) within `[lo, hi]`: where the least damped lateral mode's
/// damping ratio crosses zero, by bisection to 0.01 m/s; `None` when it does not change sign
/// in the interval (stable throughout, or unstable already at `lo`).
pub fn critical_speed(veh: &Vehicle, lo: f64, hi: f64) -> Option<f64> {
    let zeta = |v: f64| least_damped(veh, v).damping;
    let (mut a, mut b) = (lo, hi);
    if zeta(a) <= 0.0 || zeta(b) > 0.0 {
        return None;
    }
    while b - a > 0.01 {
        let m = 0.5 * (a + b);
        if zeta(m) > 0.0 { a = m } else { b = m }
    }
    Some(0.5 * (a + b))
}
