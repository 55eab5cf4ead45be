//! Generic bodies of the FMI 2.0 common and co-simulation functions (names as in
//! `fmi2Functions.h`). Functions without a body here are emitted by [`crate::export_fmu!`] as
//! "not supported" stubs.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use std::ffi::{c_char, c_int, c_void};

use super::{Typed, entry, guard_pointer, slice, text};
use crate::instance::{FmiVersion, Instance};
use crate::logger::{Callback, Fmi2Logger, Logger};
use crate::model::Model;
use crate::resource::parse_resource_location;
use crate::state_machine::Call;
use crate::status::Status;
use crate::variable::ValueReference;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Debug)]
pub struct CallbackFunctions {
    /// `fmi2CallbackLogger`.
    pub logger: Option<Fmi2Logger>,
    /// `fmi2CallbackAllocateMemory` (unused: `canNotUseMemoryManagementFunctions="true"`).
    pub allocate_memory: *const c_void,
    /// `fmi2CallbackFreeMemory` (unused).
    pub free_memory: *const c_void,
    /// `fmi2StepFinished` (unused: no asynchronous steps).
    pub step_finished: *const c_void,
    /// `fmi2ComponentEnvironment`, passed back to the logger.
    pub component_environment: *mut c_void,
}

const FMI2_CO_SIMULATION: c_int = 1;
const FMI2_TRUE: c_int = 1;
const FMI2_FALSE: c_int = 0;

