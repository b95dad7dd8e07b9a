//! The drive over its whole operating range, against an envelope that this test computes
//! itself from the rating and the T-equivalent circuit: the voltage a circular flux path
//! gets from the inverter's hexagon (numerical integration), the pull-out torque (maximum
//! of the circuit's torque over the slip) and the current-limited torque (bisection on the
//! circuit's stator current). Fixed-speed sweeps in torque and speed control, flying starts
//! from an unmagnetised machine, torque-tracking bias, current limit.

mod common;

use common::{Mean, Motor, circuit_at_slip, default_machine, start_value};
use fmu_motor::machine::MachineParams;
use fmu_motor::variables::{B, I, R};
use std::f64::consts::PI;

/// The rating and limits, read from the declared defaults (or overrides).
struct Rating {
    m: MachineParams,
    torque_max: f64,
    power_max: f64,
    omega_max: f64,
    /// Current limit as an αβ magnitude, A.
    current_max: f64,
    psi_nom: f64,
    vdc: f64,
    k_u: f64,
    k_po: f64,
}

impl Rating {
    fn defaults() -> Rating {
        Rating {
            m: default_machine(),
            torque_max: start_value(R::T_max),
            power_max: start_value(R::P_max),
            omega_max: start_value(R::omega_max),
            current_max: start_value(R::I_max) * 1.5f64.sqrt(),
            psi_nom: start_value(R::psi_ref),
            vdc: start_value(R::Vdc),
            k_u: start_value(R::k_u),
            k_po: start_value(R::k_po),
        }
    }

    /// Mean voltage along a circular flux path of radius ψ driven by the hexagon's vertex
    /// vectors |U| = √(2/3) V_dc: over a sector the best tangential speed at angle φ from the
    /// sector's centre is the hexagon's edge, |U| cos 30°/cos φ; the mean angular speed is
    /// (π/3) over the sector's traversal time ∫ ψ cos φ /(|U| cos 30°) dφ.
    fn circular_voltage(&self) -> f64 {
        let u = (2.0f64 / 3.0).sqrt() * self.vdc;
        let n = 10_000;
        let dphi = (PI / 3.0) / n as f64;
        let time_per_flux: f64 = (0..n)
            .map(|k| {
                let phi = -PI / 6.0 + (k as f64 + 0.5) * dphi;
                phi.cos() / (u * (PI / 6.0).cos()) * dphi
            })
            .sum();
        (PI / 3.0) / time_per_flux
    }

    fn flux(&self, omega: f64) -> f64 {
        let we = self.m.pole_pairs * omega.abs();
        self.psi_nom
            .min(self.k_u * self.circular_voltage() / we.max(1e-9))
    }

    /// Largest torque of the circuit over the slip at flux ψ (golden-section search).
    fn pullout(&self, psi: f64) -> f64 {
        let (mut a, mut b) = (0.0, 10.0 * self.m.rr * self.m.ls / self.m.det());
        let g = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..200 {
            let (c, d) = (b - g * (b - a), a + g * (b - a));
            if circuit_at_slip(&self.m, psi, c).0 > circuit_at_slip(&self.m, psi, d).0 {
                b = d
            } else {
                a = c
            }
        }
        circuit_at_slip(&self.m, psi, 0.5 * (a + b)).0
    }

    /// Torque at flux ψ with the stator current at 90 % of its limit (bisection on the slip
    /// below pull-out), or the pull-out torque when the limit is not reached before it.
    fn current_torque(&self, psi: f64) -> f64 {
        let pull_out_slip = self.m.rr * self.m.ls / self.m.det();
        let limit = 0.9 * self.current_max;
        if circuit_at_slip(&self.m, psi, pull_out_slip).1 <= limit {
            return self.pullout(psi);
        }
        let (mut lo, mut hi) = (0.0, pull_out_slip);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if circuit_at_slip(&self.m, psi, mid).1 < limit {
                lo = mid
            } else {
                hi = mid
            }
        }
        circuit_at_slip(&self.m, psi, lo).0
    }

    /// The envelope torque at rotor speed ω (magnitude, motoring and braking).
    fn torque(&self, omega: f64) -> f64 {
        let psi = self.flux(omega);
        [
            self.torque_max,
            self.power_max / omega.abs().max(1e-9),
            self.k_po * self.pullout(psi),
            self.current_torque(psi),
        ]
        .into_iter()
        .fold(f64::INFINITY, f64::min)
    }
}

