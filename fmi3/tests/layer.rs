//! The FMI 3.0 layer on its own, through its C functions, with a toy model: an integrator
//! `x(t) = x0 + ∫ k·u dt` with an integer count of steps and a boolean switch that freezes
//! it, so that every type the layer serves (Float64, Int32, Boolean) and `time` is exercised.
//! Call sequence, bad arguments, logging, FMU states and the model description.

use fmi_core::{
    Context, Model, ModelError, StateError, StateReader, StateWriter, Values, Variable as V,
};
use fmi3::calls::{CALL_TABLE, Call};
use fmi3::ffi;
use fmi3::types::*;
use std::ffi::{CStr, CString, c_void};
use std::sync::Mutex;

fmi_core::variable_table! { real: pub enum R, pub static REALS {
    k => V::parameter("k", 2.0, "1", "Gain, 1. [E]"),
    u => V::input("u", 1.0, "1", "Input, 1"),
    x => V::output("x", "1", "Integral of k·u, 1"),
} }
fmi_core::variable_table! { integer: pub enum I, pub static INTEGERS {
    steps => V::integer_output("steps", "Steps taken"),
} }
fmi_core::variable_table! { boolean: pub enum B, pub static BOOLEANS {
    frozen => V::boolean_parameter("frozen", false, "Hold x where it is. [E]"),
} }

#[derive(Clone)]
struct Integrator {
    x: f64,
    steps: i32,
}

impl Model for Integrator {
    const INFO: fmi_core::ModelInfo = fmi_core::ModelInfo::toy("Integrator", "toy integrator", 0.1);
    fn reals() -> &'static [fmi_core::Variable] {
        REALS
    }
    fn integers() -> &'static [fmi_core::Variable] {
        INTEGERS
    }
    fn booleans() -> &'static [fmi_core::Variable] {
        BOOLEANS
    }
    fn initialize(v: &mut Values, _t: f64, _c: &Context) -> Result<Self, ModelError> {
        v[R::x] = 0.0;
        v[I::steps] = 0;
        Ok(Integrator { x: 0.0, steps: 0 })
    }
    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64, _c: &Context) -> Result<(), ModelError> {
        if !v[B::frozen] {
            self.x += v[R::k] * v[R::u] * h;
        }
        self.steps += 1;
        v[R::x] = self.x;
        v[I::steps] = self.steps;
        Ok(())
    }
    fn save(&self, w: &mut StateWriter) {
        w.f64(self.x);
        w.i32(self.steps);
    }
    fn load(r: &mut StateReader, _v: &Values) -> Result<Self, StateError> {
        Ok(Integrator {
            x: r.f64()?,
            steps: r.i32()?,
        })
    }
}

static LOGGED: Mutex<Vec<(i32, String, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn keep(
    _env: *mut c_void,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    // SAFETY: the layer passes C strings.
    let (c, m) = unsafe { (CStr::from_ptr(category), CStr::from_ptr(message)) };
    LOGGED.lock().unwrap().push((
        status,
        c.to_string_lossy().into_owned(),
        m.to_string_lossy().into_owned(),
    ));
}

/// The messages logged for this test's instance name tag since the last call.
fn logged(tag: &str) -> Vec<String> {
    let mut all = LOGGED.lock().unwrap();
    let mine: Vec<String> = all
        .iter()
        .filter(|(_, _, m)| m.contains(tag))
        .map(|(_, _, m)| m.clone())
        .collect();
    all.retain(|(_, _, m)| !m.contains(tag));
    mine
}

fn token() -> CString {
    CString::new(<fmi3::Fmi3 as fmi_core::instance::Version>::token::<
        Integrator,
    >())
    .unwrap()
}

fn instantiate_with(token: &CStr, event_mode: bool) -> fmi3Instance {
    // SAFETY: valid strings and a callback that outlives the instance.
    unsafe {
        ffi::instantiate_co_simulation::<Integrator>(
            c"toy".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            0,
            fmi3Boolean::from(event_mode),
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(keep),
            None,
        )
    }
}

/// An instance in Step Mode.
fn stepping() -> fmi3Instance {
    let c = instantiate_with(&token(), false);
    assert!(!c.is_null());
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            ffi::enter_initialization_mode::<Integrator>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi3OK
        );
        assert_eq!(
            ffi::instance_call::<Integrator>(c, Call::ExitInitializationMode),
            fmi3OK
        );
    }
    c
}

fn vr(kind: fmi_core::Kind, index: u32) -> u32 {
    fmi3::value_reference(kind, index)
}

