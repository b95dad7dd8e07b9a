//! The FMI 2.0 layer through its C functions, as an importer calls them, on a toy model
//! (`y = p ∫ u dt`, a step counter, a mode switch): instantiation checks, every wrong call
//! sequence and bad argument refused with a logged reason that names the culprit, non-finite
//! inputs, logging categories and `%` escaping. The models keep smoke tests of their own
//! exports (`fmu-*/tests/abi.rs`).

use fmi_core::{
    Context, Model, ModelError, StateError, StateReader, StateWriter, Values, Variable as V,
};
use fmi2::driver::{Driver, guid};
use fmi2::ffi;
use fmi2::types::*;
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

fmi_core::variable_table! { real: pub enum R, pub static REALS {
    p => V::parameter("p", 1.0, "1", "Gain, 1. [E]").range(0.0, 10.0),
    u => V::input("u", 0.0, "1", "Input, 1"),
    y => V::output("y", "1", "p times the integral of u, 1"),
} }
fmi_core::variable_table! { integer: pub enum I, pub static INTEGERS {
    steps => V::integer_output("steps", "Steps taken"),
    mode => V::integer_parameter("mode", 0, "A mode switch. [E]").range(0.0, 1.0),
} }

#[derive(Clone)]
struct Toy {
    y: f64,
    steps: i32,
}

impl Model for Toy {
    const INFO: fmi_core::ModelInfo = fmi_core::ModelInfo::toy("Toy", "integrator", 1e-3);
    fn reals() -> &'static [fmi_core::Variable] {
        REALS
    }
    fn integers() -> &'static [fmi_core::Variable] {
        INTEGERS
    }
    fn booleans() -> &'static [fmi_core::Variable] {
        &[]
    }
    fn initialize(v: &mut Values, _t: f64, _c: &Context) -> Result<Self, ModelError> {
        v[R::y] = 0.0;
        v[I::steps] = 0;
        Ok(Toy { y: 0.0, steps: 0 })
    }
    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64, _c: &Context) -> Result<(), ModelError> {
        self.y += v[R::p] * v[R::u] * h;
        self.steps += 1;
        v[R::y] = self.y;
        v[I::steps] = self.steps;
        Ok(())
    }
    fn save(&self, w: &mut StateWriter) {
        w.f64(self.y);
        w.i32(self.steps);
    }
    fn load(r: &mut StateReader, _v: &Values) -> Result<Self, StateError> {
        Ok(Toy {
            y: r.f64()?,
            steps: r.i32()?,
        })
    }
}

type Fmu = Driver<Toy>;

/// Initialised, the input at `u`.
fn running(u: f64) -> Fmu {
    let f = Fmu::initialized(&[]);
    assert_eq!(f.set(R::u.vr(), u), fmi2OK);
    f
}

#[test]
fn instantiate_checks_guid_type_and_resource_location() {
    let refused = |g: &CStr, kind, res: Option<&str>| match Fmu::instantiate(g, kind, res) {
        Ok(_) => panic!("instantiated with {g:?}, {kind}, {res:?}"),
        Err(log) => log.lock().unwrap().clone(),
    };
    let msgs = refused(
        c"{00000000-0000-0000-0000-000000000000}",
        fmi2CoSimulation,
        None,
    );
    assert!(
        msgs.iter()
            .any(|(_, _, m)| m.contains("GUID") && m.contains("{00000000")),
        "{msgs:?}"
    );
    let msgs = refused(&guid::<Toy>(), fmi2ModelExchange, None);
    assert!(
        msgs.iter().any(|(_, _, m)| m.contains("Co-Simulation")),
        "{msgs:?}"
    );
    for uri in [
        "file:///tmp/r",
        "file:////tmp/r",
        "file://localhost/tmp/r",
        "/tmp/r",
        "file:///tmp/with%20space/",
        "",
    ] {
        assert!(
            Fmu::instantiate(&guid::<Toy>(), fmi2CoSimulation, Some(uri)).is_ok(),
            "{uri}"
        );
    }
    let msgs = refused(
        &guid::<Toy>(),
        fmi2CoSimulation,
        Some("http://example.org/r"),
    );
    assert!(
        msgs.iter().any(|(_, _, m)| m.contains("not a file URI")),
        "{msgs:?}"
    );
    // No callbacks at all: refused, no crash.
    let (name, g) = (CString::new("x").unwrap(), guid::<Toy>());
    // SAFETY: valid strings; the null callbacks are what is tested.
    let c = unsafe {
        ffi::instantiate::<Toy>(
            name.as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            null(),
            null(),
            0,
            0,
        )
    };
    assert!(c.is_null());
    assert_eq!(
        ffi::parse_resource_location("file:///a%20b/c").unwrap(),
        std::path::PathBuf::from("/a b/c")
    );
    assert_eq!(
        ffi::parse_resource_location("file:////a/c").unwrap(),
        std::path::PathBuf::from("/a/c")
    );
    assert!(ffi::parse_resource_location("file://server/share").is_err());
    assert!(ffi::parse_resource_location("file:///bad%zz").is_err());
}

