//! Lateral stability of MotorCar on straight, smooth track: the linearised lateral
//! eigenvalues (`fmu_vehicle::stability`) against the nonlinear model integrated from a small
//! disturbance.

mod common;

use common::defaults;
use fmu_vehicle::dof::{self, NY};
use fmu_vehicle::integrators::rk4_step;
use fmu_vehicle::model::running_state;
use fmu_vehicle::setup::build;
use fmu_vehicle::stability::{critical_speed, least_damped};

/// Growth rate (1/s, negative: decay) of wheelset 1's lateral motion after a 10 µm offset of
/// the car running at `v` m/s without resistance (so that it keeps its speed with no motor
/// torque and no longitudinal creep: the state the linearisation is about): the slope of the
/// log of its amplitude per period of `frequency` over `from`..`to` s.
fn growth_rate(v: f64, frequency: f64, from: f64, to: f64) -> f64 {
    let mut veh = build(&defaults()).unwrap();
    veh.resistance = [0.0; 3];
    let mut y = vec![0.0; NY];
    running_state(&veh, v, &mut y);
    y[dof::wheelset(0) + 1] = 1e-5;
    let h = 1e-4;
    let mut k = [[0.0; NY]; 5];
    let period = (1.0 / (frequency * h)).round() as usize;
    let (mut amplitude, mut points) = (0.0f64, Vec::new());
    for s in 0..(to / h) as usize {
        rk4_step(&veh, &mut y, &[0.0; 4], h, &mut k);
        let t = (s + 1) as f64 * h;
        if t > from {
            amplitude = amplitude.max(y[dof::wheelset(0) + 1].abs());
            if (s + 1) % period == 0 {
                points.push((t, amplitude.ln()));
                amplitude = 0.0;
            }
        }
    }
    // Least-squares slope of ln(amplitude) over time.
    let n = points.len() as f64;
    let (st, sl) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
    let (mt, ml) = (st / n, sl / n);
    let (num, den) = points.iter().fold((0.0, 0.0), |(a, b), p| {
        (a + (p.0 - mt) * (p.1 - ml), b + (p.0 - mt).powi(2))
    });
    num / den
}

#[test]
fn a_small_lateral_disturbance_grows_or_decays_at_the_least_damped_modes_rate() {
    let veh = build(&defaults()).unwrap();
    for kmh in [250.0, 350.0] {
        let v = kmh / 3.6;
        let mode = least_damped(&veh, v);
        let want = mode.eigenvalue.re;
        let sigma = growth_rate(v, mode.frequency, 4.0, 14.0);
        eprintln!(
            "{kmh} km/h: least damped {:.3} Hz, zeta {:.4}, Re {want:.4} 1/s; nonlinear {sigma:.4} 1/s",
            mode.frequency, mode.damping
        );
        // The same sign, and the rates within a damping ratio of 0.003 of the mode's |λ|
        // (the disturbance's own amplitude and the other modes' tails).
        assert!(sigma * want > 0.0, "{kmh} km/h: {sigma} against {want}");
        assert!(
            (sigma - want).abs() < 0.003 * mode.eigenvalue.norm(),
            "{kmh} km/h: nonlinear growth {sigma} 1/s, linear Re {want} 1/s"
        );
    }
}

#[test]
fn the_linear_critical_speed_is_where_the_least_damped_mode_loses_its_damping() {
    let veh = build(&defaults()).unwrap();
    let crit = critical_speed(&veh, 10.0, 250.0).expect("a critical speed below 900 km/h");
    let below = least_damped(&veh, crit - 1.0).damping;
    let above = least_damped(&veh, crit + 1.0).damping;
    eprintln!("linear critical speed {:.1} km/h", 3.6 * crit);
    assert!(below > 0.0 && above < 0.0, "{below} below, {above} above");
}
