//! The C side of the export layer: generic implementations of every fmi2* function of
//! the co-simulation interface, and [`export_fmu!`](crate::export_fmu) which exports
//! them for one model.
//!
//! This is the only module that touches raw pointers. Each function checks its pointers,
//! turns them into slices and references, runs the safe [`Instance`] method inside
//! `catch_unwind` so that no panic crosses the C ABI, and writes results back.

use super::instance::{CallError, CallResult, Instance, Snapshot, Status};
use super::interface::{BaseType, ValueReference};
use super::logging::Logger;
use super::model::Model;
use super::state_machine::Function;
use super::sys::*;
use super::values::Value;
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Tags at the start of every instance and FMU state of this crate, to refuse pointers
/// that are not ours, were freed, or are an instance where a state is expected (or the
/// other way round) before using them.
const FREED: u64 = 0;

/// What a handle holds, told by its tag.
trait Tagged {
    const TAG: u64;
}

impl<M: Model> Tagged for Instance<M> {
    const TAG: u64 = 0x416e_7469_5377_6179; // "AntiSway"
}

impl<M: Model> Tagged for Snapshot<M> {
    const TAG: u64 = 0x416e_7469_5374_6174; // "AntiStat"
}

#[repr(C)]
struct Handle<T> {
    tag: u64,
    model_identifier: &'static str,
    inner: T,
}

impl<T: Tagged> Handle<T> {
    fn boxed(model_identifier: &'static str, inner: T) -> *mut Self {
        Box::into_raw(Box::new(Self {
            tag: T::TAG,
            model_identifier,
            inner,
        }))
    }
}

impl From<Status> for fmi2Status {
    fn from(s: Status) -> Self {
        match s {
            Status::Ok => fmi2Status_fmi2OK,
            Status::Discard => fmi2Status_fmi2Discard,
            Status::Error => fmi2Status_fmi2Error,
            Status::Fatal => fmi2Status_fmi2Fatal,
        }
    }
}

/// The handle behind `ptr` if it is a live handle of model `M`.
///
/// # Safety
/// `ptr` must be null or a pointer returned by this crate (for an instance or an FMU
/// state) that has not been freed; the tag check catches common misuse but cannot make
/// an arbitrary pointer safe.
unsafe fn handle<'a, M: Model, T: Tagged>(ptr: *mut std::ffi::c_void) -> Option<&'a mut Handle<T>> {
    let handle = (ptr as *mut Handle<T>).as_mut()?;
    // The identifier is a static of this library: its address tells the model.
    let ours = std::ptr::eq(handle.model_identifier, M::INTERFACE.model_identifier);
    (handle.tag == T::TAG && ours).then_some(handle)
}

/// Run `body` on the instance behind `c`, as the API function `function`, catching
/// panics.
///
/// # Safety
/// As for [`handle`].
unsafe fn call<M: Model, T>(
    c: fmi2Component,
    function: Function,
    name: &str,
    body: impl FnOnce(&mut Instance<M>) -> CallResult<T>,
) -> (fmi2Status, Option<T>) {
    let Some(h) = handle::<M, Instance<M>>(c) else {
        return (fmi2Status_fmi2Error, None);
    };
    let instance = &mut h.inner;
    instance.trace(|| name.to_string());
    match catch_unwind(AssertUnwindSafe(|| instance.call(function, name, body))) {
        Ok((status, value)) => (status.into(), value),
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            let status = instance.fatal(&format!("{name}: internal error: {what}"));
            (status.into(), None)
        }
    }
}

/// A slice from a C array, or an error naming the null argument.
///
/// # Safety
/// When `n > 0` and `ptr` is not null, `ptr` must point to `n` valid elements.
unsafe fn slice<'a, T>(ptr: *const T, n: usize, function: &str, what: &str) -> CallResult<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(CallError::Error(format!(
            "{function}: {what} is NULL but {n} elements were given"
        )))
    } else {
        Ok(std::slice::from_raw_parts(ptr, n))
    }
}

/// A mutable slice from a C array, or an error naming the null argument.
///
/// # Safety
/// When `n > 0` and `ptr` is not null, `ptr` must point to `n` writable elements.
unsafe fn slice_mut<'a, T>(
    ptr: *mut T,
    n: usize,
    function: &str,
    what: &str,
) -> CallResult<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(CallError::Error(format!(
            "{function}: {what} is NULL but {n} elements were given"
        )))
    } else {
        Ok(std::slice::from_raw_parts_mut(ptr, n))
    }
}

/// A reference to a C out-argument, or an error naming the null argument.
///
/// # Safety
/// A non-null `ptr` must be valid for writes.
unsafe fn out<'a, T>(ptr: *mut T, function: &str, what: &str) -> CallResult<&'a mut T> {
    ptr.as_mut()
        .ok_or_else(|| CallError::Error(format!("{function}: {what} is NULL")))
}

