//! [`FmuInstance`]: one co-simulation instance of an FMI 2 or FMI 3 FMU behind one safe API.
//!
//! Life cycle: [`FmuInstance::enter_initialization`] → set start values / parameters →
//! [`FmuInstance::exit_initialization`] → repeated set inputs / [`FmuInstance::do_step`] / get
//! outputs → drop (terminates if needed and frees). One saved FMU state slot supports rollback.

use std::ffi::{CString, c_void};
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use crate::step_times::StepTimes;

use super::error::FmuError;
use super::loaded::{Functions, Loaded};
use super::log::{LogSink, status_name};
use super::model_description::{ModelDescription, Variable};
use super::{api2, api3};

/// Where an instance is in the FMI state machine (as far as the host drives it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    Stepping,
    Terminated,
    /// Error returned: only freeing is allowed.
    Failed,
    /// Fatal returned: no further calls at all.
    Fatal,
}

impl Phase {
    fn name(self) -> &'static str {
        match self {
            Phase::Instantiated => "instantiated",
            Phase::Initialization => "in initialization mode",
            Phase::Stepping => "stepping",
            Phase::Terminated => "terminated",
            Phase::Failed => "failed (an earlier call returned Error)",
            Phase::Fatal => "failed (an earlier call returned Fatal)",
        }
    }
}

/// One instance of a loaded FMU.
pub struct FmuInstance {
    handle: *mut c_void,
    name: String,
    phase: Phase,
    saved_state: *mut c_void,
    /// FMI 2 keeps a pointer to the callback table: it must outlive the instance.
    _callbacks: Option<Box<api2::CallbackFunctions>>,
    sink: Arc<LogSink>,
    loaded: Arc<Loaded>,
    step_times: StepTimes,
}

impl std::fmt::Debug for FmuInstance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FmuInstance")
            .field("name", &self.name)
            .field("phase", &self.phase)
            .finish()
    }
}

/// `file://` URI of a directory for FMI 2 (percent-encoded, no trailing slash needed).
pub(crate) fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for byte in path.to_string_lossy().bytes() {
        match byte {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' => {
                uri.push(byte as char)
            }
            other => uri.push_str(&format!("%{other:02X}")),
        }
    }
    uri
}

fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).unwrap_or_default()
}

impl FmuInstance {
    pub(crate) fn new(loaded: Arc<Loaded>, name: &str, echo_log: bool) -> Result<Self, FmuError> {
        let sink = Arc::new(LogSink::new(name, echo_log));
        let c_name = c_string(name);
        let token = c_string(&loaded.description.token);
        let has_resources = loaded.resources.is_dir();
        let mut callbacks = None;
        let (handle, function) = match &loaded.functions {
            Functions::V2(api) => {
                let table = Box::new(api2::callbacks(Arc::as_ptr(&sink)));
                let location = c_string(&file_uri(&loaded.resources));
                // SAFETY: all pointers valid for the call; the callback table is kept alive in
                // the instance (FMI 2 allows the FMU to keep the pointer).
                let handle = unsafe {
                    (api.instantiate)(
                        c_name.as_ptr(),
                        api2::CO_SIMULATION,
                        token.as_ptr(),
                        location.as_ptr(),
                        &*table,
                        0,
                        1,
                    )
                };
                callbacks = Some(table);
                (handle, "fmi2Instantiate")
            }
            Functions::V3(api) => {
                let mut path = loaded.resources.to_string_lossy().into_owned();
                path.push(std::path::MAIN_SEPARATOR);
                let path = c_string(&path);
                // SAFETY: all pointers valid for the call; the sink outlives the instance.
                let handle = unsafe {
                    (api.instantiate_co_simulation)(
                        c_name.as_ptr(),
                        token.as_ptr(),
                        if has_resources {
                            path.as_ptr()
                        } else {
                            std::ptr::null()
                        },
                        false,
                        true,
                        false,
                        false,
                        std::ptr::null(),
                        0,
                        Arc::as_ptr(&sink) as *mut c_void,
                        Some(api3::log_message),
                        std::ptr::null(),
                    )
                };
                (handle, "fmi3InstantiateCoSimulation")
            }
        };
        if handle.is_null() {
            return Err(FmuError::Instantiate {
                fmu: name.to_string(),
                function,
                log: sink.tail(),
            });
        }
        Ok(Self {
            handle,
            name: name.to_string(),
            phase: Phase::Instantiated,
            saved_state: std::ptr::null_mut(),
            _callbacks: callbacks,
            sink,
            loaded,
            step_times: StepTimes::default(),
        })
    }

