//! The C side of the FMI 2.0 layer: every fmi2* function of the co-simulation and Model
//! Exchange interfaces for a model `M`, over the shared [`crate::fmi::c_api`] and [`Instance`];
//! [`export_fmu!`](crate::export_fmu) exports them for one model.
//!
//! Each function names itself, passes the states its [`Function`] allows, and maps the
//! [`Status`] to fmi2Status; the pointer checks, `catch_unwind` (no panic crosses the C
//! ABI) and the FMU-state handling are `c_api`'s.

use super::state_machine::Function;
use super::sys::*;
use crate::fmi::c_api::{self, category_names, out, slice, slice_mut};
use crate::fmi::instance::{CallError, Instance, InterfaceType, Status};
use crate::fmi::interface::{BaseType, FmiVersion, ValueReference};
use crate::fmi::logging::{self, Defaults, Logger, Sink};
use crate::fmi::model::Model;
use crate::fmi::values::{Value, Values};
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The master's fmi2CallbackLogger, with the environment and instance name it is called
/// with.
#[derive(Debug)]
struct Fmi2Logger {
    callback: unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
}

impl Sink for Fmi2Logger {
    fn emit(&self, status: Status, category: &CStr, message: &CStr) {
        // SAFETY: `callback` is the logger the master passed to fmi2Instantiate, which the
        // standard requires to stay valid for the instance's lifetime. Every string is a
        // NUL-terminated CString that outlives the call, and the message goes through a
        // "%s" format so that a '%' in it is never read as a conversion.
        unsafe {
            (self.callback)(
                self.environment,
                self.instance_name.as_ptr(),
                status.into(),
                category.as_ptr(),
                c"%s".as_ptr() as *const c_char,
                message.as_ptr(),
            );
        }
    }
}

/// Run a call that only returns a status.
///
/// # Safety
/// `c` must be null or an instance of this crate that has not been freed.
unsafe fn status<M: Model>(
    c: fmi2Component,
    function: Function,
    name: &str,
    body: impl FnOnce(&mut Instance<M>) -> crate::fmi::instance::CallResult,
) -> fmi2Status {
    c_api::status::<M>(c, function.allowed(), name, body).into()
}

/// fmi2GetTypesPlatform.
pub fn types_platform() -> fmi2String {
    c"default".as_ptr()
}

/// fmi2GetVersion.
pub fn version() -> fmi2String {
    c"2.0".as_ptr()
}

/// fmi2Instantiate: NULL (with a message where a logger exists) on any wrong argument.
///
/// # Safety
/// Pointer arguments must be null or valid as the FMI 2.0 standard describes them.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let Some(functions) = functions.as_ref() else {
        return std::ptr::null_mut();
    };
    let Some(callback) = functions.logger else {
        return std::ptr::null_mut();
    };
    let name = c_api::string(instance_name)
        .unwrap_or_default()
        .into_owned();
    let sink = Fmi2Logger {
        callback,
        environment: functions.componentEnvironment,
        instance_name: logging::c_string(&name),
    };
    let logger = Logger::new(Box::new(sink), logging_on != 0, Defaults::StatusAlways);
    let model_identifier = M::INTERFACE.model_identifier;
    let result = catch_unwind(AssertUnwindSafe(|| {
        let expected = M::INTERFACE
            .tokens
            .get(FmiVersion::Fmi2, || super::guid(M::INTERFACE));
        let given = c_api::string(fmu_guid);
        let interface_type = if fmu_type == fmi2Type_fmi2CoSimulation {
            Some(InterfaceType::CoSimulation)
        } else if fmu_type == fmi2Type_fmi2ModelExchange && M::INTERFACE.model_exchange.is_some() {
            Some(InterfaceType::ModelExchange)
        } else {
            None
        };
        if name.is_empty() {
            Err("fmi2Instantiate: instanceName must be a non-empty string".to_string())
        } else if interface_type.is_none() {
            let offered = if M::INTERFACE.model_exchange.is_some() {
                format!("fmi2ModelExchange = {fmi2Type_fmi2ModelExchange} or fmi2CoSimulation = {fmi2Type_fmi2CoSimulation}")
            } else {
                format!("it is a co-simulation FMU only (fmi2CoSimulation = {fmi2Type_fmi2CoSimulation})")
            };
            Err(format!(
                "fmi2Instantiate: fmuType = {fmu_type} is not supported by {model_identifier}: {offered}"
            ))
        } else if given.as_deref() != Some(expected) {
            Err(format!(
                "fmi2Instantiate: fmuGUID = {} does not match {model_identifier}'s GUID {expected}: the modelDescription.xml belongs to another FMU or version",
                given.as_deref().unwrap_or("NULL")
            ))
        } else {
            Ok((
                expected.to_string(),
                interface_type.unwrap_or(InterfaceType::CoSimulation),
            ))
        }
    }));
    match result {
        Ok(Ok((guid, interface_type))) => c_api::new_instance(Instance::<M>::new(
            logger,
            logging_on != 0,
            guid,
            interface_type,
        )),
        Ok(Err(message)) => {
            logger.log(logging::ERROR, &message);
            std::ptr::null_mut()
        }
        Err(_) => std::ptr::null_mut(),
    }
}

