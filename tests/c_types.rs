//! The FMI 2.0 and 3.0 C types of `antisway::fmi2::sys` and `antisway::fmi3::sys`
//! (declared by hand so that the FMU libraries do not link `fmi-sys`) against `fmi-sys`'s
//! bindgen output of the standard's headers: every exported function must have the
//! header's signature, and every type, constant and struct layout must agree. The signatures and types are checked at compile
//! time (a mismatch does not build); the constants and layout when the tests run.

use antisway::fmi2::sys as ours;
use antisway::fmi3::sys as ours3;
use fmi_sys::fmi2 as header;
use fmi_sys::fmi3 as header3;
use std::mem::{align_of, offset_of, size_of};

// One FMU's exports of each version, compiled into this test binary (which loads no FMU).
antisway::export_fmu!(antisway::fmus::input_shaper::InputShaper);
antisway::export_fmu3!(antisway::fmus::input_shaper::InputShaper);

/// Coerce each exported function to the header's function-pointer type: a different
/// argument or return type is a compile error.
macro_rules! same_signatures {
    ($($name:ident => $header_type:ident),* $(,)?) => {
        [$((stringify!($name), {
            let f: header::$header_type = Some(fmi2_exports::$name);
            f.is_some()
        })),*]
    };
}

/// The same for FMI 3.0.
macro_rules! same_signatures3 {
    ($($name:ident => $header_type:ident),* $(,)?) => {
        [$((stringify!($name), {
            let f: header3::$header_type = Some(fmi3_exports::$name);
            f.is_some()
        })),*]
    };
}

#[test]
fn every_exported_function_has_the_signature_of_the_standard_header() {
    let checked = same_signatures!(
        fmi2GetTypesPlatform => fmi2GetTypesPlatformTYPE,
        fmi2GetVersion => fmi2GetVersionTYPE,
        fmi2SetDebugLogging => fmi2SetDebugLoggingTYPE,
        fmi2FreeInstance => fmi2FreeInstanceTYPE,
        fmi2SetupExperiment => fmi2SetupExperimentTYPE,
        fmi2EnterInitializationMode => fmi2EnterInitializationModeTYPE,
        fmi2ExitInitializationMode => fmi2ExitInitializationModeTYPE,
        fmi2Terminate => fmi2TerminateTYPE,
        fmi2Reset => fmi2ResetTYPE,
        fmi2GetReal => fmi2GetRealTYPE,
        fmi2GetInteger => fmi2GetIntegerTYPE,
        fmi2GetBoolean => fmi2GetBooleanTYPE,
        fmi2GetString => fmi2GetStringTYPE,
        fmi2SetReal => fmi2SetRealTYPE,
        fmi2SetInteger => fmi2SetIntegerTYPE,
        fmi2SetBoolean => fmi2SetBooleanTYPE,
        fmi2SetString => fmi2SetStringTYPE,
        fmi2GetFMUstate => fmi2GetFMUstateTYPE,
        fmi2SetFMUstate => fmi2SetFMUstateTYPE,
        fmi2FreeFMUstate => fmi2FreeFMUstateTYPE,
        fmi2SerializedFMUstateSize => fmi2SerializedFMUstateSizeTYPE,
        fmi2SerializeFMUstate => fmi2SerializeFMUstateTYPE,
        fmi2DeSerializeFMUstate => fmi2DeSerializeFMUstateTYPE,
        fmi2GetDirectionalDerivative => fmi2GetDirectionalDerivativeTYPE,
        fmi2SetRealInputDerivatives => fmi2SetRealInputDerivativesTYPE,
        fmi2GetRealOutputDerivatives => fmi2GetRealOutputDerivativesTYPE,
        fmi2DoStep => fmi2DoStepTYPE,
        fmi2CancelStep => fmi2CancelStepTYPE,
        fmi2GetStatus => fmi2GetStatusTYPE,
        fmi2GetRealStatus => fmi2GetRealStatusTYPE,
        fmi2GetIntegerStatus => fmi2GetIntegerStatusTYPE,
        fmi2GetBooleanStatus => fmi2GetBooleanStatusTYPE,
        fmi2GetStringStatus => fmi2GetStringStatusTYPE,
        fmi2EnterEventMode => fmi2EnterEventModeTYPE,
        fmi2EnterContinuousTimeMode => fmi2EnterContinuousTimeModeTYPE,
        fmi2CompletedIntegratorStep => fmi2CompletedIntegratorStepTYPE,
        fmi2SetTime => fmi2SetTimeTYPE,
        fmi2SetContinuousStates => fmi2SetContinuousStatesTYPE,
        fmi2GetDerivatives => fmi2GetDerivativesTYPE,
        fmi2GetEventIndicators => fmi2GetEventIndicatorsTYPE,
        fmi2GetContinuousStates => fmi2GetContinuousStatesTYPE,
        fmi2GetNominalsOfContinuousStates => fmi2GetNominalsOfContinuousStatesTYPE,
    );
    // fmi2Instantiate takes the callback struct, a nominal type of each crate: its other
    // arguments are the header's, and the struct's layout is checked below.
    let instantiate: unsafe extern "C" fn(
        header::fmi2String,
        header::fmi2Type,
        header::fmi2String,
        header::fmi2String,
        *const ours::fmi2CallbackFunctions,
        header::fmi2Boolean,
        header::fmi2Boolean,
    ) -> header::fmi2Component = fmi2_exports::fmi2Instantiate;
    assert!(instantiate as usize != 0);
    // fmi2NewDiscreteStates takes the event-info struct, another nominal type (its layout
    // is checked below).
    let new_discrete_states: unsafe extern "C" fn(
        header::fmi2Component,
        *mut ours::fmi2EventInfo,
    ) -> header::fmi2Status = fmi2_exports::fmi2NewDiscreteStates;
    assert!(new_discrete_states as usize != 0);
    // With them, the 44 functions of fmi2Functions.h, co-simulation and Model Exchange
    // (tests/python/test_artifacts.py checks that the libraries export exactly these).
    assert_eq!(checked.len() + 2, 44);
    assert!(checked.iter().all(|(_, ok)| *ok));
}

