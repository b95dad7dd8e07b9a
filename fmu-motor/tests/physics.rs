//! TractionMotor physics against independent computations from the same parameters: the
//! steady-state T-equivalent circuit, the energy law of the machine equations, the geometry of
//! the switching table, Eq. (7).

mod common;

use common::{Mean, Motor, circuit_for_torque, default_machine, start_value};
use fmu_motor::variables::{B, I, R};
use num_complex::Complex64 as C;
use std::f64::consts::PI;

struct SteadyState {
    torque: f64,
    psi: f64,
    stator_rms: f64,
    rotor_rms: f64,
    slip: f64,
    f_s: f64,
}

/// A machine magnetised at zero torque for 1 s (five rotor time constants) at `omega`, then
/// given the torque reference (as in the paper, where braking starts from cruise).
fn magnetised(omega: f64, torque: f64) -> Motor {
    let mut m = Motor::torque_control(omega, 0.0);
    m.run(1.0, |_| {});
    m.set(R::T_ref_in, torque);
    m
}

/// Runs torque control at a fixed speed, settles, then averages over `window` seconds.
/// RMS values are per phase from (i_a² + i_b² + i_c²)/3, exact for any window.
fn steady_state(omega: f64, torque: f64, settle: f64, window: f64) -> SteadyState {
    let mut m = magnetised(omega, torque);
    m.run(settle, |_| {});
    let (mut t, mut psi, mut is2, mut ir2, mut slip, mut fs) = Default::default();
    let (t, psi, is2, ir2, slip, fs): (
        &mut Mean,
        &mut Mean,
        &mut Mean,
        &mut Mean,
        &mut Mean,
        &mut Mean,
    ) = (&mut t, &mut psi, &mut is2, &mut ir2, &mut slip, &mut fs);
    m.run(window, |m| {
        t.add(m.get(R::T_e_avg));
        psi.add(m.get(R::psi_s));
        let (i_s, i_r) = m.currents();
        is2.add(i_s.norm_sqr() / 3.0);
        ir2.add(i_r.norm_sqr() / 3.0);
        slip.add(2.0 * PI * m.get(R::f_slip));
        fs.add(m.get(R::f_s));
    });
    SteadyState {
        torque: t.get(),
        psi: psi.get(),
        stator_rms: is2.get().sqrt(),
        rotor_rms: ir2.get().sqrt(),
        slip: slip.get(),
        f_s: fs.get(),
    }
}

fn assert_rel(what: &str, got: f64, want: f64, rel: f64) {
    assert!(
        (got - want).abs() <= rel * want.abs(),
        "{what}: got {got:.4}, expected {want:.4} (±{:.1} %)",
        rel * 100.0
    );
}

#[test]
fn no_load_current_is_flux_over_ls() {
    let m = default_machine();
    let ss = steady_state(100.0, 0.0, 0.2, 0.2);
    // Independent value: I0 = ψ*/Ls per phase RMS (αβ magnitude / √3), ≈ 71.95 A.
    let i0 = start_value(R::psi_ref) / m.ls / 3f64.sqrt();
    assert_rel("no-load stator RMS", ss.stator_rms, i0, 0.01);
    // With the torque riding in [−T_band, 0], the rotor carries the small mean torque current
    // (circuit) plus the switching ripple: the paper's 3–20 A at cruise.
    let (_, is, ir) = circuit_for_torque(&m, ss.psi, ss.torque);
    assert_rel("no-load stator RMS vs circuit", ss.stator_rms, is, 0.01);
    assert!(
        ss.rotor_rms >= ir && ss.rotor_rms < 20.0,
        "rotor RMS {} vs circuit {ir}",
        ss.rotor_rms
    );
}

#[test]
fn steady_state_at_plus_and_minus_2500_matches_equivalent_circuit() {
    let m = default_machine();
    for torque in [2500.0, -2500.0] {
        let ss = steady_state(100.0, torque, 0.3, 0.2);
        // The DTC holds the torque within about one band of the reference.
        assert!(
            (ss.torque - torque).abs() < start_value(R::T_band),
            "mean torque {} for reference {torque}",
            ss.torque
        );
        let (w2, is, ir) = circuit_for_torque(&m, ss.psi, ss.torque);
        println!(
            "T = {:.1} N·m, |ψs| = {:.4} Wb: stator {:.2} A (circuit {is:.2}), rotor {:.2} A (circuit {ir:.2}), slip {:.3} rad/s (circuit {w2:.3})",
            ss.torque, ss.psi, ss.stator_rms, ss.rotor_rms, ss.slip
        );
        assert_rel("stator RMS", ss.stator_rms, is, 0.005);
        assert_rel("rotor RMS", ss.rotor_rms, ir, 0.005);
        assert_rel("slip", ss.slip, w2, 0.01);
        // docs/parameters.md: at 2500 N·m about 200.8 A stator and 181 A rotor RMS, 13.1 rad/s slip.
        let (w2r, isr, irr) = circuit_for_torque(&m, start_value(R::psi_ref), torque);
        assert!(
            (isr - 200.8).abs() < 1.0
                && (irr - 181.0).abs() < 1.5
                && (w2r.abs() - 13.1).abs() < 0.2,
            "equivalent circuit at the reference point: {isr} A, {irr} A, {w2r} rad/s"
        );
    }
}

