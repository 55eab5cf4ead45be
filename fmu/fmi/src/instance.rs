//! [`Instance`]: one FMU instance, the glue's safe core behind both C APIs.
//!
//! The C functions in [`crate::abi`] turn pointers into slices and call the methods here; every
//! method checks the request against the variable table and the FMI state, calls the model,
//! logs one line for every non-OK status and returns the [`Status`].

use std::collections::HashMap;
use std::ffi::CString;
use std::path::PathBuf;

use crate::logger::Logger;
use crate::model::{Model, ModelError, StepOutcome};
use crate::snapshot::{Snapshot, SnapshotError};
use crate::state_machine::{Call, FmiState, allowed};
use crate::status::Status;
use crate::token::token;
use crate::variable::{Causality, TIME_VALUE_REFERENCE, ValueReference, Variable, VariableType};

/// Tag that marks a live instance allocation.
pub const INSTANCE_MAGIC: u64 = 0x464d_4949_4e53_5421; // "FMIINST!"

/// Which C API created the instance (decides the logging rules and a few status conventions).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0.
    Fmi2,
    /// FMI 3.0.
    Fmi3,
}

/// One FMU instance of model `M`.
pub struct Instance<M: Model> {
    /// [`INSTANCE_MAGIC`] while alive.
    pub magic: u64,
    /// The C API in use.
    pub version: FmiVersion,
    /// Logger with the importer's callback.
    pub logger: Logger,
    /// Current FMI state.
    pub state: FmiState,
    /// `ExitInitializationMode` and `doStep` set this; `GetFMUState` saves it.
    pub terminate_requested: bool,
    /// Time of the last completed step.
    pub last_successful_time: f64,
    /// Pointers handed out by the last `GetString` stay valid until the next one.
    pub string_buffer: Vec<CString>,
    token: String,
    resources: Option<PathBuf>,
    model: M,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    index: HashMap<ValueReference, usize>,
}

/// Relative tolerance on communication points (fmpy's `h = t_next − t` jitters in the last bits).
const TIME_TOLERANCE: f64 = 1e-9;

fn close_in_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= TIME_TOLERANCE * (1.0 + a.abs().max(b.abs()))
}

impl<M: Model> Instance<M> {
    /// Check the token and the variable table, then instantiate the model.
    ///
    /// # Errors
    /// After logging why: token mismatch, a broken table, or a model that fails to instantiate.
    pub fn new(
        version: FmiVersion,
        logger: Logger,
        given_token: &str,
        resources: Option<PathBuf>,
        function: &str,
    ) -> Result<Self, Logger> {
        let expected = token(M::MODEL_IDENTIFIER, M::VARIABLES);
        if given_token != expected {
            logger.log(
                Status::Error,
                &format!(
                    "{function}: token {given_token:?} does not match {} (expected {expected}); \
                     the modelDescription.xml belongs to another build",
                    M::MODEL_IDENTIFIER
                ),
            );
            return Err(logger);
        }
        let index = match build_index(M::VARIABLES) {
            Ok(index) => index,
            Err(reason) => {
                logger.log(
                    Status::Error,
                    &format!("{function}: variable table: {reason}"),
                );
                return Err(logger);
            }
        };
        let model = match M::instantiate(resources.as_deref()) {
            Ok(model) => model,
            Err(error) => {
                logger.log(Status::Error, &format!("{function}: {error}"));
                return Err(logger);
            }
        };
        logger.log(
            Status::Ok,
            &format!(
                "{function}: instantiated {} (resources: {})",
                M::MODEL_IDENTIFIER,
                resources
                    .as_ref()
                    .map_or("none".to_owned(), |p| p.display().to_string())
            ),
        );
        Ok(Instance {
            magic: INSTANCE_MAGIC,
            version,
            logger,
            state: FmiState::Instantiated,
            terminate_requested: false,
            last_successful_time: 0.0,
            string_buffer: Vec::new(),
            token: expected,
            resources,
            model,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            index,
        })
    }

    /// Log `message` from `function` with `status` and return `status`.
    pub fn fail(&self, status: Status, function: &str, message: impl AsRef<str>) -> Status {
        self.logger
            .log(status, &format!("{function}: {}", message.as_ref()));
        status
    }

