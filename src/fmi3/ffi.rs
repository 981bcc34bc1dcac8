//! The C side of the FMI 3.0 layer: the fmi3* co-simulation functions for a model `M`,
//! over the shared [`crate::fmi::c_api`] and [`Instance`];
//! [`export_fmu3!`](crate::export_fmu3) exports them for one model.
//!
//! As in [`crate::fmi2::ffi`], each function names itself, passes the states its
//! [`Function`] allows, and maps the [`Status`] to fmi3Status. What FMI 3.0 adds:
//! fmi3EnterInitializationMode carries the experiment; Enumerations are read as Int64;
//! the independent variable `time` can be read; fmi3DoStep answers through out-arguments
//! (never an event, an early return or a request to terminate).

use super::model_description::time_value_reference;
use super::state_machine::Function;
use super::sys::*;
use crate::fmi::c_api::{self, category_names, out, slice, slice_mut};
use crate::fmi::instance::{CallError, CallResult, Instance, InterfaceType, Status};
use crate::fmi::interface::{BaseType, FmiVersion};
use crate::fmi::logging::{self, Defaults, Logger, Sink};
use crate::fmi::model::Model;
use crate::fmi::values::{Value, Values};
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The master's fmi3LogMessageCallback (optional in FMI 3.0: none means no messages).
#[derive(Debug)]
struct Fmi3Logger {
    callback: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
}

impl Sink for Fmi3Logger {
    fn emit(&self, status: Status, category: &CStr, message: &CStr) {
        let Some(callback) = self.callback else {
            return;
        };
        // SAFETY: `callback` is the logger the master passed to fmi3InstantiateCoSimulation,
        // which the standard requires to stay valid for the instance's lifetime; the
        // strings are NUL-terminated CStrings that outlive the call. FMI 3.0 messages are
        // plain text, not format strings.
        unsafe {
            callback(
                self.environment,
                status.into(),
                category.as_ptr(),
                message.as_ptr(),
            )
        }
    }
}

/// Run a call that only returns a status.
///
/// # Safety
/// `c` must be null or an instance of this crate that has not been freed.
unsafe fn status<M: Model>(
    c: fmi3Instance,
    function: Function,
    name: &str,
    body: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> fmi3Status {
    c_api::status::<M>(c, function.allowed(), name, body).into()
}

/// fmi3GetVersion.
pub fn version() -> *const std::ffi::c_char {
    c"3.0".as_ptr()
}

/// fmi3InstantiateCoSimulation: NULL (with a message where a logger exists) on any wrong
/// argument, and when event mode is asked for (hasEventMode="false").
///
/// # Safety
/// Pointer arguments must be null or valid as the FMI 3.0 standard describes them.
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    const NAME: &str = "fmi3InstantiateCoSimulation";
    let refusal = event_mode_used.then(|| {
        format!(
            "{NAME}: eventModeUsed = true is not supported: {} has no event mode (hasEventMode=\"false\")",
            M::INTERFACE.model_identifier
        )
    });
    let arguments = (instance_name, instantiation_token, logging_on);
    let callback = (environment, log_message);
    instantiate::<M>(
        NAME,
        InterfaceType::CoSimulation,
        arguments,
        callback,
        refusal,
    )
}

/// fmi3InstantiateModelExchange: as fmi3InstantiateCoSimulation, for an FMU with a Model
/// Exchange interface; NULL with a message for one without.
///
/// # Safety
/// Pointer arguments must be null or valid as the FMI 3.0 standard describes them.
pub unsafe fn instantiate_model_exchange<M: Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    const NAME: &str = "fmi3InstantiateModelExchange";
    let refusal = M::INTERFACE.model_exchange.is_none().then(|| {
        format!(
            "{NAME}: {} is a co-simulation FMU only; instantiate it with fmi3InstantiateCoSimulation",
            M::INTERFACE.model_identifier
        )
    });
    let arguments = (instance_name, instantiation_token, logging_on);
    let callback = (environment, log_message);
    instantiate::<M>(
        NAME,
        InterfaceType::ModelExchange,
        arguments,
        callback,
        refusal,
    )
}

