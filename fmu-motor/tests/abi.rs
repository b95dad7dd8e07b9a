//! TractionMotor through its exported C functions: all 34 exported, refused parameters name
//! the culprit, FMU states (also crafted ones) continue bit-identically or are checked like
//! initialisation, reset reruns, instances are independent. The layer's call sequence and bad
//! arguments are tested on a toy model beside it (`fmi2/tests/abi.rs`).

use fmi2::driver::Driver;
use fmi2::types::*;
use fmu_motor::TractionMotor;
use fmu_motor::fmi2_exports::*;
use fmu_motor::variables::{I, R};
use std::ffi::{CStr, c_char};
use std::ptr::null_mut;

type Fmu = Driver<TractionMotor>;

/// Instantiated, set up, initialised in torque control at a fixed speed.
fn running(omega: f64, torque: f64) -> Fmu {
    let f = Fmu::initialized(&[(I::control_mode.vr(), 1)]);
    f.set(R::omega_m.vr(), omega);
    f.set(R::T_ref_in.vr(), torque);
    f
}

#[test]
fn all_34_functions_are_exported_and_in_the_call_table() {
    let fns: [usize; 34] = [
        fmi2GetTypesPlatform as *const () as usize,
        fmi2GetVersion as *const () as usize,
        fmi2SetDebugLogging as *const () as usize,
        fmi2Instantiate as *const () as usize,
        fmi2FreeInstance as *const () as usize,
        fmi2SetupExperiment as *const () as usize,
        fmi2EnterInitializationMode as *const () as usize,
        fmi2ExitInitializationMode as *const () as usize,
        fmi2Terminate as *const () as usize,
        fmi2Reset as *const () as usize,
        fmi2GetReal as *const () as usize,
        fmi2GetInteger as *const () as usize,
        fmi2GetBoolean as *const () as usize,
        fmi2GetString as *const () as usize,
        fmi2SetReal as *const () as usize,
        fmi2SetInteger as *const () as usize,
        fmi2SetBoolean as *const () as usize,
        fmi2SetString as *const () as usize,
        fmi2GetFMUstate as *const () as usize,
        fmi2SetFMUstate as *const () as usize,
        fmi2FreeFMUstate as *const () as usize,
        fmi2SerializedFMUstateSize as *const () as usize,
        fmi2SerializeFMUstate as *const () as usize,
        fmi2DeSerializeFMUstate as *const () as usize,
        fmi2GetDirectionalDerivative as *const () as usize,
        fmi2SetRealInputDerivatives as *const () as usize,
        fmi2GetRealOutputDerivatives as *const () as usize,
        fmi2DoStep as *const () as usize,
        fmi2CancelStep as *const () as usize,
        fmi2GetStatus as *const () as usize,
        fmi2GetRealStatus as *const () as usize,
        fmi2GetIntegerStatus as *const () as usize,
        fmi2GetBooleanStatus as *const () as usize,
        fmi2GetStringStatus as *const () as usize,
    ];
    // Naming each symbol above is the existence check (it would not link otherwise); all
    // 34 are distinct functions, and the call table covers exactly them.
    let mut distinct = fns.to_vec();
    distinct.sort_unstable();
    distinct.dedup();
    assert_eq!(distinct.len(), 34);
    assert_eq!(fmi2::calls::CALL_TABLE.len(), 34);
    assert_eq!(
        unsafe { CStr::from_ptr(fmi2GetVersion()) }
            .to_str()
            .unwrap(),
        "2.0"
    );
    assert_eq!(
        unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) }
            .to_str()
            .unwrap(),
        "default"
    );
}

#[test]
fn impossible_parameters_fail_initialization_naming_them() {
    let cases: [(R, f64, &str); 14] = [
        (R::Lls, -1e-3, "'Lls' = -0.001"),
        (R::Lm, 0.0, "'Lm' = 0"),
        (R::Rs, -0.1, "'Rs'"),
        (R::Ts, 0.0, "'Ts' = 0"),
        (R::Vdc, f64::NAN, "'Vdc' = NaN"),
        (R::J, 0.0, "'J'"),
        (
            R::eta_g,
            1.5,
            "'eta_g' = 1.5 is invalid: expected a finite number in [1e-2, 1e0]",
        ),
        // Finite but absurd values that used to hang a step or give NaN with fmi2OK.
        (R::Rs, 1e300, "'Rs' = 1e300"),
        (R::Rr, 1e300, "'Rr' = 1e300"),
        (R::Llr, 1.7e308, "'Llr'"),
        (R::D, 1e300, "'D' = 1e300"),
        (R::J, 1e-300, "'J'"),
        (R::omega_m_start, -1e300, "'omega_m_start'"),
        (R::Rs, 5e-324, "'Rs'"),
    ];
    for (r, bad, needle) in cases {
        let f = Fmu::new();
        unsafe {
            assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
            assert_eq!(f.set(r.vr(), bad), fmi2OK);
            f.expect_error(fmi2ExitInitializationMode(f.c), needle);
            // Nothing is lost: correct the value and initialise.
            let good = match r.spec().start {
                fmi_core::Start::Real(x) => x,
                _ => unreachable!(),
            };
            assert_eq!(f.set(r.vr(), good), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
        }
    }
    let f = Fmu::new();
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(fmi2SetInteger(f.c, &I::control_mode.vr(), 1, &7), fmi2OK);
        f.expect_error(fmi2ExitInitializationMode(f.c), "'control_mode' = 7");
    }
}

