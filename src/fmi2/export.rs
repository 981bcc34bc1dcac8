//! [`export_fmu!`](crate::export_fmu): the `extern "C"` fmi2* symbols of one FMU.

/// Export the FMI 2.0 functions (co-simulation and Model Exchange) for the model type `$model` (a
/// [`Model`](crate::fmi2::Model)). Invoke it once, in the FMU's cdylib crate.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        mod fmi2_exports {
            use super::*;
            use $crate::fmi2::ffi;
            use $crate::fmi2::sys::*;
            use $crate::fmi2::Function;
            type M = $model;

            // SAFETY (all functions below): the FMI 2.0 standard makes the master
            // responsible for passing pointers that are valid as documented for each
            // function; the generic implementations in `ffi` check what can be checked
            // (NULL, instance tags, sizes) before using them.

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
                ffi::types_platform()
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> fmi2String {
                ffi::version()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: fmi2String,
                fmu_type: fmi2Type,
                fmu_guid: fmi2String,
                _resource_location: fmi2String,
                functions: *const fmi2CallbackFunctions,
                _visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::instantiate::<M>(instance_name, fmu_type, fmu_guid, functions, logging_on)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                // SAFETY: see the module comment.
                unsafe { ffi::free_instance::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                logging_on: fmi2Boolean,
                n: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_debug_logging::<M>(c, logging_on, n, categories) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                _tolerance_defined: fmi2Boolean,
                _tolerance: fmi2Real,
                start_time: fmi2Real,
                stop_time_defined: fmi2Boolean,
                stop_time: fmi2Real,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::setup_experiment::<M>(c, start_time, stop_time_defined, stop_time) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::enter_initialization_mode::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::exit_initialization_mode::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::terminate::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::reset::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_real::<M>(c, vr, n, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_integer::<M>(c, vr, n, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_boolean::<M>(c, vr, n, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                n: usize,
                _value: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::no_strings::<M>(c, Function::GetValues, "fmi2GetString", n) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_real::<M>(c, vr, n, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_integer::<M>(c, vr, n, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_boolean::<M>(c, vr, n, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                n: usize,
                _value: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::no_strings::<M>(c, Function::SetValues, "fmi2SetString", n) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_fmu_state::<M>(c, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_fmu_state::<M>(c, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::free_fmu_state::<M>(c, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::serialized_fmu_state_size::<M>(c, state, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::serialize_fmu_state::<M>(c, state, bytes, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::deserialize_fmu_state::<M>(c, bytes, size, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknown: *const fmi2ValueReference,
                _n_unknown: usize,
                _known: *const fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::not_provided::<M>(
                        c,
                        Function::GetDirectionalDerivative,
                        "fmi2GetDirectionalDerivative",
                        "not provided (providesDirectionalDerivative=\"false\")",
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                value: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_real_input_derivatives::<M>(c, vr, n, order, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_real_output_derivatives::<M>(c, vr, n, order, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                _no_set_fmu_state_prior: fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::do_step::<M>(c, t, h) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::not_provided::<M>(
                        c,
                        Function::CancelStep,
                        "fmi2CancelStep",
                        "no step is in progress: this FMU never returns fmi2Pending",
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Status,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::get_status::<M, fmi2Status>(c, "fmi2GetStatus", kind, value, |_, _| None)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::get_status::<M, fmi2Real>(c, "fmi2GetRealStatus", kind, value, |i, k| {
                        (k == fmi2StatusKind_fmi2LastSuccessfulTime)
                            .then(|| i.last_successful_time())
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::get_status::<M, fmi2Integer>(
                        c,
                        "fmi2GetIntegerStatus",
                        kind,
                        value,
                        |_, _| None,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::get_status::<M, fmi2Boolean>(
                        c,
                        "fmi2GetBooleanStatus",
                        kind,
                        value,
                        |_, k| (k == fmi2StatusKind_fmi2Terminated).then_some(0),
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::get_status::<M, fmi2String>(
                        c,
                        "fmi2GetStringStatus",
                        kind,
                        value,
                        |_, _| None,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::enter_event_mode::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                info: *mut fmi2EventInfo,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::new_discrete_states::<M>(c, info) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::enter_continuous_time_mode::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _no_set_fmu_state_prior: fmi2Boolean,
                enter_event_mode: *mut fmi2Boolean,
                terminate_simulation: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::completed_integrator_step::<M>(c, enter_event_mode, terminate_simulation)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_time::<M>(c, time) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                x: *const fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_continuous_states::<M>(c, x, nx) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_continuous_states::<M>(c, x, nx) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                dx: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_derivatives::<M>(c, dx, nx) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                z: *mut fmi2Real,
                ni: usize,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_event_indicators::<M>(c, z, ni) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                nominal: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_nominals_of_continuous_states::<M>(c, nominal, nx) }
            }
        }
    };
}
