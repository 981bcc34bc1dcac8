//! What both C APIs do alike with raw pointers: instance and FMU-state handles with tags,
//! running a call on an instance with the state-machine check and `catch_unwind`, C
//! arrays and out-arguments, value access, and the FMU-state functions.
//!
//! `fmi2Component`/`fmi3Instance` and `fmi2FMUstate`/`fmi3FMUState` are all `void*`, value
//! references are `unsigned int`/`uint32_t`: the API layers ([`crate::fmi2::ffi`],
//! [`crate::fmi3::ffi`]) pass them straight through, with their function names and their
//! table's [`Mask`] for each call, and map the returned [`Status`] to their own type.

use super::instance::{CallError, CallResult, Instance, Snapshot, Status};
use super::interface::{BaseType, ValueReference};
use super::model::Model;
use super::state_machine::Mask;
use super::values::{Value, Values};
use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Tags at the start of every instance and FMU state of this crate, to refuse pointers
/// that are an instance where a state is expected (or the other way round), or of another
/// model, before using them. A freed handle gets the tag FREED, which catches some
/// double frees while the memory is not reused; nothing can make every stale pointer
/// safe.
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

/// What every handle starts with: read on its own, through a raw pointer, before the
/// pointer is taken for a handle of one kind, so that an instance passed as a state (or
/// the other way round) is refused without a reference of the wrong size ever existing.
#[repr(C)]
#[derive(Clone, Copy)]
struct Header {
    tag: u64,
    model_identifier: &'static str,
}

#[repr(C)]
struct Handle<T> {
    header: Header,
    inner: T,
}

impl<T: Tagged> Handle<T> {
    fn boxed(model_identifier: &'static str, inner: T) -> *mut c_void {
        let header = Header {
            tag: T::TAG,
            model_identifier,
        };
        Box::into_raw(Box::new(Self { header, inner })) as *mut c_void
    }
}

/// The handle behind `ptr` if it is a live handle of model `M`.
///
/// # Safety
/// `ptr` must be null or a pointer returned by this crate (for an instance or an FMU
/// state) that has not been freed; the tag check catches common misuse but cannot make
/// an arbitrary pointer safe.
unsafe fn handle<'a, M: Model, T: Tagged>(ptr: *mut c_void) -> Option<&'a mut Handle<T>> {
    if ptr.is_null() {
        return None;
    }
    // Every handle of this crate begins with a Header, whatever it holds.
    let header = std::ptr::read(ptr as *const Header);
    // The identifier is a static of this library: its address tells the model.
    let ours = std::ptr::eq(header.model_identifier, M::INTERFACE.model_identifier);
    (header.tag == T::TAG && ours).then(|| &mut *(ptr as *mut Handle<T>))
}

/// A new instance handle for the master.
pub fn new_instance<M: Model>(instance: Instance<M>) -> *mut c_void {
    Handle::boxed(M::INTERFACE.model_identifier, instance)
}

/// Free the instance behind `c` (nothing for NULL or a pointer that is not one).
///
/// # Safety
/// `c` must be null or an instance of this model that has not been freed.
pub unsafe fn free_instance<M: Model>(c: *mut c_void) {
    if let Some(h) = handle::<M, Instance<M>>(c) {
        h.header.tag = FREED;
        drop(Box::from_raw(h as *mut Handle<Instance<M>>));
    }
}

/// Run `body` on the instance behind `c` as the API function `name`, legal in the
/// states `allowed`, catching panics. A pointer that is no instance of `M` gets Error.
///
/// # Safety
/// As for [`handle`].
#[inline]
pub unsafe fn call<M: Model, T>(
    c: *mut c_void,
    allowed: Mask,
    name: &str,
    body: impl FnOnce(&mut Instance<M>) -> CallResult<T>,
) -> (Status, Option<T>) {
    let Some(h) = handle::<M, Instance<M>>(c) else {
        return (Status::Error, None);
    };
    let instance = &mut h.inner;
    instance.trace(|| name.to_string());
    match catch_unwind(AssertUnwindSafe(|| instance.call(allowed, name, body))) {
        Ok(outcome) => outcome,
        Err(panic) => (panicked(instance, name, panic.as_ref()), None),
    }
}

/// A panic caught in the API function `name`: the instance becomes fatal, with the
/// panic's message.
#[cold]
#[inline(never)]
fn panicked<M: Model>(
    instance: &mut Instance<M>,
    name: &str,
    panic: &(dyn std::any::Any + Send),
) -> Status {
    let what = panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_default();
    instance.fatal(&format!("{name}: internal error: {what}"))
}