    pub(crate) fn loaded(&self) -> &Loaded {
        &self.loaded
    }

    pub(crate) fn handle(&self) -> *mut c_void {
        self.handle
    }

    pub(crate) fn check_status(
        &mut self,
        function: &'static str,
        status: i32,
    ) -> Result<(), FmuError> {
        self.check(function, status)
    }

    /// Instance name (used in every error).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The FMU's model description.
    pub fn description(&self) -> &ModelDescription {
        &self.loaded.description
    }

    /// The variable called `name`.
    ///
    /// # Errors
    /// [`FmuError::UnknownVariable`].
    pub fn variable(&self, name: &str) -> Result<&Variable, FmuError> {
        self.loaded
            .description
            .variable(name)
            .ok_or_else(|| FmuError::UnknownVariable {
                fmu: self.name.clone(),
                name: name.to_string(),
            })
    }

    fn require(&self, function: &'static str, allowed: &[Phase]) -> Result<(), FmuError> {
        if allowed.contains(&self.phase) {
            Ok(())
        } else {
            Err(FmuError::Phase {
                fmu: self.name.clone(),
                function,
                phase: self.phase.name(),
            })
        }
    }

    /// Maps a status: OK and Warning pass (warnings are in the log); anything else fails and
    /// moves the instance to the failed phase.
    fn check(&mut self, function: &'static str, status: i32) -> Result<(), FmuError> {
        match status {
            0 | 1 => Ok(()),
            _ => {
                self.phase = match status {
                    2 => self.phase, // Discard: the FMU keeps its last good state
                    4 => Phase::Fatal,
                    _ => Phase::Failed,
                };
                Err(FmuError::Status {
                    fmu: self.name.clone(),
                    function,
                    status: status_name(status),
                    log: self.sink.tail(),
                })
            }
        }
    }