unsafe fn get_f64(c: fmi3Instance, vrs: &[u32]) -> Result<Vec<f64>, fmi3Status> {
    let mut out = vec![0.0; vrs.len()];
    // SAFETY: contract of the caller.
    let s = unsafe {
        ffi::get::<Integrator, f64, f64>(
            c,
            Call::GetFloat64,
            fmi_core::Kind::Real,
            vrs.as_ptr(),
            vrs.len(),
            out.as_mut_ptr(),
            vrs.len(),
            |v| &v.reals,
            |x| x,
            Some,
        )
    };
    if s == fmi3OK { Ok(out) } else { Err(s) }
}

unsafe fn set_f64(c: fmi3Instance, vrs: &[u32], xs: &[f64]) -> fmi3Status {
    // SAFETY: contract of the caller.
    unsafe {
        ffi::set::<Integrator, f64, f64>(
            c,
            Call::SetFloat64,
            fmi_core::Kind::Real,
            vrs.as_ptr(),
            vrs.len(),
            xs.as_ptr(),
            xs.len(),
            |v| &mut v.reals,
            |x| x,
        )
    }
}

unsafe fn step(c: fmi3Instance, t: f64, h: f64) -> (fmi3Status, [u8; 3], f64) {
    let (mut a, mut b, mut e, mut last) = (7u8, 7u8, 7u8, -1.0);
    // SAFETY: contract of the caller.
    let s = unsafe { ffi::do_step::<Integrator>(c, t, h, 1, &mut a, &mut b, &mut e, &mut last) };
    (s, [a, b, e], last)
}

#[test]
fn the_call_table_has_every_function_of_the_headers_once() {
    let mut names: Vec<&str> = CALL_TABLE.iter().map(|(_, n)| *n).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), 75);
    assert!(names.iter().all(|n| n.starts_with("fmi3")));
}

#[test]
fn value_references_are_unique_across_types_and_time_is_zero() {
    use fmi_core::Kind::*;
    let all = [
        vr(Real, 0),
        vr(Real, 1),
        vr(Real, 2),
        vr(Integer, 0),
        vr(Boolean, 0),
        fmi3::TIME_VR,
    ];
    let mut sorted = all.to_vec();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), all.len());
    for (kind, i) in [(Real, 2), (Integer, 0), (Boolean, 0)] {
        assert_eq!(fmi3::index_of(kind, vr(kind, i)), Some(i));
    }
    assert_eq!(fmi3::index_of(Integer, vr(Real, 0)), None);
    assert_eq!(fmi3::index_of(Real, fmi3::TIME_VR), None);
}

#[test]
fn a_step_integrates_reads_time_and_reports_no_event() {
    let c = stepping();
    // SAFETY: a live instance in Step Mode.
    unsafe {
        let (s, flags, last) = step(c, 0.0, 0.25);
        assert_eq!((s, flags, last), (fmi3OK, [0, 0, 0], 0.25));
        let got = get_f64(c, &[vr(fmi_core::Kind::Real, R::x.vr()), fmi3::TIME_VR]).unwrap();
        // x = k·u·h = 2·1·0.25.
        assert_eq!(got, vec![0.5, 0.25]);
        // time between two others keeps each value at its place; a long list (beyond the
        // stack buffer) reads the same.
        let k = vr(fmi_core::Kind::Real, R::k.vr());
        let x = vr(fmi_core::Kind::Real, R::x.vr());
        assert_eq!(
            get_f64(c, &[x, fmi3::TIME_VR, k]).unwrap(),
            vec![0.5, 0.25, 2.0]
        );
        let long: Vec<u32> = (0..40).map(|n| if n % 2 == 0 { x } else { k }).collect();
        let want: Vec<f64> = (0..40)
            .map(|n| if n % 2 == 0 { 0.5 } else { 2.0 })
            .collect();
        assert_eq!(get_f64(c, &long).unwrap(), want);
        let mut steps = 0;
        let v = vr(fmi_core::Kind::Integer, I::steps.vr());
        assert_eq!(
            ffi::get::<Integrator, i32, i32>(
                c,
                Call::GetInt32,
                fmi_core::Kind::Integer,
                &v,
                1,
                &mut steps,
                1,
                |v| &v.integers,
                |x| x,
                |_| None
            ),
            fmi3OK
        );
        assert_eq!(steps, 1);
        ffi::free_instance::<Integrator>(c);
    }
}

