//! FMI 2.0 co-simulation: the function table (crate `fmi-api`, shared with the workspace
//! tests) and the host callbacks.
//!
//! The FMI 2 logger is C-variadic (`const char* message, ...`); the callback here takes only the
//! five fixed arguments (`fmi_api::fmi2::Logger` says why that is sound). The message is
//! therefore shown as the FMU passed it: FMUs that pre-format their text (ours do, and escape
//! `%` as `%%`) print correctly; `%%` is shown as `%`. A C shim (via the `cc` crate) could call
//! `vsnprintf`, at the cost of a C toolchain in the build; not needed for our FMUs.

use std::ffi::{CStr, c_char, c_void};

pub use fmi_api::fmi2::{Api, CO_SIMULATION, CallbackFunctions, Component, Logger, Status};

use super::log::LogSink;

unsafe extern "C" {
    fn calloc(count: usize, size: usize) -> *mut c_void;
    fn free(pointer: *mut c_void);
}

unsafe extern "C" fn allocate_memory(count: usize, size: usize) -> *mut c_void {
    // SAFETY: plain libc calloc; FMI 2 requires zero-initialised memory.
    unsafe { calloc(count.max(1), size.max(1)) }
}

unsafe extern "C" fn free_memory(pointer: *mut c_void) {
    // SAFETY: pointer came from allocate_memory (or is NULL, which free accepts).
    unsafe { free(pointer) }
}

/// Converts a possibly NULL C string.
///
/// # Safety
/// `text` is NULL or a NUL-terminated string valid for the call.
pub(crate) unsafe fn text(text: *const c_char) -> String {
    if text.is_null() {
        String::new()
    } else {
        // SAFETY: caller guarantees a NUL-terminated string.
        unsafe { CStr::from_ptr(text) }
            .to_string_lossy()
            .into_owned()
    }
}

unsafe extern "C" fn logger(
    environment: *mut c_void,
    _instance_name: *const c_char,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    if environment.is_null() {
        return;
    }
    // SAFETY: environment is the `*const LogSink` we passed, alive as long as the instance.
    let sink = unsafe { &*(environment as *const LogSink) };
    // SAFETY: FMI guarantees NUL-terminated strings (or NULL, handled).
    let (category, message) = unsafe { (text(category), text(message)) };
    sink.record(status, &category, &message.replace("%%", "%"));
}

/// Callback table for an instance whose log goes to `sink`.
pub fn callbacks(sink: *const LogSink) -> CallbackFunctions {
    CallbackFunctions {
        logger: Some(logger),
        allocate_memory: Some(allocate_memory),
        free_memory: Some(free_memory),
        step_finished: None,
        component_environment: sink as *mut c_void,
    }
}
