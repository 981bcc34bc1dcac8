//! [`export_fmu3!`](crate::export_fmu3): the `extern "C"` fmi3* symbols of one FMU, every
//! function of fmi3Functions.h. Those the model description declares absent (event mode
//! in co-simulation, clocks, derivatives, configuration mode, scheduled execution; Model
//! Exchange for InputShaper) answer fmi3Error with a message saying so, so that an
//! importer that binds every function finds them all.

/// A function the FMU does not provide: fmi3Error and a message with `why`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_not_provided {
    ($name:ident ( $($arg:ident : $ty:ty),* ) $why:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            // SAFETY: see the module comment of `fmi3_exports`.
            unsafe { ffi::not_provided::<M>(instance, stringify!($name), $why) }
        }
    };
}

/// Get or Set of a type without variables in these FMUs: fine for none, Error otherwise.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_no_variables {
    ($name:ident, $function:ident, $kind:literal, $values:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            n: usize,
            _values: $values,
            _n_values: usize,
        ) -> fmi3Status {
            // SAFETY: see the module comment of `fmi3_exports`.
            unsafe {
                ffi::no_variables::<M>(instance, Function::$function, stringify!($name), $kind, n)
            }
        }
    };
}

/// Export the FMI 3.0 functions (co-simulation and Model Exchange) for the model type `$model` (a
/// [`Model`](crate::fmi::Model)). Invoke it once, in the FMU's FMI 3.0 cdylib crate.
#[macro_export]
macro_rules! export_fmu3 {
    ($model:ty) => {
        mod fmi3_exports {
            use super::*;
            use $crate::fmi3::ffi;
            use $crate::fmi3::sys::*;
            use $crate::fmi3::Function;
            type M = $model;

            // SAFETY (all functions below): the FMI 3.0 standard makes the importer
            // responsible for passing pointers that are valid as documented for each
            // function; the generic implementations in `ffi` check what can be checked
            // (NULL, instance tags, sizes) before using them.

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const std::ffi::c_char {
                ffi::version()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: fmi3Instance,
                logging_on: fmi3Boolean,
                n: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_debug_logging::<M>(instance, logging_on, n, categories) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instance_name: fmi3String,
                instantiation_token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::instantiate_model_exchange::<M>(
                        instance_name,
                        instantiation_token,
                        logging_on,
                        environment,
                        log_message,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instance_name: fmi3String,
                instantiation_token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                _early_return_allowed: fmi3Boolean,
                _required_intermediate_variables: *const fmi3ValueReference,
                _n_required_intermediate_variables: usize,
                environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _intermediate_update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::instantiate_co_simulation::<M>(
                        instance_name,
                        instantiation_token,
                        logging_on,
                        event_mode_used,
                        environment,
                        log_message,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _instance_name: fmi3String,
                _instantiation_token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock_preemption: fmi3LockPreemptionCallback,
                _unlock_preemption: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::instantiate_scheduled_execution::<M>(logging_on, environment, log_message)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
                // SAFETY: see the module comment.
                unsafe { ffi::free_instance::<M>(instance) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: fmi3Instance,
                _tolerance_defined: fmi3Boolean,
                _tolerance: fmi3Float64,
                start_time: fmi3Float64,
                stop_time_defined: fmi3Boolean,
                stop_time: fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::enter_initialization_mode::<M>(
                        instance,
                        start_time,
                        stop_time_defined,
                        stop_time,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::exit_initialization_mode::<M>(instance) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::terminate::<M>(instance) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::reset::<M>(instance) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *mut fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_float64::<M>(instance, vr, n, values, n_values) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *mut fmi3Int32,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_int32::<M>(instance, vr, n, values, n_values) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *mut fmi3Int64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_int64::<M>(instance, vr, n, values, n_values) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *mut fmi3Boolean,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_boolean::<M>(instance, vr, n, values, n_values) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *const fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_float64::<M>(instance, vr, n, values, n_values) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *const fmi3Int32,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_int32::<M>(instance, vr, n, values, n_values) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *const fmi3Int64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_int64::<M>(instance, vr, n, values, n_values) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *const fmi3Boolean,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_boolean::<M>(instance, vr, n, values, n_values) }
            }

            $crate::__fmi3_no_variables!(fmi3GetFloat32, GetValues, "Float32", *mut fmi3Float32);
            $crate::__fmi3_no_variables!(fmi3GetInt8, GetValues, "Int8", *mut fmi3Int8);
            $crate::__fmi3_no_variables!(fmi3GetUInt8, GetValues, "UInt8", *mut fmi3UInt8);
            $crate::__fmi3_no_variables!(fmi3GetInt16, GetValues, "Int16", *mut fmi3Int16);
            $crate::__fmi3_no_variables!(fmi3GetUInt16, GetValues, "UInt16", *mut fmi3UInt16);
            $crate::__fmi3_no_variables!(fmi3GetUInt32, GetValues, "UInt32", *mut fmi3UInt32);
            $crate::__fmi3_no_variables!(fmi3GetUInt64, GetValues, "UInt64", *mut fmi3UInt64);
            $crate::__fmi3_no_variables!(fmi3GetString, GetValues, "String", *mut fmi3String);
            $crate::__fmi3_no_variables!(fmi3SetFloat32, SetValues, "Float32", *const fmi3Float32);
            $crate::__fmi3_no_variables!(fmi3SetInt8, SetValues, "Int8", *const fmi3Int8);
            $crate::__fmi3_no_variables!(fmi3SetUInt8, SetValues, "UInt8", *const fmi3UInt8);
            $crate::__fmi3_no_variables!(fmi3SetInt16, SetValues, "Int16", *const fmi3Int16);
            $crate::__fmi3_no_variables!(fmi3SetUInt16, SetValues, "UInt16", *const fmi3UInt16);
            $crate::__fmi3_no_variables!(fmi3SetUInt32, SetValues, "UInt32", *const fmi3UInt32);
            $crate::__fmi3_no_variables!(fmi3SetUInt64, SetValues, "UInt64", *const fmi3UInt64);
            $crate::__fmi3_no_variables!(fmi3SetString, SetValues, "String", *const fmi3String);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                n: usize,
                _value_sizes: *mut usize,
                _values: *mut fmi3Binary,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::no_variables::<M>(instance, Function::GetValues, "fmi3GetBinary", "Binary", n) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                n: usize,
                _value_sizes: *const usize,
                _values: *const fmi3Binary,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::no_variables::<M>(instance, Function::SetValues, "fmi3SetBinary", "Binary", n) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                n: usize,
                _values: *mut fmi3Clock,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::no_variables::<M>(instance, Function::GetValues, "fmi3GetClock", "Clock", n) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                n: usize,
                _values: *const fmi3Clock,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::no_variables::<M>(instance, Function::SetValues, "fmi3SetClock", "Clock", n) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                instance: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_fmu_state::<M>(instance, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(
                instance: fmi3Instance,
                state: fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_fmu_state::<M>(instance, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                instance: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::free_fmu_state::<M>(instance, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: fmi3Instance,
                state: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::serialized_fmu_state_size::<M>(instance, state, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: fmi3Instance,
                state: fmi3FMUState,
                bytes: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::serialize_fmu_state::<M>(instance, state, bytes, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: fmi3Instance,
                bytes: *const fmi3Byte,
                size: usize,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::deserialize_fmu_state::<M>(instance, bytes, size, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: fmi3Instance,
                t: fmi3Float64,
                h: fmi3Float64,
                _no_set_fmu_state_prior: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::do_step::<M>(
                        instance,
                        t,
                        h,
                        event_handling_needed,
                        terminate_simulation,
                        early_return,
                        last_successful_time,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::enter_event_mode::<M>(instance) }
            }
            $crate::__fmi3_not_provided!(fmi3EnterStepMode() "no event mode, so step mode follows fmi3ExitInitializationMode directly (hasEventMode=\"false\")");
            $crate::__fmi3_not_provided!(fmi3EnterConfigurationMode() "no structural parameters");
            $crate::__fmi3_not_provided!(fmi3ExitConfigurationMode() "no structural parameters");
            $crate::__fmi3_not_provided!(fmi3EvaluateDiscreteStates() "no event mode (hasEventMode=\"false\")");
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                instance: fmi3Instance,
                need_update: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                nominals_changed: *mut fmi3Boolean,
                values_changed: *mut fmi3Boolean,
                next_event_time_defined: *mut fmi3Boolean,
                next_event_time: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::update_discrete_states::<M>(
                        instance,
                        need_update,
                        terminate_simulation,
                        nominals_changed,
                        values_changed,
                        next_event_time_defined,
                        next_event_time,
                    )
                }
            }
            $crate::__fmi3_not_provided!(fmi3GetNumberOfVariableDependencies(
                _vr: fmi3ValueReference,
                _n: *mut usize
            ) "not provided (providesPerElementDependencies=\"false\"): the model description lists the dependencies");
            $crate::__fmi3_not_provided!(fmi3GetVariableDependencies(
                _dependent: fmi3ValueReference,
                _element_indices_of_dependent: *mut usize,
                _independents: *mut fmi3ValueReference,
                _element_indices_of_independents: *mut usize,
                _dependency_kinds: *mut fmi3DependencyKind,
                _n: usize
            ) "not provided (providesPerElementDependencies=\"false\"): the model description lists the dependencies");
            $crate::__fmi3_not_provided!(fmi3GetDirectionalDerivative(
                _unknowns: *const fmi3ValueReference,
                _n_unknowns: usize,
                _knowns: *const fmi3ValueReference,
                _n_knowns: usize,
                _seed: *const fmi3Float64,
                _n_seed: usize,
                _sensitivity: *mut fmi3Float64,
                _n_sensitivity: usize
            ) "not provided (providesDirectionalDerivatives=\"false\")");
            $crate::__fmi3_not_provided!(fmi3GetAdjointDerivative(
                _unknowns: *const fmi3ValueReference,
                _n_unknowns: usize,
                _knowns: *const fmi3ValueReference,
                _n_knowns: usize,
                _seed: *const fmi3Float64,
                _n_seed: usize,
                _sensitivity: *mut fmi3Float64,
                _n_sensitivity: usize
            ) "not provided (providesAdjointDerivatives=\"false\")");
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                orders: *const fmi3Int32,
                values: *mut fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::get_output_derivatives::<M>(instance, vr, n, orders, values, n_values) }
            }
            $crate::__fmi3_not_provided!(fmi3GetIntervalDecimal(
                _vr: *const fmi3ValueReference,
                _n: usize,
                _intervals: *mut fmi3Float64,
                _qualifiers: *mut fmi3IntervalQualifier
            ) "no clocks");
            $crate::__fmi3_not_provided!(fmi3GetIntervalFraction(
                _vr: *const fmi3ValueReference,
                _n: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
                _qualifiers: *mut fmi3IntervalQualifier
            ) "no clocks");
            $crate::__fmi3_not_provided!(fmi3GetShiftDecimal(
                _vr: *const fmi3ValueReference,
                _n: usize,
                _shifts: *mut fmi3Float64
            ) "no clocks");
            $crate::__fmi3_not_provided!(fmi3GetShiftFraction(
                _vr: *const fmi3ValueReference,
                _n: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64
            ) "no clocks");
            $crate::__fmi3_not_provided!(fmi3SetIntervalDecimal(
                _vr: *const fmi3ValueReference,
                _n: usize,
                _intervals: *const fmi3Float64
            ) "no clocks");
            $crate::__fmi3_not_provided!(fmi3SetIntervalFraction(
                _vr: *const fmi3ValueReference,
                _n: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64
            ) "no clocks");
            $crate::__fmi3_not_provided!(fmi3SetShiftDecimal(
                _vr: *const fmi3ValueReference,
                _n: usize,
                _shifts: *const fmi3Float64
            ) "no clocks");
            $crate::__fmi3_not_provided!(fmi3SetShiftFraction(
                _vr: *const fmi3ValueReference,
                _n: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64
            ) "no clocks");
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::enter_continuous_time_mode::<M>(instance) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                instance: fmi3Instance,
                _no_set_fmu_state_prior: fmi3Boolean,
                enter_event_mode: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::completed_integrator_step::<M>(instance, enter_event_mode, terminate_simulation)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_time::<M>(instance, time) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                instance: fmi3Instance,
                states: *const fmi3Float64,
                n: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe { ffi::set_continuous_states::<M>(instance, states, n) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                instance: fmi3Instance,
                derivatives: *mut fmi3Float64,
                n: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::read_continuous::<M>(
                        instance,
                        "fmi3GetContinuousStateDerivatives",
                        "derivatives[]",
                        derivatives,
                        n,
                        $crate::fmi::Instance::<M>::derivatives,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                instance: fmi3Instance,
                indicators: *mut fmi3Float64,
                n: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::read_continuous::<M>(
                        instance,
                        "fmi3GetEventIndicators",
                        "eventIndicators[]",
                        indicators,
                        n,
                        $crate::fmi::Instance::<M>::event_indicators,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                instance: fmi3Instance,
                states: *mut fmi3Float64,
                n: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::read_continuous::<M>(
                        instance,
                        "fmi3GetContinuousStates",
                        "continuousStates[]",
                        states,
                        n,
                        $crate::fmi::Instance::<M>::continuous_states,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                instance: fmi3Instance,
                nominals: *mut fmi3Float64,
                n: usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::read_continuous::<M>(
                        instance,
                        "fmi3GetNominalsOfContinuousStates",
                        "nominals[]",
                        nominals,
                        n,
                        $crate::fmi::Instance::<M>::nominals,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                instance: fmi3Instance,
                n: *mut usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::get_number_of::<M>(
                        instance,
                        "fmi3GetNumberOfEventIndicators",
                        n,
                        $crate::fmi::Instance::<M>::number_of_event_indicators,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                instance: fmi3Instance,
                n: *mut usize,
            ) -> fmi3Status {
                // SAFETY: see the module comment.
                unsafe {
                    ffi::get_number_of::<M>(
                        instance,
                        "fmi3GetNumberOfContinuousStates",
                        n,
                        $crate::fmi::Instance::<M>::number_of_continuous_states,
                    )
                }
            }

            $crate::__fmi3_not_provided!(fmi3ActivateModelPartition(
                _clock: fmi3ValueReference,
                _activation_time: fmi3Float64
            ) "a co-simulation FMU has no scheduled-execution functions");
        }
    };
}
