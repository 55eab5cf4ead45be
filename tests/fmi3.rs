//! FMI 3.0 co-simulation entry points of a loaded FMU, and an instance wrapper for tests.

use std::ffi::{CString, c_char, c_int, c_void};
use std::sync::Arc;

use crate::{LoadedFmu, LogSink, fmi3_logger};

type Instance3 = *mut c_void;
type Logger = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

/// The FMI 3 functions the tests call (signatures from `fmi3FunctionTypes.h`).
#[derive(Clone, Copy)]
#[allow(missing_docs)]
pub struct Api {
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
        Option<Logger>,
        *const c_void,
    ) -> Instance3,
    pub free_instance: unsafe extern "C" fn(Instance3),
    pub set_debug_logging:
        unsafe extern "C" fn(Instance3, bool, usize, *const *const c_char) -> c_int,
    pub enter_initialization_mode:
        unsafe extern "C" fn(Instance3, bool, f64, f64, bool, f64) -> c_int,
    pub exit_initialization_mode: unsafe extern "C" fn(Instance3) -> c_int,
    pub terminate: unsafe extern "C" fn(Instance3) -> c_int,
    pub reset: unsafe extern "C" fn(Instance3) -> c_int,
    pub get_float64: unsafe extern "C" fn(Instance3, *const u32, usize, *mut f64, usize) -> c_int,
    pub set_float64: unsafe extern "C" fn(Instance3, *const u32, usize, *const f64, usize) -> c_int,
    pub get_int8: unsafe extern "C" fn(Instance3, *const u32, usize, *mut i8, usize) -> c_int,
    pub do_step: unsafe extern "C" fn(
        Instance3,
        f64,
        f64,
        bool,
        *mut bool,
        *mut bool,
        *mut bool,
        *mut f64,
    ) -> c_int,
    pub get_fmu_state: unsafe extern "C" fn(Instance3, *mut *mut c_void) -> c_int,
    pub set_fmu_state: unsafe extern "C" fn(Instance3, *mut c_void) -> c_int,
    pub free_fmu_state: unsafe extern "C" fn(Instance3, *mut *mut c_void) -> c_int,
    pub serialized_fmu_state_size:
        unsafe extern "C" fn(Instance3, *mut c_void, *mut usize) -> c_int,
    pub serialize_fmu_state: unsafe extern "C" fn(Instance3, *mut c_void, *mut u8, usize) -> c_int,
    pub deserialize_fmu_state:
        unsafe extern "C" fn(Instance3, *const u8, usize, *mut *mut c_void) -> c_int,
    pub enter_event_mode: unsafe extern "C" fn(Instance3) -> c_int,
}

impl Api {
    /// Look up every function in `fmu`.
    pub fn load(fmu: &LoadedFmu) -> Self {
        Api {
            instantiate_co_simulation: fmu.symbol("fmi3InstantiateCoSimulation"),
            free_instance: fmu.symbol("fmi3FreeInstance"),
            set_debug_logging: fmu.symbol("fmi3SetDebugLogging"),
            enter_initialization_mode: fmu.symbol("fmi3EnterInitializationMode"),
            exit_initialization_mode: fmu.symbol("fmi3ExitInitializationMode"),
            terminate: fmu.symbol("fmi3Terminate"),
            reset: fmu.symbol("fmi3Reset"),
            get_float64: fmu.symbol("fmi3GetFloat64"),
            set_float64: fmu.symbol("fmi3SetFloat64"),
            get_int8: fmu.symbol("fmi3GetInt8"),
            do_step: fmu.symbol("fmi3DoStep"),
            get_fmu_state: fmu.symbol("fmi3GetFMUState"),
            set_fmu_state: fmu.symbol("fmi3SetFMUState"),
            free_fmu_state: fmu.symbol("fmi3FreeFMUState"),
            serialized_fmu_state_size: fmu.symbol("fmi3SerializedFMUStateSize"),
            serialize_fmu_state: fmu.symbol("fmi3SerializeFMUState"),
            deserialize_fmu_state: fmu.symbol("fmi3DeserializeFMUState"),
            enter_event_mode: fmu.symbol("fmi3EnterEventMode"),
        }
    }
}

/// One FMI 3 instance with its own log sink.
pub struct Instance {
    /// Entry points.
    pub api: Api,
    /// The instance pointer (never NULL).
    pub instance: Instance3,
    /// What the FMU logged.
    pub log: Arc<LogSink>,
}

// SAFETY: an FMI instance may move between threads as long as one thread uses it at a time.
unsafe impl Send for Instance {}

/// Outcome of `fmi3DoStep`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepResult {
    /// Status code.
    pub status: i32,
    /// terminateSimulation.
    pub terminate: bool,
    /// lastSuccessfulTime.
    pub last_successful_time: f64,
}

impl Instance {
    /// `fmi3InstantiateCoSimulation` with `token` and `resource_path` (NULL if `None`).
    pub fn try_new(
        api: Api,
        name: &str,
        token: &str,
        resource_path: Option<&str>,
        logging_on: bool,
        log: Arc<LogSink>,
    ) -> Option<Self> {
        let name = CString::new(name).unwrap();
        let token = CString::new(token).unwrap();
        let resources = resource_path.map(|p| CString::new(p).unwrap());
        let resources_ptr = resources.as_ref().map_or(std::ptr::null(), |c| c.as_ptr());
        // SAFETY: valid strings; the log sink outlives the instance.
        let instance = unsafe {
            (api.instantiate_co_simulation)(
                name.as_ptr(),
                token.as_ptr(),
                resources_ptr,
                false,
                logging_on,
                false,
                false,
                std::ptr::null(),
                0,
                Arc::as_ptr(&log) as *mut c_void,
                Some(fmi3_logger),
                std::ptr::null(),
            )
        };
        (!instance.is_null()).then_some(Instance { api, instance, log })
    }

    /// Enter and exit initialisation at t = 0 (stop time `stop` if given).
    pub fn initialize(&self, stop: Option<f64>) {
        // SAFETY: live instance.
        unsafe {
            assert_eq!(
                (self.api.enter_initialization_mode)(
                    self.instance,
                    false,
                    0.0,
                    0.0,
                    stop.is_some(),
                    stop.unwrap_or(0.0)
                ),
                0
            );
            assert_eq!((self.api.exit_initialization_mode)(self.instance), 0);
        }
    }

    /// `fmi3SetFloat64` of one variable.
    pub fn set_float64(&self, vr: u32, value: f64) -> i32 {
        // SAFETY: live instance, one element.
        unsafe { (self.api.set_float64)(self.instance, &vr, 1, &value, 1) }
    }

    /// `fmi3GetFloat64` of several variables.
    pub fn get_float64s(&self, vrs: &[u32]) -> (i32, Vec<f64>) {
        let mut values = vec![f64::NAN; vrs.len()];
        // SAFETY: live instance, arrays of vrs.len().
        let status = unsafe {
            (self.api.get_float64)(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
                vrs.len(),
            )
        };
        (status, values)
    }

    /// `fmi3DoStep`.
    pub fn do_step(&self, t: f64, h: f64) -> StepResult {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: live instance, valid out-pointers.
        let status = unsafe {
            (self.api.do_step)(
                self.instance,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        if status == 0 {
            assert!(!event && !early, "no event handling, no early return");
        }
        StepResult {
            status,
            terminate,
            last_successful_time: last,
        }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: freed exactly once.
        unsafe { (self.api.free_instance)(self.instance) }
    }
}