/// `fmi2GetTypesPlatform`.
pub fn fmi2GetTypesPlatform<M: Model>() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn fmi2GetVersion<M: Model>() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`.
pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: *mut c_void,
    logging_on: c_int,
    n_categories: usize,
    categories: *const *const c_char,
) -> c_int {
    unsafe {
        set_debug_logging::<M>(
            c,
            "fmi2SetDebugLogging",
            logging_on != 0,
            n_categories,
            categories,
        )
    }
}

/// Shared body of `fmi2SetDebugLogging` / `fmi3SetDebugLogging`.
pub(crate) unsafe fn set_debug_logging<M: Model>(
    c: *mut c_void,
    function: &'static str,
    logging_on: bool,
    n_categories: usize,
    categories: *const *const c_char,
) -> c_int {
    unsafe {
        entry::<M>(c, function, Some(Call::SetDebugLogging), |this| {
            let Some(pointers) = slice(categories, n_categories) else {
                return this.fail(Status::Error, function, "categories is NULL");
            };
            let mut names = Vec::with_capacity(n_categories);
            for &pointer in pointers {
                match text(pointer) {
                    Some(name) => names.push(name),
                    None => return this.fail(Status::Error, function, "a category is NULL"),
                }
            }
            match this.logger.set_debug_logging(logging_on, &names) {
                Ok(()) => Status::Ok,
                Err(unknown) => this.fail(
                    Status::Error,
                    function,
                    format!("unknown log category {unknown:?}"),
                ),
            }
        })
    }
}

/// `fmi2Instantiate`: co-simulation only; NULL (after logging) on a wrong type or GUID.
pub unsafe fn fmi2Instantiate<M: Model>(
    instance_name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: c_int,
    logging_on: c_int,
) -> *mut c_void {
    const FUNCTION: &str = "fmi2Instantiate";
    guard_pointer(|| unsafe {
        let (logger, environment) = match functions.as_ref() {
            Some(functions) => (functions.logger, functions.component_environment),
            None => (None, std::ptr::null_mut()),
        };
        let name = text(instance_name).unwrap_or_default();
        let logger = Logger::new(
            Callback::Fmi2 {
                logger,
                environment,
            },
            &name,
            logging_on != 0,
        );
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        if fmu_type != FMI2_CO_SIMULATION {
            logger.log(
                Status::Error,
                &format!(
                    "{FUNCTION}: {} supports fmi2CoSimulation only",
                    M::MODEL_IDENTIFIER
                ),
            );
            return std::ptr::null_mut();
        }
        let resources = parse_resource_location(text(resource_location).as_deref());
        let token = text(guid).unwrap_or_default();
        match Instance::<M>::new(FmiVersion::Fmi2, logger, &token, resources, FUNCTION) {
            Ok(instance) => Box::into_raw(Box::new(instance)) as *mut c_void,
            Err(_) => std::ptr::null_mut(),
        }
    })
}

/// `fmi2FreeInstance`.
pub unsafe fn fmi2FreeInstance<M: Model>(c: *mut c_void) {
    unsafe { super::free_instance::<M>(c) }
}

/// `fmi2SetupExperiment`.
pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: *mut c_void,
    _tolerance_defined: c_int,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: c_int,
    stop_time: f64,
) -> c_int {
    unsafe {
        entry::<M>(
            c,
            "fmi2SetupExperiment",
            Some(Call::SetupExperiment),
            |this| this.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time)),
        )
    }
}

/// `fmi2EnterInitializationMode`.
pub unsafe fn fmi2EnterInitializationMode<M: Model>(c: *mut c_void) -> c_int {
    const FUNCTION: &str = "fmi2EnterInitializationMode";
    unsafe {
        entry::<M>(c, FUNCTION, Some(Call::EnterInitializationMode), |this| {
            this.enter_initialization_mode(FUNCTION, None, None)
        })
    }
}

/// `fmi2ExitInitializationMode`.
pub unsafe fn fmi2ExitInitializationMode<M: Model>(c: *mut c_void) -> c_int {
    const FUNCTION: &str = "fmi2ExitInitializationMode";
    unsafe {
        entry::<M>(c, FUNCTION, Some(Call::ExitInitializationMode), |this| {
            this.exit_initialization_mode(FUNCTION)
        })
    }
}

/// `fmi2Terminate`.
pub unsafe fn fmi2Terminate<M: Model>(c: *mut c_void) -> c_int {
    unsafe {
        entry::<M>(c, "fmi2Terminate", Some(Call::Terminate), |this| {
            this.terminate()
        })
    }
}

/// `fmi2Reset`.
pub unsafe fn fmi2Reset<M: Model>(c: *mut c_void) -> c_int {
    unsafe {
        entry::<M>(c, "fmi2Reset", Some(Call::Reset), |this| {
            this.reset("fmi2Reset")
        })
    }
}

/// `fmi2GetReal`.
pub unsafe fn fmi2GetReal<M: Model>(
    c: *mut c_void,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut f64,
) -> c_int {
    unsafe { super::get_values::<M, _>(c, "fmi2GetReal", vr, nvr, value, &Typed::FLOAT64) }
}

/// `fmi2GetInteger`.
pub unsafe fn fmi2GetInteger<M: Model>(
    c: *mut c_void,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut c_int,
) -> c_int {
    unsafe { super::get_values::<M, _>(c, "fmi2GetInteger", vr, nvr, value, &Typed::INT32) }
}

/// `fmi2GetBoolean` (`fmi2Boolean` is C `int`).
pub unsafe fn fmi2GetBoolean<M: Model>(
    c: *mut c_void,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut c_int,
) -> c_int {
    unsafe { super::get_values::<M, _>(c, "fmi2GetBoolean", vr, nvr, value, &Typed::FMI2_BOOLEAN) }
}

/// `fmi2GetString`.
pub unsafe fn fmi2GetString<M: Model>(
    c: *mut c_void,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut *const c_char,
) -> c_int {
    unsafe { super::get_string::<M>(c, "fmi2GetString", vr, nvr, value) }
}

/// `fmi2SetReal`.
pub unsafe fn fmi2SetReal<M: Model>(
    c: *mut c_void,
    vr: *const ValueReference,
    nvr: usize,
    value: *const f64,
) -> c_int {
    unsafe { super::set_values::<M, _>(c, "fmi2SetReal", vr, nvr, value, &Typed::FLOAT64) }
}

/// `fmi2SetInteger`.
pub unsafe fn fmi2SetInteger<M: Model>(
    c: *mut c_void,
    vr: *const ValueReference,
    nvr: usize,
    value: *const c_int,
) -> c_int {
    unsafe { super::set_values::<M, _>(c, "fmi2SetInteger", vr, nvr, value, &Typed::INT32) }
}

/// `fmi2SetBoolean`.
pub unsafe fn fmi2SetBoolean<M: Model>(
    c: *mut c_void,
    vr: *const ValueReference,
    nvr: usize,
    value: *const c_int,
) -> c_int {
    unsafe { super::set_values::<M, _>(c, "fmi2SetBoolean", vr, nvr, value, &Typed::FMI2_BOOLEAN) }
}

/// `fmi2SetString`.
pub unsafe fn fmi2SetString<M: Model>(
    c: *mut c_void,
    vr: *const ValueReference,
    nvr: usize,
    value: *const *const c_char,
) -> c_int {
    unsafe { super::set_string::<M>(c, "fmi2SetString", vr, nvr, value) }
}

/// `fmi2GetFMUstate`.
pub unsafe fn fmi2GetFMUstate<M: Model>(c: *mut c_void, state: *mut *mut c_void) -> c_int {
    unsafe { super::get_fmu_state::<M>(c, "fmi2GetFMUstate", state) }
}

/// `fmi2SetFMUstate`.
pub unsafe fn fmi2SetFMUstate<M: Model>(c: *mut c_void, state: *mut c_void) -> c_int {
    unsafe { super::set_fmu_state::<M>(c, "fmi2SetFMUstate", state) }
}

/// `fmi2FreeFMUstate`.
pub unsafe fn fmi2FreeFMUstate<M: Model>(c: *mut c_void, state: *mut *mut c_void) -> c_int {
    unsafe { super::free_fmu_state::<M>(c, "fmi2FreeFMUstate", state) }
}

/// `fmi2SerializedFMUstateSize`.
pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
    c: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
) -> c_int {
    unsafe { super::serialized_fmu_state_size::<M>(c, "fmi2SerializedFMUstateSize", state, size) }
}

/// `fmi2SerializeFMUstate`.
pub unsafe fn fmi2SerializeFMUstate<M: Model>(
    c: *mut c_void,
    state: *mut c_void,
    bytes: *mut c_char,
    size: usize,
) -> c_int {
    unsafe {
        super::serialize_fmu_state::<M>(c, "fmi2SerializeFMUstate", state, bytes as *mut u8, size)
    }
}

/// `fmi2DeSerializeFMUstate`.
pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
    c: *mut c_void,
    bytes: *const c_char,
    size: usize,
    state: *mut *mut c_void,
) -> c_int {
    unsafe {
        super::deserialize_fmu_state::<M>(
            c,
            "fmi2DeSerializeFMUstate",
            bytes as *const u8,
            size,
            state,
        )
    }
}

/// `fmi2DoStep`.
pub unsafe fn fmi2DoStep<M: Model>(
    c: *mut c_void,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: c_int,
) -> c_int {
    const FUNCTION: &str = "fmi2DoStep";
    unsafe {
        entry::<M>(c, FUNCTION, Some(Call::DoStep), |this| {
            let status = this.do_step(
                FUNCTION,
                current_communication_point,
                communication_step_size,
            );
            // FMI 2 signals "please terminate" through Discard + fmi2GetBooleanStatus(fmi2Terminated).
            if status == Status::Ok && this.terminate_requested {
                Status::Discard
            } else {
                status
            }
        })
    }
}

const FMI2_DO_STEP_STATUS: c_int = 0;
const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2;
const FMI2_TERMINATED: c_int = 3;

unsafe fn status_query<M: Model, T>(
    c: *mut c_void,
    function: &'static str,
    kind: c_int,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>, c_int) -> Option<T>,
) -> c_int {
    unsafe {
        entry::<M>(c, function, Some(Call::GetStatus), |this| {
            let Some(slot) = value.as_mut() else {
                return this.fail(Status::Error, function, "value is NULL");
            };
            match answer(this, kind) {
                Some(result) => {
                    *slot = result;
                    Status::Ok
                }
                None => this.fail(
                    Status::Discard,
                    function,
                    format!("status kind {kind} is not available (steps are never asynchronous)"),
                ),
            }
        })
    }
}

/// `fmi2GetStatus`: `fmi2DoStepStatus` is always fmi2OK (steps complete synchronously).
pub unsafe fn fmi2GetStatus<M: Model>(c: *mut c_void, kind: c_int, value: *mut c_int) -> c_int {
    unsafe {
        status_query::<M, c_int>(c, "fmi2GetStatus", kind, value, |_, kind| {
            (kind == FMI2_DO_STEP_STATUS).then_some(Status::Ok.code())
        })
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
pub unsafe fn fmi2GetRealStatus<M: Model>(c: *mut c_void, kind: c_int, value: *mut f64) -> c_int {
    unsafe {
        status_query::<M, f64>(c, "fmi2GetRealStatus", kind, value, |this, kind| {
            (kind == FMI2_LAST_SUCCESSFUL_TIME).then_some(this.last_successful_time)
        })
    }
}

/// `fmi2GetIntegerStatus`: no integer status kinds exist.
pub unsafe fn fmi2GetIntegerStatus<M: Model>(
    c: *mut c_void,
    kind: c_int,
    value: *mut c_int,
) -> c_int {
    unsafe { status_query::<M, c_int>(c, "fmi2GetIntegerStatus", kind, value, |_, _| None) }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated`.
pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: *mut c_void,
    kind: c_int,
    value: *mut c_int,
) -> c_int {
    unsafe {
        status_query::<M, c_int>(c, "fmi2GetBooleanStatus", kind, value, |this, kind| {
            (kind == FMI2_TERMINATED).then_some(if this.terminate_requested {
                FMI2_TRUE
            } else {
                FMI2_FALSE
            })
        })
    }
}

/// `fmi2GetStringStatus`: `fmi2PendingStatus` never applies.
pub unsafe fn fmi2GetStringStatus<M: Model>(
    c: *mut c_void,
    kind: c_int,
    value: *mut *const c_char,
) -> c_int {
    unsafe { status_query::<M, *const c_char>(c, "fmi2GetStringStatus", kind, value, |_, _| None) }
}