    /// The state-table check every entry point makes first.
    ///
    /// # Errors
    /// Error (already logged) when `call` is not allowed in the current state.
    pub fn check(&self, function: &str, call: Call) -> Result<(), Status> {
        if allowed(call, self.state) {
            Ok(())
        } else {
            Err(self.fail(
                Status::Error,
                function,
                format!(
                    "illegal call sequence: not allowed in state {:?}",
                    self.state
                ),
            ))
        }
    }

    fn model_error(&mut self, function: &str, error: &ModelError) -> Status {
        let status = Status::from(error);
        if status >= Status::Error {
            self.state = FmiState::Error;
        }
        self.fail(status, function, error.to_string())
    }

    /// FMI 2 `SetupExperiment`.
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        self.start_time = start_time;
        self.time = start_time;
        self.stop_time = stop_time;
        Status::Ok
    }

    /// `EnterInitializationMode` (FMI 3 passes start and stop time here).
    pub fn enter_initialization_mode(
        &mut self,
        function: &str,
        start_time: Option<f64>,
        stop_time: Option<Option<f64>>,
    ) -> Status {
        if let Some(start) = start_time {
            self.start_time = start;
        }
        if let Some(stop) = stop_time {
            self.stop_time = stop;
        }
        if !self.start_time.is_finite() {
            return self.fail(Status::Error, function, "start time is not finite");
        }
        if let Some(stop) = self.stop_time
            && (stop.is_nan() || stop < self.start_time)
        {
            return self.fail(
                Status::Error,
                function,
                format!("stop time {stop} is before start time {}", self.start_time),
            );
        }
        self.time = self.start_time;
        self.last_successful_time = self.start_time;
        match self.model.enter_initialization(self.start_time) {
            Ok(()) => {
                self.state = FmiState::InitializationMode;
                Status::Ok
            }
            Err(error) => self.model_error(function, &error),
        }
    }

    /// `ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self, function: &str) -> Status {
        match self.model.exit_initialization() {
            Ok(()) => {
                self.state = FmiState::StepMode;
                Status::Ok
            }
            Err(error) => self.model_error(function, &error),
        }
    }

    /// `Terminate`.
    pub fn terminate(&mut self) -> Status {
        self.model.terminate();
        self.state = FmiState::Terminated;
        Status::Ok
    }

    /// `Reset`: a fresh model with its start values, back to Instantiated.
    pub fn reset(&mut self, function: &str) -> Status {
        match M::instantiate(self.resources.as_deref()) {
            Ok(model) => {
                self.model = model;
                self.state = FmiState::Instantiated;
                self.time = 0.0;
                self.start_time = 0.0;
                self.stop_time = None;
                self.terminate_requested = false;
                self.last_successful_time = 0.0;
                Status::Ok
            }
            Err(error) => self.model_error(function, &error),
        }
    }

    fn variable(
        &self,
        function: &str,
        vr: ValueReference,
        ty: VariableType,
    ) -> Result<&'static Variable, Status> {
        match self.index.get(&vr).map(|&i| &M::VARIABLES[i]) {
            Some(variable) if variable.ty == ty => Ok(variable),
            Some(variable) => Err(self.fail(
                Status::Error,
                function,
                format!(
                    "value reference {vr} is {} of type {:?}, not {ty:?}",
                    variable.name, variable.ty
                ),
            )),
            None => Err(self.fail(
                Status::Error,
                function,
                format!("unknown value reference {vr}"),
            )),
        }
    }

    /// Read variables of one type; `time` (value reference 0) is the glue's own Float64.
    pub fn get_values<T>(
        &mut self,
        function: &str,
        ty: VariableType,
        vrs: &[ValueReference],
        out: &mut [T],
        time_value: impl Fn(f64) -> Option<T>,
        read: impl Fn(&M, ValueReference) -> Result<T, ModelError>,
    ) -> Status {
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            if vr == TIME_VALUE_REFERENCE
                && let Some(value) = time_value(self.time)
            {
                *slot = value;
                continue;
            }
            if let Err(status) = self.variable(function, vr, ty) {
                return status;
            }
            match read(&self.model, vr) {
                Ok(value) => *slot = value,
                Err(error) => return self.model_error(function, &error),
            }
        }
        Status::Ok
    }

    /// Write variables of one type, after the per-variable state, finiteness and range checks.
    pub fn set_values<T: Copy>(
        &mut self,
        function: &str,
        ty: VariableType,
        vrs: &[ValueReference],
        values: &[T],
        check_value: impl Fn(&Variable, T) -> Result<(), String>,
        write: impl Fn(&mut M, ValueReference, T) -> Result<(), ModelError>,
    ) -> Status {
        for (&vr, &value) in vrs.iter().zip(values) {
            if vr == TIME_VALUE_REFERENCE {
                return self.fail(
                    Status::Error,
                    function,
                    "time (value reference 0) is the independent variable and cannot be set",
                );
            }
            let variable = match self.variable(function, vr, ty) {
                Ok(variable) => variable,
                Err(status) => return status,
            };
            if let Err(reason) = self.settable(variable) {
                return self.fail(Status::Error, function, reason);
            }
            if let Err(reason) = check_value(variable, value) {
                return self.fail(
                    Status::Error,
                    function,
                    format!("{}: {reason}", variable.name),
                );
            }
            if let Err(error) = write(&mut self.model, vr, value) {
                // A rejected value leaves the model as it was: report, do not poison the instance.
                return self.fail(
                    Status::from(&error).max(Status::Error),
                    function,
                    error.to_string(),
                );
            }
        }
        Status::Ok
    }

    fn settable(&self, variable: &Variable) -> Result<(), String> {
        let name = variable.name;
        let what = match variable.causality {
            Causality::Output => Some("an output"),
            Causality::CalculatedParameter => Some("a calculated parameter"),
            _ => None,
        };
        if let Some(what) = what {
            return Err(format!("{name} is {what} and cannot be set"));
        }
        match self.state {
            FmiState::Instantiated | FmiState::InitializationMode
                if variable.settable_before_step_mode() =>
            {
                Ok(())
            }
            FmiState::StepMode if variable.settable_in_step_mode() => Ok(()),
            FmiState::StepMode => Err(format!(
                "{} {name} is {}; it can only be set before ExitInitializationMode",
                variable.causality.as_str(),
                variable.variability.as_str()
            )),
            state => Err(format!("{name} cannot be set in state {state:?}")),
        }
    }

    /// `DoStep` from `time` over `step`, after the communication-point and stop-time checks.
    pub fn do_step(&mut self, function: &str, time: f64, step: f64) -> Status {
        if step.is_nan() || step <= 0.0 || !step.is_finite() || !time.is_finite() {
            return self.fail(
                Status::Error,
                function,
                format!("communication step size must be finite and > 0, got {step} at {time}"),
            );
        }
        if !close_in_time(time, self.time) {
            return self.fail(
                Status::Error,
                function,
                format!(
                    "currentCommunicationPoint = {time:.17} but the instance is at {:.17}",
                    self.time
                ),
            );
        }
        let end = time + step;
        if let Some(stop) = self.stop_time
            && end > stop
            && !close_in_time(end, stop)
        {
            return self.fail(
                Status::Error,
                function,
                format!("step from {time} by {step} passes stopTime {stop}"),
            );
        }
        match self.model.do_step(time, step) {
            Ok(StepOutcome::Completed) => {
                self.time = end;
                self.last_successful_time = end;
                Status::Ok
            }
            Ok(StepOutcome::Terminate { reason }) => {
                self.time = end;
                self.last_successful_time = end;
                self.terminate_requested = true;
                self.logger.log(
                    Status::Ok,
                    &format!("{function}: model requests termination at {end}: {reason}"),
                );
                Status::Ok
            }
            Err(error) => {
                if matches!(error, ModelError::StepDiscarded(_)) {
                    self.state = FmiState::StepFailed;
                    self.last_successful_time = time;
                }
                self.model_error(function, &error)
            }
        }
    }

    /// `GetFMUState`.
    pub fn snapshot(&self) -> Snapshot<M::State> {
        Snapshot {
            model_identifier: M::MODEL_IDENTIFIER.to_owned(),
            token: self.token.clone(),
            fmi_state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            terminate_requested: self.terminate_requested,
            last_successful_time: self.last_successful_time,
            model: self.model.save_state(),
        }
    }

    /// `SetFMUState`.
    pub fn restore(&mut self, function: &str, snapshot: &Snapshot<M::State>) -> Status {
        if snapshot.token != self.token {
            return self.fail(
                Status::Error,
                function,
                "FMU state belongs to another model",
            );
        }
        if let Err(error) = self.model.restore_state(&snapshot.model) {
            return self.model_error(function, &error);
        }
        self.state = snapshot.fmi_state;
        self.time = snapshot.time;
        self.start_time = snapshot.start_time;
        self.stop_time = snapshot.stop_time;
        self.terminate_requested = snapshot.terminate_requested;
        self.last_successful_time = snapshot.last_successful_time;
        Status::Ok
    }

    /// `DeserializeFMUState`: parse bytes written by `SerializeFMUState`.
    ///
    /// # Errors
    /// Error (already logged) for malformed or foreign bytes.
    pub fn deserialize(&self, function: &str, bytes: &[u8]) -> Result<Snapshot<M::State>, Status> {
        Snapshot::from_bytes(bytes, M::MODEL_IDENTIFIER, &self.token)
            .map_err(|error: SnapshotError| self.fail(Status::Error, function, error.to_string()))
    }

    /// Current communication time.
    pub fn time(&self) -> f64 {
        self.time
    }
}