#[test]
fn a_boolean_parameter_is_set_as_a_c_bool_byte() {
    let c = instantiate_with(&token(), false);
    let v = vr(fmi_core::Kind::Boolean, B::frozen.vr());
    // SAFETY: a live instance.
    unsafe {
        // Any non-zero byte is true (C's bool crosses as one byte).
        let yes: u8 = 2;
        assert_eq!(
            ffi::set::<Integrator, bool, u8>(
                c,
                Call::SetBoolean,
                fmi_core::Kind::Boolean,
                &v,
                1,
                &yes,
                1,
                |v| &mut v.booleans,
                |x| x != 0
            ),
            fmi3OK
        );
        assert_eq!(
            ffi::enter_initialization_mode::<Integrator>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi3OK
        );
        let mut back = 9u8;
        assert_eq!(
            ffi::get::<Integrator, bool, u8>(
                c,
                Call::GetBoolean,
                fmi_core::Kind::Boolean,
                &v,
                1,
                &mut back,
                1,
                |v| &v.booleans,
                u8::from,
                |_| None
            ),
            fmi3OK
        );
        assert_eq!(back, 1);
        assert_eq!(
            ffi::instance_call::<Integrator>(c, Call::ExitInitializationMode),
            fmi3OK
        );
        step(c, 0.0, 0.5);
        assert_eq!(
            get_f64(c, &[vr(fmi_core::Kind::Real, R::x.vr())]).unwrap(),
            vec![0.0],
            "frozen"
        );
        ffi::free_instance::<Integrator>(c);
    }
}

#[test]
fn calls_out_of_sequence_are_refused_naming_the_function_and_the_state() {
    let c = instantiate_with(&token(), false);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(step(c, 0.0, 0.1).0, fmi3Error);
        assert_eq!(
            ffi::instance_call::<Integrator>(c, Call::Terminate),
            fmi3Error
        );
        let m = logged("not allowed");
        assert!(
            m.iter()
                .any(|m| m.contains("fmi3DoStep is not allowed in state Instantiated")),
            "{m:?}"
        );
        assert!(
            m.iter()
                .any(|m| m.contains("fmi3Terminate is not allowed in state Instantiated")),
            "{m:?}"
        );
        ffi::free_instance::<Integrator>(c);
        let c = stepping();
        assert_eq!(ffi::instance_call::<Integrator>(c, Call::Terminate), fmi3OK);
        assert_eq!(step(c, 0.0, 0.1).0, fmi3Error);
        assert!(
            logged("not allowed")
                .iter()
                .any(|m| m.contains("in state Terminated"))
        );
        assert_eq!(ffi::instance_call::<Integrator>(c, Call::Reset), fmi3OK);
        assert_eq!(
            ffi::enter_initialization_mode::<Integrator>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi3OK
        );
        ffi::free_instance::<Integrator>(c);
    }
}

#[test]
fn bad_arguments_are_refused_naming_the_culprit_and_change_nothing() {
    let c = stepping();
    let x = vr(fmi_core::Kind::Real, R::x.vr());
    let u = vr(fmi_core::Kind::Real, R::u.vr());
    // SAFETY: a live instance; the bad pointers are null, which the layer must refuse.
    unsafe {
        // An Int32 reference through the Float64 getter, an unknown one, time set.
        assert_eq!(
            get_f64(c, &[vr(fmi_core::Kind::Integer, 0)]),
            Err(fmi3Error)
        );
        assert_eq!(get_f64(c, &[999]), Err(fmi3Error));
        assert_eq!(set_f64(c, &[fmi3::TIME_VR], &[1.0]), fmi3Error);
        let m = logged("value reference");
        assert!(
            m.iter()
                .any(|m| m.contains("unknown Float64 value reference 100000")),
            "{m:?}"
        );
        assert!(
            m.iter()
                .any(|m| m.contains("unknown Float64 value reference 999")),
            "{m:?}"
        );
        assert!(logged("independent").iter().any(|m| m.contains("'time'")));
        // nValues must match (all scalars); a null values pointer is refused.
        let mut out = [0.0; 2];
        assert_eq!(
            ffi::get::<Integrator, f64, f64>(
                c,
                Call::GetFloat64,
                fmi_core::Kind::Real,
                &x,
                1,
                out.as_mut_ptr(),
                2,
                |v| &v.reals,
                |x| x,
                Some
            ),
            fmi3Error
        );
        assert!(
            logged("nValues")
                .iter()
                .any(|m| m.contains("nValues = 2 but nValueReferences = 1"))
        );
        assert_eq!(
            ffi::get::<Integrator, f64, f64>(
                c,
                Call::GetFloat64,
                fmi_core::Kind::Real,
                &x,
                1,
                std::ptr::null_mut(),
                1,
                |v| &v.reals,
                |x| x,
                Some
            ),
            fmi3Error
        );
        assert!(
            logged("null pointer")
                .iter()
                .any(|m| m.contains("'values'"))
        );
        // A NaN input is refused at the step, which then changes nothing.
        assert_eq!(set_f64(c, &[u], &[f64::NAN]), fmi3OK);
        assert_eq!(step(c, 0.0, 0.1).0, fmi3Error);
        assert!(
            logged("input")
                .iter()
                .any(|m| m.contains("input 'u' = NaN"))
        );
        assert_eq!(set_f64(c, &[u], &[1.0]), fmi3OK);
        assert_eq!(
            step(c, 0.0, 0.1).0,
            fmi3OK,
            "the refused step left the time at 0"
        );
        // DoStep's output pointers are required.
        let (mut a, mut b, mut e) = (0u8, 0u8, 0u8);
        assert_eq!(
            ffi::do_step::<Integrator>(
                c,
                0.1,
                0.1,
                1,
                &mut a,
                &mut b,
                &mut e,
                std::ptr::null_mut()
            ),
            fmi3Error
        );
        assert!(
            logged("null pointer")
                .iter()
                .any(|m| m.contains("'lastSuccessfulTime'"))
        );
        ffi::free_instance::<Integrator>(c);
    }
}

