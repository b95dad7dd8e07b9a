//! A safe driver for TractionMotor instances in tests, through the same `Instance` the C
//! functions use (the ABI tests call the C functions themselves).
#![allow(dead_code)]

use fmi2::instance::Instance;
use fmi2::{Kind, Logger};
use fmu_motor::TractionMotor;
use fmu_motor::machine::MachineParams;
use fmu_motor::variables::{B, I, R};

pub struct Motor {
    pub inst: Instance<TractionMotor>,
    pub h: f64,
}

impl Motor {
    /// Instantiated, not yet initialised.
    pub fn instantiated() -> Motor {
        let logger = Logger::new(None, std::ptr::null_mut(), "test", false);
        let guid = fmi2::guid::guid::<TractionMotor>();
        let mut inst = Instance::new(logger, true, &guid, None).expect("instantiate");
        inst.setup_experiment(0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        Motor { inst, h: 1e-4 }
    }

    /// Initialised with the given parameter overrides.
    pub fn new(reals: &[(R, f64)], ints: &[(I, i32)], bools: &[(B, bool)]) -> Motor {
        let mut m = Motor::instantiated();
        for &(r, x) in reals {
            m.set(r, x);
        }
        for &(i, x) in ints {
            m.inst
                .set("fmi2SetInteger", Kind::Integer, &[i.vr()], &[x], |v| {
                    &mut v.integers
                })
                .unwrap();
        }
        for &(b, x) in bools {
            m.inst
                .set("fmi2SetBoolean", Kind::Boolean, &[b.vr()], &[x], |v| {
                    &mut v.booleans
                })
                .unwrap();
        }
        m.inst.exit_initialization_mode().expect("valid parameters");
        m
    }

    /// Torque control at a fixed rotor speed.
    pub fn torque_control(omega: f64, torque: f64) -> Motor {
        let mut m = Motor::new(&[], &[(I::control_mode, 1)], &[]);
        m.set(R::omega_m, omega);
        m.set(R::T_ref_in, torque);
        m
    }

    pub fn set(&mut self, r: R, x: f64) {
        self.inst
            .set("fmi2SetReal", Kind::Real, &[r.vr()], &[x], |v| &mut v.reals)
            .unwrap();
    }
    pub fn get(&self, r: R) -> f64 {
        self.inst.values()[r]
    }
    pub fn geti(&self, i: I) -> i32 {
        self.inst.values()[i]
    }
    pub fn time(&self) -> f64 {
        self.inst.time()
    }
    pub fn step(&mut self) {
        let t = self.inst.time();
        self.inst.do_step(t, self.h).expect("step");
    }
    /// Steps for `duration` seconds, calling `f` after each step.
    pub fn run(&mut self, duration: f64, mut f: impl FnMut(&Motor)) {
        let n = (duration / self.h).round() as usize;
        for _ in 0..n {
            self.step();
            f(self);
        }
    }
    /// Stator and rotor current space vectors (power-invariant αβ) from the phase outputs.
    pub fn currents(&self) -> (num_complex::Complex64, num_complex::Complex64) {
        use fmu_motor::frames::clarke;
        (
            clarke([self.get(R::i_s_a), self.get(R::i_s_b), self.get(R::i_s_c)]),
            clarke([self.get(R::i_r_a), self.get(R::i_r_b), self.get(R::i_r_c)]),
        )
    }
}

/// Machine constants from the default parameter values (the declared start values).
pub fn default_machine() -> MachineParams {
    let start = |r: R| match r.spec().start {
        fmi2::Start::Real(x) => x,
        _ => unreachable!(),
    };
    let lm = start(R::Lm);
    let p = match I::n_p.spec().start {
        fmi2::Start::Integer(x) => f64::from(x),
        _ => unreachable!(),
    };
    MachineParams::new(
        start(R::Rs),
        start(R::Rr),
        lm + start(R::Lls),
        lm + start(R::Llr),
        lm,
        p,
    )
}

pub fn start_value(r: R) -> f64 {
    match r.spec().start {
        fmi2::Start::Real(x) => x,
        _ => unreachable!("{r:?} has no real start value"),
    }
}

/// Running mean.
#[derive(Default)]
pub struct Mean {
    pub sum: f64,
    pub n: usize,
}
impl Mean {
    pub fn add(&mut self, x: f64) {
        self.sum += x;
        self.n += 1;
    }
    pub fn get(&self) -> f64 {
        self.sum / self.n as f64
    }
}
