//! FMI 3.0 co-simulation entry points of a loaded FMU (the shared table of crate `fmi-api`),
//! and an instance wrapper for tests.

use std::ffi::{CString, c_void};
use std::sync::Arc;

use crate::{LoadedFmu, LogSink, fmi3_logger};

pub use fmi_api::fmi3::{FullApi as Api, Instance as Instance3};

/// Every function of the FMI 3 table (crate `fmi-api`, the host's too) in `fmu`.
pub fn api(fmu: &LoadedFmu) -> Api {
    // SAFETY: our own FMU binary, which exports every FMI 3 function with its signature.
    unsafe { Api::resolve(&fmu.library) }.unwrap_or_else(|name| panic!("{name} is missing"))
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
