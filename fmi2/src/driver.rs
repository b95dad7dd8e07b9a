//! A driver of one model's FMI 2.0 functions as an importer calls them, for the layer's ABI
//! tests and the models' smoke tests: the same generic functions the exported symbols call
//! ([`crate::ffi`]), an instance with a logger that keeps every message, typed set, get and
//! step, and [`Driver::expect_error`] naming what the logged error must mention.

use crate::ffi;
use crate::types::*;
use fmi_core::model::Model;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::marker::PhantomData;
use std::ptr::null;
use std::sync::Mutex;

/// Every message an instance logged: status, category, text.
pub type Log = Mutex<Vec<(c_int, String, String)>>;

unsafe extern "C" fn keep(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the Log the driver passed; the strings are the layer's C strings.
    let log = unsafe { &*(env as *const Log) };
    let s = |p| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    if let Ok(mut l) = log.lock() {
        l.push((status, s(category), s(message)));
    }
}

/// The model's GUID as a C string.
pub fn guid<M: Model>() -> CString {
    CString::new(fmi_core::guid::guid::<M>()).expect("no NUL")
}

/// An instance of `M` and its log; freed on drop.
pub struct Driver<M: Model> {
    pub c: fmi2Component,
    pub log: Box<Log>,
    /// How much of the log [`Driver::expect_error`] has looked at: each call must find an
    /// error logged since the previous one.
    seen: std::cell::Cell<usize>,
    _callbacks: Box<fmi2CallbackFunctions>,
    model: PhantomData<M>,
}

impl<M: Model> Driver<M> {
    /// `fmi2Instantiate` with `guid`, `kind` and `resources`: the component (null when
    /// refused) and the log, with the driver owning them when it is not null.
    pub fn instantiate(
        guid: &CStr,
        kind: fmi2Type,
        resources: Option<&str>,
    ) -> Result<Self, Box<Log>> {
        let log: Box<Log> = Box::default();
        let callbacks = Box::new(fmi2CallbackFunctions::with_logger(
            keep,
            &*log as *const Log as *mut c_void,
        ));
        let res = resources.map(|r| CString::new(r).expect("no NUL"));
        // SAFETY: valid strings and callbacks that outlive the instance (owned by the
        // driver).
        let c = unsafe {
            ffi::instantiate::<M>(
                c"driver".as_ptr(),
                kind,
                guid.as_ptr(),
                res.as_ref().map_or(null(), |r| r.as_ptr()),
                &*callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err(log);
        }
        Ok(Driver {
            c,
            log,
            seen: std::cell::Cell::new(0),
            _callbacks: callbacks,
            model: PhantomData,
        })
    }

    /// A Co-Simulation instance of `M`, instantiated without resources (so that no file on
    /// the machine changes its start values).
    pub fn new() -> Self {
        Self::instantiate(&guid::<M>(), fmi2CoSimulation, None).unwrap_or_else(|log| {
            panic!("instantiation refused: {:?}", log.lock().map(|l| l.clone()))
        })
    }

    /// Instantiated, set up at 0, the integers `ints` set, initialised.
    pub fn initialized(ints: &[(u32, i32)]) -> Self {
        let d = Self::new();
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(ffi::setup_experiment::<M>(d.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(ffi::enter_initialization_mode::<M>(d.c), fmi2OK);
            for &(vr, x) in ints {
                assert_eq!(ffi::set_integer::<M>(d.c, &vr, 1, &x), fmi2OK);
            }
            assert_eq!(ffi::exit_initialization_mode::<M>(d.c), fmi2OK);
        }
        d
    }

    /// `fmi2SetReal` of one value.
    pub fn set(&self, vr: u32, x: f64) -> fmi2Status {
        // SAFETY: a live instance, one value.
        unsafe { ffi::set_real::<M>(self.c, &vr, 1, &x) }
    }

    /// `fmi2GetReal` of one value, which must succeed.
    pub fn get(&self, vr: u32) -> f64 {
        let mut x = f64::NAN;
        // SAFETY: a live instance, one value.
        assert_eq!(
            unsafe { ffi::get_real::<M>(self.c, &vr, 1, &mut x) },
            fmi2OK
        );
        x
    }

    /// `fmi2LastSuccessfulTime`.
    pub fn time(&self) -> f64 {
        let mut t = f64::NAN;
        // SAFETY: a live instance.
        let s = unsafe { ffi::get_real_status::<M>(self.c, fmi2LastSuccessfulTime, &mut t) };
        assert_eq!(s, fmi2OK);
        t
    }

    /// One step of `h` from the instance's time.
    pub fn step(&self, h: f64) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { ffi::do_step::<M>(self.c, self.time(), h, 1) }
    }

    /// All real values after each of `n` steps of `h`, as bit patterns.
    pub fn run(&self, n: usize, h: f64) -> Vec<u64> {
        let vrs: Vec<u32> = (0..M::reals().len() as u32).collect();
        let mut out = Vec::new();
        let mut v = vec![0.0; vrs.len()];
        for _ in 0..n {
            assert_eq!(self.step(h), fmi2OK);
            // SAFETY: a live instance, matching lengths.
            let s = unsafe { ffi::get_real::<M>(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
            assert_eq!(s, fmi2OK);
            out.extend(v.iter().map(|x| x.to_bits()));
        }
        out
    }

    /// The last error message logged.
    pub fn last_error(&self) -> String {
        let log = self.log.lock().expect("log");
        log.iter()
            .rev()
            .find(|(s, _, _)| *s == fmi2Error)
            .map(|(_, _, m)| m.clone())
            .unwrap_or_default()
    }

    /// `status` is `fmi2Error`, and an error logged since the previous `expect_error` (by
    /// the call that returned `status`, not an earlier one) mentions `needle`.
    pub fn expect_error(&self, status: fmi2Status, needle: &str) {
        assert_eq!(status, fmi2Error, "expected an error mentioning '{needle}'");
        let log = self.log.lock().expect("log");
        let new: Vec<&String> = log[self.seen.get().min(log.len())..]
            .iter()
            .filter(|(s, _, _)| *s == fmi2Error)
            .map(|(_, _, m)| m)
            .collect();
        self.seen.set(log.len());
        assert!(
            new.iter().any(|m| m.contains(needle)),
            "no error logged by this call mentions '{needle}': {new:?}"
        );
    }
}

impl<M: Model> Default for Driver<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M: Model> Drop for Driver<M> {
    fn drop(&mut self) {
        // SAFETY: the instance is live and freed once.
        unsafe { ffi::free_instance::<M>(self.c) };
    }
}
