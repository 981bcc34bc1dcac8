//! The FMI 2.0 C types of `antisway::fmi2::sys` (declared by hand so that the FMU
//! libraries do not link `fmi-sys`) against `fmi-sys`'s bindgen output of the standard's
//! headers: every exported function must have the header's signature, and every type,
//! constant and struct layout must agree. The signatures and types are checked at compile
//! time (a mismatch does not build); the constants and layout when the tests run.

use antisway::fmi2::sys as ours;
use fmi_sys::fmi2 as header;
use std::mem::{align_of, offset_of, size_of};

// One FMU's exports, compiled into this test binary (which loads no FMU).
antisway::export_fmu!(antisway::fmus::input_shaper::InputShaper);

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
    // With it, the 34 functions of the co-simulation interface
    // (tests/python/test_artifacts.py checks that the libraries export exactly these).
    assert_eq!(checked.len() + 1, 34);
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