/// fmi2FreeInstance.
///
/// # Safety
/// `c` must be null or an instance of this model that has not been freed.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    c_api::free_instance::<M>(c)
}

/// fmi2SetDebugLogging.
///
/// # Safety
/// `categories` must point to `n` strings when `n > 0`.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const NAME: &str = "fmi2SetDebugLogging";
    status::<M>(c, Function::SetDebugLogging, NAME, |i| {
        let names = category_names(categories, n, NAME)?;
        i.set_debug_logging(NAME, logging_on != 0, &names)
    })
}

/// fmi2SetupExperiment.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let stop = (stop_time_defined != 0).then_some(stop_time);
    const NAME: &str = "fmi2SetupExperiment";
    status::<M>(c, Function::SetupExperiment, NAME, |i| {
        i.setup_experiment(NAME, start_time, stop)
    })
}

/// fmi2EnterInitializationMode.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    status::<M>(
        c,
        Function::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        |i| i.enter_initialization_mode(),
    )
}

/// fmi2ExitInitializationMode.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    const NAME: &str = "fmi2ExitInitializationMode";
    status::<M>(c, Function::ExitInitializationMode, NAME, |i| {
        i.exit_initialization_mode(NAME)
    })
}

/// fmi2Terminate.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    status::<M>(c, Function::Terminate, "fmi2Terminate", |i| i.terminate())
}

/// fmi2Reset.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    status::<M>(c, Function::Reset, "fmi2Reset", |i| i.reset())
}

/// fmi2GetReal / fmi2GetInteger / fmi2GetBoolean, writing through `convert`.
///
/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
unsafe fn get<M: Model, T>(
    c: fmi2Component,
    name: &str,
    accepted: &[BaseType],
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut T,
    convert: impl Fn(Value) -> T,
) -> fmi2Status {
    let read = |values: &Values, vr| convert(values.get(vr));
    c_api::get_values::<M, T>(
        c,
        Function::GetValues.allowed(),
        name,
        accepted,
        vr,
        n,
        value,
        read,
    )
    .into()
}

/// fmi2SetReal / fmi2SetInteger / fmi2SetBoolean, reading through `convert`.
///
/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
unsafe fn set<M: Model, T: Copy>(
    c: fmi2Component,
    name: &str,
    accepted: &[BaseType],
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
    convert: impl Fn(T) -> Value,
) -> fmi2Status {
    c_api::set_values::<M, T>(
        c,
        Function::SetValues.allowed(),
        name,
        accepted,
        vr,
        n,
        value,
        convert,
    )
    .into()
}

/// What fmi2GetInteger and fmi2SetInteger access: Integer and Enumeration variables.
const INTEGERS: &[BaseType] = &[BaseType::Integer, BaseType::Enumeration];

fn as_real(v: Value) -> f64 {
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

fn as_boolean(v: Value) -> fmi2Boolean {
    match v {
        Value::Boolean(x) => fmi2Boolean::from(x),
        _ => 0,
    }
}

/// fmi2GetReal.
///
/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get::<M, _>(c, "fmi2GetReal", &[BaseType::Real], vr, n, value, as_real)
}

/// fmi2GetInteger.
///
/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get::<M, _>(c, "fmi2GetInteger", INTEGERS, vr, n, value, as_integer)
}

/// fmi2GetBoolean.
///
/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get::<M, _>(
        c,
        "fmi2GetBoolean",
        &[BaseType::Boolean],
        vr,
        n,
        value,
        as_boolean,
    )
}

/// fmi2SetReal.
///
/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set::<M, _>(
        c,
        "fmi2SetReal",
        &[BaseType::Real],
        vr,
        n,
        value,
        Value::Real,
    )
}

/// fmi2SetInteger.
///
/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set::<M, _>(c, "fmi2SetInteger", INTEGERS, vr, n, value, Value::Integer)
}

/// fmi2SetBoolean.
///
/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set::<M, _>(
        c,
        "fmi2SetBoolean",
        &[BaseType::Boolean],
        vr,
        n,
        value,
        |b| Value::Boolean(b != 0),
    )
}

/// fmi2GetString and fmi2SetString: these FMUs have no String variables.
///
/// # Safety
/// `c` must be null or an instance of this crate that has not been freed.
pub unsafe fn no_strings<M: Model>(
    c: fmi2Component,
    function: Function,
    name: &str,
    n: usize,
) -> fmi2Status {
    c_api::no_variables::<M>(c, function.allowed(), name, "String", n).into()
}

