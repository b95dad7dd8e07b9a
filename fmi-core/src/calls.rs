//! What the layers' call-sequence tables share: the lifecycle states as bits, and the macro
//! that declares a layer's enum of functions with the states each may be called in, once.

use crate::instance::State;

pub const INST: u8 = 1 << 0;
pub const INIT: u8 = 1 << 1;
pub const STEP: u8 = 1 << 2;
pub const TERM: u8 = 1 << 3;
pub const ERR: u8 = 1 << 4;
/// Every state.
pub const LIVE: u8 = INST | INIT | STEP | TERM | ERR;

/// The bit of `state` in a mask.
#[inline]
pub fn bit(state: State) -> u8 {
    match state {
        State::Instantiated => INST,
        State::InitializationMode => INIT,
        State::Stepping => STEP,
        State::Terminated => TERM,
        State::Error => ERR,
    }
}

/// Declares a layer's call table: `pub enum Call` of its functions (named `prefix` + the
/// variant), `CALL_TABLE` listing them, and `Calls` for the enum with the states each may be
/// called in (masks of [`crate::calls`] bits) and the standard's names of the states.
///
/// ```text
/// fmi_core::call_table! { "fmi2", ["Instantiated", "InitializationMode", "StepComplete",
///     "Terminated", "Error"], { DoStep => STEP, Reset => LIVE } }
/// ```
#[macro_export]
macro_rules! call_table {
    ($prefix:literal, [$inst:literal, $init:literal, $step:literal, $term:literal, $err:literal],
     { $($call:ident => $mask:expr),* $(,)? }) => {
        /// Every function of the layer's standard.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Call {
            $($call),*
        }

        /// Every function and its name (for tests and documentation).
        pub static CALL_TABLE: &[(Call, &str)] = &[$((Call::$call, concat!($prefix, stringify!($call)))),*];

        impl Call {
            /// The function's name in the standard.
            pub const fn name(self) -> &'static str {
                match self {
                    $(Call::$call => concat!($prefix, stringify!($call))),*
                }
            }
            #[inline]
            fn mask(self) -> u8 {
                match self {
                    $(Call::$call => $mask),*
                }
            }
        }

        impl $crate::boundary::Calls for Call {
            fn name(self) -> &'static str {
                Call::name(self)
            }
            #[inline]
            fn allowed(self, state: $crate::instance::State) -> bool {
                self.mask() & $crate::calls::bit(state) != 0
            }
            fn state_name(state: $crate::instance::State) -> &'static str {
                use $crate::instance::State;
                match state {
                    State::Instantiated => $inst,
                    State::InitializationMode => $init,
                    State::Stepping => $step,
                    State::Terminated => $term,
                    State::Error => $err,
                }
            }
        }
    };
}