#[test]
fn wrong_call_sequences_are_refused_and_logged() {
    let f = Fmu::new();
    let c = f.c;
    // SAFETY: a live instance; every call is one an importer could make.
    unsafe {
        f.expect_error(
            ffi::do_step::<Toy>(c, 0.0, 1e-4, 1),
            "fmi2DoStep is not allowed in state Instantiated",
        );
        f.expect_error(
            ffi::exit_initialization_mode::<Toy>(c),
            "fmi2ExitInitializationMode is not allowed",
        );
        let mut x = 0.0;
        f.expect_error(
            ffi::get_real::<Toy>(c, &R::y.vr(), 1, &mut x),
            "illegal call sequence",
        );
        f.expect_error(
            ffi::terminate::<Toy>(c),
            "fmi2Terminate is not allowed in state Instantiated",
        );
        assert_eq!(ffi::enter_initialization_mode::<Toy>(c), fmi2OK);
        f.expect_error(
            ffi::setup_experiment::<Toy>(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2SetupExperiment is not allowed in state InitializationMode",
        );
        f.expect_error(ffi::enter_initialization_mode::<Toy>(c), "not allowed");
        assert_eq!(ffi::exit_initialization_mode::<Toy>(c), fmi2OK);
        f.expect_error(ffi::cancel_step::<Toy>(c), "fmi2CancelStep");
        assert_eq!(ffi::terminate::<Toy>(c), fmi2OK);
        f.expect_error(ffi::do_step::<Toy>(c, 0.0, 1e-4, 1), "state Terminated");
        f.expect_error(ffi::terminate::<Toy>(c), "state Terminated");
        // Reading is still allowed after termination; reset starts over.
        assert_eq!(ffi::get_real::<Toy>(c, &R::y.vr(), 1, &mut x), fmi2OK);
        assert_eq!(ffi::reset::<Toy>(c), fmi2OK);
        assert_eq!(ffi::setup_experiment::<Toy>(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    }
}

#[test]
fn bad_arguments_are_refused_and_change_nothing() {
    let f = running(2.0);
    let c = f.c;
    // SAFETY: a live instance; the bad pointers are null or point at too little, which the
    // layer must refuse before reading.
    unsafe {
        let mut x = 0.0;
        f.expect_error(
            ffi::get_real::<Toy>(c, &9999, 1, &mut x),
            "unknown Real value reference 9999",
        );
        f.expect_error(ffi::get_real::<Toy>(c, null(), 1, &mut x), "null pointer");
        f.expect_error(
            ffi::get_real::<Toy>(c, &R::y.vr(), 1, null_mut()),
            "null pointer",
        );
        assert_eq!(ffi::get_real::<Toy>(c, null(), 0, null_mut()), fmi2OK);
        // A good and a bad reference together: nothing is written.
        let vrs = [R::u.vr(), 4242];
        f.expect_error(
            ffi::set_real::<Toy>(c, vrs.as_ptr(), 2, [55.0, 1.0].as_ptr()),
            "4242",
        );
        assert_eq!(f.get(R::u.vr()), 2.0);
        f.expect_error(
            f.set(R::y.vr(), 1.0),
            "'y' (output, continuous) cannot be set",
        );
        f.expect_error(
            f.set(R::p.vr(), 1.0),
            "'p' (parameter, fixed) cannot be set after initialization",
        );
        f.expect_error(ffi::set_integer::<Toy>(c, &I::steps.vr(), 1, &3), "'steps'");
        f.expect_error(
            ffi::get_string::<Toy>(c, &0, 1, null_mut()),
            "unknown String value reference 0",
        );
        assert_eq!(ffi::get_string::<Toy>(c, null(), 0, null_mut()), fmi2OK);
        f.expect_error(f.step(0.0), "communicationStepSize = 0");
        f.expect_error(f.step(-1e-4), "communicationStepSize = -0.0001");
        f.expect_error(f.step(f64::NAN), "communicationStepSize = NaN");
        f.expect_error(
            ffi::do_step::<Toy>(c, 0.5, 1e-4, 1),
            "currentCommunicationPoint = 0.5",
        );
        let mut dummy = 0.0;
        f.expect_error(
            ffi::get_directional_derivative::<Toy>(c, null(), 0, null(), 0, null(), &mut dummy),
            "providesDirectionalDerivative",
        );
        f.expect_error(
            ffi::set_real_input_derivatives::<Toy>(c, null(), 0, null(), null()),
            "canInterpolateInputs",
        );
        f.expect_error(
            ffi::get_real_output_derivatives::<Toy>(c, null(), 0, null(), null_mut()),
            "maxOutputDerivativeOrder",
        );
        let mut st = 0;
        f.expect_error(
            ffi::get_status::<Toy>(c, fmi2DoStepStatus, &mut st),
            "synchronous",
        );
        f.expect_error(
            ffi::get_integer_status::<Toy>(c, 0, &mut st),
            "Integer status",
        );
        let mut b = 1;
        assert_eq!(
            ffi::get_boolean_status::<Toy>(c, fmi2Terminated, &mut b),
            fmi2OK
        );
        assert_eq!(b, fmi2False);
        f.expect_error(
            ffi::get_real_status::<Toy>(c, fmi2DoStepStatus, &mut dummy),
            "not a Real status",
        );
        // The instance still works after all that.
        assert_eq!(f.step(1e-4), fmi2OK);
        assert!((f.time() - 1e-4).abs() < 1e-15);
        // Null component: an error, no crash.
        assert_eq!(ffi::do_step::<Toy>(null_mut(), 0.0, 1e-4, 1), fmi2Error);
        ffi::free_instance::<Toy>(null_mut());
    }
}

#[test]
fn non_finite_inputs_fail_the_step_and_lose_nothing() {
    let f = running(2.0);
    f.run(10, 1e-4);
    let (y, t) = (f.get(R::y.vr()), f.time());
    for bad in [f64::NAN, f64::INFINITY] {
        assert_eq!(f.set(R::u.vr(), bad), fmi2OK);
        f.expect_error(f.step(1e-4), "input 'u'");
        assert_eq!(f.time(), t);
    }
    assert_eq!(f.get(R::y.vr()).to_bits(), y.to_bits());
    f.set(R::u.vr(), 2.0);
    assert_eq!(f.step(1e-4), fmi2OK);
}

#[test]
fn an_integer_outside_its_range_fails_initialization_naming_it() {
    let f = Fmu::new();
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(ffi::enter_initialization_mode::<Toy>(f.c), fmi2OK);
        assert_eq!(ffi::set_integer::<Toy>(f.c, &I::mode.vr(), 1, &7), fmi2OK);
        f.expect_error(ffi::exit_initialization_mode::<Toy>(f.c), "'mode' = 7");
        assert_eq!(ffi::set_integer::<Toy>(f.c, &I::mode.vr(), 1, &1), fmi2OK);
        assert_eq!(ffi::exit_initialization_mode::<Toy>(f.c), fmi2OK);
    }
}

#[test]
fn debug_logging_categories_and_percent_escaping() {
    let f = running(0.0);
    let c = f.c;
    // SAFETY: a live instance; the category arrays hold valid C strings.
    unsafe {
        let cats = [c"logCalls".as_ptr()];
        assert_eq!(
            ffi::set_debug_logging::<Toy>(c, 1, 1, cats.as_ptr()),
            fmi2OK
        );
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
            ffi::set_debug_logging::<Toy>(c, 1, 1, bad.as_ptr()),
            "unknown log category 'log%%s'",
        );
        assert_eq!(ffi::set_debug_logging::<Toy>(c, 0, 0, null()), fmi2OK);
        let n = f.log.lock().unwrap().len();
        f.step(1e-4);
        assert_eq!(
            f.log.lock().unwrap().len(),
            n,
            "logging off: no call messages"
        );
        // Errors are always reported.
        f.expect_error(f.set(R::y.vr(), 0.0), "'y'");
    }
}