#[test]
fn stator_frequency_at_fixed_speed() {
    let m = default_machine();
    let omega = 153.7;
    let ss = steady_state(omega, 70.0, 0.5, 0.3);
    let (w2, _, _) = circuit_for_torque(&m, ss.psi, ss.torque);
    let expected = (m.pole_pairs * omega + w2) / (2.0 * PI);
    assert!(
        (ss.f_s - expected).abs() < 0.05,
        "f_s {} Hz, expected {expected} Hz",
        ss.f_s
    );
    // The paper: about 49 Hz at 100 km/h.
    assert!((ss.f_s - 49.0).abs() < 1.0);
}

#[test]
fn instantaneous_power_balance_of_the_machine_equations() {
    // u·i_s = R_s|i_s|² + R_r|i_r|² + T_e ω_m + dW/dt with W = ½(ψ_s·i_s + ψ_r·i_r),
    // evaluated on arbitrary states; must hold to round-off.
    let m = default_machine();
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    for _ in 0..1000 {
        let psi_s = C::new(5.0 * rnd(), 5.0 * rnd());
        let psi_r = C::new(5.0 * rnd(), 5.0 * rnd());
        let u = C::new(2500.0 * rnd(), 2500.0 * rnd());
        let omega = 300.0 * rnd();
        let (i_s, i_r) = m.currents(psi_s, psi_r);
        let (ds, dr) = m.derivatives(psi_s, psi_r, u, omega);
        let dot = |a: C, b: C| a.re * b.re + a.im * b.im;
        let dw = dot(i_s, ds) + dot(i_r, dr);
        let lhs = dot(u, i_s);
        let rhs = m.rs * i_s.norm_sqr() + m.rr * i_r.norm_sqr() + m.torque(psi_s, i_s) * omega + dw;
        assert!(
            (lhs - rhs).abs() <= 1e-9 * lhs.abs().max(1e3),
            "{lhs} vs {rhs}"
        );
        // Eq. (6) in both forms.
        let t6 = m.pole_pairs * m.lm * (i_s.im * i_r.re - i_s.re * i_r.im);
        assert!((t6 - m.torque(psi_s, i_s)).abs() <= 1e-9 * t6.abs().max(1.0));
    }
}

#[test]
fn energy_balance_over_a_run() {
    // From rest (W = 0): ∫P_dc = ∫P_loss + ∫P_mech + W(end), W from the currents.
    let m = default_machine();
    let mut motor = Motor::torque_control(120.0, 2500.0);
    let (mut e_dc, mut e_loss, mut e_mech) = (0.0, 0.0, 0.0);
    motor.run(0.3, |mo| {
        e_dc += mo.get(R::P_dc) * mo.h;
        e_loss += mo.get(R::P_loss) * mo.h;
        e_mech += mo.get(R::P_mech) * mo.h;
    });
    let (i_s, i_r) = motor.currents();
    let w = 0.5
        * (m.ls * i_s.norm_sqr()
            + 2.0 * m.lm * (i_s.re * i_r.re + i_s.im * i_r.im)
            + m.lr * i_r.norm_sqr());
    let residual = e_dc - e_loss - e_mech - w;
    assert!(
        e_mech > 0.5 * e_dc,
        "mostly converted: {e_mech} of {e_dc} J"
    );
    // Trapezoidal quadrature of the losses over each Ts leaves an O(Ts²) residual.
    assert!(
        residual.abs() < 1e-4 * e_dc,
        "residual {residual} J of {e_dc} J (loss {e_loss}, mech {e_mech}, W {w})"
    );
    // Mechanical power equals T_e·ω on average.
    let p_mech = motor.get(R::P_mech);
    assert!((p_mech - motor.get(R::T_e_avg) * 120.0).abs() < 1e-6 * p_mech.abs());
}

