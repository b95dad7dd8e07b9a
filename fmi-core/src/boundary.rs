//! Guards of a C boundary, for every FMI layer: panics caught (and kept off the importer's
//! stderr), instance handles checked by their tag, the call sequence checked against the
//! layer's table, slices from an importer's pointers with null and absurd counts refused.

use crate::error::CallError;
use crate::instance::{Instance, State, Version};
use crate::model::Model;
use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

thread_local! {
    /// Set while this thread runs inside one of our FMI functions.
    static INSIDE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f` under `catch_unwind` with the panic hook silenced for it: a caught panic is
/// reported through the importer's logger only, never on the importer's stderr. The hook
/// is installed once per process and hands every other panic to the hook it replaced.
pub fn guarded<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    static HOOK: std::sync::Once = std::sync::Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !INSIDE.with(|i| i.get()) {
                previous(info)
            }
        }));
    });
    let outer = INSIDE.with(|i| i.replace(true));
    let r = catch_unwind(AssertUnwindSafe(f));
    INSIDE.with(|i| i.set(outer));
    r
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// A layer's call-sequence table: each FMI function as a variant, the states it may be
/// called in, and the names the messages use.
pub trait Calls: Copy {
    /// The function's name in the standard (`fmi2DoStep`, `fmi3DoStep`).
    fn name(self) -> &'static str;
    /// Whether the function may be called in `state`.
    fn allowed(self, state: State) -> bool;
    /// The standard's name of `state`.
    fn state_name(state: State) -> &'static str;
    /// Refuses `self` in `state`.
    fn check(self, state: State) -> Result<(), CallError> {
        if self.allowed(state) {
            Ok(())
        } else {
            Err(CallError::IllegalState {
                function: self.name(),
                state: Self::state_name(state),
            })
        }
    }
}

/// Runs `f` on the instance behind `c` for the layer's function `call`: null and tag checks
/// (a handle of another model or FMI version is refused: there is no logger of ours to
/// name it), the call sequence, the panic guard, and the error logged. `true` when `f`
/// succeeded.
///
/// # Safety
/// `c` is null or points at 8 readable bytes (any FMI instance handle of any FMU does).
pub unsafe fn with_instance<M: Model, V: Version, C: Calls>(
    c: *mut c_void,
    call: C,
    f: impl FnOnce(&mut Instance<M, V>) -> Result<(), CallError>,
) -> bool {
    // SAFETY: contract of the caller; only the tag at the start is read until it proves to
    // be ours.
    if c.is_null() || !unsafe { Instance::<M, V>::is_ours(c) } {
        return false;
    }
    // SAFETY: our tag: the handle was returned by our instantiation and is not freed.
    let inst = unsafe { &mut *(c as *mut Instance<M, V>) };
    match guarded(|| call.check(inst.state).and_then(|()| f(&mut *inst))) {
        Ok(Ok(())) => true,
        Ok(Err(e)) => {
            inst.on_error(&e);
            inst.logger.error(&e.to_string());
            false
        }
        Err(p) => {
            inst.state = State::Error;
            inst.logger.error(&format!(
                "{}: internal error (panic): {}",
                call.name(),
                panic_text(&*p)
            ));
            false
        }
    }
}

/// A slice from an importer's pointer and count; null is allowed only for count 0.
///
/// # Safety
/// A non-null `p` points at `n` valid elements.
pub unsafe fn slice<'a, T>(
    p: *const T,
    n: usize,
    function: &'static str,
    argument: &'static str,
) -> Result<&'a [T], CallError> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(CallError::Null { function, argument })
    } else if n > MAX_COUNT {
        Err(too_many(function, n))
    } else {
        // SAFETY: the importer guarantees `n` valid elements behind a non-null pointer.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// The largest count (`nvr`, `nCategories`, a state's size) a call may pass: far beyond any
/// real call, far below what would exhaust memory or the address space.
pub const MAX_COUNT: usize = 1 << 24;

fn too_many(function: &'static str, n: usize) -> CallError {
    CallError::Invalid {
        function,
        message: format!("a count of {n} is beyond any use (at most {MAX_COUNT})"),
    }
}

/// A mutable slice from an importer's pointer and count, as [`slice()`].
///
/// # Safety
/// A non-null `p` points at `n` valid elements that nothing else aliases.
pub unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    function: &'static str,
    argument: &'static str,
) -> Result<&'a mut [T], CallError> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(CallError::Null { function, argument })
    } else if n > MAX_COUNT {
        Err(too_many(function, n))
    } else {
        // SAFETY: as in `slice`, and the importer does not alias the output buffer.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A C string from the importer, `None` for null.
///
/// # Safety
/// `p` is null or a NUL-terminated C string.
pub unsafe fn string(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: a non-null fmi2String is a NUL-terminated C string.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}
