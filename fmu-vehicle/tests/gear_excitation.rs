//! The gear's excitations: the ISO 1328-1 tolerances and the transmission error's waveform
//! against them, run-out and a tooth fault once per revolution; in the mesh force,
//! quasi-statically (positions prescribed, no inertia) against the mesh stiffness times
//! the excitation; and the energy balance of a run with them.

mod common;

use common::{Car, defaults};
use fmu_vehicle::dof::{self, NQ, NY};
use fmu_vehicle::drive::Powers;
use fmu_vehicle::dynamics::{Diag, Vehicle};
use fmu_vehicle::excitation::{Excitation, Fault, Tolerances, Wheel, tooth_positions};
use fmu_vehicle::setup::build;
use fmu_vehicle::variables::{I, R};
use std::f64::consts::PI;

fn vehicle(reals: &[(R, f64)], ints: &[(I, i32)]) -> Vehicle {
    let mut v = defaults();
    for &(r, x) in reals {
        v[r] = x;
    }
    for &(i, x) in ints {
        v[i] = x;
    }
    build(&v).expect("valid parameters")
}

/// The mesh force of drive 1 with the pinion turned by `turns` mesh cycles and the gear
/// following it so that the mesh deflection is `delta` (the gearbox at rest, no speeds).
fn mesh_force(veh: &Vehicle, turns: f64, delta: f64) -> f64 {
    let d = &veh.drive;
    let (rb1, rb2) = (d.gear.rb1, d.gear.rb2);
    let mut y = [0.0; NY];
    let theta_p = -turns * 2.0 * PI / d.z_pinion;
    y[dof::pinion(0)] = theta_p;
    // δ = −rb1 θp − rb2 θg.
    y[dof::gear(0)] = -(delta + rb1 * theta_p) / rb2;
    let mut f = [0.0; NQ];
    let mut diag = Diag::default();
    d.forces(0, 0.0, &y, &mut f, &mut Powers::default(), Some(&mut diag));
    diag.mesh_force[0]
}

/// Amplitude of the component `order` times per `period` mesh cycles of `f` over `periods`
/// whole periods, `per` samples a cycle.
fn line(f: impl Fn(f64) -> f64, order: f64, period: f64, periods: f64, per: usize) -> f64 {
    let n = (periods * period * per as f64).round() as usize;
    let (mut re, mut im) = (0.0, 0.0);
    for k in 0..n {
        let t = k as f64 / per as f64;
        let x = 2.0 * PI * order * t / period;
        re += f(t) * x.cos();
        im += f(t) * x.sin();
    }
    2.0 * re.hypot(im) / n as f64
}

#[test]
fn the_mesh_force_line_is_the_mesh_stiffness_times_the_transmission_error() {
    for grade in [4, 6, 8] {
        let veh = vehicle(&[], &[(I::te_grade, grade)]);
        let g = &veh.drive.gear;
        // The ISO 1328-1 profile form tolerances of both wheels, computed here.
        let f_fa = |d: f64| {
            let (d, m) = (d * 1e3, 7.0_f64);
            (2.5 * m.sqrt() + 0.17 * d.sqrt() + 0.5) * 2f64.powf(0.5 * f64::from(grade - 5)) * 1e-6
        };
        let a1 = 0.5 * f_fa(g.d1).hypot(f_fa(g.d2));
        // Held at zero deflection, the force is −k(turns)·e(turns): its mesh line is
        // k_mean·a₁ up to the ±2.6 % the stiffness varies by over a cycle.
        let f = |turns: f64| mesh_force(&veh, turns, 0.0);
        let got = line(f, 1.0, 1.0, 2001.0, 16);
        let want = g.k_mean * a1;
        assert!(
            (got / want - 1.0).abs() < 0.03,
            "grade {grade}: {got} N against {want} N"
        );
        let t = Tolerances::iso1328(grade, g.d1, 0.007);
        assert!((t.f_fa - f_fa(g.d1)).abs() < 1e-15);
    }
    // Ideal gears: no line but the stiffness variation's, nothing at zero deflection.
    let veh = vehicle(&[], &[]);
    let ideal = line(|t| mesh_force(&veh, t, 0.0), 1.0, 1.0, 100.0, 16);
    assert!(
        ideal < 1e-6,
        "{ideal} N from ideal gears held at zero deflection"
    );
}