#[test]
fn fmu_state_get_set_and_serialize_continue_bit_identically() {
    let f = running(120.0, 2000.0);
    f.run(100, 1e-4);
    let mut s: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), fmi2OK);
        let first = f.run(200, 1e-4);
        assert_eq!(fmi2SetFMUstate(f.c, s), fmi2OK);
        assert_eq!(f.run(200, 1e-4), first, "set state");
        // Serialize, then continue in a brand-new instance.
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut size), fmi2OK);
        let mut bytes = vec![0 as c_char; size];
        f.expect_error(
            fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr(), size - 1),
            "too small",
        );
        assert_eq!(
            fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr(), size),
            fmi2OK
        );
        let g = Fmu::new();
        let mut s2: fmi2FMUstate = null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(g.c, bytes.as_ptr(), size, &mut s2),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(g.c, s2), fmi2OK);
        assert_eq!(g.run(200, 1e-4), first, "deserialized state");
        // Corrupt or truncated bytes are refused.
        g.expect_error(
            fmi2DeSerializeFMUstate(g.c, bytes.as_ptr(), size / 2, &mut s2),
            "truncated",
        );
        let mut bad = bytes.clone();
        bad[0] ^= 0x55;
        g.expect_error(
            fmi2DeSerializeFMUstate(g.c, bad.as_ptr(), size, &mut s2),
            "checksum",
        );
        g.expect_error(fmi2SetFMUstate(g.c, null_mut()), "null pointer");
        assert_eq!(fmi2FreeFMUstate(g.c, &mut s2), fmi2OK);
        assert!(s2.is_null());
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), fmi2OK);
    }
}

/// The bytes with their checksum (the last 8 bytes, FNV-1a of the rest) made right again:
/// what a crafted state would carry.
fn reseal(mut b: Vec<u8>) -> Vec<u8> {
    let n = b.len() - 8;
    let sum = fmi_core::instance::fnv1a(&b[..n], 0);
    b[n..].copy_from_slice(&sum.to_le_bytes());
    b
}

/// `bytes` with the first or last occurrence of `from` (an f64's bytes) replaced by `to`,
/// resealed (the layer's part comes first, the model's last).
fn craft(bytes: &[u8], from: f64, to: f64, last: bool) -> Vec<u8> {
    let pat = from.to_le_bytes();
    let hit = |&k: &usize| bytes[k..k + 8] == pat;
    let mut at = 0..bytes.len() - 8;
    let at = if last { at.rfind(hit) } else { at.find(hit) };
    let at = at.expect("value in the state");
    let mut b = bytes.to_vec();
    b[at..at + 8].copy_from_slice(&to.to_le_bytes());
    reseal(b)
}

#[test]
fn crafted_states_with_a_valid_checksum_are_checked_like_initialisation() {
    let f = running(120.0, 2000.0);
    f.run(100, 1e-4);
    let time = f.time();
    let mut s: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), fmi2OK);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut size), fmi2OK);
        let mut raw = vec![0 as c_char; size];
        assert_eq!(
            fmi2SerializeFMUstate(f.c, s, raw.as_mut_ptr(), size),
            fmi2OK
        );
        let bytes: Vec<u8> = raw.iter().map(|&c| c as u8).collect();
        let rr = match R::Rr.spec().start {
            fmi_core::Start::Real(x) => x,
            _ => unreachable!(),
        };
        // The model's own speeds (their last copy), the FMU time, a parameter.
        let cases = [
            (craft(&bytes, 120.0, 1e300, true), "speed 1e300 rad/s"),
            (craft(&bytes, 120.0, f64::INFINITY, true), "speed inf rad/s"),
            (craft(&bytes, time, f64::NAN, false), "times"),
            (craft(&bytes, time, 1e300, false), "times"),
            (craft(&bytes, time, -1e300, true), "times"),
            (craft(&bytes, time, f64::NAN, true), "non-finite"),
            (craft(&bytes, rr, 1e300, false), "'Rr' = 1e300"),
        ];
        let g = Fmu::new();
        let mut s2: fmi2FMUstate = null_mut();
        for (b, needle) in cases {
            g.expect_error(
                fmi2DeSerializeFMUstate(g.c, b.as_ptr() as *const c_char, b.len(), &mut s2),
                needle,
            );
            assert!(s2.is_null(), "nothing was made of a refused state");
        }
        // The untouched bytes still restore.
        let b = reseal(bytes.clone());
        assert_eq!(
            fmi2DeSerializeFMUstate(g.c, b.as_ptr() as *const c_char, b.len(), &mut s2),
            fmi2OK
        );
        assert_eq!(fmi2FreeFMUstate(g.c, &mut s2), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), fmi2OK);
    }
}

#[test]
fn reset_then_rerun_equals_first_run() {
    let f = running(80.0, 1500.0);
    let first = f.run(300, 1e-4);
    unsafe {
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(fmi2SetInteger(f.c, &I::control_mode.vr(), 1, &1), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
    }
    f.set(R::omega_m.vr(), 80.0);
    f.set(R::T_ref_in.vr(), 1500.0);
    assert_eq!(f.run(300, 1e-4), first);
}

#[test]
fn instances_are_independent_interleaved_and_across_threads() {
    let alone_a = running(60.0, 1000.0).run(200, 1e-4);
    let alone_b = running(140.0, -800.0).run(200, 1e-4);
    let (a, b) = (running(60.0, 1000.0), running(140.0, -800.0));
    let (mut ia, mut ib) = (Vec::new(), Vec::new());
    for _ in 0..200 {
        ia.extend(a.run(1, 1e-4));
        ib.extend(b.run(1, 1e-4));
    }
    assert_eq!(ia, alone_a);
    assert_eq!(ib, alone_b);
    let ta = std::thread::spawn(|| running(60.0, 1000.0).run(200, 1e-4));
    let tb = std::thread::spawn(|| running(140.0, -800.0).run(200, 1e-4));
    assert_eq!(ta.join().unwrap(), alone_a);
    assert_eq!(tb.join().unwrap(), alone_b);
}