/// The instance of `interface_type` that the API function `name` creates from its
/// `(instanceName, instantiationToken, loggingOn)` and its logger `(environment,
/// logMessage)`, or NULL with the message of the first wrong argument (the name, the
/// token, then the function's own `refusal`).
///
/// # Safety
/// As for [`instantiate_co_simulation`].
unsafe fn instantiate<M: Model>(
    name: &str,
    interface_type: InterfaceType,
    (instance_name, instantiation_token, logging_on): (fmi3String, fmi3String, fmi3Boolean),
    (environment, log_message): (fmi3InstanceEnvironment, fmi3LogMessageCallback),
    refusal: Option<String>,
) -> fmi3Instance {
    let sink = Fmi3Logger {
        callback: log_message,
        environment,
    };
    let logger = Logger::new(Box::new(sink), logging_on, Defaults::AsLoggingOn);
    let instance = c_api::string(instance_name)
        .unwrap_or_default()
        .into_owned();
    let model_identifier = M::INTERFACE.model_identifier;
    let result = catch_unwind(AssertUnwindSafe(|| {
        let expected = M::INTERFACE.tokens.get(FmiVersion::Fmi3, || {
            super::instantiation_token(M::INTERFACE)
        });
        let given = c_api::string(instantiation_token);
        if instance.is_empty() {
            Err(format!("{name}: instanceName must be a non-empty string"))
        } else if given.as_deref() != Some(expected) {
            Err(format!(
                "{name}: instantiationToken = {} does not match {model_identifier}'s {expected}: the modelDescription.xml belongs to another FMU or version",
                given.as_deref().unwrap_or("NULL")
            ))
        } else if let Some(message) = refusal {
            Err(message)
        } else {
            Ok(expected.to_string())
        }
    }));
    match result {
        Ok(Ok(token)) => c_api::new_instance(Instance::<M>::new(
            logger,
            logging_on,
            token,
            interface_type,
        )),
        Ok(Err(message)) => {
            logger.log(logging::ERROR, &message);
            std::ptr::null_mut()
        }
        Err(_) => std::ptr::null_mut(),
    }
}

/// fmi3InstantiateScheduledExecution: NULL, with a message; these FMUs have no scheduled
/// execution.
///
/// # Safety
/// Pointer arguments must be null or valid as the FMI 3.0 standard describes them.
pub unsafe fn instantiate_scheduled_execution<M: Model>(
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let sink = Fmi3Logger {
        callback: log_message,
        environment,
    };
    let message = format!(
        "fmi3InstantiateScheduledExecution: {} has no scheduled execution; instantiate it with fmi3InstantiateCoSimulation",
        M::INTERFACE.model_identifier
    );
    // A panic here could only come from formatting; nothing may cross the C ABI.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        Logger::new(Box::new(sink), logging_on, Defaults::AsLoggingOn).log(logging::ERROR, &message)
    }));
    std::ptr::null_mut()
}

/// fmi3FreeInstance.
///
/// # Safety
/// `c` must be null or an instance of this model that has not been freed.
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    c_api::free_instance::<M>(c)
}

/// fmi3SetDebugLogging.
///
/// # Safety
/// `categories` must point to `n` strings when `n > 0`.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    const NAME: &str = "fmi3SetDebugLogging";
    status::<M>(c, Function::SetDebugLogging, NAME, |i| {
        let names = category_names(categories, n, NAME)?;
        i.set_debug_logging(NAME, logging_on, &names)
    })
}