#[test]
fn instantiation_refuses_a_wrong_token_and_event_mode() {
    assert!(instantiate_with(c"{not-the-token}", false).is_null());
    assert!(
        logged("does not match")
            .iter()
            .any(|m| m.contains("instantiationToken '{not-the-token}'"))
    );
    assert!(instantiate_with(&token(), true).is_null());
    assert!(
        logged("eventModeUsed")
            .iter()
            .any(|m| m.contains("hasEventMode=\"false\""))
    );
    // SAFETY: no instance is created.
    let me = unsafe {
        ffi::instantiate_other::<Integrator>(
            Call::InstantiateModelExchange,
            std::ptr::null_mut(),
            Some(keep),
        )
    };
    assert!(me.is_null());
    assert!(
        logged("Co-Simulation only")
            .iter()
            .any(|m| m.contains("fmi3InstantiateModelExchange"))
    );
}

#[test]
fn functions_not_provided_say_why() {
    let c = stepping();
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            ffi::unsupported::<Integrator>(
                c,
                Call::EnterEventMode,
                "no Event Mode (hasEventMode=\"false\")"
            ),
            fmi3Error
        );
        assert!(
            logged("Event Mode")
                .iter()
                .any(|m| m.contains("fmi3EnterEventMode: no Event Mode"))
        );
        let v = 5u32;
        assert_eq!(
            ffi::no_variables::<Integrator>(c, Call::GetFloat32, "Float32", &v, 1),
            fmi3Error
        );
        assert!(
            logged("Float32")
                .iter()
                .any(|m| m.contains("unknown Float32 value reference 5"))
        );
        assert_eq!(
            ffi::no_variables::<Integrator>(c, Call::GetFloat32, "Float32", std::ptr::null(), 0),
            fmi3OK
        );
        ffi::free_instance::<Integrator>(c);
    }
}

#[test]
fn debug_logging_switches_categories_and_errors_carry_their_status_and_category() {
    let c = stepping();
    // SAFETY: a live instance.
    unsafe {
        let bad = [c"logNoSuchThing".as_ptr()];
        assert_eq!(
            ffi::set_debug_logging::<Integrator>(c, 1, 1, bad.as_ptr()),
            fmi3Error
        );
        assert!(
            logged("unknown log category")
                .iter()
                .any(|m| m.contains("logNoSuchThing"))
        );
        let calls = [c"logCalls".as_ptr()];
        assert_eq!(
            ffi::set_debug_logging::<Integrator>(c, 1, 1, calls.as_ptr()),
            fmi3OK
        );
        step(c, 0.0, 0.125);
        let m = logged("fmi3DoStep(");
        assert!(
            m.iter().any(|m| m.contains("communicationStepSize=0.125")),
            "{m:?}"
        );
        assert_eq!(get_f64(c, &[777]), Err(fmi3Error));
        let all = LOGGED.lock().unwrap();
        let e = all
            .iter()
            .find(|(_, _, m)| m.contains("reference 777"))
            .expect("logged");
        assert_eq!((e.0, e.1.as_str()), (fmi3Error, "logStatusError"));
        drop(all);
        ffi::free_instance::<Integrator>(c);
    }
}

