//! How `fmi2DoStep` splits a communication step, and what the outputs between steps depend
//! on: a refused step changes nothing, the creep step is re-evaluated as the car slows
//! down within one long step, the diagnostics are those of the step's inputs, and the
//! compliant gear seat asks for the step its own mode needs.

mod common;

use common::Car;
use fmu_vehicle::variables::{I, R};

#[test]
fn a_step_that_needs_too_many_substeps_is_refused_and_changes_nothing() {
    // A creep regularisation speed of 0.03 m/s makes the creep step at rest about 2e-6 s
    // (it scales with v_eps: 3.4e-5 s at the sourced 0.5 m/s): 10 s would take 5e6
    // substeps.
    let mut car = Car::new(&[(R::v_eps, 0.03)], &[]);
    car.torque(2500.0);
    let before = (car.state().to_vec(), car.reals(), car.inst.time());
    let e = car.inst.do_step("test", 0.0, 10.0).unwrap_err().to_string();
    assert!(
        e.contains("communicationStepSize") && e.contains("substeps"),
        "{e}"
    );
    assert_eq!((car.state().to_vec(), car.reals(), car.inst.time()), before);
    // A step the model can take goes on from the same state.
    car.inst.do_step("test", 0.0, 1e-3).unwrap();
}

#[test]
fn a_creep_regularisation_too_small_to_integrate_is_refused_naming_it() {
    let mut car = Car::instantiated();
    car.set(R::v_eps, 5e-4);
    let e = car
        .inst
        .exit_initialization_mode("test")
        .unwrap_err()
        .to_string();
    assert!(e.contains("'v_eps'") && e.contains("1e-6 s"), "{e}");
    car.set(R::v_eps, 0.1);
    car.inst.exit_initialization_mode("test").unwrap();
}

#[test]
fn a_step_that_is_not_a_multiple_of_the_internal_step_is_taken_whole() {
    // Multirate steps of 2 h_int and a remainder of 1e-10 s: the same as the same time in
    // the plain step grid, to round-off.
    let run = |steps: &[f64]| {
        let mut car = Car::new(&[(R::v0, 20.0), (R::h_int, 5e-5)], &[(I::multirate, 1)]);
        car.torque(1000.0);
        let mut t = 0.0;
        for &h in steps {
            car.inst.do_step("test", t, h).unwrap();
            t += h;
        }
        (car.get(R::x), car.get(R::v))
    };
    let (x1, v1) = run(&[0.0100000001]);
    let (x2, v2) = run(&[0.01, 0.0000000001]);
    assert!(
        (x1 - x2).abs() < 1e-9 && (v1 - v2).abs() < 1e-9,
        "{x1} {x2} {v1} {v2}"
    );
    assert!((x1 - 0.2).abs() < 1e-3, "one step, not two: x = {x1}");
}

#[test]
fn the_creep_step_follows_the_speed_within_one_long_step() {
    // Braking from 1.45 m/s into the stiff creep band below walking speed: one 3 s step
    // against 30 000 steps of 1e-4 s.
    let run = |h: f64| {
        let mut car = Car::new(&[(R::v0, 1.45)], &[]);
        car.torque(-900.0);
        car.h = h;
        car.run(3.0, |_| {});
        (car.get(R::v), car.get(R::F_x1L), car.get(R::omega_w1))
    };
    let (long, short) = (run(3.0), run(1e-4));
    assert!((long.0 - short.0).abs() < 1e-6, "v {long:?} vs {short:?}");
    assert!(
        (long.1 - short.1).abs() < 1e-3 * short.1.abs().max(100.0),
        "creep force {long:?} vs {short:?}"
    );
    assert!(
        (long.2 - short.2).abs() < 1e-6,
        "spin {long:?} vs {short:?}"
    );
}

#[test]
fn outputs_between_steps_are_those_of_the_step_whatever_the_inputs_are_set_to() {
    let mut car = Car::new(&[(R::v0, 20.0)], &[]);
    car.torque(2000.0);
    car.run(2e-3, |_| {});
    let stepped = car.get(R::P_motors);
    assert!(stepped > 1e5, "{stepped}");
    // Set, then read; read, set, read: the same step's values either way.
    car.torque(-3000.0);
    let after_set = car.reals();
    assert_eq!(after_set[R::P_motors as usize], stepped);
    car.torque(1234.0);
    let only_outputs = |all: &[f64]| -> Vec<f64> {
        fmu_vehicle::variables::REALS
            .iter()
            .zip(all)
            .filter(|(v, _)| v.causality == fmi_core::Causality::Output)
            .map(|(_, &x)| x)
            .collect()
    };
    assert_eq!(only_outputs(&car.reals()), only_outputs(&after_set));
}

#[test]
fn the_compliant_seat_asks_for_the_step_of_its_own_mode() {
    let mut car = Car::instantiated();
    car.inst.set_integer(I::gear_seat.vr(), 0).unwrap();
    let e = car
        .inst
        .exit_initialization_mode("test")
        .unwrap_err()
        .to_string();
    assert!(e.contains("'h_int'") && e.contains("gear_seat = 0"), "{e}");
    car.set(R::h_int, 5e-5);
    car.inst.exit_initialization_mode("test").unwrap();
}
