//! MotorCar through its exported C functions: refused parameters name the culprit, NaN
//! inputs and a diverging integration give fmi2Error (never NaN outputs), states continue
//! bit-identically. (The call-sequence machinery is shared with TractionMotor and tested
//! exhaustively there.)

use fmi2::types::*;
use fmu_vehicle::fmi2_exports::*;
use fmu_vehicle::variables::R;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::ptr::null_mut;
use std::sync::Mutex;

type Log = Mutex<Vec<String>>;
unsafe extern "C" fn logger(
    env: *mut c_void,
    _n: *const c_char,
    _s: c_int,
    _c: *const c_char,
    msg: *const c_char,
) {
    // SAFETY: env is the &Log passed at instantiation; msg is a C string from the FMU.
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap().push(
        unsafe { CStr::from_ptr(msg) }
            .to_string_lossy()
            .into_owned(),
    );
}

struct Car {
    c: fmi2Component,
    log: Box<Log>,
    _cb: Box<fmi2CallbackFunctions>,
}

impl Car {
    fn new() -> Car {
        let (c, log, cb) = instantiate(None);
        assert!(!c.is_null());
        unsafe {
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        }
        Car { c, log, _cb: cb }
    }

    fn set(&self, r: R, x: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &r.vr(), 1, &x) }
    }
    fn init(&self) -> fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    fn last(&self) -> String {
        self.log.lock().unwrap().last().cloned().unwrap_or_default()
    }
    fn run(&self, t0: f64, n: usize) -> Vec<u64> {
        let vrs: Vec<u32> = (0..fmu_vehicle::variables::REALS.len() as u32).collect();
        let mut out = Vec::new();
        let mut v = vec![0.0; vrs.len()];
        for k in 0..n {
            assert_eq!(
                unsafe { fmi2DoStep(self.c, t0 + k as f64 * 1e-4, 1e-4, 1) },
                fmi2OK
            );
            assert_eq!(
                unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
                fmi2OK
            );
            out.extend(v.iter().map(|x| x.to_bits()));
        }
        out
    }
}

impl Drop for Car {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

#[test]
fn impossible_parameters_are_refused_by_name() {
    for (r, bad, needle) in [
        (R::m_c, 0.0, "'m_c' = 0"),
        (R::Iyy_f, -1.0, "'Iyy_f' = -1"),
        (R::kz_p, -1e6, "'kz_p' = -1000000"),
        (R::gap_stop, -0.01, "'gap_stop' = -0.01"),
        (R::J_w, f64::NAN, "'J_w' = NaN"),
        (R::h_int, 0.01, "'h_int' = 0.01"),
        (R::m_n, 0.0, "'m_n' = 0"),
        // Finite values that used to make a step endless or give NaN outputs with fmi2OK.
        (R::h_int, 1e-12, "'h_int' = 1e-12"),
        (R::b_gear, 1e6, "'b_gear' = 1000000"),
        (R::x_pin, 1e12, "'x_pin' = 1e12"),
        (R::x_gear, 1e12, "'x_gear' = 1e12"),
        (R::m_n, 1e-5, "eps_beta"),
        (R::l_t, 1e300, "'l_t' = 1e300"),
        (R::h_f, 1e300, "'h_f' = 1e300"),
    ] {
        let car = Car::new();
        assert_eq!(car.set(r, bad), fmi2OK);
        assert_eq!(car.init(), fmi2Error, "{r:?} = {bad} accepted");
        assert!(
            car.last().contains(needle),
            "'{}' does not mention {needle}",
            car.last()
        );
        // Nothing lost: restore and initialise.
        let good = match r.spec().start {
            fmi_core::Start::Real(x) => x,
            _ => unreachable!(),
        };
        assert_eq!(car.set(r, good), fmi2OK, "{r:?} restore: {}", car.last());
        assert_eq!(car.init(), fmi2OK);
    }
}

#[test]
fn nan_torque_and_divergence_are_errors_not_nan_outputs() {
    let car = Car::new();
    assert_eq!(car.init(), fmi2OK);
    car.set(R::T_m1, f64::NAN);
    assert_eq!(unsafe { fmi2DoStep(car.c, 0.0, 1e-4, 1) }, fmi2Error);
    assert!(car.last().contains("'T_m1'"), "{}", car.last());
    car.set(R::T_m1, 100.0);
    assert_eq!(unsafe { fmi2DoStep(car.c, 0.0, 1e-4, 1) }, fmi2OK);

    // An internal step far beyond the RK4 stability limit of the 1.6 kHz mesh diverges (at
    // speed: at rest the creep-step rule would take smaller steps).
    let car = Car::new();
    car.set(R::h_int, 1e-3);
    car.set(R::v0, 30.0);
    assert_eq!(car.init(), fmi2OK);
    car.set(R::T_m1, 2500.0);
    let mut status = fmi2OK;
    let mut t = 0.0;
    for _ in 0..200 {
        status = unsafe { fmi2DoStep(car.c, t, 1e-2, 1) };
        if status != fmi2OK {
            break;
        }
        t += 1e-2;
    }
    assert_eq!(status, fmi2Error);
    assert!(car.last().contains("diverged"), "{}", car.last());
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(car.c, &R::v.vr(), 1, &mut v) }, fmi2OK);
    assert!(v.is_finite(), "outputs keep the last finite values");
    assert_eq!(
        unsafe { fmi2DoStep(car.c, t, 1e-2, 1) },
        fmi2Error,
        "no stepping after divergence"
    );
}