/// [`call`] for a function that only returns a status.
///
/// # Safety
/// As for [`handle`].
#[inline]
pub unsafe fn status<M: Model>(
    c: *mut c_void,
    allowed: Mask,
    name: &str,
    body: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> Status {
    call(c, allowed, name, body).0
}

/// A slice from a C array, or an error naming the null argument.
///
/// # Safety
/// When `n > 0` and `ptr` is not null, `ptr` must point to `n` valid elements.
#[inline]
pub unsafe fn slice<'a, T>(
    ptr: *const T,
    n: usize,
    function: &str,
    what: &str,
) -> CallResult<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(null_array(function, what, n))
    } else {
        Ok(std::slice::from_raw_parts(ptr, n))
    }
}

/// The error of a NULL array of `n` elements.
#[cold]
#[inline(never)]
fn null_array(function: &str, what: &str, n: usize) -> CallError {
    CallError::Error(format!(
        "{function}: {what} is NULL but {n} elements were given"
    ))
}

/// A mutable slice from a C array, or an error naming the null argument.
///
/// # Safety
/// When `n > 0` and `ptr` is not null, `ptr` must point to `n` writable elements.
#[inline]
pub unsafe fn slice_mut<'a, T>(
    ptr: *mut T,
    n: usize,
    function: &str,
    what: &str,
) -> CallResult<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(null_array(function, what, n))
    } else {
        Ok(std::slice::from_raw_parts_mut(ptr, n))
    }
}

/// A reference to a C out-argument, or an error naming the null argument.
///
/// # Safety
/// A non-null `ptr` must be valid for writes.
pub unsafe fn out<'a, T>(ptr: *mut T, function: &str, what: &str) -> CallResult<&'a mut T> {
    ptr.as_mut()
        .ok_or_else(|| CallError::Error(format!("{function}: {what} is NULL")))
}

/// A string argument, or `None` for NULL.
///
/// # Safety
/// A non-null `s` must be a NUL-terminated string.
pub unsafe fn string<'a>(s: *const c_char) -> Option<std::borrow::Cow<'a, str>> {
    (!s.is_null()).then(|| CStr::from_ptr(s).to_string_lossy())
}

/// The category names of a SetDebugLogging call.
///
/// # Safety
/// `categories` must point to `n` strings when `n > 0`.
pub unsafe fn category_names(
    categories: *const *const c_char,
    n: usize,
    name: &str,
) -> CallResult<Vec<String>> {
    slice(categories, n, name, "categories[]")?
        .iter()
        .map(|&s| string(s).map(|s| s.into_owned()))
        .collect::<Option<Vec<String>>>()
        .ok_or_else(|| CallError::Error(format!("{name}: a category name is NULL")))
}

/// A Get function of one C type: check `vr` against the `accepted` variable types, then
/// write each value through `convert`.
///
/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
#[allow(clippy::too_many_arguments)]
#[inline]
pub unsafe fn get_values<M: Model, T>(
    c: *mut c_void,
    allowed: Mask,
    name: &str,
    accepted: &[BaseType],
    vr: *const ValueReference,
    n: usize,
    value: *mut T,
    convert: impl Fn(&Values, ValueReference) -> T,
) -> Status {
    status::<M>(c, allowed, name, |i| {
        let vrs = slice(vr, n, name, "vr[]")?;
        let out = slice_mut(value, n, name, "value[]")?;
        let values = i.get(name, accepted, vrs)?;
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            *slot = convert(values, vr);
        }
        Ok(())
    })
}

/// A Set function of one C type: check every value first, then store them all.
///
/// # Safety
/// `vr` and `value` must point to `n` elements when `n > 0`.
#[allow(clippy::too_many_arguments)]
#[inline]
pub unsafe fn set_values<M: Model, T: Copy>(
    c: *mut c_void,
    allowed: Mask,
    name: &str,
    accepted: &[BaseType],
    vr: *const ValueReference,
    n: usize,
    value: *const T,
    convert: impl Fn(T) -> Value,
) -> Status {
    status::<M>(c, allowed, name, |i| {
        let vrs = slice(vr, n, name, "vr[]")?;
        let values = slice(value, n, name, "value[]")?;
        i.set(name, accepted, vrs, |k| convert(values[k]))
    })
}

