//! ModelStructure probing finds a dependency that shows only far from the defaults: a torque
//! limit `lim = min(t_max, p_max/|ω|)` is `t_max` at the default speed 0 and near it, so
//! moving `p_max` or `ω` a little changes nothing there. The probe moves the ranged input
//! across its range and probes everything again at a spread point, where the power limit
//! binds.

use fmi_core::structure::derive;
use fmi_core::{
    Context, Model, ModelError, StateError, StateReader, StateWriter, Values, Variable as V,
};

fmi_core::variable_table! { real: pub enum R, pub static REALS {
    t_max => V::parameter("t_max", 2500.0, "1", "Torque limit, 1. [E]").range(1.0, 1e4),
    p_max => V::parameter("p_max", 4e5, "1", "Power limit, 1. [E]").range(1.0, 1e7),
    gain => V::parameter("gain", 2.0, "1", "Unrelated gain, 1. [E]").range(0.0, 10.0),
    omega => V::input("omega", 0.0, "1", "Speed, 1").range(-2000.0, 2000.0),
    lim => V::output("lim", "1", "min(t_max, p_max/|omega|), 1"),
    doubled => V::output("doubled", "1", "gain times 2, 1"),
} }

#[derive(Clone)]
struct Limiter;

impl Limiter {
    fn outputs(v: &mut Values) {
        v[R::lim] = v[R::t_max].min(v[R::p_max] / v[R::omega].abs());
        v[R::doubled] = 2.0 * v[R::gain];
    }
}

impl Model for Limiter {
    const INFO: fmi_core::ModelInfo =
        fmi_core::ModelInfo::toy("Limiter", "a limit that binds only at speed", 0.1);
    fn reals() -> &'static [fmi_core::Variable] {
        REALS
    }
    fn integers() -> &'static [fmi_core::Variable] {
        &[]
    }
    fn booleans() -> &'static [fmi_core::Variable] {
        &[]
    }
    fn initialize(v: &mut Values, _t: f64, _c: &Context) -> Result<Self, ModelError> {
        Limiter::outputs(v);
        Ok(Limiter)
    }
    fn do_step(
        &mut self,
        v: &mut Values,
        _t: f64,
        _h: f64,
        _c: &Context,
    ) -> Result<(), ModelError> {
        Limiter::outputs(v);
        Ok(())
    }
    fn save(&self, _w: &mut StateWriter) {}
    fn load(_r: &mut StateReader, _v: &Values) -> Result<Self, StateError> {
        Ok(Limiter)
    }
}

#[test]
fn a_limit_that_binds_only_at_speed_declares_its_dependencies() {
    let s = derive::<Limiter>().unwrap();
    // 1-based positions: t_max 1, p_max 2, gain 3, omega 4, lim 5, doubled 6.
    let of = |index: usize| {
        s.initial_unknowns
            .iter()
            .find(|u| u.index == index)
            .map(|u| u.dependencies.clone())
            .unwrap()
    };
    // The power limit binds at |omega| > p_max/t_max = 160: only the spread finds it.
    assert_eq!(of(5), vec![1, 2, 4]);
    assert_eq!(of(6), vec![3]);
}
