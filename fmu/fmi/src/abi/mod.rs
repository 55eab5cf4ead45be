//! The C ABI: generic bodies of every `fmi2*` and `fmi3*` function.
//!
//! [`crate::export_fmu!`] emits `#[no_mangle] extern "C"` wrappers that forward to the functions
//! in [`fmi2`] and [`fmi3`] with the model type filled in. This module holds what both versions
//! share: the entry wrapper `entry` (NULL and tag check, `catch_unwind`, status mapping) and the
//! get/set and FMU-state bodies.

pub mod fmi2;
pub mod fmi3;

use std::ffi::{CStr, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::instance::{INSTANCE_MAGIC, Instance, check_f64, check_i32};
use crate::model::{Model, ModelError};
use crate::snapshot::{SNAPSHOT_MAGIC, SnapshotHandle};
use crate::state_machine::{Call, FmiState};
use crate::status::Status;
use crate::variable::{ValueReference, Variable, VariableType};

/// The instance behind a component pointer, if the pointer is non-NULL and carries the tag.
///
/// # Safety
/// `instance` must be NULL or a pointer returned by this library's instantiate and not yet freed.
pub(crate) unsafe fn instance_mut<'a, M: Model>(
    instance: *mut c_void,
) -> Option<&'a mut Instance<M>> {
    // SAFETY: per the contract above; the tag rejects most stale or foreign pointers.
    let instance = unsafe { (instance as *mut Instance<M>).as_mut()? };
    (instance.magic == INSTANCE_MAGIC).then_some(instance)
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_owned())
}

/// Run `body` for the instance behind `instance`: NULL/tag check, state-table check for `call`,
/// `catch_unwind` (a panic logs and makes the instance Fatal), status to C value.
///
/// # Safety
/// As [`instance_mut`].
pub(crate) unsafe fn entry<M: Model>(
    instance: *mut c_void,
    function: &'static str,
    call: Option<Call>,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> c_int {
    // SAFETY: forwarded contract.
    let Some(this) = (unsafe { instance_mut::<M>(instance) }) else {
        return Status::Error.code();
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        if let Some(call) = call
            && let Err(status) = this.check(function, call)
        {
            return status;
        }
        body(this)
    }));
    match result {
        Ok(status) => status.code(),
        Err(payload) => {
            let text = panic_text(payload.as_ref());
            // SAFETY: the instance is still allocated; the panicking borrow has ended.
            if let Some(this) = unsafe { instance_mut::<M>(instance) } {
                this.state = FmiState::Fatal;
                let _ = catch_unwind(AssertUnwindSafe(|| {
                    this.fail(
                        Status::Fatal,
                        function,
                        format!("internal error (panic): {text}"),
                    )
                }));
            }
            Status::Fatal.code()
        }
    }
}

/// Catch a panic in a function that has no instance yet (instantiate).
pub(crate) fn guard_pointer(body: impl FnOnce() -> *mut c_void) -> *mut c_void {
    catch_unwind(AssertUnwindSafe(body)).unwrap_or(std::ptr::null_mut())
}

/// A slice from a C array, `None` if the pointer is NULL while `len > 0`.
///
/// # Safety
/// A non-NULL `data` must point to `len` readable elements.
pub(crate) unsafe fn slice<'a, T>(data: *const T, len: usize) -> Option<&'a [T]> {
    if len == 0 {
        return Some(&[]);
    }
    // SAFETY: per the contract.
    (!data.is_null()).then(|| unsafe { std::slice::from_raw_parts(data, len) })
}

/// A mutable slice from a C array, `None` if the pointer is NULL while `len > 0`.
///
/// # Safety
/// A non-NULL `data` must point to `len` writable elements.
pub(crate) unsafe fn slice_mut<'a, T>(data: *mut T, len: usize) -> Option<&'a mut [T]> {
    if len == 0 {
        return Some(&mut []);
    }
    // SAFETY: per the contract.
    (!data.is_null()).then(|| unsafe { std::slice::from_raw_parts_mut(data, len) })
}

/// Owned text from a C string (lossy UTF-8), `None` for NULL.
///
/// # Safety
/// A non-NULL `text` must be NUL-terminated.
pub(crate) unsafe fn text(text: *const c_char) -> Option<String> {
    // SAFETY: per the contract.
    (!text.is_null()).then(|| {
        unsafe { CStr::from_ptr(text) }
            .to_string_lossy()
            .into_owned()
    })
}

fn null_argument(this: &Instance<impl Model>, function: &str, what: &str) -> Status {
    this.fail(Status::Error, function, format!("{what} is NULL"))
}

