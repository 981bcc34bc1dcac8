//! The FMI 3.0 C types (fmi3PlatformTypes.h and fmi3FunctionTypes.h of the standard), as
//! the exported functions see them.
//!
//! Declared here, as the FMI 2.0 ones are in `crate::fmi2::sys`, so that the FMU libraries
//! need no bindgen (and no libclang or target sysroot when cross-building for win64 and
//! aarch64). `tests/c_types.rs` checks every declaration and every exported signature
//! against `fmi-sys`'s bindings of the standard's headers.

#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_uint, c_void};

/// The instance handle the master holds.
pub type fmi3Instance = *mut c_void;
/// The master's pointer, passed back to its callbacks.
pub type fmi3InstanceEnvironment = *mut c_void;
/// A saved FMU state.
pub type fmi3FMUState = *mut c_void;
/// A value reference.
pub type fmi3ValueReference = u32;
/// A Float32 value.
pub type fmi3Float32 = f32;
/// A Float64 value.
pub type fmi3Float64 = f64;
/// An Int8 value.
pub type fmi3Int8 = i8;
/// A UInt8 value.
pub type fmi3UInt8 = u8;
/// An Int16 value.
pub type fmi3Int16 = i16;
/// A UInt16 value.
pub type fmi3UInt16 = u16;
/// An Int32 value.
pub type fmi3Int32 = i32;
/// A UInt32 value.
pub type fmi3UInt32 = u32;
/// An Int64 value (also the values of Enumeration variables).
pub type fmi3Int64 = i64;
/// A UInt64 value.
pub type fmi3UInt64 = u64;
/// A Boolean value (C99 `bool`).
pub type fmi3Boolean = bool;
/// A character of a string.
pub type fmi3Char = c_char;
/// A NUL-terminated string.
pub type fmi3String = *const fmi3Char;
/// A byte of a serialized FMU state or a Binary value.
pub type fmi3Byte = u8;
/// A Binary value.
pub type fmi3Binary = *const fmi3Byte;
/// A Clock value.
pub type fmi3Clock = bool;

/// The status of every fmi3 call.
pub type fmi3Status = c_uint;
/// The call succeeded.
pub const fmi3Status_fmi3OK: fmi3Status = 0;
/// The call succeeded, with a warning logged.
pub const fmi3Status_fmi3Warning: fmi3Status = 1;
/// The step could not be completed; the instance is usable.
pub const fmi3Status_fmi3Discard: fmi3Status = 2;
/// The call failed; the instance is in the error state.
pub const fmi3Status_fmi3Error: fmi3Status = 3;
/// The instance cannot be used any more.
pub const fmi3Status_fmi3Fatal: fmi3Status = 4;

/// The kind of a dependency (fmi3GetVariableDependencies).
pub type fmi3DependencyKind = c_uint;
/// The qualifier of a clock interval.
pub type fmi3IntervalQualifier = c_uint;

/// The master's logger: a message with its status and category.
pub type fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        status: fmi3Status,
        category: fmi3String,
        message: fmi3String,
    ),
>;
/// Called at intermediate points of a step (unused: providesIntermediateUpdate="false").
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        intermediateUpdateTime: fmi3Float64,
        intermediateVariableSetRequested: fmi3Boolean,
        intermediateVariableGetAllowed: fmi3Boolean,
        intermediateStepFinished: fmi3Boolean,
        canReturnEarly: fmi3Boolean,
        earlyReturnRequested: *mut fmi3Boolean,
        earlyReturnTime: *mut fmi3Float64,
    ),
>;
/// Scheduled execution: a clock ticked (unused: these FMUs are co-simulation only).
pub type fmi3ClockUpdateCallback =
    Option<unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment)>;
/// Scheduled execution: enter a critical section (unused).
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
/// Scheduled execution: leave a critical section (unused).
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;