#[test]
fn a_tooth_fault_puts_lines_at_the_faulty_wheels_rotation_and_its_harmonics() {
    let loss = 0.3;
    let veh = vehicle(&[(R::fault_k_loss, loss)], &[(I::fault_wheel, 2)]);
    let healthy = vehicle(&[], &[]);
    let g = &veh.drive.gear;
    // Loaded to the cruise's ≈ 740 N.
    let delta = 740.0 / g.k_mean;
    let z = 69.0;
    let span = g.eps_alpha + g.eps_beta;
    for order in [1.0, 2.0, 3.0] {
        let faulty = line(|t| mesh_force(&veh, t, delta), order, z, 4.0, 32);
        let clean = line(|t| mesh_force(&healthy, t, delta), order, z, 4.0, 32);
        // loss·k_mean·δ·(the window's Fourier coefficient): sin²(πu/span) over span cycles
        // in each revolution, integrated here.
        let n = 20_000;
        let w = 2.0 * PI * order / z;
        let (mut re, mut im) = (0.0, 0.0);
        for i in 0..n {
            let u = (i as f64 + 0.5) / n as f64 * span;
            let x = (PI * u / span).sin().powi(2);
            re += x * (w * u).cos();
            im += x * (w * u).sin();
        }
        let want = loss * g.k_mean * delta * 2.0 * re.hypot(im) * span / n as f64 / z;
        assert!(
            (faulty / want - 1.0).abs() < 0.05,
            "order {order}: {faulty} N against {want} N"
        );
        assert!(
            clean < 1e-6 * faulty,
            "a healthy gear has no line at order {order}"
        );
    }
    // The fault sits on the gear: nothing at the pinion's rotation.
    // Over 2001 cycles, whole revolutions of both wheels.
    let pinion = line(|t| mesh_force(&veh, t, delta), 1.0, 29.0, 69.0, 16);
    let gear = line(|t| mesh_force(&veh, t, delta), 1.0, 69.0, 29.0, 16);
    assert!(pinion < 1e-6 * gear, "pinion {pinion} N, gear {gear} N");
}

#[test]
fn graded_and_faulty_gears_keep_the_energy_balance() {
    let mut car = Car::new(
        &[
            (R::v0, 20.0),
            (R::fault_k_loss, 0.3),
            (R::fault_depth, 5e-6),
            (R::runout_g, 3e-6),
        ],
        &[(I::te_grade, 6)],
    );
    car.torque(1000.0);
    let mut work = 0.0;
    car.run(0.5, |c| work += c.get(R::P_motors).abs() * c.h);
    let residual = car.get(R::E_mech) - car.get(R::W_net);
    assert!(
        residual.abs() < 1e-3 * work,
        "energy residual {residual} J of {work} J"
    );
    assert!(car.get(R::te_mesh) > 1e-6 && car.get(R::f_pt_g) > car.get(R::f_pt_p));
}

/// Table 1's pair: pinion 29 and gear 69 teeth, m_n 7 mm, helix 20°.
fn pair(q: i32, seed: u64) -> (Excitation, [Tolerances; 2]) {
    let (mn, beta) = (0.007, 20f64.to_radians());
    let (d1, d2) = (29.0 * mn / beta.cos(), 69.0 * mn / beta.cos());
    let t = [
        Tolerances::iso1328(q, d1, mn),
        Tolerances::iso1328(q, d2, mn),
    ];
    let a1 = 0.5 * t[0].f_fa.hypot(t[1].f_fa);
    let e = Excitation {
        z_pinion: 29.0,
        z_gear: 69.0,
        mesh: [a1, a1 / 2.0, a1 / 4.0],
        pitch: [
            tooth_positions(29, &t[0], seed),
            tooth_positions(69, &t[1], seed + 1),
        ],
        runout: [0.0; 2],
        fault: None,
        contact_cycles: 2.6,
    };
    (e, t)
}

#[test]
fn tolerances_follow_iso_1328_1() {
    // ISO 1328-1:1995, grade 5, m and d in mm, µm: f_pt = 0.3 (m + 0.4 √d) + 4,
    // F_p = 0.3 m + 1.25 √d + 7, f_fα = 2.5 √m + 0.17 √d + 0.5; one grade is √2.
    let (mn, d) = (7.0, 29.0 * 7.0 / 20f64.to_radians().cos());
    let q5 = Tolerances::iso1328(5, d * 1e-3, mn * 1e-3);
    assert!((q5.f_pt * 1e6 - (0.3 * (mn + 0.4 * d.sqrt()) + 4.0)).abs() < 1e-9);
    assert!((q5.cumulative * 1e6 - (0.3 * mn + 1.25 * d.sqrt() + 7.0)).abs() < 1e-9);
    assert!((q5.f_fa * 1e6 - (2.5 * mn.sqrt() + 0.17 * d.sqrt() + 0.5)).abs() < 1e-9);
    let q8 = Tolerances::iso1328(8, d * 1e-3, mn * 1e-3);
    assert!((q8.f_fa / q5.f_fa - 2f64.sqrt().powi(3)).abs() < 1e-12);
    // Table 1's pinion (d = 216 mm) at grade 6: f_fα ≈ 13.6 µm, f_pt ≈ 11.1 µm.
    assert!((Tolerances::iso1328(6, 0.216, 0.007).f_fa * 1e6 - 13.6).abs() < 0.1);
}