/// What the typed Get/Set bodies need of one FMI value type, in its C type `C`.
pub(crate) struct Typed<M, C> {
    /// The variables' type.
    ty: VariableType,
    /// The value of value reference 0 (time) at a time, for the types that have it.
    time_value: fn(f64) -> Option<C>,
    /// The model's value of one variable, in `C`.
    read: fn(&M, ValueReference) -> Result<C, ModelError>,
    /// Why a value cannot be set (range, finiteness).
    check_value: fn(&Variable, C) -> Result<(), String>,
    /// Sets one variable of the model from `C`.
    write: fn(&mut M, ValueReference, C) -> Result<(), ModelError>,
}

fn any_value<C>(_: &Variable, _: C) -> Result<(), String> {
    Ok(())
}

impl<M: Model> Typed<M, f64> {
    /// Float64 (FMI 2 Real): time at value reference 0; finite and in range.
    pub(crate) const FLOAT64: Self = Self {
        ty: VariableType::Float64,
        time_value: Some,
        read: M::get_f64,
        check_value: check_f64,
        write: M::set_f64,
    };
}

impl<M: Model> Typed<M, i32> {
    /// Int32 (FMI 2 Integer): in range.
    pub(crate) const INT32: Self = Self {
        ty: VariableType::Int32,
        time_value: |_| None,
        read: M::get_i32,
        check_value: check_i32,
        write: M::set_i32,
    };

    /// FMI 2 Boolean (C `int`: 0 is false, anything else true; written as 1 / 0).
    pub(crate) const FMI2_BOOLEAN: Self = Self {
        ty: VariableType::Boolean,
        time_value: |_| None,
        read: |m, vr| m.get_bool(vr).map(c_int::from),
        check_value: any_value,
        write: |m, vr, v| m.set_bool(vr, v != 0),
    };
}

impl<M: Model> Typed<M, u8> {
    /// FMI 3 Boolean (C `bool`, read as bytes so that no byte is an invalid Rust `bool`: any
    /// non-zero byte is true; written as 1 / 0).
    pub(crate) const FMI3_BOOLEAN: Self = Self {
        ty: VariableType::Boolean,
        time_value: |_| None,
        read: |m, vr| m.get_bool(vr).map(u8::from),
        check_value: any_value,
        write: |m, vr, v| m.set_bool(vr, v != 0),
    };
}

/// Body of every typed Get (`GetReal`/`GetFloat64`, `GetInteger`/`GetInt32`, `GetBoolean`):
/// the arrays checked, then each variable read as `typed` says.
///
/// # Safety
/// C-array contract of [`slice`] for `vrs` and `values` (length `n`).
pub(crate) unsafe fn get_values<M: Model, C>(
    c: *mut c_void,
    function: &'static str,
    vrs: *const ValueReference,
    n: usize,
    values: *mut C,
    typed: &Typed<M, C>,
) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        entry::<M>(c, function, Some(Call::GetValues), |this| {
            let (Some(vrs), Some(values)) = (slice(vrs, n), slice_mut(values, n)) else {
                return null_argument(this, function, "valueReferences or values");
            };
            this.get_values(
                function,
                typed.ty,
                vrs,
                values,
                typed.time_value,
                typed.read,
            )
        })
    }
}

/// Body of every typed Set (`SetReal`/`SetFloat64`, `SetInteger`/`SetInt32`, `SetBoolean`):
/// the arrays checked, then each value checked and written as `typed` says.
///
/// # Safety
/// As [`get_values`].
pub(crate) unsafe fn set_values<M: Model, C: Copy>(
    c: *mut c_void,
    function: &'static str,
    vrs: *const ValueReference,
    n: usize,
    values: *const C,
    typed: &Typed<M, C>,
) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        entry::<M>(c, function, Some(Call::SetValues), |this| {
            let (Some(vrs), Some(values)) = (slice(vrs, n), slice(values, n)) else {
                return null_argument(this, function, "valueReferences or values");
            };
            this.set_values(
                function,
                typed.ty,
                vrs,
                values,
                typed.check_value,
                typed.write,
            )
        })
    }
}

