//! FMI 2.0 co-simulation entry points of a loaded FMU, and an instance wrapper for tests.

use std::ffi::{CString, c_char, c_int, c_void};
use std::sync::Arc;

use crate::{LoadedFmu, LogSink, fmi2_logger};

type Component = *mut c_void;
type Logger = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct CallbackFunctions {
    /// logger
    pub logger: Option<Logger>,
    /// allocateMemory
    pub allocate_memory: *const c_void,
    /// freeMemory
    pub free_memory: *const c_void,
    /// stepFinished
    pub step_finished: *const c_void,
    /// componentEnvironment
    pub component_environment: *mut c_void,
}

/// The FMI 2 functions the tests call (signatures from `fmi2FunctionTypes.h`).
#[derive(Clone, Copy)]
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
    pub set_debug_logging:
        unsafe extern "C" fn(Component, c_int, usize, *const *const c_char) -> c_int,
    pub setup_experiment: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> c_int,
    pub enter_initialization_mode: unsafe extern "C" fn(Component) -> c_int,
    pub exit_initialization_mode: unsafe extern "C" fn(Component) -> c_int,
    pub terminate: unsafe extern "C" fn(Component) -> c_int,
    pub reset: unsafe extern "C" fn(Component) -> c_int,
    pub get_real: unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> c_int,
    pub set_real: unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> c_int,
    pub get_integer: unsafe extern "C" fn(Component, *const u32, usize, *mut c_int) -> c_int,
    pub do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int,
    pub get_fmu_state: unsafe extern "C" fn(Component, *mut *mut c_void) -> c_int,
    pub set_fmu_state: unsafe extern "C" fn(Component, *mut c_void) -> c_int,
    pub free_fmu_state: unsafe extern "C" fn(Component, *mut *mut c_void) -> c_int,
    pub serialized_fmu_state_size:
        unsafe extern "C" fn(Component, *mut c_void, *mut usize) -> c_int,
    pub serialize_fmu_state:
        unsafe extern "C" fn(Component, *mut c_void, *mut c_char, usize) -> c_int,
    pub deserialize_fmu_state:
        unsafe extern "C" fn(Component, *const c_char, usize, *mut *mut c_void) -> c_int,
    pub get_directional_derivative: unsafe extern "C" fn(
        Component,
        *const u32,
        usize,
        *const u32,
        usize,
        *const f64,
        *mut f64,
    ) -> c_int,
    pub get_real_status: unsafe extern "C" fn(Component, c_int, *mut f64) -> c_int,
}

impl Api {
    /// Look up every function in `fmu`.
    pub fn load(fmu: &LoadedFmu) -> Self {
        Api {
            instantiate: fmu.symbol("fmi2Instantiate"),
            free_instance: fmu.symbol("fmi2FreeInstance"),
            set_debug_logging: fmu.symbol("fmi2SetDebugLogging"),
            setup_experiment: fmu.symbol("fmi2SetupExperiment"),
            enter_initialization_mode: fmu.symbol("fmi2EnterInitializationMode"),
            exit_initialization_mode: fmu.symbol("fmi2ExitInitializationMode"),
            terminate: fmu.symbol("fmi2Terminate"),
            reset: fmu.symbol("fmi2Reset"),
            get_real: fmu.symbol("fmi2GetReal"),
            set_real: fmu.symbol("fmi2SetReal"),
            get_integer: fmu.symbol("fmi2GetInteger"),
            do_step: fmu.symbol("fmi2DoStep"),
            get_fmu_state: fmu.symbol("fmi2GetFMUstate"),
            set_fmu_state: fmu.symbol("fmi2SetFMUstate"),
            free_fmu_state: fmu.symbol("fmi2FreeFMUstate"),
            serialized_fmu_state_size: fmu.symbol("fmi2SerializedFMUstateSize"),
            serialize_fmu_state: fmu.symbol("fmi2SerializeFMUstate"),
            deserialize_fmu_state: fmu.symbol("fmi2DeSerializeFMUstate"),
            get_directional_derivative: fmu.symbol("fmi2GetDirectionalDerivative"),
            get_real_status: fmu.symbol("fmi2GetRealStatus"),
        }
    }
}

/// One FMI 2 instance with its own log sink.
pub struct Instance {
    /// Entry points.
    pub api: Api,
    /// The component pointer (never NULL).
    pub component: Component,
    /// What the FMU logged.
    pub log: Arc<LogSink>,
    _callbacks: Box<CallbackFunctions>,
}

// SAFETY: an FMI instance may move between threads as long as one thread uses it at a time.
unsafe impl Send for Instance {}

impl Instance {
    /// `fmi2Instantiate` with `token`; `None` if the FMU returned NULL (log in `log`).
    pub fn try_new(api: Api, name: &str, token: &str, log: Arc<LogSink>) -> Option<Self> {
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(fmi2_logger),
            allocate_memory: std::ptr::null(),
            free_memory: std::ptr::null(),
            step_finished: std::ptr::null(),
            component_environment: Arc::as_ptr(&log) as *mut c_void,
        });
        let name = CString::new(name).unwrap();
        let token = CString::new(token).unwrap();
        let location = CString::new("file:///nonexistent/resources").unwrap();
        // SAFETY: valid strings and callbacks that outlive the instance.
        let component = unsafe {
            (api.instantiate)(
                name.as_ptr(),
                1,
                token.as_ptr(),
                location.as_ptr(),
                &*callbacks,
                0,
                1,
            )
        };
        (!component.is_null()).then_some(Instance {
            api,
            component,
            log,
            _callbacks: callbacks,
        })
    }

    /// Setup, enter and exit initialisation from t = 0 (stop time `stop` if given).
    pub fn initialize(&self, stop: Option<f64>) {
        // SAFETY: live component.
        unsafe {
            assert_eq!(
                (self.api.setup_experiment)(
                    self.component,
                    0,
                    0.0,
                    0.0,
                    c_int::from(stop.is_some()),
                    stop.unwrap_or(0.0)
                ),
                0
            );
            assert_eq!((self.api.enter_initialization_mode)(self.component), 0);
            assert_eq!((self.api.exit_initialization_mode)(self.component), 0);
        }
    }

    /// `fmi2SetReal` of one variable.
    pub fn set_real(&self, vr: u32, value: f64) -> i32 {
        // SAFETY: live component, one element.
        unsafe { (self.api.set_real)(self.component, &vr, 1, &value) }
    }

    /// `fmi2GetReal` of several variables.
    pub fn get_reals(&self, vrs: &[u32]) -> (i32, Vec<f64>) {
        let mut values = vec![f64::NAN; vrs.len()];
        // SAFETY: live component, arrays of vrs.len().
        let status = unsafe {
            (self.api.get_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        (status, values)
    }

    /// `fmi2DoStep`.
    pub fn do_step(&self, t: f64, h: f64) -> i32 {
        // SAFETY: live component.
        unsafe { (self.api.do_step)(self.component, t, h, 1) }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: the component is freed exactly once.
        unsafe { (self.api.free_instance)(self.component) }
    }
}