/// fmi3EnterInitializationMode: the experiment's start and stop time, then
/// initialization mode (the tolerance is not used: the crane's solvers take theirs from
/// parameters).
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    const NAME: &str = "fmi3EnterInitializationMode";
    let stop = stop_time_defined.then_some(stop_time);
    status::<M>(c, Function::EnterInitializationMode, NAME, |i| {
        i.setup_experiment(NAME, start_time, stop)?;
        i.enter_initialization_mode()
    })
}

/// fmi3ExitInitializationMode: co-simulation goes straight to step mode (no event mode),
/// Model Exchange to event mode.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    const NAME: &str = "fmi3ExitInitializationMode";
    status::<M>(c, Function::ExitInitializationMode, NAME, |i| {
        i.exit_initialization_mode(NAME)
    })
}

/// fmi3Terminate.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    status::<M>(c, Function::Terminate, "fmi3Terminate", |i| i.terminate())
}

/// fmi3Reset.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    status::<M>(c, Function::Reset, "fmi3Reset", |i| i.reset())
}

/// Every variable is a scalar: `nValues` must equal `nValueReferences`.
fn scalars(name: &str, n: usize, n_values: usize) -> CallResult {
    if n == n_values {
        Ok(())
    } else {
        Err(CallError::Error(format!(
            "{name}: nValues = {n_values} does not match nValueReferences = {n}: every variable of this FMU is a scalar"
        )))
    }
}

/// A typed Get: `accepted` variable types, each value written through `convert`.
///
/// # Safety
/// `vr` must point to `n` and `values` to `n_values` elements when they are > 0.
#[allow(clippy::too_many_arguments)]
unsafe fn get<M: Model, T>(
    c: fmi3Instance,
    name: &str,
    accepted: &[BaseType],
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut T,
    n_values: usize,
    convert: impl Fn(Value) -> T,
) -> fmi3Status {
    if let Err(e) = scalars(name, n, n_values) {
        return status::<M>(c, Function::GetValues, name, |_| Err(e));
    }
    let read = |all: &Values, vr| convert(all.get(vr));
    c_api::get_values::<M, T>(
        c,
        Function::GetValues.allowed(),
        name,
        accepted,
        vr,
        n,
        values,
        read,
    )
    .into()
}

/// A typed Set: `accepted` variable types, each value read through `convert`, which may
/// refuse it (an Int64 beyond the range of the FMU's integers).
///
/// # Safety
/// `vr` must point to `n` and `values` to `n_values` elements when they are > 0.
#[allow(clippy::too_many_arguments)]
unsafe fn set<M: Model, T: Copy>(
    c: fmi3Instance,
    name: &str,
    accepted: &[BaseType],
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const T,
    n_values: usize,
    convert: impl Fn(T) -> Result<Value, String>,
) -> fmi3Status {
    status::<M>(c, Function::SetValues, name, |i| {
        scalars(name, n, n_values)?;
        let vrs = slice(vr, n, name, "valueReferences[]")?;
        let given = slice(values, n, name, "values[]")?;
        // Every value converts (checked here, without allocating on this hot path)
        // before the instance checks and stores them; converting is cheap and pure.
        for (&vr, &v) in vrs.iter().zip(given) {
            convert(v)
                .map_err(|why| CallError::Error(format!("{name}: value reference {vr}: {why}")))?;
        }
        i.set(name, accepted, vrs, |k| {
            convert(given[k]).expect("every value converted above")
        })
    })
}

fn as_float64(v: Value) -> f64 {
    match v {
        Value::Real(x) => x,
        _ => f64::NAN,
    }
}

fn as_integer(v: Value) -> i32 {
    match v {
        Value::Integer(x) => x,
        _ => 0,
    }
}