#[test]
fn the_static_transmission_error_of_a_graded_pair_is_within_its_tolerances() {
    for q in [3, 6, 9] {
        let (e, t) = pair(q, 7);
        // Over a whole number of revolutions of both wheels (69 × 29 mesh cycles): the
        // mesh line is half the quadrature sum of the profile form deviations.
        let te = |turns: f64| e.error(turns).0;
        let want = 0.5 * t[0].f_fa.hypot(t[1].f_fa);
        let got = line(te, 2001.0, 2001.0, 1.0, 16);
        assert!(
            (got / want - 1.0).abs() < 0.02,
            "grade {q}: {got:e} against {want:e}"
        );
        for (k, z) in [29usize, 69].into_iter().enumerate() {
            let p = &e.pitch[k];
            let steps = (0..z).map(|i| (p[(i + 1) % z] - p[i]).abs());
            assert!(steps.fold(0.0, f64::max) <= t[k].f_pt * (1.0 + 1e-12));
            let (lo, hi) = p
                .iter()
                .fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
            assert!(hi - lo <= t[k].cumulative * (1.0 + 1e-12));
            assert!(hi - lo > 0.0);
        }
    }
    // The derivative is the waveform's: a central difference.
    let (e, _) = pair(6, 3);
    for turns in [0.3, 17.77, 512.5] {
        let h = 1e-6;
        let fd = (e.error(turns + h).0 - e.error(turns - h).0) / (2.0 * h);
        assert!(
            (fd - e.error(turns).1).abs() < 1e-6 * e.mesh[0] * 100.0,
            "{turns}"
        );
    }
}

#[test]
fn run_out_and_a_tooth_fault_come_once_per_revolution_of_their_wheel() {
    let mut e = pair(0, 1).0;
    e.mesh = [0.0; 3];
    e.pitch = [vec![], vec![]];
    e.runout = [0.0, 5e-6];
    let te = |turns: f64| e.error(turns).0;
    assert!((line(te, 1.0, 69.0, 4.0, 16) - 5e-6).abs() < 1e-8);
    e.runout = [0.0; 2];
    e.fault = Some(Fault {
        wheel: Wheel::Gear,
        stiffness_loss: 0.3,
        depth: 0.0,
    });
    let k = |turns: f64| e.stiffness(turns).0;
    // A window of ε_γ cycles in each 69: lines at 1, 2, 3 × the gear's rotation.
    for order in [1.0, 2.0, 3.0] {
        let a = line(k, order, 69.0, 8.0, 32);
        // The Fourier coefficient of loss·sin²(πu/span) over [0, span) of a period P.
        let (span, p) = (2.6, 69.0);
        let w = 2.0 * PI * order / p;
        let n = 20_000;
        let (mut re, mut im) = (0.0, 0.0);
        for i in 0..n {
            let u = (i as f64 + 0.5) / n as f64 * span;
            let x = 0.3 * (PI * u / span).sin().powi(2);
            re += x * (w * u).cos();
            im += x * (w * u).sin();
        }
        let want = 2.0 * re.hypot(im) * span / n as f64 / p;
        assert!(
            (a / want - 1.0).abs() < 0.02,
            "order {order}: {a} against {want}"
        );
    }
    // Nothing between the gear's rotation orders.
    assert!(line(k, 0.5, 69.0, 8.0, 32) < 1e-3 * line(k, 1.0, 69.0, 8.0, 32));
}

#[test]
fn a_mesh_driven_through_zero_says_so() {
    // At cruise (70 N·m a motor, ≈ 700 N on the mesh) the grade-6 transmission error's
    // quasi-static force k_mean·te_mesh is ≈ 13 kN: the mesh must run through zero. At
    // 2500 N·m (≈ 25 kN) a grade-1 pair's ≈ 2.4 kN cannot reverse it.
    for (grade, torque, reverses) in [(6, 70.0, true), (1, 2500.0, false), (0, 70.0, false)] {
        let mut car = Car::new(&[(R::v0, 27.5)], &[(I::te_grade, grade)]);
        car.torque(torque);
        let g = &vehicle(&[], &[(I::te_grade, grade)]).drive.gear;
        let quasi_static = g.k_mean * car.get(R::te_mesh);
        let load = torque / g.rb1;
        assert_eq!(
            quasi_static > load,
            reverses,
            "grade {grade}: {quasi_static} N against {load} N"
        );
        // Past the torque step's torsional transient.
        car.run(0.3, |_| {});
        let mut seen = 0;
        car.run(0.2, |c| seen |= c.inst.values()[I::mesh_reversal]);
        assert_eq!(
            seen != 0,
            reverses,
            "grade {grade} at {torque} N·m: mesh_reversal {seen}"
        );
    }
}