#[test]
fn state_serialization_continues_bit_identically() {
    let car = Car::new();
    assert_eq!(car.init(), fmi2OK);
    for r in [R::T_m1, R::T_m2, R::T_m3, R::T_m4] {
        car.set(r, 2500.0);
    }
    car.run(0.0, 50);
    let mut s: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(fmi2GetFMUstate(car.c, &mut s), fmi2OK);
        let first = car.run(50e-4, 100);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(car.c, s, &mut size), fmi2OK);
        let mut bytes = vec![0 as c_char; size];
        assert_eq!(
            fmi2SerializeFMUstate(car.c, s, bytes.as_mut_ptr(), size),
            fmi2OK
        );
        let other = Car::new();
        let mut s2: fmi2FMUstate = null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), size, &mut s2),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(other.c, s2), fmi2OK);
        assert_eq!(other.run(50e-4, 100), first);
        assert_eq!(fmi2SetFMUstate(car.c, s), fmi2OK);
        assert_eq!(car.run(50e-4, 100), first);
        fmi2FreeFMUstate(car.c, &mut s);
        fmi2FreeFMUstate(other.c, &mut s2);
    }
}

/// Instantiates MotorCar with a capturing logger and, optionally, a resources folder.
fn instantiate(
    resources: Option<&std::path::Path>,
) -> (fmi2Component, Box<Log>, Box<fmi2CallbackFunctions>) {
    let log = Box::new(Mutex::new(Vec::new()));
    let cb = Box::new(fmi2CallbackFunctions::with_logger(
        logger,
        &*log as *const Log as *mut c_void,
    ));
    let guid = CString::new(fmi_core::guid::guid::<fmu_vehicle::MotorCar>()).unwrap();
    let uri = resources.map(|r| CString::new(format!("file://{}", r.display())).unwrap());
    let res = uri.as_ref().map_or(std::ptr::null(), |u| u.as_ptr());
    let c = unsafe {
        fmi2Instantiate(
            c"car".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            res,
            &*cb,
            0,
            0,
        )
    };
    (c, log, cb)
}

#[test]
fn parameter_file_in_resources_sets_defaults_and_fmi_setters_win() {
    let dir = std::env::temp_dir().join(format!("motorcar-params-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("parameters.toml");
    std::fs::write(
        &file,
        "# lighter body, wet rail\nm_c = 35_100.0\nadhesion = 1\nlambda = 0.1 # conicity\n",
    )
    .unwrap();
    let (c, _log, _cb) = instantiate(Some(&dir));
    assert!(!c.is_null());
    let read = |r: R| {
        let mut x = 0.0;
        assert_eq!(unsafe { fmi2GetReal(c, &r.vr(), 1, &mut x) }, fmi2OK);
        x
    };
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    }
    assert_eq!(read(R::m_c), 35_100.0);
    assert_eq!(read(R::lambda), 0.1);
    let mut wet = 0;
    assert_eq!(
        unsafe { fmi2GetInteger(c, &fmu_vehicle::variables::I::adhesion.vr(), 1, &mut wet) },
        fmi2OK
    );
    assert_eq!(wet, 1);
    assert_eq!(unsafe { fmi2SetReal(c, &R::lambda.vr(), 1, &0.05) }, fmi2OK);
    assert_eq!(
        read(R::lambda),
        0.05,
        "a value set through FMI wins over the file"
    );
    unsafe { fmi2FreeInstance(c) };
    for (text, needle) in [
        (
            "m_c = heavy\n",
            "parameters.toml:1: 'm_c' needs a number, found 'heavy'",
        ),
        (
            "\nnot_a_parameter = 1\n",
            "parameters.toml:2: 'not_a_parameter' is not a variable",
        ),
        ("v = 3\n", "'v' has causality output"),
        ("[car]\n", "tables are not supported"),
    ] {
        std::fs::write(&file, text).unwrap();
        let (c, log, _cb) = instantiate(Some(&dir));
        assert!(c.is_null(), "{text} accepted");
        let msgs = log.lock().unwrap();
        assert!(
            msgs.iter().any(|m| m.contains(needle)),
            "{msgs:?} lacks {needle}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}