    /// Enters initialisation mode with start time `start` and optional stop time (FMI 2 calls
    /// `fmi2SetupExperiment` first).
    ///
    /// # Errors
    /// Phase or status errors.
    pub fn enter_initialization(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmuError> {
        self.require("enter initialization mode", &[Phase::Instantiated])?;
        let (stop_defined, stop_time) = (stop.is_some(), stop.unwrap_or(0.0));
        match &self.loaded.functions {
            Functions::V2(api) => {
                // SAFETY: handle is a live fmi2Component.
                let status = unsafe {
                    (api.setup_experiment)(
                        self.handle,
                        0,
                        0.0,
                        start,
                        stop_defined as i32,
                        stop_time,
                    )
                };
                self.check("fmi2SetupExperiment", status)?;
                let api = match &self.loaded.functions {
                    Functions::V2(api) => api,
                    Functions::V3(_) => unreachable!(),
                };
                // SAFETY: as above.
                let status = unsafe { (api.enter_initialization_mode)(self.handle) };
                self.check("fmi2EnterInitializationMode", status)?;
            }
            Functions::V3(api) => {
                // SAFETY: handle is a live fmi3Instance.
                let status = unsafe {
                    (api.enter_initialization_mode)(
                        self.handle,
                        false,
                        0.0,
                        start,
                        stop_defined,
                        stop_time,
                    )
                };
                self.check("fmi3EnterInitializationMode", status)?;
            }
        }
        self.phase = Phase::Initialization;
        Ok(())
    }

    /// Leaves initialisation mode; the instance is then ready to step.
    ///
    /// # Errors
    /// Phase or status errors.
    pub fn exit_initialization(&mut self) -> Result<(), FmuError> {
        self.require("exit initialization mode", &[Phase::Initialization])?;
        let (status, function) = match &self.loaded.functions {
            // SAFETY: live handle.
            Functions::V2(api) => (
                unsafe { (api.exit_initialization_mode)(self.handle) },
                "fmi2ExitInitializationMode",
            ),
            // SAFETY: live handle.
            Functions::V3(api) => (
                unsafe { (api.exit_initialization_mode)(self.handle) },
                "fmi3ExitInitializationMode",
            ),
        };
        self.check(function, status)?;
        self.phase = Phase::Stepping;
        Ok(())
    }

    fn length_check(
        &self,
        function: &'static str,
        references: usize,
        values: usize,
    ) -> Result<(), FmuError> {
        if references == values {
            Ok(())
        } else {
            Err(FmuError::Length {
                fmu: self.name.clone(),
                function,
                references,
                values,
            })
        }
    }

    /// Reads Float64 (FMI 2 Real) variables by value reference into `values`.
    ///
    /// # Errors
    /// Phase, length or status errors.
    pub fn get_f64(&mut self, references: &[u32], values: &mut [f64]) -> Result<(), FmuError> {
        self.require(
            "get Float64",
            &[
                Phase::Instantiated,
                Phase::Initialization,
                Phase::Stepping,
                Phase::Terminated,
            ],
        )?;
        self.length_check("get Float64", references.len(), values.len())?;
        let n = references.len();
        let (status, function) = match &self.loaded.functions {
            // SAFETY: slices of length n, live handle.
            Functions::V2(api) => (
                unsafe { (api.get_real)(self.handle, references.as_ptr(), n, values.as_mut_ptr()) },
                "fmi2GetReal",
            ),
            // SAFETY: slices of length n (scalars: nValues = n), live handle.
            Functions::V3(api) => (
                unsafe {
                    (api.get_float64)(self.handle, references.as_ptr(), n, values.as_mut_ptr(), n)
                },
                "fmi3GetFloat64",
            ),
        };
        self.check(function, status)
    }

    /// Writes Float64 (FMI 2 Real) variables by value reference.
    ///
    /// # Errors
    /// Phase, length or status errors.
    pub fn set_f64(&mut self, references: &[u32], values: &[f64]) -> Result<(), FmuError> {
        self.require(
            "set Float64",
            &[Phase::Instantiated, Phase::Initialization, Phase::Stepping],
        )?;
        self.length_check("set Float64", references.len(), values.len())?;
        let n = references.len();
        let (status, function) = match &self.loaded.functions {
            // SAFETY: slices of length n, live handle.
            Functions::V2(api) => (
                unsafe { (api.set_real)(self.handle, references.as_ptr(), n, values.as_ptr()) },
                "fmi2SetReal",
            ),
            // SAFETY: slices of length n, live handle.
            Functions::V3(api) => (
                unsafe {
                    (api.set_float64)(self.handle, references.as_ptr(), n, values.as_ptr(), n)
                },
                "fmi3SetFloat64",
            ),
        };
        self.check(function, status)
    }

    /// Reads one Float64 variable by name.
    ///
    /// # Errors
    /// Unknown name, phase or status errors.
    pub fn get_f64_by_name(&mut self, name: &str) -> Result<f64, FmuError> {
        let reference = self.variable(name)?.value_reference;
        let mut value = [0.0];
        self.get_f64(&[reference], &mut value)?;
        Ok(value[0])
    }

    /// Writes one Float64 variable by name.
    ///
    /// # Errors
    /// Unknown name, phase or status errors.
    pub fn set_f64_by_name(&mut self, name: &str, value: f64) -> Result<(), FmuError> {
        let reference = self.variable(name)?.value_reference;
        self.set_f64(&[reference], &[value])
    }

    /// The wall time of every [`Self::do_step`] call so far.
    pub fn step_times(&self) -> &StepTimes {
        &self.step_times
    }

    /// Advances from communication point `time` by `step`.
    ///
    /// # Errors
    /// Phase or status errors (Discard included: the masters here use fixed steps).
    pub fn do_step(&mut self, time: f64, step: f64) -> Result<(), FmuError> {
        self.require("do step", &[Phase::Stepping])?;
        let started = Instant::now();
        let (status, function) = match &self.loaded.functions {
            // SAFETY: live handle.
            Functions::V2(api) => (
                unsafe { (api.do_step)(self.handle, time, step, 0) },
                "fmi2DoStep",
            ),
            Functions::V3(api) => {
                let (mut event, mut terminate, mut early) = (false, false, false);
                let mut last = time;
                // SAFETY: live handle; out-pointers to locals.
                let status = unsafe {
                    (api.do_step)(
                        self.handle,
                        time,
                        step,
                        false,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    )
                };
                (status, "fmi3DoStep")
            }
        };
        self.step_times.record(started.elapsed());
        self.check(function, status)
    }

    fn require_state_support(&self) -> Result<(), FmuError> {
        if self.loaded.description.co_simulation.can_get_and_set_state {
            Ok(())
        } else {
            Err(FmuError::StateNotSupported {
                fmu: self.name.clone(),
            })
        }
    }

    /// Saves the FMU state into the instance's slot (overwriting the previous one).
    ///
    /// # Errors
    /// The FMU cannot get/set state, or the call fails.
    pub fn save_state(&mut self) -> Result<(), FmuError> {
        self.require_state_support()?;
        self.require(
            "get FMU state",
            &[
                Phase::Instantiated,
                Phase::Initialization,
                Phase::Stepping,
                Phase::Terminated,
            ],
        )?;
        let mut state = self.saved_state;
        let (status, function) = match &self.loaded.functions {
            // SAFETY: live handle; `state` is NULL or a state of this instance (reused in place).
            Functions::V2(api) => (
                unsafe { (api.get_fmu_state)(self.handle, &mut state) },
                "fmi2GetFMUstate",
            ),
            // SAFETY: as above.
            Functions::V3(api) => (
                unsafe { (api.get_fmu_state)(self.handle, &mut state) },
                "fmi3GetFMUState",
            ),
        };
        self.check(function, status)?;
        self.saved_state = state;
        Ok(())
    }

    /// Restores the state saved by [`FmuInstance::save_state`].
    ///
    /// # Errors
    /// No saved state, or the call fails.
    pub fn restore_state(&mut self) -> Result<(), FmuError> {
        self.require_state_support()?;
        if self.saved_state.is_null() {
            return Err(FmuError::Phase {
                fmu: self.name.clone(),
                function: "restore FMU state",
                phase: "without a saved state",
            });
        }
        self.require(
            "set FMU state",
            &[
                Phase::Instantiated,
                Phase::Initialization,
                Phase::Stepping,
                Phase::Terminated,
            ],
        )?;
        let (status, function) = match &self.loaded.functions {
            // SAFETY: live handle and a state it produced.
            Functions::V2(api) => (
                unsafe { (api.set_fmu_state)(self.handle, self.saved_state) },
                "fmi2SetFMUstate",
            ),
            // SAFETY: as above.
            Functions::V3(api) => (
                unsafe { (api.set_fmu_state)(self.handle, self.saved_state) },
                "fmi3SetFMUState",
            ),
        };
        self.check(function, status)
    }

    /// Terminates the simulation (also done on drop).
    ///
    /// # Errors
    /// Phase or status errors.
    pub fn terminate(&mut self) -> Result<(), FmuError> {
        self.require("terminate", &[Phase::Initialization, Phase::Stepping])?;
        let (status, function) = match &self.loaded.functions {
            // SAFETY: live handle.
            Functions::V2(api) => (unsafe { (api.terminate)(self.handle) }, "fmi2Terminate"),
            // SAFETY: live handle.
            Functions::V3(api) => (unsafe { (api.terminate)(self.handle) }, "fmi3Terminate"),
        };
        self.check(function, status)?;
        self.phase = Phase::Terminated;
        Ok(())
    }
}

impl Drop for FmuInstance {
    fn drop(&mut self) {
        if self.phase == Phase::Fatal {
            // FMI: after Fatal no function may be called; leak the instance.
            return;
        }
        if matches!(self.phase, Phase::Initialization | Phase::Stepping) {
            let _ = self.terminate();
        }
        if self.phase == Phase::Fatal {
            return;
        }
        let handle = self.handle;
        match &self.loaded.functions {
            Functions::V2(api) => {
                if !self.saved_state.is_null() {
                    // SAFETY: live handle and its own state.
                    unsafe { (api.free_fmu_state)(handle, &mut self.saved_state) };
                }
                // SAFETY: live handle, freed exactly once.
                unsafe { (api.free_instance)(handle) };
            }
            Functions::V3(api) => {
                if !self.saved_state.is_null() {
                    // SAFETY: live handle and its own state.
                    unsafe { (api.free_fmu_state)(handle, &mut self.saved_state) };
                }
                // SAFETY: live handle, freed exactly once.
                unsafe { (api.free_instance)(handle) };
            }
        }
    }
}