/// Get/Set of a type these FMUs have no variables of: fine for none, Error otherwise.
///
/// # Safety
/// As for [`handle`].
pub unsafe fn no_variables<M: Model>(
    c: *mut c_void,
    allowed: Mask,
    name: &str,
    kind: &str,
    n: usize,
) -> Status {
    status::<M>(c, allowed, name, |_| {
        if n == 0 {
            Ok(())
        } else {
            Err(CallError::Error(format!(
                "{name}: {} has no {kind} variables",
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
    c: *mut c_void,
    allowed: Mask,
    name: &str,
    why: &str,
) -> Status {
    status::<M>(c, allowed, name, |_| {
        Err(CallError::Error(format!("{name}: {why}")))
    })
}

/// GetFMUState: a new state, or the given one overwritten.
///
/// # Safety
/// `state` must be valid for reads and writes; `*state` null or a state of this model.
pub unsafe fn get_fmu_state<M: Model>(
    c: *mut c_void,
    allowed: Mask,
    name: &str,
    state: *mut *mut c_void,
) -> Status {
    status::<M>(c, allowed, name, |i| {
        let slot = out(state, name, "FMUstate")?;
        store_state::<M>(slot, i.snapshot(), name)
    })
}

/// Put `snapshot` into `*slot`: overwrite the state there or allocate a new one.
///
/// # Safety
/// `*slot` must be null or a state of this crate.
unsafe fn store_state<M: Model>(
    slot: &mut *mut c_void,
    snapshot: Snapshot<M>,
    name: &str,
) -> CallResult {
    if slot.is_null() {
        *slot = Handle::boxed(M::INTERFACE.model_identifier, snapshot);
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

/// SetFMUState.
///
/// # Safety
/// `state` must be null or a state of this model.
pub unsafe fn set_fmu_state<M: Model>(
    c: *mut c_void,
    allowed: Mask,
    name: &str,
    state: *mut c_void,
) -> Status {
    status::<M>(c, allowed, name, |i| {
        let snapshot = handle::<M, Snapshot<M>>(state).ok_or_else(|| not_a_state(name))?;
        i.restore(name, &snapshot.inner)
    })
}

/// FreeFMUState: frees `*state` and sets it to NULL (a NULL state is a no-op).
///
/// # Safety
/// `state` must be valid for reads and writes; `*state` null or a state of this model.
pub unsafe fn free_fmu_state<M: Model>(
    c: *mut c_void,
    allowed: Mask,
    name: &str,
    state: *mut *mut c_void,
) -> Status {
    status::<M>(c, allowed, name, |_| {
        let slot = out(state, name, "FMUstate")?;
        if slot.is_null() {
            return Ok(());
        }
        let h = handle::<M, Snapshot<M>>(*slot).ok_or_else(|| not_a_state(name))?;
        h.header.tag = FREED;
        drop(Box::from_raw(h as *mut Handle<Snapshot<M>>));
        *slot = std::ptr::null_mut();
        Ok(())
    })
}

/// SerializedFMUStateSize.
///
/// # Safety
/// `state` must be a state of this model; `size` valid for writes.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: *mut c_void,
    allowed: Mask,
    name: &str,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    status::<M>(c, allowed, name, |i| {
        let size = out(size, name, "size")?;
        let snapshot = handle::<M, Snapshot<M>>(state).ok_or_else(|| not_a_state(name))?;
        *size = i.serialize(&snapshot.inner).len();
        Ok(())
    })
}

/// SerializeFMUState: `size` must equal what `size_function` answered.
///
/// # Safety
/// `state` must be a state of this model; `bytes` must point to `size` writable bytes.
#[allow(clippy::too_many_arguments)]
pub unsafe fn serialize_fmu_state<M: Model>(
    c: *mut c_void,
    allowed: Mask,
    name: &str,
    size_function: &str,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Status {
    status::<M>(c, allowed, name, |i| {
        let snapshot = handle::<M, Snapshot<M>>(state).ok_or_else(|| not_a_state(name))?;
        let data = i.serialize(&snapshot.inner);
        if data.len() != size {
            return Err(CallError::Error(format!(
                "{name}: size = {size} does not match the serialized size {} (ask {size_function})",
                data.len()
            )));
        }
        let out = slice_mut(bytes, size, name, "serializedState[]")?;
        out.copy_from_slice(&data);
        Ok(())
    })
}

/// DeserializeFMUState: refuses bytes that are not a state of this model.
///
/// # Safety
/// `bytes` must point to `size` readable bytes; `state` valid for reads and writes and
/// `*state` null or a state of this model.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: *mut c_void,
    allowed: Mask,
    name: &str,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    status::<M>(c, allowed, name, |i| {
        let slot = out(state, name, "FMUstate")?;
        let data = slice(bytes, size, name, "serializedState[]")?;
        let snapshot = i
            .deserialize(data)
            .map_err(|e| CallError::Error(format!("{name}: {e}")))?;
        store_state::<M>(slot, snapshot, name)
    })
}