#[test]
fn the_callback_struct_has_the_header_layout() {
    // Coercing the header's callback types into ours fails to compile if they differ.
    let logger: ours::fmi2CallbackLogger = None::<header::fmi2CallbackLogger>.flatten();
    let allocate: ours::fmi2CallbackAllocateMemory =
        None::<header::fmi2CallbackAllocateMemory>.flatten();
    let free: ours::fmi2CallbackFreeMemory = None::<header::fmi2CallbackFreeMemory>.flatten();
    let step_finished: ours::fmi2StepFinished = None::<header::fmi2StepFinished>.flatten();
    assert!(logger.is_none() && allocate.is_none() && free.is_none() && step_finished.is_none());
    type O = ours::fmi2CallbackFunctions;
    type H = header::fmi2CallbackFunctions;
    assert_eq!(
        (size_of::<O>(), align_of::<O>()),
        (size_of::<H>(), align_of::<H>())
    );
    assert_eq!(offset_of!(O, logger), offset_of!(H, logger));
    assert_eq!(offset_of!(O, allocateMemory), offset_of!(H, allocateMemory));
    assert_eq!(offset_of!(O, freeMemory), offset_of!(H, freeMemory));
    assert_eq!(offset_of!(O, stepFinished), offset_of!(H, stepFinished));
    assert_eq!(
        offset_of!(O, componentEnvironment),
        offset_of!(H, componentEnvironment)
    );
}

#[test]
fn the_event_info_struct_has_the_header_layout() {
    type O = ours::fmi2EventInfo;
    type H = header::fmi2EventInfo;
    assert_eq!(
        (size_of::<O>(), align_of::<O>()),
        (size_of::<H>(), align_of::<H>())
    );
    assert_eq!(
        offset_of!(O, newDiscreteStatesNeeded),
        offset_of!(H, newDiscreteStatesNeeded)
    );
    assert_eq!(
        offset_of!(O, terminateSimulation),
        offset_of!(H, terminateSimulation)
    );
    assert_eq!(
        offset_of!(O, nominalsOfContinuousStatesChanged),
        offset_of!(H, nominalsOfContinuousStatesChanged)
    );
    assert_eq!(
        offset_of!(O, valuesOfContinuousStatesChanged),
        offset_of!(H, valuesOfContinuousStatesChanged)
    );
    assert_eq!(
        offset_of!(O, nextEventTimeDefined),
        offset_of!(H, nextEventTimeDefined)
    );
    assert_eq!(offset_of!(O, nextEventTime), offset_of!(H, nextEventTime));
}

