//! The call sequence of FMI 2.0 Co-Simulation (section 4.2.4) as a table keyed by an enum of
//! the 34 functions, so that a misspelt function does not compile. The engine's lifecycle
//! states map onto FMI 2.0's: `Stepping` is `StepComplete`; `StepFailed`, `StepCanceled`
//! and `StepInProgress` never occur (`fmi2DoStep` is synchronous and an error that cannot be
//! recovered moves to `Error`).

use fmi_core::boundary::Calls;
use fmi_core::instance::State;

const INST: u8 = 1 << 0;
const INIT: u8 = 1 << 1;
const DONE: u8 = 1 << 2;
const TERM: u8 = 1 << 3;
const ERR: u8 = 1 << 4;
const LIVE: u8 = INST | INIT | DONE | TERM | ERR;
const READABLE: u8 = INIT | DONE | TERM | ERR;
const WRITABLE: u8 = INST | INIT | DONE;

fn bit(state: State) -> u8 {
    match state {
        State::Instantiated => INST,
        State::InitializationMode => INIT,
        State::Stepping => DONE,
        State::Terminated => TERM,
        State::Error => ERR,
    }
}

/// Declares the enum, its names and the states each function is allowed in, once.
macro_rules! calls {
    ($($call:ident => $mask:expr),* $(,)?) => {
        /// The 34 functions of the FMI 2.0 common and Co-Simulation API.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Call {
            $($call),*
        }

        /// Every function and the states it may be called in (for tests and documentation).
        pub static CALL_TABLE: &[(Call, &str)] = &[$((Call::$call, concat!("fmi2", stringify!($call)))),*];

        impl Call {
            /// The function's name, `fmi2…`.
            pub const fn name(self) -> &'static str {
                match self {
                    $(Call::$call => concat!("fmi2", stringify!($call))),*
                }
            }
            #[inline]
            fn mask(self) -> u8 {
                match self {
                    $(Call::$call => $mask),*
                }
            }
        }

        impl Calls for Call {
            fn name(self) -> &'static str {
                Call::name(self)
            }
            #[inline]
            fn allowed(self, state: State) -> bool {
                self.mask() & bit(state) != 0
            }
            fn state_name(state: State) -> &'static str {
                match state {
                    State::Instantiated => "Instantiated",
                    State::InitializationMode => "InitializationMode",
                    State::Stepping => "StepComplete",
                    State::Terminated => "Terminated",
                    State::Error => "Error",
                }
            }
        }
    };
}

calls! {
    GetTypesPlatform => u8::MAX,
    GetVersion => u8::MAX,
    SetDebugLogging => LIVE,
    Instantiate => u8::MAX,
    FreeInstance => LIVE,
    SetupExperiment => INST,
    EnterInitializationMode => INST,
    ExitInitializationMode => INIT,
    Terminate => DONE,
    Reset => LIVE,
    GetReal => READABLE,
    GetInteger => READABLE,
    GetBoolean => READABLE,
    GetString => READABLE,
    SetReal => WRITABLE,
    SetInteger => WRITABLE,
    SetBoolean => WRITABLE,
    SetString => WRITABLE,
    GetFMUstate => LIVE,
    SetFMUstate => LIVE,
    FreeFMUstate => LIVE,
    SerializedFMUstateSize => LIVE,
    SerializeFMUstate => LIVE,
    DeSerializeFMUstate => LIVE,
    GetDirectionalDerivative => READABLE,
    SetRealInputDerivatives => WRITABLE,
    GetRealOutputDerivatives => DONE | TERM | ERR,
    DoStep => DONE,
    CancelStep => 0,
    GetStatus => DONE | TERM,
    GetRealStatus => DONE | TERM,
    GetIntegerStatus => DONE | TERM,
    GetBooleanStatus => DONE | TERM,
    GetStringStatus => DONE | TERM,
}
