//! The FMI 2.0 C types (fmi2TypesPlatform.h and fmi2FunctionTypes.h of the standard), as
//! the exported functions see them.
//!
//! Declared here rather than taken from `fmi-sys`: with its `fmi2` feature `fmi-sys`
//! defines a `#[no_mangle]` function of its own (`callback_log`) that every cdylib linking
//! it exports. On ELF a linker version script hid it; on PE the exports come from the
//! `.def` file rustc writes, which lists it, and no linker flag takes it out again.
//! Without `fmi-sys`, the FMUs also build without bindgen and libclang.
//! `tests/c_types.rs` checks every declaration and every exported function signature
//! against `fmi-sys`'s bindings of the standard's headers.

#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// The instance handle the master holds.
pub type fmi2Component = *mut c_void;
/// The master's pointer, passed back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// A saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// A value reference.
pub type fmi2ValueReference = c_uint;
/// A Real value.
pub type fmi2Real = f64;
/// An Integer (and Enumeration) value.
pub type fmi2Integer = c_int;
/// A Boolean value: 1 (fmi2True) or 0 (fmi2False).
pub type fmi2Boolean = c_int;
/// A character of a string.
pub type fmi2Char = c_char;
/// A NUL-terminated string.
pub type fmi2String = *const fmi2Char;
/// A byte of a serialized FMU state.
pub type fmi2Byte = c_char;

/// The status of every fmi2 call.
pub type fmi2Status = c_uint;
/// The call succeeded.
pub const fmi2Status_fmi2OK: fmi2Status = 0;
/// The call succeeded, with a warning logged.
pub const fmi2Status_fmi2Warning: fmi2Status = 1;
/// The step could not be completed; the instance is usable.
pub const fmi2Status_fmi2Discard: fmi2Status = 2;
/// The call failed; the instance is in the error state.
pub const fmi2Status_fmi2Error: fmi2Status = 3;
/// The instance cannot be used any more.
pub const fmi2Status_fmi2Fatal: fmi2Status = 4;
/// An asynchronous step is still running (never returned by these FMUs).
pub const fmi2Status_fmi2Pending: fmi2Status = 5;

/// The interface type asked for at instantiation.
pub type fmi2Type = c_uint;
/// Model exchange.
pub const fmi2Type_fmi2ModelExchange: fmi2Type = 0;
/// Co-simulation.
pub const fmi2Type_fmi2CoSimulation: fmi2Type = 1;

/// What fmi2Get*Status asks for.
pub type fmi2StatusKind = c_uint;
/// The status of the last fmi2DoStep.
pub const fmi2StatusKind_fmi2DoStepStatus: fmi2StatusKind = 0;
/// The status of a pending step, as a string.
pub const fmi2StatusKind_fmi2PendingStatus: fmi2StatusKind = 1;
/// The time the last step reached.
pub const fmi2StatusKind_fmi2LastSuccessfulTime: fmi2StatusKind = 2;
/// Whether the slave wants the simulation to end.
pub const fmi2StatusKind_fmi2Terminated: fmi2StatusKind = 3;

/// The master's logger: printf-style message with the status and category.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
/// The master's `calloc`.
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
/// The master's `free`.
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
/// Called when an asynchronous step ends (unused: these FMUs step synchronously).
pub type fmi2StepFinished = Option<
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status),
>;

/// The callbacks the master passes to fmi2Instantiate.
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct fmi2CallbackFunctions {
    /// Required: where the FMU's messages go.
    pub logger: fmi2CallbackLogger,
    /// Memory allocation (these FMUs allocate with Rust's allocator instead).
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Memory release, paired with `allocateMemory`.
    pub freeMemory: fmi2CallbackFreeMemory,
    /// For asynchronous steps.
    pub stepFinished: fmi2StepFinished,
    /// Passed back as the first argument of `logger` and `stepFinished`.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// What fmi2NewDiscreteStates reports about the event iteration (Model Exchange).
#[repr(C)]
#[derive(Debug, Copy, Clone)]
pub struct fmi2EventInfo {
    /// Whether the event iteration must go on (another fmi2NewDiscreteStates).
    pub newDiscreteStatesNeeded: fmi2Boolean,
    /// Whether the FMU wants the simulation to end.
    pub terminateSimulation: fmi2Boolean,
    /// Whether the nominals of the continuous states changed.
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    /// Whether the continuous states changed (a re-initialization).
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    /// Whether `nextEventTime` holds the next time event.
    pub nextEventTimeDefined: fmi2Boolean,
    /// The next time event, where `nextEventTimeDefined`.
    pub nextEventTime: fmi2Real,
}