#[test]
fn flux_stays_in_its_band() {
    let vdc = start_value(R::Vdc);
    let u = (2.0f64 / 3.0).sqrt() * vdc;
    let (psi_ref, band, ts) = (
        start_value(R::psi_ref),
        start_value(R::psi_band),
        start_value(R::Ts),
    );
    let limit = band + u * ts;
    for (omega, torque) in [(50.0, 2500.0), (150.0, -2500.0), (150.0, 70.0)] {
        let mut m = magnetised(omega, torque);
        m.run(0.05, |_| {});
        let (mut worst_est, mut worst) = (0.0f64, 0.0f64);
        m.run(0.2, |m| {
            worst_est = worst_est.max((m.get(R::psi_s_est) - psi_ref).abs());
            worst = worst.max((m.get(R::psi_s) - psi_ref).abs());
        });
        assert!(
            worst_est <= limit,
            "estimate left the band by {worst_est} > {limit} at {omega} rad/s, {torque} N·m"
        );
        // The machine's own flux differs from the estimate only by the estimator's error.
        assert!(
            worst <= limit + 0.005,
            "flux left the band by {worst} > {limit}"
        );
    }
}

#[test]
fn lumped_mechanics_follows_eq7() {
    // J Δω = ∫(T_e − T_load − D ω) dt; here D = 0 and T_load = 500 N·m.
    let j = 3.0;
    let mut m = Motor::new(&[(R::J, j)], &[], &[(B::lumped_mechanics, true)]);
    m.set(R::omega_ref, 100.0);
    m.set(R::T_load, 500.0);
    let mut impulse = 0.0;
    let mut magnetised_at = f64::NAN;
    let mut omega_then = 0.0;
    m.run(0.1, |m| {
        impulse += (m.get(R::T_e_avg) - 500.0) * m.h;
        if magnetised_at.is_nan() && m.geti(I::status) & 1 == 0 {
            (magnetised_at, omega_then) = (m.time(), m.get(R::omega_rotor));
        }
    });
    let omega = m.get(R::omega_rotor);
    assert!(
        (j * omega - impulse).abs() < 1e-9 * impulse.abs(),
        "J ω = {} vs impulse {impulse}",
        j * omega
    );
    // While magnetising the torque is held at zero and the load turns the rotor backwards.
    assert!(omega_then < 0.0 && magnetised_at < 0.1);
    // Then the saturated speed PI: the acceleration is (T_e − T_load)/J with T_e near T_max.
    let t = 0.1 - magnetised_at;
    assert!(omega - omega_then > 0.9 * t * (2500.0 - 500.0) / j);
}

#[test]
fn speed_control_reaches_and_holds_the_reference() {
    let mut m = Motor::new(&[], &[], &[(B::lumped_mechanics, true)]);
    m.set(R::omega_ref, 153.0);
    let mut peak = 0.0f64;
    m.run(0.6, |m| peak = peak.max(m.get(R::omega_rotor)));
    // Anti-windup: no overshoot beyond one per cent after a 0.16 s saturated run-up.
    assert!(peak < 153.0 * 1.01, "overshoot to {peak}");
    assert!(
        (m.get(R::omega_rotor) - 153.0).abs() < 0.3,
        "{}",
        m.get(R::omega_rotor)
    );
    assert_eq!(m.geti(I::n_p), 2);
}

#[test]
fn torque_reference_is_clamped() {
    let mut m = Motor::torque_control(50.0, 1e5);
    m.run(0.1, |_| {});
    assert_eq!(m.get(R::T_ref), start_value(R::T_max));
    assert_eq!(m.geti(I::status) & 2, 2, "the limit shows in the status");
}

#[test]
fn communication_step_need_not_be_a_multiple_of_ts() {
    // The same 20 ms with h = 1e-4 and with h = 0.7·Ts (remainders carried) agree closely;
    // the only difference is the round-off of partial-interval propagators.
    let mut a = Motor::torque_control(80.0, 2000.0);
    a.run(0.02, |_| {});
    let mut b = Motor::torque_control(80.0, 2000.0);
    b.h = 0.7 * start_value(R::Ts);
    let n = (0.02 / b.h).floor() as usize;
    for _ in 0..n {
        b.step();
    }
    let last = 0.02 - b.time();
    if last > 1e-12 {
        let t = b.time();
        b.inst.do_step("test", t, last).unwrap();
    }
    assert!((a.time() - b.time()).abs() < 1e-12);
    for r in [R::psi_s_alpha, R::psi_s_beta, R::i_s_a, R::i_r_b, R::T_e] {
        assert!(
            (a.get(r) - b.get(r)).abs() < 1e-6 * (1.0 + a.get(r).abs()),
            "{r:?}: {} vs {}",
            a.get(r),
            b.get(r)
        );
    }
}