/// The glue's value check for Float64: finite and within the table's min/max.
///
/// # Errors
/// A message with the value and the violated bound.
pub fn check_f64(variable: &Variable, value: f64) -> Result<(), String> {
    if !value.is_finite() {
        return Err(format!("value {value} is not finite"));
    }
    check_range(variable, value)
}

/// The glue's value check for Int32: within the table's min/max.
///
/// # Errors
/// A message with the value and the violated bound.
pub fn check_i32(variable: &Variable, value: i32) -> Result<(), String> {
    check_range(variable, f64::from(value))
}

fn check_range(variable: &Variable, value: f64) -> Result<(), String> {
    if let Some(min) = variable.min
        && value < min
    {
        return Err(format!(
            "value {} is below min {}",
            compact(value),
            compact(min)
        ));
    }
    if let Some(max) = variable.max
        && value > max
    {
        return Err(format!(
            "value {} is above max {}",
            compact(value),
            compact(max)
        ));
    }
    Ok(())
}

/// `value` for a message: `{}`, but in exponent form below 1e-5 and from 1e15 on, so 1e300
/// is not written as 301 digits in the FMU log the host shows.
fn compact(value: f64) -> String {
    if value.is_finite() && value != 0.0 && !(1e-5..1e15).contains(&value.abs()) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

/// Map value references to table rows, rejecting duplicates and the reserved `time` reference.
///
/// # Errors
/// A message naming the offending variable.
pub fn build_index(variables: &[Variable]) -> Result<HashMap<ValueReference, usize>, String> {
    let mut index = HashMap::with_capacity(variables.len());
    for (row, variable) in variables.iter().enumerate() {
        if variable.value_reference == TIME_VALUE_REFERENCE {
            return Err(format!(
                "{} uses value reference 0, which is reserved for time",
                variable.name
            ));
        }
        if let Some(previous) = index.insert(variable.value_reference, row) {
            return Err(format!(
                "{} and {} share value reference {}",
                variables[previous].name, variable.name, variable.value_reference
            ));
        }
    }
    Ok(index)
}

#[cfg(test)]
mod message_number_tests {
    use super::compact;

    #[test]
    fn extreme_values_in_range_messages_are_written_with_an_exponent() {
        assert_eq!(compact(0.002), "0.002");
        assert_eq!(compact(0.05), "0.05");
        assert_eq!(compact(1e300), "1e300");
        assert_eq!(compact(-5e-324), "-5e-324");
        assert_eq!(compact(0.0), "0");
    }
}