/// A string argument, or `None` for NULL.
///
/// # Safety
/// A non-null `s` must be a NUL-terminated string.
unsafe fn string<'a>(s: fmi2String) -> Option<std::borrow::Cow<'a, str>> {
    (!s.is_null()).then(|| CStr::from_ptr(s).to_string_lossy())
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
    let name = string(instance_name).unwrap_or_default().into_owned();
    let logger = Logger::new(
        callback,
        functions.componentEnvironment,
        &name,
        logging_on != 0,
    );
    let model_identifier = M::INTERFACE.model_identifier;
    let result = catch_unwind(AssertUnwindSafe(|| {
        let expected = M::INTERFACE.guid();
        let given = string(fmu_guid);
        if name.is_empty() {
            Err("fmi2Instantiate: instanceName must be a non-empty string".to_string())
        } else if fmu_type != fmi2Type_fmi2CoSimulation {
            Err(format!(
                "fmi2Instantiate: fmuType = {fmu_type} is not supported: {model_identifier} is a co-simulation FMU (fmi2CoSimulation = {fmi2Type_fmi2CoSimulation})"
            ))
        } else if given.as_deref() != Some(expected) {
            Err(format!(
                "fmi2Instantiate: fmuGUID = {} does not match {model_identifier}'s GUID {expected}: the modelDescription.xml belongs to another FMU or version",
                given.as_deref().unwrap_or("NULL")
            ))
        } else {
            Ok(expected.to_string())
        }
    }));
    match result {
        Ok(Ok(guid)) => Handle::boxed(
            model_identifier,
            Instance::<M>::new(logger, logging_on != 0, guid),
        ) as fmi2Component,
        Ok(Err(message)) => {
            logger.log(super::logging::ERROR, &message);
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
    if let Some(h) = handle::<M, Instance<M>>(c) {
        h.tag = FREED;
        drop(Box::from_raw(h as *mut Handle<Instance<M>>));
    }
}

/// Run a call that only returns a status.
///
/// # Safety
/// As for [`handle`].
unsafe fn status<M: Model>(
    c: fmi2Component,
    function: Function,
    name: &str,
    body: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> fmi2Status {
    call(c, function, name, body).0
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
        let names = slice(categories, n, NAME, "categories[]")?
            .iter()
            .map(|&s| string(s).map(|s| s.into_owned()))
            .collect::<Option<Vec<String>>>()
            .ok_or_else(|| CallError::Error(format!("{NAME}: a category name is NULL")))?;
        i.set_debug_logging(logging_on != 0, &names)
    })
}

/// fmi2SetupExperiment.
///
/// # Safety
/// As for [`handle`].
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let stop = (stop_time_defined != 0).then_some(stop_time);
    status::<M>(c, Function::SetupExperiment, "fmi2SetupExperiment", |i| {
        i.setup_experiment(start_time, stop)
    })
}

/// fmi2EnterInitializationMode.
///
/// # Safety
/// As for [`handle`].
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
/// As for [`handle`].
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    status::<M>(
        c,
        Function::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        |i| i.exit_initialization_mode(),
    )
}

/// fmi2Terminate.
///
/// # Safety
/// As for [`handle`].
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    status::<M>(c, Function::Terminate, "fmi2Terminate", |i| i.terminate())
}

/// fmi2Reset.
///
/// # Safety
/// As for [`handle`].
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    status::<M>(c, Function::Reset, "fmi2Reset", |i| i.reset())
}

/// fmi2GetReal / fmi2GetInteger / fmi2GetBoolean, writing through `write`.
///
/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
unsafe fn get<M: Model, T>(
    c: fmi2Component,
    name: &str,
    base: BaseType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut T,
    convert: impl Fn(Value) -> T,
) -> fmi2Status {
    status::<M>(c, Function::GetValues, name, |i| {
        let vrs = slice(vr, n, name, "vr[]")?;
        let out = slice_mut(value, n, name, "value[]")?;
        let values = i.get(name, base, vrs)?;
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            *slot = convert(values.get(vr));
        }
        Ok(())
    })
}

/// fmi2SetReal / fmi2SetInteger / fmi2SetBoolean, reading through `convert`.
///
/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
unsafe fn set<M: Model, T: Copy>(
    c: fmi2Component,
    name: &str,
    base: BaseType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
    convert: impl Fn(T) -> Value,
) -> fmi2Status {
    status::<M>(c, Function::SetValues, name, |i| {
        let vrs = slice(vr, n, name, "vr[]")?;
        let values = slice(value, n, name, "value[]")?;
        i.set(name, base, vrs, |k| convert(values[k]))
    })
}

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
    get::<M, _>(c, "fmi2GetReal", BaseType::Real, vr, n, value, as_real)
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
    get::<M, _>(
        c,
        "fmi2GetInteger",
        BaseType::Integer,
        vr,
        n,
        value,
        as_integer,
    )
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
        BaseType::Boolean,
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
    set::<M, _>(c, "fmi2SetReal", BaseType::Real, vr, n, value, Value::Real)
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
    set::<M, _>(
        c,
        "fmi2SetInteger",
        BaseType::Integer,
        vr,
        n,
        value,
        Value::Integer,
    )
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
    set::<M, _>(c, "fmi2SetBoolean", BaseType::Boolean, vr, n, value, |b| {
        Value::Boolean(b != 0)
    })
}

