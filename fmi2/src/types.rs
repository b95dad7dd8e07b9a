//! The C types of the FMI 2.0 standard (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`).
//!
//! Enumerations that cross the boundary are plain `c_int` so that an out-of-range value sent
//! by an importer is an error we can report, not undefined behaviour.
#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use std::ffi::{c_char, c_int, c_uint, c_void};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const c_char;
pub type fmi2Byte = c_char;

pub type fmi2Status = c_int;
pub const fmi2OK: fmi2Status = 0;
pub const fmi2Warning: fmi2Status = 1;
pub const fmi2Discard: fmi2Status = 2;
pub const fmi2Error: fmi2Status = 3;
pub const fmi2Fatal: fmi2Status = 4;
pub const fmi2Pending: fmi2Status = 5;

pub type fmi2Type = c_int;
pub const fmi2ModelExchange: fmi2Type = 0;
pub const fmi2CoSimulation: fmi2Type = 1;

pub type fmi2StatusKind = c_int;
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2CallbackLogger`: a C-variadic function; we always pass a message without format
/// arguments (with `%` escaped), so calling it with the fixed arguments only is sound.
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
pub type fmi2StepFinished = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status);

#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    pub logger: Option<fmi2CallbackLogger>,
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    pub stepFinished: Option<fmi2StepFinished>,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// A logger written in Rust, which cannot define a C-variadic function: it takes the fixed
/// arguments only, and is called correctly by an FMU that passes no format arguments (as
/// this project's FMUs do) on the C ABIs of x86-64 and AArch64 Linux.
pub type FixedArgsLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);

impl fmi2CallbackFunctions {
    /// Callbacks with `logger` (see [`FixedArgsLogger`]) and `env` as its environment.
    pub fn with_logger(logger: FixedArgsLogger, env: fmi2ComponentEnvironment) -> Self {
        fmi2CallbackFunctions {
            // SAFETY: see `FixedArgsLogger`.
            logger: Some(unsafe {
                std::mem::transmute::<FixedArgsLogger, fmi2CallbackLogger>(logger)
            }),
            componentEnvironment: env,
            ..Self::NONE
        }
    }

    /// No callbacks at all (no logger): for benchmarks and tests that drive an FMU directly.
    pub const NONE: fmi2CallbackFunctions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
}

/// The version string returned by `fmi2GetVersion`.
pub const FMI_VERSION: &std::ffi::CStr = c"2.0";
/// The platform string returned by `fmi2GetTypesPlatform`.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";

/// The function-pointer types of the 34 functions (`fmi2FunctionTypes.h`): the exporter's
/// signatures are checked against them in [`crate::export_fmu!`], and the importer in
/// `cosim` loads the functions as these types.
pub mod functions {
    use super::*;
    type C = fmi2Component;
    type Vr = *const fmi2ValueReference;
    pub type fmi2GetTypesPlatformTYPE = unsafe extern "C" fn() -> *const c_char;
    pub type fmi2GetVersionTYPE = unsafe extern "C" fn() -> *const c_char;
    pub type fmi2SetDebugLoggingTYPE =
        unsafe extern "C" fn(C, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
    pub type fmi2InstantiateTYPE = unsafe extern "C" fn(
        fmi2String,
        fmi2Type,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> C;
    pub type fmi2FreeInstanceTYPE = unsafe extern "C" fn(C);
    pub type fmi2SetupExperimentTYPE =
        unsafe extern "C" fn(C, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status;
    /// `fmi2EnterInitializationMode`, `fmi2ExitInitializationMode`, `fmi2Terminate`,
    /// `fmi2Reset`, `fmi2CancelStep`.
    pub type fmi2ComponentTYPE = unsafe extern "C" fn(C) -> fmi2Status;
    pub type fmi2GetRealTYPE = unsafe extern "C" fn(C, Vr, usize, *mut fmi2Real) -> fmi2Status;
    pub type fmi2GetIntegerTYPE =
        unsafe extern "C" fn(C, Vr, usize, *mut fmi2Integer) -> fmi2Status;
    pub type fmi2GetBooleanTYPE =
        unsafe extern "C" fn(C, Vr, usize, *mut fmi2Boolean) -> fmi2Status;
    pub type fmi2GetStringTYPE = unsafe extern "C" fn(C, Vr, usize, *mut fmi2String) -> fmi2Status;
    pub type fmi2SetRealTYPE = unsafe extern "C" fn(C, Vr, usize, *const fmi2Real) -> fmi2Status;
    pub type fmi2SetIntegerTYPE =
        unsafe extern "C" fn(C, Vr, usize, *const fmi2Integer) -> fmi2Status;
    pub type fmi2SetBooleanTYPE =
        unsafe extern "C" fn(C, Vr, usize, *const fmi2Boolean) -> fmi2Status;
    pub type fmi2SetStringTYPE =
        unsafe extern "C" fn(C, Vr, usize, *const fmi2String) -> fmi2Status;
    /// `fmi2GetFMUstate`, `fmi2FreeFMUstate`.
    pub type fmi2GetFMUstateTYPE = unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status;
    pub type fmi2SetFMUstateTYPE = unsafe extern "C" fn(C, fmi2FMUstate) -> fmi2Status;
    pub type fmi2SerializedFMUstateSizeTYPE =
        unsafe extern "C" fn(C, fmi2FMUstate, *mut usize) -> fmi2Status;
    pub type fmi2SerializeFMUstateTYPE =
        unsafe extern "C" fn(C, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
    pub type fmi2DeSerializeFMUstateTYPE =
        unsafe extern "C" fn(C, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;
    pub type fmi2GetDirectionalDerivativeTYPE =
        unsafe extern "C" fn(C, Vr, usize, Vr, usize, *const fmi2Real, *mut fmi2Real) -> fmi2Status;
    pub type fmi2SetRealInputDerivativesTYPE =
        unsafe extern "C" fn(C, Vr, usize, *const fmi2Integer, *const fmi2Real) -> fmi2Status;
    pub type fmi2GetRealOutputDerivativesTYPE =
        unsafe extern "C" fn(C, Vr, usize, *const fmi2Integer, *mut fmi2Real) -> fmi2Status;
    pub type fmi2DoStepTYPE = unsafe extern "C" fn(C, f64, f64, fmi2Boolean) -> fmi2Status;
    pub type fmi2GetStatusTYPE =
        unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Status) -> fmi2Status;
    pub type fmi2GetRealStatusTYPE =
        unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Real) -> fmi2Status;
    pub type fmi2GetIntegerStatusTYPE =
        unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status;
    pub type fmi2GetBooleanStatusTYPE =
        unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status;
    pub type fmi2GetStringStatusTYPE =
        unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2String) -> fmi2Status;
}