/// fmi3GetFloat64, including the independent variable `time`.
///
/// # Safety
/// `vr` must point to `n` and `values` to `n_values` elements when they are > 0.
pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    const NAME: &str = "fmi3GetFloat64";
    let time_vr = time_value_reference(M::INTERFACE);
    status::<M>(c, Function::GetValues, NAME, |i| {
        scalars(NAME, n, n_values)?;
        let vrs = slice(vr, n, NAME, "valueReferences[]")?;
        let out = slice_mut(values, n, NAME, "values[]")?;
        let time = i.last_successful_time();
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            *slot = if vr == time_vr {
                time
            } else {
                as_float64(
                    i.get(NAME, &[BaseType::Real], std::slice::from_ref(&vr))?
                        .get(vr),
                )
            };
        }
        Ok(())
    })
}

/// fmi3GetInt32: Integer variables.
///
/// # Safety
/// `vr` must point to `n` and `values` to `n_values` elements when they are > 0.
pub unsafe fn get_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    let accepted = &[BaseType::Integer];
    get::<M, _>(
        c,
        "fmi3GetInt32",
        accepted,
        vr,
        n,
        values,
        n_values,
        as_integer,
    )
}

/// fmi3GetInt64: Enumeration variables (FMI 3.0 gives them Int64 values).
///
/// # Safety
/// `vr` must point to `n` and `values` to `n_values` elements when they are > 0.
pub unsafe fn get_int64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    let accepted = &[BaseType::Enumeration];
    get::<M, _>(c, "fmi3GetInt64", accepted, vr, n, values, n_values, |v| {
        i64::from(as_integer(v))
    })
}

/// fmi3GetBoolean.
///
/// # Safety
/// `vr` must point to `n` and `values` to `n_values` elements when they are > 0.
pub unsafe fn get_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    let accepted = &[BaseType::Boolean];
    get::<M, _>(
        c,
        "fmi3GetBoolean",
        accepted,
        vr,
        n,
        values,
        n_values,
        |v| matches!(v, Value::Boolean(true)),
    )
}

/// fmi3SetFloat64.
///
/// # Safety
/// `vr` must point to `n` and `values` to `n_values` elements when they are > 0.
pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    let accepted = &[BaseType::Real];
    set::<M, _>(
        c,
        "fmi3SetFloat64",
        accepted,
        vr,
        n,
        values,
        n_values,
        |x| Ok(Value::Real(x)),
    )
}

/// fmi3SetInt32: Integer variables.
///
/// # Safety
/// `vr` must point to `n` and `values` to `n_values` elements when they are > 0.
pub unsafe fn set_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    let accepted = &[BaseType::Integer];
    set::<M, _>(c, "fmi3SetInt32", accepted, vr, n, values, n_values, |x| {
        Ok(Value::Integer(x))
    })
}

/// fmi3SetInt64: Enumeration variables; a value beyond the 32-bit range of the items is
/// refused before the item check.
///
/// # Safety
/// `vr` must point to `n` and `values` to `n_values` elements when they are > 0.
pub unsafe fn set_int64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    let accepted = &[BaseType::Enumeration];
    set::<M, _>(c, "fmi3SetInt64", accepted, vr, n, values, n_values, |x| {
        i32::try_from(x).map(Value::Integer).map_err(|_| {
            format!("{x} is not an item of the enumeration (items are small positive integers)")
        })
    })
}

/// fmi3SetBoolean.
///
/// # Safety
/// `vr` must point to `n` and `values` to `n_values` elements when they are > 0.
pub unsafe fn set_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    let accepted = &[BaseType::Boolean];
    set::<M, _>(
        c,
        "fmi3SetBoolean",
        accepted,
        vr,
        n,
        values,
        n_values,
        |b| Ok(Value::Boolean(b)),
    )
}

/// Get or Set of a type these FMUs have no variables of (Float32, the 8-, 16- and
/// unsigned integers, String, Binary, Clock): fine for none, fmi3Error otherwise.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn no_variables<M: Model>(
    c: fmi3Instance,
    function: Function,
    name: &str,
    kind: &str,
    n: usize,
) -> fmi3Status {
    c_api::no_variables::<M>(c, function.allowed(), name, kind, n).into()
}