#[test]
fn a_restored_state_continues_bit_identically_and_foreign_states_are_refused() {
    let a = stepping();
    let b = stepping();
    let x = vr(fmi_core::Kind::Real, R::x.vr());
    // SAFETY: live instances; states are created and freed by the layer.
    unsafe {
        step(a, 0.0, 0.1);
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(ffi::get_fmu_state::<Integrator>(a, &mut s), fmi3OK);
        let mut size = 0usize;
        assert_eq!(
            ffi::serialized_fmu_state_size::<Integrator>(a, s, &mut size),
            fmi3OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            ffi::serialize_fmu_state::<Integrator>(a, s, bytes.as_mut_ptr(), size),
            fmi3OK
        );
        let mut s2: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            ffi::deserialize_fmu_state::<Integrator>(b, bytes.as_ptr(), size, &mut s2),
            fmi3OK
        );
        assert_eq!(ffi::set_fmu_state::<Integrator>(b, s2), fmi3OK);
        step(a, 0.1, 0.3);
        step(b, 0.1, 0.3);
        let (xa, xb) = (get_f64(a, &[x]).unwrap()[0], get_f64(b, &[x]).unwrap()[0]);
        assert_eq!(xa.to_bits(), xb.to_bits());
        // A state of the same model's FMI 2.0 instance carries another tag.
        let two = fmi2::Inst::<Integrator>::plain().unwrap().snapshot();
        let foreign = Box::into_raw(Box::new(two)) as fmi3FMUState;
        assert_eq!(ffi::set_fmu_state::<Integrator>(a, foreign), fmi3Error);
        assert!(
            logged("FMUState was not created")
                .iter()
                .any(|m| m.contains("fmi3SetFMUState"))
        );
        drop(Box::from_raw(
            foreign as *mut fmi_core::instance::Snapshot<Integrator, fmi2::Fmi2>,
        ));
        // Bytes serialized by the FMI 2.0 layer name another token.
        let two_bytes = fmi2::Inst::<Integrator>::serialize(
            &fmi2::Inst::<Integrator>::plain().unwrap().snapshot(),
        );
        let mut s3: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            ffi::deserialize_fmu_state::<Integrator>(
                a,
                two_bytes.as_ptr(),
                two_bytes.len(),
                &mut s3
            ),
            fmi3Error
        );
        assert!(
            logged("not for this model")
                .iter()
                .any(|m| m.contains("fmi3DeserializeFMUState"))
        );
        for mut st in [s, s2] {
            assert_eq!(ffi::free_fmu_state::<Integrator>(a, &mut st), fmi3OK);
            assert!(st.is_null());
        }
        ffi::free_instance::<Integrator>(a);
        ffi::free_instance::<Integrator>(b);
    }
}

#[test]
fn the_model_description_is_fmi_3_with_time_and_value_references_by_type() {
    let xml = fmi3::xml::model_description::<Integrator>().unwrap();
    assert!(xml.contains(r#"fmiVersion="3.0""#));
    assert!(xml.contains(r#"<Float64 name="time" valueReference="0" description="Simulation time, s" causality="independent" variability="continuous"/>"#));
    assert!(xml.contains(r#"<Float64 name="k" valueReference="1""#));
    assert!(xml.contains(r#"<Int32 name="steps" valueReference="100000""#));
    assert!(xml.contains(r#"<Boolean name="frozen" valueReference="200000""#));
    // x depends on no input directly (it integrates); steps neither.
    assert!(
        xml.contains(r#"<Output valueReference="3" dependencies="" dependenciesKind=""/>"#),
        "{xml}"
    );
    assert!(xml.contains(r#"hasEventMode="false""#));
}

#[test]
fn start_values_are_served_in_instantiated_and_computed_ones_are_refused_by_name() {
    let c = instantiate_with(&token(), false);
    let (k, x) = (
        vr(fmi_core::Kind::Real, R::k.vr()),
        vr(fmi_core::Kind::Real, R::x.vr()),
    );
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(get_f64(c, &[k, fmi3::TIME_VR]).unwrap(), vec![2.0, 0.0]);
        assert_eq!(get_f64(c, &[x]), Err(fmi3Error));
        assert!(
            logged("computed at initialization")
                .iter()
                .any(|m| m.contains("'x'"))
        );
        ffi::free_instance::<Integrator>(c);
    }
}

#[test]
fn a_hash_in_a_message_is_doubled_as_fmi3_wants_a_literal_one() {
    let c = stepping();
    // SAFETY: a live instance; the category name is the importer's text, quoted back.
    unsafe {
        let odd = [c"log#1#".as_ptr()];
        assert_eq!(
            ffi::set_debug_logging::<Integrator>(c, 1, 1, odd.as_ptr()),
            fmi3Error
        );
        let m = logged("unknown log category");
        assert!(m.iter().any(|m| m.contains("'log##1##'")), "{m:?}");
        ffi::free_instance::<Integrator>(c);
    }
}
