//! ABI tests: the exported C functions called directly, as an importer would, including
//! every wrong call sequence and bad argument the FMU must refuse with a logged reason.

use fmi2::types::*;
use fmu_motor::fmi2_exports::*;
use fmu_motor::variables::{I, R};
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

type Log = Mutex<Vec<(c_int, String, String)>>;
unsafe extern "C" fn logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    cat: *const c_char,
    msg: *const c_char,
) {
    // SAFETY: env is the &Log we passed; strings are valid C strings from the FMU.
    let log = unsafe { &*(env as *const Log) };
    let s = |p| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    log.lock().unwrap().push((status, s(cat), s(msg)));
}

fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions::with_logger(logger, log as *const Log as *mut c_void)
}

fn guid() -> CString {
    CString::new(fmi_core::guid::guid::<fmu_motor::TractionMotor>()).unwrap()
}

struct Fmu {
    c: fmi2Component,
    log: Box<Log>,
    _cb: Box<fmi2CallbackFunctions>,
}

impl Fmu {
    fn try_new(guid: &CStr, kind: fmi2Type, resources: Option<&str>) -> (fmi2Component, Box<Log>) {
        let log = Box::new(Mutex::new(Vec::new()));
        let cb = callbacks(&log);
        let name = CString::new("motor").unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                kind,
                guid.as_ptr(),
                res.as_ref().map_or(null(), |r| r.as_ptr()),
                &cb,
                0,
                0,
            )
        };
        (c, log)
    }
    fn new() -> Fmu {
        let log = Box::new(Mutex::new(Vec::new()));
        let cb = Box::new(callbacks(&log));
        let name = CString::new("motor").unwrap();
        let g = guid();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                g.as_ptr(),
                c"file:///tmp/resources".as_ptr(),
                &*cb,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        Fmu { c, log, _cb: cb }
    }
    /// Instantiated, set up, initialised in torque control at a fixed speed.
    fn running(omega: f64, torque: f64) -> Fmu {
        let f = Fmu::new();
        unsafe {
            assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
            assert_eq!(fmi2SetInteger(f.c, &I::control_mode.vr(), 1, &1), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
        }
        f.set(R::omega_m, omega);
        f.set(R::T_ref_in, torque);
        f
    }
    fn set(&self, r: R, x: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &r.vr(), 1, &x) }
    }
    fn get(&self, r: R) -> f64 {
        let mut x = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &r.vr(), 1, &mut x) }, fmi2OK);
        x
    }
    fn time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) },
            fmi2OK
        );
        t
    }
    fn step(&self, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, self.time(), h, 1) }
    }
    /// All real outputs after `n` steps, bit patterns.
    fn run(&self, n: usize) -> Vec<u64> {
        let vrs: Vec<u32> = (0..fmu_motor::variables::REALS.len() as u32).collect();
        let mut out = Vec::new();
        for _ in 0..n {
            assert_eq!(self.step(1e-4), fmi2OK);
            let mut v = vec![0.0; vrs.len()];
            assert_eq!(
                unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
                fmi2OK
            );
            out.extend(v.iter().map(|x| x.to_bits()));
        }
        out
    }
    fn last_error(&self) -> String {
        let log = self.log.lock().unwrap();
        log.iter()
            .rev()
            .find(|(s, _, _)| *s == fmi2Error)
            .map(|(_, _, m)| m.clone())
            .unwrap_or_default()
    }
    fn expect_error(&self, status: fmi2Status, needle: &str) {
        assert_eq!(status, fmi2Error, "expected an error mentioning '{needle}'");
        let e = self.last_error();
        assert!(
            e.contains(needle),
            "error message '{e}' does not mention '{needle}'"
        );
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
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
fn instantiate_checks_guid_type_and_resource_location() {
    let (c, log) = Fmu::try_new(
        c"{00000000-0000-0000-0000-000000000000}",
        fmi2CoSimulation,
        None,
    );
    assert!(c.is_null());
    let msgs = log.lock().unwrap();
    assert!(
        msgs.iter()
            .any(|(_, _, m)| m.contains("GUID") && m.contains("{00000000")),
        "{msgs:?}"
    );
    drop(msgs);
    let (c, log) = Fmu::try_new(&guid(), fmi2ModelExchange, None);
    assert!(c.is_null());
    assert!(
        log.lock()
            .unwrap()
            .iter()
            .any(|(_, _, m)| m.contains("Co-Simulation"))
    );
    for uri in [
        "file:///tmp/r",
        "file:////tmp/r",
        "file://localhost/tmp/r",
        "/tmp/r",
        "file:///tmp/with%20space/",
        "",
    ] {
        let (c, _) = Fmu::try_new(&guid(), fmi2CoSimulation, Some(uri));
        assert!(!c.is_null(), "{uri}");
        unsafe { fmi2FreeInstance(c) };
    }
    let (c, log) = Fmu::try_new(&guid(), fmi2CoSimulation, Some("http://example.org/r"));
    assert!(c.is_null());
    assert!(
        log.lock()
            .unwrap()
            .iter()
            .any(|(_, _, m)| m.contains("not a file URI"))
    );
    let name = CString::new("x").unwrap();
    let g = guid();
    assert!(
        unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                g.as_ptr(),
                null(),
                null(),
                0,
                0,
            )
        }
        .is_null()
    );
    assert_eq!(
        fmi2::ffi::parse_resource_location("file:///a%20b/c").unwrap(),
        std::path::PathBuf::from("/a b/c")
    );
    assert_eq!(
        fmi2::ffi::parse_resource_location("file:////a/c").unwrap(),
        std::path::PathBuf::from("/a/c")
    );
    assert!(fmi2::ffi::parse_resource_location("file://server/share").is_err());
    assert!(fmi2::ffi::parse_resource_location("file:///bad%zz").is_err());
}

