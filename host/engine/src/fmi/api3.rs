//! FMI 3.0 co-simulation: the function table (crate `fmi-api`, shared with the workspace
//! tests) and the log callback.

use std::ffi::{c_char, c_void};

pub use fmi_api::fmi3::{Api, Instance, LogMessage, Status};

use super::api2::text;
use super::log::LogSink;

/// Log callback; `environment` is the `*const LogSink` passed at instantiation.
pub(crate) unsafe extern "C" fn log_message(
    environment: *mut c_void,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    if environment.is_null() {
        return;
    }
    // SAFETY: environment is our LogSink, alive as long as the instance.
    let sink = unsafe { &*(environment as *const LogSink) };
    // SAFETY: FMI guarantees NUL-terminated strings (or NULL, handled).
    let (category, message) = unsafe { (text(category), text(message)) };
    sink.record(status, &category, &message);
}