/// fmi2GetString and fmi2SetString: these FMUs have no String variables.
///
/// # Safety
/// As for [`handle`].
pub unsafe fn no_strings<M: Model>(
    c: fmi2Component,
    function: Function,
    name: &str,
    n: usize,
) -> fmi2Status {
    status::<M>(c, function, name, |_| {
        if n == 0 {
            Ok(())
        } else {
            Err(CallError::Error(format!(
                "{name}: {} has no String variables",
                M::INTERFACE.model_identifier
            )))
        }
    })
}

/// A function the FMU does not provide (declared so in the model description).
///
/// # Safety
/// As for [`handle`].
pub unsafe fn not_provided<M: Model>(
    c: fmi2Component,
    function: Function,
    name: &str,
    why: &str,
) -> fmi2Status {
    status::<M>(c, function, name, |_| {
        Err(CallError::Error(format!("{name}: {why}")))
    })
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

/// fmi2DoStep.
///
/// # Safety
/// As for [`handle`].
pub unsafe fn do_step<M: Model>(c: fmi2Component, t: fmi2Real, h: fmi2Real) -> fmi2Status {
    status::<M>(c, Function::DoStep, "fmi2DoStep", |i| i.do_step(t, h))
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
    let (status, _) = call::<M, ()>(c, Function::GetStatus, name, |i| {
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
    status
}

/// fmi2GetFMUstate: a new state, or the given one overwritten.
///
/// # Safety
/// `state` must be valid for reads and writes; `*state` null or a state of this model.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const NAME: &str = "fmi2GetFMUstate";
    status::<M>(c, Function::FmuState, NAME, |i| {
        let slot = out(state, NAME, "FMUstate")?;
        let snapshot = i.snapshot();
        store_state::<M>(slot, snapshot, NAME)
    })
}

/// Put `snapshot` into `*slot`: overwrite the state there or allocate a new one.
///
/// # Safety
/// `*slot` must be null or a state of this crate.
unsafe fn store_state<M: Model>(
    slot: &mut fmi2FMUstate,
    snapshot: Snapshot<M>,
    name: &str,
) -> CallResult {
    if slot.is_null() {
        *slot = Handle::boxed(M::INTERFACE.model_identifier, snapshot) as fmi2FMUstate;
        return Ok(());
    }
    let existing = handle::<M, Snapshot<M>>(*slot).ok_or_else(|| not_a_state(name))?;
    existing.inner = snapshot;
    Ok(())
}

fn not_a_state(name: &str) -> CallError {
    CallError::Error(format!(
        "{name}: FMUstate is not a live FMU state of this FMU"
    ))
}

/// fmi2SetFMUstate.
///
/// # Safety
/// `state` must be null or a state of this model.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    const NAME: &str = "fmi2SetFMUstate";
    status::<M>(c, Function::FmuState, NAME, |i| {
        let snapshot = handle::<M, Snapshot<M>>(state).ok_or_else(|| not_a_state(NAME))?;
        i.restore(&snapshot.inner);
        Ok(())
    })
}

/// fmi2FreeFMUstate: frees `*state` and sets it to NULL (a NULL state is a no-op).
///
/// # Safety
/// `state` must be valid for reads and writes; `*state` null or a state of this model.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const NAME: &str = "fmi2FreeFMUstate";
    status::<M>(c, Function::FmuState, NAME, |_| {
        let slot = out(state, NAME, "FMUstate")?;
        if slot.is_null() {
            return Ok(());
        }
        let h = handle::<M, Snapshot<M>>(*slot).ok_or_else(|| not_a_state(NAME))?;
        h.tag = FREED;
        drop(Box::from_raw(h as *mut Handle<Snapshot<M>>));
        *slot = std::ptr::null_mut();
        Ok(())
    })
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
    status::<M>(c, Function::FmuState, NAME, |i| {
        let size = out(size, NAME, "size")?;
        let snapshot = handle::<M, Snapshot<M>>(state).ok_or_else(|| not_a_state(NAME))?;
        *size = i.serialize(&snapshot.inner).len();
        Ok(())
    })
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
    const NAME: &str = "fmi2SerializeFMUstate";
    status::<M>(c, Function::FmuState, NAME, |i| {
        let snapshot = handle::<M, Snapshot<M>>(state).ok_or_else(|| not_a_state(NAME))?;
        let data = i.serialize(&snapshot.inner);
        if data.len() != size {
            return Err(CallError::Error(format!(
                "{NAME}: size = {size} does not match the serialized size {} (ask fmi2SerializedFMUstateSize)",
                data.len()
            )));
        }
        let out = slice_mut(bytes as *mut u8, size, NAME, "serializedState[]")?;
        out.copy_from_slice(&data);
        Ok(())
    })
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
    status::<M>(c, Function::FmuState, NAME, |i| {
        let slot = out(state, NAME, "FMUstate")?;
        let data = slice(bytes as *const u8, size, NAME, "serializedState[]")?;
        let snapshot = i
            .deserialize(data)
            .map_err(|e| CallError::Error(format!("{NAME}: {e}")))?;
        store_state::<M>(slot, snapshot, NAME)
    })
}