/// Body of `GetString`: the pointers stay valid until the next `GetString` on this instance.
///
/// # Safety
/// As [`get_f64`].
pub(crate) unsafe fn get_string<M: Model>(
    c: *mut c_void,
    function: &'static str,
    vrs: *const ValueReference,
    n: usize,
    values: *mut *const c_char,
) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        entry::<M>(c, function, Some(Call::GetValues), |this| {
            let (Some(vrs), Some(values)) = (slice(vrs, n), slice_mut(values, n)) else {
                return null_argument(this, function, "valueReferences or values");
            };
            let mut texts = vec![String::new(); n];
            let status = this.get_values(
                function,
                VariableType::String,
                vrs,
                &mut texts,
                |_| None,
                |m, vr| m.get_string(vr),
            );
            if status == Status::Ok {
                this.string_buffer = texts.iter().map(|t| crate::logger::c_string(t)).collect();
                for (slot, text) in values.iter_mut().zip(&this.string_buffer) {
                    *slot = text.as_ptr();
                }
            }
            status
        })
    }
}

/// Body of `SetString`.
///
/// # Safety
/// As [`get_f64`]; every non-NULL string NUL-terminated.
pub(crate) unsafe fn set_string<M: Model>(
    c: *mut c_void,
    function: &'static str,
    vrs: *const ValueReference,
    n: usize,
    values: *const *const c_char,
) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        entry::<M>(c, function, Some(Call::SetValues), |this| {
            let (Some(vrs), Some(values)) = (slice(vrs, n), slice(values, n)) else {
                return null_argument(this, function, "valueReferences or values");
            };
            let mut texts = Vec::with_capacity(n);
            for &value in values {
                if value.is_null() {
                    return null_argument(this, function, "a string value");
                }
                match CStr::from_ptr(value).to_str() {
                    Ok(text) => texts.push(text),
                    Err(_) => {
                        return this.fail(Status::Error, function, "string value is not UTF-8");
                    }
                }
            }
            this.set_values(
                function,
                VariableType::String,
                vrs,
                &texts,
                |_, _| Ok(()),
                |m, vr, v| m.set_string(vr, v),
            )
        })
    }
}

/// The snapshot behind an FMU-state handle, if non-NULL and tagged.
///
/// # Safety
/// `state` must be NULL or a handle made by this library for model `M` and not yet freed.
unsafe fn snapshot_mut<'a, M: Model>(
    state: *mut c_void,
) -> Option<&'a mut SnapshotHandle<M::State>> {
    // SAFETY: per the contract.
    let handle = unsafe { (state as *mut SnapshotHandle<M::State>).as_mut()? };
    (handle.magic == SNAPSHOT_MAGIC).then_some(handle)
}

/// Body of `GetFMUState`: allocate a snapshot, or overwrite the one `*state` points to.
///
/// # Safety
/// `state` NULL or writable; `*state` NULL or a live handle of this model.
pub(crate) unsafe fn get_fmu_state<M: Model>(
    c: *mut c_void,
    function: &'static str,
    state: *mut *mut c_void,
) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        entry::<M>(c, function, Some(Call::ReadFmuState), |this| {
            let Some(slot) = state.as_mut() else {
                return null_argument(this, function, "FMUState");
            };
            let snapshot = this.snapshot();
            if slot.is_null() {
                let handle = Box::new(SnapshotHandle {
                    magic: SNAPSHOT_MAGIC,
                    snapshot,
                });
                *slot = Box::into_raw(handle) as *mut c_void;
            } else if let Some(handle) = snapshot_mut::<M>(*slot) {
                handle.snapshot = snapshot;
            } else {
                return this.fail(
                    Status::Error,
                    function,
                    "FMUState is not a state of this FMU",
                );
            }
            Status::Ok
        })
    }
}

/// Body of `SetFMUState`.
///
/// # Safety
/// `state` NULL or a live handle of this model.
pub(crate) unsafe fn set_fmu_state<M: Model>(
    c: *mut c_void,
    function: &'static str,
    state: *mut c_void,
) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        entry::<M>(c, function, Some(Call::WriteFmuState), |this| {
            if state.is_null() {
                return null_argument(this, function, "FMUState");
            }
            match snapshot_mut::<M>(state) {
                Some(handle) => {
                    let snapshot = handle.snapshot.clone();
                    this.restore(function, &snapshot)
                }
                None => this.fail(
                    Status::Error,
                    function,
                    "FMUState is not a state of this FMU",
                ),
            }
        })
    }
}

/// Body of `FreeFMUState`; NULL handles are a no-op.
///
/// # Safety
/// `state` NULL or writable; `*state` NULL or a live handle of this model.
pub(crate) unsafe fn free_fmu_state<M: Model>(
    c: *mut c_void,
    function: &'static str,
    state: *mut *mut c_void,
) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        entry::<M>(c, function, Some(Call::ReadFmuState), |this| {
            let Some(slot) = state.as_mut() else {
                return Status::Ok;
            };
            if slot.is_null() {
                return Status::Ok;
            }
            match snapshot_mut::<M>(*slot) {
                Some(handle) => {
                    handle.magic = 0;
                    drop(Box::from_raw(handle as *mut SnapshotHandle<M::State>));
                    *slot = std::ptr::null_mut();
                    Status::Ok
                }
                None => this.fail(
                    Status::Error,
                    function,
                    "FMUState is not a state of this FMU",
                ),
            }
        })
    }
}