/// A function the FMU does not provide (declared so in the model description).
///
/// # Safety
/// `c` must be null or an instance of this crate that has not been freed.
pub unsafe fn not_provided<M: Model>(
    c: fmi2Component,
    function: Function,
    name: &str,
    why: &str,
) -> fmi2Status {
    c_api::not_provided::<M>(c, function.allowed(), name, why).into()
}

/// fmi2SetRealInputDerivatives.
///
/// # Safety
/// `vr`, `order` and `value` must point to `n` elements when `n > 0`.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const NAME: &str = "fmi2SetRealInputDerivatives";
    status::<M>(c, Function::SetRealInputDerivatives, NAME, |i| {
        let vrs: &[ValueReference] = slice(vr, n, NAME, "vr[]")?;
        let orders = slice(order, n, NAME, "order[]")?;
        let slopes = slice(value, n, NAME, "value[]")?;
        i.set_input_derivatives(vrs, orders, slopes)
    })
}

/// fmi2GetRealOutputDerivatives.
///
/// # Safety
/// `vr`, `order` and `value` must point to `n` elements when `n > 0`.
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    const NAME: &str = "fmi2GetRealOutputDerivatives";
    status::<M>(c, Function::GetRealOutputDerivatives, NAME, |i| {
        let vrs: &[ValueReference] = slice(vr, n, NAME, "vr[]")?;
        let orders = slice(order, n, NAME, "order[]")?;
        let values = slice_mut(value, n, NAME, "value[]")?;
        i.output_derivatives(NAME, vrs, orders, values)
    })
}

/// fmi2DoStep.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn do_step<M: Model>(c: fmi2Component, t: fmi2Real, h: fmi2Real) -> fmi2Status {
    const NAME: &str = "fmi2DoStep";
    status::<M>(c, Function::DoStep, NAME, |i| i.do_step(NAME, t, h))
}

/// fmi2GetStatus and the typed variants: only fmi2LastSuccessfulTime (Real) and
/// fmi2Terminated (Boolean) are answered, as no step is ever pending.
///
/// # Safety
/// `value` must be null or valid for writes.
pub unsafe fn get_status<M: Model, T>(
    c: fmi2Component,
    name: &str,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>, fmi2StatusKind) -> Option<T>,
) -> fmi2Status {
    let (status, _) = c_api::call::<M, ()>(c, Function::GetStatus.allowed(), name, |i| {
        i.require(InterfaceType::CoSimulation, name)?;
        let slot = out(value, name, "value")?;
        match answer(i, kind) {
            Some(v) => {
                *slot = v;
                Ok(())
            }
            None => Err(CallError::Discard(format!(
                "{name}: status kind {kind} is not available: this FMU completes every step synchronously"
            ))),
        }
    });
    status.into()
}

/// fmi2GetFMUstate: a new state, or the given one overwritten.
///
/// # Safety
/// `state` must be valid for reads and writes; `*state` null or a state of this model.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    c_api::get_fmu_state::<M>(c, Function::FmuState.allowed(), "fmi2GetFMUstate", state).into()
}

/// fmi2SetFMUstate.
///
/// # Safety
/// `state` must be null or a state of this model.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    c_api::set_fmu_state::<M>(c, Function::FmuState.allowed(), "fmi2SetFMUstate", state).into()
}

/// fmi2FreeFMUstate: frees `*state` and sets it to NULL (a NULL state is a no-op).
///
/// # Safety
/// `state` must be valid for reads and writes; `*state` null or a state of this model.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    c_api::free_fmu_state::<M>(c, Function::FmuState.allowed(), "fmi2FreeFMUstate", state).into()
}

/// fmi2SerializedFMUstateSize.
///
/// # Safety
/// `state` must be a state of this model; `size` valid for writes.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const NAME: &str = "fmi2SerializedFMUstateSize";
    c_api::serialized_fmu_state_size::<M>(c, Function::FmuState.allowed(), NAME, state, size).into()
}

/// fmi2SerializeFMUstate: `size` must equal fmi2SerializedFMUstateSize.
///
/// # Safety
/// `state` must be a state of this model; `bytes` must point to `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    c_api::serialize_fmu_state::<M>(
        c,
        Function::FmuState.allowed(),
        "fmi2SerializeFMUstate",
        "fmi2SerializedFMUstateSize",
        state,
        bytes as *mut u8,
        size,
    )
    .into()
}

/// fmi2DeSerializeFMUstate: refuses bytes that are not a state of this model.
///
/// # Safety
/// `bytes` must point to `size` readable bytes; `state` valid for reads and writes and
/// `*state` null or a state of this model.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const NAME: &str = "fmi2DeSerializeFMUstate";
    let bytes = bytes as *const u8;
    c_api::deserialize_fmu_state::<M>(c, Function::FmuState.allowed(), NAME, bytes, size, state)
        .into()
}

