//! A seeded random call-sequence fuzzer for any model behind this layer: it drives the C
//! functions (the same generic functions the 34 exported symbols call) with sequences a
//! hostile or careless importer could send: every function in every state, value references
//! in and out of range, values from the start values to NaN, ±inf, ±1e300 and 5e-324, odd
//! step sizes, FMU states saved, restored, serialized, deserialized after bit flips,
//! truncation and splicing, resets, a second instance, frees and re-instantiations.
//!
//! Each call must return (any status) without a panic escaping or a crash; a watchdog fails
//! the run when one call takes longer than the bound. The models' tests call [`run`] for a
//! bounded number of calls (CI) and longer on demand (`FUZZ_CALLS`, `FUZZ_SEED`).

use crate::ffi;
use crate::types::*;
use fmi_core::model::Model;
use std::ffi::{CString, c_char, c_int};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// xorshift64*: reproducible from the seed.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n.max(1)
    }
    fn chance(&mut self, one_in: u64) -> bool {
        self.below(one_in) == 0
    }
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len() as u64) as usize]
    }
}

/// What the run did.
#[derive(Debug, Default)]
pub struct Report {
    pub calls: u64,
    pub ok: u64,
    pub errors: u64,
    pub steps_ok: u64,
    pub states_restored: u64,
    pub longest_call: Duration,
}

const HOSTILE: [f64; 11] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e300,
    -1e300,
    5e-324,
    -5e-324,
    0.0,
    -0.0,
    1.7e308,
    -1.0,
];

/// A value for a real: mostly near the declared start, sometimes hostile.
fn real_value(rng: &mut Rng, start: f64) -> f64 {
    match rng.below(6) {
        0 => *rng.pick(&HOSTILE),
        1 => start * (1.0 + 0.5 * ((rng.below(2001) as f64 - 1000.0) / 1000.0)),
        2 => f64::from_bits(rng.next()),
        _ => start,
    }
}

/// An instance under test with the FMU states it has handed out.
struct Live {
    c: fmi2Component,
    /// How far along the ordinary sequence the fuzzer believes it is: 0 instantiated, 1 set
    /// up, 2 in initialisation mode, 3 stepping.
    phase: u8,
    time: f64,
    states: Vec<fmi2FMUstate>,
    blobs: Vec<Vec<u8>>,
}

extern "C" fn quiet_logger(
    _env: fmi2ComponentEnvironment,
    _name: fmi2String,
    _status: fmi2Status,
    _category: fmi2String,
    _message: fmi2String,
) {
}

/// Runs `calls` random calls from `seed`, each within `bound`; panics naming the seed and
/// the call when one does not return in time.
pub fn run<M: Model>(seed: u64, calls: u64, bound: Duration) -> Report {
    let progress = std::sync::Arc::new(AtomicU64::new(0));
    let watched = progress.clone();
    let (done_tx, done_rx) = std::sync::mpsc::channel::<()>();
    let watchdog = std::thread::spawn(move || {
        let mut last = u64::MAX;
        loop {
            match done_rx.recv_timeout(bound) {
                Ok(()) | Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => return,
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
                    let now = watched.load(Ordering::Relaxed);
                    if now == last {
                        eprintln!(
                            "fuzz: call {now} of seed {seed} has not returned within {bound:?} (a hang)"
                        );
                        std::process::abort();
                    }
                    last = now;
                }
            }
        }
    });
    let report = drive::<M>(seed, calls, &progress);
    let _ = done_tx.send(());
    let _ = watchdog.join();
    report
}

fn instantiate<M: Model>(
    rng: &mut Rng,
    guid: &CString,
    callbacks: &fmi2CallbackFunctions,
) -> fmi2Component {
    let name = c"fuzz";
    let wrong = c"{00000000-0000-0000-0000-000000000000}";
    let g = if rng.chance(20) {
        wrong.as_ptr()
    } else {
        guid.as_ptr()
    };
    let kind = if rng.chance(20) {
        fmi2ModelExchange
    } else {
        fmi2CoSimulation
    };
    // SAFETY: valid C strings and callbacks that outlive the instance.
    unsafe {
        ffi::instantiate::<M>(
            name.as_ptr(),
            kind,
            g,
            std::ptr::null(),
            callbacks,
            0,
            c_int::from(rng.chance(4)),
        )
    }
}