/// A function the model description declares absent.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn not_provided<M: Model>(c: fmi3Instance, name: &str, why: &str) -> fmi3Status {
    c_api::not_provided::<M>(c, Function::NotProvided.allowed(), name, why).into()
}

/// fmi3GetOutputDerivatives.
///
/// # Safety
/// `vr`, `orders` and `values` must point to `n` elements when `n > 0`.
pub unsafe fn get_output_derivatives<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    const NAME: &str = "fmi3GetOutputDerivatives";
    status::<M>(c, Function::GetOutputDerivatives, NAME, |i| {
        scalars(NAME, n, n_values)?;
        let vrs = slice(vr, n, NAME, "valueReferences[]")?;
        let orders = slice(orders, n, NAME, "orders[]")?;
        let out = slice_mut(values, n, NAME, "values[]")?;
        i.output_derivatives(NAME, vrs, orders, out)
    })
}

/// fmi3DoStep: the step, then the out-arguments (no event, no early return, no request to
/// terminate; lastSuccessfulTime is where the instance is, also after fmi3Discard).
///
/// # Safety
/// The out-arguments must be valid for writes (the standard requires them).
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    const NAME: &str = "fmi3DoStep";
    status::<M>(c, Function::DoStep, NAME, |i| {
        let flags = [
            out(event_handling_needed, NAME, "eventHandlingNeeded")?,
            out(terminate_simulation, NAME, "terminateSimulation")?,
            out(early_return, NAME, "earlyReturn")?,
        ];
        let time = out(last_successful_time, NAME, "lastSuccessfulTime")?;
        for flag in flags {
            *flag = false;
        }
        let stepped = i.do_step(NAME, t, h);
        *time = i.last_successful_time();
        stepped
    })
}

/// fmi3GetFMUState.
///
/// # Safety
/// `state` must be valid for reads and writes; `*state` null or a state of this model.
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    c_api::get_fmu_state::<M>(c, Function::FmuState.allowed(), "fmi3GetFMUState", state).into()
}

/// fmi3SetFMUState.
///
/// # Safety
/// `state` must be null or a state of this model.
pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    c_api::set_fmu_state::<M>(c, Function::FmuState.allowed(), "fmi3SetFMUState", state).into()
}

/// fmi3FreeFMUState.
///
/// # Safety
/// `state` must be valid for reads and writes; `*state` null or a state of this model.
pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    c_api::free_fmu_state::<M>(c, Function::FmuState.allowed(), "fmi3FreeFMUState", state).into()
}

/// fmi3SerializedFMUStateSize.
///
/// # Safety
/// `state` must be a state of this model; `size` valid for writes.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const NAME: &str = "fmi3SerializedFMUStateSize";
    c_api::serialized_fmu_state_size::<M>(c, Function::FmuState.allowed(), NAME, state, size).into()
}

/// fmi3SerializeFMUState.
///
/// # Safety
/// `state` must be a state of this model; `bytes` must point to `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    c_api::serialize_fmu_state::<M>(
        c,
        Function::FmuState.allowed(),
        "fmi3SerializeFMUState",
        "fmi3SerializedFMUStateSize",
        state,
        bytes,
        size,
    )
    .into()
}

/// fmi3DeserializeFMUState: refuses bytes that are not a state of this model.
///
/// # Safety
/// `bytes` must point to `size` readable bytes; `state` valid for reads and writes and
/// `*state` null or a state of this model.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    const NAME: &str = "fmi3DeserializeFMUState";
    c_api::deserialize_fmu_state::<M>(c, Function::FmuState.allowed(), NAME, bytes, size, state)
        .into()
}

/// fmi3EnterEventMode (Model Exchange).
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn enter_event_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    status::<M>(c, Function::EnterEventMode, "fmi3EnterEventMode", |i| {
        i.enter_event_mode()
    })
}