/// fmi2EnterEventMode.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn enter_event_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    status::<M>(c, Function::EnterEventMode, "fmi2EnterEventMode", |i| {
        i.enter_event_mode()
    })
}

/// fmi2NewDiscreteStates: the event iteration ends in one call (these models have no
/// discrete states of their own), with the next time event and any request to terminate.
///
/// # Safety
/// `info` must be null or valid for writes.
pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    const NAME: &str = "fmi2NewDiscreteStates";
    status::<M>(c, Function::NewDiscreteStates, NAME, |i| {
        let info = out(info, NAME, "fmi2eventInfo")?;
        let update = i.new_discrete_states(NAME)?;
        *info = fmi2EventInfo {
            newDiscreteStatesNeeded: 0,
            terminateSimulation: update.terminate.is_some().into(),
            nominalsOfContinuousStatesChanged: 0,
            valuesOfContinuousStatesChanged: 0,
            nextEventTimeDefined: update.next_event_time.is_some().into(),
            nextEventTime: update.next_event_time.unwrap_or(0.0),
        };
        Ok(())
    })
}

/// fmi2EnterContinuousTimeMode.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn enter_continuous_time_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    const NAME: &str = "fmi2EnterContinuousTimeMode";
    status::<M>(c, Function::EnterContinuousTimeMode, NAME, |i| {
        i.enter_continuous_time_mode()
    })
}

/// fmi2CompletedIntegratorStep: never an event, never a request to terminate.
///
/// # Safety
/// `enter_event_mode` and `terminate_simulation` must be null or valid for writes.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    const NAME: &str = "fmi2CompletedIntegratorStep";
    status::<M>(c, Function::CompletedIntegratorStep, NAME, |i| {
        let enter = out(enter_event_mode, NAME, "enterEventMode")?;
        let terminate = out(terminate_simulation, NAME, "terminateSimulation")?;
        let (event, stop) = i.completed_integrator_step()?;
        *enter = event.into();
        *terminate = stop.into();
        Ok(())
    })
}

/// fmi2SetTime.
///
/// # Safety
/// As for [`c_api::call`].
pub unsafe fn set_time<M: Model>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    const NAME: &str = "fmi2SetTime";
    status::<M>(c, Function::SetTime, NAME, |i| i.set_time(NAME, time))
}

/// fmi2SetContinuousStates.
///
/// # Safety
/// `x` must point to `nx` elements when `nx > 0`.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    const NAME: &str = "fmi2SetContinuousStates";
    status::<M>(c, Function::SetContinuousStates, NAME, |i| {
        let x = slice(x, nx, NAME, "x[]")?;
        i.set_continuous_states(NAME, x)
    })
}

/// fmi2GetContinuousStates.
///
/// # Safety
/// `x` must point to `nx` writable elements when `nx > 0`.
pub unsafe fn get_continuous_states<M: Model>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    const NAME: &str = "fmi2GetContinuousStates";
    status::<M>(c, Function::GetContinuousStates, NAME, |i| {
        let x = slice_mut(x, nx, NAME, "x[]")?;
        i.continuous_states(NAME, x)
    })
}

/// fmi2GetDerivatives.
///
/// # Safety
/// `dx` must point to `nx` writable elements when `nx > 0`.
pub unsafe fn get_derivatives<M: Model>(
    c: fmi2Component,
    dx: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    const NAME: &str = "fmi2GetDerivatives";
    status::<M>(c, Function::GetDerivatives, NAME, |i| {
        let dx = slice_mut(dx, nx, NAME, "derivatives[]")?;
        i.derivatives(NAME, dx)
    })
}

/// fmi2GetEventIndicators.
///
/// # Safety
/// `z` must point to `ni` writable elements when `ni > 0`.
pub unsafe fn get_event_indicators<M: Model>(
    c: fmi2Component,
    z: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    const NAME: &str = "fmi2GetEventIndicators";
    status::<M>(c, Function::GetContinuousStates, NAME, |i| {
        let z = slice_mut(z, ni, NAME, "eventIndicators[]")?;
        i.event_indicators(NAME, z)
    })
}

/// fmi2GetNominalsOfContinuousStates.
///
/// # Safety
/// `nominal` must point to `nx` writable elements when `nx > 0`.
pub unsafe fn get_nominals_of_continuous_states<M: Model>(
    c: fmi2Component,
    nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    const NAME: &str = "fmi2GetNominalsOfContinuousStates";
    status::<M>(c, Function::GetNominals, NAME, |i| {
        let nominal = slice_mut(nominal, nx, NAME, "x_nominal[]")?;
        i.nominals(NAME, nominal)
    })
}