fn drive<M: Model>(seed: u64, calls: u64, progress: &AtomicU64) -> Report {
    // splitmix64 of the seed: distinct seeds give distinct, non-zero states.
    let mut z = seed.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    let mut rng = Rng((z ^ (z >> 31)).max(1));
    let mut report = Report::default();
    let guid = CString::new(fmi_core::guid::guid::<M>()).expect("GUID without NUL");
    let callbacks = fmi2CallbackFunctions::with_logger(quiet_logger, std::ptr::null_mut());
    let (nr, ni, nb) = (M::reals().len(), M::integers().len(), M::booleans().len());
    let starts: Vec<f64> = M::reals()
        .iter()
        .map(|v| match v.start {
            fmi_core::variables::Start::Real(x) => x,
            _ => 0.0,
        })
        .collect();
    let mut live: Vec<Live> = Vec::new();
    for k in 0..calls {
        progress.store(k, Ordering::Relaxed);
        if live.is_empty() || rng.chance(200) {
            let c = instantiate::<M>(&mut rng, &guid, &callbacks);
            if !c.is_null() {
                live.push(Live {
                    c,
                    phase: 0,
                    time: 0.0,
                    states: Vec::new(),
                    blobs: Vec::new(),
                });
            }
            report.calls += 1;
            continue;
        }
        let i = rng.below(live.len() as u64) as usize;
        let started = Instant::now();
        let status = call::<M>(&mut rng, &mut live, i, (nr, ni, nb), &starts, &mut report);
        report.longest_call = report.longest_call.max(started.elapsed());
        report.calls += 1;
        if status == fmi2OK || status == fmi2Warning {
            report.ok += 1;
        } else {
            report.errors += 1;
        }
    }
    for l in live.drain(..) {
        release::<M>(l);
    }
    report
}

/// Frees an instance and the states it handed out.
fn release<M: Model>(mut l: Live) {
    for mut s in l.states.drain(..) {
        // SAFETY: our instance and one of its states.
        unsafe { ffi::free_fmu_state::<M>(l.c, &mut s) };
    }
    // SAFETY: our instance, freed once.
    unsafe { ffi::free_instance::<M>(l.c) };
}

/// A bit-flipped, truncated, extended or spliced copy of a serialized state.
fn mutate(rng: &mut Rng, blob: &[u8], other: Option<&Vec<u8>>) -> Vec<u8> {
    let mut b = blob.to_vec();
    match rng.below(5) {
        0 if !b.is_empty() => {
            let k = rng.below(8 * b.len() as u64) as usize;
            b[k / 8] ^= 1 << (k % 8);
        }
        1 => b.truncate(rng.below(b.len() as u64 + 1) as usize),
        2 => b.extend((0..rng.below(64)).map(|_| rng.next() as u8)),
        3 => {
            if let Some(o) = other {
                let cut = rng.below(b.len().min(o.len()) as u64) as usize;
                b.truncate(cut);
                b.extend_from_slice(&o[cut.min(o.len())..]);
            }
        }
        _ => {}
    }
    b
}

