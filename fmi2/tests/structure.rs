//! ModelStructure derived by probing, and the initial values served in Initialization Mode,
//! on a model whose dependencies are known by construction: `y = k·u` with direct
//! feedthrough (computed when read), `z` a lag state starting at `z0` (no feedthrough), and
//! `w = u` only when the switch `pass` is on (off by default).

use fmi_core::instance::Instance;
use fmi_core::structure::{Unknown, derive};
use fmi_core::{
    Context, Kind, Model, ModelError, StateError, StateReader, StateWriter, Values, Variable as V,
};

fmi_core::variable_table! { real: pub enum R, pub static REALS {
    k => V::parameter("k", 2.0, "1", "Gain, 1. [E]").range(-10.0, 10.0),
    z0 => V::parameter("z0", 0.25, "1", "Initial lag state, 1. [E]").range(-10.0, 10.0),
    u => V::input("u", 1.0, "1", "Input, 1"),
    y => V::output("y", "1", "k u, 1"),
    z => V::output("z", "1", "Lag of u, 1"),
    w => V::output("w", "1", "u when pass, else 0, 1"),
} }

fmi_core::variable_table! { boolean: pub enum B, pub static BOOLEANS {
    pass => V::boolean_parameter("pass", false, "Whether w follows u. [E]"),
} }

#[derive(Clone)]
struct Gain {
    z: f64,
}

impl Gain {
    fn outputs(&self, v: &mut Values) {
        v[R::y] = v[R::k] * v[R::u];
        v[R::z] = self.z;
        v[R::w] = if v[B::pass] { v[R::u] } else { 0.0 };
    }
}

impl Model for Gain {
    const INFO: fmi_core::ModelInfo = fmi_core::ModelInfo::toy("Gain", "gain beside a lag", 0.1);
    fn reals() -> &'static [fmi_core::Variable] {
        REALS
    }
    fn integers() -> &'static [fmi_core::Variable] {
        &[]
    }
    fn booleans() -> &'static [fmi_core::Variable] {
        BOOLEANS
    }
    fn initialize(v: &mut Values, _t: f64, _c: &Context) -> Result<Self, ModelError> {
        let g = Gain { z: v[R::z0] };
        g.outputs(v);
        Ok(g)
    }
    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64, _c: &Context) -> Result<(), ModelError> {
        self.z += h * (v[R::u] - self.z);
        self.outputs(v);
        Ok(())
    }
    fn refresh(&mut self, v: &mut Values, _kind: Kind, _vrs: &[u32]) {
        self.outputs(v);
    }
    fn save(&self, w: &mut StateWriter) {
        w.f64(self.z);
    }
    fn load(r: &mut StateReader, _v: &Values) -> Result<Self, StateError> {
        Ok(Gain { z: r.f64()? })
    }
}

/// 1-based ModelVariables index (reals first, then booleans).
fn index(r: R) -> usize {
    r as usize + 1
}

#[test]
fn probing_finds_feedthrough_initial_dependencies_and_those_of_one_mode_only() {
    let s = derive::<Gain>().unwrap();
    let pass = REALS.len() + 1;
    let unknown = |r: R, deps: Vec<usize>| Unknown {
        index: index(r),
        dependencies: deps,
    };
    assert_eq!(
        s.outputs,
        vec![
            unknown(R::y, vec![index(R::u)]),
            unknown(R::z, vec![]),
            unknown(R::w, vec![index(R::u)]),
        ]
    );
    assert_eq!(
        s.initial_unknowns,
        vec![
            unknown(R::y, vec![index(R::k), index(R::u)]),
            unknown(R::z, vec![index(R::z0)]),
            unknown(R::w, vec![index(R::u), pass]),
        ]
    );
    let xml = fmi2::xml::model_description::<Gain>().unwrap();
    assert!(xml.contains(&format!(
        r#"<Unknown index="{}" dependencies="" dependenciesKind=""/>"#,
        index(R::z)
    )));
    assert!(xml.contains(&format!(
        r#"<Unknown index="{}" dependencies="{} {}" dependenciesKind="dependent dependent"/>"#,
        index(R::y),
        index(R::k),
        index(R::u)
    )));
}

fn read(i: &mut Instance<Gain>, r: R) -> f64 {
    i.get_reals(&[r.vr()]).unwrap()[0]
}

fn set(i: &mut Instance<Gain>, r: R, x: f64) {
    i.set_real(r.vr(), x).unwrap();
}

#[test]
fn initialization_mode_serves_the_initial_values_of_what_was_set_so_far() {
    let mut i = Instance::<Gain>::plain().unwrap();
    i.setup_experiment("test", 0.0, None).unwrap();
    i.enter_initialization_mode();
    assert_eq!((read(&mut i, R::y), read(&mut i, R::z)), (2.0, 0.25));
    set(&mut i, R::u, 3.0);
    set(&mut i, R::z0, -1.5);
    assert_eq!((read(&mut i, R::y), read(&mut i, R::z)), (6.0, -1.5));
    set(&mut i, R::k, 11.0);
    let e = i
        .get(
            "fmi2GetReal",
            Kind::Real,
            &[R::y.vr()],
            |_, _| {},
            |v| &v.reals,
        )
        .unwrap_err()
        .to_string();
    assert!(e.contains("'k'") && e.contains("11"), "{e}");
    assert_eq!(read(&mut i, R::k), 11.0, "a parameter reads back even so");
    set(&mut i, R::k, -1.0);
    i.exit_initialization_mode("test").unwrap();
    assert_eq!((read(&mut i, R::y), read(&mut i, R::z)), (-3.0, -1.5));
}

#[test]
fn a_non_finite_input_is_refused_at_exit_naming_it_and_the_instance_stays_usable() {
    let mut i = Instance::<Gain>::plain().unwrap();
    i.setup_experiment("test", 0.0, None).unwrap();
    i.enter_initialization_mode();
    set(&mut i, R::u, f64::NAN);
    let e = i.exit_initialization_mode("test").unwrap_err().to_string();
    assert!(e.contains("'u'") && e.contains("NaN"), "{e}");
    set(&mut i, R::u, 1.0);
    i.exit_initialization_mode("test").unwrap();
    assert_eq!(read(&mut i, R::y), 2.0);
}
