//! FMI 2.0 co-simulation: types and the function table.

use std::ffi::{c_char, c_int, c_void};

use libloading::Library;

use crate::api;

/// `fmi2Component`.
pub type Component = *mut c_void;
/// `fmi2Status`.
pub type Status = c_int;

/// `fmi2CoSimulation`.
pub const CO_SIMULATION: c_int = 1;

/// `fmi2CallbackLogger` with its fixed arguments only: stable Rust cannot define a C-variadic
/// function. On the supported platforms' C calling conventions (x86-64 System V, AArch64
/// AAPCS64, Windows x64) the fixed arguments of a variadic call sit where a non-variadic
/// callee reads them, so such a callback receives them correctly and ignores the rest.
pub type Logger = unsafe extern "C" fn(
    environment: *mut c_void,
    instance_name: *const c_char,
    status: Status,
    category: *const c_char,
    message: *const c_char,
);

/// `fmi2CallbackFunctions` (None is NULL).
#[repr(C)]
pub struct CallbackFunctions {
    /// `logger`.
    pub logger: Option<Logger>,
    /// `allocateMemory`: `calloc`-like.
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// `freeMemory`: `free`-like.
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// `stepFinished` (asynchronous steps).
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    /// `componentEnvironment`, passed back to the logger.
    pub component_environment: *mut c_void,
}

api! {
    version: "2.0";
    host {
        instantiate = "fmi2Instantiate": unsafe extern "C" fn(
            *const c_char,
            c_int,
            *const c_char,
            *const c_char,
            *const CallbackFunctions,
            c_int,
            c_int,
        ) -> Component;
        free_instance = "fmi2FreeInstance": unsafe extern "C" fn(Component);
        setup_experiment = "fmi2SetupExperiment":
            unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status;
        enter_initialization_mode = "fmi2EnterInitializationMode":
            unsafe extern "C" fn(Component) -> Status;
        exit_initialization_mode = "fmi2ExitInitializationMode":
            unsafe extern "C" fn(Component) -> Status;
        terminate = "fmi2Terminate": unsafe extern "C" fn(Component) -> Status;
        get_real = "fmi2GetReal":
            unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> Status;
        set_real = "fmi2SetReal":
            unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> Status;
        set_integer = "fmi2SetInteger":
            unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> Status;
        set_boolean = "fmi2SetBoolean":
            unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> Status;
        set_string = "fmi2SetString":
            unsafe extern "C" fn(Component, *const u32, usize, *const *const c_char) -> Status;
        do_step = "fmi2DoStep": unsafe extern "C" fn(Component, f64, f64, c_int) -> Status;
        get_fmu_state = "fmi2GetFMUstate":
            unsafe extern "C" fn(Component, *mut *mut c_void) -> Status;
        set_fmu_state = "fmi2SetFMUstate": unsafe extern "C" fn(Component, *mut c_void) -> Status;
        free_fmu_state = "fmi2FreeFMUstate":
            unsafe extern "C" fn(Component, *mut *mut c_void) -> Status;
    }
    tests {
        set_debug_logging = "fmi2SetDebugLogging":
            unsafe extern "C" fn(Component, c_int, usize, *const *const c_char) -> Status;
        reset = "fmi2Reset": unsafe extern "C" fn(Component) -> Status;
        get_integer = "fmi2GetInteger":
            unsafe extern "C" fn(Component, *const u32, usize, *mut c_int) -> Status;
        get_string = "fmi2GetString":
            unsafe extern "C" fn(Component, *const u32, usize, *mut *const c_char) -> Status;
        get_boolean_status = "fmi2GetBooleanStatus":
            unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status;
        get_real_status = "fmi2GetRealStatus":
            unsafe extern "C" fn(Component, c_int, *mut f64) -> Status;
        serialized_fmu_state_size = "fmi2SerializedFMUstateSize":
            unsafe extern "C" fn(Component, *mut c_void, *mut usize) -> Status;
        serialize_fmu_state = "fmi2SerializeFMUstate":
            unsafe extern "C" fn(Component, *mut c_void, *mut c_char, usize) -> Status;
        deserialize_fmu_state = "fmi2DeSerializeFMUstate":
            unsafe extern "C" fn(Component, *const c_char, usize, *mut *mut c_void) -> Status;
        get_directional_derivative = "fmi2GetDirectionalDerivative": unsafe extern "C" fn(
            Component,
            *const u32,
            usize,
            *const u32,
            usize,
            *const f64,
            *mut f64,
        ) -> Status;
    }
}
