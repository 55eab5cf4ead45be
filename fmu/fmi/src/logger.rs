//! Per-instance logging through the importer's callback.
//!
//! FMI 2 (`fmi2CallbackLogger`) is printf-like and variadic: the message is formatted in Rust,
//! `%` is escaped as `%%` and no variadic arguments are passed; the `componentEnvironment` and the
//! instance name go back to the importer, the category is never NULL. Messages with status
//! Warning or worse are always sent; informational ones only while logging is on.
//! FMI 3 (`fmi3LogMessageCallback`) is plain: when logging is off (or the callback is NULL) it is
//! never called. Category filters from `SetDebugLogging` apply to both.

use std::ffi::{CString, c_char, c_int, c_void};

use crate::status::{LOG_CATEGORIES, Status};

/// `fmi2CallbackLogger`.
pub type Fmi2Logger = unsafe extern "C" fn(
    component_environment: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    ...
);

/// `fmi3LogMessageCallback`.
pub type Fmi3Logger = unsafe extern "C" fn(
    instance_environment: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
);

/// The importer's callback and environment pointer.
#[derive(Debug, Clone, Copy)]
pub enum Callback {
    /// FMI 2 logger with its `componentEnvironment`.
    Fmi2 {
        /// Callback (may be NULL in broken importers: then nothing is logged).
        logger: Option<Fmi2Logger>,
        /// Passed back unchanged.
        environment: *mut c_void,
    },
    /// FMI 3 logger with its `instanceEnvironment`.
    Fmi3 {
        /// Callback (NULL is allowed by FMI 3).
        logger: Option<Fmi3Logger>,
        /// Passed back unchanged.
        environment: *mut c_void,
    },
}

/// One instance's logger.
#[derive(Debug)]
pub struct Logger {
    callback: Callback,
    instance_name: CString,
    logging_on: bool,
    /// `None` = every category; otherwise the categories enabled by `SetDebugLogging`.
    enabled: Option<Vec<String>>,
}

impl Logger {
    /// A logger for the instance `instance_name`.
    pub fn new(callback: Callback, instance_name: &str, logging_on: bool) -> Self {
        Logger {
            callback,
            instance_name: c_string(instance_name),
            logging_on,
            enabled: None,
        }
    }

    /// Apply `SetDebugLogging`. An empty category list means all categories.
    ///
    /// # Errors
    /// The name of the first unknown category.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        if let Some(unknown) = categories
            .iter()
            .find(|c| !LOG_CATEGORIES.iter().any(|(known, _)| known == c))
        {
            return Err(unknown.clone());
        }
        self.logging_on = on;
        self.enabled = if categories.is_empty() || categories.iter().any(|c| c == "logAll") {
            None
        } else {
            Some(categories.to_vec())
        };
        Ok(())
    }

    fn category_enabled(&self, category: &str) -> bool {
        self.enabled
            .as_ref()
            .is_none_or(|list| list.iter().any(|c| c == category))
    }

    /// Send one message with `status` to the importer, if the FMI rules allow it.
    pub fn log(&self, status: Status, message: &str) {
        let category = status.category();
        match self.callback {
            Callback::Fmi2 {
                logger: Some(logger),
                environment,
            } => {
                let always = status >= Status::Warning;
                if !(always || (self.logging_on && self.category_enabled(category))) {
                    return;
                }
                let category = c_string(category);
                let message = c_string(&message.replace('%', "%%"));
                // SAFETY: the importer promised a valid logger for the lifetime of the instance;
                // all strings are NUL-terminated and live across the call; no variadic arguments
                // are read because the message has no unescaped conversion.
                unsafe {
                    logger(
                        environment,
                        self.instance_name.as_ptr(),
                        status.code(),
                        category.as_ptr(),
                        message.as_ptr(),
                    );
                }
            }
            Callback::Fmi3 {
                logger: Some(logger),
                environment,
            } => {
                if !(self.logging_on && self.category_enabled(category)) {
                    return;
                }
                let category = c_string(category);
                let message = c_string(message);
                // SAFETY: as above; FMI 3 passes plain strings.
                unsafe {
                    logger(
                        environment,
                        status.code(),
                        category.as_ptr(),
                        message.as_ptr(),
                    )
                }
            }
            _ => {}
        }
    }
}

/// A C string from Rust text, dropping interior NULs instead of failing.
pub fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "")).unwrap_or_default()
}
