//! FMI 2.0 co-simulation functions resolved from a loaded binary, and the host callbacks.
//!
//! The FMI 2 logger is C-variadic (`const char* message, ...`). Stable Rust cannot define a
//! variadic function, so the callback is declared here with only the five fixed arguments. On
//! the C calling conventions of the supported platforms (x86-64 System V, AArch64 AAPCS64 and
//! Windows x64) the fixed arguments of a variadic call sit where a non-variadic callee reads
//! them, so the callback receives them correctly and ignores the variadic part. The message is
//! therefore shown as the FMU passed it: FMUs that pre-format their text (ours do, and escape
//! `%` as `%%`) print correctly; `%%` is shown as `%`. A C shim (via the `cc` crate) could call
//! `vsnprintf`, at the cost of a C toolchain in the build; not needed for our FMUs.

use std::ffi::{CStr, c_char, c_int, c_void};

use libloading::Library;

use super::log::LogSink;

/// `fmi2Component`.
pub type Component = *mut c_void;
/// `fmi2Status`.
pub type Status = c_int;

/// `fmi2CallbackLogger` as received (fixed arguments only; see the module doc).
pub type Logger = unsafe extern "C" fn(
    environment: *mut c_void,
    instance_name: *const c_char,
    status: Status,
    category: *const c_char,
    message: *const c_char,
);

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct CallbackFunctions {
    /// Logger.
    pub logger: Logger,
    /// `calloc`-like allocator.
    pub allocate_memory: unsafe extern "C" fn(usize, usize) -> *mut c_void,
    /// `free`-like release.
    pub free_memory: unsafe extern "C" fn(*mut c_void),
    /// Asynchronous step callback (unused, NULL).
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    /// Passed back to the logger: a `*const LogSink`.
    pub component_environment: *mut c_void,
}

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
        logger,
        allocate_memory,
        free_memory,
        step_finished: None,
        component_environment: sink as *mut c_void,
    }
}

/// The FMI 2 functions the host calls.
#[allow(missing_docs)]
pub struct Api {
    pub instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const CallbackFunctions,
        c_int,
        c_int,
    ) -> Component,
    pub free_instance: unsafe extern "C" fn(Component),
    pub setup_experiment: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status,
    pub enter_initialization_mode: unsafe extern "C" fn(Component) -> Status,
    pub exit_initialization_mode: unsafe extern "C" fn(Component) -> Status,
    pub terminate: unsafe extern "C" fn(Component) -> Status,
    pub get_real: unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> Status,
    pub set_real: unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> Status,
    pub set_integer: unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> Status,
    pub set_boolean: unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> Status,
    pub set_string:
        unsafe extern "C" fn(Component, *const u32, usize, *const *const c_char) -> Status,
    pub do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> Status,
    pub get_fmu_state: unsafe extern "C" fn(Component, *mut *mut c_void) -> Status,
    pub set_fmu_state: unsafe extern "C" fn(Component, *mut c_void) -> Status,
    pub free_fmu_state: unsafe extern "C" fn(Component, *mut *mut c_void) -> Status,
}

/// `fmi2CoSimulation`.
pub const CO_SIMULATION: c_int = 1;

impl Api {
    /// Resolves every function; the error names the first missing one.
    ///
    /// # Safety
    /// `library` must be an FMI 2 binary whose exported symbols have the FMI 2 signatures.
    pub unsafe fn resolve(library: &Library) -> Result<Self, &'static str> {
        macro_rules! symbol {
            ($name:literal) => {
                // SAFETY: the FMI 2 standard fixes the signature of this symbol.
                *unsafe { library.get(concat!($name, "\0").as_bytes()) }.map_err(|_| $name)?
            };
        }
        Ok(Self {
            instantiate: symbol!("fmi2Instantiate"),
            free_instance: symbol!("fmi2FreeInstance"),
            setup_experiment: symbol!("fmi2SetupExperiment"),
            enter_initialization_mode: symbol!("fmi2EnterInitializationMode"),
            exit_initialization_mode: symbol!("fmi2ExitInitializationMode"),
            terminate: symbol!("fmi2Terminate"),
            get_real: symbol!("fmi2GetReal"),
            set_real: symbol!("fmi2SetReal"),
            set_integer: symbol!("fmi2SetInteger"),
            set_boolean: symbol!("fmi2SetBoolean"),
            set_string: symbol!("fmi2SetString"),
            do_step: symbol!("fmi2DoStep"),
            get_fmu_state: symbol!("fmi2GetFMUstate"),
            set_fmu_state: symbol!("fmi2SetFMUstate"),
            free_fmu_state: symbol!("fmi2FreeFMUstate"),
        })
    }
}