/// Serialised bytes of a handle's snapshot (logs on failure).
unsafe fn serialized<M: Model>(
    this: &Instance<M>,
    function: &str,
    state: *mut c_void,
) -> Result<Vec<u8>, Status> {
    // SAFETY: forwarded from the callers' contracts.
    let Some(handle) = (unsafe { snapshot_mut::<M>(state) }) else {
        return Err(this.fail(
            Status::Error,
            function,
            "FMUState is NULL or not a state of this FMU",
        ));
    };
    handle.snapshot.to_bytes().map_err(|error| {
        this.fail(
            Status::Error,
            function,
            format!("cannot serialize: {error}"),
        )
    })
}

/// Body of `SerializedFMUStateSize`.
///
/// # Safety
/// `size` NULL or writable; `state` NULL or a live handle of this model.
pub(crate) unsafe fn serialized_fmu_state_size<M: Model>(
    c: *mut c_void,
    function: &'static str,
    state: *mut c_void,
    size: *mut usize,
) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        entry::<M>(c, function, Some(Call::ReadFmuState), |this| {
            let Some(size) = size.as_mut() else {
                return null_argument(this, function, "size");
            };
            match serialized(this, function, state) {
                Ok(bytes) => {
                    *size = bytes.len();
                    Status::Ok
                }
                Err(status) => status,
            }
        })
    }
}

/// Body of `SerializeFMUState`.
///
/// # Safety
/// `bytes` NULL or `size` writable bytes; `state` NULL or a live handle of this model.
pub(crate) unsafe fn serialize_fmu_state<M: Model>(
    c: *mut c_void,
    function: &'static str,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        entry::<M>(c, function, Some(Call::ReadFmuState), |this| {
            let data = match serialized(this, function, state) {
                Ok(data) => data,
                Err(status) => return status,
            };
            if data.len() > size {
                return this.fail(
                    Status::Error,
                    function,
                    format!(
                        "buffer of {size} bytes is smaller than the state ({} bytes)",
                        data.len()
                    ),
                );
            }
            let Some(out) = slice_mut(bytes, data.len()) else {
                return null_argument(this, function, "serializedState");
            };
            out.copy_from_slice(&data);
            Status::Ok
        })
    }
}

/// Body of `DeserializeFMUState`: a new handle (or overwrite `*state` if it is one).
///
/// # Safety
/// `bytes` NULL or `size` readable bytes; `state` NULL or writable, `*state` NULL or a live handle.
pub(crate) unsafe fn deserialize_fmu_state<M: Model>(
    c: *mut c_void,
    function: &'static str,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        entry::<M>(c, function, Some(Call::WriteFmuState), |this| {
            let (Some(data), Some(slot)) = (slice(bytes, size), state.as_mut()) else {
                return null_argument(this, function, "serializedState or FMUState");
            };
            let snapshot = match this.deserialize(function, data) {
                Ok(snapshot) => snapshot,
                Err(status) => return status,
            };
            if let Some(handle) = snapshot_mut::<M>(*slot) {
                handle.snapshot = snapshot;
            } else {
                let handle = Box::new(SnapshotHandle {
                    magic: SNAPSHOT_MAGIC,
                    snapshot,
                });
                *slot = Box::into_raw(handle) as *mut c_void;
            }
            Status::Ok
        })
    }
}

/// Body of every function that has no meaning for this FMU: Error and one log line.
///
/// # Safety
/// `c` must be NULL or a live instance of this library.
pub unsafe fn unsupported<M: Model>(c: *mut c_void, function: &'static str, why: &str) -> c_int {
    // SAFETY: forwarded.
    unsafe {
        entry::<M>(c, function, None, |this| {
            this.fail(Status::Error, function, format!("not supported: {why}"))
        })
    }
}

/// Free an instance (NULL is a no-op).
///
/// # Safety
/// As [`instance_mut`]; the pointer is dangling afterwards.
pub(crate) unsafe fn free_instance<M: Model>(c: *mut c_void) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: forwarded.
        if let Some(this) = unsafe { instance_mut::<M>(c) } {
            this.magic = 0;
            // SAFETY: allocated by instantiate as a Box<Instance<M>>.
            drop(unsafe { Box::from_raw(this as *mut Instance<M>) });
        }
    }));
}