/// What one run at fixed speed gives after it settled.
struct Run {
    torque: f64,
    power: f64,
    p_dc: f64,
    /// Largest stator current amplitude over the whole run, start included, A.
    peak: f64,
    /// First time the step-mean torque came within 2 % of the rated torque of `target`.
    reached: f64,
    /// Largest |T_e_avg| while magnetising, N·m.
    magnetising_torque: f64,
    /// Lowest stator frequency relative to the rotation once magnetised, as a mean over
    /// 20 ms (the hysteresis turns the flux back for a sample now and then), Hz.
    reversed: f64,
    /// Largest P_dc while braking after the torque was reached, as a mean over 20 ms (the
    /// switching makes single steps swing both ways), W.
    braking_draw: f64,
}

/// Runs a motor from unmagnetised at fixed speed `omega` for `settle` s, then averages
/// over `window` s; `target` is the torque it must reach.
fn run(mut m: Motor, omega: f64, target: f64, settle: f64, window: f64) -> Run {
    let rated = start_value(R::T_max);
    let mut r = Run {
        torque: 0.0,
        power: 0.0,
        p_dc: 0.0,
        peak: 0.0,
        reached: f64::NAN,
        magnetising_torque: 0.0,
        reversed: f64::INFINITY,
        braking_draw: f64::NEG_INFINITY,
    };
    let (mut t, mut p, mut pdc) = (Mean::default(), Mean::default(), Mean::default());
    let (mut f_s, mut draw) = (Mean::default(), Mean::default());
    let n_settle = (settle / m.h).round() as usize;
    let mut k = 0;
    m.run(settle + window, |m| {
        k += 1;
        r.peak = r.peak.max(m.get(R::i_s_peak));
        let magnetising = m.geti(I::status) & 1 != 0;
        if magnetising {
            r.magnetising_torque = r.magnetising_torque.max(m.get(R::T_e_avg).abs());
        } else if omega != 0.0 {
            f_s.add(m.get(R::f_s) * omega.signum());
            if f_s.n == 200 {
                r.reversed = r.reversed.min(f_s.get());
                f_s = Mean::default();
            }
        }
        if r.reached.is_nan() && (m.get(R::T_e_avg) - target).abs() < 0.02 * rated {
            r.reached = m.time();
        }
        if !r.reached.is_nan() && target * omega < 0.0 && m.time() > r.reached + 0.01 {
            draw.add(m.get(R::P_dc));
            if draw.n == 200 {
                r.braking_draw = r.braking_draw.max(draw.get());
                draw = Mean::default();
            }
        }
        if k > n_settle {
            t.add(m.get(R::T_e_avg));
            p.add(m.get(R::P_mech));
            pdc.add(m.get(R::P_dc));
        }
    });
    (r.torque, r.power, r.p_dc) = (t.get(), p.get(), pdc.get());
    r
}

/// Torque control at fixed speed, the direction selector set to the rotation's (at
/// standstill to the command's, so that a negative command there motors in reverse).
fn torque_mode(omega: f64, torque: f64, reals: &[(R, f64)]) -> Motor {
    let mut m = Motor::new(reals, &[(I::control_mode, 1)], &[]);
    m.inst
        .set_boolean(
            B::reverse.vr(),
            omega < 0.0 || (omega == 0.0 && torque < 0.0),
        )
        .unwrap();
    m.set(R::omega_m, omega);
    m.set(R::T_ref_in, torque);
    m
}

fn speed_mode(omega: f64, omega_ref: f64) -> Motor {
    let mut m = Motor::new(&[], &[], &[]);
    m.set(R::omega_m, omega);
    m.set(R::omega_ref, omega_ref);
    m
}