#[test]
fn wrong_call_sequences_are_refused_and_logged() {
    let f = Fmu::new();
    unsafe {
        f.expect_error(
            fmi2DoStep(f.c, 0.0, 1e-4, 1),
            "fmi2DoStep is not allowed in state Instantiated",
        );
        f.expect_error(
            fmi2ExitInitializationMode(f.c),
            "fmi2ExitInitializationMode is not allowed",
        );
        let mut x = 0.0;
        f.expect_error(
            fmi2GetReal(f.c, &R::T_e.vr(), 1, &mut x),
            "illegal call sequence",
        );
        f.expect_error(
            fmi2Terminate(f.c),
            "fmi2Terminate is not allowed in state Instantiated",
        );
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        f.expect_error(
            fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2SetupExperiment is not allowed in state InitializationMode",
        );
        f.expect_error(fmi2EnterInitializationMode(f.c), "not allowed");
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
        f.expect_error(fmi2CancelStep(f.c), "fmi2CancelStep");
        assert_eq!(fmi2Terminate(f.c), fmi2OK);
        f.expect_error(fmi2DoStep(f.c, 0.0, 1e-4, 1), "state Terminated");
        f.expect_error(fmi2Terminate(f.c), "state Terminated");
        // Reading is still allowed after termination; reset starts over.
        assert_eq!(fmi2GetReal(f.c, &R::T_e.vr(), 1, &mut x), fmi2OK);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    }
}

#[test]
fn bad_arguments_are_refused_and_change_nothing() {
    let f = Fmu::running(100.0, 0.0);
    unsafe {
        let mut x = 0.0;
        f.expect_error(
            fmi2GetReal(f.c, &9999, 1, &mut x),
            "unknown Real value reference 9999",
        );
        f.expect_error(fmi2GetReal(f.c, null(), 1, &mut x), "null pointer");
        f.expect_error(
            fmi2GetReal(f.c, &R::T_e.vr(), 1, null_mut()),
            "null pointer",
        );
        assert_eq!(fmi2GetReal(f.c, null(), 0, null_mut()), fmi2OK);
        // A good and a bad reference together: nothing is written.
        let vrs = [R::omega_m.vr(), 4242];
        f.expect_error(
            fmi2SetReal(f.c, vrs.as_ptr(), 2, [55.0, 1.0].as_ptr()),
            "4242",
        );
        assert_eq!(f.get(R::omega_m), 100.0);
        f.expect_error(
            f.set(R::T_e, 1.0),
            "'T_e' (output, continuous) cannot be set",
        );
        f.expect_error(
            f.set(R::Rs, 1.0),
            "'Rs' (parameter, fixed) cannot be set after initialization",
        );
        f.expect_error(fmi2SetInteger(f.c, &I::vector.vr(), 1, &3), "'vector'");
        f.expect_error(
            fmi2GetString(f.c, &0, 1, null_mut()),
            "unknown String value reference 0",
        );
        assert_eq!(fmi2GetString(f.c, null(), 0, null_mut()), fmi2OK);
        f.expect_error(f.step(0.0), "communicationStepSize = 0");
        f.expect_error(f.step(-1e-4), "communicationStepSize = -0.0001");
        f.expect_error(f.step(f64::NAN), "communicationStepSize = NaN");
        f.expect_error(
            fmi2DoStep(f.c, 0.5, 1e-4, 1),
            "currentCommunicationPoint = 0.5",
        );
        let mut dummy = 0.0;
        f.expect_error(
            fmi2GetDirectionalDerivative(f.c, null(), 0, null(), 0, null(), &mut dummy),
            "providesDirectionalDerivative",
        );
        f.expect_error(
            fmi2SetRealInputDerivatives(f.c, null(), 0, null(), null()),
            "canInterpolateInputs",
        );
        f.expect_error(
            fmi2GetRealOutputDerivatives(f.c, null(), 0, null(), null_mut()),
            "maxOutputDerivativeOrder",
        );
        let mut st = 0;
        f.expect_error(fmi2GetStatus(f.c, fmi2DoStepStatus, &mut st), "synchronous");
        f.expect_error(fmi2GetIntegerStatus(f.c, 0, &mut st), "Integer status");
        let mut b = 1;
        assert_eq!(fmi2GetBooleanStatus(f.c, fmi2Terminated, &mut b), fmi2OK);
        assert_eq!(b, fmi2False);
        f.expect_error(
            fmi2GetRealStatus(f.c, fmi2DoStepStatus, &mut dummy),
            "not a Real status",
        );
        // The instance still works after all that.
        assert_eq!(f.step(1e-4), fmi2OK);
        assert!((f.time() - 1e-4).abs() < 1e-15);
    }
    // Null component: an error, no crash.
    assert_eq!(unsafe { fmi2DoStep(null_mut(), 0.0, 1e-4, 1) }, fmi2Error);
    unsafe { fmi2FreeInstance(null_mut()) };
}