fn call<M: Model>(
    rng: &mut Rng,
    live: &mut Vec<Live>,
    i: usize,
    (nr, ni, nb): (usize, usize, usize),
    starts: &[f64],
    report: &mut Report,
) -> fmi2Status {
    let c = live[i].c;
    // Half of the calls follow the ordinary sequence (so that stepping is reached and
    // hammered), the rest are anything.
    if rng.chance(2) {
        // SAFETY: `c` is a live instance of ours.
        let (st, next) = unsafe {
            match live[i].phase {
                0 => (ffi::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0), 1),
                1 => (ffi::enter_initialization_mode::<M>(c), 2),
                2 => (ffi::exit_initialization_mode::<M>(c), 3),
                _ => {
                    let t = live[i].time;
                    let s = ffi::do_step::<M>(c, t, 1e-4, 1);
                    if s == fmi2OK {
                        live[i].time = t + 1e-4;
                        report.steps_ok += 1;
                    }
                    (s, 3)
                }
            }
        };
        live[i].phase = if st == fmi2OK { next } else { 0 };
        if st != fmi2OK && rng.chance(2) {
            // SAFETY: as above.
            unsafe { ffi::reset::<M>(c) };
            live[i].time = 0.0;
        }
        return st;
    }
    let vr = |rng: &mut Rng, n: usize| -> u32 {
        if rng.chance(15) {
            (n + rng.below(10) as usize) as u32
        } else {
            rng.below(n as u64) as u32
        }
    };
    // SAFETY (all calls below): `c` is a live instance of ours; every pointer passed is a
    // valid buffer of the length passed with it.
    unsafe {
        match rng.below(22) {
            0 => ffi::setup_experiment::<M>(
                c,
                0,
                0.0,
                *rng.pick(&[0.0, 0.0, 1.0, -1.0, f64::NAN]),
                c_int::from(rng.chance(3)),
                *rng.pick(&[10.0, 1e-3, f64::NAN, -5.0]),
            ),
            1 => ffi::enter_initialization_mode::<M>(c),
            2 => ffi::exit_initialization_mode::<M>(c),
            3 | 4 => {
                let k = vr(rng, nr);
                let x = real_value(rng, starts.get(k as usize).copied().unwrap_or(0.0));
                ffi::set_real::<M>(c, &k, 1, &x)
            }
            5 => {
                let k = vr(rng, ni);
                let x = *rng.pick(&[0, 1, -1, 7, i32::MAX, i32::MIN]);
                ffi::set_integer::<M>(c, &k, 1, &x)
            }
            6 => {
                let k = vr(rng, nb);
                let x = *rng.pick(&[0, 1, 2, -1]);
                ffi::set_boolean::<M>(c, &k, 1, &x)
            }
            7 => {
                let ks: Vec<u32> = (0..rng.below(8)).map(|_| vr(rng, nr)).collect();
                let mut out = vec![0.0; ks.len()];
                ffi::get_real::<M>(c, ks.as_ptr(), ks.len(), out.as_mut_ptr())
            }
            8 => {
                let (k, mut out) = (vr(rng, ni), 0);
                ffi::get_integer::<M>(c, &k, 1, &mut out)
            }
            9 => {
                let (k, mut out) = (vr(rng, nb), 0);
                ffi::get_boolean::<M>(c, &k, 1, &mut out)
            }
            10..=13 => {
                let h = *rng.pick(&[
                    1e-4,
                    1e-4,
                    1e-4,
                    2.7e-4,
                    1e-5,
                    3e-3,
                    0.0,
                    -1e-4,
                    f64::NAN,
                    1e300,
                ]);
                let t = if rng.chance(10) {
                    *rng.pick(&HOSTILE)
                } else {
                    live[i].time
                };
                let s = ffi::do_step::<M>(c, t, h, 1);
                if s == fmi2OK {
                    live[i].time = t + h;
                    report.steps_ok += 1;
                }
                s
            }
            14 => {
                let mut s: fmi2FMUstate = std::ptr::null_mut();
                let st = ffi::get_fmu_state::<M>(c, &mut s);
                if !s.is_null() {
                    live[i].states.push(s);
                }
                st
            }
            15 => {
                let Some(&s) = live[i].states.last() else {
                    return fmi2OK;
                };
                let st = ffi::set_fmu_state::<M>(c, s);
                if st == fmi2OK {
                    report.states_restored += 1;
                    let mut t = 0.0;
                    ffi::get_real_status::<M>(c, fmi2LastSuccessfulTime, &mut t);
                    live[i].time = t;
                }
                st
            }
            16 => {
                let Some(s) = live[i].states.pop() else {
                    return fmi2OK;
                };
                let mut s = s;
                ffi::free_fmu_state::<M>(c, &mut s)
            }
            17 => {
                let Some(&s) = live[i].states.last() else {
                    return fmi2OK;
                };
                let mut size = 0usize;
                let st = ffi::serialized_fmu_state_size::<M>(c, s, &mut size);
                if st != fmi2OK {
                    return st;
                }
                let mut b = vec![0 as c_char; size];
                let st = ffi::serialize_fmu_state::<M>(c, s, b.as_mut_ptr(), size);
                live[i].blobs.push(b.iter().map(|&x| x as u8).collect());
                st
            }
            18 => {
                let Some(blob) = live[i].blobs.last().cloned() else {
                    return fmi2OK;
                };
                let other = live.iter().flat_map(|l| l.blobs.first()).next().cloned();
                let b = if rng.chance(3) {
                    blob
                } else {
                    mutate(rng, &blob, other.as_ref())
                };
                let mut s: fmi2FMUstate = std::ptr::null_mut();
                let st = ffi::deserialize_fmu_state::<M>(
                    c,
                    b.as_ptr() as *const c_char,
                    b.len(),
                    &mut s,
                );
                if !s.is_null() {
                    live[i].states.push(s);
                }
                st
            }
            19 => {
                let st = ffi::reset::<M>(c);
                live[i].time = 0.0;
                live[i].phase = 0;
                st
            }
            20 => ffi::terminate::<M>(c),
            _ => {
                if rng.chance(5) {
                    let l = live.swap_remove(i);
                    release::<M>(l);
                    fmi2OK
                } else {
                    let mut t = 0.0;
                    ffi::get_real_status::<M>(c, fmi2LastSuccessfulTime, &mut t)
                }
            }
        }
    }
}

/// The models' fuzz test: [`run`] with `FUZZ_CALLS` calls (default `default_calls`) from
/// `FUZZ_SEED` (default 0x5eed), printing what it did; panics unless every call returned
/// and the sequences reached both stepping and refusals.
pub fn test_from_env<M: Model>(default_calls: u64) {
    let var = |name: &str| std::env::var(name).ok().and_then(|s| s.parse::<u64>().ok());
    let calls = var("FUZZ_CALLS").unwrap_or(default_calls);
    let seed = var("FUZZ_SEED").unwrap_or(0x5eed);
    let started = Instant::now();
    let r = run::<M>(seed, calls, Duration::from_secs(10));
    eprintln!(
        "fuzz {} seed {seed}: {} calls in {:.1} s ({} OK, {} refused; {} steps, {} states restored; longest call {:?})",
        M::INFO.model_identifier,
        r.calls,
        started.elapsed().as_secs_f64(),
        r.ok,
        r.errors,
        r.steps_ok,
        r.states_restored,
        r.longest_call
    );
    assert_eq!(r.calls, calls);
    assert!(
        r.steps_ok > 0 && r.errors > 0,
        "the sequences reach both stepping and refusals"
    );
}
