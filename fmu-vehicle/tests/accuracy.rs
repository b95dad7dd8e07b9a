//! The production integrator (multirate, the declared `h_int`) against a reference run of
//! the same case with plain RK4 of all DOF at h = 1e-5 s, both at communication step
//! 1e-4 s: car speed within 1e-4 relative at every step, rotor speeds and mesh forces within
//! 2e-3 relative in RMS over the run, and the energy residual E_mech − W_net of the
//! production run no larger than its bound. These are the accuracy terms of the speed work
//! (issue 11): a faster integrator must pass them unchanged.

mod common;

use common::Car;
use fmu_vehicle::variables::{I, R};

const ROTORS: [R; 4] = [R::omega_m1, R::omega_m2, R::omega_m3, R::omega_m4];
const MESH: [R; 4] = [R::F_mesh1, R::F_mesh2, R::F_mesh3, R::F_mesh4];

struct Run {
    v: Vec<f64>,
    rotors: [Vec<f64>; 4],
    mesh: [Vec<f64>; 4],
    residual: f64,
    work: f64,
}

fn run(v0: f64, torque: f64, duration: f64, reference: bool) -> Run {
    let mut car = if reference {
        Car::new(&[(R::v0, v0), (R::h_int, 1e-5)], &[(I::multirate, 0)])
    } else {
        Car::new(&[(R::v0, v0)], &[])
    };
    car.torque(torque);
    let mut r = Run {
        v: Vec::new(),
        rotors: Default::default(),
        mesh: Default::default(),
        residual: 0.0,
        work: 0.0,
    };
    car.run(duration, |c| {
        r.v.push(c.get(R::v));
        for k in 0..4 {
            r.rotors[k].push(c.get(ROTORS[k]));
            r.mesh[k].push(c.get(MESH[k]));
        }
        r.work += c.get(R::P_motors).abs() * c.h;
    });
    r.residual = car.get(R::E_mech) - car.get(R::W_net);
    r
}

/// RMS of the difference over RMS of the reference.
fn rms_error(a: &[f64], reference: &[f64]) -> f64 {
    let d: f64 = a.iter().zip(reference).map(|(x, y)| (x - y).powi(2)).sum();
    let n: f64 = reference.iter().map(|y| y * y).sum();
    (d / n).sqrt()
}

fn check(name: &str, v0: f64, torque: f64, duration: f64) {
    let (prod, refr) = (
        run(v0, torque, duration, false),
        run(v0, torque, duration, true),
    );
    let speed = prod
        .v
        .iter()
        .zip(&refr.v)
        .map(|(a, b)| (a - b).abs() / b.abs().max(1.0))
        .fold(0.0, f64::max);
    let rotors = (0..4).map(|k| rms_error(&prod.rotors[k], &refr.rotors[k]));
    let mesh = (0..4).map(|k| rms_error(&prod.mesh[k], &refr.mesh[k]));
    let (rotors, mesh) = (rotors.fold(0.0, f64::max), mesh.fold(0.0, f64::max));
    eprintln!(
        "{name}: speed {speed:.2e}, rotor speeds {rotors:.2e}, mesh forces {mesh:.2e} (RMS), \
         energy residual {:.3} J of {:.0} J work (reference {:.3} J)",
        prod.residual, prod.work, refr.residual
    );
    assert!(speed < 1e-4, "{name}: car speed off by {speed:e}");
    assert!(
        rotors < 2e-3,
        "{name}: rotor speeds off by {rotors:e} (RMS)"
    );
    assert!(mesh < 2e-3, "{name}: mesh forces off by {mesh:e} (RMS)");
    assert!(
        prod.residual.abs() < 1e-5 * prod.work.max(1e5),
        "{name}: energy residual {} J",
        prod.residual
    );
}

#[test]
fn holding_100_kmh_matches_the_fine_rk4_reference() {
    check("hold 100 km/h", 100.0 / 3.6, 69.0, 0.5);
}

#[test]
fn traction_from_rest_matches_the_fine_rk4_reference() {
    check("traction from rest", 0.0, 2500.0, 0.5);
}

#[test]
fn traction_at_speed_matches_the_fine_rk4_reference() {
    check("traction at 50 km/h", 50.0 / 3.6, 2500.0, 0.5);
}
