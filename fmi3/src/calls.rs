//! The call sequence of FMI 3.0 Co-Simulation without Event Mode (`hasEventMode="false"`)
//! as a table keyed by an enum of every function of the standard's headers (75: common,
//! Model Exchange, Co-Simulation, Scheduled Execution), so that a misspelt function does not
//! compile. The engine's lifecycle states map onto FMI 3.0's: `Stepping` is Step Mode;
//! Configuration, Reconfiguration, Event and Intermediate Update Mode never occur (no
//! structural parameters, no events, no intermediate update). A function this FMU does not
//! provide is allowed in every state and answers `fmi3Error` with its reason.

use fmi_core::boundary::Calls;
use fmi_core::instance::State;

const INST: u8 = 1 << 0;
const INIT: u8 = 1 << 1;
const STEP: u8 = 1 << 2;
const TERM: u8 = 1 << 3;
const ERR: u8 = 1 << 4;
const LIVE: u8 = INST | INIT | STEP | TERM | ERR;
const READABLE: u8 = INIT | STEP | TERM | ERR;
const WRITABLE: u8 = INST | INIT | STEP;

fn bit(state: State) -> u8 {
    match state {
        State::Instantiated => INST,
        State::InitializationMode => INIT,
        State::Stepping => STEP,
        State::Terminated => TERM,
        State::Error => ERR,
    }
}

/// Declares the enum, its names and the states each function is allowed in, once.
macro_rules! calls {
    ($($call:ident => $mask:expr),* $(,)?) => {
        /// Every function of FMI 3.0.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Call {
            $($call),*
        }

        /// Every function and its name (for tests and documentation).
        pub static CALL_TABLE: &[(Call, &str)] = &[$((Call::$call, concat!("fmi3", stringify!($call)))),*];

        impl Call {
            /// The function's name, `fmi3…`.
            pub const fn name(self) -> &'static str {
                match self {
                    $(Call::$call => concat!("fmi3", stringify!($call))),*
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
                    State::InitializationMode => "Initialization Mode",
                    State::Stepping => "Step Mode",
                    State::Terminated => "Terminated",
                    State::Error => "Error",
                }
            }
        }
    };
}

calls! {
    GetVersion => u8::MAX,
    SetDebugLogging => LIVE,
    InstantiateModelExchange => u8::MAX,
    InstantiateCoSimulation => u8::MAX,
    InstantiateScheduledExecution => u8::MAX,
    FreeInstance => LIVE,
    EnterInitializationMode => INST,
    ExitInitializationMode => INIT,
    EnterEventMode => LIVE,
    Terminate => STEP,
    Reset => LIVE,
    GetFloat32 => READABLE,
    GetFloat64 => READABLE,
    GetInt8 => READABLE,
    GetUInt8 => READABLE,
    GetInt16 => READABLE,
    GetUInt16 => READABLE,
    GetInt32 => READABLE,
    GetUInt32 => READABLE,
    GetInt64 => READABLE,
    GetUInt64 => READABLE,
    GetBoolean => READABLE,
    GetString => READABLE,
    GetBinary => READABLE,
    GetClock => LIVE,
    SetFloat32 => WRITABLE,
    SetFloat64 => WRITABLE,
    SetInt8 => WRITABLE,
    SetUInt8 => WRITABLE,
    SetInt16 => WRITABLE,
    SetUInt16 => WRITABLE,
    SetInt32 => WRITABLE,
    SetUInt32 => WRITABLE,
    SetInt64 => WRITABLE,
    SetUInt64 => WRITABLE,
    SetBoolean => WRITABLE,
    SetString => WRITABLE,
    SetBinary => WRITABLE,
    SetClock => LIVE,
    GetNumberOfVariableDependencies => LIVE,
    GetVariableDependencies => LIVE,
    GetFMUState => LIVE,
    SetFMUState => LIVE,
    FreeFMUState => LIVE,
    SerializedFMUStateSize => LIVE,
    SerializeFMUState => LIVE,
    DeserializeFMUState => LIVE,
    GetDirectionalDerivative => LIVE,
    GetAdjointDerivative => LIVE,
    EnterConfigurationMode => LIVE,
    ExitConfigurationMode => LIVE,
    GetIntervalDecimal => LIVE,
    GetIntervalFraction => LIVE,
    GetShiftDecimal => LIVE,
    GetShiftFraction => LIVE,
    SetIntervalDecimal => LIVE,
    SetIntervalFraction => LIVE,
    SetShiftDecimal => LIVE,
    SetShiftFraction => LIVE,
    EvaluateDiscreteStates => LIVE,
    UpdateDiscreteStates => LIVE,
    EnterContinuousTimeMode => LIVE,
    CompletedIntegratorStep => LIVE,
    SetTime => LIVE,
    SetContinuousStates => LIVE,
    GetContinuousStateDerivatives => LIVE,
    GetEventIndicators => LIVE,
    GetContinuousStates => LIVE,
    GetNominalsOfContinuousStates => LIVE,
    GetNumberOfEventIndicators => LIVE,
    GetNumberOfContinuousStates => LIVE,
    EnterStepMode => LIVE,
    GetOutputDerivatives => LIVE,
    DoStep => STEP,
    ActivateModelPartition => LIVE,
}