#[test]
fn exact_propagator_matches_fine_rk4_of_eq5() {
    use fmu_motor::machine::Propagator;
    let m = default_machine();
    let rk4 = |z: [C; 2], u: C, omega: f64, tau: f64, n: usize| {
        let h = tau / n as f64;
        let f = |z: [C; 2]| {
            let (a, b) = m.derivatives(z[0], z[1], u, omega);
            [a, b]
        };
        let mut z = z;
        for _ in 0..n {
            let k1 = f(z);
            let k2 = f([z[0] + k1[0] * (h / 2.0), z[1] + k1[1] * (h / 2.0)]);
            let k3 = f([z[0] + k2[0] * (h / 2.0), z[1] + k2[1] * (h / 2.0)]);
            let k4 = f([z[0] + k3[0] * h, z[1] + k3[1] * h]);
            for i in 0..2 {
                z[i] += (k1[i] + k2[i] * 2.0 + k3[i] * 2.0 + k4[i]) * (h / 6.0);
            }
        }
        z
    };
    let z0 = [C::new(3.0, -1.5), C::new(2.5, -2.0)];
    let u = C::new(-1200.0, 2100.0);
    // Ts, a partial interval, and a long interval that needs scaling and squaring.
    for (tau, omega) in [(20e-6, 153.0), (7.3e-6, -60.0), (0.02, 300.0)] {
        let p = Propagator::new(&m.system_matrix(omega), tau);
        let exact = p.step(z0, u);
        let reference = rk4(z0, u, omega, tau, 20_000);
        for i in 0..2 {
            assert!(
                (exact[i] - reference[i]).norm() < 1e-10 * (1.0 + reference[i].norm()),
                "τ = {tau}: {:?} vs {:?}",
                exact[i],
                reference[i]
            );
        }
    }
}

/// The frequency of `x` sampled every `dt` from its rising crossings of its mean, with a
/// hysteresis of half its RMS against the switching ripple.
fn crossing_frequency(x: &[f64], dt: f64) -> f64 {
    let m = x.iter().sum::<f64>() / x.len() as f64;
    let band = 0.5 * (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len() as f64).sqrt();
    let (mut armed, mut rising) = (false, Vec::new());
    for (k, w) in x.windows(2).enumerate() {
        if w[1] < m - band {
            armed = true;
        } else if armed && w[0] < m + band && w[1] >= m + band {
            armed = false;
            rising.push((k as f64 + (m + band - w[0]) / (w[1] - w[0])) * dt);
        }
    }
    assert!(rising.len() >= 3, "{} crossings", rising.len());
    (rising.len() - 1) as f64 / (rising[rising.len() - 1] - rising[0])
}

#[test]
fn rotor_frame_currents_turn_at_the_slip_frequency_of_the_circuit() {
    let m = default_machine();
    let omega = 100.0;
    for torque in [2500.0, -1500.0] {
        let mut motor = magnetised(omega, torque);
        motor.run(0.3, |_| {});
        let (mut rotor_frame, mut stator_frame, mut t, mut psi) =
            (Vec::new(), Vec::new(), Mean::default(), Mean::default());
        let (mut rr2, mut r2) = (Mean::default(), Mean::default());
        motor.run(3.5, |m| {
            rotor_frame.push(m.get(R::i_rr_a));
            stator_frame.push(m.get(R::i_r_a));
            t.add(m.get(R::T_e_avg));
            psi.add(m.get(R::psi_s));
            let rr = [R::i_rr_a, R::i_rr_b, R::i_rr_c].map(|r| m.get(r).powi(2));
            rr2.add(rr.iter().sum::<f64>() / 3.0);
            r2.add(m.currents().1.norm_sqr() / 3.0);
        });
        // The slip frequency of the steady state at the measured torque and flux.
        let (w2, _, _) = circuit_for_torque(&m, psi.get(), t.get());
        let slip = w2.abs() / (2.0 * PI);
        let f = crossing_frequency(&rotor_frame, motor.h);
        assert_rel("rotor-frame frequency", f, slip, 0.02);
        // In stator coordinates the same currents turn at the stator frequency.
        let fs = (m.pole_pairs * omega + w2) / (2.0 * PI);
        assert_rel(
            "stator-frame frequency",
            crossing_frequency(&stator_frame, motor.h),
            fs,
            0.01,
        );
        // A rotation of the frame keeps the RMS.
        assert_rel(
            "rotor RMS in either frame",
            rr2.get().sqrt(),
            r2.get().sqrt(),
            1e-9,
        );
    }
}
