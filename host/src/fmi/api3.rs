//! FMI 3.0 co-simulation functions resolved from a loaded binary, and the log callback.

use std::ffi::{c_char, c_int, c_void};

use libloading::Library;

use super::api2::text;
use super::log::LogSink;

/// `fmi3Instance`.
pub type Instance = *mut c_void;
/// `fmi3Status`.
pub type Status = c_int;

/// `fmi3LogMessageCallback`.
pub type LogMessage = unsafe extern "C" fn(*mut c_void, Status, *const c_char, *const c_char);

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

/// The FMI 3 functions the host calls.
#[allow(missing_docs)]
pub struct Api {
    #[allow(clippy::type_complexity)]
    pub instantiate_co_simulation: unsafe extern "C" fn(
        *const c_char,
        *const c_char,
        *const c_char,
        bool,
        bool,
        bool,
        bool,
        *const u32,
        usize,
        *mut c_void,
        Option<LogMessage>,
        *const c_void,
    ) -> Instance,
    pub free_instance: unsafe extern "C" fn(Instance),
    pub enter_initialization_mode:
        unsafe extern "C" fn(Instance, bool, f64, f64, bool, f64) -> Status,
    pub exit_initialization_mode: unsafe extern "C" fn(Instance) -> Status,
    pub terminate: unsafe extern "C" fn(Instance) -> Status,
    pub get_float64: unsafe extern "C" fn(Instance, *const u32, usize, *mut f64, usize) -> Status,
    pub set_float64: unsafe extern "C" fn(Instance, *const u32, usize, *const f64, usize) -> Status,
    pub set_int32: unsafe extern "C" fn(Instance, *const u32, usize, *const i32, usize) -> Status,
    pub set_int64: unsafe extern "C" fn(Instance, *const u32, usize, *const i64, usize) -> Status,
    pub set_uint32: unsafe extern "C" fn(Instance, *const u32, usize, *const u32, usize) -> Status,
    pub set_uint64: unsafe extern "C" fn(Instance, *const u32, usize, *const u64, usize) -> Status,
    pub set_boolean:
        unsafe extern "C" fn(Instance, *const u32, usize, *const bool, usize) -> Status,
    pub set_string:
        unsafe extern "C" fn(Instance, *const u32, usize, *const *const c_char, usize) -> Status,
    #[allow(clippy::type_complexity)]
    pub do_step: unsafe extern "C" fn(
        Instance,
        f64,
        f64,
        bool,
        *mut bool,
        *mut bool,
        *mut bool,
        *mut f64,
    ) -> Status,
    pub get_fmu_state: unsafe extern "C" fn(Instance, *mut *mut c_void) -> Status,
    pub set_fmu_state: unsafe extern "C" fn(Instance, *mut c_void) -> Status,
    pub free_fmu_state: unsafe extern "C" fn(Instance, *mut *mut c_void) -> Status,
}

impl Api {
    /// Resolves every function; the error names the first missing one.
    ///
    /// # Safety
    /// `library` must be an FMI 3 binary whose exported symbols have the FMI 3 signatures.
    pub unsafe fn resolve(library: &Library) -> Result<Self, &'static str> {
        macro_rules! symbol {
            ($name:literal) => {
                // SAFETY: the FMI 3 standard fixes the signature of this symbol.
                *unsafe { library.get(concat!($name, "\0").as_bytes()) }.map_err(|_| $name)?
            };
        }
        Ok(Self {
            instantiate_co_simulation: symbol!("fmi3InstantiateCoSimulation"),
            free_instance: symbol!("fmi3FreeInstance"),
            enter_initialization_mode: symbol!("fmi3EnterInitializationMode"),
            exit_initialization_mode: symbol!("fmi3ExitInitializationMode"),
            terminate: symbol!("fmi3Terminate"),
            get_float64: symbol!("fmi3GetFloat64"),
            set_float64: symbol!("fmi3SetFloat64"),
            set_int32: symbol!("fmi3SetInt32"),
            set_int64: symbol!("fmi3SetInt64"),
            set_uint32: symbol!("fmi3SetUInt32"),
            set_uint64: symbol!("fmi3SetUInt64"),
            set_boolean: symbol!("fmi3SetBoolean"),
            set_string: symbol!("fmi3SetString"),
            do_step: symbol!("fmi3DoStep"),
            get_fmu_state: symbol!("fmi3GetFMUState"),
            set_fmu_state: symbol!("fmi3SetFMUState"),
            free_fmu_state: symbol!("fmi3FreeFMUState"),
        })
    }
}
