//! FMI 3.0 co-simulation: types and the function table.

use std::ffi::{c_char, c_int, c_void};

use libloading::Library;

use crate::api;

/// `fmi3Instance`.
pub type Instance = *mut c_void;
/// `fmi3Status`.
pub type Status = c_int;

/// `fmi3LogMessageCallback`.
pub type LogMessage = unsafe extern "C" fn(*mut c_void, Status, *const c_char, *const c_char);

api! {
    version: "3.0";
    host {
        instantiate_co_simulation = "fmi3InstantiateCoSimulation": unsafe extern "C" fn(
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
        ) -> Instance;
        free_instance = "fmi3FreeInstance": unsafe extern "C" fn(Instance);
        enter_initialization_mode = "fmi3EnterInitializationMode":
            unsafe extern "C" fn(Instance, bool, f64, f64, bool, f64) -> Status;
        exit_initialization_mode = "fmi3ExitInitializationMode":
            unsafe extern "C" fn(Instance) -> Status;
        terminate = "fmi3Terminate": unsafe extern "C" fn(Instance) -> Status;
        get_float64 = "fmi3GetFloat64":
            unsafe extern "C" fn(Instance, *const u32, usize, *mut f64, usize) -> Status;
        set_float64 = "fmi3SetFloat64":
            unsafe extern "C" fn(Instance, *const u32, usize, *const f64, usize) -> Status;
        set_int32 = "fmi3SetInt32":
            unsafe extern "C" fn(Instance, *const u32, usize, *const i32, usize) -> Status;
        set_int64 = "fmi3SetInt64":
            unsafe extern "C" fn(Instance, *const u32, usize, *const i64, usize) -> Status;
        set_uint32 = "fmi3SetUInt32":
            unsafe extern "C" fn(Instance, *const u32, usize, *const u32, usize) -> Status;
        set_uint64 = "fmi3SetUInt64":
            unsafe extern "C" fn(Instance, *const u32, usize, *const u64, usize) -> Status;
        set_boolean = "fmi3SetBoolean":
            unsafe extern "C" fn(Instance, *const u32, usize, *const bool, usize) -> Status;
        set_string = "fmi3SetString": unsafe extern "C" fn(
            Instance,
            *const u32,
            usize,
            *const *const c_char,
            usize,
        ) -> Status;
        do_step = "fmi3DoStep": unsafe extern "C" fn(
            Instance,
            f64,
            f64,
            bool,
            *mut bool,
            *mut bool,
            *mut bool,
            *mut f64,
        ) -> Status;
        get_fmu_state = "fmi3GetFMUState":
            unsafe extern "C" fn(Instance, *mut *mut c_void) -> Status;
        set_fmu_state = "fmi3SetFMUState": unsafe extern "C" fn(Instance, *mut c_void) -> Status;
        free_fmu_state = "fmi3FreeFMUState":
            unsafe extern "C" fn(Instance, *mut *mut c_void) -> Status;
    }
    tests {
        instantiate_model_exchange = "fmi3InstantiateModelExchange": unsafe extern "C" fn(
            *const c_char,
            *const c_char,
            *const c_char,
            bool,
            bool,
            *mut c_void,
            Option<LogMessage>,
        ) -> Instance;
        set_debug_logging = "fmi3SetDebugLogging":
            unsafe extern "C" fn(Instance, bool, usize, *const *const c_char) -> Status;
        reset = "fmi3Reset": unsafe extern "C" fn(Instance) -> Status;
        enter_event_mode = "fmi3EnterEventMode": unsafe extern "C" fn(Instance) -> Status;
        get_int8 = "fmi3GetInt8":
            unsafe extern "C" fn(Instance, *const u32, usize, *mut i8, usize) -> Status;
        get_int32 = "fmi3GetInt32":
            unsafe extern "C" fn(Instance, *const u32, usize, *mut i32, usize) -> Status;
        get_boolean = "fmi3GetBoolean":
            unsafe extern "C" fn(Instance, *const u32, usize, *mut bool, usize) -> Status;
        get_string = "fmi3GetString": unsafe extern "C" fn(
            Instance,
            *const u32,
            usize,
            *mut *const c_char,
            usize,
        ) -> Status;
        serialized_fmu_state_size = "fmi3SerializedFMUStateSize":
            unsafe extern "C" fn(Instance, *mut c_void, *mut usize) -> Status;
        serialize_fmu_state = "fmi3SerializeFMUState":
            unsafe extern "C" fn(Instance, *mut c_void, *mut u8, usize) -> Status;
        deserialize_fmu_state = "fmi3DeserializeFMUState":
            unsafe extern "C" fn(Instance, *const u8, usize, *mut *mut c_void) -> Status;
    }
}
