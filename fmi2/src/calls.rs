//! The call sequence of FMI 2.0 Co-Simulation (section 4.2.4) as a table keyed by an enum of
//! the 34 functions, so that a misspelt function does not compile. The engine's lifecycle
//! states map onto FMI 2.0's: `Stepping` is `StepComplete`; `StepFailed`, `StepCanceled`
//! and `StepInProgress` never occur (`fmi2DoStep` is synchronous and an error that cannot be
//! recovered moves to `Error`).

use fmi_core::calls::{ERR, INIT, INST, LIVE, STEP, TERM};

/// StepComplete.
const DONE: u8 = STEP;
const READABLE: u8 = INIT | DONE | TERM | ERR;
const WRITABLE: u8 = INST | INIT | DONE;

fmi_core::call_table! { "fmi2", ["Instantiated", "InitializationMode", "StepComplete", "Terminated", "Error"], {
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
} }