/// fmi3UpdateDiscreteStates: the event iteration ends in one call, with the next time
/// event and any request to terminate.
///
/// # Safety
/// Every pointer must be null or valid for writes.
pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    const NAME: &str = "fmi3UpdateDiscreteStates";
    status::<M>(c, Function::UpdateDiscreteStates, NAME, |i| {
        let need_update = out(need_update, NAME, "discreteStatesNeedUpdate")?;
        let terminate = out(terminate_simulation, NAME, "terminateSimulation")?;
        let nominals = out(nominals_changed, NAME, "nominalsOfContinuousStatesChanged")?;
        let values = out(values_changed, NAME, "valuesOfContinuousStatesChanged")?;
        let defined = out(next_event_time_defined, NAME, "nextEventTimeDefined")?;
        let next = out(next_event_time, NAME, "nextEventTime")?;
        let update = i.new_discrete_states(NAME)?;
        *need_update = false;
        *terminate = update.terminate.is_some();
        *nominals = false;
        *values = false;
        *defined = update.next_event_time.is_some();
        *next = update.next_event_time.unwrap_or(0.0);
        Ok(())
    })
}

/// fmi3EnterContinuousTimeMode.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn enter_continuous_time_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    const NAME: &str = "fmi3EnterContinuousTimeMode";
    status::<M>(c, Function::UpdateDiscreteStates, NAME, |i| {
        i.enter_continuous_time_mode()
    })
}

/// fmi3CompletedIntegratorStep: never an event, never a request to terminate.
///
/// # Safety
/// `enter_event_mode` and `terminate_simulation` must be null or valid for writes.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi3Instance,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    const NAME: &str = "fmi3CompletedIntegratorStep";
    status::<M>(c, Function::ContinuousTimeStep, NAME, |i| {
        let enter = out(enter_event_mode, NAME, "enterEventMode")?;
        let terminate = out(terminate_simulation, NAME, "terminateSimulation")?;
        (*enter, *terminate) = i.completed_integrator_step()?;
        Ok(())
    })
}

/// fmi3SetTime.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn set_time<M: Model>(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    const NAME: &str = "fmi3SetTime";
    status::<M>(c, Function::SetTime, NAME, |i| i.set_time(NAME, time))
}

/// fmi3SetContinuousStates.
///
/// # Safety
/// `x` must point to `n` elements when `n > 0`.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi3Instance,
    x: *const fmi3Float64,
    n: usize,
) -> fmi3Status {
    const NAME: &str = "fmi3SetContinuousStates";
    status::<M>(c, Function::ContinuousTimeStep, NAME, |i| {
        let x = slice(x, n, NAME, "continuousStates[]")?;
        i.set_continuous_states(NAME, x)
    })
}

/// The Model Exchange readers that fill an array of `n` (states, derivatives, event
/// indicators, nominals), by the instance method `read`.
///
/// # Safety
/// `values` must point to `n` writable elements when `n > 0`.
pub unsafe fn read_continuous<M: Model>(
    c: fmi3Instance,
    name: &'static str,
    what: &str,
    values: *mut fmi3Float64,
    n: usize,
    read: fn(&mut Instance<M>, &str, &mut [f64]) -> CallResult,
) -> fmi3Status {
    status::<M>(c, Function::GetContinuousStates, name, |i| {
        let values = slice_mut(values, n, name, what)?;
        read(i, name, values)
    })
}

/// fmi3GetNumberOfContinuousStates and fmi3GetNumberOfEventIndicators: `count` of the
/// Model Exchange interface.
///
/// # Safety
/// `n` must be null or valid for writes.
pub unsafe fn get_number_of<M: Model>(
    c: fmi3Instance,
    name: &'static str,
    n: *mut usize,
    count: fn(&Instance<M>, &str) -> CallResult<usize>,
) -> fmi3Status {
    status::<M>(c, Function::GetNumberOf, name, |i| {
        *out(n, name, "n")? = count(i, name)?;
        Ok(())
    })
}
