//! FMI 2.0 co-simulation entry points of a loaded FMU (the shared table of crate `fmi-api`),
//! and an instance wrapper for tests.

use std::ffi::{CString, c_int, c_void};
use std::sync::Arc;

use crate::{LoadedFmu, LogSink, fmi2_logger};

pub use fmi_api::fmi2::{CallbackFunctions, Component, FullApi as Api};

/// Every function of the FMI 2 table (crate `fmi-api`, the host's too) in `fmu`.
pub fn api(fmu: &LoadedFmu) -> Api {
    // SAFETY: our own FMU binary, which exports every FMI 2 function with its signature.
    unsafe { Api::resolve(&fmu.library) }.unwrap_or_else(|name| panic!("{name} is missing"))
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
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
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