/// Speeds from standstill to the maximum, denser around base and field-weakening speeds.
fn sweep_speeds(max: f64) -> Vec<f64> {
    let mut v: Vec<f64> = [0.0, 20.0, 60.0, 100.0, 140.0, 160.0, 200.0, 240.0, 280.0]
        .into_iter()
        .collect();
    v.extend([0.62, 0.72, 0.82, 0.91, 1.0].map(|f| f * max));
    v
}

#[test]
fn full_command_at_fixed_speeds_follows_the_envelope() {
    let e = Rating::defaults();
    let i_max = start_value(R::I_max);
    for omega in sweep_speeds(e.omega_max) {
        let want = e.torque(omega);
        for sign in [1.0, -1.0] {
            // A command beyond the drive's torque: the envelope must bound it.
            let m = torque_mode(omega, sign * 1.2 * e.torque_max, &[]);
            let r = run(m, omega, sign * want, 0.3, 0.2);
            assert!(
                (r.torque - sign * want).abs() <= 0.02 * want,
                "{omega} rad/s, sign {sign}: mean torque {:.1} N·m, envelope {:.1}",
                r.torque,
                sign * want
            );
            assert!(
                r.peak <= i_max,
                "{omega} rad/s: stator current {:.1} A beyond I_max",
                r.peak
            );
            assert!(
                r.power.abs() <= 1.02 * e.power_max,
                "{omega} rad/s: power {:.0} W beyond the rating",
                r.power
            );
        }
    }
}

#[test]
fn the_envelope_has_its_three_regions() {
    // Constant torque to the base speed, constant power above it, flux weakened above ω_fw.
    let e = Rating::defaults();
    let base = e.power_max / e.torque_max;
    let fw = e.k_u * e.circular_voltage() / (e.m.pole_pairs * e.psi_nom);
    assert!(
        base > 153.7,
        "the paper's 100 km/h lies in the constant-torque region"
    );
    assert!(fw > base && fw < e.omega_max);
    for (omega, bound) in [(0.5 * base, 1), (0.5 * (base + fw), 2), (e.omega_max, 2)] {
        let mut m = torque_mode(omega, e.torque_max, &[]);
        m.run(0.1, |_| {});
        assert_eq!(m.geti(I::limit), bound, "bound at {omega} rad/s");
        assert!((m.get(R::T_limit) - e.torque(omega)).abs() < 1e-6 * e.torque_max);
        let fw_flag = m.geti(I::status) & 32 != 0;
        assert_eq!(fw_flag, omega > fw, "field weakening flag at {omega} rad/s");
        assert!((m.get(R::psi_ref_fw) - e.flux(omega)).abs() < 1e-6 * e.psi_nom);
    }
    let m = torque_mode(0.0, 0.0, &[]);
    assert!((m.get(R::omega_base) - base).abs() < 1e-9);
    assert!((m.get(R::omega_fw) - fw).abs() < 1e-6 * fw);
    assert!((m.get(R::T_pullout) - e.pullout(e.psi_nom)).abs() < 1e-6 * e.torque_max);
}

#[test]
fn flying_starts_reach_the_command_within_the_current_limit() {
    let e = Rating::defaults();
    let i_max = start_value(R::I_max);
    for omega in [20.0, 80.0, 153.0, 300.0, 0.95 * e.omega_max] {
        let limit = e.torque(omega);
        let cases = [
            ("traction", speed_mode(omega, omega + 30.0), limit),
            ("braking", speed_mode(omega, omega - 30.0), -limit),
            (
                "torque control",
                torque_mode(omega, -0.5 * limit, &[]),
                -0.5 * limit,
            ),
        ];
        for (what, m, target) in cases {
            let r = run(m, omega, target, 0.3, 0.1);
            assert!(
                r.reached < 0.1,
                "{what} at {omega} rad/s: {target:.0} N·m reached at {} s",
                r.reached
            );
            assert!(r.peak <= i_max, "{what} at {omega}: {:.1} A", r.peak);
            // Magnetising turns the flux with the rotor: no torque, no plugging.
            assert!(
                r.magnetising_torque < 0.05 * e.torque_max,
                "{what} at {omega}: {:.1} N·m while magnetising",
                r.magnetising_torque
            );
            // The field never turns against the rotation.
            assert!(r.reversed > 0.0, "{what} at {omega}: f_s {}", r.reversed);
            if target < 0.0 {
                assert!(
                    r.braking_draw <= 0.0,
                    "{what} at {omega}: draws {:.0} W from the DC link",
                    r.braking_draw
                );
            }
        }
    }
}