#[test]
fn the_status_type_and_kind_constants_are_the_headers() {
    let statuses: [(ours::fmi2Status, header::fmi2Status); 6] = [
        (ours::fmi2Status_fmi2OK, header::fmi2Status_fmi2OK),
        (ours::fmi2Status_fmi2Warning, header::fmi2Status_fmi2Warning),
        (ours::fmi2Status_fmi2Discard, header::fmi2Status_fmi2Discard),
        (ours::fmi2Status_fmi2Error, header::fmi2Status_fmi2Error),
        (ours::fmi2Status_fmi2Fatal, header::fmi2Status_fmi2Fatal),
        (ours::fmi2Status_fmi2Pending, header::fmi2Status_fmi2Pending),
    ];
    let types: [(ours::fmi2Type, header::fmi2Type); 2] = [
        (
            ours::fmi2Type_fmi2ModelExchange,
            header::fmi2Type_fmi2ModelExchange,
        ),
        (
            ours::fmi2Type_fmi2CoSimulation,
            header::fmi2Type_fmi2CoSimulation,
        ),
    ];
    let kinds: [(ours::fmi2StatusKind, header::fmi2StatusKind); 4] = [
        (
            ours::fmi2StatusKind_fmi2DoStepStatus,
            header::fmi2StatusKind_fmi2DoStepStatus,
        ),
        (
            ours::fmi2StatusKind_fmi2PendingStatus,
            header::fmi2StatusKind_fmi2PendingStatus,
        ),
        (
            ours::fmi2StatusKind_fmi2LastSuccessfulTime,
            header::fmi2StatusKind_fmi2LastSuccessfulTime,
        ),
        (
            ours::fmi2StatusKind_fmi2Terminated,
            header::fmi2StatusKind_fmi2Terminated,
        ),
    ];
    for (a, b) in statuses.into_iter().chain(types).chain(kinds) {
        assert_eq!(a, b);
    }
}

#[test]
fn every_fmi3_function_of_the_header_is_exported_with_its_signature() {
    let checked = same_signatures3!(
        fmi3ActivateModelPartition => fmi3ActivateModelPartitionTYPE,
        fmi3CompletedIntegratorStep => fmi3CompletedIntegratorStepTYPE,
        fmi3DeserializeFMUState => fmi3DeserializeFMUStateTYPE,
        fmi3DoStep => fmi3DoStepTYPE,
        fmi3EnterConfigurationMode => fmi3EnterConfigurationModeTYPE,
        fmi3EnterContinuousTimeMode => fmi3EnterContinuousTimeModeTYPE,
        fmi3EnterEventMode => fmi3EnterEventModeTYPE,
        fmi3EnterInitializationMode => fmi3EnterInitializationModeTYPE,
        fmi3EnterStepMode => fmi3EnterStepModeTYPE,
        fmi3EvaluateDiscreteStates => fmi3EvaluateDiscreteStatesTYPE,
        fmi3ExitConfigurationMode => fmi3ExitConfigurationModeTYPE,
        fmi3ExitInitializationMode => fmi3ExitInitializationModeTYPE,
        fmi3FreeFMUState => fmi3FreeFMUStateTYPE,
        fmi3FreeInstance => fmi3FreeInstanceTYPE,
        fmi3GetAdjointDerivative => fmi3GetAdjointDerivativeTYPE,
        fmi3GetBinary => fmi3GetBinaryTYPE,
        fmi3GetBoolean => fmi3GetBooleanTYPE,
        fmi3GetClock => fmi3GetClockTYPE,
        fmi3GetContinuousStateDerivatives => fmi3GetContinuousStateDerivativesTYPE,
        fmi3GetContinuousStates => fmi3GetContinuousStatesTYPE,
        fmi3GetDirectionalDerivative => fmi3GetDirectionalDerivativeTYPE,
        fmi3GetEventIndicators => fmi3GetEventIndicatorsTYPE,
        fmi3GetFMUState => fmi3GetFMUStateTYPE,
        fmi3GetFloat32 => fmi3GetFloat32TYPE,
        fmi3GetFloat64 => fmi3GetFloat64TYPE,
        fmi3GetInt16 => fmi3GetInt16TYPE,
        fmi3GetInt32 => fmi3GetInt32TYPE,
        fmi3GetInt64 => fmi3GetInt64TYPE,
        fmi3GetInt8 => fmi3GetInt8TYPE,
        fmi3GetIntervalDecimal => fmi3GetIntervalDecimalTYPE,
        fmi3GetIntervalFraction => fmi3GetIntervalFractionTYPE,
        fmi3GetNominalsOfContinuousStates => fmi3GetNominalsOfContinuousStatesTYPE,
        fmi3GetNumberOfContinuousStates => fmi3GetNumberOfContinuousStatesTYPE,
        fmi3GetNumberOfEventIndicators => fmi3GetNumberOfEventIndicatorsTYPE,
        fmi3GetNumberOfVariableDependencies => fmi3GetNumberOfVariableDependenciesTYPE,
        fmi3GetOutputDerivatives => fmi3GetOutputDerivativesTYPE,
        fmi3GetShiftDecimal => fmi3GetShiftDecimalTYPE,
        fmi3GetShiftFraction => fmi3GetShiftFractionTYPE,
        fmi3GetString => fmi3GetStringTYPE,
        fmi3GetUInt16 => fmi3GetUInt16TYPE,
        fmi3GetUInt32 => fmi3GetUInt32TYPE,
        fmi3GetUInt64 => fmi3GetUInt64TYPE,
        fmi3GetUInt8 => fmi3GetUInt8TYPE,
        fmi3GetVariableDependencies => fmi3GetVariableDependenciesTYPE,
        fmi3GetVersion => fmi3GetVersionTYPE,
        fmi3InstantiateCoSimulation => fmi3InstantiateCoSimulationTYPE,
        fmi3InstantiateModelExchange => fmi3InstantiateModelExchangeTYPE,
        fmi3InstantiateScheduledExecution => fmi3InstantiateScheduledExecutionTYPE,
        fmi3Reset => fmi3ResetTYPE,
        fmi3SerializeFMUState => fmi3SerializeFMUStateTYPE,
        fmi3SerializedFMUStateSize => fmi3SerializedFMUStateSizeTYPE,
        fmi3SetBinary => fmi3SetBinaryTYPE,
        fmi3SetBoolean => fmi3SetBooleanTYPE,
        fmi3SetClock => fmi3SetClockTYPE,
        fmi3SetContinuousStates => fmi3SetContinuousStatesTYPE,
        fmi3SetDebugLogging => fmi3SetDebugLoggingTYPE,
        fmi3SetFMUState => fmi3SetFMUStateTYPE,
        fmi3SetFloat32 => fmi3SetFloat32TYPE,
        fmi3SetFloat64 => fmi3SetFloat64TYPE,
        fmi3SetInt16 => fmi3SetInt16TYPE,
        fmi3SetInt32 => fmi3SetInt32TYPE,
        fmi3SetInt64 => fmi3SetInt64TYPE,
        fmi3SetInt8 => fmi3SetInt8TYPE,
        fmi3SetIntervalDecimal => fmi3SetIntervalDecimalTYPE,
        fmi3SetIntervalFraction => fmi3SetIntervalFractionTYPE,
        fmi3SetShiftDecimal => fmi3SetShiftDecimalTYPE,
        fmi3SetShiftFraction => fmi3SetShiftFractionTYPE,
        fmi3SetString => fmi3SetStringTYPE,
        fmi3SetTime => fmi3SetTimeTYPE,
        fmi3SetUInt16 => fmi3SetUInt16TYPE,
        fmi3SetUInt32 => fmi3SetUInt32TYPE,
        fmi3SetUInt64 => fmi3SetUInt64TYPE,
        fmi3SetUInt8 => fmi3SetUInt8TYPE,
        fmi3Terminate => fmi3TerminateTYPE,
        fmi3UpdateDiscreteStates => fmi3UpdateDiscreteStatesTYPE,
    );
    // All 75 functions of fmi3Functions.h (tests/python/test_fmi3.py checks that the
    // libraries export exactly these).
    assert_eq!(checked.len(), 75);
    assert!(checked.iter().all(|(_, ok)| *ok));
}