#[test]
fn non_finite_inputs_fail_the_step_and_lose_nothing() {
    let f = Fmu::running(100.0, 500.0);
    f.run(10);
    let before = f.run(0);
    let t = f.time();
    for bad in [f64::NAN, f64::INFINITY] {
        assert_eq!(f.set(R::omega_m, bad), fmi2OK);
        f.expect_error(f.step(1e-4), "input 'omega_m'");
        assert_eq!(f.time(), t);
    }
    assert_eq!(before, f.run(0));
    f.set(R::omega_m, 100.0);
    assert_eq!(f.step(1e-4), fmi2OK);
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
            assert_eq!(f.set(r, bad), fmi2OK);
            f.expect_error(fmi2ExitInitializationMode(f.c), needle);
            // Nothing is lost: correct the value and initialise.
            let good = match r.spec().start {
                fmi_core::Start::Real(x) => x,
                _ => unreachable!(),
            };
            assert_eq!(f.set(r, good), fmi2OK);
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
    let f = Fmu::running(120.0, 2000.0);
    f.run(100);
    let mut s: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), fmi2OK);
        let first = f.run(200);
        assert_eq!(fmi2SetFMUstate(f.c, s), fmi2OK);
        assert_eq!(f.run(200), first, "set state");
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
        assert_eq!(g.run(200), first, "deserialized state");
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
    let f = Fmu::running(120.0, 2000.0);
    f.run(100);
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
    let f = Fmu::running(80.0, 1500.0);
    let first = f.run(300);
    unsafe {
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(fmi2SetInteger(f.c, &I::control_mode.vr(), 1, &1), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
    }
    f.set(R::omega_m, 80.0);
    f.set(R::T_ref_in, 1500.0);
    assert_eq!(f.run(300), first);
}

#[test]
fn instances_are_independent_interleaved_and_across_threads() {
    let alone_a = Fmu::running(60.0, 1000.0).run(200);
    let alone_b = Fmu::running(140.0, -800.0).run(200);
    let (a, b) = (Fmu::running(60.0, 1000.0), Fmu::running(140.0, -800.0));
    let (mut ia, mut ib) = (Vec::new(), Vec::new());
    for _ in 0..200 {
        ia.extend(a.run(1));
        ib.extend(b.run(1));
    }
    assert_eq!(ia, alone_a);
    assert_eq!(ib, alone_b);
    let ta = std::thread::spawn(|| Fmu::running(60.0, 1000.0).run(200));
    let tb = std::thread::spawn(|| Fmu::running(140.0, -800.0).run(200));
    assert_eq!(ta.join().unwrap(), alone_a);
    assert_eq!(tb.join().unwrap(), alone_b);
}

#[test]
fn debug_logging_categories_and_percent_escaping() {
    let f = Fmu::running(50.0, 0.0);
    unsafe {
        let cats = [c"logCalls".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(f.c, 1, 1, cats.as_ptr()), fmi2OK);
        f.step(1e-4);
        assert!(
            f.log
                .lock()
                .unwrap()
                .iter()
                .any(|(s, c, m)| *s == fmi2OK && c == "logCalls" && m.starts_with("fmi2DoStep("))
        );
        let bad = [c"log%s".as_ptr()];
        f.expect_error(
            fmi2SetDebugLogging(f.c, 1, 1, bad.as_ptr()),
            "unknown log category 'log%%s'",
        );
        assert_eq!(fmi2SetDebugLogging(f.c, 0, 0, null()), fmi2OK);
        let n = f.log.lock().unwrap().len();
        f.step(1e-4);
        assert_eq!(
            f.log.lock().unwrap().len(),
            n,
            "logging off: no call messages"
        );
        // Errors are always reported.
        f.expect_error(f.set(R::T_e, 0.0), "T_e");
    }
}