#[test]
fn mean_torque_follows_the_reference_without_bias() {
    // Within 1 % of the rated torque, coasting (T_ref = 0) included.
    let e = Rating::defaults();
    for omega in [0.0, 20.0, 100.0, 153.0, 350.0] {
        for share in [0.0, 0.5, -0.5] {
            let want = share * e.torque(omega);
            let r = run(torque_mode(omega, want, &[]), omega, want, 0.3, 0.3);
            assert!(
                (r.torque - want).abs() <= 0.01 * e.torque_max,
                "{omega} rad/s: mean {:.1} N·m for {want:.1}",
                r.torque
            );
        }
    }
}

#[test]
fn a_low_current_limit_bounds_current_and_torque() {
    // Motoring at rest and at 100 rad/s, braking in field weakening (where the guard once
    // drained the flux and with it the torque).
    for (i_max, omega, sign) in [
        (250.0, 0.0, 1.0),
        (250.0, 100.0, 1.0),
        (180.0, 300.0, -1.0),
        (180.0, 500.0, -1.0),
        (220.0, 500.0, -1.0),
    ] {
        let e = Rating {
            current_max: i_max * 1.5f64.sqrt(),
            ..Rating::defaults()
        };
        let want = e.torque(omega);
        let m = torque_mode(omega, sign * e.torque_max, &[(R::I_max, i_max)]);
        let r = run(m, omega, sign * want, 0.3, 0.2);
        assert!(
            (r.torque - sign * want).abs() <= 0.02 * want,
            "{omega} rad/s, I_max {i_max} A: {:.1} N·m for {:.1}",
            r.torque,
            sign * want
        );
        assert!(r.peak <= i_max, "{omega} rad/s: {:.1} A", r.peak);
    }
    let e = Rating {
        current_max: 250.0 * 1.5f64.sqrt(),
        ..Rating::defaults()
    };
    assert!(e.torque(0.0) < 0.8 * e.torque_max, "the limit binds");
    let mut m = torque_mode(50.0, e.torque_max, &[(R::I_max, 250.0)]);
    m.run(0.1, |_| {});
    assert_eq!(m.geti(I::limit), 4, "the current bound shows");
}

#[test]
fn the_envelope_follows_the_dc_link_voltage_step_by_step() {
    // 3000 -> 2000 -> 3000 V at 400 rad/s with a full command: each voltage's envelope, as
    // this test computes it for that voltage, within 2 %, reached within 50 ms of the step.
    let omega = 400.0;
    let i_max = start_value(R::I_max);
    let mut m = torque_mode(omega, 1.2 * start_value(R::T_max), &[]);
    m.run(0.3, |_| {});
    for vdc in [3000.0, 2000.0, 3000.0] {
        let e = Rating {
            vdc,
            ..Rating::defaults()
        };
        m.set(R::Vdc, vdc);
        let mut mean = Mean::default();
        let mut k = 0;
        m.run(0.25, |m| {
            k += 1;
            assert!(
                m.get(R::i_s_peak) <= i_max,
                "{vdc} V: {} A",
                m.get(R::i_s_peak)
            );
            if k > 500 {
                mean.add(m.get(R::T_e_avg));
            }
        });
        assert!((m.get(R::T_limit) - e.torque(omega)).abs() < 1e-6 * e.torque_max);
        assert!((m.get(R::psi_ref_fw) - e.flux(omega)).abs() < 1e-6 * e.psi_nom);
        assert!(
            (mean.get() - e.torque(omega)).abs() <= 0.02 * e.torque(omega),
            "{vdc} V: mean torque {:.1} N·m, envelope {:.1}",
            mean.get(),
            e.torque(omega)
        );
    }
    // The two voltages give different envelopes at this speed (the test can fail).
    let low = Rating {
        vdc: 2000.0,
        ..Rating::defaults()
    };
    assert!(low.torque(omega) < 0.9 * Rating::defaults().torque(omega));
}