#[test]
fn the_fmi3_status_constants_are_the_headers_and_the_cores() {
    use antisway::fmi::Status;
    let pairs: [(ours3::fmi3Status, header3::fmi3Status, Option<Status>); 5] = [
        (
            ours3::fmi3Status_fmi3OK,
            header3::fmi3Status_fmi3OK,
            Some(Status::Ok),
        ),
        (
            ours3::fmi3Status_fmi3Warning,
            header3::fmi3Status_fmi3Warning,
            None,
        ),
        (
            ours3::fmi3Status_fmi3Discard,
            header3::fmi3Status_fmi3Discard,
            Some(Status::Discard),
        ),
        (
            ours3::fmi3Status_fmi3Error,
            header3::fmi3Status_fmi3Error,
            Some(Status::Error),
        ),
        (
            ours3::fmi3Status_fmi3Fatal,
            header3::fmi3Status_fmi3Fatal,
            Some(Status::Fatal),
        ),
    ];
    for (a, b, core) in pairs {
        assert_eq!(a, b);
        // The core's status converts to the same code (both APIs share the codes).
        if let Some(status) = core {
            assert_eq!(std::ffi::c_uint::from(status), a);
        }
    }
    let logger: ours3::fmi3LogMessageCallback = None::<header3::fmi3LogMessageCallback>.flatten();
    let update: ours3::fmi3IntermediateUpdateCallback =
        None::<header3::fmi3IntermediateUpdateCallback>.flatten();
    assert!(logger.is_none() && update.is_none());
}
