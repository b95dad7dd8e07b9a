//! Throughput of the TractionMotor FMU through its C ABI: a 10 s traction window (speed
//! control to 153 rad/s, rotor speed fed in as the paper's 0.948 m/s² run-up), default
//! Ts = 20 µs, communication step 1e-4 s, per step: fmi2SetReal(omega_m, omega_ref),
//! fmi2DoStep, fmi2GetReal(T_e and the six phase currents). Prints the median of several
//! repetitions in simulated seconds per wall second.
//!
//! `cargo bench -p fmu-motor --bench throughput [-- SECONDS REPS]`

use fmi2::types::*;
use fmu_motor::fmi2_exports::*;
use fmu_motor::variables::R;
use std::ffi::CString;
use std::time::Instant;

fn run(seconds: f64) -> (f64, f64) {
    let cb = fmi2CallbackFunctions::NONE;
    let guid = CString::new(fmi_core::guid::guid::<fmu_motor::TractionMotor>()).unwrap();
    let h = 1e-4;
    let n = (seconds / h).round() as usize;
    // Rotor acceleration of the paper's run-up: 0.948 m/s² · (69/29) / 0.43 m.
    let alpha = 0.948 * (69.0 / 29.0) / 0.43;
    let outs = [
        R::T_e,
        R::i_s_a,
        R::i_s_b,
        R::i_s_c,
        R::i_r_a,
        R::i_r_b,
        R::i_r_c,
    ]
    .map(|r| r.vr());
    let ins = [R::omega_m.vr(), R::omega_ref.vr()];
    let mut y = [0.0; 7];
    let mut checksum = 0.0;
    let start = Instant::now();
    unsafe {
        let c = fmi2Instantiate(
            c"bench".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        for k in 0..n {
            let t = k as f64 * h;
            let u = [alpha * t, 153.0];
            assert_eq!(fmi2SetReal(c, ins.as_ptr(), 2, u.as_ptr()), fmi2OK);
            assert_eq!(fmi2DoStep(c, t, h, 1), fmi2OK);
            assert_eq!(fmi2GetReal(c, outs.as_ptr(), 7, y.as_mut_ptr()), fmi2OK);
            checksum += y[0];
        }
        fmi2FreeInstance(c);
    }
    (start.elapsed().as_secs_f64(), checksum / n as f64)
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    let seconds: f64 = args.first().and_then(|s| s.parse().ok()).unwrap_or(10.0);
    let reps: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(5);
    run(1.0); // warm-up
    let mut walls: Vec<f64> = Vec::new();
    let mut mean_torque = 0.0;
    for _ in 0..reps {
        let (w, m) = run(seconds);
        walls.push(w);
        mean_torque = m;
    }
    walls.sort_by(f64::total_cmp);
    let median = walls[walls.len() / 2];
    println!(
        "TractionMotor C ABI, {seconds} s traction window, Ts = 20 us, h = 1e-4 s: median wall {median:.4} s of {reps} \
         (min {:.4}, max {:.4}) -> {:.0} x real time (simulated s per wall s); mean T_e {mean_torque:.0} N.m",
        walls[0],
        walls[walls.len() - 1],
        seconds / median
    );
}
